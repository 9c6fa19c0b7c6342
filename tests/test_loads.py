"""The member loads (frontwheel.loads): every free body in equilibrium by plain NumPy sums in body axes, the
whole corner against the body's reactions, the spring and tie-rod forces against an independent virtual-work
computation from the closure's generated Jacobian, the rank of singular states, the mirror rule and the
physical senses."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import frontwheel as fw
from frontwheel import _linkage, closure, geometry, loads

SEDAN = geometry.example("sedan")
W_W = 24.7 * loads.G  # the Sedan's tyre and wheel (Chrono: 11.5 kg + 13.2 kg)


def states(side, g=SEDAN, n=7):
    """A grid of travel and steering; the right wheel's the mirror image of the left's (the rack moves to the
    vehicle's left, + on both sides: mirrored, it moves the other way)."""
    travel, rack = np.meshgrid(np.linspace(-0.06, 0.06, n), np.linspace(-0.03, 0.03, n), indexing="ij")
    st = closure.solve(g, travel.ravel(), side * rack.ravel(), side)
    assert np.all(st.ok)
    return st


def road_forces(st, fz, fy, rolling=0.0):
    """The road's force on the tyre in the side's xyz (the road is the body's xy plane, the travel
    straight ahead): N up, C to the vehicle's left (own y times u), R rearward."""
    u = np.asarray(st.side)
    fz, fy, rolling = np.broadcast_arrays(fz, fy, rolling)
    return np.stack([-rolling * np.ones_like(u), u * fy, fz * np.ones_like(u)], axis=-1)


def loaded(side, fz=3500.0, fy=1200.0, rolling=60.0, g=SEDAN):
    st = states(side, g)
    n = st.alpha.shape[0]
    rng = np.random.default_rng(7 if side > 0 else 8)
    fz = rng.uniform(1000.0, 6000.0, n) if fz is None else np.full(n, fz)
    fy = rng.uniform(-3000.0, 3000.0, n) if fy is None else np.full(n, fy)
    f = loads.spindle_loads(g, st, fz, fy, rolling=rolling, wheel_weight=W_W)
    return st, fz, fy, rolling, f, loads.solve(g, st, f)


def frames(st):
    return (fw.lower_arm_frame(st.theta_L, st.phi_L, st.theta_oa), fw.upper_arm_frame(st.theta_U, st.phi_U, st.theta_bc),
            fw.wheel_frame(st.alpha, st.sigma, st.side))


def spindle_on_wheel(st, f):
    """The spindle's force on the wheel and its moment in the own coordinate sense, in xyz."""
    _, _, m_r = frames(st)
    F = np.einsum("...ji,...j->...i", m_r, np.stack([f["X_r"], f["Y_r"], f["Z_r"]], -1))
    M = np.einsum("...ji,...j->...i", m_r, np.stack([f["M_Wx_r"], 0 * f["X_r"], f["M_Wz_r"]], -1))
    return F, M


def assert_balanced(total, terms, what):
    """A sum of forces or moments vanishes to 1e-9 of the sizes of its terms."""
    size = sum(np.linalg.norm(t, axis=-1) for t in terms)
    err = np.linalg.norm(total, axis=-1) / size
    assert err.max() <= 1e-9, f"{what}: out of balance by {err.max():.2e} of its terms"


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_every_free_body_is_in_equilibrium_in_body_axes(side):
    st, fz, fy, rolling, f, ld = loaded(side, fz=None, fy=None)
    assert np.all(ld.ok) and np.all(ld.rank == 15)
    m_L, m_U, m_r = frames(st)
    road = road_forces(st, fz, fy, rolling)
    weight = np.zeros_like(road)
    weight[:, 2] = -W_W
    F_sp, M_sp = spindle_on_wheel(st, f)
    E, K = np.asarray(st.E), np.asarray(st.K)
    # the wheel: road, weight, spindle; moments about K along x_r and z_r (its spin about y_r is (38)'s)
    assert_balanced(road + weight + F_sp, [road, weight, F_sp], "wheel forces")
    m_wheel = np.cross(E - K, road) + M_sp
    m_wheel_r = np.einsum("...ij,...j->...i", m_r, m_wheel)[:, [0, 2]]
    size = np.linalg.norm(np.cross(E - K, road), axis=-1) + np.linalg.norm(M_sp, axis=-1)
    assert (np.abs(m_wheel_r).max(axis=-1) / size).max() <= 1e-9, "wheel moments about x_r, z_r"
    # the kingpin part: -spindle at K, the arms at A and B, the tie rod at H, -spindle moment
    A, B, H, P = (np.asarray(st[n]) for n in "ABHP")
    q = geometry.describe(SEDAN).points["q"]
    c = geometry.describe(SEDAN).c
    terms_f = [-F_sp, ld.lower_ball_joint, ld.upper_ball_joint, ld.tie_rod]
    assert_balanced(sum(terms_f), terms_f, "kingpin part forces")
    terms_m = [np.cross(K, -F_sp), np.cross(A, ld.lower_ball_joint), np.cross(B, ld.upper_ball_joint),
               np.cross(H, ld.tie_rod), -M_sp]
    assert_balanced(sum(terms_m), terms_m, "kingpin part moments about O")
    # the lower arm: -(its force on the kingpin part) at A, the spring at P, the body at its axis (O)
    M_L = np.einsum("...ji,...j->...i", m_L, np.stack([0 * ld.M_L_p, ld.M_Ly_p, ld.M_L_p], -1))
    terms_f = [-ld.lower_ball_joint, ld.spring, ld.lower_pivot]
    assert_balanced(sum(terms_f), terms_f, "lower arm forces")
    terms_m = [np.cross(A, -ld.lower_ball_joint), np.cross(P, ld.spring), M_L]
    assert_balanced(sum(terms_m), terms_m, "lower arm moments about O")
    # the spring pushes P away from Q, with the force (66) gives it: compression positive
    np.testing.assert_allclose(ld.spring, ld.F_S[:, None] * (P - q) / np.linalg.norm(P - q, axis=-1)[:, None],
                               rtol=0, atol=1e-9 * np.abs(ld.F_S).max())
    # the upper arm: -(its force on the kingpin part) at B, the body at C
    M_U = np.einsum("...ji,...j->...i", m_U, np.stack([0 * ld.M_U, 0 * ld.M_U, ld.M_U], -1))
    terms_f = [-ld.upper_ball_joint, ld.upper_pivot]
    assert_balanced(sum(terms_f), terms_f, "upper arm forces")
    terms_m = [np.cross(B - c, -ld.upper_ball_joint), M_U]
    assert_balanced(sum(terms_m), terms_m, "upper arm moments about C")
    # the whole corner: road and weight against what the body, the spring and the tie rod give it
    ext = [road, weight, ld.lower_pivot, ld.upper_pivot, ld.spring, ld.tie_rod]
    assert_balanced(sum(ext), ext, "the whole corner's forces")
    # (the wheel's moment about its spin axis y_r, which no member carries, spins it up or down: (38))
    spin_axis = m_r[:, 1, :]
    spin = -np.sum(m_wheel * spin_axis, -1)[:, None] * spin_axis
    ext_m = [np.cross(E, road), np.cross(K, weight), M_L, np.cross(c, ld.upper_pivot), M_U, np.cross(P, ld.spring),
             np.cross(H, ld.tie_rod), spin]
    assert_balanced(sum(ext_m), ext_m, "the whole corner's moments about O")


def _derivatives(f, q, h=1e-3):
    """∂f/∂q_j by the five-point stencil (error ~h^4 f^(5), rounding ~ε/h): f of explicit kernels of q."""
    out = []
    for j in range(3):
        e = np.zeros(3)
        e[j] = h
        out.append((-f(q + 2 * e) + 8 * f(q + e) - 8 * f(q - e) + f(q - 2 * e)) / (12 * h))
    return np.stack(out, axis=-1)


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_spring_and_tie_rod_forces_agree_with_virtual_work(side):
    """Independent of (49)-(62): the work of the wheel's load on the upright over any virtual motion of the
    three unknowns q = (θ_oa, θ_bc, α_K) of the closure, plus the spring's F_S δl_S and the tie rod's
    -F_I δ|HI|, is balanced by the kingpin's length constraint alone:
    J_c^T (F_S, μ, -F_I) = -Q, with J_c the rows ∂l_S/∂q and the closure's generated Jacobian rows of |AB|
    and |HI|.  The upright's virtual displacement and rotation are differentiated from the generated
    kernels of K, H and the spindle as explicit functions of q."""
    g = SEDAN
    d = geometry.describe(g)
    st, fz, fy, rolling, f, ld = loaded(side, fz=None, fy=None)
    F_sp, M_sp = spindle_on_wheel(st, f)
    u = np.asarray(st.side)
    x_L = _linkage._arm_axis(d)
    basis0 = np.array([x_L, d.points["a"], np.cross(x_L, d.points["a"])])
    coef = np.linalg.solve(basis0.T, d.points["p"])
    q_body = d.points["q"]
    i_pts = np.asarray(st.I)
    geo = _linkage._geometry_args(d)
    wheel = _linkage._wheel_args(d)
    for n in range(len(u)):
        q0 = np.array([st.theta_oa[n], st.theta_bc[n], st.alpha_K[n]])

        def upright(q):
            w = fw.closure_wheel(*q, *wheel, u[n], g.wheel_radius)
            jo = fw.closure_joints(*q, d.theta_L, d.phi_L, d.l_L, d.c, d.theta_U, d.phi_U, d.l_U, d.l_G, d.l_GH,
                                   d.phi_kh, u[n])
            return np.concatenate([w[0], w[2], jo[2] - jo[0], w[0] - jo[0]])  # K, s, H - A, K - A

        dU = _derivatives(upright, q0)  # (12, 3)
        dK, ds, dHA, dKA = dU[0:3], dU[3:6], dU[6:9], dU[9:12]
        s, K, A, H = np.asarray(st.spindle)[n], np.asarray(st.K)[n], np.asarray(st.A)[n], np.asarray(st.H)[n]
        rel = [s, H - A, K - A]
        rates = [ds, dHA, dKA]
        # the upright's rotation per unit q_j: δr = ω × r for its three rigid vectors, by least squares
        omega = []
        for j in range(3):
            Mx = np.concatenate([-np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]]) for r in rel])
            rhs = np.concatenate([v[:, j] for v in rates])
            w, res, *_ = np.linalg.lstsq(Mx, rhs, rcond=None)
            assert np.linalg.norm(Mx @ w - rhs) <= 1e-9 * np.linalg.norm(rhs), "the upright moves as a rigid body"
            omega.append(w)
        omega = np.stack(omega, axis=-1)
        Q = -F_sp[n] @ dK - M_sp[n] @ omega  # the wheel's load on the upright: minus the spindle's on the wheel
        P = coef[0] * x_L + coef[1] * A + coef[2] * np.cross(x_L, A)
        dl = np.array([(P - q_body) @ (-np.cross(x_L, P)) / np.linalg.norm(P - q_body), 0.0, 0.0])
        jac = fw.closure_jacobian(*q0, *geo, i_pts[n], d.l_I, st.target[n], u[n])
        Jc = np.stack([dl, jac[1], jac[2]])
        F_S, mu, minus_F_I = np.linalg.solve(Jc.T, -Q)
        assert abs(F_S - ld.F_S[n]) <= 1e-9 * abs(F_S), (n, F_S, ld.F_S[n])
        assert abs(-minus_F_I - ld.F_I[n]) <= 1e-9 * abs(F_S), (n, -minus_F_I, ld.F_I[n])
        del mu


