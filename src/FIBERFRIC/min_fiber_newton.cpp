/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// Newton minimisation with the exact sparse Hessian of the fiber model,
// damped by a Levenberg-Marquardt shift. Each iteration assembles the
// Hessian blocks of the bond, angle and pair styles (FiberHessianTerms),
// gathers them by atom ID on rank 0 and solves (H + lambda <diag H> I) dx = f
// there by conjugate gradients, preconditioned by each fiber's diagonal
// block (fiber_pcg.h); lambda grows while CG meets non-positive curvature
// (rattlers and free fibers have zero modes, compressed contacts and
// segments negative curvature) and follows how well the quadratic model
// predicted each step's energy decrease (Nielsen's rule), so that Newton's
// convergence takes over near a minimum. A step is accepted when the energy
// decreases, or, once the energy no longer resolves the change, when the
// force norm does. The shift keeps the steps short along the soft modes of
// a state near jamming, where a full Newton step would drive fibers
// through their neighbours' gaps, which the Hessian of the current
// contacts cannot see. The force evaluations stay LAMMPS's own (and
// parallel); only the linear algebra is gathered.
//
// Static friction is a return mapping: within a solve the tangential
// springs are held (no break at the Coulomb bound), so that the force is
// smooth; its Jacobian is not symmetric (the springs act across the
// contact normal, which turns with the nodes: no energy has these forces),
// so the step is solved by GMRES and judged by |f|^2 instead of the
// energy. (H + sigma I) p = f is then an implicit Euler step of quenched
// dynamics of time step 1/sigma, Newton's step as sigma -> 0. After each
// iteration whose state holds springs past the bound, one evaluation lets
// them slip (the pair style's rule), as quenched dynamics would have on
// the way: held past the bound, a spring whose contact opens would take
// its force away at once, a jump no Newton model foresees. A state is an
// equilibrium when it balances with no spring past the bound.

#include "min_fiber_newton.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fiber_gather.h"
#include "fiber_hessian_terms.h"
#include "fiber_pcg.h"
#include "fix_minimize.h"
#include "output.h"
#include "thermo.h"
#include "timer.h"
#include "update.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using FiberPCG::Vector;

static constexpr double LAMBDA_START = 1.0e-4;
static constexpr double LAMBDA_MIN = 1.0e-12;
static constexpr double LAMBDA_MAX = 1.0e12;
static constexpr double LAMBDA_UP = 8.0;    // while CG meets non-positive curvature
// relative energy change below which the force norm decides a step
static constexpr double ENERGY_RESOLUTION = 1.0e-12;
// CG stops at |r| <= eta |g|, eta by Eisenstat and Walker's second choice:
// EW_GAMMA (|g| / |g_prev|)^2, kept above EW_GAMMA eta_prev^2 while that is
// above EW_SAFE, at most ETA_MAX. Solves are loose while |g| falls slowly
// (contacts changing under the steps) and tighten as Newton takes over.
static constexpr double ETA_MAX = 0.5, EW_GAMMA = 0.9, EW_SAFE = 0.1;
static constexpr int MAXCG_DEFAULT = 500;
// shortened trials of one Newton step, and their shortest fraction per try
static constexpr int MAX_BACKTRACK = 3;
static constexpr double BACKTRACK_MIN = 0.1;
// Krylov vectors kept by GMRES before it restarts, 0: none within maxcg.
// With held springs restarted GMRES stagnates near jamming (GMRES(100) on
// c22 at maxcg in every solve, where the unrestarted one converges in
// about 170 products; doc/relaxation.md)
static constexpr int RESTART_DEFAULT = 0;
// solves again per Newton iteration with the pieces the step takes at the
// Coulomb bound (slip truncate); a spring can flip back and forth
static constexpr int MAX_PIECE_SOLVES = 3;

/* ---------------------------------------------------------------------- */

MinFiberNewton::MinFiberNewton(LAMMPS *lmp) :
    Min(lmp), maxcg(MAXCG_DEFAULT), restart(RESTART_DEFAULT), lambda(LAMBDA_START), nu(2.0),
    gprevious(0.0), eta_previous(ETA_MAX), x0(nullptr), dx(nullptr), nproduct(0), tassemble(0.0),
    tsolve(0.0), frictional(false), held(false), symmetric(true), nslip(0), npass(0), npiece(0),
    nresolve(0), every(0.0), tstart(0.0), tprogress(0.0), to_stdout(false), ngroup(0)
{
  // evaluations repeated within an iteration (trial steps) start from the
  // springs the iteration started with (fix FIBER_SPRINGS)
  searchflag = 1;
}

