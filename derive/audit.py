"""The audit: every printed equation against its derivation, with evidence.

For each record: parse every printed form after all OCR fixes and compare it
with the derived form for u = +1 and u = -1 (DESIGN §4.5); show that each
fix is necessary (DESIGN §4.2): by leaving it out, and, where the damaged text
can be read as another symbol or expression of the paper (the glyph as the symbol
it looks like, a bracket placed the other way, the other layout), by substituting
that alternative reading, which must then fail the comparison (the size of the
mismatch is recorded); a fix of pure transcription damage, with no such reading,
says which kind and why (``derive.paper.TRANSCRIPTION``); then give the verdict.  Errata and
approximations (an approximation the paper does not state is a verdict of its own) get their difference
in closed form, every form one worked example at a typical point of its domain.
"""
from __future__ import annotations

import multiprocessing
import os
import time

import mpmath
import sympy

from derive import checks
from derive.compare import TYPICAL, Domain, compare, compare_numeric, evaluate, measure, passed, typical_point
from derive.equations import APPROXIMATION_VALUE, derivations
from derive.model.sides import u
from derive.paper import TRANSCRIPTION, VERDICTS, FixError, Lost, all_lost, all_records  # noqa: F401 (VERDICTS: the report's order)
from derive.paper.latex import LatexError, parse
from derive.symbols import BY_NAME, SYMBOLS, canonical_names, sym
from derive.terms import term_table
from derive.units import unit_of_text



def latex_of(expr) -> str:
    names = {sym(s.name): s.latex for s in SYMBOLS}
    return sympy.latex(expr, symbol_names=names, mat_delim="[")


def _free(*exprs):
    out = set()
    for e in exprs:
        if isinstance(e, dict):
            for k, v in e.items():
                out |= {k} | v.free_symbols
        else:
            out |= sympy.sympify(e).free_symbols
    return out - {u}


def _compare_form(number, form, printed, derived, domains, cmp=compare):
    """Evidence for one printed form against its derived counterpart."""
    if form.startswith("relation"):
        if not isinstance(printed, sympy.Equality):
            raise LatexError(f"({number}) relation form did not parse to an equation")
        residual = (printed.lhs - printed.rhs).subs(derived)  # the solved-for symbols are gone: not sampled
        evidence = cmp(f"({number}) printed {form} holds on the derived solution",
                       residual, 0, _free(residual), domains, seed=number)
        for ev in evidence:  # the residual may cancel identically: its unit is the relation's
            ev["unit"] = unit_of_text(printed.lhs, printed.rhs)
        return evidence
    return cmp(f"({number}) printed {form} = derived", printed, derived,
               _free(printed, derived), domains, seed=number)


def _compare_approximate(number, form, printed, derivation, domains, cmp=compare, size=True):
    """A printed form that is an approximation (``derive.equations.Approximation``): it must equal the derived form
    with the named term dropped; the size of what is dropped is measured on the physical domain."""
    a = derivation.approximations[form]
    approx, what = a.expr, a.dropped
    exact = derivation.forms[form]
    ev = cmp(f"({number}) printed {form} = derived without {what}", printed, approx,
             _free(printed, approx), domains, seed=number)
    if not size:
        return ev
    ev += measure(f"({number}) size of the approximation: exact - printed", exact, approx,
                  _free(exact, approx), derivation.domains, seed=number)
    return ev


def _derived_latex(form, derived):
    if form.startswith("relation"):
        return ", ".join(latex_of(sympy.Eq(k, v)) for k, v in derived.items())
    return latex_of(derived)


def _substitute_helpers(parsed):
    """Forms named after a symbol (Γ_K, κ_K of (11)) define it for the record's other forms."""
    helpers = {sym(k): v for k, v in parsed.items() if k in BY_NAME and not isinstance(v, sympy.Equality)}
    return {k: (v if k in BY_NAME else v.xreplace(helpers)) for k, v in parsed.items()}


