# SPDX-License-Identifier: Apache-2.0
"""Model file round trip and rejection of corrupted / wrong-version files;
the exported C header compiles and carries the same numbers."""
from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from conftest import REPO
from hypothesis import given, settings
from hypothesis import strategies as st

import warnings

from cpg.model import Model, ModelWarning, reseal


def _model(n=5, seed=0) -> Model:
    rng = np.random.default_rng(seed)
    return Model(source="unit test, cycle 0-1.2 s", learner="rls", period_s=1.2333,
                 alpha_z=20.0, beta_z=5.0, kernel="von_mises", n_basis=n, h=5.6 * n,
                 y_m={"hip": -0.0055, "knee": 0.396},
                 weights={"hip": rng.standard_normal(2 * n), "knee": rng.standard_normal(2 * n)},
                 start={"hip": (0.2, -1.2), "knee": (0.0, 2.3)},
                 sources={"hip": ("hip_deg", "deg", 1), "knee": ("knee_angle_r_deg", "deg", -1)})


def test_round_trip_is_exact(tmp_path):
    m = _model()
    p = tmp_path / "m.cpgmodel"
    m.save(p)
    back = Model.load(p)
    for j in ("hip", "knee"):
        assert np.array_equal(back.weights[j], m.weights[j])  # bitwise float64
        assert back.y_m[j] == m.y_m[j]
    assert (back.period_s, back.alpha_z, back.beta_z, back.h, back.n_basis, back.source,
            back.learner, back.kernel) == (m.period_s, m.alpha_z, m.beta_z, m.h, m.n_basis,
                                           m.source, m.learner, m.kernel)
    assert back.dumps() == m.dumps()
    assert p.read_text().startswith("libcpg-model 2\n")
    lines = p.read_text().split("\n")
    assert lines[-3].startswith("crc32 ") and lines[-2] == "end"


def test_crc32_is_over_the_bytes_before_its_line(tmp_path):
    """The agreed v2 rule, recomputed here with zlib from the file's bytes."""
    import zlib
    raw = _model().dumps().encode()
    body, crc_line = raw.rsplit(b"\ncrc32 ", 1)
    crc = zlib.crc32(body + b"\n")
    assert crc_line == f"{crc:08x}\nend\n".encode()


def test_v1_files_still_load_with_a_warning():
    m = _model()
    v1 = m.dumps(version=1)
    assert v1.startswith("libcpg-model 1\n") and "crc32" not in v1
    with pytest.warns(ModelWarning, match="no checksum"):
        back = Model.loads(v1)
    assert np.array_equal(back.weights["knee"], m.weights["knee"])
    with pytest.warns(ModelWarning):
        with pytest.raises(ValueError, match="unknown key 'colour'"):  # v1 stays strict
            Model.loads(v1.replace("learner rls\n", "learner rls\ncolour blue\n"))


def test_v2_ignores_unknown_records_but_checks_the_crc():
    text = _model().dumps()
    newer = reseal(text.replace("learner rls\n", "learner rls\nfuture_record 1 2 3\n"))
    assert Model.loads(newer).weights["hip"].size == 10
    with pytest.raises(ValueError, match="checksum mismatch"):
        Model.loads(text.replace("learner rls\n", "learner rls\nfuture_record 1 2 3\n"))
    with pytest.raises(ValueError, match="no crc32 line"):
        Model.loads("\n".join(x for x in text.split("\n") if not x.startswith("crc32")))
    with pytest.raises(ValueError, match="line before 'end'"):
        Model.loads(text.replace("\nend\n", "\n# late comment\nend\n"))


def test_start_state_sources_and_extra_joints_round_trip():
    m = _model()
    m.weights["ankle"] = np.arange(10.0)
    m.y_m["ankle"] = 0.1
    m.start = {"hip": (0.2, -1.2), "knee": (0.0, 2.3), "ankle": (0.1, 0.0)}
    m.sources = {"knee": ("knee_angle_r_deg", "deg", -1)}
    m.errors = {"hip": (0.066, 0.2)}
    back = Model.loads(m.dumps())
    assert back.joints == ["hip", "knee", "ankle"]
    assert back.start == m.start and back.sources == m.sources and back.errors == m.errors
    assert np.array_equal(back.weights["ankle"], m.weights["ankle"])
    assert "controller_joint left_knee knee" in m.dumps()


def test_single_digit_flips_are_caught():
    """A third of single-digit changes used to load silently."""
    text = _model().dumps()
    body = text[:text.index("crc32")]
    digits = [i for i, c in enumerate(body) if c.isdigit()]
    for i in digits[::7]:
        bad = text[:i] + str((int(text[i]) + 1) % 10) + text[i + 1:]
        with pytest.raises(ValueError):
            Model.loads(bad)


