/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   pair_style fiber/hertz (normal Hertz contact between fiber segments) in
   a serial LAMMPS instance: hand-computed forces and energies, the joint
   rule (sliding flatness, one contact on the outside of a bent joint),
   forces = -grad E by finite differences on a dense random assembly,
   Newton's third law and zero torque, the virial against a finite
   difference of the energy under box strain, and bad-input errors.
   Bonds and angles are bond_style/angle_style zero, so that all forces and
   energies are the pair style's (pe = evdwl).
------------------------------------------------------------------------- */

#include "lammps_fixture.h"

#include <fstream>
#include <iterator>

using namespace FiberTest;
using ::testing::HasSubstr;

namespace {

/* box, zero bond/angle styles, special_bonds lj 1 1 1, pair fiber/hertz with
   one type (D, kn) and further pair_style keywords (options), and the
   contact count as c_p[1] */
void hertz_setup(Lammps &L, const Vec3 &lo, const Vec3 &hi, const std::string &periodicity,
                 double D, double kn, double segmax, const std::string &options = "")
{
  fiber_box(L, lo, hi, periodicity);
  L.cmds({"bond_style zero", "bond_coeff 1 1.0", "angle_style zero", "angle_coeff 1",
          "special_bonds lj 1 1 1",
          fmt::format("pair_style fiber/hertz segmax {:.17g} {}", segmax, options),
          fmt::format("pair_coeff 1 1 {:.17g} {:.17g}", D, kn), "compute p all pair fiber/hertz",
          "thermo_style custom step pe evdwl press pxx pyy pzz pxy pxz pyz c_p[1] vol",
          "thermo_modify norm no"});
}

struct Eval {
  double e, ncontact;
  std::vector<double> f;
};

/* first element of compute p (number of contacts), as evaluated by the
   thermo output of the last run (lammps_get_thermo knows no c_ keywords) */
double ncontacts(Lammps &L)
{
  auto *v = (double *) lammps_extract_compute(L.lmp, "p", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  return v ? v[0] : -1.0;
}

Eval evaluate(Lammps &L)
{
  L.run0();
  return {L.thermo("evdwl"), ncontacts(L), L.gather3("f")};
}

// the largest |F + dE/dx| over every coordinate, dE/dx by central
// differences of step h (forces r0 at the current positions, restored after)
double force_error(Lammps &L, const Eval &r0, double h)
{
  const std::vector<double> x0 = L.gather3("x");
  double worst = 0.0;
  for (int i = 0; i < L.natoms(); i++)
    for (int d = 0; d < 3; d++) {
      std::vector<double> x = x0;
      x[3 * i + d] += h;
      L.scatter_x(x);
      const double ep = evaluate(L).e;
      x[3 * i + d] -= 2 * h;
      L.scatter_x(x);
      const double em = evaluate(L).e;
      worst = std::max(worst, std::fabs(-(ep - em) / (2 * h) - r0.f[3 * i + d]));
    }
  L.scatter_x(x0);
  return worst;
}

Vec3 sum_force(const std::vector<double> &f, int first, int n)
{
  Vec3 s = {0, 0, 0};
  for (int i = first - 1; i < first - 1 + n; i++)
    for (int d = 0; d < 3; d++) s[d] += f[3 * i + d];
  return s;
}

/* one contact of overlap delta between two single-segment fibers (atoms
   1-2 and 3-4) under the law F = k_n delta^a (Hertz: a = 3/2): energy
   k_n delta^(a+1) / (a+1), one contact, and node forces w[i] F along axis,
   zero across it. Tolerance 1e-12 relative: a handful of floating-point
   operations on exact inputs. */
void expect_point_contact(const Eval &r, double kn, double delta, int axis, const double (&w)[4],
                          double a = 1.5)
{
  const double F = kn * std::pow(delta, a), E = kn * std::pow(delta, a + 1.0) / (a + 1.0);
  EXPECT_NEAR(r.e, E, 1e-12 * E);
  EXPECT_EQ(r.ncontact, 1.0);
  for (int i = 0; i < 4; i++)
    for (int d = 0; d < 3; d++)
      EXPECT_NEAR(r.f[3 * i + d], d == axis ? w[i] * F : 0.0, 1e-12 * F)
          << "atom " << i + 1 << ", direction " << d;
}

}    // namespace

/* ---------------------------------------------------------------------- */
// Two single-segment fibers crossed at 90 degrees: A along x through
// s = 0.25, B along y through t = 0.2 at height d = 0.8 above A, D = 1,
// k_n = 1000: delta = 0.2, F = k_n delta^1.5 along z, E = 0.4 k_n delta^2.5,
// node forces split (0.75, 0.25) on A and (0.8, 0.2) on B, virial
// W_zz = d F (the only nonzero component). Tolerance 1e-12 relative: a
// handful of floating-point operations on exact inputs.
TEST(PairFiberHertz, CrossedHandValues)
{
  Lammps L(MPI_COMM_SELF);
  const double D = 1.0, kn = 1000.0, d = 0.8;
  hertz_setup(L, {-5, -5, -5}, {5, 5, 5}, "f f f", D, kn, 2.5);
  add_fiber(L, {{-0.5, 0, 0}, {1.5, 0, 0}}, 1);
  add_fiber(L, {{0, -0.4, d}, {0, 1.6, d}}, 2);
  expect_point_contact(evaluate(L), kn, D - d, 2, {-0.75, -0.25, 0.8, 0.2});
  const double F = kn * std::pow(D - d, 1.5);
  const double V = 1000.0;
  EXPECT_NEAR(L.thermo("pzz"), d * F / V, 1e-12 * d * F / V);
  EXPECT_NEAR(L.thermo("press"), d * F / V / 3, 1e-12 * d * F / V);
  for (const char *k : {"pxx", "pyy", "pxy", "pxz", "pyz"})
    EXPECT_NEAR(L.thermo(k), 0.0, 1e-14) << k;
  // apart: no contact, no force
  L.cmd("displace_atoms all move 0 0 0 units box");
  L.cmd("group b id 3 4");
  L.cmd("displace_atoms b move 0 0 0.25 units box");
  const Eval r2 = evaluate(L);
  EXPECT_EQ(r2.e, 0.0);
  EXPECT_EQ(r2.ncontact, 0.0);
  EXPECT_EQ(max_abs_diff(r2.f, std::vector<double>(12, 0.0)), 0.0);
}

// The same crossing with law hertz (the default, spelt out) and law linear:
// F = k_n delta, E = 1/2 k_n delta^2 there, with the same split and virial
// W_zz = d F; 1e-12 relative as above
TEST(PairFiberHertz, LawCrossedHandValues)
{
  const double D = 1.0, kn = 1000.0, d = 0.8;
  for (const double a : {1.5, 1.0}) {
    Lammps L(MPI_COMM_SELF);
    hertz_setup(L, {-5, -5, -5}, {5, 5, 5}, "f f f", D, kn, 2.5,
                a == 1.0 ? "law linear" : "law hertz");
    add_fiber(L, {{-0.5, 0, 0}, {1.5, 0, 0}}, 1);
    add_fiber(L, {{0, -0.4, d}, {0, 1.6, d}}, 2);
    expect_point_contact(evaluate(L), kn, D - d, 2, {-0.75, -0.25, 0.8, 0.2}, a);
    const double F = kn * std::pow(D - d, a), V = 1000.0;
    EXPECT_NEAR(L.thermo("pzz"), d * F / V, 1e-12 * d * F / V) << a;
  }
}

// law linear is kept in restart files, by both styles (fiber/hertz/history
// writes its settings after fiber/hertz's): read back, the crossing above
// has the linear law's energy and forces
TEST(PairFiberHertz, LawSurvivesRestart)
{
  const double D = 1.0, kn = 1000.0, d = 0.8;
  for (const std::string style : {"fiber/hertz", "fiber/hertz/history"}) {
    const bool history = style != "fiber/hertz";
    const std::string file = "fiberfric_law.restart";
    Lammps L(MPI_COMM_SELF);
    fiber_box(L, {-5, -5, -5}, {5, 5, 5}, "f f f");
    L.cmds({"bond_style zero", "bond_coeff 1 1.0", "angle_style zero", "angle_coeff 1",
            "special_bonds lj 1 1 1",
            "pair_style " + style + " segmax 2.5 law linear" + (history ? " slip truncate" : ""),
            fmt::format("pair_coeff 1 1 {} {}{}", D, kn, history ? " 0.5" : "")});
    add_fiber(L, {{-0.5, 0, 0}, {1.5, 0, 0}}, 1);
    add_fiber(L, {{0, -0.4, d}, {0, 1.6, d}}, 2);
    L.run0();
    L.cmd("write_restart " + file);
    L.cmds({"clear", "read_restart " + file, "compute p all pair " + style,
            "thermo_style custom step pe evdwl c_p[1]", "thermo_modify norm no"});
    std::remove(file.c_str());
    expect_point_contact(evaluate(L), kn, D - d, 2, {-0.75, -0.25, 0.8, 0.2}, 1.0);
  }
}

// a restart file of another settings layout stops read_restart with an error
// naming the tag (not a misread): the file of LawSurvivesRestart with the
// layout tag, which no double of the settings can contain by chance here,
// overwritten by layout 1's
TEST(PairFiberHertz, RestartOfOtherLayoutStops)
{
  const std::string file = "fiberfric_layout.restart";
  {
    Lammps L(MPI_COMM_SELF);
    hertz_setup(L, {-5, -5, -5}, {5, 5, 5}, "f f f", 1.0, 1000.0, 2.5, "law linear");
    add_fiber(L, {{-0.5, 0, 0}, {1.5, 0, 0}}, 1);
    L.run0();
    L.cmd("write_restart " + file);
  }
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const int layout = 0x46460002, older = 0x46460001;
  const std::string tag(reinterpret_cast<const char *>(&layout), sizeof(int));
  const auto at = bytes.find(tag);
  ASSERT_NE(at, std::string::npos) << "no layout tag in " << file;
  EXPECT_EQ(bytes.find(tag, at + 1), std::string::npos) << "the tag is in the file twice";
  bytes.replace(at, sizeof(int), reinterpret_cast<const char *>(&older), sizeof(int));
  std::ofstream(file, std::ios::binary) << bytes;
  Lammps L(MPI_COMM_SELF);
  EXPECT_THAT(L.error_of("read_restart " + file),
              HasSubstr("Pair style fiber/hertz: restart file of another FIBERFRIC layout "
                        "(tag 0x46460001, this version reads 0x46460002)"));
  std::remove(file.c_str());
}

// Parallel segments at distance d, overlapping over part of their length:
// one point contact of F = k_n delta^1.5, shared half and half between the
// two ends of the overlap (FiberContact::parallel_blend: both are equally
// near), so the force splits by the mean of their barycentric weights.
// A: x in [0, 2]; B: x in [0.5, 1.3] at y = d: B's ends are at s = 0.25
// (t = 0) and s = 0.65 (t = 1).
TEST(PairFiberHertz, ParallelHandValues)
{
  Lammps L(MPI_COMM_SELF);
  const double D = 0.5, kn = 200.0, d = 0.35;
  hertz_setup(L, {-5, -5, -5}, {5, 5, 5}, "f f f", D, kn, 2.5);
  add_fiber(L, {{0, 0, 0}, {2, 0, 0}}, 1);
  add_fiber(L, {{0.5, d, 0}, {1.3, d, 0}}, 2);
  expect_point_contact(evaluate(L), kn, D - d, 1, {-0.55, -0.45, 0.5, 0.5});
}

/* Two straight 4-segment fibers (segments of length 1), their axes h = 0.1
   apart along z, D = 1: B is A lifted by h, shifted along x by `shift` and
   turned by theta about the z axis through the point (X, 0, h). Their
   distance is then h exactly at the crossing x = X for every theta, and
   larger everywhere else: one contact of overlap D - h. */
std::vector<Vec3> turned_fiber(double X, double shift, double h, double theta)
{
  std::vector<Vec3> b;
  for (int k = 0; k < 5; k++) {
    const double u = k + shift - X;
    b.push_back({X + u * std::cos(theta), u * std::sin(theta), h});
  }
  return b;
}

// Parallel and nearly parallel fibers: the contact of exactly parallel
// fibers is the limit of the nearly parallel one. B turned by theta = 0,
// +-1e-12 .. 1e-2 about the crossing at the middle of segments, at joints
// of one or both fibers and at free ends (with B shifted by half a segment
// or not). At every angle: one contact, E = 0.4 k_n (D - h)^2.5 and a total
// force k_n (D - h)^1.5 on B along z (in-plane: as far as the normal leans
// where the contact is taken), each to what the nearly parallel segment
// pairs blend in from the ends of their overlaps (FiberContact::
// parallel_blend, for theta < 1e-2): at most half of each end's distance
// excess, and the ends are up to 4.5 from the crossing, where the distance
// exceeds h by g = (4.5 theta)^2 / (2 h). Along each fiber those excesses
// add up to g, so |E - E_0| <= 2 F g, and |F_z - F| <= 6 F g / (D - h)
// (each share moves the force by up to 1.5 F / (D - h) per unit of excess,
// the slope of the window's weight as much again), plus 1e-9 relative
// (below the parallel threshold, theta < 1e-6, the contact itself sits at
// an end of the overlap). Measured: 0.2 and 0.7 of these bounds.
TEST(PairFiberHertz, ParallelIsLimitOfNearlyParallel)
{
  const double D = 1.0, kn = 50.0, h = 0.1;
  const double F = kn * std::pow(D - h, 1.5), E = 0.4 * kn * std::pow(D - h, 2.5);
  const double pivots[][2] = {{1.5, 0.0}, {2.0, 0.0}, {2.0, 0.5}, {1.5, 0.5},
                              {0.0, 0.0}, {4.0, 0.0}, {0.5, 0.5}, {0.3, 0.0}};
  double worst = 0.0, worstf = 0.0;
  for (const auto &pv : pivots) {
    Lammps L(MPI_COMM_SELF);
    hertz_setup(L, {-6, -6, -6}, {10, 6, 6}, "f f f", D, kn, 1.5);
    add_fiber(L, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}}, 1);
    add_fiber(L, turned_fiber(pv[0], pv[1], h, 0.0), 2);
    std::vector<double> x = L.gather3("x");
    for (int sign = -1; sign <= 1; sign += 2)
      for (int e = -13; e <= -2; e++) {
        const double theta = (e == -13) ? 0.0 : sign * std::pow(10.0, e);
        const std::vector<Vec3> b = turned_fiber(pv[0], pv[1], h, theta);
        for (int k = 0; k < 5; k++)
          for (int d = 0; d < 3; d++) x[3 * (5 + k) + d] = b[k][d];
        L.scatter_x(x);
        const Eval r = evaluate(L);
        const Vec3 fb = sum_force(r.f, 6, 5);
        const std::string where = fmt::format("pivot {} shift {} theta {:g}", pv[0], pv[1], theta);
        const double g = std::pow(4.5 * theta, 2) / (2 * h);
        EXPECT_EQ(r.ncontact, 1.0) << where;
        EXPECT_NEAR(r.e, E, 2 * F * g + 1e-9 * E) << where;
        EXPECT_NEAR(fb[2], F, 6 * F * g / (D - h) + 1e-9 * F) << where;
        // an end of the overlap is up to 4 from the crossing: n leans by 4 theta / h
        EXPECT_NEAR(std::hypot(fb[0], fb[1]), 0.0, F * (4.0 * std::fabs(theta) / h + 1e-9))
            << where;
        worst = std::max(worst, std::fabs(r.e - E) / (2 * F * g + 1e-9 * E));
        worstf = std::max(worstf, std::fabs(fb[2] - F) / (6 * F * g / (D - h) + 1e-9 * F));
      }
  }
  std::printf("  parallel limit: max energy, force deviation / bound %.3g, %.3g\n", worst, worstf);
}

