#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs every test of the project: setup, C build with warnings as errors, ctest
# (normal and sanitizer builds), the no-alloc check, the Python tests, the examples,
# the Python distribution, the CMake subproject, and the firmware cross builds under
# QEMU. Each area's own script runs if present.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

echo "== clang-format check"
bash scripts/check_format.sh

echo "== C build (float, warnings as errors) and ctest"
cmake -S . -B build/ci -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCPG_WARNINGS_AS_ERRORS=ON >/dev/null
cmake --build build/ci
ctest --test-dir build/ci --output-on-failure

echo "== C build with AddressSanitizer + UndefinedBehaviorSanitizer, ctest"
cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCPG_SANITIZE=ON \
  -DCPG_WARNINGS_AS_ERRORS=ON -DCPG_BUILD_BENCH=OFF >/dev/null
cmake --build build/asan
ctest --test-dir build/asan --output-on-failure

if [ -f scripts/test_python.sh ]; then
  echo "== python tests against the Q16.16 build"
  CPG_FIXED_POINT=1 bash scripts/test_python.sh
  echo "== python tests against the float build (left installed)"
  bash scripts/test_python.sh
fi
echo "== examples: C against the installed library (find_package, pkg-config), Python"
bash scripts/test_examples.sh
echo "== the Python distribution: sdist and wheel in clean venvs"
bash scripts/test_package.sh
echo "== CMake subproject without Box2D: only the library builds"
bash scripts/test_subproject.sh
if [ -f scripts/test_firmware.sh ]; then
  echo "== firmware: cross builds under QEMU"
  bash scripts/test_firmware.sh
fi
if [ -f scripts/fuzz.sh ]; then
  echo "== libFuzzer harnesses, 20,000 runs each from seed 1 on the committed corpus; libcpg branch coverage gate"
  bash scripts/fuzz.sh --ci
  bash scripts/coverage.sh
fi
echo "== robustness benchmark, quick mode (python -m cpg.robustness --quick, seconds)"
bash -c 'source scripts/env.sh && "$PY" -m cpg.robustness --quick --no-figures >/dev/null'
echo "test_all: all tests passed"
