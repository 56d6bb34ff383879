/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(fiber/affine,FixFiberAffine);
// clang-format on
#else

#ifndef LMP_FIX_FIBER_AFFINE_H
#define LMP_FIX_FIBER_AFFINE_H

#include "fix.h"

namespace LAMMPS_NS {

class FixFiberAffine : public Fix {
 public:
  FixFiberAffine(class LAMMPS *, int, char **);
  ~FixFiberAffine() override;
  int setmask() override;
  void init() override;
  void setup_pre_exchange() override;
  void pre_exchange() override;
  void min_pre_exchange() override;
  void post_integrate() override;
  int modify_param(int, char **) override;
  double compute_scalar() override;
  double memory_usage() override;

 protected:
  enum { AFFINE, FIXED };
  int mode;                // AFFINE: centres and directions follow the cell; FIXED: fibers stay
  double h0[6], lo0[3];    // cell at the last move
  int nmoves;              // moves done (compute_scalar)

  tagint maxmol;              // fibers are indexed by molecule ID 1..maxmol
  tagint *end_lo, *end_hi;    // per fiber: tags of its two chain ends
  double *sums, *sums_all;    // per fiber: sum of unwrapped nodes, end-to-end vector, count
  double *moves;              // per fiber: the rigid move of its nodes

  int parse_mode(const char *);
  void setup_fibers();
  void check_box();
  void move_fibers();
};

}    // namespace LAMMPS_NS

#endif
#endif
