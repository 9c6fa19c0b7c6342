"""Cross-checks of §4.5, the laws (63)-(66) and the flat-road roll relation (67).

A law has nothing to derive, so its checks are the physics it must obey, each on both wheels: which way
the force points (through the force's direction of §4.1 in road axes, or the spring's geometry of (19)-(21)),
its unit, and (the generic check of derive/checks/parity.py) its mirror parity.  (67) is checked against a
body rolled by a known angle about the vehicle's forward axis (its right-handed axes, no (1) involved) and
against the left/right exchange.
"""
from __future__ import annotations

import sympy

from derive.checks import cross_check, free
from derive.compare import Domain, compare, compare_numeric
from derive.model import frames, geometry, laws, point, wheel
from derive.model.sides import SIDES, u
from derive.symbols import BY_NAME, sym
from derive.units import _RAD, parse_unit, unit_of, unit_text

beta_F, theta_W, alpha_R = sym("beta_F"), sym("theta_W"), sym("alpha_R")
# a slip either way: the laws' senses are checked on the whole physical slip range, not only where (64)'s
# printed β_F^n is real
_SLIP = {beta_F: Domain(*BY_NAME["beta_F"].domain)}


@cross_check(63, 64, 65, 66)
def law_has_the_unit_of_its_force(d, derived, printed):
    """Both sides of the law in one unit (radians dimensionless, as in SI: m |β_F|^n is a number)."""
    f = d.forms["value"]
    got = unit_of(f.xreplace({sym("n_R_exp"): 2}))  # (64): rad^n is a number for any numeric n; 2 stands for it
    got = None if got is None else sympy.simplify(got.xreplace({_RAD: 1}))
    want = parse_unit(BY_NAME[d.quantity].unit)
    ok = got is not None and sympy.simplify(got - want) == 0
    # nothing is sampled: the comparison is of the two units, symbolically
    return [{"check": f"({d.number}) unit: {d.quantity} [{BY_NAME[d.quantity].unit}]", "u": side, "method": "units",
             "symbolic_zero": ok, "unit": unit_text(want), "domain": {}, "detail": f"{unit_text(got)} vs {unit_text(want)}",
             "result": "pass" if ok else "fail"} for side in SIDES]


def _positive(check, expr, domains, seed):
    """Evidence that ``expr`` > 0 at every sampled point, both sides: sign(expr) = 1."""
    return compare_numeric(check, sympy.sign(expr), 1, free(expr), domains, seed=seed)


@cross_check(63)
def a_wheel_pointing_left_of_its_travel_is_pushed_to_the_left(d, derived, printed):
    """β_F = α_R - θ_W > 0: C of (63) along (24)'s road direction has a component to the vehicle's left
    (own road axes: +y_R on the left wheel, -y_R on the right) and one along the wheel's heading α_R."""
    c = laws.cornering_force(beta_F=alpha_R - theta_W)
    force = c * wheel.to_the_left(theta_W)
    vehicle_left = sympy.Matrix([0, u, 0])
    to_left = (force.T * vehicle_left)[0] * (alpha_R - theta_W)  # > 0: along the slip's sense
    to_heading = (force.T * wheel.heading(alpha_R))[0]
    domains = {**d.domains, alpha_R: Domain(-0.3, 0.3), theta_W: Domain(-0.3, 0.3)}
    return (_positive("(63) C to the vehicle's left when the wheel points left of its travel (times β_F > 0)",
                      sympy.expand(to_left), domains, 63)
            + _positive("(63) C has a component along the wheel's heading α_R", to_heading, domains, 63))


@cross_check(64)
def road_resistance_retards_the_wheel_for_a_slip_either_way(d, derived, printed):
    """R of (64) along (25)'s road direction -t_W has a negative component on the travel t_W, at a slip to
    the left or the right (the |β_F|^n reading: R ≥ 0 for every slip and n)."""
    force = -d.forms["value"] * wheel.heading(theta_W)
    along = (force.T * wheel.heading(theta_W))[0]
    return _positive("(64) R against the travel: -(R t_W) · t_W > 0, β_F either sign", -along,
                     {**d.domains, **_SLIP}, 64)


