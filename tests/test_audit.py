"""The audit: one verdict per equation with evidence, in the format of generated/audit.json."""
import json

import pytest

from derive.compare import passed
from derive.paper import all_lost, all_records

# The verdict each equation's evidence gives, as its record states it (derive/paper): the audit must give it.
EXPECTED = {r.number: r.verdict for r in sorted(all_records() + all_lost(), key=lambda r: r.number)}
FIELDS = {"number", "verdict", "ocr_fixes", "printed_latex", "derived_latex", "evidence"}


def test_verdicts(audit_records):
    """Every equation (1)-(67) has a record, and the audit gives each the verdict its record states."""
    assert sorted(EXPECTED) == list(range(1, 68))
    got = {r["number"]: r["verdict"] for r in audit_records}
    assert {n: (v, EXPECTED[n]) for n, v in got.items() if v != EXPECTED[n]} == {}, "(audit's, record's)"
    assert set(got) == set(EXPECTED)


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

    from derive.audit import audit_record
    from derive.symbols import canonical_names
    from derive.equations import derivations
    from derive.paper import OcrFix, all_records

    rec = next(r for r in all_records() if r.number == 4)
    sabotage = OcrFix(name="sabotage", category="glyph", old=r"-\sin \sigma \\ 0 & \sin \sigma",
                      new=r"\sin \sigma \\ 0 & \sin \sigma", count=1, reason="test",
                      alternative_reading="none: a test", transcription="spelling")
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

    from derive.audit import audit_record
    from derive.symbols import canonical_names
    from derive.equations import derivations
    from derive.paper import Erratum, OcrFix, all_records

    rec = next(r for r in all_records() if r.number == 5)
    wrong_sign = OcrFix(name="pretend-print", category="glyph", old=r"\tan \gamma \cos", new=r"-\tan \gamma \cos",
                        count=1, reason="test: simulate a printed sign error",
                        alternative_reading="none: a test", transcription="spelling")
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
    for bad in (sympy.nan, sympy.oo):  # in any entry of a matrix, not only the first
        ev = compare("x", sympy.Matrix([[a, a, bad]]), sympy.Matrix([[a, a, 0]]), {a})
        assert all(e["result"] == "fail" for e in ev), ev


def test_the_30_digit_sampler_is_lambdify_computing_each_subexpression_once(monkeypatch):
    """compare.mp_function against sympy.lambdify (mpmath) on every kind of node it evaluates, at 30 digits:
    the same values to rounding (it may take a sum's terms in another order); an unknown function and a
    free symbol that is not a variable are refused by name, never evaluated as something else."""
    import mpmath
    import sympy

    from derive import compare
    from derive.compare import mp_function

    calls = []
    monkeypatch.setitem(compare._MP_NAMESPACE, "sin", lambda v: calls.append(v) or mpmath.sin(v))
    x, y, z = sympy.symbols("x y z")
    s = sympy.sin(x) * sympy.cos(y)
    exprs = [s + s**2 - 3 * s / (1 + z**2), sympy.sqrt(z) - 1 / sympy.sqrt(1 + x**2) + z**sympy.Rational(3, 2),
             sympy.atan2(y, x) * sympy.asin(x / 2) - sympy.acos(y / 3) + sympy.atan(z) + sympy.tan(x),
             sympy.sec(x) + sympy.csc(y) + sympy.cot(z) + sympy.Abs(y - z) * sympy.sign(y - 1),
             sympy.exp(x) * sympy.log(2 + y) + sympy.pi * sympy.E + sympy.Float("0.1", 40) * x**-3,
             sympy.Integer(0), sympy.asin(x + 3) + sympy.Mul(x, sympy.Pow(3, -1, evaluate=False), evaluate=False)]
    m = sympy.Matrix([exprs[:4], exprs[3:]])
    reference = sympy.lambdify([x, y, z], m, modules="mpmath")
    with mpmath.workdps(30):
        point = [mpmath.mpf("0.3"), mpmath.mpf("-0.7"), mpmath.mpf("1.9")]
        got, want = mp_function([x, y, z], m)(*point), reference(*point).tolist()
        assert [len(r) for r in got] == [len(r) for r in want] == [4, 4]
        assert all(abs(g - w) <= mpmath.mpf(10) ** -28 * (1 + abs(w)) for gr, wr in zip(got, want) for g, w in zip(gr, wr))
        assert calls == [point[0]]  # sin x: in three places, computed once
        assert isinstance(got[1][3], mpmath.mpc)  # asin(3.3): complex, as in lambdify, and so a failing sample
        assert all(mpmath.isnan(v) for v in mp_function([x], sympy.Matrix([[sympy.nan, sympy.zoo]]))(point[0])[0])
    with pytest.raises(TypeError, match="Heaviside"):
        mp_function([x], sympy.Heaviside(x))
    with pytest.raises(ValueError, match="z is in the expression but not among the variables"):
        mp_function([x, y], s + z)


