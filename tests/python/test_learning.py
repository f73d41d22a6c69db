# SPDX-License-Identifier: Apache-2.0
"""The learning pipeline end to end on the bundled data: accuracy targets,
robustness variants, CLI, figures."""
from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

import cpg
import reference as R
from cpg.data import read_recording
from cpg.demo import max_harmonics, prepare, split_cycles
from cpg.learn import fit
from cpg.model import Model, from_fit
from cpg.select import choose

# targets against the recorded samples [deg rms] (hip, knee) per N; the Q16.16
# build is not held to them (its resolution is checked in test_reference).
TARGETS = {25: (0.07, 0.08), 50: (0.05, 0.05)}
TARGET_DEG = 0.08
float_only = pytest.mark.skipif(cpg.IS_FIXED_POINT, reason="accuracy targets are for float")


@pytest.fixture(scope="module")
def demo(cycle_path):
    return prepare(read_recording(cycle_path), 24)


def _chosen(rec, n):
    return choose(lambda k: [prepare(rec, k)], max_harmonics(rec), n)


@float_only
@pytest.mark.parametrize("n", [25, 50])
def test_targets_against_the_recorded_samples(cycle_path, n):
    res = _chosen(read_recording(cycle_path), n)
    for j, target in zip(("hip", "knee"), TARGETS[n]):
        e = res.errors[j]
        assert e.rmse_deg <= target, (n, j, e.rmse_deg)
        # the three errors are different measurements (docs/learning.md)
        assert e.smoothing_rmse_deg < e.rmse_deg and e.dmp_vs_smoothed_rmse_deg > 0
    assert res.selection["chosen"]["n_harmonics"] > 10  # the 10-harmonic floor is gone


@float_only
def test_the_error_is_measured_against_the_samples(cycle_path):
    """Redo the measurement with the float64 reference rollout of the libcpg
    weights: the same figure within 2 %. The old metric (vs its own 10-harmonic
    fit) reported 0.028 deg on hip where the samples give 0.100."""
    rec = read_recording(cycle_path)
    d10 = prepare(rec, 10)
    r10 = fit(d10, n_basis=25, h=140.0)
    assert r10.errors["hip"].dmp_vs_smoothed_rmse_deg == pytest.approx(0.028, abs=0.002)
    assert r10.errors["hip"].rmse_deg == pytest.approx(0.100, abs=0.003)
    for j in ("hip", "knee"):
        jm = r10.joints[j]
        ref = R.rollout_error(jm.weights, 25, 140.0, d10.omega, jm.y_m, jm.y0, jm.z0,
                              d10.sample_phi, d10.samples[j], 20.0, 5.0)
        assert r10.errors[j].rmse_deg == pytest.approx(ref, rel=0.02)


@float_only
@pytest.mark.parametrize("n", [25, 50])
def test_no_worse_than_the_plain_reference(cycle_path, trial_path, n):
    """On the bundled cycle and each of the trial's cycles the chosen model is no
    worse than the plain numpy reference (periodic spline, batch WLS, h = 2.5 N)."""
    cases = [read_recording(cycle_path)]
    trial = read_recording(trial_path)
    demos = [prepare(cases[0], max_harmonics(cases[0]))] + split_cycles(trial, 30)
    for i, d in enumerate(demos):
        if i == 0:
            res = _chosen(cases[0], n)
        else:
            res = choose(lambda k, i=i: [split_cycles(trial, k)[i - 1]], max_harmonics(trial), n)
        for j in ("hip", "knee"):
            ref = R.plain_dmp_error(d.sample_phi, d.samples[j], d.omega, n)
            assert res.errors[j].rmse_deg <= ref, (i, n, j, res.errors[j].rmse_deg, ref)


def test_several_demonstrations(trial_path):
    trial = read_recording(trial_path)
    cycles = split_cycles(trial, 12)
    assert len(cycles) == 2
    res = fit(cycles, n_basis=25)
    assert len(res.cycle_errors) == 2
    s = res.summary()
    assert s["n_demonstrations"] == 2 and len(s["cycles"]) == 2
    sp = res.spread()
    # the variance per phase is the two cycles' sample variance of the periodic fits
    phi = sp["phase_rad"]
    a, b = (c.at_phase("knee", phi) for c in cycles)
    assert np.allclose(sp["var_rad2"]["knee"], (a - b) ** 2 / 2.0)
    assert np.allclose(sp["mean_rad"]["knee"], (a + b) / 2.0)
    # one pattern for both: each cycle's error is at least its distance from the mean
    for c, e in zip(cycles, res.cycle_errors):
        assert e["knee"].rmse_deg > 0.3
    # a stride is reproduced better by its own model than by the shared one
    own = fit(cycles[0], n_basis=25)
    assert own.errors["knee"].rmse_deg < res.cycle_errors[0]["knee"].rmse_deg
    # different periods are phase-normalised: a time-scaled copy adds no error
    two = fit([cycles[0], cycles[0].time_scaled(1.0)], n_basis=25)
    assert two.cycle_errors[1]["knee"].rmse_deg == pytest.approx(
        own.errors["knee"].rmse_deg, rel=0.05)


