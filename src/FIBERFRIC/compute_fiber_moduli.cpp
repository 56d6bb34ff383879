/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// The static bulk and shear moduli of a state in mechanical equilibrium as
// linear response, from the exact Hessian H of the fiber model: along an
// affine strain x -> x + e A x (cell and coordinates) the energy changes
// by e^2/2 (u.H u) with u = A x, and the nodes relax by H^-1 (H u), so
// that the relaxed second derivative is u.H u - (H u).H^-1 (H u), the
// formula of the static moduli of a force-balanced packing (the non-affine
// relaxation). G is that of simple shear xy over V; B = -V dP/dV of
// isotropic scaling, which adds the pre-stress term 2P/3 to the second
// derivative over 9 V.

#include "compute_fiber_moduli.h"

#include "angle.h"
#include "atom.h"
#include "bond.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fiber_gather.h"
#include "fiber_hessian_terms.h"
#include "fiber_pcg.h"
#include "force.h"
#include "pair.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using FiberPCG::Vector;

enum { BULK, SHEAR, NSTRAIN };
enum { B, G, B_AFFINE, G_AFFINE, PRODUCTS, RESIDUAL, NVALUES };

/* ---------------------------------------------------------------------- */

ComputeFiberModuli::ComputeFiberModuli(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), shift(1.0e-12), tolerance(1.0e-12)
{
  if (igroup != 0) error->all(FLERR, "Compute fiber/moduli needs group all (the whole system)");
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (iarg + 2 > narg) error->all(FLERR, "Compute fiber/moduli: {} needs a value", arg[iarg]);
    const double v = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (strcmp(arg[iarg], "shift") == 0) {
      if (v < 0.0) error->all(FLERR, "Compute fiber/moduli: shift = {} must be >= 0", v);
      shift = v;
    } else if (strcmp(arg[iarg], "tol") == 0) {
      if (v <= 0.0 || v >= 1.0)
        error->all(FLERR, "Compute fiber/moduli: tol = {} must be in (0, 1)", v);
      tolerance = v;
    } else
      error->all(FLERR, "Compute fiber/moduli: unknown keyword {} (allowed: shift, tol)",
                 arg[iarg]);
  }
  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;
  // the pre-stress term needs the virial of the evaluation it is computed at
  pressflag = 1;
  timeflag = 1;
  vector = new double[NVALUES];
}

/* ---------------------------------------------------------------------- */

ComputeFiberModuli::~ComputeFiberModuli()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeFiberModuli::init()
{
  terms = FiberHessianTerms::of(lmp, "Compute fiber/moduli");
  for (FiberHessianTerms *t : terms)
    if (t->has_springs())
      error->all(FLERR,
                 "Compute fiber/moduli: tangential springs (pair fiber/hertz/history with "
                 "gamma_S > 0) have no energy, and so no moduli as its second derivative; "
                 "strain the cell instead (examples/moduli)");
  if (domain->nonperiodic) error->all(FLERR, "Compute fiber/moduli needs a periodic cell");
}

/* ----------------------------------------------------------------------
   the trace of the virial of the force styles at the last force
   evaluation, summed over all ranks (3 P V / nktv2p)
------------------------------------------------------------------------- */

double ComputeFiberModuli::virial_trace()
{
  double mine = 0.0, all;
  for (const double *v :
       {force->pair ? force->pair->virial : nullptr, force->bond ? force->bond->virial : nullptr,
        force->angle ? force->angle->virial : nullptr})
    if (v) mine += v[0] + v[1] + v[2];
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

void ComputeFiberModuli::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (update->vflag_global != invoked_vector)
    error->all(FLERR, "Compute fiber/moduli: the virial was not computed on this step");

  // isotropic scaling and simple shear xy (x += e y)
  const std::vector<FiberHessianSink::Strain> strain = {
      FiberHessianSink::Strain{1, 0, 0, 0, 1, 0, 0, 0, 1},
      FiberHessianSink::Strain{0, 1, 0, 0, 0, 0, 0, 0, 0}};
  const bigint natoms = atom->natoms;
  FiberHessianSink sink(atom->tag);
  sink.strains(atom->x, strain, natoms);
  for (FiberHessianTerms *t : terms) t->add_hessian(sink);
  // the terms of every rank, and each atom's fiber for the preconditioner
  const int n = (int) natoms;
  double affine[NSTRAIN];
  MPI_Allreduce(sink.affine.data(), affine, NSTRAIN, MPI_DOUBLE, MPI_SUM, world);
  std::vector<Vector> mixed(NSTRAIN, Vector(3 * n));
  for (int s = 0; s < NSTRAIN; s++)
    MPI_Allreduce(sink.mixed[s].data(), mixed[s].data(), 3 * n, MPI_DOUBLE, MPI_SUM, world);
  const std::vector<double> blocks = FiberMPI::gather(sink.blocks, MPI_DOUBLE, world);
  std::vector<double> mynodes;
  for (int i = 0; i < atom->nlocal; i++) {
    mynodes.push_back((double) atom->tag[i]);
    mynodes.push_back(atom->molecule_flag ? (double) atom->molecule[i] : (double) atom->tag[i]);
  }
  const std::vector<double> nodes = FiberMPI::gather(mynodes, MPI_DOUBLE, world);
  std::vector<int> group;
  const int ngroup = FiberPCG::fiber_groups(nodes, 2, 1, n, group);

  // every rank solves the same system: the same numbers everywhere
  const FiberPCG::BlockMatrix H(n, blocks, 1);
  const double mean = H.mean_diagonal();
  const double sigma = shift * (mean > 0.0 ? mean : 1.0);
  const FiberPCG::BlockJacobi M(H, sigma, group, ngroup);
  double relaxed[NSTRAIN], residual = 0.0;
  int products = 0;
  for (int s = 0; s < NSTRAIN; s++) {
    // (H + sigma) p = H u: g.p = -(H u).H^-1 (H u)
    // (no strain response at all, e.g. no terms: nothing relaxes)
    const Vector g = -mixed[s];
    const double gnorm = g.norm();
    const FiberPCG::Step step = FiberPCG::solve(H, sigma, M, g, tolerance * gnorm, 10 * 3 * n);
    products += step.iterations;
    if (gnorm > 0.0) residual = std::fmax(residual, (H.times(step.p, sigma) + g).norm() / gnorm);
    relaxed[s] = step.negative ? NAN : affine[s] + step.gp;
    if (step.negative && comm->me == 0)
      error->warning(FLERR,
                     "Compute fiber/moduli: the Hessian has a direction of negative curvature "
                     "(the state is no stable equilibrium): {} is NaN",
                     s == BULK ? "B" : "G");
  }
  const double V = domain->xprd * domain->yprd * domain->zprd;
  const double to_p = force->nktv2p / V, P = virial_trace() / 3.0 * to_p;
  vector[B] = relaxed[BULK] / 9.0 * to_p + 2.0 * P / 3.0;
  vector[G] = relaxed[SHEAR] * to_p;
  vector[B_AFFINE] = affine[BULK] / 9.0 * to_p + 2.0 * P / 3.0;
  vector[G_AFFINE] = affine[SHEAR] * to_p;
  vector[PRODUCTS] = products;
  vector[RESIDUAL] = residual;
  if (residual > tolerance && comm->me == 0)
    error->warning(FLERR,
                   "Compute fiber/moduli: the solves reached a relative residual of {:.3g} only "
                   "(tol {:.3g})",
                   residual, tolerance);
}
