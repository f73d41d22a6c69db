// SPDX-License-Identifier: Apache-2.0
/* Tests of the kernels and the locally weighted regression (lwr.h): golden
 * vectors from tests/reference/golden.py (float64), RLS against the batch
 * solution, the P_k bounds, the activation gate, and the error contract. */
#include "cpg_test.h"

#define NB 25
#define MAXN 4096

/* Tolerances.
 * TOL_PSI (absolute, near psi = 1) and TOL_PSI_REL (relative): in float
 *   psi = expf(h (cd - 1)) with cd = cos phi cos c + sin phi sin c, which
 *   carries up to ~4 ulp(1) = 2.4e-7 (four rounded factors, two rounded
 *   operations); times h = 62.5 that is 1.5e-5 relative in psi, plus expf's
 *   ulp: 2e-5 relative; Q16.16: table exp/cos error plus the
 *   argument's 62.5 * 1.5e-5 = 1e-3 rounding, about 2e-3 absolute.
 * TOL_F: eq (6) against the reference's sum over all N kernels; the library
 *   sums a window of kernels with psi >= psi_min = 1e-3, and the kernels left
 *   out weigh < 1e-5 of the total and |w| < 0.45, so 1e-5 rad plus
 *   rounding; Q16.16 adds the activation error: 3e-3 rad.
 * TOL_W_BATCH: the normal equations of each kernel are 2x2 with condition
 *   number < 100 here; float accumulates 700 samples (relative 700 * 6e-8) and
 *   inverts: 2e-4 rad on weights of size ~0.5. Q16.16 sums saturate-free but
 *   each product rounds to 1.5e-5: 0.02 rad. */
#if defined(CPG_FIXED_POINT)
#define TOL_PSI 2e-3
#define TOL_PSI_REL 0.0
#define TOL_PSI_ABS 2e-3
#define TOL_F 3e-3
#define TOL_W_BATCH 2e-2
#define TOL_P_BOUND 3e-5
#else
#define TOL_PSI 1e-5
#define TOL_PSI_REL 2e-5
#define TOL_PSI_ABS 1e-9 /* psi ~ 1e-30 rounds to 0 in the reference's file */
#define TOL_F 2e-5
#define TOL_W_BATCH 2e-4
#define TOL_P_BOUND 1e-6
#endif

static double buf[MAXN * 4];
static cpg_scalar storage[CPG_LWR_STORAGE_LEN(CPG_LWR_MAX_BASIS, 1) + 8];

/* Value of a stored P_k entry: lwr.h keeps P in Q7.24 in the fixed build. */
static double PV(cpg_scalar raw)
{
#if defined(CPG_FIXED_POINT)
    return (double)raw / 16777216.0;
#else
    return (double)raw;
#endif
}

static int init_lwr(cpg_lwr *lwr, cpg_lwr_def *d)
{
    CPG_ENSURE_OK(cpg_lwr_init(lwr, d, storage, sizeof storage / sizeof storage[0]));
    return 0;
}

static int load_weights(const char *name, cpg_scalar *w)
{
    long n = cpg_test_read(name, buf, MAXN);
    CPG_ENSURE(n == 2 * NB);
    for (int i = 0; i < 2 * NB; ++i)
        w[i] = S(buf[i]);
    return 0;
}

static int test_lwr_defaults(void)
{
    cpg_lwr_def d = cpg_lwr_default_def();
    CPG_ENSURE(d.n_basis == 25 && d.kernel == CPG_KERNEL_VON_MISES && d.learn);
    CPG_ENSURE_NEAR(D(d.h), 2.5 * 25, 0.0); /* docs/paper.md 1.10 */
    CPG_ENSURE_NEAR(D(d.psi_min), 1e-3, 2e-5);
    CPG_ENSURE_NEAR(D(d.lambda), 1.0, 0.0);
#if defined(CPG_FIXED_POINT)
    CPG_ENSURE_NEAR(D(d.p0), 100.0, 0.0); /* Q7.24 P_k range, lwr.h */
#else
    CPG_ENSURE_NEAR(D(d.p0), 1e4, 0.0);
#endif
    CPG_ENSURE(cpg_lwr_storage_len(25, true) == 7u * 25u);
    CPG_ENSURE(cpg_lwr_storage_len(25, false) == 4u * 25u);
    CPG_ENSURE(cpg_lwr_storage_len(25, true) == CPG_LWR_STORAGE_LEN(25, 1));
    CPG_ENSURE(cpg_lwr_storage_len(1, true) == 0 && cpg_lwr_storage_len(257, true) == 0);
    cpg_lwr lwr;
    if (init_lwr(&lwr, &d))
        return 1;
    for (int k = 0; k < NB; ++k)
    {
        CPG_ENSURE(lwr.w[2 * k] == S(0.0) && lwr.w[2 * k + 1] == S(0.0));
        CPG_ENSURE(PV(lwr.P[3 * k]) == D(d.p0) && lwr.P[3 * k + 1] == 0 &&
                   PV(lwr.P[3 * k + 2]) == D(d.p0));
    }
    return 0;
}

static int check_kernels(const char *file, cpg_kernel kernel, double h)
{
    cpg_lwr_def d = cpg_lwr_default_def();
    d.kernel = kernel;
    d.h = S(h);
    cpg_lwr lwr;
    if (init_lwr(&lwr, &d))
        return 1;
    long n = cpg_test_read(file, buf, MAXN * 4);
    CPG_ENSURE(n > 0 && n % (NB + 1) == 0);
    cpg_scalar psi[NB];
    for (long row = 0; row < n / (NB + 1); ++row)
    {
        const double *r = buf + row * (NB + 1);
        CPG_ENSURE_OK(cpg_lwr_activations(&lwr, S(r[0]), psi, NB));
        for (int k = 0; k < NB; ++k)
            CPG_ENSURE_NEAR(D(psi[k]), r[1 + k], TOL_PSI_REL * r[1 + k] + TOL_PSI_ABS);
    }
    return 0;
}

/* Kernel activations against golden.py, for both kernel shapes. */
static int test_lwr_kernels_golden(void)
{
    if (check_kernels("kernels_vm.csv", CPG_KERNEL_VON_MISES, 62.5))
        return 1;
    return check_kernels("kernels_gauss.csv", CPG_KERNEL_GAUSSIAN, 43.9);
}

/* The von Mises kernel is periodic and peaks at 1 on its centre; the paper's
 * eq (7) kernel is not periodic (docs/paper.md 3 #6). */
static int test_lwr_kernel_shape(void)
{
    cpg_lwr_def d = cpg_lwr_default_def();
    cpg_lwr lwr;
    if (init_lwr(&lwr, &d))
        return 1;
    cpg_scalar a[NB], b[NB];
    for (int k = 0; k < NB; ++k)
    {
        CPG_ENSURE_OK(cpg_lwr_activations(&lwr, S(6.283185307179586 * k / NB), a, NB));
        CPG_ENSURE_NEAR(D(a[k]), 1.0, TOL_PSI);
    }
    CPG_ENSURE_OK(cpg_lwr_activations(&lwr, S(0.05), a, NB));
    /* a phase beyond +-CPG_VALUE_MAX (lwr.h) is refused, psi untouched */
    CPG_ENSURE_UNCHANGED(a, sizeof a, cpg_lwr_activations(&lwr, S(32767.5), a, NB), CPG_ERR_ARG);
    CPG_ENSURE_UNCHANGED(a, sizeof a, cpg_lwr_activations(&lwr, S(-32767.5), a, NB), CPG_ERR_ARG);
    CPG_ENSURE_OK(cpg_lwr_activations(&lwr, S(0.05 + 6.283185307179586), b, NB));
    for (int k = 0; k < NB; ++k)
        CPG_ENSURE_NEAR(D(a[k]), D(b[k]), TOL_PSI);
    /* just below 2pi the last kernel (c = 2pi 24/25) and kernel 0 (c = 0, wrapped)
     * are both active for von Mises; for eq (7) kernel 0 is not */
    CPG_ENSURE_OK(cpg_lwr_activations(&lwr, S(6.2), a, NB));
    CPG_ENSURE(D(a[0]) > 0.5);
    d.kernel = CPG_KERNEL_GAUSSIAN;
    if (init_lwr(&lwr, &d))
        return 1;
    CPG_ENSURE_OK(cpg_lwr_activations(&lwr, S(6.2), a, NB));
    CPG_ENSURE(D(a[0]) < 1e-6);
    return 0;
}