def test_mirror_image_corner_carries_the_same_own_frame_loads():
    """The right wheel with the lateral force mirrored (fy is left positive) is the left's mirror image: every
    member force in its own frame is the same."""
    st_l, st_r = states(1.0), states(-1.0)
    f_l = loads.spindle_loads(SEDAN, st_l, 4000.0, 1500.0, rolling=50.0, wheel_weight=W_W)
    f_r = loads.spindle_loads(SEDAN, st_r, 4000.0, -1500.0, rolling=50.0, wheel_weight=W_W)
    a, b = loads.solve(SEDAN, st_l, f_l), loads.solve(SEDAN, st_r, f_r)
    for n in loads.UNKNOWNS:
        np.testing.assert_allclose(b[n], a[n], rtol=0, atol=1e-9 * np.abs(a["F_S"]).max(), err_msg=n)


def test_a_wheel_at_rest_compresses_the_spring_and_the_arm_holds_the_upright_down():
    """The tyre's load pushes the wheel up; the spring, pushing the lower arm down at P, is compressed (F_S > 0)
    and the lower arm holds the kingpin part down at A (its force there points down); on both wheels."""
    for side in (1.0, -1.0):
        st = states(side)
        ld = loads.solve(SEDAN, st, loads.spindle_loads(SEDAN, st, 3500.0, wheel_weight=W_W))
        assert np.all(ld.F_S > 3500.0)  # the spring seat is inboard of A: the spring carries more than the load
        assert np.all(ld.lower_ball_joint[:, 2] < 0)
        assert np.all(ld.spring[:, 2] < 0)


