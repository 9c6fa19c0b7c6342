"""The project's TOML: one corner's hardpoints, its tyre radius, design camber and toe, spring and steering, in a
file :func:`write_toml` writes and :func:`read_toml` reads back exactly (every double by its shortest repr, any
text in the name and source).  Every problem is a :class:`frontwheel.hardpoints.GeometryError` naming the file
and the field.
"""
from __future__ import annotations

import json
import re
import sys
from pathlib import Path

import numpy as np

from frontwheel.hardpoints import PITMAN_FIELDS, POINTS, DoubleWishbone, GeometryError, PitmanSteering, \
    RackSteering, _show
from frontwheel.io._files import read_text, stem

__all__ = ["FORMAT", "to_toml", "write_toml", "read_toml"]

FORMAT = "frontwheel double-wishbone 1"
_TOP_FIELDS = {"format", "name", "source", "wheel_radius", "camber_deg", "toe_deg", "spring_free_length", "spring_rate", "points",
               "steering"}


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
        for name in PITMAN_FIELDS:
            lines.append(f"{name} = {_toml_value(getattr(g.steering, name))}")
        if g.steering.max_angle_deg is not None:
            lines.append(f"max_angle_deg = {_toml_value(g.steering.max_angle_deg)}")
    return "\n".join(lines) + "\n"


def write_toml(g: DoubleWishbone, path) -> None:
    """Write the geometry in the project's TOML format; :func:`read_toml` reads it back exactly."""
    Path(path).write_text(to_toml(g), encoding="utf-8")


def parser(version=sys.version_info):
    """The TOML parser: the standard library's ``tomllib`` (Python >= 3.11), or on 3.10 ``tomli``, the package it
    was made from (a dependency there: ``tomli>=1.1; python_version < "3.11"``), with the same ``loads`` and
    ``TOMLDecodeError``."""
    if version >= (3, 11):
        import tomllib

        return tomllib
    import tomli

    return tomli


def _parse_toml(text: str, where: str) -> dict:
    toml = parser()
    try:
        return toml.loads(text)
    except toml.TOMLDecodeError as exc:
        raise GeometryError(f"{where}: not valid TOML ({exc})") from None
    except RecursionError:
        raise GeometryError(f"{where}: not valid here: TOML nested too deeply") from None


def read_toml(path) -> DoubleWishbone:
    """A geometry written by :func:`write_toml` (or by hand in the same format)."""
    path = Path(path)
    d = _parse_toml(read_text(path, "TOML"), str(path))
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
    allowed = {"type"} | (set(PITMAN_FIELDS) | {"max_angle_deg"} if kind == "pitman" else set())
    if set(st) - allowed:
        raise GeometryError(f"{where}: unknown field(s) in [steering]: {sorted(set(st) - allowed)}")
    try:
        if kind == "rack":
            steering = RackSteering()
        elif kind == "pitman":
            missing = [f for f in PITMAN_FIELDS if f not in st]
            if missing:
                raise GeometryError(f"missing field(s) steering.{', steering.'.join(missing)}")
            steering = PitmanSteering(**{f: st[f] for f in PITMAN_FIELDS}, max_angle_deg=st.get("max_angle_deg"))
        else:
            raise GeometryError(f"steering.type must be 'rack' or 'pitman', got {_show(kind)}")
        if "wheel_radius" not in d:
            raise GeometryError("missing field wheel_radius")
        return DoubleWishbone(name=d.get("name", stem(path)), **{k: pts[k] for k in POINTS},
                              wheel_radius=d["wheel_radius"], camber_deg=d.get("camber_deg", 0.0),
                              toe_deg=d.get("toe_deg", 0.0), spring_free_length=d.get("spring_free_length"),
                              spring_rate=d.get("spring_rate"), steering=steering, source=d.get("source", ""))
    except GeometryError as exc:
        raise GeometryError(f"{where}: {exc}") from None
