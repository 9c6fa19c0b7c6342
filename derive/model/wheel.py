"""§4.1: the road's forces on a front wheel, the tyre's deformation and the points of action, (23)-(33).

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

from derive.model import Point, at, frames, symbolic
from derive.model.sides import reduce_side, u
from derive.symbols import sym

theta_W, alpha_R = sym("theta_W"), sym("alpha_R")
N, C, R, S_C = sym("N"), sym("C_force"), sym("R_force"), sym("S_C")
Delta_u, Delta_v = sym("Delta_u"), sym("Delta_v")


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
    """A road-axes vector in the wheel frame x_r y_r z_r: (7) applied to it."""
    return (frames.wheel_from_road(alpha, sigma, psi, phi, u) * v).applyfunc(lambda e: reduce_side(sympy.expand(e)))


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


@symbolic
def road_forces_wheel_frame(N, C_force, R_force, S_C, alpha, sigma, psi, phi, theta_W, alpha_R, u) -> (
        "N_x_r, N_y_r, N_z_r, C_x_r, C_y_r, C_z_r, R_x_r, R_y_r, R_z_r, S_C_x_r, S_C_y_r, S_C_z_r"):
    """The road forces N, C, R, S_C in the wheel frame, one row each.

    (23)-(26): N along the road normal, C and S_C in the road plane to the left of the direction of
    travel θ_W and of the ground heading α_R, R against the travel, each carried by (7)."""
    f = road_forces_wheel(N, C_force, R_force, S_C, alpha, sigma, psi, phi, theta_W, alpha_R, u)
    return sympy.Matrix([list(f[k]) for k in ("N", "C", "R", "S_C")])