def test_the_tie_rod_holds_the_lateral_force_s_moment_about_the_kingpin():
    """A lateral force to the vehicle's left alone, at the contact centre behind the kingpin's ground point (the
    Sedan's trail is positive), turns the wheel to the right about the kingpin (self-aligning: the physical moment
    u m about the upward axis is negative) on either wheel; the tie rod's force has the opposite moment."""
    for side in (1.0, -1.0):
        st = closure.solve(SEDAN, np.linspace(-0.06, 0.06, 9), 0.0, side)
        assert np.all(st.trail > 0)
        ld = loads.solve(SEDAN, st, loads.spindle_loads(SEDAN, st, 0.0, 2000.0))
        A, B, E, H, K = (np.asarray(st[n]) for n in "ABEHK")
        axis = (B - A) / np.linalg.norm(B - A, axis=-1)[:, None]
        road = road_forces(st, 0.0, 2000.0)
        # what the wheel passes to the upright: the road force's moment less its part about the spin axis (38)
        spin_axis = fw.wheel_frame(st.alpha, st.sigma, st.side)[:, 1, :]
        m = np.cross(E - K, road)
        m_road = np.sum((np.cross(K - A, road) + m - np.sum(m * spin_axis, -1)[:, None] * spin_axis) * axis, -1)
        m_tie = np.sum(np.cross(H - A, ld.tie_rod) * axis, -1)
        assert np.all(side * m_road < -10.0)
        np.testing.assert_allclose(m_tie, -m_road, rtol=1e-9)


