// SPDX-License-Identifier: Apache-2.0
/* Tests of the rhythmic DMP (dmp.h): golden rollouts and teaching targets
 * from tests/reference/golden.py, time-scaling invariance, amplitude/offset
 * scaling (docs/paper.md 1.3), the limit cycle, reproduction of a demonstration
 * through teach + learn + run, and the error contract. */
#include "cpg_demo.h"
#include "cpg_test.h"

#define NB 25
#define NS CPG_DEMO_SAMPLES

/* Tolerances.
 * TOL_GOLDEN_Y / _YDOT: 2000 Euler steps against golden.py in float64. The DMP
 *   is a stable filter (poles at -12.5 omega), so rounding does not grow; the
 *   float phase drifts from the exact one by up to ~2000 * 2.4e-7 = 5e-4 rad in
 *   the worst case (typically 1e-5), moving f by |df/dphi| ~ 1 times that:
 *   y to 1e-4 rad, ydot = omega (z + f) with omega = 6 to 1e-3 rad/s.
 *   Q16.16: each step rounds z by ~1 LSB (1.5e-5), which the z filter
 *   (rate alpha_z omega dt = 0.15 per step) accumulates to ~1e-4, plus the
 *   table trig/exp error of f (~3e-4): y to 1e-3 rad, ydot = omega (z + f) to
 *   6 * 4e-4 = 2.4e-3, bound 1e-2 rad/s.
 * TOL_TEACH: one subtraction and a stable z filter per sample: 1e-5 rad
 *   (float); Q16.16: 2e-3 rad.
 * TOL_CYCLE: two runs from different states on the same limit cycle after the
 *   transient (exp(-12.5 * 2pi) ~ 1e-34) differ by rounding only. */
#if defined(CPG_FIXED_POINT)
#define TOL_GOLDEN_Y 1e-3
#define TOL_GOLDEN_YDOT 1e-2
#define TOL_TEACH 2e-3
#define TOL_CYCLE 1e-3
#else
#define TOL_GOLDEN_Y 1e-4
#define TOL_GOLDEN_YDOT 1e-3
#define TOL_TEACH 1e-5
#define TOL_CYCLE 1e-5
#endif

static double buf[16384];
static cpg_scalar storage[CPG_LWR_STORAGE_LEN(NB, 1)];
static cpg_scalar ybuf[4 * NS], ydbuf[4 * NS], pbuf[4 * NS];

static int init_lwr(cpg_lwr *lwr, bool learn)
{
    cpg_lwr_def d = cpg_lwr_default_def();
    d.learn = learn;
    CPG_ENSURE_OK(cpg_lwr_init(lwr, &d, storage, sizeof storage / sizeof storage[0]));
    return 0;
}

static int init_osc(cpg_osc *osc, double omega, double r, double phi0)
{
    cpg_osc_def od = cpg_osc_default_def();
    od.omega = S(omega);
    od.r0 = S(r);
    od.r_init = S(r);
    od.phi0 = S(phi0);
    CPG_ENSURE_OK(cpg_osc_init(osc, &od));
    return 0;
}

/* RMS and max of y[i] - (offset + scale (demo(phi_i) - mean)) over one period,
 * y[i] being the state after step i (time (i+1) dt, phase (i+1) dphi). */
static void demo_error(int type, const cpg_scalar *y, double offset, double scale, double *rms,
                       double *max)
{
    double s2 = 0.0, m = 0.0;
    for (int i = 0; i < NS; ++i)
    {
        double phi = 6.283185307179586 * (i + 1) / NS;
        double ref = offset + scale * (cpg_demo_value(type, phi) - cpg_demo_mean(type));
        double e = D(y[i]) - ref;
        s2 += e * e;
        m = fmax(m, fabs(e));
    }
    *rms = sqrt(s2 / NS);
    *max = m;
}

static int test_dmp_defaults(void)
{
    cpg_dmp_def d = cpg_dmp_default_def();
    CPG_ENSURE_NEAR(D(d.alpha_z), 25.0, 0.0); /* docs/paper.md 1.2 */
    CPG_ENSURE_NEAR(D(d.beta_z), 6.25, 0.0);
    CPG_ENSURE(d.target == CPG_DMP_TARGET_EXACT);
    cpg_lwr lwr;
    if (init_lwr(&lwr, false))
        return 1;
    d.y0 = S(0.3);
    d.z0 = S(-0.2);
    cpg_dmp dmp;
    CPG_ENSURE_OK(cpg_dmp_init(&dmp, &d, &lwr));
    CPG_ENSURE(dmp.y == d.y0 && dmp.z == d.z0 && dmp.y_m == d.y_m && dmp.lwr == &lwr);
    CPG_ENSURE_OK(cpg_dmp_set_state(&dmp, S(1.0), S(2.0)));
    CPG_ENSURE_OK(cpg_dmp_set_offset(&dmp, S(0.5)));
    cpg_dmp_reset(&dmp);
    CPG_ENSURE(dmp.y == d.y0 && dmp.z == d.z0 && dmp.y_m == d.y_m);
    return 0;
}

