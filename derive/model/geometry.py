"""Section 3: the geometry of the front wheel system, (8)-(22), from the text's definitions.

So far: the ground steer angle (8), the ground camber (9) and the front
slip angle (15).  Each is built from what the text says the quantity is,
through the frames of :mod:`derive.model.frames`, never by retyping the
printed formula.
"""
from __future__ import annotations

import sympy

from derive.model import frames
from derive.model.sides import reduce_side, u
from derive.symbols import sym

alpha_R, sigma_R = sym("alpha_R"), sym("sigma_R")
theta_W, beta_F = sym("theta_W"), sym("beta_F")


def wheel_axis_in_road():
    """The spindle direction y_r (outward) in road coordinates: the second row of (7)."""
    return frames.wheel_from_road()[1, :]


def ground_steer_angle():
    """(8) α_R: the heading of the line where the wheel plane (y_r = const) meets the road plane
    (z_R = const), in road coordinates.

    With n = y_r in road coordinates, the line's direction is n × z_R = (n_y, -n_x, 0), forward
    for a straight wheel.  Its own-frame angle atan2(-n_x, n_y) is turned into the physical,
    left-positive sense of α (§2: the own-frame angle is u times the physical one): α_R = u atan2(-n_x, n_y).
    """
    n = wheel_axis_in_road()
    return reduce_side(u * sympy.atan2(-n[0], n[1]))


def ground_camber():
    """(9) σ_R: the spindle's inclination to the road plane; sin σ_R is the projection of the unit
    spindle on z_R, top outward positive (the outward spindle then points down: -n_z).

    Written as atan2(-n_z, |n_xy|), which is asin(-n_z) for a unit n without asin's loss of
    accuracy (and NaN from rounding) near ±90°.
    """
    n = wheel_axis_in_road()
    return sympy.atan2(-n[2], sympy.sqrt(n[0] ** 2 + n[1] ** 2))


def front_slip_angle():
    """(15) β_F: the wheel's heading on the road, α_R, less the direction of travel of its contact
    centre, θ_W; both in the road plane and left-positive, so β_F = α_R - θ_W (a definition)."""
    return alpha_R - theta_W


# --- (12)-(14): the contact centre's velocity under body yaw, and rolling -----------------------

V, beta, yaw_rate = sym("V"), sym("beta"), sym("yaw_rate")
a, c = sym("a"), sym("c")
x_e_p, y_e_p = sym("x_e_p"), sym("y_e_p")
V_F, omega, r_e = sym("V_F"), sym("omega"), sym("r_e")


def contact_velocity(exact: bool = True):
    """Velocity of the contact centre E' on the road, (longitudinal, lateral) in the side's own
    road axes x_R, y_R (y outward).

    The body's centre of gravity moves at V in the road plane, at the side-slip angle β from the
    body's heading (β like β_F: heading minus direction of travel, so its velocity is
    (V cos β, -V sin β) left-positive, (V cos β, -u V sin β) in own axes).  Body yaw θ̇ about the
    body z axis (odd: u θ̇ in own axes) moves E', at (a + x'_e, c + y'_e) from the centre of
    gravity, by θ̇ × r; the road axes see that through (1).  The exact lateral part has a term
    -u θ̇ (c + y'_e) sin ψ sin φ (from the (2,1) entry of (1)), second order in the body angles;
    ``exact=False`` drops it, as the text before (12) does.
    """
    r = sympy.Matrix([a + x_e_p, c + y_e_p, 0])
    w = sympy.Matrix([0, 0, u * yaw_rate])
    m = frames.road_frame()
    if not exact:
        m = m.copy()
        m[1, 0] = 0  # u sin ψ sin φ: the second-order term the paper drops
    v_yaw = m * w.cross(r)
    vx = V * sympy.cos(beta) + v_yaw[0]
    vy = -u * V * sympy.sin(beta) + v_yaw[1]
    return reduce_side(sympy.expand(vx)), reduce_side(sympy.expand(vy))


def contact_travel_angle(exact: bool = True):
    """(12) θ_W: the direction of travel of the contact centre from the body's heading, in the
    road plane, left positive on both wheels (like α): u times the own-axes angle."""
    vx, vy = contact_velocity(exact)
    return reduce_side(u * sympy.atan2(vy, vx))


def contact_speed():
    """(14) V_F: the contact centre's speed; its longitudinal component is V_F cos θ_W, and that
    component has no dropped term, so V_F = v_x sec θ_W holds exactly for the exact θ_W."""
    vx, _ = contact_velocity(True)
    return vx / sympy.cos(theta_W)


def wheel_spin_rate():
    """(13) ω: rolling without slip in the wheel's plane: the circumferential speed ω r_e equals the
    contact centre's velocity along the wheel's heading, V_F cos β_F (β_F of (15))."""
    return V_F * sympy.cos(beta_F) / r_e


# --- (10): the wheel spindle in the kingpin frame ----------------------------------------------

eps, alpha_K = sym("eps"), sym("alpha_K")


def spindle_direction_kingpin():
    """(10) The unit spindle J→K (outward) in the kingpin frame x_K y_K z_K.

    ε is the angle between the spindle and the kingpin (Fig. 11), measured from the kingpin's
    downward direction -z_K, so at α_K = 0 the spindle is (0, sin ε, -cos ε): outward along y_K,
    tilted down by 90° - ε.  Steering turns it about the kingpin by the rotation angle α_K, left
    positive on both wheels like α, which is the own-frame rotation u α_K about z_K (§2).
    """
    s0 = sympy.Matrix([0, sympy.sin(eps), -sympy.cos(eps)])
    turn = frames.frame_rotation("z", u * alpha_K).T  # turns a vector by u α_K about z_K
    return (turn * s0).applyfunc(lambda e: reduce_side(sympy.expand(e)))


