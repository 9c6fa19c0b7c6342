"""Printed vs derived: a symbolic zero test where cheap, and always 30-digit sampling.

Evidence records are plain dicts so they go straight into ``audit.json``;
each says where it sampled (``domain``: variable -> [lo, hi], the caller's
domains, ``ANGLE`` for the others) and the unit of the compared difference
(``unit``, from the symbol table).  Sampling is deterministic (a seeded
``random.Random``), so the report is byte-identical between runs.
"""
from __future__ import annotations

import random
from dataclasses import dataclass

import mpmath
import sympy

from derive.model.sides import SIDES, reduce_side, u
from derive.symbols import ANY_ANGLE, BY_NAME
from derive.units import unit_of_text

DIGITS = 30
POINTS = 200
TOLERANCE = mpmath.mpf(10) ** -25
SYMBOLIC_OPS_LIMIT = 24  # larger non-polynomial differences go straight to sampling (simplify is slow)


@dataclass(frozen=True)
class Domain:
    """Where a variable is sampled: a closed interval (radians or metres)."""

    lo: float
    hi: float


ANGLE = Domain(*ANY_ANGLE)  # an angle with no stated domain: the range of an angle at any size


def _as_matrix(e):
    return e if isinstance(e, sympy.MatrixBase) else sympy.Matrix([[e]])


def _symbolic_zero(diff) -> bool:
    """Exact zero test, cheap: expand; a polynomial in sin/cos of symbols is reduced
    modulo sin^2 + cos^2 = 1 (those relations, one per angle, are a Groebner basis);
    anything else is simplified only when it is small."""
    d = sympy.expand(diff)
    if d == 0:
        return True
    funcs = d.atoms(sympy.Function)
    if all(isinstance(f, (sympy.sin, sympy.cos)) and f.args[0].is_Symbol for f in funcs):
        angles = sorted({f.args[0] for f in funcs}, key=lambda x: x.name)
        cs = {a: (sympy.Dummy(f"c_{a.name}"), sympy.Dummy(f"s_{a.name}")) for a in angles}
        p = d.xreplace({sympy.cos(a): c for a, (c, _) in cs.items()} | {sympy.sin(a): s for a, (_, s) in cs.items()})
        gens = [c for c, _ in cs.values()] + [s for _, s in cs.values()]
        others = sorted(p.free_symbols - set(gens), key=lambda x: x.name)
        if gens and p.is_polynomial(*gens, *others):
            _, r = sympy.reduced(p, [c**2 + s**2 - 1 for c, s in cs.values()], *gens, *others)
            return sympy.expand(r) == 0
    if sympy.count_ops(d) <= SYMBOLIC_OPS_LIMIT:
        return sympy.simplify(d) == 0
    return False


def domain_of(v, domains) -> Domain:
    """Where ``v`` is sampled: as the caller states; else an angle over ANGLE (the checks that state no
    domain are identities of rotations, true at any angle); else the symbol table's physical domain.
    A quantity with none of these is refused, never sampled as if it were an angle."""
    if v in domains:
        return domains[v]
    entry = BY_NAME.get(v.name)
    if entry is None or entry.unit == "rad":
        return ANGLE
    if entry.domain is None:
        raise ValueError(f"{v.name} [{entry.unit}] has no sampling domain: state one, or give it a physical "
                         "domain in derive.symbols.DOMAINS")
    return Domain(*entry.domain)


def _points(variables, domains, count, seed):
    rng = random.Random(seed)
    bounds = [(v, domain_of(v, domains)) for v in variables]
    return [{v: rng.uniform(d.lo, d.hi) for v, d in bounds} for _ in range(count)]


def domain_record(variables, domains) -> dict[str, list[float]]:
    """The interval each variable was sampled on, by name, as recorded in the evidence."""
    return {v.name: [domain_of(v, domains).lo, domain_of(v, domains).hi] for v in sorted(variables, key=lambda s: s.name)}


TYPICAL = 0.7  # the typical point of a domain: 70% of the way from lo to hi (off the symmetric zero)


