// SPDX-License-Identifier: Apache-2.0
/* Tests of the four-joint network (gait.h): eq (19)-(20) frequency adaptation
 * from synthetic foot-contact signals, the phase reset of Table II, heel-strike
 * detection with contact chatter, the refractory time and clamps, the
 * paper-literal mode against golden.py, and the error contract.
 *
 * Time base: dt = 1/1024 s, exactly representable in float and Q16.16, so a
 * step of n ticks has T = n dt exactly in both builds (float sums of n/1024
 * are exact below 2^14 s). */
#include "cpg_test.h"

#define DT (1.0 / 1024.0)
#define MAXE 256

/* Tolerances.
 * TOL_OMEGA: eq (19) rounds ~3 times at omega ~ 8 rad/s (float ulp 9.5e-7),
 *   plus pi/T; Q16.16: 3 LSB = 4.6e-5 rad/s.
 * TOL_PHASE_TICK: per tick the two legs' phases each round once (float: ulp(2pi)/2
 *   = 2.4e-7 rad each); Q16.16 adds are exact, omega dt rounds identically for
 *   both legs: 1 LSB per reset. */
#if defined(CPG_FIXED_POINT)
#define TOL_OMEGA 4.6e-5
#define TOL_PHASE_TICK 0.0
#define TOL_PHASE_RESET 3.1e-5
#else
#define TOL_OMEGA 4e-6
#define TOL_PHASE_TICK 4.8e-7
#define TOL_PHASE_RESET 1e-6
#endif

typedef struct walk_log
{
    int n;
    int leg[MAXE];
    double t_step[MAXE], omega_meas[MAXE], omega_hat[MAXE], phi_before[MAXE];
} walk_log;

static uint32_t lcg_state = 12345u;
static int lcg(int lo, int hi) /* uniform integer in [lo, hi] */
{
    lcg_state = lcg_state * 1664525u + 1013904223u;
    return lo + (int)((lcg_state >> 16) % (uint32_t)(hi - lo + 1));
}

/* Synthetic walking: step i lasts ticks[i] ticks; leg (first_leg + i) % 2
 * touches down at its first tick and stays down; the other foot lifts off at
 * 30 % of the step (double support) and touches down at the next step. With
 * chatter, each touchdown bounces 2-6 times within the first 19 ticks (18.6 ms).
 * Checks on every tick that the joints of one leg share a phase exactly and
 * that the legs stay pi apart. */
static int walk(cpg_gait *g, const int *ticks, int n_steps, int first_leg, bool chatter,
                walk_log *log)
{
    for (int i = 0; i < n_steps; ++i)
    {
        const int strike = (first_leg + i) % 2, other = 1 - strike;
        const int bounces = chatter ? lcg(2, 6) : 0;
        const int lift = (3 * ticks[i]) / 10;
        double since_reset = 0.0;
        for (int k = 0; k < ticks[i]; ++k)
        {
            bool c[CPG_LEG_COUNT];
            c[strike] = true;
            for (int b = 0; b < bounces; ++b)
                if (k == 3 * b + 1 || k == 3 * b + 2)
                    c[strike] = false;    /* off for 2 ticks, then back on */
            c[other] = i > 0 && k < lift; /* starts in single support */
            cpg_gait_event ev;
            CPG_ENSURE_OK(cpg_gait_step(g, c, S(DT), &ev));
            if (ev.heel_strike != CPG_LEG_NONE)
            {
                CPG_ENSURE(log->n < MAXE);
                log->leg[log->n] = ev.heel_strike;
                log->t_step[log->n] = D(ev.t_step);
                log->omega_meas[log->n] = D(ev.omega_meas);
                log->omega_hat[log->n] = D(g->omega_hat);
                log->phi_before[log->n] = D(ev.phi_before);
                ++log->n;
                since_reset = 0.0;
            }
            since_reset += 1.0;
            const cpg_osc *o = g->osc;
            CPG_ENSURE(o[CPG_JOINT_L_HIP].phi == o[CPG_JOINT_L_KNEE].phi);
            CPG_ENSURE(o[CPG_JOINT_R_HIP].phi == o[CPG_JOINT_R_KNEE].phi);
            if (g->stance_leg != CPG_LEG_NONE)
            {
                double d = cpg_test_wrap_pi(D(o[CPG_JOINT_L_HIP].phi) - D(o[CPG_JOINT_R_HIP].phi) +
                                            3.141592653589793);
                CPG_ENSURE_NEAR(d, 0.0, TOL_PHASE_RESET + since_reset * TOL_PHASE_TICK);
            }
        }
    }
    return 0;
}

