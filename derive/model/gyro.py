"""§4.2: the gyroscopic moments of a front wheel, from steering (41)-(43) and from body roll (44)-(48).

Vectors here follow the paper's (41), (44): an angular velocity, an angular momentum or a moment is
given by its *physical* (right-hand-rule) components along the unit vectors of the side's own axes;
the cross product is written in components as usual, and the factor -u of (41), (44) turns that
coordinate formula into the physical product on the right side, whose own axes are left-handed
(DESIGN §3).  So the steering rate about the kingpin (up on both sides, left steer positive) is
α̇_K z_K, the wheel's spin about its spindle (outward) is u ω (φ̇*_y of (40): a wheel rolling forward
turns about the vehicle's left, which is outward on the left wheel and inward on the right), and the
body's roll rate is ψ̇ along x (ψ > 0 rolls the body to the right: (1) turns the road frame by -ψ).

The gyroscopic moment is the inertial reaction of the wheel whose axis is carried round by the
rotation Ω_f of the frame it spins in (the knuckle under steering, the body under roll): -Ω_f × H,
with H the wheel's angular momentum, J_W about its spin axis and J'_W about a diameter.  It is a
couple: where the rotation axis passes does not enter, only its direction.
"""
from __future__ import annotations

import sympy

from derive.model import equation, frames, geometry, symbolic
from derive.model.sides import reduce_side, u
from derive.symbols import sym


def _cosines(vector, *names) -> dict:
    """The direction cosines ``names`` (of λ, μ, ν) of ``vector``, as forms."""
    return {n: vector[("lambda", "mu", "nu").index(n)] for n in names}


_RECONSTRUCTED = ("the lost text between (44) and (47), as the project reconstructs it: the roll rate ψ̇ along x and "
                  "H_ψ (J_W, J'_W, the spin u ω along the spindle of (10), (6)) projected on ξ', ζ', and -u (ψ̇ × H_ψ) "
                  "projected on η'")
_RECONSTRUCTED_FORMS = {
    "forms": lambda: {**roll_components(), "value": roll_gyro_moment()}, "quantity": "M_psi",
    "given": lambda: {sym("Gamma"): (roll_gamma(), "the line after (48): Γ, as (47), (48) use it (compared there)")}}

eps, alpha_K, lam, theta_K = geometry.eps, geometry.alpha_K, frames.lam, frames.theta_K
alpha, sigma = frames.alpha, frames.sigma
J_W, J_W_p, omega = sym("J_W"), sym("J_W_p"), sym("omega")
alpha_K_dot, psi_dot = sym("alpha_K_dot"), sym("psi_dot")

Z = sympy.Matrix([0, 0, 1])


def _clean(v):
    return v.applyfunc(lambda e: reduce_side(sympy.expand(e)))


def angular_momentum(rate, spindle, J_W=J_W, J_W_p=J_W_p, omega=omega, u=u):
    """H of the wheel turning at ``rate`` (the frame's rotation) plus its spin u ω about the unit
    ``spindle``: J_W times the spin-axis part of the angular velocity, J'_W times the rest."""
    w = rate + u * omega * spindle
    along = (w.T * spindle)[0]
    return J_W * along * spindle + J_W_p * (w - along * spindle)


def gyroscopic_moment(rate, spindle, J_W=J_W, J_W_p=J_W_p, omega=omega, u=u):
    """-u (Ω_f × H) in the side's own axes (physical components): (41), (44)."""
    return -u * rate.cross(angular_momentum(rate, spindle, J_W, J_W_p, omega, u))


# --- steering: (41)-(43) ------------------------------------------------------------------------


def steer_axes(eps=eps, alpha_K=alpha_K, u=u):
    """The unit vectors ξ, η, ζ of Fig. 17 in the kingpin frame.

    ζ along the spindle (10), outward; ξ in the plane of the kingpin and the spindle, normal to the
    spindle, towards the kingpin's upper end (so the kingpin has the ξ component + sin ε, as the
    components before (42) say); η normal to both, forward: η = ζ × ξ, which makes (ξ, η, ζ) a triad
    in which the η component of a × b is a_ζ b_ξ - a_ξ b_ζ."""
    s = geometry.spindle_direction_kingpin(eps, alpha_K, u)
    xi = (Z - (Z.T * s)[0] * s) / sympy.sin(eps)  # |k - (k.s) s| = sin ε for 0 < ε < π
    eta = s.cross(Z) / sympy.sin(eps)
    return _clean(xi), _clean(eta), s


