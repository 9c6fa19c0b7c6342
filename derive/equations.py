"""What the model derives for each equation number, and which kernels implement it.

The audit compares each printed form (``derive/paper``) with the derived
form of the same name here.  A ``relation`` form is checked by substituting
the derived solution into the printed relation.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy

from derive.compare import Domain
from derive.model import frames, geometry
from derive.symbols import sym


@dataclass(frozen=True)
class Derivation:
    number: int
    name: str  # physical name, as in the API
    how: str  # one sentence: what it is derived from
    forms: dict  # form name -> SymPy Matrix/Expr, or for "relation" a {symbol: solution} dict
    kernels: tuple[str, ...] = ()
    domains: dict = field(default_factory=dict)
    definition: bool = False  # a law or definition: nothing to derive (verdict "definition")
    quantity: str = ""  # symbol-table name of the scalar its "value" form computes (for the mirror rule)
    # form -> (the derived form with the paper's deliberate approximation, what is dropped)
    approximations: dict = field(default_factory=dict)
    # symbol -> (its value, where the text defines it): substituted into the printed forms before they
    # are compared (l_I of (18) is "the length of the tie rod", |HI|)
    given: dict = field(default_factory=dict)


def _frame(number, name, how, matrix, kernel):
    return Derivation(number, name, how, {"factors": matrix, "expanded": matrix}, (kernel,))


def derivations() -> dict[int, Derivation]:
    items = [
        _frame(1, "road_frame", "pitch φ about y, then roll ψ about x_R, senses as §2 states them",
               frames.road_frame(), "road_frame"),
        _frame(2, "lower_arm_frame", "θ_L about z, φ_L about y'_L, θ_oa about x_L, senses as §2 states them",
               frames.lower_arm_frame(), "lower_arm_frame"),
        Derivation(3, "upper_arm_frame", "the rotations of (2) for the upper arm: θ_U, φ_U, θ_bc",
                   {"expanded": frames.upper_arm_frame()}, ("upper_arm_frame",)),
        _frame(4, "wheel_frame", "steer α about z (same sense both wheels), camber σ about x_r",
               frames.wheel_frame(), "wheel_frame"),
        Derivation(5, "kingpin_theta_K",
                   "caster γ is the side-view inclination of the kingpin axis (third row of (6)); solved for θ_K",
                   {"relation": {frames.theta_K: frames.kingpin_theta_K()}}, ("kingpin_theta_K",),
                   {frames.gamma: _physical(1.2), frames.lam: _physical(1.2)}),
        _frame(6, "kingpin_frame", "λ about x, then θ_K about y_K, senses as §2 states them",
               frames.kingpin_frame(), "kingpin_frame"),
        Derivation(7, "wheel_from_road", "the product (4)(1)^{-1} with the inverse of (1) its transpose",
                   {"expanded": frames.wheel_from_road()}, ("wheel_from_road",)),
        Derivation(8, "ground_steer_angle",
                   "the heading of the line where the wheel plane meets the road plane, from the spindle row of (7)",
                   {"value": geometry.ground_steer_angle()}, ("ground_steer_angle",), _ROAD_DOMAIN, quantity="alpha_R"),
        Derivation(9, "ground_camber", "the inclination of the spindle (second row of (7)) to the road plane",
                   {"value": geometry.ground_camber()}, ("ground_camber",), _ROAD_DOMAIN, quantity="sigma_R"),
        Derivation(10, "spindle_direction_kingpin",
                   "the spindle at ε from the kingpin's downward direction, turned about the kingpin by α_K",
                   dict(zip(("lambda", "mu", "nu"), geometry.spindle_direction_kingpin())),
                   ("spindle_direction_kingpin",)),
        Derivation(11, "kingpin_rotation_angle",
                   "the wheel plane normal to the spindle (10) in body axes through (6), its horizontal trace at u tan α",
                   {"value": geometry.kingpin_rotation_angle(), **geometry.kingpin_rotation_helpers()},
                   ("kingpin_rotation_angle",), _KINGPIN_DOMAIN, quantity="alpha_K"),
        Derivation(12, "contact_travel_angle",
                   "the rigid-body velocity of the contact centre under body yaw plus the centre of gravity's velocity, in road axes",
                   {"value": geometry.contact_travel_angle(exact=True)}, ("contact_travel_angle",), _MOTION_DOMAIN,
                   approximations={"value": (geometry.contact_travel_angle(exact=False),
                                             "the yaw term -u θ̇ (c + y'_e) sin ψ sin φ of the lateral velocity "
                                             "(second order in roll and pitch)")}, quantity="theta_W"),
        Derivation(13, "wheel_spin_rate", "rolling without slip along the wheel's heading",
                   {"relation": {geometry.omega: geometry.wheel_spin_rate()}}, ("wheel_spin_rate",), _MOTION_DOMAIN),
        Derivation(14, "contact_speed", "the contact centre's speed from its longitudinal velocity and θ_W",
                   {"value": geometry.contact_speed()}, ("contact_speed",), _MOTION_DOMAIN, quantity="V_F"),
        Derivation(15, "front_slip_angle", "heading on the road minus direction of travel of the contact centre",
                   {"value": geometry.front_slip_angle()}, ("front_slip_angle",), definition=True,
                   quantity="beta_F"),
        Derivation(16, "lower_arm_angle", "the tip A in the frame of (2) before its last rotation: sin θ_oa = -z'/l_L",
                   {"value": geometry.lower_arm_angle()}, ("lower_arm_angle",), _ARM_DOMAIN, quantity="theta_oa"),
        Derivation(17, "upper_arm_angle", "the tip B, from the pivot C, in the frame of (3) before its last rotation",
                   {"value": geometry.upper_arm_angle()}, ("upper_arm_angle",), _ARM_DOMAIN, quantity="theta_bc"),
        Derivation(18, "tie_rod_direction", "the unit vector from H to I in the orthonormal xyz frame",
                   dict(zip(("lambda", "mu", "nu"), geometry.tie_rod_direction())), ("tie_rod_direction",),
                   _POINT_DOMAIN, given={sym("l_I"): (geometry.distance(geometry.point("h"), geometry.point("i")),
                                                      "the text after (18): l_I is the length of the tie rod HI")}),
        Derivation(19, "spring_direction", "the unit vector from P to Q in the orthonormal xyz frame",
                   dict(zip(("lambda", "mu", "nu"), geometry.spring_direction())), ("spring_direction",),
                   _POINT_DOMAIN, given={geometry.l_s: (geometry.spring_length(),
                                                        "the text after (19) and (20): l_S is the length of PQ")}),
        Derivation(20, "spring_length", "the Euclidean distance of P and Q in the orthonormal xyz frame",
                   {"value": geometry.spring_length()}, ("spring_length",), _POINT_DOMAIN, quantity="l_s"),
        Derivation(21, "spring_deflection", "free length minus length: compression positive",
                   {"value": geometry.spring_deflection()}, ("spring_deflection",), _POINT_DOMAIN, definition=True,
                   quantity="delta"),
        Derivation(22, "spring_seat", "the point of the segment OA (O the origin) at the distance l_P from O",
                   {f"relation_{c}": dict(zip(geometry.point("p"), geometry.spring_seat(_OA))) for c in "xyz"},
                   ("spring_seat",), _POINT_DOMAIN,
                   given={sym("l_L"): (_OA, "the text after (16): l_L is the length of the lower arm OA, "
                                            "O the origin of xyz")}),
    ]
    return {d.number: d for d in items}


def _physical(limit):
    return Domain(-limit, limit)


# Points of a front suspension in its own side's xyz frame (origin O, x forward, y outward, z up), metres:
# tie-rod ends, spring ends, the lower ball joint; the spring 0.2-0.5 m long.
_POINT_DOMAIN = {sym(name): Domain(lo, hi) for name, (lo, hi) in {
    "x_h": (-0.2, -0.05), "y_h": (0.25, 0.4), "z_h": (-0.05, 0.15),
    "x_i": (-0.25, -0.1), "y_i": (-0.1, 0.1), "z_i": (-0.05, 0.15),
    "x_p": (-0.05, 0.05), "y_p": (0.1, 0.25), "z_p": (-0.05, 0.05),
    "x_q": (-0.05, 0.05), "y_q": (0.0, 0.15), "z_q": (0.25, 0.45),
    "x_a": (-0.05, 0.05), "y_a": (0.3, 0.45), "z_a": (-0.1, 0.1),
    "l_P": (0.1, 0.3), "l_L": (0.3, 0.45), "l_s": (0.2, 0.5), "l_s0": (0.25, 0.6),
}.items()}
_OA = geometry.distance(sympy.zeros(3, 1), geometry.point("a"))

# Where the printed single-argument forms of (8) are valid (the wheel heading within ±90° of x_R):
# steer to ±57°, camber, roll and pitch to ±17°.
_ROAD_DOMAIN = {frames.alpha: Domain(-1.0, 1.0), frames.sigma: Domain(-0.3, 0.3),
                frames.psi: Domain(-0.3, 0.3), frames.phi: Domain(-0.3, 0.3)}


# Vehicle motion where the paper's formulas are meant: speed 5-40 m/s, body slip and the body angles
# within about ±9°, yaw rate to ±0.6 rad/s, a front track half-width 0.3-0.9 m.
_MOTION_DOMAIN = {
    geometry.V: Domain(5.0, 40.0), geometry.beta: Domain(-0.15, 0.15), geometry.yaw_rate: Domain(-0.6, 0.6),
    geometry.a: Domain(0.8, 2.0), geometry.c: Domain(0.3, 0.9), geometry.x_e_p: Domain(-0.2, 0.2),
    geometry.y_e_p: Domain(0.05, 0.35), frames.psi: Domain(-0.15, 0.15), frames.phi: Domain(-0.15, 0.15),
    geometry.V_F: Domain(5.0, 40.0), geometry.beta_F: Domain(-0.2, 0.2), geometry.r_e: Domain(0.25, 0.45),
    geometry.theta_W: Domain(-0.3, 0.3),
}

# Steering to ±46°, kingpin inclination and θ_K to ±17°, the spindle at 60-90° to the kingpin.
_KINGPIN_DOMAIN = {frames.alpha: Domain(-0.8, 0.8), frames.lam: Domain(-0.3, 0.3), frames.theta_K: Domain(-0.3, 0.3),
                   geometry.eps: Domain(1.05, 1.55)}

# Arms of 0.25-0.45 m whose tips lie within 0.15 m of their x y' planes; axes within ±17°.
_ARM_DOMAIN = {sym(name): Domain(lo, hi) for name, (lo, hi) in {
    "theta_L": (-0.3, 0.3), "phi_L": (-0.3, 0.3), "theta_U": (-0.3, 0.3), "phi_U": (-0.3, 0.3),
    "x_a": (-0.1, 0.1), "y_a": (0.25, 0.4), "z_a": (-0.1, 0.1), "l_L": (0.45, 0.6),
    "x_b": (-0.1, 0.1), "y_b": (0.3, 0.5), "z_b": (0.2, 0.4), "x_c": (-0.05, 0.05),
    "y_c": (0.05, 0.15), "z_c": (0.25, 0.35), "l_U": (0.35, 0.5),
}.items()}