/* Euler rollout with fixed weights against golden.py (eqs 1-6, dmp.h scheme). */
static int test_dmp_rollout_golden(void)
{
    cpg_lwr lwr;
    if (init_lwr(&lwr, false))
        return 1;
    long nw = cpg_test_read("weights.csv", buf, 16384);
    CPG_ENSURE(nw == 2 * NB);
    cpg_scalar w[2 * NB];
    for (int i = 0; i < 2 * NB; ++i)
        w[i] = S(buf[i]);
    CPG_ENSURE_OK(cpg_lwr_set_weights(&lwr, w, 2 * NB));
    cpg_dmp_def d = cpg_dmp_default_def();
    d.y_m = S(0.2);
    d.y0 = S(0.5);
    d.z0 = S(-0.3);
    cpg_dmp dmp;
    CPG_ENSURE_OK(cpg_dmp_init(&dmp, &d, &lwr));
    cpg_osc_def od = cpg_osc_default_def();
    od.omega = S(6.0);
    od.r_init = S(0.5);
    od.r0 = S(1.0);
    od.mu = S(1.0);
    od.phi0 = S(1.0);
    cpg_osc osc;
    CPG_ENSURE_OK(cpg_osc_init(&osc, &od));
    long n = cpg_test_read("dmp_rollout.csv", buf, 16384);
    CPG_ENSURE(n > 0 && n % 3 == 0 && n / 3 <= 4 * NS);
    const size_t steps = (size_t)(n / 3);
    CPG_ENSURE_OK(cpg_dmp_run(&dmp, &osc, S(1.0 / 1024.0), steps, ybuf, ydbuf, pbuf));
    double ey = 0.0, ed = 0.0;
    for (size_t i = 0; i < steps; ++i)
    {
        CPG_ENSURE_NEAR(D(ybuf[i]), buf[3 * i], TOL_GOLDEN_Y);
        CPG_ENSURE_NEAR(D(ydbuf[i]), buf[3 * i + 1], TOL_GOLDEN_YDOT);
        CPG_ENSURE_NEAR(cpg_test_wrap_pi(D(pbuf[i]) - buf[3 * i + 2]), 0.0, 1e-3);
        ey = fmax(ey, fabs(D(ybuf[i]) - buf[3 * i]));
        ed = fmax(ed, fabs(D(ydbuf[i]) - buf[3 * i + 1]));
    }
    printf("     max |y - ref| = %.3g rad, |ydot - ref| = %.3g rad/s over %lu steps\n", ey, ed,
           (unsigned long)steps);
    /* the output fields are those of the last step */
    CPG_ENSURE(dmp.y == ybuf[steps - 1] && dmp.ydot == ydbuf[steps - 1]);
    return 0;
}

/* Teaching targets (exact and eq 8 + tau) against golden.py. */
static int test_dmp_teach_golden(void)
{
    cpg_lwr lwr;
    if (init_lwr(&lwr, true))
        return 1;
    long n = cpg_test_read("dmp_teach.csv", buf, 16384);
    CPG_ENSURE(n > 0 && n % 4 == 0);
    for (int form = 0; form < 2; ++form)
    {
        cpg_dmp_def d = cpg_dmp_default_def();
        d.y_m = S(0.344);
        d.target = form ? CPG_DMP_TARGET_EQ8 : CPG_DMP_TARGET_EXACT;
        cpg_dmp dmp;
        CPG_ENSURE_OK(cpg_dmp_init(&dmp, &d, &lwr));
        const cpg_scalar omega = S(6.283185307179586 / 1.17); /* as golden.py */
        for (long i = 0; i < n / 4; ++i)
        {
            cpg_scalar f;
            CPG_ENSURE_OK(
                cpg_dmp_teach(&dmp, S(buf[4 * i]), S(buf[4 * i + 1]), omega, S(1.0 / 1024.0), &f));
            CPG_ENSURE_NEAR(D(f), buf[4 * i + 2 + form], TOL_TEACH);
            CPG_ENSURE(dmp.y == S(buf[4 * i]) && dmp.f == f);
        }
    }
    return 0;
}

/* cpg_dmp_teach_run is cpg_dmp_teach in a loop, bit for bit (the golden teach
 * samples); a NaN anywhere in the input is CPG_ERR_NUMERIC before any step, with
 * the DMP unchanged; NULL targets only advance z. */
