// SPDX-License-Identifier: Apache-2.0
#include "cpg/controller.h"

#include "core.h"

#include <string.h>

/* CPG_ONLINE_LEARNING=0 (CMake option CPG_ONLINE_LEARNING=OFF) compiles the
 * on-line learning path out of the tick (about 0.9 KB of flash on a Cortex-M4F);
 * a def with lwr.learn = true is then CPG_ERR_ARG. */
#if !defined(CPG_ONLINE_LEARNING)
#define CPG_ONLINE_LEARNING 1
#endif

/* Pre-run grid for placing the DMPs on their limit cycle: phase steps per period. */
#define CYCLE_STEPS 1000
#define CYCLE_PERIODS 3

static int type_of(int joint)
{
    return (joint == CPG_JOINT_L_HIP || joint == CPG_JOINT_R_HIP) ? CPG_TYPE_HIP : CPG_TYPE_KNEE;
}

static int leg_of(int joint)
{
    return joint < CPG_JOINT_R_HIP ? CPG_LEG_LEFT : CPG_LEG_RIGHT;
}

/* sign v for a robot sign of -1 (neg) or +1: the product, exactly, without a multiply */
static cpg_scalar signed_by(bool neg, cpg_scalar v)
{
    return neg ? cpg_neg(v) : v;
}

/* The DMP def of joint type t as given to init: dmp[t] (the left hip, the
 * left knee) holds it since init but for y0 and z0; y0 is never read back
 * (reset and the cycle pre-run set it), z0 is kept. */
static cpg_dmp_def controller_dmp_def(const cpg_controller *ctl, int t)
{
    const cpg_dmp_kept *k = &ctl->dmp[t].def;
    cpg_dmp_def dd = cpg_dmp_default_def();
    dd.alpha_z = k->alpha_z;
    dd.beta_z = k->beta_z;
    dd.y_m = k->y_m;
    dd.target = (cpg_dmp_target)k->target;
    dd.z0 = ctl->def.z0[t];
    return dd;
}

size_t cpg_controller_storage_len(int n_basis, bool learn)
{
    size_t n = cpg_lwr_storage_len(n_basis, learn);
    return n == 0 ? 0 : CPG_CONTROLLER_STORAGE_LEN(n_basis, learn);
}

cpg_controller_def cpg_controller_default_def(void)
{
    cpg_controller_def d;
    memset(&d, 0, sizeof d);
    /* field by field: a struct copy may carry the callee's padding bytes, and a def is
     * compared byte for byte (tests/python/test_bindings.py) */
    const cpg_lwr_def lwr = cpg_lwr_default_def();
    d.lwr.n_basis = lwr.n_basis;
    d.lwr.kernel = lwr.kernel;
    d.lwr.h = lwr.h;
    d.lwr.psi_min = lwr.psi_min;
    d.lwr.lambda = lwr.lambda;
    d.lwr.p0 = lwr.p0;
    d.lwr.internal_cookie = lwr.internal_cookie;
    d.lwr.learn = false;
    d.weights[CPG_TYPE_HIP] = NULL;
    d.weights[CPG_TYPE_KNEE] = NULL;
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
        d.dmp[t] = cpg_dmp_default_def();
    d.dmp[CPG_TYPE_HIP].y_m = CPG_S(0.0); /* Table II */
    d.dmp[CPG_TYPE_KNEE].y_m = CPG_S(0.35);
    d.sign[CPG_TYPE_HIP] = CPG_S(-1.0); /* footnote 3 */
    d.sign[CPG_TYPE_KNEE] = CPG_S(1.0);
    d.gait = cpg_gait_default_def();
    d.gait.r0 = CPG_S(0.7); /* Table II */
    d.pd[CPG_TYPE_HIP] = cpg_pd_default_def();
    d.pd[CPG_TYPE_KNEE] = cpg_pd_default_def();
    d.pd[CPG_TYPE_KNEE].kp = CPG_S(6.0);
    d.startup_duration = CPG_S(0.5);
    d.startup_knee_lift = CPG_S(0.4);
    d.startup_timeout = CPG_S(0.5);
    d.startup_leg = CPG_LEG_LEFT;
    d.phase_coupling = CPG_S(0.0); /* the paper's reset-only network */
    d.phase_error_max = CPG_S(0.5);
    d.level_gain = CPG_S(0.0); /* the paper: no calibration */
    d.level_shank_ratio = CPG_S(1.0);
    d.level_offset_max = CPG_S(0.02);
    d.retract_angle = CPG_S(0.0); /* the paper: the pattern only */
    d.retract_phase = CPG_S(5.4);
    d.place_gain = CPG_S(0.0); /* the paper: no placement */
    d.place_speed = CPG_S(0.8);
    d.place_filter = CPG_S(0.01);
    d.thigh_length = CPG_S(0.2); /* Table I */
    d.q_limit = CPG_S(6.28318530717959);
    d.dt_max = CPG_S(0.02);
    d.learn_every = 4; /* one joint's RLS update per tick (controller.h) */
    d.internal_cookie = CPG_COOKIE;
    return d;
}

cpg_status cpg_controller_def_set_model(cpg_controller_def *def, int n_basis, cpg_kernel kernel,
                                        cpg_scalar h, cpg_scalar alpha_z, cpg_scalar beta_z,
                                        const cpg_scalar *w_hip, const cpg_scalar *w_knee)
{
    CPG_CHECK(def != NULL && w_hip != NULL && w_knee != NULL, CPG_ERR_ARG);
    CPG_CHECK(def->internal_cookie == CPG_COOKIE, CPG_ERR_ARG);
    if (n_basis < 2 || n_basis > CPG_LWR_MAX_BASIS ||
        (kernel != CPG_KERNEL_VON_MISES && kernel != CPG_KERNEL_GAUSSIAN))
        return CPG_ERR_ARG;
    cpg_status s = cpg_check_range(h, CPG_LWR_H_MIN, CPG_LWR_H_MAX);
    s = cpg_status_worst(s, cpg_check_range(alpha_z, CPG_DMP_GAIN_MIN, CPG_DMP_GAIN_MAX));
    s = cpg_status_worst(s, cpg_check_range(beta_z, CPG_DMP_GAIN_MIN, CPG_DMP_GAIN_MAX));
    s = cpg_status_worst(s, cpg_lwr_check_weights(w_hip, 2 * n_basis));
    s = cpg_status_worst(s, cpg_lwr_check_weights(w_knee, 2 * n_basis));
    if (s != CPG_OK)
        return s;
    def->lwr.n_basis = n_basis;
    def->lwr.kernel = kernel;
    def->lwr.h = h;
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
    {
        def->dmp[t].alpha_z = alpha_z;
        def->dmp[t].beta_z = beta_z;
    }
    def->weights[CPG_TYPE_HIP] = w_hip;
    def->weights[CPG_TYPE_KNEE] = w_knee;
    return CPG_OK;
}

