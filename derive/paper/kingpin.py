"""Printed records of §4.3, the force and moment balance of the kingpin part, (49)-(54).

Each block is one line of ``irie-ueda-1967.txt`` verbatim (``lines``).  Each equation is a balance
"... = 0"; its form is the printed left-hand side in the print's own arrangement (DESIGN §4): the forces on
the kingpin part along x_K, y_K, z_K, (49)-(51), and their moments about the axes through A parallel to
x_K, y_K, z_K in the physical sense, (52)-(54) (derive/model/kingpin.py).  The displays run over several
blocks (page breaks: (49), (52), (54)); one layout fix joins them.
"""
from __future__ import annotations

from derive.paper import chi_for_lambda, display_rows, join_display, rewrite, Erratum, Notation, OcrFix, Printed

_EQ49_LINES = (
    (657, r"""$$\begin{aligned} & -X_T \left\{ -u(l, r) \sin \alpha \sin \chi \sin \theta_K + \cos \alpha \cos \theta_K \right\} \\ & -Y_T \left\{ -u(l, r) \sin \alpha \cos \sigma \cos \theta_K - (\cos \alpha \cos \sigma \sin \chi + \sin \sigma \cos \chi) \sin \theta_K \right\} \\ & -Z_T \left\{ -u(l, r) \sin \alpha \sin \sigma \cos \theta_K - (\cos \alpha \sin \sigma \sin \chi - \cos \sigma \cos \chi) \sin \theta_K \right\} \\ & + X_L \left\{ \cos \theta_K \cos \phi_L \cos \theta_L - (\sin \chi \cos \phi_L \sin \theta_L - \cos \chi \sin \phi_L) \sin \theta_K \right\} \\ & + Y_L \left\{ (\sin \theta_{oa} \sin \phi_L \cos \theta_L - \cos \theta_{oa} \sin \theta_L) \cos \theta_K \right. \\ & \quad \left. - (\sin \theta_{oa} \sin \phi_L \sin \theta_L + \cos \theta_{oa} \cos \theta_L) \sin \chi \sin \theta_K - \cos \chi \sin \theta_K \sin \theta_{oa} \cos \phi_L \right\} \\ & + Z_L \left\{ -(\cos \theta_{oa} \sin \phi_L \cos \theta_L + \sin \theta_{oa} \sin \theta_L) \cos \theta_K \right. \\ & \quad \left. + (\cos \theta_{oa} \sin \phi_L \sin \theta_L - \sin \theta_{oa} \cos \theta_L) \sin \chi \sin \theta_K + \cos \chi \sin \theta_K \cos \theta_{oa} \cos \phi_L \right\} \\ & + X_V \left\{ \cos \theta_K \cos \phi_V \cos \theta_V - (\sin \chi \cos \phi_V \sin \theta_V - \cos \chi \sin \phi_V) \sin \theta_K \right\} \end{aligned}$$"""),
    (659, r"""$$\begin{aligned}"""),
    (660, r"""& + Y_V \left\{ (\sin \theta_{bc} \sin \phi_V \cos \theta_V - \cos \theta_{bc} \sin \theta_V) \cos \theta_K \right. \\"""),
    (661, r"""& \quad \left. - (\sin \theta_{bc} \sin \phi_V \sin \theta_V + \cos \theta_{bc} \cos \theta_V) \sin \chi \sin \theta_K - \cos \chi \sin \theta_K \sin \theta_{bc} \cos \phi_V \right\} \\"""),
    (662, r"""& + F_I (\lambda_I \cos \theta_K - \mu_I \sin \chi \sin \theta_K + \nu_I \cos \chi \sin \theta_K) = 0 \tag{49}"""),
    (663, r"""\end{aligned}$$"""),
)

