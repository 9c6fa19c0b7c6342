"""The loads in every member: (49)-(62) as one linear system in the unknown member forces, and its solution.

The three free bodies of a corner (the kingpin part (49)-(54), the lower arm (55)-(59), the upper arm
(60)-(62), ``derive.model.kingpin`` and ``derive.model.arms``) are written for any state: the points
in the side's xyz frame, the frames (2), (3), (4), (6) at the state's angles.  For a real corner the
spring seat P need not lie on OA as (22) has it; the lower arm's moment about its own axis y_L, which the
paper leaves out (it vanishes with P on OA), then needs the constraint moment M'_Ly: the project's one row
and one unknown more.  So the system is square, 15 × 15:

    unknowns  X_L, Y_L, Z_L, X_U, Y_U, F_I   (the arms' and the tie rod's forces on the kingpin part)
              X'_L, Y'_L, Z'_L, M'_L, M'_Ly  (the body's on the lower arm, at its axis)
              X'_U, Y'_U, M_U                (the body's on the upper arm)
              F_S                            (the spring's, (66): compression positive)
    given     X_r, Y_r, Z_r, M_Wx_r, M_Wz_r  (the spindle's force and moments on the wheel, (34)-(39))

It is block triangular: the kingpin part's moments about A hold X_U, Y_U, F_I alone (A's force has no
moment about A); its forces then give X_L, Y_L, Z_L; the lower arm's moment about its axis x_L gives
F_S, the rest of each arm one unknown per row.  ``solution`` solves it block by block (Cramer's rule on
each block, the earlier blocks' unknowns entering as placeholders so that CSE shares them), which is
straight-line code; ``system`` is the matrix itself, for the rank of a state and for a reference solve.
"""
from __future__ import annotations

import functools

import sympy

from derive import dag
from derive.model import Point, arms, at, frames, kingpin, point, symbolic
from derive.model.geometry import direction
from derive.model.sides import u
from derive.symbols import sym

GIVEN = ("X_r", "Y_r", "Z_r", "M_Wx_r", "M_Wz_r")
UNKNOWNS = ("X_L", "Y_L", "Z_L", "X_U", "Y_U", "F_I", "X_L_p", "Y_L_p", "Z_L_p", "M_L_p", "M_Ly_p",
            "X_U_p", "Y_U_p", "M_U", "F_S")
# The order of solution: (rows of equations(), unknowns they determine), each block's rows holding no
# unknown of a later block.  Rows: 0-5 the kingpin part (49)-(54), 6-11 the lower arm (55)-(59) and its
# moment about y_L, 12-14 the upper arm (60)-(62).
BLOCKS = (
    ((3, 4, 5), ("X_U", "Y_U", "F_I")),
    ((0, 1, 2), ("X_L", "Y_L", "Z_L")),
    ((9,), ("F_S",)),
    ((6,), ("X_L_p",)), ((7,), ("Y_L_p",)), ((8,), ("Z_L_p",)), ((10,), ("M_L_p",)), ((11,), ("M_Ly_p",)),
    ((12,), ("X_U_p",)), ((13,), ("Y_U_p",)), ((14,), ("M_U",)),
)
# The equation of each row of ``equations()`` (None: the lower arm's moment about y_L, not in the paper).
ROW_EQUATIONS = (49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, None, 60, 61, 62)
ROWS = ("(49) kingpin part, force along x_K", "(50) kingpin part, force along y_K",
        "(51) kingpin part, force along z_K", "(52) kingpin part, moment about A parallel to x_K",
        "(53) kingpin part, moment about A parallel to y_K", "(54) kingpin part, moment about the kingpin z_K",
        "(55) lower arm, force along x_L", "(56) lower arm, force along y_L", "(57) lower arm, force along z_L",
        "(58) lower arm, moment about its axis x_L", "(59) lower arm, moment about z_L through O",
        "lower arm, moment about its arm axis y_L through O (not in the paper)",
        "(60) upper arm, force along x_U", "(61) upper arm, force along y_U",
        "(62) upper arm, moment about z_U through C")


def interface(number):
    """(consumed, produced) of balance equation ``number`` as the solution reads it: it determines the
    unknowns of its block of ``BLOCKS`` and takes the state (``member_loads``'s inputs) and the unknowns
    the blocks before it determine."""
    row = ROW_EQUATIONS.index(number)
    order = [names for _, names in BLOCKS]
    k = next(j for j, (rows, _) in enumerate(BLOCKS) if row in rows)
    return (tuple(member_loads.inputs) + tuple(n for names in order[:k] for n in names), order[k])


def equations(a, b, c, h, i, k, p, q, m_L, m_U, m_r, m_K):
    """The 15 balances of a state, linear in ``UNKNOWNS``: points in xyz, frames body -> frame."""
    in_K = lambda x: m_K * (x - a)  # noqa: E731  kingpin-frame coordinates relative to A
    upright = kingpin.upright_equilibrium(in_K(k), in_K(b), in_K(h), direction(h, i), m_K, m_r, m_L, m_U, u)
    lower = arms.lower_arm_equilibrium(a, p, direction(p, q), m_L)
    upper = arms.upper_arm_equilibrium(b - c, m_U)
    return sympy.Matrix([*upright, *lower, *upper])


def _state():
    """The balances at the state the kernels take: the paper's angles for the frames, the points."""
    return equations(*(point(n) for n in "abchikpq"), frames.lower_arm_frame(), frames.upper_arm_frame(),
                     frames.wheel_frame(), frames.kingpin_frame())


