#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Regenerates the firmware's data headers (run from anywhere; needs the cpg
# Python package and a host C compiler):
#   data/fw_model25.h, data/fw_model50.h  batch LWR fit of the bundled human
#       cycle (python -m cpg fit, defaults: von Mises h = 5.6 N, alpha_z 20,
#       beta_z 5) exported with python -m cpg export-header;
#   data/fw_replay.h  the closed-loop sensor sequence of tools/gen_replay.c
#       (libcpg float build driven by the N = 25 model on a kinematic leg model).
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/env.sh
CSV=data/gait/opensim_subject01_walk_right_cycle.csv
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
for n in 25 50; do
  "$PY" -m cpg fit "$CSV" -N $n --out "$T/m$n.cpgmodel" > /dev/null
  "$PY" -m cpg export-header "$T/m$n.cpgmodel" -o firmware_stub/data/fw_model$n.h --prefix fw_model$n
done
cc -std=c99 -O2 -ffp-contract=off -Ilibcpg/include -Ifirmware_stub/data \
  firmware_stub/tools/gen_replay.c libcpg/src/*.c -lm -o "$T/gen_replay"
"$T/gen_replay" firmware_stub/data/fw_replay.h
bash firmware_stub/tools/gen_images.sh firmware_stub/data