static int init_gait(cpg_gait *g, const cpg_gait_def *d)
{
    CPG_ENSURE_OK(cpg_gait_init(g, d));
    return 0;
}

static int test_gait_defaults(void)
{
    cpg_gait_def d = cpg_gait_default_def();
    CPG_ENSURE_NEAR(D(d.omega0), 4.78, 2e-5); /* paper section V-B */
    CPG_ENSURE_NEAR(D(d.K), 0.5, 0.0);
    CPG_ENSURE(d.adapt && d.alternate);
    CPG_ENSURE_NEAR(D(d.refractory_s), 0.1, 2e-5);
    CPG_ENSURE_NEAR(D(d.meas_ratio_max), 2.0, 0.0);
    cpg_gait g;
    if (init_gait(&g, &d))
        return 1;
    CPG_ENSURE(g.osc[CPG_JOINT_L_HIP].phi == S(0.0) && g.osc[CPG_JOINT_L_KNEE].phi == S(0.0));
    CPG_ENSURE(g.osc[CPG_JOINT_R_HIP].phi == CPG_PI && g.osc[CPG_JOINT_R_KNEE].phi == CPG_PI);
    CPG_ENSURE(g.omega_hat == d.omega0 && g.stance_leg == CPG_LEG_NONE && g.steps == 0);
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        CPG_ENSURE(g.osc[j].omega == d.omega0 && g.osc[j].r == d.r0);
    return 0;
}

/* Eq (19)-(20) with a constant synthetic step time T: omega_hat -> pi/T, the
 * error contracts by exactly (1 - K) per step, for every K and omega0 the same
 * fixed point; 5 % of the initial error is reached after ceil(ln 0.05 /
 * ln(1 - K)) = 14 / 5 / 2 steps for K = 0.2 / 0.5 / 0.8 (docs/paper.md 1.7: 13.4 /
 * 4.3 / 1.9). At the fixed point the striking leg's phase just before the
 * reset is 0 mod 2pi, i.e. it advanced exactly pi per step: the reset is a no-op. */
