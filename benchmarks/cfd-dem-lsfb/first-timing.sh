#!/usr/bin/env bash
# First timing of the coupled alumina bed (issue 11; never in ctest): Appendix B.2's mesh
# and settings (viscosity 8.38e-7, inlet 0.157033 m/s, rong + all forces + Saffman lift,
# coupling frequency 100) from the shared settled bed (../shared/bench/dem/settled-bed.csv,
# 67,338 particles), a few fluid steps on N ranks. Prints the coupling's time per fluid
# step split into DEM / locate / void fraction / exchange / fluid / forces, and the
# core-seconds per simulated second of the progress lines.
# usage: benchmarks/cfd-dem-lsfb/first-timing.sh [build folder] [ranks (2)] [steps (5)]
# This is not yet the benchmark of the issue (0.2 s simulated, 1 and 2 ranks, DEM alone
# in the same invocation, RESULTS.md row).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
ranks=${2:-2}
steps=${3:-5}
bin="$build/bin/eunoe-fluid-particles"
csv="$root/../shared/bench/dem/settled-bed.csv"
[ -x "$bin" ] || { echo "first-timing.sh: $bin not found" >&2; exit 2; }
[ -f "$csv" ] || { echo "first-timing.sh: $csv not found" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
time_end=$(awk -v n="$steps" 'BEGIN { printf "%.6f", n * 0.001 }')
sed -e "s|@CSV@|$csv|" -e "s|@TIME_END@|$time_end|" "$here/case.prm.in" > case.prm
/usr/bin/time -v mpirun -np "$ranks" --oversubscribe "$bin" case.prm > log 2> time.log ||
  { cat log time.log >&2; exit 1; }
grep -E "^t = |^Time per fluid step" log
grep -E "Maximum resident set size|Elapsed" time.log
