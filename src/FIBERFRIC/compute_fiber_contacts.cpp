/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// The contact network: one row per contact of the last force evaluation of
// pair fiber/hertz(/history), as that style recorded it.

#include "compute_fiber_contacts.h"

#include "error.h"
#include "memory.h"
#include "pair.h"
#include "pair_fiber_hertz.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeFiberContacts::ComputeFiberContacts(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0)
{
  if (narg != 3) error->all(FLERR, "Compute fiber/contacts takes no arguments");
  local_flag = 1;
  size_local_rows = 0;
  size_local_cols = PairFiberHertz::C_NVALUES;
  array_local = nullptr;
}

/* ---------------------------------------------------------------------- */

ComputeFiberContacts::~ComputeFiberContacts()
{
  // the pair style keeps recording (it may be gone already at shutdown)
  memory->destroy(array_local);
}

/* ---------------------------------------------------------------------- */

void ComputeFiberContacts::init()
{
  int dim;
  *(int *) fiber_pair(PairFiberHertz::ANY_STEP)->extract("keep_contacts", dim) = 1;
}

/* ----------------------------------------------------------------------
   the pair style, looked up at every use: it may have been replaced or
   removed since init()
------------------------------------------------------------------------- */

Pair *ComputeFiberContacts::fiber_pair(int need)
{
  Pair *pair = PairFiberHertz::defined(lmp, "Compute fiber/contacts", need);
  if (!pair)
    error->all(FLERR, "Compute fiber/contacts needs pair style fiber/hertz or fiber/hertz/history");
  return pair;
}

/* ---------------------------------------------------------------------- */

void ComputeFiberContacts::compute_local()
{
  invoked_local = update->ntimestep;
  Pair *pair = fiber_pair(PairFiberHertz::RECORDS);
  int dim;
  const int n = *(int *) pair->extract("nrecord", dim);
  const auto *rows = (const double *) pair->extract("records", dim);
  if (n > nmax) {
    nmax = n;
    memory->destroy(array_local);
    memory->create(array_local, nmax, PairFiberHertz::C_NVALUES, "fiber/contacts:array_local");
  }
  if (n) memcpy(&array_local[0][0], rows, sizeof(double) * n * size_local_cols);
  size_local_rows = n;
}

/* ---------------------------------------------------------------------- */

double ComputeFiberContacts::memory_usage()
{
  return (double) nmax * size_local_cols * sizeof(double);
}
