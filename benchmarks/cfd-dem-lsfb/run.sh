#!/usr/bin/env bash
# The coupled benchmark of issues 11 and 19 (never in ctest): the thesis's alumina bed,
# from rest and fluidized.
# From rest: Appendix B.2's mesh and settings (viscosity 8.38e-7 m2/s, inlet 0.157033 m/s,
# rong, all forces, Saffman lift, coupling frequency 100) on the shared settled bed
# (../shared/bench/dem/settled-bed.csv, 67,338 particles at rest on the floating wall at
# x = -0.45 m, settled in the exact cylinder; fit_bed.py drops the 6,146 that overlap the
# 16-gon's flat faces, the DEM's walls, and prints how many: 61,192 run), 0.2 s simulated
# (200 fluid steps, 20,000 DEM steps) on 1 and 2 ranks, and in the same invocation the
# DEM alone on the same bed for the same 20,000 steps.
# Fluidized (issue 19): the validation run alumina-U0.1570 (72,400 particles spread over
# their rong drag-balance height with contrib/validation's fixed seed, 0.157033 m/s;
# fluidized_bed.py), 0.1 s to settle the start, then timed over 0.2 s.
# Prints per run the breakdown per fluid step (DEM contacts, rest of the DEM, locate and
# exchange, void fraction, fluid assembly / preconditioner / GMRES, force evaluation,
# output) and the peak memory of each rank, appends a row per case and rank count to
# benchmarks/RESULTS.md and prints as its last line
#   ranks=1 core_seconds_per_simulated_second=<x> ranks=2 core_seconds_per_simulated_second=<y> lethe_ratio=<70560/y>
#   fluidized_ranks=1 core_seconds_per_simulated_second=<..> fluidized_ranks=2 core_seconds_per_simulated_second=<z>
#   [speedup_ranks=2=<from rest>,<fluidized>]
# (on one line; Lethe: 24.5 h on 16 cores for 20 s of this bed, 70,560 core-seconds per
# simulated s). With BASELINE_BUILD (a Release build folder of another commit, issue 19:
# 4fab0a6), the same coupled cases run with its binary in the same invocation, on
# BASELINE_RANKS ranks (default 2), and speedup_ranks=<r>= gives baseline / this.
# Usage: run.sh [fluid steps from rest (200)] [ranks... (1 2)]; env BUILD (default
# <repo>/build), BENCH_WORK (a folder to keep the runs in; default a temporary one,
# removed), FLUIDIZED_SETTLE_STEPS (100), FLUIDIZED_TIMED_STEPS (200; 0: no fluidized
# case), BASELINE_BUILD, BASELINE_RANKS.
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

# One run of <folder>/case.prm: program (a path), ranks, folder. Each rank's peak
# resident set goes to mem.<rank> (GNU time inside mpirun, so that each rank is measured
# on its own).
run_in() {
  local program="$1" ranks="$2" dir="$3"
  (cd "$dir" && mpirun -np "$ranks" --oversubscribe sh -c \
    '/usr/bin/time -f %M -o mem.$OMPI_COMM_WORLD_RANK "$0" case.prm' \
    "$program" > log 2>&1) ||
    { echo "run.sh: $program on $ranks rank(s) failed, see $dir/log" >&2; tail -20 "$dir/log" >&2; exit 1; }
}
# The case from rest: prm template, program, ranks, folder.
run_case() {
  local template="$1" program="$2" ranks="$3" dir="$4"
  mkdir -p "$dir"
  sed -e "s|@CSV@|$csv|" -e "s|@TIME_END@|$time_end|" -e "s|@TIMER@|end|" \
    "$here/$template" > "$dir/case.prm"
  run_in "$build/bin/$program" "$ranks" "$dir"
}
# The fluidized case: program (a path), ranks, folder.
settle_steps="${FLUIDIZED_SETTLE_STEPS:-100}"; timed_steps="${FLUIDIZED_TIMED_STEPS:-200}"
fluidized_steps=$((settle_steps + timed_steps))
# contrib/validation's spread bed needs numpy: the project's venv
# (scripts/install-python-dependencies.sh), or EUNOE_PYTHON.
py="${EUNOE_PYTHON:-$repo/.venv/bin/python3}"
[[ -x "$py" ]] || py=python3
run_fluidized() {
  local program="$1" ranks="$2" dir="$3"
  "$py" "$here/fluidized_bed.py" "$dir" \
    "$(python3 -c "print($fluidized_steps * 1e-3)")" >&2
  run_in "$program" "$ranks" "$dir"
}

summary=""; rows=""; fluidized_rows=""
commit="$(cd "$repo" && git rev-parse --short HEAD)$(cd "$repo" && git diff --quiet HEAD -- src include applications || echo "+local")"
machine="$(hostname) ($(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs))"
today="$(date -u +%Y-%m-%d)"
declare -A cost
# parse.py's output: prints the breakdown, records the cost as cost[<key>] and the
# RESULTS.md columns in $row (not in a subshell: it sets both).
report() {
  local key="$1"; shift
  local line; line=$(python3 "$here/parse.py" "$@")
  echo "$line" | grep -v '^row ' | grep -v '^summary '
  cost[$key]=$(echo "$line" | grep '^summary ' | sed 's/.*core_seconds_per_simulated_second=//')
  row=$(echo "$line" | grep '^row ' | cut -d' ' -f2-)
}
for r in "${ranks_list[@]}"; do
  echo "== $r rank(s): coupled from rest, $steps fluid steps" >&2
  run_case case.prm.in eunoe-fluid-particles "$r" "$work/coupled-$r"
  echo "== $r rank(s): DEM alone, $((steps * 100)) steps" >&2
  run_case dem-alone.prm.in eunoe-particles "$r" "$work/dem-$r"
  report "rest-$r" "$work/coupled-$r" "$work/dem-$r" "$r" "$steps"
  summary="$summary ranks=$r core_seconds_per_simulated_second=${cost[rest-$r]}"
  rows="$rows| $today | $machine | $commit $row
