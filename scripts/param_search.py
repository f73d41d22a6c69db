#!/usr/bin/env python3
"""Rerunnable parameter search: which controller values make the Box2D biped walk.

Starts from the paper's Table II (r0 0.7, y_m hip 0 / knee 0.35, Kp 8 / 6, Kd 0.05)
and varies the PD damping Kd, a common scale of both Kp, and the hip offset y_m_hip
(0 as in Table II, or 'sym': centre the heel-strike posture, see walker.cpp).
Each candidate walks from standing for --duration s from omega0 = 4.78 and from 10
rad/s (K = 0.5). A candidate *walks* if neither run falls, the last 10 omega-hat
values stay within 5 % and no stance foot slips more than 10 mm in the last 10
steps. Among walking candidates the one closest to Table II (fewest changed values,
then smallest change of Kd) is chosen: the search never looks at the pendulum
estimate, so the adapted frequency it lands on is a result, not a fit.

--wide adds a second table that varies the pattern (r0, y_m_knee) around the chosen
set, to show how the fixed point depends on it (informational).

Writes figures/sim/param_search.csv (and param_search_wide.csv) and prints tables.
Needs the cpg package with cpg.sim (pip install ./python).
"""
from __future__ import annotations

import argparse
import csv
import itertools
from pathlib import Path

import numpy as np

from cpg import sim

ROOT = Path(__file__).resolve().parents[1]
DEMO = ROOT / "data" / "gait" / "opensim_subject01_walk_right_cycle.csv"
SOURCE = {"demo": DEMO}  # or {"model": path} with --model
TABLE2 = {"kd": 0.05, "kp_scale": 1.0, "y_m_hip": 0.0, "r0": 0.7, "y_m_knee": 0.35}


def evaluate(params: dict, duration: float) -> dict:
    """Walk from omega0 = 4.78 and 10 rad/s; return the walking measures."""
    out = dict(params)
    finals = []
    ok = True
    for w0 in (4.78, 10.0):
        s = sim.Sim(**SOURCE, log=False, omega0=w0, K=0.5, kd=params["kd"],
                    kp_hip=8.0 * params["kp_scale"], kp_knee=6.0 * params["kp_scale"],
                    y_m_hip=params["y_m_hip"], r0=params["r0"], y_m_knee=params["y_m_knee"])
        s.run(duration)
        m = s.summary()
        om = np.array(m["omega_per_step"][-10:])
        slip = max(m["slip_per_step_m"][-10:]) if m["slip_per_step_m"] else float("nan")
        spread = float(np.ptp(om) / om.mean()) if len(om) >= 10 else float("inf")
        walked = (not m["fell"]) and spread < 0.05 and slip < 0.010
        ok = ok and walked
        key = "w0_%g" % w0
        out[key + "_fell_s"] = m["fall_time_s"] if m["fell"] else ""
        out[key + "_omega"] = round(float(om.mean()), 3) if len(om) else ""
        out[key + "_spread"] = round(spread, 4)
        out[key + "_slip_mm"] = round(1000 * slip, 2)
        if walked:
            finals.append(float(om.mean()))
        if w0 == 4.78:
            out["speed_mps"] = round(m["speed_mps"], 3)
            out["cot"] = round(m["cost_of_transport"], 3) if m["cost_of_transport"] is not None else ""
            out["step_s"] = round(m["step_time_mean_s"], 4) if m["step_time_mean_s"] is not None else ""
    out["walks"] = ok
    out["omega_star"] = round(float(np.mean(finals)), 3) if ok else ""
    out["changed"] = sum(1 for k in ("kd", "kp_scale", "y_m_hip") if params[k] != TABLE2[k])
    return out


def table(rows: list, cols: list) -> None:
    print("  ".join("%10s" % c[:10] for c in cols))
    for r in rows:
        print("  ".join("%10s" % (("%.4g" % r[c]) if isinstance(r[c], float) else str(r[c]))[:10] for c in cols))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", type=Path, default=None,
                    help="learned .cpgmodel (default: the sim learns from the bundled demo CSV)")
    ap.add_argument("--duration", type=float, default=30.0, help="walk per run [s]")
    ap.add_argument("--wide", action="store_true", help="also vary r0 and y_m_knee")
    ap.add_argument("--out", type=Path, default=ROOT / "figures" / "sim")
    a = ap.parse_args()
    if a.model is not None:
        SOURCE.clear()
        SOURCE["model"] = a.model
    a.out.mkdir(parents=True, exist_ok=True)

    rows = []
    for kd, ks, ymh in itertools.product((0.05, 0.1, 0.2, 0.3, 0.5), (1.0, 1.5, 2.0), (0.0, "sym")):
        rows.append(evaluate({"kd": kd, "kp_scale": ks, "y_m_hip": ymh, "r0": 0.7, "y_m_knee": 0.35},
                             a.duration))
    cols = list(rows[0].keys())
    with open(a.out / "param_search.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        w.writerows(rows)
    show = ["kd", "kp_scale", "y_m_hip", "walks", "omega_star", "w0_4.78_fell_s", "w0_4.78_spread",
            "w0_4.78_slip_mm", "speed_mps", "cot"]
    print("Stage 1: Table II pattern (r0 0.7, y_m_knee 0.35); PD and hip offset varied")
    table(rows, show)
    walking = [r for r in rows if r["walks"]]
    t2 = [r for r in rows if r["changed"] == 0][0]
    print("\nTable II exactly: walks = %s (omega0 4.78: fell at %s s, spread %s, slip %s mm)"
          % (t2["walks"], t2["w0_4.78_fell_s"] or "never", t2["w0_4.78_spread"], t2["w0_4.78_slip_mm"]))
    if not walking:
        print("no candidate walks")
        return
    best = min(walking, key=lambda r: (r["changed"], abs(np.log(r["kd"] / 0.05)), r["kp_scale"]))
    print("chosen (closest to Table II that walks): kd %g, Kp x%g, y_m_hip %s -> omega* %s rad/s"
          % (best["kd"], best["kp_scale"], best["y_m_hip"], best["omega_star"]))

    if a.wide:
        wide = []
        for r0, ymk in itertools.product((0.6, 0.7, 0.8, 0.9), (0.25, 0.35, 0.45)):
            wide.append(evaluate({"kd": best["kd"], "kp_scale": best["kp_scale"], "y_m_hip": best["y_m_hip"],
                                  "r0": r0, "y_m_knee": ymk}, a.duration))
        with open(a.out / "param_search_wide.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=cols)
            w.writeheader()
            w.writerows(wide)
        print("\nStage 2 (informational): pattern varied around the chosen PD")
        table(wide, ["r0", "y_m_knee", "walks", "omega_star", "w0_4.78_omega", "w0_10_omega",
                     "w0_4.78_spread", "speed_mps", "cot", "step_s"])


if __name__ == "__main__":
    main()
