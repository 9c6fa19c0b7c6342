"""Section 3: the geometry of the front wheel system, (8)-(22), from the text's definitions.

Each quantity is built from what the text says it is, through the frames of
:mod:`derive.model.frames`, never by retyping the printed formula.  Every
public function is a model function (``derive.model.symbolic``): its
parameters are the symbol table's names, in the order its kernel takes them.
"""
from __future__ import annotations

import sympy

from derive.compare import Domain
from derive.equations import REMARKS, Approximation
from derive.model import Point, at, components, equation, frames, point, symbolic
from derive.model.sides import reduce_side, u
from derive.symbols import ANY_ANGLE, FULL_LOCK, sym

alpha_R, sigma_R = sym("alpha_R"), sym("sigma_R")
theta_W, beta_F = sym("theta_W"), sym("beta_F")

# Unit vectors are compared past ±90°: they hold at every angle.
_ANY_ANGLE = Domain(*ANY_ANGLE)
# Where the printed single-argument forms of (8) are valid (the wheel heading within ±90° of x_R):
# compared wider than the physical domain, steer to ±57°, camber, roll and pitch to ±17°.
_ROAD_DOMAIN = {frames.alpha: Domain(-1.0, 1.0), frames.sigma: Domain(-0.3, 0.3),
                frames.psi: Domain(-0.3, 0.3), frames.phi: Domain(-0.3, 0.3)}
# The ground angles are atan2 of a spindle's components, ill-conditioned as the spindle nears the road
# normal: their kernels are tested to a few ulp where the wheel is a wheel (camber, roll and pitch within ±30°).
_WHEEL_ON_ROAD = {"sigma": (-0.5, 0.5), "psi": (-0.5, 0.5), "phi": (-0.5, 0.5)}
_CONTACT = {"x_e": "x coordinate (xyz frame of the wheel system) of the tyre contact centre: E' of (30) "
                   "with the tyre deformed, E without",
            "y_e": "y coordinate (xyz frame, outward) of the tyre contact centre: E' of (30), or E"}
_RENAME_CONTACT = {"x_e_p": "x_e", "y_e_p": "y_e"}  # the kernels take the contact centre E' or E


def wheel_axis_in_road(alpha=frames.alpha, sigma=frames.sigma, psi=frames.psi, phi=frames.phi, u=u):
    """The spindle direction y_r (outward) in road coordinates: the second row of (7)."""
    return frames.wheel_from_road(alpha, sigma, psi, phi, u)[1, :]


@equation(8, "the heading of the line where the wheel plane meets the road plane, from the spindle row of (7)",
          block="S", sample=_ROAD_DOMAIN,
          kernel={"note": "left positive on both wheels, like α", "any_angle": True, "widen": _WHEEL_ON_ROAD})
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


@equation(9, "the inclination of the spindle (second row of (7)) to the road plane", block="K", sample=_ROAD_DOMAIN,
          kernel={"note": "against the road plane (σ is against the body); top outward positive", "any_angle": True,
                  "widen": _WHEEL_ON_ROAD})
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


@equation(15, "heading on the road minus direction of travel of the contact centre", block="B", definition=True,
          kernel={"any_angle": True})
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


@equation(12, "the rigid-body velocity of the contact centre under body yaw plus the centre of gravity's velocity, in "
          "road axes", block="V",
          approximations=lambda: {"value": Approximation(
              contact_travel_angle(exact=False),
              "the yaw term -u θ̇ (c + y'_e) sin ψ sin φ of the lateral velocity (second order in roll and pitch)",
              stated=False, text="the text before (12) (line 243) gives the velocity components of the yaw, "
              "(a + x'_e) θ̇ cos ψ and u (c + y'_e) θ̇ cos φ, as they are: it does not say that a term is left out",
              remarks=REMARKS)},
          kernel={"note": "exact: with the second-order yaw term (12) drops", "rename": _RENAME_CONTACT,
                  "notes": _CONTACT, "any_angle": True,
                  "widen": {"beta": (-0.3, 0.3), "psi": (-0.5, 0.5), "phi": (-0.5, 0.5)}})
