#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Softer stance hip (issue 12, target 2): does the walking frequency follow the robot when the
stance hip no longer holds the body against gravity?

In single support the stance hip's torque from libcpg is scaled by a share alpha (1: libcpg
as it is; 0.25: a quarter of its PD torque, i.e. Kp and Kd x 0.25 on that joint), the swing hip
and both knees unchanged; double support unchanged. Prototyped outside libcpg through the
plant API (sim.Sim.control, full_state, step_torques); libcpg and its defaults unchanged.
Networks: the defaults (phase coupling k_c 8 /s), k_c 4, and the reset-only network (k_c 0,
Kp_knee 6). Robots: Table I, leg length x 0.8 / 1.25, torso mass x 0.5 / 1.5, each against its
pendulum estimate (cpg.robustness_frequency's target 2). The 9 starts of cpg.walks.GRID, 60 s.

One line per network, alpha and robot: falls, final omegas (cpg.walks.final_omega) of the walks
that did not fall and their distance from that robot's pendulum estimate. Writes
OUT/results.txt.
Usage: experiments/stance_hip_share.py [--out DIR]  (~6 min on 2 cores)"""
from __future__ import annotations

import multiprocessing

import common
from cpg import walks

DURATION_S = 60.0
NETWORKS = (("defaults (k_c 8)", {}), ("k_c 4", {"phase_coupling": 4.0}),
            ("reset only", common.reset_only()))
SHARES = (1.0, 0.75, 0.5, 0.25)
ROBOTS = (("Table I", {}), ("leg x 0.8", {"leg_scale": 0.8}), ("leg x 1.25", {"leg_scale": 1.25}),
          ("torso x 0.5", {"torso_mass": 0.5}), ("torso x 1.5", {"torso_mass": 1.5}))
HIPS = (0, 2)  #: torque indices of the left and right hip (L hip, L knee, R hip, R knee)


def walk(job):
    """One 60 s walk with the stance hip's torque scaled (module level: a pool worker runs it)."""
    from cpg import sim

    opts, alpha = job
    s = sim.Sim(log=False, **opts)
    for _ in range(int(DURATION_S * 1000)):
        tau = s.control()  # [N m]
        left, right = s.full_state()["contact"]
        if left != right:  # single support: the leg on the ground is the stance leg
            tau[HIPS[0] if left else HIPS[1]] *= alpha
        if not s.step_torques(tau):  # clamped to +-tau_max by the plant
            break
    return s.summary()


def line(net, alpha, robot, summaries):
    fell = [s for s in summaries if s["fell"]]
    finals = [walks.final_omega(s["omega_per_step_rad_s"]) for s in summaries if not s["fell"]]
    pend = summaries[0]["omega_pendulum_rad_s"]
    rng = ("%.2f-%.2f rad/s (%+.0f .. %+.0f %% of %.2f)" % (
        min(finals), max(finals), 100 * (min(finals) / pend - 1), 100 * (max(finals) / pend - 1),
        pend)) if finals else "-"
    print("%-17s alpha %.2f %-12s falls %d of 9%s, final omega %s" % (
        net, alpha, robot, len(fell),
        " (%.1f-%.1f s)" % (min(s["fall_time_s"] for s in fell), max(s["fall_time_s"] for s in fell))
        if fell else "", rng), flush=True)


def main() -> None:
    a = common.parse(common.parser("stance_hip_share", __doc__))
    with common.results(a.out / "results.txt"):
        print("stance hip torque x alpha in single support (outside libcpg); 9 grid walks of 60 s")
        print("per line; in parentheses: distance of the final omegas from that robot's pendulum")
        for net, nkw in NETWORKS:
            for alpha in SHARES:
                for robot, rkw in ROBOTS:
                    jobs = [(walks.options(a.model, omega0=w0, K=k, **nkw, **rkw), alpha)
                            for w0, k in walks.GRID]
                    with multiprocessing.get_context("fork").Pool(a.processes) as pool:
                        line(net, alpha, robot, pool.map(walk, jobs, chunksize=1))


if __name__ == "__main__":
    main()
