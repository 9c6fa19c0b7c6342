"""§4.1: the rotation of a front wheel about its centre of gravity K, and its rotation angles, (37)-(40).

Built from the definitions, never from the printed (37)-(40):

* the points of action (the reading agreed for §4.1): K = E' - Δ_u y_r + r_e z_r (K above E in the
  wheel plane, r_e = r - Δ_v, E' = E + Δ_u y_r + Δ_v z_r of (30)); N acts at E'' = E' + d'' t_W (ahead,
  along the direction of travel t_W), C and R at E''' = E' - d''' t_W (behind: the pneumatic trail),
  S_C at E* = E' - d* t_R (t_R the ground heading α_R); t_W, t_R from ``wheel.road_directions_wheel``.
  So the arm of a force about K is (point - K) = Δ_u y_r - r_e z_r + (d'' t_W, -d''' t_W or -d* t_R).
* the senses.  The left sides of (37)-(39) are the angular accelerations φ̈*_x, φ̈*_y, φ̈*_z about
  stationary axes through K parallel to x_r, y_r, z_r, measured with ONE physical sense on both wheels
  (the right-hand rule about the own axis as a vector in space: φ̇*_y = u ω, φ*_x = -u σ_R of (40), odd
  quantities).  The right side's frames are mirror images (left-handed), and a cross product written
  in coordinates, (r × F)_i = ε_ijk r_j F_k, gives in left-handed coordinates minus the physical
  moment's components.  So the physical moment about the own axis e_i is u (r × F)_i: this is where the
  factor u of the road-force terms comes from.
* the spindle's moment M_Wx(r), M_Wz(r): the print adds u M_Wx(r), u M_Wz(r); so these are the moment's
  components as a cross product in the side's own coordinates gives them (the sense of the other
  coordinate-sense quantities, e.g. the own-frame force components), even under the mirror, and u
  turns them into the physical sense of the left sides.  The spin axis has no spindle moment: the
  bearing turns freely, and friction and brake torques are omitted (text after (40)).
* the gyroscopic moments M_α, M_ψ (§4.2) are physical-sense magnitudes along directions whose own-frame
  direction cosines are λ, μ, ν_Mα(r), λ, μ, ν_Mψ(r): their component about e_i is M λ_i, without u
  (M_α odd like the left sides, the cosines even).  They are inputs here.
"""
from __future__ import annotations

import sympy

from derive.compare import Domain
from derive.equations import APPROXIMATION_VALUE, REMARKS, Approximation
from derive.model import equation, frames, geometry, symbolic
from derive.model.sides import reduce_side, u
from derive.model.wheel import in_wheel_axes, road_directions_wheel, road_forces_wheel
from derive.symbols import sym
from derive.terms import TermTable

FORCES = ("N", "C", "R", "S_C")
AXES = {"x": 0, "y": 1, "z": 2}

d_2, d_3, d_star = sym("d_2"), sym("d_3"), sym("d_star")
Delta_u, r_e = sym("Delta_u"), sym("r_e")
theta_W, alpha_R = sym("theta_W"), sym("alpha_R")
N, C, R, S_C = sym("N"), sym("C_force"), sym("R_force"), sym("S_C")
J_W, J_W_p = sym("J_W"), sym("J_W_p")
M_a, M_psi = sym("M_a"), sym("M_psi")
M_Wx, M_Wz = sym("M_Wx_r"), sym("M_Wz_r")
phi_dd = {"x": sym("phi_star_x_dd"), "y": sym("phi_star_y_dd"), "z": sym("phi_star_z_dd")}
GYRO = {"x": (sym("lambda_Ma_r"), sym("lambda_Mpsi_r")), "y": (sym("mu_Ma_r"), sym("mu_Mpsi_r")),
        "z": (sym("nu_Ma_r"), sym("nu_Mpsi_r"))}
SPINDLE = {"x": M_Wx, "z": M_Wz}  # (38), about the spin axis, has none
INERTIA = {"x": J_W_p, "y": J_W, "z": J_W_p}  # J_W about the symmetry axis y_r, J'_W about a diameter
omega, theta = sym("omega"), sym("theta")


