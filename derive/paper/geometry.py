"""Printed records of §3: the geometry of the front wheel system, (8)-(22).

Each block is the OCR text verbatim (``lines``: where each block
stands in ``irie-ueda-1967.txt``).
"""
from __future__ import annotations

from derive.paper import Erratum, Notation, OcrFix, Printed, rewrite

EQ8 = Printed(
    number=8,
    verdict="verified",
    title="ground steer angle α_R",
    blocks=(
        r"""$$\alpha_R = \tan^{-1} \frac{u(l, r) \sin \sigma \sin \varphi + \sin \alpha \cos \sigma \cos \varphi}{u(l, r) \sin \sigma \sin \psi \cos \varphi - (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma} \quad (8)$$""",
    ),
    lines=(167,),
    forms=(("value", r"\\alpha_R = (.*?) \\quad \(8\)"),),
    note="The slope of the line where the wheel plane meets the road plane, seen in road coordinates.",
)

EQ9 = Printed(
    number=9,
    verdict="verified",
    title="ground camber σ_R",
    blocks=(
        r"""$$\sigma_R = \sin^{-1} \left\{ -u(l, r) (\sin \alpha \cos \psi \sin \varphi + \cos \alpha \sin \psi) \cos \sigma + \sin \sigma \cos \psi \cos \varphi \right\} \quad (9)$$""",
    ),
    lines=(180,),
    forms=(("value", r"\\sigma_R = (.*?) \\quad \(9\)"),),
    note="The projection on z_R of a unit length on the wheel spindle is sin σ_R.",
)

EQ10 = Printed(
    number=10,
    verdict="definition",
    title="wheel spindle direction in the kingpin frame",
    blocks=(
        r"""$$\begin{aligned} \lambda_{W(K)} &= -u(l, r) \sin \varepsilon \sin \alpha_K, \\ \mu_{W(K)} &= \sin \varepsilon \cos \alpha_K, \quad \nu_{W(K)} = -\cos \varepsilon \end{aligned} \quad (10)$$""",
    ),
    lines=(208,),
    forms=(
        ("lambda", r"\\lambda_\{W\(K\)\} &= (.*?), \\\\"),
        ("mu", r"\\mu_\{W\(K\)\} &= (.*?), \\quad"),
        ("nu", r"\\nu_\{W\(K\)\} = (.*?) \\end\{aligned\}"),
    ),
    note="Direction cosines of the spindle J→K in x_K y_K z_K; ε is the kingpin-spindle angle, α_K the kingpin rotation angle.",
)

EQ11 = Printed(
    number=11,
    verdict="erratum",
    title="kingpin rotation angle α_K",
    blocks=(
        r"""$$\alpha_K = \sin^{-1} \frac{u(l, r) \sin \theta_K + \tan \alpha \sin \lambda \cos \theta_K}{\sqrt{\Gamma_K \tan \varepsilon}} + \kappa_K \quad (11)$$""",
        r"""$$\Gamma_K = -2u(l, r) \tan \alpha \sin \lambda \sin \theta_K \cos \theta_K \cos \varepsilon + \tan^2 \alpha + (1 - \tan^2 \alpha \sin^2 \lambda) \cos^2 \theta_K$$""",
        r"""$$\kappa_K = \tan^{-1} \frac{\tan \alpha \cos \lambda}{-u(l, r) \tan \alpha \sin \lambda \sin \theta_K + \cos \theta_K}$$""",
    ),
    lines=(231, 235, 237),
    forms=(
        ("value", r"\\alpha_K = (.*?) \\quad \(11\)"),
        ("Gamma_K", r"\\Gamma_K = (.*?)\$\$"),
        ("kappa_K", r"\\kappa_K = (.*?)\$\$"),
    ),
    errata=(
        Erratum(form="value", correction=rewrite((r"\sqrt{\Gamma_K \tan \varepsilon}", r"\sqrt{\Gamma_K} \tan \varepsilon")),
                count=1, describe="the radical over Γ_K alone: √(Γ_K tan ε) -> √Γ_K tan ε",
                explanation="The printed radical covers the product Γ_K tan ε; the amplitude of the condition "
                "before (11) is tan ε times the square root of Γ_K (tan ε multiplies both of its trigonometric "
                "terms), so the radical must close after Γ_K.  As printed the radical is a legible, well-formed "
                "expression (its comparison fails, it does not fail to parse), and the change moves a delimiter that "
                "stands where it can stand: a change of the mathematics, recorded as an erratum with its corrected "
                "form, not as an OCR fix.  The kernel computes α_K from the derivation.",
                ocr_possible="the OCR sets a radical's extent from the bar it sees in the scan, and it misplaces "
                "delimiters elsewhere in this text (the brackets of (36)-(39)): a bar the typesetter drew over tan ε "
                "and one the OCR read as reaching over it give the same text"),
        Erratum(form="Gamma_K",
                corrected_latex=r"-2u(l, r) \tan \alpha \sin \lambda \sin \theta_K \cos \theta_K + \tan^2 \alpha "
                r"+ (1 - \tan^2 \alpha \sin^2 \lambda) \cos^2 \theta_K",
                explanation="Γ_K is the sum of the squares of the coefficients of tan ε sin α_K and tan ε cos α_K in "
                "the condition printed before (11): (u tan α sin λ sin θ_K - cos θ_K)^2 + tan^2 α cos^2 λ.  Its "
                "cross term is -2u tan α sin λ sin θ_K cos θ_K; the printed factor cos ε there does not belong "
                "(ε appears in the condition only through tan ε, which is outside Γ_K).  The factor is a whole, "
                "legible token, and removing it changes the mathematics: an erratum.  OCR damage misreads a glyph; "
                "no glyph here reads as another, so its origin is the print (a token an OCR added from nothing "
                "only the scan could show).  The kernel computes α_K from the derivation."),
    ),
    note="The wheel plane is normal to the spindle (10); its trace on a horizontal plane has the slope u tan α.",
)

