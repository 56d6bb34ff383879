/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   pair_style fiber/hertz/history (static Coulomb friction springs kept in
   fix neigh/history), serial LAMMPS instance:
     - threshold: a short fiber loaded with F_n onto a fixed fiber sticks
       for T = 0.9 gamma_S F_n (displacement T/k_t) and slides for
       T = 1.1 gamma_S F_n, gamma_S in {0.1, 0.5, 0.8}, 90 and 45 degrees
     - stick-slip: quasi-static pull, saw-tooth peaks = gamma_S F_n (1%)
     - objectivity: rigid rotations up to 90 degrees and translations give
       no tangential force (frictionless forces), a loaded spring keeps
       its energy
     - history survives neighbor rebuilds (every step vs never)
     - Coulomb bound |F_t| <= gamma_S F_n for every spring after every force
       evaluation of a dense sheared assembly (recomputed independently from
       the history in fix neigh/history)
     - gamma_S = 0 reproduces fiber/hertz bit for bit
     - the history copy of a pair's second atom (transfer_history) keeps
       the stick flag and swaps the anchors
     - bad input errors
   The minimizer is min_style fire (no line search: every force
   evaluation is at an accepted point); MinimizersAndSpringHistory checks
   that, and the warning for hftn; TrialEvaluationsLeaveNoTrace and
   DiscardedTrialSpringStaysGone check that cg's trial evaluations do not
   move, break or make springs; SpringTableStaysCompact that the springs
   which break and form again between builds do not pile up.
------------------------------------------------------------------------- */

#include "coulomb_check.h"
#include "lammps_fixture.h"

#include "atom.h"
#include "domain.h"
#include "fiber_compat.h"
#include "fiber_geometry.h"
#include "fix_external.h"
#include "fix_fiber_springs.h"
#include "force.h"
#include "min.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_fiber_hertz_history.h"
#include "update.h"

#include <cstdio>
#include <fstream>

using namespace FiberTest;
using ::testing::HasSubstr;

