// SPDX-License-Identifier: Apache-2.0
// The summary JSON of a walk (docs/sim_outputs.md, schema_version 3).
#include "config_table.hpp"
#include "json.hpp"
#include "walker.hpp"

#include <sstream>

namespace cpgsim
{

namespace
{
constexpr int kSchemaVersion = 3;
constexpr size_t kLast = 10;          // steps averaged by the *_mean and *_last10 figures
constexpr double kConvergence = 0.05; // steps_to_5pct_of_last band, relative

std::string joints_json(const double v[4])
{
    const char *jn[4] = {"l_hip", "l_knee", "r_hip", "r_knee"};
    std::string o = "{";
    for (int j = 0; j < 4; ++j)
        o += std::string(j ? ", " : "") + "\"" + jn[j] + "\": " + json_number(v[j]);
    return o + "}";
}

std::string five(double end, double mid, double centre)
{
    return "[" + json_number(end) + ", " + json_number(mid) + ", " + json_number(centre) + ", " +
           json_number(mid) + ", " + json_number(end) + "]";
}
} // namespace

std::string Walker::model_json() const
{
    const Model &m = model_;
    return "{\"file\": " + json_string(m.file) +
           ", \"format_version\": " + std::to_string(m.format_version) +
           ", \"source\": " + json_string(m.source) + ", \"learner\": " + json_string(m.learner) +
           ", \"period_s\": " + json_number(m.period_s) +
           ", \"omega_demo_rad_s\": " + json_number(m.omega_demo) + ", \"kernel\": " +
           json_string(m.kernel == CPG_KERNEL_VON_MISES ? "von_mises" : "gaussian") +
           ", \"n_basis\": " + std::to_string(m.n_basis) + ", \"h\": " + json_number(m.h) +
           ", \"alpha_z\": " + json_number(m.alpha_z) + ", \"beta_z\": " + json_number(m.beta_z) +
           ", \"y_m_demo_rad\": [" + json_number(m.y_m[0]) + ", " + json_number(m.y_m[1]) +
           "], \"hip_range_rad\": " + json_number(learned_hip_range_) +
           ", \"r0_built\": " + json_number(r0_) + "}";
}

// The robot's derived data (Table I and the ground), after the config table's fields.
std::string Walker::robot_json() const
{
    const double m_total = biped_->total_mass();
    return ", \"restitution\": " + json_number(bp_.restitution) +
           ", \"masses_kg\": " + five(bp_.m_shank, bp_.m_thigh, bp_.m_torso) +
           ", \"lengths_m\": " + five(bp_.l_shank, bp_.l_thigh, bp_.l_torso) +
           ", \"inertias_kg_m2\": " + five(bp_.I_shank, bp_.I_thigh, bp_.I_torso) +
           ", \"com_from_joint_m\": {\"thigh\": " + json_number(bp_.c_thigh) +
           ", \"shank\": " + json_number(bp_.c_shank) +
           "}, \"total_mass_kg\": " + json_number(m_total) +
           ", \"contact_sink_one_foot_m\": " + json_number(m_total * bp_.gravity / bp_.contact_k);
}

// What was applied and when: the posture built, the push, the terrain, the sensor faults.
std::string Walker::disturbances_json() const
{
    auto times = [](const std::vector<SensorFault> &v)
    {
        std::vector<double> t;
        for (const SensorFault &f : v)
            t.push_back(f.t);
        return json_list(t);
    };
    auto legs = [](const std::vector<SensorFault> &v)
    {
        std::vector<double> l;
        for (const SensorFault &f : v)
            l.push_back(f.leg);
        return json_list(l);
    };
    std::string o;
    o += "  \"init_posture_rad\": {\"hip\": " + json_number(posture_[0]) +
         ", \"knee\": " + json_number(posture_[1]) + "},\n";
    o += "  \"push\": ";
    if (cfg_.push_impulse == 0.0)
        o += "null,\n";
    else
        o += "{\"impulse_Ns\": " + json_number(cfg_.push_impulse) +
             ", \"applied\": " + (push_t_ >= 0.0 ? "true" : "false") +
             ", \"t_s\": " + (push_t_ >= 0.0 ? json_number(push_t_) : "null") +
             ", \"leg_phase_rad\": " + (push_t_ >= 0.0 ? json_number(push_phi_) : "null") + "},\n";
    o += "  \"terrain\": ";
    if (terrain_->flat())
        o += "null,\n";
    else
        o += "{\"vertices\": " + std::to_string(terrain_->xs().size()) + ", \"reached_s\": " +
             (terrain_reached_t_ >= 0.0 ? json_number(terrain_reached_t_) : "null") + "},\n";
    o += "  \"contact_faults\": {\"missed_times_s\": " + times(sensors_->missed()) +
         ", \"missed_legs\": " + legs(sensors_->missed()) +
         ", \"chatter_times_s\": " + times(sensors_->chatter()) +
         ", \"chatter_legs\": " + legs(sensors_->chatter()) +
         ", \"stuck_times_s\": " + times(sensors_->stuck()) +
         ", \"stuck_legs\": " + legs(sensors_->stuck()) + "},\n";
    o += "  \"external_impulses\": [";
    for (size_t i = 0; i < impulses_.size(); ++i)
        o += std::string(i ? ", " : "") + "{\"t_s\": " + json_number(impulses_[i].t) +
             ", \"body\": " + std::to_string(impulses_[i].body) + ", \"impulse_Ns\": [" +
             json_number(impulses_[i].jx) + ", " + json_number(impulses_[i].jy) + "]}";
    o += "],\n  \"external_force_ticks\": " + std::to_string(force_ticks_) + ",\n";
    return o;
}

std::string Walker::summary_json() const
{
    const double dur = static_cast<double>(tick_) * cfg_.dt;
    const double dist = biped_->hip_x() - x0_;
    std::vector<double> omegas, tsteps, lengths, slips, shifts, knee_late, tevents;
    for (const StepEvent &e : events_)
    {
        omegas.push_back(e.omega_hat);
        tevents.push_back(e.t);
        if (e.t_step > 0.0)
        {
            tsteps.push_back(e.t_step);
            lengths.push_back(e.length);
            slips.push_back(e.slip);
            shifts.push_back(e.shift);
            knee_late.push_back(e.knee_late_swing);
        }
    }
    const double speed_mean = dur > 0.0 ? dist / dur : 0.0;
    const double omega_final = omegas.empty() ? cfg_.omega0 : omegas.back();
    double peak[4], sat[4];
    for (int j = 0; j < 4; ++j)
    {
        peak[j] = torques_.peak(j);
        sat[j] = static_cast<double>(torques_.saturated_ticks(j)) * cfg_.dt;
    }
    std::ostringstream o;
    auto kv = [&o](const char *k, const std::string &v)
    { o << "  \"" << k << "\": " << v << ",\n"; };
    o << "{\n";
    kv("schema_version", std::to_string(kSchemaVersion));
    kv("fell", fell_ ? "true" : "false");
    kv("fall_time_s", fell_ ? json_number(fall_time_) : "null");
    kv("fall_reason", fell_ ? json_string(fall_reason_) : "null");
    kv("cpg_error",
       cpg_error_ ? json_string(cpg_status_str(static_cast<cpg_status>(cpg_error_))) : "null");
    kv("duration_s", json_number(dur));
    kv("steps", std::to_string(steps_));
    kv("distance_m", json_number(dist));
    kv("speed_m_s", json_number(speed_recent(x_hist_, 0.1, speed_mean)));
    kv("speed_mean_m_s", json_number(speed_mean));
    kv("omega_hat_last_rad_s", json_number(omega_final));
    kv("omega_pendulum_rad_s", json_number(pendulum_omega_));
    kv("omega_hat_last_vs_pendulum_pct",
       json_number(100.0 * (omega_final - pendulum_omega_) / pendulum_omega_));
    kv("steps_to_5pct_of_last", std::to_string(steps_to_within(omegas, kConvergence)));
    kv("step_time_mean_s", json_number(mean_last(tsteps, kLast)));
    kv("step_length_mean_m", json_number(mean_last(lengths, kLast)));
    kv("slip_max_last10_m", json_number(max_last(slips, kLast)));
    kv("touchdown_shift_max_last10_m", json_number(max_last(shifts, kLast)));
    kv("knee_late_swing_torque_Nm", json_number(mean_last(knee_late, kLast)));
    kv("omega_per_step_rad_s", json_list(omegas));
    kv("heel_strike_times_s", json_list(tevents));
    kv("step_times_s", json_list(tsteps));
    kv("step_lengths_m", json_list(lengths));
    kv("slip_per_step_m", json_list(slips));
    kv("touchdown_shift_per_step_m", json_list(shifts));
    kv("peak_torque_Nm", joints_json(peak));
    kv("saturation_time_s", joints_json(sat));
    kv("energy_J", json_number(torques_.energy()));
    kv("cost_of_transport",
       json_number(cost_of_transport(torques_.energy(), biped_->total_mass(), bp_.gravity, dist)));
    kv("wall_time_s", json_number(wall_s_));
    kv("realtime_factor", json_number(wall_s_ > 0.0 ? dur / wall_s_ : NAN));
    kv("cpu_time_s", json_number(cpu_s_));
    kv("realtime_factor_cpu", json_number(cpu_s_ > 0.0 ? dur / cpu_s_ : NAN));
    o << disturbances_json();
    kv("model", model_json());
    o << "  \"params\": {" << config_params_json(cfg_) << robot_json() << "}\n}\n";
    return o.str();
}

} // namespace cpgsim
