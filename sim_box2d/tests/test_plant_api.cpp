// SPDX-License-Identifier: Apache-2.0
// The plant API of cpg_sim.h for outside controllers, through the C API only: libcpg's
// torques fed back through cpg_sim_step_torques give the native walk bit for bit, a zero
// residual too; bad torques, states, impulses and NULLs are refused with nothing changed;
// an impulse in the air changes the momentum by itself.
#include "cpg_sim.h"
#include "sim_test.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace
{
std::string g_model;
constexpr long kTicks = 3000; // 3 s: the start-up step and the first CPG steps

cpg_sim *make()
{
    cpg_sim_config c = cpg_sim_default_config();
    c.model_file = g_model.c_str();
    cpg_sim *s = nullptr;
    char err[256];
    if (cpg_sim_create(&c, &s, err, sizeof err) != CPG_SIM_OK)
        std::printf("  create: %s\n", err);
    return s;
}

std::vector<double> log_of(const cpg_sim *s)
{
    std::vector<double> v(cpg_sim_log_rows(s) * cpg_sim_log_cols());
    cpg_sim_log_copy(s, 0, cpg_sim_log_rows(s), v.data());
    return v;
}

bool same_bits(const std::vector<double> &a, const std::vector<double> &b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

bool same_state(const cpg_sim_full_state &a, const cpg_sim_full_state &b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

int test_control_fed_back_is_native()
{
    cpg_sim *a = make(), *b = make(), *r = make();
    ENSURE(a && b && r);
    ENSURE(cpg_sim_step(a, kTicks) == CPG_SIM_OK);
    const double zero[4] = {0.0, 0.0, 0.0, 0.0};
    for (long i = 0; i < kTicks; ++i)
    {
        double tau[4];
        ENSURE(cpg_sim_control(b, tau, 4) == CPG_SIM_OK);
        double again[4];
        ENSURE(cpg_sim_control(b, again, 4) == CPG_SIM_OK); // once per plant tick
        ENSURE(std::memcmp(tau, again, sizeof tau) == 0);
        ENSURE(cpg_sim_step_torques(b, tau, 4, 1) == CPG_SIM_OK);
    }
    ENSURE(cpg_sim_step_residual(r, zero, 4, kTicks) == CPG_SIM_OK);
    ENSURE(same_bits(log_of(a), log_of(b)));
    ENSURE(same_bits(log_of(a), log_of(r)));
    std::vector<double> ea(4 * 64), eb(4 * 64);
    const size_t na = cpg_sim_events(a, ea.data(), 64), nb = cpg_sim_events(b, eb.data(), 64);
    std::printf("  %zu heel strikes, %zu log rows identical\n", na, cpg_sim_log_rows(a));
    ENSURE(na == nb && na >= 4 && same_bits(ea, eb));
    cpg_sim_destroy(a);
    cpg_sim_destroy(b);
    cpg_sim_destroy(r);
    return 0;
}

int test_refused_changes_nothing()
{
    cpg_sim *s = make();
    ENSURE(s);
    ENSURE(cpg_sim_step(s, 500) == CPG_SIM_OK);
    cpg_sim_full_state st0, st;
    ENSURE(cpg_sim_get_full_state(s, &st0) == CPG_SIM_OK);
    const size_t rows = cpg_sim_log_rows(s);
    const double nan = std::nan(""), inf = INFINITY;
    const double bad[][4] = {{nan, 0, 0, 0}, {0, 0, 0, inf}, {0, -inf, 0, 0}};
    const double ok[4] = {0, 0, 0, 0};
    for (const auto &t : bad)
    {
        ENSURE(cpg_sim_step_torques(s, t, 4, 1) == CPG_SIM_ERR_ARG);
        ENSURE(cpg_sim_step_residual(s, t, 4, 1) == CPG_SIM_ERR_ARG);
    }
    ENSURE(cpg_sim_step_torques(s, ok, 3, 1) == CPG_SIM_ERR_ARG);
    ENSURE(cpg_sim_step_torques(s, nullptr, 4, 1) == CPG_SIM_ERR_ARG);
    ENSURE(cpg_sim_step_torques(nullptr, ok, 4, 1) == CPG_SIM_ERR_ARG);
    ENSURE(cpg_sim_step_torques(s, ok, 4, -1) == CPG_SIM_ERR_ARG);
    ENSURE(cpg_sim_control(s, nullptr, 4) == CPG_SIM_ERR_ARG);
    ENSURE(cpg_sim_get_full_state(s, nullptr) == CPG_SIM_ERR_ARG);
    ENSURE(cpg_sim_set_full_state(s, nullptr, nullptr, 0) == CPG_SIM_ERR_ARG);
    ENSURE(cpg_sim_modulate(s, nan, 0.7, 0.0, 0.35) == CPG_SIM_ERR_ARG);
    ENSURE(cpg_sim_modulate(s, 8.0, -1.0, 0.0, 0.35) == CPG_SIM_ERR_ARG);
    const double j[2] = {1.0, 0.0}, jbad[2] = {nan, 0.0}, jbig[2] = {0.0, 1e3};
    const double far[2] = {2.0, 0.0};
    ENSURE(cpg_sim_apply_impulse(s, 5, j, nullptr) == CPG_SIM_ERR_ARG);
    ENSURE(cpg_sim_apply_impulse(s, -1, j, nullptr) == CPG_SIM_ERR_ARG);
    ENSURE(cpg_sim_apply_impulse(s, 0, jbad, nullptr) == CPG_SIM_ERR_ARG);
    ENSURE(cpg_sim_apply_impulse(s, 0, jbig, nullptr) == CPG_SIM_ERR_ARG);
    ENSURE(cpg_sim_apply_impulse(s, 0, j, far) == CPG_SIM_ERR_ARG);
    ENSURE(cpg_sim_apply_force(s, 0, nullptr, nullptr) == CPG_SIM_ERR_ARG);
    // states: not finite, a shank off its knee, a locked torso turned, a knee bent backwards
    char err[256];
    cpg_sim_full_state b = st0;
    b.body[CPG_SIM_BODY_L_SHANK].vx = nan;
    ENSURE(cpg_sim_set_full_state(s, &b, err, sizeof err) == CPG_SIM_ERR_ARG);
    ENSURE(std::strstr(err, "finite") != nullptr);
    b = st0;
    b.body[CPG_SIM_BODY_R_SHANK].x += 0.01;
    ENSURE(cpg_sim_set_full_state(s, &b, err, sizeof err) == CPG_SIM_ERR_ARG);
    ENSURE(std::strstr(err, "joined") != nullptr);
    b = st0;
    b.body[CPG_SIM_BODY_TORSO].angle = 0.2;
    ENSURE(cpg_sim_set_full_state(s, &b, err, sizeof err) == CPG_SIM_ERR_ARG);
    b = st0;
    b.body[CPG_SIM_BODY_L_SHANK].angle = b.body[CPG_SIM_BODY_L_THIGH].angle + 0.3;
    ENSURE(cpg_sim_set_full_state(s, &b, err, sizeof err) == CPG_SIM_ERR_ARG);
    std::printf("  last refusal: %s\n", err);
    ENSURE(cpg_sim_get_full_state(s, &st) == CPG_SIM_OK);
    ENSURE(same_state(st0, st));
    ENSURE(cpg_sim_log_rows(s) == rows);
    std::vector<char> js(cpg_sim_summary_json(s, nullptr, 0) + 1);
    cpg_sim_summary_json(s, js.data(), js.size());
    ENSURE(std::strstr(js.data(), "\"external_impulses\": []") != nullptr);
    cpg_sim_destroy(s);
    return 0;
}

// A reset sim walks as a new one bit for bit, whatever it did before (a walk, a push, a
// modulated pattern, a fall).
int test_reset_is_a_new_sim()
{
    cpg_sim *a = make(), *b = make();
    ENSURE(a && b);
    ENSURE(cpg_sim_step(a, 2500) == CPG_SIM_OK);
    const double j[2] = {-3.0, 1.0}, tau[4] = {3.0, -3.0, 3.0, 3.0};
    ENSURE(cpg_sim_apply_impulse(a, CPG_SIM_BODY_TORSO, j, nullptr) == CPG_SIM_OK);
    ENSURE(cpg_sim_modulate(a, 12.0, 0.4, 0.2, 0.1) == CPG_SIM_OK);
    ENSURE(cpg_sim_step_torques(a, tau, 4, 2000) == CPG_SIM_FELL);
    ENSURE(cpg_sim_reset(a) == CPG_SIM_OK);
    ENSURE(cpg_sim_log_rows(a) == 0);
    ENSURE(cpg_sim_step(a, kTicks) == CPG_SIM_OK);
    ENSURE(cpg_sim_step(b, kTicks) == CPG_SIM_OK);
    ENSURE(same_bits(log_of(a), log_of(b)));
    cpg_sim_full_state sa, sb;
    cpg_sim_get_full_state(a, &sa);
    cpg_sim_get_full_state(b, &sb);
    ENSURE(same_state(sa, sb));
    ENSURE(cpg_sim_reset(nullptr) == CPG_SIM_ERR_ARG);
    cpg_sim_destroy(a);
    cpg_sim_destroy(b);
    return 0;
}

// Lifted 0.3 m (set_full_state), nothing touches the ground: an impulse J on any link
// changes the horizontal momentum sum m_i vx_i (Table I masses) by J, a force F held for
// one tick by F dt.
int test_impulse_in_the_air()
{
    cpg_sim *s = make();
    ENSURE(s);
    cpg_sim_full_state st;
    ENSURE(cpg_sim_get_full_state(s, &st) == CPG_SIM_OK);
    for (auto &b : st.body)
        b.y += 0.3;
    ENSURE(cpg_sim_set_full_state(s, &st, nullptr, 0) == CPG_SIM_OK);
    cpg_sim_full_state back;
    cpg_sim_get_full_state(s, &back);
    for (int i = 0; i < 5; ++i) // Box2D holds floats: the lifted heights to float resolution
        ENSURE_NEAR(back.body[i].y, st.body[i].y, 1e-6);
    ENSURE(back.contact[0] == 0 && back.contact[1] == 0);
    const double m[5] = {1.0, 0.43, 0.05, 0.43, 0.05};
    auto px = [&]()
    {
        cpg_sim_full_state f;
        cpg_sim_get_full_state(s, &f);
        double p = 0.0;
        for (int i = 0; i < 5; ++i)
            p += m[i] * f.body[i].vx;
        return p;
    };
    const double zero[4] = {0, 0, 0, 0};
    ENSURE(cpg_sim_step_torques(s, zero, 4, 1) == CPG_SIM_OK);
    const double p0 = px();
    const double j[2] = {0.3, 0.0}, pt[2] = {0.01, -0.05}, f[2] = {-4.0, 0.0};
    ENSURE(cpg_sim_apply_impulse(s, CPG_SIM_BODY_R_THIGH, j, pt) == CPG_SIM_OK);
    const double p1 = px();
    ENSURE(cpg_sim_apply_force(s, CPG_SIM_BODY_TORSO, f, nullptr) == CPG_SIM_OK);
    ENSURE(cpg_sim_step_torques(s, zero, 4, 1) == CPG_SIM_OK);
    const double p2 = px();
    std::printf("  momentum %.6g -> %.6g (impulse 0.3) -> %.6g (force -4 N for 1 ms) N s\n", p0, p1,
                p2);
    ENSURE_NEAR(p1 - p0, 0.3, 1e-4);
    ENSURE_NEAR(p2 - p1, -0.004, 2e-5);
    cpg_sim_destroy(s);
    return 0;
}
} // namespace

int main(int argc, char **argv)
{
    if (argc < 2)
    {
        std::printf("usage: test_plant_api <model.cpgmodel>\n");
        return 2;
    }
    g_model = argv[1];
    const simtest::Test tests[] = {
        {"control_fed_back_is_native", test_control_fed_back_is_native},
        {"refused_changes_nothing", test_refused_changes_nothing},
        {"impulse_in_the_air", test_impulse_in_the_air},
        {"reset_is_a_new_sim", test_reset_is_a_new_sim},
    };
    return simtest::run(tests);
}
