"""The opt-in fast build of the compiled kernels: same names and signatures as ``frontwheel``.

Compiled with shorter sin/cos polynomials, FMA contraction and an AVX2/FMA
clone where the CPU has one.  Its error budget (``ERROR_BUDGET``, largest
absolute error of any output against the 30-digit reference, for angles
within ±π/4 and all outputs bounded by 1) is checked by the tests.
"""
from frontwheel import _ufuncs_fast
from frontwheel._generated.numpy_kernels import __all__

ERROR_BUDGET = 1e-13

for _name in __all__:
    globals()[_name] = getattr(_ufuncs_fast, _name)
del _name
