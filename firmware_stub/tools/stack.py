# SPDX-License-Identifier: Apache-2.0
"""Worst-case stack of one call (default the images' tick entry, TICK) from gcc's
-fstack-usage files and the call graph of the linked image.

    stack.py <image.elf> <objdump> <build dir with .su files> [entry]

Calls are read from the disassembly (bl, and b/b.w to another function's
start as tail calls). Functions without a .su entry (libgcc helpers) count as
0 bytes and are listed. Prints "STACK <entry> <bytes> path: a > b > c".
"""
import os
import re
import subprocess
import sys

#: The tick entry the firmware images call (main.c): the root of every per-tick figure.
TICK = "cpg_controller_tick_ts"


def read_su(root):
    su = {}
    for d, _, files in os.walk(root):
        for f in files:
            if f.endswith(".su"):
                with open(os.path.join(d, f)) as fh:
                    for line in fh:
                        parts = line.rstrip("\n").split("\t")
                        if len(parts) >= 2:
                            name = parts[0].rsplit(":", 1)[-1]
                            su[name] = max(su.get(name, 0), int(parts[1]))
    return su


def call_graph(elf, objdump):
    out = subprocess.run([objdump, "-d", elf], capture_output=True, text=True, check=True).stdout
    graph, cur = {}, None
    head = re.compile(r"^[0-9a-f]+ <([^>]+)>:$")
    call = re.compile(r"\t(bl|blx|b|b\.w|b\.n)\s+[0-9a-f]+ <([^>+]+)>")
    for line in out.splitlines():
        m = head.match(line)
        if m:
            cur = m.group(1)
            graph[cur] = set()
            continue
        m = call.search(line)
        if m and cur is not None and m.group(2) != cur:
            graph[cur].add(m.group(2))
    return graph


def main():
    elf, objdump, root = sys.argv[1:4]
    entry = sys.argv[4] if len(sys.argv) > 4 else TICK
    su, graph = read_su(root), call_graph(elf, objdump)
    unknown, memo = set(), {}

    def su_of(f):
        # gcc names local clones "f.constprop.0" in the image, "f.constprop" in .su
        for name in (f, re.sub(r"\.\d+$", "", f)):
            if name in su:
                return su[name]
        unknown.add(f)
        return 0

    def worst(f, seen):
        if f in memo:
            return memo[f]
        if f in seen:
            raise SystemExit(f"stack: recursion through {f}")
        own = su_of(f)
        best, path = 0, []
        for g in graph.get(f, ()):
            b, p = worst(g, seen | {f})
            if b > best:
                best, path = b, p
        memo[f] = (own + best, [f] + path)
        return memo[f]

    total, path = worst(entry, frozenset())
    print(f"STACK {entry} {total} path: {' > '.join(path)}")
    if unknown:
        print("STACK not in .su (counted as 0):", " ".join(sorted(unknown)))


if __name__ == "__main__":
    main()