/* Eq (6) with given weights against golden.py's full sum. */
static int test_lwr_predict_golden(void)
{
    cpg_lwr_def d = cpg_lwr_default_def();
    d.learn = false;
    cpg_lwr lwr;
    if (init_lwr(&lwr, &d))
        return 1;
    cpg_scalar w[2 * NB];
    if (load_weights("weights.csv", w))
        return 1;
    CPG_ENSURE_OK(cpg_lwr_set_weights(&lwr, w, 2 * NB));
    long n = cpg_test_read("predict.csv", buf, MAXN);
    CPG_ENSURE(n > 0 && n % 3 == 0);
    for (long i = 0; i < n / 3; ++i)
    {
        cpg_scalar f;
        CPG_ENSURE_OK(cpg_lwr_predict(&lwr, S(buf[3 * i]), S(buf[3 * i + 1]), &f));
        CPG_ENSURE_NEAR(D(f), buf[3 * i + 2], TOL_F);
    }
    return 0;
}

/* The kernels are a partition of unity: equal local models w_k = (a, b) give
 * exactly f = r (a cos phi + b sin phi) at every phase. */
/* Equal weights give f = r (w0 cos phi + w1 sin phi) whatever the kernels
 * (eq 6 normalises by sum psi): the default regressor, and a wide window
 * (N = 100, h = 5: 63 kernels, beyond CPG_LWR_MAX_WINDOW, so the window sums
 * keep their saturation tests in Q16.16), with small weights and with the
 * largest accepted (CPG_LWR_WEIGHT_MAX). */
static int test_lwr_predict_partition_of_unity(void)
{
    static const struct
    {
        int n;
        double h, w0, w1;
    } cases[] = {{NB, 62.5, 0.4, -0.25},
                 {100, 5.0, 0.4, -0.25},
                 {NB, 62.5, 256.0, -256.0},
                 {100, 5.0, -256.0, 256.0}};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c)
    {
        cpg_lwr_def d = cpg_lwr_default_def();
        d.n_basis = cases[c].n;
        d.h = S(cases[c].h);
        cpg_lwr lwr;
        if (init_lwr(&lwr, &d))
            return 1;
        if (cases[c].n == 100)
            CPG_ENSURE(2 * lwr.n_half + 1 > CPG_LWR_MAX_WINDOW);
        static cpg_scalar w[2 * 100];
        for (int k = 0; k < cases[c].n; ++k)
        {
            w[2 * k] = S(cases[c].w0);
            w[2 * k + 1] = S(cases[c].w1);
        }
        CPG_ENSURE_OK(cpg_lwr_set_weights(&lwr, w, 2 * (size_t)cases[c].n));
        const double scale = fabs(cases[c].w0) < 1.0 ? 1.0 : fabs(cases[c].w0);
        for (int i = 0; i < 200; ++i)
        {
            double phi = -7.0 + 0.0713 * i, r = 0.7;
            cpg_scalar f;
            CPG_ENSURE_OK(cpg_lwr_predict(&lwr, S(phi), S(r), &f));
            CPG_ENSURE_NEAR(D(f), r * (cases[c].w0 * cos(phi) + cases[c].w1 * sin(phi)),
                            TOL_F * scale);
        }
    }
    return 0;
}

/* At (and next to) a kernel centre the rounded cos(phi - c) can exceed 1 by an
 * LSB in Q16.16, so psi = exp(h (cd - 1)) can exceed 1 unless bounded: with
 * a narrow kernel (N = 50, h = 450) and weights whose fractional part fills
 * 16 bits, the window sums must still be the partition of unity's f. */
static int test_lwr_predict_at_kernel_centres(void)
{
    cpg_lwr_def d = cpg_lwr_default_def();
    d.n_basis = 50;
    d.h = S(450.0);
    cpg_lwr lwr;
    if (init_lwr(&lwr, &d))
        return 1;
    const double w0 = 1.0 - 1.0 / 65536.0, w1 = -1.0 - 1.0 / 65536.0, r = 0.7;
    static cpg_scalar w[2 * 50];
    for (int k = 0; k < 50; ++k)
    {
        w[2 * k] = S(w0);
        w[2 * k + 1] = S(w1);
    }
    CPG_ENSURE_OK(cpg_lwr_set_weights(&lwr, w, 100));
    for (int k = 0; k < 50; ++k)
        for (int j = -4; j <= 4; ++j)
        {
            const cpg_scalar phi_s = S(6.283185307179586 * k / 50.0 + j / 65536.0); /* LSB steps */
            const double phi = D(phi_s);
            cpg_scalar f;
            CPG_ENSURE_OK(cpg_lwr_predict(&lwr, phi_s, S(r), &f));
            CPG_ENSURE_NEAR(D(f), r * (w0 * cos(phi) + w1 * sin(phi)), TOL_F);
        }
    return 0;
}

/* The same identity over drawn regressors (a fixed-seed generator): N in
 * 2..CPG_LWR_MAX_BASIS, widths from 0.1 to 1e4 (windows of 1 to N kernels, on
 * both sides of CPG_LWR_MAX_WINDOW), equal weights anywhere within
 * +-CPG_LWR_WEIGHT_MAX (fractions drawn down to the LSB) and phases drawn,
 * at kernel centres and an LSB beside them. Any wrapped or saturated term of
 * the window sums is an error of a weight's size, far above the tolerance. */
static uint32_t draw_state = 12345u;
static double draw(void) /* uniform in [0, 1) */
{
    draw_state = draw_state * 1664525u + 1013904223u;
    return (double)(draw_state >> 8) / 16777216.0;
}

/* a weight within +-big; half of them with a fraction just below 1 (the
 * largest low half-words, where a wrapped 32-bit product shows first) */
static double draw_weight(double big)
{
    const double sign = draw() < 0.5 ? -1.0 : 1.0;
    const double whole = floor(draw() * big);
    const double frac = draw() < 0.5 ? 1.0 - (1.0 + floor(draw() * 64.0)) / 65536.0 : draw();
    return D(S(sign * fmin(whole + frac, big)));
}

static int test_lwr_predict_partition_drawn(void)
{
    static cpg_scalar w[2 * CPG_LWR_MAX_BASIS];
    for (int c = 0; c < 300; ++c)
    {
        cpg_lwr_def d = cpg_lwr_default_def();
        d.n_basis = 2 + (int)(draw() * (CPG_LWR_MAX_BASIS - 1));
        /* widths up to 1e4 where a kernel half-way between centres still weighs
         * 0.05 (narrower, den has holes between the kernels, f -> 0 by design) */
        const double h_top = fmin(1e4, 3.0 / (1.0 - cos(3.141592653589793 / d.n_basis)));
        d.h = S(0.1 * exp(draw() * log(h_top / 0.1)));
        cpg_lwr lwr;
        if (init_lwr(&lwr, &d))
            return 1;
        double big = draw() < 0.3 ? 256.0 : 8.0;
#if defined(CPG_FIXED_POINT)
        /* Q16.16: a window wider than CPG_LWR_MAX_WINDOW sums with saturation,
         * in range while n_win |w| < 32767 (lwr.h) */
        big = fmin(big, 30000.0 / (2 * lwr.n_half + 1));
#endif
        const double w0 = draw_weight(big), w1 = draw_weight(big);
        for (int k = 0; k < d.n_basis; ++k)
        {
            w[2 * k] = S(w0);
            w[2 * k + 1] = S(w1);
        }
        CPG_ENSURE_OK(cpg_lwr_set_weights(&lwr, w, 2 * (size_t)d.n_basis));
        const double scale = fmax(1.0, fmax(fabs(w0), fabs(w1)));
        for (int i = 0; i < 40; ++i)
        {
            const int k = (int)(draw() * d.n_basis);
            const double centre = 6.283185307179586 * k / d.n_basis;
            const double phi_d =
                i % 2 ? centre + ((int)(draw() * 3.0) - 1) / 65536.0 : 6.283185307179586 * draw();
            const cpg_scalar phi_s = S(phi_d);
            const double phi = D(phi_s), r = D(S(0.25 + draw()));
            cpg_scalar f;
            CPG_ENSURE_OK(cpg_lwr_predict(&lwr, phi_s, S(r), &f));
            CPG_ENSURE_NEAR(D(f), r * (w0 * cos(phi) + w1 * sin(phi)), TOL_F * scale);
        }
    }
    return 0;
}

