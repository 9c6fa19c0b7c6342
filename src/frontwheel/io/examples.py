"""The shipped examples: Project Chrono's Sedan, Generic and HMMWV front corners (``frontwheel/data/chrono``, with
their provenance and licence), read as any Chrono file is (:mod:`frontwheel.io.chrono`)."""
from __future__ import annotations

from importlib import resources

from frontwheel.hardpoints import DoubleWishbone, GeometryError, MissingRadius
from frontwheel.io.chrono import from_chrono, pitman_from_chrono

__all__ = ["EXAMPLES", "HMMWV_PLACEMENT", "example"]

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

