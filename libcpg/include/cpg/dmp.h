// SPDX-License-Identifier: Apache-2.0
/// @file dmp.h
/// Rhythmic dynamical movement primitive: the transformation system of one
/// joint, driven by a phase oscillator (osc.h) and a learned forcing term (lwr.h).
///
/// Nakanishi et al. 2004, eqs (4), (5), (8) and docs/paper.md 1.4:
///   tau z_dot = alpha_z (beta_z (y_m - y) - z)          (4)
///   tau y_dot = z + f(v, phi)                           (5)
///   desired velocity y_dot = omega (z + f), tau = 1/omega
/// Learning targets (cpg_dmp_teach), with the demonstration driving z:
///   exact (default): f_target = tau y_dot_demo - z_demo, where z_demo is
///     integrated along the demo by eq (4) with y = y_demo
///   paper eq (8), tau added: f_target = tau y_dot_demo - beta_z (y_m - y_demo)
/// Integration is explicit Euler at the caller's dt. Teaching uses the same
/// discrete z update, so with y_dot_demo = (y[n+1] - y[n]) / dt (forward
/// difference) the discrete DMP reproduces the sampled demo exactly up to the
/// regression error.
///
/// | parameter | default | range (both builds) | unit |
/// |-----------|---------|---------------------|------|
/// | alpha_z   | 25      | [1e-3, 1000]        | -    |
/// | beta_z    | 6.25    | [1e-3, 1000]        | -    |
/// | y_m       | 0       | +-CPG_VALUE_MAX     | rad  |
/// | y0, z0    | 0       | +-CPG_VALUE_MAX     | rad  |
/// | dt        | -       | [CPG_DT_MIN, CPG_DT_MAX] | s |
/// Outside: CPG_ERR_ARG (non-finite: CPG_ERR_NUMERIC). A step whose y, z or
/// ydot (or a forcing term f) would leave +-CPG_VALUE_MAX returns
/// CPG_ERR_NUMERIC with the state unchanged, in both builds.
///
/// Fixed-point behavior: Euler steps saturate instead of wrapping (a
/// saturated result is outside +-CPG_VALUE_MAX, so it is refused as above).
#ifndef CPG_DMP_H
#define CPG_DMP_H

#include "cpg/lwr.h"
#include "cpg/osc.h"

/// Accepted gains alpha_z, beta_z [-].
#define CPG_DMP_GAIN_MIN CPG_S(1e-3)
#define CPG_DMP_GAIN_MAX CPG_S(1000.0)

/// Learning target form.
typedef enum cpg_dmp_target
{
    CPG_DMP_TARGET_EXACT = 0, ///< f = tau y_dot - z_demo (docs/paper.md 1.4).
    CPG_DMP_TARGET_EQ8 = 1    ///< f = tau y_dot - beta_z (y_m - y_demo) (paper eq 8 + tau).
} cpg_dmp_target;

/// Parameters of one transformation system. Start from cpg_dmp_default_def().
typedef struct cpg_dmp_def
{
    cpg_scalar alpha_z;       ///< Gain alpha_z, > 0 [-].
    cpg_scalar beta_z;        ///< Gain beta_z, > 0 [-].
    cpg_scalar y_m;           ///< Offset (anchor) of the oscillation [rad].
    cpg_scalar y0;            ///< Initial output y(0) [rad].
    cpg_scalar z0;            ///< Initial state z(0) [rad].
    cpg_dmp_target target;    ///< Learning target form.
    uint32_t internal_cookie; ///< Set by cpg_dmp_default_def(); do not touch.
} cpg_dmp_def;

/// One transformation system. Read the documented fields only.
typedef struct cpg_dmp
{
    cpg_scalar y;       ///< Desired position [rad].
    cpg_scalar z;       ///< Scaled velocity state [rad].
    cpg_scalar ydot;    ///< Desired velocity of the last step, omega (z + f) [rad/s].
    cpg_scalar f;       ///< Forcing term of the last step [rad].
    cpg_scalar y_m;     ///< Current offset [rad].
    const cpg_lwr *lwr; ///< Forcing-term regressor (not owned; may be shared).
    cpg_dmp_def def;    ///< Copy of the def.
} cpg_dmp;

