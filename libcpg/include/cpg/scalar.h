// SPDX-License-Identifier: Apache-2.0
/// @file scalar.h
/// The scalar abstraction: every arithmetic operation of libcpg goes through
/// these inlines, so that the same sources build with `float` (default) or with
/// Q16.16 fixed point (`CPG_FIXED_POINT`). Bare `*` and `/` on scalars appear
/// only in this file.
///
/// Fixed-point behavior: cpg_scalar is an int32_t holding value * 65536
/// (range +-32768, resolution 1.5e-5). Add, sub, mul and div saturate at
/// +-CPG_SCALAR_MAX instead of wrapping (cpg_is_saturated() tells; the modules
/// count it, e.g. cpg_lwr.n_saturated); mul rounds to nearest (ties up), div to
/// nearest (ties away from zero), both exactly as the int64_t expressions. On
/// cores without a 64-bit multiply or any divide (Cortex-M0/M0+/M23) the same
/// results come from 32-bit operations. sin, cos, exp, sqrt, log and acos use
/// integer tables and series, no libm and no soft-float (src/scalar.c gives
/// the maximum errors; sin/cos/exp/log <= 1 LSB). Quantities that need another
/// range keep their own format through cpg_mul_shift/cpg_div_shift (the RLS
/// matrices P_k are Q7.24 inside lwr.c). Conversions from and to float read
/// the IEEE-754 bits (integer only).
#ifndef CPG_SCALAR_H
#define CPG_SCALAR_H

#include "cpg/base.h"

#ifndef CPG_CFFI_CDEF
#if !defined(CPG_FIXED_POINT)
#include <math.h>
#endif
#endif

#if defined(CPG_FIXED_POINT)
/// Q16.16 fixed-point scalar [value * 65536].
typedef int32_t cpg_scalar;
#else
/// Floating-point scalar.
typedef float cpg_scalar;
#endif

#ifndef CPG_CFFI_CDEF

#if defined(CPG_FIXED_POINT)

#define CPG_FRAC_BITS 16
#define CPG_ONE_RAW 65536
/// Largest value, 32768 - 1.5e-5; every saturating op clamps here [-].
#define CPG_SCALAR_MAX INT32_MAX
/// Smallest value, symmetric to CPG_SCALAR_MAX (so negation never overflows) [-].
#define CPG_SCALAR_MIN (-INT32_MAX)
/// Literal: CPG_S(0.5) is the nearest Q16.16 value (a compile-time constant).
#define CPG_S(x) ((cpg_scalar)((x)*65536.0 + ((x) >= 0 ? 0.5 : -0.5)))

/* Saturation is never silent wrapping: results beyond the range clamp to
 * CPG_SCALAR_MAX / CPG_SCALAR_MIN, and cpg_is_saturated() tells the modules,
 * which count such results in their instance structs (no global counter). */
static inline cpg_scalar cpg_sat64(int64_t v)
{
    if (v > (int64_t)CPG_SCALAR_MAX)
        return CPG_SCALAR_MAX;
    if (v < (int64_t)CPG_SCALAR_MIN)
        return CPG_SCALAR_MIN;
    return (cpg_scalar)v;
}
/// True if a sits on a saturation rail (the result of a clamped operation).
static inline bool cpg_is_saturated(cpg_scalar a)
{
    return a == CPG_SCALAR_MAX || a == CPG_SCALAR_MIN;
}
#if (defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)) && !defined(CPG_SCALAR_SPLIT_MULDIV)
/* Cores without a 32x32->64 multiply or a divide instruction (Cortex-M0/M0+/
 * M23): the exact sums, products and quotients from 32-bit operations, instead
 * of the generic 64-bit library routines (__aeabi_lmul, __aeabi_ldivmod). Same
 * results as the plain int64_t expressions (the tests' q16m0 variant defines
 * CPG_SCALAR_SPLIT_MULDIV on the host to check that). */
