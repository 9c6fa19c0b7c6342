"""What the model derives for each equation number, and which kernels implement it.

Each equation is registered on its model function (``@equation`` of ``derive.model``, in the module of its
section); this module collects the registrations and makes each a ``Derivation``.  The audit compares each
printed form (``derive/paper``) with the derived form of the same name here.  A ``relation`` form is checked by
substituting the derived solution into the printed relation.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy

from derive.compare import Domain
from derive.model import registered
from derive import symbols
from derive.symbols import BY_NAME, sym


# what an Approximation's ``angle`` expression is written in: the form's value
APPROXIMATION_VALUE = sympy.Symbol("value", real=True)


# The remarks of the text on small angles and simplification, which a reader may take for a statement of an
# approximation of (12), (40) or (67); none names them (no equation number of the three is cited anywhere else)
_REMARK_169_176 = ("line 176 (on Fig. 9 and (8)): 'ロール角、ピッチ角、キングピンの下端変位による影響はきわめて小さい。これは実際上の"
                   "ロール角、ピッチ角が微小であることから明らかである' (the effect of roll and pitch is very small, as "
                   "they are small in practice) measures their effect on (8), which is exact; it drops nothing")
_REMARK_204 = ("line 204 (on Fig. 10 and (9)): '計算の便宜上ピッチ角は0としてある' (pitch set to 0 for convenience) is said of "
               "that figure's computation only; where the authors set the pitch to 0, they say so")
_REMARK_847 = ("line 847 (§6): '実用上簡略化(あるいは線型化)して差し支えない関係も多いと思われる' (many relations may be simplified "
               "or linearised in practice) names no relation and leaves the simplification to a later report "
               "(後日あらためて報告する); the relations as printed are the unsimplified ones")
REMARKS = f"{_REMARK_169_176}; {_REMARK_204}; {_REMARK_847}"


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
    # the remarks of the text near it that a reader may take for a statement of it, and why they are not (quoted,
    # with their lines), or ""
    remarks: str = ""
    # where the exact form is the project's reading of the text's definition, not the text itself: what the text
    # says (quoted, with its line) and how the project reads it, or ""
    reading: str = ""
    # (symbol, expression of ``value``) where the form is a function of an angle (tan ψ): the worked example gives
    # the angle, exact and printed, in degrees; ``value`` stands for the form's value
    angle: tuple | None = None
    # why the relative size at the worked example is what it is, where it is large, or ""
    relative_note: str = ""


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

    def __post_init__(self):
        if self.definition and self.approximations:
            raise ValueError(f"({self.number}): a definition has nothing derived to approximate: a printed form that "
                             "is the derived one with a term dropped is no definition")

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
