#!/usr/bin/env bash
# DEM throughput benchmark: Eunoe against LIGGGHTS 3.8 on the same work, side by side in
# one invocation (the settled bed of 67,338 alumina-like particles, 20,000 steps of
# 1e-5 s, ../shared/bench/dem/README.md), on 1 and 2 MPI ranks. Checks that both codes end
# with the same bed (kinetic energy < 1e-6 J, mean height within 0.1 mm), appends a row
# to its table in benchmarks/RESULTS.md and prints as its last line
#   ranks=1 ratio=<eunoe/liggghts throughput> ranks=2 ratio=<...>
# Usage: run.sh [nsteps] [ranks...]   (defaults: 20000, 1 2). Needs LIGGGHTS
# (EUNOE_WITH_LIGGGHTS=1 scripts/install-dependencies.sh) and a Release build in build/.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
nsteps="${1:-20000}"; shift || true
ranks_list=("${@:-1 2}"); ranks_list=(${ranks_list[*]})
work="${BENCH_WORK:-$(mktemp -d /tmp/eunoe-dem-bench.XXXXXX)}"
export EUNOE_PARTICLES="${EUNOE_PARTICLES:-$repo/build/bin/eunoe-particles}"
[[ -x "$EUNOE_PARTICLES" ]] || (cd "$repo" && bash scripts/build.sh eunoe-particles)
summary=""; rows=""; ok=1
for r in "${ranks_list[@]}"; do
  lig=$(bash "$here/liggghts.sh" "$r" "$nsteps" "$work/liggghts-$r")
  eun=$(bash "$here/eunoe.sh" "$r" "$nsteps" "$work/eunoe-$r")
  echo "$lig"; echo "$eun"
  get() { echo "$1" | tr ' ' '\n' | grep "^$2=" | cut -d= -f2; }
  tl=$(get "$lig" throughput); te=$(get "$eun" throughput)
  ratio=$(python3 -c "print(f'{$te/$tl:.2f}')")
  same=$(python3 -c "
ke_l, ke_e = $(get "$lig" ke_J), $(get "$eun" ke_J)
dx = abs($(get "$lig" mean_x_m) - $(get "$eun" mean_x_m))
print('yes' if ke_l < 1e-6 and ke_e < 1e-6 and dx < 1e-4 else 'NO')
print(f'{dx*1e3:.4f}')")
  same_bed=$(echo "$same" | head -1); dx_mm=$(echo "$same" | tail -1)
  echo "ranks=$r: same bed at rest: $same_bed (mean height differs by $dx_mm mm)"
  [[ "$same_bed" == yes ]] || ok=0
  summary="$summary ranks=$r ratio=$ratio"
  rows="$rows| $(date -u +%Y-%m-%d) | $(hostname) ($(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)) | $(cd "$repo" && git rev-parse --short HEAD)$(cd "$repo" && git diff --quiet HEAD -- src include || echo "+local") | $r | $nsteps | $(get "$eun" loop_time_s) | $te | $(get "$lig" loop_time_s) | $tl | $ratio | $same_bed ($dx_mm mm) |
"
done
results="$repo/benchmarks/RESULTS.md"
if ! grep -q "^## DEM settled bed" "$results" 2>/dev/null; then
  cat >> "$results" <<'HDR'

## DEM settled bed (benchmarks/dem-settled-bed/run.sh)
67,338 alumina-like particles at rest, Hertz-Mindlin + Coulomb + constant rolling
resistance, dt = 1e-5 s. Throughput in particle-steps per second of the time loop;
ratio = Eunoe / LIGGGHTS 3.8 (Debian package), same machine, same invocation.

| date | machine | commit | ranks | steps | Eunoe loop (s) | Eunoe throughput | LIGGGHTS loop (s) | LIGGGHTS throughput | ratio | same bed (mean height difference) |
|---|---|---|---|---|---|---|---|---|---|---|
HDR
fi
printf "%s" "$rows" | "$repo/benchmarks/append-table-rows.sh" "$results" "## DEM settled bed"
[[ $ok -eq 1 ]] || echo "WARNING: the two codes did not end with the same bed at rest"
echo "${summary# }"
