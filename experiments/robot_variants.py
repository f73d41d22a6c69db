#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Robot variants (experiments/README.md, "Robot variants"): the 9 walks of cpg.walks.GRID
(60 s) with the torso free instead of held by the boom, a heavier torso (the paper's text says
"about 3 kg" in total), and other Box2D length scales, each for the defaults and the reset-only
network; one line per variant: falls and when, final omegas of the walks that did not fall.
Writes OUT/results.txt. Usage: experiments/robot_variants.py [--out DIR]  (~30 s on 2 cores)"""
from __future__ import annotations

import common
from cpg import walks

NETWORKS = (("defaults", {}), ("reset only", common.reset_only()))
VARIANTS = (("torso free", {"torso": "free"}),
            ("torso 1.5 kg", {"torso_mass": 1.5}),
            ("torso 2 kg", {"torso_mass": 2.0}),
            ("scale 2 units/m", {"scale": 2.0}),
            ("scale 4 units/m", {"scale": 4.0}),
            ("scale 10 units/m (default)", {}),
            ("scale 20 units/m", {"scale": 20.0}))


def main() -> None:
    a = common.parse(common.parser("robot_variants", __doc__))
    with common.results(a.out / "results.txt"):
        for net, nkw in NETWORKS:
            for name, kw in VARIANTS:
                runs = walks.grid(walks.options(a.model, **nkw, **kw), 60.0, a.processes)
                fell = [r.summary["fall_time_s"] for r in runs if r.summary["fell"]]
                finals = [walks.final_omega(r.summary["omega_per_step_rad_s"]) for r in runs if not r.summary["fell"]]
                print("%-11s %-27s falls %d of 9%s, final omega %s" % (
                    net, name, len(fell), " (at %.2f-%.2f s)" % (min(fell), max(fell)) if fell else "",
                    "%.2f-%.2f rad/s" % (min(finals), max(finals)) if finals else "-"), flush=True)


if __name__ == "__main__":
    main()
