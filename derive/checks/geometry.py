"""Cross-checks of §3, the geometry (8)-(22): each equation against the frames and against the others."""
from __future__ import annotations

import sympy

from derive.checks import COSINES, cross_check, free, mirror, vector
from derive.compare import Domain, compare
from derive.model import frames, geometry, point
from derive.symbols import sym


@cross_check(8)
def printed_8_is_the_heading_from_the_entries_of_printed_7(d, derived, printed):
    m = printed[7]["expanded"]
    return compare("(8) printed = atan of (7)'s entries: tan α_R = -u m21 / m22", printed[8]["value"],
                   sympy.atan(-sym("u") * m[1, 0] / m[1, 1]), free(m), d.domains, seed=8)


@cross_check(9)
def printed_9_is_the_inclination_from_the_entry_of_printed_7(d, derived, printed):
    m = printed[7]["expanded"]
    return compare("(9) printed = asin of (7)'s entry: sin σ_R = -m23", printed[9]["value"], sympy.asin(-m[1, 2]),
                   free(m), d.domains, seed=9)


@cross_check(10)
def spindle_is_a_unit_vector_at_eps_from_the_kingpin(d, derived, printed):
    """(10): a unit vector at ε from the kingpin's downward direction, whatever α_K."""
    s = vector(d.forms, COSINES)
    return (compare("(10) the spindle is a unit vector", (s.T * s)[0], 1, free(s), seed=10)
            + compare("(10) its angle to -z_K is ε: -ν = cos ε", -s[2], sympy.cos(geometry.eps), free(s), seed=10))


@cross_check(10)
def spindle_components_are_even(d, derived, printed):
    s = vector(d.forms, COSINES)
    return compare("(10) mirror rule: the spindle's own-frame components are even", mirror(s), s, free(s), seed=10)


@cross_check(11)
def kingpin_rotation_turns_the_spindle_square_to_the_heading(d, derived, printed):
    """(11) against (10) with (4) and (6): the spindle that α_K gives is perpendicular to the wheel's heading."""
    spindle = frames.kingpin_frame().T * geometry.spindle_direction_kingpin(alpha_K=d.forms["value"])
    dot = (frames.wheel_frame()[0, :] * spindle)[0]
    return compare("(11) with (10), (6): the spindle is perpendicular to the heading x_r of (4)", dot, 0, free(dot),
                   d.domains, seed=11)


_ARMS = {16: (frames.LOWER_ARM, ("x_a", "y_a", "z_a"), None, "l_L"),
         17: (frames.UPPER_ARM, ("x_b", "y_b", "z_b"), ("x_c", "y_c", "z_c"), "l_U")}


@cross_check(16, 17)
def arm_tip_gives_back_the_arm_angle_of_its_frame(d, derived, printed):
    """(16), (17) against (2), (3): a tip placed at (0, l, 0) in the arm frame gives back the frame's angle."""
    rot, names, pivot, length = _ARMS[d.number]
    tip = frames.compose(rot).T * sympy.Matrix([0, sym(length), 0])
    subs = {sym(nm): tip[k] + (sym(pivot[k]) if pivot else 0) for k, nm in enumerate(names)}
    got = d.forms["value"].xreplace(subs)
    third = rot[2].angle
    return compare(f"({d.number}) with ({d.number - 14}): the tip of an arm at angle {third} gives back {third}",
                   got, third, free(got), {third: Domain(-0.5, 0.5)} | d.domains, seed=d.number)


@cross_check(14)
def contact_speed_is_the_speed_of_the_contact_centre(d, derived, printed):
    """(14) with (12)'s θ_W: V_F = |velocity of the contact centre|."""
    vx, vy = geometry.contact_velocity(True)
    vf = d.forms["value"].xreplace({geometry.theta_W: derived[12].forms["value"]})
    return compare("(14) with (12)'s θ_W: V_F = |velocity of the contact centre|", vf, sympy.sqrt(vx**2 + vy**2),
                   free(vx**2 + vy**2), derived[12].domains, seed=14)


