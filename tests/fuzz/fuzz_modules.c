// SPDX-License-Identifier: Apache-2.0
/* libFuzzer target: every module (osc, lwr, dmp, pd, gait) through its public
 * calls with fuzzed defs and arguments. Asserts the contract of
 * base.h for each: a failing call leaves the instance (and the regressor's
 * storage) byte for byte unchanged; a successful one leaves finite, in-range
 * state (phases in [0, 2pi), amplitudes >= 0, torques within +-tau_max,
 * weights and P_k finite). Built for float and Q16.16 by scripts/fuzz.sh. */
#include "fuzz_input.h"

#define NBMAX 64
static cpg_scalar lstore[CPG_LWR_STORAGE_LEN(NBMAX, 1)], lstore_copy[CPG_LWR_STORAGE_LEN(NBMAX, 1)];
static cpg_scalar sphi[32], sr[32], st[32], sw[2 * NBMAX];

#define UNCHANGED_IF_FAILED(obj, call)                                                             \
    do                                                                                             \
    {                                                                                              \
        static unsigned char snap_[sizeof(obj)];                                                   \
        memcpy(snap_, &(obj), sizeof(obj));                                                        \
        memcpy(lstore_copy, lstore, sizeof lstore);                                                \
        const cpg_status s_ = (call);                                                              \
        if (s_ != CPG_OK)                                                                          \
        {                                                                                          \
            FZ_CHECK(s_ == CPG_ERR_ARG || s_ == CPG_ERR_NUMERIC || s_ == CPG_ERR_STORAGE ||        \
                     s_ == CPG_ERR_STATE);                                                         \
            FZ_CHECK(memcmp(snap_, &(obj), sizeof(obj)) == 0);                                     \
            FZ_CHECK(memcmp(lstore_copy, lstore, sizeof lstore) == 0);                             \
        }                                                                                          \
    } while (0)

static void check_osc(const cpg_osc *o)
{
    FZ_CHECK(o->phi >= CPG_S(0.0) && o->phi < CPG_TWO_PI);
    FZ_CHECK(fz_finite(o->r) && o->r >= CPG_S(0.0));
}

