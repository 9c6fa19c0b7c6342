"""Cross-checks of §4.1, the road forces, the tyre and the points of action, (23)-(36): each printed vector
against the road frame, against the others, and against the physical senses the text gives each force."""
from __future__ import annotations

import sympy

from derive.checks import cross_check, free, mirror, vector
from derive.compare import compare
from derive.model import point, wheel
from derive.symbols import sym

_FORCES = {23: (wheel.N, "N"), 24: (wheel.C, "C"), 25: (wheel.R, "R"), 26: (wheel.S_C, "S_C")}
_STRAIGHT = dict.fromkeys(wheel.ROTATION_ANGLES, 0)  # straight rolling on a level road: every angle zero


def _merged(derived, *numbers):
    """The sampling domains of several derivations together."""
    out = {}
    for n in numbers:
        out.update(derived[n].domains)
    return out


@cross_check(23, 24, 25, 26)
def each_printed_force_has_its_magnitude_in_the_wheel_frame(d, derived, printed):
    """(7) is a rotation: the printed wheel-frame components of a road force have the force's magnitude."""
    v, (force, name) = vector(printed[d.number]), _FORCES[d.number]
    # as a ratio: the squares of kilonewtons are ~1e7 N^2, past the comparison's absolute tolerance at 30 digits
    return compare(f"({d.number}) printed |{name} in wheel axes|^2 / {name}^2 = 1", (v.T * v)[0] / force**2, 1, free(v),
                   d.domains, seed=d.number)


@cross_check(23, 24, 25, 26, 30, 31, 32, 33)
def wheel_frame_components_are_even(d, derived, printed):
    """The mirror rule of a vector (or point) output: its own-frame components are even (the mirrored
    state, u -> -u, gives the same components), as the symbol table says of N_x_r ... and the points."""
    v = vector(d.forms)
    return compare(f"({d.number}) mirror rule: the own-frame components are even", mirror(v), v, free(v),
                   d.domains, seed=d.number)


@cross_check(34, 35, 36)
def spindle_force_obeys_the_mirror_rule(d, derived, printed):
    """X_r, Y_r, Z_r are even: the mirrored state (C, S_C, ρ, the steer, roll and headings odd) gives the same
    wheel-frame components of the spindle's force."""
    ((s, f),) = d.forms["relation"].items()
    return compare(f"({d.number}) mirror rule: {s.name} is even", mirror(f), f, free(f), d.domains, seed=d.number)


@cross_check(27, 28)
def deformation_is_the_printed_components_summed_over_the_stiffness(d, derived, printed):
    """(27), (28) against (23)-(26) as printed: the y_r (z_r) rows of the four forces summed, over k_Tu (k_Tv)."""
    c, k = ("y", sym("k_Tu")) if d.number == 27 else ("z", sym("k_Tv"))
    total = sum((printed[n][c] for n in (23, 24, 25, 26)), sympy.Integer(0)) / k
    p = printed[d.number]["value"]
    return compare(f"({d.number}) printed = the {c}_r components of printed (23)-(26) summed, over {k.name}", p,
                   total, free(p) | free(total), _merged(derived, 23, 24, 25, 26, d.number), seed=d.number)


_AXES = {34: (0, "x_r", sym("X_r")), 35: (1, "y_r", sym("Y_r")), 36: (2, "z_r", sym("Z_r"))}


@cross_check(34, 35, 36)
def newton_right_side_is_the_road_forces_plus_the_spindle_force(d, derived, printed):
    """The right-hand side of (34)-(36) as printed = the derived components (23)-(26) summed, plus the
    spindle's force component (X_r, Y_r or Z_r, sampled on its own domain)."""
    k, axis, s = _AXES[d.number]
    c = "xyz"[k]
    rhs = printed[d.number]["relation"].rhs
    total = sum((derived[n].forms[c] for n in (23, 24, 25, 26)), sympy.Integer(0)) + s
    return compare(f"({d.number}) printed right side = N + C + R + S_C ((23)-(26) derived) + {s.name}, along {axis}",
                   rhs, total, free(rhs) | free(total), d.domains, seed=d.number)


@cross_check(34, 35, 36)
def newton_left_side_is_mass_times_acceleration_with_the_centripetal_term(d, derived, printed):
    """The left-hand side of (34)-(36) as printed = (W_W/g)(a* + V_F²/ρ n_W), n_W C's direction (the vehicle's
    left of the travel θ_W) in wheel axes: for ρ > 0 (a left turn) it points to the turn's centre."""
    k, axis, _ = _AXES[d.number]
    lhs, want = printed[d.number]["relation"].lhs, wheel.wheel_inertia_force()[k]
    return compare(f"({d.number}) printed left side = (W_W/g)(a* + V_F²/ρ n_W), along {axis}", lhs, want,
                   free(lhs) | free(want), d.domains, seed=d.number)


# (31)-(33): from E' along the road: (sign, distance, the heading's angle)
_OFFSETS = {31: (1, wheel.d_2, wheel.theta_W, "E''", "d''"), 32: (-1, wheel.d_3, wheel.theta_W, "E'''", "d'''"),
            33: (-1, wheel.d_star, wheel.alpha_R, "E*", "d*")}