#define CPG_SCALAR_SPLIT_MULDIV 1
#endif
#if defined(CPG_SCALAR_SPLIT_MULDIV)
/* 32-bit sum with overflow detection (cheaper than 64-bit on Thumb-1); the
 * same result as the saturated 64-bit sum below. */
static inline cpg_scalar cpg_sat_sum32(cpg_scalar a, cpg_scalar b, uint32_t r)
{
    if ((int32_t)((((uint32_t)a ^ r) & ((uint32_t)b ^ r))) < 0)
        return a < 0 ? CPG_SCALAR_MIN : CPG_SCALAR_MAX; /* overflow: a, b same sign */
    return r == 0x80000000u ? CPG_SCALAR_MIN : (cpg_scalar)r;
}
static inline cpg_scalar cpg_add(cpg_scalar a, cpg_scalar b)
{
    return cpg_sat_sum32(a, b, (uint32_t)a + (uint32_t)b);
}
static inline cpg_scalar cpg_sub(cpg_scalar a, cpg_scalar b)
{
    /* a - b = a + (-b); -INT32_MIN is handled by the 64-bit path */
    if (b == INT32_MIN)
        return cpg_sat64((int64_t)a - (int64_t)b);
    return cpg_sat_sum32(a, -b, (uint32_t)a - (uint32_t)b);
}
#else
static inline cpg_scalar cpg_add(cpg_scalar a, cpg_scalar b)
{
    return cpg_sat64((int64_t)a + (int64_t)b);
}
static inline cpg_scalar cpg_sub(cpg_scalar a, cpg_scalar b)
{
    return cpg_sat64((int64_t)a - (int64_t)b);
}
#endif
static inline cpg_scalar cpg_neg(cpg_scalar a)
{
    /* only -INT32_MIN is out of range; in 32 bits (a 64-bit negation costs a Cortex-M0
     * a stack round trip) */
    return a == INT32_MIN ? INT32_MAX : -a;
}

