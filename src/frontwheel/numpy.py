"""The kernels in pure NumPy (the generated module): same names, signatures and results as ``frontwheel``."""
from frontwheel._generated.numpy_kernels import *  # noqa: F401,F403
from frontwheel._generated.numpy_kernels import __all__  # noqa: F401
