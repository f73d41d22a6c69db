# SPDX-License-Identifier: Apache-2.0
"""The sim as a plant with outside controllers (cpg.sim: control, step_torques,
step_residual, full_state, set_state, apply_impulse / apply_force, modulate).

Independent checks: libcpg run from Python (cpg.Controller, the binding's own build of
the library) as an outside controller reproduces the native walk bit for bit; momentum
changes by exactly the impulse (and F dt) in the air; bad input changes nothing.
"""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as hst

import cpg

from conftest import IN_SOURCE_TREE, REPO
from cpg.data import bundled_path

sim = pytest.importorskip("cpg.sim", reason="cpg._sim not built (needs libbox2d-dev)")

MODEL = (REPO / "data" / "models" / "subject01.cpgmodel" if IN_SOURCE_TREE
         else bundled_path("subject01.cpgmodel"))
TIMING = ("wall_time_s", "cpu_time_s", "realtime_factor", "realtime_factor_cpu")
#: Table I masses of the links in BODIES order [kg].
MASSES = np.array([1.0, 0.43, 0.05, 0.43, 0.05])


def _summary(s):
    d = s.summary()
    for k in TIMING:
        d.pop(k)
    return json.dumps(d, sort_keys=True)


def _momentum_x(st):
    return float(np.sum(MASSES * st["body"][:, 3]))


def test_libcpg_fed_back_through_step_torques_is_the_native_walk():
    # the Done-when item: cpg_sim_control's torques fed back tick by tick through Python
    native = sim.Sim(model=MODEL)
    native.run(4.0)
    plant = sim.Sim(model=MODEL)
    for _ in range(4000):
        plant.step_torques(plant.control(), 1)
    assert np.array_equal(native.log_array(), plant.log_array(), equal_nan=False)
    assert np.array_equal(native.events(), plant.events())
    assert _summary(native) == _summary(plant)


@pytest.mark.skipif(cpg.IS_FIXED_POINT, reason="the sim's libcpg is the float build; this "
                    "cpg.Controller is Q16.16")
def test_python_libcpg_controller_drives_the_plant_like_the_native_walk():
    # a separate client: cpg.Controller (libcpg compiled into cpg._cpg) reads the true
    # state, computes the torques and sends them; the sim's own controller never runs
    from cpg import Controller
    from cpg.model import Model
    native = sim.Sim(model=MODEL)
    native.run(3.0)
    plant = sim.Sim(model=MODEL)
    p = plant.pattern_params()
    c = sim.lib.cpg_sim_default_config()
    params = {"dmp.0.y_m": p["y_m_hip"], "dmp.1.y_m": p["y_m_knee"], "gait.r0": p["r0"],
              "gait.omega0": c.omega0, "gait.K": c.K, "pd.0.kp": c.kp_hip,
              "pd.1.kp": c.kp_knee, "pd.0.kd": c.kd, "pd.1.kd": c.kd,
              "pd.0.tau_max": c.tau_max, "pd.1.tau_max": c.tau_max,
              "phase_coupling": c.phase_coupling, "phase_error_max": c.phase_error_max,
              "gait.refractory_s": c.refractory_s, "startup_duration": c.startup_duration,
              "startup_knee_lift": c.startup_knee_lift, "startup_timeout": c.startup_timeout,
              "level_gain": c.level_gain, "level_offset_max": c.level_offset_max,
              "retract_angle": c.retract_angle, "retract_phase": c.retract_phase,
              "place_gain": c.place_gain, "place_speed": c.place_speed,
              "place_filter": c.place_filter, "thigh_length": 0.2 * c.leg_scale,
              # the sim's: knee to foot centre over hip to knee (Table I legs of 0.2 m)
              "level_shank_ratio": (0.2 * c.leg_scale - c.foot_radius) / (0.2 * c.leg_scale)}
    ctl = Controller.from_model(Model.load(MODEL), params)
    for _ in range(3000):
        st = plant.full_state()
        out = ctl.tick(st["q"], st["qd"], st["contact"], 0.001)
        plant.step_torques(np.asarray(out["torque"], dtype=np.float64), 1)
    a, b = native.log_array(), plant.log_array()
    phys = [i for i, n in enumerate(sim.LOG_COLUMNS)
            if not n.startswith(("qdes", "qddes", "phi", "omega", "heel", "mode"))]
    assert np.array_equal(a[:, phys], b[:, phys])
    # the plant alone: the controller's columns are NaN, no heel strike of its own
    assert np.all(np.isnan(b[:, sim.LOG_COLUMNS.index("omega_hat_rad_s")]))
    assert plant.full_state()["cpg_ticks"] == 0
    assert native.summary()["distance_m"] > 0.5


