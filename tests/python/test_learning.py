"""The learning pipeline end to end on the bundled data: accuracy targets,
robustness variants, CLI, figures."""
from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

import cpg
from cpg.data import read_recording
from cpg.demo import prepare
from cpg.learn import fit
from cpg.model import Model, from_fit

# issue 3 targets at N = 25 [deg rms]; the Q16.16 build is not held to them
# (its resolution, 1.5e-5 rad per operation, is checked in test_reference).
TARGET_DEG = 0.06


@pytest.fixture(scope="module")
def demo(cycle_path):
    return prepare(read_recording(cycle_path))


def test_periodisation(demo, cycle_path):
    rec = read_recording(cycle_path)
    assert demo.period_s == pytest.approx(1.2333, abs=1e-4)
    assert abs(demo.estimate.period_s / 1.2340 - 1) < 0.01
    assert demo.heel_strike_s == pytest.approx(0.0015)
    # the periodic fit stays close to the recording (within the end mismatch and noise)
    for j in ("hip", "knee"):
        err = np.rad2deg(demo.series[j](rec.t - demo.heel_strike_s)) - rec.angles_deg[j]
        assert np.sqrt(np.mean(err ** 2)) < 0.5
        # exact periodicity: value and slope meet at the wrap
        f = demo.series[j]
        assert f(np.array([0.0]))[0] == pytest.approx(f(np.array([demo.period_s]))[0], abs=1e-12)
    # the recorded end does not meet the start (README: hip 14.5 vs 13.5 deg)
    assert np.rad2deg(demo.mismatch_rad["hip"]) == pytest.approx(1.0, abs=0.1)


@pytest.mark.skipif(cpg.IS_FIXED_POINT, reason="accuracy targets are for the float build")
@pytest.mark.parametrize("learner", ["rls", "batch"])
def test_fit_meets_targets(demo, learner):
    res = fit(demo, learner=learner, n_basis=25)
    for j in ("hip", "knee"):
        assert res.errors[j].rmse_deg <= TARGET_DEG, (j, res.errors[j].rmse_deg)
        assert res.errors[j].max_err_deg < 0.3
    # the model is learned at the demo's frequency, r = 1 and y_m = the mean
    assert res.joints["knee"].y_m == pytest.approx(demo.mean("knee"))


@pytest.mark.skipif(cpg.IS_FIXED_POINT, reason="accuracy targets are for the float build")
def test_rls_equals_batch(demo):
    """With lambda = 1 RLS converges to the batch solution (lwr.h)."""
    a = fit(demo, learner="rls")
    b = fit(demo, learner="batch")
    for j in ("hip", "knee"):
        w = b.joints[j].weights
        assert np.max(np.abs(a.joints[j].weights - w)) < 1e-3 * np.max(np.abs(w))


@pytest.mark.skipif(cpg.IS_FIXED_POINT, reason="accuracy targets are for the float build")
def test_other_cycles_fit_as_well():
    from cpg.variants import variants
    for name, d in variants():
        res = fit(d)
        for j in ("hip", "knee"):
            assert res.errors[j].rmse_deg <= TARGET_DEG, (name, j, res.errors[j].rmse_deg)


def test_model_of_a_fit_drives_the_controller(demo, tmp_path):
    res = fit(demo, learner="batch")
    p = tmp_path / "m.cpgmodel"
    from_fit(res).save(p)
    m = Model.load(p)
    assert np.array_equal(m.weights["knee"], res.joints["knee"].weights)
    ctl = cpg.Controller.from_model(m, params={
        "startup_duration": 0.0, "gait.r0": 1.0, "gait.adapt": False,
        "gait.omega0": m.omega_demo, "dmp.0.y_m": m.y_m["hip"], "dmp.1.y_m": m.y_m["knee"],
        "sign.0": 1.0})
    d = ctl._def
    assert cpg.from_scalar(d.dmp[1].alpha_z) == pytest.approx(m.alpha_z, rel=1e-6)
    assert cpg.from_scalar(d.lwr.h) == pytest.approx(m.h, rel=1e-6)
    n = int(round(2 * m.period_s / 0.001))
    out = ctl.run(np.zeros((n, 4)), np.zeros((n, 4)), np.zeros((n, 2), bool), 0.001)
    # left knee (joint 1) on its limit cycle tracks the demonstration by phase
    phi = out["phi"][:, 1]
    q = out["q_des"][:, 1]
    err = np.rad2deg(q - demo.at_phase("knee", phi))
    assert np.sqrt(np.mean(err[-1000:] ** 2)) < 0.5


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "cpg", *args], capture_output=True, text=True)


def test_cli_fit_json(cycle_path, tmp_path):
    model = tmp_path / "m.cpgmodel"
    r = _cli("fit", str(cycle_path), "--basis", "25", "--learner", "rls", "--json",
             "--out", str(model))
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["n_basis"] == 25 and abs(s["period_s"] / 1.2333 - 1) < 0.01
    assert set(s["rmse_deg"]) == {"hip", "knee"} and set(s["max_err_deg"]) == {"hip", "knee"}
    if not cpg.IS_FIXED_POINT:
        assert max(s["rmse_deg"].values()) <= TARGET_DEG
    assert Model.load(model).learner == "rls"
    h = tmp_path / "m.h"
    r = _cli("export-header", str(model), "-o", str(h))
    assert r.returncode == 0, r.stderr
    assert "static const cpg_scalar cpg_model_w_knee[2 * CPG_MODEL_N_BASIS]" in h.read_text()


def test_cli_errors_and_help(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("time_s,hip_deg\n0,1\n")
    r = _cli("fit", str(bad))
    assert r.returncode == 2 and "missing column 'knee_deg'" in r.stderr
    r = _cli("export-header", str(bad), "-o", str(tmp_path / "x.h"))
    assert r.returncode == 2 and "not a libcpg model file" in r.stderr
    for cmd in ("fit", "export-header", "figures", "bench", "robustness"):
        r = _cli(cmd, "--help")
        assert r.returncode == 0 and "usage" in r.stdout
    assert _cli("fit", "x.csv", "--basis", "1").returncode == 2


def test_cli_bench_json():
    r = _cli("bench", "--json", "--repeats", "3")
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["n_basis"] == 25 and s["repeats"] == 3
    assert set(s["learn_ms"]) == {"batch", "rls"}
    assert all(0 < v["min"] <= v["median"] for v in s["learn_ms"].values())


@pytest.mark.parametrize("option", ["--h", "--alpha-z", "--period"])
def test_cli_rejects_non_finite_options(cycle_path, option):
    r = _cli("fit", str(cycle_path), option, "inf")
    assert r.returncode == 2 and "must be finite" in r.stderr and "Traceback" not in r.stderr


def test_cli_unwritable_output_is_an_error_not_a_traceback(cycle_path, tmp_path):
    r = _cli("fit", str(cycle_path), "--out", str(tmp_path / "no" / "such" / "m.cpgmodel"))
    assert r.returncode == 1 and r.stderr.startswith("error:") and "Traceback" not in r.stderr


def test_figures_are_written(tmp_path):
    r = _cli("figures", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    from PIL import Image
    for name in ("demonstration.png", "learned_vs_demo.png", "modulation.png"):
        im = Image.open(tmp_path / name)
        assert im.size[0] > 500 and im.size[1] > 300
        assert len(set(im.convert("L").getdata())) > 20  # not blank
