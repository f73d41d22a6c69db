#include "cpg/osc.h"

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
    if (!cpg_isfinite(def->omega) || !cpg_isfinite(def->r0) || !cpg_isfinite(def->mu) ||
        !cpg_isfinite(def->phi0) || !cpg_isfinite(def->r_init))
        return CPG_ERR_NUMERIC;
    if (def->omega <= CPG_S(0.0) || def->r0 < CPG_S(0.0) || def->mu <= CPG_S(0.0) ||
        def->r_init < CPG_S(0.0))
        return CPG_ERR_ARG;
    osc->def = *def;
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
    osc->phi_sub = 0x8000u; /* half an LSB: the carried phase is rounded, not floored */
#endif
}

cpg_status cpg_osc_step(cpg_osc *osc, cpg_scalar dt)
{
    CPG_CHECK(osc != NULL, CPG_ERR_ARG);
    if (!cpg_isfinite(dt))
        return CPG_ERR_NUMERIC;
    if (dt <= CPG_S(0.0))
        return CPG_ERR_ARG;
    cpg_scalar w_dt = cpg_mul(osc->omega, dt);
    /* tau r_dot = -mu (r - r0)  ->  r_dot = -omega mu (r - r0) */
    osc->r = cpg_sub(osc->r, cpg_mul(cpg_mul(w_dt, osc->mu), cpg_sub(osc->r, osc->r0)));
#if defined(CPG_FIXED_POINT)
    /* exact omega dt in Q32; the part below one LSB is carried to the next step */
    const int64_t w_dt32 = cpg_mul_wide(osc->omega, dt) + (int64_t)osc->phi_sub;
    osc->phi_sub = (uint32_t)(w_dt32 & 0xFFFF);
    osc->phi = cpg_wrap_2pi(cpg_add(osc->phi, cpg_sat64(w_dt32 >> 16)));
#else
    osc->phi = cpg_wrap_2pi(cpg_add(osc->phi, w_dt));
#endif
    return CPG_OK;
}

cpg_status cpg_osc_reset_phase(cpg_osc *osc, cpg_scalar phi)
{
    CPG_CHECK(osc != NULL, CPG_ERR_ARG);
    if (!cpg_isfinite(phi))
        return CPG_ERR_NUMERIC;
    osc->phi = cpg_wrap_2pi(phi);
    return CPG_OK;
}

cpg_status cpg_osc_set_omega(cpg_osc *osc, cpg_scalar omega)
{
    CPG_CHECK(osc != NULL, CPG_ERR_ARG);
    if (!cpg_isfinite(omega))
        return CPG_ERR_NUMERIC;
    if (omega <= CPG_S(0.0))
        return CPG_ERR_ARG;
    osc->omega = omega;
    return CPG_OK;
}

cpg_status cpg_osc_set_r0(cpg_osc *osc, cpg_scalar r0)
{
    CPG_CHECK(osc != NULL, CPG_ERR_ARG);
    if (!cpg_isfinite(r0))
        return CPG_ERR_NUMERIC;
    if (r0 < CPG_S(0.0))
        return CPG_ERR_ARG;
    osc->r0 = r0;
    return CPG_OK;
}

cpg_status cpg_osc_update_omega(cpg_scalar omega_hat, cpg_scalar omega_meas, cpg_scalar K,
                                cpg_scalar *omega_out)
{
    CPG_CHECK(omega_out != NULL, CPG_ERR_ARG);
    if (!cpg_isfinite(omega_hat) || !cpg_isfinite(omega_meas) || !cpg_isfinite(K))
        return CPG_ERR_NUMERIC;
    if (omega_hat <= CPG_S(0.0) || omega_meas <= CPG_S(0.0) || K < CPG_S(0.0) || K > CPG_S(1.0))
        return CPG_ERR_ARG;
    *omega_out = cpg_add(omega_hat, cpg_mul(K, cpg_sub(omega_meas, omega_hat))); /* (19) */
    return CPG_OK;
}
