// SPDX-License-Identifier: Apache-2.0
// The closed loop: the Box2D biped and the libcpg controller tick at 1 kHz, with the log,
// the heel-strike events and the walking metrics.
#pragma once

#include "biped.hpp"
#include "cpg_sim.h"
#include "log.hpp"
#include "metrics.hpp"
#include "model_file.hpp"
#include "sensors.hpp"
#include "terrain.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace cpgsim
{

/// Pendulum estimate of the walking frequency, eq (21) with the ratio corrected (docs/paper.md
/// erratum 7: sqrt(l_human / l_robot)) [rad/s], of the Table I legs; a pendulum's frequency
/// goes as 1 / sqrt(l), so legs scaled by s give kPendulumOmega / sqrt(s).
constexpr double kPendulumOmega = 7.874;
/// Most ticks one sim walks in total (1e6 s at 1 ms) [-].
constexpr long kMaxTicks = 1000000000L;

/// One heel strike as the controller reported it.
struct StepEvent
{
    double t;               ///< [s]
    int leg;                ///< cpg_leg
    double t_step;          ///< duration of the step that ended (0 for the first) [s]
    double omega_hat;       ///< after the update [rad/s]
    double phi_before;      ///< striking leg's phase before the reset [rad]
    double length;          ///< striking foot x minus the other foot x [m]
    double slip;            ///< SlipTracker::slip of the previous stance foot [m]
    double shift;           ///< SlipTracker::shift of the previous stance foot [m]
    double knee_late_swing; ///< LateSwing::mean of the striking leg [N m]
};

/// An impulse applied through cpg_sim_apply_impulse.
struct ExternalImpulse
{
    double t;      ///< [s]
    int body;      ///< cpg_sim_body
    double jx, jy; ///< [N s]
};

/// The plant (Biped, terrain, sensors, fall test, log and metrics) and libcpg's controller,
/// its built-in client: step() is control() then advance() each tick, and an outside
/// controller calls advance() through step_torques() / step_residual().
class Walker
{
  public:
    /// Throws std::invalid_argument (a bad setting) or ModelError / std::runtime_error.
    explicit Walker(const cpg_sim_config &cfg);
    /// Advance n ticks; returns CPG_SIM_OK, CPG_SIM_FELL, CPG_SIM_ERR_CPG or
    /// CPG_SIM_ERR_ARG (n < 0 or beyond kMaxTicks in total).
    int step(long n);
    /// Back to the state after construction (cpg_sim_reset); false if the log is streamed.
    bool reset();
    /// libcpg's torques for this tick, clamped (cpg_sim_control).
    int control(std::array<double, 4> *tau);
    /// n ticks of the plant at the torques tau (clamped), or at libcpg's plus tau when
    /// residual (cpg_sim_step_torques, cpg_sim_step_residual).
    int step_torques(const std::array<double, 4> &tau, long n, bool residual);
    int modulate(double omega_hat, double r0, double y_m_hip, double y_m_knee);
    std::array<double, 3> pattern_params() const; ///< r0, y_m hip, y_m knee as built
    void full_state(cpg_sim_full_state *s) const;
    /// "" and the state placed, or why it was refused (nothing changed).
    std::string set_state(const cpg_sim_full_state &s);
    double ground_height(double x) const ///< [m]
    {
        return terrain_->height(x);
    }
    bool fell() const
    {
        return fell_;
    }
    /// Checked by the C API (body, finite, magnitude).
    void apply_impulse(int body, double jx, double jy, const double *point);
    void apply_force(int body, double fx, double fy, const double *point);
    void state(cpg_sim_state *s) const;
    const std::vector<double> &log() const
    {
        return log_->rows();
    }
    bool close_log()
    {
        return log_->close();
    }
    void write_log(const std::string &path) const ///< throws on I/O failure
    {
        log_->write(path);
    }
    const std::vector<StepEvent> &events() const
    {
        return events_;
    }
    std::string summary_json() const;
    const Model &model() const
    {
        return model_;
    }
    double dt() const ///< [s]
    {
        return cfg_.dt;
    }
    /// The controller's desired joint angles over one cycle of its limit cycle
    /// (n samples, left leg phase 2 pi i / n, right leg pi ahead), no contacts (4 n values).
    std::vector<double> pattern(size_t n) const;

  private:
    void init_controller();
    int tick();
    int advance(const std::array<double, 4> &tau);
    void record(const std::array<double, 4> &tau, const cpg_output *out,
                const std::array<double, 4> &qd, const std::array<bool, 2> &contact);
    void heel_strike(const cpg_output &out);
    void log_row(const cpg_output *out, const std::array<double, 4> &q,
                 const std::array<double, 4> &qd, const std::array<bool, 2> &contact);
    void check_fall();
    void push(const cpg_output *out);
    std::string model_json() const;
    std::string disturbances_json() const;
    std::string robot_json() const;

    cpg_sim_config cfg_; ///< as given, y_m_hip and substeps resolved, no strings
    Model model_;
    BipedParams bp_;
    std::unique_ptr<Terrain> terrain_;
    std::unique_ptr<Biped> biped_;
    std::unique_ptr<Sensors> sensors_;
    double pendulum_omega_ = kPendulumOmega; ///< of the (scaled) legs [rad/s]
    double r0_ = 0.0;                        ///< r0 as built: cfg r0, scaled by hip_range [-]
    double learned_hip_range_ = NAN;  ///< the model's hip range at r0 1, if hip_range > 0 [rad]
    double fall_height_ = 0.0;        ///< fall_hip_height x leg_scale [m]
    std::array<double, 2> posture_{}; ///< standing (hip, knee) as built [rad]
    double push_t_ = -1.0;            ///< when the push was applied, < 0 not yet [s]
    double push_phi_ = 0.0;           ///< push_leg's CPG phase then [rad]
    double phi_prev_ = 0.0;           ///< push_leg's CPG phase of the previous tick
    double terrain_reached_t_ = -1.0; ///< first time a foot passed terrain_at, < 0 never [s]
    std::vector<cpg_scalar> storage_;
    std::array<std::vector<cpg_scalar>, 2> weights_;
    cpg_controller ctl_{};
    cpg_controller_def def_{}; ///< as given to init (weights point into weights_)
    std::unique_ptr<Log> log_; ///< opened last in the constructor, after every check
    long tick_ = 0;
    bool fell_ = false;
    double fall_time_ = -1.0;
    std::string fall_reason_;
    int cpg_error_ = 0;
    double x0_ = 0.0;
    std::array<double, 4> tau_{};
    TorqueStats torques_;
    SlipTracker slip_;
    LateSwing late_;
    int stance_ = -1; ///< leg whose slip is tracked (the last to strike)
    double omega_hat_ = 0.0;
    int steps_ = 0;
    int mode_ = 0;
    std::vector<StepEvent> events_;
    std::vector<double> x_hist_; ///< hip x every 0.1 s, the last 10 s (speed_m_s)
    double wall_s_ = 0.0;
    double cpu_s_ = 0.0;
    // the controller's output of this tick, until the plant steps (control, then advance)
    bool pending_ = false;
    cpg_output pending_out_{};
    std::array<double, 4> pending_tau_{};
    long cpg_ticks_ = 0;
    std::array<double, 2> phi_{}; ///< L, R hip oscillator phase of the last controller tick
    std::vector<ExternalImpulse> impulses_;
    bool streamed_ = false; ///< the log streams to a file (no reset)
    bool forced_ = false;   ///< a force is held for the next tick
    long force_ticks_ = 0;
};

} // namespace cpgsim
