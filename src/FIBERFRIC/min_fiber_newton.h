/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef MINIMIZE_CLASS
// clang-format off
MinimizeStyle(fiber/newton,MinFiberNewton);
// clang-format on
#else

#ifndef LMP_MIN_FIBER_NEWTON_H
#define LMP_MIN_FIBER_NEWTON_H

#include "min.h"

#include <vector>

namespace LAMMPS_NS {

class FiberHessianTerms;

class MinFiberNewton : public Min {
 public:
  MinFiberNewton(class LAMMPS *);
  void init() override;
  void setup_style() override;
  void reset_vectors() override;
  int iterate(int) override;

 protected:
  std::vector<FiberHessianTerms *> terms;    // the force styles, each with its Hessian
  double lambda;                             // Levenberg-Marquardt shift, relative to mean diag H
  double nu;                                 // its growth factor after a rejected step
  double fdx, shift_dx2;                     // f.dx and lambda <diag H> |dx|^2 of the step
  double *x0;                                // positions before the trial step (fix_minimize)
  double *dx;                                // the Newton step of the owned atoms (fix_minimize)
  bigint nfactor;                            // factorisations in this minimization

  int newton_iterations(int);
  bool newton_step();
  int solve(const std::vector<double> &, const std::vector<double> &, std::vector<double> &);
  double force_norm();
  bool judge(double, double, double, bool);
  void trial(double);
  void restore();
};

}    // namespace LAMMPS_NS

#endif
#endif
