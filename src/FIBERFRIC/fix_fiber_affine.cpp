/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// Rigid affine moves of whole fibers. The box changes with "remap x"
// (change_box, fix deform), which maps every node affinely and so strains the
// fibers; at the next setup or step this fix undoes the strain of each fiber:
// its shape is restored exactly and rotated so that its end-to-end direction
// is the affine image of the old one, about its (already affine) centre.

#include "fix_fiber_affine.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fiber_geometry.h"
#include "group.h"
#include "memory.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
namespace FG = FiberGeometry;

static constexpr int NSUM = 7;      // per fiber: sum of nodes (3), end-to-end (3), node count
static constexpr int NMOVE = 15;    // per fiber: target centre (3), M (9), centre (3)

/* ---------------------------------------------------------------------- */

FixFiberAffine::FixFiberAffine(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), mode(AFFINE), nmoves(0), maxmol(0), end_lo(nullptr), end_hi(nullptr),
    sums(nullptr), sums_all(nullptr), moves(nullptr)
{
  if (!atom->molecule_flag)
    error->all(FLERR,
               "Fix fiber/affine needs molecule IDs (one per fiber): use an atom style with them");
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "mode") == 0) {
      if (iarg + 2 > narg)
        error->all(FLERR, "Fix fiber/affine: mode needs a value (affine or fixed)");
      mode = parse_mode(arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "Fix fiber/affine: unknown keyword {} (allowed: mode)", arg[iarg]);
  }
  scalar_flag = 1;
  extscalar = 0;
  global_freq = 1;

  // the cell the fibers are in now: a box change before the first run counts
  memcpy(h0, domain->h, sizeof(h0));
  memcpy(lo0, domain->boxlo, sizeof(lo0));
}

/* ---------------------------------------------------------------------- */

FixFiberAffine::~FixFiberAffine()
{
  memory->destroy(end_lo);
  memory->destroy(end_hi);
  memory->destroy(sums);
  memory->destroy(sums_all);
  memory->destroy(moves);
}

/* ---------------------------------------------------------------------- */

int FixFiberAffine::setmask()
{
  return PRE_EXCHANGE | MIN_PRE_EXCHANGE | POST_INTEGRATE;
}

/* ---------------------------------------------------------------------- */

int FixFiberAffine::parse_mode(const char *word)
{
  if (strcmp(word, "affine") == 0) return AFFINE;
  if (strcmp(word, "fixed") == 0) return FIXED;
  error->all(FLERR, "Fix fiber/affine: mode {} is not affine or fixed", word);
  return AFFINE;
}

/* ----------------------------------------------------------------------
   fix_modify ID mode affine|fixed switches between protocol phases
------------------------------------------------------------------------- */

int FixFiberAffine::modify_param(int narg, char **arg)
{
  if (strcmp(arg[0], "mode") != 0) return 0;
  if (narg < 2) error->all(FLERR, "Fix_modify fiber/affine: mode needs a value (affine or fixed)");
  mode = parse_mode(arg[1]);
  return 2;
}

/* ---------------------------------------------------------------------- */

void FixFiberAffine::init()
{
  setup_fibers();
}

/* ----------------------------------------------------------------------
   per-fiber tables: every fiber must be whole in the group, and its two
   chain ends (atoms with one bond partner) are found once
------------------------------------------------------------------------- */

void FixFiberAffine::setup_fibers()
{
  const int nlocal = atom->nlocal;
  const tagint *molecule = atom->molecule;
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  int **nspecial = atom->nspecial;

  tagint mymax = 0;
  int nomol = 0;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) {
      mymax = MAX(mymax, molecule[i]);
      if (molecule[i] <= 0) nomol = 1;
    }
  int anynomol;
  MPI_Allreduce(&nomol, &anynomol, 1, MPI_INT, MPI_MAX, world);
  if (anynomol)
    error->all(FLERR, "Fix fiber/affine: group {} has atoms without a molecule ID (fiber)",
               group->names[igroup]);
  MPI_Allreduce(&mymax, &maxmol, 1, MPI_LMP_TAGINT, MPI_MAX, world);

  memory->destroy(end_lo);
  memory->destroy(end_hi);
  memory->destroy(sums);
  memory->destroy(sums_all);
  memory->destroy(moves);
  memory->create(end_lo, maxmol + 1, "fiber/affine:end_lo");
  memory->create(end_hi, maxmol + 1, "fiber/affine:end_hi");
  memory->create(sums, NSUM * (maxmol + 1), "fiber/affine:sums");
  memory->create(sums_all, NSUM * (maxmol + 1), "fiber/affine:sums_all");
  memory->create(moves, NMOVE * (maxmol + 1), "fiber/affine:moves");

  // atoms per fiber inside and outside the group
  int *count, *count_all;
  memory->create(count, 2 * (maxmol + 1), "fiber/affine:count");
  memory->create(count_all, 2 * (maxmol + 1), "fiber/affine:count_all");
  for (tagint m = 0; m <= 2 * maxmol + 1; m++) count[m] = 0;
  tagint *lo, *hi;
  memory->create(lo, maxmol + 1, "fiber/affine:lo");
  memory->create(hi, maxmol + 1, "fiber/affine:hi");
  for (tagint m = 0; m <= maxmol; m++) {
    lo[m] = MAXTAGINT;
    hi[m] = 0;
  }
  const int bonded = atom->molecular == Atom::MOLECULAR;
  for (int i = 0; i < nlocal; i++) {
    const tagint m = molecule[i];
    if (m <= 0 || m > maxmol) continue;
    count[2 * m + ((mask[i] & groupbit) ? 0 : 1)]++;
    if ((mask[i] & groupbit) && bonded && nspecial[i][0] <= 1) {
      lo[m] = MIN(lo[m], tag[i]);
      hi[m] = MAX(hi[m], tag[i]);
    }
  }
  MPI_Allreduce(count, count_all, 2 * (maxmol + 1), MPI_INT, MPI_SUM, world);
  MPI_Allreduce(lo, end_lo, maxmol + 1, MPI_LMP_TAGINT, MPI_MIN, world);
  MPI_Allreduce(hi, end_hi, maxmol + 1, MPI_LMP_TAGINT, MPI_MAX, world);
  tagint split = 0;
  for (tagint m = 1; m <= maxmol && !split; m++)
    if (count_all[2 * m] > 0 && count_all[2 * m + 1] > 0) split = m;
  memory->destroy(count);
  memory->destroy(count_all);
  memory->destroy(lo);
  memory->destroy(hi);
  if (split)
    error->all(FLERR, "Fix fiber/affine: fiber (molecule) {} is only partly in group {}", split,
               group->names[igroup]);
}

