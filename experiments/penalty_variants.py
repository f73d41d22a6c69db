#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Penalty-ground experiment (experiments/README.md, "A compliant (penalty) ground"): the 9
walks of cpg.walks.GRID (60 s) of the reset-only network (phase coupling 0, Kp knee 6) for
rigid contact, the penalty defaults and one-at-a-time variants of k, c, ct and substeps, then
rigid and penalty with the defaults' phase coupling; one line per variant: falls, final omegas
and their spread, convergence steps at K 0.5, sliding, the time with both feet off the ground
and the raw contact rises per heel strike over the last 10 s, cost of transport, real-time
factor. Writes OUT/results.txt.
Usage: experiments/penalty_variants.py [--out DIR] [name filter ...]  (~1 min on 2 cores)"""
from __future__ import annotations

import numpy as np

import common
from cpg import sim, walks

RESET_ONLY = common.reset_only()
VARIANTS = (("rigid", RESET_ONLY),
            ("penalty default (k 2e4, c 100, ct 150, N 8)", dict(RESET_ONLY, contact="penalty")),
            ("ct 300, N 16", dict(RESET_ONLY, contact="penalty", substeps=16, contact_ct=300.0)),
            ("ct 600, N 32", dict(RESET_ONLY, contact="penalty", substeps=32, contact_ct=600.0)),
            ("k 1e4", dict(RESET_ONLY, contact="penalty", contact_k=1e4)),
            ("k 5e4", dict(RESET_ONLY, contact="penalty", contact_k=5e4)),
            ("c 50", dict(RESET_ONLY, contact="penalty", contact_c=50.0)),
            ("c 200", dict(RESET_ONLY, contact="penalty", contact_c=200.0)),
            ("N 4", dict(RESET_ONLY, contact="penalty", substeps=4)),
            ("coupled (defaults), rigid", {}),
            ("coupled (defaults), penalty default", {"contact": "penalty"}))
TAIL_S = 10.0  # the contact measures are taken over the walk's last 10 s


def measure(w: sim.Walk) -> dict:
    """The walk's measures plus the airborne fraction and contact rises of its last 10 s."""
    log = w.log
    m = log["t_s"] > log["t_s"][-1] - TAIL_S
    air = float(np.mean((log["contact_l"][m] < 0.5) & (log["contact_r"][m] < 0.5)))
    rises = sum(int(np.sum(np.diff(log[c][m]) > 0.5)) for c in ("contact_l", "contact_r"))
    strikes = int(np.sum(log["heel_strike"][m] >= 0))
    return dict(walks.measures(w.summary), airborne=air, rises_per_strike=rises / max(strikes, 1))


def main() -> None:
    ap = common.parser("penalty_variants", __doc__)
    ap.add_argument("names", nargs="*", help="run only the variants whose name contains one of these")
    a = common.parse(ap)
    chosen = [v for v in VARIANTS if not a.names or any(s in v[0] for s in a.names)]
    with common.results(a.out / "results.txt"):
        for name, kw in chosen:
            opts = walks.options(a.model, **kw)
            rows = walks.run([dict(opts, omega0=w0, K=k) for w0, k in walks.GRID], 60.0, a.processes, measure)
            f = np.array([r["omega_final_rad_s"] for r in rows])
            conv = [r["convergence_steps"] for (_, k), r in zip(walks.GRID, rows) if k == 0.5]
            print("%-45s falls %d | omega* %.2f-%.2f spread %.1f %% | vs 7.87 %+.0f..%+.0f %% | K0.5 to5%% %s | "
                  "slip max %.1f mm | airborne %.0f-%.0f %% | rises/step %.1f-%.1f | CoT %.2f-%.2f | RTx %.0f" % (
                      name, sum(r["fell"] for r in rows), f.min(), f.max(), 100 * np.ptp(f) / f.mean(),
                      100 * (f.min() / sim.PENDULUM_OMEGA - 1), 100 * (f.max() / sim.PENDULUM_OMEGA - 1), conv,
                      max(r["slip_max_mm"] for r in rows), 100 * min(r["airborne"] for r in rows),
                      100 * max(r["airborne"] for r in rows), min(r["rises_per_strike"] for r in rows),
                      max(r["rises_per_strike"] for r in rows), min(r["cost_of_transport"] for r in rows),
                      max(r["cost_of_transport"] for r in rows), np.median([r["realtime_factor"] for r in rows])),
                  flush=True)


if __name__ == "__main__":
    main()
