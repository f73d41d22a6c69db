# SPDX-License-Identifier: Apache-2.0
"""cpg.gym: LibcpgBiped-v0 passes Gymnasium's env_checker in every action mode; the
zero-action residual episode is the plain CPG walk bit for bit; reset(seed) is
deterministic; randomisation reaches the sim; rewards, termination and truncation follow
their definitions; bad input is a ValueError. Skipped only where gymnasium is absent."""
from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

sim = pytest.importorskip("cpg.sim", reason="cpg._sim not built (needs libbox2d-dev)")
gymnasium = pytest.importorskip("gymnasium", reason="the gymnasium extra is not installed")
import cpg.gym  # noqa: E402
from gymnasium.utils.env_checker import check_env  # noqa: E402

TICKS = 20


@pytest.mark.parametrize("mode,modulate", [("residual", False), ("residual", True),
                                           ("torque", False)])
def test_check_env(mode, modulate):
    env = gymnasium.make("LibcpgBiped-v0", action_mode=mode, modulate=modulate,
                         render_mode="rgb_array")
    check_env(env.unwrapped)
    assert env.observation_space.shape == (len(cpg.gym.OBS_NAMES),)
    assert len(cpg.gym.OBS_UNITS) == len(cpg.gym.OBS_NAMES)
    env.close()


@pytest.mark.parametrize("modulate", [False, True])
def test_zero_residual_episode_is_the_plain_cpg_walk(modulate):
    env = cpg.gym.LibcpgBipedEnv(action_mode="residual", modulate=modulate)
    env.reset(seed=0)
    plain = sim.Sim(log=False)
    zero = np.zeros(env.action_space.shape)
    for _ in range(250):  # 5 s: start-up and 10+ CPG steps
        env.step(zero)
        plain.step(TICKS)
        a, b = env.sim.full_state(), plain.full_state()
        assert np.array_equal(a["body"], b["body"])
        assert np.array_equal(a["torque"], b["torque"])
        assert a["omega_hat"] == b["omega_hat"]
    assert plain.summary()["steps"] >= 8
    assert env.sim.summary()["omega_per_step_rad_s"] == plain.summary()["omega_per_step_rad_s"]


def test_reset_seed_is_deterministic_and_randomisation_reaches_the_sim():
    rnd = {"push_impulse": (-1.0, 1.0), "push_time": (2.0, 3.0), "slope": (-3.0, 3.0),
           "init_noise": (0.0, 0.02)}
    env = cpg.gym.LibcpgBipedEnv(randomize=rnd)
    rng = np.random.default_rng(5)
    acts = rng.uniform(-0.2, 0.2, (60, 4))

    def episode(seed):
        obs, _ = env.reset(seed=seed)
        out = [obs]
        for a in acts:
            out.append(env.step(a)[0])
        return np.array(out), dict(env.sim.summary()["params"])

    o1, p1 = episode(11)
    o2, p2 = episode(11)
    o3, p3 = episode(12)
    assert np.array_equal(o1, o2) and p1 == p2
    assert not np.array_equal(o1, o3)
    for k in rnd:
        lo, hi = rnd[k]
        key = {"push_impulse": "push_impulse_Ns", "push_time": "push_time_s",
               "slope": "slope_deg", "init_noise": "init_noise_rad"}[k]
        assert lo <= p1[key] <= hi
        assert p1[key] != p3[key]
    # options of reset() override for one episode
    env.reset(seed=1, options={"slope": 4.0})
    assert env.sim.summary()["params"]["slope_deg"] == 4.0
    assert env.sim.ground_height([5.0])[0] == pytest.approx((5.0 - 0.3) * math.tan(
        math.radians(4.0)), rel=1e-3)