def typical_point(variables, domains) -> dict:
    return {v: domain_of(v, domains).lo + TYPICAL * (domain_of(v, domains).hi - domain_of(v, domains).lo)
            for v in sorted(variables, key=lambda s: s.name)}


# The functions a compared expression may contain, by SymPy class, and mpmath's for them (lambdify's choices, but
# fabs for Abs, the same values); anything else is refused by name (TypeError), never evaluated as something else.
_MP_FUNCTIONS = {sympy.sin: "sin", sympy.cos: "cos", sympy.tan: "tan", sympy.sec: "sec", sympy.csc: "csc",
                 sympy.cot: "cot", sympy.asin: "asin", sympy.acos: "acos", sympy.atan: "atan", sympy.atan2: "atan2",
                 sympy.exp: "exp", sympy.log: "log", sympy.Abs: "fabs", sympy.sign: "sign"}
_MP_CONSTANTS = {sympy.pi: "+mpmath.pi", sympy.E: "+mpmath.e", sympy.I: "mpmath.mpc(0, 1)", sympy.nan: "mpmath.nan",
                 sympy.oo: "mpmath.inf", -sympy.oo: "-mpmath.inf", sympy.zoo: "mpmath.nan"}
_MP_NAMESPACE = {name: getattr(mpmath, name) for name in _MP_FUNCTIONS.values()} | {
    "mpf": mpmath.mpf, "sqrt": mpmath.sqrt, "mpmath": mpmath}


def mp_function(variables, expr):
    """``expr`` (an expression or a matrix) as a function of ``variables`` for mpmath: it returns the entries
    as rows (lists) of mpf at the working precision of the call.

    Each distinct subexpression is computed once per call, in one line of the function's Python code: the
    printed forms and their differences repeat sin α cos σ, whole products and sums, hundreds of times, and
    an expression is a tree that shares them.  Written by one walk over the distinct subexpressions rather
    than by lambdify, which prints the whole tree (shared parts once per occurrence) and then evaluates it
    as printed: at 30 digits each operation is a Python-level mpmath call, so the evaluation's cost is the
    number of operations.  Sums and products are taken in SymPy's order of their arguments."""
    args = {v: f"a{k}" for k, v in enumerate(variables)}
    lines, names = [], {}

    def name_of(e):
        known = names.get(e)
        if known is not None:
            return known
        if e in args:
            return args[e]
        if e.is_Integer:  # exact with an mpf; a line never divides by a bare int (mpf(1) / ..., below)
            return f"({int(e)})"
        if e.is_Rational:
            code = f"mpf({e.p}) / {e.q}"
        elif e.is_Float:
            code = f"mpf({tuple(map(int, e._mpf_))!r})"  # (plain ints: under gmpy the mantissa is an mpz)
        elif e in _MP_CONSTANTS:
            code = _MP_CONSTANTS[e]
        elif e.is_Symbol:
            raise ValueError(f"{e} is in the expression but not among the variables {list(variables)}")
        elif e.is_Add or e.is_Mul:
            op = " + " if e.is_Add else " * "
            code = op.join(name_of(a) for a in e.args)
        elif e.is_Pow:
            base, x = name_of(e.base), e.exp
            if x == sympy.S.Half:
                code = f"sqrt({base})"
            elif x == -sympy.S.Half:
                code = f"mpf(1) / sqrt({base})"
            elif x.is_Integer and x < 0:
                code = f"mpf(1) / {base}" if x == -1 else f"mpf(1) / {base} ** {int(-x)}"
            else:
                code = f"{base} ** {name_of(x)}"
        elif type(e) in _MP_FUNCTIONS:
            code = f"{_MP_FUNCTIONS[type(e)]}({', '.join(name_of(a) for a in e.args)})"
        else:
            raise TypeError(f"no 30-digit evaluation of {type(e).__name__} (in {sympy.sstr(e)[:80]})")
        name = names[e] = f"t{len(names)}"
        lines.append(f"    {name} = {code}")
        return name

    rows = [[name_of(x) for x in row] for row in _as_matrix(expr).tolist()]
    body = "\n".join(lines) or "    pass"
    source = (f"def _f({', '.join(args.values())}):\n{body}\n"
              f"    return [{', '.join('[' + ', '.join(r) + ']' for r in rows)}]\n")
    namespace = dict(_MP_NAMESPACE)
    exec(compile(source, "<derive.compare.mp_function>", "exec"), namespace)
    return namespace["_f"]


