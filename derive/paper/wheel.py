"""Printed records of §4.1: the road forces, the tyre and the points of action, Newton's law for the
wheel, (23)-(36).

Each block is the OCR text verbatim (``lines``: where each block stands in ``irie-ueda-1967.txt``),
one line of the paper each.  Forms: ``x``, ``y``, ``z`` the wheel-frame components of a vector or
point, ``value`` a scalar, ``relation`` a printed equation that holds on the derived solution.

The multi-line displays break one expression over lines: a bracket closed by ``\\right.`` at a line's
end and reopened by ``\\left.`` on the next (the parser refuses that pair, read literally it would be a
product of two groups).  ``REJOIN`` puts each such expression on one line again, signs kept, with no
glyph changed; it is recorded as a layout fix so that nothing is done to the text unnamed.
"""
from __future__ import annotations

import re

from derive.paper import join_display, Erratum, OcrFix, Printed, rewrite

# A line break inside one expression: any \right. before it, the break (or the display break of (36)),
# then the alignment marks, and the next line's \left. marks around the sign or = it continues with.
_BREAK = re.compile(r"((?:\s*\\right\.)*)\s*(\\\\|\$\$\s*\$\$\\begin\{aligned\})((?:\s|&|\\quad)*)"
                    r"((?:\\left\.\s*|[-+=]\s*)*)")


def _rejoin(text: str) -> tuple[str, int]:
    """Each continuation line joined to the line before; a break before a new row (a left-hand side)
    is kept.  Returns the text and the number of lines joined."""
    joined = 0

    def join(m):
        nonlocal joined
        if not m.group(4):
            return m.group(0)  # the next row of the display, not a continuation
        joined += 1
        # the line ends are kept (the report shows the text line by line), the sign begins the next line
        return " " + "\n" * m.group(0).count("\n") + " ".join(re.findall(r"[-+=]", m.group(4))) + " "

    return _BREAK.sub(join, text), joined


def rejoin(count: int) -> OcrFix:
    """join_display, each continuation line joined to the one before (a break before a new row kept)."""
    return join_display(count, lines=_rejoin)


def _transform(pattern: str, repl: str):
    """A regular-expression rewrite as a fix's transform; its count is the number of rewrites."""
    def transform(text: str) -> tuple[str, int]:
        return re.subn(pattern, repl, text)
    return transform


# 𝒜 (\mathcal{A}) for Δ: why it has no other reading
_A_NAMES = ("a calligraphic A names no quantity of the paper (A is the lower ball joint, a the distance of (12), and "
            "neither takes the subscript u or v); the subscripts u, v are legible, and Δ_u, Δ_v are the only "
            "quantities of §4.1 with them")

_WHEEL_SUBSCRIPT = ("The wheel-frame subscript (r) printed (T), as throughout (24)-(26), (33)-(39) (the symbol "
                    "table's rows for these components); it renames the left-hand sides only.")
_NO_T_ROW = ("none: the labels name the forms' force in the wheel frame; the paper has no frame (T), and the table "
             "has these forces' components in no other frame, so the damaged subscript reads as no other quantity")

# \phi in (23): the roll angle ψ.
_PHI_IN_23 = ("The bare ϕ of (23) is the roll ψ, 8 times: the third column of (7), N's direction z_R in the wheel "
              "frame, carries ψ in exactly these places (-cos α cos ψ sin φ + sin α sin ψ, ...), and (27), (28), "
              "(34)-(36) print the same N terms with \\psi.  The pitch is \\varphi throughout (23).")

_LABEL_NOTE = ("The label printed under (24) and under (25) is '(at E'')', the point of action of N; but (32) and "
               "(37)-(39) put C and R at E''', behind E' by the pneumatic trail d''' (Fig. 16 and the symbol "
               "table: C, R act at E'''), while N acts at E'' (d''), S_C at E* (d*).  The label disagrees with the "
               "rest of the paper; whether the print or the OCR lost a prime only the scan can tell.  The model "
               "and the kernels follow (32) and (37)-(39): C and R at E'''.  (The label does not enter the "
               "comparison of the components.)")


def _components(lhs: str, last: str = r"\\end\{aligned\}") -> tuple[tuple[str, str], ...]:
    """The x, y, z forms of a display whose rows are '<lhs with x/y/z> &= ... \\\\' (the last row ends
    at ``last``)."""
    return tuple((c, re.escape(lhs.format(c)) + r" &= (.*?)" + (r" \\\\" if c != "z" else r"\s*" + last))
                 for c in "xyz")


