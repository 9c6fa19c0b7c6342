"""The physical unit of an expression, from the symbol table's units (for the audit's evidence).

Each symbol's unit (``derive.symbols``: "m", "rad/s", "N s/m", ...) becomes a product of
base-unit symbols; an expression's unit follows the usual rules (a product multiplies, a
sum takes its terms' common unit, a trigonometric function is dimensionless, an inverse
one gives radians).  ``None`` where the rules cannot tell (an unknown symbol, a sum of
unlike terms); the report then prints "?".
"""
from __future__ import annotations

import sympy

from derive.symbols import BY_NAME

_RAD = sympy.Symbol("rad", positive=True)
_TRIG = (sympy.sin, sympy.cos, sympy.tan, sympy.cot, sympy.sec, sympy.csc, sympy.exp, sympy.sign)
_INVERSE = (sympy.asin, sympy.acos, sympy.atan, sympy.acot, sympy.atan2)


def parse_unit(text: str):
    """'N s/m' -> N*s/m as a product of base-unit symbols; '1' -> 1."""
    num, _, den = text.partition("/")

    def product(part):
        out = sympy.Integer(1)
        for tok in part.split():
            if tok == "1":
                continue
            base, _, power = tok.partition("^")
            out *= sympy.Symbol(base, positive=True) ** int(power or 1)
        return out

    return product(num) / product(den)


def unit_of(expr, memo=None):
    """The unit of ``expr`` (a SymPy product of base-unit symbols), or None if it cannot be told."""
    memo = {} if memo is None else memo
    if isinstance(expr, sympy.MatrixBase):
        return _common([unit_of(e, memo) for e in expr if not e.is_Number])
    expr = sympy.sympify(expr)
    if expr in memo:
        return memo[expr]
    if expr.is_Number:
        out = sympy.Integer(1)
    elif expr.is_Symbol:
        row = BY_NAME.get(expr.name)
        out = parse_unit(row.unit) if row is not None else None
    elif expr.is_Add:
        out = _common([unit_of(a, memo) for a in expr.args if not a.is_Number])
    elif expr.is_Mul:
        out = sympy.Integer(1)
        for a in expr.args:
            ua = unit_of(a, memo)
            out = None if out is None or ua is None else out * ua
    elif expr.is_Pow:
        ub = unit_of(expr.base, memo)
        out = None if ub is None else (sympy.Integer(1) if ub == 1 else
                                       (ub ** expr.exp if expr.exp.is_Number or ub == _RAD else None))
    elif isinstance(expr, _TRIG):
        out = sympy.Integer(1)
    elif isinstance(expr, _INVERSE):
        out = _RAD
    elif isinstance(expr, sympy.Abs):
        out = unit_of(expr.args[0], memo)
    else:
        out = None
    memo[expr] = out
    return out


def _common(units):
    """The one unit of a sum's terms; terms that differ only by radians (rad is a ratio, as in
    ω r_e against V_F) agree, and the sum takes the one with the fewest."""
    if not units:
        return sympy.Integer(1)
    if any(x is None for x in units):
        return None
    distinct = sorted(set(units), key=sympy.srepr)
    if len(distinct) == 1:
        return distinct[0]
    if len({x.subs(_RAD, 1) for x in distinct}) == 1:
        return min(distinct, key=lambda x: (sympy.degree(x, _RAD) if x.is_polynomial(_RAD) else 0, sympy.srepr(x)))
    return None


def unit_text(unit) -> str:
    """'m/s', 'N m', 'rad', '1'; '?' for an unknown unit."""
    if unit is None:
        return "?"
    metre = sympy.Symbol("m", positive=True)
    if sympy.fraction(unit)[0].has(_RAD) and sympy.fraction(unit)[0].has(metre):
        unit = unit.subs(_RAD, 1)  # an angle times a length is a length (ω r_e is a speed)
    num, den = sympy.fraction(sympy.powsimp(unit))

    def words(part):
        factors = sorted(sympy.Mul.make_args(part), key=lambda f: f.as_base_exp()[0].name if f != 1 else "")
        out = []
        for f in factors:
            if f == 1:
                continue
            base, power = f.as_base_exp()
            out.append(base.name + (f"^{power}" if power != 1 else ""))
        return " ".join(out)

    n, d = words(num), words(den)
    return (n or "1") + (f"/{d}" if d else "")


def unit_of_text(*exprs) -> str:
    """The unit of one expression, or the common unit of several (a comparison's two sides, so
    that an identically cancelling difference still has its quantity's unit)."""
    memo = {}
    units = [unit_of(e, memo) for e in exprs if not _is_constant(e)]
    return unit_text(_common(units))


def _is_constant(e) -> bool:
    if isinstance(e, sympy.MatrixBase):
        return all(x.is_Number for x in e)
    return sympy.sympify(e).is_Number

