/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(FIBER_SPRINGS,FixFiberSprings);
// clang-format on
#else

#ifndef LMP_FIX_FIBER_SPRINGS_H
#define LMP_FIX_FIBER_SPRINGS_H

#include "fiber_contact_laws.h"
#include "fix.h"

#include <unordered_map>
#include <vector>

namespace LAMMPS_NS {

class FixFiberSprings : public Fix {
 public:
  FixFiberSprings(class LAMMPS *, int, char **);
  ~FixFiberSprings() override;
  int setmask() override;
  void pre_exchange() override;
  void min_pre_exchange() override;
  void post_run() override;
  double memory_usage() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  int pack_reverse_comm_size(int, int) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

  // this rank's springs between two neighbor list builds, each with the
  // force evaluation that last used it; a spring is alive while every
  // evaluation uses it
  struct Entry {
    FiberContact::Spring spring;
    bigint used;
  };
  std::vector<Entry> table;
  bigint evaluation;

  void load();
  // A minimizer with a line search evaluates trial positions and discards
  // them: every evaluation of one of its iterations starts from the springs
  // the iteration started with, and the next iteration starts from those of
  // the last evaluation, which is at the accepted positions. trial: a
  // repeated evaluation of that kind; renumbered: the table dropped its
  // dead springs, so that indices into it from before are void.
  struct Evaluation {
    bool trial, renumbered;
  };
  Evaluation begin_evaluation();
  // the entries with an anchor on this node, nullptr for none
  const std::vector<int> *near(tagint node) const
  {
    const auto it = by_node.find(node);
    return it == by_node.end() ? nullptr : &it->second;
  }
  // (an index from before a rewind may be past the table's end)
  bool usable(int e) const
  {
    return e < static_cast<int>(table.size()) && table[e].used == evaluation - 1;
  }
  int add(const FiberContact::Spring &);
  bigint alive() const;

 private:
  // per owned atom, between builds: the alive springs whose smaller
  // anchor-segment owner it is; ghosts hold copies while the table is built
  std::vector<std::vector<FiberContact::Spring>> home;
  std::unordered_map<tagint, std::vector<int>> by_node;    // table entries by anchor node

  // the table at the first evaluation of minimizer step start_step (-1: not
  // in a line-search minimization), and its evaluation count
  std::vector<Entry> start;
  bigint start_evaluation, start_step;

  bool line_search() const;
  bool repeats() const;
  void rewind();
  bool compact();
  void store();
  void index(int);
  int pack(const std::vector<FiberContact::Spring> &, double *) const;
  int unpack(const double *, std::vector<FiberContact::Spring> &, bool merge) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
