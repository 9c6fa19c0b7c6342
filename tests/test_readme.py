"""The README's worked example makes physical sense (tests/test_docs.py runs it, and every block of the README and
docs/, on its own); CONTRIBUTING.md's walk-through of adding an equation shows the code as it is in the project."""
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _normalise(text):
    return " ".join(text.split())


def test_adding_an_equation_shows_real_code():
    readme = (ROOT / "CONTRIBUTING.md").read_text(encoding="utf-8")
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


def test_worked_example_makes_physical_sense(capsys):
    """The README's worked example (the Sedan in a steady left turn), run as it stands: what it prints is the README's
    (tests/test_docs.py checks that too, in a fresh interpreter), and its numbers make physical sense."""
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
