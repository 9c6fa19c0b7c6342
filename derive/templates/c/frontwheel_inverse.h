/*
 * atan2, atan, asin and acos without branches, and the bit helpers they use, for one floating type: written
 * once, included by frontwheel_runtime.h once for double and once for float with
 *   FW_T    the type (double, float),
 *   FW_B    its width in bits (64, 32): its bit patterns are FW_UINT(FW_B), uint64_t and uint32_t,
 *   FW_SFX  the suffix of its names (none, f): fw_atan2 and fw_atan2f, fw_asin_lean and fw_asinf_lean,
 *   FW_P    the prefix of its numbers (FW_D_, FW_F_): FW_D_ATAN and FW_F_ATAN in frontwheel_trig.h,
 * which this file undefines at its end.  It has no include guard on purpose.
 *
 * A loop that calls these functions vectorises.  Every operation is computed for every sample and the results
 * selected by bit masks, so no sample raises a flag another would not: NaN in gives NaN out with no flag, asin and
 * acos past +-1 raise invalid as libm's do.  Double, strict build: within 2 ulp over the whole double range
 * (tests/test_inverse_trig.py); fast build: shorter polynomials (fit errors in frontwheel_trig.h; asin and acos
 * above |x| = 1/2 double it).  Float (the fast build's algebra; the strict build has them too): eight lanes to an
 * AVX2 vector where the double ones have four, the fast coefficients rounded to float, and in atan2 a plain sum
 * where the double one keeps its rounding error: within 2 float ulps over the whole float range
 * (tests/test_inverse_trig.py).
 *
 * Each function also has a lean form (fw_atan2_lean and the others): the same operations on the samples that
 * fw_<name>_outside leaves at 0, and so the same bits, without the parts only the others need.  Each loop of them
 * over a block (a staged kernel's second pass, fw_<name>_n) first ors fw_<name>_outside over the block and takes
 * the full form for every sample if any is outside: a sample's result never depends on which of the two its block
 * took.  The flags are the same too, with one exception: asin of +-0 is exact in the lean form, where the full one
 * raises inexact from the part it discards (NumPy ignores inexact).
 */
#if !defined(FW_T) || !defined(FW_B) || !defined(FW_P)
#error "frontwheel_inverse.h: define FW_T, FW_B, FW_SFX and FW_P first (frontwheel_runtime.h includes it)"
#endif

/* This type's names: FW_FN(select) is fw_select or fw_selectf; FW_FORM(asin, lean) fw_asin_lean or fw_asinf_lean. */
#define FW_FN(name) FW_XCAT(fw_##name, FW_SFX)
#define FW_FORM(name, form) FW_XCAT3(fw_##name, FW_SFX, _##form)
#define FW_U FW_UINT(FW_B)
#define FW_C(name) FW_XCAT(FW_P, name)  /* a number of this type: FW_C(ATAN) is FW_D_ATAN or FW_F_ATAN */
#define FW_K(x) FW_XCAT(x, FW_SFX)      /* a literal of this type: FW_K(2.0) is 2.0 or 2.0f */
#define FW_MATH(f) FW_XCAT(f, FW_SFX)   /* a C99 math function of this type: fabs or fabsf */
#define FW_N(c) ((int)(sizeof c / sizeof c[0]))
#define FW_BITS(x) FW_FN(to_bits)(x)
#define FW_REAL(b) FW_FN(from_bits)(b)

FW_INLINE FW_T FW_FN(from_bits)(FW_U b) { FW_T d; memcpy(&d, &b, sizeof d); return d; }
FW_INLINE FW_U FW_FN(to_bits)(FW_T d) { FW_U b; memcpy(&b, &d, sizeof b); return b; }

/* a where mask is all ones, b where it is zero: a select on bit patterns (both already computed). */
FW_INLINE FW_T FW_FN(select)(FW_U mask, FW_T a, FW_T b)
{
    return FW_REAL((FW_BITS(a) & mask) | (FW_BITS(b) & ~mask));
}