namespace {

/* box, zero bond/angle styles (bond equilibrium 1), special_bonds lj 1 1 1,
   pair style and coefficients, compute P = pair diagnostics */
void friction_setup(Lammps &L, const Vec3 &lo, const Vec3 &hi, const std::string &periodicity,
                    const std::string &pair_style, const std::string &coeff, bool elastic = false)
{
  fiber_box(L, lo, hi, periodicity);
  if (elastic)
    fiber_styles(L, 200.0, 1.0, 1.0);
  else
    L.cmds({"bond_style zero", "bond_coeff 1 1.0", "angle_style zero", "angle_coeff 1"});
  L.cmds({"special_bonds lj 1 1 1", "pair_style " + pair_style, "pair_coeff 1 1 " + coeff});
  const std::string style = pair_style.substr(0, pair_style.find(' '));
  if (style == "fiber/hertz/history") {
    L.cmd("compute P all pair fiber/hertz/history");
    L.cmd("thermo_style custom step pe evdwl press pxx pyy pzz pxy pxz pyz c_P[1] c_P[2] c_P[3] "
          "c_P[4] c_P[5]");
  } else {
    L.cmd("compute P all pair fiber/hertz");
    L.cmd("thermo_style custom step pe evdwl press pxx pyy pzz pxy pxz pyz c_P[1]");
  }
  L.cmds({"thermo_modify norm no", "min_style fire"});
}

/* element k (1-based) of the global vector of compute P */
double cP(Lammps &L, int k)
{
  auto *v =
      (double *) lammps_extract_compute(L.lmp, (char *) "P", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  return v ? v[k - 1] : -1.0;
}

Vec3 com(const std::vector<double> &x, int first, int n)
{
  Vec3 s = {0, 0, 0};
  for (int i = first - 1; i < first - 1 + n; i++)
    for (int d = 0; d < 3; d++) s[d] += x[3 * i + d] / n;
  return s;
}

/* Threshold scene: fixed fiber A along x (3 segments of length 2, atoms
   1-4, contact in the middle of its middle segment), fiber B of one segment
   of length 1 (atoms 5-6) crossing it at angle theta in the xy plane, with
   its centre above the origin at the Hertz equilibrium height for F_n.
   fix addforce puts half of the load (T along x, -F_n along z) on each of
   B's two atoms. Returns the displacement of B's centre along x. */
struct Scene {
  double D = 1.0, kn = 100.0;
  double kt() const { return kn * std::sqrt(0.01 * D); }    // documented default
  double height(double fn) const { return D - std::pow(fn / kn, 2.0 / 3.0); }
};

void threshold_scene(Lammps &L, const Scene &S, double gamma, double theta_deg, double fn,
                     const std::string &slip = "remove")
{
  friction_setup(L, {-10, -10, -10}, {10, 10, 10}, "f f f",
                 "fiber/hertz/history segmax 2.5 slip " + slip,
                 fmt::format("{} {} {}", S.D, S.kn, gamma));
  add_fiber(L, {{-3, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {3, 0, 0}}, 1);
  const double th = theta_deg * M_PI / 180.0, h = S.height(fn);
  const Vec3 e = {0.5 * std::cos(th), 0.5 * std::sin(th), 0.0};
  add_fiber(L, {{-e[0], -e[1], h}, {e[0], e[1], h}}, 2);
  L.cmds({"group A molecule 1", "group B molecule 2", "fix fixA A setforce 0.0 0.0 0.0"});
}

/* pull with T along x under F_n; minimizes in chunks of chunk iterations
   until the displacement of B exceeds umax or maxchunk chunks are done */
double pull(Lammps &L, double T, double fn, int chunk, int maxchunk, double umax)
{
  const std::vector<double> x0 = L.gather3("x");
  L.cmd(fmt::format("fix load B addforce {:.17g} 0.0 {:.17g}", 0.5 * T, -0.5 * fn));
  double u = 0.0;
  for (int k = 0; k < maxchunk && u <= umax; k++) {
    L.cmd(fmt::format("minimize 0.0 1.0e-10 {} {}", chunk, 2 * chunk));
    u = com(L.gather3("x"), 5, 2)[0] - com(x0, 5, 2)[0];
  }
  return u;
}

/* one step of the quasi-static pull of the stick-slip tests: B moved by du
   along x, relaxed; the tangential force on it (fix hold's force before
   it is zeroed) */
double drag(Lammps &L, double du)
{
  L.cmd(fmt::format("displace_atoms B move {:.17g} 0.0 0.0 units box", du));
  L.cmd("minimize 0.0 1.0e-10 1000 2000");
  auto *v = (double *) lammps_extract_fix(L.lmp, (char *) "hold", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR,
                                          0, 0);
  EXPECT_NE(v, nullptr);
  const double ft = v ? -*v : 0.0;
  lammps_free(v);
  return ft;
}
}    // namespace

/* ---------------------------------------------------------------------- */
// Threshold. F_n = 1, k_n = 100, D = 1: k_t = k_n sqrt(0.01 D) = 10.
// Sticking (T = 0.9 gamma F_n): at rest the spring carries T, so the
// displacement is T/k_t; the minimizer stops at |F| < 1e-10, i.e. the
// displacement is T/k_t to 1e-10/k_t, and we allow 1e-6 T/k_t (the anchor
// is a material point, so no other geometric effect enters). The spring
// must still hold (c_P[2] = 1) and never have broken (c_P[4] = 0).
// Sliding (T = 1.1 gamma F_n): there is no kinetic friction, so B slides on
// until the iteration limit: displacement > 20 T/k_t, with breaks counted.
TEST(PairFiberFriction, Threshold)
{
  const Scene S;
  const double fn = 1.0;
  for (double gamma : {0.1, 0.5, 0.8})
    for (double theta : {90.0, 45.0}) {
      for (double ratio : {0.9, 1.1}) {
        Lammps L(MPI_COMM_SELF);
        threshold_scene(L, S, gamma, theta, fn);
        const double T = ratio * gamma * fn;
        const double u = ratio < 1.0 ? pull(L, T, fn, 20000, 1, 1e30)
                                     : pull(L, T, fn, 200, 50, 10.0 * T / S.kt());
        const std::string what =
            fmt::format("gamma {} theta {} T/(gamma F_n) {}: u = {:.10g}, T/k_t = {:.10g}", gamma,
                        theta, ratio, u, T / S.kt());
        std::printf("[ threshold ] %s, breaks %g\n", what.c_str(), cP(L, 4));
        if (ratio < 1.0) {
          EXPECT_NEAR(u, T / S.kt(), 1e-6 * T / S.kt()) << what;
          EXPECT_EQ(cP(L, 2), 1.0) << what;
          EXPECT_EQ(cP(L, 4), 0.0) << what;
        } else {
          EXPECT_GT(u, 10.0 * T / S.kt()) << what;
          EXPECT_GT(cP(L, 4), 0.0) << what;
        }
      }
    }
}

/* ---------------------------------------------------------------------- */
// An explicit k_t replaces the default: the sticking displacement is
// T/k_t with k_t = 25 (tolerance as in Threshold).
TEST(PairFiberFriction, ExplicitKt)
{
  Lammps L(MPI_COMM_SELF);
  Scene S;
  friction_setup(L, {-10, -10, -10}, {10, 10, 10}, "f f f", "fiber/hertz/history segmax 2.5",
                 fmt::format("{} {} 0.5 25.0", S.D, S.kn));
  add_fiber(L, {{-3, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {3, 0, 0}}, 1);
  add_fiber(L, {{0, -0.5, S.height(1.0)}, {0, 0.5, S.height(1.0)}}, 2);
  L.cmds({"group A molecule 1", "group B molecule 2", "fix fixA A setforce 0.0 0.0 0.0"});
  const double T = 0.4, u = pull(L, T, 1.0, 20000, 1, 1e30);
  EXPECT_NEAR(u, T / 25.0, 1e-6 * T / 25.0);
  EXPECT_EQ(cP(L, 4), 0.0);
}

/* ---------------------------------------------------------------------- */
// Stick-slip. B's x and y are prescribed (fix setforce 0 0 NULL, moved by
// displace_atoms in increments du = 2e-4), its z is free under F_n = 1
// (fix addforce) and relaxed by fire after every increment. The tangential
// force on B is the x-force fix setforce removed (its global vector). A
// spring's force grows by k_t du = 2e-3 = 0.4% of gamma_S F_n per
// increment and breaks at the first increment where it would exceed
// gamma_S F_n, so each peak is in [gamma_S F_n - k_t du, gamma_S F_n]:
// we require [0.99, 1.0 + 1e-9] gamma_S F_n, at least 3 teeth, the force
// back to < k_t du after each break, and c_P[4] counting the teeth.
TEST(PairFiberFriction, StickSlipSawTooth)
{
  for (double gamma : {0.5, 0.8}) {
    Lammps L(MPI_COMM_SELF);
    Scene S;
    const double fn = 1.0, du = 2e-4, ktdu = S.kt() * du;
    threshold_scene(L, S, gamma, 90.0, fn);
    L.cmds({fmt::format("fix load B addforce 0.0 0.0 {:.17g}", -0.5 * fn),
            "fix hold B setforce 0.0 0.0 NULL"});
    L.cmd("minimize 0.0 1.0e-10 1000 2000");
    const int nstep = (int) std::ceil(3.5 * gamma * fn / ktdu);
    std::vector<double> ft, breaks;
    for (int k = 0; k < nstep; k++) {
      ft.push_back(drag(L, du));
      breaks.push_back(cP(L, 4));
    }
    std::vector<double> peaks;
    for (int k = 1; k < nstep; k++)
      if (breaks[k] > breaks[k - 1]) {
        peaks.push_back(ft[k - 1]);
        EXPECT_LT(std::fabs(ft[k]), ktdu) << "force after break " << k;
      }
    std::printf("[ stick-slip ] gamma %g: %zu teeth, peaks/(gamma F_n):", gamma, peaks.size());
    for (double p : peaks) std::printf(" %.6f", p / (gamma * fn));
    std::printf("\n");
    EXPECT_GE(peaks.size(), 3u);
    EXPECT_EQ(breaks.back(), (double) peaks.size());
    for (double p : peaks) {
      EXPECT_GE(p, 0.99 * gamma * fn);
      EXPECT_LE(p, (1.0 + 1e-9) * gamma * fn);
    }
    for (double f : ft) EXPECT_LE(f, (1.0 + 1e-9) * gamma * fn);
  }
}

/* ---------------------------------------------------------------------- */
// The same pull with slip truncate (Cundall-Strack): the spring loads as
// before, and once it reaches the bound the contact slides at it: every
// later step slips at least once and ends with F_t = gamma_S F_n to 1e-6
// (F_n is the load to the minimizer's 1e-10, and a slid spring sits at
// the bound to CoulombSpring::AT_BOUND = 1e-9), never above it.
TEST(PairFiberFriction, TruncatedSpringSlidesAtTheBound)
{
  const double gamma = 0.5;
  Lammps L(MPI_COMM_SELF);
  Scene S;
  const double fn = 1.0, du = 2e-4, ktdu = S.kt() * du;
  threshold_scene(L, S, gamma, 90.0, fn, "truncate");
  L.cmds({fmt::format("fix load B addforce 0.0 0.0 {:.17g}", -0.5 * fn),
          "fix hold B setforce 0.0 0.0 NULL"});
  L.cmd("minimize 0.0 1.0e-10 1000 2000");
  const int nstep = (int) std::ceil(3.5 * gamma * fn / ktdu);
  int first = -1;
  for (int k = 0; k < nstep; k++) {
    const double before = cP(L, 4);
    const double ft = drag(L, du);
    EXPECT_LE(ft, (1.0 + 1e-9) * gamma * fn) << k;
    EXPECT_EQ(cP(L, 2), 1.0) << "the contact keeps a spring " << k;
    if (first < 0 && cP(L, 4) > before) first = k;
    if (first >= 0) {
      EXPECT_GT(cP(L, 4), before) << "slides in step " << k;
      EXPECT_NEAR(ft, gamma * fn, 1e-6 * gamma * fn) << k;
    } else
      EXPECT_NEAR(ft, (k + 1) * ktdu, 1e-6 * ktdu) << k;
  }
  // the bound is reached after gamma F_n / (k_t du) = 125 steps
  EXPECT_NEAR(first, gamma * fn / ktdu, 1.0);
}

// slip truncate is kept in restart files: read back, the same contact
// pulled in steps of 1.2 gamma_S F_n / (5 k_t) loads elastically for four
// steps and then slides at the bound (slip remove would break it: F_t 0)
TEST(PairFiberFriction, TruncateSurvivesRestart)
{
  const double gamma = 0.5, fn = 1.0;
  const std::string file = "fiberfric_truncate.restart";
  Scene S;
  Lammps L(MPI_COMM_SELF);
  threshold_scene(L, S, gamma, 90.0, fn, "truncate");
  L.cmd("run 0");
  L.cmd("write_restart " + file);
  L.cmds({"clear", "read_restart " + file, "compute P all pair fiber/hertz/history",
          "thermo_style custom step pe c_P[1] c_P[2] c_P[3] c_P[4]", "thermo_modify norm no",
          "min_style fire", "fix fixA A setforce 0.0 0.0 0.0",
          fmt::format("fix load B addforce 0.0 0.0 {:.17g}", -0.5 * fn),
          "fix hold B setforce 0.0 0.0 NULL"});
  std::remove(file.c_str());
  L.cmd("minimize 0.0 1.0e-10 1000 2000");
  const double du = 1.2 * gamma * fn / (5.0 * S.kt());
  for (int k = 0; k < 8; k++) {
    const double ft = drag(L, du);
    if (k < 4)
      EXPECT_NEAR(ft, (k + 1) * S.kt() * du, 1e-6 * S.kt() * du) << k;
    else
      EXPECT_NEAR(ft, gamma * fn, 1e-6 * gamma * fn) << k;
  }
}

/* ---------------------------------------------------------------------- */
// Objectivity. Three touching fibers (two crossings, at 90 and about 60
// degrees) with gamma_S = 0.8, the same commands on fiber/hertz. Springs
// form at run 0; rigid rotations (10 steps of 9 degrees about a tilted axis,
// one of 90 degrees about another) and translations then keep every spring
// (c_P[2] = c_P[1] = 2, no break), store no energy (c_P[5] < 1e-24: the
// anchors' separation stays along the normal up to roundoff, |F_t| ~
// k_t 1e-16) and give the frictionless forces to 1e-12 of the largest.
// Then a spring loaded by a tangential shift keeps its energy to 1e-10
// relative through rotations totalling 90 degrees.
namespace {
void objectivity_scene(Lammps &L, const std::string &style, const std::string &coeff)
{
  friction_setup(L, {-10, -10, -10}, {10, 10, 10}, "f f f", style + " segmax 1.5", coeff);
  add_fiber(L, {{-1.3, 0, 0}, {-0.3, 0, 0}, {0.7, 0, 0}}, 1);
  add_fiber(L, {{0.2, -0.6, 0.9}, {0.2, 0.4, 0.9}, {0.25, 1.3, 0.9}}, 2);
  add_fiber(L, {{-1.1, -0.3, -0.92}, {-0.6, 0.56, -0.92}}, 3);
}
}    // namespace

TEST(PairFiberFriction, Objectivity)
{
  Lammps F(MPI_COMM_SELF), H(MPI_COMM_SELF);
  objectivity_scene(F, "fiber/hertz/history", "1.0 100.0 0.8");
  objectivity_scene(H, "fiber/hertz", "1.0 100.0");
  std::vector<std::string> moves;
  for (int k = 0; k < 10; k++) {
    moves.push_back("displace_atoms all rotate 0.3 -0.2 0.1 1 2 3 9 units box");
    moves.push_back("displace_atoms all move 0.05 -0.03 0.02 units box");
  }
  moves.push_back("displace_atoms all rotate 0 0 0 0 1 0 90 units box");
  moves.push_back("displace_atoms all rotate 0.5 0.5 0 1 0 0 90 units box");
  F.run0();
  H.run0();
  double worst_e = 0.0, worst_f = 0.0;
  for (const auto &m : moves) {
    F.cmd(m);
    H.cmd(m);
    F.run0();
    H.run0();
    ASSERT_EQ(cP(F, 1), 2.0) << m;
    EXPECT_EQ(cP(F, 2), 2.0) << m;
    EXPECT_EQ(cP(F, 4), 0.0) << m;
    EXPECT_LT(cP(F, 5), 1e-24) << m;
    const auto ff = F.gather3("f"), fh = H.gather3("f");
    double fmax = 0.0;
    for (double v : fh) fmax = std::max(fmax, std::fabs(v));
    EXPECT_LT(max_abs_diff(ff, fh), 1e-12 * fmax) << m;
    worst_e = std::max(worst_e, cP(F, 5));
    worst_f = std::max(worst_f, max_abs_diff(ff, fh) / fmax);
  }
  std::printf("[ objectivity ] max spring energy %.3g, max |f - f_frictionless|/max|f| %.3g\n",
              worst_e, worst_f);

  // a loaded spring: shift fiber 2 tangentially (not enough to break)
  F.cmd("group two molecule 2");
  F.cmd("displace_atoms two move 0.01 0.0 0.0 units box");
  F.run0();
  const double e0 = cP(F, 5);
  ASSERT_GT(e0, 1e-5);
  ASSERT_EQ(cP(F, 4), 0.0);
  for (const char *m : {"displace_atoms all rotate 0.1 0.2 0.3 1 1 0 30 units box",
                        "displace_atoms all rotate 0.1 0.2 0.3 0 0 1 30 units box",
                        "displace_atoms all rotate -1 0 0 1 -2 1 30 units box"}) {
    F.cmd(m);
    F.run0();
    EXPECT_EQ(cP(F, 2), 2.0) << m;
    EXPECT_NEAR(cP(F, 5), e0, 1e-10 * e0) << m;
  }
}

/* ---------------------------------------------------------------------- */
// Dense random periodic assembly of elastic fibers (fiber/stretch,
// fiber/bend), sheared in small steps (change_box xy with remap) and
// relaxed by fire after each step.
namespace {
constexpr double BOX = 6.0;
void dense_scene(Lammps &L, const std::string &style, const std::string &coeff, int nfiber = 40)
{
  friction_setup(L, {0, 0, 0}, {BOX, BOX, BOX}, "p p p", style, coeff, true);
  L.cmd("change_box all triclinic");
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int m = 1; m <= nfiber; m++) {
    const Vec3 start = {BOX * u(rng), BOX * u(rng), BOX * u(rng)};
    add_fiber(L, random_fiber(rng, start, 4, 1.0, 0.05, 0.3), m);
  }
}
void shear_cycle(Lammps &L, int iter)
{
  L.cmd(fmt::format("change_box all xy delta {:.17g} remap units box", 0.02 * BOX));
  L.cmd(fmt::format("minimize 0.0 1.0e-8 {} {}", iter, 2 * iter));
}

}    // namespace

// Coulomb bound: 8 shear cycles of 2% strain, 300 fire iterations each,
// gamma_S = 0.3. Every spring of every evaluation has |F_t| <= gamma_S F_n
// up to 1e-12 relative (the pair's own test uses the same formula, so only
// roundoff from the different operation order may differ); no spring is
// held by a non-touching pair; the check is not vacuous: springs were
// checked, some carry > 50% of their bound, and springs broke.
TEST(PairFiberFriction, CoulombBoundDenseShear)
{
  Lammps L(MPI_COMM_SELF);
  dense_scene(L, "fiber/hertz/history", "0.5 100.0 0.3");
  L.cmd("fix ext all external pf/callback 1 1");
  CoulombCheck chk{L.lmp};
  lammps_set_fix_external_callback(L.lmp, (char *) "ext", &coulomb_callback, &chk);
  for (int c = 0; c < 8; c++) shear_cycle(L, 300);
  std::printf("[ coulomb ] %ld evaluations, %ld spring checks, max |F_t|/(gamma F_n) = %.15g, "
              "violations %ld, breaks %g, contacts now %g, springs now %g\n",
              chk.nevals, chk.nsprings, chk.max_ratio, chk.nviolations, cP(L, 4), cP(L, 1),
              cP(L, 2));
  EXPECT_GT(chk.nevals, 100);
  EXPECT_GT(chk.nsprings, 1000);
  EXPECT_EQ(chk.nviolations, 0);
  EXPECT_EQ(chk.nnocontact, 0);
  EXPECT_LE(chk.max_ratio, 1.0 + 1e-12);
  EXPECT_GT(chk.max_ratio, 0.5);
  EXPECT_GT(cP(L, 4), 0.0);
}

/* ---------------------------------------------------------------------- */
// single() tells the whole contact: on the dense assembly after 2 shear
// cycles (springs loaded, some broken), compute pair/local over all
// neighbor pairs sums to the pair's energy plus the spring energy
// (pvector[4]), and its F_n, |F_t| and sticking columns to the records of
// compute fiber/contacts of the same evaluation. Only the summation order
// differs: 1e-10 relative. Frictionless: the same with the spring columns 0.
TEST(PairFiberFriction, SingleTellsTheWholeContact)
{
  for (const char *coeff : {"0.5 100.0 0.3", "0.5 100.0 0.0"}) {
    Lammps L(MPI_COMM_SELF);
    dense_scene(L, "fiber/hertz/history", coeff);
    for (int c = 0; c < 2; c++) shear_cycle(L, 300);
    L.cmds({"compute pl all pair/local eng p1 p2 p3", "compute net all fiber/contacts",
            "compute pp all pair fiber/hertz/history",
            reduce_local("spl", "sum", "c_pl[1] c_pl[2] c_pl[3] c_pl[4]"),
            reduce_local("snet", "sum", "c_net[8] c_net[9] c_net[10]"),
            "thermo_style custom step c_pp c_pp[5] c_spl[1] c_spl[2] c_spl[3] c_spl[4] "
            "c_snet[1] c_snet[2] c_snet[3]"});
    L.run0();
    const double epair = L.compute_scalar("pp") + L.compute_vector("pp", 4);
    const double rfn = L.compute_vector("snet", 0);
    ASSERT_GT(epair, 0.0);
    ASSERT_GT(rfn, 0.0);
    EXPECT_NEAR(L.compute_vector("spl", 0), epair, 1e-10 * epair) << coeff;
    EXPECT_NEAR(L.compute_vector("spl", 1), rfn, 1e-10 * rfn) << coeff;
    EXPECT_NEAR(L.compute_vector("spl", 2), L.compute_vector("snet", 1), 1e-10 * rfn) << coeff;
    EXPECT_EQ(L.compute_vector("spl", 3), L.compute_vector("snet", 2)) << coeff;
    std::printf("[ single ] %s: energy %.15g, F_n %.15g, |F_t| %.15g, sticking %g\n", coeff, epair,
                rfn, L.compute_vector("snet", 1), L.compute_vector("snet", 2));
    if (std::string(coeff).back() == '3') {
      EXPECT_GT(L.compute_vector("spl", 2), 0.0);
      EXPECT_GT(L.compute_vector("spl", 3), 10.0);
    } else {
      EXPECT_EQ(L.compute_vector("spl", 2), 0.0);
      EXPECT_EQ(L.compute_vector("spl", 3), 0.0);
    }
  }
}

/* ---------------------------------------------------------------------- */
// gamma_S = 0: the history style must do exactly what fiber/hertz does.
// Same dense assembly, 4 shear cycles with 200 fire iterations: positions,
// forces, pe and all virial components identical bit for bit (EXPECT_EQ),
// and no spring ever held.
TEST(PairFiberFriction, ZeroFrictionBitForBit)
{
  Lammps F(MPI_COMM_SELF), H(MPI_COMM_SELF);
  dense_scene(F, "fiber/hertz/history", "0.5 100.0 0.0");
  dense_scene(H, "fiber/hertz", "0.5 100.0");
  for (int c = 0; c < 4; c++) {
    shear_cycle(F, 200);
    shear_cycle(H, 200);
    F.run0();
    H.run0();
    EXPECT_EQ(cP(F, 2), 0.0);
    EXPECT_EQ(cP(F, 1), cP(H, 1));
    EXPECT_GT(cP(F, 1), 20.0);
    EXPECT_EQ(F.gather3("x"), H.gather3("x")) << "cycle " << c;
    EXPECT_EQ(F.gather3("f"), H.gather3("f")) << "cycle " << c;
    for (const char *k : {"pe", "evdwl", "pxx", "pyy", "pzz", "pxy", "pxz", "pyz"})
      EXPECT_EQ(F.thermo(k), H.thermo(k)) << k << " cycle " << c;
  }
  std::printf("[ gamma0 ] contacts %g, pe %.17g\n", cP(F, 1), F.thermo("pe"));
}

/* ---------------------------------------------------------------------- */
// History survives neighbor-list rebuilds: the same shear/minimize sequence
// (gamma_S = 0.3) with frequent rebuilds (skin 0.02: a rebuild whenever an
// atom moved 0.01) and with no rebuild inside a minimization (skin 1.5: the
// lists built at setup stay valid, the atoms move less than half the skin
// per cycle). minimize always uses "every 1 delay 0 check yes" (LAMMPS
// overrides neigh_modify), so the skin is what decides; the builds are
// counted (Neighbor::ncalls). Each cycle is compared right after
// the shear step (run 0: large unbalanced forces, scale fscale = max |f|)
// and after the minimization. The neighbor lists list atoms in different
// orders, so sums differ in the last bits: forces equal to 1e-10 fscale,
// positions to 1e-10 (box 6), identical spring and break counts.
TEST(PairFiberFriction, HistorySurvivesRebuilds)
{
  Lammps A(MPI_COMM_SELF), B(MPI_COMM_SELF);
  dense_scene(A, "fiber/hertz/history", "0.5 100.0 0.3");
  dense_scene(B, "fiber/hertz/history", "0.5 100.0 0.3");
  A.cmd("neighbor 0.02 bin");
  B.cmd("neighbor 1.5 bin");
  long na = 0, nb = 0;
  double worst = 0.0;
  for (int c = 0; c < 5; c++) {
    for (Lammps *L : {&A, &B})
      L->cmd(fmt::format("change_box all xy delta {:.17g} remap units box", 0.02 * BOX));
    A.run0();
    B.run0();
    auto fa = A.gather3("f"), fb = B.gather3("f");
    double fscale = 0.0;
    for (double v : fa) fscale = std::max(fscale, std::fabs(v));
    EXPECT_LT(max_abs_diff(fa, fb), 1e-10 * fscale) << "cycle " << c << " sheared";
    worst = std::max(worst, max_abs_diff(fa, fb) / fscale);
    A.cmd("minimize 0.0 1.0e-8 200 400");
    na += A.lmp->neighbor->ncalls;
    B.cmd("minimize 0.0 1.0e-8 200 400");
    nb += B.lmp->neighbor->ncalls;
    fa = A.gather3("f");
    fb = B.gather3("f");
    EXPECT_LT(max_abs_diff(fa, fb), 1e-10 * fscale) << "cycle " << c << " relaxed";
    worst = std::max(worst, max_abs_diff(fa, fb) / fscale);
    EXPECT_LT(max_image_diff(A, A.gather3("x"), B.gather3("x")), 1e-10) << "cycle " << c;
    EXPECT_EQ(cP(A, 4), cP(B, 4)) << "cycle " << c;
    EXPECT_EQ(cP(A, 2), cP(B, 2)) << "cycle " << c;
  }
  std::printf("[ rebuilds ] neighbor builds in the minimizations %ld vs %ld, breaks %g, springs "
              "%g, max force diff / fscale %.3g\n",
              na, nb, cP(A, 4), cP(A, 2), worst);
  EXPECT_GT(na, 50);
  EXPECT_LE(nb, 5);
  EXPECT_GT(cP(A, 4), 0.0);
  EXPECT_GT(cP(A, 2), 10.0);
}

/* ---------------------------------------------------------------------- */
// History transfer. fix neigh/history keeps each contact's history twice,
// once per atom of the owner pair; the copy of the second atom comes from
// the pair style's transfer_history() (LAMMPS's default negates every
// value, and a transfer_history() with the wrong signature for the LAMMPS
// release is never called). Seen from the other atom, slot (ri, rj) must be
// slot (rj, ri) of the first with the same stick flag and the anchors s, t
// swapped. Scene: B (one segment, t = 0.25 at the crossing) pressed onto A
// (s = 0.7), so s != t and a swap shows. Exact copies: equality expected.
/* ---------------------------------------------------------------------- */
// The history record of a contact: one spring, anchored at the contact
// points (s = 0.7 on segment 1-2, t = 0.25 on segment 3-4, exact in binary
// to 1e-15 of the closest-point solve) and homed at the smaller owner, 1.
// It survives a neighbor list build (run 0 stores it with the atoms and loads
// it back) and a restart file, with its anchors unchanged to the last bit.
namespace {
std::vector<FiberContact::Spring> alive_springs(Lammps &L)
{
  const PairView v = PairPeek::view(L.lmp->force->pair);
  return v.springs ? v.springs->held() : std::vector<FiberContact::Spring>();
}

// through a restart file (written, cleared, read, run 0) the one spring
// alive is the same, anchors to the last bit
void expect_spring_after_restart(Lammps &L, const FiberContact::Spring &first,
                                 const std::string &file)
{
  L.cmd("write_restart " + file);
  L.cmds({"clear", "read_restart " + file, "run 0"});
  std::remove(file.c_str());
  const std::vector<FiberContact::Spring> s = alive_springs(L);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s[0] == first) << "anchors after restart " << s[0].s0 << " " << s[0].t0;
}

// two single-segment fibers crossing with an overlap, friction gamma_S
void spring_scene(Lammps &L, double gamma = 0.5)
{
  const Scene S;
  friction_setup(L, {-10, -10, -10}, {10, 10, 10}, "f f f", "fiber/hertz/history segmax 2.5",
                 fmt::format("{} {} {}", S.D, S.kn, gamma));
  add_fiber(L, {{-1, 0, 0}, {1, 0, 0}}, 1);
  add_fiber(L, {{0.4, -0.25, 0.9}, {0.4, 0.75, 0.9}}, 2);
}
}    // namespace

TEST(PairFiberFriction, SpringKeepsAnchors)
{
  Lammps L(MPI_COMM_SELF);
  spring_scene(L);
  L.cmd("run 0");
  std::vector<FiberContact::Spring> s = alive_springs(L);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].a0, 1);
  EXPECT_EQ(s[0].a1, 2);
  EXPECT_EQ(s[0].b0, 3);
  EXPECT_EQ(s[0].b1, 4);
  EXPECT_NEAR(s[0].s0, 0.7, 1e-15);
  EXPECT_NEAR(s[0].t0, 0.25, 1e-15);
  const FiberContact::Spring first = s[0];

  L.cmd("run 0");    // store, exchange, load: the same spring goes on
  s = alive_springs(L);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s[0] == first);

  expect_spring_after_restart(L, first, "fiberfric_spring_anchors.restart");
}

