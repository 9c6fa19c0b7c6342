"""The NumPy backend: the kernels as a pure-NumPy module (template in derive/templates/numpy/)."""
from __future__ import annotations

from sympy.printing.numpy import NumPyPrinter

from derive.emit.backend import Backend, FloatLiterals


class NPrinter(FloatLiterals, NumPyPrinter):
    """NumPy with fully qualified names (numpy.sin) and the same double literals as the C backend."""


NUMPY = Backend(
    name="numpy",
    printer=lambda: NPrinter({"fully_qualified_modules": True}),
    templates="numpy",
    artefacts=(("numpy_kernels.py", "kernels.py.j2"),),
)
