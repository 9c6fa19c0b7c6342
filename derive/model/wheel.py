"""§4.1: the road's forces on a front wheel, the tyre's deformation, the points of action and Newton's law for the wheel, (23)-(36).

Each force is a vector stated in road axes (x_R forward, y_R outward, z_R the road normal, up; the
right side's road frame is the mirror image of the left's, DESIGN §3) and carried into the wheel
frame by (7), (m_r)(m_R)^T.  Nothing here is copied from a printed formula.

Senses, from the text and Figs. 15, 16:

* N, the road reaction, along +z_R (it pushes the wheel up);
* C, the cornering force, in the road plane normal to the contact centre's direction of travel θ_W,
  positive to the vehicle's LEFT on both wheels (C is odd, like θ_W);
* R, the road resistance, against the direction of travel (positive R retards the wheel);
* S_C, the camber thrust, in the road plane normal to the wheel's ground heading α_R, positive to
  the vehicle's left on both wheels.

A direction left-positive in the physical sense is, in a side's own road axes, (cos θ, u sin θ, 0)
(the own-frame angle is u times the physical one, as for α in §2): for the right wheel, whose y_R
points to the right, a left-positive angle turns towards -y_R.
"""
from __future__ import annotations

import sympy

from derive.compare import Domain
from derive.model import Point, at, equation, frames, symbolic
from derive.model.sides import reduce_side, u
from derive.symbols import ANY_ANGLE, BY_NAME, sym

theta_W, alpha_R = sym("theta_W"), sym("alpha_R")
N, C, R, S_C = sym("N"), sym("C_force"), sym("R_force"), sym("S_C")
Delta_u, Delta_v = sym("Delta_u"), sym("Delta_v")
# The angles the vectors of (23)-(36) are made of: rotations (7) and road-plane headings alone.
ROTATION_ANGLES = (frames.alpha, frames.sigma, frames.psi, frames.phi, theta_W, alpha_R)
_ANY_ANGLE = Domain(*ANY_ANGLE)
_ANY_ROTATION = dict.fromkeys(ROTATION_ANGLES, _ANY_ANGLE)
_SPINDLE_BALANCE = ("(W_W/g)(a* + V_F²/ρ n_W) = N + C + R + S_C + the spindle's force, in wheel axes, n_W to the "
                    "vehicle's left of θ_W, ρ > 0 for a left turn: ")


def _xyz(vector) -> dict:
    """A point's or a force's forms by its components x, y, z."""
    return dict(zip("xyz", vector))


def _spindle_sample(name) -> dict:
    """(34)-(36): the angles at any angle, the relation's unknown ``name`` over its physical domain."""
    return {**_ANY_ROTATION, sym(name): Domain(*BY_NAME[name].domain)}


def heading(angle, u=u) -> sympy.Matrix:
    """The road-plane unit vector at the left-positive ``angle`` from x_R, in the side's own road axes."""
    return sympy.Matrix([sympy.cos(angle), u * sympy.sin(angle), 0])


def to_the_left(angle, u=u) -> sympy.Matrix:
    """The road-plane unit vector a quarter turn to the vehicle's left of ``heading(angle)``."""
    return sympy.Matrix([-sympy.sin(angle), u * sympy.cos(angle), 0])


def road_forces_in_road_axes(N=N, C=C, R=R, S_C=S_C, theta_W=theta_W, alpha_R=alpha_R, u=u):
    """{name: road-axes vector} of the four road forces, as the text and Figs. 15, 16 state them."""
    return {"N": sympy.Matrix([0, 0, N]), "C": C * to_the_left(theta_W, u), "R": -R * heading(theta_W, u),
            "S_C": S_C * to_the_left(alpha_R, u)}


def in_wheel_axes(v, alpha=frames.alpha, sigma=frames.sigma, psi=frames.psi, phi=frames.phi, u=u):
    """A road-axes vector in the wheel frame x_r y_r z_r: (7) applied to it.

    Left as the product of (7)'s entries and the vector's components (u² = 1 applied, nothing expanded):
    the kernels then compute each entry of (7) once and each component as three products, the operation
    count the structure implies."""
    m = frames.wheel_from_road(alpha, sigma, psi, phi, u)
    return sympy.Matrix([sum((m[i, j] * v[j] for j in range(3)), sympy.S.Zero) for i in range(3)]).applyfunc(reduce_side)