def _parse_record(record, derivation, names, skip=None, corrected=None, alternative=None):
    """Every form parsed (with the errata's corrected forms if given; with one fix left out, or read
    the alternative way); returns (forms_latex, parsed)."""
    latex = record.form_latex(skip, alternative)
    raw = {k: parse(v, names) for k, v in latex.items()}
    if corrected:
        raw.update({k: parse(v, names) for k, v in corrected.items()})
    given = {k: v for k, (v, _) in derivation.given.items()}
    return latex, {k: v.xreplace(given) for k, v in _substitute_helpers(raw).items()}


def _compare_parsed(record, derivation, parsed, corrected=False, domains=None, only=None):
    """Evidence for every parsed form (or the forms in ``only``: an alternative reading compares
    just the forms it changes, by sampling, without measuring the approximation again)."""
    domains = derivation.domains if domains is None else domains
    cmp = compare if only is None else compare_numeric
    evidence = []
    for form, printed in parsed.items():
        if only is not None and form not in only:
            continue
        if form in derivation.approximations:
            evidence += _compare_approximate(record.number, form, printed, derivation, domains, cmp, only is None)
        else:
            evidence += _compare_form(record.number, form, printed, derivation.forms[form], domains, cmp)
    if corrected:
        for ev in evidence:
            ev["check"] = ev["check"].replace("printed", "corrected", 1)
    return evidence


def _check_record(record, derivation, names, skip=None, corrected=None):
    """Parse and compare every form (with the errata's corrected forms if given);
    returns (forms_latex, parsed, evidence)."""
    latex, parsed = _parse_record(record, derivation, names, skip, corrected)
    return latex, parsed, _compare_parsed(record, derivation, parsed, bool(corrected))


def _free_of(parsed):
    return _free(*[(v.lhs - v.rhs) if isinstance(v, sympy.Equality) else v for v in parsed.values()])


def _alternative_reading(record, derivation, names, fix, corrected_forms, fixed_parsed, others=None):
    """Substitute the fix's alternative reading of the damaged text for the fix: the comparison must
    fail.  A symbol the reading brings in that the derivation does not sample is sampled on the domain
    of the symbol it displaces, like for like (so the mismatch measures the reading, not the sizes of
    two different quantities), and the record says so."""
    out = {"reading": fix.alternative_reading, "change": fix.alternative_summary()}
    if not fix.has_alternative:  # pure transcription damage: its kind, and why it has no other reading
        out.update(kind="transcription", transcription=fix.transcription, means=TRANSCRIPTION[fix.transcription])
        return out
    if fix.label_as:  # the label read as another quantity: the right side set against that quantity's derivation
        other = (others or {})[fix.label_as]
        domains = {**other.domains, **derivation.domains}
        evidence = [dict(e, check=e["check"].replace("= derived", f"= derived of ({fix.label_as})", 1))
                    for form, p in fixed_parsed.items() if form in other.forms
                    for e in _compare_form(record.number, form, p, other.forms[form], domains)]
        if not evidence:
            raise ValueError(f"({record.number}) fix {fix.name!r}: ({fix.label_as}) has no form of the same name")
        fixed_parsed = {}  # the units are the forms' own
    else:
        evidence = None
    corrected = None
    if evidence is None:
        try:
            if corrected_forms:  # the corrected form is the printed one corrected: the damaged text is read the same way
                corrected = record.corrected_forms(alternative=fix.name)
            _, parsed = _parse_record(record, derivation, names, corrected=corrected, alternative=fix.name)
        except (LatexError, FixError, ValueError) as exc:  # a reading that is no expression is no alternative
            raise ValueError(f"({record.number}) fix {fix.name!r}: its alternative reading does not parse: "
                             f"{type(exc).__name__}: {str(exc).splitlines()[0]}") from exc
        domains = dict(derivation.domains)
        fixed, alt = _free_of(fixed_parsed), _free_of(parsed)
        introduced = sorted(alt - fixed - set(domains), key=lambda s: s.name)
        removed = sorted(fixed - alt, key=lambda s: s.name)
        if introduced and len(removed) == 1 and removed[0] in domains:
            domains.update({s: domains[removed[0]] for s in introduced})
            out["sampled"] = (", ".join(s.name for s in introduced) + f" sampled on the domain of {removed[0].name}, "
                              "the symbol it displaces")
        changed = {k for k, v in parsed.items() if k not in fixed_parsed or v != fixed_parsed[k]}
        evidence = _compare_parsed(record, derivation, parsed, bool(corrected), domains, only=changed)
    if fix.dimensional:  # units alone exclude the other placement: delimiter damage, the evidence dimensional
        unlike = sorted({u_ for k in changed for u_ in _unlike_sum(parsed[k])})
        if len(unlike) < 2:
            raise ValueError(f"({record.number}) fix {fix.name!r}: its other placement adds no quantities of unlike "
                             "units; units alone do not exclude it")
        return {"reading": fix.alternative_reading, "change": out["change"], "kind": "transcription",
                "transcription": "delimiter", "means": TRANSCRIPTION["delimiter"],
                "dimensional": f"the other placement adds {' to '.join(_unit_words(x) for x in unlike)}"}
    failing = [e for e in evidence if e["result"] == "fail"]
    if not failing:
        out.update(kind="alternative-matches", evidence=evidence)
        return out
    worst = max(failing, key=lambda e: float(e.get("max_abs_diff", "inf")))
    out.update(kind="alternative-fails", check=worst["check"], u=worst["u"],
               max_abs_diff=worst.get("max_abs_diff", worst.get("detail")), unit=worst.get("unit", "?"),
               counterexample=worst.get("counterexample", {}), domain=worst.get("domain", {}), evidence=evidence)
    if out["unit"] == "?":  # the reading adds quantities of unlike units: its mismatch is in the fixed form's unit
        units = {unit_of_text(f.lhs if isinstance(f, sympy.Equality) else f) for k, f in fixed_parsed.items() if k in changed}
        if len(units) == 1 and "?" not in units:
            out.update(unit=units.pop(), unlike_units=True)
    return out