/// Defaults: alpha_z = 25, beta_z = 6.25, y_m = y0 = z0 = 0, exact target.
CPG_API cpg_dmp_def cpg_dmp_default_def(void);
/// Initialise. lwr is the forcing term; it must outlive the DMP.
/// @return CPG_OK, CPG_ERR_ARG (NULL, cookie, a field out of range, target), CPG_ERR_NUMERIC.
CPG_API cpg_status cpg_dmp_init(cpg_dmp *dmp, const cpg_dmp_def *def, const cpg_lwr *lwr);
/// Back to (y0, z0) and the def's y_m.
CPG_API void cpg_dmp_reset(cpg_dmp *dmp);
/// One Euler step driven by the oscillator's phase, amplitude and frequency.
/// @param[in] osc oscillator (not stepped here) @param[in] dt step, > 0 [s]
/// @return CPG_OK, CPG_ERR_ARG, CPG_ERR_NUMERIC (non-finite dt or a state that became non-finite).
CPG_API cpg_status cpg_dmp_step(cpg_dmp *dmp, const cpg_osc *osc, cpg_scalar dt);
/// cpg_dmp_step with the forcing term already evaluated (for example by
/// cpg_lwr_predict_pair, shared between joints).
/// @param[in] osc oscillator @param[in] f forcing term at osc's phase [rad] @param[in] dt > 0 [s]
/// @return CPG_OK, CPG_ERR_ARG, CPG_ERR_NUMERIC.
CPG_API cpg_status cpg_dmp_step_f(cpg_dmp *dmp, const cpg_osc *osc, cpg_scalar f, cpg_scalar dt);
/// cpg_dmp_step_f with an exact time step (see cpg_tstep).
CPG_API cpg_status cpg_dmp_step_f_ts(cpg_dmp *dmp, const cpg_osc *osc, cpg_scalar f, cpg_tstep ts);
/// Teaching step: computes the learning target from one demo sample, then advances
/// z along the demo (y is set to y_demo). Does not touch the regressor.
/// @param[in] y_demo demo position [rad] @param[in] ydot_demo demo velocity [rad/s]
/// @param[in] omega frequency of the demo, > 0 [rad/s] @param[in] dt step, > 0 [s]
/// @param[out] f_target target for the regressor [rad]
/// @return CPG_OK, CPG_ERR_ARG, CPG_ERR_NUMERIC.
CPG_API cpg_status cpg_dmp_teach(cpg_dmp *dmp, cpg_scalar y_demo, cpg_scalar ydot_demo,
                                 cpg_scalar omega, cpg_scalar dt, cpg_scalar *f_target);
/// Batch teaching: cpg_dmp_teach over n demo samples in order (one call instead
/// of n, for bindings and off-line learning). Inputs are checked before any
/// step; on error the DMP is unchanged.
/// @param[in] y_demo (n) [rad] @param[in] ydot_demo (n) [rad/s]
/// @param[out] f_target (n) [rad], or NULL to only advance z (a warm-up)
/// @return CPG_OK, CPG_ERR_ARG (NULL, omega or dt <= 0), CPG_ERR_NUMERIC.
CPG_API cpg_status cpg_dmp_teach_run(cpg_dmp *dmp, const cpg_scalar *y_demo,
                                     const cpg_scalar *ydot_demo, size_t n, cpg_scalar omega,
                                     cpg_scalar dt, cpg_scalar *f_target);
/// Set the state (for example onto a stored limit-cycle point) [rad].
CPG_API cpg_status cpg_dmp_set_state(cpg_dmp *dmp, cpg_scalar y, cpg_scalar z);
/// Set the offset y_m [rad].
CPG_API cpg_status cpg_dmp_set_offset(cpg_dmp *dmp, cpg_scalar y_m);
/// Batch rollout: n steps of cpg_osc_step + cpg_dmp_step; writes y and ydot
/// after each step (either output may be NULL).
/// @param[out] y (n) [rad] @param[out] ydot (n) [rad/s] @param[out] phi (n) [rad] (may be NULL)
/// @return first error status of a step (outputs up to it are written), or CPG_OK.
CPG_API cpg_status cpg_dmp_run(cpg_dmp *dmp, cpg_osc *osc, cpg_scalar dt, size_t n, cpg_scalar *y,
                               cpg_scalar *ydot, cpg_scalar *phi);

#endif /* CPG_DMP_H */
