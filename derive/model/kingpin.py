"""§4.3: the force and moment balance of the kingpin part (the upright), (49)-(54), from the free body.

The text before (49): the kingpin part's inertia and centrifugal forces are small beside the others and are
left out, so its forces and its moments about A balance.  Its free body (Fig. 15), each force as the text
and the earlier sections define it:

* at the wheel centre K, the wheel's reaction to the spindle's force on it: -(X_r, Y_r, Z_r), wheel-frame
  components (34)-(36) (printed X_T, Y_T, Z_T);
* the spindle's moment reacted: -(M_Wx(r), 0, M_Wz(r)) in the wheel frame's own coordinate sense (as (37),
  (39) use them: u M_W is the physical moment; no moment about the spin axis, the bearing turns freely);
* at A, the lower arm's force (X_L, Y_L, Z_L), lower-arm-frame components (2);
* at B, the upper arm's force (X_U, Y_U, 0), upper-arm-frame components (3).  It has no z_U component: the
  upper arm carries no spring and its inertia is neglected (text before (55)), so its moment balance about
  its own rotation axis x_U (through C, the arm along y_U at l_U from it) leaves the ball joint B no force
  normal to the arm's plane, l_U Z_U = 0: the upper arm is a link that can only push along its plane;
* at the tie-rod end H, the tie rod's force F_I along +HI, (λ_I, μ_I, ν_I) in xyz (18): tension positive
  (the tie rod pulls H towards I).

Each force is carried into the kingpin frame (6) by the product of frame matrices the text's coordinates
need (m_K m_r^T, m_K m_L^T, m_K m_U^T, m_K): the force rows are the sums along x_K, y_K, z_K.  The moment
rows are about the axes through A parallel to x_K, y_K, z_K in the PHYSICAL sense (right-hand rule about
the own axis as a vector in space, one sense on both wheels), as the print's left sides are: the moment
of a force F at r from A is u (r × F) with the cross product taken in the side's own (for the right wheel
left-handed) kingpin coordinates, and the reacted spindle moment is -u m_K m_r^T M_W.
"""
from __future__ import annotations

import functools

import sympy

from derive.compare import Domain
from derive.model import equation, frames, geometry
from derive.model.sides import reduce_side_matrix, u
from derive.symbols import ANY_ANGLE, sym
from derive.terms import TermTable

# (49)-(54) are identities of the rotations, so the angles are compared past ±90°; the tie rod's direction cosines
# over [-1, 1] (they enter linearly).
_SAMPLE = {**{sym(n): Domain(*ANY_ANGLE) for n in ("alpha", "sigma", "lam", "theta_K", "theta_L", "phi_L", "theta_oa",
                                                  "theta_U", "phi_U", "theta_bc", "eps", "alpha_K", "phi_kh")},
           **{sym(n): Domain(-1.0, 1.0) for n in ("lambda_I", "mu_I", "nu_I")}}


@functools.cache
def _paper_balances():
    """The six balances at the paper's points: (54) with the wheel's axis y_r the spindle (10), as the print has it
    (its other terms hold at any α, σ, ε, α_K)."""
    return (*paper_equilibrium()[:5], paper_equilibrium(wheel_on_spindle=True)[5])


def _balance(number) -> dict:
    """What @equation says of balance ``number`` of (49)-(54): its left side, sampling and terms."""
    k = number - 49
    return {"forms": lambda: {"lhs": _paper_balances()[k]}, "sample": _SAMPLE,
            "terms": lambda: TermTable("coefficients", "x_K y_K z_K", "A", k % 3, k >= 3,
                                       term_structure(wheel_on_spindle=number == 54))}

X_r, Y_r, Z_r = sym("X_r"), sym("Y_r"), sym("Z_r")
M_Wx, M_Wz = sym("M_Wx_r"), sym("M_Wz_r")
X_L, Y_L, Z_L = sym("X_L"), sym("Y_L"), sym("Z_L")
X_U, Y_U, F_I = sym("X_U"), sym("Y_U"), sym("F_I")
l_J, l_K, l_B = sym("l_J"), sym("l_K"), sym("l_B")
l_G, l_GH, phi_kh = sym("l_G"), sym("l_GH"), sym("phi_kh")
eps, alpha_K = sym("eps"), sym("alpha_K")
UNKNOWNS = (X_L, Y_L, Z_L, X_U, Y_U, F_I)
GIVEN = (X_r, Y_r, Z_r, M_Wx, M_Wz)
ROWS = (49, 50, 51, 52, 53, 54)


