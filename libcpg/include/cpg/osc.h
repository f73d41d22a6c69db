// SPDX-License-Identifier: Apache-2.0
/// @file osc.h
/// Canonical rhythmic system (the phase oscillator of one DMP), its phase reset
/// and the step-to-step frequency update.
///
/// Nakanishi et al. 2004, eqs (1)-(3), (18)-(20):
///   tau * phi_dot = 1          -> phi_dot = omega, omega = 1/tau     (1), (3)
///   tau * r_dot   = -mu (r - r0)                                     (2)
///   v = [r cos(phi), r sin(phi)]                 amplitude signal
///   phi <- phi_hs at heel strike                 phase reset          (18)
///   omega^{n+1} = omega^n + K (omega_meas - omega^n)                  (19)
///   omega_meas  = pi / T_step                                        (20)
/// The phase is kept wrapped in [0, 2pi) so float resolution does not decay
/// over long runs.
///
/// | parameter | default | range (both builds) | unit    |
/// |-----------|---------|---------------------|---------|
/// | omega     | 2pi/1.17| [1e-3, 1000]        | rad/s   |
/// | r0, r_init| 1       | [0, 100]            | -       |
/// | mu        | 1       | [1e-3, 1000]        | -       |
/// | phi0      | 0       | +-CPG_VALUE_MAX     | rad     |
/// | dt        | -       | [CPG_DT_MIN, CPG_DT_MAX] = [1e-5, 7.5] | s |
/// Values outside are CPG_ERR_ARG (non-finite ones CPG_ERR_NUMERIC) in both
/// builds. The amplitude's Euler factor omega mu dt is capped at 1 (exact
/// relaxation), so r stays between its initial value and r0 for any dt.
///
/// Fixed-point behavior: phi in [0, 2pi). The phase step omega dt is carried
/// with 44 fractional bits (phi_sub) from the step's 28-bit time
/// (cpg_tstep), so the phase does not drift by the rounding of omega dt (up to
/// 1/2 LSB per step, 4e-3 rad over a 0.5 s step otherwise) nor by that of dt
/// (1 ms is 65.536 LSB) when the step comes from cpg_tstep_from_us.
#ifndef CPG_OSC_H
#define CPG_OSC_H

#include "cpg/scalar.h"

/// Accepted frequencies [rad/s], amplitudes [-] and amplitude gains [-] (table above).
#define CPG_OSC_OMEGA_MIN CPG_S(1e-3)
#define CPG_OSC_OMEGA_MAX CPG_S(1000.0)
#define CPG_OSC_R_MAX CPG_S(100.0)
#define CPG_OSC_MU_MIN CPG_S(1e-3)
#define CPG_OSC_MU_MAX CPG_S(1000.0)

/// Parameters of one phase oscillator. Start from cpg_osc_default_def().
typedef struct cpg_osc_def
{
    cpg_scalar omega;         ///< Initial natural frequency, > 0 [rad/s].
    cpg_scalar r0;            ///< Relative amplitude the amplitude r converges to, >= 0 [-].
    cpg_scalar mu;            ///< Amplitude convergence gain, > 0 [-].
    cpg_scalar phi0;          ///< Initial phase, wrapped into [0, 2pi) [rad].
    cpg_scalar r_init;        ///< Initial amplitude r(0), >= 0 [-].
    uint32_t internal_cookie; ///< Set by cpg_osc_default_def(); do not touch.
} cpg_osc_def;

/// What an oscillator keeps of its def, for reset (no cookie). Internal.
typedef struct cpg_osc_kept
{
    cpg_scalar omega;  ///< [rad/s]
    cpg_scalar r0;     ///< [-]
    cpg_scalar mu;     ///< [-]
    cpg_scalar phi0;   ///< [rad]
    cpg_scalar r_init; ///< [-]
} cpg_osc_kept;

/// One phase oscillator. Read the documented fields only.
typedef struct cpg_osc
{
    cpg_scalar phi;   ///< Phase in [0, 2pi) [rad].
    cpg_scalar r;     ///< Amplitude [-].
    cpg_scalar omega; ///< Frequency [rad/s].
    cpg_scalar r0;    ///< Target amplitude [-].
    cpg_scalar mu;    ///< Amplitude gain [-].
#if defined(CPG_FIXED_POINT)
    uint32_t phi_sub; ///< Phase below one LSB, carried between steps [2^-44 rad].
#endif
    cpg_osc_kept def; ///< What init keeps of the def (for reset).
} cpg_osc;

/// Default parameters (omega = 2pi/1.17 s, r0 = 1, mu = 1, phi0 = 0).
CPG_API cpg_osc_def cpg_osc_default_def(void);
/// Initialise from a def.
/// @return CPG_OK, CPG_ERR_ARG (NULL, bad cookie, a field out of its range),
///         CPG_ERR_NUMERIC (non-finite field).
CPG_API cpg_status cpg_osc_init(cpg_osc *osc, const cpg_osc_def *def);
/// Back to the post-init state.
CPG_API void cpg_osc_reset(cpg_osc *osc);
/// Advance phase and amplitude by dt (explicit Euler on r, exact on phi).
/// @param[in] dt step, in [CPG_DT_MIN, CPG_DT_MAX] [s]
/// @return CPG_OK, CPG_ERR_ARG (NULL, dt out of range), CPG_ERR_NUMERIC (dt not finite).
CPG_API cpg_status cpg_osc_step(cpg_osc *osc, cpg_scalar dt);
/// cpg_osc_step with an exact time step (see cpg_tstep).
CPG_API cpg_status cpg_osc_step_ts(cpg_osc *osc, cpg_tstep ts);
/// Set the phase (phase reset, eq 18) [rad]; wrapped into [0, 2pi).
CPG_API cpg_status cpg_osc_reset_phase(cpg_osc *osc, cpg_scalar phi);
/// Set the frequency, in [CPG_OSC_OMEGA_MIN, CPG_OSC_OMEGA_MAX] [rad/s].
CPG_API cpg_status cpg_osc_set_omega(cpg_osc *osc, cpg_scalar omega);
/// Set the target amplitude r0, in [0, CPG_OSC_R_MAX] [-].
CPG_API cpg_status cpg_osc_set_r0(cpg_osc *osc, cpg_scalar r0);

/// Eq (19): new frequency estimate after one step,
/// omega_out = omega_hat + K (omega_meas - omega_hat), with omega_meas = pi / T_step (eq 20).
/// @param[in] omega_hat current estimate, in [CPG_OSC_OMEGA_MIN, CPG_OSC_OMEGA_MAX] [rad/s]
/// @param[in] omega_meas measured frequency, in the same range [rad/s]
/// @param[in] K gain in [0, 1] [-]
/// @param[out] omega_out new estimate [rad/s]
/// @return CPG_OK, CPG_ERR_ARG (K out of range, a frequency <= 0, NULL),
///         CPG_ERR_NUMERIC (non-finite input).
CPG_API cpg_status cpg_osc_update_omega(cpg_scalar omega_hat, cpg_scalar omega_meas, cpg_scalar K,
                                        cpg_scalar *omega_out);

#endif /* CPG_OSC_H */
