// SPDX-License-Identifier: Apache-2.0
/* Tests of the scalar functions (scalar.h, src/scalar.c) against libm in
 * double: the maximum errors documented in scalar.h, and in Q16.16 the
 * saturation and rounding rules of the arithmetic.
 * Tolerances: float uses libm directly, good to about one float ulp, so the
 * bound is 2 ulp of the result (2.4e-7 relative, 2e-7 absolute below 1);
 * Q16.16 uses the documented bounds (LSB = 2^-16). */
#include "cpg_test.h"

#include <math.h>

#define LSB (1.0 / 65536.0)
#if defined(CPG_FIXED_POINT)
#define TOL_TRIG (1.0 * LSB)    /* sin, cos: <= 1 LSB for |x| <= 8 pi */
#define TOL_EXP_NEG (1.0 * LSB) /* exp, x <= 0 */
#define REL_EXP_POS 4e-6        /* exp, x > 0: relative, plus 1 LSB */
#define TOL_SQRT (0.5 * LSB)    /* correctly rounded */
#define TOL_LOG (1.0 * LSB)
#define TOL_ACOS (2.0 * LSB)
#else
#define TOL_TRIG 2e-7
#define TOL_EXP_NEG 2e-7
#define REL_EXP_POS 2.4e-7
#define TOL_SQRT 0.0 /* relative 2.4e-7 below */
#define TOL_LOG 2e-7
#define TOL_ACOS 4e-7
#endif

static double worst;

static int near(double got, double want, double tol)
{
    const double e = fabs(got - want);
    if (e > worst)
        worst = e;
    return e <= tol;
}

static int test_scalar_sin_cos(void)
{
    worst = 0.0;
    for (int i = -20000; i < 20000; ++i)
    {
        const cpg_scalar x = S(8.0 * 3.141592653589793 * i / 20000.0 + 1e-4);
        CPG_ENSURE(near(D(cpg_sin(x)), sin(D(x)), TOL_TRIG));
        CPG_ENSURE(near(D(cpg_cos(x)), cos(D(x)), TOL_TRIG));
    }
    printf("     sin/cos max error %.3g\n", worst);
    return 0;
}

static int test_scalar_exp(void)
{
    worst = 0.0;
    for (int i = 0; i <= 24000; ++i) /* [-12, 0]: the kernels' range */
    {
        const cpg_scalar x = S(-12.0 * i / 24000.0);
        CPG_ENSURE(near(D(cpg_exp(x)), exp(D(x)), TOL_EXP_NEG));
    }
    printf("     exp x <= 0 max error %.3g\n", worst);
    for (int i = 1; i <= 10000; ++i) /* (0, 10.3]: relative */
    {
        const cpg_scalar x = S(10.3 * i / 10000.0);
        const double want = exp(D(x));
        CPG_ENSURE(near(D(cpg_exp(x)), want, REL_EXP_POS * want + TOL_EXP_NEG));
    }
#if defined(CPG_FIXED_POINT)
    CPG_ENSURE(cpg_exp(S(10.5)) == CPG_SCALAR_MAX); /* e^10.5 > 32768 saturates */
    CPG_ENSURE(cpg_exp(S(-40.0)) == 0);
#endif
    return 0;
}

#if !defined(CPG_FIXED_POINT)
/* The float build's own sin, cos, exp (scalar.h) over their documented
 * ranges: sin/cos 2e-7 absolute for |x| <= 1024 rad, exp 2 ulp relative
 * over its whole normal range; NaN and inf propagate. */
static int test_scalar_float_polynomials(void)
{
    worst = 0.0;
    for (int i = -200000; i <= 200000; ++i)
    {
        const float x = (float)(1024.0 * i / 200000.0);
        CPG_ENSURE(near(D(cpg_sin(x)), sin(D(x)), 2e-7));
        CPG_ENSURE(near(D(cpg_cos(x)), cos(D(x)), 2e-7));
    }
    printf("     sin/cos |x| <= 1024 max error %.3g\n", worst);
    double worst_ulp = 0.0;
    for (int i = -200000; i <= 200000; ++i)
    {
        const float x = (float)(87.0 * i / 200000.0);
        const double want = exp(D(x));
        const double ulp = ldexp(1.0, ilogb(want) - 23);
        const double e = fabs(D(cpg_exp(x)) - want) / ulp;
        worst_ulp = e > worst_ulp ? e : worst_ulp;
        CPG_ENSURE(e <= 2.0);
    }
    printf("     exp |x| <= 87 max error %.3g ulp\n", worst_ulp);
    CPG_ENSURE(cpg_exp(-200.0f) == 0.0f && isinf(cpg_exp(100.0f)) && isnan(cpg_exp(NAN)));
    CPG_ENSURE(cpg_exp(0.0f) == 1.0f);
    CPG_ENSURE(isnan(cpg_sin(NAN)) && isnan(cpg_cos(INFINITY)));
    float s, c;
    cpg_sincos(1e6f, &s, &c); /* beyond 1024 rad: 3e-8 |x| (the float 2 pi) */
    CPG_ENSURE(fabs(D(s) - sin(1e6)) < 0.03 && fabs(D(c) - cos(1e6)) < 0.03);
    return 0;
}
#endif