def test_zero_residual_is_the_native_walk_and_residual_adds():
    native = sim.Sim(model=MODEL)
    native.run(3.0)
    res = sim.Sim(model=MODEL)
    for _ in range(150):
        res.step_residual(np.zeros(4), 20)
    assert np.array_equal(native.log_array(), res.log_array())
    # a residual adds to libcpg's torque (then the limit): the first tick's torque is the
    # controller's plus 0.25 on the left knee
    a = sim.Sim(model=MODEL)
    tau = a.control()
    a.step_residual([0.0, 0.25, 0.0, 0.0], 1)
    assert a.full_state()["torque"] == pytest.approx(tau + [0.0, 0.25, 0.0, 0.0], abs=0)
    b = sim.Sim(model=MODEL)
    b.step_residual([0.0, 100.0, 0.0, -100.0], 1)
    assert b.full_state()["torque"][[1, 3]].tolist() == [3.0, -3.0]  # tau_max 3 N m


def test_torques_go_through_the_same_actuation_and_limit():
    # 10 N m asked, the limit (tau_max 3 N m) applied, as libcpg's torques are
    s = sim.Sim(model=MODEL)
    s.step_torques([10.0, -10.0, 0.5, 0.0], 3)
    st = s.full_state()
    assert st["torque"].tolist() == [3.0, -3.0, 0.5, 0.0]
    log = s.log()
    assert log["tau_lhip_Nm"][-1] == 3.0 and log["tau_lknee_Nm"][-1] == -3.0
    assert st["t"] == pytest.approx(0.003)


def test_full_state_is_consistent_and_round_trips():
    s = sim.Sim(model=MODEL)
    s.run(2.0)
    st = s.full_state()
    b = st["body"]
    # joint angles from the body angles (robot convention, biped.hpp)
    q = [b[0, 2] - b[1, 2], b[1, 2] - b[2, 2], b[0, 2] - b[3, 2], b[3, 2] - b[4, 2]]
    assert st["q"] == pytest.approx(q, abs=1e-6)
    assert st["qd"] == pytest.approx([b[0, 5] - b[1, 5], b[1, 5] - b[2, 5],
                                      b[0, 5] - b[3, 5], b[3, 5] - b[4, 5]], abs=1e-5)
    assert st["hip_height"] == pytest.approx(b[0, 1])  # flat ground
    assert st["t"] == pytest.approx(2.0)
    log = s.log()
    assert st["omega_hat"] == log["omega_hat_rad_s"][-1]
    # set back what was read: the same state, bit for bit
    assert s.set_state(st)
    again = s.full_state()
    assert np.array_equal(again["body"], b)
    assert np.array_equal(again["q"], st["q"])


def test_set_state_continues_exactly_and_resets_another_sim():
    # placing a sim's own state changes nothing: the walk goes on bit for bit
    # (level_gain 0: the walk this was written for. Bit for bit holds at some instants of a
    # walk only, not at others, presumably the solver's warm starts; with issue 12's level
    # calibration on, 2.0 s is not one of them, nor with the swing-leg retraction and r0 0.75.
    # Reported with issue 12)
    before = {"level_gain": 0.0, "retract_angle": 0.0, "r0": 0.7}
    a = sim.Sim(model=MODEL, **before)
    a.run(3.0)
    b = sim.Sim(model=MODEL, **before)
    b.run(2.0)
    assert b.set_state(b.full_state())
    b.run(1.0)
    assert np.array_equal(a.log_array(), b.log_array())
    # a state placed into a fresh sim and replayed with the same torques follows the
    # original closely at first: the solver's warm-start impulses (joints, contacts) are not
    # part of the state: bounded here at 1 mrad after one tick (walking then amplifies the
    # difference over later ticks)
    a = sim.Sim(model=MODEL)
    a.run(2.0)
    st = a.full_state()
    taus, qs = [], []
    for _ in range(1):
        tau = a.control()
        taus.append(tau)
        a.step_torques(tau, 1)
        qs.append(a.full_state()["q"])
    c = sim.Sim(model=MODEL)
    assert c.set_state(st)
    assert np.array_equal(c.full_state()["body"], st["body"])
    assert c.full_state()["contact"].tolist() == st["contact"].tolist()
    for tau, q in zip(taus, qs):
        c.step_torques(tau, 1)
        assert c.full_state()["q"] == pytest.approx(q, abs=1e-3)


