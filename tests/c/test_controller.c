// SPDX-License-Identifier: Apache-2.0
/* Tests of the controller tick (controller.h): walking output against the
 * learned pattern (sign convention, offset, amplitude), the PD torques, the
 * start-up mode, sensor validation with the state unchanged, the fault mode,
 * on-line learning, and determinism. Weights come from a batch fit of the
 * synthetic gait demo (cpg_demo.h). */
#include "cpg_demo.h"
#include "cpg_test.h"

#define NB 25
#define DT (1.0 / 1024.0) /* exact in float and Q16.16 [s] */
#define T_TICKS 396       /* synthetic step time 0.387 s (paper's converged step) */

/* TOL_TAU: PD torque against the hand computation, as in test_pd.c.
 * TOL_LSB: one rounding of an angle (float: 1e-6 rad covers a few ulp near 1;
 * Q16.16: one LSB, 1.5e-5 rad). TOL_DERIV: a velocity through a few roundings
 * (table cos, a product and a division by T: float 1e-5, Q16.16 4 LSB). */
#if defined(CPG_FIXED_POINT)
#define TOL_TAU 2e-4
#define TOL_LSB 1.6e-5
#define TOL_DERIV 6e-5
#else
#define TOL_TAU 2e-6
#define TOL_LSB 1e-6
#define TOL_DERIV 1e-5
#endif

static cpg_scalar storage[CPG_CONTROLLER_STORAGE_LEN(NB, 1)];
static cpg_scalar w_fit[CPG_TYPE_COUNT][2 * NB];
static cpg_scalar lwr_storage[CPG_LWR_STORAGE_LEN(NB, 1)];

/* Batch-fit the hip and knee demos (human convention, r = 1, y_m = mean). */
static int fit_weights(void)
{
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
    {
        cpg_lwr lwr;
        cpg_lwr_def ld = cpg_lwr_default_def();
        CPG_ENSURE_OK(cpg_lwr_init(&lwr, &ld, lwr_storage, CPG_LWR_STORAGE_LEN(NB, 1)));
        cpg_scalar z0;
        CPG_ENSURE_OK(cpg_demo_teach(&lwr, cpg_dmp_default_def(), t, 0, &z0));
        CPG_ENSURE_OK(cpg_lwr_get_weights(&lwr, w_fit[t], 2 * NB));
    }
    return 0;
}

static cpg_controller_def walk_def(bool learn)
{
    cpg_controller_def d = cpg_controller_default_def();
    d.weights[CPG_TYPE_HIP] = w_fit[CPG_TYPE_HIP];
    d.weights[CPG_TYPE_KNEE] = w_fit[CPG_TYPE_KNEE];
    d.startup_duration = S(0.0);
    d.lwr.learn = learn;
    d.gait.omega0 = S(3.141592653589793 / (T_TICKS * DT));
    return d;
}

static int type_of(int j)
{
    return (j == CPG_JOINT_L_HIP || j == CPG_JOINT_R_HIP) ? CPG_TYPE_HIP : CPG_TYPE_KNEE;
}

/* Contacts of synthetic walking: left strikes at tick 0, right at T, ...; the
 * trailing foot lifts at 30 % of the step. */
static void contacts(long tick, bool *c)
{
    const long step = tick / T_TICKS, k = tick % T_TICKS;
    const int strike = (int)(step % 2);
    c[strike] = true;
    c[1 - strike] = step > 0 && k < (3 * T_TICKS) / 10;
}

static int test_controller_defaults(void)
{
    cpg_controller_def d = cpg_controller_default_def();
    CPG_ENSURE(d.lwr.n_basis == 25 && !d.lwr.learn);
    CPG_ENSURE(d.weights[0] == NULL && d.weights[1] == NULL);
    CPG_ENSURE_NEAR(D(d.dmp[CPG_TYPE_HIP].y_m), 0.0, 0.0); /* Table II */
    CPG_ENSURE_NEAR(D(d.dmp[CPG_TYPE_KNEE].y_m), 0.35, 2e-5);
    CPG_ENSURE_NEAR(D(d.gait.r0), 0.7, 2e-5);
    CPG_ENSURE(d.sign[CPG_TYPE_HIP] == S(-1.0) && d.sign[CPG_TYPE_KNEE] == S(1.0)); /* fn 3 */
    CPG_ENSURE_NEAR(D(d.pd[CPG_TYPE_HIP].kp), 8.0, 0.0);
    CPG_ENSURE_NEAR(D(d.pd[CPG_TYPE_KNEE].kp), 6.0, 0.0);
    CPG_ENSURE_NEAR(D(d.pd[CPG_TYPE_KNEE].kd), 0.05, 2e-5);
    CPG_ENSURE_NEAR(D(d.startup_duration), 0.5, 0.0);
    CPG_ENSURE(d.startup_leg == CPG_LEG_LEFT);
    /* hip regressor: weights, centre cos/sin, P_k (7 N); knee: weights, P_k (5 N), its
     * centre tables are the hip's (cpg_lwr_init_shared) */
    CPG_ENSURE(cpg_controller_storage_len(25, true) == 12u * 25u);
    CPG_ENSURE(cpg_controller_storage_len(25, false) == CPG_CONTROLLER_STORAGE_LEN(25, 0));
    CPG_ENSURE(cpg_controller_storage_len(1, false) == 0);
    cpg_controller ctl;
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, CPG_CONTROLLER_STORAGE_LEN(25, 0)));
    CPG_ENSURE(ctl.mode == CPG_MODE_STARTUP);
    return 0;
}

/* Walk mode with synthetic contacts at the controller's own frequency:
 * q_des = sign * y and qd_des = sign * ydot of each joint's DMP, exactly; the
 * torque is the PD law of Table II on those; and after two steps q_des
 * follows the learned pattern scaled per docs/paper.md 1.3:
 *   knee  0.35 + 0.7 (demo(phi) - mean),  hip  -(0.0 + 0.7 (demo(phi) - mean)).
 * Tolerance 6 mrad: 0.7 times the reproduction error (< 3 mrad max, see
 * test_dmp) plus the Euler difference between the teaching phase step
 * (5.2 mrad) and this one (7.9 mrad), bounded by 2 mrad in test_dmp's time
 * scaling check, plus up to half a phase step of the phase at which the DMP
 * output is sampled (0.7 * |dy/dphi| * 4 mrad < 2 mrad). */
static int test_controller_walk_follows_pattern(void)
{
    cpg_controller_def d = walk_def(false);
    cpg_controller ctl;
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    CPG_ENSURE(ctl.mode == CPG_MODE_WALK);
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output out;
    double max_dev[CPG_TYPE_COUNT] = {0.0, 0.0};
    int strikes = 0;
    for (long i = 0; i < 6 * T_TICKS; ++i)
    {
        contacts(i, in.contact);
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        {
            in.q[j] = S(0.1 * sin(0.01 * (double)i + j));
            in.qd[j] = S(0.5 * cos(0.02 * (double)i - j));
        }
        CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
        CPG_ENSURE(out.mode == CPG_MODE_WALK);
        if (out.heel_strike != CPG_LEG_NONE)
        {
            CPG_ENSURE(out.heel_strike == strikes % 2);
            ++strikes;
        }
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        {
            const int t = type_of(j);
            const double sign = D(d.sign[t]);
            CPG_ENSURE(out.q_des[j] == cpg_mul(d.sign[t], ctl.dmp[j].y));
            CPG_ENSURE(out.qd_des[j] == cpg_mul(d.sign[t], ctl.dmp[j].ydot));
            CPG_ENSURE(out.phi[j] == ctl.gait.osc[j].phi);
            const double kp = D(d.pd[t].kp), kd = D(d.pd[t].kd), lim = D(d.pd[t].tau_max);
            double u = kp * (D(out.q_des[j]) - D(in.q[j])) + kd * (D(out.qd_des[j]) - D(in.qd[j]));
            u = fmax(-lim, fmin(lim, u));
            CPG_ENSURE_NEAR(D(out.torque[j]), u, TOL_TAU);
            if (i >= 2 * T_TICKS)
            {
                /* the DMP stepped with the phase after this tick's oscillator step,
                 * so its output belongs to one phase step later */
                const double phi = D(out.phi[j]) + D(out.omega_hat) * DT;
                const double y_m = D(d.dmp[t].y_m), r0 = D(d.gait.r0);
                const double expect =
                    sign * (y_m + r0 * (cpg_demo_value(t, phi) - cpg_demo_mean(t)));
                max_dev[t] = fmax(max_dev[t], fabs(D(out.q_des[j]) - expect));
            }
        }
        CPG_ENSURE(out.omega_hat == ctl.gait.omega_hat && out.steps == ctl.gait.steps);
    }
    printf("     max |q_des - pattern|: hip %.3g, knee %.3g rad; %d strikes\n", max_dev[0],
           max_dev[1], strikes);
    CPG_ENSURE(strikes == 6);
    CPG_ENSURE(max_dev[CPG_TYPE_HIP] < 6e-3 && max_dev[CPG_TYPE_KNEE] < 6e-3);
    /* the step time matched omega0 = pi/T: omega_hat stayed put */
    CPG_ENSURE_NEAR(D(out.omega_hat), D(d.gait.omega0), 1e-3);
    return 0;
}

/* Start-up: a minimum-jerk move from the first measured posture to the
 * heel-strike posture; the CPG takes over (WALK, heel strike of the leading
 * leg) at the leading foot's touchdown after it has been lifted, or at
 * startup_duration + startup_timeout if it never lifts. */
static int test_controller_startup(void)
{
    cpg_controller_def d = walk_def(false);
    d.startup_duration = S(0.5);
    cpg_controller ctl;
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    CPG_ENSURE(ctl.mode == CPG_MODE_STARTUP);
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    const double q0[CPG_JOINT_COUNT] = {0.05, 0.1, -0.05, 0.2};
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        in.q[j] = S(q0[j]);
    cpg_output out;
    int switched = -1;
    for (int i = 0; i < 600 && switched < 0; ++i)
    {
        in.contact[CPG_LEG_LEFT] = !(i >= 100 && i < 300); /* lift at 0.1 s, down at 0.29 s */
        in.contact[CPG_LEG_RIGHT] = true;
        CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
        if (i == 0)
            for (int j = 0; j < CPG_JOINT_COUNT; ++j)
            {
                CPG_ENSURE_NEAR(D(out.q_des[j]), q0[j], TOL_LSB); /* starts where it stands */
                /* minimum jerk starts at rest; the leading knee's lift bump
                 * lift sin(pi s) starts with velocity lift pi / T */
                const double v0 = j == CPG_JOINT_L_KNEE ? 0.4 * 3.141592653589793 / 0.5 : 0.0;
                CPG_ENSURE_NEAR(D(out.qd_des[j]), v0, TOL_DERIV);
            }
        if (out.mode == CPG_MODE_WALK)
        {
            switched = i;
            CPG_ENSURE(out.heel_strike == CPG_LEG_LEFT && out.steps == 1);
            CPG_ENSURE(ctl.gait.stance_leg == CPG_LEG_LEFT);
            /* reset to 0 / pi, then advanced by this tick */
            const double step = D(out.omega_hat) * DT;
            CPG_ENSURE_NEAR(D(out.phi[CPG_JOINT_L_HIP]), step, TOL_LSB);
            CPG_ENSURE_NEAR(D(out.phi[CPG_JOINT_R_KNEE]), 3.141592653589793 + step, 2.0 * TOL_LSB);
        }
        else
        {
            CPG_ENSURE(out.mode == CPG_MODE_STARTUP && out.heel_strike == CPG_LEG_NONE);
            CPG_ENSURE(out.steps == 0);
        }
    }
    CPG_ENSURE(switched == 300);

    /* timeout: the leading foot never lifts; the move ends at 0.5 s on the
     * heel-strike posture, the CPG starts at 0.5 + 0.5 s */
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    in.contact[0] = in.contact[1] = true;
    switched = -1;
    for (int i = 0; i < 1200 && switched < 0; ++i) /* 1.17 s */
    {
        CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
        if (out.mode == CPG_MODE_WALK)
            switched = i;
        else if (i >= 514) /* the move has ended at 0.5 s = 512 ticks (skip the boundary) */
            for (int j = 0; j < CPG_JOINT_COUNT; ++j)
            {
                const int t = type_of(j);
                const int ph = j < CPG_JOINT_R_HIP ? 0 : 1; /* left leads: left at phase 0 */
                CPG_ENSURE_NEAR(D(out.q_des[j]), D(cpg_mul(d.sign[t], ctl.cycle_y[t][ph])),
                                TOL_DERIV);
                CPG_ENSURE_NEAR(D(out.qd_des[j]), 0.0, TOL_DERIV);
            }
    }
    CPG_ENSURE(switched == 1024); /* 0.5 + 0.5 s, exact at dt = 1/1024 s */
    return 0;
}

