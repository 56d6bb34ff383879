#!/usr/bin/env bash
# Physics sanity of the paper's protocol on a small system (CTest "physics"):
# one compression-release cycle of examples/cycle/in.cycle for gamma_S = 0 and
# 0.5 (one after the other), then examples/moduli/in.moduli on the friction run's
# last compression state below Pmax. No python needed (awk).
#   check_cycle_physics.sh LMP REPO WORKDIR
# Checks and tolerances (pressures in K_B l0/L^4, Pmax = 140):
#   equilibrium (tools/relax.lmp): frictionless, every state is one (column
#       converged = 1) except at most NEARJAM = 2 states near jamming (P <
#       PJAM with force-bearing contacts per fiber z >= ZJAM = 4, half the
#       paper's N_C: a state unbalanced while unjamming may have P ~ 0 or
#       below, -0.002 at z 7.95 on 29 Sep 2021; or a state of the refinement
#       of rho_C, phase 2, within one volume step of jamming by construction:
#       P 1.7e-6 at z 0 on 24 Dec 2026), whose relaxation paths are
#       longer than in.cycle's budget (doc/relaxation.md; measured with
#       fiber/newton in every round on 23 Dec 2026, 500 iterations a round:
#       1 of 49 states on 4 Feb 2025, 2 of 53 on 29 Sep 2021; 1000: 0 of 50
#       on 4 Feb 2025); in every run the column converged
#       is the criterion applied to the state's own columns (contacts > 0:
#       fmax/<F_n> <= FBAL = 1e-6; none: |P| < 1e-6). With friction states
#       may be flagged (the default fiber/newton and cg rounds, g05: 0 of
#       49 on 24 Dec 2026 with shortened steps raising the shift, 3 of 49
#       before), and so may they with -var min cg_fire (g05c: cg and fire
#       rounds, the rule before; 15 of 49 the same day:
#       doc/relaxation.md), which the check runs end to end
#   the criterion means equilibrium: in.moduli on two saved states of the
#       g0 and g05 runs (near jamming, the first accepted with P > PJAM,
#       and the deepest accepted; with friction
#       only the relaxed state's P is compared, as the strain increments
#       cross slips on other paths),
#       once at fbal 1e-6 and once at 1e-8, each state then relaxed about
#       100 times closer to balance: P moves by less than 1e-4 relative,
#       B and G (G where its linear response is positive: a state that
#       gives way to shear rearranges under the increments) by less than
#       1e-3 (from the 4 strain increments of 0.0025:
#       1e-3 of a modulus is 1e-4 of its stress difference); without
#       friction also the linear-response B and G (compute fiber/moduli),
#       with 0 < B < B_affine and G < G_affine
#   refinement of rho_C: 5 bisection states bracket it to dV/V <= 0.0011
#   start below jamming: P(first state) < PSTART = 1e-3 (the criterion
#       below jamming) and, frictionless, no force-bearing contact (column
#       contacts = 0: no contact carries more than ftol); with friction a
#       few contacts may stay stuck under load, so z < ZSTART_FRICTION =
#       0.5 (measured 0.05: one contact; jammed states have z near 8)
#   jamming transition: P goes from < 1e-3 to > Pmax within the compression
#   P grows with rho above jamming: for compression states with P > PJAM
#       (5), P_{k+3} > P_k (three volume steps of 3%: P ~ (rho - rho_C)^2.5
#       grows by half or more). A single step may lower P: in force balance
#       a 40-fiber packing rearranges plastically (measured: P 24.3 -> 19.2
#       at rho 0.303, both states at fmax/<F_n> < 1e-6)
#   hysteresis: the dissipated fraction of the compression work, (area of the
#       P-rho loop) / (integral of P drho over the compression), is larger for
#       gamma_S 0.5 than for gamma_S 0. (The raw loop area is printed but not
#       compared: friction jams earlier, so its loop spans a smaller rho range
#       and its raw area can be the smaller one; frictionless loops are not
#       closed either, since release keeps the fibers fixed.)
#   unconverged flag: with maxiter 2 (Pmax 1) states are flagged
#       (RESULT line, WARNING lines, converged = 0 in cycle.dat)
#   moduli: B > 0, and its 17 relaxed states (the saved one, 4 branches x 4
#       increments) are counted in its "states N unconverged M" line
#   moduli at N = 8: in.moduli relaxes a state saved by in.cycle -var N 8 at
#       the volume fraction it was saved with, within RHOTOL = 1e-3 relative
#       (relaxation changes it only through bond strains, below 1e-4 here;
#       bonds of the material set's N = 4 would stretch the fibers to twice
#       their length and double it)
set -u
LMP=$1; REPO=$2; WORK=$3
# NF, MAXITER, PMAX, PSTART, FBAL, box, bad, report, run_cycle, unconv, flag_is_criterion
. "$(dirname "${BASH_SOURCE[0]}")/cycle_common.sh"
PJAM=5; ZJAM=4; NEARJAM=2; RHOTOL=1e-3; PTOL=1e-4; MTOL=1e-3
ZSTART_FRICTION=0.5
rm -rf "$WORK"; mkdir -p "$WORK"
# one after the other: two MPI singletons started at once are not what a user
# runs, and each run takes a few seconds
run_cycle 0 g0 1 || report "in.cycle gamma_S 0" "$WORK/g0" $?
run_cycle 0.5 g05 1 || report "in.cycle gamma_S 0.5" "$WORK/g05" $?
run_cycle 0.5 g05c 0 $MAXITER $PMAX -var min cg_fire ||
  report "in.cycle gamma_S 0.5 cg_fire" "$WORK/g05c" $?
