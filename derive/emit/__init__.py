"""Kernel specs and audit records -> the files under generated/, through jinja2 templates.

Emission is a set of backends (``derive.emit.backend.Backend``): the C backend
(``c_backend``: kernels, header, ufunc glue; templates in derive/templates/c/)
and the NumPy backend (``numpy_backend``; derive/templates/numpy/).  Each
kernel is lowered once (trig pass, CSE: ``lower``) and printed by every
backend with its own printer; the package's own files (``__init__.py``, the
registry, AUDIT.md) come from the top-level templates.  Per-kernel pieces the
templates share, such as the docstring, are macros in derive/templates/macros.j2.

A backend's fixed source files (the C runtime) are copied with a banner, not rendered.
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
from derive.emit.backend import Backend, Printed
from derive.emit.c_backend import C
from derive.emit.lower import Lowered, lower
from derive.emit.numpy_backend import NUMPY

ROOT = Path(__file__).resolve().parents[2]
TEMPLATES = ROOT / "derive" / "templates"
GENERATED = ROOT / "generated"

BACKENDS: tuple[Backend, ...] = (C, NUMPY)
# The package's files, one template each at the top of derive/templates/.
PACKAGE = (("__init__.py", "package_init.py.j2"), ("registry.py", "registry.py.j2"), ("AUDIT.md", "AUDIT.md.j2"),
           ("FIG22.md", "FIG22.md.j2"), ("KERNELS.md", "KERNELS.md.j2"))

# generated file -> template (relative to derive/templates/) that writes it
ARTEFACTS = dict(PACKAGE) | {path: b.template(t) for b in BACKENDS for path, t in b.files}


@dataclass(frozen=True)
class Kernel:
    """A spec with what one backend's templates need: its lowering, that lowering in the backend's
    language, and the audit's verdict on each of its equations (None: not audited)."""

    spec: object
    low: Lowered
    code: Printed
    verdicts: tuple
    # A Newton solver's step or check kernel: its algebra and sin/cos in double in every build (the residuals must
    # reach the solver's tolerance, 1e-12 m, far below the fast build's float).
    exact: bool = False

    @property
    def n_out(self):
        return self.spec.n_out

    @property
    def program(self) -> bool:
        """A straight-line program (the spec's ``lets``: thousands of assignments): its algebra is printed once, in
        the block path (sin and cos of the block's angles into arrays, then the algebra), without target clones, so
        that the C compiler sees it once per build (its register allocation grows faster than the code)."""
        return bool(self.spec.lets)

    @property
    def prepass(self) -> bool:
        """Decide a block's trig path before its algebra (rather than computing the inline path and
        redoing the block if an angle was large): for kernels whose angles are routinely beyond the
        inline range, such as the closure's ε and φ_kh near 90°, or the kingpin's ε in (11) and the wheel's
        rotation θ in (40), where the inline attempt would always or mostly be wasted.  From the physical
        domains of the angles (the spec's joint sample, else the symbol table's); the others keep the
        fused single pass."""
        limit = float(trig.NO_REDUCTION_LIMIT)
        domains = [self.spec.domain(n) for n in self.low.trig]
        return any(d is not None and max(abs(v) for v in d) > limit for d in domains)

    @property
    def wide(self) -> bool:
        """A pre-pass kernel computed in the fast build's float: its inline range is FW_WIDE (2.35 rad, after one
        step of reduction) there, not FW_NO_REDUCTION."""
        return self.prepass and not self.exact

    @property
    def algebra_type(self) -> str:
        """The C type of a kernel's algebra: FW_ALGEBRA_T (float in the fast build) for a kernel with angles, double
        for a solver's kernel and for a kernel without angles."""
        return "double" if self.exact or not self.low.trig else "FW_ALGEBRA_T"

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

    def out_index(self, flat: int) -> tuple[int, ...]:
        """Index into one sample's output of the flat (row-major) output number ``flat``."""
        shape = self.spec.out_shape
        if len(shape) == 2:
            return divmod(flat, shape[1])
        return (flat,) if shape else ()


def c_string(s: str) -> str:
    """``s`` as a C99 string literal: backslash, quote, newline and control characters escaped, "??"
    broken (no trigraph); other characters, non-ASCII included, stay as they are (UTF-8 source)."""
    esc = {"\\": "\\\\", '"': '\\"', "\n": "\\n", "\t": "\\t"}
    body = "".join(esc.get(ch) or (f"\\{ord(ch):03o}" if ord(ch) < 0x20 or ord(ch) == 0x7F else ch) for ch in s)
    return '"' + body.replace("??", "?\\?") + '"'


def py_docstring(s: str) -> str:
    """``s`` safe inside a (non-raw) triple-double-quoted Python string."""
    return s.replace("\\", "\\\\").replace('"""', '\\"\\"\\"')


