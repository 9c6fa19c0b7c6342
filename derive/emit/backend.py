"""A backend: how one target language is emitted, as a small config (SymForce's CodegenConfig).

A backend names its printer (SymPy -> one expression of its language), its
templates folder under derive/templates/ and the files it writes from there:
rendered templates, and fixed source files copied as they are.
``Backend.code`` prints a lowered kernel's CSE temporaries and outputs with
that printer; the lowering itself (trig pass, CSE, operation count) is shared
by all backends, so every backend evaluates the same expressions in the same
order.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import sympy


class FloatLiterals:
    """A printer mixin: integers and rationals as double literals (2 -> 2.0, 1/3 -> (1.0/3.0)), alike in
    every backend, so that no integer division and no hex-float literal reaches the generated code."""

    def _print_Integer(self, expr):
        return f"{float(expr)!r}"

    def _print_Rational(self, expr):
        return f"({float(expr.p)!r}/{float(expr.q)!r})"


@dataclass(frozen=True)
class StagedPrinted:
    """A lowering's Staging (derive.emit.lower) in one backend's language: names and expressions as strings."""

    first: tuple[tuple[str, str], ...]
    args: tuple[tuple[str, str], ...]
    # (result, the call in the arguments' names, its lean form, the test of a sample outside that, the arguments'
    # names): a backend that prints the passes takes the lean form for a block where no sample is outside it
    calls: tuple[tuple[str, str, str, str, tuple[str, ...]], ...]
    live: tuple[str, ...]
    second: tuple[tuple[str, str], ...]
    outputs: tuple[str, ...]


@dataclass(frozen=True)
class Printed:
    """A lowered kernel in one backend's language: one expression a line; the templates lay them out."""

    lines: tuple[tuple[str, str], ...]  # (temporary, expression) after CSE, in evaluation order
    outputs: tuple[str, ...]  # the outputs, row-major
    algebra: "Printed | None" = None  # the same in the trig kernels' algebra type (Backend.algebra_printer), if any
    staged: StagedPrinted | None = None  # the lowering's three passes, where it has them


@dataclass(frozen=True)
class Backend:
    name: str
    printer: Callable[[], object]  # a fresh SymPy code printer, one per kernel
    templates: str  # folder under derive/templates
    artefacts: tuple[tuple[str, str], ...]  # (file under generated/, its template inside the folder)
    # Appended to every input symbol in the printed algebra (C: the per-sample value of pointer x is x_).
    input_suffix: str = ""
    # The printer of the trig kernels' algebra where it differs (C: FW_ALGEBRA_T, its own inverse functions).
    algebra_printer: Callable[[], object] | None = None
    # Its templates lay out a kernel with inverse functions in the lowering's three passes (Lowered.staged).
    staged: bool = False
    # Fixed files of the folder (real source, not templates: C that compiles and is tested on its own) copied into
    # generated/ as they are, after the banner in a comment line of the language (``comment``, "{}" the banner).
    copies: tuple[tuple[str, str], ...] = ()
    comment: str = "# {}"

    def template(self, name: str) -> str:
        return f"{self.templates}/{name}"

    @property
    def files(self) -> tuple[tuple[str, str], ...]:
        """Every file the backend writes under generated/, rendered or copied: (path, its source in the folder)."""
        return self.artefacts + self.copies

    def code(self, low, algebra: bool = True) -> Printed:
        """``low`` printed in the backend's language; with ``algebra`` also in the trig kernels' algebra type
        (``algebra_printer``), which a kernel computed in double (``Kernel.algebra_type``) does not use."""
        rename = {s: sympy.Symbol(f"{s.name}{self.input_suffix}", real=True) for s in low.inputs} if self.input_suffix else {}
        st = low.staged if self.staged else None

        def printed(printer, algebra=None):
            p = printer()
            exprs = lambda es: tuple(p.doprint(e.xreplace(rename)) for e in es)  # noqa: E731
            lines = lambda pairs: tuple(zip((str(t) for t, _ in pairs), exprs(e for _, e in pairs)))  # noqa: E731

            def variant(name, call):
                v = printer()
                v.inverse_variant = name
                return v.doprint(call)

            calls = tuple((str(r), p.doprint(c), variant("_lean", c), variant("_outside", c), tuple(map(str, c.args)))
                          for r, c in st.calls) if st else ()
            staged = st and StagedPrinted(lines(st.first), lines(st.args), calls, tuple(map(str, st.live)),
                                          lines(st.second), exprs(st.outputs))
            return Printed(lines(low.temps), exprs(low.reduced), algebra, staged)

        return printed(self.printer, printed(self.algebra_printer) if self.algebra_printer and algebra else None)