_PHI_AS_ROLL = ("the bare ϕ read as the roll ψ, as the symbol table maps \\phi (it means roll in (23)), "
                "the other angle this glyph is printed for")

# The text before (12) names the contact centre E' x'_c, y'_c (line 243); from (30) on it is x'_e, y'_e.
_E_PRIME_QUOTE = "x'_c, y'_c は前車輪 xyz 座標系における接地中心 E' の座標"
_E_PRIME_MEANS = ("'x'_c, y'_c are the coordinates of the contact centre E' in the front wheel's xyz frame': the "
                  "text's name for E' in §3, which (30) on write x'_e, y'_e.  Whether the print has c there or "
                  "the OCR read e as c (in the equations and in this line alike) the text cannot tell; either way "
                  "the line defines what the spelling means (x_c, y_c without the prime are the upper-arm pivot "
                  "C's, (17), another quantity)")
E_PRIME_X = Notation(name="contact-centre-x", old="x'_c", new="x'_e", count=1, line=243, quote=_E_PRIME_QUOTE,
                     means=_E_PRIME_MEANS)
E_PRIME_Y = Notation(name="contact-centre-y", old="y'_c", new="y'_e", count=1, line=243, quote=_E_PRIME_QUOTE,
                     means=_E_PRIME_MEANS)

EQ12 = Printed(
    number=12,
    verdict="unstated-approximation",
    title="direction of travel θ_W of the contact centre",
    blocks=(
        r"""$$\theta_W = \tan^{-1} \frac{(a+x'_c)\dot{\theta} \cos \phi - V \sin \beta}{V \cos \beta - u(l,r)(c+y'_c)\dot{\theta} \cos \phi} \quad (12)$$""",
    ),
    lines=(262,),
    forms=(("value", r"\\theta_W = (.*?) \\quad \(12\)"),),
    fixes=(
        OcrFix(name="yaw-lateral-cos-psi", category="glyph", old=r"\cos \phi - V", new=r"\cos \psi - V", count=1,
               reason="The text before (12) names the lateral yaw term (a+x'_c) θ̇ cos ψ; the OCR prints ϕ. "
               "The derivation agrees: the lateral road axis sees the yaw velocity through cos ψ of (1).",
               alternative=r"\cos \varphi - V",
               alternative_reading="the bare ϕ read as the pitch φ (\\varphi), the other angle this glyph is "
               "printed for in (12), (14)"),
        OcrFix(name="yaw-longitudinal-cos-varphi", category="glyph", old=r"\dot{\theta} \cos \phi}", new=r"\dot{\theta} \cos \varphi}",
               count=1, reason="The text before (12) names the longitudinal yaw term u(c+y'_c) θ̇ cos φ (pitch); "
               "the OCR prints ϕ. The longitudinal road axis sees it through cos φ of (1).",
               alternative=r"\dot{\theta} \cos \psi}", alternative_reading=_PHI_AS_ROLL),
    ),
    notation=(E_PRIME_X, E_PRIME_Y),
    note="Body yaw θ̇ about the body z axis and the centre of gravity's velocity (V, β) in the road plane.",
)