def test_a_spring_without_lever_leaves_its_force_undetermined():
    """A spring whose line meets the lower arm's pivot axis has no lever about it: the rank is 14, and with the
    wheel loaded the balances cannot hold at all (every force NaN); unloaded, F_S and what it feeds are free and
    NaN, the upright's and the upper arm's forces determined (zero)."""
    d = geometry.describe(SEDAN)
    o = d.origin
    p = SEDAN.spring_arm
    g = dataclasses.replace(SEDAN, spring_body=p + 2.0 * (o - p) / np.linalg.norm(o - p) * 0.25)
    st = closure.solve(g, 0.0, 0.0, 1.0)
    loaded_ = loads.solve(g, st, loads.spindle_loads(g, st, 3000.0))
    assert loaded_.rank == 14 and not loaded_.ok and np.all(np.isnan([loaded_[n] for n in loads.UNKNOWNS]))
    assert "no static equilibrium" in loaded_.reason
    free = loads.solve(g, st, dict(X_r=0.0, Y_r=0.0, Z_r=0.0, M_Wx_r=0.0, M_Wz_r=0.0))
    assert free.rank == 14 and not free.ok
    det = dict(zip(loads.UNKNOWNS, free.determined))
    assert not det["F_S"] and np.isnan(free.F_S)
    for n in ("X_L", "Y_L", "Z_L", "X_U", "Y_U", "F_I", "X_U_p", "Y_U_p", "M_U"):
        assert det[n] and abs(free[n]) < 1e-6, n
    assert "F_S" in free.reason and "undetermined" in free.reason


def test_a_state_that_did_not_assemble_gives_no_loads():
    st = closure.solve(SEDAN, np.array([0.0, 5.0]), 0.0, 1.0)
    ld = loads.solve(SEDAN, st, loads.spindle_loads(SEDAN, st, 3000.0))
    assert ld.ok[0] and not ld.ok[1] and np.all(np.isnan([ld[n][1] for n in loads.UNKNOWNS]))
    assert ld.rank[1] == 0 and "did not assemble" in ld.reason[1]