/* A touchdown of the leading foot before half the start-up duration does not
 * end the start-up (controller.h: it ends at the first touchdown after T/2):
 * with the foot lifted at 0.05 s and down again at 0.1 s, the CPG takes over
 * on the first tick at T/2 = 0.25 s (tick 256 at dt = 1/1024 s), the foot
 * still down, not at the touchdown and not at the timeout (1 s). */
static int test_controller_startup_early_touchdown(void)
{
    cpg_controller_def d = walk_def(false);
    d.startup_duration = S(0.5);
    cpg_controller ctl;
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output out;
    int switched = -1;
    for (int i = 0; i < 1100 && switched < 0; ++i)
    {
        in.contact[CPG_LEG_LEFT] = !(i >= 51 && i < 102);
        in.contact[CPG_LEG_RIGHT] = true;
        CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
        if (out.mode == CPG_MODE_WALK)
        {
            switched = i;
            CPG_ENSURE(out.heel_strike == CPG_LEG_LEFT && out.steps == 1);
        }
    }
    CPG_ENSURE(switched == 256);
    return 0;
}

/* Sensor validation: NaN/inf, angles beyond q_limit, bad dt, NULL: an error
 * status, zero torques, and the controller (and its storage) unchanged. */
static unsigned char snap[sizeof(cpg_controller) + sizeof storage];
static void take(const cpg_controller *c)
{
    memcpy(snap, c, sizeof *c);
    memcpy(snap + sizeof *c, storage, sizeof storage);
}
static int same(const cpg_controller *c)
{
    return memcmp(snap, c, sizeof *c) == 0 &&
           memcmp(snap + sizeof *c, storage, sizeof storage) == 0;
}
#define ENSURE_CTL_UNCHANGED(call, st)                                                             \
    do                                                                                             \
    {                                                                                              \
        take(&ctl);                                                                                \
        CPG_ENSURE_STATUS(call, st);                                                               \
        CPG_ENSURE(same(&ctl));                                                                    \
    } while (0)

static int zero_torques(const cpg_output *out)
{
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        if (out->torque[j] != S(0.0))
            return 0;
    return 1;
}

static int test_controller_bad_sensors(void)
{
    cpg_controller_def d = walk_def(true);
    cpg_controller ctl;
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output out;
    for (long i = 0; i < 500; ++i)
    {
        contacts(i, in.contact);
        in.q[1] = S(0.3);
        CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
    }
    CPG_ENSURE(!zero_torques(&out));
    const cpg_sensors good = in;
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
    {
        in = good;
        in.q[j] = S(7.0); /* beyond q_limit = 2 pi */
        ENSURE_CTL_UNCHANGED(cpg_controller_tick(&ctl, &in, S(DT), &out), CPG_ERR_ARG);
        CPG_ENSURE(zero_torques(&out) && out.mode == CPG_MODE_WALK);
        in.q[j] = S(-7.0);
        ENSURE_CTL_UNCHANGED(cpg_controller_tick(&ctl, &in, S(DT), &out), CPG_ERR_ARG);
        CPG_ENSURE(zero_torques(&out));
        in = good;
        in.qd[j] = S(j % 2 ? 40000.0 : -40000.0); /* beyond CPG_VALUE_MAX, both builds */
        ENSURE_CTL_UNCHANGED(cpg_controller_tick(&ctl, &in, S(DT), &out), CPG_ERR_ARG);
        CPG_ENSURE(zero_torques(&out));
#if CPG_TEST_HAS_NAN
        in = good;
        in.q[j] = cpg_test_nan();
        ENSURE_CTL_UNCHANGED(cpg_controller_tick(&ctl, &in, S(DT), &out), CPG_ERR_NUMERIC);
        CPG_ENSURE(zero_torques(&out));
        in = good;
        in.qd[j] = cpg_test_inf();
        ENSURE_CTL_UNCHANGED(cpg_controller_tick(&ctl, &in, S(DT), &out), CPG_ERR_NUMERIC);
        CPG_ENSURE(zero_torques(&out));
#endif
    }
    in = good;
    ENSURE_CTL_UNCHANGED(cpg_controller_tick(&ctl, &in, S(0.0), &out), CPG_ERR_ARG);
    CPG_ENSURE(zero_torques(&out));
    ENSURE_CTL_UNCHANGED(cpg_controller_tick(&ctl, &in, S(-DT), &out), CPG_ERR_ARG);
    ENSURE_CTL_UNCHANGED(cpg_controller_tick(&ctl, &in, S(0.021), &out),
                         CPG_ERR_ARG); /* > dt_max */
#if CPG_TEST_HAS_NAN
    ENSURE_CTL_UNCHANGED(cpg_controller_tick(&ctl, &in, cpg_test_nan(), &out), CPG_ERR_NUMERIC);
#endif
    long a0 = cpg_test_asserts;
    ENSURE_CTL_UNCHANGED(cpg_controller_tick(NULL, &in, S(DT), &out), CPG_ERR_ARG);
    ENSURE_CTL_UNCHANGED(cpg_controller_tick(&ctl, NULL, S(DT), &out), CPG_ERR_ARG);
    ENSURE_CTL_UNCHANGED(cpg_controller_tick(&ctl, &in, S(DT), NULL), CPG_ERR_ARG);
    ENSURE_CTL_UNCHANGED(cpg_controller_run(NULL, &in, S(DT), 1, &out), CPG_ERR_ARG);
    ENSURE_CTL_UNCHANGED(cpg_controller_run(&ctl, NULL, S(DT), 1, &out), CPG_ERR_ARG);
    ENSURE_CTL_UNCHANGED(cpg_controller_run(&ctl, &in, S(DT), 1, NULL), CPG_ERR_ARG);
    CPG_ENSURE(cpg_test_asserts == a0 + 6);
    /* the first tick of a fresh controller is validated before it records the posture */
    cpg_controller fresh;
    CPG_ENSURE_OK(cpg_controller_init(&fresh, &d, storage, sizeof storage / sizeof storage[0]));
    in.q[0] = S(9.0);
    cpg_controller before = fresh;
    CPG_ENSURE_STATUS(cpg_controller_tick(&fresh, &in, S(DT), &out), CPG_ERR_ARG);
    CPG_ENSURE(memcmp(&before, &fresh, sizeof fresh) == 0);
    /* and the controller still runs after the errors */
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    CPG_ENSURE_OK(cpg_controller_tick(&ctl, &good, S(DT), &out));
    return 0;
}

/* Init and set_weights with bad arguments leave an initialised controller and
 * its storage unchanged. */
static int test_controller_bad_defs(void)
{
    cpg_controller_def d = walk_def(false);
    cpg_controller ctl;
    const size_t len = sizeof storage / sizeof storage[0];
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, len));
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output out;
    for (long i = 0; i < 100; ++i)
    {
        contacts(i, in.contact);
        CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
    }
    long a0 = cpg_test_asserts;
    ENSURE_CTL_UNCHANGED(cpg_controller_init(NULL, &d, storage, len), CPG_ERR_ARG);
    ENSURE_CTL_UNCHANGED(cpg_controller_init(&ctl, NULL, storage, len), CPG_ERR_ARG);
    ENSURE_CTL_UNCHANGED(cpg_controller_init(&ctl, &d, NULL, len), CPG_ERR_ARG);
    cpg_controller_def bad = d;
    bad.internal_cookie = 7;
    ENSURE_CTL_UNCHANGED(cpg_controller_init(&ctl, &bad, storage, len), CPG_ERR_ARG);
    CPG_ENSURE(cpg_test_asserts == a0 + 4);
    for (int k = 0; k < 35; ++k)
    {
        bad = d;
        switch (k)
        {
        case 28:
            bad.place_gain = S(-0.1);
            break;
        case 29:
            bad.place_gain = S(2.5);
            break;
        case 30:
            bad.place_speed = S(-0.1);
            break;
        case 31:
            bad.place_speed = S(11.0);
            break;
        case 32:
            bad.thigh_length = S(0.0);
            break;
        case 33:
            bad.place_filter = S(-0.01);
            break;
        case 34:
            bad.place_filter = S(1.5);
            break;
        case 25:
            bad.retract_angle = S(-0.01);
            break;
        case 26:
            bad.retract_angle = S(0.6);
            break;
        case 27:
            bad.retract_phase = S(6.3); /* > 2 pi */
            break;
        case 0:
            bad.sign[CPG_TYPE_HIP] = S(0.5);
            break;
        case 1:
            bad.sign[CPG_TYPE_KNEE] = S(0.0);
            break;
        case 2:
            bad.startup_leg = 2;
            break;
        case 3:
            bad.startup_duration = S(-0.1);
            break;
        case 4:
            bad.startup_timeout = S(-1.0);
            break;
        case 5:
            bad.q_limit = S(0.0);
            break;
        case 6:
            bad.dt_max = S(0.0);
            break;
        case 7:
            bad.lwr.n_basis = 1;
            break;
        case 8:
            bad.lwr.h = S(-1.0);
            break;
        case 9:
            bad.gait.K = S(2.0);
            break;
        case 10:
            bad.pd[CPG_TYPE_KNEE].kp = S(-6.0);
            break;
        case 11:
            bad.dmp[CPG_TYPE_HIP].alpha_z = S(0.0);
            break;
        case 12:
            bad.dmp[CPG_TYPE_KNEE].target = (cpg_dmp_target)9;
            break;
        case 14:
            bad.phase_coupling = S(-1.0);
            break;
        case 15:
            bad.phase_coupling = S(60.0); /* k_c dt_max = 1.2 > 1 */
            break;
        case 16:
            bad.phase_error_max = S(0.0);
            break;
        case 17:
            bad.phase_error_max = S(3.2); /* > pi */
            break;
        case 18:
            bad.level_gain = S(-0.1);
            break;
        case 19:
            bad.level_gain = S(1.5);
            break;
        case 20:
            bad.level_shank_ratio = S(0.0);
            break;
        case 21:
            bad.level_offset_max = S(0.6);
            break;
        case 22:
            bad.learn_every = 0; /* controller.h: 1, 2 or 4 */
            break;
        case 23:
            bad.learn_every = 3;
            break;
        case 24:
            bad.learn_every = 8;
            break;
        default: /* 13 */
            bad.gait.internal_cookie = 0;
            break;
        }
        take(&ctl);
        cpg_status s = cpg_controller_init(&ctl, &bad, storage, len);
        if (s != CPG_ERR_ARG || !same(&ctl))
        {
            fprintf(stderr, "bad def case %d: %s, %s\n", k, cpg_status_str(s),
                    same(&ctl) ? "unchanged" : "CHANGED");
            return 1;
        }
    }
    ENSURE_CTL_UNCHANGED(
        cpg_controller_init(&ctl, &d, storage, CPG_CONTROLLER_STORAGE_LEN(NB, 0) - 1),
        CPG_ERR_STORAGE);
#if CPG_TEST_HAS_NAN
    static cpg_scalar w_nan[2 * NB];
    memcpy(w_nan, w_fit[0], sizeof w_nan);
    w_nan[13] = cpg_test_nan();
    bad = d;
    bad.weights[CPG_TYPE_KNEE] = w_nan;
    ENSURE_CTL_UNCHANGED(cpg_controller_init(&ctl, &bad, storage, len), CPG_ERR_NUMERIC);
    bad = d;
    bad.q_limit = cpg_test_inf();
    ENSURE_CTL_UNCHANGED(cpg_controller_init(&ctl, &bad, storage, len), CPG_ERR_NUMERIC);
    bad = d;
    bad.phase_coupling = cpg_test_nan();
    ENSURE_CTL_UNCHANGED(cpg_controller_init(&ctl, &bad, storage, len), CPG_ERR_NUMERIC);
    bad = d;
    bad.phase_error_max = cpg_test_inf();
    ENSURE_CTL_UNCHANGED(cpg_controller_init(&ctl, &bad, storage, len), CPG_ERR_NUMERIC);
    bad = d;
    bad.level_gain = cpg_test_nan();
    ENSURE_CTL_UNCHANGED(cpg_controller_init(&ctl, &bad, storage, len), CPG_ERR_NUMERIC);
    ENSURE_CTL_UNCHANGED(cpg_controller_set_weights(&ctl, CPG_TYPE_HIP, w_nan, 2 * NB),
                         CPG_ERR_NUMERIC);
