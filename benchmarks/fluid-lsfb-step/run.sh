#!/usr/bin/env bash
# Benchmark (issue 3, never in ctest): one BDF1 time step (dt = 1e-3 s, Newton to 1e-10)
# of the fluid of the thesis's alumina column (Appendix B.2 mesh, water, inlet
# 0.157033 m/s, slip walls) with a packed-bed void fraction, on 1 and 2 MPI ranks.
# Appends a row to benchmarks/RESULTS.md and prints as its last line
#   ranks=1 seconds_per_step=<s> ranks=2 seconds_per_step=<s> newton=<it> gmres=<it>
# usage: benchmarks/fluid-lsfb-step/run.sh [build folder (default: build)]
# seconds_per_step is the wall time of the time step alone (assembly, preconditioner,
# GMRES, Newton), not of mesh generation and set-up. Needs a Release build.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
bin="$build/bin/eunoe-fluid"
[ -x "$bin" ] || { echo "run.sh: $bin not found (build the eunoe-fluid target)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
declare -A sps
newton=0
gmres=0
for n in 1 2; do
  mpirun -np "$n" --oversubscribe "$bin" "$here/lsfb_step.prm" > "log$n" 2>&1 ||
    { cat "log$n" >&2; exit 1; }
  line=$(grep '^step 1 ' "log$n")
  sps[$n]=$(sed -E 's/.*wall time ([0-9.eE+-]+) s.*/\1/' <<< "$line")
  newton=$(sed -E 's/.*: ([0-9]+) Newton iterations.*/\1/' <<< "$line")
  gmres=$(sed -E 's/.*, ([0-9]+) linear iterations.*/\1/' <<< "$line")
done
result="ranks=1 seconds_per_step=${sps[1]} ranks=2 seconds_per_step=${sps[2]} newton=$newton gmres=$gmres"
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
echo "- fluid-lsfb-step, $(date -u +%Y-%m-%dT%H:%MZ), commit $commit, $(nproc) cores on $(hostname): $result (target: ranks=2 under 0.25 s)" >> "$root/benchmarks/RESULTS.md"
echo "$result"
