"""§4.5: the tyre and spring laws (63)-(66) and the body's roll angle on a flat road (67).

(63)-(66) are laws the text states (with references 15, 16), not results: each model function is the
law, in the senses the forces have in §4.1 (derive/model/wheel.py) and §3 (the spring's deflection δ
of (21), compression positive):

* C, the cornering force, positive to the vehicle's LEFT on both wheels, like the slip angle β_F
  (the wheel's ground heading α_R less the travel θ_W, left positive): a wheel that points to the
  left of its travel is pushed to the left, so C = K_F β_F with K_F > 0 on both sides;
* R, the road resistance, against the travel, R ≥ 0;
* S_C, the camber thrust, positive to the vehicle's left; the ground camber σ_R (9) is top OUTWARD
  positive, so a positive σ_R leans the left wheel's top to the left and the right wheel's to the
  right, and the thrust, which points to the side the top leans to, is u C_C σ_R with C_C > 0;
* F_S, the spring and damper force, positive in compression (a push: the spring pushes the seat P
  away from its upper end Q), as δ and δ̇ are.

(67) is derived: both contact centres E' lie on the one road plane, whose normal each side sees as
the third row of its own (1).
"""
from __future__ import annotations

import sympy

from derive.compare import Domain
from derive.equations import APPROXIMATION_VALUE, REMARKS, Approximation
from derive.model import equation, frames, symbolic
from derive.model.sides import u
from derive.symbols import sym

beta_F, N = sym("beta_F"), sym("N")


@equation(63, "a law: the cornering power times the slip angle, C and β_F left positive on both wheels",
          block="tyre_forces", definition=True, kernel={"note": "left positive on both wheels, like β_F"})
@symbolic
def cornering_force(K_F, beta_F) -> "C_force":
    """The cornering force C = K_F β_F: the cornering power times the slip angle, positive to the left.

    (63): linear in the slip angle; K_F > 0 (even), β_F and C left positive on both wheels (odd)."""
    return K_F * beta_F


@equation(64, "a law: μ_r0 (1 + m |β_F|^n) N, read with |β_F|^n (R even and ≥ 0 for a slip either way; β_F^n is "
          "not real for β_F < 0 and a non-integer n)", block="tyre_forces", definition=True,
          # compared where the printed β_F^n and the reading |β_F|^n are one: β_F ≥ 0
          sample={sym("beta_F"): Domain(0.0, 0.2)},
          kernel={"note": "against the travel, ≥ 0; |β_F|^n for the printed β_F^n (even in the slip angle, real for "
                  "any n)"})
@symbolic
def road_resistance(mu_r0, m_R_exp, n_R_exp, beta_F, N) -> "R_force":
    """The road resistance R = μ_r0 (1 + m |β_F|^n) N, against the travel.

    (64), read with |β_F|^n for the printed β_F^n: the slip angle is left positive and a right turn's
    is negative, where β_F^n is not real for a non-integer n and negative for an odd one; the
    resistance of a slip to the right is that of the same slip to the left (R is even, the mirror
    image's), and R ≥ 0.  For β_F ≥ 0 the two readings are one."""
    return mu_r0 * (1 + m_R_exp * sympy.Abs(beta_F)**n_R_exp) * N


@equation(65, "a law: C_C σ_R towards the side the top leans to, σ_R top outward positive and S_C left positive: "
          "the factor u", block="tyre_forces", definition=True,
          kernel={"note": "left positive on both wheels: towards the side the wheel's top leans to"})
@symbolic
def camber_thrust(C_C, sigma_R, u) -> "S_C":
    """The camber thrust S_C = u C_C σ_R, positive to the left: towards the side the wheel's top leans to.

    (65): σ_R (9) is top outward positive on both wheels, S_C left positive, so the factor u."""
    return u * C_C * sigma_R


@equation(66, "a law: spring and damper in parallel, δ (21) compression positive", block="F_s", definition=True,
          kernel={"note": "positive in compression: a push, on the lower arm along Q → P"})
@symbolic
def spring_force(k_S, delta, c_S, delta_dot) -> "F_S":
    """The suspension's spring and damper force F_S = k_S δ + c_S δ̇, positive in compression.

    (66): δ = l_S(0) - l_S (21) compression positive, δ̇ its rate; F_S > 0 pushes the seat P away from
    the spring's upper end Q (along Q → P, i.e. -(λ_S, μ_S, ν_S) of (19), on the lower arm)."""
    return k_S * delta + c_S * delta_dot


# --- (67): the roll angle from the two contact centres on a flat road ------------------------------

def road_normal(psi=frames.psi, phi=frames.phi, u=u) -> sympy.Matrix:
    """The road plane's normal z_R in a side's own xyz axes: the third row of (1)."""
    return frames.road_frame(psi, phi, u)[2, :].T


