"""Printed records of §4.1, the wheel's rotation about its centre of gravity, (37)-(40).

Each block is one line of ``irie-ueda-1967.txt`` verbatim (``lines``).  The page-long displays (37)-(39)
are compared term by term: the left side (``inertia``), the moment of each road force (``N``, ``C``,
``R``, ``S_C``) and the spindle's and gyroscopic moments, each cut out of the repaired text by its own
regular expression, so an error is localised to one term.  The display's line and page breaks and its
invisible delimiters (``\\left.``, ``\\right.``, which LaTeX needs at each break) are joined by one layout
fix, applied after the named literal fixes.
"""
from __future__ import annotations

from derive.paper import display_rows, join_display, rewrite, Erratum, OcrFix, Printed

_EQ37_LINES = (
    (475, r"""$$\begin{aligned}"""),
    (476, r"""J_W \ddot{\psi}_{z(T)}^* = & N \left\{ \left(r_e + d'' \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \cos \theta_W \right. \right. \right. \\"""),
    (477, r"""& \quad \left. \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \right) \\"""),
    (478, r"""& \quad \times \left\{ -u(l, r) \sin \sigma \cos \psi \cos \varphi + (\sin \alpha \cos \psi \sin \varphi + \cos \alpha \sin \psi) \cos \sigma \right\} \\"""),
    (479, r"""& \quad + \left(\Delta u - d'' \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \cos \theta_W \right. \right. \\"""),
    (480, r"""& \quad \left. \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \right) \\"""),
    (481, r"""& \quad \times \left\{ u(l, r) \cos \sigma \cos \psi \cos \varphi + (\sin \alpha \cos \psi \sin \varphi + \cos \alpha \sin \psi) \sin \sigma \right\} \\"""),
    (482, r"""& \quad + C \left\{ \left(r_e - d''' \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \cos \theta_W \right. \right. \right. \\"""),
    (483, r"""& \quad \left. \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \right) \\"""),
    (484, r"""& \quad \times \left[\left\{ u(l, r) \sin \sigma \sin \varphi + \sin \alpha \cos \sigma \cos \varphi \right\} \sin \theta_W \right. \\"""),
    (485, r"""& \quad \left. + \left\{ u(l, r) \sin \sigma \sin \psi \cos \varphi - (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma \right\} \cos \theta_W \right] \\"""),
    (486, r"""& \quad + \left(\Delta u + d''' \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \cos \theta_W \right. \right. \\"""),
    (487, r"""& \quad \left. \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \right) \\"""),
    (488, r"""& \quad \times \left[- \left\{ u(l, r) \cos \sigma \sin \varphi - \sin \alpha \sin \sigma \cos \varphi \right\} \sin \theta_W \right. \\"""),
    (489, r"""& \quad \left. - \left\{ u(l, r) \cos \sigma \sin \psi \cos \varphi + (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma \right\} \cos \theta_W \right] \Big\}"""),
    (490, r"""\end{aligned}$$"""),
    (492, r"""$$\begin{aligned}"""),
    (493, r"""& + R \left\{ \left(r_e - d''' \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \cos \theta_W \right. \right. \right. \\"""),
    (494, r"""& \quad + \left. \left. \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \right) \\"""),
    (495, r"""& \quad \times \left[\left\{ u(l, r) \sin \sigma \sin \varphi + \sin \alpha \cos \sigma \cos \varphi \right\} \cos \theta_W \right. \\"""),
    (496, r"""& \quad - \left. \left\{ u(l, r) \sin \sigma \sin \psi \cos \varphi - (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma \right\} \sin \theta_W \right] \\"""),
    (497, r"""& \quad + \left(\Delta u + d''' \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \cos \theta_W \right. \right. \\"""),
    (498, r"""& \quad + \left. \left. \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \right) \\"""),
    (499, r"""& \quad \times \left[- \left\{ u(l, r) \cos \sigma \sin \varphi - \sin \alpha \sin \sigma \cos \varphi \right\} \cos \theta_W \right. \\"""),
    (500, r"""& \quad + \left. \left. \left\{ u(l, r) \cos \sigma \sin \psi \cos \varphi + (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma \right\} \sin \theta_W \right] \right\} \\"""),
    (501, r"""& + S_C \left\{ \left(r_e - d^* \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \cos \alpha_R \right. \right. \right. \\"""),
    (502, r"""& \quad + \left. \left. \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \sin \alpha_R \right] \right) \\"""),
    (503, r"""& \quad \times \left[\left\{ u(l, r) \sin \sigma \sin \varphi + \sin \alpha \cos \sigma \cos \varphi \right\} \sin \alpha_R \right. \\"""),
    (504, r"""& \quad + \left. \left\{ u(l, r) \sin \sigma \sin \psi \cos \varphi - (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma \right\} \cos \alpha_R \right] \\"""),
    (505, r"""& \quad + \left(\Delta u + d^* \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \cos \alpha_R \right. \right. \\"""),
    (506, r"""& \quad + \left. \left. \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \sin \alpha_R \right] \right) \\"""),
    (507, r"""& \quad \times \left[- \left\{ u(l, r) \cos \sigma \sin \varphi - \sin \alpha \sin \sigma \cos \varphi \right\} \sin \alpha_R \right. \\"""),
    (508, r"""& \quad - \left. \left. \left\{ u(l, r) \cos \sigma \sin \psi \cos \varphi + (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma \right\} \cos \alpha_R \right] \right\} \\"""),
    (509, r"""& + u(l, r) M_{Wx(T)} + M_a \lambda_{Ma(T)} + M_\phi \lambda_{M\phi(T)} \tag{37}"""),
    (510, r"""\end{aligned}$$"""),
)

