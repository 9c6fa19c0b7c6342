"""The paper's description of a corner's design pose (§2, §3): O, θ_L, φ_L, l_L, θ_oa, C, θ_U, φ_U, l_U, θ_bc,
λ, γ, θ_K, the kingpin A-B, ε and α_K of the spindle, l_J, l_K (and the spindle's offset from the kingpin, which
the paper takes as 0), the knuckle arm l_G, l_GH, φ_kh, the tie rod l_I, the spring l_P, l_S, p_L, and every
point in the side's xyz frame.  :func:`describe` computes it from the hardpoints; a
:class:`frontwheel.model.Corner` holds it, computed once, and its arrays are read-only."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

import frontwheel as fw
from frontwheel.hardpoints import DoubleWishbone

__all__ = ["PaperGeometry", "describe"]

@dataclass(frozen=True)
class PaperGeometry:
    """The design pose in the paper's terms, in the xyz frame of a side (origin O, x forward,
    y outward, z up; the same numbers for both sides).  Angles in radians, lengths in metres."""

    origin: np.ndarray  # O in the suspension frame: the foot of A on the lower arm's axis
    theta_L: float
    phi_L: float  # lower arm's axis: azimuth from x towards y, elevation (frame (2))
    l_L: float  # |OA|
    theta_oa: float  # (16)
    c: np.ndarray  # C, the foot of B on the upper arm's axis
    theta_U: float
    phi_U: float
    l_U: float  # |CB|
    theta_bc: float  # (17)
    lam: float  # kingpin inclination λ (front view, top inward positive)
    gamma: float  # caster γ (side view, top rearward positive)
    theta_K: float  # (5)
    l_B: float  # kingpin length |AB|
    eps: float  # angle between the spindle and the kingpin's downward direction
    alpha_K: float  # kingpin rotation angle of the design pose ((10): the spindle's turn about the kingpin)
    l_J: float  # AJ: J, the point of the kingpin nearest the spindle's axis
    l_K: float  # JK: from J to the wheel centre, along the spindle
    spindle_offset: float  # d_JK: the spindle axis's offset from the kingpin, signed along the upright frame's x
    # (forward of the kingpin positive for a wheel straight ahead; the paper takes 0)
    l_G: float  # AG: G, the foot of H on the kingpin
    l_GH: float  # the knuckle arm GH
    phi_kh: float  # angle from JK to GH about the kingpin, both projected on x_K y_K
    l_I: float  # tie rod |HI|
    l_P: float  # |OP|, O to the spring seat (22)
    l_S: float  # spring length |PQ| (20)
    p_L: np.ndarray  # the spring seat P in the lower arm's frame (2): fixed in the arm, P = (m_L)^T p_L
    points: dict  # name -> point in xyz: a, b, c, h, i, p, q, k (wheel centre), j, g, e (contact centre)

    def __post_init__(self):
        """Read-only: its arrays and its points (a corner's description never changes)."""
        for name in ("origin", "c", "p_L"):
            getattr(self, name).setflags(write=False)
        for p in self.points.values():
            p.setflags(write=False)
        object.__setattr__(self, "points", _Points(self.points))


class _Points(dict):
    """A dict that cannot be changed (and pickles as a dict does)."""

    def _read_only(self, *args, **kwargs):
        raise TypeError("a PaperGeometry's points are read-only")

    __setitem__ = __delitem__ = __ior__ = clear = pop = popitem = setdefault = update = _read_only

    def __reduce__(self):
        return type(self), (dict(self),)


def unit(v):
    """v over its length, along the last axis (a vector, or an array of vectors)."""
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _axis_angles(front, back):
    d = unit(front - back)
    return math.atan2(d[1], d[0]), math.atan2(d[2], math.hypot(d[0], d[1]))


def _foot(p, a, b):
    d = unit(a - b)
    return b + d * (d @ (p - b))


def describe(g: DoubleWishbone) -> PaperGeometry:
    """The paper's description of the design pose (§2, §3), computed with the kernels of (5), (6),
    (10), (16), (17) where the paper defines the quantity."""
    o = _foot(g.lower_ball, g.lower_front, g.lower_back)
    P = {k: getattr(g, n) - o for k, n in (("a", "lower_ball"), ("b", "upper_ball"), ("h", "tierod_outer"),
                                           ("i", "tierod_inner"), ("p", "spring_arm"), ("q", "spring_body"),
                                           ("k", "wheel_centre"))}
    theta_L, phi_L = _axis_angles(g.lower_front, g.lower_back)
    theta_U, phi_U = _axis_angles(g.upper_front, g.upper_back)
    c = _foot(g.upper_ball, g.upper_front, g.upper_back) - o
    l_L, l_U = float(np.linalg.norm(P["a"])), float(np.linalg.norm(P["b"] - c))
    a, b = P["a"], P["b"]
    kp = unit(b - a)
    lam, gamma = math.atan2(-kp[1], kp[2]), math.atan2(-kp[0], kp[2])
    theta_K = float(fw.kingpin_theta_K(gamma, lam))
    m_K = fw.kingpin_frame(lam, theta_K)
    s = g.spindle_axis
    s_K = m_K @ s
    eps = math.acos(max(-1.0, min(1.0, -s_K[2])))
    alpha_K = math.atan2(-s_K[0], s_K[1])  # (10) with u = +1: the own-frame angle is the left wheel's
    # J: the point of the kingpin line nearest the spindle's axis through K
    w = a - P["k"]
    bb, dd, ee = kp @ s, kp @ w, s @ w
    t = (bb * ee - dd) / (1 - bb * bb)  # parameter along the kingpin from A
    j = a + t * kp
    # the wheel centre in the upright frame (the kingpin frame turned by α_K) is (d_JK, l_K sin ε,
    # l_J - l_K cos ε): d_JK, signed along that frame's x, is the spindle's offset from the kingpin
    upright = np.array([[math.cos(alpha_K), math.sin(alpha_K), 0.0], [-math.sin(alpha_K), math.cos(alpha_K), 0.0],
                        [0.0, 0.0, 1.0]]) @ m_K
    g_pt = a + kp * (kp @ (P["h"] - a))
    gh_K = m_K @ (P["h"] - g_pt)
    phi_kh = math.atan2(-gh_K[0], gh_K[1]) - alpha_K  # from the spindle JK's projection, as (10) turns it
    phi_kh = math.atan2(math.sin(phi_kh), math.cos(phi_kh))
    down = unit(np.array([0.0, 0.0, -1.0]) + s * s[2])  # in the wheel plane, towards the road
    e = P["k"] + g.wheel_radius * down
    pts = dict(P, c=c, j=j, g=g_pt, e=e)
    theta_oa = float(fw.lower_arm_angle(*a, theta_L, phi_L, l_L))
    return PaperGeometry(
        origin=o, theta_L=theta_L, phi_L=phi_L, l_L=l_L,
        theta_oa=theta_oa, c=c, theta_U=theta_U, phi_U=phi_U, l_U=l_U,
        theta_bc=float(fw.upper_arm_angle(*b, *c, theta_U, phi_U, l_U)),
        lam=lam, gamma=gamma, theta_K=theta_K, l_B=float(np.linalg.norm(b - a)), eps=eps, alpha_K=alpha_K,
        l_J=float(t), l_K=float(s @ (P["k"] - j)), spindle_offset=float((upright @ (P["k"] - a))[0]),
        l_G=float(kp @ (P["h"] - a)), l_GH=float(np.linalg.norm(P["h"] - g_pt)), phi_kh=phi_kh,
        l_I=float(np.linalg.norm(P["h"] - P["i"])), l_P=float(np.linalg.norm(P["p"])),
        l_S=float(fw.spring_length(P["p"], P["q"])), p_L=fw.lower_arm_frame(theta_L, phi_L, theta_oa) @ P["p"],
        points=pts)
