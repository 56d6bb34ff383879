/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   fix fiber/affine: rigid affine moves of whole fibers under isotropic
   compression, simple shear (also with a tilt flip of fix deform), mode
   fixed, change_box between minimizations versus fix deform during a run;
   bad input. Its cell algebra (fiber_cell.h) is tested in test_fiber_cell.cpp.

   Tolerances: positions are O(10) (box 8 x 7 x 6), so roundoff of one move
   is ~1e-15 * 10; 1e-12 leaves a factor ~100 for the sums over a fiber's
   nodes and the unwrapping. Runs with fix deform move the fibers every
   step (40-100 moves), hence 1e-10 there.
------------------------------------------------------------------------- */

#include "test_fix_fiber_affine_common.h"

using namespace FiberTest;
using namespace AffineTest;
using ::testing::HasSubstr;

/* ---------------------------------------------------------------------- */
// 2. isotropic compression by 3% in volume

TEST(FiberAffine, IsotropicCompression)
{
  Lammps L(MPI_COMM_SELF);
  make_box(L, {8, 7, 6}, {0, 0, 0});
  std::vector<double> intended;
  const auto fibers = add_fibers(L, 30, 11, &intended);
  const auto u0 = unwrapped(L);
  ASSERT_LT(max_abs_diff(u0, intended), 1e-12);    // image flags set right
  // fibers crossing the boundary: their nodes do not all have image 0
  const auto x = L.gather3("x");
  int straddle = 0;
  for (const auto &f : fibers) {
    double m = 0.0;
    for (int k = 0; k < f.n; k++)
      m = std::max(m, norm(sub(node(u0, f.first + k), node(x, f.first + k))));
    if (m > 1.0) straddle++;
  }
  EXPECT_GE(straddle, 5);

  L.cmd("fix aff all fiber/affine");
  L.run0();
  EXPECT_EQ(fix_scalar(L, "aff"), 0.0);    // first setup only records the cell
  ASSERT_LT(max_abs_diff(unwrapped(L), u0), 1e-14);

  const Box b0 = box_of(L);
  const double s = std::cbrt(0.97);
  L.cmd(fmt::format("change_box all x scale {0:.17g} y scale {0:.17g} z scale {0:.17g} remap", s));
  L.run0();
  EXPECT_EQ(fix_scalar(L, "aff"), 1.0);
  const Box b1 = box_of(L);
  EXPECT_NEAR(b1.h[0] * b1.h[1] * b1.h[2], 0.97 * 8 * 7 * 6, 1e-12);
  const Mat3 A{{{s, 0, 0}, {0, s, 0}, {0, 0, s}}};
  const auto u1 = unwrapped(L);
  const AffineErrors e = affine_errors(fibers, u0, u1, A, b0.lo, b1.lo);
  report("compression 3%", e);
  expect_affine(e, 1e-12, "compression 3%");    // pure dilation: a translation only

  // another run 0 without a box change moves nothing
  L.run0();
  EXPECT_EQ(fix_scalar(L, "aff"), 1.0);
  EXPECT_EQ(max_abs_diff(unwrapped(L), u1), 0.0);
}

// control: without the fix, change_box ... remap strains the fibers, so the
// shape checks above can fail
TEST(FiberAffine, WithoutFixFibersAreStrained)
{
  Lammps L(MPI_COMM_SELF);
  make_box(L, {8, 7, 6}, {0, 0, 0});
  const auto fibers = add_fibers(L, 30, 11);
  const auto u0 = unwrapped(L);
  const Box b0 = box_of(L);
  const double s = std::cbrt(0.97);
  L.cmd(fmt::format("change_box all x scale {0:.17g} y scale {0:.17g} z scale {0:.17g} remap", s));
  L.run0();
  const Mat3 A{{{s, 0, 0}, {0, s, 0}, {0, 0, s}}};
  const AffineErrors e = affine_errors(fibers, u0, unwrapped(L), A, b0.lo, box_of(L).lo);
  EXPECT_LT(e.centre, 1e-12);    // centres are affine anyway
  EXPECT_GT(e.shape, 1e-2);      // but the fibers shrank by 1%
}

/* ---------------------------------------------------------------------- */
// 3. simple shear by 1% tilt on a triclinic cell, with change_box

