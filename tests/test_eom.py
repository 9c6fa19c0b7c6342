"""The equations of motion of one wheel system (derive/model/eom.py, the generated eom_* kernels, frontwheel.motion):
body fixed, no slip; the steering held (q = z_k, φ_W) or free with a compliant tie rod (q = z_k, α_K, φ_W).

What each test proves:

* ``test_the_paper_balances_and_the_kernels_agree``: the two derivations, the paper's (the wheel's Newton-Euler
  (34)-(39) with the massless linkage's member-load balances (49)-(62) (frontwheel.loads.solve), the spring law (66),
  the tie rod's law and the free bearing (38)) and Lagrange's (the generated kernels), give the same accelerations,
  to 1e-12 of the largest acceleration of their unit, at random states over the stroke with random rates and spins,
  damper and tyre damping on, both steering modes.  The balances here are evaluated from derive's own expressions
  of the wheel's motion (a straight-line program, derive.program), the member loads from the runtime.
* ``test_the_static_corner_is_a_fixed_point``: at ``WheelSystem.static`` (``loads.corner``'s state; with the tie rod
  compliant, its stretch under the static tie-rod force found too) the accelerations vanish (≤ 1e-9 in m/s² and
  rad/s² per g); 1 mm off it they do not.
* ``test_energy_is_conserved``: damper and tyre damping off, no input, 2 s of free motion from 30 mm of bump off the
  static state with the wheel spinning at 30 rad/s: T + V constant to 1e-9 of the energy the displacement puts in.
* ``test_the_jacobian_is_central_differences``: the generated exact A, B equal central differences of the nonlinear
  right-hand side to 1e-6 relative, at the static state and at moving states (dampers on), both steering modes.
* ``test_the_spring_and_contact_rates_are_the_closures``: the linear model's output rows use dl_S/dz_k and dz_E/dz_k,
  which equal the closure's motion ratio and its contact centre's rate.
* ``test_the_gyroscopic_moments_are_the_angular_momentums_rate``: the kernels of (41)-(48) equal the gyroscopic
  part of a spinning wheel's dH/dt on the Sedan's knuckle under steering, body roll or both (central differences in
  time of its orientation, nothing of derive's), to 1e-9; with both, once the cross terms the paper's sum leaves out
  are added.
* ``test_the_right_wheel_system_mirrors_the_left``: the right corner (u = -1, in its own axes, its rack the other
  way) moves as the left's mirror image through u(l, r): static state, rates, Jacobian, a road step, modes.
* ``test_the_hop_frequency_is_mujocos`` and ``test_the_road_step_response_is_mujocos``: against the independent
  MuJoCo corner (reference/mujoco_corner.py) with the same parameters: the wheel-hop frequency of the linear model
  to 0.5 %, the 20 mm road step's wheel-centre height and spring length to 1 % of their peak over 1 s.
"""
from __future__ import annotations

import functools
import os

import numpy as np
import pytest
import sympy

from frontwheel import closure, geometry, loads, motion
from frontwheel.model import Corner

G = 9.81  # m/s^2, MuJoCo's default (reference.mujoco_corner.Parameters)
FZ = 3319.047  # N: the reference's design tyre load of the Sedan
SPINDLE = ("X_r", "Y_r", "Z_r", "M_Wx_r", "M_Wz_r")
# the parameters and the corner's geometry the balances take (their symbols' names)
FIXED = ("theta_L", "phi_L", "l_L", "x_c", "y_c", "z_c", "theta_U", "phi_U", "l_U", "l_B", "l_J", "l_K", "eps", "d_JK",
         "l_G", "l_GH", "phi_kh", "x_i", "y_i", "z_i", "l_I", "x_p_L", "y_p_L", "z_p_L", "x_q", "y_q", "z_q", "r",
         "W_W", "g", "J_W", "J_W_p", "k_S", "c_S", "l_s0", "k_Tv", "c_Tv", "k_I", "u")


@pytest.fixture(scope="module")
def sedan():
    return Corner(geometry.example("sedan"))


# --- the paper's balances, from derive's expressions ---------------------------------------------------------------

