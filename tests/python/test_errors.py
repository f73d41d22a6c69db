# SPDX-License-Identifier: Apache-2.0
"""Every error path raises CpgError or ValueError/TypeError with a clear message,
and random bad input never crashes the process (hypothesis)."""
from __future__ import annotations

import math
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import cpg
from cpg._cpg import lib

ERRORS = (cpg.CpgError, ValueError, TypeError)
NAN = float("nan")


def _numeric_error(fn):
    """NaN input: CpgError CPG_ERR_NUMERIC in the float build; ValueError in the
    fixed build (Q16.16 cannot represent NaN, so conversion refuses)."""
    if cpg.IS_FIXED_POINT:
        with pytest.raises(ValueError, match="non-finite"):
            fn()
    else:
        with pytest.raises(cpg.CpgError, match="CPG_ERR_NUMERIC") as e:
            fn()
        assert e.value.code == lib.CPG_ERR_NUMERIC


def test_osc_errors():
    with pytest.raises(cpg.CpgError, match="cpg_osc_init: CPG_ERR_ARG") as e:
        cpg.Oscillator(omega=-1.0)
    assert e.value.code == lib.CPG_ERR_ARG
    o = cpg.Oscillator()
    with pytest.raises(cpg.CpgError, match="cpg_osc_step: CPG_ERR_ARG"):
        o.step(0.0)
    with pytest.raises(cpg.CpgError, match="CPG_ERR_ARG"):
        o.set_r0(-1.0)
    with pytest.raises(TypeError, match="dt must be a real number"):
        o.step("fast")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="unknown parameter"):
        cpg.gait.Gait(nope=1.0)
    _numeric_error(lambda: o.step(NAN))
    with pytest.raises(cpg.CpgError, match="CPG_ERR_ARG"):
        cpg.update_omega(1.0, 2.0, 1.5)


def test_lwr_errors():
    with pytest.raises(ValueError, match="n_basis must be in 2..256"):
        cpg.Lwr(n_basis=1)
    with pytest.raises(ValueError, match="kernel must be one of"):
        cpg.Lwr(kernel="cosine")
    with pytest.raises(cpg.CpgError, match="cpg_lwr_init: CPG_ERR_ARG"):
        cpg.Lwr(h=-1.0)
    with pytest.raises(ValueError, match="must be an integer"):
        cpg.Lwr(n_basis=2.5)  # type: ignore[arg-type]
    frozen = cpg.Lwr(n_basis=4, learn=False)
    with pytest.raises(cpg.CpgError, match="CPG_ERR_STATE"):
        frozen.update(0.0, 1.0, 1.0)
    lwr = cpg.Lwr(n_basis=4)
    with pytest.raises(ValueError, match="length 8"):
        lwr.weights = np.zeros(5)
    with pytest.raises(ValueError, match="at least one sample"):
        lwr.fit_batch(np.zeros(0), np.zeros(0), np.zeros(0))
    with pytest.raises(ValueError, match="length 3"):
        lwr.fit_batch(np.zeros(3), np.zeros(2), np.zeros(3))
    with pytest.raises(TypeError, match="real numbers"):
        lwr.fit_batch(np.array(["a"]), np.zeros(1), np.zeros(1))
    _numeric_error(lambda: lwr.update(NAN, 1.0, 0.0))
    _numeric_error(lambda: lwr.fit_batch(np.array([0.0, NAN]), np.ones(2), np.zeros(2)))
    _numeric_error(lambda: setattr(lwr, "weights", np.full(8, np.inf)))


