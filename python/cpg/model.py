# SPDX-License-Identifier: Apache-2.0
"""The learned-model file (docs/model_format.md, ``libcpg-model 2``; version 1
still read), its rollout, and its export as a C header for the firmware."""
from __future__ import annotations

import math
import re
import warnings
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, List, NamedTuple, Optional, Tuple, Union

import numpy as np

from cpg._lib import MAX_BASIS
from cpg.data import JOINTS, UNITS
from cpg.learn import FitResult

MAGIC = "libcpg-model"
VERSION = 2
VERSIONS = (1, 2)
KERNELS = ("von_mises", "gaussian")
LEARNERS = ("rls", "batch")
#: The controller's four joints and the joint type (model joint) each one plays.
CONTROLLER_JOINTS = {"left_hip": "hip", "right_hip": "hip",
                     "left_knee": "knee", "right_knee": "knee"}
#: Largest magnitude a value exported to a C header may have: Q16.16 holds +-32768
#: (minus one LSB); one acceptance for both builds [unit of the value].
Q16_MAX = 32767.0
#: Largest |weight| libcpg accepts (CPG_LWR_WEIGHT_MAX in lwr.h), both builds [rad].
WEIGHT_MAX = 256.0
_SCALAR_KEYS = ("period_s", "omega_demo", "alpha_z", "beta_z", "h")
_KEYS = ("source", "learner", "kernel", "n_basis") + _SCALAR_KEYS
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_.-]*")


class ModelWarning(UserWarning):
    """A model file that loads but lacks something (a version 1 file has no checksum)."""


def crc32_line(body: bytes) -> str:
    """The ``crc32`` record sealing body (every byte up to the line before it)."""
    return f"crc32 {zlib.crc32(body) & 0xFFFFFFFF:08x}"


def reseal(text: str) -> str:
    """text with its crc32 record recomputed (for tools that edit a model on purpose)."""
    lines = text.split("\n")
    for i, ln in enumerate(lines):
        if ln.rstrip("\r").startswith("crc32 "):
            body = ("\n".join(lines[:i]) + "\n").encode("utf-8")
            lines[i] = crc32_line(body) + ("\r" if ln.endswith("\r") else "")
            return "\n".join(lines)
    raise ValueError("no crc32 line to recompute")


class Rollout(NamedTuple):
    """A model run: t (n) [s], phase phi (n) [rad], y (n, J) [rad] in the order of joints."""

    t: np.ndarray
    phi: np.ndarray
    y: np.ndarray
    joints: List[str]


