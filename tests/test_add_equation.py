"""CONTRIBUTING.md's walk-through of adding an equation, done: (21) is taken out of a copy of derive/ and added
back by the walk-through's own blocks, and derive then gives what the committed generated/ has for it.

Each ```python block of the walk-through whose first line is a comment naming a file (``# derive/...py``) is
what goes into that file; the test applies it as a contributor would: a top-level statement that defines a name
the file defines replaces that definition, a new one goes in before the first statement of the file that uses
its name, else at the end.  The other blocks are illustrations (tests/test_readme.py checks that they are the
source's).  A walk-through that leaves a step out, or shows it wrong, fails here.
"""
import ast
import io
import json
import re
import shutil
import subprocess
import sys
import tokenize
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NUMBER, KERNEL, BLOCK = 21, "spring_deflection", "L_s"
# The hand-edited files allowed: the model function's module, the record's (with its verdict), the checks', and the
# symbol table (for a new quantity).
MOST_FILES = 4


def walkthrough() -> list[tuple[str, str]]:
    """(file, code) of every block of CONTRIBUTING.md's "Adding an equation" that names its file."""
    text = (ROOT / "CONTRIBUTING.md").read_text(encoding="utf-8")
    section = text.split("## Adding an equation", 1)[1].split("\n## ", 1)[0]
    out = []
    for block in re.findall(r"^( *)```python\n(.*?)^\1```", section, flags=re.S | re.M):
        indent, code = block
        code = "".join(line[len(indent):] if line.startswith(indent) else line for line in code.splitlines(True))
        first, _, rest = code.partition("\n")
        m = re.fullmatch(r"# (derive/\S+\.py)", first.strip())
        if m:
            out.append((m.group(1), rest))
    return out


def _defined(node) -> set:
    """The top-level names a statement defines."""
    if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
        return {node.name}
    if isinstance(node, ast.Assign):
        return {t.id for t in node.targets if isinstance(t, ast.Name)}
    return set()


def _span(node):
    """(first, last) line (1-based) of a top-level statement, its decorators included."""
    first = min([node.lineno] + [d.lineno for d in getattr(node, "decorator_list", ())])
    return first, node.end_lineno


def apply(path: Path, codes):
    """Put the blocks ``codes`` into the module ``path`` (see the module's docstring): the definitions of names
    the module has replaced first, then each new one placed."""
    pieces = []
    for code in codes:
        lines = code.splitlines(True)
        pieces += [(node, "".join(lines[_span(node)[0] - 1:node.end_lineno])) for node in ast.parse(code).body]
    new = []
    for node, piece in pieces:
        lines = path.read_text(encoding="utf-8").splitlines(True)
        same = [n for n in ast.parse("".join(lines)).body if _defined(n) & _defined(node)]
        if not same:
            new.append((node, piece))
            continue
        a, b = _span(same[0])
        lines[a - 1:b] = [piece]
        path.write_text("".join(lines), encoding="utf-8")
    for node, piece in new:
        lines = path.read_text(encoding="utf-8").splitlines(True)
        names = _defined(node)
        users = [n for n in ast.parse("".join(lines)).body
                 if any(isinstance(x, ast.Name) and x.id in names for x in ast.walk(n))]
        if users:
            at = _span(users[0])[0] - 1
            lines[at:at] = [piece, "\n\n"]
        else:
            lines += ["\n\n", piece]
        path.write_text("".join(lines), encoding="utf-8")


def _calls(decorator, name, number):
    return (isinstance(decorator, ast.Call) and getattr(decorator.func, "id", None) == name and decorator.args
            and isinstance(decorator.args[0], ast.Constant) and decorator.args[0].value == number)