def test_dmp_errors():
    lwr = cpg.Lwr(n_basis=4)
    with pytest.raises(TypeError, match="cpg.Lwr"):
        cpg.Dmp("lwr")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="target must be one of"):
        cpg.Dmp(lwr, target="eq9")
    with pytest.raises(cpg.CpgError, match="cpg_dmp_init: CPG_ERR_ARG"):
        cpg.Dmp(lwr, alpha_z=0.0)
    d = cpg.Dmp(lwr)
    o = cpg.Oscillator()
    with pytest.raises(ValueError, match="non-negative integer"):
        d.run(o, 0.001, -1)
    with pytest.raises(cpg.CpgError, match="cpg_dmp_run: CPG_ERR_ARG"):
        d.run(o, -0.001, 3)
    with pytest.raises(cpg.CpgError, match="cpg_dmp_teach: CPG_ERR_ARG"):
        d.teach(0.0, 0.0, 0.0, 0.001)
    _numeric_error(lambda: d.teach(NAN, 0.0, 1.0, 0.001))
    _numeric_error(lambda: d.set_state(0.0, NAN))


def test_controller_errors():
    with pytest.raises(ValueError, match="unknown controller parameter"):
        cpg.Controller(params={"gait.nonsense.x": 1.0})
    with pytest.raises(ValueError, match="unknown parameter gait.Kp"):
        cpg.Controller(params={"gait.Kp": 1.0})
    with pytest.raises(ValueError, match="length 50"):
        cpg.Controller(np.zeros(10))
    with pytest.raises(cpg.CpgError, match="cpg_controller_init: CPG_ERR_ARG"):
        cpg.Controller(params={"sign.0": 0.5})
    # phase coupling: k_c >= 0 with k_c dt_max <= 1 (dt_max 0.02 s), phase_error_max in (0, pi]
    for bad in ({"phase_coupling": -1.0}, {"phase_coupling": 51.0}, {"phase_error_max": 0.0},
                {"phase_error_max": 3.2}):
        with pytest.raises(cpg.CpgError, match="cpg_controller_init: CPG_ERR_ARG"):
            cpg.Controller(params=bad)
    cpg.Controller(params={"phase_coupling": 49.0, "phase_error_max": math.pi - 1e-3})
    c = cpg.Controller(params={"startup_duration": 0.0})
    with pytest.raises(cpg.CpgError, match="cpg_controller_run: CPG_ERR_ARG"):
        c.tick([0.0] * 4, [0.0] * 4, [False, False], 0.5)  # dt > dt_max
    with pytest.raises(cpg.CpgError, match="CPG_ERR_ARG"):
        c.tick([10.0, 0, 0, 0], [0.0] * 4, [False, False], 0.001)  # beyond q_limit
    with pytest.raises(ValueError, match=r"shape \(n, 4\)"):
        c.run(np.zeros((3, 3)), np.zeros((3, 3)), np.zeros((3, 2), bool), 0.001)
    with pytest.raises(ValueError, match="bool array"):
        c.run(np.zeros((3, 4)), np.zeros((3, 4)), np.zeros((3, 2)), 0.001)
    with pytest.raises(ValueError, match="joint_type"):
        c.weights(2)
    with pytest.raises(TypeError, match="Controller.sensors"):
        c.run_raw(np.zeros(3), 0.001)
    _numeric_error(lambda: c.tick([NAN, 0, 0, 0], [0.0] * 4, [False, False], 0.001))


@pytest.mark.parametrize("params, name", [
    ({"sign.5": 1.0}, "sign.5"),           # IndexError before
    ({"pd.9.kp": 1.0}, "pd.9.kp"),         # IndexError before
    ({"sign.-1": 1.0}, "sign.-1"),         # AttributeError before
    ({"lwr.n_basis": 10**20}, "lwr.n_basis"),  # OverflowError before
    ({"pd.0": 1.0}, "pd.0"),
    ({"weights.0": 1.0}, "weights.0"),
    ({"gait.K": "fast"}, "gait.K"),
    ({"gait.adapt": "yes"}, "gait.adapt"),
    ({"sign.0": 0.5}, "sign.0"),           # refused by init: named too
    ({"pd.1.kp": 3e38}, "pd.1.kp"),        # NaN torques before
    ({"startup_duration": 1e-4}, "startup_duration"),  # 1e-40 in float: below
    ({"dt_max": 0.5, "phase_coupling": 10.0}, "phase_coupling"),  # a combination
])
def test_controller_bad_params_are_value_errors_naming_them(params, name):
    with pytest.raises(ValueError, match=re.escape(name)):
        cpg.Controller(params=params)


