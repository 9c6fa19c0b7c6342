"""Tests of derive.paper.latex: the strict LaTeX -> SymPy converter.

Fragments are copied from the OCR text of Irie & Ueda (1967)
(irie-ueda-1967.txt); each expected value is built by hand from SymPy
primitives, so a wrong precedence, a wrong function argument or a silently
invented symbol makes a test fail.
"""
from __future__ import annotations

import pytest
import sympy
from sympy import Eq, Matrix, Rational, acos, asin, atan, cos, sec, sin, sqrt, tan

from derive.paper.latex import LatexError, parse


def S(name: str) -> sympy.Symbol:
    return sympy.Symbol(name, real=True)


psi, phi, vphi, theta = S("psi"), S("phi"), S("varphi"), S("theta")
theta_oa, theta_K, theta_L, theta_W = S("theta_oa"), S("theta_K"), S("theta_L"), S("theta_W")
phi_L, phi_kh = S("phi_L"), S("phi_kh")
u, alpha, sigma, gamma, lam, eps, chi = S("u"), S("alpha"), S("sigma"), S("gamma"), S("lambda"), S("epsilon"), S("chi")
alpha_K, alpha_R, sigma_R, kappa_K, Gamma_K, Gamma = (
    S("alpha_K"), S("alpha_R"), S("sigma_R"), S("kappa_K"), S("Gamma_K"), S("Gamma"))
x_a, y_a, z_a, l_L = S("x_a"), S("y_a"), S("z_a"), S("l_L")
x_p, y_p, z_p, x_q, y_q, z_q = S("x_p"), S("y_p"), S("z_p"), S("x_q"), S("y_q"), S("z_q")
l_s, l_s0, delta = S("l_s"), S("l_s0"), S("delta")
a, c, V, beta, yaw_rate, x_c_p, y_c_p = S("a"), S("c"), S("V"), S("beta"), S("theta_dot"), S("x_c_p"), S("y_c_p")
V_F, N, d_star = S("V_F"), S("N"), S("d_star")
x, y, z = S("x"), S("y"), S("z")
mu_r0, m, n, beta_F = S("mu_r0"), S("m"), S("n"), S("beta_F")

NAMES = {
    r"\psi": psi, r"\varphi": vphi, r"\phi": phi, r"\theta": theta,
    r"\theta_{oa}": theta_oa, r"\theta_K": theta_K, r"\theta_{L}": theta_L, r"\theta_W": theta_W,
    r"\phi_{L}": phi_L, r"\phi_{kh}": phi_kh,
    "u(l, r)": u, r"\alpha": alpha, r"\sigma": sigma, r"\gamma": gamma, r"\lambda": lam,
    r"\varepsilon": eps, r"\chi": chi,
    r"\alpha_K": alpha_K, r"\alpha_R": alpha_R, r"\sigma_R": sigma_R, r"\kappa_K": kappa_K,
    r"\Gamma_K": Gamma_K, r"\Gamma": Gamma,
    "x_a": x_a, "y_a": y_a, "z_a": z_a, "l_L": l_L,
    "x_p": x_p, "y_p": y_p, "z_p": z_p, "x_q": x_q, "y_q": y_q, "z_q": z_q,
    "l_s": l_s, r"l_{s(0)}": l_s0, r"\delta": delta,
    "a": a, "c": c, "V": V, r"\beta": beta, r"\dot{\theta}": yaw_rate, "x'_c": x_c_p, "y'_c": y_c_p,
    "V_F": V_F, "N": N, "d^{*}": d_star,
    "x": x, "y": y, "z": z,
    r"\mu_{r0}": mu_r0, "m": m, "n": n, r"\beta_F": beta_F,
}


def p(src: str, names=NAMES):
    return parse(src, names)


def caret_char(err: LatexError) -> str:
    """The source character the caret of the message points at."""
    lines = str(err).splitlines()
    col = lines[-1].index("^")
    return lines[-2][col] if col < len(lines[-2]) else ""


def Rx(s, c_):  # rows of the first factor of (1)
    return Matrix([[1, 0, 0], [0, c_, -u * s], [0, u * s, c_]])


# ----------------------------------------------------------------- paper fragments


