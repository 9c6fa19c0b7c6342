"""The linkage closure of a double-wishbone corner, in the paper's own terms.

The unknowns are the paper's three angles of a state: the lower arm's θ_oa (2),
the upper arm's θ_bc (3) and the kingpin rotation angle α_K (10).  Everything
else is the geometry of the design pose in the paper's description
(``frontwheel.geometry.describe``):

* the lower arm: O the origin, its axis at θ_L, φ_L, length l_L; the ball
  joint A = (m_L)^T (0, l_L, 0) (the tip of (16));
* the upper arm: pivot C, axis θ_U, φ_U, length l_U; B = C + (m_U)^T (0, l_U, 0);
* the upright, a rigid body: the kingpin frame (6) of the axis A -> B, turned
  about the kingpin by u α_K (10).  In that upright frame the spindle is
  (0, sin ε, -cos ε) (10), the wheel centre K = J + l_K (spindle) + d_JK x,
  J at l_J up the kingpin from A (the paper takes d_JK = 0), and the tie-rod
  end H = G + l_GH (-sin φ_kh, cos φ_kh, 0), G at l_G up the kingpin.

Three constraints close the loop: the kingpin keeps its length l_B = |AB|,
the tie rod its length l_I = |HI|, and the travel input fixes a height: of
the wheel centre, z_K = z_k, or (as the paper does) of the ball joint,
z_A = z_a.  Residuals are in metres; the Newton step is solved by Cramer's
rule on the generated Jacobian.
"""
from __future__ import annotations

import functools

import sympy

from derive.model import frames
from derive.model.geometry import distance, point
from derive.model.sides import reduce_side, u
from derive.symbols import sym

theta_oa, theta_bc, alpha_K = frames.theta_oa, frames.theta_bc, sym("alpha_K")
UNKNOWNS = (theta_oa, theta_bc, alpha_K)


def ball_joints():
    """A and B of a state: the arms' tips through the frames (2), (3)."""
    a = frames.lower_arm_frame().T * sympy.Matrix([0, sym("l_L"), 0])
    b = point("c") + frames.upper_arm_frame().T * sympy.Matrix([0, sym("l_U"), 0])
    return a, b


def upright_frame(a, b):
    """Body -> upright frame: the kingpin frame (6) of the axis A -> B (λ, θ_K from its direction
    cosines, without inverse trigonometry), turned about z_K by the own-frame angle u α_K."""
    k = (b - a) / distance(a, b)
    rho = sympy.sqrt(k[1] ** 2 + k[2] ** 2)
    # k = (-sin θ_K, -sin λ cos θ_K, cos λ cos θ_K), the third row of (6)
    trig = {sympy.sin(frames.lam): -k[1] / rho, sympy.cos(frames.lam): k[2] / rho,
            sympy.sin(frames.theta_K): -k[0], sympy.cos(frames.theta_K): rho}
    m_K = frames.kingpin_frame().xreplace(trig)
    return frames.frame_rotation("z", u * alpha_K).applyfunc(reduce_side) * m_K


def upright_points():
    """The spindle's unit direction s, the wheel centre K and the tie-rod end H in body (xyz) axes."""
    eps, l_J, l_K, d_JK = sym("eps"), sym("l_J"), sym("l_K"), sym("d_JK")
    l_G, l_GH, phi_kh = sym("l_G"), sym("l_GH"), sym("phi_kh")
    a, b = ball_joints()
    m = upright_frame(a, b)
    s = m.T * sympy.Matrix([0, sympy.sin(eps), -sympy.cos(eps)])
    k = a + m.T * sympy.Matrix([d_JK, l_K * sympy.sin(eps), l_J - l_K * sympy.cos(eps)])
    h = a + m.T * sympy.Matrix([-l_GH * sympy.sin(phi_kh), l_GH * sympy.cos(phi_kh), l_G])
    return s, k, h


def residual(mode: str) -> sympy.Matrix:
    """(3,) residuals in metres: the travel input, the kingpin length, the tie-rod length."""
    a, b = ball_joints()
    s, k, h = upright_points()
    if mode == "wheel":
        first = k[2] - sym("z_k")
    elif mode == "ball":
        first = a[2] - sym("z_a")
    else:
        raise ValueError(f"mode must be 'wheel' or 'ball', not {mode!r}")
    return sympy.Matrix([first, distance(a, b) - sym("l_B"), distance(point("i"), h) - sym("l_I")])


def jacobian(mode: str) -> sympy.Matrix:
    """∂ residual / ∂ (θ_oa, θ_bc, α_K) (a copy of the one differentiation per mode: the closure's step, check and
    Jacobian kernels all use it)."""
    return _jacobian(mode).copy()


@functools.lru_cache(maxsize=None)
def _jacobian(mode):
    return residual(mode).jacobian(sympy.Matrix(UNKNOWNS))


def _placeholders(mode):
    """J and r as placeholder symbols, and their substitution: an expression written in the placeholders and
    then substituted shares the common subexpressions of J and r."""
    js = sympy.Matrix(3, 3, lambda i, j: sympy.Symbol(f"J{i}{j}", real=True))
    rs = sympy.Matrix(3, 1, lambda i, _: sympy.Symbol(f"R{i}", real=True))
    subs = {js[i, j]: e for (i, j), e in zip(((i, j) for i in range(3) for j in range(3)), jacobian(mode))}
    subs.update({rs[i]: e for i, e in enumerate(residual(mode))})
    return js, rs, subs