EQ23 = Printed(
    number=23,
    verdict="verified-after-ocr-fix",
    title="the road reaction N in the wheel frame",
    blocks=(
        r"""$$\left. \begin{aligned} N_{x(r)} &= N(-\cos \alpha \cos \phi \sin \varphi + \sin \alpha \sin \phi) \\ N_{y(r)} &= N \{ u(l, r) (\sin \alpha \cos \phi \sin \varphi + \cos \alpha \sin \phi) \cos \sigma - \sin \sigma \cos \phi \cos \varphi \} \\ N_{z(r)} &= N \{ u(l, r) (\sin \alpha \cos \phi \sin \varphi + \cos \alpha \sin \phi) \sin \sigma + \cos \sigma \cos \phi \cos \varphi \} \end{aligned} \right\} \quad (23)$$""",
        r"""(at E'')""",
    ),
    lines=(322, 324),
    forms=_components("N_{{{}(r)}}"),
    fixes=(
        OcrFix(name="roll-psi-printed-phi", category="glyph", old=r"\phi", new=r"\psi", count=8, reason=_PHI_IN_23,
               alternative=r"\varphi", alternative_reading="the bare ϕ read as the pitch φ (\\varphi), the other "
               "angle this glyph is printed for (in (12), (14))"),
    ),
    note="N along the road normal z_R, (0, 0, N) in road axes, carried into the wheel frame by (7): the third "
         "column of (7) times N.  Label '(at E'')': N acts at E'' (31).",
)

EQ24 = Printed(
    number=24,
    verdict="verified-after-ocr-fix",
    title="the cornering force C in the wheel frame",
    blocks=(
        r"""$$\begin{aligned}""",
        r"""C_{x(T)} &= C \left\{ -\cos \alpha \cos \varphi \sin \theta_W + (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \cos \theta_W \right\} \\""",
        r"""C_{y(T)} &= C \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \sin \theta_W \right. \\""",
        r"""&\quad \left. - \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \cos \theta_W \right] \\""",
        r"""C_{z(T)} &= C \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \sin \theta_W \right. \\""",
        r"""&\quad \left. - \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \cos \theta_W \right]""",
        r"""\end{aligned} \tag{24}$$""",
        r"""(at E'')""",
    ),
    lines=(336, 337, 338, 339, 340, 341, 342, 344),
    forms=_components("C_{{{}(r)}}"),
    fixes=(
        OcrFix(name="wheel-subscript-r", category="subscript", old="(T)}", new="(r)}", count=3,
               reason=_WHEEL_SUBSCRIPT, alternative_reading=_NO_T_ROW, transcription="label"),
        rejoin(2),
    ),
    note="C in the road plane normal to the contact centre's travel θ_W, positive to the vehicle's left on both "
         "wheels: C (-sin θ_W, u cos θ_W, 0) in road axes, carried by (7).  " + _LABEL_NOTE,
)

EQ25 = Printed(
    number=25,
    verdict="verified-after-ocr-fix",
    title="the road resistance R in the wheel frame",
    blocks=(
        r"""$$\begin{aligned}""",
        r"""R_{x(T)} &= R \left\{ -\cos \alpha \cos \varphi \cos \theta_W - (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \sin \theta_W \right\} \\""",
        r"""R_{y(T)} &= R \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \cos \theta_W \right. \\""",
        r"""&\quad \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \\""",
        r"""R_{z(T)} &= R \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \cos \theta_W \right. \\""",
        r"""&\quad \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right]""",
        r"""\end{aligned} \tag{25}$$""",
        r"""(at E'')""",
    ),
    lines=(346, 347, 348, 349, 350, 351, 352, 354),
    forms=_components("R_{{{}(r)}}"),
    fixes=(
        OcrFix(name="wheel-subscript-r", category="subscript", old="(T)}", new="(r)}", count=3,
               reason=_WHEEL_SUBSCRIPT, alternative_reading=_NO_T_ROW, transcription="label"),
        rejoin(2),
    ),
    note="R against the travel θ_W: -R (cos θ_W, u sin θ_W, 0) in road axes, carried by (7).  " + _LABEL_NOTE,
)