@symbolic
def contact_travel_angle(V, beta, yaw_rate, a, c, x_e_p, y_e_p, psi, phi, u, *, exact: bool = True) -> "theta_W":
    """Direction of travel θ_W of the contact centre from the body's heading, in the road plane, left positive.

    (12): u times the own-axes angle of the contact centre's velocity (left positive on both wheels,
    like α).  ``exact=False`` drops the second-order yaw term, as the paper does."""
    vx, vy = contact_velocity(exact)
    return at(reduce_side(u * sympy.atan2(vy, vx)), V=V, beta=beta, yaw_rate=yaw_rate, a=a, c=c, x_e_p=x_e_p,
              y_e_p=y_e_p, psi=psi, phi=phi, u=u)


@equation(14, "the contact centre's speed from its longitudinal velocity and θ_W", block="V",
          kernel={"rename": _RENAME_CONTACT, "notes": _CONTACT, "any_angle": True,
                  "widen": {"beta": (-0.3, 0.3), "phi": (-0.5, 0.5), "theta_W": (-0.5, 0.5)}})
@symbolic
def contact_speed(V, beta, yaw_rate, c, y_e_p, phi, theta_W, u) -> "V_F":
    """Speed V_F of the contact centre: its longitudinal velocity times sec θ_W.

    (14): the longitudinal component of the contact centre's velocity is V_F cos θ_W, and that
    component has no dropped term, so V_F = v_x sec θ_W holds exactly for the exact θ_W."""
    vx, _ = contact_velocity(True)
    return at(vx / sympy.cos(sym("theta_W")), V=V, beta=beta, yaw_rate=yaw_rate, c=c, y_e_p=y_e_p, phi=phi,
              theta_W=theta_W, u=u)


@equation(13, "rolling without slip along the wheel's heading", block="Q",
          forms=lambda: {"relation": {omega: wheel_spin_rate()}},
          kernel={"note": "the printed (13), ω r_e cos β_F = V_F, is an erratum (see the audit)", "any_angle": True})
@symbolic
def wheel_spin_rate(V_F, beta_F, r_e) -> "omega":
    """Wheel spin rate ω for rolling without slip: ω r_e = V_F cos β_F (corrected (13)).

    (13): the circumferential speed ω r_e equals the contact centre's velocity along the wheel's
    heading, V_F cos β_F (β_F of (15))."""
    return V_F * sympy.cos(beta_F) / r_e


# --- (10): the wheel spindle in the kingpin frame ----------------------------------------------

eps, alpha_K = sym("eps"), sym("alpha_K")


@equation(10, "the spindle at ε from the kingpin's downward direction, turned about the kingpin by α_K", block="R",
          forms=lambda: components(spindle_direction_kingpin()), definition=True,
          # a unit vector turned about z_K: it holds at any angle (ε's physical range, to 1.55, included)
          sample={sym("eps"): _ANY_ANGLE, sym("alpha_K"): _ANY_ANGLE}, kernel={"any_angle": True})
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


@equation(11, "the wheel plane normal to the spindle (10) in body axes through (6), its horizontal trace at u tan α",
          block="R", forms=lambda: {"value": kingpin_rotation_angle(), **kingpin_rotation_helpers()},
          quantity="alpha_K", sample={frames.alpha: Domain(*FULL_LOCK)},
          kernel={"note": "left positive like α; NaN where no rotation about the kingpin reaches α",
                  "widen": {"alpha": FULL_LOCK}})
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


@equation(16, "the tip A in the frame of (2) before its last rotation: sin θ_oa = -z'/l_L", block="A",
          kernel={"note": "NaN where A's offset from the x_L y'_L plane exceeds l_L"})
