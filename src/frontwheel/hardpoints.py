"""The hardpoints of one double-wishbone corner, validated: the data model every file format reads into.

A :class:`DoubleWishbone` holds the hardpoints of one front corner, the LEFT
one, as Project Chrono gives them: metres, in the suspension's frame with
x forward, y to the left (outward for the left wheel), z up.  The right
corner is its mirror image (y -> -y).  That is exactly the paper's
convention for each side's own frame (x forward, y outward, z up), so the
hardpoints in the paper's xyz frame are the same numbers for both sides,
shifted to the origin O (the foot of the lower ball joint A on the
lower arm's axis); the side enters only through u.  Its steering is a
:class:`RackSteering` or a :class:`PitmanSteering`.  :func:`fingerprint` names what a
corner's motion depends on (a state of :mod:`frontwheel.closure` carries its corner, and
:mod:`frontwheel.loads` refuses it with another).  The closure, the loads and the motion read a
:class:`frontwheel.model.Corner` built once of these hardpoints.

Every problem with a value raises :class:`GeometryError` naming the point or field (a missing field, a
non-finite value, coincident pivots, a zero-length link, a ball joint on its arm's axis) or the bound in
:data:`LIMITS` that no real corner exceeds (camber, toe, tyre radius, link lengths).  The file formats
(:mod:`frontwheel.io`) add the file's name to the message.
"""
from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass, field, fields, replace

import numpy as np

__all__ = ["GeometryError", "MissingRadius", "LIMITS", "TOLERANCE", "POINTS", "PITMAN_FIELDS", "RackSteering",
           "PitmanSteering", "DoubleWishbone", "fingerprint"]

TOLERANCE = 1e-9  # m: points closer than this coincide; a ball joint this close to its arm's axis is on it


class GeometryError(ValueError):
    """The geometry cannot be used as given; the message names the point or field."""


class MissingRadius(GeometryError):
    """The geometry gives no tyre radius and none was passed (``args[1]`` names the file or example)."""


# What no real front corner has, in one place.  The bounds are far outside any car's or truck's
# (the shipped Sedan, Generic and HMMWV and Chrono's audi, van and Polaris corners are well inside
# them: their links are 0.1-0.6 m, their hardpoints within 1.2 m of the suspension's origin, design
# camber and toe 0°), and close enough to reject what would only give every state "not assembled"
# or a result from rounding noise.
LIMITS = {
    "coordinate": 10.0,  # m: |x|, |y|, |z| of a hardpoint in the suspension's frame
    "min_link": 0.01,  # m: pivots closer than this, or a link shorter (arm, kingpin, tie rod, spring, knuckle arm)
    "max_link": 3.0,  # m: no link longer
    "camber_deg": 15.0,  # deg: |design camber|
    "toe_deg": 10.0,  # deg: |design toe|
    "wheel_radius": (0.1, 2.0),  # m: tyre radius, a kart's to a mining truck's
    "max_angle_deg": 180.0,  # deg: a Pitman arm's steering limit
    "spring_rate": (1.0e2, 1.0e8),  # N/m: a spring's rate, softer than any suspension's to stiffer than a bump stop's
}


def _show(value, limit=80) -> str:
    """repr(value), cut short: a hostile value must not make a screenful of error."""
    try:
        text = repr(value)
    except ValueError:  # an int too long for repr
        text = f"<{type(value).__name__}>"
    return text if len(text) <= limit else text[:limit - 3] + "..."


def _is_number(x) -> bool:
    return isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(x, (bool, np.bool_))


def _text(value, what: str) -> None:
    """A string that is text: no lone surrogate (from a JSON escape, or a file name's undecodable bytes), which
    neither UTF-8 nor TOML can hold, so that the geometry round-trips."""
    if not isinstance(value, str):
        raise GeometryError(f"{what}: expected a string, got {_show(value)}")
    try:
        value.encode("utf-8")
    except UnicodeEncodeError as exc:
        raise GeometryError(f"{what}: {_show(value)} is not text: a lone surrogate (U+{ord(value[exc.start]):04X}), "
                            f"which neither UTF-8 nor TOML can hold") from None



def _point(value, what: str, bound=True) -> np.ndarray:
    bad = GeometryError(f"{what}: expected three numbers (x, y, z) in metres, got {_show(value)}")
    if isinstance(value, np.ndarray):
        if value.dtype.kind not in "iuf":
            raise bad
        value = value.tolist()
    # booleans and numeric strings are not coordinates, though NumPy would convert them
    if not isinstance(value, (list, tuple)) or len(value) != 3 or not all(map(_is_number, value)):
        raise bad
    try:
        p = np.array([float(x) for x in value], dtype=np.float64)
    except OverflowError:
        raise GeometryError(f"{what}: a coordinate is too large for a double, got {_show(value)}") from None
    if not np.all(np.isfinite(p)):
        raise GeometryError(f"{what}: every coordinate must be finite, got {_show(value)}")
    if bound and np.max(np.abs(p)) > LIMITS["coordinate"]:
        raise GeometryError(f"{what}: {_show(value)} is more than {LIMITS['coordinate']:g} m from the suspension's "
                            f"origin along an axis; no real corner's hardpoint is")
    p.setflags(write=False)
    return p


