"""dask, the optional engine for sweeps larger than memory or one machine: the compiled kernels take dask
arrays through the ufunc protocol, closure.solve builds a graph of one task per block; both give the NumPy
results bit for bit, on dask's local schedulers.  dask is the `dask` extra, installed by `make test`."""
import os

import numpy as np
import pytest

import frontwheel as fw
import frontwheel.numpy as fnp
from frontwheel import closure, fast, geometry as geo

try:
    import dask
    import dask.array as da
except ImportError:  # pragma: no cover - the extra is installed by `make test`
    if os.environ.get("CI") == "true":
        raise
    pytest.skip("dask (the dask extra) is missing: pip install 'frontwheel[dask]'", allow_module_level=True)

SCHEDULERS = ["synchronous", "threads"]


def same(a, b, name=""):
    """The same array, floats bit for bit (NaN payloads and signed zeros included)."""
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape and a.dtype == b.dtype, (name, a.shape, b.shape, a.dtype, b.dtype)
    if a.dtype.kind == "f":
        assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), name
    else:
        assert np.array_equal(a, b), name


def near(a, b):
    """The NumPy twin's contract between two calls (tests/test_kernels.py LAYOUT_ULPS): within 2 x 4 ulp of the
    output's scale, max(1, |value|); NumPy's own sin, cos, ... may differ by an ulp between a chunk and the whole."""
    np.testing.assert_allclose(a, b, rtol=0, atol=8 * np.finfo(np.float64).eps * max(1.0, np.abs(b).max()))


def same_closure(lazy, ref, **compute):
    """A Closure of dask arrays, its fields declared as they compute, against a NumPy solve."""
    got = lazy.compute(**compute)
    assert set(got.keys()) == set(ref.keys()) == set(lazy.keys())
    for name in ref.keys():
        # as declared, before computing (the reasons are str objects; a scalar solve's reason is a str)
        assert lazy[name].dtype == (object if name == "reason" else np.asarray(ref[name]).dtype), name
        assert type(got[name]) is type(ref[name]), name
        if name == "reason":
            same(np.asarray(got[name], dtype=object), np.asarray(ref[name], dtype=object), name)
        else:
            same(got[name], ref[name], name)


@pytest.mark.parametrize("build", ["strict", "fast", "numpy"])
@pytest.mark.parametrize("scheduler", SCHEDULERS)
def test_kernels_take_dask_arrays_lazily(scheduler, build):
    """A compiled element-wise kernel through the ufunc protocol, and every kernel (frontwheel.numpy's too,
    Python functions) through fw.apply_gufunc, those with fixed core dimensions (a (3,3) frame out; points
    in and a (39) vector out) included: a dask array in, a dask array out with the input's chunks (nothing
    computed yet), the NumPy kernel's values when computed."""
    k = {"strict": fw, "fast": fast, "numpy": fnp}[build]
    check = near if build == "numpy" else same
    rng = np.random.default_rng(7)
    alpha, sigma = rng.uniform(-0.5, 0.5, (2, 1000))
    a = da.from_array(alpha, chunks=300)
    if build != "numpy":
        lazy = k.ground_camber(a, sigma, 0.01, 0.02, 1.0)
        assert isinstance(lazy, da.Array) and lazy.chunks == a.chunks
        check(lazy.compute(scheduler=scheduler), k.ground_camber(alpha, sigma, 0.01, 0.02, 1.0))
    lazy = fw.apply_gufunc(k.ground_camber, a, sigma, 0.01, 0.02, 1.0)
    assert isinstance(lazy, da.Array) and lazy.chunks == a.chunks
    check(lazy.compute(scheduler=scheduler), k.ground_camber(alpha, sigma, 0.01, 0.02, 1.0))
    theta = rng.uniform(-0.3, 0.3, 1000)
    frame = fw.apply_gufunc(k.lower_arm_frame, da.from_array(theta, chunks=250), 0.02, 0.1)
    assert isinstance(frame, da.Array) and frame.shape == (1000, 3, 3) and frame.chunks[0] == (250,) * 4
    check(frame.compute(scheduler=scheduler), k.lower_arm_frame(theta, 0.02, 0.1))
    # points in: a solved state's outputs from its unknowns, the point inputs chunked with the states
    g = geo.example("sedan")
    d = geo.describe(g)
    c = closure.solve(g, np.linspace(-0.05, 0.05, 600), 0.0, 1.0, rates=False)
    q = [c.theta_oa, c.theta_bc, c.alpha_K]
    args = (d.theta_L, d.phi_L, d.l_L, d.c, d.theta_U, d.phi_U, d.l_U, d.l_J, d.l_K, d.eps, d.spindle_offset, 1.0,
            d.l_G, d.l_GH, d.phi_kh)
    rest = (d.p_L, d.points["q"], g.wheel_radius)
    i = np.broadcast_to(c.I, (600, 3))
    out = fw.apply_gufunc(k.closure_outputs, *(da.from_array(x, chunks=200) for x in q), *args,
                          da.from_array(i, chunks=(200, 3)), *rest)
    assert out.shape == (600, 39) and out.chunks == ((200,) * 3, (39,))
    check(out.compute(scheduler=scheduler), k.closure_outputs(*q, *args, i, *rest))