def steer_rate_kingpin(alpha_K_dot=alpha_K_dot):
    """The steering rate α̇_K along the kingpin (z_K), physical components: left steer positive."""
    return alpha_K_dot * Z


def steer_components(J_W=J_W, J_W_p=J_W_p, omega=omega, alpha_K_dot=alpha_K_dot, eps=eps, u=u):
    """{α̇_Kξ, α̇_Kζ, H_αξ, H_αζ}: the ξ and ζ components of the steering rate and of the wheel's
    angular momentum (text before (42)), projected from the vectors at α_K = 0 (the whole
    configuration turns with α_K about the kingpin, which changes no component along ξ, η, ζ; the
    cross-check of (42) projects at any α_K)."""
    xi, _, zeta = steer_axes(eps, 0, u)
    rate = steer_rate_kingpin(alpha_K_dot)
    h = angular_momentum(rate, zeta, J_W, J_W_p, omega, u)
    proj = lambda v, e: sympy.factor(reduce_side(sympy.expand(sympy.trigsimp((v.T * e)[0]))))  # noqa: E731
    return {"alpha_K_dot_xi": proj(rate, xi), "alpha_K_dot_zeta": proj(rate, zeta),
            "H_a_xi": proj(h, xi), "H_a_zeta": proj(h, zeta)}


# (41), (44): the vector law is the definition; the magnitude line printed after it is derived from the law (the η
# component of the cross product in the text's triad) and checked, not a definition
@equation(41, "the η component of -u (α̇_K × H_α) for two vectors of the ξζ plane, in the triad ξ, η = ζ × ξ, ζ",
          block="M_a")
@symbolic
def steer_gyro_magnitude(alpha_K_dot_xi, alpha_K_dot_zeta, H_a_xi, H_a_zeta, u) -> "M_a":
    """The η component of -u (α̇_K × H_α) from the ξ, ζ components of α̇_K and H_α.

    (41): both vectors lie in the ξζ plane (Fig. 17); their product is along η, and its η component
    is read off the vectors built in the triad of ``steer_axes`` (taken at ε = π/2, α_K = 0, where
    it is the kingpin frame turned: the result is the same for every ε, α_K)."""
    xi, eta, zeta = steer_axes(sympy.pi / 2, 0, 1)
    a = alpha_K_dot_xi * xi + alpha_K_dot_zeta * zeta
    h = H_a_xi * xi + H_a_zeta * zeta
    return sympy.expand((-u * a.cross(h)).T * eta)[0]


@equation(42, "-u (α̇_K × H_α) on η, α̇_K along the kingpin, the spin u ω along the spindle at ε, H_α from J_W, J'_W",
          block="M_a", forms=lambda: {"value": steer_gyro_moment(), **steer_components()}, quantity="M_a",
          kernel={"cites": (42, 41), "note": "the gyroscopic reaction -Ω × H on the wheel, as (37)-(39) add it (the "
                  "spindle supplies its negative), positive forward along η (43); ≈ J_W ω α̇_K sin ε for α̇_K ≪ ω"})
@symbolic
def steer_gyro_moment(J_W, J_W_p, omega, alpha_K_dot, eps, u) -> "M_a":
    """Gyroscopic moment M_α of the front wheel from steering, positive along η (forward).

    (42): -u (α̇_K × H_α) (41) projected on η, with the steering rate α̇_K along the kingpin, the spin
    u ω along the spindle at ε to the kingpin, and H_α = J_W (spin-axis part) + J'_W (the rest);
    computed at α_K = 0 (the magnitude does not depend on α_K)."""
    _, eta, zeta = steer_axes(eps, 0, u)
    m = gyroscopic_moment(steer_rate_kingpin(alpha_K_dot), zeta, J_W, J_W_p, omega, u)
    return sympy.factor(reduce_side(sympy.expand(sympy.trigsimp((m.T * eta)[0]))), alpha_K_dot)


