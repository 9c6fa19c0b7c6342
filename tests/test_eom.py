"""The equations of motion of one wheel system (derive/model/eom.py): steering held, body fixed, no slip, two
freedoms (the wheel travel z_k, the spin φ_W).

What each test proves:

* ``test_the_paper_balances_and_lagrange_agree``: the two derivations (the wheel's Newton-Euler (34)-(39) with
  the massless linkage's member-load balances (49)-(62) and the spring law (66); Lagrange's equations of T, V, D
  projected on the mechanism) give the same accelerations, to 1e-12 relative, at random states over the stroke
  with random travel and spin rates, damper and tyre damping on.  Leaving the road force's moment about K out of
  the balances fails it (1.7e-2).  The spin's gyroscopic moment on the upright, (J_W - J'_W)(s·Ω)(ω_u × s), is
  normal to the upright's angular velocity ω_u: with one freedom of the linkage it does no work in the travel, so
  it loads the members but not this comparison (left out of the balances, the two still agree to 7e-14); with the
  steering a freedom it will.
* ``test_the_static_corner_is_a_fixed_point``: at ``loads.corner``'s static state (tyre load and the wheel's own
  weight carried by the spring law), at rest, with the road where the tyre carries that load, the accelerations
  vanish (≤ 1e-9 g and 1e-9 rad/s²), both ways: the equations' statics are the member-load solution's.
* ``test_the_wheel_axes_are_the_closures``: the scaffolding's wheel axes (from the spindle) are the generated
  wheel frame (4) the member loads take the spindle's load in.
* ``test_energy_is_conserved``: damper and tyre damping off, no input, 2 s of free motion from 30 mm of bump off the
  static state with the wheel spinning at 30 rad/s: T + V_spring + V_tyre + V_gravity constant to 1e-9 of the
  energy the displacement puts in (the total's own size depends on gravity's datum), integrated by DOP853 at
  rtol 1e-13 and restarted where the tyre leaves or meets the road.  It proves the equations are the Lagrangian's
  and that the closure's rates and their time derivative (G, h) are right: without h the drift is O(1).
* ``test_the_derived_m_and_f_are_lagranges``: derive's symbolic M and f (eom.equations_of_motion, the reduction by
  Cramer's rule, N = max(0, ...)) are the scaffolding's numerical reduction, on and off the road, to 1e-12.
* ``test_with_the_steering_free_the_paper_balances_and_lagrange_agree``: the tie rod compliant, q = (z_k, α_K, φ_W):
  the balances (the member loads' F_S and F_I against (66) and the tie rod's law, and (38)) and derive's M and f
  agree to 1e-12 of the largest acceleration of each unit.  Here the spin's gyroscopic moment does work: left out
  of the balances, they differ by 0.16.
* ``test_the_hop_frequency_is_mujocos`` and ``test_the_road_step_response_is_mujocos``: against the independent
  MuJoCo corner (reference/mujoco_corner.py) with the same parameters: the wheel-hop natural frequency of the
  linearised equations to 0.5 %, the 20 mm road step's wheel-centre height and spring length to 1 % of their
  peak excursion over 1 s.

DEVELOPMENT SCAFFOLDING, to be replaced by the generated kernels of M and f, their Jacobians and the C
integrator: ``Model`` (``sympy.lambdify`` of derive/model/eom.py's expressions at one corner's numbers, the two
3 x 3 solves of the closure's rates in NumPy, the closure re-solved by a local Newton iteration warm-started from
the last state), ``Run`` (scipy's DOP853) and ``linearised_frequency`` (central differences where the exact
Jacobians will be).  The tests themselves (what is compared, and the tolerances) stay.
"""
from __future__ import annotations

import math
import os

import numpy as np
import pytest
import sympy

from frontwheel import closure, geometry, loads
from frontwheel.model import Corner

from derive.model import closure as closure_model
from derive.model import eom, point
from derive.symbols import sym

G = 9.81  # m/s^2, MuJoCo's default, as reference.mujoco_corner.Parameters
WHEEL_MASS, J_W, J_W_P = 25.803, 0.779496, 0.4934994583333333  # reference.mujoco_corner.Parameters' (Chrono's Sedan)
TYRE_RATE = 200_000.0  # N/m, the reference's
DAMPING = 10_000.0  # N s/m, the Sedan's shock


