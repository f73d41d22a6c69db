// The closed loop: the Box2D biped and the libcpg controller tick at 1 kHz,
// with the log, the heel-strike events and the run statistics.
#pragma once

#include "biped.hpp"
#include "cpg_sim.h"
#include "learn.hpp"

#include <array>
#include <string>
#include <vector>

namespace cpgsim
{

/// Log columns, one row per tick (state at the start of the tick, commands of the tick).
extern const char *const kLogColumns[];
extern const size_t kLogCols;
/// Pendulum estimate of the walking frequency, eq (21) with the ratio corrected (PAPER.md
/// erratum 7: sqrt(l_human / l_robot)) [rad/s].
constexpr double kPendulumOmega = 7.874;

/// One heel strike as the controller reported it.
struct StepEvent
{
    double t;          ///< [s]
    int leg;           ///< cpg_leg
    double t_step;     ///< duration of the step that ended (0 for the first) [s]
    double omega_hat;  ///< after the update [rad/s]
    double phi_before; ///< striking leg's phase before the reset [rad]
    double length;     ///< striking foot x minus the other foot x [m]
    double slip;  ///< sliding of the previous stance foot over the step, summed over in-contact
                  ///< ticks [m]
    double shift; ///< largest displacement of its contact point from the touchdown point,
                  ///< including re-landings after a bounce [m]
    double knee_late_swing; ///< mean |knee torque| of the striking leg over the last 30 % of the
                            ///< step [N m]
};

class Walker
{
  public:
    explicit Walker(const cpg_sim_config &cfg); ///< throws std::runtime_error / invalid_argument
    /// Advance n ticks; returns CPG_SIM_OK, CPG_SIM_FELL or CPG_SIM_ERR_CPG.
    int step(long n);
    void state(cpg_sim_state *s) const;
    const std::vector<double> &log() const
    {
        return log_;
    }
    const std::vector<StepEvent> &events() const
    {
        return events_;
    }
    std::string summary_json() const;
    void write_log(const std::string &path) const; ///< throws on I/O failure
    const Model &model() const
    {
        return model_;
    }
    double wall_time_s() const
    {
        return wall_s_;
    }
    double dt() const
    {
        return cfg_.dt;
    } ///< [s]
    /// The controller's desired joint angles over one cycle of its limit cycle
    /// (n samples, left leg phase 2 pi i / n, right leg pi ahead), no contacts (4 n values).
    std::vector<double> pattern(size_t n) const;

  private:
    void check_fall();

    cpg_sim_config cfg_;
    std::string demo_, model_file_;
    Model model_;
    BipedParams bp_;
    std::unique_ptr<Biped> biped_;
    std::vector<cpg_scalar> storage_;
    std::array<std::vector<cpg_scalar>, 2> weights_;
    cpg_controller ctl_{};
    cpg_controller_def def_{}; ///< as given to init (weights point into weights_)
    long tick_ = 0;
    bool fell_ = false;
    double fall_time_ = -1.0;
    std::string fall_reason_;
    int cpg_error_ = 0;
    double x0_ = 0.0;
    std::array<double, 4> tau_{};
    std::array<double, 4> peak_{};
    std::array<long, 4> sat_ticks_{};
    double energy_ = 0.0;
    double omega_hat_ = 0.0;
    int steps_ = 0;
    int mode_ = 0;
    std::vector<double> log_;
    std::vector<StepEvent> events_;
    // slip tracking of the current stance foot (rolling-corrected contact point)
    int stance_ = -1;
    double slip_ref_ = 0.0, shift_max_ = 0.0, slip_sum_ = 0.0, xc_prev_ = 0.0;
    bool slip_ref_set_ = false, contact_prev_ = false;
    // recent |knee torque| per leg for the late-swing measure (ring buffer of ticks)
    static constexpr int kRing = 4096;
    std::array<std::vector<float>, 2> knee_ring_;
    // speed over the last 10 s: hip x history sampled each 0.1 s
    std::vector<double> x_hist_;
    double wall_s_ = 0.0;
    double cpu_s_ = 0.0;
};

} // namespace cpgsim