static long load_batch(void)
{
    long n = cpg_test_read("batch_data.csv", buf, MAXN * 4);
    if (n <= 0 || n % 3 != 0)
        return -1;
    return n / 3;
}

static cpg_scalar bphi[MAXN], br[MAXN], bt[MAXN];

/* Batch weighted least squares against golden.py's float64 solve. */
static int test_lwr_batch_golden(void)
{
    long n = load_batch();
    CPG_ENSURE(n > 100 && n <= MAXN);
    for (long i = 0; i < n; ++i)
    {
        bphi[i] = S(buf[3 * i]);
        br[i] = S(buf[3 * i + 1]);
        bt[i] = S(buf[3 * i + 2]);
    }
    cpg_scalar ref[2 * NB];
    if (load_weights("batch_weights.csv", ref))
        return 1;
    cpg_lwr_def d = cpg_lwr_default_def();
    cpg_lwr lwr;
    if (init_lwr(&lwr, &d))
        return 1;
    CPG_ENSURE_OK(cpg_lwr_fit_batch(&lwr, bphi, br, bt, (size_t)n));
    double max_dw = 0.0;
    for (int i = 0; i < 2 * NB; ++i)
    {
        CPG_ENSURE_NEAR(D(lwr.w[i]), D(ref[i]), TOL_W_BATCH);
        max_dw = fmax(max_dw, fabs(D(lwr.w[i]) - D(ref[i])));
    }
    printf("     max |w_batch - w_golden| = %.3g rad\n", max_dw);
    /* P holds A^-1 afterwards: symmetric positive definite, below p0 */
    for (int k = 0; k < NB; ++k)
    {
        const cpg_scalar *p = lwr.P + 3 * k;
        CPG_ENSURE(PV(p[0]) > 0.0 && PV(p[2]) > 0.0 && PV(p[0]) * PV(p[2]) > PV(p[1]) * PV(p[1]));
        CPG_ENSURE(PV(p[0]) <= D(d.p0) && PV(p[2]) <= D(d.p0));
    }
    return 0;
}

/* Incremental RLS with lambda = 1 from P = p0 I over the same samples reaches
 * the batch solution (exact algebraic identity, lwr.h). Tolerance: float RLS
 * subtracts rank-one terms from P ~ p0 = 1e4 early on, which costs ~1e4 *
 * 6e-8 = 6e-4 absolute in P while it is large, but mostly in the direction the
 * later samples dominate; propagated to the weights this
 * stays below 1e-4 rad (weights ~0.5; 6e-6 was measured). Q16.16 keeps P in
 * Q7.24 (resolution 6e-8, p0 = 100) and the weights in Q16.16: each of the
 * ~150 updates of a kernel rounds its weights by 0.5 LSB and its gain by
 * 6e-8 relative to P ~ 1e-2, so 150 * 1.5e-5 * 2 < 5e-3, doubled: 1e-2 rad
 * (2e-3 was measured). */
#if defined(CPG_FIXED_POINT)
#define TOL_W_RLS 1e-2
#else
#define TOL_W_RLS 1e-4
#endif
static int test_lwr_rls_matches_batch(void)
{
    long n = load_batch();
    CPG_ENSURE(n > 100);
    for (long i = 0; i < n; ++i)
    {
        bphi[i] = S(buf[3 * i]);
        br[i] = S(buf[3 * i + 1]);
        bt[i] = S(buf[3 * i + 2]);
    }
    cpg_lwr_def d = cpg_lwr_default_def();
    cpg_lwr lwr;
    if (init_lwr(&lwr, &d))
        return 1;
    CPG_ENSURE_OK(cpg_lwr_fit_batch(&lwr, bphi, br, bt, (size_t)n));
    cpg_scalar wb[2 * NB];
    CPG_ENSURE_OK(cpg_lwr_get_weights(&lwr, wb, 2 * NB));
    cpg_lwr_reset(&lwr);
    for (long i = 0; i < n; ++i)
        CPG_ENSURE_OK(cpg_lwr_update(&lwr, bphi[i], br[i], bt[i]));
    double max_dw = 0.0;
    for (int i = 0; i < 2 * NB; ++i)
        max_dw = fmax(max_dw, fabs(D(lwr.w[i]) - D(wb[i])));
    printf("     max |w_rls - w_batch| = %.3g rad over %ld samples\n", max_dw, n);
    CPG_ENSURE_NEAR(max_dw, 0.0, TOL_W_RLS);
    /* and the predictions agree too */
    for (int i = 0; i < 100; ++i)
    {
        cpg_scalar f_rls, f_batch;
        cpg_lwr tmp = lwr;
        CPG_ENSURE_OK(cpg_lwr_predict(&lwr, S(0.0628 * i), S(1.0), &f_rls));
        tmp.w = wb;
        CPG_ENSURE_OK(cpg_lwr_predict(&tmp, S(0.0628 * i), S(1.0), &f_batch));
        CPG_ENSURE_NEAR(D(f_rls), D(f_batch), TOL_W_RLS);
    }
    return 0;
}

/* With forgetting (lambda < 1) and an excitation that never spans both
 * regressor directions, P_k grows as P/lambda in the unexcited direction; it
 * must stay symmetric positive definite and bounded by p0 (docs/paper.md 1.5). */
static int test_lwr_p_bounded(void)
{
    cpg_lwr_def d = cpg_lwr_default_def();
    d.lambda = S(0.9);
    d.p0 = S(100.0);
    cpg_lwr lwr;
    if (init_lwr(&lwr, &d))
        return 1;
    for (int i = 0; i < 2000; ++i)
        CPG_ENSURE_OK(cpg_lwr_update(&lwr, S(1.0), S(1.0), S(0.3)));
    for (int k = 0; k < NB; ++k)
    {
        const double p00 = PV(lwr.P[3 * k]), p01 = PV(lwr.P[3 * k + 1]), p11 = PV(lwr.P[3 * k + 2]);
        CPG_ENSURE(p00 > 0.0 && p11 > 0.0 && p00 * p11 - p01 * p01 > 0.0);
        /* the rescale to p0 rounds once (float: 1e-6 relative; Q16.16: the
         * Q16 ratio p0/max, 1 LSB = 1.5e-5 relative) */
        CPG_ENSURE_NEAR(fmax(p00, p11), fmin(fmax(p00, p11), 100.0), 100.0 * TOL_P_BOUND);
    }
    /* the fit at the excited point is right */
    cpg_scalar f;
    CPG_ENSURE_OK(cpg_lwr_predict(&lwr, S(1.0), S(1.0), &f));
    CPG_ENSURE_NEAR(D(f), 0.3, 1e-3);
    return 0;
}

/* Only kernels with psi >= psi_min learn from a sample: a far kernel's
 * weights and P are untouched, and the counters add up. */
static int test_lwr_update_gate(void)
{
    cpg_lwr_def d = cpg_lwr_default_def();
    cpg_lwr lwr;
    if (init_lwr(&lwr, &d))
        return 1;
    const double phi = 2.0;
    CPG_ENSURE_OK(cpg_lwr_update(&lwr, S(phi), S(1.0), S(0.5)));
    cpg_scalar psi[NB];
    CPG_ENSURE_OK(cpg_lwr_activations(&lwr, S(phi), psi, NB));
    uint32_t active = 0;
    for (int k = 0; k < NB; ++k)
    {
        const bool changed = lwr.w[2 * k] != S(0.0) || lwr.w[2 * k + 1] != S(0.0) ||
                             PV(lwr.P[3 * k]) != D(d.p0) || PV(lwr.P[3 * k + 2]) != D(d.p0);
        if (psi[k] >= d.psi_min)
        {
            ++active;
            CPG_ENSURE(changed);
        }
        else
        {
            CPG_ENSURE(!changed);
        }
    }
    CPG_ENSURE(active >= 3 && lwr.n_updates == active);
    return 0;
}

/* learn = false keeps no P: learning calls fail with CPG_ERR_STATE, and
 * weights round-trip through set/get. */