EQ13 = Printed(
    number=13,
    verdict="erratum",
    title="wheel spin rate ω and contact speed V_F",
    blocks=(
        r"""$$\omega r_c \cos \beta_F = V_F \quad (13)$$""",
    ),
    lines=(266,),
    forms=(("relation", r"\$\$(.*?) \\quad \(13\)"),),
    notation=(
        Notation(name="effective-radius", old="r_c", new="r_e", count=1, line=268, quote="r_c は車輪の有効半径 (後述)",
                 means="'r_c is the effective radius of the wheel (see later)': the text's name for the effective "
                 "radius, which (29) defines as r_e = r - Δ_v.  Whether the print has c or the OCR read e as c (here "
                 "and in this line alike) the text cannot tell; either way the line defines what r_c means"),
    ),
    errata=(
        Erratum(form="relation", corrected_latex=r"\omega r_e = V_F \cos \beta_F",
                explanation="Rolling without slip makes the circumferential speed ω r_e equal to the contact "
                "centre's velocity along the wheel's heading, V_F cos β_F; the printed ω r_e cos β_F = V_F puts "
                "the cosine on the wrong side (it would make ω grow without bound as the wheel slides sideways, "
                "β_F → 90°, where it must stop).  Not OCR damage: the line is cleanly set, and the text says "
                "only that there is no slip; the kernel implements the corrected form."),
    ),
)

EQ14 = Printed(
    number=14,
    verdict="verified-after-ocr-fix",
    title="contact speed V_F",
    blocks=(
        r"""$$V_F = \left\{ V \cos \beta - u(l,r)(c+y'_c)\dot{\theta} \cos \phi \right\} \sec \theta_W \quad (14)$$""",
    ),
    lines=(270,),
    forms=(("value", r"V_F = (.*?) \\quad \(14\)"),),
    fixes=(
        OcrFix(name="yaw-longitudinal-cos-varphi", category="glyph", old=r"\dot{\theta} \cos \phi", new=r"\dot{\theta} \cos \varphi",
               count=1, reason="as in (12): the longitudinal yaw term carries cos φ (pitch), printed ϕ.",
               alternative=r"\dot{\theta} \cos \psi", alternative_reading=_PHI_AS_ROLL),
    ),
    notation=(E_PRIME_Y,),
)

EQ16 = Printed(
    number=16,
    verdict="verified",
    title="lower arm's angle θ_oa to the x_L y'_L plane",
    blocks=(
        r"""$$\theta_{oa} = \sin^{-1} \frac{x_a \sin \phi_L \cos \theta_L + y_a \sin \phi_L \sin \theta_L - z_a \cos \phi_L}{l_L} \quad (16)$$""",
    ),
    lines=(278,),
    forms=(("value", r"\\theta_\{oa\} = (.*?) \\quad \(16\)"),),
)

EQ17 = Printed(
    number=17,
    verdict="verified-after-ocr-fix",
    title="upper arm's angle θ_bc to the x_U y'_U plane",
    blocks=(
        r"""$$\theta_{bo} = \sin^{-1} \frac{(x_b - x_c) \sin \phi_U \cos \theta_U + (y_b - y_c) \sin \phi_U \sin \theta_U - (z_b - z_c) \cos \phi_U}{l_U} \quad (17)$$""",
    ),
    lines=(284,),
    forms=(("value", r"\\theta_\{bc\} = (.*?) \\quad \(17\)"),),
    fixes=(
        OcrFix(name="upper-arm-angle-bc", category="subscript", old=r"\theta_{bo}", new=r"\theta_{bc}", count=1,
               reason="The heading (アッパ・アームと x_U y'_U 面のなす角) and (3) name this angle θ_bc, the angle of the "
               "arm BC; the OCR read c as o.",
               alternative_reading="none: the label θ_bo names nothing; the only other arm angle, the lower arm's "
               "θ_oa of (16), would need both letters read otherwise (b for o and o for a), where c read as o is one "
               "round letter for another",
               transcription="label"),
    ),
)

EQ15 = Printed(
    number=15,
    verdict="definition",
    title="front slip angle β_F",
    blocks=(
        r"""$$\beta_F = \alpha_R - \theta_W \quad (15)$$""",
    ),
    lines=(274,),
    forms=(("value", r"\\beta_F = (.*?) \\quad \(15\)"),),
)

EQ18 = Printed(
    number=18,
    verdict="definition",
    title="tie rod direction cosines",
    blocks=(
        r"""$$\lambda_I = \frac{x_i - x_h}{l_I}, \quad \mu_I = \frac{y_i - y_h}{l_I}, \quad \nu_I = \frac{z_i - z_h}{l_I} \quad (18)$$""",
    ),
    lines=(290,),
    forms=(
        ("lambda", r"\\lambda_I = (.*?), \\quad \\mu_I"),
        ("mu", r"\\mu_I = (.*?), \\quad \\nu_I"),
        ("nu", r"\\nu_I = (.*?) \\quad \(18\)"),
    ),
    note="Positive direction H → I (the text: HI is the positive direction); l_I is the tie rod's length.",
)