def to_vehicle(p, c=sym("c"), u=u) -> sympy.Matrix:
    """A side's own xyz coordinates in the vehicle's right-handed axes (x forward, y to the LEFT, z up,
    origin midway between the two sides' origins O, which are 2c apart: c is the lateral distance of
    the body's centre of gravity from O, the text before (12), the centre of gravity central)."""
    return sympy.Matrix([p[0], u * (c + p[1]), p[2]])


def contact_centres():
    """E' of the left and the right wheel, each in its own side's xyz coordinates."""
    return (sympy.Matrix([sym("x_e_p_left"), sym("y_e_p_left"), sym("z_e_p_left")]),
            sympy.Matrix([sym("x_e_p_right"), sym("y_e_p_right"), sym("z_e_p_right")]))


def flat_road_condition(psi=frames.psi, phi=frames.phi):
    """n · (E'_l - E'_r) in vehicle axes: zero when both contact centres lie on the one road plane
    (n the road normal as the left side sees it; the right side sees the same, mirrored)."""
    left, right = contact_centres()
    n = road_normal(psi, phi, 1)  # the left side's own axes are the vehicle's
    return (n.T * (to_vehicle(left, u=1) - to_vehicle(right, u=-1)))[0]


def roll_tangent(exact: bool = True):
    """tan ψ solved from flat_road_condition: [cos φ (z'_er - z'_el) + sin φ (x'_el - x'_er)] / (2c + y'_el + y'_er);
    without pitch (exact=False) the printed (z'_er - z'_el) / (y'_er + y'_el + 2c)."""
    psi, phi = frames.psi, frames.phi
    t = sympy.Symbol("t", real=True)
    # n = cos ψ (-sin φ, tan ψ, cos φ) in vehicle axes: the condition is linear in tan ψ
    cond = sympy.expand(flat_road_condition() / sympy.cos(psi)).xreplace({sympy.sin(psi): t * sympy.cos(psi)})
    solved = sympy.solve(sympy.expand(cond), t)
    if len(solved) != 1:
        raise ValueError(f"(67): the flat-road condition is not linear in tan ψ: {solved}")
    value = sympy.factor_terms(solved[0])
    return value if exact else value.xreplace({phi: 0})


def roll_angle_left_right():
    """ψ = atan2(cos φ (z'_er - z'_el) + sin φ (x'_el - x'_er), 2c + y'_el + y'_er): roll_tangent's ψ
    (the denominator, the track between the contact centres, is positive)."""
    num, den = sympy.fraction(sympy.together(roll_tangent()))
    return sympy.atan2(num, den)


_LEFT = ("x_e_p_left", "y_e_p_left", "z_e_p_left")
_RIGHT = ("x_e_p_right", "y_e_p_right", "z_e_p_right")


@equation(67, "both contact centres E' on the one road plane, its normal the third row of (1) for each side, the "
          "sides' origins 2c apart: n · (E'_l - E'_r) = 0 in vehicle axes, solved for tan ψ", block="road_plane",
          forms=lambda: {"tan_psi": roll_tangent()},
          approximations=lambda: {"tan_psi": Approximation(
              roll_tangent(exact=False),
              "the pitch φ (the print takes φ = 0: its terms sin φ (x'_el - x'_er) and the factor cos φ of "
              "z'_er - z'_el)",
              stated=False, text="the text before (67) (line 805) states one condition, a plane road "
              "(路面が平面の場合は): it does not say that the pitch is taken as zero",
              remarks=REMARKS, angle=(sym("psi"), sympy.atan(APPROXIMATION_VALUE)),
              relative_note="the roll is small there while the dropped sin φ (x'_el - x'_er) is of the first "
              "order in the pitch and in the contacts' fore-aft offset (x'_el ≠ x'_er), so the relative size "
              "grows without bound as ψ → 0; with the contacts abreast only the cos φ part is left, of the "
              "second order in φ")},
          kernel={"note": "exact with the pitch (the printed (67) is φ = 0); ψ in the sense of (1)"})
@symbolic
def body_roll_angle(x_e_p_this, y_e_p_this, z_e_p_this, x_e_p_other, y_e_p_other, z_e_p_other, c, phi, u) -> "psi":
    """The body's roll angle ψ from the two tyre contact centres E' on a flat road, at pitch φ.

    (67), exact, from this side's E' (u: which side this is) and the other side's, each in its own
    side's xyz frame (y outward): for the left side (u = +1) ψ = atan2(cos φ (z'_er - z'_el) + sin φ
    (x'_el - x'_er), 2c + y'_el + y'_er); for the right side the same with l and r exchanged, times -1
    (so both calls give the body's one ψ, in the sense of (1)).  The print's form is φ = 0."""
    this, other = (x_e_p_this, y_e_p_this, z_e_p_this), (x_e_p_other, y_e_p_other, z_e_p_other)
    as_left = {sym(n): v for n, v in zip(_LEFT + _RIGHT, this + other)}
    return u * roll_angle_left_right().xreplace({**as_left, sym("c"): c, frames.phi: phi})
