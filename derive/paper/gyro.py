"""Printed records of §4.2: the gyroscopic moments of a front wheel, (41)-(48).

Each block is the OCR text verbatim (``lines``: where each block stands in ``irie-ueda-1967.txt``).
(45) and (46) are lost from the OCR text with at least a page around them (between lines 632 and 639):
``LOST`` holds what survives and the project's reconstruction of what the gap must hold, the same under both
numbers (which of them was which the text does not tell).
"""
from __future__ import annotations

import re

from derive.paper import chi_for_lambda, join_display, Lost, Notation, OcrFix, Printed

_NESTED = ("none: the component's subscript set as a subscript of the subscript ψ, a nesting that names nothing "
           "else (the text after the line names the components of H_ψ along ξ', ζ')")
_RUNNING_QUOTE = "添字(K)は $x_K y_K z_K$ 座標系をあらわす(以下他座標系についても同様)"
_RUNNING = ("'the subscript (K) denotes the x_K y_K z_K system (and likewise for the other frames)': so x_{(K)}, "
            "y_{(K)}, z_{(K)} of (43) are the running coordinates of the kingpin frame, x_K, y_K, z_K, which the "
            "canonical spellings write without the parentheses (x_{k(K)}, ... being K's own)")


def _running(c, count):
    return Notation(name=f"running-{c}_K", old=f"{c}_{{(K)}}", new=f"{c}_K", count=count, line=210,
                    quote=_RUNNING_QUOTE, means=_RUNNING)


def _join(count, old=r" \\ &\quad "):
    return join_display(count, lines=(re.escape(old), " "))


EQ41 = Printed(
    number=41,
    verdict="verified-after-ocr-fix",
    title="gyroscopic moment M_α from steering: the law and its η component",
    blocks=(
        r"""$$\vec{M}_a = -u(l, r) (\vec{\alpha}_K \times \vec{H}_a) \tag{41}$$""",
        r"""$$M_a = u(l, r) (\dot{\alpha}_{Kz} H_{az} - \dot{\alpha}_{Kz} H_{az})$$""",
    ),
    lines=(587, 591),
    forms=(("value", r"M_a = (u\(l, r\) \(.*?\))\$\$"),),
    fixes=(
        OcrFix(name="first-product-xi-zeta", category="subscript", old=r"(\dot{\alpha}_{Kz} H_{az}",
               new=r"(\dot{\alpha}_{K\xi} H_{\alpha\zeta}", count=1,
               reason="The text after the line defines the components along ξ (normal to the spindle) and ζ (along "
               "it) and Fig. 17 and (42) pair them: the first product is α̇_Kξ H_αζ.  The OCR prints every "
               "subscript ξ and ζ as z (the sentence after it lists 'α̇_Kz, α̇_Kz; H_az, H_az'), and a for α.",
               alternative=r"(\dot{\alpha}_{K\zeta} H_{\alpha\xi}",
               alternative_reading="the other pairing: every z is ξ or ζ, and the first product read as α̇_Kζ H_αξ "
               "(the second as fixed, the two products then cancel; both read so, the pair swapped, the line is "
               "minus (42), off by 2|M_α|)"),
        OcrFix(name="second-product-zeta-xi", category="subscript", old=r"- \dot{\alpha}_{Kz} H_{az})",
               new=r"- \dot{\alpha}_{K\zeta} H_{\alpha\xi})", count=1,
               reason="as for the first product: the second is α̇_Kζ H_αξ (the η component of a cross product of "
               "two vectors of the ξζ plane).",
               alternative=r"- \dot{\alpha}_{K\xi} H_{\alpha\zeta})",
               alternative_reading="the other pairing: the second product read as α̇_Kξ H_αζ (the first as fixed, the "
               "two products then cancel; both read so, the pair swapped, the line is minus (42))"),
    ),
    note="The vector law (line 587, \\vec arrows, not parsed) is the definition of the gyroscopic moment; the "
         "magnitude line after it is its η component, compared here.  -u turns the coordinate formula of the "
         "cross product into the physical product on the right wheel, whose own axes are left-handed.",
)