static int test_scalar_sqrt_log_acos(void)
{
    for (int i = 1; i <= 20000; ++i)
    {
        const cpg_scalar x = S(30000.0 * pow((double)i / 20000.0, 4.0) + 1e-3);
        const double want = sqrt(D(x));
        CPG_ENSURE(near(D(cpg_sqrt(x)), want, TOL_SQRT + 2.4e-7 * want));
        CPG_ENSURE(near(D(cpg_log(x)), log(D(x)), TOL_LOG + 2.4e-7 * fabs(log(D(x)))));
    }
    for (int i = -1000; i <= 1000; ++i)
    {
        const cpg_scalar c = S(i / 1000.0);
        CPG_ENSURE(near(D(cpg_acos(c)), acos(D(c)), TOL_ACOS));
    }
#if defined(CPG_FIXED_POINT)
    /* scalar.h: sqrt 0 and log CPG_SCALAR_MIN for x <= 0 */
    CPG_ENSURE(cpg_sqrt(0) == 0 && cpg_sqrt(S(-4.0)) == 0 && cpg_sqrt(CPG_SCALAR_MIN) == 0);
    CPG_ENSURE(cpg_log(0) == CPG_SCALAR_MIN && cpg_log(S(-1.0)) == CPG_SCALAR_MIN);
#endif
    return 0;
}

/* cpg_nearest_index is floor(x / step + 1/2): on a grid of x and steps where
 * x / step is exact in both builds (steps of powers of two, x on a 1/64 grid),
 * negative x and steps and the fixed build's long path (2 x + step beyond
 * 32 bits) included; an index beyond the int range (float only) saturates. */
static int test_scalar_nearest_index(void)
{
    static const double steps[] = {0.25, 1.0, 4.0, -1.0, 16384.0};
    for (size_t k = 0; k < sizeof steps / sizeof steps[0]; ++k)
        for (int i = -64 * 40; i <= 64 * 40; ++i)
        {
            const double x = (steps[k] > 1000.0 ? 512.0 : 1.0) * i / 64.0;
            const double want = floor(x / steps[k] + 0.5);
            CPG_ENSURE(cpg_nearest_index(S(x), S(steps[k])) == (int)want);
        }
#if !defined(CPG_FIXED_POINT)
    CPG_ENSURE(cpg_nearest_index(1e10f, 1.0f) == INT32_MAX);
    CPG_ENSURE(cpg_nearest_index(3e38f, 1e-30f) == INT32_MAX);
#endif
    return 0;
}

#if defined(CPG_FIXED_POINT)
/* Saturation, never wrapping, and the rounding rules, against references
 * computed in double where they are exact. */
static int test_scalar_fixed_arithmetic(void)
{
    const cpg_scalar big = S(30000.0);
    CPG_ENSURE(cpg_add(big, big) == CPG_SCALAR_MAX && cpg_is_saturated(cpg_add(big, big)));
    CPG_ENSURE(cpg_sub(cpg_neg(big), big) == CPG_SCALAR_MIN);
    CPG_ENSURE(cpg_mul(big, S(2.0)) == CPG_SCALAR_MAX);
    CPG_ENSURE(cpg_mul(big, S(-2.0)) == CPG_SCALAR_MIN);
    CPG_ENSURE(cpg_div(S(1.0), 0) == CPG_SCALAR_MAX && cpg_div(S(-1.0), 0) == CPG_SCALAR_MIN);
    CPG_ENSURE(cpg_div(big, S(0.5)) == CPG_SCALAR_MAX);
    CPG_ENSURE(cpg_neg(CPG_SCALAR_MIN) == CPG_SCALAR_MAX); /* symmetric range */
    CPG_ENSURE(!cpg_is_saturated(S(1.0)));
    /* mul rounds to nearest, ties up: 1 LSB * 0.5 -> 1 LSB, -1 LSB * 0.5 -> 0 */
    CPG_ENSURE(cpg_mul(1, S(0.5)) == 1 && cpg_mul(-1, S(0.5)) == 0);
    /* random operands whose product is exact in double */
    uint32_t r = 12345u;
    for (int i = 0; i < 20000; ++i)
    {
        r = r * 1664525u + 1013904223u;
        const int32_t a = (int32_t)(r >> 6) - (1 << 25);
        r = r * 1664525u + 1013904223u;
        const int32_t b = (int32_t)(r >> 6) - (1 << 25);
        const double p = floor((double)a * (double)b / 65536.0 + 0.5);
        const double want =
            p > 2147483647.0 ? 2147483647.0 : (p < -2147483647.0 ? -2147483647.0 : p);
        CPG_ENSURE((double)cpg_mul(a, b) == want);
        if (b != 0)
        {
            /* div is a nearest integer of a 2^16 / b (or the rail) */
            const cpg_scalar q = cpg_div(a, b);
            const double exact = (double)a * 65536.0 / (double)b;
            if (fabs(exact) < 2147483000.0)
                CPG_ENSURE(fabs((double)q - exact) <= 0.5);
            else
                CPG_ENSURE(cpg_is_saturated(q));
        }
    }
    return 0;
}

