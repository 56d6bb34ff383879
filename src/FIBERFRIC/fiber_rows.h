/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// LAMMPS allocates its per-atom 3-vectors (x, f) as rows of one block, and
// its OPENMP styles read them as such (dbl3_t *x = atom->x[0]): a loop then
// reads an atom's values without first reading the atom's row pointer, one
// scattered memory access fewer per atom in large systems.

#ifndef LMP_FIBER_ROWS_H
#define LMP_FIBER_ROWS_H

namespace FiberLammps {

using Rows = double (*)[3];
inline Rows rows(double **a)
{
  return a ? reinterpret_cast<Rows>(a[0]) : nullptr;
}

}    // namespace FiberLammps

#endif