def _unlike_sum(expr) -> set:
    """The units of the terms of the first sum in ``expr`` whose terms have unlike known units, or an empty set."""
    for sub in sympy.preorder_traversal(expr.lhs - expr.rhs if isinstance(expr, sympy.Equality) else expr):
        if isinstance(sub, sympy.Add):
            units = {unit_of_text(a) for a in sub.args} - {"?"}
            if len(units) > 1:
                return units
    return set()


def _unit_words(unit) -> str:
    return "a pure number" if unit == "1" else unit


def _left_out(record, derivation, names, name, corrected_forms):
    """(necessary, why, in short) of leaving the fix or notation ``name`` out: the comparison must fail, or the
    text not parse, or the form not be found."""
    stale = False
    try:
        corrected = record.corrected_forms(skip=name) if corrected_forms else None
    except (FixError, ValueError):  # an erratum's correction reads the repaired text: without the fix, as it stands
        corrected, stale = None, True
    try:
        _, _, ev = _check_record(record, derivation, names, skip=name, corrected=corrected)
        if stale:
            return True, "an erratum's correction no longer applies to the text", "a later fix does not apply"
    except (LatexError, FixError, ValueError) as exc:
        short = ("the text does not parse" if isinstance(exc, LatexError) else "a later fix does not apply"
                 if isinstance(exc, FixError) else "the form is not found" if " not found by " in str(exc)
                 else "the text cannot be read")
        return True, f"{type(exc).__name__}: {str(exc).splitlines()[0]}", short
    why = "comparison fails: " + "; ".join(
        f"{e['check']} u={e['u']} max|diff|={e.get('max_abs_diff', e.get('detail'))}" for e in ev if e["result"] != "pass")
    return not passed(ev), why, "the comparison fails"


def _notation_entry(record, derivation, names, corrected_forms, reading):
    """A spelling of the paper's own notation (``derive.paper.Notation``), read as the text defines it: where, what
    it means, and that without the reading the record does not compare (not an OCR fix; not counted among them)."""
    necessary, why, short = _left_out(record, derivation, names, reading.name, corrected_forms)
    return {"name": reading.name, "change": reading.summary(), "count": reading.count, "line": reading.line,
            "quote": reading.quote, "means": reading.means, "clash": reading.clash, "necessary": necessary,
            "without_it": why if necessary else "still matches", "without_it_short": short}


