#!/usr/bin/env bash
# The README's first command, after the install: builds eunoe-particles and
# eunoe-fluid-particles, then runs the small fluidized bed of examples/lsfb-alumina in that
# folder: packs 3,000 alumina particles (examples/dem-packing/packing.prm, about 15 s),
# then lifts them with water at 0.157 m/s for 2 s (lift.prm, about a minute on 2 ranks).
# The coupled run ends with its summary: the pressure drop against the bed's buoyant
# weight per unit area, the bed height and voidage, and where its output is.
# Ranks: 2, or 1 on a one-core machine (never more processes than cores).
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
bash scripts/build.sh eunoe-particles eunoe-fluid-particles
ranks=2
if [ "$(nproc)" -lt 2 ]; then ranks=1; fi
if [ "$(id -u)" = "0" ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
cd examples/lsfb-alumina
rm -rf output dem.checkpoint
echo "== packing the bed: eunoe-particles ../dem-packing/packing.prm (in examples/lsfb-alumina)"
"$repo/build/bin/eunoe-particles" ../dem-packing/packing.prm
echo "== fluidizing it: mpirun -np $ranks eunoe-fluid-particles lift.prm"
mpirun -np "$ranks" "$repo/build/bin/eunoe-fluid-particles" lift.prm
echo "== done: open examples/lsfb-alumina/output/lift.pvd (fluid) and lift_particles.pvd in ParaView"
