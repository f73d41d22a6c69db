#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Hip-gain experiment (experiments/README.md, "Why the reset-only network lands at +50 %"):
the 9 walks of cpg.walks.GRID (30 s) of the reset-only network (phase coupling 0, knee gain 6)
for hip gains Kp_hip 1-8 N m/rad; one line per gain: falls, the final omegas of the walks that
did not fall and the convergence steps at K 0.5 (cpg.walks' definitions). Then the same with
the phase coupling of the defaults. Writes OUT/results.txt.
Usage: experiments/hip_gain_sweep.py [--out DIR]  (~10 s on 2 cores)"""
from __future__ import annotations

import common
from cpg import walks

SWEEPS = (("reset-only network (phase_coupling 0, Kp_knee 6, Kd 0.2, y_m hip sym):",
           common.reset_only(), (1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0)),
          ("with the defaults' phase coupling (k_c 8 1/s) and Kp_knee 8:",
           {"kp_knee": 8.0, "phase_coupling": 8.0}, (2.0, 4.0, 8.0)))


def line(label: str, runs: list) -> None:
    ok = [r for r in runs if not r.summary["fell"]]
    finals = [walks.final_omega(r.summary["omega_per_step_rad_s"]) for r in ok]
    to5 = [walks.convergence_steps(r.summary["omega_per_step_rad_s"]) for r in ok if r.K == 0.5]
    rng = "%.2f-%.2f rad/s" % (min(finals), max(finals)) if finals else "-"
    print("%-34s falls %d of 9, final omega %s, steps to 5 %% at K 0.5 (runs that walk) %s"
          % (label, len(runs) - len(ok), rng, to5), flush=True)


def main() -> None:
    a = common.parse(common.parser("hip_gain_sweep", __doc__))
    with common.results(a.out / "results.txt"):
        for title, kw, gains in SWEEPS:
            print(title)
            for kp in gains:
                line("  Kp_hip %.0f N m/rad" % kp, walks.grid(walks.options(a.model, kp_hip=kp, **kw), 30.0,
                                                              a.processes))


if __name__ == "__main__":
    main()
