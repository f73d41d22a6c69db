# SPDX-License-Identifier: Apache-2.0
"""The gated firmware figures: collected from the QEMU replay logs and the
link maps of a firmware build tree, checked against firmware_stub/targets.txt.

    figures.py collect <build/firmware> <out.json>
        reads m4-runtime/cpg_fw.log, m4/cpg_fw_n25_learn.log, m0/cpg_fw.log,
        m0/cpg_fw_n25_learn.log, m4-runtime/cpg_fw_sim.log, m0/cpg_fw_sim.log
        (lines MODEL, STATS, STACK of main.c) and
        m4-runtime/firmware_stub/cpg_fw.map; writes {figure: value}
    figures.py gate <ci|target> <figures.json>
        prints every figure with its limit and margin; exit 1 if any figure is
        above its limit (ci: the CI gate; target: the embedded target) or missing
    figures.py markdown <figures.json> <cycles.txt>
        the README table (scripts/bench_firmware.sh writes both inputs); cycles.txt
        holds "<figure> CYCLES ..." lines of tools/cycles.py

Every log must hold exactly one well-formed line of each kind, or collect fails.
"""
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TARGETS = os.path.join(HERE, "..", "targets.txt")


def read_targets():
    rows = []
    with open(TARGETS) as f:
        for ln in f:
            if ln.startswith("#") or not ln.strip():
                continue
            name, target, ci, unit, what = ln.split(None, 4)
            rows.append((name, int(target), int(ci), unit, what.strip()))
    return rows


def tagged(path, tag, n):
    """The n numbers at the end of the single line starting with tag."""
    with open(path, encoding="ascii", errors="replace") as f:
        lines = [ln.split() for ln in f if ln.startswith(tag + " ")]
    if len(lines) != 1:
        raise ValueError(f"{path}: {len(lines)} {tag} lines, expected 1")
    vals = lines[0][-n:]
    if len(lines[0]) < n + 1 or not all(v.isdigit() for v in vals):
        raise ValueError(f"{path}: malformed {tag} line {' '.join(lines[0])!r}")
    return [int(v) for v in vals]


def image(build, core, name):
    log = os.path.join(build, core, name + ".log")
    ticks, mean, mx = tagged(log, "STATS", 6)[:3]
    if ticks != 10000:
        raise ValueError(f"{log}: {ticks} ticks measured, expected 10000")
    init, tick = tagged(log, "STACK", 2)
    if init >= 8192 or tick >= 2048:  # main.c's painting windows: the figure is only a floor
        raise ValueError(f"{log}: stack {init} / {tick} B fills its painting window")
    ram = tagged(log, "MODEL", 1)[0]
    return {"mean": mean, "max": mx, "stack_init": init, "stack_tick": tick, "ram": ram}


def lib_flash(mapfile):
    out = subprocess.run([sys.executable, os.path.join(HERE, "mapsize.py"), mapfile],
                         capture_output=True, text=True, check=True).stdout.split()
    return int(out[out.index("flash") + 1])


def collect(build, out):
    im = {"m4_runtime": image(build, "m4-runtime", "cpg_fw"),
          "m4_learn": image(build, "m4", "cpg_fw_n25_learn"),
          "m0_runtime": image(build, "m0", "cpg_fw"),
          "m0_learn": image(build, "m0", "cpg_fw_n25_learn"),
          "m4_sim": image(build, "m4-runtime", "cpg_fw_sim"),
          "m0_sim": image(build, "m0", "cpg_fw_sim")}
    fig = {"m4_runtime_mean": im["m4_runtime"]["mean"],
           "m4_learn_mean": im["m4_learn"]["mean"],
           "m0_runtime_mean": im["m0_runtime"]["mean"],
           "m0_learn_mean": im["m0_learn"]["mean"],
           "m0_learn_max": im["m0_learn"]["max"],
           "m4_sim_mean": im["m4_sim"]["mean"],
           "m0_sim_mean": im["m0_sim"]["mean"],
           "m4_flash_runtime": lib_flash(os.path.join(build, "m4-runtime", "firmware_stub",
                                                      "cpg_fw.map")),
           "m4_ram_runtime": im["m4_runtime"]["ram"],
           "m0_ram_runtime": im["m0_runtime"]["ram"],
           "stack_tick": max(v["stack_tick"] for v in im.values()),
           "stack_init": max(v["stack_init"] for v in im.values())}
    fig["images"] = im
    with open(out, "w") as f:
        json.dump(fig, f, indent=1, sort_keys=True)
    return 0


def gate(kind, path):
    with open(path) as f:
        fig = json.load(f)
    fail = 0
    print(f"{'figure':18s} {'value':>7s} {'limit':>7s} {'margin':>8s} {'':7s} {'target':>7s} "
          f"{'to target':>10s}  unit ({'CI gate' if kind == 'ci' else 'embedded target'})")
    for name, target, ci, unit, what in read_targets():
        limit = ci if kind == "ci" else target
        v = fig.get(name)
        if not isinstance(v, int):
            print(f"{name:18s} missing")
            fail = 1
            continue
        ok = v <= limit
        fail |= not ok
        margin = limit - v
        short = "met" if v <= target else f"+{v - target} ({100.0 * (v - target) / target:.0f} %)"
        print(f"{name:18s} {v:7d} {limit:7d} {margin:+8d} {'pass' if ok else 'FAIL':7s} {target:7d} "
              f"{short:>10s}  {unit}: {what}")
    return fail


def markdown(path, cycles_path):
    with open(path) as f:
        fig = json.load(f)
    est = {}
    with open(cycles_path) as f:
        for ln in f:
            v = ln.split()
            if len(v) > 12 and v[1] == "CYCLES":
                est[v[0]] = (int(v[8]), v[12])  # cycles per tick, share of the 1 ms tick
    print("| figure | value | target | CI gate | verdict | cycle estimate per tick |")
    print("|---|---:|---:|---:|---|---|")
    for name, target, ci, unit, what in read_targets():
        v = fig[name]
        unit_s = " B" if unit == "bytes" else ""
        verdict = "met" if v <= target else f"missed by {v - target:,} ({100.0 * (v - target) / target:.0f} %)"
        e = est.get(name)
        e_s = f"~{e[0]:,} cycles, {e[1]} of a 1 ms tick" if e else ""
        print(f"| {what} | {v:,}{unit_s} | {target:,} | {ci:,} | {verdict} | {e_s} |")
    print()
    print("Painted stack per image [B] (start-up: init, restore in a runtime image / most of one "
          "tick): " + "; ".join(
        f"{k.replace('_', ' ')} {v['stack_init']:,} / {v['stack_tick']:,}"
        for k, v in sorted(fig["images"].items())))
    return 0


if __name__ == "__main__":
    try:
        if len(sys.argv) == 4 and sys.argv[1] == "collect":
            sys.exit(collect(sys.argv[2], sys.argv[3]))
        if len(sys.argv) == 4 and sys.argv[1] == "gate" and sys.argv[2] in ("ci", "target"):
            sys.exit(gate(sys.argv[2], sys.argv[3]))
        if len(sys.argv) == 4 and sys.argv[1] == "markdown":
            sys.exit(markdown(sys.argv[2], sys.argv[3]))
    except (ValueError, KeyError, OSError, subprocess.CalledProcessError) as e:
        print(f"figures: FAIL: {e}")
        sys.exit(1)
    print(__doc__)
    sys.exit(2)