// (here, where the matrix's type is complete)
MinFiberNewton::~MinFiberNewton() = default;

/* ---------------------------------------------------------------------- */

void MinFiberNewton::init()
{
  Min::init();
  // every style that contributes to the energy must provide its Hessian
  terms = FiberHessianTerms::of(lmp, "Min style fiber/newton");
  if (nextra_global || nextra_atom)
    error->all(FLERR,
               "Min style fiber/newton supports no extra degrees of freedom (fix box/relax)");
}

/* ----------------------------------------------------------------------
   min_modify fiber/maxcg N: products with H per Newton iteration at most
   min_modify fiber/restart N: Krylov vectors GMRES keeps (held springs)
   min_modify fiber/progress T [stdout]: a line every T seconds of a
   minimization (0: none), also on standard output with stdout
------------------------------------------------------------------------- */

int MinFiberNewton::modify_param(int narg, char **arg)
{
  if (strcmp(arg[0], "fiber/maxcg") == 0) {
    if (narg < 2) error->all(FLERR, "Illegal min_modify fiber/maxcg command: needs a value");
    maxcg = utils::inumeric(FLERR, arg[1], false, lmp);
    if (maxcg < 1) error->all(FLERR, "Min_modify fiber/maxcg {}: must be at least 1", maxcg);
    return 2;
  }
  if (strcmp(arg[0], "fiber/restart") == 0) {
    if (narg < 2) error->all(FLERR, "Illegal min_modify fiber/restart command: needs a value");
    restart = utils::inumeric(FLERR, arg[1], false, lmp);
    if (restart < 1) error->all(FLERR, "Min_modify fiber/restart {}: must be at least 1", restart);
    return 2;
  }
  if (strcmp(arg[0], "fiber/progress") != 0) return 0;
  if (narg < 2) error->all(FLERR, "Illegal min_modify fiber/progress command: needs a value");
  every = utils::numeric(FLERR, arg[1], false, lmp);
  if (every < 0.0)
    error->all(FLERR, "Min_modify fiber/progress {}: must be 0 (no lines) or more seconds", every);
  to_stdout = narg > 2 && strcmp(arg[2], "stdout") == 0;
  return to_stdout ? 3 : 2;
}

/* ----------------------------------------------------------------------
   where a long minimization is, every ${every} seconds (rank 0 only: it
   needs no communication)
------------------------------------------------------------------------- */

void MinFiberNewton::progress(double fcurrent)
{
  if (every <= 0.0 || comm->me != 0) return;
  const double now = MPI_Wtime();
  if (now - tprogress < every) return;
  tprogress = now;
  const std::string line =
      fmt::format("  fiber/newton: iteration {}, force norm {:.3g} (tolerance {:.3g}), {:.0f} s\n",
                  niter, std::sqrt(fcurrent), update->ftol, now - tstart);
  utils::logmesg(lmp, line);
  if (to_stdout && screen != stdout) {
    fputs(line.c_str(), stdout);
    fflush(stdout);
  }
}

/* ---------------------------------------------------------------------- */

void MinFiberNewton::setup_style()
{
  fix_minimize->add_vector(3);    // x0
  fix_minimize->add_vector(3);    // dx
  // before the setup evaluation: the first step needs its springs
  frictional = held = false;
  for (FiberHessianTerms *t : terms) {
    frictional = frictional || t->has_springs();
    held = held || t->holds_springs();
  }
  hold(true);
}

/* ----------------------------------------------------------------------
   set current vector lengths and pointers, after atoms have migrated
------------------------------------------------------------------------- */

void MinFiberNewton::reset_vectors()
{
  nvec = 3 * atom->nlocal;
  if (nvec) xvec = atom->x[0];
  if (nvec) fvec = atom->f[0];
  x0 = fix_minimize->request_vector(0);
  dx = fix_minimize->request_vector(1);
}

/* ---------------------------------------------------------------------- */