EQ26 = Printed(
    number=26,
    verdict="verified-after-ocr-fix",
    title="the camber thrust S_C in the wheel frame",
    blocks=(
        r"""$$\begin{aligned}""",
        r"""S_{C_x(T)} &= S_C \left\{ -\cos \alpha \cos \varphi \sin \alpha_R + (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \cos \alpha_R \right\} \\""",
        r"""S_{C_y(T)} &= S_C \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \sin \alpha_R \right. \\""",
        r"""&\quad \left. - \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \cos \alpha_R \right] \\""",
        r"""S_{C_z(T)} &= S_C \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \sin \alpha_R \right. \\""",
        r"""&\quad \left. - \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \cos \alpha_R \right]""",
        r"""\end{aligned} \tag{26}$$""",
        r"""(at E^*)""",
    ),
    lines=(356, 357, 358, 359, 360, 361, 362, 364),
    forms=_components("S_{{C{}(r)}}"),
    fixes=(
        OcrFix(name="wheel-subscript-r", category="subscript", transform=_transform(r"S_\{C_([xyz])\(T\)\}",
                                                                                    r"S_{C\1(r)}"), count=3,
               describe="S_{C_x(T)} -> S_{Cx(r)}, and for y, z",
               reason=_WHEEL_SUBSCRIPT + "  The component letter is printed as a second subscript of C.",
               alternative_reading=_NO_T_ROW, transcription="label"),
        rejoin(2),
    ),
    note="S_C in the road plane normal to the wheel's ground heading α_R, positive to the vehicle's left on both "
         "wheels: S_C (-sin α_R, u cos α_R, 0) in road axes, carried by (7).  Label '(at E^*)': S_C acts at E* "
         "(33), (37)-(39).",
)

_K_T = ("The tyre's stiffnesses are one pair k_Tu, k_Tv (the text after (28): 横剛性, 縦剛性), printed k_{T_u} "
        "in (27), k_{rv} in (28) and k_{rw}, k_{rv} in the text: the subscript's case and letter, not mathematics.")

EQ27 = Printed(
    number=27,
    verdict="verified-after-ocr-fix",
    title="the tyre's lateral deformation Δ_u",
    blocks=(
        r"""$$\begin{aligned}""",
        r"""\Delta_u &= \frac{1}{k_{T_u}} \left(N \left\{ u(l, r) (\sin \alpha \cos \psi \sin \varphi + \cos \alpha \sin \psi) \cos \sigma - \sin \sigma \cos \psi \cos \varphi \right\} \right. \\""",
        r"""&\quad + C \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \sin \theta_W \right. \\""",
        r"""&\quad \left. - \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \cos \theta_W \right] \\""",
        r"""&\quad + R \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \cos \theta_W \right. \\""",
        r"""&\quad \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \\""",
        r"""&\quad + S_C \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \sin \alpha_R \right. \\""",
        r"""&\quad \left. - \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \cos \alpha_R \right] \Big) \tag{27}""",
        r"""\end{aligned}$$""",
    ),
    lines=(368, 369, 370, 371, 372, 373, 374, 375, 376),
    forms=(("value", r"\\Delta_u &= (.*?) \\tag\{27\}"),),
    fixes=(
        OcrFix(name="lateral-stiffness-k_Tu", category="subscript", old="k_{T_u}", new="k_{Tu}", count=1, reason=_K_T,
               alternative_reading="none: k_{T_u} is k_Tu with its u set as a subscript of the T, a nesting that "
               "names nothing else (the paper's one lateral stiffness of the tyre)", transcription="spelling"),
        rejoin(6),
    ),
    note="The sum of the y_r components (23)-(26) of the four road forces over the lateral stiffness: the tyre a "
         "spring between the rim and the contact patch.",
)