/* All ones if the bit pattern of a is above that of b, else zero, for the bit patterns of non-negative numbers
 * and of NaNs with the sign bit clear (below 2^(FW_B - 1): the order of their values, NaN above infinity): an
 * integer comparison, so a NaN raises no flag, and a signed one, which AVX2 has (an unsigned one costs two more
 * operations).  A NaN with its sign bit set compares below everything; where one can reach here (asin's w
 * past |x| = 1) the result is NaN whichever way the comparison goes. */
FW_INLINE FW_U FW_FN(above)(FW_U a, FW_U b) { return (FW_U)0 - (FW_U)((FW_INT(FW_B))a > (FW_INT(FW_B))b); }

/* r^3 times the tail polynomial c of atan or asin at s = r^2 (n <= 16 coefficients, n a constant: the
 * loops unroll).  Estrin's scheme: the pairs c_k + c_(k+1) s, then pairs of those by s^2, s^4 and s^8, a
 * chain of four multiply-adds where Horner's is n - 1; a loop over samples is then bound by the operations'
 * throughput, not their latency (measured: atan2 and asin a quarter faster).  The tail is at most 1/12 of
 * the result, so the order of its additions moves it by less than its own rounding (tests/test_inverse_trig.py).
 * s^8 underflows (FE_UNDERFLOW, which NumPy ignores by default) for |r| below about 1e-19 in double, as r^3 does
 * below 1e-103; the result is r then, to the bit.  (In float: s^4 below about 2e-5, r^3 below about 2e-13.) */
FW_INLINE FW_T FW_FN(tail)(const FW_T *c, int n, FW_T r)
{
    const FW_T s = r * r, s2 = s * s, s4 = s2 * s2, s8 = s4 * s4;
    FW_T p[8], q[4], w[2];
    int np = 0, nq = 0, nw = 0;
    for (int k = 0; k < n; k += 2)
        p[np++] = (k + 1 < n) ? c[k] + s * c[k + 1] : c[k];
    for (int k = 0; k < np; k += 2)
        q[nq++] = (k + 1 < np) ? p[k] + s2 * p[k + 1] : p[k];
    for (int k = 0; k < nq; k += 2)
        w[nw++] = (k + 1 < nq) ? q[k] + s4 * q[k + 1] : q[k];
    return (r * s) * ((nw > 1) ? w[0] + s8 * w[1] : w[0]);
}
#define FW_TAIL(c, r) FW_FN(tail)(c, FW_N(c), r)

/* atan2 from the ordered magnitudes num <= den (and the same scaled by 1/4 near overflow, ns and ds), swap (|y| > |x|)
 * and the signs of x and y: the part of fw_atan2 that every sample takes. */
FW_INLINE FW_T FW_FORM(atan2, octant)(FW_T num, FW_T den, FW_T ns, FW_T ds, FW_U swap, FW_T y, FW_T x)
{
    /* a = num/den; above the split (num > den/2): pi/4 + atan((num - den) / (num + den)), scaled by 1/4 near
     * overflow (exact).  The quotient's parts are chosen first: one division either way. */
    /* num > den/2 compared as 2 num > den: doubling is exact (den/2 is not for an odd multiple of the
     * smallest subnormal), and 2 ns cannot overflow (after the scaling ns is at most a quarter of the largest number) */
    const FW_U big = FW_FN(above)(FW_BITS(ns + ns), FW_BITS(ds));
    const FW_T r = FW_FN(select)(big, ns - ds, num) / FW_FN(select)(big, ns + ds, den);
    const FW_T tail = FW_TAIL(FW_C(ATAN), r);
    /* the octant: k pi/4 + (+-atan r), k in 0..4 */
    const FW_T base = FW_FN(select)(big, FW_K(1.0), FW_K(0.0));
    const FW_T k1 = FW_FN(select)(swap, FW_K(2.0) - base, base);
    const FW_U neg = (FW_U)0 - (FW_BITS(x) >> (FW_B - 1));
    const FW_T k2 = FW_FN(select)(neg, FW_K(4.0) - k1, k1);
    const FW_U flip = (swap ^ neg) & FW_C(SIGN); /* -p after one of the two reflections, +p after both */
    const FW_T hi = k2 * FW_C(PIO4_HI), lead = FW_REAL(FW_BITS(r) ^ flip);
#if FW_B == 64
    /* k pi/4 + (+-r) summed with its rounding error kept (Knuth's two-sum), the error added to the small
     * parts: the result is rounded once at its own scale (0.5 ulp less than rounding +-r + tail first) */
    const FW_T sum = hi + lead, back = sum - hi, err = (hi - (sum - back)) + (lead - back);
    const FW_T res = sum + (err + (FW_REAL(FW_BITS(tail) ^ flip) + k2 * FW_C(PIO4_LO)));
#else
    /* (float: a plain sum, within its budget) */
    const FW_T res = hi + (lead + (FW_REAL(FW_BITS(tail) ^ flip) + k2 * FW_C(PIO4_LO)));
#endif
    return FW_REAL(FW_BITS(res) | (FW_BITS(y) & FW_C(SIGN)));
}