def test_the_approximation_of_12_is_recorded_with_its_size(audit_records):
    r = next(r for r in audit_records if r["number"] == 12)
    (approx,) = r["approximations"]
    assert "sin ψ sin φ" in approx["dropped"] and not approx["stated"]
    size = float(approx["max_abs_size"])
    assert 1e-5 < size < 1e-2  # radians, over the physical domain
    measured = [e for e in r["evidence"] if e["result"] == "measured"]
    assert {e["u"] for e in measured} == {1, -1}


def test_13_is_an_erratum_not_ocr_damage(audit_records):
    r = next(r for r in audit_records if r["number"] == 13)
    assert not r["ocr_fixes"] and [n["name"] for n in r["notation"]] == ["effective-radius"]  # r_c: line 268
    assert r["errata"][0]["corrected_latex"] == r"\omega r_e = V_F \cos \beta_F"
    failing = [e for e in r["evidence"] if e["result"] == "fail"]
    assert failing and all(e["check"].startswith("(13) printed") for e in failing)


def test_11_gamma_K_and_the_radical_are_errata(audit_records):
    """(11): the printed radical over Γ_K tan ε is a legible, well-formed delimiter placed where it can stand, so
    closing it after Γ_K is a change of the mathematics (an erratum, the print or the OCR undecided), not an OCR fix;
    Γ_K's factor cos ε is the print's."""
    r = next(r for r in audit_records if r["number"] == 11)
    assert {e["form"]: e["origin"] for e in r["errata"]} == {"value": "the print or the OCR, undecided",
                                                              "Gamma_K": "the print"}
    assert not r["ocr_fixes"]
    fails = {e["check"] for e in r["evidence"] if e["result"] == "fail"}
    assert fails == {"(11) printed value = derived", "(11) printed Gamma_K = derived"}
    assert r["verdict"] == "erratum"


def test_a_reversed_tie_rod_is_caught():
    """(18) with H and I swapped in one direction cosine is no longer verified."""
    from dataclasses import replace

    from derive.audit import audit_record
    from derive.symbols import canonical_names
    from derive.equations import derivations
    from derive.paper import OcrFix, all_records

    rec = next(r for r in all_records() if r.number == 18)
    sabotage = OcrFix(name="sabotage", category="glyph", old="y_i - y_h", new="y_h - y_i", count=1, reason="test",
                      alternative_reading="none: a test", transcription="spelling")
    entry = audit_record(replace(rec, fixes=(sabotage,)), derivations()[18], canonical_names(), {})
    assert entry["verdict"] == "undetermined"
    assert {e["check"] for e in entry["evidence"] if e["result"] == "fail"} == {"(18) printed mu = derived"}


@pytest.mark.parametrize("number", [18, 19, 22])
def test_what_the_text_gives_is_needed_and_shown(audit_records, number):
    """The lengths l_I, l_S, l_L the printed forms divide by are given by the text; without them
    the printed forms cannot be compared with the points' coordinates."""
    from dataclasses import replace

    from derive.audit import audit_record
    from derive.symbols import canonical_names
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


