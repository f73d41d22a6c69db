#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Firmware checks (called by scripts/test_all.sh):
#  1. cross-builds the Cortex-M4F float image (mps2-an386) and the Cortex-M0
#     Q16.16 image (microbit, stand-in for M0+) with cmake/arm-none-eabi.cmake:
#     M4F -Os with per-source levels (the measured configuration,
#     firmware_stub/CMakeLists.txt CPG_FW_SOURCE_OPT), M0 -O3;
#  2. runs the replay images (N = 25, runtime and on-line learning) under
#     qemu-system-arm and compares their torques with the same firmware loop
#     built for the host (FW_HOST): Q16.16 bit for bit; float within 1e-4 N m
#     (3e-5 of the 3 N m torque limit and 1e-5 rad of tracking error at
#     kp = 8 N m/rad; sin/cos/exp are libcpg's own, so only compiler choices
#     such as newlib's vs glibc's sqrtf call remain);
#  3. nm: the cross-built libcpg.a of both images imports no allocation,
#     stdio, exit or assert; the Q16.16 one no libm and no soft-float routine;
#  4. a header/library scalar mismatch fails to link;
#  5. host agreement of the two builds: DMP outputs over the 10 s closed-loop
#     sensor sequence within 1e-3 rad; on-line RLS learning of the bundled human
#     cycle in Q16.16 within 0.5 deg RMS of the demonstration; the forcing term's
#     kernel-window shortcuts within 1e-3 rad of a float64 evaluation;
#  6. the gated figures (firmware_stub/targets.txt, column ci): QEMU instruction
#     counts, libcpg flash, controller RAM and painted stack, each printed with its
#     limit and margin (deterministic: QEMU -icount); compare.py's own tests;
#  7. the C tests on the emulated cores: Cortex-M4F (mps2-an386) and Cortex-M0
#     (microbit) (FW_TARGET_TESTS=0 skips this, the slow part).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
B=build/firmware
CSV=data/gait/opensim_subject01_walk_right_cycle.csv
[ -f "$CSV" ] || CSV=/work/shared/data/gait/opensim_subject01_walk_right_cycle.csv
QEMU_FLAGS=(-nographic -monitor none -serial none -semihosting-config enable=on,target=native
  -icount shift=0,sleep=off)
M0_FLAGS="-mcpu=cortex-m0 -mthumb -mfloat-abi=soft"

echo "== firmware: host libraries (float, Q16.16)"
for v in float q16; do
  fp=OFF; [ $v = q16 ] && fp=ON
  cmake -S . -B $B/host-$v -G Ninja -DCMAKE_BUILD_TYPE=Release -DCPG_FIXED_POINT=$fp \
    -DCPG_BUILD_TESTS=OFF -DCPG_BUILD_SIM=OFF -DCPG_BUILD_BENCH=OFF -DCPG_WARNINGS_AS_ERRORS=ON >/dev/null
  cmake --build $B/host-$v --target cpg -j2 >/dev/null
  def=""; [ $v = q16 ] && def=-DCPG_FIXED_POINT
  # l0, l1: the images' walking defaults (coupling k_c 8); l1p: learning, the paper's k_c 0;
  # l0i: the runtime loop initialised on the MCU instead of restoring the image (FW_INIT);
  # ls: the sim's walking defaults (level calibration, retraction, foot placement; FW_SIM)
  for cfg in l0:0:0:0:0 l0i:0:0:1:0 l1:1:0:1:0 l1p:1:1:1:0 ls:0:0:0:1; do
    IFS=: read -r tag learn paper init simdef <<<"$cfg"
    cc -std=c99 -O2 -ffp-contract=off $def -DFW_HOST -DFW_N_BASIS=25 -DFW_LEARN=$learn \
      -DFW_PAPER=$paper -DFW_SIM=$simdef -DFW_INIT=$init -Ifirmware_stub -Ifirmware_stub/data -Ilibcpg/include firmware_stub/main.c \
      firmware_stub/hal_replay.c $B/host-$v/libcpg/libcpg.a -lm -o $B/host-$v/fw_host_$tag
    $B/host-$v/fw_host_$tag > $B/host-$v/replay_$tag.log
  done
  cc -std=gnu99 -O2 -ffp-contract=off $def -Ilibcpg/include -Ifirmware_stub/tools -Ifirmware_stub/data \
    firmware_stub/tools/agree.c firmware_stub/tools/fw_demo.c $B/host-$v/libcpg/libcpg.a -lm \
    -o $B/host-$v/agree
done

echo "== firmware: cross builds (Cortex-M4F float, Cortex-M0 Q16.16)"
cmake -S . -B $B/m4 -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake \
  -DCMAKE_BUILD_TYPE=MinSizeRel -DCPG_FW_SOURCE_OPT=default -DCPG_BUILD_TESTS=OFF -DCPG_WARNINGS_AS_ERRORS=ON >/dev/null 2>&1
