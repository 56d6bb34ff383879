/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   Test helper shared by the friction tests: an independent check of the
   Coulomb bound of every spring after every force evaluation.
------------------------------------------------------------------------- */

#ifndef FIBERFRIC_TEST_COULOMB_CHECK_H
#define FIBERFRIC_TEST_COULOMB_CHECK_H

#include "atom.h"
#include "domain.h"
#include "fiber_geometry.h"
#include "fix_fiber_springs.h"
#include "force.h"
#include "lammps.h"
#include "pair_fiber_hertz_history.h"

#include <algorithm>
#include <cmath>

namespace FiberTest {

/* test-only view of the pair style's protected state. The members are read
   through pointers to members formed in a derived class, so that no object
   is cast to a class it is not. */
struct PairView {
  double **diam, **kn, **kt, **gamma;
  LAMMPS_NS::FixFiberSprings *springs;
  LAMMPS_NS::tagint (*partner_tag)[2];
  int (*partner)[2];
  LAMMPS_NS::PairFiberHertzHistory *pair;
};

struct PairPeek : public LAMMPS_NS::PairFiberHertzHistory {
  static PairView view(LAMMPS_NS::Pair *base)
  {
    auto *p = dynamic_cast<LAMMPS_NS::PairFiberHertzHistory *>(base);
    return {p->*&PairPeek::diam,    p->*&PairPeek::kn,
            p->*&PairPeek::kt,      p->*&PairPeek::gamma,
            p->*&PairPeek::springs, p->*&PairPeek::partner_tag,
            p->*&PairPeek::partner, p};
  }
};

/* independent check of the Coulomb bound on every spring after every force
   evaluation (fix external pf/callback runs after the pair's compute):
   recomputes F_n and F_t of each spring alive in that evaluation from its
   anchors and the current positions, for each overlapping pair of the anchor
   segments and their neighbours across a joint; the bound must hold for one
   of them */
struct CoulombCheck {
  LAMMPS_NS::LAMMPS *lmp;
  long nevals = 0, nsprings = 0, nviolations = 0, nnocontact = 0, nnonfinite = 0;
  double max_ratio = 0.0;    // max |F_t| / (gamma_S F_n)
};

// the segment (n0,n1) and its neighbours across a joint, as local node pairs
inline int segments_at(const PairView &v, const LAMMPS_NS::tagint *tag, int n0, int n1,
                       int out[3][2])
{
  const LAMMPS_NS::tagint t0 = tag[n0], t1 = tag[n1];
  int n = 0;
  out[n][0] = n0;
  out[n++][1] = n1;
  for (int k = 0; k < 2; k++) {
    if (v.partner_tag[n0][k] && v.partner_tag[n0][k] != t1 && v.partner[n0][k] >= 0) {
      out[n][0] = v.partner[n0][k];
      out[n++][1] = n0;
    }
    if (v.partner_tag[n1][k] && v.partner_tag[n1][k] != t0 && v.partner[n1][k] >= 0) {
      out[n][0] = n1;
      out[n++][1] = v.partner[n1][k];
    }
  }
  return n;
}

inline void coulomb_callback(void *ptr, LAMMPS_NS::bigint, int nlocal, LAMMPS_NS::tagint *,
                             double **, double **fext)
{
  auto *chk = (CoulombCheck *) ptr;
  LAMMPS_NS::LAMMPS *lmp = chk->lmp;
  for (int i = 0; i < nlocal; i++) fext[i][0] = fext[i][1] = fext[i][2] = 0.0;
  const PairView v = PairPeek::view(lmp->force->pair);
  double **x = lmp->atom->x, **f = lmp->atom->f;
  const int *type = lmp->atom->type;
  chk->nevals++;
  for (int i = 0; i < nlocal; i++)
    for (int d = 0; d < 3; d++)
      if (!std::isfinite(f[i][d]) || !std::isfinite(x[i][d])) chk->nnonfinite++;
  if (!v.springs) return;
  for (const FiberContact::Spring &s : v.springs->held()) {
    const int a0 = lmp->atom->map(s.a0);
    const int a1 = lmp->domain->closest_image(a0, lmp->atom->map(s.a1));
    const int b0 = lmp->domain->closest_image(a0, lmp->atom->map(s.b0));
    const int b1 = lmp->domain->closest_image(b0, lmp->atom->map(s.b1));
    const int it = type[a0], jt = type[b0];
    int sa[3][2], sb[3][2];
    const int na = segments_at(v, lmp->atom->tag, a0, a1, sa);
    const int nb = segments_at(v, lmp->atom->tag, b0, b1, sb);
    // the smallest ratio over the overlapping pairs there: near a joint two
    // contacts may share the region, and the spring belongs to one of them
    double ratio = HUGE_VAL;
    for (int p = 0; p < na; p++)
      for (int q = 0; q < nb; q++) {
        const auto c =
            FiberGeometry::segment_closest(x[sa[p][0]], x[sa[p][1]], x[sb[q][0]], x[sb[q][1]]);
        const double delta = v.diam[it][jt] - c.dist;
        if (delta <= 0.0) continue;
        const double fn = v.kn[it][jt] * std::pow(delta, 1.5);
        double sep[3], sn = 0.0, ft2 = 0.0;
        for (int d = 0; d < 3; d++) {
          sep[d] =
              (x[a0][d] + s.s0 * (x[a1][d] - x[a0][d])) - (x[b0][d] + s.t0 * (x[b1][d] - x[b0][d]));
          sn += sep[d] * c.n[d];
        }
        for (int d = 0; d < 3; d++) ft2 += std::pow(v.kt[it][jt] * (sep[d] - sn * c.n[d]), 2);
        ratio = std::min(ratio, std::sqrt(ft2) / (v.gamma[it][jt] * fn));
      }
    if (ratio == HUGE_VAL) {
      chk->nnocontact++;
      continue;
    }
    chk->nsprings++;
    chk->max_ratio = std::max(chk->max_ratio, ratio);
    if (ratio > 1.0 + 1e-12) chk->nviolations++;
  }
}

}    // namespace FiberTest

#endif
