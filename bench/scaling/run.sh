#!/bin/bash
# Scaling: time per force evaluation and memory of pair fiber/hertz and
# fiber/hertz/history (gamma_S = 0.5) on frozen random assemblies of NF
# fibers (volume fraction 0.27 as bench/friction), 1 and 2 MPI ranks, and
# LAMMPS's lj/cut (melt, same build) at similar atom counts.
# Writes bench/scaling/results.tsv; bench/scaling/report.py makes the table.
#
#   bench/scaling/run.sh        (env: SIZES="250 1000 4000 25000 100000", NPS="1 2",
#                                STYLES="hertz history", OUT=bench/scaling/results.tsv,
#                                LJ=1: also lj/cut, BONDED=1: also fiber/hertz with
#                                LAMMPS's harmonic bonds and angles, LOCALITY=1: also
#                                the locality runs into LOCALITY_OUT=bench/scaling/locality.tsv,
#                                REPEATS=2: the sweeps of the table again into
#                                REPEATS_OUT=bench/scaling/repeats.tsv)
#
# The frozen run is bench/friction/in.bench: run 0, zero velocities,
# fix setforce 0 0 0, then NSTEP = max(20, 25000/NF) steps (with 3 steps the
# slower first evaluations after setup weigh in: +14% per evaluation at 25,000
# fibers against 30 steps, on a loaded machine), each one force evaluation of the same
# configuration with no neighbor rebuild (setup excluded from the timings).
# The assemblies are NOT relaxed (random straight fibers with overlaps): the
# cost per evaluation is dominated by the neighbor pairs in reach
# (cutoff D + 2 segmax), not by the number of contacts.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$root/tools/common.sh"
SIZES=${SIZES:-"250 1000 4000 25000 100000"}
NPS=${NPS:-"1 2"}
STYLES=${STYLES:-"hertz history"}
L0=4.75
work=$(mktemp -d /tmp/fiberfric_scaling.XXXXXX)
[ -n "${KEEP:-}" ] || trap 'rm -rf "$work"' EXIT
fiberfric_private_lmp "$work"
cp "$root"/bench/friction/in.bench "$root"/bench/friction/in.pair.* "$work/"
cd "$work"
run() {    # np, log, args...
  local np=$1; shift
  if [ "$np" -gt 1 ]; then
    mpirun --allow-run-as-root --oversubscribe -np "$np" "$work/bin/lmp" "$@"
  else
    "$work/bin/lmp" "$@"
  fi
}
# the timing-breakdown columns (avg time over ranks) and the other numbers
parse() {    # log nstep -> pair neigh comm modify loop mem_MB neighbors
  awk -v n="$2" '
    /^Loop time of/ {loop=$4}
    /^Pair +\|/ {pair=$5} /^Neigh +\|/ {neigh=$5} /^Comm +\|/ {comm=$5} /^Modify +\|/ {mod=$5}
    /^Bond +\|/ {bond=$5} /^Other +\|/ {other=$4}
    /Per MPI rank memory allocation/ {mem=$(NF-1)}
    /^Total # of neighbors/ {nn=$NF}
    END {printf "%.4g\t%.4g\t%.4g\t%.4g\t%.4g\t%.4g\t%.4g\t%s\t%s\n", 1e3*pair/n, 1e3*bond/n,
         1e3*neigh/n, 1e3*comm/n, 1e3*mod/n, 1e3*other/n, 1e3*loop/n, mem, nn}' "$1"
}
out=${OUT:-$here/results.tsv}
echo -e "style\tfibers\tatoms\tranks\tnstep\tpair_ms\tbond_ms\tneigh_ms\tcomm_ms\tmodify_ms\tother_ms\tloop_ms_per_eval\tmem_MB_per_rank(max)\tneighbor_pairs\tload_avg" > "$out"
# data.NF: NF random straight fibers at volume fraction 0.27 (the 250-fiber box scaled)
assembly() {
  local side
  side=$(python3 -c "print('%.6f' % (24.0 * ($1 / 250.0) ** (1.0 / 3.0)))")
  python3 "$root/tools/make_assembly.py" --fibers "$1" --segments 4 --aspect 20 \
    --box-factor "$(python3 -c "print($side / 20.0)")" --seed 1 -o data.$1
}
# every style of STYLES at every size on the given ranks, with in.bench's
# BONDED terms (default fiber; harmonic: style named <style>+harmonic): rows
# (after prefix) into file, logs named log.<style>.<fibers>.<ranks> after logprefix
fiber_sweep() {    # file nps prefix logprefix [bonded]
  local nf nstep style name np log bonded=${5:-fiber}
  for nf in $SIZES; do
    nstep=$(python3 -c "print(max(20, int(25000 // $nf)))")
    [ -f data.$nf ] || assembly "$nf"
    for style in $STYLES; do
      name=$style
      [ "$bonded" = fiber ] || name=$style+$bonded
      for np in $2; do
        log=$4log.$name.$nf.$np
        run "$np" -in in.bench -log $log -screen none -var DATA data.$nf -var L0 $L0 \
          -var STYLE $style -var NSTEP $nstep -var BONDED $bonded
        echo -e "$3$name\t$nf\t$((5 * nf))\t$np\t$nstep\t$(parse $log $nstep)\t$(cut -d' ' -f1 /proc/loadavg)" >> "$1"
        tail -1 "$1"
      done
    done
  done
}
fiber_sweep "$out" "$NPS" "" ""
# The bonded terms side by side: fiber/hertz with LAMMPS's bond and angle
# harmonic in place of fiber/stretch and fiber/bend, 1 rank, every size
if [ "${BONDED:-1}" = 1 ]; then STYLES=hertz fiber_sweep "$out" 1 "" "" harmonic; fi
# Locality: the 1000-fiber assembly replicated 27 times as a 3x3x3 cube, as
# a column along z and as one along x. Every copy has the same contacts, so
# the work per atom is the same; only the memory layout differs. LAMMPS sorts
# atoms by spatial bins, x fastest and z slowest, so the atoms a force
# evaluation touches together span a slab of about 2 (cutoff) Lx Ly: small
# for the z column, large for the x column.
lout=${LOCALITY_OUT:-$here/locality.tsv}
if [ "${LOCALITY:-1}" = 1 ]; then
  [ -f data.1000 ] || assembly 1000
  echo -e "copies\tatoms\tnstep\trepeat\tpair_ms\tbond_ms\tloop_ms_per_eval\tneighbor_pairs\tload_avg" > "$lout"
  for rep in 1 2; do
    for r in "1 1 1" "1 1 27" "3 3 3" "27 1 1"; do
      set -- $r
      # one copy: as many atom-evaluations as 20 steps of 27 copies
      nstep=$([ "$r" = "1 1 1" ] && echo 540 || echo 20)
      run 1 -in in.bench -log log.locality.$1x$2x$3.$rep -screen none -var DATA data.1000 -var L0 $L0 \
        -var STYLE hertz -var NSTEP $nstep -var RX $1 -var RY $2 -var RZ $3
      echo -e "$1x$2x$3\t$((5000 * $1 * $2 * $3))\t$nstep\t$rep\t$(parse log.locality.$1x$2x$3.$rep $nstep |
        awk -F'\t' -v OFS='\t' '{print $1, $2, $7, $9}')\t$(cut -d' ' -f1 /proc/loadavg)" >> "$lout"
      tail -1 "$lout"
    done
  done
