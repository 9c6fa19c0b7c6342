"""The generated Newton solvers (derive/kernels.py SolverSpec: closure_newton_wheel, closure_newton_ball): the rule
the spec states, checked sample by sample against its two kernels iterated here in plain Python; the NumPy backend's
solver against the compiled one; the ufunc's handling of its arguments."""
import warnings

import numpy as np
import pytest

import frontwheel as fw
import frontwheel.numpy as fwn
from derive.kernels import SOLVERS
from frontwheel._generated import numpy_kernels
from frontwheel import _linkage, closure, geometry as geo
from frontwheel.model import Corner

MODES = [s.name.rsplit("_", 1)[1] for s in SOLVERS]


def states(mode, side, n=160, seed=3):
    """n Sedan states of one side, their first-order starts, and the solver's other arguments: most assemble,
    some ask for a travel no arm reaches (they run to the iteration limit), one has a NaN input (a step that is
    not finite: stopped at once)."""
    corner = Corner(geo.example("sedan"))
    d = corner.paper
    rng = np.random.default_rng(seed)
    travel, rack = rng.uniform(-0.08, 0.08, n), rng.uniform(-0.04, 0.04, n)
    travel[:8] = rng.uniform(0.4, 0.6, 8) * rng.choice([-1, 1], 8)  # out of reach
    u = np.full(n, side)
    i, _ = closure.inner_joint(corner, rack, u)
    setup = _linkage.Setup(corner, mode, closure.TOLERANCE, closure.MAX_ITERATIONS)
    q = _linkage._first_guess(corner, travel, rack, u, mode, setup.first)
    q[8] = [np.nan, q[8, 1], q[8, 2]]
    target = setup.base + travel
    return [q[:, 0], q[:, 1], q[:, 2], *_linkage._geometry_args(d), i, d.l_I, target, u]


def reference(mode, args, tolerance, step_small, iterations):
    """The SolverSpec rule, one sample at a time, on the compiled step and check kernels."""
    step_k, check_k = getattr(fw, f"closure_step_{mode}"), getattr(fw, f"closure_check_{mode}")
    n = len(args[0])
    out = np.empty((n, 10))
    with np.errstate(all="ignore"):
        for j in range(n):
            x = [float(a[j]) for a in args[:3]]
            rest = [np.asarray(a)[j] if np.ndim(a) and len(np.shape(a)) and np.shape(a)[0] == n else a for a in args[3:]]
            it, stuck = 0, False
            while True:
                if not it < iterations:
                    c = check_k(*x, *rest)
                    stuck = False
                    break
                s = step_k(*x, *rest)
                finite = np.isfinite(s)
                x = [xk + sk if fk else xk for xk, sk, fk in zip(x, s, finite)]
                stuck = not finite.all()
                it += 1
                if stuck or not (np.abs(s) > step_small).any():
                    c = check_k(*x, *rest)
                    if stuck or (np.abs(c[:3]) <= tolerance).all():
                        break
            out[j] = [*x, *c, 1.0 if stuck else 0.0]
    return out


def same_bits(a, b):
    return a.shape == b.shape and np.array_equal(np.ascontiguousarray(a).view(np.uint64),
                                                 np.ascontiguousarray(b).view(np.uint64))


@pytest.mark.parametrize("tolerance", [closure.TOLERANCE, 0.0, np.nan])
@pytest.mark.parametrize("iterations", [25, 2, 0, np.nan])
@pytest.mark.parametrize("side", [1.0, -1.0])
@pytest.mark.parametrize("mode", MODES)
def test_the_solver_is_its_two_kernels_iterated_sample_by_sample(mode, side, iterations, tolerance):
    """(A tolerance of 0 or NaN is met by no residual: every state then runs to its limit unless stuck, which
    tells a stop rule that looks at the residuals from one that does not.)"""
    args = states(mode, side)
    got = getattr(fw, f"closure_newton_{mode}")(*args, tolerance, closure.STEP_SMALL, iterations)
    want = reference(mode, args, tolerance, closure.STEP_SMALL, iterations)
    assert same_bits(got, want)
    # and the NumPy backend's iteration, driven by the same compiled kernels, to the bit
    driven = numpy_kernels._newton(getattr(fw, f"closure_step_{mode}"), getattr(fw, f"closure_check_{mode}"), 3, args,
                                   [a in ("c", "i") for a in SOLVERS[0].step.inputs], tolerance, closure.STEP_SMALL,
                                   iterations, (len(args[0]),))
    assert same_bits(driven, want)
    met = (np.abs(got[:, 3:6]) <= closure.TOLERANCE).all(axis=1)
    if iterations == 25 and tolerance == closure.TOLERANCE:  # most converge, the unreachable do not, NaN stops
        assert met[9:].all() and not met[:8].any()
        assert got[8, 9] == 1.0 and (got[np.arange(len(got)) != 8, 9] == 0.0).all()
    if iterations == 0:  # no step: the starts, checked
        assert same_bits(got[:, :3], np.stack(args[:3], axis=1)) and not got[:, 9].any()


