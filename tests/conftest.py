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


# The session's one derivation (fixture ``derive_run``), started in the background at collection:
# (process, pickle file it writes).
SESSION_RUN = pytest.StashKey[tuple]()

# What the background session derivation runs: run_audit() on the machine's cores (as in process: the
# environment and so the hash seed are this session's), then emit.render; both pickled to argv[1].
_SESSION_SCRIPT = """
import pickle, sys
from derive import emit
from derive.audit import run_audit
records = run_audit()
files = emit.render(records)
with open(sys.argv[1], "wb") as f:
    pickle.dump((records, files), f, protocol=pickle.HIGHEST_PROTOCOL)
"""


@pytest.fixture(scope="session")
def derive_run(request):
    """One derivation for the whole session: the audit records and the files ``python -m derive`` would
    write from them ({name: text}).  The freshness, audit and registry tests all read this one run.
    Where the session collected tests that use it, it was started at collection in a subprocess of this
    interpreter, environment and working tree (conftest.pytest_collection_modifyitems), so that it runs
    beside the tests that do not need it; here it is waited for.  Otherwise it is derived here."""
    run = request.config.stash.get(SESSION_RUN, None)
    if run is None:
        from derive import emit
        from derive.audit import run_audit

        records = run_audit()
        return records, emit.render(records)
    proc, path = run
    _, err = proc.communicate(timeout=1800)
    assert proc.returncode == 0, f"the session's derivation failed:\n{err}"
    import pickle

    with open(path, "rb") as f:
        return pickle.load(f)


@pytest.fixture(scope="session")
def audit_records(derive_run):
    return derive_run[0]


@pytest.fixture(autouse=True)
def _derive_submodules_as_imported():
    """After each test, every loaded ``derive`` submodule is its parent's attribute again.  A test that
    re-imports part of the package (test_specs: derive.checks afresh, then sys.modules restored) leaves the
    parent's attribute on the fresh copy, so ``import derive.checks as checks`` in a later test would patch
    a module that the rest of the package does not use; the tests' order (conftest puts the modules that
    read the session's derivation last) must not decide whether a check can fail."""
    yield
    for name, module in list(sys.modules.items()):
        if name.startswith("derive.") and module is not None:
            parent = sys.modules.get(name.rpartition(".")[0])
            attr = name.rpartition(".")[2]
            current = getattr(parent, attr, module) if parent is not None else module
            # only where the attribute is another copy of the module (a package may export a function under
            # a submodule's name: derive.emit's templates, derive.model's decorators)
            if current is not module and getattr(current, "__name__", None) == name and type(current) is type(module):
                setattr(parent, attr, module)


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


def _uses_derive_run(item) -> bool:
    return "derive_run" in getattr(item, "fixturenames", ())


# A background derivation runs at a lower priority (POSIX nice 10, set by the child itself), so that the tests,
# whose process is the session's critical path, keep their core and the derivations take the time left over.
_NICE = "import os\nif hasattr(os, 'nice'):\n    os.nice(10)\n"


def pytest_collection_modifyitems(session, config, items):
    """Start the derivations the selected tests need now, in the background, so that they run while the
    tests that need neither run:

    - the session's one derivation (fixture ``derive_run``), as ``run_audit()`` would run in process;
    - where the determinism test is selected, its derivation: one process (FRONTWHEEL_DERIVE_JOBS=1)
      under another hash seed.

    The modules with a test that reads the session's derivation run last (each module whole, in its own
    order), so that the others do not wait for it."""
    if any(_uses_derive_run(item) for item in items):
        waiting = {getattr(item, "module", None) for item in items if _uses_derive_run(item)}
        late = [getattr(i, "module", None) in waiting for i in items]
        items[:] = [i for i, w in zip(items, late) if not w] + [i for i, w in zip(items, late) if w]
        fd, path = tempfile.mkstemp(prefix="frontwheel-session-", suffix=".pickle")
        os.close(fd)
        proc = subprocess.Popen([sys.executable, "-c", _NICE + _SESSION_SCRIPT, path], cwd=ROOT,
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        config.stash[SESSION_RUN] = (proc, path)
    if not any("test_generated.py::test_byte_identical" in item.nodeid for item in items):
        return
    out_dir = Path(tempfile.mkdtemp(prefix="frontwheel-seed-"))
    env = dict(os.environ, PYTHONHASHSEED=_other_seed(), FRONTWHEEL_DERIVE_JOBS="1")
    run = _NICE + "import runpy\nrunpy.run_module('derive', run_name='__main__', alter_sys=True)\n"  # as -m does
    proc = subprocess.Popen([sys.executable, "-c", run, "--out", str(out_dir)], cwd=ROOT, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    config.stash[SEED_RUN] = (proc, out_dir)


def pytest_unconfigure(config):
    session = config.stash.get(SESSION_RUN, None)
    if session is not None:
        if session[0].poll() is None:
            session[0].kill()
        session[0].communicate()
        Path(session[1]).unlink(missing_ok=True)
    run = config.stash.get(SEED_RUN, None)
    if run is not None:
        if run[0].poll() is None:
            run[0].kill()
            run[0].communicate()
        shutil.rmtree(run[1], ignore_errors=True)
