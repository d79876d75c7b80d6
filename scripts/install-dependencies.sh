#!/usr/bin/env bash
# Installs Eunoe's build and test dependencies from Debian 12 packages (doc/ARCHITECTURE.md:
# the stack is decided; add nothing here without a reason in doc/).
set -euo pipefail
cd "$(dirname "$0")/.."
SUDO=""
if [ "$(id -u)" != "0" ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
pkgs=(libdeal.ii-dev libeigen3-dev cmake make g++ numdiff openmpi-bin libopenmpi-dev
      python3 python3-pip python3-venv
      libgl1 libxrender1) # the last two: VTK (pyvista) needs them to import
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
# LIGGGHTS is only a reference for benchmarks (never linked); install it with
#   EUNOE_WITH_LIGGGHTS=1 scripts/install-dependencies.sh
if [ "${EUNOE_WITH_LIGGGHTS:-0}" = "1" ]; then
  $SUDO apt-get install -y -q --no-install-recommends liggghts
fi
# Python tools of contrib/ (post-processing, plots) in a virtual environment.
if [ -f scripts/install-python-dependencies.sh ]; then
  bash scripts/install-python-dependencies.sh
fi
