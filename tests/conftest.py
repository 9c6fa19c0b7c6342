"""Shared fixtures.

The paper's OCR text is not part of the project: tests that read it find it
through FRONTWHEEL_PAPER (default: ../shared/paper/irie-ueda-1967.txt beside
the repository).  Where it is absent they skip with the reason, except under
CI=true, where they fail.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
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


# The background derivation of tests/test_generated.py (its fixture ``seed_run``): (process, output directory).
SEED_RUN = pytest.StashKey[tuple]()


def _other_seed():
    """A hash seed other than this process's (so the subprocess really hashes differently)."""
    return "4242" if os.environ.get("PYTHONHASHSEED") != "4242" else "1"


def pytest_collection_modifyitems(session, config, items):
    """Where the determinism test is selected, start its derivation now, in the background: one process
    (FRONTWHEEL_DERIVE_JOBS=1) under another hash seed, on the core the test session leaves free."""
    if not any("test_generated.py::test_byte_identical" in item.nodeid for item in items):
        return
    out_dir = Path(tempfile.mkdtemp(prefix="frontwheel-seed-"))
    env = dict(os.environ, PYTHONHASHSEED=_other_seed(), FRONTWHEEL_DERIVE_JOBS="1")
    proc = subprocess.Popen([sys.executable, "-m", "derive", "--out", str(out_dir)], cwd=ROOT, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    config.stash[SEED_RUN] = (proc, out_dir)


def pytest_unconfigure(config):
    run = config.stash.get(SEED_RUN, None)
    if run is not None:
        if run[0].poll() is None:
            run[0].kill()
            run[0].communicate()
        shutil.rmtree(run[1], ignore_errors=True)
