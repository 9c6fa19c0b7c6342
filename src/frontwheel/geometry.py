"""Double-wishbone geometry: hardpoints in, the paper's description out.

A :class:`DoubleWishbone` holds the hardpoints of one front corner, the LEFT
one, as Project Chrono gives them: metres, in the suspension's frame with
x forward, y to the left (outward for the left wheel), z up.  The right
corner is its mirror image (y -> -y).  That is exactly the paper's
convention for each side's own frame (x forward, y outward, z up), so the
hardpoints in the paper's xyz frame are the same numbers for both sides,
shifted to the origin O (the foot of the lower ball joint A on the
lower arm's axis); the side enters only through u.

Sources: :func:`from_chrono` reads Chrono's ``DoubleWishbone`` suspension
JSON as it is (and its ``PitmanArm`` steering JSON); :func:`read_toml` and
:func:`write_toml` the project's own format, which holds the same
information and round-trips exactly; :func:`example` the shipped Chrono
data sets.  :func:`load` picks by file suffix.  :func:`describe` converts
to the paper's description (O, θ_L, φ_L, l_L, ...).  :func:`fingerprint` names what a
corner's motion depends on (a state of :mod:`frontwheel.closure` carries its geometry, and
:mod:`frontwheel.loads` refuses it with another).

Every problem with the input raises :class:`GeometryError` naming the point
(a missing field, a non-finite value, a point of a Chrono file that is not three
numbers, read here or not, coincident pivots, a zero-length
link, a ball joint on its arm's axis), the file (not UTF-8 text, not JSON
as Chrono reads it, nested too deeply), or the bound in :data:`LIMITS` that
no real corner exceeds (camber, toe, tyre radius, link lengths).
"""
from __future__ import annotations

import hashlib
import json
import math
import re
from dataclasses import dataclass, field, fields, replace
from importlib import resources
from pathlib import Path

import numpy as np

__all__ = ["GeometryError", "DoubleWishbone", "RackSteering", "PitmanSteering", "PaperGeometry",
           "from_chrono", "read_toml", "write_toml", "load", "example", "EXAMPLES", "describe", "fingerprint"]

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
MAX_FILE_BYTES = 16 << 20  # a geometry file larger than this is not one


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


def _as_text(name: str) -> str:
    """A file name as text: an undecodable byte (a lone surrogate in the str) as U+FFFD."""
    return name.encode("utf-8", "surrogateescape").decode("utf-8", "replace")


def _stem(path) -> str:
    """A file's name without its suffix, as text: the default name."""
    return _as_text(Path(path).stem)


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
    spring's free length and rate (for the loads, :mod:`frontwheel.loads`) and the steering linkage."""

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
        self._check_design_pose()

    def _check_design_pose(self):
        """The corner assembles at its own design pose (no travel, no steering): the closure solves it on its
        own assembly branch.  One that does not (the right corner's points given as the left's, the arms
        swapped) would give every state 'not assembled'."""
        from frontwheel import closure

        c = closure.solve(self, 0.0, 0.0, 1.0, rates=False, jobs=1)
        if c.ok:
            return
        hints = []
        inner = min(self.lower_front[1], self.lower_back[1])
        if self.wheel_centre[1] < inner:
            hints.append("the wheel centre is inboard of the lower arm's body pivots: are these the right corner's "
                         "points? give the left corner's (y to the left, outward)")
        if self.upper_ball[2] < self.lower_ball[2]:
            hints.append("the upper ball joint is below the lower one: are the arms swapped?")
        raise GeometryError(f"the design pose does not assemble: {c.reason}" + "".join(f"; {h}" for h in hints))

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


def fingerprint(g: DoubleWishbone) -> str:
    """A digest (hex) of what the corner's motion depends on: its hardpoints, tyre radius, design camber and
    toe and its steering linkage, by value (-0.0 as 0.0).  Equal for an equal geometry however it was built
    (read twice from one file, written to TOML and read back, unpickled); not changed by the name, the
    source or the spring (its free length and rate do not move the linkage)."""
    h = hashlib.sha256(g.steering.kind.encode())
    values = [getattr(g, name) for name in POINTS] + [g.wheel_radius, g.camber_deg, g.toe_deg]
    if isinstance(g.steering, PitmanSteering):
        values += [getattr(g.steering, name) for name in _PITMAN_FIELDS]
    for v in values:
        h.update((np.asarray(v, dtype="<f8") + 0.0).tobytes())
    return h.hexdigest()