/// Fixed only: the exact 64-bit product of the raw values [raw^2].
static inline int64_t cpg_mul_wide(cpg_scalar a, cpg_scalar b)
{
#if defined(CPG_SCALAR_SPLIT_MULDIV)
    /* a = ah 2^16 + al with al in [0, 65535]; every partial product fits 32 bits */
    const int32_t ah = a >> 16, bh = b >> 16;
    const int32_t al = (int32_t)((uint32_t)a & 0xFFFFu), bl = (int32_t)((uint32_t)b & 0xFFFFu);
    const int64_t mid = (int64_t)(ah * bl) + (int64_t)(bh * al);
    return (int64_t)(ah * bh) * 4294967296 + mid * 65536 + (int64_t)((uint32_t)al * (uint32_t)bl);
#else
    return (int64_t)a * (int64_t)b;
#endif
}
/// Fixed only: a * b / 2^shift, rounded to nearest (ties up), saturated. Lets a
/// module keep a quantity in another Q format (shift = 16 is cpg_mul). shift in [1, 31].
static inline cpg_scalar cpg_mul_shift(cpg_scalar a, cpg_scalar b, int shift)
{
#if defined(CPG_SCALAR_SPLIT_MULDIV)
    if (shift >= 16)
    {
        /* On magnitudes in 32 bits (as cpg_mul): |a b| = hh 2^32 + (m1 + m2) 2^16
         * + lo; the rounding constant 2^(s-1) (minus one for a negative product)
         * reproduces floor((a b + 2^(s-1)) / 2^s). Falls through to the 64-bit
         * path when the upper part does not fit 32 bits. */
        const bool neg = (a < 0) != (b < 0);
        const uint32_t ua = a < 0 ? 0u - (uint32_t)a : (uint32_t)a;
        const uint32_t ub = b < 0 ? 0u - (uint32_t)b : (uint32_t)b;
        const uint32_t ah = ua >> 16, al = ua & 0xFFFFu, bh = ub >> 16, bl = ub & 0xFFFFu;
        const uint32_t hh = ah * bh;
        if (hh < 0x8000u)
        {
            /* u = floor((|a b| + h) / 2^16) < 2^32: the sum cannot wrap (see cpg_mul) */
            const uint32_t h = neg ? (1u << (shift - 1)) - 1u : 1u << (shift - 1);
            const uint32_t u =
                (hh << 16) + ((al * bl + (h & 0xFFFFu)) >> 16) + (h >> 16) + ah * bl + al * bh;
            const uint32_t r = u >> (shift - 16);
            if (r > 0x7FFFFFFFu)
                return neg ? CPG_SCALAR_MIN : CPG_SCALAR_MAX;
            return neg ? -(cpg_scalar)r : (cpg_scalar)r;
        }
    }
#endif
    /* >> of a negative int64_t is arithmetic on every supported compiler (gcc, clang) */
    const int64_t p = cpg_mul_wide(a, b);
    return cpg_sat64((p + ((int64_t)1 << (shift - 1))) >> shift);
}
#if defined(CPG_SCALAR_SPLIT_MULDIV)
/// Fixed only, Cortex-M0: cpg_mul for any operands, out of line (src/scalar.c) [raw].
CPG_API cpg_scalar cpg_fixed_mul_general(cpg_scalar a, cpg_scalar b);
#endif
/// Fixed only: a * b when the exact result is known to be within the range
/// (|a b| < 32767): cpg_mul's value from four 32-bit products, unchecked.
static inline cpg_scalar cpg_mul_unchecked(cpg_scalar a, cpg_scalar b)
{
    /* a = ah 2^16 + al, al in [0, 65535]: floor((a b + 2^15) / 2^16) =
     * ah bh 2^16 + ah bl + al bh + floor((al bl + 2^15) / 2^16) exactly; each
     * product fits 32 bits and the sum, taken mod 2^32, is the result in range */
    const int32_t ah = a >> 16, bh = b >> 16;
    const uint32_t al = (uint32_t)a & 0xFFFFu, bl = (uint32_t)b & 0xFFFFu;
    return (cpg_scalar)(((uint32_t)(ah * bh) << 16) + (uint32_t)(ah * (int32_t)bl) +
                        (uint32_t)((int32_t)al * bh) + ((al * bl + 0x8000u) >> 16));
}
static inline cpg_scalar cpg_mul(cpg_scalar a, cpg_scalar b)
{
#if defined(CPG_SCALAR_SPLIT_MULDIV)
    /* |a|, |b| < 128 (most products of the walking controller): |a b| < 2^14,
     * in range, so cpg_mul_unchecked's four products in place of the general
     * routine's sign handling and saturation tests */
    if ((uint32_t)a + 0x800000u < 0x1000000u && (uint32_t)b + 0x800000u < 0x1000000u)
        return cpg_mul_unchecked(a, b);
    return cpg_fixed_mul_general(a, b);
#else
    return cpg_mul_shift(a, b, CPG_FRAC_BITS);
#endif
}
#if defined(CPG_SCALAR_SPLIT_MULDIV)
/// Fixed only, Cortex-M0: n / d truncated toward zero and saturated, for
/// d in [1, 2^31] (src/scalar.c) [raw].
CPG_API cpg_scalar cpg_fixed_div64(int64_t n, uint32_t d);
#endif
/// Fixed only: a * 2^shift / b rounded to nearest (ties away from zero),
/// saturated; shift = 16 is cpg_div. b = 0 gives the rail of a's sign (0 for
/// 0/0). shift in [0, 31].
static inline cpg_scalar cpg_div_shift(cpg_scalar a, cpg_scalar b, int shift)
{
    if (b == 0)
        return (a > 0) ? CPG_SCALAR_MAX : ((a < 0) ? CPG_SCALAR_MIN : 0);
    int64_t n = (int64_t)a * ((int64_t)1 << shift);
    int64_t d = b;
    if (d < 0)
    {
        n = -n;
        d = -d;
    }
    n += (n >= 0) ? d / 2 : -(d / 2);
#if defined(CPG_SCALAR_SPLIT_MULDIV)
    return cpg_fixed_div64(n, (uint32_t)d); /* out of line: keeps callers small */
#else
    return cpg_sat64(n / d);
#endif
}
/// a / b rounded to nearest (ties away from zero), saturated; see cpg_div_shift.
static inline cpg_scalar cpg_div(cpg_scalar a, cpg_scalar b)
{
    return cpg_div_shift(a, b, CPG_FRAC_BITS);
}
/// 1 / d, the same value as cpg_div(CPG_S(1.0), d); for d >= 2 LSB from one
/// 32-bit division (2^32 = q d + r from (2^32 - 1) / d), which a Cortex-M0
/// does far faster than the 64-bit one.
static inline cpg_scalar cpg_recip(cpg_scalar d)
{
    if (d < 2)
        return cpg_div(CPG_ONE_RAW, d);
    const uint32_t ud = (uint32_t)d;
    uint32_t q = 0xFFFFFFFFu / ud;
    uint32_t r = 0xFFFFFFFFu - q * ud + 1u; /* 2^32 = q d + r, r in [1, d] */
    if (r == ud)
    {
        ++q;
        r = 0u;
    }
    if (r >= ud - r) /* 2 r >= d: round half away from zero */
        ++q;
    return q > 0x7FFFFFFFu ? CPG_SCALAR_MAX : (cpg_scalar)q; /* q <= 2^31 */
}
/* The unchecked forms below are for sums and products whose range the
 * caller proves (a kernel window with bounded weights, cpg_lwr): the value of
 * the checked operation, without its saturation test. */
