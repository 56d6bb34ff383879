/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   Stability at the extremes (issue 7). Each case either runs with bounded
   energy and no NaN (pe and every force component finite, the minimizer
   does not increase the energy) or stops with a LAMMPS error naming the
   limit that was crossed:
     - very stiff fibers K_S/K_B = 1e6
     - very soft contacts (k_n = 1e-6) with overlaps of 95% of D
     - gamma_S = 0 and gamma_S = 10 on a sheared dense assembly
     - strongly bent fibers near folding (theta = pi - 1e-3)
     - aspect ratios 5 and 200
     - N = 1 (rigid rods, atom_style bond, no angle style) and N = 64
     - overlaps of half the diameter (exact Hertz energy and force)
     - a box just larger than twice segmax, and one just smaller (error)
     - fibers longer than half the box (and longer than the box)
     - a long random sequence of compression, shear and release steps on a
       frictional assembly with fix fiber/affine and fire: finite energy and
       forces, no spring beyond the Coulomb bound after any force evaluation,
       and a write_restart in the middle continued in a new instance gives
       the same final state (1e-10 relative)
   All serial (MPI_COMM_SELF), small, fire minimizer.
------------------------------------------------------------------------- */

#include "coulomb_check.h"
#include "lammps_fixture.h"

#include "domain.h"
#include "fiber_geometry.h"
#include "fix_neigh_history.h"
#include "neigh_list.h"
#include "pair_fiber_hertz_history.h"

using namespace FiberTest;
using ::testing::HasSubstr;

namespace {

double cP(Lammps &L, int k)
{
  auto *v =
      (double *) lammps_extract_compute(L.lmp, (char *) "P", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  return v ? v[k - 1] : NAN;
}

/* largest |f| component; -1 if pe or any force component is not finite */
double check_finite(Lammps &L, const std::string &what)
{
  L.run0();
  const double pe = L.thermo("pe");
  EXPECT_TRUE(std::isfinite(pe)) << what << ": pe = " << pe;
  double fm = 0.0;
  bool ok = std::isfinite(pe);
  for (double v : L.gather3("f")) {
    if (!std::isfinite(v)) ok = false;
    fm = std::max(fm, std::fabs(v));
  }
  for (double v : L.gather3("x"))
    if (!std::isfinite(v)) ok = false;
  EXPECT_TRUE(ok) << what << ": non-finite force or position";
  return ok ? fm : -1.0;
}

/* periodic (or not) box with a fiber pair style; atom_style angle unless
   rods (atom_style bond, no angle style) */
void scene(Lammps &L, double box, const std::string &pair_style, const std::string &coeff,
           double ks, double l0, double kb, bool rods = false,
           const std::string &periodicity = "p p p", double comm_cut = 4.0)
{
  L.cmds({"units lj", std::string("atom_style ") + (rods ? "bond" : "angle"),
          "atom_modify map array", "boundary " + periodicity,
          fmt::format("comm_modify cutoff {}", comm_cut),
          fmt::format("region box block 0 {0} 0 {0} 0 {0}", box)});
  if (rods)
    L.cmd("create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 6");
  else
    L.cmd("create_box 1 box bond/types 1 angle/types 1 extra/bond/per/atom 2 "
          "extra/angle/per/atom 3 extra/special/per/atom 6");
  L.cmds({"mass 1 1.0", "neighbor 0.3 bin", "neigh_modify every 1 delay 0 check yes",
          "bond_style fiber/stretch", fmt::format("bond_coeff 1 {:.17g} {:.17g}", ks, l0)});
  if (!rods) L.cmds({"angle_style fiber/bend", fmt::format("angle_coeff 1 {:.17g}", kb)});
  L.cmds({"special_bonds lj 1 1 1", "pair_style " + pair_style, "pair_coeff 1 1 " + coeff});
  const std::string style = pair_style.substr(0, pair_style.find(' '));
  L.cmd("compute P all pair " + style);
  if (style == "fiber/hertz/history")
    L.cmd("thermo_style custom step pe ebond evdwl press c_P[1] c_P[2] c_P[3] c_P[4] c_P[5]");
  else
    L.cmd("thermo_style custom step pe ebond evdwl press c_P[1]");
  L.cmds({"thermo_modify norm no", "min_style fire"});
}

/* nf random fibers of nseg segments, start points uniform in the box */
void random_fibers(Lammps &L, int nf, int nseg, double l0, double box, double thetamax,
                   unsigned seed, int mol0 = 1)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int m = 0; m < nf; m++) {
    const Vec3 start = {box * u(rng), box * u(rng), box * u(rng)};
    add_fiber(L, random_fiber(rng, start, nseg, l0, thetamax > 0 ? 0.02 : 0.0, thetamax), mol0 + m);
  }
}

