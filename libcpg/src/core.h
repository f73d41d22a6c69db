// SPDX-License-Identifier: Apache-2.0
/// @file core.h
/// Internal helpers shared by the libcpg sources. Never installed.
#ifndef CPG_CORE_H
#define CPG_CORE_H

#include "cpg/scalar.h"

/// Worst cpg_check_range status of n values against +-CPG_VALUE_MAX (CPG_OK,
/// CPG_ERR_ARG for a value out of range, CPG_ERR_NUMERIC for a non-finite one).
cpg_status cpg_check_values(const cpg_scalar *x, int n);

/// True if x is finite and within +-CPG_VALUE_MAX (a Q16.16 rail is outside).
/// One compare: NaN and inf fail it (no isfinite call, which newlib makes a
/// function call at -Os).
static inline bool cpg_bounded(cpg_scalar x)
{
    return cpg_abs(x) <= CPG_VALUE_MAX;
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

#endif /* CPG_CORE_H */