/// a + b for an exact sum known to be within +-CPG_SCALAR_MAX: cpg_add's value, unchecked.
static inline cpg_scalar cpg_add_unchecked(cpg_scalar a, cpg_scalar b)
{
    return (cpg_scalar)((uint32_t)a + (uint32_t)b); /* no wrap: the caller's range */
}
/// a * u for |u| <= 1 and |a| < 32767, known to the caller: cpg_mul_unit's value, unchecked.
static inline cpg_scalar cpg_mul_unit_unchecked(cpg_scalar a, cpg_scalar u)
{
    /* a = ah 2^16 + al, al in [0, 65535]: floor((a u + 2^15) / 2^16) =
     * ah u + floor((al u + 2^15) / 2^16), the second term on magnitudes */
    const int32_t ah = a >> 16;
    const uint32_t al = (uint32_t)a & 0xFFFFu;
    if (u >= 0)
        return ah * u + (int32_t)((al * (uint32_t)u + 32768u) >> 16);
    return ah * u - (int32_t)((al * (uint32_t)-u + 32767u) >> 16);
}
/// a * u for u in [0, 1] (a kernel activation, a filter step) and any a (|a u| <= |a| is in
/// range; the two products cannot wrap for u <= 2^16): cpg_mul_unit's value, unchecked.
static inline cpg_scalar cpg_mul_frac_unchecked(cpg_scalar a, cpg_scalar u)
{
    return (a >> 16) * u + (int32_t)((((uint32_t)a & 0xFFFFu) * (uint32_t)u + 32768u) >> 16);
}
/// a * u for |u| <= 1 (a kernel activation, a cosine): the value of
/// cpg_mul(a, u), bit for bit, from two 32-bit products when |a| < 32767
/// (Cortex-M0: a third of the general multiply); any other input takes cpg_mul.
static inline cpg_scalar cpg_mul_unit(cpg_scalar a, cpg_scalar u)
{
    if (u < -CPG_ONE_RAW || u > CPG_ONE_RAW || a < -0x7FFF0000 || a > 0x7FFEFFFF)
        return cpg_mul(a, u);
    return cpg_mul_unit_unchecked(a, u);
}
/// Nearest Q16.16 value of x, saturated; NaN gives 0. Integer-only (reads the
/// IEEE-754 bits), so the fixed build needs no soft-float routines.
CPG_API cpg_scalar cpg_fixed_from_float(float x);
/// Exact-to-rounding float of a Q16.16 value, integer-only (see above).
CPG_API float cpg_fixed_to_float(cpg_scalar a);
static inline cpg_scalar cpg_from_float(float x)
{
    return cpg_fixed_from_float(x);
}
static inline float cpg_to_float(cpg_scalar a)
{
    return cpg_fixed_to_float(a);
}
static inline cpg_scalar cpg_from_int(int i)
{
    return cpg_sat64((int64_t)i * CPG_ONE_RAW);
}
/// Integer part, rounded toward minus infinity [-].
static inline int cpg_floor_int(cpg_scalar a)
{
    return (int)(a >> CPG_FRAC_BITS);
}
static inline bool cpg_isfinite(cpg_scalar a)
{
    (void)a;
    return true;
}
static inline cpg_scalar cpg_abs(cpg_scalar a)
{
    return a < 0 ? cpg_neg(a) : a;
}
/* Transcendentals (src/scalar.c; maximum errors measured over dense sweeps
 * there and checked by tests/c/test_scalar.c): */
