/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   The Hessian the styles assemble (FiberHessianTerms: fiber/stretch,
   fiber/bend, fiber/hertz) against central differences of LAMMPS's forces,
   H_ij = -d f_i / d x_j, on random bent fibers in a periodic box (contacts
   on, next to and between joints), the same in a tilted cell, and the joint
   crossings of the reference scenes, and held tangential springs (their
   Jacobian is not symmetric), also at the evaluation where they form;
   bent and nearly parallel fibers also with
   the linear normal law. Columns of 60 random coordinates, step
   h = 1e-6: the truncation error h^2 |E''''| and the rounding error
   eps |f| / h stay below 1e-8 of the largest entry, so the tolerance is
   1e-6 of it (the criterion; the largest deviation is printed).
   Under mpirun the Hessian of 2, 3 or 4 ranks is also compared with the one
   of a serial instance on each rank: the same to 1e-10 of its largest entry.
------------------------------------------------------------------------- */

#include "fiber_hessian_terms.h"
#include "lammps_fixture.h"

#include "angle.h"
#include "bond.h"
#include "pair.h"

using namespace FiberTest;

namespace {

/* the dense Hessian (3 natoms)^2 of the instance's styles at its current
   configuration (after a run 0), summed over all ranks */
std::vector<double> assembled_hessian(Lammps &L)
{
  LAMMPS_NS::Force *force = L.lmp->force;
  LAMMPS_NS::FiberHessianSink sink(L.lmp->atom->tag);
  for (auto *t : {dynamic_cast<LAMMPS_NS::FiberHessianTerms *>(force->bond),
                  dynamic_cast<LAMMPS_NS::FiberHessianTerms *>(force->angle),
                  dynamic_cast<LAMMPS_NS::FiberHessianTerms *>(force->pair)})
    if (t) t->add_hessian(sink);
  const int n = 3 * L.natoms();
  std::vector<double> H(n * n, 0.0), all(n * n);
  const int B = LAMMPS_NS::FiberHessianSink::BLOCK;
  for (size_t b = 0; b < sink.blocks.size(); b += B) {
    const int row = 3 * ((int) sink.blocks[b] - 1), col = 3 * ((int) sink.blocks[b + 1] - 1);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) H[(row + i) * n + col + j] += sink.blocks[b + 2 + 3 * i + j];
  }
  MPI_Allreduce(H.data(), all.data(), n * n, MPI_DOUBLE, MPI_SUM, L.lmp->world);
  return all;
}

void styles(Lammps &L)
{
  L.cmds({"bond_style fiber/stretch", "bond_coeff 1 400.0 1.0", "angle_style fiber/bend",
          "angle_coeff 1 2.0", "special_bonds lj 1 1 1", "pair_style fiber/hertz segmax 1.3",
          "pair_coeff 1 1 0.6 100.0", "neighbor 0.3 bin",
          "neigh_modify every 1 delay 0 check yes"});
}

void bent_fibers(Lammps &L, bool tilted, unsigned seed)
{
  const Vec3 box = {7.0, 6.0, 5.0};
  fiber_box(L, {0, 0, 0}, box, "p p p");
  if (tilted) L.cmd("change_box all triclinic xy final 1.2 xz final -0.8 yz final 0.5 units box");
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int m = 1; m <= 40; m++) {
    const Vec3 start = {box[0] * u(rng), box[1] * u(rng), box[2] * u(rng)};
    add_fiber(L, random_fiber(rng, start, 4, 1.0, 0.1, 0.8), m);
  }
  styles(L);
}

/* a fiber bent at its middle node (the apex, arms down in y) crossed by a
   nearly straight one along y: over the apex but 0.1 beyond it, so that the
   closest point sits on the joint and stays there (the separation leans
   away from both arms), 0.05 beside it as well, and inside the bend. A
   crossing exactly over the apex with the separation normal to both arms
   is left out: there the closest point may leave the joint to either arm
   at first order, and the energy has no second derivative. */
void joint_crossings(Lammps &L)
{
  fiber_box(L, {-10, -10, -10}, {40, 10, 10}, "f f f");
  int mol = 1;
  for (int k = 0; k < 3; k++) {
    const double x0 = 10.0 * k, bend = 0.25 * (k + 1);
    add_fiber(L,
              {{x0 - std::cos(bend), -std::sin(bend), 0},
               {x0, 0, 0},
               {x0 + std::cos(bend), -std::sin(bend), 0}},
              mol++);
    const double xs[3] = {x0, x0 + 0.05, x0 - 0.3}, ys[3] = {0.1, 0.1, -0.2};
    add_fiber(L,
              {{xs[k], ys[k] - 1.3, 0.52}, {xs[k], ys[k] - 0.3, 0.5}, {xs[k], ys[k] + 0.7, 0.53}},
              mol++);
  }
  styles(L);
}

/* two straight fibers side by side (axes 0.55 apart, D = 0.6), B shifted
   by 0.3 along A and turned by 1e-3 rad in the plane of the axes about its
   middle (x = 2.45, off the nodes): every segment pair of the two is nearly
   parallel and shares its contact between the ends of its overlap
   (FiberContact::parallel_blend), their distances 7e-4 apart in a window of
   5e-3. Turned out of the plane instead, the closest points inside a pair
   move by 1/sin^2 = 1e6 times as much as its nodes, and differences with
   h = 1e-6 cannot resolve H (769 of max |H| without the blend, 4e-4 with). */
void parallel_fibers(Lammps &L)
{
  fiber_box(L, {-5, -5, -5}, {10, 5, 5}, "f f f");
  add_fiber(L, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}}, 1);
  const double th = 1e-3;
  std::vector<Vec3> b;
  for (int k = 0; k < 5; k++) {
    const double u = k - 2.15;
    b.push_back({2.45 + u * std::cos(th), 0.55 + u * std::sin(th), 0.0});
  }
  add_fiber(L, b, 2);
  styles(L);
}

// a scene's pair style with the linear normal law instead, F_n = k_n delta,
// whose stiffness does not vanish with the overlap as Hertz's does
void linear_law(Lammps &L)
{
  L.cmds({"pair_style fiber/hertz segmax 1.3 law linear", "pair_coeff 1 1 0.6 100.0"});
}

/* the bent fibers with static friction, held as fiber/newton holds them
   within a solve: the springs form unloaded at a first evaluation, then
   every node moves by up to 0.02 (a tenth of the largest overlap) and the
   anchors' separation loads them, past the Coulomb bound of gamma_S 0.1 at
   some contacts (held, they do not break). The Jacobian of their forces,
   not symmetric, is added to H. */
void sticking_springs(Lammps &L)
{
  bent_fibers(L, false, 404);
  L.cmds({"pair_style fiber/hertz/history segmax 1.3", "pair_coeff 1 1 0.6 100.0 0.1"});
  L.run0();
  dynamic_cast<LAMMPS_NS::FiberHessianTerms *>(L.lmp->force->pair)->hold_springs(true, true);
  L.run0();
  std::vector<double> x = L.gather3("x");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (double &v : x) v += u(rng);
  L.scatter_x(x);
}

/* the bent fibers with static friction at the evaluation where their
   springs form, unloaded: the next one pulls them, so the step fiber/newton
   solves from this evaluation's Hessian needs their Jacobian already */
void newborn_springs(Lammps &L)
{
  bent_fibers(L, false, 404);
  L.cmds({"pair_style fiber/hertz/history segmax 1.3", "pair_coeff 1 1 0.6 100.0 0.1"});
  dynamic_cast<LAMMPS_NS::FiberHessianTerms *>(L.lmp->force->pair)->hold_springs(true, true);
}

// largest |H_ij + d f_i / d x_j| over random columns j, relative to max |H|
double fd_deviation(Lammps &L, const std::vector<double> &H, int ncol)
{
  const int n = 3 * L.natoms();
  double scale = 0.0;
  for (double v : H) scale = std::max(scale, std::fabs(v));
  const std::vector<double> x0 = L.gather3("x");
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, n - 1);
  const double h = 1e-6;
  double worst = 0.0;
  for (int c = 0; c < ncol; c++) {
    const int j = pick(rng);
    std::vector<double> x = x0;
    x[j] = x0[j] + h;
    L.scatter_x(x);
    L.run0();
    const std::vector<double> fp = L.gather3("f");
    x[j] = x0[j] - h;
    L.scatter_x(x);
    L.run0();
    const std::vector<double> fm = L.gather3("f");
    for (int i = 0; i < n; i++) {
      const double e = std::fabs(H[i * n + j] + (fp[i] - fm[i]) / (2 * h));
      worst = std::max(worst, e);
    }
  }
  L.scatter_x(x0);
  L.run0();
  return worst / scale;
}

// the Hessian of a scene against central differences, and on 2, 3 or 4 ranks
// against 1; returns the instance for further checks
std::vector<double> check_scene(const char *name, const std::function<void(Lammps &)> &make,
                                int min_contacts, const char *pair = "fiber/hertz")
{
  Lammps L;
  make(L);
  const bool history = std::string(pair) != "fiber/hertz";
  L.cmds({fmt::format("compute p all pair {}", pair),
          history ? "thermo_style custom step pe c_p[1] c_p[2] c_p[3] c_p[4] c_p[5]"
                  : "thermo_style custom step pe c_p[1]"});
  L.run0();
  const double ncontact = L.compute_vector("p", 0);
  EXPECT_GE(ncontact, min_contacts) << name;
  const std::vector<double> H = assembled_hessian(L);
  const double dev = fd_deviation(L, H, 60);
  EXPECT_LT(dev, 1e-6) << name;
  int nprocs;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  if (nprocs > 1) {
    Lammps S(MPI_COMM_SELF);
    make(S);
    S.run0();
    const std::vector<double> HS = assembled_hessian(S);
    double scale = 0.0, diff = 0.0;
    for (size_t k = 0; k < H.size(); k++) {
      scale = std::max(scale, std::fabs(HS[k]));
      diff = std::max(diff, std::fabs(H[k] - HS[k]));
    }
    EXPECT_LT(diff, 1e-10 * scale) << name << " on " << nprocs << " ranks against 1";
  }
  if (L.lmp->comm->me == 0)
    std::printf("  %s: %g contacts, largest |H + df/dx| / max |H| = %.3g\n", name, ncontact, dev);
  std::vector<double> pv;
  for (int k = 0; k < 5 && history; k++) pv.push_back(L.compute_vector("p", k));
  return pv;
}

}    // namespace

TEST(FiberHessianSystem, BentFibers)
{
  check_scene(
      "bent fibers",
      [](Lammps &L) {
        bent_fibers(L, false, 202);
      },
      20);
}

TEST(FiberHessianSystem, TiltedCell)
{
  check_scene(
      "tilted cell",
      [](Lammps &L) {
        bent_fibers(L, true, 303);
      },
      20);
}

TEST(FiberHessianSystem, JointCrossings)
{
  check_scene("joint crossings", joint_crossings, 3);
}

TEST(FiberHessianSystem, NearlyParallelFibers)
{
  check_scene("nearly parallel fibers", parallel_fibers, 1);
}

TEST(FiberHessianSystem, BentFibersLinearLaw)
{
  check_scene(
      "bent fibers, law linear",
      [](Lammps &L) {
        bent_fibers(L, false, 202);
        linear_law(L);
      },
      20);
}

TEST(FiberHessianSystem, NearlyParallelFibersLinearLaw)
{
  check_scene(
      "nearly parallel fibers, law linear",
      [](Lammps &L) {
        parallel_fibers(L);
        linear_law(L);
      },
      1);
}

TEST(FiberHessianSystem, StickingSprings)
{
  const std::vector<double> pv =
      check_scene("sticking springs", sticking_springs, 20, "fiber/hertz/history");
  // the springs carry load and none broke (held)
  EXPECT_GE(pv[1], 20.0);
  EXPECT_EQ(pv[2], 0.0);
  EXPECT_GT(pv[4], 0.0);
}

TEST(FiberHessianSystem, NewbornSprings)
{
  const std::vector<double> pv =
      check_scene("springs where they form", newborn_springs, 20, "fiber/hertz/history");
  // at the configuration they formed at, the springs carry no force
  EXPECT_GE(pv[1], 20.0);
  EXPECT_LT(pv[4], 1e-20);
}
