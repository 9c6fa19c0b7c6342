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

from derive.compare import DIGITS, POINTS, TOLERANCE, _fmt, _points, domain_record, evaluate, hash_seed, mp_function
from derive.model.sides import SIDES, reduce_side, u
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


def _at_a_point(exprs, domains, seed):
    """The values of ``exprs`` at one sampled point, {side: [value, ...]} (one evaluation of all of them)."""
    rng = random.Random(seed)
    point = {v: rng.uniform(domains[v].lo, domains[v].hi) if v in domains else rng.uniform(-1.2, 1.2)
             for v in sorted(_free(*exprs), key=lambda x: x.name)}
    column = sympy.Matrix([sympy.sympify(e) for e in exprs])
    return {side: [row[0] for row in evaluate(column, point, side)] for side in SIDES}


def relation(printed, derived):
    """s in (+1, -1, u, -u) with printed = s × derived, from their values at one point of each side
    ({side: value}, as ``_at_a_point`` gives them), or None."""
    ratios = []
    for side in SIDES:
        p, d = printed[side], derived[side]
        if abs(d) < _TOL:
            return None
        r = p / d
        ratios.append(1 if abs(r - 1) < _TOL else -1 if abs(r + 1) < _TOL else None)
    return _RELATIONS.get(tuple(ratios))


def _checks(label, pairs, domains, seed):
    """printed = s × derived for each (printed, s, derived) of ``pairs``, sampled as ``derive.compare`` samples (its
    points, digits and both sides), all of them in one function of the variables: one result each."""
    exprs = [sympy.sympify(p) - s * d for p, s, d in pairs]
    variables = sorted(_free(*exprs), key=lambda x: x.name)
    worst = [mpmath.mpf(0)] * len(exprs)
    for side in SIDES:
        f = mp_function(variables, sympy.Matrix(exprs).subs(u, side).applyfunc(reduce_side))
        with mpmath.workdps(DIGITS):
            for p in _points(variables, domains, POINTS, hash_seed(seed, side, label)):
                for n, row in enumerate(f(*[mpmath.mpf(p[v]) for v in variables])):
                    x = abs(row[0])
                    worst[n] = max(worst[n], x) if mpmath.isfinite(x) else mpmath.inf
    return [{"result": "pass" if w <= TOLERANCE else "fail", "max_abs_diff": _fmt(w), "points": POINTS,
             "digits": DIGITS, "sides": list(SIDES)} for w in worst], domain_record(variables, domains)


def _bare(latex):
    """The text without alignment marks and spacing, stripped: what ends or begins a piece."""
    return re.sub(r"&|\\quad|\\qquad", " ", latex).strip()


def _free(*exprs):
    return set().union(*(sympy.sympify(e).free_symbols for e in exprs)) - {u}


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


def _products(number, form, latex):
    """(head, [(arm factor's LaTeX, direction factor's), ...]) of a force's term F {a_1 × b_1 + a_2 × b_2}."""
    head, inside = inner_group(latex)
    products = split_top(inside, lambda t, cur: t in ("+", "-") and r"\times" in cur
                         and _bare(cur)[-1:] in ")]}")  # a sign after a complete product begins the next
    out = []
    for n, text in enumerate(products, 1):
        factors = split_top(text, lambda t, cur: t.strip() == r"\times")
        if len(factors) != 2:
            raise ValueError(f"({number}) {form}: product {n} is not arm × direction: {text[:80]!r}")
        out.append(tuple(factors))
    return head.replace("&", "").strip(), out


def _printed_as(tabled, printed, cut):
    """Where the table shows a corrected form (an erratum's), what the print has instead, piece by piece: {key:
    printed text} for each piece ``cut(text)`` gives differently, or {None: the whole printed form} where the
    print does not cut into the same pieces."""
    if printed is None or printed == tabled:
        return {}
    try:
        a, b = cut(tabled), cut(printed)
    except ValueError:
        return {None: _printed(printed)}
    if set(a) != set(b):
        return {None: _printed(printed)}
    return {key: b[key] for key in a if a[key] != b[key]}