fi
# lj/cut reference: LAMMPS melt (fcc 0.8442, cutoff 2.5, skin 0.3) with
# 4 n^3 atoms close to the fiber atom counts; the same frozen protocol
cat > in.lj <<'LJ'
units lj
atom_style atomic
lattice fcc 0.8442
region box block 0 ${n} 0 ${n} 0 ${n}
create_box 1 box
create_atoms 1 box
mass 1 1.0
velocity all create 3.0 87287 loop geom
pair_style lj/cut 2.5
pair_coeff 1 1 1.0 1.0 2.5
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
run 0 post no
velocity all set 0.0 0.0 0.0
fix freeze all setforce 0.0 0.0 0.0
fix nve all nve
thermo ${NSTEP}
run ${NSTEP}
LJ
lj_sweep() {    # file nps prefix logprefix (as fiber_sweep)
  local nf n nstep np log
  for nf in $SIZES; do
    n=$(python3 -c "print(max(1, round((5 * $nf / 4.0) ** (1.0 / 3.0))))")
    nstep=$(python3 -c "print(max(20, int(25000 // $nf)))")
    for np in $2; do
      log=$4log.lj.$nf.$np
      run "$np" -in in.lj -log $log -screen none -var n $n -var NSTEP $nstep
      echo -e "$3lj/cut\t-\t$((4 * n * n * n))\t$np\t$nstep\t$(parse $log $nstep)\t$(cut -d' ' -f1 /proc/loadavg)" >> "$1"
      tail -1 "$1"
    done
  done
}
if [ "${LJ:-1}" = 1 ]; then lj_sweep "$out" "$NPS" "" ""; fi
# REPEATS more sweeps (every style, size and rank count of the table) into
# REPEATS_OUT, for the spread of the exponents and efficiencies between runs
# of the same build
rout=${REPEATS_OUT:-$here/repeats.tsv}
if [ "${REPEATS:-2}" -gt 0 ]; then
  echo -e "repeat\t$(head -1 "$out")" > "$rout"
  for k in $(seq "${REPEATS:-2}"); do
    fiber_sweep "$rout" "$NPS" "$k\t" "r$k."
    if [ "${LJ:-1}" = 1 ]; then lj_sweep "$rout" "$NPS" "$k\t" "r$k."; fi
  done
fi
mkdir -p "$here/logs" && cp log.* "$here/logs/"
rm -f "$here"/logs/data.* 2>/dev/null || true
