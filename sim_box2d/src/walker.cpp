// SPDX-License-Identifier: Apache-2.0
#include "walker.hpp"

#include "config_table.hpp"
#include "controller_def.hpp"
#include "json.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <random>
#include <stdexcept>

namespace cpgsim
{

namespace
{
constexpr int kPenaltySubsteps = 8;   // automatic substeps of the penalty ground (README)
constexpr size_t kSpeedSamples = 101; // hip x samples speed_recent uses (10 s at 0.1 s)

cpg_scalar S(double v)
{
    return cpg_from_float(static_cast<float>(v));
}
double D(cpg_scalar v)
{
    return static_cast<double>(cpg_to_float(v));
}

// Peak-to-peak range of the controller's hip pattern over one cycle at r = 1 [rad]:
// libcpg's own DMP run from its limit-cycle state at phase 0, 1000 steps per cycle (the
// cycle's shape in phase does not depend on omega; the system is linear in r).
double hip_range_at_r1(const cpg_controller &ctl)
{
    constexpr size_t kSteps = 1000;
    cpg_osc_def od = cpg_osc_default_def();
    od.omega = S(2.0 * M_PI); // 1 s per cycle
    od.r0 = ctl.gait.osc[CPG_JOINT_L_HIP].r0;
    od.r_init = od.r0;
    od.phi0 = S(0.0);
    cpg_osc osc;
    cpg_dmp dmp = ctl.dmp[CPG_JOINT_L_HIP];
    std::vector<cpg_scalar> y(kSteps);
    if (cpg_osc_init(&osc, &od) != CPG_OK ||
        cpg_dmp_set_state(&dmp, ctl.cycle_y[CPG_TYPE_HIP][0], ctl.cycle_z[CPG_TYPE_HIP][0]) !=
            CPG_OK ||
        cpg_dmp_run(&dmp, &osc, S(1.0 / kSteps), kSteps, y.data(), nullptr, nullptr) != CPG_OK ||
        !(D(od.r0) > 0.0))
        return NAN;
    const auto mm = std::minmax_element(y.begin(), y.end());
    return (D(*mm.second) - D(*mm.first)) / D(od.r0);
}

BipedParams biped_params(const cpg_sim_config &c)
{
    BipedParams p;
    // Longer legs of the same cross-section: mass ~ s, inertia about the COM ~ m l^2 ~ s^3.
    const double s = c.leg_scale, k = c.mass_scale;
    p.l_thigh *= s;
    p.l_shank *= s;
    p.c_shank *= s;
    p.m_thigh *= s * k;
    p.m_shank *= s * k;
    p.I_thigh *= s * s * s * k;
    p.I_shank *= s * s * s * k;
    p.m_torso = c.torso_mass * k;
    p.I_torso = c.torso_inertia * k;
    p.boom_k = c.boom_stiffness;
    p.boom_d = c.boom_damping;
    p.c_thigh = c.thigh_com * s;
    p.foot_radius = c.foot_radius;
    p.friction = c.friction;
    p.scale = c.scale;
    p.torso_locked = c.torso_locked != 0;
    p.use_motors = c.actuation == CPG_SIM_ACT_MOTOR;
    p.velocity_iterations = c.velocity_iterations;
    p.position_iterations = c.position_iterations;
    p.dt = c.dt;
    p.penalty = c.contact == CPG_SIM_CONTACT_PENALTY;
    // the penalty ground needs substeps: at 1 ms its damping on the 0.05 kg shank is unstable
    p.substeps = c.substeps > 0 ? c.substeps : (p.penalty ? kPenaltySubsteps : 1);
    p.contact_k = c.contact_k;
    p.contact_c = c.contact_c;
    p.contact_ct = c.contact_ct;
    return p;
}

TerrainParams terrain_params(const cpg_sim_config &c)
{
    TerrainParams t;
    t.at = c.terrain_at;
    t.slope_deg = c.slope;
    t.step_height = c.step_height;
    t.rough_height = c.rough_height;
    t.rough_segment = c.rough_segment;
    t.seed = c.terrain_seed;
    return t;
}

SensorParams sensor_params(const cpg_sim_config &c)
{
    SensorParams s;
    for (size_t j = 0; j < 4; ++j)
        s.encoder_offset[j] = c.encoder_offset[j];
    s.angle_noise = c.angle_noise;
    s.velocity_noise = c.velocity_noise;
    s.contact_miss = c.contact_miss;
    s.contact_chatter = c.contact_chatter;
    s.contact_stuck = c.contact_stuck;
    s.contact_stuck_s = c.contact_stuck_s;
    s.seed = c.sensor_seed;
    return s;
}

// The joints and contacts both state views report (cpg_sim_state, cpg_sim_full_state).
template <class State>
void fill_joints(State *s, const Biped &biped, const std::array<double, 4> &tau)
{
    const auto q = biped.joint_angles();
    const auto qd = biped.joint_speeds();
    const auto c = biped.foot_contacts();
    for (size_t j = 0; j < 4; ++j)
    {
        s->q[j] = q[j];
        s->qd[j] = qd[j];
        s->torque[j] = tau[j];
    }
    s->contact[0] = c[0];
    s->contact[1] = c[1];
}
} // namespace

Walker::Walker(const cpg_sim_config &cfg) : cfg_(cfg)
{
    const std::string bad = config_check(cfg);
    if (!bad.empty())
        throw std::invalid_argument(bad);
    bp_ = biped_params(cfg);
    cfg_.substeps = bp_.substeps;
    terrain_ = std::make_unique<Terrain>(terrain_params(cfg), ground_begin(), ground_end());
    if (!terrain_->flat())
    {
        bp_.ground_x = terrain_->xs();
        bp_.ground_y = terrain_->ys();
    }
    pendulum_omega_ = kPendulumOmega / std::sqrt(cfg.leg_scale);
    fall_height_ = cfg.fall_hip_height * cfg.leg_scale;
    double hip = cfg.init_hip, knee = cfg.init_knee;
    if (cfg.seed != 0)
    {
        // deterministic perturbation of the common standing posture
        std::mt19937 rng(cfg.seed);
        std::uniform_real_distribution<double> u(-cfg.init_noise, cfg.init_noise);
        hip += u(rng);
        knee = std::max(0.0, knee + u(rng));
    }
    posture_ = {hip, knee};
    biped_ = std::make_unique<Biped>(bp_, hip, knee);
    sensors_ = std::make_unique<Sensors>(sensor_params(cfg), cfg.dt);
    const bool given = cfg.model_file != nullptr && cfg.model_file[0] != '\0';
    model_ = read_model(given ? cfg.model_file : cpg_sim_default_model_path());
    cfg_.model_file = nullptr;
    cfg_.log_path = nullptr;
    init_controller();
    omega_hat_ = cfg.omega0;
    mode_ = ctl_.mode;
    phi_ = {D(ctl_.gait.osc[CPG_JOINT_L_HIP].phi), D(ctl_.gait.osc[CPG_JOINT_R_HIP].phi)};
    x0_ = biped_->hip_x();
    log_ = std::make_unique<Log>(cfg.log != 0, cfg.log_path ? cfg.log_path : "");
    streamed_ = cfg.log_path != nullptr && cfg.log_path[0] != '\0';
}

// What the constructor leaves, without reading the model again or re-running the
// controller's limit-cycle pre-run (cpg_controller_reset: the post-init state): a new robot
// in the posture built, new sensors (their random streams restart), every record cleared.
bool Walker::reset()
{
    if (streamed_)
        return false;
    biped_ = std::make_unique<Biped>(bp_, posture_[0], posture_[1]);
    sensors_ = std::make_unique<Sensors>(sensor_params(cfg_), cfg_.dt);
    cpg_controller_reset(&ctl_);
    omega_hat_ = cfg_.omega0;
    mode_ = ctl_.mode;
    phi_ = {D(ctl_.gait.osc[CPG_JOINT_L_HIP].phi), D(ctl_.gait.osc[CPG_JOINT_R_HIP].phi)};
    x0_ = biped_->hip_x();
    log_ = std::make_unique<Log>(cfg_.log != 0, "");
    push_t_ = -1.0;
    push_phi_ = 0.0;
    phi_prev_ = 0.0;
    terrain_reached_t_ = -1.0;
    tick_ = 0;
    fell_ = false;
    fall_time_ = -1.0;
    fall_reason_.clear();
    cpg_error_ = 0;
    tau_ = {};
    torques_ = TorqueStats();
    slip_ = SlipTracker();
    late_ = LateSwing();
    stance_ = -1;
    steps_ = 0;
    events_.clear();
    x_hist_.clear();
    wall_s_ = 0.0;
    cpu_s_ = 0.0;
    pending_ = false;
    pending_out_ = cpg_output{};
    pending_tau_ = {};
    cpg_ticks_ = 0;
    impulses_.clear();
    forced_ = false;
    force_ticks_ = 0;
    return true;
}

void Walker::init_controller()
{
    check_representable(cfg_, model_);
    def_ = controller_def(cfg_, model_, &weights_);
    if (!(cfg_.dt <= D(def_.dt_max)))
        throw std::invalid_argument("config dt_s = " + json_setting(cfg_.dt) +
                                    ": must be at most libcpg's dt_max " +
                                    json_setting(D(def_.dt_max)) + " s");
    storage_.resize(cpg_controller_storage_len(def_.lwr.n_basis, false));
    cpg_status s = cpg_controller_init(&ctl_, &def_, storage_.data(), storage_.size());
    r0_ = cfg_.r0;
    if (s == CPG_OK && cfg_.hip_range > 0.0)
    {
        // Demonstrators differ in stride (a 3 % smaller hip range moved the walking frequency
        // by 27 % before the retraction, sim_box2d/README.md): the robot's stride is the
        // robot's setting, the demonstration gives the shape, as y_m gives the offset.
        if (!(cfg_.r0 > 0.0))
            throw std::invalid_argument("config r0 = " + json_setting(cfg_.r0) +
                                        ": must be > 0 with hip_range_rad (or give --hip-range 0)");
        learned_hip_range_ = hip_range_at_r1(ctl_);
        if (!(learned_hip_range_ > 1e-3))
            throw ModelError("the model '" + model_.file + "' has a hip range of " +
                             json_number(learned_hip_range_) +
                             " rad: too small to scale to hip_range_rad (give --hip-range 0)");
        r0_ = cfg_.r0 * cfg_.hip_range / learned_hip_range_;
        def_.gait.r0 = S(r0_);
        s = cpg_controller_init(&ctl_, &def_, storage_.data(), storage_.size());
    }
    if (s == CPG_OK && cfg_.y_m_hip_symmetric)
    {
        // The human hip pattern is asymmetric (about +10 deg at heel strike, -20 deg at
        // toe-off at r0 0.7): a level torso would put the trailing leg further back than
        // the leading leg forward. y_m shifts the limit cycle exactly (eqs 4-5 are linear
        // in y - y_m), so centre the heel-strike posture: y(0) + y(pi) = 0.
        const double c0 = D(ctl_.cycle_y[CPG_TYPE_HIP][0]), c1 = D(ctl_.cycle_y[CPG_TYPE_HIP][1]);
        cfg_.y_m_hip = cfg_.y_m_hip - 0.5 * (c0 + c1);
        def_.dmp[CPG_TYPE_HIP].y_m = S(cfg_.y_m_hip);
        s = cpg_controller_init(&ctl_, &def_, storage_.data(), storage_.size());
    }
    if (s != CPG_OK)
        refused_by_libcpg(cfg_, model_, s); // throws, naming the field libcpg refuses
}

int Walker::step(long n)
{
    if (n < 0 || n > kMaxTicks - tick_)
        return CPG_SIM_ERR_ARG;
    if (cpg_error_ != 0)
        return CPG_SIM_ERR_CPG;
    if (fell_)
        return CPG_SIM_FELL;
    const auto w0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    int rc = CPG_SIM_OK;
    for (long i = 0; i < n && rc == CPG_SIM_OK; ++i)
        rc = tick();
    wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    cpu_s_ += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    return rc;
}

int Walker::step_torques(const std::array<double, 4> &tau, long n, bool residual)
{
    if (n < 0 || n > kMaxTicks - tick_)
        return CPG_SIM_ERR_ARG;
    if (residual && cpg_error_ != 0)
        return CPG_SIM_ERR_CPG;
    if (fell_)
        return CPG_SIM_FELL;
    const auto w0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    int rc = CPG_SIM_OK;
    for (long i = 0; i < n && rc == CPG_SIM_OK; ++i)
    {
        if (!residual)
        {
            rc = advance(tau);
            continue;
        }
        std::array<double, 4> t;
        rc = control(&t);
        if (rc != CPG_SIM_OK)
            break;
        for (size_t j = 0; j < 4; ++j)
            if (tau[j] != 0.0) // adding +0 would turn a -0 torque into +0 in the log
                t[j] += tau[j];
        rc = advance(t);
    }
    wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    cpu_s_ += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    return rc;
}

// One 1 ms tick of the walk: libcpg's controller, then the plant with its torques.
int Walker::tick()
{
    std::array<double, 4> tau;
    const int rc = control(&tau);
    return rc != CPG_SIM_OK ? rc : advance(tau);
}

// Sensors -> libcpg -> torques (clamped), kept for the plant's next tick.
int Walker::control(std::array<double, 4> *tau)
{
    if (cpg_error_ != 0)
        return CPG_SIM_ERR_CPG;
    if (fell_)
        return CPG_SIM_FELL;
    if (!pending_)
    {
        const auto q = biped_->joint_angles();
        const auto qd = biped_->joint_speeds();
        const auto c = biped_->foot_contacts();
        const std::array<bool, 2> contact = {c[0], c[1]};
        // the controller reads the sensors (offset, noise, faults); the log and metrics the
        // truth
        std::array<double, 4> q_read, qd_read;
        sensors_->joints(q, qd, &q_read, &qd_read);
        const std::array<bool, 2> switches = sensors_->contacts(tick_, contact);
        cpg_sensors sn;
        for (size_t j = 0; j < 4; ++j)
        {
            sn.q[j] = S(q_read[j]);
            sn.qd[j] = S(qd_read[j]);
        }
        sn.contact[0] = switches[0];
        sn.contact[1] = switches[1];
        const cpg_status s = cpg_controller_tick(&ctl_, &sn, S(cfg_.dt), &pending_out_);
        if (s != CPG_OK)
        {
            cpg_error_ = s;
            return CPG_SIM_ERR_CPG;
        }
        for (size_t j = 0; j < 4; ++j)
            pending_tau_[j] =
                std::max(-cfg_.tau_max, std::min(cfg_.tau_max, D(pending_out_.torque[j])));
        pending_ = true;
        ++cpg_ticks_;
    }
    *tau = pending_tau_;
    return CPG_SIM_OK;
}

// One tick of the plant: metrics and log of the state before it -> Box2D step -> fall test.
int Walker::advance(const std::array<double, 4> &tau)
{
    const auto q = biped_->joint_angles();
    const auto qd = biped_->joint_speeds();
    const auto c = biped_->foot_contacts();
    const std::array<bool, 2> contact = {c[0], c[1]};
    const cpg_output *out = pending_ ? &pending_out_ : nullptr;
    record(tau, out, qd, contact);
    if (out != nullptr && out->heel_strike != CPG_LEG_NONE)
        heel_strike(*out);
    if (log_->wanted())
        log_row(out, q, qd, contact);
    if (tick_ % 100 == 0)
    {
        x_hist_.push_back(biped_->hip_x());
        if (x_hist_.size() > kSpeedSamples) // only the last 10 s are used: memory stays flat
            x_hist_.erase(x_hist_.begin());
    }
    if (cfg_.push_impulse != 0.0)
        push(out);
    if (terrain_reached_t_ < 0.0 && !terrain_->flat() &&
        std::max(biped_->foot_x(0), biped_->foot_x(1)) >= cfg_.terrain_at)
        terrain_reached_t_ = static_cast<double>(tick_) * cfg_.dt;
    pending_ = false;
    force_ticks_ += forced_ ? 1 : 0;
    forced_ = false;
    biped_->set_torques(tau_);
    biped_->step();
    ++tick_;
    check_fall();
    return fell_ ? CPG_SIM_FELL : CPG_SIM_OK;
}

// The tick's torques (clamped: an outside controller's, or again libcpg's, so a def change
// cannot exceed the limit), their statistics, and the stance foot's slip.
void Walker::record(const std::array<double, 4> &tau, const cpg_output *out,
                    const std::array<double, 4> &qd, const std::array<bool, 2> &contact)
{
    for (size_t j = 0; j < 4; ++j)
        tau_[j] = std::max(-cfg_.tau_max, std::min(cfg_.tau_max, tau[j]));
    torques_.add(tau_, qd, cfg_.tau_max, cfg_.dt);
    late_.add(tick_, std::fabs(tau_[1]), std::fabs(tau_[3]));
    if (out != nullptr)
    {
        omega_hat_ = D(out->omega_hat);
        mode_ = out->mode;
        phi_ = {D(out->phi[CPG_JOINT_L_HIP]), D(out->phi[CPG_JOINT_R_HIP])};
    }
    if (stance_ >= 0)
        slip_.add(contact[static_cast<size_t>(stance_)],
                  biped_->foot_x(stance_) + bp_.foot_radius * biped_->shank_angle(stance_));
}

void Walker::heel_strike(const cpg_output &out)
{
    const int leg = out.heel_strike;
    StepEvent e;
    e.t = static_cast<double>(tick_) * cfg_.dt;
    e.leg = leg;
    e.t_step = D(out.t_step);
    e.omega_hat = omega_hat_;
    e.phi_before = D(out.phi_before);
    e.length = biped_->foot_x(leg) - biped_->foot_x(1 - leg);
    e.slip = slip_.slip();
    e.shift = slip_.shift();
    e.knee_late_swing = late_.mean(leg, tick_, e.t_step, cfg_.dt);
    events_.push_back(e);
    steps_ = static_cast<int>(out.steps);
    stance_ = leg;
    slip_.start_step();
}

void Walker::log_row(const cpg_output *o, const std::array<double, 4> &q,
                     const std::array<double, 4> &qd, const std::array<bool, 2> &contact)
{
    const Biped &b = *biped_;
    // without a controller tick this tick (an outside controller's torques) its columns are
    // NaN, its heel strike none and its mode -1
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const cpg_output none{};
    const cpg_output &out = o != nullptr ? *o : none;
    auto C = [o, nan](cpg_scalar v) { return o != nullptr ? D(v) : nan; };
    const double row[] = {
        static_cast<double>(tick_) * cfg_.dt,
        q[0],
        q[1],
        q[2],
        q[3],
        qd[0],
        qd[1],
        qd[2],
        qd[3],
        C(out.q_des[0]),
        C(out.q_des[1]),
        C(out.q_des[2]),
        C(out.q_des[3]),
        C(out.qd_des[0]),
        C(out.qd_des[1]),
        C(out.qd_des[2]),
        C(out.qd_des[3]),
        tau_[0],
        tau_[1],
        tau_[2],
        tau_[3],
        C(out.phi[0]),
        C(out.phi[2]),
        o != nullptr ? omega_hat_ : nan,
        contact[0] ? 1.0 : 0.0,
        contact[1] ? 1.0 : 0.0,
        o != nullptr ? static_cast<double>(out.heel_strike) : static_cast<double>(CPG_LEG_NONE),
        o != nullptr ? static_cast<double>(out.mode) : -1.0,
        b.hip_x(),
        b.hip_y(),
        b.hip_vx(),
        b.torso_angle(),
        b.knee_x(0),
        b.knee_y(0),
        b.knee_x(1),
        b.knee_y(1),
        b.foot_x(0),
        b.foot_y(0),
        b.foot_x(1),
        b.foot_y(1),
    };
    static_assert(sizeof row / sizeof row[0] == 40, "log row and kLogColumns");
    log_->add(row);
}

std::vector<double> Walker::pattern(size_t n) const
{
    std::vector<double> out;
    if (n == 0)
        return out;
    // a second controller on the same def, CPG on from the first tick (DMPs on their
    // limit cycle), one period of n ticks at 1 rad/s, feet never touching
    cpg_controller_def d = def_;
    d.startup_duration = S(0.0);
    d.gait.adapt = false;
    d.gait.omega0 = S(1.0);
    d.dt_max = S(7.0);
    d.phase_coupling = S(0.0); // the pattern itself (feet never touch: no stance leg anyway)
    std::vector<cpg_scalar> st(storage_.size());
    cpg_controller c;
    if (cpg_controller_init(&c, &d, st.data(), st.size()) != CPG_OK)
        return out;
    cpg_sensors sn{};
    const cpg_scalar dt = S(2.0 * 3.14159265358979323846 / static_cast<double>(n));
    cpg_output o;
    for (size_t i = 0; i < n; ++i)
    {
        if (cpg_controller_tick(&c, &sn, dt, &o) != CPG_OK)
            return std::vector<double>();
        for (int j = 0; j < 4; ++j)
            out.push_back(D(o.q_des[j]));
    }
    return out;
}

// The push, once: at push_time, or at the first crossing of push_phase by push_leg's CPG
// phase after it (a wrap 2 pi -> 0 crosses; a phase reset backwards does not). A phase
// push waits for ticks of the controller (out); the impulse goes through the same call as
// cpg_sim_apply_impulse.
void Walker::push(const cpg_output *out)
{
    if (out == nullptr && cfg_.push_phase >= 0.0)
        return;
    const double t = static_cast<double>(tick_) * cfg_.dt;
    const double phi = out != nullptr ? D(out->phi[cfg_.push_leg == CPG_LEG_LEFT ? 0 : 2])
                                      : std::numeric_limits<double>::quiet_NaN();
    const double prev = phi_prev_;
    phi_prev_ = phi;
    if (push_t_ >= 0.0 || t + 0.5 * cfg_.dt < cfg_.push_time)
        return;
    if (cfg_.push_phase >= 0.0 && tick_ > 0)
    {
        const double target = cfg_.push_phase;
        const bool wrapped = prev - phi > 3.14159265358979323846;
        const bool crossed = wrapped ? (target > prev || target <= phi)
                                     : (phi >= prev && prev < target && target <= phi);
        if (!crossed)
            return;
    }
    else if (cfg_.push_phase >= 0.0)
        return;
    biped_->apply_impulse(CPG_SIM_BODY_TORSO, cfg_.push_impulse, 0.0, nullptr);
    push_t_ = t;
    push_phi_ = phi;
}

void Walker::check_fall()
{
    // the hip height above the ground under it (the ground is y = 0 unless terrain is set)
    const double h = biped_->hip_y() - terrain_->height(biped_->hip_x());
    if (h < fall_height_)
        fall_reason_ = "hip below " + json_number(fall_height_) + " m";
    else if (biped_->non_foot_contact())
        fall_reason_ = "a non-foot shape touched the ground";
    else if (!cfg_.torso_locked && std::fabs(biped_->torso_angle()) > 1.0)
        fall_reason_ = "torso pitch beyond 1 rad";
    else
        return;
    fell_ = true;
    fall_time_ = static_cast<double>(tick_) * cfg_.dt;
}

void Walker::state(cpg_sim_state *s) const
{
    s->t = static_cast<double>(tick_) * cfg_.dt;
    fill_joints(s, *biped_, tau_);
    s->hip_x = biped_->hip_x();
    s->hip_y = biped_->hip_y();
    s->omega_hat = omega_hat_;
    s->steps = steps_;
    s->mode = mode_;
    s->fell = fell_;
}

int Walker::modulate(double omega_hat, double r0, double y_m_hip, double y_m_knee)
{
    if (!(std::isfinite(omega_hat) && std::isfinite(r0) && std::isfinite(y_m_hip) &&
          std::isfinite(y_m_knee)))
        return CPG_SIM_ERR_ARG;
    // into copies through libcpg's own setters (they check the ranges), committed together
    cpg_gait g = ctl_.gait;
    std::array<cpg_dmp, CPG_JOINT_COUNT> d;
    bool ok = cpg_gait_set_omega(&g, S(omega_hat)) == CPG_OK;
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
    {
        const bool hip = j == CPG_JOINT_L_HIP || j == CPG_JOINT_R_HIP;
        d[static_cast<size_t>(j)] = ctl_.dmp[j];
        ok = ok && cpg_osc_set_r0(&g.osc[j], S(r0)) == CPG_OK;
        ok = ok &&
             cpg_dmp_set_offset(&d[static_cast<size_t>(j)], S(hip ? y_m_hip : y_m_knee)) == CPG_OK;
    }
    if (!ok)
        return CPG_SIM_ERR_ARG;
    ctl_.gait = g;
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        ctl_.dmp[j] = d[static_cast<size_t>(j)];
    omega_hat_ = D(ctl_.gait.omega_hat);
    return CPG_SIM_OK;
}

std::array<double, 3> Walker::pattern_params() const
{
    return {r0_, cfg_.y_m_hip, cfg_.y_m_knee};
}

void Walker::full_state(cpg_sim_full_state *s) const
{
    s->t = static_cast<double>(tick_) * cfg_.dt;
    for (int i = 0; i < kLinks; ++i)
    {
        const LinkState l = biped_->link_state(i);
        s->body[i] = cpg_sim_body_state{l.x, l.y, l.angle, l.vx, l.vy, l.omega};
    }
    fill_joints(s, *biped_, tau_);
    s->hip_height = biped_->hip_y() - terrain_->height(biped_->hip_x());
    for (int leg = 0; leg < 2; ++leg)
    {
        s->foot[2 * leg] = biped_->foot_x(leg);
        s->foot[2 * leg + 1] = biped_->foot_y(leg);
    }
    s->phi[0] = phi_[0];
    s->phi[1] = phi_[1];
    s->omega_hat = omega_hat_;
    s->energy = torques_.energy();
    s->cpg_ticks = static_cast<int>(std::min<long>(cpg_ticks_, 2147483647L));
    s->fell = fell_;
}

std::string Walker::set_state(const cpg_sim_full_state &s)
{
    constexpr double kJoinTol = 0.002, kLimitTol = 0.05, kVmax = 100.0, kWmax = 1000.0;
    constexpr double kYmax = 10.0;
    std::array<LinkState, kLinks> ls;
    const char *names[kLinks] = {"torso", "l_thigh", "l_shank", "r_thigh", "r_shank"};
    for (int i = 0; i < kLinks; ++i)
    {
        const cpg_sim_body_state &b = s.body[i];
        const std::string n = std::string("body[") + std::to_string(i) + "] (" + names[i] + ")";
        if (!(std::isfinite(b.x) && std::isfinite(b.y) && std::isfinite(b.angle) &&
              std::isfinite(b.vx) && std::isfinite(b.vy) && std::isfinite(b.omega)))
            return n + ": every value must be finite";
        if (!(b.x >= ground_begin() && b.x <= ground_end() && std::fabs(b.y) <= kYmax))
            return n + ": x must be within the ground [" + json_number(ground_begin()) + ", " +
                   json_number(ground_end()) + "] m and |y| <= 10 m";
        if (!(std::hypot(b.vx, b.vy) <= kVmax && std::fabs(b.omega) <= kWmax))
            return n + ": speed must be <= 100 m/s and |omega| <= 1000 rad/s";
        ls[static_cast<size_t>(i)] = LinkState{b.x, b.y, b.angle, b.vx, b.vy, b.omega};
    }
    if (cfg_.torso_locked &&
        (std::fabs(s.body[0].angle - biped_->torso_angle()) > 1e-9 || s.body[0].omega != 0.0))
        return "body[0] (torso): with the torso locked its angle must stay " +
               json_number(biped_->torso_angle()) + " rad and its omega 0 rad/s";
    for (int leg = 0; leg < 2; ++leg)
    {
        const cpg_sim_body_state &torso = s.body[0], &th = s.body[1 + 2 * leg],
                                 &sh = s.body[2 + 2 * leg];
        const std::string side = leg == 0 ? "left" : "right";
        // the knee: the thigh's point l_thigh down its axis
        const double kx = th.x + bp_.l_thigh * std::sin(th.angle);
        const double ky = th.y - bp_.l_thigh * std::cos(th.angle);
        if (std::hypot(th.x - torso.x, th.y - torso.y) > kJoinTol ||
            std::hypot(sh.x - kx, sh.y - ky) > kJoinTol)
            return side + " leg: the links must be joined (thigh origin at the torso's, shank "
                          "origin at the thigh's knee, within 2 mm)";
        const double qh = torso.angle - th.angle, qk = th.angle - sh.angle;
        if (!(qh >= bp_.hip_lower - kLimitTol && qh <= bp_.hip_upper + kLimitTol &&
              qk >= bp_.knee_lower - kLimitTol && qk <= bp_.knee_upper + kLimitTol))
            return side + " leg: hip q " + json_number(qh) + " and knee q " + json_number(qk) +
                   " rad must be within the joint limits (+-0.05 rad)";
    }
    biped_->set_link_states(ls);
    fell_ = false;
    fall_time_ = -1.0;
    fall_reason_.clear();
    check_fall();
    return "";
}

void Walker::apply_impulse(int body, double jx, double jy, const double *point)
{
    biped_->apply_impulse(body, jx, jy, point);
    impulses_.push_back(ExternalImpulse{static_cast<double>(tick_) * cfg_.dt, body, jx, jy});
}

void Walker::apply_force(int body, double fx, double fy, const double *point)
{
    biped_->apply_force(body, fx, fy, point);
    forced_ = true;
}

} // namespace cpgsim