#endif
    a0 = cpg_test_asserts;
    ENSURE_CTL_UNCHANGED(cpg_controller_set_weights(NULL, CPG_TYPE_HIP, w_fit[0], 2 * NB),
                         CPG_ERR_ARG);
    ENSURE_CTL_UNCHANGED(cpg_controller_set_weights(&ctl, CPG_TYPE_HIP, NULL, 2 * NB), CPG_ERR_ARG);
    CPG_ENSURE(cpg_test_asserts == a0 + 2);
    ENSURE_CTL_UNCHANGED(cpg_controller_set_weights(&ctl, 2, w_fit[0], 2 * NB), CPG_ERR_ARG);
    ENSURE_CTL_UNCHANGED(cpg_controller_set_weights(&ctl, -1, w_fit[0], 2 * NB), CPG_ERR_ARG);
    ENSURE_CTL_UNCHANGED(cpg_controller_set_weights(&ctl, CPG_TYPE_KNEE, w_fit[1], 2 * NB - 1),
                         CPG_ERR_STORAGE);
    /* weights beyond +-CPG_LWR_WEIGHT_MAX (256 rad, lwr.h) are refused, the
     * largest accepted ones taken; neither the weights nor the stored cycle
     * change on a refusal (both builds) */
    static cpg_scalar w_huge[2 * NB], w_big[2 * NB];
    for (int i = 0; i < 2 * NB; ++i)
    {
        w_huge[i] = S(256.01);
        w_big[i] = CPG_LWR_WEIGHT_MAX;
    }
    ENSURE_CTL_UNCHANGED(cpg_controller_set_weights(&ctl, CPG_TYPE_KNEE, w_huge, 2 * NB),
                         CPG_ERR_ARG);
    for (int i = 1; i < 2 * NB; ++i)
        w_huge[i] = w_big[i];
    w_huge[0] = cpg_neg(S(256.01)); /* one weight beyond, on the other side */
    ENSURE_CTL_UNCHANGED(cpg_controller_set_weights(&ctl, CPG_TYPE_HIP, w_huge, 2 * NB),
                         CPG_ERR_ARG);
    CPG_ENSURE_OK(cpg_controller_set_weights(&ctl, CPG_TYPE_KNEE, w_big, 2 * NB));
    /* and init with the largest weights at r0 = 100 (a forcing term of
     * 100 * 256 sqrt 2 = 36204 leaves the range) fails
     * without touching the controller struct */
    bad = d;
    bad.gait.r0 = S(100.0);
    bad.weights[CPG_TYPE_HIP] = w_big;
    cpg_controller before = ctl;
    CPG_ENSURE_STATUS(cpg_controller_init(&ctl, &bad, storage, len), CPG_ERR_NUMERIC);
    CPG_ENSURE(memcmp(&before, &ctl, sizeof ctl) == 0);
    /* the same weights given later to a controller at r0 = 100: the limit-cycle
     * pre-run of set_weights fails, nothing changes */
    bad.weights[CPG_TYPE_HIP] = d.weights[CPG_TYPE_HIP];
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &bad, storage, len));
    ENSURE_CTL_UNCHANGED(cpg_controller_set_weights(&ctl, CPG_TYPE_KNEE, w_big, 2 * NB),
                         CPG_ERR_NUMERIC);
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, len));
    /* valid new weights move the stored limit cycle */
    const cpg_scalar y_before = ctl.cycle_y[CPG_TYPE_KNEE][0];
    static cpg_scalar w_half[2 * NB];
    for (int i = 0; i < 2 * NB; ++i)
        w_half[i] = cpg_mul(S(0.5), w_fit[CPG_TYPE_KNEE][i]);
    CPG_ENSURE_OK(cpg_controller_set_weights(&ctl, CPG_TYPE_KNEE, w_half, 2 * NB));
    CPG_ENSURE_NEAR(D(ctl.cycle_y[CPG_TYPE_KNEE][0]) - D(d.dmp[1].y_m),
                    0.5 * (D(y_before) - D(d.dmp[1].y_m)), 1e-3);
    cpg_controller_reset(NULL); /* must not crash */
    return 0;
}

/* Phase coupling (k_c > 0): with the stance hip measured where the pattern
 * will be Delta of phase later, q = q_des + (dq_des/dphi) Delta, one tick
 * advances every phase by k_c dt Delta more than the uncoupled controller
 * (first order in Delta, exact here because q is built from the slope); a
 * larger Delta is clamped to phase_error_max; the legs stay pi apart; no
 * shift before the first heel strike (no stance leg), none at k_c = 0, none
 * near a turning point of the hip pattern. Tolerance: float 2e-6 rad (a few
 * roundings of phases near 2 pi), Q16.16 4 LSB (the shift itself is ~4e-4
 * rad, 26 LSB, and the division by the slope rounds). */
static int phase_coupling_on(int leg)
{
#if defined(CPG_FIXED_POINT)
    const double tol = 6e-5;
#else
    const double tol = 2e-6;
#endif
    const double kc = 10.0, dmax = 0.5;
    cpg_controller_def d0 = walk_def(false), d1 = walk_def(false);
    d1.phase_coupling = S(kc);
    d1.phase_error_max = S(dmax);
    static cpg_scalar st0[CPG_CONTROLLER_STORAGE_LEN(NB, 0)],
        st1[CPG_CONTROLLER_STORAGE_LEN(NB, 0)];
    cpg_controller c0, c1;
    CPG_ENSURE_OK(cpg_controller_init(&c0, &d0, st0, sizeof st0 / sizeof st0[0]));
    CPG_ENSURE_OK(cpg_controller_init(&c1, &d1, st1, sizeof st1 / sizeof st1[0]));
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output o0, o1;
    /* before any heel strike there is no stance leg: no shift, whatever the error */
    in.q[CPG_JOINT_L_HIP] = S(0.3);
    in.q[CPG_JOINT_R_HIP] = S(-0.3);
    CPG_ENSURE_OK(cpg_controller_tick(&c0, &in, S(DT), &o0));
    CPG_ENSURE_OK(cpg_controller_tick(&c1, &in, S(DT), &o1));
    CPG_ENSURE(c1.gait.stance_leg == CPG_LEG_NONE && o0.phi[0] == o1.phi[0]);
    /* walk (contacts of the synthetic walk: left strikes first, right at
     * T_TICKS) up to the heel strike of leg */
    long i = 0;
    for (; c1.gait.stance_leg != leg; ++i)
    {
        contacts(i, in.contact);
        CPG_ENSURE_OK(cpg_controller_tick(&c0, &in, S(DT), &o0));
        CPG_ENSURE_OK(cpg_controller_tick(&c1, &in, S(DT), &o1));
    }
    int shifted = 0, clamped = 0, skipped = 0;
    for (int n = 0; n < 300; ++n, ++i)
    {
        /* stance on leg, the other foot in the air (no new strike here) */
        in.contact[leg] = true;
        in.contact[1 - leg] = false;
        /* both controllers at the same phase and state: copy c1's into c0 */
        memcpy(st0, st1, sizeof st0);
        c0.gait = c1.gait;
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
            c0.dmp[j] = c1.dmp[j];
        const int j = leg == CPG_LEG_LEFT ? CPG_JOINT_L_HIP : CPG_JOINT_R_HIP;
        const double sign = D(d1.sign[CPG_TYPE_HIP]);
        const double slope = sign * D(c1.dmp[j].ydot) / D(c1.gait.omega_hat); /* dq_des/dphi */
        const double delta = (n % 3 == 2) ? 2.0 : 0.05; /* every third tick beyond the clamp */
        in.q[j] = S(sign * D(c1.dmp[j].y) + slope * delta);
        CPG_ENSURE_OK(cpg_controller_tick(&c0, &in, S(DT), &o0));
        CPG_ENSURE_OK(cpg_controller_tick(&c1, &in, S(DT), &o1));
        CPG_ENSURE(o1.heel_strike == CPG_LEG_NONE && c1.gait.stance_leg == leg);
        double dphi = D(o1.phi[j]) - D(o0.phi[j]);
        dphi -= 6.283185307179586 * floor(dphi / 6.283185307179586 + 0.5);
        double expect = 0.0;
        if (fabs(slope) >= 0.05 + 1e-3)
            expect = kc * DT * fmin(delta, dmax);
        else if (fabs(slope) > 0.05 - 1e-3)
            continue; /* at the threshold either answer is right */
        CPG_ENSURE_NEAR(dphi, expect, tol);
        if (expect == 0.0)
            ++skipped;
        else if (delta > dmax)
            ++clamped;
        else
            ++shifted;
        /* the legs stay pi apart: exact in Q16.16 (integer adds); in float each
         * tick rounds each phase (< 2 pi: half an ulp, 2.4e-7 rad) in the
         * oscillator step and in the shift, so the worst case grows by 1e-6 a tick */
        double legs = D(o1.phi[0]) - D(o1.phi[2]);
        legs -= 6.283185307179586 * floor(legs / 6.283185307179586);
#if defined(CPG_FIXED_POINT)
        CPG_ENSURE_NEAR(legs, 3.141592653589793, 2 * TOL_LSB);
#else
        CPG_ENSURE_NEAR(legs, 3.141592653589793, 1e-6 * (n + 2));
#endif
    }
    printf("     %s stance, coupled ticks: %d shifted, %d clamped, %d near a turning point\n",
           leg == CPG_LEG_LEFT ? "left" : "right", shifted, clamped, skipped);
    CPG_ENSURE(shifted > 50 && clamped > 20 && skipped > 0);
    return 0;
}

/* ... the same with either leg in stance (the coupling reads that leg's hip) */
static int test_controller_phase_coupling(void)
{
    CPG_ENSURE(phase_coupling_on(CPG_LEG_LEFT) == 0);
    CPG_ENSURE(phase_coupling_on(CPG_LEG_RIGHT) == 0);
    return 0;
}

/* hip_offset after the first tick (a left heel strike) of a fresh controller whose
 * sensors read q: -gain * slope(q) (controller.h), with the clamp wide open. */
static int level_after_strike(const cpg_scalar *q, double gain, double ratio, double *offset)
{
    cpg_controller_def d = walk_def(false);
    d.level_gain = S(gain);
    d.level_shank_ratio = S(ratio);
    d.level_offset_max = S(0.5);
    cpg_controller ctl;
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    memcpy(in.q, q, sizeof in.q);
    contacts(0, in.contact);
    cpg_output out;
    CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
    CPG_ENSURE(out.heel_strike == CPG_LEG_LEFT);
    *offset = D(ctl.hip_offset);
    return 0;
}

/* The slope of the level calibration against geometry: mirror-image legs are level; the
 * chord of a straight leg swung by 0.5 rad about the hip beside a vertical one has the
 * slope tan(0.25) (isosceles triangle); a common hip error e rotates both legs, so the
 * slope becomes tan(atan(slope) - e) whatever the knees; feet above each other (|dx| <
 * 0.1 thigh lengths) give no update. */
/* Swing-leg retraction: the same walk with and without it has the same DMPs (the retraction
 * is applied to the PD target only); every hip whose oscillator is at or past retract_phase
 * gets q_des + retract_angle (hip sign -1: backward is +), every other q_des is unchanged, and
 * the torque differs by Kp retract_angle where neither is clamped (qd_des unchanged). Both
 * legs get their late swing. */