/// sin(x), any x; |error| <= 1 LSB (1.5e-5) for |x| <= 8 pi [-].
CPG_API cpg_scalar cpg_sin(cpg_scalar x);
/// cos(x), any x; |error| <= 1 LSB (1.5e-5) for |x| <= 8 pi [-].
CPG_API cpg_scalar cpg_cos(cpg_scalar x);
/// exp(x); saturates for x > 10.397; |error| <= 1 LSB for x <= 0, relative
/// error <= 4e-6 plus 1 LSB above [-].
CPG_API cpg_scalar cpg_exp(cpg_scalar x);
/// sqrt(x), correctly rounded (1/2 LSB); 0 for x <= 0 [-].
CPG_API cpg_scalar cpg_sqrt(cpg_scalar x);
/// acos(x) in [0, pi], x clamped to [-1, 1]; |error| <= 2 LSB (3e-5) [rad].
CPG_API cpg_scalar cpg_acos(cpg_scalar x);
/// log(x); x <= 0 gives CPG_SCALAR_MIN; |error| <= 1 LSB [-].
CPG_API cpg_scalar cpg_log(cpg_scalar x);
/// sin(x) and cos(x) of one angle (one angle reduction), as cpg_sin, cpg_cos [-].
CPG_API void cpg_sincos(cpg_scalar x, cpg_scalar *s, cpg_scalar *c);
/// Wrap an angle into [0, 2pi) [rad]. Bounded, no division: the turn count
/// comes from a multiply by 1/(2pi) and is corrected by one step either way.
static inline cpg_scalar cpg_wrap_2pi(cpg_scalar x)
{
    const cpg_scalar two_pi = CPG_S(6.28318530717959);
    if (x >= 0 && x < two_pi)
        return x; /* the common case: a phase that moved by one step */
    /* 2^48 / two_pi (raw), rounded down by 0.17: n = floor(x / 2pi), exact or
     * one too small (x > 0; for x < 0 the product errs upward by at most
     * |x| 0.17 / 2^48 < 1.3e-6 turns, less than the 1 LSB = 2.4e-6 turns
     * by which x can fall short of a multiple, so n is exact), so y >= 0 */
    const int64_t inv_two_pi_q48 = 683564997;
    const int64_t n = ((int64_t)x * inv_two_pi_q48) >> 48;
    int64_t y = (int64_t)x - n * (int64_t)two_pi;
    if (y >= two_pi)
        y -= two_pi;
    return (cpg_scalar)y;
}

#else /* float */

#define CPG_FRAC_BITS 0
#define CPG_SCALAR_MAX 3.4028235e38f
#define CPG_SCALAR_MIN (-3.4028235e38f)
/// Literal: CPG_S(0.5) is 0.5f.
#define CPG_S(x) ((cpg_scalar)(x))

