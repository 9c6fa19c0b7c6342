"""Printed records of §4.4, the balance of the lower arm (55)-(59) and of the upper arm (60)-(62).

Each block is one line of ``irie-ueda-1967.txt`` verbatim (``lines``).  Each display is a balance
"... = 0", compared as its left-hand side in the print's own arrangement: the forces on the arm, and its
moments about the stated axis in the own-coordinate sense (the physical moment is u times it; the print
leaves out that common factor of a balance, see derive/model/arms.py).

The OCR of §4.4 is clean where the rest of the paper is not: the upper arm's subscript U is printed U
(not V) in (60)-(62) and the text after them; θ_oa is \\theta_{oa} throughout; l_P and l_L are printed
l_P, l_L (not (22)'s l_p / l_r); every \\left\\{ has its \\right\\}.  No OCR fix is needed (the records list
none, and tests/test_arms.py proves the blocks hold none of those spellings).

The spring force of (55)-(59) is an erratum of sense, the same in all five (see ``_SPRING_SENSE``).
"""
from __future__ import annotations

import re

from derive.paper import Erratum, Printed

_LINES = {
    55: (751, r"""$$-X_L + F_S (\lambda_S \cos \phi_L \cos \theta_L + \mu_S \cos \phi_L \sin \theta_L + \nu_S \sin \phi_L) + X'_L = 0 \quad (55)$$"""),
    56: (755, r"""$$-Y_L + F_S \left\{ \lambda_S (\sin \theta_{oa} \sin \phi_L \cos \theta_L - \cos \theta_{oa} \sin \theta_L) + \mu_S (\sin \theta_{oa} \sin \phi_L \sin \theta_L + \cos \theta_{oa} \cos \theta_L) - \nu_S \sin \theta_{oa} \cos \phi_L \right\} + Y'_L = 0 \quad (56)$$"""),
    57: (759, r"""$$-Z_L + F_S \left\{ -\lambda_S (\cos \theta_{oa} \sin \phi_L \cos \theta_L + \sin \theta_{oa} \sin \theta_L) - \mu_S (\cos \theta_{oa} \sin \phi_L \sin \theta_L - \sin \theta_{oa} \cos \theta_L) + \nu_S \cos \theta_{oa} \cos \phi_L \right\} + Z'_L = 0 \quad (57)$$"""),
    58: (763, r"""$$-Z_L l_L + F_S l_P \left\{ -\lambda_S (\cos \theta_{oa} \sin \phi_L \cos \theta_L + \sin \theta_{oa} \sin \theta_L) - \mu_S (\cos \theta_{oa} \sin \phi_L \sin \theta_L - \sin \theta_{oa} \cos \theta_L) + \nu_S \cos \theta_{oa} \cos \phi_L \right\} = 0 \quad (58)$$"""),
    59: (767, r"""$$X_L l_L - F_S l_P (\lambda_S \cos \phi_L \cos \theta_L + \mu_S \cos \phi_L \sin \theta_L + \nu_S \sin \phi_L) + M'_L = 0 \quad (59)$$"""),
    60: (775, r"""$$-X_U + X'_U = 0 \quad (60)$$"""),
    61: (779, r"""$$-Y_U + Y'_U = 0 \quad (61)$$"""),
    62: (783, r"""$$X_U l_U + M_U = 0 \tag{62}$$"""),
}


def _form(number):
    """The left-hand side of the balance "... = 0" of equation ``number``."""
    return (("lhs", r"\$\$(.*?) = 0 \\(?:quad \(" + str(number) + r"\)|tag\{" + str(number) + r"\})\$\$"),)


def _lhs(number):
    return re.search(_form(number)[0][1], _LINES[number][1]).group(1)


_SPRING_SENSE = (
    "The spring force enters (55)-(59) along +(λ_S, μ_S, ν_S), the cosines of P -> Q (19), which the text after "
    "(59) names ('(λ_S, μ_S, ν_S) are the shock absorber's direction cosines in xyz, see (19)'): the print pulls the "
    "seat P towards Q for a positive F_S.  But F_S of (66) is 'the force transmitted from the body to the lower arm "
    "through the suspension spring', k_S δ + c_S δ̇ with δ = l_S(0) - l_S (21) compression positive: a compressed "
    "spring pushes its two ends apart, so a positive F_S pushes P away from Q, along -(λ_S, μ_S, ν_S), wherever Q "
    "is (the cross-check spring_force_on_the_arm_is_minus_the_gradient_of_the_spring_energy derives it from the "
    "spring's potential).  Not an OCR artefact: the sign is the same in all five equations, four '+ F_S' and the "
    "'- F_S' of (59) whose cross product turns it, each consistent with the others and with a force along +PQ; no "
    "misread glyph makes five consistent signs.  Nor does the text state another sign convention for F_S: (66) is "
    "its only definition.  Read as printed, a car at rest would hold its body up on a spring in tension (the "
    "cross-check a_car_at_rest_compresses_its_spring: with the arm level and the spring upright, the print's (58) "
    "gives F_S = Z_L l_L / (l_P ν_S) < 0 where the wheel load makes Z_L < 0; tests/test_arms.py shows it on the "
    "Sedan's corner, where virtual work gives F_S = N / motion ratio > 0).  Corrected: -F_S for F_S in (55)-(59); "
    "the kernels use the corrected forms.  The printed form differs from the corrected one by 2 F_S times the "
    "spring's component (times l_P in (58), (59)), the closed difference below.")


