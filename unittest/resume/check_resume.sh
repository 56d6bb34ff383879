#!/usr/bin/env bash
# A killed and resumed run gives the output of an uninterrupted one, to the
# byte (CTest label "resume"):
#   check_resume.sh LMP REPO WORKDIR NP GAMMA K [cycle|moduli]
# cycle (default): examples/cycle/in.cycle, one cycle of 40 fibers (Pmax
# 20) on NP ranks at gamma_S GAMMA, once through and once killed (SIGKILL
# to its process group, from here) as soon as its cycle.dat has K rows,
# then "-var resume yes" in the killed run's folder. The kill comes when
# the row is written, before or after that state's checkpoint, so the
# resume may have to drop a row written after the last checkpoint.
# moduli: the same for examples/moduli/in.moduli (moduli.dat, resumed at
# the branch after its last checkpoint) on the last compression state of
# such a cycle (-var save 1).
# Checks: the kill came before the end (rows < total), the resume exits 0
# and its output equals the uninterrupted one (cmp).
set -u
LMP=$1 REPO=$2 WORK=$3 NP=$4 GAMMA=$5 K=$6 INPUT=${7:-cycle}
rm -rf "$WORK" && mkdir -p "$WORK/full" "$WORK/killed" || exit 1
launch=()
[ "$NP" -gt 1 ] && launch=(mpirun --allow-run-as-root --oversubscribe -np "$NP")
common=(-nocite -screen none -var tools "$REPO/tools" -var potentials "$REPO/potentials")
cycle=(-in "$REPO/examples/cycle/in.cycle" "${common[@]}" -var gamma "$GAMMA" -var Nf 40
       -var box 0.769 -var ncycle 1 -var Pmax 20 -var analyze no -var images no)
rows() { local n; n=$(grep -vc '^#' "$1" 2>/dev/null); echo "${n:-0}"; }
fail() { echo "FAIL: $*"; exit 1; }

if [ "$INPUT" = moduli ]; then
  mkdir -p "$WORK/state"
  (cd "$WORK/state" && "${launch[@]}" "$LMP" "${cycle[@]}" -var save 1 -log log.lammps > output 2>&1) ||
    fail "in.cycle -var save 1 (exit $?): $WORK/state/log.lammps"
  last=$(ls "$WORK/state" | sed -n 's/^restart\.1\.\([0-9]*\)$/\1/p' | sort -n | tail -n 1)
  [ -n "$last" ] || fail "no restart file from in.cycle -var save 1"
  args=(-in "$REPO/examples/moduli/in.moduli" "${common[@]}" -var file "$WORK/state/restart.1.$last")
  out=moduli.dat
else
  args=("${cycle[@]}")
  out=cycle.dat
fi

(cd "$WORK/full" && "${launch[@]}" "$LMP" "${args[@]}" -log log.lammps > output 2>&1) ||
  fail "uninterrupted run (exit $?): $WORK/full/log.lammps"
total=$(rows "$WORK/full/$out")
[ "$total" -gt "$K" ] || fail "uninterrupted run has $total rows, the kill needs more than $K"

cd "$WORK/killed" || exit 1
setsid "${launch[@]}" "$LMP" "${args[@]}" -log log.lammps > output 2>&1 &
pid=$!
while kill -0 "$pid" 2>/dev/null && [ "$(rows $out)" -lt "$K" ]; do sleep 0.02; done
kill -KILL -- -"$pid" 2>/dev/null
wait "$pid" 2>/dev/null
at=$(rows $out)
echo "killed with $at of $total rows; checkpoint: $(tr '\n' ' ' < $out.checkpoint 2>/dev/null | grep -o 'variable \(ck_row\|br0\) string [0-9]*')"
[ "$at" -lt "$total" ] || fail "the run ended before the kill ($at rows)"
"${launch[@]}" "$LMP" "${args[@]}" -var resume yes -log log.resume > output.resume 2>&1 ||
  fail "resume (exit $?): $WORK/killed/log.resume"
cmp "$WORK/full/$out" $out || fail "resumed $out differs from the uninterrupted one"
echo "PASS: $INPUT, NP $NP gamma_S $GAMMA, killed at row $at of $total, resumed to the same $total rows"