static int test_controller_retraction(void)
{
    cpg_controller_def d0 = walk_def(false), d1 = d0;
    d1.retract_angle = S(0.05);
    d1.retract_phase = S(5.0);
    static cpg_scalar st1[CPG_CONTROLLER_STORAGE_LEN(NB, 1)];
    cpg_controller a, b;
    CPG_ENSURE_OK(cpg_controller_init(&a, &d0, storage, sizeof storage / sizeof storage[0]));
    CPG_ENSURE_OK(cpg_controller_init(&b, &d1, st1, sizeof st1 / sizeof st1[0]));
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output oa, ob;
    int pulled[2] = {0, 0};
    for (long i = 0; i < 6 * T_TICKS; ++i)
    {
        contacts(i, in.contact);
        CPG_ENSURE_OK(cpg_controller_tick(&a, &in, S(DT), &oa));
        CPG_ENSURE_OK(cpg_controller_tick(&b, &in, S(DT), &ob));
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        {
            CPG_ENSURE(oa.phi[j] == ob.phi[j] && oa.qd_des[j] == ob.qd_des[j]);
            const bool late = type_of(j) == CPG_TYPE_HIP && D(oa.phi[j]) >= 5.0;
            CPG_ENSURE_NEAR(D(ob.q_des[j]) - D(oa.q_des[j]), late ? 0.05 : 0.0, 2e-5);
            if (fabs(D(oa.torque[j])) < 2.5) /* both inside tau_max 3 (the PD clamps) */
                CPG_ENSURE_NEAR(D(ob.torque[j]) - D(oa.torque[j]), late ? 8.0 * 0.05 : 0.0, 2e-4);
            if (late)
                ++pulled[j / 2];
        }
    }
    CPG_ENSURE(pulled[0] > 0 && pulled[1] > 0);
    return 0;
}

/* Foot placement against a float64 reference written from controller.h: with hip sign -1
 * and knee sign +1 the hip's speed over the stance foot is v = (l_t + l_s) qd_hip +
 * l_s qd_knee of the stance leg (the leg of the last heel strike), low-passed by
 * v_f += (dt / tau) (v - v_f) on every tick with a stance leg; where v_f > v_th, with
 * dq = min(g (v_f - v_th), 0.5), the swing hip's q_des moves by -dq and the swing knee's by
 * -dq but not below min(its q_des without placement, 0); nothing else changes (the DMPs,
 * the phases, qd_des), and the torques change by Kp times the shifts where not clamped.
 * The joint rates sweep v from -1.4 to 3.4 m/s; ticks within 5 mm/s of v_th are not judged
 * (Q16.16 may round to the other side). The tick step halves for the last two steps, so a
 * filter step kept from the first dt fails. */
static int test_controller_placement(void)
{
    const double g = 0.3, v_th = 0.5, l_t = 0.2, l_s = 0.25;
    const double tau = 1.0 / 64.0; /* exact in both builds: the low-pass step is 1/16 */
    cpg_controller_def d0 = walk_def(false), d1 = d0;
    d1.place_gain = S(g);
    d1.place_speed = S(v_th);
    d1.thigh_length = S(l_t);
    d1.level_shank_ratio = S(l_s / l_t);
    d1.place_filter = S(tau);
    static cpg_scalar st1[CPG_CONTROLLER_STORAGE_LEN(NB, 1)];
    cpg_controller a, b;
    CPG_ENSURE_OK(cpg_controller_init(&a, &d0, storage, sizeof storage / sizeof storage[0]));
    CPG_ENSURE_OK(cpg_controller_init(&b, &d1, st1, sizeof st1 / sizeof st1[0]));
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output oa, ob;
    int stance = -1, moved = 0, clamped = 0, still = 0;
    double v_f = 0.0; /* the low-passed speed [m/s] */
    for (long i = 0; i < 6 * T_TICKS; ++i)
    {
        const double dt = i < 4 * T_TICKS ? DT : DT / 2.0;
        contacts(i, in.contact);
        const double u = sin(0.013 * (double)i), w = cos(0.029 * (double)i);
        for (int leg = 0; leg < 2; ++leg)
        {
            in.qd[2 * leg] = S(2.0 + 4.0 * u);     /* hip [rad/s] */
            in.qd[2 * leg + 1] = S(1.0 + 2.0 * w); /* knee [rad/s] */
        }
        CPG_ENSURE_OK(cpg_controller_tick(&a, &in, S(dt), &oa));
        CPG_ENSURE_OK(cpg_controller_tick(&b, &in, S(dt), &ob));
        if (oa.heel_strike != CPG_LEG_NONE)
            stance = oa.heel_strike;
        double dq = 0.0;
        bool judged = true;
        if (stance >= 0)
        {
            const double v = (l_t + l_s) * D(in.qd[2 * stance]) + l_s * D(in.qd[2 * stance + 1]);
            v_f += (dt / tau) * (v - v_f);
            judged = fabs(v_f - v_th) > 0.005;
            dq = v_f > v_th ? fmin(g * (v_f - v_th), 0.5) : 0.0;
        }
        const int swing = stance >= 0 ? 2 * (1 - stance) : -1;
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        {
            CPG_ENSURE(oa.phi[j] == ob.phi[j] && oa.qd_des[j] == ob.qd_des[j]);
            const double knee = D(oa.q_des[j]);
            const double shift = j == swing ? -dq
                                 : j == swing + 1 && swing >= 0
                                     ? fmax(knee - dq, fmin(knee, 0.0)) - knee
                                     : 0.0;
            if (!judged)
                continue;
            CPG_ENSURE_NEAR(D(ob.q_des[j]) - D(oa.q_des[j]), shift, 4.0 * TOL_LSB);
            if (fabs(D(oa.torque[j])) < 1.0 && fabs(D(ob.torque[j])) < 2.9)
                CPG_ENSURE_NEAR(D(ob.torque[j]) - D(oa.torque[j]), D(d0.pd[type_of(j)].kp) * shift,
                                20.0 * TOL_TAU);
        }
        if (judged && swing >= 0)
        {
            moved += dq > 0.0 && dq < 0.5;
            clamped += dq == 0.5;
            still += dq == 0.0;
        }
    }
    CPG_ENSURE(moved > 0 && clamped > 0 && still > 0); /* every branch was exercised */
    return 0;
}

/* Foot placement's edges, against the same reference as test_controller_placement, one
 * tick at a time (hip sign -1, knee +1; v = (l_t + l_s) qd_hip + l_s qd_knee of the stance
 * leg): no shift before the first heel strike (no stance leg); place_filter 0, or a filter
 * step dt / tau >= 1, is no filter (the shift follows this tick's v); a knee pattern below
 * straight (y_m knee -1) is not extended further while the hip still moves. */
static int place_shift(const cpg_controller_def *d, bool strike, double qd_hip, double dt,
                       double *d_hip, double *d_knee, double *knee)
{
    static cpg_scalar s0[CPG_CONTROLLER_STORAGE_LEN(NB, 1)], s1[CPG_CONTROLLER_STORAGE_LEN(NB, 1)];
    cpg_controller_def off = *d;
    off.place_gain = S(0.0);
    cpg_controller a, b;
    CPG_ENSURE_OK(cpg_controller_init(&a, &off, s0, sizeof s0 / sizeof s0[0]));
    CPG_ENSURE_OK(cpg_controller_init(&b, d, s1, sizeof s1 / sizeof s1[0]));
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output oa, ob;
    in.contact[CPG_LEG_LEFT] = strike; /* the left foot down: the left leg is the stance leg */
    for (int i = 0; i < 3; ++i)
    {
        in.qd[CPG_JOINT_L_HIP] = S(i == 2 ? qd_hip : 0.0);
        CPG_ENSURE_OK(cpg_controller_tick(&a, &in, S(dt), &oa));
        CPG_ENSURE_OK(cpg_controller_tick(&b, &in, S(dt), &ob));
    }
    CPG_ENSURE(b.gait.stance_leg == (strike ? CPG_LEG_LEFT : CPG_LEG_NONE));
    *d_hip = D(ob.q_des[CPG_JOINT_R_HIP]) - D(oa.q_des[CPG_JOINT_R_HIP]);
    *d_knee = D(ob.q_des[CPG_JOINT_R_KNEE]) - D(oa.q_des[CPG_JOINT_R_KNEE]);
    *knee = D(oa.q_des[CPG_JOINT_R_KNEE]); /* the swing knee's pattern (knee sign +1) */
    CPG_ENSURE(ob.q_des[CPG_JOINT_L_HIP] == oa.q_des[CPG_JOINT_L_HIP] &&
               ob.q_des[CPG_JOINT_L_KNEE] == oa.q_des[CPG_JOINT_L_KNEE]);
    return 0;
}

static int test_controller_placement_edges(void)
{
    const double g = 0.4, v_th = 0.5, l = 0.2 + 0.2, qd = 3.0; /* v 1.2 m/s: dq 0.28 */
    const double dq = g * (l * qd - v_th);
    cpg_controller_def d = walk_def(false);
    d.place_gain = S(g);
    d.place_speed = S(v_th);
    d.place_filter = S(0.0);
    double h = 0.0, k = 0.0, y = 0.0;
    CPG_ENSURE(place_shift(&d, false, qd, DT, &h, &k, &y) == 0);
    CPG_ENSURE(h == 0.0 && k == 0.0);
    CPG_ENSURE(place_shift(&d, true, qd, DT, &h, &k, &y) == 0);
    CPG_ENSURE_NEAR(h, -dq, 4.0 * TOL_LSB);
    CPG_ENSURE(y > 0.0);
    CPG_ENSURE_NEAR(k, fmax(y - dq, 0.0) - y, 4.0 * TOL_LSB);
    d.place_filter = S(0.005);
    CPG_ENSURE(place_shift(&d, true, qd, 0.01, &h, &k, &y) == 0); /* dt / tau = 2: clamped to 1 */
    CPG_ENSURE_NEAR(h, -dq, 4.0 * TOL_LSB);
    d.place_filter = S(0.0);
    d.dmp[CPG_TYPE_KNEE].y_m = S(-1.0);
    CPG_ENSURE(place_shift(&d, true, qd, DT, &h, &k, &y) == 0);
    CPG_ENSURE_NEAR(h, -dq, 4.0 * TOL_LSB);
    CPG_ENSURE(y < 0.0 && k == 0.0);
    return 0;
}

static int test_controller_level_geometry(void)
{
#if defined(CPG_FIXED_POINT)
    const double tol = 4e-4; /* table sin/cos (scalar.c) through a division by ~0.5 */
#else
    const double tol = 2e-6;
#endif
    const double g = 0.5;
    double c = 1.0;
    const cpg_scalar mirror[CPG_JOINT_COUNT] = {S(-0.3), S(0.2), S(0.3), S(-0.2)};
    CPG_ENSURE(level_after_strike(mirror, g, 0.95, &c) == 0);
    CPG_ENSURE_NEAR(c, 0.0, tol);
    const cpg_scalar chord[CPG_JOINT_COUNT] = {S(0.0), S(0.0), S(-0.5), S(0.0)};
    CPG_ENSURE(level_after_strike(chord, g, 1.0, &c) == 0);
    CPG_ENSURE_NEAR(c, -g * tan(0.25), tol);
    const cpg_scalar above[CPG_JOINT_COUNT] = {S(0.1), S(0.3), S(0.12), S(0.33)}; /* dx -0.065 */
    CPG_ENSURE(level_after_strike(above, g, 1.0, &c) == 0);
    CPG_ENSURE(c == 0.0);
    uint32_t seed = 12345u;
    for (int n = 0; n < 10; ++n)
    {
        double u[6];
        for (int k = 0; k < 6; ++k)
        {
            seed = seed * 1664525u + 1013904223u;
            u[k] = (double)(seed >> 8) / 16777216.0; /* uniform in [0, 1) */
        }
        const double e = 0.04 * (u[0] - 0.5), r = 0.5 + u[1];
        cpg_scalar a[CPG_JOINT_COUNT], b[CPG_JOINT_COUNT];
        a[CPG_JOINT_L_HIP] = S(-0.2 - 0.2 * u[2]);
        a[CPG_JOINT_R_HIP] = S(0.2 + 0.2 * u[3]);
        a[CPG_JOINT_L_KNEE] = S(0.4 * u[4]);
        a[CPG_JOINT_R_KNEE] = S(0.4 * u[5]);
        memcpy(b, a, sizeof a);
        b[CPG_JOINT_L_HIP] = S(D(a[CPG_JOINT_L_HIP]) + e);
        b[CPG_JOINT_R_HIP] = S(D(a[CPG_JOINT_R_HIP]) + e);
        double ca = 0.0, cb = 0.0;
        CPG_ENSURE(level_after_strike(a, g, r, &ca) == 0);
        CPG_ENSURE(level_after_strike(b, g, r, &cb) == 0);
        CPG_ENSURE_NEAR(cb, -g * tan(atan(-ca / g) - e), 2.0 * tol);
    }
    return 0;
}