def _corrected(number):
    text = _lhs(number)
    old, new = ("- F_S", "+ F_S") if number == 59 else ("+ F_S", "- F_S")
    if text.count(old) != 1:
        raise ValueError(f"({number}): the spring term {old!r} is not found once")
    return text.replace(old, new)


_TITLES = {
    55: "lower arm: forces along its rotation axis x_L",
    56: "lower arm: forces along the arm y_L",
    57: "lower arm: forces along z_L, normal to the arm and its axis",
    58: "lower arm: moments about its rotation axis x_L",
    59: "lower arm: moments about z_L through O",
    60: "upper arm: forces along its rotation axis x_U",
    61: "upper arm: forces along the arm y_U",
    62: "upper arm: moments about the axis through C normal to the arm and its axis (z_U)",
}

_LOWER_NOTE = (
    "The lower arm as a free body (inertia and centrifugal forces neglected, the text before (55)): -(X_L, Y_L, Z_L) "
    "at A from the kingpin part (X_L, ... being the arm's force on the kingpin part, lower-arm components), the "
    "spring's -F_S (λ_S, μ_S, ν_S) at P (compression positive, (66)), the body's (X'_L, Y'_L, Z'_L) and constraint "
    "moments through the axis, reduced to O.  The spring's components in the lower-arm frame are (2) times "
    "(λ_S, μ_S, ν_S): the rows of (2) are what the print writes out.")

_NOTES = {
    55: _LOWER_NOTE,
    56: _LOWER_NOTE,
    57: _LOWER_NOTE,
    58: _LOWER_NOTE + "  About x_L through O: A = (0, l_L, 0) and P = (0, l_P, 0) in lower-arm components (P on OA, "
        "(22)); the revolute axis gives no moment about itself, so (58) has no reaction and fixes F_S.  The print's "
        "row is the own-coordinate moment; the physical moment is u times it, a common factor of the balance.",
    59: _LOWER_NOTE + "  About z_L through O, with M'_L the constraint moment 'in the x_L y_L plane' (after (59)), in "
        "the own-coordinate sense like the row (even).  The paper leaves out the moment about the arm's own axis "
        "y_L: with P on OA every force acts on the line OA (or at O) and it is 0 = M'_Ly (cross-check "
        "lower_arm_moment_about_y_L_vanishes_with_the_seat_on_OA); a real corner's seat off OA needs M'_Ly, the "
        "sixth row of lower_arm_equilibrium.",
    60: "The upper arm as a free body: -(X_U, Y_U, Z_U) at B from the kingpin part, (X'_U, Y'_U, Z'_U) and the "
        "constraint moments through its axis at C.  No spring acts on it: its moment about x_U is -l_U Z_U alone, so "
        "Z_U = 0 (why (49)-(54) have no Z_U) and the z_U force balance gives Z'_U = 0 (cross-check "
        "upper_arm_carries_no_force_along_z_U).",
    61: "As (60): along the arm y_U.  B lies on the line C y_U, so no force at B has a moment about y_U and its "
        "constraint moment M'_Uy is 0 (cross-check upper_arm_has_no_moment_about_its_own_axis_y_U).",
    62: "About z_U through C: B = C + l_U y_U, so -(X_U, Y_U, 0) at B has the own-coordinate moment X_U l_U; M_U the "
        "constraint moment 'in the x_U y_U plane' (after (62)), own-coordinate sense (even).  The physical moment "
        "is u times the row, a common factor of the balance.",
}


def _record(number):
    line, block = _LINES[number]
    errata = ()
    if number <= 59:
        errata = (Erratum(form="lhs", corrected_latex=_corrected(number), explanation=_SPRING_SENSE),)
    # (55)-(59) apply the spring force in the wrong sense: errata; (60)-(62) verified as printed
    return Printed(number=number, verdict="erratum" if number <= 59 else "verified", title=_TITLES[number], blocks=(block,), lines=(line,), forms=_form(number),
                   errata=errata, note=_NOTES[number])


EQ55, EQ56, EQ57, EQ58, EQ59, EQ60, EQ61, EQ62 = (_record(n) for n in range(55, 63))

RECORDS = (EQ55, EQ56, EQ57, EQ58, EQ59, EQ60, EQ61, EQ62)