/* cpg_dmp_step on a regressor view (which may have no weights). The phase
 * is on the grid and r is the validated r0: only the DMP step can fail (a
 * diverging model). */
static cpg_status controller_dmp_step(cpg_dmp *dmp, const cpg_lwr *lwr, const cpg_osc *osc,
                                      cpg_scalar dt)
{
    cpg_scalar f = CPG_S(0.0); /* also the forcing term of zero weights (a view without w) */
    if (lwr->w != NULL)
        (void)cpg_lwr_predict(lwr, osc->phi, osc->r, &f);
    return cpg_dmp_step_f(dmp, osc, f, dt);
}

/* Run the DMP of one joint type over whole periods on a fixed phase grid and
 * record (y, z) at phase 0 and pi. The limit cycle does not depend on omega.
 * Results go to cy/cz only on success. */
static cpg_status controller_find_cycle(cpg_scalar r0, const cpg_dmp_def *dmp_def,
                                        const cpg_lwr *lwr, cpg_scalar cy[2], cpg_scalar cz[2])
{
    cpg_dmp dmp;
    cpg_osc osc;
    cpg_osc_def od = cpg_osc_default_def();
    od.omega = CPG_S(1.0);
    od.r0 = r0;
    od.r_init = r0;
    /* both defs were validated by the gait and DMP inits */
    (void)cpg_osc_init(&osc, &od);
    cpg_dmp_def dd = *dmp_def;
    dd.y0 = dd.y_m;
    (void)cpg_dmp_init(&dmp, &dd, lwr);
    cpg_status s = CPG_OK;
    cpg_scalar y_pi = CPG_S(0.0), z_pi = CPG_S(0.0);
    const cpg_scalar dphi = cpg_div(CPG_TWO_PI, cpg_from_int(CYCLE_STEPS));
    for (int i = 0; i < CYCLE_PERIODS * CYCLE_STEPS && s == CPG_OK; ++i)
    {
        if (i == (CYCLE_PERIODS - 1) * CYCLE_STEPS + CYCLE_STEPS / 2)
        {
            y_pi = dmp.y;
            z_pi = dmp.z;
        }
#if defined(CPG_FIXED_POINT)
        /* 2pi / CYCLE_STEPS is not a whole number of LSBs: place each grid
         * phase to the nearest LSB and step by the difference, so that a
         * period is exactly 2pi and the cycle matches the float build's */
        const cpg_scalar phi_next = cpg_div(cpg_mul(cpg_from_int(i % CYCLE_STEPS + 1), CPG_TWO_PI),
                                            cpg_from_int(CYCLE_STEPS));
        (void)cpg_osc_reset_phase(&osc, cpg_div(cpg_mul(cpg_from_int(i % CYCLE_STEPS), CPG_TWO_PI),
                                                cpg_from_int(CYCLE_STEPS)));
        s = controller_dmp_step(&dmp, lwr, &osc, cpg_sub(phi_next, osc.phi));
        (void)dphi;
#else
        /* exact phase on the grid, so period ends land on phase 0 */
        (void)cpg_osc_reset_phase(&osc, cpg_mul(cpg_from_int(i % CYCLE_STEPS), dphi));
        s = controller_dmp_step(&dmp, lwr, &osc, dphi);
#endif
    }
    if (s == CPG_OK)
    {
        cy[0] = dmp.y;
        cz[0] = dmp.z;
        cy[1] = y_pi;
        cz[1] = z_pi;
    }
    return s;
}

/* Every scalar field of the def against its range (controller.h); the
 * modules' defs are checked by their inits. */
static cpg_status controller_check_def(const cpg_controller_def *d)
{
    cpg_status s = cpg_check_range(d->startup_duration, CPG_S(0.0), CPG_CONTROLLER_TIME_MAX);
    s = cpg_status_worst(s, cpg_check_range(d->startup_knee_lift, cpg_neg(CPG_PI), CPG_PI));
    s = cpg_status_worst(s,
                         cpg_check_range(d->startup_timeout, CPG_S(0.0), CPG_CONTROLLER_TIME_MAX));
    s = cpg_status_worst(s, cpg_check_range(d->phase_coupling, CPG_S(0.0), CPG_S(1000.0)));
    s = cpg_status_worst(s, cpg_check_range(d->phase_error_max, CPG_S(1e-3), CPG_PI));
    s = cpg_status_worst(s, cpg_check_range(d->level_gain, CPG_S(0.0), CPG_S(1.0)));
    s = cpg_status_worst(
        s, cpg_check_range(d->level_shank_ratio, CPG_S(1e-3), CPG_CONTROLLER_SHANK_RATIO_MAX));
    s = cpg_status_worst(s, cpg_check_range(d->level_offset_max, CPG_S(0.0), CPG_S(0.5)));
    s = cpg_status_worst(s, cpg_check_range(d->retract_angle, CPG_S(0.0), CPG_S(0.5)));
    s = cpg_status_worst(s, cpg_check_range(d->retract_phase, CPG_S(0.0), CPG_TWO_PI));
    s = cpg_status_worst(s, cpg_check_range(d->place_gain, CPG_S(0.0), CPG_S(2.0)));
    s = cpg_status_worst(s, cpg_check_range(d->place_speed, CPG_S(0.0), CPG_S(10.0)));
    s = cpg_status_worst(s, cpg_check_range(d->place_filter, CPG_S(0.0), CPG_S(1.0)));
    s = cpg_status_worst(s, cpg_check_range(d->thigh_length, CPG_S(1e-3), CPG_S(10.0)));
    s = cpg_status_worst(s, cpg_check_range(d->q_limit, CPG_S(1e-3), CPG_S(1000.0)));
    s = cpg_status_worst(s, cpg_check_range(d->dt_max, CPG_DT_MIN, CPG_DT_MAX));
    if (s != CPG_OK)
        return s;
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
        if (d->sign[t] != CPG_S(1.0) && d->sign[t] != CPG_S(-1.0))
            return CPG_ERR_ARG;
    if (d->startup_leg != CPG_LEG_LEFT && d->startup_leg != CPG_LEG_RIGHT)
        return CPG_ERR_ARG;
    /* a start-up shorter than 1 ms is a division by (nearly) zero in float and
     * zero in Q16.16: 0 (off) or at least CPG_CONTROLLER_STARTUP_MIN */
    if (d->startup_duration != CPG_S(0.0) && d->startup_duration < CPG_CONTROLLER_STARTUP_MIN)
        return CPG_ERR_ARG;
    /* k_c dt_max <= 1: the relaxation toward the robot phase cannot overshoot
     * in one tick, and a shift never exceeds phase_error_max */
    if (cpg_mul(d->phase_coupling, d->dt_max) > CPG_S(1.0))
        return CPG_ERR_ARG;
    if (d->lwr.learn && !CPG_ONLINE_LEARNING)
        return CPG_ERR_ARG;
    if (d->learn_every != 1 && d->learn_every != 2 && d->learn_every != 4)
        return CPG_ERR_ARG;
    /* weights read in place are read only: both given, no learning */
    if (d->weights_in_place &&
        (d->lwr.learn || d->weights[CPG_TYPE_HIP] == NULL || d->weights[CPG_TYPE_KNEE] == NULL))
        return CPG_ERR_ARG;
    return CPG_OK;
}

