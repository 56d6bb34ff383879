/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   compute fiber/stats: texture tensor of random segments against its
   standard error, volume fraction and texture of a known configuration by
   hand, Nf, contacts and z with pair fiber/hertz; bad input.
------------------------------------------------------------------------- */

#include "compute_fiber_stats_helper.h"

#include "compute.h"
#include "fiber_compat.h"
#include "modify.h"

#include <cmath>
#include <fstream>

using namespace FiberTest;
using ::testing::HasSubstr;

namespace {

constexpr double PI = 3.14159265358979323846;

}    // namespace

/* 10^4 one-segment fibers with isotropic random directions (normal
   deviates, normalized), read from a data file. For isotropic n:
   <n_x^2> = 1/3, <n_x^4> = 1/5, so var(3 n_x^2) = 9 (1/5 - 1/9) = 0.8;
   <n_x^2 n_y^2> = 1/15, so var(3 n_x n_y) = 9/15 = 0.6. Standard errors of
   the mean over N = 10^4: 0.0089 (diagonal), 0.0077 (off-diagonal); the
   test allows 3 of them. The trace is 3 exactly (roundoff 1e-12). */
TEST(ComputeFiberStats, IsotropicTextureWithinThreeStandardErrors)
{
  const int N = 10000;
  const std::string dir = temp_dir(MPI_COMM_SELF);
  const std::string file = dir + "/data.segments";
  std::mt19937 rng(2024);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double L0 = 60.0;
  {
    std::ofstream out(file);
    out << "random segments\n\n"
        << 2 * N << " atoms\n"
        << N << " bonds\n1 atom types\n1 bond types\n"
        << "1 angle types\n\n0 " << L0 << " xlo xhi\n0 " << L0 << " ylo yhi\n0 " << L0
        << " zlo zhi\n\nMasses\n\n1 1.0\n\nAtoms # angle\n\n";
    out.precision(17);
    for (int m = 1; m <= N; m++) {
      double n[3] = {g(rng), g(rng), g(rng)};
      const double r = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      const double p[3] = {1 + (L0 - 2) * u(rng), 1 + (L0 - 2) * u(rng), 1 + (L0 - 2) * u(rng)};
      out << 2 * m - 1 << " " << m << " 1 " << p[0] << " " << p[1] << " " << p[2] << "\n";
      out << 2 * m << " " << m << " 1 " << p[0] + 0.9 * n[0] / r << " " << p[1] + 0.9 * n[1] / r
          << " " << p[2] + 0.9 * n[2] / r << "\n";
    }
    out << "\nBonds\n\n";
    for (int m = 1; m <= N; m++) out << m << " 1 " << 2 * m - 1 << " " << 2 * m << "\n";
  }
  Lammps L(MPI_COMM_SELF);
  L.cmds({"units lj", "atom_style angle", "atom_modify map array", "boundary p p p",
          "read_data " + file, "bond_style zero", "bond_coeff 1 0.9", "angle_style zero",
          "angle_coeff 1", "compute s all fiber/stats 0.1", "thermo_modify norm no"});
  remove_dir(dir, MPI_COMM_SELF);
  const auto v = stats(L);
  EXPECT_EQ(v[1], N);    // Nf
  const double se_diag = std::sqrt(0.8 / N), se_off = std::sqrt(0.6 / N);
  double worst = 0.0;    // in standard errors
  for (int k = 0; k < 3; k++) {
    EXPECT_NEAR(v[5 + k], 1.0, 3 * se_diag) << "diagonal " << k;
    worst = std::max(worst, std::fabs(v[5 + k] - 1.0) / se_diag);
  }
  for (int k = 3; k < 6; k++) {
    EXPECT_NEAR(v[5 + k], 0.0, 3 * se_off) << "off-diagonal " << k;
    worst = std::max(worst, std::fabs(v[5 + k]) / se_off);
  }
  EXPECT_NEAR(v[5] + v[6] + v[7], 3.0, 1e-12);
  std::printf("  texture: xx %.4f yy %.4f zz %.4f xy %.4f xz %.4f yz %.4f, worst %.2f SE\n", v[5],
              v[6], v[7], v[8], v[9], v[10], worst);
  // rho = (pi D^2/4 * 0.9 N + N pi D^3/6) / L0^3
  const double D = 0.1;
  EXPECT_NEAR(v[0], (PI * D * D / 4 * 0.9 * N + N * PI * D * D * D / 6) / (L0 * L0 * L0), 1e-15);
}