def road_forces_wheel(N=N, C=C, R=R, S_C=S_C, alpha=frames.alpha, sigma=frames.sigma, psi=frames.psi,
                      phi=frames.phi, theta_W=theta_W, alpha_R=alpha_R, u=u):
    """{name: wheel-frame vector} of N, C, R, S_C."""
    road = road_forces_in_road_axes(N, C, R, S_C, theta_W, alpha_R, u)
    return {k: in_wheel_axes(v, alpha, sigma, psi, phi, u) for k, v in road.items()}


def road_directions_wheel(alpha=frames.alpha, sigma=frames.sigma, psi=frames.psi, phi=frames.phi,
                          theta_W=theta_W, alpha_R=alpha_R, u=u):
    """The road-plane unit vectors along which the points of action lie, in the wheel frame: the
    direction of travel t_W (heading θ_W) and the wheel's ground heading t_R (α_R)."""
    return (in_wheel_axes(heading(theta_W, u), alpha, sigma, psi, phi, u),
            in_wheel_axes(heading(alpha_R, u), alpha, sigma, psi, phi, u))


# (23)-(26): one row of road_forces_wheel_frame each, by its three components.  The forces, points and directions
# of (23)-(36) are made of rotations alone, so their angles are compared past ±90° (a misread angle shows at its
# full size there).
@equation(23, "N along the road normal z_R, (0, 0, N) in road axes, carried into the wheel frame by (7)",
          block="tyre_forces", forms=lambda: _xyz(road_forces_wheel_frame()[0, :]), sample=_ANY_ROTATION,
          kernel={"any_angle": True, "note": "rows N, C, R, S_C; C and S_C positive to the vehicle's left on both "
                  "wheels, R against the travel"})
@equation(24, "C to the vehicle's left of the travel θ_W in the road plane, carried by (7)", block="tyre_forces",
          forms=lambda: _xyz(road_forces_wheel_frame()[1, :]), sample=_ANY_ROTATION)
@equation(25, "R against the travel θ_W in the road plane, carried by (7)", block="tyre_forces",
          forms=lambda: _xyz(road_forces_wheel_frame()[2, :]), sample=_ANY_ROTATION)
@equation(26, "S_C to the vehicle's left of the ground heading α_R in the road plane, carried by (7)",
          block="tyre_forces", forms=lambda: _xyz(road_forces_wheel_frame()[3, :]), sample=_ANY_ROTATION)
@symbolic
def road_forces_wheel_frame(N, C_force, R_force, S_C, alpha, sigma, psi, phi, theta_W, alpha_R, u) -> (
        "N_x_r, N_y_r, N_z_r, C_x_r, C_y_r, C_z_r, R_x_r, R_y_r, R_z_r, S_C_x_r, S_C_y_r, S_C_z_r"):
    """The road forces N, C, R, S_C in the wheel frame, one row each.

    (23)-(26): N along the road normal, C and S_C in the road plane to the left of the direction of
    travel θ_W and of the ground heading α_R, R against the travel, each carried by (7)."""
    f = road_forces_wheel(N, C_force, R_force, S_C, alpha, sigma, psi, phi, theta_W, alpha_R, u)
    return sympy.Matrix([list(f[k]) for k in ("N", "C", "R", "S_C")])


# --- (27)-(30): the tyre's deformation, the effective radius and the deformed contact centre ---------

k_Tu, k_Tv = sym("k_Tu"), sym("k_Tv")
r, r_e = sym("r"), sym("r_e")
d_2, d_3, d_star = sym("d_2"), sym("d_3"), sym("d_star")
W_W, g, rho, V_F = sym("W_W"), sym("g"), sym("rho"), sym("V_F")
X_r, Y_r, Z_r = sym("X_r"), sym("Y_r"), sym("Z_r")


def total_road_force(N=N, C=C, R=R, S_C=S_C, alpha=frames.alpha, sigma=frames.sigma, psi=frames.psi,
                     phi=frames.phi, theta_W=theta_W, alpha_R=alpha_R, u=u) -> sympy.Matrix:
    """N + C + R + S_C in the wheel frame: the road's whole force on the tyre."""
    f = road_forces_wheel(N, C, R, S_C, alpha, sigma, psi, phi, theta_W, alpha_R, u)
    return f["N"] + f["C"] + f["R"] + f["S_C"]