_EQ38_LINES = (
    (514, r"""$$\begin{aligned}"""),
    (515, r"""J_W \ddot{\psi}_{\mathcal{D}}^*(T) & = N \left\{ -d'' \left\{ \cos \alpha \cos \varphi \cos \theta_W + (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \sin \theta_W \right\} \right. \\"""),
    (516, r"""& \quad \times \left\{ u(l, r) \cos \sigma \cos \psi \cos \varphi + (\sin \alpha \cos \psi \sin \varphi + \cos \alpha \sin \psi) \sin \sigma \right\} \\"""),
    (517, r"""& \quad + \left(r_e + d'' \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \cos \theta_W \right. \right. \\"""),
    (518, r"""& \quad + \left. \left. \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \right) \\"""),
    (519, r"""& \quad \times u(l, r) (\cos \alpha \cos \psi \sin \varphi - \sin \alpha \sin \psi) \left. \right\} \\"""),
    (520, r"""& + C \left\{ d''' \left\{ \cos \alpha \cos \varphi \cos \theta_W + (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \sin \theta_W \right\} \right. \\"""),
    (521, r"""& \quad \times \left[- \left\{ u(l, r) \cos \sigma \sin \varphi - \sin \alpha \sin \sigma \cos \varphi \right\} \sin \theta_W \right. \\"""),
    (522, r"""& \quad - \left. \left. \left\{ u(l, r) \cos \sigma \sin \psi \cos \varphi + (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma \right\} \cos \theta_W \right] \right\}"""),
    (523, r"""\end{aligned}$$"""),
    (525, r"""$$\begin{aligned}"""),
    (526, r"""& + \left(r_e - d''' \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \cos \theta_W \right. \right. \\"""),
    (527, r"""& \left. \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \right) \\"""),
    (528, r"""& \times u(l, r) \left\{ \cos \alpha \cos \varphi \sin \theta_W - \cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi \right\} \cos \theta_W \left. \right\} \\"""),
    (529, r"""& + R \left\{ d''' \left\{ \cos \alpha \cos \varphi \cos \theta_W + (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \sin \theta_W \right\} \right. \\"""),
    (530, r"""& \times \left[- \left\{ u(l, r) \cos \sigma \sin \varphi - \sin \alpha \sin \sigma \cos \varphi \right\} \cos \theta_W \right. \\"""),
    (531, r"""& \left. + \left\{ u(l, r) \cos \sigma \sin \psi \cos \varphi + (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma \right\} \sin \theta_W \right] \\"""),
    (532, r"""& \left. + \left(r_e - d''' \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \cos \theta_W \right. \right. \right. \\"""),
    (533, r"""& \left. \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \right) \\"""),
    (534, r"""& \times u(l, r) \left\{ \cos \alpha \cos \varphi \cos \theta_W + (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \sin \theta_W \right\} \left. \right\} \\"""),
    (535, r"""& + S_C \left\{ d^* \left\{ \cos \alpha \cos \varphi \cos \alpha_R + (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \sin \alpha_R \right\} \right. \\"""),
    (536, r"""& \times \left[- \left\{ u(l, r) \cos \sigma \sin \varphi - \sin \alpha \sin \sigma \cos \varphi \right\} \sin \alpha_R \right. \\"""),
    (537, r"""& \left. - \left\{ u(l, r) \cos \sigma \sin \psi \cos \varphi + (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma \right\} \cos \alpha_R \right] \\"""),
    (538, r"""& \left. + \left(r_e - d^* \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \cos \alpha_R \right. \right. \right. \\"""),
    (539, r"""& \left. \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \sin \alpha_R \right] \right) \\"""),
    (540, r"""& \times u(l, r) \left\{ \cos \alpha \cos \varphi \sin \alpha_R - (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \cos \alpha_R \right\} \left. \right\} \\"""),
    (541, r"""& + M_a \mu_{M\alpha(T)} + M_\psi \mu_{M\psi(T)} \tag{38}"""),
    (542, r"""\end{aligned}$$"""),
)