// a frictionless scene of the friction style keeps no history fix at all
TEST(PairFiberFriction, FrictionlessKeepsNoHistory)
{
  Lammps L(MPI_COMM_SELF);
  spring_scene(L, 0.0);
  L.cmd("run 0");
  EXPECT_EQ(PairPeek::view(L.lmp->force->pair).springs, nullptr);
  EXPECT_EQ(FiberLammps::fix_by_id(L.lmp->modify, "FIBER_SPRINGS"), nullptr);
  EXPECT_EQ(cP(L, 2), 0.0);
}

/* ---------------------------------------------------------------------- */
// Friction on a quasi-static path: fire evaluates forces only at the steps
// of its path (force evaluations = iterations + 1 for the setup, none at a
// discarded trial position); cg's trial positions are rewound
// (TrialEvaluationsLeaveNoTrace), so only hftn, which may end an
// iteration on a rejected trial, is warned about in the log.
TEST(PairFiberFriction, MinimizersAndSpringHistory)
{
  const std::string log = "fiberfric_minimizers.log";
  for (const std::string style : {"fire", "cg", "hftn"}) {
    Lammps L(MPI_COMM_SELF);
    spring_scene(L);
    L.cmds({"log " + log, "min_style " + style, "minimize 0 1e-12 200 1000", "log none"});
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.find("rejected trial position") != std::string::npos, style == "hftn") << style;
    const auto *min = L.lmp->update->minimize;
    if (style == "fire") EXPECT_EQ(min->neval, min->niter + 1);
    std::remove(log.c_str());
  }
}

