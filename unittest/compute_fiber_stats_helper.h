/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   Test helper shared by the compute fiber/stats tests.
------------------------------------------------------------------------- */

#ifndef FIBERFRIC_TEST_COMPUTE_FIBER_STATS_HELPER_H
#define FIBERFRIC_TEST_COMPUTE_FIBER_STATS_HELPER_H

#include "lammps_fixture.h"

namespace FiberTest {

// vector of compute s (fiber/stats), evaluated by the thermo output of a run 0
inline std::vector<double> stats(Lammps &L)
{
  L.cmd("thermo_style custom step pe c_s[1] c_s[2] c_s[3] c_s[4] c_s[5] c_s[6] c_s[7] c_s[8] "
        "c_s[9] c_s[10] c_s[11] c_s[12]");
  L.run0();
  std::vector<double> v(12);
  for (int k = 0; k < 12; k++) v[k] = L.compute_vector("s", k);
  return v;
}

}    // namespace FiberTest

#endif