/* Hip level calibration: the hips read a level double-support posture (mirror-image
 * legs) plus a common error e. The corrected legs are that posture rotated by
 * e - c, whose foot slope is -tan(e - c) (test_controller_level_geometry), so each heel strike
 * gives c <- clamp(c + g tan(e - c), +-level_offset_max); between strikes c holds, and
 * the PD sees the corrected hip angle. Off (gain 0) c stays 0. */
static int test_controller_level(void)
{
#if defined(CPG_FIXED_POINT)
    const double tol = 1e-3;
#else
    const double tol = 1e-5;
#endif
    const double g = 0.5, cmax = 0.02;
    const double errors[2] = {0.015, -0.05}; /* within the clamp, beyond it */
    for (int c_i = 0; c_i < 3; ++c_i)
    {
        const double e = errors[c_i == 2 ? 0 : c_i];
        cpg_controller_def d = walk_def(false);
        d.level_gain = S(c_i == 2 ? 0.0 : g);
        d.level_offset_max = S(cmax);
        d.level_shank_ratio = S(0.95);
        cpg_controller ctl;
        CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
        cpg_sensors in;
        memset(&in, 0, sizeof in);
        in.q[CPG_JOINT_L_HIP] = S(-0.25 + e);
        in.q[CPG_JOINT_R_HIP] = S(0.25 + e);
        in.q[CPG_JOINT_L_KNEE] = S(0.0); /* straight legs: mirror images */
        in.q[CPG_JOINT_R_KNEE] = S(0.0);
        cpg_output out;
        double c = 0.0;
        int strikes = 0;
        for (long i = 0; i < 8 * T_TICKS; ++i)
        {
            const double c_used = c; /* this tick's correction: the update is for the next */
            contacts(i, in.contact);
            CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
            if (out.heel_strike != CPG_LEG_NONE && c_i != 2)
            {
                c = fmax(-cmax, fmin(cmax, c + g * tan(e - c)));
                ++strikes;
            }
            CPG_ENSURE_NEAR(D(ctl.hip_offset), c, tol);
            /* the PD of the left hip acts on the corrected reading */
            const double kp = D(d.pd[CPG_TYPE_HIP].kp), kd = D(d.pd[CPG_TYPE_HIP].kd);
            const double tau =
                kp * (D(out.q_des[0]) - (D(in.q[0]) - c_used)) + kd * D(out.qd_des[0]);
            if (fabs(tau) < D(d.pd[CPG_TYPE_HIP].tau_max))
                CPG_ENSURE_NEAR(D(out.torque[0]), tau, TOL_TAU + kp * tol);
        }
        if (c_i == 0)
            CPG_ENSURE(strikes >= 7 && fabs(c - e) < 1e-3); /* converged to the error */
        if (c_i == 1)
            CPG_ENSURE(c == -cmax);
    }
    return 0;
}

/* A state that becomes non-finite with valid inputs puts the controller in
 * CPG_MODE_FAULT: zero torques, and CPG_ERR_STATE with the state unchanged
 * until reset. The state is pushed to the edge through the public DMP call
 * (a y that overflows in the next Euler step). Float only (Q16.16 saturates). */
/* cpg_controller_def_set_model writes exactly the learned fields (the
 * generated header's former <prefix>_apply, written out here by hand) and
 * leaves the def unchanged on every error. */
static int test_controller_def_set_model(void)
{
    /* byte copies of one default def, so the padding compares equal too */
    const cpg_controller_def base = cpg_controller_default_def();
    cpg_controller_def want, d;
    memcpy(&want, &base, sizeof want);
    memcpy(&d, &base, sizeof d);
    want.lwr.n_basis = NB;
    want.lwr.kernel = CPG_KERNEL_GAUSSIAN;
    want.lwr.h = S(40.0);
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
    {
        want.dmp[t].alpha_z = S(30.0);
        want.dmp[t].beta_z = S(7.0);
    }
    want.weights[CPG_TYPE_HIP] = w_fit[CPG_TYPE_HIP];
    want.weights[CPG_TYPE_KNEE] = w_fit[CPG_TYPE_KNEE];
    d.gait.K = S(0.25); /* a caller's own field survives */
    want.gait.K = S(0.25);
    CPG_ENSURE_OK(cpg_controller_def_set_model(&d, NB, CPG_KERNEL_GAUSSIAN, S(40.0), S(30.0),
                                               S(7.0), w_fit[0], w_fit[1]));
    CPG_ENSURE(memcmp(&d, &want, sizeof d) == 0);
    cpg_controller ctl;
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));

    cpg_controller_def before;
    memcpy(&before, &d, sizeof before);
    static cpg_scalar w_bad[2 * NB];
    memcpy(w_bad, w_fit[0], sizeof w_bad);
#if !defined(CPG_FIXED_POINT)
    w_bad[2 * NB - 1] = (cpg_scalar)NAN; /* the last element is checked too */
    CPG_ENSURE_STATUS(cpg_controller_def_set_model(&d, NB, CPG_KERNEL_VON_MISES, S(62.5), S(25.0),
                                                   S(6.25), w_fit[0], w_bad),
                      CPG_ERR_NUMERIC);
    CPG_ENSURE_STATUS(cpg_controller_def_set_model(&d, NB, CPG_KERNEL_VON_MISES,
                                                   (cpg_scalar)INFINITY, S(25.0), S(6.25), w_fit[0],
                                                   w_fit[1]),
                      CPG_ERR_NUMERIC);
    CPG_ENSURE_STATUS(cpg_controller_def_set_model(&d, NB, CPG_KERNEL_VON_MISES, S(62.5),
                                                   (cpg_scalar)NAN, S(6.25), w_fit[0], w_fit[1]),
                      CPG_ERR_NUMERIC);
#endif
    const struct
    {
        int n;
        int kernel;
        double h, az, bz;
    } bad[] = {{1, 0, 62.5, 25, 6.25},  {CPG_LWR_MAX_BASIS + 1, 0, 62.5, 25, 6.25},
               {NB, 2, 62.5, 25, 6.25}, {NB, -1, 62.5, 25, 6.25},
               {NB, 0, 0.0, 25, 6.25},  {NB, 0, 62.5, -1, 6.25},
               {NB, 0, 62.5, 25, 0.0}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i)
        CPG_ENSURE_STATUS(cpg_controller_def_set_model(&d, bad[i].n, (cpg_kernel)bad[i].kernel,
                                                       S(bad[i].h), S(bad[i].az), S(bad[i].bz),
                                                       w_fit[0], w_fit[1]),
                          CPG_ERR_ARG);
    const long a0 = cpg_test_asserts;
    CPG_ENSURE_STATUS(cpg_controller_def_set_model(NULL, NB, CPG_KERNEL_VON_MISES, S(62.5), S(25.0),
                                                   S(6.25), w_fit[0], w_fit[1]),
                      CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_controller_def_set_model(&d, NB, CPG_KERNEL_VON_MISES, S(62.5), S(25.0),
                                                   S(6.25), NULL, w_fit[1]),
                      CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_controller_def_set_model(&d, NB, CPG_KERNEL_VON_MISES, S(62.5), S(25.0),
                                                   S(6.25), w_fit[0], NULL),
                      CPG_ERR_ARG);
    cpg_controller_def junk = d;
    junk.internal_cookie = 1;
    CPG_ENSURE_STATUS(cpg_controller_def_set_model(&junk, NB, CPG_KERNEL_VON_MISES, S(62.5),
                                                   S(25.0), S(6.25), w_fit[0], w_fit[1]),
                      CPG_ERR_ARG);
    CPG_ENSURE(cpg_test_asserts == a0 + 4);
    CPG_ENSURE(memcmp(&d, &before, sizeof d) == 0);
    return 0;
}

/* The torque contract: gains of 3e38 (which made a NaN torque
 * with CPG_OK at q = 2, qd = -2) are refused in both builds; at the top of
 * their ranges, with sensors at the edges of theirs, every CPG_OK torque is
 * finite and within tau_max; and the tick's last guard turns a torque that
 * breaks the contract (here a corrupted limit) into a safe stop. */
static int test_controller_torque_contract(void)
{
    const size_t len = sizeof storage / sizeof storage[0];
    cpg_controller ctl;
    cpg_controller_def d = walk_def(false);
    cpg_controller_def bad = d;
    bad.pd[CPG_TYPE_HIP].kp = S(3e38);
    bad.pd[CPG_TYPE_HIP].kd = S(3e38);
    CPG_ENSURE_STATUS(cpg_controller_init(&ctl, &bad, storage, len), CPG_ERR_ARG);
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
    {
        d.pd[t].kp = CPG_PD_KP_MAX;
        d.pd[t].kd = CPG_PD_KD_MAX;
    }
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, len));
    const double qs[] = {2.0, -2.0, 6.28, -6.28, 0.0};
    const double qds[] = {-2.0, 2.0, 32767.0, -32767.0, 0.0};
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output out;
    for (long i = 0; i < 2000; ++i)
    {
        contacts(i, in.contact);
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        {
            in.q[j] = S(qs[(i + j) % 5]);
            in.qd[j] = S(qds[(3 * i + j) % 5]);
        }
        CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
            CPG_ENSURE(fabs(D(out.torque[j])) <= D(d.pd[type_of(j)].tau_max));
    }
    ctl.pd[CPG_JOINT_R_KNEE].def.tau_max = S(-1.0); /* corrupted: no torque can satisfy it */
    CPG_ENSURE_STATUS(cpg_controller_tick(&ctl, &in, S(DT), &out), CPG_ERR_NUMERIC);
    CPG_ENSURE(ctl.mode == CPG_MODE_FAULT && out.mode == CPG_MODE_FAULT && zero_torques(&out));
    return 0;
}

/* A failing init or re-init leaves the controller and its
 * storage byte for byte unchanged (weights of 3e38 used to overwrite the live
 * controller's weights in storage, so its next q_des was 0.00154 instead of
 * 0.00244 rad), and the next tick equals that of an untouched twin. A start-up
 * duration too short to divide by is refused. */
static int test_controller_failed_init_changes_nothing(void)
{
    static cpg_scalar s_twin[CPG_CONTROLLER_STORAGE_LEN(NB, 1)];
    static cpg_scalar s_copy[CPG_CONTROLLER_STORAGE_LEN(NB, 1)];
    static cpg_scalar w_huge[2 * NB], w_big[2 * NB];
    const size_t len = sizeof storage / sizeof storage[0];
    for (int i = 0; i < 2 * NB; ++i)
    {
        w_huge[i] = S(3e38); /* saturates to the rail in Q16.16: out of range there too */
        w_big[i] = CPG_LWR_WEIGHT_MAX;
    }
    const cpg_controller_def d = walk_def(true); /* learning on: P_k in storage too */
    cpg_controller ctl, twin, copy;
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, len));
    CPG_ENSURE_OK(cpg_controller_init(&twin, &d, s_twin, len));
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output out, out_twin;
    for (long i = 0; i < 300; ++i)
    {
        contacts(i, in.contact);
        in.q[0] = S(0.01 * (double)(i % 7));
        CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
        CPG_ENSURE_OK(cpg_controller_tick(&twin, &in, S(DT), &out_twin));
    }
    for (int k = 0; k < 9; ++k)
    {
        cpg_controller_def bad = d;
        size_t l = len;
        cpg_status want = CPG_ERR_ARG;
        switch (k)
        {
        case 0:
            bad.weights[CPG_TYPE_KNEE] = w_huge;
            break;
        case 1: /* in range, but the forcing term leaves it in the pre-run */
            bad.weights[CPG_TYPE_KNEE] = w_big;
            bad.gait.r0 = S(100.0);
            want = CPG_ERR_NUMERIC;
            break;
        case 2: /* the pre-run's Euler steps diverge */
            bad.dmp[CPG_TYPE_KNEE].alpha_z = S(1000.0);
            want = CPG_ERR_NUMERIC;
            break;
        case 3:
            bad.gait.K = S(2.0);
            break;
        case 4:
            bad.lwr.kernel = CPG_KERNEL_GAUSSIAN;
            bad.lwr.h = S(1e-30);
            break;
        case 5:
            l = len - 1;
            want = CPG_ERR_STORAGE;
            break;
        case 6:
            bad.startup_duration = S(1e-4); /* #5: the tick divides by it */
            break;
        case 7:
            bad.pd[CPG_TYPE_KNEE].tau_max = S(3e38);
            break;
        default:
            bad.lwr.kernel = (cpg_kernel)7;
            break;
        }
        memcpy(&copy, &ctl, sizeof ctl);
        memcpy(s_copy, storage, sizeof storage);
        if (cpg_controller_init(&ctl, &bad, storage, l) != want)
        {
            fprintf(stderr, "case %d: not %s\n", k, cpg_status_str(want));
            return 1;
        }
        CPG_ENSURE(memcmp(&copy, &ctl, sizeof ctl) == 0);
        CPG_ENSURE(memcmp(s_copy, storage, sizeof storage) == 0);
    }
    contacts(300, in.contact);
    CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
    CPG_ENSURE_OK(cpg_controller_tick(&twin, &in, S(DT), &out_twin));
    CPG_ENSURE(memcmp(&out, &out_twin, sizeof out) == 0);
    return 0;
}

