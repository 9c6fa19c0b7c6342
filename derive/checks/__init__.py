"""Cross-checks: properties the equations must have among themselves.

A cross-check is a small function named after what it establishes, registered to the equation(s)
it checks with ``@cross_check(n, ...)`` (or ``@cross_check(when=predicate)`` for every derivation
the predicate accepts).  It is called as ``check(d, derived, printed)`` with ``d`` the derivation
of the equation checked, ``derived`` all derivations by number and ``printed`` the parsed printed
forms by number, and returns evidence records in the format of :mod:`derive.compare`.  Each record
is tagged with the check's name (``"cross_check"``), so a failure names the function that found it
and carries its counterexample.

The checks live in the modules of this package, one per section of the paper; every module is
imported (discovered), so a new equation's checks need no edit here.
"""
from __future__ import annotations

import importlib
import pkgutil
from dataclasses import dataclass
from typing import Callable

import sympy

from derive.model.sides import u
from derive.symbols import SYMBOLS, sym


@dataclass(frozen=True)
class CrossCheck:
    name: str  # the function's name: what it establishes
    numbers: tuple[int, ...]  # the equations it checks (empty: those ``when`` accepts)
    when: Callable | None
    run: Callable  # run(d, derived, printed) -> evidence

    def applies(self, d) -> bool:
        return d.number in self.numbers if self.numbers else bool(self.when(d))


CHECKS: list[CrossCheck] = []


def cross_check(*numbers, when=None):
    """Register the decorated function as a cross-check of equations ``numbers`` (or of every
    derivation ``when(d)`` accepts)."""
    if bool(numbers) == (when is not None):
        raise ValueError("cross_check takes equation numbers or when=, not both")

    def register(fn):
        if any(c.name == fn.__name__ for c in CHECKS):
            raise ValueError(f"two cross-checks named {fn.__name__}")
        CHECKS.append(CrossCheck(fn.__name__, tuple(numbers), when, fn))
        return fn

    return register


def odd_symbols():
    """Symbols whose value flips sign on the mirrored side (symbol table parity)."""
    return {sym(s.name) for s in SYMBOLS if s.parity == "odd"}


def mirror(expr):
    """The same quantity for the mirror-image state: odd quantities negated and u -> -u."""
    swap = {s: -s for s in odd_symbols() & sympy.sympify(expr).free_symbols}
    swap[u] = -u
    return expr.xreplace(swap)


COSINES = ("lambda", "mu", "nu")  # a direction's forms


def vector(forms, keys="xyz"):
    """The column of ``forms``' entries ``keys``: a point's components "xyz", or a direction's COSINES."""
    return sympy.Matrix([forms[k] for k in keys])


def free(expr):
    """The variables a check samples: every free symbol but the side sign (set per side)."""
    return sympy.sympify(expr).free_symbols - {u}


def registered():
    """Every cross-check, the modules of this package imported once; in the order of their modules'
    names and their place in the module, whatever order the modules happened to be imported in."""
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        importlib.import_module(f"{__name__}.{info.name}")
    return tuple(sorted(CHECKS, key=lambda c: (c.run.__module__, c.run.__code__.co_firstlineno)))


def run_check(check, d, derived, printed):
    evidence = check.run(d, derived, printed)
    if not evidence:
        raise ValueError(f"cross-check {check.name} gave no evidence for ({d.number})")
    return [dict(e, cross_check=check.name) for e in evidence]


def cross_checks_of(d, derived, printed):
    """The evidence of every cross-check of derivation ``d``, in the registry's order."""
    return [e for check in registered() if check.applies(d) for e in run_check(check, d, derived, printed)]


def cross_checks(derived, printed):
    """All cross-checks, as {equation number: [evidence, ...]}."""
    return {n: cross_checks_of(d, derived, printed) for n, d in derived.items()}