TEST(FiberAffine, SimpleShearChangeBox)
{
  Lammps L(MPI_COMM_SELF);
  make_box(L, {8, 7, 6}, {0.6, -0.5, 0.8});
  std::vector<double> intended;
  const auto fibers = add_fibers(L, 30, 12, &intended);
  const auto u0 = unwrapped(L);
  ASSERT_LT(max_abs_diff(u0, intended), 1e-12);
  L.cmd("fix aff all fiber/affine");
  L.run0();
  const Box b0 = box_of(L);
  L.cmd(fmt::format("change_box all xy delta {:.17g} remap", 0.01 * b0.h[1]));
  L.run0();
  const Box b1 = box_of(L);
  const Mat3 A = strain(b0, b1);
  EXPECT_NEAR(A[0][1], 0.01, 1e-15);    // A = I + 0.01 e_x e_y^T
  const AffineErrors e = affine_errors(fibers, u0, unwrapped(L), A, b0.lo, b1.lo);
  report("shear 1% (change_box)", e);
  expect_affine(e, 1e-12, "shear 1% (change_box)");
  // the test sees a rotation: directions did change by O(1e-3)
  double turned = 0.0;
  for (const auto &f : fibers) {
    const Vec3 a = endvec(u0, f), b = endvec(unwrapped(L), f);
    turned = std::max(turned,
                      norm({a[0] / norm(a) - b[0] / norm(b), a[1] / norm(a) - b[1] / norm(b),
                            a[2] / norm(a) - b[2] / norm(b)}));
  }
  EXPECT_GT(turned, 1e-3);
}

// fix deform xy from 0.45 to 0.55 xprd with flip yes: the tilt flips to
// about -0.45 xprd mid-run; the physical strain is still xy + 0.1 xprd
TEST(FiberAffine, SimpleShearFixDeformWithFlip)
{
  Lammps L(MPI_COMM_SELF);
  make_box(L, {8, 7, 6}, {0.0, 0.0, 0.45 * 8});
  const auto fibers = add_fibers(L, 30, 13);
  const auto u0 = unwrapped(L);
  L.cmds({"fix aff all fiber/affine", "fix nve all nve", "velocity all set 0 0 0"});
  L.run0();
  const Box b0 = box_of(L);
  L.cmds({fmt::format("fix def all deform 1 xy final {:.17g} remap x flip yes", 0.55 * 8),
          "run 100 post no", "unfix def", "run 0 post no"});
  Box b1 = box_of(L);
  EXPECT_LT(b1.h[5], 0.0) << "the tilt did not flip";
  EXPECT_NEAR(b1.h[5], 0.55 * 8 - 8, 1e-12);
  EXPECT_GE(fix_scalar(L, "aff"), 100.0);
  Box phys = b1;
  phys.h[5] += phys.h[0];    // undo the flip: same lattice, physical tilt
  const Mat3 A = strain(b0, phys);
  EXPECT_NEAR(A[0][1], 0.1 * 8 / 7, 1e-14);
  const AffineErrors e = affine_errors(fibers, u0, unwrapped(L), A, b0.lo, b1.lo);
  report("shear with flip (fix deform, 100 steps)", e);
  expect_affine(e, 1e-10, "shear with flip");
}

/* ---------------------------------------------------------------------- */
// 4. mode fixed: the fibers stay exactly where they were; fix_modify switches

TEST(FiberAffine, ModeFixedAndFixModify)
{
  Lammps L(MPI_COMM_SELF);
  make_box(L, {8, 7, 6}, {0.6, -0.5, 0.8});
  const auto fibers = add_fibers(L, 30, 14);
  const auto u0 = unwrapped(L);
  L.cmd("fix aff all fiber/affine mode fixed");
  L.run0();
  L.cmd("change_box all x scale 1.03 y scale 1.03 z scale 1.03 remap");
  L.run0();
  EXPECT_EQ(fix_scalar(L, "aff"), 1.0);
  const auto u1 = unwrapped(L);
  const double d1 = max_abs_diff(u1, u0);
  // and with a tilt change too
  L.cmd("change_box all xy delta 0.3 yz delta -0.2 remap");
  L.cmd("minimize 0 0 0 0");
  const auto u2 = unwrapped(L);
  const double d2 = max_abs_diff(u2, u0);
  if (me() == 0) std::printf("  mode fixed: max |u - u0| = %.3g (scale), %.3g (tilt)\n", d1, d2);
  EXPECT_LT(d1, 1e-12);
  EXPECT_LT(d2, 1e-12);

  // back to affine: the next change moves the centres again
  L.cmd("fix_modify aff mode affine");
  const Box b0 = box_of(L);
  L.cmd("change_box all x scale 0.98 remap");
  L.run0();
  const Box b1 = box_of(L);
  const AffineErrors e = affine_errors(fibers, u2, unwrapped(L), strain(b0, b1), b0.lo, b1.lo);
  EXPECT_LT(e.centre, 1e-12);
  EXPECT_LT(e.rotation, 1e-12);
  EXPECT_GT(max_abs_diff(unwrapped(L), u2), 1e-3);
  EXPECT_EQ(fix_scalar(L, "aff"), 3.0);
}