def test_audit_md_shows_errata_approximations_and_givens(audit_records):
    from derive.emit import GENERATED

    text = (GENERATED / "AUDIT.md").read_text(encoding="utf-8")
    # one paragraph per erratum, approximation and given of the records ((11) Γ_K, (13), (37), ...)
    assert text.count("Erratum in the printed") == sum(len(r["errata"]) for r in audit_records) >= 3
    assert r"\omega r_e = V_F \cos \beta_F" in text
    assert text.count("Approximation in the printed") == sum(
        len(r["approximations"]) for r in audit_records) >= 3  # (12), (40), (67)
    assert text.count("Given by the text") == sum(bool(r["given"]) for r in audit_records) >= 3  # (18), (19), (22)


def _audit_md():
    from derive.emit import GENERATED

    return (GENERATED / "AUDIT.md").read_text(encoding="utf-8")


def test_audit_md_has_the_summary_and_conventions_tables():
    from collections import Counter

    text = _audit_md()
    head = text.split("## Equations")[0]
    assert "| verdict | count | equations |" in head
    for verdict, n in Counter(EXPECTED.values()).items():
        numbers = ", ".join(f"({k})" for k in sorted(EXPECTED) if EXPECTED[k] == verdict)
        assert f"| `{verdict}` | {n} | {numbers} |" in head
    assert r"| (11) | Gamma_K |" in head and r"| (13) | relation |" in head  # the errata, with corrected forms
    assert r"$\omega r_e = V_F \cos \beta_F$" in head
    assert "| (12) | value |" in head  # the approximation, with its size
    conventions = head.split("## Sign conventions")[1]
    for row in ("$u(l, r)$ | +1 for the left wheel", "| steer | $\\alpha$ | left turn positive on **both**",
                "| camber | $\\sigma$ | top outward", "| roll | $\\psi$", "| pitch | $\\varphi$",
                "| kingpin inclination | $\\lambda$", "| caster | $\\gamma$", "y **outward**"):
        assert row in conventions, row


def test_audit_md_shows_each_verbatim_block_at_its_line():
    from derive.paper import all_records

    text = _audit_md()
    for r in all_records():
        section = text.split(f"\n## ({r.number}) ")[1].split("\n## (")[0]
        for n, block in zip(r.lines, r.blocks):
            assert f"Line {n} of `irie-ueda-1967.txt`, verbatim:\n\n```text\n{block}\n```" in section, r.number
        if any(f.transform is None for f in r.fixes):
            assert "⟦1: " in section  # the changes are marked


def _closed_form(expression):
    import sympy

    from derive.symbols import SYMBOLS, sym

    return sympy.parse_expr(expression, local_dict={s.name: sym(s.name) for s in SYMBOLS})


def test_closed_form_of_the_11_erratum_is_the_cross_term_times_1_minus_cos_eps(audit_records):
    """Printed minus corrected Γ_K is the short product 2u(1 - cos ε) tan α sin λ sin θ_K cos θ_K,
    checked against the two LaTeX forms numerically and against the expected product exactly."""
    import random

    import sympy

    from derive.symbols import canonical_names
    from derive.paper import all_records
    from derive.paper.latex import parse
    from derive.symbols import sym

    r = next(r for r in audit_records if r["number"] == 11)
    e = next(e for e in r["errata"] if e["form"] == "Gamma_K")
    got = _closed_form(e["difference"]["expression"])
    assert got.is_Mul
    a, lam, th, eps, u = (sym(n) for n in ("alpha", "lam", "theta_K", "eps", "u"))
    expected = 2 * u * (1 - sympy.cos(eps)) * sympy.tan(a) * sympy.sin(lam) * sympy.sin(th) * sympy.cos(th)
    assert sympy.expand(got - expected) == 0
    rec = next(x for x in all_records() if x.number == 11)
    names = canonical_names()
    diff = parse(rec.form_latex()["Gamma_K"], names) - parse(e["corrected_latex"], names)
    rng = random.Random(11)
    for _ in range(20):
        point = {s: rng.uniform(-1.2, 1.2) for s in diff.free_symbols}
        point[u] = rng.choice((1, -1))
        assert abs(float(diff.subs(point)) - float(got.subs(point))) < 1e-12


