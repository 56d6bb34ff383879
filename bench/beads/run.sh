#!/bin/bash
# Contact roughness of the fiber model against bead chains (GRANULAR
# gran/hertz/history, frictionless) at two bead spacings: a straight
# frictionless fiber (or bead row) slides along another at a fixed axis
# distance 0.95 D; tangential force felt, normalized by the mean normal force.
#   bench/beads/run.sh      (env: LMP=build/lmp)   -> bench/beads/results.md
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
work=$(mktemp -d /tmp/fiberfric_beads.XXXXXX)
[ -n "${KEEP:-}" ] || trap 'rm -rf "$work"' EXIT
mkdir -p "$work/bin"
flock /tmp/fiberfric-build.lock cp "${LMP:-$root/build/lmp}" "$root/build/liblammps.so.0" "$work/bin/"
export LD_LIBRARY_PATH="$work/bin${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
cd "$work"
"$work/bin/lmp" -in "$here/in.slide.fiber" -log none -screen none -var out fiber.dat
for s in 0.5 1.0; do
  "$work/bin/lmp" -in "$here/in.slide.beads" -log none -screen none -var s $s -var out beads.$s.dat
done
python3 - fiber.dat beads.0.5.dat beads.1.0.dat > "$here/results.md" <<'PY'
import sys
print("| model | max abs(F_t) / mean F_n | (max F_n - min F_n) / mean F_n | min F_n / mean F_n |")
print("|---|---|---|---|")
names = {"fiber.dat": "fiber/hertz (segments)", "beads.0.5.dat": "bead chain, spacing D/2",
         "beads.1.0.dat": "bead chain, spacing D"}
for f in sys.argv[1:]:
    r = [list(map(float, l.split())) for l in open(f) if not l.startswith("#")]
    fx = [a[1] for a in r]; fz = [a[2] for a in r]; m = sum(fz) / len(fz)
    print("| %s | %.3g | %.3g | %.3g |" % (names[f], max(abs(v) for v in fx) / m,
                                          (max(fz) - min(fz)) / m, min(fz) / m))
print("\n%d positions, B slid by 0.02 D from x = 2 to 6 D." % len(r))
PY

# cost per force evaluation, frozen (bench/friction/in.bench protocol): the
# same 250 random fibers (volume fraction 0.27, not relaxed) as segments
# (fiber/hertz/history gamma_S 0.5, fiber/hertz) and as bead chains
python3 "$root/tools/make_assembly.py" --fibers 250 --segments 4 --aspect 20 --box-factor 1.2 \
  --seed 1 -o fib.data
cp "$root"/bench/friction/in.bench "$root"/bench/friction/in.pair.* .
for st in history hertz; do
  "$work/bin/lmp" -in in.bench -log log.fib.$st -screen none -var DATA fib.data -var L0 4.75 \
    -var STYLE $st -var NSTEP 100
done
for s in 0.5 1.0; do
  python3 "$here/beads_from_fibers.py" fib.data $s 1.0 beads.$s.data
  "$work/bin/lmp" -in "$here/in.bench.beads" -log log.beads.$s -screen none -var DATA beads.$s.data \
    -var S $s -var NSTEP 100
done
{
  echo
  echo "Cost per force evaluation (frozen, 100 steps, 250 fibers, load average $(cut -d' ' -f1 /proc/loadavg)):"
  echo
  echo "| model | atoms | neighbor pairs | Pair (ms) | total loop (ms) | memory (MB) |"
  echo "|---|---|---|---|---|---|"
  for f in log.fib.history log.fib.hertz log.beads.0.5 log.beads.1.0; do
    awk -v name=$f '/^Loop time of/ {loop=$4; n=$9; at=$12} /^Pair +\|/ {pair=$5}
      /^Total # of neighbors/ {nn=$NF} /Per MPI rank memory/ {mem=$(NF-1)}
      END {printf "| %s | %d | %d | %.3g | %.3g | %s |\n", name, at, nn, 1e3*pair/n, 1e3*loop/n, mem}' $f
  done
} >> "$here/results.md"
cat "$here/results.md"
