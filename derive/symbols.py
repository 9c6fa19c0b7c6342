"""Every symbol of Irie & Ueda (1967), once.

(The rows of section "project", at the end, are not the paper's: quantities the project adds to
close the linkage from real hardpoints, such as d_JK.)

Irie, T. and Ueda, Y., "On the Motion of the Body-Wheel System of the
Automobile (I): Mechanics of the Front Wheel System", Hokkaido Univ. Fac. Eng.
Bulletin 43, 1-28 (1967), hdl 2115/40826.  This table covers sections 2-4.5:
equations (1)-(67) and the definitions in the text around them.  Section 5
(block-diagram labels such as [S], [K], [M_a], [R_c]) is out of scope.

What one row is
---------------
``PaperSymbol`` holds one quantity of the paper:

* ``name``: the code name, a valid Python identifier, used as the SymPy symbol
  name (``sym(name)``) and as the kernel argument name.  Names are
  case-sensitive, as the paper's notation is: ``x_L`` (lower-arm axis
  coordinate) and ``X_L`` (lower-arm force component) are different rows.
  A trailing ``_p`` is a prime (``X_L_p`` = X'_L, ``J_W_p`` = J'_W,
  ``x_e_p`` = x'_e), ``_r`` a wheel-frame (x_r y_r z_r) component, ``_K`` a
  king-pin-frame component, ``_dot`` / ``_dd`` a first / second time
  derivative.
* ``latex``: the canonical LaTeX, i.e. what the paper means after the OCR
  damage is repaired.  It need not occur verbatim in the OCR file.
* ``ocr_spellings``: the other LaTeX spellings the OCR text really uses for the
  same quantity (each one is a verbatim substring of
  ``shared/paper/irie-ueda-1967.txt``).  A spelling belongs to one row only;
  where the OCR uses one spelling for two quantities the row it most often
  means gets it and ``note`` says where it means the other.
  ``latex_names()`` maps every canonical and OCR spelling to its symbol and
  raises if two rows claim the same spelling.  A parser must match the
  longest spelling first (``\\theta`` is a prefix of ``\\theta_K``,
  ``d''`` of ``d'''``, ``x'_e`` of ``x'_e(T)``).
* ``unit``: SI, angles in rad ("1" = dimensionless).  Weights are forces (N).
* ``section``: the paper section where the quantity is defined.
* ``equations``: the equation numbers whose display contains the symbol under
  any of its spellings (including displays where the OCR prints it with
  another row's spelling, e.g. l_U for l_GH in (52), (53)), plus the equation
  a sentence right before sets up (x_{k(r)}, x'_{e(r)} before (37); x_k
  before (47)).  An empty tuple means the symbol appears only in the running
  text or a figure (intermediate axes, ξ η ζ axes, α_P, ...).  Unnumbered
  display lines are counted with the equation they belong to: the matrices
  after (1)-(4), (6), (7) and the definition of u with that equation; the
  plane equations after (10), Γ_K and κ_K with (11); the magnitude line of
  M_α with (41) and its component lines with (42); the wheel-plane lines
  before (43) with (43); the magnitude line of M_ψ with (44); Γ with (48).
* ``parity``: the mirror parity, below.
* ``note``: OCR confusions, ambiguities and conventions a later reader needs.

Frames and the side sign
------------------------
Each side has its own body frame xyz: origin at that side's lower-arm pivot
O, x forward, y OUTWARD, z up; the right side's frame is the mirror image of
the left side's.  u(l, r) = +1 for the left wheel and -1 for the right wheel.
The other frames (road x_R y_R z_R, lower arm x_L y_L z_L, upper arm
x_U y_U z_U, wheel x_r y_r z_r, king-pin x_K y_K z_K) are built from xyz by the
elementary rotations the text of section 2 describes, per side.

Mirror parity
-------------
Take a state and its mirror image (reflection in the vehicle's longitudinal
centre plane, which swaps the left and the right front-wheel systems).  A
quantity is

* ``"even"`` if it takes the same value on the mirrored side, expressed in
  that side's own frame: per-side geometry (camber sigma, top outward positive
  on both sides; king-pin inclination lam; caster gamma; theta_K; the arm
  angles theta_L, phi_L, theta_oa, theta_U, phi_U, theta_bc; eps; all lengths;
  own-frame coordinates of points; pitch phi, the rotation about the lateral
  axis, which is the mirror normal); the own-frame components of a polar
  vector (displacement, acceleration, force) are even too;
* ``"odd"`` if it changes sign: body-common quantities described the same way
  for both wheels about a forward or vertical axis (steer angle alpha, left
  turn positive on both wheels; roll psi; yaw angle and yaw rate; body side
  slip beta; ...), and the quantities the paper measures with one physical
  sense on both sides (alpha_R, alpha_K, theta_W, beta_F, the cornering force
  C and the camber thrust S_C, both positive towards the vehicle's left; the
  wheel rotation angles phi*_x, phi*_y, phi*_z of (40));
* ``"sign"`` for u itself (u -> -u);
* ``"unknown"`` where the paper does not settle it yet (reaction forces and
  moments, which are unknowns of the balance equations, and the quantities of
  the lost equations (45)-(46)); ``note`` then says which parity the printed
  equations suggest and why, for later tests to confirm.

A rule that follows from the text and that the classification here obeys: an
angle whose rotation the text gives with a side-dependent direction ("左輪系で
負、右輪系で正" and the like) enters the printed matrices without u and is
even; an angle rotated "in the same direction for both wheels" enters with u
(u sin alpha, u sin psi) and is odd.  Every printed transformation matrix is
therefore even.  A mirror check replaces u by -u and every odd symbol x by -x
and expects each printed formula to come back with its left-hand side's
parity.

Known OCR damage (details in the rows' notes)
---------------------------------------------
* wheel-frame subscript (r) printed (T) or (x); upper-arm subscript U printed V;
* \\chi for the king-pin inclination \\lambda (134 times);
* \\phi for the roll angle \\psi (in (23), and M_\\phi for M_\\psi), while the
  pitch is \\varphi; in (12), (14) the bare \\phi is ambiguous (see ``psi``);
  conversely \\psi is printed where \\varphi is meant in (33), (34);
* \\mathcal{A} (and "\\Delta u") for the tyre deformations \\Delta_u,
  \\Delta_v; k_{T_u}, k_{rw}, k_{rv} for the tyre stiffnesses;
* r_c for r_e; x'_c, y'_c for x'_e, y'_e; l_s for l_S; l_p / l_r for
  l_P / l_L; F_L for F_I; \\theta_{bo} for \\theta_{bc}; \\theta_B for
  \\theta_L;
* l_U is printed both for the upper-arm length BC and for the knuckle-arm
  length GH, which (54) prints l_H; the knuckle-arm length is the one row
  ``l_GH`` (there is no separate ``l_H`` row);
* the ξ/ζ components of (41) are both printed "z"; the LHS angle subscripts of
  (37)-(39) are damaged; (45), (46) and part of the text around (44) are lost.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache

import sympy


@dataclass(frozen=True)
class PaperSymbol:
    name: str
    latex: str
    meaning: str
    unit: str
    parity: str
    section: str
    equations: tuple[int, ...]
    ocr_spellings: tuple[str, ...] = ()
    real: bool = True
    note: str = ""
    # Where the quantity lives on a real car: the one range in which the audit, the tests and the
    # benchmark sample it (``DOMAINS`` below; a derivation or kernel widens or narrows it only where it
    # says so and why).  None: not sampled as an input.
    domain: tuple[float, float] | None = None


_PARITIES = ("even", "odd", "sign", "unknown")
_SECTIONS = ("2", "3", "4.1", "4.2", "4.3", "4.4", "4.5", "project")  # "project": not in the paper

# Notes reused by several rows.
_R_SUBSCRIPT = ("OCR prints the wheel-frame subscript (r) as (T) (and sometimes (x)) "
                "in (24)-(26), (33)-(39), (43), (48)-(54).")
_V_FOR_U = "OCR prints the upper-arm subscript U as V in (3), (49)-(51) and the text after (3)."
# X_r, Y_r, Z_r (34)-(36)
_SPINDLE_FORCE_EVEN = ("Own-frame (wheel-frame) component of a polar vector, the spindle's force on the wheel: "
                       "even, like the components of N, C, R, S_C (23)-(26).  (34)-(36) solved for it give it "
                       "from even terms only (the odd C, S_C and rho each times an odd direction), and the "
                       "cross-check spindle_force_obeys_the_mirror_rule of (34)-(36) confirms it.")
_KINGPIN_EVEN = ("  Even: the cross-check printed_terms_obey_the_mirror_rule of (49)-(54) finds every force "
                 "row even and every moment row odd term by term, so the mirrored corner's own-frame "
                 "solution is the same (tests/test_kingpin.py solves both wheels).")
_REACTION_EVEN = ("Reaction (unknown of the balance equations), so the text does not fix its "
                  "parity; own-frame component of a force, and every printed term of "
                  "{eqs} is even when it is even, so expected 'even'.")

SYMBOLS: tuple[PaperSymbol, ...] = (
    # ------------------------------------------------------------------
    # Section 2: coordinate systems and their transformations, (1)-(7)
    # ------------------------------------------------------------------
    PaperSymbol(
        "u", r"u(l, r)",
        "Side sign: +1 for the left-wheel system, -1 for the right-wheel system "
        "(definition after (1)).",
        "1", "sign", "2",
        (1, 4, 7, 8, 9, 10, 11, 12, 14, 23, 24, 25, 26, 27, 28, 30, 31, 32, 33, 35, 36,
         37, 38, 39, 40, 41, 42, 43, 44, 47, 48, 49, 50, 51, 52, 53, 54, 65),
        ocr_spellings=(r"u(l,r)",),
        note="Printed 'u(l, r)' (once 'u(l,r)' in (12), (14)); '-2u(l, r)' in Gamma_K of (11). "
             "A parser must not read 'u (...)' after a symbol as a function call.",
    ),
    PaperSymbol(
        "x", "x",
        "Body frame coordinate along x (forward); frame fixed in the body, origin at the "
        "lower-arm pivot O of each side (section 2, 車体座標系).",
        "m", "even", "2", (1, 2, 3, 4, 6, 11),
    ),
    PaperSymbol(
        "y", "y",
        "Body frame coordinate along y (outward on both sides).",
        "m", "even", "2", (1, 2, 3, 4, 6, 11),
    ),
    PaperSymbol(
        "z", "z",
        "Body frame coordinate along z (up).",
        "m", "even", "2", (1, 2, 3, 4, 6, 11),
    ),
    PaperSymbol(
        "x_R", "x_R",
        "Road frame coordinate x_R (路面座標系): xyz turned about y by the pitch phi, then "
        "about x_R by the roll psi (1).",
        "m", "even", "2", (1, 7),
    ),
    PaperSymbol(
        "y_R", "y_R", "Road frame coordinate y_R (1).", "m", "even", "2", (1, 7),
    ),
    PaperSymbol(
        "z_R", "z_R",
        "Road frame coordinate z_R, normal to the road (1); the road reaction N acts along it.",
        "m", "even", "2", (1, 7),
    ),
    PaperSymbol(
        "z_R_p", "z'_R",
        "Intermediate axis z'_R of the frame x_R y_R z'_R obtained from xyz by the pitch "
        "rotation alone (text before (1)).",
        "m", "even", "2", (),
    ),
    PaperSymbol(
        "phi", r"\varphi",
        "Pitch angle of the body: rotation of xyz about y (negative for the left, positive for "
        "the right wheel system as the text describes it) that starts the road frame (1).",
        "rad", "even", "2",
        (1, 7, 8, 9, 12, 14, 23, 24, 25, 26, 27, 28, 31, 32, 33, 34, 35, 36, 37, 38, 39),
        note="The OCR prints pitch as \\varphi almost everywhere.  The bare \\phi is given to "
             "psi (it means roll in (23)); in (12), (14) the bare \\phi may be pitch: the text "
             "before (12) has the longitudinal yaw-velocity term u(c+y'_e)θ̇ cos φ (cos ψ on "
             "the lateral term), so the denominator of (12) and (14) would be cos φ; "
             "physically one may expect the reverse (x-distance foreshortened by pitch).  "
             "Conversely \\psi is printed for \\varphi in 'cos α cos ψ' of (33) and (34) "
             "(compare (24), (25), (31)).  Mirror 'even': the matrix (m_R) carries no u on φ.",
    ),
    PaperSymbol(
        "psi", r"\psi",
        "Roll angle of the body: rotation about x_R in the negative direction for both wheel "
        "systems, completing the road frame (1).",
        "rad", "odd", "2",
        (1, 7, 8, 9, 12, 14, 23, 24, 25, 26, 27, 28, 31, 32, 33, 34, 35, 36, 37, 38, 39, 67),
        ocr_spellings=(r"\phi",),
        note="Bare \\phi means roll ψ in (23) (8 times; compare the third column of (7)). "
             "In (12) and (14) the bare \\phi (3 times) is ambiguous: the text before (12) "
             "writes (a+x'_e)θ̇ cos ψ for the lateral and u(c+y'_e)θ̇ cos φ for the "
             "longitudinal yaw-velocity component, so the numerator of (12) would carry ψ and "
             "the denominators of (12), (14) the pitch φ; a parser mapping \\phi to ψ must "
             "treat (12), (14) by hand.  Note that \\psi is also printed where pitch \\varphi "
             "is meant in (33), (34) ('cos α cos ψ').",
    ),
    PaperSymbol(
        "m_R", "m_R",
        "3x3 transformation matrix (m_R) from xyz to the road frame x_R y_R z_R (1).",
        "1", "even", "2", (1, 7),
        note="A matrix, not a scalar: the model builds it as sympy.Matrix; sym('m_R') is only "
             "a name placeholder.  Even: its entries use u only in u sin ψ (ψ odd).",
    ),
    PaperSymbol(
        "x_L", "x_L",
        "Lower-arm frame coordinate along x_L, the lower-arm rotation axis L (2).",
        "m", "even", "2", (2,),
        note="The text also names the directions (x_L), (y_L), (z_L) in the headings of "
             "(55)-(59).",
    ),
    PaperSymbol(
        "y_L", "y_L",
        "Lower-arm frame coordinate along y_L, the direction of the lower arm OA (2).",
        "m", "even", "2", (2,),
    ),
    PaperSymbol(
        "z_L", "z_L",
        "Lower-arm frame coordinate along z_L, normal to the arm and to its rotation axis (2).",
        "m", "even", "2", (2,),
    ),
    PaperSymbol(
        "x_L_p", "x'_L",
        "Intermediate axis x'_L of x'_L y'_L z, obtained from xyz by the rotation θ_L about z "
        "(text before (2)).",
        "m", "even", "2", (),
    ),
    PaperSymbol(
        "y_L_p", "y'_L",
        "Intermediate axis y'_L (after the θ_L rotation; the φ_L rotation is about it); the "
        "x_L y'_L plane is the reference plane of θ_oa (text before (2), (16)).",
        "m", "even", "2", (),
    ),
    PaperSymbol(
        "z_L_p", "z'_L",
        "Intermediate axis z'_L of x_L y'_L z'_L, after the φ_L rotation (text before (2)).",
        "m", "even", "2", (),
    ),
    PaperSymbol(
        "theta_L", r"\theta_L",
        "First Euler angle of the lower-arm frame: rotation of xyz about z (positive for the "
        "left, negative for the right wheel system) giving x'_L y'_L z; the angle between the "
        "projection of the lower-arm rotation axis L on the xy plane and the x axis (Fig. 2).",
        "rad", "even", "2", (2, 16, 49, 50, 51, 55, 56, 57, 58, 59),
        ocr_spellings=(r"\theta_B",),
        note="The relation after (2) is printed tan φ_L = tan φ'_L cos θ_B; by the upper-arm "
             "analogue tan φ_U = tan φ'_U cos θ_U (text after (3)) and by the geometry of the "
             "side view (tan φ' = tan φ / cos θ) θ_B is θ_L (OCR damage, not a new angle).  "
             "The paper states the geometric meaning only for θ_U; it is carried over to θ_L.",
    ),
    PaperSymbol(
        "phi_L", r"\phi_L",
        "Second Euler angle of the lower-arm frame: rotation about y'_L (negative for the left, "
        "positive for the right wheel system) that brings x'_L onto the lower-arm rotation "
        "axis L, i.e. the inclination of L to the xy plane; tan φ_L = tan φ'_L cos θ_L (text "
        "after (2), Fig. 3).",
        "rad", "even", "2", (2, 16, 49, 50, 51, 55, 56, 57, 58, 59),
        note="The paper spells the arm angles with \\phi (ϕ), distinct from the pitch \\varphi.",
    ),
    PaperSymbol(
        "phi_L_p", r"\phi'_L",
        "Side-view angle of the lower-arm rotation axis L (Fig. 3): inclination of the "
        "projection of L on the xz plane; tan φ_L = tan φ'_L cos θ_L (text after (2)).",
        "rad", "even", "2", (),
    ),
    PaperSymbol(
        "theta_oa", r"\theta_{oa}",
        "Third Euler angle of the lower-arm frame: the angle between the lower arm OA and the "
        "x_L y'_L plane, a rotation about x_L (negative for the left, positive for the right "
        "wheel system) (2); computed by (16).",
        "rad", "even", "2", (2, 16, 49, 50, 51, 56, 57, 58),
    ),
    PaperSymbol(
        "m_L", "m_L",
        "3x3 transformation matrix (m_L) from xyz to the lower-arm frame (2).",
        "1", "even", "2", (2,),
        note="A matrix, not a scalar (see m_R).",
    ),
    PaperSymbol(
        "x_U", "x_U",
        "Upper-arm frame coordinate along x_U, the upper-arm rotation axis U (3).",
        "m", "even", "2", (3,),
        ocr_spellings=("x_V",),
        note=_V_FOR_U,
    ),
    PaperSymbol(
        "y_U", "y_U",
        "Upper-arm frame coordinate along y_U, the direction of the upper arm CB (3).",
        "m", "even", "2", (3,),
        ocr_spellings=("y_V",),
        note=_V_FOR_U,
    ),
    PaperSymbol(
        "z_U", "z_U",
        "Upper-arm frame coordinate along z_U, normal to the upper arm and its axis (3).",
        "m", "even", "2", (3,),
        ocr_spellings=("z_V",),
        note=_V_FOR_U,
    ),
    PaperSymbol(
        "y_U_p", "y'_U",
        "Intermediate axis y'_U of the upper-arm frame (analogue of y'_L); the x_U y'_U plane is "
        "the reference plane of θ_bc (text after (3), heading of (17)).",
        "m", "even", "2", (),
        ocr_spellings=("y'_V",),
        note=_V_FOR_U,
    ),
    PaperSymbol(
        "theta_U", r"\theta_U",
        "Angle between the projection of the upper-arm rotation axis U on the xy plane and the "
        "x axis (Fig. 2); first Euler angle of the upper-arm frame (3).",
        "rad", "even", "2", (3, 17, 49, 50, 51, 52, 53),
        ocr_spellings=(r"\theta_V",),
        note=_V_FOR_U + "  (17), (52), (53) print θ_U correctly.",
    ),
    PaperSymbol(
        "phi_U", r"\phi_U",
        "Inclination of the upper-arm rotation axis U: second Euler angle of the upper-arm "
        "frame, given by the side-view angle φ'_U of Fig. 3 through tan φ_U = tan φ'_U cos θ_U "
        "(text after (3)).",
        "rad", "even", "2", (3, 17, 49, 50, 51, 52, 53),
        ocr_spellings=(r"\phi_V",),
        note=_V_FOR_U,
    ),
    PaperSymbol(
        "phi_U_p", r"\phi'_U",
        "Side-view angle of the upper-arm rotation axis U (Fig. 3); tan φ_U = tan φ'_U cos θ_U "
        "(text after (3)).",
        "rad", "even", "2", (),
        ocr_spellings=(r"\phi'_V",),
        note=_V_FOR_U,
    ),
    PaperSymbol(
        "theta_bc", r"\theta_{bc}",
        "Angle between the upper arm BC and the x_U y'_U plane (analogue of θ_oa): third Euler "
        "angle of the upper-arm frame (3); computed by (17).",
        "rad", "even", "2", (3, 17, 49, 50, 51, 52, 53),
        ocr_spellings=(r"\theta_{bo}",),
        note="(17) prints its left-hand side as \\theta_{bo}.",
    ),
    PaperSymbol(
        "m_U", "m_U",
        "3x3 transformation matrix (m_U) from xyz to the upper-arm frame (3).",
        "1", "even", "2", (3,),
        ocr_spellings=("m_V",),
        note="A matrix, not a scalar (see m_R).  " + _V_FOR_U,
    ),
    PaperSymbol(
        "x_r", "x_r",
        "Wheel frame coordinate along x_r (車輪座標系): xyz turned about z by the steer angle "
        "α, then about x_r by the camber σ (4).",
        "m", "even", "2", (4, 7),
        ocr_spellings=("x_T",),
        note="Printed x_T in 'x_T y_T z_T 座標系' before (43) and (48).",
    ),
    PaperSymbol(
        "y_r", "y_r",
        "Wheel frame coordinate along y_r, the wheel spin axis (wheel plane y_r = const., text "
        "before (8)).",
        "m", "even", "2", (4, 7),
        ocr_spellings=("y_T",),
        note="Printed y_T before (43) and (48).",
    ),
    PaperSymbol(
        "z_r", "z_r",
        "Wheel frame coordinate along z_r, in the wheel plane (4).",
        "m", "even", "2", (4, 7),
        ocr_spellings=("z_T",),
        note="Printed z_T before (43), (48) and in the heading of (39).",
    ),
    PaperSymbol(
        "alpha", r"\alpha",
        "Steering angle seen from the body frame: rotation of xyz about z in the positive "
        "direction, left steer positive for both wheels (text before (4)).",
        "rad", "odd", "2",
        (4, 7, 8, 9, 11, 23, 24, 25, 26, 27, 28, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40,
         43, 48, 49, 50, 51, 52, 53, 54),
        note="Enters the matrices as u sin α.  Fig. 6 plots α against the Pitman-arm angle α_P.",
    ),
    PaperSymbol(
        "sigma", r"\sigma",
        "Camber angle: rotation about x_r (negative for the left, positive for the right wheel "
        "system), positive when the top of the wheel leans outward on both sides (4).",
        "rad", "even", "2",
        (4, 7, 8, 9, 23, 24, 25, 26, 27, 28, 30, 31, 32, 33, 35, 36, 37, 38, 39, 40, 43, 48,
         49, 50, 51, 52, 53, 54),
        note="Camber against the body vertical; σ_R (9) is the camber against the road.",
    ),
    PaperSymbol(
        "m_r", "m_r",
        "3x3 transformation matrix (m_r) from xyz to the wheel frame (4); (m_r)(m_R)^{-1} "
        "transforms road to wheel frame (7).",
        "1", "even", "2", (4, 7),
        note="A matrix, not a scalar (see m_R).  Case-distinct from m_R.",
    ),
    PaperSymbol(
        "x_K", "x_K",
        "King-pin frame coordinate along x_K (キングピン座標系) (6).",
        "m", "even", "2", (6, 11, 43),
        ocr_spellings=("x_{(K)}",),
        note="x_{(K)} (subscript (K) = 'in the king-pin frame') is the running x_K coordinate in "
             "the wheel-plane equations after (10) and before (43).",
    ),
    PaperSymbol(
        "y_K", "y_K",
        "King-pin frame coordinate along y_K (6).",
        "m", "even", "2", (6, 11, 43),
        ocr_spellings=("y_{(K)}",),
    ),
    PaperSymbol(
        "z_K", "z_K",
        "King-pin frame coordinate along z_K, the king-pin direction AB (6).",
        "m", "even", "2", (6, 11, 43),
        ocr_spellings=("z_{(K)}",),
    ),
    PaperSymbol(
        "z_K_p", "z'_K",
        "Intermediate axis z'_K of x y_K z'_K, obtained from xyz by the λ rotation about x "
        "(text before (5)).",
        "m", "even", "2", (),
    ),
    PaperSymbol(
        "lam", r"\lambda",
        "King-pin inclination (キングピン傾角): rotation of xyz about x (positive for the left, "
        "negative for the right wheel system) giving x y_K z'_K (text before (5)).",
        "rad", "even", "2", (5, 6, 11, 43, 47, 48, 49, 50, 51, 52, 53, 54),
        ocr_spellings=(r"\chi",),
        note="OCR prints \\chi for λ 134 times (the plane equations before (11), (43), (47), "
             "(48), (49)-(54)); λ itself appears in (5), (6), Γ_K and κ_K of (11) and the "
             "last line of (54).  \\chi is used for nothing else.",
    ),
    PaperSymbol(
        "gamma", r"\gamma",
        "Caster angle (キャスタ角) of the king-pin; tan θ_K = tan γ cos λ (5), Fig. 4.",
        "rad", "even", "2", (5,),
        note="The text before (5) also writes キャスト角 (caster) for the angle produced by the "
             "θ_K rotation.",
    ),
    PaperSymbol(
        "theta_K", r"\theta_K",
        "Rotation angle about y_K (negative for the left, positive for the right wheel system) "
        "that completes the king-pin frame; tan θ_K = tan γ cos λ (5), Fig. 4.",
        "rad", "even", "2", (5, 6, 11, 43, 47, 48, 49, 51, 52, 53, 54),
    ),
    PaperSymbol(
        "m_rR", r"(m_r)(m_R)^{-1}",
        "3x3 transformation matrix (m_r)(m_R)^{-1} from the road frame x_R y_R z_R to the wheel frame "
        "x_r y_r z_r (7).",
        "1", "even", "2", (7,),
        note="The product of (4) and the inverse (= transpose) of (1); a matrix, like m_R.",
    ),
    PaperSymbol(
        "m_K", "m_K",
        "3x3 transformation matrix (m_K) from xyz to the king-pin frame (6).",
        "1", "even", "2", (6,),
        note="A matrix, not a scalar (see m_R).",
    ),
    # ------------------------------------------------------------------
    # Section 3: geometric relations of the front-wheel system, (8)-(22)
    # ------------------------------------------------------------------
    PaperSymbol(
        "alpha_R", r"\alpha_R",
        "Ground steering angle (対地舵角): steer angle against the road; its tangent is the slope, "
        "in x_R y_R z_R, of the line where the wheel plane (y_r = const.) meets the road "
        "(z_R = const.) (8).",
        "rad", "odd", "3", (8, 15, 26, 27, 28, 33, 34, 35, 36, 37, 38, 39),
        note="Odd: numerator of (8) odd, denominator even under the mirror.",
    ),
    PaperSymbol(
        "alpha_P", r"\alpha_P",
        "Pitman-arm rotation angle, the abscissa of Fig. 6 (steer angle α of the left wheel "
        "against α_P) (text after (8)).",
        "rad", "odd", "3", (),
        note="Text/figure only (printed as Unicode α_P in the prose).  Parity: the text says "
             "the right wheel's curve is Fig. 6 turned 180° about the origin, "
             "α_right(α_P) = -α_left(-α_P), which is what an odd α_P (one steering input, "
             "same sign convention as α) gives; the paper states no sign convention.",
    ),
    PaperSymbol(
        "Delta_z_a", r"\Delta z_a",
        "Vertical displacement of the lower end A of the king-pin (キングピン下端の上下変位), "
        "the parameter of Figs. 6-10 (text after (8)).",
        "m", "even", "3", (),
        note="Text/figure only (printed as Unicode Δz_a).",
    ),
    PaperSymbol(
        "Delta_alpha", r"\Delta\alpha",
        "Increment of the steering angle (舵角の変化量), Fig. 8 (text after (8)).",
        "rad", "odd", "3", (),
        note="Text/figure only.",
    ),
    PaperSymbol(
        "sigma_R", r"\sigma_R",
        "Ground camber angle (対地キャンバ角): its sine is the projection on z_R of a unit length "
        "on the wheel spindle (9).",
        "rad", "even", "3", (9, 40, 65),
        note="Even: (9) is even under the mirror.",
    ),
    PaperSymbol(
        "lambda_W_K", r"\lambda_{W(K)}",
        "x_K direction cosine of the wheel spindle, positive direction JK (10), Fig. 11.",
        "1", "even", "3", (10,),
    ),
    PaperSymbol(
        "mu_W_K", r"\mu_{W(K)}",
        "y_K direction cosine of the wheel spindle JK (10).",
        "1", "even", "3", (10,),
    ),
    PaperSymbol(
        "nu_W_K", r"\nu_{W(K)}",
        "z_K direction cosine of the wheel spindle JK (10).",
        "1", "even", "3", (10,),
    ),
    PaperSymbol(
        "eps", r"\varepsilon",
        "Angle between the king-pin and the wheel spindle (10), Fig. 11.",
        "rad", "even", "3", (10, 11, 42, 43, 47, 48, 52, 53, 54),
    ),
    PaperSymbol(
        "alpha_K", r"\alpha_K",
        "King-pin rotation angle (キングピン回転角): rotation of the spindle about the king-pin "
        "(10), (11), Fig. 13.",
        "rad", "odd", "3", (10, 11, 43, 47, 48, 52, 53, 54),
        note="Odd: (11) is odd (numerator and κ_K odd, Γ_K even); α_K is close to α (Fig. 13).  "
             "(11) prints sqrt(Γ_K tan ε); probably sqrt(Γ_K) tan ε is meant (audit).",
    ),
    PaperSymbol(
        "x_k_K", r"x_{k(K)}",
        "x_K coordinate of the wheel centre K (end of the spindle JK) in the king-pin frame "
        "(wheel-plane equation after (10) and before (43)).",
        "m", "even", "3", (11, 43),
    ),
    PaperSymbol(
        "y_k_K", r"y_{k(K)}",
        "y_K coordinate of the wheel centre K in the king-pin frame (after (10), before (43)).",
        "m", "even", "3", (11, 43),
    ),
    PaperSymbol(
        "z_k_K", r"z_{k(K)}",
        "z_K coordinate of the wheel centre K in the king-pin frame (after (10), before (43)).",
        "m", "even", "3", (11, 43),
    ),
    PaperSymbol(
        "Gamma_K", r"\Gamma_K",
        "Auxiliary quantity of the king-pin rotation angle (11).",
        "1", "even", "3", (11,),
        note="Printed with a factor cos ε in its first term; to be checked by the audit.",
    ),
    PaperSymbol(
        "kappa_K", r"\kappa_K",
        "Auxiliary phase angle of the king-pin rotation angle (11).",
        "rad", "odd", "3", (11,),
    ),
    PaperSymbol(
        "V", "V",
        "Travelling speed of the body centre of gravity (Fig. 14, text before (12)).",
        "m/s", "even", "3", (12, 14),
    ),
    PaperSymbol(
        "beta", r"\beta",
        "Side-slip angle of the body at its centre of gravity (Fig. 14, text before (12)).",
        "rad", "odd", "3", (12, 14),
    ),
    PaperSymbol(
        "yaw_rate", r"\dot{\theta}",
        "Yawing angular velocity of the body (車体ヨーイング θ̇), Fig. 14, (12), (14).",
        "rad/s", "odd", "3", (12, 14),
    ),
    PaperSymbol(
        "a", "a",
        "Fore-and-aft distance between the body centre of gravity and the front-wheel-system "
        "origin (lower-arm pivot O) (text before (12)).",
        "m", "even", "3", (12,),
    ),
    PaperSymbol(
        "c", "c",
        "Lateral distance between the body centre of gravity and the front-wheel-system origin "
        "O (text before (12)).",
        "m", "even", "3", (12, 14, 67),
    ),
    PaperSymbol(
        "x_e_p", "x'_e",
        "x coordinate, in the wheel system's xyz frame, of the tyre contact centre E' after "
        "tyre deformation (text before (12); (30)).",
        "m", "even", "3", (12, 30),
        ocr_spellings=("x'_c",),
        note="(12) and the text before it print x'_c (c for e).",
    ),
    PaperSymbol(
        "y_e_p", "y'_e",
        "y coordinate (xyz) of the deformed tyre contact centre E' (text before (12); (30)).",
        "m", "even", "3", (12, 14, 30),
        ocr_spellings=("y'_c",),
        note="(12), (14) and the text before (12) print y'_c.",
    ),
    PaperSymbol(
        "z_e_p", "z'_e",
        "z coordinate (xyz) of the deformed tyre contact centre E' (30).",
        "m", "even", "4.1", (30,),
    ),
    PaperSymbol(
        "theta_W", r"\theta_W",
        "Angle between the body's fore-and-aft direction and the direction of travel of the "
        "tyre contact centre (12), Fig. 14.",
        "rad", "odd", "3", (12, 14, 15, 24, 25, 27, 28, 31, 32, 34, 35, 36, 37, 38, 39),
    ),
    PaperSymbol(
        "omega", r"\omega",
        "Wheel rotation angular velocity (車輪回転角速度) (13).",
        "rad/s", "even", "3", (13, 40, 42),
        note="Positive for forward rolling on both wheels (V_F = ω r_e cos β_F > 0).  The paper's "
             "wheel angle rate about y is φ̇*_y = u ω (40).",
    ),
    PaperSymbol(
        "V_F", "V_F",
        "Speed at the tyre contact centre (13), given by (14).",
        "m/s", "even", "3", (13, 14, 34, 35, 36),
    ),
    PaperSymbol(
        "r_e", "r_e",
        "Effective radius of the wheel (有効半径) (13); r_e = r - Δ_v (29).",
        "m", "even", "4.1", (13, 29, 37, 38),
        ocr_spellings=("r_c",),
        note="(13) and the text after it print r_c; defined in (29) ('後述').",
    ),
    PaperSymbol(
        "beta_F", r"\beta_F",
        "Side-slip angle of the front wheel (前輪横すべり角), β_F = α_R - θ_W (15), Fig. 14.",
        "rad", "odd", "3", (13, 15, 63, 64),
        note="(64) raises β_F to the power n: R even needs |β_F|^n or an even n.",
    ),
    PaperSymbol(
        "x_a", "x_a",
        "x coordinate of the outer end A of the lower arm (ball joint, lower end of the "
        "king-pin) (16).",
        "m", "even", "3", (16, 22),
    ),
    PaperSymbol(
        "y_a", "y_a", "y coordinate of the lower ball joint A (16).", "m", "even", "3", (16, 22),
    ),
    PaperSymbol(
        "z_a", "z_a", "z coordinate of the lower ball joint A (16).", "m", "even", "3", (16, 22),
    ),
    PaperSymbol(
        "l_L", "l_L",
        "Length of the lower arm OA (16).",
        "m", "even", "3", (16, 22, 58, 59),
        ocr_spellings=("l_r",),
        note="(22) prints l_p / l_r; the text says 'the ratio of OP to the arm length', so l_r "
             "is l_L.",
    ),
    PaperSymbol(
        "x_b", "x_b",
        "x coordinate of the outer end B of the upper arm (upper ball joint, upper end of the "
        "king-pin) (17).",
        "m", "even", "3", (17,),
    ),
    PaperSymbol(
        "y_b", "y_b", "y coordinate of the upper ball joint B (17).", "m", "even", "3", (17,),
    ),
    PaperSymbol(
        "z_b", "z_b", "z coordinate of the upper ball joint B (17).", "m", "even", "3", (17,),
    ),
    PaperSymbol(
        "x_c", "x_c",
        "x coordinate of the rotation centre C (pivot) of the upper arm (17).",
        "m", "even", "3", (17,),
        note="Not the OCR's x'_c of (12), which is x'_e.",
    ),
    PaperSymbol(
        "y_c", "y_c", "y coordinate of the upper-arm pivot C (17).", "m", "even", "3", (17,),
        note="Not the OCR's y'_c of (12), (14), which is y'_e.",
    ),
    PaperSymbol(
        "z_c", "z_c", "z coordinate of the upper-arm pivot C (17).", "m", "even", "3", (17,),
    ),
    PaperSymbol(
        "l_U", "l_U",
        "Length of the upper arm BC (17), (62).",
        "m", "even", "3", (17, 62),
        note="The paper also names the knuckle-arm length GH l_U, in (52), (53) and in the list "
             "after (54) ('l_J, l_K, l_U, l_G, l_B はそれぞれ AJ, JK, GH, AG, AB の長さ', line 743); "
             "that quantity is the row l_GH (l_H in (54)), and the records of (52), (53) read their "
             "l_U so (the paper's notation, derive.paper.Notation).",
    ),
    PaperSymbol(
        "lambda_I", r"\lambda_I",
        "x direction cosine of the tie rod, positive direction HI (18).",
        "1", "even", "3", (18, 49, 51, 52, 53, 54),
    ),
    PaperSymbol(
        "mu_I", r"\mu_I", "y direction cosine of the tie rod HI (18).",
        "1", "even", "3", (18, 49, 50, 51, 52, 53, 54),
    ),
    PaperSymbol(
        "nu_I", r"\nu_I", "z direction cosine of the tie rod HI (18).",
        "1", "even", "3", (18, 49, 50, 51, 52, 53, 54),
    ),
    PaperSymbol(
        "x_h", "x_h",
        "x coordinate of the tie-rod end H on the knuckle arm GH (18).",
        "m", "even", "3", (18,),
    ),
    PaperSymbol("y_h", "y_h", "y coordinate of the tie-rod end H (18).", "m", "even", "3", (18,)),
    PaperSymbol("z_h", "z_h", "z coordinate of the tie-rod end H (18).", "m", "even", "3", (18,)),
    PaperSymbol(
        "x_i", "x_i",
        "x coordinate of the inner tie-rod end I, driven by the steering linkage along a path "
        "constrained in the body (text of section 2, (18)).",
        "m", "even", "3", (18,),
        note="Moves with the steering input; even (the mirrored state has the mirrored "
             "steering input, so the own-frame coordinates agree).",
    ),
    PaperSymbol("y_i", "y_i", "y coordinate of the inner tie-rod end I (18).", "m", "even", "3",
                (18,)),
    PaperSymbol("z_i", "z_i", "z coordinate of the inner tie-rod end I (18).", "m", "even", "3",
                (18,)),
    PaperSymbol(
        "l_I", "l_I", "Length of the tie rod HI (18).", "m", "even", "3", (18,),
    ),
    PaperSymbol(
        "lambda_S", r"\lambda_S",
        "x direction cosine of the shock absorber / suspension spring PQ, positive direction PQ "
        "(19).",
        "1", "even", "3", (19, 55, 56, 57, 58, 59),
    ),
    PaperSymbol(
        "mu_S", r"\mu_S", "y direction cosine of the shock absorber PQ (19).",
        "1", "even", "3", (19, 55, 56, 57, 58, 59),
    ),
    PaperSymbol(
        "nu_S", r"\nu_S", "z direction cosine of the shock absorber PQ (19).",
        "1", "even", "3", (19, 55, 56, 57, 58, 59),
    ),
    PaperSymbol(
        "x_p", "x_p",
        "x coordinate of the lower end P of the shock absorber (spring seat on the lower arm, "
        "moves with the arm) (19).",
        "m", "even", "3", (19, 20, 22),
    ),
    PaperSymbol("y_p", "y_p", "y coordinate of the spring seat P on the lower arm (19).",
                "m", "even", "3", (19, 20, 22)),
    PaperSymbol("z_p", "z_p", "z coordinate of the spring seat P on the lower arm (19).",
                "m", "even", "3", (19, 20, 22)),
    PaperSymbol(
        "x_q", "x_q",
        "x coordinate of the upper end Q of the shock absorber, fixed in the body (19).",
        "m", "even", "3", (19, 20),
    ),
    PaperSymbol("y_q", "y_q", "y coordinate of the body-side end Q of the shock absorber (19).",
                "m", "even", "3", (19, 20)),
    PaperSymbol("z_q", "z_q", "z coordinate of the body-side end Q of the shock absorber (19).",
                "m", "even", "3", (19, 20)),
    PaperSymbol(
        "l_s", "l_S",
        "Length of the shock absorber PQ (suspension spring length, 懸架ばね長) (19), (20).",
        "m", "even", "3", (19, 20, 21),
        ocr_spellings=("l_s",),
        note="(19) and the text print l_S, (20) and (21) print l_s; one quantity.",
    ),
    PaperSymbol(
        "l_s0", r"l_{S(0)}",
        "Free (natural) length of the suspension spring (自然長 l_{s(0)}) (21).",
        "m", "even", "3", (21,),
        ocr_spellings=(r"l_{s(0)}",),
        note="Printed l_{s(0)}; canonical spelled with S to match l_S.",
    ),
    PaperSymbol(
        "delta", r"\delta",
        "Deflection of the suspension spring, δ = l_{S(0)} - l_S, positive in compression (21).",
        "m", "even", "3", (21, 66),
    ),
    PaperSymbol(
        "l_P", "l_P",
        "Length OP from the lower-arm pivot O to the spring seat P; x_p/x_a = l_P/l_L (22).",
        "m", "even", "3", (22, 58, 59),
        ocr_spellings=("l_p",),
        note="(22) prints l_p / l_r (= l_P / l_L); (58), (59) print l_P.",
    ),
    # ------------------------------------------------------------------
    # Section 4.1: equations of motion of the wheel, (23)-(40)
    # ------------------------------------------------------------------
    PaperSymbol(
        "N", "N",
        "Road reaction (路面反力), normal to the road along z_R, acting at E'' (Figs. 15, 16; (23)).",
        "N", "even", "4.1", (23, 27, 28, 34, 35, 36, 37, 38, 39, 64),
    ),
    PaperSymbol(
        "C_force", "C",
        "Cornering force (コーナリング・フォース), acting at E''' (Figs. 15, 16; (24)); C = K_F β_F "
        "(63).",
        "N", "odd", "4.1", (24, 27, 28, 34, 35, 36, 37, 38, 39, 63),
        note="By (24) its road-frame direction is (-sin θ_W, u cos θ_W, 0): in the road plane, "
             "normal to the contact centre's travel, positive towards the vehicle's left on "
             "both wheels; odd, as C = K_F β_F (63) confirms.  (24), (25) are printed '(at E'')' "
             "but (37)-(39) put C and R at distance d''' (E''').  Code name avoids the point C "
             "(x_c, y_c, z_c).",
    ),
    PaperSymbol(
        "R_force", "R",
        "Road (rolling) resistance (路面抵抗), acting at E''' (Figs. 15, 16; (25)); (64).",
        "N", "even", "4.1", (25, 27, 28, 34, 35, 36, 37, 38, 39, 64),
        note="By (25) its road-frame direction is -(cos θ_W, u sin θ_W, 0), against the travel "
             "of the contact centre; even.  (64) is even only with |β_F|^n or an even n.",
    ),
    PaperSymbol(
        "S_C", "S_C",
        "Camber thrust (キャンバ・スラスト), acting at E* (Figs. 15, 16; (26)); S_C = u C_C σ_R "
        "(65).",
        "N", "odd", "4.1", (26, 27, 28, 34, 35, 36, 37, 38, 39, 65),
        note="By (26) its road-frame direction is (-sin α_R, u cos α_R, 0), normal to the wheel "
             "heading, positive towards the vehicle's left; odd, as (65) confirms.",
    ),
    PaperSymbol(
        "X_r", "X_r",
        "x_r component of the force acting on the wheel centre from the wheel spindle (text "
        "before (23); (34)).",
        "N", "even", "4.1", (34, 49, 50, 51, 52, 53, 54),
        ocr_spellings=("X_T",),
        note=_SPINDLE_FORCE_EVEN + "  Printed X_T in (49)-(54), where the king-pin part receives -X_r.",
    ),
    PaperSymbol(
        "Y_r", "Y_r",
        "y_r component of the force acting on the wheel centre from the wheel spindle (35).",
        "N", "even", "4.1", (35, 49, 50, 51, 52, 53),
        ocr_spellings=("Y_T",),
        note=_SPINDLE_FORCE_EVEN + "  Printed Y_T in (49)-(53).",
    ),
    PaperSymbol(
        "Z_r", "Z_r",
        "z_r component of the force acting on the wheel centre from the wheel spindle (36).",
        "N", "even", "4.1", (36, 49, 50, 51, 52, 53, 54),
        ocr_spellings=("Z_T",),
        note=_SPINDLE_FORCE_EVEN + "  Printed Z_T in (49)-(54).",
    ),
    PaperSymbol(
        "N_x_r", r"N_{x(r)}", "x_r component of the road reaction N (23).",
        "N", "even", "4.1", (23,),
    ),
    PaperSymbol(
        "N_y_r", r"N_{y(r)}", "y_r component of the road reaction N (23).",
        "N", "even", "4.1", (23,),
    ),
    PaperSymbol(
        "N_z_r", r"N_{z(r)}", "z_r component of the road reaction N (23).",
        "N", "even", "4.1", (23,),
    ),
    PaperSymbol(
        "C_x_r", r"C_{x(r)}", "x_r component of the cornering force C (24).",
        "N", "even", "4.1", (24,), ocr_spellings=(r"C_{x(T)}",), note=_R_SUBSCRIPT,
    ),
    PaperSymbol(
        "C_y_r", r"C_{y(r)}", "y_r component of the cornering force C (24).",
        "N", "even", "4.1", (24,), ocr_spellings=(r"C_{y(T)}",), note=_R_SUBSCRIPT,
    ),
    PaperSymbol(
        "C_z_r", r"C_{z(r)}", "z_r component of the cornering force C (24).",
        "N", "even", "4.1", (24,), ocr_spellings=(r"C_{z(T)}",), note=_R_SUBSCRIPT,
    ),
    PaperSymbol(
        "R_x_r", r"R_{x(r)}", "x_r component of the road resistance R (25).",
        "N", "even", "4.1", (25,), ocr_spellings=(r"R_{x(T)}",), note=_R_SUBSCRIPT,
    ),
    PaperSymbol(
        "R_y_r", r"R_{y(r)}", "y_r component of the road resistance R (25).",
        "N", "even", "4.1", (25,), ocr_spellings=(r"R_{y(T)}",), note=_R_SUBSCRIPT,
    ),
    PaperSymbol(
        "R_z_r", r"R_{z(r)}", "z_r component of the road resistance R (25).",
        "N", "even", "4.1", (25,), ocr_spellings=(r"R_{z(T)}",), note=_R_SUBSCRIPT,
    ),
    PaperSymbol(
        "S_C_x_r", r"S_{Cx(r)}", "x_r component of the camber thrust S_C (26).",
        "N", "even", "4.1", (26,), ocr_spellings=(r"S_{C_x(T)}",), note=_R_SUBSCRIPT,
    ),
    PaperSymbol(
        "S_C_y_r", r"S_{Cy(r)}", "y_r component of the camber thrust S_C (26).",
        "N", "even", "4.1", (26,), ocr_spellings=(r"S_{C_y(T)}",), note=_R_SUBSCRIPT,
    ),
    PaperSymbol(
        "S_C_z_r", r"S_{Cz(r)}", "z_r component of the camber thrust S_C (26).",
        "N", "even", "4.1", (26,), ocr_spellings=(r"S_{C_z(T)}",), note=_R_SUBSCRIPT,
    ),
    PaperSymbol(
        "Delta_u", r"\Delta_u",
        "Lateral deformation of the tyre (タイヤの横変形量), along y_r: the y_r force components "
        "over k_Tu (27).",
        "m", "even", "4.1", (27, 30, 37, 39),
        ocr_spellings=(r"\mathcal{A}_u", r"\Delta u"),
        note="(27) prints \\Delta_u, (30) \\mathcal{A}_u, (37)-(39) '\\Delta u' (which a parser "
             "could read as Δ·u with u the side sign).",
    ),
    PaperSymbol(
        "Delta_v", r"\Delta_v",
        "Vertical deformation of the tyre (縦変形量), along z_r: the z_r force components over "
        "k_Tv (28).",
        "m", "even", "4.1", (28, 29, 30),
        ocr_spellings=(r"\mathcal{A}_v",),
        note="Always printed \\mathcal{A}_v.",
    ),
    PaperSymbol(
        "k_Tu", r"k_{Tu}",
        "Lateral stiffness of the tyre (タイヤの横剛性) (27).",
        "N/m", "even", "4.1", (27,),
        ocr_spellings=(r"k_{T_u}", r"k_{rw}"),
        note="(27) prints k_{T_u}; the definition after (28) prints k_{rw}.",
    ),
    PaperSymbol(
        "k_Tv", r"k_{Tv}",
        "Vertical stiffness of the tyre (縦剛性) (28).",
        "N/m", "even", "4.1", (28,),
        ocr_spellings=(r"k_{rv}",),
        note="Printed k_{rv} in (28) and in the definition after it.",
    ),
    PaperSymbol(
        "r", "r",
        "Unloaded radius of the wheel (無荷重時の半径) (29).",
        "m", "even", "4.1", (29,),
        note="Not the r of u(l, r) or of the subscript (r).",
    ),
    PaperSymbol(
        "x_e", "x_e",
        "x coordinate (xyz) of the lowest point E of the wheel, tyre deformation ignored (30).",
        "m", "even", "4.1", (30,),
    ),
    PaperSymbol("y_e", "y_e", "y coordinate (xyz) of the lowest point E of the wheel (30).",
                "m", "even", "4.1", (30,)),
    PaperSymbol("z_e", "z_e", "z coordinate (xyz) of the lowest point E of the wheel (30).",
                "m", "even", "4.1", (30,)),
    PaperSymbol(
        "x_e_p_r", r"x'_{e(r)}",
        "x_r coordinate of the deformed contact centre E' in the wheel frame ((31)-(33), text "
        "before (37)).",
        "m", "even", "4.1", (31, 32, 33, 37),
        ocr_spellings=(r"x'_{e''(r)}", r"x_e'(r)", r"x'_e(T)"),
        note="Right-hand side of (31) printed x'_{e''(r)}, of (32) x'_{e'''}(r) (that spelling "
             "is given to x_e3_r, its left-hand side), of (33) x_e'(r); x'_e(T) before (37).",
    ),
    PaperSymbol(
        "y_e_p_r", r"y'_{e(r)}",
        "y_r coordinate of the deformed contact centre E' in the wheel frame ((31)-(33), text "
        "before (37)).",
        "m", "even", "4.1", (31, 32, 33, 37),
        ocr_spellings=(r"y'_{e''(r)}", r"y_e'(r)", r"y'_e(T)"),
        note="As x_e_p_r.",
    ),
    PaperSymbol(
        "z_e_p_r", r"z'_{e(r)}",
        "z_r coordinate of the deformed contact centre E' in the wheel frame ((31)-(33), text "
        "before (37)).",
        "m", "even", "4.1", (31, 32, 33, 37),
        ocr_spellings=(r"z'_{e''(r)}", r"z_e'(r)", r"z'_e(T)"),
        note="As x_e_p_r.",
    ),
    PaperSymbol(
        "x_e2_r", r"x_{e''(r)}",
        "x_r coordinate of E'', the point of action of the road reaction N (31), Fig. 16.",
        "m", "even", "4.1", (31,),
        ocr_spellings=(r"x'_{e''}(r)",),
        note="Left-hand side of (31) printed x'_{e''}(r) (extra prime).",
    ),
    PaperSymbol(
        "y_e2_r", r"y_{e''(r)}", "y_r coordinate of E'' (31).", "m", "even", "4.1", (31,),
        ocr_spellings=(r"y'_{e''}(r)",),
    ),
    PaperSymbol(
        "z_e2_r", r"z_{e''(r)}", "z_r coordinate of E'' (31).", "m", "even", "4.1", (31,),
        ocr_spellings=(r"z'_{e''}(r)",),
    ),
    PaperSymbol(
        "x_e3_r", r"x_{e'''(r)}",
        "x_r coordinate of E''', the point of action of the cornering force C and the road "
        "resistance R (32), Fig. 16.",
        "m", "even", "4.1", (32,),
        ocr_spellings=(r"x'_{e'''}(r)",),
        note="(32) prints x'_{e'''}(r) on BOTH sides; on the right-hand side it means x'_{e(r)} "
             "(x_e_p_r), which a parser must substitute by hand.",
    ),
    PaperSymbol(
        "y_e3_r", r"y_{e'''(r)}", "y_r coordinate of E''' (32).", "m", "even", "4.1", (32,),
        ocr_spellings=(r"y'_{e'''}(r)",), note="As x_e3_r.",
    ),
    PaperSymbol(
        "z_e3_r", r"z_{e'''(r)}", "z_r coordinate of E''' (32).", "m", "even", "4.1", (32,),
        ocr_spellings=(r"z'_{e'''}(r)",), note="As x_e3_r.",
    ),
    PaperSymbol(
        "x_estar_r", r"x_{e^*(r)}",
        "x_r coordinate of E*, the point of action of the camber thrust S_C (33), Fig. 16.",
        "m", "even", "4.1", (33,),
        ocr_spellings=(r"x_e^*(r)",),
    ),
    PaperSymbol(
        "y_estar_r", r"y_{e^*(r)}", "y_r coordinate of E* (33).", "m", "even", "4.1", (33,),
        ocr_spellings=(r"y_e^*(r)",),
    ),
    PaperSymbol(
        "z_estar_r", r"z_{e^*(r)}", "z_r coordinate of E* (33).", "m", "even", "4.1", (33,),
        ocr_spellings=(r"z_e^*(r)",),
    ),
    PaperSymbol(
        "d_2", "d''",
        "Distance on the road from the contact point to E'' (point of action of N) (text after "
        "(33)); (31) adds it along the contact centre's travel direction.",
        "m", "even", "4.1", (31, 37, 38, 39),
        note="The text says 'from the point E', while (31)-(33) add d'', d''', d* to the "
             "coordinates of E'.  A parser must match d''' before d''.",
    ),
    PaperSymbol(
        "d_3", "d'''",
        "Distance on the road from the contact point to E''' (point of action of C and R), "
        "measured backwards along the travel direction (text after (33), (32)).",
        "m", "even", "4.1", (32, 37, 38, 39),
    ),
    PaperSymbol(
        "d_star", "d^*",
        "Distance on the road from the contact point to E* (point of action of S_C), along "
        "the wheel heading α_R (text after (33), (33)).",
        "m", "even", "4.1", (33, 37, 38, 39),
    ),
    PaperSymbol(
        "W_W", "W_W",
        "Weight of the wheel (車輪の重量) (34)-(36).",
        "N", "even", "4.1", (34, 35, 36),
    ),
    PaperSymbol(
        "g", "g", "Acceleration of gravity (34)-(36).", "m/s^2", "even", "4.1", (34, 35, 36),
    ),
    PaperSymbol(
        "rho", r"\rho",
        "Turning radius at the body centre of gravity (車体重心における旋回半径), taken for the "
        "wheel centre too (text before (34)).",
        "m", "odd", "4.1", (34, 35, 36),
        note="The paper gives no sign convention.  In (34)-(36) the centripetal term "
             "V_F^2/ρ multiplies the (odd) direction of C while every other term is even, so ρ "
             "must be signed, positive for a left turn: odd.  |ρ| is the radius.",
    ),
    PaperSymbol(
        "x_k_r_dd", r"\ddot{x}^*_{k(r)}",
        "Acceleration of the wheel centre of gravity K along the x_r-parallel axis of a "
        "stationary frame, gravity component included (text after (36); (34)).",
        "m/s^2", "even", "4.1", (34,),
        ocr_spellings=(r"\ddot{x}_k^*(r)", r"\ddot{x}_{k(T)}^*"),
    ),
    PaperSymbol(
        "y_k_r_dd", r"\ddot{y}^*_{k(r)}",
        "Acceleration of the wheel centre of gravity along y_r (stationary frame, gravity "
        "included) (35).",
        "m/s^2", "even", "4.1", (35,),
        ocr_spellings=(r"\ddot{y}_k^*(r)", r"\ddot{y}_{k(T)}^*"),
    ),
    PaperSymbol(
        "z_k_r_dd", r"\ddot{z}^*_{k(r)}",
        "Acceleration of the wheel centre of gravity along z_r (stationary frame, gravity "
        "included) (36).",
        "m/s^2", "even", "4.1", (36,),
        ocr_spellings=(r"\ddot{z}_k^*(r)", r"\ddot{z}_{k(T)}^*"),
    ),
    PaperSymbol(
        "x_k_r", r"x_{k(r)}",
        "x_r coordinate of the wheel centre (of gravity) K; x_{k(r)} = x'_{e(r)} (text before "
        "(37)).",
        "m", "even", "4.1", (37,),
        ocr_spellings=(r"x_{k(T)}",),
        note="Used to write the lever arms of (37)-(39).",
    ),
    PaperSymbol(
        "y_k_r", r"y_{k(r)}", "y_r coordinate of K; the text before (37) says y_{k(r)} = y'_{e(r)}, but the arms of "
        "(37)-(39) put K at y'_{e(r)} - Δ_u (K on the rim's axis; see the record of (37)).",
        "m", "even", "4.1", (37,), ocr_spellings=(r"y_{k(T)}",),
    ),
    PaperSymbol(
        "z_k_r", r"z_{k(r)}",
        "z_r coordinate of K; z_{k(r)} = z'_{e(r)} + r_e (text before (37)).",
        "m", "even", "4.1", (37,), ocr_spellings=(r"z_{k(T)}",),
    ),
    PaperSymbol(
        "J_W", "J_W",
        "Moment of inertia of the wheel about its symmetry (spin) axis (text after (39)).",
        "kg m^2", "even", "4.1", (37, 38, 42),
        note="(37), about the x_r-parallel axis (perpendicular to the spin axis), prints J_W: an "
             "erratum, the definition gives J'_W there, as in (39) (audit; the OCR reads J'_W "
             "correctly everywhere else).",
    ),
    PaperSymbol(
        "J_W_p", "J'_W",
        "Moment of inertia of the wheel about an axis through its centre of gravity "
        "perpendicular to the symmetry axis (text after (39)).",
        "kg m^2", "even", "4.1", (39, 42),
    ),
    PaperSymbol(
        "phi_star_x", r"\varphi^*_{x(r)}",
        "Rotation angle of the wheel about the stationary axis through its centre of gravity "
        "parallel to x_r (text after (39)); φ*_x = -u σ_R (40).",
        "rad", "odd", "4.1", (40,),
        ocr_spellings=(r"\varphi_{x(x)}^*",),
        note="Odd by (40) (σ_R even).  The text after (39) says 'x, y, z axes' with the wheel "
             "subscript (r) printed (x).  The wheel angles are measured with one physical "
             "(right-hand, own-axis) sense on both sides, hence odd.",
    ),
    PaperSymbol(
        "phi_star_y", r"\varphi^*_{y(r)}",
        "Rotation angle of the wheel about the stationary axis through its centre of gravity "
        "parallel to y_r (the spin axis) (text after (39)); its rate is u ω (40).",
        "rad", "odd", "4.1", (),
        ocr_spellings=(r"\varphi_{y(x)}^*",),
        note="Appears only in the text after (39); (40) gives its rate.",
    ),
    PaperSymbol(
        "phi_star_z", r"\varphi^*_{z(r)}",
        "Rotation angle of the wheel about the stationary axis through its centre of gravity "
        "parallel to z_r; φ*_z = tan^{-1}{tan(α + θ)/cos σ} (40).",
        "rad", "odd", "4.1", (40,),
        ocr_spellings=(r"\varphi_{z(x)}^*",),
    ),
    PaperSymbol(
        "phi_star_y_dot", r"\dot{\varphi}^*_{y(r)}",
        "Rate of the wheel rotation angle about the y_r-parallel axis; = u ω (40).",
        "rad/s", "odd", "4.1", (40,),
        ocr_spellings=(r"\dot{\varphi}_{y(x)}^*",),
    ),
    PaperSymbol(
        "phi_star_x_dd", r"\ddot{\varphi}^*_{x(r)}",
        "Angular acceleration of the wheel about the x_r-parallel axis: left-hand side of (37).",
        "rad/s^2", "odd", "4.1", (37,),
        note="(37) prints its left-hand side as J_W \\ddot{\\psi}_{z(T)}^* - the same spelling "
             "as (39)'s, which is given to phi_star_z_dd; a parser must map it here in (37).",
    ),
    PaperSymbol(
        "phi_star_y_dd", r"\ddot{\varphi}^*_{y(r)}",
        "Angular acceleration of the wheel about the y_r-parallel (spin) axis: left-hand side "
        "of (38).",
        "rad/s^2", "odd", "4.1", (38,),
        ocr_spellings=(r"\ddot{\psi}_{\mathcal{D}}^*(T)",),
    ),
    PaperSymbol(
        "phi_star_z_dd", r"\ddot{\varphi}^*_{z(r)}",
        "Angular acceleration of the wheel about the z_r-parallel axis: left-hand side of (39).",
        "rad/s^2", "odd", "4.1", (39,),
        ocr_spellings=(r"\ddot{\psi}_{z(T)}^*",),
        note="The same damaged spelling is the left-hand side of (37), where it means "
             "phi_star_x_dd.",
    ),
    PaperSymbol(
        "theta", r"\theta",
        "Yaw angle of the body (its rate is the yaw rate θ̇), in φ*_z of (40).",
        "rad", "odd", "4.1", (40,),
        note="Not defined in the text; read from (40), where the wheel's heading about the "
             "vertical is α + θ.",
    ),
    PaperSymbol(
        "M_Wx_r", r"M_{Wx(r)}",
        "x_r component of the moment acting on the wheel from the wheel spindle, in the side's own "
        "coordinate sense (text after (40); (37), (52)-(54)).",
        "N m", "even", "4.1", (37, 52, 53, 54),
        ocr_spellings=(r"M_{Wx(T)}",),
        note="(37) adds it as u M_Wx(r) to physical-sense moments (derive/model/motion.py): so it is the "
             "component a cross product in the side's own (for the right wheel left-handed) coordinates "
             "gives, even under the mirror, and u M_Wx(r) the physical moment about the own axis x_r "
             "(checked: kernel spindle_moments).  The text after (40) lists it as M_{Wz(x)} (the "
             "spelling given to M_Wz_r).  Friction and braking torques are omitted (text after (40)).",
    ),
    PaperSymbol(
        "M_Wz_r", r"M_{Wz(r)}",
        "z_r component of the moment acting on the wheel from the wheel spindle, in the side's own "
        "coordinate sense (text after (40); (39), (52)-(54)).",
        "N m", "even", "4.1", (39, 52, 53, 54),
        ocr_spellings=(r"M_{Wz(x)}", r"M_{Wz(z)}"),
        note="Even like M_Wx_r: (39) adds it as u M_Wz(r).  Spelling M_{Wz(x)} means this z component "
             "in (39) but the x component in the text after (40) ('M_{Wz(x)}, M_{Wz(z)} ... の x, z 成分'); "
             "the text's M_{Wz(z)} is this one.",
    ),
    # ------------------------------------------------------------------
    # Section 4.2: gyroscopic moments on the front wheel, (41)-(48)
    # ------------------------------------------------------------------
    PaperSymbol(
        "M_a", r"M_\alpha",
        "Gyroscopic moment due to steering (転舵によるジャイロモーメント), M_α = -u (α̇_K × H_α) "
        "(41), magnitude (42); positive forward, along η (text after (41)).",
        "N m", "odd", "4.2", (37, 38, 39, 41, 42),
        ocr_spellings=("M_a",),
        note="Printed M_a throughout.  Odd by (42) (α̇_K odd, ω even).  The vector \\vec{M}_a "
             "of (41) is the same quantity as a vector; not a separate row.",
    ),
    PaperSymbol(
        "alpha_K_dot", r"\dot{\alpha}_K",
        "Steering angular velocity (転舵速度): rate of the king-pin rotation angle, the vector "
        "along the king-pin (41), (42).",
        "rad/s", "odd", "4.2", (41, 42),
        note="(41) and the text print the vector as \\vec{\\alpha}_K (dot lost); not listed as "
             "a spelling because it is a vector.",
    ),
    PaperSymbol(
        "alpha_K_dot_xi", r"\dot{\alpha}_{K\xi}",
        "Component of the steering angular velocity along ξ (in the plane of king-pin and "
        "spindle, normal to the spindle): α̇_K sin ε (text before (42), Fig. 17).",
        "rad/s", "odd", "4.2", (41, 42),
        note="In the magnitude line after (41) both components are printed \\dot{\\alpha}_{Kz}; "
             "that spelling is given to alpha_K_dot_zeta.",
    ),
    PaperSymbol(
        "alpha_K_dot_zeta", r"\dot{\alpha}_{K\zeta}",
        "Component of the steering angular velocity along ζ (the spindle direction): "
        "-α̇_K cos ε (text before (42), Fig. 17).",
        "rad/s", "odd", "4.2", (41, 42),
        ocr_spellings=(r"\dot{\alpha}_{Kz}",),
        note="\\dot{\\alpha}_{Kz} is printed for both the ξ and the ζ component in the magnitude "
             "line after (41) and the sentence after it; assigned here (z ~ ζ), and it means "
             "alpha_K_dot_xi in its first occurrence of M_a = u(α̇_Kξ H_αζ - α̇_Kζ H_αξ).",
    ),
    PaperSymbol(
        "H_a_xi", r"H_{\alpha\xi}",
        "ξ component of the wheel's angular momentum H_α: J'_W α̇_K sin ε (text before (42)).",
        "N m s", "odd", "4.2", (41, 42),
        ocr_spellings=(r"H_{a\xi}",),
        note="See H_a_zeta for the H_{az} spelling.",
    ),
    PaperSymbol(
        "H_a_zeta", r"H_{\alpha\zeta}",
        "ζ (spindle) component of the wheel's angular momentum H_α: J_W (u ω - α̇_K cos ε) "
        "(text before (42)).",
        "N m s", "odd", "4.2", (41, 42),
        ocr_spellings=(r"H_{a\zeta}", r"H_{az}"),
        note="H_{az} is printed for both the ξ and the ζ components in the magnitude line after "
             "(41); assigned here.",
    ),
    PaperSymbol(
        "xi", r"\xi",
        "Axis ξ: in the plane containing the king-pin and the wheel spindle, normal to the "
        "spindle (text after (41), Fig. 17).",
        "m", "even", "4.2", (),
    ),
    PaperSymbol(
        "eta", r"\eta",
        "Axis η: normal to the ξζ plane, forward; the positive direction of M_α (text after "
        "(41)).",
        "m", "even", "4.2", (),
        note="Only in the text (Unicode η).",
    ),
    PaperSymbol(
        "zeta", r"\zeta",
        "Axis ζ: along the wheel spindle (text after (41), Fig. 17).",
        "m", "even", "4.2", (),
    ),
    PaperSymbol(
        "lambda_Ma_r", r"\lambda_{M\alpha(r)}",
        "x_r direction cosine of the steering gyro moment M_α: that of the line where the "
        "wheel plane meets the plane through K normal to the king-pin (43).",
        "1", "even", "4.2", (37, 43),
        ocr_spellings=(r"\lambda_{Ma(T)}", r"\lambda_{M_a(T)}"),
        note=_R_SUBSCRIPT,
    ),
    PaperSymbol(
        "mu_Ma_r", r"\mu_{M\alpha(r)}",
        "y_r direction cosine of M_α; = 0 (43).",
        "1", "even", "4.2", (38, 43),
        ocr_spellings=(r"\mu_{M\alpha(T)}", r"\mu_{M_a(T)}"),
        note=_R_SUBSCRIPT,
    ),
    PaperSymbol(
        "nu_Ma_r", r"\nu_{M\alpha(r)}",
        "z_r direction cosine of M_α (43).",
        "1", "even", "4.2", (39, 43),
        ocr_spellings=(r"\nu_{M\alpha(x)}", r"\nu_{M_a(T)}"),
        note=_R_SUBSCRIPT,
    ),
    PaperSymbol(
        "M_psi", r"M_\psi",
        "Gyroscopic moment due to rolling (ローリングによるジャイロモーメント), "
        "M_ψ = -u (ψ̇ × H_ψ) (44).",
        "N m", "odd", "4.2", (37, 38, 39, 44),
        ocr_spellings=(r"M_\phi",),
        note="Printed M_\\phi in (37), (39) and the text after (40).  Odd: its magnitude is lost with (45), (46); "
             "the project's reconstruction, ψ̇ √Γ {J_W ω + u (J_W - J'_W) ψ̇ ζ'_x}, has ψ̇ odd and the braces "
             "even (the audit's mirror rule of (45), (46) checks it), as (37)-(39) need (λ_Mψ(r) even).",
    ),
    PaperSymbol(
        "psi_dot", r"\dot{\psi}",
        "Rolling angular velocity of the body (ローリング速度), the vector along x of (44).",
        "rad/s", "odd", "4.2", (44,),
        note="(44) and the text print the vector as \\vec{\\psi} (dot lost); not listed as a "
             "spelling because it is a vector.",
    ),
    PaperSymbol(
        "xi_p", r"\xi'",
        "Axis ξ': in the plane containing the x axis and ζ', normal to ζ', pointing forward "
        "(text after (44)).",
        "m", "even", "4.2", (),
        note="The Unicode prose prints ξ' also where ζ' (spindle direction) is meant: "
             "'ξ' はホイール・スピンドル方向' should read ζ'.",
    ),
    PaperSymbol(
        "eta_p", r"\eta'",
        "Axis η': normal to ξ' and ζ', pointing downward (text after (44)).",
        "m", "even", "4.2", (),
        note="Only in the text; presumably the positive direction of M_ψ (text lost).",
    ),
    PaperSymbol(
        "zeta_p", r"\zeta'",
        "Axis ζ': along the wheel spindle (text after (44)).",
        "m", "even", "4.2", (),
    ),
    PaperSymbol(
        "psi_dot_xi_p", r"\dot{\psi}_{\xi'}",
        "ξ' component of the roll angular velocity (magnitude line after (44)).",
        "rad/s", "odd", "4.2", (44,),
    ),
    PaperSymbol(
        "psi_dot_zeta_p", r"\dot{\psi}_{\zeta'}",
        "ζ' component of the roll angular velocity (magnitude line after (44)).",
        "rad/s", "odd", "4.2", (44,),
    ),
    PaperSymbol(
        "H_psi_xi_p", r"H_{\psi\xi'}",
        "ξ' component of the wheel's angular momentum H_ψ (magnitude line after (44)).",
        "N m s", "odd", "4.2", (44,),
        ocr_spellings=(r"H_{\psi_{\xi'}}",),
        note="Its formula is lost with (45), (46); the project reconstructs it as J'_W ψ̇ √Γ: odd, like H_αξ (ψ̇ "
             "odd, Γ even; the audit's mirror check of the reconstruction confirms it).",
    ),
    PaperSymbol(
        "H_psi_zeta_p", r"H_{\psi\zeta'}",
        "ζ' (spindle) component of the wheel's angular momentum H_ψ (magnitude line after "
        "(44)).",
        "N m s", "odd", "4.2", (44,),
        ocr_spellings=(r"H_{\psi_{\zeta'}}",),
        note="Its formula is lost with (45), (46); the project reconstructs it as J_W (u ω + ψ̇ ζ'_x), like H_αζ: "
             "odd (u ω odd, ψ̇ odd, ζ'_x even; the audit's mirror check of the reconstruction confirms it).",
    ),
    PaperSymbol(
        "x_k", "x_k",
        "x coordinate (xyz) of the wheel centre K (text fragment before (47)).",
        "m", "even", "4.2", (47,),
        note="Appears in the surviving fragment 'K(x_k, y_k, z_k), U(o, y_k, z_k) を含む平面' "
             "before (47); U there is a point (0, y_k, z_k), not the upper-arm axis.  The lost "
             "(45), (46) may have used these coordinates.",
    ),
    PaperSymbol("y_k", "y_k", "y coordinate (xyz) of the wheel centre K (before (47)).",
                "m", "even", "4.2", (47,)),
    PaperSymbol("z_k", "z_k", "z coordinate (xyz) of the wheel centre K (before (47)).",
                "m", "even", "4.2", (47,)),
    PaperSymbol(
        "lambda_Mpsi", r"\lambda_{M\psi}",
        "x direction cosine of the roll gyro moment M_ψ, normal to the plane containing the "
        "spindle, K and U(0, y_k, z_k); = 0 (47).",
        "1", "even", "4.2", (47,),
        ocr_spellings=(r"\lambda_{M\phi}",),
    ),
    PaperSymbol(
        "mu_Mpsi", r"\mu_{M\psi}", "y direction cosine of M_ψ (47).", "1", "even", "4.2", (47,),
        ocr_spellings=(r"\mu_{M\phi}",),
    ),
    PaperSymbol(
        "nu_Mpsi", r"\nu_{M\psi}", "z direction cosine of M_ψ (47).", "1", "even", "4.2", (47,),
        ocr_spellings=(r"\nu_{M\phi}",),
    ),
    PaperSymbol(
        "lambda_Mpsi_r", r"\lambda_{M\psi(r)}",
        "x_r direction cosine of the roll gyro moment M_ψ (48).",
        "1", "even", "4.2", (37, 48),
        ocr_spellings=(r"\lambda_{M\phi(T)}",),
        note=_R_SUBSCRIPT,
    ),
    PaperSymbol(
        "mu_Mpsi_r", r"\mu_{M\psi(r)}",
        "y_r direction cosine of M_ψ; = 0 (48).",
        "1", "even", "4.2", (38, 48),
        ocr_spellings=(r"\mu_{M\psi(T)}", r"\mu_{M\phi(T)}"),
        note=_R_SUBSCRIPT,
    ),
    PaperSymbol(
        "nu_Mpsi_r", r"\nu_{M\psi(r)}",
        "z_r direction cosine of M_ψ (48).",
        "1", "even", "4.2", (39, 48),
        ocr_spellings=(r"\nu_{M\phi(x)}", r"\nu_{M\phi(T)}"),
        note=_R_SUBSCRIPT,
    ),
    PaperSymbol(
        "Gamma", r"\Gamma",
        "Normalising quantity of (47), (48): Γ = {sin θ_K sin ε sin α_K + u cos θ_K cos ε}^2 "
        "+ sin^2 ε cos^2 α_K (after (48)).",
        "1", "even", "4.2", (47, 48),
    ),
    # ------------------------------------------------------------------
    # Section 4.3: force and moment balance of the king-pin part, (49)-(54)
    # ------------------------------------------------------------------
    PaperSymbol(
        "X_L", "X_L",
        "x_L component of the force acting on the king-pin part from the lower arm (at A) "
        "(text after (54)).",
        "N", "even", "4.3", (49, 50, 51, 55, 59),
        note=_REACTION_EVEN.format(eqs="(49)-(51), (55), (59)") + _KINGPIN_EVEN,
    ),
    PaperSymbol(
        "Y_L", "Y_L",
        "y_L component of the force acting on the king-pin part from the lower arm (text after "
        "(54)).",
        "N", "even", "4.3", (49, 50, 51, 56),
        note=_REACTION_EVEN.format(eqs="(49)-(51), (56)") + _KINGPIN_EVEN,
    ),
    PaperSymbol(
        "Z_L", "Z_L",
        "z_L component of the force acting on the king-pin part from the lower arm (text after "
        "(54)).",
        "N", "even", "4.3", (49, 50, 51, 57, 58),
        note=_REACTION_EVEN.format(eqs="(49)-(51), (57), (58)") + _KINGPIN_EVEN,
    ),
    PaperSymbol(
        "X_U", "X_U",
        "x_U component of the force acting on the king-pin part from the upper arm (at B) "
        "(text after (54)).",
        "N", "even", "4.3", (49, 50, 51, 52, 53, 60, 62),
        ocr_spellings=("X_V",),
        note=_REACTION_EVEN.format(eqs="(49)-(51), (60), (62)") + _KINGPIN_EVEN + "  " + _V_FOR_U
        + "  No z_U component appears: the upper arm has no spring and its inertia is neglected, so its "
          "moment balance about its own axis x_U (B at l_U along y_U) leaves B no force along z_U.",
    ),
    PaperSymbol(
        "Y_U", "Y_U",
        "y_U component of the force acting on the king-pin part from the upper arm (text after "
        "(54)).",
        "N", "even", "4.3", (49, 50, 51, 52, 53, 61),
        ocr_spellings=("Y_V",),
        note=_REACTION_EVEN.format(eqs="(49)-(51), (61)") + _KINGPIN_EVEN + "  " + _V_FOR_U
        + "  Positive pushes B outward along the arm C -> B (the arm in compression).",
    ),
    PaperSymbol(
        "F_I", "F_I",
        "Steering force transmitted through the tie rod to the knuckle arm (at H) (text after "
        "(54)); enters (49)-(54) along +HI (λ_I, μ_I, ν_I), i.e. positive in tension.",
        "N", "even", "4.3", (49, 50, 51, 52, 53, 54),
        ocr_spellings=("F_L",),
        note="The definition after (54) prints F_L.  " + _REACTION_EVEN.format(eqs="(49)-(54)")
        + _KINGPIN_EVEN,
    ),
    PaperSymbol(
        "l_J", "l_J",
        "Length AJ, from the lower ball joint A to the spindle root J on the king-pin (text "
        "after (54), Fig. 15).",
        "m", "even", "4.3", (52, 53),
    ),
    PaperSymbol(
        "l_K", "l_K",
        "Length JK of the wheel spindle (text after (54), Fig. 15).",
        "m", "even", "4.3", (52, 53, 54),
        note="The surviving fragment before (47) ends in '...ピンドル長)', probably '(l_K: "
             "ホイール・スピンドル長)'.",
    ),
    PaperSymbol(
        "l_GH", "l_H",
        "Length GH of the knuckle arm (G on the king-pin with AB ⟂ GH, H the tie-rod end) "
        "(text after (54), Fig. 15).",
        "m", "even", "4.3", (52, 53, 54),
        note="Printed l_H in (54) but l_U in (52), (53) and in the definition list after (54) "
             "(l_J, l_K, l_U, l_G, l_B = AJ, JK, GH, AG, AB, line 743); l_U is also the upper-arm length "
             "BC of (17), (62), so l_U is not listed here: the records of (52), (53) read their l_U as "
             "this quantity, the paper's notation the list defines (derive.paper.Notation), not as an "
             "OCR fix.  There is no separate l_H row: l_H (54) is this quantity.",
    ),
    PaperSymbol(
        "l_G", "l_G",
        "Length AG, from A to the knuckle-arm root G on the king-pin (text after (54)).",
        "m", "even", "4.3", (52, 53),
    ),
    PaperSymbol(
        "l_B", "l_B",
        "Length AB of the king-pin (text after (54)).",
        "m", "even", "4.3", (52, 53),
    ),
    PaperSymbol(
        "phi_kh", r"\phi_{kh}",
        "Angle between JK and GH projected on the x_K y_K plane (text after (54)).",
        "rad", "even", "4.3", (52, 53, 54),
        note="Enters as u α_K + φ_kh (even, since α_K is odd).",
    ),
    # ------------------------------------------------------------------
    # Section 4.4: force and moment balance of the arms, (55)-(62)
    # ------------------------------------------------------------------
    PaperSymbol(
        "X_L_p", "X'_L",
        "x_L component of the force acting on the lower arm from the body through its rotation "
        "axis (text after (59)).",
        "N", "even", "4.4", (55,),
        note=("Reaction (an unknown of the lower arm's balance (55)-(59)), own-frame component of the body's force or "
             "moment on the arm through its axis.  Even: the balances solved for it have no u and even terms "
             "only (cross-check arm_reactions_obey_the_mirror_rule), and tests/test_arms.py finds it the same "
             "on the mirrored right corner, solved in the vehicle's right-handed axes.") + "  Case-distinct from the axis x_L_p (x'_L).",
    ),
    PaperSymbol(
        "Y_L_p", "Y'_L",
        "y_L component of the force on the lower arm from the body through its axis (after "
        "(59)).",
        "N", "even", "4.4", (56,),
        note=("Reaction (an unknown of the lower arm's balance (55)-(59)), own-frame component of the body's force or "
             "moment on the arm through its axis.  Even: the balances solved for it have no u and even terms "
             "only (cross-check arm_reactions_obey_the_mirror_rule), and tests/test_arms.py finds it the same "
             "on the mirrored right corner, solved in the vehicle's right-handed axes."),
    ),
    PaperSymbol(
        "Z_L_p", "Z'_L",
        "z_L component of the force on the lower arm from the body through its axis (after "
        "(59)).",
        "N", "even", "4.4", (57,),
        note=("Reaction (an unknown of the lower arm's balance (55)-(59)), own-frame component of the body's force or "
             "moment on the arm through its axis.  Even: the balances solved for it have no u and even terms "
             "only (cross-check arm_reactions_obey_the_mirror_rule), and tests/test_arms.py finds it the same "
             "on the mirrored right corner, solved in the vehicle's right-handed axes."),
    ),
    PaperSymbol(
        "M_L_p", "M'_L",
        "Constraint moment on the lower arm from the body, in the x_L y_L plane (about z_L through O) "
        "(after (59)), in the own-coordinate sense (the physical moment is u M'_L).",
        "N m", "even", "4.4", (59,),
        note=("Reaction (an unknown of the lower arm's balance (55)-(59)), own-frame component of the body's force or "
             "moment on the arm through its axis.  Even: the balances solved for it have no u and even terms "
             "only (cross-check arm_reactions_obey_the_mirror_rule), and tests/test_arms.py finds it the same "
             "on the mirrored right corner, solved in the vehicle's right-handed axes.") + "  An own-coordinate moment like M_Wx(r) "
             "(the rows of (58), (59) are (r × F) in the side's own coordinates, u times the physical moment, a "
             "common factor of the balance), unlike the physical-sense moments of (52)-(54).",
    ),
    PaperSymbol(
        "F_S", "F_S",
        "Force transmitted from the body to the lower arm through the suspension spring (66).",
        "N", "even", "4.4", (55, 56, 57, 58, 59, 66),
        note="Even by (66) (δ even).  Compression positive: on the arm at P along Q -> P, -(λ_S, μ_S, ν_S) "
             "of (19).  The printed (55)-(59) apply +F_S along +PQ (a pull towards Q): an "
             "erratum of sense in all five, corrected to -F_S (derive/paper/arms.py; a car at rest would "
             "otherwise hang on a spring in tension).",
    ),
    PaperSymbol(
        "X_U_p", "X'_U",
        "x_U component of the force acting on the upper arm from the body through its axis "
        "(text after (62)).",
        "N", "even", "4.4", (60,),
        note=("Reaction (an unknown of the upper arm's balance (60)-(62)), own-frame component of the body's force or "
             "moment on the arm through its axis.  Even: the balances solved for it have no u and even terms "
             "only (cross-check arm_reactions_obey_the_mirror_rule), and tests/test_arms.py finds it the same "
             "on the mirrored right corner, solved in the vehicle's right-handed axes."),
    ),
    PaperSymbol(
        "Y_U_p", "Y'_U",
        "y_U component of the force on the upper arm from the body through its axis (after "
        "(62)).",
        "N", "even", "4.4", (61,),
        note=("Reaction (an unknown of the upper arm's balance (60)-(62)), own-frame component of the body's force or "
             "moment on the arm through its axis.  Even: the balances solved for it have no u and even terms "
             "only (cross-check arm_reactions_obey_the_mirror_rule), and tests/test_arms.py finds it the same "
             "on the mirrored right corner, solved in the vehicle's right-handed axes."),
    ),
    PaperSymbol(
        "M_U", "M_U",
        "Constraint moment on the upper arm from the body in the x_U y_U plane (about the axis z_U through C "
        "normal to the arm and its rotation axis) (62), own-coordinate sense (the physical moment is u M_U).",
        "N m", "even", "4.4", (62,),
        note=("Reaction (an unknown of the upper arm's balance (60)-(62)), own-frame component of the body's force or "
             "moment on the arm through its axis.  Even: the balances solved for it have no u and even terms "
             "only (cross-check arm_reactions_obey_the_mirror_rule), and tests/test_arms.py finds it the same "
             "on the mirrored right corner, solved in the vehicle's right-handed axes.") + "  X_U l_U + M_U = 0 (62).",
    ),
    # ------------------------------------------------------------------
    # Section 4.5: other mechanical relations, (63)-(67)
    # ------------------------------------------------------------------
    PaperSymbol(
        "K_F", "K_F",
        "Cornering power (コーナリング・パワー), set by the vertical load, inflation pressure "
        "and other conditions; C = K_F β_F (63).",
        "N/rad", "even", "4.5", (63,),
    ),
    PaperSymbol(
        "mu_r0", r"\mu_{r0}",
        "Rolling friction coefficient without side slip (64).",
        "1", "even", "4.5", (64,),
    ),
    PaperSymbol(
        "m_R_exp", "m",
        "Constant m expressing the effect of the side-slip angle on the road resistance (64).",
        "1", "even", "4.5", (64,),
        note="Dimensionless with β_F in rad (strictly rad^-n).  Code name avoids the matrices "
             "m_R, m_r.",
    ),
    PaperSymbol(
        "n_R_exp", "n",
        "Exponent n expressing the effect of the side-slip angle on the road resistance (64).",
        "1", "even", "4.5", (64,),
        note="β_F^n is even in β_F only for even n (or |β_F|^n), as an even R requires.",
    ),
    PaperSymbol(
        "C_C", "C_C",
        "Camber-thrust coefficient, set by the vertical load and other conditions; "
        "S_C = u C_C σ_R (65).",
        "N/rad", "even", "4.5", (65,),
    ),
    PaperSymbol(
        "k_S", "k_S", "Spring constant of the suspension spring (66).",
        "N/m", "even", "4.5", (66,),
    ),
    PaperSymbol(
        "c_S", "c_S", "Damping coefficient of the suspension (66).",
        "N s/m", "even", "4.5", (66,),
    ),
    PaperSymbol(
        "delta_dot", r"\dot{\delta}", "Rate of the suspension-spring deflection (66).",
        "m/s", "even", "4.5", (66,),
    ),
    PaperSymbol(
        "x_e_p_left", "x'_{el}",
        "x'_e of the LEFT wheel (deformed contact centre, left side's own frame): the pitch term of the "
        "exact roll relation (67) (body_roll_angle), which the printed (67) (pitch zero) leaves out.",
        "m", "unknown", "4.5", (),
        note="Not in the printed display (the derivation's own, the paper's x'_e of one side, the naming of "
             "(67)).  Exchanged with x_e_p_right under mirroring.",
    ),
    PaperSymbol(
        "x_e_p_right", "x'_{er}",
        "x'_e of the RIGHT wheel (right side's own frame) in the exact roll relation (67).",
        "m", "unknown", "4.5", (),
        note="Not in the printed display; exchanged with x_e_p_left under mirroring.",
    ),
    PaperSymbol(
        "x_e_p_this", "x'_{e(t)}",
        "x'_e of THIS front wheel's deformed contact centre E', in its own frame: body_roll_angle (67) takes this "
        "side's E' (u says which side it is) and the other side's.",
        "m", "even", "4.5", (),
        note="Not the paper's notation (its (67) names the sides l, r): x'_e (30) of the side u names, a per-side "
             "input of one parity, so that one kernel call does either side.",
    ),
    PaperSymbol(
        "y_e_p_this", "y'_{e(t)}",
        "y'_e (outward) of this front wheel's contact centre E', in its own frame (67).",
        "m", "even", "4.5", (),
    ),
    PaperSymbol(
        "z_e_p_this", "z'_{e(t)}",
        "z'_e of this front wheel's contact centre E', in its own frame (67).",
        "m", "even", "4.5", (),
    ),
    PaperSymbol(
        "x_e_p_other", "x'_{e(o)}",
        "x'_e of the OTHER front wheel's deformed contact centre, in that wheel's own frame: body_roll_angle "
        "(67) takes this side's E' (x_e_p, ...) and the other's.",
        "m", "even", "4.5", (),
        note="Not the paper's notation (its (67) names the sides l, r): a per-side input of one parity, so "
             "that one kernel call does either side.  Own-frame coordinate of a point: even.",
    ),
    PaperSymbol(
        "y_e_p_other", "y'_{e(o)}",
        "y'_e (outward) of the other front wheel's contact centre E', in that wheel's own frame (67).",
        "m", "even", "4.5", (),
    ),
    PaperSymbol(
        "z_e_p_other", "z'_{e(o)}",
        "z'_e of the other front wheel's contact centre E', in that wheel's own frame (67).",
        "m", "even", "4.5", (),
    ),
    PaperSymbol(
        "y_e_p_left", "y'_{el}",
        "y'_e of the LEFT wheel (deformed contact centre, left side's own frame) in the flat-road "
        "roll relation (67).",
        "m", "unknown", "4.5", (67,),
        note="Side-specific, not a per-side quantity: mirroring exchanges it with y_e_p_right "
             "(the y'_e of each side is even).  Subscripts l, r = left, right wheel (text "
             "after (67)).",
    ),
    PaperSymbol(
        "y_e_p_right", "y'_{er}",
        "y'_e of the RIGHT wheel (right side's own frame) in (67).",
        "m", "unknown", "4.5", (67,),
        note="Exchanged with y_e_p_left under mirroring.",
    ),
    PaperSymbol(
        "z_e_p_left", "z'_{el}",
        "z'_e of the LEFT wheel (left side's own frame) in (67).",
        "m", "unknown", "4.5", (67,),
        note="Exchanged with z_e_p_right under mirroring; tan ψ changes sign with the "
             "exchange, consistent with ψ odd.",
    ),
    PaperSymbol(
        "z_e_p_right", "z'_{er}",
        "z'_e of the RIGHT wheel (right side's own frame) in (67).",
        "m", "unknown", "4.5", (67,),
        note="Exchanged with z_e_p_left under mirroring.",
    ),
    # ------------------------------------------------------------------
    # Not in the paper: what the project adds to close the linkage from real hardpoints
    # (section "project"; derive/model/closure.py)
    # ------------------------------------------------------------------
    PaperSymbol(
        "d_JK", "d_{JK}",
        "Offset of the wheel spindle's axis from the king-pin: the common perpendicular of the two "
        "lines, along the upright frame's x (the king-pin frame turned by α_K); the paper takes 0 "
        "(its spindle JK starts on the king-pin at J).",
        "m", "even", "project", (),
    ),
    PaperSymbol(
        "M_Ly_p", "M'_{Ly}",
        "Constraint moment on the lower arm from the body about its arm axis y_L (through O): the "
        "balance the paper leaves out, 0 when the spring seat P lies on OA as (22) has it; a real "
        "corner's seat off the line OA needs it (derive/model/loads.py).",
        "N m", "even", "project", (),
        note=("Reaction (an unknown of the lower arm's balance (55)-(59) and the moment about y_L), own-frame component of the body's force or "
             "moment on the arm through its axis.  Even: the balances solved for it have no u and even terms "
             "only (cross-check arm_reactions_obey_the_mirror_rule), and tests/test_arms.py finds it the same "
             "on the mirrored right corner, solved in the vehicle's right-handed axes.") + "  Own-coordinate "
             "sense, like M'_L (derive/model/arms.py lower_arm_equilibrium, its sixth row).",
    ),
    PaperSymbol(
        "Z_U", "Z_U",
        "The upper arm's force on the kingpin part along z_U, normal to the arm and its axis: the component "
        "(49)-(54) and (60)-(62) leave out; the upper arm's moment about its axis x_U is -l_U Z_U alone, so it is 0 "
        "(derive/model/arms.py).",
        "N", "even", "project", (),
        note="Own-frame component of a polar vector, like X_U, Y_U: even.",
    ),
    PaperSymbol(
        "Z_U_p", "Z'_U",
        "The body's force on the upper arm along z_U, through its axis at C: the balance the paper leaves out "
        "gives Z'_U = Z_U = 0 (derive/model/arms.py).",
        "N", "even", "project", (),
        note="Own-frame component of a polar vector, like X'_U, Y'_U: even.",
    ),
    PaperSymbol(
        "M_Uy_p", "M'_{Uy}",
        "Constraint moment on the upper arm from the body about its arm axis y_U: the balance the paper leaves "
        "out, 0 (B lies on the line C y_U) (derive/model/arms.py).",
        "N m", "even", "project", (),
        note="Own-coordinate sense, like M_U and M'_{Ly}.",
    ),
    PaperSymbol(
        "x_p_L", "x_{p(L)}",
        "x_L coordinate of the spring seat P in the lower arm's frame (2): along the arm's axis, fixed in the "
        "arm; the closure turns P with the arm by it (derive/model/closure.py outputs).  (22) has P on OA: 0.",
        "m", "even", "project", (),
        note="Own-frame coordinate in the lower arm's frame of its side: even, like x_p.",
    ),
    PaperSymbol("y_p_L", "y_{p(L)}", "y_L coordinate (along OA) of the spring seat P in the lower arm's frame (2); "
                "(22): l_P.", "m", "even", "project", ()),
    PaperSymbol("z_p_L", "z_{p(L)}", "z_L coordinate (normal to the arm's plane) of the spring seat P in the lower "
                "arm's frame (2); (22): 0.", "m", "even", "project", ()),
    PaperSymbol(
        "h_dot", r"\dot{h}",
        "Rate of the wheel's heading h = α + θ, ḣ = α̇ + θ̇ (steer rate plus yaw rate): the audit's check of the rate "
        "of (40)'s φ*_z (derive/checks/motion.py).",
        "rad/s", "odd", "project", (),
    ),
    PaperSymbol(
        "sigma_dot", r"\dot{\sigma}",
        "Rate of the camber σ: the audit's check of the rate of (40)'s φ*_z (derive/checks/motion.py).",
        "rad/s", "even", "project", (),
    ),
    PaperSymbol(
        "pivot_upright", r"\pi_{U}",
        "Pivot of the member-load system's kingpin-part moment block (the moments about A of X_U, Y_U, F_I): "
        "det^2 over the product of its columns' squared lengths, 1 for three orthogonal levers, 0 where the "
        "balances cannot determine them (the tie rod's line meeting the kingpin axis) (derive/model/loads.py).",
        "1", "even", "project", (),
    ),
    PaperSymbol(
        "pivot_spring", r"\pi_{S}",
        "Pivot of the member-load system's spring row: the spring's lever about the lower arm's axis x_L over "
        "|OP|, squared; 0 where the spring's line meets that axis (derive/model/loads.py).",
        "1", "even", "project", (),
    ),
    # ------------------------------------------------------------------
    # Not in the paper: the motion of one wheel system (derive/model/eom.py, docs/motion.md): its
    # coordinates, their rates, the road under it, and what the equations of motion give
    # ------------------------------------------------------------------
    PaperSymbol(
        "theta_oa_dot", r"\dot{\theta}_{oa}",
        "Rate of the lower arm's angle θ_oa (2) about its axis x_L.", "rad/s", "even", "project", (),
    ),
    PaperSymbol(
        "theta_bc_dot", r"\dot{\theta}_{bc}",
        "Rate of the upper arm's angle θ_bc (3) about its axis x_U.", "rad/s", "even", "project", (),
    ),
    PaperSymbol(
        "theta_oa_dd", r"\ddot{\theta}_{oa}", "Angular acceleration of the lower arm, d²θ_oa/dt².", "rad/s^2",
        "even", "project", (),
    ),
    PaperSymbol(
        "theta_bc_dd", r"\ddot{\theta}_{bc}", "Angular acceleration of the upper arm, d²θ_bc/dt².", "rad/s^2",
        "even", "project", (),
    ),
    PaperSymbol(
        "alpha_K_dd", r"\ddot{\alpha}_K", "Angular acceleration of the kingpin rotation angle, d²α_K/dt².",
        "rad/s^2", "odd", "project", (),
        note="Odd like α_K (10): one physical sense on both wheels.",
    ),
    PaperSymbol(
        "z_k_dot", r"\dot{z}_k",
        "Rate of the wheel centre's height z_k (xyz): the wheel-travel coordinate's velocity, + = bump.", "m/s",
        "even", "project", (),
    ),
    PaperSymbol(
        "z_k_dd", r"\ddot{z}_k", "Acceleration of the wheel centre's height z_k (xyz), + = upward.", "m/s^2",
        "even", "project", (),
    ),
    PaperSymbol(
        "phi_W", r"\varphi_W",
        "Spin angle of the wheel on its bearing: its rotation relative to the upright about the spindle's "
        "outward unit vector s, right-handed in the side's own axes (y outward: for the right wheel that is "
        "left-handed in space), so that rolling forward is + on both wheels.", "rad", "even", "project", (),
        note="The wheel's own freedom of the equations of motion; it is cyclic (nothing depends on it), so only its "
             "rates enter.  The equations of motion are written in the side's own axes, identical on both sides: "
             "with the upright at rest φ̇_W = u φ̇*_y = ω, where (40)'s φ*_y = u ω is right-handed in space.",
    ),
    PaperSymbol(
        "phi_W_dot", r"\dot{\varphi}_W", "Spin rate of the wheel on its bearing, relative to the upright (phi_W).",
        "rad/s", "even", "project", (),
    ),
    PaperSymbol(
        "phi_W_dd", r"\ddot{\varphi}_W", "Spin acceleration of the wheel on its bearing, relative to the upright.",
        "rad/s^2", "even", "project", (),
    ),
    PaperSymbol(
        "z_road", r"z_{road}",
        "Height (xyz z) of the road under the wheel's contact centre E: the road input of the motion.", "m",
        "even", "project", (),
    ),
    PaperSymbol(
        "z_road_dot", r"\dot{z}_{road}", "Rate of the road's height under the contact centre (z_road).", "m/s",
        "even", "project", (),
    ),
    PaperSymbol(
        "c_Tv", r"c_{Tv}",
        "Vertical damping coefficient of the tyre, on the rate of its radial deflection (the motion's tyre: "
        "N = max(0, k_Tv Δ_v + c_Tv Δ̇_v); 0 by default, as the MuJoCo reference has it).", "N s/m", "even",
        "project", (),
    ),
    PaperSymbol(
        "k_I", r"k_I",
        "Axial stiffness of a compliant tie rod (the steering's compliance lumped in it): F_I = k_I (|HI| - l_I), "
        "tension positive, l_I its length at the design pose (derive/model/eom.py, the steering freedom).",
        "N/m", "even", "project", (),
    ),
    PaperSymbol(
        "M_zz", r"M_{zz}",
        "Mass matrix of the wheel system's motion, travel row and column: the wheel's mass and inertia seen "
        "at the wheel centre's height (derive/model/eom.py).", "kg", "even", "project", (),
    ),
    PaperSymbol(
        "M_zphi", r"M_{z\varphi}",
        "Mass matrix of the wheel system's motion, travel row, spin column: J_W times the upright's spin-axis "
        "angular velocity per unit travel rate.", "kg m", "odd", "project", (),
    ),
    PaperSymbol(
        "f_z", r"f_z",
        "Forcing of the travel equation of motion, M_zz z̈_k + M_zφ φ̈_W = f_z: the spring, damper, tyre and "
        "gravity's generalised force less the velocity-product (centripetal, gyroscopic) terms.", "N", "even",
        "project", (),
    ),
    PaperSymbol(
        "f_phi", r"f_{\varphi}",
        "Forcing of the spin equation of motion, M_zφ z̈_k + J_W φ̈_W = f_φ: the velocity-product terms of the "
        "spin balance (38) (no road moment about the spin axis without slip or rolling resistance).", "N m",
        "odd", "project", (),
    ),
)


# The physical domain of every quantity that is sampled as an input, SI units and radians: a passenger
# car's or light truck's front corner, in its own side's xyz frame (origin O, x forward, y outward,
# z up).  One range per quantity; a derivation (derive/equations.py) or a kernel (derive/kernels.py)
# states where it samples wider or narrower, and why.
DOMAINS: dict[str, tuple[float, float]] = {
    # body and wheel angles: steer to ±40°, camber ±11°, roll ±9°, pitch ±6° (a car pitches less than it
    # rolls: the motion domain of (12)-(14) once took ±9° for both)
    "alpha": (-0.7, 0.7), "sigma": (-0.2, 0.2), "psi": (-0.15, 0.15), "phi": (-0.1, 0.1),
    # kingpin: inclination and θ_K to ±17°, caster to ±17°; the spindle at 60-89° to the kingpin
    "lam": (-0.3, 0.3), "theta_K": (-0.3, 0.3), "gamma": (-0.3, 0.3), "eps": (1.05, 1.55),
    "alpha_K": (-0.8, 0.8),
    # arms: axes within ±17°, arms 0.3-0.6 m, their tips within 0.1 m of their x y' planes
    "theta_L": (-0.3, 0.3), "phi_L": (-0.3, 0.3), "theta_oa": (-0.3, 0.3), "l_L": (0.3, 0.6),
    "theta_U": (-0.3, 0.3), "phi_U": (-0.3, 0.3), "theta_bc": (-0.3, 0.3), "l_U": (0.3, 0.5),
    # vehicle motion: speed 5-40 m/s, body slip ±9°, yaw rate to ±0.6 rad/s; the centre of gravity
    # 0.8-2 m behind and 0.3-0.9 m inboard of O
    "V": (5.0, 40.0), "beta": (-0.15, 0.15), "yaw_rate": (-0.6, 0.6), "a": (0.8, 2.0), "c": (0.3, 0.9),
    "V_F": (5.0, 40.0), "beta_F": (-0.2, 0.2), "theta_W": (-0.3, 0.3), "alpha_R": (-0.7, 0.7),
    "r_e": (0.25, 0.45), "r": (0.25, 0.47),
    # the tyre contact centre E' (or E) in xyz
    "x_e_p": (-0.2, 0.2), "y_e_p": (0.05, 0.35), "x_e": (-0.2, 0.2), "y_e": (0.05, 0.35),
    # points: ball joints A, B, upper pivot C, tie-rod ends H, I, spring ends P, Q
    "x_a": (-0.1, 0.1), "y_a": (0.25, 0.45), "z_a": (-0.1, 0.1),
    "x_b": (-0.1, 0.1), "y_b": (0.3, 0.5), "z_b": (0.2, 0.4),
    "x_c": (-0.05, 0.05), "y_c": (0.05, 0.15), "z_c": (0.25, 0.35),
    "x_h": (-0.2, -0.05), "y_h": (0.25, 0.4), "z_h": (-0.05, 0.15),
    "x_i": (-0.25, -0.1), "y_i": (-0.1, 0.1), "z_i": (-0.05, 0.15),
    "x_p": (-0.05, 0.05), "y_p": (0.1, 0.25), "z_p": (-0.05, 0.05),
    "x_q": (-0.05, 0.05), "y_q": (0.0, 0.15), "z_q": (0.25, 0.45),
    "x_p_L": (-0.05, 0.05), "y_p_L": (0.1, 0.3), "z_p_L": (-0.05, 0.05),
    # §4.4: the spring's direction cosines P -> Q (19), within 30° of upright (a coil over the lower arm); the
    # body's reactions on the arms and the spring force (66) of a front corner
    "lambda_S": (-0.3, 0.3), "mu_S": (-0.5, 0.2), "nu_S": (0.85, 1.0),
    "X_L_p": (-20000.0, 20000.0), "Y_L_p": (-20000.0, 20000.0), "Z_L_p": (-20000.0, 20000.0),
    "M_L_p": (-3000.0, 3000.0), "F_S": (-5000.0, 30000.0),
    "X_U_p": (-15000.0, 15000.0), "Y_U_p": (-15000.0, 15000.0), "M_U": (-3000.0, 3000.0),
    # lengths: the spring seat 0.1-0.3 m along the arm, the spring 0.2-0.5 m (free 0.25-0.6 m)
    "l_P": (0.1, 0.3), "l_s": (0.2, 0.5), "l_s0": (0.25, 0.6), "l_I": (0.3, 0.45),
    # the upright and the knuckle arm (the closure): kingpin 0.3-0.55 m, spindle and arm lengths
    "l_B": (0.3, 0.55), "l_J": (0.1, 0.25), "l_K": (0.06, 0.25), "d_JK": (-0.02, 0.02),
    "l_G": (0.1, 0.25), "l_GH": (0.1, 0.2), "phi_kh": (1.2, 1.6),
    # the travel targets of the closure: wheel centre and ball joint heights
    "z_k": (-0.15, 0.15),
    # the wheel centre K in xyz (the loads' kernels): ahead of or behind O by up to 0.1 m, 0.3-0.6 m outboard
    "x_k": (-0.1, 0.1), "y_k": (0.3, 0.6),
    # §4.1 the road forces on one front wheel (a 1-2.5 t car, to 0.8 g lateral), their points of action
    # and the tyre: road reaction 1-8 kN, cornering force and camber thrust either way, rolling
    # resistance against the travel; tyre stiffnesses 80-300 kN/m laterally, 150-450 kN/m vertically
    # (the Chrono Sedan's TMeasy tyre: 164 and 411 kN/m)
    "N": (1000.0, 8000.0), "C_force": (-5000.0, 5000.0), "R_force": (0.0, 500.0), "S_C": (-1500.0, 1500.0),
    "k_Tu": (8.0e4, 3.0e5), "k_Tv": (1.5e5, 4.5e5), "Delta_u": (-0.03, 0.03), "Delta_v": (0.0, 0.04),
    "z_e": (-0.5, -0.15),
    # E' in the wheel frame; the distances on the road to E'', E''', E* (rolling-resistance offset,
    # pneumatic trail, camber-thrust offset)
    "x_e_p_r": (-0.2, 0.2), "y_e_p_r": (0.05, 0.4), "z_e_p_r": (-0.5, -0.1),
    "d_2": (0.0, 0.02), "d_3": (0.0, 0.06), "d_star": (0.0, 0.05),
    # the wheel: weight 100-400 N, inertias about the spin axis and a diameter, spin rate to 150 rad/s
    # (40 m/s on a 0.27 m radius); the spindle's force and moments on it
    "W_W": (100.0, 400.0), "g": (9.78, 9.83), "J_W": (0.4, 1.6), "J_W_p": (0.25, 1.0), "omega": (5.0, 150.0),
    "X_r": (-8000.0, 8000.0), "Y_r": (-8000.0, 8000.0), "Z_r": (-8000.0, 8000.0),
    "M_Wx_r": (-2000.0, 2000.0), "M_Wz_r": (-2000.0, 2000.0),
    # §4.3 the kingpin part's reactions: the lower ball joint carries the spring's load (to 20 kN with a
    # motion ratio near 0.5), the upper ball joint and the tie rod the moments (to 15 and 10 kN)
    "X_L": (-20000.0, 20000.0), "Y_L": (-20000.0, 20000.0), "Z_L": (-20000.0, 20000.0),
    "X_U": (-15000.0, 15000.0), "Y_U": (-15000.0, 15000.0), "F_I": (-10000.0, 10000.0),
    # motion of the wheel's centre of gravity: accelerations with gravity's components (z about +g);
    # the turning radius of a left turn (positive; a right turn is the mirror image, rho odd)
    "x_k_r_dd": (-10.0, 10.0), "y_k_r_dd": (-10.0, 10.0), "z_k_r_dd": (0.0, 20.0), "rho": (15.0, 500.0),
    "phi_star_x_dd": (-50.0, 50.0), "phi_star_y_dd": (-100.0, 100.0), "phi_star_z_dd": (-50.0, 50.0),
    "theta": (-1.0, 1.0),
    # §4.2 the gyroscopic moments: steering rate to ±5 rad/s, roll rate to ±1 rad/s; the moments and the
    # direction cosines they enter (37)-(39) with
    # the motion's rates and accelerations (the wheel's travel to ±2 m/s, its spin to 150 rad/s), the road under the
    # contact centre (in xyz, the height of E over the stroke) and its rate, the tyre's damping and the tie rod's rate
    "z_k_dot": (-2.0, 2.0), "phi_W_dot": (-150.0, 150.0), "z_road": (-0.6, -0.1), "z_road_dot": (-2.0, 2.0),
    "z_k_dd": (-200.0, 200.0), "phi_W_dd": (-500.0, 500.0), "alpha_K_dd": (-200.0, 200.0),
    "c_Tv": (0.0, 2000.0), "k_I": (1.0e5, 1.0e7),
    "alpha_K_dot": (-5.0, 5.0), "psi_dot": (-1.0, 1.0), "M_a": (-300.0, 300.0), "M_psi": (-100.0, 100.0),
    "lambda_Ma_r": (-1.0, 1.0), "mu_Ma_r": (-1.0, 1.0), "nu_Ma_r": (-1.0, 1.0),
    "lambda_Mpsi_r": (-1.0, 1.0), "mu_Mpsi_r": (-1.0, 1.0), "nu_Mpsi_r": (-1.0, 1.0),
    # the ξ, ζ (ξ', ζ') components of the rates and of the wheel's angular momentum (J_W ω to 240 N m s);
    # points of the wheel plane (kingpin frame), of its line normal to the kingpin at η from K, and K (the plane equations before (43))
    "alpha_K_dot_xi": (-5.0, 5.0), "alpha_K_dot_zeta": (-5.0, 5.0), "H_a_xi": (-5.0, 5.0),
    "H_a_zeta": (-250.0, 250.0), "psi_dot_xi_p": (-1.0, 1.0), "psi_dot_zeta_p": (-1.0, 1.0),
    "H_psi_xi_p": (-1.0, 1.0), "H_psi_zeta_p": (-250.0, 250.0),
    "x_K": (-0.4, 0.4), "y_K": (-0.2, 0.6), "eta": (-0.4, 0.4), "x_k_K": (-0.1, 0.1), "y_k_K": (0.05, 0.25), "z_k_K": (-0.3, 0.0),
    # §4.5 the laws (63)-(66): a passenger tyre's cornering power 30-120 kN/rad and camber-thrust coefficient
    # 1-8 kN/rad per wheel, rolling friction 0.005-0.03, the slip's effect m |β_F|^n up to a few times μ_r0
    # at 0.2 rad (n 1-3); ground camber ±11° like σ; the spring 15-150 kN/m and the damper 0.5-8 kN s/m along
    # their own axis, deflection -5 cm (extended past free length: a negative push) to 20 cm (preloaded and
    # compressed), its rate to ±1.5 m/s
    "K_F": (3.0e4, 1.2e5), "C_C": (1.0e3, 8.0e3), "mu_r0": (0.005, 0.03), "m_R_exp": (0.0, 50.0),
    "n_R_exp": (1.0, 3.0), "sigma_R": (-0.2, 0.2),
    "k_S": (1.5e4, 1.5e5), "c_S": (500.0, 8000.0), "delta": (-0.05, 0.2), "delta_dot": (-1.5, 1.5),
    # (67): the two contact centres E', each in its own side's frame (y outward, z below O); the right one's x and z
    # ranges offset from the left's (within the same physical range) only so that the report's typical point (70% of
    # each range) is a rolled body whose contact centres are not abreast, where the print's dropped pitch term shows
    "x_e_p_left": (-0.2, 0.2), "y_e_p_left": (0.05, 0.35), "z_e_p_left": (-0.5, -0.15),
    "x_e_p_right": (-0.2, 0.1), "y_e_p_right": (0.05, 0.35), "z_e_p_right": (-0.45, -0.15),
    "x_e_p_this": (-0.2, 0.2), "y_e_p_this": (0.05, 0.35), "z_e_p_this": (-0.5, -0.15), "x_e_p_other": (-0.2, 0.2), "y_e_p_other": (0.05, 0.35), "z_e_p_other": (-0.5, -0.15),
}


# Where an angle is sampled that a relation holds for at any size (a rotation matrix, a unit vector turned
# about an axis): past ±90°, whatever its physical range.  The audit and the tests use this one range.
ANY_ANGLE: tuple[float, float] = (-1.6, 1.6)
# Steer to the inner wheel's full lock, ±46°: where the kingpin rotation angle (11) must still be found.
FULL_LOCK: tuple[float, float] = (-0.8, 0.8)


@dataclass(frozen=True)
class Point:
    """A point of the paper given by its xyz coordinates: as a kernel argument a (..., 3) array.
    A model function's parameter annotated ``Point`` receives the column (x_n, y_n, z_n)."""

    name: str
    meaning: str
    frame: str = "the xyz frame of its side"  # the axes its coordinates are given in

    @property
    def components(self) -> tuple[str, str, str]:
        return tuple(f"{c}_{self.name}" for c in "xyz")


