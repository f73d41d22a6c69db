"""The learned-model file (docs/model_format.md, ``libcpg-model 1``) and its
export as a C header for the firmware."""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, Union

import numpy as np

from cpg._lib import MAX_BASIS
from cpg.data import JOINTS
from cpg.learn import FitResult

MAGIC = "libcpg-model"
VERSION = 1
KERNELS = ("von_mises", "gaussian")
LEARNERS = ("rls", "batch")
_SCALAR_KEYS = ("period_s", "omega_demo", "alpha_z", "beta_z", "h")
_KEYS = ("source", "learner", "kernel", "n_basis") + _SCALAR_KEYS


@dataclass
class Model:
    """A learned pattern: per joint type (hip, knee) y_m [rad] and 2 N weights
    [rad] (human sign convention, learned at r = 1 and omega_demo)."""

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

    @property
    def omega_demo(self) -> float:
        """2 pi / period_s [rad/s]."""
        return 2.0 * math.pi / self.period_s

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
            w = np.asarray(self.weights[j], dtype=np.float64)
            if w.shape != (2 * self.n_basis,):
                raise ValueError(f"joint {j}: {w.size} weights, expected 2 N = {2 * self.n_basis}")
            if not np.all(np.isfinite(w)) or not math.isfinite(self.y_m[j]):
                raise ValueError(f"joint {j}: non-finite weight or y_m")

    # ---- text format --------------------------------------------------------
    def dumps(self) -> str:
        """The model file text (numbers in repr precision: float64 round trip)."""
        self.validate()
        lines = [f"{MAGIC} {VERSION}",
                 "# libcpg learned model (docs/model_format.md); human sign convention,",
                 "# learned at r0 = 1 and omega_demo; angles [rad]",
                 f"source {self.source}", f"learner {self.learner}",
                 f"period_s {float(self.period_s)!r}", f"omega_demo {self.omega_demo!r}",
                 f"alpha_z {float(self.alpha_z)!r}", f"beta_z {float(self.beta_z)!r}",
                 f"kernel {self.kernel}", f"n_basis {int(self.n_basis)}",
                 f"h {float(self.h)!r}"]
        for j in JOINTS:
            w = " ".join(repr(float(x)) for x in np.asarray(self.weights[j], dtype=np.float64))
            lines.append(f"joint {j} y_m {float(self.y_m[j])!r} w {w}")
        lines.append("end")
        return "\n".join(lines) + "\n"

    def save(self, path: Union[str, Path]) -> None:
        """Write the model file."""
        Path(path).write_text(self.dumps(), encoding="utf-8")

    @staticmethod
    def loads(text: str, where: str = "<model>") -> "Model":
        """Parse model file text; ValueError on any malformed or wrong-version input."""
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
        if first != f"{MAGIC} {VERSION}":
            m = re.fullmatch(rf"{MAGIC}\s+(\S+)\s*", first)
            if m:
                raise fail(1, f"unsupported model version {m.group(1)!r} "
                              f"(this reader reads version {VERSION})")
            raise fail(1, f"not a libcpg model file (first line must be '{MAGIC} {VERSION}')")
        vals: Dict[str, Any] = {}
        joints: Dict[str, Any] = {}
        ended = False
        for lineno, raw in enumerate(lines[1:], start=2):
            line = raw.rstrip("\r")
            if ended:
                if line.strip():
                    raise fail(lineno, "content after 'end'")
                continue
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            key, _, rest = line.partition(" ")
            if key == "end":
                if rest.strip():
                    raise fail(lineno, "'end' takes no value")
                ended = True
                continue
            if key == "joint":
                parts = rest.split()
                if len(parts) < 4 or parts[1] != "y_m" or parts[3] != "w":
                    raise fail(lineno, "expected 'joint <name> y_m <float> w <2N floats>'")
                name = parts[0]
                if name not in JOINTS:
                    raise fail(lineno, f"unknown joint {name!r} (expected one of {JOINTS})")
                if name in joints:
                    raise fail(lineno, f"duplicate joint {name!r}")
                y_m = num(lineno, f"joint {name} y_m", parts[2])
                w = np.array([num(lineno, f"joint {name} w", s) for s in parts[4:]])
                joints[name] = (lineno, y_m, w)
                continue
            if key not in _KEYS:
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
        for j, (lineno, _, w) in joints.items():
            if w.size != 2 * n:
                raise fail(lineno, f"joint {j}: {w.size} weights, expected 2 N = {2 * n}")
        model = Model(source=str(vals["source"]), learner=str(vals["learner"]),
                      period_s=float(vals["period_s"]),
                      alpha_z=float(vals["alpha_z"]),
                      beta_z=float(vals["beta_z"]),
                      kernel=str(vals["kernel"]), n_basis=n,
                      h=float(vals["h"]),
                      y_m={j: joints[j][1] for j in JOINTS},
                      weights={j: joints[j][2] for j in JOINTS})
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
        """Read a model file."""
        try:
            text = Path(path).read_text(encoding="utf-8")
        except OSError as e:
            raise ValueError(f"{path}: cannot read ({e.strerror})") from None
        except UnicodeDecodeError:
            raise ValueError(f"{path}: not a UTF-8 text file") from None
        return Model.loads(text, str(path))

    # ---- C header -----------------------------------------------------------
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
        if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", prefix):
            raise ValueError(f"prefix must be a C identifier, got {prefix!r}")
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
                "/// h), DMP gains and weights. Call after cpg_controller_default_def().",
                f"static inline void {prefix}_apply(cpg_controller_def *def)",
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
                "}"]
        out += ["", f"#endif /* {P}_HEADER_GUARD */", ""]
        return "\n".join(out)


def from_fit(result: FitResult) -> Model:
    """A Model from a cpg.learn.FitResult."""
    src = " ".join(str(result.demo.source).split())
    return Model(source=src, learner=result.learner, period_s=result.demo.period_s,
                 alpha_z=result.alpha_z, beta_z=result.beta_z, kernel=result.kernel,
                 n_basis=result.n_basis, h=result.h,
                 y_m={j: result.joints[j].y_m for j in JOINTS},
                 weights={j: np.asarray(result.joints[j].weights, dtype=np.float64)
                          for j in JOINTS})