static int test_gait_eq19_convergence(void)
{
    enum
    {
        T_TICKS = 396, /* 0.3867 s, the paper's converged step time */
        N_STEPS = 80
    };
    static int ticks[N_STEPS];
    for (int i = 0; i < N_STEPS; ++i)
        ticks[i] = T_TICKS;
    const double Ks[3] = {0.2, 0.5, 0.8}, w0s[3] = {4.78, 4.19, 12.0};
    const int steps_to_5pc[3] = {14, 5, 2};
    const double target = 3.141592653589793 / (T_TICKS * DT);
    double fixed[9];
    for (int a = 0; a < 3; ++a)
    {
        for (int b = 0; b < 3; ++b)
        {
            cpg_gait_def d = cpg_gait_default_def();
            d.K = S(Ks[a]);
            d.omega0 = S(w0s[b]);
            cpg_gait g;
            if (init_gait(&g, &d))
                return 1;
            static walk_log log;
            log.n = 0;
            if (walk(&g, ticks, N_STEPS, CPG_LEG_LEFT, false, &log))
                return 1;
            CPG_ENSURE(log.n == N_STEPS);
            const double k = D(d.K); /* the representable K */
            double prev = D(d.omega0);
            const double e0 = prev - target;
            int reached = -1;
            for (int n = 0; n < log.n; ++n)
            {
                CPG_ENSURE(log.leg[n] == n % 2); /* left, right, left, ... */
                if (n == 0)
                {
                    CPG_ENSURE(log.t_step[0] == 0.0 && log.omega_hat[0] == prev);
                    continue;
                }
                CPG_ENSURE(log.t_step[n] == T_TICKS * DT); /* exact */
                CPG_ENSURE_NEAR(log.omega_meas[n], target, TOL_OMEGA);
                const double e = log.omega_hat[n] - target;
                CPG_ENSURE_NEAR(e, (1.0 - k) * (prev - target), TOL_OMEGA);
                if (reached < 0 && fabs(e) <= 0.05 * fabs(e0))
                    reached = n;
                prev = log.omega_hat[n];
            }
            CPG_ENSURE(reached == steps_to_5pc[a]);
            CPG_ENSURE_NEAR(D(g.omega_hat), target, 2.0 * TOL_OMEGA);
            CPG_ENSURE_NEAR(cpg_test_wrap_pi(log.phi_before[log.n - 1]), 0.0, 1e-3);
            fixed[3 * a + b] = D(g.omega_hat);
        }
    }
    for (int i = 1; i < 9; ++i)
        CPG_ENSURE_NEAR(fixed[i], fixed[0], 2.0 * TOL_OMEGA);
    printf("     fixed point %.6f rad/s = pi / %.4f s for K in {0.2, 0.5, 0.8}, omega0 in "
           "{4.78, 4.19, 12}\n",
           fixed[0], T_TICKS * DT);
    return 0;
}

/* Table II: at a heel strike of leg s, both joints of s go to phase 0 and the
 * other leg's to pi, exactly; cpg_gait_heel_strike does not advance time. */
static int test_gait_phase_reset(void)
{
    cpg_gait_def d = cpg_gait_default_def();
    cpg_gait g;
    if (init_gait(&g, &d))
        return 1;
    bool c[2] = {false, false};
    for (int s = 0; s < 12; ++s)
    {
        const int leg = s % 2;
        for (int k = 0; k < 300 + 37 * s; ++k)
            CPG_ENSURE_OK(cpg_gait_step(&g, c, S(DT), NULL));
        cpg_gait_event ev;
        const cpg_scalar before = g.osc[leg == 0 ? CPG_JOINT_L_HIP : CPG_JOINT_R_HIP].phi;
        CPG_ENSURE_OK(cpg_gait_heel_strike(&g, leg, &ev));
        CPG_ENSURE(ev.heel_strike == leg && ev.phi_before == before);
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        {
            const int jleg = j < CPG_JOINT_R_HIP ? CPG_LEG_LEFT : CPG_LEG_RIGHT;
            CPG_ENSURE(g.osc[j].phi == (jleg == leg ? S(0.0) : CPG_PI));
            CPG_ENSURE(g.osc[j].omega == g.omega_hat);
        }
        CPG_ENSURE(g.stance_leg == leg && g.steps == (uint32_t)(s + 1) && g.t_since_strike == 0);
    }
    return 0;
}

/* A chattering contact signal (2-6 bounces within 19 ms of every touchdown)
 * gives exactly one heel strike per step, with the true step time. Without
 * the refractory time and alternation (paper-literal detection) the same
 * signal gives spurious strikes, so the chatter is real. */
static int test_gait_chatter(void)
{
    enum
    {
        N = 40
    };
    int ticks[N];
    for (int i = 0; i < N; ++i)
        ticks[i] = 380 + (i * 7) % 50;
    cpg_gait_def d = cpg_gait_default_def();
    cpg_gait g;
    if (init_gait(&g, &d))
        return 1;
    static walk_log log;
    log.n = 0;
    lcg_state = 2024u;
    if (walk(&g, ticks, N, CPG_LEG_RIGHT, true, &log))
        return 1;
    CPG_ENSURE(log.n == N);
    for (int n = 0; n < N; ++n)
    {
        CPG_ENSURE(log.leg[n] == (1 + n) % 2);
        if (n > 0)
            CPG_ENSURE(log.t_step[n] == ticks[n - 1] * DT);
    }
    d.refractory_s = S(0.0);
    d.min_swing_s = S(0.0);
    d.alternate = false;
    if (init_gait(&g, &d))
        return 1;
    log.n = 0;
    lcg_state = 2024u;
    if (walk(&g, ticks, N, CPG_LEG_RIGHT, true, &log))
        return 1;
    CPG_ENSURE(log.n >= 3 * N);
    return 0;
}

