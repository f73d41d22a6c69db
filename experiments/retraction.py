#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Swing-leg retraction (issue 12): the frequency benchmark around the walking defaults.

libcpg's retraction (controller.h: from hip phase retract_phase to touchdown, the swing hip's
target is moved back by retract_angle) with the pattern size r0, at the defaults (0.05 rad,
5.4 rad, 0.75) and at each of its neighbours one step away on one or two axes (0.03 / 0.07
rad, 5.3 / 5.5 rad, 0.73 / 0.77), plus the retraction off (r0 0.7 / 0.75: the previous
defaults, and the pattern size alone). Each point is the whole of
`python -m cpg.robustness_frequency` (cpg.robustness_frequency.run with those sim options),
printed as one line: rows passed, the nominal omega and its distance to the pendulum
estimate, the leg-length ratios omega(x0.8) / omega(x1) and omega(x1.25) / omega(x1) against
the pendulum's 1.118 / 0.894, the largest calibration shift, the spread of the demonstrations
and the failed rows. Then the swing foot's approach at touchdown with and without the
retraction (30 s walks, the heel strikes after 15 s: the foot centre's velocity over the
last 10 ms and its fall over the last 20 ms). Writes OUT/results.txt.

Usage: experiments/retraction.py [--out DIR]  (~8 min on 2 cores)"""
from __future__ import annotations

import math

import numpy as np

import common
from cpg import robustness_frequency as rf
from cpg import sim, walks

_C = sim.lib.cpg_sim_default_config()
DEFAULT = (_C.retract_angle, _C.retract_phase, _C.r0)  #: the sim's [rad], [rad], [-]
POINTS = [DEFAULT, (0.03, 5.4, 0.73), (0.07, 5.4, 0.77), (0.05, 5.3, 0.75), (0.05, 5.5, 0.75),
          (0.07, 5.5, 0.75), (0.05, 5.4, 0.73), (0.05, 5.4, 0.77), (0.05, 5.4, 0.70),
          (0.0, 5.4, 0.70), (0.0, 5.4, 0.75)]


def line(point, out) -> str:
    walked = {tuple(w["key"]): w for w in out["walks_measured"]}

    def om(key):
        w = walked.get(key, {})
        return float("nan") if w.get("fell", True) else w["omega_final_rad_s"]

    nom = om(("nominal",))
    short, long_ = om(("leg", 0.8)), om(("leg", 1.25))
    calib = [abs(om(k) / nom - 1) for k in walked if k[0] == "offset"]
    demos = [om(k) for k in walked if k[0] == "demo"]
    targets = [r for r in out["rows"] if not r.get("info")]
    failed = [r["condition"] for r in targets if not r["pass"]]
    pushes = sum(1 for c in failed if c.startswith("forward 3 N s"))
    others = [c for c in failed if not c.startswith("forward 3 N s")]
    return ("retract %.2f rad from %.1f rad, r0 %.2f: %d of %d rows; nominal %.2f rad/s (%+.1f %%); "
            "leg ratios %.3f / %.3f; calibration <= %.1f %%; demonstrations %.2f-%.2f rad/s; "
            "forward 3 N s falls at %d of 8 phases%s" % (
                point[0], point[1], point[2], len(targets) - len(failed), len(targets), nom,
                100 * (nom / sim.PENDULUM_OMEGA - 1), short / nom, long_ / nom,
                100 * max(calib), min(demos), max(demos), pushes,
                "; also fails: " + ", ".join(others) if others else ""))


def touchdown(model, opts) -> str:
    """The swing foot's approach over the heel strikes after 15 s of a 30 s walk."""
    w = sim.walk(duration=30.0, **walks.options(model, **opts))
    d, hs = w.log, w.log["heel_strike"]
    down, fwd, fall = [], [], []
    for i in np.where((hs >= 0) & (d["t_s"] > 15.0))[0]:
        side = "l" if int(hs[i]) == 0 else "r"
        fy, fx = d["foot_%sy_m" % side], d["foot_%sx_m" % side]
        down.append((fy[i - 11] - fy[i - 1]) / 0.010)
        fwd.append((fx[i - 1] - fx[i - 11]) / 0.010)
        fall.append(1e3 * (fy[i - 21] - fy[i - 1]))
    ang = [math.degrees(math.atan2(a, b)) for a, b in zip(down, fwd)]
    return ("down %.3f-%.3f m/s, forward %.2f-%.2f m/s (%.1f-%.1f deg below horizontal); "
            "fall over the last 20 ms %.1f-%.1f mm" % (min(down), max(down), min(fwd), max(fwd),
                                                         min(ang), max(ang), min(fall), max(fall)))


def main() -> None:
    a = common.parse(common.parser("retraction", __doc__))
    with common.results(a.out / "results.txt"):
        print("frequency benchmark (python -m cpg.robustness_frequency) per retraction setting;")
        print("pendulum leg ratios 1.118 / 0.894")
        for p in POINTS:
            out = rf.run("default", a.processes, a.model,
                         overrides={"retract_angle": p[0], "retract_phase": p[1], "r0": p[2]})
            print(line(p, out), flush=True)
        print("swing foot at touchdown, last 10 ms before the heel strike:")
        print("  retraction off (r0 0.70): " + touchdown(a.model, {"retract_angle": 0.0, "r0": 0.7}))
        print("  defaults:                 " + touchdown(a.model, {}))


if __name__ == "__main__":
    main()
