// SPDX-License-Identifier: Apache-2.0
/// @file controller.h
/// The controller tick: the one function the simulator and the firmware call
/// at 1 kHz. Sensors (4 joint angles, 4 velocities, 2 foot contacts) and dt in;
/// 4 joint torques and diagnostics out.
///
/// Composition (Nakanishi et al. 2004, Fig. 2): a cpg_gait network (phase
/// oscillators, heel strikes, frequency adaptation), one cpg_dmp per joint
/// whose forcing term is the learned regressor of its joint type (hip or knee,
/// shared by both legs, docs/paper.md 1.6), and one cpg_pd per joint.
///   theta_d = sign(type) * y,  thetadot_d = sign(type) * omega (z + f)
/// sign is the robot's sign convention relative to the learned data (the
/// paper's footnote 3: hip -1, knee +1).
///
/// Start-up (gait initiation; the paper hand-designed the first step): in
/// CPG_MODE_STARTUP the controller moves from the posture measured at the first
/// tick to the CPG's heel-strike posture (leading leg at phase 0, trailing leg
/// at phase pi) along a minimum-jerk path of startup_duration, lifting the
/// leading knee by startup_knee_lift on the way. The CPG is switched on
/// (CPG_MODE_WALK, heel strike of the leading leg) at that foot's touchdown
/// once it has been off the ground, or at startup_duration + startup_timeout.
/// With startup_duration = 0 the CPG runs from the first tick, its DMPs placed
/// on their limit cycle.
///
/// Phase coupling (phase_coupling = k_c > 0; a deviation from the paper, off by
/// default; docs/paper.md 4.5, sim_box2d/README.md has the evidence): between heel
/// strikes the oscillators are pulled toward the robot's own phase,
///   phi' = omega_hat + k_c clamp(dphi_r, +-phase_error_max),
///   dphi_r = (q - q_des) / (dq_des/dphi)   of the stance hip,
/// the phase at which the pattern would have the stance hip where it is
/// (first order; skipped where |dq_des/dphi| < 0.05 rad per rad). The heel-strike
/// reset (18) and the frequency update (19, 20) are unchanged.
///
/// Hip level calibration (level_gain > 0; a deviation from the paper, off by default,
/// sim_box2d/README.md "Frequency targets" has the evidence): at each heel strike
/// (double support) the slope of the line between the feet in the torso frame is computed
/// from the corrected joint angles, for legs of thigh length 1 and shank level_shank_ratio,
///   th = -q_hip (thigh from the downward vertical, forward +), sh = th - q_knee,
///   foot = (sin th + r sin sh, -(cos th + r cos sh)), slope = (y_R - y_L) / (x_R - x_L)
/// (none when |x_R - x_L| < 0.1), and the hip offset estimate moves toward the value that
/// levels it (a common error e on both hip readings rotates both legs: slope -tan e),
///   hip_offset <- clamp(hip_offset - level_gain * slope, +-level_offset_max),
/// and hip_offset is subtracted from both hip readings before every other use. On
/// level ground with the torso upright this removes a constant error common to both
/// hip encoders (which otherwise moves the walking frequency by about 2.5 % per mrad);
/// on a slope it would level the feet with the ground, hence the clamp (20 mrad: the
/// calibration errors of the target, while a 3 deg uphill still walks).
///
/// Swing-leg retraction (retract_angle > 0; a deviation from the paper, off by default,
/// sim_box2d/README.md "Frequency targets" has the evidence): while a hip oscillator's phase
/// is at or past retract_phase (the late swing of its leg; the heel strike resets it to 0),
/// that hip's desired angle is moved backward (against flexion) by retract_angle,
///   q_des_hip += -sign_hip * retract_angle   (qd_des unchanged),
/// so the PD pulls the swing leg back by Kp retract_angle before touchdown: the foot comes
/// down instead of skimming forward, and the touchdown time follows the body's fall. A
/// stance leg's phase stays below about pi, so a retract_phase above pi pulls only the
/// swing leg; the start-up move has none.
///
/// Foot placement (place_gain > 0; a deviation from the paper, off by default, for pushes:
/// sim_box2d/README.md "The defaults now: foot placement"): the hip's speed over the
/// stance foot, from the stance leg's joint rates (legs of thigh_length and
/// level_shank_ratio times it, linearised about the upright leg: cos 1), in flexion angles
/// y = sign q,
///   v = -((l_thigh + l_shank) dy_hip/dt - l_shank dy_knee/dt),
/// low-passed with the time constant place_filter (v_f += min(dt / place_filter, 1)
/// (v - v_f) on every walking tick with a stance leg; 0: none), and above place_speed the
/// swing leg's desired angles move by
///   dq = min(place_gain (v_f - place_speed), 0.5)   (qd_des unchanged):
/// the swing hip forward (flexion + dq) and the swing knee extended (flexion - dq, not
/// past straight: y_knee >= min(y_knee pattern, 0)), so the foot reaches forward and a push
/// forward lengthens the next step. Below place_speed nothing changes: a walk that never
/// reaches it is the walk without placement, bit for bit.
///
/// On-line learning (learn = true): each tick also treats the measured joint
/// motion as a demonstration (kinesthetic teaching: the teaching state z of
/// every joint advances every tick) and runs RLS updates of the joint type's
/// regressor, spread over ticks round-robin: with learn_every = m, joint j
/// updates on the ticks n (counted since init or reset) with n mod m = j mod m,
/// so each tick runs the updates of 4/m joints and each regressor still gets
/// one sample every m/2 ticks (m = 4: one joint per tick, the hip and the knee
/// regressors alternately). It stays RLS: the weights are those of the batch
/// solution over the samples used (tests/c/test_controller.c checks it,
/// and the learning error against m = 1).
///
/// | parameter        | default          | range (both builds) | unit  |
/// |------------------|------------------|---------------------|-------|
/// | lwr              | cpg_lwr_default_def(), learn off | lwr.h | - |
/// | weights          | NULL (zero)      | +-CPG_LWR_WEIGHT_MAX | rad  |
/// | dmp (y_m hip, knee) | 0, 0.35       | dmp.h               | rad   |
/// | r0               | 0.7              | gait.h              | -     |
/// | sign (hip, knee) | -1, +1           | +1 or -1            | -     |
/// | pd (hip, knee)   | kp 8 / 6, kd 0.05, tau_max 3 | pd.h    | N m/rad, N m s/rad, N m |
/// | gait             | cpg_gait_default_def() | gait.h        | -     |
/// | startup_duration | 0.5              | 0 or [1e-3, 60]     | s     |
/// | startup_knee_lift| 0.4              | [-pi, pi]           | rad   |
/// | startup_timeout  | 0.5              | [0, 60]             | s     |
/// | startup_leg      | CPG_LEG_LEFT     | left, right         | -     |
/// | phase_coupling   | 0 (off)          | [0, 1000], k_c dt_max <= 1 | 1/s |
/// | phase_error_max  | 0.5              | [1e-3, pi]          | rad   |
/// | level_gain       | 0 (off)          | [0, 1]              | -     |
/// | level_shank_ratio| 1                | [1e-3, 10]          | -     |
/// | level_offset_max | 0.02             | [0, 0.5]            | rad   |
/// | retract_angle    | 0 (off)          | [0, 0.5]            | rad   |
/// | retract_phase    | 5.4              | [0, 2 pi]           | rad   |
/// | place_gain       | 0 (off)          | [0, 2]              | rad s/m |
/// | place_speed      | 0.8              | [0, 10]             | m/s   |
/// | place_filter     | 0.01             | [0, 1]              | s     |
/// | thigh_length     | 0.2 (Table I)    | [1e-3, 10]          | m     |
/// | q_limit          | 2 pi             | [1e-3, 1000]        | rad   |
/// | dt_max           | 0.02             | [CPG_DT_MIN, CPG_DT_MAX] | s |
/// | learn_every      | 4                | 1, 2 or 4           | ticks |
/// Outside: CPG_ERR_ARG (non-finite: CPG_ERR_NUMERIC), in both builds; every
/// bound is a value Q16.16 holds, so the builds accept the same defs (the
/// rounding of a value to Q16.16 can decide within 1/2 LSB, 7.6e-6, of a bound).
///
/// Contract: every CPG_OK tick returns finite torques within +-tau_max of
/// their joint; a violation found by the last guard of the tick is a safe
/// stop (CPG_ERR_NUMERIC, CPG_MODE_FAULT, zero torques). Every failing call
/// leaves the controller and its storage byte for byte unchanged (init
/// validates everything, the regressors as views of the def, before it writes).
///
/// Time base: cpg_controller_tick_us takes the tick period in integer
/// microseconds, exact in both builds (the Q16.16 dt of 1 ms is 66 LSB =
/// 1.0071 ms; through cpg_tstep the fixed build keeps it to 2^-28 s);
/// cpg_controller_tick_ts takes that step converted once.
///
/// Fixed-point behavior: as the composed modules.
#ifndef CPG_CONTROLLER_H
#define CPG_CONTROLLER_H

