"""Learning one DMP per joint type from a periodic demonstration, with the C
incremental RLS-LWR (cpg_dmp_teach + cpg_lwr_update) or the C batch learner
(cpg_lwr_fit_batch), and the reproduction error on the limit cycle.

Learning happens at the demonstration's own frequency omega = 2 pi / T with
r = 1 and y_m = the demonstration mean, in the human sign convention. The
demonstration is sampled at dt = 1 ms with forward-difference velocities so
that the discrete DMP reproduces the samples up to the regression error
(libcpg dmp.h). Before the learning pass(es) the teaching DMP runs over a
warm-up stretch of the (periodic) demonstration so that z_demo is on its
periodic steady state (its transient decays by (1 - omega dt alpha_z) per step).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Dict, Optional, Tuple

import numpy as np

from cpg._cpg import ffi, lib
from cpg._lib import check, to_scalar
from cpg.data import JOINTS
from cpg.demo import DT, Demonstration
from cpg.dmp import Dmp
from cpg.lwr import Lwr
from cpg.osc import Oscillator

LEARNERS = ("rls", "batch")
#: Default von Mises kernel width per kernel, h = H_PER_BASIS * N [-]. Tuned on
#: the bundled cycle (docs in the README): at N = 25 the knee error is lowest
#: for h = 130-150 (0.055 deg rms) against 0.13 deg at the library's former
#: 2.5 N = 62.5; the same h is best on every robustness variant (cpg.variants).
H_PER_BASIS = 5.6
#: Default DMP gains of a learned model (critically damped, beta = alpha / 4).
#: alpha_z = 25 (rcp.m) leaves the knee at 0.065 deg rms whatever h; alpha_z =
#: 20 reaches 0.055 deg. The model file stores them; the controller must use them.
ALPHA_Z = 20.0
BETA_Z = 5.0
#: Learning passes over the period for each learner [-].
DEFAULT_PASSES = {"rls": 2, "batch": 1}
#: Periods run from the learned limit-cycle state before the compared period [-].
EVAL_PERIODS = 4
_WARMUP_DECAY = 1e-9


@dataclass
class JointModel:
    """Learned forcing term of one joint type: weights (2 N) [rad], y_m [rad]."""

    weights: np.ndarray
    y_m: float
    y0: float        # limit-cycle y at phase 0 [rad]
    z0: float        # limit-cycle z at phase 0 [rad]


@dataclass
class JointError:
    """Reproduction error over the last of EVAL_PERIODS periods on the limit cycle."""

    rmse_deg: float
    max_err_deg: float
    phi: np.ndarray = field(repr=False)     # (n) [rad]
    y_dmp: np.ndarray = field(repr=False)   # (n) [rad]
    y_demo: np.ndarray = field(repr=False)  # (n) [rad]


@dataclass
class FitResult:
    """One learned model (both joint types) and how well it reproduces the demo."""

    demo: Demonstration
    learner: str
    n_basis: int
    h: float
    kernel: str
    alpha_z: float
    beta_z: float
    joints: Dict[str, JointModel]
    errors: Dict[str, JointError]
    learn_time_s: float

    def summary(self) -> Dict[str, object]:
        """The JSON summary printed by ``python -m cpg fit --json``."""
        est = self.demo.estimate
        return {
            "source": self.demo.source,
            "period_s": self.demo.period_s,
            "period_fft_s": None if est is None else est.fft_s,
            "period_autocorr_s": None if est is None else est.autocorr_s,
            "omega_demo": self.demo.omega,
            "learner": self.learner,
            "n_basis": self.n_basis,
            "kernel": self.kernel,
            "h": self.h,
            "alpha_z": self.alpha_z,
            "beta_z": self.beta_z,
            "y_m_rad": {j: self.joints[j].y_m for j in JOINTS},
            "rmse_deg": {j: self.errors[j].rmse_deg for j in JOINTS},
            "max_err_deg": {j: self.errors[j].max_err_deg for j in JOINTS},
            "learn_time_ms": 1e3 * self.learn_time_s,
            "fixed_point": bool(lib.cpg_is_fixed_point()),
        }


def default_h(n_basis: int, kernel: str = "von_mises") -> float:
    """Default width for n_basis kernels: H_PER_BASIS * N for von Mises [-], half
    that for the Gaussian (the same shape near the centre) [1/rad^2]."""
    h = H_PER_BASIS * float(n_basis)
    return h if kernel == "von_mises" else 0.5 * h


def warmup_steps(omega: float, alpha_z: float, dt: float = DT) -> int:
    """Teaching steps after which the z_demo transient is below 1e-9 of its start."""
    a = 1.0 - omega * dt * alpha_z
    if not 0.0 < a < 1.0:
        raise ValueError(f"omega dt alpha_z = {omega * dt * alpha_z:.3g} must be in (0, 1)")
    return int(math.ceil(math.log(_WARMUP_DECAY) / math.log(a)))


def teaching_samples(demo: Demonstration, joint: str, n_passes: int,
                     alpha_z: float, dt: float = DT) -> Tuple[np.ndarray, np.ndarray,
                                                              np.ndarray, int]:
    """Phases [rad], y [rad], forward-difference ydot [rad/s] of the warm-up plus
    n_passes periods, and the index of the first learning sample."""
    omega = demo.omega
    n_warm = warmup_steps(omega, alpha_z, dt)
    n_per = int(math.ceil(demo.period_s / dt))
    i = np.arange(-n_warm, n_passes * n_per + 1)
    y = demo.series[joint](i * dt)
    ydot = np.diff(y) / dt
    phi = np.mod(omega * i[:-1] * dt, 2.0 * np.pi)
    return phi, y[:-1], ydot, n_warm


def _teach(dmp: Dmp, y: np.ndarray, ydot: np.ndarray, omega: float, dt: float,
           start: int, lwr: Optional[Lwr], phi: Optional[np.ndarray]) -> Tuple[np.ndarray, float]:
    """Run cpg_dmp_teach over the samples (one C call, cpg_dmp_teach_run); from
    index start on, either return the targets (lwr None) or feed them to
    cpg_lwr_update (the RLS learner, one C call, cpg_lwr_update_run). The targets
    do not depend on the weights, so teaching first and updating after is the
    same as interleaving them. Also returns z after the warm-up (the samples
    before start) [rad]."""
    ys = np.ascontiguousarray(to_scalar(y))
    yds = np.ascontiguousarray(to_scalar(ydot))
    f = np.zeros(ys.size, dtype=ys.dtype)
    w, h = to_scalar(omega), to_scalar(dt)

    def ptr(a: np.ndarray, offset: int = 0) -> object:
        return ffi.cast("cpg_scalar *", ffi.from_buffer(a)) + offset

    check(lib.cpg_dmp_teach_run(dmp._c, ptr(ys), ptr(yds), start, w, h, ffi.NULL),
          "cpg_dmp_teach_run")
    z_start = dmp.z
    n = ys.size - start
    check(lib.cpg_dmp_teach_run(dmp._c, ptr(ys, start), ptr(yds, start), n, w, h, ptr(f, start)),
          "cpg_dmp_teach_run")
    if lwr is None:
        return f[start:], z_start
    if phi is None:
        raise ValueError("the RLS learner needs the phases")
    ps = np.ascontiguousarray(to_scalar(phi))
    ones = np.ascontiguousarray(to_scalar(np.ones(ps.size)))
    check(lib.cpg_lwr_update_run(lwr._c, ptr(ps, start), ptr(ones, start), ptr(f, start), n),
          "cpg_lwr_update_run")
    return np.zeros(0), z_start


def learn_joint(demo: Demonstration, joint: str, learner: str = "batch", n_basis: int = 25,
                h: Optional[float] = None, kernel: str = "von_mises",
                alpha_z: float = ALPHA_Z, beta_z: float = BETA_Z, n_passes: Optional[int] = None,
                dt: float = DT) -> Tuple[Lwr, float]:
    """Learn the forcing term of one joint; returns the regressor and the
    demonstration's z at phase 0 [rad] (the teaching recursion's z after the warm-up
    stretch that ends at t = 0: the limit-cycle state the reproduction starts from)."""
    if learner not in LEARNERS:
        raise ValueError(f"learner must be one of {LEARNERS}, got {learner!r}")
    if joint not in demo.series:
        raise ValueError(f"unknown joint {joint!r}; known: {sorted(demo.series)}")
    passes = DEFAULT_PASSES[learner] if n_passes is None else int(n_passes)
    if passes < 1:
        raise ValueError(f"n_passes must be >= 1, got {n_passes!r}")
    hh = default_h(n_basis, kernel) if h is None else float(h)
    lwr = Lwr(n_basis=n_basis, h=hh, kernel=kernel, learn=True)
    y_m = demo.mean(joint)
    phi, y, ydot, start = teaching_samples(demo, joint, passes, alpha_z, dt)
    teacher = Dmp(lwr, alpha_z=alpha_z, beta_z=beta_z, y_m=y_m, y0=float(y[0]), z0=0.0)
    if learner == "rls":
        _, z0 = _teach(teacher, y, ydot, demo.omega, dt, start, lwr, phi)
    else:
        f, z0 = _teach(teacher, y, ydot, demo.omega, dt, start, None, None)
        pa = to_scalar(phi[start:])
        ra = to_scalar(np.ones(pa.size))
        fa = np.ascontiguousarray(f.astype(pa.dtype))
        check(lib.cpg_lwr_fit_batch(lwr._c, ffi.cast("cpg_scalar *", ffi.from_buffer(pa)),
                                    ffi.cast("cpg_scalar *", ffi.from_buffer(ra)),
                                    ffi.cast("cpg_scalar *", ffi.from_buffer(fa)), pa.size),
              "cpg_lwr_fit_batch")
    return lwr, z0


def reproduce(lwr: Lwr, demo: Demonstration, joint: str, y0: float, z0: float,
              alpha_z: float, beta_z: float, n_periods: int = EVAL_PERIODS,
              dt: float = DT) -> JointError:
    """Run the learned DMP (cpg_dmp_run, r = 1, omega = the demo's) for n_periods
    periods from (y0, z0) at phase 0 and compare the last period with the demo
    at the oscillator's own phases."""
    osc = Oscillator(omega=demo.omega, r0=1.0, r_init=1.0, phi0=0.0)
    dmp = Dmp(lwr, alpha_z=alpha_z, beta_z=beta_z, y_m=demo.mean(joint), y0=y0, z0=z0)
    n_per = int(math.ceil(demo.period_s / dt))
    y, _, phi = dmp.run(osc, dt, n_periods * n_per)
    y, phi = y[-n_per:], phi[-n_per:]
    ref = demo.at_phase(joint, phi)
    err = np.rad2deg(y - ref)
    return JointError(float(np.sqrt(np.mean(err ** 2))), float(np.max(np.abs(err))),
                      phi, y, ref)


def fit(demo: Demonstration, learner: str = "batch", n_basis: int = 25,
        h: Optional[float] = None, kernel: str = "von_mises", alpha_z: float = ALPHA_Z,
        beta_z: float = BETA_Z, n_passes: Optional[int] = None) -> FitResult:
    """Learn both joint types and measure the reproduction error."""
    hh = default_h(n_basis, kernel) if h is None else float(h)
    joints: Dict[str, JointModel] = {}
    errors: Dict[str, JointError] = {}
    t_learn = 0.0
    for j in JOINTS:
        t0 = time.perf_counter()
        lwr, z0 = learn_joint(demo, j, learner, n_basis, hh, kernel, alpha_z, beta_z, n_passes)
        t_learn += time.perf_counter() - t0
        y0 = float(demo.series[j](np.zeros(1))[0])  # the demonstration at phase 0 [rad]
        joints[j] = JointModel(lwr.weights, demo.mean(j), y0, z0)
        errors[j] = reproduce(lwr, demo, j, y0, z0, alpha_z, beta_z)
    return FitResult(demo, learner, n_basis, hh, kernel, alpha_z, beta_z, joints, errors,
                     t_learn)