def test_eq1_matrix_product_and_expanded_form():
    product = p(
        r"\begin{bmatrix} 1 & 0 & 0 \\ 0 & \cos \psi & -u(l, r) \sin \psi \\ 0 & u(l, r) \sin \psi & \cos \psi \end{bmatrix}"
        r" \begin{bmatrix} \cos \varphi & 0 & \sin \varphi \\ 0 & 1 & 0 \\ -\sin \varphi & 0 & \cos \varphi \end{bmatrix}"
    )
    printed = p(
        r"\begin{bmatrix} \cos \varphi & 0 & \sin \varphi \\ u(l, r) \sin \psi \sin \varphi & \cos \psi & -u(l, r) \sin \psi \cos \varphi \\ -\cos \psi \sin \varphi & u(l, r) \sin \psi & \cos \psi \cos \varphi \end{bmatrix}"
    )
    R_y = Matrix([[cos(vphi), 0, sin(vphi)], [0, 1, 0], [-sin(vphi), 0, cos(vphi)]])
    assert isinstance(product, sympy.MatrixBase) and product.shape == (3, 3)
    assert product == Rx(sin(psi), cos(psi)) * R_y  # a matrix product, in the printed order
    assert product != R_y * Rx(sin(psi), cos(psi))
    assert printed == Matrix([
        [cos(vphi), 0, sin(vphi)],
        [u * sin(psi) * sin(vphi), cos(psi), -u * sin(psi) * cos(vphi)],
        [-cos(psi) * sin(vphi), u * sin(psi), cos(psi) * cos(vphi)],
    ])
    assert (product - printed).expand() == sympy.zeros(3, 3)


def test_eq1_column_vectors_are_3x1():
    v = p(r"\begin{pmatrix} x \\ y \\ z \end{pmatrix}")
    assert v == Matrix([x, y, z]) and v.shape == (3, 1)


def test_matrix_name_times_column_vector():
    m_R = Rx(sin(psi), cos(psi))
    names = dict(NAMES, **{"(m_R)": m_R})
    v = p(r"(m_R) \begin{pmatrix} x \\ y \\ z \end{pmatrix}", names)
    assert v == m_R * Matrix([x, y, z])
    inv = p(r"(m_R)^{-1}", names)
    assert (inv - m_R.T).subs(u, 1).applyfunc(sympy.simplify) == sympy.zeros(3, 3)


def test_unary_minus_in_matrix_eq6():
    got = p(r"\begin{bmatrix} \cos \theta_K & 0 & \sin \theta_K \\ 0 & 1 & 0 \\ -\sin \theta_K & 0 & \cos \theta_K \end{bmatrix}")
    assert got == Matrix([[cos(theta_K), 0, sin(theta_K)], [0, 1, 0], [-sin(theta_K), 0, cos(theta_K)]])
    got = p(r"\begin{bmatrix} 1 & 0 & 0 \\ 0 & \cos \lambda & \sin \lambda \\ 0 & -\sin \lambda & \cos \lambda \end{bmatrix}")
    assert got[2, 1] == -sin(lam) and got[1, 2] == sin(lam)


def test_scalar_times_matrix():
    got = p(r"u(l, r) \begin{bmatrix} 1 & \alpha \end{bmatrix}")
    assert got == Matrix([[u, u * alpha]])


def test_eq5_relation_is_unevaluated_eq():
    got = p(r"\tan \theta_K = \tan \gamma \cos \lambda")
    assert isinstance(got, sympy.Equality)
    assert got == Eq(tan(theta_K), tan(gamma) * cos(lam), evaluate=False)
    assert got.lhs == tan(theta_K) and got.rhs == tan(gamma) * cos(lam)
    same = p(r"\alpha = \alpha")
    assert isinstance(same, sympy.Equality) and same is not sympy.true


def test_eq8_alpha_R():
    got = p(
        r"\alpha_R = \tan^{-1} \frac{u(l, r) \sin \sigma \sin \varphi + \sin \alpha \cos \sigma \cos \varphi}"
        r"{u(l, r) \sin \sigma \sin \psi \cos \varphi - (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma}"
    )
    num = u * sin(sigma) * sin(vphi) + sin(alpha) * cos(sigma) * cos(vphi)
    den = u * sin(sigma) * sin(psi) * cos(vphi) - (sin(alpha) * sin(psi) * sin(vphi) - cos(alpha) * cos(psi)) * cos(sigma)
    assert got == Eq(alpha_R, atan(num / den), evaluate=False)