/* The whole raw range, rails and the split arithmetic's internal carries
 * (Cortex-M0 variant) included: add, sub, mul_shift and div_shift against
 * references written here in exact int64 arithmetic (|a b| <= 2^62): a floor
 * division for the products, a quotient rounded by its remainder for the
 * divisions. Operands: the edges below and seeded values of every bit length,
 * both signs. */
static int64_t sat_ref(int64_t x)
{
    if (x > CPG_SCALAR_MAX)
        return CPG_SCALAR_MAX;
    if (x < CPG_SCALAR_MIN)
        return CPG_SCALAR_MIN;
    return x;
}

static int64_t floor_div(int64_t n, int64_t d) /* d > 0 */
{
    const int64_t q = n / d;
    return (n % d != 0 && n < 0) ? q - 1 : q;
}

/* floor(a b / 2^shift + 1/2), saturated */
static int64_t mul_ref(int32_t a, int32_t b, int shift)
{
    const int64_t w = (int64_t)1 << shift;
    return sat_ref(floor_div((int64_t)a * b + w / 2, w));
}

static int64_t div_ref(int32_t a, int32_t b, int shift)
{
    if (b == 0)
        return a > 0 ? CPG_SCALAR_MAX : (a < 0 ? CPG_SCALAR_MIN : 0);
    const int64_t n = (int64_t)a * ((int64_t)1 << shift);
    int64_t q = n / b, r = n % b;
    const int64_t ar = r < 0 ? -r : r, ab = b < 0 ? -(int64_t)b : (int64_t)b;
    if (2 * ar >= ab) /* ties away from zero */
        q += ((n < 0) != (b < 0)) ? -1 : 1;
    return sat_ref(q);
}

static int test_scalar_fixed_full_range(void)
{
    enum
    {
        N_EDGE = 20,
        N = 120
    };
    static const int32_t edge[N_EDGE] = {0,          1,          2,          0x7FFF,     0x8000,
                                         0xFFFF,     0x10000,    0x10001,    0x1FFFF,    0xB504F,
                                         0x7FFF8000, 0x3FFFFFFF, 0x40000000, 0x7FFFFFFE, INT32_MAX,
                                         -1,         -0x8000,    -0x10000,   -INT32_MAX, INT32_MIN};
    int32_t v[N];
    uint32_t r = 987654321u;
    for (int i = 0; i < N; ++i)
    {
        if (i < N_EDGE)
        {
            v[i] = edge[i];
            continue;
        }
        r = r * 1664525u + 1013904223u;
        const int bits = (int)(r >> 27); /* 0..31 */
        r = r * 1664525u + 1013904223u;
        const uint32_t m = bits == 0 ? 0u : (r >> (32 - bits)) | (1u << (bits - 1));
        v[i] = (int32_t)((i & 1) ? 0u - m : m);
    }
    static const int mshift[] = {1, 8, 15, 16, 17, 24, 31}, dshift[] = {0, 8, 15, 16, 17, 24, 31};
    for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j)
        {
            const int32_t a = v[i], b = v[j];
            CPG_ENSURE(cpg_add(a, b) == sat_ref((int64_t)a + b));
            CPG_ENSURE(cpg_sub(a, b) == sat_ref((int64_t)a - b));
            CPG_ENSURE(cpg_neg(a) == sat_ref(-(int64_t)a));
            CPG_ENSURE(cpg_abs(a) == sat_ref(a < 0 ? -(int64_t)a : a));
            CPG_ENSURE(cpg_mul(a, b) == mul_ref(a, b, 16));
            for (size_t k = 0; k < sizeof mshift / sizeof mshift[0]; ++k)
                CPG_ENSURE(cpg_mul_shift(a, b, mshift[k]) == mul_ref(a, b, mshift[k]));
            for (size_t k = 0; k < sizeof dshift / sizeof dshift[0]; ++k)
                CPG_ENSURE(cpg_div_shift(a, b, dshift[k]) == div_ref(a, b, dshift[k]));
            CPG_ENSURE(cpg_is_saturated(a) == (a >= CPG_SCALAR_MAX || a == CPG_SCALAR_MIN));
        }
    return 0;
}

