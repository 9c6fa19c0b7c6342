"""SymPy walks that visit a shared subexpression once.

SymPy's ``free_symbols`` and ``xreplace`` walk an expression as a tree: a subexpression that
appears a thousand times is walked a thousand times.  The member loads (block-by-block Cramer,
its placeholders substituted) and the closure's Newton step share their subexpressions so much
that the tree is 10^7 nodes where the distinct ones are 10^4.  These walks remember each node
they have seen (by identity: SymPy's cache makes equal subexpressions one object where they were
built from the same parts) and give the results SymPy's walks give.
"""
from __future__ import annotations

import sympy


def _entries(expr):
    return list(expr) if isinstance(expr, sympy.MatrixBase) else [sympy.sympify(expr)]


def free_symbols(*exprs) -> set:
    """The symbols of the expressions (or matrices) ``exprs``, as the union of their ``free_symbols``.
    A node that binds symbols (an integral, a derivative, a lambda) asks SymPy for its own."""
    out, seen = set(), set()
    stack = [e for x in exprs for e in _entries(x)]
    while stack:
        e = stack.pop()
        if id(e) in seen:
            continue
        seen.add(id(e))
        if e.is_Symbol:
            out.add(e)
        elif getattr(e, "bound_symbols", None):
            out |= e.free_symbols
        else:
            stack.extend(a for a in e.args if isinstance(a, sympy.Basic))
    return out


def xreplace(expr, rule):
    """``expr.xreplace(rule)`` (an expression or a matrix, entry by entry), each distinct node rebuilt once."""
    memo = {}  # id -> (the node's replacement, the node: kept alive so that its id stays its own)

    def walk(e):
        hit = memo.get(id(e))
        if hit is not None:
            return hit[0]
        if e in rule:
            r = rule[e]
        elif e.args:
            args = tuple(walk(a) if isinstance(a, sympy.Basic) else a for a in e.args)
            r = e.func(*args) if any(x is not y for x, y in zip(args, e.args)) else e
        else:
            r = e
        memo[id(e)] = (r, e)
        return r

    if isinstance(expr, sympy.MatrixBase):
        return type(expr)(expr.rows, expr.cols, [walk(e) for e in expr])
    return walk(sympy.sympify(expr))



def diff(expr, seeds):
    """The derivative of ``expr`` along ``seeds`` ({symbol: its derivative}, the others' 0; a symbol alone: {s: 1}),
    each distinct node differentiated once, the leaves replaced by their seeds: the sum, product, power and function
    rules as SymPy's own, a node without a seeded symbol 0 at once (SymPy asks each node's ``free_symbols``, a walk
    of its whole subtree, at every level, and would differentiate once per symbol).  A node of another kind asks
    SymPy."""
    if not isinstance(seeds, dict):
        seeds = {seeds: sympy.S.One}
    seeds = {k: sympy.sympify(v) for k, v in seeds.items() if v != 0}
    has, memo = {}, {}  # id -> (whether it holds a seed / its derivative, the node: kept alive so its id stays its own)

    def holds(e):
        hit = has.get(id(e))
        if hit is None:
            hit = (e in seeds) if e.is_Atom else any(holds(a) for a in e.args if isinstance(a, sympy.Basic))
            has[id(e)] = (hit, e)
            return hit
        return hit[0]

    def d(e):
        hit = memo.get(id(e))
        if hit is not None:
            return hit[0]
        if not holds(e):
            r = sympy.S.Zero
        elif e.is_Symbol:
            r = seeds[e]
        elif e.is_Add:
            r = sympy.Add(*[d(a) for a in e.args])
        elif e.is_Mul:
            a = e.args
            r = sympy.Add(*[da * sympy.Mul(*a[:i], *a[i + 1:]) for i, da in enumerate(map(d, a)) if da != 0])
        elif e.is_Pow:
            base, exp = e.args
            r = e * (d(exp) * sympy.log(base) + d(base) * exp / base)
        elif isinstance(e, sympy.Function) and all(isinstance(a, sympy.Expr) for a in e.args):
            r = sympy.Add(*[e.fdiff(i + 1) * da for i, da in enumerate(map(d, e.args)) if da != 0])
        else:
            r = sum((e.diff(k) * v for k, v in seeds.items()), sympy.S.Zero)
        memo[id(e)] = (r, e)
        return r

    if isinstance(expr, sympy.MatrixBase):
        return type(expr)(expr.rows, expr.cols, [d(e) for e in expr])
    return d(sympy.sympify(expr))
