#!/bin/bash
# Cost of min_style fiber/newton against system size (issue 24): in.scale on
# bench/relax's jammed state c35 (250 fibers) replicated to 250, 1000, 4000
# (and, with SIZES, more) fibers, on 1 and 2 MPI ranks. Writes results.tsv
# (one line per run) and RESULTS.md (bench/report.py puts it into
# doc/performance.md); with GAMMA (gamma_S > 0) results.gamma$GAMMA.tsv and
# RESULTS.gamma$GAMMA.md.
#   bench/newton/run.sh      (env: LMP=build/lmp SIZES="1:1:1 2:2:1 4:2:2" RANKS="1 2" GAMMA=0 NROUND=6)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
LMP=${LMP:-$root/build/lmp}
SIZES=${SIZES:-"1:1:1 2:2:1 4:2:2"}
RANKS=${RANKS:-"1 2"}
GAMMA=${GAMMA:-0}
NROUND=${NROUND:-6}
suffix=""
[ "$GAMMA" = 0 ] || suffix=".gamma$GAMMA"
export OMP_NUM_THREADS=1
cd "$here"
mpi=(mpirun --oversubscribe)
[ "$(id -u)" -ne 0 ] || mpi+=(--allow-run-as-root)
out=results$suffix.tsv
printf "fibers\tatoms\tranks\titerations\tproducts\tevaluations\tloop_s\tforce_s\tneigh_s\tequivalents\tratio\tP\tmax_rss_MB\tload_start\n" > $out
for size in $SIZES; do
  rep=${size//:/ }
  nf=$(echo $rep | awk '{print 250*$1*$2*$3}')
  for np in $RANKS; do
    log=log.scale$suffix.$nf.$np
    load=$(cut -d' ' -f1 /proc/loadavg)
    /usr/bin/time -f "%M" -o rss.tmp "${mpi[@]}" -np $np "$LMP" -in in.scale -var rep "$rep" \
      -var gamma "$GAMMA" -var nround "$NROUND" -log $log -screen none > /dev/null
    rss=$(tail -1 rss.tmp); rm -f rss.tmp
    /usr/bin/python3 report.py --row "$log" "$nf" "$np" "$rss" "$load" >> $out
    tail -1 $out >&2
  done
done
/usr/bin/python3 report.py --md $out > RESULTS$suffix.md
