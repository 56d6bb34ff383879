#!/usr/bin/env bash
# The paper's study (doc/results.md): for every gamma_S x seed, two
# compression-release cycles (examples/cycle/in.cycle, the second measured)
# and the moduli B, G at NMOD compression states of the second cycle above
# jamming (examples/moduli/in.moduli). Each finished run goes to DATA:
#   cycle.g<gamma>.s<seed>[.<tag>].dat    in.cycle's output
#   moduli.g<gamma>.s<seed>[.<tag>].dat   rho B G P z states unconverged B_linear G_linear
#   strain.g<gamma>.s<seed>[.<tag>].dat   in.moduli's relaxed increments, after the state k
#   runs.tsv                              one line per run: how it was made
# and doc/results.md is then made from DATA by tools/make_results.py.
# A run already in runs.tsv is skipped: the study can be continued. A run
# stopped in its cycle goes on from the cycle's last checkpoint, one stopped
# in its moduli at the moduli (same OUT). The cycles' lines per state show
# as they come. runs.tsv's cycle_s is in.cycle's RESULT time, which counts the
# parts of a resumed cycle before its resume.
#
#   tools/paper_study.sh                                 (the paper's set: 5 gamma_S x 3 seeds, 250 fibers)
#   GAMMAS="0 0.5" SEEDS=1 NF=100 TAG=nf100 tools/paper_study.sh   (a variant of the model or the numerics)
#
# Environment (defaults in brackets):
#   GAMMAS ["0 0.1 0.2 0.5 0.8"]  SEEDS ["1 2 3"]  NF [250]  N [4]
#   KN [1: factor on the material set's k_n]  KT [1: factor on k_t's default]
#   SLIP [remove: the paper's slip rule; truncate: Cundall-Strack, pair fiber/hertz/history slip]
#   TAG [: set by the non-default settings]  NMOD [6]  DEPS [0.005: moduli strain increment]
#   JOBS [2: runs at a time]  OUT [build/study]  DATA [doc/data]  LMP [build/lmp]
set -eu
. "$(dirname "$0")/common.sh"
repo=$FIBERFRIC_REPO
GAMMAS=${GAMMAS:-"0 0.1 0.2 0.5 0.8"}
SEEDS=${SEEDS:-"1 2 3"}
NF=${NF:-250}; N=${N:-4}; KN=${KN:-1}; KT=${KT:-1}; SLIP=${SLIP:-remove}
NMOD=${NMOD:-6}; DEPS=${DEPS:-0.005}; JOBS=${JOBS:-2}
OUT=${OUT:-$FIBERFRIC_BUILD_DIR/study}
DATA=${DATA:-$repo/doc/data}
TAG=${TAG-}
if [ -z "$TAG" ]; then
  [ "$NF" = 250 ] || TAG=${TAG:+$TAG.}nf$NF
  [ "$N" = 4 ] || TAG=${TAG:+$TAG.}N$N
  [ "$KN" = 1 ] || TAG=${TAG:+$TAG.}kn$KN
  [ "$KT" = 1 ] || TAG=${TAG:+$TAG.}kt$KT
  [ "$SLIP" = remove ] || TAG=${TAG:+$TAG.}$SLIP
