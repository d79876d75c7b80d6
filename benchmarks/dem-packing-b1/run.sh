#!/usr/bin/env bash
# Wall time of the thesis's full DEM packing: Appendix B.1 verbatim
# (examples/thesis-appendix-b/b1-dem-packing-alumina.prm: 72,400 alumina particles
# poured in two batches into the 10 cm column, 2.5 s of 5e-6 s steps, output and
# checkpoints every 20,000 steps). Target: under 60 minutes on 2 ranks (Lethe: 57 minutes
# on 16 cores, its documentation). Appends a row to its table in benchmarks/RESULTS.md.
# Usage: run.sh [ranks]  (default 2); env EUNOE_PARTICLES selects the binary.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
ranks="${1:-2}"
exe="${EUNOE_PARTICLES:-$repo/build/bin/eunoe-particles}"
[[ -x "$exe" ]] || (cd "$repo" && bash scripts/build.sh eunoe-particles)
if [[ $EUID -eq 0 ]]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
work="${BENCH_WORK:-$(mktemp -d /tmp/eunoe-b1.XXXXXX)}"
mkdir -p "$work"
cp "$repo/examples/thesis-appendix-b/b1-dem-packing-alumina.prm" "$work/thesis-B1-dem-packing-alumina.prm"
start=$(date +%s.%N)
(cd "$work" && mpirun -np "$ranks" "$exe" thesis-B1-dem-packing-alumina.prm > eunoe.out 2>&1)
end=$(date +%s.%N)
wall=$(python3 -c "print(f'{$end - $start:.0f}')")
fin=$(grep "^Finished" "$work/eunoe.out")
mean=$(grep "^Kinetic energy" "$work/eunoe.out")
echo "$fin"; echo "$mean"
results="$repo/benchmarks/RESULTS.md"
if ! grep -q "^## DEM packing, Appendix B.1" "$results" 2>/dev/null; then
  cat >> "$results" <<'HDR'

## DEM packing, Appendix B.1 (benchmarks/dem-packing-b1/run.sh)
The thesis's packing file verbatim: 72,400 alumina particles, 2.5 s, dt = 5e-6 s
(500,000 steps), output and checkpoint every 20,000 steps. Lethe: 57 minutes on 16 cores.

| date | machine | commit | ranks | wall time (min) | final state |
|---|---|---|---|---|---|
HDR
fi
echo "| $(date -u +%Y-%m-%d) | $(hostname) ($(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)) | $(cd "$repo" && git rev-parse --short HEAD) | $ranks | $(python3 -c "print(f'{$wall/60:.1f}')") | ${fin#Finished at } |" |
  "$repo/benchmarks/append-table-rows.sh" "$results" "## DEM packing, Appendix B.1"
echo "ranks=$ranks wall_time_s=$wall"