def _number(value, what: str, positive=False, bound=None, unit="") -> float:
    if not _is_number(value):
        raise GeometryError(f"{what}: expected a number, got {_show(value)}")
    try:
        v = float(value)
    except OverflowError:
        raise GeometryError(f"{what}: too large for a double, got {_show(value)}") from None
    if not math.isfinite(v):
        raise GeometryError(f"{what}: must be finite, got {_show(value)}")
    if positive and v <= 0:
        raise GeometryError(f"{what}: must be positive, got {_show(value)}")
    if isinstance(bound, tuple) and not bound[0] <= v <= bound[1]:
        raise GeometryError(f"{what}: {v:g}{unit} is outside {bound[0]:g}{unit} to {bound[1]:g}{unit}; "
                            f"no real corner's is")
    if isinstance(bound, float) and abs(v) > bound:
        raise GeometryError(f"{what}: {v:g}{unit} is beyond ±{bound:g}{unit}; no real corner's is")
    return v


def _length(a, b, what: str) -> None:
    """A link (or the separation of two pivots) a real corner can have."""
    d = float(np.linalg.norm(np.asarray(a) - np.asarray(b)))
    if d < LIMITS["min_link"]:
        raise GeometryError(f"{what} is {1e3 * d:.6g} mm long: shorter than {1e3 * LIMITS['min_link']:g} mm, "
                            f"which no real corner's is")
    if d > LIMITS["max_link"]:
        raise GeometryError(f"{what} is {d:.6g} m long: longer than {LIMITS['max_link']:g} m, "
                            f"which no real corner's is")


@dataclass(frozen=True)
class RackSteering:
    """Rack and pinion: the inner tie-rod joint I moves along the body's y axis by the rack travel,
    positive towards the vehicle's left (outward for the left wheel, inward for the right)."""

    kind = "rack"


@dataclass(frozen=True)
class PitmanSteering:
    """A Pitman arm and an idler arm of equal length and parallel axes carrying the steering link
    (a parallelogram, as the HMMWV's): turning the Pitman arm by α_P about its axis (right-hand
    rule) translates the link, and with it both inner tie-rod joints.  Points and axes are in the
    suspension's frame (left corner); the link's translation is mirrored for the right corner."""

    pitman_pivot: np.ndarray  # revolute joint, Pitman arm to body
    pitman_axis: np.ndarray  # its unit direction
    pitman_end: np.ndarray  # universal joint, Pitman arm to link
    idler_pivot: np.ndarray  # revolute joint, idler arm to body
    idler_axis: np.ndarray
    idler_end: np.ndarray  # spherical joint, idler arm to link
    max_angle_deg: float | None = None  # Chrono's steering limit: |α_P| at full input (None: not given)

    kind = "pitman"

    def __post_init__(self):
        for f in fields(self):
            if f.name == "max_angle_deg":
                if self.max_angle_deg is not None:
                    object.__setattr__(self, f.name, _number(self.max_angle_deg, "steering.max_angle_deg", positive=True,
                                                             bound=(0.0, LIMITS["max_angle_deg"]), unit="°"))
                continue
            p = _point(getattr(self, f.name), f"steering.{f.name}")
            if f.name.endswith("axis"):
                n = np.linalg.norm(p)
                if n < TOLERANCE:
                    raise GeometryError(f"steering.{f.name}: the axis direction has zero length")
                p = p / n
                p.setflags(write=False)
            object.__setattr__(self, f.name, p)
        arm, idler = self.pitman_end - self.pitman_pivot, self.idler_end - self.idler_pivot
        if np.linalg.norm(arm) < TOLERANCE:
            raise GeometryError("steering.pitman_end: coincides with steering.pitman_pivot (zero-length Pitman arm)")
        if np.linalg.norm(np.cross(self.pitman_axis, self.idler_axis)) > 1e-9 or np.linalg.norm(arm - idler) > 1e-6:
            raise GeometryError(
                "steering: the Pitman arm (pitman_pivot -> pitman_end) and the idler arm (idler_pivot -> idler_end) "
                "must be equal and parallel, with parallel axes (a parallelogram linkage); other Pitman linkages are "
                "not supported")
        if np.linalg.norm(np.cross(arm, self.pitman_axis)) < TOLERANCE:
            raise GeometryError("steering.pitman_end: lies on the Pitman arm's axis")
        _length(self.pitman_end, self.pitman_pivot, "steering: the Pitman arm (pitman_pivot -> pitman_end)")
        _length(self.pitman_end, self.idler_end, "steering: the steering link (pitman_end -> idler_end)")

    def link_translation(self, alpha_P):
        """(..., 3) translation of the steering link when the Pitman arm turns by alpha_P [rad]."""
        a = np.asarray(alpha_P, dtype=np.float64)[..., None]
        k, r = self.pitman_axis, self.pitman_end - self.pitman_pivot
        turned = r * np.cos(a) + np.cross(k, r) * np.sin(a) + k * (k @ r) * (1 - np.cos(a))
        return turned - r

    def link_rate(self, alpha_P):
        """(..., 3) derivative of :meth:`link_translation` with respect to alpha_P."""
        a = np.asarray(alpha_P, dtype=np.float64)[..., None]
        k, r = self.pitman_axis, self.pitman_end - self.pitman_pivot
        return -r * np.sin(a) + np.cross(k, r) * np.cos(a) + k * (k @ r) * np.sin(a)