@symbolic
def lower_arm_angle(x_a, y_a, z_a, theta_L, phi_L, l_L) -> "theta_oa":
    """Lower arm's angle θ_oa to the x_L y'_L plane, from its ball joint A.

    (16): from A = (x_a, y_a, z_a) (the arm runs from O, the origin) and the arm's length l_L."""
    return at(_arm_angle([x_a, y_a, z_a], frames.LOWER_ARM, l_L), theta_L=theta_L, phi_L=phi_L)


@equation(17, "the tip B, from the pivot C, in the frame of (3) before its last rotation", block="A",
          kernel={"note": "NaN where B's offset from the x_U y'_U plane exceeds l_U"})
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


@equation(18, "the unit vector from H to I in the orthonormal xyz frame", block="R",
          forms=lambda: components(tie_rod_direction()), definition=True,
          given=lambda: {sym("l_I"): (distance(point("h"), point("i")),
                                      "the text after (18): l_I is the length of the tie rod HI")},
          kernel={"note": "NaN where H and I coincide"})
@symbolic
def tie_rod_direction(h: Point, i: Point) -> "lambda_I, mu_I, nu_I":
    """Direction cosines (λ_I, μ_I, ν_I) of the tie rod, positive from H to I.

    (18): in xyz, from H (knuckle arm) to I (steering linkage)."""
    return direction(h, i)


@equation(19, "the unit vector from P to Q in the orthonormal xyz frame", block="L_s",
          forms=lambda: components(spring_direction()), definition=True,
          given=lambda: {l_s: (spring_length(), "the text after (19) and (20): l_S is the length of PQ")},
          kernel={"note": "NaN where P and Q coincide"})
@symbolic
def spring_direction(p: Point, q: Point) -> "lambda_S, mu_S, nu_S":
    """Direction cosines (λ_S, μ_S, ν_S) of the shock absorber, positive from P to Q.

    (19): from P (spring seat on the lower arm) to Q (fixed in the body)."""
    return direction(p, q)


@equation(20, "the Euclidean distance of P and Q in the orthonormal xyz frame", block="L_s", definition=True,
          kernel=True)
@symbolic
def spring_length(p: Point, q: Point) -> "l_s":
    """Length l_S of the shock absorber (suspension spring) PQ.

    (20): the Euclidean distance of P and Q in the orthonormal xyz frame."""
    return distance(p, q)


l_s, l_s0, delta = sym("l_s"), sym("l_s0"), sym("delta")


@equation(21, "free length minus length: compression positive", block="L_s", definition=True, kernel=True)
@symbolic
def spring_deflection(l_s0, l_s) -> "delta":
    """Deflection δ = l_S(0) - l_S of the suspension spring, compression positive.

    (21): free length minus length."""
    return l_s0 - l_s


@equation(22, "the point of the segment OA (O the origin) at the distance l_P from O", block="A",
          forms=lambda: {f"relation_{c}": dict(zip(point("p"), spring_seat(l_L=_oa()))) for c in "xyz"},
          given=lambda: {sym("l_L"): (_oa(), "the text after (16): l_L is the length of the lower arm OA, "
                                             "O the origin of xyz")},
          kernel={"note": "O is the origin; l_L = |OA|, the lower arm's length"})
@symbolic
def spring_seat(a: Point, l_P, l_L) -> "p":
    """Spring seat P on the lower arm: on OA at l_P from the pivot O, P = (l_P / l_L) A.

    (22): the point of the line OA at the distance l_P from the lower-arm pivot O (the origin of
    xyz), P = l_P A / |OA|.  |OA| is the lower arm's length l_L (the arm runs from O to A, the text
    after (16)); the audit passes |OA| itself as ``l_L``, to derive the point from its definition
    alone."""
    return l_P * a / l_L


def _oa():
    """|OA|, O the origin of xyz: the lower arm's length l_L as (22) takes it."""
    return distance(sympy.zeros(3, 1), point("a"))
