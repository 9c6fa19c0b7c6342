"""Every kernel, compiled and NumPy, against its SymPy expression at 30 digits, both sides."""
import math

import mpmath
import numpy as np
import pytest
import sympy

import frontwheel
import frontwheel.fast
import frontwheel.numpy
from derive import dag
from derive.kernels import SOLVERS, SPECS

EPS = np.finfo(np.float64).eps
ULPS = 4  # "a few ulp" of the output's scale (matrix entries are bounded by 1)
N_POINTS = 1000
# A straight-line program's samples (the equations of motion: 2 500 to 16 000 assignments each, at 30 digits in
# mpmath about 0.1 s a sample): fewer, the same everywhere else
PROGRAM_POINTS = 24


def n_points(spec):
    return PROGRAM_POINTS if spec.lets else N_POINTS
BACKENDS = {"compiled": frontwheel, "numpy": frontwheel.numpy}
ALL_BACKENDS = dict(BACKENDS, fast=frontwheel.fast)
SPEC_IDS = [s.name for s in SPECS]

# Where each input is sampled: its physical domain (derive.symbols.DOMAINS), or as the kernel's spec
# widens it (``KernelSpec.test_range``: a kernel valid at any angle is sampled over derive.symbols.ANY_ANGLE).  Kernels
# with no stated widening are meaningful only in their physical domain (α_K has no solution for most
# other geometries: NaN, tested separately; the closure's inputs describe one corner together).
def physical_only(spec):
    from derive.symbols import BY_NAME

    angles = [c for c in spec.components if c != "u" and BY_NAME[c].unit == "rad"]
    return not (spec.any_angle or (spec.widen and angles and all(a in spec.widen for a in angles)))


def call(f, spec, args, **kw):
    """Call a kernel on one array per component: its points are packed as (..., 3) arrays."""
    return f(*spec.pack(args), **kw)


def inputs(spec, side, n=None, seed=0, angles=None):
    """One array per component (``spec.components``; ``call`` packs the points), each over its
    test range; ``angles`` replaces the range of every angle of a kernel valid at any angle."""
    from derive.symbols import BY_NAME

    n = n_points(spec) if n is None else n
    rng = np.random.default_rng([seed, side + 2, len(spec.name)])
    vals = []
    for name in spec.components:
        if name == "u":
            vals.append(np.full(n, float(side)))
            continue
        lo, hi = spec.test_range(name)
        if angles and spec.any_angle and BY_NAME[name].unit == "rad" and not (spec.widen and name in spec.widen):
            lo, hi = angles
        vals.append(rng.uniform(lo, hi, n))
    return vals


_REF = {}
_VALUES = {}  # (spec name, the inputs' bytes) -> the 30-digit reference: each sample set evaluated once


def _real(x):
    """A 30-digit value as float; complex (an asin past ±1: no solution) is NaN, as in the kernels."""
    return float("nan") if isinstance(x, mpmath.mpc) and x.imag != 0 else float(mpmath.re(x))


def typical(spec):
    """Two samples of inputs inside the kernel's physical domain."""
    args = []
    for name in spec.components:
        if name == "u":
            args.append(np.array([1.0, 1.0]))
        else:
            lo, hi = spec.domain(name)
            args.append(np.array([lo + 0.3 * (hi - lo), lo + 0.6 * (hi - lo)]))
    return args


def reference(spec, args):
    """The spec's expression at 30 digits, rounded to float64 at the end (once per sample set: the tests of
    both backends and of the fast build on the same inputs share it)."""
    key = (spec.name, tuple((np.shape(a), np.asarray(a, dtype=float).tobytes()) for a in args))
    if key not in _VALUES:
        _VALUES[key] = _reference(spec, args)
        _VALUES[key].flags.writeable = False  # shared by the tests that ask for it
    return _VALUES[key]


def _reference(spec, args):
    if spec.name not in _REF and spec.lets:
        # a straight-line program: its assignments in order, printed once (derive.program.function)
        from derive.program import function

        _REF[spec.name] = function(spec.symbols, spec.lets, spec.outputs, "mpmath")
    if spec.name not in _REF:
        # the outputs as a flat list (row-major): lambdify then neither walks the expression as a tree
        # for its symbols and implemented functions nor prints it for a docstring (the member loads'
        # shared subexpressions make that tree 10^7 nodes: 30 s, against 1 s)
        flat = list(spec.expr) if isinstance(spec.expr, sympy.MatrixBase) else [spec.expr]
        _REF[spec.name] = sympy.lambdify(spec.symbols, flat, modules="mpmath", cse=True, use_imps=False,
                                         docstring_limit=0)
    f = _REF[spec.name]
    out = []
    with mpmath.workdps(30):
        for row in zip(*args):
            out.append([_real(x) for x in f(*[mpmath.mpf(float(a)) for a in row])])
    return np.array(out).reshape((len(out),) + spec.out_shape)


_JAC = {}


