"""Linkage closure: from a geometry and its motion inputs to every quantity of the paper.

:func:`solve` takes a :class:`frontwheel.geometry.DoubleWishbone`, the wheel
travel (or the lower ball joint's Δz_a, as the paper does) and the steering
input (rack travel, or the Pitman arm's angle α_P), each an array, broadcast
together, and solves the three constraints of the corner (kingpin length,
tie-rod length, the travel) for all states at once by a vectorised Newton
method whose residuals, Jacobian and step are the generated kernels
``closure_residual_*``, ``closure_step_*`` and ``closure_jacobian``.  The
unknowns are the paper's own angles θ_oa, θ_bc and α_K.

Conventions: paper xyz of the side (origin O, x forward, y outward, z up),
metres and radians; ``side`` is u, +1 left and -1 right.  Wheel travel is
the wheel centre's vertical displacement from the design pose, + = bump.
Rack travel moves the inner tie-rod joints along the body's y axis, + =
towards the vehicle's left.  α_P turns the Pitman arm about its axis
(right-hand rule, as the steering JSON's "Direction" points).

A state that cannot be assembled is reported (``ok`` False, ``reason`` and
``constraint``: the value of the offending constraint in metres); the other
states are kept.  There is no least-squares fallback.

Each state is solved independently, from the design pose moved to first
order in its inputs; a state Newton does not reach from there is solved
again by continuation (its inputs in eight steps from the design pose).  A
state that still does not converge is reported as not assembled, never
given as a wrong solution.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

import frontwheel as fw
from frontwheel.geometry import DoubleWishbone, PitmanSteering, describe

__all__ = ["solve", "Closure", "OUTPUTS", "TOLERANCE", "MAX_ITERATIONS"]

TOLERANCE = 1e-12  # m: every constraint (kingpin length, tie-rod length, travel) within this
MAX_ITERATIONS = 25
CONTINUATION_STEPS = 8  # for the states the first-order start does not reach
STEP_SMALL = 1e-6  # rad: once no state's Newton step is larger, check whether the constraints are met
_CONSTRAINTS = ("travel target", "kingpin length |AB| - l_B", "tie-rod length |HI| - l_I")
_REASONS = ("the travel cannot be reached (an arm would pass over centre)",
            "the arms cannot hold the kingpin's length (the ball joints are out of reach)",
            "the tie rod cannot reach the knuckle arm (too short or too long for this travel and steering)")


# Every output of solve(): what it is, its unit and its sign convention.  Points are (..., 3) in the
# paper's xyz frame of the side (origin O; add describe(g).origin for the suspension's frame).
OUTPUTS = {
    "ok": "bool: the state assembled (every constraint within the tolerance, nothing over centre)",
    "reason": "str: why a state did not assemble, with the offending constraint's value; '' if ok",
    "constraint": "m: the largest constraint residual of a state that did not converge (0 otherwise)",
    "wheel_travel": "m: the wheel centre's vertical travel from the design pose, + = bump",
    "ball_joint_dz": "m: the lower ball joint's vertical displacement Δz_a from the design pose (the paper's stroke)",
    "steering": "m or rad: the steering input as given (rack travel, + = to the vehicle's left; or α_P, right-hand "
                "about the Pitman arm's axis: + steers right, as a negative Chrono steering input does)",
    "side": "u: +1 left, -1 right",
    "target": "m: the height (z) the travel input asks of the wheel centre or the ball joint",
    "theta_oa": "rad: lower arm's angle θ_oa of (2), (16)",
    "theta_bc": "rad: upper arm's angle θ_bc of (3), (17)",
    "alpha_K": "rad: kingpin rotation angle α_K of (10), left positive on both wheels",
    "alpha_K_from_design": "rad: α_K minus its design value",
    "alpha": "rad: steer angle α of (4), left positive on both wheels",
    "sigma": "rad: camber σ of (4) against the body, top outward positive",
    "lam": "rad: kingpin inclination λ (front view), top inward positive",
    "gamma": "rad: caster γ (side view), top rearward positive",
    "theta_K": "rad: θ_K of (5), (6)",
    "eps": "rad: ε, the spindle's angle to the kingpin's downward direction (10)",
    "theta_L": "rad: θ_L of the lower arm's axis (2) (fixed in the body)",
    "phi_L": "rad: φ_L of the lower arm's axis (2)",
    "theta_U": "rad: θ_U of the upper arm's axis (3)",
    "phi_U": "rad: φ_U of the upper arm's axis (3)",
    "phi_kh": "rad: φ_kh, the knuckle arm GH from the spindle JK about the kingpin (fixed in the upright)",
    "A": "m: lower ball joint", "B": "m: upper ball joint", "G": "m: foot of H on the kingpin",
    "H": "m: outer tie-rod joint", "I": "m: inner tie-rod joint", "J": "m: the kingpin's point nearest the spindle",
    "K": "m: wheel centre", "E": "m: contact centre, one tyre radius below K in the wheel plane",
    "P": "m: spring seat on the lower arm", "spindle": "1: unit spin axis, outward",
    "toe_in": "rad: toe-in of this wheel, front of the wheel inward positive (= -u α)",
    "camber": "rad: camber = σ, top outward positive",
    "caster": "rad: caster = γ", "kpi": "rad: kingpin inclination = λ",
    "scrub_radius": "m: contact centre outboard of the kingpin axis where the axis meets the ground "
                    "(the horizontal plane through E), along the wheel's lateral axis on the ground: + = positive scrub",
    "trail": "m: mechanical trail, the kingpin axis at the ground ahead of the contact centre along the wheel's "
             "heading: + = positive trail",
    "kingpin_offset": "m: wheel centre outboard of the kingpin axis at the wheel centre's height, along the wheel's "
                      "lateral axis",
    "spring_length": "m: spring length l_S = |PQ| (20)",
    "spring_deflection": "m: δ = l_S(0) - l_S (21), compression positive (where the geometry has a free length)",
    "kingpin_length": "m: |AB| (held at its design value l_B)",
    "tie_rod_length": "m: |HI| (held at its design value l_I)",
    "camber_gain": "rad/m: dσ/d(wheel travel)",
    "bump_steer": "rad/m: dα/d(wheel travel), left positive",
    "toe_in_gain": "rad/m: d(toe-in)/d(wheel travel)",
    "steer_rate": "rad per steering unit: dα/d(steering input), the travel input of the solve held",
    "camber_per_steer": "rad per steering unit: dσ/d(steering input), the travel input of the solve held",
    "spring_rate": "1: dl_S/d(wheel travel) (negative: the spring shortens in bump)",
    "motion_ratio": "1: spring compression per wheel travel, -dl_S/d(wheel travel)",
    "dq_dtravel": "(..., 3): d(θ_oa, θ_bc, α_K)/d(wheel travel) [rad/m]",
    "dq_dsteering": "(..., 3): d(θ_oa, θ_bc, α_K)/d(steering input)",
}


@dataclass
class Closure:
    """Solved states: every field is an array over the broadcast shape of the inputs ((..., 3)
    for points).  ``ok`` marks the states that assembled; elsewhere the values are NaN and
    ``reason`` says why.  ``OUTPUTS[name]`` (or ``Closure.describe(name)``) gives each field's
    unit and convention."""

    @staticmethod
    def describe(name: str) -> str:
        return OUTPUTS[name]

    fields: dict

    def __getattr__(self, name):
        fields_ = self.__dict__.get("fields")
        if fields_ is None or name.startswith("__"):  # (copy and pickle look up dunders before fields exist)
            raise AttributeError(name)
        try:
            return fields_[name]
        except KeyError:
            raise AttributeError(f"no closure output {name!r}; have {sorted(fields_)}") from None

    def __getitem__(self, name):
        return self.fields[name]

    def keys(self):
        return self.fields.keys()


def _geometry_args(d):
    return (d.theta_L, d.phi_L, d.l_L, d.c, d.theta_U, d.phi_U, d.l_U, d.l_B, d.l_J, d.l_K, d.eps, d.spindle_offset,
            d.l_G, d.l_GH, d.phi_kh)


def _wheel_args(d):
    return (d.theta_L, d.phi_L, d.l_L, d.c, d.theta_U, d.phi_U, d.l_U, d.l_J, d.l_K, d.eps, d.spindle_offset)


def _own(v, u):
    """A vector of the left corner's frame in the side's own frame (the right corner mirrors y)."""
    out = np.array(v, dtype=np.float64, copy=True)
    out[..., 1] *= u
    return out


def inner_joint(g: DoubleWishbone, steering, u, d=None):
    """The inner tie-rod joint I of each state (paper xyz of the side) and its rate with respect to the
    steering input (``d``: ``describe(g)``, if already at hand)."""
    i0 = (describe(g) if d is None else d).points["i"]
    steering = np.asarray(steering, dtype=np.float64)
    u = np.asarray(u, dtype=np.float64)
    if isinstance(g.steering, PitmanSteering):
        move, rate = g.steering.link_translation(steering), g.steering.link_rate(steering)
    else:
        move = np.zeros(steering.shape + (3,))
        move[..., 1] = steering
        rate = np.zeros(steering.shape + (3,))
        rate[..., 1] = 1.0
    return i0 + _own(move, u), _own(rate, u)


def solve(g: DoubleWishbone, travel=0.0, steering=0.0, side=1.0, *, travel_of="wheel", rates=True,
          tolerance=TOLERANCE, max_iterations=MAX_ITERATIONS) -> Closure:
    """Solve the corner for every state of the broadcast inputs.

    travel: wheel travel [m] (``travel_of="wheel"``, the wheel centre's vertical displacement,
        + = bump) or the lower ball joint's Δz_a [m] (``travel_of="ball"``).
    steering: rack travel [m] (+ = towards the vehicle's left), or for a Pitman-arm geometry the
        arm's angle α_P [rad].
    side: u, +1 left, -1 right.
    rates: also the derivatives with respect to the wheel travel and the steering input, from the
        generated Jacobian (camber gain, bump steer, motion ratio).
    """
    if travel_of not in ("wheel", "ball"):
        raise ValueError(f"travel_of must be 'wheel' or 'ball', not {travel_of!r}")
    side_arr = np.asarray(side, dtype=np.float64)
    if not np.all((side_arr == 1.0) | (side_arr == -1.0)):
        raise ValueError("side must be +1 (left) or -1 (right)")
    travel, steering, u = np.broadcast_arrays(np.asarray(travel, dtype=np.float64),
                                              np.asarray(steering, dtype=np.float64), side_arr)
    bad_input = ~(np.isfinite(travel) & np.isfinite(steering))
    if np.any(bad_input):  # solved at the design pose, reported as not assembled
        travel, steering = np.where(bad_input, 0.0, travel), np.where(bad_input, 0.0, steering)
    d = describe(g)
    geo = _geometry_args(d)
    i, i_rate = inner_joint(g, steering, u, d)
    if travel_of == "wheel":
        target, step_k, res_k = d.points["k"][2] + travel, fw.closure_step_wheel, fw.closure_residual_wheel
    else:
        target, step_k, res_k = d.points["a"][2] + travel, fw.closure_step_ball, fw.closure_residual_ball
    shape = travel.shape
    q = _first_guess(g, d, travel, steering, u, travel_of)
    newton = lambda q, i, target, u: _newton(step_k, res_k, q, (*geo, i, d.l_I, target, u),  # noqa: E731
                                             tolerance, max_iterations)
    q, r, singular = newton(q, i, target, u)
    design = np.stack([np.full(shape, d.theta_oa), np.full(shape, d.theta_bc), u * d.alpha_K], axis=-1)

    def judge(q, r, design):
        """The turn nearest the design pose, the residuals, whether met, and whether over centre."""
        q = design + np.remainder(q - design + np.pi, 2 * np.pi) - np.pi
        turned = np.abs(q - design)
        r = np.where(np.isfinite(r), r, np.inf)
        met = np.asarray(np.all(np.abs(r) <= tolerance, axis=-1))  # (an array even for one state)
        return q, r, turned, met, np.asarray(met & (turned.max(axis=-1) > np.pi / 2))

    q, r, turned, met, over = judge(q, r, design)
    # States the first-order start did not reach (or reached only over centre): walk to them from the
    # design pose in steps of the inputs (continuation), each step's solution starting the next.
    retry = ~(met & ~over) & ~bad_input
    if np.any(retry):
        base = d.points["k"][2] if travel_of == "wheel" else d.points["a"][2]
        qs = design[retry]
        for frac in np.linspace(0.0, 1.0, CONTINUATION_STEPS + 1)[1:]:
            i_s, _ = inner_joint(g, frac * steering[retry], u[retry], d)
            qs, rs, _ = newton(qs, i_s, base + frac * travel[retry], u[retry])
        qs, rs, ts, ms, os_ = judge(qs, rs, design[retry])
        better = ms & ~os_
        idx = np.flatnonzero(retry)[better]  # (the arrays are fresh and contiguous: reshape(-1) is a view)
        q.reshape(-1, 3)[idx], r.reshape(-1, 3)[idx], turned.reshape(-1, 3)[idx] = qs[better], rs[better], ts[better]
        met.reshape(-1)[idx], over.reshape(-1)[idx], singular.reshape(-1)[idx] = True, False, False
    worst = np.argmax(np.abs(r), axis=-1)
    err = np.take_along_axis(r, worst[..., None], axis=-1)[..., 0]
    ok = met & ~over & ~bad_input
    reason = np.full(shape, "", dtype=object)
    names = ("the lower arm", "the upper arm", "the upright about the kingpin")
    for n in np.flatnonzero(~ok):
        idx = np.unravel_index(n, shape)
        if bad_input[idx]:
            reason[idx] = "the travel or steering input is not finite"
        elif over[idx]:
            k = int(np.argmax(turned[idx]))
            reason[idx] = (f"over centre: {names[k]} turned {np.degrees(turned[idx][k]):.1f}° from the design pose "
                           f"(more than 90°)")
        else:
            why = _REASONS[worst[idx]]
            if singular[idx]:
                why += "; the Jacobian became singular (a dead point)"
            reason[idx] = f"{why}: {_CONSTRAINTS[worst[idx]]} = {err[idx]:.3g} m"
    q[~ok] = np.nan
    with np.errstate(invalid="ignore", divide="ignore"):  # the states that did not assemble are NaN throughout
        out = _outputs(g, d, q, i, target, u, travel, steering)
        out.update(ok=ok, reason=reason, constraint=np.where(met | bad_input, 0.0, err))
        if rates:
            out.update(_rates(d, q, i, i_rate, u, out, travel_of))
    out["steering"] = np.where(bad_input, np.nan, steering) if np.any(bad_input) else steering
    if shape == ():  # scalar inputs, scalar outputs (points stay (3,))
        out = {k: (v[()] if isinstance(v, np.ndarray) else v) for k, v in out.items()}
    return Closure(out)


def _newton(step_k, res_k, q, params, tolerance, max_iterations):
    """Newton's method on every state at once: q (..., 3) the start; returns the solution, the
    residuals and which states met a singular Jacobian on the way."""
    q = np.array(q, dtype=np.float64)
    args = lambda q: (q[..., 0], q[..., 1], q[..., 2], *params)  # noqa: E731
    step = np.empty_like(q)
    singular = np.zeros(q.shape[:-1], dtype=bool)
    r = None
    with np.errstate(all="ignore"):
        for _ in range(max_iterations):
            step_k(*args(q), out=step)
            finite = np.isfinite(step)
            singular |= ~finite.all(axis=-1)
            np.add(q, step, out=q, where=finite)  # a state whose Jacobian is singular keeps its last iterate
            # Newton converges quadratically: after steps this small the constraints are usually met
            # to rounding; check them, and go on only if some state is not there yet
            if not np.any(np.abs(step) > STEP_SMALL):  # (NaN steps do not keep the loop going)
                r = res_k(*args(q))
                if not np.any(np.abs(r) > tolerance):
                    break
                r = None
        if r is None:
            r = res_k(*args(q))
    return q, r, singular


def _first_guess(g, d, travel, steering, u, travel_of):
    """The design pose moved to first order, q0 + (dq/d travel) travel + (dq/d steering) steering,
    with the rates of each side's design pose: about two Newton steps fewer than from the design."""
    q = np.empty(travel.shape + (3,))
    for side in (1.0, -1.0):
        sel = u == side
        if not np.any(sel):
            continue
        base = np.array([d.theta_oa, d.theta_bc, side * d.alpha_K])
        i, i_rate = inner_joint(g, 0.0, np.array(side), d)
        out = _outputs(g, d, base, i, np.array(d.points["k"][2]), np.array(side), np.array(0.0), np.array(0.0))
        r = _rates(d, base, i, i_rate, np.array(side), out)
        dq_t, dq_s = r["dq_dtravel"], r["dq_dsteering"]
        if travel_of == "ball":  # per unit Δz_a: the ball joint turns about the arm's axis, dA/dθ_oa = -x_L × A
            dq_t = dq_t / (-np.cross(_arm_axis(d), out["A"]))[2] / dq_t[0]
        q[sel] = base + dq_t * travel[sel][..., None] + dq_s * steering[sel][..., None]
    return q


def _arm_axis(d):
    """x_L of (2): the lower arm's axis, (cos φ_L cos θ_L, cos φ_L sin θ_L, sin φ_L)."""
    return np.array([np.cos(d.phi_L) * np.cos(d.theta_L), np.cos(d.phi_L) * np.sin(d.theta_L), np.sin(d.phi_L)])


def _outputs(g, d, q, i, target, u, travel, steering):
    th_oa, th_bc, a_K = q[..., 0], q[..., 1], q[..., 2]
    w = fw.closure_wheel(th_oa, th_bc, a_K, *_wheel_args(d), u, g.wheel_radius)
    k, e, s = w[..., 0, :], w[..., 1, :], w[..., 2, :]
    jo = fw.closure_joints(th_oa, th_bc, a_K, d.theta_L, d.phi_L, d.l_L, d.c, d.theta_U, d.phi_U, d.l_U,
                           d.l_G, d.l_GH, d.phi_kh, u)
    a, b, h = jo[..., 0, :], jo[..., 1, :], jo[..., 2, :]
    kp = (b - a) / fw.spring_length(a, b)[..., None]
    j = a + d.l_J * kp
    gpt = a + d.l_G * kp
    # the spring seat is fixed in the lower arm, which turns about its axis x_L through O: P is the same
    # combination of x_L, A and x_L × A in every state
    x_L = _arm_axis(d)
    basis0 = np.array([x_L, d.points["a"], np.cross(x_L, d.points["a"])])
    coef = np.linalg.solve(basis0.T, d.points["p"])
    p = coef[0] * x_L + coef[1] * a + coef[2] * np.cross(x_L, a)
    lam, gamma = np.arctan2(-kp[..., 1], kp[..., 2]), np.arctan2(-kp[..., 0], kp[..., 2])
    alpha = u * np.arctan2(-s[..., 0], s[..., 1])  # (4): the spindle y_r = (-u sin α cos σ, cos α cos σ, -sin σ)
    sigma = np.arcsin(np.clip(-s[..., 2], -1.0, 1.0))
    # the kingpin axis meets the ground plane through E (horizontal in the body) at g_pt
    t = (e[..., 2] - a[..., 2]) / kp[..., 2]
    ground = a + t[..., None] * kp  # where the kingpin axis meets the ground plane (horizontal, through E)
    tc = (k[..., 2] - a[..., 2]) / kp[..., 2]
    at_centre = a + tc[..., None] * kp
    # the wheel's own axes on the ground (SAE/ISO): heading f = spindle × z, lateral l = z × f (outward)
    f = np.stack([s[..., 1], -s[..., 0], np.zeros_like(s[..., 0])], axis=-1)
    f /= np.hypot(s[..., 0], s[..., 1])[..., None]
    lat = np.stack([-f[..., 1], f[..., 0]], axis=-1)
    spring = fw.spring_length(p, d.points["q"])
    out = dict(
        wheel_travel=k[..., 2] - d.points["k"][2], ball_joint_dz=a[..., 2] - d.points["a"][2],
        steering=steering, side=u, target=target,
        theta_oa=th_oa, theta_bc=th_bc, alpha_K=a_K, alpha_K_from_design=a_K - u * d.alpha_K,
        alpha=alpha, sigma=sigma, lam=lam, gamma=gamma, theta_K=fw.kingpin_theta_K(gamma, lam),
        eps=np.arccos(np.clip(-np.sum(s * kp, axis=-1), -1.0, 1.0)),
        theta_L=np.full_like(th_oa, d.theta_L), phi_L=np.full_like(th_oa, d.phi_L),
        theta_U=np.full_like(th_oa, d.theta_U), phi_U=np.full_like(th_oa, d.phi_U),
        phi_kh=np.full_like(th_oa, d.phi_kh),
        A=a, B=b, G=gpt, H=h, I=i, J=j, K=k, E=e, P=p, spindle=s,
        toe_in=-u * alpha, camber=sigma, caster=gamma, kpi=lam,
        scrub_radius=np.sum((e - ground)[..., :2] * lat, axis=-1), trail=np.sum((ground - e)[..., :2] * f[..., :2], axis=-1),
        kingpin_offset=np.sum((k - at_centre)[..., :2] * lat, axis=-1), spring_length=spring,
        kingpin_length=fw.spring_length(a, b), tie_rod_length=fw.spring_length(h, i),  # (20): |PQ| of any two points
    )
    if g.spring_free_length is not None:
        out["spring_deflection"] = fw.spring_deflection(g.spring_free_length, spring)
    return out


def _rates(d, q, i, i_rate, u, out, travel_of="wheel"):
    """Derivatives with respect to the wheel travel and the steering input: dq = J^-1 (-∂r/∂input)
    with the generated Jacobian of the wheel-travel residuals (implicit function theorem).  The
    steering rates hold the travel input of the solve fixed: the wheel centre's height, or with
    travel_of="ball" the ball joint's (Δz_a)."""
    th_oa, th_bc, a_K = q[..., 0], q[..., 1], q[..., 2]
    jac = fw.closure_jacobian(th_oa, th_bc, a_K, *_geometry_args(d), i, d.l_I, out["target"], u)
    hi = out["H"] - i
    dr3 = -np.sum(hi / np.linalg.norm(hi, axis=-1, keepdims=True) * i_rate, axis=-1)  # ∂r3/∂(steering)
    rhs = np.zeros(q.shape + (2,))
    rhs[..., 0, 0] = 1.0  # ∂r1/∂z_k = -1
    rhs[..., 2, 1] = -dr3
    bad = ~np.all(np.isfinite(jac), axis=(-2, -1))
    jac = np.where(bad[..., None, None], np.eye(3), jac)
    dq = np.linalg.solve(jac, rhs)
    dq[bad] = np.nan
    if travel_of == "ball":  # hold the ball joint's height, i.e. θ_oa (z_A depends on θ_oa alone)
        dq[..., :, 1] -= dq[..., :, 0] * (dq[..., 0, 1] / dq[..., 0, 0])[..., None]
    ds = np.einsum("...ij,...jk->...ik", fw.closure_spindle_rates(th_oa, th_bc, a_K, *_wheel_args(d), u), dq)
    s = out["spindle"]
    dsigma = -ds[..., 2, :] / np.cos(out["sigma"])[..., None]
    dalpha = u[..., None] * (-s[..., 1, None] * ds[..., 0, :] + s[..., 0, None] * ds[..., 1, :]) / \
        (s[..., 0] ** 2 + s[..., 1] ** 2)[..., None]
    # the spring seat turns with the lower arm about its axis x_L: dP/dθ_oa = -x_L × P (frame (2))
    dp = -np.cross(_arm_axis(d), out["P"])
    pq = out["P"] - d.points["q"]
    dl = np.sum(pq * dp, axis=-1) / np.linalg.norm(pq, axis=-1)
    return dict(camber_gain=dsigma[..., 0], bump_steer=dalpha[..., 0], toe_in_gain=-u * dalpha[..., 0],
                steer_rate=dalpha[..., 1], camber_per_steer=dsigma[..., 1],
                spring_rate=dl * dq[..., 0, 0], motion_ratio=-dl * dq[..., 0, 0], dq_dtravel=dq[..., 0],
                dq_dsteering=dq[..., 1])
