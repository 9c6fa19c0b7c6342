"""Cross-checks of §4.1's rotational equations (37)-(40): each printed term against an independent route,
the mirror rule of every term and kernel, and the physical sense of the spin equation."""
from __future__ import annotations

import sympy

from derive.checks import cross_check, free, mirror
from derive.compare import Domain, compare, domain_of, measure
from derive.model import frames, motion, wheel
from derive.model.sides import reduce_side, u
from derive.symbols import sym

_AXES = {37: "x", 38: "y", 39: "z"}
M_psi = sym("M_psi")


def _road_axes_moments():
    """{force: the physical moment about K in wheel coordinates}, by another route: arm and force in ROAD axes
    (the forces as the text states them, the points E'', E''', E* along the road-plane directions t_W, t_R), the
    cross product taken there (the road frame has the wheel frame's handedness on each side), times u, then
    carried into the wheel frame by (7)."""
    m = frames.wheel_from_road()
    k_to_e = m.T * sympy.Matrix([0, motion.Delta_u, -motion.r_e])  # E' - K in road axes
    t_w, t_r = wheel.heading(motion.theta_W), wheel.heading(motion.alpha_R)
    lever = {"N": k_to_e + motion.d_2 * t_w, "C": k_to_e - motion.d_3 * t_w, "R": k_to_e - motion.d_3 * t_w,
             "S_C": k_to_e - motion.d_star * t_r}
    forces = wheel.road_forces_in_road_axes()
    return {k: m * (u * lever[k].cross(forces[k])) for k in motion.FORCES}


@cross_check(37, 38, 39)
def printed_road_moments_are_u_arm_cross_force_in_road_axes(d, derived, printed):
    """The four printed road-force terms together (each is compared with the derivation term by term in the
    audit) against the same moments computed by the other route, in road axes."""
    i = motion.AXES[_AXES[d.number]]
    other = _road_axes_moments()
    got, want = sum(printed[d.number][k] for k in motion.FORCES), sum(other[k][i] for k in motion.FORCES)
    return compare(f"({d.number}) printed N + C + R + S_C terms = u Σ (arm × F) computed in road axes, carried by (7)",
                   got, want, free(want), d.domains, seed=d.number)


@cross_check(37, 38, 39)
def road_resistance_lever_d3_cancels(d, derived, printed):
    """R acts along -t_W at E''' = E' - d''' t_W: the d''' part of its arm is parallel to it and has no moment,
    so the printed R term, whose d''' products are written out, must not depend on d''' at all."""
    r = printed[d.number]["R"]
    dr = r.diff(motion.d_3)
    return compare(f"({d.number}) printed R term: ∂/∂d''' = 0 (R's lever d''' t_W is along R)", dr, 0, free(r),
                   d.domains, seed=d.number)


_KERNEL_PARITY = {37: (motion.spindle_moments, 1, "M_Wx(r), M_Wz(r) are even (own coordinate sense)"),
                  38: (motion.wheel_spin_acceleration, -1, "φ̈*_y is odd (physical sense)"),
                  40: (motion.wheel_rotation_angles, -1, "φ*_x, φ*_z are odd (physical sense)")}


@cross_check(37, 38, 40)
def kernel_outputs_have_their_parity(d, derived, printed):
    model, sign, what = _KERNEL_PARITY[d.number]
    f = model()
    f = f if isinstance(f, sympy.MatrixBase) else sympy.Matrix([f])
    domains = {**derived[37].domains, **d.domains} if d.number == 40 else {**derived[37].domains,
                                                                           **derived[38].domains, **derived[39].domains}
    evidence = compare(f"({d.number}) mirror rule of {model.__name__}: {what}", mirror(f), sign * f, free(f),
                       domains, seed=d.number)
    for ev in evidence:  # the unit of the kernel's output (the sum's terms mix J φ̈ and N m for the unit parser)
        ev["unit"] = {37: "N m", 38: "rad/s^2", 40: "rad"}[d.number]
    return evidence


@cross_check(38)
def road_drives_and_rolling_offset_brakes_the_spin(d, derived, printed):
    """An upright wheel running straight (no steer, camber, roll, pitch, slip; C through the contact centre):
    u φ̈*_y = ω̇ = (R r_e - N d'') / J_W on both wheels.  A rearward R at the contact, below K, spins the wheel
    UP (as the road drives a free wheel); N acting d'' ahead of the contact centre retards it; a free wheel rolls
    steadily at R r_e = N d''."""
    zero = {s: 0 for s in (frames.alpha, frames.sigma, frames.psi, frames.phi, motion.theta_W, motion.alpha_R,
                           motion.Delta_u, motion.d_3, motion.d_star, motion.M_a, M_psi)}
    got = reduce_side(sympy.expand(u * motion.wheel_spin_acceleration().xreplace(zero)))
    want = (motion.R * motion.r_e - motion.N * motion.d_2) / motion.J_W
    return compare("(38) upright and straight: ω̇ = u φ̈*_y = (R r_e - N d'') / J_W, both wheels", got, want,
                   free(got) | free(want), d.domains, seed=38)


