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


def mp_function(variables, expr):
    """``expr`` as a function of ``variables`` for mpmath, each sine and cosine of the expression computed
    once per call: the printed forms repeat sin α, cos σ, ... hundreds of times, and at 30 digits a
    sine costs far more than a product.  The variables and the sines and cosines are renamed to plain
    identifiers in one pass before lambdify sees them: given a Dummy, or a name that is not an identifier,
    lambdify renames every argument itself, one pass over the whole expression each (most of the
    audit's time on the long printed forms)."""
    trig = sorted({a for a in expr.atoms(sympy.sin, sympy.cos) if not a.args[0].atoms(sympy.sin, sympy.cos)},
                  key=sympy.default_sort_key)
    args = [sympy.Symbol(f"_fw_a{k}") for k in range(len(variables))]
    names = [sympy.Symbol(f"_fw_t{k}") for k in range(len(trig))]
    rename = dict(zip(variables, args))
    body = sympy.lambdify(args + names, expr.xreplace(dict(zip(trig, names)) | rename), modules="mpmath",
                          dummify=False)
    if not trig:
        return body
    angles = sympy.lambdify(args, [t.xreplace(rename) for t in trig], modules="mpmath", dummify=False)
    return lambda *values: body(*values, *angles(*values))


def evaluate(expr, point, side):
    """``expr`` (expression or matrix) at ``point`` for the side u = ``side``, at DIGITS digits."""
    m = _as_matrix(expr).subs(u, side).applyfunc(reduce_side)
    variables = sorted(point, key=lambda s: s.name)
    with mpmath.workdps(DIGITS):
        vals = mp_function(variables, m)(*[mpmath.mpf(point[v]) for v in variables])
        return [[mpmath.mpf(x) for x in row] for row in vals.tolist()]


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
                m = max(abs(x) for x in vals)
                if not mpmath.isfinite(m):
                    m = mpmath.inf  # NaN or infinity: a failure, never skipped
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
    """The size of a - b over the domain (for an approximation the paper makes on purpose): the
    same sampling as compare(), recorded as 'measured' rather than judged."""
    evidence = compare_numeric(check, a, b, variables, domains, seed, sides)
    for e in evidence:
        e["result"] = "measured"
        e.pop("counterexample", None)
        e["method"] = "numeric"
    return evidence


def passed(evidence) -> bool:
    return bool(evidence) and all(e["result"] in ("pass", "measured") for e in evidence)