EQ42 = Printed(
    number=42,
    verdict="verified",
    title="gyroscopic moment M_α from steering: components and magnitude",
    blocks=(
        r"""$$\begin{aligned} \dot{\alpha}_{K\xi} &= \dot{\alpha}_K \sin \varepsilon, & \dot{\alpha}_{K\zeta} &= -\dot{\alpha}_K \cos \varepsilon; \\ H_{a\xi} &= J'_W \dot{\alpha}_K \sin \varepsilon, & H_{a\zeta} &= J_W \{u(l, r) \omega - \dot{\alpha}_K \cos \varepsilon\} \end{aligned}$$""",
        r"""$$M_a = \left\{ J_W \omega - u(l, r) (J_W - J'_W) \dot{\alpha}_K \cos \varepsilon \right\} \dot{\alpha}_K \sin \varepsilon \quad (42)$$""",
    ),
    lines=(604, 608),
    forms=(
        ("alpha_K_dot_xi", r"\\dot\{\\alpha\}_\{K\\xi\} &= (.*?), &"),
        ("alpha_K_dot_zeta", r"\\dot\{\\alpha\}_\{K\\zeta\} &= (.*?); \\\\"),
        ("H_a_xi", r"H_\{a\\xi\} &= (.*?), &"),
        ("H_a_zeta", r"H_\{a\\zeta\} &= (.*?) \\end\{aligned\}"),
        ("value", r"M_a = (.*?) \\quad \(42\)"),
    ),
    note="The components (line 604, before (42)) are those of the steering rate along the kingpin and of the "
         "wheel's angular momentum along ξ and ζ (Fig. 17); the text after (42) says the second term in the "
         "braces is very small (α̇_K ≪ ω, ε near 90°), so M_α ≈ J_W ω α̇_K sin ε (Fig. 18).",
)

EQ43 = Printed(
    number=43,
    verdict="verified-after-ocr-fix",
    title="direction cosines of M_α in the wheel frame",
    blocks=(
        r"""$$-u(l, r) (x_{(K)} - x_{k(K)}) \sin \varepsilon \sin \alpha_K + (y_{(K)} - y_{k(K)}) \sin \varepsilon \cos \alpha_K - (z_{(K)} - z_{k(K)}) \cos \varepsilon = 0$$""",
        r"""$$y_{(K)} = y_{k(K)} + u(l, r) (x_{(K)} - x_{k(K)}) \tan \alpha_K$$""",
        r"""$$\left. \begin{aligned} \lambda_{M_a(T)} &= \left\{ -u(l, r) \sin \alpha \sin \chi \sin \theta_K + \cos \alpha \cos \theta_K \right\} \cos \alpha_K + \sin \alpha \cos \chi \sin \alpha_K \\ \mu_{M_a(T)} &= 0 \\ \nu_{M_a(T)} &= \left\{ -u(l, r) \sin \alpha \sin \sigma \cos \theta_K - (\cos \alpha \sin \sigma \sin \chi - \cos \sigma \cos \chi) \sin \theta_K \right\} \cos \alpha_K \\ &\quad + u(l, r) (\cos \alpha \sin \sigma \cos \chi + \cos \sigma \sin \chi) \sin \alpha_K \end{aligned} \right\} \quad (43)$$""",
    ),
    lines=(614, 618, 622),
    forms=(
        ("relation_plane", r"\$\$(-u\(l, r\) \(x_K .*?) = (0)\$\$"),
        ("relation_line", r"\$\$(y_K) = (y_\{k\(K\)\} \+ u\(l, r\) \(x_K .*?)\$\$"),
        ("lambda", r"\\lambda_\{M_a\(T\)\} &= (.*?) \\\\ \\mu"),
        ("nu", r"\\nu_\{M_a\(T\)\} &= (.*?) \\end\{aligned\}"),
    ),
    fixes=(
        chi_for_lambda(6),
        _join(2),
    ),
    notation=(_running("x", 2), _running("y", 2), _running("z", 1)),
    note="The wheel plane through K in x_K y_K z_K (from (10)), its intersection with the plane through K normal "
         "to the kingpin, and that line's direction cosines in the wheel frame (printed (T)), which are M_α's.  "
         "μ = 0 holds where the wheel frame's y_r is the spindle, i.e. α and σ are the steer and camber the "
         "kingpin rotation α_K gives (not a form: a cross-check shows it there, as the printed form has no variable to compare at); λ and ν hold for any α, σ (they are rows of (4)(6)^T applied to the line).",
)

