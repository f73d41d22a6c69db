// SPDX-License-Identifier: Apache-2.0
// C API over the Walker (include/cpg_sim.h).
#include "cpg_sim.h"
#include "walker.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>
#include <stdexcept>

// Where the default model is: set by CMake (and by python/cpg_sim_build.py).
#ifndef CPG_SIM_INSTALLED_MODEL
#define CPG_SIM_INSTALLED_MODEL ""
#endif
#ifndef CPG_SIM_SOURCE_MODEL
#define CPG_SIM_SOURCE_MODEL "data/models/subject01.cpgmodel"
#endif

#if __cplusplus < 201703L
#error "sim_box2d needs C++17"
#endif

struct cpg_sim
{
    explicit cpg_sim(const cpg_sim_config &c) : w(c)
    {
    }
    cpgsim::Walker w;
};

namespace
{
constexpr double kMaxImpulse = 100.0; // [N s]: 51 m/s on the 1.96 kg robot
constexpr double kMaxForce = 1e4;     // [N]
constexpr double kMaxPoint = 1.0;     // [m] from the body origin (the links are <= 0.4 m)

// Torques of an outside controller: 4 finite values, a tick count the walk can take.
bool torques_ok(const cpg_sim *sim, const double *tau, size_t n_tau, long n,
                std::array<double, 4> *out)
{
    if (sim == nullptr || tau == nullptr || n_tau != 4 || n < 0 || n > cpgsim::kMaxTicks)
        return false;
    for (size_t j = 0; j < 4; ++j)
    {
        if (!std::isfinite(tau[j]))
            return false;
        (*out)[j] = tau[j];
    }
    return true;
}

// An impulse or force: a link, a finite vector of at most vmax, a finite point within 1 m.
bool push_ok(int body, const double *v, double vmax, const double *point)
{
    if (body < 0 || body >= CPG_SIM_BODY_COUNT || v == nullptr)
        return false;
    if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::hypot(v[0], v[1]) <= vmax))
        return false;
    return point == nullptr || (std::isfinite(point[0]) && std::isfinite(point[1]) &&
                                std::hypot(point[0], point[1]) <= kMaxPoint);
}

void set_err(char *err, size_t len, const char *msg)
{
    if (err != nullptr && len > 0)
    {
        std::strncpy(err, msg, len - 1);
        err[len - 1] = '\0';
    }
}
} // namespace

