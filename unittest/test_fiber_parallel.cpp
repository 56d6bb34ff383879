/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   Same energies, forces and virial on any number of MPI ranks, and after
   write_restart/read_restart and write_data/read_data (pair coefficients
   of both fiber pair styles included). Run by CTest both
   serially and under mpirun -np 2; every rank builds a serial reference on
   MPI_COMM_SELF in the same process and compares with the instance on
   MPI_COMM_WORLD.
------------------------------------------------------------------------- */

#include "lammps_fixture.h"

#include "pair.h"

using namespace FiberTest;

namespace {

struct Result {
  double pe, ebond, eangle, press;
  std::vector<double> f;
};

// random fibers, many of them crossing the periodic boundaries, with
// straight and strongly bent angles, spread over the whole box so that both
// ranks own atoms and bonds/angles straddle the sub-domain boundary
void build(Lammps &L, bool newton_bond = true)
{
  if (!newton_bond) L.cmd("newton on off");
  fiber_box(L, {0, 0, 0}, {8, 7, 6}, "p p p");
  fiber_styles(L, 50.0, 1.0, 3.0);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int m = 1; m <= 12; m++) {
    const Vec3 start = {8 * u(rng), 7 * u(rng), 6 * u(rng)};
    add_fiber(L, random_fiber(rng, start, 4 + m % 3, 1.0, 0.15, m % 4 == 0 ? 0.0 : 2.0), m);
  }
  L.cmd("thermo_style custom step pe ebond eangle press");
  L.cmd("thermo_modify norm no");
}

Result evaluate(Lammps &L)
{
  L.run0();
  return {L.thermo("pe"), L.thermo("ebond"), L.thermo("eangle"), L.thermo("press"), L.gather3("f")};
}

// the same numbers up to summation order: relative 1e-12 on energies and
// pressure, forces 1e-11 absolute (forces are O(10-100))
void expect_same(const Result &a, const Result &b, const char *what)
{
  EXPECT_NEAR(a.pe, b.pe, 1e-12 * std::fabs(a.pe)) << what;
  EXPECT_NEAR(a.ebond, b.ebond, 1e-12 * std::fabs(a.ebond)) << what;
  EXPECT_NEAR(a.eangle, b.eangle, 1e-12 * std::fabs(a.eangle)) << what;
  EXPECT_NEAR(a.press, b.press, 1e-12 * std::fabs(a.press) + 1e-14) << what;
  ASSERT_EQ(a.f.size(), b.f.size()) << what;
  const double df = max_abs_diff(a.f, b.f);
  EXPECT_LT(df, 1e-11) << what;
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) std::printf("  %s: pe %.15g vs %.15g, max |df| = %.3g\n", what, a.pe, b.pe, df);
}

int nprocs()
{
  int n;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

}    // namespace

TEST(FiberParallel, SameAsSerial)
{
  Lammps ref(MPI_COMM_SELF);
  build(ref);
  const Result r = evaluate(ref);
  ASSERT_GT(r.eangle, 1.0);
  ASSERT_GT(r.ebond, 0.1);

  Lammps par(MPI_COMM_WORLD);
  build(par);
  EXPECT_EQ(par.lmp->comm->nprocs, nprocs());
  // the world instance really is distributed when nprocs > 1
  const int nlocal = par.lmp->atom->nlocal;
  if (nprocs() > 1) EXPECT_LT(nlocal, par.natoms());
  const Result p = evaluate(par);
  expect_same(r, p, fmt::format("{} rank(s) vs serial", nprocs()).c_str());

  // single() of both styles (compute bond/local, angle/local) on bonds and
  // angles that cross periodic boundaries and sub-domains: sums equal the
  // energies from compute(), relative 1e-12
  par.cmds({"compute bl all bond/local engpot", "compute al all angle/local eng",
            reduce_local("sb", "sum", "c_bl"), reduce_local("sa", "sum", "c_al"),
            "thermo_style custom step pe ebond eangle press c_sb c_sa",
            "thermo_modify norm no"});    // thermo_style resets norm
  par.run0();
  EXPECT_NEAR(par.compute_scalar("sb"), r.ebond, 1e-12 * r.ebond);
  EXPECT_NEAR(par.compute_scalar("sa"), r.eangle, 1e-12 * r.eangle);
  // and the configuration does have bonds wrapped across the boundaries:
  // consecutive atoms of one fiber (segments ~1 long) stored > 2 apart
  const auto x = ref.gather3("x");
  std::vector<int> mol(ref.natoms());
  lammps_gather_atoms(ref.lmp, (char *) "molecule", 0, 1, mol.data());
  int crossing = 0;
  for (int i = 0; i + 1 < ref.natoms(); i++) {
    double d2 = 0;
    for (int d = 0; d < 3; d++) d2 += std::pow(x[3 * i + d] - x[3 * i + 3 + d], 2);
    if (mol[i] == mol[i + 1] && d2 > 4.0) crossing++;
  }
  EXPECT_GT(crossing, 3);

  // and after a short MD run from slightly perturbed positions (atoms
  // migrate between ranks; the trajectories stay identical to ~1e-12)
  const std::vector<std::string> md = {"velocity all create 0.05 4711 loop geom", "fix nve all nve",
                                       "timestep 0.002", "run 200 post no"};
  ref.cmds(md);
  par.cmds(md);
  const Result r2 = evaluate(ref), p2 = evaluate(par);
  EXPECT_NEAR(r2.pe, p2.pe, 1e-9 * std::fabs(r2.pe));
  EXPECT_LT(max_abs_diff(r2.f, p2.f), 1e-8);
}