static int test_dmp_teach_run(void)
{
    cpg_lwr lwr;
    if (init_lwr(&lwr, true))
        return 1;
    long n = cpg_test_read("dmp_teach.csv", buf, 16384) / 4;
    CPG_ENSURE(n > 8 && n <= 4 * NS); /* the sizes of ybuf, ydbuf, pbuf */
    for (long i = 0; i < n; ++i)
    {
        ybuf[i] = S(buf[4 * i]);
        ydbuf[i] = S(buf[4 * i + 1]);
    }
    cpg_dmp_def d = cpg_dmp_default_def();
    d.y_m = S(0.344);
    const cpg_scalar omega = S(6.283185307179586 / 1.17), dt = S(1.0 / 1024.0);
    cpg_dmp one, many, warm;
    CPG_ENSURE_OK(cpg_dmp_init(&one, &d, &lwr));
    CPG_ENSURE_OK(cpg_dmp_init(&many, &d, &lwr));
    CPG_ENSURE_OK(cpg_dmp_init(&warm, &d, &lwr));
    CPG_ENSURE_OK(cpg_dmp_teach_run(&many, ybuf, ydbuf, (size_t)n, omega, dt, pbuf));
    CPG_ENSURE_OK(cpg_dmp_teach_run(&warm, ybuf, ydbuf, (size_t)n, omega, dt, NULL));
    for (long i = 0; i < n; ++i)
    {
        cpg_scalar f;
        CPG_ENSURE_OK(cpg_dmp_teach(&one, ybuf[i], ydbuf[i], omega, dt, &f));
        CPG_ENSURE(f == pbuf[i]);
    }
    /* field by field: memcmp would also compare the structs' padding */
    CPG_ENSURE(one.y == many.y && one.z == many.z && one.ydot == many.ydot && one.f == many.f);
    CPG_ENSURE(one.y == warm.y && one.z == warm.z && one.ydot == warm.ydot && one.f == warm.f);
#if !defined(CPG_FIXED_POINT) /* Q16.16 has no NaN */
    ydbuf[n / 2] = S(NAN);
    CPG_ENSURE_UNCHANGED(&many, sizeof many,
                         cpg_dmp_teach_run(&many, ybuf, ydbuf, (size_t)n, omega, dt, pbuf),
                         CPG_ERR_NUMERIC);
#endif
    CPG_ENSURE_UNCHANGED(&many, sizeof many,
                         cpg_dmp_teach_run(&many, ybuf, ydbuf, 1, omega, S(0.0), pbuf),
                         CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&many, sizeof many,
                         cpg_dmp_teach_run(&many, NULL, ydbuf, 1, omega, dt, pbuf), CPG_ERR_ARG);
    return 0;
}

/* Time scaling (eq 1-5): the path as a function of phase does not depend on
 * omega. (a) With the same phase step omega dt the y sequence is identical
 * and ydot scales exactly with omega. (b) At the same dt = 1/1024 s, omega = 5 and
 * 10 rad/s give the same y(phi) on the limit cycle up to the first-order
 * Euler error of the two phase steps (4.9 and 9.8 mrad): tolerance 2e-3 rad,
 * which is (0.01 - 0.005)/2 * max|d^2y/dphi^2| (~0.7 rad here) rounded up. */
