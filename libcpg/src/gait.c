// SPDX-License-Identifier: Apache-2.0
#include "cpg/gait.h"

#include "core.h"

#include <string.h>

cpg_gait_def cpg_gait_default_def(void)
{
    cpg_gait_def d;
    memset(&d, 0, sizeof d); /* the padding too: defs compare byte for byte */
    d.omega0 = CPG_S(4.78);  /* paper section V-B */
    d.K = CPG_S(0.5);
    d.adapt = true;
    d.r0 = CPG_S(1.0);
    d.mu = CPG_S(1.0);
    d.refractory_s = CPG_S(0.1);
    d.min_swing_s = CPG_S(0.03);
    d.meas_ratio_max = CPG_S(2.0);
    d.omega_min = CPG_S(1.0);
    d.omega_max = CPG_S(40.0);
    d.alternate = true;
    d.internal_cookie = CPG_COOKIE;
    return d;
}

static int leg_of(int joint)
{
    return joint < CPG_JOINT_R_HIP ? CPG_LEG_LEFT : CPG_LEG_RIGHT;
}

cpg_status cpg_gait_init(cpg_gait *gait, const cpg_gait_def *def)
{
    CPG_CHECK(gait != NULL && def != NULL, CPG_ERR_ARG);
    CPG_CHECK(def->internal_cookie == CPG_COOKIE, CPG_ERR_ARG);
    const cpg_scalar w_lo = CPG_OSC_OMEGA_MIN, w_hi = CPG_OSC_OMEGA_MAX;
    cpg_status s = cpg_check_range(def->omega0, w_lo, w_hi);
    s = cpg_status_worst(s, cpg_check_range(def->K, CPG_S(0.0), CPG_S(1.0)));
    s = cpg_status_worst(s, cpg_check_range(def->r0, CPG_S(0.0), CPG_OSC_R_MAX));
    s = cpg_status_worst(s, cpg_check_range(def->mu, CPG_OSC_MU_MIN, CPG_OSC_MU_MAX));
    s = cpg_status_worst(s, cpg_check_range(def->refractory_s, CPG_S(0.0), CPG_GAIT_TIME_MAX));
    s = cpg_status_worst(s, cpg_check_range(def->min_swing_s, CPG_S(0.0), CPG_GAIT_TIME_MAX));
    s = cpg_status_worst(s, cpg_check_range(def->meas_ratio_max, CPG_S(0.0), w_hi));
    s = cpg_status_worst(s, cpg_check_range(def->omega_min, w_lo, w_hi));
    s = cpg_status_worst(s, cpg_check_range(def->omega_max, w_lo, w_hi));
    if (s != CPG_OK)
        return s;
    if ((def->meas_ratio_max != CPG_S(0.0) && def->meas_ratio_max <= CPG_S(1.0)) ||
        def->omega_max <= def->omega_min)
        return CPG_ERR_ARG;
    cpg_gait_kept *const k = &gait->def;
    k->omega0 = def->omega0;
    k->K = def->K;
    k->r0 = def->r0;
    k->mu = def->mu;
    k->refractory_s = def->refractory_s;
    k->min_swing_s = def->min_swing_s;
    k->meas_ratio_max = def->meas_ratio_max;
    k->omega_min = def->omega_min;
    k->omega_max = def->omega_max;
    k->adapt = def->adapt;
    k->alternate = def->alternate;
    cpg_gait_reset(gait);
    return CPG_OK;
}

void cpg_gait_reset(cpg_gait *gait)
{
    if (gait == NULL)
        return;
    const cpg_gait_kept *d = &gait->def;
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
    {
        cpg_osc_def od = cpg_osc_default_def();
        od.omega = d->omega0;
        od.r0 = d->r0;
        od.r_init = d->r0;
        od.mu = d->mu;
        od.phi0 = leg_of(j) == CPG_LEG_LEFT ? CPG_S(0.0) : CPG_PI;
        (void)cpg_osc_init(&gait->osc[j], &od); /* def validated in cpg_gait_init */
    }
    gait->omega_hat = d->omega0;
    gait->t_since_strike = CPG_S(0.0);
    gait->time = CPG_S(0.0);
#if defined(CPG_FIXED_POINT)
    gait->strike_sub = 0x800u; /* half an LSB: the clocks round, not floor */
    gait->time_sub = 0x800u;
#endif
    gait->stance_leg = CPG_LEG_NONE;
    gait->steps = 0;
    gait->contact_prev[0] = false;
    gait->contact_prev[1] = false;
    /* unknown history counts as long enough in the air */
    gait->air_time[0] = d->min_swing_s;
    gait->air_time[1] = d->min_swing_s;
}

