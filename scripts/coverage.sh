#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Branch coverage of libcpg: builds the C tests (float, Q16.16 and
# the Cortex-M0 arithmetic variant) with gcc --coverage, runs ctest, and
# prints gcovr's branch and line coverage of libcpg/src and the inline
# libcpg/include headers, with the branches not taken, once per build of the
# library (float, Q16.16, Q16.16 with the Cortex-M0 arithmetic). Fails if a
# build's branch coverage is below its gate: the figure reached when the gate
# was set less about 3 branches (float 97.7 %, q16 97.4 %, q16m0 97.4 % on
# 2026-12-16); `bash scripts/coverage.sh 0` only reports.
set -euo pipefail
cd "$(dirname "$0")/.."
declare -A gate=([float]=97.4 [q16]=97.1 [q16m0]=97.1)
if [ $# -gt 0 ]; then for v in float q16 q16m0; do gate[$v]=$1; done; fi
B=build/coverage
cmake -S . -B $B -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_COMPILER=gcc \
  "-DCMAKE_C_FLAGS=--coverage -O0" -DCPG_BUILD_SIM=OFF -DCPG_BUILD_BENCH=OFF \
  -DCPG_WARNINGS_AS_ERRORS=ON >/dev/null
cmake --build $B -j2 >/dev/null
find $B -name '*.gcda' -delete
ctest --test-dir $B -j2 --output-on-failure >/dev/null
# one report per build of the library (gcovr 5 cannot merge the builds: some
# functions sit at other lines under CPG_FIXED_POINT); the gcovr options drop
# the compiler's exception and unreachable branches. Only libcpg's lines count
# (--filter); the inline functions of its public headers (scalar.h's
# arithmetic) run in the library's objects and, called directly, in the
# tests' objects of the same build, so both are read: a branch is covered if
# either took it (the totals are the same either way).
args=(--root . --filter 'libcpg/' --exclude-unreachable-branches --exclude-throw-branches)
fail=0
for v in float q16 q16m0; do
  obj=($B/tests/CMakeFiles/cpg_test_$v.dir $B/tests/CMakeFiles/test_*_$v.dir)
  gcovr "${args[@]}" --branches "${obj[@]}" > $B/branches_$v.txt
  gcovr "${args[@]}" --json-summary $B/summary_$v.json "${obj[@]}" >/dev/null
  echo "coverage ($v): branches not taken, by file and line:"
  awk '/^libcpg/ && NF > 4 {printf "  %-32s %s\n", $1, $5}' $B/branches_$v.txt
  python3 - "$B/summary_$v.json" "${gate[$v]}" "$v" <<'PYEOF' || fail=1
import json, sys
s = json.load(open(sys.argv[1]))
b = 100.0 * s["branch_covered"] / s["branch_total"]
l = 100.0 * s["line_covered"] / s["line_total"]
print(f"coverage ({sys.argv[3]}): libcpg branch {b:.1f} % ({s['branch_covered']}/"
      f"{s['branch_total']}), line {l:.1f} % ({s['line_covered']}/{s['line_total']}); "
      f"gate {sys.argv[2]} %")
sys.exit(0 if b >= float(sys.argv[2]) else 1)
PYEOF
done
if [ $fail -ne 0 ]; then echo "coverage: branch coverage below the gate" >&2; exit 1; fi