EQ28 = Printed(
    number=28,
    verdict="verified-after-ocr-fix",
    title="the tyre's vertical deformation Δ_v",
    blocks=(
        r"""$$\begin{aligned}""",
        r"""\mathcal{A}_v = & \frac{1}{k_{rv}} \left(N \left\{ u(l, r) (\sin \alpha \cos \psi \sin \varphi + \cos \alpha \sin \psi) \sin \sigma + \cos \sigma \cos \psi \cos \varphi \right\} \right. \\""",
        r"""& + C \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \sin \theta_W \right. \\""",
        r"""& - \left. \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \cos \theta_W \right] \\""",
        r"""& + R \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \cos \theta_W \right. \\""",
        r"""& + \left. \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \\""",
        r"""& + S_C \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \sin \alpha_R \right. \\""",
        r"""& - \left. \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \cos \alpha_R \right] \Big) \quad (28)""",
        r"""\end{aligned}$$""",
    ),
    lines=(378, 379, 380, 381, 382, 383, 384, 385, 386),
    forms=(("value", r"\\Delta_v = (.*?) \\quad \(28\)"),),
    fixes=(
        OcrFix(name="deformation-Delta_v", category="glyph", old=r"\mathcal{A}_v", new=r"\Delta_v", count=1,
               reason="Δ_v (縦変形量, the text before (27)) printed as a calligraphic A, as in (29), (30).",
               alternative_reading="the label read as Δ_u, the tyre's lateral deformation of (27), the other Δ of "
               "§4.1 (a calligraphic A names no quantity of the paper, and the subscript, u or v one stroke apart, "
               "alone tells the two Δ apart): (28)'s right side set against (27)'s derivation", label_as=27),
        OcrFix(name="vertical-stiffness-k_Tv", category="subscript", old="k_{rv}", new="k_{Tv}", count=1, reason=_K_T,
               alternative_reading="none: k_{rv} names nothing (no stiffness of the paper but the tyre's pair "
               "k_Tu, k_Tv, which the text also prints k_{rw}, k_{rv})", transcription="spelling"),
        rejoin(6),
    ),
    note="The sum of the z_r components (23)-(26) of the four road forces over the vertical stiffness.",
)

EQ29 = Printed(
    number=29,
    verdict="definition",
    title="the effective radius r_e",
    blocks=(
        r"""$$r_e = r - \mathcal{A}_v \quad (29)$$""",
    ),
    lines=(390,),
    forms=(("value", r"r_e = (.*?) \\quad \(29\)"),),
    fixes=(
        OcrFix(name="deformation-Delta_v", category="glyph", old=r"\mathcal{A}_v", new=r"\Delta_v", count=1,
               reason="Δ_v printed as a calligraphic A, as in (28), (30).",
               alternative_reading="none: " + _A_NAMES + "", transcription="spelling"),
    ),
    note="A definition: the unloaded radius r less the tyre's vertical deformation Δ_v (28).",
)

_A_FOR_DELTA = "none: " + _A_NAMES + ""

EQ30 = Printed(
    number=30,
    verdict="verified-after-ocr-fix",
    title="the contact centre E' of the deformed tyre",
    blocks=(
        r"""$$\left. \begin{aligned}""",
        r"""x'_e &= x_e - u(l, r) (\mathcal{A}_u \cos \sigma + \mathcal{A}_v \sin \sigma) \sin \alpha \\""",
        r"""y'_e &= y_e + (\mathcal{A}_u \cos \sigma + \mathcal{A}_v \sin \sigma) \cos \alpha \\""",
        r"""z'_e &= z_e - (\mathcal{A}_u \sin \sigma - \mathcal{A}_v \cos \sigma)""",
        r"""\end{aligned} \right\} \quad (30)$$""",
    ),
    lines=(394, 395, 396, 397, 398),
    forms=(("x", r"x'_e &= (.*?) \\\\"), ("y", r"y'_e &= (.*?) \\\\"), ("z", r"z'_e &= (.*?)\s*\\end\{aligned\}")),
    fixes=(
        OcrFix(name="deformation-Delta_u", category="glyph", old=r"\mathcal{A}_u", new=r"\Delta_u", count=3,
               reason="Δ_u (横変形量, (27)) printed as a calligraphic A; the text before (30) names Δ_u, Δ_v.",
               alternative_reading=_A_FOR_DELTA, transcription="spelling"),
        OcrFix(name="deformation-Delta_v", category="glyph", old=r"\mathcal{A}_v", new=r"\Delta_v", count=3,
               reason="Δ_v (縦変形量, (28)) printed as a calligraphic A, as in (28), (29).",
               alternative_reading=_A_FOR_DELTA, transcription="spelling"),
    ),
    note="E' = E + Δ_u ŷ_r + Δ_v ẑ_r: E, the wheel's lowest point with the tyre undeformed, moved by the "
         "deformations along the wheel frame's y_r and z_r, the second and third rows of (4) (Fig. 5).",
)

