"""§4.3: the kingpin part's balances (49)-(54) on a real corner, both wheels.

The Chrono Sedan's corner from the closure; a load on the tyre's contact centre E carried to the spindle by the
wheel's own free body (static, massless: the spindle's force on the wheel is minus the road's, its moment minus
the road force's moment about K); the six equations of ``derive.model.kingpin.upright_equilibrium`` solved for
the six unknowns with NumPy; then the upright's free body summed again in plain NumPy in BODY axes, about the
origin O (not A): forces and r × F must vanish.  The signs are then checked against what the levers predict.
"""
from __future__ import annotations

import functools

import numpy as np
import pytest
import sympy

import frontwheel as fw
from frontwheel import closure, geometry

from derive.model import kingpin
from derive.model.sides import u as U

RTOL = 1e-9


@functools.lru_cache(maxsize=None)
def _linear_system():
    """(inputs) -> (A 6x6 in the unknowns, B 6x5 in the given forces and moments), lambdified from the model
    function with every point and matrix entry a symbol."""
    k, b, h, t = (sympy.Matrix(3, 1, sympy.symbols(f"{n}0:3", real=True)) for n in "kbht")
    mats = [sympy.Matrix(3, 3, sympy.symbols(f"{n}0:9", real=True)) for n in ("mK", "mr", "mL", "mU")]
    rows = kingpin.upright_equilibrium(k, b, h, t, *mats, u=U)
    a = sympy.Matrix(6, 6, lambda i, j: sympy.expand(rows[i]).coeff(kingpin.UNKNOWNS[j]))
    g = sympy.Matrix(6, 5, lambda i, j: sympy.expand(rows[i]).coeff(kingpin.GIVEN[j]))
    rest = sympy.expand(rows - a * sympy.Matrix(kingpin.UNKNOWNS) - g * sympy.Matrix(kingpin.GIVEN))
    assert rest == sympy.zeros(6, 1), "the balance is linear in the forces and moments"
    args = [*k, *b, *h, *t, *[e for m in mats for e in m], U]
    return sympy.lambdify(args, a, "numpy"), sympy.lambdify(args, g, "numpy")


def _corner(side, travel=0.0, rack=0.0):
    g = geometry.example("sedan")
    s = closure.solve(g, travel, rack, side)
    assert bool(s.ok)
    m = {"K": fw.kingpin_frame(s.lam, s.theta_K), "r": fw.wheel_frame(s.alpha, s.sigma, side),
         "L": fw.lower_arm_frame(s.theta_L, s.phi_L, s.theta_oa), "U": fw.upper_arm_frame(s.theta_U, s.phi_U, s.theta_bc)}
    m = {n: np.asarray(v, dtype=float).reshape(3, 3) for n, v in m.items()}
    pts = {n: np.asarray(getattr(s, n), dtype=float).reshape(3) for n in "ABHIKE"}
    return s, m, pts


def _wheel_free_body(m, pts, f_road, at="E"):
    """The spindle's force (X_r, Y_r, Z_r) and moments (M_Wx(r), M_Wz(r)) on the wheel, wheel axes, own coordinate
    sense, for a force ``f_road`` (body axes) at E (or at the wheel centre K) on a static, massless wheel.  The
    bearing carries no moment about the spin axis (no brake or drive torque, as in the paper), so a force at E
    must have none about it: no longitudinal force at the contact centre."""
    f_r = -m["r"] @ f_road
    m_w = -m["r"] @ np.cross(pts[at] - pts["K"], f_road)
    assert abs(m_w[1]) <= 1e-9 * np.linalg.norm(f_road)  # no moment about the spin axis
    return np.array([f_r[0], f_r[1], f_r[2], m_w[0], m_w[2]])


def _in_body_axes(load, m):
    """A load given as (along the wheel's heading on the ground, across it (outward: the spindle's horizontal
    direction), vertical) in body axes; for a wheel straight ahead these are body x, y, z."""
    y = m["r"][1] * np.array([1.0, 1.0, 0.0])
    y /= np.linalg.norm(y)
    x = np.cross(y, [0.0, 0.0, 1.0])
    return load[0] * x + load[1] * y + load[2] * np.array([0.0, 0.0, 1.0])


def solve_upright(side, f_road, travel=0.0, rack=0.0, u_equations=None, at="E", moment_sense=1.0):
    """The six unknowns (X_L, Y_L, Z_L, X_U, Y_U, F_I) for a road force at E, and the corner."""
    s, m, pts = _corner(side, travel, rack)
    a_of, g_of = _linear_system()
    k, b, h = (m["K"] @ (pts[n] - pts["A"]) for n in "KBH")
    t_i = (pts["I"] - pts["H"]) / np.linalg.norm(pts["I"] - pts["H"])
    args = [*k, *b, *h, *t_i, *m["K"].ravel(), *m["r"].ravel(), *m["L"].ravel(), *m["U"].ravel(),
            side if u_equations is None else u_equations]
    given = _wheel_free_body(m, pts, _in_body_axes(f_road, m), at)
    g_eq = given * np.array([1.0, 1.0, 1.0, moment_sense, moment_sense])  # (a wrong sense, to show it is caught)
    x = np.linalg.solve(np.asarray(a_of(*args), dtype=float), -np.asarray(g_of(*args), dtype=float) @ g_eq)
    return x, given, m, pts, (k, b, h)