def test_closed_form_of_the_13_erratum_is_one_term(audit_records):
    """On the derived solution ω = V_F cos β_F / r_e the printed relation is off by -V_F sin² β_F."""
    import sympy

    from derive.symbols import sym

    r = next(r for r in audit_records if r["number"] == 13)
    (e,) = r["errata"]
    got = _closed_form(e["difference"]["expression"])
    v, b, re_, w = sym("V_F"), sym("beta_F"), sym("r_e"), sym("omega")
    assert got == -v * sympy.sin(b) ** 2 and e["difference"]["unit"] == "m/s"
    printed = (w * re_ * sympy.cos(b) - v).subs(w, v * sympy.cos(b) / re_)
    for vv, bb, rr in ((30.0, 0.1, 0.3), (5.0, -0.2, 0.45)):
        assert abs(float(printed.subs({v: vv, b: bb, re_: rr})) + vv * float(sympy.sin(bb)) ** 2) < 1e-12


def test_closed_form_of_the_12_approximation_is_the_dropped_term(audit_records):
    import sympy

    from derive.symbols import sym

    (a,) = next(r for r in audit_records if r["number"] == 12)["approximations"]
    got = _closed_form(a["difference"]["expression"])
    expected = -sym("yaw_rate") * (sym("c") + sym("y_e_p")) * sympy.sin(sym("phi")) * sympy.sin(sym("psi"))
    assert sympy.expand(got - expected) == 0 and a["difference"]["where"] == "argument 1 of atan2"


def test_evidence_records_carry_domains_and_units(audit_records):
    from derive.compare import ANGLE, domain_of
    from derive.equations import derivations
    from derive.symbols import BY_NAME, sym

    derived = derivations()
    for r in audit_records:
        for e in r["evidence"]:
            if e["method"] == "shape":
                continue
            assert "unit" in e and e["unit"] != "?", (r["number"], e["check"])
            assert "domain" in e and all(lo <= hi for lo, hi in e["domain"].values()), (r["number"], e["check"])
            if not e["domain"]:  # nothing left to sample: the difference is a constant
                assert e["symbolic_zero"] or e["result"] == "fail", (r["number"], e["check"])
        printed = [e for e in r["evidence"] if e["check"].startswith(f"({r['number']}) printed")]
        for name, domain in ((s.name, d) for s, d in derived[r["number"]].domains.items()):
            for e in printed:
                if name in e["domain"]:
                    assert e["domain"][name] == [domain.lo, domain.hi]
        for e in printed:  # a variable the derivation gives no domain: an angle at any size, else the table's
            for name, interval in e["domain"].items():
                if all(s.name != name for s in derived[r["number"]].domains):
                    d = domain_of(sym(name), {})
                    assert interval == [d.lo, d.hi]
                    assert d == ANGLE or BY_NAME[name].unit != "rad"
    units = {n: {e["unit"] for e in r["evidence"] if e["check"].startswith(f"({n}) printed")}
             for r in audit_records for n in [r["number"]]}
    assert units[7] == {"1"} and units[12] == {"rad"} and units[13] == {"m/s"} and units[14] == {"m/s"}
    assert units[20] == {"m"} and units[16] == {"rad"}


def test_units_of_expressions():
    import sympy

    from derive.symbols import sym
    from derive.units import unit_of_text

    assert unit_of_text(sym("omega") * sym("r_e")) == "m/s"
    assert unit_of_text(sympy.asin(sym("x_a") / sym("l_L"))) == "rad"
    assert unit_of_text(sym("V") + sym("l_L")) == "?"  # unlike terms
    assert unit_of_text(sym("yaw_rate")) == "rad/s"


def test_worked_examples(audit_records):
    """One typical point per form: inputs with units; where verified, printed = derived there."""
    for r in audit_records:
        assert r["examples"], r["number"]
        for x in r["examples"]:
            assert x["inputs"] and all(i["unit"] for i in x["inputs"])
            vals = {v["what"]: v["value"] for v in x["values"]}
            if "derived without the dropped term" in vals:  # (12): exact to the approximation, not beyond
                assert vals["printed"] == vals["derived without the dropped term"] != vals["derived"]
            elif r["verdict"] in ("verified", "verified-after-ocr-fix", "definition"):
                pair = ("left side", "right side") if "left side" in vals else ("printed", "derived")
                assert vals[pair[0]] == vals[pair[1]], (r["number"], x["form"])
            elif x["kind"] == "printed" and x["form"] in {e["form"] for e in r["errata"]}:
                pair = ("left side", "right side") if "left side" in vals else ("printed", "derived")
                assert vals[pair[0]] != vals[pair[1]], (r["number"], x["form"])  # the erratum shows