_TRAVEL = "t_W, the road-plane unit vector along the travel θ_W in the wheel frame (the x_r... of (7) times (cos θ_W, u sin θ_W, 0))"
_E_PRIME_RHS = ("The right-hand sides start from the deformed contact centre E' in the wheel frame, x'_{e(r)} (the "
                "text before (37) writes x_{k(r)} = x'_e(r)); the OCR doubled the prime into the subscript of E''/E'''.")
_E_PRIME_XYZ = ("the point E, x_e, y_e, z_e (30), the rows spelled like it without the prime and the (r): the text "
                "after (33) says d'', d''', d* are measured from E (E, undeformed and in xyz, instead of E' in the "
                "wheel frame)")


# ψ (roll) printed where the pitch φ is meant, in (33), (34): legible, but the OCR confuses the two here
_PSI_FOR_PHI = ("the OCR confuses φ (pitch), ϕ and ψ (roll) in this text: it prints ϕ for ψ eight times in (23) and "
                "for both angles in (12), (14), so a φ it read as ψ cannot be excluded")


EQ31 = Printed(
    number=31,
    verdict="verified-after-ocr-fix",
    title="the point of action E'' of N",
    blocks=(
        r"""$$\left. \begin{aligned}""",
        r"""x'_{e''}(r) &= x'_{e''(r)} + d'' \left\{ \cos \alpha \cos \varphi \cos \theta_W + (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \sin \theta_W \right\} \\""",
        r"""y'_{e''}(r) &= y'_{e''(r)} - d'' \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \cos \theta_W \right. \\""",
        r"""& \quad \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \\""",
        r"""z'_{e''}(r) &= z'_{e''(r)} - d'' \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \cos \theta_W \right. \\""",
        r"""& \quad \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right]""",
        r"""\end{aligned} \right\} \quad (31)$$""",
    ),
    lines=(402, 403, 404, 405, 406, 407, 408),
    forms=_components("{}_{{e''(r)}}"),
    fixes=(
        OcrFix(name="point-E2-left-side", category="subscript", old="'_{e''}(r) &=", new="_{e''(r)} &=", count=3,
               reason="The left-hand sides are E'' in the wheel frame, x_{e''(r)}; the OCR added a prime and moved "
               "(r) out of the subscript.",
               alternative_reading="the label x'_{e''}(r) read with its three primes together, x_{e'''(r)}: E''', "
               "the point of action of C and R (32), a row of the table: (31)'s right sides set against (32)'s "
               "derivation", label_as=32),
        OcrFix(name="contact-centre-E-prime-right-side", category="subscript", old="'_{e''(r)}", new="'_{e(r)}",
               count=3, reason=_E_PRIME_RHS, alternative="_e", alternative_reading=_E_PRIME_XYZ),
        rejoin(3),
    ),
    note="E'' = E' + d'' t_W: d'' ahead of E' along the contact centre's travel θ_W (N acts ahead of the "
         "contact centre).  The text after (33) says d'', d''', d* are measured from E; (31)-(33) add them to E'.",
)

EQ32 = Printed(
    number=32,
    verdict="verified-after-ocr-fix",
    title="the point of action E''' of C and R",
    blocks=(
        r"""$$\left. \begin{aligned}""",
        r"""x'_{e'''}(r) &= x'_{e'''}(r) - d''' \left\{ \cos \alpha \cos \varphi \cos \theta_W + (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \sin \theta_W \right\} \\""",
        r"""y'_{e'''}(r) &= y'_{e'''}(r) + d''' \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \cos \theta_W \right. \\""",
        r"""& \quad \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \\""",
        r"""z'_{e'''}(r) &= z'_{e'''}(r) + d''' \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \cos \theta_W \right. \\""",
        r"""& \quad \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right]""",
        r"""\end{aligned} \right\} \quad (32)$$""",
    ),
    lines=(410, 411, 412, 413, 414, 415, 416),
    forms=_components("{}_{{e'''(r)}}"),
    fixes=(
        OcrFix(name="point-E3-left-side", category="subscript", old="'_{e'''}(r) &=", new="_{e'''(r)} &=", count=3,
               reason="The left-hand sides are E''' in the wheel frame, x_{e'''(r)}; the OCR added a prime and moved "
               "(r) out of the subscript.",
               alternative_reading="none: the labels name E''' in the wheel frame; read with all four primes "
               "together the point would be E'''', which the paper does not have, so the damaged label reads as no "
               "other quantity", transcription="label"),
        OcrFix(name="contact-centre-E-prime-right-side", category="subscript",
               transform=_transform(r"(?<== )([xyz])'_\{e'''\}\(r\)", r"\1'_{e(r)}"), count=3,
               describe="x'_{e'''}(r) -> x'_{e(r)} on the right-hand sides, and for y, z",
               reason=_E_PRIME_RHS + "  (32) prints the right-hand side exactly like the left.",
               alternative_transform=_transform(r"(?<== )([xyz])'_\{e'''\}\(r\)", r"\1_e"),
               alternative_reading=_E_PRIME_XYZ),
        rejoin(3),
    ),
    note="E''' = E' - d''' t_W: d''' behind E' along the travel (the pneumatic trail; C and R act there, as "
         "(37)-(39) use).",
)

