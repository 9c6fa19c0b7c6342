"""Printed records of §3: the geometry of the front wheel system, (8)-(22).

Each block is the OCR text verbatim (line numbers of ``irie-ueda-1967.txt``
in the comments).
"""
from __future__ import annotations

from derive.paper import Erratum, OcrFix, Printed

EQ8 = Printed(
    number=8,
    title="ground steer angle α_R",
    blocks=(
        # line 167
        r"""$$\alpha_R = \tan^{-1} \frac{u(l, r) \sin \sigma \sin \varphi + \sin \alpha \cos \sigma \cos \varphi}{u(l, r) \sin \sigma \sin \psi \cos \varphi - (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma} \quad (8)$$""",
    ),
    forms=(("value", r"\\alpha_R = (.*?) \\quad \(8\)"),),
    note="The slope of the line where the wheel plane meets the road plane, seen in road coordinates.",
)

EQ9 = Printed(
    number=9,
    title="ground camber σ_R",
    blocks=(
        # line 180
        r"""$$\sigma_R = \sin^{-1} \left\{ -u(l, r) (\sin \alpha \cos \psi \sin \varphi + \cos \alpha \sin \psi) \cos \sigma + \sin \sigma \cos \psi \cos \varphi \right\} \quad (9)$$""",
    ),
    forms=(("value", r"\\sigma_R = (.*?) \\quad \(9\)"),),
    note="The projection on z_R of a unit length on the wheel spindle is sin σ_R.",
)

EQ10 = Printed(
    number=10,
    title="wheel spindle direction in the kingpin frame",
    blocks=(
        # line 208
        r"""$$\begin{aligned} \lambda_{W(K)} &= -u(l, r) \sin \varepsilon \sin \alpha_K, \\ \mu_{W(K)} &= \sin \varepsilon \cos \alpha_K, \quad \nu_{W(K)} = -\cos \varepsilon \end{aligned} \quad (10)$$""",
    ),
    forms=(
        ("lambda", r"\\lambda_\{W\(K\)\} &= (.*?), \\\\"),
        ("mu", r"\\mu_\{W\(K\)\} &= (.*?), \\quad"),
        ("nu", r"\\nu_\{W\(K\)\} = (.*?) \\end\{aligned\}"),
    ),
    note="Direction cosines of the spindle J→K in x_K y_K z_K; ε is the kingpin-spindle angle, α_K the kingpin rotation angle.",
)

EQ11 = Printed(
    number=11,
    title="kingpin rotation angle α_K",
    blocks=(
        # line 231
        r"""$$\alpha_K = \sin^{-1} \frac{u(l, r) \sin \theta_K + \tan \alpha \sin \lambda \cos \theta_K}{\sqrt{\Gamma_K \tan \varepsilon}} + \kappa_K \quad (11)$$""",
        # line 235
        r"""$$\Gamma_K = -2u(l, r) \tan \alpha \sin \lambda \sin \theta_K \cos \theta_K \cos \varepsilon + \tan^2 \alpha + (1 - \tan^2 \alpha \sin^2 \lambda) \cos^2 \theta_K$$""",
        # line 237
        r"""$$\kappa_K = \tan^{-1} \frac{\tan \alpha \cos \lambda}{-u(l, r) \tan \alpha \sin \lambda \sin \theta_K + \cos \theta_K}$$""",
    ),
    forms=(
        ("value", r"\\alpha_K = (.*?) \\quad \(11\)"),
        ("Gamma_K", r"\\Gamma_K = (.*?)\$\$"),
        ("kappa_K", r"\\kappa_K = (.*?)\$\$"),
    ),
    fixes=(
        OcrFix(name="radical-over-Gamma-only", category="bracket", old=r"\sqrt{\Gamma_K \tan \varepsilon}",
               new=r"\sqrt{\Gamma_K} \tan \varepsilon", count=1,
               reason="The radical covers Γ_K alone: the amplitude of the condition before (11) is "
               "tan ε times the square root of Γ_K (tan ε multiplies both of its trigonometric terms); the OCR "
               "closed the radical's brace after tan ε."),
    ),
    errata=(
        Erratum(form="Gamma_K",
                corrected_latex=r"-2u(l, r) \tan \alpha \sin \lambda \sin \theta_K \cos \theta_K + \tan^2 \alpha "
                r"+ (1 - \tan^2 \alpha \sin^2 \lambda) \cos^2 \theta_K",
                explanation="Γ_K is the sum of the squares of the coefficients of tan ε sin α_K and tan ε cos α_K in "
                "the condition printed before (11): (u tan α sin λ sin θ_K - cos θ_K)^2 + tan^2 α cos^2 λ.  Its "
                "cross term is -2u tan α sin λ sin θ_K cos θ_K; the printed factor cos ε there does not belong "
                "(ε appears in the condition only through tan ε, which is outside Γ_K).  An extra factor, not a "
                "misread glyph: an error of the paper.  The kernel computes α_K from the derivation."),
    ),
    note="The wheel plane is normal to the spindle (10); its trace on a horizontal plane has the slope u tan α.",
)