# too few iterations: the states are flagged, not silently kept
run_cycle 0 short 0 2 1 || report "in.cycle maxiter 2" "$WORK/short" $?
# N = 8 with K_B = N/4 (the material of N = 4), states saved for in.moduli
run_cycle 0 n8 1 20 1 -var N 8 -var fiber_KB 2 || report "in.cycle N 8" "$WORK/n8" $?
[ $fail = 0 ] || exit 1

read u n < <(unconv "$WORK/g0")
echo "g0: $u of $n states not in equilibrium"
[ -n "$u" ] && [ "$u" -le $NEARJAM ] || bad "g0: $u of $n states not in equilibrium (at most $NEARJAM)"
fiber_awk "$WORK/g0/cycle.dat" "converged P z rho phase" -v pj=$PJAM -v zj=$ZJAM '!/^#/ && $c_converged != 1 &&
                 !($c_P < pj && $c_z >= zj) && $c_phase != 2 {b=1; print "  rho " $c_rho " P " $c_P " z " $c_z}
                 END{exit b}' || bad "g0: a state not in equilibrium away from jamming"
# the refinement of rho_C (in.cycle -var refine 0.001): after the first
# compression state above pth, NFINE = 5 bisection states (phase 2) of the
# 3% step from the state before it; the densest of these states at or
# below pth and the least dense one above it end at most dV/V = 0.001
# apart (0.00095 as volumes; rho also moves with the bond strains, below
# 1e-4 relative, hence 0.0011)
read nfine bracket < <(fiber_awk "$WORK/g0/cycle.dat" "phase rho P" -v pth=1e-3 '!/^#/ && !done {
    if (!cross && $c_phase == 1 && $c_P > pth) {cross = 1; r[++n] = prho; p[n] = pP; r[++n] = $c_rho; p[n] = $c_P}
    else if (cross && $c_phase == 2) {r[++n] = $c_rho; p[n] = $c_P; nf++}
    else if (cross) done = 1
    prho = $c_rho; pP = $c_P}
  END {lo = 0; for (i = 1; i <= n; i++) if (p[i] <= pth && r[i] > lo) lo = r[i]
       hi = 1; for (i = 1; i <= n; i++) if (p[i] > pth && r[i] > lo && r[i] < hi) hi = r[i]
       printf "%d %.6g\n", nf, 1 - lo / hi}')