def audit_record(record, derivation, names, cross_evidence, others=None):
    entry = {
        "number": record.number,
        "title": record.title,
        "name": derivation.name,
        "kernels": list(derivation.kernels),
        "how_derived": derivation.how,
        "printed_verbatim": record.verbatim,
        "note": record.note,
    }
    latex, parsed, evidence = _check_record(record, derivation, names)
    printed_ok = passed(evidence)
    # the errata's corrected forms, and the forms with them: what an alternative reading is set against
    corrected_forms = record.corrected_forms() or None
    fixed_parsed = _parse_record(record, derivation, names, corrected=corrected_forms)[1] if corrected_forms else parsed
    if derivation.terms is not None:  # a balance, term by term: each force's point, arm and direction
        # (an erratum's form corrected, the rows it changes saying what the print has)
        entry["terms"], summary = term_table(record.number, derivation.terms, {**latex, **(corrected_forms or {})},
                                             names, fixed_parsed, derivation.domains, latex_of,
                                             latex if corrected_forms else None)
        entry["terms"]["corrected"] = sorted(set(corrected_forms or {}) & set(entry["terms"]["forms"]))
        evidence.append(summary)
    entry["lines"] = list(record.lines)
    entry["blocks"] = [{"line": n, "verbatim": b, "after_fixes": m}
                       for n, b, m in zip(record.lines, record.blocks, record.marked_blocks())]
    if "factors" in parsed and "expanded" in parsed:
        evidence += compare(f"({record.number}) printed factors = printed expanded", parsed["factors"],
                            parsed["expanded"], _free(parsed["factors"], parsed["expanded"]), seed=record.number)
    entry["printed_latex"] = latex
    entry["approximations"] = [
        {"form": form, "dropped": a.dropped, "stated": a.stated, "text": a.text, "derived_latex": latex_of(a.expr),
         "remarks": a.remarks, "reading": a.reading, "relative_note": a.relative_note,
         "max_abs_size": max((e["max_abs_diff"] for e in evidence if e["result"] == "measured"), key=float, default="0")}
        for form, a in derivation.approximations.items()
    ]
    entry["derived_latex"] = {form: _derived_latex(form, d) for form, d in derivation.forms.items()}
    entry["given"] = [{"symbol": latex_of(k), "value_latex": latex_of(v), "where": where}
                      for k, (v, where) in derivation.given.items()]
    fixes = []
    # A fix is necessary if leaving it out breaks the match; with errata, the match of the corrected forms.
    for fix in record.fixes:
        necessary, why, without = _left_out(record, derivation, names, fix.name, corrected_forms)
        alternative = _alternative_reading(record, derivation, names, fix, corrected_forms, fixed_parsed, others)
        alternative["without_it"] = without  # what leaving the fix out does, in short: the whole evidence of a transcription
        necessary = necessary and alternative["kind"] != "alternative-matches"
        fixes.append({"index": len(fixes) + 1, "name": fix.name, "category": fix.category, "count": fix.count,
                      "change": fix.summary(), "reason": fix.reason, "necessary": necessary,
                      "without_it": why if necessary else "still matches", "alternative": alternative})
    entry["ocr_fixes"] = fixes
    entry["notation"] = [_notation_entry(record, derivation, names, corrected_forms, n) for n in record.notation]
    cross = cross_evidence.get(record.number, [])
    corrected, corrected_parsed = [], {}
    if record.errata:
        corrected_parsed = fixed_parsed
        corrected = _compare_parsed(record, derivation, corrected_parsed, corrected=True)
    errata = [{"form": e.form, "corrected_latex": corrected_forms[e.form], "explanation": e.explanation,
               "origin": e.origin, "ocr_possible": e.ocr_possible, "correction": e.describe,
               "difference": _erratum_difference(parsed[e.form], corrected_parsed[e.form], derivation.forms[e.form])}
              for e in record.errata]
    for a in entry["approximations"]:
        a["difference"] = closed_difference(derivation.forms[a["form"]], derivation.approximations[a["form"]].expr)
        a["unit"] = next((e["unit"] for e in evidence if e["result"] == "measured"), "?")
        for f in fixes:  # a reading off by less than the printed form's own approximation is excluded only algebraically
            alt = f["alternative"]
            if alt["kind"] == "alternative-fails" and float(alt["max_abs_diff"]) < float(a["max_abs_size"]):
                alt["below_approximation"] = {"form": a["form"], "size": a["max_abs_size"], "unit": a["unit"]}
    entry["evidence"] = evidence + corrected + cross
    _label_domains(entry)
    entry["errata"] = errata
    entry["examples"] = [_example(form, p, derivation, "printed") for form, p in parsed.items()]
    entry["examples"] += [_example(form, p, derivation, "corrected")  # the corrected forms and what uses them
                          for form, p in corrected_parsed.items() if p != parsed[form]]
    for a in entry["approximations"]:  # the size at the worked example, relative to the exact value
        a["at_example"] = next(x.get("approximation", {}) for x in entry["examples"] if x["form"] == a["form"])
    if cross and not passed(cross):
        failing = sorted({e.get("cross_check", e["check"]) for e in cross if e["result"] == "fail"})
        entry["verdict"] = "undetermined"
        entry["why_undetermined"] = "a cross-check of the derived form fails: " + ", ".join(failing)
    elif printed_ok and passed(evidence):
        if any(not a["stated"] for a in entry["approximations"]):
            entry["verdict"] = "unstated-approximation"
        elif derivation.definition:
            entry["verdict"] = "definition"
        else:
            entry["verdict"] = "verified-after-ocr-fix" if record.fixes else "verified"
    elif record.errata and passed(corrected):
        entry["verdict"] = "erratum"
    else:
        entry["verdict"] = "undetermined"
        entry["why_undetermined"] = ("the corrected form does not match the derivation either" if record.errata
                                     else "printed form disagrees with the derivation and no erratum is recorded")
    return entry


