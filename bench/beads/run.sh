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
cat "$here/results.md"
