// SPDX-License-Identifier: Apache-2.0
/* Tests of the common layer (base.h, scalar.h): status strings, the build
 * report, scalar conversion and the phase wrap every module relies on. */
#include "cpg_test.h"

/* TOL_CONV: float conversion is exact; Q16.16 rounds to nearest, 0.5 LSB.
 * (The wrap tolerance is derived at test_base_wrap.) */
#if defined(CPG_FIXED_POINT)
#define TOL_CONV (0.5 / 65536.0)
#else
#define TOL_CONV 0.0
#endif

static int test_base_status_strings(void)
{
    const cpg_status all[] = {CPG_OK, CPG_ERR_ARG, CPG_ERR_STORAGE, CPG_ERR_NUMERIC, CPG_ERR_STATE};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; ++i)
    {
        const char *s = cpg_status_str(all[i]);
        CPG_ENSURE(s != NULL && strncmp(s, "CPG_", 4) == 0);
        for (size_t j = 0; j < i; ++j)
            CPG_ENSURE(strcmp(s, cpg_status_str(all[j])) != 0);
        CPG_ENSURE(all[i] == CPG_OK || all[i] < 0); /* errors are negative */
    }
    CPG_ENSURE(strcmp(cpg_status_str(CPG_OK), "CPG_OK") == 0);
    CPG_ENSURE(cpg_status_str((cpg_status)-99) != NULL); /* unknown code: still a string */
    return 0;
}

static int test_base_build_report(void)
{
#if defined(CPG_FIXED_POINT)
    CPG_ENSURE(cpg_is_fixed_point() == 1 && cpg_scalar_frac_bits() == 16);
    CPG_ENSURE(sizeof(cpg_scalar) == 4);
#else
    CPG_ENSURE(cpg_is_fixed_point() == 0 && cpg_scalar_frac_bits() == 0);
#endif
    return 0;
}

static int test_base_conversion(void)
{
    const double v[] = {0.0, 1.0, -1.0, 0.35, -2.5, 3.14159265, 1000.125, -30000.0};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; ++i)
    {
        const cpg_scalar s = cpg_scalar_from_float((float)v[i]);
        CPG_ENSURE(s == cpg_from_float((float)v[i]));
        CPG_ENSURE_NEAR(cpg_scalar_to_float(s), (float)v[i], TOL_CONV);
    }
#if defined(CPG_FIXED_POINT)
    /* out of range saturates at +-32768, never wraps */
    CPG_ENSURE(cpg_scalar_to_float(cpg_scalar_from_float(1e6f)) > 32767.0f);
    CPG_ENSURE(cpg_scalar_to_float(cpg_scalar_from_float(-1e6f)) < -32767.0f);
    /* scalar.h: NaN gives 0, infinities the rails, a subnormal 0 */
    CPG_ENSURE(cpg_from_float(NAN) == 0 && cpg_from_float(-NAN) == 0);
    CPG_ENSURE(cpg_from_float(INFINITY) == CPG_SCALAR_MAX);
    CPG_ENSURE(cpg_from_float(-INFINITY) == CPG_SCALAR_MIN);
    CPG_ENSURE(cpg_from_float(1e-40f) == 0 && cpg_from_float(-1e-40f) == 0);
#endif
    return 0;
}

/* cpg_wrap_2pi maps any finite angle into [0, 2pi) and is the angle modulo
 * the library's 2pi constant P = CPG_TWO_PI (float: 6.2831855, Q16.16:
 * 411775 LSB). Reference: fmod in double, which is exact. Tolerance: Q16.16
 * wraps in integer arithmetic, exactly; float rounds n P once at the
 * magnitude of x (ulp(x) <= 1.2e-7 |x|) and adds P once (1e-6). */
static int test_base_wrap(void)
{
    const double P = D(CPG_TWO_PI);
    const double v[] = {
        0.0,
        1.0,
        6.2831,
        6.2832,
        6.283185307179586,
        -1e-3,
        -6.3,
        12.566,
        100.0,
        -100.0,
        1234.5,
        -9876.5,
        20000.0,
#if !defined(CPG_FIXED_POINT)
        1e6,
        -1e6,
        3e9,
        -7e12
#endif
    };
    for (size_t i = 0; i < sizeof v / sizeof v[0]; ++i)
    {
        const cpg_scalar x = S(v[i]);
        const double w = D(cpg_wrap_2pi(x));
        CPG_ENSURE(w >= 0.0 && w < P);
        double ref = fmod(D(x), P);
        if (ref < 0.0)
            ref += P;
#if defined(CPG_FIXED_POINT)
        const double tol = 1e-9;
#else
        const double tol = 1.2e-7 * fabs(D(x)) + 1e-6;
#endif
        CPG_ENSURE_NEAR(cpg_test_wrap_pi(w - ref), 0.0, tol);
    }
    return 0;
}

/* ... and near every multiple of 2pi that the build can hold, where the turn
 * count n = floor(x / P) of the wrap is one off and the correction steps act:
 * Q16.16 (the raw k P_raw + d, |d| <= 2 LSB, over the whole raw range) is the
 * exact integer remainder; float (a few ulp either side of the float nearest k
 * P, |x| < 65536 and some beyond) is the double fmod reference within the
 * tolerance above. */
static int test_base_wrap_near_multiples(void)
{
#if defined(CPG_FIXED_POINT)
    const int64_t P = CPG_TWO_PI;
    const int64_t kmax = (int64_t)CPG_SCALAR_MAX / P;
    for (int64_t k = -kmax; k <= kmax; ++k)
        for (int64_t d = -2; d <= 2; ++d)
        {
            const int64_t x = k * P + d;
            if (x < CPG_SCALAR_MIN || x > CPG_SCALAR_MAX)
                continue;
            const int64_t want = ((x % P) + P) % P;
            CPG_ENSURE(cpg_wrap_2pi((cpg_scalar)x) == want);
        }
#else
    const double P = D(CPG_TWO_PI);
    for (long k = -10500; k <= 10500; ++k)
    {
        const float mid = (float)((double)k * P * (labs(k) > 10400 ? 40.0 : 1.0));
        float x = mid;
        for (int u = 0; u < 3; ++u)
            x = nextafterf(x, -INFINITY);
        for (int u = 0; u < 7; ++u, x = nextafterf(x, INFINITY))
        {
            const double w = D(cpg_wrap_2pi(x));
            CPG_ENSURE(w >= 0.0 && w < P);
            double ref = fmod((double)x, P);
            if (ref < 0.0)
                ref += P;
            CPG_ENSURE_NEAR(cpg_test_wrap_pi(w - ref), 0.0, 1.2e-7 * fabs((double)x) + 1e-6);
        }
    }
#endif
    return 0;
}

int main(int argc, char **argv)
{
    cpg_test_init(argc, argv);
    int cpg_failures = 0;
    CPG_RUN(test_base_status_strings);
    CPG_RUN(test_base_build_report);
    CPG_RUN(test_base_conversion);
    CPG_RUN(test_base_wrap);
    CPG_RUN(test_base_wrap_near_multiples);
    return cpg_test_finish(cpg_failures);
}
