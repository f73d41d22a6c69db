# SPDX-License-Identifier: Apache-2.0
"""The firmware's cpg_fw_sim image claims the sim's walking values for the tick's optional
terms (firmware_stub/fw_def.h, FW_SIM): what it sets, and what it leaves at libcpg's
defaults, must equal cpg_sim_default_config, so that bench_firmware.sh measures the cost
of the controller the sim walks, not of a stale copy. (The leg geometry, thigh length and
shank ratio, is the robot's: the firmware keeps libcpg's Table I values.)"""
from __future__ import annotations

import re

import pytest

from conftest import REPO
from cpg._cpg import lib as cpg_lib
from cpg._lib import from_scalar

sim = pytest.importorskip("cpg.sim", reason="cpg._sim not built (needs libbox2d-dev)")

FW_DEF = REPO / "firmware_stub" / "fw_def.h"
#: the optional terms of the tick, by their common name in the def and the sim's config
OPTIONAL_TERMS = ("level_gain", "level_offset_max", "retract_angle", "retract_phase",
                  "place_gain", "place_speed", "place_filter")


def _fw_sim_overrides(text: str) -> dict:
    """The `def.X = CPG_S(v);` lines of fw_def.h's `#if FW_SIM` block."""
    block = re.search(r"#if FW_SIM\b[^\n]*\n(.*?)#endif", text, re.S)
    assert block, "fw_def.h has no #if FW_SIM block"
    found = dict((k, float(v)) for k, v in
                 re.findall(r"def\.(\w+)\s*=\s*CPG_S\(([-+0-9.eE]+)\);", block.group(1)))
    assert found, "the FW_SIM block sets nothing"
    return found


@pytest.mark.source_tree
def test_fw_sim_image_has_the_sims_optional_terms() -> None:
    text = FW_DEF.read_text()
    overrides = _fw_sim_overrides(text)
    unknown = set(overrides) - set(OPTIONAL_TERMS)
    assert not unknown, "FW_SIM sets %s, which this test does not know" % sorted(unknown)
    library = cpg_lib.cpg_controller_default_def()
    sim_cfg = sim.lib.cpg_sim_default_config()
    tol = 1.0 / 65536  # one Q16.16 step: the values pass through CPG_S
    for name in OPTIONAL_TERMS:
        fw = overrides.get(name, float(from_scalar(getattr(library, name))))
        want = float(getattr(sim_cfg, name))
        assert abs(fw - want) <= tol + 1e-6 * abs(want), (
            "%s: cpg_fw_sim has %g, the sim's default %g (firmware_stub/fw_def.h)"
            % (name, fw, want))
    coupling = re.search(r"#else\s*\n#define FW_PHASE_COUPLING ([0-9.]+)", text)
    assert coupling, "fw_def.h defines no walking FW_PHASE_COUPLING"
    assert float(coupling.group(1)) == pytest.approx(float(sim_cfg.phase_coupling))


def test_fw_sim_overrides_parser_reads_only_the_block() -> None:
    text = ("#if FW_SIM /* x */\n    def.place_gain = CPG_S(0.4);\n#endif\n"
            "    def.level_gain = CPG_S(0.9);\n")
    assert _fw_sim_overrides(text) == {"place_gain": 0.4}
    with pytest.raises(AssertionError):
        _fw_sim_overrides("#if FW_SIM\n#endif\n")