def test_eq9_sigma_R_braced_inverse_sine():
    got = p(
        r"\sigma_R = \sin^{-1} \left\{ -u(l, r) (\sin \alpha \cos \psi \sin \varphi + \cos \alpha \sin \psi) \cos \sigma"
        r" + \sin \sigma \cos \psi \cos \varphi \right\}"
    )
    inner = -u * (sin(alpha) * cos(psi) * sin(vphi) + cos(alpha) * sin(psi)) * cos(sigma) + sin(sigma) * cos(psi) * cos(vphi)
    assert got.rhs == asin(inner)
    assert got.lhs == sigma_R


def test_eq11_alpha_K_and_Gamma_K():
    got = p(
        r"\alpha_K = \sin^{-1} \frac{u(l, r) \sin \theta_K + \tan \alpha \sin \lambda \cos \theta_K}"
        r"{\sqrt{\Gamma_K \tan \varepsilon}} + \kappa_K"
    )
    assert got.rhs == asin((u * sin(theta_K) + tan(alpha) * sin(lam) * cos(theta_K)) / sqrt(Gamma_K * tan(eps))) + kappa_K
    got = p(
        r"\Gamma_K = -2u(l, r) \tan \alpha \sin \lambda \sin \theta_K \cos \theta_K \cos \varepsilon + \tan^2 \alpha"
        r" + (1 - \tan^2 \alpha \sin^2 \lambda) \cos^2 \theta_K"
    )
    assert got.rhs == (
        -2 * u * tan(alpha) * sin(lam) * sin(theta_K) * cos(theta_K) * cos(eps)
        + tan(alpha) ** 2
        + (1 - tan(alpha) ** 2 * sin(lam) ** 2) * cos(theta_K) ** 2
    )


def test_eq11_kappa_K():
    got = p(r"\tan^{-1} \frac{\tan \alpha \cos \lambda}{-u(l, r) \tan \alpha \sin \lambda \sin \theta_K + \cos \theta_K}")
    assert got == atan(tan(alpha) * cos(lam) / (-u * tan(alpha) * sin(lam) * sin(theta_K) + cos(theta_K)))


def test_eq12_theta_W_with_decorated_and_primed_names():
    got = p(
        r"\theta_W = \tan^{-1} \frac{(a+x'_c)\dot{\theta} \cos \phi - V \sin \beta}"
        r"{V \cos \beta - u(l,r)(c+y'_c)\dot{\theta} \cos \phi}"
    )
    assert got.rhs == atan(((a + x_c_p) * yaw_rate * cos(phi) - V * sin(beta))
                           / (V * cos(beta) - u * (c + y_c_p) * yaw_rate * cos(phi)))


def test_eq14_sec():
    got = p(r"V_F = \left\{ V \cos \beta - u(l,r)(c+y'_c)\dot{\theta} \cos \phi \right\} \sec \theta_W")
    assert got.rhs == (V * cos(beta) - u * (c + y_c_p) * yaw_rate * cos(phi)) * sec(theta_W)


def test_eq16_theta_oa():
    got = p(
        r"\theta_{oa} = \sin^{-1} \frac{x_a \sin \phi_L \cos \theta_L + y_a \sin \phi_L \sin \theta_L - z_a \cos \phi_L}{l_L}"
    )
    expected = asin((x_a * sin(phi_L) * cos(theta_L) + y_a * sin(phi_L) * sin(theta_L) - z_a * cos(phi_L)) / l_L)
    assert got == Eq(theta_oa, expected, evaluate=False)


def test_eq20_sqrt_and_powers():
    got = p(r"l_s = \sqrt{(x_p - x_q)^2 + (y_p - y_q)^2 + (z_p - z_q)^2}")
    assert got.rhs == sqrt((x_p - x_q) ** 2 + (y_p - y_q) ** 2 + (z_p - z_q) ** 2)
    assert p(r"(x_p - x_q)^{2}") == (x_p - x_q) ** 2
    assert p(r"x_p^{12}") == x_p ** 12
    assert p(r"x_p^23") == 3 * x_p ** 2  # TeX: one-token superscript
    assert p(r"x_p^{-1}") == 1 / x_p