def products_table(number, table, latex_forms, names, domains, latex_of, printed_latex=None):
    """(37)-(39): each force's printed term split into products and factors, each factor matched; and the
    comparisons of the matches.  ``printed_latex``: the forms as printed, where ``latex_forms`` holds an erratum's
    corrected form instead (the rows it changes then say what the print has)."""
    i = table.axis
    j, k = (i + 1) % 3, (i + 2) % 3
    # the derived moment's two terms: u r_j f_k and -u r_k f_j
    candidates = ((j, k, 1), (k, j, -1))
    cut = []  # (form, n, arm factor's LaTeX, direction factor's, their parse)
    heads, printed_as = {}, {}
    for form in table.terms:
        heads[form], products = _products(number, form, latex_forms[form])
        for n, factors in enumerate(products, 1):
            cut.append((form, n, *factors, parse(factors[0], names), parse(factors[1], names)))
        printed_as[form] = _printed_as(latex_forms[form], (printed_latex or {}).get(form), lambda t, f=form: {
            (n, side): _printed(x) for n, pair in enumerate(_products(number, f, t)[1], 1) for side, x in
            zip(("arm", "direction"), pair)})
    # every printed factor and every derived component at one point of each side, in one evaluation
    derived = [c for form in table.terms for c in (*table.terms[form][1], *table.terms[form][2])]
    values = _at_a_point([x for *_, a, b in cut for x in (a, b)] + derived, domains, f"{number}|terms")
    at = lambda n: {side: values[side][n] for side in SIDES}  # noqa: E731
    base = {form: 2 * len(cut) + 6 * m for m, form in enumerate(table.terms)}  # where a form's components are
    matched, pairs = [], []
    for m, (form, n, a_tex, b_tex, a, b) in enumerate(cut):
        _, arm, direction = table.terms[form]
        found = None
        for ra, fb, sign in candidates:
            sa, sb = relation(at(2 * m), at(base[form] + ra)), relation(at(2 * m + 1), at(base[form] + 3 + fb))
            if sa is not None and sb is not None:
                found = (ra, fb, sign, sa, sb)
                pairs += [(a, sa, arm[ra]), (b, sb, direction[fb])]
                break
        matched.append(found)
    results, domain = _checks(f"({number}) term by term", pairs, domains, f"{number}|terms") if pairs else ([], {})
    rows = {form: [] for form in table.terms}
    for (form, n, a_tex, b_tex, _, _), found in zip(cut, matched):
        if found is None:  # the factors are no arm and direction components: shown, and the table's check fails
            rows[form].append({"n": n, "arm_printed": _printed(a_tex), "arm_relation": "?",
                               "direction_printed": _printed(b_tex), "direction_relation": "?", "printed_product": "?",
                               "derived_product": "?", "sign_agrees": False,
                               "checks": [{"result": "fail", "max_abs_diff": "inf", "points": 0, "digits": 0,
                                           "sides": [], "why": "no arm and direction component matches these factors"}]})
            continue
        ra, fb, sign, sa, sb = found
        check_a, check_b, results = results[0], results[1], results[2:]
        differs = printed_as[form]
        # the printed term is F {a_1 b_1 + a_2 b_2}, the derived u F (r_j f_k - r_k f_j): a b = u (±) r f
        printed_sign = reduce_side(sympy.expand(sa * sb))
        rows[form].append({"n": n, "arm_printed": _printed(a_tex), "arm_relation": _relation_latex(sa, f"r_{AXES[ra]}"),
                           "direction_printed": _printed(b_tex),
                           "direction_relation": _relation_latex(sb, f"f_{AXES[fb]}"),
                           "printed_product": _relation_latex(printed_sign, f"r_{AXES[ra]} f_{AXES[fb]}"),
                           "derived_product": _relation_latex(u * sign, f"r_{AXES[ra]} f_{AXES[fb]}"),
                           "sign_agrees": reduce_side(sympy.expand(printed_sign - u * sign)) == 0,
                           "checks": [check_a, check_b],
                           "printed_as": {side: differs[(n, side)] for side in ("arm", "direction") if (n, side) in differs},
                           "printed_whole": differs.get(None, "")})
    out = []
    for form, (point, arm, direction) in table.terms.items():
        # the force's moment with the wheel upright and running straight (every angle 0): the sign to check physically
        zero = {a: 0 for a in _free(arm, direction) if BY_NAME.get(a.name) and BY_NAME[a.name].unit == "rad"}
        upright = reduce_side(sympy.expand((u * sym(_MAGNITUDE[form]) * (arm[j] * direction[k] - arm[k] * direction[j]))
                                           .xreplace(zero)))
        out.append({"form": form, "force_latex": heads[form], "point": point, "upright": _latex(upright, latex_of),
                    "arm": _vector(arm, [f"r_{c}" for c in AXES], latex_of),
                    "direction": _vector(direction, [f"f_{c}" for c in AXES], latex_of), "products": rows[form]})
    return {"kind": "products", "frame": table.frame, "reference": table.reference, "axis": AXES[i],
            "moment_latex": f"u\\,F\\,(r_{AXES[j]} f_{AXES[k]} - r_{AXES[k]} f_{AXES[j]})", "rows": out}, domain


def _coefficient_texts(number, table, text):
    """{symbol: its coefficient's LaTeX} of a printed form that is a sum of symbol × coefficient."""
    spelled = {BY_NAME[s.name].latex: s for s in table.terms}
    terms = split_top(text, lambda t, cur: t in ("+", "-") and _bare(cur) != "")
    cut = {}
    for term in terms:
        body = term.replace("&", " ").replace(r"\quad", " ").strip()
        m = re.match(r"([+-]?)\s*(" + "|".join(re.escape(x) for x in sorted(spelled, key=len, reverse=True))
                     + r")(?![A-Za-z_'{])\s*(.*)$", body, flags=re.S)
        if m is None:
            raise ValueError(f"({number}): a printed term with no force or moment of the table: {body[:60]!r}")
        sign, symbol, rest = m.groups()
        cut[spelled[symbol]] = (sign + " " + rest).strip() if rest.strip() else sign + " 1"
    return cut


