// SPDX-License-Identifier: Apache-2.0
#include "cpg/lwr.h"

#include "core.h"

#include <string.h>

/* Fixed point: P_k is kept in its own Q format, LWR_P_FRAC fractional bits
 * (range +-128, resolution 6e-8), because after a few gait cycles its entries
 * are ~1e-3, which Q16.16 would resolve to 1 %, and because P x x^T P
 * overflows any 32-bit format when P ~ p0 = 1e4. The fixed build therefore
 * caps p0 at LWR_P0_MAX (default 100; the float default 1e4 is
 * unrepresentable). The helpers below reduce to the plain float operations in
 * the float build, so its arithmetic is unchanged. */
#if defined(CPG_FIXED_POINT)
#define LWR_P_FRAC 24
#define LWR_P0_MAX CPG_S(127.0)
/* Q16.16 -> P format, saturated. */
static cpg_scalar lwr_p_of(cpg_scalar s)
{
    return cpg_mul_shift(s, CPG_S(256.0), CPG_FRAC_BITS);
}
/* P-format value times a Q16.16 value, result in Q16.16. */
static cpg_scalar lwr_mul_p(cpg_scalar p, cpg_scalar a)
{
    return cpg_mul_shift(p, a, LWR_P_FRAC);
}
/* g a b with a, b and the result in P format, given ga = g a: (g a) b never
 * overflows (g a b <= P_00 for the RLS terms). */
static cpg_scalar lwr_gab(cpg_scalar g, cpg_scalar ga, cpg_scalar a, cpg_scalar b)
{
    (void)g;
    (void)a;
    return cpg_mul_shift(ga, b, LWR_P_FRAC);
}
#else
#define LWR_P0_MAX CPG_VALUE_MAX
static cpg_scalar lwr_p_of(cpg_scalar s)
{
    return s;
}
static cpg_scalar lwr_mul_p(cpg_scalar p, cpg_scalar a)
{
    return cpg_mul(p, a);
}
static cpg_scalar lwr_gab(cpg_scalar g, cpg_scalar ga, cpg_scalar a, cpg_scalar b)
{
    (void)ga;
    return cpg_mul(g, cpg_mul(a, b));
}
#endif

size_t cpg_lwr_storage_len(int n_basis, bool learn)
{
    if (n_basis < 2 || n_basis > CPG_LWR_MAX_BASIS)
        return 0;
    return CPG_LWR_STORAGE_LEN(n_basis, learn);
}

cpg_lwr_def cpg_lwr_default_def(void)
{
    cpg_lwr_def d;
    memset(&d, 0, sizeof d); /* the padding too: defs compare byte for byte */
    d.n_basis = 25;
    d.kernel = CPG_KERNEL_VON_MISES;
    d.h = CPG_S(62.5); /* 2.5 N, docs/paper.md 1.3 */
    d.psi_min = CPG_S(0.001);
    d.learn = true;
    d.lambda = CPG_S(1.0);
#if defined(CPG_FIXED_POINT)
    d.p0 = CPG_S(100.0); /* P format range, see LWR_P_FRAC */
#else
    d.p0 = CPG_S(10000.0);
#endif
    d.internal_cookie = CPG_COOKIE;
    return d;
}

/* Kernels whose activation can reach psi_min lie within d_max of phi; phi is
 * within dc/2 of the nearest centre, so n_half = floor(d_max/dc + 1/2), at least 1. */
static int lwr_window_half(const cpg_lwr_def *def, cpg_scalar dc)
{
    cpg_scalar lnp = cpg_log(def->psi_min); /* < 0 */
    cpg_scalar d_max;
    if (def->kernel == CPG_KERNEL_VON_MISES)
    {
        cpg_scalar c = cpg_add(CPG_S(1.0), cpg_div(lnp, def->h));
        d_max = (c <= CPG_S(-1.0)) ? CPG_PI : cpg_acos(c);
    }
    else
    {
        /* no kernel is further than 2 pi away: the cap keeps the index
         * computation below in range for any width */
        d_max = cpg_min(cpg_sqrt(cpg_div(cpg_neg(lnp), def->h)), CPG_TWO_PI);
    }
    int n_half = cpg_floor_int(cpg_add(cpg_div(d_max, dc), CPG_S(0.5)));
    int max_half = (def->n_basis - 1) / 2;
    if (n_half < 1)
        n_half = 1;
    if (n_half > max_half)
        n_half = max_half;
    return n_half;
}

/* Validation shared by both inits (NULL pointers and cookie checked by the caller). */
static cpg_status lwr_check_def(const cpg_lwr_def *def)
{
    if (def->n_basis < 2 || def->n_basis > CPG_LWR_MAX_BASIS)
        return CPG_ERR_ARG;
    if (def->kernel != CPG_KERNEL_VON_MISES && def->kernel != CPG_KERNEL_GAUSSIAN)
        return CPG_ERR_ARG;
    cpg_status s = cpg_check_range(def->h, CPG_LWR_H_MIN, CPG_LWR_H_MAX);
    s = cpg_status_worst(s, cpg_check_range(def->psi_min, CPG_LWR_PSI_MIN_MIN, CPG_S(0.5)));
    s = cpg_status_worst(s, cpg_check_range(def->lambda, CPG_S(0.5), CPG_S(1.0)));
    s = cpg_status_worst(s, cpg_check_range(def->p0, CPG_S(1e-3), LWR_P0_MAX));
    return s;
}

/* Both inits (NULL pointers checked by the caller): own centre tables when
 * centres is NULL, else centres' tables. One body, so the window set-up (log,
 * acos) is compiled once. */
