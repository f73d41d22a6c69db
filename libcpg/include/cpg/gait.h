// SPDX-License-Identifier: Apache-2.0
/// @file gait.h
/// The four-joint CPG network: one phase oscillator per joint (L hip, L knee,
/// R hip, R knee) sharing the frequency estimate omega_hat; heel-strike
/// detection from raw foot-contact booleans; phase reset; frequency adaptation.
///
/// Nakanishi et al. 2004, section II-B, Table II, eqs (18)-(20):
///   at a heel strike of leg s: phi(joints of s) <- 0, phi(other leg) <- pi   (18)
///   omega_hat <- omega_hat + K (pi / T_step - omega_hat)                 (19, 20)
///   T_step = time between consecutive heel strikes of alternating feet.
/// A heel strike is a touchdown (contact false -> true) of the swing foot (the
/// foot that is not the current stance foot), at least refractory_s after the
/// previous strike, and only after that foot has been off the ground for at
/// least min_swing_s (a bounce right after lift-off is not a touchdown).
/// Contact chatter after a touchdown therefore produces one strike. The measured frequency
/// pi/T_step is clamped to [omega_hat / meas_ratio_max, omega_hat * meas_ratio_max] and to
/// [omega_min, omega_max], so one missed or spurious event cannot throw
/// omega_hat far away. The paper's literal behaviour is recovered with
/// refractory_s = 0, min_swing_s = 0, meas_ratio_max = 0 (off), alternate = false and wide
/// omega_min/omega_max.
///
/// | parameter      | default | range (both builds)   | unit  |
/// |----------------|---------|-----------------------|-------|
/// | omega0         | 4.78    | [1e-3, 1000]          | rad/s |
/// | K              | 0.5     | [0, 1]                | -     |
/// | adapt          | true    | -                     | -     |
/// | r0, mu         | 1, 1    | [0, 100], [1e-3, 1000]| -     |
/// | refractory_s   | 0.1     | [0, 60]               | s     |
/// | min_swing_s    | 0.03    | [0, 60]               | s     |
/// | meas_ratio_max | 2       | 0 or (1, 1000]        | -     |
/// | omega_min/max  | 1 / 40  | [1e-3, 1000], min < max | rad/s |
/// | alternate      | true    | -                     | -     |
/// Outside: CPG_ERR_ARG (non-finite: CPG_ERR_NUMERIC).
///
/// Fixed-point behavior: times accumulate in Q16.16 seconds (resolution
/// 15 us) with a 12-bit remainder of the step's 28-bit time (cpg_tstep), so a
/// step of 1 ms given by cpg_tstep_from_us does not drift the clocks (a
/// Q16.16 dt of 1 ms is 66 LSB = 1.0071 ms).
#ifndef CPG_GAIT_H
#define CPG_GAIT_H

#include "cpg/osc.h"

/// Longest accepted refractory and swing times [s].
#define CPG_GAIT_TIME_MAX CPG_S(60.0)

/// Joint index, in the paper's order.
typedef enum cpg_joint
{
    CPG_JOINT_L_HIP = 0,
    CPG_JOINT_L_KNEE = 1,
    CPG_JOINT_R_HIP = 2,
    CPG_JOINT_R_KNEE = 3,
    CPG_JOINT_COUNT = 4
} cpg_joint;

/// Leg index.
typedef enum cpg_leg
{
    CPG_LEG_LEFT = 0,
    CPG_LEG_RIGHT = 1,
    CPG_LEG_COUNT = 2,
    CPG_LEG_NONE = -1
} cpg_leg;

/// Parameters of the network. Start from cpg_gait_default_def().
typedef struct cpg_gait_def
{
    cpg_scalar omega0;       ///< Initial frequency estimate, > 0 [rad/s].
    cpg_scalar K;            ///< Frequency-update gain of eq (19), in [0, 1] [-].
    bool adapt;              ///< Apply eq (19) at heel strikes.
    cpg_scalar r0;           ///< Relative amplitude of every oscillator, >= 0 [-].
    cpg_scalar mu;           ///< Amplitude gain, > 0 [-].
    cpg_scalar refractory_s; ///< Minimum time between heel strikes, >= 0 [s].
    cpg_scalar min_swing_s;  ///< Minimum time a foot is off the ground before its touchdown counts,
                             ///< >= 0 [s].
    cpg_scalar meas_ratio_max; ///< Clamp of pi/T_step relative to omega_hat, 0 (off) or > 1 [-].
    cpg_scalar omega_min;      ///< Lower clamp of pi/T_step, > 0 [rad/s].
    cpg_scalar omega_max;      ///< Upper clamp of pi/T_step, > omega_min [rad/s].
    bool alternate;            ///< Only the swing foot can strike (false: any touchdown).
    uint32_t internal_cookie;  ///< Set by cpg_gait_default_def(); do not touch.
} cpg_gait_def;

/// What happened during one cpg_gait_step.
typedef struct cpg_gait_event
{
    int heel_strike;       ///< Leg that struck this tick (cpg_leg), or CPG_LEG_NONE.
    cpg_scalar t_step;     ///< Duration of the step that just ended (0 for the first) [s].
    cpg_scalar omega_meas; ///< pi / t_step after clamping (0 for the first) [rad/s].
    cpg_scalar phi_before; ///< Phase of the striking leg's hip oscillator before reset [rad].
} cpg_gait_event;

