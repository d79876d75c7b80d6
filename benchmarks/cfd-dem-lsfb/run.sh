#!/usr/bin/env bash
# The coupled benchmark of issue 11 (never in ctest): the thesis's alumina bed from rest.
# Appendix B.2's mesh and settings (viscosity 8.38e-7 m2/s, inlet 0.157033 m/s, rong,
# all forces, Saffman lift, coupling frequency 100) on the shared settled bed
# (../shared/bench/dem/settled-bed.csv, 67,338 particles at rest on the floating wall at
# x = -0.45 m, settled in the exact cylinder; fit_bed.py drops the 6,146 that overlap the
# 16-gon's flat faces, the DEM's walls, and prints how many: 61,192 run), 0.2 s simulated
# (200 fluid steps, 20,000 DEM steps) on 1 and 2 ranks, and
# in the same invocation the DEM alone on the same bed for the same 20,000 steps.
# Prints per run the breakdown per fluid step (DEM contacts, rest of the DEM, locate and
# exchange, void fraction, fluid assembly / preconditioner / GMRES, force evaluation,
# output) and the peak memory of each rank, appends a row per rank count to
# benchmarks/RESULTS.md and prints as its last line
#   ranks=1 core_seconds_per_simulated_second=<x> ranks=2 core_seconds_per_simulated_second=<y> lethe_ratio=<70560/y>
# (Lethe: 24.5 h on 16 cores for 20 s of this bed, 70,560 core-seconds per simulated s.)
# Usage: run.sh [fluid steps (200)] [ranks... (1 2)]; env BUILD (default <repo>/build),
# BENCH_WORK (a folder to keep the runs in; default a temporary one, removed).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
steps="${1:-200}"; shift || true
ranks_list=("${@:-1 2}"); ranks_list=(${ranks_list[*]})
build="$(cd "${BUILD:-$repo/build}" && pwd)"
csv="${EUNOE_SHARED_DIR:-$repo/../shared}/bench/dem/settled-bed.csv"
[[ -f "$csv" ]] || { echo "run.sh: $csv not found: this benchmark needs the shared/ folder beside the checkout (or EUNOE_SHARED_DIR)" >&2; exit 2; }
for b in eunoe-fluid-particles eunoe-particles; do
  [[ -x "$build/bin/$b" ]] || { echo "run.sh: $build/bin/$b not found (a Release build)" >&2; exit 2; }
done
if [[ -n "${BENCH_WORK:-}" ]]; then work="$BENCH_WORK"; mkdir -p "$work"; else
  work="$(mktemp -d /tmp/eunoe-cfd-dem-bench.XXXXXX)"; trap 'rm -rf "$work"' EXIT; fi
if [[ $EUID -eq 0 ]]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
time_end=$(python3 -c "print(f'{$steps * 1e-3:.6f}')")
# The bed in the column of the mesh's faces (the DEM's walls, the fluid's cells).
python3 "$here/fit_bed.py" "$csv" "$work/settled-bed-faces.csv" >&2
csv="$work/settled-bed-faces.csv"

# One run: prm template, program, ranks, folder. Each rank's peak resident set goes to
# mem.<rank> (GNU time inside mpirun, so that each rank is measured on its own).
run_case() {
  local template="$1" program="$2" ranks="$3" dir="$4"
  mkdir -p "$dir"
  sed -e "s|@CSV@|$csv|" -e "s|@TIME_END@|$time_end|" -e "s|@TIMER@|end|" \
    "$here/$template" > "$dir/case.prm"
  (cd "$dir" && mpirun -np "$ranks" --oversubscribe sh -c \
    '/usr/bin/time -f %M -o mem.$OMPI_COMM_WORLD_RANK "$0" case.prm' \
    "$build/bin/$program" > log 2>&1) ||
    { echo "run.sh: $program on $ranks rank(s) failed, see $dir/log" >&2; tail -20 "$dir/log" >&2; exit 1; }
}

summary=""; rows=""
commit="$(cd "$repo" && git rev-parse --short HEAD)$(cd "$repo" && git diff --quiet HEAD -- src include applications || echo "+local")"
machine="$(hostname) ($(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs))"
for r in "${ranks_list[@]}"; do
  echo "== $r rank(s): coupled, $steps fluid steps" >&2
  run_case case.prm.in eunoe-fluid-particles "$r" "$work/coupled-$r"
  echo "== $r rank(s): DEM alone, $((steps * 100)) steps" >&2
  run_case dem-alone.prm.in eunoe-particles "$r" "$work/dem-$r"
  line=$(python3 "$here/parse.py" "$work/coupled-$r" "$work/dem-$r" "$r" "$steps")
  echo "$line" | grep -v '^row ' | grep -v '^summary '
  summary="$summary $(echo "$line" | grep '^summary ' | cut -d' ' -f2-)"
  rows="$rows| $(date -u +%Y-%m-%d) | $machine | $commit $(echo "$line" | grep '^row ' | cut -d' ' -f2-)
"
done

results="$repo/benchmarks/RESULTS.md"
if ! grep -q "^## CFD-DEM alumina bed" "$results"; then
  cat >> "$results" <<'HDR'

## CFD-DEM alumina bed from rest (benchmarks/cfd-dem-lsfb/run.sh)
Appendix B.2's mesh and settings (viscosity 8.38e-7, inlet 0.157033 m/s, rong + all
forces + Saffman lift, coupling frequency 100, BDF1, Newton to 1e-10) on the shared
settled bed (67,338 particles; 61,192 from issue 18 on, without those across the 16-gon's
faces), 200 fluid steps (0.2 s) from rest. Cost in core-seconds
per simulated second of the whole time loop (ranks x wall / simulated time); Lethe's
published cost of this bed: 70,560 (24.5 h on 16 cores for 20 s). "DEM alone": the same
bed, the same 20,000 DEM steps, same invocation. Per fluid step (rank 0, s): DEM, of it
contacts (contact forces + contact search and ghosts); fluid, of it assembly,
preconditioner set-up and GMRES; coupling = locate + void fraction + exchange + forces.

| date | machine | commit | ranks | core-s per simulated s | Lethe / this | DEM alone core-s per simulated s | coupled / DEM alone | per fluid step: DEM (contacts) | fluid (assembly / preconditioner / GMRES) | coupling | output | Newton / GMRES per step | peak memory per rank (MB) |
|---|---|---|---|---|---|---|---|---|---|---|---|---|---|
HDR
fi
printf "%s" "$rows" | "$repo/benchmarks/append-table-rows.sh" "$results" "## CFD-DEM alumina bed"
# The last rank count's figure against Lethe's (ranks=2 with the defaults).
y=$(echo "$summary" | tr ' ' '\n' | grep '^core_seconds_per_simulated_second=' | tail -1 | cut -d= -f2)
echo "${summary# } lethe_ratio=$(python3 -c "print(f'{70560 / $y:.1f}')")"