static cpg_status lwr_init_common(cpg_lwr *lwr, const cpg_lwr_def *def, cpg_scalar *storage,
                                  size_t storage_len, const cpg_lwr *centres)
{
    CPG_CHECK(def->internal_cookie == CPG_COOKIE, CPG_ERR_ARG);
    const cpg_status st = lwr_check_def(def);
    if (st != CPG_OK)
        return st;
    const int n = def->n_basis;
    if (centres != NULL &&
        (centres->n_basis != n || centres->cos_c == NULL || centres->sin_c == NULL))
        return CPG_ERR_ARG;
    const size_t need = centres != NULL ? CPG_LWR_SHARED_STORAGE_LEN(n, def->learn)
                                        : CPG_LWR_STORAGE_LEN(n, def->learn);
    if (storage_len < need)
        return CPG_ERR_STORAGE;

    cpg_scalar *const cos_c = centres != NULL ? centres->cos_c : NULL;
    cpg_scalar *const sin_c = centres != NULL ? centres->sin_c : NULL;
    (void)cpg_lwr_init_view(lwr, def, NULL); /* the fields of every regressor (one copy) */
    if (centres != NULL)
    {
        lwr->cos_c = cos_c; /* c_k = 2 pi k / N depends on N only */
        lwr->sin_c = sin_c;
        cpg_lwr_attach(lwr, storage, def->learn ? storage + 2 * n : NULL);
    }
    else
    {
        cpg_lwr_set_centres(lwr, storage + 2 * n, storage + 3 * n);
        cpg_lwr_attach(lwr, storage, def->learn ? storage + 4 * n : NULL);
    }
    return CPG_OK;
}

void cpg_lwr_attach(cpg_lwr *lwr, cpg_scalar *w, cpg_scalar *P)
{
    lwr->w = w;
    lwr->P = P;
    lwr->def.learn = P != NULL;
    cpg_lwr_reset(lwr);
}

void cpg_lwr_set_centres(cpg_lwr *lwr, cpg_scalar *cos_c, cpg_scalar *sin_c)
{
    lwr->cos_c = cos_c;
    lwr->sin_c = sin_c;
    for (int k = 0; k < lwr->n_basis; ++k)
    {
        cpg_scalar c = cpg_mul(cpg_from_int(k), lwr->dc);
        cpg_sincos(c, &sin_c[k], &cos_c[k]);
    }
}

cpg_status cpg_lwr_init_view(cpg_lwr *lwr, const cpg_lwr_def *def, const cpg_scalar *w)
{
    CPG_CHECK(lwr != NULL && def != NULL, CPG_ERR_ARG);
    CPG_CHECK(def->internal_cookie == CPG_COOKIE, CPG_ERR_ARG);
    const cpg_status st = lwr_check_def(def);
    if (st != CPG_OK)
        return st;
    memset(lwr, 0, sizeof *lwr);
    lwr->def.h = def->h;
    lwr->def.psi_min = def->psi_min;
    lwr->def.lambda = def->lambda;
    lwr->def.p0 = def->p0;
    lwr->def.kernel = (uint8_t)def->kernel; /* validated above */
    lwr->def.learn = false;
    lwr->n_basis = def->n_basis;
    lwr->dc = cpg_div(CPG_TWO_PI, cpg_from_int(def->n_basis));
    lwr->n_half = lwr_window_half(def, lwr->dc);
    lwr->w = (cpg_scalar *)(uintptr_t)w; /* read only: the view is used through const */
    return CPG_OK;
}

cpg_status cpg_lwr_init(cpg_lwr *lwr, const cpg_lwr_def *def, cpg_scalar *storage,
                        size_t storage_len)
{
    CPG_CHECK(lwr != NULL && def != NULL && storage != NULL, CPG_ERR_ARG);
    return lwr_init_common(lwr, def, storage, storage_len, NULL);
}

cpg_status cpg_lwr_init_shared(cpg_lwr *lwr, const cpg_lwr_def *def, cpg_scalar *storage,
                               size_t storage_len, const cpg_lwr *centres)
{
    CPG_CHECK(lwr != NULL && def != NULL && storage != NULL && centres != NULL, CPG_ERR_ARG);
    return lwr_init_common(lwr, def, storage, storage_len, centres);
}

void cpg_lwr_reset(cpg_lwr *lwr)
{
    if (lwr == NULL || lwr->w == NULL)
        return;
    memset(lwr->w, 0, sizeof(cpg_scalar) * 2u * (size_t)lwr->n_basis);
    if (lwr->P != NULL)
    {
        for (int k = 0; k < lwr->n_basis; ++k)
        {
            lwr->P[3 * k] = lwr_p_of(lwr->def.p0);
            lwr->P[3 * k + 1] = CPG_S(0.0);
            lwr->P[3 * k + 2] = lwr_p_of(lwr->def.p0);
        }
    }
    lwr->n_updates = 0;
    lwr->n_skipped = 0;
    lwr->n_saturated = 0;
}

/* Activation of kernel k at wrapped phase phi_w (cos/sin of phi given). */
/* cos(phi - c) - 1 <= 0, bounded: from two rounded products cos(phi - c)
 * exceeds 1 by an LSB next to a kernel centre in Q16.16, and then psi =
 * exp(h (cd - 1)) > 1, which the kernel is not (and the window sums'
 * unchecked products assume: psi 1 + 450 LSB, N = 50, wrapped their 32-bit
 * product). Float: left as is, nothing wraps. */