int MinFiberNewton::iterate(int maxiter)
{
  lambda = LAMBDA_START;
  nu = 2.0;
  gprevious = 0.0;
  eta_previous = ETA_MAX;
  nproduct = nslip = npass = npiece = nresolve = 0;
  tassemble = tsolve = 0.0;
  tstart = tprogress = MPI_Wtime();
  group.clear();
  const int stop = newton_iterations(maxiter);
  // Min::run evaluates the state it leaves again (except after MAXITER):
  // as the state obeys the bound, that changes no spring
  hold(false);
  // what a Newton iteration cost beyond its force evaluations
  if (comm->me == 0) {
    utils::logmesg(lmp,
                   "  fiber/newton: {} Hessian products in {} iterations; {:.3f} s assembling H, "
                   "{:.3f} s solving\n",
                   nproduct, niter, tassemble, tsolve);
    if (frictional)
      utils::logmesg(lmp, "  fiber/newton: {} slips in {} iterations that had them\n", nslip,
                     npass);
    if (nresolve)
      utils::logmesg(lmp,
                     "  fiber/newton: {} springs at the Coulomb bound changed piece, {} "
                     "solves again\n",
                     npiece, nresolve);
  }
  return stop;
}

/* ----------------------------------------------------------------------
   the springs held (within a solve) or not, and kept for the Hessian
   while fiber/newton runs
------------------------------------------------------------------------- */

void MinFiberNewton::hold(bool on)
{
  if (frictional)
    for (FiberHessianTerms *t : terms) t->hold_springs(on, on);
}

/* ----------------------------------------------------------------------
   the springs of the last evaluation that slip: past the Coulomb bound
   while held, broken if not (all ranks)
------------------------------------------------------------------------- */

