# SPDX-License-Identifier: Apache-2.0
"""Speed of LibcpgBiped-v0 beside Gymnasium's BipedalWalker-v3, in one run, on one core.

    .venv/bin/python bench/gym_speed.py [--steps 2000] [--repeats 5] [--json FILE]

For each environment and policy: `repeats` blocks of `steps` env steps (episodes reset
inside the block when they end, the resets timed too; both environments unwrapped, without
gymnasium.make's checker wrappers; actions drawn before each block), pinned to one CPU;
prints the median env steps per wall second and simulated seconds per wall second (an env
step is ticks_per_step x 1 ms here, 1/50 s in BipedalWalker-v3), the min-max over the
blocks, the episodes ended (resets) in them, what a reset of the sim costs, and the target: every LibcpgBiped-v0 row at least as fast per simulated second as
BipedalWalker-v3 with random actions. Exits 1 when the target is missed; when
BipedalWalker-v3 cannot be made (gymnasium[box2d] not installed) prints LibcpgBiped-v0 alone
and says the comparison was not made (exit 0).
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time

import numpy as np

os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")  # BipedalWalker imports pygame


def _pin_one_core() -> str:
    try:
        cpu = sorted(os.sched_getaffinity(0))[0]
        os.sched_setaffinity(0, {cpu})
        return "cpu %d" % cpu
    except (AttributeError, OSError):  # pragma: no cover - not Linux
        return "not pinned"


def _blocks(env, policy, steps: int, repeats: int, seed: int) -> tuple:
    """Wall seconds of each block of `steps` env steps (resets included), and the resets."""
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    env.action_space.seed(seed)
    out, resets = [], 0
    for _ in range(repeats):
        acts = [policy(rng) for _ in range(steps)]
        t0 = time.perf_counter()
        for a in acts:
            _, _, term, trunc, _ = env.step(a)
            if term or trunc:
                env.reset()
                resets += 1
        out.append(time.perf_counter() - t0)
    return out, resets


def _median_ms(fn, n: int = 200) -> float:
    ts = []
    for _ in range(n):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return 1e3 * statistics.median(ts)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, default=2000, help="env steps per block")
    ap.add_argument("--repeats", type=int, default=5, help="blocks per row (median)")
    ap.add_argument("--json", help="also write the rows as JSON here")
    args = ap.parse_args(argv)
    if args.steps < 1 or args.repeats < 1:
        ap.error("--steps and --repeats must be >= 1")
    import gymnasium
    import cpg.gym  # noqa: F401  (registers LibcpgBiped-v0)
    where = _pin_one_core()

    rows = []

    def run(name, env_id, kwargs, sim_dt, policy):
        env = gymnasium.make(env_id, **kwargs).unwrapped
        walls, resets = _blocks(env, policy, args.steps, args.repeats, seed=1)
        env.close()
        sps = sorted(args.steps / w for w in walls)
        med = statistics.median(sps)
        rows.append({"env": name, "steps_per_s": med, "steps_per_s_min": sps[0],
                     "steps_per_s_max": sps[-1], "sim_dt_s": sim_dt,
                     "sim_s_per_wall_s": med * sim_dt,
                     "resets": resets})

    zero4 = np.zeros(4, dtype=np.float32)
    rand4 = lambda rng: rng.uniform(-1, 1, 4).astype(np.float32)  # noqa: E731
    ticks = 20
    run("LibcpgBiped-v0 residual, zero action (walks)", "LibcpgBiped-v0",
        {"action_mode": "residual", "ticks_per_step": ticks}, ticks * 1e-3, lambda rng: zero4)
    run("LibcpgBiped-v0 residual, random action", "LibcpgBiped-v0",
        {"action_mode": "residual", "ticks_per_step": ticks}, ticks * 1e-3, rand4)
    run("LibcpgBiped-v0 torque, random action", "LibcpgBiped-v0",
        {"action_mode": "torque", "ticks_per_step": ticks}, ticks * 1e-3, rand4)
    try:
        gymnasium.make("BipedalWalker-v3").close()
        have_bw = True
    except Exception as exc:  # gymnasium.error.DependencyNotInstalled and friends
        have_bw = False
        why = str(exc).splitlines()[0]
    if have_bw:
        run("BipedalWalker-v3, random action", "BipedalWalker-v3", {}, 1.0 / 50.0, rand4)

    print("gym_speed: %d blocks of %d env steps per row, median (min-max), one core (%s), "
          "Python %s, gymnasium %s" % (args.repeats, args.steps, where,
                                       sys.version.split()[0], gymnasium.__version__))
    print("| environment | env step [s] | env steps/s | simulated s per wall s | "
          "resets in the blocks |")
    print("|---|---|---|---|---|")
    for r in rows:
        print("| %s | %g | %.0f (%.0f-%.0f) | %.1f | %d |" % (
            r["env"], r["sim_dt_s"], r["steps_per_s"], r["steps_per_s_min"],
            r["steps_per_s_max"], r["sim_s_per_wall_s"], r["resets"]))
    # what a reset costs: a new sim (model read, controller pre-run) or cpg_sim_reset
    from cpg import sim
    s = sim.Sim(log=False)
    reset_ms = {"new_sim_ms": _median_ms(lambda: sim.Sim(log=False)),
                "sim_reset_ms": _median_ms(s.reset)}
    print("reset: a new cpg.sim.Sim %.3f ms, Sim.reset (what the env does when the episode's "
          "settings repeat) %.3f ms (medians of 200)" % (reset_ms["new_sim_ms"],
                                                          reset_ms["sim_reset_ms"]))
    result = {"schema_version": 1, "steps_per_block": args.steps, "repeats": args.repeats,
              "rows": rows, "reset": reset_ms}
    rc = 0
    if have_bw:
        ref = rows[-1]["sim_s_per_wall_s"]
        ours = min(r["sim_s_per_wall_s"] for r in rows[:-1])
        ok = ours >= ref
        result["target"] = {"slowest_libcpg_sim_s_per_wall_s": ours,
                            "bipedalwalker_sim_s_per_wall_s": ref, "pass": ok}
        print("target: every LibcpgBiped-v0 row >= BipedalWalker-v3 per simulated second: "
              "slowest %.1f vs %.1f simulated s per wall s (x %.2f) %s"
              % (ours, ref, ours / ref, "PASS" if ok else "FAIL"))
        rc = 0 if ok else 1
    else:
        print("target: not compared: BipedalWalker-v3 unavailable (%s); "
              "pip install 'gymnasium[box2d]'" % why)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(result, f, indent=1)
    return rc


if __name__ == "__main__":
    sys.exit(main())
