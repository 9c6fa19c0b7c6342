"""The generated C's own atan2, asin and acos (derive/emit/trig.py, the runtime of every kernel) against
30-digit values over the whole double range, both builds; their special cases as C99's Annex F gives
them; no floating-point flag a libm call would not raise.

They are reached through frontwheel._ufuncs.atan2 / asin / acos (and _ufuncs_fast's): the very
functions of the compiled extensions, not a copy."""
import math

import mpmath
import numpy as np
import pytest

import frontwheel.fast
from frontwheel import _ufuncs, _ufuncs_fast

BUILDS = {"strict": _ufuncs, "fast": _ufuncs_fast}
STRICT_ULP = 2.0
REFERENCE = {"atan2": mpmath.atan2, "asin": mpmath.asin, "acos": mpmath.acos}


def ulps(got, exact):
    """|got - exact| in units in the last place of the exact value (subnormal spacing below 2^-1022)."""
    if exact == 0:
        return 0.0 if got == 0 else math.inf
    e = int(mpmath.floor(mpmath.log(abs(exact), 2)))
    return float(abs(mpmath.mpf(got) - exact) / mpmath.mpf(2) ** max(e - 52, -1074))


def doubles(rng, n, lo_exp=-1074, hi_exp=1023):
    """n doubles of random sign with exponents uniform over [lo_exp, hi_exp]: the whole range."""
    return rng.choice([-1.0, 1.0], n) * np.ldexp(rng.uniform(1.0, 2.0, n), rng.integers(lo_exp, hi_exp, n))


def atan2_samples():
    rng = np.random.default_rng(11)
    n = 6000
    x = doubles(rng, n)
    y = doubles(rng, n)
    # ratios |y/x| over every size, and dense near the split points (1/2, 1) and the octants
    x2 = doubles(rng, n, -60, 60)
    y2 = x2 * rng.choice([-1.0, 1.0], n) * 2.0 ** rng.uniform(-60, 60, n)
    x3 = rng.uniform(-1, 1, n)
    y3 = x3 * rng.choice([-1.0, 1.0], n) * rng.choice([0.5, 1.0, 2.0], n) * (1 + rng.uniform(-1e-3, 1e-3, n))
    # both tiny: small multiples of the smallest subnormal, every sign and order (halving an odd multiple
    # of it is not exact: the split once went wrong there, by up to 1.3e7 ulp)
    k, m = rng.integers(1, 300, n), rng.integers(1, 300, n)
    y4 = rng.choice([-1.0, 1.0], n) * k * 5e-324
    x4 = rng.choice([-1.0, 1.0], n) * m * 5e-324
    pairs = [(a, b) for a, b in ((2, 3), (4, 7), (8, 15)) for a, b in ((a, b), (b, a))]
    y5 = np.array([sy * a * 5e-324 for a, _ in pairs for sy in (1, -1) for _sx in (1, -1)])
    x5 = np.array([sx * b * 5e-324 for _, b in pairs for _sy in (1, -1) for sx in (1, -1)])
    return (np.concatenate([y, y2, y3, y4, y5, rng.uniform(-1, 1, n)]),
            np.concatenate([x, x2, x3, x4, x5, rng.uniform(-1, 1, n)]))


def unit_samples():
    rng = np.random.default_rng(12)
    n = 6000
    # dense about |x| = 1/2 (the split) and |x| = 1 - 2 ASIN_EXACT^2 = 0.69157 (where w = sqrt((1 - |x|)/2)
    # passes ASIN_EXACT and asin changes its form)
    from derive.emit.trig import ASIN_EXACT

    switch = 1 - 2 * ASIN_EXACT**2
    return np.concatenate([rng.uniform(-1, 1, n), rng.choice([-1.0, 1.0], n) * (1 - 2.0 ** rng.uniform(-53, -1, n)),
                           doubles(rng, n, -1074, -1), rng.choice([-1.0, 1.0], n) * rng.uniform(0.45, 0.55, n),
                           rng.choice([-1.0, 1.0], n) * rng.uniform(switch - 0.02, switch + 0.02, n),
                           [0.5, -0.5, np.nextafter(0.5, 1), np.nextafter(-0.5, -1), 1.0, -1.0]])


def errors(name, build):
    f = getattr(BUILDS[build], name)
    args = atan2_samples() if name == "atan2" else (unit_samples(),)
    got = f(*args)
    worst, where = 0.0, None
    with mpmath.workdps(30):
        for k in range(len(got)):
            exact = REFERENCE[name](*[mpmath.mpf(float(a[k])) for a in args])
            e = ulps(float(got[k]), exact) if build == "strict" else float(abs(mpmath.mpf(float(got[k])) - exact))
            if e > worst:
                worst, where = e, tuple(float(a[k]) for a in args)
    return worst, where


@pytest.mark.parametrize("name", ["atan2", "asin", "acos"])
def test_strict_within_2_ulp_over_the_whole_range(name):
    worst, where = errors(name, "strict")
    assert worst <= STRICT_ULP, (name, worst, where)