static int test_dmp_time_scaling(void)
{
    cpg_lwr lwr;
    if (init_lwr(&lwr, true))
        return 1;
    cpg_scalar z0;
    CPG_ENSURE_OK(cpg_demo_teach(&lwr, cpg_dmp_default_def(), CPG_TYPE_KNEE, 0, &z0));
    cpg_dmp_def d = cpg_dmp_default_def();
    d.y_m = S(cpg_demo_mean(CPG_TYPE_KNEE));
    d.y0 = S(cpg_demo_value(CPG_TYPE_KNEE, 0.0));
    d.z0 = z0;
    static cpg_scalar y1[4 * NS], yd1[4 * NS];
    cpg_dmp dmp;
    cpg_osc osc;

    /* (a) omega 5 at 2 dt vs omega 10 at dt */
    CPG_ENSURE_OK(cpg_dmp_init(&dmp, &d, &lwr));
    if (init_osc(&osc, 5.0, 1.0, 0.0))
        return 1;
    CPG_ENSURE_OK(cpg_dmp_run(&dmp, &osc, S(2.0 * CPG_DEMO_DT), 2000, y1, yd1, NULL));
    CPG_ENSURE_OK(cpg_dmp_init(&dmp, &d, &lwr));
    if (init_osc(&osc, 10.0, 1.0, 0.0))
        return 1;
    CPG_ENSURE_OK(cpg_dmp_run(&dmp, &osc, S(CPG_DEMO_DT), 2000, ybuf, ydbuf, NULL));
#if !defined(CPG_FIXED_POINT)
    for (int i = 0; i < 2000; ++i)
    {
        CPG_ENSURE(ybuf[i] == y1[i]);
        CPG_ENSURE_NEAR(D(ydbuf[i]), 2.0 * D(yd1[i]), 1e-6 * fabs(D(yd1[i])) + 1e-7);
    }
#endif

    /* (b) same dt, omega 5 and 10: compare y at equal phase in the 3rd period */
    CPG_ENSURE_OK(cpg_dmp_init(&dmp, &d, &lwr));
    if (init_osc(&osc, 5.0, 1.0, 0.0))
        return 1;
    const int n5 = 3 * 1287; /* 3 periods of 1.2566 s at 1/1024 s */
    CPG_ENSURE_OK(cpg_dmp_run(&dmp, &osc, S(CPG_DEMO_DT), (size_t)n5, y1, yd1, pbuf));
    static cpg_scalar p1[4 * NS];
    memcpy(p1, pbuf, sizeof p1);
    CPG_ENSURE_OK(cpg_dmp_init(&dmp, &d, &lwr));
    if (init_osc(&osc, 10.0, 1.0, 0.0))
        return 1;
    const int n10 = 3 * 644;
    CPG_ENSURE_OK(cpg_dmp_run(&dmp, &osc, S(CPG_DEMO_DT), (size_t)n10, ybuf, ydbuf, pbuf));
    double max_dy = 0.0, max_rel_v = 0.0, max_v = 0.0;
    for (int i = 2 * 644; i < n10 - 1; ++i)
    {
        /* find the omega = 5 sample bracketing this phase in its 3rd period */
        for (int j = 2 * 1287; j < n5 - 1; ++j)
        {
            double a = D(p1[j]), b = D(p1[j + 1]), p = D(pbuf[i]);
            if (b > a && p >= a && p < b)
            {
                double t = (p - a) / (b - a);
                double y5 = D(y1[j]) + t * (D(y1[j + 1]) - D(y1[j]));
                double v5 = D(yd1[j]) + t * (D(yd1[j + 1]) - D(yd1[j]));
                max_dy = fmax(max_dy, fabs(D(ybuf[i]) - y5));
                /* ydot = omega dy/dphi: twice as fast at twice omega */
                max_rel_v = fmax(max_rel_v, fabs(D(ydbuf[i]) - 2.0 * v5));
                max_v = fmax(max_v, fabs(D(ydbuf[i])));
                break;
            }
        }
    }
    printf("     omega 5 vs 10 rad/s: max |dy| = %.3g rad, max |ydot10 - 2 ydot5| = %.3g of "
           "max |ydot10| = %.3g rad/s\n",
           max_dy, max_rel_v, max_v);
    CPG_ENSURE_NEAR(max_dy, 0.0, 2e-3);
    /* ydot = omega (z + f): z relaxes at alpha_z = 25 per radian of phase, so
     * its Euler error is first order in alpha_z dphi; the two runs may differ
     * by alpha_z (0.01 - 0.005) / 2 = 6 % of max |ydot| (a broken time scaling
     * would differ by 100 %) */
    CPG_ENSURE_NEAR(max_rel_v, 0.0, 25.0 * (0.01 - 0.005) / 2.0 * max_v);
    return 0;
}

/* Amplitude and offset (docs/paper.md 1.3): learned with r = 1 and y_m = demo
 * mean, run with r0 = 0.7 and y_m = 0.35 the output is y_m + r0 (demo - mean).
 * The DMP is linear in (y - y_m, z, f) and f is proportional to r, so the
 * deviation from that formula is exactly r0 times the reproduction error at
 * r = 1 (up to rounding, 1e-5 rad), and below docs/paper.md's 5.2 mrad. */
static int test_dmp_amplitude_offset(void)
{
    cpg_lwr lwr;
    if (init_lwr(&lwr, true))
        return 1;
    cpg_scalar z0;
    const int type = CPG_TYPE_KNEE;
    CPG_ENSURE_OK(cpg_demo_teach(&lwr, cpg_dmp_default_def(), type, 0, &z0));
    const double omega = cpg_demo_omega(), mean = cpg_demo_mean(type);
    cpg_dmp_def d = cpg_dmp_default_def();
    cpg_dmp dmp;
    cpg_osc osc;
    static cpg_scalar y_r1[2 * NS];
    /* reference run: r = 1, y_m = mean, started off the cycle, 2 periods */
    d.y_m = S(mean);
    d.y0 = S(mean);
    CPG_ENSURE_OK(cpg_dmp_init(&dmp, &d, &lwr));
    if (init_osc(&osc, omega, 1.0, 0.0))
        return 1;
    CPG_ENSURE_OK(cpg_dmp_run(&dmp, &osc, S(CPG_DEMO_DT), 2 * NS, y_r1, NULL, NULL));
    /* scaled run */
    const double r0 = 0.7, y_m = 0.35;
    d.y_m = S(y_m);
    d.y0 = S(y_m);
    CPG_ENSURE_OK(cpg_dmp_init(&dmp, &d, &lwr));
    if (init_osc(&osc, omega, r0, 0.0))
        return 1;
    CPG_ENSURE_OK(cpg_dmp_run(&dmp, &osc, S(CPG_DEMO_DT), 2 * NS, ybuf, NULL, NULL));
    double rms1, max1, rms2, max2;
    demo_error(type, y_r1 + NS, mean, 1.0, &rms1, &max1);
    demo_error(type, ybuf + NS, y_m, r0, &rms2, &max2);
    printf("     r = 1: max %.3g rad; r0 = 0.7, y_m = 0.35: max %.3g rad from y_m + r0 (demo - "
           "mean)\n",
           max1, max2);
    for (int i = NS; i < 2 * NS; ++i)
        CPG_ENSURE_NEAR(D(ybuf[i]) - y_m, r0 * (D(y_r1[i]) - mean), 1e-5 + TOL_CYCLE);
    CPG_ENSURE_NEAR(max2, r0 * max1, 1e-5 + TOL_CYCLE);
    CPG_ENSURE(max2 < 0.0052);
    return 0;
}

