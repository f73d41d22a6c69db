"""One demonstrated gait cycle made exactly periodic: period identification,
drift removal, Fourier fit, phase 0 at heel strike, degrees -> radians.

Pipeline (PAPER.md 1.4, 1.6):
1. identify the period (cpg.period) of the recording;
2. take the window [t_start, t_start + T] (t_start = the sample nearest the
   first heel strike in the header, or the first sample);
3. remove the mismatch d = y(t_start + T) - y(t_start) (the recorded end does
   not meet the start) as a linear ramp centred on the window, so the window
   becomes periodic and the heel-strike value is the mean of both heel strikes;
4. least-squares fit of n_harmonics harmonics of period T [rad];
5. shift the series so that t = 0 is the heel strike (phase 0).
The series is then sampled at any rate (1 kHz for learning) with an analytic
derivative.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, Optional

import numpy as np

from cpg.data import JOINTS, Recording
from cpg.fourier import FourierSeries
from cpg.period import PeriodEstimate, identify_period

#: Default number of harmonics of the periodic fit [-].
N_HARMONICS = 10
#: Sample interval of the resampled demonstration [s] (1 kHz, the controller's rate).
DT = 0.001


@dataclass
class Demonstration:
    """A periodic demonstration: one FourierSeries per joint [rad], t = 0 at heel strike."""

    source: str
    period_s: float
    series: Dict[str, FourierSeries]
    estimate: Optional[PeriodEstimate] = None
    heel_strike_s: float = 0.0          # heel strike in the recording's time base [s]
    mismatch_rad: Dict[str, float] = field(default_factory=dict)  # end - start [rad]

    @property
    def omega(self) -> float:
        """2 pi / period_s [rad/s]."""
        return 2.0 * np.pi / self.period_s

    def mean(self, joint: str) -> float:
        """Mean angle over the cycle [rad] (the learning y_m)."""
        return self.series[joint].a0

    def at_phase(self, joint: str, phi: np.ndarray) -> np.ndarray:
        """Demonstrated angle at phase phi [rad] -> [rad]."""
        return self.series[joint](np.asarray(phi) / self.omega)

    def time_scaled(self, period_s: float) -> "Demonstration":
        """The same cycle replayed with another period [s] (a synthetic demonstration)."""
        s = {j: FourierSeries(period_s, f.a0, f.a, f.b) for j, f in self.series.items()}
        return Demonstration(f"{self.source} time-scaled to {period_s:g} s", period_s, s,
                             None, 0.0, dict(self.mismatch_rad))


def _interp_periodic_end(t: np.ndarray, y: np.ndarray, t_end: float) -> float:
    if t_end > t[-1] + 1e-9:
        raise ValueError(f"the record ends at {t[-1]:.4f} s, before the cycle end "
                         f"{t_end:.4f} s")
    return float(np.interp(t_end, t, y))


def prepare(rec: Recording, n_harmonics: int = N_HARMONICS, period_s: Optional[float] = None,
            window_start_s: Optional[float] = None,
            heel_strike_s: Optional[float] = None) -> Demonstration:
    """Make one cycle of ``rec`` exactly periodic (see the module docstring).

    period_s [s] overrides the identified period; window_start_s [s] picks the
    cycle window (default: the sample nearest the heel strike); heel_strike_s
    [s] sets phase 0 (default: the header's first heel strike inside the
    record, else the window start).
    """
    est = identify_period(rec.t, [rec.angles_deg[j] for j in JOINTS], cycle=rec.is_cycle)
    T = float(period_s) if period_s is not None else (
        rec.duration if rec.is_cycle else est.period_s)
    if not (T > 0):
        raise ValueError(f"period must be > 0 s, got {T!r}")
    t = rec.t
    if heel_strike_s is None:
        inside = [h for h in rec.heel_strikes_s if t[0] - 0.5 * rec.dt <= h <= t[-1] - T + rec.dt]
        heel_strike_s = inside[0] if inside else float(t[0])
    if window_start_s is None:
        window_start_s = float(t[np.argmin(np.abs(t - heel_strike_s))])
    ts = float(window_start_s)
    if ts < t[0] - 1e-9:
        raise ValueError(f"cycle window starts at {ts:.4f} s, before the record ({t[0]:.4f} s)")
    sel = (t >= ts - 1e-9) & (t < ts + T - 0.5 * rec.dt)
    if np.count_nonzero(sel) < 2 * n_harmonics + 1:
        raise ValueError(f"the cycle window holds {np.count_nonzero(sel)} samples, too few for "
                         f"{n_harmonics} harmonics")
    series: Dict[str, FourierSeries] = {}
    mismatch: Dict[str, float] = {}
    for j in JOINTS:
        y = rec.rad(j)
        y0 = float(np.interp(ts, t, y))
        d = _interp_periodic_end(t, y, ts + T) - y0
        tw = t[sel] - ts
        yw = y[sel] - d * (tw / T - 0.5)
        fs = FourierSeries.fit(tw, yw, T, n_harmonics)
        series[j] = fs.shifted(heel_strike_s - ts)
        mismatch[j] = d
    source = f"{Path(rec.path).name} (cycle {ts:.4f}-{ts + T:.4f} s, heel strike {heel_strike_s:.4f} s)"
    return Demonstration(source, T, series, est, float(heel_strike_s), mismatch)