static inline cpg_scalar lwr_cos_dist(cpg_scalar cd_minus_1)
{
#if defined(CPG_FIXED_POINT)
    return cd_minus_1 & (cd_minus_1 >> 31); /* min(x, 0) without a branch (>> as in scalar.h) */
#else
    return cd_minus_1;
#endif
}

static cpg_scalar lwr_psi(const cpg_lwr *lwr, int k, cpg_scalar phi_w, cpg_scalar cphi,
                          cpg_scalar sphi)
{
    if (lwr->def.kernel == CPG_KERNEL_VON_MISES)
    {
        /* cos(phi - c) = cos phi cos c + sin phi sin c: no trig per kernel (a
         * view without tables, cpg_lwr_init_view, computes cos c, sin c as
         * the tables hold them) */
        cpg_scalar cc, sc;
        if (lwr->cos_c != NULL)
        {
            cc = lwr->cos_c[k];
            sc = lwr->sin_c[k];
        }
        else
        {
            cpg_sincos(cpg_mul(cpg_from_int(k), lwr->dc), &sc, &cc);
        }
        const cpg_scalar cd = cpg_add(cpg_mul_unit(cc, cphi), cpg_mul_unit(sc, sphi));
        return cpg_exp(cpg_mul(lwr->def.h, lwr_cos_dist(cpg_sub(cd, CPG_S(1.0)))));
    }
    cpg_scalar d = cpg_sub(phi_w, cpg_mul(cpg_from_int(k), lwr->dc));
    return cpg_exp(cpg_neg(cpg_mul(lwr->def.h, cpg_mul(d, d))));
}

#if defined(CPG_SCALAR_SPLIT_MULDIV)
/* cpg_nearest_index(x, dc) for a wrapped phase x in [0, 2pi) on a core
 * without a divide instruction (Cortex-M0): dc is 2pi/N to 1/2 LSB, so
 * x N / 2pi, from one multiply by 2^33 / (4 pi 65536) = 10430.4, is within
 * 0.1 of the quotient (2x + dc) / (2 dc); one step either way makes it exact
 * (checked, else the division). num N < 2^29 and (num N >> 11) 10430 < 2^32. */
static int lwr_nearest_centre(cpg_scalar x, cpg_scalar dc, int n)
{
    /* x in [0, 2pi) (wrapped by every caller), dc = 2pi/N > 0 (init) */
    const uint32_t num = 2u * (uint32_t)x + (uint32_t)dc, den = 2u * (uint32_t)dc;
    uint32_t k = (((num * (uint32_t)n) >> 11) * 10430u) >> 22;
    if (k * den > num)
        --k;
    else if (num - k * den >= den)
        ++k;
    if (k * den <= num && num - k * den < den)
        return (int)k;
    return cpg_nearest_index(x, dc);
}
#else
static int lwr_nearest_centre(cpg_scalar x, cpg_scalar dc, int n)
{
    (void)n;
    return cpg_nearest_index(x, dc);
}
#endif

/* First kernel of the evaluation window around phi_w, in [0, N). */
static int lwr_window_start(const cpg_lwr *lwr, cpg_scalar phi_w)
{
    const int n = lwr->n_basis;
    int k0 = lwr_nearest_centre(phi_w, lwr->dc, n) - lwr->n_half;
    /* phi_w in [0, 2pi) puts the nearest centre in [0, N] and 0 <= n_half <= (N - 1) / 2
     * puts k0 in (-N, N] (N itself when n_half = 0, N = 2): one step either way, no
     * division (a library call on Cortex-M0) */
    if (k0 < 0)
        return k0 + n;
    return k0 < n ? k0 : k0 - n;
}

/* Range of one sample: phase and target within +-CPG_VALUE_MAX, amplitude
 * within +-CPG_LWR_R_MAX (so every product below stays finite in float). */
static cpg_status lwr_check_sample(cpg_scalar phi, cpg_scalar r, cpg_scalar target)
{
    cpg_status s = cpg_check_range(phi, cpg_neg(CPG_VALUE_MAX), CPG_VALUE_MAX);
    s = cpg_status_worst(s, cpg_check_range(r, cpg_neg(CPG_LWR_R_MAX), CPG_LWR_R_MAX));
    return cpg_status_worst(s, cpg_check_range(target, cpg_neg(CPG_VALUE_MAX), CPG_VALUE_MAX));
}

cpg_status cpg_lwr_activations(const cpg_lwr *lwr, cpg_scalar phi, cpg_scalar *psi, size_t n)
{
    CPG_CHECK(lwr != NULL && psi != NULL, CPG_ERR_ARG);
    if (n < (size_t)lwr->n_basis)
        return CPG_ERR_STORAGE;
    const cpg_status s = lwr_check_sample(phi, CPG_S(0.0), CPG_S(0.0));
    if (s != CPG_OK)
        return s;
    cpg_scalar phi_w = cpg_wrap_2pi(phi);
    cpg_scalar cphi, sphi;
    cpg_sincos(phi_w, &sphi, &cphi);
    for (int k = 0; k < lwr->n_basis; ++k)
        psi[k] = lwr_psi(lwr, k, phi_w, cphi, sphi);
    return CPG_OK;
}

/* Eq (6) from the window's sums: f = r (cos phi sum psi w0 + sin phi sum psi
 * w1) / sum psi, the division as one reciprocal (shared by the regressors
 * of one phase: cpg_lwr_basis keeps it). The nearest kernel is always in the
 * window, so den >= psi(dc/2) > 0 for any usable width; guarded anyway. */
static cpg_scalar lwr_f(cpg_scalar a0, cpg_scalar a1, cpg_scalar inv_den, cpg_scalar cphi,
                        cpg_scalar sphi, cpg_scalar r)
{
    const cpg_scalar num = cpg_add(cpg_mul_unit(a0, cphi), cpg_mul_unit(a1, sphi));
    return cpg_mul(r, cpg_mul(num, inv_den));
}