def scale(spec, ref, args=None):
    """What an error is measured against: max(1, |value|) for a scalar, 1 for unit-bounded vectors
    and matrices.  A kernel that solves a linear system (``spec.solves``: the closure's Newton step)
    has the error of its inputs times the condition number of the system (a solve cannot do
    better), so it is measured against κ(J) max(1, |Δ|), κ from the SymPy J at each sample."""
    if spec.solves is not None:
        if spec.name not in _JAC:
            _JAC[spec.name] = sympy.lambdify(spec.symbols, list(spec.solves), modules="numpy", cse=True)
        n = len(ref)
        entries = [np.broadcast_to(np.asarray(e, dtype=float), (n,)) for e in _JAC[spec.name](*args)]
        size = int(round(len(entries) ** 0.5))  # the closure's 3 x 3 Jacobian, the loads' 15 x 15 system
        jac = np.stack(entries, axis=-1).reshape(n, size, size)
        kappa = np.linalg.cond(jac)
        return (kappa * np.maximum(1.0, np.abs(ref).max(axis=-1)))[:, None]
    if spec.out_shape == ():
        out = np.maximum(1.0, np.abs(ref))
    else:
        # a vector or matrix: against its largest entry in the sample, at least 1 (frames and unit vectors
        # are bounded by 1, so for them this is 1; the road forces (23)-(26), (34)-(36) are kilonewtons)
        core = tuple(range(-len(spec.out_shape), 0))
        out = np.maximum(1.0, np.abs(ref).max(axis=core, keepdims=True))
    if min(spec.equations) >= 23 and args is not None:
        # The mechanics' balances sum forces and moments of either sign, which can cancel to (near) zero:
        # in floating point such a sum is accurate to a few ulp of its terms' sizes, not of its value.
        # Measured against the expression with every sum taken over its terms' absolute values.
        out = np.maximum(out, term_sizes(spec, args).reshape(out.shape if spec.out_shape == () else ref.shape))
    return out


_TERMS = {}


def term_sizes(spec, args):
    """The spec's expression with every sum replaced by the sum of its terms' absolute values, per sample
    (vector and matrix outputs: the largest over the sample's entries, broadcast over them)."""
    absolute = lambda e: sympy.sympify(e).replace(lambda x: x.is_Add, lambda x: sympy.Add(*map(sympy.Abs, x.args)))  # noqa: E731
    if spec.name not in _TERMS and spec.lets:
        # a program: each assignment's sums over its terms' absolute values, of the assignments' own such sizes
        # before it (the size of the terms a rounding error of each sum is relative to, carried through)
        from derive.program import function

        # (each assignment's size taken positive: the next one's square root or power of it is real)
        _TERMS[spec.name] = function(spec.symbols, spec.lets, spec.outputs, "numpy", absolute=True)
    if spec.name not in _TERMS:
        outs = [absolute(e) for e in spec.outputs]
        _TERMS[spec.name] = sympy.lambdify(spec.symbols, outs, modules="numpy")
    n = len(np.broadcast_arrays(*args)[0])
    vals = np.abs(np.stack([np.broadcast_to(np.asarray(v, dtype=float), (n,)) for v in _TERMS[spec.name](*args)], -1))
    if spec.out_shape == ():
        return vals[:, 0]
    return np.broadcast_to(vals.max(axis=-1).reshape((n,) + (1,) * len(spec.out_shape)), (n,) + spec.out_shape)


# The contract between two calls of one kernel on the same samples in other layouts (contiguous, strided,
# broadcast, a single sample, out= anywhere, float32 or integer inputs), batches or threads:
# - the compiled kernels are the project's own code: the same bits, on every dispatch target they are built
#   for (the fast build's too, where a sample's block is the same: its path depends on the block);
# - the NumPy twin calls NumPy's own ufuncs (sin, cos, arctan2, ...), whose SIMD loops differ by an ulp between
#   contiguous, strided and scalar calls and between CPUs (NPY_DISABLE_CPU_FEATURES shows it on one machine):
#   every result of it is within ULPS of the 30-digit reference, so two calls agree within 2 ULPS of the
#   output's scale (scale()).
LAYOUT_ULPS = {"compiled": 0, "fast": 0, "numpy": 2 * ULPS}


def unpack(spec, args):
    """One array per component from a kernel's call arguments (``spec.pack`` undone)."""
    return [c for n, a in zip(spec.inputs, args)
            for c in ([np.asarray(a)[..., j] for j in range(3)] if n in spec.points else [a])]


def assert_layouts_agree(backend, spec, got, expect, args):
    """got and expect, two calls of ``spec`` on the same samples, agree as the backend's contract says
    (LAYOUT_ULPS); ``args``: expect's call arguments (points packed), broadcasting to its samples."""
    comps = unpack(spec, args)
    got, expect = np.asarray(got), np.asarray(expect)
    assert got.shape == expect.shape
    if LAYOUT_ULPS[backend] == 0:
        np.testing.assert_array_equal(got, expect)
        return
    lead = expect.shape[:expect.ndim - len(spec.out_shape)]
    flat = expect.reshape((-1,) + spec.out_shape)
    size = scale(spec, np.where(np.isfinite(flat), flat, 0.0),
                 [np.broadcast_to(c, lead).reshape(-1) for c in comps])
    size = np.broadcast_to(size, flat.shape).reshape(expect.shape)
    nan = np.isnan(got), np.isnan(expect)
    assert np.array_equal(*nan), f"{spec.name} {backend}: NaN in one call and not in the other"
    err = np.where(nan[0], 0.0, np.abs(got - expect)) / size
    assert err.max(initial=0.0) <= LAYOUT_ULPS[backend] * EPS, (
        f"{spec.name} {backend}: {err.max() / EPS:.2f} ulp of the output's scale between two layouts "
        f"(the contract: at most {LAYOUT_ULPS[backend]})")