_EQ50_LINES = (
    (667, r"""$$\begin{aligned}"""),
    (668, r"""& - X_T u(l, r) \sin \alpha \cos \chi - Y_T (\cos \alpha \cos \sigma \cos \chi - \sin \sigma \sin \chi) \\"""),
    (669, r"""& - Z_T (\cos \alpha \sin \sigma \cos \chi + \cos \sigma \sin \chi) + X_L (\cos \chi \cos \phi_L \sin \theta_L + \sin \chi \sin \phi_L) \\"""),
    (670, r"""& + Y_L \left\{ (\sin \theta_{oa} \sin \phi_L \sin \theta_L + \cos \theta_{oa} \cos \theta_L) \cos \chi - \sin \chi \sin \theta_{oa} \cos \phi_L \right\} \\"""),
    (671, r"""& + Z_L \left\{ -(\cos \theta_{oa} \sin \phi_L \sin \theta_L - \sin \theta_{oa} \cos \theta_L) \cos \chi + \sin \chi \cos \theta_{oa} \cos \phi_L \right\} \\"""),
    (672, r"""& + X_V (\cos \chi \cos \phi_V \sin \theta_V + \sin \chi \sin \phi_V) \\"""),
    (673, r"""& + Y_V \left\{ (\sin \theta_{bc} \sin \phi_V \sin \theta_V + \cos \theta_{bc} \cos \theta_V) \cos \chi - \sin \chi \sin \theta_{bc} \cos \phi_V \right\} \\"""),
    (674, r"""& + F_I (\mu_I \cos \chi + \nu_I \sin \chi) = 0 \tag{50}"""),
    (675, r"""\end{aligned}$$"""),
)

_EQ51_LINES = (
    (679, r"""$$\begin{aligned}"""),
    (680, r"""& - X_T \left\{ -u(l, r) \sin \alpha \sin \chi \cos \theta_K - \cos \alpha \sin \theta_K \right\} \\"""),
    (681, r"""& - Y_T \left\{ u(l, r) \sin \alpha \cos \sigma \sin \theta_K - (\cos \alpha \cos \sigma \sin \chi + \sin \sigma \cos \chi) \cos \theta_K \right\} \\"""),
    (682, r"""& - Z_T \left\{ u(l, r) \sin \alpha \sin \sigma \sin \theta_K - (\cos \alpha \sin \sigma \sin \chi - \cos \sigma \cos \chi) \cos \theta_K \right\} \\"""),
    (683, r"""& + X_L \left\{ -\sin \theta_K \cos \phi_L \cos \theta_L - (\sin \chi \cos \phi_L \sin \theta_L - \cos \chi \sin \phi_L) \cos \theta_K \right\} \\"""),
    (684, r"""& + Y_L \left\{ -(\sin \theta_{oa} \sin \phi_L \cos \theta_L - \cos \theta_{oa} \sin \theta_L) \sin \theta_K \right. \\"""),
    (685, r"""& \quad \left. - (\sin \theta_{oa} \sin \phi_L \sin \theta_L + \cos \theta_{oa} \cos \theta_L) \sin \chi \cos \theta_K - \cos \chi \cos \theta_K \sin \theta_{oa} \cos \phi_L \right\} \\"""),
    (686, r"""& + Z_L \left\{ (\cos \theta_{oa} \sin \phi_L \cos \theta_L + \sin \theta_{oa} \sin \theta_L) \sin \theta_K \right. \\"""),
    (687, r"""& \quad \left. + (\cos \theta_{oa} \sin \phi_L \sin \theta_L - \sin \theta_{oa} \cos \theta_L) \sin \chi \cos \theta_K + \cos \chi \cos \theta_K \cos \theta_{oa} \cos \phi_L \right\} \\"""),
    (688, r"""& + X_V \left\{ -\sin \theta_K \cos \phi_V \cos \theta_V - (\sin \chi \cos \phi_V \sin \theta_V - \cos \chi \sin \phi_V) \cos \theta_K \right\} \\"""),
    (689, r"""& + Y_V \left\{ -(\sin \theta_{bc} \sin \phi_V \cos \theta_V - \cos \theta_{bc} \sin \theta_V) \sin \theta_K \right. \\"""),
    (690, r"""& \quad \left. - (\sin \theta_{bc} \sin \phi_V \sin \theta_V + \cos \theta_{bc} \cos \theta_V) \sin \chi \cos \theta_K - \cos \chi \cos \theta_K \sin \theta_{bc} \cos \phi_V \right\} \\"""),
    (691, r"""& + F_I (-\lambda_I \sin \theta_K - \mu_I \sin \chi \cos \theta_K + \nu_I \cos \chi \cos \theta_K) \tag{51}"""),
    (692, r"""\end{aligned}$$"""),
)