#if defined(CPG_FIXED_POINT)
/* lwr_f for sums of a window bounded as in lwr_window_sums (|a0|, |a1| <
 * 2^14): the same value without the range tests. */
static cpg_scalar lwr_f_unchecked(cpg_scalar a0, cpg_scalar a1, cpg_scalar inv_den, cpg_scalar cphi,
                                  cpg_scalar sphi, cpg_scalar r)
{
    const cpg_scalar num =
        cpg_add_unchecked(cpg_mul_unit_unchecked(a0, cphi), cpg_mul_unit_unchecked(a1, sphi));
    return cpg_mul(r, cpg_mul(num, inv_den));
}
#endif

static cpg_scalar lwr_inv_den(cpg_scalar den)
{
    return den > CPG_S(1e-4) ? cpg_recip(den) : CPG_S(0.0);
}

cpg_status cpg_lwr_predict_pair(const cpg_lwr *a, const cpg_lwr *b, cpg_scalar phi, cpg_scalar ra,
                                cpg_scalar rb, cpg_scalar *fa, cpg_scalar *fb)
{
    CPG_CHECK(a != NULL && b != NULL && fa != NULL && fb != NULL, CPG_ERR_ARG);
    if (b->n_basis != a->n_basis || b->n_half != a->n_half || b->def.h != a->def.h ||
        b->def.kernel != a->def.kernel)
        return CPG_ERR_ARG;
    /* one compare per input on the tick path (a NaN fails it); the status only if one fails */
    if (!(cpg_abs(phi) <= CPG_VALUE_MAX && cpg_abs(ra) <= CPG_LWR_R_MAX &&
          cpg_abs(rb) <= CPG_LWR_R_MAX))
        return cpg_status_worst(lwr_check_sample(phi, ra, CPG_S(0.0)),
                                lwr_check_sample(phi, rb, CPG_S(0.0)));
    cpg_scalar f[2];
    cpg_lwr_pair_eval(a, b, phi, ra, rb, f);
    *fa = f[0];
    *fb = f[1];
    return CPG_OK;
}

/* The window sums of eq (6) for both regressors of a pair at kernels
 * k..k+n_win-1: s = {sum psi w0, sum psi w1} of a, then of b, then sum psi.
 * Some terms need no saturation test in Q16.16 (the same values without it):
 * |cos c cos phi + sin c sin phi| <= 1 + 1 LSB, |h (cd - 1)| <= 2.0001
 * CPG_LWR_H_MAX, psi <= 1 (lwr_cos_dist) and sum psi <= n_win <= 256
 * always. With unchecked, the weighted sums too: n_win <=
 * CPG_LWR_MAX_WINDOW kernels of psi <= 1 and weights within
 * +-CPG_LWR_WEIGHT_MAX keep each below 41 * 256 (plus one LSB per term). */
static inline void lwr_window_sums(const cpg_lwr *a, const cpg_lwr *b, int k, int n_win,
                                   cpg_scalar phi_w, cpg_scalar cphi, cpg_scalar sphi, bool tables,
                                   bool unchecked, cpg_scalar s[5])
{
    const int n = a->n_basis;
    const cpg_scalar h = a->def.h;
    for (int i = 0; i < n_win; ++i)
    {
        cpg_scalar psi;
        if (tables) /* the tick's von Mises kernel from the tables, lwr_psi's expression */
        {
            const cpg_scalar cd = cpg_add_unchecked(cpg_mul_unit_unchecked(a->cos_c[k], cphi),
                                                    cpg_mul_unit_unchecked(a->sin_c[k], sphi));
            psi = cpg_exp(cpg_mul_unchecked(h, lwr_cos_dist(cpg_add_unchecked(cd, CPG_S(-1.0)))));
        }
        else
        {
            psi = lwr_psi(a, k, phi_w, cphi, sphi);
        }
        const cpg_scalar *wa = a->w + 2 * k, *wb = b->w + 2 * k;
#if defined(CPG_FIXED_POINT)
        if (unchecked)
        {
            s[0] = cpg_add_unchecked(s[0], cpg_mul_frac_unchecked(wa[0], psi));
            s[1] = cpg_add_unchecked(s[1], cpg_mul_frac_unchecked(wa[1], psi));
            s[2] = cpg_add_unchecked(s[2], cpg_mul_frac_unchecked(wb[0], psi));
            s[3] = cpg_add_unchecked(s[3], cpg_mul_frac_unchecked(wb[1], psi));
        }
        else
#else
        (void)unchecked; /* float: nothing saturates */
#endif
        {
            s[0] = cpg_add(s[0], cpg_mul_unit(wa[0], psi));
            s[1] = cpg_add(s[1], cpg_mul_unit(wa[1], psi));
            s[2] = cpg_add(s[2], cpg_mul_unit(wb[0], psi));
            s[3] = cpg_add(s[3], cpg_mul_unit(wb[1], psi));
        }
        s[4] = cpg_add_unchecked(s[4], psi); /* psi <= 1, n_win <= N <= 256 */
        if (++k == n)
            k = 0;
    }
}

