// C API over the Walker (include/cpg_sim.h).
#include "cpg_sim.h"
#include "walker.hpp"

#include <algorithm>
#include <cstring>
#include <new>
#include <stdexcept>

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

    cpg_sim_config cpg_sim_default_config(void)
    {
        cpg_sim_config c;
        std::memset(&c, 0, sizeof c);
        c.demo_csv = nullptr;
        c.model_file = nullptr;
        c.omega0 = 4.78;
        c.K = 0.5;
        c.adapt = 1;
        c.r0 = 0.7;
        c.y_m_hip = 0.0;
        c.y_m_hip_symmetric = 1; // Table II: y_m_hip 0
        c.y_m_knee = 0.35;
        c.kp_hip = 8.0;
        c.kp_knee = 8.0; // Table II: 6 (scripts/param_search.py --coupling chose 8 with k_c 8)
        c.kd = 0.2;      // Table II: 0.05 (see cpg_sim_paper_config)
        c.phase_coupling = 8.0;  // the paper: 0 (reset only); sim_box2d/README.md has the evidence
        c.phase_error_max = 0.5; // libcpg's default
        c.tau_max = 3.0;
        c.torso_locked = 1;
        c.actuation = CPG_SIM_ACT_MOTOR;
        c.refractory_s = 0.1;
        c.startup_duration = 0.5;
        c.startup_knee_lift = 0.4;
        c.startup_timeout = 0.5;
        c.init_hip = 0.0;
        c.init_knee = 0.0;
        c.seed = 0;
        c.init_noise = 0.02;
        c.torso_mass = 1.0;
        c.thigh_com = 0.1;
        c.foot_radius = 0.01;
        c.friction = 1.0;
        c.scale = 10.0;
        c.velocity_iterations = 8;
        c.position_iterations = 3;
        c.dt = 0.001;
        c.fall_hip_height = 0.25;
        c.log = 1;
        c.contact = CPG_SIM_CONTACT_RIGID;
        c.substeps = 0; // auto: 1 for rigid, 8 for penalty
        // penalty ground (used only with CPG_SIM_CONTACT_PENALTY), chosen without walking:
        // k gives the 19.2 N robot on one foot a static sink of 0.96 mm (the middle of
        // 0.5-2 mm), c the geometric middle of PAPER.md 1.9's 50-200 N s/m (damping ratio 0.25
        // of the robot on one foot); ct the largest tangential coefficient with a factor 2
        // margin to the explicit stability limit h ct / m_eff < 2 at 8 substeps (h = 0.125 ms;
        // m_eff = 0.0187 kg, the shank's effective mass at the foot about the knee)
        c.contact_k = 2.0e4;
        c.contact_c = 100.0;
        c.contact_ct = 150.0;
        return c;
    }

    cpg_sim_config cpg_sim_paper_config(void)
    {
        cpg_sim_config c = cpg_sim_default_config();
        c.kd = 0.05;
        c.kp_knee = 6.0;
        c.phase_coupling = 0.0;
        c.y_m_hip = 0.0;
        c.y_m_hip_symmetric = 0;
        return c;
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

    int cpg_sim_step(cpg_sim *sim, long n)
    {
        if (sim == nullptr || n < 0)
            return CPG_SIM_ERR_ARG;
        return sim->w.step(n);
    }

    int cpg_sim_run(cpg_sim *sim, double seconds)
    {
        // at most 1e6 s (12 days of walking), so the tick count fits a long
        if (sim == nullptr || !(seconds >= 0.0) || !(seconds <= 1e6))
            return CPG_SIM_ERR_ARG;
        // duration rounded to the nearest tick
        const long n = static_cast<long>(seconds / sim->w.dt() + 0.5);
        return sim->w.step(n);
    }

    void cpg_sim_get_state(const cpg_sim *sim, cpg_sim_state *out)
    {
        if (sim != nullptr && out != nullptr)
            sim->w.state(out);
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
