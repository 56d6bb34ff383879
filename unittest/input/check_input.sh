#!/usr/bin/env bash
# One input check (CTest "input"): examples/cycle/in.cycle,
# examples/moduli/in.moduli (tools/check_settings.lmp) or tools/paper_study.sh
# with some settings changed, in a fresh WORKDIR.
#   check_input.sh LMP REPO WORKDIR TARGET EXPECT [NAME=VALUE ...]
# TARGET cycle or moduli: each NAME=VALUE is a -var NAME VALUE, but COPY=SRC:DEST
# copies the file SRC to WORKDIR/DEST before the run; study: the
# environment, with OUT and DATA in WORKDIR and LMP a missing file. EXPECT:
#   the start of the error line ("ERROR: gamma = -0.1:"): the run must exit
#       non-zero with it and before any work (lmp: no data file read, no
#       minimization set up; study: no OUT made)
#   ok: lmp must succeed; the study must pass its checks and reach its first
#       work, copying LMP into OUT (where the missing LMP stops it)
# The time it took is printed (the target: a bad setting fails in under 2 s).
set -u
LMP=$1; REPO=$2; WORK=$3; TARGET=$4; EXPECT=$5; shift 5
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
fail() { echo "FAIL: $*"; echo "--- output:"; cat out.txt; exit 1; }

t0=$(date +%s.%N)
case $TARGET in
  cycle|moduli)
    args=()
    for a in "$@"; do
      case $a in
        COPY=*) a=${a#COPY=}; cp "${a%%:*}" "${a#*:}" || exit 1 ;;
        *) args+=(-var "${a%%=*}" "${a#*=}") ;;
      esac
    done
    "$LMP" -in "$REPO/examples/$TARGET/in.$TARGET" -nocite -log log.lammps \
      -var tools "$REPO/tools" -var potentials "$REPO/potentials" "${args[@]}" > out.txt 2>&1 ;;
  study)
    env OUT="$WORK/study" DATA="$WORK/data" LMP="$WORK/no-lmp" "$@" \
      bash "$REPO/tools/paper_study.sh" > out.txt 2>&1 ;;
  *) echo "unknown TARGET $TARGET"; exit 1 ;;
esac
rc=$?
t1=$(date +%s.%N)
echo "input check: $TARGET $*: exit status $rc after $(awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.2f", b - a}') s"

if [ "$EXPECT" = ok ]; then
  grep -q 'ERROR' out.txt && fail "an error with valid settings"
  if [ "$TARGET" = study ]; then
    [ -d study/bin ] || fail "the study stopped before its first work"
  else
    [ "$rc" -eq 0 ] || fail "exit status $rc with valid settings"
  fi
else
  [ "$rc" -ne 0 ] || fail "exit status 0, expected an error"
  grep -qF -- "$EXPECT" out.txt || fail "no line with '$EXPECT'"
  if [ "$TARGET" = study ]; then
    [ -e study ] && fail "the study made OUT before its checks"
  else
    grep -q 'Reading data file\|^Setting up' out.txt && fail "lmp worked before its checks"
  fi
fi
echo "ok: $(grep -m 1 -F -- "$EXPECT" out.txt || echo 'valid settings accepted')"
