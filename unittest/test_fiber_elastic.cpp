/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   bond_style fiber/stretch and angle_style fiber/bend inside LAMMPS:
   forces = -grad E by central finite differences, the virial, single()
   through compute bond/local and angle/local, and the stretching of one
   segment against E_F = 4 K_S/(pi D^2 l0).
------------------------------------------------------------------------- */

#include "lammps_fixture.h"

#include "compute.h"
#include "fiber_compat.h"
#include "modify.h"

using namespace FiberTest;

namespace {

const double KS = 100.0, L0 = 1.0, KB = 2.0;

// random fibers plus an exactly straight one (bonds stretched and
// compressed) and one with a nearly folded angle (theta = pi - 1e-3),
// all well inside a box so that no bond crosses a boundary
void build_configuration(Lammps &L, const std::string &periodicity)
{
  fiber_box(L, {-20, -20, -20}, {20, 20, 20}, periodicity);
  fiber_styles(L, KS, L0, KB);
  std::mt19937 rng(2021);
  add_fiber(L, random_fiber(rng, {-5, -5, -5}, 5, L0, 0.2, 1.0), 1);
  add_fiber(L, random_fiber(rng, {4, -4, 3}, 4, L0, 0.2, 2.5), 2);
  // straight along (1,2,2)/3, segment lengths 0.9, 1.1, 1.0
  add_fiber(L, {{0, 0, 0}, {0.3, 0.6, 0.6}, {2.0 / 3, 4.0 / 3, 4.0 / 3}, {1, 2, 2}}, 3);
  // folded: second segment goes back at theta = pi - 1e-3 (third node 1e-3 off
  // the first segment), then a generic turn
  const double t = M_PI - 1e-3;
  add_fiber(L,
            {{-6, 5, 0},
             {-5, 5, 0},
             {-5 + 0.95 * std::cos(t), 5 + 0.95 * std::sin(t), 0},
             {-5.5, 6, 0.5}},
            4);
}

}    // namespace

// F = -dE/dx, central differences with h = 1e-6 on every coordinate of every
// atom. Rounding: eps*E/h ~ 1e-16*30/1e-6 = 3e-9. Truncation h^2 E'''/6:
// ~1e-12 relative for the smooth terms; at the nearly folded angle theta^2
// has a cone point at pi, but it is linear in the in-plane rotation and even
// in the out-of-plane one, so along the coordinate axes E''' ~ K_B/delta
// (delta = 1e-3): ~1e-12*2/1e-3 = 2e-9. Tolerance 1e-7 (forces are O(10)).
TEST(FiberElastic, ForcesAreMinusEnergyGradient)
{
  Lammps L(MPI_COMM_SELF);
  build_configuration(L, "p p p");
  const double e0 = L.energy();
  ASSERT_GT(e0, 1.0);    // nontrivial configuration
  const auto f = L.gather3("f");
  const auto x0 = L.gather3("x");
  const double h = 1e-6;
  double worst = 0.0, fmax = 0.0;
  int iworst = -1;
  for (size_t k = 0; k < x0.size(); k++) {
    auto x = x0;
    x[k] = x0[k] + h;
    L.scatter_x(x);
    const double ep = L.energy();
    x[k] = x0[k] - h;
    L.scatter_x(x);
    const double em = L.energy();
    const double fd = -(ep - em) / (2 * h);
    if (std::fabs(fd - f[k]) > worst) {
      worst = std::fabs(fd - f[k]);
      iworst = (int) k;
    }
    fmax = std::max(fmax, std::fabs(f[k]));
  }
  std::printf("  %d atoms, max |F| = %.4g, max |F + dE/dx| = %.3g (coordinate %d)\n", L.natoms(),
              fmax, worst, iworst);
  EXPECT_LT(worst, 1e-7);
  EXPECT_GT(fmax, 1.0);

  // the straight fiber (atoms 12-15): bending forces vanish, the bond forces
  // are along the fiber; the net force and torque on every fiber vanish
  L.scatter_x(x0);
  L.energy();
  const auto ff = L.gather3("f");
  const double u[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3};
  for (int i = 11; i < 15; i++) {
    const double along = ff[3 * i] * u[0] + ff[3 * i + 1] * u[1] + ff[3 * i + 2] * u[2];
    for (int d = 0; d < 3; d++) EXPECT_NEAR(ff[3 * i + d], along * u[d], 1e-12);
  }
  double net[3] = {0, 0, 0};
  for (int i = 0; i < L.natoms(); i++)
    for (int d = 0; d < 3; d++) net[d] += ff[3 * i + d];
  for (int d = 0; d < 3; d++) EXPECT_NEAR(net[d], 0.0, 1e-11);
}

