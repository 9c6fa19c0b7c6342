"""Section 3: the geometry of the front wheel system, (8)-(22), from the text's definitions.

Each quantity is built from what the text says it is, through the frames of
:mod:`derive.model.frames`, never by retyping the printed formula.  Every
public function is a model function (``derive.model.symbolic``): its
parameters are the symbol table's names, in the order its kernel takes them.
"""
from __future__ import annotations

import sympy

from derive.model import Point, at, frames, point, symbolic
from derive.model.sides import reduce_side, u
from derive.symbols import sym

alpha_R, sigma_R = sym("alpha_R"), sym("sigma_R")
theta_W, beta_F = sym("theta_W"), sym("beta_F")


def wheel_axis_in_road(alpha=frames.alpha, sigma=frames.sigma, psi=frames.psi, phi=frames.phi, u=u):
    """The spindle direction y_r (outward) in road coordinates: the second row of (7)."""
    return frames.wheel_from_road(alpha, sigma, psi, phi, u)[1, :]


@symbolic
def ground_steer_angle(alpha, sigma, psi, phi, u) -> "alpha_R":
    """Ground steer angle α_R: the wheel's heading on the road, left positive on both wheels.

    (8): the heading of the line where the wheel plane (y_r = const) meets the road plane
    (z_R = const), in road coordinates.  With n = y_r in road coordinates, the line's direction is n × z_R = (n_y, -n_x, 0), forward
    for a straight wheel.  Its own-frame angle atan2(-n_x, n_y) is turned into the physical,
    left-positive sense of α (§2: the own-frame angle is u times the physical one): α_R = u atan2(-n_x, n_y).
    """
    n = wheel_axis_in_road(alpha, sigma, psi, phi, u)
    return reduce_side(u * sympy.atan2(-n[0], n[1]))


@symbolic
def ground_camber(alpha, sigma, psi, phi, u) -> "sigma_R":
    """Ground camber σ_R: the spindle's inclination to the road plane, top outward positive.

    (9): sin σ_R is the projection of the unit spindle on z_R, top outward positive (the outward
    spindle then points down: -n_z).

    Written as atan2(-n_z, |n_xy|), which is asin(-n_z) for a unit n without asin's loss of
    accuracy (and NaN from rounding) near ±90°.
    """
    n = wheel_axis_in_road(alpha, sigma, psi, phi, u)
    return sympy.atan2(-n[2], sympy.sqrt(n[0] ** 2 + n[1] ** 2))


@symbolic
def front_slip_angle(alpha_R, theta_W) -> "beta_F":
    """Front-wheel slip angle β_F = α_R - θ_W.

    (15): the wheel's heading on the road, α_R, less the direction of travel of its contact
    centre, θ_W; both in the road plane and left-positive (a definition)."""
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


@symbolic
def contact_travel_angle(V, beta, yaw_rate, a, c, x_e_p, y_e_p, psi, phi, u, *, exact: bool = True) -> "theta_W":
    """Direction of travel θ_W of the contact centre from the body's heading, in the road plane, left positive.

    (12): u times the own-axes angle of the contact centre's velocity (left positive on both wheels,
    like α).  ``exact=False`` drops the second-order yaw term, as the paper does."""
    vx, vy = contact_velocity(exact)
    return at(reduce_side(u * sympy.atan2(vy, vx)), V=V, beta=beta, yaw_rate=yaw_rate, a=a, c=c, x_e_p=x_e_p,
              y_e_p=y_e_p, psi=psi, phi=phi, u=u)


@symbolic
def contact_speed(V, beta, yaw_rate, c, y_e_p, phi, theta_W, u) -> "V_F":
    """Speed V_F of the contact centre: its longitudinal velocity times sec θ_W.

    (14): the longitudinal component of the contact centre's velocity is V_F cos θ_W, and that
    component has no dropped term, so V_F = v_x sec θ_W holds exactly for the exact θ_W."""
    vx, _ = contact_velocity(True)
    return at(vx / sympy.cos(sym("theta_W")), V=V, beta=beta, yaw_rate=yaw_rate, c=c, y_e_p=y_e_p, phi=phi,
              theta_W=theta_W, u=u)


@symbolic
def wheel_spin_rate(V_F, beta_F, r_e) -> "omega":
    """Wheel spin rate ω for rolling without slip: ω r_e = V_F cos β_F (corrected (13)).

    (13): the circumferential speed ω r_e equals the contact centre's velocity along the wheel's
    heading, V_F cos β_F (β_F of (15))."""
    return V_F * sympy.cos(beta_F) / r_e


