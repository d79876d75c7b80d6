#!/usr/bin/env bash
# Benchmark (issue 3, never in ctest): BDF1 time steps (dt = 1e-3 s, Newton to 1e-10) of
# the fluid of the thesis's alumina column (Appendix B.2 mesh, water, inlet 0.157033 m/s,
# slip walls) with a packed-bed void fraction, on 1 and 2 MPI ranks.
# The run makes 11 steps from rest. The first one carries every one-time cost (the
# impulsive start, two Jacobians, the symbolic ILU, the AMG aggregation); the ten after it
# are the steps a coupled simulation repeats thousands of times, and seconds_per_step is
# their mean wall time (newton and gmres are their mean counts per step). The first step
# is printed on the line before the last. The same run is then repeated with
# preconditioner = ilu (GMRES with ILU(0) of the whole Jacobian, what Lethe's gmres does)
# as the baseline of the same invocation, for the ratios. Appends a row to
# benchmarks/RESULTS.md (a row of the fluid table, the file's last section); the last
# line is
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
# run_case <prm> <tag>: fills first_<tag>[n], sps_<tag>[n], newton_<tag>, gmres_<tag>
declare -A first_schur sps_schur first_ilu sps_ilu
run_case() {
  local prm=$1 tag=$2 n line
  for n in 1 2; do
    mpirun -np "$n" --oversubscribe "$bin" "$prm" > "log_${tag}_$n" 2>&1 ||
      { cat "log_${tag}_$n" >&2; exit 1; }
    # "step k t = ...: N Newton iterations, G linear iterations, residual r, wall time s s"
    line=$(awk '
      /^step [0-9]+ t = / {
        k = $2; s = $(NF - 1); nn = $(NF - 11); gg = $(NF - 8)
        if (k == 1) f = s; else { t += s; N += nn; G += gg; m++ }
      }
      END { if (m == 0) exit 1; printf "%.4g %.4g %.1f %.1f\n", f, t / m, N / m, G / m }' \
      "log_${tag}_$n")
    read -r f s nn gg <<< "$line"
    eval "first_${tag}[$n]=$f; sps_${tag}[$n]=$s; newton_${tag}=$nn; gmres_${tag}=$gg"
  done
}
run_case "$here/lsfb_step.prm" schur
sed 's/^\( *set preconditioner *\)= schur/\1= ilu/' "$here/lsfb_step.prm" > ilu.prm
grep -q '= ilu' ilu.prm || { echo "run.sh: could not make the ilu variant" >&2; exit 1; }
run_case ilu.prm ilu
sps=("" "${sps_schur[1]}" "${sps_schur[2]}")
newton=$newton_schur
gmres=$gmres_schur
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", a / b }'; }
baseline="baseline preconditioner=ilu: ranks=1 seconds_per_step=${sps_ilu[1]} (first ${first_ilu[1]}) ranks=2 seconds_per_step=${sps_ilu[2]} (first ${first_ilu[2]}) newton=$newton_ilu gmres=$gmres_ilu; speed-up per step $(ratio "${sps_ilu[1]}" "${sps_schur[1]}") (1 rank), $(ratio "${sps_ilu[2]}" "${sps_schur[2]}") (2 ranks)"
result="ranks=1 seconds_per_step=${sps[1]} ranks=2 seconds_per_step=${sps[2]} newton=$newton gmres=$gmres"
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
echo "| $(date -u +%Y-%m-%d) | $(hostname) ($(nproc) cores) | $commit | ${sps_schur[1]} | ${sps_schur[2]} | $newton_schur | $gmres_schur | ${first_schur[1]} / ${first_schur[2]} | ${sps_ilu[1]} / ${sps_ilu[2]} | ${first_ilu[1]} / ${first_ilu[2]} | $newton_ilu / $gmres_ilu | $(ratio "${sps_ilu[1]}" "${sps_schur[1]}") / $(ratio "${sps_ilu[2]}" "${sps_schur[2]}") |" >> "$root/benchmarks/RESULTS.md"
echo "$baseline"
echo "first step (from rest, one-time set-up included): ranks=1 seconds=${first_schur[1]} ranks=2 seconds=${first_schur[2]}"
echo "$result"