/* Refractory time: a touchdown of the swing foot sooner than refractory_s
 * after a strike is ignored; one after it is a strike. With alternate = true
 * a touchdown of the stance foot is never a strike. */
static int test_gait_refractory(void)
{
    cpg_gait_def d = cpg_gait_default_def(); /* refractory 0.1 s */
    cpg_gait g;
    if (init_gait(&g, &d))
        return 1;
    cpg_gait_event ev;
    bool c[2] = {true, false}; /* left touches down: first strike */
    CPG_ENSURE_OK(cpg_gait_step(&g, c, S(DT), &ev));
    CPG_ENSURE(ev.heel_strike == CPG_LEG_LEFT);
    int strikes = 0, at = -1;
    for (int k = 1; k < 300; ++k)
    {
        /* right (swing) foot taps at 50 ticks (49 ms): too soon; the left
         * (stance) foot lifts and retouches at 110 ticks (107 ms): not the
         * swing foot; right touches down at 120 ticks (117 ms): a strike */
        c[CPG_LEG_RIGHT] = (k >= 50 && k < 55) || k >= 120;
        c[CPG_LEG_LEFT] = !(k >= 100 && k < 110);
        CPG_ENSURE_OK(cpg_gait_step(&g, c, S(DT), &ev));
        if (ev.heel_strike != CPG_LEG_NONE)
        {
            ++strikes;
            at = k;
            CPG_ENSURE(ev.heel_strike == CPG_LEG_RIGHT);
            CPG_ENSURE(ev.t_step == S(120 * DT));
        }
    }
    CPG_ENSURE(strikes == 1 && at == 120);
    return 0;
}

/* Lift-off bounce: the trailing foot lifts 140 ticks after a strike, touches
 * again for one tick 10 ticks later and lifts for good; that touchdown comes
 * 150 ticks (146 ms) after the strike, past the refractory time, but after
 * only 10 ms in the air, so with min_swing_s = 0.03 s it is not a heel strike; the real
 * touchdown at 300 ticks is. With min_swing_s = 0 the bounce is taken as the
 * strike (the failure mode the field exists for). */
static int test_gait_liftoff_bounce(void)
{
    const double min_swing[2] = {0.03, 0.0};
    const int first_strike_at[2] = {300, 150};
    for (int v = 0; v < 2; ++v)
    {
        cpg_gait_def d = cpg_gait_default_def();
        d.min_swing_s = S(min_swing[v]);
        cpg_gait g;
        if (init_gait(&g, &d))
            return 1;
        cpg_gait_event ev;
        bool c[2] = {true, true}; /* left strikes, right still down */
        CPG_ENSURE_OK(cpg_gait_step(&g, c, S(DT), &ev));
        CPG_ENSURE(ev.heel_strike == CPG_LEG_LEFT);
        int at = -1;
        for (int k = 1; k < 400 && at < 0; ++k)
        {
            c[CPG_LEG_RIGHT] = k < 140 || k == 150 || k >= 300;
            CPG_ENSURE_OK(cpg_gait_step(&g, c, S(DT), &ev));
            if (ev.heel_strike != CPG_LEG_NONE)
            {
                CPG_ENSURE(ev.heel_strike == CPG_LEG_RIGHT);
                at = k;
            }
        }
        CPG_ENSURE(at == first_strike_at[v]);
    }
    return 0;
}

