// SPDX-License-Identifier: Apache-2.0
/// @file controller_demo.c
/// A program outside the libcpg tree that uses the installed library: the learned model
/// comes from a generated header (python -m cpg export-header), the controller runs at
/// 1 kHz on four toy joints (I qdd = tau - b qd), and the feet touch down on a fixed
/// cadence of one step every T_STEP seconds, as a treadmill would impose.
///
/// What it shows: eq (19) drives omega_hat to the cadence, omega_hat T_step = pi, so it
/// ends at pi / T_STEP = 7.854 rad/s from the demonstration's 5.09 rad/s. Exit status 0
/// if omega_hat is within 1 % of that after 60 steps, 1 otherwise.
#include <math.h>
#include <stdio.h>

#include "cpg/cpg.h"
#include "gait_model.h" /* python -m cpg export-header MODEL -o gait_model.h */

#define T_STEP 0.4          /* [s] one step (heel strike to heel strike of the other leg) */
#define DOUBLE_SUPPORT 0.05 /* [s] both feet down after each touchdown */
#define DT 0.001            /* [s] the 1 kHz tick */
#define INERTIA 0.02        /* [kg m^2] of each toy joint */
#define DAMPING 0.1         /* [N m s/rad] */

/// Contact schedule: both feet down for the first T_STEP; then step k lands at
/// (k + 1) T_STEP, left on even k; the other foot lifts DOUBLE_SUPPORT after it.
static int foot_down(int leg, double t)
{
    if (t < T_STEP)
        return 1;
    double since = fmod(t, T_STEP);
    int step = (int)(t / T_STEP) - 1;          /* the last step that landed */
    int stance = (step % 2 == 0) ? CPG_LEG_LEFT : CPG_LEG_RIGHT;
    return leg == stance || since < DOUBLE_SUPPORT;
}

int main(void)
{
    static cpg_controller ctl;
    static cpg_scalar storage[CPG_CONTROLLER_STORAGE_LEN(CPG_MODEL_N_BASIS, 0)];
    cpg_controller_def def = cpg_controller_default_def();
    cpg_status st = cpg_model_apply(&def); /* kernels, DMP gains and weights as learned */
    def.gait.omega0 = CPG_MODEL_OMEGA_DEMO;
    def.gait.K = CPG_S(0.5);
    if (st == CPG_OK)
        st = cpg_controller_init(&ctl, &def, storage, sizeof storage / sizeof storage[0]);
    if (st != CPG_OK)
    {
        fprintf(stderr, "model or controller refused: %s\n", cpg_status_str(st));
        return 2;
    }

    double q[CPG_JOINT_COUNT] = {0}, qd[CPG_JOINT_COUNT] = {0};
    cpg_output out = {0};
    double tau_peak = 0.0;
    printf("%8s %6s %14s %16s\n", "t [s]", "steps", "omega_hat", "max |tau| [N m]");
    for (long i = 0; out.steps < 60 && i < 60000; ++i)
    {
        double t = (double)i * DT;
        cpg_sensors in;
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        {
            in.q[j] = cpg_from_float((float)q[j]);
            in.qd[j] = cpg_from_float((float)qd[j]);
        }
        for (int leg = 0; leg < CPG_LEG_COUNT; ++leg)
            in.contact[leg] = foot_down(leg, t) != 0;
        st = cpg_controller_tick_us(&ctl, &in, 1000u, &out); /* 1 ms, exact in both builds */
        if (st != CPG_OK)
        {
            fprintf(stderr, "tick %ld: %s\n", i, cpg_status_str(st));
            return 2;
        }
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        {
            double tau = (double)cpg_to_float(out.torque[j]);
            tau_peak = fabs(tau) > tau_peak ? fabs(tau) : tau_peak;
            qd[j] += DT * (tau - DAMPING * qd[j]) / INERTIA; /* semi-implicit Euler */
            q[j] += DT * qd[j];
        }
        if (out.heel_strike != CPG_LEG_NONE && out.steps % 10 == 0)
            printf("%8.3f %6u %9.4f rad/s %16.3f\n", t, (unsigned)out.steps,
                   (double)cpg_to_float(out.omega_hat), tau_peak);
    }
    double target = M_PI / T_STEP, omega = (double)cpg_to_float(out.omega_hat);
    double err = (omega - target) / target;
    printf("omega_hat %.4f rad/s, pi / T_step %.4f rad/s: %+.3f %%\n", omega, target, 100.0 * err);
    return fabs(err) <= 0.01 ? 0 : 1;
}
