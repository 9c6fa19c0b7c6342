/*
 * The fixed C runtime of the kernels (frontwheel_kernels.c includes it once, before the kernels): sin/cos
 * polynomials and their Cody-Waite reduction, the branch-free inverse trigonometric functions (in
 * frontwheel_inverse.h, once for double and float), the NaN and bit-pattern helpers, target clones and
 * streaming stores.  Nothing here depends on a kernel; the numbers (polynomial coefficients, pi/2 parts,
 * limits) are in frontwheel_trig.h, which derive/emit/trig.py derives.  Standalone C99; `make derive` copies
 * this file into generated/, and tests/test_c_runtime.py compiles and tests it on its own.
 *
 * Layout: each kernel works through its samples in blocks of FW_BLOCK.
 * Pass 1 computes sin and cos of every angle input for the block with a
 * branch-free polynomial (FW_SINCOS, vectorisable); pass 2 is the algebra
 * of the equation after common-subexpression elimination.  Keeping the trig
 * in its own pass lets the compiler vectorise both passes.
 *
 * Default build: strict IEEE-754 arithmetic (compile with -ffp-contract=off,
 * no -ffast-math); sin/cos within about 1 ulp on |x| <= 1e5 and libm's
 * beyond.  -DFW_FAST (with -ffp-contract=fast, as setup.py builds it) is the opt-in fast
 * build: the algebra of a kernel with angles in single precision, and their sin/cos too where all angles
 * of a block are small (error budget in the tests).
 */
#ifndef FRONTWHEEL_RUNTIME_H
#define FRONTWHEEL_RUNTIME_H

#include <fenv.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "frontwheel_trig.h"

#define FW_BLOCK 256
#define FW_STREAM_BYTES (1u << 19) /* results this large (per call) bypass the cache */

/* Names pasted from parts (a type's suffix: fw_atan2 and fw_atan2f, sqrt and sqrtf), the parts expanded first. */
#define FW_CAT(a, b) a##b
#define FW_XCAT(a, b) FW_CAT(a, b)
#define FW_CAT3(a, b, c) a##b##c
#define FW_XCAT3(a, b, c) FW_CAT3(a, b, c)
/* The unsigned and signed integer types of a type's bit patterns (FW_UINT(64): uint64_t). */
#define FW_UINT(bits) FW_XCAT3(uint, bits, _t)
#define FW_INT(bits) FW_XCAT3(int, bits, _t)

#define FW_SIN_POLY(z, z2) ((FW_SIN[0] + (z) * FW_SIN[1]) + (z2) * (FW_SIN[2] + (z) * FW_SIN[3]) + (z2) * (z2) * (FW_SIN[4] + (z) * FW_SIN[5]))
#define FW_COS_POLY(z, z2) ((FW_COS[0] + (z) * FW_COS[1]) + (z2) * (FW_COS[2] + (z) * FW_COS[3]) + (z2) * (z2) * (FW_COS[4] + (z) * FW_COS[5]))

/* The strict build's inline sin and cos of |x| <= FW_NO_REDUCTION (no reduction needed, k = 0): the double
 * polynomials above, bit for bit what fw_sincos_block gives.  Both builds use it: a Newton solver's step and
 * check kernels compute as the strict build does in the fast build too (their residuals must reach the solver's
 * tolerance, 1e-12 m, far below float's). */
#define FW_SINCOS_DOUBLE(x, s, c) do { \
        const double r_ = (x), z_ = r_ * r_, w_ = z_ * z_; \
        (s) = r_ + (r_ * z_) * FW_SIN_POLY(z_, w_); \
        (c) = (1.0 - 0.5 * z_) + w_ * FW_COS_POLY(z_, w_); \
    } while (0)

/* The inline sin and cos of the kernels' algebra.  FW_SINCOS_SMALL, of |x| <= FW_NO_REDUCTION: strict,
 * FW_SINCOS_DOUBLE; fast, single precision (and the algebra of that path too), the degree of FW_SINF and FW_COSF
 * (frontwheel_trig.h), within the build's error budget.  FW_SINCOS_WIDE, of |x| <= FW_WIDE: the inline path of the
 * kernels whose angles are routinely larger (the pre-pass kernels, such as the kingpin's (11) and the wheel's (40)).
 * In the fast build it takes one step of reduction first (k in -1, 0, 1: FW_WIDE < 3 pi/4; x - k pi/2 exact in its
 * first part, Sterbenz), so that their blocks stay inline; in the strict build it is FW_SINCOS_SMALL. */