/* minimize with fire; pe before/after; pe must not grow (fire is a
   descent method at the end: allow 1e-9 relative) and stay finite */
void relax_bounded(Lammps &L, const std::string &what, int iter = 500)
{
  L.run0();
  const double pe0 = L.thermo("pe");
  L.cmd(fmt::format("minimize 0.0 1.0e-8 {} {}", iter, 2 * iter));
  const double fm = check_finite(L, what);
  const double pe1 = L.thermo("pe");
  std::printf("[ extremes ] %s: pe %.6g -> %.6g, max|f| %.3g, contacts %g\n", what.c_str(), pe0,
              pe1, fm, cP(L, 1));
  EXPECT_LE(pe1, pe0 * (1.0 + 1e-9) + 1e-12) << what;
}

}    // namespace

/* ---------------------------------------------------------------------- */
// K_S/K_B = 1e6 (K_B = 1, K_S = 1e6, l0 = 1): bond frequency
// omega = sqrt(2 K_S/(m l0^2)) = 1.4e3, far above everything else.
// 30 random bent fibers in contact, fire:
//  - at the default lj time step 0.005 (omega dt = 7) fire's integrator is
//    unstable: a bond blows up and the pair style stops the run with its
//    segmax error (a clear LAMMPS error naming the limit: documents the
//    current behaviour; fire's dt must resolve the stiffest bond),
//  - with timestep 2e-4 (omega dt = 0.28) the run is finite and the energy
//    goes down.
TEST(FiberExtremes, VeryStiffFibers)
{
  {
    Lammps L(MPI_COMM_SELF);
    scene(L, 6.0, "fiber/hertz/history", "0.5 100.0 0.5", 1.0e6, 1.0, 1.0);
    random_fibers(L, 30, 4, 1.0, 6.0, 0.3, 11);
    check_finite(L, "K_S/K_B = 1e6 start");
    const std::string err = L.error_of("minimize 0.0 1.0e-8 500 1000");
    std::printf("[ extremes ] K_S/K_B = 1e6, timestep 0.005: %s\n", err.c_str());
    EXPECT_THAT(err, HasSubstr("longer than segmax"));
  }
  Lammps L(MPI_COMM_SELF);
  scene(L, 6.0, "fiber/hertz/history", "0.5 100.0 0.5", 1.0e6, 1.0, 1.0);
  L.cmd("timestep 2.0e-4");
  random_fibers(L, 30, 4, 1.0, 6.0, 0.3, 11);
  relax_bounded(L, "K_S/K_B = 1e6, timestep 2e-4", 1000);
  EXPECT_GT(cP(L, 1), 0.0);
  // bonds stay at l0 to 1e-4 (K_S/k_n = 1e4)
  EXPECT_LT(L.thermo("ebond"), 1e-2);
}