@functools.lru_cache(maxsize=None)
def balances_program():
    """A NumPy function of (x, ẋ, ẍ, φ̇_W, φ̈_W, z_road, ż_road, N, the parameters, the corner's geometry and side)
    giving the spindle's force F and moment M on the wheel (the balances (34)-(39), ``eom.wheel_balance``), the
    spring law's F_S (66), the tie rod's F_I, s, Δ_v, Δ̇_v, and the closure's J (3 x 3) and ∂²r/∂x² (3 x 3 x 3)."""
    from derive.model import eom
    from derive.program import Program, function
    from derive.symbols import sym

    force, moment = eom.wheel_balance()
    f_s, _, _ = eom.spring()
    f_i, _ = eom.tie_rod()
    d_v, d_v_dot = eom.tyre_deflection()
    s = eom.wheel_kinematics()["s"]
    exprs = [*force, *moment, f_s, f_i, *s, d_v, d_v_dot]
    prog = Program("b")
    base, res = eom.closure_values()
    vals = prog.add([*base.values(), *res])
    value, rows = dict(zip(base, vals)), vals[len(base):]
    for x in eom.X:
        prog.direction(x, {x: 1})

    def of(v, variables):
        for x in variables:
            v = prog.d(v, x)
        return v

    sub = {ph: of(value[prim], variables) for ph, (prim, variables) in eom.stands_for(exprs).items()}
    jac = [of(rows[i], (eom.X[j],)) for i in range(3) for j in range(3)]
    hess = [of(rows[i], (eom.X[j], eom.X[k])) for i in range(3) for j in range(3) for k in range(3)]
    outs = prog.add([e.xreplace(sub) for e in exprs]) + jac + hess
    fixed = [sym(n) for n in FIXED]
    inputs = [*eom.X, *eom.XD, *eom.XDD, eom.PHI_D, eom.PHI_DD, eom.Z_ROAD, eom.Z_ROAD_D, sym("N"), *fixed]
    return function(inputs, prog.needed(outs), outs, "numpy"), FIXED


def fixed_values(ws):
    """The corner's and the parameters' values in the order ``balances_program`` takes them."""
    d = ws.corner.paper
    values = dict(ws.values, theta_L=d.theta_L, phi_L=d.phi_L, l_L=d.l_L, theta_U=d.theta_U, phi_U=d.phi_U, l_U=d.l_U,
                  l_B=d.l_B, l_J=d.l_J, l_K=d.l_K, eps=d.eps, d_JK=d.spindle_offset, l_G=d.l_G, l_GH=d.l_GH,
                  phi_kh=d.phi_kh, l_I=d.l_I, r=ws.corner.hardpoints.wheel_radius, u=1.0)
    for name, xyz in (("c", d.c), ("i", ws.inner), ("p_L", d.p_L), ("q", d.points["q"])):
        values.update({f"{a}_{name}": float(v) for a, v in zip("xyz", xyz)})
    return [values[n] for n in balances_program()[1]]


def wheel_axes(s):
    """m_r of (4) for the left wheel from its spindle s: x_r horizontal along s × z, y_r = s, z_r = x_r × y_r."""
    x_r = np.cross(s, [0.0, 0.0, 1.0])
    x_r /= np.linalg.norm(x_r)
    return np.array([x_r, s, np.cross(x_r, s)])


