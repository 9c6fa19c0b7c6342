"""The baseline of `make bench`'s closure row: the corner solved state by state with
``scipy.optimize.fsolve``, as open-source suspension tools do it, on the same three constraints.

Written independently of frontwheel's closure (hardpoints rotated about the arms' axes, the upright
moved as a rigid body: the rotation taking the design kingpin to the current one, then a turn about
it), so agreeing solutions are also a cross-check of the generated kernels.
"""
from __future__ import annotations

import numpy as np


def _rot(axis, angle):
    """Rotation matrix by ``angle`` about the unit ``axis`` (Rodrigues)."""
    k = np.asarray(axis) / np.linalg.norm(axis)
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * kx + (1 - np.cos(angle)) * kx @ kx


def _align(a, b):
    """The smallest rotation taking the unit vector a to the unit vector b."""
    v, c = np.cross(a, b), a @ b
    vx = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return np.eye(3) + vx + vx @ vx / (1 + c)


class Corner:
    """One corner from its hardpoints (a frontwheel.geometry.DoubleWishbone, left side)."""

    def __init__(self, g):
        self.g = g
        self.lf, self.lb, self.a0 = g.lower_front, g.lower_back, g.lower_ball
        self.uf, self.ub, self.b0 = g.upper_front, g.upper_back, g.upper_ball
        self.h0, self.i0, self.k0 = g.tierod_outer, g.tierod_inner, g.wheel_centre
        self.l_B = np.linalg.norm(self.b0 - self.a0)
        self.l_I = np.linalg.norm(self.h0 - self.i0)
        self.kp0 = (self.b0 - self.a0) / self.l_B

    def points(self, x):
        t1, t2, chi = x
        a = self.lb + _rot(self.lf - self.lb, t1) @ (self.a0 - self.lb)
        b = self.ub + _rot(self.uf - self.ub, t2) @ (self.b0 - self.ub)
        kp = (b - a) / np.linalg.norm(b - a)
        r = _rot(kp, chi) @ _align(self.kp0, kp)
        return a, b, a + r @ (self.h0 - self.a0), a + r @ (self.k0 - self.a0)

    def residual(self, x, travel, rack):
        a, b, h, k = self.points(x)
        i = self.i0 + np.array([0.0, rack, 0.0])
        return [k[2] - self.k0[2] - travel, np.linalg.norm(b - a) - self.l_B, np.linalg.norm(h - i) - self.l_I]


def solve_each(g, travel, rack, xtol=1e-10):
    """fsolve per state, each from the design pose; returns the wheel centres and the tie-rod ends.
    xtol=1e-10 is the loosest that meets the closure's 1e-12 m on every constraint (measured: with
    fsolve's default 1.5e-8 the worst residual was 2.7e-11 m)."""
    from scipy.optimize import fsolve

    c = Corner(g)
    ks, hs, worst = [], [], 0.0
    for t, r in zip(np.ravel(travel), np.ravel(rack)):
        x = fsolve(c.residual, np.zeros(3), args=(t, r), xtol=xtol)
        worst = max(worst, float(np.abs(c.residual(x, t, r)).max()))
        _, _, h, k = c.points(x)
        ks.append(k)
        hs.append(h)
    return np.array(ks), np.array(hs), worst
