#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Foot placement (issue 12, target 6): the 3 N s pushes around the walking defaults.

libcpg's foot placement (controller.h: above place_speed, the swing hip's target moves
forward by place_gain times the stance leg's speed beyond it, at most 0.5 rad) at the
defaults (0.4 rad s/m above 0.8 m/s), at neighbouring settings and off. Each setting walks
the benchmark's pushes (cpg.robustness_frequency: 3 N s forward and backward at the 8 phases
of the left leg's CPG, after 12 s, 30 s walks) on several robots and starts: the nominal
robot, legs x 0.8 / x 1.25, torso mass x 0.5 / x 1.5, an encoder offset of +10 mrad on all
four joints, and three true postures perturbed by +-50 mrad (seeds 1-3). A push is survived
when the walk has not fallen and walks at half its undisturbed speed or more
(cpg.robustness). One line per setting: pushes survived of 72 forward and of 72 backward,
the phases where a forward push falls on the nominal robot, the forward pushes survived per
condition, and whether the undisturbed walks
equal those with placement off (the same last omega: the placement never acted), naming
those that differ.
Writes OUT/results.txt.

Usage: experiments/foot_placement.py [--out DIR]  (~3 min on 2 cores)"""
from __future__ import annotations

import math

import common
from cpg import robustness, robustness_frequency as rf
from cpg import sim, walks

_C = sim.lib.cpg_sim_default_config()
DEFAULT = (_C.place_gain, _C.place_speed)  #: the sim's [rad s/m], [m/s]
POINTS = [DEFAULT, (0.2, 0.8), (0.3, 0.8), (0.6, 0.8), (0.4, 0.6), (0.4, 1.0), (0.0, 0.8)]
CONDITIONS = [("nominal", {}), ("legs x 0.8", {"leg_scale": 0.8}),
              ("legs x 1.25", {"leg_scale": 1.25}), ("torso x 0.5", {"torso_mass": 0.5}),
              ("torso x 1.5", {"torso_mass": 1.5}), ("offset +10 mrad", {"encoder_offset": (0.01, 0.01)})]
CONDITIONS += [("posture seed %d" % s, {"seed": s, "init_noise": rf.POSTURE_NOISE_RAD}) for s in (1, 2, 3)]
DURATION_S = 30.0


def plan(point):
    jobs = []
    for name, opts in CONDITIONS:
        base = dict(opts, place_gain=point[0], place_speed=point[1])
        jobs.append(((name, None, 0.0), base))
        for k in range(rf.PUSH_PHASES):
            phase = 2.0 * math.pi * k / rf.PUSH_PHASES
            for j in (rf.PUSH_NS, -rf.PUSH_NS):
                jobs.append(((name, phase, j), dict(base, push_impulse=j, push_time=rf.PUSH_TIME_S,
                                                    push_phase=phase)))
    return jobs


def measure(point, model, processes):
    jobs = plan(point)
    out = walks.run([walks.options(model, **o) for _, o in jobs], DURATION_S, processes)
    return {key: s for (key, _), s in zip(jobs, out)}


def survived(res, key) -> bool:
    s, ref = res[key], res[(key[0], None, 0.0)]
    return not s["fell"] and (ref["fell"] or s["speed_m_s"] >= robustness.WALKING_FRACTION * ref["speed_m_s"])


def main() -> None:
    a = common.parse(common.parser("foot_placement", __doc__))
    with common.results(a.out / "results.txt"):
        print("3 N s pushes at 8 phases x %d robots and starts, per foot placement setting"
              % len(CONDITIONS))
        off = measure((0.0, 0.8), a.model, a.processes)
        for p in POINTS:
            res = off if p[0] == 0.0 else measure(p, a.model, a.processes)
            pushes = [k for k in res if k[1] is not None]
            fwd = [k for k in pushes if k[2] > 0]
            back = [k for k in pushes if k[2] < 0]
            falls = ["%.2f" % k[1] for k in fwd if k[0] == "nominal" and not survived(res, k)]
            per = ["%s %d" % (n, sum(survived(res, k) for k in fwd if k[0] == n))
                   for n, _ in CONDITIONS]
            acted = [n for n, _ in CONDITIONS if res[(n, None, 0.0)]["omega_hat_last_rad_s"]
                     != off[(n, None, 0.0)]["omega_hat_last_rad_s"]]
            print("gain %.2f rad s/m above %.1f m/s: forward %d of %d, backward %d of %d survived; "
                  "nominal robot falls forward at phases [%s]; forward survived of 8 per "
                  "condition: %s; undisturbed walks %s" % (
                      p[0], p[1], sum(survived(res, k) for k in fwd), len(fwd),
                      sum(survived(res, k) for k in back), len(back), ", ".join(falls),
                      ", ".join(per),
                      "as with placement off" if not acted else
                      "as with placement off but for " + ", ".join(acted)), flush=True)


if __name__ == "__main__":
    main()