/* cpg_controller_tick_us keeps exact time in both builds (the
 * Q16.16 dt of 1 ms, 66 LSB, ran the clock 0.7 % fast): after 2000 ticks of
 * 1000 us the clocks read 2 s and the phase (no heel strike) omega0 2 s. */
static int test_controller_time_base_us(void)
{
    cpg_controller_def d = walk_def(false);
    d.gait.omega0 = S(4.0);
    cpg_controller ctl;
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output out;
    for (int i = 0; i < 2000; ++i)
        CPG_ENSURE_OK(cpg_controller_tick_us(&ctl, &in, 1000u, &out));
    CPG_ENSURE(out.heel_strike == CPG_LEG_NONE && out.steps == 0);
    /* Q16.16: the remainder keeps the clocks within 1 LSB; float: the rounding
     * of 2000 float sums (4e-5 s) */
    CPG_ENSURE_NEAR(D(ctl.time), 2.0, cpg_is_fixed_point() ? 1.6e-5 : 1e-4);
    CPG_ENSURE_NEAR(D(ctl.gait.time), 2.0, cpg_is_fixed_point() ? 1.6e-5 : 1e-4);
    CPG_ENSURE_NEAR(D(out.phi[0]), fmod(4.0 * 2.0, 2.0 * 3.141592653589793), 1e-3);
    /* the microsecond tick checks its range as the scalar one */
    CPG_ENSURE_STATUS(cpg_controller_tick_us(&ctl, &in, 0u, &out), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_controller_tick_us(&ctl, &in, 20010u, &out), CPG_ERR_ARG);
    static cpg_sensors batch[3];
    static cpg_output outs[3];
    memset(batch, 0, sizeof batch);
    CPG_ENSURE_OK(cpg_controller_run_us(&ctl, batch, 1000u, 3, outs));
    CPG_ENSURE_NEAR(D(ctl.time), 2.003, cpg_is_fixed_point() ? 1.6e-5 : 1e-4);
    CPG_ENSURE_STATUS(cpg_controller_run_us(&ctl, batch, 0u, 3, outs), CPG_ERR_ARG);
    /* cpg_controller_tick_ts with the step made once is the microsecond tick
     * bit for bit; a step whose fields disagree, or out of range, is refused
     * with nothing changed */
    cpg_controller twin = ctl;
    cpg_output out_twin;
    const cpg_tstep ms = cpg_tstep_from_us(1000u);
    for (int i = 0; i < 500; ++i)
    {
        in.contact[0] = (i / 150) % 2 == 0;
        in.contact[1] = !in.contact[0];
        in.q[1] = S(0.001 * (double)(i % 11));
        CPG_ENSURE_OK(cpg_controller_tick_ts(&ctl, &in, ms, &out));
        CPG_ENSURE_OK(cpg_controller_tick_us(&twin, &in, 1000u, &out_twin));
        CPG_ENSURE(memcmp(&out, &out_twin, sizeof out) == 0);
    }
    CPG_ENSURE(out.steps > 0); /* heel strikes included */
    const cpg_controller keep = ctl;
    cpg_tstep bad = ms;
#if defined(CPG_FIXED_POINT)
    bad.dt_q28 += 4096; /* one LSB of dt away from its own dt */
    CPG_ENSURE_STATUS(cpg_controller_tick_ts(&ctl, &in, bad, &out), CPG_ERR_ARG);
    bad.dt_q28 = -1;
    CPG_ENSURE_STATUS(cpg_controller_tick_ts(&ctl, &in, bad, &out), CPG_ERR_ARG);
    bad = ms;
#endif
    bad.dt = S(-0.001);
    CPG_ENSURE_STATUS(cpg_controller_tick_ts(&ctl, &in, bad, &out), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_controller_tick_ts(&ctl, &in, cpg_tstep_from_us(20010u), &out),
                      CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_controller_tick_ts(&ctl, &in, cpg_tstep_from_s(S(0.5)), &out),
                      CPG_ERR_ARG);
    CPG_ENSURE(memcmp(&keep, &ctl, sizeof ctl) == 0);
    CPG_ENSURE_OK(cpg_controller_tick_ts(&ctl, &in, cpg_tstep_from_s(S(0.001)), &out));
    return 0;
}

/* Refusals that need other kernels or storage than the walking def: a
 * kernel window wider than CPG_LWR_MAX_WINDOW (N = 100, h = 5: 63 kernels), a
 * negative leading leg, a NULL def in cpg_controller_def_set_model's range
 * checks; and on-line learning that meets a demonstration it cannot follow
 * (30000 rad/s at omega_hat = 0.5 rad/s: the teaching target leaves the range) stops safely. */
static int test_controller_more_refusals(void)
{
    static cpg_scalar big[CPG_CONTROLLER_STORAGE_LEN(100, 1)];
    const size_t len_big = sizeof big / sizeof big[0];
    cpg_controller ctl;
    cpg_controller_def d = cpg_controller_default_def();
    d.lwr.n_basis = 100;
    d.lwr.h = S(5.0);
    CPG_ENSURE_STATUS(cpg_controller_init(&ctl, &d, big, len_big), CPG_ERR_ARG);
    d = cpg_controller_default_def();
    d.startup_leg = -1;
    CPG_ENSURE_STATUS(cpg_controller_init(&ctl, &d, big, len_big), CPG_ERR_ARG);
    d = walk_def(true);
    d.gait.omega0 = S(0.5); /* tau qd = qd / omega_hat = 6e4 rad */
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output out;
    CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
    in.qd[2] = S(30000.0);
    CPG_ENSURE_STATUS(cpg_controller_tick(&ctl, &in, S(DT), &out), CPG_ERR_NUMERIC);
    CPG_ENSURE(ctl.mode == CPG_MODE_FAULT && zero_torques(&out));
    return 0;
}

/* The tick's forcing terms (one kernel pass per leg for hip and knee) are
 * those of cpg_lwr_predict at each joint's phase and its DMP steps those of
 * cpg_dmp_step_f, bit for bit, also after a caller moved one oscillator's
 * phase (a leg's hip and knee apart) or frequency; a DMP of the first leg
 * that diverges stops the tick; a start-up move too fast for the range is a
 * safe stop. */
static int test_controller_forcing_per_joint(void)
{
    cpg_controller_def d = walk_def(false);
    cpg_controller ctl;
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output out;
    for (long i = 0; i < 120; ++i)
    {
        if (i == 60)
            CPG_ENSURE_OK(cpg_osc_reset_phase(&ctl.gait.osc[CPG_JOINT_L_KNEE],
                                              cpg_add(ctl.gait.osc[CPG_JOINT_L_KNEE].phi, S(0.3))));
        if (i == 80)
            CPG_ENSURE_OK(cpg_osc_set_omega(&ctl.gait.osc[CPG_JOINT_R_KNEE],
                                            cpg_mul(ctl.gait.omega_hat, S(1.1))));
        cpg_dmp before[CPG_JOINT_COUNT];
        memcpy(before, ctl.dmp, sizeof before);
        contacts(i, in.contact);
        CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        {
            const cpg_osc *o = &ctl.gait.osc[j];
            cpg_scalar f = S(0.0);
            CPG_ENSURE_OK(cpg_lwr_predict(&ctl.lwr[type_of(j)], o->phi, o->r, &f));
            CPG_ENSURE(memcmp(&f, &ctl.dmp[j].f, sizeof f) == 0);
            CPG_ENSURE_OK(cpg_dmp_step_f(&before[j], o, f, S(DT)));
            CPG_ENSURE(memcmp(&before[j].y, &ctl.dmp[j].y, sizeof f) == 0 &&
                       memcmp(&before[j].z, &ctl.dmp[j].z, sizeof f) == 0);
        }
        if (i >= 60)
            CPG_ENSURE(ctl.gait.osc[CPG_JOINT_L_KNEE].phi != ctl.gait.osc[CPG_JOINT_L_HIP].phi ||
                       out.heel_strike != CPG_LEG_NONE);
    }
    CPG_ENSURE(ctl.gait.osc[CPG_JOINT_R_KNEE].omega != ctl.gait.omega_hat);
    CPG_ENSURE_OK(cpg_dmp_set_state(&ctl.dmp[CPG_JOINT_L_HIP], S(32767.0), S(32767.0)));
    CPG_ENSURE_STATUS(cpg_controller_tick(&ctl, &in, S(DT), &out), CPG_ERR_NUMERIC);
    CPG_ENSURE(ctl.mode == CPG_MODE_FAULT && zero_torques(&out));
    /* start-up from 900 rad in 10 ms: the desired velocity leaves +-CPG_VALUE_MAX */
    d = walk_def(false);
    d.startup_duration = S(0.01);
    d.q_limit = S(1000.0);
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    memset(&in, 0, sizeof in);
    in.q[CPG_JOINT_L_HIP] = S(900.0);
    cpg_status st = CPG_OK;
    for (int i = 0; i < 10 && st == CPG_OK; ++i)
        st = cpg_controller_tick(&ctl, &in, S(DT), &out);
    CPG_ENSURE(st == CPG_ERR_NUMERIC && ctl.mode == CPG_MODE_FAULT && zero_torques(&out));
    /* the same from a knee (the PD loop tracks hips and knees in separate branches) */
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    memset(&in, 0, sizeof in);
    in.q[CPG_JOINT_R_KNEE] = S(900.0);
    st = CPG_OK;
    for (int i = 0; i < 10 && st == CPG_OK; ++i)
        st = cpg_controller_tick(&ctl, &in, S(DT), &out);
    CPG_ENSURE(st == CPG_ERR_NUMERIC && ctl.mode == CPG_MODE_FAULT && zero_torques(&out));
    return 0;
}

static int test_controller_fault_mode(void)
{
    cpg_controller_def d = walk_def(false);
    cpg_controller ctl;
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output out;
    for (long i = 0; i < 100; ++i)
    {
        contacts(i, in.contact);
        CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
    }
    CPG_ENSURE(!zero_torques(&out));
    CPG_ENSURE_OK(cpg_dmp_set_state(&ctl.dmp[CPG_JOINT_R_KNEE], S(32767.0), S(32767.0)));
    CPG_ENSURE_STATUS(cpg_controller_tick(&ctl, &in, S(DT), &out), CPG_ERR_NUMERIC);
    CPG_ENSURE(ctl.mode == CPG_MODE_FAULT && out.mode == CPG_MODE_FAULT && zero_torques(&out));
    ENSURE_CTL_UNCHANGED(cpg_controller_tick(&ctl, &in, S(DT), &out), CPG_ERR_STATE);
    CPG_ENSURE(zero_torques(&out) && out.mode == CPG_MODE_FAULT);
    cpg_controller_reset(&ctl);
    CPG_ENSURE(ctl.mode == CPG_MODE_WALK);
    CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
    return 0;
}