_EQ39_LINES = (
    (546, r"""$$\begin{aligned}"""),
    (547, r"""J'_W \ddot{\psi}_{z(T)}^* & = N \left\{ \left(\Delta u - d'' \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \cos \theta_W \right. \right. \right. \\"""),
    (548, r"""& \left. \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \right) \\"""),
    (549, r"""& \times u(l, r) (\cos \alpha \cos \psi \sin \varphi - \sin \alpha \sin \psi) \\"""),
    (550, r"""& - d'' \left\{ \cos \alpha \cos \varphi \cos \theta_W + (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \sin \theta_W \right\} \\"""),
    (551, r"""& \times \left\{ u(l, r) \sin \sigma \cos \psi \cos \varphi - (\sin \alpha \cos \psi \sin \varphi + \cos \alpha \sin \psi) \cos \sigma \right\} \left. \right\} \\"""),
    (552, r"""& + C \left\{ \left(\Delta u + d''' \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \cos \theta_W \right. \right. \right. \\"""),
    (553, r"""& \left. \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \right) \\"""),
    (554, r"""& \times u(l, r) \left\{ \cos \alpha \cos \varphi \sin \theta_W - (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \cos \theta_W \right\} \\"""),
    (555, r"""& - d''' \left\{ \cos \alpha \cos \varphi \cos \theta_W + (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \sin \theta_W \right\} \\"""),
    (556, r"""& \times \left[\left\{ u(l, r) \sin \sigma \sin \varphi + \sin \alpha \cos \sigma \cos \varphi \right\} \sin \theta_W \right. \left. \right\}"""),
    (557, r"""\end{aligned}$$"""),
    (559, r"""$$\begin{aligned}"""),
    (560, r"""& + \left\{ u(l, r) \sin \sigma \sin \psi \cos \varphi - (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma \right\} \cos \theta_W \Big\} \\"""),
    (561, r"""+ R & \left\{ \left(\Delta u + d''' \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \cos \theta_W \right. \right. \right. \\"""),
    (562, r"""& + \left. \left. \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \right) \\"""),
    (563, r"""& \times u(l, r) \left\{ \cos \alpha \cos \varphi \cos \theta_W + (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \sin \theta_W \right\} \\"""),
    (564, r"""& - d''' \left\{ \cos \alpha \cos \varphi \cos \theta_W + (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \sin \theta_W \right\} \\"""),
    (565, r"""& \times \left[\left\{ u(l, r) \sin \sigma \sin \varphi + \sin \alpha \cos \sigma \cos \varphi \right\} \cos \theta_W \right. \\"""),
    (566, r"""& \left. - \left\{ u(l, r) \sin \sigma \sin \psi \cos \varphi - (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma \right\} \sin \theta_W \right] \\"""),
    (567, r"""+ S_C & \left\{ \left(\Delta u + d^* \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \cos \alpha_R \right. \right. \right. \\"""),
    (568, r"""& + \left. \left. \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \sin \alpha_R \right] \right) \\"""),
    (569, r"""& \times u(l, r) \left\{ \cos \alpha \cos \varphi \sin \alpha_R - (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \cos \alpha_R \right\} \\"""),
    (570, r"""& - d^* \left\{ \cos \alpha \cos \varphi \cos \alpha_R + (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \sin \alpha_R \right\} \\"""),
    (571, r"""& \times \left[\left\{ u(l, r) \sin \sigma \sin \varphi + \sin \alpha \cos \sigma \cos \varphi \right\} \sin \alpha_R \right. \\"""),
    (572, r"""& \left. + \left\{ u(l, r) \sin \sigma \sin \psi \cos \varphi - (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma \right\} \cos \alpha_R \right] \\"""),
    (573, r"""& + u(l, r) M_{Wz(x)} + M_a \nu_{M\alpha(x)} + M_\phi \nu_{M\phi(x)} \tag{39}"""),
    (574, r"""\end{aligned}$$"""),
)

