/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// Observables of a fiber assembly: volume fraction, fibers, contacts per
// fiber and the texture tensor 3 <n (x) n> of segment directions.

#include "compute_fiber_stats.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fiber_geometry.h"
#include "force.h"
#include "math_const.h"
#include "pair.h"
#include "pair_fiber_hertz.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using MathConst::MY_PI;

enum { RHO, NFIBER, NCONTACT, Z, NSTICK, TXX, TYY, TZZ, TXY, TXZ, TYZ, FNMEAN, NVALUES };

/* ---------------------------------------------------------------------- */

ComputeFiberStats::ComputeFiberStats(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), diameter(0.0), fmin(0.0)
{
  int iarg = 3;
  if (iarg < narg && utils::is_double(arg[iarg])) {
    diameter = utils::numeric(FLERR, arg[iarg], false, lmp);
    if (diameter <= 0.0) error->all(FLERR, "Compute fiber/stats: D = {} must be > 0", diameter);
    iarg++;
  }
  while (iarg < narg) {
    if (strcmp(arg[iarg], "fmin") != 0)
      error->all(FLERR, "Compute fiber/stats: unknown keyword {} (allowed: fmin)", arg[iarg]);
    if (iarg + 2 > narg) error->all(FLERR, "Compute fiber/stats: fmin needs a value");
    fmin = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (fmin < 0.0) error->all(FLERR, "Compute fiber/stats: fmin = {} must be >= 0", fmin);
    iarg += 2;
  }
  if (atom->molecular != Atom::MOLECULAR)
    error->all(FLERR, "Compute fiber/stats needs an atom style with bonds (fiber segments)");

  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;
  vector = new double[NVALUES];
}

/* ---------------------------------------------------------------------- */

ComputeFiberStats::~ComputeFiberStats()
{
  // the pair style may be gone already at shutdown
  if (force)
    if (PairFiberHertz *pair = PairFiberHertz::defined(lmp, nullptr, PairFiberHertz::ANY_STEP))
      pair->release_records(this);
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeFiberStats::init()
{
  // contacts are told apart by their force from the pair's contact records
  PairFiberHertz *pair = fiber_pair(PairFiberHertz::ANY_STEP);
  if (fmin > 0.0) pair->request_records(this);
}

/* ----------------------------------------------------------------------
   the fiber pair style (diameter and contacts), nullptr if there is none;
   looked up at every use: it may have been replaced or removed since init()
------------------------------------------------------------------------- */

PairFiberHertz *ComputeFiberStats::fiber_pair(int need)
{
  PairFiberHertz *pair = PairFiberHertz::defined(lmp, "Compute fiber/stats", need);
  if (fmin > 0.0 && !pair)
    error->all(FLERR,
               "Compute fiber/stats fmin needs pair style fiber/hertz or fiber/hertz/history");
  if (diameter == 0.0 && !pair)
    error->all(FLERR,
               "Compute fiber/stats needs the fiber diameter D: give it, or define pair style "
               "fiber/hertz or fiber/hertz/history");
  return pair;
}

/* ---------------------------------------------------------------------- */

void ComputeFiberStats::compute_vector()
{
  invoked_vector = update->ntimestep;
  PairFiberHertz *pair =
      fiber_pair(fmin > 0.0 ? PairFiberHertz::RECORDS : PairFiberHertz::CONTACTS);
  int dim;
  double **pair_diam = pair ? (double **) pair->extract("d", dim) : nullptr;

  // segments are counted by the node with the smaller tag; a linear fiber
  // has one node more than segments
  // volume: a cylinder of diameter D per segment plus a sphere per fiber
  // (its two end caps), as one sphere per node less one per segment; D of
  // the node's type (of the segment's owner)
  enum { CYLINDERS, SPHERES, NODES, NSEG, SXX, SYY, SZZ, SXY, SXZ, SYZ, NSUMS };
  double **x = atom->x;
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  const int *type = atom->type;
  int **nspecial = atom->nspecial;
  tagint **special = atom->special;
  double local[NSUMS] = {0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double D = diameter > 0.0 ? diameter : pair_diam[type[i]][type[i]];
    const double sphere = MY_PI * D * D * D / 6.0;
    local[NODES] += 1.0;
    local[SPHERES] += sphere;
    for (int k = 0; k < nspecial[i][0]; k++) {
      if (special[i][k] <= tag[i]) continue;
      const int j = domain->closest_image(i, atom->map(special[i][k]));
      if (j >= 0 && !(mask[j] & groupbit)) continue;
      if (j < 0)
        error->one(FLERR, "Compute fiber/stats: bond partner {} of atom {} missing", special[i][k],
                   tag[i]);
      const double d[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
      const double l2 = FiberGeometry::dot(d, d);
      local[NSEG] += 1.0;
      local[SPHERES] -= sphere;
      if (l2 <= 0.0) continue;
      local[CYLINDERS] += 0.25 * MY_PI * D * D * sqrt(l2);
      local[SXX] += d[0] * d[0] / l2;
      local[SYY] += d[1] * d[1] / l2;
      local[SZZ] += d[2] * d[2] / l2;
      local[SXY] += d[0] * d[1] / l2;
      local[SXZ] += d[0] * d[2] / l2;
      local[SYZ] += d[1] * d[2] / l2;
    }
  }
  double all[NSUMS];
  MPI_Allreduce(local, all, NSUMS, MPI_DOUBLE, MPI_SUM, world);

  const double nfiber = all[NODES] - all[NSEG];
  vector[RHO] = (all[CYLINDERS] + all[SPHERES]) / (domain->xprd * domain->yprd * domain->zprd);
  vector[NFIBER] = nfiber;
  for (int k = 0; k < 6; k++)
    vector[TXX + k] = all[NSEG] > 0.0 ? 3.0 * all[SXX + k] / all[NSEG] : 0.0;

  double counts[3], counts_all[3];
  count_contacts(pair, counts);
  MPI_Allreduce(counts, counts_all, 3, MPI_DOUBLE, MPI_SUM, world);
  vector[NCONTACT] = counts_all[0];
  vector[Z] = nfiber > 0.0 ? 2.0 * counts_all[0] / nfiber : 0.0;
  vector[NSTICK] = counts_all[1];
  vector[FNMEAN] = counts_all[0] > 0.0 ? counts_all[2] / counts_all[0] : 0.0;
}

/* ----------------------------------------------------------------------
   contacts, sticking springs and the sum of the normal forces (with fmin)
   of the pair's last force evaluation on this rank; with fmin, only the
   contacts whose normal force exceeds it
------------------------------------------------------------------------- */

void ComputeFiberStats::count_contacts(const PairFiberHertz *pair, double counts[3])
{
  counts[0] = counts[1] = counts[2] = 0.0;
  if (!pair) return;
  if (fmin == 0.0) {
    counts[0] = pair->contacts();
    counts[1] = pair->sticking();
    return;
  }
  const int n = pair->nrecords();
  const auto *rows = pair->contact_records();
  for (int k = 0; k < n; k++)
    if (rows[k][PairFiberHertz::C_FN] > fmin) {
      counts[0] += 1.0;
      counts[1] += rows[k][PairFiberHertz::C_STICK];
      counts[2] += rows[k][PairFiberHertz::C_FN];
    }
}