def test_a_reading_within_the_papers_own_approximation_is_flagged(audit_records):
    """A reading of (12)'s ϕ that misses the approximate form by less than the term the paper drops
    (on the physical domain: the longitudinal one, 4e-5 rad against 8e-4 rad) is excluded by exact
    agreement, not by its physical size, and the report must say so."""
    r = next(r for r in audit_records if r["number"] == 12)
    size = float(r["approximations"][0]["max_abs_size"])
    for f in r["ocr_fixes"]:
        alt = f["alternative"]
        assert ("below_approximation" in alt) == (float(alt["max_abs_diff"]) < size), f["name"]
    assert {f["name"] for f in r["ocr_fixes"] if "below_approximation" in f["alternative"]} == {
        "yaw-longitudinal-cos-varphi"}
    assert "excluded algebraically, not physically" in _audit_md()


def test_a_failing_cross_check_leaves_the_equation_undetermined_and_is_named():
    from derive.audit import audit_record
    from derive.symbols import canonical_names
    from derive.equations import derivations
    from derive.paper import all_records

    rec = next(r for r in all_records() if r.number == 4)
    bad = {"check": "(4) something", "u": 1, "result": "fail", "cross_check": "wheel_is_square"}
    entry = audit_record(rec, derivations()[4], canonical_names(), {4: [bad]})
    assert entry["verdict"] == "undetermined" and "wheel_is_square" in entry["why_undetermined"]


def test_an_approximation_the_paper_does_not_state_is_the_verdict_with_its_size(audit_records):
    """(67) drops the pitch; the paper states only a plane road.  The verdict says so, and the record gives the
    size: the largest sampled |exact - printed| and, at the worked example, first the absolute size (the printed
    tan ψ 0.00765 against the exact 0.00908, ψ 0.44° against 0.52°), then the relative one (15.7 % low) with why it
    is large there (the dropped sin φ (x'_el - x'_er) against a small roll)."""
    r = next(r for r in audit_records if r["number"] == 67)
    assert r["verdict"] == "unstated-approximation"
    (a,) = r["approximations"]
    assert not a["stated"] and "plane road" in a["text"] and float(a["max_abs_size"]) > 0.01
    x = a["at_example"]
    assert (x["exact"], x["without"], x["difference"], x["relative_percent"]) == (
        "0.00907513", "0.00765306", "-0.00142", "-15.7")
    assert x["angle"] == {"latex": r"\psi", "exact_degrees": "0.52", "without_degrees": "0.4385",
                          "difference_degrees": "-0.0815"}
    assert "sin φ (x'_el - x'_er)" in a["relative_note"] and "ψ → 0" in a["relative_note"]
    section = _audit_md().split("\n## (67) ")[1].split("\n## (")[0]
    assert "`unstated-approximation`" in section.splitlines()[0] and "**not stated by the paper**" in section
    assert ("0.00765306 where the exact one gives 0.00907513, off by -0.00142 ($\\psi$ 0.4385° against 0.52°, off by "
            "-0.0815°); relative to the exact value -15.7 %") in section


def test_the_unstated_approximations_cite_the_nearby_remarks_and_both_sides(audit_records):
    """(12), (40), (67): each record cites the remarks a reader may take for a statement of the approximation
    (lines 176, 204, 847) and says why they are not; (40) says its exact φ*_z is the project's reading of line 576,
    and gives the size on both sides at the worked example (the right wheel's 11 times the left's)."""
    for n in (12, 40, 67):
        (a,) = next(r for r in audit_records if r["number"] == n)["approximations"]
        assert all(f"line {k}" in a["remarks"] for k in (176, 204, 847)), n
        assert "right" in a["at_example"], n
    (a,) = next(r for r in audit_records if r["number"] == 40)["approximations"]
    assert "project's reading" in a["reading"] and "line 576" in a["reading"] and "静止座標軸" in a["reading"]
    left, right = float(a["at_example"]["difference"]), float(a["at_example"]["right"]["difference"])
    assert left < 0 and right < 0 and abs(right) > 10 * abs(left)
    section = _audit_md().split("\n## (40) ")[1].split("\n## (")[0]
    assert "The exact φ*_z is the project's reading" in section and "on the right wheel (u = -1)" in section