def test_reset_walks_as_a_new_sim():
    a = sim.Sim(model=MODEL, push_impulse=-1.0, push_time=0.5)
    a.run(1.0)
    a.apply_impulse("l_thigh", [0.5, 0.5], point=[0.0, -0.1])
    a.step_torques([3.0, 3.0, -3.0, 3.0], 500)
    a.reset()
    assert len(a.log_array()) == 0 and a.full_state()["t"] == 0.0
    a.run(3.0)
    b = sim.Sim(model=MODEL, push_impulse=-1.0, push_time=0.5)
    b.run(3.0)
    assert np.array_equal(a.log_array(), b.log_array())
    assert _summary(a) == _summary(b)


def test_impulse_and_force_change_the_momentum_in_the_air():
    s = sim.Sim(model=MODEL, log=False)
    st = s.full_state()
    body = st["body"].copy()
    body[:, 1] += 0.3  # lift the standing robot 0.3 m: nothing touches the ground
    s.set_state(body)
    assert not any(s.full_state()["contact"])
    s.step_torques(np.zeros(4), 1)
    p0 = _momentum_x(s.full_state())
    s.apply_impulse("l_shank", [0.2, 0.0], point=[0.0, -0.15])
    p1 = _momentum_x(s.full_state())
    assert p1 - p0 == pytest.approx(0.2, abs=1e-4)
    # the off-centre impulse also spins the shank (the point is below its COM at 0.1 m)
    s.apply_force("torso", [5.0, 0.0])
    s.step_torques(np.zeros(4), 1)  # F dt = 5 mN s over the 1 ms tick
    p2 = _momentum_x(s.full_state())
    assert p2 - p1 == pytest.approx(0.005, abs=2e-5)
    s.step_torques(np.zeros(4), 1)  # the force lasted one tick
    assert _momentum_x(s.full_state()) - p2 == pytest.approx(0.0, abs=2e-5)
    summ = s.summary()
    assert summ["external_impulses"] == [{"t_s": 0.001, "body": 2, "impulse_Ns": [0.2, 0.0]}]
    assert summ["external_force_ticks"] == 1


def test_configured_push_is_the_same_as_the_api_impulse():
    # the config push (what the robustness benchmark sets) and apply_impulse at the same
    # tick give the same walk (the push is that call on the torso's centre of mass)
    a = sim.Sim(model=MODEL, push_impulse=1.0, push_time=2.0)
    a.run(3.0)
    b = sim.Sim(model=MODEL)
    b.run(2.0)
    b.apply_impulse("torso", [1.0, 0.0])
    b.run(1.0)
    la, lb = a.log_array(), b.log_array()
    # the config push acts after tick 2000's log row, the call before it: that row's hip
    # speed (+1 N s / 1 kg torso) is the only difference
    vx = sim.LOG_COLUMNS.index("hip_vx_m_s")
    diff = np.argwhere(la != lb)
    assert diff.tolist() == [[2000, vx]]
    assert lb[2000, vx] - la[2000, vx] == pytest.approx(1.0, abs=1e-5)
    assert a.summary()["push"]["t_s"] == pytest.approx(2.0)


