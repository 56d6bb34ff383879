/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   Contact laws between two fiber segments, one small class per law, as pure
   functions of the contact geometry. The pair styles own the loop over
   segment pairs and the LAMMPS bookkeeping around them.
------------------------------------------------------------------------- */

#ifndef LMP_FIBER_CONTACT_LAWS_H
#define LMP_FIBER_CONTACT_LAWS_H

#include <cmath>

namespace FiberContact {

// Hertz repulsion of two cylinders: F_n = k_n delta^(3/2), E = 2/5 k_n delta^(5/2)
struct Hertz {
  double kn;

  double force(double delta) const { return kn * delta * std::sqrt(delta); }
  double energy(double delta, double fn) const { return 0.4 * fn * delta; }
};

/* Static friction: a zero-rest-length spring of stiffness k_t between two
   anchors fixed on the fibers. Its force acts on the anchors' separation
   perpendicular to the contact normal, so a rigid motion of the pair, which
   carries anchors and normal along, creates none. Coulomb: the spring holds
   while |F_t| <= gamma_S F_n. */
struct CoulombSpring {
  double kt, mu;

  // tangential force ft on the first fiber from anchor separation sep and
  // unit normal n; returns false if the spring breaks (ft is then zero)
  bool force(const double sep[3], const double n[3], double fn, double ft[3]) const
  {
    const double sn = sep[0] * n[0] + sep[1] * n[1] + sep[2] * n[2];
    double ft2 = 0.0;
    for (int d = 0; d < 3; d++) {
      ft[d] = -kt * (sep[d] - sn * n[d]);
      ft2 += ft[d] * ft[d];
    }
    if (ft2 <= mu * mu * fn * fn) return true;
    ft[0] = ft[1] = ft[2] = 0.0;
    return false;
  }
  double energy(const double ft[3]) const
  {
    return 0.5 * (ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]) / kt;
  }
};

}    // namespace FiberContact

#endif