def test_a_samples_result_does_not_depend_on_the_others():
    args = states("wheel", 1.0, n=600)
    solve = lambda a: fw.closure_newton_wheel(*a, closure.TOLERANCE, closure.STEP_SMALL, 25)  # noqa: E731
    whole = solve(args)
    order = np.random.default_rng(0).permutation(600)
    shuffled = solve([a[order] if np.ndim(a) and np.shape(a)[0] == 600 else a for a in args])
    assert same_bits(shuffled, whole[order])
    for k in (0, 8, 9, 255, 256, 599):  # alone, and across the C loop's blocks of 256
        one = solve([a[k:k + 1] if np.ndim(a) and np.shape(a)[0] == 600 else a for a in args])
        assert same_bits(one[0], whole[k])


@pytest.mark.parametrize("mode", MODES)
def test_the_numpy_backend_solves_the_same_states(mode):
    args = states(mode, -1.0)
    name = f"closure_newton_{mode}"
    got = getattr(fwn, name)(*args, closure.TOLERANCE, closure.STEP_SMALL, 25)
    want = getattr(fw, name)(*args, closure.TOLERANCE, closure.STEP_SMALL, 25)
    met = (np.abs(want[:, 3:6]) <= closure.TOLERANCE).all(axis=1)
    assert np.array_equal(met, (np.abs(got[:, 3:6]) <= closure.TOLERANCE).all(axis=1))
    assert np.array_equal(got[:, 9], want[:, 9])
    np.testing.assert_allclose(got[met, :3], want[met, :3], rtol=0, atol=1e-12)  # the same solution


def test_arguments_broadcast_out_and_no_warnings():
    args = states("wheel", 1.0, n=40)
    want = fw.closure_newton_wheel(*args, closure.TOLERANCE, closure.STEP_SMALL, 25)
    out = np.full((10, 40), 7.0).T  # a non-contiguous out
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a diverging start raises no floating-point warning
        r = fw.closure_newton_wheel(*args, closure.TOLERANCE, closure.STEP_SMALL, 25, out=out)
        r2 = fwn.closure_newton_wheel(*args, closure.TOLERANCE, closure.STEP_SMALL, 25)
    assert r is out and same_bits(out, want) and r2.shape == (40, 10)
    # a different limit per sample, and one that is NaN: that sample takes no step
    limits = np.full(40, 25.0)
    limits[10], limits[11] = np.nan, 1.0
    r = fw.closure_newton_wheel(*args, closure.TOLERANCE, closure.STEP_SMALL, limits)
    ref = reference("wheel", [a[10:12] if np.ndim(a) and np.shape(a)[0] == 40 else a for a in args],
                    closure.TOLERANCE, closure.STEP_SMALL, 0)
    assert same_bits(r[10], ref[0])
    assert same_bits(r[11], fw.closure_newton_wheel(*[a[11:12] if np.ndim(a) and np.shape(a)[0] == 40 else a
                                                      for a in args], closure.TOLERANCE, closure.STEP_SMALL, 1)[0])
    assert same_bits(np.delete(r, [10, 11], 0), np.delete(want, [10, 11], 0))
    empty = fw.closure_newton_wheel(*[a[:0] if np.ndim(a) and np.shape(a)[0] == 40 else a for a in args],
                                    closure.TOLERANCE, closure.STEP_SMALL, 25)
    assert empty.shape == (0, 10)
    assert fwn.closure_newton_wheel(*[a[:0] if np.ndim(a) and np.shape(a)[0] == 40 else a for a in args],
                                    closure.TOLERANCE, closure.STEP_SMALL, 25).shape == (0, 10)