def take_out(tree: Path, number: int):
    """Equation ``number`` out of every place it is registered in the copy ``tree`` of the project: its
    @equation (the function stays: other code uses the model), its printed record and its place in RECORDS,
    its cross-checks.  Returns the files it changed."""
    changed = set()
    for path in sorted((tree / "derive").rglob("*.py")):
        lines = path.read_text(encoding="utf-8").splitlines(True)
        module = ast.parse("".join(lines))
        cut, records = [], None
        for node in module.body:
            decorators = getattr(node, "decorator_list", ())
            for d in decorators:
                if _calls(d, "equation", number):
                    cut.append((d.lineno - 1, d.end_lineno))
            if any(_calls(d, "cross_check", number) for d in decorators):
                cut.append((_span(node)[0] - 1, node.end_lineno))
            if (isinstance(node, ast.Assign) and isinstance(node.value, ast.Call)
                    and getattr(node.value.func, "id", None) == "Printed"
                    and any(k.arg == "number" and getattr(k.value, "value", None) == number
                            for k in node.value.keywords)):
                cut.append((_span(node)[0] - 1, node.end_lineno))
                records = _defined(node)
        for a, b in sorted(cut, reverse=True):
            del lines[a:b]
        text = "".join(lines)
        if records:
            (name,) = records
            text = re.sub(rf"\b{name}, |, {name}\b", "", text)
        if cut:
            path.write_text(text, encoding="utf-8")
            changed.add(path.relative_to(tree).as_posix())
    return changed


def _run(tree, *args, script=None):
    cmd = [sys.executable, *(["-c", script] if script else ["-m", "derive", *args])]
    # (the equations of motion's programs from this tree's cache: keyed by what they are made of, which taking an
    # equation's registration out does not change; derive/cache.py)
    return subprocess.run(cmd, cwd=tree, env={"PYTHONPATH": str(tree), "PATH": "/usr/bin:/bin", "PYTHONHASHSEED": "0",
                                              "FRONTWHEEL_DERIVE_JOBS": "1",
                                              "FRONTWHEEL_DERIVE_CACHE_DIR": str(ROOT / ".cache" / "derive")},
                          capture_output=True, text=True, timeout=600)


# What derive knows of an equation, in a tree: its registration and block, its record, its checks, its derivation.
_KNOWS = f"""
import json
from derive import checks, graph
from derive.equations import derivations
from derive.model import registered
from derive.paper import all_records
print(json.dumps({{"registered": {NUMBER} in registered(), "record": next((r.verdict for r in all_records() if r.number == {NUMBER}), None),
                   "checks": [c.name for c in checks.registered() if {NUMBER} in c.numbers],
                   "block": [b.id for b in graph.BLOCKS if {NUMBER} in b.equations],
                   "derived": {NUMBER} in derivations()}}))
"""


def pieces(root: Path, number: int, kernel: str) -> dict:
    """What derive writes of equation ``number`` and its kernel into ``root``, piece by piece."""
    text = lambda p: (root / p).read_text(encoding="utf-8")  # noqa: E731

    def one(pattern, s):
        m = re.search(pattern, s, re.S | re.M)
        assert m, f"not written in {root}: {pattern}"
        return m.group(0).rstrip()

    return {
        "audit record": next(r for r in json.loads(text("audit.json")) if r["number"] == number),
        "registry entry": one(rf'^    \{{\n        "number": {number},\n.*?^    \}},$', text("registry.py")),
        "KERNELS.md row": one(rf"^\| `{kernel}` \|.*?$", text("KERNELS.md")),
        "NumPy kernel": one(rf"^def {kernel}\(.*?(?=^[^\s#]|\Z)", text("numpy_kernels.py")),
        "C kernel": one(rf"^/\* {kernel}: eq\..*?^\}}$", text("frontwheel_kernels.c")),
        "C declaration": one(rf"^/\* fw_{kernel}:.*?^void fw_{kernel}\(.*?\);$", text("frontwheel_kernels.h")),
    }


def _numbers(code, number) -> int:
    """How often ``number`` is written as a number (not in a string or a comment) in ``code``."""
    return sum(t.type == tokenize.NUMBER and t.string == str(number)
               for t in tokenize.generate_tokens(io.StringIO(code).readline))