#include "cpg/dmp.h"
#include "cpg/gait.h"
#include "cpg/lwr.h"
#include "cpg/pd.h"

/// Joint type: which learned pattern a joint uses.
typedef enum cpg_joint_type
{
    CPG_TYPE_HIP = 0,
    CPG_TYPE_KNEE = 1,
    CPG_TYPE_COUNT = 2
} cpg_joint_type;

/// Controller mode.
typedef enum cpg_mode
{
    CPG_MODE_STARTUP = 0, ///< Gait initiation (first step).
    CPG_MODE_WALK = 1,    ///< CPG running.
    CPG_MODE_FAULT = 2    ///< Numeric fault: torques are zero until cpg_controller_reset.
} cpg_mode;

/// Longest accepted start-up duration and timeout [s]; shortest non-zero start-up [s].
#define CPG_CONTROLLER_TIME_MAX CPG_S(60.0)
/// Largest accepted level_shank_ratio [-].
#define CPG_CONTROLLER_SHANK_RATIO_MAX CPG_S(10.0)
#define CPG_CONTROLLER_STARTUP_MIN CPG_S(1e-3)

/// Caller storage in cpg_scalar elements: one regressor per joint type, the
/// knee's sharing the hip's centre tables.
#define CPG_CONTROLLER_STORAGE_LEN(n_basis, learn)                                                 \
    (CPG_LWR_STORAGE_LEN(n_basis, learn) + CPG_LWR_SHARED_STORAGE_LEN(n_basis, learn))
