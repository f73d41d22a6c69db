#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Firmware measurements (a benchmark, not a test): prints the embedded figures
# with their targets and margins and exits 1 when any target fails
# (firmware_stub/targets.txt; CI, scripts/test_firmware.sh, gates the same
# deterministic figures at its own column). Instructions per tick come from QEMU
# with -icount shift=0 (one instruction per virtual ns) and the SysTick counter
# read around cpg_controller_tick, calibrated by a loop of known length.
# Instructions are not cycles: QEMU models no pipeline, flash wait states or
# multiply/divide latencies; the cycle figures are estimates
# (firmware_stub/tools/cycles.py: instruction classes of a trace times a per-class
# table). Resolution: 40 instructions per SysTick count on mps2-an386 (25 MHz),
# 62.5 on microbit (16 MHz); the means average over 10 000 ticks, a max is good
# to one count. The images run the walking defaults (phase coupling k_c 8 /s).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
B=build/firmware
QEMU_FLAGS=(-nographic -monitor none -serial none -semihosting-config enable=on,target=native
  -icount shift=0,sleep=off)
M0_FLAGS="-mcpu=cortex-m0 -mthumb -mfloat-abi=soft"
cfg() { # dir build-type extra-args...
  local d=$1 bt=$2; shift 2
  cmake -S . -B "$d" -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake \
    -DCMAKE_BUILD_TYPE="$bt" -DCPG_BUILD_TESTS=OFF -DCPG_WARNINGS_AS_ERRORS=ON "$@" > "$d.cmake.log" 2>&1 \
    || { cat "$d.cmake.log"; exit 1; }
  cmake --build "$d" -j2 > "$d.build.log" 2>&1 || { cat "$d.build.log"; exit 1; }
}
mkdir -p $B
# the M4F configuration: -Os (MinSizeRel) with the per-source levels of
# CPG_FW_SOURCE_OPT=default (firmware_stub/CMakeLists.txt); m4-O3 and m4-Os are
# the references
cfg $B/m4 MinSizeRel -DCPG_FW_SOURCE_OPT=default
# the runtime product build: on-line learning compiled out
cfg $B/m4-runtime MinSizeRel -DCPG_FW_SOURCE_OPT=default -DCPG_ONLINE_LEARNING=OFF
cfg $B/m4-O3 Release -DCPG_FW_SOURCE_OPT=
cfg $B/m4-Os MinSizeRel -DCPG_FW_SOURCE_OPT=
cfg $B/m0 Release -DCPG_FIXED_POINT=ON "-DCPG_ARM_CPU_FLAGS=$M0_FLAGS"

run() { # machine dir image -> log; prints "mean max"
  timeout 900 qemu-system-arm -M "$1" "${QEMU_FLAGS[@]}" -kernel "$2/firmware_stub/$3.elf" \
    > "$2/$3.log" 2>&1
  grep -q "^SAFE_STOP reason=1 tick=10000" "$2/$3.log" || { echo "$2 $3: no safe stop" >&2; exit 1; }
  grep '^STATS' "$2/$3.log" | awk '{print $(NF-4), $(NF-3)}'
}

echo "libcpg firmware figures ($(date -u +%Y-%m-%d), qemu-system-arm $(qemu-system-arm --version | head -1 | awk '{print $4}'), $(arm-none-eabi-gcc --version | head -1))"
echo "M4F: Cortex-M4F float, mps2-an386, -Os (MinSizeRel) + per-source levels (CPG_FW_SOURCE_OPT=default);" \
  "M0: Cortex-M0 Q16.16, microbit, -O3 (Release); 4 joints, walking defaults (k_c 8 /s)"
echo
printf "%-44s %8s %8s\n" "instructions per tick (QEMU)" "mean" "max"
for e in "M4F N=25 runtime image (learning compiled out):mps2-an386:m4-runtime:cpg_fw" \
         "M4F N=25 runtime:mps2-an386:m4:cpg_fw" \
         "M4F N=25 runtime, paper k_c 0:mps2-an386:m4:cpg_fw_paper" \
         "M4F N=25 runtime image, the sim's defaults:mps2-an386:m4-runtime:cpg_fw_sim" \
         "M4F N=25 RLS learning:mps2-an386:m4:cpg_fw_n25_learn" \
         "M4F N=50 runtime:mps2-an386:m4:cpg_fw_n50" \
         "M4F N=50 RLS learning:mps2-an386:m4:cpg_fw_n50_learn" \
         "M4F N=25 runtime, -O3 (m4-O3):mps2-an386:m4-O3:cpg_fw" \
         "M4F N=25 runtime, -Os (m4-Os):mps2-an386:m4-Os:cpg_fw" \
         "M0 N=25 runtime:microbit:m0:cpg_fw" \
         "M0 N=25 runtime, paper k_c 0:microbit:m0:cpg_fw_paper" \
         "M0 N=25 runtime, the sim's defaults:microbit:m0:cpg_fw_sim" \
         "M0 N=25 RLS learning:microbit:m0:cpg_fw_n25_learn" \
         "M0 N=50 runtime:microbit:m0:cpg_fw_n50" \
         "M0 N=50 RLS learning:microbit:m0:cpg_fw_n50_learn"; do
  IFS=: read -r label machine dir img <<<"$e"
  read -r mean max <<<"$(run "$machine" $B/$dir "$img")"
  printf "%-44s %8s %8s\n" "$label" "$mean" "$max"