/* three fibers of known geometry in a triclinic cell (volume = product of
   the box lengths), one crossing a periodic boundary; rho and texture by
   hand. 1e-12 relative: a handful of sums of O(1) numbers. */
TEST(ComputeFiberStats, KnownConfigurationByHand)
{
  Lammps L(MPI_COMM_SELF);
  fiber_box(L, {0, 0, 0}, {10, 8, 6}, "p p p");
  L.cmds({"change_box all triclinic", "change_box all xy final 1.5 xz final -0.7 yz final 0.4",
          "bond_style zero", "bond_coeff 1 1.0", "angle_style zero", "angle_coeff 1",
          "compute s all fiber/stats 0.3", "thermo_modify norm no"});
  // fiber 1: 4 segments of 1 along x, starting near x = 9.5 (crosses x = 10)
  add_fiber(L, {{8.5, 4, 3}, {9.5, 4, 3}, {10.5, 4, 3}, {11.5, 4, 3}, {12.5, 4, 3}}, 1);
  // fiber 2: 1.5 along y, then 0.5 along z (bent by 90 degrees)
  add_fiber(L, {{5, 1, 1}, {5, 2.5, 1}, {5, 2.5, 1.5}}, 2);
  // fiber 3: a single segment of length 2 along (1,1,0)/sqrt2
  const double q = std::sqrt(2.0);
  add_fiber(L, {{2, 5, 4}, {2 + q, 5 + q, 4}}, 3);
  const auto v = stats(L);
  const double D = 0.3, V = 10.0 * 8.0 * 6.0, Ltot = 4.0 + 2.0 + 2.0;
  const double rho = (PI * D * D / 4 * Ltot + 3 * PI * D * D * D / 6) / V;
  EXPECT_NEAR(v[0], rho, 1e-12 * rho);
  EXPECT_EQ(v[1], 3.0);
  // 7 segments: 4 along x, 1 along y, 1 along z, 1 along (1,1,0)/sqrt2
  EXPECT_NEAR(v[5], 3.0 * (4 + 0.5) / 7, 1e-12);
  EXPECT_NEAR(v[6], 3.0 * (1 + 0.5) / 7, 1e-12);
  EXPECT_NEAR(v[7], 3.0 * 1 / 7, 1e-12);
  EXPECT_NEAR(v[8], 3.0 * 0.5 / 7, 1e-12);
  EXPECT_NEAR(v[9], 0.0, 1e-12);
  EXPECT_NEAR(v[10], 0.0, 1e-12);
  EXPECT_EQ(v[2], 0.0);    // no pair style: no contacts
  EXPECT_EQ(v[3], 0.0);
  std::printf("  known configuration: rho %.15g (hand %.15g)\n", v[0], rho);
}

/* two fibers crossing at right angles at the middle of one segment of each,
   axes 0.4 apart with D = 0.5: one contact; a third fiber far away.
   Nf = 3, contacts = 1, z = 2/3. Then the crossing fibers separate: 0. */