def audit_lost(record, derivation, names, cross_evidence):
    """A lost equation (``derive.paper.Lost``): what was printed is undetermined; the project's reconstruction of
    it is compared with the derivation, and its cross-checks tie it to the printed text that survives.  Verdict
    ``lost`` when every comparison passes (the reconstruction shown beside it as the project's); ``undetermined``
    when it cannot be rebuilt or a comparison fails."""
    reconstructed = record.form_latex()
    given = {k: v for k, (v, _) in derivation.given.items()}
    raw = {k: parse(v, names) for k, v in reconstructed.items()}
    # a form named after a symbol (Γ) defines it for every other form, those named after symbols too
    helpers = {sym(k): v for k, v in raw.items() if k in BY_NAME}
    parsed = {k: v.xreplace({h: e for h, e in helpers.items() if h.name != k}).xreplace(given) for k, v in raw.items()}
    evidence = []
    for form, p in parsed.items():
        evidence += [dict(e, check=e["check"].replace("printed", "reconstructed", 1))
                     for e in _compare_form(record.number, form, p, derivation.forms[form], derivation.domains)]
    evidence += cross_evidence.get(record.number, [])
    assumed = " ".join(f"({k}) {a}" for k, a in enumerate(record.assumed, 1))
    shown = "\n\n".join(f"The project's reconstruction ({form}), not the paper's:\n\n$$\n{tex}\n$$"
                        for form, tex in reconstructed.items())
    entry = {
        "number": record.number, "title": record.title, "name": derivation.name, "kernels": list(derivation.kernels),
        "how_derived": derivation.how, "printed_verbatim": record.verbatim, "lost": True,
        "basis": record.basis,
        "note": "\n\n".join(x for x in (record.note, record.basis, "What was printed is lost, and undetermined; what survives "
                                           "around it is quoted below.  The project's reconstruction assumes: " + assumed,
                                           shown) if x),
        "assumed": list(record.assumed), "lines": list(record.lines),
        "blocks": [{"line": n, "verbatim": b, "after_fixes": b} for n, b in zip(record.lines, record.blocks)],
        "printed_latex": {}, "reconstructed_latex": reconstructed,
        "derived_latex": {form: _derived_latex(form, d) for form, d in derivation.forms.items()},
        "given": [{"symbol": latex_of(k), "value_latex": latex_of(v), "where": where}
                  for k, (v, where) in derivation.given.items()],
        "approximations": [], "ocr_fixes": [], "notation": [], "errata": [], "evidence": evidence,
        "examples": [_example(form, p, derivation, "reconstructed") for form, p in parsed.items()],
    }
    _label_domains(entry)
    if not reconstructed:
        entry["verdict"], entry["why_undetermined"] = "undetermined", "lost and not rebuilt: " + record.why_not
    elif passed(evidence):
        entry["verdict"] = "lost"
    else:
        failing = sorted({e.get("cross_check", e["check"]) for e in evidence if e["result"] == "fail"})
        entry["verdict"], entry["why_undetermined"] = "undetermined", "the reconstruction fails: " + ", ".join(failing)
    return entry


