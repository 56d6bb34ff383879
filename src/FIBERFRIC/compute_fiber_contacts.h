/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(fiber/contacts,ComputeFiberContacts);
// clang-format on
#else

#ifndef LMP_COMPUTE_FIBER_CONTACTS_H
#define LMP_COMPUTE_FIBER_CONTACTS_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeFiberContacts : public Compute {
 public:
  ComputeFiberContacts(class LAMMPS *, int, char **);
  ~ComputeFiberContacts() override;
  void init() override;
  void compute_local() override;
  double memory_usage() override;

  // the rows of every compute fiber/contacts are no longer current: the
  // pair style that recorded them is gone (called by its destructor)
  static void records_gone(class Modify *);

 protected:
  int nmax;
  class PairFiberHertz *fiber_pair(int);
};

}    // namespace LAMMPS_NS

#endif
#endif