@pytest.mark.parametrize("backend", list(BACKENDS))
@pytest.mark.parametrize("side", [1, -1])
@pytest.mark.parametrize("spec", SPECS, ids=SPEC_IDS)
def test_against_30_digit_reference(spec, side, backend):
    args = inputs(spec, side)
    ref = reference(spec, args)
    got = call(getattr(BACKENDS[backend], spec.name), spec, args)
    assert got.shape == ref.shape
    err = np.abs(got - ref) / scale(spec, ref, args)
    assert err.max() <= ULPS * EPS, f"{spec.name} {backend} u={side}: max error {err.max() / EPS:.1f} ulp"


@pytest.mark.parametrize("spec", SPECS, ids=SPEC_IDS)
def test_compiled_matches_numpy(spec):
    args = inputs(spec, 1, n=5000, seed=1, angles=(-3.0, 3.0))
    args = [np.where(np.arange(5000) % 2 == 0, a, -a) if n == "u" else a for a, n in zip(args, spec.components)]
    a = call(getattr(frontwheel, spec.name), spec, args)
    b = call(getattr(frontwheel.numpy, spec.name), spec, args)
    if spec.solves is not None or spec.lets:
        # (a straight-line program of thousands of operations: the twins' sin and cos, a few ulp apart, carried
        # through its sums, whose rounding is relative to their terms' sizes, as against the 30-digit reference)
        assert np.all(np.abs(a - b) <= 2 * ULPS * EPS * scale(spec, b, args))
    else:
        np.testing.assert_allclose(a, b, rtol=0, atol=2 * ULPS * EPS * max(1.0, np.abs(b).max()))


def _has_angle(spec):
    from derive.symbols import BY_NAME

    return any(BY_NAME[n].unit == "rad" for n in spec.components)


ANY_ANGLE_SPECS = [s for s in SPECS if s.any_angle and _has_angle(s)]


@pytest.mark.parametrize("spec", ANY_ANGLE_SPECS, ids=lambda s: s.name)
def test_large_arguments_through_the_reduction_within_a_few_ulp(spec):
    """Angles from 0.78 to 1e5 rad go through the Cody-Waite reduction; beyond, libm."""
    from derive.symbols import BY_NAME

    rng = np.random.default_rng(11)
    n = 600
    mag = 10 ** rng.uniform(np.log10(0.78), 5.0, n)
    base = inputs(spec, 1, n=n, seed=11)
    args = [rng.choice([-1, 1], n) * rng.permutation(mag) if BY_NAME[name].unit == "rad" and name != "u" else b
            for name, b in zip(spec.components, base)]
    ref = reference(spec, args)
    err = np.abs(call(getattr(frontwheel, spec.name), spec, args) - ref) / scale(spec, ref, args)
    assert err.max() <= ULPS * EPS, f"{err.max() / EPS:.1f} ulp"
    huge = [np.array([2e5, -3.5e7, 1e300]) if BY_NAME[name].unit == "rad" and name != "u" else b[:3]
            for name, b in zip(spec.components, base)]
    np.testing.assert_allclose(call(getattr(frontwheel, spec.name), spec, huge), call(getattr(frontwheel.numpy, spec.name), spec, huge),
                               rtol=0, atol=1e-15)


@pytest.mark.parametrize("module", ["compiled", "fast"])
def test_huge_finite_angles_raise_no_floating_point_error(module):
    f = ALL_BACKENDS[module].wheel_from_road
    x = np.array([0.1, 1e200, -1e160, 0.2])
    with np.errstate(all="raise"):
        got = f(x, 0.1, 0.05, 0.02, 1.0)
    np.testing.assert_allclose(got, frontwheel.numpy.wheel_from_road(x, 0.1, 0.05, 0.02, 1.0), rtol=0, atol=1e-6)


