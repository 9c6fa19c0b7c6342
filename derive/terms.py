"""The balances term by term: for each force of (37)-(39) and (49)-(54), its point of action, its moment arm (the
vector from the reference point) and its direction, and the printed factors beside the derived ones they equal.

A ``TermTable`` (a derivation's ``terms``) says how the balance is built.  Two shapes:

* ``products`` ((37)-(39)): each printed term is F {a_1 × b_1 + a_2 × b_2}, one form per force; its moment about
  the own axis i is u F (r × f)_i = u F (r_j f_k - r_k f_j), r the arm, f the force's direction (F = magnitude × f).
  Each printed product is split at its ``\\times`` into an arm factor and a direction factor, and each factor is
  matched with the derived component it equals, up to a sign or u: printed = s × derived, s one of +1, -1, u, -u.
* ``coefficients`` ((49)-(54)): the printed form is a sum of symbol × coefficient; each coefficient is cut out of
  the printed text and set beside the derived one, the direction's component (a force row) or u (r × f)_i (a
  moment row), or the couple's component (the spindle's moments).

Each match is a comparison of its own, by sampling (the factor and the derived component are small trigonometric
expressions): printed factor - s × derived at the audit's points, both sides.  The whole term is compared with the
derivation by the audit as before; the table shows where each part of it comes from.
"""
from __future__ import annotations

import random
import re
from dataclasses import dataclass

import mpmath
import sympy

from derive.compare import compare_numeric, evaluate
from derive.model.sides import reduce_side, u
from derive.paper.latex import parse
from derive.symbols import BY_NAME, sym

AXES = "xyz"


@dataclass(frozen=True)
class TermTable:
    """How a balance is built, for the audit's table: ``kind`` "products" or "coefficients" (module docstring); the
    balance is about (or along) axis ``axis`` (0, 1, 2) of the frame ``frame`` (its axes' names, e.g. "x_r y_r z_r"),
    through the reference point ``reference``, a moment balance if ``moment``; ``terms``: for "products" {form:
    (point, arm, direction)}, the form named after its force; for "coefficients" {symbol: (point, arm, direction)}
    (the arm None for a couple), the coefficients of form ``form``."""

    kind: str
    frame: str
    reference: str
    axis: int
    moment: bool
    terms: dict
    form: str = "lhs"


# --- LaTeX: depth-0 splitting of the printed text, and a compact printing of the derived --------------------

_OPEN, _CLOSE = "([{", ")]}"
_SIZED = r"\\(?:left|right|[Bb]igg?[lr]?)"


def _tokens(latex):
    """(text, depth change) of each token: a sized or plain delimiter opens (+1) or closes (-1), anything else 0."""
    for m in re.finditer(r"\\left\s*(?:\\\{|[.(\[])|\\right\s*(?:\\\}|[.)\]])|" + _SIZED + r"\s*(?:\\\{|\\\}|[()\[\]])"
                         r"|\\\{|\\\}|\\[A-Za-z]+|\\.|[()\[\]{}]|[+-]|[^\\()\[\]{}+-]+", latex):
        t = m.group(0)
        if t.startswith(r"\left"):
            yield t, 1
        elif t.startswith(r"\right"):
            yield t, -1
        elif re.match(_SIZED, t):
            yield t, 1 if t[-1] in _OPEN or t.endswith(r"\{") else -1
        elif t in ("(", "[", "{", r"\{"):
            yield t, 1
        elif t in (")", "]", "}", r"\}"):
            yield t, -1
        else:
            yield t, 0


def split_top(latex, at):
    """``latex`` cut at each depth-0 occurrence of a token for which ``at(token, text so far)`` is true; the pieces,
    the cutting tokens kept at the start of the next piece (a sign) or dropped (``\\times``)."""
    pieces, cur, depth = [], "", 0
    for t, d in _tokens(latex):
        if depth == 0 and d == 0 and at(t, cur):
            pieces.append(cur)
            cur = "" if t.strip() == r"\times" else t
            continue
        depth += d
        cur += t
    pieces.append(cur)
    return [p.strip() for p in pieces]


def inner_group(latex):
    """(what stands before the first depth-0 group, the group's inside): ``N \\left\\{ ... \\right\\}`` ->
    ("N", "...")."""
    depth, start, head = 0, None, ""
    pos = 0
    for t, d in _tokens(latex):
        if d > 0 and depth == 0 and start is None:
            head, start = latex[:pos], pos + len(t)
        depth += d
        pos += len(t)
        if d < 0 and depth == 0 and start is not None:
            return head.strip(), latex[start:pos - len(t)]
    raise ValueError(f"no closed group in {latex[:60]!r}")