#ifdef FW_FAST
#define FW_SINCOS_POLYF(r, s, c) do { \
        const float z_ = (r) * (r), w_ = z_ * z_; \
        (s) = ((r) + ((r) * z_) * (FW_SINF_0 + z_ * FW_SINF_1 + w_ * FW_SINF_2)); \
        (c) = ((1.0f - 0.5f * z_) + w_ * (FW_COSF_0 + z_ * FW_COSF_1 + w_ * FW_COSF_2)); \
    } while (0)
#define FW_SINCOS_SMALL(x, s, c) do { \
        const float x_ = (float)(x); \
        FW_SINCOS_POLYF(x_, s, c); \
    } while (0)
#define FW_SINCOS_WIDE(x, s, c) do { \
        const float x_ = (float)(x); \
        const float k_ = (x_ * FW_TWO_OVER_PIF + 0x1.8p23f) - 0x1.8p23f; /* nearest k (the float rounding trick) */ \
        const float r_ = (x_ - k_ * FW_F_PIO2_HI) - k_ * FW_F_PIO2_LO; \
        float ps_, pc_; \
        FW_SINCOS_POLYF(r_, ps_, pc_); \
        (s) = (k_ == 0.0f) ? ps_ : k_ * pc_; /* sin(r + k pi/2): cos r for k = 1, -cos r for k = -1 */ \
        (c) = (k_ == 0.0f) ? pc_ : -k_ * ps_; \
    } while (0)
#define FW_WIDE FW_FAST_NO_REDUCTION
#define FW_WIDE_BITS FW_FAST_NO_REDUCTION_BITS
#else
#define FW_SINCOS_SMALL FW_SINCOS_DOUBLE
#define FW_SINCOS_WIDE FW_SINCOS_DOUBLE
#define FW_WIDE FW_NO_REDUCTION
#define FW_WIDE_BITS FW_NO_REDUCTION_BITS
#endif

#define FW_ROUND_SHIFT 0x1.8p52

#if defined(__GNUC__)
#define FW_INLINE static inline __attribute__((always_inline))
#define FW_UNUSED __attribute__((unused)) /* a file of kernels without trig does not call the block functions */
#define FW_NOINLINE __attribute__((noinline)) /* a kernel's body: once, not in each of its two entry points */
#else
#define FW_INLINE static inline
#define FW_UNUSED
#define FW_NOINLINE
#endif

/* Run-time dispatch to an AVX2 build of each kernel where the compiler and loader support it.
 * The clones compute bit-identical results in the strict build (no FMA contraction). */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__GLIBC__) && !defined(FW_NO_CLONES)
#if defined(FW_FAST) && __GNUC__ >= 11
#define FW_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#elif !defined(FW_FAST) && __GNUC__ >= 6
#define FW_CLONES __attribute__((target_clones("avx2", "default")))
#endif
#endif
#ifndef FW_CLONES
#define FW_CLONES
#endif

/* The bit patterns of IEEE-754 doubles (FW_D_) and floats (FW_F_): the sign bit, infinity, the quiet NaN. */
#define FW_D_SIGN 0x8000000000000000u
#define FW_D_INF_BITS 0x7ff0000000000000u
#define FW_D_QNAN 0x7ff8000000000000u
#define FW_F_SIGN 0x80000000u
#define FW_F_INF_BITS 0x7f800000u
#define FW_F_QNAN 0x7fc00000u

/* atan2, atan, asin, acos (full, lean and outside forms) and the bit helpers they use, for double (fw_atan2,
 * fw_asin_lean, fw_select, fw_to_bits, ...) and for float (the same names with an f after the function's:
 * fw_atan2f, fw_asinf_lean, fw_selectf, fw_to_bitsf): one definition, frontwheel_inverse.h, included once per
 * type.  FW_T the type, FW_B its width in bits, FW_SFX the suffix of its names, FW_P the prefix of its numbers in
 * frontwheel_trig.h and above. */
