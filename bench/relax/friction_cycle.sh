#!/bin/bash
# The relaxation with friction measured on a whole in.cycle run: 40 fibers,
# gamma_S 0.5, seed 1, two cycles (examples/cycle/in.cycle's defaults
# otherwise), once per minimizer choice. Writes friction_cycle.tsv (wall and
# CPU time, states, unconverged states, minimizations, their loop time, the
# longest one); report.py puts it into doc/relaxation.md.
#
#   bench/relax/friction_cycle.sh    (env: LMP, MINS="auto fire", NF=40, GAMMA=0.5,
#                                     APPEND=1 to add to friction_cycle.tsv)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$root/tools/common.sh"
LMP=${LMP:-$root/build/lmp}
MINS=${MINS:-"auto fire"}
NF=${NF:-40}
GAMMA=${GAMMA:-0.5}
export OMP_NUM_THREADS=1
box=$(fiberfric_paper_box "$NF")
version=$("$LMP" -h | sed -n 's/.*Simulator - \([0-9]* [A-Za-z]* [0-9]*\).*/\1/p' | head -1)
out=$here/friction_cycle.tsv
[ -n "${APPEND:-}" ] || printf "lammps\tNf\tgamma\tmin\twall_s\tcpu_s\tstates\tunconverged\tminimizations\tloop_s\tlongest_s\tload_start\n" > "$out"
work=$(mktemp -d /tmp/fiberfric_friction.XXXXXX)
trap 'rm -rf "$work"' EXIT
for m in $MINS; do
  mkdir -p "$work/$m" && cd "$work/$m"
  load=$(cut -d' ' -f1 /proc/loadavg)
  # wall and CPU (user+sys) of the lmp process, from python's resource module
  read -r wall cpu < <(/usr/bin/python3 - "$LMP" "$root" "$m" "$NF" "$box" "$GAMMA" <<'PY'
import resource, subprocess, sys, time
lmp, root, m, nf, box, g = sys.argv[1:]
t0 = time.time()
subprocess.run([lmp, '-in', root + '/examples/cycle/in.cycle', '-screen', 'none', '-var', 'gamma', g,
                '-var', 'seed', '1', '-var', 'Nf', nf, '-var', 'box', box, '-var', 'min', m,
                '-var', 'analyze', 'no', '-var', 'images', 'no', '-var', 'tools', root + '/tools',
                '-var', 'potentials', root + '/potentials'], check=True)
r = resource.getrusage(resource.RUSAGE_CHILDREN)
print('%.1f %.1f' % (time.time() - t0, r.ru_utime + r.ru_stime))
PY
)
  read -r states unconv < <(sed -n 's/^RESULT states \([0-9]*\) unconverged \([0-9]*\).*/\1 \2/p' log.lammps)
  read -r nmin loop longest < <(awk '/^Loop time of/ && $0 ~ /steps/ {n++; s+=$4; if($4>l)l=$4}
    END{printf "%d %.1f %.1f\n", n, s, l}' log.lammps)
  printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n" "$version" "$NF" "$GAMMA" "$m" "$wall" "$cpu" \
    "$states" "$unconv" "$nmin" "$loop" "$longest" "$load" >> "$out"
  echo "min $m: $wall s wall, $cpu s CPU, $states states, $unconv unconverged" >&2
done