/* The regressor pre-run of init, on views without storage (kernels computed
 * on the fly, the def's weights read in place once validated), so that
 * nothing is written before everything is validated and no scratch is needed:
 * the window check and the limit cycle of each type. */
static cpg_status controller_probe(const cpg_controller_def *def, cpg_scalar cy[2][2],
                                   cpg_scalar cz[2][2])
{
    cpg_lwr view;
    cpg_status s = cpg_lwr_init_view(&view, &def->lwr, NULL);
    /* the kernel window bounds the tick's time (and the basis buffer of
     * cpg_lwr_basis users): at most CPG_LWR_MAX_WINDOW kernels per phase */
    if (s == CPG_OK && 2 * view.n_half + 1 > CPG_LWR_MAX_WINDOW)
        s = CPG_ERR_ARG;
    for (int t = 0; t < CPG_TYPE_COUNT && s == CPG_OK; ++t)
    {
        if (def->weights[t] != NULL)
            s = cpg_lwr_check_weights(def->weights[t], 2 * def->lwr.n_basis);
        if (s == CPG_OK)
            s = cpg_lwr_init_view(&view, &def->lwr, def->weights[t]);
        if (s == CPG_OK)
            s = controller_find_cycle(def->gait.r0, &def->dmp[t], &view, cy[t], cz[t]);
    }
    return s;
}

/* The module defs, through their inits on locals (which are then dropped). */
static cpg_status controller_check_modules(const cpg_controller_def *def, const cpg_lwr *any)
{
    cpg_status s;
    {
        cpg_gait g;
        s = cpg_gait_init(&g, &def->gait);
    }
    for (int t = 0; t < CPG_TYPE_COUNT && s == CPG_OK; ++t)
    {
        cpg_pd pd;
        s = cpg_pd_init(&pd, &def->pd[t]);
    }
    for (int t = 0; t < CPG_TYPE_COUNT && s == CPG_OK; ++t)
    {
        cpg_dmp probe;
        s = cpg_dmp_init(&probe, &def->dmp[t], any);
    }
    return s;
}

cpg_status cpg_controller_init(cpg_controller *ctl, const cpg_controller_def *def,
                               cpg_scalar *storage, size_t storage_len)
{
    CPG_CHECK(ctl != NULL && def != NULL && storage != NULL, CPG_ERR_ARG);
    CPG_CHECK(def->internal_cookie == CPG_COOKIE, CPG_ERR_ARG);
    cpg_status s = controller_check_def(def);
    if (s != CPG_OK)
        return s;
    const size_t per = cpg_lwr_storage_len(def->lwr.n_basis, def->lwr.learn);
    if (per == 0)
        return CPG_ERR_ARG;
    const size_t per_shared = CPG_LWR_SHARED_STORAGE_LEN(def->lwr.n_basis, def->lwr.learn);
    if (storage_len < (def->weights_in_place ? CPG_CONTROLLER_STORAGE_LEN_IN_PLACE(def->lwr.n_basis)
                                             : per + per_shared))
        return CPG_ERR_STORAGE;

    /* Validate everything first, into locals (the regressors as views of the
     * def's weights): a failing init leaves *ctl and the storage byte for
     * byte as they were. Only then write both, which cannot fail any more. */
    cpg_scalar cy[CPG_TYPE_COUNT][2], cz[CPG_TYPE_COUNT][2];
    s = controller_check_modules(def, &ctl->lwr[0]);
    if (s == CPG_OK)
        s = controller_probe(def, cy, cz);
    if (s != CPG_OK)
        return s;
    memset(ctl, 0, sizeof *ctl);
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
    {
        ctl->def.z0[t] = def->dmp[t].z0;
        ctl->def.neg[t] = def->sign[t] < CPG_S(0.0);
        for (int i = 0; i < 2; ++i)
        {
            ctl->cycle_y[t][i] = cy[t][i];
            ctl->cycle_z[t][i] = cz[t][i];
        }
    }
    ctl->def.startup_duration = def->startup_duration;
    ctl->def.startup_knee_lift = def->startup_knee_lift;
    ctl->def.startup_timeout = def->startup_timeout;
    ctl->def.startup_leg = (uint8_t)def->startup_leg;
    ctl->def.phase_coupling = def->phase_coupling;
    ctl->def.phase_error_max = def->phase_error_max;
    ctl->def.level_gain = def->level_gain;
    ctl->def.level_shank_ratio = def->level_shank_ratio;
    ctl->def.level_offset_max = def->level_offset_max;
    ctl->def.retract_q = signed_by(def->sign[CPG_TYPE_HIP] > CPG_S(0.0), def->retract_angle);
    ctl->def.retract_phase = def->retract_phase;
    /* v = -((l_t + l_s) sign_h qd_h - l_s sign_k qd_k) (controller.h), times place_gain */
    const cpg_scalar l_shank = cpg_mul(def->level_shank_ratio, def->thigh_length);
    const cpg_scalar g_shank = cpg_mul(def->place_gain, l_shank);
    ctl->def.place_hip = signed_by(def->sign[CPG_TYPE_HIP] > CPG_S(0.0),
                                   cpg_mul(def->place_gain, cpg_add(def->thigh_length, l_shank)));
    ctl->def.place_knee = signed_by(def->sign[CPG_TYPE_KNEE] < CPG_S(0.0), g_shank);
    ctl->def.place_v0 = cpg_mul(def->place_gain, def->place_speed);
    /* a time constant below 1 ms (one tick at 1 kHz) is no filter */
    ctl->def.place_rate =
        def->place_filter >= CPG_S(1e-3) ? cpg_div(CPG_S(1.0), def->place_filter) : CPG_S(0.0);
    ctl->def.q_limit = def->q_limit;
    ctl->def.dt_max = def->dt_max;
    ctl->def.learn = def->lwr.learn;
    ctl->def.learn_every = (uint8_t)def->learn_every;
    ctl->def.weights_in_place = def->weights_in_place;
    /* validated above: these cannot fail */
    (void)cpg_gait_init(&ctl->gait, &def->gait);
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
        (void)cpg_pd_init(&ctl->pd[t], &def->pd[t]);
    /* the knee regressor reuses the hip's centre tables (same kernels) */
    /* Views of the def's weights sharing one centre table (the layout of
     * cpg_lwr_init and cpg_lwr_init_shared: hip w, cos, sin, P; knee w, P);
     * with weights_in_place they stay views (read only: no learning,
     * set_weights refused) and storage holds the tables only; otherwise each
     * gets its weights (and P) in storage and a copy of the def's weights. */
    const int n = def->lwr.n_basis;
    cpg_lwr *const hip = &ctl->lwr[CPG_TYPE_HIP], *const knee = &ctl->lwr[CPG_TYPE_KNEE];
    (void)cpg_lwr_init_view(hip, &def->lwr, def->weights[CPG_TYPE_HIP]);
    (void)cpg_lwr_init_view(knee, &def->lwr, def->weights[CPG_TYPE_KNEE]);
    cpg_scalar *const tables = def->weights_in_place ? storage : storage + 2 * n;
    cpg_lwr_set_centres(hip, tables, tables + n);
    knee->cos_c = hip->cos_c;
    knee->sin_c = hip->sin_c;
    if (!def->weights_in_place)
    {
        const bool learn = def->lwr.learn;
        cpg_lwr_attach(hip, storage, learn ? storage + 4 * n : NULL);
        cpg_lwr_attach(knee, storage + per, learn ? storage + per + 2 * n : NULL);
    }
    const size_t n_w = sizeof(cpg_scalar) * 2u * (size_t)n;
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
    {
        if (def->weights[t] != NULL && !def->weights_in_place) /* validated by the probe */
            memcpy(ctl->lwr[t].w, def->weights[t], n_w);
        /* dmp[t] keeps the type's def (controller_dmp_def); reset places it */
        (void)cpg_dmp_init(&ctl->dmp[t], &def->dmp[t], &ctl->lwr[t]);
    }
    cpg_controller_reset(ctl);
    return CPG_OK;
}

