// SPDX-License-Identifier: Apache-2.0
/// @file pd.h
/// Low-gain PD tracking of one joint with a torque limit.
///
/// Nakanishi et al. 2004, Table II (law form: docs/paper.md 1.8):
///   tau = clamp(Kp (theta_d - theta) + Kd (thetadot_d - thetadot), -tau_max, tau_max)
///
/// | parameter | default | range (both builds) | unit      |
/// |-----------|---------|---------------------|-----------|
/// | kp        | 8       | [0, 1e4]            | N m/rad   |
/// | kd        | 0.05    | [0, 1e3]            | N m s/rad |
/// | tau_max   | 3       | [1e-3, 1000]        | N m       |
/// Outside: CPG_ERR_ARG (non-finite: CPG_ERR_NUMERIC). Step inputs within
/// +-CPG_VALUE_MAX. Every CPG_OK torque is finite and within +-tau_max.
///
/// Fixed-point behavior: the products saturate at +-32768 N m before the clamp.
#ifndef CPG_PD_H
#define CPG_PD_H

#include "cpg/scalar.h"

/// Largest accepted gains [N m/rad], [N m s/rad] and torque limits [N m].
#define CPG_PD_KP_MAX CPG_S(1e4)
#define CPG_PD_KD_MAX CPG_S(1e3)
#define CPG_PD_TAU_MIN CPG_S(1e-3)
#define CPG_PD_TAU_MAX CPG_S(1000.0)

/// Gains of one joint. Start from cpg_pd_default_def().
typedef struct cpg_pd_def
{
    cpg_scalar kp;            ///< Position gain, >= 0 [N m/rad].
    cpg_scalar kd;            ///< Velocity gain, >= 0 [N m s/rad].
    cpg_scalar tau_max;       ///< Torque limit, > 0 [N m].
    uint32_t internal_cookie; ///< Set by cpg_pd_default_def(); do not touch.
} cpg_pd_def;

/// What a tracker keeps of its def (no cookie). Internal.
typedef struct cpg_pd_kept
{
    cpg_scalar kp;      ///< [N m/rad]
    cpg_scalar kd;      ///< [N m s/rad]
    cpg_scalar tau_max; ///< [N m]
} cpg_pd_kept;

/// One joint's tracker with its statistics.
typedef struct cpg_pd
{
    cpg_scalar tau;       ///< Last torque command [N m].
    cpg_scalar tau_peak;  ///< Largest |torque| requested before the clamp [N m].
    uint32_t n_saturated; ///< Ticks in which the limit was hit [-].
    cpg_pd_kept def;      ///< What init keeps of the def.
} cpg_pd;

/// Defaults: the paper's hip gains (kp 8, kd 0.05), tau_max 3.
CPG_API cpg_pd_def cpg_pd_default_def(void);
/// @return CPG_OK, CPG_ERR_ARG (NULL, cookie, a field out of range), CPG_ERR_NUMERIC.
CPG_API cpg_status cpg_pd_init(cpg_pd *pd, const cpg_pd_def *def);
/// Clear the last torque and the statistics.
CPG_API void cpg_pd_reset(cpg_pd *pd);
/// Compute the torque.
/// @param[in] q_des [rad] @param[in] qd_des [rad/s] @param[in] q [rad] @param[in] qd [rad/s]
/// @param[out] tau torque command [N m]
/// @return CPG_OK, CPG_ERR_ARG (NULL, an input beyond +-CPG_VALUE_MAX),
///         CPG_ERR_NUMERIC (non-finite input); on error pd and tau are unchanged.
CPG_API cpg_status cpg_pd_step(cpg_pd *pd, cpg_scalar q_des, cpg_scalar qd_des, cpg_scalar q,
                               cpg_scalar qd, cpg_scalar *tau);

#endif /* CPG_PD_H */