/* ---------------------------------------------------------------------- */
// Very soft contacts: k_n = 1e-6, two fibers crossing at right angles with
// axis distance 0.05 D (overlap 0.95 D): the exact Hertz energy
// 2/5 k_n delta^5/2, finite forces; then fire on a dense assembly with huge
// overlaps (soft contacts let fibers interpenetrate): finite, bounded.
TEST(FiberExtremes, VerySoftContacts)
{
  {
    Lammps L(MPI_COMM_SELF);
    scene(L, 10.0, "fiber/hertz", "1.0 1.0e-6", 100.0, 1.0, 1.0);
    add_fiber(L, {{3, 5, 5}, {4, 5, 5}, {5, 5, 5}, {6, 5, 5}, {7, 5, 5}}, 1);
    add_fiber(L, {{5, 3, 5.05}, {5, 4, 5.05}, {5, 5, 5.05}, {5, 6, 5.05}, {5, 7, 5.05}}, 2);
    check_finite(L, "k_n 1e-6 single crossing");
    // the crossing is at a node of each fiber: exactly one contact (joint rule)
    EXPECT_EQ(cP(L, 1), 1.0);
    EXPECT_NEAR(L.thermo("evdwl"), 0.4e-6 * std::pow(0.95, 2.5), 1e-12 * 0.4e-6);
  }
  Lammps L(MPI_COMM_SELF);
  scene(L, 4.0, "fiber/hertz/history", "1.0 1.0e-6 0.5", 100.0, 1.0, 1.0);
  random_fibers(L, 30, 3, 1.0, 4.0, 0.3, 12);
  check_finite(L, "k_n 1e-6 dense");
  EXPECT_GT(cP(L, 1), 50.0);
  relax_bounded(L, "k_n 1e-6 dense, overlaps up to D");
}

/* ---------------------------------------------------------------------- */
// gamma_S = 0 and gamma_S = 10 on a dense sheared assembly: finite, bounded,
// no spring with gamma_S = 0, springs hold with gamma_S = 10.
TEST(FiberExtremes, FrictionZeroAndTen)
{
  for (double gamma : {0.0, 10.0}) {
    Lammps L(MPI_COMM_SELF);
    scene(L, 6.0, "fiber/hertz/history", fmt::format("0.5 100.0 {}", gamma), 200.0, 1.0, 1.0);
    L.cmd("change_box all triclinic");
    random_fibers(L, 30, 4, 1.0, 6.0, 0.3, 13);
    L.cmd("fix aff all fiber/affine");
    relax_bounded(L, fmt::format("gamma_S {} relax", gamma), 300);
    for (int c = 0; c < 4; c++) {
      L.cmd("change_box all xy delta 0.12 remap units box");
      L.cmd("minimize 0.0 1.0e-8 200 400");
      check_finite(L, fmt::format("gamma_S {} shear {}", gamma, c));
    }
    std::printf("[ extremes ] gamma_S %g: contacts %g springs %g breaks %g\n", gamma, cP(L, 1),
                cP(L, 2), cP(L, 4));
    if (gamma == 0.0) {
      EXPECT_EQ(cP(L, 2), 0.0);
      EXPECT_EQ(cP(L, 4), 0.0);
    } else {
      EXPECT_GT(cP(L, 2), 0.0);
    }
  }
}

/* ---------------------------------------------------------------------- */
// Near folding: one bend of theta = pi - 1e-3 (the second segment folded
// back almost onto the first). E_b = 1/2 K_B theta^2 exactly, finite
// forces; fire unfolds it with decreasing energy. Also theta = pi - 1e-8.
TEST(FiberExtremes, NearFolding)
{
  for (double eps : {1e-3, 1e-8}) {
    Lammps L(MPI_COMM_SELF);
    scene(L, 10.0, "fiber/hertz", "0.2 100.0", 100.0, 1.0, 1.0, false, "f f f");
    const double th = M_PI - eps;
    // directions e1 = x, e2 at angle th from e1 in the xy plane
    add_fiber(L, {{4, 5, 5}, {5, 5, 5}, {5 + std::cos(th), 5 + std::sin(th), 5}}, 1);
    check_finite(L, fmt::format("fold pi - {}", eps));
    EXPECT_NEAR(L.thermo("eangle"), 0.5 * th * th, 1e-6 * 0.5 * th * th) << "theta = pi - " << eps;
    relax_bounded(L, fmt::format("unfold from pi - {}", eps), 2000);
    EXPECT_LT(L.thermo("eangle"), 0.5 * th * th);
  }
}

