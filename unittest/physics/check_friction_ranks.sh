#!/usr/bin/env bash
# The frictional protocol on 8 MPI ranks, oversubscribed, against 1 rank
# (CTest physics.friction_8ranks): examples/cycle/in.cycle at gamma_S 0.5 on
# the 40 fibers and relaxation budget of check_cycle_physics.sh, once serially
# and once under mpirun -np 8 (a 2 x 2 x 2 grid: every subdomain is about half
# a fiber long, so each fiber and many held springs span several ranks).
#   check_friction_ranks.sh LMP REPO WORK MPIEXEC
# Checks:
#   before jamming (the compression states from the first on while P <
#       PSTART = 1e-3, the criterion of check_cycle_physics.sh): as many
#       states on 8 ranks as on 1 (at least NBEFORE = 2), each converged
#       (column converged = 1) on both, with the same rho (to RHOTOL = 1e-9
#       relative: relaxation changes rho only through bond strains, measured
#       3e-13 apart) and the same z; the relaxation of the placement (no line
#       in cycle.dat, counted by the RESULT line) converged on both. The
#       first state past jamming is then the same volume step on both: rho
#       the same to JTOL = 3e-3 relative, a tenth of the 3% step (its bond
#       strains are another path's on 8 ranks)
#   on both, the converged column of every state is the criterion of its own
#       columns (flag_is_criterion: the largest force and the mean contact
#       force reduced over 8 ranks as over 1)
# What it does not check, and why (measured 24 Dec 2026, LAMMPS 4 Feb 2025):
#   not "every state converged" over a whole cycle. With friction the states
#   near jamming stay out of balance on 1 rank as well: the full cycle of
#   check_cycle_physics.sh flags 12 of 45 states (10 in a run without save;
#   P 0.1 to 10 on compression and 0.2 to 9 on release); the state just
#   past jamming and the release state after it were flagged on 1 rank with
#   twice the rounds too (nround 12), and past jamming the stick-slip paths
#   of 1 and 8 ranks part (sums in another order), so those states are
#   counted and printed, not compared. The run is restricted to what holds:
#     ncycle 1, Pmax = PSTART: one compression that turns at the first state
#       past jamming, and its release;
#     box 0.769 (L+D) instead of 0.869 (the paper's starting fraction 0.118):
#       the compression starts at rho 0.175, three volume steps below
#       jamming, instead of 15;
#     min cg (every round cg) instead of auto (cg and fire rounds): in the
#       measured runs the fire rounds below jamming ran their 5000
#       iterations without balancing the state and the cg round after them
#       did (8,000-13,000 iterations a state with auto, 2,500-8,000 with cg).
#   An iteration on 8 ranks of 2 cores costs 50 to 150 times one on 1 rank
#   (latency: every exchange waits for a descheduled rank): this run, 26,000
#   to 32,000 iterations, took 14 s on 1 rank and 12 min on 8 with the 2
#   cores shared with other jobs (load 8 to 12); hence TIMEOUT 900.
set -u
LMP=$1; REPO=$2; WORK=$3; MPIEXEC=$4
. "$(dirname "${BASH_SOURCE[0]}")/cycle_common.sh"
box=0.769; NBEFORE=2; RHOTOL=1e-9; JTOL=3e-3
rm -rf "$WORK"; mkdir -p "$WORK"
for np in 1 8; do
  t0=$(date +%s)
  # (no refinement of rho_C: its 5 states next to jamming would double a
  # run that ends at the first jammed state, and the ranks are the test)
  CYCLE_NP=$np run_cycle 0.5 np$np 0 $MAXITER $PSTART -var min cg -var refine 0 ||
    report "in.cycle gamma_S 0.5 on $np ranks" "$WORK/np$np" $?
  echo "np $np: in.cycle took $(( $(date +%s) - t0 )) s"
done
[ $fail = 0 ] || exit 1

# the states before jamming as "rho z converged" lines
before() {
  fiber_awk "$1/cycle.dat" "phase P rho z converged" -v p=$PSTART '!/^#/ && $c_phase == 1 {
    if ($c_P >= p) exit; print $c_rho, $c_z, $c_converged}'
}
for np in 1 8; do
  d="$WORK/np$np"
  read u n < <(unconv "$d")
  flagged=$(fiber_awk "$d/cycle.dat" converged '!/^#/ && $c_converged != 1 {k++} END {print k+0}')
  echo "np $np: $n states, $u flagged ($flagged in cycle.dat); before jamming: $(before "$d" | wc -l)"
  fiber_awk "$d/cycle.dat" "phase rho z P converged fratio slips" '!/^#/ {
    printf "  phase %2d rho %.12f z %-5s P %-12.4g converged %s fmax/<F_n> %-9s slips %s\n",
           $c_phase, $c_rho, $c_z, $c_P, $c_converged, $c_fratio, $c_slips}'
  [ -n "$u" ] && [ "$u" = "$flagged" ] || bad "np $np: the relaxation of the placement is not in equilibrium"
  flag_is_criterion "np $np" "$d/cycle.dat"
  fiber_awk "$d/cycle.dat" "phase P" -v p=$PSTART '!/^#/ && $c_phase == 1 && $c_P >= p {j = 1} END {exit !j}' ||
    bad "np $np: no compression state with P >= $PSTART (no jamming)"
done
b1=$(before "$WORK/np1"); b8=$(before "$WORK/np8")
n1=$(echo "$b1" | grep -c .); n8=$(echo "$b8" | grep -c .)
[ "$n1" -ge $NBEFORE ] || bad "1 rank: $n1 states before jamming (at least $NBEFORE)"
[ "$n1" = "$n8" ] || bad "$n1 states before jamming on 1 rank, $n8 on 8"
paste -d ' ' <(echo "$b1") <(echo "$b8") | awk -v t=$RHOTOL '{k++
  if ($3 != 1 || $6 != 1) {b = 1; print "FAIL: state " k " before jamming not converged (1 rank: " $3 ", 8 ranks: " $6 ")"}
  d = $4 / $1 - 1
  if (d > t || -d > t) {b = 1; print "FAIL: state " k ": rho " $1 " on 1 rank, " $4 " on 8"}
  if ($2 != $5) {b = 1; print "FAIL: state " k ": z " $2 " on 1 rank, " $5 " on 8"}}
  END {exit b}' || fail=1
# the first state past jamming: the same volume step
j1=$(fiber_awk "$WORK/np1/cycle.dat" "phase P rho" -v p=$PSTART '!/^#/ && $c_phase == 1 && $c_P >= p {print $c_rho; exit}')
j8=$(fiber_awk "$WORK/np8/cycle.dat" "phase P rho" -v p=$PSTART '!/^#/ && $c_phase == 1 && $c_P >= p {print $c_rho; exit}')
echo "first state past jamming: rho $j1 on 1 rank, $j8 on 8"
awk -v a="$j1" -v b="$j8" -v t=$JTOL 'BEGIN{d = b / a - 1; exit !(a > 0 && d < t && -d < t)}' ||
  bad "jamming at rho $j1 on 1 rank, $j8 on 8"
[ $fail = 0 ] && echo "the states before jamming agree on 1 and 8 ranks"
exit $fail
