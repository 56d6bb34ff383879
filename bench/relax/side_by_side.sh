#!/bin/bash
# Two builds of the package on the same cycles, side by side (one rank
# each, both at once on the 2 cores, so that load hits both alike):
# in.cycle with 40 fibers, slip rule SLIP, gamma_S x seed over GAMMAS x
# SEEDS, two cycles, cube side BOX (L+D), no analysis. Writes OUT (a row
# per run and build: wall time, states, flagged states, and the
# fiber/newton lines summed: Newton iterations, Hessian products, solves
# again, minimizations stopped by "trust region too small"); report.py
# makes its table in doc/relaxation.md.
#
#   BEFORE="env LD_LIBRARY_PATH=/tmp/old /tmp/old/lmp" AFTER=build/lmp \
#     bench/relax/side_by_side.sh    (env: GAMMAS="0.5 0.8", SEEDS="1 2 3",
#                                     BOX=0.87: in.cycle's 40-fiber example,
#                                     SLIP=truncate,
#                                     OUT=fast_rerun/warmstart_ab.tsv)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$root/tools/common.sh"
[ -n "${BEFORE:-}" ] && [ -n "${AFTER:-}" ] || die "set BEFORE and AFTER to the two lmp commands"
GAMMAS=${GAMMAS:-"0.5 0.8"}
SEEDS=${SEEDS:-"1 2 3"}
OUT=${OUT:-$here/fast_rerun/warmstart_ab.tsv}
export OMP_NUM_THREADS=1
BOX=${BOX:-0.87}
SLIP=${SLIP:-truncate}
work=$(mktemp -d /tmp/fiberfric_side.XXXXXX)
trap 'rm -rf "$work"' EXIT
printf "run\tbuild\twall_s\tstates\tunconverged\titerations\tproducts\tsolves_again\tstalled\n" > "$OUT"
for g in $GAMMAS; do
  for s in $SEEDS; do
    for b in before after; do
      mkdir -p "$work/$b.g$g.s$s"
      cmd=$BEFORE
      [ "$b" = after ] && cmd=$AFTER
      (cd "$work/$b.g$g.s$s" &&
       /usr/bin/time -f "%e" -o time.txt $cmd -in "$root/examples/cycle/in.cycle" -var Nf 40 \
         -var box "$BOX" -var slip "$SLIP" -var gamma "$g" -var seed "$s" -var analyze no \
         -var images no -var tools "$root/tools" -var potentials "$root/potentials" \
         -log log.lammps -screen none > /dev/null) &
    done
    wait
    for b in before after; do
      d=$work/$b.g$g.s$s
      # the fiber/newton lines of every minimization, summed
      printf "g%s.s%s\t%s\t%s\t%s\n" "$g" "$s" "$b" "$(cat "$d/time.txt")" "$(awk '
        /^RESULT states/ {states = $3; unconv = $5}
        /^  fiber\/newton: [0-9]+ Hessian products/ {products += $2; iterations += $6}
        /^  fiber\/newton: [0-9]+ springs at the Coulomb bound/ {again += $(NF - 2)}
        /Stopping criterion = trust region too small/ {stalled++}
        END {printf "%d\t%d\t%d\t%d\t%d\t%d", states, unconv, iterations, products, again, stalled}' "$d/log.lammps")" >> "$OUT"
    done
  done
done
echo "wrote $OUT"
