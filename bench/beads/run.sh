#!/bin/bash
# The fiber model against bead chains (the usual LAMMPS workaround: overlapping
# spheres, GRANULAR gran/hertz/history, bonds, angles) at spacings D/2 and D:
#  1. roughness: a straight frictionless fiber (or bead row) slides along
#     another at a fixed axis distance 0.95 D; tangential force felt,
#     normalized by the mean normal force                   -> roughness.tsv
#  2. cost per force evaluation, frozen 250-fiber assembly   -> cost.tsv
#  3. time to relax one compression step dV/V = 3% of a 100-fiber assembly
#     compressed to volume fraction 0.27 (jammed)            -> relax.tsv,
#     relax_trace.tsv (fmax against wall time, every 100 steps),
#     relax_setup.tsv (start state, bead parameters, machine)
#   bench/beads/run.sh      (env: LMP=build/lmp; KEEP=1 keeps the work folder)
# One lmp process at a time, 1 rank. Tables: bench/beads/report.py.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$root/tools/common.sh"
work=$(mktemp -d /tmp/fiberfric_beads.XXXXXX)
[ -n "${KEEP:-}" ] && echo "work folder: $work" >&2
[ -n "${KEEP:-}" ] || trap 'rm -rf "$work"' EXIT
fiberfric_private_lmp "$work"
lmp="$work/bin/lmp"
load() { cut -d' ' -f1 /proc/loadavg; }
cd "$work"
t_start=$(date +%s)

# ---- 1. roughness ----
"$lmp" -in "$here/in.slide.fiber" -log none -screen none -var out fiber.dat
for s in 0.5 1.0; do
  "$lmp" -in "$here/in.slide.beads" -log none -screen none -var s $s -var out beads.$s.dat
done
python3 - fiber.dat beads.0.5.dat beads.1.0.dat > "$here/roughness.tsv" <<'PY'
import sys
print("model\tspacing_D\tmax_abs_Ft_over_mean_Fn\tFn_range_over_mean_Fn\tmin_Fn_over_mean_Fn\tpositions\tstep_D")
names = {"fiber.dat": ("fiber/hertz (segments)", "-"), "beads.0.5.dat": ("bead chain", "0.5"),
         "beads.1.0.dat": ("bead chain", "1.0")}
for f in sys.argv[1:]:
    r = [list(map(float, l.split())) for l in open(f) if not l.startswith("#")]
    fx = [a[1] for a in r]; fz = [a[2] for a in r]; m = sum(fz) / len(fz)
    print("%s\t%s\t%.3g\t%.3g\t%.3g\t%d\t0.02" % (*names[f], max(abs(v) for v in fx) / m,
                                                (max(fz) - min(fz)) / m, min(fz) / m, len(r)))
PY

# ---- 2. cost per force evaluation, frozen (bench/friction/in.bench protocol) ----
# the same 250 random fibers (volume fraction 0.27, not relaxed) as segments
# (fiber/hertz/history gamma_S 0.5, fiber/hertz) and as bead chains
python3 "$root/tools/make_assembly.py" --fibers 250 --segments 4 --aspect 20 --box-factor 1.2 \
  --seed 1 -o fib.data
cp "$root"/bench/friction/in.bench "$root"/bench/friction/in.pair.* .
declare -A costload
for st in history hertz; do
  costload[fib.$st]=$(load)
  "$lmp" -in in.bench -log log.fib.$st -screen none -var DATA fib.data -var L0 4.75 \
    -var STYLE $st -var NSTEP 100
done
for s in 0.5 1.0; do
  python3 "$here/beads_from_fibers.py" fib.data $s 1.0 beads.$s.data
  costload[beads.$s]=$(load)
  "$lmp" -in "$here/in.bench.beads" -log log.beads.$s -screen none -var DATA beads.$s.data \
    -var S $s -var NSTEP 100
done
{
  echo -e "model\tspacing_D\tfibers\tatoms\tneighbor_pairs\tpair_ms\tloop_ms\tmemory_MB\tsteps\tload"
  for f in fib.history fib.hertz beads.0.5 beads.1.0; do
    case $f in
      fib.history) name="fiber/hertz/history (gamma_S 0.5)"; s=- ;;
      fib.hertz) name="fiber/hertz"; s=- ;;
      beads.*) name="bead chain, gran/hertz/history (xmu 0.5)"; s=${f#beads.} ;;
    esac
    awk -v name="$name" -v s=$s -v ld=${costload[$f]} '/^Loop time of/ {loop=$4; n=$9; at=$12}
      /^Pair +\|/ {pair=$5} /^Total # of neighbors/ {nn=$NF} /Per MPI rank memory/ {mem=$(NF-1)}
      END {printf "%s\t%s\t250\t%d\t%d\t%.3g\t%.3g\t%s\t%d\t%s\n", name, s, at, nn, 1e3*pair/n, 1e3*loop/n, mem, n, ld}' log.$f
  done
} > "$here/cost.tsv"