static inline cpg_scalar cpg_add(cpg_scalar a, cpg_scalar b)
{
    return a + b;
}
static inline cpg_scalar cpg_sub(cpg_scalar a, cpg_scalar b)
{
    return a - b;
}
static inline cpg_scalar cpg_neg(cpg_scalar a)
{
    return -a;
}
static inline cpg_scalar cpg_mul(cpg_scalar a, cpg_scalar b)
{
    return a * b;
}
static inline cpg_scalar cpg_div(cpg_scalar a, cpg_scalar b)
{
    return a / b;
}
static inline cpg_scalar cpg_recip(cpg_scalar d)
{
    return 1.0f / d;
}
/// a * u for |u| <= 1 (the fixed build has a fast path) [a].
static inline cpg_scalar cpg_mul_unit(cpg_scalar a, cpg_scalar u)
{
    return a * u;
}
static inline cpg_scalar cpg_add_unchecked(cpg_scalar a, cpg_scalar b)
{
    return a + b;
}
static inline cpg_scalar cpg_mul_unchecked(cpg_scalar a, cpg_scalar b)
{
    return a * b;
}
static inline cpg_scalar cpg_mul_unit_unchecked(cpg_scalar a, cpg_scalar u)
{
    return a * u;
}
static inline cpg_scalar cpg_mul_frac_unchecked(cpg_scalar a, cpg_scalar u)
{
    return a * u;
}
static inline cpg_scalar cpg_from_float(float x)
{
    return x;
}
static inline float cpg_to_float(cpg_scalar a)
{
    return a;
}
static inline cpg_scalar cpg_from_int(int i)
{
    return (cpg_scalar)i;
}
/// Integer part, rounded toward minus infinity [-].
static inline int cpg_floor_int(cpg_scalar a)
{
    return (int)floorf(a);
}
static inline bool cpg_isfinite(cpg_scalar a)
{
    return isfinite(a) != 0;
}
static inline cpg_scalar cpg_abs(cpg_scalar a)
{
    return fabsf(a);
}
/* STYLE deviation (STYLE.md 4 names sinf/cosf/expf): sin, cos and exp are
 * libcpg's own polynomials (src/scalar.c), because on a Cortex-M4F they cost a
 * quarter of newlib's (scripts/bench_firmware.sh, PROFILE lines of
 * firmware_stub/tools/cycles.py) and give the same bits on every host and
 * target (the float replays then match the host bit for bit, where libms that
 * differ by an ulp made them drift). Errors: sin, cos <= 2e-7 absolute for
 * |x| <= 1024 rad (beyond, the reduction by the float 2 pi adds 3e-8 |x|); exp
 * <= 2 ulp relative; checked against float64 libm by tests/c/test_scalar.c. */
/// sin(x) and cos(x) of one angle [-].
CPG_API void cpg_sincos(cpg_scalar x, cpg_scalar *s, cpg_scalar *c);
/// exp(x): 0 below -103.9, inf above 88.72, NaN for NaN [-].
CPG_API cpg_scalar cpg_exp(cpg_scalar x);
static inline cpg_scalar cpg_sin(cpg_scalar x)
{
    cpg_scalar s, c;
    cpg_sincos(x, &s, &c);
    return s;
}
static inline cpg_scalar cpg_cos(cpg_scalar x)
{
    cpg_scalar s, c;
    cpg_sincos(x, &s, &c);
    return c;
}
static inline cpg_scalar cpg_sqrt(cpg_scalar x)
{
    return sqrtf(x);
}
static inline cpg_scalar cpg_acos(cpg_scalar x)
{
    return acosf(x);
}
static inline cpg_scalar cpg_log(cpg_scalar x)
{
    return logf(x);
}
/// Float never saturates (it overflows to inf, which the modules reject).
static inline bool cpg_is_saturated(cpg_scalar a)
{
    (void)a;
    return false;
}
#endif

#define CPG_PI CPG_S(3.14159265358979)
#define CPG_TWO_PI CPG_S(6.28318530717959)