_EQ52_LINES = (
    (696, r"""$$\begin{aligned}"""),
    (697, r"""& X_T \left[(l_J - l_K \cos \varepsilon) \sin \alpha \cos \chi + l_K \sin \varepsilon \cos \alpha_K \left\{ u(l, r) \cos \alpha \sin \theta_K + \sin \sigma \sin \chi \cos \theta_K \right\} \right] \\"""),
    (698, r"""& + Y_T \left[u(l, r) (l_J - l_K \cos \varepsilon) (\cos \alpha \cos \sigma \cos \chi - \sin \sigma \sin \chi) \right. \\"""),
    (699, r"""& \quad \left. + l_K \sin \varepsilon \cos \alpha_K \left\{ u(l, r) (\cos \alpha \cos \sigma \sin \chi + \sin \sigma \cos \chi) \cos \theta_K - \sin \alpha \cos \sigma \sin \theta_K \right\} \right]"""),
    (700, r"""\end{aligned}$$"""),
    (702, r"""$$\begin{aligned}"""),
    (703, r"""& + Z_T \left[u(l, r) (l_J - l_K \cos \varepsilon) (\cos \alpha \sin \sigma \cos \chi + \cos \sigma \sin \chi) \right. \\"""),
    (704, r"""& \quad \left. + l_K \sin \varepsilon \cos \alpha_K \left\{ u(l, r) (\cos \alpha \sin \sigma \sin \chi - \cos \sigma \cos \chi) \cos \theta_K - \sin \alpha \sin \sigma \sin \theta_K \right\} \right] \\"""),
    (705, r"""& - X_U u(l, r) l_B (\cos \chi \cos \phi_U \sin \theta_U + \sin \chi \sin \phi_U) \\"""),
    (706, r"""& - Y_U u(l, r) l_B \left\{ (\sin \theta_{bc} \sin \phi_U \sin \theta_U + \cos \theta_{bc} \cos \theta_U) \cos \chi - \sin \chi \sin \theta_{bc} \cos \phi_U \right\} \\"""),
    (707, r"""& - F_I u(l, r) \left[l_G (\mu_I \cos \chi + \nu_I \sin \chi) \right. \\"""),
    (708, r"""& \quad \left. - l_U \cos \left\{ u(l, r) \alpha_K + \phi_{kh} \right\} (-\lambda_I \sin \theta_K - \mu_I \sin \chi \cos \theta_K + \nu_I \cos \chi \cos \theta_K) \right] \\"""),
    (709, r"""& + M_{Wx(r)} \left\{ -u(l, r) \cos \alpha \cos \theta_K + \sin \alpha \sin \chi \sin \theta_K \right\} \\"""),
    (710, r"""& + M_{Wz(r)} \left\{ u(l, r) (\cos \alpha \sin \sigma \sin \chi - \cos \sigma \cos \chi) \sin \theta_K + \sin \alpha \sin \sigma \cos \theta_K \right\} = 0 \quad (52)"""),
    (711, r"""\end{aligned}$$"""),
)

