#!/bin/bash
# Cost of static friction: time per force evaluation of pair fiber/hertz vs
# fiber/hertz/history (gamma_S = 0.5) on the same dense assembly, and the
# memory the contact history takes. Writes bench/friction/RESULTS.md.
#
#   bench/friction/run.sh            (env: LMP, NP=1, NSTEP=2000, NF=250)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
LMP=${LMP:-$root/build/lmp}
NP=${NP:-1}
NSTEP=${NSTEP:-2000}
NF=${NF:-250}
NSEG=4
L0=4.75       # aspect ratio (L+D)/D = 20 with D = 1
SIDE=24.0     # volume fraction NF*L*pi D^2/4 / SIDE^3 = 0.27 for NF = 250
PY=/usr/bin/python3
work=$(mktemp -d /tmp/fiberfric_bench.XXXXXX)
[ -n "${KEEP:-}" ] || trap 'rm -rf "$work"' EXIT
cp "$here"/in.* "$work"/
cd "$work"

# under the build lock: a concurrent build may be relinking liblammps
lmp_locked() {
  if [ "$NP" -gt 1 ]; then
    flock /tmp/fiberfric-build.lock mpirun --allow-run-as-root --oversubscribe -np "$NP" "$LMP" "$@"
  else
    flock /tmp/fiberfric-build.lock "$LMP" "$@"
  fi
}

# the package's generator; side = box-factor (L + D), L = NSEG L0, D = 1
$PY "$root/tools/make_assembly.py" --fibers "$NF" --segments "$NSEG" \
  --aspect "$(awk -v n=$NSEG -v l=$L0 'BEGIN{print n*l+1}')" \
  --box-factor "$(awk -v n=$NSEG -v l=$L0 -v s=$SIDE 'BEGIN{print s/(n*l+1)}')" --seed 1 -o data.raw
lmp_locked -in in.relax -log log.relax -screen none -var DATA data.raw -var L0 $L0 \
  -var NRELAX 2000 -var OUT data.relaxed
for style in hertz history; do
  lmp_locked -in in.bench -log log.$style -screen none -var DATA data.relaxed -var L0 $L0 \
    -var STYLE $style -var NSTEP "$NSTEP"
done

# Pair time (avg over ranks) of the frozen run, contacts, neighbor pairs, memory
pair_time() { awk '/^Pair +\|/ {t=$3} END {print t}' "$1"; }
mem() { awk '/Per MPI rank memory allocation/ {m=$(NF-1)} END {print m}' "$1"; }
nneigh() { awk '/^Total # of neighbors/ {n=$NF} END {print n}' "$1"; }
ncontact() { awk '/^ *Step/ {getline; c=$3} END {print c}' "$1"; }
th=$(pair_time log.hertz); tf=$(pair_time log.history)
mh=$(mem log.hertz); mf=$(mem log.history)
nn=$(nneigh log.history); nc=$(ncontact log.history)
natoms=$(awk '/ atoms$/ {print $1; exit}' data.relaxed)
lmpver=$(head -1 log.hertz)
read -r per_h per_f ratio mdiff bytes_contact < <($PY - "$th" "$tf" "$NSTEP" "$nc" "$mh" "$mf" <<'PY'
import sys
th, tf, n, nc, mh, mf = map(float, sys.argv[1:])
per_h, per_f = 1e6 * th / n, 1e6 * tf / n
print("%.1f %.1f %.2f %.3f %.0f" % (per_h, per_f, per_f / per_h, mf - mh,
      1e6 * (mf - mh) / max(nc, 1)))
PY
)

cat > "$here/RESULTS.md" <<MD
# Friction benchmark (bench/friction/run.sh)

Command: \`bench/friction/run.sh\` (NP=$NP rank(s), NSTEP=$NSTEP, NF=$NF), $(date -u +%Y-%m-%d), $(nproc) cores, $lmpver.

Assembly: $NF random straight fibers of $NSEG segments (l0 = $L0, D = 1, aspect 20),
periodic cube of side $SIDE (volume fraction $(awk -v n=$NF -v s=$SIDE -v l=$L0 'BEGIN {printf "%.2f", n*4*l*3.14159265/4/(s*s*s)}')), $natoms atoms, relaxed without friction
(fire, 2000 iterations), then frozen (\`fix setforce 0 0 0\`, zero velocity): each of the
$NSTEP steps evaluates the same configuration, with no neighbor rebuild after setup.
Both styles use D = 1, k_n = 1000; the history style gamma_S = 0.5, default k_t.

| | fiber/hertz | fiber/hertz/history |
|---|---|---|
| Pair time per force evaluation (us) | $per_h | $per_f |
| ratio | 1 | $ratio |
| contacts (c_P[1]) | $(ncontact log.hertz) | $nc |
| LAMMPS memory per rank (MB) | $mh | $mf |

Timings from the "Pair" line of LAMMPS's timing breakdown divided by $NSTEP.

Memory of the contact history: LAMMPS's memory line differs by $mdiff MB between
the two styles, for $nc contacts: $bytes_contact bytes per contact (the line has
a resolution of a few kB). The history is kept per spring by the internal fix
FIBER_SPRINGS: a record of 10 values (80 bytes: the anchor segments' node IDs,
s0, t0 and the last holder's node IDs) in the table of the rank that uses it,
indexed by its 4 anchor nodes, and with its home atom at neighbor list builds;
nothing is kept per neighbor pair ($nn pairs in the list).

A force evaluation visits only the candidate segment pairs chosen at the
last neighbor list build (D + skin), with or without friction.
MD
cat "$here/RESULTS.md"