def test_the_solver_says_what_it_is():
    for s in SOLVERS:
        doc = getattr(fw, s.name).__doc__
        assert s.step.name in doc or "Newton" in doc
        for name in s.STOPS:
            assert f"{name}: " in doc
        assert getattr(fwn, s.name).__doc__.split("\n")[0] in doc  # the summary, after the ufunc's signature


def test_the_rule_on_a_step_only_partly_finite_and_an_endless_limit():
    """_newton (the NumPy backend's iteration) on a toy system, x_k -> 2 - x_k^2 ... whose step is finite in one
    unknown and not the other: the finite component is taken and the sample stops as stuck; an infinite limit
    stops at 10^4 steps (the C solver shares the limit: FW_NEWTON_MAX_ITERATIONS)."""
    def step(x0, x1):  # Newton on (x0^2 - 2, x1 = 1/0 where x0 < 0)
        return np.stack([(2 - x0 * x0) / (2 * x0), np.where(x0 < 0, np.inf, 1 - x1)], axis=-1)

    def check(x0, x1):
        return np.stack([x0 * x0 - 2, x1 - 1], axis=-1)

    x0, x1 = np.array([1.0, -1.0, 3.0]), np.array([0.0, 0.0, 0.0])
    r = numpy_kernels._newton(step, check, 2, [x0, x1], [False, False], 1e-15, 1e-9, 50, (3,))
    assert abs(r[0, 0] - np.sqrt(2)) < 1e-15 and r[0, 1] == 1.0 and r[0, 4] == 0.0  # converged
    assert r[1, 0] == -1.5 and r[1, 1] == 0.0 and r[1, 4] == 1.0  # the finite component taken once, then stopped
    assert r[2, 4] == 0.0 and abs(r[2, 0] - np.sqrt(2)) < 1e-15
    calls = []

    def slow(x0, x1):  # a step that never gets small: runs to the limit
        calls.append(len(x0))
        return np.stack([np.ones_like(x0), np.ones_like(x1)], axis=-1)

    r = numpy_kernels._newton(slow, check, 2, [x0[:1], x1[:1]], [False, False], 1e-15, 1e-9, np.inf, (1,))
    assert len(calls) == 10_000 and r[0, 0] == 1.0 + 1e4


@pytest.mark.parametrize("module", [fw, fwn], ids=["compiled", "numpy"])
def test_a_solver_stops_at_its_own_limit(module, monkeypatch):
    """An infinite limit is the cap: 10^4 steps in C; in the NumPy backend (whose Python-level loop would take
    20 s for 3 x 10^4 steps) the cap is set to 50 here, and the toy test above holds it at 10^4 to the step."""
    cap = 10_000
    if module is fwn:
        assert numpy_kernels._NEWTON_MAX_ITERATIONS == cap
        cap = 50
        monkeypatch.setattr(numpy_kernels, "_NEWTON_MAX_ITERATIONS", cap)
    args = states("wheel", 1.0, n=12)
    args = [a[:8] if np.ndim(a) and np.shape(a)[0] == 12 else a for a in args]  # the 8 that cannot converge
    solve = lambda limit: module.closure_newton_wheel(*args, closure.TOLERANCE, closure.STEP_SMALL, limit)  # noqa: E731
    endless = solve(np.inf)  # returns: the cap's steps
    assert not (np.abs(endless[:, 3:6]) <= closure.TOLERANCE).all(axis=1).any()
    assert same_bits(endless, solve(float(cap))) and not same_bits(endless, solve(cap - 1.0))


@pytest.mark.parametrize("mode", MODES)
def test_the_fast_builds_solver_meets_the_tolerance(mode):
    """frontwheel.fast's solver: its step and check kernels compute in double as the strict build's do (the residuals
    must reach 1e-12 m, far below float's), so it assembles the same states, to the same solutions."""
    import frontwheel.fast as fwf

    args = states(mode, 1.0)
    name = f"closure_newton_{mode}"
    got = getattr(fwf, name)(*args, closure.TOLERANCE, closure.STEP_SMALL, 25)
    want = getattr(fw, name)(*args, closure.TOLERANCE, closure.STEP_SMALL, 25)

    def met(r):
        return (np.abs(r[:, 3:6]) <= closure.TOLERANCE).all(axis=1)

    assert met(want).sum() > 100 and np.array_equal(met(got), met(want))
    np.testing.assert_allclose(got[met(want), :3], want[met(want), :3], rtol=0, atol=1e-9)