def arms(alpha=frames.alpha, sigma=frames.sigma, psi=frames.psi, phi=frames.phi, theta_W=theta_W,
         alpha_R=alpha_R, d_2=d_2, d_3=d_3, d_star=d_star, Delta_u=Delta_u, r_e=r_e, u=u):
    """{force: point of action - K} in wheel coordinates: E'' for N, E''' for C and R, E* for S_C."""
    t_W, t_R = road_directions_wheel(alpha, sigma, psi, phi, theta_W, alpha_R, u)
    k_to_e = sympy.Matrix([0, Delta_u, -r_e])  # E' - K
    return {"N": k_to_e + d_2 * t_W, "C": k_to_e - d_3 * t_W, "R": k_to_e - d_3 * t_W, "S_C": k_to_e - d_star * t_R}


def road_moments(N=N, C=C, R=R, S_C=S_C, alpha=frames.alpha, sigma=frames.sigma, psi=frames.psi, phi=frames.phi,
                 theta_W=theta_W, alpha_R=alpha_R, d_2=d_2, d_3=d_3, d_star=d_star, Delta_u=Delta_u, r_e=r_e, u=u):
    """{force: its moment about K}, each a column of the physical-sense components about the own axes
    x_r, y_r, z_r: u (arm × F) with the cross product taken in the side's own coordinates."""
    forces = road_forces_wheel(N, C, R, S_C, alpha, sigma, psi, phi, theta_W, alpha_R, u)
    lever = arms(alpha, sigma, psi, phi, theta_W, alpha_R, d_2, d_3, d_star, Delta_u, r_e, u)
    return {k: u * lever[k].cross(forces[k]) for k in FORCES}  # not expanded: smaller, and cheaper to evaluate


def gyro_moment(axis, M_a=M_a, M_psi=M_psi, cosines=None):
    """The gyroscopic moments' component about the own axis ``axis``: M_α times its direction cosine plus
    M_ψ times its (physical-sense magnitudes along their own-frame directions: no u)."""
    c_a, c_psi = cosines or GYRO[axis]
    return M_a * c_a + M_psi * c_psi


def moment_terms(axis):
    """The terms of the rotational equation about ``axis`` ("x", "y", "z"), as the audit compares them:
    the left side (inertia times angular acceleration), each road force's moment, and the spindle's and
    gyroscopic moments (about y, the spin axis: the gyroscopic ones only)."""
    i = AXES[axis]
    road = road_moments()
    terms = {"inertia": INERTIA[axis] * phi_dd[axis]}
    terms.update({k: road[k][i] for k in FORCES})
    rest = gyro_moment(axis)
    terms["spindle_and_gyro" if axis in SPINDLE else "gyro"] = (u * SPINDLE[axis] if axis in SPINDLE else 0) + rest
    return terms


def _road_sum(axis, **inputs):
    i = AXES[axis]
    return sum(m[i] for m in road_moments(**inputs).values())


@equation(37, "about the x_r-parallel axis through K: J'_W φ̈*_x = the physical moments u (arm × F)_x of N at E'', "
          "C and R at E''', S_C at E* (arms from K = E' - Δ_u y_r + r_e z_r) + u M_Wx(r) + the gyro moments",
          block="wheel", forms=lambda: moment_terms("x"), terms=lambda: _moment_table("x"),
          kernel={"note": "in the side's own coordinate sense (u M_W is the physical moment about the own axis); "
                  "J'_W, not the J_W (37) prints (an erratum, or a prime lost in the OCR: undecided)"})
@equation(39, "about the z_r-parallel axis through K: J'_W φ̈*_z = u (Σ arm × F)_z + u M_Wz(r) + the gyro moments",
          block="wheel", forms=lambda: moment_terms("z"), terms=lambda: _moment_table("z"))
@symbolic
def spindle_moments(phi_star_x_dd, phi_star_z_dd, N, C_force, R_force, S_C, alpha, sigma, psi, phi, theta_W,
                    alpha_R, d_2, d_3, d_star, Delta_u, r_e, J_W_p, M_a, lambda_Ma_r, nu_Ma_r, M_psi,
                    lambda_Mpsi_r, nu_Mpsi_r, u) -> "M_Wx_r, M_Wz_r":
    """The wheel spindle's moment on the wheel, x_r and z_r components, from the wheel's angular accelerations.

    (37), (39) solved for M_Wx(r), M_Wz(r): J'_W φ̈*_i = u (Σ arm × F)_i + u M_Wi(r) + M_α λ_i + M_ψ λ_i
    (physical sense about the own axis i; u² = 1).  M_Wx(r), M_Wz(r) are in the side's own coordinate sense
    (as a cross product in its coordinates gives them): even under the mirror."""
    inputs = dict(N=N, C=C_force, R=R_force, S_C=S_C, alpha=alpha, sigma=sigma, psi=psi, phi=phi, theta_W=theta_W,
                  alpha_R=alpha_R, d_2=d_2, d_3=d_3, d_star=d_star, Delta_u=Delta_u, r_e=r_e, u=u)
    out = []
    for axis, acc, cos in (("x", phi_star_x_dd, (lambda_Ma_r, lambda_Mpsi_r)), ("z", phi_star_z_dd, (nu_Ma_r, nu_Mpsi_r))):
        rest = J_W_p * acc - _road_sum(axis, **inputs) - gyro_moment(axis, M_a, M_psi, cos)
        out.append(u * rest)
    return sympy.Matrix(out)


