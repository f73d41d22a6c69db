// SPDX-License-Identifier: Apache-2.0
/* libFuzzer target: the controller under any def, weights, sensors and dt
 * (float and Q16.16 builds). Asserts the contract of controller.h:
 *  - every CPG_OK tick: torques finite and within +-tau_max of their joint,
 *    desired angles and phases finite, phases in [0, 2pi);
 *  - every error: zero torques; an input error (not a safe stop) leaves the
 *    controller byte for byte unchanged;
 *  - a failing init or set_weights leaves the controller and the whole
 *    storage byte for byte unchanged.
 * Built for float and Q16.16 by scripts/fuzz.sh.
 *
 * Cost: an init or set_weights whose def and weights pass validation
 * pre-runs 3 limit-cycle periods (3000 DMP steps per joint type,
 * controller.c), the cost of hundreds of ticks, and a long input held dozens
 * of them (88 % of the time in a long run, perf). So an input makes at most
 * FZ_MAX_CALLS init and set_weights calls, of which at most FZ_MAX_RELOADS
 * succeed; further such bytes are ticks. A successful call replaces the defs
 * or the weights wholesale, so a later one starts no state the earlier ones
 * could not, and the fuzzer still places the calls anywhere in the tick
 * sequence (a failing call is checked against whatever state precedes it). */
#include "fuzz_input.h"

#define FZ_MAX_RELOADS 2
#define FZ_MAX_CALLS 6

#define MAX_STORE CPG_CONTROLLER_STORAGE_LEN(CPG_LWR_MAX_BASIS, 1)
#define MAX_W (2 * CPG_LWR_MAX_BASIS)

static cpg_scalar store[MAX_STORE], store_pristine[MAX_STORE], store_copy[MAX_STORE];
static cpg_scalar w_good[2][MAX_W], w_fz[2][MAX_W];
static cpg_controller good, ctl, ctl_copy;
static int have_good;

static void fz_weights(fuzz_in *r, cpg_scalar *w, int n)
{
    for (int i = 0; i < n && i < MAX_W; ++i)
        w[i] = fz_scalar(r, cpg_from_float(0.2f * sinf(0.37f * (float)i)));
}

static void fz_def(fuzz_in *r, cpg_controller_def *d)
{
    /* the sim's walking values as the nominal of the tick's optional terms (off by default,
     * so that the fuzzed values land near working ones) */
    d->level_gain = CPG_S(0.3);
    d->retract_angle = CPG_S(0.05);
    d->place_gain = CPG_S(0.4);
    cpg_scalar *f[] = {&d->lwr.h,
                       &d->lwr.psi_min,
                       &d->lwr.lambda,
                       &d->lwr.p0,
                       &d->dmp[0].alpha_z,
                       &d->dmp[0].beta_z,
                       &d->dmp[0].y_m,
                       &d->dmp[0].y0,
                       &d->dmp[0].z0,
                       &d->dmp[1].alpha_z,
                       &d->dmp[1].beta_z,
                       &d->dmp[1].y_m,
                       &d->dmp[1].y0,
                       &d->dmp[1].z0,
                       &d->sign[0],
                       &d->sign[1],
                       &d->gait.omega0,
                       &d->gait.K,
                       &d->gait.r0,
                       &d->gait.mu,
                       &d->gait.refractory_s,
                       &d->gait.min_swing_s,
                       &d->gait.meas_ratio_max,
                       &d->gait.omega_min,
                       &d->gait.omega_max,
                       &d->pd[0].kp,
                       &d->pd[0].kd,
                       &d->pd[0].tau_max,
                       &d->pd[1].kp,
                       &d->pd[1].kd,
                       &d->pd[1].tau_max,
                       &d->startup_duration,
                       &d->startup_knee_lift,
                       &d->startup_timeout,
                       &d->phase_coupling,
                       &d->phase_error_max,
                       &d->q_limit,
                       &d->dt_max,
                       &d->level_gain,
                       &d->level_shank_ratio,
                       &d->level_offset_max,
                       &d->retract_angle,
                       &d->retract_phase,
                       &d->place_gain,
                       &d->place_speed,
                       &d->place_filter,
                       &d->thigh_length};
    for (size_t i = 0; i < sizeof f / sizeof f[0]; ++i)
        *f[i] = fz_scalar(r, *f[i]);
    const uint8_t b = fz_u8(r), c = fz_u8(r);
    if (b & 1)
        d->lwr.n_basis = (b & 2) ? (int)fz_u8(r) + 1 : (int)(int8_t)fz_u8(r);
    d->lwr.kernel = (b & 4) ? CPG_KERNEL_GAUSSIAN : CPG_KERNEL_VON_MISES;
    if ((b & 0x18) == 0x18)
        d->lwr.kernel = (cpg_kernel)(int8_t)fz_u8(r);
    d->lwr.learn = (b & 0x20) != 0;
    d->gait.adapt = (b & 0x40) == 0;
    d->gait.alternate = (b & 0x80) == 0;
    d->startup_leg = (c & 3) == 3 ? (int)(int8_t)fz_u8(r) : (c & 1);
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
    {
        d->dmp[t].target = (c & (4 << t)) ? CPG_DMP_TARGET_EQ8 : CPG_DMP_TARGET_EXACT;
        if ((c & 0x30) == 0x30)
            d->dmp[t].target = (cpg_dmp_target)(int8_t)fz_u8(r);
    }
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
    {
        if (fz_u8(r) & 1)
            d->weights[t] = NULL;
        else
        {
            const int n = d->lwr.n_basis > 0 ? 2 * d->lwr.n_basis : 0;
            fz_weights(r, w_fz[t], n);
            d->weights[t] = w_fz[t];
        }
    }
}