EQ44 = Printed(
    number=44,
    verdict="verified-after-ocr-fix",
    title="gyroscopic moment M_ψ from roll: the law and its η' component",
    blocks=(
        r"""$$\vec{M}_\psi = -u(l, r) (\vec{\psi} \times \vec{H}_\psi) \quad (44)$$""",
        r"""$$M_\psi = u(l, r) (\dot{\psi}_{\xi'} H_{\psi_{\zeta'}} - \dot{\psi}_{\zeta'} H_{\psi_{\xi'}})$$""",
    ),
    lines=(626, 630),
    forms=(("value", r"M_\\psi = (u\(l, r\) \(.*?\))\$\$"),),
    fixes=(
        OcrFix(name="H-psi-zeta-subscript", category="subscript", old=r"H_{\psi_{\zeta'}}", new=r"H_{\psi\zeta'}",
               count=1, reason="The ζ' component of H_ψ (text after the line): the subscript ζ' is set as a "
               "subscript of the subscript ψ.",
               alternative_reading=_NESTED, transcription="spelling"),
        OcrFix(name="H-psi-xi-subscript", category="subscript", old=r"H_{\psi_{\xi'}}", new=r"H_{\psi\xi'}",
               count=1, reason="as for the ζ' component: the ξ' component of H_ψ.",
               alternative_reading=_NESTED, transcription="spelling"),
    ),
    note="The text after the line (line 632) defines ζ' along the spindle, ξ' in the plane of x and ζ' normal to "
         "ζ', forward, η' normal to both, downward.  Its prose prints ξ' four times ('ξ' はホイール・スピンドル方向、"
         "ξ' は x 軸と ξ' 軸を含む平面内において ξ' 軸に垂直に車体前方にとった軸、η' はこれらに垂直下方にとった軸'); the "
         "project reads the first, third and fourth as ζ', the spindle.  The other reading that changes one glyph "
         "(the second ξ' read ζ': ξ' the spindle, ζ' forward) makes the magnitude line's η' = ζ' × ξ' point up, "
         "against '垂直下方' (downward) and the direction (47) prints: the cross-check "
         "the_prose_of_line_632_names_the_spindle_zeta_prime shows both.  The roll rate is printed \\vec{\\psi} "
         "(dot lost).",
)

EQ47 = Printed(
    number=47,
    verdict="verified-after-ocr-fix",
    title="direction cosines of M_ψ in xyz",
    blocks=(
        r"""$$\left. \begin{aligned} \lambda_{M\phi} &= 0 \\ \mu_{M\phi} &= - \left\{ u(l, r) \cos \chi \sin \theta_K \sin \varepsilon \sin \alpha_K - \sin \chi \sin \varepsilon \cos \alpha_K + \cos \chi \cos \theta_K \cos \varepsilon \right\} / \sqrt{\Gamma} \\ \nu_{M\phi} &= - \left\{ u(l, r) \sin \chi \sin \theta_K \sin \varepsilon \sin \alpha_K + \cos \chi \sin \varepsilon \cos \alpha_K + \sin \chi \cos \theta_K \cos \varepsilon \right\} / \sqrt{\Gamma} \end{aligned} \right\} \quad (47)$$""",
        r"""$$\Gamma = \left\{ \sin \theta_K \sin \varepsilon \sin \alpha_K + u(l, r) \cos \theta_K \cos \varepsilon \right\}^2 + \sin^2 \varepsilon \cos^2 \alpha_K$$""",
    ),
    lines=(641, 649),
    forms=(
        ("mu", r"\\mu_\{M\\phi\} &= (.*?) \\\\ \\nu"),
        ("nu", r"\\nu_\{M\\phi\} &= (.*?) \\end\{aligned\}"),
        ("Gamma", r"\\Gamma = (.*?)\$\$"),
    ),
    fixes=(chi_for_lambda(6),),
    note="The surviving text before (47): M_ψ has the direction of the normal to the plane that holds the "
         "spindle line (its end J given with the spindle length l_K, lost but for '...ピンドル長)'), "
         "K(x_k, y_k, z_k) and U(0, y_k, z_k); KU is parallel to x.  M_ψ is printed M_ϕ.  The printed λ = 0 has "
         "no variable to compare at: a cross-check shows the normal has no x component.",
)