TEST(ComputeFiberStats, ContactsAndZWithPairFiberHertz)
{
  Lammps L(MPI_COMM_SELF);
  fiber_box(L, {0, 0, 0}, {12, 12, 12}, "p p p");
  L.cmds({"bond_style zero", "bond_coeff 1 1.0", "angle_style zero", "angle_coeff 1",
          "special_bonds lj 1 1 1", "pair_style fiber/hertz segmax 2.0", "pair_coeff 1 1 0.5 100.0",
          "compute s all fiber/stats 0.5", "thermo_modify norm no"});
  add_fiber(L, {{4, 5, 5}, {6, 5, 5}, {8, 5, 5}}, 1);          // along x
  add_fiber(L, {{5, 4, 5.4}, {5, 6, 5.4}, {5, 8, 5.4}}, 2);    // along y, crosses at (5,5)
  add_fiber(L, {{1, 10, 1}, {1, 10, 3}}, 3);                   // alone
  auto v = stats(L);
  EXPECT_EQ(v[1], 3.0);
  EXPECT_EQ(v[2], 1.0);
  EXPECT_NEAR(v[3], 2.0 / 3.0, 1e-15);
  EXPECT_EQ(v[4], 0.0);    // no friction springs with plain fiber/hertz
  std::printf("  contact scene: Nf %g contacts %g z %g, pe %g\n", v[1], v[2], v[3], L.thermo("pe"));
  EXPECT_GT(L.thermo("pe"), 0.0);
  L.cmd("displace_atoms all move 0 0 0 units box");    // no-op: same answer
  L.cmd("group two molecule 2");
  L.cmd("displace_atoms two move 0 0 0.2 units box");    // 0.6 apart > D
  v = stats(L);
  EXPECT_EQ(v[2], 0.0);
  EXPECT_EQ(v[3], 0.0);
}

TEST(ComputeFiberStats, BadInput)
{
  {
    Lammps L(MPI_COMM_SELF);
    fiber_box(L, {0, 0, 0}, {5, 5, 5}, "p p p", "atomic");
    EXPECT_THAT(L.error_of("compute s all fiber/stats 0.5"), HasSubstr("atom style with bonds"));
  }
  Lammps L(MPI_COMM_SELF);
  fiber_box(L, {0, 0, 0}, {5, 5, 5}, "p p p");
  EXPECT_THAT(L.error_of("compute s all fiber/stats 0.5 1"), HasSubstr("unknown keyword 1"));
  EXPECT_THAT(L.error_of("compute s all fiber/stats dmin 1"),
              HasSubstr("unknown keyword dmin (allowed: fmin)"));
  EXPECT_THAT(L.error_of("compute s all fiber/stats 0.5 fmin"), HasSubstr("fmin needs a value"));
  EXPECT_THAT(L.error_of("compute s all fiber/stats fmin -1"), HasSubstr("must be >= 0"));
  EXPECT_THAT(L.error_of("compute s all fiber/stats -1"), HasSubstr("must be > 0"));
  // without D and without a fiber pair style there is no diameter
  L.cmds({"bond_style zero", "bond_coeff 1 1.0", "angle_style zero", "angle_coeff 1"});
  add_fiber(L, {{1, 1, 1}, {2, 1, 1}}, 1);
  L.cmds({"compute s all fiber/stats", "thermo_style custom step c_s[1]"});
  EXPECT_THAT(L.error_of("run 0 post no"), HasSubstr("needs the fiber diameter D"));
  L.cmds({"uncompute s", "compute s all fiber/stats 0.5 fmin 1e-8"});
  EXPECT_THAT(L.error_of("run 0 post no"), HasSubstr("fmin needs pair style"));
}

/* the contact scene above with fmin: the crossing's overlap 0.1 carries
   F_n = k_n 0.1^1.5 = 3.1623 (k_n = 100), so it counts for fmin 3.1 and not
   for fmin 3.2 (the bounds are 2% either side of F_n, far above rounding);
   fmin 0 counts every overlap. Element 12, the mean normal force of the
   counted contacts (with fmin > 0), is F_n to 1e-12 (a few operations), 0
   when none counts or without fmin */