/* ---------------------------------------------------------------------- */

void FixFiberAffine::setup_pre_exchange()
{
  check_box();
}

void FixFiberAffine::pre_exchange()
{
  check_box();
}

void FixFiberAffine::min_pre_exchange()
{
  check_box();
}

void FixFiberAffine::post_integrate()
{
  check_box();
}

/* ----------------------------------------------------------------------
   move the fibers if the cell changed since the last call
------------------------------------------------------------------------- */

void FixFiberAffine::check_box()
{
  if (memcmp(h0, domain->h, sizeof(h0)) == 0 && memcmp(lo0, domain->boxlo, sizeof(lo0)) == 0)
    return;
  move_fibers();
  memcpy(h0, domain->h, sizeof(h0));
  memcpy(lo0, domain->boxlo, sizeof(lo0));
}

/* ----------------------------------------------------------------------
   The nodes were mapped with the cell, u' = lo' + A (u - lo). Per fiber, from
   the mapped centre c' and end-to-end vector e': old shape u - c = A^-1
   (u' - c'); new nodes c' + R A^-1 (u' - c') with R turning A^-1 e' into e'
   (mode affine), or c + A^-1 (u' - c') with c the old centre (mode fixed).
------------------------------------------------------------------------- */

void FixFiberAffine::move_fibers()
{
  double Ai[3][3];
  FG::inverse_cell_strain(h0, domain->h, Ai);

  double **x = atom->x;
  const imageint *image = atom->image;
  const tagint *molecule = atom->molecule;
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  const int n = NSUM * (maxmol + 1);
  for (int k = 0; k < n; k++) sums[k] = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double u[3];
    domain->unmap(x[i], image[i], u);
    double *s = &sums[NSUM * molecule[i]];
    for (int d = 0; d < 3; d++) s[d] += u[d];
    if (tag[i] == end_hi[molecule[i]])
      for (int d = 0; d < 3; d++) s[3 + d] += u[d];
    else if (tag[i] == end_lo[molecule[i]])
      for (int d = 0; d < 3; d++) s[3 + d] -= u[d];
    s[6] += 1.0;
  }
  MPI_Allreduce(sums, sums_all, n, MPI_DOUBLE, MPI_SUM, world);

  // per fiber, once: target centre t and linear part M of u -> t + M (u - c')
  for (tagint m = 1; m <= maxmol; m++) {
    const double *s = &sums_all[NSUM * m];
    if (s[6] == 0.0) continue;
    const double c[3] = {s[0] / s[6], s[1] / s[6], s[2] / s[6]};
    double *t = &moves[NMOVE * m];
    double(*M)[3] = (double(*)[3]) & t[3];
    if (mode == AFFINE) {
      double eold[3], R[3][3];
      FG::matvec(Ai, &s[3], eold);
      FG::rotation_between(eold, &s[3], R);
      FG::matmul(R, Ai, M);
      for (int d = 0; d < 3; d++) t[d] = c[d];
    } else {
      memcpy(M, Ai, sizeof(Ai));
      const double rel[3] = {c[0] - domain->boxlo[0], c[1] - domain->boxlo[1],
                             c[2] - domain->boxlo[2]};
      FG::matvec(Ai, rel, t);
      for (int d = 0; d < 3; d++) t[d] += lo0[d];
    }
    // the centre itself, for the nodes' offsets below
    for (int d = 0; d < 3; d++) t[12 + d] = c[d];
  }

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double *t = &moves[NMOVE * molecule[i]];
    const double(*M)[3] = (const double(*)[3]) & t[3];
    double u[3], r[3], rn[3];
    domain->unmap(x[i], image[i], u);
    for (int d = 0; d < 3; d++) r[d] = u[d] - t[12 + d];
    FG::matvec(M, r, rn);
    // same image flags, new unwrapped position t + M r
    for (int d = 0; d < 3; d++) x[i][d] += t[d] + rn[d] - u[d];
  }
  nmoves++;
}

/* ---------------------------------------------------------------------- */

double FixFiberAffine::compute_scalar()
{
  return nmoves;
}

/* ---------------------------------------------------------------------- */

double FixFiberAffine::memory_usage()
{
  return (double) (maxmol + 1) * (2 * sizeof(tagint) + (2 * NSUM + NMOVE) * sizeof(double));
}
