"""Lower a kernel spec to what the templates print: trig inputs, CSE lines, outputs.

Every sin/cos of a bare input goes to the trig pass (computed once per
input, block-wise); the remaining expression is common-subexpression
eliminated.  Each printed piece is one line; the templates own the layout.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy
from sympy.printing.c import C99CodePrinter
from sympy.printing.numpy import NumPyPrinter


class CPrinter(C99CodePrinter):
    """C99 with small integer powers as products and exact hex-free double literals."""

    def _print_Pow(self, expr):
        """Small integer and half-integer powers as products, sqrt and one division: no libm pow,
        which would keep the loop from vectorising (x^(-3/2) is 1/(x sqrt(x)))."""
        b, e = expr.base, expr.exp
        base = self.parenthesize(b, 100)
        if e.is_Integer and 2 <= abs(int(e)) <= 4 or e == -1:
            prod = "(" + "*".join([base] * abs(int(e))) + ")"
            return prod if e > 0 else f"(1.0/{prod})"
        if e.is_Rational and e.q == 2 and abs(e.p) <= 7:
            k = (abs(int(e.p)) - 1) // 2
            prod = "*".join([base] * k + [f"sqrt({self._print(b)})"])
            return f"({prod})" if e > 0 else f"(1.0/({prod}))"
        return super()._print_Pow(expr)

    def _print_Rational(self, expr):
        return f"({float(expr.p)!r}/{float(expr.q)!r})"

    def _print_Integer(self, expr):
        return f"{float(expr)!r}"


class NPrinter(NumPyPrinter):
    def _print_Integer(self, expr):
        return f"{float(expr)!r}"

    def _print_Rational(self, expr):
        return f"({float(expr.p)!r}/{float(expr.q)!r})"


@dataclass(frozen=True)
class Lowered:
    trig: tuple[str, ...]  # inputs whose sin and cos the trig pass computes
    unused: tuple[str, ...]  # of those sin_/cos_ values, the ones the algebra does not use
    direct: tuple[str, ...]  # scalars (inputs, or coordinates of point inputs) read directly in the algebra pass
    c_reads: tuple[str, ...]  # for each of direct, where the C kernel reads sample i0 + j
    unused_inputs: tuple[str, ...]  # arguments the expression does not depend on (kept for a uniform signature)
    np_reads: tuple[str, ...]  # for each of direct, its NumPy array (a point's coordinate: a view)
    c_lines: tuple[tuple[str, str], ...]  # (name, C expression) CSE temporaries
    c_outputs: tuple[str, ...]
    np_lines: tuple[tuple[str, str], ...]
    np_outputs: tuple[str, ...]


def lower(spec) -> Lowered:
    syms = spec.symbols
    trig_map, trig = {}, []
    for s in syms:
        sn, cs = sympy.Symbol(f"sin_{s.name}", real=True), sympy.Symbol(f"cos_{s.name}", real=True)
        trig_map[sympy.sin(s)] = sn
        trig_map[sympy.cos(s)] = cs
    outs = [sympy.sympify(e).xreplace(trig_map) for e in spec.outputs]
    used = set().union(*(e.free_symbols for e in outs))
    trig = tuple(s.name for s in syms if {trig_map[sympy.sin(s)], trig_map[sympy.cos(s)]} & used)
    direct = tuple(s.name for s in syms if s in used)
    from derive.kernels import POINTS

    where = {n: (n, None) for n in spec.inputs if n not in spec.points}
    where.update({c: (n, k) for n in spec.points for k, c in enumerate(POINTS[n].components)})
    if any(where[t][1] is not None for t in trig):
        raise ValueError(f"kernel {spec.name}: a point's coordinate inside sin/cos (the trig pass reads scalars)")
    c_reads = tuple(f"{where[d][0]}[i0 + j]" if where[d][1] is None else f"{where[d][0]}[3 * (i0 + j) + {where[d][1]}]"
                    for d in direct)
    np_reads = tuple(where[d][0] if where[d][1] is None else f"{where[d][0]}[..., {where[d][1]}]" for d in direct)
    temps, reduced = sympy.cse(outs, symbols=sympy.numbered_symbols("t"), order="canonical")
    cp, npp = CPrinter(), NPrinter({"fully_qualified_modules": True})
    # In C the direct inputs are pointers; their per-sample values are named `<input>_`.
    rename = {s: sympy.Symbol(f"{s.name}_", real=True) for s in syms}
    unused = tuple(v for name in trig for v in (f"sin_{name}", f"cos_{name}")
                   if sympy.Symbol(v, real=True) not in used)
    return Lowered(
        trig=trig,
        unused=unused,
        direct=direct,
        c_reads=c_reads,
        unused_inputs=tuple(n for n in spec.inputs if n not in {where[d][0] for d in direct + trig}),
        np_reads=np_reads,
        c_lines=tuple((str(t), cp.doprint(e.xreplace(rename))) for t, e in temps),
        c_outputs=tuple(cp.doprint(e.xreplace(rename)) for e in reduced),
        np_lines=tuple((str(t), npp.doprint(e)) for t, e in temps),
        np_outputs=tuple(npp.doprint(e) for e in reduced),
    )
