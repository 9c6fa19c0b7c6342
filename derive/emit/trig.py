"""Constants of the vectorisable sin/cos in the generated C, derived here (not copied).

sin x = x + x^3 P(x^2) and cos x = 1 - x^2/2 + x^4 Q(x^2) on |x| <= π/4, with
P, Q near-minimax (Chebyshev) fits computed by mpmath at 40 digits; the
argument is reduced by x - k π/2 with π/2 split in three parts (Cody & Waite)
so that k * part is exact for |k| < 2^20.  The strict build uses degree 5 in
x^2 (fit error below 2e-17 relative).  The opt-in fast build evaluates, for
|x| <= NO_REDUCTION_LIMIT, a degree-2 fit in single precision (fit error
about 1.4e-8, below float rounding), after one step of reduction (k in -1, 0, 1) up to
FAST_NO_REDUCTION_LIMIT in the kernels whose angles are routinely larger; a block with a larger
angle takes the strict build's reduction and sin and cos for that angle (its algebra stays float).

The inverse functions (atan2, asin, acos; atan as atan2(x, 1)) are branch-free too, so that the
loops that use them vectorise:

- atan2(y, x): a = min(|x|, |y|) / max(|x|, |y|) in [0, 1]; atan a = a + a^3 A(a^2) on
  a <= ATAN_SPLIT, and pi/4 + atan r with r = (num - den) / (num + den) in [-1/3, 0] above it
  (num - den exact there: Sterbenz); then the octant, k pi/4 + (+-atan), with pi/4 in two parts
  (k pi/4 exact in the first for k <= 4), and y's sign.
- asin x = x + x^3 S(x^2) on |x| <= 1/2; above, pi/2 - 2 asin w with w = sqrt((1 - |x|)/2) <= 1/2
  (1 - |x| exact), written 2 ((pi/4 - w) - w^3 S(w^2)) where pi/4 - w is exact (w >= pi/8) and
  pi/2 - 2 (w + w^3 S(w^2)) below; acos from the same parts.

A and S are Chebyshev fits at 40 digits on s = a^2 (or x^2) in [0, 1/4]; the strict build uses degree
ATAN_DEGREE and ASIN_DEGREE (measured, tests/test_inverse_trig.py: within 2 ulp of the 30-digit values
over the whole double range), the fast build ATAN_FAST_DEGREE and ASIN_FAST_DEGREE (fit errors about
1e-8, inside its budget).  The fast build's algebra of a kernel with angles, in single precision, has
float versions of the three (fw_atan2f, fw_asinf, fw_acosf): the same forms on floats, the fast
coefficients rounded to float, pi/4 in two float parts (k pi/4 exact in the first for k <= 4 without an
FMA too), and in atan2 a plain sum where the double one keeps its rounding error.

Each also has a lean form (fw_atan2_lean and the others), the same operations on the arguments its bit test
fw_<name>_outside passes: atan2 without its zero, infinity and near-overflow cases (outside: the larger
magnitude 0 or above the scaling's threshold, NaN too), asin and acos without their part at w (outside:
|x| > ASIN_SPLIT).  A loop over a block (a staged kernel's second pass, fw_<name>_n) takes the lean form for
every sample when no sample of the block is outside it, else the full form: the same bits either way (and
the same flags, but that asin of +-0 no longer raises inexact: exact in the lean form).

``context()`` gives these numbers to the template c/trig.h.j2 (generated/frontwheel_trig.h); the fixed C that
uses them is real C, derive/templates/c/frontwheel_runtime.h and frontwheel_inverse.h (the inverse functions
written once for double and float), copied into generated/.
"""
from __future__ import annotations

import struct
from functools import lru_cache

import mpmath

STRICT_DEGREE = 5
FAST_DEGREE = 2  # single precision, the fast build's inline path
NO_REDUCTION_LIMIT = 0.78  # |x| <= this: k = 0, the reduction is the identity
FAST_NO_REDUCTION_LIMIT = 2.35  # the fast build inline: one step of reduction, k in -1, 0, 1 (below 3 pi/4)
REDUCTION_LIMIT = 1.0e5  # beyond: the libm sin/cos in a scalar fix-up pass


