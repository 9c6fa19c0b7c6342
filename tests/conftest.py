"""Shared fixtures.

The paper's OCR text is not part of the project: tests that read it find it
through FRONTWHEEL_PAPER (default: ../shared/paper/irie-ueda-1967.txt beside
the repository).  Where it is absent they skip with the reason, except under
CI=true, where they fail.
"""
from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PAPER_DEFAULT = ROOT.parent / "shared" / "paper" / "irie-ueda-1967.txt"


@pytest.fixture(scope="session")
def paper_text() -> str:
    path = Path(os.environ.get("FRONTWHEEL_PAPER", PAPER_DEFAULT))
    if not path.is_file():
        msg = f"paper OCR text not found at {path} (set FRONTWHEEL_PAPER to its path)"
        if os.environ.get("CI") == "true":
            pytest.fail(msg)
        pytest.skip(msg)
    return path.read_text(encoding="utf-8")


@pytest.fixture(scope="session")
def derive_run():
    """One derivation for the whole session, in this process: the audit records and the files
    ``python -m derive`` would write from them ({name: text}).  The freshness, audit and registry
    tests all read this one run."""
    from derive import emit
    from derive.audit import run_audit

    records = run_audit()
    return records, emit.render(records)


@pytest.fixture(scope="session")
def audit_records(derive_run):
    return derive_run[0]


def pytest_addoption(parser):
    parser.addoption("--update-golden", action="store_true", default=False,
                     help="rewrite tests/golden/ from the toy kernel specs (tests/test_emit_golden.py)")


@pytest.fixture(scope="session")
def update_golden(request) -> bool:
    return request.config.getoption("--update-golden")
