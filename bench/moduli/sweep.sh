#!/usr/bin/env bash
# Strain-amplitude sweep of the moduli (issue 25): for every saved state and
# amplitude a, examples/moduli/in.moduli with eps = deps = a (one increment
# of +a and one of -a on each branch, each relaxed to the force-balance
# criterion with fbal FBAL), and, without friction, the linear response of
# the same state (compute fiber/moduli, -var linear auto).
#   bench/moduli/sweep.sh OUT STATE...    (STATE: restart files of in.cycle -var save 1)
# Environment: AMPS ["1e-6 1e-5 1e-4 1e-3 3e-3 1e-2 3e-2"], FBAL [1e-9],
# NP [1: MPI ranks], LMP [build/lmp], N [4] and KB [1] (in.cycle's -var N, fiber_KB).
# Output: OUT/sweep.tsv, one line per state and amplitude (state: k of
# restart.<seed>.<k>, rho z P
# amplitude B G B_linear G_linear states unconverged seconds); each run's
# log and moduli file in OUT/runs/.
set -eu
repo=$(cd "$(dirname "$0")/../.." && pwd)
. "$repo/tools/common.sh"
[ $# -ge 2 ] || die "usage: bench/moduli/sweep.sh OUT STATE..."
out=$1; shift
AMPS=${AMPS:-"1e-6 1e-5 1e-4 1e-3 3e-3 1e-2 3e-2"}
FBAL=${FBAL:-1e-9}; NP=${NP:-1}; N=${N:-4}; KB=${KB:-1}
LMP=${LMP:-$FIBERFRIC_BUILD_DIR/lmp}
mkdir -p "$out/runs"
out=$(cd "$out" && pwd)
fiberfric_private_lmp "$out"
lmp=$out/bin/lmp
launch=()
if [ "$NP" -gt 1 ]; then fiberfric_mpi_env; launch=(mpirun -np "$NP"); fi
tsv=$out/sweep.tsv
printf "# state rho z P amplitude B G B_linear G_linear states unconverged seconds (in.moduli -var eps a -var deps a -var fbal %s; B, G, linear in K_B l0/L^4)\n" "$FBAL" > "$tsv"
echo "# columns: state rho z P amplitude B G B_linear G_linear states unconverged seconds" >> "$tsv"
for state in "$@"; do
  st=$(basename "$state")
  # the state's number: k of restart.<seed>.<k>
  k=${st##*.}
  case "$k" in *[!0-9]* | "") die "$state: not a restart.<seed>.<k> of in.cycle -var save 1" ;; esac
  for a in $AMPS; do
    t0=$(date +%s.%N)
    f=$out/runs/moduli.$st.$a.dat
    "${launch[@]}" "$lmp" -in "$repo/examples/moduli/in.moduli" -nocite -screen none \
      -log "$out/runs/log.$st.$a" -var file "$(cd "$(dirname "$state")" && pwd)/$st" \
      -var eps "$a" -var deps "$a" -var fbal "$FBAL" -var N "$N" -var fiber_KB "$KB" \
      -var out "$f" -var tools "$repo/tools" -var potentials "$repo/potentials" > /dev/null ||
      die "in.moduli failed on $st at amplitude $a: $out/runs/log.$st.$a"
    secs=$(awk -v t0="$t0" -v t1="$(date +%s.%N)" 'BEGIN {printf "%.1f", t1 - t0}')
    # rho z P of the relaxed state (branch 0's row), the moduli from the last line
    read -r rho z P < <(fiber_awk "$f" "branch rho z P" '!/^#/ && $c_branch == 0 {print $c_rho, $c_z, $c_P; exit}')
    read -r B G n u bl gl < <(fiber_moduli "$f" B G states unconverged B_linear G_linear)
    echo "$k $rho $z $P $a $B $G $bl $gl $n $u $secs" >> "$tsv"
    tail -n 1 "$tsv"
  done
done