FW_INLINE FW_T FW_FN(atan2)(FW_T y, FW_T x)
{
    const FW_U bx = FW_BITS(x) & ~FW_C(SIGN), by = FW_BITS(y) & ~FW_C(SIGN);
    const FW_U swap = FW_FN(above)(by, bx); /* |y| > |x| (or y NaN): the ratio |x|/|y| */
    const FW_U bn = (bx & swap) | (by & ~swap), bd = (by & swap) | (bx & ~swap);
    /* inf/inf is 1, 0/0 is 0, without dividing them */
    const FW_U dinf = (FW_U)0 - (FW_U)(bd == FW_C(INF_BITS)), dzero = (FW_U)0 - (FW_U)(bd == 0);
    const FW_T num = FW_FN(select)(dinf, (bn == FW_C(INF_BITS)) ? FW_K(1.0) : FW_K(0.0), FW_REAL(bn));
    const FW_T den = FW_FN(select)(dinf | dzero, FW_K(1.0), FW_REAL(bd));
    const FW_T sc = FW_FN(select)(FW_FN(above)(bd, FW_C(SCALE_BITS)), FW_K(0.25), FW_K(1.0));
    return FW_FORM(atan2, octant)(num, den, num * sc, den * sc, swap, y, x);
}

/* atan2: outside where the larger magnitude is 0 or above the scaling's threshold (infinities and NaNs too);
 * inside, the full form scales by 1 (exact), and its special cases do not apply. */
FW_INLINE FW_U FW_FORM(atan2, outside)(FW_T y, FW_T x)
{
    const FW_U bx = FW_BITS(x) & ~FW_C(SIGN), by = FW_BITS(y) & ~FW_C(SIGN);
    return FW_FN(above)(bx, FW_C(SCALE_BITS)) | FW_FN(above)(by, FW_C(SCALE_BITS)) | ((FW_U)0 - (FW_U)((bx | by) == 0));
}

FW_INLINE FW_T FW_FORM(atan2, lean)(FW_T y, FW_T x)
{
    const FW_U bx = FW_BITS(x) & ~FW_C(SIGN), by = FW_BITS(y) & ~FW_C(SIGN);
    const FW_U swap = FW_FN(above)(by, bx);
    const FW_T num = FW_REAL((bx & swap) | (by & ~swap)), den = FW_REAL((by & swap) | (bx & ~swap));
    return FW_FORM(atan2, octant)(num, den, num, den, swap, y, x);
}

FW_INLINE FW_T FW_FN(atan)(FW_T x) { return FW_FN(atan2)(x, FW_K(1.0)); }
FW_INLINE FW_U FW_FORM(atan, outside)(FW_T x) { return FW_FORM(atan2, outside)(x, FW_K(1.0)); }
FW_INLINE FW_T FW_FORM(atan, lean)(FW_T x) { return FW_FORM(atan2, lean)(x, FW_K(1.0)); }

