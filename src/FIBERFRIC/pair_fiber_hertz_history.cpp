/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// fiber/hertz with static (Coulomb) friction: each contact holds a spring
// between anchors fixed on the two segments, kept in fix neigh/history.

#include "pair_fiber_hertz_history.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fiber_compat.h"
#include "fiber_contact_laws.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using FiberContact::Contact;
using FiberContact::Spring;

// one fixed ID, as pair granular has, so that read_restart finds the springs
// whatever pair styles the writing run made before
static constexpr char HISTORY_ID[] = "NEIGH_HISTORY_FIBER";

// default k_t: secant normal stiffness F_n/delta of the Hertz law at 1% overlap
static constexpr double KT_OVERLAP = 0.01;

/* ---------------------------------------------------------------------- */

PairFiberHertzHistory::PairFiberHertzHistory(LAMMPS *lmp) :
    PairFiberHertz(lmp), mu(nullptr), kt_set(nullptr), kt(nullptr), fix_dummy(nullptr), nstick(0),
    nbreak(0), nbreak_total(0.0), espring(0.0)
{
  use_history = 1;
  nondefault_history_transfer = 1;
  // a contact's partners are kept at every neighbor rebuild, touching or not
  beyond_contact = 1;

  delete[] pvector;
  nextra = 5;
  pvector = new double[nextra];
  for (int k = 0; k < nextra; k++) pvector[k] = 0.0;

  // placeholder for fix neigh/history so that fixes keep the input's order
  fix_dummy = modify->add_fix(std::string(HISTORY_ID) + "_DUMMY all DUMMY");
}

/* ---------------------------------------------------------------------- */

