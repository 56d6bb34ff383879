/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// The LAMMPS calls whose form differs between the supported releases
// (fiber_version.h), written once.

#ifndef LMP_FIBER_COMPAT_H
#define LMP_FIBER_COMPAT_H

#include "fiber_version.h"

#include "comm.h"
#include "modify.h"
#include "neighbor.h"

#include <string>

#if !FIBERFRIC_ADD_REQUEST
#include "neigh_request.h"
#endif

namespace FiberLammps {

inline void forward_comm(LAMMPS_NS::Comm *comm, LAMMPS_NS::Pair *pair)
{
#if FIBERFRIC_COMM_BY_CLASS
  comm->forward_comm(pair);
#else
  comm->forward_comm_pair(pair);
#endif
}

inline void reverse_comm(LAMMPS_NS::Comm *comm, LAMMPS_NS::Pair *pair)
{
#if FIBERFRIC_COMM_BY_CLASS
  comm->reverse_comm(pair);
#else
  comm->reverse_comm_pair(pair);
#endif
}

// per-atom data of variable size from ghosts to their owners
inline void reverse_comm_variable(LAMMPS_NS::Comm *comm, LAMMPS_NS::Fix *fix)
{
#if FIBERFRIC_COMM_BY_CLASS
  comm->reverse_comm_variable(fix);
#else
  comm->reverse_comm_fix_variable(fix);
#endif
}

// a newton-on neighbor list for a pair style
inline void request_newton_list(LAMMPS_NS::Neighbor *neighbor, LAMMPS_NS::Pair *pair, int instance)
{
#if FIBERFRIC_ADD_REQUEST
  (void) instance;
  neighbor->add_request(pair, LAMMPS_NS::NeighConst::REQ_NEWTON_ON);
#else
  const int irequest = neighbor->request(pair, instance);
  neighbor->requests[irequest]->newton = 1;
#endif
}

// a fix or compute by its ID, nullptr if there is none
inline LAMMPS_NS::Fix *fix_by_id(LAMMPS_NS::Modify *modify, const std::string &id)
{
#if FIBERFRIC_FIX_BY_ID
  return modify->get_fix_by_id(id);
#else
  const int i = modify->find_fix(id);
  return i < 0 ? nullptr : modify->fix[i];
#endif
}

inline LAMMPS_NS::Compute *compute_by_id(LAMMPS_NS::Modify *modify, const std::string &id)
{
#if FIBERFRIC_FIX_BY_ID
  return modify->get_compute_by_id(id);
#else
  const int i = modify->find_compute(id);
  return i < 0 ? nullptr : modify->compute[i];
#endif
}

}    // namespace FiberLammps

#endif