# --- the numerical model (development scaffolding) -----------------------------------------------------------------

GEOMETRY = ("theta_L", "phi_L", "l_L", "theta_U", "phi_U", "l_U", "l_B", "l_J", "l_K", "eps", "l_G", "l_GH",
            "phi_kh", "l_I")
PARAMETERS = ("W_W", "g", "J_W", "J_W_p", "k_S", "c_S", "l_s0", "k_Tv", "c_Tv", "k_I")  # l_I: the geometry's


def corner_values(corner: Corner) -> dict:
    """{symbol: number} of the corner's geometry as the closure's expressions take it (the left side)."""
    d = corner.paper
    v = {sym(n): float(getattr(d, n)) for n in GEOMETRY}
    v[sym("d_JK")] = float(d.spindle_offset)
    for name, xyz in (("c", d.c), ("i", d.points["i"]), ("p_L", d.p_L), ("q", d.points["q"])):
        v.update({s: float(c) for s, c in zip(point(name), xyz)})
    v[sym("r")] = float(corner.hardpoints.wheel_radius)
    v[sym("u")] = 1.0
    return v


class Model:
    """The equations of motion of one corner at its numbers, both ways, in NumPy (lambdify)."""

    def __init__(self, corner: Corner, **params):
        self.corner = corner
        self.params = dict(W_W=WHEEL_MASS * G, g=G, J_W=J_W, J_W_p=J_W_P, k_S=corner.spring.rate,
                           c_S=DAMPING, l_s0=corner.spring.free_length, k_Tv=TYRE_RATE, c_Tv=0.0, k_I=0.0)
        self.params.update(params)
        geo = corner_values(corner)
        x, xd, xdd = list(eom.X), list(eom.XD), list(eom.XDD)
        gsyms = sorted(geo, key=lambda s: s.name)
        self.geo = [geo[s] for s in gsyms]
        psyms = [sym(n) for n in PARAMETERS]
        # the primitives and their derivatives, from the closure's expressions
        prim = eom.primitive_derivatives()
        self.prim_keys = [k for k, _ in prim]
        self._prim = sympy.lambdify([x, gsyms], [e for _, e in prim], cse=True)
        jac, jdot = eom.closure_rates()
        self._jac = sympy.lambdify([x, gsyms], jac, cse=True)
        self._jdot = sympy.lambdify([x, xd, gsyms], jdot, cse=True)
        self._res = sympy.lambdify([x, gsyms, eom.Z_K], closure_model.residual("wheel"), cse=True)
        # the derivations, in placeholders of the primitives
        F, M = eom.wheel_balance()
        e_x, t_x, e_phi = eom.lagrangian()
        t, v, v_t = eom.energy()
        d_v, d_v_dot = eom.tyre_deflection()
        f_s, l_s, l_dot = eom.spring()
        w = eom.wheel_kinematics()
        exprs = [*F, *M, *e_x, *t_x, e_phi, t, v, v_t, d_v, d_v_dot, f_s, l_s, l_dot, *w["K"], *w["s"], *w["E"]]
        out, back = eom.placeholders(exprs)
        ph = {v_: k for k, v_ in back.items()}
        self.ph = [ph[k] for k in self.prim_keys if k in ph]
        self._ph_index = [j for j, k in enumerate(self.prim_keys) if k in ph]
        missing = set(back.values()) - set(self.prim_keys)
        assert not missing, missing
        args = [self.ph, xd, xdd, eom.PHI_D, eom.PHI_DD, eom.Z_ROAD, eom.Z_ROAD_D, sym("N"), psyms, gsyms]
        self._all = sympy.lambdify(args, out, cse=True)
        # Lagrange's way split by its linearity in (ẍ, φ̈): E = E(0) + ∂E/∂ẍ ẍ + ∂E/∂φ̈ φ̈, one evaluation per state
        e = sympy.Matrix([*e_x, e_phi])
        acc = sympy.Matrix([*xdd, eom.PHI_DD])
        zero = {v_: 0 for v_ in acc}
        lin = [*e.xreplace(zero), *e.jacobian(acc), *t_x, d_v, d_v_dot, t, v, v_t]
        lin, back2 = eom.placeholders(lin)
        assert set(back2.values()) <= set(back.values())
        self._lin = sympy.lambdify(args, lin, cse=True)
        self.p = [float(self.params[n]) for n in PARAMETERS]

    # the closure, warm-started
    def solve_closure(self, z_k, x0):
        x = np.array(x0, dtype=float)
        for _ in range(30):
            r = np.asarray(self._res(x, self.geo, z_k), dtype=float).ravel()
            if np.max(np.abs(r)) < 1e-14:
                return x
            x -= np.linalg.solve(np.asarray(self._jac(x, self.geo), dtype=float), r)
        raise RuntimeError(f"closure did not converge at z_k {z_k}")

    def rates(self, x, zd):
        """ẋ = G ż, and (G, h) of ẍ = G z̈ + h."""
        jac = np.asarray(self._jac(x, self.geo), dtype=float)
        g_ = np.linalg.solve(jac, np.array([1.0, 0.0, 0.0]))
        xd = g_ * zd
        h = -np.linalg.solve(jac, np.asarray(self._jdot(x, xd, self.geo), dtype=float).ravel())
        return g_, xd, h

    def evaluate(self, x, xd, xdd, phd, phdd, z_road, z_road_dot, n):
        prim = self._prim(x, self.geo)
        ph = [prim[j] for j in self._ph_index]
        o = [float(v) for v in self._all(ph, xd, xdd, phd, phdd, z_road, z_road_dot, n, self.p, self.geo)]
        keys = ("F", 3), ("M", 3), ("e_x", 3), ("t_x", 3), ("e_phi", 1), ("T", 1), ("V", 1), ("V_T", 1), ("d_v", 1), \
            ("d_v_dot", 1), ("F_S", 1), ("l_S", 1), ("l_dot", 1), ("K", 3), ("s", 3), ("E", 3)
        res, k = {}, 0
        for name, width in keys:
            res[name] = np.array(o[k:k + width]) if width > 1 else o[k]
            k += width
        return res

    def tyre_force(self, d_v, d_v_dot):
        return max(0.0, self.params["k_Tv"] * d_v + self.params["c_Tv"] * d_v_dot)

    # way 2: Lagrange, projected on the mechanism
    def lagrange(self, x, zd, phd, z_road, z_road_dot=0.0):
        """(M, f) of M (z̈, φ̈) = f, Lagrange's way: Gᵀ E_x = 0 and E_φ = 0 with ẍ = G z̈ + h."""
        g_, xd, h = self.rates(x, zd)
        prim = self._prim(x, self.geo)
        o = self._lin([prim[j] for j in self._ph_index], xd, np.zeros(3), phd, 0.0, z_road, z_road_dot, 0.0, self.p,
                      self.geo)
        o = [float(v) for v in o]
        e0, jac = np.array(o[:4]), np.array(o[4:20]).reshape(4, 4)
        t_x, d_v, d_v_dot = np.array(o[20:23]), o[23], o[24]
        if self.tyre_force(d_v, d_v_dot) > 0:
            e0[:3] += t_x
        proj = np.zeros((2, 4))
        proj[0, :3], proj[1, 3] = g_, 1.0
        lift = np.zeros((4, 2))
        lift[:3, 0], lift[3, 1] = g_, 1.0
        m = proj @ jac @ lift
        f = -proj @ (e0 + jac[:, :3] @ h)
        return m, f

    def energy(self, x, zd, phd, z_road):
        """T + V_spring + V_gravity + V_tyre (in contact) [J]."""
        _, xd, _ = self.rates(x, zd)
        prim = self._prim(x, self.geo)
        o = self._lin([prim[j] for j in self._ph_index], xd, np.zeros(3), phd, 0.0, z_road, 0.0, 0.0, self.p, self.geo)
        o = [float(v) for v in o]
        d_v, t, v, v_t = o[23], o[25], o[26], o[27]
        return t + v + (v_t if d_v > 0 else 0.0)

    def tyre(self, x, z_road):
        """Δ_v = z_road - z_E [m]."""
        prim = self._prim(x, self.geo)
        o = self._lin([prim[j] for j in self._ph_index], np.zeros(3), np.zeros(3), 0.0, 0.0, z_road, 0.0, 0.0, self.p,
                      self.geo)
        return float(o[23])

    # way 1: the wheel's Newton-Euler, the linkage's member-load balances, the spring law
    def balances(self, x, zd, phd, z_road, z_road_dot=0.0, state=None):
        """(M, f) of M (z̈, φ̈) = f from (34)-(39), (49)-(62) and (66): the travel row is F_S(balances) = F_S(66), the
        spin row s · M_spindle = 0.  ``state``: the closure's state at x (closure.solve), for the member loads."""
        g_, xd, h = self.rates(x, zd)
        rows, f_law = [], None
        weights = self.spring_weights(state)
        for xdd, phdd in ((h, 0.0), (h + g_, 0.0), (h, 1.0)):
            r0 = self.evaluate(x, xd, xdd, phd, phdd, z_road, z_road_dot, 0.0)
            n = self.tyre_force(r0["d_v"], r0["d_v_dot"])
            r = self.evaluate(x, xd, xdd, phd, phdd, z_road, z_road_dot, n)
            m_r = wheel_axes(r["s"])
            f_r, m_w = m_r @ r["F"], m_r @ r["M"]
            spindle = np.array([f_r[0], f_r[1], f_r[2], m_w[0], m_w[2]])
            rows.append(np.array([weights @ spindle, r["s"] @ r["M"]]))
            f_law = r["F_S"]
        base = rows[0]
        m = np.column_stack([rows[1] - base, rows[2] - base])
        return m, np.array([f_law, 0.0]) - base

    def spring_weights(self, state):
        """w with F_S = w · (X_r, Y_r, Z_r, M_Wx_r, M_Wz_r): the member-load balances (49)-(62) at the state
        (frontwheel.loads.solve, the generated member_loads), linear and homogeneous in the spindle's loads."""
        unit = np.eye(5)
        forces = {n: unit[:, j] for j, n in enumerate(("X_r", "Y_r", "Z_r", "M_Wx_r", "M_Wz_r"))}
        ld = loads.solve(self.corner, state, forces)
        assert ld.ok.all()
        return np.asarray(ld.F_S, dtype=float)

    def accelerations(self, m, f):
        return np.linalg.solve(m, f)