ATAN_DEGREE, ASIN_DEGREE = 11, 12
ATAN_FAST_DEGREE, ASIN_FAST_DEGREE = 4, 4
ATAN_SPLIT = 0.5  # atan2's ratio above this goes through pi/4 + atan((a - 1) / (a + 1)) (the C: 2 num > den)
ASIN_SPLIT = 0.5  # |x| above this goes through asin x = pi/2 - 2 asin sqrt((1 - |x|)/2)
ASIN_EXACT = 0.3927  # w >= this (> pi/8): pi/4 - w is exact (Sterbenz) and asin uses it
# The inverse functions the runtime also exports n values at a time (fw_<name>_n; the ufuncs <name> of the
# extensions for their tests): name and arguments.
INVERSE_FUNCTIONS = (("atan2", ("y", "x")), ("asin", ("x",)), ("acos", ("x",)),
                     ("atan2f", ("y", "x")), ("asinf", ("x",)), ("acosf", ("x",)))


def _atan_tail(t):
    if t == 0:
        return mpmath.mpf(-1) / 3
    x = mpmath.sqrt(t)
    return (mpmath.atan(x) - x) / x**3


def _asin_tail(t):
    if t == 0:
        return mpmath.mpf(1) / 6
    x = mpmath.sqrt(t)
    return (mpmath.asin(x) - x) / x**3


@lru_cache(maxsize=None)
def inverse_coefficients(degree: int, function: str):
    """The tail polynomial of atan or asin (``function``), lowest power first, and its fit error at
    the end of its interval (absolute, in radians), as floats."""
    tail = {"atan": _atan_tail, "asin": _asin_tail}[function]
    with mpmath.workdps(40):
        p, err = mpmath.chebyfit(tail, [0, mpmath.mpf(1) / 4], degree + 1, error=True)
        return [float(c) for c in reversed(p)], float(err * mpmath.mpf(1) / 8)


@lru_cache(maxsize=None)
def pi_parts(multiple, bits: int):
    """pi * multiple = hi + lo, hi with ``bits`` significant bits (so that hi times a small integer is
    exact), lo the rest rounded to double."""
    with mpmath.workdps(60):
        v = mpmath.pi * mpmath.mpf(multiple)
        e = int(mpmath.floor(mpmath.log(v, 2)))
        hi = mpmath.nint(v * mpmath.mpf(2) ** (bits - 1 - e)) / mpmath.mpf(2) ** (bits - 1 - e)
        return float(hi), float(v - hi)


def _sin_tail(t):
    if t == 0:
        return mpmath.mpf(-1) / 6
    x = mpmath.sqrt(t)
    return (mpmath.sin(x) / x - 1) / t


def _cos_tail(t):
    if t == 0:
        return mpmath.mpf(1) / 24
    x = mpmath.sqrt(t)
    return (mpmath.cos(x) - 1 + t / 2) / t**2


@lru_cache(maxsize=None)
def coefficients(degree: int):
    """(sin coefficients, cos coefficients, fit errors), lowest power first, as floats."""
    with mpmath.workdps(40):
        top = (mpmath.pi / 4) ** 2
        ps, es = mpmath.chebyfit(_sin_tail, [0, top], degree + 1, error=True)
        pc, ec = mpmath.chebyfit(_cos_tail, [0, top], degree + 1, error=True)
        x = mpmath.pi / 4
        rel_s = es * x**3 / mpmath.sin(x)
        rel_c = ec * x**4 / mpmath.cos(x)
    return ([float(c) for c in reversed(ps)], [float(c) for c in reversed(pc)],
            (float(rel_s), float(rel_c)))


@lru_cache(maxsize=None)
def pio2_parts():
    """π/2 = P1 + P2 + P3 with P1, P2 of 33 bits (k*P1, k*P2 exact for |k| < 2^20)."""
    with mpmath.workdps(60):
        h = mpmath.pi / 2
        p1 = mpmath.nint(h * 2**32) / 2**32
        p2 = mpmath.nint((h - p1) * 2**65) / 2**65
        p3 = h - p1 - p2
        return float(p1), float(p2), float(p3), float(2 / mpmath.pi)


def _single(x: float) -> float:
    """x rounded to single precision (so its hex literal with an f suffix is exact)."""
    return struct.unpack("<f", struct.pack("<f", x))[0]