/// Caller storage with weights_in_place: only the centre tables cos c_k, sin c_k.
#define CPG_CONTROLLER_STORAGE_LEN_IN_PLACE(n_basis) ((size_t)(n_basis)*2u)

/// Sensor readings of one tick.
typedef struct cpg_sensors
{
    cpg_scalar q[CPG_JOINT_COUNT];  ///< Joint angles, robot convention (cpg_joint order) [rad].
    cpg_scalar qd[CPG_JOINT_COUNT]; ///< Joint velocities [rad/s].
    bool contact[CPG_LEG_COUNT];    ///< Raw foot-contact booleans (cpg_leg order).
} cpg_sensors;

/// Commands and diagnostics of one tick.
typedef struct cpg_output
{
    cpg_scalar torque[CPG_JOINT_COUNT]; ///< Torque commands [N m].
    cpg_scalar q_des[CPG_JOINT_COUNT];  ///< Desired angles [rad].
    cpg_scalar qd_des[CPG_JOINT_COUNT]; ///< Desired velocities [rad/s].
    cpg_scalar phi[CPG_JOINT_COUNT];    ///< Oscillator phases [rad].
    cpg_scalar omega_hat;               ///< Frequency estimate [rad/s].
    int heel_strike;                    ///< Leg that struck this tick, or CPG_LEG_NONE.
    cpg_scalar t_step;                  ///< Duration of the step that just ended [s].
    cpg_scalar phi_before;              ///< Striking leg's phase before the reset [rad].
    uint32_t steps;                     ///< Heel strikes since the CPG started [-].
    int mode;                           ///< cpg_mode.
} cpg_output;

