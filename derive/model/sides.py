"""The side sign u(l, r) and the rules that follow from u being +1 or -1.

The paper writes every left/right difference through u(l, r) = +1 (left wheel),
-1 (right wheel).  A rotation whose own-frame angle is ``u*x`` has
``sin(u*x) = u*sin(x)`` and ``cos(u*x) = cos(x)``, and ``u**2 = 1``: these hold
exactly for u in {+1, -1} and are the only rewrites the derivation applies
to u.  ``tests/test_frames.py`` checks them at both values.
"""
from __future__ import annotations

import sympy

from derive.symbols import sym

u = sym("u")
SIDES = (1, -1)


def reduce_side(expr):
    """Rewrite ``expr`` with sin(u x) -> u sin x, cos(u x) -> cos x, u**k -> u**(k mod 2)."""

    def _odd_arg(arg):
        coeff, rest = arg.as_independent(u, as_Add=False)
        if rest == u:
            return coeff
        return None

    def _trig(e):
        if isinstance(e, (sympy.sin, sympy.cos)):
            c = _odd_arg(e.args[0])
            return c is not None
        return False

    def _rewrite(e):
        c = _odd_arg(e.args[0])
        if isinstance(e, sympy.sin):
            return u * sympy.sin(c)
        return sympy.cos(c)

    expr = sympy.sympify(expr).replace(_trig, _rewrite)
    expr = expr.replace(
        lambda e: e.is_Pow and e.base == u and e.exp.is_Integer and (e.exp > 1 or e.exp < 0),
        lambda e: u ** (int(e.exp) % 2),
    )
    return expr


def reduce_side_matrix(m):
    return m.applyfunc(lambda e: reduce_side(sympy.expand(e)))