@equation(38, "about the spin axis y_r: J_W φ̈*_y = u (Σ arm × F)_y + the gyro moments; no spindle moment",
          block="wheel", forms=lambda: moment_terms("y"), terms=lambda: _moment_table("y"),
          kernel={"note": "physical sense about the own spin axis y_r: = u ω̇"})
@symbolic
def wheel_spin_acceleration(N, C_force, R_force, S_C, alpha, sigma, psi, phi, theta_W, alpha_R, d_2, d_3, d_star,
                            Delta_u, r_e, J_W, M_a, mu_Ma_r, M_psi, mu_Mpsi_r, u) -> "phi_star_y_dd":
    """The wheel's angular acceleration φ̈*_y about its spin axis (= u ω̇: ω̇ > 0 speeds up forward rolling).

    (38): J_W φ̈*_y = u (Σ arm × F)_y + M_α μ_Mα(r) + M_ψ μ_Mψ(r); no spindle moment (the bearing turns
    freely; friction and brake torques omitted, text after (40)); (43), (48) give μ = 0."""
    inputs = dict(N=N, C=C_force, R=R_force, S_C=S_C, alpha=alpha, sigma=sigma, psi=psi, phi=phi, theta_W=theta_W,
                  alpha_R=alpha_R, d_2=d_2, d_3=d_3, d_star=d_star, Delta_u=Delta_u, r_e=r_e, u=u)
    return (_road_sum("y", **inputs) + gyro_moment("y", M_a, M_psi, (mu_Ma_r, mu_Mpsi_r))) / J_W


# --- (40): the rotation angles ------------------------------------------------------------------


def camber_rotation(alpha=frames.alpha, sigma=frames.sigma, psi=frames.psi, phi=frames.phi, u=u):
    """φ*_x: the physical rotation about the (forward) x_r axis that tilts the spindle out of the road
    plane: in own coordinates a rotation by a about x_r lifts y_r by sin a above the road plane, so
    a = asin(y_r · z_R) ((7)'s entry (2, 3)), and the physical angle is u a.  (A left wheel leaning its top
    outward, to the left, is a negative rotation about the forward axis.)"""
    n = frames.wheel_from_road(alpha, sigma, psi, phi, u)[1, :]  # y_r in road coordinates
    return reduce_side(u * sympy.atan2(n[2], sympy.sqrt(n[0] ** 2 + n[1] ** 2)))  # u asin(n_z), accurate near ±90°


def spin_rate(omega=omega, r_e=r_e, u=u):
    """φ̇*_y from rolling: K moves forward at ω r_e relative to the contact, v = Ω × (K - E') physically,
    which in own coordinates is u (Ω × r) (the cross product's factor u, as for the moments), with
    Ω = φ̇*_y y_r and K - E' = r_e z_r: solved for φ̇*_y."""
    rate = sympy.Symbol("rate")
    v = u * sympy.Matrix([0, rate, 0]).cross(sympy.Matrix([0, 0, r_e]))
    return reduce_side(sympy.expand(sympy.solve(sympy.Eq(v[0], omega * r_e), rate)[0] * u**2))