@cross_check(13)
def wheel_rolls_at_V_F_over_r_e_without_slip(d, derived, printed):
    """(13) with (14), (15): at β_F = 0 the wheel rolls at V_F / r_e."""
    omega = d.forms["relation"][geometry.omega].xreplace({geometry.beta_F: 0})
    return compare("(13) with (14), (15): at β_F = 0 the wheel rolls at V_F / r_e", omega, geometry.V_F / geometry.r_e,
                   {geometry.V_F, geometry.r_e}, d.domains, seed=13)


_ENDS = {18: ("h", "i", "HI"), 19: ("p", "q", "PQ")}


@cross_check(18, 19)
def direction_cosines_are_a_unit_vector(d, derived, printed):
    v = vector(d.forms, COSINES)
    return compare(f"({d.number}) the direction cosines of {_ENDS[d.number][2]} are a unit vector", (v.T * v)[0], 1,
                   free(v), d.domains, seed=d.number)


@cross_check(18, 19)
def reversed_ends_give_the_opposite_direction(d, derived, printed):
    start, end, _ = _ENDS[d.number]
    v = vector(d.forms, COSINES)
    return compare(f"({d.number}) reversed ends give the opposite direction",
                   geometry.direction(point(end), point(start)), -v, free(v), d.domains, seed=d.number)


@cross_check(18, 19)
def direction_cosines_are_even(d, derived, printed):
    v = vector(d.forms, COSINES)
    return compare(f"({d.number}) mirror rule: the own-frame direction cosines are even", mirror(v), v, free(v),
                   d.domains, seed=d.number)


@cross_check(20)
def the_spring_reaches_from_P_to_Q_along_19(d, derived, printed):
    ls = d.forms["value"]
    return compare("(20) with (19): Q = P + l_S (λ_S, μ_S, ν_S)", point("p") + ls * vector(derived[19].forms, COSINES), point("q"),
                   free(ls), d.domains, seed=20)


@cross_check(20)
def spring_length_does_not_depend_on_the_order_of_its_ends(d, derived, printed):
    ls = d.forms["value"]
    return compare("(20) l_S does not depend on which end is first", geometry.distance(point("q"), point("p")), ls,
                   free(ls), d.domains, seed=20)


@cross_check(21)
def deflection_is_zero_at_the_free_length(d, derived, printed):
    dl = d.forms["value"]
    return compare("(21) with (20): δ = 0 at the free length", dl.xreplace({geometry.l_s: geometry.l_s0}), 0,
                   {geometry.l_s0}, d.domains, seed=21)


@cross_check(21)
def shortening_the_spring_deflects_it_as_much(d, derived, printed):
    dl, mm = d.forms["value"], sympy.Rational(1, 1000)
    return compare("(21) shortening the spring by 1 mm deflects it by 1 mm",
                   dl.xreplace({geometry.l_s: geometry.l_s - mm}) - dl, mm, free(dl), d.domains, seed=21)


def _seat(d):
    return sympy.Matrix([d.forms["relation_x"][s] for s in point("p")])


@cross_check(22)
def spring_seat_is_l_P_from_O_on_the_line_OA(d, derived, printed):
    seat, a, origin = _seat(d), point("a"), sympy.zeros(3, 1)
    return (compare("(22) |OP| = l_P", geometry.distance(origin, seat), sym("l_P"), free(seat), d.domains, seed=22)
            + compare("(22) P is on the line OA: OP × OA = 0", seat.cross(a), sympy.zeros(3, 1), free(seat), d.domains,
                      seed=22)
            + compare("(22) at l_P = |OA| the seat is the ball joint A",
                      seat.xreplace({sym("l_P"): geometry.distance(origin, a)}), a, free(seat), d.domains, seed=22))


@cross_check(22)
def spring_seat_is_on_the_arm_of_2(d, derived, printed):
    """(22) with (2): on an arm of length l_L along y_L, the seat is at l_P along y_L."""
    arm = frames.compose(frames.LOWER_ARM).T * sympy.Matrix([0, sym("l_L"), 0])
    seat = geometry.spring_seat(a=arm)
    return compare("(22) with (2): on an arm of length l_L along y_L, the seat is at l_P along y_L",
                   frames.lower_arm_frame() * seat, sympy.Matrix([0, sym("l_P"), 0]), free(seat),
                   {**derived[16].domains, **d.domains}, seed=22)
