// SPDX-License-Identifier: Apache-2.0
#include "config_table.hpp"

#include "json.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace cpgsim
{

namespace
{
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const FieldChoice kTorso[] = {{"locked", 1}, {"free", 0}, {nullptr, 0}};
const FieldChoice kActuation[] = {
    {"motor", CPG_SIM_ACT_MOTOR}, {"torque", CPG_SIM_ACT_TORQUE}, {nullptr, 0}};
const FieldChoice kLeg[] = {{"left", 0}, {"right", 1}, {nullptr, 0}}; // cpg_leg
const FieldChoice kContact[] = {
    {"rigid", CPG_SIM_CONTACT_RIGID}, {"penalty", CPG_SIM_CONTACT_PENALTY}, {nullptr, 0}};

#define OFF(f) offsetof(cpg_sim_config, f)
// clang-format off
const ConfigField kFields[] = {
    // option, arg, key, key2, unit, kind, offset, offset2, choices, owner, lo, hi, group, help
    {"--omega0", "W", "omega0_rad_s", nullptr, "rad/s", FieldKind::Real, OFF(omega0), 0, nullptr,
     Owner::Libcpg, kNone, kNone, Group::Walk, "initial frequency estimate"},
    {"--K", "K", "K", nullptr, "-", FieldKind::Real, OFF(K), 0, nullptr,
     Owner::Libcpg, kNone, kNone, Group::Walk, "frequency-update gain, eq (19)"},
    {"--no-adapt", "", "adapt", nullptr, "-", FieldKind::FlagOff, OFF(adapt), 0, nullptr,
     Owner::Sim, kNone, kNone, Group::Walk, "keep omega fixed at omega0"},
    {"--seed", "N", "seed", nullptr, "-", FieldKind::Unsigned, OFF(seed), 0, nullptr,
     Owner::Sim, 0.0, 4294967295.0, Group::Walk,
     "0: exact standing posture; N > 0 perturbs the true posture by +-init-noise"},
    {"--init-noise", "RAD", "init_noise_rad", nullptr, "rad", FieldKind::Real, OFF(init_noise), 0,
     nullptr, Owner::Sim, 0.0, 1.0, Group::Walk, "posture perturbation for --seed"},
    {"--init-hip", "RAD", "init_hip_rad", nullptr, "rad", FieldKind::Real, OFF(init_hip), 0,
     nullptr, Owner::Robot, kNone, kNone, Group::Walk, "standing hip angle, both legs (robot q)"},
    {"--init-knee", "RAD", "init_knee_rad", nullptr, "rad", FieldKind::Real, OFF(init_knee), 0,
     nullptr, Owner::Robot, kNone, kNone, Group::Walk, "standing knee angle, both legs"},
    {"--fall-height", "M", "fall_hip_height_m", nullptr, "m", FieldKind::Real,
     OFF(fall_hip_height), 0, nullptr, Owner::Sim, -kInf, kInf, Group::Walk,
     "the robot has fallen when the hip is below this"},

    {"--r0", "R", "r0", nullptr, "-", FieldKind::Real, OFF(r0), 0, nullptr,
     Owner::Libcpg, kNone, kNone, Group::Controller, "relative amplitude of the pattern"},
    {"--hip-range", "RAD", "hip_range_rad", nullptr, "rad", FieldKind::Real, OFF(hip_range), 0,
     nullptr, Owner::Sim, 0.0, 10.0, Group::Controller,
     "scale the learned pattern to this hip peak-to-peak at r0 1 (0: as learned)"},
    {"--ym-hip", "RAD|sym", "y_m_hip_rad", "y_m_hip_symmetric", "rad", FieldKind::RealOrSym,
     OFF(y_m_hip), OFF(y_m_hip_symmetric), nullptr, Owner::Libcpg, kNone, kNone,
     Group::Controller, "hip offset y_m; sym centres the heel-strike posture"},
    {"--ym-knee", "RAD", "y_m_knee_rad", nullptr, "rad", FieldKind::Real, OFF(y_m_knee), 0,
     nullptr, Owner::Libcpg, kNone, kNone, Group::Controller, "knee offset y_m"},
    {"--kp-hip", "G", "kp_hip_Nm_per_rad", nullptr, "N m/rad", FieldKind::Real, OFF(kp_hip), 0,
     nullptr, Owner::Libcpg, kNone, kNone, Group::Controller, "hip PD gain Kp"},
    {"--kp-knee", "G", "kp_knee_Nm_per_rad", nullptr, "N m/rad", FieldKind::Real, OFF(kp_knee), 0,
     nullptr, Owner::Libcpg, kNone, kNone, Group::Controller, "knee PD gain Kp"},
    {"--kd", "G", "kd_Nms_per_rad", nullptr, "N m s/rad", FieldKind::Real, OFF(kd), 0, nullptr,
     Owner::Libcpg, kNone, kNone, Group::Controller, "PD gain Kd, both joint types"},
    {"--tau-max", "NM", "tau_max_Nm", nullptr, "N m", FieldKind::Real, OFF(tau_max), 0, nullptr,
     Owner::Libcpg, kNone, kNone, Group::Controller, "torque limit per joint"},
    {"--phase-coupling", "K_C", "phase_coupling_per_s", nullptr, "1/s", FieldKind::Real,
     OFF(phase_coupling), 0, nullptr, Owner::Libcpg, kNone, kNone, Group::Controller,
     "pull of the CPG phase toward the stance hip's, k_c (0: the paper's reset only)"},
    {"--phase-error-max", "RAD", "phase_error_max_rad", nullptr, "rad", FieldKind::Real,
     OFF(phase_error_max), 0, nullptr, Owner::Libcpg, kNone, kNone, Group::Controller,
     "clamp of the coupling's phase error"},
    {"--level-gain", "G", "level_gain", nullptr, "-", FieldKind::Real, OFF(level_gain), 0,
     nullptr, Owner::Libcpg, kNone, kNone, Group::Controller,
     "hip level calibration per heel strike (0: off; libcpg controller.h)"},
    {"--level-offset-max", "RAD", "level_offset_max_rad", nullptr, "rad", FieldKind::Real,
     OFF(level_offset_max), 0, nullptr, Owner::Libcpg, kNone, kNone, Group::Controller,
     "clamp of the hip level calibration's estimate"},
    {"--retract-angle", "RAD", "retract_angle_rad", nullptr, "rad", FieldKind::Real,
     OFF(retract_angle), 0, nullptr, Owner::Libcpg, kNone, kNone, Group::Controller,
     "swing-leg retraction: the late-swing hip target moved back by this"},
    {"--retract-phase", "RAD", "retract_phase_rad", nullptr, "rad", FieldKind::Real,
     OFF(retract_phase), 0, nullptr, Owner::Libcpg, kNone, kNone, Group::Controller,
     "hip phase from which the retraction applies"},
    {"--place-gain", "G", "place_gain_rad_s_per_m", nullptr, "rad s/m", FieldKind::Real,
     OFF(place_gain), 0, nullptr, Owner::Libcpg, kNone, kNone, Group::Controller,
     "foot placement: swing hip forward, knee extended by G x the speed beyond --place-speed"},
    {"--place-speed", "V", "place_speed_m_s", nullptr, "m/s", FieldKind::Real, OFF(place_speed),
     0, nullptr, Owner::Libcpg, kNone, kNone, Group::Controller,
     "hip speed over the stance foot above which foot placement acts"},
    {"--place-filter", "S", "place_filter_s", nullptr, "s", FieldKind::Real, OFF(place_filter),
     0, nullptr, Owner::Libcpg, kNone, kNone, Group::Controller,
     "time constant of foot placement's speed low-pass (0: none)"},
    {"--refractory", "S", "refractory_s", nullptr, "s", FieldKind::Real, OFF(refractory_s), 0,
     nullptr, Owner::Libcpg, kNone, kNone, Group::Controller,
     "ignore heel strikes closer than this to the previous"},
    {"--startup", "S", "startup_duration_s", nullptr, "s", FieldKind::Real, OFF(startup_duration),
     0, nullptr, Owner::Libcpg, kNone, kNone, Group::Controller, "start-up move (0: CPG at once)"},
    {"--knee-lift", "RAD", "startup_knee_lift_rad", nullptr, "rad", FieldKind::Real,
     OFF(startup_knee_lift), 0, nullptr, Owner::Libcpg, kNone, kNone, Group::Controller,
     "knee lift of the start-up move"},
    {"--startup-timeout", "S", "startup_timeout_s", nullptr, "s", FieldKind::Real,
     OFF(startup_timeout), 0, nullptr, Owner::Libcpg, kNone, kNone, Group::Controller,
     "CPG starts this long after the start-up move without a heel strike"},

    {"--torso", "locked|free", "torso", nullptr, "-", FieldKind::Choice, OFF(torso_locked), 0,
     kTorso, Owner::Sim, kNone, kNone, Group::Robot, "boom holds the torso pitch, or not"},
    {"--foot-radius", "M", "foot_radius_m", nullptr, "m", FieldKind::Real, OFF(foot_radius), 0,
     nullptr, Owner::Robot, kNone, kNone, Group::Robot, "round foot radius"},
    {"--friction", "MU", "friction", nullptr, "-", FieldKind::Real, OFF(friction), 0, nullptr,
     Owner::Robot, kNone, kNone, Group::Robot, "Coulomb coefficient, foot and ground"},
    {"--dt", "S", "dt_s", nullptr, "s", FieldKind::Real, OFF(dt), 0, nullptr, Owner::Sim, 1e-5,
     kInf, Group::Robot, "controller tick (at most libcpg's dt_max)"},
    {"--leg-scale", "S", "leg_scale", nullptr, "-", FieldKind::Real, OFF(leg_scale), 0, nullptr,
     Owner::Sim, 0.5, 2.0, Group::Robot,
     "leg lengths and COMs x S, leg masses x S, inertias x S^3, fall height x S"},
    {"--mass-scale", "S", "mass_scale", nullptr, "-", FieldKind::Real, OFF(mass_scale), 0,
     nullptr, Owner::Sim, 0.2, 5.0, Group::Robot, "every mass and inertia x S"},

    {"--encoder-offset", "H,K|LH,LK,RH,RK", "encoder_offset_rad", nullptr, "rad",
     FieldKind::Real4, OFF(encoder_offset), 0, nullptr, Owner::Sim, -0.5, 0.5, Group::Sensors,
     "added to the angle readings (calibration error): hip, knee of both legs, or each joint"},
    {"--angle-noise", "RAD", "angle_noise_rad", nullptr, "rad", FieldKind::Real,
     OFF(angle_noise), 0, nullptr, Owner::Sim, 0.0, 0.2, Group::Sensors,
     "standard deviation of Gaussian noise on each angle reading"},
    {"--velocity-noise", "RAD_S", "velocity_noise_rad_s", nullptr, "rad/s", FieldKind::Real,
     OFF(velocity_noise), 0, nullptr, Owner::Sim, 0.0, 20.0, Group::Sensors,
     "standard deviation of Gaussian noise on each speed reading"},
    {"--contact-miss", "P", "contact_miss", nullptr, "-", FieldKind::Real, OFF(contact_miss), 0,
     nullptr, Owner::Sim, 0.0, 1.0, Group::Sensors,
     "probability that a contact is not seen until the foot lifts"},
    {"--contact-chatter", "PER_S", "contact_chatter_per_s", nullptr, "1/s", FieldKind::Real,
     OFF(contact_chatter), 0, nullptr, Owner::Sim, 0.0, 1000.0, Group::Sensors,
     "rate of false 1-tick contacts of a foot in the air"},
    {"--contact-stuck", "P", "contact_stuck", nullptr, "-", FieldKind::Real, OFF(contact_stuck), 0,
     nullptr, Owner::Sim, 0.0, 1.0, Group::Sensors,
     "probability that a switch change is held back for --contact-stuck-time"},
    {"--contact-stuck-time", "S", "contact_stuck_s", nullptr, "s", FieldKind::Real,
     OFF(contact_stuck_s), 0, nullptr, Owner::Sim, 0.0, 10.0, Group::Sensors,
     "how long a stuck switch keeps its old reading"},
    {"--sensor-seed", "N", "sensor_seed", nullptr, "-", FieldKind::Unsigned, OFF(sensor_seed), 0,
     nullptr, Owner::Sim, 0.0, 4294967295.0, Group::Sensors, "seed of the noise and the faults"},

    {"--push", "NS", "push_impulse_Ns", nullptr, "N s", FieldKind::Real, OFF(push_impulse), 0,
     nullptr, Owner::Sim, -5.0, 5.0, Group::Disturbance,
     "horizontal impulse on the torso, + forward (0: none)"},
    {"--push-time", "S", "push_time_s", nullptr, "s", FieldKind::Real, OFF(push_time), 0, nullptr,
     Owner::Sim, 0.0, 1e6, Group::Disturbance, "time of the push (of a phase push: the earliest)"},
    {"--push-phase", "RAD", "push_phase_rad", nullptr, "rad", FieldKind::Real, OFF(push_phase), 0,
     nullptr, Owner::Sim, -1.0, 6.283185307, Group::Disturbance,
     "push when --push-leg's CPG phase crosses this after --push-time (< 0: at the time)"},
    {"--push-leg", "left|right", "push_leg", nullptr, "-", FieldKind::Choice, OFF(push_leg), 0,
     kLeg, Owner::Sim, kNone, kNone, Group::Disturbance, "leg whose phase times the push"},
    {"--terrain-at", "M", "terrain_at_m", nullptr, "m", FieldKind::Real, OFF(terrain_at), 0,
     nullptr, Owner::Sim, 0.05, 300.0, Group::Disturbance,
     "the ground is flat up to this x (the feet start at 0)"},
    {"--slope", "DEG", "slope_deg", nullptr, "deg", FieldKind::Real, OFF(slope), 0, nullptr,
     Owner::Sim, -20.0, 20.0, Group::Disturbance, "ground angle beyond --terrain-at, + uphill"},
    {"--step-height", "M", "step_height_m", nullptr, "m", FieldKind::Real, OFF(step_height), 0,
     nullptr, Owner::Sim, -0.1, 0.1, Group::Disturbance, "a step at --terrain-at, + up"},
    {"--rough", "M", "rough_height_m", nullptr, "m", FieldKind::Real, OFF(rough_height), 0,
     nullptr, Owner::Sim, 0.0, 0.05, Group::Disturbance,
     "rough ground beyond --terrain-at: vertex heights uniform in +-M"},
    {"--rough-segment", "M", "rough_segment_m", nullptr, "m", FieldKind::Real, OFF(rough_segment),
     0, nullptr, Owner::Sim, 0.01, 10.0, Group::Disturbance,
     "vertex spacing of the rough ground (linear between)"},
    {"--terrain-seed", "N", "terrain_seed", nullptr, "-", FieldKind::Unsigned, OFF(terrain_seed),
     0, nullptr, Owner::Sim, 0.0, 4294967295.0, Group::Disturbance, "seed of the rough ground"},

    {"--actuation", "motor|torque", "actuation", nullptr, "-", FieldKind::Choice, OFF(actuation), 0,
     kActuation, Owner::Sim, kNone, kNone, Group::Research,
     "joint motors, or equal and opposite body torques"},
    {"--torso-mass", "KG", "torso_mass_kg", nullptr, "kg", FieldKind::Real, OFF(torso_mass), 0,
     nullptr, Owner::Robot, kNone, kNone, Group::Research, "torso mass (Table I: 1.0)"},
    {"--torso-inertia", "KG_M2", "torso_inertia_kg_m2", nullptr, "kg m^2", FieldKind::Real,
     OFF(torso_inertia), 0, nullptr, Owner::Robot, kNone, kNone, Group::Research,
     "torso inertia about the hip (Table I: 4.33e-4)"},
    {"--boom-stiffness", "NM_PER_RAD", "boom_stiffness_Nm_per_rad", nullptr, "N m/rad",
     FieldKind::Real, OFF(boom_stiffness), 0, nullptr, Owner::Robot, kNone, kNone, Group::Research,
     "with --torso free: the boom's pitch spring, [0, 1e4] (0: none)"},
    {"--boom-damping", "NMS_PER_RAD", "boom_damping_Nms_per_rad", nullptr, "N m s/rad",
     FieldKind::Real, OFF(boom_damping), 0, nullptr, Owner::Robot, kNone, kNone, Group::Research,
     "with --torso free: the boom's pitch damper, [0, 10] (0: none)"},
    {"--thigh-com", "M", "thigh_com_m", nullptr, "m", FieldKind::Real, OFF(thigh_com), 0, nullptr,
     Owner::Robot, kNone, kNone, Group::Research, "thigh COM distance from the hip"},
    {"--scale", "UNITS_PER_M", "scale_units_per_m", nullptr, "-", FieldKind::Real, OFF(scale), 0,
     nullptr, Owner::Robot, kNone, kNone, Group::Research, "Box2D world units per metre"},
    {"--iterations", "V,P", "velocity_iterations", "position_iterations", "-", FieldKind::IntPair,
     OFF(velocity_iterations), OFF(position_iterations), nullptr, Owner::Robot, kNone, kNone,
     Group::Research, "Box2D velocity and position iterations"},
    {"--contact", "rigid|penalty", "contact", nullptr, "-", FieldKind::Choice, OFF(contact), 0,
     kContact, Owner::Sim, kNone, kNone, Group::Research,
     "Box2D rigid foot contact, or a spring-damper ground"},
    {"--substeps", "N", "substeps", nullptr, "-", FieldKind::Int, OFF(substeps), 0, nullptr,
     Owner::Robot, kNone, kNone, Group::Research,
     "Box2D steps per tick (0: 1 rigid, 8 penalty)"},
    {"--contact-k", "N_PER_M", "contact_k_N_per_m", nullptr, "N/m", FieldKind::Real, OFF(contact_k),
     0, nullptr, Owner::Robot, kNone, kNone, Group::Research, "penalty ground stiffness"},
    {"--contact-c", "NS_PER_M", "contact_c_Ns_per_m", nullptr, "N s/m", FieldKind::Real,
     OFF(contact_c), 0, nullptr, Owner::Robot, kNone, kNone, Group::Research,
     "penalty ground normal damping"},
    {"--contact-ct", "NS_PER_M", "contact_ct_Ns_per_m", nullptr, "N s/m", FieldKind::Real,
     OFF(contact_ct), 0, nullptr, Owner::Robot, kNone, kNone, Group::Research,
     "penalty ground tangential viscous coefficient"},
};
// clang-format on
#undef OFF
constexpr size_t kCount = sizeof kFields / sizeof kFields[0];

double &real(cpg_sim_config *c, size_t off)
{
    return *reinterpret_cast<double *>(reinterpret_cast<char *>(c) + off);
}
int &integer(cpg_sim_config *c, size_t off)
{
    return *reinterpret_cast<int *>(reinterpret_cast<char *>(c) + off);
}
double real(const cpg_sim_config &c, size_t off)
{
    return *reinterpret_cast<const double *>(reinterpret_cast<const char *>(&c) + off);
}
int integer(const cpg_sim_config &c, size_t off)
{
    return *reinterpret_cast<const int *>(reinterpret_cast<const char *>(&c) + off);
}
const double *reals(const cpg_sim_config &c, size_t off)
{
    return reinterpret_cast<const double *>(reinterpret_cast<const char *>(&c) + off);
}
unsigned uinteger(const cpg_sim_config &c, size_t off)
{
    return *reinterpret_cast<const unsigned *>(reinterpret_cast<const char *>(&c) + off);
}

bool parse_real(const char *s, double *out)
{
    char *end = nullptr;
    *out = std::strtod(s, &end);
    return end != s && *end == '\0';
}

// An integer in [lo, hi] written without fraction or exponent surprises ("2.5", "1e99").
bool parse_int(const char *s, double lo, double hi, double *out)
{
    return parse_real(s, out) && *out >= lo && *out <= hi && *out == std::floor(*out);
}

const char *choice_name(const ConfigField &f, int v)
{
    for (const FieldChoice *c = f.choices; c->name != nullptr; ++c)
        if (c->value == v)
            return c->name;
    return "?";
}

std::string choice_list(const ConfigField &f)
{
    std::string s;
    for (const FieldChoice *c = f.choices; c->name != nullptr; ++c)
        s += std::string(s.empty() ? "" : "|") + c->name;
    return s;
}

std::string default_text(const cpg_sim_config &c, const ConfigField &f)
{
    switch (f.kind)
    {
    case FieldKind::Real:
        return json_setting(real(c, f.offset));
    case FieldKind::Unsigned:
        return std::to_string(uinteger(c, f.offset));
    case FieldKind::Int:
        return std::to_string(integer(c, f.offset));
    case FieldKind::FlagOff:
        return integer(c, f.offset) ? "adapt" : "fixed";
    case FieldKind::Choice:
        return choice_name(f, integer(c, f.offset));
    case FieldKind::RealOrSym:
        return integer(c, f.offset2) ? "sym" : json_setting(real(c, f.offset));
    case FieldKind::IntPair:
        return std::to_string(integer(c, f.offset)) + "," + std::to_string(integer(c, f.offset2));
    case FieldKind::Real4:
    {
        std::string s;
        for (int j = 0; j < 4; ++j)
            s += (j ? "," : "") + json_setting(reals(c, f.offset)[j]);
        return s;
    }
    }
    return "";
}
} // namespace

const ConfigField *config_fields(size_t *count)
{
    *count = kCount;
    return kFields;
}

const ConfigField *config_find_option(const char *option)
{
    for (const ConfigField &f : kFields)
        if (std::strcmp(f.option, option) == 0)
            return &f;
    return nullptr;
}

std::string config_parse(cpg_sim_config *cfg, const ConfigField &f, const char *value)
{
    const std::string opt = f.option;
    double v = 0.0;
    switch (f.kind)
    {
    case FieldKind::FlagOff:
        integer(cfg, f.offset) = 0;
        return "";
    case FieldKind::Choice:
        for (const FieldChoice *c = f.choices; c->name != nullptr; ++c)
            if (std::strcmp(c->name, value) == 0)
            {
                integer(cfg, f.offset) = c->value;
                return "";
            }
        return opt + " " + choice_list(f) + ", got '" + value + "'";
    case FieldKind::RealOrSym:
        if (std::strcmp(value, "sym") == 0)
        {
            integer(cfg, f.offset2) = 1;
            return "";
        }
        if (!parse_real(value, &v))
            return opt + ": not a number or 'sym': '" + value + "'";
        real(cfg, f.offset) = v;
        integer(cfg, f.offset2) = 0;
        return "";
    case FieldKind::Real:
        if (!parse_real(value, &v))
            return opt + ": not a number: '" + value + "'";
        real(cfg, f.offset) = v;
        return "";
    case FieldKind::Unsigned:
        if (!parse_int(value, 0.0, 4294967295.0, &v))
            return opt + " needs an integer in 0..4294967295, got '" + value + "'";
        *reinterpret_cast<unsigned *>(reinterpret_cast<char *>(cfg) + f.offset) =
            static_cast<unsigned>(v);
        return "";
    case FieldKind::Int:
        if (!parse_int(value, -2147483648.0, 2147483647.0, &v))
            return opt + " needs an integer, got '" + value + "'";
        integer(cfg, f.offset) = static_cast<int>(v);
        return "";
    case FieldKind::Real4:
    {
        double r[4];
        int n = 0;
        std::string rest = value;
        while (n < 4)
        {
            const size_t comma = rest.find(',');
            if (!parse_real(rest.substr(0, comma).c_str(), &r[n]))
                break;
            ++n;
            if (comma == std::string::npos)
            {
                rest.clear();
                break;
            }
            rest = rest.substr(comma + 1);
        }
        if (!rest.empty() || (n != 2 && n != 4))
            return opt + " " + f.arg + " (2 or 4 numbers), got '" + value + "'";
        for (int j = 0; j < 4; ++j)
            (&real(cfg, f.offset))[j] = n == 2 ? r[j % 2] : r[j];
        return "";
    }
    case FieldKind::IntPair:
    {
        const char *comma = std::strchr(value, ',');
        double b = 0.0;
        if (comma == nullptr)
            return opt + " " + f.arg + ", got '" + value + "'";
        const std::string a(value, comma);
        if (!parse_int(a.c_str(), -2147483648.0, 2147483647.0, &v) ||
            !parse_int(comma + 1, -2147483648.0, 2147483647.0, &b))
            return opt + " " + f.arg + " (two integers), got '" + value + "'";
        integer(cfg, f.offset) = static_cast<int>(v);
        integer(cfg, f.offset2) = static_cast<int>(b);
        return "";
    }
    }
    return "";
}

std::string config_check(const cpg_sim_config &cfg)
{
    for (const ConfigField &f : kFields)
    {
        if (f.owner != Owner::Sim)
            continue;
        if (f.kind == FieldKind::Real || f.kind == FieldKind::Real4)
        {
            for (int j = 0; j < (f.kind == FieldKind::Real4 ? 4 : 1); ++j)
            {
                const double v = reals(cfg, f.offset)[j];
                if (!(std::isfinite(v) && v >= f.lo && v <= f.hi))
                {
                    char b[200];
                    std::snprintf(b, sizeof b, "config %s = %g: must be finite and in [%g, %g] %s",
                                  f.key, v, f.lo, f.hi, f.unit);
                    return b;
                }
            }
        }
        else if (f.kind == FieldKind::Choice)
        {
            const int v = integer(cfg, f.offset);
            if (std::string(choice_name(f, v)) == "?")
                return std::string("config ") + f.key + " = " + std::to_string(v) + ": must be " +
                       choice_list(f);
        }
    }
    return "";
}

std::string config_help(const cpg_sim_config &d)
{
    static const char *const groups[] = {
        "walk",
        "controller (passed to libcpg, which refuses bad values)",
        "robot",
        "sensors (calibration error, noise and contact faults; 0: the true values)",
        "disturbances (push, slope, step, rough ground; 0: none)",
        "research knobs (ablations and studies, not the product)"};
    std::string o;
    for (int g = 0; g < 6; ++g)
    {
        o += std::string("\n") + groups[g] + ":\n";
        for (const ConfigField &f : kFields)
        {
            if (static_cast<int>(f.group) != g)
                continue;
            char b[320];
            const std::string lhs = std::string(f.option) + (f.arg[0] ? " " : "") + f.arg;
            const std::string unit =
                std::strcmp(f.unit, "-") ? std::string(" [") + f.unit + "]" : "";
            std::snprintf(b, sizeof b, "  %-24s %s%s (default %s)\n", lhs.c_str(), f.help,
                          unit.c_str(), default_text(d, f).c_str());
            o += b;
        }
    }
    return o;
}

std::string config_params_json(const cpg_sim_config &c)
{
    std::string o;
    auto add = [&o](const char *key, const std::string &v)
    { o += std::string(o.empty() ? "" : ", ") + "\"" + key + "\": " + v; };
    for (const ConfigField &f : kFields)
        switch (f.kind)
        {
        case FieldKind::Real:
            add(f.key, json_setting(real(c, f.offset)));
            break;
        case FieldKind::Unsigned:
            add(f.key, std::to_string(uinteger(c, f.offset)));
            break;
        case FieldKind::Int:
            add(f.key, std::to_string(integer(c, f.offset)));
            break;
        case FieldKind::FlagOff:
            add(f.key, integer(c, f.offset) ? "true" : "false");
            break;
        case FieldKind::Choice:
            add(f.key, json_string(choice_name(f, integer(c, f.offset))));
            break;
        case FieldKind::RealOrSym: // "sym" resolves to a computed value, not a float setting
            add(f.key, integer(c, f.offset2) ? json_number(real(c, f.offset))
                                             : json_setting(real(c, f.offset)));
            add(f.key2, integer(c, f.offset2) ? "true" : "false");
            break;
        case FieldKind::IntPair:
            add(f.key, std::to_string(integer(c, f.offset)));
            add(f.key2, std::to_string(integer(c, f.offset2)));
            break;
        case FieldKind::Real4:
        {
            std::string l = "[";
            for (int j = 0; j < 4; ++j)
                l += (j ? ", " : "") + json_setting(reals(c, f.offset)[j]);
            add(f.key, l + "]");
            break;
        }
        }
    return o;
}

} // namespace cpgsim