def compact(latex: str) -> str:
    """SymPy's LaTeX with a function of one symbol written as the paper writes it: \\sin{\\left(\\alpha \\right)}
    -> \\sin \\alpha, \\cos^{2}{\\left(\\varepsilon \\right)} -> \\cos^{2} \\varepsilon."""
    arg = r"(\\?[A-Za-z]+(?:_\{[^{}]*\}|_[A-Za-z0-9])?)"
    return re.sub(r"\\(sin|cos|tan)(\^\{\d+\})?\{\\left\(" + arg + r" \\right\)\}", r"\\\1\2 \3", latex)


# --- the relation of a printed factor to a derived component ------------------------------------------------

_RELATIONS = {(1, 1): 1, (-1, -1): -1, (1, -1): u, (-1, 1): -u}
_TOL = mpmath.mpf(10) ** -20


def relation(printed, derived, variables, domains, seed):
    """s in (+1, -1, u, -u) with printed = s × derived at a sampled point of each side, or None."""
    rng = random.Random(seed)
    point = {v: rng.uniform(domains[v].lo, domains[v].hi) if v in domains else rng.uniform(-1.2, 1.2)
             for v in sorted(variables, key=lambda s: s.name)}
    ratios = []
    for side in (1, -1):
        p, d = evaluate(printed, point, side)[0][0], evaluate(derived, point, side)[0][0]
        if abs(d) < _TOL:
            return None
        r = p / d
        ratios.append(1 if abs(r - 1) < _TOL else -1 if abs(r + 1) < _TOL else None)
    return _RELATIONS.get(tuple(ratios))


def _bare(latex):
    """The text without alignment marks and spacing, stripped: what ends or begins a piece."""
    return re.sub(r"&|\\quad|\\qquad", " ", latex).strip()


def _free(*exprs):
    return set().union(*(sympy.sympify(e).free_symbols for e in exprs)) - {u}


def _factor_check(label, printed, s, derived, domains, seed):
    """The comparison printed factor = s × derived component (sampling: small expressions, a match expected)."""
    ev = compare_numeric(label, printed, s * derived, _free(printed, derived), domains, seed=seed)
    return {"result": "pass" if all(e["result"] == "pass" for e in ev) else "fail",
            "max_abs_diff": max((e["max_abs_diff"] for e in ev), key=float), "points": ev[0]["points"],
            "digits": ev[0]["digits"], "sides": [e["u"] for e in ev], "domain": ev[0]["domain"]}


_MAGNITUDE = {"N": "N", "C": "C_force", "R": "R_force", "S_C": "S_C"}  # a road force's symbol, by its form
_LENGTHS = tuple(sym(n) for n in ("d_2", "d_3", "d_star", "l_J", "l_K", "l_B", "l_G", "l_GH"))


def _latex(expr, latex_of):
    """A derived component as the table shows it: expanded with u² = 1, gathered by the lengths it has (the arms'
    d'', l_K, ...), functions of one symbol in the paper's spelling."""
    e = reduce_side(sympy.expand(expr))
    return compact(latex_of(sympy.collect(e, [x for x in _LENGTHS if x in e.free_symbols])))


def _printed(latex):
    """A printed factor's text without the display's alignment marks and line breaks."""
    return " ".join(re.sub(r"&|\\quad|\\qquad", " ", latex).split())


def _relation_latex(s, name):
    return {1: name, -1: "-" + name, u: "u\\," + name, -u: "-u\\," + name}.get(s, "?")


# --- the tables ---------------------------------------------------------------------------------------------

def _vector(v, names, latex_of):
    return [{"name": n, "latex": _latex(x, latex_of)} for n, x in zip(names, v)]