def test_the_40_rate_note_says_differs_and_names_the_camber(audit_records):
    """The rate of the printed φ*_z differs from ω·z_r (either sign when the camber changes; it exceeds it only at a
    constant camber), and each measured fraction names the σ it was measured at: over (40)'s domain, and at a small
    camber, where it is of the order of σ² (below 0.1 %)."""
    r = next(r for r in audit_records if r["number"] == 40)
    assert "it differs from it by" in r["note"] and "of either sign where the camber changes" in r["note"]
    assert "With the camber constant it exceeds it" in r["note"]
    sizes = {e["check"].split(":")[0]: float(e["max_abs_diff"]) for e in r["evidence"]
             if e["check"].startswith("(40) camber constant") and e["u"] == 1}
    assert set(sizes) == {"(40) camber constant, -0.2 ≤ σ ≤ 0.2 rad", "(40) camber constant, -0.02 ≤ σ ≤ 0.02 rad"}
    assert sizes["(40) camber constant, -0.02 ≤ σ ≤ 0.02 rad"] < 1e-3 < sizes["(40) camber constant, -0.2 ≤ σ ≤ 0.2 rad"]


def test_a_stated_approximation_keeps_the_verdict_of_the_comparison():
    """The same (67) with its approximation marked as one the paper states: verified, the size still recorded."""
    from dataclasses import replace

    from derive.audit import audit_record
    from derive.symbols import canonical_names
    from derive.equations import derivations
    from derive.paper import all_records

    d = derivations()[67]
    stated = {k: replace(a, stated=True, text="test") for k, a in d.approximations.items()}
    rec = next(r for r in all_records() if r.number == 67)
    entry = audit_record(rec, replace(d, approximations=stated), canonical_names(), {})
    assert entry["verdict"] == "verified" and entry["approximations"][0]["stated"]


def test_the_report_lists_the_verdicts_in_the_vocabularys_order():
    import re

    from derive.audit import VERDICTS
    from derive.emit import TEMPLATES

    template = (TEMPLATES / "AUDIT.md.j2").read_text(encoding="utf-8")
    order = re.search(r"{% set order = \[(.*?)\] %}", template).group(1)
    assert tuple(re.findall(r'"([^"]+)"', order)) == VERDICTS
    assert set(EXPECTED.values()) <= set(VERDICTS)


def test_the_37_erratum_says_the_print_or_the_ocr_lost_the_prime_and_the_axis(audit_records):
    """J_W φ̈*_z for J'_W φ̈*_x in (37): the print, its damaged spelling repaired (ψ for φ, (T) for (r): fix 1), is
    (39)'s left side without the prime, two legible tokens that name other quantities, so the change is an erratum;
    the text cannot decide whether the typesetter or the OCR lost the prime and read x as z (the OCR damaged the next
    token of the same left side), and the record says so."""
    r = next(r for r in audit_records if r["number"] == 37)
    (e,) = r["errata"]
    assert e["origin"] == "the print or the OCR, undecided" and "next token of this left side" in e["ocr_possible"]
    assert "J_W is whole" not in e["explanation"] and "no glyph here is damaged" not in e["explanation"]
    fix = r["ocr_fixes"][0]
    assert fix["name"] == "left-side-angle" and fix["change"].endswith(r"'\\ddot{\\varphi}^*_{z(r)}'")
    assert r["printed_latex"]["inertia"] == r"J_W \ddot{\varphi}^*_{z(r)}" and e["corrected_latex"] == (
        r"J'_W \ddot{\varphi}^*_{x(r)}")
    assert "| (37) | inertia | the print or the OCR, undecided |" in _audit_md()


