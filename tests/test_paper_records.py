"""The printed records are the paper's text verbatim, and every OCR fix is needed."""
import pytest

from derive.audit import run_audit
from derive.symbols import canonical_names
from derive.paper import CATEGORIES, FixError, all_records

RECORDS = all_records()


@pytest.mark.parametrize("record", RECORDS, ids=lambda r: f"eq{r.number}")
def test_blocks_are_verbatim_paper_text(record, paper_text):
    for block in record.blocks:
        assert block in paper_text, f"({record.number}) block is not a substring of the paper: {block[:80]!r}"


@pytest.mark.parametrize("record", RECORDS, ids=lambda r: f"eq{r.number}")
def test_block_carries_its_equation_number(record):
    assert f"({record.number})" in record.verbatim or f"\\tag{{{record.number}}}" in record.verbatim


@pytest.mark.parametrize("record", RECORDS, ids=lambda r: f"eq{r.number}")
def test_fix_counts_and_categories(record):
    for fix in record.fixes:
        assert fix.category in CATEGORIES
        assert fix.reason
    record.fixed_text()  # raises FixError if a count is wrong


def test_wrong_count_is_refused():
    from dataclasses import replace

    rec = next(r for r in RECORDS if r.fixes)
    bad = replace(rec, fixes=(replace(rec.fixes[0], count=rec.fixes[0].count + 1),))
    with pytest.raises(FixError):
        bad.fixed_text()


def test_every_fix_is_necessary(audit_records):
    fixes = [(r["number"], f) for r in audit_records for f in r["ocr_fixes"]]
    assert fixes, "expected OCR fixes in (1)-(7)"
    for number, fix in fixes:
        assert fix["necessary"], f"({number}) fix {fix['name']} is not necessary: {fix['without_it']}"


def test_forms_use_only_canonical_spellings():
    """An OCR spelling (e.g. the V of (3)) must not parse: it has to be repaired by a named fix."""
    from derive.paper.latex import LatexError, parse

    import re

    rec = next(r for r in RECORDS if r.number == 3)
    raw = re.search(r"\(m_V\) =(.*?)\$\$", rec.verbatim, flags=re.S).group(1)
    with pytest.raises(LatexError):
        parse(raw, canonical_names())


@pytest.mark.parametrize("record", RECORDS, ids=lambda r: f"eq{r.number}")
def test_blocks_are_at_their_paper_lines(record, paper_text):
    """Printed.lines is data: each block is exactly the paper file's line of that number."""
    lines = paper_text.splitlines()
    assert len(record.lines) == len(record.blocks)
    for n, block in zip(record.lines, record.blocks):
        assert lines[n - 1] == block, f"({record.number}) block is not line {n} of the paper: {block[:80]!r}"


def test_a_wrong_line_number_is_caught(paper_text):
    rec = next(r for r in RECORDS if r.number == 12)
    assert paper_text.splitlines()[rec.lines[0]] != rec.blocks[0]  # the next line is not the block


def test_every_fix_says_how_else_its_text_reads():
    """An alternative reading, or the kind of pure transcription damage and in words why it has no other reading
    (never only that the symbol table has no row spelled so: that is what a parse failure says)."""
    from derive.paper import TRANSCRIPTION

    for record in RECORDS:
        for fix in record.fixes:
            assert fix.alternative_reading, f"({record.number}) {fix.name}"
            assert fix.has_alternative != fix.alternative_reading.startswith("none:"), (record.number, fix.name)
            assert fix.has_alternative != (fix.transcription in TRANSCRIPTION), (record.number, fix.name)
            assert fix.has_alternative or ("no row" not in fix.alternative_reading
                                           and "recorded OCR spelling" not in fix.alternative_reading), (
                record.number, fix.name)
            if fix.has_alternative and not fix.label_as:  # the reading is applied where the fix is, as often (a
                # label read as another quantity keeps the text: its right side is set against that quantity)
                record.fixed_text(alternative=fix.name)


def test_a_fix_with_neither_an_alternative_nor_a_kind_of_transcription_is_refused():
    from derive.paper import OcrFix

    with pytest.raises(ValueError, match="alternative reading or is pure transcription"):
        OcrFix(name="x", category="glyph", old="a", new="b", count=1, reason="r", alternative_reading="none: why")
    with pytest.raises(ValueError, match="not one of"):
        OcrFix(name="x", category="glyph", old="a", new="b", count=1, reason="r", alternative_reading="none: why",
               transcription="unreadable")
    with pytest.raises(ValueError, match="alternative reading or is pure transcription"):
        OcrFix(name="x", category="glyph", old="a", new="b", count=1, reason="r", alternative="c",
               alternative_reading="c", transcription="spelling")