_TASK = None  # what the worker processes of run_audit read (inherited by fork)


def _audit_one(number):
    """One equation's cross-checks and audit record (a task of run_audit)."""
    names, derived, records, printed = _TASK
    d, record = derived[number], records[number]
    audit = audit_lost if isinstance(record, Lost) else audit_record
    cross = checks.cross_checks_of(d, derived, printed)
    if getattr(record, "errata", ()):  # the checks read the erratum's corrected form: say so, as the audit's own do
        head = f"({number}) printed"
        cross = [dict(e, check=e["check"].replace("printed", "corrected", 1)) if e["check"].startswith(head) else e
                 for e in cross]
    if audit is audit_lost:
        return audit(record, d, names, {number: cross})
    return audit(record, d, names, {number: cross}, others=derived)  # others: for a label read as another quantity


def audit_jobs(jobs=None, tasks=1) -> int:
    """How many processes run_audit uses: ``jobs``, else FRONTWHEEL_DERIVE_JOBS, else the machine's cores;
    never more than the tasks, and 1 where processes cannot be forked (the work is then done here)."""
    if jobs is None:
        jobs = int(os.environ.get("FRONTWHEEL_DERIVE_JOBS", 0)) or os.cpu_count() or 1
    if "fork" not in multiprocessing.get_all_start_methods():
        return 1
    return max(1, min(jobs, tasks))


def _as_read(record) -> dict[str, str]:
    """A record's forms' LaTeX as the audit reads the paper: the printed forms after the OCR fixes, each form with an
    erratum corrected (a lost equation's: the reconstruction)."""
    forms = record.form_latex()
    if not isinstance(record, Lost):
        forms.update(record.corrected_forms())
    return forms


def run_audit(jobs=None, timings=None, only=None):
    """Every record audited, in equation order.  Each equation (its cross-checks and its audit) is one
    task; the tasks run on ``audit_jobs(jobs)`` processes.  The records are the same whatever the
    number of processes: every sample is seeded from the check's name, never from the process.
    ``timings``: a dict, filled with each task's time in seconds by equation number (never in a record);
    ``only``: the equation numbers to audit (None: every one); their cross-checks see every derivation."""
    global _TASK
    names = canonical_names()
    derived = derivations()
    records = tuple(sorted(all_records() + all_lost(), key=lambda r: r.number))
    missing = sorted(set(derived) - {r.number for r in records})
    if missing:
        raise ValueError(f"derived equations without a printed record: {missing}")
    # the printed forms by number as the audit reads them, for the cross-checks: an erratum's form corrected (the
    # cross-checks test what the kernels implement; the printed form's own comparison shows the erratum), and for a
    # lost equation its reconstructed forms
    printed = {r.number: {k: parse(v, names) for k, v in _as_read(r).items()} for r in records}
    checks.registered()  # import what every task needs once, before the processes fork
    for d in derived.values():
        d.kernels
    _TASK = (names, derived, {r.number: r for r in records}, printed)
    numbers = [r.number for r in records if only is None or r.number in only]
    try:
        jobs = audit_jobs(jobs, len(numbers))
        if jobs == 1:
            done = [_audit_timed(n) for n in numbers]
        else:
            with multiprocessing.get_context("fork").Pool(jobs) as pool:
                done = pool.map(_audit_timed, numbers, chunksize=1)
    finally:
        _TASK = None
    if timings is not None:
        timings.update((n, seconds) for n, (_, seconds) in zip(numbers, done))
    return [entry for entry, _ in done]


