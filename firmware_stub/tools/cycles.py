# SPDX-License-Identifier: Apache-2.0
"""Cycle ESTIMATE of the controller tick (stack.TICK) from a QEMU instruction trace.

    cycles.py <m4|m0> <machine> <image.elf> <objdump> [first_tick] [n_ticks]

Runs the image under qemu-system-arm -icount shift=0 with -d in_asm,exec,nochain
(every executed translation block logged, none chained), keeps the blocks of
the functions reachable from the tick entry in the image's call graph
(libm and libgcc included) over the ticks [first_tick, first_tick + n_ticks)
(default 1000 and 1200: walking, about two steps with their heel strikes),
classifies every executed instruction and multiplies the class counts by the
per-class cycle table below. Conditional branches are split into taken and not
taken by the address of the next executed block.

This is an ESTIMATE, not a measurement: zero-wait-state memory, no bus
contention, no interrupt latency, and the table's fixed costs for
variable-latency instructions. Prints one line
  CYCLES <core> insn_per_tick <I> cycles_per_tick <C> cpi <C/I> tick_share <C / f> classes ...
with f = 168,000 cycles per 1 ms tick on the M4F (168 MHz), 48,000 on the M0 (48 MHz).

Per-class cycles (ARM Cortex-M4 TRM, ARM 100166 / DDI0439, table 3-1 and the FPU table;
Cortex-M0 TRM DDI0432 table 3-1; P = pipeline refill, taken as 2 on the M4
(1 to 3 in the TRM), N = registers transferred):
  class           M4      M0
  alu, it         1       1
  mul             1       1    (M0: the fast 1-cycle multiplier option; 32 with the small one)
  mla, mls        1       -
  div             12      -    (UDIV/SDIV 2..12: the upper bound)
  load, store     2       2    (M4: neighbouring loads/stores pipeline; not credited)
  ldm/stm/push/pop 1+N    1+N  (+P on the M4, +3 on the M0 when PC is loaded)
  branch taken    1+P     3    (B, B<cc>, CBZ/CBNZ, BX; M0 BL 4)
  branch not taken 1      1
  bl              1+P     4
  fp              1       -    (VADD, VSUB, VMUL, VNEG, VABS, VCMP, VCVT, VMOV, VMRS)
  fp_mac          3       -    (VMLA, VMLS, VNMLA, VNMLS, VFMA, VFMS)
  fp_div          14      -    (VDIV, VSQRT)
  fp_load/store   2       -    (VLDR, VSTR; VPUSH/VPOP/VLDM/VSTM 1+N, N words)
"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from stack import TICK, call_graph  # noqa: E402

HZ = {"m4": 168_000_000, "m0": 48_000_000}
P_M4 = 2
CONDS = ("eq", "ne", "cs", "hs", "cc", "lo", "mi", "pl", "vs", "vc", "hi", "ls", "ge", "lt",
         "gt", "le", "al")
INSN = re.compile(r"^0x([0-9a-f]+):\s+([0-9a-f]{4})(?: ([0-9a-f]{4}))?\s+(\S+)\s*(.*)$")
EXEC = re.compile(r"^Trace \d+: 0x[0-9a-f]+ \[[0-9a-f]+/([0-9a-f]+)/")


def base(mn):
    """Mnemonic without .w/.n, condition suffix and IT-block flag variants."""
    mn = mn.split(".")[0]
    if mn.startswith("it"):
        return "it", False
    for c in CONDS:
        if len(mn) > len(c) and mn.endswith(c):
            stem = mn[: -len(c)]
            if stem in ("b", "bx", "mov", "add", "sub", "ldr", "str", "movs", "adds", "subs",
                        "cmp", "orr", "and", "ldrb", "strb", "ldrh", "strh", "mvn", "rsb",
                        "vmov", "eor", "lsl", "lsr", "asr", "bic", "mul", "cmn", "tst", "vadd",
                        "vsub", "vmul", "vldr", "vstr", "vcmp", "vneg", "vabs", "vdiv"):
                return stem, True
    return mn, False


def nregs(ops):
    m = re.search(r"\{([^}]*)\}", ops)
    if not m:
        return 1
    n = 0
    for r in m.group(1).split(","):
        r = r.strip()
        if "-" in r:
            a, b = r.split("-")
            n += int(b[1:]) - int(a[1:]) + 1
        elif r:
            n += 2 if r.startswith("d") else 1
    return n


def classify(mn, ops):
    """(class, cycles M4 not-taken/taken, cycles M0 not-taken/taken, is_cond_branch)."""
    b, cond = base(mn)
    loads_pc = "pc" in ops.split(",")[0] or ("pc" in ops and b in ("pop", "ldm"))
    if b in ("b", "bx", "blx", "bl", "cbz", "cbnz"):
        m4 = 1 + P_M4
        m0 = 4 if b in ("bl", "blx") else 3
        conditional = cond or b in ("cbz", "cbnz")
        return ("bl" if b in ("bl", "blx") else "branch"), (1 if conditional else m4, m4), \
            (1 if conditional else m0, m0), conditional
    if b in ("push", "pop", "ldm", "stm", "ldmia", "stmia", "stmdb", "ldmdb"):
        n = nregs(ops)
        return "multi", (1 + n + (P_M4 if loads_pc else 0),) * 2, \
            (1 + n + (3 if loads_pc else 0),) * 2, False
    if b in ("vpush", "vpop", "vldm", "vstm", "vldmia", "vstmia", "vstmdb"):
        n = nregs(ops)
        return "fp_multi", (1 + n,) * 2, (0, 0), False
    if b in ("vldr", "vstr"):
        return "fp_ldst", (2, 2), (0, 0), False
    if b in ("vmla", "vmls", "vnmla", "vnmls", "vfma", "vfms", "vfnma", "vfnms"):
        return "fp_mac", (3, 3), (0, 0), False
    if b in ("vdiv", "vsqrt"):
        return "fp_div", (14, 14), (0, 0), False
    if b.startswith("v"):
        return "fp", (1, 1), (0, 0), False
    if b in ("sdiv", "udiv"):
        return "div", (12, 12), (0, 0), False
    if b in ("mla", "mls"):
        return "mla", (1, 1), (0, 0), False
    if b in ("mul", "muls", "smull", "umull", "smlal", "umlal"):
        return "mul", (1, 1), (1, 1), False
    if b.startswith("ldr") or b.startswith("str"):
        extra = (P_M4, 3) if b.startswith("ldr") and loads_pc else (0, 0)
        words = 2 if b in ("ldrd", "strd") else 1
        return "ldst", (1 + words + extra[0],) * 2, (2 + extra[1],) * 2, False
    if loads_pc and b in ("mov", "add"):
        return "branch", (1 + P_M4,) * 2, (3, 3), False
    return ("it" if b == "it" else "alu"), (1, 1), (1, 1), False


def symbols(elf):
    out = subprocess.run(["arm-none-eabi-nm", elf], capture_output=True, text=True, check=True)
    return {p[2]: int(p[0], 16) & ~1 for p in (ln.split() for ln in out.stdout.splitlines())
            if len(p) == 3 and p[1] in "tT"}


def main():
    core, machine, elf, objdump = sys.argv[1:5]
    first = int(sys.argv[5]) if len(sys.argv) > 5 else 1000
    count = int(sys.argv[6]) if len(sys.argv) > 6 else 1200
    graph, syms = call_graph(elf, objdump), symbols(elf)
    keep, todo = set(), [TICK]
    while todo:
        f = todo.pop()
        if f not in keep:
            keep.add(f)
            todo.extend(graph.get(f, ()))
    tick_pc = syms[TICK]
    cmd = ["qemu-system-arm", "-M", machine, "-nographic", "-monitor", "none", "-serial", "none",
           "-semihosting-config", "enable=on,target=native", "-icount", "shift=0,sleep=off",
           "-d", "in_asm,exec,nochain", "-D", "/dev/stdout", "-kernel", elf]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                            errors="replace", bufsize=1 << 20)
    blocks, cur, cur_fn = {}, None, None   # pc -> (function, [(addr, size, mnemonic, ops)])
    counts = {}                            # (pc) -> executions in the window
    edges = {}                             # (pc, next pc) -> count, for conditional block ends
    ticks, prev = -1, None
    for line in proc.stdout:
        if line.startswith("IN: "):
            cur_fn = line[4:].strip()
            cur = None
            continue
        m = INSN.match(line)
        if m:
            addr = int(m.group(1), 16)
            if cur is None:
                cur = []
                blocks[addr] = (cur_fn, cur)
            cur.append((addr, 4 if m.group(3) else 2, m.group(4), m.group(5)))
            continue
        m = EXEC.match(line)
        if not m:
            continue
        pc = int(m.group(1), 16)
        if pc == tick_pc:
            ticks += 1
            if ticks == first + count:
                break
        if first <= ticks:
            fn = blocks.get(pc, (None,))[0]
            if fn in keep:
                counts[pc] = counts.get(pc, 0) + 1
                if prev is not None:
                    edges[(prev, pc)] = edges.get((prev, pc), 0) + 1
                prev = pc
            else:
                prev = None
    proc.kill()
    proc.wait()
    if ticks < first + count - 1:
        print(f"cycles: FAIL: the run ended after {ticks + 1} ticks", file=sys.stderr)
        return 1
    taken_of = {}   # pc of a block with a conditional end -> executions that branched
    for (a, b), n in edges.items():
        insns = blocks[a][1]
        last = insns[-1]
        if b != last[0] + last[1]:
            taken_of[a] = taken_of.get(a, 0) + n
    cls, insn_total, cyc = {}, 0, 0
    ci = 0 if core == "m4" else 1
    for pc, n in counts.items():
        insns = blocks[pc][1]
        for k, (addr, size, mn, ops) in enumerate(insns):
            c, m4, m0, cond = classify(mn, ops)
            per = (m4, m0)[ci]
            if cond and k == len(insns) - 1:
                t = taken_of.get(pc, 0)
                cyc += t * per[1] + (n - t) * per[0]
                key = c + "_taken"
                cls[key] = cls.get(key, 0) + t
                cls[c + "_not_taken"] = cls.get(c + "_not_taken", 0) + n - t
            else:
                cyc += n * per[1]
                cls[c] = cls.get(c, 0) + n
            insn_total += n
    if os.environ.get("CYCLES_PROFILE"):  # instructions per tick by function
        per_fn = {}
        for pc, n in counts.items():
            fn = blocks[pc][0]
            per_fn[fn] = per_fn.get(fn, 0) + n * len(blocks[pc][1])
        for fn, n in sorted(per_fn.items(), key=lambda kv: -kv[1]):
            print(f"PROFILE {fn} {n / count:.0f}")
    ipt, cpt = insn_total / count, cyc / count
    share = cpt / (HZ[core] / 1000)
    mix = " ".join(f"{k} {100.0 * v / insn_total:.1f}%" for k, v in sorted(cls.items()))
    print(f"CYCLES {core} ticks {first}..{first + count - 1} insn_per_tick {ipt:.0f} "
          f"cycles_per_tick {cpt:.0f} cpi {cpt / ipt:.2f} tick_share "
          f"{100.0 * share:.1f}% of {HZ[core] // 1_000_000} MHz (estimate) mix {mix}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