def wheel_axes(s):
    """m_r of (4) for the left wheel from its spindle s: x_r horizontal along s × z, y_r = s, z_r = x_r × y_r."""
    x_r = np.cross(s, [0.0, 0.0, 1.0])
    x_r /= np.linalg.norm(x_r)
    return np.array([x_r, s, np.cross(x_r, s)])


@pytest.fixture(scope="module")
def sedan():
    return Corner(geometry.example("sedan"))


@pytest.fixture(scope="module")
def model(sedan):
    return Model(sedan, c_Tv=500.0)


def x_of(state):
    return np.array([float(state.theta_oa), float(state.theta_bc), float(state.alpha_K)])


# --- the tests -----------------------------------------------------------------------------------------------------

def test_the_wheel_axes_are_the_closures(sedan):
    """wheel_axes (the scaffolding's m_r) is the generated wheel frame (4) at the closure's α, σ."""
    from frontwheel import numpy as fwn
    st = closure.solve(sedan, np.linspace(-0.08, 0.08, 5))
    for k in range(5):
        s = np.array(st.spindle[k])
        np.testing.assert_allclose(wheel_axes(s), fwn.wheel_frame(st.alpha[k], st.sigma[k], 1.0), atol=1e-14)


def test_the_paper_balances_and_lagrange_agree(model, sedan):
    rng = np.random.default_rng(7)
    worst = 0.0
    for travel in rng.uniform(-0.07, 0.07, 12):
        st = closure.solve(sedan, travel)
        x = x_of(st)
        zd, phd = rng.uniform(-1.5, 1.5), rng.uniform(-100.0, 100.0)
        e_z = float(st.E[2])
        z_road = e_z + rng.uniform(0.0, 0.04)  # in contact
        z_road_dot = rng.uniform(-1.0, 1.0)
        a1 = model.accelerations(*model.balances(x, zd, phd, z_road, z_road_dot, st))
        a2 = model.accelerations(*model.lagrange(x, zd, phd, z_road, z_road_dot))
        worst = max(worst, float(np.max(np.abs(a1 - a2) / np.maximum(np.abs(a2), 1.0))))
    assert worst < 1e-12, worst


