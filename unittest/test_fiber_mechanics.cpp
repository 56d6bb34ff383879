/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   Mechanics of whole fibers relaxed with LAMMPS's minimizer, against the
   exact results of the discrete model (MODEL.md): cantilever deflection and
   Euler buckling of a periodic chain.
------------------------------------------------------------------------- */

#include "lammps_fixture.h"

using namespace FiberTest;

namespace {

class CantileverTest : public ::testing::TestWithParam<int> {};

}    // namespace

// Clamp the first segment (nodes 0 and 1: fix setforce 0 0 0), push the tip
// sideways with F (fix addforce, its energy -F.x included for the
// minimizer), relax with FIRE to a force norm of 1e-14 (CG's line searches
// treat energy changes below LAMMPS's absolute EMACH = 1e-8 as zero, and the
// energies here are ~1e-10: CG stops after a few iterations). Exact discrete result in the linear regime:
// deflection = F L^3/(3 kappa), kappa = K_B l0/((1-1/N)(1-1/(2N))).
// Stiffnesses from a solid cylinder: K_S = E_F pi D^2 l0/4 and
// K_S/K_B = 16 (l0/D)^2, so kappa -> E_F I (I = pi D^4/64) as N grows.
// F is chosen for deflection/L = 1e-3: geometric nonlinearity is
// O((1e-3)^2) relative and the axial strain O(F/K_S) ~ 1e-8, so the formula
// is exact to ~1e-5; the tolerance of 1% is the issue's, the measured error
// is printed (and held below 1e-4 as well).
TEST_P(CantileverTest, TipDeflection)
{
  const int n = GetParam();
  const double l0 = 0.5, D = 0.02, EF = 1.0e4;
  const double ks = EF * M_PI * D * D * l0 / 4.0;
  const double kb = ks / (16.0 * (l0 / D) * (l0 / D));
  const double L = n * l0;
  const double kappa = kb * l0 / ((1.0 - 1.0 / n) * (1.0 - 1.0 / (2.0 * n)));
  const double target = 1e-3 * L;
  const double F = 3.0 * kappa * target / (L * L * L);

  Lammps Lm(MPI_COMM_SELF);
  fiber_box(Lm, {-1, -2, -2}, {L + 1, 2, 2}, "f f f");
  fiber_styles(Lm, ks, l0, kb);
  std::vector<Vec3> nodes;
  for (int k = 0; k <= n; k++) nodes.push_back({k * l0, 0.0, 0.0});
  add_fiber(Lm, nodes, 1);
  Lm.cmds({"group clamp id 1 2", fmt::format("group tip id {}", n + 1),
           "fix clamp clamp setforce 0.0 0.0 0.0",
           fmt::format("fix push tip addforce 0.0 {:.17g} 0.0", F), "fix_modify push energy yes",
           "timestep 0.02", "min_style fire", "minimize 0.0 1.0e-14 1000000 1000000"});
  const auto x = Lm.gather3("x");
  const double defl = x[3 * n + 1];
  const double expected = F * L * L * L / (3.0 * kappa);
  const double rel = std::fabs(defl - expected) / expected;
  const double EI = EF * M_PI * D * D * D * D / 64.0;
  std::printf("  N = %2d: deflection %.10g, F L^3/(3 kappa) = %.10g, rel. error %.2e;"
              " kappa/(E_F I) = %.4f\n",
              n, defl, expected, rel, kappa / EI);
  EXPECT_LT(rel, 0.01);
  EXPECT_LT(rel, 1e-4);
  // the clamp held and nothing moved out of plane
  EXPECT_EQ(x[0], 0.0);
  EXPECT_EQ(x[3], l0);
  EXPECT_EQ(x[4], 0.0);
  for (int k = 0; k <= n; k++) EXPECT_EQ(x[3 * k + 2], 0.0);
  // K_S/K_B = 16 (l0/D)^2 reproduces E_F I = K_B l0
  EXPECT_NEAR(kb * l0, EI, 1e-12 * EI);
}

INSTANTIATE_TEST_SUITE_P(FiberMechanics, CantileverTest, ::testing::Values(2, 4, 8, 16),
                         [](const ::testing::TestParamInfo<int> &p) {
                           return "N" + std::to_string(p.param);
                         });

namespace {

struct BucklingCase {
  int n;
  double load;    // F / F_c
};

class BucklingTest : public ::testing::TestWithParam<BucklingCase> {};

}    // namespace

