#!/usr/bin/env python3
"""The issue's walking targets, measured: 9 walks from standing (omega0 in
{4.19, 4.78, 10} rad/s x K in {0.2, 0.5, 0.8}), 60 s each, with the sim's
default parameters (or --paper, or explicit values), plus the sim speed. Prints a table and PASS/FAIL
per target; writes figures/sim/targets.json. Exit status 0 even if a target
fails (it is a measurement, not a test); --strict makes failures exit 1.

Targets (issue 4): no fall in 60 s; the same final omega within 1 %; that omega
within 15 % of the pendulum estimate 7.87 rad/s (eq 21, PAPER.md erratum 7);
within 5 % of its final value in <= 15 steps at K = 0.5; stance-foot slip of a
few mm per step at most (sliding while in contact; the
shift of the contact point after post-touchdown bounces is reported beside it); >= 250x real time for the full closed loop.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from cpg import sim

ROOT = Path(__file__).resolve().parents[1]
DEMO = ROOT / "data" / "gait" / "opensim_subject01_walk_right_cycle.csv"
SOURCE = {"demo": DEMO}  # sim.Sim keywords for every walk: model source (--model) and parameters
PENDULUM = sim.PENDULUM_OMEGA  # rad/s, eq (21) with sqrt(l_human / l_robot)


# The final omega is the mean omega-hat over the last 100 steps (~27 s of the 60 s walk, well
# after convergence): omega-hat jitters by about 1 % step to step (post-touchdown bounces
# vary the step time), so a short window would measure the jitter, not the fixed point.
FINAL_STEPS = 100


def steps_to_within(omegas: list, final: float, tol: float = 0.05) -> int:
    """Heel strikes after which every omega-hat stays within tol of final."""
    n = 0
    for i, w in enumerate(omegas):
        if abs(w - final) > tol * final:
            n = i + 1
    return n


def batch_se(omegas: list, n: int = FINAL_STEPS, batches: int = 10) -> float:
    """Standard error of the mean of the last n omega-hat values by batch means (batches of
    n / batches steps, so that step-to-step correlation does not make it look smaller)."""
    b = np.array(omegas[-n:], dtype=float).reshape(batches, -1).mean(axis=1)
    return float(np.std(b, ddof=1) / np.sqrt(batches))


def steps_to_within_smoothed(omegas: list, final: float, tol: float = 0.05, k: int = 5) -> int:
    """As steps_to_within, on the centred k-step mean of omega-hat (step-to-step jitter
    averaged out; each mean is counted at its centre step)."""
    sm = np.convolve(np.asarray(omegas, dtype=float), np.ones(k) / k, mode="valid")
    return steps_to_within(list(sm), final, tol) + (k - 1) // 2 if len(sm) else len(omegas)


# Expected range of 9 independent normal samples in units of their standard deviation: a
# spread of the 9 final omegas near E[range] * se is what the jitter alone would give.
RANGE9 = 2.970


def first_entry(omegas: list, final: float, tol: float = 0.05) -> int:
    """First heel strike at which omega-hat is within tol of final."""
    for i, w in enumerate(omegas):
        if abs(w - final) <= tol * final:
            return i
    return len(omegas)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", type=Path, default=None,
                    help="learned .cpgmodel (default: the sim learns from the bundled demo CSV)")
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--strict", action="store_true")
    ap.add_argument("--paper", action="store_true", help="Table II values exactly instead of the defaults")
    ap.add_argument("--r0", type=float, help="pattern amplitude [-] (default: the sim's)")
    ap.add_argument("--ym-hip", help="hip offset [rad] or 'sym' (default: the sim's)")
    ap.add_argument("--ym-knee", type=float, help="knee offset [rad] (default: the sim's)")
    ap.add_argument("--kd", type=float, help="PD damping [N m s/rad] (default: the sim's)")
    ap.add_argument("--kp-knee", type=float, help="knee PD gain [N m/rad] (default: the sim's)")
    ap.add_argument("--phase-coupling", type=float,
                    help="controller phase coupling k_c [1/s], 0 = off (default: the sim's)")
    ap.add_argument("--contact", choices=("rigid", "penalty"),
                    help="foot-ground contact (default: the sim's, rigid; sim_box2d/README.md)")
    ap.add_argument("--substeps", type=int, help="Box2D steps per 1 ms tick (default: the sim's)")
    ap.add_argument("--out", type=Path, default=ROOT / "figures" / "sim" / "targets.json")
    a = ap.parse_args()
    if a.model is not None and not a.model.is_file():
        ap.error("--model %s: no such file" % a.model)
    if not 0.0 < a.duration <= 1e6:
        ap.error("--duration must be in (0, 1e6] s, got %r" % a.duration)
    if a.model is not None:
        SOURCE.clear()
        SOURCE["model"] = a.model
    # the preset and explicit parameter values apply to every walk below (targets, benchmark, map, seeds)
    if a.paper:
        SOURCE["paper"] = True
    for key, v in (("r0", a.r0), ("y_m_knee", a.ym_knee), ("kd", a.kd), ("kp_knee", a.kp_knee),
                   ("phase_coupling", a.phase_coupling)):
        if v is not None:
            SOURCE[key] = v
    if a.contact is not None:
        SOURCE["contact"] = a.contact
    if a.substeps is not None:
        SOURCE["substeps"] = a.substeps
    if a.ym_hip is not None:
        try:
            SOURCE["y_m_hip"] = a.ym_hip if a.ym_hip == "sym" else float(a.ym_hip)
        except ValueError:
            ap.error("--ym-hip must be a number [rad] or 'sym', got %r" % a.ym_hip)
    try:  # one sim with the chosen values: a bad value is a usage error, not a traceback
        sim.Sim(**SOURCE, log=False)
    except (ValueError, sim.SimError) as e:
        ap.error(str(e))

    rows = []
    print("omega* = mean omega-hat over the last %d steps; jitter = its std; to5%% = last step outside "
          "+-5 %% of omega*, in5%% = first step inside" % FINAL_STEPS)
    print("%7s %4s %6s %8s %8s %7s %6s %6s %7s %7s %8s %7s %6s" % ("omega0", "K", "fell", "omega*", "vs7.87",
          "jitter", "to5%", "in5%", "T_step", "v_m/s", "slip_mm", "CoT", "RTx"))
    for w0 in (4.19, 4.78, 10.0):
        for K in (0.2, 0.5, 0.8):
            s = sim.Sim(**SOURCE, log=False, omega0=w0, K=K)
            s.run(a.duration)
            m = s.summary()
            om = m["omega_per_step"]
            final = float(np.mean(om[-FINAL_STEPS:])) if om else float("nan")
            r = {"omega0": w0, "K": K, "fell": m["fell"], "fall_time_s": m["fall_time_s"],
                 "omega_final": final, "omega_last": m["omega_final"],
                 "pct_vs_pendulum": 100.0 * (final - PENDULUM) / PENDULUM,
                 "steps_to_5pct": steps_to_within(om, final), "first_in_5pct": first_entry(om, final),
                 "jitter_pct": 100.0 * float(np.std(om[-FINAL_STEPS:]) / final), "steps": m["steps"],
                 "se_pct": 100.0 * batch_se(om) / final if len(om) >= FINAL_STEPS else float("nan"),
                 "steps_to_5pct_smoothed": steps_to_within_smoothed(om, final),
                 "step_time_s": m["step_time_mean_s"], "step_length_m": m["step_length_mean_m"],
                 "speed_mps": m["speed_mps"], "slip_max_mm": 1000.0 * max(m["slip_per_step_m"][-20:] or [float("nan")]),
                 "touchdown_shift_max_mm": 1000.0 * max(m["touchdown_shift_per_step_m"][-20:] or [float("nan")]),
                 "cot": m["cost_of_transport"], "realtime_factor": m["realtime_factor"]}
            rows.append(r)
            print("%7.2f %4.1f %6s %8.3f %+7.1f%% %6.1f%% %6d %6d %7.3f %7.3f %8.2f %7.3f %6.0f" % (
                w0, K, r["fell"], final, r["pct_vs_pendulum"], r["jitter_pct"], r["steps_to_5pct"],
                r["first_in_5pct"], r["step_time_s"] or 0,
                r["speed_mps"], r["slip_max_mm"], r["cot"] or float("nan"), r["realtime_factor"]))

    # benchmark: the full closed loop (controller tick + Box2D step, log off), best of 3
    bench = []
    for _ in range(3):
        s = sim.Sim(**SOURCE, log=False)
        s.run(60.0)
        m = s.summary()
        bench.append((m["realtime_factor"], m["realtime_factor_cpu"]))
    rt, rt_cpu = max(b[0] for b in bench), max(b[1] for b in bench)
    finals = np.array([r["omega_final"] for r in rows])
    spread = float(np.ptp(finals) / finals.mean())
    targets = [
        ("no fall in %g s (9 runs)" % a.duration, all(not r["fell"] for r in rows),
         "%d/9 fell" % sum(r["fell"] for r in rows)),
        ("same final omega within 1 %", spread < 0.01, "spread %.2f %% (%.3f..%.3f rad/s)"
         % (100 * spread, finals.min(), finals.max())),
        ("within 15 % of 7.87 rad/s", all(abs(r["pct_vs_pendulum"]) < 15 for r in rows),
         "%+.1f %% (mean %.3f rad/s)" % (100 * (finals.mean() - PENDULUM) / PENDULUM, finals.mean())),
        ("within 5 % in <= 15 steps at K = 0.5", all(r["steps_to_5pct"] <= 15 for r in rows if r["K"] == 0.5),
         "last exit at steps %s, first entry at %s"
         % ([r["steps_to_5pct"] for r in rows if r["K"] == 0.5], [r["first_in_5pct"] for r in rows if r["K"] == 0.5])),
        ("stance sliding <= 5 mm per step (last 20)", all(r["slip_max_mm"] <= 5.0 for r in rows),
         "max %.2f mm; touchdown point shift after bounces max %.1f mm"
         % (max(r["slip_max_mm"] for r in rows), max(r["touchdown_shift_max_mm"] for r in rows))),
        (">= 250x real time", rt >= 250, "%.0fx wall, %.0fx CPU time (60 s walk, log off, best of 3; "
         "the machine is shared)" % (rt, rt_cpu)),
    ]
    print()
    for name, ok, detail in targets:
        print("%-4s %-40s %s" % ("PASS" if ok else "FAIL", name, detail))
    # Beside the targets (not instead): how much of the spread and of the convergence count
    # the step-to-step jitter explains.
    se = np.array([r["se_pct"] for r in rows])
    noise = RANGE9 * float(np.sqrt(np.mean(se ** 2)))
    print("\njitter: standard error of each final omega (batch means) %.2f-%.2f %%; 9 runs sharing one fixed "
          "point would spread %.2f %% on average from it alone (measured %.2f %%)"
          % (np.nanmin(se), np.nanmax(se), noise, 100 * spread))
    print("convergence of the centred 5-step mean of omega-hat: last exit from +-5 %%: %s" % ", ".join(
        "K %.1f: %s" % (k, [r["steps_to_5pct_smoothed"] for r in rows if r["K"] == k]) for k in (0.2, 0.5, 0.8)))
    # Why convergence takes the steps it takes: the slope g' = d(pi/T)/d(omega) of the
    # step-time map at the fixed point, from two fixed-omega walks (adaptation off).
    # Near it e_{n+1} = (1 - K (1 - g')) e_n (PAPER.md 1.7), so 5 % of the initial error
    # takes ln(0.05) / ln(1 - K (1 - g')) steps.
    wf = float(finals.mean())
    meas = []
    for w in (wf - 1.0, wf + 1.0):
        s = sim.Sim(**SOURCE, log=False, omega0=w, adapt=False)
        s.run(30.0)
        meas.append(np.pi / float(np.mean(s.summary()["step_times_s"][-40:])))
    gp = (meas[1] - meas[0]) / 2.0
    print("\nstep-time map at the fixed point: pi/T = %.2f at omega %.2f, %.2f at %.2f -> g' = %.2f"
          % (meas[0], wf - 1, meas[1], wf + 1, gp))
    pred = {}
    for K in (0.2, 0.5, 0.8):
        c = 1.0 - K * (1.0 - gp)
        pred[K] = float(np.log(0.05) / np.log(c)) if 0.0 < c < 1.0 else float("inf")
    print("predicted steps to 5 %% of the initial error: %s (measured last exits: %s)" % (
        ", ".join("K %.1f: %.1f" % (k, v) for k, v in pred.items()),
        ", ".join("K %.1f: %s" % (k, [r["steps_to_5pct"] for r in rows if r["K"] == k]) for k in pred)))

    # Robustness of the fixed point to the standing posture: +-0.02 rad on hip and knee.
    seeds = []
    for seed in range(1, 11):
        s = sim.Sim(**SOURCE, log=False, seed=seed)
        s.run(a.duration)
        m = s.summary()
        seeds.append({"seed": seed, "fell": m["fell"],
                      "omega_final": float(np.mean(m["omega_per_step"][-FINAL_STEPS:])),
                      "cot": m["cost_of_transport"], "speed_mps": m["speed_mps"]})
    ws = np.array([r["omega_final"] for r in seeds])
    print("standing posture perturbed (seeds 1-10, +-0.02 rad): %d fell; omega* %s rad/s (range %.2f-%.2f, "
          "spread %.0f %%)" % (sum(r["fell"] for r in seeds), np.round(ws, 2).tolist(), ws.min(), ws.max(),
                              100 * np.ptp(ws) / ws.mean()))
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps({"runs": rows, "targets": [{"target": n, "pass": bool(o), "detail": d}
                                                            for n, o, d in targets],
                                 "benchmark_realtime_wall_cpu": bench,
                                 "map_slope_g": gp, "map_points": meas, "predicted_steps_to_5pct": pred,
                                 "seed_runs": seeds,
                                 "spread_from_jitter_pct": noise,
                                 "params": {k: v for k, v in SOURCE.items() if k not in ("demo", "model")},
                                 "paper_values": a.paper, "duration_s": a.duration}, indent=1) + "\n")
    return 1 if a.strict and not all(o for _, o, _ in targets) else 0


if __name__ == "__main__":
    sys.exit(main())