def test_the_static_corner_is_a_fixed_point(model, sedan):
    """loads.corner's static state (the spring law carrying the tyre load and the wheel's weight) at rest, the road
    where the tyre carries that load: both ways' accelerations vanish."""
    fz = 3319.047
    st, ld = loads.corner(sedan, fz, wheel_weight=model.params["W_W"])
    assert bool(st.ok)
    x = x_of(st)
    z_road = float(st.E[2]) + fz / model.params["k_Tv"]
    for way in (model.lagrange, model.balances):
        kw = {"state": st} if way == model.balances else {}
        a = model.accelerations(*way(x, 0.0, 0.0, z_road, **kw))
        assert abs(a[0]) / G < 1e-9 and abs(a[1]) < 1e-9, (way.__name__, a)
    # and 1 mm off it, it is not (the test can fail)
    x1 = model.solve_closure(float(st.K[2]) + 1e-3, x)
    assert abs(model.accelerations(*model.lagrange(x1, 0.0, 0.0, z_road))[0]) / G > 1e-3


# --- the motion, integrated (development scaffolding: the kernels' integrator replaces it) ------------------------

class Run:
    """z_k, ż_k, φ̇_W integrated by DOP853 (scipy), the closure re-solved at every evaluation from the last state,
    restarted where the tyre meets or leaves the road (its force has a kink there)."""

    def __init__(self, model, x0, z_road):
        self.model, self.x, self.z_road = model, np.array(x0, dtype=float), z_road

    def closure(self, z):
        self.x = self.model.solve_closure(z, self.x)
        return self.x

    def rhs(self, t, y):
        x = self.closure(y[0])
        a = self.model.accelerations(*self.model.lagrange(x, y[1], y[2], self.z_road))
        return [y[1], a[0], a[1]]

    def contact(self, t, y):
        return self.model.tyre(self.closure(y[0]), self.z_road)

    def __call__(self, y0, duration, t_eval, rtol=1e-13, atol=(1e-16, 1e-14, 1e-12)):
        from scipy.integrate import solve_ivp
        self.contact.__func__.terminal = True
        ts, ys, t, y = [], [], 0.0, np.array(y0, dtype=float)
        while t < duration:
            sol = solve_ivp(self.rhs, (t, duration), y, "DOP853", t_eval=t_eval[(t_eval >= t) & (t_eval <= duration)],
                            events=self.contact, rtol=rtol, atol=atol)
            ts.append(sol.t), ys.append(sol.y)
            if sol.status == 1:  # the tyre met or left the road: restart just past it
                t, y = float(sol.t_events[0][0]), sol.y_events[0][0]
                t_eval = t_eval[t_eval > t]
                t, y = self.step_over(t, y)
            else:
                t = duration
        return np.concatenate(ts), np.concatenate(ys, axis=1)

    def step_over(self, t, y, dt=1e-9):
        """A tiny explicit step over the contact event, so the restarted run starts on its far side."""
        return t + dt, y + dt * np.asarray(self.rhs(t, y))


