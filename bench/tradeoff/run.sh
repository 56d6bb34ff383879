#!/bin/bash
# Speed against accuracy: one compression-release cycle of a small frictional
# assembly (examples/cycle/in.cycle) for a few settings of one knob at a time,
# wall time and force evaluations against the error in rho_C.
# Writes bench/tradeoff/results.tsv (one line per setting).
#
#   bench/tradeoff/run.sh          (env: LMP=build/lmp NF=40 GAMMA=0.5 PC=1 CASES="...")
#
# rho_C = volume fraction at which the compression first reaches P = PC
# (K_B l0/L^4), interpolated linearly in log P between the two bracketing
# equilibrium states. Error = |rho_C - rho_C(ref)| / rho_C(ref), ref = the
# finest setting of the same knob, all other knobs at the baseline
# (N 4, dV/V 0.03, ftol 1e-4, skin 1.0). N = 2 needs a box side > 2.4 l0 = 1.14 (L+D),
# far more dilute than BOX = 0.8: not run.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
NF=${NF:-40}; GAMMA=${GAMMA:-0.5}; PC=${PC:-5}
BOX=${BOX:-0.8}; PMAX=${PMAX:-10}; PMIN=${PMIN:-1}; MAXITER=${MAXITER:-5000}
CASES=${CASES:-"N:4 N:8 ftol:1e-3 ftol:1e-5 dvv:0.01 skin:0.3 N:16"}
work=$(mktemp -d /tmp/fiberfric_tradeoff.XXXXXX)
[ -n "${KEEP:-}" ] || trap 'rm -rf "$work"' EXIT
# private copy of lmp + liblammps (taken under the build lock) so that the
# long runs never hold the lock nor see a half-linked library
mkdir -p "$work/bin"
flock /tmp/fiberfric-build.lock cp "${LMP:-$root/build/lmp}" "$root/build/liblammps.so.0" "$work/bin/"
export LD_LIBRARY_PATH="$work/bin${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
# in.cycle with the neighbor skin as a variable (only change)
# (the committed version of the example, so that edits in progress do not enter)
git -C "$root" show HEAD:examples/cycle/in.cycle |
  sed -E 's/^neighbor +[0-9.]+ bin/neighbor        ${skin} bin/' > "$work/in.cycle"
grep -q 'neighbor        ${skin} bin' "$work/in.cycle" || { echo "in.cycle: no neighbor line" >&2; exit 1; }
out=$here/results.tsv
echo -e "knob\tvalue\tN\tdvv\tftol\tskin\twall_s\tcpu_s\tforce_evals\tstates\trho_C\tPmax_reached" > "$out"
cd "$work"
for c in $CASES; do
  k=${c%%:*}; v=${c#*:}
  N=4; dvv=0.03; ftol=1e-4; skin=1.0
  case $k in N) N=$v;; dvv) dvv=$v;; ftol) ftol=$v;; skin) skin=$v;; esac
  t0=$(date +%s.%N)
  TIMEFORMAT='%U %S'
  { time "$work/bin/lmp" -in in.cycle -log log.$k.$v -screen none -var gamma $GAMMA -var N $N \
    -var Nf $NF -var box $BOX -var dvv $dvv -var ftol $ftol -var skin $skin -var ncycle 1 \
    -var Pmax $PMAX -var Pmin $PMIN -var maxiter $MAXITER -var out $k.$v.dat \
    -var tools "$root/tools" -var potentials "$root/potentials" ; } 2> time.$k.$v
  t1=$(date +%s.%N)
  cpu=$(tail -1 time.$k.$v | awk '{print $1+$2}')
  python3 - "$k" "$v" $N $dvv $ftol $skin "$t0" "$t1" "$k.$v.dat" "$PC" "$cpu" >> "$out" <<'PY'
import sys, math
k, v, N, dvv, ftol, skin = sys.argv[1:7]
t0, t1 = float(sys.argv[7]), float(sys.argv[8]); PC = float(sys.argv[10])
rows = [list(map(float, l.split())) for l in open(sys.argv[9]) if not l.startswith('#')]
comp = [r for r in rows if r[1] == 1]
rhoc = float('nan')
for a, b in zip(comp, comp[1:]):
    if a[4] < PC <= b[4]:
        la, lb = math.log(max(a[4], 1e-300)), math.log(b[4])
        rhoc = a[2] + (b[2] - a[2]) * (math.log(PC) - la) / (lb - la)
        break
print("\t".join([k, v, N, dvv, ftol, skin, "%.1f" % (t1 - t0), sys.argv[11], "%d" % rows[-1][-1],
                 "%d" % len(rows), "%.6f" % rhoc, "%.3g" % max(r[4] for r in rows)]))
PY
  tail -1 "$out"
done
cp "$work"/*.dat "$here/" 2>/dev/null || true