def evaluate(expr, point, side):
    """``expr`` (expression or matrix) at ``point`` for the side u = ``side``, at DIGITS digits."""
    m = _as_matrix(expr).subs(u, side).applyfunc(reduce_side)
    variables = sorted(point, key=lambda s: s.name)
    with mpmath.workdps(DIGITS):
        vals = mp_function(variables, m)(*[mpmath.mpf(point[v]) for v in variables])
        return [[mpmath.mpf(x) for x in row] for row in vals]


def _fmt(x) -> str:
    return mpmath.nstr(x, 3) if x != 0 else "0"


def compare(check, a, b, variables, domains=None, seed=0, sides=SIDES):
    """Evidence that expressions (or matrices) ``a`` and ``b`` agree, for each side."""
    return _compare(check, a, b, variables, domains, seed, sides, symbolic=True)


def compare_numeric(check, a, b, variables, domains=None, seed=0, sides=SIDES):
    """compare() by sampling only, for a comparison that is meant to fail (an alternative reading
    of OCR damage): where the sampled difference is not zero, no symbolic test could make it so."""
    return _compare(check, a, b, variables, domains, seed, sides, symbolic=False)


def _compare(check, a, b, variables, domains, seed, sides, symbolic):
    domains = domains or {}
    a, b = _as_matrix(a), _as_matrix(b)
    if a.shape != b.shape:
        return [{"check": check, "u": None, "method": "shape", "result": "fail",
                 "detail": f"shapes differ: {a.shape} vs {b.shape}"}]
    variables = sorted(variables, key=lambda s: s.name)
    unit, domain = unit_of_text(a, b), domain_record(variables, domains)
    evidence = []
    for side in sides:
        diff = (a - b).subs(u, side).applyfunc(reduce_side)
        sym_ok = symbolic and all(_symbolic_zero(e) for e in diff)
        f = mp_function(variables, diff)
        worst, where = mpmath.mpf(0), None
        with mpmath.workdps(DIGITS):
            for k, p in enumerate(_points(variables, domains, POINTS, hash_seed(seed, side, check))):
                vals = f(*[mpmath.mpf(p[v]) for v in variables])
                sizes = [abs(x) for row in vals for x in row]
                # NaN or infinity in any entry: a failure, never skipped (max() passes over a NaN after the first)
                m = mpmath.inf if not all(mpmath.isfinite(x) for x in sizes) else max(sizes)
                if m > worst or where is None:
                    worst, where = m, p
        ok = worst <= TOLERANCE
        ev = {
            "check": check,
            "u": side,
            "method": ("symbolic+numeric" if sym_ok else "numeric"),
            "symbolic_zero": sym_ok,
            "points": POINTS,
            "digits": DIGITS,
            "max_abs_diff": _fmt(worst),
            "unit": unit,
            "domain": domain,
            "result": "pass" if ok else "fail",
        }
        if not ok:
            ev["counterexample"] = {v.name: repr(where[v]) for v in variables}
        evidence.append(ev)
    return evidence


def hash_seed(seed, side, check) -> int:
    """A seed that depends on its parts but not on PYTHONHASHSEED."""
    text = f"{seed}|{side}|{check}"
    h = 0
    for ch in text:
        h = (h * 131 + ord(ch)) % (2**61 - 1)
    return h


def measure(check, a, b, variables, domains=None, seed=0, sides=SIDES):
    """The size of a - b over the domain (for an approximation in a printed form): the
    same sampling as compare(), recorded as 'measured' rather than judged."""
    evidence = compare_numeric(check, a, b, variables, domains, seed, sides)
    for e in evidence:
        e["result"] = "measured"
        e.pop("counterexample", None)
        e["method"] = "numeric"
    return evidence


def passed(evidence) -> bool:
    return bool(evidence) and all(e["result"] in ("pass", "measured") for e in evidence)
