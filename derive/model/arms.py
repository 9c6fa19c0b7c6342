"""§4.4: the force and moment balance of the lower arm (55)-(59) and of the upper arm (60)-(62).

Built from the definitions, never from the printed (55)-(62):

* the arms.  The lower arm turns about its axis x_L through O (the origin of xyz) and runs from O to the
  ball joint A along y_L (A = (m_L)^T (0, l_L, 0), (2), (16)); the upper arm turns about x_U through C and
  runs from C to B along y_U (B = C + (m_U)^T (0, l_U, 0), (3), (17)).  Inertia and centrifugal forces are
  neglected (the text before (55)): each arm is a free body in equilibrium.
* the forces on the lower arm.  At A it receives -(X_L, Y_L, Z_L): (X_L, Y_L, Z_L) is the lower arm's force
  ON THE KINGPIN PART, in lower-arm components (text after (54)).  At the spring seat P the spring acts
  along its axis PQ: F_S of (66) is "the force transmitted from the body to the lower arm through the
  spring", F_S = k_S δ + c_S δ̇ with δ = l_S(0) - l_S (21) compression positive, so a positive F_S pushes
  P AWAY from Q: the force on the arm is -F_S (λ_S, μ_S, ν_S), the cosines of P -> Q (19) (a compressed
  spring pushes its two ends apart, wherever Q is).  Through its axis the body gives the force
  (X'_L, Y'_L, Z'_L) (lower-arm components) and, the resultant being taken at O, the constraint moments
  M'_L about z_L (the text: "in the x_L y_L plane") and M'_Ly about y_L (the project's, which the paper
  leaves out: 0 when P lies on OA, as (22) has it).  A revolute joint gives no moment about its own axis
  x_L: that balance, (58), has no reaction.
* the forces on the upper arm: -(X_U, Y_U, Z_U) at B, (X'_U, Y'_U, Z'_U) and the constraint moments
  M'_Uy (about y_U) and M_U (about z_U, "in the x_U y_U plane") through C.  No spring acts on it, so its
  moment about its own axis x_U is -l_U Z_U alone: Z_U = 0, which is why (49)-(54) have no Z_U, and then
  Z'_U = 0; B lies on the line C y_U, so no force at B has a moment about y_U: M'_Uy = 0.  What is left
  is (60)-(62).
* the moments' sense.  The rows are the moments as a cross product in each side's own coordinates gives
  them, (r × F) + the constraint moments, the latter in the same own-coordinate sense (so, like the
  spindle's M_Wx(r), they are even under the mirror).  The right side's axes are left-handed, so the
  physical moment about an own axis is u times the row (DESIGN §3): a balance "= 0" is the same equation
  either way, and the print writes it without the common factor u (the cross-check
  moment_rows_are_u_times_the_physical_moment_in_vehicle_axes shows it).

``lower_arm_equilibrium`` and ``upper_arm_equilibrium`` are the interface the loads solver
(derive/model/loads.py) is built on: plain functions of the points and frame matrices, so that a real
corner's seat P off the line OA is covered; ``paper_*`` put in the paper's geometry (P on OA by (22)).
"""
from __future__ import annotations

import sympy

from derive.compare import Domain
from derive.model import equation, frames
from derive.symbols import sym

# (55)-(62)'s given forces, the arms' forces on the kingpin part, sampled as a front corner's, to 15 kN either way
_LOWER_SAMPLE = {sym(f): Domain(-15000.0, 15000.0) for f in ("X_L", "Y_L", "Z_L")}
_UPPER_SAMPLE = {sym(f): Domain(-15000.0, 15000.0) for f in ("X_U", "Y_U")}

# the given forces: the arms' forces on the kingpin part (text after (54)), arm components
X_L, Y_L, Z_L = sym("X_L"), sym("Y_L"), sym("Z_L")
X_U, Y_U = sym("X_U"), sym("Y_U")
# the unknowns: the body's reactions on the arms through their axes, and the spring force (66)
X_L_p, Y_L_p, Z_L_p = sym("X_L_p"), sym("Y_L_p"), sym("Z_L_p")
M_L_p, M_Ly_p = sym("M_L_p"), sym("M_Ly_p")
X_U_p, Y_U_p, M_U = sym("X_U_p"), sym("Y_U_p"), sym("M_U")
F_S = sym("F_S")
l_L, l_P, l_U = sym("l_L"), sym("l_P"), sym("l_U")
SPRING = sympy.Matrix([sym("lambda_S"), sym("mu_S"), sym("nu_S")])  # (19): P -> Q in xyz

