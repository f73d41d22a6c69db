// SPDX-License-Identifier: Apache-2.0
/// @file lwr.h
/// Basis functions over phase and the locally weighted regression that learns
/// the DMP forcing term: per-kernel incremental RLS (eq 9, with the activation
/// factor the printed equation drops) and batch weighted least squares.
///
/// Nakanishi et al. 2004, eqs (6), (7), (9):
///   f(v, phi) = sum_k psi_k w_k^T v / sum_k psi_k,  v = [r cos phi, r sin phi]   (6)
///   psi_k = exp(h (cos(phi - c_k) - 1))    von Mises (default, periodic)
///   psi_k = exp(-h (mod(phi, 2pi) - c_k)^2) the paper's literal eq (7) (option)
///   RLS per kernel k, regressor x = v, target t, forgetting lambda:            (9)
///     P_k <- (1/lambda) (P_k - psi P_k x x^T P_k / (lambda + psi x^T P_k x))
///     w_k <- w_k + psi_k P_k(new) x (t - w_k(old)^T x)      (docs/paper.md 1.5 fix)
/// Centres are c_k = 2 pi k / N, k = 0..N-1. Only the kernels whose activation
/// can exceed psi_min are evaluated (a window of fixed size set at init, so the
/// cost per call is constant and much smaller than N). RLS with lambda = 1 from
/// P = p0 I gives exactly the batch solution w = A^-1 b with
/// A = I/p0 + sum psi x x^T, b = sum psi x t over the samples with psi >= psi_min.
///
/// | parameter | default | range (both builds) | unit |
/// |-----------|---------|---------------------|------|
/// | n_basis   | 25      | 2..CPG_LWR_MAX_BASIS | -   |
/// | kernel    | von Mises | von Mises, Gaussian | -  |
/// | h         | 2.5 N   | [1e-3, 1e4]         | - (von Mises), 1/rad^2 (Gaussian) |
/// | psi_min   | 1e-3    | [1e-4, 0.5]         | -    |
/// | lambda    | 1       | [0.5, 1]            | -    |
/// | p0        | 1e4 (fixed point: 100) | [1e-3, CPG_VALUE_MAX] (fixed point: [1e-3, 127]) | - |
/// Samples: phase and target within +-CPG_VALUE_MAX [rad], amplitude r within
/// +-CPG_LWR_R_MAX [-]; weights within +-CPG_LWR_WEIGHT_MAX [rad]. Outside: CPG_ERR_ARG
/// (non-finite: CPG_ERR_NUMERIC). An RLS update whose weight would leave
/// +-CPG_LWR_WEIGHT_MAX is skipped (n_skipped), and a batch weight beyond it is
/// clamped to it (n_saturated), in both builds. The one difference
/// of acceptance between the builds is p0 in (127, 32767] (P_k's format below).
///
/// Fixed-point behavior: see src/scalar.c for the exp/cos error. P_k is kept
/// in Q7.24 inside lwr.c (range +-128, resolution 6e-8), so p0 defaults to 100
/// and must be <= 127 (CPG_ERR_ARG otherwise); P_k is clamped to p0 and kept
/// positive definite; an RLS update whose result would saturate is skipped and
/// the batch sums may saturate on very long data sets (both counted in
/// n_saturated); the batch solves each kernel's 2x2 system from exact 64-bit
/// products (on Cortex-M0 that links the 64-bit helpers: a host-side call). A window wider than
/// CPG_LWR_MAX_WINDOW kernels (a width h small for its N) sums with saturation: eq (6) holds while
/// the window's kernels times the largest |weight| stay below 32767 (2 n_half + 1 kernels).
#ifndef CPG_LWR_H
#define CPG_LWR_H

#include "cpg/scalar.h"

