"""Cross-checks of §4.4, the arms' balances (55)-(62): each row against a free-body sum assembled in body (xyz)
axes, the moments' sense against the physical moment in the vehicle's right-handed axes on both sides, the
balances the paper leaves out (the lower arm about y_L; the upper arm along z_U, about x_U and y_U), the
spring's sense from its potential, a car at rest, and the mirror rule of the unknowns."""
from __future__ import annotations

import sympy

from derive.checks import cross_check, free, mirror
from derive.compare import Domain, compare, compare_numeric, measure
from derive.model import arms, frames, geometry, point
from derive.model.sides import u
from derive.symbols import BY_NAME, sym

_ROW = {55: 0, 56: 1, 57: 2, 58: 3, 59: 4}
_GIVEN = {sym(n): Domain(-15000.0, 15000.0) for n in ("X_L", "Y_L", "Z_L", "X_U", "Y_U")}
# what no printed balance holds (sampled here only): the upper arm's Z_U, Z'_U, M'_Uy and the lower arm's M'_Ly
_LOST = {arms.Z_U: Domain(-15000.0, 15000.0), arms.Z_U_p: Domain(-15000.0, 15000.0),
         arms.M_Uy_p: Domain(-3000.0, 3000.0), arms.M_Ly_p: Domain(-1000.0, 1000.0)}


def _domains(d, *names):
    """The derivation's domains, the given forces', the lost reactions' and the named table rows' (points)."""
    extra = {sym(n): Domain(*BY_NAME[n].domain) for n in names}
    return {**d.domains, **_GIVEN, **_LOST, **extra}


def _as_printed(number):
    """The printed forms of ``number`` as printed, parsed (the checks' ``printed`` holds an erratum's form corrected)."""
    from derive.symbols import canonical_names
    from derive.paper import all_records
    from derive.paper.latex import parse

    record = next(r for r in all_records() if r.number == number)
    return {k: parse(v, canonical_names()) for k, v in record.form_latex().items()}


def _with_unit(evidence, unit):
    for ev in evidence:
        ev["unit"] = unit
    return evidence


def _lower_free_body_xyz(a, p, t_S, m_L):
    """The lower arm's force and moment sums about O in body axes, assembled there: the kingpin part's
    -(X_L, Y_L, Z_L) (lower-arm components, carried to xyz by (m_L)^T) at A, the spring's -F_S t_S at P, the
    body's reaction force and the own-coordinate constraint moment (0, M'_Ly, M'_L) at O."""
    back = m_L.T
    f_a = -back * sympy.Matrix([arms.X_L, arms.Y_L, arms.Z_L])
    f_p = -arms.F_S * t_S
    f_o = back * sympy.Matrix([arms.X_L_p, arms.Y_L_p, arms.Z_L_p])
    m_o = back * sympy.Matrix([0, arms.M_Ly_p, arms.M_L_p])
    return f_a + f_p + f_o, a.cross(f_a) + p.cross(f_p) + m_o


def _general_lower():
    """A, P, t_S as free coordinates (P off OA), the frame (2)."""
    return point("a"), point("p"), arms.SPRING, frames.lower_arm_frame()


@cross_check(55, 56, 57, 58, 59)
def lower_arm_rows_are_the_free_body_sum_in_body_axes(d, derived, printed):
    """lower_arm_equilibrium for any A, any seat P (off OA) and any spring direction, row by row, = the free-body
    sums assembled in xyz and carried into lower-arm components by (2); (58) also the sixth row (about y_L)."""
    a, p, t, m_L = _general_lower()
    rows = arms.lower_arm_equilibrium(a, p, t, m_L)
    force, moment = _lower_free_body_xyz(a, p, t, m_L)
    in_arm = list(m_L * force) + [(m_L * moment)[i] for i in (0, 2, 1)]
    k = _ROW[d.number]
    pairs = [(k, f"({d.number}) lower_arm_equilibrium row {k + 1}, any A, P, t_S = m_L (xyz free-body sum)")]
    if d.number == 58:
        pairs.append((5, "(58) lower_arm_equilibrium row 6 (about y_L), any A, P, t_S = m_L (xyz moment sum about O)"))
    domains = _domains(d, "x_a", "y_a", "z_a", "x_p", "y_p", "z_p", "lambda_S", "mu_S", "nu_S")
    return [e for i, check in pairs for e in
            _with_unit(compare_numeric(check, rows[i], in_arm[i], free(rows[i]) | free(in_arm[i]), domains, seed=d.number),
                       "N" if i < 3 else "N m")]


