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

``@equation(n, how, block=..., ...)`` on a model function registers it as the derivation of equation (n), the
one place the number is written outside the printed record and the cross-checks: what the audit compares
(``derive.equations`` collects the registrations), the block of Fig. 22 it belongs to (``derive.graph``) and,
with ``kernel=``, that the function is the equation's kernel (``derive.kernels``).
"""
from __future__ import annotations

import ast
import functools
import importlib
import inspect
import pkgutil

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


# --- registration: each equation stated once, on its model function ----------------------------

# What @equation says of the derivation beyond its function (derive.equations.Derivation's fields, and
# ``any_angle``), and of the kernel (derive.kernels.kernel's options, and ``also``).
DERIVATION_OPTIONS = ("forms", "sample", "definition", "quantity", "approximations", "given", "terms", "any_angle")
KERNEL_OPTIONS = ("cites", "name", "note", "rename", "notes", "any_angle", "widen")


class Registration:
    """Equation ``number`` as its model function ``model`` derives it: ``how`` (one sentence: what it is derived
    from), the block of Fig. 22 it belongs to (``derive.graph.BLOCKS``), the derivation's options and, where the
    function is this equation's kernel, the kernel's options (``kernel``; None: no kernel of its own)."""

    __slots__ = ("number", "model", "how", "block", "options", "kernel", "where")

    def __init__(self, number, model, how, block, options, kernel, where):
        self.number, self.model, self.how, self.block = number, model, how, block
        self.options, self.kernel, self.where = options, kernel, where

    def derivation_options(self) -> dict:
        """The options with every callable (a form built from the model, evaluated only now) called."""
        return {k: v() if callable(v) else v for k, v in self.options.items()}


_REGISTERED: dict[int, Registration] = {}


def equation(number: int, how: str, *, block: str, kernel=None, **options):
    """Register the decorated function (a model function, or a balance's free body) as the derivation of
    equation ``number``: the one place the number is written outside its printed record and its checks.

    how: one sentence, what it is derived from; block: its block of Fig. 22 (an id of derive.graph.BLOCKS);
    options: what the derivation says beyond the function (``DERIVATION_OPTIONS``: forms, a wider sampling
    domain and why, definition=True for a law or definition, ...; a value that is a callable is called when
    the derivations are built, so a form built from the model costs nothing at import); kernel: True, or a dict
    of ``derive.kernels.kernel``'s options, where the function is the equation's kernel (``also``: the other
    equations it implements, in the order its documentation cites them; by default the function's other
    registered equations, in number order).  Returns the function unchanged."""
    bad = sorted(set(options) - set(DERIVATION_OPTIONS))
    if kernel not in (None, True) and not isinstance(kernel, dict):
        raise ValueError(f"({number}): kernel= takes True or a dict of kernel options")
    bad += sorted(set(kernel if isinstance(kernel, dict) else ()) - set(KERNEL_OPTIONS))
    if bad:
        raise ValueError(f"({number}): unknown options {bad} (derivation: {DERIVATION_OPTIONS}; kernel: "
                         f"{KERNEL_OPTIONS})")

    def register(fn):
        where = f"{fn.__module__}.{fn.__qualname__}"
        old = _REGISTERED.get(number)
        if old is not None and old.where != where:
            raise ValueError(f"equation ({number}) registered twice: {old.where} and {where}")
        _REGISTERED[number] = Registration(number, fn, how, block, options,
                                           {} if kernel is True else kernel, where)
        return fn

    return register


def registered() -> dict[int, Registration]:
    """Every equation's registration by number, the modules of this package imported once (discovered, as
    derive/paper's records and derive/checks' checks are); in number order, whatever order the modules
    happened to be imported in."""
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        importlib.import_module(f"{__name__}.{info.name}")
    return dict(sorted(_REGISTERED.items()))


def components(vector) -> dict:
    """A direction's forms by its components λ, μ, ν."""
    return dict(zip(("lambda", "mu", "nu"), vector))
