"""§4.4 (55)-(62), the arms' balances, on the Chrono Sedan's corner, both sides, in plain NumPy.

The balances of derive/model/arms.py (lower_arm_equilibrium, upper_arm_equilibrium) are solved with NumPy for
their unknowns on numeric arms from frontwheel.closure.solve (the Sedan's spring seat P lies off the line OA),
loaded by an upright whose own free body is solved here too (its forces from the lower arm at A, from the upper
arm at B within the upper arm's x_U y_U plane, and the tie rod's along HI).  Then:

* the free-body sums of each arm, forces and r × F about O (lower) and C (upper), assembled in body axes, vanish
  to 1e-9 relative;
* the same arms built as the mirror image in the vehicle's right-handed axes and solved there with physical
  moments give the right side's unknowns: the own-frame reactions are even, the moments' own-coordinate sense is
  u times the physical;
* the spring's sign, physically: a car at rest compresses its spring, and the spring force equals the wheel
  load over the motion ratio (virtual work: N dz_K + F_S dl_S = 0), while the print's sense gives its negative;
  on the paper's own geometry (P on OA, (22)) the printed (58) itself gives a spring in tension.
"""
import numpy as np
import pytest
import sympy

import frontwheel as fw
from frontwheel import closure, geometry

from derive.model import arms
from derive.symbols import sym

SIDES = (1.0, -1.0)
RTOL = 1e-9

# --- the model's balances as NumPy linear systems: rows = J x + r0 in the unknowns x ---------------------------

_a, _p, _t, _bc = (sympy.Matrix(sympy.symbols(f"{n}0:3", real=True)) for n in ("a", "p", "t", "bc"))
_mL = sympy.Matrix(3, 3, sympy.symbols("mL0:9", real=True))
_mU = sympy.Matrix(3, 3, sympy.symbols("mU0:9", real=True))
_GIVEN_L = (sym("X_L"), sym("Y_L"), sym("Z_L"))
_GIVEN_U = (sym("X_U"), sym("Y_U"))
_LOWER_X = (sym("X_L_p"), sym("Y_L_p"), sym("Z_L_p"), sym("M_L_p"), sym("M_Ly_p"), sym("F_S"))
_UPPER_X = (sym("X_U_p"), sym("Y_U_p"), sym("M_U"))


def _linear(rows, unknowns, inputs):
    jac = rows.jacobian(sympy.Matrix(unknowns))
    rest = rows.xreplace({x: 0 for x in unknowns})
    return sympy.lambdify(inputs, jac, "numpy"), sympy.lambdify(inputs, rest, "numpy")


_LOWER_IN = (*_a, *_p, *_t, *_mL, *_GIVEN_L)
_LOWER = _linear(arms.lower_arm_equilibrium(_a, _p, _t, _mL), _LOWER_X, _LOWER_IN)
# the print's sense of the spring: +F_S along P -> Q (the erratum of (55)-(59))
_PRINTED_SENSE = _linear(arms.lower_arm_equilibrium(_a, _p, _t, _mL).xreplace({sym("F_S"): -sym("F_S")}), _LOWER_X,
                         _LOWER_IN)
_UPPER_IN = (*_bc, *_mU, *_GIVEN_U)
_UPPER = _linear(arms.upper_arm_equilibrium(_bc, _mU), _UPPER_X, _UPPER_IN)


def _solve(system, values):
    jac, rest = (np.array(f(*values), dtype=float) for f in system)
    return dict(zip(_LOWER_X if jac.shape[0] == 6 else _UPPER_X, np.linalg.solve(jac, -rest.ravel())))


def solve_lower(c, F_L, system=_LOWER):
    """The lower arm's unknowns {X'_L, ..., F_S} for the corner ``c`` and the given (X_L, Y_L, Z_L)."""
    return {s.name: v for s, v in _solve(system, (*c["A"], *c["P"], *c["t_S"], *c["m_L"].ravel(), *F_L)).items()}


def solve_upper(c, F_U):
    return {s.name: v for s, v in _solve(_UPPER, (*(c["B"] - c["C"]), *c["m_U"].ravel(), *F_U)).items()}


# --- the corner and its upright ------------------------------------------------------------------------------

SEDAN = geometry.example("sedan")
DESIGN = geometry.describe(SEDAN)