def heading_rotation(alpha=frames.alpha, sigma=frames.sigma, psi=frames.psi, phi=frames.phi, theta=theta, u=u,
                     exact: bool = True):
    """φ*_z: the physical rotation about z_r, in the plane normal to z_r, from the line of that plane
    that lies in the stationary vertical plane X_S Z_S to x_r; the stationary frame S is the road frame
    turned back by the body's yaw θ (left positive) about the road normal.  That line is d = Y_S × z_r,
    and the own-frame angle from d to x_r is atan2(x_r · Y_S, y_r · Y_S); the physical one u times it.

    This is the angle of the rotation sequence 'camber first about the stationary X_S, then about the
    tilted z_r': with no roll or pitch it is tan φ*_z = tan(α + θ) / cos σ exactly (the print's (40)).
    ``exact=False`` drops the body's roll and pitch, as the print does."""
    if not exact:
        psi, phi = 0, 0
    y_s = in_wheel_axes(sympy.Matrix([u * sympy.sin(theta), sympy.cos(theta), 0]), alpha, sigma, psi, phi, u)
    return reduce_side(u * sympy.atan2(y_s[0], y_s[1]))


@equation(40, "the rotations about stationary axes ∥ x_r, y_r, z_r in the physical sense: the spindle's tilt out of "
          "the road plane, rolling without slip, and the heading about z_r from the stationary vertical plane",
          block="wheel", forms=lambda: {"phi_star_x": camber_rotation(), "phi_star_y_dot": spin_rate(),
                                        "phi_star_z": heading_rotation()},
          given=lambda: {sym("sigma_R"): (geometry.ground_camber(), "(9): σ_R, the ground camber")},
          approximations=lambda: {"phi_star_z": Approximation(
              heading_rotation(exact=False),
              "the body's roll ψ and pitch φ (the print measures steer α and camber σ against the body, which is "
              "the road only with no roll or pitch)",
              stated=False, text="the text after (39) (line 576) defines φ*_z as the rotation about a stationary "
              "axis parallel to z_r and prints it in α, θ, σ alone: it does not say that roll and pitch are left out",
              remarks=REMARKS,
              reading="the exact φ*_z is the project's reading of the text's definition, line 576: "
              "'車輪重心を通りそれぞれ x, y, z 座標軸に平行な静止座標軸まわりの回転角' (the rotation angles about the "
              "stationary axes through the wheel's centre of gravity parallel to the x, y, z axes), read as the "
              "axes parallel to x_r, y_r, z_r (the subscripts (x) of φ*_{x(x)} ... are the OCR's (r), as in (37)-"
              "(39)), and φ*_z as the heading of x_r about z_r from the stationary vertical plane (the road frame "
              "turned back by the yaw θ).  It is the reading under which the printed form is exact at zero roll and "
              "pitch; the sizes below hold against it, not against the text itself")},
          # the printed tan⁻¹ holds while the heading α + θ is within ±90°
          sample={sym("theta"): Domain(-0.8, 0.8)},
          kernel={"note": "physical sense, odd; φ*_z exact with roll and pitch (the print's tan⁻¹{tan(α + θ)/cos σ} "
                  "neglects them), as atan2: valid past ±90°", "any_angle": False})
@symbolic
def wheel_rotation_angles(alpha, sigma, psi, phi, theta, u) -> "phi_star_x, phi_star_z":
    """The wheel's rotation angles φ*_x (camber, = -u σ_R) and φ*_z (heading) about stationary axes ∥ x_r, z_r.

    (40), physical sense (right-hand about the own axis in space, odd): φ*_x = -u σ_R; φ*_z the rotation
    about z_r from the stationary vertical plane through the reference heading (the road frame turned
    back by the yaw θ), exact with roll and pitch (the print's tan⁻¹{tan(α + θ)/cos σ} neglects them)."""
    return sympy.Matrix([camber_rotation(alpha, sigma, psi, phi, u), heading_rotation(alpha, sigma, psi, phi, theta, u)])


# --- the terms of (37)-(39), for the audit's term-by-term table ------------------------------------

POINTS_OF_ACTION = {"N": "E''", "C": "E'''", "R": "E'''", "S_C": "E^*"}


def moment_structure():
    """{force: (its point of action, the arm from K to it, its direction)} in wheel coordinates: the force is its
    magnitude (N, C, R, S_C) times the direction (a unit vector), and its moment about the own axis i is
    u F (arm × direction)_i, the terms ``moment_terms`` compares."""
    lever = arms()
    unit = road_forces_wheel(1, 1, 1, 1)
    return {k: (POINTS_OF_ACTION[k], lever[k], unit[k]) for k in FORCES}


def _moment_table(axis):
    """(37)-(39) term by term: each road force's point of action, arm from K and direction, wheel axes."""
    return TermTable("products", "x_r y_r z_r", "K", "xyz".index(axis), True, moment_structure())