def test_missing_spindle_loads_are_named():
    st = closure.solve(SEDAN, 0.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="M_Wz_r"):
        loads.solve(SEDAN, st, dict(X_r=0.0, Y_r=0.0, Z_r=0.0, M_Wx_r=0.0))


def test_the_quasi_static_corner_settles_where_the_spring_carries_the_load():
    for side in (1.0, -1.0):
        st, ld = loads.corner(SEDAN, np.array([2000.0, 3500.0, 5000.0]), np.array([0.0, 1500.0, -1500.0]), 0.0, side,
                              wheel_weight=W_W)
        assert np.all(ld.ok)
        push = SEDAN.spring_rate * (SEDAN.spring_free_length - np.asarray(st.spring_length))
        np.testing.assert_allclose(ld.F_S, push, rtol=1e-9)
        assert np.all(np.diff(st.wheel_travel[:1]) >= 0)
    st, ld = loads.corner(SEDAN, np.array([2000.0, 3500.0]), 0.0, 0.0, 1.0)
    assert st.wheel_travel[1] > st.wheel_travel[0]  # more load, more bump
    with pytest.raises(ValueError, match="spring rate"):
        loads.corner(dataclasses.replace(SEDAN, spring_rate=None), 3000.0)


def test_a_state_solved_for_another_geometry_is_refused(tmp_path):
    """A Sedan state with the HMMWV's geometry (or the Sedan's with another tyre radius) is refused by both
    spindle_loads and solve; an equal geometry built separately (read twice from one file, written to TOML and
    read back) is taken, and so is a state that went through pickle (as dask's workers send it)."""
    import pickle

    hmmwv = geometry.example("hmmwv")
    st = closure.solve(SEDAN, np.array([0.0, 0.02]), 0.0, 1.0)
    f = loads.spindle_loads(SEDAN, st, 3000.0)
    for other in (hmmwv, SEDAN.with_radius(0.33)):
        with pytest.raises(ValueError, match="state: solved for another geometry"):
            loads.spindle_loads(other, st, 3000.0)
        with pytest.raises(ValueError, match="state: solved for another geometry"):
            loads.solve(other, st, f)
    want = loads.solve(SEDAN, st, f).F_S
    path = tmp_path / "sedan.toml"
    geometry.write_toml(SEDAN, path)
    a, b = geometry.read_toml(path), geometry.read_toml(path)
    st_a = closure.solve(a, np.array([0.0, 0.02]), 0.0, 1.0)
    np.testing.assert_array_equal(loads.solve(b, st_a, loads.spindle_loads(b, st_a, 3000.0)).F_S, want)
    np.testing.assert_array_equal(loads.solve(geometry.example("sedan"), pickle.loads(pickle.dumps(st)), f).F_S, want)
    # what does not move the linkage does not make it another geometry: its name, its spring
    same = dataclasses.replace(SEDAN, name="mine", spring_rate=3e5)
    np.testing.assert_array_equal(loads.solve(same, st, f).F_S, want)


def test_a_dask_state_carries_its_geometry():
    da = pytest.importorskip("dask.array")
    st = closure.solve(SEDAN, da.from_array(np.array([0.0, 0.02]), chunks=1), 0.0, 1.0)
    for s in (st, st.compute()):
        with pytest.raises(ValueError, match="state: solved for another geometry"):
            loads.spindle_loads(geometry.example("hmmwv"), s, 3000.0)
    s = st.compute()
    np.testing.assert_array_equal(loads.solve(SEDAN, s, loads.spindle_loads(SEDAN, s, 3000.0)).F_S,
                                  loads.solve(SEDAN, closure.solve(SEDAN, np.array([0.0, 0.02]), 0.0, 1.0),
                                              loads.spindle_loads(SEDAN, s, 3000.0)).F_S)