/* ---------------------------------------------------------------------- */
// 6. change_box in steps between run 0 / minimize 0 versus fix deform during
// a run, same total strain (compression + shear, linear in time: both paths
// go along the same straight line of cells, so the rotations agree)

namespace {

struct Final {
  std::vector<double> u;
  Box box;
};

Final strain_path(bool deform)
{
  Lammps L(MPI_COMM_SELF);
  make_box(L, {8, 7, 6}, {0.6, -0.5, 0.8});
  add_fibers(L, 30, 15);
  L.cmds(
      {"fix aff all fiber/affine", "fix nve all nve", "velocity all set 0 0 0", "min_style fire"});
  L.run0();
  // final cell: x 8 -> 7.8, y 7 -> 7.1, z 6 -> 5.9 (about the centre),
  // xy 0.8 -> 0.87, yz 0.6 -> 0.55
  const double lx = 7.8, ly = 7.1, lz = 5.9, xy = 0.87, yz = 0.55;
  auto range = [](double l, double l0) {
    return fmt::format("{:.17g} {:.17g}", 0.5 * (l0 - l), 0.5 * (l0 + l));
  };
  if (deform) {
    L.cmds({fmt::format("fix def all deform 1 x final {} y final {} z final {} xy final {:.17g} "
                        "yz final {:.17g} remap x",
                        range(lx, 8), range(ly, 7), range(lz, 6), xy, yz),
            "run 40 post no", "unfix def", "run 0 post no"});
  } else {
    const int nstep = 5;
    for (int k = 1; k <= nstep; k++) {
      const double t = (double) k / nstep;
      L.cmd(fmt::format("change_box all x final {} y final {} z final {} xy final {:.17g} "
                        "yz final {:.17g} remap",
                        range(8 + t * (lx - 8), 8), range(7 + t * (ly - 7), 7),
                        range(6 + t * (lz - 6), 6), 0.8 + t * (xy - 0.8), 0.6 + t * (yz - 0.6)));
      L.cmd(k % 2 ? "run 0 post no" : "minimize 0 0 0 0");
    }
  }
  return {unwrapped(L), box_of(L)};
}

}    // namespace

TEST(FiberAffine, ChangeBoxStepsSameAsFixDeform)
{
  const Final a = strain_path(false), b = strain_path(true);
  for (int k = 0; k < 6; k++) EXPECT_NEAR(a.box.h[k], b.box.h[k], 1e-12);
  const double d = max_abs_diff(a.u, b.u);
  if (me() == 0)
    std::printf("  change_box (5 steps) vs fix deform (40 steps): max |du| = %.3g\n", d);
  EXPECT_LT(d, 1e-10);
}

/* ---------------------------------------------------------------------- */
// 8. bad input

TEST(FiberAffineErrors, BadInput)
{
  {
    Lammps L(MPI_COMM_SELF);
    fiber_box(L, {0, 0, 0}, {5, 5, 5}, "p p p", "atomic");
    EXPECT_THAT(L.error_of("fix aff all fiber/affine"), HasSubstr("molecule IDs"));
  }
  Lammps L(MPI_COMM_SELF);
  make_box(L, {8, 7, 6}, {0, 0, 0});
  add_fibers(L, 3, 16);    // fiber 1: atoms 1-4
  EXPECT_THAT(L.error_of("fix aff all fiber/affine bogus 1"), HasSubstr("unknown keyword bogus"));
  EXPECT_THAT(L.error_of("fix aff all fiber/affine mode sideways"),
              HasSubstr("mode sideways is not affine or fixed"));
  EXPECT_THAT(L.error_of("fix aff all fiber/affine mode"), HasSubstr("mode needs a value"));
  L.cmd("fix aff all fiber/affine");
  EXPECT_THAT(L.error_of("fix_modify aff mode frozen"),
              HasSubstr("mode frozen is not affine or fixed"));
  L.cmd("unfix aff");
  // a group with only part of fiber 1
  L.cmd("group part id 1:3");
  L.cmd("fix aff part fiber/affine");
  EXPECT_THAT(L.error_of("run 0 post no"),
              HasSubstr("fiber (molecule) 1 is only partly in group part"));
  L.cmd("unfix aff");
  // an atom without a molecule ID in the group
  L.cmd("create_atoms 1 single 1.0 1.0 1.0 units box");
  L.cmd("fix aff all fiber/affine");
  EXPECT_THAT(L.error_of("run 0 post no"), HasSubstr("atoms without a molecule ID"));
}