// A straight chain of 2N segments closed across a periodic cell of length
// 2L = 2N l, compressed uniformly to bond length l (force F = K_S (l0 - l)/
// l0^2), with a random transverse perturbation of 1e-4 l0 on every node,
// relaxed with CG. Exact threshold of the discrete model:
// F_c = K_S/(2 l0) (1 - sqrt(1 - 16 (K_B/K_S) sin^2(pi/(2N)))).
// K_B/K_S is chosen so that the square root's argument is 1/2: then F_c is
// 17% above its small-K_B limit (Euler, pi^2 kappa/L^2 with kappa ~ K_B l0),
// so loads of 0.9 F_c and 1.1 F_c also tell the exact formula from Euler's.
// Straight: transverse deviation after relaxation < 1e-7 l0 (perturbation
// decays); buckled: > 0.05 l0 (the post-buckling amplitude at 1.1 F_c is
// ~ (2N/pi) sqrt(strain excess) ~ 0.3-0.7 l0).
TEST_P(BucklingTest, StableBelowBuckledAbove)
{
  const int n = GetParam().n;
  const double load = GetParam().load;
  const double l0 = 1.0, kb = 1.0;
  const double s2 = std::pow(std::sin(M_PI / (2.0 * n)), 2);
  const double ks = 32.0 * s2 * kb;    // 16 (K_B/K_S) s2 = 1/2
  const double Fc = ks / (2.0 * l0) * (1.0 - std::sqrt(1.0 - 16.0 * (kb / ks) * s2));
  const double F = load * Fc;
  const double l = l0 - F * l0 * l0 / ks;
  const double Lbox = 2 * n * l;

  Lammps Lm(MPI_COMM_SELF);
  fiber_box(Lm, {0, -5, -5}, {Lbox, 5, 5}, "p p p");
  fiber_styles(Lm, ks, l0, kb);
  std::mt19937 rng(7 + n);
  std::uniform_real_distribution<double> u(-1e-4, 1e-4);
  std::vector<Vec3> nodes;
  for (int k = 0; k < 2 * n; k++) nodes.push_back({(k + 0.5) * l, u(rng), u(rng)});
  add_fiber(Lm, nodes, 1, true);
  Lm.cmds({"compute bl all bond/local force", reduce_local("fmax", "max", "c_bl"),
           reduce_local("fmin", "min", "c_bl"),
           "thermo_style custom step pe ebond eangle c_fmax c_fmin", "thermo_modify norm no"});
  Lm.run0();
  // the compressed straight chain carries F in every bond (force is -dE/dr > 0
  // under compression)
  EXPECT_NEAR(Lm.compute_scalar("fmin"), F, 1e-3 * F);
  Lm.cmds({"min_style cg", "minimize 0.0 1.0e-12 100000 1000000"});
  const auto x = Lm.gather3("x");
  double ym = 0, zm = 0;
  for (int k = 0; k < 2 * n; k++) {
    ym += x[3 * k + 1] / (2 * n);
    zm += x[3 * k + 2] / (2 * n);
  }
  double dev = 0.0;
  for (int k = 0; k < 2 * n; k++)
    dev = std::max(dev, std::hypot(x[3 * k + 1] - ym, x[3 * k + 2] - zm));
  std::printf("  N = %d, F/F_c = %.2f (F_c = %.6g, Euler pi^2 K_B l0/L^2 = %.6g): "
              "max transverse deviation %.3g l0, bond force %.6g..%.6g\n",
              n, load, Fc, M_PI * M_PI * kb * l0 / std::pow(n * l0, 2), dev,
              Lm.compute_scalar("fmin"), Lm.compute_scalar("fmax"));
  if (load < 1.0) {
    EXPECT_LT(dev, 1e-7 * l0);
  } else {
    EXPECT_GT(dev, 0.05 * l0);
    // buckling relieves the imposed compression: the bond force drops below
    // the load, back to F_c within 10% (the post-buckling bonds lengthen,
    // F l ~ 4 K_B sin^2(pi/2N) keeps F 6% under F_c at these loads)
    EXPECT_LT(Lm.compute_scalar("fmax"), F);
    EXPECT_NEAR(Lm.compute_scalar("fmax"), Fc, 0.10 * Fc);
  }
}

INSTANTIATE_TEST_SUITE_P(FiberMechanics, BucklingTest,
                         ::testing::Values(BucklingCase{4, 0.9}, BucklingCase{4, 1.1},
                                           BucklingCase{8, 0.9}, BucklingCase{8, 1.1}),
                         [](const ::testing::TestParamInfo<BucklingCase> &p) {
                           return "N" + std::to_string(p.param.n) +
                               (p.param.load < 1 ? "_below" : "_above");
                         });