/* pi / t_step, clamped (see the header). t_step > 0. */
static cpg_scalar gait_omega_meas(const cpg_gait *gait, cpg_scalar t_step)
{
    const cpg_gait_kept *d = &gait->def;
    cpg_scalar w = cpg_div(CPG_PI, t_step);
    if (d->meas_ratio_max > CPG_S(0.0))
        w = cpg_clamp(w, cpg_div(gait->omega_hat, d->meas_ratio_max),
                      cpg_mul(gait->omega_hat, d->meas_ratio_max));
    return cpg_clamp(w, d->omega_min, d->omega_max);
}

cpg_status cpg_gait_heel_strike(cpg_gait *gait, int leg, cpg_gait_event *event)
{
    CPG_CHECK(gait != NULL, CPG_ERR_ARG);
    if (leg != CPG_LEG_LEFT && leg != CPG_LEG_RIGHT)
        return CPG_ERR_ARG;
    cpg_gait_event ev;
    ev.heel_strike = leg;
    ev.t_step = CPG_S(0.0);
    ev.omega_meas = CPG_S(0.0);
    ev.phi_before = gait->osc[leg == CPG_LEG_LEFT ? CPG_JOINT_L_HIP : CPG_JOINT_R_HIP].phi;
    cpg_scalar omega = gait->omega_hat;
    if (gait->stance_leg != CPG_LEG_NONE)
    {
        if (gait->t_since_strike <= CPG_S(0.0))
            return CPG_ERR_NUMERIC; /* a heel-strike interval of zero */
        ev.t_step = gait->t_since_strike;
        ev.omega_meas = gait_omega_meas(gait, ev.t_step);
        if (gait->def.adapt)
        {
            cpg_status s = cpg_osc_update_omega(omega, ev.omega_meas, gait->def.K, &omega);
            if (s != CPG_OK)
                return s;
        }
    }
    /* commit */
    gait->omega_hat = omega;
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
    {
        gait->osc[j].phi = (leg_of(j) == leg) ? CPG_S(0.0) : CPG_PI; /* (18), Table II */
        gait->osc[j].omega = omega;
    }
    gait->stance_leg = leg;
    gait->t_since_strike = CPG_S(0.0);
#if defined(CPG_FIXED_POINT)
    gait->strike_sub = 0x800u;
#endif
    ++gait->steps;
    if (event != NULL)
        *event = ev;
    return CPG_OK;
}

cpg_status cpg_gait_step(cpg_gait *gait, const bool *contact, cpg_scalar dt, cpg_gait_event *event)
{
    return cpg_gait_step_ts(gait, contact, cpg_tstep_from_s(dt), event);
}

