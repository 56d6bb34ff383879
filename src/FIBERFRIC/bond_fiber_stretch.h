/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(fiber/stretch,BondFiberStretch);
// clang-format on
#else

#ifndef LMP_BOND_FIBER_STRETCH_H
#define LMP_BOND_FIBER_STRETCH_H

#include "bond.h"
#include "fiber_hessian_terms.h"

namespace LAMMPS_NS {

class BondFiberStretch : public Bond, public FiberHessianTerms {
 public:
  BondFiberStretch(class LAMMPS *);
  ~BondFiberStretch() override;
  void compute(int, int) override;
  void coeff(int, char **) override;
  double equilibrium_distance(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;
  void *extract(const char *, int &) override;
  void add_hessian(FiberHessianSink &) override;

 protected:
  double *ks, *l0;

  void allocate();
};

}    // namespace LAMMPS_NS

#endif
#endif
