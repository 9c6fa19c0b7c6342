"""frontwheel: the mechanics of a double-wishbone front suspension after Irie & Ueda (1967).

Every kernel is a NumPy ufunc compiled from C that ``make derive`` generates
from a SymPy model of the paper; ``frontwheel.numpy`` has the same names in
pure NumPy and ``frontwheel.fast`` the opt-in fast build.  Conventions:
SI units and radians; each side's body frame has its origin at the lower-arm
pivot O, x forward, y outward, z up; ``u`` is +1 for the left wheel and -1
for the right; a frame matrix maps body coordinates to the frame's, shaped
(..., 3, 3).  ``frontwheel.equations[n]`` is the audit record of equation n.

On top of the kernels, each module importing only those below it: ``frontwheel.hardpoints`` (a corner's
hardpoints, validated) and ``frontwheel.io`` (Chrono's JSON, the project's TOML, the shipped examples), with
``frontwheel.geometry`` the front users import; ``frontwheel.paper`` (the paper's description of a corner);
``frontwheel.model`` (the Corner: built once, read by everything above); ``frontwheel.closure`` (the linkage
solved for whole grids of states), ``frontwheel.loads`` (the load in every member) and the command line
``frontwheel sweep`` and ``frontwheel loads`` (``frontwheel.cli``).

dask arrays (the optional ``dask`` extra): an element-wise kernel takes them as it is, a kernel with
points or matrices through ``frontwheel.apply_gufunc(kernel, *args)``, ``closure.solve`` directly.
"""
from frontwheel import _startup  # noqa: F401  (first: a signal while the command line starts, see there)
from frontwheel import _ufuncs
from frontwheel._equations import Equation, equations
from frontwheel._dask import apply_gufunc
from frontwheel._generated.numpy_kernels import __all__ as KERNELS

__version__ = "0.1.0"

for _name in KERNELS:
    globals()[_name] = getattr(_ufuncs, _name)
del _name

__all__ = ["KERNELS", "Equation", "equations", "apply_gufunc", *KERNELS]