def products_table(number, table, latex_forms, names, domains, latex_of):
    """(37)-(39): each force's printed term split into products and factors, each factor matched."""
    i = table.axis
    j, k = (i + 1) % 3, (i + 2) % 3
    rows = []
    for form, (point, arm, direction) in table.terms.items():
        force_latex, inside = inner_group(latex_forms[form])
        force_latex = force_latex.replace("&", "").strip()
        products = split_top(inside, lambda t, cur: t in ("+", "-") and r"\times" in cur
                             and _bare(cur)[-1:] in ")]}")  # a sign after a complete product begins the next
        # the derived moment's two terms: u r_j f_k and -u r_k f_j
        candidates = ((AXES[j], AXES[k], 1), (AXES[k], AXES[j], -1))
        out = []
        for n, text in enumerate(products, 1):
            factors = split_top(text, lambda t, cur: t.strip() == r"\times")
            if len(factors) != 2:
                raise ValueError(f"({number}) {form}: product {n} is not arm × direction: {text[:80]!r}")
            a_tex, b_tex = factors
            a, b = parse(a_tex, names), parse(b_tex, names)
            found = None
            for ra, fb, sign in candidates:
                sa = relation(a, arm[AXES.index(ra)], _free(a, arm[AXES.index(ra)]), domains, f"{number}|{form}|{n}|a")
                sb = relation(b, direction[AXES.index(fb)], _free(b, direction[AXES.index(fb)]), domains,
                              f"{number}|{form}|{n}|b")
                if sa is not None and sb is not None:
                    found = (ra, fb, sign, sa, sb)
                    break
            if found is None:  # the factors are no arm and direction components: shown, and the table's check fails
                out.append({"n": n, "arm_printed": _printed(a_tex), "arm_relation": "?",
                            "direction_printed": _printed(b_tex), "direction_relation": "?", "printed_product": "?",
                            "derived_product": "?", "sign_agrees": False,
                            "checks": [{"result": "fail", "max_abs_diff": "inf", "points": 0, "digits": 0, "sides": [],
                                        "why": "no arm and direction component matches these factors"}]})
                continue
            ra, fb, sign, sa, sb = found
            arm_c, dir_c = arm[AXES.index(ra)], direction[AXES.index(fb)]
            check_a = _factor_check(f"({number}) {form} product {n}: printed arm factor = s r_{ra}", a, sa, arm_c,
                                    domains, f"{number}|{form}|{n}|arm")
            check_b = _factor_check(f"({number}) {form} product {n}: printed direction factor = s f_{fb}", b, sb, dir_c,
                                    domains, f"{number}|{form}|{n}|dir")
            # the printed term is F {a_1 b_1 + a_2 b_2}, the derived u F (r_j f_k - r_k f_j): a b = u (±) r f
            printed_sign = reduce_side(sympy.expand(sa * sb))
            out.append({"n": n, "arm_printed": _printed(a_tex), "arm_relation": _relation_latex(sa, f"r_{ra}"),
                        "direction_printed": _printed(b_tex), "direction_relation": _relation_latex(sb, f"f_{fb}"),
                        "printed_product": _relation_latex(printed_sign, f"r_{ra} f_{fb}"),
                        "derived_product": _relation_latex(u * sign, f"r_{ra} f_{fb}"),
                        "sign_agrees": reduce_side(sympy.expand(printed_sign - u * sign)) == 0,
                        "checks": [check_a, check_b]})
        # the force's moment with the wheel upright and running straight (every angle 0): the sign to check physically
        zero = {a: 0 for a in _free(arm, direction) if BY_NAME.get(a.name) and BY_NAME[a.name].unit == "rad"}
        upright = reduce_side(sympy.expand((u * sym(_MAGNITUDE[form]) * (arm[j] * direction[k] - arm[k] * direction[j]))
                                           .xreplace(zero)))
        rows.append({"form": form, "force_latex": force_latex, "point": point, "upright": _latex(upright, latex_of),
                     "arm": _vector(arm, [f"r_{c}" for c in AXES], latex_of),
                     "direction": _vector(direction, [f"f_{c}" for c in AXES], latex_of), "products": out})
    return {"kind": "products", "frame": table.frame, "reference": table.reference, "axis": AXES[i],
            "moment_latex": f"u\\,F\\,(r_{AXES[j]} f_{AXES[k]} - r_{AXES[k]} f_{AXES[j]})", "rows": rows}