TEST(ComputeFiberStats, FminCountsForceBearingContacts)
{
  for (const double fmin : {0.0, 3.1, 3.2}) {
    Lammps L(MPI_COMM_SELF);
    fiber_box(L, {0, 0, 0}, {12, 12, 12}, "p p p");
    L.cmds({"bond_style zero", "bond_coeff 1 1.0", "angle_style zero", "angle_coeff 1",
            "special_bonds lj 1 1 1", "pair_style fiber/hertz segmax 2.0",
            "pair_coeff 1 1 0.5 100.0", fmt::format("compute s all fiber/stats 0.5 fmin {}", fmin),
            "thermo_modify norm no"});
    add_fiber(L, {{4, 5, 5}, {6, 5, 5}, {8, 5, 5}}, 1);
    add_fiber(L, {{5, 4, 5.4}, {5, 6, 5.4}, {5, 8, 5.4}}, 2);
    const auto v = stats(L);
    EXPECT_EQ(v[2], fmin < 3.16 ? 1.0 : 0.0) << "fmin " << fmin;
    EXPECT_NEAR(v[3], fmin < 3.16 ? 1.0 : 0.0, 1e-15) << "fmin " << fmin;
    const double fn = (fmin > 0.0 && fmin < 3.16) ? 100.0 * std::pow(0.1, 1.5) : 0.0;
    EXPECT_NEAR(v[11], fn, 1e-12 * 3.2) << "fmin " << fmin;
  }
}

/* without D the compute takes each node's D from the pair style (through
   Pair::extract): the contact scene gives the same vector as with D, and
   with a second type of D = 0.3 for fiber 3 (no contact with it) its
   cylinder and sphere enter with that D: hand value of rho */
TEST(ComputeFiberStats, DiameterFromPairStyle)
{
  auto scene = [](Lammps &L, const std::string &compute) {
    fiber_box(L, {0, 0, 0}, {12, 12, 12}, "p p p");
    L.cmds({"bond_style zero", "bond_coeff 1 1.0", "angle_style zero", "angle_coeff 1",
            "special_bonds lj 1 1 1", "pair_style fiber/hertz segmax 2.0",
            "pair_coeff * * 0.5 100.0", compute, "thermo_modify norm no"});
    add_fiber(L, {{4, 5, 5}, {6, 5, 5}, {8, 5, 5}}, 1);
    add_fiber(L, {{5, 4, 5.4}, {5, 6, 5.4}, {5, 8, 5.4}}, 2);
    add_fiber(L, {{1, 10, 1}, {1, 10, 3}}, 3);
  };
  Lammps A(MPI_COMM_SELF), B(MPI_COMM_SELF);
  scene(A, "compute s all fiber/stats 0.5");
  scene(B, "compute s all fiber/stats");
  const auto a = stats(A), b = stats(B);
  for (size_t k = 0; k < a.size(); k++) EXPECT_NEAR(b[k], a[k], 1e-15 * std::fabs(a[k])) << k;
  EXPECT_EQ(b[2], 1.0);

  Lammps C(MPI_COMM_SELF);
  C.cmds({"units lj", "atom_style angle", "atom_modify map array", "boundary p p p",
          "comm_modify cutoff 4.0", "region box block 0 12 0 12 0 12",
          "create_box 2 box bond/types 1 angle/types 1 extra/bond/per/atom 2 "
          "extra/angle/per/atom 3 extra/special/per/atom 6",
          "mass * 1.0", "neighbor 0.3 bin", "thermo_style custom step pe"});
  C.cmds({"bond_style zero", "bond_coeff 1 1.0", "angle_style zero", "angle_coeff 1",
          "special_bonds lj 1 1 1"});
  add_fiber(C, {{4, 5, 5}, {6, 5, 5}, {8, 5, 5}}, 1);
  add_fiber(C, {{1, 10, 1}, {1, 10, 3}}, 2);
  C.cmds({"set atom 4*5 type 2", "pair_style fiber/hertz segmax 2.0", "pair_coeff 1 1 0.5 100.0",
          "pair_coeff 2 2 0.3 100.0", "compute s all fiber/stats", "thermo_modify norm no"});
  const auto c = stats(C);
  const double rho = (PI * 0.25 / 4 * 4.0 + PI * 0.125 / 6 + PI * 0.09 / 4 * 2.0 + PI * 0.027 / 6) /
      (12.0 * 12.0 * 12.0);
  EXPECT_NEAR(c[0], rho, 1e-14 * rho);
}