# ---- 3. relax time of one compression step ----
# start: 100 frictionless fibers (paper_reduced, N 4, aspect 20), random at
# volume fraction 0.149, compressed by 20 steps of 3% (fire, ftol 1e-3, 1000
# iterations per step) to rho = 0.27, above jamming (rho_C = 0.24 at
# gamma_S 0, doc/results.md), and relaxed there to an equilibrium (cg, line
# forcezero, max |f_i| < 1e-9). Every relaxation of the step goes to FTOL per
# node (ftol S/l0 per bead); in.relax.fiber then settles each fiber run by cg
# to show how far from an equilibrium it stopped.
FTOL=${FTOL:-1e-6}
pv=(-var tools "$root/tools" -var potentials "$root/potentials")
"$lmp" -in "$here/in.prep.fiber" -log log.prep -screen none "${pv[@]}" -var Nf 100 -var box 1.09 \
  -var nstep 20 -var ftol 1e-3 -var out start.data
Fc=$(awk '/^PREP/ {for (i = 1; i < NF; i++) if ($i == "Fc") print $(i+1)}' log.prep)
runs=()
# the fiber model: cg (in.cycle's frictionless minimizer) first, the reference
# of the ratios; fire; damped dynamics at the critical damping (as the beads)
for m in cg fire md; do
  nmax=400000; [ $m = fire ] && nmax=100000
  ld=$(load)
  "$lmp" -in "$here/in.relax.fiber" -log log.relax.fiber.$m -screen none "${pv[@]}" -var DATA start.data \
    -var ftol $FTOL -var maxiter $nmax -var min $m -var Fc "$Fc"
  label=$m; [ $m = cg ] && label="cg line forcezero"; [ $m = md ] && label="md, damping 1x critical"
  runs+=("fiber/hertz (segments)|$label|-|log.relax.fiber.$m|$ld")
done
# bead chains: damped dynamics (critical damping, 0.3x and 3x of it at D/2)
# and fire, step caps 400000 (md) and 100000 (fire) iterations; the first run
# of a spacing relaxes the converted chains at the start volume and saves
# them, the others start from that save
for s in 0.5 1.0; do
  python3 "$here/beads_from_fibers.py" start.data $s 1.0 relax.beads.$s.data angles
  cases="md:1 fire:1"
  [ $s = 0.5 ] && cases="md:1 md:0.3 md:3 fire:1"
  pre=(-var DATA relax.beads.$s.data -var premax 1000000 -var save 1 -var saved start.beads.$s.data)
  for c in $cases; do
    integ=${c%%:*}; g=${c#*:}
    nmax=400000; [ $integ = fire ] && nmax=100000
    ld=$(load)
    "$lmp" -in "$here/in.relax.beads" -log log.relax.$s.$integ.$g -screen none "${pv[@]}" \
      -var S $s "${pre[@]}" -var ftol $FTOL -var Fc "$Fc" -var integ $integ \
      -var gfac $g -var nmax $nmax
    pre=(-var DATA start.beads.$s.data -var premax 0)
    label=$integ; [ $integ = md ] && label="md, damping ${g}x critical"
    runs+=("bead chain|$label|$s|log.relax.$s.$integ.$g|$ld")
  done
done
python3 "$here/relax_tsv.py" "$here/relax.tsv" "$here/relax_trace.tsv" $FTOL "${runs[@]}"
# set-up values for the report: start state, bead parameters, machine
{
  echo -e "key\tvalue"
  awk '/^PREP/ {for (i = 2; i < NF; i += 2) printf "start_%s\t%s\n", $i, $(i+1)}' log.prep
  for s in 0.5 1.0; do
    awk -v s=$s '/^PARAMS/ {for (i = 4; i < NF; i += 2) printf "beads_%s_%s\t%s\n", s, $i, $(i+1)}' \
      log.relax.$s.md.1
  done
  echo -e "dvv\t0.03"
  echo -e "lammps\t$(head -1 log.prep)"
  echo -e "cores\t$(nproc)"
  echo -e "date\t$(date -u +%Y-%m-%d)"
  echo -e "run_sh_wall_s\t$(( $(date +%s) - t_start ))"
} > "$here/relax_setup.tsv"
cat "$here/roughness.tsv" "$here/cost.tsv" "$here/relax.tsv" "$here/relax_setup.tsv"