def test_an_alternative_reading_that_does_not_parse_is_refused_not_counted():
    """A reading substituted for a fix must be an expression: one that does not parse is a defect of the record,
    never evidence."""
    from dataclasses import replace

    from derive.audit import audit_record
    from derive.symbols import canonical_names
    from derive.equations import derivations

    rec = next(r for r in RECORDS if r.number == 14)
    bad = replace(rec.fixes[0], alternative=r"\dot{\theta} \cos \nosuchsymbol")
    with pytest.raises(ValueError, match="its alternative reading does not parse"):
        audit_record(replace(rec, fixes=(bad,) + rec.fixes[1:]), derivations()[14], canonical_names(), {})


def test_alternative_readings_fail_with_a_recorded_size(audit_records):
    """Substituting each fix's alternative reading makes the comparison fail, by a recorded size, with
    a counterexample, unit and domain; a fix without one is pure transcription damage of the kind it names, and
    without it the text does not parse or the form is not found."""
    by_number = {r.number: r for r in RECORDS}
    for r in audit_records:
        if r.get("lost"):  # a lost equation (derive.paper.Lost) has no printed text to fix
            continue
        fixes = {f.name: f for f in by_number[r["number"]].fixes}
        for f in r["ocr_fixes"]:
            alt = f["alternative"]
            if fixes[f["name"]].dimensional:  # the other placement substituted, excluded by units alone
                assert alt["kind"] == "transcription" and alt["transcription"] == "delimiter", (r["number"], f["name"])
                assert alt["dimensional"].startswith("the other placement adds ") and " to " in alt["dimensional"]
                assert "max_abs_diff" not in alt  # no physical-looking size
            elif fixes[f["name"]].has_alternative:
                assert alt["kind"] == "alternative-fails", (r["number"], f["name"], alt)
                assert float(alt["max_abs_diff"]) > 1e-12
                assert alt["counterexample"] and alt["unit"] != "?" and alt["domain"]
                assert any(e["result"] == "fail" for e in alt["evidence"])
            else:
                assert alt["kind"] == "transcription" and alt["transcription"] == fixes[f["name"]].transcription
                assert alt["without_it"] in ("the text does not parse", "the form is not found"), (r["number"], f["name"])
                assert f["without_it"].startswith(("LatexError", "ValueError")), f["without_it"]


def test_the_transcription_fixes_and_the_alternatives_are_counted(audit_records):
    """120 fixes (the paper's own notation and the errata apart, not counted): 15 with an alternative reading that
    fails ((39)'s M_{Wz(x)} read as the text after (40) lists it and its ν_{Mϕ(x)} as the xyz cosine of (47), (38)'s
    damaged axis read as z, (41)'s products paired the other way, the labels of (28), (31) read as other
    quantities, among them), 105 pure transcription damage by kind, the brackets of (36)-(39) among them as delimiter
    damage whose other placements units alone exclude; the report's table gives the same counts."""
    from collections import Counter

    alts = [f["alternative"] for r in audit_records for f in r["ocr_fixes"]]
    kinds = Counter(a["transcription"] if a["kind"] == "transcription" else a["kind"] for a in alts)
    assert kinds == {"alternative-fails": 15, "spelling": 68, "layout": 22, "label": 7, "delimiter": 7, "lost-text": 1}
    failing = {(r["number"], f["name"]) for r in audit_records for f in r["ocr_fixes"]
               if f["alternative"]["kind"] == "alternative-fails"}
    assert {(39, "spindle-moment-z"), (39, "gyro-rolling-cosine-z"), (38, "left-side-angle-y"),
            (41, "first-product-xi-zeta"), (41, "second-product-zeta-xi")} <= failing
    dimensional = {(r["number"], f["name"]) for r in audit_records for f in r["ocr_fixes"]
                   if f["alternative"].get("dimensional")}
    assert dimensional == {(36, "lost-closing-parenthesis"), (37, "N-term-closing-brace"), (38, "C-term-early-brace"),
                           (39, "C-term-closing-bracket"), (39, "R-term-closing-brace"), (39, "S_C-term-closing-brace")}
    from derive.emit import GENERATED

    text = (GENERATED / "AUDIT.md").read_text(encoding="utf-8")
    assert "| an alternative reading substituted, and the comparison fails | 15 |" in text
    assert "unreadable" not in text


