"""Shared fixtures of the Python tests (run against the installed cpg package)."""
from __future__ import annotations

import sys
from pathlib import Path

import pytest
from hypothesis import settings

# no example database in the source tree; reproducible runs
settings.register_profile("libcpg", database=None, derandomize=True)
settings.load_profile("libcpg")

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
DATA = REPO / "data" / "gait"
CYCLE = DATA / "opensim_subject01_walk_right_cycle.csv"
TRIAL = DATA / "opensim_subject01_walk_right_trial.csv"

sys.path.insert(0, str(HERE))  # reference.py

import cpg  # noqa: E402

#: Resolution of one cpg_scalar step [-]: float32 epsilon, or 2^-16 in Q16.16.
SCALAR_EPS = 2.0 ** -16 if cpg.IS_FIXED_POINT else 2.0 ** -23
#: The 1 ms step as the build represents it (Q16.16 rounds it to 66 / 65536 s).
DT_EFF = float(cpg.from_scalar(cpg.to_scalar(0.001)))


@pytest.fixture(scope="session")
def cycle_path() -> Path:
    return CYCLE


@pytest.fixture(scope="session")
def trial_path() -> Path:
    return TRIAL