# The points that kernels take or give.  (A point's name may also be a scalar of the table: a of (12)
# is a length, a of spring_seat the point A; a parameter's annotation says which.)
POINTS: dict[str, Point] = {p.name: p for p in (
    Point("a", "lower ball joint A (outer end of the lower arm)"),
    Point("b", "upper ball joint B (outer end of the upper arm)"),
    Point("k", "wheel centre K (the spindle's end, where the spindle's force acts)"),
    Point("c", "upper arm's pivot C, the foot of B on the upper arm's axis"),
    Point("h", "tie-rod end H on the knuckle arm"),
    Point("i", "inner tie-rod end I (on the steering linkage)"),
    Point("p", "spring seat P on the lower arm (lower end of the shock absorber)"),
    Point("q", "upper end Q of the shock absorber, fixed in the body"),
    Point("p_L", "spring seat P, fixed in the lower arm", "the lower arm's frame x_L y_L z_L of (2)"),
    Point("e", "lowest point E of the wheel, tyre deformation ignored (30)"),
    Point("e_p", "tyre contact centre E' after the tyre's deformation (30)"),
    Point("e_p_r", "tyre contact centre E' (31)-(33)", "the wheel frame x_r y_r z_r"),
)}


def _index(symbols: tuple[PaperSymbol, ...]) -> dict[str, PaperSymbol]:
    by_name: dict[str, PaperSymbol] = {}
    latex_seen: dict[str, str] = {}
    for s in symbols:
        if not s.name.isidentifier():
            raise ValueError(f"{s.name!r} is not a valid Python identifier")
        if s.name in by_name:
            raise ValueError(f"duplicate symbol name {s.name!r}")
        if s.latex in latex_seen:
            raise ValueError(f"duplicate latex {s.latex!r}: {latex_seen[s.latex]} and {s.name}")
        if s.parity not in _PARITIES:
            raise ValueError(f"{s.name}: parity {s.parity!r} not in {_PARITIES}")
        if s.section not in _SECTIONS:
            raise ValueError(f"{s.name}: section {s.section!r} not in {_SECTIONS}")
        if any(not 1 <= n <= 67 for n in s.equations):
            raise ValueError(f"{s.name}: equation number outside 1..67")
        by_name[s.name] = s
        latex_seen[s.latex] = s.name
    return by_name


