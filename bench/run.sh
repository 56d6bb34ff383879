#!/bin/bash
# Every benchmark of doc/performance.md, one after the other, then the report
# (and bench/relax, which writes doc/relaxation.md itself):
#   bench/run.sh                 (30 min on 2 idle cores; env: LMP=build/lmp,
#                                 SKIP="beads scaling": reuse those results as they are)
# Each part writes its results next to its script (bench/<part>/*.tsv);
# bench/report.py turns them into doc/performance.md and doc/figures/*.png.
# Run it on an otherwise idle machine: the wall times are part of the results.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
. "$root/tools/common.sh"
py=$(fiberfric_find_python)
[ -x "${LMP:-$root/build/lmp}" ] || bash "$root/tools/fiberfric-build.sh"
start=$(date -u '+%Y-%m-%d %H:%M UTC')
load0=$(cut -d' ' -f1 /proc/loadavg)
# wall time of each part, one line per part (a skipped part keeps its line)
record_time() {
  local f=$here/times.tsv
  touch "$f"
  { grep -v "^$1	" "$f" || true; echo -e "$1\t$2"; } > "$f.tmp"
  mv "$f.tmp" "$f"
}
for part in bending tradeoff friction beads scaling relax; do
  case " ${SKIP:-} " in *" $part "*) echo "== $part: skipped"; continue;; esac
  echo "== $part ($(date -u +%H:%M:%S))"
  t0=$(date +%s)
  bash "$here/$part/run.sh"
  record_time "$part" $(($(date +%s) - t0))
done
"$py" "$here/report.py" --start "$start" --load-start "$load0" --out "$root/doc/performance.md" \
  --figures "$root/doc/figures"
echo "wrote doc/performance.md"
