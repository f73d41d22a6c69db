# SPDX-License-Identifier: Apache-2.0
"""Closed-loop walks of the Box2D biped through cpg.sim (short runs, < 10 s wall).

Checks against independent expectations: the robot does not fall, the foot does
not slip, eq (19) converges to a fixed point where each heel strike lands half an
oscillator cycle (pi) after the previous reset (docs/paper.md 1.7: the reset becomes a no-op), the fixed point
does not depend on K, and the sim is deterministic.
"""
from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conftest import CYCLE, IN_SOURCE_TREE
from cpg.data import bundled_path

sim = pytest.importorskip("cpg.sim", reason="cpg._sim not built (needs libbox2d-dev)")

ROOT = Path(__file__).resolve().parents[2]
DEMO = CYCLE
# `cpg fit DEMO` (data/models/README.md); outside the checkout, the copy in the package
MODEL = (ROOT / "data" / "models" / "subject01.cpgmodel" if IN_SOURCE_TREE
         else bundled_path("subject01.cpgmodel"))


def _walk(duration: float, **kw):
    return sim.walk(duration=duration, model=MODEL, **kw)


def test_walks_without_falling_or_slipping():
    w = _walk(15.0)
    s = w.summary
    assert not s["fell"], s["fall_reason"]
    assert s["duration_s"] == pytest.approx(15.0)
    assert s["steps"] >= 30
    assert s["distance_m"] > 2.0
    # every heel strike alternates legs (the debounced network, not the raw contacts)
    legs = w.events[:, 1]
    assert np.all(legs[1:] != legs[:-1])
    # "no foot slipping more than a few mm per step" (sliding while in contact)
    assert max(s["slip_per_step_m"][-10:]) < 0.005
    # raw contacts chatter: more rising edges than heel strikes
    rises = sum(int(np.sum(np.diff(w.log[c]) > 0.5)) for c in ("contact_l", "contact_r"))
    assert rises >= len(w.events)


def test_coupled_fixed_point_is_omega_hat_times_step_time_pi():
    # eq (19)'s fixed point with the defaults' phase coupling: omega_hat T_step = pi. The
    # phase itself no longer advances by exactly pi per step (the coupling moves it), so
    # the strike need not land at phase pi (sim_box2d/README.md)
    w = _walk(20.0, omega0=4.78, K=0.5)
    om = np.array(w.summary["omega_per_step_rad_s"][-10:])
    assert np.ptp(om) / om.mean() < 0.05
    ev = w.events[-6:]
    assert np.mean(ev[:-1, 3] * ev[1:, 2]) == pytest.approx(math.pi, rel=0.05)


def test_frequency_converges_and_strikes_land_half_a_cycle_after_reset():
    # the paper's reset-only network (no phase coupling, Table II knee gain); it walks at
    # about 0.75 m/s, where the defaults' foot placement (0.8 m/s) would act: off
    w = _walk(20.0, omega0=4.78, K=0.5, phase_coupling=0.0, kp_knee=6.0, place_gain=0.0)
    om = np.array(w.summary["omega_per_step_rad_s"][-10:])
    assert np.ptp(om) / om.mean() < 0.05
    # at the fixed point omega_hat * T_step = pi: the striking leg, reset to pi at
    # the previous strike, has advanced by pi to 2 pi = 0 (the reset is a no-op)
    t = w.log["t_s"]
    for t_hs, leg, t_step, _ in w.events[-6:]:
        i = int(round(t_hs / 0.001)) - 1
        phi = w.log["phi_l_rad" if leg == 0 else "phi_r_rad"][i]
        dist = abs(math.remainder(phi, 2.0 * math.pi))
        assert dist < 0.1 * math.pi, (t_hs, phi)
        assert t[i + 1] == pytest.approx(t_hs)


def test_fixed_point_does_not_depend_on_K():
    finals = []
    for K in (0.2, 0.8):
        s = _walk(30.0, K=K, log=False).summary
        assert not s["fell"]
        finals.append(np.mean(s["omega_per_step_rad_s"][-10:]))
    assert finals[0] == pytest.approx(finals[1], rel=0.03)