void cpg_controller_reset(cpg_controller *ctl)
{
    if (ctl == NULL)
        return;
    cpg_gait_reset(&ctl->gait);
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
    {
        const int t = type_of(j);
        const int ph = leg_of(j) == CPG_LEG_LEFT ? 0 : 1; /* gait starts left at 0, right at pi */
        cpg_dmp_def dd = controller_dmp_def(ctl, t);
        dd.y0 = ctl->cycle_y[t][ph];
        dd.z0 = ctl->cycle_z[t][ph];
        (void)cpg_dmp_init(&ctl->dmp[j], &dd, &ctl->lwr[t]);
        ctl->teach_z[j] = dd.z0;
        /* pd[0] and pd[1] (L hip, L knee) hold the hip and knee gains since init */
        ctl->pd[j].def = ctl->pd[t].def;
        cpg_pd_reset(&ctl->pd[j]);
        ctl->q_start[j] = CPG_S(0.0);
    }
    ctl->time = CPG_S(0.0);
    ctl->hip_offset = CPG_S(0.0);
    ctl->place_v = CPG_S(0.0);
    ctl->place_a = CPG_S(0.0);
    ctl->place_dt = CPG_S(0.0); /* no tick yet: dt > 0 makes the first tick set place_a */
#if defined(CPG_FIXED_POINT)
    ctl->time_sub = 0x800u;
#endif
    ctl->started = false;
    ctl->lead_lifted = false;
    ctl->learn_slot = 0;
    ctl->mode = ctl->def.startup_duration > CPG_S(0.0) ? CPG_MODE_STARTUP : CPG_MODE_WALK;
}

cpg_status cpg_controller_restore(cpg_controller *ctl, const cpg_controller *image)
{
    CPG_CHECK(ctl != NULL && image != NULL, CPG_ERR_ARG);
    /* the shape init gives a controller reading its weights in place: checked,
     * because a wrong pointer here would be read by every tick */
    const cpg_lwr *const hip = &image->lwr[CPG_TYPE_HIP];
    const int n = hip->n_basis;
    bool ok = image->def.weights_in_place && !image->def.learn && n >= 2 &&
              n <= CPG_LWR_MAX_BASIS && hip->cos_c != NULL && hip->sin_c == hip->cos_c + n &&
              (image->mode == CPG_MODE_STARTUP || image->mode == CPG_MODE_WALK) &&
              image->def.startup_leg <= CPG_LEG_RIGHT &&     /* an index of the contacts */
              cpg_abs(image->def.retract_q) <= CPG_S(0.5) && /* the tick adds it unchecked */
              image->place_a >= CPG_S(0.0) && image->place_a <= CPG_S(1.0); /* a factor, too */
    /* the kernel window's index arithmetic relies on dc = 2 pi / N and n_half <= (N - 1) / 2 */
    const cpg_scalar dc = ok ? cpg_div(CPG_TWO_PI, cpg_from_int(n)) : CPG_S(0.0);
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
    {
        const cpg_lwr *const l = &image->lwr[t];
        ok = ok && l->n_basis == n && l->dc == dc && l->w != NULL && l->P == NULL &&
             l->cos_c == hip->cos_c && l->sin_c == hip->sin_c && l->n_half >= 0 &&
             l->n_half <= (n - 1) / 2 && 2 * l->n_half + 1 <= CPG_LWR_MAX_WINDOW;
    }
    CPG_CHECK(ok, CPG_ERR_ARG);
    *ctl = *image;
    for (int j = 0; j < CPG_JOINT_COUNT; ++j) /* the image's own pointers are not used */
        ctl->dmp[j].lwr = &ctl->lwr[type_of(j)];
    return CPG_OK;
}