/* ---------------------------------------------------------------------- */
// Aspect ratios (L+D)/D = 5 and 200 with D = 1, N = 4, the paper's reduced
// material set (K_B = 1, K_S = 16 (l0/D)^2, k_n = 50): aspect 200 fibers
// (L = 199) are longer than the box (150 > 2 segmax = 119.4). Aspect 5
// (l0 = D, K_S = 16): the random start has overlaps up to D, whose Hertz
// forces can stretch the soft short segments by > 20%, so it runs with
// segmax 1.5 l0; with the default segmax (1.2 l0) segments stretched by 30%
// (an affine box change without fix fiber/affine) stop the run with the
// segmax error.
TEST(FiberExtremes, AspectRatios)
{
  for (double aspect : {5.0, 200.0}) {
    const double L0 = (aspect - 1.0) / 4.0;
    const double box = aspect < 10 ? 5.0 : 150.0;
    const int nf = aspect < 10 ? 30 : 12;
    const std::string style = aspect < 10 ? fmt::format("fiber/hertz/history segmax {}", 1.5 * L0)
                                          : "fiber/hertz/history";
    Lammps L(MPI_COMM_SELF);
    scene(L, box, style, "1.0 50.0 0.5", 16.0 * L0 * L0, L0, 1.0, false, "p p p",
          aspect < 10 ? 4.0 : 130.0);
    random_fibers(L, nf, 4, L0, box, 0.2, 14);
    relax_bounded(L, fmt::format("aspect {}", aspect), 300);
  }
  Lammps L(MPI_COMM_SELF);
  scene(L, 5.0, "fiber/hertz/history", "1.0 50.0 0.5", 16.0, 1.0, 1.0);
  random_fibers(L, 30, 4, 1.0, 5.0, 0.2, 14);
  L.cmd("change_box all x scale 1.3 y scale 1.3 z scale 1.3 remap");
  const std::string err = L.error_of("run 0");
  std::printf("[ extremes ] aspect 5, default segmax: %s\n", err.c_str());
  EXPECT_THAT(err, HasSubstr("longer than segmax"));
}

/* ---------------------------------------------------------------------- */
// N = 1: rigid rods of one segment (atom_style bond, no angle style).
// N = 64: long flexible fibers with many self-contacts possible.
TEST(FiberExtremes, SegmentsOneAndSixtyFour)
{
  {
    Lammps L(MPI_COMM_SELF);
    scene(L, 5.0, "fiber/hertz/history", "0.5 100.0 0.5", 200.0, 1.0, 1.0, true);
    random_fibers(L, 40, 1, 1.0, 5.0, 0.0, 15);
    check_finite(L, "N = 1 rods");
    EXPECT_GT(cP(L, 1), 0.0);
    relax_bounded(L, "N = 1 rods");
  }
  Lammps L(MPI_COMM_SELF);
  scene(L, 8.0, "fiber/hertz/history", "0.5 100.0 0.5", 200.0, 0.25, 0.25);
  random_fibers(L, 4, 64, 0.25, 8.0, 0.5, 16);
  check_finite(L, "N = 64");
  relax_bounded(L, "N = 64", 500);
}

