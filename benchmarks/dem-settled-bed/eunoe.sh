#!/usr/bin/env bash
# Eunoe half of the DEM throughput benchmark (settled bed, ../shared/bench/dem/README.md).
# Usage: eunoe.sh <ranks> <nsteps> <workdir>
#   env EUNOE_PARTICLES  the eunoe-particles binary (default: <repo>/build/bin/eunoe-particles)
#   env EUNOE_SHARED_DIR the shared/ folder (default: <repo root>/../shared)
#   env NEIGHBORHOOD_THRESHOLD  contact search radius / d (default 1.3: skin 0.3 d)
# Prints one line:
#   eunoe ranks=<n> steps=<n> particles=<n> loop_time_s=<t> throughput=<particle-steps/s> ke_J=<ke> mean_x_m=<mean x>
# loop_time_s is the time loop alone (as LIGGGHTS's "Loop time"): no set-up, no output.
set -euo pipefail
if [[ $# -ne 3 ]]; then echo "usage: $0 <ranks> <nsteps> <workdir>" >&2; exit 2; fi
ranks="$1"; nsteps="$2"; work="$3"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
shared="${EUNOE_SHARED_DIR:-$repo/../shared}"
exe="${EUNOE_PARTICLES:-$repo/build/bin/eunoe-particles}"
# The settled bed is a peer-code input: it lives in the shared/ folder, not in the repository.
[[ -f "$shared/bench/dem/settled-bed.csv" ]] ||
  { echo "missing $shared/bench/dem/settled-bed.csv: this benchmark needs the shared/ folder beside the checkout (or set EUNOE_SHARED_DIR)" >&2; exit 1; }
[[ -x "$exe" ]] || { echo "no eunoe-particles at $exe (build first)" >&2; exit 1; }
if [[ $EUID -eq 0 ]]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
mkdir -p "$work"; work="$(cd "$work" && pwd)"
time_end=$(python3 -c "print(repr($nsteps * 1e-5))")
sed -e "s|NSTEPS_TIME_END|$time_end|" -e "s|SETTLED_BED_CSV|$shared/bench/dem/settled-bed.csv|" \
    -e "s|NEIGHBORHOOD_THRESHOLD|${NEIGHBORHOOD_THRESHOLD:-1.3}|" \
    "$here/settled-bed.prm" > "$work/settled-bed.prm"
(cd "$work" && mpirun -np "$ranks" "$exe" settled-bed.prm > eunoe.out 2>&1) ||
  { echo "eunoe-particles failed, see $work/eunoe.out" >&2; tail -5 "$work/eunoe.out" >&2; exit 1; }
python3 - "$work/eunoe.out" "$ranks" "$nsteps" <<'PY'
import re, sys
out = open(sys.argv[1]).read()
loop = re.search(r"Time loop: ([0-9.eE+-]+) s for (\d+) steps", out)
fin = re.search(r"Finished at t = \S+ s after \d+ steps[^:]*: (\d+) particles", out)
ke = re.search(r"Kinetic energy: ([0-9.eE+-]+) J translational", out)
mean = re.search(r"mean position \(([-0-9.eE+]+),", out)
if not (loop and fin and ke and mean):
    sys.exit("cannot parse " + sys.argv[1])
t, n = float(loop.group(1)), int(fin.group(1))
steps = int(loop.group(2))
print(f"eunoe ranks={sys.argv[2]} steps={steps} particles={n} loop_time_s={t:.3f} "
      f"throughput={n * steps / t:.4g} ke_J={float(ke.group(1)):.4g} mean_x_m={float(mean.group(1)):.9f}")
PY