void cpg_lwr_pair_eval(const cpg_lwr *a, const cpg_lwr *b, cpg_scalar phi, cpg_scalar ra,
                       cpg_scalar rb, cpg_scalar f[2])
{
    const cpg_scalar phi_w = cpg_wrap_2pi(phi);
    cpg_scalar cs, sn;
    cpg_sincos(phi_w, &sn, &cs);
    const cpg_scalar cphi = cs, sphi = sn; /* in registers through the loop */
    const int n_win = 2 * a->n_half + 1;
    const int k = lwr_window_start(a, phi_w);
    cpg_scalar s[5] = {CPG_S(0.0), CPG_S(0.0), CPG_S(0.0), CPG_S(0.0), CPG_S(0.0)};
    const bool tables = a->def.kernel == CPG_KERNEL_VON_MISES && a->cos_c != NULL;
#if defined(CPG_FIXED_POINT)
    if (tables && n_win <= CPG_LWR_MAX_WINDOW) /* the sums' bound (above) */
    {
        lwr_window_sums(a, b, k, n_win, phi_w, cphi, sphi, true, true, s);
        const cpg_scalar inv = lwr_inv_den(s[4]);
        f[0] = lwr_f_unchecked(s[0], s[1], inv, cphi, sphi, ra);
        f[1] = lwr_f_unchecked(s[2], s[3], inv, cphi, sphi, rb);
        return;
    }
#endif
    lwr_window_sums(a, b, k, n_win, phi_w, cphi, sphi, tables, false, s);
    const cpg_scalar inv_den = lwr_inv_den(s[4]);
    f[0] = lwr_f(s[0], s[1], inv_den, cphi, sphi, ra);
    f[1] = lwr_f(s[2], s[3], inv_den, cphi, sphi, rb);
}

cpg_status cpg_lwr_predict(const cpg_lwr *lwr, cpg_scalar phi, cpg_scalar r, cpg_scalar *f)
{
    CPG_CHECK(lwr != NULL && f != NULL, CPG_ERR_ARG);
    cpg_scalar unused;
    return cpg_lwr_predict_pair(lwr, lwr, phi, r, r, f, &unused); /* one copy of eq (6) */
}

/* Keep P symmetric positive definite and bounded by p0 (docs/paper.md 1.5). */
static void lwr_bound_p(cpg_scalar *p, cpg_scalar p0)
{
    cpg_scalar dmax = cpg_max(p[0], p[2]);
    if (dmax > p0)
    {
        cpg_scalar s = cpg_div(p0, dmax);
        p[0] = cpg_mul(p[0], s);
        p[1] = cpg_mul(p[1], s);
        p[2] = cpg_mul(p[2], s);
    }
#if defined(CPG_FIXED_POINT)
    const cpg_scalar floor_v = 1; /* one LSB of the P format, >= 1e-9 p0 */
#else
    cpg_scalar floor_v = cpg_mul(p0, CPG_S(1e-9));
#endif
    if (p[0] < floor_v)
        p[0] = floor_v;
    if (p[2] < floor_v)
        p[2] = floor_v;
        /* |p01| <= 0.999 sqrt(p00 p11), so det > 0 */
#if defined(CPG_FIXED_POINT)
    /* compared on exact squares (0.998 ~ 0.999^2) so the two square roots run
     * only when the clamp is active; sqrt(p00) sqrt(p11) stays in P format */
    const int64_t pp = cpg_mul_wide(p[0], p[2]);
    const int64_t d = pp - cpg_mul_wide(p[1], p[1]); /* det in P format squared */
    /* d < pp / 500 without a 64-bit division (a library call on Cortex-M0):
     * d <= pp / 256 < 2^54 keeps 500 d in range */
    if (d < 0 || (d <= (pp >> 8) && d * 500 < pp))
    {
        cpg_scalar lim = cpg_mul(CPG_S(0.999), cpg_mul(cpg_sqrt(p[0]), cpg_sqrt(p[2])));
        p[1] = cpg_clamp(p[1], cpg_neg(lim), lim);
    }
#else
    cpg_scalar lim = cpg_mul(CPG_S(0.999), cpg_sqrt(cpg_mul(p[0], p[2])));
    p[1] = cpg_clamp(p[1], cpg_neg(lim), lim);
#endif
}

/* One RLS update of kernel k with activation psi and regressor (x0, x1). */
static void lwr_rls_kernel(cpg_lwr *lwr, int k, cpg_scalar psi, cpg_scalar x0, cpg_scalar x1,
                           cpg_scalar target)
{
    const cpg_scalar lambda = lwr->def.lambda;
    if (psi < lwr->def.psi_min)
    {
        ++lwr->n_skipped;
        return;
    }
    cpg_scalar *p = lwr->P + 3 * k;
    cpg_scalar *w = lwr->w + 2 * k;
    cpg_scalar px0 = cpg_add(cpg_mul(p[0], x0), cpg_mul(p[1], x1));
    cpg_scalar px1 = cpg_add(cpg_mul(p[1], x0), cpg_mul(p[2], x1));
    cpg_scalar xpx = cpg_add(lwr_mul_p(px0, x0), lwr_mul_p(px1, x1));
    cpg_scalar den = cpg_add(lambda, cpg_mul_unit(xpx, psi)); /* >= lambda > 0 */
    cpg_scalar e = cpg_sub(target, cpg_add(cpg_mul(w[0], x0), cpg_mul(w[1], x1)));
    cpg_scalar g = cpg_div(psi, den); /* gain: psi P_new x = g P x */
    const cpg_scalar gp0 = cpg_mul(g, px0), gp1 = cpg_mul(g, px1);
    cpg_scalar n0 = cpg_add(w[0], lwr_mul_p(gp0, e));
    cpg_scalar n1 = cpg_add(w[1], lwr_mul_p(gp1, e));
    cpg_scalar q[3];
    q[0] = cpg_sub(p[0], lwr_gab(g, gp0, px0, px0));
    q[1] = cpg_sub(p[1], lwr_gab(g, gp0, px0, px1));
    q[2] = cpg_sub(p[2], lwr_gab(g, gp1, px1, px1));
    if (lambda != CPG_S(1.0)) /* x / 1 is exact in both builds: skip three divisions */
    {
        q[0] = cpg_div(q[0], lambda);
        q[1] = cpg_div(q[1], lambda);
        q[2] = cpg_div(q[2], lambda);
    }
    /* a weight beyond +-CPG_LWR_WEIGHT_MAX (the window sums' bound) or a P
     * that left its format: the update is skipped, alike in both builds (a NaN
     * fails the compare) */
    if (!(cpg_abs(n0) <= CPG_LWR_WEIGHT_MAX) || !(cpg_abs(n1) <= CPG_LWR_WEIGHT_MAX) ||
        !cpg_isfinite(q[0]) || !cpg_isfinite(q[1]) || !cpg_isfinite(q[2]) ||
        cpg_is_saturated(q[0]) || cpg_is_saturated(q[2]))
    {
#if defined(CPG_FIXED_POINT)
        ++lwr->n_saturated; /* nothing is non-finite in fixed point */
#endif
        ++lwr->n_skipped;
        return;
    }
    w[0] = n0;
    w[1] = n1;
    p[0] = q[0];
    p[1] = q[1];
    p[2] = q[2];
    lwr_bound_p(p, lwr_p_of(lwr->def.p0)); /* in place: no copy of P_k in this frame */
    ++lwr->n_updates;
}