def environment(templates=TEMPLATES):
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(templates)),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        autoescape=False,
    )
    env.filters["pyrepr"] = repr
    env.filters["code"] = lambda s: f"`{s}`"
    env.filters["c_string"] = c_string
    env.filters["py_docstring"] = py_docstring
    env.filters["md_cell"] = lambda s: " ".join(str(s).split()).replace("|", "\\|")  # one line of a Markdown table
    return env


def _banner(template: str, backend: Backend | None = None, verb: str = "Generated") -> str:
    by = f"derive/emit ({backend.name} backend)" if backend else "derive/emit"
    return f"{verb} by {by} from derive/templates/{template} (make derive); do not edit."


def _lower_all(specs, exact=frozenset()):
    """Every spec lowered (its CSE) and printed by every backend (most of render's time), on the processes run_audit
    uses: [(the lowering, (each backend's Printed))], the same whatever their number (each spec on its own).
    ``exact``: the names of the kernels computed in double (no second printing in the trig kernels' algebra type)."""
    import multiprocessing

    from derive.audit import audit_jobs

    jobs = audit_jobs(None, len(specs))
    tasks = [(spec, spec.name not in exact) for spec in specs]
    if jobs == 1:
        return [_lower_and_print(t) for t in tasks]
    with multiprocessing.get_context("fork").Pool(jobs) as pool:
        return pool.map(_lower_and_print, tasks, chunksize=1)


def _lower_and_print(task):
    spec, inexact = task
    low = lower(spec)
    return low, tuple(b.code(low, algebra=inexact and bool(low.trig)) for b in BACKENDS)


# A solver (derive.kernels.SolverSpec) has no algebra of its own: its kernels' are printed as theirs.
_NO_ALGEBRA = Lowered((), (), (), (), (), (), (), (), ())


def render_kernels(specs, verdicts=None, env=None, solvers=()) -> dict[str, str]:
    """Every backend's files for ``specs`` and ``solvers`` (their kernels among ``specs``; {equation: verdict}
    for their docstrings): {path: text}.  The templates get both as Kernels: ``kernels`` and ``solvers``."""
    env = env or environment()
    verdicts = verdicts or {}
    # a Newton solver's kernels, and the straight-line programs (the equations of motion, integrated in time and
    # solved for accelerations): double in every build
    exact = {k.name for s in solvers for k in (s.step, s.check)} | {s.name for s in specs if s.lets}
    lowered = list(zip(specs, _lower_all(specs, exact)))
    ctx = {"trig": trig.context()}
    files = {}
    for i, b in enumerate(BACKENDS):
        ks = [Kernel(spec, low, code[i], tuple(verdicts.get(n) for n in spec.equations), spec.name in exact)
              for spec, (low, code) in lowered]
        ss = [Kernel(s, _NO_ALGEBRA, None, tuple(verdicts.get(n) for n in s.equations)) for s in solvers]
        for path, name in b.artefacts:
            files[path] = env.get_template(b.template(name)).render(banner=_banner(b.template(name), b), backend=b,
                                                                    kernels=ks, solvers=ss, **ctx)
        for path, name in b.copies:
            source = (TEMPLATES / b.template(name)).read_text(encoding="utf-8")
            files[path] = b.comment.format(_banner(b.template(name), b, "Copied")) + "\n" + source
    return files


def render(records, only=None) -> dict[str, str]:
    """Every file ``python -m derive`` writes, from the audit's ``records``; ``only``: equation numbers, whose
    kernels alone are rendered, without Fig. 22 (``python -m derive --only``)."""
    from derive.compare import DIGITS, POINTS
    from derive.kernels import SOLVERS, SPECS

    if only is not None:
        SOLVERS = tuple(s for s in SOLVERS if set(s.equations) & set(only))
        theirs = {k.name for s in SOLVERS for k in (s.step, s.check)}
        SPECS = tuple(s for s in SPECS if set(s.equations) & set(only) or s.name in theirs)
    env = environment()
    files = render_kernels(SPECS, {r["number"]: r["verdict"] for r in records}, env, SOLVERS)
    ctx = {"records": records, "points": POINTS, "digits": DIGITS, "specs": SPECS + SOLVERS}
    from derive import graph

    package = PACKAGE
    if only is None:
        ctx |= graph.context(records)  # FIG22.md.j2: Fig. 22 from the model's dependency graph
    else:  # Fig. 22 is the whole system's: a part of the equations does not draw it
        package = tuple((path, template) for path, template in PACKAGE if path != "FIG22.md")
    for path, template in package:
        files[path] = env.get_template(template).render(banner=_banner(template), **ctx)
    files["audit.json"] = json.dumps(records, indent=2, sort_keys=True, ensure_ascii=False) + "\n"
    return files


def write(files, root=GENERATED) -> list[str]:
    """Write the files that differ from what is on disk (an unchanged file keeps its time stamp, so
    make does not rebuild the package after a derive that changed nothing); returns their names."""
    root.mkdir(parents=True, exist_ok=True)
    written = []
    for path, text in files.items():
        target = root / path
        if not target.exists() or target.read_text(encoding="utf-8") != text:
            target.write_text(text, encoding="utf-8")
            written.append(path)
    return written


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