_EQ40_LINES = (
    (578, r"""$$\varphi_{x(x)}^* = -u(l, r) \sigma_R, \quad \dot{\varphi}_{y(x)}^* = u(l, r) \omega, \quad \varphi_{z(x)}^* = \tan^{-1} \left\{ \tan(\alpha + \theta) / \cos \sigma \right\} \tag{40}$$"""),
)


def _join(count):
    return join_display(count, pages=r"\\end\{aligned\}\$\$\n\$\$\\begin\{aligned\}", lines=(r" ?\\\\\n", " \n"))


_DELTA_U = ("Δ_u, the tyre's lateral deformation (27), is printed '\\Delta u' (the subscript's underscore lost; "
            "the symbol table records the spelling): the arms Δ_u y_r - r_e z_r + ... of the forces about K.")
_R_SUB = ("the wheel-frame subscript (r) printed (T) (symbol table: (T) and (x) for (r) in (24)-(26), "
          "(33)-(39)); it is part of the spelling of M_Wx(r), λ_Mα(r), ...")
_R_SUB_ALT = ("none: the paper has no frame (T) or (x) (the subscript (K) of the text after (10) names the kingpin "
              "frame, (r) the wheel's); the symbol is the wheel-frame one the text after (40) and (43), (48) define")
_M_ALPHA = ("M_α, the steering gyro moment of (41), (42), printed M_a throughout (symbol table).")
_M_ALPHA_ALT = ("none: M_a names nothing (a, the distance of (12), subscripts no moment; §4.2 has two gyroscopic "
                "moments, M_α of steering and M_ψ of roll, and M_a is printed for the first throughout, with its "
                "direction cosines of (43) beside it)")
_M_PSI = ("M_ψ, the rolling gyro moment of (44), printed M_\\phi (ϕ for ψ, as in (23)); its direction cosines "
          "λ, ν_Mψ(r) of (48) likewise.")
_M_PSI_ALT = ("none: the glyph ϕ read as the pitch φ would make a gyroscopic moment of pitching, M_φ, which the "
              "paper does not have (§4.2 has two, of steering and of roll; the text after (40) calls M_ϕ the one of "
              "roll); read as the roll ψ it is the fix")


def _delta_u(count):
    return OcrFix(name="tyre-lateral-deformation", category="subscript", old=r"\Delta u", new=r"\Delta_u", count=count,
                  reason=_DELTA_U, transcription="spelling",
                  alternative_reading="none: the letter u is legible and only the underscore is lost; Δ alone names "
                  "nothing of the paper (its Δ are Δ_u, Δ_v, Δα, Δz_a, each with its subscript), so 'Δ u' reads as no "
                  "other quantity")


def _term_forms(number, spindle):
    """(form, regex) of each term of (37)-(39) in the joined text: the left side, the four road forces
    (each from its force symbol to the next), and the spindle's and gyroscopic moments."""
    tail = r"\s*\+ u\(l, r\) M_\{W" if spindle else r"\s*\+ M_\\alpha"
    rest = "spindle_and_gyro" if spindle else "gyro"
    return (("inertia", r"\\begin\{aligned\}\s*(J'?_W \\ddot\{\\varphi\}\^\*_\{[xyz]\(r\)\})"),
            ("N", r"=\s*&?\s*(N \\left\\\{.*?)\s*\+ C \\left\\\{"),
            ("C", r"(C \\left\\\{.*?)\s*\+ R\s*&? \\left\\\{"),
            ("R", r"(R\s*&? \\left\\\{.*?)\s*\+ S_C\s*&? \\left\\\{"),
            ("S_C", r"(S_C\s*&? \\left\\\{.*?)" + tail),
            (rest, r"\+ ((?:u\(l, r\) M|M_\\alpha \\mu).*?) \\tag\{" + str(number) + r"\}"))


_B37, _L37 = display_rows(_EQ37_LINES)
_B38, _L38 = display_rows(_EQ38_LINES)
_B39, _L39 = display_rows(_EQ39_LINES)
_B40, _L40 = display_rows(_EQ40_LINES)

_ANGLE = ("The left side's angular acceleration about the stationary axis through K parallel to {axis}: φ̈*_{a} "
          "(the text after (39) names the angles φ*_x, φ*_y, φ*_z); the OCR printed ψ for φ and damaged its "
          "subscript ({printed}).")