_EQ53_LINES = (
    (715, r"""$$\begin{aligned}"""),
    (716, r"""& X_T \left[l_K \sin \varepsilon \sin \alpha_K \left\{ u(l, r) \sin \alpha \sin \chi \cos \theta_K + \cos \alpha \sin \theta_K \right\} \right. \\"""),
    (717, r"""& \quad \left. + u(l, r) (l_J - l_K \cos \varepsilon) \left\{ u(l, r) \sin \alpha \sin \chi \sin \theta_K - \cos \alpha \cos \theta_K \right\} \right] \\"""),
    (718, r"""& - Y_T \left[l_K \sin \varepsilon \sin \alpha_K \left\{ u(l, r) \sin \alpha \cos \sigma \sin \theta_K - (\cos \alpha \cos \sigma \sin \chi + \sin \sigma \cos \chi) \cos \theta_K \right\} \right. \\"""),
    (719, r"""& \quad \left. - u(l, r) (l_J - l_K \cos \varepsilon) \left\{ u(l, r) \sin \alpha \cos \sigma \cos \theta_K + (\cos \alpha \cos \sigma \sin \chi + \sin \sigma \cos \chi) \sin \theta_K \right\} \right] \\"""),
    (720, r"""& - Z_T \left[l_K \sin \varepsilon \sin \alpha_K \left\{ u(l, r) \sin \alpha \sin \sigma \sin \theta_K - (\cos \alpha \sin \sigma \sin \chi - \cos \sigma \cos \chi) \cos \theta_K \right\} \right. \\"""),
    (721, r"""& \quad \left. - u(l, r) (l_J - l_K \cos \varepsilon) \left\{ u(l, r) \sin \alpha \sin \sigma \cos \theta_K + (\cos \alpha \sin \sigma \sin \chi - \cos \sigma \cos \chi) \sin \theta_K \right\} \right] \\"""),
    (722, r"""& + X_U u(l, r) l_B \left\{ \cos \theta_K \cos \phi_U \cos \theta_U - (\sin \chi \cos \phi_U \sin \theta_U - \cos \chi \sin \phi_U) \sin \theta_K \right\} \\"""),
    (723, r"""& + Y_U u(l, r) l_B \left\{ (\sin \theta_{bc} \sin \phi_U \cos \theta_U - \cos \theta_{bc} \sin \theta_U) \cos \theta_K \right. \\"""),
    (724, r"""& \quad \left. - (\sin \theta_{bc} \sin \phi_U \sin \theta_U + \cos \theta_{bc} \cos \theta_U) \sin \chi \sin \theta_K - \cos \chi \sin \theta_K \sin \theta_{bc} \cos \phi_U \right\} \\"""),
    (725, r"""& + F_I u(l, r) \left[l_U \sin \left\{ u(l, r) \alpha_K + \phi_{kh} \right\} (-\lambda_I \sin \theta_K - \mu_I \sin \chi \cos \theta_K + \nu_I \cos \chi \cos \theta_K) \right. \\"""),
    (726, r"""& \quad \left. + l_G (\lambda_I \cos \theta_K - \mu_I \sin \chi \sin \theta_K + \nu_I \cos \chi \sin \theta_K) \right] \\"""),
    (727, r"""& - M_{Wx(r)} \sin \alpha \cos \chi - M_{Wz(r)} u(l, r) (\cos \alpha \sin \sigma \cos \chi + \cos \sigma \sin \chi) = 0 \quad (53)"""),
    (728, r"""\end{aligned}$$"""),
)