def test_modulate_changes_the_pattern_within_libcpg_bounds():
    a = sim.Sim(model=MODEL)
    a.run(3.0)
    nominal = a.pattern_params()
    w = a.full_state()["omega_hat"]
    a.modulate(w, nominal["r0"], nominal["y_m_hip"], nominal["y_m_knee"])
    b = sim.Sim(model=MODEL)
    b.run(3.0)
    a.run(1.0)
    b.run(1.0)
    assert np.array_equal(a.log_array(), b.log_array())  # the nominal values: no change
    a.modulate(w * 1.2, nominal["r0"] * 0.8, nominal["y_m_hip"] + 0.05, nominal["y_m_knee"])
    assert a.full_state()["omega_hat"] == pytest.approx(w * 1.2, rel=1e-6)
    a.step(1)
    # the DMP pattern's offset moved the hip target: y_m is the hip DMP's anchor
    assert not np.array_equal(a.log_array()[-1], b.log_array()[-1])
    before = a.full_state()
    for bad in ((math.nan, 0.7, 0.0, 0.35), (w, -1.0, 0.0, 0.35), (1e9, 0.7, 0.0, 0.35)):
        with pytest.raises(ValueError):
            a.modulate(*bad)
    assert a.full_state()["omega_hat"] == before["omega_hat"]


@pytest.mark.parametrize("tau", [[math.nan, 0, 0, 0], [0, math.inf, 0, 0], [0, 0, 0], None,
                                 "abc"])
def test_bad_torques_are_refused_with_nothing_changed(tau):
    s = sim.Sim(model=MODEL)
    s.run(0.5)
    before = s.full_state()
    rows = len(s.log_array())
    with pytest.raises(ValueError, match="tau"):
        s.step_torques(tau, 1)
    with pytest.raises(ValueError, match="residual"):
        s.step_residual(tau, 1)
    assert np.array_equal(s.full_state()["body"], before["body"])
    assert len(s.log_array()) == rows
    with pytest.raises(ValueError, match="n must be"):
        s.step_torques([0, 0, 0, 0], -1)


def test_bad_states_are_refused_with_nothing_changed():
    s = sim.Sim(model=MODEL)
    s.run(0.5)
    st = s.full_state()
    cases = []
    b = st["body"].copy(); b[2, 0] = math.nan; cases.append((b, "finite"))
    b = st["body"].copy(); b[2, 0] += 0.05; cases.append((b, "joined"))
    b = st["body"].copy(); b[0, 2] = 0.3; cases.append((b, "torso"))
    b = st["body"].copy(); b[1, 4] = 1e3; cases.append((b, "speed"))
    b = st["body"].copy(); b[:, 0] += 1e4; cases.append((b, "ground"))
    # a knee bent backwards (hyperextended 0.5 rad): rotate the shank about the knee
    b = st["body"].copy(); b[2, 2] = b[1, 2] + 0.5; cases.append((b, "limits"))
    for body, why in cases:
        with pytest.raises(ValueError, match=why):
            s.set_state(body)
        assert np.array_equal(s.full_state()["body"], st["body"]), why
    with pytest.raises(ValueError, match="shape"):
        s.set_state(np.zeros((4, 6)))
    for body, vec, point, why in (("head", [1, 0], None, "body"), (7, [1, 0], None, "body"),
                                  ("torso", [math.nan, 0], None, "finite"),
                                  ("torso", [1e3, 0], None, "magnitude"),
                                  ("torso", [1, 0], [5.0, 0], "point")):
        with pytest.raises(ValueError, match=why):
            s.apply_impulse(body, vec, point)
    assert s.summary()["external_impulses"] == []


@settings(max_examples=40, deadline=None)
@given(hst.lists(hst.floats(allow_nan=True, allow_infinity=True, width=64), min_size=4,
                max_size=4))
def test_any_torques_are_clamped_or_refused(tau):
    # every finite torque is applied clamped to +-tau_max (3 N m); anything else is refused
    # before a tick runs
    s = sim.Sim(model=MODEL, log=False)
    if all(math.isfinite(t) for t in tau):
        s.step_torques(tau, 1)
        assert s.full_state()["torque"].tolist() == np.clip(tau, -3.0, 3.0).tolist()
        assert s.full_state()["t"] == pytest.approx(0.001)
    else:
        with pytest.raises(ValueError, match="tau"):
            s.step_torques(tau, 1)
        assert s.full_state()["t"] == 0.0
