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
  double diameter;       // D as given, 0: the pair style's
  double fmin;           // contacts count if their normal force exceeds this
  class Pair *pair;      // fiber/hertz or fiber/hertz/history, if defined
  double **pair_diam;    // its D per type pair
  int *pair_ncontact;    // its contacts of the last force evaluation (this rank)
  int *pair_nstick;      // its sticking springs (friction only)
};

}    // namespace LAMMPS_NS

#endif
#endif