// newton_bond off: every rank computes the bonds and angles of its atoms
// itself (the "newton_bond || i < nlocal" branches of compute())
TEST(FiberParallel, NewtonBondOff)
{
  Lammps ref(MPI_COMM_SELF);
  build(ref);
  Lammps par(MPI_COMM_WORLD);
  build(par, false);
  EXPECT_EQ(par.lmp->force->newton_bond, 0);
  expect_same(evaluate(ref), evaluate(par),
              fmt::format("newton_bond off, {} rank(s) vs serial", nprocs()).c_str());
}

TEST(FiberParallel, RestartAndDataFiles)
{
  const std::string dir = temp_dir();
  ASSERT_FALSE(dir.empty());
  Result r;
  {
    Lammps L(MPI_COMM_WORLD);
    build(L);
    r = evaluate(L);
    L.cmd("write_restart " + dir + "/fibers.restart");
    L.cmd("write_data " + dir + "/fibers.data");
  }
  {
    // restart: styles and coefficients come from the file
    Lammps L(MPI_COMM_WORLD);
    L.cmds({"read_restart " + dir + "/fibers.restart",
            "thermo_style custom step pe ebond eangle press", "thermo_modify norm no"});
    EXPECT_STREQ(L.lmp->force->bond_style, "fiber/stretch");
    EXPECT_STREQ(L.lmp->force->angle_style, "fiber/bend");
    expect_same(r, evaluate(L), "after read_restart");
  }
  {
    // data file: the coefficients written by write_data
    Lammps L(MPI_COMM_WORLD);
    L.cmds({"units lj", "atom_style angle", "bond_style fiber/stretch", "angle_style fiber/bend",
            "read_data " + dir + "/fibers.data", "special_bonds lj/coul 0.0 1.0 1.0",
            "thermo_style custom step pe ebond eangle press", "thermo_modify norm no"});
    expect_same(r, evaluate(L), "after read_data");
  }
  remove_dir(dir);
}

/* ---------------------------------------------------------------------- */
// Pair coefficients through write_data and read_data (issue 23: neither
// pair style wrote them). The random fibers of build() on two atom types
// (even fibers of type 2), the 1-2 coefficients mixed, k_t given for type
// 1 only; the data file's Pair Coeffs (pair ii) or PairIJ Coeffs (pair ij).
// After read_data: the same coefficients (1e-14 relative: 15 digits in the
// file), energy and forces to 1e-12, also once a shift of fiber 1 has
// loaded the friction springs (k_t and gamma_S enter).
namespace {

void build_two_types(Lammps &L, const std::string &pair_style,
                     const std::vector<std::string> &coeffs)
{
  L.cmds({"units lj", "atom_style angle", "atom_modify map array", "boundary p p p",
          "comm_modify cutoff 4.0", "region box block 0 8 0 7 0 6",
          "create_box 2 box bond/types 1 angle/types 1 extra/bond/per/atom 2 "
          "extra/angle/per/atom 3 extra/special/per/atom 6",
          "mass * 1.0", "neighbor 0.3 bin", "neigh_modify every 1 delay 0 check yes"});
  fiber_styles(L, 50.0, 1.0, 3.0);
  L.cmds({"special_bonds lj 1 1 1", "pair_style " + pair_style});
  L.cmds(coeffs);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int m = 1; m <= 12; m++) {
    const Vec3 start = {8 * u(rng), 7 * u(rng), 6 * u(rng)};
    add_fiber(L, random_fiber(rng, start, 4 + m % 3, 1.0, 0.15, m % 4 == 0 ? 0.0 : 2.0), m);
  }
  L.cmds({"group even molecule 2 4 6 8 10 12", "set group even type 2",
          "thermo_style custom step pe ebond eangle press", "thermo_modify norm no"});
}