/* ---------------------------------------------------------------------- */
// A line search's trial evaluations leave no trace in the springs. In one
// cg iteration (update->whichflag 2, same step) of the spring scene
// (F_n = 100 0.1^1.5 = 3.16, gamma_S F_n = 1.58, k_t = 10) fiber B is
// evaluated at x0, then at a trial x0 + 0.3 x (|F_t| = 3 > 1.58: the
// spring breaks), then at x2 = x0 + 0.05 x. The forces at x2 must be those
// without the trial, to the last bit: the spring of x0 holds with
// F_t = -k_t 0.05 = -0.5 on B. Also when a neighbor list build (springs
// stored and loaded) comes between the trial and x2. If the trial had been
// a step (the next iteration), its break would stand: the spring made at
// x1 is 0.25 away at x2 and breaks as well, F_t = 0 (the test can fail).
// Positions are moved and pair->compute() called by hand, with the list of
// run 0 (neighbor->ago > 0: no candidate rebuild unless asked for).
namespace {
struct CgIteration {
  Lammps L{MPI_COMM_SELF};
  std::vector<double> x0;
  CgIteration()
  {
    spring_scene(L);
    L.cmds({"min_style cg", "run 0"});
    L.lmp->update->whichflag = 2;
    L.lmp->neighbor->ago = 1;
    x0 = L.gather3("x");
  }
  ~CgIteration() { L.lmp->update->whichflag = 0; }
  // B moved from x0 by (dx, 0, dz): the x force on B
  double at(double dx, double dz = 0.0)
  {
    std::vector<double> x = x0;
    for (int i = 2; i < 4; i++) {    // atoms 3 and 4
      x[3 * i] += dx;
      x[3 * i + 2] += dz;
    }
    L.scatter_x(x);
    LAMMPS_NS::LAMMPS *lmp = L.lmp;
    double **f = lmp->atom->f;
    for (int i = 0; i < lmp->atom->nlocal; i++) f[i][0] = f[i][1] = f[i][2] = 0.0;
    lmp->force->pair->compute(1, 0);
    return f[lmp->atom->map(3)][0] + f[lmp->atom->map(4)][0];
  }
  void next_step() { L.lmp->update->ntimestep++; }
  // springs stored and loaded, as at a neighbor list build
  void build()
  {
    auto *springs = dynamic_cast<LAMMPS_NS::FixFiberSprings *>(
        FiberLammps::fix_by_id(L.lmp->modify, "FIBER_SPRINGS"));
    springs->min_pre_exchange();
    L.lmp->neighbor->ago = 0;
  }
};

double trial_force(bool trial, bool next_step, bool build)
{
  CgIteration it;
  it.at(0.0);
  if (trial) it.at(0.3);
  if (next_step) it.next_step();
  if (build) it.build();
  return it.at(0.05);
}
}    // namespace