# The hardpoints of a corner: field name -> (Chrono's JSON path, the paper's letter and meaning).
POINTS = {
    "lower_front": (("Lower Control Arm", "Location Chassis Front"), "lower arm's front body pivot"),
    "lower_back": (("Lower Control Arm", "Location Chassis Back"), "lower arm's rear body pivot"),
    "lower_ball": (("Lower Control Arm", "Location Upright"), "lower ball joint A"),
    "upper_front": (("Upper Control Arm", "Location Chassis Front"), "upper arm's front body pivot"),
    "upper_back": (("Upper Control Arm", "Location Chassis Back"), "upper arm's rear body pivot"),
    "upper_ball": (("Upper Control Arm", "Location Upright"), "upper ball joint B"),
    "tierod_inner": (("Tierod", "Location Chassis"), "inner tie-rod joint I"),
    "tierod_outer": (("Tierod", "Location Upright"), "outer tie-rod joint H on the knuckle arm"),
    "spring_body": (("Spring", "Location Chassis"), "spring's body end Q"),
    "spring_arm": (("Spring", "Location Arm"), "spring seat P on the lower arm"),
    "wheel_centre": (("Spindle", "COM"), "wheel centre K"),
}


@dataclass(frozen=True)
class DoubleWishbone:
    """The hardpoints of the left front corner (metres, x forward, y left = outward, z up) and
    what the closure needs besides: the tyre radius, the wheel's design camber and toe, the
    spring's free length and rate (for the loads, :mod:`frontwheel.loads`) and the steering linkage.
    Each field is checked when it is made; that the corner assembles at its own design pose, when a
    :class:`frontwheel.model.Corner` is built of it (and when a file is read by :mod:`frontwheel.geometry`)."""

    name: str
    lower_front: np.ndarray
    lower_back: np.ndarray
    lower_ball: np.ndarray
    upper_front: np.ndarray
    upper_back: np.ndarray
    upper_ball: np.ndarray
    tierod_inner: np.ndarray
    tierod_outer: np.ndarray
    spring_body: np.ndarray
    spring_arm: np.ndarray
    wheel_centre: np.ndarray
    wheel_radius: float
    camber_deg: float = 0.0  # design camber, top outward positive (Chrono's "Camber Angle (deg)")
    toe_deg: float = 0.0  # design toe, toe-in positive (Chrono's "Toe Angle (deg)")
    spring_free_length: float | None = None
    spring_rate: float | None = None  # N/m, the spring's k_S of (66) (Chrono's "Spring Coefficient")
    steering: RackSteering | PitmanSteering = field(default_factory=RackSteering)
    source: str = ""  # provenance, free text

    def __post_init__(self):
        _text(self.name, "name")
        for name, (_, what) in POINTS.items():
            object.__setattr__(self, name, _point(getattr(self, name), f"{name} ({what})"))
        _text(self.source, "source")
        object.__setattr__(self, "wheel_radius", _number(self.wheel_radius, "wheel_radius", positive=True,
                                                         bound=LIMITS["wheel_radius"], unit=" m"))
        object.__setattr__(self, "camber_deg", _number(self.camber_deg, "camber_deg",
                                                       bound=LIMITS["camber_deg"], unit="°"))
        object.__setattr__(self, "toe_deg", _number(self.toe_deg, "toe_deg", bound=LIMITS["toe_deg"],
                                                    unit="°"))
        if self.spring_free_length is not None:
            object.__setattr__(self, "spring_free_length",
                               _number(self.spring_free_length, "spring_free_length", positive=True,
                                       bound=(LIMITS["min_link"], LIMITS["max_link"]), unit=" m"))
        if self.spring_rate is not None:
            object.__setattr__(self, "spring_rate", _number(self.spring_rate, "spring_rate", positive=True,
                                                            bound=LIMITS["spring_rate"], unit=" N/m"))
        if not isinstance(self.steering, (RackSteering, PitmanSteering)):
            raise GeometryError(f"steering: expected RackSteering or PitmanSteering, got {_show(self.steering)}")
        self._check_links()

    def _check_links(self):
        def apart(a, b, what):
            if np.linalg.norm(getattr(self, a) - getattr(self, b)) < TOLERANCE:
                raise GeometryError(f"{a} and {b} coincide: {what}")

        apart("lower_front", "lower_back", "the lower arm's two body pivots must differ (they define its axis)")
        apart("upper_front", "upper_back", "the upper arm's two body pivots must differ (they define its axis)")
        apart("lower_ball", "upper_ball", "zero-length kingpin A-B")
        apart("tierod_inner", "tierod_outer", "zero-length tie rod H-I")
        apart("spring_body", "spring_arm", "zero-length spring P-Q")
        for arm, ball, letter in (("lower", "lower_ball", "A"), ("upper", "upper_ball", "B")):
            f, b, p = getattr(self, f"{arm}_front"), getattr(self, f"{arm}_back"), getattr(self, ball)
            axis = (f - b) / np.linalg.norm(f - b)
            off = (p - b) - axis * (axis @ (p - b))
            if np.linalg.norm(off) < TOLERANCE:
                raise GeometryError(f"{ball} (ball joint {letter}) lies on the {arm} arm's axis "
                                    f"({arm}_front-{arm}_back): the arm has zero length")
        k = self.upper_ball - self.lower_ball
        s = self.spindle_axis
        if np.linalg.norm(np.cross(k, s)) < TOLERANCE * np.linalg.norm(k):
            raise GeometryError("wheel spindle is parallel to the kingpin A-B: the wheel cannot steer")
        for a, b, what in (("lower_front", "lower_back", "the lower arm's body pivots lower_front-lower_back"),
                           ("upper_front", "upper_back", "the upper arm's body pivots upper_front-upper_back"),
                           ("lower_ball", "upper_ball", "the kingpin A-B (lower_ball-upper_ball)"),
                           ("tierod_inner", "tierod_outer", "the tie rod H-I (tierod_outer-tierod_inner)"),
                           ("spring_body", "spring_arm", "the spring P-Q (spring_arm-spring_body)")):
            _length(getattr(self, a), getattr(self, b), what)
        for arm, ball, letter in (("lower", "lower_ball", "A"), ("upper", "upper_ball", "B")):
            f, b, p = getattr(self, f"{arm}_front"), getattr(self, f"{arm}_back"), getattr(self, ball)
            foot = b + (f - b) * (((f - b) @ (p - b)) / ((f - b) @ (f - b)))
            _length(p, foot, f"the {arm} arm (ball joint {letter}, {ball}, from its axis {arm}_front-{arm}_back)")
        kp = (self.upper_ball - self.lower_ball) / np.linalg.norm(self.upper_ball - self.lower_ball)
        foot = self.lower_ball + kp * (kp @ (self.tierod_outer - self.lower_ball))
        _length(self.tierod_outer, foot, "the knuckle arm G-H (tierod_outer from the kingpin A-B)")

    @property
    def spindle_axis(self) -> np.ndarray:
        """Unit spin axis at the design pose, outward, as Chrono sets it (left corner):
        Rz(-toe) Rx(-camber) applied to +y, i.e. the camber tilt about the body's x, then the toe
        turn about z; toe-in and top outward positive."""
        t, c = math.radians(self.toe_deg), math.radians(self.camber_deg)
        return np.array([math.sin(t) * math.cos(c), math.cos(t) * math.cos(c), -math.sin(c)])

    def with_radius(self, radius) -> "DoubleWishbone":
        return replace(self, wheel_radius=radius)


PITMAN_FIELDS = ("pitman_pivot", "pitman_axis", "pitman_end", "idler_pivot", "idler_axis", "idler_end")


def fingerprint(g: DoubleWishbone) -> str:
    """A digest (hex) of what the corner's motion depends on: its hardpoints, tyre radius, design camber and
    toe and its steering linkage, by value (-0.0 as 0.0).  Equal for an equal geometry however it was built
    (read twice from one file, written to TOML and read back, unpickled); not changed by the name, the
    source or the spring (its free length and rate do not move the linkage)."""
    h = hashlib.sha256(g.steering.kind.encode())
    values = [getattr(g, name) for name in POINTS] + [g.wheel_radius, g.camber_deg, g.toe_deg]
    if isinstance(g.steering, PitmanSteering):
        values += [getattr(g.steering, name) for name in PITMAN_FIELDS]
    for v in values:
        h.update((np.asarray(v, dtype="<f8") + 0.0).tobytes())
    return h.hexdigest()