cmake -S . -B $B/m0 -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake \
  -DCMAKE_BUILD_TYPE=Release -DCPG_BUILD_TESTS=OFF -DCPG_WARNINGS_AS_ERRORS=ON \
  -DCPG_FIXED_POINT=ON "-DCPG_ARM_CPU_FLAGS=$M0_FLAGS" >/dev/null 2>&1
# the runtime product image: on-line learning compiled out (CPG_ONLINE_LEARNING=OFF)
cmake -S . -B $B/m4-runtime -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake \
  -DCMAKE_BUILD_TYPE=MinSizeRel -DCPG_FW_SOURCE_OPT=default -DCPG_BUILD_TESTS=OFF \
  -DCPG_ONLINE_LEARNING=OFF -DCPG_WARNINGS_AS_ERRORS=ON >/dev/null 2>&1
cmake --build $B/m4 -j2 >/dev/null
cmake --build $B/m0 -j2 >/dev/null
cmake --build $B/m4-runtime -j2 --target cpg_fw cpg_fw_sim >/dev/null

fail=0
echo "== firmware: the controller images (data/fw_image*.h) are those tools/gen_images.sh prints,"
echo "   and restoring one ticks as the controller init makes (host, both builds, bit for bit)"
mkdir -p $B/images
bash firmware_stub/tools/gen_images.sh $B/images
for f in $B/images/*.h; do
  if diff -q "$f" "firmware_stub/data/$(basename "$f")" > /dev/null; then
    echo "$(basename "$f"): as generated"
  else
    echo "$(basename "$f") differs from what gen_images.sh prints: run bash firmware_stub/tools/gen_images.sh firmware_stub/data"; fail=1
  fi
done
for v in float q16; do
  echo -n "host $v, image restored vs init: "
  "$PY" firmware_stub/tools/compare.py exact $B/host-$v/replay_l0.log $B/host-$v/replay_l0i.log || fail=1
done

echo "== firmware: compare.py refuses NaN, inf, missing/extra lines, empty logs; figures.py gates fail above a limit"
"$PY" firmware_stub/tools/test_compare.py || fail=1
"$PY" firmware_stub/tools/test_figures.py || fail=1

echo "== firmware: flash budget of libcpg in the learning-capable images (recorded with headroom;"
echo "   the M4F runtime image is gated with the other figures below)"
# (m4 9,216 -> 10,300 B when sin/cos/exp moved into libcpg, image 3.8 KB smaller; m0 36,864 ->
# 39,600 B for the inline Cortex-M0 fast paths cpg_mul_unit and cpg_recip, 2.3 KB; m4 10,300 ->
# 10,700 B and m0 39,600 -> 41,200 B (10,442 and 40,260 B reached) when the tick lost its
# 41-entry activation buffer: the RLS update recomputes the kernels of its phase (cpg_lwr_update,
# 0.4 KB on the M4F) and the cold paths moved out of line, for a tick stack under 512 B)
# (issue 12, the hip level calibration: m4 10,700 -> 11,210, m0 41,200 -> 43,216 B, the
# measured 10,990 / 42,368 B plus 2 %)
for t in m4:11210 m0:43216; do
  IFS=: read -r core budget <<<"$t"
  fl=$("$PY" firmware_stub/tools/mapsize.py $B/$core/firmware_stub/cpg_fw.map | awk '{print $12}')
  if [ "$fl" -le "$budget" ]; then echo "$core: libcpg flash $fl B <= budget $budget B"
  else echo "$core: libcpg flash $fl B exceeds the budget $budget B"; fail=1; fi
done

echo "== firmware: QEMU replays against the host build"
# float: within 1e-4 N m, every replay (learning and the phase coupling included): sin, cos
# and exp are libcpg's own (scalar.h), so host and target no longer differ by the ulp of
# two libms that the learning and the coupling used to amplify to 3e-4 N m
# (cpg_fw_sim: the level calibration, the retraction and the placement act; the replay's
# kinematic walk crosses place_speed, so the placement shifts in part of its ticks)
for cfg in cpg_fw:l0 cpg_fw_n25_learn:l1 cpg_fw_n25_learn_paper:l1p cpg_fw_sim:ls; do
  IFS=: read -r img tag <<<"$cfg"
  timeout 600 qemu-system-arm -M microbit "${QEMU_FLAGS[@]}" -kernel $B/m0/firmware_stub/$img.elf \
    > $B/m0/$img.log 2>&1 || { echo "qemu microbit $img failed"; fail=1; }
  timeout 600 qemu-system-arm -M mps2-an386 "${QEMU_FLAGS[@]}" -kernel $B/m4/firmware_stub/$img.elf \
    > $B/m4/$img.log 2>&1 || { echo "qemu mps2-an386 $img failed"; fail=1; }
  grep -q "^SAFE_STOP reason=1 tick=10000" $B/m0/$img.log || { echo "M0 $img: no safe stop"; fail=1; }
  grep -q "^SAFE_STOP reason=1 tick=10000" $B/m4/$img.log || { echo "M4 $img: no safe stop"; fail=1; }
  echo -n "M0 Q16.16 $img vs host Q16.16: "
  "$PY" firmware_stub/tools/compare.py exact $B/m0/$img.log $B/host-q16/replay_$tag.log || fail=1
  echo -n "M4F float $img vs host float: "
  "$PY" firmware_stub/tools/compare.py float $B/m4/$img.log $B/host-float/replay_$tag.log 1e-4 || fail=1
done

for cfg in cpg_fw:l0 cpg_fw_sim:ls; do
  IFS=: read -r img tag <<<"$cfg"
  timeout 600 qemu-system-arm -M mps2-an386 "${QEMU_FLAGS[@]}" -kernel $B/m4-runtime/firmware_stub/$img.elf \
    > $B/m4-runtime/$img.log 2>&1 || { echo "qemu mps2-an386 runtime $img failed"; fail=1; }
  echo -n "M4F float $img (learning compiled out) vs host float: "
  "$PY" firmware_stub/tools/compare.py float $B/m4-runtime/$img.log $B/host-float/replay_$tag.log 1e-4 || fail=1
done

echo "== firmware: M4F replay against the independent float64 reference (tests/reference/controller_ref.py)"
# 1e-3 N m: 3e-4 of the 3 N m torque limit, 1.2e-4 rad of tracking at kp = 8 N m/rad; float32
# state and the kernel window (lwr.h) against float64 and eq (6) over all kernels stay below
# 6e-4 N m over the whole replay. The reference with k_c = 7.5 instead of 8 must fail
# (0.3 N m), so the check can see a logic error of that size.
"$PY" tests/reference/controller_ref.py firmware_stub/data/fw_model25.h firmware_stub/data/fw_replay.h \
  $B/ref_kc8.txt 8.0
"$PY" tests/reference/controller_ref.py firmware_stub/data/fw_model25.h firmware_stub/data/fw_replay.h \
  $B/ref_kc7.5.txt 7.5
echo -n "M4F float cpg_fw (runtime image) vs float64 reference: "
"$PY" firmware_stub/tools/compare.py ref $B/m4-runtime/cpg_fw.log $B/ref_kc8.txt 1e-3 || fail=1
if "$PY" firmware_stub/tools/compare.py ref $B/m4-runtime/cpg_fw.log $B/ref_kc7.5.txt 1e-3 > /dev/null; then
  echo "the reference with k_c 7.5 matched the k_c 8 image: the check cannot see a logic error"; fail=1
else
  echo "the reference with k_c 7.5 is refused, as it must be"
fi

echo "== firmware: gated figures (firmware_stub/targets.txt; CI gate, margin, shortfall to the embedded target)"
if "$PY" firmware_stub/tools/figures.py collect $B $B/figures.json; then
  "$PY" firmware_stub/tools/figures.py gate ci $B/figures.json || fail=1
else
  fail=1
fi

echo "== firmware: nm checks of the cross-built libcpg.a"
forbidden='^(malloc|calloc|realloc|free|printf|fprintf|sprintf|puts|putchar|abort|exit|_exit|assert|__assert_func)$'
# symbols the archive imports: undefined in some member and defined in none
imports() {
  comm -23 <(arm-none-eabi-nm -u "$1" | awk 'NF>=2 {print $2}' | sort -u) \
    <(arm-none-eabi-nm --defined-only "$1" | awk 'NF>=3 {print $3}' | sort -u)
}
for t in m4 m0; do
  und=$(imports $B/$t/libcpg/libcpg.a)
  if echo "$und" | grep -Eq "$forbidden"; then
    echo "$t libcpg.a imports: $(echo "$und" | grep -E "$forbidden" | tr '\n' ' ')"; fail=1
  else
    echo "$t libcpg.a: no allocation/stdio/exit/assert (imports: $(echo "$und" | tr '\n' ' '))"
  fi
done
und=$(imports $B/m0/libcpg/libcpg.a)
if echo "$und" | grep -Eq '^(__aeabi_[fd]|__aeabi_[ui]*[2][fd]|.*(sin|cos|exp|sqrt|log|floor|fabs)f?$)'; then
  echo "m0 libcpg.a imports libm or soft-float: $und"; fail=1
else
  echo "m0 libcpg.a: no libm, no soft-float (links with -nostdlib + libgcc)"
fi

echo "== firmware: header/library mismatch fails to link"
cat > $B/mismatch.c <<'CEOF'
#include "cpg/cpg.h"
int main(void)
{
    cpg_osc osc;
    cpg_osc_def d = cpg_osc_default_def();
    return (int)cpg_osc_init(&osc, &d);
}
CEOF
if cc -std=c99 -DCPG_FIXED_POINT -Ilibcpg/include $B/mismatch.c $B/host-float/libcpg/libcpg.a -lm \
    -o $B/mismatch 2>/dev/null; then echo "fixed header + float library linked"; fail=1; fi
if cc -std=c99 -Ilibcpg/include $B/mismatch.c $B/host-q16/libcpg/libcpg.a -lm \
    -o $B/mismatch 2>/dev/null; then echo "float header + fixed library linked"; fail=1; fi
cc -std=c99 -DCPG_FIXED_POINT -Ilibcpg/include $B/mismatch.c $B/host-q16/libcpg/libcpg.a -o $B/mismatch
echo "mismatched builds fail to link; matched builds link"

echo "== firmware: float vs Q16.16 agreement on the host"
$B/host-float/agree replay > $B/agree_float.txt
$B/host-q16/agree replay > $B/agree_q16.txt
"$PY" firmware_stub/tools/compare.py agree $B/agree_float.txt $B/agree_q16.txt 1e-3 || fail=1
# exactly a hip and a knee line per build, each RMS a plain number <= 0.5 deg (a NaN, an inf,
# a missing line or an empty output fails)
for v in float q16; do
  $B/host-$v/agree rls "$CSV" | tee $B/rls_$v.txt | sed "s/^/$v /"
  awk '$2 == "hip" || $2 == "knee" { if ($4 ~ /^[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?$/ && $4 + 0 <= 0.5) ok++ }
       END { exit !(ok == 2 && NR == 2) }' $B/rls_$v.txt \
    || { echo "$v RLS learning: not two finite RMS figures <= 0.5 deg"; fail=1; }
done
# the kernel-window shortcuts against a float64 evaluation of the models (N = 25, 50), each
# build's error <= 1e-3 rad (firmware_stub/tools/shortcuts.c)
for v in float q16; do
  cc -std=gnu99 -O2 -ffp-contract=off $([ $v = q16 ] && echo -DCPG_FIXED_POINT) -Ilibcpg/include \
    -Ifirmware_stub/data firmware_stub/tools/shortcuts.c $B/host-$v/libcpg/libcpg.a -lm -o $B/host-$v/shortcuts
  $B/host-$v/shortcuts | sed "s/^SHORTCUT /$v /" || fail=1
done

if [ "${FW_TARGET_TESTS:-1}" != 0 ]; then
  # the C test suite itself on the emulated cores (tests/CMakeLists.txt, CPG_TEST_ON_TARGET):
  # Cortex-M4F code (float + Q16.16) on mps2-an386, Cortex-M0 code (Q16.16 with the 32-bit
  # arithmetic, and soft float) on the microbit's Cortex-M0 (cmake/arm-none-eabi.cmake
  # CPG_QEMU_MACHINE). FW_TARGET_TESTS=0 skips.
  echo "== firmware: C tests on the emulated Cortex-M4F (mps2-an386) and Cortex-M0 (microbit)"
  for t in m4 m0; do
    extra=(-DCPG_QEMU_MACHINE=mps2-an386)
    [ $t = m0 ] && extra=(-DCPG_FIXED_POINT=ON "-DCPG_ARM_CPU_FLAGS=$M0_FLAGS" -DCPG_QEMU_MACHINE=microbit)
    cmake -S . -B $B/tests-$t -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake \
      -DCMAKE_BUILD_TYPE=Release -DCPG_BUILD_FIRMWARE=OFF -DCPG_WARNINGS_AS_ERRORS=ON "${extra[@]}" \
      > $B/tests-$t.cmake.log 2>&1 || { cat $B/tests-$t.cmake.log; fail=1; continue; }
    cmake --build $B/tests-$t -j2 > $B/tests-$t.build.log 2>&1 || { tail -20 $B/tests-$t.build.log; fail=1; continue; }
    m=mps2-an386; [ $t = m0 ] && m=microbit
    grep -q "\"-M\" \"$m\"" $B/tests-$t/tests/CTestTestfile.cmake || { echo "$t: tests not run on $m"; fail=1; }
    if ctest --test-dir $B/tests-$t -j2 --timeout 300 > $B/tests-$t.ctest.log 2>&1; then
      echo "$t: $(grep 'tests passed' $B/tests-$t.ctest.log)"
    else
      grep -E "Failed|tests passed" $B/tests-$t.ctest.log; fail=1
    fi
  done
fi

[ $fail = 0 ] && echo "test_firmware: all checks passed" || { echo "test_firmware: FAILED"; exit 1; }
