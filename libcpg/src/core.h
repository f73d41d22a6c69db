// SPDX-License-Identifier: Apache-2.0
/// @file core.h
/// Internal helpers shared by the libcpg sources. Never installed.
#ifndef CPG_CORE_H
#define CPG_CORE_H

#include "cpg/scalar.h"

/// Worst cpg_check_range status of n values against +-CPG_VALUE_MAX (CPG_OK,
/// CPG_ERR_ARG for a value out of range, CPG_ERR_NUMERIC for a non-finite one).
cpg_status cpg_check_values(const cpg_scalar *x, int n);
/* n weights within +-CPG_LWR_WEIGHT_MAX (lwr.h): CPG_OK, CPG_ERR_ARG, or
 * CPG_ERR_NUMERIC (non-finite) [rad]. */
cpg_status cpg_lwr_check_weights(const cpg_scalar *w, int n);

/// True if x is finite and within +-CPG_VALUE_MAX (a Q16.16 rail is outside).
/// One compare: NaN and inf fail it (no isfinite call, which newlib makes a
/// function call at -Os).
static inline bool cpg_bounded(cpg_scalar x)
{
#if defined(CPG_FIXED_POINT) /* a range, not cpg_abs: no saturating negation (M0) */
    return x >= cpg_neg(CPG_VALUE_MAX) && x <= CPG_VALUE_MAX;
#else
    return cpg_abs(x) <= CPG_VALUE_MAX;
#endif
}

/// The tick-path form of cpg_check_range(x, -max, max): CPG_OK, CPG_ERR_ARG
/// beyond max, CPG_ERR_NUMERIC if x is not finite. max > 0. Inline in float
/// (one compare, which a NaN fails: the Cortex-M4F tick stays short), out of
/// line in fixed point (src/base.c: the Cortex-M0 image stays small).
#if defined(CPG_FIXED_POINT)
cpg_status cpg_check_abs(cpg_scalar x, cpg_scalar max);
#else
static inline cpg_status cpg_check_abs(cpg_scalar x, cpg_scalar max)
{
    if (cpg_abs(x) <= max)
        return CPG_OK;
    return cpg_isfinite(x) ? CPG_ERR_ARG : CPG_ERR_NUMERIC;
}
#endif

/// CPG_OK if the step is in [CPG_DT_MIN, CPG_DT_MAX] (and, fixed, its fine
/// value too); CPG_ERR_NUMERIC if dt is not finite; else CPG_ERR_ARG.
static inline cpg_status cpg_tstep_check(cpg_tstep t)
{
#if defined(CPG_FIXED_POINT)
    if (t.dt_q28 < 2048 || t.dt_q28 > CPG_DT_MAX_Q28)
        return CPG_ERR_ARG;
#endif
    if (t.dt >= CPG_DT_MIN && t.dt <= CPG_DT_MAX)
        return CPG_OK;
    return cpg_isfinite(t.dt) ? CPG_ERR_ARG : CPG_ERR_NUMERIC;
}

/* cpg_lwr forward declarations for the view below (lwr.h) */
struct cpg_lwr;
struct cpg_lwr_def;
/// A regressor without storage, for evaluation only (the controller's init
/// probe): kernels computed on the fly, bit for bit the table values; weights
/// w (2 N, validated by the caller, read only; NULL = all zero); no P. Checks
/// the def as cpg_lwr_init does.
cpg_status cpg_lwr_init_view(struct cpg_lwr *lwr, const struct cpg_lwr_def *def,
                             const cpg_scalar *w);
/// Give a regressor (a view) its centre tables cos c_k, sin c_k (N each),
/// filled as cpg_lwr_init fills its own.
void cpg_lwr_set_centres(struct cpg_lwr *lwr, cpg_scalar *cos_c, cpg_scalar *sin_c);
/// Give a view its own weights w (2 N, set to zero) and, to learn, P (3 N,
/// set to p0 I; NULL: no learning): then it is the regressor cpg_lwr_init
/// makes (the two inits and the controller's, one body).
void cpg_lwr_attach(struct cpg_lwr *lwr, cpg_scalar *w, cpg_scalar *P);

/// Keeps a cold path (start-up, faults) out of its caller, so the hot
/// path's frame and code stay small; a hint only.
#if defined(__GNUC__)
#define CPG_NOINLINE __attribute__((noinline))
#else
#define CPG_NOINLINE
#endif

/// Keeps a small helper of the tick inline where -Os would call it (a hint elsewhere).
#if defined(__GNUC__)
#define CPG_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define CPG_ALWAYS_INLINE inline
#endif

/// cpg_lwr_predict_pair without its checks, for a caller that guarantees
/// them (the controller's tick: both regressors from one init with shared
/// centres, phi in [0, 2pi) from its oscillators, r their validated r0):
/// f[0], f[1] are the forcing terms of a and b [rad].
void cpg_lwr_pair_eval(const struct cpg_lwr *a, const struct cpg_lwr *b, cpg_scalar phi,
                       cpg_scalar ra, cpg_scalar rb, cpg_scalar f[2]);

/* cpg_osc forward declaration (osc.h) */
struct cpg_osc;
/// cpg_osc_step_ts for a step the caller validated (cpg_tstep_check): no checks.
void cpg_osc_advance(struct cpg_osc *osc, cpg_tstep ts);
#if defined(CPG_FIXED_POINT)
/* cpg_osc_advance given the exact product omega dt_q28 (cpg_mul_wide), which
 * oscillators at one omega share (cpg_gait) [rad 2^44]. */
void cpg_osc_advance_q44(struct cpg_osc *osc, cpg_tstep ts, int64_t w_dt44);
#endif

/* cpg_dmp and cpg_pd forward declarations for the tick-path steps below (dmp.h, pd.h) */
struct cpg_dmp;
struct cpg_pd;
/// cpg_dmp_step_f_ts with the step's phase advance w_dt = cpg_tstep_mul(omega, ts)
/// given (the controller's four DMPs share one) and without the step check
/// (the caller validated ts): the same result [rad/s], [rad].
cpg_status cpg_dmp_step_wdt(struct cpg_dmp *dmp, cpg_scalar omega, cpg_scalar w_dt, cpg_scalar f);
/// The PD law of cpg_pd_step for inputs the caller knows to be within
/// +-CPG_VALUE_MAX (no checks): updates the statistics, returns the torque [N m].
cpg_scalar cpg_pd_law(struct cpg_pd *pd, cpg_scalar q_des, cpg_scalar qd_des, cpg_scalar q,
                      cpg_scalar qd);
/// cpg_dmp_teach on a teaching state z kept outside the DMP (the controller's
/// on-line learning: the DMP's own y, z, ydot, f are not touched): the same
/// target and the same z update from dmp's def and offset; on error *z and
/// *f_target are unchanged. No NULL checks (internal).
cpg_status cpg_dmp_teach_z(const struct cpg_dmp *dmp, cpg_scalar *z, cpg_scalar y_demo,
                           cpg_scalar ydot_demo, cpg_scalar omega, cpg_scalar dt,
                           cpg_scalar *f_target);

#endif /* CPG_CORE_H */
