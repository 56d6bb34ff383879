/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   A jammed state of the paper's model (potentials/paper_reduced, N = 4,
   aspect 20): 40 fibers of in.cycle's assembly relaxed, compressed by
   0.72^3 with fix fiber/affine and relaxed by 3000 cg iterations, where
   fmax / <F_n> is still 0.44 (reference/jammed40.data), with the forces
   of examples/cycle, for the tests of the Newton minimizer and of the
   moduli as linear response.
------------------------------------------------------------------------- */

#ifndef FIBERFRIC_TEST_JAMMED40_H
#define FIBERFRIC_TEST_JAMMED40_H

#include "lammps_fixture.h"

namespace FiberTest {

constexpr double jammed40_l0 = 4.75, jammed40_KB = 1.0, jammed40_D = 1.0;

// the Hertz stiffness of the paper's material (potentials/paper_reduced)
inline double paper_kn()
{
  const double Estar = jammed40_KB * jammed40_l0 / (M_PI * std::pow(jammed40_D, 4) / 64.0) /
      (2.0 * (1.0 - 0.3 * 0.3));
  return 4.0 / 3.0 * Estar * std::sqrt(jammed40_D / 2.0);
}

// the state (or another of these fibers, data file data) with its styles,
// fiber/stats (st), the virial pressure (pv)
inline void jammed_state(Lammps &L,
                         const std::string &data = FIBERFRIC_TEST_REFERENCE "/jammed40.data")
{
  const double l0 = jammed40_l0, KB = jammed40_KB;
  L.cmds({"units lj", "atom_style angle", "atom_modify map array", "special_bonds lj 1 1 1",
          "read_data " + data, "bond_style fiber/stretch",
          fmt::format("bond_coeff 1 {} {}", 16.0 * l0 * l0 * KB, l0), "angle_style fiber/bend",
          fmt::format("angle_coeff 1 {}", KB), "pair_style fiber/hertz",
          fmt::format("pair_coeff 1 1 {} {:.17g}", jammed40_D, paper_kn()), "neighbor 0.5 bin",
          "neigh_modify every 1 delay 0 check yes", "compute st all fiber/stats 1.0 fmin 1e-12",
          "compute pv all pressure NULL virial", "thermo_style custom step pe c_pv fmax c_st[12]",
          "thermo_modify norm no"});
}

}    // namespace FiberTest

#endif