bigint MinFiberNewton::slips()
{
  bigint mine = 0, all;
  for (FiberHessianTerms *t : terms) mine += t->slips();
  MPI_Allreduce(&mine, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return all;
}

/* ----------------------------------------------------------------------
   the return mapping: if the held state has springs past the Coulomb
   bound, evaluate it again letting them slip (at the same time step: from
   the springs the iteration started with, fix FIBER_SPRINGS); returns
   whether it did
------------------------------------------------------------------------- */

bool MinFiberNewton::release()
{
  if (!frictional || slips() == 0) return false;
  for (FiberHessianTerms *t : terms) t->hold_springs(false, true);
  ecurrent = energy_force(0);
  neval++;
  nslip += slips();
  npass++;
  hold(true);
  return true;
}

/* ---------------------------------------------------------------------- */

int MinFiberNewton::newton_iterations(int maxiter)
{
  release();    // the setup evaluation may hold springs past the bound
  // the stopping norm (min_modify norm) and the merit of steps the energy
  // cannot judge (the 2-norm: max and inf norms are not smooth)
  double f2current = fnorm_sqr(), fcurrent = force_norm(f2current);
  eprevious = ecurrent;
  for (int iter = 0; iter < maxiter; iter++) {
    if (timer->check_timeout(niter)) return TIMEOUT;
    if (update->ftol > 0.0 && fcurrent < update->ftol * update->ftol) return FTOL;
    const bigint ntimestep = ++update->ntimestep;
    niter++;
    const int stop = newton_iteration(f2current, fcurrent);
    if (stop) return stop;
    if (release()) {
      f2current = fnorm_sqr();
      fcurrent = force_norm(f2current);
      gprevious = 0.0;    // the slips changed the system: a loose first solve
    }
    progress(fcurrent);
    if (output->next == ntimestep) {
      timer->stamp();
      output->write(ntimestep);
      timer->stamp(Timer::OUTPUT);
    }
  }
  return MAXITER;
}

/* ----------------------------------------------------------------------
   one Newton step from the current state, taken, shortened or rejected;
   returns a stop condition or 0
------------------------------------------------------------------------- */

int MinFiberNewton::newton_iteration(double &f2current, double &fcurrent)
{
  const Model model = newton_step();
  // Min's member: Min::run reports it as the next-to-last energy
  eprevious = ecurrent;
  fix_minimize->store_box();
  for (int i = 0; i < nvec; i++) x0[i] = xvec[i];
  double dmax_atom = 0.0, dmax_all;
  for (int i = 0; i < nvec; i += 3)
    dmax_atom = std::fmax(dmax_atom, dx[i] * dx[i] + dx[i + 1] * dx[i + 1] + dx[i + 2] * dx[i + 2]);
  MPI_Allreduce(&dmax_atom, &dmax_all, 1, MPI_DOUBLE, MPI_MAX, world);
  const double dxmax = std::sqrt(std::fmax(dmax_all, 1.0e-300));
  const double alpha = std::fmin(1.0, dmax / dxmax);
  // a step the model overrates (most often one that drives fibers into
  // a gap the Hessian of the current contacts cannot see) is first
  // shortened along its direction, which the shift would turn away from
  // the soft modes that make the progress
  double a = alpha, rho = -1.0, ftrial = fcurrent, f2trial = f2current;
  int k = 0;
  for (;; k++) {
    trial(a);
    f2trial = fnorm_sqr();
    ftrial = force_norm(f2trial);
    // the model's decrease along a dx (of the energy, per atom where
    // Min's energy is: thermo_modify norm yes; or of |g|^2) and its
    // linear part
    double predicted, lin, actual;
    if (!symmetric) {
      predicted = -(2.0 * a * model.gHp + a * a * model.Hp2);
      lin = -2.0 * a * model.gHp;
      actual = f2current - f2trial;
      rho = predicted > 0.0 ? actual / predicted : -1.0;
    } else {
      const double per = output->thermo->normflag ? 1.0 / atom->natoms : 1.0;
      predicted = -(a * model.gp + 0.5 * a * a * model.pHp) * per;
      lin = -a * model.gp * per;
      actual = eprevious - ecurrent;
      rho = agreement(actual, predicted, eprevious, f2trial < f2current);
    }
    if (rho > 0.0 || k == MAX_BACKTRACK) break;
    // the minimum of the parabola through the merit at 0, its slope and
    // its value at a
    const double amin = lin > actual ? 0.5 * a * lin / (lin - actual) : 0.5 * a;
    a = std::fmax(BACKTRACK_MIN * a, std::fmin(0.5 * a, amin));
  }
  const bool at_largest_shift = lambda >= LAMBDA_MAX;
  adapt(rho, k > 0);
  if (rho > 0.0) {
    fcurrent = ftrial;
    f2current = f2trial;
  } else {
    restore();
    // rejected at the largest shift: the state, its springs and the shift
    // stay as they are, so every later iteration would be this one again (as
    // LAMMPS's line searches stop at a zero step)
    if (at_largest_shift) return TRSMALL;
  }
  if (neval >= update->max_eval) return MAXEVAL;
  if (update->etol > 0.0 && ecurrent != eprevious &&
      std::fabs(ecurrent - eprevious) <
          update->etol * 0.5 * (std::fabs(ecurrent) + std::fabs(eprevious) + 1.0e-8))
    return ETOL;
  return 0;
}

/* ----------------------------------------------------------------------
   how well the model predicted a step's energy decrease, actual / predicted
   (a step is taken when positive); once the energy no longer resolves the
   step (both below its rounding), the force norm decides (1 if it fell,
   -1 if not)
------------------------------------------------------------------------- */

double MinFiberNewton::agreement(double actual, double predicted, double ebefore, bool force_fell)
{
  // every energy term is positive: the rounding of their sum is relative
  const double eres = ENERGY_RESOLUTION * std::fabs(ebefore);
  if (std::fabs(actual) <= eres && predicted <= eres) return force_fell ? 1.0 : -1.0;
  return predicted > 0.0 ? actual / predicted : -1.0;
}

/* ----------------------------------------------------------------------
   Levenberg-Marquardt after Nielsen: the shift shrinks by how well the
   model predicted a full step, stays after a shortened one (grows, with
   held springs) and grows when no step was taken
------------------------------------------------------------------------- */

void MinFiberNewton::adapt(double rho, bool shortened)
{
  if (rho > 0.0) {
    if (!shortened) {
      const double q = 2.0 * std::fmin(rho, 1.0) - 1.0;
      lambda = std::fmax(lambda * std::fmax(1.0 / 3.0, 1.0 - q * q * q), LAMBDA_MIN);
    } else if (held && !symmetric)
      // a held Jacobian near singular gives huge steps at a small shift,
      // which only cut to 1e-4 of themselves lower |f|^2, and then by
      // 1e-4 of it (doc/relaxation.md, c22): a larger shift turns them
      // (not so for truncate's kinks: 1.3-1.4 times the states flagged)
      lambda = std::fmin(lambda * LAMBDA_UP, LAMBDA_MAX);
    nu = 2.0;
  } else {
    lambda = std::fmin(lambda * nu, LAMBDA_MAX);
    nu *= 2.0;
  }
}

/* ----------------------------------------------------------------------
   the force norm of the minimizer's norm style, squared (f2: the 2-norm's,
   already reduced)
------------------------------------------------------------------------- */

double MinFiberNewton::force_norm(double f2)
{
  if (normstyle == MAX) return fnorm_max();
  if (normstyle == INF) return fnorm_inf();
  return f2;
}

/* ----------------------------------------------------------------------
   x = x0 + alpha dx and its energy and forces
------------------------------------------------------------------------- */

void MinFiberNewton::trial(double alpha)
{
  for (int i = 0; i < nvec; i++) xvec[i] = x0[i] + alpha * dx[i];
  ecurrent = energy_force(1);
  neval++;
}

/* ----------------------------------------------------------------------
   back to x0 (the step was rejected)
------------------------------------------------------------------------- */

void MinFiberNewton::restore()
{
  for (int i = 0; i < nvec; i++) xvec[i] = x0[i];
  ecurrent = energy_force(1);
  neval++;
}

/* ----------------------------------------------------------------------
   dx = the trust-region step at the current positions, solved on every
   rank from the Hessian blocks and forces of all ranks, and with springs
   sliding at the Coulomb bound (slip truncate) again until each takes the
   piece of its Jacobian the step takes; returns the model's terms of it
------------------------------------------------------------------------- */

MinFiberNewton::Model MinFiberNewton::newton_step()
{
  const double t0 = MPI_Wtime();
  const int nlocal = atom->nlocal;
  mynodes.resize(NODE * nlocal);    // atom ID, f, fiber (molecule ID)
  for (int i = 0; i < nlocal; i++) {
    mynodes[NODE * i] = (double) atom->tag[i];
    for (int d = 0; d < 3; d++) mynodes[NODE * i + 1 + d] = atom->f[i][d];
    mynodes[NODE * i + 4] = atom->molecule_flag ? (double) atom->molecule[i]
                                                : (double) atom->tag[i];
  }
  FiberMPI::gather(mynodes, MPI_DOUBLE, world, -1, nodes);
  tassemble += MPI_Wtime() - t0;

  Model model{0.0, 0.0, 0.0, 0.0};
  for (int pass = 0;; pass++) {
    const double t1 = MPI_Wtime();
    FiberHessianSink sink(atom->tag);
    sink.blocks.swap(myblocks);
    sink.blocks.clear();
    for (FiberHessianTerms *t : terms) t->add_hessian(sink);
    myblocks.swap(sink.blocks);
    int mine = sink.symmetric ? 1 : 0, all;
    MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, world);
    symmetric = all == 1;
    FiberMPI::gather(myblocks, MPI_DOUBLE, world, -1, blocks);
    const double t2 = MPI_Wtime();

    // every rank solves with the same data and arithmetic, and so takes
    // the same decisions: no broadcast (a solve again starts from the step
    // it corrects)
    if (pass == 0) step.assign(3 * atom->natoms, 0.0);
    const int ok = solve(model, pass > 0);
    tassemble += t2 - t1;
    tsolve += MPI_Wtime() - t2;
    if (!ok)
      error->all(FLERR,
                 "Min style fiber/newton: no step of H + lambda I decreases its model even at "
                 "lambda {}",
                 LAMBDA_MAX);
    // springs at the bound whose Jacobian is not the piece the step takes:
    // solve again with the pieces it takes (a semismooth Newton step)
    if (pass == MAX_PIECE_SOLVES || !frictional || held) break;
    bigint changed = 0, allchanged;
    for (FiberHessianTerms *t : terms) changed += t->choose_slides(step);
    MPI_Allreduce(&changed, &allchanged, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (allchanged == 0) break;
    npiece += allchanged;
    nresolve++;
  }
  for (int i = 0; i < nlocal; i++)
    for (int d = 0; d < 3; d++) dx[3 * i + d] = step[3 * (atom->tag[i] - 1) + d];
  return model;
}

/* ----------------------------------------------------------------------
   on every rank: H from the gathered blocks (summed where they repeat), its
   products split over the ranks by rows (each rank's rows, then an
   allgather), then
   the step of H + lambda <diag H> I for the gradient -f, lambda raised
   until CG meets only positive curvature (GMRES where H is not symmetric:
   until the step decreases the model of |g|^2); returns 0 if it never does
------------------------------------------------------------------------- */

int MinFiberNewton::solve(Model &model, bool again)
{
  static_assert(FiberHessianSink::BLOCK == FiberPCG::BlockMatrix::LIST,
                "the sink's blocks are the matrix's list");
  const int n = (int) step.size() / 3;
  if (!hessian) hessian.reset(new FiberPCG::BlockMatrix());
  FiberPCG::BlockMatrix &H = *hessian;
  H.assemble(n, blocks, 1);    // nodes are atom IDs
  if (comm->nprocs > 1) {
    rowcounts.resize(comm->nprocs);
    rowdispls.resize(comm->nprocs);
    for (int p = 0; p < comm->nprocs; p++) {
      const std::pair<int, int> rows = H.rows_of(p, comm->nprocs);
      rowdispls[p] = 3 * rows.first;
      rowcounts[p] = 3 * (rows.second - rows.first);
    }
    const std::pair<int, int> mine = H.rows_of(comm->me, comm->nprocs);
    H.split(mine.first, mine.second, [this](Vector &y) {
      MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, y.data(), rowcounts.data(),
                     rowdispls.data(), MPI_DOUBLE, world);
    });
  }

  Vector g(3 * n);
  for (size_t k = 0; k < nodes.size(); k += NODE) {
    const int i = (int) nodes[k] - 1;
    for (int d = 0; d < 3; d++) g[3 * i + d] = -nodes[k + 1 + d];
  }
  if ((int) group.size() != n) ngroup = FiberPCG::fiber_groups(nodes, NODE, 4, n, group);
  const double gnorm = g.norm();
  // a solve again at the same state keeps its tolerance
  if (!again) {
    double eta = ETA_MAX;
    if (gprevious > 0.0) {
      const double ratio = gnorm / gprevious, safe = EW_GAMMA * eta_previous * eta_previous;
      eta = std::fmin(ETA_MAX, std::fmax(EW_GAMMA * ratio * ratio, safe > EW_SAFE ? safe : 0.0));
    }
    gprevious = gnorm;
    eta_previous = eta;
  }
  const double tol = eta_previous * gnorm;
  // a solve again corrects the step of the pieces before: only the springs
  // that changed piece changed their blocks
  const Vector start = again ? Vector(Eigen::Map<const Vector>(step.data(), 3 * n)) : Vector();

  // one shift for every coordinate: Marquardt's diag(H) scaling would need a
  // huge shift where compressed contacts make a diagonal entry small or
  // negative, and freeze every other coordinate with it
  const double mean = H.mean_diagonal();
  const double scale = mean > 0.0 ? mean : 1.0;
  const auto take = [&](const FiberPCG::Step &s) {
    for (int i = 0; i < 3 * n; i++) step[i] = s.p[i];
    model = {s.gp, s.pHp, s.gHp, s.Hp2};
    return 1;
  };
  // without symmetry a large shift helps only where |g|^2 falls along the
  // gradient flow's -g, i.e. g.Hg > 0; else the Cauchy step of |g|^2
  const bool flow_descends = symmetric || g.dot(H.times(g, 0.0)) > 0.0;
  for (; lambda <= LAMBDA_MAX; lambda *= LAMBDA_UP) {
    const double sigma = lambda * scale;
    const FiberPCG::BlockJacobi M(H, sigma, group, ngroup, symmetric);
    const FiberPCG::Step s = symmetric
        ? FiberPCG::solve(H, sigma, M, g, tol, maxcg)
        : FiberPCG::gmres(H, sigma, M, g, tol, maxcg, restart > 0 ? restart : maxcg,
                          again ? &start : nullptr);
    nproduct += s.iterations;
    if (!s.negative && (symmetric || 2.0 * s.gHp + s.Hp2 < 0.0)) return take(s);
    if (!flow_descends) break;
  }
  if (symmetric) return 0;
  const FiberPCG::Step s = FiberPCG::cauchy(H, g);
  nproduct += s.iterations;
  return take(s);
}
