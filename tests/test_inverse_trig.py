"""The generated C's own atan2, asin and acos (derive/emit/trig.py, the runtime of every kernel) against
30-digit values over the whole double range, both builds; their special cases as C99's Annex F gives
them; no floating-point flag a libm call would not raise.  The same for their single-precision versions
(atan2f, asinf, acosf: the fast build's algebra, which is float) over the whole float range.

They are reached through frontwheel._ufuncs.atan2 / asin / acos / atan2f / asinf / acosf (and
_ufuncs_fast's): the very functions of the compiled extensions, not a copy.  The float ones take and
return float64 arrays whose values they round to float first; the tests pass floats only."""
import functools
import math

import mpmath
import numpy as np
import pytest

import frontwheel.fast
from frontwheel import _ufuncs, _ufuncs_fast

BUILDS = {"strict": _ufuncs, "fast": _ufuncs_fast}
STRICT_ULP = 2.0
# the float functions, both builds: in float ulps of the exact value (measured: at most 1.615, atan2f at a ratio
# just above 1/2, the worst a review's search of ~10^8 points found; two of its points are among the samples)
FLOAT_ULP = 2.0
REFERENCE = {"atan2": mpmath.atan2, "asin": mpmath.asin, "acos": mpmath.acos}
FLOAT_NAMES = ("atan2f", "asinf", "acosf")
# (significand bits, smallest exponent of a normal number, smallest subnormal) of each precision
FORMATS = {"double": (53, -1022, 5e-324), "float": (24, -126, float(np.float32(1.4e-45)))}


def ulps(got, exact, precision="double"):
    """|got - exact| in units in the last place of the exact value in that precision (subnormal spacing below
    its smallest normal number)."""
    if exact == 0:
        return 0.0 if got == 0 else math.inf
    bits, emin, _ = FORMATS[precision]
    e = int(mpmath.floor(mpmath.log(abs(exact), 2)))
    return float(abs(mpmath.mpf(got) - exact) / mpmath.mpf(2) ** (max(e, emin) - bits + 1))


def doubles(rng, n, lo_exp=-1074, hi_exp=1023):
    """n doubles of random sign with exponents uniform over [lo_exp, hi_exp]: the whole range."""
    return rng.choice([-1.0, 1.0], n) * np.ldexp(rng.uniform(1.0, 2.0, n), rng.integers(lo_exp, hi_exp + 1, n))


def as_float(x):
    """x rounded to float32 and back: the values the float functions take exactly (beyond its range: inf)."""
    with np.errstate(over="ignore"):
        return np.asarray(x, dtype=np.float32).astype(np.float64)


def atan2_samples(precision="double"):
    """(y, x) over the whole range of the precision (for float: the same kinds of sample, rounded to float)."""
    rng = np.random.default_rng(11)
    n = 6000
    lo, hi = (-1074, 1023) if precision == "double" else (-149, 127)
    tiny = FORMATS[precision][2]
    x = doubles(rng, n, lo, hi)
    y = doubles(rng, n, lo, hi)
    # ratios |y/x| over every size, and dense near the split points (1/2, 1) and the octants
    x2 = doubles(rng, n, -60, 60)
    y2 = x2 * rng.choice([-1.0, 1.0], n) * 2.0 ** rng.uniform(-60, 60, n)
    x3 = rng.uniform(-1, 1, n)
    y3 = x3 * rng.choice([-1.0, 1.0], n) * rng.choice([0.5, 1.0, 2.0], n) * (1 + rng.uniform(-1e-3, 1e-3, n))
    # both tiny: small multiples of the smallest subnormal, every sign and order (halving an odd multiple
    # of it is not exact: the split once went wrong there, by up to 1.3e7 ulp)
    k, m = rng.integers(1, 300, n), rng.integers(1, 300, n)
    y4 = rng.choice([-1.0, 1.0], n) * k * tiny
    x4 = rng.choice([-1.0, 1.0], n) * m * tiny
    pairs = [(a, b) for a, b in ((2, 3), (4, 7), (8, 15)) for a, b in ((a, b), (b, a))]
    y5 = np.array([sy * a * tiny for a, _ in pairs for sy in (1, -1) for _sx in (1, -1)])
    x5 = np.array([sx * b * tiny for _, b in pairs for _sy in (1, -1) for sx in (1, -1)])
    y, x = (np.concatenate([y, y2, y3, y4, y5, rng.uniform(-1, 1, n)]),
            np.concatenate([x, x2, x3, x4, x5, rng.uniform(-1, 1, n)]))
    if precision == "double":
        return y, x
    # the worst points a review found (1.615 and 1.606 float ulps), where the ratio is just above 1/2
    worst_y, worst_x = [float.fromhex("0x1.5cdc64p-1"), float.fromhex("0x1.5575c8p+66")], [float.fromhex("0x1.538a38p+0"), float.fromhex("0x1.5572b6p+67")]
    return np.concatenate([as_float(y), worst_y]), np.concatenate([as_float(x), worst_x])