cpg_status cpg_lwr_update(cpg_lwr *lwr, cpg_scalar phi, cpg_scalar r, cpg_scalar target)
{
    CPG_CHECK(lwr != NULL, CPG_ERR_ARG);
    if (lwr->P == NULL)
        return CPG_ERR_STATE;
    const cpg_status s = lwr_check_sample(phi, r, target);
    if (s != CPG_OK)
        return s;
    const cpg_scalar phi_w = cpg_wrap_2pi(phi);
    cpg_scalar cphi, sphi;
    cpg_sincos(phi_w, &sphi, &cphi);
    const cpg_scalar x0 = cpg_mul(r, cphi), x1 = cpg_mul(r, sphi);
    const int n_win = 2 * lwr->n_half + 1;
    int k = lwr_window_start(lwr, phi_w);
    for (int i = 0; i < n_win; ++i, k = (k + 1 == lwr->n_basis) ? 0 : k + 1)
        lwr_rls_kernel(lwr, k, lwr_psi(lwr, k, phi_w, cphi, sphi), x0, x1, target);
    return CPG_OK;
}

cpg_status cpg_lwr_basis_eval(const cpg_lwr *lwr, cpg_scalar phi, cpg_lwr_basis *basis)
{
    CPG_CHECK(lwr != NULL && basis != NULL, CPG_ERR_ARG);
    const cpg_status s = cpg_check_abs(phi, CPG_VALUE_MAX);
    if (s != CPG_OK)
        return s;
    const int n_win = 2 * lwr->n_half + 1;
    if (n_win > CPG_LWR_MAX_WINDOW)
        return CPG_ERR_STORAGE;
    const cpg_scalar phi_w = cpg_wrap_2pi(phi);
    cpg_scalar cphi, sphi;
    cpg_sincos(phi_w, &sphi, &cphi);
    int k = lwr_window_start(lwr, phi_w);
    basis->k0 = k;
    cpg_scalar den = CPG_S(0.0); /* summed in the order cpg_lwr_predict sums */
    for (int i = 0; i < n_win; ++i, k = (k + 1 == lwr->n_basis) ? 0 : k + 1)
    {
        basis->psi[i] = lwr_psi(lwr, k, phi_w, cphi, sphi);
        den = cpg_add(den, basis->psi[i]);
    }
    basis->phi_in = phi;
    basis->cphi = cphi;
    basis->sphi = sphi;
    basis->den = den;
    basis->inv_den = lwr_inv_den(den);
    basis->n_win = n_win;
    basis->n_basis = lwr->n_basis;
    basis->h = lwr->def.h;
    basis->kernel = (int)lwr->def.kernel;
    return CPG_OK;
}

/* The basis was computed for kernels identical to lwr's. */
static bool lwr_basis_matches(const cpg_lwr *lwr, const cpg_lwr_basis *b)
{
    return b->n_basis == lwr->n_basis && b->n_win == 2 * lwr->n_half + 1 && b->h == lwr->def.h &&
           b->kernel == (int)lwr->def.kernel && (unsigned)b->k0 < (unsigned)lwr->n_basis;
}

cpg_status cpg_lwr_predict_basis(const cpg_lwr *lwr, const cpg_lwr_basis *basis, cpg_scalar r,
                                 cpg_scalar *f)
{
    CPG_CHECK(lwr != NULL && basis != NULL && f != NULL, CPG_ERR_ARG);
    if (!lwr_basis_matches(lwr, basis))
        return CPG_ERR_ARG;
    const cpg_status s = cpg_check_abs(r, CPG_LWR_R_MAX);
    if (s != CPG_OK)
        return s;
    int k = basis->k0;
    cpg_scalar a0 = CPG_S(0.0), a1 = CPG_S(0.0);
    for (int i = 0; i < basis->n_win; ++i, k = (k + 1 == lwr->n_basis) ? 0 : k + 1)
    {
        a0 = cpg_add(a0, cpg_mul_unit(lwr->w[2 * k], basis->psi[i]));
        a1 = cpg_add(a1, cpg_mul_unit(lwr->w[2 * k + 1], basis->psi[i]));
    }
    *f = lwr_f(a0, a1, basis->inv_den, basis->cphi, basis->sphi, r);
    return CPG_OK;
}

