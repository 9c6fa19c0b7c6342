"""The audit: one verdict per equation with evidence, in the format of generated/audit.json."""
import json

import pytest

from derive.compare import passed

EXPECTED = {1: "verified", 2: "verified", 3: "verified-after-ocr-fix", 4: "verified", 5: "verified",
            6: "verified", 7: "verified-after-ocr-fix", 8: "verified", 9: "verified", 10: "definition", 11: "erratum",
            12: "verified-after-ocr-fix", 13: "erratum", 14: "verified-after-ocr-fix", 15: "definition",
            16: "verified", 17: "verified-after-ocr-fix", 18: "definition", 19: "definition", 20: "definition",
            21: "definition", 22: "verified-after-ocr-fix"}
FIELDS = {"number", "verdict", "ocr_fixes", "printed_latex", "derived_latex", "evidence"}


def test_verdicts(audit_records):
    assert {r["number"]: r["verdict"] for r in audit_records} == EXPECTED


@pytest.mark.parametrize("number", sorted(EXPECTED))
def test_record_has_evidence_for_both_sides(audit_records, number):
    r = next(r for r in audit_records if r["number"] == number)
    assert FIELDS <= set(r)
    if r["verdict"] != "erratum":
        assert passed(r["evidence"])
    else:
        assert passed([e for e in r["evidence"] if not e["check"].startswith(f"({number}) printed")])
    printed = [e for e in r["evidence"] if e["check"].startswith(f"({number}) printed")]
    assert {e["u"] for e in printed} == {1, -1}
    if r["verdict"] == "erratum":
        assert r["errata"] and any(e["check"].startswith(f"({number}) corrected") for e in r["evidence"])
        printed = [e for e in r["evidence"] if e["check"].startswith(f"({number}) corrected")]
    assert all(e["points"] >= 200 and e["digits"] >= 30 for e in printed)


def test_a_wrong_printed_form_is_caught():
    """Change one sign of a printed record: the audit must no longer verify it."""
    from dataclasses import replace

    from derive.audit import audit_record, canonical_names
    from derive.equations import derivations
    from derive.paper import OcrFix, all_records

    rec = next(r for r in all_records() if r.number == 4)
    sabotage = OcrFix(name="sabotage", category="glyph", old=r"-\sin \sigma \\ 0 & \sin \sigma",
                      new=r"\sin \sigma \\ 0 & \sin \sigma", count=1, reason="test")
    entry = audit_record(replace(rec, fixes=(sabotage,)), derivations()[4], canonical_names(), {})
    assert entry["verdict"] == "undetermined"
    bad = [e for e in entry["evidence"] if e["result"] == "fail"]
    assert bad and all("counterexample" in e for e in bad)


def test_generated_audit_json_matches(audit_records):
    from derive.emit import GENERATED

    on_disk = json.loads((GENERATED / "audit.json").read_text(encoding="utf-8"))
    assert [r["number"] for r in on_disk] == sorted(EXPECTED)
    for r in on_disk:
        assert FIELDS <= set(r)


def test_an_erratum_needs_a_corrected_form_that_matches():
    """A printed error is never 'fixed': an Erratum with the right corrected form gives the verdict
    erratum; a wrong corrected form leaves it undetermined."""
    from dataclasses import replace

    from derive.audit import audit_record, canonical_names
    from derive.equations import derivations
    from derive.paper import Erratum, OcrFix, all_records

    rec = next(r for r in all_records() if r.number == 5)
    wrong_sign = OcrFix(name="pretend-print", category="glyph", old=r"\tan \gamma \cos", new=r"-\tan \gamma \cos",
                        count=1, reason="test: simulate a printed sign error")
    good = Erratum("relation", r"\tan \theta_K = \tan \gamma \cos \lambda", "sign")
    bad = Erratum("relation", r"\tan \theta_K = \tan \gamma", "wrong correction")
    for erratum, verdict in ((good, "erratum"), (bad, "undetermined")):
        entry = audit_record(replace(rec, fixes=(wrong_sign,), errata=(erratum,)), derivations()[5],
                             canonical_names(), {})
        assert entry["verdict"] == verdict
        assert any(e["check"].startswith("(5) corrected") for e in entry["evidence"])