@pytest.fixture(scope="module")
def conservative(sedan):
    return Model(sedan, c_S=0.0, c_Tv=0.0)


def static_state(model, sedan, fz=3319.047):
    st, _ = loads.corner(sedan, fz, wheel_weight=model.params["W_W"])
    return st, float(st.E[2]) + fz / model.params["k_Tv"]


def test_energy_is_conserved(conservative, sedan):
    """Damper off, no input: the total energy over 2 s of free motion from 30 mm of bump off the static state, with
    the wheel spinning at 30 rad/s (so the gyroscopic coupling is in it), constant to 1e-9 of the energy the
    displacement puts in (the total's own size depends on gravity's datum)."""
    m = conservative
    st, z_road = static_state(m, sedan)
    x_static = x_of(st)
    z0 = float(st.K[2])
    e_static = m.energy(x_static, 0.0, 30.0, z_road)
    run = Run(m, x_static, z_road)
    x0 = run.closure(z0 + 0.03)
    e0 = m.energy(x0, 0.0, 30.0, z_road)
    t_eval = np.linspace(0.0, 2.0, 401)
    t, y = run([z0 + 0.03, 0.0, 30.0], 2.0, t_eval)
    e = np.array([m.energy(run.closure(y[0, k]), y[1, k], y[2, k], z_road) for k in range(t.size)])
    drift = np.max(np.abs(e - e0)) / (e0 - e_static)
    assert t[-1] == pytest.approx(2.0) and np.ptp(y[0]) > 0.04  # it moved: 30 mm either way of the static height
    assert drift < 1e-9, drift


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