/// Index of the multiple of step nearest to x, floor(x / step + 1/2), for
/// x >= 0 and step > 0 [-]. The fixed build computes it exactly with one
/// 32-bit integer division when 2 x + step fits 32 bits; the float build
/// gives INT32_MAX for an index beyond the int range.
static inline int cpg_nearest_index(cpg_scalar x, cpg_scalar step)
{
#if defined(CPG_FIXED_POINT)
    if (x >= 0 && step > 0 && (uint32_t)x < 0x7FFFFFFFu - (uint32_t)step)
        return (int)((2u * (uint32_t)x + (uint32_t)step) / (2u * (uint32_t)step));
#else
    if (x >= CPG_S(0.0) && step > CPG_S(0.0))
    {
        /* q >= 1/2, so truncation is the floor (no floorf call) */
        const cpg_scalar q = cpg_add(cpg_div(x, step), CPG_S(0.5));
        /* the largest float below 2^31; a float beyond int does not convert */
        return q < CPG_S(2147483520.0) ? (int)q : INT32_MAX;
    }
#endif
    return cpg_floor_int(cpg_add(cpg_div(x, step), CPG_S(0.5)));
}
static inline cpg_scalar cpg_min(cpg_scalar a, cpg_scalar b)
{
    return a < b ? a : b;
}
static inline cpg_scalar cpg_max(cpg_scalar a, cpg_scalar b)
{
    return a > b ? a : b;
}
static inline cpg_scalar cpg_clamp(cpg_scalar x, cpg_scalar lo, cpg_scalar hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}
/// a*b + c.
static inline cpg_scalar cpg_mac(cpg_scalar a, cpg_scalar b, cpg_scalar c)
{
    return cpg_add(cpg_mul(a, b), c);
}
#if !defined(CPG_FIXED_POINT)
/// Wrap an angle into [0, 2pi), the general case (in src/scalar.c) [rad].
CPG_API cpg_scalar cpg_wrap_2pi_general(cpg_scalar x);
/// Wrap an angle into [0, 2pi) [rad]. Bounded: one division, no loop.
static inline cpg_scalar cpg_wrap_2pi(cpg_scalar x)
{
    if (x >= CPG_S(0.0) && x < CPG_TWO_PI)
        return x; /* what the general path returns here (checked for every float) */
    return cpg_wrap_2pi_general(x); /* out of line: one copy in the library */
}
#if defined(CPG_SCALAR_WRAP_IMPL)
cpg_scalar cpg_wrap_2pi_general(cpg_scalar x)
{
    if (!(x > CPG_S(-65536.0) && x < CPG_S(65536.0)))
    {
        /* large |x|: fmodf is exact and avoids the int overflow of floorf's cast */
        /* m + 2pi is exact, so below 2pi: m and 2pi are multiples of 2^-21
         * (x of 2^-7 at |x| >= 2^16), and those below 8 are all floats */
        const cpg_scalar m = fmodf(x, CPG_TWO_PI);
        return (m < CPG_S(0.0)) ? m + CPG_TWO_PI : m;
    }
    cpg_scalar n = cpg_from_int(cpg_floor_int(cpg_div(x, CPG_TWO_PI)));
    cpg_scalar y = cpg_sub(x, cpg_mul(n, CPG_TWO_PI));
    if (y < CPG_S(0.0))
        y = cpg_add(y, CPG_TWO_PI);
    if (y >= CPG_TWO_PI)
        y = cpg_sub(y, CPG_TWO_PI);
    return y;
}
#endif
#endif
#endif /* CPG_CFFI_CDEF */

/// Largest magnitude of any value libcpg accepts or keeps, in both builds (the
/// Q16.16 range less one): defs, inputs and states beyond it are refused [-].
#define CPG_VALUE_MAX CPG_S(32767.0)
/// Accepted time steps, in both builds [s]: CPG_DT_MIN is one Q16.16 LSB,
/// CPG_DT_MAX keeps the 28-bit fine step (cpg_tstep) within 31 bits.
#define CPG_DT_MIN CPG_S(1e-5)
#define CPG_DT_MAX CPG_S(7.5)
/// CPG_DT_MAX with 28 fractional bits [2^-28 s].
#define CPG_DT_MAX_Q28 2013265920

