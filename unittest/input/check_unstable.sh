#!/usr/bin/env bash
# in.moduli on a state that is no stable equilibrium (CTest
# input.moduli.unstable): compute fiber/moduli finds negative curvature and
# returns NaN; in.moduli must finish, say that it has no linear response,
# and write its line without B_linear and G_linear (a NaN in an equal-style
# variable broke its checkpoint before: "Invalid thermo keyword 'nan'").
#   check_unstable.sh LMP REPO WORKDIR
set -u
LMP=$1 REPO=$2 WORK=$3
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
"$LMP" -in "$REPO/unittest/input/in.unstable" -log log.make -screen none -var potentials "$REPO/potentials" \
  -var data "$REPO/unittest/reference/jammed40.data" -var s 0.97 || fail "in.unstable (log.make)"
# one round of one iteration: the state stays as made
"$LMP" -in "$REPO/examples/moduli/in.moduli" -nocite -log log.lammps -screen none -var file unstable.restart \
  -var nround 1 -var maxiter 1 -var tools "$REPO/tools" -var potentials "$REPO/potentials" > out.txt 2>&1 ||
  fail "in.moduli exit status $? ($WORK/log.lammps)"
grep -q "negative curvature (the state is no stable equilibrium)" log.lammps ||
  fail "compute fiber/moduli found no negative curvature: the test state is not what it needs"
grep -q "^in.moduli: no linear response" log.lammps || fail "in.moduli did not say it has no linear response"
line=$(grep '^# B ' moduli.dat) || fail "no result line in moduli.dat"
case $line in *B_linear*) fail "moduli.dat has B_linear for a state without linear response: $line" ;; esac
echo "PASS: $line"