echo "g0 refinement of rho_C: $nfine states, bracket dV/V $bracket"
[ "$nfine" = 5 ] || bad "g0: $nfine refinement states (phase 2), not 5"
awk -v b="$bracket" 'BEGIN {exit !(b > 0 && b <= 0.0011)}' || bad "g0: refined bracket of rho_C dV/V $bracket, not in (0, 0.0011]"
read u n < <(unconv "$WORK/g05")
echo "g05: $u of $n states flagged (friction, fiber/newton and cg rounds)"
read u n < <(unconv "$WORK/g05c")
echo "g05c: $u of $n states flagged (friction, cg and fire rounds)"
# the flag is the criterion of the state's own columns
for g in g0 g05 g05c; do flag_is_criterion $g "$WORK/$g/cycle.dat"; done
read P0 c0 < <(fiber_awk "$WORK/g0/cycle.dat" "phase P contacts" '!/^#/ && $c_phase==1 {print $c_P, $c_contacts; exit}')
echo "g0 first state: P $P0, force-bearing contacts $c0"
[ "$c0" = 0 ] || bad "g0: $c0 force-bearing contacts at start"
read u n < <(unconv "$WORK/short")
echo "maxiter 2: $u of $n states flagged unconverged"
[ "${u:-0}" -gt 0 ] || bad "maxiter 2: no state flagged unconverged"
grep -q "^WARNING: state .* not in equilibrium" "$WORK/short/log.lammps" || bad "maxiter 2: no warning in the log"
fiber_awk "$WORK/short/cycle.dat" converged '!/^#/ && $c_converged == 0 {b=1} END{exit !b}' || bad "maxiter 2: no state with converged = 0"