def _lines(m):
    return m.dumps().split("\n")


@pytest.mark.parametrize("edit,msg", [
    (lambda L: ["libcpg-model 3"] + L[1:], "unsupported model version '3'"),
    (lambda L: ["libcpg-model"] + L[1:], "not a libcpg model file"),
    (lambda L: ["hello"] + L[1:], "not a libcpg model file"),
    (lambda L: [x for x in L if not x.startswith("beta_z")], "missing key.*beta_z"),
    (lambda L: [x for x in L if not x.startswith("joint knee")], "missing key.*joint knee"),
    (lambda L: [x for x in L if x != "end"], "missing 'end'"),
    (lambda L: [x.rsplit(" ", 1)[0] if x.startswith("joint hip") else x for x in L],
     "9 weights, expected 2 N = 10"),
    (lambda L: [x.replace("alpha_z 20.0", "alpha_z nan") for x in L], "non-finite"),
    (lambda L: [x.replace("h 28.0", "h inf") for x in L], "non-finite"),
    (lambda L: [x.replace("y_m -0.0055", "y_m zero") for x in L], "not a number"),
    (lambda L: [x.replace("n_basis 5", "n_basis five") for x in L], "not an integer"),
    (lambda L: [x.replace("kernel von_mises", "kernel box") for x in L], "kernel must be"),
    (lambda L: [x.replace("learner rls", "learner sgd") for x in L], "learner must be"),
    (lambda L: [x.replace("joint_source knee", "joint_source knee x grad") for x in L],
     "expected 'joint_source"),
    (lambda L: [x.replace("start hip y0", "start hip y1") for x in L], "expected 'start"),
    (lambda L: [x.replace("start hip y0 0.2", "start hip y0 nan") for x in L], "non-finite"),
    (lambda L: [x.replace("joint_sign knee -1", "joint_sign knee 2") for x in L], "joint_sign"),
    (lambda L: L[:4] + [L[4]] + L[4:], "duplicate key"),
    (lambda L: [x.replace("omega_demo 5.", "omega_demo 6.") for x in L], "omega_demo"),
    (lambda L: L + ["joint hip y_m 0 w 1"], "content after 'end'"),
    (lambda L: [x.replace("joint knee", "joint ankle") for x in L], "unknown joint"),
])
def test_rejects_corrupted(edit, msg):
    """Each defect is found by its own check: the edited file is resealed."""
    text = "\n".join(edit(_lines(_model())))
    assert text != _model().dumps()
    with pytest.raises(ValueError, match="checksum mismatch|" + msg):
        Model.loads(text)  # unsealed: the checksum (or the defect) stops it
    try:
        sealed = reseal(text)
    except ValueError:  # the edit removed the crc32 line
        sealed = text
    with pytest.raises(ValueError, match=msg):
        Model.loads(sealed)


@settings(max_examples=200, deadline=None)
@given(pos=st.integers(0, 10_000), byte=st.integers(0, 255))
def test_random_corruption_is_rejected_or_harmless(pos, byte):
    text = _model().dumps()
    i = pos % len(text)
    bad = text[:i] + chr(byte) + text[i + 1:]
    try:
        m = Model.loads(bad)
    except ValueError:
        return
    m.validate()  # a corruption that still parses must give a valid model


@pytest.mark.parametrize("where,value", [("hip", 256.01), ("hip", -4e4), ("knee", 1e30),
                                         ("knee", 1e39)])
def test_export_refuses_weights_beyond_the_library_range(where, value):
    """A weight libcpg refuses (beyond CPG_LWR_WEIGHT_MAX = 256 rad, lwr.h), or one
    Q16.16 would saturate or float turn inf, is refused."""
    m = _model()
    m.weights[where][3] = value
    with pytest.raises(ValueError, match=rf"weight {where}\[3\] = .* outside \+-256 rad"):
        m.c_header()
    m.weights[where][3] = -256.0  # the edge is exported
    m.c_header()


@pytest.mark.parametrize("prefix", ["cpg_lwr", "CPG_DMP", "cpg_controller_x", "cpg", "_m",
                                    "cpg_osc", "1abc", "a-b"])
def test_export_refuses_clashing_prefixes(prefix):
    with pytest.raises(ValueError, match="prefix"):
        _model().c_header(prefix=prefix)


def test_validate_rejects_bad_models():
    m = _model()
    m.weights["hip"] = m.weights["hip"][:-1]
    with pytest.raises(ValueError, match="expected 2 N"):
        m.dumps()
    m = _model()
    m.source = "two\nlines"
    with pytest.raises(ValueError, match="single line"):
        m.dumps()