_EQ54_LINES = (
    (732, r"""$$\begin{aligned}"""),
    (733, r"""& X_T l_K \sin \varepsilon \left[\left\{ u(l, r) \cos \alpha \cos \theta_K - \sin \alpha \sin \chi \sin \theta_K \right\} \cos \alpha_K + u(l, r) \sin \alpha \cos \chi \sin \alpha_K \right] \\"""),
    (734, r"""& - Z_T l_K \sin \varepsilon \left[\left\{ u(l, r) (\cos \alpha \sin \sigma \sin \chi - \cos \sigma \cos \chi) \sin \theta_K + \sin \alpha \sin \sigma \cos \theta_K \right\} \cos \alpha_K \right. \\"""),
    (735, r"""& \quad \left. - (\cos \alpha \sin \sigma \cos \chi + \cos \sigma \sin \chi) \sin \alpha_K \right] \\"""),
    (736, r"""& - F_I u(l, r) l_H \left[\cos \left\{ u(l, r) \alpha_K + \phi_{kh} \right\} \left\{ \lambda_I \cos \theta_K - \mu_I \sin \chi \sin \theta_K + \nu_I \cos \chi \sin \theta_K \right\} \right. \\"""),
    (737, r"""& \quad \left. + \sin \left\{ u(l, r) \alpha_K + \phi_{kh} \right\} (\mu_I \cos \chi + \nu_I \sin \chi) \right] \\"""),
    (738, r"""& + M_{Wx(r)} \left\{ u(l, r) \cos \alpha \sin \theta_K + \sin \alpha \sin \chi \cos \theta_K \right\}"""),
    (739, r"""\end{aligned}$$"""),
    (741, r"""$$+M_{Wz(r)} \left\{ u(l, r) (\cos \alpha \sin \sigma \sin \lambda - \cos \sigma \cos \lambda) \cos \theta_K - \sin \alpha \sin \sigma \sin \theta_K \right\} = 0 \quad (54)$$"""),
)

def _join(count):
    return join_display(count, pages=r" ?\\end\{aligned\}\$\$\n\$\$(?:\\begin\{aligned\})?", lines=(r" \\\\(?=\s)", ""))


def _spindle_force(c):
    return OcrFix(name=f"spindle-force-{c}", category="subscript", old=f"{c}_T", new=f"{c}_r", count=1,
                  reason=f"{c}_r, the spindle's force on the wheel, wheel-frame component (34)-(36): the wheel-frame "
                  "subscript (r) printed T (symbol table: (T) and (x) for (r) in (24)-(39)).",
                  alternative_reading=f"none: {c}_T names nothing (the paper has no member or frame T; the forces on "
                  "the kingpin part are the wheel's at K, the arms' at A and B and the tie rod's at H, and the text before "
                  f"(49) and (34) name the first {c}_r)", transcription="spelling")


def _upper(old, new, count, what):
    return OcrFix(name=f"upper-arm-{what}", category="subscript", old=old, new=new, count=count,
                  reason="The upper-arm subscript U printed V (symbol table: in (3), (49)-(51) and the text after (3); "
                  "(52), (53) print U).", alternative_reading=f"none: {old} names nothing (no member, frame or angle "
                  "of the paper has the subscript V, while U is the upper arm's at line 115 and in (17), (52), (53), (60)-(62))", transcription="spelling")


def _upper_all(counts):
    return tuple(_upper(o, n, c, w) for (o, n, w), c in zip(
        (("X_V", "X_U", "force-x"), ("Y_V", "Y_U", "force-y"), (r"\phi_V", r"\phi_U", "inclination"),
         (r"\theta_V", r"\theta_U", "heading")), counts))


# The list after (54) names the knuckle arm GH's length l_U (line 743), which (52), (53) print; (17), (62) use
# l_U for the upper arm BC, and (54) prints GH's length l_H.
KNUCKLE_ARM = Notation(
    name="knuckle-arm-length", old="l_U", new="l_H", count=1, line=743,
    quote="l_J, l_K, l_U, l_G, l_B はそれぞれ AJ, JK, GH, AG, AB の長さ",
    means="'l_J, l_K, l_U, l_G, l_B are the lengths of AJ, JK, GH, AG, AB': the list after (54) names the knuckle "
    "arm GH's length l_U, and (52), (53) print it so in the moment of the tie rod's force at H; (54) prints the "
    "same length l_H, the symbol table's spelling (row l_GH).  The OCR would have had to read l_H as l_U three "
    "times, in (52), (53) and this list, and l_H right in (54)",
    clash="l_U, the upper arm BC's length of (17), (62)")