@cross_check(64)
def road_resistance_is_the_same_for_the_mirror_image_slip(d, derived, printed):
    """R(-β_F) = R(β_F) on the whole slip range, both signs: the mirror image of a slip to the left."""
    r = d.forms["value"]
    return compare("(64) R(-β_F) = R(β_F), β_F either sign", r.xreplace({beta_F: -beta_F}), r, free(r),
                   {**d.domains, **_SLIP}, seed=64)


@cross_check(65)
def camber_thrust_points_to_the_side_the_wheels_top_leans_to(d, derived, printed):
    """S_C of (65) with σ_R of (9), along (26)'s road direction (to the left of α_R (8)), has a positive
    component on the wheel's up axis z_r (the third row of (7), in road axes): it pushes the contact patch
    the way the top leans, on either wheel, at any steer, camber, roll and pitch."""
    angles = dict(alpha=frames.alpha, sigma=frames.sigma, psi=frames.psi, phi=frames.phi, u=u)
    s = laws.camber_thrust(sigma_R=geometry.ground_camber(**angles))
    force = s * wheel.to_the_left(geometry.ground_steer_angle(**angles))
    z_r = frames.wheel_from_road()[2, :].T
    along = (force.T * z_r)[0]
    domains = {**d.domains, **{sym(n): Domain(*BY_NAME[n].domain) for n in ("alpha", "sigma", "psi", "phi")}}
    return _positive("(65) with (9): S_C · z_r > 0, the thrust towards the side the wheel's top leans to", along,
                     domains, 65)


@cross_check(66)
def spring_force_is_minus_the_gradient_of_the_spring_energy_at_the_seat(d, derived, printed):
    """With c_S = 0: the force on the seat P, -∂(k_S δ²/2)/∂P with δ = l_S(0) - |PQ| (20), (21), is
    F_S of (66) along Q → P, -(λ_S, μ_S, ν_S) of (19): F_S > 0 pushes P away from Q."""
    p, q = point("p"), point("q")
    delta = geometry.spring_deflection(l_s=geometry.spring_length())
    energy = sym("k_S") * delta**2 / 2
    on_p = -sympy.Matrix([energy.diff(c) for c in p])
    f_s = d.forms["value"].xreplace({sym("c_S"): 0, sym("delta"): delta})
    paper = -f_s * sympy.Matrix(geometry.spring_direction())
    return compare("(66) -∂U/∂P = -F_S (λ_S, μ_S, ν_S): the spring pushes P away from Q", on_p, paper,
                   free(on_p) | free(paper), {**d.domains, **_POINT_DOMAINS}, seed=66)


@cross_check(66)
def damper_force_dissipates_energy(d, derived, printed):
    """With k_S = 0: P moving at Ṗ, δ̇ = d/dt(l_S(0) - |PQ|) along the motion; the damper's force on P,
    F_S along Q → P, does work at the rate -c_S δ̇² ≤ 0: the damper takes energy out."""
    p = point("p")
    delta_dot = sym("delta_dot")
    direction = sympy.Matrix(geometry.spring_direction())
    rate = delta_dot * direction  # P moving towards Q at δ̇
    length = geometry.spring_length()
    from_motion = -sum((length.diff(c) * v for c, v in zip(p, rate)), sympy.S.Zero)
    f_s = d.forms["value"].xreplace({sym("k_S"): 0})
    power = (-f_s * direction).dot(rate)
    domains = {**d.domains, **_POINT_DOMAINS}
    return (compare("(66) P moving towards Q at δ̇ along (19): d/dt (l_S(0) - |PQ|) = δ̇", from_motion, delta_dot,
                    free(from_motion), domains, seed=66)
            + compare("(66) the damper's power on P = -c_S δ̇²", power, -sym("c_S") * delta_dot**2, free(power),
                      domains, seed=66)
            + _positive("(66) the damper's power on P < 0", -power, domains, 66))


_POINT_DOMAINS = {sym(f"{c}_{n}"): Domain(*BY_NAME[f"{c}_{n}"].domain) for n in "pq" for c in "xyz"}

# --- (67) ------------------------------------------------------------------------------------------

_CONTACTS = ("x_e_p_left", "y_e_p_left", "z_e_p_left", "x_e_p_right", "y_e_p_right", "z_e_p_right")


@cross_check(67)
def both_sides_see_one_road_plane(d, derived, printed):
    """The road normal z_R of (1) in the right side's own (mirrored) axes, carried to the vehicle's axes by
    y -> -y, is the left side's: the two wheel systems see the same plane, the condition (67) is solved from."""
    left = laws.road_normal(u=1)
    right = sympy.diag(1, -1, 1) * laws.road_normal(u=-1)
    return compare("(67) road normal of (1): left side's = right side's mirrored", left, right, free(left),
                   d.domains, seed=67, sides=(1,))


