"""Reader for the gait demonstration CSV layout of data/gait/.

Layout: ``#`` comment lines (provenance, signs, events), one header row, then
comma-separated numbers. Required columns: ``hip_deg`` and ``knee_deg``
[deg], and a time base, either ``time_s`` [s] or ``percent_cycle`` [%] (then
the period comes from the caller or from the header's "Period ... = X s").
Every malformed file raises ValueError naming the file, the column and the row.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional, Union

import numpy as np

#: Fewest samples a recording may have (a 10-harmonic Fourier fit needs 21).
MIN_SAMPLES = 21
#: Largest joint angle magnitude a recording may hold [deg]: beyond a full turn it is not a
#: joint angle in degrees (radians or a corrupted cell), and it would overflow the float32 DMP.
MAX_ANGLE_DEG = 360.0
JOINTS = ("hip", "knee")

_DATA_DIR = Path(__file__).resolve().parent / "data"
CYCLE_FILE = "opensim_subject01_walk_right_cycle.csv"
TRIAL_FILE = "opensim_subject01_walk_right_trial.csv"


def bundled_path(name: str = CYCLE_FILE) -> Path:
    """Path of a bundled data file (copied from data/gait/ at install time)."""
    p = _DATA_DIR / name
    if not p.is_file():
        raise FileNotFoundError(f"bundled data file {name!r} not found in {_DATA_DIR}")
    return p


@dataclass
class Recording:
    """One gait recording: time [s], hip and knee angles [deg] (human convention)."""

    path: str
    t: np.ndarray                       # (n) [s], strictly increasing
    angles_deg: Dict[str, np.ndarray]   # joint -> (n) [deg]
    comments: List[str] = field(default_factory=list)
    percent_cycle: Optional[np.ndarray] = None  # (n) [%] if the file has it

    @property
    def is_cycle(self) -> bool:
        """True for a one-cycle file (it carries a percent_cycle column)."""
        return self.percent_cycle is not None

    @property
    def dt(self) -> float:
        """Median sample interval [s]."""
        return float(np.median(np.diff(self.t)))

    @property
    def duration(self) -> float:
        """Last minus first sample time [s]."""
        return float(self.t[-1] - self.t[0])

    def rad(self, joint: str) -> np.ndarray:
        """Angles of joint in radians (n) [rad]."""
        return np.deg2rad(self.angles_deg[joint])

    # ---- header metadata (None when the header does not state it) ---------
    def _header_number(self, pattern: str) -> Optional[float]:
        m = re.search(pattern, "\n".join(self.comments))
        return float(m.group(1)) if m else None

    @property
    def header_period_s(self) -> Optional[float]:
        """The period the header states for this file ("Period of this file = X s") [s]."""
        return self._header_number(r"[Pp]eriod of this file\s*=\s*([0-9.]+)\s*s")

    @property
    def header_grf_period_s(self) -> Optional[float]:
        """The force-plate period the header states ("GRF-based period X s") [s]."""
        return self._header_number(r"GRF-based period\s*([0-9.]+)\s*s")

    @property
    def time_offset_s(self) -> float:
        """Trial time of this file's t = 0 ("time_s = trial time - X s"), else 0 [s]."""
        v = self._header_number(r"time_s\s*=\s*trial time\s*-\s*([0-9.]+)\s*s")
        return 0.0 if v is None else v

    @property
    def heel_strikes_s(self) -> List[float]:
        """Heel-strike times the header states, in this file's time base [s]."""
        for line in self.comments:
            i = line.find("heel strikes")
            if i < 0:
                continue
            seg = re.split(r";|\(GRF|toe", line[i:])[0]
            vals = [float(v) for v in re.findall(r"(\d+\.\d+)\s*s\b", seg)]
            if vals:
                break
        else:
            return []
        return [v - self.time_offset_s for v in vals]


def _fail(path: Union[str, Path], msg: str) -> ValueError:
    return ValueError(f"{path}: {msg}")


def read_recording(path: Union[str, Path], period_s: Optional[float] = None) -> Recording:
    """Read a gait CSV. ``period_s`` [s] is needed only for a file whose time base
    is percent_cycle without time_s and whose header states no period."""
    path = Path(path)
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as e:
        raise ValueError(f"{path}: cannot read ({e.strerror})") from None
    except UnicodeDecodeError:
        raise _fail(path, "not a UTF-8 text file") from None
    comments = [ln[1:].strip() for ln in lines if ln.lstrip().startswith("#")]
    body = [(i + 1, ln) for i, ln in enumerate(lines)
            if ln.strip() and not ln.lstrip().startswith("#")]
    if not body:
        raise _fail(path, "no header row (only comments or empty)")
    header_line, header = body[0]
    names = [c.strip() for c in header.split(",")]
    if len(set(names)) != len(names):
        raise _fail(path, f"duplicate column names in header {names}")
    for required in ("hip_deg", "knee_deg"):
        if required not in names:
            raise _fail(path, f"missing column {required!r} (header line {header_line}: {names})")
    if "time_s" not in names and "percent_cycle" not in names:
        raise _fail(path, f"missing time column: need 'time_s' or 'percent_cycle' "
                          f"(header line {header_line}: {names})")
    rows = []
    for lineno, ln in body[1:]:
        cells = [c.strip() for c in ln.split(",")]
        if len(cells) != len(names):
            raise _fail(path, f"line {lineno}: {len(cells)} fields, header has {len(names)}")
        try:
            vals = [float(c) for c in cells]
        except ValueError:
            raise _fail(path, f"line {lineno}: not a number in {cells}") from None
        for name, v in zip(names, vals):
            if not math.isfinite(v):
                raise _fail(path, f"line {lineno}: column {name!r} is {v} (NaN/inf)")
        rows.append(vals)
    if len(rows) < MIN_SAMPLES:
        raise _fail(path, f"too few samples: {len(rows)} rows, need at least {MIN_SAMPLES}")
    data = np.array(rows, dtype=np.float64)
    col = {n: data[:, i] for i, n in enumerate(names)}
    rec = Recording(path=str(path), t=np.zeros(0), angles_deg={},
                    comments=comments, percent_cycle=col.get("percent_cycle"))
    if "time_s" in col:
        t = col["time_s"]
        tname = "time_s"
    else:
        p = period_s if period_s is not None else rec.header_period_s
        if p is None or not (p > 0):
            raise _fail(path, "time base is percent_cycle only: pass period_s (the header "
                              "states no 'Period of this file = X s')")
        t = col["percent_cycle"] / 100.0 * p
        tname = "percent_cycle"
    bad = np.nonzero(np.diff(t) <= 0)[0]
    if bad.size:
        i = int(bad[0])
        raise _fail(path, f"{tname} is not strictly increasing at data rows {i + 1}-{i + 2} "
                          f"({t[i]!r} then {t[i + 1]!r})")
    for name in ("hip_deg", "knee_deg"):
        out = np.nonzero(np.abs(col[name]) > MAX_ANGLE_DEG)[0]
        if out.size:
            i = int(out[0])
            raise _fail(path, f"data row {i + 1}: {name} = {col[name][i]!r} is beyond "
                              f"+-{MAX_ANGLE_DEG:g} deg")
    rec.t = t
    rec.angles_deg = {"hip": col["hip_deg"], "knee": col["knee_deg"]}
    return rec
