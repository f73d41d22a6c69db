#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Target sweeps: the walking targets (scripts/check_targets.py) of other parameter sets than
the defaults, and beside them what the targets do not show: the slope g' of the step-time map
at the fixed point and the convergence steps it predicts, how much of the 9-run spread the
step-to-step jitter explains, convergence of the centred 5-step mean of omega-hat, and 10
walks from a perturbed standing posture (seeds 1-10, +-0.02 rad).

Sets: defaults; reset_only (the paper's network: phase coupling 0, Kp knee 6); the principled
sets of the parameter search (experiments/param_search/principled_sets.json, reset only);
restoring (reset only, the walking pattern of the search whose step-time map restores fastest);
penalty and reset_only_penalty (the compliant ground). Writes OUT/<set>/targets.json (the
check_targets output), OUT/<set>/studies.json and OUT/results.txt.
Usage: experiments/target_sets.py [--out DIR] [set ...]  (~1 min on 2 cores)"""
from __future__ import annotations

import importlib.util
import json
import subprocess
import sys

import numpy as np

import common
from cpg import walks

RESET_ONLY = common.reset_only()
PRINCIPLED = common.ROOT / "experiments" / "param_search" / "principled_sets.json"


def _flags() -> dict:
    """Sim keyword -> scripts/check_targets.py option, from its own table."""
    spec = importlib.util.spec_from_file_location("check_targets",
                                                  common.ROOT / "scripts" / "check_targets.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return {key: flag for flag, key, _, _ in mod.PARAMETERS}


FLAGS = _flags()
# Expected range of 9 independent normal samples in units of their standard deviation: a
# spread of the 9 final omegas near RANGE9 * se is what the jitter alone would give.
RANGE9 = 2.970
SMOOTH_STEPS = 5
SEEDS = range(1, 11)


def sets() -> dict:
    out = {"defaults": {}, "reset_only": dict(RESET_ONLY)}
    for name, p in json.loads(PRINCIPLED.read_text()).items():
        out[name] = dict(RESET_ONLY, **{k: p[k] for k in ("r0", "y_m_knee", "y_m_hip", "kd")})
    # the walking pattern of the energy grids that restores fastest (1 - g' 0.36, param_search)
    out["restoring"] = dict(RESET_ONLY, r0=0.6, y_m_knee=0.4, y_m_hip=0.14)
    out["penalty"] = {"contact": "penalty"}
    out["reset_only_penalty"] = dict(RESET_ONLY, contact="penalty")
    return out


def batch_se(omegas: np.ndarray, batches: int = 10) -> float:
    """Standard error of the final omega by batch means over its window (the second half of
    the steps, cut to a multiple of `batches` from its start), so that step-to-step
    correlation does not make it look smaller [rad/s]."""
    tail = omegas[len(omegas) // 2:]
    tail = tail[len(tail) % batches:]
    b = tail.reshape(batches, -1).mean(axis=1)
    return float(np.std(b, ddof=1) / np.sqrt(batches))


def smoothed_convergence(omegas: np.ndarray) -> int:
    """Convergence steps of the centred SMOOTH_STEPS-step mean of omega-hat (jitter averaged
    out; each mean counted at its centre step), against the final omega of the raw walk."""
    sm = np.convolve(omegas, np.ones(SMOOTH_STEPS) / SMOOTH_STEPS, mode="valid")
    return walks.convergence_steps(sm, walks.final_omega(omegas)) + (SMOOTH_STEPS - 1) // 2


def gait(rows: list) -> str:
    """The 9 runs' ranges of the measures beside the targets (check_targets' targets.json)."""
    def rng(key, fmt):
        v = [r[key] for r in rows if r[key] is not None]
        return (fmt + ".." + fmt) % (min(v), max(v)) if v else "-"
    return ("gait: final omega vs 7.87 %s %%, speed %s m/s, step %s m in %s s, cost of transport %s, "
            "jitter %s %%" % (rng("omega_vs_pendulum_pct", "%+.1f"), rng("speed_m_s", "%.2f"),
                              rng("step_length_m", "%.3f"), rng("step_time_s", "%.3f"),
                              rng("cost_of_transport", "%.2f"), rng("jitter_pct", "%.2f")))


def studies(opts: dict, processes) -> dict:
    runs = walks.grid(opts, 60.0, processes)
    om = [np.asarray(r.summary["omega_per_step_rad_s"], dtype=float) for r in runs]
    finals = np.array([walks.final_omega(o) for o in om])
    se_pct = np.array([100.0 * batch_se(o) / f for o, f in zip(om, finals)])
    g, points = walks.map_slope(opts, float(finals.mean()), processes)
    seeds = walks.run([dict(opts, seed=s) for s in SEEDS], 60.0, processes)
    ws = np.array([walks.final_omega(m["omega_per_step_rad_s"]) for m in seeds])
    return {"map_slope_g": g, "map_points_rad_s": points,
            "predicted_convergence_steps": {str(k): walks.predicted_convergence_steps(g, k) for k in walks.K_GAINS},
            "convergence_steps": {str(k): [walks.convergence_steps(o) for o, r in zip(om, runs) if r.K == k]
                                  for k in walks.K_GAINS},
            "smoothed_convergence_steps": {str(k): [smoothed_convergence(o) for o, r in zip(om, runs) if r.K == k]
                                           for k in walks.K_GAINS},
            "final_omega_se_pct": se_pct.tolist(),
            "spread_pct": float(100.0 * np.ptp(finals) / finals.mean()),
            "spread_from_jitter_pct": RANGE9 * float(np.sqrt(np.mean(se_pct ** 2))),
            "seeds": [{"seed": s, "fell": m["fell"], "omega_final_rad_s": w, "speed_m_s": m["speed_m_s"],
                       "cost_of_transport": m["cost_of_transport"]} for s, m, w in zip(SEEDS, seeds, ws)],
            "seed_falls": int(sum(m["fell"] for m in seeds)),
            "seed_omega_range_rad_s": [float(ws.min()), float(ws.max())],
            "seed_omega_spread_pct": float(100.0 * np.ptp(ws) / ws.mean())}


def main() -> None:
    ap = common.parser("target_sets", __doc__)
    ap.add_argument("names", nargs="*", help="sets to run (default: all)")
    a = common.parse(ap)
    todo = {n: p for n, p in sets().items() if not a.names or n in a.names}
    with common.results(a.out / "results.txt"):
        for name, params in todo.items():
            args = [x for k, v in params.items() for x in (FLAGS[k], str(v))]
            print("== %s: scripts/check_targets.py %s" % (name, " ".join(args)), flush=True)
            out = a.out / name
            proc = subprocess.run([sys.executable, str(common.ROOT / "scripts" / "check_targets.py"),
                                   "--out", str(out)] + (["--model", str(a.model)] if a.model else []) + args
                                  + (["--processes", str(a.processes)] if a.processes else []),
                                  check=True, capture_output=True, text=True)
            print("\n".join(line for line in proc.stdout.splitlines() if line[:4] in ("PASS", "FAIL")))
            print(gait(json.loads((out / "targets.json").read_text())["runs"]))
            st = studies(walks.options(a.model, **params), a.processes)
            (out / "studies.json").write_text(json.dumps(st, indent=1) + "\n")
            print("beside: g' %.2f (pi/T %.2f / %.2f at omega* -+ 1 rad/s); predicted steps %s; measured %s"
                  % (st["map_slope_g"], *st["map_points_rad_s"],
                     ", ".join("K %s: %.1f" % kv for kv in st["predicted_convergence_steps"].items()),
                     ", ".join("K %s: %s" % kv for kv in st["convergence_steps"].items())))
            print("beside: spread %.2f %%, from the jitter alone %.2f %% (se %.2f-%.2f %%); centred %d-step mean "
                  "converges in %s" % (st["spread_pct"], st["spread_from_jitter_pct"], min(st["final_omega_se_pct"]),
                                       max(st["final_omega_se_pct"]), SMOOTH_STEPS,
                                       ", ".join("K %s: %s" % kv for kv in st["smoothed_convergence_steps"].items())))
            print("beside: posture seeds 1-10 (+-0.02 rad): %d fell, final omega %.2f-%.2f rad/s (spread %.0f %%)\n"
                  % (st["seed_falls"], *st["seed_omega_range_rad_s"], st["seed_omega_spread_pct"]), flush=True)


if __name__ == "__main__":
    main()