@cross_check(67)
def roll_angle_puts_both_contact_centres_on_the_road_plane(d, derived, printed):
    """body_roll_angle's ψ (the kernel's atan2) in (1): both E' at one height above the road, z_R."""
    psi = laws.roll_angle_left_right()
    left, right = laws.contact_centres()
    c = sym("c")
    # each E' from the midpoint between the origins, in its own side's axes: its own O is (0, -c, 0) away
    offset = sympy.Matrix([0, c, 0])
    heights = [(frames.road_frame(psi, frames.phi, side) * (p + offset))[2] for side, p in ((1, left), (-1, right))]
    return compare_numeric("(67) ψ = body_roll_angle: z_R of E'_l = z_R of E'_r (each through its own side's (1))",
                           heights[0], heights[1], free(heights[0]) | free(heights[1]), d.domains, seed=67, sides=(1,))


@cross_check(67)
def roll_angle_of_a_body_rolled_by_a_known_angle(d, derived, printed):
    """A body rolled by ψ0 about the vehicle's forward axis (right-handed axes x forward, y left, z up: its
    left side up, the road normal (0, sin ψ0, cos ψ0) in body axes; no (1) involved), pitch 0: with the left
    contact centre at z'_el, the right one on the same road plane lies at z'_er = z'_el + tan ψ0 (2c + y'_el +
    y'_er) (the lateral coordinates c + y'_el and -(c + y'_er)); the roll angle gives ψ0 back, and with
    ψ0 > 0 the left contact centre lies the lower in body axes."""
    psi0, c = frames.psi, sym("c")
    yl, yr, zl = sym("y_e_p_left"), sym("y_e_p_right"), sym("z_e_p_left")
    zr = zl + sympy.tan(psi0) * (2 * c + yl + yr)
    got = laws.roll_angle_left_right().xreplace({sym("z_e_p_right"): zr, frames.phi: 0,
                                                  sym("x_e_p_left"): 0, sym("x_e_p_right"): 0})
    domains = {**d.domains, psi0: Domain(*BY_NAME["psi"].domain)}
    return (compare_numeric("(67) the roll angle of a body rolled by ψ0 (left side up) = ψ0", got, psi0,
                            free(got), domains, seed=67, sides=(1,))
            + _positive("(67) ψ0 > 0: the left contact centre lower in body axes, z'_el < z'_er",
                        (zr - zl) * psi0, domains, 67))


@cross_check(67)
def roll_angle_changes_sign_when_left_and_right_are_exchanged(d, derived, printed):
    """The mirror image exchanges the left and the right contact centres (each in its own frame): ψ is odd."""
    psi = laws.roll_angle_left_right()
    swap = {sym(a): sym(b) for a, b in zip(_CONTACTS, _CONTACTS[3:] + _CONTACTS[:3])}
    return compare("(67) ψ(E'_r, E'_l) = -ψ(E'_l, E'_r)", psi.xreplace(swap), -psi, free(psi), d.domains, seed=67,
                   sides=(1,))


@cross_check(67)
def either_side_gives_the_bodys_one_roll_angle(d, derived, printed):
    """The kernel called from the left side (u = +1: this E' the left one) and from the right side (u = -1:
    this E' the right one, the other the left) gives the one ψ of the left/right form."""
    psi = laws.roll_angle_left_right()
    own = ("x_e_p_this", "y_e_p_this", "z_e_p_this", "x_e_p_other", "y_e_p_other", "z_e_p_other")
    from_left = laws.body_roll_angle(*map(sym, _CONTACTS), u=1)
    from_right = laws.body_roll_angle(*map(sym, _CONTACTS[3:] + _CONTACTS[:3]), u=-1)
    assert all(sym(n) not in from_left.free_symbols for n in own)
    return (compare("(67) body_roll_angle(this = E'_l, u = +1) = ψ", from_left, psi, free(psi), d.domains, seed=67,
                    sides=(1,))
            + compare("(67) body_roll_angle(this = E'_r, u = -1) = ψ", from_right, psi, free(psi), d.domains, seed=67,
                      sides=(1,)))