@dataclass
class Model:
    """A learned pattern: per joint y_m [rad], 2 N weights [rad] and the
    limit-cycle start state (human sign convention, learned at r = 1 and
    omega_demo). The controller uses the joints "hip" and "knee"; any other
    learned joint is kept as an extra joint."""

    source: str
    learner: str
    period_s: float         # [s]
    alpha_z: float          # [-]
    beta_z: float           # [-]
    kernel: str
    n_basis: int
    h: float                # [-] von Mises, [1/rad^2] Gaussian
    y_m: Dict[str, float]   # joint -> [rad]
    weights: Dict[str, np.ndarray] = field(default_factory=dict)  # joint -> (2 N) [rad]
    #: joint -> (y0, z0) on the limit cycle at phase 0, r = 1 [rad]; empty in a v1 file.
    start: Dict[str, Tuple[float, float]] = field(default_factory=dict)
    #: joint -> (recording column, declared unit, sign applied).
    sources: Dict[str, Tuple[str, str, int]] = field(default_factory=dict)
    n_harmonics: Optional[int] = None
    n_demonstrations: Optional[int] = None
    #: joint -> error against the recorded samples (rmse_deg, max_deg) [deg].
    errors: Dict[str, Tuple[float, float]] = field(default_factory=dict)

    @property
    def omega_demo(self) -> float:
        """2 pi / period_s [rad/s]."""
        return 2.0 * math.pi / self.period_s

    @property
    def joints(self) -> List[str]:
        """hip, knee, then the extra joints in insertion order."""
        return list(JOINTS) + [j for j in self.weights if j not in JOINTS]

    def validate(self) -> None:
        """Raise ValueError if any field is out of range."""
        if self.learner not in LEARNERS:
            raise ValueError(f"learner must be one of {LEARNERS}, got {self.learner!r}")
        if self.kernel not in KERNELS:
            raise ValueError(f"kernel must be one of {KERNELS}, got {self.kernel!r}")
        if not 2 <= self.n_basis <= MAX_BASIS:
            raise ValueError(f"n_basis must be in 2..{MAX_BASIS}, got {self.n_basis}")
        for name in ("period_s", "alpha_z", "beta_z", "h"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be finite and > 0, got {v!r}")
        if "\n" in self.source or "\r" in self.source:
            raise ValueError("source must be a single line")
        for j in JOINTS:
            if j not in self.y_m or j not in self.weights:
                raise ValueError(f"model has no joint {j!r}")
        for j in self.weights:
            if not _NAME.fullmatch(j):
                raise ValueError(f"joint name {j!r} is not an identifier")
            if j not in self.y_m:
                raise ValueError(f"joint {j}: no y_m")
            w = np.asarray(self.weights[j], dtype=np.float64)
            if w.shape != (2 * self.n_basis,):
                raise ValueError(f"joint {j}: {w.size} weights, expected 2 N = {2 * self.n_basis}")
            if not np.all(np.isfinite(w)) or not math.isfinite(self.y_m[j]):
                raise ValueError(f"joint {j}: non-finite weight or y_m")
        for j, (y0, z0) in self.start.items():
            if j not in self.weights or not (math.isfinite(y0) and math.isfinite(z0)):
                raise ValueError(f"start state of joint {j!r}: unknown joint or non-finite")
        for j, (col, unit, sign) in self.sources.items():
            if j not in self.weights or unit not in UNITS or sign not in (1, -1) \
                    or not col or any(c.isspace() for c in col):
                raise ValueError(f"joint_source of {j!r}: bad column/unit/sign "
                                 f"{(col, unit, sign)!r}")

    # ---- text format --------------------------------------------------------
    def dumps(self, version: int = VERSION) -> str:
        """The model file text (numbers in repr precision: float64 round trip).
        version 1 writes the old layout (no checksum, no extra records)."""
        self.validate()
        if version not in VERSIONS:
            raise ValueError(f"version must be one of {VERSIONS}, got {version!r}")
        lines = [f"{MAGIC} {version}",
                 "# libcpg learned model (docs/model_format.md); human sign convention,",
                 "# learned at r0 = 1 and omega_demo; angles [rad]",
                 f"source {self.source}", f"learner {self.learner}",
                 f"period_s {float(self.period_s)!r}", f"omega_demo {self.omega_demo!r}",
                 f"alpha_z {float(self.alpha_z)!r}", f"beta_z {float(self.beta_z)!r}",
                 f"kernel {self.kernel}", f"n_basis {int(self.n_basis)}",
                 f"h {float(self.h)!r}"]

        def ws(j: str) -> str:
            return " ".join(repr(float(x)) for x in np.asarray(self.weights[j], dtype=np.float64))
        for j in JOINTS:
            lines.append(f"joint {j} y_m {float(self.y_m[j])!r} w {ws(j)}")
        if version == 1:
            return "\n".join(lines + ["end"]) + "\n"
        for j in self.joints[len(JOINTS):]:
            lines.append(f"joint_extra {j} y_m {float(self.y_m[j])!r} w {ws(j)}")
        for j in self.joints:
            if j in self.sources:
                col, unit, sign = self.sources[j]
                lines.append(f"joint_source {j} {col} {unit}")
                lines.append(f"joint_sign {j} {int(sign):+d}")
        for j in self.joints:
            if j in self.start:
                y0, z0 = self.start[j]
                lines.append(f"start {j} y0 {float(y0)!r} z0 {float(z0)!r}")
        for cj, t in CONTROLLER_JOINTS.items():
            lines.append(f"controller_joint {cj} {t}")
        if self.n_harmonics is not None:
            lines.append(f"n_harmonics {int(self.n_harmonics)}")
        if self.n_demonstrations is not None:
            lines.append(f"n_demonstrations {int(self.n_demonstrations)}")
        for j in self.joints:
            if j in self.errors:
                r, mx = self.errors[j]
                lines.append(f"error {j} rmse_deg {float(r)!r} max_deg {float(mx)!r}")
        body = "\n".join(lines) + "\n"
        return body + crc32_line(body.encode("utf-8")) + "\nend\n"

    def save(self, path: Union[str, Path], version: int = VERSION) -> None:
        """Write the model file (bytes exactly as dumps(): the checksum covers them)."""
        Path(path).write_bytes(self.dumps(version).encode("utf-8"))

    @staticmethod
    def loads(text: str, where: str = "<model>") -> "Model":
        """Parse model file text; ValueError on any malformed, corrupted or
        wrong-version input. A version 1 file loads with a ModelWarning."""
        def fail(lineno: int, msg: str) -> ValueError:
            return ValueError(f"{where}: line {lineno}: {msg}")

        def num(lineno: int, key: str, s: str) -> float:
            try:
                v = float(s)
            except ValueError:
                raise fail(lineno, f"{key}: not a number: {s!r}") from None
            if not math.isfinite(v):
                raise fail(lineno, f"{key}: non-finite number {s!r}")
            return v

        lines = text.split("\n")
        first = lines[0].rstrip("\r") if lines else ""
        m = re.fullmatch(rf"{MAGIC}\s+(\S+)\s*", first)
        if m is None or m.group(1) not in ("1", "2") or first != f"{MAGIC} {m.group(1)}":
            if m:
                raise fail(1, f"unsupported model version {m.group(1)!r} "
                              f"(this reader reads versions {', '.join(map(str, VERSIONS))})")
            raise fail(1, f"not a libcpg model file (first line must be '{MAGIC} {VERSION}')")
        version = int(m.group(1))
        if version == 1:
            warnings.warn(f"{where}: model file version 1 has no checksum (integrity not "
                          "checked); re-save it to write version 2", ModelWarning, stacklevel=2)
        vals: Dict[str, Any] = {}
        joints: Dict[str, Any] = {}
        extra: Dict[str, Any] = {}
        start: Dict[str, Tuple[float, float]] = {}
        src: Dict[str, List[Any]] = {}
        errors: Dict[str, Tuple[float, float]] = {}
        ended = False
        crc_seen = False
        gap = False
        for lineno, raw in enumerate(lines[1:], start=2):
            line = raw.rstrip("\r")
            if ended:
                if line.strip():
                    raise fail(lineno, "content after 'end'")
                continue
            if not line.strip() or line.lstrip().startswith("#"):
                gap = gap or crc_seen
                continue
            key, _, rest = line.partition(" ")
            if key == "end":
                if rest.strip():
                    raise fail(lineno, "'end' takes no value")
                if version == 2 and not crc_seen:
                    raise fail(lineno, "no crc32 line before 'end' (truncated or edited file?)")
                if gap:
                    raise fail(lineno, "the crc32 line must be the line before 'end'")
                ended = True
                continue
            if crc_seen:
                raise fail(lineno, "the crc32 line must be the line before 'end'")
            if version == 2 and key == "crc32":
                body = ("\n".join(lines[:lineno - 1]) + "\n").encode("utf-8")
                want = crc32_line(body)[6:]
                if not re.fullmatch(r"[0-9a-f]{8}", rest.strip()):
                    raise fail(lineno, f"crc32 must be 8 lowercase hex digits, got {rest!r}")
                if rest.strip() != want:
                    raise fail(lineno, f"checksum mismatch: the file says {rest.strip()}, its "
                                       f"content gives {want} (corrupted or edited file)")
                crc_seen = True
                continue
            if key in ("joint", "joint_extra"):
                parts = rest.split()
                if len(parts) < 4 or parts[1] != "y_m" or parts[3] != "w":
                    raise fail(lineno, f"expected '{key} <name> y_m <float> w <2N floats>'")
                name = parts[0]
                if key == "joint" and name not in JOINTS:
                    raise fail(lineno, f"unknown joint {name!r} (expected one of {JOINTS}; "
                                       "other joints are joint_extra records)")
                if key == "joint_extra" and (name in JOINTS or not _NAME.fullmatch(name)):
                    raise fail(lineno, f"bad extra joint name {name!r}")
                if name in joints or name in extra:
                    raise fail(lineno, f"duplicate joint {name!r}")
                y_m = num(lineno, f"joint {name} y_m", parts[2])
                w = np.array([num(lineno, f"joint {name} w", s) for s in parts[4:]])
                (joints if key == "joint" else extra)[name] = (lineno, y_m, w)
                continue
            if version == 2 and key in ("start", "joint_source", "joint_sign", "error",
                                        "n_harmonics", "n_demonstrations"):
                parts = rest.split()
                if key == "start":
                    if len(parts) != 5 or parts[1] != "y0" or parts[3] != "z0":
                        raise fail(lineno, "expected 'start <joint> y0 <float> z0 <float>'")
                    start[parts[0]] = (num(lineno, "start y0", parts[2]),
                                       num(lineno, "start z0", parts[4]))
                elif key == "joint_source":
                    if len(parts) != 3:
                        raise fail(lineno, "expected 'joint_source <joint> <column> <unit>'")
                    src.setdefault(parts[0], [None, None, 1])[0:2] = parts[1:3]
                elif key == "joint_sign":
                    if len(parts) != 2 or parts[1] not in ("+1", "-1"):
                        raise fail(lineno, "expected 'joint_sign <joint> <+1|-1>'")
                    src.setdefault(parts[0], [None, None, 1])[2] = int(parts[1])
                elif key == "error":
                    if len(parts) != 5 or parts[1] != "rmse_deg" or parts[3] != "max_deg":
                        raise fail(lineno, "expected 'error <joint> rmse_deg <f> max_deg <f>'")
                    errors[parts[0]] = (num(lineno, "error rmse_deg", parts[2]),
                                        num(lineno, "error max_deg", parts[4]))
                else:
                    if key in vals:
                        raise fail(lineno, f"duplicate key {key!r}")
                    try:
                        vals[key] = int(rest.strip())
                    except ValueError:
                        raise fail(lineno, f"{key}: not an integer: {rest.strip()!r}") from None
                continue
            if key not in _KEYS:
                if version == 2:
                    continue  # forward compatible: a newer writer's record
                raise fail(lineno, f"unknown key {key!r}")
            if key in vals:
                raise fail(lineno, f"duplicate key {key!r}")
            if key == "source":
                vals[key] = rest
            elif key in ("learner", "kernel"):
                vals[key] = rest.strip()
            elif key == "n_basis":
                try:
                    vals[key] = int(rest.strip())
                except ValueError:
                    raise fail(lineno, f"n_basis: not an integer: {rest.strip()!r}") from None
            else:
                vals[key] = num(lineno, key, rest.strip())
        if not ended:
            raise ValueError(f"{where}: missing 'end' line (truncated file?)")
        missing = [k for k in _KEYS if k not in vals] + [f"joint {j}" for j in JOINTS
                                                        if j not in joints]
        if missing:
            raise ValueError(f"{where}: missing key(s): {', '.join(missing)}")
        n = int(vals["n_basis"])
        for j, (lineno, _, w) in list(joints.items()) + list(extra.items()):
            if w.size != 2 * n:
                raise fail(lineno, f"joint {j}: {w.size} weights, expected 2 N = {2 * n}")
        alljs = {**joints, **extra}
        for j, v in src.items():
            if v[0] is None:
                raise ValueError(f"{where}: joint_sign of {j!r} without joint_source")
        model = Model(source=str(vals["source"]), learner=str(vals["learner"]),
                      period_s=float(vals["period_s"]),
                      alpha_z=float(vals["alpha_z"]),
                      beta_z=float(vals["beta_z"]),
                      kernel=str(vals["kernel"]), n_basis=n,
                      h=float(vals["h"]),
                      y_m={j: v[1] for j, v in alljs.items()},
                      weights={j: v[2] for j, v in alljs.items()},
                      start=start, sources={j: (v[0], v[1], v[2]) for j, v in src.items()},
                      n_harmonics=vals.get("n_harmonics"),
                      n_demonstrations=vals.get("n_demonstrations"),
                      errors=errors)
        omega = float(vals["omega_demo"])
        if abs(omega - model.omega_demo) > 1e-9 * model.omega_demo:
            raise ValueError(f"{where}: omega_demo {omega!r} != 2 pi / period_s "
                             f"{model.omega_demo!r}")
        try:
            model.validate()
        except ValueError as e:
            raise ValueError(f"{where}: {e}") from None
        return model

    @staticmethod
    def load(path: Union[str, Path]) -> "Model":
        """Read a model file (bytes as written: the checksum covers line endings too)."""
        try:
            text = Path(path).read_bytes().decode("utf-8")
        except OSError as e:
            raise ValueError(f"{path}: cannot read ({e.strerror})") from None
        except UnicodeDecodeError:
            raise ValueError(f"{path}: not a UTF-8 text file") from None
        return Model.loads(text, str(path))

    # ---- rollout ------------------------------------------------------------
    def rollout(self, duration: float, omega: Optional[float] = None, amplitude: float = 1.0,
                y_m: Optional[Dict[str, float]] = None, dt: float = 0.001) -> Rollout:
        """Run every joint's DMP (libcpg, cpg_dmp_run) for duration [s] at omega
        [rad/s] (default omega_demo) and amplitude r [-] (1 = as learned) from the
        stored limit-cycle state at phase 0, so there is no start transient (a
        version 1 file stores none: it starts at y_m, z = 0 and settles within about
        a period). y_m overrides the offsets per joint [rad]. Returns a Rollout (y in
        radians, human sign convention)."""
        from cpg.dmp import Dmp
        from cpg.lwr import Lwr
        from cpg.osc import Oscillator
        self.validate()
        w = self.omega_demo if omega is None else float(omega)
        for name, v in (("duration", duration), ("omega", w), ("amplitude", amplitude),
                        ("dt", dt)):
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be finite and > 0, got {v!r}")
        n = int(round(float(duration) / float(dt)))
        if n < 1 or n > 100_000_000:
            raise ValueError(f"duration / dt = {n} steps, must be in 1..1e8")
        offsets = dict(self.y_m)
        for j, v in (y_m or {}).items():
            if j not in self.weights:
                raise ValueError(f"y_m: unknown joint {j!r}; joints: {self.joints}")
            offsets[j] = float(v)
        ys = []
        phi = np.zeros(0)
        for j in self.joints:
            lwr = Lwr(n_basis=self.n_basis, h=self.h, kernel=self.kernel, learn=False)
            lwr.weights = self.weights[j]
            y0, z0 = self.start.get(j, (self.y_m[j], 0.0))
            # the limit cycle scales with r about y_m (the system is linear in f)
            osc = Oscillator(omega=w, r0=amplitude, r_init=amplitude, phi0=0.0)
            dmp = Dmp(lwr, alpha_z=self.alpha_z, beta_z=self.beta_z, y_m=offsets[j],
                      y0=offsets[j] + amplitude * (y0 - self.y_m[j]), z0=amplitude * z0)
            y, _, phi = dmp.run(osc, dt, n)
            ys.append(y)
        t = dt * np.arange(1, n + 1)
        return Rollout(t, phi, np.stack(ys, axis=1), self.joints)

    # ---- C header -----------------------------------------------------------
    def check_exportable(self) -> None:
        """ValueError naming the first value a C header cannot carry in both builds:
        |x| beyond the Q16.16 range (+-32768, also far inside float's 3.4e38), or a weight
        beyond +-WEIGHT_MAX."""
        vals = [("h", self.h), ("alpha_z", self.alpha_z), ("beta_z", self.beta_z),
                ("period_s", self.period_s), ("omega_demo", self.omega_demo)]
        for j in JOINTS:
            vals.append((f"y_m {j}", self.y_m[j]))
        for name, v in vals:
            if not abs(v) <= Q16_MAX:
                raise ValueError(f"{name} = {v!r} is outside the Q16.16 range +-32768 that both "
                                 "builds accept: this model cannot be exported")
        for j in JOINTS:
            for i, x in enumerate(self.weights[j]):
                if not abs(float(x)) <= WEIGHT_MAX:
                    raise ValueError(f"weight {j}[{i}] = {float(x)!r} rad is outside "
                                     f"+-{WEIGHT_MAX:g} rad (CPG_LWR_WEIGHT_MAX), which libcpg "
                                     "accepts: this model cannot be exported")

    def c_header(self, prefix: str = "cpg_model") -> str:
        """A C99 header defining the model for the firmware.

        Macros ``<PREFIX>_N_BASIS``, ``_KERNEL``, ``_H``, ``_ALPHA_Z``, ``_BETA_Z``,
        ``_PERIOD_S``, ``_OMEGA_DEMO``, ``_Y_M_HIP``, ``_Y_M_KNEE`` (cpg_scalar
        literals through CPG_S, so the header serves both builds) and the arrays
        ``static const cpg_scalar <prefix>_w_hip[2 N]``, ``<prefix>_w_knee``,
        ready for cpg_controller_def.weights, and ``<prefix>_apply(def)``, which
        writes all of them into a cpg_controller_def (one place, not one per caller).
        """
        self.validate()
        check_prefix(prefix)
        self.check_exportable()
        P = prefix.upper()

        def lit(x: float) -> str:
            s = f"{float(x):.9g}"
            if not any(c in s for c in ".en"):
                s += ".0"
            return f"CPG_S({s})"

        kernel = "CPG_KERNEL_VON_MISES" if self.kernel == "von_mises" else "CPG_KERNEL_GAUSSIAN"
        out = [f"/// @file {prefix}.h",
               "/// Learned libcpg model, generated by `python -m cpg export-header`; do not edit.",
               f"/// Source: {self.source}",
               f"/// Learner: {self.learner}. Angles in the human sign convention [rad];",
               "/// the controller applies the robot sign. Learned at r0 = 1.",
               f"#ifndef {P}_HEADER_GUARD", f"#define {P}_HEADER_GUARD", "", '#include "cpg/cpg.h"', "",
               f"/// Kernels per joint type [-].\n#define {P}_N_BASIS {int(self.n_basis)}",
               f"/// Kernel shape (cpg_kernel).\n#define {P}_KERNEL {kernel}",
               f"/// Kernel width [-] (von Mises) or [1/rad^2] (Gaussian).\n#define {P}_H "
               f"{lit(self.h)}",
               f"/// DMP gain alpha_z [-].\n#define {P}_ALPHA_Z {lit(self.alpha_z)}",
               f"/// DMP gain beta_z [-].\n#define {P}_BETA_Z {lit(self.beta_z)}",
               f"/// Period of the demonstration [s].\n#define {P}_PERIOD_S {lit(self.period_s)}",
               f"/// 2 pi / period [rad/s].\n#define {P}_OMEGA_DEMO {lit(self.omega_demo)}"]
        for j in JOINTS:
            out.append(f"/// Offset learned with (the demonstration mean), {j} [rad].\n"
                       f"#define {P}_Y_M_{j.upper()} {lit(self.y_m[j])}")
        for j in JOINTS:
            w = np.asarray(self.weights[j], dtype=np.float64)
            out.append(f"\n/// Weights of the {j} regressor, w_k = (w[2k], w[2k+1]) "
                       f"({2 * self.n_basis}) [rad].")
            out.append(f"static const cpg_scalar {prefix}_w_{j}[2 * {P}_N_BASIS] = {{")
            for i in range(0, w.size, 4):
                out.append("    " + ", ".join(lit(x) for x in w[i:i + 4]) + ",")
            out.append("};")
        out += ["",
                "/// Writes the learned part of a controller def: kernels (n_basis, kernel,",
                "/// h), DMP gains and weights, exactly as cpg_controller_def_set_model does",
                "/// (tests/python/test_model.py compares the two byte for byte); inline",
                "/// because the values are known valid and calling set_model would link its",
                "/// checks into the firmware (+228 B of flash). Call after",
                "/// cpg_controller_default_def(). @return CPG_OK.",
                f"static inline cpg_status {prefix}_apply(cpg_controller_def *def)",
                "{",
                f"    def->lwr.n_basis = {P}_N_BASIS;",
                f"    def->lwr.kernel = {P}_KERNEL;",
                f"    def->lwr.h = {P}_H;",
                "    for (int t = 0; t < CPG_TYPE_COUNT; ++t)",
                "    {",
                f"        def->dmp[t].alpha_z = {P}_ALPHA_Z;",
                f"        def->dmp[t].beta_z = {P}_BETA_Z;",
                "    }",
                f"    def->weights[CPG_TYPE_HIP] = {prefix}_w_hip;",
                f"    def->weights[CPG_TYPE_KNEE] = {prefix}_w_knee;",
                "    return CPG_OK;",
                "}"]
        out += ["", f"#endif /* {P}_HEADER_GUARD */", ""]
        return "\n".join(out)


#: libcpg's header modules (cpg/<module>.h, include guard CPG_<MODULE>_H) and other
#: namespaces of its macros; the names the extension exports are added at run time.
_LIB_NAMESPACES = ("base", "cpg", "scalar", "osc", "lwr", "dmp", "gait", "pd", "controller",
                   "s", "api", "assert", "check", "enable", "user", "cffi", "fixed",
                   "internal", "sim", "fw")


def check_prefix(prefix: str) -> None:
    """ValueError if prefix is not a C identifier or would clash with libcpg's names."""
    if not isinstance(prefix, str) or not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", prefix):
        raise ValueError(f"prefix must be a C identifier, got {prefix!r}")
    if prefix.startswith("_") or prefix.lower() == "cpg":
        raise ValueError(f"prefix {prefix!r} is reserved (leading underscore or the library's "
                         "own 'cpg')")
    try:
        from cpg._cpg import lib
        names = {n.lower() for n in dir(lib)}
    except ImportError:  # pragma: no cover - the package always has its extension
        names = set()
    spaces = set(_LIB_NAMESPACES) | {n.split("_")[1] for n in names
                                     if n.startswith("cpg_") and len(n.split("_")) > 2}
    parts = prefix.lower().split("_")
    if parts[0] == "cpg" and len(parts) > 1 and parts[1] in spaces:
        raise ValueError(f"prefix {prefix!r} clashes with libcpg's names (cpg_{parts[1]}_*, "
                         f"CPG_{parts[1].upper()}_*): pick another, e.g. 'model_{parts[1]}'")
    mine = [prefix + s for s in ("_w_hip", "_w_knee", "_apply")]
    mine += [prefix.upper() + s for s in ("_N_BASIS", "_KERNEL", "_H", "_ALPHA_Z", "_BETA_Z",
                                          "_PERIOD_S", "_OMEGA_DEMO", "_Y_M_HIP", "_Y_M_KNEE",
                                          "_HEADER_GUARD")]
    for n in mine:
        if n.lower() in names:
            raise ValueError(f"prefix {prefix!r} would define {n}, a libcpg name")


def from_fit(result: FitResult) -> Model:
    """A Model from a cpg.learn.FitResult (the controller's hip and knee must be
    among its joints)."""
    missing = [j for j in JOINTS if j not in result.joints]
    if missing:
        raise ValueError(f"the fit has no joint(s) {missing} (joints: {list(result.joints)}); "
                         "map recording columns to hip and knee (e.g. --joint knee=<column>)")
    src = " ".join(str(result.demo.source).split())
    if len(result.demos) > 1:
        src = f"{len(result.demos)} cycles: " + src
    err = result.errors
    return Model(source=src, learner=result.learner, period_s=result.period_s,
                 alpha_z=result.alpha_z, beta_z=result.beta_z, kernel=result.kernel,
                 n_basis=result.n_basis, h=result.h,
                 y_m={j: result.joints[j].y_m for j in result.joints},
                 weights={j: np.asarray(result.joints[j].weights, dtype=np.float64)
                          for j in result.joints},
                 start={j: (result.joints[j].y0, result.joints[j].z0) for j in result.joints},
                 sources={j: result.demo.sources[j] for j in result.joints
                          if j in result.demo.sources},
                 n_harmonics=result.demo.n_harmonics, n_demonstrations=len(result.demos),
                 errors={j: (err[j].rmse_deg, err[j].max_err_deg) for j in result.joints})