def linear_system(rows=None):
    """(A, rhs) with rows · = A x - rhs, x = UNKNOWNS: the coefficients, exactly linear (checked).  Of the
    state's balances by default (computed once)."""
    if rows is None:
        return _state_system()
    x = [sym(n) for n in UNKNOWNS]
    A = rows.jacobian(x)
    if any(e.has(*x) for e in A):
        raise ValueError("the balances are not linear in the member forces")
    rhs = -rows.xreplace({s: 0 for s in x})  # rows are A x - rhs: their value at x = 0 is -rhs
    return A, rhs


@functools.lru_cache(maxsize=None)
def _state_system():
    return linear_system(_state())


def block_solution(A, rhs):
    """x of A x = rhs by ``BLOCKS``: each block by Cramer's rule.  The solve is written in placeholders
    (one per entry of A and rhs, one per unknown solved), then the entries are substituted, so that the
    expressions share them (as the closure's Newton step does)."""
    index = {n: j for j, n in enumerate(UNKNOWNS)}
    a_ph = {(r, j): sympy.Symbol(f"A{r}_{j}", real=True) for r in range(A.rows) for j in range(A.cols) if A[r, j] != 0}
    b_ph = {r: sympy.Symbol(f"B{r}", real=True) for r in range(A.rows)}
    entry = lambda r, j: a_ph.get((r, j), sympy.S.Zero)  # noqa: E731
    done, values = [], {}
    for rows, names in BLOCKS:
        cols = [index[n] for n in names]
        later = [j for j in range(len(UNKNOWNS)) if j not in cols and UNKNOWNS[j] not in done]
        if any(A[r, j] != 0 for r in rows for j in later):
            raise ValueError(f"block {names}: its rows hold an unknown of a later block")
        M = sympy.Matrix([[entry(r, j) for j in cols] for r in rows])
        b = sympy.Matrix([b_ph[r] - sum((entry(r, index[n]) * values[n] for n in done), sympy.S.Zero) for r in rows])
        if M.shape == (1, 1):
            sol = [b[0] / M[0, 0]]
        else:
            sol = list(M.adjugate() * b / M.det(method="berkowitz"))
        values.update(zip(names, sol))
        done += list(names)
    subs = {s: A[r, j] for (r, j), s in a_ph.items()} | {s: rhs[r] for r, s in b_ph.items()}
    return dag.xreplace(sympy.Matrix([values[n] for n in UNKNOWNS]), subs)


def loads_system():
    """The linear system of (49)-(62) in the member forces at a state, as (15, 16) [A | rhs]: rows
    ``ROWS``, columns ``UNKNOWNS`` then the right-hand side from the spindle's force and moments, in the
    inputs of ``member_loads``."""
    A, rhs = linear_system()
    return A.row_join(rhs)


def pivots(A):
    """The two pivots of ``BLOCKS`` that can vanish, scale-free and squared (no absolute value or root to
    evaluate): the kingpin part's moment block's det^2 over the product of its columns' squared lengths (a
    column is a moment vector, so its length is that of the lever whatever the row's axes and signs), and
    the spring row's coefficient^2 over |OP|^2; each between 0 (singular) and 1.  The force block is a
    rotation (m_K m_L^T) and every other pivot ±1.  Written in placeholders for the block's entries (then
    substituted), as ``block_solution`` is."""
    (rows, names), spring = BLOCKS[0], UNKNOWNS.index("F_S")
    entries = A.extract(list(rows), [UNKNOWNS.index(n) for n in names])
    ph = sympy.Matrix(3, 3, lambda r, j: sympy.Symbol(f"M{r}{j}", real=True) if entries[r, j] != 0 else 0)
    lengths = [sum(ph[r, j] ** 2 for r in range(3)) for j in range(3)]
    upright = ph.det(method="berkowitz") ** 2 / (lengths[0] * lengths[1] * lengths[2])
    upright = dag.xreplace(upright, {ph[r, j]: entries[r, j] for r in range(3) for j in range(3) if entries[r, j] != 0})
    p = point("p")
    return upright, A[BLOCKS[2][0][0], spring] ** 2 / (p.T * p)[0]


@symbolic
def member_loads(theta_L, phi_L, theta_oa, theta_U, phi_U, theta_bc, lam, theta_K, alpha, sigma, a: Point, b: Point,
                 c: Point, h: Point, i: Point, k: Point, p: Point, q: Point, X_r, Y_r, Z_r, M_Wx_r, M_Wz_r, u) -> (
        "X_L, Y_L, Z_L, X_U, Y_U, F_I, X_L_p, Y_L_p, Z_L_p, M_L_p, M_Ly_p, X_U_p, Y_U_p, M_U, F_S, pivot_upright, "
        "pivot_spring"):
    """The force in every member of a corner at a state: (49)-(62) solved for the 15 unknowns, and the pivots.

    Block by block (``BLOCKS``): the kingpin part's moments about A for X_U, Y_U, F_I, its forces for
    X_L, Y_L, Z_L, the lower arm's moment about its axis for F_S, then one unknown per row; then the two
    pivots that can vanish (``pivots``), by which a caller tells a singular state."""
    A, rhs = linear_system()
    out = block_solution(A, rhs).col_join(sympy.Matrix(pivots(A)))
    return at(out, theta_L=theta_L, phi_L=phi_L, theta_oa=theta_oa, theta_U=theta_U, phi_U=phi_U, theta_bc=theta_bc,
              lam=lam, theta_K=theta_K, alpha=alpha, sigma=sigma, a=a, b=b, c=c, h=h, i=i, k=k, p=p, q=q, X_r=X_r,
              Y_r=Y_r, Z_r=Z_r, M_Wx_r=M_Wx_r, M_Wz_r=M_Wz_r, u=u)