static int test_lwr_learn_off(void)
{
    cpg_lwr_def d = cpg_lwr_default_def();
    d.learn = false;
    cpg_lwr lwr;
    CPG_ENSURE_OK(cpg_lwr_init(&lwr, &d, storage, CPG_LWR_STORAGE_LEN(NB, 0)));
    CPG_ENSURE(lwr.P == NULL);
    cpg_scalar w[2 * NB], w2[2 * NB];
    if (load_weights("weights.csv", w))
        return 1;
    CPG_ENSURE_OK(cpg_lwr_set_weights(&lwr, w, 2 * NB));
    CPG_ENSURE_OK(cpg_lwr_get_weights(&lwr, w2, 2 * NB));
    CPG_ENSURE(memcmp(w, w2, sizeof w) == 0);
    const size_t sz = sizeof lwr;
    CPG_ENSURE_UNCHANGED(&lwr, sz, cpg_lwr_update(&lwr, S(1.0), S(1.0), S(0.1)), CPG_ERR_STATE);
    cpg_scalar one = S(1.0);
    CPG_ENSURE_UNCHANGED(&lwr, sz, cpg_lwr_fit_batch(&lwr, &one, &one, &one, 1), CPG_ERR_STATE);
    CPG_ENSURE(memcmp(lwr.w, w, sizeof w) == 0);
    return 0;
}

/* cpg_lwr_update_run is cpg_lwr_update in a loop, bit for bit (weights, P and
 * counters); a NaN sample is CPG_ERR_NUMERIC before any update; learn off is
 * CPG_ERR_STATE. */
static int test_lwr_update_run(void)
{
    enum
    {
        N = 600
    };
    static cpg_scalar storage2[CPG_LWR_STORAGE_LEN(NB, 1)];
    static cpg_scalar ph[N], rr[N], tt[N];
    for (int i = 0; i < N; ++i)
    {
        ph[i] = S(0.0131 * i);
        rr[i] = S(1.0);
        tt[i] = S(0.3 * sin(0.0131 * i) + 0.1 * cos(0.0262 * i));
    }
    cpg_lwr_def d = cpg_lwr_default_def();
    cpg_lwr a, b;
    CPG_ENSURE_OK(cpg_lwr_init(&a, &d, storage, sizeof storage / sizeof storage[0]));
    CPG_ENSURE_OK(cpg_lwr_init(&b, &d, storage2, sizeof storage2 / sizeof storage2[0]));
    for (int i = 0; i < N; ++i)
        CPG_ENSURE_OK(cpg_lwr_update(&a, ph[i], rr[i], tt[i]));
    CPG_ENSURE_OK(cpg_lwr_update_run(&b, ph, rr, tt, N));
    CPG_ENSURE(memcmp(a.w, b.w, sizeof(cpg_scalar) * 2 * NB) == 0);
    CPG_ENSURE(memcmp(a.P, b.P, sizeof(cpg_scalar) * 3 * NB) == 0);
    CPG_ENSURE(a.n_updates == b.n_updates && a.n_skipped == b.n_skipped && a.n_updates > 0);
#if !defined(CPG_FIXED_POINT) /* Q16.16 has no NaN */
    tt[N - 1] = cpg_test_nan();
    const cpg_scalar w0 = b.w[0];
    const uint32_t u0 = b.n_updates;
    CPG_ENSURE_STATUS(cpg_lwr_update_run(&b, ph, rr, tt, N), CPG_ERR_NUMERIC);
    CPG_ENSURE(b.w[0] == w0 && b.n_updates == u0);
#endif
    /* each NULL array: the assert, CPG_ERR_ARG, the regressor unchanged */
    CPG_ENSURE_PROGRAMMER_ERROR(&b, sizeof b, cpg_lwr_update_run(&b, NULL, rr, tt, N), CPG_ERR_ARG);
    CPG_ENSURE_PROGRAMMER_ERROR(&b, sizeof b, cpg_lwr_update_run(&b, ph, NULL, tt, N), CPG_ERR_ARG);
    CPG_ENSURE_PROGRAMMER_ERROR(&b, sizeof b, cpg_lwr_update_run(&b, ph, rr, NULL, N), CPG_ERR_ARG);
    CPG_ENSURE_PROGRAMMER_ERROR(&b, sizeof b, cpg_lwr_update_run(NULL, ph, rr, tt, N), CPG_ERR_ARG);
    CPG_ENSURE(b.n_updates == a.n_updates && memcmp(a.w, b.w, sizeof(cpg_scalar) * 2 * NB) == 0);
    d.learn = false;
    CPG_ENSURE_OK(cpg_lwr_init(&b, &d, storage2, CPG_LWR_STORAGE_LEN(NB, 0)));
    CPG_ENSURE_STATUS(cpg_lwr_update_run(&b, ph, rr, tt, 1), CPG_ERR_STATE);
    return 0;
}

/* Snapshot of the struct and its storage, for the error-contract checks. */
static unsigned char snap[sizeof(cpg_lwr) + sizeof storage];
static void take(const cpg_lwr *lwr)
{
    memcpy(snap, lwr, sizeof *lwr);
    memcpy(snap + sizeof *lwr, storage, sizeof storage);
}
static int same(const cpg_lwr *lwr)
{
    return memcmp(snap, lwr, sizeof *lwr) == 0 &&
           memcmp(snap + sizeof *lwr, storage, sizeof storage) == 0;
}
#define ENSURE_LWR_UNCHANGED(call, st)                                                             \
    do                                                                                             \
    {                                                                                              \
        take(&lwr);                                                                                \
        CPG_ENSURE_STATUS(call, st);                                                               \
        CPG_ENSURE(same(&lwr));                                                                    \
    } while (0)