// Turned in the plane of the two axes instead (B lifted by h along y, turned
// about z through its middle): the distance now varies along the fibers and
// the energy with theta, continuously: |E(theta) - E(0)| is at most the
// largest contact force times the largest displacement of a point of B,
// 2 |theta|, and the contact count stays 1.
TEST(PairFiberHertz, ParallelInPlaneContinuous)
{
  const double D = 1.0, kn = 50.0, h = 0.1;
  const double Fmax = kn * std::pow(D - h + 0.1, 1.5);
  Lammps L(MPI_COMM_SELF);
  hertz_setup(L, {-6, -6, -6}, {10, 6, 6}, "f f f", D, kn, 1.5);
  add_fiber(L, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}}, 1);
  add_fiber(L, {{0, h, 0}, {1, h, 0}, {2, h, 0}, {3, h, 0}, {4, h, 0}}, 2);
  std::vector<double> x = L.gather3("x");
  const double E0 = evaluate(L).e;
  for (int sign = -1; sign <= 1; sign += 2)
    for (int e = -12; e <= -2; e++) {
      const double theta = sign * std::pow(10.0, e);
      for (int k = 0; k < 5; k++) {
        x[3 * (5 + k) + 0] = 2.0 + (k - 2) * std::cos(theta);
        x[3 * (5 + k) + 1] = h + (k - 2) * std::sin(theta);
      }
      L.scatter_x(x);
      const Eval r = evaluate(L);
      EXPECT_EQ(r.ncontact, 1.0) << theta;
      EXPECT_LE(std::fabs(r.e - E0), Fmax * 2.0 * std::fabs(theta) + 1e-12 * E0) << theta;
    }
}