TEST(PairFiberFriction, TrialEvaluationsLeaveNoTrace)
{
  const double plain = trial_force(false, false, false);
  EXPECT_NEAR(plain, -0.5, 1e-12);
  EXPECT_EQ(trial_force(true, false, false), plain);
  EXPECT_EQ(trial_force(true, false, true), plain);
  EXPECT_NEAR(trial_force(true, true, false), 0.0, 1e-12);
}

// Nor does a spring made in a discarded trial come back. B is lifted by
// 0.5 D (no contact) for one iteration, which lets run 0's spring go. The
// next iteration starts lifted too; its trial at x0 + 0.3 x touches and
// makes a spring there; its last evaluation is lifted again. So the
// iteration after it starts with no spring, and at x0 + 0.4 x the contact
// makes a new one: F_t = 0. The trial's spring, revived, would pull with
// -k_t 0.1 = -1 (below gamma_S F_n = 1.58: it would hold).
TEST(PairFiberFriction, DiscardedTrialSpringStaysGone)
{
  CgIteration it;
  EXPECT_EQ(it.at(0.0, 0.5), 0.0);
  it.next_step();
  it.at(0.0, 0.5);
  EXPECT_NEAR(it.at(0.3), 0.0, 1e-12);
  it.at(0.0, 0.5);
  it.next_step();
  EXPECT_NEAR(it.at(0.4), 0.0, 1e-12);
}

