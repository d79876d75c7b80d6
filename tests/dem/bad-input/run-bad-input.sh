#!/usr/bin/env bash
# Bad input to eunoe-particles: each case changes one line of base.prm and must give
# exit status 2, a message naming the file and the key (and what is allowed), and no
# output folder. The valid base case must run and write its output.
# usage: run-bad-input.sh <eunoe-particles> <work dir>
set -u
exe=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work" && cd "$work" || exit 1
fail=0
make_case() { # name sed-expression
  sed -e "s|OUTPUT_PATH|./out-$1/|" -e "$2" "$here/base.prm" > "$1.prm"
}
expect_error() { # name sed-expression regex-of-message
  make_case "$1" "$2"
  rm -rf "out-$1"
  "$exe" "$1.prm" > "$1.stdout" 2> "$1.stderr"
  rc=$?
  msg=$(cat "$1.stderr")
  local bad=0
  if [ "$rc" -ne 2 ]; then echo "FAIL $1: exit status $rc, expected 2"; bad=1; fi
  if ! grep -q -E "$3" "$1.stderr"; then echo "FAIL $1: message does not match /$3/: $msg"; bad=1; fi
  if ! grep -q "$1.prm" "$1.stderr"; then echo "FAIL $1: message does not name the file: $msg"; bad=1; fi
  if [ -e "out-$1" ]; then echo "FAIL $1: output written"; bad=1; fi
  if [ $bad -eq 0 ]; then echo "ok   $1 -> $msg"; else fail=1; fi
}
make_case valid ""
if "$exe" valid.prm > valid.stdout 2>&1 && [ -f out-valid/out_particles.pvd ]; then
  echo "ok   the valid base case runs and writes out-valid/out_particles.pvd"
else
  echo "FAIL the valid base case"; cat valid.stdout; fail=1
fi
expect_error unknown_key 's|set young modulus particles           = 1e7|set young modulus particle = 1e7|' "No entry with name <young modulus particle> was declared"
expect_error restitution_above_one 's|restitution coefficient particles = 0.9|restitution coefficient particles = 1.2|' "restitution coefficient particles.*0\.*1"
expect_error negative_diameter 's|set diameter                          = 0.003|set diameter = -0.003|' "diameter.*(0|positive)"
expect_error missing_mesh_file 's|  set grid type      = hyper_rectangle|  set type = gmsh\n  set file name = no-such-mesh.msh|' "mesh/file name.*no-such-mesh.msh"
expect_error bad_time_step 's|set time step        = 1e-5|set time step = 1e-3|' "time step.*Rayleigh"
"$exe" no-such-file.prm > missing.stdout 2> missing.stderr
rc=$?
if [ $rc -eq 2 ] && grep -q "no-such-file.prm" missing.stderr; then
  echo "ok   missing parameter file -> $(cat missing.stderr)"
else
  echo "FAIL missing parameter file: status $rc"; fail=1
fi
[ $fail -eq 0 ] && echo "all checks passed" || echo "FAILED"
exit $fail
