"""Cross-checks: properties the equations must have among themselves.

Each returns evidence records in the format of :mod:`derive.compare`, keyed
by equation number; the audit attaches them to the equation and the tests
assert they pass.
"""
from __future__ import annotations

import sympy

from derive.compare import Domain, compare
from derive.model import frames, geometry
from derive.model.sides import u
from derive.symbols import BY_NAME, SYMBOLS, sym

MATRIX_EQUATIONS = (1, 2, 3, 4, 6, 7)


def odd_symbols():
    """Symbols whose value flips sign on the mirrored side (symbol table parity)."""
    return {sym(s.name) for s in SYMBOLS if s.parity == "odd"}


def mirror(expr):
    """The same quantity for the mirror-image state: odd quantities negated and u -> -u."""
    swap = {s: -s for s in odd_symbols() & sympy.sympify(expr).free_symbols}
    swap[u] = -u
    return expr.xreplace(swap)


def frame_checks(number, m):
    free = m.free_symbols - {u}
    ev = []
    ev += compare(f"({number}) rows orthonormal: M M^T = I", m * m.T, sympy.eye(3), free, seed=number)
    ev += compare(f"({number}) inverse = transpose: M^T M = I", m.T * m, sympy.eye(3), free, seed=number)
    ev += compare(f"({number}) det M = +1", m.det(), 1, free, seed=number)
    ev += compare(f"({number}) mirror rule: M(mirrored state, -u) = M(state, u)", mirror(m), m, free, seed=number)
    return ev


