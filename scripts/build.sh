#!/usr/bin/env bash
# Configures and builds Eunoe (Release) in ./build. Usage: scripts/build.sh [make targets]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${EUNOE_JOBS:-$(nproc)}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.cmake.log 2>&1 || { cat build.cmake.log; exit 1; }
rm -f build.cmake.log
cmake --build build -j"$jobs" ${1:+--target "$@"}