def balances(ws, y, u, fields, road_moment=True):
    """(M, f) of M q̈ = f from the paper's balances at state y, inputs u: the rows F_S(balances) = F_S(66),
    [F_I(balances) = F_I(tie rod's law),] s · M_spindle = 0 ((38): the free bearing), linear in q̈."""
    fn, _ = balances_program()
    fixed = fixed_values(ws)
    nq = ws.n_coordinates
    q, qd, phd = y[:nq], y[nq:2 * nq], y[2 * nq]
    x = ws.closure_angles(*q)
    zero = np.zeros(3)
    out = np.array(fn(*x, *zero, *zero, phd, 0.0, *u, 0.0, *fixed), dtype=float)
    jac, hess = out[13:22].reshape(3, 3), out[22:49].reshape(3, 3, 3)
    bq = np.array([[1.0], [0.0], [0.0]]) if nq == 1 else np.array([[1.0, 0.0], [0.0, 0.0], [0.0, 1.0]])
    if nq == 2:
        jac[2], hess[2] = (0.0, 0.0, 1.0), 0.0
    g_ = np.linalg.solve(jac, bq)
    xd = g_ @ qd
    h = -np.linalg.solve(jac, np.einsum("ijk,j,k->i", hess, xd, xd))
    unit = np.eye(5)
    ld = loads.solve(ws.corner, fields, {n: unit[:, j] for j, n in enumerate(SPINDLE)})
    weights = [np.asarray(ld.F_S, float)] + ([np.asarray(ld.F_I, float)] if nq == 2 else [])
    rows, laws = [], None
    for k in range(nq + 2):  # q̈ = 0, then each unit acceleration
        acc = np.zeros(nq + 1)
        if k:
            acc[k - 1] = 1.0
        xdd = g_ @ acc[:nq] + h
        o = np.array(fn(*x, *xd, *xdd, phd, acc[nq], *u, 0.0, *fixed), dtype=float)
        n = max(0.0, ws.values["k_Tv"] * o[11] + ws.values["c_Tv"] * o[12])
        o = np.array(fn(*x, *xd, *xdd, phd, acc[nq], *u, n, *fixed), dtype=float)
        m_r = wheel_axes(o[8:11])
        mom = o[3:6] if road_moment else o[3:6] + np.cross(fields["E"] - fields["K"], [0.0, 0.0, n])
        f_r, m_w = m_r @ o[0:3], m_r @ mom
        spindle = np.array([f_r[0], f_r[1], f_r[2], m_w[0], m_w[2]])
        rows.append(np.array([w @ spindle for w in weights] + [o[8:11] @ o[3:6]]))
        laws = np.array([o[6]] + ([o[7]] if nq == 2 else []) + [0.0])
    m = np.column_stack([r - rows[0] for r in rows[1:]])
    return m, laws - rows[0]


def state_fields(ws, q):
    """The closure's fields at coordinates q (the member loads' state)."""
    from frontwheel import _linkage

    x = ws.closure_angles(*q)
    fields = {k: np.array(v) for k, v in _linkage._outputs(ws.corner, x, ws.inner, q[0], 1.0).items()}
    fields.update(theta_oa=x[0], theta_bc=x[1], alpha_K=x[2])
    return fields


@pytest.mark.parametrize("steering", motion.STEERING)
def test_the_paper_balances_and_the_kernels_agree(sedan, steering):
    ws = motion.WheelSystem(sedan, steering, tyre_damping=500.0)
    rng = np.random.default_rng(7)
    worst = 0.0
    for travel in rng.uniform(-0.07, 0.07, 6):
        z = ws.z_design + travel
        q = (z,) if steering == "held" else (z, float(ws.closure_angles(z)[2]) + rng.uniform(-0.01, 0.01))
        qd = rng.uniform(-1.5, 1.5, len(q))
        y = np.array([*q, *qd, rng.uniform(-100.0, 100.0)])
        fields = state_fields(ws, q)
        u = np.array([float(fields["E"][2]) + rng.uniform(0.0, 0.04), rng.uniform(-1.0, 1.0)])  # in contact
        a1 = np.linalg.solve(*balances(ws, y, u, fields))
        a2 = ws.accelerations(y, u)
        # each against the largest acceleration of its unit (the travel's; the rotations')
        scale = np.array([abs(a2[0])] + [np.abs(a2[1:]).max()] * (len(a2) - 1))
        worst = max(worst, float(np.max(np.abs(a1 - a2) / np.maximum(scale, 1.0))))
    assert worst < 1e-12, worst