// Coincident collinear fibers pushed apart without friction conserve energy
// (the contact count no longer drops from one per segment pair to one as
// they leave exact alignment): fix nve, timestep 1e-4, total energy at the
// end within 1% of the start (the Verlet error of this step is far smaller).
TEST(PairFiberHertz, CoincidentFibersConserveEnergy)
{
  Lammps L(MPI_COMM_SELF);
  fiber_box(L, {-6, -6, -6}, {10, 6, 6}, "f f f");
  fiber_styles(L, 361.0, 1.0, 1.0);
  L.cmds({"special_bonds lj 1 1 1", "pair_style fiber/hertz", "pair_coeff 1 1 1.0 50"});
  add_fiber(L, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}}, 1);
  add_fiber(L, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}}, 2);
  L.cmds({"thermo_style custom step pe ke etotal", "thermo_modify norm no", "fix nve all nve",
          "timestep 1.0e-4", "run 0 post no"});
  const double e0 = L.thermo("etotal");
  EXPECT_NEAR(e0, 0.4 * 50.0, 1e-12 * 20.0);    // one contact of overlap D
  L.cmd("run 20000 post no");
  const double e1 = L.thermo("etotal");
  EXPECT_NEAR(e1, e0, 0.01 * e0);
  EXPECT_GT(L.thermo("ke"), 0.5 * e0);    // they did fly apart
}

// End of B (a segment along z ending 0.3 above the middle of A, tilted):
// the contact is between B's end node and A's point below it.
// A: (-1,0,0)-(1,0,0); B: (0.2, 0.3, 0)-(0.2, 1.3, 0.5): closest s = 0.6, t = 0.
TEST(PairFiberHertz, EndAgainstMiddle)
{
  Lammps L(MPI_COMM_SELF);
  const double D = 0.4, kn = 50.0, d = 0.3;
  hertz_setup(L, {-5, -5, -5}, {5, 5, 5}, "f f f", D, kn, 2.5);
  add_fiber(L, {{-1, 0, 0}, {1, 0, 0}}, 1);
  add_fiber(L, {{0.2, d, 0}, {0.2, 1.3, 0.5}}, 2);
  expect_point_contact(evaluate(L), kn, D - d, 1, {-0.4, -0.6, 1.0, 0.0});
}

/* ---------------------------------------------------------------------- */
// Sliding flatness (joint rule). A: straight, 4 segments of length 1 along x
// (nodes x = 0..4, z = 0). B: straight, 4 segments of length 1 in the plane
// z = d at angle phi = 30, 60, 90 degrees to A, nodes
// B_k = (X + (k - kc) cos phi, (k - kc) sin phi, d), so the crossing is at
// x = X on A and at parameter kc (in segments) on B. Slid along A (X from 1
// to 3 through A's nodes 1, 2, 3, with kc = 2 on B's node or kc = 1.5 mid
// segment) and along B (kc from 1 to 3 through B's nodes, with X = 2 on A's
// node or X = 2.5), 41 positions each (steps of 0.05, the nodes exactly).
// The axes are always d apart, so the exact total force on each fiber is
// F = k_n (D - d)^1.5 along z, from one contact. Required at every
// position, including exactly on nodes of one or both fibers:
// |Fz - F| <= 1e-10 F, in-plane components <= 1e-10 F, c_p[1] = 1.
TEST(PairFiberHertz, SlidingFlatness)
{
  const double D = 0.6, kn = 100.0, d = 0.45;
  const double F = kn * std::pow(D - d, 1.5);
  double worst = 0.0;
  for (double phideg : {30.0, 60.0, 90.0}) {
    const double phi = phideg * M_PI / 180.0;
    const double c = std::cos(phi), sn = std::sin(phi);
    for (int along = 0; along < 2; along++)
      for (int other = 0; other < 2; other++) {
        Lammps L(MPI_COMM_SELF);
        hertz_setup(L, {-6, -6, -6}, {10, 10, 6}, "f f f", D, kn, 1.5);
        add_fiber(L, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}}, 1);
        std::vector<Vec3> b;
        for (int k = 0; k < 5; k++) b.push_back({2.0 + (k - 2) * c, (k - 2) * sn, d});
        add_fiber(L, b, 2);
        std::vector<double> x = L.gather3("x");
        for (int i = 0; i <= 40; i++) {
          const double slide = 1.0 + i * 0.05;    // exactly 1, 2, 3 at i = 0, 20, 40
          const double X = along ? (other ? 2.5 : 2.0) : slide;
          const double kc = along ? slide : (other ? 1.5 : 2.0);
          for (int k = 0; k < 5; k++) {
            x[3 * (5 + k) + 0] = X + (k - kc) * c;
            x[3 * (5 + k) + 1] = (k - kc) * sn;
            x[3 * (5 + k) + 2] = d;
          }
          L.scatter_x(x);
          const Eval r = evaluate(L);
          const Vec3 fa = sum_force(r.f, 1, 5), fb = sum_force(r.f, 6, 5);
          const double err = std::max({std::fabs(fb[2] - F), std::fabs(fa[2] + F), std::fabs(fa[0]),
                                       std::fabs(fa[1]), std::fabs(fb[0]), std::fabs(fb[1])}) /
              F;
          worst = std::max(worst, err);
          EXPECT_LT(err, 1e-10) << "phi " << phideg << " X " << X << " kc " << kc << " Fz " << fb[2]
                                << " vs " << F;
          EXPECT_EQ(r.ncontact, 1.0) << "phi " << phideg << " X " << X << " kc " << kc;
          EXPECT_NEAR(r.e, 0.4 * F * (D - d), 1e-10 * F * (D - d));
        }
      }
  }
  std::printf("  sliding flatness: max relative deviation of total force %.3g\n", worst);
}

