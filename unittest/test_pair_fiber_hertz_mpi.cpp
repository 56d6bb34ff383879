/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   pair_style fiber/hertz gives the same forces, energy, contact count and
   virial (global and per-atom sums) on any number of MPI ranks and with
   newton_pair on or off. Run by CTest serially and under mpirun with 2, 3
   and 4 ranks (3, an uneven count: slabs of a third of the box in x, y or
   z, and ghost regions deeper than a slab of 5/3); every rank builds
   a serial newton-on reference on MPI_COMM_SELF and compares the instances
   on MPI_COMM_WORLD (several processor grids, newton on and off) with it.
   Fibers straddle the periodic boundaries and the processor boundaries.
------------------------------------------------------------------------- */

#include "lammps_fixture.h"

#include "pair.h"

using namespace FiberTest;

namespace {

const Vec3 BOX = {7.0, 6.0, 5.0};

struct Result {
  double e, ncontact;
  std::array<double, 6> p;     // pxx pyy pzz pxy pxz pyz
  double pe_atom_sum;          // sum of compute pe/atom pair
  std::array<double, 6> sa;    // sums of compute stress/atom NULL pair
  std::vector<double> f;
  bool peratom = false;
};

double ncontacts(Lammps &L)
{
  auto *v = (double *) lammps_extract_compute(L.lmp, "p", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  return v ? v[0] : -1.0;
}

double global_scalar(Lammps &L, const char *id)
{
  auto *v = (double *) lammps_extract_compute(L.lmp, id, LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR);
  return v ? *v : -1e300;
}

// 60 random fibers of 4 segments in a periodic 7 x 6 x 5 box (nodes wrapped
// into the box, so many segments cross the periodic boundaries), bonds and
// angles zero, D = 0.6, k_n = 100, a few hundred contacts
void build(Lammps &L, const std::string &newton, const std::string &procs, bool peratom)
{
  L.cmd("newton " + newton);
  if (!procs.empty()) L.cmd("processors " + procs);
  fiber_box(L, {0, 0, 0}, BOX, "p p p");
  L.cmds({"bond_style zero", "bond_coeff 1 1.0", "angle_style zero", "angle_coeff 1",
          "special_bonds lj 1 1 1", "pair_style fiber/hertz segmax 1.3",
          "pair_coeff 1 1 0.6 100.0"});
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int m = 1; m <= 60; m++) {
    const Vec3 start = {BOX[0] * u(rng), BOX[1] * u(rng), BOX[2] * u(rng)};
    add_fiber(L, random_fiber(rng, start, 4, 1.0, 0.1, 1.0), m);
  }
  L.cmd("compute p all pair fiber/hertz");
  if (peratom) {
    L.cmds({"compute pea all pe/atom pair", "compute sa all stress/atom NULL pair",
            "compute spe all reduce sum c_pea",
            "compute ssa all reduce sum c_sa[1] c_sa[2] c_sa[3] c_sa[4] c_sa[5] c_sa[6]",
            "thermo_style custom step pe evdwl pxx pyy pzz pxy pxz pyz c_p[1] c_spe c_ssa[1]"});
  } else
    L.cmd("thermo_style custom step pe evdwl pxx pyy pzz pxy pxz pyz c_p[1]");
  L.cmd("thermo_modify norm no");
}

Result evaluate(Lammps &L)
{
  L.run0();
  Result r;
  r.e = L.thermo("evdwl");
  r.ncontact = ncontacts(L);
  const char *pk[6] = {"pxx", "pyy", "pzz", "pxy", "pxz", "pyz"};
  for (int k = 0; k < 6; k++) r.p[k] = L.thermo(pk[k]);
  r.peratom = lammps_has_id(L.lmp, "compute", "spe");
  if (r.peratom) {
    r.pe_atom_sum = global_scalar(L, "spe");
    auto *v = (double *) lammps_extract_compute(L.lmp, "ssa", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
    for (int k = 0; k < 6; k++) r.sa[k] = v ? v[k] : -1e300;
  }
  r.f = L.gather3("f");
  return r;
}

int me()
{
  int m;
  MPI_Comm_rank(MPI_COMM_WORLD, &m);
  return m;
}

int nprocs()
{
  int n;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

// 1e-10 relative, as required; the differences are summation order only
// (~1e-14), so this has a wide margin and still catches any missed or
// doubled contact (one contact changes E by >= 1e-8 relative here)
void expect_same(const Result &a, const Result &b, const std::string &what)
{
  const double tol = 1e-10;
  EXPECT_EQ(a.ncontact, b.ncontact) << what;
  EXPECT_NEAR(a.e, b.e, tol * std::fabs(b.e)) << what;
  double pscale = 0.0, fscale = 0.0;
  for (double v : b.p) pscale = std::max(pscale, std::fabs(v));
  for (double v : b.f) fscale = std::max(fscale, std::fabs(v));
  for (int k = 0; k < 6; k++) EXPECT_NEAR(a.p[k], b.p[k], tol * pscale) << what << " p" << k;
  ASSERT_EQ(a.f.size(), b.f.size()) << what;
  const double df = max_abs_diff(a.f, b.f);
  EXPECT_LE(df, tol * fscale) << what;
  // per-atom tallies add up to the global ones
  if (a.peratom) {
    EXPECT_NEAR(a.pe_atom_sum, a.e, tol * std::fabs(a.e)) << what << " pe/atom";
    const double V = BOX[0] * BOX[1] * BOX[2];
    for (int k = 0; k < 6; k++)
      EXPECT_NEAR(a.sa[k], -a.p[k] * V, tol * pscale * V) << what << " stress/atom " << k;
  }
  if (me() == 0)
    std::printf("  %-28s E %.15g (ref %.15g) contacts %g, max|df|/max|f| = %.3g\n", what.c_str(),
                a.e, b.e, a.ncontact, df / fscale);
}

}    // namespace

TEST(PairFiberHertzMPI, SameOnAnyRanksAndNewton)
{
  Lammps ref(MPI_COMM_SELF);
  build(ref, "on", "", true);
  const Result r = evaluate(ref);
  ASSERT_GE(r.ncontact, 200.0);

  // the geometry really straddles the boundaries: bonds across the periodic
  // boundary in x (|dx| > L/2 between bonded nodes) and across the
  // processor boundaries of the x-split grids, x = L/2 (2 and 4 ranks) and
  // x = L/3 and 2 L/3 (3 ranks)
  const std::vector<double> x = ref.gather3("x");
  int nper = 0;
  std::array<int, 3> nmid{};
  const std::array<double, 3> planes = {BOX[0] / 2, BOX[0] / 3, 2 * BOX[0] / 3};
  for (int m = 0; m < 60; m++)
    for (int k = 0; k < 4; k++) {
      const int i = 5 * m + k, j = i + 1;
      const double xi = x[3 * i], xj = x[3 * j];
      if (std::fabs(xi - xj) > BOX[0] / 2)
        nper++;
      else
        for (int p = 0; p < 3; p++)
          if ((xi - planes[p]) * (xj - planes[p]) < 0) nmid[p]++;
    }
  EXPECT_GE(nper, 5);
  for (int p = 0; p < 3; p++) EXPECT_GE(nmid[p], 5) << "bonds across x = " << planes[p];

  // the serial newton-off instance against the reference
  {
    Lammps L(MPI_COMM_SELF);
    build(L, "off", "", false);
    expect_same(evaluate(L), r, "serial newton off");
  }
  const int np = nprocs();
  std::vector<std::string> grids = {""};
  if (np == 2) grids = {"2 1 1", "1 1 2"};
  if (np == 3) grids = {"3 1 1", "1 3 1", "1 1 3"};
  if (np == 4) grids = {"2 2 1", "1 2 2", "4 1 1"};
  for (const auto &g : grids)
    for (const char *newton : {"on", "off"}) {
      Lammps L(MPI_COMM_WORLD);
      build(L, newton, g, std::string(newton) == "on");
      expect_same(evaluate(L), r,
                  fmt::format("np {} grid '{}' newton {}", np, g.empty() ? "auto" : g, newton));
      // and after atoms moved a little (migration, re-neighboring)
      std::vector<double> xs = L.gather3("x");
      std::mt19937 rng(17);
      std::uniform_real_distribution<double> u(-0.05, 0.05);
      for (auto &c : xs) c += u(rng);
      L.scatter_x(xs);
      ref.scatter_x(xs);
      const Result rr = evaluate(ref);
      expect_same(evaluate(L), rr, fmt::format("np {} grid '{}' newton {} moved", np, g, newton));
      ref.scatter_x(x);
    }
}

// newton off with per-atom energy and virial (compute pe/atom, stress/atom):
// the style's reverse communication of ghost forces packs 3 + 1 + 6 = 10
// doubles per ghost atom (pack_reverse_comm), but it sets only comm_reverse
// (used with newton on); with newton off LAMMPS sizes the communication
// buffers from Pair::comm_reverse_off (Comm::init: "if (force->newton == 0)
// maxreverse = 0; maxreverse = MAX(maxreverse, pair->comm_reverse_off)"),
// which must therefore be 10 too (regression: left at 0, the packed data
// overran CommBrick's buffers and corrupted the heap on 2 and 4 ranks).
TEST(PairFiberHertzMPI, CommReverseOffCoversGhostData)
{
  Lammps L(MPI_COMM_WORLD);
  build(L, "off", "", true);
  L.run0();
  EXPECT_GE(L.lmp->force->pair->comm_reverse_off, 10)
      << "pack_reverse_comm writes up to 10 doubles per ghost with newton off";
}

// the same comparison as above with per-atom tallies and newton off, on the
// automatic grid and on 2 or 3 slabs in x
TEST(PairFiberHertzMPI, PerAtomNewtonOff)
{
  Lammps ref(MPI_COMM_SELF);
  build(ref, "on", "", true);
  const Result r = evaluate(ref);
  for (const char *g : {"", "2 1 1", "3 1 1"}) {
    if (std::string(g) == "2 1 1" && nprocs() != 2) continue;
    if (std::string(g) == "3 1 1" && nprocs() != 3) continue;
    Lammps L(MPI_COMM_WORLD);
    build(L, "off", g, true);
    expect_same(evaluate(L), r, fmt::format("per-atom newton off grid '{}'", g));
  }
}