def test_the_balances_fail_without_the_road_forces_moment(sedan, monkeypatch):
    """The comparison can fail: the balances with the tyre's normal force moved to the wheel centre (its moment about
    K dropped) do not give the kernels' accelerations."""
    ws = motion.WheelSystem(sedan)
    z = ws.z_design + 0.02
    fields = state_fields(ws, (z,))
    y, u = np.array([z, 0.5, 40.0]), np.array([float(fields["E"][2]) + 0.02, 0.0])
    m, f = balances(ws, y, u, fields)
    a_ok = np.linalg.solve(m, f)
    assert np.allclose(a_ok, ws.accelerations(y, u), rtol=1e-12)
    wrong = np.linalg.solve(*balances(ws, y, u, fields, road_moment=False))
    assert np.max(np.abs(wrong - a_ok) / np.maximum(np.abs(a_ok), 1.0)) > 1e-3


@pytest.mark.parametrize("steering", motion.STEERING)
def test_the_static_corner_is_a_fixed_point(sedan, steering):
    ws = motion.WheelSystem(sedan, steering)
    op = ws.static(FZ)
    a = ws.accelerations(op.y, op.u, op.x)
    assert np.all(np.abs(a) / ws.parameters.gravity < 1e-9), a
    off = op.y.copy()
    off[0] += 1e-3
    assert abs(ws.accelerations(off, op.u)[0]) / ws.parameters.gravity > 1e-3


def energy(ws, y, u):
    """T + V [J]: T = ½ q̇ᵀ M q̇ (M is T's Hessian in the rates), V = ½ k_S (l_S - l_S(0))² + W_W z_k (the wheel
    centre's height: K carries the weight) + ½ k_Tv Δ_v² in contact [+ ½ k_I (|HI| - l_I)²]."""
    from frontwheel import _linkage

    nq = ws.n_coordinates
    q = y[:nq]
    x = ws.closure_angles(*q)
    m, _ = ws.mass_forcing(y, u, x)
    qd = np.append(y[nq:2 * nq], y[2 * nq])
    o = _linkage._outputs(ws.corner, x, ws.inner, q[0], 1.0)
    v = ws.values
    d_v = u[0] - float(o["E"][2])
    e = 0.5 * qd @ m @ qd + 0.5 * v["k_S"] * (float(o["spring_length"]) - v["l_s0"]) ** 2 + v["W_W"] * q[0]
    e += 0.5 * v["k_Tv"] * d_v ** 2 if d_v > 0 else 0.0
    if nq == 2:
        e += 0.5 * v["k_I"] * (float(o["tie_rod_length"]) - ws.corner.paper.l_I) ** 2
    return e


def test_energy_is_conserved(sedan):
    from scipy.integrate import solve_ivp

    ws = motion.WheelSystem(sedan, damping=0.0, tyre_damping=0.0)
    op = ws.static(FZ)
    y0 = op.y.copy()
    y0[0] += 0.03
    y0[-1] = 30.0
    e_static = energy(ws, np.append(op.y[:-1], 30.0), op.u)
    e0 = energy(ws, y0, op.u)
    sol = solve_ivp(lambda t, y: ws.rate(y, op.u), (0.0, 2.0), y0, "DOP853", t_eval=np.linspace(0.0, 2.0, 201),
                    rtol=1e-13, atol=(1e-15, 1e-13, 1e-11))
    assert sol.success and np.ptp(sol.y[0]) > 0.04  # it moved: 30 mm either way of the static height
    e = np.array([energy(ws, sol.y[:, k], op.u) for k in range(sol.t.size)])
    drift = np.max(np.abs(e - e0)) / (e0 - e_static)
    assert drift < 1e-9, drift


@pytest.mark.parametrize("steering", motion.STEERING)
def test_the_jacobian_is_central_differences(sedan, steering):
    ws = motion.WheelSystem(sedan, steering, tyre_damping=300.0)
    op = ws.static(FZ)
    moving = op.y + np.r_[0.01, [0.004] * (ws.n_coordinates - 1), 0.6, [1.5] * (ws.n_coordinates - 1), 60.0][:op.y.size]
    for y, u in ((op.y, op.u), (moving, op.u + np.array([0.005, 0.3]))):
        a, b = ws.jacobian(y, u)
        steps = np.array([1e-6] * ws.n_coordinates + [1e-4] * ws.n_coordinates + [1e-3])
        fd = np.column_stack([(ws.rate(y + h * e, u) - ws.rate(y - h * e, u)) / (2 * h)
                              for h, e in zip(steps, np.eye(y.size))])
        fdu = np.column_stack([(ws.rate(y, u + h * e) - ws.rate(y, u - h * e)) / (2 * h)
                               for h, e in zip((1e-6, 1e-4), np.eye(2))])
        for exact, diff in ((a, fd), (b, fdu)):
            assert np.max(np.abs(exact - diff)) < 1e-6 * np.abs(exact).max(), (steering, exact, diff)


