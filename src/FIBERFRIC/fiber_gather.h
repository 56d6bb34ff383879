/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   Gathers of a different number of values per rank, written once for the
   styles that need them (springs and claims, fiber IDs, Hessian blocks).
------------------------------------------------------------------------- */

#ifndef LMP_FIBER_GATHER_H
#define LMP_FIBER_GATHER_H

#include <mpi.h>

#include <vector>

namespace FiberMPI {

/* every rank's values of MPI type `type`, concatenated in rank order into
   all: on every rank (root < 0), or on rank root only (empty on the others);
   all keeps its storage from call to call */
template <class T>
void gather(const std::vector<T> &mine, MPI_Datatype type, MPI_Comm comm, int root,
            std::vector<T> &all)
{
  int nprocs, me;
  MPI_Comm_size(comm, &nprocs);
  MPI_Comm_rank(comm, &me);
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(nprocs, 0), displs(nprocs, 0);
  if (root < 0)
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  else
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, root, comm);
  int total = 0;
  for (int p = 0; p < nprocs; p++) {
    displs[p] = total;
    total += counts[p];
  }
  all.resize(total);
  if (root < 0)
    MPI_Allgatherv(mine.data(), n, type, all.data(), counts.data(), displs.data(), type, comm);
  else
    MPI_Gatherv(mine.data(), n, type, all.data(), counts.data(), displs.data(), type, root, comm);
}

template <class T>
std::vector<T> gather(const std::vector<T> &mine, MPI_Datatype type, MPI_Comm comm, int root = -1)
{
  std::vector<T> all;
  gather(mine, type, comm, root, all);
  return all;
}

}    // namespace FiberMPI

#endif