@pytest.mark.parametrize("module", ["compiled", "fast"])
@pytest.mark.parametrize("offset", [0, 1])
def test_large_calls_stream_their_results_correctly(module, offset):
    """Results of >= 512 KiB per call are written with non-temporal stores when the output is
    16-byte aligned; an output offset by one double takes the ordinary stores.  Both must be right,
    odd lengths included."""
    n = 20001
    rng = np.random.default_rng(5)
    args = [rng.uniform(-0.7, 0.7, n), rng.uniform(-0.2, 0.2, n), rng.uniform(-0.1, 0.1, n),
            rng.uniform(-0.1, 0.1, n), rng.choice([-1.0, 1.0], n)]
    raw = np.empty(9 * n + 1)
    out = raw[offset:offset + 9 * n].reshape(n, 3, 3)
    assert (out.ctypes.data % 16 == 0) == (offset == 0)
    ALL_BACKENDS[module].wheel_from_road(*args, out=out)
    tol = 4 * EPS if module == "compiled" else frontwheel.fast.ERROR_BUDGET
    np.testing.assert_allclose(out, frontwheel.numpy.wheel_from_road(*args), rtol=0, atol=tol)
    # a kernel of one value per sample streams its results too (from 65 536 of them, 512 KiB): the same bits as
    # the calls of fewer samples, which do not
    m = 70001
    args = [rng.uniform(-0.7, 0.7, m), rng.uniform(-0.2, 0.2, m), rng.uniform(-0.1, 0.1, m),
            rng.uniform(-0.1, 0.1, m), rng.choice([-1.0, 1.0], m)]
    raw = np.empty(m + 1)
    out = raw[offset:offset + m]
    assert (out.ctypes.data % 16 == 0) == (offset == 0)
    f = ALL_BACKENDS[module].ground_camber
    f(*args, out=out)
    pieces = np.concatenate([f(*(a[k:k + 1000] for a in args)) for k in range(0, m, 1000)])
    np.testing.assert_array_equal(out, pieces)


def test_in_place_call():
    g = np.linspace(-1.0, 1.0, 1000)
    l = np.full(1000, 0.2)
    expect = frontwheel.numpy.kingpin_theta_K(g, l)
    frontwheel.kingpin_theta_K(g, l, out=g)
    np.testing.assert_allclose(g, expect, rtol=0, atol=4 * EPS)


@pytest.mark.parametrize("backend", list(ALL_BACKENDS))
@pytest.mark.parametrize("spec", SPECS, ids=SPEC_IDS)
def test_strided_broadcast_empty_and_float32(spec, backend):
    kernel = getattr(ALL_BACKENDS[backend], spec.name)

    def f(*args, **kw):
        return call(kernel, spec, args, **kw)

    args = inputs(spec, -1, n=600, seed=2)
    ref = f(*args)
    if backend == "fast":
        # which path (single or double precision) a sample takes depends on the other samples of
        # its block, so the fast build agrees with itself only within its budget
        def same(a, b, comps):
            np.testing.assert_allclose(a, b, rtol=0, atol=frontwheel.fast.ERROR_BUDGET)
    else:
        def same(a, b, comps):
            assert_layouts_agree(backend, spec, a, b, spec.pack(comps))
    # non-contiguous inputs
    strided = [np.repeat(a, 2)[::2] if n != "u" else a for a, n in zip(args, spec.components)]
    wide = [np.stack([a, a], axis=1)[:, 0] for a in args]
    assert not wide[0].flags.c_contiguous
    same(f(*wide), ref, args)
    same(f(*strided), ref, args)
    # broadcasting: a column against a row
    col = [a[:5, None] for a in args]
    row = [a[None, :4] for a in args]
    mixed = [col[0]] + row[1:]
    got = f(*mixed)
    assert got.shape == (5, 4) + spec.out_shape
    one = [args[0][2]] + [a[3] for a in args[1:]]
    same(got[2, 3], f(*one), one)
    # zero-length
    assert f(*[a[:0] for a in args]).shape == (0,) + spec.out_shape
    # float32 in: computed in float64 from the float32 values
    a32 = [a.astype(np.float32) for a in args]
    got32 = f(*a32)
    assert got32.dtype == np.float64
    a64 = [a.astype(np.float64) for a in a32]
    same(got32, f(*a64), a64)
    # non-contiguous output
    if spec.out_shape:
        buf = np.zeros((600,) + spec.out_shape[::-1]).swapaxes(-1, -2) if len(spec.out_shape) == 2 else None
        if buf is not None:
            assert not buf.flags.c_contiguous
            f(*args, out=buf)
            same(buf, ref, args)


@pytest.mark.parametrize("backend", list(BACKENDS))
@pytest.mark.parametrize("spec", SPECS, ids=SPEC_IDS)
def test_out_argument(spec, backend):
    kernel = getattr(BACKENDS[backend], spec.name)

    def f(*args, **kw):
        return call(kernel, spec, args, **kw)

    args = inputs(spec, 1, n=10)
    out = np.empty((10,) + spec.out_shape)
    res = f(*args, out=out)
    assert res is out or np.shares_memory(res, out)
    np.testing.assert_array_equal(out, f(*args))
    with pytest.raises(ValueError):
        f(*args, out=np.empty((11,) + spec.out_shape))