static int test_lwr_bad_inputs(void)
{
    cpg_lwr_def d = cpg_lwr_default_def();
    cpg_lwr lwr;
    if (init_lwr(&lwr, &d))
        return 1;
    for (int i = 0; i < 50; ++i)
        CPG_ENSURE_OK(cpg_lwr_update(&lwr, S(0.13 * i), S(1.0), S(0.2)));
    const size_t len = sizeof storage / sizeof storage[0];
    long a0 = cpg_test_asserts;

    /* init */
    ENSURE_LWR_UNCHANGED(cpg_lwr_init(NULL, &d, storage, len), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_init(&lwr, NULL, storage, len), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_init(&lwr, &d, NULL, len), CPG_ERR_ARG);
    cpg_lwr_def bad = d;
    bad.internal_cookie = 1;
    ENSURE_LWR_UNCHANGED(cpg_lwr_init(&lwr, &bad, storage, len), CPG_ERR_ARG);
    CPG_ENSURE(cpg_test_asserts == a0 + 4);
    const int bad_n[] = {-1, 0, 1, CPG_LWR_MAX_BASIS + 1};
    for (int i = 0; i < 4; ++i)
    {
        bad = d;
        bad.n_basis = bad_n[i];
        ENSURE_LWR_UNCHANGED(cpg_lwr_init(&lwr, &bad, storage, len), CPG_ERR_ARG);
    }
    bad = d;
    bad.kernel = (cpg_kernel)7;
    ENSURE_LWR_UNCHANGED(cpg_lwr_init(&lwr, &bad, storage, len), CPG_ERR_ARG);
    const double bad_h[] = {0.0, -1.0};
    for (int i = 0; i < 2; ++i)
    {
        bad = d;
        bad.h = S(bad_h[i]);
        ENSURE_LWR_UNCHANGED(cpg_lwr_init(&lwr, &bad, storage, len), CPG_ERR_ARG);
    }
    const double bad_psi[] = {0.0, -0.1, 1.0, 2.0};
    for (int i = 0; i < 4; ++i)
    {
        bad = d;
        bad.psi_min = S(bad_psi[i]);
        ENSURE_LWR_UNCHANGED(cpg_lwr_init(&lwr, &bad, storage, len), CPG_ERR_ARG);
    }
    const double bad_lambda[] = {0.0, -0.5, 1.01};
    for (int i = 0; i < 3; ++i)
    {
        bad = d;
        bad.lambda = S(bad_lambda[i]);
        ENSURE_LWR_UNCHANGED(cpg_lwr_init(&lwr, &bad, storage, len), CPG_ERR_ARG);
    }
    bad = d;
    bad.p0 = S(0.0);
    ENSURE_LWR_UNCHANGED(cpg_lwr_init(&lwr, &bad, storage, len), CPG_ERR_ARG);
    /* short storage, with and without learning; the max N needs the full buffer */
    ENSURE_LWR_UNCHANGED(cpg_lwr_init(&lwr, &d, storage, CPG_LWR_STORAGE_LEN(NB, 1) - 1),
                         CPG_ERR_STORAGE);
    bad = d;
    bad.learn = false;
    ENSURE_LWR_UNCHANGED(cpg_lwr_init(&lwr, &bad, storage, CPG_LWR_STORAGE_LEN(NB, 0) - 1),
                         CPG_ERR_STORAGE);
    ENSURE_LWR_UNCHANGED(cpg_lwr_init(&lwr, &d, storage, 0), CPG_ERR_STORAGE);

    /* activations, predict, update, fit, weights */
    cpg_scalar psi[NB], f = S(0.0), w[2 * NB];
    a0 = cpg_test_asserts;
    ENSURE_LWR_UNCHANGED(cpg_lwr_activations(NULL, S(0.0), psi, NB), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_activations(&lwr, S(0.0), NULL, NB), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_predict(NULL, S(0.0), S(1.0), &f), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_predict(&lwr, S(0.0), S(1.0), NULL), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_update(NULL, S(0.0), S(1.0), S(0.0)), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_fit_batch(NULL, bphi, br, bt, 10), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_fit_batch(&lwr, NULL, br, bt, 10), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_fit_batch(&lwr, bphi, NULL, bt, 10), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_fit_batch(&lwr, bphi, br, NULL, 10), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_set_weights(NULL, w, 2 * NB), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_set_weights(&lwr, NULL, 2 * NB), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_get_weights(NULL, w, 2 * NB), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_get_weights(&lwr, NULL, 2 * NB), CPG_ERR_ARG);
    CPG_ENSURE(cpg_test_asserts == a0 + 13);
    ENSURE_LWR_UNCHANGED(cpg_lwr_activations(&lwr, S(0.0), psi, NB - 1), CPG_ERR_STORAGE);
    for (int i = 0; i < 2 * NB; ++i)
        w[i] = S(0.1 * i);
    ENSURE_LWR_UNCHANGED(cpg_lwr_set_weights(&lwr, w, 2 * NB - 1), CPG_ERR_STORAGE);
    /* weights within +-CPG_LWR_WEIGHT_MAX (256 rad) only, both builds: one
     * beyond is refused, the largest accepted */
    w[3] = S(256.01);
    ENSURE_LWR_UNCHANGED(cpg_lwr_set_weights(&lwr, w, 2 * NB), CPG_ERR_ARG);
    w[3] = S(-256.01);
    ENSURE_LWR_UNCHANGED(cpg_lwr_set_weights(&lwr, w, 2 * NB), CPG_ERR_ARG);
    w[3] = cpg_neg(CPG_LWR_WEIGHT_MAX);
    {
        cpg_lwr lw = lwr;
        static cpg_scalar st[CPG_LWR_STORAGE_LEN(NB, true)];
        cpg_lwr_def dl = cpg_lwr_default_def();
        dl.n_basis = NB;
        dl.learn = true;
        CPG_ENSURE_OK(cpg_lwr_init(&lw, &dl, st, sizeof st / sizeof st[0]));
        CPG_ENSURE_OK(cpg_lwr_set_weights(&lw, w, 2 * NB));
        /* a batch solution beyond the range (targets of 1000 rad) is clamped
         * to it and counted */
        static cpg_scalar ph[400], rr[400], tt[400];
        for (int i = 0; i < 400; ++i)
        {
            ph[i] = S(0.0157 * i);
            rr[i] = S(1.0);
            tt[i] = S(1000.0);
        }
        CPG_ENSURE_OK(cpg_lwr_fit_batch(&lw, ph, rr, tt, 400));
        CPG_ENSURE(lw.n_saturated > 0);
        cpg_scalar wmax = S(0.0);
        for (int i = 0; i < 2 * NB; ++i)
            wmax = cpg_max(wmax, cpg_abs(lw.w[i]));
        CPG_ENSURE(wmax == CPG_LWR_WEIGHT_MAX);
        /* RLS never leaves the range either: updates that would are skipped */
        const uint32_t skipped = lw.n_skipped;
        for (int i = 0; i < 400; ++i)
            CPG_ENSURE_OK(cpg_lwr_update(&lw, ph[i], rr[i], S(30000.0)));
        CPG_ENSURE(lw.n_skipped > skipped);
        for (int i = 0; i < 2 * NB; ++i)
            CPG_ENSURE(cpg_abs(lw.w[i]) <= CPG_LWR_WEIGHT_MAX);
    }
    cpg_scalar w_before[2 * NB];
    memcpy(w_before, w, sizeof w);
    CPG_ENSURE_STATUS(cpg_lwr_get_weights(&lwr, w, 2 * NB - 1), CPG_ERR_STORAGE);
    CPG_ENSURE(memcmp(w, w_before, sizeof w) == 0);
    for (int i = 0; i < 10; ++i)
    {
        bphi[i] = S(0.5 * i);
        br[i] = S(1.0);
        bt[i] = S(0.1);
    }
    ENSURE_LWR_UNCHANGED(cpg_lwr_fit_batch(&lwr, bphi, br, bt, 0), CPG_ERR_ARG);
    cpg_lwr_reset(NULL); /* must not crash */

#if CPG_TEST_HAS_NAN
    const cpg_scalar nan = cpg_test_nan(), inf = cpg_test_inf();
    bad = d;
    bad.h = nan;
    ENSURE_LWR_UNCHANGED(cpg_lwr_init(&lwr, &bad, storage, len), CPG_ERR_NUMERIC);
    bad = d;
    bad.psi_min = inf;
    ENSURE_LWR_UNCHANGED(cpg_lwr_init(&lwr, &bad, storage, len), CPG_ERR_NUMERIC);
    bad = d;
    bad.lambda = nan;
    ENSURE_LWR_UNCHANGED(cpg_lwr_init(&lwr, &bad, storage, len), CPG_ERR_NUMERIC);
    bad = d;
    bad.p0 = inf;
    ENSURE_LWR_UNCHANGED(cpg_lwr_init(&lwr, &bad, storage, len), CPG_ERR_NUMERIC);
    ENSURE_LWR_UNCHANGED(cpg_lwr_activations(&lwr, nan, psi, NB), CPG_ERR_NUMERIC);
    ENSURE_LWR_UNCHANGED(cpg_lwr_predict(&lwr, inf, S(1.0), &f), CPG_ERR_NUMERIC);
    ENSURE_LWR_UNCHANGED(cpg_lwr_predict(&lwr, S(1.0), nan, &f), CPG_ERR_NUMERIC);
    ENSURE_LWR_UNCHANGED(cpg_lwr_update(&lwr, nan, S(1.0), S(0.0)), CPG_ERR_NUMERIC);
    ENSURE_LWR_UNCHANGED(cpg_lwr_update(&lwr, S(1.0), inf, S(0.0)), CPG_ERR_NUMERIC);
    ENSURE_LWR_UNCHANGED(cpg_lwr_update(&lwr, S(1.0), S(1.0), nan), CPG_ERR_NUMERIC);
    /* a bad sample anywhere in the batch, including the last */
    for (int at = 0; at < 10; at += 9)
    {
        for (int which = 0; which < 3; ++which)
        {
            cpg_scalar *arr = which == 0 ? bphi : (which == 1 ? br : bt);
            cpg_scalar keep = arr[at];
            arr[at] = nan;
            ENSURE_LWR_UNCHANGED(cpg_lwr_fit_batch(&lwr, bphi, br, bt, 10), CPG_ERR_NUMERIC);
            arr[at] = keep;
        }
    }
    w[7] = inf;
    ENSURE_LWR_UNCHANGED(cpg_lwr_set_weights(&lwr, w, 2 * NB), CPG_ERR_NUMERIC);
#endif
    /* and it still learns */
    CPG_ENSURE_OK(cpg_lwr_fit_batch(&lwr, bphi, br, bt, 10));
    return 0;
}