/// A time step, exact in both builds: dt as a cpg_scalar and, in the fixed
/// build, with 28 fractional bits, so that a step that Q16.16 cannot hold
/// (1 ms is 65.536 LSB) still advances clocks and phases by the right amount.
/// Make one with cpg_tstep_from_s or cpg_tstep_from_us.
typedef struct cpg_tstep
{
    cpg_scalar dt; ///< The step, rounded to cpg_scalar [s].
#if defined(CPG_FIXED_POINT)
    int32_t dt_q28; ///< The step with 28 fractional bits [2^-28 s].
#endif
} cpg_tstep;

#ifndef CPG_CFFI_CDEF
/// A time step of dt [s] (exactly the scalar given).
static inline cpg_tstep cpg_tstep_from_s(cpg_scalar dt)
{
    cpg_tstep t;
    t.dt = dt;
#if defined(CPG_FIXED_POINT)
    /* beyond CPG_DT_MAX (refused by every step) the fine value saturates */
    t.dt_q28 = dt <= 0 ? 0 : (dt <= CPG_DT_MAX ? dt * 4096 : CPG_DT_MAX_Q28 + 1);
#endif
    return t;
}
/// A time step of us microseconds [us]; exact to 2^-28 s in the fixed build.
static inline cpg_tstep cpg_tstep_from_us(uint32_t us)
{
    cpg_tstep t;
#if defined(CPG_FIXED_POINT)
    /* 2^28 / 10^6 = 268.435456 = 17592186.04 / 2^16; beyond CPG_DT_MAX it saturates */
    const uint64_t q = ((uint64_t)(us > 7500001u ? 7500001u : us) * 17592186u + 32768u) >> 16;
    t.dt_q28 = (int32_t)q;
    t.dt = (cpg_scalar)((q + 2048u) >> 12);
#else
    t.dt = (cpg_scalar)us / 1e6f;
#endif
    return t;
}
#if defined(CPG_FIXED_POINT)
/// a * dt at the step's full precision (rounded once) [a s]; out of line in
/// the fixed build (src/base.c), where the product is long on Cortex-M0.
CPG_API cpg_scalar cpg_tstep_mul(cpg_scalar a, cpg_tstep t);
#else
/// a * dt [a s].
static inline cpg_scalar cpg_tstep_mul(cpg_scalar a, cpg_tstep t)
{
    return cpg_mul(a, t.dt);
}
#endif
#if defined(CPG_FIXED_POINT)
/// Fixed only: add the step to a clock x kept with a sub-LSB remainder sub
/// (12 bits, [2^-28 s]; start it at 0x800), so the clock does not drift by the
/// rounding of dt [s].
static inline cpg_scalar cpg_tstep_accumulate(cpg_scalar x, uint32_t *sub, cpg_tstep t)
{
    const uint32_t fine = (uint32_t)t.dt_q28 + *sub;
    *sub = fine & 0xFFFu;
    return cpg_add(x, (cpg_scalar)(fine >> 12));
}
#endif
/// x in [lo, hi]: CPG_OK; CPG_ERR_NUMERIC if x is not finite, else CPG_ERR_ARG.
CPG_API cpg_status cpg_check_range(cpg_scalar x, cpg_scalar lo, cpg_scalar hi);
/// The more severe of two statuses (a non-finite value wins over a range error).
static inline cpg_status cpg_status_worst(cpg_status a, cpg_status b)
{
    return a < b ? a : b;
}
#endif

/// Convert a float to cpg_scalar (exported for bindings) [-].
CPG_API cpg_scalar cpg_scalar_from_float(float x);
/// Convert a cpg_scalar to float (exported for bindings) [-].
CPG_API float cpg_scalar_to_float(cpg_scalar x);

#endif /* CPG_SCALAR_H */
