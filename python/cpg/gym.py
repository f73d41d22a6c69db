# SPDX-License-Identifier: Apache-2.0
"""A Gymnasium environment of the Box2D biped: ``LibcpgBiped-v0`` (optional extra
``gymnasium``: ``pip install './python[gymnasium]'``).

    >>> import gymnasium, cpg.gym  # importing cpg.gym registers the environment
    >>> env = gymnasium.make("LibcpgBiped-v0", action_mode="residual")
    >>> obs, info = env.reset(seed=0)

The plant is cpg.sim (sim_box2d, the 5-link biped of Nakanishi et al. 2004, Table I, at
1 kHz); one environment step is ``ticks_per_step`` ticks (default 20: 50 steps per
simulated second, as BipedalWalker-v3).

**Actions** (``action_mode``), normalised to [-1, 1]:

- ``"torque"``: 4 joint torques tau_max x a (L hip, L knee, R hip, R knee, robot convention:
  a positive torque drives q up; tau_max 3 N m) [N m], held for the step; the CPG does not
  run.
- ``"residual"``: libcpg's CPG controller runs at 1 kHz and residual_max x a (default
  residual_max = tau_max) [N m] adds to its torques (the sum is clamped to tau_max).
  With ``modulate=True`` 4 more values in [-1, 1] modulate the pattern at the start of each
  step: the frequency estimate omega_hat x (1 + 0.02 a) (eq (19) keeps adapting it), the
  amplitude r0 = nominal x (1 + 0.3 a), the hip and knee offsets y_m = nominal + 0.1 a [rad].
  The zero action walks exactly as the plain CPG (tests/python/test_gym.py).

**Observation** (float32, 15 values, clipped to the bounds of ``observation_space``):
OBS_NAMES / OBS_UNITS / OBS_LOW / OBS_HIGH below: joint angles [rad] (hip +-2.05, knee
-0.05..2.65: the joint limits and Box2D's slack), joint rates [rad/s] (+-50), foot contacts
L, R (0 / 1), torso (hip) height above the ground under it [m] (-1..2), torso velocity
forward and up [m/s] (+-10), the left hip oscillator's CPG phase [rad] (0..2 pi) and the
CPG frequency estimate omega_hat [rad/s] (0..50). In torque mode the CPG's two values stay
at their initial values. The contacts are the raw, true ones (no sensor faults); at reset
they read 0 (Box2D finds contacts in its first step, as the sim's own controller sees it).

**Reward** per step: ``progress_weight`` (10 /m) x forward hip travel [m] -
``energy_weight`` (1 /J) x actuator energy sum |tau qd| dt [J] - ``fall_penalty`` (10) on
a fall. **Termination**: the sim's fall test (hip below 0.25 m, a non-foot shape on the
ground). **Truncation**: ``max_episode_s`` (20 s) of simulated time.

**Randomisation** (``randomize``: {name: (low, high)}, drawn at each reset from the seeded
generator): ``push_impulse`` [N s] at ``push_time`` [s] (the robustness benchmark's push),
``slope`` [deg], ``step_height`` [m], ``rough_height`` [m] (with a drawn terrain seed),
``init_noise`` [rad] (the true standing posture, drawn seed). ``sim_options`` passes any
other cpg.sim.Sim keyword; ``reset(options=...)`` overrides both for one episode.
``reset(seed=...)`` is deterministic.

``render_mode`` ``"rgb_array"``: a stick figure (numpy, no display) of 300 x 400 pixels
following the hip; ``"human"``: the same image in a matplotlib window.
"""
from __future__ import annotations

import math
from typing import Any, Dict, Optional, Tuple

import numpy as np

from cpg._optional import require

gymnasium = require("gymnasium", "cpg.gym", extra="gymnasium")
spaces = require("gymnasium.spaces", "cpg.gym", "gymnasium", extra="gymnasium")

from cpg import sim  # noqa: E402

__all__ = ["LibcpgBipedEnv", "ENV_ID", "OBS_NAMES", "OBS_UNITS", "OBS_LOW", "OBS_HIGH",
           "RANDOMIZABLE", "register"]