PairFiberHertzHistory::~PairFiberHertzHistory()
{
  if (copymode) return;
  modify->delete_fix(fix_history ? HISTORY_ID : std::string(HISTORY_ID) + "_DUMMY");
  if (allocated) {
    memory->destroy(mu);
    memory->destroy(kt_set);
    memory->destroy(kt);
  }
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::compute(int eflag, int vflag)
{
  nstick = nbreak = 0;
  espring = 0.0;
  PairFiberHertz::compute(eflag, vflag);
  nbreak_total += nbreak;
  pvector[1] = nstick;
  pvector[2] = nbreak;
  pvector[3] = nbreak_total;
  pvector[4] = espring;
}

/* ----------------------------------------------------------------------
   the spring of a touching segment pair: made at the contact points, then
   pulled by the separation of its anchors until Coulomb breaks it
------------------------------------------------------------------------- */

int PairFiberHertzHistory::tangential(Spring &spring, const Contact &k,
                                      const FiberContact::Model &m, double fn, double &ftmag)
{
  ftmag = 0.0;
  if (!m.frictional()) return 0;
  if (spring.stick == 0.0) {
    // new spring at the contact points: no tangential force yet
    spring = {1.0, k.c.s, k.c.t};
    nstick++;
    return 1;
  }

  // the anchors are material points of the two segments
  const Contact anchors = FiberContact::segment_contact(k.node[0], k.node[1], k.node[2], k.node[3],
                                                        {spring.s0, spring.t0, 0.0, {}}, k.delta);
  double **x = atom->x;
  const double *a0 = x[k.node[0]], *a1 = x[k.node[1]], *b0 = x[k.node[2]], *b1 = x[k.node[3]];
  double sep[3];
  for (int d = 0; d < 3; d++)
    sep[d] = (a0[d] + spring.s0 * (a1[d] - a0[d])) - (b0[d] + spring.t0 * (b1[d] - b0[d]));
  double ft[3];
  if (!m.spring.force(sep, k.c.n, fn, ft)) {
    spring = Spring{};
    nbreak++;
    return 0;
  }

  double **f = atom->f;
  for (int n = 0; n < 4; n++)
    for (int d = 0; d < 3; d++) f[anchors.node[n]][d] += anchors.w[n] * ft[d];
  nstick++;
  espring += m.spring.energy(ft);
  ftmag = sqrt(FiberGeometry::dot(ft, ft));
  if (evflag) tally(anchors, 0.0, ft, sep);
  return 1;
}

/* ----------------------------------------------------------------------
   history of pair (i,j) seen from j: segment slots and anchors swapped
------------------------------------------------------------------------- */

#if FIBERFRIC_TYPED_HISTORY_TRANSFER
void PairFiberHertzHistory::transfer_history(double *source, double *target, int, int)
#else
void PairFiberHertzHistory::transfer_history(double *source, double *target)
#endif
{
  const Spring *from = springs(source, 0);
  Spring *to = springs(target, 0);
  for (int ri = 0; ri < 2; ri++)
    for (int rj = 0; rj < 2; rj++) to[2 * rj + ri] = from[2 * ri + rj].swapped();
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::allocate()
{
  PairFiberHertz::allocate();
  const int n = atom->ntypes;
  memory->create(mu, n + 1, n + 1, "pair:mu");
  memory->create(kt_set, n + 1, n + 1, "pair:kt_set");
  memory->create(kt, n + 1, n + 1, "pair:kt");
}

/* ----------------------------------------------------------------------
   pair_coeff I J D k_n gamma_S [k_t]
------------------------------------------------------------------------- */

void PairFiberHertzHistory::coeff(int narg, char **arg)
{
  if (narg != 5 && narg != 6)
    error->all(FLERR,
               "Pair fiber/hertz/history coefficients need 5 or 6 arguments "
               "(I J D k_n gamma_S [k_t]), got {}",
               narg);
  const double mu_one = utils::numeric(FLERR, arg[4], false, lmp);
  const double kt_one = narg == 6 ? utils::numeric(FLERR, arg[5], false, lmp) : 0.0;
  if (mu_one < 0.0)
    error->all(FLERR, "Pair fiber/hertz/history: gamma_S = {} must be >= 0", mu_one);
  if (narg == 6 && kt_one <= 0.0)
    error->all(FLERR, "Pair fiber/hertz/history: k_t = {} must be > 0", kt_one);

  PairFiberHertz::coeff(4, arg);
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      mu[i][j] = mu_one;
      kt_set[i][j] = kt_one;
    }
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::init_style()
{
  if (!force->newton_pair)
    error->all(FLERR,
               "Pair style fiber/hertz/history needs newton_pair on: fix neigh/history keeps "
               "the contact springs of newton-on pairs");
  PairFiberHertz::init_style();

  // on first init, fix neigh/history replaces the placeholder
  const std::string id = HISTORY_ID;
  if (!fix_history) {
    fix_history = dynamic_cast<FixNeighHistory *>(modify->replace_fix(
        id + "_DUMMY", id + " all NEIGH_HISTORY " + std::to_string(SIZE_HISTORY), 1));
    fix_history->pair = this;
  }
  fix_history = dynamic_cast<FixNeighHistory *>(FiberLammps::fix_by_id(modify, id));
  if (!fix_history) error->all(FLERR, "Pair fiber/hertz/history: could not find fix {}", id);
}

/* ---------------------------------------------------------------------- */

double PairFiberHertzHistory::init_one(int i, int j)
{
  const double cut = PairFiberHertz::init_one(i, j);
  if (setflag[i][j] == 0) {
    mu[i][j] = sqrt(mu[i][i] * mu[j][j]);
    kt_set[i][j] = sqrt(kt_set[i][i] * kt_set[j][j]);
  }
  kt[i][j] = kt_set[i][j] > 0.0 ? kt_set[i][j] : kn[i][j] * sqrt(KT_OVERLAP * diam[i][j]);
  mu[j][i] = mu[i][j];
  kt_set[j][i] = kt_set[i][j];
  kt[j][i] = kt[i][j];
  model[i][j].spring = model[j][i].spring = {kt[i][j], mu[i][j]};
  return cut;
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::write_restart(FILE *fp)
{
  PairFiberHertz::write_restart(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j]) {
        fwrite(&mu[i][j], sizeof(double), 1, fp);
        fwrite(&kt_set[i][j], sizeof(double), 1, fp);
      }
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::read_restart(FILE *fp)
{
  PairFiberHertz::read_restart(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j]) {
        if (comm->me == 0) {
          utils::sfread(FLERR, &mu[i][j], sizeof(double), 1, fp, nullptr, error);
          utils::sfread(FLERR, &kt_set[i][j], sizeof(double), 1, fp, nullptr, error);
        }
        MPI_Bcast(&mu[i][j], 1, MPI_DOUBLE, 0, world);
        MPI_Bcast(&kt_set[i][j], 1, MPI_DOUBLE, 0, world);
      }
}

/* ----------------------------------------------------------------------
   per type pair also "gamma" (gamma_S) and "kt" (in use); this rank's
   sticking springs of the last force evaluation: "nstick" (an int)
------------------------------------------------------------------------- */

void *PairFiberHertzHistory::extract(const char *str, int &dim)
{
  dim = 2;
  if (strcmp(str, "gamma") == 0) return (void *) mu;
  if (strcmp(str, "kt") == 0) return (void *) kt;
  dim = 0;
  if (strcmp(str, "nstick") == 0) return (void *) &nstick;
  return PairFiberHertz::extract(str, dim);
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) {
    fprintf(fp, "%d %.15g %.15g %.15g", i, diam[i][i], kn[i][i], mu[i][i]);
    if (kt_set[i][i] > 0.0) fprintf(fp, " %.15g", kt_set[i][i]);
    fprintf(fp, "\n");
  }
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      fprintf(fp, "%d %d %.15g %.15g %.15g %.15g\n", i, j, diam[i][j], kn[i][j], mu[i][j],
              kt[i][j]);
}