#define FW_T double
#define FW_B 64
#define FW_SFX
#define FW_P FW_D_
#include "frontwheel_inverse.h"
#define FW_T float
#define FW_B 32
#define FW_SFX f
#define FW_P FW_F_
#include "frontwheel_inverse.h"

/* The algebra of a kernel with angles, and a block's results before they are interleaved into out, are in
 * FW_ALGEBRA_T: float in the fast build (its algebra in single precision, on the inline path and on the block
 * path alike, half the traffic; within its error budget; not a Newton solver's step and check, whose algebra is
 * double), double in the strict one.  The algebra calls its inverse functions and square root as fw_algebra_atan2
 * and the others: the float functions in the fast build, the double ones in the strict build. */
#ifdef FW_FAST
#define FW_ALGEBRA_T float
#define FW_ALGEBRA_B 32
#define FW_ALGEBRA_SFX f
#define FW_ALGEBRA_P FW_F_
#else
#define FW_ALGEBRA_T double
#define FW_ALGEBRA_B 64
#define FW_ALGEBRA_SFX
#define FW_ALGEBRA_P FW_D_
#endif
/* A constant of that algebra, in its type: a double constant would make the float expression around it double. */
#define FW_L(x) ((FW_ALGEBRA_T)(x))
/* fw_algebra_<name><form>: fw_<name><the algebra's suffix><form>, e.g. fw_asinf_lean in the fast build. */
#define FW_ALGEBRA(name, form) FW_XCAT3(fw_##name, FW_ALGEBRA_SFX, form)
#define fw_algebra_sqrt FW_XCAT(sqrt, FW_ALGEBRA_SFX)
#define fw_algebra_atan2 FW_ALGEBRA(atan2, )
#define fw_algebra_atan2_lean FW_ALGEBRA(atan2, _lean)
#define fw_algebra_atan2_outside FW_ALGEBRA(atan2, _outside)
#define fw_algebra_atan FW_ALGEBRA(atan, )
#define fw_algebra_atan_lean FW_ALGEBRA(atan, _lean)
#define fw_algebra_atan_outside FW_ALGEBRA(atan, _outside)
#define fw_algebra_asin FW_ALGEBRA(asin, )
#define fw_algebra_asin_lean FW_ALGEBRA(asin, _lean)
#define fw_algebra_asin_outside FW_ALGEBRA(asin, _outside)
#define fw_algebra_acos FW_ALGEBRA(acos, )
#define fw_algebra_acos_lean FW_ALGEBRA(acos, _lean)
#define fw_algebra_acos_outside FW_ALGEBRA(acos, _outside)
typedef FW_UINT(FW_ALGEBRA_B) fw_algebra_bits_t; /* what fw_algebra_<name>_outside returns */

/* A block's results wait in fw_out_t, their bit patterns are fw_bits_t.  A bad side sign ors quiet-NaN bits
 * into a result. */
typedef FW_ALGEBRA_T fw_out_t;
typedef fw_algebra_bits_t fw_bits_t;
#define FW_OUT_QNAN FW_XCAT(FW_ALGEBRA_P, QNAN)
FW_INLINE fw_out_t fw_or_nan(fw_out_t x, fw_bits_t bad)
{
    return FW_ALGEBRA(from_bits, )(FW_ALGEBRA(to_bits, )(x) | bad);
}
/* Two of a block's results as a pair of doubles. */
#ifdef FW_FAST
#define FW_LOAD_PAIR(p) _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64((const __m128i *)(p))))
#else
#define FW_LOAD_PAIR(p) _mm_loadu_pd(p)
#endif

/* 1 unless u is exactly +1 or -1 (compared by bit pattern: |u| has the bits of 1.0). */
FW_INLINE int fw_not_unit(double u) { return (fw_to_bits(u) & ~FW_D_SIGN) != 0x3ff0000000000000u; }

/* u where it is +1 or -1, else a quiet NaN: the algebra then computes NaN for a bad side sign without
 * dividing by a zero u (no flag: NumPy would warn), and the outputs are NaN as the kernels promise. */
