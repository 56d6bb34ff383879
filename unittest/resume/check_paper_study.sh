#!/usr/bin/env bash
# tools/paper_study.sh killed in a cycle and run again gives the data files
# of an uninterrupted study, to the byte (CTest label "resume"):
#   check_paper_study.sh LMP REPO WORKDIR K
# One run of 40 fibers at gamma_S 0.5 (one cycle, Pmax 20, moduli at one
# state), once through and once killed (SIGKILL to the study's process
# group, from here) as soon as its cycle.dat has K rows, then the same
# command again: sweep.sh resumes the cycle from its last checkpoint.
# Checks: the kill came before the cycle's end, the second study exits 0
# and says it resumed, and its cycle, moduli and strain files equal the
# uninterrupted study's (cmp; runs.tsv differs by its times), and its runs.tsv
# cycle_s is in.cycle's RESULT time, at least the checkpoint's time before the kill.
set -u
LMP=$1 REPO=$2 WORK=$3 K=$4
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
rows() { local n; n=$(grep -vc '^#' "$1" 2>/dev/null); echo "${n:-0}"; }
export GAMMAS=0.5 SEEDS=1 NF=40 NMOD=1 PMAX=20 NCYCLE=1 JOBS=1 LMP
study() { env OUT="$WORK/$1/out" DATA="$WORK/$1/data" bash "$REPO/tools/paper_study.sh"; }
name=g0.5.s1.nf40
files="cycle.$name.dat moduli.$name.dat strain.$name.dat"

study full > "$WORK/full.txt" 2>&1 || fail "uninterrupted study (exit $?): $WORK/full.txt"
cycle=$WORK/killed/out/$name/0.5_1/cycle.dat
total=$(rows "$WORK/full/out/$name/0.5_1/cycle.dat")
[ "$total" -gt "$K" ] || fail "the uninterrupted cycle has $total rows, the kill needs more than $K"

setsid env OUT="$WORK/killed/out" DATA="$WORK/killed/data" bash "$REPO/tools/paper_study.sh" \
  > "$WORK/killed.txt" 2>&1 &
pid=$!
while kill -0 "$pid" 2>/dev/null && [ "$(rows "$cycle")" -lt "$K" ]; do sleep 0.02; done
kill -KILL -- -"$pid" 2>/dev/null
wait "$pid" 2>/dev/null
at=$(rows "$cycle")
echo "killed with $at of $total rows"
[ "$at" -lt "$total" ] || fail "the cycle ended before the kill ($at rows)"
# the wall time the checkpoint carries over the kill
before=$(sed -n 's/^variable elapsed string \([0-9]*\).*/\1/p' "$cycle.checkpoint")
[ -n "$before" ] || fail "no elapsed time in $cycle.checkpoint"
study killed > "$WORK/resumed.txt" 2>&1 || fail "second study (exit $?): $WORK/resumed.txt"
grep -q "$name: gamma 0.5 seed 1: started .*, resumed" "$WORK/resumed.txt" ||
  fail "the second study did not resume the cycle: $WORK/resumed.txt"
for f in $files; do
  cmp "$WORK/full/data/$f" "$WORK/killed/data/$f" || fail "$f of the resumed study differs"
done
# runs.tsv's cycle_s is the resumed cycle's RESULT time, which counts the part before the kill
cyc=$(awk -F'\t' -v f="cycle.$name.dat" '$1 == f {print $9}' "$WORK/killed/data/runs.tsv")
res=$(sed -n 's/^RESULT time \([0-9]*\) s$/\1/p' "$WORK/killed/out/$name/0.5_1/log.lammps")
[ -n "$res" ] && [ "$cyc" = "$res" ] || fail "cycle_s '$cyc' is not the log's RESULT time '$res'"
[ "$cyc" -ge "$before" ] || fail "cycle_s $cyc is less than the $before s before the kill"
echo "cycle_s $cyc s, $before s of it before the kill"
echo "PASS: paper_study.sh killed at cycle row $at of $total, resumed to the same $files"
