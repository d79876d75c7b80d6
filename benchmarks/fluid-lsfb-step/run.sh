#!/usr/bin/env bash
# Benchmark (issue 3, never in ctest): BDF1 time steps (dt = 1e-3 s, Newton to 1e-10) of
# the fluid of the thesis's alumina column (Appendix B.2 mesh, water, inlet 0.157033 m/s,
# slip walls) with a packed-bed void fraction, on 1 and 2 MPI ranks.
# The run makes 11 steps from rest. The first one carries every one-time cost (the
# impulsive start, two Jacobians, the symbolic ILU, the AMG aggregation); the ten after it
# are the steps a coupled simulation repeats thousands of times, and seconds_per_step is
# their mean wall time (newton and gmres are their mean counts per step). The first step
# is printed on the line before the last. Appends a row to benchmarks/RESULTS.md; the
# last line is
#   ranks=1 seconds_per_step=<s> ranks=2 seconds_per_step=<s> newton=<it> gmres=<it>
# usage: benchmarks/fluid-lsfb-step/run.sh [build folder (default: build)]
# Wall times are of the time steps alone (assembly, preconditioner, GMRES, Newton), not of
# mesh generation and set-up. Needs a Release build; run it on a quiet machine.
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
declare -A sps first
newton=0
gmres=0
for n in 1 2; do
  mpirun -np "$n" --oversubscribe "$bin" "$here/lsfb_step.prm" > "log$n" 2>&1 ||
    { cat "log$n" >&2; exit 1; }
  # "step k t = ...: N Newton iterations, G linear iterations, residual r, wall time s s"
  read -r first[$n] sps[$n] newton gmres < <(awk '
    /^step [0-9]+ t = / {
      k = $2; s = $(NF - 1); nn = $(NF - 11); gg = $(NF - 8)
      if (k == 1) f = s; else { t += s; N += nn; G += gg; m++ }
    }
    END { if (m == 0) exit 1; printf "%.4g %.4g %.1f %.1f\n", f, t / m, N / m, G / m }' "log$n")
done
result="ranks=1 seconds_per_step=${sps[1]} ranks=2 seconds_per_step=${sps[2]} newton=$newton gmres=$gmres"
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
echo "- fluid-lsfb-step, $(date -u +%Y-%m-%dT%H:%MZ), commit $commit, $(nproc) cores on $(hostname): $result; first step from rest ranks=1 ${first[1]} s, ranks=2 ${first[2]} s (target: ranks=2 under 0.25 s per step)" >> "$root/benchmarks/RESULTS.md"
echo "first step (from rest, one-time set-up included): ranks=1 seconds=${first[1]} ranks=2 seconds=${first[2]}"
echo "$result"