def test_phase_coupling_moves_the_fixed_point_to_the_pendulum_estimate():
    # the paper's number (eq 21, 7.87 rad/s) against the two networks from omega0 4.78, K 0.5:
    # with the defaults' phase coupling within the issue's 15 %, reset-only far above it
    # (sim_box2d/README.md: the stance hip servoes the body)
    finals = {}
    for kc, kpk in ((8.0, 8.0), (0.0, 6.0)):
        s = _walk(30.0, phase_coupling=kc, kp_knee=kpk, log=False).summary
        assert not s["fell"]
        finals[kc] = np.mean(s["omega_per_step_rad_s"][-10:])
    assert finals[8.0] == pytest.approx(sim.PENDULUM_OMEGA, rel=0.15)
    assert finals[0.0] > 1.3 * sim.PENDULUM_OMEGA


def test_phase_coupling_out_of_range_is_refused():
    for bad in (-1.0, 51.0):
        with pytest.raises(ValueError):
            sim.Sim(model=MODEL, log=False, phase_coupling=bad)
    with pytest.raises(ValueError, match="libcpg refuses phase_coupling_per_s = 51"):
        sim.Sim(model=MODEL, log=False, phase_coupling=51.0)


def test_fixed_omega_stays_fixed():
    s = _walk(5.0, adapt=False, omega0=9.0, log=False).summary
    assert all(w == pytest.approx(9.0, rel=1e-6) for w in s["omega_per_step_rad_s"])


def test_deterministic():
    a = sim.Sim(model=MODEL, seed=3)
    b = sim.Sim(model=MODEL, seed=3)
    a.run(3.0)
    b.run(3.0)
    la, lb = a.log_array(), b.log_array()
    assert la.shape == (3000, len(sim.LOG_COLUMNS))
    assert np.array_equal(la, lb)
    # a different seed perturbs the standing posture, so the log differs
    c = sim.Sim(model=MODEL, seed=4)
    c.run(3.0)
    assert not np.array_equal(la, c.log_array())


def test_state_matches_log_and_units():
    s = sim.Sim(model=MODEL)
    s.step(500)
    st = s.state()
    log = s.log()
    assert st["t"] == pytest.approx(0.5)
    assert np.allclose(np.diff(log["t_s"]), 0.001)
    assert st["steps"] == s.summary()["steps"]
    assert s.weights("hip").shape == (50,)


def test_bad_options_raise():
    with pytest.raises(TypeError):
        sim.Sim(model=MODEL, not_an_option=1)
    with pytest.raises(ValueError):
        sim.Sim(model=MODEL, torso="loose")
    with pytest.raises(ValueError):
        sim.Sim(model=MODEL, K=2.0)
    with pytest.raises(sim.SimError):
        sim.Sim(demo="/nonexistent/demo.csv")
    with pytest.raises(sim.SimError):
        sim.Sim(model="/nonexistent/model.cpgmodel")
    with pytest.raises(ValueError, match="not both"):
        sim.Sim(demo=DEMO, model="/nonexistent/model.cpgmodel")
    s = sim.Sim(model=MODEL)
    with pytest.raises(ValueError):
        s.run(-1.0)
    with pytest.raises(ValueError):
        s.step(-5)
    with pytest.raises(ValueError, match="seconds"):
        s.run(float("nan"))
    with pytest.raises(ValueError, match="ticks"):
        s.step(2**70)
    with pytest.raises(ValueError, match="joint"):
        s.weights("ankle")