def test_eq21_name_with_parenthesised_subscript():
    assert p(r"\delta = l_{s(0)} - l_s") == Eq(delta, l_s0 - l_s, evaluate=False)


def test_eq64_power_of_name_and_juxtaposed_group():
    assert p(r"\mu_{r0}(1 + m \beta_F^n) N") == mu_r0 * (1 + m * beta_F ** n) * N


def test_gamma_of_eq47_braced_group_squared():
    got = p(
        r"\Gamma = \left\{ \sin \theta_K \sin \varepsilon \sin \alpha_K + u(l, r) \cos \theta_K \cos \varepsilon \right\}^2"
        r" + \sin^2 \varepsilon \cos^2 \alpha_K"
    )
    assert got.rhs == (sin(theta_K) * sin(eps) * sin(alpha_K) + u * cos(theta_K) * cos(eps)) ** 2 \
        + sin(eps) ** 2 * cos(alpha_K) ** 2


# ----------------------------------------------------------------- function arguments


def test_function_argument_is_next_single_factor():
    assert p(r"\cos \alpha \cos \varphi") == cos(alpha) * cos(vphi)
    assert p(r"\sin \theta_{oa} \sin \phi_L") == sin(theta_oa) * sin(phi_L)
    assert p(r"\sin \alpha \cos \psi \sin \varphi") == sin(alpha) * cos(psi) * sin(vphi)
    assert p(r"\cos 2 \alpha") == cos(2) * alpha


def test_function_of_group():
    assert p(r"\cos \left\{ u(l, r) \alpha_K + \phi_{kh} \right\}") == cos(u * alpha_K + phi_kh)
    assert p(r"\tan(\alpha + \theta)") == tan(alpha + theta)
    got = p(r"\tan^{-1} \left\{ \tan(\alpha + \theta) / \cos \sigma \right\}")
    assert got == atan(tan(alpha + theta) / cos(sigma))
    assert p(r"\sin \sqrt{\alpha}") == sin(sqrt(alpha))
    assert p(r"\sin \cos \alpha") == sin(cos(alpha))


def test_function_powers_and_inverses():
    assert p(r"\tan^2 \alpha") == tan(alpha) ** 2
    assert p(r"\cos^{2} \theta_K") == cos(theta_K) ** 2
    assert p(r"\sin^{-1} \alpha") == asin(alpha)
    assert p(r"\cos^{-1} \alpha") == acos(alpha)
    assert p(r"\tan^{-1} \frac{\alpha}{\sigma}") == atan(alpha / sigma)
    assert p(r"\arcsin \alpha + \arccos \sigma + \arctan \psi") == asin(alpha) + acos(sigma) + atan(psi)
    assert p(r"\sin^2 \alpha \cos \sigma") == sin(alpha) ** 2 * cos(sigma)


# ----------------------------------------------------------------- names


def test_u_l_r_is_one_symbol_not_a_call():
    assert p(r"u(l, r) \sin \psi") == u * sin(psi)
    assert p(r"u(l,r)") == u
    assert p(r"u( l ,r )\sin\psi") == u * sin(psi)
    assert p(r"2u(l, r)") == 2 * u
    assert p(r"-2u(l, r) \alpha") == -2 * u * alpha


def test_longest_match_wins():
    assert p(r"\theta_{oa}") == theta_oa
    assert p(r"\theta") == theta
    assert p(r"\theta \theta_K") == theta * theta_K
    # a one-letter name next to a longer one
    names = {"l": S("l"), "l_L": l_L, "u": S("u1"), "u(l, r)": u, "r": S("r")}
    assert p(r"l l_L", names) == S("l") * l_L
    assert p(r"u(l, r)", names) == u
    assert p(r"u (l r)", names) == S("u1") * S("l") * S("r")


def test_subscript_brace_star_and_whitespace_insensitive():
    assert p(r"\theta_{K}") == theta_K  # name spelled \theta_K
    assert p(r"\phi_L") == phi_L  # name spelled \phi_{L}
    assert p(r"\theta_L") == theta_L
    assert p(r"d^*") == d_star  # name spelled d^{*}
    assert p(r"d^{*}") == d_star
    assert p(r"\theta _ { o a }") == theta_oa
    assert p(r"\dot\theta") == yaw_rate  # name spelled \dot{\theta}