/* cpg_lwr_basis: evaluating the kernels once and reusing them gives exactly
 * (bit for bit) cpg_lwr_predict and cpg_lwr_update, in both builds. Reference:
 * the per-call functions on an identical regressor. */
static cpg_scalar storage_b[CPG_LWR_STORAGE_LEN(NB, 1)];
static int test_lwr_basis_same_as_direct(void)
{
    cpg_lwr a, b;
    cpg_lwr_def d = cpg_lwr_default_def();
    CPG_ENSURE_OK(cpg_lwr_init(&a, &d, storage, sizeof storage / sizeof storage[0]));
    CPG_ENSURE_OK(cpg_lwr_init(&b, &d, storage_b, sizeof storage_b / sizeof storage_b[0]));
    for (int i = 0; i < 3000; ++i)
    {
        const cpg_scalar phi = S(0.00731 * i), r = S(0.7), t = S(0.4 * sin(0.00731 * i));
        cpg_lwr_basis basis;
        cpg_scalar fa, fb;
        CPG_ENSURE_OK(cpg_lwr_predict(&a, phi, r, &fa));
        CPG_ENSURE_OK(cpg_lwr_basis_eval(&b, phi, &basis));
        CPG_ENSURE_OK(cpg_lwr_predict_basis(&b, &basis, r, &fb));
        CPG_ENSURE(memcmp(&fa, &fb, sizeof fa) == 0);
        CPG_ENSURE_OK(cpg_lwr_update(&a, phi, r, t));
        CPG_ENSURE_OK(cpg_lwr_update_basis(&b, &basis, r, t));
    }
    CPG_ENSURE(memcmp(a.w, b.w, sizeof(cpg_scalar) * 2 * NB) == 0);
    CPG_ENSURE(memcmp(a.P, b.P, sizeof(cpg_scalar) * 3 * NB) == 0);
    CPG_ENSURE(a.n_updates == b.n_updates && a.n_updates > 0);
    /* a basis of other kernels is refused */
    cpg_lwr_basis basis;
    CPG_ENSURE_OK(cpg_lwr_basis_eval(&b, S(1.0), &basis));
    cpg_lwr c;
    cpg_lwr_def dc = d;
    dc.h = S(30.0);
    CPG_ENSURE_OK(cpg_lwr_init(&c, &dc, storage, sizeof storage / sizeof storage[0]));
    cpg_scalar f;
    CPG_ENSURE(cpg_lwr_predict_basis(&c, &basis, S(1.0), &f) == CPG_ERR_ARG);
    /* wide kernels (window > CPG_LWR_MAX_WINDOW) are not held by a basis */
    cpg_lwr_def dw = d;
    dw.n_basis = 128;
    dw.h = S(1.0);
    CPG_ENSURE_OK(cpg_lwr_init(&c, &dw, storage, sizeof storage / sizeof storage[0]));
    CPG_ENSURE(2 * c.n_half + 1 > CPG_LWR_MAX_WINDOW);
    CPG_ENSURE(cpg_lwr_basis_eval(&c, S(1.0), &basis) == CPG_ERR_STORAGE);
    return 0;
}

/* cpg_lwr_predict_pair (the controller's tick: hip and knee regressors of one
 * leg, kernels evaluated once) against the independent basis path
 * (cpg_lwr_basis_eval + cpg_lwr_predict_basis of each regressor), bit for bit,
 * for shared and own centre tables and the Gaussian kernel; refusals leave
 * both outputs as they were. */
static int test_lwr_predict_pair(void)
{
    static cpg_scalar st_a[CPG_LWR_STORAGE_LEN(NB, 0)], st_b[CPG_LWR_SHARED_STORAGE_LEN(NB, 0)];
    static cpg_scalar st_g[CPG_LWR_STORAGE_LEN(NB, 0)], st_h[CPG_LWR_STORAGE_LEN(NB, 0)];
    cpg_lwr_def d = cpg_lwr_default_def();
    d.learn = false;
    cpg_lwr a, b, g, g2;
    CPG_ENSURE_OK(cpg_lwr_init(&a, &d, st_a, CPG_LWR_STORAGE_LEN(NB, 0)));
    CPG_ENSURE_OK(cpg_lwr_init_shared(&b, &d, st_b, CPG_LWR_SHARED_STORAGE_LEN(NB, 0), &a));
    cpg_lwr_def dg = d;
    dg.kernel = CPG_KERNEL_GAUSSIAN;
    dg.h = S(43.9);
    CPG_ENSURE_OK(cpg_lwr_init(&g, &dg, st_g, CPG_LWR_STORAGE_LEN(NB, 0)));
    CPG_ENSURE_OK(cpg_lwr_init(&g2, &dg, st_h, CPG_LWR_STORAGE_LEN(NB, 0)));
    cpg_scalar wa[2 * NB], wb[2 * NB];
    for (int k = 0; k < 2 * NB; ++k)
    {
        wa[k] = S(0.4 * sin(0.7 * k) - 0.05);
        wb[k] = S(0.3 * cos(1.3 * k) + 0.1);
    }
    CPG_ENSURE_OK(cpg_lwr_set_weights(&a, wa, 2 * NB));
    CPG_ENSURE_OK(cpg_lwr_set_weights(&b, wb, 2 * NB));
    CPG_ENSURE_OK(cpg_lwr_set_weights(&g, wa, 2 * NB));
    CPG_ENSURE_OK(cpg_lwr_set_weights(&g2, wb, 2 * NB));
    const cpg_lwr *pairs[2][2] = {{&a, &b}, {&g, &g2}};
    for (int p = 0; p < 2; ++p)
        for (int i = -400; i < 2400; ++i)
        {
            const cpg_scalar phi = S(0.00731 * i), ra = S(0.7), rb = S(0.35 + 0.0001 * i);
            cpg_lwr_basis basis;
            cpg_scalar fa = S(0.0), fb = S(0.0), ea = S(0.0), eb = S(0.0);
            CPG_ENSURE_OK(cpg_lwr_predict_pair(pairs[p][0], pairs[p][1], phi, ra, rb, &fa, &fb));
            CPG_ENSURE_OK(cpg_lwr_basis_eval(pairs[p][0], phi, &basis));
            CPG_ENSURE_OK(cpg_lwr_predict_basis(pairs[p][0], &basis, ra, &ea));
            CPG_ENSURE_OK(cpg_lwr_predict_basis(pairs[p][1], &basis, rb, &eb));
            CPG_ENSURE(memcmp(&fa, &ea, sizeof fa) == 0 && memcmp(&fb, &eb, sizeof fb) == 0);
        }
    /* refusals: other kernels, a phase or an amplitude out of range; outputs unchanged */
    const cpg_scalar keep = S(1.25);
    cpg_scalar fa = keep, fb = keep;
    CPG_ENSURE_STATUS(cpg_lwr_predict_pair(&a, &g, S(1.0), S(0.7), S(0.7), &fa, &fb), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_predict_pair(&a, &b, S(40000.0), S(0.7), S(0.7), &fa, &fb),
                      CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_predict_pair(&a, &b, S(1.0), S(0.7), S(101.0), &fa, &fb),
                      CPG_ERR_ARG);
#if CPG_TEST_HAS_NAN
    CPG_ENSURE_STATUS(cpg_lwr_predict_pair(&a, &b, S(1.0), cpg_test_nan(), S(0.7), &fa, &fb),
                      CPG_ERR_NUMERIC);
#endif
    /* each kernel property alone: N, the window (psi_min), h, the shape (h = 110 gives
     * both shapes a window of 3 at N = 25) */
    static cpg_scalar st_c[CPG_LWR_STORAGE_LEN(NB + 1, 0)];
    cpg_lwr c, c2;
    for (int k = 0; k < 4; ++k)
    {
        cpg_lwr_def da = d, dc = d;
        if (k == 0)
            dc.n_basis = NB + 1;
        else if (k == 1)
            dc.psi_min = S(0.3);
        else if (k == 2)
            dc.h = S(62.0);
        else
        {
            da.h = S(110.0);
            dc.h = S(110.0);
            dc.kernel = CPG_KERNEL_GAUSSIAN;
        }
        CPG_ENSURE_OK(cpg_lwr_init(&c, &da, st_g, CPG_LWR_STORAGE_LEN(NB, 0)));
        CPG_ENSURE_OK(cpg_lwr_init(&c2, &dc, st_c, CPG_LWR_STORAGE_LEN(NB + 1, 0)));
        CPG_ENSURE(k < 2 || c.n_half == c2.n_half);
        CPG_ENSURE(k != 1 || c.n_half != c2.n_half);
        CPG_ENSURE_STATUS(cpg_lwr_predict_pair(&c, &c2, S(1.0), S(0.7), S(0.7), &fa, &fb),
                          CPG_ERR_ARG);
    }
    const long a0 = cpg_test_asserts;
    CPG_ENSURE_STATUS(cpg_lwr_predict_pair(NULL, &b, S(1.0), S(0.7), S(0.7), &fa, &fb),
                      CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_predict_pair(&a, NULL, S(1.0), S(0.7), S(0.7), &fa, &fb),
                      CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_predict_pair(&a, &b, S(1.0), S(0.7), S(0.7), NULL, &fb), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_predict_pair(&a, &b, S(1.0), S(0.7), S(0.7), &fa, NULL), CPG_ERR_ARG);
    CPG_ENSURE(cpg_test_asserts == a0 + 4);
    CPG_ENSURE(fa == keep && fb == keep);
    return 0;
}