EQ19 = Printed(
    number=19,
    verdict="definition",
    title="shock absorber (spring) direction cosines",
    blocks=(
        r"""$$\lambda_S = \frac{x_q - x_p}{l_S}, \quad \mu_S = \frac{y_q - y_p}{l_S}, \quad \nu_S = \frac{z_q - z_p}{l_S} \quad (19)$$""",
    ),
    lines=(296,),
    forms=(
        ("lambda", r"\\lambda_S = (.*?), \\quad \\mu_S"),
        ("mu", r"\\mu_S = (.*?), \\quad \\nu_S"),
        ("nu", r"\\nu_S = (.*?) \\quad \(19\)"),
    ),
    note="Positive direction P → Q: P (spring seat) moves with the lower arm, Q is fixed in the body.",
)

_CASE_ONLY = ("none: the case of a subscript; the paper has no quantity with the lower-case subscript (the text prints the same quantity both ways)")

_SPRING_LENGTH_CASE = ("The text before (20) and (19) print the spring length as l_S, (20) and (21) as l_s: one "
                       "quantity (the text names it 緩衝器の長さ l_S), the case of the subscript is not mathematics.")

EQ20 = Printed(
    number=20,
    verdict="definition",
    title="spring length l_S",
    blocks=(
        r"""$$l_s = \sqrt{(x_p - x_q)^2 + (y_p - y_q)^2 + (z_p - z_q)^2} \quad (20)$$""",
    ),
    lines=(300,),
    forms=(("value", r"l_S = (.*?) \\quad \(20\)"),),
    fixes=(OcrFix(name="spring-length-l_S", category="subscript", old="l_s", new="l_S", count=1,
                  reason=_SPRING_LENGTH_CASE, alternative_reading="none: the case of the subscript of the label; no "
                  "other quantity of the paper is l with the subscript s (the free length is l_{s0}, with its 0), so "
                  "the label reads as no other quantity", transcription="label"),),
)

EQ21 = Printed(
    number=21,
    verdict="definition",
    title="spring deflection δ",
    blocks=(
        r"""$$\delta = l_{s(0)} - l_s \quad (21)$$""",
    ),
    lines=(304,),
    forms=(("value", r"\\delta = (.*?) \\quad \(21\)"),),
    fixes=(
        OcrFix(name="free-length-l_S(0)", category="subscript", old="l_{s(0)}", new="l_{S(0)}", count=1,
               reason="the free length of the spring l_S: " + _SPRING_LENGTH_CASE, alternative_reading=_CASE_ONLY,
               transcription="spelling"),
        OcrFix(name="spring-length-l_S", category="subscript", old="l_s ", new="l_S ", count=1,
               reason=_SPRING_LENGTH_CASE, alternative_reading=_CASE_ONLY, transcription="spelling"),
    ),
    note="Deflection positive in compression (the spring shorter than its free length).",
)

EQ22 = Printed(
    number=22,
    verdict="verified-after-ocr-fix",
    title="spring seat P on the lower arm",
    blocks=(
        r"""$$\frac{x_p}{x_a} = \frac{y_p}{y_a} = \frac{z_p}{z_a} = \frac{l_p}{l_r} \quad (22)$$""",
    ),
    # the chained equality x_p/x_a = y_p/y_a = z_p/z_a = l_P/l_L, one relation per coordinate
    # (its last member matched whatever its letters: leaving out a fix then shows as a parse failure)
    lines=(308,),
    forms=(
        ("relation_x", r"(\\frac\{x_p\}\{x_a\}) = .*? = .*? = (\\frac\{[^{}]*\}\{[^{}]*\}) \\quad"),
        ("relation_y", r"= (\\frac\{y_p\}\{y_a\}) = .*? = (\\frac\{[^{}]*\}\{[^{}]*\}) \\quad"),
        ("relation_z", r"= (\\frac\{z_p\}\{z_a\}) = (\\frac\{[^{}]*\}\{[^{}]*\}) \\quad"),
    ),
    fixes=(
        OcrFix(name="seat-distance-l_P", category="subscript", old="l_p", new="l_P", count=1,
               reason="The text before (22) uses the ratio of OP to the arm's length; (58), (59) print that "
               "length OP as l_P.", alternative_reading=_CASE_ONLY, transcription="spelling"),
        OcrFix(name="arm-length-l_L", category="subscript", old="l_r", new="l_L", count=1,
               reason="The ratio's denominator is the arm's length (アーム長), the lower arm's l_L of (16); "
               "the OCR read L as r.",
               alternative_reading="none: l_r names nothing (r subscripts the wheel frame's components, and no "
               "length of the paper is l_r); the text names the denominator the arm's length (アーム長), and the only arm OA is the lower arm of (16)",
               transcription="spelling"),
    ),
    note="P is taken on the line OA from the lower-arm pivot O (the origin of xyz) to the ball joint A.",
)

RECORDS = (EQ8, EQ9, EQ10, EQ11, EQ12, EQ13, EQ14, EQ15, EQ16, EQ17, EQ18, EQ19, EQ20, EQ21, EQ22)