static cpg_status controller_check_sensors(const cpg_controller *ctl, const cpg_sensors *in,
                                           cpg_tstep ts)
{
    /* one pass; a non-finite value wins over an out-of-range one */
    cpg_status s = cpg_tstep_check(ts);
#if defined(CPG_FIXED_POINT)
    if (s == CPG_OK && ts.dt_q28 > ctl->def.dt_max * 4096) /* the exact step, not its rounding */
#else
    if (s == CPG_OK && ts.dt > ctl->def.dt_max)
#endif
        s = CPG_ERR_ARG;
    /* one compare per value (a NaN fails it), a branch not taken; the status only on a failure */
    bool ok = true;
    for (int j = 0; j < CPG_JOINT_COUNT && ok; ++j)
        ok = cpg_abs(in->q[j]) <= ctl->def.q_limit && cpg_abs(in->qd[j]) <= CPG_VALUE_MAX;
    for (int j = 0; j < CPG_JOINT_COUNT && !ok; ++j)
    {
        s = cpg_status_worst(s, cpg_check_abs(in->q[j], ctl->def.q_limit));
        s = cpg_status_worst(s, cpg_check_abs(in->qd[j], CPG_VALUE_MAX));
    }
    return s;
}

/* The hand-over to the CPG: the touchdown of the leading leg is the CPG's
 * first heel strike; every DMP is placed on its limit cycle at the phase its
 * leg is reset to. */
CPG_NOINLINE static cpg_status controller_enter_walk(cpg_controller *ctl, const cpg_sensors *in,
                                                     cpg_output *out)
{
    const int leg = ctl->def.startup_leg;
    cpg_gait_event ev;
    const cpg_status s = cpg_gait_start(&ctl->gait, leg, in->contact, &ev);
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
    {
        const int t = type_of(j);
        const int ph = leg_of(j) == leg ? 0 : 1;
        (void)cpg_dmp_set_state(&ctl->dmp[j], ctl->cycle_y[t][ph], ctl->cycle_z[t][ph]);
        ctl->teach_z[j] = ctl->cycle_z[t][ph];
    }
    ctl->mode = CPG_MODE_WALK;
    out->heel_strike = ev.heel_strike;
    return s;
}

/* Joint j's angle reading, a hip's less the level calibration's estimate (0 when it is
 * off); no copy of the sensors, which would grow the tick's stack. */
static cpg_scalar controller_q(const cpg_controller *ctl, const cpg_sensors *in, int j)
{
    return (j & 1) == 0 ? cpg_sub(in->q[j], ctl->hip_offset) : in->q[j]; /* L_HIP 0, R_HIP 2 */
}

/* Phase coupling: shift every phase by k_c dt clamp(dphi_r), dphi_r the
 * stance hip's tracking error over the slope of its pattern (q_des, qd_des of
 * the last tick; dq_des/dphi = qd_des / omega_hat). |shift| <= phase_error_max
 * <= pi because k_c dt <= 1; the legs stay pi apart. */
CPG_NOINLINE static cpg_status controller_phase_couple(cpg_controller *ctl, const cpg_sensors *in,
                                                       cpg_tstep ts)
{
    const cpg_controller_kept *d = &ctl->def;
    const int leg = ctl->gait.stance_leg;
    if (leg == CPG_LEG_NONE || d->phase_coupling <= CPG_S(0.0))
        return CPG_OK;
    const int j = leg == CPG_LEG_LEFT ? CPG_JOINT_L_HIP : CPG_JOINT_R_HIP;
    const bool neg = d->neg[CPG_TYPE_HIP];
    const cpg_scalar slope_w = signed_by(neg, ctl->dmp[j].ydot); /* dq_des/dphi * omega_hat */
    if (cpg_abs(slope_w) < cpg_mul(CPG_S(0.05), ctl->gait.omega_hat))
        return CPG_OK; /* near a turning point the estimate is ill-conditioned */
    const cpg_scalar err = cpg_sub(controller_q(ctl, in, j), signed_by(neg, ctl->dmp[j].y));
    const cpg_scalar dphi_r = cpg_clamp(cpg_div(cpg_mul(err, ctl->gait.omega_hat), slope_w),
                                        cpg_neg(d->phase_error_max), d->phase_error_max);
    return cpg_gait_shift_phase(&ctl->gait, cpg_tstep_mul(cpg_mul(d->phase_coupling, dphi_r), ts));
}

/* Hip level calibration at a heel strike (controller.h): in is already corrected by the
 * current estimate. The slope of the line between the feet in the torso frame, legs of
 * thigh 1 and shank r: thigh angle from the downward vertical th = -q_hip (forward +),
 * shank sh = th - q_knee, foot (sin th + r sin sh, -(cos th + r cos sh)). Feet less than
 * 0.1 thigh lengths apart in x give no slope: the estimate is left as it is. */
CPG_NOINLINE static void controller_level(cpg_controller *ctl, const cpg_sensors *in)
{
    const cpg_controller_kept *d = &ctl->def;
    if (d->level_gain <= CPG_S(0.0))
        return;
    cpg_scalar dx = CPG_S(0.0), dy = CPG_S(0.0);
    for (int j = CPG_JOINT_L_HIP; j <= CPG_JOINT_R_HIP; j += 2)
    {
        const cpg_scalar th = cpg_neg(controller_q(ctl, in, j));
        const cpg_scalar sh = cpg_sub(th, in->q[j + 1]);
        const cpg_scalar x = cpg_add(cpg_sin(th), cpg_mul(d->level_shank_ratio, cpg_sin(sh)));
        const cpg_scalar y = cpg_add(cpg_cos(th), cpg_mul(d->level_shank_ratio, cpg_cos(sh)));
        dx = j == CPG_JOINT_L_HIP ? cpg_neg(x) : cpg_add(dx, x); /* x_R - x_L */
        dy = j == CPG_JOINT_L_HIP ? y : cpg_sub(dy, y);          /* y_R - y_L (y = -...) */
    }
    if (cpg_abs(dx) < CPG_S(0.1))
        return;
    ctl->hip_offset = cpg_clamp(cpg_sub(ctl->hip_offset, cpg_div(cpg_mul(d->level_gain, dy), dx)),
                                cpg_neg(d->level_offset_max), d->level_offset_max);
}

/* Start-up: true when the CPG should take over (touchdown of the lifted leading
 * foot, or timeout). */