EQ48 = Printed(
    number=48,
    verdict="verified-after-ocr-fix",
    title="direction cosines of M_ψ in the wheel frame, and Γ",
    blocks=(
        r"""$$\left. \begin{aligned} \lambda_{M\phi(T)} &= \left\{ u(l, r) (\sin \chi \sin \varepsilon \cos \alpha_K - \cos \chi \cos \theta_K \cos \varepsilon) \right. \\ &\quad \left. - \cos \chi \sin \theta_K \sin \varepsilon \sin \alpha_K \right\} \sin \alpha / \sqrt{\Gamma} \\ \mu_{M\phi(T)} &= 0 \\ \nu_{M\phi(T)} &= \left\{ -u(l, r) (\cos \alpha \sin \sigma \cos \chi + \cos \sigma \sin \chi) \sin \theta_K \sin \varepsilon \sin \alpha_K \right. \\ &\quad \left. + (\cos \alpha \sin \sigma \sin \chi - \cos \sigma \cos \chi) \sin \varepsilon \cos \alpha_K \right. \\ &\quad \left. - (\cos \alpha \sin \sigma \cos \chi + \cos \sigma \sin \chi) \cos \theta_K \cos \varepsilon \right\} / \sqrt{\Gamma} \end{aligned} \right\} \quad (48)$$""",
        r"""$$\Gamma = \left\{ \sin \theta_K \sin \varepsilon \sin \alpha_K + u(l, r) \cos \theta_K \cos \varepsilon \right\}^2 + \sin^2 \varepsilon \cos^2 \alpha_K$$""",
    ),
    lines=(645, 649),
    forms=(
        ("lambda", r"\\lambda_\{M\\phi\(T\)\} &= (.*?) \\\\ \\mu"),
        ("nu", r"\\nu_\{M\\phi\(T\)\} &= (.*?) \\end\{aligned\}"),
        ("Gamma", r"\\Gamma = (.*?)\$\$"),
    ),
    fixes=(chi_for_lambda(9), _join(4, r" \right. \\ &\quad \left. ")),
    note="(47) carried into the wheel frame (printed (T)) by (4); Γ (the line after (48)) is |ζ' × x|^2, the "
         "square of the sine of the spindle's angle to x.  μ = 0 holds where y_r is the spindle, as in (43) (a cross-check).",
)

_GAP = (
    r"""ξ' はホイール・スピンドル方向、 ξ' は x 軸と ξ' 軸を含む平面内において ξ' 軸に垂直に車体前方にとった軸、 η' はこれらに垂直下方にとった軸である。 $\dot{\psi}_{\xi'}, \dot{\psi}_{\zeta'}; H_{\psi_{\xi'}}, H_{\psi_{\zeta'}}$ は $\vec{\psi}, \vec{H}_\psi$ の各""",
    r"""ピンドル長), $K(x_k, y_k, z_k)$, $U(o, y_k, z_k)$ を含む平面に垂直な直線の方角と等しいことから, その xyz 座標系における方向余弦は""",
)
_ROLL_AXIS = ("the roll rate ψ̇ is along the body's x axis: the text after (44) builds ξ' in the plane of x and ζ', "
              "and the plane of (47) holds K and U(0, y_k, z_k), which differ in x alone (where the roll axis "
              "passes does not enter: the gyroscopic moment is a couple); pitch is neglected (the roll of (1) is "
              "about x_R, which is x at φ = 0).")
_H_PSI = ("H_ψ is the angular momentum of the wheel spinning at u ω about the spindle (φ̇*_y of (40)) and carried "
          "round at ψ̇: J_W times the spindle component of the angular velocity, J'_W times the rest, as H_α of "
          "(42) is with α̇_K; the steering rate is left out of H_ψ (M_α holds it), so the products of α̇_K and "
          "ψ̇ are neglected, as the paper splits the two moments.")
_SPINDLE_X = r"(\cos \varepsilon \sin \theta_K - u(l, r) \sin \varepsilon \sin \alpha_K \cos \theta_K)"