@pytest.mark.parametrize("backend", list(BACKENDS))
@pytest.mark.parametrize("spec", SPECS, ids=SPEC_IDS)
def test_out_in_any_memory_layout(spec, backend):
    """out= a view whose samples are far apart (rows of a wider array) or adjacent (each component its own
    run, as closure.solve's (component, sample) layout, which the compiled kernels write themselves: their
    _strided entry), with every input contiguous or one broadcast (the glue's block path): the same values
    to the bit, over several of the glue's blocks (FWU_BLOCK, 256 samples), and nothing written outside the
    view."""
    n, k = 600, len(spec.out_shape)
    f = getattr(BACKENDS[backend], spec.name)
    contiguous = inputs(spec, 1, n=n)
    one = spec.width(spec.inputs[0])  # the first input (its components): one value for all samples
    broadcast = [a[:1] if j < one else a for j, a in enumerate(contiguous)]
    for args in (contiguous, broadcast):
        ref = call(f, spec, args)
        wide = np.full((n,) + tuple(w + 1 for w in spec.out_shape) if k else (n, 2), -7.0)
        runs = np.full(spec.out_shape + (n + 5,), -7.0)
        packed = np.full(spec.out_shape + (n,), -7.0)
        layouts = [(wide, wide[(slice(None),) + tuple(slice(0, w) for w in spec.out_shape)] if k else wide[:, 0]),
                   (runs, np.moveaxis(runs[..., 2:n + 2], -1, 0)), (packed, np.moveaxis(packed, -1, 0))]
        if k:  # the samples adjacent but the components not in order: not the strided entry's layout
            flipped = np.full(spec.out_shape + (n,), -7.0)
            layouts.append((flipped, np.moveaxis(flipped, -1, 0)[(slice(None),) + (slice(None, None, -1),) * k]))
        if k == 2:
            transposed = np.full(spec.out_shape[::-1] + (n,), -7.0)
            layouts.append((transposed, np.moveaxis(transposed, -1, 0).swapaxes(1, 2)))
        for base, out in layouts:
            call(f, spec, args, out=out)
            assert_layouts_agree(backend, spec, out, ref, spec.pack(args))
            assert np.count_nonzero(base == -7.0) == base.size - ref.size


_FREE = {}


def output_free_symbols(spec):
    """The free symbols of each output expression (row-major), computed once per spec: SymPy does not
    cache ``free_symbols`` and walks the whole tree each time (seconds for the closure's Newton step)."""
    if spec.name not in _FREE:
        _FREE[spec.name] = spec.inputs_of(spec.outputs)
    return _FREE[spec.name]


@pytest.mark.parametrize("backend", list(ALL_BACKENDS))
@pytest.mark.parametrize("spec", SPECS, ids=SPEC_IDS)
def test_nan_in_nan_out(spec, backend):
    """A NaN input gives NaN in every output entry that depends on it, the others stay finite,
    the other samples are untouched, and (as for NumPy's own sin) no warning is raised."""
    import warnings

    f = getattr(ALL_BACKENDS[backend], spec.name)
    free = output_free_symbols(spec)
    for k, name in enumerate(spec.components):
        args = typical(spec)
        args[k] = np.array([np.nan, args[k][1]])
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            res = call(f, spec, args)
        first = np.asarray(res[0]).reshape(-1)
        depends = np.array([spec.symbols[k] in fs for fs in free])
        if name == "u":
            depends[:] = True  # an invalid side sign makes the whole sample NaN
        assert np.isnan(first[depends]).all(), f"{spec.name}: NaN in {name} did not reach its outputs"
        assert np.isfinite(first[~depends]).all()
        assert np.isfinite(res[1]).all()


@pytest.mark.parametrize("backend", list(ALL_BACKENDS))
@pytest.mark.parametrize("spec", [s for s in SPECS if s.has_side], ids=[s.name for s in SPECS if s.has_side])
def test_side_sign_must_be_plus_or_minus_one(spec, backend):
    f = getattr(ALL_BACKENDS[backend], spec.name)
    args = [np.array([1.0, -1.0, 0.0, 0.5, 2.0]) if n == "u" else np.full(5, t[0]) for n, t in zip(spec.components, typical(spec))]
    res = call(f, spec, args)
    assert np.isfinite(res[:2]).all() and np.isnan(res[2:]).all()


@pytest.mark.parametrize("backend", list(BACKENDS))
def test_bad_calls_raise_clear_errors(backend):
    mod = BACKENDS[backend]
    with pytest.raises(TypeError):
        mod.road_frame(0.1, 0.2)
    with pytest.raises((TypeError, ValueError)):
        mod.road_frame("a", 0.2, 1.0)
    with pytest.raises(ValueError):
        mod.road_frame(np.zeros(3), np.zeros(4), 1.0)


def test_scalar_in_scalar_out():
    assert frontwheel.road_frame(0.0, 0.0, 1.0).shape == (3, 3)
    assert np.ndim(frontwheel.kingpin_theta_K(0.1, 0.2)) == 0
    assert np.ndim(frontwheel.numpy.kingpin_theta_K(0.1, 0.2)) == 0


def test_kernels_are_ufuncs_with_docs():
    for spec in SPECS:
        f = getattr(frontwheel, spec.name)
        assert isinstance(f, np.ufunc)
        assert f.nin == len(spec.inputs) and f.nout == 1
        assert f"({spec.equations[0]})" in f.__doc__
        cores = ",".join("(3)" if n in spec.points else "()" for n in spec.inputs)
        if spec.out_shape or spec.points:
            assert f.signature == cores + "->(" + ",".join(map(str, spec.out_shape)) + ")"
        else:
            assert f.signature is None


