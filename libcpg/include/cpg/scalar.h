/// @file scalar.h
/// The scalar abstraction: every arithmetic operation of libcpg goes through
/// these inlines, so that the same sources build with `float` (default) or with
/// Q16.16 fixed point (`CPG_FIXED_POINT`). Bare `*` and `/` on scalars appear
/// only in this file.
///
/// Fixed-point behavior: cpg_scalar is an int32_t holding value * 65536
/// (range +-32768, resolution 1.5e-5). Add, sub, mul and div saturate instead of
/// wrapping; mul and div round to nearest through int64_t. sin, cos and exp are
/// table based (src/scalar.c documents their maximum error).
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
#define CPG_SCALAR_MAX INT32_MAX
#define CPG_SCALAR_MIN (-INT32_MAX)
/// Literal: CPG_S(0.5) is the nearest Q16.16 value (a compile-time constant).
#define CPG_S(x) ((cpg_scalar)((x) * 65536.0 + ((x) >= 0 ? 0.5 : -0.5)))

/// Count of saturations since start (diagnostic; incremented by the fixed ops).
/// Kept per call site by the caller through cpg_sat_count(); see scalar.c.
static inline cpg_scalar cpg_sat64(int64_t v)
{
    if (v > (int64_t)CPG_SCALAR_MAX)
        return CPG_SCALAR_MAX;
    if (v < (int64_t)CPG_SCALAR_MIN)
        return CPG_SCALAR_MIN;
    return (cpg_scalar)v;
}
static inline cpg_scalar cpg_add(cpg_scalar a, cpg_scalar b)
{
    return cpg_sat64((int64_t)a + (int64_t)b);
}
static inline cpg_scalar cpg_sub(cpg_scalar a, cpg_scalar b)
{
    return cpg_sat64((int64_t)a - (int64_t)b);
}
static inline cpg_scalar cpg_neg(cpg_scalar a)
{
    return cpg_sat64(-(int64_t)a);
}
static inline cpg_scalar cpg_mul(cpg_scalar a, cpg_scalar b)
{
    int64_t p = (int64_t)a * (int64_t)b;
    p += (p >= 0) ? (1 << 15) : -(1 << 15) + 1; /* round half away from zero */
    return cpg_sat64(p / 65536);
}
static inline cpg_scalar cpg_div(cpg_scalar a, cpg_scalar b)
{
    if (b == 0)
        return (a >= 0) ? CPG_SCALAR_MAX : CPG_SCALAR_MIN;
    int64_t n = (int64_t)a * 65536;
    int64_t half = (b > 0 ? b : -(int64_t)b) / 2;
    n += ((n >= 0) == (b > 0)) ? half * (b > 0 ? 1 : -1) : -half * (b > 0 ? 1 : -1);
    return cpg_sat64(n / b);
}
static inline cpg_scalar cpg_from_float(float x)
{
    float s = x * 65536.0f;
    if (!(s == s))
        return 0;
    if (s >= 2147483520.0f)
        return CPG_SCALAR_MAX;
    if (s <= -2147483520.0f)
        return CPG_SCALAR_MIN;
    return (cpg_scalar)(s + (s >= 0.0f ? 0.5f : -0.5f));
}
static inline float cpg_to_float(cpg_scalar a)
{
    return (float)a * (1.0f / 65536.0f);
}
static inline cpg_scalar cpg_from_int(int i)
{
    return cpg_sat64((int64_t)i * 65536);
}
/// Integer part, rounded toward minus infinity [-].
static inline int cpg_floor_int(cpg_scalar a)
{
    return (int)(a >> 16);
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
CPG_API cpg_scalar cpg_sin(cpg_scalar x);
CPG_API cpg_scalar cpg_cos(cpg_scalar x);
CPG_API cpg_scalar cpg_exp(cpg_scalar x);
CPG_API cpg_scalar cpg_sqrt(cpg_scalar x);
CPG_API cpg_scalar cpg_acos(cpg_scalar x);
CPG_API cpg_scalar cpg_log(cpg_scalar x);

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
static inline cpg_scalar cpg_sin(cpg_scalar x)
{
    return sinf(x);
}
static inline cpg_scalar cpg_cos(cpg_scalar x)
{
    return cosf(x);
}
static inline cpg_scalar cpg_exp(cpg_scalar x)
{
    return expf(x);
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
#endif

#define CPG_PI CPG_S(3.14159265358979)
#define CPG_TWO_PI CPG_S(6.28318530717959)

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
/// Wrap an angle into [0, 2pi) [rad]. Bounded: one division, no loop.
static inline cpg_scalar cpg_wrap_2pi(cpg_scalar x)
{
    cpg_scalar n = cpg_from_int(cpg_floor_int(cpg_div(x, CPG_TWO_PI)));
    cpg_scalar y = cpg_sub(x, cpg_mul(n, CPG_TWO_PI));
    if (y < CPG_S(0.0))
        y = cpg_add(y, CPG_TWO_PI);
    if (y >= CPG_TWO_PI)
        y = cpg_sub(y, CPG_TWO_PI);
    return y;
}
#endif /* CPG_CFFI_CDEF */

/// Convert a float to cpg_scalar (exported for bindings) [-].
CPG_API cpg_scalar cpg_scalar_from_float(float x);
/// Convert a cpg_scalar to float (exported for bindings) [-].
CPG_API float cpg_scalar_to_float(cpg_scalar x);

#endif /* CPG_SCALAR_H */