@cross_check(55, 56, 57, 58, 59)
def interface_with_the_seat_on_OA_gives_the_audited_rows(d, derived, printed):
    """lower_arm_equilibrium in xyz, with A = (m_L)^T (0, l_L, 0) (the arm along y_L) and P = (l_P / l_L) A (22),
    is the derivation the audit compares (A, P put in lower-arm components directly)."""
    m_L = frames.lower_arm_frame()
    a = m_L.T * sympy.Matrix([0, arms.l_L, 0])
    rows = arms.lower_arm_equilibrium(a, geometry.spring_seat(a=a), arms.SPRING, m_L)
    k = _ROW[d.number]
    want = d.forms["lhs"]
    return compare_numeric(f"({d.number}) lower_arm_equilibrium(A, P = (l_P / l_L) A, (19), (2)) row {k + 1} = the derived form",
                   rows[k], want, free(rows[k]) | free(want), _domains(d), seed=d.number)


def _vehicle(v):
    """A side's own xyz components in the vehicle's right-handed axes (x forward, y to the LEFT, z up): y
    outward is the vehicle's +y on the left side, -y on the right."""
    return sympy.Matrix([v[0], u * v[1], v[2]])


@cross_check(58, 59, 62)
def moment_rows_are_u_times_the_physical_moment_in_vehicle_axes(d, derived, printed):
    """Each force's moment computed physically, r × F in the vehicle's right-handed axes, with the constraint
    moments (own-coordinate components c) as the axial vector u D c there (D = diag(1, u, 1), the mirror):
    its component about the arm's own axis (x_L, z_L; z_U) is u times the row, on both sides.  So the row is the
    physical moment up to the factor u, which a balance "= 0" leaves out, as the print does."""
    if d.number in (58, 59):
        a, p, t, m_L = _general_lower()
        back = m_L.T
        loads = [(a, -back * sympy.Matrix([arms.X_L, arms.Y_L, arms.Z_L])), (p, -arms.F_S * t)]
        own = back * sympy.Matrix([0, arms.M_Ly_p, arms.M_L_p])
        rows = arms.lower_arm_equilibrium(a, p, t, m_L)
        pairs = ((3, 0, "x_L"), (4, 2, "z_L")) if d.number == 58 else ((4, 2, "z_L"), (5, 1, "y_L"))
        names = ("x_a", "y_a", "z_a", "x_p", "y_p", "z_p", "lambda_S", "mu_S", "nu_S")
    else:
        m_U = frames.upper_arm_frame()
        back = m_U.T
        b_c = back * sympy.Matrix([0, arms.l_U, 0])
        loads = [(b_c, -back * sympy.Matrix([arms.X_U, arms.Y_U, 0]))]
        own = back * sympy.Matrix([0, 0, arms.M_U])
        rows, m_L = arms.upper_arm_equilibrium(b_c, m_U), m_U
        pairs, names = ((2, 2, "z_U"),), ()
    physical = sum((_vehicle(r).cross(_vehicle(f)) for r, f in loads), sympy.zeros(3, 1)) + u * _vehicle(own)
    out = []
    for row, axis, name in pairs:
        e = _vehicle(m_L[axis, :].T)  # the own axis in vehicle axes
        about = (physical.T * e)[0]
        out += _with_unit(compare_numeric(f"({d.number}) physical moment about {name} (vehicle axes) = u × row {row + 1}",
                                  about, u * rows[row], free(about) | free(rows[row]), _domains(d, *names),
                                  seed=d.number), "N m")
    return out


