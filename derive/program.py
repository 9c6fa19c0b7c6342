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


_FUNCTIONS = {"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "exp", "log", "sinh", "cosh", "tanh"}


def function(inputs, lets, outputs, module: str = "numpy", absolute: bool = False):
    """A Python function of ``inputs`` (symbols) computing ``outputs`` through the assignments ``lets``, printed
    for ``module`` ("numpy" or "mpmath"): f(*inputs) -> [output values].  ``absolute``: the terms' sizes instead,
    every sum's terms taken by their absolute values and each assignment's value by its own (the size a rounding
    error of each sum is relative to, carried through the program).

    An assignment of one operation on atoms (what ``Program.let`` makes) is printed directly; anything else by
    SymPy's printer for the module (a program of 16 000 assignments prints in a fraction of the time)."""
    from sympy.printing.numpy import NumPyPrinter
    from sympy.printing.pycode import MpmathPrinter

    printer = {"numpy": NumPyPrinter, "mpmath": MpmathPrinter}[module]()
    names = {s: f"a{k}" for k, s in enumerate(inputs)}
    names.update({s: f"v{k}" for k, (s, _) in enumerate(lets)})
    rename = {s: sympy.Symbol(n) for s, n in names.items()}

    def number(a):
        if a.is_Integer:
            return f"{module}.mpf({int(a)})" if module == "mpmath" else repr(float(a))
        if a.is_Rational:
            return f"({module}.mpf({a.p}) / {a.q})" if module == "mpmath" else repr(float(a))
        return None

    def atom(a):
        if a in names:
            return names[a]
        return number(a) if a.is_Number else None

    def code(e, outer):
        e = sympy.sympify(e)
        args = [atom(a) if isinstance(a, sympy.Basic) and a.is_Atom else None for a in e.args]
        text = None
        if e.is_Atom:
            text = atom(e)
        elif None not in args:
            if e.is_Add:
                text = "(" + " + ".join(f"abs({a})" if absolute else a for a in args) + ")"
            elif e.is_Mul:
                text = "(" + "*".join(args) + ")"
            elif e.is_Pow and e.exp.is_Integer:
                text = f"({args[0]})**{int(e.exp)}"
            elif e.is_Pow and e.exp == sympy.S.Half:
                text = f"{module}.sqrt({args[0]})"
            elif e.is_Pow and e.exp == -sympy.S.Half:
                text = f"(1 / {module}.sqrt({args[0]}))"
            elif e.is_Function and type(e).__name__ in _FUNCTIONS:
                name = type(e).__name__
                name = "arc" + name[1:] if module == "numpy" and name.startswith("a") else name
                text = f"{module}.{name}(" + ", ".join(args) + ")"
        if text is None:
            inner = e.replace(lambda x: x.is_Add, lambda x: sympy.Add(*map(sympy.Abs, x.args))) if absolute else e
            text = printer.doprint(inner.xreplace(rename))
        return f"abs({text})" if absolute and outer else text

    lines = [f"def f({', '.join(names[s] for s in inputs)}):"]
    lines += [f"    {names[s]} = {code(e, True)}" for s, e in lets]
    lines.append(f"    return [{', '.join(code(e, False) for e in outputs)}]")
    src = "\n".join(lines)
    env = {m: __import__(m) for m in ("numpy", "mpmath", "functools", "math")}
    exec(compile(src, "<program>", "exec"), env)
    return env["f"]
