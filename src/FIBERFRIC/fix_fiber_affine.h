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

#include <unordered_map>
#include <vector>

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
  void end_of_step() override;
  void post_run() override;
  int modify_param(int, char **) override;
  double compute_scalar() override;
  double memory_usage() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;

 protected:
  enum { AFFINE, FIXED };
  int mode;                // AFFINE: centres and directions follow the cell; FIXED: fibers stay
  double h0[6], lo0[3];    // cell at the last move
  int nmoves;              // moves done (compute_scalar)

  std::vector<tagint> fiber_mol;                  // molecule ID of each fiber, ascending
  std::unordered_map<tagint, int> fiber_index;    // molecule ID -> fiber 0..nfibers-1
  std::vector<tagint> ends;                       // per fiber: tags of its chain ends, lower first
  std::vector<double> sums, sums_all;    // per fiber: sum of unwrapped nodes, end-to-end, count
  std::vector<double> moves;             // per fiber: the rigid move of its nodes
  std::vector<int> atom_fiber;           // per local atom: its fiber (during a move)

  double **snap;                 // per atom: x and image flags when the cell was hsnap
  double hsnap[6], losnap[3];    // cell at the end of the last run (or at the fix's creation)

  int parse_mode(const char *);
  void check_deform();
  void setup_fibers();
  void gather_fibers();
  void check_chains();
  void take_snapshot();
  void check_remap();
  void check_box();
  void move_fibers();
};

}    // namespace LAMMPS_NS

#endif
#endif