def test_the_spring_and_contact_rates_are_the_closures(sedan):
    ws = motion.WheelSystem(sedan)
    op = ws.static(FZ)
    st = closure.solve(sedan, op.y[0] - ws.z_design)
    dls, dze = ws._spring_and_contact_rates(op)
    assert dls[0] == pytest.approx(float(st.spring_rate), rel=1e-10)
    h = 1e-6
    e = [float(closure.solve(sedan, op.y[0] - ws.z_design + s * h).E[2]) for s in (1, -1)]
    assert dze[0] == pytest.approx((e[0] - e[1]) / (2 * h), rel=1e-7)


# --- against the independent MuJoCo corner -------------------------------------------------------------------------

def mujoco_reference():
    """reference.mujoco_corner, or a skip where MuJoCo (the `test` extra) is missing (a failure under CI=true)."""
    try:
        import mujoco  # noqa: F401
    except ImportError:  # pragma: no cover - the extra is installed by `make test`
        if os.environ.get("CI") == "true":
            raise
        pytest.skip("mujoco (the test extra) is missing: pip install 'frontwheel[test]'")
    from reference import mujoco_corner
    return mujoco_corner


def reference_system(sedan, mj, **kw):
    """The reference's corner and ours with its parameters (its gravity, wheel, tyre and spring)."""
    ref = mj.build(sedan.hardpoints, mj.example_parameters("sedan"))
    p = ref.params
    ws = motion.WheelSystem(sedan, wheel_mass=p.wheel_mass, spin_inertia=p.wheel_spin_inertia,
                            diameter_inertia=p.wheel_diameter_inertia, tyre_rate=p.tyre_rate, gravity=G, **kw)
    return ref, ws


def test_the_hop_frequency_is_mujocos(sedan):
    mj = mujoco_reference()
    ref, ws = reference_system(sedan, mj, damping=0.0)
    f_ref = mj.hop_frequency(ref)
    modes = ws.linearise(ws.static(mj.design_tyre_load(ref))).modes()
    hop = modes.frequency_hz[modes.dominant.index("wheel hop")]
    assert abs(hop - f_ref) / f_ref < 0.005, (hop, f_ref)


def test_the_road_step_response_is_mujocos(sedan):
    from scipy.integrate import solve_ivp

    from frontwheel import _linkage

    mj = mujoco_reference()
    ref, ws = reference_system(sedan, mj, damping=10_000.0)
    r = mj.step_response(ref, step=0.02, duration=1.0, dt_out=1e-3)
    op = ws.static(mj.design_tyre_load(ref))
    u = op.u + np.array([0.02, 0.0])
    sol = solve_ivp(lambda t, y: ws.rate(y, u), (0.0, 1.0), op.y, "DOP853", t_eval=r["t"], rtol=1e-10,
                    atol=(1e-13, 1e-11, 1e-9))
    assert sol.success and np.allclose(sol.t, r["t"], atol=1e-12)
    travel = sol.y[0] - op.y[0]
    length = np.array([float(_linkage._outputs(sedan, ws.closure_angles(z), ws.inner, z, 1.0)["spring_length"])
                       for z in sol.y[0]])
    for name, ours, theirs in (("travel", travel, r["travel"]),
                               ("spring length", length - length[0], r["spring_length"] - r["spring_length"][0])):
        peak = np.max(np.abs(theirs))
        assert np.max(np.abs(ours - theirs)) < 0.01 * peak, (name, np.max(np.abs(ours - theirs)) / peak)


# --- frontwheel modes ----------------------------------------------------------------------------------------------