// Between two builds the table drops its dead springs: B alternates
// between x0 and x0 + 0.3 x, one step each, so every spring breaks at the
// step after it forms (|F_t| = 3 > 1.58) and a new one forms at the next:
// 150 entries in 300 steps without a build. The table keeps at most twice
// the live springs plus the 64 entries it lets pile up before dropping
// them.
TEST(PairFiberFriction, SpringTableStaysCompact)
{
  CgIteration it;
  auto *springs = dynamic_cast<LAMMPS_NS::FixFiberSprings *>(
      FiberLammps::fix_by_id(it.L.lmp->modify, "FIBER_SPRINGS"));
  int formed = 0;
  for (int k = 0; k < 300; k++) {
    it.next_step();
    const size_t before = springs->size();
    it.at(0.3 * (k % 2));
    if (springs->size() > before) formed++;
    EXPECT_LE(springs->size(), 2 * springs->alive() + 64);
  }
  EXPECT_GE(formed, 100);
}

/* ---------------------------------------------------------------------- */
// Bad input: each error names the problem.
TEST(PairFiberFriction, BadInput)
{
  auto fresh = [](Lammps &L) {
    fiber_box(L, {-5, -5, -5}, {5, 5, 5}, "f f f");
    L.cmds({"bond_style zero", "bond_coeff 1 1.0", "angle_style zero", "angle_coeff 1",
            "special_bonds lj 1 1 1", "pair_style fiber/hertz/history"});
  };
  {
    Lammps L(MPI_COMM_SELF);
    fresh(L);
    EXPECT_THAT(L.error_of("pair_coeff 1 1 1.0 100.0 -0.1"),
                HasSubstr("gamma_S = -0.1 must be >= 0"));
    EXPECT_THAT(L.error_of("pair_coeff 1 1 1.0 100.0 0.5 0"), HasSubstr("k_t = 0 must be > 0"));
    EXPECT_THAT(L.error_of("pair_coeff 1 1 1.0 100.0 0.5 -2"), HasSubstr("k_t = -2 must be > 0"));
    EXPECT_THAT(L.error_of("pair_coeff 1 1 1.0 100.0"), HasSubstr("need 5 or 6 arguments"));
    EXPECT_THAT(L.error_of("pair_coeff 1 1 1.0 100.0 0.5 10 3"),
                HasSubstr("need 5 or 6 arguments"));
    EXPECT_THAT(L.error_of("pair_coeff 1 1 -1.0 100.0 0.5"),
                HasSubstr("diameter D = -1 must be > 0"));
    EXPECT_THAT(L.error_of("pair_style fiber/hertz/history segmax"),
                HasSubstr("segmax needs a value"));
    EXPECT_THAT(L.error_of("pair_style fiber/hertz/history slip slide"),
                HasSubstr("slip slide unknown (allowed: remove, truncate)"));
    EXPECT_THAT(L.error_of("pair_style fiber/hertz/history skin 1.0"),
                HasSubstr("unknown keyword skin (allowed: law, segmax, slip)"));
    EXPECT_THAT(L.error_of("pair_style fiber/hertz/history law foo"),
                HasSubstr("law foo unknown (allowed: hertz, linear)"));
  }
  {
    Lammps L(MPI_COMM_SELF);
    fresh(L);
    L.cmd("pair_coeff 1 1 1.0 100.0 0.5");
    add_fiber(L, {{-1, 0, 0}, {1, 0, 0}}, 1);
    L.cmd("newton off on");
    EXPECT_THAT(L.error_of("run 0 post no"), HasSubstr("needs newton_pair on"));
  }
  {
    Lammps L(MPI_COMM_SELF);
    fresh(L);
    L.cmd("pair_coeff 1 1 1.0 100.0 0.5");
    add_fiber(L, {{-1, 0, 0}, {1, 0, 0}}, 1);
    L.cmd("special_bonds lj 0 1 1");
    EXPECT_THAT(L.error_of("run 0 post no"), HasSubstr("needs special_bonds lj 1 1 1"));
  }
}