// a group holding part of a fiber (nodes 1-3 of a 5-node fiber): only the
// segments with both nodes in the group count, so Nf = 1 and the segment
// 3-4, half outside, enters neither rho nor the texture
TEST(ComputeFiberStats, PartialGroupCountsOnlyInnerSegments)
{
  Lammps L(MPI_COMM_SELF);
  fiber_box(L, {0, 0, 0}, {10, 10, 10}, "p p p");
  L.cmds({"bond_style zero", "bond_coeff 1 1.0", "angle_style zero", "angle_coeff 1"});
  add_fiber(L, {{1, 1, 1}, {2, 1, 1}, {3, 1, 1}, {4, 1, 1}, {5, 1, 1}}, 1);
  L.cmds({"group part id 1:3", "compute s part fiber/stats 0.1", "thermo_modify norm no"});
  const auto v = stats(L);
  EXPECT_EQ(v[1], 1.0);
  EXPECT_NEAR(v[0], (PI * 0.01 / 4 * 2.0 + PI * 0.001 / 6) / 1000.0, 1e-15);
}

/* the pair style changed after a run (issue 23): the compute looks for the
   pair style defined now at every evaluation. A new one, which has
   evaluated nothing yet, is an error asking for a run 0, and then gives the
   contact again; with none the contact scene has no contacts (D given),
   and without D or with fmin it is an error */
TEST(ComputeFiberStats, PairStyleChangedAfterRun)
{
  auto scene = [](Lammps &L, const std::string &args) {
    fiber_box(L, {0, 0, 0}, {12, 12, 12}, "p p p");
    L.cmds({"bond_style zero", "bond_coeff 1 1.0", "angle_style zero", "angle_coeff 1",
            "special_bonds lj 1 1 1", "pair_style fiber/hertz segmax 2.0",
            "pair_coeff 1 1 0.5 100.0", "compute s all fiber/stats " + args,
            "thermo_modify norm no"});
    add_fiber(L, {{4, 5, 5}, {6, 5, 5}, {8, 5, 5}}, 1);
    add_fiber(L, {{5, 4, 5.4}, {5, 6, 5.4}, {5, 8, 5.4}}, 2);
    EXPECT_EQ(stats(L)[2], 1.0) << args;
  };
  // the vector evaluated now, outside a run (as write_dump does for local data)
  auto evaluate = [](Lammps &L) {
    try {
      FiberLammps::compute_by_id(L.lmp->modify, "s")->compute_vector();
    } catch (LAMMPS_NS::LAMMPSException &e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  {
    Lammps L(MPI_COMM_SELF);
    scene(L, "0.5");
    L.cmds({"pair_style fiber/hertz/history segmax 2.0", "pair_coeff 1 1 0.5 100.0 0.0"});
    EXPECT_THAT(evaluate(L), HasSubstr("run 0"));
    EXPECT_EQ(stats(L)[2], 1.0);
    L.cmd("pair_style none");
    EXPECT_EQ(evaluate(L), "no error");
    EXPECT_EQ(L.compute_vector("s", 2), 0.0);
  }
  for (const std::string args : {"", "0.5 fmin 1.0"}) {
    Lammps L(MPI_COMM_SELF);
    scene(L, args);
    L.cmd("pair_style none");
    EXPECT_THAT(evaluate(L),
                HasSubstr(args.empty() ? "needs the fiber diameter D"
                                       : "fmin needs pair style fiber/hertz"))
        << args;
  }
}