@cross_check(31, 32, 33)
def point_of_action_is_on_the_road_at_its_distance_from_E_prime(d, derived, printed):
    """The printed offset of E'', E''', E* from E' lies in the road plane (normal to the road normal z_R,
    carried by (7)), has the length d'', d''', d*, and points ahead (E'') or behind (E''', E*) along the
    travel θ_W (the ground heading α_R for E*)."""
    sign, dist, angle, name, dname = _OFFSETS[d.number]
    offset = vector(printed[d.number]) - point("e_p_r")
    normal = wheel.in_wheel_axes(sympy.Matrix([0, 0, 1]))
    along = wheel.in_wheel_axes(wheel.heading(angle))
    v = free(offset)
    return (compare(f"({d.number}) printed {name} - E' is normal to the road normal", (normal.T * offset)[0], 0, v,
                    d.domains, seed=d.number)
            + compare(f"({d.number}) printed |{name} - E'| = {dname}", (offset.T * offset)[0], dist**2, v, d.domains,
                      seed=d.number)
            + compare(f"({d.number}) printed {name} is {dname} {'ahead' if sign > 0 else 'behind'} along "
                      f"{'θ_W' if angle is wheel.theta_W else 'α_R'}", (along.T * offset)[0], sign * dist, v,
                      d.domains, seed=d.number))


# --- the physical senses, on a wheel rolling straight on a level road (every angle zero), both sides ------

@cross_check(23, 24, 25, 26)
def each_force_pushes_its_physical_way_on_a_straight_rolling_wheel(d, derived, printed):
    """Printed and derived, at zero angles: N pushes the wheel up (+z_r); a positive C and S_C push it to the
    vehicle's LEFT on both sides (y_r outward, so the y_r component is u C: +C on the left wheel, -C, i.e.
    leftward, on the right); R pushes it rearward (-x_r)."""
    force, name = _FORCES[d.number]
    want = {23: (0, 0, force), 24: (0, wheel.u * force, 0), 25: (-force, 0, 0), 26: (0, wheel.u * force, 0)}
    want = sympy.Matrix(want[d.number])
    sense = {23: "up", 24: "to the vehicle's left", 25: "rearward", 26: "to the vehicle's left"}[d.number]
    ev = []
    for what, v in (("printed", vector(printed[d.number])), ("derived", vector(d.forms))):
        v = v.xreplace(_STRAIGHT)
        ev += compare(f"({d.number}) {what}: a positive {name} on a straight-rolling wheel pushes it {sense}", v,
                      want, free(v), d.domains, seed=d.number)
    return ev


@cross_check(27, 28)
def the_tyre_gives_way_along_the_force(d, derived, printed):
    """At zero angles: N compresses the tyre (Δ_v = N/k_Tv > 0, the contact patch moves up towards the rim);
    C and S_C to the vehicle's left move the patch left of the rim on both sides (Δ_u = u (C + S_C)/k_Tu,
    outward on the left wheel); R has no y_r, z_r component."""
    want = (wheel.u * (wheel.C + wheel.S_C) / wheel.k_Tu if d.number == 27 else wheel.N / wheel.k_Tv)
    got = d.forms["value"].xreplace(_STRAIGHT)
    what = "Δ_u = u (C + S_C)/k_Tu" if d.number == 27 else "Δ_v = N/k_Tv"
    return compare(f"({d.number}) straight rolling: {what}", got, want, free(got) | free(want), d.domains,
                   seed=d.number)


@cross_check(30)
def the_contact_centre_moves_along_the_wheel_axes(d, derived, printed):
    """At zero steer and camber the wheel frame is xyz: E' - E = (0, Δ_u, Δ_v), Δ_u outward, Δ_v up."""
    v = (vector(printed[30]) - point("e")).xreplace(_STRAIGHT)
    return compare("(30) printed, zero steer and camber: E' - E = (0, Δ_u, Δ_v)", v,
                   sympy.Matrix([0, wheel.Delta_u, wheel.Delta_v]), free(v), d.domains, seed=30)


@cross_check(36)
def a_wheel_at_rest_is_held_down_by_the_spindle(d, derived, printed):
    """At rest on a level road (a* = +g ẑ_r, no motion, only N): Z_r = W_W - N, the spindle presses the
    wheel onto the road with the load N - W_W it carries."""
    rest = {**_STRAIGHT, wheel.V_F: 0, wheel.C: 0, wheel.R: 0, wheel.S_C: 0, sym("x_k_r_dd"): 0, sym("y_k_r_dd"): 0,
            sym("z_k_r_dd"): wheel.g}
    z = wheel.spindle_force()[2].xreplace(rest)
    return compare("(36) at rest: Z_r = W_W - N", z, wheel.W_W - wheel.N, free(z), d.domains, seed=36)


@cross_check(35)
def a_left_turn_needs_a_force_to_the_left(d, derived, printed):
    """Steady turn, rolling straight relative to the wheel (zero angles, a* = +g ẑ_r): the road's C, S_C and
    the spindle's Y_r together supply the centripetal force (W_W/g) V_F²/ρ to the turn's centre: to the
    left for ρ > 0 on both sides, u Y_r + C + S_C = (W_W/g) V_F²/ρ."""
    turn = {**_STRAIGHT, sym("x_k_r_dd"): 0, sym("y_k_r_dd"): 0, sym("z_k_r_dd"): wheel.g}
    y = wheel.spindle_force()[1].xreplace(turn)
    got = wheel.u * y + wheel.C + wheel.S_C
    return compare("(35) steady turn: u Y_r + C + S_C = (W_W/g) V_F^2/ρ, towards the centre", got,
                   wheel.W_W / wheel.g * wheel.V_F**2 / wheel.rho, free(got), d.domains, seed=35)
