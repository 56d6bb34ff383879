/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   The coupling between the styles whose energy has a Hessian (fiber/stretch,
   fiber/bend, fiber/hertz) and the solvers that use it (min_style
   fiber/newton): a style adds the dense blocks of its terms (fiber_hessian.h)
   over local atoms, and the sink keeps them as 3x3 blocks between atom IDs,
   so that ghost images add into their atom's rows.
------------------------------------------------------------------------- */

#ifndef LMP_FIBER_HESSIAN_TERMS_H
#define LMP_FIBER_HESSIAN_TERMS_H

#include "lmptype.h"

#include <vector>

namespace LAMMPS_NS {

class FiberHessianSink {
 public:
  static constexpr int BLOCK = 11;    // tag of the row atom, of the column atom, 9 entries

  explicit FiberHessianSink(const tagint *tag_) : tag(tag_) {}

  // the N x N blocks of H (row-major over (node, x y z)) of a term on local
  // atoms node[0 .. N-1]; all-zero blocks are left out
  template <int N> void add(const int (&node)[N], const double (&H)[3 * N][3 * N])
  {
    for (int k = 0; k < N; k++)
      for (int l = 0; l < N; l++) {
        bool any = false;
        for (int i = 0; i < 3; i++)
          for (int j = 0; j < 3; j++) any = any || H[3 * k + i][3 * l + j] != 0.0;
        if (!any) continue;
        blocks.push_back((double) tag[node[k]]);
        blocks.push_back((double) tag[node[l]]);
        for (int i = 0; i < 3; i++)
          for (int j = 0; j < 3; j++) blocks.push_back(H[3 * k + i][3 * l + j]);
      }
  }

  std::vector<double> blocks;    // BLOCK doubles per block, duplicates to be summed
  bool symmetric = true;         // false once a term is not (a held spring)

 private:
  const tagint *tag;
};

// a style whose energy has a Hessian
class FiberHessianTerms {
 public:
  // add this rank's terms (each term of the system on one rank) at the
  // configuration of the last force evaluation
  virtual void add_hessian(FiberHessianSink &) = 0;

  // Static friction as a return mapping: within a solve the springs are
  // held (no break at the Coulomb bound: the force is smooth and has a
  // Jacobian), between solves they slip. keep: each evaluation keeps what
  // add_hessian needs of its springs.
  virtual bool has_springs() const { return false; }
  virtual void hold_springs(bool /*hold*/, bool /*keep*/) {}
  // springs of the last force evaluation that slip, on this rank: broken,
  // or past the Coulomb bound while held
  virtual int slips() const { return 0; }

 protected:
  // styles are deleted as styles, never through this interface
  ~FiberHessianTerms() = default;
};

}    // namespace LAMMPS_NS

#endif