EQ33 = Printed(
    number=33,
    verdict="erratum",
    title="the point of action E* of S_C",
    blocks=(
        r"""$$\left. \begin{aligned}""",
        r""" x_e^*(r) &= x_e'(r) - d^* \left\{ \cos \alpha \cos \psi \cos \alpha_R + (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \sin \alpha_R \right\} \\""",
        r""" y_e^*(r) &= y_e'(r) + d^* \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \cos \alpha_R \right. \\""",
        r""" &\quad \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \sin \alpha_R \right] \\""",
        r""" z_e^*(r) &= z_e'(r) + d^* \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \cos \alpha_R \right. \\""",
        r""" &\quad \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \sin \alpha_R \right]""",
        r""" \end{aligned} \right\} \quad (33)$$""",
    ),
    lines=(418, 419, 420, 421, 422, 423, 424),
    forms=_components("{}_{{e^*(r)}}"),
    fixes=(
        OcrFix(name="point-Estar-left-side", category="subscript", old="_e^*(r) &=", new="_{e^*(r)} &=", count=3,
               reason="The left-hand sides are E* in the wheel frame, x_{e^*(r)}: (r) printed outside the subscript.",
               alternative_reading="none: the labels name E* in the wheel frame, (r) printed outside the subscript; "
               "x_e^* names nothing else (the table has E* in the wheel frame only), so the damaged label reads as no "
               "other quantity", transcription="label"),
        OcrFix(name="contact-centre-E-prime-right-side", category="subscript",
               transform=_transform(r"([xyz])_e'\(r\) ", r"\1'_{e(r)} "), count=3,
               describe="x_e'(r) -> x'_{e(r)}, and for y, z",
               reason="E' in the wheel frame, x'_{e(r)} as in (31), (32): the prime printed after the subscript and "
               "(r) outside it.",
               alternative_transform=_transform(r"([xyz])_e'\(r\) ", r"\1_e "), alternative_reading=_E_PRIME_XYZ),
        rejoin(3),
    ),
    errata=(
        Erratum(form="x", correction=rewrite((r"\cos \alpha \cos \psi \cos \alpha_R",
                                                r"\cos \alpha \cos \varphi \cos \alpha_R")), count=1,
                describe="cos α cos ψ cos α_R -> cos α cos φ cos α_R",
                explanation="The x_r component of the ground heading t_R is cos α cos φ cos α_R + ... (the first "
                "entry of (7), cos α cos φ, as (31), (32) and (26) print it); the print has the roll ψ, a legible "
                "quantity of the table, for the pitch φ.  The change of one legible angle for another is one of the "
                "mathematics: an erratum with its corrected form.  The kernels use the derivation.",
                ocr_possible=_PSI_FOR_PHI),
    ),
    note="E* = E' - d* t_R: d* behind E' along the wheel's ground heading α_R, t_R = (cos α_R, u sin α_R, 0) in "
         "road axes carried by (7).",
)

_LHS_ACCEL = ("The centre of gravity's acceleration, {0}^*_{{k(r)}} as the text after (36) defines it (printed there "
              "{0}_{{k(T)}}^*); here the subscript's (r) printed outside it.")
_LHS_ACCEL_ALT = ("none: {0}_k^*(r) is the acceleration of the text after (36) with its (r) set outside the "
                  "subscript; read apart, (r) would multiply by the tyre radius r a symbol that names nothing "
                  "({0}_k^* alone)")