def fast_inputs(spec, side, lo, hi, seed):
    """Every angle of the kernel within lo..hi in size, either sign; the other inputs (speeds, lengths, forces)
    over their test ranges, as the strict tests sample them (squeezed into ±0.7 with the angles, a speed of a few
    cm/s beside a yaw rate made (12)'s velocity nearly cancel: its float algebra's error was 0.85e-6 with FMA and
    1.07e-6 without, beyond the budget, at inputs outside the kernel's domain)."""
    from derive.symbols import BY_NAME

    if physical_only(spec):  # only its own domain makes sense: the strict tests' samples (their reference)
        return inputs(spec, side)
    rng = np.random.default_rng([seed, side + 2])
    k = n_points(spec)
    return [np.full(k, float(side)) if n == "u"
            else rng.choice([-1, 1], k) * rng.uniform(lo, hi, k) if BY_NAME[n].unit == "rad"
            else rng.uniform(*spec.test_range(n), k) for n in spec.components]


# Kernels with angles take the single-precision path (small angles) or the reduction; the others only
# store their results in single precision.
FAST_CASES = [(s, p) for s in SPECS for p in ("single-precision", "reduction", "no-angles")
              if (p == "no-angles") == (not _has_angle(s)) and (not physical_only(s) or p != "single-precision")]


@pytest.mark.parametrize("side", [1, -1])
@pytest.mark.parametrize("spec,path", FAST_CASES, ids=[f"{s.name}-{p}" for s, p in FAST_CASES])
def test_fast_build_within_its_error_budget(spec, side, path):
    # All angles within ±0.7 rad: every block takes the single-precision path; within 0.8..1.4 rad
    # every block takes the block path (sin and cos in double), but in the fast build's pre-pass kernels, whose
    # inline range is 2.35 rad (test_fast_build_reduction_path_of_the_wide_kernels covers their block path).
    lo, hi = (0.0, 0.7) if path == "single-precision" else (0.8, 1.4)
    # (no angles: the strict tests' samples, and their reference)
    args = inputs(spec, side) if path == "no-angles" else fast_inputs(spec, side, lo, hi, seed=3)
    ref = reference(spec, args)
    got = call(getattr(frontwheel.fast, spec.name), spec, args)
    err = np.abs(got - ref) / scale(spec, ref, args)
    assert err.max() <= frontwheel.fast.ERROR_BUDGET
    strict_err = np.abs(call(getattr(frontwheel, spec.name), spec, args) - ref) / scale(spec, ref, args)
    if path == "single-precision":
        # it really is the single-precision path: its error is float-sized, far above the strict build's
        assert err.max() > 1e4 * max(strict_err.max(), EPS)


def _wide_angle(spec):
    """An angle input of a kernel whose angles are routinely beyond the strict inline range (a pre-pass kernel,
    derive.emit.Kernel.prepass), used only inside sin and cos (so that adding 2 pi leaves the exact values), or None."""
    import sympy

    from derive.emit import trig
    from derive.symbols import BY_NAME

    for name in spec.components:
        if name == "u" or BY_NAME[name].unit != "rad" or max(abs(v) for v in spec.domain(name)) <= trig.NO_REDUCTION_LIMIT:
            continue
        x = next(s for s in spec.symbols if s.name == name)
        hidden = [dag.xreplace(e, {sympy.sin(x): sympy.Symbol("s_"), sympy.cos(x): sympy.Symbol("c_")})
                  for e in [*spec.outputs, *(e for _, e in spec.lets)]]
        if not any(x in dag.free_symbols(e) for e in hidden):
            return name
    return None


# (not a Newton solver's step or check kernel: those compute as the strict build does, inline range 0.78 rad)
WIDE_SPECS = [s for s in SPECS if _has_angle(s) and physical_only(s) and _wide_angle(s)
              and s.name not in {k.name for sv in SOLVERS for k in (sv.step, sv.check)}]


@pytest.mark.parametrize("spec", WIDE_SPECS, ids=lambda s: s.name)
def test_fast_build_reduction_path_of_the_wide_kernels(spec):
    """The fast build computes these kernels' physical samples inline (one step of reduction first, to 2.35 rad);
    with the first sample of each block moved by 2 pi (the same exact values) every block takes the reduction
    instead, its other samples the inline range's polynomials: still within the budget (the reduction recovers the
    angle to float precision, so the results are often the inline ones to the bit)."""
    args = inputs(spec, 1)
    ref = reference(spec, args)
    name = _wide_angle(spec)
    shifted = [a.copy() for a in args]
    k = spec.components.index(name)
    shifted[k][::256] += 2 * np.pi
    got = call(getattr(frontwheel.fast, spec.name), spec, shifted)
    err = np.abs(got - ref) / scale(spec, ref, args)
    assert err.max() <= frontwheel.fast.ERROR_BUDGET


