// SPDX-License-Identifier: Apache-2.0
/// @file cpg_sim.h
/// C API of the Box2D biped simulator (sim_box2d): the 5-link planar robot of
/// Nakanishi et al. 2004 walking on the libcpg controller tick at 1 kHz.
/// Used by the sim_box2d binary and wrapped by the Python module cpg.sim.
///
/// Usage: cfg = cpg_sim_default_config(); edit fields; cpg_sim_create(&cfg,
/// &sim, err, sizeof err); cpg_sim_run(sim, seconds); read the state, the log
/// (one row per tick, columns named by cpg_sim_log_column) and the summary
/// (JSON); cpg_sim_destroy(sim). All quantities are SI.
///
/// Outside controllers (the plant API): the sim is the plant, libcpg's controller one client.
/// cpg_sim_step(sim, n) is, tick by tick, exactly cpg_sim_control (libcpg reads the sensors
/// and returns its torques) followed by cpg_sim_step_torques with those torques. Another
/// controller calls cpg_sim_step_torques alone (the CPG does not run: its log columns are
/// NaN), or cpg_sim_step_residual (the CPG runs and the given torques add to its own).
/// cpg_sim_get_full_state / cpg_sim_set_full_state read and place every link;
/// cpg_sim_apply_impulse / cpg_sim_apply_force push any link at any point. Every call
/// checks its input first and on an error returns CPG_SIM_ERR_ARG with nothing changed.
#ifndef CPG_SIM_H
#define CPG_SIM_H

#ifndef CPG_SIM_CDEF
#include <stddef.h>
#endif