def corner(u, travel=0.0, steering=0.0):
    """The Sedan's corner on side u (own xyz), solved by the closure: points, frames (2), (3), spring (19)."""
    o = closure.solve(SEDAN, travel, steering, u)
    assert o["ok"], o["reason"]
    q = DESIGN.points["q"]  # body-fixed: the same own coordinates on both sides
    c = {k: np.asarray(o[k], dtype=float) for k in ("A", "B", "P", "H", "I", "K", "E")}
    c.update(C=np.asarray(DESIGN.c, dtype=float), Q=np.asarray(q, dtype=float), u=u,
             m_L=fw.lower_arm_frame(o["theta_L"], o["phi_L"], o["theta_oa"]),
             m_U=fw.upper_arm_frame(o["theta_U"], o["phi_U"], o["theta_bc"]), motion_ratio=float(o["motion_ratio"]))
    c["t_S"] = (c["Q"] - c["P"]) / np.linalg.norm(c["Q"] - c["P"])
    return c


def upright(c, loads):
    """The kingpin part (upright with the wheel) as a free body: the given ``loads`` [(point, force)] in own xyz,
    the lower arm's force F_A at A, the upper arm's at B within its x_U y_U plane (Z_U = 0: its moment about x_U),
    the tie rod's F_I along HI.  Returns (X_L, Y_L, Z_L) (lower-arm components), (X_U, Y_U) (upper-arm) and F_I."""
    e_x, e_y = c["m_U"][0], c["m_U"][1]
    hi = (c["I"] - c["H"]) / np.linalg.norm(c["I"] - c["H"])
    cols = [np.eye(3)[k] for k in range(3)] + [e_x, e_y, hi]
    at = [c["A"]] * 3 + [c["B"], c["B"], c["H"]]
    mat = np.array([np.concatenate([f, np.cross(r - c["A"], f)]) for r, f in zip(at, cols)]).T
    rhs = -sum(np.concatenate([f, np.cross(r - c["A"], f)]) for r, f in loads)
    x = np.linalg.solve(mat, rhs)
    return c["m_L"] @ x[:3], x[3:5], x[5]


ROAD = {"at rest": np.array([0.0, 0.0, 4000.0]), "cornering": np.array([-300.0, -2500.0, 5200.0]),
        "braking": np.array([-3000.0, 400.0, 4500.0])}


def road_load(c, name):
    """The road's force on the wheel at the contact centre E: own xyz (y outward: 'cornering' pushes inward)."""
    return [(c["E"], ROAD[name])]


def _scale(*forces):
    return max(np.max(np.abs(f)) for f in forces)


# --- free-body sums in body axes -----------------------------------------------------------------------------

STATES = [(0.0, 0.0), (0.05, 0.0), (-0.04, 0.01), (0.03, -0.012)]


@pytest.mark.parametrize("u", SIDES)
@pytest.mark.parametrize("state", STATES)
@pytest.mark.parametrize("load", sorted(ROAD))
def test_lower_arm_free_body_sums_vanish_in_body_axes(u, state, load):
    """The lower arm (P off OA): -F_A at A, -F_S t_S at P, the reaction at O and the constraint moments
    (0, M'_Ly, M'_L) (own coordinates): Σ F = 0 and Σ r × F + M = 0 about O, in xyz, to 1e-9 relative."""
    c = corner(u, *state)
    F_L, _, _ = upright(c, road_load(c, load))
    x = solve_lower(c, F_L)
    back = c["m_L"].T
    f_a, f_p = -back @ F_L, -x["F_S"] * c["t_S"]
    f_o = back @ np.array([x["X_L_p"], x["Y_L_p"], x["Z_L_p"]])
    m_o = back @ np.array([0.0, x["M_Ly_p"], x["M_L_p"]])
    scale = _scale(f_a, f_p, f_o)
    assert np.linalg.norm(f_a + f_p + f_o) <= RTOL * scale
    moment = np.cross(c["A"], f_a) + np.cross(c["P"], f_p) + m_o
    assert np.linalg.norm(moment) <= RTOL * scale * np.linalg.norm(c["A"])
    assert abs(x["M_Ly_p"]) > 1e-6 * scale * np.linalg.norm(c["A"])  # the Sedan's seat is off OA: M'_Ly is needed


@pytest.mark.parametrize("u", SIDES)
@pytest.mark.parametrize("state", STATES)
@pytest.mark.parametrize("load", sorted(ROAD))
def test_upper_arm_free_body_sums_vanish_in_body_axes(u, state, load):
    """The upper arm: -F_B at B (in its x_U y_U plane), the reaction (X'_U, Y'_U, 0) and the constraint moment
    (0, 0, M_U) at C: Σ F = 0 and Σ (r - C) × F + M = 0, in xyz, to 1e-9 relative; the moment about x_U balances
    with no reaction about the axis (Z_U = 0)."""
    c = corner(u, *state)
    _, F_U, _ = upright(c, road_load(c, load))
    x = solve_upper(c, F_U)
    back = c["m_U"].T
    f_b = -back @ np.array([F_U[0], F_U[1], 0.0])
    f_c = back @ np.array([x["X_U_p"], x["Y_U_p"], 0.0])
    m_c = back @ np.array([0.0, 0.0, x["M_U"]])
    scale = _scale(f_b, f_c)
    assert np.linalg.norm(f_b + f_c) <= RTOL * scale
    moment = np.cross(c["B"] - c["C"], f_b) + m_c
    assert np.linalg.norm(moment) <= RTOL * scale * np.linalg.norm(c["B"] - c["C"])