def test_fast_build_block_path():
    """Fast build: one large angle sends its block through the block path (sin and cos in double, the algebra
    in single precision): every sample, the large one too, within the budget; single precision on both paths."""
    rng = np.random.default_rng(5)
    x, y = rng.uniform(-0.7, 0.7, 256), rng.uniform(-0.7, 0.7, 256)
    small = frontwheel.fast.wheel_frame(x, y, 1.0)
    x2 = x.copy()
    x2[0] = 2.5  # beyond the inline range
    mixed = frontwheel.fast.wheel_frame(x2, y, 1.0)
    assert not np.array_equal(mixed[1:], small[1:])  # (the block path's sin and cos are double)
    for got, xs in ((small, x), (mixed, x2)):
        err = np.abs(got - frontwheel.wheel_frame(xs, y, 1.0)).max()
        assert 1e-9 < err <= frontwheel.fast.ERROR_BUDGET  # single precision, within the budget


@pytest.mark.parametrize("spec", ANY_ANGLE_SPECS, ids=lambda s: s.name)
def test_small_angle_path_is_bit_identical_to_the_reduction_path(spec):
    """Strict build: a block whose angles are all small is computed inline; one large angle sends
    the whole block through the Cody-Waite reduction.  For the small samples both give the same bits."""
    rng = np.random.default_rng(7)
    args = [np.full(300, 1.0) if n == "u" else rng.uniform(-0.78, 0.78, 300) for n in spec.components]
    f = getattr(frontwheel, spec.name)
    small = call(f, spec, args)
    mixed = [a.copy() for a in args]
    angle = next(k for k, n in enumerate(spec.components) if n != "u")
    mixed[angle][0] = 2.5  # forces the reduction path for the first block
    full = call(f, spec, mixed)
    np.testing.assert_array_equal(full[1:], small[1:])
    assert not np.array_equal(full[0], small[0])


def _staged_kernels():
    """The kernels whose generated C computes inverse functions in a pass of their own (a lean form per block)."""
    import re

    from derive.emit import GENERATED

    text = (GENERATED / "frontwheel_kernels.c").read_text()
    # (a kernel of several values per sample has its loop in fw_<name>_body)
    bodies = re.split(r"\n(?:static FW_NOINLINE )?FW_CLONES void fw_", text)[1:]
    return {re.sub(r"_body$", "", b.split("(", 1)[0]) for b in bodies if "_lean(" in b.split("\n}\n", 1)[0]}


STAGED_SPECS = [s for s in SPECS if s.name in _staged_kernels()]


def _not_angles(spec):
    from derive.symbols import BY_NAME

    return [k for k, c in enumerate(spec.components) if c == "u" or BY_NAME[c].unit != "rad"]


# The fast build's inline path and its block path (a NaN angle sends the block there) differ in their sin and cos
# (float polynomials against the strict ones rounded), so its samples are spoilt in the inputs that are not angles:
# a kernel of angles alone is tested in the strict build (the float forms, directly, in test_inverse_trig.py).
LEAN_CASES = [(s, m) for s in STAGED_SPECS for m in ("strict", "fast") if m == "strict" or _not_angles(s)]


@pytest.mark.parametrize("spec,build", LEAN_CASES, ids=[f"{s.name}-{m}" for s, m in LEAN_CASES])
def test_a_samples_bits_do_not_depend_on_its_blocks_lean_or_full_inverse_functions(spec, build):
    """A staged kernel's inverse functions take their lean forms in a block where no argument is outside them, the
    full forms in any other (derive/templates/c/runtime.c.j2).  A NaN sample every 64 (every block of 256 has one)
    sends every block through the full forms: the other samples' results keep their bits, both builds."""
    assert STAGED_SPECS, "no kernel calls the lean inverse functions"
    f = getattr(frontwheel if build == "strict" else frontwheel.fast, spec.name)
    args = inputs(spec, +1, n=1024, seed=3)
    clean = np.asarray(call(f, spec, args))
    spoilt = [a.copy() for a in args]
    for k in range(len(spoilt)) if build == "strict" else _not_angles(spec):
        spoilt[k][::64] = np.nan
    with np.errstate(invalid="ignore"):
        mixed = np.asarray(call(f, spec, spoilt))
    keep = np.ones(1024, bool)
    keep[::64] = False
    assert np.isnan(mixed[~keep]).all()
    np.testing.assert_array_equal(mixed[keep], clean[keep])


POINT_SPECS = [s for s in SPECS if s.points]


@pytest.mark.parametrize("backend", list(ALL_BACKENDS))
@pytest.mark.parametrize("spec", POINT_SPECS, ids=[s.name for s in POINT_SPECS])
def test_points_in_any_memory_layout(spec, backend):
    """A point's coordinates may be strided (a Fortran-ordered (n, 3) array, every other row of a
    larger one): the gufunc gathers them through its core stride."""
    f = getattr(ALL_BACKENDS[backend], spec.name)
    args = spec.pack(inputs(spec, 1, n=700, seed=4))
    ref = f(*args)
    fortran = [np.asfortranarray(a) if n in spec.points else a for a, n in zip(args, spec.inputs)]
    assert all(not a.flags.c_contiguous for a, n in zip(fortran, spec.inputs) if n in spec.points)
    assert_layouts_agree(backend, spec, f(*fortran), ref, args)
    rows = [np.repeat(a, 2, axis=0)[::2] for a in args]
    assert_layouts_agree(backend, spec, f(*rows), ref, args)


