#!/bin/bash
# Bending accuracy against the number of segments N at fixed fiber length
# (the paper's reduced set: L = 19 D, K_B = 1, K_S = 16 (l0/D)^2 K_B, l0 = L/N):
#  - cantilever tip deflection (examples/cantilever/in.cantilever, FIRE) against
#    the discrete F L^3/(3 kappa_N) and the continuum F L^3/(3 K_B l0);
#  - buckling force of a periodic chain of 2N segments (in.buckle, bisection)
#    against the discrete F_c and Euler's pi^2 K_B l0 / L^2.
#   bench/bending/run.sh   (env: LMP=build/lmp, NS="2 4 ... 64", FORCE=1e-5,
#                           OUT=bench/bending/results.tsv, KEEP=1 keeps the logs)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$root/tools/common.sh"
NS=${NS:-"2 4 8 16 32 64"}
# tip force (K_B/D): small enough for the linear regime at N = 64 (the
# geometric nonlinearity is 1.6e-3 at 1e-4 and scales as F^2)
FORCE=${FORCE:-1e-5}
OUT=${OUT:-$here/results.tsv}
work=$(mktemp -d /tmp/fiberfric_bending.XXXXXX)
if [ -n "${KEEP:-}" ]; then echo "logs kept in $work" >&2; else trap 'rm -rf "$work"' EXIT; fi
fiberfric_private_lmp "$work"
lmp="$work/bin/lmp"
cd "$work"

now() { date +%s.%N; }
tsv="$work/results.tsv"
printf 'test\tN\tl0\tsimulated\tdiscrete_formula\tcontinuum_formula\trel_err_vs_discrete\trel_err_vs_continuum\twall_s\n' > "$tsv"

# one lmp at a time (the machine is shared): the runs are sequential
for N in $NS; do
  t0=$(now)
  "$lmp" -in "$root/examples/cantilever/in.cantilever" -var potentials "$root/potentials" \
    -var fiber_N "$N" -var force "$FORCE" -log "log.cantilever.$N" -screen none
  t1=$(now)
  grep -q 'Stopping criterion = force tolerance' "log.cantilever.$N" ||
    echo "WARNING: cantilever N = $N did not reach ftol" >&2
  # RESULT lines: "... tip deflection D  F L^3/(3 kappa) T ..." and "... continuum ... C ..."
  awk -v N="$N" -v t0="$t0" -v t1="$t1" '
    /^RESULT cantilever/ {L = $8}
    /^RESULT tip deflection/ {d = $4; t = $8}
    /^RESULT continuum/ {c = $7}
    END {if (d == "" || c == "") exit 1
         printf "cantilever\t%d\t%.10g\t%.10g\t%.10g\t%.10g\t%.6e\t%.6e\t%.3f\n",
                N, L / N, d, t, c, (d - t) / t, (d - c) / c, t1 - t0}' "log.cantilever.$N" >> "$tsv" ||
    { echo "ERROR: no cantilever result for N = $N (log.cantilever.$N)" >&2; exit 1; }
done

local_inputs=1
[ "$(fiberfric_lmp_version "$lmp")" -ge 20231121 ] || local_inputs=0
for N in $NS; do
  t0=$(now)
  "$lmp" -in "$here/in.buckle" -var potentials "$root/potentials" -var fiber_N "$N" \
    -var local_inputs "$local_inputs" \
    -log "log.buckle.$N" -screen none
  t1=$(now)
  # "RESULT buckling N n l0 x F_c x bracket lo hi trials k F_disc x F_Euler x ..."
  awk -v t0="$t0" -v t1="$t1" '
    /^RESULT buckling/ {if ($5 == "FAILED") exit 1; n = $4; l0 = $6; f = $8; d = $15; e = $17}
    END {if (f == "") exit 1
         printf "buckling\t%d\t%.10g\t%.10g\t%.10g\t%.10g\t%.6e\t%.6e\t%.3f\n",
                n, l0, f, d, e, (f - d) / d, (f - e) / e, t1 - t0}' "log.buckle.$N" >> "$tsv" ||
    { echo "ERROR: no buckling result for N = $N (log.buckle.$N)" >&2; exit 1; }
done

cp "$tsv" "$OUT"
column -t -s $'\t' "$OUT"
