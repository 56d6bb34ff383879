/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   fix fiber/affine gives the same final coordinates on any number of MPI
   ranks: run by CTest serially and under mpirun -np 2; every rank builds a
   serial reference on MPI_COMM_SELF and compares it with the instance on
   MPI_COMM_WORLD. The cell is split along x (processors * 1 1) and the
   fibers straddle both the periodic and the processor boundaries.
------------------------------------------------------------------------- */

#include "test_fix_fiber_affine_common.h"

using namespace FiberTest;
using namespace AffineTest;

namespace {

int nprocs()
{
  int n;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

struct Result {
  std::vector<double> u0, u;
  std::vector<Fiber> fibers;
};

// compression, shear by change_box (run 0 and minimize between), a fix
// deform run with a tilt flip, then a release step in mode fixed; sparse:
// molecule IDs up to 2e9 instead of 1..40
Result protocol(MPI_Comm comm, bool sparse = false)
{
  Lammps L(comm);
  make_box(L, {8, 7, 6}, {0.6, -0.5, 0.45 * 8}, "* 1 1");
  Result r;
  r.fibers = add_fibers(L, 40, 21);
  for (int m = 0; sparse && m < (int) r.fibers.size(); m++)
    L.cmd(fmt::format("set atom {}*{} mol {}", r.fibers[m].first,
                      r.fibers[m].first + r.fibers[m].n - 1, 2000000000 - 49999 * m));
  r.u0 = unwrapped(L);
  const double s = std::cbrt(0.97);
  L.cmds({"fix aff all fiber/affine", "fix nve all nve", "velocity all set 0 0 0", "run 0 post no",
          fmt::format("change_box all x scale {0:.17g} y scale {0:.17g} z scale {0:.17g} remap", s),
          "run 0 post no", "change_box all xy delta 0.07 remap", "minimize 0 0 0 0",
          fmt::format("fix def all deform 1 xy delta {:.17g} remap x flip yes", 0.1 * 8),
          "run 50 post no", "unfix def", "fix_modify aff mode fixed",
          "change_box all x scale 1.03 y scale 1.03 z scale 1.03 remap", "run 0 post no"});
  r.u = unwrapped(L);
  return r;
}

}    // namespace

TEST(FiberAffineParallel, SameAsSerial)
{
  const Result ref = protocol(MPI_COMM_SELF);
  const Result par = protocol(MPI_COMM_WORLD);
  ASSERT_EQ(ref.u.size(), par.u.size());
  EXPECT_EQ(max_abs_diff(ref.u0, par.u0), 0.0);

  // the fibers moved (by O(0.1-1)) and kept their shape
  EXPECT_GT(max_abs_diff(ref.u, ref.u0), 0.05);
  const double d = max_abs_diff(ref.u, par.u);
  if (me() == 0) std::printf("  %d ranks vs serial: max |du| = %.3g\n", nprocs(), d);
  // sums over a fiber's nodes in a different order on 2 ranks: roundoff
  // ~1e-15 per move of O(10) coordinates, about 55 moves
  EXPECT_LT(d, 1e-11);
}

// the scene does exercise the boundaries: fibers whose unwrapped nodes lie
// in different periodic images, and fibers on both halves of the x split
TEST(FiberAffineParallel, FibersStraddleBoundaries)
{
  Lammps L(MPI_COMM_WORLD);
  make_box(L, {8, 7, 6}, {0.6, -0.5, 0.45 * 8}, "* 1 1");
  const auto fibers = add_fibers(L, 40, 21);
  const auto x = L.gather3("x");
  const auto u = unwrapped(L);
  const Mat3 Hi = inverse(hmat(L.lmp->domain->h));
  const Vec3 lo = box_of(L).lo;
  int periodic = 0, split = 0;
  for (const auto &f : fibers) {
    bool left = false, right = false, moved = false;
    for (int k = 0; k < f.n; k++) {
      const Vec3 lam = mul(Hi, sub(node(x, f.first + k), lo));
      (lam[0] < 0.5 ? left : right) = true;
      if (norm(sub(node(u, f.first + k), node(x, f.first + k))) > 1.0) moved = true;
    }
    periodic += moved;
    split += left && right;
  }
  if (me() == 0)
    std::printf("  fibers across periodic boundaries %d, across x = 1/2: %d\n", periodic, split);
  EXPECT_GE(periodic, 5);
  EXPECT_GE(split, 3);
}

// the fibers are indexed by their rank among the molecule IDs gathered from
// all ranks: the same moves with any IDs
TEST(FiberAffineParallel, SparseMoleculeIds)
{
  const Result ref = protocol(MPI_COMM_SELF);
  const Result sparse = protocol(MPI_COMM_SELF, true);
  EXPECT_EQ(max_abs_diff(ref.u, sparse.u), 0.0);
  const Result par = protocol(MPI_COMM_WORLD, true);
  EXPECT_LT(max_abs_diff(ref.u, par.u), 1e-11);
}

// a molecule whose atoms are on both ranks is checked as one: two chains
// with one ID, one on each half of the x split, and a ring across both
TEST(FiberAffineParallel, ChainsCheckedAcrossRanks)
{
  auto error_of = [](bool ring) {
    Lammps L(MPI_COMM_WORLD);
    make_box(L, {8, 7, 6}, {0, 0, 0}, "* 1 1");
    std::vector<Vec3> left, right, loop;
    for (int k = 0; k < 3; k++) {
      left.push_back({0.5 + k, 1.0, 1.0});
      right.push_back({4.5 + k, 1.0, 1.0});
    }
    for (int k = 0; k < 8; k++) loop.push_back({0.5 + k, 3.0, 3.0});
    add_fiber(L, left, 5);
    add_fiber(L, right, ring ? 6 : 5);
    if (ring) add_fiber(L, loop, 1000000000, true);
    L.cmd("fix aff all fiber/affine");
    return L.error_of("run 0 post no");
  };
  EXPECT_THAT(error_of(false),
              ::testing::HasSubstr("molecule 5 is not one linear chain: it has 4 chain ends"));
  EXPECT_THAT(
      error_of(true),
      ::testing::HasSubstr("molecule 1000000000 is not one linear chain: it has 0 chain ends"));
}