def test_hip_range_scales_a_demonstrators_stride_away(tmp_path):
    # The model scaled by 0.8 about y_m (weights and limit-cycle start: the DMP is linear in
    # f) has 0.8 of the hip range; with hip_range the sim builds r0 / 0.8 and walks the
    # bundled model's pattern (q_des the same); reference range: the model's own rollout.
    from cpg.model import Model
    m = Model.load(MODEL)
    r = m.rollout(3.0 * m.period_s)
    ref = float(np.ptp(r.y[-int(round(m.period_s / 0.001)):, 0]))
    for j in ("hip", "knee"):
        m.weights[j] = 0.8 * m.weights[j]
        y0, z0 = m.start[j]
        m.start[j] = (m.y_m[j] + 0.8 * (y0 - m.y_m[j]), 0.8 * z0)
    small = tmp_path / "small.cpgmodel"
    m.save(small)
    a, b = _walk(1.0), sim.walk(duration=1.0, model=small)
    ma, mb = a.summary["model"], b.summary["model"]
    assert ma["hip_range_rad"] == pytest.approx(ref, abs=1e-3)
    assert mb["hip_range_rad"] == pytest.approx(0.8 * ma["hip_range_rad"], rel=1e-5)
    assert mb["r0_built"] == pytest.approx(ma["r0_built"] / 0.8, rel=1e-5)
    r0 = sim.lib.cpg_sim_default_config().r0
    assert ma["r0_built"] == pytest.approx(r0, abs=1e-7)  # the default is the bundled model's
    for c in ("qdes_lhip_rad", "qdes_rknee_rad"):
        assert np.max(np.abs(a.log[c] - b.log[c])) < 1e-4
    off = sim.Sim(model=small, log=False, hip_range=0.0).summary()["model"]
    assert off["hip_range_rad"] is None and off["r0_built"] == pytest.approx(r0, abs=1e-7)
    with pytest.raises(ValueError, match="hip_range"):
        sim.Sim(model=MODEL, log=False, hip_range=-0.1)


def test_foot_placement_catches_the_push_that_fells_the_walk_without_it():
    # issue 12, target 6: +3 N s on the torso at phase 2.36 of the left leg's CPG (30-40 ms
    # before the right foot lands) falls without the placement and is walked off with it;
    # the undisturbed walk never reaches 0.8 m/s over the stance foot: the same log, bit for bit
    push = dict(push_impulse=3.0, push_time=12.0, push_phase=3 * math.pi / 4)
    on, off = _walk(16.0, **push), _walk(16.0, place_gain=0.0, **push)
    assert on.summary["push"]["applied"] and off.summary["push"]["applied"]
    assert off.summary["fell"] and not on.summary["fell"]
    assert on.summary["steps"] > off.summary["steps"] + 5
    a, b = _walk(16.0), _walk(16.0, place_gain=0.0)
    assert a.log.keys() == b.log.keys()
    assert all(np.array_equal(a.log[k], b.log[k], equal_nan=True) for k in a.log)
    with pytest.raises(ValueError, match="place_filter"):
        sim.Sim(model=MODEL, log=False, place_filter=2.0)


@pytest.mark.parametrize("option, value", [("K", 2.0), ("omega0", -1.0), ("tau_max", 0.0),
                                           ("thigh_com", 0.5), ("torso_inertia", 0.0), ("boom_damping", 11.0),
                                           ("dt", 0.1)])
def test_out_of_range_option_is_named(option, value):
    with pytest.raises(ValueError, match=option):
        sim.Sim(model=MODEL, **{option: value})


@pytest.mark.parametrize("option, value", [("seed", -1), ("seed", 2**40), ("seed", 1.5),
                                           ("velocity_iterations", float("nan"))])
def test_bad_integer_option_raises(option, value):
    with pytest.raises(ValueError, match=option):
        sim.Sim(model=MODEL, **{option: value})


def test_corrupted_model_names_the_file(tmp_path):
    bad = tmp_path / "cut.cpgmodel"
    bad.write_text("libcpg-model 1\nperiod_s 1.2\nn_basis 25\njoint hip y_m 0 w 1 2 3\n")
    with pytest.raises(sim.SimError, match="cut.cpgmodel.*missing 'end' line"):
        sim.Sim(model=bad)
    from cpg.model import reseal
    # one weight too many on the hip, resealed so that the weight count is what fails
    bad.write_text(reseal(MODEL.read_text().replace(" w ", " w 1 ", 1)))
    with pytest.raises(sim.SimError, match="cut.cpgmodel.*joint hip: 51 weights, expected 2 N = 50"):
        sim.Sim(model=bad)


