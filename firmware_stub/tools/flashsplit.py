# SPDX-License-Identifier: Apache-2.0
"""libcpg flash of a linked image split by who reaches it (call graph of the image).

    flashsplit.py <image.elf> <libcpg.a> <objdump>

Prints "FLASHSPLIT tick <B> init_only <B> other <B> total <B>": the libcpg functions
reachable from the images' tick entry (stack.TICK), those reachable only from cpg_controller_init, and the
rest (text sizes from nm -S; rodata is not attributed).
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from stack import TICK, call_graph  # noqa: E402


def reach(graph, root):
    keep, todo = set(), [root]
    while todo:
        f = todo.pop()
        if f not in keep:
            keep.add(f)
            todo.extend(graph.get(f, ()))
    return keep


def main():
    elf, archive, objdump = sys.argv[1:4]
    graph = call_graph(elf, objdump)
    nm = subprocess.run(["arm-none-eabi-nm", "--defined-only", archive], capture_output=True,
                        text=True, check=True).stdout
    lib = {p[2] for p in (ln.split() for ln in nm.splitlines()) if len(p) == 3}
    sizes = {}
    out = subprocess.run(["arm-none-eabi-nm", "-S", elf], capture_output=True, text=True,
                         check=True).stdout
    for p in (ln.split() for ln in out.splitlines()):
        if len(p) == 4 and p[2] in "tT" and (p[3] in lib or p[3].split(".")[0] in lib):
            sizes[p[3]] = int(p[1], 16)
    tick, init = reach(graph, TICK), reach(graph, "cpg_controller_init")
    t = sum(n for f, n in sizes.items() if f in tick)
    i = sum(n for f, n in sizes.items() if f in init and f not in tick)
    o = sum(sizes.values()) - t - i
    print(f"FLASHSPLIT tick {t} init_only {i} other {o} total {t + i + o}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
