"""The NumPy backend: the kernels as a pure-NumPy module (template in derive/templates/numpy/)."""
from __future__ import annotations

from sympy.printing.numpy import NumPyPrinter

from derive.emit.backend import Backend


class NPrinter(NumPyPrinter):
    def _print_Integer(self, expr):
        return f"{float(expr)!r}"

    def _print_Rational(self, expr):
        return f"({float(expr.p)!r}/{float(expr.q)!r})"


NUMPY = Backend(
    name="numpy",
    printer=lambda: NPrinter({"fully_qualified_modules": True}),
    templates="numpy",
    artefacts=(("numpy_kernels.py", "kernels.py.j2"),),
)