def steer_direction_kingpin(alpha_K=alpha_K, u=u):
    """η in the kingpin frame: (cos α_K, u sin α_K, 0), the direction of the line (before (43)) where
    the wheel plane meets the plane through K normal to the kingpin; ε cancels."""
    return steer_axes(eps, alpha_K, u)[1]


@equation(43, "η (the wheel plane's trace on the plane through K normal to the kingpin) through (6) and (4); "
          "μ where α, σ are those α_K gives", block="M_a",
          forms=lambda: {"relation_plane": wheel_plane_points(), "relation_line": intersection_points(),
                         **_cosines(steer_gyro_direction(), "lambda", "nu")},
          kernel={"note": "unit; μ = 0 where α, σ are the steer and camber α_K gives", "any_angle": True})
@symbolic
def steer_gyro_direction(alpha, sigma, lam, theta_K, alpha_K, u) -> "lambda_Ma_r, mu_Ma_r, nu_Ma_r":
    """Direction cosines of the steering gyroscopic moment M_α in the wheel frame x_r y_r z_r.

    (43): η, the line where the wheel plane meets the plane through K normal to the kingpin, from
    the kingpin frame through (6) into xyz and through (4) into the wheel frame.  The second one is 0
    when α, σ are the steer and camber that α_K gives (the spindle is then y_r); for other inputs it
    is what it is, and the vector stays a unit vector."""
    eta = steer_direction_kingpin(alpha_K, u)
    m = frames.wheel_frame(alpha, sigma, u) * frames.kingpin_frame(lam, theta_K).T
    return _clean(m * eta)


def wheel_plane_points(eps=eps, alpha_K=alpha_K, u=u):
    """{z_K}: the wheel plane through K (the points whose offset from K is normal to the spindle (10)),
    solved for z_K at given x_K, y_K, in the kingpin frame (the wheel-plane equation before (43))."""
    s = geometry.spindle_direction_kingpin(eps, alpha_K, u)
    dx, dy = sym("x_K") - sym("x_k_K"), sym("y_K") - sym("y_k_K")
    return {sym("z_K"): sym("z_k_K") - (s[0] * dx + s[1] * dy) / s[2]}


def intersection_points(eta=sym("eta"), alpha_K=alpha_K, u=u):
    """{x_K, y_K}: the point at η from K on the line where the wheel plane meets the plane through K
    normal to the kingpin (the line before (43)), in the kingpin frame."""
    e = steer_direction_kingpin(alpha_K, u)
    return {sym("x_K"): sym("x_k_K") + eta * e[0], sym("y_K"): sym("y_k_K") + eta * e[1]}


# --- roll: (44)-(48) ---------------------------------------------------------------------------

X = sympy.Matrix([1, 0, 0])


def spindle_body(lam=lam, theta_K=theta_K, eps=eps, alpha_K=alpha_K, u=u):
    """The unit spindle (10) in xyz through (6)."""
    return _clean(frames.kingpin_frame(lam, theta_K).T * geometry.spindle_direction_kingpin(eps, alpha_K, u))


def roll_gamma(theta_K=theta_K, eps=eps, alpha_K=alpha_K, u=u):
    """Γ = |ζ' × x|^2 = 1 - (x component of the spindle)^2, computed in the kingpin frame (x there
    is the first column of (6); λ drops out)."""
    s = geometry.spindle_direction_kingpin(eps, alpha_K, u)
    x_K = frames.kingpin_frame(0, theta_K) * X  # x in kingpin coordinates; λ, a turn about x, leaves x
    c = s.cross(x_K)
    return reduce_side(sympy.expand((c.T * c)[0]))


def roll_axes(lam=lam, theta_K=theta_K, eps=eps, alpha_K=alpha_K, u=u):
    """ξ', η', ζ' of the text after (44), in xyz: ζ' along the spindle (outward), ξ' in the plane of
    x and ζ' normal to ζ', forward, η' = ζ' × ξ' normal to both, downward.  |ζ' × x| = √Γ."""
    s = spindle_body(lam, theta_K, eps, alpha_K, u)
    root = sympy.sqrt(1 - s[0] ** 2)  # = √Γ for the unit spindle (Γ = |ζ' × x|^2 = 1 - ζ'_x^2)
    xi = (X - s[0] * s) / root
    eta = s.cross(X) / root
    return xi, eta, s