@cross_check(59)
def lower_arm_moment_about_y_L_vanishes_with_the_seat_on_OA(d, derived, printed):
    """The moment about the arm's own axis y_L, which the paper leaves out: with P on OA ((22)) every force acts on
    the line OA, so the row is M'_Ly alone and M'_Ly = 0.  With the seat off OA (any P) it is not: its size is
    measured (the spring's moment about y_L that a real corner's M'_Ly takes)."""
    m_L = frames.lower_arm_frame()
    a = m_L.T * sympy.Matrix([0, arms.l_L, 0])
    on = arms.lower_arm_equilibrium(a, geometry.spring_seat(a=a), arms.SPRING, m_L)[5]
    off = arms.lower_arm_equilibrium(a, point("p"), arms.SPRING, m_L)[5]
    domains = _domains(d, "x_p", "y_p", "z_p", "lambda_S", "mu_S", "nu_S")
    return _with_unit(compare_numeric("(59) about y_L with P = (l_P / l_L) A: row 6 = M'_Ly (so M'_Ly = 0)", on, arms.M_Ly_p,
                              free(on), domains, seed=59)
                      + measure("(59) about y_L with P off OA: the forces' moment, row 6 - M'_Ly", off - arms.M_Ly_p, 0,
                                free(off), domains, seed=59), "N m")


def _upper_full():
    m_U = frames.upper_arm_frame()
    return arms.upper_arm_free_body(m_U.T * sympy.Matrix([0, arms.l_U, 0]), m_U)


@cross_check(60)
def upper_arm_carries_no_force_along_z_U(d, derived, printed):
    """The upper arm's whole balance (B = C + l_U y_U, (17)): no spring and no reaction moment about its rotation
    axis x_U, so that balance is -l_U Z_U = 0: Z_U = 0 (why (49)-(54) have no Z_U); then its z_U force balance is
    Z'_U = 0."""
    full = _upper_full()
    domains = _domains(d)
    return (_with_unit(compare("(60) upper arm about x_U through C: row = -l_U Z_U (so Z_U = 0)", full[3],
                               -arms.l_U * arms.Z_U, free(full[3]) | {arms.Z_U}, domains, seed=60), "N m")
            + _with_unit(compare("(60) upper arm along z_U, Z_U = 0: row = Z'_U (so Z'_U = 0)",
                                 full[2].xreplace({arms.Z_U: 0}), arms.Z_U_p, free(full[2]), domains, seed=60), "N"))


@cross_check(61)
def upper_arm_has_no_moment_about_its_own_axis_y_U(d, derived, printed):
    """B on the line C y_U: no force at B has a moment about y_U (any Z_U), so that row is M'_Uy alone: M'_Uy = 0."""
    full = _upper_full()
    return _with_unit(compare("(61) upper arm about y_U through C: row = M'_Uy (so M'_Uy = 0)", full[4], arms.M_Uy_p,
                              free(full[4]) | {arms.M_Uy_p}, _domains(d), seed=61), "N m")


@cross_check(60, 61, 62)
def upper_arm_rows_are_the_free_body_sum_in_body_axes(d, derived, printed):
    """upper_arm_equilibrium, for B - C = (m_U)^T (0, l_U, 0), = the free-body sums assembled in xyz about C and
    carried into upper-arm components by (3); and it is the derivation the audit compares."""
    m_U = frames.upper_arm_frame()
    back = m_U.T
    b_c = back * sympy.Matrix([0, arms.l_U, 0])
    rows = arms.upper_arm_equilibrium(b_c, m_U)
    f_b = -back * sympy.Matrix([arms.X_U, arms.Y_U, 0])
    force = f_b + back * sympy.Matrix([arms.X_U_p, arms.Y_U_p, 0])
    moment = b_c.cross(f_b) + back * sympy.Matrix([0, 0, arms.M_U])
    in_arm = [(m_U * force)[0], (m_U * force)[1], (m_U * moment)[2]]
    k = d.number - 60
    want = d.forms["lhs"]
    return _with_unit(compare(f"({d.number}) upper_arm_equilibrium row {k + 1} = m_U (xyz free-body sum about C)",
                              rows[k], in_arm[k], free(rows[k]) | free(in_arm[k]), _domains(d), seed=d.number)
                      + compare(f"({d.number}) upper_arm_equilibrium(B - C of (17), (3)) row {k + 1} = the derived form",
                                rows[k], want, free(rows[k]) | free(want), _domains(d), seed=d.number),
                      "N m" if k == 2 else "N")


