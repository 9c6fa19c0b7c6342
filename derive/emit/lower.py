"""Lower a kernel spec to what every backend prints: trig inputs, direct reads, CSE, operation count.

Every sin/cos of a bare input goes to the trig pass (computed once per
input, block-wise); the remaining expression is common-subexpression
eliminated, once, for all backends.  The result is SymPy and data, no code:
each backend prints it with its own printer (``derive.emit.backend``).
"""
from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

import sympy

from derive import dag


@dataclass(frozen=True)
class Lowered:
    trig: tuple[str, ...]  # inputs whose sin and cos the trig pass computes
    unused: tuple[str, ...]  # of those sin_/cos_ values, the ones the algebra does not use
    direct: tuple[str, ...]  # scalars (inputs, or coordinates of point inputs) read directly in the algebra pass
    reads: tuple[tuple[str, int | None], ...]  # for each of direct: (its input, its coordinate in a point or None)
    unused_inputs: tuple[str, ...]  # arguments the expression does not depend on (kept for a uniform signature)
    inputs: tuple[object, ...]  # the spec's symbols (backends that rename the inputs' per-sample values rename these)
    temps: tuple[tuple[object, object], ...]  # (symbol, SymPy expression) CSE temporaries, in evaluation order
    reduced: tuple[object, ...]  # the outputs in terms of the temporaries, row-major
    ops: tuple[tuple[str, int], ...]  # sympy.count_ops over temps and outputs: (operation, count), most first

    @property
    def n_ops(self) -> int:
        return sum(n for _, n in self.ops)


def count_ops(exprs) -> tuple[tuple[str, int], ...]:
    """Operations of the algebra pass (sin/cos of inputs are symbols here), by kind, most frequent first."""
    total = Counter()
    for e in exprs:
        for op, n in sympy.sympify(sympy.count_ops(e, visual=True)).as_coefficients_dict().items():
            if op != 1:
                total[str(op).lower()] += int(n)
    return tuple(sorted(total.items(), key=lambda kv: (-kv[1], kv[0])))


def lower(spec) -> Lowered:
    syms = spec.symbols
    trig_map, trig = {}, []
    for s in syms:
        sn, cs = sympy.Symbol(f"sin_{s.name}", real=True), sympy.Symbol(f"cos_{s.name}", real=True)
        trig_map[sympy.sin(s)] = sn
        trig_map[sympy.cos(s)] = cs
    outs = [dag.xreplace(e, trig_map) for e in spec.outputs]
    used = dag.free_symbols(*outs)
    trig = tuple(s.name for s in syms if {trig_map[sympy.sin(s)], trig_map[sympy.cos(s)]} & used)
    direct = tuple(s.name for s in syms if s in used)
    from derive.kernels import POINTS

    where = {n: (n, None) for n in spec.inputs if n not in spec.points}
    where.update({c: (n, k) for n in spec.points for k, c in enumerate(POINTS[n].components)})
    if any(where[t][1] is not None for t in trig):
        raise ValueError(f"kernel {spec.name}: a point's coordinate inside sin/cos (the trig pass reads scalars)")
    temps, reduced = sympy.cse(outs, symbols=sympy.numbered_symbols("t"), order="canonical")
    unused = tuple(v for name in trig for v in (f"sin_{name}", f"cos_{name}")
                   if sympy.Symbol(v, real=True) not in used)
    return Lowered(
        trig=trig,
        unused=unused,
        direct=direct,
        reads=tuple(where[d] for d in direct),
        unused_inputs=tuple(n for n in spec.inputs if n not in {where[d][0] for d in direct + trig}),
        inputs=tuple(syms),
        temps=tuple(temps),
        reduced=tuple(reduced),
        ops=count_ops([e for _, e in temps] + list(reduced)),
    )