"
done
if (( timed_steps > 0 )); then
  for r in "${ranks_list[@]}"; do
    echo "== $r rank(s): coupled fluidized, $settle_steps + $timed_steps fluid steps" >&2
    run_fluidized "$build/bin/eunoe-fluid-particles" "$r" "$work/fluidized-$r"
    report "fluidized-$r" "$work/fluidized-$r" - "$r" "$fluidized_steps" "$settle_steps"
    fluidized_rows="$fluidized_rows| $today | $machine | $commit $row
"
  done
fi
if [[ -n "${BASELINE_BUILD:-}" ]]; then
  baseline="$(cd "$BASELINE_BUILD" && pwd)"
  source_dir=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$baseline/CMakeCache.txt")
  baseline_commit="$(git -C "$source_dir" rev-parse --short HEAD) (BASELINE_BUILD)"
  for r in ${BASELINE_RANKS:-2}; do
    echo "== baseline $baseline_commit, $r rank(s): coupled from rest" >&2
    mkdir -p "$work/baseline-coupled-$r"
    sed -e "s|@CSV@|$csv|" -e "s|@TIME_END@|$time_end|" -e "s|@TIMER@|end|" \
      "$here/case.prm.in" > "$work/baseline-coupled-$r/case.prm"
    run_in "$baseline/bin/eunoe-fluid-particles" "$r" "$work/baseline-coupled-$r"
    report "baseline-rest-$r" "$work/baseline-coupled-$r" - "$r" "$steps"
    rows="$rows| $today | $machine | $baseline_commit $row
"
    if (( timed_steps > 0 )); then
      echo "== baseline $baseline_commit, $r rank(s): coupled fluidized" >&2
      run_fluidized "$baseline/bin/eunoe-fluid-particles" "$r" "$work/baseline-fluidized-$r"
      report "baseline-fluidized-$r" "$work/baseline-fluidized-$r" - "$r" \
        "$fluidized_steps" "$settle_steps"
      fluidized_rows="$fluidized_rows| $today | $machine | $baseline_commit $row
"
    fi
  done
fi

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
if [[ -n "$fluidized_rows" ]]; then
  if ! grep -q "^## CFD-DEM alumina bed, fluidized" "$results"; then
    cat >> "$results" <<'HDR'

## CFD-DEM alumina bed, fluidized (benchmarks/cfd-dem-lsfb/run.sh, issue 19)
The validation run alumina-U0.1570 (examples/lsfb-alumina: 72,400 particles of 3.087 mm,
Table 6.4's liquid, 0.157033 m/s, rong + Saffman lift, B.2's solvers), started from its
spread bed (contrib/validation's spread_bed, seed 1, over the rong drag-balance height,
0.466 m at voidage 0.687): 0.1 s to settle the start, then 0.2 s timed. Cost in
core-seconds per simulated second over the timed 0.2 s; the breakdown per fluid step is
over all 300 steps. Columns as in the table from rest (no DEM-alone run).

| date | machine | commit | ranks | core-s per simulated s | Lethe / this | DEM alone core-s per simulated s | coupled / DEM alone | per fluid step: DEM (contacts) | fluid (assembly / preconditioner / GMRES) | coupling | output | Newton / GMRES per step | peak memory per rank (MB) |
|---|---|---|---|---|---|---|---|---|---|---|---|---|---|
HDR
  fi
  printf "%s" "$fluidized_rows" |
    "$repo/benchmarks/append-table-rows.sh" "$results" "## CFD-DEM alumina bed, fluidized"
fi
# The last rank count's figure against Lethe's (ranks=2 with the defaults).
y=$(echo "$summary" | tr ' ' '\n' | grep '^core_seconds_per_simulated_second=' | tail -1 | cut -d= -f2)
last="${summary# } lethe_ratio=$(python3 -c "print(f'{70560 / $y:.1f}')")"
if (( timed_steps > 0 )); then
  for r in "${ranks_list[@]}"; do
    last="$last fluidized_ranks=$r core_seconds_per_simulated_second=${cost[fluidized-$r]}"
  done
fi
if [[ -n "${BASELINE_BUILD:-}" ]]; then
  for r in ${BASELINE_RANKS:-2}; do
    ratio() { python3 -c "print(f'{$1 / $2:.2f}')"; }
    s="$(ratio "${cost[baseline-rest-$r]}" "${cost[rest-$r]:-nan}")"
    if (( timed_steps > 0 )); then
      s="$s,$(ratio "${cost[baseline-fluidized-$r]}" "${cost[fluidized-$r]:-nan}")"
    fi
    echo "baseline $baseline_commit on $r rank(s): ${cost[baseline-rest-$r]} from rest" \
      "${cost[baseline-fluidized-$r]:-} fluidized core-s per simulated s; baseline / this = $s" >&2
    last="$last speedup_ranks=$r=$s"
  done
fi
echo "$last"