LOWER_UNKNOWNS = (X_L_p, Y_L_p, Z_L_p, M_L_p, M_Ly_p, F_S)
UPPER_UNKNOWNS = (X_U_p, Y_U_p, M_U)
# what the paper leaves out of the upper arm (the symbol table's project rows: the balances below show them 0)
Z_U = sym("Z_U")  # the upper arm's force on the kingpin part along z_U
Z_U_p = sym("Z_U_p")  # the body's force on the upper arm along z_U
M_Uy_p = sym("M_Uy_p")  # the body's constraint moment on the upper arm about y_U

# the rows of lower_arm_equilibrium: (55), (56), (57) forces along x_L, y_L, z_L; (58) about x_L; (59)
# about z_L; the project's moment about y_L
LOWER_ROWS = ("55", "56", "57", "58", "59", "y_L")


def spring_force_on_arm(t_S=SPRING):
    """The spring's force on the lower arm at P in xyz: -F_S (λ_S, μ_S, ν_S), compression positive (66),
    pushing P away from Q."""
    return -F_S * sympy.Matrix(t_S)


def lower_arm_balance_in_arm_axes(a_L, p_L, t_L) -> sympy.Matrix:
    """(6, 1): the lower arm's balance, every vector in lower-arm components: A (a_L), P (p_L) from O and
    the spring's unit vector P -> Q (t_L).  Rows: the force sums along x_L, y_L, z_L, the moment sums
    about x_L, z_L and y_L through O (own-coordinate sense), each "= 0"."""
    a_L, p_L, t_L = sympy.Matrix(a_L), sympy.Matrix(p_L), sympy.Matrix(t_L)
    at_a = -sympy.Matrix([X_L, Y_L, Z_L])  # the kingpin part's reaction on the arm
    at_p = -F_S * t_L  # the spring pushes P away from Q
    through_o = sympy.Matrix([X_L_p, Y_L_p, Z_L_p])
    constraint = sympy.Matrix([0, M_Ly_p, M_L_p])  # no moment about the rotation axis x_L
    force = at_a + at_p + through_o
    moment = a_L.cross(at_a) + p_L.cross(at_p) + constraint
    return sympy.Matrix([force[0], force[1], force[2], moment[0], moment[2], moment[1]])


# (55)-(62): each a balance "... = 0", compared as its left-hand side: the forces on the arm in arm components, the
# moments in the own-coordinate sense (u times the physical moment: a common factor, left out as the print does);
# the given forces, the arms' forces on the kingpin part (§4.3's rows, no physical domain in the table yet), sampled
# as a front corner's, to 15 kN either way
@equation(55, "the lower arm's forces along x_L: -X_L at A from the kingpin part, the spring's -F_S (λ_S, μ_S, "
          "ν_S) at P (compression positive, (66)) in lower-arm components through (2), and X'_L from the body",
          block="arms", forms=lambda: {"lhs": paper_lower_arm()[0]}, sample=_LOWER_SAMPLE)
@equation(56, "the lower arm's forces along y_L, as (55)", block="arms",
          forms=lambda: {"lhs": paper_lower_arm()[1]}, sample=_LOWER_SAMPLE)
@equation(57, "the lower arm's forces along z_L, as (55)", block="arms",
          forms=lambda: {"lhs": paper_lower_arm()[2]}, sample=_LOWER_SAMPLE)
@equation(58, "the lower arm's moments about x_L through O, (r × F)_x with A = (0, l_L, 0), P = (0, l_P, 0) in "
          "lower-arm components ((16), (22)); a revolute axis: no reaction moment about it", block="arms",
          forms=lambda: {"lhs": paper_lower_arm()[3]}, sample=_LOWER_SAMPLE)
@equation(59, "the lower arm's moments about z_L through O, (r × F)_z, with the constraint moment M'_L",
          block="arms", forms=lambda: {"lhs": paper_lower_arm()[4]}, sample=_LOWER_SAMPLE)
