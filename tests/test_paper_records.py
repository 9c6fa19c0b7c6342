"""The printed records are the paper's text verbatim, and every OCR fix is needed."""
import pytest

from derive.audit import canonical_names, run_audit
from derive.paper import CATEGORIES, FixError, all_records

RECORDS = all_records()


@pytest.mark.parametrize("record", RECORDS, ids=lambda r: f"eq{r.number}")
def test_blocks_are_verbatim_paper_text(record, paper_text):
    for block in record.blocks:
        assert block in paper_text, f"({record.number}) block is not a substring of the paper: {block[:80]!r}"


@pytest.mark.parametrize("record", RECORDS, ids=lambda r: f"eq{r.number}")
def test_block_carries_its_equation_number(record):
    assert f"({record.number})" in record.verbatim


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
