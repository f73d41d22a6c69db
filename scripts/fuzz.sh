#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# libFuzzer runs of the libcpg harnesses in tests/fuzz: the
# controller (init + tick with fuzzed defs, weights, sensors and dt) and every
# module, each built for float and Q16.16 with ASan + UBSan. Each run starts
# from the committed corpus tests/fuzz/corpus/<harness> and, where there is one, the
# long campaign's tests/fuzz/corpus/<harness>-long.tar.gz (read only; new inputs
# go to build/fuzz/corpus-<harness>-<build>) and prints its executions.
#   bash scripts/fuzz.sh                  600 s per harness and build
#   bash scripts/fuzz.sh --ci             CI (scripts/test_all.sh): a fixed seed and a fixed
#                                         number of runs per harness and build from the
#                                         committed corpus, so the same tree gives the same
#                                         run (below) on the same compiler
#   bash scripts/fuzz.sh SECONDS [HARNESS...] [--build float|q16]
#   bash scripts/fuzz.sh --long RUNS [SECONDS] [HARNESS...] [--build float|q16]
#                                         until RUNS executions (or SECONDS, if given)
#                                         per harness and build, for throughput:
#                                         -O2, and libcpg without comparison tracing
#                                         (see below); starts from the corpus the
#                                         timed runs left in build/fuzz too
#   bash scripts/fuzz.sh --bench          CPU time of a fixed input set (100 seeded
#                                         inputs of 4096 bytes, 10 runs each; median of 5) under
#                                         the timed and the --long build, exec/s
#                                         (FUZZ_SRC=DIR: the harnesses of DIR, e.g.
#                                         an older version, for a comparison)
# Comparison tracing (-fsanitize-coverage=trace-cmp, part of -fsanitize=fuzzer)
# instruments every integer compare, loop counters included: in libcpg's kernel
# loops it took three quarters of the time (perf). --long keeps it in the
# harness and keeps edge coverage, ASan and UBSan everywhere: it finds the same
# faults, the mutator only loses libcpg's compare operands as hints.
# A finding (crash, sanitizer report, failed contract check) stops the run
# with its input in build/fuzz/ and a non-zero exit.
set -euo pipefail
cd "$(dirname "$0")/.."
secs=600
ci=0
long=0
bench=0
secs_set=""
CI_RUNS=20000   # executions per harness and build in --ci (a few seconds each)
harnesses=()
builds=(float q16)
while [ $# -gt 0 ]; do
  case "$1" in
    --ci) ci=1 ;;
    --long) long=$2; shift ;;
    --bench) bench=1 ;;
    --build) builds=("$2"); shift ;;
    [0-9]*) secs=$1; secs_set=1 ;;
    *) harnesses+=("$1") ;;
  esac
  shift
