"""Printed records of §4.5, the tyre and spring laws (63)-(66) and the flat-road roll relation (67).

Each block is one line of ``irie-ueda-1967.txt`` verbatim (``lines``).  The OCR of §4.5 is clean: no
fix is needed (each display parses and matches as it stands).
"""
from __future__ import annotations

from derive.paper import Printed

EQ63 = Printed(
    number=63,
    verdict="definition",
    title="the cornering force C",
    blocks=(r"""$$C = K_F \beta_F \tag{63}$$""",),
    lines=(791,),
    forms=(("value", r"C = (.*?) \\tag\{63\}"),),
    note="A law (the text: K_F, the cornering power, is set by the vertical load, the inflation pressure and "
         "other conditions).  C and β_F are left positive on both wheels (odd), K_F > 0 (even): a wheel pointing "
         "to the left of its travel (β_F = α_R - θ_W > 0) is pushed to the left, on either side.",
)

EQ64 = Printed(
    number=64,
    verdict="definition",
    title="the road resistance R",
    blocks=(r"""$$R = \mu_{r0}(1 + m \beta_F^n) N \tag{64}$$""",),
    lines=(795,),
    forms=(("value", r"R = (.*?) \\tag\{64\}"),),
    note="A law: μ_r0 the rolling friction coefficient without side slip, m, n constants of the slip's effect "
         "(code names m_R_exp, n_R_exp: the paper's m and n, spelled so in the OCR).  β_F^n is meaningful as "
         "printed only for β_F ≥ 0 or an even integer n: β_F is left positive, so a slip to the right (every "
         "right turn's mirror image) makes β_F^n negative for an odd n and not real for a non-integer n, while "
         "the resistance must be the same for the mirror-image slip (R even) and never negative.  The kernel "
         "reads it as |β_F|^n, and the audit compares the printed form where the two readings are one "
         "(β_F ≥ 0); the mirror rule, checked on the whole domain, holds for the |β_F|^n reading only.",
)

EQ65 = Printed(
    number=65,
    verdict="definition",
    title="the camber thrust S_C",
    blocks=(r"""$$S_C = u(l, r) C_C \sigma_R \tag{65}$$""",),
    lines=(799,),
    forms=(("value", r"S_C = (.*?) \\tag\{65\}"),),
    note="A law: C_C > 0 set by the vertical load and other conditions.  σ_R (9) is top outward positive on "
         "both wheels and S_C left positive, so the thrust u C_C σ_R points to the side the wheel's top leans "
         "to: to the left for the left wheel's positive σ_R (u = +1), to the right for the right wheel's "
         "(u = -1); the cross-checks test it against the wheel's z_r axis through (7) and (9).",
)

EQ66 = Printed(
    number=66,
    verdict="definition",
    title="the spring and damper force F_S",
    blocks=(r"""$$F_S = k_S \delta + c_S \dot{\delta} \tag{66}$$""",),
    lines=(803,),
    forms=(("value", r"F_S = (.*?) \\tag\{66\}"),),
    note="A law: k_S the spring constant, c_S the damping coefficient, δ (21) the deflection, compression "
         "positive.  F_S > 0 is a push: on the lower arm it acts at P along Q → P, that is -(λ_S, μ_S, ν_S) of "
         "(19) (the cross-checks derive it from the spring's potential and the damper's dissipation).  "
         "(55)-(59), which enter F_S with the cosines of P → Q, are audited with them.",
)

EQ67 = Printed(
    number=67,
    verdict="unstated-approximation",
    title="the body's roll angle from the contact centres on a flat road",
    blocks=(r"""$$\tan \psi = \frac{z'_{er} - z'_{el}}{y'_{er} + y'_{el} + 2c} \tag{67}$$""",),
    lines=(807,),
    forms=(("tan_psi", r"\\tan \\psi = (.*?) \\tag\{67\}"),),
    note="Each E' in its own side's xyz frame (origin O at that side's lower-arm pivot, y outward), l, r the "
         "left and the right wheel (the text after (67)); c the lateral distance of the body's centre of "
         "gravity from O (text before (12)), so the two origins are 2c apart with the centre of gravity "
         "central.  Both deformed contact centres E' lie on the one road plane, whose normal is the third row "
         "of (1) for each side; the printed form is that condition solved for tan ψ with the pitch φ = 0 "
         "(exact in ψ, no small-angle step).  With pitch the exact form is [cos φ (z'_er - z'_el) + sin φ "
         "(x'_el - x'_er)] / (2c + y'_el + y'_er): the print drops a first-order term where the contact "
         "centres are not abreast (x'_el ≠ x'_er, as when the wheels are steered) and a second-order one "
         "(1 - cos φ) otherwise.  ψ > 0 is (1)'s sense: the road normal tilts to the body's left, the body "
         "leaning to the right (its left side up), so the left contact centre lies lower in the body's axes (z'_el < z'_er).  "
         "It holds for E' only: the undeformed E is Δ_v below the road.",
)

RECORDS = (EQ63, EQ64, EQ65, EQ66, EQ67)