def test_errata_and_their_origins(audit_records):
    """Every erratum by equation and form, with its origin: a legible token of the print changed (J_W, z in (37); ψ
    for φ in (33), (34); σ for α in (52); the parentheses and brace of (38); the radical of (11)) where the OCR may
    have misread it is the print's or the OCR's, undecided; (11)'s Γ_K, (13) and (55)-(59) are the print's."""
    got = {(r["number"], e["form"]): e["origin"] for r in audit_records for e in r["errata"]}
    undecided, print_ = "the print or the OCR, undecided", "the print"
    assert got == {(11, "value"): undecided, (11, "Gamma_K"): print_, (13, "relation"): print_,
                   (33, "x"): undecided, (34, "relation"): undecided, (37, "inertia"): undecided,
                   (38, "C"): undecided, (52, "lhs"): undecided, **{(n, "lhs"): print_ for n in range(55, 60)}}
    for r in audit_records:
        if r["errata"]:
            assert r["verdict"] == "erratum", r["number"]


def test_a_balance_with_an_erratum_is_tabled_corrected_and_says_what_the_print_has(audit_records):
    """(52)'s X_r coefficient and (38)'s C term are tabled term by term as corrected (their comparisons pass), each
    changed piece beside what the print has (sin σ; the brace closed before cos θ_W)."""
    for number, form in ((52, "lhs"), (38, "C")):
        r = next(r for r in audit_records if r["number"] == number)
        assert r["terms"]["corrected"] == [form]
        summary = next(e for e in r["evidence"] if e["check"].startswith(f"({number}) term by term"))
        assert summary["result"] == "pass"
    rows = next(r for r in audit_records if r["number"] == 52)["terms"]["rows"]
    x_r = next(row for row in rows if row["symbol"] == "X_r")
    assert r"\sin \sigma \sin \lambda" in x_r["printed_as"] and r"\sin \alpha \sin \lambda" in x_r["printed"]
    assert all(not row["printed_as"] for row in rows if row["symbol"] != "X_r")
    c = next(row for row in next(r for r in audit_records if r["number"] == 38)["terms"]["rows"] if row["form"] == "C")
    assert [bool(p["printed_as"]) for p in c["products"]] == [False, True]
    assert "the erratum's correction; the print has" in _audit_md()


def test_a_definition_has_no_approximation():
    """A derivation is a definition (nothing to derive) or has a printed form that is the derived one with a term
    dropped, not both: (40), whose φ*_z drops the roll and pitch, is no definition, and the two are refused
    together."""
    from dataclasses import replace

    from derive.equations import derivations

    d = derivations()[40]
    assert d.approximations and not d.definition
    with pytest.raises(ValueError, match="a definition has nothing derived to approximate"):
        replace(d, definition=True)


def test_every_sampling_domain_has_its_unit(audit_records):
    """Each range of each record's sampling domains names its quantity's unit (the rates ḣ, σ̇ of (40)'s check
    included): no "?" in the report's domain lists."""
    unknown = [(r["number"], d["label"], g["name"]) for r in audit_records for d in r["domains"] for g in d["ranges"]
               if g["unit"] == "?"]
    assert not unknown
    section = _audit_md().split("\n## (40) ")[1].split("\n## (")[0]
    assert r"$\dot{h}$ ∈ [-1.0, 1.0] rad/s" in section and r"$\dot{\sigma}$ ∈ [-1.0, 1.0] rad/s" in section


def test_the_papers_own_notation_is_read_where_the_text_defines_it(audit_records, paper_text):
    """A spelling the text defines is the paper's notation, not OCR damage: the knuckle arm GH's l_U of (52), (53)
    (the list after (54), line 743; the table's l_U is the upper arm's), (43)'s running x_{(K)}, y_{(K)}, z_{(K)}
    (the subscript (K), line 210), the contact centre's x'_c, y'_c of (12), (14) (line 243) and the effective radius
    r_c of (13) (line 268).  Each is read at its line, whose words the record quotes verbatim, is shown needed, and
    is no OCR fix."""
    lines = paper_text.splitlines()
    got = {(r["number"], n["name"]): n for r in audit_records for n in r["notation"]}
    assert set(got) == {(12, "contact-centre-x"), (12, "contact-centre-y"), (13, "effective-radius"),
                        (14, "contact-centre-y"), (43, "running-x_K"), (43, "running-y_K"), (43, "running-z_K"),
                        (52, "knuckle-arm-length"), (53, "knuckle-arm-length")}
    for (number, name), n in got.items():
        assert n["quote"] in lines[n["line"] - 1] and n["necessary"], (number, name)
    assert {n["without_it_short"] for (number, _), n in got.items() if number in (52, 53)} == {"the comparison fails"}
    assert got[(52, "knuckle-arm-length")]["clash"].startswith("l_U, the upper arm")
    fixes = {(r["number"], f["name"]) for r in audit_records for f in r["ocr_fixes"]}
    assert not fixes & set(got)
    section = _audit_md().split("\n## (52) ")[1].split("\n## (")[0]
    assert "The paper's own notation, read as the text defines it" in section and "Line 743 of" in section