@cross_check(40)
def upright_wheel_heading_is_steer_plus_yaw(d, derived, printed):
    """No camber, roll or pitch: φ*_z is the heading α + θ, left positive, on both wheels; and φ*_x of a wheel
    whose top leans outward by σ on a level body is -u σ (a left wheel leaning left turns negatively about the
    forward axis)."""
    z = d.forms["phi_star_z"].xreplace({frames.sigma: 0, frames.psi: 0, frames.phi: 0})
    x = d.forms["phi_star_x"].xreplace({frames.alpha: 0, frames.psi: 0, frames.phi: 0})
    return (compare("(40) φ*_z = α + θ for an upright wheel", z, frames.alpha + motion.theta, free(z), d.domains, seed=40)
            + compare("(40) φ*_x = -u σ on a level body, straight ahead", x, -u * frames.sigma, free(x), d.domains,
                      seed=40))


def _heading_rate_excess():
    """(d/dt of the printed φ*_z - ω·z_r, ω·z_r, the closed form of the first) with no roll or pitch (where the
    printed φ*_z holds), the heading h = α + θ and the camber σ turning at ḣ, σ̇: the wheel frame (4) at (h, σ),
    ω·z_r the wheel's rate of turn about its own z_r in the physical sense, u (de_x/dt · e_y) (the spin, about y_r,
    has none), as the sense of φ*_z."""
    t = sympy.Symbol("t", real=True)
    h, s = sympy.Function("h")(t), sympy.Function("s")(t)
    rows = frames.wheel_frame(h, s, u)
    turn = u * (rows[0, :].diff(t) * rows[1, :].T)[0]
    heading = motion.heading_rotation(exact=False).xreplace({frames.alpha: h - motion.theta, frames.sigma: s})
    rates = {h.diff(t): _H_DOT, s.diff(t): _SIGMA_DOT}
    at = {h: frames.alpha + motion.theta, s: frames.sigma}
    excess = (heading.diff(t) - turn).subs(rates).subs(at)
    hh, sg = frames.alpha + motion.theta, frames.sigma
    closed = (sympy.sin(sg) * sympy.cos(hh) * (_SIGMA_DOT * sympy.sin(hh) + _H_DOT * sympy.sin(sg) * sympy.cos(sg)
                                               * sympy.cos(hh)) / (1 - sympy.sin(sg) ** 2 * sympy.cos(hh) ** 2))
    return excess, turn.subs(rates).subs(at), closed


_H_DOT, _SIGMA_DOT = sym("h_dot"), sym("sigma_dot")  # ḣ = α̇ + θ̇, σ̇ (rad/s, the symbol table's project rows)
_SMALL_CAMBER = Domain(-0.02, 0.02)  # a camber of about 1°, where the fraction is of the order of σ²
_RATES = {_H_DOT: Domain(-1.0, 1.0), _SIGMA_DOT: Domain(-1.0, 1.0)}  # to 1 rad/s: a steering transient, a camber change


@cross_check(40)
def heading_rate_is_the_rate_of_turn_about_z_r_to_first_order_only(d, derived, printed):
    """The left side of (39), J'_W φ̈*_z, takes the printed φ*_z's rate for the wheel's rate of turn about z_r.  With
    no roll or pitch that rate is ω·z_r = ḣ cos σ (h = α + θ), and d/dt φ*_z differs from it by
    sin σ cos h (σ̇ sin h + ḣ sin σ cos σ cos h) / (1 - sin²σ cos²h) = σ σ̇ sin h cos h + ḣ σ² cos²h + O(σ³):
    zero at σ = 0, of second order in the camber and its rate together, of either sign where σ̇ ≠ 0.  With the
    camber constant it exceeds it by the fraction sin²σ cos²h / (1 - sin²σ cos²h) of ω·z_r, measured here over
    (40)'s domain and at a small camber (|σ| ≤ 0.02 rad), each row naming its σ; rates ḣ, σ̇ to ±1 rad/s."""
    excess, turn, closed = _heading_rate_excess()
    domains = {**d.domains, **_RATES}
    fraction = (closed / turn).xreplace({_SIGMA_DOT: 0})
    evidence = (compare("(40) with no roll or pitch: ω·z_r = ḣ cos σ, h = α + θ", turn,
                        _H_DOT * sympy.cos(frames.sigma), free(turn), domains, seed=40)
                + compare("(40) d/dt of the printed φ*_z - ω·z_r = sin σ cos h (σ̇ sin h + ḣ sin σ cos σ cos h) / "
                          "(1 - sin²σ cos²h)", excess, closed, free(excess), domains, seed=40)
                + compare("(40) d/dt of the printed φ*_z - ω·z_r = 0 at σ = 0", excess.xreplace({frames.sigma: 0}), 0,
                          free(excess) - {frames.sigma}, domains, seed=40))
    for ev in evidence:
        ev["unit"] = "rad/s"
    size = []
    for camber in (domain_of(frames.sigma, domains), _SMALL_CAMBER):
        size += measure(f"(40) camber constant, {camber.lo:g} ≤ σ ≤ {camber.hi:g} rad: (d/dt of the printed φ*_z - "
                        "ω·z_r) / ω·z_r = sin²σ cos²h / (1 - sin²σ cos²h)", fraction, 0, free(fraction),
                        {**domains, frames.sigma: camber}, seed=40)
    for ev in size:
        ev["unit"] = "1"
    return evidence + size
