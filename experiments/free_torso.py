#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Free torso (issue 12, target 5): the 9 walks of cpg.walks.GRID (60 s) with the torso pitch
free (the boom holds only the sagittal plane).

Part 1, libcpg as it is: torso inertias of Table I's 4.33e-4 kg m^2 times 1 .. 1000 and torque
limits up to 4x, for the defaults and the reset-only network. With the torso's centre at the
hip only the sum of the hip torques turns it, and libcpg has no torso feedback (its sensors
have no pitch), so this measures whether inertia or torque alone would carry it.

Part 2, the usual planar-biped torso balance, prototyped as an outside controller through
the plant API (sim.Sim.control, full_state, step_torques; libcpg unchanged): libcpg's
torques, then the stance hip's replaced so the net hip torque on the torso is
-(Kt theta + Dt theta_dot) (theta: torso pitch [rad] from the plant's true state; double
support and flight share it between the hips), or a share alpha of the net torque cancelled.
Measures whether holding the torso keeps the gait.

Part 3, the smallest change to the robot: a boom that holds the pitch through a torsional
spring-damper (Kb [N m/rad], Db [N m s/rad]) instead of rigidly (the sim's --boom-stiffness
and --boom-damping); libcpg and its defaults unchanged. cpg.robustness_frequency shows the
smallest one that walks all 9 (its BOOM_SPRING) beside target 5.

One line per variant: falls and when, why the first fell, final omegas of the walks that did
not fall. Writes OUT/results.txt.
Usage: experiments/free_torso.py [--out DIR]  (~3 min on 2 cores)"""
from __future__ import annotations

import multiprocessing

import common
from cpg import sim, walks

I_TABLE_I = 4.33e-4  #: Table I's torso inertia [kg m^2]
TAU_MAX_NM = 3.0  #: the torque limit of the defaults (cpg_pd_default_def) [N m]
NETWORKS = (("defaults", {}), ("reset only", common.reset_only()))
VARIANTS = tuple(("I x %g" % k, {"torso_inertia": k * I_TABLE_I}) for k in (1, 3, 10, 30, 100, 300, 1000)) + \
    tuple(("I x 1, tau_max x %g" % k, {"tau_max": k * TAU_MAX_NM}) for k in (2, 4))
#: Part 2: (name, Kt [N m/rad], Dt [N m s/rad], alpha [-] (1: the stance hip replaced), inertia x)
BALANCE = tuple(("Kt %g Dt %g alpha %g, I x %g" % b, b) for b in (
    (3.0, 0.1, 1.0, 1), (10.0, 0.3, 1.0, 1), (3.0, 0.1, 0.5, 1), (10.0, 0.3, 0.8, 1),
    (3.0, 0.1, 1.0, 100), (10.0, 0.3, 0.5, 100)))
#: Part 3: boom pitch springs (Kb [N m/rad], Db [N m s/rad])
SPRINGS = tuple(("boom spring Kb %g Db %g" % b, b) for b in (
    (5.0, 0.1), (7.0, 0.1), (10.0, 0.1), (15.0, 0.1), (20.0, 0.1), (30.0, 0.1), (50.0, 0.1),
    (100.0, 0.1), (30.0, 0.02), (30.0, 0.3), (30.0, 0.6)))
DURATION_S = 60.0


def balanced_walk(job):
    """One grid walk under the stance-hip balance (module level: a pool worker runs it)."""
    opts, (kt, dt, alpha, ik) = job
    s = sim.Sim(log=False, torso="free", torso_inertia=ik * I_TABLE_I, **opts)
    for _ in range(int(DURATION_S * 1000)):
        tau = s.control()  # L hip, L knee, R hip, R knee [N m]
        st = s.full_state()
        theta, theta_dot = st["body"][0, 2], st["body"][0, 5]
        left, right = st["contact"]
        extra = -(kt * theta + dt * theta_dot) - alpha * (tau[0] + tau[2])
        if left and not right:
            tau[0] += extra
        elif right and not left:
            tau[2] += extra
        else:
            tau[0] += extra / 2
            tau[2] += extra / 2
        if not s.step_torques(tau):  # clamped to +-tau_max by the plant
            break
    return s.summary()


def pooled(worker, base, variant, processes):
    jobs = [(dict(base, omega0=w0, K=k), variant) for w0, k in walks.GRID]
    with multiprocessing.get_context("fork").Pool(processes) as pool:
        return pool.map(worker, jobs, chunksize=1)


def line(net, name, summaries):
    fell = [s for s in summaries if s["fell"]]
    finals = [walks.final_omega(s["omega_per_step_rad_s"]) for s in summaries if not s["fell"]]
    first = min(fell, key=lambda s: s["fall_time_s"]) if fell else None
    print("%-11s %-30s falls %d of 9%s%s, final omega %s" % (
        net, name, len(fell),
        " (at %.2f-%.2f s)" % (min(s["fall_time_s"] for s in fell),
                               max(s["fall_time_s"] for s in fell)) if fell else "",
        "; first: %s" % first["fall_reason"] if first else "",
        "%.2f-%.2f rad/s" % (min(finals), max(finals)) if finals else "-"), flush=True)


def main() -> None:
    a = common.parse(common.parser("free_torso", __doc__))
    with common.results(a.out / "results.txt"):
        print("torso free; 9 grid walks of 60 s per line; I: torso inertia about the hip")
        print("part 1: libcpg as it is (no torso feedback)")
        for net, nkw in NETWORKS:
            for name, kw in VARIANTS:
                runs = walks.grid(walks.options(a.model, torso="free", **nkw, **kw), DURATION_S,
                                  a.processes)
                line(net, name, [r.summary for r in runs])
        print("part 2: stance-hip torso balance on libcpg's torques (outside controller)")
        base = walks.options(a.model)
        for name, b in BALANCE:
            line("defaults", name, pooled(balanced_walk, base, b, a.processes))
        print("part 3: the boom holds the pitch through a spring (libcpg unchanged)")
        line("defaults", "rigid boom (torso locked)",
             [r.summary for r in walks.grid(base, DURATION_S, a.processes)])
        for name, (kb, db) in SPRINGS:
            runs = walks.grid(dict(base, torso="free", boom_stiffness=kb, boom_damping=db),
                              DURATION_S, a.processes)
            line("defaults", name, [r.summary for r in runs])


if __name__ == "__main__":
    main()