/// What the network keeps of its def (no cookie, flags packed). Internal.
typedef struct cpg_gait_kept
{
    cpg_scalar omega0;         ///< [rad/s]
    cpg_scalar K;              ///< [-]
    cpg_scalar r0;             ///< [-]
    cpg_scalar mu;             ///< [-]
    cpg_scalar refractory_s;   ///< [s]
    cpg_scalar min_swing_s;    ///< [s]
    cpg_scalar meas_ratio_max; ///< [-]
    cpg_scalar omega_min;      ///< [rad/s]
    cpg_scalar omega_max;      ///< [rad/s]
    bool adapt;                ///< Apply eq (19).
    bool alternate;            ///< Only the swing foot can strike.
} cpg_gait_kept;

/// The network. Read the documented fields only.
typedef struct cpg_gait
{
    cpg_osc osc[CPG_JOINT_COUNT];       ///< One oscillator per joint (cpg_joint order).
    cpg_scalar omega_hat;               ///< Shared frequency estimate [rad/s].
    cpg_scalar t_since_strike;          ///< Time since the last heel strike [s].
    cpg_scalar time;                    ///< Time since init [s].
    int stance_leg;                     ///< Leg of the last heel strike (cpg_leg), or CPG_LEG_NONE.
    uint32_t steps;                     ///< Heel strikes so far [-].
    bool contact_prev[CPG_LEG_COUNT];   ///< Contact booleans of the previous tick.
    cpg_scalar air_time[CPG_LEG_COUNT]; ///< Time each foot has been off the ground, counted up to
                                        ///< min_swing_s [s].
#if defined(CPG_FIXED_POINT)
    uint32_t strike_sub; ///< t_since_strike below one LSB [2^-28 s].
    uint32_t time_sub;   ///< time below one LSB [2^-28 s].
    cpg_scalar w_dt; ///< osc[0]'s phase advance of the last step, cpg_tstep_mul(omega, dt) [rad].
#endif
    cpg_gait_kept def; ///< What init keeps of the def.
} cpg_gait;

/// Defaults as in the table above.
CPG_API cpg_gait_def cpg_gait_default_def(void);
/// Initialise: legs at phase 0 (left) and pi (right), omega_hat = omega0, no stance leg.
/// @return CPG_OK, CPG_ERR_ARG (NULL, cookie, range), CPG_ERR_NUMERIC.
CPG_API cpg_status cpg_gait_init(cpg_gait *gait, const cpg_gait_def *def);
/// Back to the post-init state.
CPG_API void cpg_gait_reset(cpg_gait *gait);
/// One tick: detect a heel strike from the raw contacts, reset phases and
/// update omega_hat if there is one, then advance all oscillators by dt.
/// @param[in] contact foot contact booleans (CPG_LEG_COUNT) @param[in] dt > 0 [s]
/// @param[out] event what happened (may be NULL)
/// @return CPG_OK, CPG_ERR_ARG, CPG_ERR_NUMERIC.
CPG_API cpg_status cpg_gait_step(cpg_gait *gait, const bool *contact, cpg_scalar dt,
                                 cpg_gait_event *event);
/// cpg_gait_step with an exact time step (see cpg_tstep).
CPG_API cpg_status cpg_gait_step_ts(cpg_gait *gait, const bool *contact, cpg_tstep ts,
                                    cpg_gait_event *event);
/// Register a heel strike of leg now (bypasses contact detection and the
/// refractory time, not the T_step clamps). Does not advance time.
/// @return CPG_OK, CPG_ERR_ARG (NULL, bad leg), CPG_ERR_NUMERIC (t_step of zero
///         on a second strike at the same instant).
CPG_API cpg_status cpg_gait_heel_strike(cpg_gait *gait, int leg, cpg_gait_event *event);
/// Start the network at a heel strike of leg (cpg_gait_heel_strike) and take
/// the current contacts (CPG_LEG_COUNT) as the previous tick's, so the touchdown
/// that started it does not count again at the next step.
/// @return as cpg_gait_heel_strike; CPG_ERR_ARG also for NULL contact.
CPG_API cpg_status cpg_gait_start(cpg_gait *gait, int leg, const bool *contact,
                                  cpg_gait_event *event);
/// Shift every oscillator's phase by shift, in [-pi, pi] [rad] (the legs stay
/// pi apart; phases wrapped into [0, 2pi)).
/// @return CPG_OK, CPG_ERR_ARG (NULL, out of range), CPG_ERR_NUMERIC (not finite).
CPG_API cpg_status cpg_gait_shift_phase(cpg_gait *gait, cpg_scalar shift);
/// Set the shared frequency estimate, in [CPG_OSC_OMEGA_MIN, CPG_OSC_OMEGA_MAX] [rad/s].
CPG_API cpg_status cpg_gait_set_omega(cpg_gait *gait, cpg_scalar omega);

#endif /* CPG_GAIT_H */
