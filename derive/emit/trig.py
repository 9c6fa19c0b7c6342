"""Constants of the vectorisable sin/cos in the generated C, derived here (not copied).

sin x = x + x^3 P(x^2) and cos x = 1 - x^2/2 + x^4 Q(x^2) on |x| <= π/4, with
P, Q near-minimax (Chebyshev) fits computed by mpmath at 40 digits; the
argument is reduced by x - k π/2 with π/2 split in three parts (Cody & Waite)
so that k * part is exact for |k| < 2^20.  The strict build uses degree 5 in
x^2 (fit error below 2e-17 relative).  The opt-in fast build evaluates, for
|x| <= NO_REDUCTION_LIMIT, a degree-2 fit in single precision (fit error
about 1.4e-8, below float rounding); larger angles take the strict path.
"""
from __future__ import annotations

import struct
from functools import lru_cache

import mpmath

STRICT_DEGREE = 5
FAST_DEGREE = 2  # single precision, small-angle path of the fast build
NO_REDUCTION_LIMIT = 0.78  # |x| <= this: k = 0, the reduction is the identity
REDUCTION_LIMIT = 1.0e5  # beyond: the libm sin/cos in a scalar fix-up pass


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
    s, c, err = coefficients(STRICT_DEGREE)
    fs, fc, ferr = coefficients(FAST_DEGREE)
    fs, fc = [_single(x) for x in fs], [_single(x) for x in fc]
    p1, p2, p3, two_over_pi = pio2_parts()
    return {
        "sin_coef": [x.hex() for x in s], "cos_coef": [x.hex() for x in c],
        "fast_sin_coef": [x.hex() for x in fs], "fast_cos_coef": [x.hex() for x in fc],
        "fit_error": err, "fast_fit_error": ferr, "fast_degree": FAST_DEGREE,
        "no_reduction_bits": hex(struct.unpack("<Q", struct.pack("<d", NO_REDUCTION_LIMIT))[0]),
        "pio2": [p1.hex(), p2.hex(), p3.hex()], "two_over_pi": two_over_pi.hex(),
        "no_reduction_limit": NO_REDUCTION_LIMIT, "reduction_limit": REDUCTION_LIMIT,
    }
