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


# The inverse functions the C runtime computes (fw_atan2 and the others): long dependency chains each, one
# division or square root among them.  Inline in a loop with the rest of a sample's algebra, the chain of a whole
# sample is longer than the processor's window holds, and the loop waits on it; in a loop of their own over the
# block, several samples' chains overlap.
INVERSE = (sympy.atan2, sympy.asin, sympy.acos, sympy.atan)
# A staged kernel keeps at most this many values of each sample in block arrays between its passes.  Staged with
# its 37, closure_outputs took 170-204 ns per state against 88-112 in one pass (three interleaved runs, the same bits).
STAGED_LIVE_MAX = 8


@dataclass(frozen=True)
class Staging:
    """A kernel's algebra in three passes over the block (the C backend's kernels with inverse functions):
    ``first`` the temporaries the inverse functions' arguments need, and ``args`` those arguments
    ((symbol, expression), each kept in a block array); ``calls`` the inverse functions of the kept arguments
    ((result symbol, the call in the argument symbols)); ``live`` the values of the first pass the third uses
    (temporaries and sin/cos, kept in block arrays); ``second`` the other temporaries, and ``outputs``, in terms
    of the results, the live values and the inputs.  The same arithmetic as the one pass: the same bits (see staging)."""

    first: tuple[tuple[object, object], ...]
    args: tuple[tuple[object, object], ...]
    calls: tuple[tuple[object, object], ...]
    live: tuple[object, ...]
    second: tuple[tuple[object, object], ...]
    outputs: tuple[object, ...]


def staging(temps, reduced, inputs) -> Staging | None:
    """The three passes of a CSE'd kernel (temps, reduced; ``inputs`` its per-sample input symbols, which the
    third pass reads again rather than keeping them), or None: without an inverse function, with one inside
    another's argument (directly or through a temporary), with a result in a sum or product of more than two
    terms (whose printed order, and so its rounding, could change), or with more than STAGED_LIVE_MAX values
    to keep between the passes."""
    exprs = [e for _, e in temps] + list(reduced)
    calls = []
    for e in exprs:
        for node in sympy.preorder_traversal(e):
            if node.func in INVERSE and node not in calls:
                calls.append(node)
    if not calls:
        return None
    defined = {t: e for t, e in temps}
    need = set()
    stack = [sym for c in calls for a in c.args for sym in a.free_symbols]
    while stack:
        sym = stack.pop()
        if sym in defined and sym not in need:
            need.add(sym)
            stack.extend(defined[sym].free_symbols)
    # one inside another's argument, directly or through a temporary
    if any(x.has(*INVERSE) for x in [a for c in calls for a in c.args] + [defined[t] for t in need]):
        return None
    results = {c: sympy.Symbol(f"fw_inv{k}", real=True) for k, c in enumerate(calls)}
    args, call_rows = [], []
    for k, (c, r) in enumerate(results.items()):
        names = [sympy.Symbol(f"fw_arg{k}_{j}", real=True) for j in range(len(c.args))]
        args += zip(names, c.args)
        call_rows.append((r, c.func(*names)))
    first = tuple((t, e) for t, e in temps if t in need)
    second = tuple((t, e.xreplace(results)) for t, e in temps if t not in need)
    outputs = tuple(e.xreplace(results) for e in reduced)
    # A sum or product with a result among its terms is printed in the order of its new terms, which C evaluates
    # left to right: with two terms either order gives the same bits, with more it may not (then: one pass)
    placeholders = set(results.values())
    for e in [e for _, e in second] + list(outputs):
        for node in sympy.preorder_traversal(e):
            if isinstance(node, (sympy.Add, sympy.Mul)) and len(node.args) > 2 and node.free_symbols & placeholders:
                return None
    # what the last pass uses and neither reads again (an input), computes (a temporary of its own) nor takes from
    # the second (a result): a temporary of the first pass, or a sin/cos of the trig pass, kept between the passes
    used = set().union(*(e.free_symbols for _, e in second), *(e.free_symbols for e in outputs))
    live = tuple(sorted(used - set(inputs) - {t for t, _ in second} - placeholders, key=lambda x: x.name))
    if len(live) > STAGED_LIVE_MAX:
        return None
    return Staging(first, tuple(args), tuple(call_rows), live, second, outputs)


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
    staged: Staging | None = None  # the same algebra in three passes, where the kernel has inverse functions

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
    lets = tuple((s, dag.xreplace(e, trig_map)) for s, e in spec.lets)  # a straight-line program's: as they are
    used = dag.free_symbols(*outs, *(e for _, e in lets))
    trig = tuple(s.name for s in syms if {trig_map[sympy.sin(s)], trig_map[sympy.cos(s)]} & used)
    direct = tuple(s.name for s in syms if s in used)
    from derive.kernels import POINTS

    where = {n: (n, None) for n in spec.inputs if n not in spec.points}
    where.update({c: (n, k) for n in spec.points for k, c in enumerate(POINTS[n].components)})
    if any(where[t][1] is not None for t in trig):
        raise ValueError(f"kernel {spec.name}: a point's coordinate inside sin/cos (the trig pass reads scalars)")
    temps, reduced = sympy.cse(outs, symbols=sympy.numbered_symbols("t"), order="canonical")
    temps = list(lets) + temps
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
        staged=staging(temps, reduced, syms),
    )
