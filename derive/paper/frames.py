"""Printed records of §2: the frames, equations (1)-(7).

Each block is the OCR text verbatim (``lines``: where each
block stands in ``irie-ueda-1967.txt``).  Forms:

* ``factors``: the product of elementary rotations as printed;
* ``expanded``: the expanded matrix as printed;
* ``relation``: both sides of a scalar relation, as ``lhs = rhs``.
"""
from __future__ import annotations

from derive.paper import OcrFix, Printed, regroup_column, regroup_rows

# A factor product sits between the first "&=" and the next "\\ &=";
# the expanded matrix follows the second "&=".
FACTORS = r"&=(.*?)\\\\ &="
EXPANDED = r"\\\\ &=(.*?)\\end\{aligned\}"

EQ1 = Printed(
    number=1,
    verdict="verified",
    title='road frame (m_R)',
    blocks=(
        r"""$$\begin{pmatrix} x_R \\ y_R \\ z_R \end{pmatrix} = (m_R) \begin{pmatrix} x \\ y \\ z \end{pmatrix} \quad (1)$$""",
        r"""$$\begin{aligned} (m_R) &= \begin{bmatrix} 1 & 0 & 0 \\ 0 & \cos \psi & -u(l, r) \sin \psi \\ 0 & u(l, r) \sin \psi & \cos \psi \end{bmatrix} \begin{bmatrix} \cos \varphi & 0 & \sin \varphi \\ 0 & 1 & 0 \\ -\sin \varphi & 0 & \cos \varphi \end{bmatrix} \\ &= \begin{bmatrix} \cos \varphi & 0 & \sin \varphi \\ u(l, r) \sin \psi \sin \varphi & \cos \psi & -u(l, r) \sin \psi \cos \varphi \\ -\cos \psi \sin \varphi & u(l, r) \sin \psi & \cos \psi \cos \varphi \end{bmatrix} \end{aligned}$$""",
    ),
    lines=(79, 83),
    forms=(("factors", FACTORS), ("expanded", EXPANDED)),
    fixes=(),
    note='',
)

EQ2 = Printed(
    number=2,
    verdict="verified",
    title='lower-arm frame (m_L)',
    blocks=(
        r"""$$\begin{pmatrix} x_L \\ y_L \\ z_L \end{pmatrix} = (m_L) \begin{pmatrix} x \\ y \\ z \end{pmatrix} \quad (2)$$""",
        r"""$$\begin{aligned} (m_L) &= \begin{bmatrix} 1 & 0 & 0 \\ 0 & \cos \theta_{oa} & -\sin \theta_{oa} \\ 0 & \sin \theta_{oa} & \cos \theta_{oa} \end{bmatrix} \begin{bmatrix} \cos \phi_L & 0 & \sin \phi_L \\ 0 & 1 & 0 \\ -\sin \phi_L & 0 & \cos \phi_L \end{bmatrix} \begin{bmatrix} \cos \theta_L & \sin \theta_L & 0 \\ -\sin \theta_L & \cos \theta_L & 0 \\ 0 & 0 & 1 \end{bmatrix} \\ &= \begin{bmatrix} \cos \phi_L \cos \theta_L & \cos \phi_L \sin \theta_L & \sin \phi_L \\ \sin \theta_{oa} \sin \phi_L \cos \theta_L - \cos \theta_{oa} \sin \theta_L & \sin \theta_{oa} \sin \phi_L \sin \theta_L + \cos \theta_{oa} \cos \theta_L & -\sin \theta_{oa} \cos \phi_L \\ -\cos \theta_{oa} \sin \phi_L \cos \theta_L - \sin \theta_{oa} \sin \theta_L & -\cos \theta_{oa} \sin \phi_L \sin \theta_L + \sin \theta_{oa} \cos \theta_L & \cos \theta_{oa} \cos \phi_L \end{bmatrix} \end{aligned}$$""",
    ),
    lines=(107, 111),
    forms=(("factors", FACTORS), ("expanded", EXPANDED)),
    fixes=(),
    note='',
)