FW_INLINE double fw_unit_or_nan(double u)
{
    return fw_select((uint64_t)0 - (uint64_t)fw_not_unit(u), fw_from_bits(FW_D_QNAN), u);
}

/* 1 if |x| > limit or x is NaN, else 0, from the bit patterns: no floating-point comparison,
 * so a NaN input raises no invalid-operation flag (NumPy would turn that into a warning). */
FW_INLINE uint64_t fw_beyond(double x, uint64_t limit_bits)
{
    return (limit_bits - (fw_to_bits(x) & ~FW_D_SIGN)) >> 63;
}

/* x where |x| <= the limit, else 0 (bit mask, no branch): the reduction's polynomial then never
 * sees a huge argument whose square would raise a spurious overflow; such samples get libm's
 * sin/cos afterwards. */
FW_INLINE double fw_within(double x, uint64_t limit_bits)
{
    const uint64_t keep = fw_beyond(x, limit_bits) - 1u; /* all ones if |x| <= limit */
    return fw_from_bits(fw_to_bits(x) & keep);
}

/* fw_beyond as a mask (all ones, or zero), one comparison: what a kernel ors over its block to choose its path. */
FW_INLINE uint64_t fw_beyond_mask(double x, uint64_t limit_bits) { return fw_above(fw_to_bits(x) & ~FW_D_SIGN, limit_bits); }

/* 1 if the m rows of w values at x all have the first row's bit patterns (an input the ufunc glue broadcast,
 * such as a geometry constant), else 0.  The last row is compared first: a varying input differs there, and
 * costs no more. */
FW_INLINE int fw_rows_alike(size_t m, size_t w, const double *restrict x)
{
    if (m < 2)
        return 1;
    for (size_t c = 0; c < w; ++c)
        if (fw_to_bits(x[w * (m - 1) + c]) != fw_to_bits(x[c]))
            return 0;
    uint64_t diff = 0;
    for (size_t j = 1; j < m; ++j)
        for (size_t c = 0; c < w; ++c)
            diff |= fw_to_bits(x[w * j + c]) ^ fw_to_bits(x[c]);
    return diff == 0;
}

/* How many of the m values the block functions below compute: 1 if all are alike (their sin and cos are
 * computed once and copied, the same values bit for bit), else m. */
FW_INLINE size_t fw_distinct(size_t m, const double *restrict x)
{
    return fw_rows_alike(m, 1, x) ? 1 : m;
}

/* The most steps a Newton solver takes, whatever its iterations argument (a larger or infinite limit would
 * leave a sample that never converges iterating for ever). */
#define FW_NEWTON_MAX_ITERATIONS 10000.0

/* 1 if the m rows of w values at x are alike, and then g holds that row m times; else 0 (g untouched).  The
 * Newton solvers gather such an input once per block instead of once per call of their kernels. */
FW_INLINE int fw_same_rows(size_t m, size_t w, const double *restrict x, double *restrict g)
{
    if (!fw_rows_alike(m, w, x))
        return 0;
    for (size_t j = 0; j < m; ++j)
        for (size_t c = 0; c < w; ++c)
            g[w * j + c] = x[c];
    return 1;
}

/* s[j], c[j] = s[0], c[0] for j < m, where only the first was computed (k = 1). */
FW_INLINE void fw_copy_first(size_t k, size_t m, double *restrict s, double *restrict c)
{
    if (k == 1)
        for (size_t j = 1; j < m; ++j) {
            s[j] = s[0];
            c[j] = c[0];
        }
}

/* sin and cos of m values of any size: Cody-Waite reduction by pi/2, the polynomials above, and
 * libm for |x| > FW_REDUCTION_LIMIT.  NaN gives NaN, +-Inf gives NaN.  This and fw_sincos_small_block are
 * functions of their own, cloned for AVX2 like the kernels (not inlined into each kernel: a call per block of
 * FW_BLOCK values costs nothing, and hundreds of inlined copies cost the build a minute). */