/// Parameters. Start from cpg_controller_default_def().
typedef struct cpg_controller_def
{
    cpg_lwr_def lwr;                           ///< Kernels (same for hip and knee).
    const cpg_scalar *weights[CPG_TYPE_COUNT]; ///< Learned weights (2 n_basis each) [rad]; copied
                                               ///< at init; NULL = zero.
    cpg_dmp_def dmp[CPG_TYPE_COUNT]; ///< Transformation systems; y_m is the run-time offset.
    cpg_scalar sign[CPG_TYPE_COUNT]; ///< Robot sign per joint type, +1 or -1 [-].
    cpg_gait_def gait;               ///< Network, heel strikes, frequency update.
    cpg_pd_def pd[CPG_TYPE_COUNT];   ///< PD gains per joint type.
    cpg_scalar startup_duration;     ///< Length of the first-step move, >= 0 [s].
    cpg_scalar startup_knee_lift;    ///< Extra flexion of the leading knee mid-move [rad].
    cpg_scalar startup_timeout;      ///< Wait for touchdown after the move, >= 0 [s].
    int startup_leg;                 ///< Leading leg (cpg_leg).
    cpg_scalar phase_coupling; ///< k_c of the phase coupling, >= 0, k_c dt_max <= 1, 0 = off [1/s].
    cpg_scalar phase_error_max; ///< Clamp of the robot-phase error, in (0, pi] [rad].
    cpg_scalar level_gain; ///< Hip level calibration gain per heel strike, [0, 1], 0 = off [-].
    cpg_scalar level_shank_ratio; ///< Shank length over thigh length, (0, 10] [-].
    cpg_scalar level_offset_max;  ///< Clamp of the hip offset estimate, [0, 0.5] [rad].
    cpg_scalar retract_angle;     ///< Swing-leg retraction, [0, 0.5], 0 = off [rad].
    cpg_scalar retract_phase;     ///< Hip phase it starts at, [0, 2 pi] [rad].
    cpg_scalar place_gain;        ///< Foot placement gain, [0, 2], 0 = off [rad s/m].
    cpg_scalar place_speed;       ///< Hip speed above which it acts, [0, 10] [m/s].
    cpg_scalar place_filter;      ///< Time constant of the speed's low-pass, [0, 1], 0 = none [s].
    cpg_scalar thigh_length;      ///< Thigh length (shank: level_shank_ratio x it) [m].
    cpg_scalar q_limit;           ///< Sensor angles beyond +-q_limit are rejected, > 0 [rad].
    cpg_scalar dt_max;            ///< Largest accepted dt, > 0 [s].
    int learn_every; ///< On-line learning: ticks between two updates of one joint, 1, 2 or 4 [-].
    bool weights_in_place;    ///< Read both weights arrays in place instead of copying them
                              ///< into storage (a model in flash: they must outlive the
                              ///< controller and not change); needs both non-NULL and learning
                              ///< off; storage CPG_CONTROLLER_STORAGE_LEN_IN_PLACE. Default false.
    uint32_t internal_cookie; ///< Set by cpg_controller_default_def(); do not touch.
} cpg_controller_def;

/// The part of the def the controller keeps after init (the gait, lwr and pd
/// defs live on in the modules, the DMP defs of the joint types in dmp[0] (hip)
/// and dmp[1] (knee) but for z0, the weights in storage). Only what the tick,
/// reset and cpg_controller_set_weights read; flags and small ranges narrowed.
/// Internal.
typedef struct cpg_controller_kept
{
    cpg_scalar z0[CPG_TYPE_COUNT]; ///< The def's DMP z0 per type (cycle pre-run start) [rad].
    cpg_scalar startup_duration;   ///< [s]
    cpg_scalar startup_knee_lift;  ///< [rad]
    cpg_scalar startup_timeout;    ///< [s]
    cpg_scalar phase_coupling;     ///< [1/s]
    cpg_scalar phase_error_max;    ///< [rad]
    cpg_scalar level_gain;         ///< [-]
    cpg_scalar level_shank_ratio;  ///< [-]
    cpg_scalar level_offset_max;   ///< [rad]
    cpg_scalar retract_q;          ///< -sign_hip retract_angle (robot convention) [rad].
    cpg_scalar retract_phase;      ///< [rad]
    cpg_scalar place_hip;          ///< place_gain x speed per stance hip rate, signed [rad s].
    cpg_scalar place_knee;         ///< ... per stance knee rate, signed [rad s].
    cpg_scalar place_v0;           ///< place_gain place_speed [rad].
    cpg_scalar place_rate;         ///< 1 / place_filter, 0 = no filter [1/s].
    cpg_scalar q_limit;            ///< [rad]
    cpg_scalar dt_max;             ///< [s]
    bool neg[CPG_TYPE_COUNT];      ///< Robot sign per joint type is -1 (else +1).
    uint8_t startup_leg;           ///< cpg_leg.
    bool learn;                    ///< On-line learning.
    uint8_t learn_every;           ///< Ticks between two updates of one joint [-].
    bool weights_in_place;         ///< The regressors read the def's weights in place.
} cpg_controller_kept;