def free_body_residuals(x, given, m, pts):
    """Plain NumPy: the upright's forces and moments about O in body axes (relative residuals)."""
    t_i = (pts["I"] - pts["H"]) / np.linalg.norm(pts["I"] - pts["H"])
    forces = [(pts["K"], -m["r"].T @ given[:3]), (pts["A"], m["L"].T @ x[:3]),
              (pts["B"], m["U"].T @ np.array([x[3], x[4], 0.0])), (pts["H"], x[5] * t_i)]
    spindle_moment = -m["r"].T @ np.array([given[3], 0.0, given[4]])
    f = sum(v for _, v in forces)
    mo = sum(np.cross(p, v) for p, v in forces) + spindle_moment
    scale = max(np.linalg.norm(v) for _, v in forces)
    lever = max(np.linalg.norm(p) for p, _ in forces)
    return np.linalg.norm(f) / scale, np.linalg.norm(mo) / (scale * lever)


# (force along the wheel's heading, across it, vertical; where it acts): at the contact centre E, or, for a
# longitudinal pull (which at E would need a brake torque), at K
LOADS = {"vertical": ([0.0, 0.0, 4000.0], "E"), "lateral": ([0.0, 3000.0, 0.0], "E"),
         "longitudinal": ([-1500.0, 300.0, 200.0], "K"), "combined": ([0.0, -2500.0, 5000.0], "E")}


@pytest.mark.parametrize("side", [1.0, -1.0])
@pytest.mark.parametrize("load", sorted(LOADS))
@pytest.mark.parametrize("state", [(0.0, 0.0), (0.05, 0.02), (-0.04, -0.03)])
def test_the_solved_upright_is_in_equilibrium_in_body_axes(side, load, state):
    x, given, m, pts, (k, b, h) = solve_upright(side, LOADS[load][0], *state, at=LOADS[load][1])
    assert np.allclose(b[:2], 0.0, atol=1e-12) and b[2] > 0  # B on the kingpin axis, above A
    force, moment = free_body_residuals(x, given, m, pts)
    assert force < RTOL and moment < RTOL, (force, moment)


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_the_free_body_sum_catches_a_wrong_spindle_moment_sense(side):
    """Solved with the spindle's moment entering with the other sense (+u M_W, the moment on the wheel rather than
    its reaction on the kingpin part), the upright is not in equilibrium: the check can fail."""
    x, given, m, pts, _ = solve_upright(side, LOADS["combined"][0], moment_sense=-1.0)
    assert np.abs(given[3:]).max() > 100.0  # the load has a moment about K (C at E, below K)
    force, moment = free_body_residuals(x, given, m, pts)
    assert moment > 1e-3


def test_the_side_sign_is_a_common_factor_of_each_moment_row():
    """u multiplies every term of (52)-(54) (u (r × F) and -u m_K m_r^T M_W alike), so a moment row's sense
    does not change the solution: the right wheel solved with u = +1 in front of its moment rows (its frames and
    points unchanged) gives the same reactions, and the balance holds.  What the side changes is inside the
    frames and the points (u sin α, u α_K)."""
    right, given, m, pts, _ = solve_upright(-1.0, LOADS["combined"][0])
    also, _, _, _, _ = solve_upright(-1.0, LOADS["combined"][0], u_equations=1.0)
    assert np.allclose(right, also, rtol=1e-9, atol=1e-9 * np.abs(right).max())