@pytest.mark.source_tree
@pytest.mark.skipif(shutil.which("cc") is None, reason="needs a C compiler")
@pytest.mark.parametrize("fixed", [False, True])
def test_exported_header_compiles_and_matches(tmp_path, fixed):
    m = _model(n=25)
    (tmp_path / "model.h").write_text(m.c_header(prefix="gait_model"))
    (tmp_path / "main.c").write_text(
        '#include <stdio.h>\n#include "model.h"\n'
        "int main(void)\n{\n"
        "    cpg_controller_def d = cpg_controller_default_def();\n"
        "    if (gait_model_apply(&d) != CPG_OK) return 3;\n"
        "    /* the library's one model-to-def step, on the header's values */\n"
        "    cpg_controller_def e = cpg_controller_default_def();\n"
        "    if (cpg_controller_def_set_model(&e, GAIT_MODEL_N_BASIS, GAIT_MODEL_KERNEL,\n"
        "            GAIT_MODEL_H, GAIT_MODEL_ALPHA_Z, GAIT_MODEL_BETA_Z, gait_model_w_hip,\n"
        "            gait_model_w_knee) != CPG_OK) return 4;\n"
        "    /* field by field (struct copies need not keep padding bytes) */\n"
        "#define SAME(f) (d.f == e.f)\n"
        "    if (!(SAME(lwr.n_basis) && SAME(lwr.kernel) && SAME(lwr.h) && SAME(lwr.psi_min) &&\n"
        "          SAME(lwr.learn) && SAME(lwr.lambda) && SAME(lwr.p0) &&\n"
        "          SAME(weights[0]) && SAME(weights[1])))\n"
        "        return 5;\n"
        "    for (int t = 0; t < CPG_TYPE_COUNT; ++t)\n"
        "        if (!(SAME(dmp[t].alpha_z) && SAME(dmp[t].beta_z) && SAME(dmp[t].y_m) &&\n"
        "              SAME(dmp[t].y0) && SAME(dmp[t].z0) && SAME(dmp[t].target)))\n"
        "            return 6;\n"
        "    for (int i = 0; i < 2 * GAIT_MODEL_N_BASIS; ++i)\n"
        '        printf("%.9g %.9g\\n", (double)cpg_scalar_to_float(gait_model_w_hip[i]),\n'
        "               (double)cpg_scalar_to_float(gait_model_w_knee[i]));\n"
        '    printf("%.9g %.9g\\n", (double)cpg_scalar_to_float(GAIT_MODEL_Y_M_KNEE),\n'
        "           (double)cpg_scalar_to_float(GAIT_MODEL_PERIOD_S));\n"
        "    return !(d.lwr.n_basis == GAIT_MODEL_N_BASIS && d.lwr.kernel == GAIT_MODEL_KERNEL &&\n"
        "             d.lwr.h == GAIT_MODEL_H && d.dmp[1].alpha_z == GAIT_MODEL_ALPHA_Z &&\n"
        "             d.dmp[1].beta_z == GAIT_MODEL_BETA_Z &&\n"
        "             d.weights[CPG_TYPE_HIP] == gait_model_w_hip &&\n"
        "             d.weights[CPG_TYPE_KNEE] == gait_model_w_knee);\n}\n")
    flags = ["-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror", "-Wdouble-promotion",
             "-Wconversion", "-I", str(REPO / "libcpg" / "include")]
    if fixed:
        flags.append("-DCPG_FIXED_POINT")
    # compile the header in a translation unit against the public headers; linking needs
    # the library, so the numbers are checked through a float build of base.c only
    subprocess.run(["cc", *flags, "-c", str(tmp_path / "main.c"), "-o", str(tmp_path / "m.o")],
                   check=True)
    if fixed:
        return
    srcs = [str(REPO / "libcpg" / "src" / s) for s in ("base.c", "controller.c", "lwr.c",
                                                      "dmp.c", "osc.c", "gait.c", "pd.c",
                                                      "scalar.c")]
    exe = tmp_path / "main"
    subprocess.run(["cc", "-std=c99", "-I", str(REPO / "libcpg" / "include"), str(tmp_path / "main.c"),
                    *srcs, "-lm", "-o", str(exe)], check=True)
    out = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout.split("\n")
    vals = np.array([[float(v) for v in ln.split()] for ln in out if ln.strip()])
    assert np.allclose(vals[:-1, 0], m.weights["hip"], rtol=1e-7, atol=1e-9)
    assert np.allclose(vals[:-1, 1], m.weights["knee"], rtol=1e-7, atol=1e-9)
    assert vals[-1, 0] == pytest.approx(0.396, rel=1e-7)
    assert vals[-1, 1] == pytest.approx(1.2333, rel=1e-7)
    assert not Path(tmp_path / "model.h").read_text().count("double")