extern "C"
{

    // The paper's config: every controller setting is libcpg's default def (Table II), every
    // robot setting BipedParams' default (Table I), so no default is written twice.
    cpg_sim_config cpg_sim_paper_config(void)
    {
        const cpg_controller_def d = cpg_controller_default_def();
        const cpgsim::BipedParams b;
        auto D = [](cpg_scalar v) { return static_cast<double>(cpg_to_float(v)); };
        cpg_sim_config c;
        std::memset(&c, 0, sizeof c);
        c.model_file = nullptr;
        c.log_path = nullptr;
        c.omega0 = D(d.gait.omega0);
        c.K = D(d.gait.K);
        c.adapt = d.gait.adapt ? 1 : 0;
        c.r0 = D(d.gait.r0);
        c.hip_range = 0.0; // the pattern as learned
        c.y_m_hip = D(d.dmp[CPG_TYPE_HIP].y_m);
        c.y_m_hip_symmetric = 0;
        c.y_m_knee = D(d.dmp[CPG_TYPE_KNEE].y_m);
        c.kp_hip = D(d.pd[CPG_TYPE_HIP].kp);
        c.kp_knee = D(d.pd[CPG_TYPE_KNEE].kp);
        c.kd = D(d.pd[CPG_TYPE_HIP].kd);
        c.phase_coupling = D(d.phase_coupling);
        c.phase_error_max = D(d.phase_error_max);
        c.level_gain = D(d.level_gain);
        c.level_offset_max = D(d.level_offset_max);
        c.retract_angle = D(d.retract_angle);
        c.retract_phase = D(d.retract_phase);
        c.place_gain = D(d.place_gain);
        c.place_speed = D(d.place_speed);
        c.place_filter = D(d.place_filter);
        c.tau_max = D(d.pd[CPG_TYPE_HIP].tau_max);
        c.refractory_s = D(d.gait.refractory_s);
        c.startup_duration = D(d.startup_duration);
        c.startup_knee_lift = D(d.startup_knee_lift);
        c.startup_timeout = D(d.startup_timeout);
        c.torso_locked = b.torso_locked ? 1 : 0;
        c.actuation = b.use_motors ? CPG_SIM_ACT_MOTOR : CPG_SIM_ACT_TORQUE;
        c.init_hip = 0.0; // standing straight
        c.init_knee = 0.0;
        c.seed = 0;
        c.init_noise = 0.02;
        c.torso_mass = b.m_torso;
        c.torso_inertia = b.I_torso;
        c.boom_stiffness = b.boom_k;
        c.boom_damping = b.boom_d;
        c.thigh_com = b.c_thigh;
        c.foot_radius = b.foot_radius;
        c.friction = b.friction;
        c.scale = b.scale;
        c.velocity_iterations = b.velocity_iterations;
        c.position_iterations = b.position_iterations;
        c.dt = b.dt;
        c.fall_hip_height = 0.25;
        c.log = 1;
        c.contact = b.penalty ? CPG_SIM_CONTACT_PENALTY : CPG_SIM_CONTACT_RIGID;
        c.substeps = 0; // automatic: 1 for rigid, 8 for penalty
        c.contact_k = b.contact_k;
        c.contact_c = b.contact_c;
        c.contact_ct = b.contact_ct;
        // no sensor error, no disturbance, Table I (memset: offsets, noise, faults, push,
        // slope, step and rough ground 0)
        c.contact_stuck_s = 0.05;
        c.sensor_seed = 1;
        c.push_phase = -1.0;
        c.push_leg = CPG_LEG_LEFT;
        const cpgsim::TerrainParams tp;
        c.terrain_at = tp.at;
        c.rough_segment = tp.rough_segment;
        c.terrain_seed = tp.seed;
        c.leg_scale = 1.0;
        c.mass_scale = 1.0;
        return c;
    }

    // The walking defaults: the paper's config with the set chosen by scripts/param_search.py
    // (--coupling); sim_box2d/README.md has the evidence for each.
    cpg_sim_config cpg_sim_default_config(void)
    {
        cpg_sim_config c = cpg_sim_paper_config();
        c.y_m_hip_symmetric = 1; // Table II: y_m_hip 0
        c.hip_range = 0.8703618; // the paper: as learned; the bundled model's (r0 applies as is)
        c.kp_knee = 8.0;         // Table II: 6
        c.kd = 0.2;              // Table II: 0.05
        c.phase_coupling = 8.0;  // the paper: 0 (reset only)
        c.level_gain = 0.3;      // the paper: no calibration (issue 12, sim_box2d/README.md)
        c.retract_angle = 0.05;  // the paper: none (swing-leg retraction, issue 12)
        c.r0 = 0.75;             // Table II: 0.7 (with the retraction: the frequency's level)
        c.place_gain = 0.4;      // the paper: none (foot placement for pushes, issue 12)
        return c;
    }

    const char *cpg_sim_default_model_path(void)
    {
        std::FILE *f = std::fopen(CPG_SIM_INSTALLED_MODEL, "rb");
        if (f != nullptr)
        {
            std::fclose(f);
            return CPG_SIM_INSTALLED_MODEL;
        }
        return CPG_SIM_SOURCE_MODEL;
    }

    long cpg_sim_max_ticks(void)
    {
        return cpgsim::kMaxTicks;
    }

    double cpg_sim_pendulum_omega(void)
    {
        return cpgsim::kPendulumOmega;
    }

    int cpg_sim_create(const cpg_sim_config *cfg, cpg_sim **out, char *err, size_t err_len)
    {
        set_err(err, err_len, "");
        if (cfg == nullptr || out == nullptr)
        {
            set_err(err, err_len, "NULL argument");
            return CPG_SIM_ERR_ARG;
        }
        *out = nullptr;
        try
        {
            *out = new cpg_sim(*cfg);
            return CPG_SIM_OK;
        }
        catch (const std::invalid_argument &e)
        {
            set_err(err, err_len, e.what());
            return CPG_SIM_ERR_ARG;
        }
        catch (const std::exception &e)
        {
            set_err(err, err_len, e.what());
            return CPG_SIM_ERR_IO;
        }
    }

    void cpg_sim_destroy(cpg_sim *sim)
    {
        delete sim;
    }

    int cpg_sim_reset(cpg_sim *sim)
    {
        return sim != nullptr && sim->w.reset() ? CPG_SIM_OK : CPG_SIM_ERR_ARG;
    }

    int cpg_sim_step(cpg_sim *sim, long n)
    {
        if (sim == nullptr || n < 0)
            return CPG_SIM_ERR_ARG;
        return sim->w.step(n);
    }

    int cpg_sim_run(cpg_sim *sim, double seconds)
    {
        // duration rounded to the nearest tick, at most kMaxTicks (checked before the cast)
        if (sim == nullptr || !(seconds >= 0.0))
            return CPG_SIM_ERR_ARG;
        const double n = seconds / sim->w.dt() + 0.5;
        if (!(n <= static_cast<double>(cpgsim::kMaxTicks)))
            return CPG_SIM_ERR_ARG;
        return sim->w.step(static_cast<long>(n));
    }

    int cpg_sim_close_log(cpg_sim *sim)
    {
        if (sim == nullptr)
            return CPG_SIM_ERR_ARG;
        return sim->w.close_log() ? CPG_SIM_OK : CPG_SIM_ERR_IO;
    }

    void cpg_sim_get_state(const cpg_sim *sim, cpg_sim_state *out)
    {
        if (sim != nullptr && out != nullptr)
            sim->w.state(out);
    }

    int cpg_sim_control(cpg_sim *sim, double *tau, size_t n_tau)
    {
        if (sim == nullptr || tau == nullptr || n_tau != 4)
            return CPG_SIM_ERR_ARG;
        std::array<double, 4> t{};
        const int rc = sim->w.control(&t);
        if (rc == CPG_SIM_OK)
            std::copy(t.begin(), t.end(), tau);
        return rc;
    }

    int cpg_sim_step_torques(cpg_sim *sim, const double *tau, size_t n_tau, long n)
    {
        std::array<double, 4> t{};
        if (!torques_ok(sim, tau, n_tau, n, &t))
            return CPG_SIM_ERR_ARG;
        return sim->w.step_torques(t, n, false);
    }

    int cpg_sim_step_residual(cpg_sim *sim, const double *residual, size_t n_res, long n)
    {
        std::array<double, 4> t{};
        if (!torques_ok(sim, residual, n_res, n, &t))
            return CPG_SIM_ERR_ARG;
        return sim->w.step_torques(t, n, true);
    }

    int cpg_sim_modulate(cpg_sim *sim, double omega_hat, double r0, double y_m_hip, double y_m_knee)
    {
        if (sim == nullptr)
            return CPG_SIM_ERR_ARG;
        return sim->w.modulate(omega_hat, r0, y_m_hip, y_m_knee);
    }

    int cpg_sim_pattern_params(const cpg_sim *sim, double *out, size_t n_out)
    {
        if (sim == nullptr || out == nullptr || n_out != 3)
            return CPG_SIM_ERR_ARG;
        const std::array<double, 3> p = sim->w.pattern_params();
        std::copy(p.begin(), p.end(), out);
        return CPG_SIM_OK;
    }

    double cpg_sim_ground_height(const cpg_sim *sim, double x)
    {
        return sim == nullptr || !std::isfinite(x) ? 0.0 : sim->w.ground_height(x);
    }

    int cpg_sim_get_full_state(const cpg_sim *sim, cpg_sim_full_state *out)
    {
        if (sim == nullptr || out == nullptr)
            return CPG_SIM_ERR_ARG;
        sim->w.full_state(out);
        return CPG_SIM_OK;
    }

    int cpg_sim_set_full_state(cpg_sim *sim, const cpg_sim_full_state *st, char *err,
                               size_t err_len)
    {
        set_err(err, err_len, "");
        if (sim == nullptr || st == nullptr)
        {
            set_err(err, err_len, "NULL argument");
            return CPG_SIM_ERR_ARG;
        }
        const std::string bad = sim->w.set_state(*st);
        if (!bad.empty())
        {
            set_err(err, err_len, bad.c_str());
            return CPG_SIM_ERR_ARG;
        }
        return sim->w.fell() ? CPG_SIM_FELL : CPG_SIM_OK;
    }

    int cpg_sim_apply_impulse(cpg_sim *sim, int body, const double *j, const double *point)
    {
        if (sim == nullptr || !push_ok(body, j, kMaxImpulse, point))
            return CPG_SIM_ERR_ARG;
        sim->w.apply_impulse(body, j[0], j[1], point);
        return CPG_SIM_OK;
    }

    int cpg_sim_apply_force(cpg_sim *sim, int body, const double *f, const double *point)
    {
        if (sim == nullptr || !push_ok(body, f, kMaxForce, point))
            return CPG_SIM_ERR_ARG;
        sim->w.apply_force(body, f[0], f[1], point);
        return CPG_SIM_OK;
    }

    size_t cpg_sim_log_rows(const cpg_sim *sim)
    {
        return sim == nullptr ? 0 : sim->w.log().size() / cpgsim::kLogCols;
    }

    size_t cpg_sim_log_cols(void)
    {
        return cpgsim::kLogCols;
    }

    const char *cpg_sim_log_column(size_t i)
    {
        return i < cpgsim::kLogCols ? cpgsim::kLogColumns[i] : nullptr;
    }

    size_t cpg_sim_log_copy(const cpg_sim *sim, size_t first, size_t n, double *buf)
    {
        if (sim == nullptr || buf == nullptr)
            return 0;
        const size_t rows = cpg_sim_log_rows(sim);
        if (first >= rows)
            return 0;
        const size_t k = std::min(n, rows - first);
        std::memcpy(buf, sim->w.log().data() + first * cpgsim::kLogCols,
                    k * cpgsim::kLogCols * sizeof(double));
        return k;
    }

    size_t cpg_sim_events(const cpg_sim *sim, double *buf, size_t max_events)
    {
        if (sim == nullptr)
            return 0;
        const auto &ev = sim->w.events();
        if (buf != nullptr)
            for (size_t i = 0; i < ev.size() && i < max_events; ++i)
            {
                buf[4 * i] = ev[i].t;
                buf[4 * i + 1] = ev[i].leg;
                buf[4 * i + 2] = ev[i].t_step;
                buf[4 * i + 3] = ev[i].omega_hat;
            }
        return ev.size();
    }

    size_t cpg_sim_summary_json(const cpg_sim *sim, char *buf, size_t len)
    {
        if (sim == nullptr)
            return 0;
        const std::string s = sim->w.summary_json();
        if (buf != nullptr && len > 0)
        {
            const size_t k = std::min(len - 1, s.size());
            std::memcpy(buf, s.data(), k);
            buf[k] = '\0';
        }
        return s.size();
    }

    int cpg_sim_write_log(const cpg_sim *sim, const char *path)
    {
        if (sim == nullptr || path == nullptr)
            return CPG_SIM_ERR_ARG;
        try
        {
            sim->w.write_log(path);
            return CPG_SIM_OK;
        }
        catch (const std::exception &)
        {
            return CPG_SIM_ERR_IO;
        }
    }

    size_t cpg_sim_pattern(const cpg_sim *sim, size_t n, double *q_des)
    {
        if (sim == nullptr || q_des == nullptr)
            return 0;
        const std::vector<double> p = sim->w.pattern(n);
        std::copy(p.begin(), p.end(), q_des);
        return p.size() / 4;
    }

    int cpg_sim_model_n_basis(const cpg_sim *sim)
    {
        return sim == nullptr ? 0 : sim->w.model().n_basis;
    }

    int cpg_sim_model_format_version(const cpg_sim *sim)
    {
        return sim == nullptr ? 0 : sim->w.model().format_version;
    }

    size_t cpg_sim_model_weights(const cpg_sim *sim, int type, double *buf, size_t len)
    {
        if (sim == nullptr || (type != 0 && type != 1))
            return 0;
        const auto &w = sim->w.model().w[static_cast<size_t>(type)];
        if (buf != nullptr)
            for (size_t i = 0; i < w.size() && i < len; ++i)
                buf[i] = w[i];
        return w.size();
    }

} // extern "C"