_INERTIA_37 = Erratum(
    form="inertia", corrected_latex=r"J'_W \ddot{\varphi}^*_{x(r)}",
    explanation="(37) is the rotation about the x_r-parallel axis through the wheel's centre of gravity (its heading, "
    "line 473: 車輪重心を通り x_r 軸に平行な軸まわり), a diameter of the wheel: its moment of inertia is J'_W by the text "
    "after (39) (line 576: 'J_W, J'_W: about the wheel's symmetry axis, and about an axis through its centre of gravity "
    "perpendicular to it'), as (39) has it about z_r, and its angle φ̈*_x.  The print, read with the one damaged "
    "spelling repaired (fix 1: ψ for φ, (T) for (r)), is J_W φ̈*_z: two legible tokens that name other quantities of "
    "the table, J_W the spin axis's inertia of (38) and z the axis of (39)'s angle.  Replacing them changes the "
    "mathematics, so the change is an erratum with its corrected form (DESIGN §4), not an OCR fix.  The printed "
    "left side is (39)'s, J'_W φ̈*_z, with the prime gone.  The kernel uses J'_W φ̈*_x.",
    ocr_possible="a prime and an axis lost by the typesetter and lost by the OCR give the same text.  The OCR reads "
    "J'_W correctly in (39), (42) and the text before (42), but it damaged this very left side (fix 1: ψ for φ and "
    "(T) for (r) in the angle, the next token of this left side), so it may have dropped the prime and read x as z "
    "too")

EQ37 = Printed(
    number=37,
    verdict="erratum",
    title="rotation of the wheel about the x_r-parallel axis through K",
    blocks=_B37, lines=_L37,
    forms=_term_forms(37, spindle=True),
    fixes=(
        OcrFix(name="left-side-angle", category="glyph", old=r"\ddot{\psi}_{z(T)}^*", new=r"\ddot{\varphi}^*_{z(r)}",
               count=1, reason="The left side's angular acceleration, printed \\ddot{\\psi}_{z(T)}^*, (39)'s spelling: "
               "the starred angles about stationary axes are the φ* of the text after (39) (φ*_x, φ*_y, φ*_z); the "
               "OCR printed ψ for φ and (T) for (r).  Its subscript z is legible and is kept: that (37), the "
               "equation about x_r, needs x there is the erratum below, not this fix.",
               alternative_reading="none: ψ, the body's roll, has no starred or frame-subscripted form, and (T) is "
               "no frame (the text after (39) names the starred angles φ*); read with φ and (r) it is φ̈*_z, the "
               "legible subscript kept", transcription="spelling"),
        OcrFix(name="gyro-steering-cosine-x", category="subscript", old=r"\lambda_{Ma(T)}", new=r"\lambda_{M\alpha(r)}",
               count=1, reason="λ_Mα(r), the x_r direction cosine of M_α (43): a for α and (T) for (r).",
               alternative_reading="none: a for α and (T) for (r), as in M_a and the other cosines; " + _R_SUB_ALT[6:],
               transcription="spelling"),
        OcrFix(name="gyro-rolling-cosine-x", category="glyph", old=r"\lambda_{M\phi(T)}", new=r"\lambda_{M\psi(r)}",
               count=1, reason=_M_PSI, alternative_reading=_M_PSI_ALT, transcription="spelling"),
        OcrFix(name="gyro-steering-moment", category="glyph", old="M_a", new=r"M_\alpha", count=1, reason=_M_ALPHA,
               alternative_reading=_M_ALPHA_ALT, transcription="spelling"),
        OcrFix(name="gyro-rolling-moment", category="glyph", old=r"M_\phi", new=r"M_\psi", count=1, reason=_M_PSI,
               alternative_reading=_M_PSI_ALT, transcription="spelling"),
        _delta_u(4),
        OcrFix(name="spindle-moment-x", category="subscript", old=r"M_{Wx(T)}", new=r"M_{Wx(r)}", count=1,
               reason="M_Wx(r), the spindle's moment about x_r (text after (40)): " + _R_SUB,
               alternative_reading=_R_SUB_ALT, transcription="spelling"),
        OcrFix(name="N-term-closing-brace", category="bracket", dimensional=True,
               old="\\sin \\sigma \\right\\} \\\\\n& \\quad + C", new="\\sin \\sigma \\right\\} \\right\\} \\\\\n& \\quad + C",
               count=1, reason="The N term opens N \\left\\{ (line 476) and never closes it before + C: the brace "
               "closing it at the end of line 481 was lost.",
               alternative_transform=rewrite(("\\cos \\sigma \\right\\} \\\\\n& \\quad + \\left(\\Delta_u - d''",
                                              "\\cos \\sigma \\right\\} \\right\\} \\\\\n& \\quad + \\left(\\Delta_u - d''")),
               alternative_reading="the lost brace at the other line end where a product of the N term ends, line "
               "478: N then multiplies its first product only, the second (Δ_u - d''[...]) × {...} standing alone"),
        _join(80),
    ),
    errata=(_INERTIA_37,),
    note="About the x_r-parallel axis through K: each force's moment is u (arm × F)_x, the arm from K to its point of "
         "action (N at E'', C and R at E''', S_C at E*), plus the spindle's u M_Wx(r) and the gyro moments.  "
         "The arms put K at E' - Δ_u y_r + r_e z_r: K's y_r coordinate is y'_e(r) - Δ_u, where the sentence "
         "before (37) says y_k(r) = y'_e(r).  The printed (37)-(39) use the arm Δ_u throughout, and K on the "
         "rim's axis needs it (E' is E moved by Δ_u along y_r, (30)); the sentence's y_k(r) = y'_e(r) holds only "
         "with the tyre's lateral deformation left out.",
)

