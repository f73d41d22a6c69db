#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs everything libcpg needs on a fresh Debian 12 machine, as root or as a user with
# sudo: Debian packages with apt-get, Python packages with pip into the project's virtual
# environment (.venv/, see scripts/env.sh). Idempotent: skips what is already there.
# Stops with the failing command and a non-zero exit when any install fails.
set -euo pipefail
source "$(dirname "$0")/env.sh"

SUDO=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: not root and no sudo: cannot install Debian packages" >&2; exit 1; }
  SUDO=(sudo)
fi
run() {  # runs a command; on failure names it and stops
  "$@" || { rc=$?; echo "setup: FAILED (exit $rc): $*" >&2; exit "$rc"; }
}

APT_PKGS="ca-certificates build-essential cmake ninja-build pkg-config git libbox2d-dev gcc-arm-none-eabi \
libnewlib-arm-none-eabi binutils-arm-none-eabi qemu-system-arm python3 python3-dev python3-venv \
clang-format clang libclang-rt-14-dev gcovr"
missing=""
for p in $APT_PKGS; do
  dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "setup: installing Debian packages:$missing"
  run "${SUDO[@]}" apt-get update -qq
  run "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing
fi

# Debian's interpreter, not whatever python3 comes first on PATH: python3-dev and the venv
# module above belong to it.
BASE_PY=${CPG_BASE_PYTHON:-/usr/bin/python3}
if [ ! -x "$PY" ]; then
  echo "setup: creating the virtual environment $CPG_VENV ($BASE_PY)"
  run "$BASE_PY" -m venv "$CPG_VENV"
fi
# gymnasium: the optional extra cpg.gym (tested in CI); Box2D and pygame: Gymnasium's
# BipedalWalker-v3, which bench/gym_speed.py runs beside it
PY_PKGS="cffi numpy matplotlib pytest hypothesis pillow setuptools wheel build gymnasium==1.4.0 \
Box2D==2.3.10 pygame"
PY_MODS="cffi numpy matplotlib pytest hypothesis PIL setuptools wheel build gymnasium Box2D pygame"
need=""
for m in $PY_MODS; do
  "$PY" -c "import $m" >/dev/null 2>&1 || need=1
done
if [ -n "$need" ]; then
  echo "setup: installing Python packages into $CPG_VENV: $PY_PKGS"
  run "$PY" -m pip install -q --disable-pip-version-check $PY_PKGS
fi
for m in $PY_MODS; do
  "$PY" -c "import $m" >/dev/null 2>&1 || { echo "setup: FAILED: $PY cannot import $m" >&2; exit 1; }
done
echo "setup: ok ($("$PY" --version), $CPG_VENV)"