# --- Chrono JSON ------------------------------------------------------------------------------------


def _check_vectors(d, where):
    """Every point and direction of a Chrono file, read here or not (the shock's hardpoints, the bodies' centres of
    mass, a steering's tie-rod locations and joint directions): three finite numbers, as Chrono reads them
    (ReadVectorJSON), and not booleans or strings."""
    for section, node in d.items():
        if not isinstance(node, dict):
            continue
        for key, value in node.items():
            if section == "Tierod Locations" or key == "COM" or key.startswith(("Location", "Direction")):
                _point(value, f"{where}: {section} / {key}", bound=False)


def _get(d, path, where):
    node = d
    for key in path:
        if not isinstance(node, dict) or key not in node:
            raise GeometryError(f"{where}: missing field {' / '.join(repr(k) for k in path)}")
        node = node[key]
    return node


def _read_text(path: Path, kind: str) -> str:
    """A geometry file's text: UTF-8, at most MAX_FILE_BYTES; every failure a GeometryError."""
    try:
        with open(path, "rb") as f:
            data = f.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise GeometryError(f"{path}: cannot read ({exc.strerror or exc})") from None
    if len(data) > MAX_FILE_BYTES:
        raise GeometryError(f"{path}: larger than {MAX_FILE_BYTES >> 20} MiB, which no {kind} file is")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise GeometryError(f"{path}: not a UTF-8 text {kind} file (byte 0x{data[exc.start]:02x} at offset "
                            f"{exc.start}; a UTF-16 or Latin-1 file must be converted to UTF-8)") from None


# What Chrono's reader accepts: chrono_vehicle's ReadFileJSON (src/chrono_vehicle/utils/ChUtilsJSON.cpp)
# parses with RapidJSON's ``d.ParseStream<ParseFlag::kParseCommentsFlag>(isw)`` and no other flag.
# kParseCommentsFlag is "Allow one-line (//) and multi-line (/**/) comments" (rapidjson/reader.h):
# SkipWhitespaceAndComments skips them wherever whitespace may stand, a // comment running to the
# end of the line, a /* comment to the first */ (unterminated: a syntax error; no nesting).  Not
# set, so not accepted: kParseTrailingCommasFlag (trailing commas) and kParseNanAndInfFlag (NaN,
# Inf, Infinity).  A number too big for a double is RapidJSON's kParseErrorNumberTooBig.
_JSON_TOKENS = re.compile(r'"(?:[^"\\]|\\.)*"|//[^\n]*|/\*.*?\*/|/\*|[^"/]+|.', re.S)


def _strip_json_comments(text: str, where: str) -> str:
    out = []
    for m in _JSON_TOKENS.finditer(text):
        tok = m.group()
        if tok == "/*":
            line = text.count("\n", 0, m.start()) + 1
            raise GeometryError(f"{where}: not valid JSON (a /* comment opened on line {line} is never closed)")
        if tok.startswith("//"):
            out.append(" ")
        elif tok.startswith("/*"):
            out.append(" " + "\n" * tok.count("\n"))  # keep the line numbers of later errors
        else:
            out.append(tok)
    return "".join(out)


def _json_number(text: str) -> float:
    v = float(text)
    if not math.isfinite(v):
        raise GeometryError(f"not valid JSON (the number {_show(text, 40)} is too big for a double)")
    return v


def _json_constant(text: str):
    raise GeometryError(f"not valid JSON ({text} is not a JSON number; Chrono's reader does not accept it)")


def _json_object(pairs):
    d = {}
    for k, v in pairs:
        if k in d:  # RapidJSON keeps both and Chrono reads the first; Python would keep the last
            raise GeometryError(f"not valid here: the key {_show(k, 40)} appears twice in one object")
        d[k] = v
    return d


def _read_json(path) -> dict:
    path = Path(path)
    text = _strip_json_comments(_read_text(path, "JSON"), str(path))
    try:
        d = json.loads(text, parse_float=_json_number, parse_int=_json_number, parse_constant=_json_constant,
                       object_pairs_hook=_json_object)
    except GeometryError as exc:
        raise GeometryError(f"{path}: {exc}") from None
    except json.JSONDecodeError as exc:
        raise GeometryError(f"{path}: not valid JSON ({exc})") from None
    except RecursionError:
        raise GeometryError(f"{path}: not valid here: JSON nested too deeply") from None
    if not isinstance(d, dict):
        raise GeometryError(f"{path}: expected a JSON object")
    return d


