/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(fiber/stats,ComputeFiberStats);
// clang-format on
#else

#ifndef LMP_COMPUTE_FIBER_STATS_H
#define LMP_COMPUTE_FIBER_STATS_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeFiberStats : public Compute {
 public:
  ComputeFiberStats(class LAMMPS *, int, char **);
  ~ComputeFiberStats() override;
  void init() override;
  void compute_vector() override;

 protected:
  double diameter;    // D as given, 0: the pair style's
  double fmin;        // contacts count if their normal force exceeds this
  class PairFiberHertz *fiber_pair(int);
  void count_contacts(const class PairFiberHertz *, double[3]);
};

}    // namespace LAMMPS_NS

#endif
#endif
