// SPDX-License-Identifier: Apache-2.0
#include "controller_def.hpp"

#include "biped.hpp"
#include "config_table.hpp"
#include "json.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace cpgsim
{

namespace
{
cpg_scalar S(double v)
{
    return cpg_from_float(static_cast<float>(v));
}

bool init_ok(const cpg_sim_config &cfg, const Model &m)
{
    std::array<std::vector<cpg_scalar>, 2> w;
    const cpg_controller_def def = controller_def(cfg, m, &w);
    std::vector<cpg_scalar> st(cpg_controller_storage_len(def.lwr.n_basis, false));
    cpg_controller c;
    return !st.empty() && cpg_controller_init(&c, &def, st.data(), st.size()) == CPG_OK;
}

double real_field(const cpg_sim_config &c, const ConfigField &f)
{
    double v = 0.0;
    std::memcpy(&v, reinterpret_cast<const char *>(&c) + f.offset, sizeof v);
    return v;
}

std::string value_text(const cpg_sim_config &c, const ConfigField &f)
{
    const double v = real_field(c, f);
    if (!std::isfinite(v))
        return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    return json_setting(v);
}
} // namespace

void check_representable(const cpg_sim_config &cfg, const Model &m)
{
    const double limit = cpg_is_fixed_point() ? 32768.0 : 3.4028234663852886e38;
    auto ok = [limit](double v) { return std::isfinite(v) && std::fabs(v) < limit; };
    const char *range = cpg_is_fixed_point() ? "finite and within +-32768 (Q16.16)" : "finite";
    size_t n = 0;
    const ConfigField *fields = config_fields(&n);
    for (size_t i = 0; i < n; ++i)
        if (fields[i].owner == Owner::Libcpg && !ok(real_field(cfg, fields[i])))
            throw std::invalid_argument(std::string("config ") + fields[i].key + " = " +
                                        value_text(cfg, fields[i]) + ": must be " + range +
                                        " to reach libcpg as a cpg_scalar");
    bool model_ok = ok(m.h) && ok(m.alpha_z) && ok(m.beta_z);
    for (const auto &w : m.w)
        for (double v : w)
            model_ok = model_ok && ok(v);
    if (!model_ok)
        throw ModelError("model '" + m.file + "': h, alpha_z, beta_z and every weight must be " +
                         range + " to reach libcpg as a cpg_scalar");
}

cpg_controller_def controller_def(const cpg_sim_config &cfg, const Model &m,
                                  std::array<std::vector<cpg_scalar>, 2> *weights)
{
    cpg_controller_def def = cpg_controller_default_def();
    for (size_t t = 0; t < 2; ++t)
    {
        (*weights)[t].clear();
        for (double w : m.w[t])
            (*weights)[t].push_back(S(w));
    }
    // libcpg's one model-to-def step; a model it refuses is reported as such
    const cpg_status s = cpg_controller_def_set_model(
        &def, m.n_basis, m.kernel, S(m.h), S(m.alpha_z), S(m.beta_z),
        (*weights)[CPG_TYPE_HIP].data(), (*weights)[CPG_TYPE_KNEE].data());
    if (s != CPG_OK)
        throw ModelError("libcpg refuses the model '" + m.file +
                         "' (cpg_controller_def_set_model: " + cpg_status_str(s) + ")");
    def.dmp[CPG_TYPE_HIP].y_m = S(cfg.y_m_hip);
    def.dmp[CPG_TYPE_KNEE].y_m = S(cfg.y_m_knee);
    def.gait.omega0 = S(cfg.omega0);
    def.gait.K = S(cfg.K);
    def.gait.adapt = cfg.adapt != 0;
    def.gait.r0 = S(cfg.r0);
    def.gait.refractory_s = S(cfg.refractory_s);
    def.pd[CPG_TYPE_HIP].kp = S(cfg.kp_hip);
    def.pd[CPG_TYPE_KNEE].kp = S(cfg.kp_knee);
    for (int t = 0; t < 2; ++t)
    {
        def.pd[t].kd = S(cfg.kd);
        def.pd[t].tau_max = S(cfg.tau_max);
    }
    def.phase_coupling = S(cfg.phase_coupling);
    def.phase_error_max = S(cfg.phase_error_max);
    def.level_gain = S(cfg.level_gain);
    def.level_offset_max = S(cfg.level_offset_max);
    def.retract_angle = S(cfg.retract_angle);
    def.retract_phase = S(cfg.retract_phase);
    def.place_gain = S(cfg.place_gain);
    def.place_speed = S(cfg.place_speed);
    def.place_filter = S(cfg.place_filter);
    {
        // the robot's leg: knee to foot centre over hip to knee (both scale with the legs)
        const BipedParams b;
        const double r =
            (b.l_shank * cfg.leg_scale - cfg.foot_radius) / (b.l_thigh * cfg.leg_scale);
        const double thigh = b.l_thigh * cfg.leg_scale;
        if (std::isfinite(r) && r > 0.0) // else the sim refuses leg_scale or foot_radius itself
        {
            def.level_shank_ratio = S(r);
            def.thigh_length = S(thigh);
        }
    }
    def.startup_duration = S(cfg.startup_duration);
    def.startup_knee_lift = S(cfg.startup_knee_lift);
    def.startup_timeout = S(cfg.startup_timeout);
    return def;
}

void refused_by_libcpg(const cpg_sim_config &cfg, const Model &m, cpg_status s)
{
    const std::string why = std::string("libcpg refuses ");
    const std::string status = std::string(" (cpg_controller_init: ") + cpg_status_str(s) + ")";
    const cpg_sim_config d = cpg_sim_default_config();
    if (!init_ok(d, m))
        throw ModelError(why + "the model '" + m.file + "'" + status);
    size_t n = 0;
    const ConfigField *fields = config_fields(&n);
    for (size_t i = 0; i < n; ++i)
    {
        const ConfigField &f = fields[i];
        if (f.owner != Owner::Libcpg)
            continue;
        cpg_sim_config one = d;
        std::memcpy(reinterpret_cast<char *>(&one) + f.offset,
                    reinterpret_cast<const char *>(&cfg) + f.offset, sizeof(double));
        if (f.kind == FieldKind::RealOrSym)
            one.y_m_hip_symmetric = 0;
        if (!init_ok(one, m))
            throw std::invalid_argument(why + f.key + " = " + value_text(cfg, f) + status);
    }
    throw std::invalid_argument(why + "this combination of controller settings" + status);
}

} // namespace cpgsim