fi
# impossible settings stop the study before any build or run: need NAME
# VALUE CONDITION RANGE, CONDITION in awk on the number x (whole: digits
# only, as make_assembly.py and in.cycle read integers)
need() {
  awk -v x="$2" "BEGIN {whole = x ~ /^[0-9]+\$/; if (x !~ /^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?\$/) exit 1
                       x += 0; exit !($3)}" || die "$1 = '$2': $4"
}
for v in $GAMMAS; do need GAMMAS "$v" "x >= 0" "each gamma_S must be >= 0"; done
for v in $SEEDS; do need SEEDS "$v" whole "each seed must be an integer >= 0"; done
need NF "$NF" "whole && x >= 1" "the number of fibers must be an integer >= 1"
need N "$N" "whole && x >= 1" "segments per fiber must be an integer >= 1"
need KN "$KN" "x > 0" "the factor on k_n must be > 0"
need KT "$KT" "x > 0" "the factor on k_t must be > 0"
need NMOD "$NMOD" "whole && x >= 1" "moduli states per run must be an integer >= 1"
need DEPS "$DEPS" "x > 0" "the moduli strain increment must be > 0"
need JOBS "$JOBS" "whole && x >= 1" "runs at a time must be an integer >= 1"
[ "$SLIP" = remove ] || [ "$SLIP" = truncate ] || die "SLIP = '$SLIP': must be remove or truncate"
mkdir -p "$OUT" "$DATA"
OUT=$(cd "$OUT" && pwd); DATA=$(cd "$DATA" && pwd)
fiberfric_private_lmp "$OUT"
lmp=$OUT/bin/lmp
version=$("$lmp" -h | sed -n 's/.*Simulator - \(.*\)/\1/p' | head -n 1)

# the material set's k_n, and k_t's default k_n sqrt(0.01 D) (D = 1)
kn0=$(fiberfric_material_kn "$lmp")
# sweep.sh passes N itself; K_B = N/4 keeps the material of N = 4
extra="-var fiber_KB $(awk -v n="$N" 'BEGIN{print n/4}')"
[ "$KN" = 1 ] || extra="$extra -var kn $(awk -v k="$kn0" -v f="$KN" 'BEGIN{printf "%.10g", k*f}')"
[ "$SLIP" = remove ] || extra="$extra -var slip $SLIP"
[ "$KT" = 1 ] || extra="$extra -var kt $(awk -v k="$kn0" -v f="$KN" -v t="$KT" 'BEGIN{printf "%.10g", 0.1*k*f*t}')"
[ -f "$DATA/runs.tsv" ] || echo -e "file\tgamma_S\tseed\tNf\tN\tk_n\tk_t_factor\tLAMMPS\tcycle_s\tstates\tunconverged\tmoduli_s\tmoduli_states\tmoduli_unconverged\tfinished\tcommand" > "$DATA/runs.tsv"
export repo lmp version extra OUT DATA TAG NF N KN KT SLIP NMOD DEPS