static bool controller_startup_done(cpg_controller *ctl, const cpg_sensors *in)
{
    const cpg_controller_kept *d = &ctl->def;
    const int lead = d->startup_leg;
    const cpg_scalar T = d->startup_duration;
    if (!in->contact[lead])
        ctl->lead_lifted = true;
    const bool touchdown =
        ctl->lead_lifted && in->contact[lead] && ctl->time >= cpg_mul(CPG_S(0.5), T);
    return touchdown || ctl->time >= cpg_add(T, d->startup_timeout);
}

/* Start-up: minimum-jerk move to the heel-strike posture. Not computed on the
 * tick that hands over to the CPG (the CPG writes q_des then), which keeps that
 * tick, the longest, short. */
CPG_NOINLINE static void controller_startup(const cpg_controller *ctl, cpg_output *out)
{
    const cpg_controller_kept *d = &ctl->def;
    const int lead = d->startup_leg;
    const cpg_scalar T = d->startup_duration;
    const cpg_scalar s = cpg_clamp(cpg_div(ctl->time, T), CPG_S(0.0), CPG_S(1.0));
    const cpg_scalar s2 = cpg_mul(s, s), s3 = cpg_mul(s2, s);
    /* 10 s^3 - 15 s^4 + 6 s^5 and its time derivative */
    const cpg_scalar b =
        cpg_mul(s3, cpg_add(CPG_S(10.0), cpg_mul(s, cpg_sub(cpg_mul(CPG_S(6.0), s), CPG_S(15.0)))));
    const cpg_scalar in_move = (ctl->time < T) ? CPG_S(1.0) : CPG_S(0.0);
    const cpg_scalar bd =
        cpg_mul(in_move, cpg_div(cpg_mul(CPG_S(30.0), cpg_mul(s2, cpg_mul(cpg_sub(CPG_S(1.0), s),
                                                                          cpg_sub(CPG_S(1.0), s)))),
                                 T));
    const cpg_scalar bump = cpg_sin(cpg_mul(CPG_PI, s));
    const cpg_scalar bump_d =
        cpg_mul(in_move, cpg_div(cpg_mul(CPG_PI, cpg_cos(cpg_mul(CPG_PI, s))), T));
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
    {
        const int t = type_of(j);
        const int ph = leg_of(j) == lead ? 0 : 1;
        const cpg_scalar target = signed_by(d->neg[t], ctl->cycle_y[t][ph]);
        const cpg_scalar span = cpg_sub(target, ctl->q_start[j]);
        cpg_scalar qd = cpg_add(ctl->q_start[j], cpg_mul(b, span));
        cpg_scalar qdd = cpg_mul(bd, span);
        if (t == CPG_TYPE_KNEE && leg_of(j) == lead)
        {
            qd = cpg_add(qd, cpg_mul(d->startup_knee_lift, bump));
            qdd = cpg_add(qdd, cpg_mul(d->startup_knee_lift, bump_d));
        }
        out->q_des[j] = qd;
        out->qd_des[j] = qdd;
    }
}

#if CPG_ONLINE_LEARNING
/* Kinesthetic teaching of joint j: the measured motion is the demonstration;
 * the teacher is the joint's DMP (same def and offset) with its own z,
 * teach_z. The RLS update recomputes the kernels of the phase (no activation
 * buffer on the stack; the same values as the prediction's). */
static cpg_status controller_teach(cpg_controller *ctl, int j, const cpg_sensors *in, cpg_tstep ts)
{
    const int t = type_of(j);
    const bool neg = ctl->def.neg[t];
    cpg_scalar f_target = CPG_S(0.0);
    cpg_status s =
        cpg_dmp_teach_z(&ctl->dmp[j], &ctl->teach_z[j], signed_by(neg, controller_q(ctl, in, j)),
                        signed_by(neg, in->qd[j]), ctl->gait.omega_hat, ts.dt, &f_target);
    /* round-robin (controller.h): this joint's slot of the learn_every ticks */
    if (s == CPG_OK && j % ctl->def.learn_every == ctl->learn_slot)
        s = cpg_lwr_update(&ctl->lwr[t], ctl->gait.osc[j].phi, ctl->gait.osc[j].r, f_target);
    return s;
}
#else
#define controller_teach(ctl, j, in, ts) CPG_OK
#endif

/* The CPG half of Fig. 2 for one tick: the network (heel strikes, phase
 * reset, frequency), then per leg the learned forcing terms of its hip and
 * knee at their (shared) phase, kernels evaluated once (cpg_lwr_predict_pair),
 * and per joint the DMP step and the desired angle and velocity. Results are
 * bit for bit those of cpg_dmp_step and cpg_lwr_update. */
static cpg_status controller_cpg(cpg_controller *ctl, const cpg_sensors *in, cpg_tstep ts,
                                 cpg_output *out)
{
    cpg_gait_event ev;
    cpg_status s = cpg_gait_step_ts(&ctl->gait, in->contact, ts, &ev);
    if (s == CPG_OK && ev.heel_strike == CPG_LEG_NONE)
        s = controller_phase_couple(ctl, in, ts);
    if (s == CPG_OK && ev.heel_strike != CPG_LEG_NONE)
    {
        out->heel_strike = ev.heel_strike;
        out->t_step = ev.t_step;
        out->phi_before = ev.phi_before;
    }
    /* every oscillator runs at omega_hat (cpg_gait): one phase advance for all four DMPs */
    const cpg_scalar omega = ctl->gait.osc[CPG_JOINT_L_HIP].omega;
#if defined(CPG_FIXED_POINT)
    const cpg_scalar w_dt = ctl->gait.w_dt; /* cpg_tstep_mul(omega, ts), made by the gait step */
#else
    const cpg_scalar w_dt = cpg_tstep_mul(omega, ts);
#endif
    for (int hip = CPG_JOINT_L_HIP; hip < CPG_JOINT_COUNT && s == CPG_OK; hip += 2)
    {
        const int knee = hip + 1; /* cpg_joint order: each leg's hip, then its knee */
        const cpg_osc *oh = &ctl->gait.osc[hip], *ok = &ctl->gait.osc[knee];
        cpg_scalar f[2] = {CPG_S(0.0), CPG_S(0.0)};
        if (oh->phi == ok->phi) /* always, unless a caller moved one oscillator */
            cpg_lwr_pair_eval(&ctl->lwr[CPG_TYPE_HIP], &ctl->lwr[CPG_TYPE_KNEE], oh->phi, oh->r,
                              ok->r, f); /* one init, phases wrapped, r = r0 validated */
        else /* wrapped phases, r = r0 validated: the predictions cannot fail */
        {
            (void)cpg_lwr_predict(&ctl->lwr[CPG_TYPE_HIP], oh->phi, oh->r, &f[0]);
            (void)cpg_lwr_predict(&ctl->lwr[CPG_TYPE_KNEE], ok->phi, ok->r, &f[1]);
        }
        for (int t = 0; t < CPG_TYPE_COUNT && s == CPG_OK; ++t)
        {
            const int j = hip + t;
            const cpg_scalar om = ctl->gait.osc[j].omega;
            s = cpg_dmp_step_wdt(&ctl->dmp[j], om, om == omega ? w_dt : cpg_tstep_mul(om, ts),
                                 f[t]);
            out->q_des[j] = signed_by(ctl->def.neg[t], ctl->dmp[j].y);
            out->qd_des[j] = signed_by(ctl->def.neg[t], ctl->dmp[j].ydot);
            if (CPG_ONLINE_LEARNING && s == CPG_OK && ctl->def.learn)
                s = controller_teach(ctl, j, in, ts);
        }
    }
    return s;
}

