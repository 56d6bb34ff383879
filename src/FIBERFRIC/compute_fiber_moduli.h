/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(fiber/moduli,ComputeFiberModuli);
// clang-format on
#else

#ifndef LMP_COMPUTE_FIBER_MODULI_H
#define LMP_COMPUTE_FIBER_MODULI_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class FiberHessianTerms;

class ComputeFiberModuli : public Compute {
 public:
  ComputeFiberModuli(class LAMMPS *, int, char **);
  ~ComputeFiberModuli() override;
  void init() override;
  void compute_vector() override;

 protected:
  double shift;                              // sigma of (H + sigma <diag H> I), relative
  double tolerance;                          // CG residual, relative to |H u|
  std::vector<FiberHessianTerms *> terms;    // the force styles, each with its Hessian
  double virial_trace();
};

}    // namespace LAMMPS_NS

#endif
#endif