/// Largest number of kernels per regressor [-].
#define CPG_LWR_MAX_BASIS 256
/// Accepted kernel widths [-] or [1/rad^2], smallest psi_min [-], largest |r| [-].
#define CPG_LWR_H_MIN CPG_S(1e-3)
#define CPG_LWR_H_MAX CPG_S(1e4)
#define CPG_LWR_PSI_MIN_MIN CPG_S(1e-4)
#define CPG_LWR_R_MAX CPG_S(100.0)
/// Largest |weight| a regressor accepts, in both builds [rad]. It bounds the sums
/// of a kernel window (at most CPG_LWR_MAX_WINDOW kernels of psi <= 1: below
/// 2^14) far inside the Q16.16 range, so the tick sums them without saturation
/// tests; a learned forcing term of walking is a few rad.
#define CPG_LWR_WEIGHT_MAX CPG_S(256.0)
/// Caller storage for one regressor, in cpg_scalar elements: weights (2N),
/// centre cos/sin (2N), and P_k (3N) when learning is enabled.
#define CPG_LWR_STORAGE_LEN(n_basis, learn) ((size_t)(n_basis) * ((learn) ? 7u : 4u))

/// Caller storage of a regressor that uses another's centre tables
/// (cpg_lwr_init_shared): weights (2N), and P_k (3N) when learning.
#define CPG_LWR_SHARED_STORAGE_LEN(n_basis, learn) ((size_t)(n_basis) * ((learn) ? 5u : 2u))

/// Kernel shape.
typedef enum cpg_kernel
{
    CPG_KERNEL_VON_MISES = 0, ///< exp(h (cos(phi - c) - 1)), periodic.
    CPG_KERNEL_GAUSSIAN = 1   ///< exp(-h (mod(phi, 2pi) - c)^2), paper eq (7), not periodic.
} cpg_kernel;

/// Parameters of one regressor. Start from cpg_lwr_default_def().
typedef struct cpg_lwr_def
{
    int n_basis;              ///< Number of kernels, 2..CPG_LWR_MAX_BASIS [-].
    cpg_kernel kernel;        ///< Kernel shape.
    cpg_scalar h;             ///< Kernel width parameter, > 0 [-] or [1/rad^2].
    cpg_scalar psi_min;       ///< Activations below this are not learned from, in (0, 1) [-].
    bool learn;               ///< Keep P_k so the regressor can learn (RLS and batch).
    cpg_scalar lambda;        ///< RLS forgetting factor, in (0, 1] [-].
    cpg_scalar p0;            ///< Initial (and maximum) diagonal of P_k, > 0 [-].
    uint32_t internal_cookie; ///< Set by cpg_lwr_default_def(); do not touch.
} cpg_lwr_def;

/// What a regressor keeps of its def (n_basis is cpg_lwr.n_basis; no cookie). Internal.
typedef struct cpg_lwr_kept
{
    cpg_scalar h;       ///< Kernel width parameter [-] or [1/rad^2].
    cpg_scalar psi_min; ///< Activation threshold of learning [-].
    cpg_scalar lambda;  ///< RLS forgetting factor [-].
    cpg_scalar p0;      ///< Initial (and maximum) diagonal of P_k [-].
    uint8_t kernel;     ///< Kernel shape (cpg_kernel).
    bool learn;         ///< P_k kept.
} cpg_lwr_kept;

/// One regressor. Read the documented fields only.
typedef struct cpg_lwr
{
    int n_basis;          ///< Number of kernels [-].
    int n_half;           ///< Kernels evaluated on each side of the nearest centre [-].
    cpg_scalar dc;        ///< Centre spacing 2pi/N [rad].
    cpg_scalar *w;        ///< Weights, w_k = (w[2k], w[2k+1]) (2 N) [rad].
    cpg_scalar *cos_c;    ///< cos(c_k) (N) [-].
    cpg_scalar *sin_c;    ///< sin(c_k) (N) [-].
    cpg_scalar *P;        ///< P_k = [[P[3k], P[3k+1]], [P[3k+1], P[3k+2]]] (3 N), or NULL [-].
    uint32_t n_updates;   ///< Kernel updates performed by RLS [-].
    uint32_t n_skipped;   ///< Kernel updates skipped (psi < psi_min, or bad numerics) [-].
    uint32_t n_saturated; ///< Batch weights clamped at +-CPG_LWR_WEIGHT_MAX; fixed point also
                          ///< updates skipped and batch kernels at the range [-].
    cpg_lwr_kept def;     ///< What init keeps of the def.
} cpg_lwr;