def test_the_44_prose_repair_is_evidence_with_the_other_reading(audit_records):
    """(44) rests on reading line 632's ξ' as ζ' where the spindle is meant: the record carries it as evidence, the
    reading giving (47)'s printed downward η', the other one-glyph reading (ξ' the spindle) giving minus it, upward,
    against '垂直下方'; the note quotes the line."""
    r = next(r for r in audit_records if r["number"] == 44)
    checks = {e["check"]: e["result"] for e in r["evidence"] if e["check"].startswith("(44) line 632")
              or e["check"].startswith("(44) the other reading")}
    assert len(checks) == 3 and set(checks.values()) == {"pass"}
    assert any("read with ξ' the spindle" in c and "upward against 垂直下方" in c for c in checks)
    assert "ξ' はホイール・スピンドル方向" in r["note"] and "point up" in r["note"]


def test_the_term_tables_say_what_each_column_holds(audit_records):
    """(54)'s Y_r row, identically 0 once sin² + cos² = 1 is used, is shown as 0 with what reduces it; the header of
    the coefficient tables says a couple's direction already carries the -u and a force's is in the side's own
    coordinates; each product row's comparisons say which is the arm factor's and which the direction factor's."""
    rows = next(r for r in audit_records if r["number"] == 54)["terms"]["rows"]
    y_r = next(row for row in rows if row["symbol"] == "Y_r")
    assert not y_r["printed"] and y_r["derived_latex"] == "0" and "reduces to 0 identically" in y_r["derived_note"]
    assert all("derived_note" not in row for row in rows if row["symbol"] != "Y_r")
    text = _audit_md()
    assert "a couple's f is minus u times its axis: the -u (the reaction, and the right side's left-handed axes) is " \
           "already in f" in text and "A force's f is its direction on the kingpin part in the side's own coordinates" in text
    products = sum(len(row["products"]) for n in (37, 38, 39)
                   for row in next(r for r in audit_records if r["number"] == n)["terms"]["rows"])
    assert text.count("| arm factor: pass (") == products


def test_worked_examples_take_the_tie_rods_cosines_as_a_unit_vector(audit_records):
    """(49)-(54) sample λ_I, μ_I, ν_I each on [-1, 1] (they enter linearly); a worked example takes them as one unit
    vector (where it has two of them, as two cosines of one).  (54)'s Y_r coefficient is 0 at a consistent geometry (α, σ those α_K gives), and the nonzero size of the
    wheel frame off the spindle is labelled as no state of the linkage."""
    seen = 0
    for r in audit_records:
        for x in r["examples"]:
            cos = [float(i["value"]) for i in x["inputs"] if i["name"] in ("lambda_I", "mu_I", "nu_I")]
            if cos:
                seen += 1
                squares = sum(c * c for c in cos)  # a part of the vector: the others can make it a unit vector
                assert abs(squares - 1) < 1e-3 if len(cos) == 3 else squares <= 1, (r["number"], cos)
    assert seen >= 6
    ev = {e["check"]: e["result"] for e in next(r for r in audit_records if r["number"] == 54)["evidence"]}
    assert ev["(54) Y_r's moment coefficient about z_K of the wheel frame (4) where α, σ are those α_K gives (a "
              "consistent geometry) = 0"] == "pass"
    assert any("no state of the linkage" in c and v == "measured" for c, v in ev.items())
