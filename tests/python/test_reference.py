# SPDX-License-Identifier: Apache-2.0
"""The C learners (through the binding) against the float64 numpy reference."""
from __future__ import annotations

import numpy as np
import pytest
import reference as ref
from conftest import DT_EFF, SCALAR_EPS

import cpg
from cpg.learn import teaching_samples

N, H, P0 = 25, 140.0, 100.0
# float32 vs float64: weights agree to ~1e-4 rad relative to their scale; the
# Q16.16 build resolves 1.5e-5 per operation and accumulates it over the sums.
W_TOL = 2e-2 if cpg.IS_FIXED_POINT else 2e-4


def _data(n=1500, seed=0):
    rng = np.random.default_rng(seed)
    phi = np.mod(np.cumsum(np.full(n, 2 * np.pi / 1000.0)), 2 * np.pi)
    t = ref.harmonic_signal(phi / (2 * np.pi), 1.0, [(0.5, 0.2), (0.1, -0.3), (0.05, 0.02)])
    t = t + 0.01 * rng.standard_normal(n)
    return phi, np.ones(n), t


def _scale(w):
    return max(1.0, float(np.max(np.abs(w))))


def _worst_case_tol(phi, r, h, kind):
    """Per-weight bound of the float32 batch: rounding of n_k accumulated terms
    (eps n_k relative) amplified by the condition number of A_k."""
    psi = ref.kernels(phi, N, h, kind)
    psi = np.where(psi >= 1e-3, psi, 0.0)
    x = ref.regressor(phi, r)
    tol = []
    for k in range(N):
        A = np.eye(2) / P0 + (x * psi[:, k, None]).T @ x
        tol.append(SCALAR_EPS * np.count_nonzero(psi[:, k]) * np.linalg.cond(A))
    return np.repeat(tol, 2)


@pytest.mark.parametrize("kind,h", [("von_mises", H), ("gaussian", 70.0)])
def test_batch_matches_reference(kind, h):
    phi, r, t = _data()
    lwr = cpg.Lwr(n_basis=N, h=h, kernel=kind, p0=P0)
    lwr.fit_batch(phi, r, t)
    w_ref = ref.lwr_batch(phi, r, t, N, h, P0, kind=kind)
    tol = _worst_case_tol(phi, r, h, kind) * _scale(w_ref)
    assert np.all(np.abs(lwr.weights - w_ref) <= tol)


def test_batch_of_a_dense_walking_cycle_matches_reference():
    """Two walking periods at 1 kHz (1,240 samples each) and the default kernels
    (N 25, h 62.5): each kernel sees ~300 samples over a narrow arc, so its 2x2
    system is ill-conditioned (cond ~200) and its weights (a knee's forcing term,
    up to ~6 rad) are ~100x smaller than the terms of A^-1 b. Q16.16 used to
    lose 0.0145 rad here in the solve (rounded Schur complements; 0.03-0.04 on
    the bundled knee); the exact 64-bit solve leaves the sums' rounding and the
    kernels' table error, 8e-4 rad measured. float32: 8e-5 measured (the
    condition number times 1.2e-7 over ~300 terms, relative to weights ~8)."""
    n_per = 1240
    phi = np.mod(np.arange(2 * n_per) * (2 * np.pi / n_per), 2 * np.pi)
    t = ref.harmonic_signal(phi / (2 * np.pi), 1.0, [(4.0, -2.5), (1.5, 1.0), (0.4, 0.3)])
    h = 2.5 * N
    lwr = cpg.Lwr(n_basis=N, h=h, p0=P0)
    lwr.fit_batch(phi, np.ones(phi.size), t)
    w_ref = ref.lwr_batch(phi, np.ones(phi.size), t, N, h, P0)
    assert np.max(np.abs(w_ref)) > 4.0  # the walking scale this is about
    tol = 5e-3 if cpg.IS_FIXED_POINT else 2e-4
    err = float(np.max(np.abs(lwr.weights - w_ref)))
    print("max |w_batch - w_float64| = %.2g rad (weights up to %.1f rad)" % (err, np.max(np.abs(w_ref))))
    assert err <= tol


def test_rls_matches_reference_and_batch():
    phi, r, t = _data(800, seed=1)
    lwr = cpg.Lwr(n_basis=N, h=H, p0=P0)
    for p, rr, tt in zip(phi, r, t):
        lwr.update(float(p), float(rr), float(tt))
    w_rls = ref.lwr_rls(phi, r, t, N, H, P0)
    w_bat = ref.lwr_batch(phi, r, t, N, H, P0)
    assert np.max(np.abs(w_rls - w_bat)) < 1e-6 * _scale(w_bat)  # the reference itself
    assert np.max(np.abs(lwr.weights - w_rls)) <= W_TOL * _scale(w_rls)


def test_predict_matches_reference():
    lwr = cpg.Lwr(n_basis=N, h=H)
    w = np.sin(0.7 * np.arange(2 * N))
    lwr.weights = w
    phi = np.linspace(-1.0, 8.0, 37)
    f = lwr.predict_many(phi, r=0.8)
    f_ref = ref.lwr_predict(w, phi, 0.8, N, H)
    assert np.max(np.abs(f - f_ref)) <= (5e-3 if cpg.IS_FIXED_POINT else 1e-5)


def test_teaching_targets_match_reference(cycle_path):
    from cpg.data import read_recording
    from cpg.demo import prepare
    demo = prepare(read_recording(cycle_path))
    phi, y, ydot, start = teaching_samples(demo, "knee", 1, 20.0)
    lwr = cpg.Lwr(n_basis=N)
    d = cpg.Dmp(lwr, alpha_z=20.0, beta_z=5.0, y_m=demo.mean("knee"))
    f_c = np.array([d.teach(float(a), float(b), demo.omega, 0.001) for a, b in zip(y, ydot)])
    f_ref, z_end = ref.teach_targets(y, ydot, demo.omega, 0.001, 20.0, 5.0, demo.mean("knee"))
    scale = np.max(np.abs(f_ref))
    assert np.max(np.abs(f_c - f_ref)) <= (1e-2 if cpg.IS_FIXED_POINT else 1e-5) * scale
    assert d.z == pytest.approx(z_end, abs=(1e-2 if cpg.IS_FIXED_POINT else 1e-5) * scale)


def test_rollout_matches_reference():
    w = 0.2 * np.cos(0.3 * np.arange(2 * N))
    lwr = cpg.Lwr(n_basis=N, h=H, learn=False)
    lwr.weights = w
    omega = 5.0
    d = cpg.Dmp(lwr, alpha_z=20.0, beta_z=5.0, y_m=0.3, y0=0.1, z0=-0.2)
    y, _, phi = d.run(cpg.Oscillator(omega=omega), 0.001, 1500)
    y_ref, phi_ref = ref.dmp_rollout(w, N, H, omega, DT_EFF, 1500, 20.0, 5.0, 0.3, 0.1, -0.2)
    assert np.max(np.abs(phi - phi_ref)) < (2e-3 if cpg.IS_FIXED_POINT else 2e-4)
    assert np.max(np.abs(y - y_ref)) < (2e-3 if cpg.IS_FIXED_POINT else 1e-4)


def test_eps_constant_is_for_this_build():
    assert SCALAR_EPS in (2.0 ** -16, 2.0 ** -23)
