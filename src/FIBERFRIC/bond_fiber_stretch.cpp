/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// Stretching of a fiber segment: E = 1/2 K_S ((l - l0)/l0)^2.

#include "bond_fiber_stretch.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fiber_hessian.h"
#include "fiber_rows.h"
#include "force.h"
#include "memory.h"
#include "neighbor.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

BondFiberStretch::BondFiberStretch(LAMMPS *lmp) : Bond(lmp), ks(nullptr), l0(nullptr)
{
  reinitflag = 1;
}

/* ---------------------------------------------------------------------- */

BondFiberStretch::~BondFiberStretch()
{
  if (allocated && !copymode) {
    memory->destroy(setflag);
    memory->destroy(ks);
    memory->destroy(l0);
  }
}

/* ---------------------------------------------------------------------- */

void BondFiberStretch::compute(int eflag, int vflag)
{
  double ebond = 0.0;
  ev_init(eflag, vflag);

  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  const FiberLammps::Rows f = FiberLammps::rows(atom->f);
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;

  for (int n = 0; n < nbondlist; n++) {
    const int i1 = bondlist[n][0];
    const int i2 = bondlist[n][1];
    const int type = bondlist[n][2];

    const double delx = x[i1][0] - x[i2][0];
    const double dely = x[i1][1] - x[i2][1];
    const double delz = x[i1][2] - x[i2][2];
    const double rsq = delx * delx + dely * dely + delz * delz;
    double fbond;
    const double e = single(type, rsq, i1, i2, fbond);
    if (eflag) ebond = e;

    if (newton_bond || i1 < nlocal) {
      f[i1][0] += delx * fbond;
      f[i1][1] += dely * fbond;
      f[i1][2] += delz * fbond;
    }
    if (newton_bond || i2 < nlocal) {
      f[i2][0] -= delx * fbond;
      f[i2][1] -= dely * fbond;
      f[i2][2] -= delz * fbond;
    }
    if (evflag) ev_tally(i1, i2, nlocal, newton_bond, ebond, fbond, delx, dely, delz);
  }
}

/* ---------------------------------------------------------------------- */

void BondFiberStretch::allocate()
{
  allocated = 1;
  const int n = atom->nbondtypes;
  memory->create(ks, n + 1, "bond:ks");
  memory->create(l0, n + 1, "bond:l0");
  memory->create(setflag, n + 1, "bond:setflag");
  for (int i = 1; i <= n; i++) setflag[i] = 0;
}

/* ----------------------------------------------------------------------
   bond_coeff type K_S l0
------------------------------------------------------------------------- */

void BondFiberStretch::coeff(int narg, char **arg)
{
  if (narg != 3)
    error->all(FLERR, "Bond fiber/stretch coefficients need 3 arguments (type K_S l0), got {}",
               narg);
  if (!allocated) allocate();

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);

  const double ks_one = utils::numeric(FLERR, arg[1], false, lmp);
  const double l0_one = utils::numeric(FLERR, arg[2], false, lmp);
  if (ks_one <= 0.0) error->all(FLERR, "Bond fiber/stretch K_S = {} must be > 0", ks_one);
  if (l0_one <= 0.0) error->all(FLERR, "Bond fiber/stretch l0 = {} must be > 0", l0_one);

  for (int i = ilo; i <= ihi; i++) {
    ks[i] = ks_one;
    l0[i] = l0_one;
    setflag[i] = 1;
  }
}

/* ---------------------------------------------------------------------- */

double BondFiberStretch::equilibrium_distance(int i)
{
  return l0[i];
}

/* ---------------------------------------------------------------------- */

void BondFiberStretch::write_restart(FILE *fp)
{
  fwrite(&ks[1], sizeof(double), atom->nbondtypes, fp);
  fwrite(&l0[1], sizeof(double), atom->nbondtypes, fp);
}

/* ---------------------------------------------------------------------- */

void BondFiberStretch::read_restart(FILE *fp)
{
  allocate();
  const int n = atom->nbondtypes;
  if (comm->me == 0) {
    utils::sfread(FLERR, &ks[1], sizeof(double), n, fp, nullptr, error);
    utils::sfread(FLERR, &l0[1], sizeof(double), n, fp, nullptr, error);
  }
  MPI_Bcast(&ks[1], n, MPI_DOUBLE, 0, world);
  MPI_Bcast(&l0[1], n, MPI_DOUBLE, 0, world);
  for (int i = 1; i <= n; i++) setflag[i] = 1;
}

/* ---------------------------------------------------------------------- */

void BondFiberStretch::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++) fprintf(fp, "%d %.15g %.15g\n", i, ks[i], l0[i]);
}

/* ----------------------------------------------------------------------
   energy of one bond; fforce = force on atom i along (x_i - x_j), divided by r
------------------------------------------------------------------------- */

double BondFiberStretch::single(int type, double rsq, int /*i*/, int /*j*/, double &fforce)
{
  const double r = sqrt(rsq);
  const double strain = (r - l0[type]) / l0[type];
  // dE/dr = K_S strain / l0; a zero-length bond has no direction and gets no force
  fforce = (r > 0.0) ? -ks[type] * strain / (l0[type] * r) : 0.0;
  return 0.5 * ks[type] * strain * strain;
}

/* ---------------------------------------------------------------------- */

void *BondFiberStretch::extract(const char *str, int &dim)
{
  dim = 1;
  if (strcmp(str, "K_S") == 0) return (void *) ks;
  if (strcmp(str, "l0") == 0) return (void *) l0;
  return nullptr;
}

/* ----------------------------------------------------------------------
   each bond once: on the rank of its first atom when newton_bond is off
------------------------------------------------------------------------- */

void BondFiberStretch::add_hessian(FiberHessianSink &sink)
{
  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  int **bondlist = neighbor->bondlist;
  const int nlocal = atom->nlocal;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    const int node[2] = {bondlist[n][0], bondlist[n][1]};
    if (!force->newton_bond && node[0] >= nlocal) continue;
    const int type = bondlist[n][2];
    const double d[3] = {x[node[1]][0] - x[node[0]][0], x[node[1]][1] - x[node[0]][1],
                         x[node[1]][2] - x[node[0]][2]};
    double H[6][6];
    FiberHessian::stretch(d, ks[type], l0[type], H);
    sink.add(node, H);
  }
}
