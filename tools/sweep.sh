#!/usr/bin/env bash
# Friction sweep of the compression-release protocol (examples/cycle/in.cycle):
# every gamma_S x seed is one independent lmp run, JOBS of them at a time.
#
#   tools/sweep.sh                                  (10 runs of 40 fibers, 2 cycles, in.cycle's relaxation)
#   GAMMAS="0 0.5" SEEDS="1 2 3" NF=100 NCYCLE=2 tools/sweep.sh
#
# Output: $OUT/<gamma>_<seed>/cycle.dat (+ log.lammps, and restart.<seed>.<k>
# of the last cycle's compression states if SAVE=1, for examples/moduli).
# A finished run (cycle.dat with a last line of phase -1 and a DONE marker)
# is skipped, so an interrupted sweep can be continued by running it again.
#
# Environment (defaults in brackets):
#   GAMMAS ["0 0.1 0.2 0.5 0.8"]  SEEDS ["1 2"]   NF [40]  BOX [auto: initial rho 0.118]
#   NCYCLE [2]  DVV [0.03]  PMAX [140]  PMIN [1e-5]  FTOL [1e-8]  MAXITER [1000]
#   N [4]  ASPECT [20]  JOBS [2]  NP [1: MPI ranks per run]  SAVE [0]
#   OUT [sweep]  LMP [build/lmp]  EXTRA [: more lmp arguments, e.g. "-var kn 200.5"]
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
. "$repo/tools/common.sh"
GAMMAS=${GAMMAS:-"0 0.1 0.2 0.5 0.8"}
SEEDS=${SEEDS:-"1 2"}
NF=${NF:-40}
N=${N:-4}
ASPECT=${ASPECT:-20}
NCYCLE=${NCYCLE:-2}
DVV=${DVV:-0.03}
PMAX=${PMAX:-140}
PMIN=${PMIN:-1e-5}
FTOL=${FTOL:-1e-8}
MAXITER=${MAXITER:-1000}
JOBS=${JOBS:-2}
NP=${NP:-1}
SAVE=${SAVE:-0}
OUT=${OUT:-sweep}
LMP=${LMP:-$repo/build/lmp}
EXTRA=${EXTRA:-}
[ -x "$LMP" ] || { echo "sweep.sh: no lmp at $LMP (build first)" >&2; exit 1; }
# box side (units of L+D) giving the paper's initial volume fraction
BOX=${BOX:-$(fiberfric_paper_box "$NF")}
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)

runs=()
for s in $SEEDS; do for g in $GAMMAS; do runs+=("$g $s"); done; done
total=${#runs[@]}
echo "sweep: $total runs (gamma_S: $GAMMAS; seeds: $SEEDS), Nf $NF box $BOX ncycle $NCYCLE," \
     "$JOBS at a time, $NP rank(s) each -> $OUT"
export repo LMP NF N ASPECT NCYCLE DVV PMAX PMIN FTOL MAXITER NP SAVE OUT BOX EXTRA total

one() {
  g=$1; s=$2; i=$3
  d="$OUT/${g}_${s}"
  if [ -f "$d/DONE" ]; then echo "[$i/$total] gamma $g seed $s: done before, skipped"; return 0; fi
  mkdir -p "$d"; cd "$d"
  # a run killed before its end goes on from its last checkpoint (in.cycle -var resume)
  resume=no
  if [ -f cycle.dat.checkpoint ]; then resume=yes; else rm -f cycle.dat restart.*; fi
  t0=$(date +%s)
  echo "[$i/$total] gamma $g seed $s: started $(date +%T)$([ $resume = yes ] && echo ", resumed")"
  pre=()
  [ "$NP" -gt 1 ] && pre=(mpirun --allow-run-as-root --oversubscribe -np "$NP")
  # in.cycle's line per state, live, under the run's name
  set -o pipefail
  if "${pre[@]}" "$LMP" -in "$repo/examples/cycle/in.cycle" -nocite -screen none -log log.lammps \
       -var progress stdout -var resume $resume \
       -var gamma "$g" -var seed "$s" -var Nf "$NF" -var N "$N" -var aspect "$ASPECT" \
       -var box "$BOX" -var ncycle "$NCYCLE" -var dvv "$DVV" -var Pmax "$PMAX" \
       -var Pmin "$PMIN" -var ftol "$FTOL" -var maxiter "$MAXITER" -var save "$SAVE" \
       -var out cycle.dat -var analyze no -var images no $EXTRA \
       -var tools "$repo/tools" -var potentials "$repo/potentials" |
       sed -u "s/^/[$i\/$total] gamma $g seed $s: /"; then
    touch DONE
    n=$(grep -vc '^#' cycle.dat || true)
    echo "[$i/$total] gamma $g seed $s: finished in $(( $(date +%s) - t0 )) s, $n states"
  else
    echo "[$i/$total] gamma $g seed $s: FAILED after $(( $(date +%s) - t0 )) s (see $d/log.lammps)"
    return 1
  fi
}
export -f one

t0=$(date +%s)
i=0
for r in "${runs[@]}"; do i=$((i+1)); echo "$r $i"; done |
  xargs -P "$JOBS" -L 1 bash -c 'one $0 $1 $2' && rc=0 || rc=$?
echo "sweep: finished in $(( $(date +%s) - t0 )) s (rc $rc); analyse with:"
echo "  \$(tools/find-python.sh) tools/analyze_cycle.py $OUT"
exit $rc
