"""The kernels on every CPU this machine can stand in for, in the suite itself.

NumPy chooses its SIMD loops (sin, cos, arctan2, the casts) by the CPU at run time; NPY_DISABLE_CPU_FEATURES turns
the levels above one off, so a subprocess sees the CPU of that level.  At each of NumPy's levels found here, every
kernel is called in a fresh interpreter on the same samples, contiguous, strided and with one input broadcast:
the compiled kernels must give the bits they give in this process, in every layout; the NumPy twin each result
within 2 x 4 ulp of the compiled one's scale (its contract, tests/test_kernels.py LAYOUT_ULPS: NumPy's loops
differ by an ulp between layouts and CPUs).  The C runtime's own targets (its AVX2 clone and the
default) are built and tested one by one by ``make test-dispatch`` (.ci/dispatch), which also runs the whole
suite at each of these levels.
"""
import os
import subprocess
import sys

import numpy as np
import pytest

import frontwheel
import frontwheel.numpy
from derive.kernels import SPECS
from test_kernels import assert_layouts_agree

N = 300  # samples: more than one of the compiled glue's blocks (256)

# The layouts every kernel is called in, here and in each child: the same samples contiguous and strided (every
# other row of a wider array), and the first input broadcast over the samples beside a contiguous copy of it.
LAYOUTS = """
import numpy as np

def layouts(args):
    broadcast = [np.broadcast_to(a[:1], a.shape) if k == 0 else a for k, a in enumerate(args)]
    return {"contiguous": args, "strided": [np.repeat(a, 2, axis=0)[::2] for a in args],
            "broadcast": broadcast, "broadcast-copy": [np.ascontiguousarray(a) for a in broadcast]}

def outputs(module, name, args):
    with np.errstate(all="ignore"):
        return {layout: getattr(module, name)(*a) for layout, a in layouts(args).items()}
"""
# The child: every kernel of the .npz on its inputs, compiled and NumPy, in every layout; writes the outputs.
CHILD = LAYOUTS + """
import sys
import frontwheel, frontwheel.numpy
data = np.load(sys.argv[1], allow_pickle=False)
out = {}
for key in data.files:
    if key.endswith("/n"):
        name = key[:-2]
        args = [data[f"{name}/{k}"] for k in range(int(data[key]))]
        for module, tag in ((frontwheel, "compiled"), (frontwheel.numpy, "numpy")):
            out.update({f"{name}/{tag}/{layout}": v for layout, v in outputs(module, name, args).items()})
np.savez(sys.argv[2], **out)
"""
_here = {}
exec(LAYOUTS, _here)


def _levels():
    """(level, the NumPy features above it): NumPy's dispatch levels this CPU has, baseline first."""
    try:
        from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__
    except ImportError:  # NumPy 1.x
        from numpy.core._multiarray_umath import __cpu_dispatch__, __cpu_features__
    found = [f for f in __cpu_dispatch__ if __cpu_features__.get(f)]
    return [("baseline" if k == 0 else found[k - 1], " ".join(found[k:])) for k in range(len(found) + 1)]


def _inputs(spec, rng):
    """The call arguments of ``spec``: N samples inside its test ranges, both sides."""
    comps = [np.where(np.arange(N) % 2 == 0, 1.0, -1.0) if c == "u" else rng.uniform(*spec.test_range(c), N)
             for c in spec.components]
    return spec.pack(comps)


@pytest.fixture(scope="module")
def here(tmp_path_factory):
    """The inputs (saved for the children) and this process's compiled outputs in every layout."""
    d = tmp_path_factory.mktemp("dispatch")
    rng = np.random.default_rng(23)
    data, mine, given = {}, {}, {}
    for spec in SPECS:
        args = _inputs(spec, rng)
        data[f"{spec.name}/n"] = np.array(len(args))
        data.update({f"{spec.name}/{k}": np.ascontiguousarray(a) for k, a in enumerate(args)})
        mine[spec.name] = _here["outputs"](frontwheel, spec.name, args)
        given[spec.name] = _here["layouts"](args)
    np.savez(d / "inputs.npz", **data)
    return d, mine, given


@pytest.mark.parametrize("level,disabled", _levels(), ids=[lvl for lvl, _ in _levels()])
def test_the_kernels_at_every_numpy_level(here, level, disabled):
    """At NumPy's ``level``: the compiled kernels this process's bits in every layout (and the same samples'
    bits in every layout); the NumPy twin within its contract of them."""
    d, mine, given = here
    out = d / f"{level}.npz"
    res = subprocess.run([sys.executable, "-c", CHILD, str(d / "inputs.npz"), str(out)],
                         env=dict(os.environ, NPY_DISABLE_CPU_FEATURES=disabled), capture_output=True, text=True,
                         timeout=300)
    assert res.returncode == 0, res.stderr
    got = np.load(out)
    for spec in SPECS:
        ref = mine[spec.name]
        np.testing.assert_array_equal(ref["strided"], ref["contiguous"], err_msg=spec.name)
        np.testing.assert_array_equal(ref["broadcast"], ref["broadcast-copy"], err_msg=spec.name)
        for layout, expect in ref.items():
            compiled = got[f"{spec.name}/compiled/{layout}"]
            np.testing.assert_array_equal(compiled, expect, err_msg=f"{spec.name} compiled, {layout}, NumPy at {level}")
            # the twin and the compiled kernel each within 4 ulp of the 30-digit reference: within 2 x 4 of each other
            assert_layouts_agree("numpy", spec, got[f"{spec.name}/numpy/{layout}"], expect, given[spec.name][layout])


def test_the_levels_are_those_numpy_has():
    """The baseline and each level NumPy found on this CPU, the top one with nothing more turned off (a NumPy
    whose private names moved must fail here, not test one level silently).  Under NPY_DISABLE_CPU_FEATURES
    (.ci/dispatch) NumPy finds only the levels left on."""
    levels = _levels()
    assert levels[0][0] == "baseline" and levels[-1][1] == ""
    if not os.environ.get("NPY_DISABLE_CPU_FEATURES", "").strip():
        avx2 = os.path.exists("/proc/cpuinfo") and " avx2 " in open("/proc/cpuinfo").read()
        assert len(levels) >= 1 + avx2