def test_loads_pickle_and_copy_with_every_field():
    """A Loads, its lazy fields (the body-axes vectors, reason, determined, ...) not yet asked for, pickles (as a
    process pool or dask's workers send it) and copies, each copy with every field of the original, in the same
    order (pickling failed: a lazy field is a function local to solve); so does the corner's."""
    import copy
    import pickle

    st = closure.solve(SEDAN, np.array([0.0, 0.02]), 0.0, 1.0)
    for make in (lambda ld: pickle.loads(pickle.dumps(ld)), copy.copy, copy.deepcopy):
        for ld in (loads.solve(SEDAN, st, loads.spindle_loads(SEDAN, st, 3000.0)), loads.corner(SEDAN, 3000.0)[1]):
            other = make(ld)
            assert type(other) is loads.Loads and list(other.keys()) == list(ld.keys())
            for name in ld.keys():
                np.testing.assert_array_equal(np.asarray(other[name]), np.asarray(ld[name]), err_msg=name)
    assert list(ld.keys())[:3] == ["X_L", "Y_L", "Z_L"] and set(ld.keys()) == set(loads.OUTPUTS)


def _every_field(ld):
    return {name: ld[name] for name in ld.keys()}


def test_a_force_that_is_not_finite_is_a_states_own_reason_and_no_warning():
    """NaN or infinite road forces, wheel weight or spindle moments: that state is not ok, says so, and claims no
    rank and nothing determined; the others are as they would be alone; no RuntimeWarning escapes."""
    import warnings

    st = closure.solve(SEDAN, np.array([0.0, 0.02, 0.04, -0.02]), 0.0, 1.0)
    alone = loads.solve(SEDAN, st, loads.spindle_loads(SEDAN, st, 3000.0, 500.0, wheel_weight=W_W))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for kw in (dict(fz=np.array([3000.0, np.nan, 3000.0, np.inf])),
                   dict(fz=3000.0, fy=np.array([500.0, np.inf, 500.0, -np.inf])),
                   dict(fz=3000.0, wheel_weight=np.array([W_W, np.nan, W_W, np.inf])),
                   dict(fz=3000.0, rolling=np.array([0.0, np.nan, 0.0, np.inf])),
                   dict(fz=3000.0, camber_thrust=np.array([0.0, np.nan, 0.0, -np.inf]))):
            args = dict(dict(fy=500.0, wheel_weight=W_W), **kw)
            ld = loads.solve(SEDAN, st, loads.spindle_loads(SEDAN, st, **args))
            fields = _every_field(ld)
            np.testing.assert_array_equal(ld.ok, [True, False, True, False], err_msg=str(kw))
            assert ld.reason[0] == ld.reason[2] == "" and all("not finite" in ld.reason[k] for k in (1, 3)), ld.reason
            np.testing.assert_array_equal(ld.rank, [15, 0, 15, 0])
            assert ld.determined[[0, 2]].all() and not ld.determined[[1, 3]].any()
            for n in loads.UNKNOWNS:
                assert np.isnan(fields[n][[1, 3]]).all(), n
                if "rolling" not in kw and "camber_thrust" not in kw:
                    np.testing.assert_array_equal(fields[n][[0, 2]], alone[n][[0, 2]], err_msg=n)
        f = loads.spindle_loads(SEDAN, st, 3000.0)
        f["M_Wx_r"] = np.array([f["M_Wx_r"][0], np.nan, f["M_Wx_r"][2], f["M_Wx_r"][3]])
        ld = loads.solve(SEDAN, st, f)
        _every_field(ld)
        assert list(ld.ok) == [True, False, True, True] and "M_Wx_r" in ld.reason[1] and ld.rank[1] == 0
        # a single state, a scalar NaN
        one = closure.solve(SEDAN, 0.0, 0.0, 1.0)
        ld = loads.solve(SEDAN, one, loads.spindle_loads(SEDAN, one, 3000.0, wheel_weight=np.nan))
        _every_field(ld)
        assert not ld.ok and ld.rank == 0 and "not finite" in ld.reason and isinstance(ld.reason, str)
        # forces so large that a member force is beyond what a double holds
        ld = loads.solve(SEDAN, one, dict(X_r=1e308, Y_r=1e308, Z_r=-1e308, M_Wx_r=1e308, M_Wz_r=1e308))
        _every_field(ld)
        assert not ld.ok and ld.rank == 0 and "beyond" in ld.reason


