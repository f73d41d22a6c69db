// SPDX-License-Identifier: Apache-2.0
#include "cpg/dmp.h"

#include "core.h"

cpg_dmp_def cpg_dmp_default_def(void)
{
    cpg_dmp_def d;
    d.alpha_z = CPG_S(25.0); /* rcp.m, critically damped with beta = alpha/4 */
    d.beta_z = CPG_S(6.25);
    d.y_m = CPG_S(0.0);
    d.y0 = CPG_S(0.0);
    d.z0 = CPG_S(0.0);
    d.target = CPG_DMP_TARGET_EXACT;
    d.internal_cookie = CPG_COOKIE;
    return d;
}

cpg_status cpg_dmp_init(cpg_dmp *dmp, const cpg_dmp_def *def, const cpg_lwr *lwr)
{
    CPG_CHECK(dmp != NULL && def != NULL && lwr != NULL, CPG_ERR_ARG);
    CPG_CHECK(def->internal_cookie == CPG_COOKIE, CPG_ERR_ARG);
    cpg_status s = cpg_check_range(def->alpha_z, CPG_DMP_GAIN_MIN, CPG_DMP_GAIN_MAX);
    s = cpg_status_worst(s, cpg_check_range(def->beta_z, CPG_DMP_GAIN_MIN, CPG_DMP_GAIN_MAX));
    const cpg_scalar st[3] = {def->y_m, def->y0, def->z0};
    s = cpg_status_worst(s, cpg_check_values(st, 3));
    if (s != CPG_OK)
        return s;
    if (def->target != CPG_DMP_TARGET_EXACT && def->target != CPG_DMP_TARGET_EQ8)
        return CPG_ERR_ARG;
    dmp->def.alpha_z = def->alpha_z;
    dmp->def.beta_z = def->beta_z;
    dmp->def.y_m = def->y_m;
    dmp->def.y0 = def->y0;
    dmp->def.z0 = def->z0;
    dmp->def.target = (uint8_t)def->target; /* validated above */
    dmp->lwr = lwr;
    cpg_dmp_reset(dmp);
    return CPG_OK;
}

void cpg_dmp_reset(cpg_dmp *dmp)
{
    if (dmp == NULL)
        return;
    dmp->y = dmp->def.y0;
    dmp->z = dmp->def.z0;
    dmp->ydot = CPG_S(0.0);
    dmp->f = CPG_S(0.0);
    dmp->y_m = dmp->def.y_m;
}

/* z_dot * tau = alpha (beta (y_m - y) - z) */
static cpg_scalar dmp_z_rate(const cpg_dmp *dmp, cpg_scalar y, cpg_scalar z)
{
    return cpg_mul(dmp->def.alpha_z, cpg_sub(cpg_mul(dmp->def.beta_z, cpg_sub(dmp->y_m, y)), z));
}

cpg_status cpg_dmp_step(cpg_dmp *dmp, const cpg_osc *osc, cpg_scalar dt)
{
    CPG_CHECK(dmp != NULL && osc != NULL, CPG_ERR_ARG);
    const cpg_tstep ts = cpg_tstep_from_s(dt);
    cpg_status s = cpg_tstep_check(ts);
    cpg_scalar f = CPG_S(0.0);
    if (s == CPG_OK)
        s = cpg_lwr_predict(dmp->lwr, osc->phi, osc->r, &f);
    if (s != CPG_OK)
        return s;
    return cpg_dmp_step_f_ts(dmp, osc, f, ts);
}

cpg_status cpg_dmp_step_f(cpg_dmp *dmp, const cpg_osc *osc, cpg_scalar f, cpg_scalar dt)
{
    return cpg_dmp_step_f_ts(dmp, osc, f, cpg_tstep_from_s(dt));
}

cpg_status cpg_dmp_step_f_ts(cpg_dmp *dmp, const cpg_osc *osc, cpg_scalar f, cpg_tstep ts)
{
    CPG_CHECK(dmp != NULL && osc != NULL, CPG_ERR_ARG);
    const cpg_status s = cpg_tstep_check(ts);
    if (s != CPG_OK)
        return s;
    return cpg_dmp_step_wdt(dmp, osc->omega, cpg_tstep_mul(osc->omega, ts), f);
}

cpg_status cpg_dmp_step_wdt(cpg_dmp *dmp, cpg_scalar omega, cpg_scalar w_dt, cpg_scalar f)
{
    if (!cpg_bounded(f))
        return CPG_ERR_NUMERIC; /* a diverged forcing term */
    /* omega dt <= 1 for every accepted step: the products by it are cpg_mul_unit's */
    const cpg_scalar zf = cpg_add(dmp->z, f);
    const cpg_scalar ydot = cpg_mul(omega, zf);
    const cpg_scalar y = cpg_add(dmp->y, cpg_mul_unit(zf, w_dt));
    const cpg_scalar rate = dmp_z_rate(dmp, dmp->y, dmp->z);
    const cpg_scalar z = cpg_add(dmp->z, cpg_mul_unit(rate, w_dt));
    /* a state or rate beyond +-CPG_VALUE_MAX (in Q16.16: on the range limit,
     * where saturation would hide a diverging Euler step) diverged, like a
     * non-finite one: refused alike in both builds */
    if (!cpg_bounded(y) || !cpg_bounded(z) || !cpg_bounded(ydot) || !cpg_bounded(rate))
        return CPG_ERR_NUMERIC;
    dmp->y = y;
    dmp->z = z;
    dmp->ydot = ydot;
    dmp->f = f;
    return CPG_OK;
}