def test_reward_termination_and_truncation():
    # the reward against its definition from the sim's own state
    env = cpg.gym.LibcpgBipedEnv(max_episode_s=1.0)
    env.reset(seed=0)
    before = env.sim.full_state()
    _, r, term, trunc, info = env.step(np.zeros(4))
    after = env.sim.full_state()
    want = 10.0 * (after["body"][0, 0] - before["body"][0, 0]) - (after["energy"] - before["energy"])
    assert r == pytest.approx(want, rel=1e-12, abs=1e-15)
    n, done = 1, False
    while not done:
        _, r, term, trunc, info = env.step(np.zeros(4))
        n += 1
        done = term or trunc
    assert trunc and not term and n == 50 and info["t_s"] == pytest.approx(1.0)
    # full torque on every joint: the robot falls, the episode terminates with the penalty
    env = cpg.gym.LibcpgBipedEnv(action_mode="torque")
    env.reset(seed=0)
    for i in range(500):
        obs, r, term, trunc, info = env.step(np.array([1.0, 1.0, -1.0, 1.0]))
        assert env.observation_space.contains(obs)
        if term:
            break
    assert term and info["fell"] and r < -5.0
    assert info["cpg_ticks"] == 0  # torque mode: the CPG never ran


def test_render_rgb_array_draws_the_robot():
    env = cpg.gym.LibcpgBipedEnv(render_mode="rgb_array")
    env.reset(seed=0)
    img = env.render()
    assert img.shape == (300, 400, 3) and img.dtype == np.uint8
    blue = np.all(img == (40, 90, 220), axis=2)
    red = np.all(img == (220, 50, 40), axis=2)
    # standing: the legs on top of each other (right drawn last), the torso bar blue; the
    # figure ~0.4 m tall at 500 px/m, centred on the hip
    rows = np.where((blue | red).any(axis=1))[0]
    assert red.sum() > 100 and blue.sum() > 20
    assert 180 < rows.max() - rows.min() < 220
    cols = np.where((blue | red).any(axis=0))[0]
    assert abs(cols.mean() - 200) < 20
    # walking, the legs part: both colours span the figure's height
    for _ in range(100):
        env.step(np.zeros(4))
    img = env.render()
    blue = np.all(img == (40, 90, 220), axis=2)
    assert np.ptp(np.where(blue.any(axis=1))[0]) > 150


def test_render_human_draws_into_a_matplotlib_figure(monkeypatch):
    import matplotlib
    matplotlib.use("Agg")  # no display needed: the window is a figure on the Agg canvas
    import matplotlib.pyplot as plt
    monkeypatch.setattr(plt, "pause", lambda s: None)
    env = cpg.gym.LibcpgBipedEnv(render_mode="human")
    env.reset(seed=0)
    env.step(np.zeros(4))
    assert env.render() is None
    shown = env._im.get_array()
    assert shown.shape == (300, 400, 3) and np.array_equal(shown, env._draw())
    env.close()
    assert env._fig is None


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="action_mode"):
        cpg.gym.LibcpgBipedEnv(action_mode="position")
    with pytest.raises(ValueError, match="modulate"):
        cpg.gym.LibcpgBipedEnv(action_mode="torque", modulate=True)
    with pytest.raises(ValueError, match="randomize"):
        cpg.gym.LibcpgBipedEnv(randomize={"gravity": (0, 1)})
    with pytest.raises(ValueError, match="randomize"):
        cpg.gym.LibcpgBipedEnv(randomize={"slope": (3.0, -3.0)})
    with pytest.raises(ValueError, match="ticks_per_step"):
        cpg.gym.LibcpgBipedEnv(ticks_per_step=0)
    with pytest.raises(ValueError, match="render_mode"):
        cpg.gym.LibcpgBipedEnv(render_mode="ascii")
    env = cpg.gym.LibcpgBipedEnv()
    env.reset(seed=0)
    for bad in ([math.nan, 0, 0, 0], [0, 0, 0]):
        with pytest.raises(ValueError, match="action"):
            env.step(bad)
    with pytest.raises(ValueError, match="slope"):
        env.reset(options={"slope": 90.0})  # the sim's own range check names it


def test_cpg_imports_without_gymnasium():
    # the extra is optional: a fresh interpreter that cannot see gymnasium still imports cpg
    # and cpg.sim, and cpg.gym says what is missing
    code = ("import sys; sys.modules['gymnasium'] = None\n"
            "import cpg, cpg.sim\n"
            "try:\n    import cpg.gym\nexcept ImportError as e:\n    print('missing:', e)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    assert "missing:" in out and "gymnasium" in out