# What the lost text must hold between (44)'s magnitude line and (47), as the project reconstructs it: the
# components of ψ̇ and H_ψ on ξ', ζ' (they enter (44)'s magnitude line) and the magnitude M_ψ (which (37)-(39)
# multiply by the cosines of (48)).  Which of them (45) and (46) were, and what else the lost page held, the text
# does not tell: the reconstruction is recorded under both numbers and assigned to neither.
_GAP_ASSUMED = (
    _ROLL_AXIS, _H_PSI,
    "the components are written as the paper writes those of (42): projections on ξ' and ζ' of ψ̇ along x and of "
    "H_ψ, with ζ'·x the spindle's x component from (10) and (6), and the component of x normal to ζ' √Γ (Γ of (48)).",
    "the magnitude is (44)'s magnitude line with these components put in, gathered as (42) is: "
    "ψ̇ √Γ {J_W ω + u (J_W - J'_W) ψ̇ ζ'_x}.",
)
_GAP_FORMS = (
    ("psi_dot_xi_p", r"\dot{\psi} \sqrt{\Gamma}"),
    ("psi_dot_zeta_p", r"\dot{\psi} " + _SPINDLE_X),
    ("H_psi_xi_p", r"J'_W \dot{\psi} \sqrt{\Gamma}"),
    ("H_psi_zeta_p", r"J_W \left\{ u(l, r) \omega + \dot{\psi} " + _SPINDLE_X + r" \right\}"),
    ("value", r"\dot{\psi} \sqrt{\Gamma} \left\{ J_W \omega + u(l, r) (J_W - J'_W) \dot{\psi} " + _SPINDLE_X
     + r" \right\}"),
)
# the sections' first lines in the OCR text, and the characters (whitespace apart) of the text between: what
# _GAP_BASIS states, recomputed from the paper by tests/test_paper_records.py
SECTION_LINES = {"4.1": 315, "4.2": 582, "4.3": 651, "4.4": 745}
_GAP_BASIS = ("The basis of 'at least a page': the table of contents (lines 46-47) sets §4.2 on pp. 18-21 and §4.3 on "
              "pp. 21-24, so §4.2 fills pp. 19 and 20 whole, two pages, and parts of pp. 18 and 21.  Of §4.2 (lines "
              "582-650) 3408 characters survive (whitespace apart), against 8074 for the three pages of §4.3 (lines "
              "651-744) and 21946 for the seven of §4.1 (pp. 11-18, lines 315-581): 2.7k to 3.1k a page, equations and "
              "figures included, so two pages hold about 5.4k or more.  The figures of §4.2 (Figs. 19, 20) are lost, "
              "and §6 (line 843: '操舵、ローリングによるジャイロモーメントを計算し、その図表を与えた') says the steering and "
              "rolling gyro moments were computed and their diagrams given, which no surviving page holds.  The size "
              "is an estimate from these counts, not a measurement of the print.")
_GAP_NOTE = ("At least a page of the paper is lost from the OCR text between line 632, where the sentence on the "
             "components of ψ̇ and H_ψ breaks off ('... の各'), and line 639, which begins in the middle of the "
             "sentence on M_ψ's direction ('...ピンドル長)'): Figs. 19 and 20, which the numbering needs between "
             "Fig. 18 (line 637) and Fig. 21 (line 813), never appear, and (45) and (46) are lost with them.  What "
             "(45) and (46) were is undetermined: only their numbers are known, from the sequence (44), (47).  The "
             "forms below are the project's reconstruction of what the lost text must hold for (44), (47) and "
             "(37)-(39) to be used: the components of ψ̇ and H_ψ along ξ', ζ' and the magnitude M_ψ.  They are "
             "not the paper's, and they are given under both numbers, assigned to neither.  Their evidence is the "
             "cross-checks against the printed text that survives: the printed magnitude line of (44) with the "
             "reconstructed components gives -u (ψ̇ × H_ψ) on η', and the reconstructed magnitude along the printed "
             "direction (47) is -dH/dt of the wheel on the rolling body; that they match the derivation shows only "
             "that they were written from it.  As in (42), the second "
             "term in the braces of M_ψ is small beside the first (ψ̇ ≪ ω): M_ψ ≈ J_W ω ψ̇ √Γ.")


def _lost(number):
    return Lost(number=number, verdict="lost", title="lost with the text between (44) and (47); the project's reconstruction of M_ψ",
                blocks=_GAP, lines=(632, 639), assumed=_GAP_ASSUMED, forms=_GAP_FORMS, note=_GAP_NOTE,
                basis=_GAP_BASIS)


EQ45 = _lost(45)
EQ46 = _lost(46)

RECORDS = (EQ41, EQ42, EQ43, EQ44, EQ47, EQ48)
LOST = (EQ45, EQ46)