def lower_arm_equilibrium(a, p, t_S, m_L) -> sympy.Matrix:
    """(6, 1): the lower arm's force and moment balance, each row "= 0": (55), (56), (57) (forces along x_L,
    y_L, z_L), (58) (moment about x_L through O), (59) (about z_L), and the moment about the arm's own axis
    y_L through O (with M'_Ly; 0 when P is on OA), with the spring force F_S of (66) corrected in sense
    (compression positive: on the arm along -(λ_S, μ_S, ν_S)).

    a, p: the xyz coordinates of the ball joint A and the spring seat P (any point of the arm; O is the
    origin); t_S: the spring's unit vector P -> Q in xyz (19); m_L: the body -> lower-arm matrix (2)."""
    m_L = sympy.Matrix(m_L)
    return lower_arm_balance_in_arm_axes(m_L * sympy.Matrix(a), m_L * sympy.Matrix(p), m_L * sympy.Matrix(t_S))


def upper_arm_free_body(b_c, m_U, Z_U=Z_U) -> sympy.Matrix:
    """(6, 1): the upper arm's whole balance, forces along x_U, y_U, z_U and moments about x_U, y_U, z_U
    through C (own-coordinate sense), with the z_U force Z_U and the reactions Z'_U, M'_Uy the paper leaves
    out; b_c = B - C in xyz, m_U the body -> upper-arm matrix (3)."""
    r = sympy.Matrix(m_U) * sympy.Matrix(b_c)
    at_b = -sympy.Matrix([X_U, Y_U, Z_U])
    through_c = sympy.Matrix([X_U_p, Y_U_p, Z_U_p])
    constraint = sympy.Matrix([0, M_Uy_p, M_U])  # no moment about the rotation axis x_U
    force = at_b + through_c
    moment = r.cross(at_b) + constraint
    return sympy.Matrix([*force, *moment])


@equation(60, "the upper arm's forces along x_U: -X_U at B from the kingpin part, X'_U from the body", block="arms",
          forms=lambda: {"lhs": paper_upper_arm_in_arm_axes()[0]}, sample=_UPPER_SAMPLE)
@equation(61, "the upper arm's forces along y_U, as (60)", block="arms",
          forms=lambda: {"lhs": paper_upper_arm_in_arm_axes()[1]}, sample=_UPPER_SAMPLE)
@equation(62, "the upper arm's moments about z_U through C, (r × F)_z with B - C = (0, l_U, 0) in upper-arm "
          "components (17), and the constraint moment M_U; Z_U = 0 by its moment about x_U", block="arms",
          forms=lambda: {"lhs": paper_upper_arm_in_arm_axes()[2]}, sample=_UPPER_SAMPLE)
def upper_arm_equilibrium(b_c, m_U) -> sympy.Matrix:
    """(3, 1): the upper arm's balance, each row "= 0": (60) force along x_U, (61) along y_U, (62) moment
    about the axis through C normal to the arm and its axis (z_U); with Z_U = 0 (its moment about x_U).

    b_c: B - C in xyz (B = C + l_U y_U); m_U: the body -> upper-arm matrix (3)."""
    full = upper_arm_free_body(b_c, m_U, Z_U=0)
    return sympy.Matrix([full[0], full[1], full[5]])


# --- the paper's geometry -------------------------------------------------------------------------


def paper_lower_arm_points():
    """A and P in lower-arm components: A = (0, l_L, 0) (the arm from O along y_L), P = (l_P / l_L) A
    (22): (0, l_P, 0)."""
    a_L = sympy.Matrix([0, l_L, 0])
    return a_L, l_P * a_L / l_L


def paper_lower_arm(m_L=None) -> sympy.Matrix:
    """lower_arm_balance_in_arm_axes in the paper's geometry: A, P on y_L (22), the spring (19) in lower-arm
    components through (2)."""
    m_L = frames.lower_arm_frame() if m_L is None else m_L
    a_L, p_L = paper_lower_arm_points()
    return lower_arm_balance_in_arm_axes(a_L, p_L, m_L * SPRING)


def paper_upper_arm() -> sympy.Matrix:
    """upper_arm_equilibrium with B - C = (m_U)^T (0, l_U, 0) (the arm from C along y_U, (17)), in upper-arm
    components."""
    return upper_arm_equilibrium(frames.upper_arm_frame().T * sympy.Matrix([0, l_U, 0]), frames.upper_arm_frame())


def paper_upper_arm_in_arm_axes() -> sympy.Matrix:
    """The same, r = (0, l_U, 0) put in directly (m_U m_U^T = 1): the derivation the audit shows."""
    return upper_arm_equilibrium(sympy.Matrix([0, l_U, 0]), sympy.eye(3))