/* ---------------------------------------------------------------------- */
// Overlap of half the diameter (D = 1, axis distance 0.5, crossing between
// nodes): energy 2/5 k_n (D/2)^5/2, normal force k_n (D/2)^3/2 on each
// fiber; fire separates them.
TEST(FiberExtremes, HalfDiameterOverlap)
{
  Lammps L(MPI_COMM_SELF);
  scene(L, 10.0, "fiber/hertz/history", "1.0 100.0 0.5", 200.0, 1.0, 1.0, false, "f f f");
  add_fiber(L, {{3.5, 5, 5}, {4.5, 5, 5}, {5.5, 5, 5}, {6.5, 5, 5}}, 1);
  add_fiber(L, {{5, 3.5, 5.5}, {5, 4.5, 5.5}, {5, 5.5, 5.5}, {5, 6.5, 5.5}}, 2);
  check_finite(L, "overlap D/2");
  EXPECT_EQ(cP(L, 1), 1.0);
  EXPECT_NEAR(L.thermo("evdwl"), 40.0 * std::pow(0.5, 2.5), 1e-12 * 40.0);
  const auto f = L.gather3("f");
  double fz2 = 0.0;    // total z force on fiber 2 (atoms 5-8)
  for (int i = 4; i < 8; i++) fz2 += f[3 * i + 2];
  EXPECT_NEAR(fz2, 100.0 * std::pow(0.5, 1.5), 1e-10 * 100.0);
  relax_bounded(L, "overlap D/2");
  EXPECT_LT(L.thermo("evdwl"), 1e-6);
}

/* ---------------------------------------------------------------------- */
// Box vs cutoff: pair fiber/hertz needs box lengths > 2 segmax. segmax 1.2,
// box 2.41 runs (fibers of 4 segments of 1: longer than the box, contacts
// with their own images); box 2.39 stops with the error naming the limit.
TEST(FiberExtremes, BoxJustAboveAndBelowTwiceSegmax)
{
  {
    Lammps L(MPI_COMM_SELF);
    scene(L, 2.41, "fiber/hertz/history segmax 1.2", "0.5 100.0 0.5", 200.0, 1.0, 1.0);
    random_fibers(L, 3, 4, 1.0, 2.41, 0.3, 17);
    check_finite(L, "box 2.41 = 2 segmax + 0.01");
    relax_bounded(L, "box 2.41", 300);
  }
  Lammps L(MPI_COMM_SELF);
  scene(L, 2.39, "fiber/hertz/history segmax 1.2", "0.5 100.0 0.5", 200.0, 1.0, 1.0);
  random_fibers(L, 3, 4, 1.0, 2.39, 0.3, 17);
  const std::string err = L.error_of("run 0 post no");
  std::printf("[ extremes ] box 2.39: %s\n", err.c_str());
  EXPECT_THAT(err, HasSubstr("must exceed twice segmax"));
  // and the same when a box change crosses the limit after a valid start
  Lammps M(MPI_COMM_SELF);
  scene(M, 2.5, "fiber/hertz segmax 1.2", "0.5 100.0", 200.0, 1.0, 1.0);
  random_fibers(M, 3, 4, 1.0, 2.5, 0.3, 17);
  check_finite(M, "box 2.5");
  M.cmd("change_box all x final 0 2.3 remap units box");
  EXPECT_THAT(M.error_of("run 0 post no"), HasSubstr("must exceed twice segmax"));
}

/* ---------------------------------------------------------------------- */
// Fibers longer than half the box: 8 fibers of length 4 (and one of 8) in
// a periodic box of 6; a fiber bonded into a ring across the box (straight,
// length 6, its own periodic image); segments longer than segmax are an error.
TEST(FiberExtremes, FibersLongerThanHalfBox)
{
  {
    Lammps L(MPI_COMM_SELF);
    scene(L, 6.0, "fiber/hertz/history", "0.5 100.0 0.5", 200.0, 1.0, 1.0);
    random_fibers(L, 8, 4, 1.0, 6.0, 0.3, 18);
    random_fibers(L, 1, 8, 1.0, 6.0, 0.3, 19, 9);
    std::vector<Vec3> ring;
    for (int k = 0; k < 6; k++) ring.push_back({0.5 + k, 3.0, 3.0});
    add_fiber(L, ring, 10, true);
    check_finite(L, "fibers longer than half the box");
    relax_bounded(L, "fibers longer than half the box", 300);
  }
  // a bond stretched beyond segmax stops with a clear error
  Lammps L(MPI_COMM_SELF);
  scene(L, 6.0, "fiber/hertz", "0.5 100.0", 200.0, 1.0, 1.0, false, "p p p");
  add_fiber(L, {{1, 3, 3}, {2, 3, 3}, {3.5, 3, 3}}, 1);
  EXPECT_THAT(L.error_of("run 0 post no"), HasSubstr("longer than segmax"));
}