def test_frontwheel_modes_prints_the_wheel_hop_and_steering_modes(tmp_path, capsys):
    from frontwheel import cli

    out = tmp_path / "modes.csv"
    assert cli.main(["modes", "sedan", "--steering", "compliant", "--csv", str(out)]) == 0
    lines = out.read_text().splitlines()
    assert lines[0] == "speed_mps,mode,frequency_hz,damping_ratio,dominant"
    rows = [line.split(",") for line in lines[1:]]
    assert [r[4] for r in rows] == ["wheel hop", "steering"] and [r[1] for r in rows] == ["1", "2"]
    hop, steer = float(rows[0][2]), float(rows[1][2])
    assert 10 < hop < 25 and steer > hop and 0 < float(rows[0][3]) < 1
    # the default tyre load is a Sedan quarter's weight: the same modes as the API's at that load
    ws = motion.WheelSystem(geometry.example("sedan"), "compliant")
    m = ws.linearise(ws.static(cli._default_tyre_load(ws))).modes()
    assert float(rows[0][2]) == pytest.approx(m.frequency_hz[0], rel=1e-9)  # (the CSV's 10 digits)
    # the right wheel system: its mirror image, the same modes
    right = tmp_path / "right.csv"
    assert cli.main(["modes", "sedan", "--steering", "compliant", "--side", "right", "--csv", str(right)]) == 0
    assert right.read_text() == out.read_text()


