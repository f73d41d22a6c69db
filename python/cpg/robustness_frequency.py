# SPDX-License-Identifier: Apache-2.0
"""The frequency targets of the robustness benchmark (issue 12): does the adapted walking
frequency come from the robot, not from calibration or the demonstration? One command
prints every target row with PASS/FAIL and exits 1 on any miss (a benchmark, not a test):

    python -m cpg.robustness_frequency [--network default|reset-only|paper] [--set KEY=VALUE] [--out DIR]
    python -m cpg.robustness_frequency --compare DIR...   # markdown table, no walk

Every walk starts from standing at the exact posture (seed 0) with the network's options
(``cpg.robustness.NETWORKS``) and lasts ``DURATION_S`` (60 s) unless stated; final omega and
convergence steps are ``cpg.walks``' definitions, survival ``cpg.robustness``' (not fallen,
still walking at half the nominal speed). Rows, one set of options for all:

1. calibration: encoder offsets of +-10 mrad on the hips, the knees, all four joints: final
   omega within 5 % of the nominal walk's;
2. the robot: leg length x 0.8 / 1.0 / 1.25 within 10 % of that robot's pendulum estimate
   (7.874 / sqrt(scale)), torso mass x 0.5 / x 1.5 within 10 % of 7.874 (legs unchanged);
3. demonstrations, each learned by ``cpg fit`` at its defaults (``cpg.select.fit_files``):
   the bundled cycle, both whole cycles of the bundled trial, the cycle time-scaled to
   0.9-1.3 s, its amplitude about the mean x 0.8 / x 1.2, its hip +-25 deg: 60 s without a
   fall, step-length sd <= 5 mm and left and right mean step times within 3 % (over the
   second half of the walk), final omega within 10 % of the pendulum estimate;
4. the grid targets of scripts/check_targets.py (9 walks omega0 x K: no fall, one fixed
   point within 1 %, within 10 % of 7.874, <= 15 steps to 5 % at K 0.5), true posture
   +-50 mrad over 50 seeds (no fall, spread <= 1 %), a 600 s walk (no fall, final omega
   within 1 % of the 60 s walk's);
5. free torso (``torso='free'``): the 9 grid walks last 60 s; beside it, not a target, the
   smallest change that walks (experiments/free_torso.py): a boom that holds the pitch
   through a spring of ``BOOM_SPRING`` (N m/rad, N m s/rad) instead of rigidly;
6. disturbances: pushes of +-3 N s at 8 phases of the left leg's CPG (after PUSH_TIME_S),
   slopes of +-3 deg and a 1 cm step down (from ``cpg.robustness.TERRAIN_AT_M``) survived;
   the largest survived of each ladder is reported beside it.

Writes OUT/results.json (default: none) with every row and the walks' measures.
"""
from __future__ import annotations

import argparse
import contextlib
import io
import json
import math
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

from cpg import robustness, sim, walks
from cpg.data import CYCLE_FILE, TRIAL_FILE, bundled_path

__all__ = ["DURATION_S", "plan", "run", "main"]

DURATION_S = 60.0
LONG_S = 600.0
OFFSET_RAD = 0.01
OFFSET_TOL = 0.05            #: calibration: relative to the nominal final omega [-]
ROBOT_TOL = 0.10             #: leg scale, torso mass, demonstrations: to the pendulum [-]
LEG_SCALES = (0.8, 1.0, 1.25)
TORSO_SCALES = (0.5, 1.5)    #: x Table I's 1.0 kg
SCALED_PERIODS_S = (0.9, 1.0, 1.1, 1.2, 1.3)
AMPLITUDES = (0.8, 1.2)
HIP_OFFSETS_DEG = (-25.0, 25.0)
STEP_SD_MAX_M = 0.005
LIMP_MAX = 0.03              #: |T_left / T_right - 1| [-]
GRID_SPREAD_MAX = 0.01
GRID_TOL = 0.10
GRID_STEPS_MAX = 15
POSTURE_SEEDS = 50
POSTURE_NOISE_RAD = 0.05
LONG_TOL = 0.01
PUSH_NS = 3.0
PUSH_LADDER_NS = (0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0)
PUSH_TIME_S = robustness.PUSH_TIME_S
PUSH_PHASES = 8
SLOPE_DEG = 3.0
SLOPE_LADDER_DEG = (1.0, 2.0, 3.0, 4.0, 6.0, 8.0, 10.0)
STEP_DOWN_M = -0.01
STEP_LADDER_M = (-0.005, -0.01, -0.02, -0.03, -0.05)
BOOM_SPRING = (30.0, 0.1)    #: free torso's smallest change: boom pitch spring [N m/rad, N m s/rad]


