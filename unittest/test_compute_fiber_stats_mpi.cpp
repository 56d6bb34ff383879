/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   compute fiber/stats gives the same vector on any number of MPI ranks
   (serially and under mpirun -np 2, against a reference on MPI_COMM_SELF):
   segments and contacts straddling the processor boundary are counted once.
------------------------------------------------------------------------- */

#include "compute_fiber_stats_helper.h"

using namespace FiberTest;

namespace {

std::vector<double> evaluate(MPI_Comm comm)
{
  Lammps L(comm);
  L.cmd("processors * 1 1");
  fiber_box(L, {0, 0, 0}, {6, 6, 6}, "p p p");
  L.cmds({"bond_style zero", "bond_coeff 1 1.0", "angle_style zero", "angle_coeff 1",
          "special_bonds lj 1 1 1", "pair_style fiber/hertz segmax 1.5", "pair_coeff 1 1 0.4 100.0",
          "compute s all fiber/stats 0.4"});
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int m = 1; m <= 40; m++)
    add_fiber(L, random_fiber(rng, {6 * u(rng), 6 * u(rng), 6 * u(rng)}, 4, 1.0, 0.2, 1.0), m);
  return stats(L);
}

}    // namespace

TEST(ComputeFiberStatsParallel, SameAsSerial)
{
  const auto a = evaluate(MPI_COMM_SELF), b = evaluate(MPI_COMM_WORLD);
  int me, np;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  if (me == 0)
    std::printf("  %d ranks: rho %.15g vs %.15g, Nf %g, contacts %g vs %g\n", np, b[0], a[0], b[1],
                b[2], a[2]);
  EXPECT_EQ(a[1], 40.0);
  EXPECT_GT(a[2], 5.0);    // a dense scene: many contacts
  EXPECT_EQ(b[1], a[1]);
  EXPECT_EQ(b[2], a[2]);
  EXPECT_EQ(b[3], a[3]);
  // sums in a different order: 1e-13 relative on O(1) values
  EXPECT_NEAR(b[0], a[0], 1e-13 * a[0]);
  for (int k = 5; k < 11; k++) EXPECT_NEAR(b[k], a[k], 1e-13) << k;
}
