"""Printed records of §3: the geometry of the front wheel system, (8)-(22) (so far (8), (9), (15)).

Each block is the OCR text verbatim (line numbers of ``irie-ueda-1967.txt``
in the comments).
"""
from __future__ import annotations

from derive.paper import Printed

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

EQ15 = Printed(
    number=15,
    title="front slip angle β_F",
    blocks=(
        # line 274
        r"""$$\beta_F = \alpha_R - \theta_W \quad (15)$$""",
    ),
    forms=(("value", r"\\beta_F = (.*?) \\quad \(15\)"),),
)

RECORDS = (EQ8, EQ9, EQ15)