/* The first kernel of the window (cpg_lwr_basis.k0) is the nearest centre,
 * floor((2 phi + dc) / (2 dc)), less n_half, modulo N: in fixed point exactly,
 * over phases 7 LSB apart across [0, 2pi) for kernel counts from 2 to 256 (the
 * Cortex-M0 build finds it without a division, lwr.c). */
static int test_lwr_window_start(void)
{
#if defined(CPG_FIXED_POINT)
    static const int counts[] = {2, 3, 7, 25, 50, 128, 256};
    for (size_t c = 0; c < sizeof counts / sizeof counts[0]; ++c)
    {
        cpg_lwr_def d = cpg_lwr_default_def();
        d.learn = false;
        d.n_basis = counts[c];
        d.h = S(2.5 * counts[c]);
        cpg_lwr lwr;
        CPG_ENSURE_OK(cpg_lwr_init(&lwr, &d, storage, sizeof storage / sizeof storage[0]));
        const int64_t dc = lwr.dc, n = lwr.n_basis;
        for (int32_t x = 0; x < CPG_TWO_PI; x += 7)
        {
            cpg_lwr_basis basis;
            CPG_ENSURE_OK(cpg_lwr_basis_eval(&lwr, x, &basis));
            const int64_t k = (2 * (int64_t)x + dc) / (2 * dc) - lwr.n_half;
            CPG_ENSURE(basis.k0 == (int)(((k % n) + n) % n));
        }
    }
#endif
    return 0;
}

/* cpg_lwr_init_shared: a regressor on another's centre tables needs 5 N (2 N
 * without learning) elements and predicts as an independent one. */
static int test_lwr_init_shared(void)
{
    cpg_lwr own, shared;
    cpg_lwr_def d = cpg_lwr_default_def();
    CPG_ENSURE(CPG_LWR_SHARED_STORAGE_LEN(NB, 1) == 5u * NB);
    CPG_ENSURE(CPG_LWR_SHARED_STORAGE_LEN(NB, 0) == 2u * NB);
    CPG_ENSURE_OK(cpg_lwr_init(&own, &d, storage_b, sizeof storage_b / sizeof storage_b[0]));
    static cpg_scalar st[5 * NB];
    CPG_ENSURE(cpg_lwr_init_shared(&shared, &d, st, 5 * NB - 1, &own) == CPG_ERR_STORAGE);
    cpg_lwr_def d2 = d;
    d2.n_basis = NB + 1;
    CPG_ENSURE(cpg_lwr_init_shared(&shared, &d2, st, 5 * NB, &own) == CPG_ERR_ARG);
    /* centres with their tables missing (not an initialised regressor) */
    cpg_lwr bare = own;
    bare.sin_c = NULL;
    CPG_ENSURE_UNCHANGED(&shared, sizeof shared,
                         cpg_lwr_init_shared(&shared, &d, st, 5 * NB, &bare), CPG_ERR_ARG);
    bare.cos_c = NULL;
    CPG_ENSURE_UNCHANGED(&shared, sizeof shared,
                         cpg_lwr_init_shared(&shared, &d, st, 5 * NB, &bare), CPG_ERR_ARG);
    CPG_ENSURE_OK(cpg_lwr_init_shared(&shared, &d, st, 5 * NB, &own));
    CPG_ENSURE(shared.cos_c == own.cos_c && shared.P != NULL);
    cpg_scalar w[2 * NB];
    for (int k = 0; k < 2 * NB; ++k)
        w[k] = S(0.1 * k - 2.0);
    CPG_ENSURE_OK(cpg_lwr_set_weights(&own, w, 2 * NB));
    CPG_ENSURE_OK(cpg_lwr_set_weights(&shared, w, 2 * NB));
    for (int i = 0; i < 100; ++i)
    {
        cpg_scalar fa, fb;
        CPG_ENSURE_OK(cpg_lwr_predict(&own, S(0.063 * i), S(0.9), &fa));
        CPG_ENSURE_OK(cpg_lwr_predict(&shared, S(0.063 * i), S(0.9), &fb));
        CPG_ENSURE(memcmp(&fa, &fb, sizeof fa) == 0);
    }
    return 0;
}

/* A Gaussian width of 1e-30 (undefined behaviour in the
 * float window computation: a float-to-int overflow) is refused in both
 * builds, and the narrowest accepted width gives the whole-circle window. A
 * batch fit with r = 1e20 (NaN weights and P with CPG_OK before) is refused
 * with the regressor unchanged; r = 3e38 in predict (inf before) too. Samples
 * piled on one phase (the worst case for float cancellation in det A) give
 * finite weights and a positive definite P. */
static int test_lwr_range_limits(void)
{
    cpg_lwr lwr;
    cpg_lwr_def d = cpg_lwr_default_def();
    d.kernel = CPG_KERNEL_GAUSSIAN;
    d.h = S(1e-30);
    CPG_ENSURE_STATUS(cpg_lwr_init(&lwr, &d, storage, CPG_LWR_STORAGE_LEN(NB, 1)), CPG_ERR_ARG);
    d.h = S(1e5);
    CPG_ENSURE_STATUS(cpg_lwr_init(&lwr, &d, storage, CPG_LWR_STORAGE_LEN(NB, 1)), CPG_ERR_ARG);
    d.h = CPG_LWR_H_MIN;
    CPG_ENSURE_OK(cpg_lwr_init(&lwr, &d, storage, CPG_LWR_STORAGE_LEN(NB, 1)));
    CPG_ENSURE(lwr.n_half == (NB - 1) / 2);
    d = cpg_lwr_default_def();
    CPG_ENSURE_OK(cpg_lwr_init(&lwr, &d, storage, CPG_LWR_STORAGE_LEN(NB, 1)));
    for (int i = 0; i < 100; ++i)
    {
        bphi[i] = S(0.06 * i);
        br[i] = S(1.0);
        bt[i] = S(0.3);
    }
    CPG_ENSURE_OK(cpg_lwr_fit_batch(&lwr, bphi, br, bt, 100));
    br[50] = S(1e20); /* Q16.16: saturates to the rail, out of range there too */
    ENSURE_LWR_UNCHANGED(cpg_lwr_fit_batch(&lwr, bphi, br, bt, 100), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_update_run(&lwr, bphi, br, bt, 100), CPG_ERR_ARG);
    br[50] = S(1.0);
    bt[7] = S(40000.0);
    ENSURE_LWR_UNCHANGED(cpg_lwr_fit_batch(&lwr, bphi, br, bt, 100), CPG_ERR_ARG);
    bt[7] = S(0.3);
    cpg_scalar f;
    ENSURE_LWR_UNCHANGED(cpg_lwr_predict(&lwr, S(1.0), S(3e38), &f), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_update(&lwr, S(1.0), S(1.0), S(3e38)), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_predict(&lwr, S(40000.0), S(1.0), &f), CPG_ERR_ARG);
    static cpg_scalar w_out[2 * NB];
    for (int i = 0; i < 2 * NB; ++i)
        w_out[i] = S(i == 3 ? 32768.5 : 0.1);
    ENSURE_LWR_UNCHANGED(cpg_lwr_set_weights(&lwr, w_out, 2 * NB), CPG_ERR_ARG);
    for (int i = 0; i < MAXN; ++i)
    {
        bphi[i] = S(0.7);
        br[i] = CPG_LWR_R_MAX;
        bt[i] = S(i % 2 ? 2000.0 : -1000.0);
    }
    CPG_ENSURE_OK(cpg_lwr_fit_batch(&lwr, bphi, br, bt, MAXN));
    for (int k = 0; k < NB; ++k)
    {
        const double p00 = D(lwr.P[3 * k]), p01 = D(lwr.P[3 * k + 1]), p11 = D(lwr.P[3 * k + 2]);
        CPG_ENSURE(isfinite(D(lwr.w[2 * k])) && isfinite(D(lwr.w[2 * k + 1])));
        CPG_ENSURE(isfinite(p00) && isfinite(p01) && isfinite(p11));
        CPG_ENSURE(p00 > 0.0 && p11 > 0.0 && p00 * p11 - p01 * p01 >= 0.0);
    }
    CPG_ENSURE_OK(cpg_lwr_predict(&lwr, S(0.7), CPG_LWR_R_MAX, &f));
    CPG_ENSURE(isfinite(D(f)));
    return 0;
}