# --- (10): the wheel spindle in the kingpin frame ----------------------------------------------

eps, alpha_K = sym("eps"), sym("alpha_K")


@symbolic
def spindle_direction_kingpin(eps, alpha_K, u) -> "lambda_W_K, mu_W_K, nu_W_K":
    """Unit wheel spindle J→K in the kingpin frame: (-u sin ε sin α_K, sin ε cos α_K, -cos ε).

    (10): ε is the angle between the spindle and the kingpin (Fig. 11), measured from the kingpin's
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


@symbolic
def kingpin_rotation_angle(alpha, lam, theta_K, eps, u) -> "alpha_K":
    """Kingpin rotation angle α_K that gives the steer angle α (wheel plane normal to the spindle (10)).

    (11): G_s sin α_K + G_c cos α_K = R sin(α_K + atan2(G_c, G_s)) = -G_0, so
    α_K = asin(-G_0 / R) - atan2(G_c, G_s), R = sqrt(G_s^2 + G_c^2): the branch through α_K ≈ α of
    a wheel that steers.  No solution (|G_0| > R: the heading α is out of reach) gives NaN."""
    gs, gc, g0 = _heading_condition()
    return at(sympy.asin(-g0 / sympy.sqrt(gs**2 + gc**2)) - sympy.atan2(gc, gs), alpha=alpha, lam=lam,
              theta_K=theta_K, eps=eps, u=u)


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


@symbolic
def lower_arm_angle(x_a, y_a, z_a, theta_L, phi_L, l_L) -> "theta_oa":
    """Lower arm's angle θ_oa to the x_L y'_L plane, from its ball joint A.

    (16): from A = (x_a, y_a, z_a) (the arm runs from O, the origin) and the arm's length l_L."""
    return at(_arm_angle([x_a, y_a, z_a], frames.LOWER_ARM, l_L), theta_L=theta_L, phi_L=phi_L)


@symbolic
def upper_arm_angle(x_b, y_b, z_b, x_c, y_c, z_c, theta_U, phi_U, l_U) -> "theta_bc":
    """Upper arm's angle θ_bc to the x_U y'_U plane, from its ball joint B and pivot C.

    (17): the arm runs from C to B; l_U is its length."""
    return at(_arm_angle([x_b - x_c, y_b - y_c, z_b - z_c], frames.UPPER_ARM, l_U), theta_U=theta_U, phi_U=phi_U)


# --- (18)-(22): tie rod and spring, from the points' coordinates ---------------------------------


def distance(p, q):
    """|q - p| in the orthonormal xyz frame."""
    d = q - p
    return sympy.sqrt((d.T * d)[0])


def direction(p, q):
    """The direction cosines of the line p -> q in xyz: (q - p) / |q - p|."""
    return (q - p) / distance(p, q)


@symbolic
def tie_rod_direction(h: Point, i: Point) -> "lambda_I, mu_I, nu_I":
    """Direction cosines (λ_I, μ_I, ν_I) of the tie rod, positive from H to I.

    (18): in xyz, from H (knuckle arm) to I (steering linkage)."""
    return direction(h, i)


@symbolic
def spring_direction(p: Point, q: Point) -> "lambda_S, mu_S, nu_S":
    """Direction cosines (λ_S, μ_S, ν_S) of the shock absorber, positive from P to Q.

    (19): from P (spring seat on the lower arm) to Q (fixed in the body)."""
    return direction(p, q)


@symbolic
def spring_length(p: Point, q: Point) -> "l_s":
    """Length l_S of the shock absorber (suspension spring) PQ.

    (20): the Euclidean distance of P and Q in the orthonormal xyz frame."""
    return distance(p, q)


l_s, l_s0, delta = sym("l_s"), sym("l_s0"), sym("delta")


@symbolic
def spring_deflection(l_s0, l_s) -> "delta":
    """Deflection δ = l_S(0) - l_S of the suspension spring, compression positive.

    (21): free length minus length."""
    return l_s0 - l_s


@symbolic
def spring_seat(a: Point, l_P, l_L) -> "p":
    """Spring seat P on the lower arm: on OA at l_P from the pivot O, P = (l_P / l_L) A.

    (22): the point of the line OA at the distance l_P from the lower-arm pivot O (the origin of
    xyz), P = l_P A / |OA|.  |OA| is the lower arm's length l_L (the arm runs from O to A, the text
    after (16)); the audit passes |OA| itself as ``l_L``, to derive the point from its definition
    alone."""
    return l_P * a / l_L
