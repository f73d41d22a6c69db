#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Posture experiment: how the adapted frequency depends on the standing posture. 10 walks of
60 s (omega0 4.78 rad/s, K 0.5), the standing joint angles perturbed by +-noise (seeds 1-10),
for the defaults (phase coupling) and the reset-only network; one line per network and noise
level: the final omegas (cpg.walks.final_omega) and their range relative to the smallest;
then the defaults at +-0.02 rad with other coupling strengths k_c and phase-error clamps.
Writes OUT/results.txt. Usage: experiments/posture_seeds.py [--out DIR]  (~20 s on 2 cores)"""
from __future__ import annotations

import common
from cpg import walks

NETWORKS = (("defaults (k_c 8, Kp knee 8)", {}),
            ("reset only (k_c 0, Kp knee 6)", common.reset_only()))
NOISE_RAD = (0.001, 0.005, 0.02)
SEEDS = range(1, 11)
COUPLINGS = tuple(("k_c %g 1/s" % k, {"phase_coupling": k}) for k in (4.0, 16.0, 40.0)) + tuple(
    ("phase_error_max %g rad" % e, {"phase_error_max": e}) for e in (0.2, 2.0))


def line(name: str, noise: float, opts: dict, processes) -> None:
    runs = walks.run([dict(opts, seed=s) for s in SEEDS], 60.0, processes)
    finals = [walks.final_omega(m["omega_per_step_rad_s"]) for m in runs if not m["fell"]]
    falls = sum(m["fell"] for m in runs)
    rng = 100.0 * (max(finals) - min(finals)) / min(finals) if finals else float("nan")
    steps = [(m["step_time_mean_s"], m["step_length_mean_m"]) for m in runs if not m["fell"]]
    print("%-30s noise %.3f rad: %d of %d fell, final omega %.2f-%.2f rad/s (range %.0f %%), "
          "steps of %.3f-%.3f s and %.3f-%.3f m"
          % (name, noise, falls, len(runs), min(finals, default=float("nan")), max(finals, default=float("nan")),
             rng, min(t for t, _ in steps), max(t for t, _ in steps), min(x for _, x in steps),
             max(x for _, x in steps)), flush=True)


def main() -> None:
    a = common.parse(common.parser("posture_seeds", __doc__))
    with common.results(a.out / "results.txt"):
        for name, kw in NETWORKS:
            for noise in NOISE_RAD:
                line(name, noise, walks.options(a.model, omega0=4.78, K=0.5, init_noise=noise, **kw), a.processes)
        for name, kw in COUPLINGS:
            line("defaults, " + name, 0.02, walks.options(a.model, omega0=4.78, K=0.5, init_noise=0.02, **kw),
                 a.processes)


if __name__ == "__main__":
    main()