def test_compare_fails_on_nan_and_infinity():
    import sympy

    from derive.compare import compare
    from derive.symbols import sym

    a = sym("alpha")
    for bad in (sympy.nan, sympy.oo, sympy.asin(a + 3)):
        ev = compare("x", bad, 0, {a})
        assert all(e["result"] == "fail" and "counterexample" in e for e in ev)


def test_the_deliberate_approximation_of_12_is_recorded_with_its_size(audit_records):
    r = next(r for r in audit_records if r["number"] == 12)
    (approx,) = r["approximations"]
    assert "sin ψ sin φ" in approx["dropped"]
    size = float(approx["max_abs_size"])
    assert 1e-5 < size < 1e-2  # radians, over the physical domain
    measured = [e for e in r["evidence"] if e["result"] == "measured"]
    assert {e["u"] for e in measured} == {1, -1}


def test_13_is_an_erratum_not_ocr_damage(audit_records):
    r = next(r for r in audit_records if r["number"] == 13)
    assert [f["name"] for f in r["ocr_fixes"]] == ["effective-radius"]
    assert r["errata"][0]["corrected_latex"] == r"\omega r_e = V_F \cos \beta_F"
    failing = [e for e in r["evidence"] if e["result"] == "fail"]
    assert failing and all(e["check"].startswith("(13) printed") for e in failing)


def test_11_gamma_K_is_an_erratum_and_the_radical_an_ocr_fix(audit_records):
    r = next(r for r in audit_records if r["number"] == 11)
    assert [e["form"] for e in r["errata"]] == ["Gamma_K"]
    (fix,) = r["ocr_fixes"]
    assert fix["category"] == "bracket" and fix["necessary"]
    assert "corrected" in fix["without_it"]  # necessary for the corrected forms to match, not only the printed
    fails = {e["check"] for e in r["evidence"] if e["result"] == "fail"}
    assert fails == {"(11) printed value = derived", "(11) printed Gamma_K = derived"}


def test_a_reversed_tie_rod_is_caught():
    """(18) with H and I swapped in one direction cosine is no longer verified."""
    from dataclasses import replace

    from derive.audit import audit_record, canonical_names
    from derive.equations import derivations
    from derive.paper import OcrFix, all_records

    rec = next(r for r in all_records() if r.number == 18)
    sabotage = OcrFix(name="sabotage", category="glyph", old="y_i - y_h", new="y_h - y_i", count=1, reason="test")
    entry = audit_record(replace(rec, fixes=(sabotage,)), derivations()[18], canonical_names(), {})
    assert entry["verdict"] == "undetermined"
    assert {e["check"] for e in entry["evidence"] if e["result"] == "fail"} == {"(18) printed mu = derived"}


@pytest.mark.parametrize("number", [18, 19, 22])
def test_what_the_text_gives_is_needed_and_shown(audit_records, number):
    """The lengths l_I, l_S, l_L the printed forms divide by are given by the text; without them
    the printed forms cannot be compared with the points' coordinates."""
    from dataclasses import replace

    from derive.audit import audit_record, canonical_names
    from derive.equations import derivations
    from derive.paper import all_records

    r = next(r for r in audit_records if r["number"] == number)
    assert r["given"] and all(g["where"].startswith("the text") for g in r["given"])
    d = derivations()[number]
    rec = next(r for r in all_records() if r.number == number)
    assert audit_record(rec, replace(d, given={}), canonical_names(), {})["verdict"] == "undetermined"


def test_22_is_three_relations_from_one_chained_equality(audit_records):
    r = next(r for r in audit_records if r["number"] == 22)
    assert r["printed_latex"] == {f"relation_{c}": rf"\frac{{{c}_p}}{{{c}_a}} = \frac{{l_P}}{{l_L}}" for c in "xyz"}
    assert {f["name"] for f in r["ocr_fixes"]} == {"seat-distance-l_P", "arm-length-l_L"}


def test_audit_md_shows_errata_approximations_and_givens():
    from derive.emit import GENERATED

    text = (GENERATED / "AUDIT.md").read_text(encoding="utf-8")
    assert text.count("Erratum in the printed") == 2  # (11) Γ_K and (13)
    assert r"\omega r_e = V_F \cos \beta_F" in text
    assert text.count("Deliberate approximation in the printed") == 1  # (12)
    assert text.count("Given by the text") == 3  # (18), (19), (22)