/// The controller. Read the documented fields only.
typedef struct cpg_controller
{
    cpg_controller_kept def;               ///< What init keeps of the def (first: short offsets).
    cpg_lwr lwr[CPG_TYPE_COUNT];           ///< Regressors (hip, knee).
    cpg_dmp dmp[CPG_JOINT_COUNT];          ///< One DMP per joint.
    cpg_scalar teach_z[CPG_JOINT_COUNT];   ///< Teaching state z per joint (learn mode) [rad].
    cpg_gait gait;                         ///< The network.
    cpg_pd pd[CPG_JOINT_COUNT];            ///< One tracker per joint.
    cpg_scalar cycle_y[CPG_TYPE_COUNT][2]; ///< Limit-cycle y at phase 0 and pi [rad].
    cpg_scalar cycle_z[CPG_TYPE_COUNT][2]; ///< Limit-cycle z at phase 0 and pi [rad].
    cpg_scalar q_start[CPG_JOINT_COUNT];   ///< Posture at the first tick [rad].
    cpg_scalar time;                       ///< Time since init or reset [s].
    cpg_scalar hip_offset; ///< Hip calibration estimate, subtracted from both hip readings [rad].
    cpg_scalar place_v;    ///< Foot placement: place_gain times the filtered speed [rad].
    cpg_scalar place_a;    ///< Foot placement: its filter step at place_dt [-].
    cpg_scalar place_dt;   ///< The tick step place_a was made for, 0 = none yet [s].
#if defined(CPG_FIXED_POINT)
    uint32_t time_sub; ///< time below one LSB [2^-28 s].
#endif
    int mode;           ///< cpg_mode.
    uint8_t learn_slot; ///< Ticks since init or reset, modulo learn_every [-].
    bool started;       ///< First tick seen.
    bool lead_lifted;   ///< Start-up: leading foot has left the ground.
} cpg_controller;

/// Storage length in cpg_scalar elements (0 if n_basis is out of range).
CPG_API size_t cpg_controller_storage_len(int n_basis, bool learn);
/// Defaults per the table above (Table II of the paper; weights NULL).
CPG_API cpg_controller_def cpg_controller_default_def(void);
/// Initialise: validates the def, places every DMP on its limit cycle (a
/// bounded pre-run of 3 periods at 1000 steps each, on a regressor view that
/// reads the def's weights in place and computes the kernel centres on the
/// fly: no scratch, well under 1 KB of stack), and only then writes ctl,
/// carves storage and copies the weights (or, with weights_in_place, keeps
/// the def's weight pointers: the same torques bit for bit, 2 N fewer
/// storage elements per joint type).
/// The tick evaluates the kernels once per leg for both regressors (as
/// cpg_lwr_predict_pair, no activation buffer); the kernel window 2 n_half + 1
/// must not exceed CPG_LWR_MAX_WINDOW (41; the default h = 2.5 N gives at most
/// 13 for any N, h = 5.6 N at most 9), which bounds the tick's time.
/// @return CPG_OK, CPG_ERR_ARG (also a window wider than CPG_LWR_MAX_WINDOW,
///         weights_in_place with a NULL weights pointer or with learning on),
///         CPG_ERR_STORAGE, CPG_ERR_NUMERIC; on error ctl and storage are unchanged.
CPG_API cpg_status cpg_controller_init(cpg_controller *ctl, const cpg_controller_def *def,
                                       cpg_scalar *storage, size_t storage_len);
/// Write the learned part of a model into a def: the kernels (lwr.n_basis,
/// lwr.kernel, lwr.h), the DMP gains alpha_z, beta_z of both joint types and
/// the weight pointers weights[CPG_TYPE_HIP], weights[CPG_TYPE_KNEE]. The one
/// model-to-def step shared by the bindings, the simulator and generated
/// model headers. The weight arrays stay owned by the caller and must outlive
/// the cpg_controller_init call (init copies them). Everything else in the
/// def (y_m, r0, sign, gains, ...) is left as it is.
/// @param[in,out] def a def from cpg_controller_default_def()
/// @param[in] n_basis kernels per joint type, 2..CPG_LWR_MAX_BASIS [-]
/// @param[in] kernel kernel shape @param[in] h kernel width, > 0 [-] or [1/rad^2]
/// @param[in] alpha_z, beta_z DMP gains, > 0 [-]
/// @param[in] w_hip, w_knee weights (2 n_basis each) [rad]
/// @return CPG_OK; CPG_ERR_ARG (NULL, bad cookie, n_basis, kernel, h, alpha_z or beta_z
///         out of range), CPG_ERR_NUMERIC (a non-finite value); on error def is unchanged.
CPG_API cpg_status cpg_controller_def_set_model(cpg_controller_def *def, int n_basis,
                                                cpg_kernel kernel, cpg_scalar h, cpg_scalar alpha_z,
                                                cpg_scalar beta_z, const cpg_scalar *w_hip,
                                                const cpg_scalar *w_knee);