// A bent fiber (two segments meeting at the apex (0,0,0) at 2 x 26.6 degrees)
// touched on the outside of its joint by a straight fiber passing above the
// apex, along z and along x: exactly one contact, F = k_n delta^1.5 on the
// apex node alone. Touched on the inside of the bend (below the apex, close
// to both arms) it has two genuine local minima, one per arm.
TEST(PairFiberHertz, BentJointOutsideOneContact)
{
  const double D = 0.5, kn = 100.0, d = 0.4;
  const double F = kn * std::pow(D - d, 1.5);
  const std::vector<std::vector<Vec3>> touch = {{{0, d, -1.5}, {0, d, 0.2}, {0, d, 1.5}},
                                                {{-1.5, d, 0}, {0.3, d, 0}, {1.5, d, 0}}};
  for (const auto &b : touch)
    for (int order = 0; order < 2; order++) {    // bent fiber first or second (tags)
      Lammps L(MPI_COMM_SELF);
      hertz_setup(L, {-5, -5, -5}, {5, 5, 5}, "f f f", D, kn, 2.0);
      const std::vector<Vec3> bent = {{-1, -0.5, 0}, {0, 0, 0}, {1, -0.5, 0}};
      const int fb = order ? add_fiber(L, b, 1) : 0;
      const int fa = add_fiber(L, bent, 2);
      if (!order) add_fiber(L, b, 1);
      const Eval r = evaluate(L);
      EXPECT_EQ(r.ncontact, 1.0);
      EXPECT_NEAR(r.e, 0.4 * F * (D - d), 1e-12 * F);
      const int apex = fa + 1;
      EXPECT_NEAR(r.f[3 * (apex - 1) + 1], -F, 1e-12 * F);
      EXPECT_NEAR(r.f[3 * (fa - 1) + 1], 0.0, 1e-12 * F);
      EXPECT_NEAR(r.f[3 * (fa + 1) + 1], 0.0, 1e-12 * F);
      (void) fb;
    }
  // inside of the bend: a fiber along z at y = -0.3 is 0.3 below the apex and
  // |(-0.3) * 2/sqrt(5)| = 0.268 from each arm's axis -> two contacts; the
  // apex, a barrier between them inside both overlaps, takes its own overlap
  // D - 0.3 off once
  Lammps L(MPI_COMM_SELF);
  hertz_setup(L, {-5, -5, -5}, {5, 5, 5}, "f f f", D, kn, 2.0);
  add_fiber(L, {{-1, -0.5, 0}, {0, 0, 0}, {1, -0.5, 0}}, 1);
  add_fiber(L, {{0, -0.3, -1.5}, {0, -0.3, 0.1}, {0, -0.3, 1.5}}, 2);
  const Eval r = evaluate(L);
  EXPECT_EQ(r.ncontact, 2.0);
  const double dist = 0.3 * 2.0 / std::sqrt(5.0);
  EXPECT_NEAR(r.e, 0.4 * kn * (2 * std::pow(D - dist, 2.5) - std::pow(D - 0.3, 2.5)), 1e-12 * kn);
}

/* ---------------------------------------------------------------------- */
// A straight fiber along z slides inside a bent joint (apex at the origin,
// arms down to (+-1, -0.5)) at y = -0.3: two contacts, one per arm, with the
// apex a barrier between them, until at x = 0.15 the contact on the left arm
// reaches the apex and ends there with the apex's overlap 0.165 (D = 0.5).
// Without the apex correction the energy would drop by 2/5 k_n 0.165^2.5 =
// 0.44 and the force by k_n 0.165^1.5 = 6.7 there. Checked: over steps of
// h = 1e-4 the energy changes by no more than max|F_x| h (+1%, the force's
// change over a step), and F_x by no more than 0.05 (its slope is at most
// about 1.5 k_n sqrt(0.2) = 67 per unit length, i.e. 0.007 per step).
TEST(PairFiberHertz, SlideIntoBentJointContinuous)
{
  const double D = 0.5, kn = 100.0, h = 1e-4;
  Lammps L(MPI_COMM_SELF);
  hertz_setup(L, {-5, -5, -5}, {5, 5, 5}, "f f f", D, kn, 4.0);
  add_fiber(L, {{-1, -0.5, 0}, {0, 0, 0}, {1, -0.5, 0}}, 1);
  const int b = add_fiber(L, {{0.1, -0.3, -1.5}, {0.1, -0.3, 1.5}}, 2);
  std::vector<double> x = L.gather3("x");
  double e0 = 0.0, f0 = 0.0, maxjump = 0.0, maxdf = 0.0;
  int ncontact_before = 0, ncontact_after = 0;
  for (int k = 0; k <= 1000; k++) {
    const double x0 = 0.1 + k * h;
    x[3 * (b - 1)] = x[3 * b] = x0;
    L.scatter_x(x);
    const Eval r = evaluate(L);
    const double fx = sum_force(r.f, b, 2)[0];
    if (k > 0) {
      maxjump = std::max(maxjump,
                         std::fabs(r.e - e0) / (1.01 * std::max(std::fabs(fx), std::fabs(f0)) * h));
      maxdf = std::max(maxdf, std::fabs(fx - f0));
    }
    if (k == 0) ncontact_before = (int) r.ncontact;
    ncontact_after = (int) r.ncontact;
    e0 = r.e;
    f0 = fx;
  }
  EXPECT_EQ(ncontact_before, 2);
  EXPECT_EQ(ncontact_after, 1);
  EXPECT_LE(maxjump, 1.0);
  EXPECT_LE(maxdf, 0.05);
}

/* ---------------------------------------------------------------------- */
// dense random assembly: 80 fibers of 4 segments (random bends up to 60
// degrees, lengths 1 +- 10%) in a periodic 6 x 6 x 6 box, D = 0.6
void dense_assembly(Lammps &L, unsigned seed, bool periodic = true, const std::string &options = "")
{
  hertz_setup(L, {0, 0, 0}, {6, 6, 6}, periodic ? "p p p" : "f f f", 0.6, 100.0, 1.3, options);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int m = 1; m <= 80; m++) {
    Vec3 start = {6 * u(rng), 6 * u(rng), 6 * u(rng)};
    auto nodes = random_fiber(rng, start, 4, 1.0, 0.1, 1.05);
    if (!periodic)    // keep inside: reflect into [0.2, 5.8]
      for (auto &p : nodes)
        for (auto &c : p) c = std::min(5.8, std::max(0.2, c));
    add_fiber(L, nodes, m);
  }
}