def test_7_row_major_fails_numerically_not_by_shape(audit_records):
    r = next(r for r in audit_records if r["number"] == 7)
    (fix,) = r["ocr_fixes"]
    alt = fix["alternative"]
    assert alt["kind"] == "alternative-fails"
    assert all(e["method"] == "numeric" for e in alt["evidence"])  # a 3x3 compared, not a shape error
    assert float(alt["max_abs_diff"]) > 0.1


def test_an_alternative_that_matches_makes_the_fix_unproven():
    """If the alternative reading were what the fix writes, the fix would not be shown necessary."""
    from dataclasses import replace

    from derive.audit import audit_record
    from derive.equations import derivations

    rec = next(r for r in RECORDS if r.number == 14)
    same = replace(rec.fixes[0], alternative=rec.fixes[0].new)
    entry = audit_record(replace(rec, fixes=(same,) + rec.fixes[1:]), derivations()[14], canonical_names(), {})
    first = entry["ocr_fixes"][0]
    assert first["alternative"]["kind"] == "alternative-matches" and not first["necessary"]


def test_12_phi_readings_are_the_two_angles():
    """The bare ϕ of (12), (14) is read as the other of ψ / φ: the table maps \\phi to roll ψ."""
    from derive.symbols import BY_NAME

    assert r"\phi" in BY_NAME["psi"].ocr_spellings
    rec = next(r for r in RECORDS if r.number == 12)
    alts = {f.name: f.alternative for f in rec.fixes}
    assert r"\psi" in alts["yaw-longitudinal-cos-varphi"] and r"\varphi" in alts["yaw-lateral-cos-psi"]


def test_record_modules_are_discovered(tmp_path, monkeypatch):
    """A new module with RECORDS in derive/paper is found without an edit elsewhere; a number
    claimed twice is refused."""
    import sys

    import derive.paper as paper

    assert {"frames", "geometry"} <= set(paper.record_modules())
    (tmp_path / "zz_extra.py").write_text(
        "from derive.paper import Printed\n"
        "RECORDS = (Printed(number=999, verdict='verified', title='t', blocks=('x (999)',), lines=(1,), forms=()),)\n",
        encoding="utf-8")
    monkeypatch.setattr(paper, "__path__", list(paper.__path__) + [str(tmp_path)])
    try:
        assert [r.number for r in paper.all_records()][-1] == 999
        (tmp_path / "zz_extra.py").write_text(
            "from derive.paper.frames import EQ1\nRECORDS = (EQ1,)\n", encoding="utf-8")
        sys.modules.pop("derive.paper.zz_extra", None)
        with pytest.raises(ValueError, match=r"duplicate equation number \(1\).*frames and zz_extra"):
            paper.all_records()
    finally:
        sys.modules.pop("derive.paper.zz_extra", None)


def test_lines_must_match_blocks():
    from derive.paper import Printed

    with pytest.raises(ValueError, match="line numbers"):
        Printed(number=1, verdict="verified", title="t", blocks=("a", "b"), lines=(1,), forms=())


def test_a_record_left_out_of_its_modules_RECORDS_is_refused(monkeypatch):
    import derive.paper.geometry as geometry_records
    from derive.paper import all_records as discover

    monkeypatch.setattr(geometry_records, "RECORDS", geometry_records.RECORDS[:-1])
    with pytest.raises(ValueError, match=r"defines records of \[22\] that its RECORDS does not list"):
        discover()


def test_an_ocr_fix_repairs_text_that_does_not_read(audit_records):
    """The rule that tells an OCR fix from an erratum: a fix repairs text that does not read as it stands, so
    without it the text does not parse, or the form is not found (a layout fix excepted: a display broken over lines
    or printed as one column is damage whatever its pieces read as).  A change of a legible, well-formed printed form
    (without it the comparison merely fails; its alternative reading is the text as printed) is an erratum."""
    by_number = {r.number: r for r in RECORDS}
    for r in audit_records:
        for f in r["ocr_fixes"]:
            fix = next(x for x in by_number[r["number"]].fixes if x.name == f["name"])
            assert not (fix.alternative and fix.alternative == fix.old), (r["number"], f["name"])
            if f["category"] != "layout":
                assert f["alternative"]["without_it"] != "the comparison fails", (r["number"], f["name"])


