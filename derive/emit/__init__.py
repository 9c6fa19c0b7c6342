"""Kernel specs and audit records -> the files under generated/, through jinja2 templates.

``render()`` returns {relative path: text}; ``write()`` puts them on disk and
``stale()`` lists the differences from what is on disk.  Nothing here
depends on the hash seed: templates iterate over tuples and sorted data.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import jinja2

from derive.emit import trig
from derive.emit.lower import Lowered, lower

ROOT = Path(__file__).resolve().parents[2]
TEMPLATES = ROOT / "derive" / "templates"
GENERATED = ROOT / "generated"

# generated file -> template that writes it
ARTEFACTS = {
    "__init__.py": "package_init.py.j2",
    "numpy_kernels.py": "numpy_kernels.py.j2",
    "registry.py": "registry.py.j2",
    "frontwheel_kernels.h": "kernels.h.j2",
    "frontwheel_kernels.c": "kernels.c.j2",
    "frontwheel_ufuncs.c": "ufuncs.c.j2",
    "AUDIT.md": "AUDIT.md.j2",
}


@dataclass(frozen=True)
class Kernel:
    """A spec with what the templates need."""

    spec: object
    low: Lowered
    py_doc: str
    c_doc: str

    @property
    def n_out(self):
        return self.spec.n_out

    @property
    def prepass(self) -> bool:
        """Decide a block's trig path before its algebra (rather than computing the inline path and
        redoing the block if an angle was large): for kernels whose angles are routinely beyond the
        inline range, such as the closure's ε and φ_kh near 90°, where the inline attempt would
        always be wasted.  From the spec's sampling ranges; the others keep the fused single pass."""
        limit = trig.NO_REDUCTION_LIMIT
        sample = self.spec.sample or {}
        return any(max(abs(v) for v in sample[n]) > float(limit) for n in self.low.trig if n in sample)

    @property
    def points(self) -> tuple[str, ...]:
        """The inputs that are points: (..., 3) arrays, a core dimension of 3 in the ufunc."""
        return tuple(n for n in self.spec.inputs if self.spec.width(n) == 3)

    @property
    def widths(self) -> tuple[int, ...]:
        return tuple(self.spec.width(n) for n in self.spec.inputs)

    @property
    def signature(self):
        """The generalized-ufunc signature, or "" for an element-wise ufunc."""
        shape = self.spec.out_shape
        if not shape and not self.points:
            return ""
        core = "(" + ",".join(str(d) for d in shape) + ")"
        return ",".join("(3)" if w == 3 else "()" for w in self.widths) + "->" + core

    @property
    def core_steps(self) -> tuple[int, ...]:
        """Index into the ufunc loop's steps of each point input's core stride (0 for a scalar),
        then of the output's core strides: NumPy lists the outer strides of all operands first,
        then the core strides operand by operand."""
        nargs = len(self.spec.inputs) + 1
        idx, out = nargs, []
        for w in self.widths:
            out.append(idx if w == 3 else 0)
            idx += 1 if w == 3 else 0
        return tuple(out) + tuple(range(idx, idx + len(self.spec.out_shape)))

    @property
    def pairs(self):
        """Interleaving two samples of n outputs (held output by output, a pair of samples per
        vector v_k) into 2n doubles: for each output pair, (v_a, v_b, lanes) for _mm_shuffle_pd."""
        n = self.n_out
        out = []
        for p in range(n):
            (s1, k1), (s2, k2) = divmod(2 * p, n), divmod(2 * p + 1, n)
            out.append((k1, k2, s1 | (s2 << 1)))
        return out

    def index(self, flat: int) -> str:
        """NumPy index of the flat (row-major) output number ``flat``."""
        shape = self.spec.out_shape
        if not shape:
            return "..."
        if len(shape) == 1:
            return f"..., {flat}"
        return f"..., {flat // shape[1]}, {flat % shape[1]}"


def docstring(spec, verdicts, unused=()) -> str:
    eqs = ", ".join(f"({n})" for n in spec.equations)
    lines = [spec.summary, "", f"Irie & Ueda (1967), equation {eqs}; audit verdict: "
             + ", ".join(verdicts.get(n, "not audited") for n in spec.equations) + ".", "",
             "Parameters", "----------"]
    for name in spec.inputs:
        lines.append(spec.input_doc(name) + (" (not used by this kernel: its family shares one argument list)"
                                              if name in unused else ""))
    lines += ["", "Returns", "-------", f"{spec.out_doc} [{spec.out_unit}]"]
    if spec.has_side:
        lines += ["", "u must be +1 (left wheel) or -1 (right wheel); any other value gives NaN."]
    lines += ["NaN in gives NaN out.  Angles in radians."]
    return "\n".join(lines)


def _environment():
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(TEMPLATES)),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        autoescape=False,
    )
    env.filters["pyrepr"] = repr
    env.filters["code"] = lambda s: f"`{s}`"
    return env


def kernels(verdicts):
    from derive.kernels import SPECS

    out = []
    for spec in SPECS:
        low = lower(spec)
        doc = docstring(spec, verdicts, low.unused_inputs)
        out.append(Kernel(spec, low, repr(doc), json.dumps(doc, ensure_ascii=False)))
    return out


def render(records) -> dict[str, str]:
    from derive.compare import DIGITS, POINTS

    env = _environment()
    verdicts = {r["number"]: r["verdict"] for r in records}
    ks = kernels(verdicts)
    ctx = {"kernels": ks, "max_out": max(k.n_out for k in ks), "records": records, "trig": trig.context(),
           "points": POINTS, "digits": DIGITS}
    files = {}
    for path, template in ARTEFACTS.items():
        banner = f"Generated by derive/emit from derive/templates/{template} (make derive); do not edit."
        files[path] = env.get_template(template).render(banner=banner, **ctx)
    files["audit.json"] = json.dumps(records, indent=2, sort_keys=True, ensure_ascii=False) + "\n"
    return files


def write(files, root=GENERATED):
    root.mkdir(parents=True, exist_ok=True)
    for path, text in files.items():
        (root / path).write_text(text, encoding="utf-8")


def stale(files, root=GENERATED) -> list[str]:
    """Unified diffs of every generated file that differs from ``files`` (or is missing/extra)."""
    import difflib

    diffs = []
    for path, text in files.items():
        p = root / path
        old = p.read_text(encoding="utf-8") if p.exists() else ""
        if old != text:
            diffs.append("".join(difflib.unified_diff(
                old.splitlines(True), text.splitlines(True), f"generated/{path} (on disk)", f"generated/{path} (derived)")))
    if root.exists():
        for p in sorted(root.iterdir()):
            if p.is_file() and p.name not in files and not p.name.startswith("."):
                diffs.append(f"generated/{p.name}: not written by derive (remove it)\n")
    return diffs