/* From any initial state the DMP reaches the same limit cycle (the
 * transformation system is a stable linear filter of the periodic f). */
static int test_dmp_limit_cycle(void)
{
    cpg_lwr lwr;
    if (init_lwr(&lwr, true))
        return 1;
    cpg_scalar z0;
    CPG_ENSURE_OK(cpg_demo_teach(&lwr, cpg_dmp_default_def(), CPG_TYPE_HIP, 0, &z0));
    const double omega = cpg_demo_omega();
    cpg_dmp_def d = cpg_dmp_default_def();
    d.y_m = S(cpg_demo_mean(CPG_TYPE_HIP));
    d.y0 = S(cpg_demo_value(CPG_TYPE_HIP, 0.0));
    d.z0 = z0;
    cpg_dmp dmp;
    cpg_osc osc;
    static cpg_scalar ref[2 * NS];
    CPG_ENSURE_OK(cpg_dmp_init(&dmp, &d, &lwr));
    if (init_osc(&osc, omega, 1.0, 0.0))
        return 1;
    CPG_ENSURE_OK(cpg_dmp_run(&dmp, &osc, S(CPG_DEMO_DT), 2 * NS, ref, NULL, NULL));
    const double starts[4][2] = {{1.0, -2.0}, {-0.5, 3.0}, {0.0, 0.0}, {2.0, 10.0}};
    for (int s = 0; s < 4; ++s)
    {
        CPG_ENSURE_OK(cpg_dmp_init(&dmp, &d, &lwr));
        CPG_ENSURE_OK(cpg_dmp_set_state(&dmp, S(starts[s][0]), S(starts[s][1])));
        if (init_osc(&osc, omega, 1.0, 0.0))
            return 1;
        CPG_ENSURE_OK(cpg_dmp_run(&dmp, &osc, S(CPG_DEMO_DT), 2 * NS, ybuf, NULL, NULL));
        CPG_ENSURE(fabs(D(ybuf[0]) - D(ref[0])) > 0.05); /* it did start elsewhere */
        for (int i = NS; i < 2 * NS; ++i)
            CPG_ENSURE_NEAR(D(ybuf[i]), D(ref[i]), TOL_CYCLE);
    }
    return 0;
}

/* Teach + learn + run reproduces the demo to < 5 mrad RMS (the mark;
 * docs/paper.md 1.4 measured 2.5 mrad) with the batch fit and with RLS; the eq (8)
 * target form is worse (docs/paper.md 1.4: 16.6 mrad). */
static int test_dmp_reproduction(void)
{
    for (int type = 0; type < CPG_TYPE_COUNT; ++type)
    {
        double rms[3];
        for (int mode = 0; mode < 3; ++mode)
        {
            cpg_lwr lwr;
            if (init_lwr(&lwr, true))
                return 1;
            cpg_dmp_def dd = cpg_dmp_default_def();
            if (mode == 2)
                dd.target = CPG_DMP_TARGET_EQ8;
            cpg_scalar z0;
            /* mode 0: batch; 1: three RLS passes; 2: batch with the eq (8) target */
            CPG_ENSURE_OK(cpg_demo_teach(&lwr, dd, type, mode == 1 ? 3 : 0, &z0));
            dd.y_m = S(cpg_demo_mean(type));
            dd.y0 = S(cpg_demo_value(type, 0.0));
            dd.z0 = z0;
            cpg_dmp dmp;
            cpg_osc osc;
            CPG_ENSURE_OK(cpg_dmp_init(&dmp, &dd, &lwr));
            if (init_osc(&osc, cpg_demo_omega(), 1.0, 0.0))
                return 1;
            /* two periods: the second is free of any start transient */
            CPG_ENSURE_OK(cpg_dmp_run(&dmp, &osc, S(CPG_DEMO_DT), 2 * NS, ybuf, NULL, NULL));
            double mx;
            demo_error(type, ybuf + NS, cpg_demo_mean(type), 1.0, &rms[mode], &mx);
        }
        printf("     %s: rms batch %.3g, rls %.3g, eq8 target %.3g rad\n",
               type == CPG_TYPE_HIP ? "hip" : "knee", rms[0], rms[1], rms[2]);
        CPG_ENSURE(rms[0] < 0.005);
        CPG_ENSURE(rms[1] < 0.005);
        CPG_ENSURE(rms[2] > 2.0 * rms[0]);
    }
    return 0;
}