one() {
  set -o pipefail
  g=$1; s=$2
  name=g$g.s$s${TAG:+.$TAG}
  if awk -v f="cycle.$name.dat" '$1 == f {found = 1} END {exit !found}' "$DATA/runs.tsv"; then
    echo "$name: in $DATA/runs.tsv, skipped"; return 0
  fi
  d=$OUT/$name/${g}_$s
  t1=$(date +%s)
  # a run stopped in its moduli resumes there: its cycle finished and kept its restart files
  if grep -q '^sweep: finished .*(rc 0)' "$OUT/$name.sweep.txt" 2>/dev/null && [ -f "$d/restart.$s.1" ]; then
    t0=$((t1 - $(sed -n 's/^sweep: finished in \([0-9]*\) s.*/\1/p' "$OUT/$name.sweep.txt")))
    echo "$name: cycle done in $OUT/$name, resumed at the moduli"
  else
    t0=$t1
    # the cycle's line per state live (and in the sweep's log); a cycle killed
    # before its end goes on from its last checkpoint (sweep.sh)
    GAMMAS=$g SEEDS=$s NF=$NF N=$N SAVE=1 JOBS=1 OUT="$OUT/$name" LMP="$lmp" EXTRA="$extra" \
      bash "$repo/tools/sweep.sh" 2>&1 | tee "$OUT/$name.sweep.txt" | sed -u -n "s/^\[1\/1\] /$name: /p" ||
      { echo "$name: cycle FAILED ($OUT/$name.sweep.txt)"; return 1; }
    t1=$(date +%s)
  fi
  # the NMOD compression states of the last cycle with P > 1e-3 (jammed),
  # evenly spaced from the first to the last; restart.<seed>.<k> is state k
  ks=$(fiber_awk "$d/cycle.dat" "cycle phase P" -v n="$NMOD" '!/^#/ && $c_phase == 1 {
          c = $c_cycle; if (c != last) {k = 0; m = 0; last = c}; k++; if ($c_P > 1e-3) j[++m] = k}
        END {if (m < n) n = m; for (i = 0; i < n; i++) printf "%d ", j[1 + int(i * (m - 1) / (n > 1 ? n - 1 : 1) + 0.5)]}')
  { echo "# rho B G P z states unconverged B_linear G_linear (in.moduli -var deps $DEPS from compression state k of the last cycle of cycle.$name.dat, k = $ks; B_linear, G_linear: linear response, nan with friction)"
    echo "# columns: rho B G P z states unconverged B_linear G_linear"; } > "$d/moduli.sum"
  ms=0; mu=0
  for k in $ks; do
    (cd "$d" && "$lmp" -in "$repo/examples/moduli/in.moduli" -nocite -screen none -log log.moduli.$k \
       -var file restart.$s.$k -var deps "$DEPS" -var out moduli.$k.dat -var N "$N" $extra \
       -var tools "$repo/tools" -var potentials "$repo/potentials" -var progress stdout) |
      sed -u "s/^/$name: moduli at state $k: /" || { echo "$name: moduli at state $k FAILED"; return 1; }
    read -r rho B G P z n u bl gl < <(fiber_moduli "$d/moduli.$k.dat" rho B G P z states unconverged \
                                        B_linear G_linear)
    echo "$rho $B $G $P $z $n $u $bl $gl" >> "$d/moduli.sum"
    ms=$((ms + n)); mu=$((mu + u))
  done
  t2=$(date +%s)
  # the cycle's time from in.cycle, which counts the parts before a resume too
  # (a resumed sweep's own clock starts at the resume)
  cyc=$(sed -n 's/^RESULT time \([0-9]*\) s$/\1/p' "$d/log.lammps" | tail -n 1)
  [ -n "$cyc" ] || cyc=$((t1 - t0))
  cp "$d/cycle.dat" "$DATA/cycle.$name.dat"
  cp "$d/moduli.sum" "$DATA/moduli.$name.dat"
  # in.moduli's column description and names, with k first
  { sed -n '2s/^# /# k /p; s/^# columns: /# columns: k /p' "$d/moduli.$k.dat"
    for k in $ks; do awk -v k="$k" '!/^#/ {print k, $0}' "$d/moduli.$k.dat"; done; } > "$DATA/strain.$name.dat"
  states=$(grep -vc '^#' "$d/cycle.dat")
  unconv=$(fiber_awk "$d/cycle.dat" converged '!/^#/ && $c_converged == 0 {n++} END {print n + 0}')
  knv=$(awk '/^# gamma_S/ {print $NF}' "$d/cycle.dat")
  cmd="GAMMAS=$g SEEDS=$s NF=$NF N=$N KN=$KN KT=$KT SLIP=$SLIP NMOD=$NMOD DEPS=$DEPS tools/paper_study.sh"
  # the lock on a descriptor of runs.tsv, not flock -c: that runs $SHELL,
  # which may be dash, whose echo prints -e into the row
  { flock 9
    printf '%s\t' "cycle.$name.dat" "$g" "$s" "$NF" "$N" "$knv" "$KT" "$version" "$cyc" "$states" \
      "$unconv" "$((t2 - t1))" "$ms" "$mu" "$(date -u +%FT%TZ)" >&9
    printf '%s\n' "$cmd" >&9; } 9>> "$DATA/runs.tsv"
  rm -f "$d"/restart.* "$d"/moduli.*.dat.restart
  echo "$name: cycle $cyc s ($states states, $unconv unconverged), moduli $((t2 - t1)) s ($ms states, $mu unconverged)"
}
export -f one fiber_awk fiber_col fiber_moduli

for s in $SEEDS; do for g in $GAMMAS; do echo "$g $s"; done; done |
  xargs -P "$JOBS" -L 1 bash -c 'one $0 $1'
