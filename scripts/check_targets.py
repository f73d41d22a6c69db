#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The walking targets, measured: the 9 walks of cpg.walks.GRID from standing (omega0 x K),
60 s each, with the sim's defaults (or --paper, or explicit values), plus the sim speed.
Prints a table and PASS/FAIL per target; writes OUT/targets.json (--out, default
build/check_targets/ in the repository). Exit status 0 even if a target fails (it is a
measurement, not a test); --strict makes failures exit 1.

Targets: no fall in 60 s; the same final omega within 1 %; that omega within 15 %
of the pendulum estimate 7.87 rad/s (eq 21, docs/paper.md erratum 7); within 5 % of its final
value in <= 15 steps at K = 0.5; stance-foot sliding of a few mm per step at most (the shift
of the contact point after post-touchdown bounces is reported beside it); >= 250x real time
for the full closed loop. Final omega and convergence steps are cpg.walks' definitions.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from cpg import sim, walks

ROOT = Path(__file__).resolve().parents[1]


def _hip_offset(text: str):
    if text == "sym":
        return text
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("must be a number [rad] or 'sym', got %r" % text) from None


# command-line option, sim.Sim keyword, type, help; default: the sim's
PARAMETERS = (
    ("--r0", "r0", float, "pattern amplitude [-]"),
    ("--ym-hip", "y_m_hip", _hip_offset, "hip offset [rad] or 'sym'"),
    ("--ym-knee", "y_m_knee", float, "knee offset [rad]"),
    ("--kd", "kd", float, "PD damping [N m s/rad]"),
    ("--kp-knee", "kp_knee", float, "knee PD gain [N m/rad]"),
    ("--phase-coupling", "phase_coupling", float, "controller phase coupling k_c [1/s], 0 = off"),
    ("--contact", "contact", str, "foot-ground contact, rigid or penalty (sim_box2d/README.md)"),
    ("--substeps", "substeps", int, "Box2D steps per 1 ms tick"),
    ("--level-gain", "level_gain", float, "hip level calibration gain per heel strike, 0 = off"),
    ("--hip-range", "hip_range", float, "hip peak-to-peak of the pattern at r0 1 [rad], 0 = as learned"),
    ("--retract-angle", "retract_angle", float, "swing-leg retraction [rad], 0 = off"),
    ("--place-gain", "place_gain", float, "foot placement gain [rad s/m], 0 = off"),
)