EQ3 = Printed(
    number=3,
    verdict="verified-after-ocr-fix",
    title='upper-arm frame (m_U)',
    blocks=(
        r"""$$\begin{pmatrix} x_V \\ y_V \\ z_V \end{pmatrix} = (m_V) \begin{pmatrix} x \\ y \\ z \end{pmatrix} \quad (3)$$""",
        r"""$$(m_V) = \begin{bmatrix} \cos \phi_V \cos \theta_V & \cos \phi_V \sin \theta_V & \sin \phi_V \\ \sin \theta_{bc} \sin \phi_V \cos \theta_V - \cos \theta_{bc} \sin \theta_V & \sin \theta_{bc} \sin \phi_V \sin \theta_V + \cos \theta_{bc} \cos \theta_V & -\sin \theta_{bc} \cos \phi_V \\ -\cos \theta_{bc} \sin \phi_V \cos \theta_V - \sin \theta_{bc} \sin \theta_V & -\cos \theta_{bc} \sin \phi_V \sin \theta_V + \sin \theta_{bc} \cos \theta_V & \cos \theta_{bc} \cos \phi_V \end{bmatrix}$$""",
    ),
    lines=(117, 121),
    forms=(("expanded", r"\(m_\w\) =(.*?)\$\$\Z"),),
    fixes=(
        OcrFix(
            name="upper-arm-subscript-V",
            category="subscript",
            old="_V",
            new="_U",
            count=24,
            reason="The text names the frame x_U y_U z_U (upper arm, アッパ・アーム); the OCR read the "
            "subscript U as V throughout (3): x_V, (m_V), θ_V, φ_V.",
            alternative_reading="none: no frame, member or angle of the paper has the subscript V (x_V, θ_V, φ_V, "
            "m_V name nothing; V alone is the vehicle's speed), while the heading of the paragraph (line 115) names the "
            "frame x_U y_U z_U and (17), (52), (53), (60)-(62) print U: one letter of a subscript, misread 24 times",
            transcription="spelling",
        ),
    ),
    note='Only the expanded matrix is printed; the text says the rotations are those of (2) for the upper arm.',
)

EQ4 = Printed(
    number=4,
    verdict="verified",
    title='wheel frame (m_r)',
    blocks=(
        r"""$$\begin{pmatrix} x_r \\ y_r \\ z_r \end{pmatrix} = (m_r) \begin{pmatrix} x \\ y \\ z \end{pmatrix} \quad (4)$$""",
        r"""$$\begin{aligned} (m_r) &= \begin{bmatrix} 1 & 0 & 0 \\ 0 & \cos \sigma & -\sin \sigma \\ 0 & \sin \sigma & \cos \sigma \end{bmatrix} \begin{bmatrix} \cos \alpha & u(l, r) \sin \alpha & 0 \\ -u(l, r) \sin \alpha & \cos \alpha & 0 \\ 0 & 0 & 1 \end{bmatrix} \\ &= \begin{bmatrix} \cos \alpha & u(l, r) \sin \alpha & 0 \\ -u(l, r) \sin \alpha \cos \sigma & \cos \alpha \cos \sigma & -\sin \sigma \\ -u(l, r) \sin \alpha \sin \sigma & \cos \alpha \sin \sigma & \cos \sigma \end{bmatrix} \end{aligned}$$""",
    ),
    lines=(127, 131),
    forms=(("factors", FACTORS), ("expanded", EXPANDED)),
    fixes=(),
    note='',
)

EQ5 = Printed(
    number=5,
    verdict="verified",
    title='kingpin angle θ_K from caster γ and inclination λ',
    blocks=(
        r"""$$\tan \theta_K = \tan \gamma \cos \lambda \quad (5)$$""",
    ),
    lines=(135,),
    forms=(("relation", r"\$\$(.*?)\\quad \(5\)"),),
    fixes=(),
    note='',
)