_X_R_LEVER = Erratum(
    form="lhs", correction=rewrite((r"\sin \theta_K + \sin \sigma \sin \lambda \cos \theta_K",
                                    r"\sin \theta_K + \sin \alpha \sin \lambda \cos \theta_K")), count=1,
    describe="in X_r's lever: {u cos α sin θ_K + sin σ sin λ cos θ_K} -> {u cos α sin θ_K + sin α sin λ cos θ_K}",
    explanation="In X_r's term of (52) the factor {u cos α sin θ_K + sin α sin λ cos θ_K} is -u times the z_K component "
    "of x_r, (m_K m_r^T)_{31} = -u sin α sin λ cos θ_K - cos α sin θ_K, which (51) prints (its X_r term) and (53) "
    "prints again in X_r's lever l_K sin ε sin α_K {u sin α sin λ cos θ_K + cos α sin θ_K}.  The wheel's x_r axis "
    "does not depend on the camber σ at all (camber turns the wheel about x_r, (4)), so no X_r coefficient can hold "
    "sin σ.  The printed σ is a legible quantity of the table: the change of σ for α is one of the mathematics, an "
    "erratum with its corrected form.  The kernels use the derivation.",
    ocr_possible="the one letter α, of the shape of σ in this face, is all that differs: an α the OCR read as σ "
    "cannot be excluded")


def _tag(number):
    return r"\\begin\{aligned\}(.*?) = 0 " + (r"\\tag\{%d\}" % number if number < 52 else r"\\quad \(%d\)" % number)


_B49, _L49 = display_rows(_EQ49_LINES)
_B50, _L50 = display_rows(_EQ50_LINES)
_B51, _L51 = display_rows(_EQ51_LINES)
_B52, _L52 = display_rows(_EQ52_LINES)
_B53, _L53 = display_rows(_EQ53_LINES)
_B54, _L54 = display_rows(_EQ54_LINES)

_NO_EQUALS = OcrFix(
    name="balance-equals-zero", category="lost-text", old=r"\tag{51}", new=r"= 0 \tag{51}", count=1,
    reason="(51) is the balance of the forces along z_K, like (49), (50) before it: its '= 0' is lost (the text "
    "before (49): 'the following relations of the forces and moments hold').",
    alternative_reading="none: a balance of forces has one right side, 0, as (49), (50) print it and the text before "
    "(49) says; without '= 0' (51) is no equation and its form, the left side of one, is not found",
    transcription="lost-text")

_FORCE_NOTE = ("The forces on the kingpin part along {axis}, as printed: the reaction -(X_r, Y_r, Z_r) of the "
               "spindle's force on the wheel (so the print's '-X_T {{...}}' is -X_r times the entry of m_K m_r^T), "
               "the lower arm's (X_L, Y_L, Z_L) at A, the upper arm's (X_U, Y_U) at B (no z_U component: the upper "
               "arm's own moment balance about its axis x_U leaves none) and F_I along +HI (tension positive); each "
               "coefficient an entry of m_K m_r^T, m_K m_L^T, m_K m_U^T or m_K t_I (cross-check "
               "printed_force_coefficients_are_frame_product_entries).  The inertia and centrifugal forces of the "
               "kingpin part are omitted, as the text before (49) says.")
