"""Cross-checks of §4.3, the kingpin part's balances (49)-(54): each printed coefficient against an entry of the
frame products, the moments against a plain r × F in body axes, the terms each moment cannot have, and the
mirror rule of every term."""
from __future__ import annotations

import sympy

from derive.checks import cross_check, free, mirror
from derive.compare import compare, compare_numeric, measure
from derive.model import frames, gyro, kingpin
from derive.model.sides import u

_ROW = {n: k for k, n in enumerate(kingpin.ROWS)}
_SYMBOLS = kingpin.UNKNOWNS + kingpin.GIVEN


def _coefficients(expr):
    """The row of coefficients of ``expr`` in the 11 forces and moments (X_L, Y_L, Z_L, X_U, Y_U, F_I, X_r, Y_r,
    Z_r, M_Wx(r), M_Wz(r)), and what is left (0 for a balance linear in them)."""
    e = sympy.expand(expr)
    coeffs = [e.coeff(s) for s in _SYMBOLS]
    rest = sympy.expand(e - sum(c * s for c, s in zip(coeffs, _SYMBOLS)))
    return sympy.Matrix([coeffs + [rest]])


@cross_check(49, 50, 51)
def printed_force_coefficients_are_frame_product_entries(d, derived, printed):
    """Each printed coefficient of (49)-(51), one by one: X_r, Y_r, Z_r's are minus the entries of row i of
    m_K m_r^T (the kingpin part receives the reaction of the spindle's force on the wheel), X_L, Y_L, Z_L's the
    entries of m_K m_L^T, X_U, Y_U's the first two of m_K m_U^T, F_I's the i-th component of m_K (λ_I, μ_I, ν_I),
    and no moment enters a force sum."""
    i = _ROW[d.number]
    m_K, m_r = frames.kingpin_frame(), frames.wheel_frame()
    kl, ku, kr = m_K * frames.lower_arm_frame().T, m_K * frames.upper_arm_frame().T, m_K * m_r.T
    want = sympy.Matrix([[kl[i, 0], kl[i, 1], kl[i, 2], ku[i, 0], ku[i, 1], (m_K * kingpin.tie_rod())[i],
                          -kr[i, 0], -kr[i, 1], -kr[i, 2], 0, 0, 0]])
    got = _coefficients(printed[d.number]["lhs"])
    return compare(f"({d.number}) printed coefficients of X_L, Y_L, Z_L, X_U, Y_U, F_I, X_r, Y_r, Z_r, M_Wx(r), "
                   f"M_Wz(r) = row {i + 1} of m_K m_L^T, m_K m_U^T, m_K t_I, -m_K m_r^T; no other term",
                   got, want, free(got) | free(want), d.domains, seed=d.number)


def _body_axes_moments(m_r):
    """The kingpin part's moments about A by another route: the points and the forces in BODY axes (the points
    (m_K)^T k, b, h; each force by its own frame's transpose), u (r × F) summed there with the reacted spindle
    moment -u (m_r)^T M_W, then carried into the kingpin frame by m_K."""
    m_K = frames.kingpin_frame()
    k, b, h = kingpin.paper_points()
    forces = [(m_K.T * k, m_r.T * sympy.Matrix([-kingpin.X_r, -kingpin.Y_r, -kingpin.Z_r])),
              (sympy.zeros(3, 1), frames.lower_arm_frame().T * sympy.Matrix([kingpin.X_L, kingpin.Y_L, kingpin.Z_L])),
              (m_K.T * b, frames.upper_arm_frame().T * sympy.Matrix([kingpin.X_U, kingpin.Y_U, 0])),
              (m_K.T * h, kingpin.F_I * kingpin.tie_rod())]
    body = sum((u * r.cross(f) for r, f in forces), sympy.zeros(3, 1))
    body -= u * m_r.T * sympy.Matrix([kingpin.M_Wx, 0, kingpin.M_Wz])
    return m_K * body


@cross_check(52, 53, 54)
def printed_moments_are_r_cross_force_in_body_axes(d, derived, printed):
    """The printed moment balance against the plain free-body sum u Σ (r × F) - u m_r^T M_W about A computed in
    body axes and carried into the kingpin frame ((54) with the wheel's axis y_r on the spindle, as printed)."""
    m_r = kingpin.wheel_on_spindle_frame() if d.number == 54 else frames.wheel_frame()
    want = _body_axes_moments(m_r)[_ROW[d.number] - 3]
    got = printed[d.number]["lhs"]
    return compare(f"({d.number}) printed moments about A = u Σ (r × F) - u m_r^T M_W in body axes, carried by m_K",
                   got, want, free(got) | free(want), d.domains, seed=d.number)


