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
expect_error unknown_key 's|set young modulus particles           = 1e7|set young modulus particle = 1e7|' "line 16: unknown key 'young modulus particle' in subsection 'lagrangian physical properties/particle type 0'; did you mean 'young modulus particles'"
expect_error unknown_key_number 's|    set number                            = 10|    set number of particle = 10|' "unknown key 'number of particle'.*did you mean 'number of particles'"
# Both forms of one parameter (Lethe 2023 and today's), a Lethe key Eunoe refuses.
expect_error both_forms 's|  set gz                       = -9.81|  set gz = -9.81\n  set g = 0, 0, -9.81|' "'lagrangian physical properties/gz' \(line 10, Lethe 2023 form\) and 'lagrangian physical properties/g' \(line 11, current form\) set the same parameter"
expect_error refused_lethe_key 's|^subsection insertion info|subsection insertion info\n  set insertion direction sequence = 2, 1, 0|' "insertion direction sequence.*Eunoe does not implement: Eunoe fills the insertion lattice along x, then y, then z"
expect_error wall_law_force 's|^subsection mesh|subsection model parameters\n  set particle wall contact force method = hertz_mindlin_limit_force\nend\nsubsection mesh|' "particle wall contact force method.*always limits the overlap"
# list insertion: a number that contradicts the list, a particle outside the mesh, two
# that overlap at t = 0, an undeclared type.
list='  set insertion method = list\n  set list x = 0.01, 0.02\n  set list y = 0.02, 0.02\n  set list z = 0.02, 0.02'
expect_error list_number 's|  set insertion method                               = non_uniform|'"$list"'|' "particle type 0/number of particles.*10 contradicts the list, which holds 2 particles of type 0"
expect_error list_outside 's|    set number                            = 10|    set number = 2|;s|  set insertion method                               = non_uniform|  set insertion method = list\n  set list x = 0.01, 0.05\n  set list y = 0.02, 0.02\n  set list z = 0.02, 0.02|' "insertion info/list x, list y, list z.*particle 1 \(counting from 0\) at \(0.05, 0.02, 0.02\) is outside the mesh"
expect_error list_overlap 's|    set number                            = 10|    set number = 2|;s|  set insertion method                               = non_uniform|  set insertion method = list\n  set list x = 0.01, 0.012\n  set list y = 0.02, 0.02\n  set list z = 0.02, 0.02|' "particles 0 at \(0.01, 0.02, 0.02\) and 1 at \(0.012, 0.02, 0.02\) \(counting from 0\) overlap by 0.001"
expect_error list_type 's|    set number                            = 10|    set number = 0|;s|  set insertion method                               = non_uniform|'"$list"'\n  set list type = 0, 3|' "list type.*particle 1 has type 3, which is not declared"
printf 'x,y,z\n0.01,0.02,0.02\n0.02,0.02,0.09\n' > outside.csv
expect_error file_outside 's|    set number                            = 10|    set number = 0|;s|  set insertion method                               = non_uniform|  set insertion method = file\n  set insertion file name = outside.csv|' "insertion file name \('outside.csv'\).*particle 1 \(counting from 0\) at \(0.02, 0.02, 0.09\) is outside the mesh"
# A listed particle (d = 3 mm) 1 mm from the wall x = 0 overlaps it by a sixth of its
# diameter (more than a contact's 10 %); the exact cylinder on a box.
expect_error list_across_wall 's|    set number                            = 10|    set number = 1|;s|  set insertion method                               = non_uniform|  set insertion method = list\n  set list x = 0.001\n  set list y = 0.02\n  set list z = 0.02|' "insertion info/list x, list y, list z.*particle 0 \(counting from 0\) at \(0.001, 0.02, 0.02\) overlaps the mesh's walls by 0.0005.*more than 10 % of its diameter"
expect_error exact_cylinder_box 's|  set grid type      = hyper_rectangle|  set particle walls = exact_cylinder\n  set grid type = hyper_rectangle|' "mesh/particle walls.*exact_cylinder needs a cylinder mesh"
expect_error restitution_above_one 's|restitution coefficient particles = 0.9|restitution coefficient particles = 1.2|' "restitution coefficient particles.*0\.*1"
expect_error negative_diameter 's|set diameter                          = 0.003|set diameter = -0.003|' "diameter.*(0|positive)"
expect_error missing_mesh_file 's|  set grid type      = hyper_rectangle|  set type = gmsh\n  set file name = no-such-mesh.msh|' "mesh/file name.*no-such-mesh.msh"
expect_error bad_time_step 's|set time step        = 1e-5|set time step = 1e-3|' "time step.*Rayleigh"
# A valid list: 'number' left out, so the summary counts the list; two types; keys that
# Lethe's files set and that mean nothing here are accepted and named in the summary.
make_case list_ok 's|    set number                            = 10|    set number = 0|;s|^end$|end|;s|  set grid type      = hyper_rectangle|  set expand particle-wall contact search = true\n  set grid type = hyper_rectangle|;s|  set insertion method                               = non_uniform|'"$list"'|'
if "$exe" list_ok.prm > list_ok.stdout 2>&1 && grep -q "particles to insert  2 in 1 type" list_ok.stdout &&
   grep -q "Insertion: list, 2 particles" list_ok.stdout &&
   grep -q "no effect here       mesh/expand particle-wall contact search" list_ok.stdout &&
   grep -q "particle-wall law    nonlinear: Hertz-Mindlin that always limits the overlap" list_ok.stdout; then
  echo "ok   list without 'number': the summary counts the 2 listed particles, names the keys without effect and the wall law"
else
  echo "FAIL the list summary"; cat list_ok.stdout; fail=1
fi
# Two listed particles (d = 3 mm) whose centres are 2.91 mm apart overlap by 3 % of the
# diameter, as a packed bed's contacts do: accepted as a contact and counted in the log
# (the 33 % overlap of list_overlap above is refused).
contact='  set insertion method = list\n  set list x = 0.01, 0.01291\n  set list y = 0.02, 0.02\n  set list z = 0.02, 0.02'
make_case list_contact 's|    set number                            = 10|    set number = 0|;s|  set insertion method                               = non_uniform|'"$contact"'|'
if "$exe" list_contact.prm > list_contact.stdout 2>&1 &&
   grep -q "1 pairs in contact at t = 0, overlap at most 3 % of the smaller diameter" list_contact.stdout; then
  echo "ok   two listed particles overlapping by 3 % of d: accepted, the log counts the contact"
else
  echo "FAIL the 3 % contact overlap"; cat list_contact.stdout; fail=1
fi
"$exe" no-such-file.prm > missing.stdout 2> missing.stderr
rc=$?
if [ $rc -eq 2 ] && grep -q "no-such-file.prm" missing.stderr; then
  echo "ok   missing parameter file -> $(cat missing.stderr)"
else
  echo "FAIL missing parameter file: status $rc"; fail=1
fi
[ $fail -eq 0 ] && echo "all checks passed" || echo "FAILED"
exit $fail