def _rotate(q, v):
    """Rotate v by the unit quaternion q = (w, x, y, z) (Chrono's order; active rotation)."""
    w, x, y, z = q
    r = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                  [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                  [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    return r @ np.asarray(v, dtype=np.float64)


def pitman_from_chrono(path, steering_location=(0.0, 0.0, 0.0), steering_orientation=(1.0, 0.0, 0.0, 0.0),
                       suspension_location=(0.0, 0.0, 0.0)) -> PitmanSteering:
    """Chrono's ``PitmanArm`` steering JSON, placed in the vehicle as its vehicle JSON places it
    (location and unit quaternion (w, x, y, z)), expressed in the suspension's frame (the
    suspension sits at ``suspension_location`` in the vehicle, unrotated, as in Chrono)."""
    d = _read_json(path)
    where = str(path)
    if d.get("Template") != "PitmanArm":
        raise GeometryError(f"{where}: expected a Chrono PitmanArm steering file (Template 'PitmanArm'), "
                            f"got Template {_show(d.get('Template'))}")
    try:
        quat = np.asarray(steering_orientation, dtype=np.float64)
    except (TypeError, ValueError):
        quat = np.full(1, np.nan)
    if quat.shape != (4,) or not np.all(np.isfinite(quat)) or abs(np.linalg.norm(quat) - 1) > 1e-6:
        raise GeometryError(f"steering_orientation: expected a unit quaternion (w, x, y, z), got {_show(steering_orientation)}")
    quat = quat / np.linalg.norm(quat)  # files round the components (the HMMWV's to 8 digits)
    shift = (_point(steering_location, "steering_location", bound=False)
             - _point(suspension_location, "suspension_location", bound=False))

    def place(p, what):
        return _rotate(quat, _point(p, f"{where}: {what}")) + shift

    def turn(v, what):
        return _rotate(quat, _point(v, f"{where}: {what}"))

    rev = _get(d, ("Revolute Joint",), where)
    univ = _get(d, ("Universal Joint",), where)
    idler = _get(d, ("Revolute-Spherical Joint",), where)
    for section, node in (("Revolute Joint", rev), ("Universal Joint", univ), ("Revolute-Spherical Joint", idler)):
        if not isinstance(node, dict):
            raise GeometryError(f"{where}: {section!r}: expected a JSON object, got {_show(node)}")
    # Chrono's PitmanArm reads "Maximum Angle" in degrees; some files spell it "Maximum Angle (deg)"
    max_angle = rev.get("Maximum Angle (deg)", rev.get("Maximum Angle"))
    try:
        steering = _pitman(place, turn, rev, univ, idler, max_angle, where)
    except GeometryError as exc:
        raise GeometryError(exc if str(exc).startswith(where) else f"{where}: {exc}") from None
    _check_vectors(d, where)
    return steering


def _pitman(place, turn, rev, univ, idler, max_angle, where) -> PitmanSteering:
    return PitmanSteering(
        pitman_pivot=place(_get(rev, ("Location",), where), "Revolute Joint / Location"),
        pitman_axis=turn(_get(rev, ("Direction",), where), "Revolute Joint / Direction"),
        pitman_end=place(_get(univ, ("Location",), where), "Universal Joint / Location"),
        idler_pivot=place(_get(idler, ("Location Chassis",), where), "Revolute-Spherical Joint / Location Chassis"),
        idler_axis=turn(_get(idler, ("Direction",), where), "Revolute-Spherical Joint / Direction"),
        idler_end=place(_get(idler, ("Location Link",), where), "Revolute-Spherical Joint / Location Link"),
        max_angle_deg=max_angle,
    )


def from_chrono(path, radius, steering=None, name=None, source=None) -> DoubleWishbone:
    """Chrono's ``DoubleWishbone`` suspension JSON, as it is, plus the tyre radius [m] (not in the
    file).  ``steering`` is a :class:`PitmanSteering` (see :func:`pitman_from_chrono`) or None for
    a rack.  The spring's free length and rate ("Spring Coefficient") are read if the file has them; "Camber Angle (deg)" and
    "Toe Angle (deg)" default to 0 as in Chrono."""
    d = _read_json(path)
    where = str(path)
    if d.get("Template") != "DoubleWishbone":
        raise GeometryError(f"{where}: expected a Chrono DoubleWishbone suspension file (Template 'DoubleWishbone'), "
                            f"got Template {_show(d.get('Template'))}")
    if radius is None:
        raise MissingRadius(f"{where}: the tyre radius is not in a Chrono suspension file; give radius= (metres)",
                            where)
    pts = {name_: _point(_get(d, jpath, where), f"{where}: {' / '.join(jpath)} ({what})")
           for name_, (jpath, what) in POINTS.items()}
    _check_vectors(d, where)
    free = d.get("Spring", {}).get("Free Length")
    rate = d.get("Spring", {}).get("Spring Coefficient")  # a linear spring; a curve ("Spring Curve Data") is not read
    try:
        return DoubleWishbone(
            name=name or d.get("Name", _stem(path)), **pts, wheel_radius=radius,
            camber_deg=d.get("Camber Angle (deg)", 0.0), toe_deg=d.get("Toe Angle (deg)", 0.0),
            spring_free_length=free, spring_rate=rate, steering=steering or RackSteering(),
            source=source or f"Project Chrono DoubleWishbone JSON {_as_text(Path(path).name)}")
    except GeometryError as exc:
        raise GeometryError(f"{where}: {exc}") from None


# --- the project's TOML -----------------------------------------------------------------------------

FORMAT = "frontwheel double-wishbone 1"
_TOP_FIELDS = {"format", "name", "source", "wheel_radius", "camber_deg", "toe_deg", "spring_free_length", "spring_rate", "points",
               "steering"}
_PITMAN_FIELDS = ("pitman_pivot", "pitman_axis", "pitman_end", "idler_pivot", "idler_axis", "idler_end")


# what a TOML basic string cannot hold as it is (DEL), and the C1 controls and U+2028, U+2029 that a reader may
# take for a line break (NEL, ...): written as \uXXXX, as JSON writes the C0 controls
_TOML_ESCAPE = re.compile("[\x7f-\x9f\u2028\u2029]")


def _toml_value(v) -> str:
    if isinstance(v, str):  # a JSON string is a TOML basic string, but for the characters above
        return _TOML_ESCAPE.sub(lambda m: f"\\u{ord(m.group()):04x}", json.dumps(v, ensure_ascii=False))
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml_value(float(x)) for x in v) + "]"
    return repr(float(v))  # shortest repr: reads back to the same double


def to_toml(g: DoubleWishbone) -> str:
    """The geometry as TOML text (see :func:`write_toml`)."""
    lines = [
        f"# {FORMAT}: one front corner (the LEFT one; the right is its mirror image, y -> -y).",
        "# Metres and degrees; axes x forward, y to the left (outward), z up, as in Project Chrono.",
        f"format = {_toml_value(FORMAT)}",
        f"name = {_toml_value(g.name)}",
        f"source = {_toml_value(g.source)}",
        f"wheel_radius = {_toml_value(g.wheel_radius)}",
        f"camber_deg = {_toml_value(g.camber_deg)}  # design camber, top outward positive",
        f"toe_deg = {_toml_value(g.toe_deg)}  # design toe, toe-in positive",
    ]
    if g.spring_free_length is not None:
        lines.append(f"spring_free_length = {_toml_value(g.spring_free_length)}")
    if g.spring_rate is not None:
        lines.append(f"spring_rate = {_toml_value(g.spring_rate)}  # N/m")
    lines += ["", "[points]"]
    for name, (_, what) in POINTS.items():
        lines.append(f"{name} = {_toml_value(getattr(g, name))}  # {what}")
    lines += ["", "[steering]", f"type = {_toml_value(g.steering.kind)}"]
    if isinstance(g.steering, PitmanSteering):
        for name in _PITMAN_FIELDS:
            lines.append(f"{name} = {_toml_value(getattr(g.steering, name))}")
        if g.steering.max_angle_deg is not None:
            lines.append(f"max_angle_deg = {_toml_value(g.steering.max_angle_deg)}")
    return "\n".join(lines) + "\n"


def write_toml(g: DoubleWishbone, path) -> None:
    """Write the geometry in the project's TOML format; :func:`read_toml` reads it back exactly."""
    Path(path).write_text(to_toml(g), encoding="utf-8")


def _parse_toml(text: str, where: str) -> dict:
    """TOML: the standard library's parser where there is one (Python >= 3.11); on 3.10, a reader
    for the subset this format uses (tables; string, number and number-array values; comments)."""
    try:
        import tomllib
    except ImportError:  # Python 3.10
        return _parse_toml_subset(text, where)
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise GeometryError(f"{where}: not valid TOML ({exc})") from None
    except RecursionError:
        raise GeometryError(f"{where}: not valid here: TOML nested too deeply") from None


def _parse_toml_subset(text: str, where: str) -> dict:
    out: dict = {}
    table = out
    for n, raw in enumerate(text.split("\n"), 1):  # (TOML's line breaks alone: not str.splitlines' U+2028, NEL, ...)
        line = _strip_comment(raw).strip(" \t\r")
        if not line:
            continue
        if line.startswith("[") and line.endswith("]"):
            table = out.setdefault(line[1:-1].strip(), {})
            continue
        key, sep, value = line.partition("=")
        if not sep:
            raise GeometryError(f"{where}, line {n}: expected 'key = value', got {_show(raw)}")
        table[key.strip()] = _subset_value(value.strip(), f"{where}, line {n}")
    return out


def _strip_comment(line: str) -> str:
    in_string = False
    for i, ch in enumerate(line):
        if ch == '"' and (i == 0 or line[i - 1] != "\\"):
            in_string = not in_string
        elif ch == "#" and not in_string:
            return line[:i]
    return line


def _subset_value(v: str, where: str):
    try:
        if v.startswith('"'):
            return json.loads(v)
        if v.startswith("["):
            return [float(x) for x in v[1:-1].split(",") if x.strip()]
        return float(v)
    except ValueError:
        raise GeometryError(f"{where}: cannot read the value {v!r}") from None


def read_toml(path) -> DoubleWishbone:
    """A geometry written by :func:`write_toml` (or by hand in the same format)."""
    path = Path(path)
    d = _parse_toml(_read_text(path, "TOML"), str(path))
    where = str(path)
    if d.get("format") != FORMAT:
        raise GeometryError(f"{where}: format must be {FORMAT!r}, got {_show(d.get('format'))}")
    pts = d.get("points")
    if not isinstance(pts, dict):
        raise GeometryError(f"{where}: missing table [points]")
    for name in POINTS:
        if name not in pts:
            raise GeometryError(f"{where}: missing field points.{name} ({POINTS[name][1]})")
    extra = set(pts) - set(POINTS)
    if extra:
        raise GeometryError(f"{where}: unknown field(s) in [points]: {sorted(extra)}")
    extra = set(d) - _TOP_FIELDS
    if extra:
        raise GeometryError(f"{where}: unknown field(s): {sorted(extra)} (expected some of {sorted(_TOP_FIELDS)})")
    st = d.get("steering", {"type": "rack"})
    if not isinstance(st, dict):
        raise GeometryError(f"{where}: steering: expected a table [steering] (type = \"rack\" or \"pitman\"), "
                            f"got {_show(st)}")
    kind = st.get("type")
    allowed = {"type"} | (set(_PITMAN_FIELDS) | {"max_angle_deg"} if kind == "pitman" else set())
    if set(st) - allowed:
        raise GeometryError(f"{where}: unknown field(s) in [steering]: {sorted(set(st) - allowed)}")
    try:
        if kind == "rack":
            steering = RackSteering()
        elif kind == "pitman":
            missing = [f for f in _PITMAN_FIELDS if f not in st]
            if missing:
                raise GeometryError(f"missing field(s) steering.{', steering.'.join(missing)}")
            steering = PitmanSteering(**{f: st[f] for f in _PITMAN_FIELDS}, max_angle_deg=st.get("max_angle_deg"))
        else:
            raise GeometryError(f"steering.type must be 'rack' or 'pitman', got {_show(kind)}")
        if "wheel_radius" not in d:
            raise GeometryError("missing field wheel_radius")
        return DoubleWishbone(name=d.get("name", _stem(path)), **{k: pts[k] for k in POINTS},
                              wheel_radius=d["wheel_radius"], camber_deg=d.get("camber_deg", 0.0),
                              toe_deg=d.get("toe_deg", 0.0), spring_free_length=d.get("spring_free_length"),
                              spring_rate=d.get("spring_rate"), steering=steering, source=d.get("source", ""))
    except GeometryError as exc:
        raise GeometryError(f"{where}: {exc}") from None


# --- examples and load ------------------------------------------------------------------------------

HMMWV_PLACEMENT = {  # HMMWV_Vehicle.json: where the front suspension and the steering sit in the vehicle
    "suspension_location": (1.688965, 0.0, 0.0),
    "steering_location": (1.24498, 0.0, 0.101322),
    "steering_orientation": (0.98699637, 0.0, 0.16074256, 0.0),
}

# name -> (suspension file, tyre radius or None, steering file or None); see data/chrono/README.md
EXAMPLES = {
    "sedan": ("Sedan_DoubleWishbone.json", 0.3266, None),
    "generic": ("Generic_DoubleWishbone.json", None, None),
    "hmmwv": ("HMMWV_DoubleWishboneFront.json", 0.467, "HMMWV_PitmanArm.json"),
}


def _data(name: str):
    return resources.files("frontwheel") / "data" / "chrono" / name


def example(name: str, radius=None) -> DoubleWishbone:
    """A shipped Project Chrono data set: 'sedan', 'generic' (give ``radius``: the data set has
    none) or 'hmmwv' (with its Pitman-arm steering).  ``radius`` overrides the tyre radius."""
    if name not in EXAMPLES:
        raise GeometryError(f"no example {name!r}; the examples are {sorted(EXAMPLES)}")
    file, r, steering_file = EXAMPLES[name]
    if radius is None and r is None:
        raise MissingRadius(f"example {name!r}: the data set gives no tyre radius; pass radius= (metres)",
                            f"example {name!r}")
    steering = None
    with resources.as_file(_data(file)) as p:
        if steering_file:
            with resources.as_file(_data(steering_file)) as s:
                steering = pitman_from_chrono(s, **HMMWV_PLACEMENT)
        return from_chrono(p, radius if radius is not None else r, steering,
                           source=f"Project Chrono {file} (BSD-3-Clause), shipped as frontwheel example {name!r}")


def load(path_or_name, radius=None) -> DoubleWishbone:
    """A geometry from a ``.toml`` file (the project's format), a Chrono ``.json`` suspension file
    (give ``radius``), or the name of a shipped example."""
    s = str(path_or_name)
    if s in EXAMPLES:
        return example(s, radius)
    p = Path(s)
    if p.suffix == ".toml":
        g = read_toml(p)
        return g if radius is None else g.with_radius(radius)
    if p.suffix == ".json":
        return from_chrono(p, radius)
    raise GeometryError(f"{s}: expected a .toml or Chrono .json file, or one of the examples {sorted(EXAMPLES)}")


# --- the paper's description ------------------------------------------------------------------------


@dataclass(frozen=True)
class PaperGeometry:
    """The design pose in the paper's terms, in the xyz frame of a side (origin O, x forward,
    y outward, z up; the same numbers for both sides).  Angles in radians, lengths in metres."""

    origin: np.ndarray  # O in the suspension frame: the foot of A on the lower arm's axis
    theta_L: float
    phi_L: float  # lower arm's axis: azimuth from x towards y, elevation (frame (2))
    l_L: float  # |OA|
    theta_oa: float  # (16)
    c: np.ndarray  # C, the foot of B on the upper arm's axis
    theta_U: float
    phi_U: float
    l_U: float  # |CB|
    theta_bc: float  # (17)
    lam: float  # kingpin inclination λ (front view, top inward positive)
    gamma: float  # caster γ (side view, top rearward positive)
    theta_K: float  # (5)
    l_B: float  # kingpin length |AB|
    eps: float  # angle between the spindle and the kingpin's downward direction
    alpha_K: float  # kingpin rotation angle of the design pose ((10): the spindle's turn about the kingpin)
    l_J: float  # AJ: J, the point of the kingpin nearest the spindle's axis
    l_K: float  # JK: from J to the wheel centre, along the spindle
    spindle_offset: float  # d_JK: the spindle axis's offset from the kingpin, signed along the upright frame's x
    # (forward of the kingpin positive for a wheel straight ahead; the paper takes 0)
    l_G: float  # AG: G, the foot of H on the kingpin
    l_GH: float  # the knuckle arm GH
    phi_kh: float  # angle from JK to GH about the kingpin, both projected on x_K y_K
    l_I: float  # tie rod |HI|
    l_P: float  # |OP|, O to the spring seat (22)
    l_S: float  # spring length |PQ| (20)
    p_L: np.ndarray  # the spring seat P in the lower arm's frame (2): fixed in the arm, P = (m_L)^T p_L
    points: dict  # name -> point in xyz: a, b, c, h, i, p, q, k (wheel centre), j, g, e (contact centre)


def _unit(v):
    return v / np.linalg.norm(v)


def _axis_angles(front, back):
    d = _unit(front - back)
    return math.atan2(d[1], d[0]), math.atan2(d[2], math.hypot(d[0], d[1]))


def _foot(p, a, b):
    d = _unit(a - b)
    return b + d * (d @ (p - b))


def describe(g: DoubleWishbone) -> PaperGeometry:
    """The paper's description of the design pose (§2, §3), computed with the kernels of (5), (6),
    (10), (16), (17) where the paper defines the quantity."""
    import frontwheel as fw

    o = _foot(g.lower_ball, g.lower_front, g.lower_back)
    P = {k: getattr(g, n) - o for k, n in (("a", "lower_ball"), ("b", "upper_ball"), ("h", "tierod_outer"),
                                           ("i", "tierod_inner"), ("p", "spring_arm"), ("q", "spring_body"),
                                           ("k", "wheel_centre"))}
    theta_L, phi_L = _axis_angles(g.lower_front, g.lower_back)
    theta_U, phi_U = _axis_angles(g.upper_front, g.upper_back)
    c = _foot(g.upper_ball, g.upper_front, g.upper_back) - o
    l_L, l_U = float(np.linalg.norm(P["a"])), float(np.linalg.norm(P["b"] - c))
    a, b = P["a"], P["b"]
    kp = _unit(b - a)
    lam, gamma = math.atan2(-kp[1], kp[2]), math.atan2(-kp[0], kp[2])
    theta_K = float(fw.kingpin_theta_K(gamma, lam))
    m_K = fw.kingpin_frame(lam, theta_K)
    s = g.spindle_axis
    s_K = m_K @ s
    eps = math.acos(max(-1.0, min(1.0, -s_K[2])))
    alpha_K = math.atan2(-s_K[0], s_K[1])  # (10) with u = +1: the own-frame angle is the left wheel's
    # J: the point of the kingpin line nearest the spindle's axis through K
    w = a - P["k"]
    bb, dd, ee = kp @ s, kp @ w, s @ w
    t = (bb * ee - dd) / (1 - bb * bb)  # parameter along the kingpin from A
    j = a + t * kp
    # the wheel centre in the upright frame (the kingpin frame turned by α_K) is (d_JK, l_K sin ε,
    # l_J - l_K cos ε): d_JK, signed along that frame's x, is the spindle's offset from the kingpin
    upright = np.array([[math.cos(alpha_K), math.sin(alpha_K), 0.0], [-math.sin(alpha_K), math.cos(alpha_K), 0.0],
                        [0.0, 0.0, 1.0]]) @ m_K
    g_pt = a + kp * (kp @ (P["h"] - a))
    gh_K = m_K @ (P["h"] - g_pt)
    phi_kh = math.atan2(-gh_K[0], gh_K[1]) - alpha_K  # from the spindle JK's projection, as (10) turns it
    phi_kh = math.atan2(math.sin(phi_kh), math.cos(phi_kh))
    down = _unit(np.array([0.0, 0.0, -1.0]) + s * s[2])  # in the wheel plane, towards the road
    e = P["k"] + g.wheel_radius * down
    pts = dict(P, c=c, j=j, g=g_pt, e=e)
    theta_oa = float(fw.lower_arm_angle(*a, theta_L, phi_L, l_L))
    return PaperGeometry(
        origin=o, theta_L=theta_L, phi_L=phi_L, l_L=l_L,
        theta_oa=theta_oa, c=c, theta_U=theta_U, phi_U=phi_U, l_U=l_U,
        theta_bc=float(fw.upper_arm_angle(*b, *c, theta_U, phi_U, l_U)),
        lam=lam, gamma=gamma, theta_K=theta_K, l_B=float(np.linalg.norm(b - a)), eps=eps, alpha_K=alpha_K,
        l_J=float(t), l_K=float(s @ (P["k"] - j)), spindle_offset=float((upright @ (P["k"] - a))[0]),
        l_G=float(kp @ (P["h"] - a)), l_GH=float(np.linalg.norm(P["h"] - g_pt)), phi_kh=phi_kh,
        l_I=float(np.linalg.norm(P["h"] - P["i"])), l_P=float(np.linalg.norm(P["p"])),
        l_S=float(fw.spring_length(P["p"], P["q"])), p_L=fw.lower_arm_frame(theta_L, phi_L, theta_oa) @ P["p"],
        points=pts)
