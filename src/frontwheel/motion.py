"""The motion of one front wheel system: its equations of motion M(q) q̈ = f, their exact Jacobian, the linear
model at an operating point and its modes.

The model (docs/motion.md): the linkage's freedoms and the wheel's spin, body fixed.  The wheel is the only body with
mass (W_W/g, J_W about its spindle, J'_W about a diameter, (34)-(39)); the kingpin part and the arms are massless
(§4.3); the spring and damper (66) act along P-Q (19); the tyre pushes N = max(0, k_Tv Δ_v + c_Tv Δ̇_v) along z at
the contact centre E, Δ_v = z_road - z_E its radial deflection over the road's height under E (no side force: no
slip angle at rest).  ``steering``:

* ``"held"``: the tie rod rigid, the inner joint I where the steering input holds it.  Coordinates q = (z_k, φ_W):
  the wheel centre's height z_k [m] (the closure's travel coordinate, xyz) and the spin φ_W [rad]; the state
  y = (z_k, ż_k, φ̇_W) (φ_W is cyclic: nothing depends on it).
* ``"compliant"``: the tie rod a spring of rate k_I along H-I (the steering's compliance lumped in it), the upright's
  kingpin rotation α_K a freedom: q = (z_k, α_K, φ_W), y = (z_k, α_K, ż_k, α̇_K, φ̇_W).

The inputs are the road's height under E and its rate, u = (z_road, ż_road) [m, m/s].  Everything is evaluated by the
generated kernels eom_held / eom_steered ([M | f]) and eom_held_jacobian / eom_steered_jacobian (∂(M q̈ - f) in the
coordinates, their rates and the inputs, exact), at the closure's state of z_k (and α_K): derive/model/eom.py derives
them from the paper's balances and from Lagrange's equations.  Either corner: the right one (u = -1) in its own axes
(DESIGN §3: y mirrored), where its motion is the left's mirror image (z_k and φ_W the same, α_K opposite: the
kernels' parities, tests/test_mirror.py and tests/test_eom.py).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace

import numpy as np

import frontwheel as fw
from frontwheel import _linkage
from frontwheel import closure as _closure
from frontwheel.model import Corner

__all__ = ["Parameters", "WheelSystem", "OperatingPoint", "Linear", "Modes", "STEERING", "SIDES"]

STEERING = ("held", "compliant")
SIDES = {"left": 1.0, "right": -1.0}  # u of DESIGN §3


@dataclass(frozen=True)
class Parameters:
    """What the motion adds to a corner's hardpoints, each with its default and the default's source.

    wheel_mass [kg]: 25.803, what Chrono's Sedan puts on its spindle body: the Spindle (Sedan_DoubleWishbone.json,
        1.103 kg), the Wheel (Sedan_Wheel.json, 13.2 kg) and the tyre (Sedan_TMeasyTire.json, 11.5 kg).
    spin_inertia J_W [kg m^2]: 0.779496, the same three parts' moments about the spin axis (0.000496 + 0.1 + 0.679).
    diameter_inertia J'_W [kg m^2]: 0.4934995: J_W / 2 plus each part's axial spread m w^2 / 12 over its width (the
        Wheel's 0.205 m, the tyre's 0.245 m); Chrono's own moments about a diameter (0.256478 in all) are not a rigid
        body's with that J_W (it needs 2 J'_W >= J_W).
    spring_rate k_S [N/m], free_length l_S(0) [m]: None, the corner's (``Corner.spring``: its file's; the Sedan's
        500 000 and 0.51).
    damping c_S [N s/m]: 10 000, the Sedan's Shock "Damping Coefficient" (Sedan_DoubleWishbone.json), on P-Q.
    tyre_rate k_Tv [N/m]: 200 000, a typical passenger tyre's vertical rate.
    tyre_damping c_Tv [N s/m]: 0 (the paper's tyre is a spring).
    tie_rod_rate k_I [N/m]: 2 000 000, the steering's compliance lumped in the tie rod (``steering="compliant"``
        only): a stated assumption, not a measured value.
    gravity g [m/s^2]: 9.80665, standard gravity (as loads.corner's wheel weight).
    """

    wheel_mass: float = 25.803
    spin_inertia: float = 0.779496
    diameter_inertia: float = 0.4934994583333333
    spring_rate: float | None = None
    free_length: float | None = None
    damping: float = 10_000.0
    tyre_rate: float = 200_000.0
    tyre_damping: float = 0.0
    tie_rod_rate: float = 2.0e6
    gravity: float = 9.80665

    def __post_init__(self):
        for f in fields(self):
            v = getattr(self, f.name)
            if v is None and f.name in ("spring_rate", "free_length"):
                continue
            if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)) or not math.isfinite(v):
                raise ValueError(f"{f.name} must be a finite number, not {v!r}")
            zero_ok = f.name in ("damping", "tyre_damping")
            if v < 0 or (v == 0 and not zero_ok):
                raise ValueError(f"{f.name} must be {'at least 0' if zero_ok else 'positive'}, not {v!r}")
            object.__setattr__(self, f.name, float(v))
        if 2 * self.diameter_inertia < self.spin_inertia:
            raise ValueError(f"diameter_inertia {self.diameter_inertia} is less than half the spin_inertia "
                             f"{self.spin_inertia}: no rigid wheel has these moments")


@dataclass(frozen=True)
class OperatingPoint:
    """A state of the wheel system and its inputs: y (the state vector, ``WheelSystem.states``) and u = (z_road,
    ż_road); ``closure``: the linkage's state at y (the closure's fields)."""

    y: np.ndarray
    u: np.ndarray
    x: np.ndarray  # the closure's angles (θ_oa, θ_bc, α_K) at y
    closure: object = None


@dataclass(frozen=True)
class Modes:
    """The modes of a linear model: one entry per mode (a complex pair counted once, a real eigenvalue alone), in
    order of frequency.  frequency_hz: the damped natural frequency's undamped value |λ| / 2π [Hz]; damping_ratio:
    -Re λ / |λ| (1 and more: not oscillating); eigenvalue: λ [1/s]; shape: the eigenvector's coordinate part (the
    states that are coordinates), scaled to its largest entry 1 in magnitude; dominant: the name of what dominates
    it (``WheelSystem.MODE_NAMES``)."""

    frequency_hz: np.ndarray
    damping_ratio: np.ndarray
    eigenvalue: np.ndarray
    shape: np.ndarray
    dominant: tuple


@dataclass(frozen=True)
class Linear:
    """The linear model at an operating point: ẏ = A δy + B δu, z = C δy + D δu, with names (``states``,
    ``inputs``, ``outputs``) and units; δ from the operating point.  The inputs are the road's height under the
    contact centre and its rate: a road profile gives both (ż_road = s z_road in a frequency response)."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    states: tuple
    inputs: tuple
    outputs: tuple
    point: OperatingPoint
    system: object = field(repr=False, default=None)

    def modes(self) -> Modes:
        lam, vec = np.linalg.eig(self.A)
        keep = [k for k in range(lam.size) if lam[k].imag >= 0 and abs(lam[k]) > 1e-9 * max(1.0, np.abs(lam).max())]
        keep.sort(key=lambda k: (abs(lam[k]), k))
        nq = self.system.n_coordinates
        shapes, names = [], []
        for k in keep:
            v = vec[:nq, k]
            if np.abs(v).max() == 0:  # a rate-only mode (the spin): its rate part
                v = vec[:, k]
            v = v / v[np.argmax(np.abs(v))]
            shapes.append(v)
            names.append(self.system.mode_name(vec[:, k]))
        lam_k = lam[keep]
        mag = np.abs(lam_k)
        return Modes(mag / (2 * math.pi), -lam_k.real / mag, lam_k, np.array(shapes), tuple(names))

    def frequency_response(self, frequency_hz) -> np.ndarray:
        """The outputs' response to the road's height, per unit road height [output unit per m], complex, at each
        frequency [Hz]: (..., n_outputs); the rate input is the height's derivative (ż_road = j ω z_road)."""
        f = np.asarray(frequency_hz, dtype=float)
        s = 2j * math.pi * f[..., None, None]
        n = self.A.shape[0]
        b = self.B[:, 0] + s[..., 0] * self.B[:, 1]  # (..., n)
        d = self.D[:, 0] + s[..., 0, 0, None] * self.D[:, 1]
        x = np.linalg.solve(s * np.eye(n) - self.A, b[..., None])[..., 0]
        return np.einsum("ij,...j->...i", self.C, x) + d