def _with_domains(symbols):
    unknown = sorted(set(DOMAINS) - {s.name for s in symbols})
    if unknown:
        raise ValueError(f"DOMAINS names quantities that are not in the table: {unknown}")
    for name, (lo, hi) in DOMAINS.items():
        if not lo < hi:
            raise ValueError(f"{name}: empty domain ({lo}, {hi})")
    return tuple(replace(s, domain=DOMAINS.get(s.name)) for s in symbols)


SYMBOLS = _with_domains(SYMBOLS)
BY_NAME: dict[str, PaperSymbol] = _index(SYMBOLS)


@lru_cache(maxsize=None)
def sym(name: str) -> sympy.Symbol:
    """The real SymPy symbol of table entry ``name`` (the same object on every call)."""
    try:
        entry = BY_NAME[name]
    except KeyError:
        raise KeyError(f"{name!r} is not in derive.symbols.SYMBOLS") from None
    return sympy.Symbol(entry.name, real=entry.real)


def latex_names() -> dict[str, sympy.Symbol]:
    """Map every LaTeX spelling (canonical and OCR) to its symbol.

    Raises ValueError if two entries claim the same spelling.  Match the longest
    spelling first when tokenising.
    """
    out: dict[str, sympy.Symbol] = {}
    owner: dict[str, str] = {}
    for s in SYMBOLS:
        for spelling in (s.latex, *s.ocr_spellings):
            if spelling in owner:
                if owner[spelling] == s.name:
                    continue
                raise ValueError(
                    f"LaTeX spelling {spelling!r} claimed by both {owner[spelling]} and {s.name}")
            owner[spelling] = s.name
            out[spelling] = sym(s.name)
    return out


latex_names()  # fail at import if two entries claim one spelling


def canonical_names() -> dict:
    """{canonical LaTeX spelling: symbol} of every symbol of the table: what the parser reads (an OCR spelling
    must be repaired by a named fix first)."""
    return {s.latex: sym(s.name) for s in SYMBOLS}
