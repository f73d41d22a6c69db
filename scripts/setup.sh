#!/usr/bin/env bash
# Installs everything libcpg needs on a fresh Debian 12 machine (run as root;
# uses sudo otherwise). Idempotent: skips what is already there.
set -euo pipefail
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"

APT_PKGS="build-essential cmake ninja-build pkg-config libbox2d-dev gcc-arm-none-eabi \
libnewlib-arm-none-eabi qemu-system-arm binutils-arm-none-eabi python3-dev python3-pip \
clang-format"
missing=""
for p in $APT_PKGS; do
  dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "setup: installing Debian packages:$missing"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $missing >/dev/null
fi

PY=${PYTHON:-python3}
need_pip=""
for m in cffi numpy matplotlib pytest hypothesis PIL wheel setuptools; do
  $PY -c "import $m" >/dev/null 2>&1 || need_pip=1
done
if [ -n "$need_pip" ]; then
  echo "setup: installing Python packages"
  $PY -m pip install -q cffi numpy matplotlib pytest hypothesis pillow setuptools wheel 2>&1 \
    | grep -v "Running pip as the 'root' user" || true
fi
echo "setup: ok"
