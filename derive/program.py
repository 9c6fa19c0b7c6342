"""Straight-line programs: a kernel's algebra as a list of assignments, and their exact derivatives (forward mode).

An expression that is the derivative of a large one (the equations of motion in the closure's angles, through the
upright's rotation and the closure's Jacobian) is, as a SymPy tree, far larger than the program that computes it:
differentiating the tree costs minutes where differentiating the program, assignment by assignment with the chain
rule, costs a fraction of a second and gives the same values.  A ``Program`` holds the assignments ``(symbol,
expression)`` in order, each expression in the inputs and earlier symbols; ``add`` appends the common-subexpression
elimination of a list of expressions, ``d`` the derivative of an expression along a direction (a set of seeds: an
input's derivative, 1 for the input it differentiates by), each assignment's derivative appended once and reused.
Higher derivatives are derivatives of derivatives.  The emitter prints the assignments as they are (a kernel's
``lets``); ``function`` makes a Python function of them (a test's 30-digit reference, a check's NumPy twin).
"""
from __future__ import annotations

import sympy


class Program:
    """Assignments ``lets`` [(symbol, expression)], each expression in the inputs and the symbols before it."""

    def __init__(self, prefix: str = "w"):
        self.lets: list[tuple[sympy.Symbol, sympy.Expr]] = []
        self.value: dict = {}
        self.index: dict = {}
        self._names = sympy.numbered_symbols(prefix, real=True)
        self._d: dict = {}  # (symbol, direction) -> its derivative (a symbol of the program, or a number)
        self.seeds: dict = {}  # direction -> {input symbol: its derivative along it}
        self._memo: dict = {}  # expression -> the symbol assigned it

    def let(self, expr) -> sympy.Expr:
        """``expr`` as one symbol of the program (an atom is itself), every operation in it an assignment of its own
        (so that a derivative is a few operations an assignment, never the derivative of a large expression), an
        expression already assigned not assigned again."""
        expr = sympy.sympify(expr)
        if expr.is_Atom:
            return expr
        hit = self._memo.get(expr)
        if hit is not None:
            return hit
        args = [a if a.is_Atom or not isinstance(a, sympy.Expr) else self.let(a) for a in expr.args]
        node = expr.func(*args) if any(a is not b for a, b in zip(args, expr.args)) else expr
        hit = self._memo.get(node)
        if hit is None:
            hit = next(self._names)
            self._append(hit, node)
            self._memo[node] = hit
        self._memo[expr] = hit
        return hit

    def _append(self, s, expr):
        self.index[s] = len(self.lets)
        self.lets.append((s, expr))
        self.value[s] = expr

    def add(self, exprs) -> list:
        """The expressions, common subexpressions eliminated into assignments, each as one symbol (or atom)."""
        temps, reduced = sympy.cse(list(exprs), symbols=sympy.numbered_symbols("fw_cse", real=True), order="canonical")
        renamed = {}
        for s, e in temps:
            renamed[s] = self.let(e.xreplace(renamed))
        return [self.let(e.xreplace(renamed)) for e in reduced]

    def direction(self, name, seeds: dict):
        """Declare direction ``name``: {input symbol: its derivative along it} (the others' are 0)."""
        self.seeds[name] = {sympy.sympify(k): sympy.sympify(v) for k, v in seeds.items()}
        return name

    def d(self, expr, direction) -> sympy.Expr:
        """The derivative of ``expr`` (in the inputs and the program's symbols) along ``direction``, as one symbol
        of the program (or a number): the chain rule through every assignment it depends on, each assignment's
        derivative made once."""
        expr = sympy.sympify(expr)
        if expr in self.value:
            return self._dsym(expr, direction)
        return self.let(self._chain(expr, direction))

    def _chain(self, expr, direction):
        seeds = self.seeds[direction]

        def dof(a):
            if a in self.value:
                return self._d[(a, direction)]
            return seeds.get(a, sympy.S.Zero) if a.is_Symbol else sympy.S.Zero  # a number's is 0

        if expr.is_Atom:
            return dof(expr) if expr.is_Symbol else sympy.S.Zero
        # one operation on atoms (what ``let`` assigns): its rule applied directly, far cheaper than SymPy's diff
        ds = [dof(a) if isinstance(a, sympy.Expr) and a.is_Atom else None for a in expr.args]
        if None not in ds:
            if expr.is_Add:
                return sympy.Add(*ds)
            if expr.is_Mul:
                a = expr.args
                return sympy.Add(*(d * sympy.Mul(*a[:i], *a[i + 1:]) for i, d in enumerate(ds) if d != 0))
            if expr.is_Pow and expr.exp.is_Number:
                return expr.exp * expr.base ** (expr.exp - 1) * ds[0] if ds[0] != 0 else sympy.S.Zero
            if isinstance(expr, sympy.Function) and not isinstance(expr, sympy.core.function.AppliedUndef):
                return sympy.Add(*(expr.fdiff(i + 1) * d for i, d in enumerate(ds) if d != 0))
        total = sympy.S.Zero
        for s in sorted(expr.free_symbols, key=sympy.default_sort_key):
            ds = self._d[(s, direction)] if s in self.value else seeds.get(s, sympy.S.Zero)
            if ds != 0:
                total += expr.diff(s) * ds
        return total

    def _dsym(self, s, direction):
        key = (s, direction)
        if key in self._d:
            return self._d[key]
        # the assignments s depends on whose derivative is not yet made, made first, in program order (no recursion:
        # a chain of assignments can be thousands long)
        need, stack = set(), [s]
        while stack:
            t = stack.pop()
            if t in need or (t, direction) in self._d:
                continue
            need.add(t)
            stack.extend(v for v in self.value[t].free_symbols if v in self.value)
        for t in sorted(need, key=self.index.__getitem__):
            self._d[(t, direction)] = self.let(self._chain(self.value[t], direction))
        return self._d[key]

    def needed(self, outputs) -> list:
        """The assignments the outputs depend on, in program order."""
        need, stack = set(), [v for e in outputs for v in sympy.sympify(e).free_symbols if v in self.value]
        while stack:
            t = stack.pop()
            if t not in need:
                need.add(t)
                stack.extend(v for v in self.value[t].free_symbols if v in self.value)
        return [(t, e) for t, e in self.lets if t in need]


def function(inputs, lets, outputs, module: str = "numpy"):
    """A Python function of ``inputs`` (symbols) computing ``outputs`` through the assignments ``lets``, printed
    for ``module`` ("numpy" or "mpmath"): f(*inputs) -> [output values]."""
    from sympy.printing.numpy import NumPyPrinter
    from sympy.printing.pycode import MpmathPrinter

    printer = {"numpy": NumPyPrinter, "mpmath": MpmathPrinter}[module]()
    names = {s: f"a{k}" for k, s in enumerate(inputs)}
    names.update({s: f"v{k}" for k, (s, _) in enumerate(lets)})
    rename = {s: sympy.Symbol(n) for s, n in names.items()}
    lines = [f"def f({', '.join(names[s] for s in inputs)}):"]
    lines += [f"    {names[s]} = {printer.doprint(e.xreplace(rename))}" for s, e in lets]
    lines.append(f"    return [{', '.join(printer.doprint(sympy.sympify(e).xreplace(rename)) for e in outputs)}]")
    src = "\n".join(lines)
    env = {m: __import__(m) for m in ("numpy", "mpmath", "functools", "math")}
    exec(compile(src, "<program>", "exec"), env)
    return env["f"]
