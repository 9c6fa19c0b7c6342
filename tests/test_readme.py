"""The README's code: every Python block runs on its own in a fresh interpreter, as a user would paste it (and
prints what the README says it prints); the walk-through of adding an equation shows the code as it is in the
project."""
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]


# Sections whose Python blocks are excerpts of the project's source (checked against it below), not programs.
EXCERPTS = ("Adding an equation",)
# What a block is changed by before it runs, and why: (section, old, new).
SMALLER = {"Sweeps larger than memory: dask": (("n = 10_000", "n = 100"), ("chunks=100", "chunks=10"))}  # 10^4 states


def python_blocks():
    """(section, code, the text block right after it or None) for every Python block of the README outside the
    excerpts, in order."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    out = []
    for part in re.split(r"\n(?=##+ )", readme):
        title = part.split("\n", 1)[0].lstrip("# ").strip()
        if title.startswith(EXCERPTS):
            continue
        for m in re.finditer(r"```python\n(.*?)```(?:\s*(?:\n[^`\n]*)*?\n```text\n(.*?)```)?", part, flags=re.S):
            out.append((title, m.group(1), m.group(2)))
    return out


BLOCKS = python_blocks()


@pytest.mark.parametrize("section,code,shown", BLOCKS, ids=[f"{t}-{k}" for k, (t, _, _) in enumerate(BLOCKS)])
def test_every_python_block_runs_on_its_own(section, code, shown, tmp_path):
    """Each block in a fresh interpreter, in an empty directory, with nothing imported for it: a block that
    leans on an earlier one (np, g, st) fails here.  Where a text block follows it, that is what it prints."""
    for old, new in SMALLER.get(section, ()):
        assert old in code, (section, old)
        code = code.replace(old, new)
    try:
        import dask  # noqa: F401
    except ImportError:  # pragma: no cover - the extra is installed by `make test`
        if "dask" in code and os.environ.get("CI") != "true":
            pytest.skip("dask (the dask extra) is missing: pip install 'frontwheel[dask]'")
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
    env.update(PYTHONPATH=os.environ.get("PYTHONPATH", ""), PYTHONHASHSEED="0")
    res = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True,
                         timeout=300)
    assert res.returncode == 0, f"README block in {section!r} fails on its own:\n{res.stderr}"
    assert not res.stderr, f"README block in {section!r} writes to standard error:\n{res.stderr}"
    if shown is not None:
        assert res.stdout == shown


def test_the_blocks_are_found():
    """The README's runnable blocks (a change of the block syntax must not silently run none of them)."""
    sections = [t for t, _, _ in BLOCKS]
    for title in ("A short tour", "Worked example", "Sweeps larger than memory: dask", "Loads in every member"):
        assert any(t.startswith(title) for t in sections), title
    assert sum(shown is not None for _, _, shown in BLOCKS) >= 1


def _normalise(text):
    return " ".join(text.split())


def test_adding_an_equation_shows_real_code():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    section = readme.split("## Adding an equation", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```python\n(.*?)```", section, flags=re.S)
    assert len(blocks) >= 5
    source = _normalise("\n".join(p.read_text(encoding="utf-8") for p in sorted((ROOT / "derive").rglob("*.py"))))
    source += _normalise((ROOT / "tests" / "test_audit.py").read_text(encoding="utf-8"))
    for block in blocks:
        # a block is shown as it stands in the source, but for elisions ("...") and trailing comments
        for chunk in re.split(r"\.\.\.|#[^\n]*", block):
            chunk = _normalise(chunk).strip(" ,)")
            if len(chunk) > 12:
                assert chunk in source or chunk.replace("\\\\", "\\") in source, chunk


def test_kernel_table_lists_every_kernel_with_its_equation_and_arguments():
    """The README's kernel table is written by hand: it must list every kernel, with the equation
    it implements and its arguments in order, as the specs have them."""
    from derive.kernels import SPECS

    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    rows = {}
    for line in readme.splitlines():
        m = re.match(r"\| `(\w+)` \| \((\d+)\) \| ([^|]*) \|", line)
        if m:  # arguments as "`h, i` (points)" or "`a` (point), `l_P, l_L`"
            args = re.sub(r" \(points?\)", "", m.group(3)).replace("`", "")
            rows[m.group(1)] = (int(m.group(2)), args)
    closure = readme[readme.index("| `closure_residual_wheel`"):].split("\n## ", 1)[0]
    for spec in SPECS:
        if spec.name.startswith("closure_"):
            short = "_" + spec.name.rsplit("_", 1)[1]
            assert f"`{spec.name}`" in closure or f"`{short}`" in closure, spec.name
            continue
        assert spec.name in rows, f"README's kernel table lacks {spec.name}"
        assert rows[spec.name] == (spec.equations[0], ", ".join(spec.inputs)), spec.name


def test_worked_example_runs_and_prints_what_the_readme_says(capsys):
    """The README's worked example (the Sedan in a steady left turn) is run as it stands; its output must be
    the one the README shows, and it must make physical sense."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    section = readme.split("## Worked example:", 1)[1].split("\n## ", 1)[0]
    code = re.search(r"```python\n(.*?)```", section, flags=re.S).group(1)
    shown = re.search(r"```text\n(.*?)```", section, flags=re.S).group(1)
    scope = {}
    exec(compile(code, "README worked example", "exec"), scope)
    assert capsys.readouterr().out == shown
    N, C, D, X, omega_dot = (scope[k] for k in ("N", "C", "D", "X", "omega_dot"))
    assert N[1] > N[0] and (C > 0).all()  # the outer (right) wheel carries more; C to the left on both
    assert D[0, 0] > 0 > D[1, 0]  # the inner tyre deforms outward, the outer inward in its own axes
    assert abs(omega_dot).max() < 1e-5 and scope["s"].ok.all()  # one linear step in R (r_e moves with it slightly)
    # the spindle holds each wheel against the road: inward against C (own -y_r on the left, +y_r on the
    # mirrored right), down against N
    assert X[0, 1] < 0 < X[1, 1] and (X[:, 2] < 0).all()


def test_dask_sweep_runs_as_shown(capsys):
    """The README's 10^8-state dask sweep, run as it stands but for its size (10^2 x 10^2 states in blocks of
    10^3): the reduction has one value per wheel travel and every state of the Sedan's range assembles."""
    try:
        import dask  # noqa: F401
    except ImportError:  # pragma: no cover - the extra is installed by `make test`
        if os.environ.get("CI") == "true":
            raise
        pytest.skip("dask (the dask extra) is missing: pip install 'frontwheel[dask]'")
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    section = readme.split("## Sweeps larger than memory: dask", 1)[1].split("\n## ", 1)[0]
    code = re.search(r"```python\n(.*?)```", section, flags=re.S).group(1)
    assert "n = 10_000" in code and "chunks=100" in code
    scope = {}
    exec(compile(code.replace("n = 10_000", "n = 100").replace("chunks=100", "chunks=10"), "README dask", "exec"),
         scope)
    assert capsys.readouterr().out == "(100,) True\n"
    assert scope["worst_toe"].shape == (100,) and np.all(np.isfinite(scope["worst_toe"]))
