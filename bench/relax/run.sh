#!/bin/bash
# Relaxation methods compared on saved states of the examples/cycle protocol
# (250 fibers): force evaluations, CPU time, residual largest force against
# the mean contact force, residual P against a long reference relaxation,
# and the minimizer's stopping criterion. Writes results.tsv; report.py
# turns it into doc/relaxation.md.
#
#   bench/relax/run.sh        (env: LMP, MAXITER=10000, FTOL=1e-8, REFITER=40000,
#                              CASES="state:step:gamma ...", METHODS="cg fire ...",
#                              APPEND=1 to add to results.tsv)
# States (bench/relax/states, written by in.states, about 7 min): start = the
# random placement at rho 0.12 before any relaxation; the others are
# relaxed states taken one volume step further as in.cycle does
# (in.method's step): c20 compressed (rho 0.223, the last state below
# jamming), c22 compressed (rho 0.237, just above: P ~ 0.8), c35 compressed
# (rho 0.353, P ~ 100), c36 released (rho 0.342, the first release state).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
LMP=${LMP:-$root/build/lmp}
MAXITER=${MAXITER:-10000}
FTOL=${FTOL:-1e-8}
REFITER=${REFITER:-40000}
export OMP_NUM_THREADS=1
cd "$here"
[ -f states/c36.data.gz ] || { "$LMP" -in in.states -log log.states -screen none && gzip -9f states/*.data; }
version=$("$LMP" -h | sed -n 's/.*Simulator - \([0-9]* [A-Za-z]* [0-9]*\).*/\1/p' | head -1)
methods=${METHODS:-"cg cg_forcezero fire quickmin cg_fire newton auto"}
# abcfire: LAMMPS 2 Aug 2023 and later
[ -n "${METHODS:-}" ] || case "$version" in *2021*) ;; *) methods="$methods fire_abc" ;; esac
cases=${CASES:-"start:none:0 c20:compress:0 c22:compress:0 c35:compress:0 c36:release:0
       start:none:0.5 c22:compress:0.5 c35:compress:0.5"}
out=results.tsv
[ -n "${APPEND:-}" ] || printf "lammps\tstate\tstep\tgamma\tmethod\tstop\titerations\tevaluations\tcpu_s\tP_start\tP\tP_ref\tfmax\tfbar\tcontacts\n" > $out
work=$(mktemp -d /tmp/fiberfric_relax.XXXXXX)
trap 'rm -rf "$work"' EXIT
one() {    # state step gamma method ftol maxiter -> one tsv row (without P_ref)
  local log=$work/log.$1.$2.$3.$4
  "$LMP" -in in.method -var STATE states/$1.data.gz -var step $2 -var gamma $3 -var method $4 \
    -var ftol $5 -var maxiter $6 -log $log -screen none
  /usr/bin/python3 - "$log" <<'PY'
import re, sys
t = open(sys.argv[1]).read()
start = re.search(r'^START P (\S+)', t, re.M).group(1)
end = re.search(r'^END P (\S+) fmax (\S+) fbar (\S+) contacts (\S+)', t, re.M)
t = t[t.index('START P'):]    # the minimizations (method auto: one a round)
stop = re.findall(r'Stopping criterion = (.*)', t)[-1].strip()
counts = re.findall(r'Iterations, force evaluations = (\d+) (\d+)', t)
it = str(sum(int(a) for a, b in counts))
ev = str(sum(int(b) for a, b in counts))
cpu = '%.4g' % sum(float(x) for x in re.findall(r'Loop time of (\S+)', t))
print('\t'.join([stop, it, ev, cpu, start, end.group(1), end.group(2), end.group(3), end.group(4)]))
PY
}
for c in $cases; do
  IFS=: read -r st stp g <<< "$c"
  # reference: cg then fire (with friction fire), 4 times longer
  ref=$(one $st $stp $g ref $FTOL $REFITER | cut -f6)
  for m in $methods; do
    # with friction: fire instead of cg_fire
    [ "$g" = 0 ] || [ "$m" != cg_fire ] || continue
    row=$(one $st $stp $g $m $FTOL $MAXITER)
    IFS=$'\t' read -r stop it ev cpu p0 p fmax fbar nc <<< "$row"
    printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n" "$version" $st $stp $g $m "$stop" $it $ev $cpu $p0 $p $ref $fmax $fbar $nc >> $out
    echo "$st $stp g=$g $m: $stop, $ev evaluations, $cpu s, P $p (ref $ref), fmax $fmax fbar $fbar" >&2
  done
done

# force-bearing contacts against compute fiber/stats fmin on relaxed states
"$LMP" -in in.threshold -log $work/log.threshold -screen none
printf "state\trho\tP\tz_all\tz_1e-10\tz_1e-9\tz_1e-8\tz_1e-7\tz_1e-6\tz_1e-5\n" > threshold.tsv
sed -n 's/^THRESHOLD //p' $work/log.threshold | tr ' ' '\t' >> threshold.tsv
/usr/bin/python3 report.py
