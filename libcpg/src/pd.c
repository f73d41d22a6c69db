// SPDX-License-Identifier: Apache-2.0
#include "cpg/pd.h"

#include "core.h"

cpg_pd_def cpg_pd_default_def(void)
{
    cpg_pd_def d;
    d.kp = CPG_S(8.0);
    d.kd = CPG_S(0.05);
    d.tau_max = CPG_S(3.0);
    d.internal_cookie = CPG_COOKIE;
    return d;
}

cpg_status cpg_pd_init(cpg_pd *pd, const cpg_pd_def *def)
{
    CPG_CHECK(pd != NULL && def != NULL, CPG_ERR_ARG);
    CPG_CHECK(def->internal_cookie == CPG_COOKIE, CPG_ERR_ARG);
    cpg_status s = cpg_check_range(def->kp, CPG_S(0.0), CPG_PD_KP_MAX);
    s = cpg_status_worst(s, cpg_check_range(def->kd, CPG_S(0.0), CPG_PD_KD_MAX));
    s = cpg_status_worst(s, cpg_check_range(def->tau_max, CPG_PD_TAU_MIN, CPG_PD_TAU_MAX));
    if (s != CPG_OK)
        return s;
    pd->def = *def;
    cpg_pd_reset(pd);
    return CPG_OK;
}

void cpg_pd_reset(cpg_pd *pd)
{
    if (pd == NULL)
        return;
    pd->tau = CPG_S(0.0);
    pd->tau_peak = CPG_S(0.0);
    pd->n_saturated = 0;
}

cpg_status cpg_pd_step(cpg_pd *pd, cpg_scalar q_des, cpg_scalar qd_des, cpg_scalar q, cpg_scalar qd,
                       cpg_scalar *tau)
{
    CPG_CHECK(pd != NULL && tau != NULL, CPG_ERR_ARG);
    /* one compare per input (a NaN fails it); the status only if one fails */
    if (!(cpg_abs(q_des) <= CPG_VALUE_MAX && cpg_abs(qd_des) <= CPG_VALUE_MAX &&
          cpg_abs(q) <= CPG_VALUE_MAX && cpg_abs(qd) <= CPG_VALUE_MAX))
    {
        const cpg_scalar in[4] = {q_des, qd_des, q, qd};
        return cpg_check_values(in, 4);
    }
    *tau = cpg_pd_law(pd, q_des, qd_des, q, qd);
    return CPG_OK;
}

cpg_scalar cpg_pd_law(cpg_pd *pd, cpg_scalar q_des, cpg_scalar qd_des, cpg_scalar q, cpg_scalar qd)
{
    /* bounded inputs and gains keep u finite (|u| < 1e9 N m), so the clamp
     * below (which a NaN would pass) always holds the torque to tau_max */
    const cpg_scalar u =
        cpg_add(cpg_mul(pd->def.kp, cpg_sub(q_des, q)), cpg_mul(pd->def.kd, cpg_sub(qd_des, qd)));
    const cpg_scalar mag = cpg_abs(u);
    if (mag > pd->tau_peak)
        pd->tau_peak = mag;
    if (mag > pd->def.tau_max)
        ++pd->n_saturated;
    pd->tau = cpg_clamp(u, cpg_neg(pd->def.tau_max), pd->def.tau_max);
    return pd->tau;
}