// Forces are minus the gradient of the total energy: central differences
// with h = 1e-6 on every coordinate of 100 random atoms. The truncation
// error is h^2/6 |E'''| ~ 1e-12 k_n / sqrt(delta) and the rounding error
// 1e-16 |E| / h ~ 1e-9, so the tolerance is 1e-6 of the largest force (the
// measured error is reported). Hundreds of contacts, near-joint ones among
// them (the random bends make many closest points land on joints). With
// the pair_style keywords options.
void forces_are_minus_energy_gradient(const std::string &options)
{
  Lammps L(MPI_COMM_SELF);
  dense_assembly(L, 11, true, options);
  const Eval r0 = evaluate(L);
  std::printf("  dense assembly: %d atoms, %g contacts, E = %.6g\n", L.natoms(), r0.ncontact, r0.e);
  ASSERT_GE(r0.ncontact, 200.0);
  double fmax = 0.0;
  for (double v : r0.f) fmax = std::max(fmax, std::fabs(v));
  const std::vector<double> x0 = L.gather3("x");
  const double h = 1e-6;
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> pick(0, L.natoms() - 1);
  double worst = 0.0;
  for (int n = 0; n < 100; n++) {
    const int i = pick(rng);
    for (int d = 0; d < 3; d++) {
      std::vector<double> x = x0;
      x[3 * i + d] = x0[3 * i + d] + h;
      L.scatter_x(x);
      const double ep = evaluate(L).e;
      x[3 * i + d] = x0[3 * i + d] - h;
      L.scatter_x(x);
      const double em = evaluate(L).e;
      const double fd = -(ep - em) / (2 * h);
      const double err = std::fabs(fd - r0.f[3 * i + d]);
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-6 * fmax) << "atom " << i + 1 << " dim " << d << " force "
                                  << r0.f[3 * i + d] << " fd " << fd;
    }
  }
  L.scatter_x(x0);
  std::printf("  max |F + dE/dx| = %.3g (max |F| = %.3g)\n", worst, fmax);
}

TEST(PairFiberHertz, ForcesAreMinusEnergyGradient)
{
  forces_are_minus_energy_gradient("");
}

// the same with law linear (its third derivative vanishes but where an
// overlap starts: the error is rounding, unless a contact forms within h)
TEST(PairFiberHertz, LinearLawForcesAreMinusEnergyGradient)
{
  forces_are_minus_energy_gradient("law linear");
}

// Near-joint contacts, by construction: a straight fiber crossing a bent
// 4-segment fiber (bends of 20 degrees at each inner node) on the outside,
// with the crossing placed at offsets -0.1 .. 0.1 from a joint (including
// 0 and +-1e-7, inside the finite-difference step): the closest point is
// the joint node itself for |offset| < ~0.42 tan(10 deg) = 0.074 and moves
// onto an arm beyond, so both the joint rule and the hand-over between the
// joint and an arm are crossed; in both tag orders.
// Forces = -grad E (h = 1e-6, tolerance 1e-6 max |F|, as above), and the
// energy along the offset path is continuous: neighbouring offsets differ
// by at most max|F| x (offset step) x 1.01.
TEST(PairFiberHertz, NearJointFiniteDifference)
{
  const double D = 0.5, kn = 100.0;
  const double th = 20.0 * M_PI / 180.0;
  // bent fiber in the xy plane, joint 2 at the origin, arms bending down (-y)
  std::vector<Vec3> bent = {{0, 0, 0}};
  for (int side = -1; side <= 1; side += 2) {
    Vec3 p = {0, 0, 0};
    for (int k = 1; k <= 2; k++) {
      const double ang = k * th;
      p = {p[0] + side * std::cos(ang - th / 2), p[1] - std::sin(ang - th / 2), 0};
      if (side < 0)
        bent.insert(bent.begin(), p);
      else
        bent.push_back(p);
    }
  }
  double worst = 0.0;
  const std::vector<double> offsets = {-0.1, -0.08, -0.074, -0.06, -1e-2, -1e-3, -1e-7, 0.0,
                                       1e-7, 1e-3,  1e-2,   0.06,  0.074, 0.08,  0.1};
  for (int order = 0; order < 2; order++) {
    double eprev = -1, oprev = 0, fmaxprev = 0;
    for (double off : offsets) {
      Lammps L(MPI_COMM_SELF);
      hertz_setup(L, {-5, -5, -5}, {5, 5, 5}, "f f f", D, kn, 1.5);
      const std::vector<Vec3> cross = {{off, 0.42, -1.2}, {off + 0.1, 0.40, 0.0}, {off, 0.41, 1.1}};
      if (order) add_fiber(L, cross, 1);
      add_fiber(L, bent, 2);
      if (!order) add_fiber(L, cross, 1);
      const Eval r0 = evaluate(L);
      EXPECT_EQ(r0.ncontact, 1.0) << off;
      double fmax = 0.0;
      for (double v : r0.f) fmax = std::max(fmax, std::fabs(v));
      ASSERT_GT(fmax, 0.0);
      const double err = force_error(L, r0, 1e-6);
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-6 * fmax) << "offset " << off;
      if (eprev >= 0)
        EXPECT_LE(std::fabs(r0.e - eprev), 1.01 * std::max(fmax, fmaxprev) * 2 * (off - oprev))
            << off;
      eprev = r0.e;
      oprev = off;
      fmaxprev = fmax;
    }
  }
  std::printf("  near-joint contacts: max |F + dE/dx| = %.3g\n", worst);
}

// Two bent fibers whose joints face each other, the arms of each bending
// towards the other fiber (A: apex up at the origin, arms down to
// (+-1, 0, -0.3); B: bottom at height -0.35, arms up to (+-0.2, +-1, -0.05),
// D = 0.5): up to four contacts, saddles on both fibers' joints and a
// maximum of the distance where the joints face. B is moved rigidly across A
// along four directions in the xy plane, steps of h = 1e-3: the energy is
// continuous, |dE| <= 1.05 h max |F_B| (1.05: the force's change over a
// step). Counting a saddle twice, or dropping the maximum, changes the
// energy by 2/5 k_n delta^2.5 at the transition (delta ~ 0.15: about 0.35;
// measured without the maximum: 0.27, 27 times the bound).
TEST(PairFiberHertz, FacingJointsContinuous)
{
  const double D = 0.5, kn = 100.0, h = 1e-3;
  Lammps L(MPI_COMM_SELF);
  hertz_setup(L, {-5, -5, -5}, {5, 5, 5}, "f f f", D, kn, 1.5);
  add_fiber(L, {{-1, 0, -0.3}, {0, 0, 0}, {1, 0, -0.3}}, 1);
  const int b = add_fiber(L, {{-0.2, -1, -0.05}, {0, 0, -0.35}, {0.2, 1, -0.05}}, 2);
  const std::vector<double> x0 = L.gather3("x");
  double worst = 0.0;
  int maxcontacts = 0;
  for (double ang : {0.0, 0.5, 1.0, 2.0}) {
    const double ux = std::cos(ang), uy = std::sin(ang);
    double eprev = 0.0, fprev = 0.0;
    for (int k = 0; k <= 500; k++) {
      const double t = -0.25 + k * h;
      std::vector<double> x = x0;
      for (int n = b - 1; n < b + 2; n++) {
        x[3 * n] += t * ux;
        x[3 * n + 1] += t * uy;
      }
      L.scatter_x(x);
      const Eval r = evaluate(L);
      const Vec3 fb = sum_force(r.f, b, 3);
      const double fnorm = std::sqrt(fb[0] * fb[0] + fb[1] * fb[1] + fb[2] * fb[2]);
      maxcontacts = std::max(maxcontacts, (int) r.ncontact);
      if (k > 0) {
        const double bound = 1.05 * h * std::max({fnorm, fprev, 1e-12});
        worst = std::max(worst, std::fabs(r.e - eprev) / bound);
        EXPECT_LE(std::fabs(r.e - eprev), bound) << "direction " << ang << " step " << k;
      }
      eprev = r.e;
      fprev = fnorm;
    }
  }
  EXPECT_GE(maxcontacts, 2);
  std::printf("  facing joints: max |dE| / bound = %.3g, up to %d contacts\n", worst, maxcontacts);
}

