"""The file formats of a corner's hardpoints (a :class:`frontwheel.hardpoints.DoubleWishbone`), one module each:
Chrono's JSON (:mod:`frontwheel.io.chrono`), the project's TOML (:mod:`frontwheel.io.toml`) and the shipped Chrono
examples (:mod:`frontwheel.io.examples`); :func:`load` picks by the file's suffix or the example's name.  They give
the hardpoints as the file has them, each field checked; :mod:`frontwheel.geometry`'s readers check besides that the
corner assembles (a :class:`frontwheel.model.Corner` of it)."""
from __future__ import annotations

from pathlib import Path

from frontwheel.hardpoints import DoubleWishbone, GeometryError
from frontwheel.io.chrono import from_chrono
from frontwheel.io.examples import EXAMPLES, example
from frontwheel.io.toml import read_toml

__all__ = ["load"]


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

