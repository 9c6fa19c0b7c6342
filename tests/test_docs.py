"""The README's and docs/'s code: every block runs on its own, as a user would paste it, and prints what the page
says it prints.

A ```python block runs in a fresh interpreter, a ```sh block in a fresh bash (``set -e -o pipefail``, the venv's
``frontwheel`` and ``python`` first on PATH), a ```c block is compiled with the generated C and run; each in an
empty directory, with nothing done for it before.  Where a ```text block follows it (only prose between), that is
what it prints, exactly.  A ```console block is a transcript of a session (what a user types and sees), not code
to run: the two commands of the README, which run the suite itself.  The walk-through of adding an equation in
CONTRIBUTING.md shows excerpts of the source, checked against it (tests/test_readme.py).
"""
import os
import re
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
RUNS = ("python", "sh", "c")
# What a block is changed by before it runs, and why: (page, section) -> ((old, new), ...).
SMALLER = {("docs/dask.md", "The closure on dask arrays"):  # 10^4 states, not 10^8, and the printed shape with them
           (("n = 10_000", "n = 100"), ("chunks=100", "chunks=10"))}
SMALLER_SHOWN = {("docs/dask.md", "The closure on dask arrays"): (("(10000,)", "(100,)"),)}
CC = os.environ.get("CC") or (sysconfig.get_config_var("CC") or "cc").split()[0]


def blocks():
    """(page, section, language, code, the text block after it or None) for every block of the pages."""
    fence = re.compile(r"^```(\w*)[^\n]*\n(.*?)^```\s*$", re.S | re.M)
    out = []
    for page in PAGES:
        text = page.read_text(encoding="utf-8")
        name = page.relative_to(ROOT).as_posix()
        found = list(fence.finditer(text))
        for k, m in enumerate(found):
            lang = m.group(1)
            if lang not in RUNS:
                continue
            section = next((h.group(1) for h in reversed(list(re.finditer(r"^#+ (.+)$", text[:m.start()], re.M)))), "")
            shown = None
            if k + 1 < len(found) and found[k + 1].group(1) == "text" and "```" not in text[m.end():found[k + 1].start()]:
                shown = found[k + 1].group(2)
            out.append((name, section, lang, m.group(2), shown))
    return out


BLOCKS = blocks()


def _ids():
    return [f"{page}:{section}:{lang}:{k}" for k, (page, section, lang, _, _) in enumerate(BLOCKS)]


def _env():
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
    env.update(PYTHONPATH=os.environ.get("PYTHONPATH", ""), PYTHONHASHSEED="0")
    env["PATH"] = os.path.dirname(sys.executable) + os.pathsep + env.get("PATH", "")
    return env


@pytest.mark.parametrize("page,section,lang,code,shown", BLOCKS, ids=_ids())
def test_every_block_runs_on_its_own(page, section, lang, code, shown, tmp_path):
    for old, new in SMALLER.get((page, section), ()):
        assert old in code, (page, section, old)
        code = code.replace(old, new)
    for old, new in SMALLER_SHOWN.get((page, section), ()):
        shown = shown.replace(old, new)
    if "dask" in code:
        try:
            import dask  # noqa: F401
        except ImportError:  # pragma: no cover - the extra is installed by `make test`
            if os.environ.get("CI") == "true":
                raise
            pytest.skip("dask (the dask extra) is missing: pip install 'frontwheel[dask]'")
    if lang == "python":
        cmd = [sys.executable, "-c", code]
    elif lang == "sh":
        cmd = ["bash", "-e", "-o", "pipefail", "-c", code]
    else:
        if shutil.which(CC) is None:
            pytest.fail(f"no C compiler ({CC}); the project needs one")
        (tmp_path / "main.c").write_text(code)
        generated = ROOT / "generated"
        build = [CC, "-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", "-O0", "-ffp-contract=off", f"-I{generated}",
                 "main.c", str(generated / "frontwheel_kernels.c"), "-o", "main", "-lm"]
        res = subprocess.run(build, cwd=tmp_path, capture_output=True, text=True)
        assert res.returncode == 0, f"{page} ({section}): the C block does not compile:\n{res.stderr}"
        cmd = [str(tmp_path / "main")]
    res = subprocess.run(cmd, cwd=tmp_path, env=_env(), capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, f"{page} ({section}): the {lang} block fails on its own:\n{res.stderr}"
    if lang == "python":
        assert not res.stderr, f"{page} ({section}): the block writes to standard error:\n{res.stderr}"
    if shown is not None:
        assert res.stdout == shown, f"{page} ({section}): prints\n{res.stdout}\nnot\n{shown}"


def test_the_blocks_are_found():
    """Every page with code has its blocks found (a change of the fence syntax must not silently run none), and
    the pages that show output are compared."""
    pages = {page for page, *_ in BLOCKS}
    for page in ("README.md", "docs/geometry.md", "docs/loads.md", "docs/dask.md", "docs/conventions.md",
                 "docs/audit.md", "docs/c-api.md"):
        assert page in pages, page
    assert sum(shown is not None for *_, shown in BLOCKS) >= 8
    assert {lang for _, _, lang, _, _ in BLOCKS} == set(RUNS)


def test_every_link_between_the_pages_resolves():
    """A relative link of README.md or docs/ names a file of the repository (and a #fragment a heading of it)."""
    for page in PAGES:
        text = page.read_text(encoding="utf-8")
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            if re.match(r"[a-z]+:", target):
                continue
            path, _, fragment = target.partition("#")
            dest = (page.parent / path).resolve() if path else page
            assert dest.exists(), f"{page.name}: link to {target}: no such file"
            if fragment and dest.suffix == ".md" and dest.parent.name != "generated":
                heads = [re.sub(r"[^\w\- ]", "", h.lower()).replace(" ", "-")
                         for h in re.findall(r"^#+ (.+)$", dest.read_text(encoding="utf-8"), re.M)]
                assert fragment in heads, f"{page.name}: link to {target}: no such heading in {dest.name}"
