# SPDX-License-Identifier: Apache-2.0
"""The frequency targets (cpg.robustness_frequency): its demonstration variants are what
they say (checked against the bundled CSV read by cpg.data), its regularity measure against
hand-made step sequences, its pass/fail rows against hand-made results, and the command's
exit status (1 on a miss, 2 on a bad network)."""
from __future__ import annotations

import math

import numpy as np
import pytest

rf = pytest.importorskip("cpg.robustness_frequency", reason="cpg._sim not built (needs libbox2d-dev)")
from cpg import walks  # noqa: E402
from cpg.data import CYCLE_FILE, bundled_path, read_recording  # noqa: E402


def test_cycle_variants(tmp_path):
    base = read_recording(bundled_path(CYCLE_FILE))
    p = rf._cycle_csv(tmp_path / "v.csv", 0.9, 1.2, 0.8, 25.0)
    v = read_recording(p)
    assert v.t[-1] == pytest.approx(0.9, abs=1e-6)
    np.testing.assert_allclose(v.t / 0.9, base.t / base.t[-1], atol=2e-6)
    for joint, gain, shift in (("hip", 1.2, 25.0), ("knee", 0.8, 0.0)):
        b, x = base.angles_deg[joint], v.angles_deg[joint]
        np.testing.assert_allclose(x - x.mean(), gain * (b - b.mean()), atol=2e-5)
        assert x.mean() == pytest.approx(b.mean() + shift, abs=2e-5)
    names = [n for n, _, _ in rf.demonstrations(tmp_path)]
    assert len(names) == 3 + len(rf.SCALED_PERIODS_S) + len(rf.AMPLITUDES) + len(rf.HIP_OFFSETS_DEG)


def test_regularity_on_hand_made_steps():
    n = 40
    times = [0.40 if i % 2 == 0 else 0.44 for i in range(n)]
    lengths = [0.16 + (0.002 if i % 2 else -0.002) for i in range(n)]
    sd, limp = rf._regularity({"step_times_s": times, "step_lengths_m": lengths})
    assert sd == pytest.approx(0.002, rel=1e-9)
    assert limp == pytest.approx(abs(0.40 / 0.44 - 1.0), rel=1e-9)
    assert math.isnan(rf._regularity({"step_times_s": [0.4] * 3, "step_lengths_m": [0.1] * 3})[0])


def _walk(omega, fell=False, pend=7.874, sd=0.001, limp=0.0, speed=0.45, steps=150):
    return {"fell": fell, "fall_time_s": 1.0 if fell else None, "omega_final_rad_s": omega,
            "omega_pendulum_rad_s": pend, "step_length_sd_m": sd, "limp": limp,
            "speed_m_s": speed, "survived": not fell, "convergence_steps": 5, "steps": steps}


def test_rows_pass_and_fail_on_hand_made_results():
    res = {("nominal",): _walk(8.0), ("long",): _walk(8.05)}
    for s in (1.0, -1.0):
        res[("offset", "hips", 0.01 * s)] = _walk(8.0 * (1 + 0.049 * s))  # within 5 %
        res[("offset", "knees", 0.01 * s)] = _walk(8.0 * (1 + 0.051 * s))  # beyond
    res[("leg", 1.25)] = _walk(7.874 / math.sqrt(1.25) * 1.09, pend=7.874 / math.sqrt(1.25))
    res[("torso", 1.5)] = _walk(8.9)  # +13 %
    res[("demo", "limp")] = _walk(8.0, limp=0.04)
    res[("demo", "clean")] = _walk(8.0)
    for w0, k in walks.GRID:
        res[("grid", w0, k)] = _walk(8.0)
        res[("free", w0, k)] = _walk(float("nan"), fell=True)
        res[("boom", w0, k)] = _walk(8.1, fell=(w0, k) == walks.GRID[-1])
    for seed in range(1, 4):
        res[("posture", seed)] = _walk(8.0)
    for k in range(rf.PUSH_PHASES):
        ph = 2.0 * math.pi * k / rf.PUSH_PHASES
        for j in rf.PUSH_LADDER_NS:
            for s in (1.0, -1.0):
                res[("push", ph, s * j)] = _walk(8.0, fell=s > 0 and j > 2.0)
    for d in rf.SLOPE_LADDER_DEG:
        for s in (1.0, -1.0):
            res[("slope", s * d)] = _walk(8.0, fell=d > 6.0)
    for h in rf.STEP_LADDER_M:
        res[("step", h)] = _walk(8.0)
    rows = {(r["target"], r["condition"]): r for r in rf.rows(res)}
    assert rows[("1 calibration", "hips +10 mrad")]["pass"]
    assert rows[("1 calibration", "hips -10 mrad")]["pass"]
    assert not rows[("1 calibration", "knees +10 mrad")]["pass"]
    assert rows[("2 robot", "leg x 1.25")]["pass"]
    assert not rows[("2 robot", "torso mass x 1.5")]["pass"]
    assert not rows[("3 demonstration", "limp")]["pass"] and rows[("3 demonstration", "clean")]["pass"]
    assert not rows[("5 free torso", "9 walks last 60 s")]["pass"]
    # the boom spring beside target 5 is a measurement, shown but not counted
    boom = rows[("5 free torso", "smallest change: boom spring %g N m/rad, %g N m s/rad" % rf.BOOM_SPRING)]
    assert boom["info"] and not boom["pass"] and boom["detail"].startswith("1/9 fell")
    targets = [r for r in rows.values() if not r["info"]]
    text = rf.format_rows({"network": "x", "options": {}, "walks": 0, "wall_s": 0.0,
                           "rows": list(rows.values())})
    assert "INFO 5 free torso" in text
    assert text.endswith("%d of %d rows pass" % (sum(r["pass"] for r in targets), len(targets)))
    assert rows[("4 600 s walk", "stays put")]["pass"]
    fwd = rows[("6 push", "forward 3 N s at phase 0.00")]
    assert not fwd["pass"] and "largest survived 2.0 N s" in fwd["detail"]
    assert rows[("6 push", "backward 3 N s at phase 0.00")]["pass"]
    assert "largest survived 6 deg" in rows[("6 slope", "uphill 3 deg")]["detail"]


def test_bad_network_is_a_usage_error(capsys):
    with pytest.raises(SystemExit):
        rf.main(["--network", "nope"])
    assert rf.main(["--compare", "/nonexistent/dir"]) == 2
