# SPDX-License-Identifier: Apache-2.0
"""Closed-loop walks of the Box2D biped (sim_box2d) from Python.

The robot is the 5-link planar biped of Nakanishi et al. 2004 (Table I) walking
on the libcpg controller tick at 1 kHz; see sim_box2d/include/cpg_sim.h. The
log comes back as numpy arrays (one row per 1 ms tick), never through files.

    >>> from cpg import sim, walks
    >>> w = sim.walk(duration=20.0, K=0.5, omega0=4.78)
    >>> walks.final_omega(w.summary["omega_per_step_rad_s"]), w.log["hip_x_m"][-1]

The sim walks a learned model (a .cpgmodel file or a cpg.model.Model); given a
demonstration CSV (``demo=``) it learns the model first with the one learner,
exactly as ``python -m cpg fit CSV`` does. The summary keys and log columns carry
their units (docs/sim_outputs.md).

Angles in rad (robot convention: hip q = torso - thigh angle, knee q = flexion),
torques in N m, times in s, frequencies in rad/s.
"""
from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, Optional, Union

import numpy as np

try:
    from cpg._sim import ffi, lib
except ImportError as exc:  # pragma: no cover - depends on the build
    # ModuleNotFoundError (an ImportError) because the part missing is the module cpg._sim
    raise ModuleNotFoundError(
        "cpg.sim is not available: the package was built without the Box2D simulator. "
        "Install Box2D's headers (Debian: sudo apt-get install libbox2d-dev), then reinstall: "
        "pip install --force-reinstall ./python", name="cpg._sim") from exc

__all__ = ["Sim", "SimError", "Walk", "walk", "BODIES", "BODY_FIELDS", "LOG_COLUMNS",
           "PENDULUM_OMEGA", "default_demo", "default_model"]

#: Pendulum estimate of the walking frequency, eq (21), docs/paper.md erratum 7 [rad/s].
PENDULUM_OMEGA: float = float(lib.cpg_sim_pendulum_omega())
LOG_COLUMNS = tuple(ffi.string(lib.cpg_sim_log_column(i)).decode() for i in range(lib.cpg_sim_log_cols()))

_CHOICES = {
    "torso": {"locked": 1, "free": 0},
    "actuation": {"motor": lib.CPG_SIM_ACT_MOTOR, "torque": lib.CPG_SIM_ACT_TORQUE},
    "contact": {"rigid": lib.CPG_SIM_CONTACT_RIGID, "penalty": lib.CPG_SIM_CONTACT_PENALTY},
    "push_leg": {"left": 0, "right": 1},
}
#: Array fields: (hip, knee) for both legs, or (L hip, L knee, R hip, R knee) [rad].
_JOINT_ARRAYS = ("encoder_offset",)
# The numeric options are the cpg_sim_config fields of the same name, read from the cdef
# (no hand-kept list), except those set through their own keyword or not at all.
_CONFIG = dict(ffi.typeof("cpg_sim_config").fields)
_NOT_NUMERIC = ("model_file", "log", "log_path", "adapt", "y_m_hip_symmetric", "torso_locked",
                "actuation", "contact", "push_leg") + _JOINT_ARRAYS
_FIELDS = tuple(k for k in _CONFIG if k not in _NOT_NUMERIC)
_INT_FIELDS = tuple(k for k in _FIELDS if _CONFIG[k].type.cname != "double")
_INT_MAX = 2**31 - 1  # the C fields are int or unsigned
_MAX_TICKS = int(lib.cpg_sim_max_ticks())  # most ticks one sim walks
_JOINT_TYPES = {"hip": 0, "knee": 1}
#: The links, in the order of ``full_state()["body"]`` (cpg_sim_body).
BODIES = ("torso", "l_thigh", "l_shank", "r_thigh", "r_shank")
#: Columns of ``full_state()["body"]``: body origin x, y [m], angle [rad], centre-of-mass
#: velocity vx, vy [m/s], angular velocity omega [rad/s] (cpg_sim_body_state).
BODY_FIELDS = ("x", "y", "angle", "vx", "vy", "omega")


