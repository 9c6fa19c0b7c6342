"""Project Chrono's JSON, read as Chrono reads it: the ``DoubleWishbone`` suspension file and the ``PitmanArm``
steering file, placed in the vehicle as its vehicle JSON places them.

:func:`from_chrono` reads a suspension file as it is, plus the tyre radius (not in it); :func:`pitman_from_chrono`
a steering file.  Every problem is a :class:`frontwheel.hardpoints.GeometryError` naming the file and the point
(a missing field, a point of the file that is not three numbers, read here or not) or what Chrono's reader
would refuse (not UTF-8 text, not JSON as Chrono reads it, nested too deeply).
"""
from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np

from frontwheel.hardpoints import POINTS, DoubleWishbone, GeometryError, MissingRadius, PitmanSteering, RackSteering, \
    _point, _show
from frontwheel.io._files import as_text, read_text, stem

__all__ = ["from_chrono", "pitman_from_chrono"]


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
    text = _strip_json_comments(read_text(path, "JSON"), str(path))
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
            name=name or d.get("Name", stem(path)), **pts, wheel_radius=radius,
            camber_deg=d.get("Camber Angle (deg)", 0.0), toe_deg=d.get("Toe Angle (deg)", 0.0),
            spring_free_length=free, spring_rate=rate, steering=steering or RackSteering(),
            source=source or f"Project Chrono DoubleWishbone JSON {as_text(Path(path).name)}")
    except GeometryError as exc:
        raise GeometryError(f"{where}: {exc}") from None