def test_loads_of_the_wrong_sign_are_refused_as_the_command_line_refuses_them():
    """fz, rolling and wheel_weight ≥ 0 (the docstrings say so): a ValueError naming the argument, from the one
    validation the command line calls too, so that the two say the same."""
    st = closure.solve(SEDAN, 0.0, 0.0, 1.0)
    for kw, message in ((dict(fz=-1.0), "fz: the tyre's vertical load must be ≥ 0 N"),
                        (dict(fz=np.array([10.0, -5.0])), "fz: the tyre's vertical load must be ≥ 0 N .*got -5"),
                        (dict(fz=3000.0, rolling=-3.0), "rolling: must be a force ≥ 0 N, got -3"),
                        (dict(fz=3000.0, wheel_weight=-1.0), "wheel_weight: must be a force ≥ 0 N")):
        with pytest.raises(ValueError, match=message):
            loads.spindle_loads(SEDAN, st, **kw)
        if "rolling" in kw or "wheel_weight" in kw or np.ndim(kw["fz"]) == 0:
            with pytest.raises(ValueError, match=message):
                loads.corner(SEDAN, **kw)
    # the command line's names for them, and its own rule that they be finite
    with pytest.raises(ValueError, match="--rolling: must be a finite force ≥ 0 N, got nan"):
        loads.check_road_forces(rolling=np.nan, names={"rolling": "--rolling"}, finite=True)
    loads.check_road_forces(fz=np.array([0.0, np.nan]), rolling=np.inf, wheel_weight=0.0)  # a state's own reason


def _number(text, before, after):
    return float(text.split(before, 1)[1].split(after, 1)[0])


def test_a_load_beyond_what_the_linkage_carries_says_the_most_it_can_and_where():
    """The Sedan's spring law peaks near 255 mm of bump: a load above the peak is refused with the peak in newtons
    and its travel (not with a closure reason about an iterate far outside the stroke); the peak is the real limit
    (a load 0.5% below it settles, 0.5% above it does not) and at the travel given the spring carries it."""
    for side in (1.0, -1.0):
        st, ld = loads.corner(SEDAN, 40000.0, 0.0, 0.0, side)
        assert not ld.ok and isinstance(ld.reason, str)
        assert "more than the linkage can carry" in ld.reason and "travel target" not in ld.reason, ld.reason
        most, at = _number(ld.reason, "at most ", " N"), 1e-3 * _number(ld.reason, " N, at ", " mm")
        assert 30000 < most < 30600 and 0.245 < at < 0.265, ld.reason
        assert loads.corner(SEDAN, 0.995 * most, 0.0, 0.0, side)[1].ok
        assert "more than the linkage can carry" in loads.corner(SEDAN, 1.005 * most, 0.0, 0.0, side)[1].reason
        at_peak = closure.solve(SEDAN, at, 0.0, side)
        need = loads.solve(SEDAN, at_peak, loads.spindle_loads(SEDAN, at_peak, most)).F_S
        push = SEDAN.spring_rate * (SEDAN.spring_free_length - at_peak.spring_length)
        assert abs(need - push) < 1e-3 * push
        assert st.ok and abs(st.wheel_travel) < 0.3  # the last iterate that assembled, within the stroke
    # a spring so long that it pushes the unloaded wheel past its rebound: the least it carries
    st, ld = loads.corner(SEDAN, 0.0, free_length=0.7)
    assert not ld.ok and "less than the linkage carries" in ld.reason and "at least" in ld.reason, ld.reason


def test_a_corner_out_of_iterations_says_so():
    """3300 N is carried at 27.2 mm; with two iterations the corner has not converged, which is what it says."""
    st, ld = loads.corner(SEDAN, 3300.0)
    assert ld.ok and st.wheel_travel == pytest.approx(0.0272, abs=1e-4)
    st, ld = loads.corner(SEDAN, 3300.0, max_iterations=2)
    assert not ld.ok and ld.reason.startswith("not converged in 2 iterations"), ld.reason
    assert "cannot carry" not in ld.reason and st.wheel_travel == pytest.approx(0.0272, abs=1e-3)