def _vector(value: Any, name: str, n: int) -> np.ndarray:
    """value as n finite floats, or a ValueError naming it."""
    try:
        v = np.asarray(value, dtype=np.float64).ravel()
    except (TypeError, ValueError):
        raise ValueError("%s must be %d numbers, got %r" % (name, n, value)) from None
    if v.size != n:
        raise ValueError("%s must have %d values, got %d" % (name, n, v.size))
    if not np.all(np.isfinite(v)):
        raise ValueError("%s must be finite, got %r" % (name, v.tolist()))
    return np.ascontiguousarray(v)


def _ticks(n: Any) -> int:
    if not (isinstance(n, (int, np.integer)) and 0 <= n <= _MAX_TICKS):
        raise ValueError("n must be an integer in [0, %d] ticks, got %r" % (_MAX_TICKS, n))
    return int(n)


def _body(body: Any) -> int:
    if isinstance(body, str) and body in BODIES:
        return BODIES.index(body)
    if isinstance(body, (int, np.integer)) and not isinstance(body, bool) \
            and 0 <= body < len(BODIES):
        return int(body)
    raise ValueError("body must be one of %s or 0..4, got %r" % (list(BODIES), body))


class SimError(RuntimeError):
    """The simulator could not be created or the controller failed."""

    def __init__(self, code: int, message: str) -> None:
        super().__init__(message)
        self.code = code


def default_demo() -> Path:
    """The bundled human demonstration (data/gait, copied into the package)."""
    from cpg.data import bundled_path
    return bundled_path()


def default_model() -> Optional[Path]:
    """The sim's default model file: the simulator's own (installed, else the source
    tree's), else the copy installed with this package; None if none is there."""
    p = Path(ffi.string(lib.cpg_sim_default_model_path()).decode())
    if p.is_file():
        return p
    from cpg.data import bundled_path
    try:
        return bundled_path(p.name)
    except FileNotFoundError:
        return None


def _model_file(model: Any, demo: Any, keep: list) -> str:
    """A model file path for the C sim: the given file, a Model saved to a temporary file,
    or the demo learned by the one learner (as `python -m cpg fit`)."""
    if model is not None and demo is not None:
        raise ValueError("give demo or model, not both")
    if model is None and demo is None:
        found = default_model()
        if found is not None:
            return str(found)
        demo = default_demo()
    if model is None:
        from cpg.model import from_fit
        from cpg.select import fit_files
        try:
            model = from_fit(fit_files([demo]))
        except ValueError as exc:
            raise SimError(lib.CPG_SIM_ERR_IO, str(exc)) from None
    if isinstance(model, (str, Path)):
        return str(model)
    fd, path = tempfile.mkstemp(suffix=".cpgmodel")
    os.close(fd)
    keep.append(path)
    model.save(path)
    return path


@dataclass
class Walk:
    """Result of a walk: per-tick log columns, heel-strike events, summary."""

    log: Dict[str, np.ndarray]
    events: np.ndarray  #: (n, 4): time [s], leg (0 L, 1 R), step time [s], omega_hat after [rad/s]
    summary: Dict[str, Any]