/* ---------------------------------------------------------------------- */
// 3b. tilt flips of xy and of yz (which drags xz by xy), with fix deform
// defined before or after fix fiber/affine (the order in which the two
// fixes see the flip at pre_exchange)

TEST(FiberAffine, FlipsInAnyOrder)
{
  struct Case {
    int tilt;    // index into h: 3 = yz, 5 = xy
    bool deform_first;
  };
  for (const Case c : {Case{5, false}, Case{5, true}, Case{3, false}, Case{3, true}}) {
    Lammps L(MPI_COMM_SELF);
    const char *name = c.tilt == 5 ? "xy" : "yz";
    const double len = c.tilt == 5 ? 8.0 : 7.0;
    if (c.tilt == 5)
      make_box(L, {8, 7, 6}, {0.3, -0.5, 0.45 * len});
    else
      make_box(L, {8, 7, 6}, {0.45 * len, -0.5, 0.8});
    const auto fibers = add_fibers(L, 25, 17);
    const auto u0 = unwrapped(L);
    const std::string def =
        fmt::format("fix def all deform 1 {} delta {:.17g} remap x flip yes", name, 0.1 * len);
    if (c.deform_first) L.cmd(def);
    L.cmds({"fix aff all fiber/affine", "fix nve all nve", "velocity all set 0 0 0"});
    if (!c.deform_first) L.cmd(def);
    const Box b0 = box_of(L);
    L.cmds({"run 60 post no", "unfix def", "run 0 post no"});
    const Box b1 = box_of(L);
    Box phys = b0;
    phys.h[c.tilt] += 0.1 * len;
    EXPECT_GT(std::fabs(b1.h[c.tilt] - phys.h[c.tilt]), 0.5 * len)
        << name << ": the tilt did not flip";
    const AffineErrors e = affine_errors(fibers, u0, unwrapped(L), strain(b0, phys), b0.lo, b1.lo);
    const std::string what = fmt::format("{} flip, fix deform {} fiber/affine", name,
                                         c.deform_first ? "before" : "after");
    report(what.c_str(), e);
    expect_affine(e, 1e-10, what);
  }
}

// the fix takes its reference cell when it is defined, so a box change right
// after "fix ... fiber/affine" (the first step of a compression loop) is
// corrected at the next setup
TEST(FiberAffine, BoxChangeBeforeFirstRunIsCorrected)
{
  Lammps L(MPI_COMM_SELF);
  make_box(L, {8, 7, 6}, {0, 0, 0});
  const auto fibers = add_fibers(L, 10, 19);
  const auto u0 = unwrapped(L);
  L.cmd("fix aff all fiber/affine");
  const Box b0 = box_of(L);
  L.cmd("change_box all x scale 0.9 remap");
  L.cmd("minimize 0 0 0 0");
  const Box b1 = box_of(L);
  EXPECT_EQ(fix_scalar(L, "aff"), 1.0);
  const AffineErrors e = affine_errors(fibers, u0, unwrapped(L), strain(b0, b1), b0.lo, b1.lo);
  EXPECT_LT(e.shape, 1e-12);
  EXPECT_LT(e.rotation, 1e-12);
}