def coefficients_table(number, table, latex_forms, names, parsed, domains, latex_of, printed_latex=None):
    """(49)-(54): the printed form cut into symbol × coefficient terms, each coefficient set beside the derived; and
    the comparisons.  ``printed_latex``: the form as printed, where ``latex_forms`` holds an erratum's corrected
    form instead (the rows it changes then say what the print has)."""
    i = table.axis
    j, k = (i + 1) % 3, (i + 2) % 3
    cut = _coefficient_texts(number, table, latex_forms[table.form])
    differs = _printed_as(latex_forms[table.form], (printed_latex or {}).get(table.form),
                          lambda t: {s: _printed(c) for s, c in _coefficient_texts(number, table, t).items()})
    coefficients = {s: parse(c, names) for s, c in cut.items()}
    # the terms make up the printed form, no more, no less
    if sympy.expand(sum((c * s for s, c in coefficients.items()), sympy.S.Zero) - parsed[table.form]) != 0:
        raise ValueError(f"({number}): the printed terms do not add up to the printed form")
    derived, hows = {}, {}
    for s, (point, arm, direction) in table.terms.items():
        if arm is None:  # a couple: its component along the axis in a moment row, nothing in a force row
            derived[s], hows[s] = (direction[i], f"f_{AXES[i]}") if table.moment else (sympy.S.Zero, "0")
        elif table.moment:
            derived[s] = u * (arm[j] * direction[k] - arm[k] * direction[j])
            hows[s] = f"u\\,(r_{AXES[j]} f_{AXES[k]} - r_{AXES[k]} f_{AXES[j]})"
        else:
            derived[s], hows[s] = direction[i], f"f_{AXES[i]}"
    printed = {s: coefficients.get(s, sympy.S.Zero) for s in table.terms}  # not printed: the derived must vanish
    values = _at_a_point(list(printed.values()) + list(derived.values()), domains, f"{number}|terms")
    n = len(printed)
    signs = {s: relation({side: values[side][m] for side in SIDES}, {side: values[side][n + m] for side in SIDES})
             for m, s in enumerate(printed) if s in cut}
    results, domain = _checks(f"({number}) term by term", [(printed[s], 1, derived[s]) for s in printed], domains,
                              f"{number}|terms")
    rows = []
    for (s, (point, arm, direction)), check in zip(table.terms.items(), results):
        rows.append({"symbol": BY_NAME[s.name].latex, "point": point, "how": hows[s],
                     "arm": _vector(arm, [f"r_{c}" for c in AXES], latex_of) if arm is not None and table.moment else [],
                     "direction": _vector(direction, [f"f_{c}" for c in AXES], latex_of),
                     "printed": _printed(cut[s]) if s in cut else "",
                     "relation": (_relation_latex(signs[s], "c") if signs[s] is not None else "?") if s in cut else "",
                     **_derived_display(s, derived[s], s in cut, hows[s], latex_of), "check": check,
                     "printed_as": differs.get(s, ""), "printed_whole": differs.get(None, "")})
    return {"kind": "coefficients", "frame": table.frame, "reference": table.reference, "axis": AXES[i],
            "moment": table.moment, "rows": rows}, domain


def _derived_display(symbol, derived, printed, how, latex_of):
    """The derived coefficient for the table: where the print has no term for it and it vanishes identically (a
    sum that sin² + cos² = 1 reduces to 0), 0 and a note that says so; otherwise its LaTeX as derived."""
    if not printed and derived != 0 and sympy.trigsimp(sympy.expand(derived)) == 0:
        return {"derived_latex": "0", "derived_note": f"${how}$ expanded is a sum that sin² + cos² = 1 reduces to 0 "
                "identically: the print has no term, and none is due"}
    return {"derived_latex": _latex(derived, latex_of)}


def term_table(number, table, latex_forms, names, parsed, domains, latex_of, printed_latex=None):
    """The table of ``TermTable`` ``table`` for equation ``number`` (its printed forms' LaTeX and parse, an
    erratum's form corrected; ``printed_latex`` the forms as printed, if any differs), and one evidence record that
    sums up its factor comparisons (each printed factor = s × its derived component)."""
    if table.kind == "products":
        out, domain = products_table(number, table, latex_forms, names, domains, latex_of, printed_latex)
        checks = [c for r in out["rows"] for p in r["products"] for c in p["checks"]]
        signs = all(p["sign_agrees"] for r in out["rows"] for p in r["products"])
    else:
        out, domain = coefficients_table(number, table, latex_forms, names, parsed, domains, latex_of, printed_latex)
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
                "domain": domain, "result": "pass" if ok else "fail"}
    out["forms"] = list(table.terms) if table.kind == "products" else [table.form]  # the forms the table shows whole
    return out, evidence


__all__ = ["TermTable", "term_table", "compact", "split_top", "inner_group", "relation", "sym"]