/* Clamps of omega_meas: relative to omega_hat (meas_ratio_max) and absolute
 * (omega_min, omega_max), against hand computation. */
static int test_gait_clamps(void)
{
    struct
    {
        double ratio, t_step, expect;
    } cases[] = {
        {2.0, 0.15, 2.0 * 4.78}, /* pi/0.15 = 20.9 > 9.56 */
        {2.0, 3.0, 4.78 / 2.0},  /* pi/3 = 1.05 < 2.39: a missed strike */
        {2.0, 0.5, 3.141592653589793 / 0.5},
        {0.0, 0.05, 40.0}, /* pi/0.05 = 62.8 > omega_max */
        {0.0, 5.0, 1.0},   /* pi/5 = 0.63 < omega_min */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i)
    {
        cpg_gait_def d = cpg_gait_default_def();
        d.meas_ratio_max = S(cases[i].ratio);
        d.refractory_s = S(0.0);
        d.K = S(1.0);
        cpg_gait g;
        if (init_gait(&g, &d))
            return 1;
        cpg_gait_event ev;
        CPG_ENSURE_OK(cpg_gait_heel_strike(&g, CPG_LEG_LEFT, &ev));
        bool c[2] = {false, false};
        const int n = (int)(cases[i].t_step / DT + 0.5);
        for (int k = 0; k < n; ++k)
            CPG_ENSURE_OK(cpg_gait_step(&g, c, S(DT), NULL));
        CPG_ENSURE_OK(cpg_gait_heel_strike(&g, CPG_LEG_RIGHT, &ev));
        CPG_ENSURE_NEAR(D(ev.t_step), n * DT, 0.0);
        CPG_ENSURE_NEAR(D(ev.omega_meas), cases[i].expect, 1e-3);
        CPG_ENSURE_NEAR(D(g.omega_hat), D(ev.omega_meas), TOL_OMEGA); /* K = 1 */
    }
    return 0;
}

/* Paper-literal mode (refractory 0, no ratio clamp, any touchdown strikes, wide
 * bounds): omega_hat follows eq (19)-(20) exactly; compared with golden.py for
 * varying step times and K in {0.2, 0.5, 0.8}. */
static int test_gait_paper_literal_golden(void)
{
    static double buf[256];
    long n = cpg_test_read("eq19.csv", buf, 256);
    CPG_ENSURE(n > 3); /* n_steps ticks, then 3 rows of K and n_steps values */
    const int n_steps = (int)(n - 3) / 4;
    CPG_ENSURE(n == n_steps + 3 * (n_steps + 1));
    int ticks[64];
    for (int i = 0; i < n_steps; ++i)
        ticks[i] = (int)buf[i];
    for (int r = 0; r < 3; ++r)
    {
        const double *row = buf + n_steps + r * (n_steps + 1);
        cpg_gait_def d = cpg_gait_default_def();
        d.K = S(row[0]);
        d.refractory_s = S(0.0);
        d.min_swing_s = S(0.0);
        d.meas_ratio_max = S(0.0);
        d.alternate = false;
        d.omega_min = S(0.01);
        d.omega_max = S(1000.0);
        cpg_gait g;
        if (init_gait(&g, &d))
            return 1;
        /* the strike that starts step i comes at its first tick; one more
         * strike closes the last step */
        int t2[65];
        memcpy(t2, ticks, sizeof(int) * (size_t)n_steps);
        t2[n_steps] = 10;
        static walk_log log;
        log.n = 0;
        if (walk(&g, t2, n_steps + 1, CPG_LEG_LEFT, false, &log))
            return 1;
        CPG_ENSURE(log.n == n_steps + 1);
        for (int i = 0; i < n_steps; ++i)
        {
            CPG_ENSURE(log.t_step[i + 1] == ticks[i] * DT);
            /* golden used omega0 = 4.78 exactly; float's 4.78 is 2e-7 off */
            CPG_ENSURE_NEAR(log.omega_hat[i + 1], row[1 + i], TOL_OMEGA + 2e-7);
        }
    }
    /* any touchdown strikes in this mode: the same foot twice in a row */
    cpg_gait_def d = cpg_gait_default_def();
    d.refractory_s = S(0.0);
    d.alternate = false;
    cpg_gait g;
    if (init_gait(&g, &d))
        return 1;
    cpg_gait_event ev;
    int strikes = 0;
    for (int k = 0; k < 1000; ++k)
    {
        bool c[2] = {(k % 400) < 100, false};
        CPG_ENSURE_OK(cpg_gait_step(&g, c, S(DT), &ev));
        strikes += ev.heel_strike == CPG_LEG_LEFT;
    }
    CPG_ENSURE(strikes == 3);
    d.alternate = true;
    if (init_gait(&g, &d))
        return 1;
    strikes = 0;
    for (int k = 0; k < 1000; ++k)
    {
        bool c[2] = {(k % 400) < 100, false};
        CPG_ENSURE_OK(cpg_gait_step(&g, c, S(DT), &ev));
        strikes += ev.heel_strike == CPG_LEG_LEFT;
    }
    CPG_ENSURE(strikes == 1);
    return 0;
}