def newton_step(mode: str) -> sympy.Matrix:
    """The Newton step Δ with J Δ = -r, by Cramer's rule: the 3x3 solve written out, so that the
    kernel is straight-line code."""
    js, rs, subs = _placeholders(mode)
    step = -(js.adjugate() * rs) / js.det(method="berkowitz")
    return step.xreplace(subs)


def check(mode: str) -> sympy.Matrix:
    """(6,): the residuals r (3,) and the assembly branch of the state: det J and the arms' and the upright's own
    terms J_11 = ∂|AB|/∂θ_bc, J_22 = ∂|HI|/∂α_K (J is lower triangular but for its first row; with the travel
    as the ball joint's height its first row is (∂z_A/∂θ_oa, 0, 0)).  Their signs change only through a dead
    point: the closure's solver keeps a state on the design pose's branch by them."""
    js, rs, subs = _placeholders(mode)
    return sympy.Matrix([*rs, js.det(method="berkowitz"), js[1, 1], js[2, 2]]).xreplace(subs)


def wheel_points() -> sympy.Matrix:
    """(3,3): rows the wheel centre K, the contact centre E (one tyre radius r below K in the
    wheel plane) and the spindle's unit direction s."""
    s, k, _ = upright_points()
    down = (sympy.Matrix([0, 0, -1]) + s * s[2]) / sympy.sqrt(1 - s[2] ** 2)
    e = k + sym("r") * down
    return sympy.Matrix([list(k), list(e), list(s)])


def spindle_rates() -> sympy.Matrix:
    """(3,3): ∂ s / ∂ (θ_oa, θ_bc, α_K), rows the spindle's x, y, z."""
    s, _, _ = upright_points()
    return s.jacobian(sympy.Matrix(UNKNOWNS))


def joints() -> sympy.Matrix:
    """(3,3): rows the ball joints A, B and the tie-rod end H in body (xyz) axes."""
    a, b = ball_joints()
    h = upright_points()[2]
    return sympy.Matrix([list(a), list(b), list(h)])


# The closure's outputs of a solved state, in the order of the kernel closure_outputs: the points (each x, y, z)
# and then the angles and lengths (frontwheel.closure.OUTPUTS says what each is).
OUTPUT_POINTS = ("A", "B", "G", "H", "J", "K", "E", "P", "spindle")
OUTPUT_SCALARS = ("alpha", "sigma", "lam", "gamma", "theta_K", "eps", "scrub_radius", "trail", "kingpin_offset",
                  "spring_length", "kingpin_length", "tie_rod_length")


def outputs() -> sympy.Matrix:
    """(39,): a state's points and angles from its unknowns, in the order OUTPUT_POINTS (x, y, z each),
    OUTPUT_SCALARS.

    The kingpin's direction k = (B - A)/|AB| gives λ = atan2(-k_y, k_z), γ = atan2(-k_x, k_z) and
    θ_K = atan2(-k_x, sqrt(k_y^2 + k_z^2)) (the third row of (6), k = (-sin θ_K, -sin λ cos θ_K,
    cos λ cos θ_K)); the spindle s = (-u sin α cos σ, cos α cos σ, -sin σ) of (4) gives α = u atan2(-s_x, s_y)
    and σ = asin(-s_z); ε = acos(-s . k) (10).  J and G are l_J and l_G up the kingpin from A; the spring
    seat P is fixed in the lower arm, P = m_L^T p_L (2).  The ground is the horizontal plane through E: the
    kingpin axis meets it at a + t k, and the wheel's own axes on it are its heading f = s x z / |s x z|
    and lateral l = z x f (outward); the scrub radius is E's offset from that point along l, the trail the
    point's lead ahead of E along f, the kingpin offset K's from the axis at K's height along l."""
    a, b = ball_joints()
    s, k, h = upright_points()
    e = sympy.Matrix(wheel_points()[1, :]).T
    kp = (b - a) / distance(a, b)
    j = a + sym("l_J") * kp
    g = a + sym("l_G") * kp
    p = frames.lower_arm_frame().T * point("p_L")
    alpha = reduce_side(u * sympy.atan2(-s[0], s[1]))
    sigma = sympy.asin(-s[2])
    lam, gamma = sympy.atan2(-kp[1], kp[2]), sympy.atan2(-kp[0], kp[2])
    theta_K = sympy.atan2(-kp[0], sympy.sqrt(kp[1] ** 2 + kp[2] ** 2))
    eps = sympy.acos(-(s.T * kp)[0])
    ground = a + kp * ((e[2] - a[2]) / kp[2])
    at_centre = a + kp * ((k[2] - a[2]) / kp[2])
    norm = sympy.sqrt(s[0] ** 2 + s[1] ** 2)
    heading, lateral = (s[1] / norm, -s[0] / norm), (s[0] / norm, s[1] / norm)
    along = lambda v, w: v[0] * w[0] + v[1] * w[1]  # noqa: E731  (the horizontal components)
    scalars = (alpha, sigma, lam, gamma, theta_K, eps, along(e - ground, lateral), along(ground - e, heading),
               along(k - at_centre, lateral), distance(p, point("q")), distance(a, b), distance(point("i"), h))
    points = (a, b, g, h, j, k, e, p, s)
    return sympy.Matrix([c for v in points for c in v] + list(scalars))