def roll_rate_body(psi_dot=psi_dot):
    """The body's roll rate ψ̇ along x (assumed: the roll axis parallel to the body's x axis, as the
    points K and U(0, y_k, z_k) of the text before (47) make it; pitch neglected)."""
    return psi_dot * X


def roll_components(J_W=J_W, J_W_p=J_W_p, omega=omega, psi_dot=psi_dot, theta_K=theta_K, eps=eps, alpha_K=alpha_K,
                    u=u):
    """{ψ̇_ξ', ψ̇_ζ', H_ψξ', H_ψζ'} projected from the vectors (the project's reconstruction of what the text
    lost between (44) and (47) held)."""
    xi, _, zeta = roll_axes(0, theta_K, eps, alpha_K, u)  # λ, a turn about x, changes no component
    rate = roll_rate_body(psi_dot)
    r_xi, r_zeta = (rate.T * xi)[0], (rate.T * zeta)[0]
    # the wheel's angular velocity is the roll rate plus the spin u ω along ζ' (none along ξ'); H has
    # J_W times its ζ' component and J'_W times its component along ξ', normal to the spin axis
    return {"psi_dot_xi_p": r_xi, "psi_dot_zeta_p": r_zeta,
            "H_psi_xi_p": J_W_p * r_xi, "H_psi_zeta_p": J_W * (u * omega + r_zeta)}


# (45), (46): lost, and which was which the text does not tell; both are compared with what the gap must hold
# (derive/paper/gyro.py), the components and the magnitude
@equation(45, _RECONSTRUCTED, block="M_p", **_RECONSTRUCTED_FORMS)
@equation(46, _RECONSTRUCTED, block="M_p", **_RECONSTRUCTED_FORMS,
          kernel={"cites": (44, 45, 46), "note": "the paper's (45), (46) are lost (what they were is undetermined): this "
                  "is the project's reconstruction from the law (44), checked against the printed (44), (47), (48) "
                  "(see the audit); the gyroscopic reaction -Ω × H on the wheel, as (37)-(39) add it, positive "
                  "downward along η' (48); the body's roll rate about x"})
@symbolic
def roll_gyro_moment(J_W, J_W_p, omega, psi_dot, theta_K, eps, alpha_K, u) -> "M_psi":
    """Gyroscopic moment M_ψ of the front wheel from body roll, positive along η' (downward).

    The law (44), -u (ψ̇ × H_ψ), projected on η', with the roll rate ψ̇ along x, the spin u ω along the
    spindle (10) through (6), H_ψ = J_W (spin-axis part) + J'_W (the rest).  The paper's own (45) and (46) are
    lost with the text between (44) and (47) (at least a page, Figs. 19 and 20): what they were is
    undetermined, and this is the project's reconstruction, not the paper's (the audit checks it against the
    printed (44), (47), (48)).  λ does not enter (a turn about x changes no component along x)."""
    _, eta, zeta = roll_axes(0, theta_K, eps, alpha_K, u)
    m = gyroscopic_moment(roll_rate_body(psi_dot), zeta, J_W, J_W_p, omega, u)
    return (m.T * eta)[0]


def roll_gyro_moment_compact(J_W=J_W, J_W_p=J_W_p, omega=omega, psi_dot=psi_dot, theta_K=theta_K, eps=eps,
                             alpha_K=alpha_K, u=u):
    """M_ψ gathered as (42) gathers M_α (the project's reconstruction; the paper's own form is lost):
    ψ̇ √Γ {J_W ω + u (J_W - J'_W) ψ̇ ζ'_x} with ζ'_x = cos ε sin θ_K - u sin ε sin α_K cos θ_K the spindle's x
    component."""
    sx = sympy.cos(eps) * sympy.sin(theta_K) - u * sympy.sin(eps) * sympy.sin(alpha_K) * sympy.cos(theta_K)
    root = sympy.sqrt(roll_gamma(theta_K, eps, alpha_K, u))
    return psi_dot * root * (J_W * omega + u * (J_W - J_W_p) * psi_dot * sx)


