#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The examples as a user runs them (called by scripts/test_all.sh; needs the cpg package
# installed in the venv, as scripts/test_python.sh leaves it):
#  1. libcpg installed with `cmake --install` into a prefix; examples/c built against it
#     with find_package(cpg), and again with pkg-config, and run;
#  2. the Python examples (examples/python/*.py: gym_residual.py needs the gymnasium extra,
#     which scripts/setup.sh installs), run from outside the repository, writing under
#     build/examples.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
B="$CPG_ROOT/build/examples"
rm -rf "$B"; mkdir -p "$B/model"

echo "== examples: libcpg installed into a prefix (cmake --install)"
cmake -S . -B "$B/libcpg" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCPG_BUILD_TESTS=OFF \
  -DCPG_BUILD_SIM=OFF -DCPG_BUILD_BENCH=OFF -DCPG_WARNINGS_AS_ERRORS=ON > /dev/null
cmake --build "$B/libcpg" -j2 > /dev/null
cmake --install "$B/libcpg" --prefix "$B/prefix" > /dev/null
"$PY" -m cpg fit --out "$B/model/gait.cpgmodel" > /dev/null
"$PY" -m cpg export-header "$B/model/gait.cpgmodel" -o "$B/model/gait_model.h"

echo "== examples: examples/c with find_package(cpg)"
cmake -S examples/c -B "$B/c" -G Ninja -DCMAKE_PREFIX_PATH="$B/prefix" \
  -DCPG_MODEL_HEADER_DIR="$B/model" > /dev/null
cmake --build "$B/c" > /dev/null
"$B/c/controller_demo"

echo "== examples: examples/c with pkg-config"
PKG_CONFIG_PATH="$B/prefix/lib/pkgconfig:$B/prefix/lib/x86_64-linux-gnu/pkgconfig" \
  cc -std=c99 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -I"$B/model" examples/c/controller_demo.c \
  $(PKG_CONFIG_PATH="$B/prefix/lib/pkgconfig:$B/prefix/lib/x86_64-linux-gnu/pkgconfig" pkg-config --cflags --libs cpg) \
  -lm -o "$B/controller_demo_pc"
"$B/controller_demo_pc" | tail -1

for ex in examples/python/*.py; do
  echo "== examples: $ex"
  (cd "$B" && MPLBACKEND=Agg "$PY" "$CPG_ROOT/$ex" --out "$B/$(basename "$ex" .py)")
done
echo "test_examples: ok"
