/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// The contact network: one row per contact of the last force evaluation of
// pair fiber/hertz(/history), as that style recorded it.

#include "compute_fiber_contacts.h"

#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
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
  // the pair style may be gone already at shutdown
  if (force)
    if (PairFiberHertz *pair = PairFiberHertz::defined(lmp, nullptr, PairFiberHertz::ANY_STEP))
      pair->release_records(this);
  memory->destroy(array_local);
}

/* ---------------------------------------------------------------------- */

void ComputeFiberContacts::init()
{
  fiber_pair(PairFiberHertz::ANY_STEP)->request_records(this);
}

/* ----------------------------------------------------------------------
   the pair style, looked up at every use: it may have been replaced or
   removed since init()
------------------------------------------------------------------------- */

PairFiberHertz *ComputeFiberContacts::fiber_pair(int need)
{
  PairFiberHertz *pair = PairFiberHertz::defined(lmp, "Compute fiber/contacts", need);
  if (!pair)
    error->all(FLERR, "Compute fiber/contacts needs pair style fiber/hertz or fiber/hertz/history");
  return pair;
}

/* ---------------------------------------------------------------------- */

void ComputeFiberContacts::compute_local()
{
  invoked_local = update->ntimestep;
  const PairFiberHertz *pair = fiber_pair(PairFiberHertz::RECORDS);
  const int n = pair->nrecords();
  if (n > nmax) {
    nmax = n;
    memory->destroy(array_local);
    memory->create(array_local, nmax, PairFiberHertz::C_NVALUES, "fiber/contacts:array_local");
  }
  if (n) memcpy(&array_local[0][0], pair->contact_records(), sizeof(double) * n * size_local_cols);
  size_local_rows = n;
}

/* ----------------------------------------------------------------------
   Readers of local values take the rows of the compute's last invocation
   when it is marked invoked at this step: LAMMPS 4 Feb 2025's dump local
   by invoked_flag (set by a dump of the run just done), 29 Sep 2021's dump
   local and write_dump between runs by invoked_local == ntimestep (they
   never invoke the compute there). Neither knows that the pair style that
   recorded the rows was replaced since: unmarked, the compute is invoked
   again (and names the missing pair style) or, where LAMMPS does not
   invoke it, LAMMPS stops ("Compute used in dump between runs is not
   current"); no rows of a pair style that is gone are read.
------------------------------------------------------------------------- */

void ComputeFiberContacts::records_gone(Modify *modify)
{
  for (int i = 0; i < modify->ncompute; i++) {
    auto *c = dynamic_cast<ComputeFiberContacts *>(modify->compute[i]);
    if (!c) continue;
    c->invoked_local = -1;
    c->invoked_flag &= ~Compute::INVOKED_LOCAL;
    c->size_local_rows = 0;
  }
}

/* ---------------------------------------------------------------------- */

double ComputeFiberContacts::memory_usage()
{
  return (double) nmax * size_local_cols * sizeof(double);
}
