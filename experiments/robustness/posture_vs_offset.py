#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Posture or calibration: what the former `--seed` measured. Before the true-posture fix the robot was
built in the perturbed posture with Box2D's joint reference angles taken from it, so every
perturbed start read q = 0: the controller saw the true posture minus the perturbation. For
seeds 1-10 at +-0.02 rad (experiments/posture_seeds.py's protocol: 60 s, omega0 4.78 rad/s,
K 0.5) and both networks, three walks each:

- true posture: `seed` (now the true perturbed posture, readings = the perturbed angles);
- calibration: the unperturbed robot with `encoder_offset` = -(the seed's perturbation);
- former seed: the perturbed posture read with that offset (the former readings exactly; only
  the knee stop, which used to move with the reference, stays at the straight knee).

Prints the final omegas (cpg.walks.final_omega) per seed and their ranges.
Usage: experiments/robustness/posture_vs_offset.py [--processes N]  (~10 s on 2 cores)"""
from __future__ import annotations

import argparse

from cpg import sim, walks
from cpg.robustness import NETWORKS as BENCHMARKED

NETWORKS = (("defaults", {}), ("reset only", BENCHMARKED["reset-only"]))
SEEDS = range(1, 11)
NOISE_RAD = 0.02


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--processes", type=int)
    a = ap.parse_args()
    for name, kw in NETWORKS:
        base = walks.options(None, omega0=4.78, K=0.5, **kw)
        post = [sim.Sim(log=False, seed=s, init_noise=NOISE_RAD, **base).summary()["init_posture_rad"]
                for s in SEEDS]
        off = [(-p["hip"], -p["knee"]) for p in post]
        jobs = ([dict(base, seed=s, init_noise=NOISE_RAD) for s in SEEDS]
                + [dict(base, encoder_offset=o) for o in off]
                + [dict(base, seed=s, init_noise=NOISE_RAD, encoder_offset=o) for s, o in zip(SEEDS, off)])
        runs = walks.run(jobs, 60.0, a.processes)
        n = len(SEEDS)
        for label, part in (("true posture", runs[:n]), ("calibration offset", runs[n:2 * n]),
                            ("former seed", runs[2 * n:])):
            om = [walks.final_omega(r["omega_per_step_rad_s"]) for r in part]
            falls = sum(r["fell"] for r in part)
            print("%-10s %-18s +-%.2f rad, seeds 1-10: %d fell, final omega %.2f-%.2f rad/s: %s"
                  % (name, label, NOISE_RAD, falls, min(om), max(om), " ".join("%.2f" % w for w in om)),
                  flush=True)


if __name__ == "__main__":
    main()