static void check_tick(cpg_status s, const cpg_output *out, bool input_error_possible)
{
    if (s == CPG_OK)
    {
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        {
            FZ_CHECK(fz_finite(out->torque[j]));
            FZ_CHECK(cpg_abs(out->torque[j]) <= ctl.pd[j].def.tau_max);
            FZ_CHECK(fz_finite(out->q_des[j]) && fz_finite(out->qd_des[j]));
            FZ_CHECK(out->phi[j] >= CPG_S(0.0) && out->phi[j] < CPG_TWO_PI);
        }
        FZ_CHECK(out->mode == CPG_MODE_STARTUP || out->mode == CPG_MODE_WALK);
        return;
    }
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
        FZ_CHECK(out->torque[j] == CPG_S(0.0));
    FZ_CHECK(s == CPG_ERR_ARG || s == CPG_ERR_NUMERIC || s == CPG_ERR_STATE);
    if (ctl.mode != CPG_MODE_FAULT || s == CPG_ERR_STATE)
    {
        FZ_CHECK(input_error_possible);
        FZ_CHECK(memcmp(&ctl, &ctl_copy, sizeof ctl) == 0);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_in r = {data, size};
    if (!have_good)
    {
        cpg_controller_def d = cpg_controller_default_def();
        for (int t = 0; t < CPG_TYPE_COUNT; ++t)
        {
            for (int i = 0; i < 2 * d.lwr.n_basis; ++i)
                w_good[t][i] = cpg_from_float(0.2f * sinf(0.37f * (float)(i + 7 * t)));
            d.weights[t] = w_good[t];
        }
        FZ_CHECK(cpg_controller_init(&good, &d, store, MAX_STORE) == CPG_OK);
        memcpy(store_pristine, store, sizeof store);
        have_good = 1;
    }
    memcpy(&ctl, &good, sizeof ctl);
    memcpy(store, store_pristine, sizeof store);
    const size_t storage_len = MAX_STORE - (fz_u8(&r) & 3) * 1000u;
    int calls = 0, reloads = 0; /* init and set_weights calls of this input, successful ones */
    for (int op = 0; op < 300 && (r.n > 0 || op < 40); ++op)
    {
        uint8_t k = fz_u8(&r);
        if (k % 16 == 1 || k % 16 == 2)
        {
            if (calls >= FZ_MAX_CALLS || reloads >= FZ_MAX_RELOADS)
                k = 0;
            else
                ++calls;
        }
        if (k % 16 == 1)
        {
            cpg_controller_def d = cpg_controller_default_def();
            fz_def(&r, &d);
            memcpy(&ctl_copy, &ctl, sizeof ctl);
            memcpy(store_copy, store, sizeof store);
            const cpg_status s = cpg_controller_init(&ctl, &d, store, storage_len);
            reloads += s == CPG_OK;
            if (s != CPG_OK)
            {
                FZ_CHECK(s == CPG_ERR_ARG || s == CPG_ERR_NUMERIC || s == CPG_ERR_STORAGE);
                FZ_CHECK(memcmp(&ctl, &ctl_copy, sizeof ctl) == 0);
                FZ_CHECK(memcmp(store, store_copy, sizeof store) == 0);
            }
        }
        else if (k % 16 == 2)
        {
            const int t = fz_u8(&r) & 1;
            fz_weights(&r, w_fz[t], 2 * ctl.lwr[t].n_basis);
            memcpy(&ctl_copy, &ctl, sizeof ctl);
            memcpy(store_copy, store, sizeof store);
            const cpg_status s = cpg_controller_set_weights(&ctl, t, w_fz[t], MAX_W);
            reloads += s == CPG_OK;
            if (s != CPG_OK)
            {
                FZ_CHECK(memcmp(&ctl, &ctl_copy, sizeof ctl) == 0);
                FZ_CHECK(memcmp(store, store_copy, sizeof store) == 0);
            }
        }
        else if (k % 16 == 3)
            cpg_controller_reset(&ctl);
        else
        {
            cpg_sensors in;
            memset(&in, 0, sizeof in);
            for (int j = 0; j < CPG_JOINT_COUNT; ++j)
            {
                in.q[j] = fz_scalar(&r, cpg_from_float(0.3f * sinf(0.01f * (float)op + (float)j)));
                in.qd[j] = fz_scalar(&r, cpg_from_float(2.0f * cosf(0.01f * (float)op + (float)j)));
            }
            const uint8_t c = fz_u8(&r);
            in.contact[0] = (c & 1) != 0;
            in.contact[1] = (c & 2) != 0;
            cpg_output out;
            memcpy(&ctl_copy, &ctl, sizeof ctl);
            cpg_status s;
            if (c & 4)
                s = cpg_controller_tick_us(&ctl, &in, (c & 8) ? fz_u32(&r) : 1000u, &out);
            else
                s = cpg_controller_tick(&ctl, &in, fz_scalar(&r, CPG_S(0.001)), &out);
            check_tick(s, &out, true);
        }
    }
    return 0;
}