_MOMENT_NOTE = ("The moments about the axis through A parallel to {axis} in the physical sense (right-hand rule "
                "about the own axis in space, one sense on both wheels): u (r × F) for each force, the cross product "
                "taken in the side's own kingpin coordinates, and the reacted spindle moment -u m_K m_r^T (M_Wx(r), "
                "0, M_Wz(r)).  So u is a common factor of every term of the row: it comes from the right side's "
                "left-handed axes, and a row's sense does not change the solution.  The spindle's moments enter "
                "with the sign of a reaction (M_W acts on the wheel, -M_W on the kingpin part) and the same u as "
                "(37), (39) give them.  K = (0, 0, l_J) + l_K s (10), B = (0, 0, l_B), H = (0, 0, l_G) + l_GH "
                "(-sin(u α_K + φ_kh), cos(u α_K + φ_kh), 0), relative to A in the kingpin frame.")
_TEXT_NOTE = ("  The text after (54) prints F_L for the tie-rod force F_I (symbol table row F_I), and names the "
              "knuckle-arm length GH l_U, as this display prints it: the paper's notation, read so (row l_GH).")

_FORCES = tuple(_spindle_force(c) for c in "XYZ")

EQ49 = Printed(number=49, verdict="verified-after-ocr-fix", title="the forces on the kingpin part along x_K", blocks=_B49, lines=_L49,
               forms=(("lhs", _tag(49)),),
               fixes=(chi_for_lambda(17), *_FORCES, *_upper_all((1, 1, 6, 6)), _join(17)),
               note=_FORCE_NOTE.format(axis="x_K"))
EQ50 = Printed(number=50, verdict="verified-after-ocr-fix", title="the forces on the kingpin part along y_K", blocks=_B50, lines=_L50,
               forms=(("lhs", _tag(50)),),
               fixes=(chi_for_lambda(17), *_FORCES, *_upper_all((1, 1, 4, 3)), _join(6)),
               note=_FORCE_NOTE.format(axis="y_K"))
EQ51 = Printed(number=51, verdict="verified-after-ocr-fix", title="the forces on the kingpin part along z_K", blocks=_B51, lines=_L51,
               forms=(("lhs", _tag(51)),),
               fixes=(chi_for_lambda(17), *_FORCES, *_upper_all((1, 1, 6, 6)), _NO_EQUALS, _join(17)),
               note=_FORCE_NOTE.format(axis="z_K") + "  Printed without '= 0' (a lost-text fix restores it).")
EQ52 = Printed(number=52, verdict="erratum", title="the moments about the axis through A parallel to x_K", blocks=_B52, lines=_L52,
               forms=(("lhs", _tag(52)),), fixes=(chi_for_lambda(21), *_FORCES, _join(16)), notation=(KNUCKLE_ARM,),
               errata=(_X_R_LEVER,),
               note=_MOMENT_NOTE.format(axis="x_K") + _TEXT_NOTE)
EQ53 = Printed(number=53, verdict="verified-after-ocr-fix", title="the moments about the axis through A parallel to y_K", blocks=_B53, lines=_L53,
               forms=(("lhs", _tag(53)),), fixes=(chi_for_lambda(21), *_FORCES, _join(21)), notation=(KNUCKLE_ARM,),
               note=_MOMENT_NOTE.format(axis="y_K") + _TEXT_NOTE)
EQ54 = Printed(number=54, verdict="verified-after-ocr-fix", title="the moments about the axis through A parallel to z_K", blocks=_B54, lines=_L54,
               forms=(("lhs", _tag(54)),), fixes=(chi_for_lambda(11), _FORCES[0], _FORCES[2], _join(10)),
               note=_MOMENT_NOTE.format(axis="z_K") + "  No X_L, Y_L, Z_L, X_U, Y_U: A and B are on the axis.  No "
               "Y_r: Y_r acts along the wheel's axis y_r through K, which with the wheel on the spindle JK passes "
               "through J on the kingpin, so it has no moment about the kingpin; the print uses that, and the "
               "comparison puts the wheel on the spindle (ε and α_K from y_r in kingpin axes, given).  The "
               "knuckle arm's length is printed l_H here, as in the symbol table.")

RECORDS = (EQ49, EQ50, EQ51, EQ52, EQ53, EQ54)