def _cycle_csv(path: Path, period_s: float, hip_gain: float, knee_gain: float,
               hip_offset_deg: float) -> Path:
    """A variant of the bundled cycle: time scaled to period_s, each joint's deviation from
    its mean times its gain, the hip shifted by hip_offset_deg; in the bundled format."""
    lines = bundled_path(CYCLE_FILE).read_text().splitlines()
    body = [ln for ln in lines if ln.strip() and not ln.lstrip().startswith("#")]
    data = np.array([[float(c) for c in ln.split(",")] for ln in body[1:]])
    t, pct, hip, knee = data.T
    scale = period_s / t[-1]
    hip = hip.mean() + hip_gain * (hip - hip.mean()) + hip_offset_deg
    knee = knee.mean() + knee_gain * (knee - knee.mean())
    out = ["# variant of %s for cpg.robustness_frequency: time x %.6f, hip amplitude x %g, "
           "knee amplitude x %g, hip %+g deg" % (CYCLE_FILE, scale, hip_gain, knee_gain, hip_offset_deg),
           "# Period of this file = %.6f s." % (t[-1] * scale), "time_s,percent_cycle,hip_deg,knee_deg"]
    out += ["%.6f,%.4f,%.5f,%.5f" % row for row in zip(t * scale, pct, hip, knee)]
    path.write_text("\n".join(out) + "\n")
    return path


def demonstrations(tmp: Path) -> List[Tuple[str, Path, Optional[int]]]:
    """(name, CSV, cycle index or None) of every demonstration row."""
    cyc = bundled_path(CYCLE_FILE)
    body = [ln for ln in cyc.read_text().splitlines() if ln.strip() and not ln.startswith("#")]
    period = float(body[-1].split(",")[0])  # the last row is the next heel strike
    out: List[Tuple[str, Path, Optional[int]]] = [("bundled cycle", cyc, None)]
    for i in (0, 1):
        out.append(("trial cycle %d" % i, bundled_path(TRIAL_FILE), i))
    for p in SCALED_PERIODS_S:
        out.append(("time-scaled to %.1f s" % p, _cycle_csv(tmp / ("t%.1f.csv" % p), p, 1, 1, 0), None))
    for a in AMPLITUDES:
        out.append(("amplitude x %g" % a, _cycle_csv(tmp / ("a%g.csv" % a), period, a, a, 0), None))
    for o in HIP_OFFSETS_DEG:
        out.append(("hip %+g deg" % o, _cycle_csv(tmp / ("h%g.csv" % o), period, 1, 1, o), None))
    return out


def learn(csv: Path, cycle: Optional[int], out: Path) -> Path:
    """`cpg fit` at its defaults (cpg.select.fit_files) of one demonstration -> a model file."""
    from cpg.model import from_fit
    from cpg.select import fit_files
    with contextlib.redirect_stdout(io.StringIO()):
        res = fit_files([csv], cycle=cycle)
    from_fit(res).save(out)
    return out