def test_colliding_spellings_rejected():
    with pytest.raises(LatexError, match="same spelling"):
        parse(r"\theta_K", {r"\theta_K": S("a1"), r"\theta_{K}": S("a2")})


# ----------------------------------------------------------------- arithmetic


def test_numbers_signs_and_operators():
    assert p(r"0.25 \alpha") == Rational(1, 4) * alpha
    assert p(r"- \alpha - \sigma") == -alpha - sigma
    assert p(r"+\alpha") == alpha
    assert p(r"\alpha \cdot \sigma \times \psi") == alpha * sigma * psi
    assert p(r"\alpha / \sigma \psi") == alpha * psi / sigma  # '/' divides by the next factor only
    assert p(r"\frac{1}{2} \alpha") == alpha / 2
    assert p(r"[\alpha + \sigma] \{ \psi \}") == (alpha + sigma) * psi
    assert p(r"{\alpha + \sigma} \psi") == (alpha + sigma) * psi
    assert p(r"-\alpha^2") == -(alpha ** 2)


def test_delimiter_variants():
    assert p(r"\left( \alpha + \sigma \right) \psi") == (alpha + sigma) * psi
    assert p(r"\Big( \alpha + \sigma \Big) \psi") == (alpha + sigma) * psi
    assert p(r"\bigl[ \alpha \bigr]") == alpha
    assert p(r"\left. \alpha + \sigma \right\}") == alpha + sigma
    assert p(r"\left\{ \alpha + \sigma \right.") == alpha + sigma
    assert p(r"\left[ \left\{ \alpha \right\} \sigma \right]") == alpha * sigma


def test_ignored_spacing_alignment_and_trailing_punctuation():
    assert p(r"& + \alpha \, \sigma \; \psi \quad \qquad \! ~ \theta,") == alpha * sigma * psi * theta
    assert p(r"\alpha_K = \sin \alpha.") == Eq(alpha_K, sin(alpha), evaluate=False)
    assert p(r"x &= y") == Eq(x, y, evaluate=False)
    assert p(r"\left\{ \alpha \right.") == alpha  # the final '.' of \right. is not punctuation


# ----------------------------------------------------------------- errors


def test_error_is_value_error_with_caret():
    with pytest.raises(ValueError) as info:
        p(r"\alpha + \omega \sigma")
    err = info.value
    assert isinstance(err, LatexError)
    assert r"unknown symbol '\omega'" in str(err)
    assert err.pos == 9 and caret_char(err) == "\\"
    assert "at offset 9" in str(err)


def test_unknown_symbol_is_never_invented():
    with pytest.raises(LatexError, match=r"unknown symbol 'q'"):
        p(r"2 q")
    with pytest.raises(LatexError) as info:
        p(r"\sin \theta_{ob}")
    assert r"'\theta_{ob}'" in str(info.value)
    assert r"\theta_{oa}" in str(info.value)  # suggestions
    with pytest.raises(LatexError, match=r"unknown symbol 'N_\{x\(r\)\}'"):
        p(r"N_{x(r)} + N")
    with pytest.raises(LatexError, match=r"unknown symbol 'x'_e'"):
        p(r"x'_e")
    with pytest.raises(LatexError, match=r"unknown symbol '\\vec\{M\}_a'"):
        p(r"\vec{M}_a")
    with pytest.raises(LatexError, match=r"unknown symbol 'q'"):
        p(r"\beta_F^q")  # also in one-token exponents


def test_function_call_syntax_without_name_is_error():
    names = {"u": u, "l": S("l"), "r": S("r")}
    with pytest.raises(LatexError) as info:
        parse(r"u(l, r)", names)
    assert "expected ')'" in str(info.value) and caret_char(info.value) == ","


def test_unbalanced_delimiters():
    with pytest.raises(LatexError, match=r"expected '\)' to close the delimiter opened at offset 0") as info:
        p(r"(\alpha + \sigma")
    assert "at end of input" in str(info.value)
    with pytest.raises(LatexError, match=r"unbalanced delimiter: '\)' closes nothing") as info:
        p(r"\alpha + \sigma) \psi")
    assert caret_char(info.value) == ")"
    with pytest.raises(LatexError, match="mismatched delimiters") as info:
        p(r"\left\{ \alpha + \sigma \right)")
    assert r"expected '\}'" in str(info.value)
    with pytest.raises(LatexError, match="mismatched delimiters"):
        p(r"(\alpha]")
    with pytest.raises(LatexError, match=r"'\\right\.' closes a delimiter not opened by '\\left'"):
        p(r"(\alpha \right.")
    with pytest.raises(LatexError, match="empty group"):
        p(r"\alpha ()")