/* The two parts of asin and acos: for |x| <= 1/2 the polynomial at |x|; above, at w = sqrt((1 - |x|)/2). */
FW_INLINE FW_T FW_FN(asin)(FW_T x)
{
    const FW_T ax = FW_MATH(fabs)(x);
    const FW_U big = FW_FN(above)(FW_BITS(ax), FW_C(ASIN_SPLIT_BITS));
    const FW_T w = FW_MATH(sqrt)(FW_FN(select)(big, (FW_K(1.0) - ax) * FW_K(0.5), FW_K(0.0)));
    const FW_T tw = FW_TAIL(FW_C(ASIN), w);
    const FW_U exact = FW_FN(above)(FW_BITS(w), FW_C(ASIN_EXACT_BITS)); /* pi/4 - w exact (Sterbenz) */
    const FW_T far = FW_FN(select)(exact, FW_K(2.0) * ((FW_C(ASIN_PIO4_HI) - w) + (FW_C(ASIN_PIO4_LO) - tw)),
                                   FW_C(PIO2_HI) + (FW_C(PIO2_LO) - FW_K(2.0) * (w + tw)));
    const FW_T xs = FW_FN(select)(big, FW_K(0.0), ax); /* (a huge |x| is not squared: no overflow flag) */
    const FW_T res = FW_FN(select)(big, far, xs + FW_TAIL(FW_C(ASIN), xs));
    return FW_REAL(FW_BITS(res) | (FW_BITS(x) & FW_C(SIGN)));
}

FW_INLINE FW_T FW_FN(acos)(FW_T x)
{
    const FW_T ax = FW_MATH(fabs)(x);
    const FW_U big = FW_FN(above)(FW_BITS(ax), FW_C(ASIN_SPLIT_BITS));
    const FW_U neg = (FW_U)0 - (FW_BITS(x) >> (FW_B - 1));
    const FW_T w = FW_MATH(sqrt)(FW_FN(select)(big, (FW_K(1.0) - ax) * FW_K(0.5), FW_K(0.0)));
    const FW_T pw = w + FW_TAIL(FW_C(ASIN), w);
    const FW_T xs = FW_FN(select)(big, FW_K(0.0), ax);
    const FW_T px = xs + FW_TAIL(FW_C(ASIN), xs);
    /* |x| <= 1/2: pi/2 - asin x; x > 1/2: 2 asin w; x < -1/2: pi - 2 asin w */
    const FW_T near = FW_C(PIO2_HI) + (FW_C(PIO2_LO) - FW_REAL(FW_BITS(px) ^ (neg & FW_C(SIGN))));
    const FW_T far = FW_FN(select)(neg, FW_K(2.0) * FW_C(PIO2_HI) + (FW_K(2.0) * FW_C(PIO2_LO) - FW_K(2.0) * pw), FW_K(2.0) * pw);
    return FW_FN(select)(big, far, near);
}

/* asin and acos: outside above |x| = 1/2 (NaNs too), where the full forms take the part at w; below they take the
 * polynomial at |x|, which is all the lean forms compute. */
FW_INLINE FW_U FW_FORM(asin, outside)(FW_T x) { return FW_FN(above)(FW_BITS(x) & ~FW_C(SIGN), FW_C(ASIN_SPLIT_BITS)); }
FW_INLINE FW_U FW_FORM(acos, outside)(FW_T x) { return FW_FORM(asin, outside)(x); }

FW_INLINE FW_T FW_FORM(asin, lean)(FW_T x)
{
    const FW_T ax = FW_MATH(fabs)(x);
    const FW_T res = ax + FW_TAIL(FW_C(ASIN), ax);
    return FW_REAL(FW_BITS(res) | (FW_BITS(x) & FW_C(SIGN)));
}

FW_INLINE FW_T FW_FORM(acos, lean)(FW_T x)
{
    const FW_T ax = FW_MATH(fabs)(x);
    const FW_U neg = (FW_U)0 - (FW_BITS(x) >> (FW_B - 1));
    const FW_T px = ax + FW_TAIL(FW_C(ASIN), ax);
    return FW_C(PIO2_HI) + (FW_C(PIO2_LO) - FW_REAL(FW_BITS(px) ^ (neg & FW_C(SIGN))));
}

#undef FW_FN
#undef FW_FORM
#undef FW_U
#undef FW_C
#undef FW_K
#undef FW_MATH
#undef FW_N
#undef FW_BITS
#undef FW_REAL
#undef FW_TAIL
#undef FW_T
#undef FW_B
#undef FW_SFX
#undef FW_P