@cross_check(55)
def spring_force_on_the_arm_is_minus_the_gradient_of_the_spring_energy(d, derived, printed):
    """The spring's force on the arm as lower_arm_equilibrium applies it (its F_S terms of the force rows), with
    F_S = k_S δ (66) and δ = l_S(0) - |PQ| (20), (21), is -∂(k_S δ²/2)/∂P in lower-arm components: F_S > 0 (a
    compressed spring) pushes P away from Q.  The print's +F_S (λ_S, μ_S, ν_S) is the opposite."""
    p, q = point("p"), point("q")
    m_L = frames.lower_arm_frame()
    delta = geometry.spring_deflection(l_s=geometry.spring_length())
    k_S = sym("k_S")
    on_p = m_L * -sympy.Matrix([(k_S * delta**2 / 2).diff(c) for c in p])
    rows = arms.lower_arm_equilibrium(point("a"), p, sympy.Matrix(geometry.spring_direction()), m_L)
    spring = sympy.Matrix([rows[i].diff(arms.F_S) for i in range(3)]) * k_S * delta
    return _with_unit(compare_numeric("(55)-(57) the model's spring force on the arm = -∂U/∂P (U = k_S δ²/2), lower-arm axes",
                              spring, on_p, free(spring) | free(on_p),
                              _domains(d, "x_p", "y_p", "z_p", "x_q", "y_q", "z_q", "k_S", "l_s0"), seed=55), "N")


@cross_check(58)
def a_car_at_rest_compresses_its_spring(d, derived, printed):
    """A car at rest: both arms level (φ_L = θ_oa = φ_U = θ_bc = 0; θ_L any), the spring within 30° of upright (Q
    above P), the tie rod level.  The road pushes the wheel up by N, the wheel's weight W_W acts down, so the
    upright receives N - W_W up from the spindle; the upper arm pushes only within its level x_U y_U plane (Z_U = 0,
    (60)'s check), so the lower arm pushes the upright down: Z_L = -(N - W_W) < 0.  (58), derived (corrected),
    then gives F_S = (N - W_W) l_L / (l_P ν'_S) > 0: the spring is compressed, as (66) with δ > 0 has it.  The
    print's (58) gives the opposite sign: the body would hang on a spring in tension."""
    level = {frames.phi_L: 0, frames.theta_oa: 0}
    load = {arms.Z_L: -(sym("N") - sym("W_W"))}
    domains = _domains(d, "N", "W_W")
    out = []
    for what, row, sense in (("derived (corrected)", d.forms["lhs"], 1), ("as printed", _as_printed(58)["lhs"], -1)):
        f_s = sympy.solve(row.xreplace({**level, **load}), arms.F_S)[0]
        word = "compressed: F_S > 0" if sense > 0 else "in tension: F_S < 0, against (66)"
        out += _with_unit(compare_numeric(f"(58) {what}, a car at rest, level arms: the spring is {word}",
                                          sympy.sign(f_s), sense, free(f_s), domains, seed=58), "1")
    return out


@cross_check(59, 62)
def arm_reactions_obey_the_mirror_rule(d, derived, printed):
    """The balances solved for their unknowns ((55)-(59): X'_L, Y'_L, Z'_L, F_S, M'_L; (60)-(62): X'_U, Y'_U,
    M_U) give each unknown from even quantities only, with no u: each is even (the same on the mirrored side, in
    its own frame), as the symbol table states."""
    if d.number == 59:
        rows = [derived[n].forms["lhs"] for n in range(55, 60)]
        unknowns = [arms.X_L_p, arms.Y_L_p, arms.Z_L_p, arms.F_S, arms.M_L_p]
    else:
        rows = [derived[n].forms["lhs"] for n in range(60, 63)]
        unknowns = list(arms.UPPER_UNKNOWNS)
    solved = sympy.solve(rows, unknowns, dict=True)
    if len(solved) != 1:
        raise ValueError(f"({d.number}): the arm's balances do not fix its unknowns: {solved}")
    out = []
    for s in unknowns:
        value = solved[0][s]
        parity = BY_NAME[s.name].parity
        out += _with_unit(compare(f"({d.number}) mirror rule: {s.name} solved from the balances is {parity}",
                                  mirror(value), (-1 if parity == "odd" else 1) * value, free(value),
                                  _domains(d), seed=d.number), BY_NAME[s.name].unit)
    return out