/// Largest kernel window a cpg_lwr_basis holds (2 n_half + 1) [-].
#define CPG_LWR_MAX_WINDOW 41

/// The kernel activations of one phase, for reuse by every regressor with
/// the same kernels (the hip and knee regressors of one leg see the same
/// phase): cos/sin of the phase, the window and its psi_k. Filled by
/// cpg_lwr_basis_eval; the *_basis calls give results identical to
/// cpg_lwr_predict / cpg_lwr_update at that phase.
typedef struct cpg_lwr_basis
{
    cpg_scalar phi_in;                  ///< Phase given to cpg_lwr_basis_eval [rad].
    cpg_scalar cphi;                    ///< cos of the wrapped phase [-].
    cpg_scalar sphi;                    ///< sin of the wrapped phase [-].
    cpg_scalar den;                     ///< Sum of the window's activations [-].
    cpg_scalar inv_den;                 ///< 1 / den (0 if den <= 1e-4) [-].
    int k0;                             ///< First kernel of the window [-].
    int n_win;                          ///< Kernels in the window [-].
    int n_basis;                        ///< Kernel count it was computed for [-].
    cpg_scalar h;                       ///< Kernel width it was computed for [-].
    int kernel;                         ///< Kernel shape it was computed for (cpg_kernel).
    cpg_scalar psi[CPG_LWR_MAX_WINDOW]; ///< Activations of the window (n_win) [-].
} cpg_lwr_basis;

/// Evaluate the kernels of lwr at phi into basis.
/// @return CPG_OK, CPG_ERR_ARG, CPG_ERR_NUMERIC (phi not finite),
///         CPG_ERR_STORAGE (window wider than CPG_LWR_MAX_WINDOW: use cpg_lwr_predict).
CPG_API cpg_status cpg_lwr_basis_eval(const cpg_lwr *lwr, cpg_scalar phi, cpg_lwr_basis *basis);
/// cpg_lwr_predict at the basis' phase.
/// @return CPG_OK, CPG_ERR_ARG (NULL, basis of other kernels), CPG_ERR_NUMERIC.
CPG_API cpg_status cpg_lwr_predict_basis(const cpg_lwr *lwr, const cpg_lwr_basis *basis,
                                         cpg_scalar r, cpg_scalar *f);
/// cpg_lwr_update at the basis' phase.
/// @return CPG_OK, CPG_ERR_ARG (NULL, basis of other kernels), CPG_ERR_STATE, CPG_ERR_NUMERIC.
CPG_API cpg_status cpg_lwr_update_basis(cpg_lwr *lwr, const cpg_lwr_basis *basis, cpg_scalar r,
                                        cpg_scalar target);

/// Storage length in cpg_scalar elements (0 if n_basis is out of range).
CPG_API size_t cpg_lwr_storage_len(int n_basis, bool learn);
/// Defaults: N = 25, von Mises, h = 62.5, psi_min = 1e-3, learn, lambda = 1, p0 = 1e4
/// (100 in fixed point).
CPG_API cpg_lwr_def cpg_lwr_default_def(void);
/// Initialise; weights zero, P_k = p0 I.
/// @return CPG_OK, CPG_ERR_ARG (NULL, cookie, a field out of its range),
///         CPG_ERR_STORAGE (storage_len short), CPG_ERR_NUMERIC (non-finite field).
CPG_API cpg_status cpg_lwr_init(cpg_lwr *lwr, const cpg_lwr_def *def, cpg_scalar *storage,
                                size_t storage_len);
/// As cpg_lwr_init, but the centre cos/sin tables are those of `centres` (a
/// regressor with the same n_basis that outlives this one), so storage needs
/// only CPG_LWR_SHARED_STORAGE_LEN elements (the controller's hip and knee
/// regressors share one table).
/// @return as cpg_lwr_init; CPG_ERR_ARG also for NULL centres or another n_basis.
CPG_API cpg_status cpg_lwr_init_shared(cpg_lwr *lwr, const cpg_lwr_def *def, cpg_scalar *storage,
                                       size_t storage_len, const cpg_lwr *centres);
/// Weights back to zero and P_k to p0 I.
CPG_API void cpg_lwr_reset(cpg_lwr *lwr);

