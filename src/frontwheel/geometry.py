"""Double-wishbone geometry: hardpoints in, the paper's description out (the module users import).

A front over the modules that hold each concern:

* :mod:`frontwheel.hardpoints`: the data model and its validation, :class:`DoubleWishbone` (the LEFT corner's
  hardpoints, metres, x forward, y to the left = outward, z up, as Project Chrono gives them; the right corner
  is its mirror image), :class:`RackSteering`, :class:`PitmanSteering`, :data:`LIMITS`, :class:`GeometryError`,
  :func:`fingerprint`;
* :mod:`frontwheel.io.chrono`: Chrono's ``DoubleWishbone`` suspension JSON, as Chrono reads it
  (:func:`from_chrono`), and its ``PitmanArm`` steering JSON (:func:`pitman_from_chrono`);
* :mod:`frontwheel.io.toml`: the project's own format (:func:`write_toml`, :func:`read_toml`), which holds the
  same information and round-trips exactly;
* :mod:`frontwheel.io.examples`: the shipped Chrono data sets (:func:`example`); :func:`load` picks by file
  suffix or example name;
* :mod:`frontwheel.paper`: the paper's description of the design pose, :func:`describe` (O, θ_L, φ_L, l_L, ...).

The readers here (:func:`from_chrono`, :func:`read_toml`, :func:`example`, :func:`load`) are those of
:mod:`frontwheel.io`, and refuse besides a corner that does not assemble at its own design pose (as a
:class:`frontwheel.model.Corner` of it would: the right corner's points given as the left's, the arms swapped),
naming the file.  The closure, the loads and the motion take the corner as a Corner, built once
(``Corner(g)``), or as the DoubleWishbone these readers give.

Every problem with the input raises :class:`GeometryError` naming the point (a missing field, a non-finite
value, a point of a Chrono file that is not three numbers, read here or not, coincident pivots, a zero-length
link, a ball joint on its arm's axis), the file (not UTF-8 text, not JSON as Chrono reads it, nested too
deeply), or the bound in :data:`LIMITS` that no real corner exceeds (camber, toe, tyre radius, link lengths).
"""
from __future__ import annotations

from frontwheel import io as _io
from frontwheel.hardpoints import LIMITS, PITMAN_FIELDS, POINTS, TOLERANCE, DoubleWishbone, GeometryError, \
    MissingRadius, PitmanSteering, RackSteering, fingerprint
from frontwheel.io import chrono as _chrono, examples as _examples, toml as _toml
from frontwheel.io._files import MAX_FILE_BYTES
from frontwheel.io.chrono import pitman_from_chrono
from frontwheel.io.examples import EXAMPLES, HMMWV_PLACEMENT
from frontwheel.io.toml import FORMAT, to_toml, write_toml
from frontwheel.model import Corner
from frontwheel.paper import PaperGeometry, describe

__all__ = ["GeometryError", "MissingRadius", "DoubleWishbone", "RackSteering", "PitmanSteering", "PaperGeometry",
           "from_chrono", "pitman_from_chrono", "read_toml", "write_toml", "to_toml", "load", "example", "EXAMPLES",
           "HMMWV_PLACEMENT", "describe", "fingerprint", "LIMITS", "POINTS", "PITMAN_FIELDS", "TOLERANCE", "FORMAT",
           "MAX_FILE_BYTES", "assembled"]


def assembled(g: DoubleWishbone, where: str) -> DoubleWishbone:
    """g, if a Corner of it assembles at its own design pose; a GeometryError naming ``where`` (the file) if not."""
    try:
        Corner(g)
    except GeometryError as exc:
        raise GeometryError(f"{where}: {exc}") from None
    return g


def from_chrono(path, radius, steering=None, name=None, source=None) -> DoubleWishbone:
    """Chrono's ``DoubleWishbone`` suspension JSON (:func:`frontwheel.io.chrono.from_chrono`: as it is, plus the
    tyre radius [m]), refused if it does not assemble at its own design pose."""
    return assembled(_chrono.from_chrono(path, radius, steering, name, source), str(path))


def read_toml(path) -> DoubleWishbone:
    """A geometry written by :func:`write_toml` (:func:`frontwheel.io.toml.read_toml`), refused if it does not
    assemble at its own design pose."""
    return assembled(_toml.read_toml(path), str(path))


def example(name: str, radius=None) -> DoubleWishbone:
    """A shipped Project Chrono data set (:func:`frontwheel.io.examples.example`): 'sedan', 'generic' (give
    ``radius``: the data set has none) or 'hmmwv' (with its Pitman-arm steering); ``radius`` overrides the tyre
    radius."""
    return assembled(_examples.example(name, radius), f"example {name!r}")


def load(path_or_name, radius=None) -> DoubleWishbone:
    """A geometry from a ``.toml`` file (the project's format), a Chrono ``.json`` suspension file (give
    ``radius``), or the name of a shipped example (:func:`frontwheel.io.load`), refused if it does not assemble at
    its own design pose."""
    return assembled(_io.load(path_or_name, radius), str(path_or_name))
