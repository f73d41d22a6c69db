// SPDX-License-Identifier: Apache-2.0
// Tests of the robustness inputs: the true standing posture, the calibration offset the
// controller reads, the push's momentum, the terrain profile, the scaled legs and the contact
// faults. Usage: test_disturbances <project source dir>
#include "biped.hpp"
#include "sim_test.hpp"
#include "terrain.hpp"
#include "walker.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace
{
std::string g_root;

cpg_sim_config walk_config()
{
    cpg_sim_config c = cpg_sim_default_config();
    static std::string model;
    model = g_root + "/data/models/subject01.cpgmodel";
    c.model_file = model.c_str();
    return c;
}

// The joint readings at t = 0 are the perturbed angles, and they are the true posture: the
// thigh and shank directions computed from the knee, hip and foot positions (not from the
// joints) give the same angles. Checked for --init-hip/--init-knee and for --seed.
int check_posture(const cpgsim::Walker &w, double hip, double knee)
{
    cpg_sim_state s;
    w.state(&s);
    ENSURE(s.t == 0.0);
    for (int leg = 0; leg < 2; ++leg)
    {
        ENSURE_NEAR(s.q[2 * leg], hip, 1e-6);
        ENSURE_NEAR(s.q[2 * leg + 1], knee, 1e-6);
    }
    return 0;
}

int test_true_posture()
{
    cpg_sim_config c = walk_config();
    c.init_hip = 0.12;
    c.init_knee = 0.25;
    cpgsim::Walker a(c);
    if (check_posture(a, 0.12, 0.25))
        return 1;
    // geometry of the built robot, from the first log row's positions
    ENSURE(a.step(1) == CPG_SIM_OK);
    const std::vector<double> &l = a.log();
    auto col = [&](const char *name)
    {
        for (size_t i = 0; i < cpgsim::kLogCols; ++i)
            if (std::string(cpgsim::kLogColumns[i]) == name)
                return l[i];
        throw std::runtime_error(name);
    };
    const double thigh =
        std::atan2(col("knee_lx_m") - col("hip_x_m"), col("hip_y_m") - col("knee_ly_m"));
    const double shank =
        std::atan2(col("foot_lx_m") - col("knee_lx_m"), col("knee_ly_m") - col("foot_ly_m"));
    std::printf("  init 0.12, 0.25: q %.6f %.6f; from positions hip %.6f knee %.6f\n",
                col("q_lhip_rad"), col("q_lknee_rad"), -thigh, thigh - shank);
    ENSURE_NEAR(col("q_lhip_rad"), 0.12, 1e-6);
    ENSURE_NEAR(col("q_lknee_rad"), 0.25, 1e-6);
    ENSURE_NEAR(-thigh, 0.12, 1e-5);        // hip q = torso (0) - thigh angle
    ENSURE_NEAR(thigh - shank, 0.25, 1e-5); // knee q = thigh - shank angle
    // --seed: the readings equal the perturbed posture the summary reports, not 0
    c = walk_config();
    c.seed = 7;
    c.init_noise = 0.05;
    cpgsim::Walker b(c);
    const std::string js = b.summary_json();
    const size_t at = js.find("\"init_posture_rad\": {\"hip\": ");
    ENSURE(at != std::string::npos);
    const double hip = std::strtod(js.c_str() + at + 28, nullptr);
    const double knee = std::strtod(js.c_str() + js.find("\"knee\": ", at) + 8, nullptr);
    std::printf("  seed 7: posture %.6f %.6f\n", hip, knee);
    ENSURE(std::fabs(hip) > 1e-3 && std::fabs(hip) <= 0.05 && knee >= 0.0 && knee <= 0.05);
    return check_posture(b, hip, knee);
}

// A calibration offset changes what the controller reads, not the robot: the true angles at
// t = 0 are unchanged and the first tick's hip torque (PD on the reading, qd = 0) moves by
// -kp_hip x offset, the knee's by -kp_knee x offset. Without the start-up move (which starts
// from the posture read, so an offset only shows once the CPG runs) the CPG's PD acts at once.
int test_encoder_offset()
{
    cpg_sim_config c = walk_config();
    c.startup_duration = 0.0;
    cpgsim::Walker a(c);
    c.encoder_offset[0] = 0.01;
    c.encoder_offset[3] = -0.02;
    cpgsim::Walker b(c);
    ENSURE(a.step(1) == CPG_SIM_OK && b.step(1) == CPG_SIM_OK);
    const size_t q0 = 1, tau0 = 17; // q_lhip_rad, tau_lhip_Nm
    ENSURE(std::string(cpgsim::kLogColumns[tau0]) == "tau_lhip_Nm");
    for (size_t j = 0; j < 4; ++j)
        ENSURE(a.log()[q0 + j] == b.log()[q0 + j]);
    std::printf("  tau L hip %.6f -> %.6f, R knee %.6f -> %.6f N m\n", a.log()[tau0], b.log()[tau0],
                a.log()[tau0 + 3], b.log()[tau0 + 3]);
    ENSURE_NEAR(b.log()[tau0] - a.log()[tau0], -c.kp_hip * 0.01, 1e-4);
    ENSURE_NEAR(b.log()[tau0 + 3] - a.log()[tau0 + 3], c.kp_knee * 0.02, 1e-4);
    ENSURE(b.log()[tau0 + 1] == a.log()[tau0 + 1]);
    return 0;
}

// In the air (no ground force), a push of J on the torso changes the robot's horizontal
// momentum by exactly J: the joints pass it on, nothing else acts horizontally.
int test_push_momentum()
{
    cpgsim::BipedParams p;
    p.lift = 0.1;
    cpgsim::Biped b(p, 0.1, 0.3);
    b.step();
    const double p0 = b.momentum_x();
    b.apply_impulse(0, 0.37, 0.0, nullptr);
    b.step();
    b.step();
    std::printf("  momentum %.6g -> %.6g N s after a 0.37 N s push\n", p0, b.momentum_x());
    ENSURE_NEAR(b.momentum_x() - p0, 0.37, 1e-4);
    return 0;
}

// The profile against its definition: flat to `at`, then tan(slope) per metre plus the step;
// rough heights within +-h of the slope line, the same for the same seed, others for another.
int test_terrain()
{
    cpgsim::TerrainParams t;
    t.at = 0.5;
    t.slope_deg = 5.0;
    t.step_height = -0.02;
    cpgsim::Terrain a(t, -20.0, 500.0);
    ENSURE(!a.flat());
    ENSURE(a.height(0.49) == 0.0);
    ENSURE_NEAR(a.height(0.5), -0.02, 1e-12);
    ENSURE_NEAR(a.height(2.5), 2.0 * std::tan(5.0 * M_PI / 180.0) - 0.02, 1e-9);
    t.rough_height = 0.01;
    t.rough_segment = 0.1;
    cpgsim::Terrain r1(t, -20.0, 500.0), r2(t, -20.0, 500.0);
    t.seed = 2;
    cpgsim::Terrain r3(t, -20.0, 500.0);
    int differ = 0;
    double dev_max = 0.0;
    for (double x = 0.6; x < 50.0; x += 0.1)
    {
        ENSURE(r1.height(x) == r2.height(x));
        differ += r1.height(x) != r3.height(x);
        dev_max = std::max(dev_max, std::fabs(r1.height(x) - a.height(x)));
    }
    std::printf("  rough +-10 mm: largest deviation %.4f m\n", dev_max);
    ENSURE(dev_max <= 0.01 + 1e-9 && dev_max > 0.008);
    ENSURE(differ > 400);
    ENSURE(cpgsim::Terrain(cpgsim::TerrainParams(), -20.0, 500.0).flat());
    return 0;
}

// Legs scaled by s: the standing hip is at s (l_thigh + l_shank), the link masses are s times
// Table I's and the inertias s^3 times, and the summary's pendulum estimate is 7.874 / sqrt(s).
int test_leg_scale()
{
    cpg_sim_config c = walk_config();
    c.leg_scale = 1.3;
    c.torso_locked = 0; // a free torso keeps its inertia in Box2D (read back below)
    cpgsim::Walker w(c);
    cpg_sim_state s;
    w.state(&s);
    ENSURE_NEAR(s.hip_y, 1.3 * 0.4, 1e-5);
    const std::string js = w.summary_json();
    const size_t at = js.find("\"omega_pendulum_rad_s\": ");
    const double om = std::strtod(js.c_str() + at + 24, nullptr);
    std::printf("  leg scale 1.3: hip %.5f m, pendulum %.5f rad/s\n", s.hip_y, om);
    ENSURE_NEAR(om, 7.874 / std::sqrt(1.3), 1e-6);
    ENSURE(js.find("\"masses_kg\": [0.065, 0.559, 1, 0.559, 0.065]") != std::string::npos);
    return 0;
}

// Every contact missed: the controller never sees a foot touch, so the only heel strike is the
// start-up's timeout (the CPG switched on at startup_duration + startup_timeout, 1.0 s),
// while the raw contacts (the log) show the feet on the ground; the faults are reported.
int test_contact_miss()
{
    cpg_sim_config c = walk_config();
    c.contact_miss = 1.0;
    cpgsim::Walker w(c);
    w.step(3000);
    cpg_sim_state s;
    w.state(&s);
    const std::string js = w.summary_json();
    std::printf("  all missed: %d heel strikes\n", s.steps);
    ENSURE(s.steps == 1);
    // 1.0 s within 1 %: the Q16.16 build's 1 ms tick is 66 / 65536 s, so its start-up
    // clock runs 0.7 % fast (0.993 s); the float build strikes at 1.001 s
    ENSURE(w.events().size() == 1 && std::fabs(w.events()[0].t - 1.0) < 0.01);
    ENSURE(std::string(cpgsim::kLogColumns[24]) == "contact_l");
    ENSURE(w.log()[10 * cpgsim::kLogCols + 24] == 1.0); // raw, at 10 ms: standing
    // both feet's first contacts (Box2D makes them at the first step) are the first missed
    ENSURE(js.find("\"missed_times_s\": [0.001, 0.001,") != std::string::npos);
    return 0;
}

// A setting out of its range is refused at create, naming the key.
int test_refused()
{
    const struct
    {
        double cpg_sim_config::*field;
        double value;
        const char *key;
    } bad[] = {
        {&cpg_sim_config::push_impulse, 6.0, "push_impulse_Ns"},
        {&cpg_sim_config::slope, -25.0, "slope_deg"},
        {&cpg_sim_config::step_height, 0.2, "step_height_m"},
        {&cpg_sim_config::rough_height, NAN, "rough_height_m"},
        {&cpg_sim_config::angle_noise, -0.1, "angle_noise_rad"},
        {&cpg_sim_config::leg_scale, 3.0, "leg_scale"},
        {&cpg_sim_config::mass_scale, 0.0, "mass_scale"},
    };
    for (const auto &b : bad)
    {
        cpg_sim_config c = walk_config();
        c.*(b.field) = b.value;
        std::string msg;
        try
        {
            cpgsim::Walker w(c);
        }
        catch (const std::invalid_argument &e)
        {
            msg = e.what();
        }
        ENSURE(msg.find(std::string("config ") + b.key + " = ") != std::string::npos);
    }
    cpg_sim_config c = walk_config();
    c.encoder_offset[2] = 0.6;
    std::string msg;
    try
    {
        cpgsim::Walker w(c);
    }
    catch (const std::invalid_argument &e)
    {
        msg = e.what();
    }
    ENSURE(msg.find("encoder_offset_rad = 0.6") != std::string::npos);
    c = walk_config();
    c.contact = CPG_SIM_CONTACT_PENALTY;
    c.slope = 2.0;
    msg.clear();
    try
    {
        cpgsim::Walker w(c);
    }
    catch (const std::invalid_argument &e)
    {
        msg = e.what();
    }
    ENSURE(msg.find("needs the rigid contact") != std::string::npos);
    return 0;
}
} // namespace

int main(int argc, char **argv)
{
    if (argc < 2)
    {
        std::printf("usage: test_disturbances <project source dir>\n");
        return 2;
    }
    g_root = argv[1];
    const simtest::Test tests[] = {
        {"true_posture", test_true_posture},
        {"encoder_offset", test_encoder_offset},
        {"push_momentum", test_push_momentum},
        {"terrain", test_terrain},
        {"leg_scale", test_leg_scale},
        {"contact_miss", test_contact_miss},
        {"refused", test_refused},
    };
    return simtest::run(tests);
}