class Sim:
    """One simulator instance. Keyword options as `sim_box2d --help` (SI units):
    omega0, K, adapt, r0, hip_range (rad, 0 = as learned), y_m_hip ('sym' or rad), y_m_knee,
    kp_hip, kp_knee, kd,
    phase_coupling (k_c [1/s], 0 = the paper's reset-only network), phase_error_max,
    level_gain, retract_angle / retract_phase (swing-leg retraction [rad], 0 = off),
    place_gain [rad s/m] (foot placement, 0 = off) / place_speed [m/s] / place_filter [s],
    tau_max, torso ('locked'|'free'), actuation ('motor'|'torque'), contact
    ('rigid'|'penalty'), substeps, contact_k, contact_c, contact_ct, seed, ...;
    paper=True starts from Table II exactly instead of the walking defaults.

    Robustness inputs (docs/sim_outputs.md): seed / init_hip / init_knee perturb the true
    standing posture; encoder_offset ((hip, knee) or 4 values [rad]) is a calibration
    error; angle_noise [rad], velocity_noise [rad/s], contact_miss, contact_chatter [1/s],
    contact_stuck, contact_stuck_s [s], sensor_seed model the sensors; push_impulse [N s],
    push_time [s], push_phase [rad], push_leg ('left'|'right'); slope [deg], step_height,
    rough_height, rough_segment, terrain_at [m], terrain_seed; leg_scale, mass_scale. A value
    out of range is a ValueError naming its summary key (e.g. push_impulse_Ns)."""

    def __init__(self, demo: Optional[Union[str, Path]] = None, model: Any = None,
                 paper: bool = False, log: bool = True, **options: Any) -> None:
        cfg = ffi.new("cpg_sim_config *")
        cfg[0] = lib.cpg_sim_paper_config() if paper else lib.cpg_sim_default_config()
        cfg.log = 1 if log else 0
        self._keep: list = []  # cffi strings referenced by cfg
        for key, value in options.items():
            if key == "adapt":
                cfg.adapt = 1 if value else 0
            elif key == "y_m_hip":
                if isinstance(value, str):
                    if value != "sym":
                        raise ValueError("y_m_hip must be a number [rad] or 'sym'")
                    cfg.y_m_hip_symmetric = 1
                else:
                    cfg.y_m_hip = float(value)
                    cfg.y_m_hip_symmetric = 0
            elif key in _CHOICES:
                if value not in _CHOICES[key]:
                    raise ValueError("%s must be one of %s" % (key, sorted(_CHOICES[key])))
                setattr(cfg, "torso_locked" if key == "torso" else key, _CHOICES[key][value])
            elif key in _JOINT_ARRAYS:
                v = np.asarray(value, dtype=float).ravel()
                if v.size not in (2, 4):
                    raise ValueError("%s must be (hip, knee) or (L hip, L knee, R hip, R knee) "
                                     "[rad], got %r" % (key, value))
                getattr(cfg, key)[0:4] = [float(x) for x in (np.tile(v, 2) if v.size == 2 else v)]
            elif key in _FIELDS:
                if key in _INT_FIELDS:
                    if not (isinstance(value, (int, np.integer)) and 0 <= value <= _INT_MAX):
                        raise ValueError("%s must be an integer in [0, %d], got %r"
                                         % (key, _INT_MAX, value))
                    setattr(cfg, key, int(value))
                else:  # the range (finite included) is checked once, in C, by its owner
                    setattr(cfg, key, float(value))
            else:
                raise TypeError("unknown option %r" % key)
        temp: list = []
        try:
            m = ffi.new("char[]", _model_file(model, demo, temp).encode())
            self._keep.append(m)
            cfg.model_file = m
            self._create(cfg)
        finally:
            for t in temp:  # the C sim has read the model at create
                os.unlink(t)

    def _create(self, cfg: Any) -> None:
        self._dt = float(cfg.dt)
        out = ffi.new("cpg_sim **")
        err = ffi.new("char[512]")
        rc = lib.cpg_sim_create(cfg, out, err, 512)
        if rc != lib.CPG_SIM_OK:
            msg = ffi.string(err).decode(errors="replace")
            if rc == lib.CPG_SIM_ERR_ARG:
                raise ValueError(msg)
            raise SimError(rc, msg)
        self._sim = ffi.gc(out[0], lib.cpg_sim_destroy)

    def reset(self) -> None:
        """Back to the state after construction (the robot standing as built, the controller
        reset, time 0, log, events and summary cleared), without reading the model or
        re-running the controller's pre-run: it then walks as a new Sim, bit for bit."""
        if lib.cpg_sim_reset(self._sim) != lib.CPG_SIM_OK:  # pragma: no cover - no streaming
            raise ValueError("reset: the log is streamed to a file")

    def run(self, seconds: float) -> bool:
        """Advance by a duration [s]. Returns False once the robot has fallen."""
        seconds = float(seconds)
        max_s = _MAX_TICKS * self._dt
        if not 0.0 <= seconds <= max_s:
            raise ValueError("seconds must be in [0, %g] s (%d ticks), got %r"
                             % (max_s, _MAX_TICKS, seconds))
        return self._advanced(lib.cpg_sim_run(self._sim, seconds))

    def step(self, n: int = 1) -> bool:
        """Advance n ticks of dt. Returns False once the robot has fallen."""
        if not (isinstance(n, (int, np.integer)) and 0 <= n <= _MAX_TICKS):
            raise ValueError("n must be an integer in [0, %d] ticks, got %r" % (_MAX_TICKS, n))
        return self._advanced(lib.cpg_sim_step(self._sim, int(n)))

    def _advanced(self, rc: int) -> bool:
        """True while walking, False once fallen; SimError on a controller error."""
        if rc == lib.CPG_SIM_ERR_ARG:
            raise ValueError("the walk would exceed %d ticks in total" % _MAX_TICKS)
        if rc == lib.CPG_SIM_ERR_CPG:
            raise SimError(rc, "controller error: %s" % self.summary().get("cpg_error"))
        return rc == lib.CPG_SIM_OK

    # -- the plant API for outside controllers (sim_box2d/include/cpg_sim.h) --

    def control(self) -> np.ndarray:
        """libcpg's torques for this tick (4) [N m], clamped to tau_max, without stepping the
        plant; the next step_torques / step_residual tick logs this controller output."""
        tau = np.zeros(4)
        rc = lib.cpg_sim_control(self._sim, ffi.cast("double *", ffi.from_buffer(tau)), 4)
        if rc == lib.CPG_SIM_ERR_CPG:
            raise SimError(rc, "controller error: %s" % self.summary().get("cpg_error"))
        return tau

    def step_torques(self, tau: Any, n: int = 1) -> bool:
        """n ticks of the plant at the joint torques tau (4: L hip, L knee, R hip, R knee,
        robot convention, held) [N m], clamped to +-tau_max, through the walk's actuation; the
        CPG does not run. Returns False once the robot has fallen."""
        t = _vector(tau, "tau", 4)
        n = _ticks(n)
        return self._advanced(lib.cpg_sim_step_torques(
            self._sim, ffi.cast("double *", ffi.from_buffer(t)), 4, n))

    def step_residual(self, residual: Any, n: int = 1) -> bool:
        """n ticks with libcpg's torques plus residual (4, held) [N m], the sum clamped to
        +-tau_max; a zero residual walks exactly as step(n)."""
        r = _vector(residual, "residual", 4)
        n = _ticks(n)
        return self._advanced(lib.cpg_sim_step_residual(
            self._sim, ffi.cast("double *", ffi.from_buffer(r)), 4, n))

    def modulate(self, omega_hat: float, r0: float, y_m_hip: float, y_m_knee: float) -> None:
        """Set the CPG's frequency estimate [rad/s], amplitude r0 [-] and offsets y_m of the
        hips and knees [rad] (as the config's y_m_hip, y_m_knee) from now on."""
        v = _vector([omega_hat, r0, y_m_hip, y_m_knee], "(omega_hat, r0, y_m_hip, y_m_knee)", 4)
        if lib.cpg_sim_modulate(self._sim, *[float(x) for x in v]) != lib.CPG_SIM_OK:
            raise ValueError("modulate: libcpg refuses omega_hat %r rad/s or r0 %r (omega_hat "
                             "within the oscillator's range, r0 >= 0)" % (v[0], v[1]))

    def pattern_params(self) -> Dict[str, float]:
        """The nominal r0 [-], y_m_hip and y_m_knee [rad] the controller was built with
        (y_m_hip resolved when 'sym')."""
        out = np.zeros(3)
        lib.cpg_sim_pattern_params(self._sim, ffi.cast("double *", ffi.from_buffer(out)), 3)
        return {"r0": float(out[0]), "y_m_hip": float(out[1]), "y_m_knee": float(out[2])}

    def full_state(self) -> Dict[str, Any]:
        """Every link (``body``: (5, 6) in BODIES x BODY_FIELDS order, SI), the joints
        (``q`` [rad], ``qd`` [rad/s]), raw foot ``contact`` (2 bool), last ``torque`` [N m],
        ``hip_height`` above the ground under it [m], ``foot`` centres (L x, L y, R x, R y)
        [m], the CPG's ``phi`` (L, R hip oscillators) [rad] and ``omega_hat`` [rad/s], the
        actuator ``energy`` so far [J], ``cpg_ticks``, ``fell`` and ``t`` [s]."""
        s = ffi.new("cpg_sim_full_state *")
        lib.cpg_sim_get_full_state(self._sim, s)
        body = np.frombuffer(ffi.buffer(s.body), dtype=np.float64).reshape(5, 6).copy()
        return {"t": s.t, "body": body, "q": np.array(list(s.q)), "qd": np.array(list(s.qd)),
                "contact": np.array([bool(s.contact[0]), bool(s.contact[1])]),
                "torque": np.array(list(s.torque)), "hip_height": s.hip_height,
                "foot": np.array(list(s.foot)), "phi": np.array(list(s.phi)),
                "omega_hat": s.omega_hat, "energy": s.energy, "cpg_ticks": s.cpg_ticks,
                "fell": bool(s.fell)}

    def set_state(self, state: Any) -> bool:
        """Place every link: ``state`` is a full_state() dict (its ``body`` is used) or a
        (5, 6) array. Time, the controller and the solver's caches are kept; the fall test
        runs on the new posture. Returns False if the placed robot has fallen. A bad state
        (not finite, links not joined, beyond the joint limits, ...) is a ValueError saying
        which, and nothing changes."""
        body = state["body"] if isinstance(state, dict) else state
        try:
            b = np.asarray(body, dtype=np.float64)
        except (TypeError, ValueError):
            raise ValueError("state body must be a (5, 6) array of numbers") from None
        if b.shape != (5, 6):
            raise ValueError("state body must have shape (5, 6) (BODIES x BODY_FIELDS), got %s"
                             % (b.shape,))
        s = ffi.new("cpg_sim_full_state *")
        for i in range(5):
            for k, f in enumerate(BODY_FIELDS):
                setattr(s.body[i], f, float(b[i, k]))
        err = ffi.new("char[512]")
        rc = lib.cpg_sim_set_full_state(self._sim, s, err, 512)
        if rc == lib.CPG_SIM_ERR_ARG:
            raise ValueError("state: " + ffi.string(err).decode(errors="replace"))
        return rc == lib.CPG_SIM_OK

    def ground_height(self, x: Any) -> np.ndarray:
        """Ground height at the positions x [m] (slope, step, rough ground as built) [m]."""
        xs = np.atleast_1d(np.asarray(x, dtype=np.float64))
        return np.array([lib.cpg_sim_ground_height(self._sim, float(v)) for v in xs])

    def _push(self, fn: Any, name: str, body: Any, v: Any, point: Any, vmax: float) -> None:
        i = _body(body)
        vec = _vector(v, name, 2)
        if np.hypot(*vec) > vmax:
            raise ValueError("%s: magnitude must be <= %g, got %r" % (name, vmax, vec.tolist()))
        p = ffi.NULL
        if point is not None:
            pt = _vector(point, "point", 2)
            if np.hypot(*pt) > 1.0:
                raise ValueError("point must be within 1 m of the body origin, got %r"
                                 % pt.tolist())
            p = ffi.new("double[2]", [float(pt[0]), float(pt[1])])
        if fn(self._sim, i, ffi.new("double[2]", [float(vec[0]), float(vec[1])]), p) \
                != lib.CPG_SIM_OK:
            raise ValueError("%s refused" % name)  # pragma: no cover - checked above

    def apply_impulse(self, body: Any, impulse: Any, point: Any = None) -> None:
        """An impulse (forward, up) [N s] on a link (a BODIES name or index) at once, at its
        centre of mass or at ``point`` (x, y) of its body frame [m]; |impulse| <= 100 N s."""
        self._push(lib.cpg_sim_apply_impulse, "impulse", body, impulse, point, 100.0)

    def apply_force(self, body: Any, force: Any, point: Any = None) -> None:
        """A force (forward, up) [N] on a link during the next tick, at its centre of mass or
        at ``point`` of its body frame [m]; |force| <= 1e4 N."""
        self._push(lib.cpg_sim_apply_force, "force", body, force, point, 1e4)

    def state(self) -> Dict[str, Any]:
        s = ffi.new("cpg_sim_state *")
        lib.cpg_sim_get_state(self._sim, s)
        return {"t": s.t, "q": np.array(list(s.q)), "qd": np.array(list(s.qd)),
                "torque": np.array(list(s.torque)), "hip_x": s.hip_x, "hip_y": s.hip_y,
                "omega_hat": s.omega_hat, "contact": (bool(s.contact[0]), bool(s.contact[1])),
                "steps": s.steps, "mode": s.mode, "fell": bool(s.fell)}

    def log_array(self) -> np.ndarray:
        """The log as a (rows, len(LOG_COLUMNS)) float64 array."""
        rows = lib.cpg_sim_log_rows(self._sim)
        buf = np.empty((rows, len(LOG_COLUMNS)), dtype=np.float64)
        if rows:
            lib.cpg_sim_log_copy(self._sim, 0, rows, ffi.cast("double *", ffi.from_buffer(buf)))
        return buf

    def log(self) -> Dict[str, np.ndarray]:
        a = self.log_array()
        return {name: a[:, i].copy() for i, name in enumerate(LOG_COLUMNS)}

    def events(self) -> np.ndarray:
        n = lib.cpg_sim_events(self._sim, ffi.NULL, 0)
        buf = np.zeros((n, 4), dtype=np.float64)
        if n:
            lib.cpg_sim_events(self._sim, ffi.cast("double *", ffi.from_buffer(buf)), n)
        return buf

    def summary(self) -> Dict[str, Any]:
        n = lib.cpg_sim_summary_json(self._sim, ffi.NULL, 0)
        buf = ffi.new("char[]", n + 1)
        lib.cpg_sim_summary_json(self._sim, buf, n + 1)
        return json.loads(ffi.string(buf).decode())

    def pattern(self, n: int = 1000) -> np.ndarray:
        """Desired angles over one limit cycle, (n, 4) [rad]: left leg phase 2 pi i / n,
        right leg pi ahead, no contacts (what perfect tracking would do)."""
        if int(n) != n or n < 1:
            raise ValueError("n must be a positive integer")
        buf = np.zeros((int(n), 4), dtype=np.float64)
        rows = lib.cpg_sim_pattern(self._sim, int(n), ffi.cast("double *", ffi.from_buffer(buf)))
        if rows != n:
            raise SimError(lib.CPG_SIM_ERR_CPG, "pattern rollout failed")
        return buf

    def weights(self, joint: str) -> np.ndarray:
        """Learned weights in use for 'hip' or 'knee' (2 n_basis) [rad]."""
        if joint not in _JOINT_TYPES:
            raise ValueError("joint must be 'hip' or 'knee', got %r" % (joint,))
        t = _JOINT_TYPES[joint]
        n = lib.cpg_sim_model_weights(self._sim, t, ffi.NULL, 0)
        buf = np.zeros(n, dtype=np.float64)
        lib.cpg_sim_model_weights(self._sim, t, ffi.cast("double *", ffi.from_buffer(buf)), n)
        return buf


def walk(duration: float = 20.0, **options: Any) -> Walk:
    """Stand still, start up and walk for `duration` [s] (stops early on a fall)."""
    s = Sim(**options)
    s.run(duration)
    return Walk(log=s.log(), events=s.events(), summary=s.summary())