@equation(27, "the y_r components of N, C, R, S_C (7) summed, over the lateral stiffness", block="T",
          forms=lambda: {"value": tyre_deflection()[0]}, quantity="Delta_u", sample=_ANY_ROTATION,
          # sampled on the physical domain only: a force sum over a stiffness, meaningless for a stiffness near zero
          kernel={"note": "Δ_u along +y_r (outward), Δ_v along +z_r (up: the tyre compressed)"})
@equation(28, "the z_r components of N, C, R, S_C (7) summed, over the vertical stiffness", block="T",
          forms=lambda: {"value": tyre_deflection()[1]}, quantity="Delta_v", sample=_ANY_ROTATION)
@symbolic
def tyre_deflection(N, C_force, R_force, S_C, alpha, sigma, psi, phi, theta_W, alpha_R, k_Tu, k_Tv, u) -> (
        "Delta_u, Delta_v"):
    """The tyre's lateral and vertical deformations Δ_u, Δ_v: the road forces' y_r and z_r sums over the stiffnesses.

    (27), (28): the tyre is a spring between the rim and the contact patch, k_Tu along the spindle
    y_r, k_Tv along z_r; the road's force on the patch moves it along the force relative to the rim,
    so Δ_u > 0 is outward (along +y_r) and Δ_v > 0 is up (the tyre compressed by N)."""
    f = total_road_force(N, C_force, R_force, S_C, alpha, sigma, psi, phi, theta_W, alpha_R, u)
    return sympy.Matrix([f[1] / k_Tu, f[2] / k_Tv])


@equation(29, "the unloaded radius less the vertical deformation", block="R_c", definition=True, kernel=True)
@symbolic
def effective_radius(r, Delta_v) -> "r_e":
    """The wheel's effective (rolling) radius r_e = r - Δ_v.

    (29): the unloaded radius less the vertical deformation of the tyre."""
    return r - Delta_v


@equation(30, "E moved by Δ_u along y_r and Δ_v along z_r, the rows of (4)", block="E1",
          forms=lambda: _xyz(deflected_contact_centre()), sample=dict.fromkeys(ROTATION_ANGLES[:2], _ANY_ANGLE),
          kernel={"any_angle": True})
@symbolic
def deflected_contact_centre(e: Point, Delta_u, Delta_v, alpha, sigma, u) -> "e_p":
    """The contact centre E' of the deformed tyre: E moved by Δ_u along y_r and Δ_v along z_r.

    (30): E' = E + Δ_u ŷ_r + Δ_v ẑ_r, with ŷ_r, ẑ_r the wheel frame's axes in xyz, the second and
    third rows of (4)."""
    m = frames.wheel_frame(alpha, sigma, u)
    return (e + Delta_u * m[1, :].T + Delta_v * m[2, :].T).applyfunc(sympy.expand)


# --- (31)-(33): the points of action E'', E''', E* -------------------------------------------------

@equation(31, "E' plus d'' along the travel t_W (θ_W in the road plane, carried by (7))", block="E2",
          forms=lambda: _xyz(force_application_points()[0, :]), sample=_ANY_ROTATION,
          kernel={"any_angle": True, "note": "in the wheel frame x_r y_r z_r; E'' ahead of E' along the travel, E''' "
                  "and E* behind"})
@equation(32, "E' minus d''' along the travel t_W", block="E2",
          forms=lambda: _xyz(force_application_points()[1, :]), sample=_ANY_ROTATION)
@equation(33, "E' minus d* along the ground heading t_R (α_R in the road plane, carried by (7))", block="E2",
          forms=lambda: _xyz(force_application_points()[2, :]), sample=_ANY_ROTATION)
