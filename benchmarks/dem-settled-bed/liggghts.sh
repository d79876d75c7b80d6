#!/usr/bin/env bash
# LIGGGHTS 3.8 half of the DEM throughput benchmark (settled bed, see
# ../shared/bench/dem/README.md).
#
# Usage: liggghts.sh <ranks> <nsteps> <workdir>
#   The benchmark proper is nsteps = 20000 (about 330 s on 1 rank of a 2-core machine).
#   env EUNOE_SHARED_DIR  the shared/ folder (default: <repo root>/../shared)
#   env LIGGGHTS          LIGGGHTS binary (default: liggghts)
#   env MPIRUN            MPI launcher (default: mpirun)
#
# Converts settled-bed.csv to a LIGGGHTS data file in <workdir>, copies
# liggghts-settled-bed.in there, appends (after the timed run only) a few lines that
# write the final state, runs
#   mpirun -np <ranks> liggghts -var nsteps <nsteps> -in liggghts-settled-bed.in
# and prints one line:
#   liggghts ranks=<n> steps=<n> particles=<n> loop_time_s=<t> throughput=<particle-steps/s> ke_J=<ke> mean_x_m=<mean x>
# loop_time_s is LIGGGHTS's "Loop time" of the timed run; ke_J its translational kinetic
# energy (thermo keyword ke) after the run; mean_x_m the mean particle x-position after
# the run (from the final dump). The rotational kinetic energy goes to stderr.
set -euo pipefail

if [[ $# -ne 3 ]]; then
  echo "usage: $0 <ranks> <nsteps> <workdir>" >&2; exit 2
fi
ranks="$1"; nsteps="$2"; work="$3"
[[ "$ranks" =~ ^[1-9][0-9]*$ && "$nsteps" =~ ^[1-9][0-9]*$ ]] || {
  echo "ranks and nsteps must be positive integers" >&2; exit 2; }

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
shared="${EUNOE_SHARED_DIR:-$repo/../shared}"
bench="$shared/bench/dem"
for f in settled-bed.csv to-liggghts-data.py liggghts-settled-bed.in; do
  [[ -f "$bench/$f" ]] || { echo "missing $bench/$f (set EUNOE_SHARED_DIR)" >&2; exit 1; }
done
lig="${LIGGGHTS:-liggghts}"
mpirun="${MPIRUN:-mpirun}"
command -v "$lig" >/dev/null || { echo "LIGGGHTS binary '$lig' not found" >&2; exit 1; }
if [[ $EUID -eq 0 ]]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

mkdir -p "$work"
work="$(cd "$work" && pwd)"
python3 "$bench/to-liggghts-data.py" "$bench/settled-bed.csv" "$work/settled-bed.data"
cp "$bench/liggghts-settled-bed.in" "$work/liggghts-settled-bed.in"
chmod u+w "$work/liggghts-settled-bed.in"
rm -f "$work/final-state.dump" "$work/liggghts.out"
cat >>"$work/liggghts-settled-bed.in" <<'IN'

# ---- appended by benchmarks/dem-settled-bed/liggghts.sh, after the timed run ----
variable eunoe_ke equal ke
print "EUNOE_FINAL ke_J ${eunoe_ke}"
write_dump all custom final-state.dump id mass radius x y z vx vy vz omegax omegay omegaz modify sort id format "%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g"
IN

(cd "$work" && "$mpirun" -np "$ranks" "$lig" -var nsteps "$nsteps" -in liggghts-settled-bed.in \
   >liggghts.out 2>&1) || { echo "LIGGGHTS failed, see $work/liggghts.out:" >&2; tail -5 "$work/liggghts.out" >&2; exit 1; }

python3 - "$work" "$ranks" "$nsteps" <<'PY'
import re, sys
work, ranks, nsteps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
log = open(f"{work}/liggghts.out").read()
m = re.search(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", log, re.M)
if not m: sys.exit("no 'Loop time' line in liggghts.out")
loop, procs, steps, atoms = float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))
if procs != ranks or steps != nsteps: sys.exit(f"Loop time line does not match the run: {m.group(0)}")
k = re.search(r"^EUNOE_FINAL ke_J (\S+)", log, re.M)
if not k: sys.exit("no final kinetic energy in liggghts.out")
ke = float(k.group(1))
# final dump: ITEM: ATOMS id mass radius x y z vx vy vz omegax omegay omegaz
lines = open(f"{work}/final-state.dump").read().splitlines()
i = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS"))) + 1
n, sx, ket, ker = 0, 0.0, 0.0, 0.0
for l in lines[i:]:
    _, mass, r, x, y, z, vx, vy, vz, wx, wy, wz = map(float, l.split())
    n += 1; sx += x
    ket += 0.5 * mass * (vx * vx + vy * vy + vz * vz)
    ker += 0.5 * 0.4 * mass * r * r * (wx * wx + wy * wy + wz * wz)
if n != atoms: sys.exit(f"final dump holds {n} particles, the run {atoms}")
print(f"liggghts: translational KE from the dump {ket:.6g} J (thermo {ke:.6g} J), "
      f"rotational KE {ker:.6g} J", file=sys.stderr)
print(f"liggghts ranks={procs} steps={steps} particles={atoms} loop_time_s={loop:.6g} "
      f"throughput={atoms * steps / loop:.6g} ke_J={ke:.6g} mean_x_m={sx / n:.9g}")
PY