# --- (11): the kingpin rotation angle --------------------------------------------------------

theta_K, lam = frames.theta_K, frames.lam
Gamma_K, kappa_K = sym("Gamma_K"), sym("kappa_K")


def _heading_condition():
    """The condition that fixes α_K, as G_s sin α_K + G_c cos α_K + G_0 = 0.

    The wheel plane is normal to the spindle s = (m_K)^T s_K (s_K of (10)); its trace on a plane
    parallel to xy has the direction s × z = (s_y, -s_x, 0), whose own-frame angle is u α (the
    text: its slope is u tan α).  So cos α s_x + u sin α s_y = 0 (the text's condition times
    cos α: no tan α, and valid through α = ±90°), multiplied by -u so that G_s > 0 for a wheel
    near straight ahead, where the branch through α_K ≈ α is the principal one.
    """
    s = frames.kingpin_frame().T * spindle_direction_kingpin()
    g = sympy.expand(reduce_side(sympy.expand(-u * sympy.cos(frames.alpha) * s[0] - sympy.sin(frames.alpha) * s[1])))
    gs, gc = g.coeff(sympy.sin(alpha_K)), g.coeff(sympy.cos(alpha_K))
    g0 = sympy.expand(g - gs * sympy.sin(alpha_K) - gc * sympy.cos(alpha_K))
    return gs, gc, g0


def kingpin_rotation_angle():
    """(11) α_K: G_s sin α_K + G_c cos α_K = R sin(α_K + atan2(G_c, G_s)) = -G_0, so
    α_K = asin(-G_0 / R) - atan2(G_c, G_s), R = sqrt(G_s^2 + G_c^2): the branch through α_K ≈ α of
    a wheel that steers.  No solution (|G_0| > R: the heading α is out of reach) gives NaN."""
    gs, gc, g0 = _heading_condition()
    return sympy.asin(-g0 / sympy.sqrt(gs**2 + gc**2)) - sympy.atan2(gc, gs)


def kingpin_rotation_helpers():
    """Γ_K and κ_K of (11) in the paper's normalisation: the condition divided by -cos ε cos α."""
    gs, gc, g0 = _heading_condition()
    norm = sympy.sin(eps) * sympy.cos(frames.alpha)  # (cos ε cos α) tan ε
    return {"Gamma_K": reduce_side(sympy.expand((gs**2 + gc**2) / norm**2)), "kappa_K": sympy.atan(-gc / gs)}


# --- (16), (17): the arms' angles to their x y' planes -------------------------------------------


def _arm_angle(point, rotations, length):
    """The third Euler angle of an arm frame from the arm's tip.

    The arm frame (2)/(3) turns the body frame by the first two rotations (about z, then y'), then
    about x by the arm's angle to the x y' plane, so that y is along the arm: in the intermediate
    frame the tip is C_x(θ)^T (0, l, 0) = (0, l cos θ, -l sin θ).  So sin θ = -z'/l.
    """
    p = frames.compose(rotations[:2]) * sympy.Matrix(point)
    return sympy.asin(reduce_side(sympy.expand(-p[2])) / length)


def lower_arm_angle():
    """(16) θ_oa from the ball joint A = (x_a, y_a, z_a) (the arm runs from O, the origin) and l_L."""
    return _arm_angle([sym("x_a"), sym("y_a"), sym("z_a")], frames.LOWER_ARM, sym("l_L"))


def upper_arm_angle():
    """(17) θ_bc from the ball joint B and the arm's pivot C (the arm runs from C) and l_U."""
    b = [sym("x_b") - sym("x_c"), sym("y_b") - sym("y_c"), sym("z_b") - sym("z_c")]
    return _arm_angle(b, frames.UPPER_ARM, sym("l_U"))


# --- (18)-(22): tie rod and spring, from the points' coordinates ---------------------------------


def point(name):
    """The xyz coordinates (x_n, y_n, z_n) of the paper's point ``name`` (a, h, i, p, q, ...)."""
    return sympy.Matrix([sym(f"{c}_{name}") for c in "xyz"])


def distance(p, q):
    """|q - p| in the orthonormal xyz frame."""
    d = q - p
    return sympy.sqrt((d.T * d)[0])


def direction(p, q):
    """The direction cosines of the line p -> q in xyz: (q - p) / |q - p|."""
    return (q - p) / distance(p, q)


def tie_rod_direction():
    """(18) (λ_I, μ_I, ν_I): the tie rod's direction cosines in xyz, positive from H (knuckle arm)
    to I (steering linkage)."""
    return direction(point("h"), point("i"))


def spring_direction():
    """(19) (λ_S, μ_S, ν_S): the shock absorber's direction cosines, positive from P (spring seat
    on the lower arm) to Q (fixed in the body)."""
    return direction(point("p"), point("q"))


def spring_length():
    """(20) l_S = |PQ|, the suspension spring's length."""
    return distance(point("p"), point("q"))


l_s, l_s0, delta = sym("l_s"), sym("l_s0"), sym("delta")


def spring_deflection():
    """(21) δ = l_S(0) - l_S: free length minus length, positive when the spring is compressed."""
    return l_s0 - l_s


def spring_seat(arm_length=None):
    """(22) P: the spring seat on the line OA at the distance l_P from the lower-arm pivot O (the
    origin of xyz), P = l_P A / |OA|.

    |OA| is the lower arm's length l_L (the arm runs from O to A, the text after (16)).  By default
    that is how the kernel takes it; ``arm_length`` replaces it (the audit gives |OA| itself, to
    derive the point from its definition alone).
    """
    a = point("a")
    length = sym("l_L") if arm_length is None else arm_length
    return sym("l_P") * a / length
