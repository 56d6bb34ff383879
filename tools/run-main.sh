#!/usr/bin/env bash
# The main job: build everything (tools/fiberfric-build.sh), then run the
# default example with build/lmp in a fresh run folder and say where the
# output went.
# Usage: tools/run-main.sh [example [input]]        e.g. tools/run-main.sh cantilever
# Environment: FIBERFRIC_NP (MPI ranks, default 2), FIBERFRIC_RUN_DIR
# (default <build>/run/<example>), FIBERFRIC_LMP_ARGS (extra lmp arguments).
set -eu
. "$(dirname "$0")/common.sh"

# --- the default example: change these two lines to point elsewhere --------
MAIN_EXAMPLE=cycle
MAIN_INPUT=in.cycle
# ----------------------------------------------------------------------------
example=${1:-$MAIN_EXAMPLE}
if [ $# -ge 2 ]; then input=$2
elif [ "$example" = "$MAIN_EXAMPLE" ]; then input=$MAIN_INPUT
else input=in.$example; fi

repo=$FIBERFRIC_REPO
src="$repo/examples/$example"
[ -f "$src/$input" ] || die "no input $src/$input (examples: $(ls "$repo/examples" | tr '\n' ' '))"

bash "$repo/tools/fiberfric-build.sh"
fiberfric_mpi_env
lmp="$FIBERFRIC_BUILD_DIR/lmp"
run=${FIBERFRIC_RUN_DIR:-$FIBERFRIC_BUILD_DIR/run/$example}
mkdir -p "$run"
# the example's inputs only: its shipped logs, data and images stay in
# examples/ (compare with them: tools/compare_cycle.py, README)
find "$src" -maxdepth 1 -type f -name 'in.*' -exec cp {} "$run/" \;

np=${FIBERFRIC_NP:-2}
if [ "$np" -gt 1 ]; then launch="mpirun -np $np"; else launch=""; fi
say "running examples/$example/$input in $run ($np rank(s))"
start=$(date +%s)
rc=0
# LAMMPS's output goes to the log; the inputs' line per state (progress
# stdout) and the RESULT lines to the terminal as they come
(cd "$run" && $launch "$lmp" -in "$input" -var potentials "$repo/potentials" -var tools "$repo/tools" \
   -screen none -log log.lammps -var progress stdout ${FIBERFRIC_LMP_ARGS:-}) || rc=$?
secs=$(( $(date +%s) - start ))
grep -h '^RESULT' "$run/log.lammps" 2>/dev/null || true
if [ $rc -ne 0 ]; then
  tail -n 20 "$run/log.lammps" >&2 || true
  die "LAMMPS failed (exit $rc) after $secs s; output in $run (log.lammps)"
fi
say "done in $secs s. Output went to $run:"
ls -1 "$run" | sed 's/^/    /' >&2
say "log: $run/log.lammps"