/* Two fibers of a relaxed packing (paper_reduced: D = 1, k_n = 50.13,
   segments of 4.75) lying side by side, nearly parallel (their segments
   within 5e-7 to 8e-4 rad of each other), axes 0.9996 apart, shifted by
   0.446 along them. The minimizer had stopped where the two ends of the
   overlap of segments (2-3, 7-8) were equally near (to 2e-14): the contact
   jumped between them, 4.3 apart, and the energy had a kink there (one-sided
   derivatives 2.9e-5 and 3.1e-4 on atom 2), so no force could be its
   gradient. Checked here, and with fiber B turned by +-1e-7, 1e-5, 1e-3 rad
   in the plane of the axes and out of it, shifted along A by 0.2 or by
   -0.446 (nodes abreast) and replaced by a copy of A moved 0.9993 across
   (exactly parallel segments): a contact, and forces equal to central
   differences of the energy with h = 1e-8 on every coordinate to 1e-5 of
   the largest force. The blend (FiberContact::parallel_blend) varies over
   1/10 of the overlap, 4e-5 here, so the truncation error h^2 |E'''| / 6 is
   ~1e-10 of the force; rounding, 1e-16 |x| F / h, ~1e-7 of it. */
TEST(PairFiberHertz, NearlyParallelForcesAreMinusEnergyGradient)
{
  const std::vector<Vec3> a = {{1.6969623519838954, 2.3703964068853036, 3.0245868770310196},
                               {-1.609664287497635, 2.0998383680848551, 6.4239277837938591},
                               {-4.9162231221267394, 1.8292577860328088, 9.8233328483819076},
                               {-8.2238173579218525, 1.5564100948185207, 13.221549218483013},
                               {-11.532433919409893, 1.2815013058390452, 16.618604063659831}};
  const std::vector<Vec3> b = {{1.2999804365247325, 2.6155822500769226, 2.0343076742609796},
                               {-2.0066433064480993, 2.3450418931591344, 5.4336528100272776},
                               {-5.3132024212888105, 2.0744590540028796, 8.833057430760709},
                               {-8.6205443713537964, 1.8036560976256464, 12.231682883103998},
                               {-11.928688933252275, 1.5325170640521506, 15.629500295526464}};
  // A's axis u, the direction across to B in the plane of the axes v, w = u x v
  Vec3 u, v, mid = {0, 0, 0};
  for (int d = 0; d < 3; d++) {
    u[d] = a[4][d] - a[0][d];
    v[d] = b[2][d] - a[2][d];
    for (int k = 0; k < 5; k++) mid[d] += 0.2 * b[k][d];
  }
  const double lu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (int d = 0; d < 3; d++) u[d] /= lu;
  const double vu = v[0] * u[0] + v[1] * u[1] + v[2] * u[2];
  for (int d = 0; d < 3; d++) v[d] -= vu * u[d];
  const double lv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int d = 0; d < 3; d++) v[d] /= lv;
  const Vec3 w = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};

  std::vector<std::pair<std::string, std::vector<Vec3>>> variants = {{"relaxed state", b}};
  // B turned by theta about its middle, about w (in the plane of the axes) or v (out of it)
  for (int axis = 0; axis < 2; axis++)
    for (double th : {1e-7, -1e-7, 1e-5, -1e-5, 1e-3, -1e-3}) {
      const Vec3 &e = axis ? v : w;
      std::vector<Vec3> bt;
      for (const Vec3 &p : b) {
        const Vec3 r = {p[0] - mid[0], p[1] - mid[1], p[2] - mid[2]};
        const double er = e[0] * r[0] + e[1] * r[1] + e[2] * r[2];
        const Vec3 exr = {e[1] * r[2] - e[2] * r[1], e[2] * r[0] - e[0] * r[2],
                          e[0] * r[1] - e[1] * r[0]};
        Vec3 q;
        for (int d = 0; d < 3; d++)
          q[d] = mid[d] + r[d] * std::cos(th) + exr[d] * std::sin(th) +
              e[d] * er * (1.0 - std::cos(th));
        bt.push_back(q);
      }
      variants.push_back(
          {fmt::format("turned {:g} {}", th, axis ? "out of plane" : "in plane"), bt});
    }
  for (double shift : {0.2, -0.446}) {
    std::vector<Vec3> bs = b;
    for (Vec3 &p : bs)
      for (int d = 0; d < 3; d++) p[d] += shift * u[d];
    variants.push_back({fmt::format("shifted {:g}", shift), bs});
  }
  for (double shift : {0.0, 0.446}) {
    std::vector<Vec3> bp;
    for (const Vec3 &p : a)
      bp.push_back({p[0] + 0.9993 * v[0] - shift * u[0], p[1] + 0.9993 * v[1] - shift * u[1],
                    p[2] + 0.9993 * v[2] - shift * u[2]});
    variants.push_back({fmt::format("parallel copy of A, shifted {:g}", shift), bp});
  }

  double worst = 0.0;
  for (const auto &var : variants) {
    Lammps L(MPI_COMM_SELF);
    hertz_setup(L, {-15, -5, -5}, {5, 10, 20}, "f f f", 1.0, 50.13, 5.5);
    add_fiber(L, a, 1);
    add_fiber(L, var.second, 2);
    const Eval r0 = evaluate(L);
    EXPECT_GE(r0.ncontact, 1.0) << var.first;
    double fmax = 0.0;
    for (double f : r0.f) fmax = std::max(fmax, std::fabs(f));
    ASSERT_GT(fmax, 0.0) << var.first;
    const double dev = force_error(L, r0, 1e-8) / fmax;
    EXPECT_LT(dev, 1e-5) << var.first;
    std::printf("  %-36s %g contacts, max |F + dE/dx| / max |F| = %.3g\n", var.first.c_str(),
                r0.ncontact, dev);
    worst = std::max(worst, dev);
  }
  std::printf("  nearly parallel fibers: worst %.3g over %d variants\n", worst,
              (int) variants.size());
}

// Newton's third law on the dense periodic assembly: total force zero to
// 1e-12 of the sum of |F| (rounding of hundreds of contributions).
TEST(PairFiberHertz, TotalForceZero)
{
  Lammps L(MPI_COMM_SELF);
  dense_assembly(L, 12);
  const Eval r = evaluate(L);
  ASSERT_GE(r.ncontact, 200.0);
  const Vec3 s = sum_force(r.f, 1, L.natoms());
  double fabs_sum = 0.0;
  for (double v : r.f) fabs_sum += std::fabs(v);
  for (int d = 0; d < 3; d++) EXPECT_LT(std::fabs(s[d]), 1e-12 * fabs_sum) << d;
  std::printf("  total force (%.3g, %.3g, %.3g), sum |f| = %.3g\n", s[0], s[1], s[2], fabs_sum);
}