def _column(v):
    return sympy.Matrix(v).reshape(3, 1)


def upright_forces(k, b, h, t_I, m_K, m_r, m_L, m_U):
    """{name: (point relative to A, force)} of the kingpin part's free body, kingpin-frame columns; the
    reacted spindle moment is returned separately by ``upright_equilibrium``."""
    to_K = m_K * m_r.T
    return {
        "spindle": (_column(k), to_K * sympy.Matrix([-X_r, -Y_r, -Z_r])),
        "lower_arm": (sympy.zeros(3, 1), m_K * m_L.T * sympy.Matrix([X_L, Y_L, Z_L])),
        "upper_arm": (_column(b), m_K * m_U.T * sympy.Matrix([X_U, Y_U, 0])),
        "tie_rod": (_column(h), F_I * (m_K * _column(t_I))),
    }


# (49)-(54): the kingpin part's six balances at the paper's points (``_paper_balances``), each compared as its left
# side, with its terms for the report's table
@equation(49, "the forces on the kingpin part along x_K: -(X_r, Y_r, Z_r) at K through m_K m_r^T, the lower arm's "
          "(X_L, Y_L, Z_L) through m_K m_L^T, the upper arm's (X_U, Y_U, 0) through m_K m_U^T, F_I along +HI "
          "through m_K", block="kingpin", **_balance(49))
@equation(50, "the same forces along y_K", block="kingpin", **_balance(50))
@equation(51, "the same forces along z_K", block="kingpin", **_balance(51))
@equation(52, "the moments about the axis through A parallel to x_K, physical sense: u (r × F) in own kingpin "
          "coordinates for each force (K = (0, 0, l_J) + l_K s, B = (0, 0, l_B), H = G + l_GH (-sin, cos, 0)"
          "(u α_K + φ_kh)) and the reacted spindle moment -u m_K m_r^T (M_Wx(r), 0, M_Wz(r))", block="kingpin",
          **_balance(52))
@equation(53, "the same moments about the axis through A parallel to y_K", block="kingpin", **_balance(53))
@equation(54, "the same moments about the axis through A parallel to z_K, the wheel's axis y_r the spindle JK "
          "(10) through (6) (the wheel turns on it): Y_r, along it through K and J, has no moment about the "
          "kingpin", block="kingpin", **_balance(54))
def upright_equilibrium(k, b, h, t_I, m_K, m_r, m_L, m_U, u=u) -> sympy.Matrix:
    """The six balance equations of the kingpin part, (49)-(54): their left-hand sides, a (6, 1) column.

    ``k``, ``b``, ``h``: kingpin-frame coordinates, relative to the lower ball joint A, of the wheel centre K
    (where the spindle's force acts), the upper ball joint B and the tie-rod end H; ``t_I``: the tie rod's
    unit vector (λ_I, μ_I, ν_I) in xyz (18); ``m_K``, ``m_r``, ``m_L``, ``m_U``: the body -> frame matrices
    (6), (4), (2), (3), any expressions.

    Rows 0-2, (49)-(51): the sums of the forces on the kingpin part along x_K, y_K, z_K.  Rows 3-5,
    (52)-(54): the moments of the forces on it about the axes through A parallel to x_K, y_K, z_K, in the
    physical sense (the print's): u (r × F) in own kingpin coordinates, plus the reacted spindle moment
    -u (m_K m_r^T)(M_Wx(r), 0, M_Wz(r)).  Linear in the unknowns X_L, Y_L, Z_L (the lower arm's force on the
    kingpin part at A, lower-arm-frame components), X_U, Y_U (the upper arm's, at B, upper-arm frame; no z_U
    component: the upper arm's moment balance about its own axis x_U, with no spring on it and its inertia
    neglected, allows it no force normal to its plane) and F_I (the tie rod's force along +HI, tension
    positive), with the spindle's force (X_r, Y_r, Z_r) on the wheel (wheel frame; the kingpin part
    receives its reaction) and its moments M_Wx(r), M_Wz(r) (own coordinate sense) given.
    """
    parts = upright_forces(k, b, h, t_I, m_K, m_r, m_L, m_U)
    force = sum((f for _, f in parts.values()), sympy.zeros(3, 1))
    moment = sum((u * r.cross(f) for r, f in parts.values()), sympy.zeros(3, 1))
    moment += -u * (m_K * m_r.T * sympy.Matrix([M_Wx, 0, M_Wz]))
    return reduce_side_matrix(force.col_join(moment))