static int test_dmp_bad_inputs(void)
{
    cpg_lwr lwr;
    if (init_lwr(&lwr, false))
        return 1;
    cpg_dmp_def d = cpg_dmp_default_def();
    cpg_dmp dmp;
    cpg_osc osc;
    CPG_ENSURE_OK(cpg_dmp_init(&dmp, &d, &lwr));
    if (init_osc(&osc, 6.0, 1.0, 0.0))
        return 1;
    CPG_ENSURE_OK(cpg_dmp_run(&dmp, &osc, S(CPG_DEMO_DT), 10, NULL, NULL, NULL));
    const size_t sz = sizeof dmp;
    cpg_scalar f = S(0.0);

    CPG_ENSURE_PROGRAMMER_ERROR(&dmp, sz, cpg_dmp_init(NULL, &d, &lwr), CPG_ERR_ARG);
    CPG_ENSURE_PROGRAMMER_ERROR(&dmp, sz, cpg_dmp_init(&dmp, NULL, &lwr), CPG_ERR_ARG);
    CPG_ENSURE_PROGRAMMER_ERROR(&dmp, sz, cpg_dmp_init(&dmp, &d, NULL), CPG_ERR_ARG);
    cpg_dmp_def bad = d;
    bad.internal_cookie = ~CPG_COOKIE;
    CPG_ENSURE_PROGRAMMER_ERROR(&dmp, sz, cpg_dmp_init(&dmp, &bad, &lwr), CPG_ERR_ARG);
    bad = d;
    bad.alpha_z = S(0.0);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_init(&dmp, &bad, &lwr), CPG_ERR_ARG);
    bad = d;
    bad.beta_z = S(-6.25);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_init(&dmp, &bad, &lwr), CPG_ERR_ARG);
    bad = d;
    bad.target = (cpg_dmp_target)2;
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_init(&dmp, &bad, &lwr), CPG_ERR_ARG);

    CPG_ENSURE_PROGRAMMER_ERROR(&dmp, sz, cpg_dmp_step(NULL, &osc, S(CPG_DEMO_DT)), CPG_ERR_ARG);
    CPG_ENSURE_PROGRAMMER_ERROR(&dmp, sz, cpg_dmp_step(&dmp, NULL, S(CPG_DEMO_DT)), CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_step(&dmp, &osc, S(0.0)), CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_step(&dmp, &osc, S(-0.001)), CPG_ERR_ARG);
    CPG_ENSURE_PROGRAMMER_ERROR(&dmp, sz, cpg_dmp_teach(NULL, S(0), S(0), S(5), S(CPG_DEMO_DT), &f),
                                CPG_ERR_ARG);
    CPG_ENSURE_PROGRAMMER_ERROR(
        &dmp, sz, cpg_dmp_teach(&dmp, S(0), S(0), S(5), S(CPG_DEMO_DT), NULL), CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_teach(&dmp, S(0), S(0), S(0), S(CPG_DEMO_DT), &f),
                         CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_teach(&dmp, S(0), S(0), S(-5), S(CPG_DEMO_DT), &f),
                         CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_teach(&dmp, S(0), S(0), S(5), S(0.0), &f), CPG_ERR_ARG);
    /* beyond the ranges of dmp.h: omega, dt, |ydot| */
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_teach(&dmp, S(0), S(0), S(1001.0), S(CPG_DEMO_DT), &f),
                         CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_teach(&dmp, S(0), S(0), S(5), S(7.6), &f), CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_teach(&dmp, S(0), S(32767.5), S(5), S(CPG_DEMO_DT), &f),
                         CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_teach(&dmp, S(-32767.5), S(0), S(5), S(CPG_DEMO_DT), &f),
                         CPG_ERR_ARG);
    /* a z near the bound and a demo whose Euler step diverges (rate -6.6e5,
     * z -3.3e6; f stays in range): CPG_ERR_NUMERIC in both builds, the state
     * unchanged (Q16.16 returned CPG_OK with the saturated z = -8 before) */
    {
        cpg_dmp edge = dmp;
        CPG_ENSURE_OK(cpg_dmp_set_state(&edge, S(0.0), S(32760.0)));
        CPG_ENSURE_UNCHANGED(&edge, sizeof edge,
                             cpg_dmp_teach(&edge, S(-1000.0), S(32000.0), S(10.0), S(0.5), &f),
                             CPG_ERR_NUMERIC);
        /* a rate in range (25 (6.25 5126.4 - 32000) = 1000) whose step of
         * omega dt = 100 takes z from 32000 beyond the bound */
        CPG_ENSURE_OK(cpg_dmp_set_state(&edge, S(0.0), S(32000.0)));
        CPG_ENSURE_UNCHANGED(&edge, sizeof edge,
                             cpg_dmp_teach(&edge, S(-5126.4), S(0.0), S(100.0), S(1.0), &f),
                             CPG_ERR_NUMERIC);
    }
    CPG_ENSURE_PROGRAMMER_ERROR(&dmp, sz, cpg_dmp_set_state(NULL, S(0), S(0)), CPG_ERR_ARG);
    CPG_ENSURE_PROGRAMMER_ERROR(&dmp, sz, cpg_dmp_set_offset(NULL, S(0)), CPG_ERR_ARG);
    CPG_ENSURE_PROGRAMMER_ERROR(
        &dmp, sz, cpg_dmp_run(NULL, &osc, S(CPG_DEMO_DT), 5, ybuf, NULL, NULL), CPG_ERR_ARG);
    CPG_ENSURE_PROGRAMMER_ERROR(
        &dmp, sz, cpg_dmp_run(&dmp, NULL, S(CPG_DEMO_DT), 5, ybuf, NULL, NULL), CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&osc, sizeof osc, cpg_dmp_run(&dmp, &osc, S(0.0), 5, ybuf, NULL, NULL),
                         CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_run(&dmp, &osc, S(-1.0), 5, ybuf, NULL, NULL),
                         CPG_ERR_ARG);
    cpg_dmp_reset(NULL); /* must not crash */