@pytest.mark.skipif(cpg.IS_FIXED_POINT, reason="Q16.16 holds 1e-40 as 0 (start-up off)")
def test_controller_denormal_startup_is_refused():
    # init accepted it and the first tick divided by it
    with pytest.raises(ValueError, match="startup_duration"):
        cpg.Controller(params={"startup_duration": 1e-40})


def test_controller_bad_n_basis_and_weights_are_value_errors():
    with pytest.raises(ValueError, match="n_basis"):
        cpg.Controller(n_basis=10**20)
    with pytest.raises(ValueError, match="n_basis"):
        cpg.Controller(n_basis=2.5)
    with pytest.raises(ValueError, match="weights"):
        cpg.Controller(np.full(50, 4e4), np.zeros(50))  # beyond the Q16.16 range, both builds
    with pytest.raises(ValueError, match="weights"):
        cpg.Controller(np.full(50, 256.01), np.zeros(50))  # beyond CPG_LWR_WEIGHT_MAX
    cpg.Controller(np.full(50, 1.0), np.zeros(50))  # within it


reals = st.floats(allow_nan=True, allow_infinity=True, width=64)


# Phases beyond 1e6 rad are excluded from the range check: cpg_wrap_2pi (float
# build) leaves them outside [0, 2pi) (floor(x / 2pi) * 2pi loses range), a
# known libcpg limitation reported to the lead; they are still fed below.
@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(omega=reals, r0=reals, mu=reals, dt=reals, phi=reals)
def test_random_oscillator_input_never_crashes(omega, r0, mu, dt, phi):
    try:
        o = cpg.Oscillator(omega=omega, r0=r0, mu=mu)
        o.step(dt)
        o.reset_phase(phi)
        if abs(phi) < 1e6:
            assert 0.0 <= o.phi < 2 * math.pi + 1e-6
    except ERRORS:
        pass


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(n=st.integers(-5, 300), h=reals, phi=reals, r=reals, t=reals,
       w=st.lists(reals, min_size=0, max_size=12))
def test_random_lwr_input_never_crashes(n, h, phi, r, t, w):
    try:
        lwr = cpg.Lwr(n_basis=n, h=h)
        lwr.update(phi, r, t)
        f = lwr.predict(phi, r)
        assert math.isfinite(f) or not cpg.IS_FIXED_POINT
        lwr.weights = np.array(w)
        lwr.fit_batch(np.array(w), np.ones(len(w)), np.array(w))
    except ERRORS:
        pass


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(a=reals, b=reals, y=reals, dt=reals, n=st.integers(-3, 50))
def test_random_dmp_input_never_crashes(a, b, y, dt, n):
    try:
        lwr = cpg.Lwr(n_basis=6)
        d = cpg.Dmp(lwr, alpha_z=a, beta_z=b, y_m=y)
        d.teach(y, a, b, dt)
        d.run(cpg.Oscillator(), dt, n)
    except ERRORS:
        pass


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(q=st.lists(reals, min_size=4, max_size=4), qd=st.lists(reals, min_size=4, max_size=4),
       dt=reals, c=st.lists(st.booleans(), min_size=2, max_size=2))
def test_random_controller_input_never_crashes(q, qd, dt, c):
    ctl = cpg.Controller(params={"startup_duration": 0.0})
    try:
        out = ctl.tick(q, qd, c, dt)
        assert np.all(np.abs(out["torque"]) <= 3.0 + 1e-6)
    except ERRORS:
        pass