@cross_check(52, 53, 54)
def moments_about_A_have_no_lower_arm_force(d, derived, printed):
    """A is the moment centre: the lower arm's force acts there, so X_L, Y_L, Z_L have no moment, in the print
    and in the derivation at any points; about z_K (54) also B lies on the axis, so X_U, Y_U have none."""
    i = _ROW[d.number]
    row = kingpin.upright_equilibrium(sympy.Matrix(3, 1, sympy.symbols("k1:4", real=True)),
                                      sympy.Matrix([0, 0, kingpin.l_B]), sympy.Matrix(3, 1, sympy.symbols("h1:4", real=True)),
                                      kingpin.tie_rod(), frames.kingpin_frame(), frames.wheel_frame(),
                                      frames.lower_arm_frame(), frames.upper_arm_frame())[i]
    absent = [kingpin.X_L, kingpin.Y_L, kingpin.Z_L] + ([kingpin.X_U, kingpin.Y_U] if d.number == 54 else [])
    names = ", ".join(s.name for s in absent)
    got = sympy.Matrix([[sympy.expand(row).coeff(s) for s in absent] + [
        sympy.expand(printed[d.number]["lhs"]).coeff(s) for s in absent]])
    return compare(f"({d.number}) no moment of {names} about the axis (derived at any K, H; printed)", got,
                   sympy.zeros(*got.shape), free(got), d.domains, seed=d.number)


@cross_check(54)
def spindle_thrust_has_no_moment_about_the_kingpin(d, derived, printed):
    """Y_r acts along the wheel's axis y_r through K.  With the wheel on the spindle JK (y_r = s of (10)) its line
    passes through J on the kingpin, so its moment about z_K vanishes and (54) rightly has no Y_r term.  The wheel
    frame (4) in α, σ is that frame where α, σ are the steer and camber α_K gives (a consistent geometry): there the
    coefficient is 0 too.  With α, σ sampled apart from α_K, ε (no state of the linkage: a wheel frame off the
    spindle) it is not zero; its size is recorded, not judged, as that of a frame error."""
    on = sympy.expand(kingpin.paper_equilibrium(wheel_on_spindle=True)[5]).coeff(kingpin.Y_r)
    off = sympy.expand(kingpin.paper_equilibrium()[5]).coeff(kingpin.Y_r)
    consistent = off.xreplace(gyro.consistent_wheel_trig())
    return (compare("(54) Y_r's moment about z_K = 0 with the wheel on the spindle", on, 0, free(on), d.domains,
                    seed=54)
            + compare_numeric("(54) Y_r's moment coefficient about z_K of the wheel frame (4) where α, σ are those α_K "
                              "gives (a consistent geometry) = 0", consistent, 0, free(consistent), d.domains, seed=54)
            + measure("(54) Y_r's moment coefficient about z_K with α, σ sampled apart from α_K, ε (y_r off the "
                      "spindle, no state of the linkage: the size of a frame error)", off, 0, free(off), d.domains,
                      seed=54))


@cross_check(49, 50, 51, 52, 53, 54)
def printed_terms_obey_the_mirror_rule(d, derived, printed):
    """Every printed term, coefficient by coefficient, under the mirror (u -> -u, the odd α, α_K negated): the
    forces' components in their own frames are even, so a force row (49)-(51) is even term by term; a moment in
    the physical sense is odd (u times an even coordinate cross product; u M_W with M_W even), so (52)-(54) are
    odd term by term.  Then the mirrored corner's own-frame unknowns are those of the original: even."""
    coeffs = _coefficients(printed[d.number]["lhs"])
    got = sympy.Matrix([[c * s for c, s in zip(coeffs, _SYMBOLS + (1,))]])  # the terms: N, or N m
    sign = 1 if d.number <= 51 else -1
    what = "even" if sign == 1 else "odd"
    return compare(f"({d.number}) mirror rule: every printed term is {what}", mirror(got), sign * got, free(got),
                   d.domains, seed=d.number)
