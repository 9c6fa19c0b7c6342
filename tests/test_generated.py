"""generated/ is fresh, `python -m derive --check` catches staleness, and derivation is deterministic."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

from derive import emit

ROOT = Path(__file__).resolve().parents[1]


def run_derive(*args, env_extra=None):
    env = dict(os.environ, **(env_extra or {}))
    return subprocess.Popen([sys.executable, "-m", "derive", *args], cwd=ROOT, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


@pytest.fixture(scope="module")
def two_runs(tmp_path_factory):
    """`python -m derive` twice, concurrently, under different hash seeds."""
    dirs = [tmp_path_factory.mktemp(f"seed{s}") for s in (1, 4242)]
    procs = [run_derive("--out", str(d), env_extra={"PYTHONHASHSEED": str(s)}) for d, s in zip(dirs, (1, 4242))]
    for p in procs:
        out, err = p.communicate(timeout=600)
        assert p.returncode == 0, err
    return dirs


def test_byte_identical_across_hash_seeds(two_runs):
    a, b = two_runs
    names = sorted(p.name for p in a.iterdir())
    assert names == sorted(p.name for p in b.iterdir())
    assert names == sorted([*emit.ARTEFACTS, "audit.json"])
    for name in names:
        assert (a / name).read_bytes() == (b / name).read_bytes(), f"{name} differs between hash seeds"


def test_checked_in_generated_is_what_derive_writes(two_runs):
    fresh = two_runs[0]
    for p in sorted(fresh.iterdir()):
        assert (emit.GENERATED / p.name).read_bytes() == p.read_bytes(), (
            f"generated/{p.name} is stale: run `make derive`")


def test_check_fails_with_a_diff_when_stale(two_runs, tmp_path):
    for p in two_runs[0].iterdir():
        (tmp_path / p.name).write_bytes(p.read_bytes())
    ok = run_derive("--check", "--out", str(tmp_path))
    out, err = ok.communicate(timeout=600)
    assert ok.returncode == 0, err
    target = tmp_path / "frontwheel_kernels.h"
    target.write_text(target.read_text().replace("road_frame", "road_frame_edited", 1))
    stale = run_derive("--check", "--out", str(tmp_path))
    out, err = stale.communicate(timeout=600)
    assert stale.returncode == 1
    assert "road_frame_edited" in out and "---" in out and "stale" in err


def test_generated_files_carry_a_banner_without_version_or_date():
    for name, template in emit.ARTEFACTS.items():
        text = (emit.GENERATED / name).read_text(encoding="utf-8")
        head = "\n".join(text.splitlines()[:2])
        assert f"derive/templates/{template}" in head and "do not edit" in head
        import re

        assert not re.search(r"\b(19|20)\d\d-\d\d-\d\d\b", text), f"{name} carries a date"
        assert "sympy" not in head.lower()


def test_sympy_is_pinned_exactly():
    import sympy

    text = (ROOT / "pyproject.toml").read_text()
    assert '"sympy==1.14.0"' in text
    assert sympy.__version__ == "1.14.0"


def test_installed_package_was_built_from_this_generated():
    """pytest imports the installed frontwheel: it must be built from the generated/ under test
    (`make test` reinstalls when generated/ changes)."""
    import frontwheel._generated as g

    installed = Path(g.__file__).parent
    for name in ("frontwheel_kernels.c", "frontwheel_ufuncs.c", "numpy_kernels.py", "registry.py"):
        assert (installed / name).read_bytes() == (emit.GENERATED / name).read_bytes(), (
            f"the installed {name} is not generated/{name}: reinstall (make test does)")