cpg_status cpg_dmp_teach_z(const cpg_dmp *dmp, cpg_scalar *z, cpg_scalar y_demo,
                           cpg_scalar ydot_demo, cpg_scalar omega, cpg_scalar dt,
                           cpg_scalar *f_target)
{
    /* one compare per input (a NaN fails it; the controller teaches every
     * tick); the status only if one fails */
    if (!(cpg_abs(y_demo) <= CPG_VALUE_MAX && cpg_abs(ydot_demo) <= CPG_VALUE_MAX &&
          omega >= CPG_OSC_OMEGA_MIN && omega <= CPG_OSC_OMEGA_MAX && dt >= CPG_DT_MIN &&
          dt <= CPG_DT_MAX))
    {
        const cpg_scalar demo[2] = {y_demo, ydot_demo};
        cpg_status s = cpg_check_values(demo, 2);
        s = cpg_status_worst(s, cpg_check_range(omega, CPG_OSC_OMEGA_MIN, CPG_OSC_OMEGA_MAX));
        return cpg_status_worst(s, cpg_check_range(dt, CPG_DT_MIN, CPG_DT_MAX));
    }
    const cpg_scalar tau_ydot = cpg_div(ydot_demo, omega);
    cpg_scalar f;
    if (dmp->def.target == CPG_DMP_TARGET_EXACT)
        f = cpg_sub(tau_ydot, *z);
    else
        f = cpg_sub(tau_ydot, cpg_mul(dmp->def.beta_z, cpg_sub(dmp->y_m, y_demo)));
    const cpg_scalar rate = dmp_z_rate(dmp, y_demo, *z);
    const cpg_scalar z_new = cpg_add(*z, cpg_mul(cpg_mul(omega, dt), rate));
    /* a rate beyond +-CPG_VALUE_MAX diverged (as in the step): in Q16.16 it
     * saturated, and z would be bounded but wrong */
    if (!cpg_bounded(f) || !cpg_bounded(z_new) || !cpg_bounded(rate))
        return CPG_ERR_NUMERIC;
    *f_target = f;
    *z = z_new;
    return CPG_OK;
}

cpg_status cpg_dmp_teach(cpg_dmp *dmp, cpg_scalar y_demo, cpg_scalar ydot_demo, cpg_scalar omega,
                         cpg_scalar dt, cpg_scalar *f_target)
{
    CPG_CHECK(dmp != NULL && f_target != NULL, CPG_ERR_ARG);
    cpg_scalar z = dmp->z, f = CPG_S(0.0);
    const cpg_status s = cpg_dmp_teach_z(dmp, &z, y_demo, ydot_demo, omega, dt, &f);
    if (s != CPG_OK)
        return s;
    *f_target = f;
    dmp->z = z;
    dmp->y = y_demo;
    dmp->ydot = ydot_demo;
    dmp->f = f;
    return CPG_OK;
}

cpg_status cpg_dmp_teach_run(cpg_dmp *dmp, const cpg_scalar *y_demo, const cpg_scalar *ydot_demo,
                             size_t n, cpg_scalar omega, cpg_scalar dt, cpg_scalar *f_target)
{
    CPG_CHECK(dmp != NULL && y_demo != NULL && ydot_demo != NULL, CPG_ERR_ARG);
    for (size_t i = 0; i < n; ++i)
    {
        const cpg_scalar demo[2] = {y_demo[i], ydot_demo[i]};
        const cpg_status s = cpg_check_values(demo, 2);
        if (s != CPG_OK)
            return s;
    }
    const cpg_dmp before = *dmp; /* restored if a step fails part-way */
    for (size_t i = 0; i < n; ++i)
    {
        cpg_scalar f = CPG_S(0.0);
        const cpg_status s = cpg_dmp_teach(dmp, y_demo[i], ydot_demo[i], omega, dt, &f);
        if (s != CPG_OK)
        {
            *dmp = before;
            return s;
        }
        if (f_target != NULL)
            f_target[i] = f;
    }
    return CPG_OK;
}

cpg_status cpg_dmp_set_state(cpg_dmp *dmp, cpg_scalar y, cpg_scalar z)
{
    CPG_CHECK(dmp != NULL, CPG_ERR_ARG);
    const cpg_scalar st[2] = {y, z};
    const cpg_status s = cpg_check_values(st, 2);
    if (s != CPG_OK)
        return s;
    dmp->y = y;
    dmp->z = z;
    return CPG_OK;
}

cpg_status cpg_dmp_set_offset(cpg_dmp *dmp, cpg_scalar y_m)
{
    CPG_CHECK(dmp != NULL, CPG_ERR_ARG);
    const cpg_status s = cpg_check_range(y_m, cpg_neg(CPG_VALUE_MAX), CPG_VALUE_MAX);
    if (s != CPG_OK)
        return s;
    dmp->y_m = y_m;
    return CPG_OK;
}

cpg_status cpg_dmp_run(cpg_dmp *dmp, cpg_osc *osc, cpg_scalar dt, size_t n, cpg_scalar *y,
                       cpg_scalar *ydot, cpg_scalar *phi)
{
    CPG_CHECK(dmp != NULL && osc != NULL, CPG_ERR_ARG);
    const cpg_status st = cpg_check_range(dt, CPG_DT_MIN, CPG_DT_MAX);
    if (st != CPG_OK)
        return st;
    for (size_t i = 0; i < n; ++i)
    {
        /* the DMP sees the phase at the start of the step, then the phase advances */
        cpg_status s = cpg_dmp_step(dmp, osc, dt);
        if (s == CPG_OK)
            s = cpg_osc_step(osc, dt);
        if (s != CPG_OK)
            return s;
        if (y != NULL)
            y[i] = dmp->y;
        if (ydot != NULL)
            ydot[i] = dmp->ydot;
        if (phi != NULL)
            phi[i] = osc->phi;
    }
    return CPG_OK;
}