std::vector<double> pair_coeffs(Lammps &L, const std::vector<std::string> &names)
{
  std::vector<double> c;
  for (const auto &name : names) {
    int dim;
    auto **m = (double **) L.lmp->force->pair->extract(name.c_str(), dim);
    for (int i = 1; i <= 2; i++)
      for (int j = 1; j <= 2; j++) c.push_back(m[i][j]);
  }
  return c;
}

void expect_same_to_1e12(const Result &a, const Result &b, const std::string &what)
{
  EXPECT_NEAR(a.pe, b.pe, 1e-12 * std::fabs(a.pe)) << what;
  ASSERT_EQ(a.f.size(), b.f.size()) << what;
  EXPECT_LT(max_abs_diff(a.f, b.f), 1e-12) << what;
}

}    // namespace

TEST(FiberParallel, PairCoeffsInDataFiles)
{
  const std::string dir = temp_dir();
  ASSERT_FALSE(dir.empty());
  const std::vector<std::string> hertz = {"pair_coeff 1 1 0.5 50", "pair_coeff 2 2 0.4 80"},
                                 history = {"pair_coeff 1 1 0.5 50 0.5 20",
                                            "pair_coeff 2 2 0.4 80 0.3"};
  const std::vector<std::string> shift = {"group one molecule 1",
                                          "displace_atoms one move 0.02 0.01 0 units box"};
  for (const std::string style : {"fiber/hertz", "fiber/hertz/history"}) {
    const bool friction = style == "fiber/hertz/history";
    const std::vector<std::string> names = friction
        ? std::vector<std::string>{"d", "kn", "gamma", "kt"}
        : std::vector<std::string>{"d", "kn"};
    for (const std::string mode : {"ii", "ij"}) {
      const std::string what = style + ", pair " + mode, file = dir + "/pair.data";
      Result r0, r1;
      std::vector<double> c;
      {
        Lammps L(MPI_COMM_WORLD);
        build_two_types(L, style, friction ? history : hertz);
        r0 = evaluate(L);
        c = pair_coeffs(L, names);
        L.cmd("write_data " + file + " pair " + mode);
        L.cmds(shift);
        r1 = evaluate(L);
      }
      ASSERT_GT(r0.pe - r0.ebond - r0.eangle, 1.0) << what;    // contacts to compare
      Lammps L(MPI_COMM_WORLD);
      L.cmds({"units lj", "atom_style angle", "atom_modify map array", "comm_modify cutoff 4.0",
              "bond_style fiber/stretch", "angle_style fiber/bend", "special_bonds lj 1 1 1",
              "pair_style " + style, "read_data " + file, "neighbor 0.3 bin",
              "neigh_modify every 1 delay 0 check yes",
              "thermo_style custom step pe ebond eangle press", "thermo_modify norm no"});
      const Result s0 = evaluate(L);
      const std::vector<double> cr = pair_coeffs(L, names);
      ASSERT_EQ(cr.size(), c.size());
      for (size_t k = 0; k < c.size(); k++) EXPECT_NEAR(cr[k], c[k], 1e-14 * c[k]) << what << k;
      expect_same_to_1e12(r0, s0, what);
      L.cmds(shift);
      expect_same_to_1e12(r1, evaluate(L), what + ", springs loaded");
      // the energy in the springs (pvector[4]) is what k_t acts on
      if (friction) EXPECT_GT(L.lmp->force->pair->pvector[4], 0.0) << what;
    }
  }
  remove_dir(dir);
}
