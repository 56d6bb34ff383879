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

#include <memory>
#include <vector>

namespace FiberPCG {
class BlockMatrix;
}

namespace LAMMPS_NS {

class FiberHessianTerms;

class MinFiberNewton : public Min {
 public:
  MinFiberNewton(class LAMMPS *);
  ~MinFiberNewton() override;
  void init() override;
  void setup_style() override;
  void reset_vectors() override;
  int iterate(int) override;
  int modify_param(int, char **) override;

 protected:
  // the quadratic models of a step p: of the energy (g.p, p.H p) and,
  // where H is not symmetric (held springs: no energy), of |g|^2 (g.Hp,
  // |Hp|^2), which then judges the step
  struct Model {
    double gp, pHp, gHp, Hp2;
  };
  static constexpr int NODE = 5;    // gathered per atom: ID, force, molecule ID

  std::vector<FiberHessianTerms *> terms;    // the force styles, each with its Hessian
  int maxcg;                                 // products with H per iteration at most
  int restart;                               // Krylov vectors of GMRES before a restart (0: maxcg)
  double lambda;                             // Levenberg-Marquardt shift, relative to mean diag H
  double nu;                                 // its growth factor after a rejected step
  double gprevious, eta_previous;            // |g| and the CG forcing term of the last solve
  double *x0;                                // positions before the trial step (fix_minimize)
  double *dx;                                // the step of the owned atoms (fix_minimize)
  bigint nproduct;                           // products with H in this minimization
  double tassemble, tsolve;                  // seconds in add_hessian and gather, and in solve
  bool frictional;                           // a style has springs (return mapping)
  bool held;                                 // and holds them within a solve
  bool symmetric;                            // H of this iteration is symmetric
  bigint nslip, npass;                       // slips, and iterations that had them
  bigint npiece, nresolve;                   // pieces changed at the bound, solves again
  double every;                              // seconds between progress lines (0: none)
  double tstart, tprogress;                  // wall time of the start and of the last line
  bool to_stdout;                            // progress lines also on standard output
  // kept from iteration to iteration: this rank's Hessian blocks and
  // nodes, all of them, the step, each node's fiber (from the molecule IDs
  // at the first iteration), and each rank's rows of a product with H
  std::vector<double> myblocks, blocks, mynodes, nodes, step;
  std::vector<int> group, rowcounts, rowdispls;
  std::unique_ptr<FiberPCG::BlockMatrix> hessian;    // assembled in place every iteration
  int ngroup;

  int newton_iterations(int);
  int newton_iteration(double &, double &);
  Model newton_step();
  int solve(Model &, bool);
  double force_norm(double);
  double agreement(double, double, double, bool);
  void adapt(double, bool);
  void trial(double);
  void restore();
  void hold(bool);
  bigint slips();
  bool release();
  void progress(double);
};

}    // namespace LAMMPS_NS

#endif
#endif