static FW_UNUSED FW_CLONES void fw_sincos_block(size_t m_all, const double *restrict x, double *restrict s, double *restrict c)
{
    const uint64_t reduction = fw_to_bits(FW_REDUCTION_LIMIT);
    const size_t m = fw_distinct(m_all, x);
    for (size_t j = 0; j < m; ++j) {
        const double xj = fw_within(x[j], reduction);
        const double t = xj * FW_TWO_OVER_PI + FW_ROUND_SHIFT;
        const double k = t - FW_ROUND_SHIFT;
        const uint64_t q = fw_to_bits(t);
        const double r = ((xj - k * FW_PIO2_1) - k * FW_PIO2_2) - k * FW_PIO2_3;
        const double z = r * r, z2 = z * z;
        const double ps = r + (r * z) * FW_SIN_POLY(z, z2);
        const double pc = (1.0 - 0.5 * z) + z2 * FW_COS_POLY(z, z2);
        const uint64_t swap = (uint64_t)0 - (q & 1u);
        const uint64_t bs = fw_to_bits(ps), bc = fw_to_bits(pc);
        s[j] = fw_from_bits(((bs & ~swap) | (bc & swap)) ^ ((q & 2u) << 62));
        c[j] = fw_from_bits(((bc & ~swap) | (bs & swap)) ^ (((q + 1u) & 2u) << 62));
    }
    uint64_t any = 0; /* (a vectorised pass: most blocks have no such sample) */
    for (size_t j = 0; j < m; ++j)
        any |= fw_beyond(x[j], reduction);
    if (any)
        for (size_t j = 0; j < m; ++j)
            if (fw_beyond(x[j], reduction)) {
                s[j] = sin(x[j]);
                c[j] = cos(x[j]);
            }
    fw_copy_first(m, m_all, s, c);
}

/* sin and cos of m values within |x| <= FW_NO_REDUCTION, in double in both builds: the polynomials of
 * fw_sincos_block without the reduction (k = 0), bit for bit its results, at a third of its cost.  A block
 * that needs the reduction for some angles takes this for the others (fw_sincos_wide_block below in the fast
 * build's wide kernels: the pre-pass kernels but a solver's step and check, whose inline range is FW_WIDE). */
static FW_UNUSED FW_CLONES void fw_sincos_small_block(size_t m_all, const double *restrict x, double *restrict s, double *restrict c)
{
    const size_t m = fw_distinct(m_all, x);
    for (size_t j = 0; j < m; ++j)
        FW_SINCOS_DOUBLE(x[j], s[j], c[j]);
    fw_copy_first(m, m_all, s, c);
}

/* The block path's sin and cos of an angle of a fast pre-pass kernel with no sample beyond FW_WIDE: its inline
 * path's FW_SINCOS_WIDE, in float (as that kernel's algebra is).  The strict build's inline range is FW_NO_REDUCTION
 * for every kernel: fw_sincos_small_block. */
#ifdef FW_FAST
static FW_UNUSED FW_CLONES void fw_sincos_wide_block(size_t m_all, const double *restrict x, double *restrict s, double *restrict c)
{
    const size_t m = fw_distinct(m_all, x);
    for (size_t j = 0; j < m; ++j) {
        float fs, fc;
        FW_SINCOS_WIDE(x[j], fs, fc);
        s[j] = fs;
        c[j] = fc;
    }
    fw_copy_first(m, m_all, s, c);
}
#else
#define fw_sincos_wide_block fw_sincos_small_block
#endif

/* Large results go out with non-temporal stores (where SSE2 has them): the output is not read
 * again soon, and streaming saves the read-for-ownership of every cache line. */
#if defined(__SSE2__)
#define FW_PUT(stream, p, v) ((stream) ? _mm_stream_pd((p), (v)) : _mm_storeu_pd((p), (v)))
#endif

FW_INLINE int fw_streaming(const double *out, size_t n, size_t nout)
{
    return n * nout * sizeof(double) >= FW_STREAM_BYTES && ((uintptr_t)out & 15u) == 0;
}

FW_INLINE void fw_store_fence(int stream)
{
#if defined(__SSE2__)
    if (stream)
        _mm_sfence();
#else
    (void)stream;
#endif
}

#endif /* FRONTWHEEL_RUNTIME_H */