def _regularity(s: Dict[str, Any]) -> Tuple[float, float]:
    """(step-length sd [m], |T_left / T_right - 1| [-]) over the second half of the steps."""
    lengths = np.asarray(s["step_lengths_m"], dtype=float)
    times = np.asarray(s["step_times_s"], dtype=float)
    n = len(times)
    if n < 8:
        return float("nan"), float("nan")
    h = n // 2
    lsd = float(np.std(lengths[len(lengths) // 2:]))
    idx = np.arange(h, n)
    a, b = times[idx[idx % 2 == 0]], times[idx[idx % 2 == 1]]
    return lsd, float(abs(a.mean() / b.mean() - 1.0))


def plan(base: Dict[str, Any], models: Sequence[Tuple[str, Path]]) -> List[Dict[str, Any]]:
    """Every walk: {"key": (group, condition), "opts": sim keywords, "duration": s}."""
    jobs: List[Dict[str, Any]] = []

    def add(key: Tuple[Any, ...], duration: float = DURATION_S, **kw: Any) -> None:
        jobs.append({"key": key, "opts": dict(base, **kw), "duration": duration})

    add(("nominal",))
    for sign in (1.0, -1.0):
        e = sign * OFFSET_RAD
        add(("offset", "hips", e), encoder_offset=(e, 0.0))
        add(("offset", "knees", e), encoder_offset=(0.0, e))
        add(("offset", "all four", e), encoder_offset=(e, e))
    for s in LEG_SCALES:
        add(("leg", s), leg_scale=s)
    for m in TORSO_SCALES:
        add(("torso", m), torso_mass=m * 1.0)
    for name, path in models:
        add(("demo", name), model=str(path))
    for w0, k in walks.GRID:
        add(("grid", w0, k), omega0=w0, K=k)
        add(("free", w0, k), omega0=w0, K=k, torso="free")
        add(("boom", w0, k), omega0=w0, K=k, torso="free", boom_stiffness=BOOM_SPRING[0],
            boom_damping=BOOM_SPRING[1])
    for seed in range(1, POSTURE_SEEDS + 1):
        add(("posture", seed), seed=seed, init_noise=POSTURE_NOISE_RAD)
    add(("long",), LONG_S)
    for k in range(PUSH_PHASES):
        phase = 2.0 * math.pi * k / PUSH_PHASES
        for j in PUSH_LADDER_NS:
            for sign in (1.0, -1.0):
                add(("push", phase, sign * j), push_impulse=sign * j, push_time=PUSH_TIME_S,
                    push_phase=phase)
    for d in SLOPE_LADDER_DEG:
        for sign in (1.0, -1.0):
            add(("slope", sign * d), slope=sign * d, terrain_at=robustness.TERRAIN_AT_M)
    for h in STEP_LADDER_M:
        add(("step", h), step_height=h, terrain_at=robustness.TERRAIN_AT_M)
    return jobs


def _measure(s: Dict[str, Any]) -> Dict[str, Any]:
    m = walks.measures(s)
    m["omega_pendulum_rad_s"] = s["omega_pendulum_rad_s"]
    m["step_length_sd_m"], m["limp"] = _regularity(s)
    return m


def _pct(a: float, b: float) -> float:
    return 100.0 * (a / b - 1.0)


def rows(res: Dict[Tuple[Any, ...], Dict[str, Any]]) -> List[Dict[str, Any]]:
    """The target rows: target group, condition, measured text, pass."""
    out: List[Dict[str, Any]] = []

    def row(group: str, cond: str, ok: bool, detail: str, info: bool = False) -> None:
        """info: a measurement beside the targets (shown as INFO, not counted)."""
        out.append({"target": group, "condition": cond, "pass": bool(ok), "detail": detail,
                    "info": info})

    def walk_ok(m: Dict[str, Any]) -> bool:
        return not m["fell"] and bool(m.get("survived", True))

    def om(m: Dict[str, Any]) -> str:
        return "fell at %.1f s" % m["fall_time_s"] if m["fell"] else "%.2f rad/s" % m["omega_final_rad_s"]

    nom = res[("nominal",)]
    w_nom = nom["omega_final_rad_s"]
    row("nominal", "defaults, 60 s", not nom["fell"], "%s (%+.1f %% vs pendulum %.3f)" % (
        om(nom), _pct(w_nom, sim.PENDULUM_OMEGA), sim.PENDULUM_OMEGA) if not nom["fell"] else om(nom))
    for key in sorted(k for k in res if k[0] == "offset"):
        m = res[key]
        d = _pct(m["omega_final_rad_s"], w_nom) if not m["fell"] else float("nan")
        row("1 calibration", "%s %+.0f mrad" % (key[1], 1000 * key[2]),
            walk_ok(m) and not nom["fell"] and abs(d) <= 100 * OFFSET_TOL, "%s, %+.1f %% vs nominal (<= %g %%)"
            % (om(m), d, 100 * OFFSET_TOL))
    for group, label, keys in (("2 robot", "leg x %g", [k for k in res if k[0] == "leg"]),
                               ("2 robot", "torso mass x %g", [k for k in res if k[0] == "torso"])):
        for key in sorted(keys):
            m = res[key]
            p = m["omega_pendulum_rad_s"]
            d = _pct(m["omega_final_rad_s"], p) if not m["fell"] else float("nan")
            row(group, label % key[1], walk_ok(m) and abs(d) <= 100 * ROBOT_TOL,
                "%s vs pendulum %.2f: %+.1f %% (<= %g %%)" % (om(m), p, d, 100 * ROBOT_TOL))
    for key in [k for k in res if k[0] == "demo"]:
        m = res[key]
        if m.get("error"):
            row("3 demonstration", key[1], False, "fit failed: %s" % m["error"])
            continue
        d = _pct(m["omega_final_rad_s"], sim.PENDULUM_OMEGA) if not m["fell"] else float("nan")
        ok = (not m["fell"] and abs(d) <= 100 * ROBOT_TOL and m["step_length_sd_m"] <= STEP_SD_MAX_M
              and m["limp"] <= LIMP_MAX)
        row("3 demonstration", key[1], ok, "%s (%+.1f %%), step sd %.1f mm, L/R %.1f %%" % (
            om(m), d, 1000 * m["step_length_sd_m"], 100 * m["limp"]))
    for group, prefix in (("4 grid", "grid"), ("5 free torso", "free")):
        ms = [res[k] for k in sorted(k for k in res if k[0] == prefix)]
        fell = sum(m["fell"] for m in ms)
        if prefix == "free":
            t = [m["fall_time_s"] for m in ms if m["fell"]]
            row(group, "9 walks last 60 s", fell == 0, "%d/9 fell%s" % (
                fell, " (at %.1f-%.1f s)" % (min(t), max(t)) if t else ""))
            bs = [res[k] for k in sorted(k for k in res if k[0] == "boom")]
            f = [m["omega_final_rad_s"] for m in bs if not m["fell"]]
            row(group, "smallest change: boom spring %g N m/rad, %g N m s/rad" % BOOM_SPRING,
                all(not m["fell"] for m in bs), "%d/9 fell%s" % (
                    sum(m["fell"] for m in bs),
                    ", final omega %.2f-%.2f rad/s" % (min(f), max(f)) if f else ""), info=True)
            continue
        row(group, "9 walks, no fall", fell == 0, "%d/9 fell" % fell)
        f = np.array([m["omega_final_rad_s"] for m in ms if not m["fell"]])
        spread = float(np.ptp(f) / f.mean()) if f.size else float("nan")
        row(group, "one fixed point within 1 %", f.size == 9 and spread <= GRID_SPREAD_MAX,
            "spread %.2f %% (%.3f-%.3f rad/s)" % (100 * spread, f.min(), f.max()) if f.size else "-")
        d = [abs(_pct(w, sim.PENDULUM_OMEGA)) for w in f]
        row(group, "within 10 % of 7.874", f.size == 9 and max(d) <= 100 * GRID_TOL,
            "worst %.1f %% (mean %.3f rad/s)" % (max(d), f.mean()) if d else "-")
        k05 = [res[k]["convergence_steps"] for k in sorted(k for k in res if k[0] == "grid" and k[2] == 0.5)]
        row(group, "<= 15 steps to 5 % at K 0.5", all(n is not None and n <= GRID_STEPS_MAX for n in k05),
            "steps %s" % k05)
    ps = [res[k] for k in res if k[0] == "posture"]
    f = np.array([m["omega_final_rad_s"] for m in ps if not m["fell"]])
    fell = sum(m["fell"] for m in ps)
    spread = float(np.ptp(f) / f.mean()) if f.size else float("nan")
    row("4 posture", "+-50 mrad, 50 seeds", fell == 0 and spread <= GRID_SPREAD_MAX,
        "%d fell, spread %.2f %%" % (fell, 100 * spread))
    lm = res[("long",)]
    d = _pct(lm["omega_final_rad_s"], w_nom) if not lm["fell"] else float("nan")
    row("4 600 s walk", "stays put", not lm["fell"] and not nom["fell"] and abs(d) <= 100 * LONG_TOL,
        "%s, %+.2f %% vs the 60 s walk" % (om(lm), d))
    for k in range(PUSH_PHASES):
        phase = 2.0 * math.pi * k / PUSH_PHASES
        for sign, name in ((1.0, "forward"), (-1.0, "backward")):
            largest = 0.0
            for j in PUSH_LADDER_NS:
                if not walk_ok(res[("push", phase, sign * j)]):
                    break
                largest = j
            m = res[("push", phase, sign * PUSH_NS)]
            row("6 push", "%s 3 N s at phase %.2f" % (name, phase), walk_ok(m),
                "%s; largest survived %.1f N s" % ("survived" if walk_ok(m) else "fell" if m["fell"]
                                                   else "stopped walking", largest))
    for sign, name in ((1.0, "uphill"), (-1.0, "downhill")):
        largest = 0.0
        for d_ in SLOPE_LADDER_DEG:
            if not walk_ok(res[("slope", sign * d_)]):
                break
            largest = d_
        m = res[("slope", sign * SLOPE_DEG)]
        row("6 slope", "%s 3 deg" % name, walk_ok(m), "%s; largest survived %g deg"
            % (om(m) if walk_ok(m) else "not survived (%s)" % om(m), largest))
    largest = 0.0
    for h in STEP_LADDER_M:
        if not walk_ok(res[("step", h)]):
            break
        largest = h
    m = res[("step", STEP_DOWN_M)]
    row("6 step", "1 cm down", walk_ok(m), "%s; largest survived %.0f mm down"
        % (om(m) if walk_ok(m) else "not survived (%s)" % om(m), -1000 * largest))
    return out


def run(network: str, processes: Optional[int] = None, model: Optional[Path] = None,
        log: Callable[[str], None] = lambda s: None,
        overrides: Optional[Dict[str, Any]] = None) -> Dict[str, Any]:
    """Learn the demonstrations, walk the plan for the network (sim keywords `overrides` on
    top of its options, for an ablation); the rows and the walks."""
    if network not in robustness.NETWORKS:
        raise ValueError("network must be one of %s, got %r" % (sorted(robustness.NETWORKS), network))
    base = walks.options(model, **dict(robustness.NETWORKS[network], **(overrides or {})))
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="cpg_freq_") as tmpd:
        tmp = Path(tmpd)
        models: List[Tuple[str, Path]] = []
        errors: Dict[str, str] = {}
        for i, (name, csv, cycle) in enumerate(demonstrations(tmp)):
            try:
                models.append((name, learn(csv, cycle, tmp / ("m%d.cpgmodel" % i))))
            except (ValueError, RuntimeError) as exc:
                errors[name] = str(exc)
        log("learned %d demonstrations (%.1f s)" % (len(models), time.perf_counter() - t0))
        jobs = plan(base, models)
        by_dur: Dict[float, List[int]] = {}
        for i, j in enumerate(jobs):
            by_dur.setdefault(j["duration"], []).append(i)
        summaries: List[Any] = [None] * len(jobs)
        for dur, idx in by_dur.items():
            for i, s in zip(idx, walks.run([jobs[i]["opts"] for i in idx], dur, processes)):
                summaries[i] = s
    res: Dict[Tuple[Any, ...], Dict[str, Any]] = {}
    for j, s in zip(jobs, summaries):
        res[j["key"]] = _measure(s)
    nom = res[("nominal",)]
    v = robustness.WALKING_FRACTION * (nom["speed_m_s"] or 0.0)
    for m in res.values():  # robustness.mark_survival's rule
        m["survived"] = (not m["fell"]) and m["speed_m_s"] is not None and (nom["fell"] or m["speed_m_s"] >= v)
    for name, e in errors.items():
        res[("demo", name)] = {"error": e}
    table = rows(res)
    return {"network": network, "options": {k: v for k, v in base.items() if k != "model"},
            "walks": len(jobs), "wall_s": time.perf_counter() - t0, "rows": table,
            "walks_measured": [{"key": list(k), **m} for k, m in res.items()]}


def _label(r: Dict[str, Any], fail: str = "FAIL") -> str:
    return "INFO" if r.get("info") else ("PASS" if r["pass"] else fail)


def _targets(rows_: Sequence[Dict[str, Any]]) -> List[Dict[str, Any]]:
    """The rows that are targets (not INFO)."""
    return [r for r in rows_ if not r.get("info")]


def format_rows(out: Dict[str, Any]) -> str:
    lines = ["frequency targets (issue 12), network %s (%s), %d walks, %.0f s wall" % (
        out["network"], json.dumps(out["options"]), out["walks"], out["wall_s"])]
    for r in out["rows"]:
        lines.append("%-4s %-16s %-30s %s" % (_label(r), r["target"], r["condition"], r["detail"]))
    t = _targets(out["rows"])
    lines.append("%d of %d rows pass" % (sum(r["pass"] for r in t), len(t)))
    return "\n".join(lines)


def compare(outs: Sequence[Dict[str, Any]], names: Sequence[str]) -> str:
    """A markdown table of several results (one column each, rows matched by target and
    condition)."""
    head = "| target | condition | " + " | ".join(names) + " |"
    lines = [head, "|---|---|" + "---|" * len(names)]
    keyed = [{(r["target"], r["condition"]): r for r in o["rows"]} for o in outs]
    for r in outs[0]["rows"]:
        k = (r["target"], r["condition"])
        cells = ["%s %s" % (_label(c[k], "**FAIL**"), c[k]["detail"]) if k in c else "-"
                 for c in keyed]
        lines.append("| %s | %s | %s |" % (k[0], k[1], " | ".join(cells)))
    lines.append("| | rows passed | " + " | ".join(
        "%d / %d" % (sum(r["pass"] for r in _targets(o["rows"])), len(_targets(o["rows"])))
        for o in outs) + " |")
    return "\n".join(lines)


def main(argv: Optional[Sequence[str]] = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cpg.robustness_frequency",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("--compare", type=Path, nargs="+", metavar="DIR",
                    help="print the markdown table of these results directories (no walk)")
    ap.add_argument("--network", choices=sorted(robustness.NETWORKS), default="default")
    ap.add_argument("--processes", type=int, default=None, help="worker processes (default: every core)")
    ap.add_argument("--model", type=Path, default=None, help=".cpgmodel (default: the sim's)")
    ap.add_argument("--out", type=Path, default=None, help="directory of results.json (default: none)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a sim option over the network's (cpg.sim.Sim keyword; numbers as float), "
                         "repeatable: an ablation, e.g. --set hip_range=0")
    a = ap.parse_args(argv)
    if a.compare:
        try:
            outs = [json.loads((d / "results.json").read_text()) for d in a.compare]
        except (OSError, ValueError) as exc:
            print("cpg.robustness_frequency: %s" % exc, file=sys.stderr)
            return 2
        print(compare(outs, ["%s (%s)" % (o["network"], d.name) for o, d in zip(outs, a.compare)]))
        return 0
    if a.processes is not None and a.processes < 1:
        ap.error("--processes must be >= 1")
    overrides: Dict[str, Any] = {}
    for kv in a.set:
        key, eq, value = kv.partition("=")
        if not eq or not key:
            ap.error("--set wants KEY=VALUE, got %r" % kv)
        try:
            overrides[key] = float(value)
        except ValueError:
            overrides[key] = value
    try:
        out = run(a.network, a.processes, a.model, log=lambda s: print(s, file=sys.stderr),
                  overrides=overrides)
    except (ValueError, sim.SimError) as exc:
        print("cpg.robustness_frequency: %s" % exc, file=sys.stderr)
        return 2
    print(format_rows(out))
    if a.out is not None:
        a.out.mkdir(parents=True, exist_ok=True)
        (a.out / "results.json").write_text(json.dumps(out, indent=None, default=float) + "\n")
    return 0 if all(r["pass"] for r in _targets(out["rows"])) else 1


if __name__ == "__main__":
    sys.exit(main())