#if CPG_TEST_HAS_NAN
    const cpg_scalar nan = cpg_test_nan(), inf = cpg_test_inf();
    for (int field = 0; field < 5; ++field)
    {
        bad = d;
        cpg_scalar *p[5] = {&bad.alpha_z, &bad.beta_z, &bad.y_m, &bad.y0, &bad.z0};
        *p[field] = (field % 2) ? inf : nan;
        CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_init(&dmp, &bad, &lwr), CPG_ERR_NUMERIC);
    }
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_step(&dmp, &osc, nan), CPG_ERR_NUMERIC);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_step(&dmp, &osc, inf), CPG_ERR_NUMERIC);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_teach(&dmp, nan, S(0), S(5), S(CPG_DEMO_DT), &f),
                         CPG_ERR_NUMERIC);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_teach(&dmp, S(0), inf, S(5), S(CPG_DEMO_DT), &f),
                         CPG_ERR_NUMERIC);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_teach(&dmp, S(0), S(0), nan, S(CPG_DEMO_DT), &f),
                         CPG_ERR_NUMERIC);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_teach(&dmp, S(0), S(0), S(5), inf, &f), CPG_ERR_NUMERIC);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_set_state(&dmp, nan, S(0)), CPG_ERR_NUMERIC);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_set_state(&dmp, S(0), inf), CPG_ERR_NUMERIC);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_set_offset(&dmp, nan), CPG_ERR_NUMERIC);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_run(&dmp, &osc, nan, 5, ybuf, NULL, NULL),
                         CPG_ERR_NUMERIC);
    /* an oscillator with a non-finite phase is a numeric error of the step */
    cpg_osc bad_osc = osc;
    bad_osc.phi = nan;
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_step(&dmp, &bad_osc, S(CPG_DEMO_DT)), CPG_ERR_NUMERIC);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_set_state(&dmp, S(3e38), S(0.0)), CPG_ERR_ARG);
#endif
    /* a state that would leave +-CPG_VALUE_MAX: the step fails and keeps the
     * old state, alike in both builds (one acceptance) */
    CPG_ENSURE_OK(cpg_dmp_set_state(&dmp, S(32767.0), S(32767.0)));
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_step(&dmp, &osc, S(CPG_DEMO_DT)), CPG_ERR_NUMERIC);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_set_state(&dmp, S(32768.0), S(0.0)), CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&dmp, sz, cpg_dmp_set_offset(&dmp, S(-40000.0)), CPG_ERR_ARG);
    return 0;
}

/* The exact-step entry, the gains' range and a rollout that diverges part
 * way (the outputs up to it written, the error returned). */