_C_HEADING_38 = Erratum(
    form="C", correction=rewrite((r"\left\{ \cos \alpha \cos \varphi \sin \theta_W - \cos \alpha \sin \psi \sin \varphi "
                                  r"+ \sin \alpha \cos \psi \right\} \cos \theta_W",
                                  r"\left\{ \cos \alpha \cos \varphi \sin \theta_W - (\cos \alpha \sin \psi \sin \varphi "
                                  r"+ \sin \alpha \cos \psi) \cos \theta_W \right\}")), count=1,
    describe="u {cos α cos φ sin θ_W - cos α sin ψ sin φ + sin α cos ψ} cos θ_W -> u {cos α cos φ sin θ_W - (cos α sin "
    "ψ sin φ + sin α cos ψ) cos θ_W}: two parentheses placed and the brace closed after cos θ_W",
    explanation="The x_r component of C's direction is u{cos α cos φ sin θ_W - (cos α sin ψ sin φ + sin α cos ψ) cos θ_W}, "
    "as (24) prints it and the same term of (39).  The print (line 528) has no parentheses and closes the brace "
    "before cos θ_W: as it stands a legible, well-formed factor (it parses; its comparison fails) in which the sin α "
    "cos ψ term has the other sign and cos θ_W multiplies the whole brace (at ψ = φ = θ_W = 0 the factor is +sin α "
    "printed, -sin α corrected).  Placing two parentheses and moving a brace that stands where it can stand changes "
    "the mathematics: an erratum with its corrected form, not an OCR fix.  The kernels use the derivation.",
    ocr_possible="the OCR loses and misplaces brackets throughout (36)-(39) (the delimiter fixes of these displays), "
    "so two parentheses it lost and a brace it set early give the same text as a typesetter's")

EQ38 = Printed(
    number=38,
    verdict="erratum",
    title="rotation of the wheel about its spin axis y_r",
    blocks=_B38, lines=_L38,
    forms=_term_forms(38, spindle=False),
    fixes=(
        OcrFix(name="left-side-angle-y", category="glyph", old=r"\ddot{\psi}_{\mathcal{D}}^*(T)", new=r"\ddot{\varphi}^*_{y(r)}",
               count=1, reason=_ANGLE.format(axis="y_r (the spin axis)", a="y", printed=r"\ddot{\psi}_{\mathcal{D}}^*(T)"),
               alternative=r"\ddot{\varphi}^*_{z(r)}",
               alternative_reading="the damaged axis subscript 𝒟 (no axis letter) read as z, the axis (37) and (39) "
               "print in this place (ψ and (T) read as φ and (r), as there): φ̈*_z, the angular acceleration about "
               "z_r, against the spin axis y_r that the heading of (38) names"),
        OcrFix(name="gyro-steering-moment", category="glyph", old="M_a", new=r"M_\alpha", count=1, reason=_M_ALPHA,
               alternative_reading=_M_ALPHA_ALT, transcription="spelling"),
        OcrFix(name="gyro-steering-cosine-y", category="subscript", old=r"\mu_{M\alpha(T)}", new=r"\mu_{M\alpha(r)}",
               count=1, reason="μ_Mα(r), the y_r direction cosine of M_α (43): " + _R_SUB, alternative_reading=_R_SUB_ALT,
               transcription="spelling"),
        OcrFix(name="gyro-rolling-cosine-y", category="subscript", old=r"\mu_{M\psi(T)}", new=r"\mu_{M\psi(r)}",
               count=1, reason="μ_Mψ(r), the y_r direction cosine of M_ψ (48): " + _R_SUB, alternative_reading=_R_SUB_ALT,
               transcription="spelling"),
        OcrFix(name="C-term-early-brace", category="bracket", dimensional=True, old="\\cos \\theta_W \\right] \\right\\}\n\\end{aligned}$$",
               new="\\cos \\theta_W \\right]\n\\end{aligned}$$", count=1,
               reason="The C term's brace is closed at the page break (line 522) after its first product, so its "
               "second product (lines 526-528) would stand outside the factor C; the term ends at line 528, where "
               "the brace closes again.",
               alternative_transform=rewrite(("\\cos \\theta_W \\left. \\right\\} \\\\\n& + R",
                                              "\\cos \\theta_W \\left. \\\\\n& + R")),
               alternative_reading="the brace closed where it is printed, at line 522 after the term's first product, "
               "and the lone brace at line 528 (\\left. \\right\\}) the stray one: C then multiplies its first "
               "product only, the second (r_e - d'''[...]) × u {...} standing alone"),
        _join(58),
    ),
    errata=(_C_HEADING_38,),
    note="About the spin axis y_r: no spindle moment (the bearing turns freely; friction and brake torques are "
         "omitted, text after (40)); the gyro moments' y_r cosines are 0 by (43), (48).",
)