ENV_ID = "LibcpgBiped-v0"
OBS_NAMES = ("q_lhip", "q_lknee", "q_rhip", "q_rknee", "qd_lhip", "qd_lknee", "qd_rhip",
             "qd_rknee", "contact_l", "contact_r", "torso_height", "torso_vx", "torso_vy",
             "cpg_phase_l", "omega_hat")
OBS_UNITS = ("rad",) * 4 + ("rad/s",) * 4 + ("-",) * 2 + ("m", "m/s", "m/s", "rad", "rad/s")
OBS_LOW = np.array([-2.05, -0.05, -2.05, -0.05] + [-50.0] * 4 + [0.0, 0.0, -1.0, -10.0, -10.0,
                                                                  0.0, 0.0], dtype=np.float32)
OBS_HIGH = np.array([2.05, 2.65, 2.05, 2.65] + [50.0] * 4 + [1.0, 1.0, 2.0, 10.0, 10.0,
                                                             2.0 * math.pi, 50.0],
                    dtype=np.float32)
#: What ``randomize`` may draw (cpg.sim.Sim keywords).
RANDOMIZABLE = ("push_impulse", "push_time", "slope", "step_height", "rough_height",
                "init_noise")
_OMEGA_STEP = 0.02  # modulation: relative omega_hat change per step at |a| = 1 [-]
_R_RANGE = 0.3      # relative r0 range [-]
_YM_RANGE = 0.1     # offset range [rad]
_OMEGA_LIMITS = (2.0, 20.0)  # modulated omega_hat kept within [rad/s]
_W, _H, _PX_PER_M = 400, 300, 500.0