# The contact centre E' is x'_e, y'_e (text before (12): 接地中心 E' の座標); the OCR read e as c.
E_PRIME_X = OcrFix(name="contact-centre-x", category="subscript", old="x'_c", new="x'_e", count=1,
                   reason="x'_c, y'_c are defined in the text before (12) as the coordinates of the contact "
                   "centre E' (x'_e, y'_e of (30)); c is the OCR's reading of e, and x_c is the upper-arm pivot.")
E_PRIME_Y = OcrFix(name="contact-centre-y", category="subscript", old="y'_c", new="y'_e", count=1,
                   reason="as for x'_c: the y coordinate of the contact centre E'.")

EQ12 = Printed(
    number=12,
    title="direction of travel θ_W of the contact centre",
    blocks=(
        # line 262
        r"""$$\theta_W = \tan^{-1} \frac{(a+x'_c)\dot{\theta} \cos \phi - V \sin \beta}{V \cos \beta - u(l,r)(c+y'_c)\dot{\theta} \cos \phi} \quad (12)$$""",
    ),
    forms=(("value", r"\\theta_W = (.*?) \\quad \(12\)"),),
    fixes=(
        OcrFix(name="yaw-lateral-cos-psi", category="glyph", old=r"\cos \phi - V", new=r"\cos \psi - V", count=1,
               reason="The text before (12) names the lateral yaw term (a+x'_c) θ̇ cos ψ; the OCR prints ϕ. "
               "The derivation agrees: the lateral road axis sees the yaw velocity through cos ψ of (1)."),
        OcrFix(name="yaw-longitudinal-cos-varphi", category="glyph", old=r"\dot{\theta} \cos \phi}", new=r"\dot{\theta} \cos \varphi}",
               count=1, reason="The text before (12) names the longitudinal yaw term u(c+y'_c) θ̇ cos φ (pitch); "
               "the OCR prints ϕ. The longitudinal road axis sees it through cos φ of (1)."),
        E_PRIME_X,
        E_PRIME_Y,
    ),
    note="Body yaw θ̇ about the body z axis and the centre of gravity's velocity (V, β) in the road plane.",
)