EQ6 = Printed(
    number=6,
    verdict="verified",
    title='kingpin frame (m_K)',
    blocks=(
        r"""$$\begin{pmatrix} x_K \\ y_K \\ z_K \end{pmatrix} = (m_K) \begin{pmatrix} x \\ y \\ z \end{pmatrix} \quad (6)$$""",
        r"""$$\begin{aligned} (m_K) &= \begin{bmatrix} \cos \theta_K & 0 & \sin \theta_K \\ 0 & 1 & 0 \\ -\sin \theta_K & 0 & \cos \theta_K \end{bmatrix} \begin{bmatrix} 1 & 0 & 0 \\ 0 & \cos \lambda & \sin \lambda \\ 0 & -\sin \lambda & \cos \lambda \end{bmatrix} \\ &= \begin{bmatrix} \cos \theta_K & -\sin \lambda \sin \theta_K & \cos \lambda \sin \theta_K \\ 0 & \cos \lambda & \sin \lambda \\ -\sin \theta_K & -\sin \lambda \cos \theta_K & \cos \lambda \cos \theta_K \end{bmatrix} \end{aligned}$$""",
    ),
    lines=(139, 143),
    forms=(("factors", FACTORS), ("expanded", EXPANDED)),
    fixes=(),
    note='',
)

EQ7 = Printed(
    number=7,
    verdict="verified-after-ocr-fix",
    title='wheel from road (m_r)(m_R)^{-1}',
    blocks=(
        r"""$$\begin{pmatrix} x_r \\ y_r \\ z_r \end{pmatrix} = (m_r) (m_R)^{-1} \begin{pmatrix} x_R \\ y_R \\ z_R \end{pmatrix} \quad (7)$$""",
        r"""$$(m_r) (m_R)^{-1} = \begin{bmatrix} \cos \alpha \cos \varphi \\ -u(l, r) \sin \alpha \cos \sigma \cos \varphi - \sin \sigma \sin \varphi \\ -u(l, r) \sin \alpha \sin \sigma \cos \varphi + \cos \sigma \sin \varphi \\ u(l, r) (\cos \alpha \sin \psi \sin \varphi + \sin \alpha \cos \psi) \\ u(l, r) \sin \sigma \sin \psi \cos \varphi - (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \cos \sigma \\ -u(l, r) \cos \sigma \sin \psi \cos \varphi - (\sin \alpha \sin \psi \sin \varphi - \cos \alpha \cos \psi) \sin \sigma \\ -\cos \alpha \cos \psi \sin \varphi + \sin \alpha \sin \psi \\ u(l, r) (\sin \alpha \cos \psi \sin \varphi + \cos \alpha \sin \psi) \cos \sigma - \sin \sigma \cos \psi \cos \varphi \\ u(l, r) (\sin \alpha \cos \psi \sin \varphi + \cos \alpha \sin \psi) \sin \sigma + \cos \sigma \cos \psi \cos \varphi \end{bmatrix}$$""",
    ),
    lines=(157, 159),
    forms=(("expanded", r"\(m_r\) \(m_R\)\^\{-1\} =(.*?)\$\$\Z"),),
    fixes=(
        OcrFix(
            name="one-column-matrix",
            category="layout",
            transform=regroup_column(3, 3),
            count=9,
            describe="regroup the 9 one-entry rows into a 3x3 matrix, column by column",
            reason="The 3x3 matrix of (7) is printed as a single column of its nine entries, first column "
            "first; entry 1 is row1·row1 of (4) and (1), entry 2 row2·row1, entry 4 row1·row2.",
            alternative_transform=regroup_rows(3, 3),
            alternative_reading="the nine entries read row by row (row-major): entries 1-3 the first row, "
            "4-6 the second, 7-9 the third",
        ),
    ),
    note="The printed matrix is the product (4)(1)^T; (1)'s inverse is its transpose, as the text says.",
)

RECORDS = (EQ1, EQ2, EQ3, EQ4, EQ5, EQ6, EQ7)
