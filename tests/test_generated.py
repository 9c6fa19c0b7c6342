"""generated/ is fresh, `python -m derive --check` catches staleness, and derivation is deterministic."""
import os
from pathlib import Path

import pytest

import conftest
from derive import emit

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def seed_run(request):
    """`python -m derive --out DIR` under another hash seed and in one process (the session's run audits on
    several: the output must depend on neither).  Started in the background when the session collected this
    module's tests (conftest.py), so that it runs on the second core while the other tests run; here it is
    waited for.  Returns the directory it wrote."""
    proc, out_dir = request.config.stash[conftest.SEED_RUN]
    out, err = proc.communicate(timeout=900)
    assert proc.returncode == 0, err
    return out_dir


def test_checked_in_generated_is_what_derive_writes(derive_run):
    files = derive_run[1]
    assert sorted(files) == sorted([*emit.ARTEFACTS, "audit.json"])
    for name, text in sorted(files.items()):
        assert (emit.GENERATED / name).read_text(encoding="utf-8") == text, f"generated/{name} is stale: run `make derive`"
    extra = [p.name for p in emit.GENERATED.iterdir() if p.is_file() and p.name not in files]
    assert not extra, f"generated/ holds files derive does not write: {extra}"


def test_audit_uses_the_cores_unless_told(monkeypatch):
    from derive.audit import audit_jobs

    monkeypatch.delenv("FRONTWHEEL_DERIVE_JOBS", raising=False)
    assert audit_jobs(None, 22) == min(22, os.cpu_count() or 1)
    assert audit_jobs(5, 2) == 2 and audit_jobs(0, 22) == 1
    monkeypatch.setenv("FRONTWHEEL_DERIVE_JOBS", "1")
    assert audit_jobs(None, 22) == 1


def test_byte_identical_across_hash_seeds_and_process_counts(seed_run, derive_run):
    fresh = seed_run
    names = sorted(p.name for p in fresh.iterdir())
    assert names == sorted(derive_run[1])
    for name in names:
        assert (fresh / name).read_bytes() == derive_run[1][name].encode("utf-8"), f"{name} differs between hash seeds"


def test_check_fails_with_a_diff_when_stale(derive_run, tmp_path, capsys):
    """`python -m derive --check` against a copy of generated/ with one edit: exit 1 with the diff (the command
    line in process, given the session's records and their rendering rather than deriving and rendering
    them again: the rendering itself is the freshness test's)."""
    from derive.__main__ import main

    for name, text in derive_run[1].items():
        (tmp_path / name).write_text(text, encoding="utf-8")
    target = tmp_path / "frontwheel_kernels.h"
    target.write_text(target.read_text(encoding="utf-8").replace("road_frame", "road_frame_edited", 1), encoding="utf-8")
    code = main(["--check", "--out", str(tmp_path)], records=derive_run[0], files=derive_run[1])
    out, err = capsys.readouterr()
    assert code == 1, err
    assert "road_frame_edited" in out and "---" in out and "stale" in err
    assert "1 file(s) differ" in err
    target.write_text(derive_run[1]["frontwheel_kernels.h"], encoding="utf-8")
    assert main(["--check", "--out", str(tmp_path)], records=derive_run[0], files=derive_run[1]) == 0
    assert "is fresh" in capsys.readouterr().out


def test_check_passes_on_what_derive_writes(derive_run, tmp_path):
    """`--check` itself, in process, on a directory holding exactly what derive writes."""
    for name, text in derive_run[1].items():
        (tmp_path / name).write_text(text, encoding="utf-8")
    assert emit.stale(derive_run[1], tmp_path) == []
    (tmp_path / "extra.txt").write_text("x")
    assert emit.stale(derive_run[1], tmp_path) == ["generated/extra.txt: not written by derive (remove it)\n"]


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


def test_write_leaves_unchanged_files_alone(derive_run, tmp_path):
    """`make derive` rewrites only what changed, so the package is not rebuilt after a no-op derive."""
    files = derive_run[1]
    assert sorted(emit.write(files, tmp_path)) == sorted(files)
    stamp = {n: (tmp_path / n).stat().st_mtime_ns for n in files}
    (tmp_path / "registry.py").write_text("edited", encoding="utf-8")
    os.utime(tmp_path / "registry.py", ns=(1, 1))
    assert emit.write(files, tmp_path) == ["registry.py"]
    assert all((tmp_path / n).stat().st_mtime_ns == stamp[n] for n in files if n != "registry.py")
    assert (tmp_path / "registry.py").read_text(encoding="utf-8") == files["registry.py"]
