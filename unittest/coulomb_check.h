/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   Test helper shared by the friction tests: an independent check of the
   Coulomb bound of every spring after every force evaluation.
------------------------------------------------------------------------- */

#ifndef FIBERFRIC_TEST_COULOMB_CHECK_H
#define FIBERFRIC_TEST_COULOMB_CHECK_H

#include "atom.h"
#include "fiber_geometry.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "lammps.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_fiber_hertz_history.h"

#include <algorithm>
#include <cmath>

namespace FiberTest {

/* test-only view of the pair style's protected state. The members are read
   through pointers to members formed in a derived class, so that no object
   is cast to a class it is not. */
struct PairView {
  double **diam, **kn, **kt, **mu;
  LAMMPS_NS::FixNeighHistory *fix_history;
  LAMMPS_NS::tagint (*partner_tag)[2];
  int (*partner)[2];
  LAMMPS_NS::PairFiberHertzHistory *pair;
  int (LAMMPS_NS::PairFiberHertz::*slot_of)(int, int, int, int) const;
  int slot_index(int i, int k, int j, int l) const { return (pair->*slot_of)(i, k, j, l); }
};

struct PairPeek : public LAMMPS_NS::PairFiberHertzHistory {
  static PairView view(LAMMPS_NS::Pair *base)
  {
    auto *p = dynamic_cast<LAMMPS_NS::PairFiberHertzHistory *>(base);
    return {p->*&PairPeek::diam,        p->*&PairPeek::kn,          p->*&PairPeek::kt,
            p->*&PairPeek::mu,          p->*&PairPeek::fix_history, p->*&PairPeek::partner_tag,
            p->*&PairPeek::partner,     p,                          &PairPeek::slot_index};
  }
};

/* independent check of the Coulomb bound on every spring after every force
   evaluation (fix external pf/callback runs after the pair's compute):
   recomputes F_n and F_t of each sticking slot from the anchors in fix
   neigh/history and the current positions */
struct CoulombCheck {
  LAMMPS_NS::LAMMPS *lmp;
  long nevals = 0, nsprings = 0, nviolations = 0, nnocontact = 0, nnonfinite = 0;
  double max_ratio = 0.0;    // max |F_t| / (gamma_S F_n)
};

inline void coulomb_callback(void *ptr, LAMMPS_NS::bigint, int nlocal, LAMMPS_NS::tagint *,
                             double **, double **fext)
{
  auto *chk = (CoulombCheck *) ptr;
  LAMMPS_NS::LAMMPS *lmp = chk->lmp;
  for (int i = 0; i < nlocal; i++) fext[i][0] = fext[i][1] = fext[i][2] = 0.0;
  const PairView view = PairPeek::view(lmp->force->pair);
  const PairView *pair = &view;
  LAMMPS_NS::FixNeighHistory *fh = pair->fix_history;
  LAMMPS_NS::NeighList *list = view.pair->list;
  double **x = lmp->atom->x, **f = lmp->atom->f;
  const LAMMPS_NS::tagint *tag = lmp->atom->tag;
  const int *type = lmp->atom->type;
  chk->nevals++;
  for (int i = 0; i < nlocal; i++)
    for (int d = 0; d < 3; d++)
      if (!std::isfinite(f[i][d]) || !std::isfinite(x[i][d])) chk->nnonfinite++;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      const double *hist = &fh->firstvalue[i][12 * jj];
      for (int ki = 0; ki < 2; ki++) {
        if (pair->partner_tag[i][ki] <= tag[i]) continue;
        for (int kj = 0; kj < 2; kj++) {
          if (pair->partner_tag[j][kj] <= tag[j]) continue;
          const double *slot = &hist[3 * pair->slot_index(i, ki, j, kj)];
          if (slot[0] == 0.0) continue;
          const int a0 = i, a1 = pair->partner[i][ki], b0 = j, b1 = pair->partner[j][kj];
          const auto c = FiberGeometry::segment_closest(x[a0], x[a1], x[b0], x[b1]);
          const int it = type[i], jt = type[j];
          const double delta = pair->diam[it][jt] - c.dist;
          if (delta <= 0.0) {
            chk->nnocontact++;
            continue;
          }
          const double fn = pair->kn[it][jt] * std::pow(delta, 1.5);
          double sep[3], sn = 0.0, ft2 = 0.0;
          for (int d = 0; d < 3; d++) {
            sep[d] = (x[a0][d] + slot[1] * (x[a1][d] - x[a0][d])) -
                (x[b0][d] + slot[2] * (x[b1][d] - x[b0][d]));
            sn += sep[d] * c.n[d];
          }
          for (int d = 0; d < 3; d++) ft2 += std::pow(pair->kt[it][jt] * (sep[d] - sn * c.n[d]), 2);
          const double ratio = std::sqrt(ft2) / (pair->mu[it][jt] * fn);
          chk->nsprings++;
          chk->max_ratio = std::max(chk->max_ratio, ratio);
          if (ratio > 1.0 + 1e-12) chk->nviolations++;
        }
      }
    }
  }
}

}    // namespace FiberTest

#endif