@symbolic
def force_application_points(e_p_r: Point, d_2, d_3, d_star, alpha, sigma, psi, phi, theta_W, alpha_R, u) -> (
        "x_e2_r, y_e2_r, z_e2_r, x_e3_r, y_e3_r, z_e3_r, x_estar_r, y_estar_r, z_estar_r"):
    """The points of action E'' (of N), E''' (of C and R) and E* (of S_C) in the wheel frame, one row each.

    (31)-(33): from the contact centre E' along the road: E'' = E' + d'' t_W ahead along the
    direction of travel θ_W, E''' = E' - d''' t_W behind it (the pneumatic trail), E* = E' - d* t_R
    behind along the wheel's ground heading α_R; t_W, t_R road-plane unit vectors carried by (7)."""
    t_W, t_R = road_directions_wheel(alpha, sigma, psi, phi, theta_W, alpha_R, u)
    rows = (e_p_r + d_2 * t_W, e_p_r - d_3 * t_W, e_p_r - d_star * t_R)
    return sympy.Matrix([list(p.applyfunc(sympy.expand)) for p in rows])


# --- (34)-(36): Newton's law for the wheel's centre of gravity ---------------------------------------

def centripetal_direction(alpha=frames.alpha, sigma=frames.sigma, psi=frames.psi, phi=frames.phi, theta_W=theta_W,
                          u=u) -> sympy.Matrix:
    """n_W: the road-plane unit vector a quarter turn to the vehicle's left of the travel θ_W, in the
    wheel frame.  With ρ > 0 for a left turn (ρ odd), V_F²/ρ n_W is the centripetal acceleration on
    both sides: towards the turn's centre, on the left of a left turn, on the right of a right one."""
    return in_wheel_axes(to_the_left(theta_W, u), alpha, sigma, psi, phi, u)


def wheel_inertia_force(W_W=W_W, g=g, x_k_r_dd=sym("x_k_r_dd"), y_k_r_dd=sym("y_k_r_dd"), z_k_r_dd=sym("z_k_r_dd"),
                        V_F=V_F, rho=rho, alpha=frames.alpha, sigma=frames.sigma, psi=frames.psi, phi=frames.phi,
                        theta_W=theta_W, u=u) -> sympy.Matrix:
    """(W_W/g)(a* + V_F²/ρ n_W): the wheel's mass times its acceleration, gravity's components included
    in a* (the text after (36): a* = a - g⃗, so at rest a* = +g along the road normal)."""
    a = sympy.Matrix([x_k_r_dd, y_k_r_dd, z_k_r_dd])
    return (W_W / g * (a + V_F**2 / rho * centripetal_direction(alpha, sigma, psi, phi, theta_W, u))).applyfunc(
        sympy.expand)


# (34)-(36): each printed relation holds on the derived spindle force.  The relation's unknown is substituted; its
# domain is where the cross-check of the right-hand side (derive/checks/wheel.py) samples it.
@equation(34, _SPINDLE_BALANCE + "the x_r component", block="wheel",
          forms=lambda: {"relation": {sym("X_r"): spindle_force()[0]}}, sample=_spindle_sample("X_r"),
          kernel={"any_angle": True, "note": "ρ signed, positive for a left turn; a* includes gravity's components "
                  "(+g along the road normal at rest)"})
@equation(35, _SPINDLE_BALANCE + "the y_r component", block="wheel",
          forms=lambda: {"relation": {sym("Y_r"): spindle_force()[1]}}, sample=_spindle_sample("Y_r"))
@equation(36, _SPINDLE_BALANCE + "the z_r component", block="wheel",
          forms=lambda: {"relation": {sym("Z_r"): spindle_force()[2]}}, sample=_spindle_sample("Z_r"))
@symbolic
def spindle_force(W_W, g, x_k_r_dd, y_k_r_dd, z_k_r_dd, V_F, rho, N, C_force, R_force, S_C, alpha, sigma, psi, phi,
                  theta_W, alpha_R, u) -> "X_r, Y_r, Z_r":
    """The spindle's force (X_r, Y_r, Z_r) on the wheel centre, from Newton's law for the wheel in wheel axes.

    (34)-(36): (W_W/g)(a* + (V_F²/ρ) n_W) = N + C + R + S_C + (X_r, Y_r, Z_r), a* the centre of
    gravity's acceleration with gravity's components included, n_W the road-plane unit vector to the
    left of the travel θ_W, ρ the turning radius, positive for a left turn."""
    inertia = wheel_inertia_force(W_W, g, x_k_r_dd, y_k_r_dd, z_k_r_dd, V_F, rho, alpha, sigma, psi, phi, theta_W, u)
    return inertia - total_road_force(N, C_force, R_force, S_C, alpha, sigma, psi, phi, theta_W, alpha_R, u)
