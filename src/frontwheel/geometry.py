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

Every problem with the input raises :class:`GeometryError` naming the point (a missing field, a non-finite
value, a point of a Chrono file that is not three numbers, read here or not, coincident pivots, a zero-length
link, a ball joint on its arm's axis), the file (not UTF-8 text, not JSON as Chrono reads it, nested too
deeply), or the bound in :data:`LIMITS` that no real corner exceeds (camber, toe, tyre radius, link lengths).
"""
from __future__ import annotations

from frontwheel.hardpoints import LIMITS, PITMAN_FIELDS, POINTS, TOLERANCE, DoubleWishbone, GeometryError, \
    MissingRadius, PitmanSteering, RackSteering, fingerprint
from frontwheel.io import load
from frontwheel.io._files import MAX_FILE_BYTES
from frontwheel.io.chrono import from_chrono, pitman_from_chrono
from frontwheel.io.examples import EXAMPLES, HMMWV_PLACEMENT, example
from frontwheel.io.toml import FORMAT, read_toml, to_toml, write_toml
from frontwheel.paper import PaperGeometry, describe

__all__ = ["GeometryError", "MissingRadius", "DoubleWishbone", "RackSteering", "PitmanSteering", "PaperGeometry",
           "from_chrono", "pitman_from_chrono", "read_toml", "write_toml", "to_toml", "load", "example", "EXAMPLES",
           "HMMWV_PLACEMENT", "describe", "fingerprint", "LIMITS", "POINTS", "PITMAN_FIELDS", "TOLERANCE", "FORMAT",
           "MAX_FILE_BYTES"]