def unit_samples(precision="double"):
    rng = np.random.default_rng(12)
    n = 6000
    # dense about |x| = 1/2 (the split) and |x| = 1 - 2 ASIN_EXACT^2 = 0.69157 (where w = sqrt((1 - |x|)/2)
    # passes ASIN_EXACT and asin changes its form)
    from derive.emit.trig import ASIN_EXACT

    switch = 1 - 2 * ASIN_EXACT**2
    bits, _, _ = FORMATS[precision]
    lo = -1074 if precision == "double" else -149
    x = np.concatenate([rng.uniform(-1, 1, n), rng.choice([-1.0, 1.0], n) * (1 - 2.0 ** rng.uniform(-bits, -1, n)),
                        doubles(rng, n, lo, -1), rng.choice([-1.0, 1.0], n) * rng.uniform(0.45, 0.55, n),
                        rng.choice([-1.0, 1.0], n) * rng.uniform(switch - 0.02, switch + 0.02, n),
                        [0.5, -0.5, np.nextafter(0.5, 1), np.nextafter(-0.5, -1), 1.0, -1.0]])
    if precision == "double":
        return x
    f = np.float32
    ends = [np.nextafter(f(0.5), f(1)), np.nextafter(f(-0.5), f(-1)), np.nextafter(f(1), f(0)), np.nextafter(f(-1), f(0))]
    return np.concatenate([as_float(x), np.array(ends, dtype=np.float64)])


@functools.lru_cache(maxsize=None)
def exact_values(base, precision):
    """The samples of ``base`` (atan2, asin, acos) in a precision and their 30-digit values, computed once for both
    builds (the samples are the same)."""
    args = atan2_samples(precision) if base == "atan2" else (unit_samples(precision),)
    with mpmath.workdps(30):
        return args, [REFERENCE[base](*[mpmath.mpf(float(a[k])) for a in args]) for k in range(len(args[0]))]


def errors(name, build):
    """The worst errors of the function ``name`` of a build over its samples, in ulps of its precision and in
    radians: {measure: (worst, where)}."""
    f = getattr(BUILDS[build], name)
    precision = "float" if name in FLOAT_NAMES else "double"
    base = name.rstrip("f") if precision == "float" else name
    args, exacts = exact_values(base, precision)
    got = f(*args)
    worst = {"ulps": (0.0, None), "radians": (0.0, None)}
    with mpmath.workdps(30):
        for k, exact in enumerate(exacts):
            for measure, e in (("ulps", ulps(float(got[k]), exact, precision)),
                               ("radians", float(abs(mpmath.mpf(float(got[k])) - exact)))):
                if e > worst[measure][0]:
                    worst[measure] = (e, tuple(float(a[k]) for a in args))
    return worst


@pytest.mark.parametrize("name", ["atan2", "asin", "acos"])
def test_strict_within_2_ulp_over_the_whole_range(name):
    worst, where = errors(name, "strict")["ulps"]
    assert worst <= STRICT_ULP, (name, worst, where)


@pytest.mark.parametrize("name", ["atan2", "asin", "acos"])
def test_fast_within_the_fast_builds_budget(name):
    """Absolute error in radians (the results are at most pi), against the fast build's budget."""
    worst, where = errors(name, "fast")["radians"]
    assert worst <= frontwheel.fast.ERROR_BUDGET, (name, worst, where)
    assert worst > 1e-12  # the fast build really takes its shorter polynomials


@pytest.mark.parametrize("build", list(BUILDS))
@pytest.mark.parametrize("name", FLOAT_NAMES)
def test_float_within_2_float_ulp_over_the_whole_float_range(name, build):
    """The float algebra's functions (the fast build's; the strict build has them too, compiled without
    FMA contraction): within FLOAT_ULP float ulps of the 30-digit value of the float input, and so within the
    fast build's budget in radians."""
    worst = errors(name, build)
    assert worst["ulps"][0] <= FLOAT_ULP, (name, worst)
    # it really is single precision (a double result rounded to float is within 0.5 + 2^-29 float ulps)
    assert worst["ulps"][0] > 0.55
    assert worst["radians"][0] <= frontwheel.fast.ERROR_BUDGET, (name, worst)