cpg_status cpg_lwr_update_basis(cpg_lwr *lwr, const cpg_lwr_basis *basis, cpg_scalar r,
                                cpg_scalar target)
{
    CPG_CHECK(lwr != NULL && basis != NULL, CPG_ERR_ARG);
    if (!lwr_basis_matches(lwr, basis))
        return CPG_ERR_ARG;
    if (lwr->P == NULL)
        return CPG_ERR_STATE;
    const cpg_status s =
        cpg_status_worst(cpg_check_abs(r, CPG_LWR_R_MAX), cpg_check_abs(target, CPG_VALUE_MAX));
    if (s != CPG_OK)
        return s;
    const cpg_scalar x0 = cpg_mul(r, basis->cphi), x1 = cpg_mul(r, basis->sphi);
    int k = basis->k0;
    for (int i = 0; i < basis->n_win; ++i, k = (k + 1 == lwr->n_basis) ? 0 : k + 1)
        lwr_rls_kernel(lwr, k, basis->psi[i], x0, x1, target);
    return CPG_OK;
}

cpg_status cpg_lwr_update_run(cpg_lwr *lwr, const cpg_scalar *phi, const cpg_scalar *r,
                              const cpg_scalar *target, size_t n)
{
    CPG_CHECK(lwr != NULL && phi != NULL && r != NULL && target != NULL, CPG_ERR_ARG);
    if (lwr->P == NULL)
        return CPG_ERR_STATE;
    for (size_t i = 0; i < n; ++i)
    {
        const cpg_status s = lwr_check_sample(phi[i], r[i], target[i]);
        if (s != CPG_OK)
            return s;
    }
    /* with checked inputs cpg_lwr_update cannot fail (bad numerics skip a kernel) */
    for (size_t i = 0; i < n; ++i)
        (void)cpg_lwr_update(lwr, phi[i], r[i], target[i]);
    return CPG_OK;
}

#if defined(CPG_FIXED_POINT)
/* round(num 2^frac / den) for den > 0, saturated to the Q16.16 rails: long
 * division, one quotient bit per step, so no intermediate overflows (den <
 * 2^63, so the remainder's shift stays below 2^64). Host-side batch only. */
static cpg_scalar lwr_div_exact(int64_t num, int64_t den, int frac)
{
    const bool neg = num < 0;
    const uint64_t d = (uint64_t)den;
    const uint64_t n = neg ? (uint64_t)0 - (uint64_t)num : (uint64_t)num;
    const uint64_t lim = (uint64_t)CPG_SCALAR_MAX;
    uint64_t q = n / d, r = n % d;
    for (int i = 0; i < frac && q <= lim; ++i)
    {
        r <<= 1;
        q = (q << 1) | (r >= d ? 1u : 0u);
        if (r >= d)
            r -= d;
    }
    if (q <= lim && r >= d - r) /* ties away from zero, as cpg_div */
        ++q;
    if (q > lim)
        return neg ? CPG_SCALAR_MIN : CPG_SCALAR_MAX;
    return neg ? -(cpg_scalar)q : (cpg_scalar)q;
}
#endif