@pytest.mark.parametrize("name", ["atan2", "asin", "acos"])
def test_fast_within_the_fast_builds_budget(name):
    """Absolute error in radians (the results are at most pi), against the fast build's budget."""
    worst, where = errors(name, "fast")
    assert worst <= frontwheel.fast.ERROR_BUDGET, (name, worst, where)
    assert worst > 1e-12  # the fast build really takes its shorter polynomials


INF, NAN = math.inf, math.nan
ATAN2_CASES = [  # (y, x, atan2(y, x)) by C99 Annex F.9.1.4
    (0.0, 0.0, 0.0), (-0.0, 0.0, -0.0), (0.0, -0.0, math.pi), (-0.0, -0.0, -math.pi),
    (0.0, 1.0, 0.0), (-0.0, 1.0, -0.0), (0.0, -1.0, math.pi), (-0.0, -1.0, -math.pi),
    (1.0, 0.0, math.pi / 2), (-1.0, 0.0, -math.pi / 2), (1.0, -0.0, math.pi / 2), (-1.0, -0.0, -math.pi / 2),
    (1.0, INF, 0.0), (-1.0, INF, -0.0), (1.0, -INF, math.pi), (-1.0, -INF, -math.pi),
    (INF, 1.0, math.pi / 2), (-INF, 1.0, -math.pi / 2), (INF, -1.0, math.pi / 2), (-INF, -1.0, -math.pi / 2),
    (INF, INF, math.pi / 4), (-INF, INF, -math.pi / 4), (INF, -INF, 3 * math.pi / 4), (-INF, -INF, -3 * math.pi / 4),
    (1.0, 1.0, math.pi / 4), (1.0, -1.0, 3 * math.pi / 4), (-1.0, -1.0, -3 * math.pi / 4),
    (5e-324, 1.0, 5e-324), (1.7976931348623157e308, 1.7976931348623157e308, math.pi / 4),
    (1e-300, 1e300, 0.0), (-1e300, -1e-300, -math.pi / 2),
]


@pytest.mark.parametrize("build", list(BUILDS))
def test_atan2_special_cases(build):
    y, x, expect = (np.array(v) for v in zip(*ATAN2_CASES))
    with np.errstate(invalid="raise", divide="raise", over="raise"):  # no flag (underflow aside: NumPy ignores it)
        got = BUILDS[build].atan2(y, x)
    np.testing.assert_array_equal(got, expect)  # exact values and signs of zero (assert_array_equal checks them)
    assert np.array_equal(np.signbit(got), np.signbit(expect))


@pytest.mark.parametrize("build", list(BUILDS))
def test_nan_in_nan_out_without_flags(build):
    m = BUILDS[build]
    with np.errstate(invalid="raise", divide="raise", over="raise"):
        assert np.isnan(m.atan2(np.array([NAN, 1.0, NAN, INF, NAN]), np.array([1.0, NAN, NAN, NAN, INF]))).all()
        assert np.isnan(m.asin(np.array([NAN, -NAN]))).all() and np.isnan(m.acos(np.array([NAN]))).all()


@pytest.mark.parametrize("build", list(BUILDS))
def test_asin_acos_ends_and_outside(build):
    m = BUILDS[build]
    x = np.array([0.0, -0.0, 1.0, -1.0, 0.5, -0.5])
    np.testing.assert_array_equal(m.asin(x)[:4], [0.0, -0.0, math.pi / 2, -math.pi / 2])
    assert np.signbit(m.asin(x)[1])
    np.testing.assert_array_equal(m.acos(x)[2:4], [0.0, math.pi])
    np.testing.assert_allclose(m.acos(x[:2]), math.pi / 2, rtol=0, atol=1e-15)
    # past +-1 (and the infinities): NaN with the invalid flag, as libm's asin and acos
    out = np.array([1.0 + 2**-52, -2.0, 1e300, INF, -INF])
    with np.errstate(invalid="ignore"):
        assert np.isnan(m.asin(out)).all() and np.isnan(m.acos(out)).all()
    for f in (m.asin, m.acos):
        with np.errstate(invalid="raise", over="raise"), pytest.raises(FloatingPointError, match="invalid"):
            f(out[:1])


@pytest.mark.parametrize("build", list(BUILDS))
def test_no_flag_inside_the_domains(build):
    """No invalid, divide or overflow flag for any argument in the functions' domains (NumPy would warn)."""
    m = BUILDS[build]
    y, x = atan2_samples()
    u = unit_samples()
    with np.errstate(invalid="raise", divide="raise", over="raise"):
        m.atan2(y, x), m.asin(u), m.acos(u)


def test_kernels_call_no_libm_inverse_trig():
    """Every angle kernel uses the runtime's functions: the generated C calls no libm atan2, asin, acos."""
    import re

    from derive.emit import GENERATED

    text = re.sub(r"/\*.*?\*/", "", (GENERATED / "frontwheel_kernels.c").read_text(), flags=re.S)  # code only
    assert "fw_atan2(" in text and "fw_asin(" in text
    assert not re.findall(r"(?<![\w])(atan2|asin|acos|atan)\(", text)