// after read_restart (the fix stores nothing): define the fix again, its
// first setup takes the restart's cell, and the next change is affine
TEST(FiberAffine, AfterReadRestart)
{
  const std::string dir = temp_dir(MPI_COMM_SELF);
  std::vector<Fiber> fibers;
  std::vector<double> u0;
  {
    Lammps L(MPI_COMM_SELF);
    make_box(L, {8, 7, 6}, {0.6, -0.5, 0.8});
    fibers = add_fibers(L, 20, 20);
    L.cmds({"fix aff all fiber/affine", "run 0 post no", "change_box all xy delta 0.1 remap",
            "run 0 post no", "write_restart " + dir + "/restart.aff"});
    u0 = unwrapped(L);
  }
  Lammps L(MPI_COMM_SELF);
  L.cmds({"read_restart " + dir + "/restart.aff", "fix aff all fiber/affine", "run 0 post no"});
  remove_dir(dir, MPI_COMM_SELF);
  EXPECT_EQ(fix_scalar(L, "aff"), 0.0);
  EXPECT_LT(max_abs_diff(unwrapped(L), u0), 1e-12);
  const Box b0 = box_of(L);
  L.cmds({"change_box all x scale 0.98 xy delta 0.05 remap", "run 0 post no"});
  const Box b1 = box_of(L);
  const AffineErrors e = affine_errors(fibers, u0, unwrapped(L), strain(b0, b1), b0.lo, b1.lo);
  report("after read_restart", e);
  EXPECT_LT(e.centre, 1e-12);
  EXPECT_LT(e.direction, 1e-12);
  EXPECT_LT(e.rotation, 1e-12);
}

/* ---------------------------------------------------------------------- */
// 9. the fix maps back what the box change mapped: a change without remap x
// (change_box without remap, or remapping another group; fix deform with
// remap none or v) would distort every fiber, so it is an error

namespace {

void remap_scene(Lammps &L, const Vec3 &tilt = {0, 0, 0})
{
  make_box(L, {8, 7, 6}, tilt);
  add_fibers(L, 10, 22);
  L.cmds(
      {"fix aff all fiber/affine", "fix nve all nve", "velocity all set 0 0 0", "run 0 post no"});
}

}    // namespace

TEST(FiberAffineErrors, BoxChangeWithoutRemap)
{
  for (const char *change : {"change_box all x scale 0.9 y scale 0.9 z scale 0.9",
                             "change_box all x scale 0.9 remap y scale 0.9"}) {
    Lammps L(MPI_COMM_SELF);
    remap_scene(L);
    L.cmd(change);
    EXPECT_THAT(L.error_of("run 0 post no"), HasSubstr("changed without remap")) << change;
    EXPECT_THAT(L.error_of("minimize 0 0 0 0"), HasSubstr("of group all")) << change;
  }
  {
    // triclinic: change_box wraps the atoms through fractional coordinates
    // even without remap, so their positions change by roundoff
    Lammps L(MPI_COMM_SELF);
    remap_scene(L, {0.6, -0.5, 0.8});
    L.cmd("change_box all xy delta 0.3");
    EXPECT_THAT(L.error_of("run 0 post no"), HasSubstr("changed without remap"));
  }
  {
    // a remap of only part of the group: the other fibers were not mapped
    Lammps L(MPI_COMM_SELF);
    remap_scene(L);
    L.cmds({"group some molecule 1:4", "change_box some x scale 0.9 remap"});
    EXPECT_THAT(L.error_of("run 0 post no"), HasSubstr("changed without remap"));
  }
  for (const char *remap : {"none", "v"}) {
    Lammps L(MPI_COMM_SELF);
    remap_scene(L);
    L.cmd(fmt::format("fix def all deform 1 x scale 0.9 remap {}", remap));
    EXPECT_THAT(L.error_of("run 10 post no"), HasSubstr("fix deform def must remap x"))
        << "remap " << remap;
  }
  {
    Lammps L(MPI_COMM_SELF);
    remap_scene(L);
    L.cmds({"group some molecule 1:4", "fix def some deform 1 x scale 0.9 remap x"});
    EXPECT_THAT(L.error_of("run 10 post no"),
                HasSubstr("fix deform def remaps group some, not all atoms of group all"));
  }
}