def test_demo_is_learned_by_the_one_learner_as_cpg_fit(tmp_path):
    # Sim(demo=CSV) fits with the one learner: the same weights as `python -m cpg fit CSV`
    # in this build (the committed model is the float build's), and the same walk
    import subprocess
    import sys
    from cpg.model import Model
    a = sim.Sim(demo=DEMO, log=False)
    out = Path(tmp_path) / "fit.cpgmodel"
    subprocess.run([sys.executable, "-m", "cpg", "fit", str(DEMO), "--out", str(out)],
                   check=True, capture_output=True)
    ref = Model.load(out)
    for j in ("hip", "knee"):
        assert np.array_equal(a.weights(j), ref.weights[j])
    b = sim.Sim(model=ref, log=False)  # a Model object, not a path
    a.run(3.0)
    b.run(3.0)
    assert a.summary()["omega_per_step_rad_s"] == b.summary()["omega_per_step_rad_s"]


@pytest.mark.source_tree
def test_default_model_is_the_committed_one():
    assert sim.default_model() == MODEL
    s = sim.Sim(log=False).summary()
    assert s["model"]["file"] == str(MODEL)
    assert s["schema_version"] == 3


def test_pattern_legs_half_a_cycle_apart():
    # docs/paper.md 2 #9 (e): the left and right oscillators stay pi apart, so the
    # right leg's pattern is the left leg's shifted by half a cycle
    s = sim.Sim(model=MODEL)
    q = s.pattern(1000)
    assert q.shape == (1000, 4)
    # the two legs' DMPs are integrated separately (Euler, 1000 steps per cycle) from
    # their stored limit-cycle points, so they agree to O(step); a one-sample phase
    # error would already give 0.0067 rad on the knee
    assert np.allclose(q[:, 2], np.roll(q[:, 0], -500), atol=3e-3)
    assert np.allclose(q[:, 3], np.roll(q[:, 1], -500), atol=3e-3)
    assert not np.allclose(q[:, 3], np.roll(q[:, 1], -501), atol=3e-3)
    # knee flexion stays within the robot's limits: no hyperextension demanded beyond
    # the knee limit's slack, swing flexion below 1.2 rad
    assert q[:, 1].min() > -0.05 and q[:, 1].max() < 1.2


def test_pendulum_estimate_is_eq21_with_the_corrected_ratio():
    # docs/paper.md erratum 7: omega_human sqrt(l_human / l_robot) with omega_human 5.370 rad/s,
    # l_human 0.86 m (1.76 m x 0.49, rounded as in the paper), l_robot 0.4 m
    expected = 5.370 * math.sqrt(0.86 / 0.4)
    assert sim.PENDULUM_OMEGA == pytest.approx(expected, abs=5e-4)
    assert sim.Sim(model=MODEL, log=False).summary()["omega_pendulum_rad_s"] == sim.PENDULUM_OMEGA


_FLOAT_OPTIONS = ("omega0", "K", "r0", "hip_range", "y_m_hip", "y_m_knee", "kp_hip", "kp_knee", "kd", "phase_coupling",
                  "phase_error_max", "level_gain", "level_offset_max",
                  "tau_max",
                  "refractory_s", "startup_duration", "startup_knee_lift", "startup_timeout",
                  "init_hip", "init_knee", "init_noise", "torso_mass", "torso_inertia", "boom_stiffness",
                  "boom_damping", "thigh_com",
                  "foot_radius", "friction", "scale", "dt", "fall_hip_height")