@pytest.mark.parametrize("load", sorted(LOADS))
def test_mirror_images_have_the_same_own_frame_reactions(load):
    """The right corner is the left one's mirror image and the load is given in own axes (mirrored): every unknown,
    an own-frame force component, is even."""
    left, _, _, _, _ = solve_upright(1.0, LOADS[load][0], 0.03, 0.01, at=LOADS[load][1])
    right, _, _, _, _ = solve_upright(-1.0, LOADS[load][0], 0.03, -0.01, at=LOADS[load][1])  # rack to the right: the mirror of the left's
    assert np.allclose(left, right, rtol=1e-9, atol=1e-9 * np.abs(left).max())


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_a_vertical_load_is_carried_down_the_lower_arm_and_pushes_the_upper_joint_out(side):
    """N up at E, outboard of A: the lower arm holds the upright down at A (almost all of N: the upper arm's force
    lies in its nearly horizontal plane); the couple of N at E and the lower arm's force at A would turn the
    upright's top inward, so the upper arm pushes B outward along C -> B (Y_U > 0, compression), by about
    N (y_E - y_A) / (z_B - z_A)."""
    n = 4000.0
    x, given, m, pts, _ = solve_upright(side, [0.0, 0.0, n])
    lower = m["L"].T @ x[:3]
    assert lower[2] < -0.9 * n
    assert x[4] > 0
    lever = n * (pts["E"][1] - pts["A"][1]) / (pts["B"][2] - pts["A"][2])
    assert 0.7 * lever < (m["U"].T @ np.array([x[3], x[4], 0.0]))[1] < 1.3 * lever


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_a_lateral_force_behind_the_kingpin_loads_the_tie_rod_as_its_lever_predicts(side):
    """C outward at E, which lies behind the kingpin's ground point (positive trail): its moment about the
    kingpin axis turns the wheel's front inward; the tie rod, at H behind the axis, must hold it, so it is
    pulled: F_I > 0 (tension), and exactly F_I = -m_C / ((H - A) × t_I) · z_K, the only moments about the axis
    (A and B are on it)."""
    s, _, pts = _corner(side)
    assert s.trail > 0 and pts["H"][0] < pts["A"][0]  # the Sedan: positive trail, the tie rod behind the axis
    c = 3000.0
    x, given, m, pts, _ = solve_upright(side, [0.0, c, 0.0])
    axis = m["K"][2]
    t_i = (pts["I"] - pts["H"]) / np.linalg.norm(pts["I"] - pts["H"])
    m_c = np.cross(pts["E"] - pts["A"], [0.0, c, 0.0]) @ axis
    arm = np.cross(pts["H"] - pts["A"], t_i) @ axis
    assert m_c < 0 and arm > 0
    assert x[5] > 0
    assert x[5] == pytest.approx(-m_c / arm, rel=1e-9)
    # about -c * trail, the trail measured along the ground (the axis is close to vertical)
    assert -m_c == pytest.approx(c * float(s.trail), rel=0.1)


def test_a_physically_leftward_force_flips_the_tie_rod_on_the_right_wheel():
    """The same force to the vehicle's LEFT on both wheels (own y: +C left, -C right): outward on the left wheel,
    inward on the right, so the left tie rod is pulled and the right one pushed."""
    left, _, _, _, _ = solve_upright(1.0, [0.0, 3000.0, 0.0])
    right, _, _, _, _ = solve_upright(-1.0, [0.0, -3000.0, 0.0])
    assert left[5] > 0 > right[5]
    assert np.allclose(left, -right, rtol=1e-9, atol=1e-9 * np.abs(left).max())


def test_the_interface():
    """A (6, 1) column in the paper's order; at the paper's points no z_U force, (54) free of X_U, Y_U and of the
    lower arm's force."""
    eq = kingpin.paper_equilibrium()
    assert eq.shape == (6, 1)
    assert sym_free(eq[5], kingpin.X_U, kingpin.Y_U, kingpin.X_L, kingpin.Y_L, kingpin.Z_L)
    for row in eq[3:]:
        assert sym_free(row, kingpin.X_L, kingpin.Y_L, kingpin.Z_L)
    assert "Z_U" not in {s.name for s in eq.free_symbols}


def sym_free(expr, *symbols):
    e = sympy.expand(expr)
    return all(e.coeff(s) == 0 for s in symbols)


def test_49_to_54_are_shown_term_by_term(audit_records):
    """Each printed coefficient of (49)-(54) beside the derived one of its force or moment (direction component, or
    u (r × f) about the axis through A), compared at 200 points on both sides; what a row does not print has a
    derived coefficient of 0: the lower arm's force at A in (52)-(54) (A is on the axes), the upper arm's at B in
    (54) (B is on the kingpin), Y_r in (54) (along the spindle through K and J), the couples in the force rows."""
    by = {r["number"]: r for r in audit_records}
    unprinted = {}
    for n in range(49, 55):
        t = by[n]["terms"]
        assert t["kind"] == "coefficients" and t["moment"] == (n >= 52) and t["reference"] == "A"
        assert all(r["check"]["result"] == "pass" and r["check"]["points"] >= 200 for r in t["rows"]), n
        unprinted[n] = {r["symbol"] for r in t["rows"] if not r["printed"]}
    couples = {"M_{Wx(r)}", "M_{Wz(r)}"}
    assert unprinted == {49: couples, 50: couples, 51: couples, 52: {"X_L", "Y_L", "Z_L"}, 53: {"X_L", "Y_L", "Z_L"},
                         54: {"X_L", "Y_L", "Z_L", "X_U", "Y_U", "Y_r"}}
    arm_K = next(r["arm"] for r in by[52]["terms"]["rows"] if r["symbol"] == "X_r")
    assert [a["latex"] for a in arm_K] == [r"- l_K u(l, r) \sin \alpha_K \sin \varepsilon",
                                           r"l_K \sin \varepsilon \cos \alpha_K", r"l_J - l_K \cos \varepsilon"]