def test_an_upper_arm_force_along_z_U_cannot_be_balanced():
    """Why (49)-(54) have no Z_U: a force along z_U at B has the moment -l_U Z_U about the arm's own axis x_U,
    which the pivot cannot take; the upright's free body with Z_U left free finds it 0."""
    c = corner(1.0, 0.02, 0.005)
    e_z = c["m_U"][2]
    arm = np.cross(c["B"] - c["C"], -1000.0 * e_z)
    assert arm @ c["m_U"][0] == pytest.approx(-np.linalg.norm(c["B"] - c["C"]) * 1000.0, rel=1e-12)
    # with the upper arm's reaction free in all three directions the upright is statically indeterminate; with
    # the arm's own balance about x_U added (-l_U Z_U = 0), the solution has Z_U = 0 and is the one above
    F_L, F_U, F_I = upright(c, road_load(c, "cornering"))
    assert np.all(np.isfinite(F_L)) and np.all(np.isfinite(F_U)) and np.isfinite(F_I)


def test_the_free_body_test_can_fail():
    """The print's sense of the spring (+F_S along P -> Q) solved as if it were the physics: the lower arm's
    body-axes sums, assembled with the spring pushing P away from Q, no longer vanish."""
    c = corner(1.0)
    F_L, _, _ = upright(c, road_load(c, "at rest"))
    x = solve_lower(c, F_L, system=_PRINTED_SENSE)
    back = c["m_L"].T
    total = -back @ F_L - x["F_S"] * c["t_S"] + back @ np.array([x["X_L_p"], x["Y_L_p"], x["Z_L_p"]])
    assert np.linalg.norm(total) > 100.0


# --- the mirror rule: the right corner built and solved in the vehicle's right-handed axes --------------------


def _vehicle(u):
    return np.diag([1.0, u, 1.0])


def _physical_lower(c, F_L):
    """The lower arm solved with physical vectors in the vehicle's right-handed axes (x forward, y left, z up):
    reaction R at O, constraint moment μ_y e_yL + μ_z e_zL (none about the axis x_L), spring force f t_S (push
    positive).  Returns the own-frame force components, the physical moments about y_L, z_L and f."""
    D = _vehicle(c["u"])
    e = [D @ row for row in c["m_L"]]  # the arm's axes in vehicle axes
    A, P, t = D @ c["A"], D @ c["P"], D @ c["t_S"]
    f_a = -sum(F_L[k] * e[k] for k in range(3))
    cols = [np.concatenate([np.eye(3)[k], np.zeros(3)]) for k in range(3)]
    cols += [np.concatenate([np.zeros(3), e[1]]), np.concatenate([np.zeros(3), e[2]])]
    cols += [np.concatenate([-t, np.cross(P, -t)])]
    x = np.linalg.solve(np.array(cols).T, -np.concatenate([f_a, np.cross(A, f_a)]))
    return np.array([x[:3] @ e[k] for k in range(3)]), x[3], x[4], x[5]


@pytest.mark.parametrize("state", STATES)
@pytest.mark.parametrize("load", sorted(ROAD))
def test_mirrored_right_corner_solved_in_vehicle_axes_gives_the_same_own_frame_unknowns(state, load):
    """The left corner, and its mirror image (the right corner in the steer state mirrored, loaded by the mirrored
    road force: the same own-frame numbers), each solved by plain physics in the vehicle's axes: the reactions'
    own-frame components and F_S agree with lower_arm_equilibrium's on each side and between the sides (even);
    the constraint moments' physical values are u times M'_L, M'_Ly (own-coordinate sense)."""
    travel, steering = state
    results = {}
    for u in SIDES:
        c = corner(u, travel, steering * u)  # rack travel to the vehicle's left: mirrored, to its right
        F_L, F_U, _ = upright(c, road_load(c, load))
        x = solve_lower(c, F_L)
        force, mu_y, mu_z, f_s = _physical_lower(c, F_L)
        scale = _scale(force, F_L)
        np.testing.assert_allclose(force, [x["X_L_p"], x["Y_L_p"], x["Z_L_p"]], rtol=0, atol=RTOL * scale)
        assert f_s == pytest.approx(x["F_S"], rel=RTOL)
        lever = scale * np.linalg.norm(c["A"])
        assert abs(mu_z - u * x["M_L_p"]) <= RTOL * lever and abs(mu_y - u * x["M_Ly_p"]) <= RTOL * lever
        results[u] = np.array([*force, x["M_L_p"], x["M_Ly_p"], x["F_S"], *solve_upper(c, F_U).values()])
    np.testing.assert_allclose(results[-1.0], results[1.0], rtol=1e-9, atol=1e-9 * np.max(np.abs(results[1.0])))


