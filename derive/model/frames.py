"""Section 2: the six coordinate frames and equations (1)-(7), from the text.

Every frame is a sequence of elementary rotations of the body frame xyz,
exactly as §2 describes it: the axis, the angle and its direction for the
left and for the right wheel.  Nothing here is copied from a printed matrix.

Convention (DESIGN §3): each side's body frame has x forward, y outward,
z up; the right side's frame is the mirror image of the left's, so it is
left-handed in the vehicle.  A frame matrix maps body coordinates to the
frame's coordinates, (x_F, y_F, z_F)^T = (m_F) (x, y, z)^T, so its rows are
the frame's unit vectors in body coordinates.

Directions of rotation.  The text states each rotation's sense per side
("positive for the left wheel, negative for the right").  We read that sense
physically, by the right-hand rule about the frame axis as a vector in
space.  In the right side's mirrored (left-handed) coordinates a physical
rotation by x about an own axis has the coordinate matrix of a rotation by
-x; so the own-frame angle is u times the physical one.  Hence:

* a rotation stated with opposite senses for the two wheels (camber σ,
  pitch φ, kingpin inclination λ, θ_K, every arm angle) has the *same*
  own-frame angle on both sides: no u;
* a rotation stated with the same sense for both wheels (steer α, roll ψ)
  has own-frame angle u times the angle: it carries u.

This reading is a derivation, not an assumption taken from the printed
matrices: the audit then compares it with what is printed.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy

from derive.compare import Domain
from derive.model import at, equation, symbolic
from derive.model.sides import reduce_side_matrix, u
from derive.symbols import sym

psi, phi = sym("psi"), sym("phi")
theta_L, phi_L, theta_oa = sym("theta_L"), sym("phi_L"), sym("theta_oa")
theta_U, phi_U, theta_bc = sym("theta_U"), sym("phi_U"), sym("theta_bc")
alpha, sigma = sym("alpha"), sym("sigma")
gamma, lam, theta_K = sym("gamma"), sym("lam"), sym("theta_K")

# A frame is compared at any angle (a rotation matrix holds for all of them), factored and expanded.
_FRAME = {"forms": ("factors", "expanded"), "any_angle": True}


def frame_rotation(axis: str, angle) -> sympy.Matrix:
    """Coordinates in a frame turned by ``angle`` (right-hand rule) about ``axis``.

    This is the passive (frame) rotation: the transpose of the matrix that
    turns a vector by ``angle``.
    """
    c, s = sympy.cos(angle), sympy.sin(angle)
    if axis == "x":
        return sympy.Matrix([[1, 0, 0], [0, c, s], [0, -s, c]])
    if axis == "y":
        return sympy.Matrix([[c, 0, -s], [0, 1, 0], [s, 0, c]])
    if axis == "z":
        return sympy.Matrix([[c, s, 0], [-s, c, 0], [0, 0, 1]])
    raise ValueError(f"axis must be 'x', 'y' or 'z', not {axis!r}")


@dataclass(frozen=True)
class Rotation:
    """One elementary rotation as the text states it."""

    axis: str  # the frame axis it turns about ("x", "y", "z")
    angle: sympy.Expr
    left: int  # sense for the left wheel: +1 positive, -1 negative
    right: int  # sense for the right wheel
    text: str  # the paper's words, for the report

    def own_angle(self):
        """Angle in the side's own coordinates: u times the physical angle."""
        if self.left == -self.right:
            return self.left * self.angle
        if self.left == self.right:
            return self.left * u * self.angle
        raise ValueError("senses must be +1 or -1")

    def matrix(self) -> sympy.Matrix:
        return frame_rotation(self.axis, self.own_angle())


def compose(rotations) -> sympy.Matrix:
    """Body -> frame matrix of rotations applied in the order given (later ones about the new axes)."""
    m = sympy.eye(3)
    for r in rotations:
        m = r.matrix() * m
    return m


# The text of §2, rotation by rotation.
ROAD = (
    Rotation("y", phi, -1, +1, "about y by the pitch angle φ, negative for the left wheel, positive for the right"),
    Rotation("x", psi, -1, -1, "then about x_R by the roll angle ψ, in the negative sense"),
)
LOWER_ARM = (
    Rotation("z", theta_L, +1, -1, "about z by θ_L, positive for the left wheel, negative for the right"),
    Rotation("y", phi_L, -1, +1, "about y'_L by φ_L, negative for the left wheel, positive for the right"),
    Rotation("x", theta_oa, -1, +1, "about x_L by θ_oa (arm to the x_L y'_L plane), negative left, positive right"),
)
UPPER_ARM = (
    Rotation("z", theta_U, +1, -1, "the same rotations for the upper arm: about z by θ_U"),
    Rotation("y", phi_U, -1, +1, "about y'_U by φ_U"),
    Rotation("x", theta_bc, -1, +1, "about x_U by θ_bc"),
)
WHEEL = (
    Rotation("z", alpha, +1, +1, "about z by the steer angle α, positive (left steer positive for both wheels)"),
    Rotation("x", sigma, -1, +1, "about x_r by the camber angle σ (top outward positive), negative left, positive right"),
)
KINGPIN = (
    Rotation("x", lam, +1, -1, "about x by the kingpin inclination λ, positive left, negative right"),
    Rotation("y", theta_K, -1, +1, "about y_K by θ_K, negative left, positive right, giving the caster γ"),
)