/* ---------------------------------------------------------------------- */
// Long random sequence of compression (volume -2%, affine), shear (xy
// += 2% of the box, affine) and release (volume +2%, mode fixed) steps,
// 30 steps of fire (150 iterations each), on 25 frictional fibers
// (gamma_S = 0.5). After every force evaluation every sticking spring is
// checked against the Coulomb bound (recomputed from fix neigh/history, as
// in test_pair_fiber_friction.cpp). write_restart after step 15, a new
// instance reads it and does the last 15 steps: final positions, forces,
// pe and spring count as the uninterrupted run (1e-10 relative).
namespace {
constexpr double SBOX = 7.0;
void seq_settings(Lammps &L)
{
  L.cmds({"neighbor 0.3 bin", "neigh_modify every 1 delay 0 check yes", "comm_modify cutoff 4.0",
          "compute P all pair fiber/hertz/history",
          "thermo_style custom step pe ebond eangle evdwl press c_P[1] c_P[2] c_P[3] c_P[4]",
          "thermo_modify norm no", "min_style fire", "fix aff all fiber/affine",
          "fix ext all external pf/callback 1 1"});
}
void seq_scene(Lammps &L)
{
  L.cmds({"units lj", "atom_style angle", "atom_modify map array", "boundary p p p",
          fmt::format("region box prism 0 {0} 0 {0} 0 {0} 0 0 0", SBOX),
          "create_box 1 box bond/types 1 angle/types 1 extra/bond/per/atom 2 "
          "extra/angle/per/atom 3 extra/special/per/atom 6",
          "mass 1 1.0", "bond_style fiber/stretch", "bond_coeff 1 200.0 1.0",
          "angle_style fiber/bend", "angle_coeff 1 1.0", "special_bonds lj 1 1 1",
          "pair_style fiber/hertz/history", "pair_coeff 1 1 0.5 100.0 0.5"});
  seq_settings(L);
  random_fibers(L, 25, 4, 1.0, SBOX, 0.3, 20);
}
/* step k of the sequence: kind drawn from a fixed-seed generator */
void seq_step(Lammps &L, int kind)
{
  const double s = std::cbrt(0.98);
  if (kind == 0) {
    L.cmd("fix_modify aff mode affine");
    L.cmd(
        fmt::format("change_box all x scale {0:.17g} y scale {0:.17g} z scale {0:.17g} remap", s));
  } else if (kind == 1) {
    L.cmd("fix_modify aff mode affine");
    L.cmd(fmt::format("change_box all xy delta {:.17g} remap units box", 0.02 * SBOX));
  } else {
    L.cmd("fix_modify aff mode fixed");
    L.cmd(fmt::format("change_box all x scale {0:.17g} y scale {0:.17g} z scale {0:.17g} remap",
                      1.0 / s));
  }
  L.cmd("minimize 0.0 1.0e-8 150 300");
}
std::vector<int> seq_kinds(int n)
{
  std::mt19937 rng(77);
  std::vector<int> k(n);
  for (auto &v : k) v = (int) (rng() % 3);
  k[0] = 0;    // start by compressing (contacts to load)
  return k;
}
}    // namespace