/* cpg_controller_run is n ticks: same outputs and state as n single ticks,
 * and it stops at the first bad sensor sample with that sample's status,
 * leaving the state of the ticks before it. */
static int test_controller_run_batch(void)
{
    enum
    {
        N = 300,
        BAD = 150
    };
    static cpg_sensors in[N];
    static cpg_output out_run[N], out_tick[N];
    memset(in, 0, sizeof in);
    for (long i = 0; i < N; ++i)
    {
        contacts(i, in[i].contact);
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
            in[i].q[j] = S(0.2 * sin(0.02 * (double)i + j));
    }
    in[BAD].q[2] = S(7.0); /* beyond q_limit */
    cpg_controller_def d = walk_def(false);
    /* one instance run both ways (its struct holds pointers to itself) */
    static cpg_controller ctl, after_run;
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    CPG_ENSURE_STATUS(cpg_controller_run(&ctl, in, S(DT), N, out_run), CPG_ERR_ARG);
    CPG_ENSURE(zero_torques(&out_run[BAD]));
    after_run = ctl;
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    for (int i = 0; i < BAD; ++i)
        CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in[i], S(DT), &out_tick[i]));
    CPG_ENSURE(memcmp(&after_run, &ctl, sizeof ctl) == 0);
    for (int i = 0; i < BAD; ++i)
        CPG_ENSURE(memcmp(out_run[i].torque, out_tick[i].torque, sizeof out_run[i].torque) == 0);
    /* zero ticks: CPG_OK, nothing written, the state unchanged */
    memset(&out_run[0], 0xA5, sizeof out_run[0]);
    const cpg_output untouched = out_run[0];
    ENSURE_CTL_UNCHANGED(cpg_controller_run(&ctl, in, S(DT), 0, out_run), CPG_OK);
    CPG_ENSURE(memcmp(&untouched, &out_run[0], sizeof untouched) == 0);
    return 0;
}

/* Sensors of a robot moving along the pattern, phase-locked to the controller. */
static void pattern_sensors(const cpg_controller *ctl, const cpg_controller_def *d, long i,
                            cpg_sensors *in)
{
    contacts(i, in->contact);
    const double w = D(ctl->gait.omega_hat), r0 = D(d->gait.r0);
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
    {
        const int t = type_of(j);
        const double sign = D(d->sign[t]), phi = D(ctl->gait.osc[j].phi);
        const double y_m = D(d->dmp[t].y_m);
        const double h = 1e-4;
        const double v = cpg_demo_value(t, phi) - cpg_demo_mean(t);
        const double dv = (cpg_demo_value(t, phi + h) - cpg_demo_value(t, phi - h)) / (2 * h);
        in->q[j] = S(sign * (y_m + r0 * v));
        in->qd[j] = S(sign * r0 * dv * w);
    }
}

/* On-line learning (kinesthetic teaching): from zero weights, with the joints
 * measured moving along the pattern (phase-locked to the controller), the
 * DMPs learn to produce it: after 20 periods q_des follows the measured
 * motion to within 0.01 rad at every tick (docs/paper.md 2 #6 takes rms < 0.01 rad
 * as the pass mark for "nearly coincide"; this checks the maximum). For every
 * schedule (learn_every 1: each joint each tick; 2; 4: one joint per tick,
 * the default), with the deviation of each period printed (convergence). */
static int test_controller_online_learning(void)
{
    double last[5] = {0.0};
    for (int every = 1; every <= 4; every *= 2)
    {
        cpg_controller_def d = walk_def(true);
        d.weights[0] = d.weights[1] = NULL;
        d.learn_every = every;
        cpg_controller ctl;
        CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
        cpg_sensors in;
        memset(&in, 0, sizeof in);
        cpg_output out;
        double max_dev = 0.0, first_dev = 0.0, period_dev = 0.0;
        const long n = 40L * T_TICKS; /* 20 periods */
        printf("     learn_every %d: max |q_des - q| per period [rad]:", every);
        for (long i = 0; i < n; ++i)
        {
            pattern_sensors(&ctl, &d, i, &in);
            CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
            double dev = 0.0;
            for (int j = 0; j < CPG_JOINT_COUNT; ++j)
                dev = fmax(dev, fabs(D(out.q_des[j]) - D(in.q[j])));
            period_dev = fmax(period_dev, dev);
            if ((i + 1) % (2 * T_TICKS) == 0)
            {
                printf(" %.3g", period_dev);
                period_dev = 0.0;
            }
            if (i < 2 * T_TICKS)
                first_dev = fmax(first_dev, dev);
            if (i >= n - 2 * T_TICKS)
                max_dev = fmax(max_dev, dev);
        }
        printf("\n");
        CPG_ENSURE(first_dev > 0.1);
        CPG_ENSURE(max_dev < 0.01);
        CPG_ENSURE(ctl.lwr[0].n_updates > 0 && ctl.lwr[1].n_updates > 0);
        last[every] = max_dev;
    }
    /* spreading the updates over ticks costs little accuracy: within 2x of
     * the every-tick update, and below the 0.01 rad mark (above) */
    CPG_ENSURE(last[4] < 2.0 * last[1] && last[2] < 2.0 * last[1]);
    return 0;
}

/* The round-robin schedule stays RLS: the controller's learned weights are
 * the batch least-squares solution (cpg_lwr_fit_batch, lambda = 1, from
 * P = p0 I and w = 0) over exactly the samples the schedule used. The test
 * recomputes each sample from the public state: the joint's phase and
 * amplitude after the tick and the teaching target of cpg_dmp_teach from the
 * joint's teaching state z before it. */
#define RR_TICKS (4L * T_TICKS)
static cpg_scalar rr_phi[CPG_TYPE_COUNT][2 * RR_TICKS], rr_r[CPG_TYPE_COUNT][2 * RR_TICKS],
    rr_t[CPG_TYPE_COUNT][2 * RR_TICKS];
/* relative to the largest weight: test_lwr's RLS-against-batch bounds (1e-2 rad
 * in Q16.16, 1e-4 in float, for weights ~1), as the rounding of each update
 * scales with the error it corrects (knee weights reach 7 rad here) */
#if defined(CPG_FIXED_POINT)
#define TOL_W_RR 1e-2
#else
#define TOL_W_RR 1e-4
#endif
static int round_robin_is_rls(int every, double max_dw_out[CPG_TYPE_COUNT])
{
    cpg_controller_def d = walk_def(true);
    d.weights[0] = d.weights[1] = NULL;
    d.learn_every = every;
    cpg_controller ctl;
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output out;
    long n_s[CPG_TYPE_COUNT] = {0, 0};
    for (long i = 0; i < RR_TICKS; ++i)
    {
        pattern_sensors(&ctl, &d, i, &in);
        cpg_scalar z_before[CPG_JOINT_COUNT];
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
            z_before[j] = ctl.teach_z[j];
        CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        {
            if (j % every != (int)(i % every))
                continue; /* not this joint's slot */
            const int t = type_of(j);
            cpg_dmp teacher = ctl.dmp[j];
            teacher.z = z_before[j];
            cpg_scalar f;
            CPG_ENSURE_OK(cpg_dmp_teach(&teacher, cpg_mul(d.sign[t], in.q[j]),
                                        cpg_mul(d.sign[t], in.qd[j]), out.omega_hat, S(DT), &f));
            CPG_ENSURE(teacher.z == ctl.teach_z[j]); /* the controller's own teaching step */
            rr_phi[t][n_s[t]] = out.phi[j];
            rr_r[t][n_s[t]] = ctl.gait.osc[j].r;
            rr_t[t][n_s[t]] = f;
            ++n_s[t];
        }
    }
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
    {
        cpg_lwr batch;
        cpg_lwr_def ld = d.lwr;
        CPG_ENSURE_OK(cpg_lwr_init(&batch, &ld, lwr_storage, CPG_LWR_STORAGE_LEN(NB, 1)));
        CPG_ENSURE_OK(cpg_lwr_fit_batch(&batch, rr_phi[t], rr_r[t], rr_t[t], (size_t)n_s[t]));
        double max_dw = 0.0, max_w = 0.0;
        for (int i = 0; i < 2 * NB; ++i)
        {
            max_dw = fmax(max_dw, fabs(D(ctl.lwr[t].w[i]) - D(batch.w[i])));
            max_w = fmax(max_w, fabs(D(batch.w[i])));
        }
        printf("     learn_every %d, type %d: %ld samples, max |w_rls - w_batch| = %.3g rad "
               "(max |w| %.3g)\n",
               every, t, n_s[t], max_dw, max_w);
        CPG_ENSURE(n_s[t] == 2 * RR_TICKS / every && max_w > 0.1);
        CPG_ENSURE_NEAR(max_dw, 0.0, TOL_W_RR * max_w);
        max_dw_out[t] = max_dw;
    }
    return 0;
}

static int test_controller_round_robin_is_rls(void)
{
    double dw[3][CPG_TYPE_COUNT];
    if (round_robin_is_rls(4, dw[2]) || round_robin_is_rls(2, dw[1]) ||
        round_robin_is_rls(1, dw[0]))
        return 1;
    return 0;
}

/* FNV-1a over the bytes of n values. */
static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    for (size_t i = 0; i < n; ++i)
    {
        h ^= b[i];
        h *= 1099511628211ull;
    }
    return h;
}

/* Hash of the documented state after 10 000 ticks of synthetic walking (with
 * a step-time jitter so omega_hat adapts): every output of every tick, the
 * DMP, oscillator, gait and PD fields, and the weights. */
static int run_hash(bool learn, uint64_t *hash)
{
    cpg_controller_def d = walk_def(learn);
    d.startup_duration = S(0.3);
    cpg_controller ctl;
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output out;
    uint64_t h = 1469598103934665603ull;
    for (long i = 0; i < 10000; ++i)
    {
        contacts(i + (i / 1000) * 13, in.contact);
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        {
            in.q[j] = S(0.3 * sin(0.013 * (double)i + j));
            in.qd[j] = S(0.3 * 0.013 / DT * cos(0.013 * (double)i + j));
        }
        CPG_ENSURE_OK(cpg_controller_tick(&ctl, &in, S(DT), &out));
        h = fnv(h, out.torque, sizeof out.torque);
        h = fnv(h, out.q_des, sizeof out.q_des);
        h = fnv(h, out.phi, sizeof out.phi);
        h = fnv(h, &out.omega_hat, sizeof out.omega_hat);
        h = fnv(h, &out.heel_strike, sizeof out.heel_strike);
    }
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
    {
        const cpg_scalar v[8] = {ctl.dmp[j].y,  ctl.dmp[j].z,        ctl.dmp[j].ydot,
                                 ctl.dmp[j].f,  ctl.gait.osc[j].phi, ctl.gait.osc[j].r,
                                 ctl.pd[j].tau, ctl.pd[j].tau_peak};
        h = fnv(h, v, sizeof v);
        h = fnv(h, &ctl.pd[j].n_saturated, sizeof ctl.pd[j].n_saturated);
    }
    h = fnv(h, &ctl.gait.omega_hat, sizeof ctl.gait.omega_hat);
    h = fnv(h, &ctl.gait.steps, sizeof ctl.gait.steps);
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
        h = fnv(h, ctl.lwr[t].w, sizeof(cpg_scalar) * 2u * NB);
    CPG_ENSURE(out.mode == CPG_MODE_WALK && out.steps > 20);
    *hash = h;
    return 0;
}

/* weights_in_place (a model in flash): the same outputs as the copying
 * init bit for bit at every tick (start-up, walking, heel strikes), the
 * regressors read the def's arrays (not changed), storage is the centre tables
 * only; refused with learning, a NULL weights pointer or short storage (the
 * controller byte for byte unchanged); set_weights is CPG_ERR_STATE. */