def linearised_frequency(model, sedan, fz):
    """The natural frequency [Hz] of the linearised equations about the static state at tyre load fz: the
    eigenvalues of the Jacobian of (ż, z̈, φ̈_W) in (z_k, ż_k, φ̇_W) by central differences, the closure re-solved at
    each; the complex pair's |λ| / 2π (the third eigenvalue is the spin's, 0)."""
    st, z_road = static_state(model, sedan, fz)
    run = Run(model, x_of(st), z_road)
    y0 = np.array([float(st.K[2]), 0.0, 0.0])
    steps = (1e-7, 1e-5, 1e-3)
    jac = np.column_stack([(np.array(run.rhs(0.0, y0 + h * e)) - np.array(run.rhs(0.0, y0 - h * e))) / (2 * h)
                           for h, e in zip(steps, np.eye(3))])
    lam = np.linalg.eigvals(jac)
    return float(np.max(np.abs(lam.imag))) / (2 * math.pi), lam


def test_the_hop_frequency_is_mujocos(sedan):
    """The wheel-hop natural frequency (damper off) of the linearised equations, against MuJoCo's linearisation of the
    same corner with the same parameters (reference.mujoco_corner.hop_frequency), to 0.5 %."""
    mj = mujoco_reference()
    ref = mj.build(sedan.hardpoints, mj.example_parameters("sedan"))
    fz = mj.design_tyre_load(ref)
    f_ref = mj.hop_frequency(ref)
    model = Model(sedan, c_S=0.0, c_Tv=0.0)
    f, lam = linearised_frequency(model, sedan, fz)
    assert abs(f - f_ref) / f_ref < 0.005, (f, f_ref)
    assert np.sort(np.abs(lam))[0] < 1e-6 * np.abs(lam).max()  # the spin's zero: the spin has no stiffness


def test_the_road_step_response_is_mujocos(sedan):
    """A 20 mm road step from the static state, damper on (10 kN s/m): the wheel centre's travel and the spring's
    length over 1 s, against MuJoCo's (reference.mujoco_corner.step_response), each to 1 % of its peak excursion."""
    mj = mujoco_reference()
    ref = mj.build(sedan.hardpoints, mj.example_parameters("sedan"))
    fz = mj.design_tyre_load(ref)
    r = mj.step_response(ref, step=0.02, duration=1.0, dt_out=1e-3)
    model = Model(sedan, c_S=DAMPING, c_Tv=0.0)
    st, z_road = static_state(model, sedan, fz)
    run = Run(model, x_of(st), z_road + 0.02)
    z0 = float(st.K[2])
    t, y = run([z0, 0.0, 0.0], 1.0, r["t"], rtol=1e-10, atol=(1e-13, 1e-11, 1e-9))
    assert t.size == r["t"].size and np.allclose(t, r["t"], atol=1e-12)
    travel = y[0] - z0
    length = np.array([model.evaluate(run.closure(z), np.zeros(3), np.zeros(3), 0.0, 0.0, 0.0, 0.0, 0.0)["l_S"]
                       for z in y[0]])
    for name, ours, theirs in (("travel", travel, r["travel"]),
                               ("spring length", length - length[0], r["spring_length"] - r["spring_length"][0])):
        peak = np.max(np.abs(theirs))
        assert np.max(np.abs(ours - theirs)) < 0.01 * peak, (name, np.max(np.abs(ours - theirs)) / peak)