def test_the_lost_pages_basis_is_counted_from_the_text(paper_text, audit_records):
    """(45), (46): the basis of 'at least a page is lost' is stated and holds in the OCR text: the table of contents
    sets §4.2 on pp. 18-21 and §4.3 on pp. 21-24, the sections' characters (whitespace apart) are the counts stated,
    line 843 says the gyro moments' diagrams were given; and the reconstruction's evidence is named as the
    cross-checks against the printed (44), (47), not its agreement with the derivation it was written from."""
    from derive.paper.gyro import EQ45, SECTION_LINES

    lines = paper_text.split("\n")
    assert lines[45].split()[-1] == "18" and lines[46].split()[-1] == "21" and lines[46].startswith("4・3")
    for name, n in SECTION_LINES.items():
        assert lines[n - 1].startswith(name), name

    def chars(a, b):
        return len("".join("".join(lines[a - 1:b - 1]).split()))

    starts = sorted(SECTION_LINES.values())
    counts = [chars(a, b) for a, b in zip(starts, starts[1:])]
    for c in counts:
        assert str(c) in EQ45.basis, c
    assert counts[1] < counts[2] * 2 / 3  # §4.2, two pages whole and more, holds less than two of §4.3's three pages
    assert "ジャイロモーメントを計算し、その図表を与えた" in lines[842] and "line 843" in EQ45.basis
    for r in (r for r in audit_records if r["number"] in (45, 46)):
        assert r["basis"] == EQ45.basis and EQ45.basis in r["note"]
        assert "cross-checks against the printed text that survives" in r["note"]
        assert "shows only that they were written from it" in r["note"]


def test_roll_gyro_moment_cites_the_printed_44_first():
    """The kernel of the lost (45), (46) cites the printed law (44) first, then the lost numbers."""
    from derive.kernels import SPECS

    spec = next(k for k in SPECS if k.name == "roll_gyro_moment")
    assert spec.equations == (44, 45, 46)


def test_a_label_that_reads_as_another_quantity_is_tested_against_it(audit_records):
    """A label names the quantity its right side is claimed to equal: (28)'s damaged Δ_v read as Δ_u and (31)'s
    x'_{e''}(r) read as E''' are set against the derivations of (27) and (32), and fail; the labels kept as pure
    transcription say why their text reads as no other quantity, not that the comparison ignores them."""
    by = {(r["number"], f["name"]): f["alternative"] for r in audit_records for f in r["ocr_fixes"]}
    for key, other in (((28, "deformation-Delta_v"), 27), ((31, "point-E2-left-side"), 32)):
        alt = by[key]
        assert alt["kind"] == "alternative-fails" and f"= derived of ({other})" in alt["check"], key
        assert float(alt["max_abs_diff"]) > 1e-3 and alt["unit"] == "m", key
    labels = [a for a in by.values() if a.get("transcription") == "label"]
    assert len(labels) == 7 and all("reads as no other quantity" in a["reading"] or "names nothing" in a["reading"]
                                    for a in labels)
    assert not any("reads the right side only" in a["reading"] or "reads the right side only" in a.get("means", "")
                   for a in by.values())


def test_a_label_read_as_its_own_quantity_is_an_alternative_that_matches():
    """The label test can fail: (28)'s label read as (28)'s own quantity matches, and the fix is then unproven."""
    from dataclasses import replace

    from derive.audit import audit_record
    from derive.equations import derivations

    rec = next(r for r in RECORDS if r.number == 28)
    fixes = tuple(replace(f, label_as=28) if f.name == "deformation-Delta_v" else f for f in rec.fixes)
    derived = derivations()
    entry = audit_record(replace(rec, fixes=fixes), derived[28], canonical_names(), {}, others=derived)
    fix = next(f for f in entry["ocr_fixes"] if f["name"] == "deformation-Delta_v")
    assert fix["alternative"]["kind"] == "alternative-matches" and not fix["necessary"]


def test_a_dimensional_exclusion_needs_unlike_units():
    """A bracket fix marked dimensional whose other placement adds no unlike units is refused: (41)'s products are
    no bracket, and a bracket of like units is not excluded by units alone."""
    from dataclasses import replace

    from derive.audit import audit_record
    from derive.equations import derivations
    from derive.paper import rewrite

    rec = next(r for r in RECORDS if r.number == 36)
    fix = next(f for f in rec.fixes if f.name == "lost-closing-parenthesis")
    same = replace(fix, alternative_transform=rewrite((fix.old, fix.new)))  # the "other" placement is the fix itself
    with pytest.raises(ValueError, match="adds no quantities of unlike units"):
        audit_record(replace(rec, fixes=tuple(same if f is fix else f for f in rec.fixes)), derivations()[36],
                     canonical_names(), {})