def test_line_split_group_is_refused():
    # eq (24), lines 338-339: one [...] group printed over two lines
    src = (r"C \left[\left\{ u(l, r) \sin \alpha \right\} \sin \theta_W \right. & \quad "
           r"\left. - \left\{ \cos \alpha \right\} \cos \theta_W \right]")
    with pytest.raises(LatexError, match=r"'\\right\. \\left\.' pair") as info:
        p(src, dict(NAMES, C=S("C")))
    assert caret_char(info.value) == "\\"
    joined = src.replace(r"\right. & \quad \left.", "")
    names = dict(NAMES, C=S("C"))
    assert p(joined, names) == S("C") * (u * sin(alpha) * sin(theta_W) - cos(alpha) * cos(theta_W))


def test_ragged_matrix():
    with pytest.raises(LatexError, match="ragged matrix: row has 2 entries, the first row has 3") as info:
        p(r"\begin{bmatrix} 1 & 0 & 0 \\ 0 & \cos \psi \end{bmatrix}")
    assert caret_char(info.value) == "0"
    with pytest.raises(LatexError, match=r"expected '\\end\{bmatrix\}'"):
        p(r"\begin{bmatrix} 1 & 0 \end{pmatrix}")


def test_trailing_garbage_and_unsupported():
    with pytest.raises(LatexError, match=r"',' inside the expression"):
        p(r"\alpha, \sigma")
    with pytest.raises(LatexError, match="equation number") as info:
        p(r"\tan \theta_K = \tan \gamma \cos \lambda \quad (5)")
    assert caret_char(info.value) == "("
    with pytest.raises(LatexError, match=r"\\tag"):
        p(r"C = \alpha \tag{63}")
    with pytest.raises(LatexError, match=r"\\text\{\.\.\.\} must be removed"):
        p(r"\alpha \text{const.}")
    with pytest.raises(LatexError, match="chained relation"):
        p(r"\frac{x_p}{x_a} = \frac{y_p}{y_a} = \frac{z_p}{z_a}")
    with pytest.raises(LatexError, match=r"unsupported environment 'cases'"):
        p(r"\begin{cases} +1 \\ -1 \end{cases}")
    with pytest.raises(LatexError, match=r"line break '\\\\' outside a matrix"):
        p(r"\alpha \\ + \sigma")
    with pytest.raises(LatexError, match=r"expected the argument of \\sin, found end of input"):
        p(r"\alpha \sin")
    with pytest.raises(LatexError, match="ambiguous power"):
        p(r"\sin \alpha^2")
    with pytest.raises(LatexError, match="double superscript"):
        p(r"\alpha^2^3")
    with pytest.raises(LatexError, match=r"unexpected '\.'"):
        p(r"\alpha . \sigma")
    with pytest.raises(LatexError, match="empty expression"):
        p(r"\quad ,")


def test_matrix_relations_and_shape_errors():
    with pytest.raises(LatexError, match="split the relation") as info:
        p(r"\begin{pmatrix} x \\ y \end{pmatrix} = \begin{pmatrix} y \\ x \end{pmatrix}")
    assert caret_char(info.value) == "="
    with pytest.raises(LatexError, match=r"cannot add"):
        p(r"\begin{pmatrix} x \\ y \end{pmatrix} + x")
    with pytest.raises(LatexError, match=r"cannot multiply"):
        p(r"\begin{pmatrix} x \\ y \end{pmatrix} \begin{pmatrix} x \\ y \end{pmatrix}")
    with pytest.raises(LatexError, match=r"'\\times' between two matrices"):
        p(r"\begin{pmatrix} x \\ y \\ z \end{pmatrix} \times \begin{pmatrix} x \\ y \\ z \end{pmatrix}")


def test_an_ocr_spelling_is_refused_with_the_row_it_belongs_to():
    from derive.symbols import canonical_names

    with pytest.raises(LatexError, match="recorded OCR spelling of Delta_v: repair it with a named OcrFix"):
        parse(r"r - \mathcal{A}_v", canonical_names())