@pytest.mark.parametrize("backend", list(BACKENDS))
@pytest.mark.parametrize("spec", SPECS, ids=SPEC_IDS)
def test_broadcast_inputs_among_contiguous_ones(spec, backend):
    """An input broadcast over the samples (outer stride 0: a geometry constant) beside contiguous ones,
    the output contiguous or not: the compiled glue reads the contiguous inputs where they lie, the
    broadcast one from a block filled once, and gives the bits of the all-contiguous call.  700 samples:
    more than one of the glue's blocks, the last one partial.  (The NumPy twin of a straight-line program has no
    glue: every input is an operand of NumPy's own broadcasting, and it takes seconds a call; every fifth input, the
    fourth (a rate) and the last are broadcast there: an angle, a rate, the road, points, lengths, parameters, u.)"""
    f = getattr(BACKENDS[backend], spec.name)
    args = spec.pack(inputs(spec, 1, n=700, seed=5))
    which = range(len(args)) if backend != "numpy" or not spec.lets else sorted({*range(0, len(args), 5), 3, len(args) - 1})
    for k in which:
        given = [np.broadcast_to(a[:1], a.shape) if j == k else a for j, a in enumerate(args)]
        assert given[k].strides[0] == 0
        expect = f(*[np.ascontiguousarray(a) for a in given])
        assert_layouts_agree(backend, spec, f(*given), expect, given)
        if spec.out_shape:  # the output strided: every row of a wider array
            out = np.zeros((700,) + spec.out_shape[:-1] + (2 * spec.out_shape[-1],))[..., ::2]
        else:
            out = np.zeros(1400)[::2]
        f(*given, out=out)
        assert_layouts_agree(backend, spec, out, expect, given)


@pytest.mark.parametrize("backend", list(BACKENDS))
def test_point_kernel_in_place(backend):
    f = BACKENDS[backend].spring_seat
    a = np.random.default_rng(9).uniform(0.1, 0.4, (600, 3))
    expect = f(a, 0.1, 0.4)
    f(a, 0.1, 0.4, out=a)
    np.testing.assert_array_equal(a, expect)


def _aliasable(spec):
    """The inputs an out= of the kernel can be: those with a sample's shape equal to the output's."""
    return [k for k, n in enumerate(spec.inputs) if (spec.width(n) == 3 and spec.out_shape == (3,))
            or (spec.width(n) == 1 and spec.out_shape == ())]


ALIAS_CASES = [(s, k) for s in SPECS for k in _aliasable(s)]


@pytest.mark.parametrize("backend", list(ALL_BACKENDS))
@pytest.mark.parametrize("spec,k", ALIAS_CASES, ids=[f"{s.name}-{s.inputs[k]}" for s, k in ALIAS_CASES])
def test_out_aliasing_an_input(spec, k, backend):
    """out= the very array of an input gives what a separate out gives (the twin once read an input it
    had already overwritten: the closure residuals with out= the tie-rod end I)."""
    f = getattr(ALL_BACKENDS[backend], spec.name)
    args = spec.pack(inputs(spec, 1, n=300, seed=12))
    expect = f(*args)
    aliased = [np.array(a, dtype=float) for a in args]
    res = f(*aliased, out=aliased[k])
    assert res is aliased[k] or np.shares_memory(res, aliased[k])
    np.testing.assert_array_equal(aliased[k], expect)


@pytest.mark.parametrize("backend", list(ALL_BACKENDS))
@pytest.mark.parametrize("spec", SPECS, ids=SPEC_IDS)
def test_casting_as_the_ufuncs_cast(spec, backend):
    """Inputs that cast to float64 safely (bool, integers) are taken; complex, strings and objects are
    refused; the result goes into out by the 'same_kind' rule (float32 yes, int64 no): the compiled
    ufuncs' rules, and the NumPy twin's the same."""
    f = getattr(ALL_BACKENDS[backend], spec.name)
    args = spec.pack(typical(spec))
    ref = f(*args)
    with pytest.raises(TypeError):
        f(*args, out=np.empty(ref.shape, dtype=np.int64))
    f32 = np.empty(ref.shape, dtype=np.float32)
    f(*args, out=f32)
    np.testing.assert_array_equal(f32, ref.astype(np.float32))
    for bad in (lambda a: a.astype(complex), lambda a: a.astype(str), lambda a: a.astype(object)):
        with pytest.raises(TypeError):
            f(*[bad(np.asarray(a)) if k == 0 else a for k, a in enumerate(args)])
    ints = [np.ones_like(a, dtype=np.int64) if n == "u" else a for a, n in zip(args, spec.inputs)]
    np.testing.assert_array_equal(f(*ints), f(*[np.asarray(a, dtype=float) for a in ints]))