def spindle_root():
    """J - A in the kingpin frame: l_J up the kingpin (Fig. 15)."""
    return sympy.Matrix([0, 0, l_J])


def paper_points():
    """(K, B, H) - A in the kingpin frame, as the paper has them (Fig. 15; the project's d_JK = 0):
    K = (0, 0, l_J) + l_K s with s the spindle (10); B = (0, 0, l_B); H = G + l_GH (-sin(u α_K + φ_kh),
    cos(u α_K + φ_kh), 0) with G = (0, 0, l_G), the knuckle arm GH normal to the kingpin at φ_kh from JK's
    projection, turned with the upright by the own-frame angle u α_K (derive/model/closure.upright_points)."""
    s = geometry.spindle_direction_kingpin()
    k = spindle_root() + l_K * s
    b = sympy.Matrix([0, 0, l_B])
    a = u * alpha_K + phi_kh
    h = sympy.Matrix([-l_GH * sympy.sin(a), l_GH * sympy.cos(a), l_G])
    return k, b, h


def tie_rod():
    return sympy.Matrix([sym("lambda_I"), sym("mu_I"), sym("nu_I")])


def wheel_on_spindle_frame():
    """The wheel frame (4) with its spin axis y_r (second row) set to the spindle (10) carried into body axes by
    (6), (m_K)^T s: the text's wheel turns on the spindle JK, so the two are one line.  x_r and z_r (rows 1, 3)
    stay (4)'s, in α and σ, as the print writes them."""
    m = frames.wheel_frame().copy()
    m[1, :] = (frames.kingpin_frame().T * geometry.spindle_direction_kingpin()).T
    return m


def paper_equilibrium(wheel_on_spindle: bool = False):
    """``upright_equilibrium`` at the paper's points, in the paper's frames (6), (4), (2), (3); with
    ``wheel_on_spindle`` the wheel's axis y_r is the spindle (10) (``wheel_on_spindle_frame``): then Y_r, acting
    along the spindle through K and J, has no moment about the kingpin, which is how (54) is printed."""
    k, b, h = paper_points()
    m_r = wheel_on_spindle_frame() if wheel_on_spindle else frames.wheel_frame()
    return upright_equilibrium(k, b, h, tie_rod(), frames.kingpin_frame(), m_r, frames.lower_arm_frame(),
                               frames.upper_arm_frame())


def terms(row, equation=None):
    """{symbol: coefficient} of one row of ``equation`` (default the paper's) in the 11 forces and moments."""
    eq = paper_equilibrium() if equation is None else equation
    e = sympy.expand(eq[row])
    return {s: e.coeff(s) for s in UNKNOWNS + GIVEN}


# --- the terms of (49)-(54), for the audit's term-by-term table ------------------------------------

def term_structure(wheel_on_spindle: bool = False):
    """{symbol: (point of action, arm from A, direction)} of every force and moment of the kingpin part at the
    paper's points, kingpin-frame columns: the force (moment) on the kingpin part is the symbol times the direction;
    the arm of a couple (the spindle's moments) is None.  A row of (49)-(51) is the sum of symbol × direction_i, a
    row of (52)-(54) of symbol × u (arm × direction)_i, a couple's symbol × direction_i
    (``upright_equilibrium``)."""
    k, b, h = paper_points()
    m_K = frames.kingpin_frame()
    m_r = wheel_on_spindle_frame() if wheel_on_spindle else frames.wheel_frame()
    to_K, e = m_K * m_r.T, sympy.eye(3)
    out = {s: ("K", _column(k), -to_K * e[:, i]) for i, s in enumerate((X_r, Y_r, Z_r))}
    out.update({s: ("A", sympy.zeros(3, 1), m_K * frames.lower_arm_frame().T * e[:, i])
                for i, s in enumerate((X_L, Y_L, Z_L))})
    out.update({s: ("B", _column(b), m_K * frames.upper_arm_frame().T * e[:, i]) for i, s in enumerate((X_U, Y_U))})
    out[F_I] = ("H", _column(h), m_K * tie_rod())
    out.update({s: ("", None, -u * to_K * e[:, i]) for i, s in ((0, M_Wx), (2, M_Wz))})
    return out