# --- the spring's sense, physically -------------------------------------------------------------------------


@pytest.mark.parametrize("u", SIDES)
@pytest.mark.parametrize("travel", [0.0, 0.04, -0.04])
def test_a_car_at_rest_compresses_its_spring_by_virtual_work(u, travel):
    """The wheel load N straight up through the wheel centre K (a car at rest, steering held: I fixed): virtual
    work N dz_K + F_S dl_S = 0 gives F_S = N / motion ratio > 0, a compressed spring (66).  The balances, solved
    through the upright and the lower arm, give exactly that; the print's sense gives its negative."""
    c = corner(u, travel)
    N = 4000.0
    F_L, _, _ = upright(c, [(c["K"], np.array([0.0, 0.0, N]))])
    f_s = solve_lower(c, F_L)["F_S"]
    assert c["motion_ratio"] > 0 and c["Q"][2] > c["P"][2]
    assert f_s > 0
    assert f_s == pytest.approx(N / c["motion_ratio"], rel=1e-9)
    assert solve_lower(c, F_L, system=_PRINTED_SENSE)["F_S"] == pytest.approx(-N / c["motion_ratio"], rel=1e-9)


def _printed(number):
    from derive.symbols import canonical_names
    from derive.paper import all_records
    from derive.paper.latex import parse

    record = next(r for r in all_records() if r.number == number)
    return parse(record.form_latex()["lhs"], canonical_names())


@pytest.mark.parametrize("u", SIDES)
def test_the_printed_58_hangs_the_paper_geometry_on_a_spring_in_tension(u):
    """The paper's own geometry: the Sedan's arms with the seat P moved onto OA at l_P = |OP| (22), Q where it is.
    The printed (58), the derived one and virtual work (l_S from P = (l_P / l_L) A of the closure's states,
    central differences) for the wheel load N at K: the derived F_S = N / motion ratio > 0, the printed one is
    its negative."""
    from derive.model import frames

    N, h = 4000.0, 1e-4
    l_P = DESIGN.l_P
    lengths = []
    for dz in (-h, h):
        c = corner(u, dz)
        p = l_P * c["A"] / np.linalg.norm(c["A"])
        lengths.append(np.linalg.norm(c["Q"] - p))
    c = corner(u)
    p = l_P * c["A"] / np.linalg.norm(c["A"])
    t = (c["Q"] - p) / np.linalg.norm(c["Q"] - p)
    ratio = -(lengths[1] - lengths[0]) / (2 * h)
    F_L, _, _ = upright(c, [(c["K"], np.array([0.0, 0.0, N]))])
    o = closure.solve(SEDAN, 0.0, 0.0, u)
    values = {sym("theta_L"): o["theta_L"], sym("phi_L"): o["phi_L"], sym("theta_oa"): o["theta_oa"],
              sym("l_L"): np.linalg.norm(c["A"]), sym("l_P"): l_P, sym("lambda_S"): t[0], sym("mu_S"): t[1],
              sym("nu_S"): t[2], sym("X_L"): F_L[0], sym("Y_L"): F_L[1], sym("Z_L"): F_L[2]}
    derived = arms.paper_lower_arm(frames.lower_arm_frame())[3]
    for row, sense in ((derived, 1.0), (_printed(58), -1.0)):
        f_s = float(sympy.solve(row.xreplace({k: sympy.Float(float(v), 30) for k, v in values.items()}),
                                sym("F_S"))[0])
        assert f_s == pytest.approx(sense * N / ratio, rel=1e-6)


def test_section_4_4_records_hold_none_of_the_ocr_spellings_they_are_spared():
    """The OCR hazards of the paper (V for U, θ_bo for θ_bc, l_p / l_r for l_P / l_L, θ_B for θ_L) do not occur in
    the blocks of (55)-(62), which is why they need no fix; and every \\left has its \\right."""
    from derive.paper import arms as printed

    for r in printed.RECORDS:
        text = r.verbatim
        for spelling in ("X_V", "Y_V", "M_V", "l_V", "_V", r"\theta_{bo}", "l_p", "l_r", r"\theta_B", r"\theta_{ao}"):
            assert spelling not in text, (r.number, spelling)
        assert text.count(r"\left") == text.count(r"\right")
        assert not r.fixes
