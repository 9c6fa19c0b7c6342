"""C extensions: the generated kernels and their ufunc glue, built twice.

``frontwheel._ufuncs`` is the default, strict IEEE build; ``frontwheel._ufuncs_fast``
is the opt-in fast build (``frontwheel.fast``): shorter sin/cos polynomials and FMA
contraction, with an error budget the tests check.  Flags are for GCC/Clang; MSVC
gets its precise floating-point model.
"""
import os
import sys

import numpy
from setuptools import Extension, setup

SOURCES = ["generated/frontwheel_ufuncs.c", "generated/frontwheel_kernels.c"]
# Separate files so that the two builds never share an object file.
FAST_SOURCES = ["csrc/fast_ufuncs.c", "csrc/fast_kernels.c"]
INCLUDES = ["generated", numpy.get_include()]
# The fast sources #include the generated ones: rebuild both whenever any generated C changes.
DEPENDS = ["generated/frontwheel_kernels.c", "generated/frontwheel_kernels.h", "generated/frontwheel_ufuncs.c",
           "generated/frontwheel_runtime.h", "generated/frontwheel_inverse.h", "generated/frontwheel_trig.h"]

if sys.platform == "win32":
    STRICT = ["/O2", "/std:c11", "/fp:precise"]
    FAST = ["/O2", "/std:c11", "/fp:fast"]
else:
    # Hidden visibility: the two modules define the same fw_* kernels, and only PyInit_* need exporting
    # (with RTLD_GLOBAL the fast module would otherwise bind to the strict kernels).  No debug information
    # (-g0 overrides Python's -g): for the generated C it took a third of the build's time (the strict
    # kernels.c 56.6 s with it, 36.6 s without); FRONTWHEEL_CFLAGS=-g puts it back.
    STRICT = ["-g0", "-O3", "-std=c99", "-ffp-contract=off", "-fno-math-errno", "-fvisibility=hidden"]
    FAST = ["-g0", "-O3", "-std=c99", "-ffp-contract=fast", "-fno-math-errno", "-fno-trapping-math", "-fvisibility=hidden"]
EXTRA = os.environ.get("FRONTWHEEL_CFLAGS", "").split()
LIBS = [] if sys.platform == "win32" else ["m"]

setup(
    ext_modules=[
        Extension("frontwheel._ufuncs", SOURCES, include_dirs=INCLUDES, extra_compile_args=STRICT + EXTRA,
                  libraries=LIBS, depends=DEPENDS),
        Extension("frontwheel._ufuncs_fast", FAST_SOURCES, include_dirs=INCLUDES, extra_compile_args=FAST + EXTRA,
                  libraries=LIBS, depends=DEPENDS),
        # the CSV writer's formatter (frontwheel._csvfmt)
        Extension("frontwheel._csv", ["csrc/csvfmt.c"], extra_compile_args=STRICT + EXTRA),
    ],
    # the two builds compile side by side (each is several thousand lines of generated C at -O3)
    options={"build_ext": {"parallel": os.cpu_count() or 1}},
)