def _audit_timed(number):
    """_audit_one and the seconds it took."""
    start = time.perf_counter()
    entry = _audit_one(number)
    return entry, time.perf_counter() - start


# --- closed forms, worked examples, domains: what the report shows beside the verdicts ----------

CLOSED_FORM_OPS_LIMIT = 80  # only small differences are put in closed form (never simplify a large expression)


def _narrow(a, b):
    """Descend through both expressions while they have the same head and differ in one argument
    only (a sum is not entered: its terms cancel in the difference); returns the differing parts and
    the heads passed through, outermost first."""
    path = []
    while (a != b and not a.is_Add and type(a) is type(b) and a.args and len(a.args) == len(b.args)):
        differ = [i for i, (x, y) in enumerate(zip(a.args, b.args)) if x != y]
        if len(differ) != 1:
            break
        path.append((type(a).__name__, differ[0]))
        a, b = a.args[differ[0]], b.args[differ[0]]
    return a, b, path


def closed_difference(a, b) -> dict:
    """a - b in closed form: the smallest of the expanded, factored and trigonometrically simplified
    difference of the innermost parts where a and b differ (``where`` names that place)."""
    a, b, path = _narrow(sympy.sympify(a), sympy.sympify(b))
    functions = [(k, f, i) for k, (f, i) in enumerate(path) if f not in ("Mul", "Add")]
    where = (f"argument {functions[-1][2] + 1} of {functions[-1][1]}" if functions else "the whole form")
    if any(f == "Mul" for f, _ in path[(functions[-1][0] + 1) if functions else 0:]):
        where = "the factor in which they differ, the common factors left out" + (
            f", in {where}" if functions else "")
    d = sympy.expand(a - b)
    if sympy.count_ops(d) > CLOSED_FORM_OPS_LIMIT:
        return {"where": where, "latex": "", "expression": "",
                "why": f"not shown: {sympy.count_ops(d)} operations, too large for a closed form"}
    candidates = [d, sympy.factor(d), sympy.trigsimp(d), sympy.factor(sympy.trigsimp(d))]
    best = min(candidates, key=lambda e: (sympy.count_ops(e), len(sympy.Add.make_args(e)), sympy.srepr(e)))
    return {"where": where, "latex": latex_of(best), "expression": sympy.sstr(best), "unit": unit_of_text(d)}


def _erratum_difference(printed, corrected, derived) -> dict:
    if isinstance(printed, sympy.Equality):
        out = closed_difference((printed.lhs - printed.rhs).subs(derived), 0)
        out["what"] = "left side minus right side of the printed relation on the derived solution (0 for the corrected one)"
    else:
        out = closed_difference(printed, corrected)
        out["what"] = "printed minus corrected"
    return out


def _number(x, digits=6) -> str:
    return mpmath.nstr(mpmath.mpf(x), digits) if x != 0 else "0"


def _value(rows) -> str | list:
    """A scalar as its digits, a matrix as rows of digits."""
    if len(rows) == 1 and len(rows[0]) == 1:
        return _number(rows[0][0])
    return [[_number(x, 5) for x in row] for row in rows]


def _input(s, x) -> dict:
    row = BY_NAME.get(s.name)
    unit = row.unit if row else "?"
    out = {"name": s.name, "latex": row.latex if row else s.name, "value": _number(x, 4), "unit": unit}
    if unit == "rad":
        out["degrees"] = _number(mpmath.degrees(x), 4)
    return out


# direction cosines the comparisons sample each on its own range (they enter linearly), but a worked example must
# take as one unit vector: the tie rod's (18)
UNIT_DIRECTIONS = (("lambda_I", "mu_I", "nu_I"),)


def _unit_directions(point) -> dict:
    """``point`` with each group of direction cosines of ``UNIT_DIRECTIONS`` it holds scaled to a unit vector (where
    it holds part of a group, to one whose other cosines can make it a unit vector: a sum of squares ≤ 1)."""
    out = dict(point)
    for group in UNIT_DIRECTIONS:
        keys = [k for k in point if k.name in group]
        norm = mpmath.sqrt(sum(mpmath.mpf(point[k]) ** 2 for k in keys)) if keys else 0
        if keys and (len(keys) == len(group) or norm > 1):
            out.update({k: mpmath.mpf(point[k]) / norm for k in keys})
    return out