_NEWTON_NOTE = ("Newton's law for the wheel's centre of gravity in wheel axes: (W_W/g)(a* + (V_F²/ρ) n_W) = N + C + R "
                "+ S_C + (X_r, Y_r, Z_r), with a* the acceleration with gravity's components included (the text "
                "after (36)), n_W the road-plane unit vector to the vehicle's left of the travel θ_W (C's direction) and "
                "ρ the turning radius, positive for a left turn (then V_F²/ρ n_W points to the turn's centre on both "
                "sides); the right-hand side's terms are the components (23)-(26).")
_PITCH_34 = ("The x_r components of C's, R's and S_C's directions, and of the centripetal n_W, carry cos α cos φ (the "
             "first entry of (7), as (24)-(26) print it); ψ printed for the pitch φ.  (N's x_r component, -cos α "
             "cos ψ sin φ + sin α sin ψ, is printed rightly.)")


# cos α cos ψ where C's, R's, S_C's and n_W's x_r components carry cos α cos φ: before sin θ_W, cos θ_W, sin α_R
_PITCH_34_AT = r"\\cos \\alpha \\cos \\psi (?=\\(?:sin|cos) \\(?:theta_W|alpha_R))"


EQ34 = Printed(
    number=34,
    verdict="erratum",
    title="Newton's law for the wheel along x_r",
    blocks=(
        r"""$$\begin{aligned}""",
        r""" & \frac{W_W}{g} \left[\ddot{x}_k^*(r) - \frac{V_F^2}{\rho} \left\{ \cos \alpha \cos \psi \sin \theta_W - (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \cos \theta_W \right\} \right] \\""",
        r""" &= N (-\cos \alpha \cos \psi \sin \varphi + \sin \alpha \sin \psi) \\""",
        r""" &+ C \left\{ -\cos \alpha \cos \psi \sin \theta_W + (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \cos \theta_W \right\} \\""",
        r""" &+ R \left\{ -\cos \alpha \cos \psi \cos \theta_W - (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \sin \theta_W \right\} \\""",
        r""" &+ S_C \left\{ -\cos \alpha \cos \psi \sin \alpha_R + (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \cos \alpha_R \right\} + X_r \quad (34)""",
        r""" \end{aligned}$$""",
    ),
    lines=(432, 433, 434, 435, 436, 437, 438),
    forms=(("relation", r"\\begin\{aligned\}\s*&(.*?) \\quad \(34\)"),),
    fixes=(
        OcrFix(name="acceleration-subscript", category="subscript", old=r"\ddot{x}_k^*(r)", new=r"\ddot{x}^*_{k(r)}",
               count=1, reason=_LHS_ACCEL.format(r"\ddot{x}"), alternative_reading=_LHS_ACCEL_ALT.format(r"\ddot{x}", 34),
               transcription="spelling"),
        rejoin(4),
    ),
    errata=(
        Erratum(form="relation", correction=_transform(_PITCH_34_AT, r"\\cos \\alpha \\cos \\varphi "), count=4,
                describe="cos α cos ψ -> cos α cos φ before sin θ_W (twice: n_W and C), cos θ_W (R) and sin α_R (S_C)",
                explanation=_PITCH_34 + "  The change of one legible angle for another is one of the mathematics: "
                "an erratum with its corrected form.  The kernels use the derivation.",
                ocr_possible=_PSI_FOR_PHI),
    ),
    note=_NEWTON_NOTE,
)