EQ39 = Printed(
    number=39,
    verdict="verified-after-ocr-fix",
    title="rotation of the wheel about the z_r-parallel axis through K",
    blocks=_B39, lines=_L39,
    forms=_term_forms(39, spindle=True),
    fixes=(
        OcrFix(name="left-side-angle-z", category="glyph", old=r"\ddot{\psi}_{z(T)}^*", new=r"\ddot{\varphi}^*_{z(r)}",
               count=1, reason=_ANGLE.format(axis="z_r", a="z", printed=r"\ddot{\psi}_{z(T)}^*"),
               alternative_reading="none: the starred angles with a frame subscript are the φ* of the text after "
               "(39); ψ, the body's roll, has no starred or subscripted form; the subscript z and the heading of (39) "
               "agree on the axis z_r",
               transcription="spelling"),
        OcrFix(name="gyro-steering-cosine-z", category="subscript", old=r"\nu_{M\alpha(x)}", new=r"\nu_{M\alpha(r)}",
               count=1, reason="ν_Mα(r), the z_r direction cosine of M_α (43), its (r) printed (x).",
               alternative_reading="none: read as the body frame xyz's (a subscript names the frame, the text after "
               "(10)), ν_Mα(x) would be M_α's z cosine in xyz, which the paper does not give (only the wheel frame's, "
               "(43)); " + _R_SUB_ALT[6:], transcription="spelling"),
        OcrFix(name="gyro-rolling-cosine-z", category="glyph", old=r"\nu_{M\phi(x)}", new=r"\nu_{M\psi(r)}",
               count=1, reason=_M_PSI + "  Its subscript (x) is (r) misread, as in ν_Mα(x) beside it.",
               alternative=r"\nu_{M\psi}",
               alternative_reading="the subscript (x) read in the paper's notation (the text after (10): a subscript "
               "names the frame) as the body frame xyz's: ν_Mψ, M_ψ's z cosine in xyz of (47), not in the wheel "
               "frame of (48)"),
        OcrFix(name="gyro-steering-moment", category="glyph", old="M_a", new=r"M_\alpha", count=1, reason=_M_ALPHA,
               alternative_reading=_M_ALPHA_ALT, transcription="spelling"),
        OcrFix(name="gyro-rolling-moment", category="glyph", old=r"M_\phi", new=r"M_\psi", count=1, reason=_M_PSI,
               alternative_reading=_M_PSI_ALT, transcription="spelling"),
        OcrFix(name="spindle-moment-z", category="subscript", old=r"M_{Wz(x)}", new=r"M_{Wz(r)}", count=1,
               reason="M_Wz(r), the spindle's moment about z_r (text after (40)), its (r) printed (x).",
               alternative=r"M_{Wx(r)}",
               alternative_reading="M_{Wz(x)} read as the text after (40) lists it, 'M_{Wz(x)}, M_{Wz(z)}: the x, z "
               "components': the x component M_Wx(r)"),
        _delta_u(4),
        OcrFix(name="C-term-bracket-across-the-page", category="bracket",
               old=r"\sin \theta_W \right. \left. \right\}", new=r"\sin \theta_W \right. \left.",
               count=1, reason="C's second direction factor [{...} sin θ_W + {...} cos θ_W] runs across the page "
               "break (lines 556, 560): the brace at line 556 closes the term in mid-bracket; the bracket and the term "
               "close at line 560.",
               alternative_reading="none: the brace at line 556 cannot close the term: line 560 goes on with the "
               "term's bracket (+ {...} cos θ_W) and closes the term itself (\\Big\\}), so with the brace kept the "
               "term has one closing brace too many, and no other place takes it", transcription="delimiter"),
        OcrFix(name="C-term-closing-bracket", category="bracket", dimensional=True, old=r"\cos \theta_W \Big\} \\",
               new=r"\cos \theta_W \right] \right\} \\", count=1,
               reason="Line 560 closes C's direction bracket and the C term: the OCR kept one \\Big\\} of the two "
               "delimiters ], }.",
               alternative_transform=rewrite(
                   (r"\sin \theta_W \right. \left.", r"\sin \theta_W \right] \right. \left."),
                   (r"\cos \theta_W \Big\} \\", r"\cos \theta_W \right\} \\")),
               alternative_reading="the one delimiter kept, \\Big\\}, read as the term's brace, and the bracket "
               "closed at the other place it can close, line 556 (the \\right. there read as ]): the product "
               "{...} cos θ_W of line 560 then stands outside the bracket that -d''' {...} multiplies"),
        OcrFix(name="R-term-closing-brace", category="bracket", dimensional=True,
               old="\\sin \\theta_W \\right] \\\\\n+ S_C &", new="\\sin \\theta_W \\right] \\right\\} \\\\\n+ S_C &",
               count=1, reason="The R term opens R \\left\\{ (line 561) and the brace closing it before + S_C "
               "(line 566) was lost.",
               alternative_transform=rewrite(("\\sin \\theta_W \\right\\} \\\\\n& - d''' \\left\\{ \\cos \\alpha \\cos \\varphi \\cos \\theta_W",
                                              "\\sin \\theta_W \\right\\} \\right\\} \\\\\n& - d''' \\left\\{ \\cos \\alpha \\cos \\varphi \\cos \\theta_W")),
               alternative_reading="the lost brace at the other line end where a product of the R term ends, line "
               "563: R then multiplies its first product only, the second -d''' {...} × [...] standing alone"),
        OcrFix(name="S_C-term-closing-brace", category="bracket", dimensional=True,
               old="\\cos \\alpha_R \\right] \\\\\n& + u(l, r) M", new="\\cos \\alpha_R \\right] \\right\\} \\\\\n& + u(l, r) M",
               count=1, reason="The S_C term opens S_C \\left\\{ (line 567) and the brace closing it before the "
               "spindle moment (line 572) was lost.",
               alternative_transform=rewrite(("\\cos \\alpha_R \\right\\} \\\\\n& - d^*",
                                              "\\cos \\alpha_R \\right\\} \\right\\} \\\\\n& - d^*")),
               alternative_reading="the lost brace at the other line end where a product of the S_C term ends, line "
               "569: S_C then multiplies its first product only, the second -d* {...} × [...] standing alone"),
        _join(50),
    ),
    note="About the z_r-parallel axis through K, with J'_W (a diameter's inertia) as the text after (39) defines it.",
)