TEST(FiberExtremes, RandomSequenceCoulombAndRestart)
{
  const int nsteps = 30, nhalf = 15;
  const auto kinds = seq_kinds(nsteps);
  const std::string dir = temp_dir(MPI_COMM_SELF);
  const std::string file = dir + "/seq.restart";

  Lammps U(MPI_COMM_SELF);
  seq_scene(U);
  CoulombCheck chk{U.lmp};
  lammps_set_fix_external_callback(U.lmp, (char *) "ext", &coulomb_callback, &chk);
  U.cmd("minimize 0.0 1.0e-8 300 600");
  double pemax = 0.0;
  for (int k = 0; k < nsteps; k++) {
    if (k == nhalf) {
      U.cmd("write_restart " + file);
      U.run0();    // the reader needs one force evaluation before change_box
    }
    seq_step(U, kinds[k]);
    const double pe = U.thermo("pe");
    EXPECT_TRUE(std::isfinite(pe)) << "step " << k;
    pemax = std::max(pemax, pe);
  }
  U.run0();
  std::printf("[ sequence ] %ld evaluations, %ld spring checks, max |F_t|/(gamma F_n) = %.15g, "
              "violations %ld, breaks %g, contacts %g, springs %g, max pe %.6g\n",
              chk.nevals, chk.nsprings, chk.max_ratio, chk.nviolations, cP(U, 4), cP(U, 1),
              cP(U, 2), pemax);
  EXPECT_GT(chk.nevals, 1000);
  EXPECT_GT(chk.nsprings, 1000);
  EXPECT_EQ(chk.nnonfinite, 0);
  EXPECT_EQ(chk.nviolations, 0);
  EXPECT_LE(chk.max_ratio, 1.0 + 1e-12);
  EXPECT_GT(chk.max_ratio, 0.3);    // not vacuous: springs got loaded
  check_finite(U, "sequence end");

  Lammps R(MPI_COMM_SELF);
  R.cmd("read_restart " + file);
  seq_settings(R);
  CoulombCheck chr{R.lmp};
  lammps_set_fix_external_callback(R.lmp, (char *) "ext", &coulomb_callback, &chr);
  R.run0();
  for (int k = nhalf; k < nsteps; k++) seq_step(R, kinds[k]);
  R.run0();
  const auto xu = U.gather3("x"), xr = R.gather3("x");
  const auto fu = U.gather3("f"), fr = R.gather3("f");
  double fm = 0.0;
  for (double v : fu) fm = std::max(fm, std::fabs(v));
  const double dx = max_image_diff(U, xu, xr), df = max_abs_diff(fu, fr);
  std::printf("[ sequence ] restart: max |dx| %.3g (box %.3g), max |df| %.3g (max |f| %.3g), "
              "pe %.17g vs %.17g, springs %g vs %g\n",
              dx, SBOX, df, fm, U.thermo("pe"), R.thermo("pe"), cP(U, 2), cP(R, 2));
  // The restarted run repeats the second half: equal up to roundoff grown
  // over 15 minimizations. Right after read_restart, LAMMPS 4 Feb 2025 has
  // positions 1.8e-15 from the writer's (29 Sep 2021: identical), grown to
  // 1.7e-13 at the end. Positions to 1e-10 of the box; forces to what such a position
  // error gives through the stiffest spring, K_S/l0^2 = 200 (the Hertz
  // stiffness 1.5 k_n delta^1/2 stays below 1.5 k_n (D/2)^1/2 = 106).
  EXPECT_LT(dx, 1e-10 * SBOX);
  EXPECT_LT(df, 200.0 * 1e-10 * SBOX);
  EXPECT_NEAR(R.thermo("pe"), U.thermo("pe"), 1e-10 * std::fabs(U.thermo("pe")));
  EXPECT_EQ(cP(U, 2), cP(R, 2));
  EXPECT_EQ(chr.nviolations, 0);
  remove_dir(dir, MPI_COMM_SELF);
}