done
[ ${#harnesses[@]} -gt 0 ] || harnesses=(controller modules)
CC=${FUZZ_CC:-clang}
B=build/fuzz
mkdir -p $B
mapfile -t srcs < <(ls libcpg/src/*.c)
# build HARNESS BUILD MODE EXE: MODE "timed" (also --ci) or "long"
build() {
  local def="" opt=-O1 lib=(-fsanitize=fuzzer-no-link,address,undefined) o objs=()
  [ "$2" = q16 ] && def=-DCPG_FIXED_POINT
  [ "$3" = long ] && { opt=-O2; lib+=(-fno-sanitize-coverage=trace-cmp); }
  local flags=(-std=c99 $opt -g -ffp-contract=off -fno-sanitize-recover=all $def -DCPG_USER_ASSERT
    -Ilibcpg/include -Itests/fuzz)
  mkdir -p "$4.o"
  for s in "${srcs[@]}"; do
    o=$4.o/$(basename "$s" .c).o
    $CC "${flags[@]}" "${lib[@]}" -c "$s" -o "$o"
    objs+=("$o")
  done
  $CC "${flags[@]}" -fsanitize=fuzzer,address,undefined "${FUZZ_SRC:-tests/fuzz}/fuzz_$1.c" \
    "${objs[@]}" -lm -o "$4"
}
if [ $bench = 1 ]; then
  # seeded inputs, mostly zero bytes (the nominal value: deep, valid runs) with
  # 2 to 20 % random bytes (perturbations, re-inits, set_weights)
  mkdir -p $B/bench
  python3 - $B/bench <<'PYEOF'
import random, sys
g = random.Random(15)
for i in range(100):
    p = (0.02, 0.05, 0.1, 0.2)[i % 4]
    data = bytes(g.getrandbits(8) if g.random() < p else 0 for _ in range(4096))
    open(f"{sys.argv[1]}/in{i:03d}", "wb").write(data)
PYEOF
  for h in "${harnesses[@]}"; do
    for v in "${builds[@]}"; do
      for m in timed long; do
        build "$h" "$v" $m $B/bench_${h}_${v}_$m
        TIMEFORMAT="%U %S"
        for rep in 1 2 3 4 5; do
          { time $B/bench_${h}_${v}_$m -runs=10 $B/bench/in* >/dev/null 2>&1; } 2>&1
        done | awk '{print $1 + $2}' | sort -n | awk -v n="$h ($v, $m build)" '{c[NR] = $1}
          END {printf "fuzz bench: %s: 1000 executions in %.2f s CPU (median of 5), %.0f exec/s\n",
            n, c[3], 1000 / c[3]}'
      done
    done
  done
  exit 0
fi
total=0
for h in "${harnesses[@]}"; do
  for v in "${builds[@]}"; do
    exe=$B/fuzz_${h}_$v
    mode=timed; [ "$long" != 0 ] && { mode=long; exe=$B/fuzz_${h}_${v}_long; }
    build "$h" "$v" $mode "$exe"
    work=$B/corpus-$h-$v
    # --ci: from the committed corpus alone, whatever earlier runs left
    [ $ci = 1 ] && { work=$B/ci-corpus-$h-$v; rm -rf "$work"; }
    mkdir -p "$work"
    # the long campaign's corpus (tests/fuzz/corpus/<harness>-long.tar.gz, libFuzzer -merge
    # of its float and Q16.16 runs): read only, unpacked afresh for every run
    seeds=("../../tests/fuzz/corpus/$h")
    if [ -f "tests/fuzz/corpus/$h-long.tar.gz" ]; then
      rm -rf "$B/seed-$h-long"; mkdir -p "$B/seed-$h-long"
      tar -xzf "tests/fuzz/corpus/$h-long.tar.gz" -C "$B/seed-$h-long" --strip-components=1
      seeds+=("seed-$h-long")
    fi
    log=$exe.log
    limit=(-max_total_time="$secs")
    run=()
    if [ $ci = 1 ]; then
      echo "fuzz: $h ($v), $CI_RUNS runs from seed 1"
      # Reproducible: a fixed seed and run count, no timed re-read of the work
      # corpus (-reload), and no address randomisation: compares of pointers
      # (NULL checks) feed the mutator's table of compared values, so under
      # ASLR two runs of the same tree part after some thousand inputs.
      limit=(-seed=1 -runs=$CI_RUNS -reload=0)
      if setarch "$(uname -m)" -R true 2>/dev/null; then
        run=(setarch "$(uname -m)" -R)
      else
        echo "fuzz: setarch -R unavailable: this run is not reproducible" >&2
      fi
    elif [ "$long" != 0 ]; then
      echo "fuzz: $h ($v), long build, up to $long runs${secs_set:+ or $secs s}"
      limit=(-runs="$long")
      [ -n "$secs_set" ] && limit+=(-max_total_time="$secs")
    else
      echo "fuzz: $h ($v) for $secs s"
    fi
    cpu0=$(awk '{print $16 + $17}' /proc/$$/stat) # CPU of reaped children [ticks]
    if ! (cd $B && "${run[@]}" "./$(basename "$exe")" "${limit[@]}" -print_final_stats=1 \
        -timeout=10 -rss_limit_mb=2048 "$(basename "$work")" "${seeds[@]}") >"$log" 2>&1; then
      tail -40 "$log"
      echo "fuzz: FINDING in $h ($v), see $log and $B/crash-*" >&2
      exit 1
    fi
    runs=$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}')
    cov=$(grep -Eo 'cov: [0-9]+' "$log" | tail -1 | awk '{print $2}')
    rate=$(grep -E '^stat::average_exec_per_sec' "$log" | awk '{print $2}')
    cpu=$(awk -v c0="$cpu0" -v hz="$(getconf CLK_TCK)" '{printf "%.0f", ($16 + $17 - c0) / hz}' /proc/$$/stat)
    echo "fuzz: $h ($v): $runs executions ($rate exec/s; $cpu s CPU), $cov coverage points, no finding"
    total=$((total + runs))
  done
done
echo "fuzz: total $total executions, no finding"
