"""The audit: every printed equation against its derivation, with evidence.

For each record: parse every printed form after all OCR fixes and compare it
with the derived form for u = +1 and u = -1 (DESIGN §4.5); show that each
fix is necessary by leaving it out; then give the verdict.
"""
from __future__ import annotations

import sympy

from derive import checks
from derive.compare import compare, measure, passed
from derive.equations import derivations
from derive.model.sides import u
from derive.paper import FixError, all_records
from derive.paper.latex import LatexError, parse
from derive.symbols import BY_NAME, SYMBOLS, sym

VERDICTS = ("verified", "verified-after-ocr-fix", "erratum", "definition", "reconstructed", "undetermined")


def canonical_names() -> dict[str, sympy.Symbol]:
    """Canonical LaTeX spellings only: OCR spellings must be repaired by a named fix."""
    return {s.latex: sym(s.name) for s in SYMBOLS}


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


def _compare_form(number, form, printed, derived, domains):
    """Evidence for one printed form against its derived counterpart."""
    if form.startswith("relation"):
        if not isinstance(printed, sympy.Equality):
            raise LatexError(f"({number}) relation form did not parse to an equation")
        residual = printed.lhs - printed.rhs
        return compare(f"({number}) printed {form} holds on the derived solution",
                       residual.subs(derived), 0, _free(residual, derived), domains, seed=number)
    return compare(f"({number}) printed {form} = derived", printed, derived,
                   _free(printed, derived), domains, seed=number)


def _compare_approximate(number, form, printed, derivation):
    """The paper's deliberate approximation: the printed form must equal the derived form with the
    named term dropped; the size of what is dropped is measured on the physical domain."""
    approx, what = derivation.approximations[form]
    exact = derivation.forms[form]
    ev = compare(f"({number}) printed {form} = derived without {what}", printed, approx,
                 _free(printed, approx), derivation.domains, seed=number)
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


def _check_record(record, derivation, names, skip=None, corrected=None):
    """Parse and compare every form (with the errata's corrected forms if given);
    returns (forms_latex, parsed, evidence)."""
    latex = record.form_latex(skip)
    raw = {k: parse(v, names) for k, v in latex.items()}
    if corrected:
        raw.update({k: parse(v, names) for k, v in corrected.items()})
    given = {k: v for k, (v, _) in derivation.given.items()}
    parsed = {k: v.xreplace(given) for k, v in _substitute_helpers(raw).items()}
    evidence = []
    for form, printed in parsed.items():
        if form in derivation.approximations:
            evidence += _compare_approximate(record.number, form, printed, derivation)
        else:
            evidence += _compare_form(record.number, form, printed, derivation.forms[form], derivation.domains)
    if corrected:
        for ev in evidence:
            ev["check"] = ev["check"].replace("printed", "corrected", 1)
    return latex, parsed, evidence


def audit_record(record, derivation, names, cross_evidence):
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
    if "factors" in parsed and "expanded" in parsed:
        evidence += compare(f"({record.number}) printed factors = printed expanded", parsed["factors"],
                            parsed["expanded"], _free(parsed["factors"], parsed["expanded"]), seed=record.number)
    entry["printed_latex"] = latex
    entry["approximations"] = [
        {"form": form, "dropped": what, "derived_latex": latex_of(approx),
         "max_abs_size": max((e["max_abs_diff"] for e in evidence if e["result"] == "measured"), key=float, default="0")}
        for form, (approx, what) in derivation.approximations.items()
    ]
    entry["derived_latex"] = {form: _derived_latex(form, d) for form, d in derivation.forms.items()}
    entry["given"] = [{"symbol": latex_of(k), "value_latex": latex_of(v), "where": where}
                      for k, (v, where) in derivation.given.items()]
    fixes = []
    # A fix is necessary if leaving it out breaks the match; with errata, the match of the corrected forms.
    corrected_forms = {e.form: e.corrected_latex for e in record.errata} or None
    for fix in record.fixes:
        try:
            _, _, ev = _check_record(record, derivation, names, skip=fix.name, corrected=corrected_forms)
            why = "comparison fails: " + "; ".join(
                f"{e['check']} u={e['u']} max|diff|={e.get('max_abs_diff', e.get('detail'))}" for e in ev if e["result"] != "pass")
            necessary = not passed(ev)
        except (LatexError, FixError, ValueError) as exc:
            necessary, why = True, f"{type(exc).__name__}: {str(exc).splitlines()[0]}"
        fixes.append({"name": fix.name, "category": fix.category, "count": fix.count, "change": fix.summary(),
                      "reason": fix.reason, "necessary": necessary, "without_it": why if necessary else "still matches"})
    entry["ocr_fixes"] = fixes
    cross = cross_evidence.get(record.number, [])
    errata = [{"form": e.form, "corrected_latex": e.corrected_latex, "explanation": e.explanation}
              for e in record.errata]
    corrected = []
    if record.errata:
        _, _, corrected = _check_record(record, derivation, names,
                                        corrected={e.form: e.corrected_latex for e in record.errata})
    entry["evidence"] = evidence + corrected + cross
    entry["errata"] = errata
    if cross and not passed(cross):
        entry["verdict"], entry["why_undetermined"] = "undetermined", "a cross-check of the derived form fails"
    elif printed_ok and passed(evidence):
        if derivation.definition:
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


def run_audit():
    names = canonical_names()
    derived = derivations()
    records = all_records()
    missing = sorted(set(derived) - {r.number for r in records})
    if missing:
        raise ValueError(f"derived equations without a printed record: {missing}")
    printed = {r.number: {k: parse(v, names) for k, v in r.form_latex().items()} for r in records}
    cross = checks.cross_checks(derived, printed)
    return [audit_record(r, derived[r.number], names, cross) for r in records]