@pytest.mark.parametrize("build", list(BUILDS))
@pytest.mark.parametrize("name", ["atan2", "asin", "acos", *FLOAT_NAMES])
def test_the_lean_forms_give_the_full_forms_bits(name, build):
    """fw_<name>_n (the ufunc's loop) takes the lean form of a block whose values are all inside it, the full form
    of any other.  A NaN every 64 values (in every block of 256) sends all of them through the full form: the other
    values keep their bits.  The samples: the whole range's (the full form's own tests) less those outside the
    lean forms (larger magnitude 0 or beyond 2^1020, 2^124 in float, for atan2; |x| > 1/2 for asin and acos), and
    the lean forms' largest magnitudes with their neighbours."""
    f = getattr(BUILDS[build], name)
    precision = "float" if name in FLOAT_NAMES else "double"
    big = 2.0**1020 if precision == "double" else 2.0**124  # (FW_D_SCALE_BITS and FW_F_SCALE_BITS, frontwheel_trig.h)
    if name.startswith("atan2"):
        y, x = atan2_samples(precision)
        below = np.nextafter(big, 0) if precision == "double" else float(np.nextafter(np.float32(big), np.float32(0)))
        edge = np.array([big, below, big / 2, big / 4])
        y, x = np.concatenate([y, edge, -edge, edge / 3]), np.concatenate([x, edge / 3, edge, -edge])
        if precision == "float":
            y, x = as_float(y), as_float(x)
        m = np.maximum(np.abs(y), np.abs(x))
        args = [a[(m > 0) & (m <= big)] for a in (y, x)]
    else:
        u = unit_samples(precision)
        args = [u[np.abs(u) <= 0.5]]
    n = len(args[0]) - len(args[0]) % 64
    args = [a[:n] for a in args]
    assert n > 5000
    clean = f(*args)
    spoilt = [a.copy() for a in args]
    for a in spoilt:
        a[::64] = np.nan
    mixed = f(*spoilt)
    keep = np.ones(n, bool)
    keep[::64] = False
    assert np.isnan(mixed[~keep]).all()
    np.testing.assert_array_equal(mixed[keep], clean[keep])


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


# The same cases in float: those whose arguments are floats, and the float range's own ends.
F_TINY, F_MAX = float(np.float32(1.4e-45)), float(np.finfo(np.float32).max)
FLOAT_ATAN2_CASES = [c for c in ATAN2_CASES if all(v == as_float(v) for v in c[:2])] + [
    (F_TINY, 1.0, F_TINY), (F_MAX, F_MAX, math.pi / 4), (as_float(1e-30), as_float(1e30), 0.0),
    (as_float(-1e30), as_float(-1e-30), -math.pi / 2), (F_TINY, -F_MAX, math.pi), (-F_MAX, F_TINY, -math.pi / 2),
]
PRECISIONS = {"double": ("atan2", "asin", "acos", ATAN2_CASES, lambda v: v),
              "float": (*FLOAT_NAMES, FLOAT_ATAN2_CASES, as_float)}
BOTH = [(b, p) for b in BUILDS for p in PRECISIONS]


@pytest.mark.parametrize("build,precision", BOTH)
def test_atan2_special_cases(build, precision):
    atan2, _, _, cases, rounded = PRECISIONS[precision]
    y, x, expect = (np.array(v) for v in zip(*cases))
    with np.errstate(invalid="raise", divide="raise", over="raise"):  # no flag (underflow aside: NumPy ignores it)
        got = getattr(BUILDS[build], atan2)(y, x)
    # exact values (the exact value rounded to the precision) and signs of zero (assert_array_equal checks them)
    np.testing.assert_array_equal(got, rounded(expect))
    assert np.array_equal(np.signbit(got), np.signbit(expect))


@pytest.mark.parametrize("build,precision", BOTH)
def test_nan_in_nan_out_without_flags(build, precision):
    atan2, asin, acos, _, _ = (getattr(BUILDS[build], n) if isinstance(n, str) else n for n in PRECISIONS[precision])
    with np.errstate(invalid="raise", divide="raise", over="raise"):
        assert np.isnan(atan2(np.array([NAN, 1.0, NAN, INF, NAN]), np.array([1.0, NAN, NAN, NAN, INF]))).all()
        assert np.isnan(asin(np.array([NAN, -NAN]))).all() and np.isnan(acos(np.array([NAN]))).all()


