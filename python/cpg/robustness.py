# SPDX-License-Identifier: Apache-2.0
"""The robustness benchmark: what the walking controller survives and how far its adapted
frequency moves when the robot is not exactly the model. A benchmark, not a test.

    python -m cpg.robustness [--network default|reset-only|paper] [--quick] [--out DIR]
    python -m cpg.robustness --compare experiments/robustness/{default,reset-only,paper}

Monte Carlo over seeds for each random factor, every walk through ``cpg.walks.run`` (in
parallel over the cores; the one definition of final omega and convergence steps). Every
walk starts from standing at the sim's defaults for the network (omega0, K as ``sim_box2d``)
and walks ``DURATION_S`` (the quick mode: a few short walks, seconds, for CI). Prints a table
and writes ``OUT/results.json`` and figures ``OUT/*.png``:

- pushes: a horizontal impulse on the torso at ``PUSH_TIME_S`` (after convergence) at 8 phases
  of the left leg's CPG, forward and backward, on a ladder of impulses: the largest impulse
  that it and every smaller one were survived by every seed, and the steps until omega-hat is
  back within 5 % of its pre-push final omega (``walks.convergence_steps`` against that value);
- slopes (up and down, from ``TERRAIN_AT_M``) and a step (up and down, there);
- rough ground of +-h over 50 mm segments: survival over ``ROUGH_SEEDS`` seeds per h;
- sensor noise (angle, speed) and contact faults (missed, chatter, stuck): survival and the
  spread of the final omega over seeds;
- final omega vs encoder offset (hip and knee, both legs), vs leg length scale (with the
  pendulum estimate of the scaled legs), vs torso mass, and its histogram under true posture
  noise (``--seed``); survival and final omega vs mass scale, friction and foot radius.

The deterministic factors are walked from MC_SEEDS (pushes: PUSH_SEEDS) true standing postures
perturbed by +-MC_NOISE_RAD, so their survival is a rate over seeds too.

A walk *survives* when it does not fall and still walks at the end: its hip speed over the
last 10 s (summary ``speed_m_s``) is at least ``WALKING_FRACTION`` of the undisturbed walk's
of the same network (a robot that stands shuffling at the foot of a slope or a step has not
fallen, but it has not survived it either). The table gives both the falls and the
survival. Final omega is over the walks that did not fall; its range over the seeds is the
spread.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from pathlib import Path
from typing import Any, Dict, List, Mapping, Optional, Sequence

import numpy as np

from cpg import sim, walks

__all__ = ["NETWORKS", "plan", "run", "main"]

#: The networks benchmarked: sim keywords over the walking defaults.
NETWORKS: Dict[str, Dict[str, Any]] = {
    "default": {},
    "reset-only": {"phase_coupling": 0.0, "kp_knee": 6.0, "level_gain": 0.0, "hip_range": 0.0,
                   "retract_angle": 0.0, "r0": 0.7, "place_gain": 0.0},
    "paper": {"paper": True},
}
DURATION_S = 30.0         #: every walk [s]
PUSH_TIME_S = 12.0        #: earliest time of the push [s]; the phase push follows it
PUSH_PHASES = 8           #: phases 2 pi k / 8 of the left leg's CPG
PUSH_LADDER_NS = (0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0)  #: impulses [N s]
TERRAIN_AT_M = 0.3        #: where slopes, steps and rough ground begin [m]
SLOPES_DEG = tuple(range(-20, 21, 2))
STEPS_M = tuple(h / 1000.0 for h in (-100, -70, -50, -30, -20, -10, -5, 5, 10, 15, 20, 25, 30, 40, 50))
ROUGH_M = (0.005, 0.01, 0.02, 0.04)  #: the issue's 5, 10, 20 mm and 40 mm for the limit
ROUGH_SEEDS = 50
NOISE_SEEDS = 20
SENSORS: Sequence[Any] = (
    ("angle noise 1 mrad", {"angle_noise": 0.001}), ("angle noise 3 mrad", {"angle_noise": 0.003}),
    ("angle noise 10 mrad", {"angle_noise": 0.01}), ("angle noise 30 mrad", {"angle_noise": 0.03}),
    ("speed noise 0.1 rad/s", {"velocity_noise": 0.1}), ("speed noise 0.5 rad/s", {"velocity_noise": 0.5}),
    ("speed noise 2 rad/s", {"velocity_noise": 2.0}), ("speed noise 5 rad/s", {"velocity_noise": 5.0}),
    ("missed contacts 5 %", {"contact_miss": 0.05}), ("missed contacts 20 %", {"contact_miss": 0.2}),
    ("missed contacts 50 %", {"contact_miss": 0.5}),
    ("chatter 0.2 /s", {"contact_chatter": 0.2}), ("chatter 1 /s", {"contact_chatter": 1.0}),
    ("chatter 10 /s", {"contact_chatter": 10.0}),
    ("stuck 20 % x 20 ms", {"contact_stuck": 0.2, "contact_stuck_s": 0.02}),
    ("stuck 20 % x 100 ms", {"contact_stuck": 0.2, "contact_stuck_s": 0.1}),
)
OFFSETS_RAD = tuple(m / 1000.0 for m in range(-20, 21, 5))
LEG_SCALES = (0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.35, 1.5)
TORSO_KG = (0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.5, 3.0)
MASS_SCALES = (0.5, 0.75, 1.0, 1.25, 1.5, 2.0)
FRICTIONS = (0.2, 0.3, 0.5, 0.7, 1.0, 1.5)
FOOT_RADII_M = (0.005, 0.01, 0.02, 0.03, 0.05)
WALKING_FRACTION = 0.5    #: of the undisturbed walk's speed, to count as still walking
POSTURE_NOISE_RAD = 0.05
POSTURE_SEEDS = 100
#: The deterministic factors (push, slope, step, offsets, robot) are walked from MC_SEEDS true
#: postures perturbed by +-MC_NOISE_RAD (seeds 1..; the posture alone moves the fixed point by
#: < 0.5 %), so each condition's survival is a rate over seeds; pushes from PUSH_SEEDS.
MC_SEEDS = 5
PUSH_SEEDS = 3
MC_NOISE_RAD = 0.02


def plan(quick: bool) -> List[Dict[str, Any]]:
    """The walks of the benchmark: each a dict with its factor, its condition (what the table
    and figures group by) and its sim keywords (without the network's)."""
    jobs: List[Dict[str, Any]] = []

    def add(factor: str, cond: Any, **kw: Any) -> None:
        jobs.append({"factor": factor, "cond": cond, "opts": kw})

    def add_seeds(factor: str, cond: Any, seeds: int = MC_SEEDS, **kw: Any) -> None:
        for seed in range(1, seeds + 1):
            add(factor, cond, seed=seed, init_noise=MC_NOISE_RAD, **kw)

    add("nominal", "none")
    if quick:  # one of each kind, to keep the path working in CI
        add("push", [0.0, 0.3], push_impulse=0.3, push_time=2.0, push_phase=0.0)
        add("slope", 4, slope=4.0, terrain_at=TERRAIN_AT_M)
        add("step", 0.01, step_height=0.01, terrain_at=TERRAIN_AT_M)
        add("rough", 0.005, rough_height=0.005, terrain_at=TERRAIN_AT_M, terrain_seed=1)
        add("sensor", SENSORS[0][0], sensor_seed=1, **SENSORS[0][1])
        add("encoder_hip", 0.01, encoder_offset=(0.01, 0.0))
        add("leg_scale", 1.2, leg_scale=1.2)
        add("torso_mass", 2.0, torso_mass=2.0)
        add("posture", 1, seed=1, init_noise=POSTURE_NOISE_RAD)
        return jobs
    for k in range(PUSH_PHASES):
        phase = 2.0 * math.pi * k / PUSH_PHASES
        for sign in (1.0, -1.0):
            for j in PUSH_LADDER_NS:
                add_seeds("push", [phase, sign * j], PUSH_SEEDS, push_impulse=sign * j,
                          push_time=PUSH_TIME_S, push_phase=phase)
    for s in SLOPES_DEG:
        add_seeds("slope", s, slope=float(s), terrain_at=TERRAIN_AT_M)
    for h in STEPS_M:
        add_seeds("step", h, step_height=h, terrain_at=TERRAIN_AT_M)
    for h in ROUGH_M:
        for seed in range(1, ROUGH_SEEDS + 1):
            add("rough", h, rough_height=h, terrain_at=TERRAIN_AT_M, terrain_seed=seed)
    for name, kw in SENSORS:
        for seed in range(1, NOISE_SEEDS + 1):
            add("sensor", name, sensor_seed=seed, **kw)
    for e in OFFSETS_RAD:
        add_seeds("encoder_hip", e, encoder_offset=(e, 0.0))
        add_seeds("encoder_knee", e, encoder_offset=(0.0, e))
    for s in LEG_SCALES:
        add_seeds("leg_scale", s, leg_scale=s)
    for m in TORSO_KG:
        add_seeds("torso_mass", m, torso_mass=m)
    for k in MASS_SCALES:
        add_seeds("mass_scale", k, mass_scale=k)
    for mu in FRICTIONS:
        add_seeds("friction", mu, friction=mu)
    for r in FOOT_RADII_M:
        add_seeds("foot_radius", r, foot_radius=r)
    for seed in range(1, POSTURE_SEEDS + 1):
        add("posture", seed, seed=seed, init_noise=POSTURE_NOISE_RAD)
    return jobs


def _result(job: Mapping[str, Any], s: Mapping[str, Any]) -> Dict[str, Any]:
    """What the benchmark keeps of one walk's summary."""
    om = s["omega_per_step_rad_s"]
    r = {"factor": job["factor"], "cond": job["cond"], "fell": bool(s["fell"]),
         "fall_time_s": s["fall_time_s"], "steps": s["steps"],
         "omega_final_rad_s": walks.final_omega(om) if not s["fell"] else None,
         "omega_pendulum_rad_s": s["omega_pendulum_rad_s"], "speed_m_s": s["speed_m_s"],
         "distance_m": s["distance_m"]}
    if s.get("push"):
        p = s["push"]
        r["push_t_s"] = p["t_s"]
        r["recovery_steps"] = _recovery_steps(s) if p["applied"] and not s["fell"] else None
    return r


def _recovery_steps(s: Mapping[str, Any]) -> Optional[int]:
    """Heel strikes after the push until omega-hat stays within walks.TOLERANCE of the final
    omega before the push (walks.final_omega of the strikes before it); None if the last
    strike of the walk is still outside (not recovered within the walk)."""
    t = np.asarray(s["heel_strike_times_s"])
    om = np.asarray(s["omega_per_step_rad_s"])
    before = om[t < s["push"]["t_s"]]
    after = om[t >= s["push"]["t_s"]]
    if before.size < 4 or after.size == 0:
        return None
    n = walks.convergence_steps(after, walks.final_omega(before))
    return None if n == after.size else n  # still outside at the end: not recovered


def run(network: str, quick: bool = False, processes: Optional[int] = None,
        model: Optional[os.PathLike] = None) -> Dict[str, Any]:
    """Every walk of plan(quick) for the network; the results by walk, and the table."""
    if network not in NETWORKS:
        raise ValueError("network must be one of %s, got %r" % (sorted(NETWORKS), network))
    base = walks.options(model, **NETWORKS[network])
    jobs = plan(quick)
    duration = 6.0 if quick else DURATION_S
    t0 = time.perf_counter()
    summaries = walks.run([dict(base, **j["opts"]) for j in jobs], duration, processes)
    results = [_result(j, s) for j, s in zip(jobs, summaries)]
    rule = mark_survival(results)
    out = {"network": network, "options": {k: v for k, v in base.items() if k != "model"},
           "quick": quick, "duration_s": duration, "walks": len(jobs),
           "wall_s": time.perf_counter() - t0, "survival_rule": rule, "results": results}
    out["table"] = table(results)
    return out


def mark_survival(results: Sequence[Dict[str, Any]]) -> str:
    """Set each result's "survived": not fallen and walking at WALKING_FRACTION of the
    nominal (undisturbed) walk's speed or faster. If the undisturbed walk itself falls there
    is no speed to compare with: survived is then not fallen. Returns the rule used."""
    nominal = [r for r in results if r["factor"] == "nominal"]
    if len(nominal) != 1:
        raise ValueError("results need exactly one undisturbed (nominal) walk")
    if nominal[0]["fell"]:
        for r in results:
            r["survived"] = not r["fell"]
        return "not fallen (the undisturbed walk falls at %.2f s)" % nominal[0]["fall_time_s"]
    v = WALKING_FRACTION * nominal[0]["speed_m_s"]
    for r in results:
        r["survived"] = (not r["fell"]) and r["speed_m_s"] is not None and r["speed_m_s"] >= v
    return "not fallen and speed over the last 10 s >= %.3f m/s (%g x undisturbed)" % (v, WALKING_FRACTION)


def _finals(rs: Sequence[Mapping[str, Any]]) -> List[float]:
    return [r["omega_final_rad_s"] for r in rs if r["omega_final_rad_s"] is not None]


def _group(results: Sequence[Mapping[str, Any]], factor: str) -> Dict[Any, List[Mapping[str, Any]]]:
    g: Dict[Any, List[Mapping[str, Any]]] = {}
    for r in results:
        if r["factor"] == factor:
            key = tuple(r["cond"]) if isinstance(r["cond"], list) else r["cond"]
            g.setdefault(key, []).append(r)
    return g


def _row(factor: str, cond: str, rs: Sequence[Mapping[str, Any]]) -> Dict[str, Any]:
    f = _finals(rs)
    return {"factor": factor, "condition": cond, "n": len(rs),
            "fell_pct": 100.0 * sum(r["fell"] for r in rs) / len(rs),
            "survived_pct": 100.0 * sum(r["survived"] for r in rs) / len(rs),
            "omega_mean_rad_s": float(np.mean(f)) if f else None,
            "omega_min_rad_s": float(min(f)) if f else None,
            "omega_max_rad_s": float(max(f)) if f else None}


def table(results: Sequence[Mapping[str, Any]]) -> List[Dict[str, Any]]:
    """One row per condition (pushes: one per phase and direction, with the largest impulse
    survived and the median recovery steps of the survived pushes)."""
    rows: List[Dict[str, Any]] = []
    for cond, rs in _group(results, "nominal").items():
        rows.append(_row("nominal", str(cond), rs))
    pushes = _group(results, "push")
    for phase in sorted({c[0] for c in pushes}):
        for sign, name in ((1.0, "forward"), (-1.0, "backward")):
            ladder = sorted((abs(c[1]), rs) for c, rs in pushes.items()
                            if c[0] == phase and math.copysign(1.0, c[1]) == sign)
            if not ladder:
                continue
            largest = 0.0
            for j, rs in ladder:  # the largest impulse with it and every smaller one survived
                if not all(r["survived"] for r in rs):  # by every seed
                    break
                largest = j
            walks_ = [r for _, rs in ladder for r in rs]
            rec = [r["recovery_steps"] for r in walks_ if r.get("recovery_steps") is not None]
            row = _row("push", "%s at phase %.2f rad" % (name, phase), walks_)
            row["largest_survived_Ns"] = largest
            row["recovery_steps_median"] = float(np.median(rec)) if rec else None
            row["not_recovered"] = sum(not r["fell"] and r.get("recovery_steps") is None for r in walks_)
            rows.append(row)
    for factor, fmt in (("slope", "%+g deg"), ("step", "%+.3f m"), ("rough", "+-%.3f m"),
                        ("sensor", "%s"), ("encoder_hip", "%+.3f rad"), ("encoder_knee", "%+.3f rad"),
                        ("leg_scale", "x %g"), ("torso_mass", "%g kg"), ("mass_scale", "x %g"),
                        ("friction", "mu %g"), ("foot_radius", "%g m")):
        for cond, rs in sorted(_group(results, factor).items(), key=lambda kv: str(kv[0])
                               if factor == "sensor" else kv[0]):
            row = _row(factor, fmt % cond, rs)
            if factor == "leg_scale":
                row["omega_pendulum_rad_s"] = rs[0]["omega_pendulum_rad_s"]
            rows.append(row)
    post = [r for r in results if r["factor"] == "posture"]
    if post:
        rows.append(_row("posture", "+-%g rad, %d seeds" % (POSTURE_NOISE_RAD, len(post)), post))
    return rows


def format_table(out: Mapping[str, Any]) -> str:
    def n(v: Any) -> str:
        return "-" if v is None else "%.2f" % v
    lines = ["robustness benchmark, network %s (%s), %d walks of %g s, %.0f s wall"
             % (out["network"], json.dumps(out["options"]), out["walks"], out["duration_s"], out["wall_s"]),
             "survived: " + out["survival_rule"],
             "%-12s %-26s %4s %5s %8s %22s %s" % ("factor", "condition", "n", "fell", "survived",
                                                  "final omega rad/s", "")]
    for r in out["table"]:
        extra = ""
        if "largest_survived_Ns" in r:
            extra = "largest survived %.1f N s, recovery %s steps (median; %d not within the walk)" % (
                r["largest_survived_Ns"], "-" if r["recovery_steps_median"] is None
                else "%g" % r["recovery_steps_median"], r["not_recovered"])
        if "omega_pendulum_rad_s" in r:
            extra = "pendulum %.2f" % r["omega_pendulum_rad_s"]
        spread = "%s (%s-%s)" % (n(r["omega_mean_rad_s"]), n(r["omega_min_rad_s"]), n(r["omega_max_rad_s"]))
        lines.append("%-12s %-26s %4d %4.0f%% %7.0f%% %22s %s" % (
            r["factor"], r["condition"], r["n"], r["fell_pct"], r["survived_pct"], spread, extra))
    return "\n".join(lines)


def _range_around(rs_by_cond: Mapping[Any, Sequence[Mapping[str, Any]]], centre: float) -> Optional[tuple]:
    """The contiguous range of conditions around `centre` where every walk survived."""
    conds = sorted(rs_by_cond)
    ok = [all(r["survived"] for r in rs_by_cond[c]) for c in conds]
    if centre not in conds or not ok[conds.index(centre)]:
        return None
    i = j = conds.index(centre)
    while i > 0 and ok[i - 1]:
        i -= 1
    while j < len(conds) - 1 and ok[j + 1]:
        j += 1
    return conds[i], conds[j]


def compare(outs: Sequence[Mapping[str, Any]]) -> str:
    """A markdown table of the headline figures of several networks' results."""
    def col(out: Mapping[str, Any]) -> List[str]:
        res, tab = out["results"], out["table"]
        nom = [r for r in res if r["factor"] == "nominal"][0]
        cells = ["falls at %.1f s" % nom["fall_time_s"] if nom["fell"]
                 else "walks, %.2f rad/s, %.2f m/s" % (nom["omega_final_rad_s"], nom["speed_m_s"])]
        for name in ("forward", "backward"):
            rows = [r for r in tab if r["factor"] == "push" and r["condition"].startswith(name)]
            applied = [r for r in res if r["factor"] == "push" and r.get("push_t_s") is not None]
            if not applied:
                cells.append("falls before the push")
                continue
            big = [r["largest_survived_Ns"] for r in rows]
            rec = [r["recovery_steps_median"] for r in rows if r["recovery_steps_median"] is not None]
            cells.append("%.1f-%.1f N s; recovery %s steps" % (
                min(big), max(big), "%g-%g" % (min(rec), max(rec)) if rec else "-") if big else "-")
        for factor, unit, scale, centre in (("slope", "deg", 1.0, 0), ("step", "mm", 1000.0, None)):
            g = _group(res, factor)
            if centre is None:  # steps: up and down apart (no 0 step in the plan)
                ups = {c: v for c, v in g.items() if c > 0}
                downs = {c: v for c, v in g.items() if c < 0}
                up = _range_around(ups, min(ups)) if ups else None
                down = _range_around(downs, max(downs)) if downs else None
                cells.append("down to %s, up to %s %s" % (
                    "%g" % (scale * down[0]) if down else "none", "%g" % (scale * up[1]) if up else "none", unit))
            else:
                rg = _range_around(g, centre)
                cells.append("%g to %+g %s" % (rg[0], rg[1], unit) if rg else "none")
        g = sorted(_group(res, "rough").items())
        cells.append(" / ".join("%.0f %%" % (100.0 * sum(r["survived"] for r in rs) / len(rs)) for _, rs in g))
        post = [r for r in res if r["factor"] == "posture"]
        f = _finals(post)
        cells.append("%.0f %% survived; %.2f-%.2f rad/s" % (
            100.0 * sum(r["survived"] for r in post) / len(post), min(f), max(f)) if f else "-")
        for factor in ("encoder_hip", "encoder_knee"):
            g = sorted(_group(res, factor).items())
            om = [("%.2f" % np.mean(_finals(rs))) if _finals(rs) else "fell" for c, rs in g
                  if abs(abs(c) - 0.02) < 1e-9 or c == 0.0]
            cells.append(" / ".join(om))
        for factor, fmt in (("leg_scale", "x %g"), ("torso_mass", "%g kg"), ("mass_scale", "x %g"),
                            ("friction", "mu %g"), ("foot_radius", "%g m")):
            g = _group(res, factor)
            nominal_cond = {"leg_scale": 1.0, "torso_mass": 1.0, "mass_scale": 1.0, "friction": 1.0,
                            "foot_radius": 0.01}[factor]
            rg = _range_around(g, nominal_cond)
            cells.append(("%s to %s" % (fmt % rg[0], fmt % rg[1])) if rg else ("none" if g else "-"))
        for name, _ in SENSORS:
            rs = _group(res, "sensor").get(name, [])
            f = _finals(rs)
            cells.append("%.0f %%; %s" % (100.0 * sum(r["survived"] for r in rs) / len(rs),
                                          "%.2f-%.2f" % (min(f), max(f)) if f else "-") if rs else "-")
        return cells

    labels = (["undisturbed walk", "push forward, largest survived at the 8 phases (min-max)",
               "push backward, as forward",
               "slope survived by every seed (around 0)", "step survived by every seed", "rough ground +-%s mm (50 seeds each)"
               % "/".join("%g" % (1000 * h) for h in ROUGH_M),
               "true posture +-%g rad (%d seeds): final omega" % (POSTURE_NOISE_RAD, POSTURE_SEEDS),
               "final omega at hip encoder offset -20 / 0 / +20 mrad (mean of the seeds)",
               "final omega at knee encoder offset -20 / 0 / +20 mrad (mean of the seeds)",
               "leg length scale survived by every seed (%s)" % ", ".join("%g" % x for x in LEG_SCALES),
               "torso mass survived", "mass scale survived", "friction survived", "foot radius survived"]
              # (robot rows: by every seed, the range around Table I)
              + ["%s (%d seeds): survived; final omega rad/s" % (n, NOISE_SEEDS) for n, _ in SENSORS])
    cols = [col(o) for o in outs]
    lines = ["| factor | " + " | ".join(o["network"] for o in outs) + " |",
             "|---|" + "---|" * len(outs)]
    for i, label in enumerate(labels):
        lines.append("| %s | %s |" % (label, " | ".join(c[i] for c in cols)))
    return "\n".join(lines)


def figures(out: Mapping[str, Any], outdir: Path) -> List[Path]:
    """The benchmark's figures into outdir; their paths."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    res = out["results"]
    paths: List[Path] = []
    title = "network %s" % out["network"]

    def save(fig: Any, name: str) -> None:
        fig.suptitle(title)
        fig.tight_layout()
        p = outdir / name
        fig.savefig(p, dpi=90)
        plt.close(fig)
        paths.append(p)

    pushes = _group(res, "push")
    if pushes:
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        for sign, name in ((1.0, "forward"), (-1.0, "backward")):
            rows = [r for r in out["table"] if r["factor"] == "push" and r["condition"].startswith(name)]
            phases = sorted({c[0] for c in pushes if math.copysign(1.0, c[1]) == sign})
            if not rows:
                continue
            ax[0].plot(phases, [r["largest_survived_Ns"] for r in rows], "o-", label=name)
            ax[1].plot(phases, [r["recovery_steps_median"] if r["recovery_steps_median"] is not None
                                else np.nan for r in rows], "o-", label=name)
        ax[0].set(xlabel="left-leg CPG phase at the push [rad]", ylabel="largest impulse survived [N s]")
        ax[1].set(xlabel="left-leg CPG phase at the push [rad]",
                  ylabel="steps until omega within 5 % (median)")
        ax[0].legend()
        save(fig, "push.png")
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    for a, factor, xl in ((ax[0], "slope", "slope [deg]"), (ax[1], "step", "step height [m]")):
        g = sorted(_group(res, factor).items())
        if g:
            a.plot([c for c, _ in g], [100.0 * sum(r["survived"] for r in rs) / len(rs) for _, rs in g], "o-")
            a2 = a.twinx()
            a2.plot([c for c, _ in g], [np.mean(_finals(rs)) if _finals(rs) else np.nan for _, rs in g],
                    "s--", color="C1")
            a2.set_ylabel("final omega [rad/s]", color="C1")
            a.set(xlabel=xl, ylabel="survived [%]", ylim=(-5, 105))
    g = sorted(_group(res, "rough").items())
    if g:
        ax[2].bar([1000 * c for c, _ in g], [100.0 * sum(r["survived"] for r in rs) / len(rs) for _, rs in g],
                  width=3)
        ax[2].set(xlabel="rough ground +-h [mm]", ylabel="survived [%%] over %d seeds" % len(g[0][1]),
                  ylim=(0, 105))
    save(fig, "terrain.png")
    g = sorted(_group(res, "sensor").items(), key=lambda kv: str(kv[0]))
    if g:
        fig, ax = plt.subplots(figsize=(10, 4))
        for i, (c, rs) in enumerate(g):
            f = _finals(rs)
            ax.plot([i] * len(f), f, "o", alpha=0.4, color="C0")
            ax.text(i, 1.0, "%.0f%%" % (100.0 * sum(r["survived"] for r in rs) / len(rs)), ha="center")
        ax.set_xticks(range(len(g)))
        ax.set_xticklabels([str(c) for c, _ in g], rotation=40, ha="right", fontsize=7)
        ax.set(ylabel="final omega [rad/s] (text: survived)", ylim=(0, None))
        save(fig, "sensors.png")
    fig, ax = plt.subplots(1, 4, figsize=(16, 4))
    for factor, label in (("encoder_hip", "hip"), ("encoder_knee", "knee")):
        g = sorted(_group(res, factor).items())
        if g:
            ax[0].plot([1000 * c for c, _ in g], [np.mean(_finals(rs)) if _finals(rs) else np.nan
                                                  for _, rs in g], "o-", label=label)
    ax[0].set(xlabel="encoder offset, both legs [mrad]", ylabel="final omega [rad/s]")
    ax[0].legend()
    g = sorted(_group(res, "leg_scale").items())
    if g:
        ax[1].plot([c for c, _ in g], [np.mean(_finals(rs)) if _finals(rs) else np.nan for _, rs in g],
                   "o-", label="final omega")
        s = np.linspace(min(c for c, _ in g), max(c for c, _ in g), 50)
        ax[1].plot(s, sim.PENDULUM_OMEGA / np.sqrt(s), "k--", label="pendulum 7.874 / sqrt(s)")
        ax[1].legend()
    ax[1].set(xlabel="leg length scale s", ylabel="final omega [rad/s]")
    g = sorted(_group(res, "torso_mass").items())
    if g:
        ax[2].plot([c for c, _ in g], [np.mean(_finals(rs)) if _finals(rs) else np.nan for _, rs in g], "o-")
    ax[2].set(xlabel="torso mass [kg]", ylabel="final omega [rad/s]")
    f = _finals([r for r in res if r["factor"] == "posture"])
    if f:
        ax[3].hist(f, bins=20)
    ax[3].set(xlabel="final omega [rad/s]", ylabel="walks",
              title="posture +-%g rad, %d seeds" % (POSTURE_NOISE_RAD, len(f)))
    save(fig, "omega.png")
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    for a, factor, xl in ((ax[0], "mass_scale", "mass scale"), (ax[1], "friction", "friction"),
                          (ax[2], "foot_radius", "foot radius [m]")):
        g = sorted(_group(res, factor).items())
        if not g:
            continue
        a.plot([c for c, _ in g], [np.mean(_finals(rs)) if _finals(rs) else np.nan for _, rs in g], "o-")
        for c, rs in g:
            a.annotate("%.0f%%" % (100.0 * sum(r["survived"] for r in rs) / len(rs)),
                       (c, np.mean(_finals(rs)) if _finals(rs) else 0.0), fontsize=7)
        a.set(xlabel=xl, ylabel="final omega [rad/s] (text: survived)")
    save(fig, "robot.png")
    return paths


def write_json(out: Mapping[str, Any], path: Path) -> None:
    """The results as JSON, one walk and one table row per line (small and diffable)."""
    head = {k: v for k, v in out.items() if k not in ("results", "table")}
    lines = [json.dumps(head)[:-1] + ","]
    for key in ("results", "table"):
        rows = [json.dumps(r, separators=(",", ":")) for r in out[key]]
        lines.append(' "%s": [\n  %s\n ]%s' % (key, ",\n  ".join(rows), "," if key == "results" else ""))
    path.write_text("\n".join(lines) + "\n}\n")


def main(argv: Optional[Sequence[str]] = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cpg.robustness", description=__doc__.split("\n\n")[0])
    ap.add_argument("--network", choices=sorted(NETWORKS), default="default")
    ap.add_argument("--quick", action="store_true", help="a few short walks (seconds; CI)")
    ap.add_argument("--out", type=Path, default=None,
                    help="directory of results.json and the figures (default experiments/robustness/NETWORK, "
                         "quick: no files unless given)")
    ap.add_argument("--processes", type=int, default=None, help="worker processes (default: every core)")
    ap.add_argument("--model", type=Path, default=None, help=".cpgmodel (default: the sim's)")
    ap.add_argument("--no-figures", action="store_true")
    ap.add_argument("--compare", type=Path, nargs="+", metavar="DIR",
                    help="print the markdown table of these results directories (no walk)")
    a = ap.parse_args(argv)
    if a.compare:
        try:
            outs = [json.loads((d / "results.json").read_text()) for d in a.compare]
        except (OSError, ValueError) as exc:
            print("cpg.robustness: %s" % exc, file=sys.stderr)
            return 2
        print(compare(outs))
        return 0
    if a.processes is not None and a.processes < 1:
        ap.error("--processes must be >= 1")
    try:
        out = run(a.network, a.quick, a.processes, a.model)
    except (ValueError, sim.SimError) as exc:
        print("cpg.robustness: %s" % exc, file=sys.stderr)
        return 2
    print(format_table(out))
    outdir = a.out if a.out is not None else (None if a.quick else Path("experiments/robustness") / a.network)
    if outdir is not None:
        outdir.mkdir(parents=True, exist_ok=True)
        write_json(out, outdir / "results.json")
        if not a.no_figures:
            figures(out, outdir)
        print("cpg.robustness: wrote %s" % outdir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