/// Kernel activation psi_k(phi) of all N kernels (not windowed; for plots and tests).
/// @param[out] psi (n) [-]  @return CPG_OK, CPG_ERR_ARG, CPG_ERR_STORAGE (n < N), CPG_ERR_NUMERIC.
CPG_API cpg_status cpg_lwr_activations(const cpg_lwr *lwr, cpg_scalar phi, cpg_scalar *psi,
                                       size_t n);
/// Forcing term f(phi, r), eq (6).
/// @param[in] phi phase [rad]  @param[in] r amplitude [-]  @param[out] f [rad]
/// @return CPG_OK, CPG_ERR_ARG (NULL, phi or r out of range), CPG_ERR_NUMERIC (not finite).
CPG_API cpg_status cpg_lwr_predict(const cpg_lwr *lwr, cpg_scalar phi, cpg_scalar r, cpg_scalar *f);
/// cpg_lwr_predict of two regressors with the same kernels (n_basis, kernel,
/// h, window: the controller's hip and knee regressors, at the phase their
/// leg shares) with the kernels evaluated once and no activation buffer: fa
/// and fb are bit for bit cpg_lwr_predict(a, phi, ra) and cpg_lwr_predict(b, phi, rb).
/// @param[in] phi phase [rad] @param[in] ra, rb amplitudes [-] @param[out] fa, fb [rad]
/// @return CPG_OK, CPG_ERR_ARG (NULL, other kernels, phi or r out of range),
///         CPG_ERR_NUMERIC (not finite); on error fa and fb are unchanged.
CPG_API cpg_status cpg_lwr_predict_pair(const cpg_lwr *a, const cpg_lwr *b, cpg_scalar phi,
                                        cpg_scalar ra, cpg_scalar rb, cpg_scalar *fa,
                                        cpg_scalar *fb);
/// One incremental RLS update of every kernel active at phi, eq (9) with psi.
/// @param[in] target forcing-term target [rad]
/// @return CPG_OK, CPG_ERR_ARG, CPG_ERR_STATE (learn off), CPG_ERR_NUMERIC.
CPG_API cpg_status cpg_lwr_update(cpg_lwr *lwr, cpg_scalar phi, cpg_scalar r, cpg_scalar target);
/// cpg_lwr_update over n samples in order (one call instead of n). Inputs are
/// checked before any update.
/// @param[in] phi (n) [rad] @param[in] r (n) [-] @param[in] target (n) [rad]
/// @return CPG_OK, CPG_ERR_ARG (NULL), CPG_ERR_STATE (learn off), CPG_ERR_NUMERIC.
CPG_API cpg_status cpg_lwr_update_run(cpg_lwr *lwr, const cpg_scalar *phi, const cpg_scalar *r,
                                      const cpg_scalar *target, size_t n);
/// Batch weighted least squares over n samples (replaces weights and P_k).
/// @param[in] phi (n) [rad] @param[in] r (n) [-] @param[in] target (n) [rad]
/// @return CPG_OK, CPG_ERR_ARG (NULL, n < 1, a sample out of range), CPG_ERR_STATE
///         (learn off), CPG_ERR_NUMERIC (non-finite sample); on error lwr is unchanged.
CPG_API cpg_status cpg_lwr_fit_batch(cpg_lwr *lwr, const cpg_scalar *phi, const cpg_scalar *r,
                                     const cpg_scalar *target, size_t n);
/// Copy 2N weights in, each within +-CPG_LWR_WEIGHT_MAX [rad].
/// @return CPG_OK, CPG_ERR_ARG (NULL, out of range), CPG_ERR_STORAGE (n < 2N), CPG_ERR_NUMERIC.
CPG_API cpg_status cpg_lwr_set_weights(cpg_lwr *lwr, const cpg_scalar *w, size_t n);
/// Copy 2N weights out. @return CPG_OK, CPG_ERR_ARG, CPG_ERR_STORAGE (n < 2N).
CPG_API cpg_status cpg_lwr_get_weights(const cpg_lwr *lwr, cpg_scalar *w, size_t n);

#endif /* CPG_LWR_H */