@equation(47, "η' = ζ' × x / |ζ' × x|, the downward normal of the plane of the spindle and x, with the spindle of "
          "(10) through (6)", block="M_p",
          forms=lambda: {**_cosines(roll_gyro_direction_body(), "mu", "nu"), "Gamma": roll_gamma()})
@symbolic
def roll_gyro_direction_body(lam, theta_K, eps, alpha_K, u) -> "lambda_Mpsi, mu_Mpsi, nu_Mpsi":
    """Direction cosines of the roll gyroscopic moment M_ψ in xyz.

    (47): η', the normal (downward) to the plane that holds the spindle line J K and U(0, y_k, z_k),
    i.e. the spindle and the x direction through K."""
    return _clean(roll_axes(lam, theta_K, eps, alpha_K, u)[1])


@equation(48, "η' of (47) through (4); μ where α, σ are those α_K gives; Γ = |ζ' × x|^2", block="M_p",
          forms=lambda: {**_cosines(roll_gyro_direction(), "lambda", "nu"), "Gamma": roll_gamma()},
          kernel={"cites": (48, 47), "note": "unit; μ = 0 where α, σ are the steer and camber α_K gives"})
@symbolic
def roll_gyro_direction(alpha, sigma, lam, theta_K, eps, alpha_K, u) -> "lambda_Mpsi_r, mu_Mpsi_r, nu_Mpsi_r":
    """Direction cosines of the roll gyroscopic moment M_ψ in the wheel frame x_r y_r z_r.

    (48): η' of (47) carried into the wheel frame by (4).  The second one is 0 when α, σ are the steer
    and camber that α_K gives (the spindle is then y_r)."""
    return _clean(frames.wheel_frame(alpha, sigma, u) * roll_gyro_direction_body(lam, theta_K, eps, alpha_K, u))


def consistent_wheel_angles(lam=lam, theta_K=theta_K, eps=eps, alpha_K=alpha_K, u=u):
    """{α, σ}: the steer and camber whose wheel frame (4) has the spindle of (10), (6) as y_r.

    y_r of (4) is (-u sin α cos σ, cos α cos σ, -sin σ), so σ = atan2(-s_z, |s_xy|) and
    α = atan2(-u s_x, s_y)."""
    s = spindle_body(lam, theta_K, eps, alpha_K, u)
    return {alpha: sympy.atan2(-u * s[0], s[1]), sigma: sympy.atan2(-s[2], sympy.sqrt(s[0] ** 2 + s[1] ** 2))}


@equation(44, "the η' component of -u (ψ̇ × H_ψ) for two vectors of the ξ'ζ' plane, in the triad ξ', η' = ζ' × ξ', ζ'",
          block="M_p")
@symbolic
def roll_gyro_magnitude(psi_dot_xi_p, psi_dot_zeta_p, H_psi_xi_p, H_psi_zeta_p, u) -> "M_psi":
    """The η' component of -u (ψ̇ × H_ψ) from the ξ', ζ' components of ψ̇ and H_ψ.

    (44): the vectors lie in the ξ'ζ' plane; their product's η' component, read off the triad of
    ``roll_axes`` (at θ_K = 0, ε = π/2, α_K = 0, where ξ' = x, ζ' = y, η' = -z: the triad is the same
    for every state)."""
    xi, eta, zeta = roll_axes(0, 0, sympy.pi / 2, 0, 1)
    a = psi_dot_xi_p * xi + psi_dot_zeta_p * zeta
    h = H_psi_xi_p * xi + H_psi_zeta_p * zeta
    return sympy.expand((-u * a.cross(h)).T * eta)[0]


def consistent_wheel_trig(lam=lam, theta_K=theta_K, eps=eps, alpha_K=alpha_K, u=u):
    """{sin α, cos α, sin σ, cos σ} of ``consistent_wheel_angles`` in closed form, to put into an
    expression of α, σ by ``xreplace`` (cheaper to evaluate than the atan2 of the angles)."""
    s = spindle_body(lam, theta_K, eps, alpha_K, u)
    c = sympy.sqrt(s[0] ** 2 + s[1] ** 2)
    return {sympy.sin(alpha): -u * s[0] / c, sympy.cos(alpha): s[1] / c, sympy.sin(sigma): -s[2], sympy.cos(sigma): c}
