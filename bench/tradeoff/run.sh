#!/bin/bash
# Speed against accuracy: one compression-release cycle of a small frictional
# assembly (examples/cycle/in.cycle) for the settings of one knob at a time
# around a baseline. Writes bench/tradeoff/results.tsv (one line per run) and
# keeps each run's per-state output in bench/tradeoff/dat/; the errors against
# the reference runs are computed by bench/tradeoff/report.py. With GAMMA
# other than 0.5, results.gamma$GAMMA.tsv and dat.gamma$GAMMA/ (GAMMA=0:
# fiber/newton in every round). The stopping knob is the force-balance
# tolerance fbal; with friction the minimizer knob is cg_fire, the rule
# before fiber/newton.
#
#   bench/tradeoff/run.sh        (env: LMP=build/lmp NF=40 GAMMA=0.5 CASES="knob:value ...")
#
# Baseline: in.cycle's relaxation (min auto: with friction fiber/newton and
# cg rounds in turn, cg first below jamming, 1000 Newton and 5000 cg
# iterations a round; ftol 1e-8, up to 6 rounds to the force-balance
# criterion fmax <= fbal <F_n>, fbal 1e-6, every state in equilibrium or
# flagged: doc/relaxation.md), N 4, dV/V 0.03, k_n and k_t of the material
# set, skin 0.5, seed 1. Knobs (the value ending in * is the knob's
# reference, its finest setting):
#   N     segments per fiber at fixed fiber length; K_B = N/4 keeps the
#         material (K_B l0, K_S/l0, k_n) of N = 4
#   dvv   volume step dV/V
#   tol   minimizer stopping rule ftol/maxiter (per round; cg and fire rounds
#         take 5 maxiter)
#   fbal  force-balance tolerance of a state (fmax <= fbal <F_n>)
#   min   minimizer
#   kn    k_n as a multiple of the set's (k_t follows it: default rule)
#   kt    k_t as a multiple of its default k_n sqrt(0.01 D)
#   skin  neighbor skin (D): same physics, only the summation order changes,
#         so its "error" is the round-off noise floor of this chaotic system
#   seed  other random assemblies: the sample-to-sample scatter
# N = 1 and 2 cannot run here: a bond must be shorter than half the box
# (minimum image), and the box (0.8 (L+D) at the start) is shorter than
# 2 segmax = 2.4 l0 for l0 >= L/2.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$root/tools/common.sh"
NF=${NF:-40}; GAMMA=${GAMMA:-0.5}
BOX=${BOX:-0.8}; PMAX=${PMAX:-15}; PMIN=${PMIN:-1}
if [ "$GAMMA" = 0 ]; then
  cases="base N:8 N:16* dvv:0.01 dvv:0.003* fbal:1e-2 fbal:1e-4 fbal:1e-8* kn:0.25 kn:4* skin:1.0*
    seed:2 seed:3"
else
  cases="base N:8 N:16* dvv:0.01 dvv:0.003* fbal:1e-2 fbal:1e-4 fbal:1e-8* min:cg_fire
    kn:0.25 kn:4* kt:0.25 kt:4* skin:0.2 skin:1.0* seed:2 seed:3"
fi
CASES=${CASES:-$cases}
tag=""
[ "$GAMMA" = 0.5 ] || tag=".gamma$GAMMA"
work=$(mktemp -d /tmp/fiberfric_tradeoff.XXXXXX)
[ -n "${KEEP:-}" ] || trap 'rm -rf "$work"' EXIT
mkdir -p "$here/dat$tag"
fiberfric_private_lmp "$work"
cp "$root/examples/cycle/in.cycle" "$work/"
# the material set's k_n (k_t defaults to k_n sqrt(0.01 D) = 0.1 k_n, D = 1)
KN0=$(fiberfric_material_kn "$work/bin/lmp")
out=$here/results$tag.tsv
echo -e "knob\tvalue\tref\tN\tdvv\tmin\tftol\tmaxiter\tfbal\tkn\tkt\tskin\tseed\twall_s\tcpu_s\tcycle_evals\tstates\tunconverged\tload_start\tload_end\tdat" > "$out"
cd "$work"
for c in $CASES; do
  k=${c%%:*}; v=${c#*:}; ref=0
  [ "$k" = "$c" ] && v=-
  case $v in *\*) ref=1; v=${v%\*};; esac
  N=4; dvv=0.03; min=auto; ftol=1e-8; maxiter=1000; fbal=1e-6; kn=$KN0; kt=0; skin=0.5; seed=1
  case $k in
    N) N=$v;; dvv) dvv=$v;; min) min=$v;; skin) skin=$v;; seed) seed=$v;; fbal) fbal=$v;;
    tol) ftol=${v%/*}; maxiter=${v#*/};;
    kn) kn=$(python3 -c "print($KN0 * $v)");;
    kt) kt=$(python3 -c "print(0.1 * $KN0 * $v)");;
  esac
  name=$k; [ "$v" = - ] || name=$k.${v//\//_}
  load0=$(cut -d' ' -f1 /proc/loadavg)
  t0=$(date +%s.%N)
  TIMEFORMAT='%U %S'
  { time "$work/bin/lmp" -in in.cycle -log log.$name -screen none -var gamma $GAMMA -var N $N \
    -var fiber_KB "$(python3 -c "print($N / 4)")" -var Nf $NF -var box $BOX -var seed $seed \
    -var dvv $dvv -var min $min -var ftol $ftol -var maxiter $maxiter -var fbal $fbal \
    -var kn $kn -var kt $kt \
    -var skin $skin -var ncycle 1 -var Pmax $PMAX -var Pmin $PMIN -var out $name.dat \
    -var analyze no -var images no -var tools "$root/tools" -var potentials "$root/potentials"; } 2> time.$name
  t1=$(date +%s.%N)
  cpu=$(tail -1 time.$name | awk '{print $1 + $2}')
  # force evaluations of the cycle: every minimization after the first
  # change_box (before it: the relaxation of the random placement)
  evals=$(awk '/change_box all/ {c = 1} c && /force evaluations =/ {s += $NF} END {print s}' log.$name)
  states=$(grep -vc '^#' $name.dat)
  unconv=$(fiber_awk $name.dat converged '!/^#/ && $c_converged == 0 {n++} END {print n + 0}')
  cp $name.dat "$here/dat$tag/"
  # the baseline's log holds LAMMPS's timing breakdown of every minimization
  [ "$k" = base ] && cp log.$name "$here/dat$tag/log.base"
  echo -e "$k\t$v\t$ref\t$N\t$dvv\t$min\t$ftol\t$maxiter\t$fbal\t$kn\t$kt\t$skin\t$seed\t$(python3 -c "print('%.1f' % ($t1 - $t0))")\t$cpu\t$evals\t$states\t$unconv\t$load0\t$(cut -d' ' -f1 /proc/loadavg)\tdat$tag/$name.dat" >> "$out"
  tail -1 "$out"
done