/* Foot placement (controller.h): the swing leg's target forward by place_gain times the
 * stance leg's (filtered) speed beyond place_speed, at most 0.5 rad: the hip flexed by it and
 * the knee extended by it (not past straight), so the foot reaches forward. Out of line:
 * off, it costs the tick one compare. */
CPG_NOINLINE static void controller_place(cpg_controller *ctl, const cpg_sensors *in, cpg_tstep ts,
                                          cpg_output *out)
{
    const cpg_controller_kept *d = &ctl->def;
    const int leg = ctl->gait.stance_leg;
    if (leg == CPG_LEG_NONE)
        return;
    const int hip = leg == CPG_LEG_LEFT ? CPG_JOINT_L_HIP : CPG_JOINT_R_HIP;
    const int swing = hip ^ CPG_JOINT_R_HIP; /* the other leg's hip: 0 <-> 2 */
    const cpg_scalar v =
        cpg_add(cpg_mul(d->place_hip, in->qd[hip]), cpg_mul(d->place_knee, in->qd[hip + 1]));
    if (ts.dt != ctl->place_dt) /* the filter step, made again only when dt changes */
    {
        cpg_scalar a = CPG_S(1.0);
        if (d->place_rate > CPG_S(0.0))
        {
            a = cpg_mul(d->place_rate, ts.dt); /* a filter step: dt rounded is enough */
            a = a < CPG_S(1.0) ? a : CPG_S(1.0);
        }
        ctl->place_a = a;
        ctl->place_dt = ts.dt;
    }
    /* a in [0, 1]: a (v - place_v) is between 0 and v - place_v, so the new place_v is
     * between place_v and v (or the rail v - place_v saturated at): in range, unchecked */
    ctl->place_v = cpg_add_unchecked(
        ctl->place_v, cpg_mul_frac_unchecked(cpg_sub(v, ctl->place_v), ctl->place_a));
    if (ctl->place_v <= d->place_v0)
        return;
    const cpg_scalar e = cpg_sub(ctl->place_v, d->place_v0);
    const cpg_scalar dq = e < CPG_S(0.5) ? e : CPG_S(0.5);
    /* in flexion angles y = sign q (the robot's q_des are sign y) */
    const bool nh = d->neg[CPG_TYPE_HIP], nk = d->neg[CPG_TYPE_KNEE];
    out->q_des[swing] = signed_by(nh, cpg_add(signed_by(nh, out->q_des[swing]), dq));
    const cpg_scalar yk = signed_by(nk, out->q_des[swing + 1]);
    const cpg_scalar yk_min = yk < CPG_S(0.0) ? yk : CPG_S(0.0);
    const cpg_scalar yk_new = cpg_sub(yk, dq);
    out->q_des[swing + 1] = signed_by(nk, yk_new > yk_min ? yk_new : yk_min);
}

/* One joint's PD torque at reading q (calibrated); false for a fault (controller_track). */
static CPG_ALWAYS_INLINE bool controller_track_joint(cpg_controller *ctl, int j, cpg_scalar q,
                                                     const cpg_sensors *in, cpg_output *out)
{
    if (!cpg_bounded(out->q_des[j]) || !cpg_bounded(out->qd_des[j]))
        return false;
    out->torque[j] = cpg_pd_law(&ctl->pd[j], out->q_des[j], out->qd_des[j], q, in->qd[j]);
    return cpg_abs(out->torque[j]) <= ctl->pd[j].def.tau_max;
}

/* PD tracking of every joint, and the torque contract: a torque that is not
 * finite or beyond its joint's limit is a fault, never an output. The sensors
 * were checked (|q| <= q_limit, |qd| <= CPG_VALUE_MAX); a desired value beyond
 * +-CPG_VALUE_MAX (a start-up move too fast for the range) is a fault. Out of
 * line: its frame is not stacked under the on-line RLS update (Cortex-M0). */
CPG_NOINLINE static cpg_status controller_track(cpg_controller *ctl, const cpg_sensors *in,
                                                cpg_tstep ts, cpg_output *out)
{
    /* Swing-leg retraction (CPG mode): a hip past retract_phase, in its leg's late swing (the
     * stance leg's phase stays below about pi), is pulled back. |q_des| <= CPG_VALUE_MAX and
     * retract_q <= 0.5 stay inside the scalar range; the bound below checks the sum. */
    if (ctl->mode == CPG_MODE_WALK)
    {
        for (int j = CPG_JOINT_L_HIP; j < CPG_JOINT_COUNT; j += 2)
            if (ctl->gait.osc[j].phi >= ctl->def.retract_phase)
                out->q_des[j] = cpg_add_unchecked(out->q_des[j], ctl->def.retract_q);
        if (ctl->def.place_hip != CPG_S(0.0))
            controller_place(ctl, in, ts, out);
    }
    /* per leg, hip then knee: the hip reading's calibration without a test per joint */
    for (int hip = CPG_JOINT_L_HIP; hip < CPG_JOINT_COUNT; hip += 2)
        if (!controller_track_joint(ctl, hip, cpg_sub(in->q[hip], ctl->hip_offset), in, out) ||
            !controller_track_joint(ctl, hip + 1, in->q[hip + 1], in, out))
            return CPG_ERR_NUMERIC;
    return CPG_OK;
}

