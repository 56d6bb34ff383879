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

#include <cstdint>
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

  // The life cycle of the springs through one force evaluation of the pair
  // style: begin_evaluation; per contact find (the spring it held in the
  // last evaluation) and then hold, release (Coulomb broke it) or add (a
  // new one); at the end released (the springs no contact took) meet the
  // contacts that found none on every rank (let_go, near_let_go, match,
  // adopt).
  using Spring = FiberContact::Spring;

  // A minimizer with a line search evaluates trial positions and discards
  // them: every evaluation of one of its iterations starts from the springs
  // the iteration started with, and the next iteration starts from those of
  // the last evaluation, which is at the accepted positions. trial: a
  // repeated evaluation of that kind; renumbered: the table dropped its
  // dead springs, so that spring indices from before are void.
  struct Evaluation {
    bool trial, renumbered;
  };
  Evaluation begin_evaluation();
  void load();    // after a neighbor list build

  // the spring the contact of segments seg held in the last evaluation (hint:
  // its index then, -1 for none) and its orientation; -1 for none
  int find(const tagint seg[4], int hint, int &orient) const
  {
    return search(seg, hint, LAST, orient);
  }
  // the same for the spring it holds in this (or the last finished) evaluation
  int holding(const tagint seg[4], int &orient) const { return search(seg, -1, HELD, orient); }
  const Spring &spring(int slot) const { return table[slot].spring; }
  void hold(int slot, const Spring &);    // it holds in this evaluation, as given
  void release(int slot);                 // it broke
  int add(const Spring &);                // a new spring, held in this evaluation

  // the springs alive in the last evaluation that this one did not use and
  // whose holder is no contact any more, each once
  template <class Touches> std::vector<Spring> released(Touches &&holder_touches) const
  {
    std::vector<Spring> out;
    for (const Entry &en : table)
      if (state(en) == LAST && !holder_touches(en.spring)) out.push_back(en.spring);
    unique(out);
    return out;
  }
  // a contact's bid for a let-go spring that belongs to it (Spring::holds):
  // the smallest anchor separation wins, then the smaller spring index and
  // segment IDs, the same rule on every rank. Packed as Spring is.
  struct Claim {
    double separation;
    std::int64_t spring, seg[4], rank, contact;
  };
  static_assert(sizeof(Claim) == 8 * sizeof(double), "a claim packs into 8 doubles");
  // the released springs of all ranks, in the same order on every rank;
  // none unless some rank has a contact waiting (waiting) and some rank a
  // released spring
  const std::vector<Spring> &let_go(const std::vector<Spring> &released, bool waiting);
  void near_let_go(const tagint seg[4], std::vector<int> &) const;    // let-go springs on seg
  // per waiting contact of this rank, the let-go spring its claim won (-1)
  std::vector<int> match(const std::vector<Claim> &mine, int nwaiting) const;
  int adopt(int r) { return add(gone[r]); }

  std::vector<Spring> held() const;    // the springs held in this evaluation
  bigint alive() const;                // their number
  bigint size() const { return static_cast<bigint>(table.size()); }

 private:
  // this rank's springs between two neighbor list builds, each with the
  // force evaluation that last used it (-1: broken); state() names it
  struct Entry {
    Spring spring;
    bigint used;
  };
  enum State { BROKEN, HELD, LAST, GONE };
  State state(const Entry &en) const
  {
    return en.used == evaluation    ? HELD
        : en.used == evaluation - 1 ? LAST
        : en.used < 0               ? BROKEN
                                    : GONE;
  }
  std::vector<Entry> table;
  bigint evaluation;
  std::vector<Spring> gone;                             // let_go's springs
  std::unordered_multimap<tagint, int> gone_by_node;    // ... by anchor node

  // per owned atom, between builds: the alive springs whose smaller
  // anchor-segment owner it is; ghosts hold copies while the table is built
  std::vector<std::vector<FiberContact::Spring>> home;
  std::unordered_map<tagint, std::vector<int>> by_node;    // table entries by anchor node

  // the table at the first evaluation of minimizer step start_step (-1: not
  // in a line-search minimization), and its evaluation count
  std::vector<Entry> start;
  bigint start_evaluation, start_step;

  // (an index from before a rewind may be past the table's end)
  bool in_state(int slot, State s) const
  {
    return slot >= 0 && slot < static_cast<int>(table.size()) && state(table[slot]) == s;
  }
  int search(const tagint seg[4], int hint, State, int &orient) const;
  static void unique(std::vector<Spring> &);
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
