#!/usr/bin/env bash
# The near-jamming slope of P against the normal contact law (issue 25,
# item 3): examples/cycle/in.cycle without friction, NF fibers, seeds
# SEEDS, with pair_style fiber/hertz law hertz (F_n = k_n delta^3/2) and
# law linear (F_n = k_n delta), two cycles each (the second measured, rho_C
# refined by bisection), then report.py's table and figure.
#   bench/contact_law/run.sh OUT
# Environment: NF [40], SEEDS [1 2 3 4 5], JOBS [2: runs at a time, 1 rank
# each], LMP [build/lmp].
set -eu
repo=$(cd "$(dirname "$0")/../.." && pwd)
. "$repo/tools/common.sh"
[ $# -eq 1 ] || die "usage: bench/contact_law/run.sh OUT"
out=$(mkdir -p "$1" && cd "$1" && pwd)
NF=${NF:-40}; SEEDS=${SEEDS:-"1 2 3 4 5"}; JOBS=${JOBS:-2}
fiberfric_private_lmp "$out"
export repo out NF lmp=$out/bin/lmp box=$(fiberfric_paper_box "$NF")
one() {
  d=$out/$1.s$2
  mkdir -p "$d" && cd "$d" &&
    "$lmp" -in "$repo/examples/cycle/in.cycle" -nocite -screen none -log log.lammps -var law "$1" \
      -var seed "$2" -var Nf "$NF" -var box "$box" -var analyze no -var images no \
      -var tools "$repo/tools" -var potentials "$repo/potentials" > /dev/null ||
    { echo "$1 seed $2 FAILED: $d/log.lammps"; return 1; }
  echo "$1 seed $2: $(sed -n 's/^RESULT states/states/p' log.lammps)"
}
export -f one
for law in hertz linear; do for s in $SEEDS; do echo "$law $s"; done; done |
  xargs -P "$JOBS" -L 1 bash -c 'one $0 $1'
/usr/bin/python3 "$repo/bench/contact_law/report.py" "$out" --figure "$repo/doc/figures/contact_law_slope.png"