# the criterion means equilibrium: moduli of two accepted states, at fbal
# 1e-6 and 1e-8 (k: the restart's compression state number)
near() {  # a b tol: |b - a| < tol |a|
  awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN{d = (b - a) / a; exit !(d < t && -d < t)}'
}
moduli() {  # restart dir fbal [method] -> "P B G unconverged"
  mkdir -p "$WORK/$2" && cd "$WORK/$2" &&
  "$LMP" -in "$REPO/examples/moduli/in.moduli" -nocite -screen none -log log.lammps \
    -var file "$1" -var fbal "$3" -var min "${4:-auto}" -var tools "$REPO/tools" \
    -var potentials "$REPO/potentials" > output 2>&1 || { report "in.moduli $2" "$WORK/$2" $?; return 1; }
  fiber_moduli moduli.dat P B G unconverged
}
for g in g0 g05; do
  # the first accepted compression state past PJAM, and the deepest accepted
  kjam=$(fiber_awk "$WORK/$g/cycle.dat" "phase P converged" -v pj=$PJAM '!/^#/ && $c_phase==1 {k++
           if ($c_P > pj && $c_converged == 1) {print k; exit}}')
  kdeep=$(fiber_awk "$WORK/$g/cycle.dat" "phase converged" '!/^#/ && $c_phase==1 {k++; if ($c_converged == 1) d = k}
            END{print d}')
  for k in $kjam $kdeep; do
    read Pa Ba Ga ua < <(moduli "$WORK/$g/restart.1.$k" $g.m$k.a 1e-6)
    read Pb Bb Gb ub < <(moduli "$WORK/$g/restart.1.$k" $g.m$k.b 1e-8)
    echo "$g state $k: fbal 1e-6: P $Pa B $Ba G $Ga ($ua unconverged); fbal 1e-8: P $Pb B $Bb G $Gb ($ub)"
    # with friction the strain increments cross slips, and where one run
    # slips and the other not they follow other stick-slip paths to other
    # equilibria (23 Dec 2026: B and G of both states moved by 2-20%, from
    # the first increments on, doc/relaxation.md): there the relaxed state
    # itself must not move
    if [ $g = g05 ]; then
      P0a=$(fiber_awk "$WORK/$g.m$k.a/moduli.dat" "branch P" '!/^#/ && $c_branch == 0 {print $c_P}')
      P0b=$(fiber_awk "$WORK/$g.m$k.b/moduli.dat" "branch P" '!/^#/ && $c_branch == 0 {print $c_P}')
      near "$P0a" "$P0b" $PTOL ||
        bad "$g state $k: the relaxed state's P moved from $P0a to $P0b relaxing 100 times closer to balance (> $PTOL)"
      continue
    fi
    [ "${ua:-1}" = 0 ] && [ "${ub:-1}" = 0 ] || bad "$g state $k: moduli states not in equilibrium"
    near "$Pa" "$Pb" $PTOL ||
      bad "$g state $k: P moved from $Pa to $Pb relaxing 100 times closer to balance (> $PTOL)"
    # the linear response (compute fiber/moduli) of the same states: it does
    # not move either, and the relaxation lowers the affine moduli
    read BLa GLa BAa GAa < <(fiber_moduli "$WORK/$g.m$k.a/moduli.dat" B_linear G_linear B_affine G_affine)
    read BLb GLb BAb GAb < <(fiber_moduli "$WORK/$g.m$k.b/moduli.dat" B_linear G_linear B_affine G_affine)
    echo "$g state $k: linear response B $BLa G $GLa (fbal 1e-6), B $BLb G $GLb (1e-8); affine B $BAb G $GAb"
    # a state whose linear G is not positive gives way to shear: its finite
    # shear increments rearrange, so their G follows the relaxation path and
    # only B is compared (24 Dec 2026: G_linear -8.9, finite G -4.22 against
    # -4.06, B equal to 6 digits)
    incrs=("B $Ba $Bb")
    if awk -v gl="$GLb" 'BEGIN{exit !(gl > 0)}'; then incrs+=("G $Ga $Gb")
    else echo "$g state $k: G_linear $GLb <= 0, finite-increment G not compared"; fi
    for m in "${incrs[@]}"; do
      set -- $m
      near "$2" "$3" $MTOL ||
        bad "$g state $k: $1 moved from $2 to $3 relaxing 100 times closer to balance (> $MTOL)"
    done
    for m in "B_linear $BLa $BLb" "G_linear $GLa $GLb"; do
      set -- $m
      near "$2" "$3" $MTOL ||
        bad "$g state $k: $1 moved from $2 to $3 relaxing 100 times closer to balance (> $MTOL)"
    done
    awk -v b="$BLb" -v ba="$BAb" -v gl="$GLb" -v ga="$GAb" 'BEGIN{exit !(b > 0 && ba > b && ga > gl)}' ||
      bad "$g state $k: linear response B $BLb (affine $BAb), G $GLb (affine $GAb): not 0 < B < B_affine, G < G_affine"
  done
done

area() {  # "loop-area compression-work fraction" of the P-rho loop of cycle.dat (its coarse states)
  fiber_awk "$1" "rho P phase" '!/^#/ && $c_phase != 2 {n++; x[n]=$c_rho; y[n]=$c_P; ph[n]=$c_phase} END{a=0; w=0; for(i=1;i<=n;i++){j=i%n+1; a+=x[i]*y[j]-x[j]*y[i]
       if(ph[i]==1 && ph[j]==1) w+=(x[j]-x[i])*(y[i]+y[j])/2}
       if(a<0)a=-a; printf "%.6g %.6g %.6g", a/2, w, a/2/w}'
}
for g in g0 g05; do
  f="$WORK/$g/cycle.dat"
  read P0 z0 < <(fiber_awk "$f" "phase P z" '!/^#/ && $c_phase==1 {print $c_P, $c_z; exit}')
  Pm=$(fiber_awk "$f" "phase P" '!/^#/ && $c_phase==1 {if($c_P>m)m=$c_P} END{print m+0}')
  echo "$g: first state rho $(fiber_awk "$f" rho '!/^#/{print $c_rho; exit}') P $P0 z $z0; largest compression P $Pm"
  awk -v p="$P0" -v t=$PSTART 'BEGIN{exit !(p < t)}' || bad "$g: P at start $P0 >= $PSTART"
  if [ $g = g05 ]; then
    awk -v z="$z0" -v t=$ZSTART_FRICTION 'BEGIN{exit !(z < t)}' || bad "$g: z at start $z0 >= $ZSTART_FRICTION"
  fi
  awk -v p="$Pm" -v t=$PMAX 'BEGIN{exit !(p > t)}' || bad "$g: no jamming transition: P never exceeds $PMAX"
  worst=$(fiber_awk "$f" "phase P" -v pj=$PJAM '!/^#/ && $c_phase==1 && $c_P>pj {n++; p[n]=$c_P}
               END{for (k = 1; k + 3 <= n; k++) if (p[k] / p[k+3] > w) w = p[k] / p[k+3]; printf "%.4f", w+0}')
  echo "$g: largest P_k / P_(k+3) of compression states above P = $PJAM: $worst"
  awk -v w="$worst" 'BEGIN{exit !(w < 1)}' || bad "$g: P does not grow over three compression steps (P_k / P_(k+3) = $worst)"
done
read a0 w0 f0 < <(area "$WORK/g0/cycle.dat"); read a1 w1 f1 < <(area "$WORK/g05/cycle.dat")
echo "P-rho loop area / compression work: gamma_S 0: $a0 / $w0 = $f0; gamma_S 0.5: $a1 / $w1 = $f1"
awk -v a="$f0" -v b="$f1" 'BEGIN{exit !(b > a)}' || bad "hysteresis not larger with friction ($f1 <= $f0)"

# moduli from the last saved compression state of the friction run
last=$(ls -v "$WORK/g05"/restart.1.* 2>/dev/null | tail -1)
if [ -z "$last" ]; then bad "no restart written by in.cycle -var save 1"; exit 1; fi
mkdir -p "$WORK/moduli" && cd "$WORK/moduli" &&
"$LMP" -in "$REPO/examples/moduli/in.moduli" -nocite -screen none -log log.lammps \
  -var file "$last" -var tools "$REPO/tools" -var potentials "$REPO/potentials" > output 2>&1 ||
  { report "in.moduli" "$WORK/moduli" $?; exit 1; }
line=$(grep '^# B ' moduli.dat)
echo "moduli ($(basename "$last")): $line"
B=$(echo "$line" | awk '{print $3}')
awk -v b="$B" 'BEGIN{exit !(b > 0)}' || bad "B = $B not > 0"
# every relaxed moduli state (the saved one and 4 branches x 4 increments)
# is counted, converged or not
echo "$line" | awk '$12 == "states" && $13 == 17 {ok = 1} END {exit !ok}' || bad "in.moduli did not count its 17 relaxed states"

mkdir -p "$WORK/n8moduli" && cd "$WORK/n8moduli" &&
"$LMP" -in "$REPO/examples/moduli/in.moduli" -nocite -screen none -log log.lammps \
  -var file "$WORK/n8/restart.1.1" -var N 8 -var fiber_KB 2 -var eps 0.0025 -var maxiter 20 \
  -var tools "$REPO/tools" -var potentials "$REPO/potentials" > output 2>&1 ||
  { report "in.moduli N 8" "$WORK/n8moduli" $?; exit 1; }
rho0=$(fiber_awk "$WORK/n8/cycle.dat" "phase rho" '!/^#/ && $c_phase == 1 {print $c_rho; exit}')
rho1=$(fiber_awk moduli.dat "branch rho" '!/^#/ && $c_branch == 0 {print $c_rho; exit}')
echo "N 8: rho $rho0 saved by in.cycle, $rho1 relaxed by in.moduli"
awk -v a="$rho0" -v b="$rho1" -v t=$RHOTOL 'BEGIN{d = b / a - 1; exit !(d < t && -d < t)}' ||
  bad "N 8: in.moduli changed rho from $rho0 to $rho1 (more than $RHOTOL relative)"
[ $fail = 0 ] && echo "all physics checks passed"
exit $fail