// Total torque zero about the origin in a non-periodic box, for a pair of
// touching bent fibers under 20 random rigid rotations (about the box
// centre), and forces rotate with the configuration; plus the whole dense
// assembly in a non-periodic box. Tolerance 1e-12 of sum |x||f|.
TEST(PairFiberHertz, TotalTorqueZeroRotatedPair)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::vector<Vec3> a = {{-1.2, 0.1, 0.0}, {-0.2, 0.0, 0.1}, {0.7, 0.3, 0.0}};
  const std::vector<Vec3> b = {{0.1, -1.0, 0.35}, {-0.1, 0.0, 0.3}, {0.2, 0.9, 0.4}};
  auto torque_check = [](Lammps &L, const Eval &r) {
    const std::vector<double> x = L.gather3("x");
    Vec3 t = {0, 0, 0};
    double scale = 0.0;
    for (int i = 0; i < L.natoms(); i++) {
      const double *xi = &x[3 * i], *fi = &r.f[3 * i];
      t[0] += xi[1] * fi[2] - xi[2] * fi[1];
      t[1] += xi[2] * fi[0] - xi[0] * fi[2];
      t[2] += xi[0] * fi[1] - xi[1] * fi[0];
      scale += std::sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]) *
          std::sqrt(fi[0] * fi[0] + fi[1] * fi[1] + fi[2] * fi[2]);
    }
    for (int d = 0; d < 3; d++) EXPECT_LT(std::fabs(t[d]), 1e-12 * scale) << d;
    const Vec3 s = sum_force(r.f, 1, L.natoms());
    for (int d = 0; d < 3; d++) EXPECT_LT(std::fabs(s[d]), 1e-12 * scale) << d;
  };
  Eval ref;
  for (int trial = 0; trial < 20; trial++) {
    // random rotation matrix from a random unit quaternion
    double q[4], qn = 0;
    for (auto &c : q) c = u(rng), qn += c * c;
    for (auto &c : q) c /= std::sqrt(qn);
    if (trial == 0) q[0] = 1, q[1] = q[2] = q[3] = 0;
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    const double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                            {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                            {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
    auto rot = [&](const std::vector<Vec3> &v) {
      std::vector<Vec3> o;
      for (const auto &p : v)
        o.push_back({R[0][0] * p[0] + R[0][1] * p[1] + R[0][2] * p[2],
                     R[1][0] * p[0] + R[1][1] * p[1] + R[1][2] * p[2],
                     R[2][0] * p[0] + R[2][1] * p[1] + R[2][2] * p[2]});
      return o;
    };
    Lammps L(MPI_COMM_SELF);
    hertz_setup(L, {-5, -5, -5}, {5, 5, 5}, "f f f", 0.5, 100.0, 1.5);
    add_fiber(L, rot(a), 1);
    add_fiber(L, rot(b), 2);
    const Eval r = evaluate(L);
    ASSERT_GE(r.ncontact, 1.0);
    torque_check(L, r);
    if (trial == 0) ref = r;
    EXPECT_NEAR(r.e, ref.e, 1e-12 * ref.e);
    EXPECT_EQ(r.ncontact, ref.ncontact);
    for (int i = 0; i < 6; i++) {
      const double *f0 = &ref.f[3 * i];
      for (int d = 0; d < 3; d++) {
        const double fr = R[d][0] * f0[0] + R[d][1] * f0[1] + R[d][2] * f0[2];
        EXPECT_NEAR(r.f[3 * i + d], fr, 1e-11 * 100.0) << "trial " << trial;
      }
    }
  }
  Lammps L(MPI_COMM_SELF);
  dense_assembly(L, 13, false);
  const Eval r = evaluate(L);
  ASSERT_GE(r.ncontact, 100.0);
  torque_check(L, r);
}

/* ---------------------------------------------------------------------- */
// Virial: W_ab = -dE/d(eps_ab) under the affine strain x_a -> (1 + eps) x_a
// (change_box ... scale ... remap), by central differences with eps = 1e-7,
// for the three diagonal components (W = p_aa V with zero velocities). The
// tolerance 1e-6 |W| covers the O(eps^2) truncation and 1e-16 E / eps
// rounding. The pressure is thermo press = trace/3.
TEST(PairFiberHertz, VirialMatchesStrainDerivative)
{
  Lammps L(MPI_COMM_SELF);
  dense_assembly(L, 14);
  const Eval r = evaluate(L);
  ASSERT_GE(r.ncontact, 200.0);
  const double V = L.thermo("vol");
  const double W[3] = {L.thermo("pxx") * V, L.thermo("pyy") * V, L.thermo("pzz") * V};
  EXPECT_NEAR(L.thermo("press") * V, (W[0] + W[1] + W[2]) / 3, 1e-12 * std::fabs(W[0]));
  const double eps = 1e-7;
  const char *dim[3] = {"x", "y", "z"};
  double worst = 0.0;
  for (int d = 0; d < 3; d++) {
    L.cmd(fmt::format("change_box all {} scale {:.17g} remap units box", dim[d], 1 + eps));
    const double ep = evaluate(L).e;
    L.cmd(fmt::format("change_box all {} scale {:.17g} remap units box", dim[d],
                      (1 - eps) / (1 + eps)));
    const double em = evaluate(L).e;
    L.cmd(fmt::format("change_box all {} scale {:.17g} remap units box", dim[d], 1 / (1 - eps)));
    const double dEde = (ep - em) / (2 * eps);
    const double err = std::fabs(W[d] + dEde) / std::fabs(W[d]);
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-6) << dim[d] << ": W = " << W[d] << " -dE/deps = " << -dEde;
  }
  std::printf("  virial vs strain derivative: max relative error %.3g (W = %.6g %.6g %.6g)\n",
              worst, W[0], W[1], W[2]);
}

/* ---------------------------------------------------------------------- */
// Bad input: LAMMPS errors naming the problem.
class PairFiberHertzErrors : public ::testing::Test {
 protected:
  std::unique_ptr<Lammps> L;
  void SetUp() override
  {
    L = std::make_unique<Lammps>(MPI_COMM_SELF);
    fiber_box(*L, {0, 0, 0}, {10, 10, 10}, "p p p");
    L->cmds({"bond_style fiber/stretch", "bond_coeff 1 100 1.0", "angle_style fiber/bend",
             "angle_coeff 1 1.0", "special_bonds lj 1 1 1"});
  }
  void TearDown() override { L.reset(); }
};

TEST_F(PairFiberHertzErrors, Coefficients)
{
  L->cmd("pair_style fiber/hertz");
  EXPECT_THAT(L->error_of("pair_coeff 1 1 0.5"),
              HasSubstr("fiber/hertz coefficients need 4 arguments (I J D k_n), got 3"));
  EXPECT_THAT(L->error_of("pair_coeff 1 1 0.5 10 3"), HasSubstr("need 4 arguments"));
  EXPECT_THAT(L->error_of("pair_coeff 1 1 0 10"), HasSubstr("diameter D = 0 must be > 0"));
  EXPECT_THAT(L->error_of("pair_coeff 1 1 -0.5 10"), HasSubstr("diameter D = -0.5 must be > 0"));
  EXPECT_THAT(L->error_of("pair_coeff 1 1 0.5 0"), HasSubstr("k_n = 0 must be > 0"));
  EXPECT_THAT(L->error_of("pair_coeff 1 1 0.5 -2"), HasSubstr("k_n = -2 must be > 0"));
  EXPECT_THAT(L->error_of("pair_coeff 1 1 0.5 x"), HasSubstr("Expected floating point"));
  EXPECT_THAT(L->error_of("pair_coeff 1 1 0.5 10"), HasSubstr("no error"));
}

TEST_F(PairFiberHertzErrors, Settings)
{
  EXPECT_THAT(L->error_of("pair_style fiber/hertz cutoff 3"),
              HasSubstr("unknown keyword cutoff (allowed: law, segmax)"));
  EXPECT_THAT(L->error_of("pair_style fiber/hertz law foo"),
              HasSubstr("law foo unknown (allowed: hertz, linear)"));
  EXPECT_THAT(L->error_of("pair_style fiber/hertz law"), HasSubstr("law needs a value"));
  EXPECT_THAT(L->error_of("pair_style fiber/hertz law linear segmax 1.5"), HasSubstr("no error"));
  EXPECT_THAT(L->error_of("pair_style fiber/hertz segmax"), HasSubstr("segmax needs a value"));
  EXPECT_THAT(L->error_of("pair_style fiber/hertz segmax 0"), HasSubstr("segmax = 0 must be > 0"));
  EXPECT_THAT(L->error_of("pair_style fiber/hertz segmax 1.5"), HasSubstr("no error"));
}

