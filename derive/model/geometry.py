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