def context():
    """The numbers of the C runtime (the template c/trig.h.j2 writes them into frontwheel_trig.h), as exact C
    literals: hex floats, with an f suffix for float, and bit patterns with a u suffix."""
    if not FAST_NO_REDUCTION_LIMIT < 3 * mpmath.pi / 4:
        raise ValueError("the fast build's one step of reduction takes k in -1, 0, 1: its limit is below 3 pi/4")
    if ATAN_SPLIT != 0.5:
        raise ValueError("the runtime's atan2 compares 2 num > den: ATAN_SPLIT is 1/2")
    if max(ATAN_DEGREE, ASIN_DEGREE, ATAN_FAST_DEGREE, ASIN_FAST_DEGREE) + 1 > 16:
        raise ValueError("the runtime's fw_tail (Estrin's scheme in three levels) takes at most 16 coefficients")
    s, c, err = coefficients(STRICT_DEGREE)
    fs, fc, ferr = coefficients(FAST_DEGREE)
    p1, p2, p3, two_over_pi = pio2_parts()
    return {
        "sin_coef": [x.hex() for x in s], "cos_coef": [x.hex() for x in c], "degree": STRICT_DEGREE, "fit_error": err,
        "fast_sin_coef": _float_literals(fs), "fast_cos_coef": _float_literals(fc),
        "fast_fit_error": ferr, "fast_degree": FAST_DEGREE,
        "pio2": [p1.hex(), p2.hex(), p3.hex()], "two_over_pi": two_over_pi.hex(),
        "two_over_pif": _float_literals([two_over_pi])[0],
        "no_reduction_limit": NO_REDUCTION_LIMIT, "no_reduction_bits": _bits(NO_REDUCTION_LIMIT),
        "fast_no_reduction_limit": FAST_NO_REDUCTION_LIMIT, "fast_no_reduction_bits": _bits(FAST_NO_REDUCTION_LIMIT),
        "reduction_limit": REDUCTION_LIMIT,
        "inverse": (_inverse_numbers("double"), _inverse_numbers("float")),
        "inverse_fit_error": max(inverse_coefficients(ATAN_DEGREE, "atan")[1], inverse_coefficients(ASIN_DEGREE, "asin")[1]),
        "fast_inverse_fit_error": max(inverse_coefficients(ATAN_FAST_DEGREE, "atan")[1],
                                      inverse_coefficients(ASIN_FAST_DEGREE, "asin")[1]),
        "inverse_functions": INVERSE_FUNCTIONS,
    }


def _inverse_numbers(precision: str) -> dict:
    """The numbers of the inverse functions in one precision, "double" or "float", by the names the runtime's
    frontwheel_inverse.h reads (FW_D_<name>, FW_F_<name>): ``tails``, the tail polynomials (name, the strict
    build's coefficients, the fast build's or None where the two builds share them: float has only the fast ones),
    and ``numbers``, the parts of pi and the bit patterns of the thresholds (name, literal).  pi/4 in the octant
    of atan2 in parts whose first times k <= 4 is exact (without an FMA too); pi/2 and pi/4 in asin and acos in
    parts of the full precision, but in float, where asin's pi/4 is the octant's."""
    fast = {f: inverse_coefficients(d, f)[0] for f, d in (("atan", ATAN_FAST_DEGREE), ("asin", ASIN_FAST_DEGREE))}
    if precision == "double":
        strict = {f: inverse_coefficients(d, f)[0] for f, d in (("atan", ATAN_DEGREE), ("asin", ASIN_DEGREE))}
        lit, bits, octant_bits, pio2_bits, pio4_bits = _hex_literals, _bits, 50, 52, 52
        tails = [(f.upper(), lit(strict[f]), lit(fast[f])) for f in ("atan", "asin")]
        scale = 2.0 ** 1020
    else:
        lit, bits, octant_bits, pio2_bits, pio4_bits = _float_literals, _float_bits, 21, 24, 21
        tails = [(f.upper(), lit(fast[f]), None) for f in ("atan", "asin")]
        scale = 2.0 ** 124
    parts = {"PIO4": pi_parts(mpmath.mpf(1) / 4, octant_bits), "PIO2": pi_parts(mpmath.mpf(1) / 2, pio2_bits),
             "ASIN_PIO4": pi_parts(mpmath.mpf(1) / 4, pio4_bits)}
    numbers = [(f"{name}_{half}", v) for name, pair in parts.items() for half, v in zip(("HI", "LO"), lit(pair))]
    numbers += [("SCALE_BITS", bits(scale)), ("ASIN_SPLIT_BITS", bits(ASIN_SPLIT)), ("ASIN_EXACT_BITS", bits(ASIN_EXACT))]
    return {"type": precision, "prefix": "FW_D_" if precision == "double" else "FW_F_", "tails": tails,
            "numbers": numbers}


def _hex_literals(xs) -> list[str]:
    return [x.hex() for x in xs]


def _bits(x: float) -> str:
    """The bit pattern of the double x, as a C literal."""
    return hex(struct.unpack("<Q", struct.pack("<d", x))[0]) + "u"


def _float_bits(x: float) -> str:
    """The bit pattern of x rounded to float, as a C literal."""
    return hex(struct.unpack("<I", struct.pack("<f", x))[0]) + "u"


def _float_literals(xs) -> list[str]:
    """xs rounded to single precision, as exact C float literals (hex with an f suffix)."""
    return [_single(x).hex() + "f" for x in xs]
