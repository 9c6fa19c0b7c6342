"""What the model derives for each equation number, and which kernels implement it.

Each equation is registered on its model function (``@equation`` of ``derive.model``, in the module of its
section); this module collects the registrations and makes each a ``Derivation``.  The audit compares each
printed form (``derive/paper``) with the derived form of the same name here.  A ``relation`` form is checked by
substituting the derived solution into the printed relation.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from derive.compare import Domain
from derive.model import registered
from derive import symbols
from derive.symbols import BY_NAME, sym


@dataclass(frozen=True)
class Approximation:
    """A printed form that is the derived one with a term dropped: ``expr`` the derived form without it, ``dropped``
    what is dropped (in words), ``stated`` whether the paper says it drops it, ``text`` what the paper's text says
    about it (quoted, with its line).  The audit measures the size of what is dropped; an approximation the paper
    does not state gives the verdict ``unstated-approximation``."""

    expr: object
    dropped: str
    stated: bool
    text: str


@dataclass(frozen=True)
class Derivation:
    number: int
    name: str  # physical name, as in the API: its model function's
    how: str  # one sentence: what it is derived from
    forms: dict  # form name -> SymPy Matrix/Expr, or for "relation" a {symbol: solution} dict
    # Where this derivation is compared wider or narrower than the symbol table's physical domains
    # (derive.symbols.DOMAINS), and why: {symbol: Domain}.  ``domains`` is the whole sampling box.
    sample: dict = field(default_factory=dict)
    definition: bool = False  # a law or definition: nothing to derive (verdict "definition")
    quantity: str = ""  # symbol-table name of the scalar its "value" form computes (for the mirror rule)
    # form -> Approximation: where the printed form is the derived one with a term dropped
    approximations: dict = field(default_factory=dict)
    # symbol -> (its value, where the text defines it): substituted into the printed forms before they
    # are compared (l_I of (18) is "the length of the tie rod", |HI|)
    given: dict = field(default_factory=dict)
    # a balance's terms, for the report's table of each force's point, arm and direction (derive.terms.TermTable)
    terms: object = None

    @property
    def kernels(self) -> tuple[str, ...]:
        """The kernels that implement this equation: every kernel and solver spec that cites it (derive/kernels.py)."""
        from derive.kernels import implementing

        return implementing(self.number)

    @property
    def domains(self) -> dict:
        """{symbol: Domain} for every variable of the forms that the symbol table gives a domain,
        with this derivation's stated ``sample`` over it."""
        free = set()
        for f in self.forms.values():
            # a relation's solved symbols are substituted, not sampled
            free |= set().union(*(v.free_symbols for v in f.values())) if isinstance(f, dict) else f.free_symbols
        for a in self.approximations.values():
            free |= a.expr.free_symbols
        out = {s: Domain(*BY_NAME[s.name].domain) for s in free if BY_NAME[s.name].domain}
        out.update(self.sample)
        missing = sorted(s.name for s in free - set(out) - {sym("u")} if s not in self.given)
        if missing:
            raise ValueError(f"({self.number}): no physical domain for {missing}: add it to derive.symbols.DOMAINS "
                             "(or state where this derivation samples it)")
        return dict(sorted(out.items(), key=lambda kv: kv[0].name))


def derivation(number, model, how, forms=None, any_angle=False, **kw):
    """The derivation of equation ``number`` by model function ``model``: its name is the function's,
    its form by default the function's value (whose symbol is then the equation's quantity); ``forms`` a tuple
    of names: each of them the function's value (a frame, factored and expanded); ``any_angle``: every angle
    of the forms compared at any angle (a rotation matrix holds for all of them), before ``sample``."""
    if forms is None:
        forms = {"value": model()}
        if len(model.outputs) == 1 and model.outputs[0] in BY_NAME:
            kw.setdefault("quantity", model.outputs[0])
    elif isinstance(forms, tuple):
        value = model()
        forms = dict.fromkeys(forms, value)
    if any_angle:
        free = set().union(*(f.free_symbols for f in forms.values() if not isinstance(f, dict)))
        kw["sample"] = {**{s: ANY_ANGLE for s in free if BY_NAME[s.name].unit == "rad"}, **kw.get("sample", {})}
    return Derivation(number, model.__name__, how, forms, **kw)


def derivations() -> dict[int, Derivation]:
    """Every derivation by number, as the model functions register them (``derive.model.equation``).  Built once
    per process (about a second and a half of SymPy); each call returns its own dict of the same (frozen)
    derivations."""
    if not _DERIVED:
        _DERIVED.update((r.number, derivation(r.number, r.model, r.how, **r.derivation_options()))
                        for r in registered().values())
    return dict(_DERIVED)


_DERIVED: dict[int, Derivation] = {}

# Frames and unit vectors are compared past ±90°: they hold at every angle.
ANY_ANGLE = Domain(*symbols.ANY_ANGLE)