def test_a_corner_input_that_is_not_finite_is_a_states_own_reason():
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        st, ld = loads.corner(SEDAN, np.nan)
        assert not ld.ok and np.isnan(st.wheel_travel) and isinstance(ld.reason, str) and "fz = nan" in ld.reason
        st, ld = loads.corner(SEDAN, np.array([3000.0, np.nan, 3000.0]), wheel_weight=np.array([0.0, 0.0, np.inf]))
        assert list(ld.ok) == [True, False, False] and np.isnan(st.wheel_travel[1:]).all()
        assert ld.reason[0] == "" and "fz = nan" in ld.reason[1] and "wheel_weight = inf" in ld.reason[2]
        assert st.wheel_travel[0] == loads.corner(SEDAN, 3000.0)[0].wheel_travel


@pytest.mark.parametrize("kw,message", [(dict(spring_rate=-1.0), "spring_rate must be"),
                                        (dict(spring_rate=1e300), "spring_rate must be"),
                                        (dict(free_length=np.nan), "free_length must be"),
                                        (dict(tolerance=0.0), "tolerance"), (dict(tolerance=np.nan), "tolerance"),
                                        (dict(max_iterations=0), "max_iterations"),
                                        (dict(max_iterations=2.5), "max_iterations")])
def test_corner_arguments_wrong_for_the_whole_call_are_a_value_error_naming_them(kw, message):
    with pytest.raises(ValueError, match=message):
        loads.corner(SEDAN, 3000.0, **kw)


def test_camber_thrust_acts_along_the_wheels_own_lateral_axis_and_fy_along_body_y():
    """What spindle_loads' docstring says of the two lateral forces: fy along body y whatever the steer, S_C normal
    to the wheel's heading on the road (turned with it); the spindle holds the wheel against each."""
    assert "the wheel's own lateral axis on the road" in " ".join(loads.spindle_loads.__doc__.split())
    for side in (1.0, -1.0):
        st = closure.solve(SEDAN, 0.02, side * 0.02, side)
        m_r = fw.wheel_frame(st.alpha, st.sigma, st.side)
        alpha_R = fw.ground_steer_angle(st.alpha, st.sigma, 0.0, 0.0, side)  # the wheel's heading on the road
        heading = np.array([np.cos(alpha_R), side * np.sin(alpha_R), 0.0])
        assert abs(alpha_R) > np.radians(5)
        for kw, along in ((dict(fy=1000.0), np.array([0.0, side, 0.0])),
                          (dict(camber_thrust=1000.0), np.array([-side * heading[1], side * heading[0], 0.0]))):
            f = loads.spindle_loads(SEDAN, st, 0.0, **dict(dict(fy=0.0), **kw))
            spindle = m_r.T @ np.array([f["X_r"], f["Y_r"], f["Z_r"]])  # on the wheel, xyz of the side
            np.testing.assert_allclose(-spindle, 1000.0 * along, atol=1e-9)


def test_the_moment_about_the_spin_axis_the_free_bearing_drops_is_the_size_the_docstring_says():
    """spindle_loads' docstring gives the size of the road force's moment about the spin axis that no member
    carries (the wheel turns freely on its bearing): measured here as it says (fy = 3 kN, fz = 3300 N, ±80 mm of
    travel, the Sedan at up to 20 mm of rack, the HMMWV at up to 20° of Pitman arm, both sides)."""
    doc = " ".join(loads.spindle_loads.__doc__.split())
    for g, steer, words in ((SEDAN, np.linspace(-0.02, 0.02, 41), "N m on the Sedan"),
                            (geometry.example("hmmwv"), np.radians(np.linspace(-20, 20, 41)), "N m on the HMMWV")):
        said = float(doc.split(words)[0].split()[-1])
        for side in (1.0, -1.0):
            t, s = np.meshgrid(np.linspace(-0.08, 0.08, 17), steer, indexing="ij")
            st = closure.solve(g, t.ravel(), side * s.ravel(), side, rates=False)
            assert np.all(st.ok)
            road = road_forces(st, 3300.0, 3000.0)
            spin = np.sum(np.cross(np.asarray(st.E) - np.asarray(st.K), road) * np.asarray(st.spindle), -1)
            assert round(np.abs(spin).max()) == said, (words, np.abs(spin).max())
            # and none of it reaches the upright: the spindle's moments have no part about the spin axis
            f = loads.spindle_loads(g, st, 3300.0, 3000.0)
            assert "M_Wy_r" not in f