class LibcpgBipedEnv(gymnasium.Env):  # type: ignore[misc]
    """The biped as a Gymnasium environment; see the module docstring."""

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 50}

    def __init__(self, action_mode: str = "residual", modulate: bool = False,
                 ticks_per_step: int = 20, max_episode_s: float = 20.0,
                 residual_max: Optional[float] = None, progress_weight: float = 10.0,
                 energy_weight: float = 1.0, fall_penalty: float = 10.0,
                 randomize: Optional[Dict[str, Tuple[float, float]]] = None,
                 sim_options: Optional[Dict[str, Any]] = None, model: Any = None,
                 render_mode: Optional[str] = None) -> None:
        if action_mode not in ("torque", "residual"):
            raise ValueError("action_mode must be 'torque' or 'residual', got %r" % (action_mode,))
        if modulate and action_mode != "residual":
            raise ValueError("modulate needs action_mode 'residual' (the CPG must run)")
        if not (isinstance(ticks_per_step, (int, np.integer)) and 1 <= ticks_per_step <= 1000):
            raise ValueError("ticks_per_step must be an integer in 1..1000, got %r"
                             % (ticks_per_step,))
        for name, v in (("max_episode_s", max_episode_s), ("progress_weight", progress_weight),
                        ("energy_weight", energy_weight), ("fall_penalty", fall_penalty)):
            if not (math.isfinite(float(v)) and float(v) >= 0.0):
                raise ValueError("%s must be finite and >= 0, got %r" % (name, v))
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError("render_mode must be one of %s or None, got %r"
                             % (self.metadata["render_modes"], render_mode))
        self.randomize = dict(randomize or {})
        for k, r in self.randomize.items():
            if k not in RANDOMIZABLE:
                raise ValueError("randomize: %r is not one of %s" % (k, list(RANDOMIZABLE)))
            lo, hi = (float(x) for x in r)
            if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
                raise ValueError("randomize[%r] must be (low, high), finite, low <= high" % k)
        self.action_mode = action_mode
        self.modulate = bool(modulate)
        self.ticks_per_step = int(ticks_per_step)
        self.max_episode_s = float(max_episode_s)
        self.progress_weight = float(progress_weight)
        self.energy_weight = float(energy_weight)
        self.fall_penalty = float(fall_penalty)
        self.sim_options = dict(sim_options or {})
        self.model = model if model is not None else sim.default_model()
        self.render_mode = render_mode
        self._sim = sim.Sim(model=self.model, log=False, **self.sim_options)
        self.tau_max = float(self._sim.summary()["params"]["tau_max_Nm"])
        self.residual_max = self.tau_max if residual_max is None else float(residual_max)
        if not (math.isfinite(self.residual_max) and self.residual_max > 0.0):
            raise ValueError("residual_max must be finite and > 0 N m, got %r" % (residual_max,))
        # normalised: torques are tau_max (torque) or residual_max (residual) x the action
        self.action_scale = self.tau_max if action_mode == "torque" else self.residual_max
        n = 8 if self.modulate else 4
        self.action_space = spaces.Box(-1.0, 1.0, (n,), np.float32)
        self.observation_space = spaces.Box(OBS_LOW, OBS_HIGH, (len(OBS_NAMES),), np.float32)
        self._episode: Dict[str, Any] = dict(self.sim_options)  # what self._sim was built with
        self._state: Dict[str, Any] = {}
        self._fig = None

    # -- episodes --

    def _episode_options(self, options: Optional[Dict[str, Any]]) -> Dict[str, Any]:
        opts = dict(self.sim_options)
        rng = self.np_random
        for k, (lo, hi) in self.randomize.items():
            opts[k] = float(rng.uniform(lo, hi))
        if "rough_height" in self.randomize:
            opts["terrain_seed"] = int(rng.integers(1, 2**31 - 1))
        if "init_noise" in self.randomize:
            opts["seed"] = int(rng.integers(1, 2**31 - 1))
        if ("slope" in opts or "step_height" in opts or "rough_height" in opts) \
                and "terrain_at" not in opts:
            opts["terrain_at"] = 0.3
        opts.update(options or {})
        return opts

    def reset(self, *, seed: Optional[int] = None,
              options: Optional[Dict[str, Any]] = None) -> Tuple[np.ndarray, Dict[str, Any]]:
        super().reset(seed=seed)
        opts = self._episode_options(options)
        if opts == self._episode:
            self._sim.reset()  # the same settings: a new sim's state without rebuilding it
        else:
            self._sim = sim.Sim(model=self.model, log=False, **opts)
        self._episode = opts
        self._nominal = self._sim.pattern_params()
        self._state = self._sim.full_state()
        if self.render_mode == "human":
            self.render()
        return self._obs(), self._info()

    def step(self, action: Any) -> Tuple[np.ndarray, float, bool, bool, Dict[str, Any]]:
        a = np.asarray(action, dtype=np.float64).ravel()
        if a.shape != self.action_space.shape or not np.all(np.isfinite(a)):
            raise ValueError("action must be %d finite values, got %r"
                             % (self.action_space.shape[0], action))
        a = np.clip(a, -1.0, 1.0)
        tau = a[:4] * self.action_scale  # [N m]
        before = self._state
        if self.action_mode == "torque":
            self._sim.step_torques(tau, self.ticks_per_step)
        else:
            if self.modulate:
                w = min(max(before["omega_hat"] * (1.0 + _OMEGA_STEP * a[4]), _OMEGA_LIMITS[0]),
                        _OMEGA_LIMITS[1]) if a[4] != 0.0 else before["omega_hat"]
                self._sim.modulate(w, self._nominal["r0"] * (1.0 + _R_RANGE * a[5]),
                                   self._nominal["y_m_hip"] + _YM_RANGE * a[6],
                                   self._nominal["y_m_knee"] + _YM_RANGE * a[7])
            self._sim.step_residual(tau, self.ticks_per_step)
        st = self._sim.full_state()
        self._state = st
        progress = st["body"][0, 0] - before["body"][0, 0]
        energy = st["energy"] - before["energy"]
        terminated = bool(st["fell"])
        reward = self.progress_weight * progress - self.energy_weight * energy
        if terminated:
            reward -= self.fall_penalty
        truncated = (not terminated) and st["t"] >= self.max_episode_s - 1e-9
        if self.render_mode == "human":
            self.render()
        info = self._info()
        info.update(progress_m=float(progress), energy_J=float(energy))
        return self._obs(), float(reward), terminated, bool(truncated), info

    def _obs(self) -> np.ndarray:
        st = self._state
        o = np.empty(len(OBS_NAMES), dtype=np.float64)
        o[0:4] = st["q"]
        o[4:8] = st["qd"]
        o[8:10] = st["contact"]
        o[10] = st["hip_height"]
        o[11:13] = st["body"][0, 3:5]
        o[13] = st["phi"][0]
        o[14] = st["omega_hat"]
        return np.clip(o, OBS_LOW, OBS_HIGH).astype(np.float32)

    def _info(self) -> Dict[str, Any]:
        st = self._state
        return {"t_s": float(st["t"]), "hip_x_m": float(st["body"][0, 0]),
                "fell": bool(st["fell"]), "cpg_ticks": int(st["cpg_ticks"])}

    @property
    def sim(self) -> "sim.Sim":
        """The episode's cpg.sim.Sim (its summary, state, pushes)."""
        return self._sim

    # -- rendering --

    def render(self) -> Optional[np.ndarray]:
        if self.render_mode is None:
            gymnasium.logger.warn("render() without a render_mode: pass render_mode='rgb_array'")
            return None
        img = self._draw()
        if self.render_mode == "rgb_array":
            return img
        plt = require("matplotlib.pyplot", "render_mode 'human'", "matplotlib")
        if self._fig is None:
            plt.ion()
            self._fig, ax = plt.subplots()
            self._im = ax.imshow(img)
            ax.set_axis_off()
        else:
            self._im.set_data(img)
        self._fig.canvas.draw_idle()
        plt.pause(1.0 / self.metadata["render_fps"])
        return None

    def _draw(self) -> np.ndarray:
        """Stick figure on a white canvas, the camera on the hip: ground (grey), torso and
        left leg (blue), right leg (red), feet (black)."""
        img = np.full((_H, _W, 3), 255, dtype=np.uint8)
        st = self._state
        cx = st["body"][0, 0]
        y0 = -0.05  # world y at the image bottom [m]

        def px(x: float, y: float) -> Tuple[float, float]:
            return (_W / 2 + (x - cx) * _PX_PER_M, _H - (y - y0) * _PX_PER_M)

        xs = cx + (np.arange(0, _W + 1, 8) - _W / 2) / _PX_PER_M
        gy = self._sim.ground_height(xs)
        for i in range(len(xs) - 1):
            _line(img, px(xs[i], gy[i]), px(xs[i + 1], gy[i + 1]), 3, (120, 120, 120))
        b = st["body"]
        hip = (b[0, 0], b[0, 1])
        for leg, colour in ((0, (40, 90, 220)), (1, (220, 50, 40))):
            knee = (b[2 + 2 * leg, 0], b[2 + 2 * leg, 1])
            foot = (st["foot"][2 * leg], st["foot"][2 * leg + 1])
            _line(img, px(*hip), px(*knee), 4, colour)
            _line(img, px(*knee), px(*foot), 3, colour)
            _disc(img, px(*foot), 0.01 * _PX_PER_M, (0, 0, 0))
        _line(img, px(hip[0] - 0.02, hip[1]), px(hip[0] + 0.02, hip[1]), 6, (40, 90, 220))
        return img

    def close(self) -> None:
        if self._fig is not None:
            plt = require("matplotlib.pyplot", "render_mode 'human'", "matplotlib")
            plt.close(self._fig)
            self._fig = None


