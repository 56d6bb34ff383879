/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef ANGLE_CLASS
// clang-format off
AngleStyle(fiber/bend,AngleFiberBend);
// clang-format on
#else

#ifndef LMP_ANGLE_FIBER_BEND_H
#define LMP_ANGLE_FIBER_BEND_H

#include "angle.h"
#include "fiber_hessian_terms.h"

namespace LAMMPS_NS {

class AngleFiberBend : public Angle, public FiberHessianTerms {
 public:
  AngleFiberBend(class LAMMPS *);
  ~AngleFiberBend() override;
  void compute(int, int) override;
  void coeff(int, char **) override;
  double equilibrium_angle(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  double single(int, int, int, int) override;
  void add_hessian(FiberHessianSink &) override;

 protected:
  double *kb;

  void allocate();
  void zero_length(int, int, int);
};

}    // namespace LAMMPS_NS

#endif
#endif