_EXTREMES = st.sampled_from([0.0, -1.0, 1e-9, 1e-4, 0.02, 0.099, 0.5, 2.0, 7.0, 100.0, 1e9, 1e30,
                             -1e30, float("nan"), float("inf")])


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(opts=st.dictionaries(st.sampled_from(_FLOAT_OPTIONS), _EXTREMES | st.floats(-10, 10),
                            min_size=1, max_size=4),
       iterations=st.tuples(st.integers(-2, 20), st.integers(-2, 20)))
def test_random_options_never_crash_the_process(opts, iterations):
    # Box2D aborts the process on degenerate shapes or inertias (a too small or too large
    # scale, a foot as wide as the shank): such values must be refused first
    try:
        s = sim.Sim(model=MODEL, log=False, velocity_iterations=max(iterations[0], 0),
                    position_iterations=max(iterations[1], 0), **opts)
        s.step(50)  # ticks, not seconds: a valid but tiny dt must not make this slow
    except (ValueError, sim.SimError):  # refused, or the controller stopped on a bad number
        return
    assert s.summary()["duration_s"] >= 0.0


def test_penalty_ground_is_deterministic_and_stands_on_a_shallow_sink():
    # --contact penalty (sim_box2d/README.md): spring-damper ground. Same inputs, same log bit
    # for bit; while the start-up move stands on one foot (first 0.4 s) that foot sinks by
    # the weight over k (m g / k = 0.96 mm at k = 2e4 N/m), never more than a few mm
    a = _walk(3.0, contact="penalty")
    b = _walk(3.0, contact="penalty")
    assert a.summary["params"]["contact"] == "penalty"
    assert a.summary["params"]["substeps"] == 8  # the automatic choice for penalty
    for col in sim.LOG_COLUMNS:
        assert np.array_equal(a.log[col], b.log[col]), col
    assert not a.summary["fell"], a.summary["fall_reason"]
    k = a.summary["params"]["contact_k_N_per_m"]
    m = a.summary["params"]["total_mass_kg"]
    early = (a.log["t_s"] > 0.01) & (a.log["t_s"] < 0.4)
    sink_l, sink_r = (0.01 - a.log[c][early] for c in ("foot_ly_m", "foot_ry_m"))
    assert max(sink_l.max(), sink_r.max()) < 0.003
    single = np.concatenate([sink_l[sink_r < 0.0], sink_r[sink_l < 0.0]])
    assert len(single) > 100  # the start-up move lifts one foot for > 0.1 s
    assert np.median(single) == pytest.approx(m * 9.81 / k, rel=0.1)


@pytest.mark.parametrize("option", ["omega0", "K", "kp_hip", "tau_max", "friction", "dt",
                                    "init_noise", "fall_hip_height", "contact_k", "init_knee"])
def test_nan_option_is_refused_in_c_naming_it(option):
    # one rule per limit: Python passes the value, its owner in C (the sim's table, the robot
    # or libcpg) refuses it with a message naming the field
    with pytest.raises(ValueError, match=option):
        sim.Sim(model=MODEL, log=False, **{option: float("nan")})


@pytest.mark.source_tree
def test_every_output_is_documented():
    # docs/sim_outputs.md names every summary key (model and params included) and every
    # log column (joint columns as q_<joint>_rad etc.), each in backquotes
    doc = (ROOT / "docs" / "sim_outputs.md").read_text()
    s = sim.Sim(model=MODEL, log=False).summary()
    keys = list(s) + list(s["model"]) + list(s["params"])
    missing = [k for k in keys if "`%s`" % k not in doc]
    assert not missing
    joint = re.compile(r"(lhip|lknee|rhip|rknee)")
    cols = [c for c in sim.LOG_COLUMNS
            if "`%s`" % c not in doc and "`%s`" % joint.sub("<joint>", c) not in doc]
    assert not cols


# --- robustness inputs (docs/sim_outputs.md "Disturbances and variations") ---------------