def cross_checks(derived, printed):
    """All cross-checks, as {equation number: [evidence, ...]}."""
    out = {n: [] for n in derived}
    for n in MATRIX_EQUATIONS:
        out[n] += frame_checks(n, derived[n].forms["expanded"])
        if "expanded" in printed.get(n, {}):
            out[n] += compare(f"({n}) mirror rule holds for the printed matrix",
                              mirror(printed[n]["expanded"]), printed[n]["expanded"],
                              printed[n]["expanded"].free_symbols - {u}, seed=n)
    # (5) from the geometry of Fig. 4: the solved θ_K gives back γ and λ.
    tk = frames.kingpin_theta_K()
    dom = {frames.gamma: Domain(-1.2, 1.2), frames.lam: Domain(-1.2, 1.2)}
    out[5] += compare("(5) caster of the kingpin axis (Fig. 4, side view) = γ",
                      frames.caster_of(tk, frames.lam), frames.gamma, {frames.gamma, frames.lam}, dom, seed=5)
    out[5] += compare("(5) front-view inclination of the kingpin axis = λ",
                      frames.kpi_of(tk, frames.lam), frames.lam, {frames.gamma, frames.lam}, dom, seed=5)
    # Scalars: even or odd under the mirror, as the symbol table says.
    for n, d in derived.items():
        if not d.quantity:
            continue
        name, f = d.quantity, d.forms["value"]
        sign = -1 if BY_NAME[name].parity == "odd" else 1
        out[n] += compare(f"({n}) mirror rule: {name} is {BY_NAME[name].parity}", mirror(f), sign * f,
                          f.free_symbols - {u}, derived[n].domains, seed=n)
    # (8) and (9) against the entries of the printed (7).
    if 7 in printed:
        m = printed[7]["expanded"]
        dom = derived[8].domains
        out[8] += compare("(8) printed = atan of (7)'s entries: tan α_R = -u m21 / m22", printed[8]["value"],
                          sympy.atan(-u * m[1, 0] / m[1, 1]), m.free_symbols - {u}, dom, seed=8)
        out[9] += compare("(9) printed = asin of (7)'s entry: sin σ_R = -m23", printed[9]["value"],
                          sympy.asin(-m[1, 2]), m.free_symbols - {u}, dom, seed=9)
    # (10): a unit vector at ε from the kingpin's downward direction, whatever α_K.
    sK = sympy.Matrix([derived[10].forms[k] for k in ("lambda", "mu", "nu")])
    free10 = sK.free_symbols - {u}
    out[10] += compare("(10) the spindle is a unit vector", (sK.T * sK)[0], 1, free10, seed=10)
    out[10] += compare("(10) its angle to -z_K is ε: -ν = cos ε", -sK[2], sympy.cos(geometry.eps), free10, seed=10)
    out[10] += compare("(10) mirror rule: the spindle's own-frame components are even", mirror(sK), sK, free10, seed=10)
    # (11) against (10) with (4) and (6): the spindle that α_K gives is perpendicular to the wheel's heading.
    ak = derived[11].forms["value"]
    spindle = frames.kingpin_frame().T * geometry.spindle_direction_kingpin().xreplace({geometry.alpha_K: ak})
    heading = frames.wheel_frame()[0, :]
    out[11] += compare("(11) with (10), (6): the spindle is perpendicular to the heading x_r of (4)",
                       (heading * spindle)[0], 0, (heading * spindle)[0].free_symbols - {u},
                       derived[11].domains, seed=11)
    # (16), (17) against (2), (3): a tip placed at (0, l, 0) in the arm frame gives back the frame's angle.
    for n, rot, names, tip_offset in ((16, frames.LOWER_ARM, ("x_a", "y_a", "z_a"), None),
                                      (17, frames.UPPER_ARM, ("x_b", "y_b", "z_b"), ("x_c", "y_c", "z_c"))):
        length = sym("l_L" if n == 16 else "l_U")
        tip = frames.compose(rot).T * sympy.Matrix([0, length, 0])
        subs = {sym(nm): tip[k] + (sym(tip_offset[k]) if tip_offset else 0) for k, nm in enumerate(names)}
        got = derived[n].forms["value"].xreplace(subs)
        third = rot[2].angle
        dom = {third: Domain(-0.5, 0.5)} | dict(derived[n].domains)
        out[n] += compare(f"({n}) with ({n - 14}): the tip of an arm at angle {third} gives back {third}", got, third,
                          got.free_symbols - {u}, dom, seed=n)
    # (13)-(15) against (12): the contact speed times cos θ_W and sin θ_W gives back the velocity.

    vx, vy = geometry.contact_velocity(True)
    tw = derived[12].forms["value"]
    vf = derived[14].forms["value"].xreplace({geometry.theta_W: tw})
    dom = derived[12].domains
    out[14] += compare("(14) with (12)'s θ_W: V_F = |velocity of the contact centre|", vf,
                       sympy.sqrt(vx**2 + vy**2), (vx**2 + vy**2).free_symbols - {u}, dom, seed=14)
    out[13] += compare("(13) with (14), (15): at β_F = 0 the wheel rolls at V_F / r_e",
                       derived[13].forms["relation"][geometry.omega].xreplace({geometry.beta_F: 0}),
                       geometry.V_F / geometry.r_e, {geometry.V_F, geometry.r_e}, dom, seed=13)
    # (18)-(22) as unit vectors and lengths.
    h, i, p, q, a = (geometry.point(n) for n in "hipqa")
    for n, (start, end), what in ((18, (h, i), "HI"), (19, (p, q), "PQ")):
        d = sympy.Matrix([derived[n].forms[k] for k in ("lambda", "mu", "nu")])
        free = d.free_symbols
        out[n] += compare(f"({n}) the direction cosines of {what} are a unit vector", (d.T * d)[0], 1, free,
                          derived[n].domains, seed=n)
        out[n] += compare(f"({n}) reversed ends give the opposite direction",
                          geometry.direction(end, start), -d, free, derived[n].domains, seed=n)
        out[n] += compare(f"({n}) mirror rule: the own-frame direction cosines are even", mirror(d), d, free,
                          derived[n].domains, seed=n)
    ls = derived[20].forms["value"]
    d19 = sympy.Matrix([derived[19].forms[k] for k in ("lambda", "mu", "nu")])
    out[20] += compare("(20) with (19): Q = P + l_S (λ_S, μ_S, ν_S)", p + ls * d19, q, ls.free_symbols,
                       derived[20].domains, seed=20)
    out[20] += compare("(20) l_S does not depend on which end is first", geometry.distance(q, p), ls,
                       ls.free_symbols, derived[20].domains, seed=20)
    dl = derived[21].forms["value"]
    out[21] += compare("(21) with (20): δ = 0 at the free length", dl.xreplace({geometry.l_s: geometry.l_s0}), 0,
                       {geometry.l_s0}, derived[21].domains, seed=21)
    out[21] += compare("(21) shortening the spring by 1 mm deflects it by 1 mm",
                       dl.xreplace({geometry.l_s: geometry.l_s - sympy.Rational(1, 1000)}) - dl, sympy.Rational(1, 1000),
                       dl.free_symbols, derived[21].domains, seed=21)
    seat = sympy.Matrix([derived[22].forms["relation_x"][s] for s in p])
    out[22] += compare("(22) |OP| = l_P", geometry.distance(sympy.zeros(3, 1), seat), sym("l_P"),
                       seat.free_symbols, derived[22].domains, seed=22)
    out[22] += compare("(22) P is on the line OA: OP × OA = 0", seat.cross(a), sympy.zeros(3, 1), seat.free_symbols,
                       derived[22].domains, seed=22)
    out[22] += compare("(22) at l_P = |OA| the seat is the ball joint A", seat.xreplace(
        {sym("l_P"): geometry.distance(sympy.zeros(3, 1), a)}), a, seat.free_symbols, derived[22].domains, seed=22)
    arm = frames.compose(frames.LOWER_ARM).T * sympy.Matrix([0, sym("l_L"), 0])
    kernel_seat = geometry.spring_seat().xreplace(dict(zip(a, arm)))
    out[22] += compare("(22) with (2): on an arm of length l_L along y_L, the seat is at l_P along y_L",
                       frames.lower_arm_frame() * kernel_seat, sympy.Matrix([0, sym("l_P"), 0]),
                       kernel_seat.free_symbols, {**derived[16].domains, **derived[22].domains}, seed=22)
    # (7) against the product of the printed (4) and the transpose of the printed (1).
    if 7 in printed and 4 in printed and 1 in printed:
        prod = printed[4]["expanded"] * printed[1]["expanded"].T
        out[7] += compare("(7) printed = printed (4) times transpose of printed (1)", printed[7]["expanded"],
                          prod, prod.free_symbols - {u}, seed=7)
    return out