def coefficients_table(number, table, latex_forms, names, parsed, domains, latex_of):
    """(49)-(54): the printed form cut into symbol × coefficient terms, each coefficient set beside the derived."""
    i = table.axis
    j, k = (i + 1) % 3, (i + 2) % 3
    spelled = {BY_NAME[s.name].latex: s for s in table.terms}
    text = latex_forms[table.form]
    terms = split_top(text, lambda t, cur: t in ("+", "-") and _bare(cur) != "")
    cut = {}
    for term in terms:
        body = term.replace("&", " ").replace(r"\quad", " ").strip()
        m = re.match(r"([+-]?)\s*(" + "|".join(re.escape(x) for x in sorted(spelled, key=len, reverse=True)) + r")(?![A-Za-z_'{])\s*(.*)$",
                     body, flags=re.S)
        if m is None:
            raise ValueError(f"({number}): a printed term with no force or moment of the table: {body[:60]!r}")
        sign, symbol, rest = m.groups()
        cut[spelled[symbol]] = (sign + " " + rest).strip() if rest.strip() else sign + " 1"
    # the terms make up the printed form, no more, no less
    printed = parsed[table.form]
    total = sum((parse(c, names) * s for s, c in cut.items()), sympy.S.Zero)
    if sympy.expand(total - printed) != 0:
        raise ValueError(f"({number}): the printed terms do not add up to the printed form")
    rows = []
    for s, (point, arm, direction) in table.terms.items():
        if arm is None:  # a couple: its component along the axis in a moment row, nothing in a force row
            derived, how = (direction[i], f"f_{AXES[i]}") if table.moment else (sympy.S.Zero, "0")
        elif table.moment:
            derived, how = u * (arm[j] * direction[k] - arm[k] * direction[j]), f"u\\,(r_{AXES[j]} f_{AXES[k]} - r_{AXES[k]} f_{AXES[j]})"
        else:
            derived, how = direction[i], f"f_{AXES[i]}"
        row = {"symbol": BY_NAME[s.name].latex, "point": point, "how": how,
               "arm": _vector(arm, [f"r_{c}" for c in AXES], latex_of) if arm is not None and table.moment else [],
               "direction": _vector(direction, [f"f_{c}" for c in AXES], latex_of)}
        if s not in cut:  # not printed: the derived coefficient must vanish
            row.update(printed="", relation="", derived_latex=_latex(derived, latex_of),
                       check=_factor_check(f"({number}) {s.name} is not printed: its derived coefficient = 0",
                                           sympy.S.Zero, 1, derived, domains, f"{number}|{s.name}|coef"))
        else:
            p = parse(cut[s], names)
            sgn = relation(p, derived, _free(p, derived), domains, seed=f"{number}|{s.name}")
            row.update(printed=_printed(cut[s]), relation=_relation_latex(sgn, "c") if sgn is not None else "?",
                       derived_latex=_latex(derived, latex_of),
                       check=_factor_check(f"({number}) coefficient of {s.name}: printed = derived", p, 1, derived,
                                           domains, f"{number}|{s.name}|coef"))
        rows.append(row)
    return {"kind": "coefficients", "frame": table.frame, "reference": table.reference, "axis": AXES[i],
            "moment": table.moment, "rows": rows}


def term_table(number, table, latex_forms, names, parsed, domains, latex_of):
    """The table of ``TermTable`` ``table`` for equation ``number`` (its printed forms' LaTeX and parse), and one
    evidence record that sums up its factor comparisons (each printed factor = s × its derived component)."""
    if table.kind == "products":
        out = products_table(number, table, latex_forms, names, domains, latex_of)
        checks = [c for r in out["rows"] for p in r["products"] for c in p["checks"]]
        signs = all(p["sign_agrees"] for r in out["rows"] for p in r["products"])
    else:
        out = coefficients_table(number, table, latex_forms, names, parsed, domains, latex_of)
        checks, signs = [r["check"] for r in out["rows"]], True
    ok = signs and all(c["result"] == "pass" for c in checks)
    if table.kind == "products":
        claim = (f"each of the {len(checks)} printed arm and direction factors = ±1 or ±u times the derived component "
                 "it stands for, and each product's sign the derived moment's")
    else:
        claim = (f"each of the {len(checks)} printed coefficients = the derived one (0 for a force or moment the row "
                 "does not print)")
    evidence = {"check": f"({number}) term by term: {claim}", "u": None, "method": "numeric",
                "points": min(c["points"] for c in checks), "digits": min(c["digits"] for c in checks),
                "max_abs_diff": max((c["max_abs_diff"] for c in checks), key=float), "unit": "",
                "domain": dict(sorted({k: v for c in checks for k, v in c.get("domain", {}).items()}.items())),
                "result": "pass" if ok else "fail"}
    for c in checks:  # one domain for the table: the summary's
        c.pop("domain", None)
    out["forms"] = list(table.terms) if table.kind == "products" else [table.form]  # the forms the table shows whole
    return out, evidence


__all__ = ["TermTable", "term_table", "compact", "split_top", "inner_group", "relation", "sym"]