def parse(argv: Optional[List[str]]) -> Tuple[argparse.Namespace, Dict[str, Any]]:
    """The arguments and the sim.Sim keywords of every walk; a value the sim refuses is a
    usage error (exit 2)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", type=Path, help="learned .cpgmodel (default: the sim's default model source)")
    ap.add_argument("--duration", type=float, default=60.0, help="walk per run [s]")
    ap.add_argument("--paper", action="store_true", help="Table II values exactly instead of the defaults")
    for flag, _, kind, text in PARAMETERS:
        ap.add_argument(flag, type=kind, help=text + " (default: the sim's)")
    ap.add_argument("--processes", type=int, help="walks in parallel (default: every core)")
    ap.add_argument("--out", type=Path, default=ROOT / "build" / "check_targets",
                    help="directory of targets.json (default: build/check_targets in the repository)")
    ap.add_argument("--strict", action="store_true", help="exit 1 when a target fails")
    a = ap.parse_args(argv)
    if a.model is not None and not a.model.is_file():
        ap.error("--model %s: no such file" % a.model)
    if not 0.0 < a.duration <= 1e6:
        ap.error("--duration must be in (0, 1e6] s, got %r" % a.duration)
    try:
        opts = walks.options(a.model, paper=a.paper or None,
                             **{key: getattr(a, key_of(flag)) for flag, key, _, _ in PARAMETERS})
    except (ValueError, sim.SimError) as e:
        ap.error(str(e))
    return a, opts


def key_of(flag: str) -> str:
    return flag[2:].replace("-", "_")


def grid_rows(opts: Dict[str, Any], duration_s: float, processes: Optional[int]) -> List[Dict[str, Any]]:
    return [dict(omega0_rad_s=r.omega0_rad_s, K=r.K, **walks.measures(r.summary))
            for r in walks.grid(opts, duration_s, processes)]


def benchmark(opts: Dict[str, Any]) -> List[Tuple[float, float]]:
    """Real-time factors (wall, CPU) of three 60 s walks, log off, one at a time."""
    return [(s["realtime_factor"], s["realtime_factor_cpu"]) for s in walks.run([opts] * 3, 60.0, processes=1)]


def targets(rows: List[Dict[str, Any]], bench: List[Tuple[float, float]], duration_s: float) -> list:
    """(target, pass, detail) of each target."""
    finals = np.array([r["omega_final_rad_s"] for r in rows])
    spread = float(np.ptp(finals) / finals.mean())
    k05 = [r["convergence_steps"] for r in rows if r["K"] == 0.5]
    rt, rt_cpu = max(b[0] for b in bench), max(b[1] for b in bench)
    fell = sum(r["fell"] for r in rows)
    return [
        ("no fall in %g s (9 runs)" % duration_s, fell == 0, "%d/9 fell" % fell),
        ("same final omega within 1 %", spread < 0.01,
         "spread %.2f %% (%.3f..%.3f rad/s)" % (100 * spread, finals.min(), finals.max())),
        ("within 15 % of 7.87 rad/s", all(abs(r["omega_vs_pendulum_pct"]) < 15 for r in rows),
         "%+.1f %% (mean %.3f rad/s)" % (100 * (finals.mean() / sim.PENDULUM_OMEGA - 1), finals.mean())),
        ("within 5 % in <= 15 steps at K = 0.5", all(n is not None and n <= 15 for n in k05),
         "steps %s from omega0 %s" % (k05, list(walks.OMEGA0_RAD_S))),
        ("stance sliding <= 5 mm per step (last %d)" % walks.SLIP_STEPS,
         all(r["slip_max_mm"] <= 5.0 for r in rows),
         "max %.2f mm; touchdown point shift after bounces max %.1f mm"
         % (max(r["slip_max_mm"] for r in rows), max(r["touchdown_shift_max_mm"] for r in rows))),
        (">= 250x real time", rt >= 250, "%.0fx wall, %.0fx CPU time (60 s walk, log off, best of 3; "
         "the machine is shared)" % (rt, rt_cpu)),
    ]


def print_rows(rows: List[Dict[str, Any]]) -> None:
    print("omega* = final omega (mean omega-hat over the second half of the steps); jitter = its std; "
          "to5% = convergence steps (last step outside +-5 % of omega*)")
    print("%7s %4s %6s %8s %8s %7s %6s %7s %7s %8s %7s" % (
        "omega0", "K", "fell", "omega*", "vs7.87", "jitter", "to5%", "T_step", "v_m/s", "slip_mm", "CoT"))
    for r in rows:
        print("%7.2f %4.1f %6s %8.3f %+7.1f%% %6.1f%% %6s %7.3f %7.3f %8.2f %7.3f" % (
            r["omega0_rad_s"], r["K"], r["fell"], r["omega_final_rad_s"], r["omega_vs_pendulum_pct"],
            r["jitter_pct"], r["convergence_steps"], r["step_time_s"] or float("nan"), r["speed_m_s"],
            r["slip_max_mm"], r["cost_of_transport"] or float("nan")))


def main(argv: Optional[List[str]] = None) -> int:
    a, opts = parse(argv)
    rows = grid_rows(opts, a.duration, a.processes)
    bench = benchmark(opts)
    result = targets(rows, bench, a.duration)
    print_rows(rows)
    print()
    for name, ok, detail in result:
        print("%-4s %-40s %s" % ("PASS" if ok else "FAIL", name, detail))
    a.out.mkdir(parents=True, exist_ok=True)
    (a.out / "targets.json").write_text(json.dumps({
        "runs": rows, "targets": [{"target": n, "pass": bool(o), "detail": d} for n, o, d in result],
        "benchmark_realtime_wall_cpu": bench, "options": {k: v for k, v in opts.items() if k != "model"},
        "duration_s": a.duration}, indent=1) + "\n")
    return 1 if a.strict and not all(o for _, o, _ in result) else 0


if __name__ == "__main__":
    sys.exit(main())