def test_model_rollout_starts_on_the_limit_cycle(demo):
    res = fit(demo, n_basis=25)
    m = from_fit(res)
    ro = Model.loads(m.dumps()).rollout(2 * m.period_s)
    assert ro.y.shape == (ro.t.size, 2) and ro.joints == ["hip", "knee"]
    for i, j in enumerate(ro.joints):
        ref = demo.at_phase(j, ro.phi)
        # no start transient: the first period is as good as the second (float: the
        # Q16.16 rollout's own error, about 2e-3 rad here, hides the comparison)
        n = ro.t.size // 2
        e1 = np.sqrt(np.mean((ro.y[:n, i] - ref[:n]) ** 2))
        e2 = np.sqrt(np.mean((ro.y[n:, i] - ref[n:]) ** 2))
        assert e1 < (np.deg2rad(0.5) if cpg.IS_FIXED_POINT else 1.1 * e2 + 1e-4)
    fast = m.rollout(m.period_s / 2, omega=2 * m.omega_demo, amplitude=0.5,
                     y_m={"knee": 0.5})
    k = fast.y[:, 1]
    ref = 0.5 + 0.5 * (demo.at_phase("knee", fast.phi) - m.y_m["knee"])
    assert np.max(np.abs(k - ref)) < np.deg2rad(1.0)
    for bad in ({"duration": -1}, {"duration": 1, "omega": float("nan")},
                {"duration": 1, "amplitude": 0}):
        with pytest.raises(ValueError):
            m.rollout(**bad)
    with pytest.raises(ValueError, match="unknown joint 'ankle'"):
        m.rollout(1.0, y_m={"ankle": 0.0})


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
    for j, target in zip(("hip", "knee"), TARGETS[25]):
        assert res.errors[j].rmse_deg <= target, (j, res.errors[j].rmse_deg)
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
    for name, d in variants(24):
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
    for k in ("smoothing_rmse_deg", "dmp_vs_smoothed_rmse_deg", "error_definitions"):
        assert set(s[k]) >= {"hip", "knee"} or k == "error_definitions"
    assert "recorded samples" in s["error_definitions"]["rmse_deg"]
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
    assert r.returncode == 2 and "no joint 'knee'" in r.stderr and "hip (hip_deg)" in r.stderr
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
    assert {"batch", "rls", "numpy_reference"} <= set(s["learn_ms"])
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


def test_cli_any_joints_and_several_files(tmp_path, cycle_path, trial_path):
    """Columns of other names and units, mapped explicitly; two files, all cycles."""
    text = cycle_path.read_text().replace("hip_deg,knee_deg", "hip_flexion_r_deg,knee_deg")
    text = text.replace("time_s,percent_cycle,", "time_s,percent_cycle,")
    p = tmp_path / "renamed.csv"
    p.write_text(text)
    r = _cli("fit", str(p), "--json", "--harmonics", "12", "--h", "175")
    assert r.returncode == 2 and "no joint 'hip'" in r.stderr and "hip_flexion_r" in r.stderr
    model = tmp_path / "m.cpgmodel"
    r = _cli("fit", str(p), "--joint", "hip=hip_flexion_r", "--joint", "knee=knee",
             "--harmonics", "12", "--h", "175", "--json", "--out", str(model))
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["joints"]["hip"]["column"] == "hip_flexion_r_deg"
    assert "joint_source hip hip_flexion_r_deg deg" in model.read_text()
    r = _cli("fit", str(cycle_path), str(trial_path), "--all-cycles", "--harmonics", "12",
             "--h", "175", "--json")
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["n_demonstrations"] == 3 and len(s["cycles"]) == 3
    assert len(s["spread"]["var_rad2"]["knee"]) == 100
    r = _cli("fit", str(trial_path), "--cycle", "1", "--harmonics", "12", "--h", "175", "--json")
    assert r.returncode == 0 and "cycle 1.2333-2.4715 s" in json.loads(r.stdout)["source"]
    r = _cli("fit", str(trial_path), "--cycle", "2")
    assert r.returncode == 2 and "has 2 whole cycle(s)" in r.stderr
    assert _cli("fit", str(trial_path), "--cycle", "-1").returncode == 2


def test_cli_export_header_refusals(tmp_path, cycle_path):
    model = tmp_path / "m.cpgmodel"
    assert _cli("fit", str(cycle_path), "--harmonics", "12", "--h", "175",
                "--out", str(model)).returncode == 0
    r = _cli("export-header", str(model), "-o", str(tmp_path / "x.h"), "--prefix", "cpg_lwr")
    assert r.returncode == 2 and "clashes with libcpg" in r.stderr
    from cpg.model import reseal
    text = model.read_text().split("\n")
    text = [ln.replace(" w ", " w 40000.0 ", 1) if ln.startswith("joint knee") else ln
            for ln in text]
    text = [" ".join(ln.split()[:-1]) if ln.startswith("joint knee") else ln for ln in text]
    big = tmp_path / "big.cpgmodel"
    big.write_text(reseal("\n".join(text)))
    r = _cli("export-header", str(big), "-o", str(tmp_path / "y.h"))
    assert r.returncode == 2 and "outside +-256 rad (CPG_LWR_WEIGHT_MAX)" in r.stderr


@float_only
@pytest.mark.parametrize("hz", [120, 250])
def test_faster_recordings_no_worse_than_the_plain_reference(cycle_path, hz):
    """Synthetic cycles at other rates (the bundled cycle's 24-harmonic fit sampled
    at hz with 0.05 deg noise): the chosen N = 25 model beats the plain reference."""
    from cpg.data import from_array
    base = prepare(read_recording(cycle_path), 24)
    T = base.period_s
    n = int(round(T * hz))
    t = np.arange(n + 1) * (T / n)
    rng = np.random.default_rng(hz)
    y = np.stack([np.rad2deg(base.series[j](t)) for j in ("hip", "knee")], 1)
    rec = from_array(t, y + rng.normal(0.0, 0.05, y.shape), ["hip", "knee"])
    rec.percent_cycle = 100.0 * t / T
    res = _chosen(rec, 25)
    d = res.demo
    for j in ("hip", "knee"):
        ref = R.plain_dmp_error(d.sample_phi, d.samples[j], d.omega, 25)
        assert res.errors[j].rmse_deg <= ref, (hz, j, res.errors[j].rmse_deg, ref)