/* An error return: every output zero (torques included), no heel strike. */
CPG_NOINLINE static cpg_status controller_fail(const cpg_controller *ctl, cpg_output *out,
                                               cpg_status s)
{
    memset(out, 0, sizeof *out);
    out->heel_strike = CPG_LEG_NONE;
    out->mode = ctl->mode;
    return s;
}

static cpg_status controller_tick(cpg_controller *ctl, const cpg_sensors *raw, cpg_tstep ts,
                                  cpg_output *out)
{
    CPG_CHECK(ctl != NULL && raw != NULL && out != NULL, CPG_ERR_ARG);
    cpg_status s =
        ctl->mode == CPG_MODE_FAULT ? CPG_ERR_STATE : controller_check_sensors(ctl, raw, ts);
    if (s != CPG_OK)
        return controller_fail(ctl, out, s); /* the state is unchanged */
    const cpg_sensors *in = raw;
    out->heel_strike = CPG_LEG_NONE;
    out->t_step = CPG_S(0.0);
    out->phi_before = CPG_S(0.0);
    if (!ctl->started)
    {
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
            ctl->q_start[j] = in->q[j];
        ctl->started = true;
    }
    /* Fig. 2: start-up move or CPG -> desired angles -> PD -> torques */
    if (ctl->mode == CPG_MODE_STARTUP && controller_startup_done(ctl, in))
        s = controller_enter_walk(ctl, in, out);
    if (ctl->mode == CPG_MODE_STARTUP)
        controller_startup(ctl, out);
    bool struck = false; /* a heel strike of the network this tick */
    if (ctl->mode != CPG_MODE_STARTUP && s == CPG_OK)
    {
        const uint32_t steps = ctl->gait.steps;
        s = controller_cpg(ctl, in, ts, out);
        struck = ctl->gait.steps != steps;
    }
    if (s == CPG_OK)
        s = controller_track(ctl, in, ts, out);
    if (s == CPG_OK && struck)
        controller_level(ctl, in); /* for the next tick: this one used the estimate before */
    if (s != CPG_OK)
    {
        ctl->mode = CPG_MODE_FAULT; /* the inputs were valid: the state went bad, safe stop */
        return controller_fail(ctl, out, CPG_ERR_NUMERIC);
    }
#if defined(CPG_FIXED_POINT)
    ctl->time = cpg_tstep_accumulate(ctl->time, &ctl->time_sub, ts);
#else
    ctl->time = cpg_add(ctl->time, ts.dt);
#endif
    if (CPG_ONLINE_LEARNING) /* the round-robin slot; a build without learning has none */
        ctl->learn_slot =
            (uint8_t)(ctl->learn_slot + 1u == ctl->def.learn_every ? 0u : ctl->learn_slot + 1u);
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        out->phi[j] = ctl->gait.osc[j].phi;
    out->omega_hat = ctl->gait.omega_hat;
    out->steps = ctl->gait.steps;
    out->mode = ctl->mode;
    return CPG_OK;
}

cpg_status cpg_controller_tick(cpg_controller *ctl, const cpg_sensors *sensors, cpg_scalar dt,
                               cpg_output *out)
{
    return controller_tick(ctl, sensors, cpg_tstep_from_s(dt), out);
}

cpg_status cpg_controller_tick_us(cpg_controller *ctl, const cpg_sensors *sensors, uint32_t dt_us,
                                  cpg_output *out)
{
    return controller_tick(ctl, sensors, cpg_tstep_from_us(dt_us), out);
}

cpg_status cpg_controller_set_weights(cpg_controller *ctl, int type, const cpg_scalar *w, size_t n)
{
    CPG_CHECK(ctl != NULL && w != NULL, CPG_ERR_ARG);
    if (type != CPG_TYPE_HIP && type != CPG_TYPE_KNEE)
        return CPG_ERR_ARG;
    const size_t len = 2u * (size_t)ctl->lwr[type].n_basis;
    if (n < len)
        return CPG_ERR_STORAGE;
    if (ctl->def.weights_in_place)
        return CPG_ERR_STATE; /* the weights are the caller's, read only */
    const cpg_status st = cpg_lwr_check_weights(w, (int)len);
    if (st != CPG_OK)
        return st;
    /* Pre-run the limit cycle on a view of the new weights (only read through
     * the const regressor), so a failure leaves weights and cycle unchanged. */
    cpg_lwr view = ctl->lwr[type];
    view.w = (cpg_scalar *)(uintptr_t)w;
    cpg_scalar cy[2], cz[2];
    const cpg_dmp_def dd = controller_dmp_def(ctl, type);
    cpg_status s = controller_find_cycle(ctl->gait.def.r0, &dd, &view, cy, cz);
    if (s == CPG_OK)
        s = cpg_lwr_set_weights(&ctl->lwr[type], w, n);
    if (s == CPG_OK)
    {
        for (int i = 0; i < 2; ++i)
        {
            ctl->cycle_y[type][i] = cy[i];
            ctl->cycle_z[type][i] = cz[i];
        }
    }
    return s;
}

cpg_status cpg_controller_tick_ts(cpg_controller *ctl, const cpg_sensors *sensors, cpg_tstep ts,
                                  cpg_output *out)
{
#if defined(CPG_FIXED_POINT)
    /* both constructors round dt_q28 to dt so; anything else is not a step */
    if (ts.dt_q28 < 0 || ts.dt != (cpg_scalar)(((uint32_t)ts.dt_q28 + 2048u) >> 12))
        ts.dt = -1; /* refused by the tick's step check, with its status */
#endif
    return controller_tick(ctl, sensors, ts, out);
}

cpg_status cpg_controller_run(cpg_controller *ctl, const cpg_sensors *sensors, cpg_scalar dt,
                              size_t n, cpg_output *out)
{
    CPG_CHECK(ctl != NULL && sensors != NULL && out != NULL, CPG_ERR_ARG);
    for (size_t i = 0; i < n; ++i)
    {
        cpg_status s = cpg_controller_tick(ctl, &sensors[i], dt, &out[i]);
        if (s != CPG_OK)
            return s;
    }
    return CPG_OK;
}

cpg_status cpg_controller_run_us(cpg_controller *ctl, const cpg_sensors *sensors, uint32_t dt_us,
                                 size_t n, cpg_output *out)
{
    CPG_CHECK(ctl != NULL && sensors != NULL && out != NULL, CPG_ERR_ARG);
    for (size_t i = 0; i < n; ++i)
    {
        cpg_status s = cpg_controller_tick_us(ctl, &sensors[i], dt_us, &out[i]);
        if (s != CPG_OK)
            return s;
    }
    return CPG_OK;
}
