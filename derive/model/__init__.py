"""The SymPy model of the paper, one module per section, built from the text's definitions.

A model function is a plain function of the paper's quantities: its parameters are names of the
symbol table (``derive.symbols``), in the order a kernel takes them, and a parameter annotated
``Point`` is a point given by its three xyz coordinates.  Its return annotation names what it
computes: a symbol of the table, several separated by commas (a vector), or a point.  Keyword-only
parameters are options of the derivation (``exact=``, ``mode=``), not inputs.  The first line of its
docstring says what it is, for a user (it becomes the kernel's summary).

``@symbolic`` lets it be called with any of its inputs left out: each missing one is the table's
symbol of that name (a point: its coordinates).  So ``road_frame()`` is (1) in the paper's symbols,
and ``spindle_direction_kingpin(alpha_K=expr)`` is (10) with α_K replaced.  A kernel spec is made
from the function alone (``derive.kernels.kernel``): nothing it says is stated twice.
"""
from __future__ import annotations

import ast
import functools
import inspect

import sympy

from derive.symbols import BY_NAME, POINTS, Point, sym


def point(name: str) -> sympy.Matrix:
    """The xyz coordinates (x_n, y_n, z_n) of the paper's point ``name`` (a, h, i, p, q, ...)."""
    return sympy.Matrix([sym(c) for c in POINTS[name].components] if name in POINTS
                        else [sym(f"{c}_{name}") for c in "xyz"])


def at(expr, **values):
    """``expr``, written in the paper's symbols, with the named symbols replaced by ``values`` (a
    point's name: its three coordinates by the column given)."""
    subs = {}
    for k, v in values.items():
        if k in POINTS and isinstance(v, sympy.MatrixBase):
            subs.update({s: c for s, c in zip(point(k), v) if c is not s})
        elif v is not sym(k):
            subs[sym(k)] = v
    return expr.xreplace(subs) if subs else expr


def _literal(annotation):
    """An annotation's value: under ``from __future__ import annotations`` a string annotation
    arrives as the source text of the string."""
    if isinstance(annotation, str) and annotation[:1] in "'\"" and annotation[-1:] == annotation[:1]:
        return ast.literal_eval(annotation)
    return annotation


def _is_point(param) -> bool:
    """A parameter annotated Point (or "Point"); any other annotation is refused, so that a misspelt
    one never turns a point into the scalar of the same name."""
    annotation = _literal(param.annotation)
    if annotation in ("Point", Point):
        return True
    if annotation is not param.empty:
        raise ValueError(f"parameter {param.name!r}: the only annotation a model function's input takes is "
                         f"Point, not {annotation!r}")
    return False


def symbolic(fn):
    """Make ``fn`` a model function: inputs left out are the symbol table's symbols (see above)."""
    sig = inspect.signature(fn)
    inputs = tuple(n for n, p in sig.parameters.items() if p.kind is p.POSITIONAL_OR_KEYWORD)
    points = tuple(n for n in inputs if _is_point(sig.parameters[n]))
    for n in inputs:
        if n not in points and n not in BY_NAME:
            raise ValueError(f"model function {fn.__name__}: parameter {n!r} is not in the symbol table")
    returns = _literal(sig.return_annotation)
    if returns is sig.empty or not isinstance(returns, str):
        raise ValueError(f"model function {fn.__name__}: its return annotation must name what it computes")
    outputs = tuple(r.strip() for r in returns.split(","))
    for r in outputs:
        if r not in BY_NAME and r not in POINTS:
            raise ValueError(f"model function {fn.__name__}: returns {r!r}, neither a symbol nor a point")
    if not (fn.__doc__ or "").strip():
        raise ValueError(f"model function {fn.__name__}: needs a docstring (its first line is the summary)")

    @functools.wraps(fn)
    def model(*args, **kwargs):
        bound = sig.bind_partial(*args, **kwargs)
        for n in inputs:
            if n not in bound.arguments:
                bound.arguments[n] = point(n) if n in points else sym(n)
        return fn(*bound.args, **bound.kwargs)

    model.inputs, model.points, model.outputs = inputs, points, outputs
    model.summary = fn.__doc__.strip().splitlines()[0].strip()
    return model