EQ35 = Printed(
    number=35,
    verdict="verified-after-ocr-fix",
    title="Newton's law for the wheel along y_r",
    blocks=(
        r"""$$\begin{aligned}""",
        r""" & \frac{W_W}{g} \left(\ddot{y}_k^*(r) + \frac{V_F^2}{\rho} \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \sin \theta_W \right. \right. \\""",
        r""" & \quad \left. \left. - \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \cos \theta_W \right] \right) \\""",
        r""" &= N \left\{ u(l, r) (\sin \alpha \cos \psi \sin \varphi + \cos \alpha \sin \psi) \cos \sigma - \sin \sigma \cos \psi \cos \varphi \right\} \\""",
        r""" &+ C \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \sin \theta_W \right. \\""",
        r""" & \quad \left. - \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \cos \theta_W \right] \\""",
        r""" &+ R \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \cos \theta_W \right. \\""",
        r""" & \quad \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \\""",
        r""" &+ S_C \left[\left\{ u(l, r) \sin \alpha \cos \sigma \cos \varphi + \sin \sigma \sin \varphi \right\} \sin \alpha_R \right. \\""",
        r""" & \quad \left. - \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma - \sin \sigma \sin \psi \cos \varphi \right\} \cos \alpha_R \right] + Y_r \quad (35)""",
        r""" \end{aligned}$$""",
    ),
    lines=(442, 443, 444, 445, 446, 447, 448, 449, 450, 451, 452),
    forms=(("relation", r"\\begin\{aligned\}\s*&(.*?) \\quad \(35\)"),),
    fixes=(
        OcrFix(name="acceleration-subscript", category="subscript", old=r"\ddot{y}_k^*(r)", new=r"\ddot{y}^*_{k(r)}",
               count=1, reason=_LHS_ACCEL.format(r"\ddot{y}"), alternative_reading=_LHS_ACCEL_ALT.format(r"\ddot{y}", 35),
               transcription="spelling"),
        rejoin(8),
    ),
    note=_NEWTON_NOTE,
)

EQ36 = Printed(
    number=36,
    verdict="verified-after-ocr-fix",
    title="Newton's law for the wheel along z_r",
    blocks=(
        r"""$$\frac{W_W}{g} \left(\ddot{z}_k^*(r) + \frac{V_F^2}{\rho} \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \sin \theta_W \right. \right.$$""",
        r"""$$\begin{aligned}""",
        r"""& - \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \cos \theta_W \Big] \\""",
        r"""= & N \left\{ u(l, r) (\sin \alpha \cos \psi \sin \varphi + \cos \alpha \sin \psi) \sin \sigma + \cos \sigma \cos \psi \cos \varphi \right\} \\""",
        r"""& + C \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \sin \theta_W \right. \\""",
        r"""& \quad \left. - \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \cos \theta_W \right] \\""",
        r"""& + R \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \cos \theta_W \right. \\""",
        r"""& \quad \left. + \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \sin \theta_W \right] \\""",
        r"""& + S_C \left[\left\{ u(l, r) \sin \alpha \sin \sigma \cos \varphi - \cos \sigma \sin \varphi \right\} \sin \alpha_R \right. \\""",
        r"""& \quad \left. - \left\{ u(l, r) (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma + \cos \sigma \sin \psi \cos \varphi \right\} \cos \alpha_R \right] + Z_r \quad (36)""",
        r"""\end{aligned}$$""",
    ),
    lines=(456, 458, 459, 460, 461, 462, 463, 464, 465, 466, 467),
    forms=(("relation", r"\$\$(\\frac\{W_W\}.*?) \\quad \(36\)"),),
    fixes=(
        OcrFix(name="acceleration-subscript", category="subscript", old=r"\ddot{z}_k^*(r)", new=r"\ddot{z}^*_{k(r)}",
               count=1, reason=_LHS_ACCEL.format(r"\ddot{z}"), alternative_reading=_LHS_ACCEL_ALT.format(r"\ddot{z}", 36),
               transcription="spelling"),
        OcrFix(name="lost-closing-parenthesis", category="bracket", dimensional=True, old=r"\cos \theta_W \Big] \\",
               new=r"\cos \theta_W \Big] \Big) \\", count=1,
               reason="The left-hand side opens \\left( before the acceleration and never closes it: the display is "
               "broken in two after its first line (the first closes its brackets with \\right. \\right., the "
               "second reopens only the square one and closes it, \\Big]); the parenthesis closes where (35)'s "
               "does, after the centripetal bracket, before the = sign.",
               alternative_transform=rewrite((r"\ddot{z}^*_{k(r)} + \frac{V_F^2}{\rho}",
                                              r"\ddot{z}^*_{k(r)} \Big) + \frac{V_F^2}{\rho}")),
               alternative_reading="the parenthesis closed at the other place it can close, right after the "
               "acceleration: the mass W_W/g then multiplies the acceleration alone, not the centripetal term"),
        rejoin(8),
    ),
    note=_NEWTON_NOTE + "  The display is printed in two parts (its first line alone), rejoined by the layout fix.",
)

RECORDS = (EQ23, EQ24, EQ25, EQ26, EQ27, EQ28, EQ29, EQ30, EQ31, EQ32, EQ33, EQ34, EQ35, EQ36)