cpg_status cpg_gait_step_ts(cpg_gait *gait, const bool *contact, cpg_tstep ts,
                            cpg_gait_event *event)
{
    CPG_CHECK(gait != NULL && contact != NULL, CPG_ERR_ARG);
    const cpg_status st = cpg_tstep_check(ts);
    if (st != CPG_OK)
        return st;
    cpg_gait_event ev;
    ev.heel_strike = CPG_LEG_NONE;
    ev.t_step = CPG_S(0.0);
    ev.omega_meas = CPG_S(0.0);
    ev.phi_before = CPG_S(0.0);

    int strike = CPG_LEG_NONE;
    const bool first = gait->stance_leg == CPG_LEG_NONE;
    if (first || gait->t_since_strike >= gait->def.refractory_s)
    {
        for (int leg = 0; leg < CPG_LEG_COUNT && strike == CPG_LEG_NONE; ++leg)
        {
            bool touchdown = contact[leg] && !gait->contact_prev[leg] &&
                             gait->air_time[leg] >= gait->def.min_swing_s;
            bool is_swing = !gait->def.alternate || leg != gait->stance_leg;
            if (touchdown && is_swing)
                strike = leg;
        }
    }
    if (strike != CPG_LEG_NONE)
    {
        cpg_status s = cpg_gait_heel_strike(gait, strike, &ev);
        if (s != CPG_OK)
            return s;
    }
    for (int leg = 0; leg < CPG_LEG_COUNT; ++leg)
    {
        gait->contact_prev[leg] = contact[leg];
        /* counted up to min_swing_s only: all the test needs, and no overflow */
        gait->air_time[leg] =
            contact[leg] ? CPG_S(0.0)
                         : cpg_min(cpg_add(gait->air_time[leg], ts.dt), gait->def.min_swing_s);
    }
#if defined(CPG_FIXED_POINT)
    /* the oscillators share omega_hat: one exact product omega dt for all */
    int64_t w_dt44 = cpg_mul_wide(gait->osc[0].omega, ts.dt_q28);
    gait->w_dt = cpg_sat64((w_dt44 + ((int64_t)1 << 27)) >> 28); /* = cpg_tstep_mul(omega, ts) */
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
    {
        if (j > 0 && gait->osc[j].omega != gait->osc[j - 1].omega)
            w_dt44 = cpg_mul_wide(gait->osc[j].omega, ts.dt_q28);
        cpg_osc_advance_q44(&gait->osc[j], ts, w_dt44); /* ts validated above */
    }
#else
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        cpg_osc_advance(&gait->osc[j], ts); /* ts validated above */
#endif
#if defined(CPG_FIXED_POINT)
    gait->t_since_strike = cpg_tstep_accumulate(gait->t_since_strike, &gait->strike_sub, ts);
    gait->time = cpg_tstep_accumulate(gait->time, &gait->time_sub, ts);
#else
    gait->t_since_strike = cpg_add(gait->t_since_strike, ts.dt);
    gait->time = cpg_add(gait->time, ts.dt);
#endif
    if (event != NULL)
        *event = ev;
    return CPG_OK;
}

cpg_status cpg_gait_start(cpg_gait *gait, int leg, const bool *contact, cpg_gait_event *event)
{
    CPG_CHECK(gait != NULL && contact != NULL, CPG_ERR_ARG);
    const cpg_status s = cpg_gait_heel_strike(gait, leg, event);
    if (s == CPG_OK)
    {
        /* the contacts of this instant are history: no second touchdown now */
        gait->contact_prev[CPG_LEG_LEFT] = contact[CPG_LEG_LEFT];
        gait->contact_prev[CPG_LEG_RIGHT] = contact[CPG_LEG_RIGHT];
    }
    return s;
}

cpg_status cpg_gait_shift_phase(cpg_gait *gait, cpg_scalar shift)
{
    CPG_CHECK(gait != NULL, CPG_ERR_ARG);
    if (!(cpg_abs(shift) <= CPG_PI)) /* one compare on the tick path (a NaN fails it) */
        return cpg_check_range(shift, cpg_neg(CPG_PI), CPG_PI);
    /* a phase in [0, 2pi) plus |shift| <= pi needs no range check: wrapped
     * as cpg_osc_reset_phase does */
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        gait->osc[j].phi = cpg_wrap_2pi(cpg_add(gait->osc[j].phi, shift));
    return CPG_OK;
}

cpg_status cpg_gait_set_omega(cpg_gait *gait, cpg_scalar omega)
{
    CPG_CHECK(gait != NULL, CPG_ERR_ARG);
    const cpg_status s = cpg_check_range(omega, CPG_OSC_OMEGA_MIN, CPG_OSC_OMEGA_MAX);
    if (s != CPG_OK)
        return s;
    gait->omega_hat = omega;
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        gait->osc[j].omega = omega;
    return CPG_OK;
}