// Virial: in a periodic box with every fiber inside (no bond crosses a
// boundary) W_ab = sum_i x_ia f_ib; compute pressure NULL virial gives
// W_ab/V (lj units). Relative 1e-12: both are sums of the same O(100)
// products, differing only by rounding.
TEST(FiberElastic, VirialMatchesForces)
{
  Lammps L(MPI_COMM_SELF);
  build_configuration(L, "p p p");
  L.cmds({"compute vir all pressure NULL virial",
          "thermo_style custom step pe c_vir[1] c_vir[2] c_vir[3] c_vir[4] c_vir[5] c_vir[6]",
          "thermo_modify norm no"});
  L.run0();
  const auto x = L.gather3("x");
  const auto f = L.gather3("f");
  const double vol = 40.0 * 40.0 * 40.0;
  const int ab[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  double scale = 0.0;
  for (size_t k = 0; k < x.size(); k++) scale += std::fabs(x[k] * f[k]);
  for (int c = 0; c < 6; c++) {
    double w = 0.0;
    for (int i = 0; i < L.natoms(); i++) w += x[3 * i + ab[c][0]] * f[3 * i + ab[c][1]];
    const double wl = L.compute_vector("vir", c) * vol;
    EXPECT_NEAR(wl, w, 1e-12 * scale) << "component " << c;
    std::printf("  W[%d] lammps %.12g  sum x f %.12g\n", c, wl, w);
  }
  // the trace is nonzero: bonds are strained
  EXPECT_GT(std::fabs(L.compute_vector("vir", 0)), 1e-6);
}

// single() of both styles through compute bond/local and angle/local equals
// the closed forms at the actual geometry; the sums equal the thermo energies.
TEST(FiberElastic, SingleMatchesCompute)
{
  Lammps L(MPI_COMM_SELF);
  build_configuration(L, "p p p");
  L.cmds({"compute bl all bond/local dist engpot force", "compute al all angle/local theta eng",
          reduce_local("sb", "sum", "c_bl[2]"), reduce_local("sa", "sum", "c_al[2]"),
          "thermo_style custom step pe ebond eangle c_sb c_sa", "thermo_modify norm no"});
  L.run0();
  // sum of single() energies equals the energies tallied by compute()
  EXPECT_NEAR(L.compute_scalar("sb"), L.thermo("ebond"), 1e-12 * L.thermo("ebond"));
  EXPECT_NEAR(L.compute_scalar("sa"), L.thermo("eangle"), 1e-12 * L.thermo("eangle"));
  EXPECT_GT(L.thermo("eangle"), 0.1);

  auto *bl = (double **) lammps_extract_compute(L.lmp, "bl", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY);
  auto *al = (double **) lammps_extract_compute(L.lmp, "al", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY);
  ASSERT_NE(bl, nullptr);
  ASSERT_NE(al, nullptr);
  const int nb = FiberLammps::compute_by_id(L.lmp->modify, "bl")->size_local_rows;
  const int na = FiberLammps::compute_by_id(L.lmp->modify, "al")->size_local_rows;
  EXPECT_EQ(nb, 5 + 4 + 3 + 3);
  EXPECT_EQ(na, 4 + 3 + 2 + 2);
  for (int n = 0; n < nb; n++) {
    const double l = bl[n][0], strain = (l - L0) / L0;
    EXPECT_NEAR(bl[n][1], 0.5 * KS * strain * strain, 1e-13 * KS);
    // compute bond/local "force" is -dE/dr: -K_S (l - l0)/l0^2
    EXPECT_NEAR(bl[n][2], -KS * (l - L0) / (L0 * L0), 1e-12 * KS);
  }
  // angle/local theta is LAMMPS's angle at the middle atom, pi - bend angle
  double maxbend = 0.0;
  for (int n = 0; n < na; n++) {
    const double bend = M_PI - al[n][0] * M_PI / 180.0;
    maxbend = std::max(maxbend, bend);
    // theta from acos in compute angle/local loses ~1e-8 near straight:
    // compare energies with an absolute 1e-7*K_B
    EXPECT_NEAR(al[n][1], 0.5 * KB * bend * bend, 1e-7 * KB);
  }
  EXPECT_NEAR(maxbend, M_PI - 1e-3, 1e-6);    // the folded angle is present
}

// One segment of a fiber of diameter D, Young's modulus E_F:
// K_S = E_F pi D^2 l0/4 must give the force E_F A strain (A = pi D^2/4) and
// the energy E_F A l0 strain^2/2, i.e. force K_S (l - l0)/l0^2. Checked on
// the atoms' forces, the thermo energy and bond single() for stretch and
// compression. Relative 1e-12 (a few roundings).
TEST(FiberElastic, SingleSegmentStretching)
{
  const double EF = 3.0e3, D = 0.05, l0 = 0.7;
  const double ks = EF * M_PI * D * D * l0 / 4.0;
  const double area = M_PI * D * D / 4.0;
  for (double strain : {1e-3, 0.02, -0.05}) {
    Lammps L(MPI_COMM_SELF);
    fiber_box(L, {-5, -5, -5}, {5, 5, 5}, "f f f");
    fiber_styles(L, ks, l0, 1.0);
    const double l = l0 * (1 + strain);
    const double dir[3] = {2.0 / 7, 3.0 / 7, 6.0 / 7};
    add_fiber(L, {{0.1, 0.2, 0.3}, {0.1 + l * dir[0], 0.2 + l * dir[1], 0.3 + l * dir[2]}}, 1);
    L.cmds({"compute bl all bond/local engpot force", "thermo_style custom step pe ebond",
            "thermo_modify norm no"});
    const double e = L.energy();
    EXPECT_NEAR(e, 0.5 * EF * area * l0 * strain * strain, 1e-12 * std::fabs(e));
    EXPECT_NEAR(e, 0.5 * ks * strain * strain, 1e-12 * std::fabs(e));
    const auto f = L.gather3("f");
    // force on the second atom: -(E_F A strain) along dir (pulled back if stretched)
    const double fmag = EF * area * strain;
    EXPECT_NEAR(fmag, ks * (l - l0) / (l0 * l0), 1e-12 * std::fabs(fmag));
    for (int d = 0; d < 3; d++) {
      EXPECT_NEAR(f[3 + d], -fmag * dir[d], 1e-12 * std::fabs(fmag));
      EXPECT_NEAR(f[d], fmag * dir[d], 1e-12 * std::fabs(fmag));
    }
    auto *bl = (double **) lammps_extract_compute(L.lmp, "bl", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY);
    ASSERT_NE(bl, nullptr);
    EXPECT_NEAR(bl[0][0], 0.5 * ks * strain * strain, 1e-12 * std::fabs(e));
    EXPECT_NEAR(bl[0][1], -fmag, 1e-12 * std::fabs(fmag));
    // E_F recovered from K_S
    EXPECT_NEAR(4 * ks / (M_PI * D * D * l0), EF, 1e-12 * EF);
  }
}