TEST_F(PairFiberHertzErrors, SpecialBonds)
{
  add_fiber(*L, {{1, 1, 1}, {2, 1, 1}, {3, 1, 1}}, 1);
  L->cmds({"pair_style fiber/hertz", "pair_coeff 1 1 0.5 10"});
  L->cmd("special_bonds lj 0 1 1");
  EXPECT_THAT(L->error_of("run 0 post no"), HasSubstr("needs special_bonds lj 1 1 1"));
  L->cmd("special_bonds lj 1 1 0.5");
  EXPECT_THAT(L->error_of("run 0 post no"), HasSubstr("needs special_bonds lj 1 1 1"));
  L->cmd("special_bonds lj 1 1 1");
  EXPECT_THAT(L->error_of("run 0 post no"), HasSubstr("no error"));
}

TEST_F(PairFiberHertzErrors, BranchedTopology)
{
  // atom 2 bonded to 1, 3 and 4: not a linear chain
  add_fiber(*L, {{1, 1, 1}, {2, 1, 1}, {3, 1, 1}}, 1);
  L->cmd("create_atoms 1 single 2 2 1 units box");
  L->cmd("create_bonds single/bond 1 2 4");
  L->cmds({"pair_style fiber/hertz", "pair_coeff 1 1 0.5 10"});
  EXPECT_THAT(L->error_of("run 0 post no"), HasSubstr("more than 2 bond partners"));
}

TEST_F(PairFiberHertzErrors, BoxTooSmall)
{
  // default segmax = 1.2 l0 = 1.2; box 10 is fine, 2 x segmax 6 > 10 is not
  add_fiber(*L, {{1, 1, 1}, {2, 1, 1}}, 1);
  L->cmds({"pair_style fiber/hertz segmax 6", "pair_coeff 1 1 0.5 10"});
  EXPECT_THAT(L->error_of("run 0 post no"), HasSubstr("must exceed twice segmax 6"));
  L->cmd("pair_style fiber/hertz segmax 4");
  L->cmd("pair_coeff 1 1 0.5 10");
  EXPECT_THAT(L->error_of("run 0 post no"), HasSubstr("no error"));
}

TEST_F(PairFiberHertzErrors, SegmentLongerThanSegmax)
{
  add_fiber(*L, {{1, 1, 1}, {2.5, 1, 1}}, 1);    // 1.5 > default segmax 1.2
  L->cmds({"pair_style fiber/hertz", "pair_coeff 1 1 0.5 10"});
  EXPECT_THAT(L->error_of("run 0 post no"), HasSubstr("longer than segmax 1.2"));
}

// Two consecutive nodes at one place: the segment between them has no
// direction, which the joint rule needs; refused at setup and at every
// neighbor list build (with angle_style zero, so that fiber/bend does not
// refuse it first), and so is a segment shorter than 1e-9 segmax
TEST_F(PairFiberHertzErrors, ZeroLengthSegment)
{
  L->cmds({"angle_style zero", "angle_coeff 1"});
  add_fiber(*L, {{1, 1, 1}, {2, 1, 1}, {2, 1, 1}, {3, 1, 1}}, 1);
  add_fiber(*L, {{2, 0.5, 1.3}, {2, 1.5, 1.3}}, 2);
  L->cmds({"pair_style fiber/hertz", "pair_coeff 1 1 0.5 10"});
  EXPECT_THAT(L->error_of("run 0 post no"), HasSubstr("zero-length segments are not supported"));
  L->cmd("group two id 3");
  L->cmd("displace_atoms two move 1.0e-12 0 0 units box");
  EXPECT_THAT(L->error_of("run 0 post no"), HasSubstr("is shorter than 1e-09 segmax"));
  L->cmd("displace_atoms two move 0.3 0 0 units box");
  EXPECT_THAT(L->error_of("run 0 post no"), HasSubstr("no error"));
}

TEST(PairFiberHertzErrorsStyle, AtomStyleAtomicAndNoBondStyle)
{
  {
    Lammps L(MPI_COMM_SELF);
    fiber_box(L, {0, 0, 0}, {10, 10, 10}, "p p p", "atomic");
    L.cmd("create_atoms 1 single 1 1 1 units box");
    L.cmds({"pair_style fiber/hertz segmax 1.5", "pair_coeff 1 1 0.5 10"});
    EXPECT_THAT(L.error_of("run 0 post no"), HasSubstr("needs an atom style with bonds"));
  }
  {
    Lammps L(MPI_COMM_SELF);
    fiber_box(L, {0, 0, 0}, {10, 10, 10}, "p p p");
    L.cmds(
        {"special_bonds lj 1 1 1", "pair_style fiber/hertz segmax 1.5", "pair_coeff 1 1 0.5 10"});
    L.cmd("create_atoms 1 single 1 1 1 units box");
    EXPECT_THAT(L.error_of("run 0 post no"), HasSubstr("needs a bond style"));
  }
}

/* ---------------------------------------------------------------------- */
// Mixing: types 1 (D = 0.4, k_n = 100) and 2 (D = 0.8, k_n = 400) with only
// the II coefficients given. D_12 follows pair_modify mix (arithmetic 0.6,
// geometric sqrt(0.32)), k_12 = sqrt(100 * 400) = 200 always. Crossed
// single-segment fibers of type 1 and 2 at distance 0.5; 1e-12 relative.
TEST(PairFiberHertz, MixingRules)
{
  for (const char *rule : {"arithmetic", "geometric"}) {
    Lammps L(MPI_COMM_SELF);
    L.cmds({"units lj", "atom_style angle", "atom_modify map array", "boundary f f f",
            "region box block -5 5 -5 5 -5 5",
            "create_box 2 box bond/types 1 angle/types 1 extra/bond/per/atom 2 "
            "extra/angle/per/atom 3 extra/special/per/atom 6",
            "mass * 1.0", "bond_style zero", "bond_coeff 1 1.0", "angle_style zero",
            "angle_coeff 1", "special_bonds lj 1 1 1", "pair_style fiber/hertz segmax 2.5",
            std::string("pair_modify mix ") + rule, "pair_coeff 1 1 0.4 100",
            "pair_coeff 2 2 0.8 400", "compute p all pair fiber/hertz",
            "thermo_style custom step pe evdwl c_p[1]", "thermo_modify norm no"});
    add_fiber(L, {{-1, 0, 0}, {1, 0, 0}}, 1);
    add_fiber(L, {{0, -1, 0.5}, {0, 1, 0.5}}, 2);
    L.cmd("set atom 3*4 type 2");
    const Eval r = evaluate(L);
    const double D = std::string(rule) == "arithmetic" ? 0.6 : std::sqrt(0.32);
    const double delta = D - 0.5, F = 200.0 * std::pow(delta, 1.5);
    EXPECT_EQ(r.ncontact, 1.0) << rule;
    EXPECT_NEAR(r.e, 0.4 * F * delta, 1e-12 * F * delta) << rule;
    EXPECT_NEAR(r.f[3 * 2 + 2], 0.5 * F, 1e-12 * F) << rule;
    EXPECT_NEAR(r.f[3 * 0 + 2], -0.5 * F, 1e-12 * F) << rule;
  }
}