def _disc(img: np.ndarray, c: Tuple[float, float], r: float, colour: Tuple[int, int, int]) -> None:
    x0, x1 = int(max(c[0] - r, 0)), int(min(c[0] + r + 1, img.shape[1]))
    y0, y1 = int(max(c[1] - r, 0)), int(min(c[1] + r + 1, img.shape[0]))
    if x0 >= x1 or y0 >= y1:
        return
    yy, xx = np.mgrid[y0:y1, x0:x1]
    img[y0:y1, x0:x1][(xx - c[0]) ** 2 + (yy - c[1]) ** 2 <= r * r] = colour


def _line(img: np.ndarray, a: Tuple[float, float], b: Tuple[float, float], width: float,
          colour: Tuple[int, int, int]) -> None:
    """A thick segment: discs stamped along it (every pixel)."""
    n = int(max(abs(b[0] - a[0]), abs(b[1] - a[1]))) + 1
    if n > 4 * (img.shape[0] + img.shape[1]):
        return  # far off the canvas
    for t in np.linspace(0.0, 1.0, n + 1):
        _disc(img, (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])), width / 2, colour)


def register() -> None:
    """Register LibcpgBiped-v0 with Gymnasium (done on import of cpg.gym)."""
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point="cpg.gym:LibcpgBipedEnv")


register()
