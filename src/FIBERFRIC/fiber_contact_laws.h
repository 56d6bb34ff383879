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

}    // namespace FiberContact

#endif