static cpg_scalar ip_storage[CPG_CONTROLLER_STORAGE_LEN_IN_PLACE(NB)];
static int test_controller_weights_in_place(void)
{
    CPG_ENSURE_OK(fit_weights());
    cpg_controller_def d = walk_def(false);
    d.startup_duration = S(0.3);
    cpg_controller a, b;
    CPG_ENSURE_OK(cpg_controller_init(&a, &d, storage, sizeof storage / sizeof storage[0]));
    d.weights_in_place = true;
    CPG_ENSURE_OK(cpg_controller_init(&b, &d, ip_storage, CPG_CONTROLLER_STORAGE_LEN_IN_PLACE(NB)));
    CPG_ENSURE(sizeof ip_storage == 2u * NB * sizeof(cpg_scalar));
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
        CPG_ENSURE(b.lwr[t].w == w_fit[t] && memcmp(a.lwr[t].w, w_fit[t], sizeof w_fit[t]) == 0);
    cpg_scalar w_copy[CPG_TYPE_COUNT][2 * NB];
    memcpy(w_copy, w_fit, sizeof w_copy);
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output oa, ob;
    for (long i = 0; i < 4000; ++i)
    {
        contacts(i + (i / 1000) * 13, in.contact);
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        {
            in.q[j] = S(0.3 * sin(0.013 * (double)i + j));
            in.qd[j] = S(0.3 * 0.013 / DT * cos(0.013 * (double)i + j));
        }
        CPG_ENSURE_OK(cpg_controller_tick(&a, &in, S(DT), &oa));
        CPG_ENSURE_OK(cpg_controller_tick(&b, &in, S(DT), &ob));
        CPG_ENSURE(memcmp(&oa, &ob, sizeof oa) == 0);
    }
    CPG_ENSURE(oa.mode == CPG_MODE_WALK && oa.steps > 5);
    CPG_ENSURE(memcmp(w_copy, w_fit, sizeof w_copy) == 0);

    /* set_weights: refused, nothing changes */
    unsigned char before[sizeof b];
    memcpy(before, &b, sizeof b);
    CPG_ENSURE_STATUS(cpg_controller_set_weights(&b, CPG_TYPE_HIP, w_copy[0], 2 * NB),
                      CPG_ERR_STATE);
    CPG_ENSURE(memcmp(before, &b, sizeof b) == 0);

    /* refusals of init: the controller and the storage unchanged */
    cpg_scalar st_before[CPG_CONTROLLER_STORAGE_LEN_IN_PLACE(NB)];
    memcpy(st_before, ip_storage, sizeof ip_storage);
    cpg_controller_def bad = d;
    bad.lwr.learn = true;
    CPG_ENSURE_STATUS(cpg_controller_init(&b, &bad, storage, sizeof storage / sizeof storage[0]),
                      CPG_ERR_ARG);
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
    {
        bad = d;
        bad.weights[t] = NULL;
        CPG_ENSURE_STATUS(cpg_controller_init(&b, &bad, ip_storage, 2 * NB), CPG_ERR_ARG);
    }
    CPG_ENSURE_STATUS(cpg_controller_init(&b, &d, ip_storage, 2 * NB - 1), CPG_ERR_STORAGE);
    CPG_ENSURE(memcmp(before, &b, sizeof b) == 0);
    CPG_ENSURE(memcmp(st_before, ip_storage, sizeof ip_storage) == 0);
    return 0;
}

/* cpg_controller_restore: a copy of an in-place controller just after init
 * (the image a firmware keeps in flash) restored into another gives the
 * outputs of the init'ed one bit for bit, its DMPs on its own regressors (not
 * the image's);
 * restored from a running controller it continues as that one (a
 * checkpoint); an image of any other shape (every index the tick takes from
 * it) is refused with the target byte for byte unchanged. */
static cpg_scalar rs_storage[CPG_CONTROLLER_STORAGE_LEN_IN_PLACE(NB)];
static int test_controller_restore(void)
{
    CPG_ENSURE_OK(fit_weights());
    cpg_controller_def d = walk_def(false);
    d.startup_duration = S(0.3);
    d.weights_in_place = true;
    static cpg_controller a, image, c;
    CPG_ENSURE_OK(cpg_controller_init(&a, &d, rs_storage, CPG_CONTROLLER_STORAGE_LEN_IN_PLACE(NB)));
    image = a;
    memset(&c, 0x5a, sizeof c);
    CPG_ENSURE_OK(cpg_controller_restore(&c, &image));
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        CPG_ENSURE(c.dmp[j].lwr == &c.lwr[j == CPG_JOINT_L_HIP || j == CPG_JOINT_R_HIP ? 0 : 1]);
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output oa, oc;
    for (long i = 0; i < 4000; ++i)
    {
        contacts(i + (i / 1000) * 13, in.contact);
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
            in.q[j] = S(0.3 * sin(0.013 * (double)i + j));
        CPG_ENSURE_OK(cpg_controller_tick(&a, &in, S(DT), &oa));
        CPG_ENSURE_OK(cpg_controller_tick(&c, &in, S(DT), &oc));
        CPG_ENSURE(memcmp(&oa, &oc, sizeof oa) == 0);
        if (i == 2500) /* a checkpoint of the walking controller */
            CPG_ENSURE_OK(cpg_controller_restore(&c, &a));
    }
    CPG_ENSURE(oa.mode == CPG_MODE_WALK && oa.steps > 5);

    /* refusals: NULL, and every way an image can have another shape */
    unsigned char before[sizeof c];
    memcpy(before, &c, sizeof c);
    CPG_ENSURE_STATUS(cpg_controller_restore(NULL, &image), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_controller_restore(&c, NULL), CPG_ERR_ARG);
    static cpg_controller bad;
    for (int k = 0; k < 16; ++k)
    {
        bad = image;
        switch (k)
        {
        case 13:
            bad.def.retract_q = S(0.6); /* the tick adds it unchecked: |retract_q| <= 0.5 */
            break;
        case 14:
            bad.place_a = S(1.5); /* the placement filter's step, used unchecked: in [0, 1] */
            break;
        case 15:
            bad.place_a = S(-0.25);
            break;
        case 0:
            bad.def.weights_in_place = false;
            break;
        case 1:
            bad.def.learn = true;
            break;
        case 2:
            bad.lwr[1].n_basis = NB - 1;
            break;
        case 3:
            bad.lwr[0].n_basis = 1;
            bad.lwr[1].n_basis = 1;
            break;
        case 4:
            bad.lwr[1].sin_c = bad.lwr[1].cos_c;
            break;
        case 5:
            bad.lwr[0].w = NULL;
            break;
        case 6:
            bad.lwr[1].P = rs_storage;
            break;
        case 7:
            bad.lwr[0].n_half = (CPG_LWR_MAX_WINDOW + 1) / 2;
            break;
        case 8:
            bad.mode = CPG_MODE_FAULT;
            break;
        case 9:
            bad.lwr[1].dc = cpg_add(bad.lwr[1].dc, bad.lwr[1].dc);
            break;
        case 10:
            bad.lwr[0].n_half = (NB - 1) / 2 + 1; /* within the window limit, not N */
            break;
        case 11:
            bad.def.startup_leg = CPG_LEG_COUNT;
            break;
        default:
            for (int t = 0; t < CPG_TYPE_COUNT; ++t)
                bad.lwr[t].cos_c = bad.lwr[t].sin_c = NULL;
            break;
        }
        CPG_ENSURE_STATUS(cpg_controller_restore(&c, &bad), CPG_ERR_ARG);
        CPG_ENSURE(memcmp(before, &c, sizeof c) == 0);
    }
    /* a copying (not in-place) controller is not an image */
    d.weights_in_place = false;
    static cpg_controller copying;
    CPG_ENSURE_OK(cpg_controller_init(&copying, &d, storage, sizeof storage / sizeof storage[0]));
    CPG_ENSURE_STATUS(cpg_controller_restore(&c, &copying), CPG_ERR_ARG);
    CPG_ENSURE(memcmp(before, &c, sizeof c) == 0);
    return 0;
}

/* Determinism: two fresh instances fed the same 10 000 ticks end in the same
 * state (no hidden global state, no uninitialised reads). The value itself
 * depends on the build (float vs Q16.16, libm), so it is printed, not stored. */
static int test_controller_determinism(void)
{
    for (int learn = 0; learn < 2; ++learn)
    {
        uint64_t a, b;
        if (run_hash(learn != 0, &a) || run_hash(learn != 0, &b))
            return 1;
        printf("     state hash after 10000 ticks (learning %s): %016llx\n", learn ? "on" : "off",
               (unsigned long long)a);
        CPG_ENSURE(a == b);
    }
    /* reset returns to the post-init state: the same run after reset matches */
    cpg_controller_def d = walk_def(false);
    cpg_controller c1, c2;
    static cpg_scalar st2[CPG_CONTROLLER_STORAGE_LEN(NB, 1)];
    CPG_ENSURE_OK(cpg_controller_init(&c1, &d, storage, sizeof storage / sizeof storage[0]));
    CPG_ENSURE_OK(cpg_controller_init(&c2, &d, st2, sizeof st2 / sizeof st2[0]));
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output o1, o2;
    for (long i = 0; i < 1500; ++i)
    {
        contacts(i, in.contact);
        CPG_ENSURE_OK(cpg_controller_tick(&c1, &in, S(DT), &o1));
    }
    cpg_controller_reset(&c1);
    for (long i = 0; i < 3000; ++i)
    {
        contacts(i, in.contact);
        in.q[0] = S(0.001 * (double)(i % 100));
        CPG_ENSURE_OK(cpg_controller_tick(&c1, &in, S(DT), &o1));
        CPG_ENSURE_OK(cpg_controller_tick(&c2, &in, S(DT), &o2));
        CPG_ENSURE(memcmp(o1.torque, o2.torque, sizeof o1.torque) == 0);
        CPG_ENSURE(memcmp(o1.q_des, o2.q_des, sizeof o1.q_des) == 0);
    }
    return 0;
}

/* cpg_controller_run_us checks its pointers, runs nothing for n = 0, and a
 * right-leg start-up is accepted. */
static int test_controller_run_us_arguments(void)
{
    cpg_controller_def d = walk_def(false);
    d.startup_leg = CPG_LEG_RIGHT;
    cpg_controller ctl;
    CPG_ENSURE_OK(cpg_controller_init(&ctl, &d, storage, sizeof storage / sizeof storage[0]));
    cpg_sensors in;
    memset(&in, 0, sizeof in);
    cpg_output out;
    const long a0 = cpg_test_asserts;
    CPG_ENSURE_STATUS(cpg_controller_run_us(NULL, &in, 1000u, 1, &out), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_controller_run_us(&ctl, NULL, 1000u, 1, &out), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_controller_run_us(&ctl, &in, 1000u, 1, NULL), CPG_ERR_ARG);
    CPG_ENSURE(cpg_test_asserts == a0 + 3);
    CPG_ENSURE_OK(cpg_controller_run_us(&ctl, &in, 1000u, 0, &out));
    CPG_ENSURE(ctl.time == S(0.0));
    return 0;
}

int main(int argc, char **argv)
{
    cpg_test_init(argc, argv);
    int cpg_failures = 0;
    if (fit_weights())
        return 1;
    CPG_RUN(test_controller_defaults);
    CPG_RUN(test_controller_walk_follows_pattern);
    CPG_RUN(test_controller_startup);
    CPG_RUN(test_controller_startup_early_touchdown);
    CPG_RUN(test_controller_bad_sensors);
    CPG_RUN(test_controller_bad_defs);
    CPG_RUN(test_controller_def_set_model);
    CPG_RUN(test_controller_fault_mode);
    CPG_RUN(test_controller_torque_contract);
    CPG_RUN(test_controller_failed_init_changes_nothing);
    CPG_RUN(test_controller_time_base_us);
    CPG_RUN(test_controller_more_refusals);
    CPG_RUN(test_controller_run_us_arguments);
    CPG_RUN(test_controller_phase_coupling);
    CPG_RUN(test_controller_level);
    CPG_RUN(test_controller_level_geometry);
    CPG_RUN(test_controller_retraction);
    CPG_RUN(test_controller_placement);
    CPG_RUN(test_controller_placement_edges);
    CPG_RUN(test_controller_run_batch);
    CPG_RUN(test_controller_forcing_per_joint);
    CPG_RUN(test_controller_online_learning);
    CPG_RUN(test_controller_round_robin_is_rls);
    CPG_RUN(test_controller_determinism);
    CPG_RUN(test_controller_weights_in_place);
    CPG_RUN(test_controller_restore);
    return cpg_test_finish(cpg_failures);
}