// two fiber/hertz/history sub-styles of pair_style hybrid would share the
// one history fix (FIBER_SPRINGS): refused by name when the second is made
// (issue 23); one sub-style, and defining the hybrid style again, are fine
TEST(PairFiberFriction, OnlyOnceInHybrid)
{
  Lammps L(MPI_COMM_SELF);
  fiber_box(L, {-5, -5, -5}, {5, 5, 5}, "f f f");
  L.cmds({"bond_style zero", "bond_coeff 1 1.0", "angle_style zero", "angle_coeff 1",
          "special_bonds lj 1 1 1"});
  EXPECT_THAT(L.error_of("pair_style hybrid fiber/hertz/history fiber/hertz/history"),
              HasSubstr("Pair style fiber/hertz/history can be used only once in pair_style "
                        "hybrid"));
  EXPECT_EQ(L.error_of("pair_style hybrid/overlay fiber/hertz/history zero 2.0"), "no error");
  EXPECT_EQ(L.error_of("pair_style hybrid/overlay fiber/hertz/history zero 2.0"), "no error");
  L.cmds({"pair_coeff 1 1 fiber/hertz/history 1.0 100.0 0.5", "pair_coeff 1 1 zero"});
  add_fiber(L, {{-0.5, 0, 0}, {0.5, 0, 0}}, 1);
  add_fiber(L, {{0, -0.5, 0.9}, {0, 0.5, 0.9}}, 2);
  EXPECT_EQ(L.error_of("run 0 post no"), "no error");
  EXPECT_EQ(L.error_of("pair_style fiber/hertz/history"), "no error");
}

// pair_style before the simulation box, as before a read_data that reads
// the coefficients (FiberParallel.PairCoeffsInDataFiles). 29 Sep 2021 makes
// no fix before the box (Modify::add_fix; 4 Feb 2025 takes fix DUMMY), so
// there the placeholder of the springs comes with the first coefficients:
// the style can be replaced before the box, twice in hybrid is refused
// (there when the second one's coefficients come), and the spring of the
// crossing comes back from a restart file with its anchors to the last
// bit; the style takes its fix with it
TEST(PairFiberFriction, PairStyleBeforeBox)
{
  const std::vector<std::string> before = {"units lj", "atom_style angle", "atom_modify map array",
                                           "boundary f f f", "comm_modify cutoff 4.0"};
  const std::vector<std::string> box = {
      "region box block -10 10 -10 10 -10 10",
      "create_box 1 box bond/types 1 angle/types 1 extra/bond/per/atom 2 "
      "extra/angle/per/atom 3 extra/special/per/atom 6",
      "mass 1 1.0",
      "neighbor 0.3 bin",
      "neigh_modify every 1 delay 0 check yes",
      "bond_style zero",
      "bond_coeff 1 1.0",
      "angle_style zero",
      "angle_coeff 1",
      "special_bonds lj 1 1 1"};
  {
    Lammps L(MPI_COMM_SELF);
    L.cmds(before);
    EXPECT_EQ(L.error_of("pair_style fiber/hertz/history"), "no error");
    EXPECT_EQ(L.error_of("pair_style fiber/hertz"), "no error");
    EXPECT_EQ(L.error_of("pair_style fiber/hertz/history"), "no error");
    std::string e = L.error_of("pair_style hybrid fiber/hertz/history fiber/hertz/history");
    if (e == "no error") {
      L.cmds(box);
      e = L.error_of("pair_coeff 1 1 fiber/hertz/history 1 1.0 100.0 0.5");
      if (e == "no error") e = L.error_of("pair_coeff 1 1 fiber/hertz/history 2 1.0 100.0 0.5");
    }
    EXPECT_THAT(e, HasSubstr("Pair style fiber/hertz/history can be used only once"));
  }
  Lammps L(MPI_COMM_SELF);
  const Scene S;
  L.cmds(before);
  L.cmd("pair_style fiber/hertz/history segmax 2.5");
  L.cmds(box);
  L.cmd(fmt::format("pair_coeff 1 1 {} {} 0.5", S.D, S.kn));
  add_fiber(L, {{-1, 0, 0}, {1, 0, 0}}, 1);
  add_fiber(L, {{0.4, -0.25, 0.9}, {0.4, 0.75, 0.9}}, 2);
  L.cmd("run 0");
  std::vector<FiberContact::Spring> s = alive_springs(L);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].s0, 0.7, 1e-15);
  EXPECT_NEAR(s[0].t0, 0.25, 1e-15);
  const FiberContact::Spring first = s[0];
  expect_spring_after_restart(L, first, "fiberfric_pair_before_box.restart");
  L.cmd("pair_style none");
  EXPECT_EQ(FiberLammps::fix_by_id(L.lmp->modify, "FIBER_SPRINGS"), nullptr);
  EXPECT_EQ(FiberLammps::fix_by_id(L.lmp->modify, "FIBER_SPRINGS_DUMMY"), nullptr);
}

