# SPDX-License-Identifier: Apache-2.0
"""Residual control on top of the CPG in the Gymnasium environment LibcpgBiped-v0.

Runs episodes of the residual mode with the zero action (libcpg's CPG alone: it must
walk as the plain CPG does, checked here against cpg.sim stepped without the environment)
and with a random policy (uniform over the action space, seeded), then plots the returns
and writes them as JSON. No RL library needed.

    python examples/python/gym_residual.py --out DIR [--episodes 3] [--seconds 10]
    (needs cpg.sim, gymnasium and matplotlib: pip install './python[gymnasium,figures]')
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import gymnasium
import numpy as np

import cpg.gym  # noqa: F401  (registers LibcpgBiped-v0)
from cpg import sim
from cpg._optional import pyplot


def episode(env, policy, seed: int) -> dict:
    obs, info = env.reset(seed=seed)
    ret, n = 0.0, 0
    while True:
        obs, r, term, trunc, info = env.step(policy(obs))
        ret += r
        n += 1
        if term or trunc:
            break
    return {"seed": seed, "return": ret, "steps": n, "fell": bool(term),
            "t_s": info["t_s"], "hip_x_m": info["hip_x_m"]}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", type=Path, default=Path("build/gym_residual"), help="output directory")
    ap.add_argument("--episodes", type=int, default=3, help="episodes per policy")
    ap.add_argument("--seconds", type=float, default=10.0, help="episode length [s]")
    args = ap.parse_args()
    if args.episodes < 1 or not args.seconds > 0:
        ap.error("--episodes must be >= 1 and --seconds > 0")
    args.out.mkdir(parents=True, exist_ok=True)

    env = gymnasium.make("LibcpgBiped-v0", action_mode="residual",
                         max_episode_s=args.seconds).unwrapped
    zero = np.zeros(env.action_space.shape, dtype=np.float32)
    rng = np.random.default_rng(0)
    policies = {"zero action (the CPG alone)": lambda obs: zero,
                "random policy": lambda obs: rng.uniform(-1, 1, zero.shape).astype(np.float32)}
    results = {name: [episode(env, p, seed) for seed in range(args.episodes)]
               for name, p in policies.items()}

    # the zero-action episode is the plain CPG walk: the same hip travel as cpg.sim alone
    plain = sim.Sim(log=False)
    plain.run(results["zero action (the CPG alone)"][0]["t_s"])
    x_plain = float(plain.full_state()["body"][0, 0])
    x_env = results["zero action (the CPG alone)"][0]["hip_x_m"]
    same = x_env == x_plain
    print(f"zero action: hip at {x_env:.4f} m after {args.seconds:g} s; plain CPG "
          f"(cpg.sim.Sim.run): {x_plain:.4f} m -> {'same' if same else 'DIFFERENT'}")
    for name, eps in results.items():
        rets = [e["return"] for e in eps]
        falls = sum(e["fell"] for e in eps)
        print(f"{name}: returns {', '.join(f'{r:.2f}' for r in rets)} "
              f"(median {np.median(rets):.2f}); {falls} of {len(eps)} fell")

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4))
    for k, (name, eps) in enumerate(results.items()):
        ax.plot(range(len(eps)), [e["return"] for e in eps], "o-", label=name)
    ax.set_xticks(range(args.episodes))
    ax.set(xlabel="episode (reset seed)", ylabel="return [-]",
           title=f"LibcpgBiped-v0 residual mode, {args.seconds:g} s episodes")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out / "returns.png", dpi=100)
    (args.out / "returns.json").write_text(json.dumps(
        {"schema_version": 1, "episode_s": args.seconds, "zero_action_is_plain_cpg": same,
         "episodes": results}, indent=1))
    print(f"wrote {args.out / 'returns.png'} and returns.json")
    return 0 if same else 1


if __name__ == "__main__":
    raise SystemExit(main())