@pytest.mark.parametrize("argv, message", [
    (["--speed", "5"], "--speed: the equations of motion have no travel speed yet"),
    (["--body", "model"], "--body: only 'fixed'"),
    (["--damping", "-1"], "damping must be at least 0"),
    (["--fz", "0"], "--fz: the tyre load must be a positive number"),
])
def test_frontwheel_modes_refuses_what_it_cannot_do(tmp_path, capsys, argv, message):
    from frontwheel import cli

    out = tmp_path / "modes.csv"
    assert cli.main(["modes", "sedan", *argv, "--csv", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1 and not out.exists()


# --- the gyroscopic moments (41)-(48) along a trajectory ------------------------------------------------------------

# the central difference of order 8 for a first derivative: f'(t) ~ sum_j C8[j] f(t + (j - 4) h) / h
C8 = np.array([1 / 280, -4 / 105, 1 / 5, -4 / 5, 0.0, 4 / 5, -1 / 5, 4 / 105, -1 / 280])


def _rotation(axis, angle):
    """The rotation by ``angle`` about the unit ``axis`` (right-handed), Rodrigues' formula."""
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * k @ k


def _vee(m):
    return np.array([m[2, 1], m[0, 2], m[1, 0]])


def _derivative(f, t, h):
    return sum(c * f(t + (j - 4) * h) for j, c in enumerate(C8) if c) / h


@pytest.mark.parametrize("rates", ["steering", "roll", "both"])
def test_the_gyroscopic_moments_are_the_angular_momentums_rate(sedan, rates):
    """A wheel spinning (ω = 40 + 10 t rad/s) on the Sedan's knuckle, which turns about its kingpin (α_K(t)) in a body
    that rolls about x (ψ(t)), the paper's setting of (41)-(48): its orientation R(t) = Rx(ψ) Rot(z_K, α_K - α_K0)
    Rot(s, φ), its angular velocity Ω = vee(Ṙ Rᵀ) and H = I(t) Ω by central differences of order 8 in time.  The
    gyroscopic part of dH/dt is what remains of it without the rates of H's components along the knuckle's own axes
    (ξ, η, ζ of Fig. 17): Ω_f × H, Ω_f the knuckle's rotation.  It equals minus the kernels' M_α η + M_ψ η' (the
    reaction, (41)-(48), the directions from (43), (48) through the wheel frame (4)), to 1e-9 of its size, with
    steering or roll alone; with both, the paper's sum leaves out the cross terms -α̇_K z_K × H(ψ̇ x) - ψ̇ x × H(α̇_K
    z_K) (H(v): the angular momentum of a rotation v), which this test adds and shows are there."""
    import frontwheel as fw

    d = sedan.paper
    st = closure.solve(sedan, 0.0, 0.0)
    lam, theta_K, a0 = float(st.lam), float(st.theta_K), float(st.alpha_K)
    j_w, j_p, eps, u = 0.779496, 0.4934994583, d.eps, 1.0
    m_k = fw.kingpin_frame(lam, theta_K)  # body -> kingpin: its rows are the kingpin's axes in xyz
    z_k = m_k[2]
    s0 = m_k.T @ fw.spindle_direction_kingpin(eps, a0, u)
    # the convention checks: steering turns the spindle right-handed about z_K, and the closure's spindle is (10)'s
    assert np.allclose(_rotation(z_k, 0.1) @ s0, m_k.T @ fw.spindle_direction_kingpin(eps, a0 + 0.1, u), atol=1e-14)
    assert np.allclose(s0, np.asarray(st.spindle) / np.linalg.norm(st.spindle), atol=1e-12)
    i0 = j_p * np.eye(3) + (j_w - j_p) * np.outer(s0, s0)
    amp = {"steering": (0.2, 0.0), "roll": (0.0, 0.05), "both": (0.2, 0.05)}[rates]
    alpha_k = lambda t: a0 + amp[0] * np.sin(2 * np.pi * 1.3 * t)  # noqa: E731
    psi = lambda t: amp[1] * np.sin(2 * np.pi * 0.9 * t + 0.3)  # noqa: E731
    phi = lambda t: 40.0 * t + 5.0 * t ** 2  # noqa: E731
    x_axis = np.array([1.0, 0.0, 0.0])
    body = lambda t: _rotation(x_axis, psi(t))  # noqa: E731
    knuckle = lambda t: body(t) @ _rotation(z_k, alpha_k(t) - a0)  # noqa: E731
    wheel = lambda t: knuckle(t) @ _rotation(s0, u * phi(t))  # noqa: E731
    h = 1e-3
    omega = lambda t: _vee(_derivative(wheel, t, h) @ wheel(t).T)  # noqa: E731
    momentum = lambda t: wheel(t) @ i0 @ wheel(t).T @ omega(t)  # noqa: E731
    xi0 = (z_k - (z_k @ s0) * s0) / np.sin(eps)
    axes0 = np.array([xi0, np.cross(s0, xi0), s0])  # ξ, η, ζ at the design: rows, fixed in the knuckle

    def components(t):  # H along the knuckle's own axes
        return (knuckle(t) @ axes0.T).T @ momentum(t)

    worst, cross_size = 0.0, 0.0
    for t in np.linspace(0.1, 1.9, 7):
        gyro = _derivative(momentum, t, h) - (knuckle(t) @ axes0.T) @ _derivative(components, t, h)
        # the kernels, in the body's axes (the body's roll turns everything with it), at the state's angles
        a_k = alpha_k(t)
        a_dot, psi_dot, w = (_derivative(alpha_k, t, h), _derivative(psi, t, h), _derivative(phi, t, h))
        s = m_k.T @ fw.spindle_direction_kingpin(eps, a_k, u)
        alpha, sigma = np.arctan2(-u * s[0], s[1]), np.arctan2(-s[2], np.hypot(s[0], s[1]))
        m_r = fw.wheel_frame(alpha, sigma, u)  # body -> wheel axes (4)
        m_a = fw.steer_gyro_moment(j_w, j_p, w, a_dot, eps, u) * (m_r.T @ fw.steer_gyro_direction(alpha, sigma, lam,
                                                                                                   theta_K, a_k, u))
        m_p = fw.roll_gyro_moment(j_w, j_p, w, psi_dot, theta_K, eps, a_k, u) * (
            m_r.T @ fw.roll_gyro_direction(alpha, sigma, lam, theta_K, eps, a_k, u))
        # the cross terms the paper's sum leaves out, in the body's axes
        ang = lambda v: j_w * (v @ s) * s + j_p * (v - (v @ s) * s)  # noqa: E731
        cross = -np.cross(a_dot * z_k, ang(psi_dot * x_axis)) - np.cross(psi_dot * x_axis, ang(a_dot * z_k))
        reaction = body(t) @ (m_a + m_p + cross)
        worst = max(worst, float(np.linalg.norm(gyro + reaction) / np.linalg.norm(gyro)))
        cross_size = max(cross_size, float(np.linalg.norm(cross) / np.linalg.norm(gyro)))
    assert worst < 1e-9, worst
    if rates == "both":
        assert cross_size > 1e-4, cross_size  # the paper's superposition leaves out something there
    else:
        assert cross_size < 1e-15, cross_size


# --- the right corner: the left's mirror image in motion ------------------------------------------------------------

@pytest.mark.parametrize("steering", motion.STEERING)
def test_the_right_wheel_system_mirrors_the_left(sedan, steering):
    """The right corner in its own axes (u = -1), its rack moved the other way (the rack's travel is towards the
    vehicle's left on both: the mirror image of 3 mm on the left is -3 mm), moves as the left one's mirror image
    through u(l, r): z_k and φ_W the same, α_K opposite (odd), at the static state, at random moving states (its accelerations and its exact
    Jacobian), along 0.3 s of a 20 mm road step, and in its modes.  A left corner read as a right one (the side's sign
    left at +1 in its kernels) would not: its static tie-rod stretch and its steering accelerations differ."""
    from scipy.integrate import solve_ivp

    left = motion.WheelSystem(sedan, steering, steering_input=0.003)
    right = motion.WheelSystem(sedan, steering, steering_input=-0.003, side="right")
    nq = left.n_coordinates
    parity = np.array([1.0] + [-1.0] * (nq - 1) + [1.0] + [-1.0] * (nq - 1) + [1.0])  # z_k, α_K, rates, φ̇_W
    op_l, op_r = left.static(FZ), right.static(FZ)
    assert np.allclose(op_r.y, parity * op_l.y, rtol=0, atol=1e-12) and np.allclose(op_r.u, op_l.u, atol=1e-12)
    rng = np.random.default_rng(3)
    for _ in range(4):
        y = op_l.y + rng.uniform(-1, 1, op_l.y.size) * np.r_[0.03, [0.005] * (nq - 1), 0.5, [1.0] * (nq - 1), 50.0]
        u = op_l.u + rng.uniform(-1, 1, 2) * (0.01, 0.2)
        a_l, a_r = left.rate(y, u), right.rate(parity * y, u)
        assert np.allclose(a_r, parity * a_l, rtol=1e-12, atol=1e-9 * np.abs(a_l).max()), (a_l, a_r)
        (al, bl), (ar, br) = left.jacobian(y, u), right.jacobian(parity * y, u)
        assert np.allclose(ar, parity[:, None] * al * parity[None, :], rtol=1e-11, atol=1e-9 * np.abs(al).max())
        assert np.allclose(br, parity[:, None] * bl, rtol=1e-11, atol=1e-9 * np.abs(bl).max())
    step = op_l.u + np.array([0.02, 0.0])
    run = lambda ws, y0: solve_ivp(lambda t, y: ws.rate(y, step), (0.0, 0.3), y0, "DOP853", rtol=1e-10,  # noqa: E731
                                   atol=1e-12, t_eval=np.linspace(0.0, 0.3, 31)).y
    y_l, y_r = run(left, op_l.y), run(right, op_r.y)
    assert np.ptp(y_l[0]) > 0.005
    assert np.allclose(y_r, parity[:, None] * y_l, rtol=1e-8, atol=1e-9)
    m_l, m_r = left.linearise(op_l).modes(), right.linearise(op_r).modes()
    assert np.allclose(m_r.frequency_hz, m_l.frequency_hz, rtol=1e-10)
    assert np.allclose(m_r.damping_ratio, m_l.damping_ratio, rtol=1e-9, atol=1e-12)
    if steering == "compliant":
        wrong = motion.WheelSystem(sedan, steering, steering_input=-0.003, side="right")
        wrong.u = 1.0  # the right corner's inner joint and closure, the left's kernels
        assert not np.allclose(wrong.rate(parity * op_l.y, op_l.u), 0.0, atol=1e-3)