/* ---------------------------------------------------------------------- */
// Stick across a joint. Fixed fiber A along x, fiber B across it along y at
// the Hertz height for F_n = 1, pulled by T = 0.9 gamma_S F_n along dir (in
// the xy plane) through fix aveforce, so that B moves rigidly. The contact
// starts 0.02 before a joint, on A (at x = 1), on B (at y = 0.02) or on
// both, and the pull carries it across: the spring keeps its anchors, so B
// stops at T/k_t = 0.045 from its start along dir, as on a straight fiber
// (with the spring reset at the joint, as before, B went on to 0.068 on one
// joint and 0.074 on two). The
// minimizer stops at |F| < 1e-10, i.e. to 1e-10/k_t in displacement; we
// allow 1e-6 of T/k_t. No spring may break.
namespace {
struct JointCase {
  bool joint_a, joint_b;
  Vec3 dir;
};

void joint_scene(Lammps &L, const JointCase &jc)
{
  const Scene S;
  const double gamma = 0.5, fn = 1.0, h = S.height(fn);
  friction_setup(L, {-10, -10, -10}, {10, 10, 10}, "f f f", "fiber/hertz/history segmax 2.5",
                 fmt::format("{} {} {}", S.D, S.kn, gamma));
  const double x0 = jc.joint_a ? 1.0 - 0.02 : 0.0, yj = jc.joint_b ? 0.02 : 0.5;
  add_fiber(L, {{-3, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {3, 0, 0}}, 1);
  add_fiber(L, {{x0, yj - 1.0, h}, {x0, yj, h}, {x0, yj + 1.0, h}}, 2);
  L.cmds({"group A molecule 1", "group B molecule 2", "fix fixA A setforce 0.0 0.0 0.0"});
}

// the load on B: per atom a third of T along dir and of -F_n along z
void load_b(Lammps &L, const JointCase &jc, double T, double fn)
{
  L.cmd(fmt::format("fix load B aveforce {:.17g} {:.17g} {:.17g}", T * jc.dir[0] / 3.0,
                    T * jc.dir[1] / 3.0, -fn / 3.0));
}

double b_along(Lammps &L, const std::vector<double> &x0, const Vec3 &dir)
{
  const Vec3 a = com(x0, 5, 3), b = com(L.gather3("x"), 5, 3);
  return (b[0] - a[0]) * dir[0] + (b[1] - a[1]) * dir[1];
}

const double SQ = std::sqrt(0.5);
const std::vector<std::pair<std::string, JointCase>> JOINT_CASES = {
    {"joint on A", {true, false, {1.0, 0.0, 0.0}}},
    {"joint on B", {false, true, {0.0, -1.0, 0.0}}},
    {"joints on both", {true, true, {SQ, -SQ, 0.0}}}};
}    // namespace

TEST(PairFiberFriction, StickAcrossJoint)
{
  const Scene S;
  const double T = 0.9 * 0.5 * 1.0;
  for (const auto &c : JOINT_CASES) {
    Lammps L(MPI_COMM_SELF);
    joint_scene(L, c.second);
    const std::vector<double> x0 = L.gather3("x");
    load_b(L, c.second, T, 1.0);
    L.cmd("minimize 0.0 1.0e-10 20000 40000");
    const double u = b_along(L, x0, c.second.dir);
    std::printf("[ joint ] %s: u = %.10g, T/k_t = %.10g, breaks %g\n", c.first.c_str(), u,
                T / S.kt(), cP(L, 4));
    EXPECT_NEAR(u, T / S.kt(), 1e-6 * T / S.kt()) << c.first;
    EXPECT_EQ(cP(L, 4), 0.0) << c.first;
    EXPECT_EQ(cP(L, 2), 1.0) << c.first;
  }
}

// the same across a restart: the spring is made at the start (run 0), the
// run is written and read back, and the pull carries the contact across
// the joints after the restart
TEST(PairFiberFriction, StickAcrossJointAfterRestart)
{
  const Scene S;
  const double T = 0.9 * 0.5 * 1.0;
  const JointCase &jc = JOINT_CASES[2].second;
  const std::string file = "fiberfric_joint.restart";
  Lammps L(MPI_COMM_SELF);
  joint_scene(L, jc);
  const std::vector<double> x0 = L.gather3("x");
  L.cmd("run 0");
  ASSERT_EQ(cP(L, 2), 1.0);
  L.cmd("write_restart " + file);
  L.cmds({"clear", "read_restart " + file, "compute P all pair fiber/hertz/history",
          "thermo_style custom step pe c_P[1] c_P[2] c_P[3] c_P[4]", "min_style fire",
          "fix fixA A setforce 0.0 0.0 0.0"});
  std::remove(file.c_str());
  load_b(L, jc, T, 1.0);
  L.cmd("minimize 0.0 1.0e-10 20000 40000");
  const double u = b_along(L, x0, jc.dir);
  std::printf("[ joint ] after restart: u = %.10g, T/k_t = %.10g\n", u, T / S.kt());
  EXPECT_NEAR(u, T / S.kt(), 1e-6 * T / S.kt());
  EXPECT_EQ(cP(L, 4), 0.0);
}
