#!/usr/bin/env bash
# The test command of the README: installs what is missing, builds, runs the ctest suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-dependencies.sh
bash scripts/build.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ctest --test-dir build --output-on-failure -j"${EUNOE_JOBS:-$(nproc)}" "$@"
