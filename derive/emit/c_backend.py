"""The C backend: standalone C99 kernels, their header, and the NumPy ufunc glue (templates in derive/templates/c/).

kernels.c.j2 holds the per-kernel loop.  The fixed runtime the kernels include (sin/cos polynomials,
argument reduction, the inverse trigonometric functions, target clones, streaming stores, NaN helpers) is
real C, c/frontwheel_runtime.h and c/frontwheel_inverse.h (the inverse functions, written once for double
and float), copied into generated/ as they are; only its numbers are rendered, by c/trig.h.j2 from
derive/emit/trig.py, into frontwheel_trig.h.
"""
from __future__ import annotations

from sympy import S
from sympy.printing.c import C99CodePrinter

from derive.emit.backend import Backend, FloatLiterals


class CPrinter(FloatLiterals, C99CodePrinter):
    """C99 with small integer powers as products and exact hex-free double literals."""

    def _print_Pow(self, expr):
        """Small integer and half-integer powers as products, sqrt and one division: no libm pow,
        which would keep the loop from vectorising (x^(-3/2) is 1/(x sqrt(x)))."""
        b, e = expr.base, expr.exp
        base = self.parenthesize(b, 100)
        one = self._print(S.One)
        if e.is_Integer and 2 <= abs(int(e)) <= 4 or e == -1:
            prod = "(" + "*".join([base] * abs(int(e))) + ")"
            return prod if e > 0 else f"({one}/{prod})"
        if e.is_Rational and e.q == 2 and abs(e.p) <= 7:
            k = (abs(int(e.p)) - 1) // 2
            prod = "*".join([base] * k + [f"{self.sqrt}({self._print(b)})"])
            return f"({prod})" if e > 0 else f"({one}/({prod}))"
        return super()._print_Pow(expr)

    sqrt = "sqrt"

    # The inverse trigonometric functions of the runtime (branch-free: the loop vectorises), not libm's; with a
    # variant (Backend.code: "_lean", "_outside"), that form of them (derive/templates/c/frontwheel_inverse.h).
    inverse_prefix = "fw_"
    inverse_variant = ""

    def _inverse(self, name, expr):
        return f"{self.inverse_prefix}{name}{self.inverse_variant}({', '.join(self._print(a) for a in expr.args)})"

    def _print_atan2(self, expr):
        return self._inverse("atan2", expr)

    def _print_atan(self, expr):
        return self._inverse("atan", expr)

    def _print_asin(self, expr):
        return self._inverse("asin", expr)

    def _print_acos(self, expr):
        return self._inverse("acos", expr)


class AlgebraCPrinter(CPrinter):
    """The algebra of a kernel with angles, in FW_ALGEBRA_T (float in the fast build, double in the strict one):
    its inverse functions and square root are the runtime's fw_algebra_*, and its constants FW_L(...), of the same
    type (a double constant or sqrt would turn a float expression into a double one: in the strict build both are
    the same double values and calls as CPrinter's)."""

    inverse_prefix = "fw_algebra_"
    sqrt = "fw_algebra_sqrt"

    def _print_Integer(self, expr):
        return f"FW_L({super()._print_Integer(expr)})"

    def _print_Rational(self, expr):
        return f"FW_L({super()._print_Rational(expr)})"

    def _print_Float(self, expr):
        return f"FW_L({super()._print_Float(expr)})"


C = Backend(
    name="c",
    printer=CPrinter,
    templates="c",
    artefacts=(("frontwheel_kernels.h", "kernels.h.j2"), ("frontwheel_kernels.c", "kernels.c.j2"),
               ("frontwheel_ufuncs.c", "ufuncs.c.j2"), ("frontwheel_trig.h", "trig.h.j2")),
    copies=(("frontwheel_runtime.h", "frontwheel_runtime.h"), ("frontwheel_inverse.h", "frontwheel_inverse.h")),
    comment="/* {} */",
    input_suffix="_",  # the inputs are pointers; x_ is x[i0 + j]
    algebra_printer=AlgebraCPrinter,
    staged=True,
)