def test_posture_perturbation_is_the_true_posture():
    # the joint readings at t = 0 equal the perturbed angles (Box2D's reference angles are 0)
    s = sim.Sim(model=MODEL, log=False, init_hip=0.1, init_knee=0.2)
    assert np.allclose(s.state()["q"], [0.1, 0.2, 0.1, 0.2], atol=1e-6)
    s = sim.Sim(model=MODEL, log=False, seed=11, init_noise=0.05)
    p = s.summary()["init_posture_rad"]
    assert 0.0 < abs(p["hip"]) <= 0.05 and 0.0 <= p["knee"] <= 0.05
    assert np.allclose(s.state()["q"], [p["hip"], p["knee"]] * 2, atol=1e-6)


def test_encoder_offset_is_read_not_built():
    # a calibration error leaves the robot alone (true angles 0) and is reported as given
    s = sim.Sim(model=MODEL, log=False, encoder_offset=(0.01, -0.02))
    assert np.array_equal(s.state()["q"], np.zeros(4))
    assert s.summary()["params"]["encoder_offset_rad"] == [0.01, -0.02, 0.01, -0.02]
    s = sim.Sim(model=MODEL, log=False, encoder_offset=[0.0, 0.0, 0.003, 0.0])
    assert s.summary()["params"]["encoder_offset_rad"] == [0.0, 0.0, 0.003, 0.0]
    with pytest.raises(ValueError, match="encoder_offset"):
        sim.Sim(model=MODEL, log=False, encoder_offset=(0.1, 0.2, 0.3))


def test_push_is_applied_and_recorded():
    # a forward push at a phase: the summary says when, at which phase of which leg, and the
    # hip speed jumps forward by about impulse / total mass in that tick
    w = _walk(6.0, push_impulse=0.4, push_time=4.0, push_phase=2.0, push_leg="right")
    p = w.summary["push"]
    assert p["applied"] and p["t_s"] >= 4.0
    assert 2.0 <= p["leg_phase_rad"] < 2.2
    i = int(round(p["t_s"] / 0.001))
    jump = w.log["hip_vx_m_s"][i + 1] - w.log["hip_vx_m_s"][i]
    assert jump > 0.5 * 0.4 / w.summary["params"]["total_mass_kg"]
    assert _walk(1.0).summary["push"] is None


def test_terrain_and_faults_are_recorded():
    w = _walk(4.0, slope=-2.0, terrain_at=0.2, contact_chatter=5.0, sensor_seed=3)
    assert w.summary["terrain"]["reached_s"] > 0.0
    assert len(w.summary["contact_faults"]["chatter_times_s"]) > 0
    same = _walk(4.0, slope=-2.0, terrain_at=0.2, contact_chatter=5.0, sensor_seed=3)
    assert same.summary["contact_faults"] == w.summary["contact_faults"]  # seeded


def test_leg_scale_gives_the_scaled_pendulum_estimate():
    s = sim.Sim(model=MODEL, log=False, leg_scale=1.44).summary()
    assert s["omega_pendulum_rad_s"] == pytest.approx(sim.PENDULUM_OMEGA / 1.2, rel=1e-6)
    assert s["params"]["lengths_m"][0] == pytest.approx(0.288)


@pytest.mark.parametrize("option, value, key", [
    ("push_impulse", 6.0, "push_impulse_Ns"), ("push_impulse", float("nan"), "push_impulse_Ns"),
    ("slope", 30.0, "slope_deg"), ("step_height", -0.2, "step_height_m"),
    ("rough_height", 0.08, "rough_height_m"), ("angle_noise", -1.0, "angle_noise_rad"),
    ("velocity_noise", float("inf"), "velocity_noise_rad_s"), ("contact_miss", 2.0, "contact_miss"),
    ("leg_scale", 0.1, "leg_scale"), ("mass_scale", 100.0, "mass_scale"),
    ("encoder_offset", (1.0, 0.0), "encoder_offset_rad")])
def test_out_of_range_disturbance_is_named(option, value, key):
    with pytest.raises(ValueError, match=key):
        sim.Sim(model=MODEL, log=False, **{option: value})


def test_push_leg_choice_is_checked():
    with pytest.raises(ValueError, match="push_leg"):
        sim.Sim(model=MODEL, log=False, push_leg="middle")