done
echo
echo "cycle ESTIMATES (firmware_stub/tools/cycles.py: trace of ticks 1000..2199, instruction classes x"
echo "per-class table, zero-wait-state memory; share of a 1 ms tick at 168 MHz M4F / 48 MHz M0)"
: > $B/cycles.txt
for e in m4_runtime_mean:m4:mps2-an386:m4-runtime:cpg_fw m4_learn_mean:m4:mps2-an386:m4:cpg_fw_n25_learn \
         m0_runtime_mean:m0:microbit:m0:cpg_fw m0_learn_mean:m0:microbit:m0:cpg_fw_n25_learn; do
  IFS=: read -r fig core machine dir img <<<"$e"
  line=$("$PY" firmware_stub/tools/cycles.py $core $machine $B/$dir/firmware_stub/$img.elf arm-none-eabi-objdump)
  echo "$fig $line" >> $B/cycles.txt
  echo "  $dir/$img: $line"
done
echo
echo "memory (bytes)"
for t in m4-runtime m4 m4-O3 m4-Os m0; do
  lib=$("$PY" firmware_stub/tools/mapsize.py $B/$t/firmware_stub/cpg_fw.map)
  libfl=$(echo "$lib" | awk '{print $12}')
  libram=$(echo "$lib" | awk '{print $14}')
  read -r text data bss <<<"$(arm-none-eabi-size $B/$t/firmware_stub/cpg_fw.elf | tail -1 | awk '{print $1, $2, $3}')"
  echo "  $t: libcpg in the image: flash $libfl, static RAM $libram;" \
    "whole replay image: flash (text+data) $((text + data)), static RAM (data+bss) $((data + bss))"
done
echo "  m4-runtime libcpg text by reach (firmware_stub/tools/flashsplit.py):" \
  "$("$PY" firmware_stub/tools/flashsplit.py $B/m4-runtime/firmware_stub/cpg_fw.elf \
    $B/m4-runtime/libcpg/libcpg.a arm-none-eabi-objdump)"
for t in m4:cpg_fw_n25_learn m4:cpg_fw_n50 m0:cpg_fw_n25_learn; do
  IFS=: read -r d img <<<"$t"
  echo "  controller state $d $img, sizeof(cpg_controller) + storage: $(grep '^MODEL' $B/$d/$img.log | awk '{print $NF}')"
done
echo
echo "gated figures against the embedded targets (firmware_stub/targets.txt; painted stack: main.c)"
"$PY" firmware_stub/tools/figures.py collect $B $B/figures.json
verdict=0
"$PY" firmware_stub/tools/figures.py gate target $B/figures.json || verdict=1
echo
echo "the same as the README table (firmware_stub/tools/figures.py markdown)"
"$PY" firmware_stub/tools/figures.py markdown $B/figures.json $B/cycles.txt
echo

echo "stack per tick, static (gcc -fstack-usage + call graph; libm/libgcc frames count 0, so the gated figure is the painted one above)"
for t in m4 m0; do
  "$PY" firmware_stub/tools/stack.py $B/$t/firmware_stub/cpg_fw_n25_learn.elf arm-none-eabi-objdump $B/$t \
    | sed "s/^/  $t: /"
done
echo
echo "no-alloc check (nm -u of the cross-built libcpg.a, minus its own definitions)"
for t in m4 m0; do
  imp=$(comm -23 <(arm-none-eabi-nm -u $B/$t/libcpg/libcpg.a | awk 'NF>=2 {print $2}' | sort -u) \
    <(arm-none-eabi-nm --defined-only $B/$t/libcpg/libcpg.a | awk 'NF>=3 {print $3}' | sort -u) | tr '\n' ' ')
  bad=$(echo "$imp" | tr ' ' '\n' | grep -E '^(malloc|calloc|realloc|free|printf|puts|abort|exit|assert|__assert_func)$' || true)
  echo "  $t imports: $imp-> $([ -z "$bad" ] && echo 'no allocation/stdio/exit/assert' || echo "FORBIDDEN: $bad")"
done
echo
echo "primitive costs, instructions per call"
for t in m4 m0; do
  m=mps2-an386; [ $t = m0 ] && m=microbit
  timeout 120 qemu-system-arm -M $m "${QEMU_FLAGS[@]}" -kernel $B/$t/firmware_stub/cpg_fw_ops.elf 2>&1 \
    | awk -v t=$t 'BEGIN {printf "  %s:", t} /^OPS/ {v[$3] = $4} END {
        for (k in v) if (k != "loop") printf " %s %.0f", k, (v[k] - v["loop"]) / 10; print "" }'
done
echo
echo "accuracy cost of the shortcuts (host, forcing term f of the bundled model, r = 0.7)"
for v in float q16; do
  def=""; [ $v = q16 ] && def=-DCPG_FIXED_POINT
  mkdir -p $B/host-$v
  cmake -S . -B $B/host-$v -G Ninja -DCMAKE_BUILD_TYPE=Release -DCPG_FIXED_POINT=$([ $v = q16 ] && echo ON || echo OFF) \
    -DCPG_BUILD_TESTS=OFF -DCPG_BUILD_SIM=OFF -DCPG_BUILD_BENCH=OFF > /dev/null 2>&1
  cmake --build $B/host-$v --target cpg -j2 > /dev/null
  cc -std=gnu99 -O2 -ffp-contract=off $def -Ilibcpg/include -Ifirmware_stub/data firmware_stub/tools/shortcuts.c \
    $B/host-$v/libcpg/libcpg.a -lm -o $B/host-$v/shortcuts
  $B/host-$v/shortcuts > $B/host-$v/shortcuts.txt || verdict=1
  sed 's/^SHORTCUT /  /' $B/host-$v/shortcuts.txt
done
echo
[ $verdict = 0 ] && echo "bench_firmware: every target met" \
  || { echo "bench_firmware: targets FAILED (see the table above)"; exit 1; }