def _frame(rotations, **angles):
    """The body -> frame matrix of ``rotations``, at the given angles (and side sign)."""
    return at(reduce_side_matrix(compose(rotations)), **angles)


@equation(1, "pitch φ about y, then roll ψ about x_R, senses as §2 states them", block="frames", **_FRAME,
          kernel={"any_angle": True})
@symbolic
def road_frame(psi, phi, u) -> "m_R":
    """Body -> road frame (m_R): pitch φ about y, then roll ψ about x_R.

    (1), composed from the rotations ``ROAD`` as §2 states them."""
    return _frame(ROAD, psi=psi, phi=phi, u=u)


@equation(2, "θ_L about z, φ_L about y'_L, θ_oa about x_L, senses as §2 states them", block="frames", **_FRAME,
          kernel={"any_angle": True})
@symbolic
def lower_arm_frame(theta_L, phi_L, theta_oa) -> "m_L":
    """Body -> lower-arm frame (m_L): θ_L about z, φ_L about y'_L, θ_oa about x_L.

    (2), composed from the rotations ``LOWER_ARM``."""
    return _frame(LOWER_ARM, theta_L=theta_L, phi_L=phi_L, theta_oa=theta_oa)


@equation(3, "the rotations of (2) for the upper arm: θ_U, φ_U, θ_bc", block="frames", forms=("expanded",),
          any_angle=True, kernel={"any_angle": True})
@symbolic
def upper_arm_frame(theta_U, phi_U, theta_bc) -> "m_U":
    """Body -> upper-arm frame (m_U): θ_U about z, φ_U about y'_U, θ_bc about x_U.

    (3), composed from the rotations ``UPPER_ARM`` (those of (2) for the upper arm)."""
    return _frame(UPPER_ARM, theta_U=theta_U, phi_U=phi_U, theta_bc=theta_bc)


@equation(4, "steer α about z (same sense both wheels), camber σ about x_r", block="frames", **_FRAME,
          kernel={"any_angle": True})
@symbolic
def wheel_frame(alpha, sigma, u) -> "m_r":
    """Body -> wheel frame (m_r): steer α about z, then camber σ about x_r.

    (4), composed from the rotations ``WHEEL``."""
    return _frame(WHEEL, alpha=alpha, sigma=sigma, u=u)


@equation(6, "λ about x, then θ_K about y_K, senses as §2 states them", block="frames", **_FRAME,
          kernel={"any_angle": True})
@symbolic
def kingpin_frame(lam, theta_K) -> "m_K":
    """Body -> kingpin frame (m_K): λ about x, then θ_K about y_K.

    (6), composed from the rotations ``KINGPIN``, in terms of λ and θ_K."""
    return _frame(KINGPIN, lam=lam, theta_K=theta_K)


def kingpin_axis():
    """Unit vector of the kingpin (z_K) in body coordinates: the third row of (6)."""
    return kingpin_frame()[2, :].T


def caster_of(theta_K_, lam_):
    """Caster γ of Fig. 4: the kingpin's inclination from z seen in side view (xz plane), top rearward positive."""
    k = kingpin_axis().subs({theta_K: theta_K_, lam: lam_})
    return sympy.atan2(-k[0], k[2])


def kpi_of(theta_K_, lam_):
    """Kingpin inclination seen in front view (yz plane), top inward positive."""
    k = kingpin_axis().subs({theta_K: theta_K_, lam: lam_})
    return sympy.atan2(-k[1], k[2])


@equation(5, "caster γ is the side-view inclination of the kingpin axis (third row of (6)); solved for θ_K",
          block="frames", forms=lambda: {"relation": {theta_K: kingpin_theta_K()}},
          # the two-argument form holds for |γ|, |λ| < 90°: compared far past the physical range
          sample={gamma: Domain(-1.2, 1.2), lam: Domain(-1.2, 1.2)},
          kernel={"note": "atan2(sin γ cos λ, cos γ), the two-argument form of (5) (|γ| < 90°)",
                  "widen": {"gamma": (-1.2, 1.2), "lam": (-1.2, 1.2)}})
@symbolic
def kingpin_theta_K(gamma, lam) -> "theta_K":
    """Kingpin angle θ_K about y_K from caster γ and inclination λ: tan θ_K = tan γ cos λ.

    (5): solve caster_of(θ_K, λ) = γ.  With the kingpin axis (-sin θ_K, -sin λ cos θ_K,
    cos λ cos θ_K), tan γ = sin θ_K / (cos λ cos θ_K), so tan θ_K = tan γ cos λ; written in
    two-argument form, atan2(sin γ cos λ, cos γ), valid for |γ| < 90° and |λ| < 90°.
    """
    return sympy.atan2(sympy.sin(gamma) * sympy.cos(lam), sympy.cos(gamma))


@equation(7, "the product (4)(1)^{-1} with the inverse of (1) its transpose", block="frames", forms=("expanded",),
          any_angle=True, kernel={"any_angle": True})
@symbolic
def wheel_from_road(alpha, sigma, psi, phi, u) -> "m_rR":
    """Road -> wheel frame, (m_r)(m_R)^-1 = (m_r)(m_R)^T.

    (7): the product of (4) and the inverse of (1), which is its transpose."""
    return reduce_side_matrix(wheel_frame(alpha, sigma, u) * road_frame(psi, phi, u).T)