EQ40 = Printed(
    number=40,
    verdict="unstated-approximation",
    title="the wheel's rotation angles φ*_x, φ̇*_y, φ*_z",
    blocks=_B40, lines=_L40,
    forms=(("phi_star_x", r"\\varphi_\{x\(x\)\}\^\* = (.*?), \\quad"),
           ("phi_star_y_dot", r"\\dot\{\\varphi\}_\{y\(x\)\}\^\* = (.*?), \\quad"),
           ("phi_star_z", r"\\varphi_\{z\(x\)\}\^\* = (.*?) \\tag\{40\}")),
    note="Rotation angles about stationary axes through K parallel to x_r, y_r, z_r (text after (39)), in one "
         "physical sense on both wheels (right-hand about the own axis in space): the camber, the spin and the heading.  "
         "(39) takes φ̈*_z for the wheel's angular acceleration about z_r; but even with no roll or pitch the rate of "
         "the printed φ*_z is not the wheel's rate of turn about z_r, ω·z_r = ḣ cos σ (h = α + θ): it differs from it by "
         "sin σ cos h (σ̇ sin h + ḣ sin σ cos σ cos h) / (1 - sin²σ cos²h) = σ σ̇ sin h cos h + ḣ σ² cos²h + O(σ³), zero "
         "at σ = 0 and of second order in the camber and its rate together, of either sign where the camber changes "
         "(σ̇ ≠ 0).  With the camber constant it exceeds it by the fraction sin²σ cos²h / (1 - sin²σ cos²h) of ω·z_r, "
         "which the cross-check heading_rate_is_the_rate_of_turn_about_z_r_to_first_order_only measures over (40)'s "
         "domain and at a small camber, each row naming the σ it was measured at.",
)

RECORDS = (EQ37, EQ38, EQ39, EQ40)