#ifdef __cplusplus
extern "C"
{
#endif

    /// Actuation of the joints.
    typedef enum cpg_sim_actuation
    {
        CPG_SIM_ACT_MOTOR =
            0, ///< Revolute-joint motors: max torque |tau|, speed target sign(tau) * large.
        CPG_SIM_ACT_TORQUE = 1 ///< Equal and opposite body torques (ApplyTorque).
    } cpg_sim_actuation;

    /// Foot-ground contact model.
    typedef enum cpg_sim_contact
    {
        CPG_SIM_CONTACT_RIGID = 0,  ///< Box2D's rigid contact (the default).
        CPG_SIM_CONTACT_PENALTY = 1 ///< Feet do not collide in Box2D; a spring-damper normal force
                                    ///< and a capped viscous friction act on each foot instead.
    } cpg_sim_contact;

    /// Status of create/step/run.
    typedef enum cpg_sim_status
    {
        CPG_SIM_OK = 0,       ///< Running, no fall.
        CPG_SIM_FELL = 1,     ///< The robot fell; the sim stops advancing.
        CPG_SIM_ERR_ARG = -1, ///< Bad argument or configuration.
        CPG_SIM_ERR_IO = -2,  ///< Model file unreadable or malformed, or a log not writable.
        CPG_SIM_ERR_CPG = -3  ///< The libcpg controller returned an error.
    } cpg_sim_status;

    /// Configuration. Start from cpg_sim_default_config(). Strings are copied at create.
    typedef struct cpg_sim_config
    {
        const char *model_file; ///< .cpgmodel file (docs/model_format.md, format 1 or 2);
                                ///< NULL: cpg_sim_default_model_path().
        double omega0;          ///< Initial frequency estimate [rad/s].
        double K;               ///< Frequency-update gain, eq (19) [-].
        int adapt;              ///< 1: eq (19) at heel strikes; 0: fixed omega [-].
        double r0;              ///< Relative amplitude [-].
        double hip_range;       ///< > 0: the learned pattern is scaled so that its hip
                                ///< peak-to-peak range at r0 = 1 is this (the robot's stride,
                                ///< whatever the demonstrator's); 0: as learned [rad].
        double y_m_hip;         ///< Run-time hip offset [rad].
        int y_m_hip_symmetric;  ///< 1: choose y_m_hip so the legs are symmetric at heel strike
                                ///< (overrides y_m_hip).
        double y_m_knee;        ///< Run-time knee offset [rad].
        double kp_hip;          ///< [N m/rad]
        double kp_knee;         ///< [N m/rad]
        double kd;              ///< Both joint types [N m s/rad].
        double phase_coupling;  ///< k_c of the controller's phase coupling, 0 = off [1/s].
        double phase_error_max; ///< Clamp of the coupling's robot-phase error, (0, pi] [rad].
        double level_gain; ///< Hip level calibration gain per heel strike, [0, 1], 0 = off [-].
        double level_offset_max; ///< Clamp of the hip level calibration's estimate, [0, 0.5] [rad].
        double retract_angle;    ///< Swing-leg retraction, [0, 0.5], 0 = off [rad].
        double retract_phase;    ///< Hip phase it starts at, [0, 2 pi] [rad].
        double place_gain;       ///< Foot placement gain, [0, 2], 0 = off [rad s/m].
        double place_speed;      ///< Hip speed above which it acts, [0, 10] [m/s].
        double place_filter;     ///< Time constant of its low-pass, [0, 1], 0 = none [s].
        double tau_max;          ///< Torque limit per joint [N m].
        int torso_locked;        ///< 1: boom holds torso pitch; 0: free pitch.
        int actuation;           ///< cpg_sim_actuation.
        double refractory_s; ///< Heel strikes closer than this to the previous one are ignored [s].
        double startup_duration;  ///< Controller start-up move [s] (0: CPG from t = 0).
        double startup_knee_lift; ///< [rad]
        double startup_timeout;   ///< [s]
        double init_hip;          ///< Standing posture, both legs, robot q [rad].
        double init_knee;         ///< [rad]
        unsigned seed;     ///< 0: exact posture; else the true posture is perturbed by +-init_noise
                           ///< (the joint readings at t = 0 are the perturbed angles).
        double init_noise; ///< [rad]
        double torso_mass; ///< Table I: 1.0 (the text's "about 3 kg" suggests ~2) [kg].
        double torso_inertia;    ///< Torso inertia about its centre, the hip; Table I: 4.33e-4
                                 ///< [kg m^2].
        double boom_stiffness;   ///< Free torso: the boom's pitch spring (0: none) [N m/rad].
        double boom_damping;     ///< Free torso: the boom's pitch damper (0: none) [N m s/rad].
        double thigh_com;        ///< Thigh COM distance from the hip (not in Table I) [m].
        double foot_radius;      ///< [m]
        double friction;         ///< [-]
        double scale;            ///< Box2D world units per metre [-].
        int velocity_iterations; ///< [-]
        int position_iterations; ///< [-]
        double dt;               ///< [s]
        double fall_hip_height;  ///< Fall if the hip goes below this [m].
        int log;                 ///< 1: keep the per-tick log in memory (cpg_sim_log_copy).
        const char *log_path;    ///< Stream the per-tick log to this CSV file as it runs
                                 ///< (docs/sim_outputs.md), or NULL; opened at create.
        int contact;             ///< cpg_sim_contact.
        int substeps;      ///< Box2D steps of dt / substeps per controller tick; 0: 1 for rigid,
                           ///< 8 for penalty [-].
        double contact_k;  ///< Penalty ground stiffness [N/m].
        double contact_c;  ///< Penalty normal damping [N s/m].
        double contact_ct; ///< Penalty tangential viscous coefficient [N s/m].

        // Sensors (calibration, noise, contact faults): what the controller reads. All 0:
        // the true values. docs/sim_outputs.md, "Disturbances and variations".
        double encoder_offset[4]; ///< Added to the angle readings L hip, L knee, R hip, R knee
                                  ///< (calibration error) [rad].
        double angle_noise;       ///< Standard deviation of each angle reading [rad].
        double velocity_noise;    ///< Standard deviation of each speed reading [rad/s].
        double contact_miss;      ///< Probability that a contact (a rising edge of the raw
                                  ///< switch) is not seen until the foot lifts [-].
        double contact_chatter;   ///< Rate of false 1-tick contacts of a foot in the air [1/s].
        double contact_stuck;     ///< Probability that a switch change is held back... [-]
        double contact_stuck_s;   ///< ...for this long (the switch is stuck) [s].
        unsigned sensor_seed;     ///< Seed of the noise and the contact faults [-].
        // Disturbances.
        double push_impulse;   ///< Horizontal impulse on the torso, + forward; 0 none [N s].
        double push_time;      ///< Time of the push (with push_phase >= 0: the earliest) [s].
        double push_phase;     ///< >= 0: push when push_leg's CPG phase first crosses this after
                               ///< push_time; < 0: at push_time [rad].
        int push_leg;          ///< cpg_leg of push_phase (0 left, 1 right).
        double terrain_at;     ///< The ground is flat up to this x (start foot at 0) [m].
        double slope;          ///< Ground angle beyond terrain_at, + uphill [deg].
        double step_height;    ///< A step at terrain_at, + up [m].
        double rough_height;   ///< Rough ground beyond terrain_at: heights uniform in +-this [m]...
        double rough_segment;  ///< ...at vertices this far apart, linear between [m].
        unsigned terrain_seed; ///< Seed of the rough ground [-].
        // Robot variations (1: Table I).
        double leg_scale;  ///< Thigh and shank lengths and COM distances x s, masses x s,
                           ///< inertias x s^3 (same cross-section); fall height x s [-].
        double mass_scale; ///< Every mass and inertia (torso_mass included) x this [-].
    } cpg_sim_config;

    /// Instantaneous state.
    typedef struct cpg_sim_state
    {
        double t;         ///< [s]
        double q[4];      ///< Joint angles L hip, L knee, R hip, R knee (robot convention) [rad].
        double qd[4];     ///< [rad/s]
        double torque[4]; ///< Last applied torques [N m].
        double hip_x;     ///< [m]
        double hip_y;     ///< [m]
        double omega_hat; ///< [rad/s]
        int contact[2];   ///< Raw foot contacts L, R.
        int steps;        ///< Heel strikes [-].
        int mode;         ///< Controller mode (cpg_mode).
        int fell;         ///< 1 if fallen.
    } cpg_sim_state;

    /// The links, in this order in cpg_sim_full_state.body.
    typedef enum cpg_sim_body
    {
        CPG_SIM_BODY_TORSO = 0,
        CPG_SIM_BODY_L_THIGH = 1,
        CPG_SIM_BODY_L_SHANK = 2,
        CPG_SIM_BODY_R_THIGH = 3,
        CPG_SIM_BODY_R_SHANK = 4,
        CPG_SIM_BODY_COUNT = 5
    } cpg_sim_body;

    /// One link's rigid-body state. The body frame's origin is the link's proximal joint
    /// (torso: the hip; thigh: the hip; shank: the knee), its y axis points from the distal
    /// end to the origin (a link at angle 0 hangs straight down). These are Box2D's own
    /// variables, so a state read and set back is the same bit for bit.
    typedef struct cpg_sim_body_state
    {
        double x;     ///< Body origin, forward [m].
        double y;     ///< Body origin, up [m].
        double angle; ///< Body angle, + swings the lower end forward [rad].
        double vx;    ///< Centre-of-mass velocity, forward [m/s].
        double vy;    ///< Centre-of-mass velocity, up [m/s].
        double omega; ///< Angular velocity [rad/s].
    } cpg_sim_body_state;

    /// The full state: what cpg_sim_set_full_state places (t and body) and what follows
    /// from it (joints, contacts, heights), plus the CPG's phase and frequency.
    typedef struct cpg_sim_full_state
    {
        double t;                                    ///< [s]
        cpg_sim_body_state body[CPG_SIM_BODY_COUNT]; ///< (5) cpg_sim_body order.
        double q[4];       ///< Joint angles L hip, L knee, R hip, R knee (robot q) [rad].
        double qd[4];      ///< Joint rates [rad/s].
        int contact[2];    ///< Raw foot contacts L, R (true values, no sensor faults) [-].
        double torque[4];  ///< Torques of the last tick, after the limit [N m].
        double hip_height; ///< Hip above the ground under it [m].
        double foot[4];    ///< Foot centres L x, L y, R x, R y [m].
        double phi[2];     ///< CPG phase of the L and R hip oscillators, last tick [rad].
        double omega_hat;  ///< CPG frequency estimate [rad/s].
        double energy;     ///< Actuator energy so far, sum of |tau qd| dt (summary energy_J) [J].
        int cpg_ticks;     ///< Ticks the CPG (libcpg controller) has run [-].
        int fell;          ///< 1 if fallen (the sim stops advancing).
    } cpg_sim_full_state;

    typedef struct cpg_sim cpg_sim;

    /// The walking defaults: the paper's config with the set chosen by
    /// scripts/param_search.py (y_m hip centring the heel-strike posture, Kp knee 8, Kd 0.2,
    /// phase coupling 8 1/s); `sim_box2d --help` lists every value.
    cpg_sim_config cpg_sim_default_config(void);
    /// The paper's Table II exactly: every controller setting libcpg's default def
    /// (cpg_controller_default_def), the robot Table I.
    cpg_sim_config cpg_sim_paper_config(void);
    /// The pendulum estimate of the walking frequency the summary compares with: eq (21)
    /// with the length ratio corrected (docs/paper.md erratum 7), of the Table I legs; the
    /// summary's is this / sqrt(leg_scale) [rad/s].
    double cpg_sim_pendulum_omega(void);
    /// The model used when cfg.model_file is NULL: the installed copy
    /// (<datadir>/cpg/models/subject01.cpgmodel) if it exists, else the source tree's
    /// data/models/subject01.cpgmodel (compiled in). Never NULL.
    const char *cpg_sim_default_model_path(void);
    /// Longest walk of one cpg_sim_run / cpg_sim_step call and of a whole sim [ticks].
    long cpg_sim_max_ticks(void);
    /// Build the robot and the controller from the model file; open cfg.log_path.
    /// @return CPG_SIM_OK or an error; err (may be NULL) receives the message.
    int cpg_sim_create(const cpg_sim_config *cfg, cpg_sim **out, char *err, size_t err_len);
    void cpg_sim_destroy(cpg_sim *sim);
    /// Back to the state cpg_sim_create left (the robot standing as built, the controller
    /// reset with cpg_controller_reset, time 0, log, events, summary and sensor noise streams
    /// started over), without reading the model or re-running the controller's limit-cycle
    /// pre-run: a reset sim walks as a new one, bit for bit. @return CPG_SIM_OK,
    /// CPG_SIM_ERR_ARG (NULL, or the log is streamed to cfg.log_path).
    int cpg_sim_reset(cpg_sim *sim);
    /// Advance n ticks. @return CPG_SIM_OK, CPG_SIM_FELL, CPG_SIM_ERR_CPG, or CPG_SIM_ERR_ARG
    /// (n < 0, or more than cpg_sim_max_ticks() in total).
    int cpg_sim_step(cpg_sim *sim, long n);
    /// Advance by a duration [s] (rounded to ticks; as cpg_sim_step).
    int cpg_sim_run(cpg_sim *sim, double seconds);
    void cpg_sim_get_state(const cpg_sim *sim, cpg_sim_state *out);

    /// Run libcpg's controller on this tick's sensor readings (offsets, noise and contact
    /// faults as configured) and return its torques, clamped to +-tau_max (4) [N m],
    /// without stepping the plant; the next cpg_sim_step_torques /
    /// cpg_sim_step_residual tick logs this controller output. Called again before the
    /// plant steps it returns the same torques (the controller ticks once per plant tick).
    /// @return CPG_SIM_OK, CPG_SIM_FELL (nothing done), CPG_SIM_ERR_CPG, CPG_SIM_ERR_ARG
    /// (NULL).
    int cpg_sim_control(cpg_sim *sim, double *tau, size_t n_tau);
    /// Step n ticks of the plant with the joint torques tau (n_tau == 4, L hip, L knee,
    /// R hip, R knee, robot convention, held for the n ticks) [N m], through the same
    /// actuation as the walk (cfg.actuation) and clamped to +-tau_max as libcpg's are.
    /// The CPG does not run (unless cpg_sim_control ran for the first tick).
    /// @return CPG_SIM_OK, CPG_SIM_FELL, CPG_SIM_ERR_ARG (NULL, n_tau != 4, a non-finite
    /// torque, n < 0 or beyond cpg_sim_max_ticks(); nothing done).
    int cpg_sim_step_torques(cpg_sim *sim, const double *tau, size_t n_tau, long n);
    /// Step n ticks with libcpg's torques plus the residual (4, held) [N m], the sum clamped
    /// to +-tau_max: each tick is cpg_sim_control, the sum, cpg_sim_step_torques. A zero
    /// residual walks exactly as cpg_sim_step.
    /// @return as cpg_sim_step_torques, and CPG_SIM_ERR_CPG.
    int cpg_sim_step_residual(cpg_sim *sim, const double *residual, size_t n_res, long n);
    /// Set the CPG's frequency estimate omega_hat [rad/s], relative amplitude r0 of every
    /// oscillator [-] and the pattern offsets y_m of the hips and knees (both legs) [rad]
    /// from now on (eq (19) keeps adapting omega_hat at heel strikes).
    /// @return CPG_SIM_OK, CPG_SIM_ERR_ARG (non-finite or refused by libcpg: omega_hat
    /// outside the oscillator's range, r0 < 0; nothing changed).
    int cpg_sim_modulate(cpg_sim *sim, double omega_hat, double r0, double y_m_hip,
                         double y_m_knee);
    /// The nominal r0 [-] and offsets y_m hip, knee [rad] the controller was built with
    /// (3 values: r0, y_m_hip, y_m_knee).
    int cpg_sim_pattern_params(const cpg_sim *sim, double *out, size_t n_out);
    /// Ground height at x (the slope, step or rough ground as built; 0 if flat or sim is
    /// NULL) [m].
    double cpg_sim_ground_height(const cpg_sim *sim, double x);
    /// The full state. @return CPG_SIM_OK or CPG_SIM_ERR_ARG (NULL).
    int cpg_sim_get_full_state(const cpg_sim *sim, cpg_sim_full_state *out);
    /// Place every link (st->body; the other fields are ignored) and re-run the fall test
    /// on the new posture (a fall is cleared if the new state is not fallen); time, the
    /// controller and the solver's warm-start caches are kept. Checked first: every value
    /// finite, speeds <= 100 m/s and 1000 rad/s, links joined (joint anchors within 2 mm),
    /// joint angles within the limits +-0.05 rad, with the torso locked its angle 0 and
    /// angular velocity 0, x within the ground's extent.
    /// @return CPG_SIM_OK, CPG_SIM_FELL (placed, and fallen), CPG_SIM_ERR_ARG (nothing
    /// changed; err, if not NULL, says which check failed).
    int cpg_sim_set_full_state(cpg_sim *sim, const cpg_sim_full_state *st, char *err,
                               size_t err_len);
    /// An impulse (j[0] forward, j[1] up) [N s] on a link (cpg_sim_body), at once: at its
    /// centre of mass (point NULL) or at point (x, y) of its body frame [m]. Recorded in the
    /// summary (external_impulses). The configured push (cfg.push_impulse) is this call on
    /// the torso's centre of mass.
    /// @return CPG_SIM_OK, CPG_SIM_ERR_ARG (NULL j, bad body, non-finite or |j| > 100 N s,
    /// point non-finite or beyond 1 m).
    int cpg_sim_apply_impulse(cpg_sim *sim, int body, const double *j, const double *point);
    /// A force (f[0] forward, f[1] up) [N] on a link during the next tick (every substep),
    /// at its centre of mass (point NULL) or at point (x, y) of its body frame [m]; several
    /// add. Counted in the summary (external_force_ticks).
    /// @return as cpg_sim_apply_impulse (|f| <= 1e4 N).
    int cpg_sim_apply_force(cpg_sim *sim, int body, const double *f, const double *point);
    /// Log: rows so far and the fixed number of columns.
    size_t cpg_sim_log_rows(const cpg_sim *sim);
    size_t cpg_sim_log_cols(void);
    /// Column name (NULL if out of range).
    const char *cpg_sim_log_column(size_t i);
    /// Copy rows [first, first + n) row-major into buf (n * cols doubles). @return rows copied.
    size_t cpg_sim_log_copy(const cpg_sim *sim, size_t first, size_t n, double *buf);
    /// Heel-strike events: count and (time [s], leg, step time [s], omega_hat after [rad/s]).
    size_t cpg_sim_events(const cpg_sim *sim, double *buf, size_t max_events);
    /// Summary JSON into buf; returns the length needed (without the NUL).
    size_t cpg_sim_summary_json(const cpg_sim *sim, char *buf, size_t len);
    /// Flush and close the streamed log (cfg.log_path); later ticks are not streamed.
    /// @return CPG_SIM_OK, or CPG_SIM_ERR_IO if any write failed.
    int cpg_sim_close_log(cpg_sim *sim);
    /// Write the in-memory log as CSV (docs/sim_outputs.md). @return CPG_SIM_OK or
    /// CPG_SIM_ERR_IO.
    int cpg_sim_write_log(const cpg_sim *sim, const char *path);
    /// The controller's desired angles (robot convention) over one cycle of its limit
    /// cycle: n rows of 4 (L hip, L knee, R hip, R knee), left phase 2 pi i / n (right
    /// leg at +pi), without contacts. @return rows written (0 on error).
    size_t cpg_sim_pattern(const cpg_sim *sim, size_t n, double *q_des);
    /// Model weights in use: n_basis, and 2 n_basis weights per joint type (human convention)
    /// [rad].
    int cpg_sim_model_n_basis(const cpg_sim *sim);
    /// Format version of the model file walked (1: no checksum; 2: crc32 verified) [-].
    int cpg_sim_model_format_version(const cpg_sim *sim);
    size_t cpg_sim_model_weights(const cpg_sim *sim, int type, double *buf, size_t len);

#ifdef __cplusplus
}
#endif

#endif /* CPG_SIM_H */