@pytest.mark.parametrize("build,precision", BOTH)
def test_asin_acos_ends_and_outside(build, precision):
    _, asin, acos, _, rounded = (getattr(BUILDS[build], n) if isinstance(n, str) else n for n in PRECISIONS[precision])
    x = np.array([0.0, -0.0, 1.0, -1.0, 0.5, -0.5])
    np.testing.assert_array_equal(asin(x)[:4], rounded([0.0, -0.0, math.pi / 2, -math.pi / 2]))
    assert np.signbit(asin(x)[1])
    np.testing.assert_array_equal(acos(x)[2:4], rounded([0.0, math.pi]))
    np.testing.assert_allclose(acos(x[:2]), math.pi / 2, rtol=0, atol=1e-15 if precision == "double" else 1e-7)
    # past +-1 (and the infinities): NaN with the invalid flag, as libm's asin and acos
    out = np.array([1.0 + (2**-52 if precision == "double" else 2**-23), -2.0, 1e300, INF, -INF])
    with np.errstate(invalid="ignore", over="ignore"):  # (1e300 overflows to inf as it is rounded to float)
        assert np.isnan(asin(out)).all() and np.isnan(acos(out)).all()
    for f in (asin, acos):
        with np.errstate(invalid="raise", over="raise"), pytest.raises(FloatingPointError, match="invalid"):
            f(out[:1])


@pytest.mark.parametrize("build,precision", BOTH)
def test_no_flag_inside_the_domains(build, precision):
    """No invalid, divide or overflow flag for any argument in the functions' domains (NumPy would warn)."""
    atan2, asin, acos, _, _ = (getattr(BUILDS[build], n) if isinstance(n, str) else n for n in PRECISIONS[precision])
    y, x = atan2_samples(precision)
    u = unit_samples(precision)
    with np.errstate(invalid="raise", divide="raise", over="raise"):
        atan2(y, x), asin(u), acos(u)


def test_kernels_call_no_libm_inverse_trig():
    """Every angle kernel uses the runtime's functions: the generated C calls no libm atan2, asin, acos."""
    import re

    from derive.emit import GENERATED

    text = re.sub(r"/\*.*?\*/", "", (GENERATED / "frontwheel_kernels.c").read_text(), flags=re.S)  # code only
    assert "fw_atan2(" in text and "fw_asin(" in text
    assert "fw_algebra_atan2(" in text and "fw_algebra_asin(" in text  # the algebra's (float in the fast build)
    assert not re.findall(r"(?<![\w])(atan2|asin|acos|atan)\(", text)


def test_the_fast_builds_algebra_calls_the_float_functions():
    """Preprocessed as each build compiles it, the kernels' code calls fw_atan2f and fw_asinf in the fast build
    (the algebra of a kernel with angles, FW_ALGEBRA_T, on both paths) and never in the strict one."""
    import re
    import subprocess
    import sysconfig

    from derive.emit import GENERATED

    cc = (sysconfig.get_config_var("CC") or "cc").split()[0]

    def calls(*flags):
        text = subprocess.run([cc, "-E", "-P", *flags, "-I", str(GENERATED), str(GENERATED / "frontwheel_kernels.c")],
                              capture_output=True, text=True, check=True).stdout
        # the kernels' definitions, after the runtime's (a definition, not the header's prototype)
        body = text[re.search(r"void fw_kingpin_theta_K\([^;{]*\)\s*\{", text).start():]
        return {f: len(re.findall(rf"\b{f}\(", body)) for f in ("fw_atan2f", "fw_asinf", "fw_atan2", "fw_asin")}

    fast, strict = calls("-DFW_FAST"), calls()
    assert strict["fw_atan2f"] == 0 and strict["fw_asinf"] == 0 and strict["fw_atan2"] > 0, strict
    # each of the strict build's calls is a float one in the fast build (every kernel with an inverse function
    # has angles, and none is a Newton solver's step or check; those, and kernels without angles, compute in double)
    assert (fast["fw_atan2f"], fast["fw_asinf"], fast["fw_atan2"], fast["fw_asin"]) == (
        strict["fw_atan2"], strict["fw_asin"], 0, 0), (fast, strict)


def test_the_fast_builds_float_algebra_never_turns_double():
    """A double constant or sqrt in a float expression makes it double, and with it everything it feeds: the
    algebra prints its constants as FW_L(...) and its roots as fw_algebra_sqrt (the same double values and calls in
    the strict build).  -Wdouble-promotion (gcc's and clang's) finds any float the fast build's kernels promote
    to double."""
    import subprocess
    import sysconfig

    from derive.emit import GENERATED

    cc = (sysconfig.get_config_var("CC") or "cc").split()[0]
    run = subprocess.run([cc, "-fsyntax-only", "-std=c99", "-DFW_FAST", "-Wdouble-promotion", "-I", str(GENERATED),
                          str(GENERATED / "frontwheel_kernels.c")], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    promoted = [line for line in run.stderr.splitlines() if "Wdouble-promotion" in line]
    assert not promoted, f"{len(promoted)} promotions, the first: {promoted[0]}"
