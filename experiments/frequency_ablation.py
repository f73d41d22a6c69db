#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Frequency ablation (sim_box2d/README.md, "Frequency targets"): the final omega of 60 s walks
from standing for the conditions of the issue-12 rows that decide between settings (the
robot, calibration, the 3 deg slope), for the defaults and for the settings they were chosen
against: the level calibration off (main's defaults before issue 12), its clamp at
0.1 rad, phase couplings k_c 2 / 4 / 16.
One line per setting; each cell is the final omega [rad/s] and its deviation from the row's
reference (robot rows: the pendulum estimate of that robot; calibration rows and the 1 % larger
pattern amplitude r0: the setting's own nominal walk), or the fall time, or "stops" when the walk ends below half the nominal
speed (cpg.robustness' survival rule). Then, with the defaults at fixed omega (adaptation
off) set to each robot's pendulum estimate: the cadence pi / T_step (mean of the last 40
steps), which eq (19) would have to agree with. Last, from the log of a 30 s walk with the
calibration off: the slope between the feet at the heel strikes after 10 s, of the foot
centres the sim logs and of the joint angles (controller.h's formula, shank/thigh 0.95).
Writes OUT/results.txt.
Usage: experiments/frequency_ablation.py [--out DIR]  (~20 s on 2 cores)"""
from __future__ import annotations

import math

import numpy as np

import common
from cpg import sim, walks

SETTINGS = (("defaults (k_c 8, level 0.3, clamp 0.02 rad)", {}),
            ("level calibration off", {"level_gain": 0.0}),
            ("level clamp 0.1 rad", {"level_offset_max": 0.1}),
            ("k_c 2", {"phase_coupling": 2.0}),
            ("k_c 4", {"phase_coupling": 4.0}),
            ("k_c 16", {"phase_coupling": 16.0}))
CONDITIONS = (("nominal", {}), ("leg x0.8", {"leg_scale": 0.8}), ("leg x1.25", {"leg_scale": 1.25}),
              ("torso x0.5", {"torso_mass": 0.5}), ("torso x1.5", {"torso_mass": 1.5}),
              ("hips +10 mrad", {"encoder_offset": (0.01, 0.0)}),
              ("hips -10 mrad", {"encoder_offset": (-0.01, 0.0)}),
              ("knees +10 mrad", {"encoder_offset": (0.0, 0.01)}),
              ("uphill 3 deg", {"slope": 3.0, "terrain_at": 0.3}),
              ("r0 x1.01", {"r0": 0.707}))
CALIBRATION = ("hips", "knees", "r0")


def main() -> None:
    a = common.parse(common.parser("frequency_ablation", __doc__))
    jobs = [walks.options(a.model, **dict(kw, **c)) for _, kw in SETTINGS for _, c in CONDITIONS]
    res = iter(walks.run(jobs, 60.0, a.processes))
    with common.results(a.out / "results.txt"):
        print("%-44s " % "setting" + " | ".join("%-18s" % n for n, _ in CONDITIONS))
        for name, _ in SETTINGS:
            runs = [next(res) for _ in CONDITIONS]
            nom = runs[0]
            w_nom = walks.final_omega(nom["omega_per_step_rad_s"])
            cells = []
            for (cname, _), s in zip(CONDITIONS, runs):
                if s["fell"]:
                    cells.append("fell at %.1f s" % s["fall_time_s"])
                    continue
                w = walks.final_omega(s["omega_per_step_rad_s"])
                ref = w_nom if cname.startswith(CALIBRATION) else s["omega_pendulum_rad_s"]
                stop = " stops" if s["speed_m_s"] < 0.5 * nom["speed_m_s"] else ""
                cells.append("%.2f (%+.0f %%)%s" % (w, 100.0 * (w / ref - 1.0), stop))
            print("%-44s " % name + " | ".join("%-18s" % c for c in cells), flush=True)
        print("\nfixed omega (adapt off) = the robot's pendulum estimate, defaults otherwise:")
        fixed = [("nominal", 1.0), ("leg x0.8", 0.8), ("leg x1.25", 1.25)]
        runs = walks.run([walks.options(a.model, adapt=False, leg_scale=s_,
                                        omega0=walks.sim.PENDULUM_OMEGA / math.sqrt(s_))
                          for _, s_ in fixed], 60.0, a.processes)
        for (name, s_), s in zip(fixed, runs):
            w = walks.sim.PENDULUM_OMEGA / math.sqrt(s_)
            st = s["step_times_s"][-40:]
            cad = "cadence %.2f rad/s" % (math.pi / (sum(st) / len(st))) if st else "no steps"
            print("  %-10s omega %.2f rad/s: %s, %s" % (name, w, "fell at %.1f s" % s["fall_time_s"]
                                                       if s["fell"] else "walks 60 s", cad), flush=True)
        walk = sim.walk(duration=30.0, level_gain=0.0, **({"model": str(a.model)} if a.model else {}))
        log, t = walk.log, np.asarray(walk.log["t_s"])
        idx = [int(np.argmin(np.abs(t - te))) for te in walk.events[:, 0] if te > 10.0]
        q = {k: np.asarray(log[k])[idx] for k in ("q_lhip_rad", "q_lknee_rad", "q_rhip_rad", "q_rknee_rad")}
        feet = {}
        for leg in ("l", "r"):
            th = -q["q_%ship_rad" % leg]
            sh = th - q["q_%sknee_rad" % leg]
            feet[leg] = (np.sin(th) + 0.95 * np.sin(sh), -(np.cos(th) + 0.95 * np.cos(sh)))
        est = (feet["r"][1] - feet["l"][1]) / (feet["r"][0] - feet["l"][0])
        true = ((np.asarray(log["foot_ry_m"]) - np.asarray(log["foot_ly_m"]))[idx]
                / (np.asarray(log["foot_rx_m"]) - np.asarray(log["foot_lx_m"]))[idx])
        print("\nfeet at %d heel strikes (calibration off): slope of the logged foot centres %.5f, "
              "of the joint angles %.5f (mean)" % (len(idx), float(np.mean(true)), float(np.mean(est))))


if __name__ == "__main__":
    main()