static int test_dmp_ts_and_limits(void)
{
    static cpg_scalar st[CPG_LWR_STORAGE_LEN(NB, 0)];
    cpg_lwr lwr;
    cpg_lwr_def ld = cpg_lwr_default_def();
    ld.learn = false;
    CPG_ENSURE_OK(cpg_lwr_init(&lwr, &ld, st, CPG_LWR_STORAGE_LEN(NB, 0)));
    cpg_osc osc;
    cpg_osc_def od = cpg_osc_default_def();
    CPG_ENSURE_OK(cpg_osc_init(&osc, &od));
    cpg_dmp a, b;
    cpg_dmp_def d = cpg_dmp_default_def();
    d.alpha_z = S(1001.0);
    CPG_ENSURE_STATUS(cpg_dmp_init(&a, &d, &lwr), CPG_ERR_ARG);
    d = cpg_dmp_default_def();
    d.y0 = S(0.3);
    CPG_ENSURE_OK(cpg_dmp_init(&a, &d, &lwr));
    CPG_ENSURE_OK(cpg_dmp_init(&b, &d, &lwr));
    /* a Q16.16-exact step gives the same result either way */
    CPG_ENSURE_OK(cpg_dmp_step_f(&a, &osc, S(0.1), S(1.0 / 1024.0)));
    CPG_ENSURE_OK(cpg_dmp_step_f_ts(&b, &osc, S(0.1), cpg_tstep_from_s(S(1.0 / 1024.0))));
    CPG_ENSURE(a.y == b.y && a.z == b.z && a.ydot == b.ydot && a.f == b.f);
    const long a0 = cpg_test_asserts;
    CPG_ENSURE_STATUS(cpg_dmp_step_f_ts(NULL, &osc, S(0.0), cpg_tstep_from_us(1000u)), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_dmp_teach_run(NULL, st, st, 1, S(5.0), S(0.001), NULL), CPG_ERR_ARG);
    CPG_ENSURE(cpg_test_asserts == a0 + 2);
    CPG_ENSURE_STATUS(cpg_dmp_step_f_ts(&a, &osc, S(0.0), cpg_tstep_from_us(0u)), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_dmp_step_f(&a, &osc, S(40000.0), S(0.001)), CPG_ERR_NUMERIC);
    cpg_scalar f;
    CPG_ENSURE_STATUS(cpg_dmp_teach(&a, S(0.0), S(30000.0), S(1e-3), S(0.001), &f),
                      CPG_ERR_NUMERIC);
    /* from y = 32000 and a large dt the Euler rollout leaves the range */
    static cpg_scalar y[50];
    CPG_ENSURE_OK(cpg_dmp_set_state(&a, S(32000.0), S(0.0)));
    CPG_ENSURE_STATUS(cpg_dmp_run(&a, &osc, S(0.5), 50, y, NULL, NULL), CPG_ERR_NUMERIC);
    CPG_ENSURE_STATUS(cpg_dmp_run(&a, &osc, S(8.0), 5, y, NULL, NULL), CPG_ERR_ARG);
    return 0;
}

/* Every pointer argument of the steps and batch calls is checked. */
static int test_dmp_null_arguments(void)
{
    static cpg_scalar st[CPG_LWR_STORAGE_LEN(NB, 0)], dbuf[4];
    cpg_lwr lwr;
    cpg_lwr_def ld = cpg_lwr_default_def();
    ld.learn = false;
    CPG_ENSURE_OK(cpg_lwr_init(&lwr, &ld, st, CPG_LWR_STORAGE_LEN(NB, 0)));
    cpg_osc osc;
    cpg_osc_def od = cpg_osc_default_def();
    CPG_ENSURE_OK(cpg_osc_init(&osc, &od));
    cpg_dmp dmp;
    cpg_dmp_def d = cpg_dmp_default_def();
    CPG_ENSURE_OK(cpg_dmp_init(&dmp, &d, &lwr));
    memset(dbuf, 0, sizeof dbuf);
    const long a0 = cpg_test_asserts;
    CPG_ENSURE_STATUS(cpg_dmp_step(NULL, &osc, S(0.001)), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_dmp_step(&dmp, NULL, S(0.001)), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_dmp_step_f_ts(&dmp, NULL, S(0.0), cpg_tstep_from_us(1000u)), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_dmp_teach_run(&dmp, NULL, dbuf, 1, S(5.0), S(0.001), NULL), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_dmp_teach_run(&dmp, dbuf, NULL, 1, S(5.0), S(0.001), NULL), CPG_ERR_ARG);
    CPG_ENSURE(cpg_test_asserts == a0 + 5);
    dbuf[1] = S(40000.0);
    CPG_ENSURE_STATUS(cpg_dmp_teach_run(&dmp, dbuf, dbuf, 2, S(5.0), S(0.001), NULL), CPG_ERR_ARG);
    return 0;
}

int main(int argc, char **argv)
{
    cpg_test_init(argc, argv);
    int cpg_failures = 0;
    CPG_RUN(test_dmp_defaults);
    CPG_RUN(test_dmp_rollout_golden);
    CPG_RUN(test_dmp_teach_golden);
    CPG_RUN(test_dmp_teach_run);
    CPG_RUN(test_dmp_time_scaling);
    CPG_RUN(test_dmp_amplitude_offset);
    CPG_RUN(test_dmp_limit_cycle);
    CPG_RUN(test_dmp_reproduction);
    CPG_RUN(test_dmp_bad_inputs);
    CPG_RUN(test_dmp_ts_and_limits);
    CPG_RUN(test_dmp_null_arguments);
    return cpg_test_finish(cpg_failures);
}
