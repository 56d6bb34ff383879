/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// Bending at an inner fiber node: E = 1/2 K_B theta^2, theta the angle between
// the directions of the two segments (0 for a straight fiber).

#include "angle_fiber_bend.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fiber_geometry.h"
#include "fiber_hessian.h"
#include "fiber_rows.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "neighbor.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

AngleFiberBend::AngleFiberBend(LAMMPS *lmp) : Angle(lmp), kb(nullptr) {}

/* ---------------------------------------------------------------------- */

AngleFiberBend::~AngleFiberBend()
{
  if (allocated && !copymode) {
    memory->destroy(setflag);
    memory->destroy(kb);
  }
}

/* ---------------------------------------------------------------------- */

void AngleFiberBend::compute(int eflag, int vflag)
{
  double eangle = 0.0;
  ev_init(eflag, vflag);

  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  const FiberLammps::Rows f = FiberLammps::rows(atom->f);
  int **anglelist = neighbor->anglelist;
  const int nanglelist = neighbor->nanglelist;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;

  for (int n = 0; n < nanglelist; n++) {
    const int i1 = anglelist[n][0];
    const int i2 = anglelist[n][1];
    const int i3 = anglelist[n][2];
    const int type = anglelist[n][3];

    // segment directions a = x2 - x1 and b = x3 - x2
    const double a[3] = {x[i2][0] - x[i1][0], x[i2][1] - x[i1][1], x[i2][2] - x[i1][2]};
    const double b[3] = {x[i3][0] - x[i2][0], x[i3][1] - x[i2][1], x[i3][2] - x[i2][2]};
    double ga[3], gb[3];
    const double theta = FiberGeometry::bend_angle(a, b, ga, gb);
    if (theta < 0.0) zero_length(i1, i2, i3);

    // E = K_B theta^2/2 and a = x2 - x1, b = x3 - x2: f1 = K_B ga, f3 = -K_B gb
    double f1[3], f3[3];
    for (int d = 0; d < 3; d++) {
      f1[d] = kb[type] * ga[d];
      f3[d] = -kb[type] * gb[d];
    }
    if (eflag) eangle = 0.5 * kb[type] * theta * theta;

    if (newton_bond || i1 < nlocal)
      for (int d = 0; d < 3; d++) f[i1][d] += f1[d];
    if (newton_bond || i2 < nlocal)
      for (int d = 0; d < 3; d++) f[i2][d] -= f1[d] + f3[d];
    if (newton_bond || i3 < nlocal)
      for (int d = 0; d < 3; d++) f[i3][d] += f3[d];

    if (evflag)
      ev_tally(i1, i2, i3, nlocal, newton_bond, eangle, f1, f3, -a[0], -a[1], -a[2], b[0], b[1],
               b[2]);
  }
}

/* ---------------------------------------------------------------------- */

void AngleFiberBend::allocate()
{
  allocated = 1;
  const int n = atom->nangletypes;
  memory->create(kb, n + 1, "angle:kb");
  memory->create(setflag, n + 1, "angle:setflag");
  for (int i = 1; i <= n; i++) setflag[i] = 0;
}

/* ----------------------------------------------------------------------
   angle_coeff type K_B
------------------------------------------------------------------------- */

void AngleFiberBend::coeff(int narg, char **arg)
{
  if (narg != 2)
    error->all(FLERR, "Angle fiber/bend coefficients need 2 arguments (type K_B), got {}", narg);
  if (!allocated) allocate();

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nangletypes, ilo, ihi, error);
  const double kb_one = utils::numeric(FLERR, arg[1], false, lmp);
  if (kb_one <= 0.0) error->all(FLERR, "Angle fiber/bend K_B = {} must be > 0", kb_one);

  for (int i = ilo; i <= ihi; i++) {
    kb[i] = kb_one;
    setflag[i] = 1;
  }
}

/* ----------------------------------------------------------------------
   LAMMPS measures the angle at the middle atom: a straight fiber is pi
------------------------------------------------------------------------- */

double AngleFiberBend::equilibrium_angle(int /*i*/)
{
  return MathConst::MY_PI;
}

/* ---------------------------------------------------------------------- */

void AngleFiberBend::write_restart(FILE *fp)
{
  fwrite(&kb[1], sizeof(double), atom->nangletypes, fp);
}

/* ---------------------------------------------------------------------- */

void AngleFiberBend::read_restart(FILE *fp)
{
  allocate();
  const int n = atom->nangletypes;
  if (comm->me == 0) utils::sfread(FLERR, &kb[1], sizeof(double), n, fp, nullptr, error);
  MPI_Bcast(&kb[1], n, MPI_DOUBLE, 0, world);
  for (int i = 1; i <= n; i++) setflag[i] = 1;
}

/* ---------------------------------------------------------------------- */

void AngleFiberBend::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nangletypes; i++) fprintf(fp, "%d %.15g\n", i, kb[i]);
}

/* ---------------------------------------------------------------------- */

double AngleFiberBend::single(int type, int i1, int i2, int i3)
{
  double **x = atom->x;
  double a[3] = {x[i2][0] - x[i1][0], x[i2][1] - x[i1][1], x[i2][2] - x[i1][2]};
  double b[3] = {x[i3][0] - x[i2][0], x[i3][1] - x[i2][1], x[i3][2] - x[i2][2]};
  domain->minimum_image(a);
  domain->minimum_image(b);
  double ga[3], gb[3];
  const double theta = FiberGeometry::bend_angle(a, b, ga, gb);
  if (theta < 0.0) zero_length(i1, i2, i3);
  return 0.5 * kb[type] * theta * theta;
}

/* ----------------------------------------------------------------------
   a bend angle needs two segments of nonzero length
------------------------------------------------------------------------- */

void AngleFiberBend::zero_length(int i1, int i2, int i3)
{
  error->one(FLERR,
             "Angle fiber/bend: zero-length segment in angle {} {} {} (two consecutive nodes "
             "of a fiber at one place)",
             atom->tag[i1], atom->tag[i2], atom->tag[i3]);
}

/* ----------------------------------------------------------------------
   each angle once: on the rank of its middle atom when newton_bond is off
------------------------------------------------------------------------- */

void AngleFiberBend::add_hessian(FiberHessianSink &sink)
{
  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  int **anglelist = neighbor->anglelist;
  const int nlocal = atom->nlocal;
  for (int n = 0; n < neighbor->nanglelist; n++) {
    const int node[3] = {anglelist[n][0], anglelist[n][1], anglelist[n][2]};
    if (!force->newton_bond && node[1] >= nlocal) continue;
    const double a[3] = {x[node[1]][0] - x[node[0]][0], x[node[1]][1] - x[node[0]][1],
                         x[node[1]][2] - x[node[0]][2]};
    const double b[3] = {x[node[2]][0] - x[node[1]][0], x[node[2]][1] - x[node[1]][1],
                         x[node[2]][2] - x[node[1]][2]};
    double H[9][9];
    FiberHessian::bend(a, b, kb[anglelist[n][3]], H);
    sink.add(node, H);
  }
}