# --- the steering a freedom: the tie rod compliant (q = z_k, α_K, φ_W) ------------------------------------------

TIE_ROD_RATE = 2.0e6  # N/m: a test value (the steering's compliance lumped in the tie rod), not a default


class Derived:
    """derive's M and f (eom.equations_of_motion) at one corner's numbers, lambdified (development scaffolding)."""

    def __init__(self, model, steering):
        self.model = model
        m_sym, f_sym, subs = eom.equations_of_motion(steering)
        free = sorted((m_sym.free_symbols | f_sym.free_symbols), key=lambda s: s.name)
        geo = corner_values(model.corner)
        self.gsyms = sorted(geo, key=lambda s: s.name)
        self.geo = geo
        self.closure_ph = [s for s in free if s in subs]
        self.closure_fn = sympy.lambdify([list(eom.X), self.gsyms], [subs[s] for s in self.closure_ph], cse=True)
        self.prim_ph = {}
        for j, key in enumerate(model.prim_keys):
            (ph,), _ = eom.placeholders([sympy.Matrix([key])])
            self.prim_ph[ph[0]] = j
        self.args = [s for s in free if s not in subs and s not in self.prim_ph]
        self.fn = sympy.lambdify([self.closure_ph, list(self.prim_ph), self.args], [m_sym, f_sym], cse=True)
        self.values = {**{sym(n): v for n, v in model.params.items()}, **geo}

    def __call__(self, x, **rates):
        self.values.update({sym(k): v for k, v in rates.items()})
        prim = self.model._prim(x, self.model.geo)
        m, f = self.fn(self.closure_fn(x, [self.geo[s] for s in self.gsyms]), [prim[j] for j in self.prim_ph.values()],
                       [self.values[s] for s in self.args])
        return np.asarray(m, dtype=float), np.asarray(f, dtype=float).ravel()


def test_the_derived_m_and_f_are_lagranges(model, sedan):
    """derive's M(q) and f (eom.equations_of_motion: the reduction to the two freedoms by Cramer's rule, the tyre's
    N = max(0, ...) in it), evaluated at the same primitives, are the scaffolding's numerical reduction of
    Lagrange's equations, on and off the road, to 1e-12 relative."""
    derived = Derived(model, False)
    rng = np.random.default_rng(11)
    worst = 0.0
    for k, travel in enumerate(rng.uniform(-0.07, 0.07, 8)):
        st = closure.solve(sedan, travel)
        x = x_of(st)
        zd, phd = rng.uniform(-1.5, 1.5), rng.uniform(-100.0, 100.0)
        z_road = float(st.E[2]) + (rng.uniform(0.0, 0.04) if k % 2 else -0.01)  # every other one off the road
        z_road_dot = rng.uniform(-1.0, 1.0)
        m1, f1 = derived(x, z_k_dot=zd, phi_W_dot=phd, z_road=z_road, z_road_dot=z_road_dot)
        m2, f2 = model.lagrange(x, zd, phd, z_road, z_road_dot)
        a1, a2 = np.linalg.solve(m1, f1), np.linalg.solve(m2, f2)
        worst = max(worst, float(np.max(np.abs(m1 - m2) / np.abs(m2).max())),
                    float(np.max(np.abs(a1 - a2) / np.maximum(np.abs(a2), 1.0))))
    assert worst < 1e-12, worst


def steered_state(model, sedan, travel, turn):
    """x at the wheel travel of ``travel`` from the design pose with the upright turned ``turn`` [rad] about the
    kingpin off where the rigid tie rod holds it (θ_oa, θ_bc re-solved), and its state fields for the member loads."""
    from frontwheel import _linkage  # the closure's outputs at any angles (the kernel closure_outputs)
    st = closure.solve(sedan, travel)
    x = x_of(st)
    x[2] += turn
    z = float(st.K[2])
    for _ in range(30):
        r = np.asarray(model._res(x, model.geo, z), dtype=float).ravel()[:2]
        jac = np.asarray(model._jac(x, model.geo), dtype=float)[:2, :2]
        if np.max(np.abs(r)) < 1e-14:
            break
        x[:2] -= np.linalg.solve(jac, r)
    fields = {k: np.array(v) for k, v in _linkage._outputs(sedan, x, sedan.paper.points["i"], z, 1.0).items()}
    fields.update(theta_oa=x[0], theta_bc=x[1], alpha_K=x[2])
    return x, fields