/* The basis calls' errors: NULL, a basis of other kernels (each field that
 * makes one), learning off, samples out of range; the regressor unchanged. */
static int test_lwr_basis_errors(void)
{
    cpg_lwr lwr, other;
    cpg_lwr_def d = cpg_lwr_default_def();
    CPG_ENSURE_OK(cpg_lwr_init(&lwr, &d, storage, CPG_LWR_STORAGE_LEN(NB, 1)));
    cpg_lwr_basis basis, bad;
    CPG_ENSURE_OK(cpg_lwr_basis_eval(&lwr, S(1.0), &basis));
    cpg_scalar f;
    const long a0 = cpg_test_asserts;
    CPG_ENSURE_STATUS(cpg_lwr_basis_eval(NULL, S(1.0), &basis), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_predict_basis(NULL, &basis, S(1.0), &f), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_update_basis(NULL, &basis, S(1.0), S(0.0)), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_update_basis(&lwr, NULL, S(1.0), S(0.0)), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_init_shared(&other, &d, storage_b, CPG_LWR_STORAGE_LEN(NB, 1), NULL),
                      CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_update_run(&lwr, NULL, br, bt, 1), CPG_ERR_ARG);
    CPG_ENSURE(cpg_test_asserts == a0 + 6);
    for (int k = 0; k < 5; ++k)
    {
        bad = basis;
        if (k == 0)
            bad.n_basis = NB + 1;
        else if (k == 1)
            bad.n_win = basis.n_win + 2;
        else if (k == 2)
            bad.h = S(1.0);
        else if (k == 3)
            bad.kernel = CPG_KERNEL_GAUSSIAN;
        else
            bad.k0 = NB;
        ENSURE_LWR_UNCHANGED(cpg_lwr_predict_basis(&lwr, &bad, S(1.0), &f), CPG_ERR_ARG);
        ENSURE_LWR_UNCHANGED(cpg_lwr_update_basis(&lwr, &bad, S(1.0), S(0.0)), CPG_ERR_ARG);
    }
    ENSURE_LWR_UNCHANGED(cpg_lwr_predict_basis(&lwr, &basis, S(101.0), &f), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_update_basis(&lwr, &basis, S(1.0), S(40000.0)), CPG_ERR_ARG);
    ENSURE_LWR_UNCHANGED(cpg_lwr_basis_eval(&lwr, S(40000.0), &basis), CPG_ERR_ARG);
    /* shared tables of a regressor of another size */
    cpg_lwr_def d2 = d;
    d2.n_basis = NB + 1;
    CPG_ENSURE_STATUS(cpg_lwr_init_shared(&other, &d2, storage_b, CPG_LWR_STORAGE_LEN(NB, 1), &lwr),
                      CPG_ERR_ARG);
    d.learn = false;
    CPG_ENSURE_OK(cpg_lwr_init(&lwr, &d, storage, CPG_LWR_STORAGE_LEN(NB, 1)));
    ENSURE_LWR_UNCHANGED(cpg_lwr_update_basis(&lwr, &basis, S(1.0), S(0.0)), CPG_ERR_STATE);
    /* a kernel so wide that the window is the whole circle minus none: the
     * narrowest window is 3 kernels */
    d = cpg_lwr_default_def();
    d.h = CPG_LWR_H_MAX;
    CPG_ENSURE_OK(cpg_lwr_init(&lwr, &d, storage, CPG_LWR_STORAGE_LEN(NB, 1)));
    CPG_ENSURE(lwr.n_half == 1);
    cpg_lwr_reset(NULL);
    return 0;
}

/* Every pointer argument of the batch and basis calls is checked. */
static int test_lwr_null_arguments(void)
{
    cpg_lwr lwr, other;
    cpg_lwr_def d = cpg_lwr_default_def();
    CPG_ENSURE_OK(cpg_lwr_init(&lwr, &d, storage, CPG_LWR_STORAGE_LEN(NB, 1)));
    cpg_lwr_basis basis;
    cpg_scalar f;
    const size_t len = CPG_LWR_STORAGE_LEN(NB, 1);
    const long a0 = cpg_test_asserts;
    CPG_ENSURE_STATUS(cpg_lwr_init_shared(NULL, &d, storage_b, len, &lwr), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_init_shared(&other, NULL, storage_b, len, &lwr), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_init_shared(&other, &d, NULL, len, &lwr), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_basis_eval(&lwr, S(0.0), NULL), CPG_ERR_ARG);
    CPG_ENSURE_OK(cpg_lwr_basis_eval(&lwr, S(0.0), &basis));
    CPG_ENSURE_STATUS(cpg_lwr_predict_basis(&lwr, NULL, S(1.0), &f), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_predict_basis(&lwr, &basis, S(1.0), NULL), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_fit_batch(NULL, bphi, br, bt, 1), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_fit_batch(&lwr, NULL, br, bt, 1), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_fit_batch(&lwr, bphi, NULL, bt, 1), CPG_ERR_ARG);
    CPG_ENSURE_STATUS(cpg_lwr_fit_batch(&lwr, bphi, br, NULL, 1), CPG_ERR_ARG);
    CPG_ENSURE(cpg_test_asserts == a0 + 10);
    /* centres without tables (a zeroed struct) are refused */
    memset(&other, 0, sizeof other);
    other.n_basis = NB;
    CPG_ENSURE_STATUS(cpg_lwr_init_shared(&lwr, &d, storage_b, len, &other), CPG_ERR_ARG);
    memset(&other, 0, sizeof other);
    cpg_lwr_reset(&other); /* no storage: nothing to reset */
    CPG_ENSURE(other.n_updates == 0);
    return 0;
}

int main(int argc, char **argv)
{
    cpg_test_init(argc, argv);
    int cpg_failures = 0;
    CPG_RUN(test_lwr_defaults);
    CPG_RUN(test_lwr_kernels_golden);
    CPG_RUN(test_lwr_kernel_shape);
    CPG_RUN(test_lwr_predict_golden);
    CPG_RUN(test_lwr_predict_partition_of_unity);
    CPG_RUN(test_lwr_predict_at_kernel_centres);
    CPG_RUN(test_lwr_predict_partition_drawn);
    CPG_RUN(test_lwr_batch_golden);
    CPG_RUN(test_lwr_rls_matches_batch);
    CPG_RUN(test_lwr_p_bounded);
    CPG_RUN(test_lwr_update_gate);
    CPG_RUN(test_lwr_learn_off);
    CPG_RUN(test_lwr_update_run);
    CPG_RUN(test_lwr_bad_inputs);
    CPG_RUN(test_lwr_basis_same_as_direct);
    CPG_RUN(test_lwr_init_shared);
    CPG_RUN(test_lwr_predict_pair);
    CPG_RUN(test_lwr_window_start);
    CPG_RUN(test_lwr_range_limits);
    CPG_RUN(test_lwr_basis_errors);
    CPG_RUN(test_lwr_null_arguments);
    return cpg_test_finish(cpg_failures);
}