cpg_status cpg_lwr_fit_batch(cpg_lwr *lwr, const cpg_scalar *phi, const cpg_scalar *r,
                             const cpg_scalar *target, size_t n)
{
    CPG_CHECK(lwr != NULL && phi != NULL && r != NULL && target != NULL, CPG_ERR_ARG);
    if (n < 1)
        return CPG_ERR_ARG;
    if (lwr->P == NULL)
        return CPG_ERR_STATE;
    for (size_t i = 0; i < n; ++i)
    {
        const cpg_status s = lwr_check_sample(phi[i], r[i], target[i]);
        if (s != CPG_OK)
            return s;
    }

    /* Normal equations accumulate into P (A) and w (b); solved in place below.
     * The inputs were validated (bounded), so the sums stay finite; A >= I/p0
     * rules out a singular system, and its determinant is kept at that bound
     * where float cancellation would take it lower. */
    const int nb = lwr->n_basis;
    const cpg_scalar inv_p0 = cpg_div(CPG_S(1.0), lwr->def.p0);
    for (int k = 0; k < nb; ++k)
    {
        lwr->P[3 * k] = inv_p0;
        lwr->P[3 * k + 1] = CPG_S(0.0);
        lwr->P[3 * k + 2] = inv_p0;
        lwr->w[2 * k] = CPG_S(0.0);
        lwr->w[2 * k + 1] = CPG_S(0.0);
    }
    const int n_win = 2 * lwr->n_half + 1;
    for (size_t i = 0; i < n; ++i)
    {
        const cpg_scalar phi_w = cpg_wrap_2pi(phi[i]);
        cpg_scalar cphi, sphi;
        cpg_sincos(phi_w, &sphi, &cphi);
        const cpg_scalar x0 = cpg_mul(r[i], cphi), x1 = cpg_mul(r[i], sphi);
        int k = lwr_window_start(lwr, phi_w);
        for (int j = 0; j < n_win; ++j, k = (k + 1 == nb) ? 0 : k + 1)
        {
            cpg_scalar psi = lwr_psi(lwr, k, phi_w, cphi, sphi);
            if (psi < lwr->def.psi_min)
                continue;
            cpg_scalar *a = lwr->P + 3 * k;
            cpg_scalar *b = lwr->w + 2 * k;
            cpg_scalar px0 = cpg_mul(psi, x0), px1 = cpg_mul(psi, x1);
            a[0] = cpg_mac(px0, x0, a[0]);
            a[1] = cpg_mac(px0, x1, a[1]);
            a[2] = cpg_mac(px1, x1, a[2]);
            b[0] = cpg_mac(px0, target[i], b[0]);
            b[1] = cpg_mac(px1, target[i], b[1]);
        }
    }
    uint32_t sat = 0;
    for (int k = 0; k < nb; ++k)
    {
        cpg_scalar *a = lwr->P + 3 * k;
        cpg_scalar *b = lwr->w + 2 * k;
        /* P = A^-1, so RLS can continue from the batch solution */
#if defined(CPG_FIXED_POINT)
        /* Cramer's rule on exact 64-bit products: det (Q32.32) and the
         * numerators hold every bit of the Q16.16 sums, so nothing cancels.
         * The Schur complements used before lost ~1e-3 of the small one to
         * rounding a01^2 / a11, and w = P b then cancels terms ~100x the
         * weight: 0.03-0.04 rad off the float64 solve on a walking knee.
         * |a|, |b| < 2^31: each product < 2^62 and each difference < 2^63.
         * det >= 1/p0^2 in exact arithmetic (A >= I/p0); rounded sums can
         * take it lower, hence the floor. */
        const int64_t a00 = a[0], a01 = a[1], a11 = a[2];
        int64_t det = a00 * a11 - a01 * a01;
        det = det > (int64_t)inv_p0 * inv_p0 ? det : (int64_t)inv_p0 * inv_p0;
        cpg_scalar i00 = lwr_div_exact(a11, det, 16 + LWR_P_FRAC);
        cpg_scalar i01 = lwr_div_exact(-a01, det, 16 + LWR_P_FRAC);
        cpg_scalar i11 = lwr_div_exact(a00, det, 16 + LWR_P_FRAC);
        const cpg_scalar w0 = lwr_div_exact(a11 * b[0] - a01 * b[1], det, 16);
        const cpg_scalar w1 = lwr_div_exact(a00 * b[1] - a01 * b[0], det, 16);
        if (cpg_is_saturated(a[0]) || cpg_is_saturated(a[2]) || cpg_is_saturated(i00) ||
            cpg_is_saturated(i11))
            ++sat; /* a sum or the inverse left the range (very long data) */
#else
        cpg_scalar det = cpg_sub(cpg_mul(a[0], a[2]), cpg_mul(a[1], a[1]));
        det = cpg_max(det, cpg_mul(inv_p0, inv_p0)); /* det(A) >= 1/p0^2 */
        cpg_scalar i00 = cpg_div(a[2], det), i01 = cpg_neg(cpg_div(a[1], det));
        cpg_scalar i11 = cpg_div(a[0], det);
        cpg_scalar w0 = cpg_add(lwr_mul_p(i00, b[0]), lwr_mul_p(i01, b[1]));
        cpg_scalar w1 = cpg_add(lwr_mul_p(i01, b[0]), lwr_mul_p(i11, b[1]));
        /* keep P = A^-1 positive definite where rounding made det too small */
        const cpg_scalar lim = cpg_mul(CPG_S(0.999), cpg_sqrt(cpg_mul(i00, i11)));
        i01 = cpg_clamp(i01, cpg_neg(lim), lim);
#endif
        a[0] = i00;
        a[1] = i01;
        a[2] = i11;
        lwr_bound_p(a, lwr_p_of(lwr->def.p0)); /* the invariant RLS keeps, from the start */
        /* the accepted weight range (lwr.h), alike in both builds */
        if (!(cpg_abs(w0) <= CPG_LWR_WEIGHT_MAX) || !(cpg_abs(w1) <= CPG_LWR_WEIGHT_MAX))
            ++sat;
        b[0] = cpg_clamp(w0, cpg_neg(CPG_LWR_WEIGHT_MAX), CPG_LWR_WEIGHT_MAX);
        b[1] = cpg_clamp(w1, cpg_neg(CPG_LWR_WEIGHT_MAX), CPG_LWR_WEIGHT_MAX);
    }
    lwr->n_updates = 0;
    lwr->n_skipped = 0;
    lwr->n_saturated += sat;
    return CPG_OK;
}

cpg_status cpg_lwr_check_weights(const cpg_scalar *w, int n)
{
    cpg_status s = CPG_OK;
    for (int i = 0; i < n; ++i)
        s = cpg_status_worst(
            s, cpg_check_range(w[i], cpg_neg(CPG_LWR_WEIGHT_MAX), CPG_LWR_WEIGHT_MAX));
    return s;
}

cpg_status cpg_lwr_set_weights(cpg_lwr *lwr, const cpg_scalar *w, size_t n)
{
    CPG_CHECK(lwr != NULL && w != NULL, CPG_ERR_ARG);
    const size_t len = 2u * (size_t)lwr->n_basis;
    if (n < len)
        return CPG_ERR_STORAGE;
    const cpg_status s = cpg_lwr_check_weights(w, (int)len);
    if (s != CPG_OK)
        return s;
    memcpy(lwr->w, w, sizeof(cpg_scalar) * len);
    return CPG_OK;
}

cpg_status cpg_lwr_get_weights(const cpg_lwr *lwr, cpg_scalar *w, size_t n)
{
    CPG_CHECK(lwr != NULL && w != NULL, CPG_ERR_ARG);
    const size_t len = 2u * (size_t)lwr->n_basis;
    if (n < len)
        return CPG_ERR_STORAGE;
    memcpy(w, lwr->w, sizeof(cpg_scalar) * len);
    return CPG_OK;
}
