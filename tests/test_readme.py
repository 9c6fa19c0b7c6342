"""The README's walk-through of adding an equation shows the code as it is in the project."""
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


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
