"""One corner of the vehicle as the statics and the motion read it: built once, constant for a run.

A :class:`Corner` is to the states (:class:`frontwheel.closure.Closure`, :class:`frontwheel.loads.Loads`) what
MuJoCo's mjModel is to its mjData: the hardpoints (a :class:`frontwheel.hardpoints.DoubleWishbone`, validated
field by field when it was made), their steering linkage, the spring, and what is derived from them, once, when the
Corner is built: the paper's description (:func:`frontwheel.paper.describe`), each side's design pose for each
travel input (its assembly branch and first-order rates, where every solve starts) and the fingerprint of what
moves the linkage.  Built, it is checked to assemble at its own design pose (the closure solved there, on its own
branch): one that does not (the right corner's points given as the left's, the arms swapped) is a GeometryError
with the closure's reason and what looks wrong, since every state of it would be "not assembled".

A Corner is immutable (a frozen dataclass; its arrays read-only), pickles (dask ships it to its workers;
unpickled, it is not built again) and is passed by reference: :func:`frontwheel.closure.solve`,
:func:`frontwheel.loads.solve`, :func:`frontwheel.loads.spindle_loads` and :func:`frontwheel.loads.corner` take it,
and take a plain DoubleWishbone too, made a Corner once per call.  A state records the Corner it was solved for;
two Corners are the same linkage when their fingerprints are equal (built twice from one file, or unpickled).

What the motion adds (masses and inertias, damper, tyre, stops) comes as keyword fields like ``spring``: each a
small frozen dataclass with a stated default (None: not given) and the source of its values, so that
``Corner(hardpoints)`` and every call that takes a Corner keep their meaning.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from frontwheel import _linkage
from frontwheel.hardpoints import LIMITS, DoubleWishbone, GeometryError, PitmanSteering, _number, fingerprint
from frontwheel.paper import PaperGeometry, describe

__all__ = ["Corner", "Spring"]


@dataclass(frozen=True)
class Spring:
    """The suspension spring of (66), F_S = k_S δ: its rate k_S [N/m] and free length l_S(0) [m], each None where
    not given, within the bounds a geometry's are held to (:data:`frontwheel.hardpoints.LIMITS`).  A Corner's
    default is its hardpoints' (Chrono's "Spring Coefficient" and "Free Length"; the TOML's ``spring_rate`` and
    ``spring_free_length``)."""

    rate: float | None = None
    free_length: float | None = None

    def __post_init__(self):
        if self.rate is not None:
            object.__setattr__(self, "rate", _number(self.rate, "spring_rate", positive=True,
                                                     bound=LIMITS["spring_rate"], unit=" N/m"))
        if self.free_length is not None:
            object.__setattr__(self, "free_length", _number(self.free_length, "spring_free_length", positive=True,
                                                            bound=(LIMITS["min_link"], LIMITS["max_link"]), unit=" m"))

    @classmethod
    def of(cls, g: DoubleWishbone) -> Spring:
        """The spring of the hardpoints g (their file's)."""
        return cls(g.spring_rate, g.spring_free_length)


@dataclass(frozen=True, eq=False)
class Corner:
    """One corner, built once from its hardpoints (see the module's docstring).

    hardpoints: the DoubleWishbone (the LEFT corner's; the right is its mirror image, the side a state's input);
    spring: the :class:`Spring` (default None: the hardpoints' own).  Derived when built, read-only: ``paper``, the
    paper's description of the design pose; ``fingerprint``, :func:`frontwheel.hardpoints.fingerprint` of the
    hardpoints (what moves the linkage); ``design``, each side's design pose per travel input
    (:func:`frontwheel._linkage.design_poses`)."""

    hardpoints: DoubleWishbone
    spring: Spring | None = field(default=None, kw_only=True)
    paper: PaperGeometry = field(init=False, repr=False)
    fingerprint: str = field(init=False, repr=False)
    design: dict = field(init=False, repr=False)

    def __post_init__(self):
        g = self.hardpoints
        if not isinstance(g, DoubleWishbone):
            raise TypeError(f"Corner: expected the hardpoints as a DoubleWishbone (frontwheel.geometry), got "
                            f"{type(g).__name__}")
        spring = Spring.of(g) if self.spring is None else self.spring
        if not isinstance(spring, Spring):
            raise TypeError(f"Corner: expected spring= a frontwheel.model.Spring, got {type(spring).__name__}")
        object.__setattr__(self, "spring", spring)
        object.__setattr__(self, "paper", describe(g))
        object.__setattr__(self, "fingerprint", fingerprint(g))
        object.__setattr__(self, "design", _linkage.design_poses(self))
        self._check_design_pose()

    def _check_design_pose(self):
        """The corner assembles at its own design pose (no travel, no steering): the closure solves it on its own
        assembly branch.  One that does not (the right corner's points given as the left's, the arms swapped)
        would give every state 'not assembled'."""
        ok, reason = _linkage.assembles(self)
        if ok:
            return
        g, hints = self.hardpoints, []
        inner = min(g.lower_front[1], g.lower_back[1])
        if g.wheel_centre[1] < inner:
            hints.append("the wheel centre is inboard of the lower arm's body pivots: are these the right corner's "
                         "points? give the left corner's (y to the left, outward)")
        if g.upper_ball[2] < g.lower_ball[2]:
            hints.append("the upper ball joint is below the lower one: are the arms swapped?")
        raise GeometryError(f"the design pose does not assemble: {reason}" + "".join(f"; {h}" for h in hints))

    @classmethod
    def of(cls, corner) -> Corner:
        """``corner`` itself if it is a Corner; the Corner of its hardpoints if it is a DoubleWishbone."""
        if isinstance(corner, cls):
            return corner
        if isinstance(corner, DoubleWishbone):
            return cls(corner)
        raise TypeError(f"expected a frontwheel.model.Corner or a DoubleWishbone (frontwheel.geometry), got "
                        f"{type(corner).__name__}")

    @property
    def name(self) -> str:
        return self.hardpoints.name

    @property
    def steering(self):
        """The steering linkage: a RackSteering or a PitmanSteering (the hardpoints')."""
        return self.hardpoints.steering

    @property
    def pitman(self) -> bool:
        """It steers with a Pitman arm (its steering input the arm's angle α_P, not the rack's travel)."""
        return isinstance(self.hardpoints.steering, PitmanSteering)

    def __repr__(self):
        k, l0 = self.spring.rate, self.spring.free_length
        return (f"<Corner {self.name!r}: {self.steering.kind} steering, tyre radius {self.hardpoints.wheel_radius:g} m, "
                f"spring {'?' if k is None else f'{k:g}'} N/m, free length {'?' if l0 is None else f'{l0:g}'} m>")

    def __dask_tokenize__(self):
        """What a solve's results depend on: the linkage (its fingerprint) and the spring."""
        return "frontwheel.model.Corner", self.fingerprint, self.spring.rate, self.spring.free_length