def _params(corner, p):
    k_S = corner.spring.rate if p.spring_rate is None else p.spring_rate
    l0 = corner.spring.free_length if p.free_length is None else p.free_length
    if k_S is None or l0 is None:
        raise ValueError(f"{corner.name}: give the spring's rate and free length (the corner has none)")
    return {"W_W": p.wheel_mass * p.gravity, "g": p.gravity, "J_W": p.spin_inertia, "J_W_p": p.diameter_inertia,
            "k_S": k_S, "c_S": p.damping, "l_s0": l0, "k_Tv": p.tyre_rate, "c_Tv": p.tyre_damping,
            "k_I": p.tie_rod_rate}


class WheelSystem:
    """One wheel system's equations of motion at a corner (see the module's docstring).

    corner: a :class:`frontwheel.model.Corner` (or its hardpoints); steering: "held" or "compliant"; steering_input:
    the rack's travel [m] (or the Pitman arm's angle [rad]) that holds the inner tie-rod joint I; side: "left" (u =
    +1, the default) or "right" (u = -1), its coordinates in the side's own axes; parameters: a
    :class:`Parameters` (default ``Parameters()``), or its fields as keywords."""

    MODE_NAMES = {"z_k": "wheel hop", "alpha_K": "steering", "phi_W_dot": "spin"}

    def __init__(self, corner, steering="held", steering_input=0.0, parameters: Parameters | None = None, *,
                 side="left", **kw):
        if steering not in STEERING:
            raise ValueError(f"steering must be one of {STEERING}, not {steering!r}")
        if side not in SIDES:
            raise ValueError(f"side must be one of {tuple(SIDES)}, not {side!r}")
        self.side, self.u = side, SIDES[side]
        self.corner = Corner.of(corner)
        self.steering = steering
        self.parameters = replace(parameters or Parameters(), **kw)
        self.values = _params(self.corner, self.parameters)
        d = self.corner.paper
        self.inner = np.asarray(_closure.inner_joint(self.corner, steering_input, self.u, rate=False)[0], dtype=float)
        self.steering_input = float(steering_input)
        self._geometry = (d.theta_L, d.phi_L, d.l_L, d.c, d.theta_U, d.phi_U, d.l_U, d.l_B, d.l_J, d.l_K, d.eps,
                          d.spindle_offset, d.l_G, d.l_GH, d.phi_kh, self.inner, d.l_I, d.p_L, d.points["q"],
                          self.corner.hardpoints.wheel_radius)
        held = steering == "held"
        self._kernel = fw.eom_held if held else fw.eom_steered
        self._jacobian = fw.eom_held_jacobian if held else fw.eom_steered_jacobian
        names = ("W_W", "g", "J_W", "J_W_p", "k_S", "c_S", "l_s0", "k_Tv", "c_Tv") + (() if held else ("k_I",))
        self._params = tuple(self.values[n] for n in names)
        self.coordinates = ("z_k",) if held else ("z_k", "alpha_K")
        self.states = self.coordinates + tuple(c + "_dot" for c in self.coordinates) + ("phi_W_dot",)
        self.inputs = ("z_road", "z_road_dot")
        self.outputs = ("wheel_travel", "spring_force", "tyre_load")
        self.units = {"z_k": "m", "alpha_K": "rad", "z_k_dot": "m/s", "alpha_K_dot": "rad/s", "phi_W_dot": "rad/s",
                      "z_road": "m", "z_road_dot": "m/s", "wheel_travel": "m", "spring_force": "N", "tyre_load": "N"}
        self.design = _closure.solve(self.corner, 0.0, steering_input, self.u)
        self._setup = _linkage.Setup(self.corner, "wheel", _closure.TOLERANCE, _closure.MAX_ITERATIONS)
        self.z_design = float(self.design.K[..., 2])

    n_coordinates = property(lambda self: len(self.coordinates))

    # --- the closure at the coordinates -----------------------------------------------------------------------
    def closure_angles(self, z_k, alpha_K=None):
        """(θ_oa, θ_bc, α_K) at the wheel centre's height z_k (and, compliant, the kingpin rotation α_K) [rad]; the
        closure's state at z_k with the tie rod rigid (closure.solve) first, then, with α_K given, the kingpin's
        length and the travel re-solved for θ_oa, θ_bc by Newton's method on the generated residual and Jacobian."""
        travel = np.asarray(z_k, dtype=float) - self.z_design
        x = self._first_order_newton(travel)
        if x is None:  # a state the first-order start does not solve on the design branch: closure.solve's way
            st = _closure.solve(self.corner, travel, self.steering_input, self.u, rates=False)
            if not np.all(st.ok):
                raise ValueError(f"the corner does not assemble at z_k {z_k}: {np.asarray(st.reason).ravel()[0]}")
            x = np.stack([np.asarray(st.theta_oa), np.asarray(st.theta_bc), np.asarray(st.alpha_K)], axis=-1)
        if alpha_K is None:
            return x
        x = x.copy()
        x[..., 2] = alpha_K
        g = self._geometry[:17]
        for _ in range(30):
            r = fw.closure_residual_wheel(x[..., 0], x[..., 1], x[..., 2], *g, z_k, self.u)[..., :2]
            if np.max(np.abs(r)) < 1e-13:
                return x
            jac = fw.closure_jacobian(x[..., 0], x[..., 1], x[..., 2], *g, z_k, self.u)[..., :2, :2]
            x[..., :2] -= np.linalg.solve(jac, r[..., None])[..., 0]
        raise ValueError(f"the closure with α_K given did not converge at z_k {z_k}, α_K {alpha_K}")

    def _first_order_newton(self, travel):
        """closure.solve's first step alone (its states' angles, bit for bit), or None where it does not solve every
        state: the states of an integration step are near the design pose, where it always does."""
        flat = travel.reshape(-1)
        n = flat.size
        if n == 0 or not np.all(np.isfinite(flat)):
            return None
        u = np.full(n, self.u)
        steering = np.full(n, self.steering_input)
        q, *_, good, _ = _linkage.first_order_newton(self._setup, flat, steering, u, np.broadcast_to(self.inner, (n, 3)))
        return q.reshape(travel.shape + (3,)) if good.all() else None

    def _split(self, y):
        y = np.asarray(y, dtype=float)
        n = self.n_coordinates
        return y[..., :n], y[..., n:2 * n], y[..., 2 * n]

    def _x(self, q):
        return self.closure_angles(q[..., 0], None if self.n_coordinates == 1 else q[..., 1])

    def _args(self, x, qd, phd, u):
        u = np.asarray(u, dtype=float)
        return (x[..., 0], x[..., 1], x[..., 2], *np.moveaxis(qd, -1, 0), phd, u[..., 0], u[..., 1], *self._geometry)

    # --- the equations ----------------------------------------------------------------------------------------
    def mass_forcing(self, y, u, x=None):
        """(M, f) of M q̈ = f at the states y (..., n_states) and inputs u (..., 2): M (..., n, n), f (..., n), q̈ =
        (z̈_k, [α̈_K,] φ̈_W)."""
        q, qd, phd = self._split(y)
        x = self._x(q) if x is None else x
        out = self._kernel(*self._args(x, qd, phd, u), *self._params, self.u)
        return out[..., :-1], out[..., -1]

    def accelerations(self, y, u, x=None):
        """q̈ = M⁻¹ f at the states y and inputs u: (..., n) [m/s^2, rad/s^2]."""
        m, f = self.mass_forcing(y, u, x)
        return np.linalg.solve(m, f[..., None])[..., 0]

    def rate(self, y, u, x=None):
        """ẏ: the coordinates' rates and q̈ without φ̈_W's angle (the state's derivative, (..., n_states))."""
        q, qd, _ = self._split(y)
        return np.concatenate([qd, self.accelerations(y, u, x)], axis=-1)

    def static(self, tyre_load, **kw) -> OperatingPoint:
        """The static operating point at tyre load ``tyre_load`` [N]: the wheel at rest where the spring carries the
        tyre load and the wheel's own weight (frontwheel.loads.corner, the same spring), the road where the tyre
        carries that load (z_road = z_E + N / k_Tv) and the steering at the tie rod's free length."""
        from frontwheel import loads

        st, _ = loads.corner(self.corner, tyre_load, steering=self.steering_input, side=self.u,
                             spring_rate=self.values["k_S"], free_length=self.values["l_s0"],
                             wheel_weight=self.values["W_W"], **kw)
        if not bool(np.all(st.ok)):
            raise ValueError(f"no static corner at tyre load {tyre_load} N: {st.reason}")
        x = np.array([float(st.theta_oa), float(st.theta_bc), float(st.alpha_K)])
        z = float(st.K[2])
        nq = self.n_coordinates
        q = (z,) if nq == 1 else (z, x[2])
        y = np.array(q + (0.0,) * nq + (0.0,))
        u = np.array([float(st.E[2]) + tyre_load / self.values["k_Tv"], 0.0])
        if nq == 1:
            return OperatingPoint(y, u, x, st)
        # the compliant tie rod carries the static F_I stretched: Newton's method on the coordinates and the road's
        # height, for f = 0 and the tyre load N = k_Tv (z_road - z_E) = tyre_load, from the rigid tie rod's state
        k_T = self.values["k_Tv"]
        for _ in range(20):
            m, f = self.mass_forcing(y, u, x)
            point = OperatingPoint(y, u, x)
            z_e = float(fw.closure_wheel(x[0], x[1], x[2], *self._wheel_args(), self.u,
                                         self.corner.hardpoints.wheel_radius)[1, 2])
            g = np.append(f[:nq], k_T * (u[0] - z_e) - tyre_load)
            if np.max(np.abs(g[:nq])) < 1e-10 * tyre_load and abs(g[nq]) < 1e-10 * tyre_load:
                return OperatingPoint(y, u, x, st)
            de = self._jacobian(*self._args(x, y[nq:2 * nq], y[2 * nq], u), *np.zeros(nq + 1), *self._params, self.u)
            _, dze = self._spring_and_contact_rates(point)
            jac = np.zeros((nq + 1, nq + 1))
            jac[:nq, :nq], jac[:nq, nq] = de[:nq, :nq], de[:nq, 2 * nq + 1]  # ∂e/∂q, ∂e/∂z_road (e = -f here)
            jac[nq, :nq], jac[nq, nq] = -k_T * dze, k_T
            step = np.linalg.solve(jac, np.append(f[:nq], -g[nq]))  # e = M q̈ - f = -f at rest
            y[:nq] += step[:nq]
            u[0] += step[nq]
            x = self._x(y[:nq])
        raise ValueError(f"the compliant static corner at tyre load {tyre_load} N did not converge")

    def point(self, y, u) -> OperatingPoint:
        """An operating point at state y and inputs u (any state: the linear model there is the tangent one)."""
        y, u = np.asarray(y, dtype=float), np.asarray(u, dtype=float)
        q, _, _ = self._split(y)
        return OperatingPoint(y, u, self._x(q))

    def jacobian(self, y, u, x=None):
        """(∂ẏ/∂y, ∂ẏ/∂u) at the state y and inputs u, exact (the generated Jacobian of M q̈ - f, solved with M)."""
        q, qd, phd = self._split(y)
        x = self._x(q) if x is None else x
        m, f = self.mass_forcing(y, u, x)
        acc = np.linalg.solve(m, f[..., None])[..., 0]
        de = self._jacobian(*self._args(x, qd, phd, u), *np.moveaxis(acc, -1, 0), *self._params, self.u)
        nq = self.n_coordinates
        dacc = -np.linalg.solve(m, de)  # (..., n, columns): q, q̇ (without φ̇), φ̇, z_road, ż_road
        ns = 2 * nq + 1
        a = np.zeros(y.shape[:-1] + (ns, ns))
        a[..., :nq, nq:2 * nq] = np.eye(nq)
        a[..., nq:, :] = dacc[..., :, :ns]  # the rows q̈ = (z̈_k, [α̈_K,] φ̈_W): the rates' derivatives, in order
        b = np.zeros(y.shape[:-1] + (ns, 2))
        b[..., nq:, :] = dacc[..., :, ns:]
        return a, b

    def linearise(self, point: OperatingPoint) -> Linear:
        """The linear model at ``point`` (``static`` or ``point``): A, B exact, and the outputs' C, D: the wheel
        travel δz_k [m], the spring-damper force along P-Q, compression positive [N], and the tyre's normal force
        [N] (k_Tv, c_Tv on the radial deflection; in contact)."""
        a, b = self.jacobian(point.y, point.u, point.x)
        nq, ns = self.n_coordinates, a.shape[0]
        c, d = np.zeros((3, ns)), np.zeros((3, 2))
        c[0, 0] = 1.0
        dls, dze = self._spring_and_contact_rates(point)
        k_S, c_S, k_T, c_T = (self.values[n] for n in ("k_S", "c_S", "k_Tv", "c_Tv"))
        c[1, :nq] = -k_S * dls
        c[1, nq:2 * nq] = -c_S * dls
        c[2, :nq] = -k_T * dze
        c[2, nq:2 * nq] = -c_T * dze
        d[2] = (k_T, c_T)
        return Linear(a, b, c, d, self.states, self.inputs, self.outputs, point, self)

    def _spring_and_contact_rates(self, point):
        """∂l_S/∂q and ∂z_E/∂q at the point (the linkage's coordinates), by the closure's generated Jacobian: the
        closure's rates ∂x/∂q = J⁻¹ B and the rates of P (on the lower arm) and of E (the spindle's)."""
        x, d = point.x, self.corner.paper
        g = self._geometry[:17]
        jac = fw.closure_jacobian(x[0], x[1], x[2], *g, point.y[0], self.u)
        if self.n_coordinates == 1:
            bq = np.array([[1.0], [0.0], [0.0]])
        else:
            jac = jac.copy()
            jac[2] = (0.0, 0.0, 1.0)
            bq = np.array([[1.0, 0.0], [0.0, 0.0], [0.0, 1.0]])
        dx = np.linalg.solve(jac, bq)  # (3, nq)
        out = fw.closure_outputs(x[0], x[1], x[2], *self._wheel_args(), self.u, d.l_G, d.l_GH, d.phi_kh, self.inner,
                                 d.p_L, d.points["q"], self.corner.hardpoints.wheel_radius)
        p = out[21:24]
        s = out[24:27]
        q_pt = np.asarray(d.points["q"], dtype=float)
        # P = m_L^T p_L turns with θ_oa about the lower arm's axis x_L through O; (2) turns the frame by +θ_oa about
        # x_L, so a point fixed in the arm moves as dP/dθ_oa = -x_L × P (tests/test_motion.py: the closure's own
        # dl_S/d travel)
        axis = self._lower_axis()
        dp = -np.cross(axis, p)
        dls = (p - q_pt) @ dp / np.linalg.norm(p - q_pt) * dx[0]
        ds = fw.closure_spindle_rates(x[0], x[1], x[2], *self._wheel_args(), self.u) @ dx  # (3, nq)
        r = self.corner.hardpoints.wheel_radius
        dze = np.eye(1, self.n_coordinates)[0] + r * s[2] * ds[2] / math.sqrt(1.0 - s[2] ** 2)
        return dls, dze

    def _wheel_args(self):
        d = self.corner.paper
        return (d.theta_L, d.phi_L, d.l_L, d.c, d.theta_U, d.phi_U, d.l_U, d.l_J, d.l_K, d.eps, d.spindle_offset)

    def _lower_axis(self):
        """The lower arm's pivot axis x_L in xyz: the first row of m_L (2) at θ_oa = 0 (the axis is fixed)."""
        d = self.corner.paper
        return np.asarray(fw.lower_arm_frame(d.theta_L, d.phi_L, 0.0))[0]

    def mode_name(self, v) -> str:
        """What dominates eigenvector v: the coordinate (or, for a rate-only mode, the rate) with the largest share
        of the mode's energy-weighted amplitude (|v_i| times the coordinate's scale: 1 m of travel against the
        wheel radius's worth of kingpin rotation)."""
        nq = self.n_coordinates
        scale = np.array([1.0] + [self.corner.hardpoints.wheel_radius] * (nq - 1))
        amp = np.abs(v[:nq]) * scale
        if amp.max() < 1e-12 * max(np.abs(v).max(), 1e-300):
            return self.MODE_NAMES["phi_W_dot"]
        return self.MODE_NAMES[self.coordinates[int(np.argmax(amp))]]
