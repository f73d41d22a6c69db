// SPDX-License-Identifier: Apache-2.0
#include "cpg/osc.h"

#include "core.h"

cpg_osc_def cpg_osc_default_def(void)
{
    cpg_osc_def d;
    d.omega = CPG_S(5.37029); /* 2pi / 1.17 s, the paper's human walking period */
    d.r0 = CPG_S(1.0);
    d.mu = CPG_S(1.0);
    d.phi0 = CPG_S(0.0);
    d.r_init = CPG_S(1.0);
    d.internal_cookie = CPG_COOKIE;
    return d;
}

cpg_status cpg_osc_init(cpg_osc *osc, const cpg_osc_def *def)
{
    CPG_CHECK(osc != NULL && def != NULL, CPG_ERR_ARG);
    CPG_CHECK(def->internal_cookie == CPG_COOKIE, CPG_ERR_ARG);
    cpg_status s = cpg_check_range(def->omega, CPG_OSC_OMEGA_MIN, CPG_OSC_OMEGA_MAX);
    s = cpg_status_worst(s, cpg_check_range(def->r0, CPG_S(0.0), CPG_OSC_R_MAX));
    s = cpg_status_worst(s, cpg_check_range(def->mu, CPG_OSC_MU_MIN, CPG_OSC_MU_MAX));
    s = cpg_status_worst(s, cpg_check_range(def->phi0, cpg_neg(CPG_VALUE_MAX), CPG_VALUE_MAX));
    s = cpg_status_worst(s, cpg_check_range(def->r_init, CPG_S(0.0), CPG_OSC_R_MAX));
    if (s != CPG_OK)
        return s;
    osc->def.omega = def->omega;
    osc->def.r0 = def->r0;
    osc->def.mu = def->mu;
    osc->def.phi0 = def->phi0;
    osc->def.r_init = def->r_init;
    cpg_osc_reset(osc);
    return CPG_OK;
}

void cpg_osc_reset(cpg_osc *osc)
{
    if (osc == NULL)
        return;
    osc->phi = cpg_wrap_2pi(osc->def.phi0);
    osc->r = osc->def.r_init;
    osc->omega = osc->def.omega;
    osc->r0 = osc->def.r0;
    osc->mu = osc->def.mu;
#if defined(CPG_FIXED_POINT)
    osc->phi_sub = 0x8000000u; /* half an LSB: the carried phase is rounded, not floored */
#endif
}

cpg_status cpg_osc_step(cpg_osc *osc, cpg_scalar dt)
{
    return cpg_osc_step_ts(osc, cpg_tstep_from_s(dt));
}

cpg_status cpg_osc_step_ts(cpg_osc *osc, cpg_tstep ts)
{
    CPG_CHECK(osc != NULL, CPG_ERR_ARG);
    const cpg_status st = cpg_tstep_check(ts);
    if (st != CPG_OK)
        return st;
    cpg_osc_advance(osc, ts);
    return CPG_OK;
}

#if defined(CPG_FIXED_POINT)
void cpg_osc_advance(cpg_osc *osc, cpg_tstep ts)
{
    cpg_osc_advance_q44(osc, ts, cpg_mul_wide(osc->omega, ts.dt_q28));
}

void cpg_osc_advance_q44(cpg_osc *osc, cpg_tstep ts, int64_t w_dt44)
#else
void cpg_osc_advance(cpg_osc *osc, cpg_tstep ts)
#endif
{
    /* tau r_dot = -mu (r - r0)  ->  r_dot = -omega mu (r - r0); an Euler factor
     * above 1 would overshoot r0 (and make r negative), so it is capped at the
     * exact relaxation: r stays between its old value and r0. At r = r0 (from
     * the start where r_init = r0, as in cpg_gait) the step changes nothing,
     * in both builds: skipped */
    if (osc->r != osc->r0)
    {
        const cpg_scalar k = cpg_min(cpg_mul(cpg_tstep_mul(osc->omega, ts), osc->mu), CPG_S(1.0));
        osc->r = cpg_sub(osc->r, cpg_mul(k, cpg_sub(osc->r, osc->r0)));
    }
#if defined(CPG_FIXED_POINT)
    /* exact omega dt in Q44; the part below one LSB is carried to the next step */
    const int64_t sum = w_dt44 + (int64_t)osc->phi_sub;
    osc->phi_sub = (uint32_t)(sum & 0xFFFFFFF);
    osc->phi = cpg_wrap_2pi(cpg_add(osc->phi, cpg_sat64(sum >> 28)));
#else
    osc->phi = cpg_wrap_2pi(cpg_add(osc->phi, cpg_mul(osc->omega, ts.dt)));
#endif
}

cpg_status cpg_osc_reset_phase(cpg_osc *osc, cpg_scalar phi)
{
    CPG_CHECK(osc != NULL, CPG_ERR_ARG);
    const cpg_status s = cpg_check_range(phi, cpg_neg(CPG_VALUE_MAX), CPG_VALUE_MAX);
    if (s != CPG_OK)
        return s;
    osc->phi = cpg_wrap_2pi(phi);
    return CPG_OK;
}

cpg_status cpg_osc_set_omega(cpg_osc *osc, cpg_scalar omega)
{
    CPG_CHECK(osc != NULL, CPG_ERR_ARG);
    const cpg_status s = cpg_check_range(omega, CPG_OSC_OMEGA_MIN, CPG_OSC_OMEGA_MAX);
    if (s != CPG_OK)
        return s;
    osc->omega = omega;
    return CPG_OK;
}

cpg_status cpg_osc_set_r0(cpg_osc *osc, cpg_scalar r0)
{
    CPG_CHECK(osc != NULL, CPG_ERR_ARG);
    const cpg_status s = cpg_check_range(r0, CPG_S(0.0), CPG_OSC_R_MAX);
    if (s != CPG_OK)
        return s;
    osc->r0 = r0;
    return CPG_OK;
}

cpg_status cpg_osc_update_omega(cpg_scalar omega_hat, cpg_scalar omega_meas, cpg_scalar K,
                                cpg_scalar *omega_out)
{
    CPG_CHECK(omega_out != NULL, CPG_ERR_ARG);
    cpg_status s = cpg_check_range(omega_hat, CPG_OSC_OMEGA_MIN, CPG_OSC_OMEGA_MAX);
    s = cpg_status_worst(s, cpg_check_range(omega_meas, CPG_OSC_OMEGA_MIN, CPG_OSC_OMEGA_MAX));
    s = cpg_status_worst(s, cpg_check_range(K, CPG_S(0.0), CPG_S(1.0)));
    if (s != CPG_OK)
        return s;
    *omega_out = cpg_add(omega_hat, cpg_mul(K, cpg_sub(omega_meas, omega_hat))); /* (19) */
    return CPG_OK;
}