def _example(form, printed, derivation, kind) -> dict:
    """The printed (or corrected) and derived values at one typical point of the physical domain (the
    symbol table's, even where the comparison samples wider), u = +1."""
    derived = derivation.forms[form]
    if isinstance(printed, sympy.Equality):
        unit = unit_of_text(printed.lhs)
        pairs = [("left side", "", printed.lhs.subs(derived), unit), ("right side", "", printed.rhs.subs(derived), unit)]
        pairs += [("derived", latex_of(k), v, unit_of_text(k)) for k, v in derived.items()]
    else:
        unit = unit_of_text(derived)
        pairs = [(kind, "", printed, unit), ("derived", "", derived, unit)]
        if form in derivation.approximations:
            pairs.append(("derived without the dropped term", "", derivation.approximations[form].expr, unit))
    variables = _free(*[v for _, _, v, _ in pairs])
    physical = {v: Domain(*BY_NAME[v.name].domain) for v in variables if v.name in BY_NAME and BY_NAME[v.name].domain}
    point = _unit_directions(typical_point(variables, {**derivation.domains, **physical}))
    raw = [evaluate(v, point, 1) for _, _, v, _ in pairs]
    values = [{"what": what, "latex": tex, "value": _value(r), "unit": un} for (what, tex, _, un), r in zip(pairs, raw)]
    out = {"form": form, "kind": kind, "u": 1, "values": values, "at_fraction_of_range": TYPICAL,
           "inputs": [_input(s, x) for s, x in point.items()]}
    if form in derivation.approximations and len(raw[1]) == len(raw[1][0]) == 1:
        out["approximation"] = _approximation_at(derivation.approximations[form], derived, point, unit)
    return out


def _approximation_at(a, exact_expr, point, unit) -> dict:
    """How far the derived form without the dropped term is from the exact one at ``point``, on each side: first
    the absolute difference (and, for a function of an angle, the angle exact and printed in degrees), then the
    difference relative to the exact value.  The left side's (u = +1) at the top level, the right side's under
    "right"."""
    def side(u_):
        exact, approx = (evaluate(v, point, u_)[0][0] for v in (exact_expr, a.expr))
        out = {"exact": _number(exact), "without": _number(approx), "difference": _number(approx - exact, 3),
               "unit": unit, "relative_percent": _number(100 * (approx - exact) / exact, 3) if exact else "∞"}
        if a.angle is not None:
            symbol, of_value = a.angle
            with mpmath.workdps(30):
                exact_deg, approx_deg = (mpmath.degrees(sympy.lambdify(APPROXIMATION_VALUE, of_value, "mpmath")(x))
                                         for x in (exact, approx))
            out["angle"] = {"latex": latex_of(symbol), "exact_degrees": _number(exact_deg, 4),
                            "without_degrees": _number(approx_deg, 4), "difference_degrees": _number(approx_deg - exact_deg, 3)}
        return out

    return {**side(1), "right": side(-1)}


def _label_domains(entry):
    """Name each distinct sampling domain of the record's evidence D1, D2, ... (first use first), so the
    report can list each once; every evidence record (and alternative reading) gets its label."""
    seen = {}
    records = list(entry["evidence"]) + [f["alternative"] for f in entry["ocr_fixes"] if "domain" in f["alternative"]]
    for ev in records:
        if "domain" not in ev:
            continue
        key = tuple((k, tuple(v)) for k, v in ev["domain"].items())
        if key not in seen:
            seen[key] = f"D{len(seen) + 1}"
        ev["domain_label"] = seen[key]
    entry["domains"] = [{"label": label, "ranges": [
        {"name": k, "latex": BY_NAME[k].latex if k in BY_NAME else k, "lo": lo, "hi": hi,
         "unit": BY_NAME[k].unit if k in BY_NAME else "?"} for k, (lo, hi) in key]} for key, label in seen.items()]