def test_the_walkthrough_names_at_most_four_files_and_the_number_once():
    steps = walkthrough()
    files = {path for path, _ in steps}
    assert files == {"derive/model/geometry.py", "derive/paper/geometry.py", "derive/checks/geometry.py"}, files
    assert len(files | {"derive/symbols.py"}) <= MOST_FILES
    elsewhere = [code for path, code in steps if not path.startswith(("derive/paper/", "derive/checks/"))]
    assert sum(_numbers(code, NUMBER) for code in elsewhere) == 1, "the number, outside its record and its checks"


@pytest.fixture(scope="module")
def tree(tmp_path_factory):
    """A copy of what derive needs (derive/), with (21) taken out; and the files that took."""
    tree = tmp_path_factory.mktemp("add_equation")
    shutil.copytree(ROOT / "derive", tree / "derive", ignore=shutil.ignore_patterns("__pycache__"))
    return tree, take_out(tree, NUMBER)


def test_an_equation_taken_out_is_gone_and_the_walkthrough_brings_it_back(tree, tmp_path):
    tree, changed = tree
    gone = _run(tree, script=_KNOWS)
    assert gone.returncode == 0, gone.stderr
    assert json.loads(gone.stdout) == {"registered": False, "record": None, "checks": [], "block": [],
                                       "derived": False}

    steps = walkthrough()
    # every file the equation was registered in is one the walk-through edits
    assert changed == {path for path, _ in steps}
    for path in dict.fromkeys(path for path, _ in steps):
        apply(tree / path, [code for p, code in steps if p == path])
    back = _run(tree, script=_KNOWS)
    assert back.returncode == 0, back.stderr
    assert json.loads(back.stdout) == {"registered": True, "record": "definition",  # the verdict it states
                                       "checks": ["deflection_is_zero_at_the_free_length",
                                                  "shortening_the_spring_deflects_it_as_much"],
                                       "block": [BLOCK], "derived": True}

    out = tmp_path / "out"
    run = _run(tree, "--only", str(NUMBER), "--out", str(out))
    assert run.returncode == 0, run.stderr
    derived, committed = pieces(out, NUMBER, KERNEL), pieces(ROOT / "generated", NUMBER, KERNEL)
    for what in committed:
        assert derived[what] == committed[what], what


def test_a_registration_is_refused_where_it_is_wrong():
    """One registration per number, only the options the derivation and the kernel have, a block Fig. 22 has."""
    from derive import graph
    from derive.model import equation, geometry

    with pytest.raises(ValueError, match=r"\(21\) registered twice"):
        equation(21, "again", block="L_s")(geometry.spring_length)
    with pytest.raises(ValueError, match=r"unknown options \['defintion'\]"):
        equation(99, "misspelt", block="L_s", defintion=True)
    with pytest.raises(ValueError, match=r"unknown options \['nte'\]"):
        equation(99, "misspelt", block="L_s", kernel={"nte": "a remark"})
    graph.check_placed({"L_s": (19, 20, 21)})
    with pytest.raises(ValueError, match=r"'L_S': \(21,\)"):
        graph.check_placed({"L_S": (21,)})


def test_a_kernel_cites_exactly_its_functions_equations(monkeypatch):
    """A kernel of several equations cites each of its function's registrations once: by default the one
    carrying kernel= first, cites= in another order and with others it implements (roll_gyro_moment cites
    (44), registered on another function); one of its own left out, or one twice, is refused."""
    from derive import kernels
    from derive.model import Registration, gyro

    def specs(cites):
        kernel = {} if cites is None else {"cites": cites}
        regs = {44: Registration(44, gyro.roll_gyro_moment, "", "M_p", {}, None, ""),
                46: Registration(46, gyro.roll_gyro_moment, "", "M_p", {}, kernel, "")}
        monkeypatch.setattr(kernels, "registered", lambda: regs)
        return [s.equations for s in kernels._registered_specs()]

    assert specs(None) == [(46, 44)]
    assert specs((44, 46)) == [(44, 46)]
    assert specs((45, 44, 46)) == [(45, 44, 46)]
    for bad in ((46,), (44,), (46, 46, 44)):
        with pytest.raises(ValueError, match="must name"):
            specs(bad)