/// Restore a controller from an image: a controller just after
/// cpg_controller_init with weights_in_place (no learning), kept in memory that
/// outlives ctl and does not change, with the weights and centre tables it
/// points to (a generated header in flash: firmware_stub/tools/gen_image.c
/// runs init on the host and prints the result as a const initializer). The
/// MCU then links neither init nor its validation (3.7 KB of flash on a
/// Cortex-M4F); the values were validated by the init that made them, in the
/// same build (float or Q16.16) of the same version. The image's shape is
/// checked: weights read in place, learning off, one n_basis with its centre
/// spacing 2 pi / N, shared centre tables (cos then sin), a kernel window
/// within (N - 1) / 2 and CPG_LWR_MAX_WINDOW, a valid leading leg, not in fault
/// mode, a retraction within 0.5 rad and a placement filter step in [0, 1] (every index
/// the tick takes from the image, and the values it uses without a saturation test; its other
/// values are the tick's to guard: a non-finite state is a safe stop). ctl gets a copy whose DMPs
/// use ctl's own regressors (the image's DMP pointers are not read). A running controller of that
/// shape is an image too (a checkpoint).
/// @return CPG_OK, CPG_ERR_ARG (NULL, or not an image of that shape); on error
///         ctl is unchanged.
CPG_API cpg_status cpg_controller_restore(cpg_controller *ctl, const cpg_controller *image);
/// Back to the post-init state (learned weights are kept).
CPG_API void cpg_controller_reset(cpg_controller *ctl);
/// The 1 kHz tick.
/// @param[in] sensors readings: |q| <= q_limit [rad], |qd| <= CPG_VALUE_MAX [rad/s]
/// @param[in] dt step, in [CPG_DT_MIN, dt_max] [s] @param[out] out commands
/// @return CPG_OK; CPG_ERR_ARG (NULL, dt or a sensor out of range) or CPG_ERR_NUMERIC
///         (non-finite sensor) with the state unchanged; CPG_ERR_STATE in fault mode;
///         CPG_ERR_NUMERIC with mode set to CPG_MODE_FAULT if the internal state
///         diverged or a torque broke the contract. On every error out is all zero
///         (torques included) but mode, and heel_strike is CPG_LEG_NONE.
CPG_API cpg_status cpg_controller_tick(cpg_controller *ctl, const cpg_sensors *sensors,
                                       cpg_scalar dt, cpg_output *out);
/// cpg_controller_tick with the step in integer microseconds, exact in both
/// builds (the time base to use in the fixed build).
/// @param[in] dt_us step [us], in [10, dt_max]
CPG_API cpg_status cpg_controller_tick_us(cpg_controller *ctl, const cpg_sensors *sensors,
                                          uint32_t dt_us, cpg_output *out);
/// cpg_controller_tick with a step made once by cpg_tstep_from_us (or
/// cpg_tstep_from_s): the exact time base of cpg_controller_tick_us without
/// its conversion in every call (firmware at a fixed rate).
/// @param[in] ts step from cpg_tstep_from_us/_s, in [CPG_DT_MIN, dt_max]; a step
///            whose fields disagree (not made by those) is CPG_ERR_ARG
CPG_API cpg_status cpg_controller_tick_ts(cpg_controller *ctl, const cpg_sensors *sensors,
                                          cpg_tstep ts, cpg_output *out);
/// Replace the learned weights of one joint type (2 n_basis values, each
/// within +-CPG_LWR_WEIGHT_MAX) [rad]; on error nothing changes.
/// @return CPG_OK, CPG_ERR_ARG, CPG_ERR_STORAGE, CPG_ERR_NUMERIC, CPG_ERR_STATE
///         (the controller reads its weights in place, weights_in_place).
CPG_API cpg_status cpg_controller_set_weights(cpg_controller *ctl, int type, const cpg_scalar *w,
                                              size_t n);
/// Run n ticks over arrays of sensors (n) writing outputs (n): a batch entry
/// point for bindings and replays. Stops at the first error and returns it.
CPG_API cpg_status cpg_controller_run(cpg_controller *ctl, const cpg_sensors *sensors,
                                      cpg_scalar dt, size_t n, cpg_output *out);
/// cpg_controller_run with the step in integer microseconds [us].
CPG_API cpg_status cpg_controller_run_us(cpg_controller *ctl, const cpg_sensors *sensors,
                                         uint32_t dt_us, size_t n, cpg_output *out);

#endif /* CPG_CONTROLLER_H */