EQ13 = Printed(
    number=13,
    title="wheel spin rate ω and contact speed V_F",
    blocks=(
        # line 266
        r"""$$\omega r_c \cos \beta_F = V_F \quad (13)$$""",
    ),
    forms=(("relation", r"\$\$(.*?) \\quad \(13\)"),),
    fixes=(
        OcrFix(name="effective-radius", category="subscript", old="r_c", new="r_e", count=1,
               reason="The text after (13) calls r_c the effective radius of the wheel, defined later as "
               "r_e = r - Δ_v (29); c is the OCR's reading of e."),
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
    title="contact speed V_F",
    blocks=(
        # line 270
        r"""$$V_F = \left\{ V \cos \beta - u(l,r)(c+y'_c)\dot{\theta} \cos \phi \right\} \sec \theta_W \quad (14)$$""",
    ),
    forms=(("value", r"V_F = (.*?) \\quad \(14\)"),),
    fixes=(
        OcrFix(name="yaw-longitudinal-cos-varphi", category="glyph", old=r"\dot{\theta} \cos \phi", new=r"\dot{\theta} \cos \varphi",
               count=1, reason="as in (12): the longitudinal yaw term carries cos φ (pitch), printed ϕ."),
        E_PRIME_Y,
    ),
)

EQ16 = Printed(
    number=16,
    title="lower arm's angle θ_oa to the x_L y'_L plane",
    blocks=(
        # line 278
        r"""$$\theta_{oa} = \sin^{-1} \frac{x_a \sin \phi_L \cos \theta_L + y_a \sin \phi_L \sin \theta_L - z_a \cos \phi_L}{l_L} \quad (16)$$""",
    ),
    forms=(("value", r"\\theta_\{oa\} = (.*?) \\quad \(16\)"),),
)

EQ17 = Printed(
    number=17,
    title="upper arm's angle θ_bc to the x_U y'_U plane",
    blocks=(
        # line 284
        r"""$$\theta_{bo} = \sin^{-1} \frac{(x_b - x_c) \sin \phi_U \cos \theta_U + (y_b - y_c) \sin \phi_U \sin \theta_U - (z_b - z_c) \cos \phi_U}{l_U} \quad (17)$$""",
    ),
    forms=(("value", r"\\theta_\{bc\} = (.*?) \\quad \(17\)"),),
    fixes=(
        OcrFix(name="upper-arm-angle-bc", category="subscript", old=r"\theta_{bo}", new=r"\theta_{bc}", count=1,
               reason="The heading (アッパ・アームと x_U y'_U 面のなす角) and (3) name this angle θ_bc, the angle of the "
               "arm BC; the OCR read c as o."),
    ),
)

EQ15 = Printed(
    number=15,
    title="front slip angle β_F",
    blocks=(
        # line 274
        r"""$$\beta_F = \alpha_R - \theta_W \quad (15)$$""",
    ),
    forms=(("value", r"\\beta_F = (.*?) \\quad \(15\)"),),
)

EQ18 = Printed(
    number=18,
    title="tie rod direction cosines",
    blocks=(
        # line 290
        r"""$$\lambda_I = \frac{x_i - x_h}{l_I}, \quad \mu_I = \frac{y_i - y_h}{l_I}, \quad \nu_I = \frac{z_i - z_h}{l_I} \quad (18)$$""",
    ),
    forms=(
        ("lambda", r"\\lambda_I = (.*?), \\quad \\mu_I"),
        ("mu", r"\\mu_I = (.*?), \\quad \\nu_I"),
        ("nu", r"\\nu_I = (.*?) \\quad \(18\)"),
    ),
    note="Positive direction H → I (the text: HI is the positive direction); l_I is the tie rod's length.",
)

EQ19 = Printed(
    number=19,
    title="shock absorber (spring) direction cosines",
    blocks=(
        # line 296
        r"""$$\lambda_S = \frac{x_q - x_p}{l_S}, \quad \mu_S = \frac{y_q - y_p}{l_S}, \quad \nu_S = \frac{z_q - z_p}{l_S} \quad (19)$$""",
    ),
    forms=(
        ("lambda", r"\\lambda_S = (.*?), \\quad \\mu_S"),
        ("mu", r"\\mu_S = (.*?), \\quad \\nu_S"),
        ("nu", r"\\nu_S = (.*?) \\quad \(19\)"),
    ),
    note="Positive direction P → Q: P (spring seat) moves with the lower arm, Q is fixed in the body.",
)

_SPRING_LENGTH_CASE = ("The text before (20) and (19) print the spring length as l_S, (20) and (21) as l_s: one "
                       "quantity (the text names it 緩衝器の長さ l_S), the case of the subscript is not mathematics.")

EQ20 = Printed(
    number=20,
    title="spring length l_S",
    blocks=(
        # line 300
        r"""$$l_s = \sqrt{(x_p - x_q)^2 + (y_p - y_q)^2 + (z_p - z_q)^2} \quad (20)$$""",
    ),
    forms=(("value", r"l_S = (.*?) \\quad \(20\)"),),
    fixes=(OcrFix(name="spring-length-l_S", category="subscript", old="l_s", new="l_S", count=1,
                  reason=_SPRING_LENGTH_CASE),),
)

EQ21 = Printed(
    number=21,
    title="spring deflection δ",
    blocks=(
        # line 304
        r"""$$\delta = l_{s(0)} - l_s \quad (21)$$""",
    ),
    forms=(("value", r"\\delta = (.*?) \\quad \(21\)"),),
    fixes=(
        OcrFix(name="free-length-l_S(0)", category="subscript", old="l_{s(0)}", new="l_{S(0)}", count=1,
               reason="the free length of the spring l_S: " + _SPRING_LENGTH_CASE),
        OcrFix(name="spring-length-l_S", category="subscript", old="l_s ", new="l_S ", count=1,
               reason=_SPRING_LENGTH_CASE),
    ),
    note="Deflection positive in compression (the spring shorter than its free length).",
)

EQ22 = Printed(
    number=22,
    title="spring seat P on the lower arm",
    blocks=(
        # line 308
        r"""$$\frac{x_p}{x_a} = \frac{y_p}{y_a} = \frac{z_p}{z_a} = \frac{l_p}{l_r} \quad (22)$$""",
    ),
    # the chained equality x_p/x_a = y_p/y_a = z_p/z_a = l_P/l_L, one relation per coordinate
    # (its last member matched whatever its letters: leaving out a fix then shows as a parse failure)
    forms=(
        ("relation_x", r"(\\frac\{x_p\}\{x_a\}) = .*? = .*? = (\\frac\{[^{}]*\}\{[^{}]*\}) \\quad"),
        ("relation_y", r"= (\\frac\{y_p\}\{y_a\}) = .*? = (\\frac\{[^{}]*\}\{[^{}]*\}) \\quad"),
        ("relation_z", r"= (\\frac\{z_p\}\{z_a\}) = (\\frac\{[^{}]*\}\{[^{}]*\}) \\quad"),
    ),
    fixes=(
        OcrFix(name="seat-distance-l_P", category="subscript", old="l_p", new="l_P", count=1,
               reason="The text before (22) uses the ratio of OP to the arm's length; (58), (59) print that "
               "length OP as l_P."),
        OcrFix(name="arm-length-l_L", category="subscript", old="l_r", new="l_L", count=1,
               reason="The ratio's denominator is the arm's length (アーム長), the lower arm's l_L of (16); "
               "the OCR read L as r."),
    ),
    note="P is taken on the line OA from the lower-arm pivot O (the origin of xyz) to the ball joint A.",
)

RECORDS = (EQ8, EQ9, EQ10, EQ11, EQ12, EQ13, EQ14, EQ15, EQ16, EQ17, EQ18, EQ19, EQ20, EQ21, EQ22)