/* The fast paths are the general operations bit for bit: cpg_mul_unit is
 * cpg_mul for |u| <= 1 (and any a, rails included), cpg_recip is
 * cpg_div(1, d) for every d. */
static int test_scalar_fixed_fast_paths(void)
{
    uint32_t r = 777u;
    const cpg_scalar edges[] = {0,          1,          -1,          CPG_SCALAR_MAX, CPG_SCALAR_MIN,
                                0x7FFEFFFF, 0x7FFF0000, -0x7FFF0000, -0x7FFF0001,    65535,
                                -65535,     65536,      -65536};
    for (int i = 0; i < 200000; ++i)
    {
        r = r * 1664525u + 1013904223u;
        cpg_scalar a = (int32_t)r >> (int)(r & 15u);
        r = r * 1664525u + 1013904223u;
        cpg_scalar u = (int32_t)(r % 131073u) - 65536; /* [-1, 1] */
        if (i < 169)
        {
            a = edges[i % 13];
            u = edges[i / 13] % 65537;
        }
        CPG_ENSURE(cpg_mul_unit(a, u) == cpg_mul(a, u));
        /* the unchecked forms inside their documented domains (lwr.c's window; the frac form
         * for any a, the rails included: controller.c's placement filter) */
        if (a > -0x7FFF0000 && a < 0x7FFF0000)
            CPG_ENSURE(cpg_mul_unit_unchecked(a, u) == mul_ref(a, u, 16));
        if (u >= 0)
            CPG_ENSURE(cpg_mul_frac_unchecked(a, u) == mul_ref(a, u, 16));
        const cpg_scalar x = (cpg_scalar)((int32_t)(r * 2654435761u) >> 14); /* |x| < 2^18 */
        if (mul_ref(a, x, 16) < CPG_SCALAR_MAX && mul_ref(a, x, 16) > CPG_SCALAR_MIN)
            CPG_ENSURE(cpg_mul_unchecked(a, x) == mul_ref(a, x, 16));
        CPG_ENSURE(cpg_add_unchecked(a >> 1, x) == sat_ref((int64_t)(a >> 1) + x));
        r = r * 1664525u + 1013904223u;
        const cpg_scalar d = i < 13 ? edges[i] : (int32_t)r >> (int)(r & 31u);
        CPG_ENSURE(cpg_recip(d) == cpg_div(S(1.0), d));
    }
    for (cpg_scalar d = -70000; d <= 70000; ++d)
        CPG_ENSURE(cpg_recip(d) == cpg_div(S(1.0), d));
    /* cpg_mul on the Cortex-M0 takes four 32-bit products for |a|, |b| < 128:
     * the 64-bit reference across that edge, both signs, every pairing */
    static const cpg_scalar m_edge[] = {0x7FFFFF, 0x800000, 0x7FFF00, 0x800001,  0x10000,
                                        0xFFFF,   0x1,      0x12345,  0x7FFFFF00};
    const int n_edge = (int)(sizeof m_edge / sizeof m_edge[0]);
    for (int i = 0; i < 2 * n_edge; ++i)
        for (int j = 0; j < 2 * n_edge; ++j)
        {
            const cpg_scalar a = i < n_edge ? m_edge[i] : -m_edge[i - n_edge];
            const cpg_scalar b = j < n_edge ? m_edge[j] : -m_edge[j - n_edge];
            CPG_ENSURE(cpg_mul(a, b) == mul_ref(a, b, 16));
            CPG_ENSURE(cpg_mul(a - 1, b + 1) == mul_ref(a - 1, b + 1, 16));
        }
    return 0;
}
#endif

int main(int argc, char **argv)
{
    cpg_test_init(argc, argv);
    int cpg_failures = 0;
    CPG_RUN(test_scalar_sin_cos);
    CPG_RUN(test_scalar_exp);
#if !defined(CPG_FIXED_POINT)
    CPG_RUN(test_scalar_float_polynomials);
#endif
    CPG_RUN(test_scalar_sqrt_log_acos);
    CPG_RUN(test_scalar_nearest_index);
#if defined(CPG_FIXED_POINT)
    CPG_RUN(test_scalar_fixed_arithmetic);
    CPG_RUN(test_scalar_fixed_full_range);
    CPG_RUN(test_scalar_fixed_fast_paths);
#endif
    return cpg_test_finish(cpg_failures);
}