/* adapt = false: strikes reset phases but omega_hat stays; set_omega sets
 * the shared estimate of all four oscillators. */
static int test_gait_no_adapt_and_set_omega(void)
{
    cpg_gait_def d = cpg_gait_default_def();
    d.adapt = false;
    cpg_gait g;
    if (init_gait(&g, &d))
        return 1;
    int ticks[6] = {300, 350, 400, 450, 300, 300};
    static walk_log log;
    log.n = 0;
    if (walk(&g, ticks, 6, CPG_LEG_LEFT, false, &log))
        return 1;
    CPG_ENSURE(log.n == 6 && g.omega_hat == d.omega0);
    CPG_ENSURE_OK(cpg_gait_set_omega(&g, S(7.5)));
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        CPG_ENSURE(g.osc[j].omega == S(7.5));
    CPG_ENSURE(g.omega_hat == S(7.5));
    cpg_gait_reset(&g);
    CPG_ENSURE(g.omega_hat == d.omega0 && g.steps == 0 && g.stance_leg == CPG_LEG_NONE);
    return 0;
}

static int test_gait_bad_inputs(void)
{
    cpg_gait_def d = cpg_gait_default_def();
    cpg_gait g;
    if (init_gait(&g, &d))
        return 1;
    int ticks[3] = {400, 400, 400};
    static walk_log log;
    log.n = 0;
    if (walk(&g, ticks, 3, CPG_LEG_LEFT, false, &log))
        return 1;
    const size_t sz = sizeof g;
    bool c[2] = {false, false};
    cpg_gait_event ev;

    /* a heel-strike interval of zero: two strikes at the same instant */
    CPG_ENSURE_OK(cpg_gait_heel_strike(&g, CPG_LEG_LEFT, &ev));
    CPG_ENSURE_UNCHANGED(&g, sz, cpg_gait_heel_strike(&g, CPG_LEG_RIGHT, &ev), CPG_ERR_NUMERIC);
    CPG_ENSURE_UNCHANGED(&g, sz, cpg_gait_heel_strike(&g, CPG_LEG_LEFT, NULL), CPG_ERR_NUMERIC);
    CPG_ENSURE_OK(cpg_gait_step(&g, c, S(DT), &ev));

    CPG_ENSURE_PROGRAMMER_ERROR(&g, sz, cpg_gait_init(NULL, &d), CPG_ERR_ARG);
    CPG_ENSURE_PROGRAMMER_ERROR(&g, sz, cpg_gait_init(&g, NULL), CPG_ERR_ARG);
    cpg_gait_def bad = d;
    bad.internal_cookie = 0;
    CPG_ENSURE_PROGRAMMER_ERROR(&g, sz, cpg_gait_init(&g, &bad), CPG_ERR_ARG);
    struct
    {
        cpg_scalar *field;
        double value;
    } range[] = {
        {&bad.omega0, 0.0},
        {&bad.omega0, -4.0},
        {&bad.K, -0.1},
        {&bad.K, 1.5},
        {&bad.r0, -1.0},
        {&bad.mu, 0.0},
        {&bad.refractory_s, -0.01},
        {&bad.meas_ratio_max, 0.5},
        {&bad.meas_ratio_max, 1.0},
        {&bad.meas_ratio_max, -2.0},
        {&bad.omega_min, 0.0},
        {&bad.omega_max, 1.0},
    };
    for (size_t i = 0; i < sizeof range / sizeof range[0]; ++i)
    {
        bad = d;
        *range[i].field = S(range[i].value);
        CPG_ENSURE_UNCHANGED(&g, sz, cpg_gait_init(&g, &bad), CPG_ERR_ARG);
    }
    CPG_ENSURE_PROGRAMMER_ERROR(&g, sz, cpg_gait_step(NULL, c, S(DT), &ev), CPG_ERR_ARG);
    CPG_ENSURE_PROGRAMMER_ERROR(&g, sz, cpg_gait_step(&g, NULL, S(DT), &ev), CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&g, sz, cpg_gait_step(&g, c, S(0.0), &ev), CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&g, sz, cpg_gait_step(&g, c, S(-DT), &ev), CPG_ERR_ARG);
    CPG_ENSURE_PROGRAMMER_ERROR(&g, sz, cpg_gait_heel_strike(NULL, 0, &ev), CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&g, sz, cpg_gait_heel_strike(&g, 2, &ev), CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&g, sz, cpg_gait_heel_strike(&g, CPG_LEG_NONE, &ev), CPG_ERR_ARG);
    CPG_ENSURE_PROGRAMMER_ERROR(&g, sz, cpg_gait_set_omega(NULL, S(5.0)), CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&g, sz, cpg_gait_set_omega(&g, S(0.0)), CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(&g, sz, cpg_gait_set_omega(&g, S(-1.0)), CPG_ERR_ARG);
    cpg_gait_reset(NULL); /* must not crash */
#if CPG_TEST_HAS_NAN
    const cpg_scalar nan = cpg_test_nan(), inf = cpg_test_inf();
    cpg_scalar *fields[] = {
        &bad.omega0,         &bad.K,         &bad.r0,       &bad.mu, &bad.refractory_s,
        &bad.meas_ratio_max, &bad.omega_min, &bad.omega_max};
    for (size_t i = 0; i < sizeof fields / sizeof fields[0]; ++i)
    {
        bad = d;
        *fields[i] = (i % 2) ? inf : nan;
        CPG_ENSURE_UNCHANGED(&g, sz, cpg_gait_init(&g, &bad), CPG_ERR_NUMERIC);
    }
    CPG_ENSURE_UNCHANGED(&g, sz, cpg_gait_step(&g, c, nan, &ev), CPG_ERR_NUMERIC);
    CPG_ENSURE_UNCHANGED(&g, sz, cpg_gait_step(&g, c, inf, &ev), CPG_ERR_NUMERIC);
    CPG_ENSURE_UNCHANGED(&g, sz, cpg_gait_set_omega(&g, nan), CPG_ERR_NUMERIC);
#endif
    CPG_ENSURE_OK(cpg_gait_step(&g, c, S(DT), &ev));
    return 0;
}

/* cpg_gait_start and cpg_gait_shift_phase (the controller changes
 * the gait only through these): the start is a heel strike that takes the
 * current contacts as history; a shift moves every phase by the same amount,
 * wrapped, and is refused beyond +-pi with the network unchanged. */
static int test_gait_start_and_shift(void)
{
    cpg_gait g;
    cpg_gait_def d = cpg_gait_default_def();
    CPG_ENSURE_OK(cpg_gait_init(&g, &d));
    const bool both[2] = {true, true};
    cpg_gait_event ev;
    CPG_ENSURE_OK(cpg_gait_start(&g, CPG_LEG_RIGHT, both, &ev));
    cpg_gait twin = g;
    CPG_ENSURE_OK(cpg_gait_step(&twin, both, S(DT), NULL));
    CPG_ENSURE_OK(cpg_gait_heel_strike(&twin, CPG_LEG_LEFT, NULL)); /* no event wanted */
    CPG_ENSURE(twin.stance_leg == CPG_LEG_LEFT);
    CPG_ENSURE(ev.heel_strike == CPG_LEG_RIGHT && g.stance_leg == CPG_LEG_RIGHT && g.steps == 1);
    CPG_ENSURE(g.contact_prev[0] && g.contact_prev[1]);
    CPG_ENSURE(D(g.osc[CPG_JOINT_R_HIP].phi) == 0.0);
    CPG_ENSURE_OK(cpg_gait_shift_phase(&g, S(-0.5)));
    CPG_ENSURE_NEAR(D(g.osc[CPG_JOINT_R_KNEE].phi), 2.0 * 3.141592653589793 - 0.5, 2e-5);
    CPG_ENSURE_NEAR(D(g.osc[CPG_JOINT_L_HIP].phi), 3.141592653589793 - 0.5, 2e-5);
    cpg_gait before = g;
    CPG_ENSURE_STATUS(cpg_gait_shift_phase(&g, S(3.5)), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_gait_start(&g, 2, both, &ev), CPG_ERR_ARG);
#if CPG_TEST_HAS_NAN
    CPG_ENSURE_STATUS(cpg_gait_shift_phase(&g, cpg_test_nan()), CPG_ERR_NUMERIC);
#endif
    CPG_ENSURE(memcmp(&before, &g, sizeof g) == 0);
    const long a0 = cpg_test_asserts;
    CPG_ENSURE_STATUS(cpg_gait_start(NULL, 0, both, &ev), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_gait_start(&g, 0, NULL, &ev), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_gait_shift_phase(NULL, S(0.1)), CPG_ERR_ARG);
    CPG_ENSURE(cpg_test_asserts == a0 + 3);
    /* ranges: omega0 1001 rad/s, a swing time of 61 s, omega_max 1001 */
    d.omega0 = S(1001.0);
    CPG_ENSURE_STATUS(cpg_gait_init(&g, &d), CPG_ERR_ARG);
    d = cpg_gait_default_def();
    d.min_swing_s = S(61.0);
    CPG_ENSURE_STATUS(cpg_gait_init(&g, &d), CPG_ERR_ARG);
    d = cpg_gait_default_def();
    d.omega_max = S(1001.0);
    CPG_ENSURE_STATUS(cpg_gait_init(&g, &d), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_gait_set_omega(&before, S(1001.0)), CPG_ERR_ARG);
    /* an exact step in microseconds, and one beyond CPG_DT_MAX */
    CPG_ENSURE_OK(cpg_gait_step_ts(&before, both, cpg_tstep_from_us(1000u), &ev));
    CPG_ENSURE_STATUS(cpg_gait_step_ts(&before, both, cpg_tstep_from_us(8000000u), &ev),
                      CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_gait_step(&before, both, S(8.0), &ev), CPG_ERR_ARG);
    return 0;
}

int main(int argc, char **argv)
{
    cpg_test_init(argc, argv);
    int cpg_failures = 0;
    CPG_RUN(test_gait_defaults);
    CPG_RUN(test_gait_start_and_shift);
    CPG_RUN(test_gait_eq19_convergence);
    CPG_RUN(test_gait_phase_reset);
    CPG_RUN(test_gait_chatter);
    CPG_RUN(test_gait_refractory);
    CPG_RUN(test_gait_liftoff_bounce);
    CPG_RUN(test_gait_clamps);
    CPG_RUN(test_gait_paper_literal_golden);
    CPG_RUN(test_gait_no_adapt_and_set_omega);
    CPG_RUN(test_gait_bad_inputs);
    return cpg_test_finish(cpg_failures);
}