def test_with_the_steering_free_the_paper_balances_and_lagrange_agree(sedan):
    """The tie rod compliant (k_I), the upright's rotation about the kingpin a freedom: the member-load balances ask a
    spring force and a tie-rod force of the spindle's load, (66) and the tie rod's law say what they give, and (38)
    holds the spin: the three equations' accelerations are derive's M and f's (Lagrange with the tie rod's energy),
    to 1e-12 of the largest acceleration of their unit, at random travels, turns about the kingpin (±10 mrad off
    the rigid tie rod's), rates and spins."""
    model = Model(sedan, c_Tv=500.0, k_I=TIE_ROD_RATE)
    derived = Derived(model, True)
    rng = np.random.default_rng(5)
    worst = 0.0
    for travel in rng.uniform(-0.07, 0.07, 8):
        x, fields = steered_state(model, sedan, travel, rng.uniform(-0.01, 0.01))
        qd = np.array([rng.uniform(-1.5, 1.5), rng.uniform(-2.0, 2.0)])
        phd = rng.uniform(-100.0, 100.0)
        z_road = float(fields["E"][2]) + rng.uniform(0.0, 0.04)
        z_road_dot = rng.uniform(-1.0, 1.0)
        m2, f2 = derived(x, z_k_dot=qd[0], alpha_K_dot=qd[1], phi_W_dot=phd, z_road=z_road, z_road_dot=z_road_dot)
        a2 = np.linalg.solve(m2, f2)
        # way 1: the closure's rates with α_K a coordinate (its row of J replaced by (0, 0, 1))
        jac = np.asarray(model._jac(x, model.geo), dtype=float)
        jac[2] = (0.0, 0.0, 1.0)
        g_ = np.linalg.solve(jac, np.array([[1.0, 0.0], [0.0, 0.0], [0.0, 1.0]]))
        xd = g_ @ qd
        jd = np.asarray(model._jdot(x, xd, model.geo), dtype=float).ravel()
        jd[2] = 0.0
        h = -np.linalg.solve(jac, jd)
        unit = np.eye(5)
        ld = loads.solve(sedan, fields, {n: unit[:, j] for j, n in enumerate(("X_r", "Y_r", "Z_r", "M_Wx_r", "M_Wz_r"))})
        w_s, w_i = np.asarray(ld.F_S, float), np.asarray(ld.F_I, float)
        rows = []
        for xdd, phdd in ((h, 0.0), (h + g_[:, 0], 0.0), (h + g_[:, 1], 0.0), (h, 1.0)):
            r0 = model.evaluate(x, xd, xdd, phd, phdd, z_road, z_road_dot, 0.0)
            r = model.evaluate(x, xd, xdd, phd, phdd, z_road, z_road_dot, model.tyre_force(r0["d_v"], r0["d_v_dot"]))
            m_r = wheel_axes(r["s"])
            f_r, m_w = m_r @ r["F"], m_r @ r["M"]
            spindle = np.array([f_r[0], f_r[1], f_r[2], m_w[0], m_w[2]])
            rows.append(np.array([w_s @ spindle, w_i @ spindle, r["s"] @ r["M"]]))
        tie_rod = TIE_ROD_RATE * (float(fields["tie_rod_length"]) - sedan.paper.l_I)
        m1 = np.column_stack([rows[k] - rows[0] for k in (1, 2, 3)])
        f1 = np.array([r["F_S"], tie_rod, 0.0]) - rows[0]
        a1 = np.linalg.solve(m1, f1)
        # each relative to the largest acceleration of its unit: the travel's (m/s^2), the rotations' (rad/s^2): the
        # kingpin's acceleration can be a small difference of the tie rod's and the spin's large terms
        scale = np.array([abs(a2[0]), max(abs(a2[1]), abs(a2[2])), max(abs(a2[1]), abs(a2[2]))])
        worst = max(worst, float(np.max(np.abs(a1 - a2) / np.maximum(scale, 1.0))))
    assert worst < 1e-12, worst