static void check_lwr(const cpg_lwr *l)
{
    for (int i = 0; i < 2 * l->n_basis; ++i)
        FZ_CHECK(fz_finite(l->w[i]));
    if (l->P != NULL)
        for (int k = 0; k < l->n_basis; ++k)
            FZ_CHECK(fz_finite(l->P[3 * k]) && l->P[3 * k] > 0 && l->P[3 * k + 2] > 0 &&
                     fz_finite(l->P[3 * k + 1]) && fz_finite(l->P[3 * k + 2]));
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_in r = {data, size};
    cpg_osc osc;
    cpg_osc_def od = cpg_osc_default_def();
    od.omega = fz_scalar(&r, od.omega);
    od.r0 = fz_scalar(&r, od.r0);
    od.mu = fz_scalar(&r, od.mu);
    od.phi0 = fz_scalar(&r, od.phi0);
    od.r_init = fz_scalar(&r, od.r_init);
    memset(&osc, 0, sizeof osc);
    UNCHANGED_IF_FAILED(osc, cpg_osc_init(&osc, &od));
    if (osc.def.mu <= CPG_S(0.0)) /* not initialised: an init keeps mu >= 1e-3 */
    {
        cpg_osc_def d2 = cpg_osc_default_def();
        FZ_CHECK(cpg_osc_init(&osc, &d2) == CPG_OK);
    }

    cpg_lwr lwr;
    cpg_lwr_def ld = cpg_lwr_default_def();
    const uint8_t b = fz_u8(&r);
    ld.n_basis = (b & 1) ? (int)(fz_u8(&r) % (NBMAX + 4)) : 25;
    ld.kernel = (b & 2) ? CPG_KERNEL_GAUSSIAN : CPG_KERNEL_VON_MISES;
    ld.learn = (b & 4) == 0;
    ld.h = fz_scalar(&r, ld.h);
    ld.psi_min = fz_scalar(&r, ld.psi_min);
    ld.lambda = fz_scalar(&r, ld.lambda);
    ld.p0 = fz_scalar(&r, ld.p0);
    memset(&lwr, 0, sizeof lwr);
    UNCHANGED_IF_FAILED(lwr, cpg_lwr_init(&lwr, &ld, lstore, CPG_LWR_STORAGE_LEN(NBMAX, 1)));
    if (lwr.w == NULL)
    {
        cpg_lwr_def d2 = cpg_lwr_default_def();
        FZ_CHECK(cpg_lwr_init(&lwr, &d2, lstore, CPG_LWR_STORAGE_LEN(NBMAX, 1)) == CPG_OK);
    }

    cpg_dmp dmp;
    cpg_dmp_def dd = cpg_dmp_default_def();
    dd.alpha_z = fz_scalar(&r, dd.alpha_z);
    dd.beta_z = fz_scalar(&r, dd.beta_z);
    dd.y_m = fz_scalar(&r, dd.y_m);
    dd.y0 = fz_scalar(&r, dd.y0);
    dd.z0 = fz_scalar(&r, dd.z0);
    memset(&dmp, 0, sizeof dmp);
    UNCHANGED_IF_FAILED(dmp, cpg_dmp_init(&dmp, &dd, &lwr));
    if (dmp.lwr == NULL)
    {
        cpg_dmp_def d2 = cpg_dmp_default_def();
        FZ_CHECK(cpg_dmp_init(&dmp, &d2, &lwr) == CPG_OK);
    }

    cpg_pd pd;
    cpg_pd_def pdd = cpg_pd_default_def();
    pdd.kp = fz_scalar(&r, pdd.kp);
    pdd.kd = fz_scalar(&r, pdd.kd);
    pdd.tau_max = fz_scalar(&r, pdd.tau_max);
    memset(&pd, 0, sizeof pd);
    UNCHANGED_IF_FAILED(pd, cpg_pd_init(&pd, &pdd));
    if (pd.def.tau_max <= CPG_S(0.0)) /* not initialised: an init keeps tau_max >= 1e-3 */
    {
        cpg_pd_def d2 = cpg_pd_default_def();
        FZ_CHECK(cpg_pd_init(&pd, &d2) == CPG_OK);
    }

    cpg_gait gait;
    cpg_gait_def gd = cpg_gait_default_def();
    cpg_scalar *gf[] = {
        &gd.omega0,         &gd.K,         &gd.r0,       &gd.mu, &gd.refractory_s, &gd.min_swing_s,
        &gd.meas_ratio_max, &gd.omega_min, &gd.omega_max};
    for (size_t i = 0; i < sizeof gf / sizeof gf[0]; ++i)
        *gf[i] = fz_scalar(&r, *gf[i]);
    gd.alternate = (b & 8) == 0;
    gd.adapt = (b & 16) == 0;
    memset(&gait, 0, sizeof gait);
    UNCHANGED_IF_FAILED(gait, cpg_gait_init(&gait, &gd));
    if (gait.def.omega0 <= CPG_S(0.0)) /* not initialised: an init keeps omega0 >= 1e-3 */
    {
        cpg_gait_def d2 = cpg_gait_default_def();
        FZ_CHECK(cpg_gait_init(&gait, &d2) == CPG_OK);
    }

    for (int op = 0; op < 200 && (r.n > 0 || op < 20); ++op)
    {
        const uint8_t k = fz_u8(&r);
        const cpg_scalar a = fz_scalar(&r, CPG_S(0.001));
        const cpg_scalar x = fz_scalar(&r, CPG_S(0.5));
        const cpg_scalar y = fz_scalar(&r, CPG_S(1.0));
        switch (k % 16)
        {
        case 0:
            UNCHANGED_IF_FAILED(osc, cpg_osc_step(&osc, a));
            break;
        case 1:
            UNCHANGED_IF_FAILED(osc,
                                cpg_osc_step_ts(&osc, cpg_tstep_from_us(fz_u32(&r) % 9000000u)));
            break;
        case 2:
            UNCHANGED_IF_FAILED(osc, cpg_osc_reset_phase(&osc, x));
            UNCHANGED_IF_FAILED(osc, cpg_osc_set_omega(&osc, y));
            UNCHANGED_IF_FAILED(osc, cpg_osc_set_r0(&osc, x));
            break;
        case 3:
        {
            cpg_scalar w = CPG_S(0.0);
            const cpg_status s = cpg_osc_update_omega(y, x, a, &w);
            FZ_CHECK(s != CPG_OK || fz_finite(w));
            break;
        }
        case 4:
        {
            cpg_scalar f = CPG_S(0.0);
            UNCHANGED_IF_FAILED(lwr, cpg_lwr_predict(&lwr, x, y, &f));
            FZ_CHECK(fz_finite(f));
            break;
        }
        case 5:
            UNCHANGED_IF_FAILED(lwr, cpg_lwr_update(&lwr, x, y, a));
            break;
        case 6:
        {
            const int n = 1 + fz_u8(&r) % 32;
            for (int i = 0; i < n; ++i)
            {
                sphi[i] = fz_scalar(&r, cpg_from_float(0.2f * (float)i));
                sr[i] = fz_scalar(&r, CPG_S(1.0));
                st[i] = fz_scalar(&r, cpg_from_float(0.1f * (float)i));
            }
            if (fz_u8(&r) & 1)
                UNCHANGED_IF_FAILED(lwr, cpg_lwr_fit_batch(&lwr, sphi, sr, st, (size_t)n));
            else
                UNCHANGED_IF_FAILED(lwr, cpg_lwr_update_run(&lwr, sphi, sr, st, (size_t)n));
            break;
        }
        case 7:
            for (int i = 0; i < 2 * lwr.n_basis && i < 2 * NBMAX; ++i)
                sw[i] = fz_scalar(&r, cpg_from_float(0.05f * (float)i));
            UNCHANGED_IF_FAILED(lwr, cpg_lwr_set_weights(&lwr, sw, 2 * NBMAX));
            break;
        case 8:
        {
            cpg_lwr_basis basis;
            cpg_scalar f = CPG_S(0.0);
            if (cpg_lwr_basis_eval(&lwr, x, &basis) == CPG_OK)
            {
                UNCHANGED_IF_FAILED(lwr, cpg_lwr_predict_basis(&lwr, &basis, y, &f));
                FZ_CHECK(fz_finite(f));
                UNCHANGED_IF_FAILED(lwr, cpg_lwr_update_basis(&lwr, &basis, y, a));
            }
            break;
        }
        case 9:
            UNCHANGED_IF_FAILED(dmp, cpg_dmp_step(&dmp, &osc, a));
            break;
        case 10:
            UNCHANGED_IF_FAILED(dmp, cpg_dmp_step_f(&dmp, &osc, x, a));
            break;
        case 11:
        {
            cpg_scalar f = CPG_S(0.0);
            UNCHANGED_IF_FAILED(dmp, cpg_dmp_teach(&dmp, x, y, fz_scalar(&r, CPG_S(5.0)), a, &f));
            UNCHANGED_IF_FAILED(dmp, cpg_dmp_set_state(&dmp, x, y));
            UNCHANGED_IF_FAILED(dmp, cpg_dmp_set_offset(&dmp, x));
            break;
        }
        case 12:
        {
            cpg_scalar tau = CPG_S(0.0);
            const cpg_status s = cpg_pd_step(&pd, x, y, a, fz_scalar(&r, CPG_S(0.0)), &tau);
            FZ_CHECK(s != CPG_OK || (fz_finite(tau) && cpg_abs(tau) <= pd.def.tau_max));
            break;
        }
        case 13:
        {
            bool c[2] = {(k & 16) != 0, (k & 32) != 0};
            cpg_gait_event ev;
            UNCHANGED_IF_FAILED(gait, cpg_gait_step(&gait, c, a, &ev));
            break;
        }
        case 14:
        {
            bool c[2] = {(k & 16) != 0, (k & 32) != 0};
            cpg_gait_event ev;
            UNCHANGED_IF_FAILED(gait, cpg_gait_heel_strike(&gait, (int)(int8_t)fz_u8(&r) % 3, &ev));
            UNCHANGED_IF_FAILED(gait, cpg_gait_start(&gait, k & 1, c, &ev));
            break;
        }
        default:
            UNCHANGED_IF_FAILED(gait, cpg_gait_shift_phase(&gait, x));
            UNCHANGED_IF_FAILED(gait, cpg_gait_set_omega(&gait, y));
            break;
        }
        check_osc(&osc);
        check_lwr(&lwr);
        FZ_CHECK(fz_finite(dmp.y) && fz_finite(dmp.z) && fz_finite(dmp.ydot));
        FZ_CHECK(fz_finite(pd.tau) && cpg_abs(pd.tau) <= pd.def.tau_max);
        for (int j = 0; j < CPG_JOINT_COUNT; ++j)
            check_osc(&gait.osc[j]);
        FZ_CHECK(fz_finite(gait.omega_hat) && gait.omega_hat > CPG_S(0.0));
    }
    return 0;
}