// no false alarm on the legitimate box changes: with remap (also of atoms
// that a remap leaves where they were), after runs with fix deform remap x or
// minimizations with fix box/relax, and a change without remap followed by a
// new definition of the fix (its reference is the cell it is defined in)
TEST(FiberAffine, RemappedBoxChangesAreAccepted)
{
  Lammps L(MPI_COMM_SELF);
  remap_scene(L, {0.6, -0.5, 0.8});
  // a fiber on the line y = ylo, z = zlo: the shear xy moves none of its atoms
  add_fiber(L, {{1.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, {3.0, 0.0, 0.0}}, 11);
  L.cmds({"unfix aff", "fix aff all fiber/affine", "run 0 post no"});
  EXPECT_EQ(L.error_of("change_box all xy delta 0.4 remap"), "no error");
  EXPECT_EQ(L.error_of("run 0 post no"), "no error");
  EXPECT_EQ(L.error_of("change_box all x scale 0.98 y scale 1.01 remap"), "no error");
  EXPECT_EQ(L.error_of("minimize 0 0 0 0"), "no error");
  L.cmds(
      {"fix def all deform 1 xy erate 0.01 y scale 0.99 remap x", "run 20 post no", "unfix def"});
  EXPECT_EQ(L.error_of("change_box all z scale 0.97 remap"), "no error");
  EXPECT_EQ(L.error_of("run 0 post no"), "no error");
  L.cmds({"fix rlx all box/relax iso 1.0 vmax 0.001", "min_style cg"});
  const double vol = L.lmp->domain->xprd * L.lmp->domain->yprd * L.lmp->domain->zprd;
  EXPECT_EQ(L.error_of("minimize 0 0 5 5"), "no error");
  EXPECT_NE(L.lmp->domain->xprd * L.lmp->domain->yprd * L.lmp->domain->zprd, vol);
  L.cmd("unfix rlx");
  EXPECT_EQ(L.error_of("run 0 post no"), "no error");
  L.cmds({"unfix aff", "change_box all x scale 0.9", "fix aff all fiber/affine"});
  EXPECT_EQ(L.error_of("run 0 post no"), "no error");
  EXPECT_EQ(fix_scalar(L, "aff"), 0.0);
}

/* ---------------------------------------------------------------------- */
// 10. every molecule of the group is one linear chain, and molecule IDs are
// only labels: any positive values, not necessarily 1..Nf

namespace {

// n nodes 1 apart along x from (x0, y, z)
std::vector<Vec3> straight(int n, double y, double z, double x0 = 0.5)
{
  std::vector<Vec3> p;
  for (int k = 0; k < n; k++) p.push_back({x0 + k, y, z});
  return p;
}

std::string chain_error(const std::vector<std::string> &build)
{
  Lammps L(MPI_COMM_SELF);
  make_box(L, {8, 7, 6}, {0, 0, 0});
  add_fiber(L, straight(4, 1, 1), 1);    // atoms 1-4
  add_fiber(L, straight(5, 3, 1), 2);    // atoms 5-9
  for (const auto &line : build) {
    if (line.rfind("chain ", 0) == 0) {
      const int mol = std::stoi(line.substr(6));
      add_fiber(L, straight(3, 5, 1 + mol), mol);
    } else if (line.rfind("ring ", 0) == 0)
      add_fiber(L, straight(8, 5, 4), std::stoi(line.substr(5)), true);
    else
      L.cmd(line);
  }
  L.cmd("fix aff all fiber/affine");
  return L.error_of("run 0 post no");
}

}    // namespace

TEST(FiberAffineErrors, MoleculesMustBeLinearChains)
{
  EXPECT_EQ(chain_error({}), "no error");
  // two fibers with one molecule ID
  EXPECT_THAT(chain_error({"chain 2"}),
              HasSubstr("molecule 2 is not one linear chain: it has 4 chain ends"));
  // a ring (closed across the periodic boundary)
  EXPECT_THAT(chain_error({"ring 3"}),
              HasSubstr("molecule 3 is not one linear chain: it has 0 chain ends"));
  // a chain and a ring with one molecule ID: two ends, but not connected
  EXPECT_THAT(chain_error({"chain 3", "ring 3"}),
              HasSubstr("molecule 3 is not one linear chain: the chain from atom 10 reaches 3 "
                        "of its 11 atoms"));
  // a branch: atom 2 with three bond partners
  EXPECT_THAT(chain_error({"create_atoms 1 single 1.5 2.0 1.0 units box", "set atom 10 mol 1",
                           "create_bonds single/bond 1 2 10"}),
              HasSubstr("molecule 1 is not one linear chain: atom 2 has 3 bond partners"));
  // bonded to another fiber
  EXPECT_THAT(chain_error({"create_bonds single/bond 1 4 9"}),
              HasSubstr("molecule 1 is not one linear chain: atom 4 is bonded to atom 9 of "
                        "another molecule"));
  // a single atom, and an atom without bonds in a fiber
  EXPECT_THAT(chain_error({"create_atoms 1 single 1.5 5.0 5.0 units box", "set atom 10 mol 7"}),
              HasSubstr("molecule 7 is not one linear chain: it has 1 atom"));
  EXPECT_THAT(chain_error({"create_atoms 1 single 1.5 5.0 5.0 units box", "set atom 10 mol 2"}),
              HasSubstr("molecule 2 is not one linear chain: atom 10 has 0 bond partners"));
  // molecule IDs without bonds
  Lammps L(MPI_COMM_SELF);
  fiber_box(L, {0, 0, 0}, {5, 5, 5}, "p p p", "atomic");
  L.cmd("fix mol all property/atom mol");
  EXPECT_THAT(L.error_of("fix aff all fiber/affine"), HasSubstr("needs bonds"));
}

// molecule IDs up to 1.5e9, far apart: the fibers are indexed densely, and
// the moves are the same as with the IDs 1..Nf
TEST(FiberAffine, AnyMoleculeIds)
{
  auto strained = [](bool sparse) {
    Lammps L(MPI_COMM_SELF);
    make_box(L, {8, 7, 6}, {0.6, -0.5, 0.8});
    const auto fibers = add_fibers(L, 12, 23);
    for (int m = 0; sparse && m < (int) fibers.size(); m++)
      L.cmd(fmt::format("set atom {}*{} mol {}", fibers[m].first, fibers[m].first + fibers[m].n - 1,
                        m % 3 == 0 ? 1500000000 - m : 7919 * (m + 1)));
    L.cmds({"fix aff all fiber/affine", "run 0 post no",
            "change_box all x scale 0.97 xy delta 0.2 remap"});
    EXPECT_EQ(L.error_of("run 0 post no"), "no error") << (sparse ? "sparse" : "compact");
    EXPECT_EQ(fix_scalar(L, "aff"), 1.0);
    return unwrapped(L);
  };
  const auto compact = strained(false), sparse = strained(true);
  ASSERT_EQ(compact.size(), sparse.size());
  EXPECT_EQ(max_abs_diff(compact, sparse), 0.0);
}

/* ---------------------------------------------------------------------- */
// 11. fix deform changes the box at the end of a step: the fibers are
// corrected in that step (at its end of step when this fix is defined after
// fix deform, at the end of the run in any case), so right after a run they
// are unstrained, and so is a restart file written then

namespace {

// largest change of any bond length of the fibers from u0 to u1
double bond_change(const std::vector<Fiber> &fibers, const std::vector<double> &u0,
                   const std::vector<double> &u1)
{
  double m = 0.0;
  for (const auto &f : fibers)
    for (int k = f.first; k + 1 < f.first + f.n; k++)
      m = std::max(m,
                   std::fabs(norm(sub(node(u1, k + 1), node(u1, k))) -
                             norm(sub(node(u0, k + 1), node(u0, k)))));
  return m;
}

}    // namespace

TEST(FiberAffine, NoLagAfterFixDeformRun)
{
  for (bool deform_first : {false, true}) {
    const std::string dir = temp_dir(MPI_COMM_SELF);
    const std::string what = deform_first ? "fix deform first" : "fix fiber/affine first";
    std::vector<Fiber> fibers;
    std::vector<double> u0;
    {
      Lammps L(MPI_COMM_SELF);
      make_box(L, {8, 7, 6}, {0.6, -0.5, 0.8});
      fibers = add_fibers(L, 20, 24);
      u0 = unwrapped(L);
      const std::string def = "fix def all deform 1 x final 0.0 7.2 xy final 1.3 remap x";
      if (deform_first) L.cmd(def);
      L.cmds({"fix aff all fiber/affine", "fix nve all nve", "velocity all set 0 0 0"});
      if (!deform_first) L.cmd(def);
      L.cmd("run 20 post no");
      EXPECT_NEAR(L.lmp->domain->xprd, 7.2, 1e-12) << what;
      const double d = bond_change(fibers, u0, unwrapped(L));
      if (me() == 0)
        std::printf("  %s: bonds changed by %.3g right after the run\n", what.c_str(), d);
      EXPECT_LT(d, 1e-12) << what;
      L.cmd("write_restart " + dir + "/restart.lag");
    }
    Lammps L(MPI_COMM_SELF);
    L.cmd("read_restart " + dir + "/restart.lag");
    remove_dir(dir, MPI_COMM_SELF);
    EXPECT_LT(bond_change(fibers, u0, unwrapped(L)), 1e-12) << what << ", restart file";
  }
}
