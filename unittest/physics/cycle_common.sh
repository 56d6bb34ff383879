# What the physics checks of examples/cycle/in.cycle share; source it, do not
# run it (check_cycle_physics.sh, check_friction_ranks.sh). Needs LMP, REPO
# and WORK (the lmp binary, the repository, the work folder); sets fail, NF,
# MAXITER, PMAX, PSTART, FBAL and box (what they mean: the header of
# check_cycle_physics.sh), and CYCLE_NP = 1 (ranks of run_cycle; MPIEXEC,
# default mpirun, starts more).
. "$REPO/tools/common.sh"
NF=${NF:-40}; MAXITER=${MAXITER:-1000}
PMAX=140; PSTART=1e-3; FBAL=1e-6
MPIEXEC=${MPIEXEC:-mpirun}; CYCLE_NP=1
fail=0
bad() { echo "FAIL: $*"; fail=1; }
box=$(fiberfric_paper_box "$NF")
# a failed run shows its exit code, the end of its log and what it printed
# (LAMMPS errors from error->one reach only the screen)
report() {  # what dir code
  echo "FAIL: $1 exited with code $3 (see $2/log.lammps)"
  echo "--- last lines of $2/log.lammps:"; tail -n 15 "$2/log.lammps" 2>/dev/null
  echo "--- output of the run:"; tail -n 30 "$2/output" 2>/dev/null
  fail=1
}
# in.cycle for one cycle of $NF fibers in a cube of side $box into
# $WORK/dir/cycle.dat, on CYCLE_NP ranks (CYCLE_NP=8 run_cycle ...: Open MPI
# oversubscribed, as root in containers and CI)
run_cycle() {  # gamma dir save [maxiter Pmax [lmp arguments]]
  local launch=()
  [ "$CYCLE_NP" -gt 1 ] && launch=("$MPIEXEC" --allow-run-as-root --oversubscribe -np "$CYCLE_NP")
  mkdir -p "$WORK/$2" && cd "$WORK/$2" &&
  "${launch[@]}" "$LMP" -in "$REPO/examples/cycle/in.cycle" -nocite -screen none -log log.lammps \
    -var gamma "$1" -var Nf "$NF" -var box "$box" -var ncycle 1 -var maxiter "${4:-$MAXITER}" \
    -var Pmax "${5:-$PMAX}" -var save "$3" -var out cycle.dat \
    -var analyze no -var images no \
    -var tools "$REPO/tools" -var potentials "$REPO/potentials" "${@:6}" > output 2>&1
}
# "unconverged states" of a run's RESULT line (the states include the
# relaxation of the placement, which has no line in cycle.dat)
unconv() { sed -n 's/^RESULT states \([0-9]*\) unconverged \([0-9]*\).*/\2 \1/p' "$1/log.lammps"; }
# the flag of every state of cycle.dat $2 is the criterion of its own columns
# (contacts > 0: fmax/<F_n> <= FBAL; none: |P| < 1e-6); $1 names the run
flag_is_criterion() {  # name cycle.dat
  fiber_awk "$2" "contacts fratio P converged rho" -v f=$FBAL '!/^#/ {
                   eq = ($c_contacts > 0) ? ($c_fratio <= f) : ($c_P < 1e-6 && $c_P > -1e-6)
                   if (eq != $c_converged) {b = 1; print "  state rho " $c_rho ": converged " $c_converged ", criterion " eq}}
                  END {exit b}' || bad "$1: the converged column is not the force-balance criterion"
}