def test_fixed_core_dimensions_are_named_for_dask():
    from frontwheel._dask import _named

    assert _named("(),(3)->(3,3)") == ("(),(d0)->(d1,d2)", {"d1": 3, "d2": 3})
    assert _named("(3),(3)->(39)") == ("(d0),(d1)->(d2)", {"d2": 39})


@pytest.mark.parametrize("scheduler", SCHEDULERS + ["processes"])
def test_solve_of_dask_arrays_is_the_numpy_solve(scheduler):
    """A grid of wheel travel (chunked in 5 blocks, uneven) by rack travel, the right wheel, with states
    that do not assemble among them: every field, ok and reason included, is the NumPy solve's, bit for
    bit; the fields are dask arrays until computed, chunked as the inputs (a point's 3 in one chunk).  With
    the processes scheduler the graph, the geometry in it, is pickled to other processes, as a cluster's is."""
    g = geo.example("sedan")
    travel, rack = np.linspace(-0.3, 0.3, 41)[:, None], np.linspace(-0.06, 0.06, 23)[None, :]
    ref = closure.solve(g, travel, rack, -1.0)
    lazy = closure.solve(g, da.from_array(travel, chunks=(10, 1)), rack, -1.0)
    assert isinstance(lazy.camber, da.Array) and lazy.camber.chunks == ((10, 10, 10, 10, 1), (23,))
    assert lazy.K.chunks == ((10, 10, 10, 10, 1), (23,), (3,))
    assert 50 < np.count_nonzero(~ref.ok) < ref.ok.size
    same_closure(lazy, ref, scheduler=scheduler)
    # a field stored by its declared dtype keeps its whole value (the reasons are object, not one character)
    stored = np.empty(lazy.reason.shape, lazy.reason.dtype)
    da.store(lazy.reason, stored, scheduler="threads")  # (into this process's memory)
    same(stored, ref.reason, "reason")
    # one field alone, and a reduction, without the others
    same(lazy.toe_in.compute(scheduler=scheduler), ref.toe_in, "toe_in")
    assert float(da.nanmax(lazy.camber).compute(scheduler=scheduler)) == np.nanmax(ref.camber)


def test_every_input_may_be_dask_and_chunked_on_both_axes():
    """travel, steering and side all dask, chunked differently: broadcast and rechunked together; left and
    right wheels in one call, with rates."""
    g = geo.example("sedan")
    travel, rack = np.linspace(-0.08, 0.08, 12)[:, None], np.linspace(-0.04, 0.04, 9)[None, :]
    side = np.where(np.arange(9) % 2, 1.0, -1.0)[None, :]
    ref = closure.solve(g, travel, rack, side)
    lazy = closure.solve(g, da.from_array(travel, chunks=(5, 1)), da.from_array(rack, chunks=(1, 4)),
                         da.from_array(side, chunks=(1, 3)))
    assert ref.ok.all()
    same_closure(lazy, ref, scheduler="threads")


@pytest.mark.parametrize("shape", [(), (0,), (3, 0)])
def test_scalar_and_empty_dask_inputs(shape):
    """0-d dask inputs compute to what a NumPy solve of scalars gives (scalars, points (3,)); empty ones to
    empty fields of the right shapes."""
    g = geo.example("sedan")
    travel = np.full(shape, 0.02)
    same_closure(closure.solve(g, da.from_array(travel), 0.01, 1.0), closure.solve(g, travel, 0.01, 1.0))


def test_a_persisted_field_holds_only_its_own_values():
    """Each block's fields are arrays of their own: a field kept (persisted) does not keep the block's
    other outputs alive with it."""
    lazy = closure.solve(geo.example("sedan"), da.from_array(np.linspace(-0.05, 0.05, 100), chunks=50), 0.0, 1.0)
    block = lazy.camber.blocks[0].compute(scheduler="synchronous")
    assert block.base is None or block.base.nbytes == block.nbytes


def test_inputs_of_unknown_chunk_sizes_are_refused_clearly():
    t = da.from_array(np.linspace(-0.05, 0.05, 10), chunks=5)
    with pytest.raises(ValueError, match="compute_chunk_sizes"):
        closure.solve(geo.example("sedan"), t[t > 0], 0.0, 1.0)


def test_a_bad_side_in_a_dask_array_is_reported_when_its_block_is_solved():
    lazy = closure.solve(geo.example("sedan"), da.zeros(10, chunks=5), 0.0, da.from_array(np.r_[np.ones(9), 0.5], chunks=5))
    with pytest.raises(ValueError, match="side must be"):
        lazy.compute(scheduler="synchronous")
    with pytest.raises(ValueError, match="side must be"):  # a NumPy side, at once
        closure.solve(geo.example("sedan"), da.zeros(10, chunks=5), 0.0, 0.5)


def test_apply_gufunc_passes_dask_options_on():
    a = da.from_array(np.linspace(-0.3, 0.3, 10), chunks=5)
    out = fw.apply_gufunc(fw.lower_arm_frame, a, 0.02, 0.1, output_dtypes=np.float64)
    assert out.dtype == np.float64 and out.shape == (10, 3, 3)
    same(fw.apply_gufunc(fw.ground_camber, a, 0.1, 0.0, 0.0, 1.0, output_dtypes=float).compute(),
         fw.ground_camber(np.linspace(-0.3, 0.3, 10), 0.1, 0.0, 0.0, 1.0))


def test_a_numpy_closure_computes_to_itself():
    c = closure.solve(geo.example("sedan"), 0.01, 0.0, 1.0)
    assert c.compute() is c
