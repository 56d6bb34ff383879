/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   pair_style fiber/hertz/history: the contact history (friction springs in
   fix FIBER_SPRINGS) survives atoms migrating between MPI ranks,
   write_restart/read_restart in the middle of a minimization sequence and
   a contact sliding across a joint at a rank boundary.
   Run by CTest serially and under mpirun -np 2; every rank builds a serial
   reference on MPI_COMM_SELF in the same process.
------------------------------------------------------------------------- */

#include "lammps_fixture.h"

#include "domain.h"
#include "pair.h"

using namespace FiberTest;

namespace {

constexpr double BOX = 6.0;

double cP(Lammps &L, int k)
{
  auto *v =
      (double *) lammps_extract_compute(L.lmp, (char *) "P", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  return v ? v[k - 1] : -1.0;
}

/* settings a restart file does not keep */
void non_restart_settings(Lammps &L)
{
  L.cmds({"neighbor 0.3 bin", "neigh_modify every 1 delay 0 check yes", "comm_modify cutoff 4.0",
          "compute P all pair fiber/hertz/history",
          "thermo_style custom step pe evdwl press pxx pyy pzz pxy pxz pyz c_P[1] c_P[2]",
          "thermo_modify norm no", "min_style fire"});
}

/* 40 random elastic fibers of 4 segments in a periodic triclinic box,
   gamma_S = 0.3, D = 0.5, k_n = 100 (as in test_pair_fiber_friction);
   frictionless = pair fiber/hertz first (e.g. a relaxation), then the
   history style */
void dense_scene(Lammps &L, bool frictionless_first = false)
{
  fiber_box(L, {0, 0, 0}, {BOX, BOX, BOX}, "p p p");
  fiber_styles(L, 200.0, 1.0, 1.0);
  L.cmd("special_bonds lj 1 1 1");
  if (frictionless_first) L.cmds({"pair_style fiber/hertz", "pair_coeff 1 1 0.5 100.0"});
  L.cmds({"pair_style fiber/hertz/history", "pair_coeff 1 1 0.5 100.0 0.3"});
  non_restart_settings(L);
  L.cmd("change_box all triclinic");
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int m = 1; m <= 40; m++) {
    const Vec3 start = {BOX * u(rng), BOX * u(rng), BOX * u(rng)};
    add_fiber(L, random_fiber(rng, start, 4, 1.0, 0.05, 0.3), m);
  }
}

/* cycle c: shear step, a translation by 0.4 of the box (atoms migrate
   between the ranks' sub-domains), fire minimization */
void shear(Lammps &L)
{
  L.cmd(fmt::format("change_box all xy delta {:.17g} remap units box", 0.02 * BOX));
}
void move_and_relax(Lammps &L, int c)
{
  if (c % 2 == 0)
    L.cmd(fmt::format("displace_atoms all move {:.17g} 0.7 0.3 units box", 0.4 * BOX));
  L.cmd("minimize 0.0 1.0e-8 150 300");
}
void cycle(Lammps &L, int c)
{
  shear(L);
  move_and_relax(L, c);
}

double fmax_of(const std::vector<double> &f)
{
  double m = 0.0;
  for (double v : f) m = std::max(m, std::fabs(v));
  return m;
}

/* tags owned by this rank */
std::vector<LAMMPS_NS::tagint> owned(Lammps &L)
{
  std::vector<LAMMPS_NS::tagint> t(L.lmp->atom->tag, L.lmp->atom->tag + L.lmp->atom->nlocal);
  std::sort(t.begin(), t.end());
  return t;
}

}    // namespace

/* ---------------------------------------------------------------------- */
// 1 vs N ranks along the same shear/translate/minimize sequence: forces
// after each shear step and after each minimization to 1e-10 of the
// largest force after the shear step, positions to 1e-10 (summation order differs between ranks; fire
// is deterministic otherwise), same springs and breaks. On 2 ranks atoms
// must actually have changed owner.
TEST(PairFiberFrictionParallel, SameAsSerialWithMigration)
{
  Lammps ref(MPI_COMM_SELF), par(MPI_COMM_WORLD);
  dense_scene(ref);
  dense_scene(par);
  int nprocs, me;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  long migrated = 0;
  double worst = 0.0;
  for (int c = 0; c < 6; c++) {
    const auto before = owned(par);
    // right after the shear step: large unbalanced forces, their max is the
    // force scale (relaxed forces are small residuals of O(1) contact forces)
    shear(ref);
    shear(par);
    ref.run0();
    par.run0();
    const auto f0 = ref.gather3("f");
    const double fm = fmax_of(f0), df0 = max_abs_diff(f0, par.gather3("f"));
    EXPECT_LT(df0, 1e-10 * fm) << "cycle " << c << " sheared";
    move_and_relax(ref, c);
    move_and_relax(par, c);
    ref.run0();
    par.run0();
    const auto after = owned(par);
    std::vector<LAMMPS_NS::tagint> left;
    std::set_difference(before.begin(), before.end(), after.begin(), after.end(),
                        std::back_inserter(left));
    long n = left.size(), nall = 0;
    MPI_Allreduce(&n, &nall, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
    migrated += nall;
    const auto fr = ref.gather3("f"), fp = par.gather3("f");
    const double df = std::max(df0, max_abs_diff(fr, fp));
    EXPECT_LT(df, 1e-10 * fm) << "cycle " << c;
    EXPECT_LT(max_image_diff(ref, ref.gather3("x"), par.gather3("x")), 1e-10) << "cycle " << c;
    EXPECT_EQ(cP(ref, 1), cP(par, 1)) << "cycle " << c;
    EXPECT_EQ(cP(ref, 2), cP(par, 2)) << "cycle " << c;
    EXPECT_EQ(cP(ref, 4), cP(par, 4)) << "cycle " << c;
    worst = std::max(worst, df / fm);
  }
  if (me == 0)
    std::printf("[ mpi ] %d ranks: atoms that changed owner %ld, springs %g, breaks %g, max rel "
                "force diff %.3g\n",
                nprocs, migrated, cP(par, 2), cP(par, 4), worst);
  if (nprocs > 1) EXPECT_GT(migrated, 40);
  EXPECT_GT(cP(par, 4), 0.0);
  EXPECT_GT(cP(par, 2), 10.0);
}

/* ---------------------------------------------------------------------- */
// write_restart after 3 of 6 cycles, read_restart in a new instance,
// re-issue the non-restart settings, run 0, continue: same forces (1e-10 of the
// largest), positions (1e-10) and springs as the uninterrupted sequence.
// The history comes back only from the restart file (fix FIBER_SPRINGS per
// atom data): were it lost, every spring would re-form unloaded and the
// forces would differ by O(gamma_S F_n).
// LAMMPS numbers pair styles per process (Pair::instance_total); a fresh lmp
// process reading the file numbers its first pair style 0 as the writer
// did. In this test process many pair styles were created before, so the
// reader's counter is set to the writer's value to emulate the fresh
// process (the history fix ID no longer depends on it: see below).
namespace {
void restart_case(bool frictionless_first)
{
  const std::string dir = temp_dir();
  const std::string file = dir + "/friction.restart";
  Lammps U(MPI_COMM_WORLD);
  dense_scene(U, frictionless_first);
  for (int c = 0; c < 6; c++) {
    if (c == 3) U.run0();    // the force evaluation the reader needs (below)
    cycle(U, c);
  }
  U.run0();

  const int counter = LAMMPS_NS::Pair::instance_total;
  {
    Lammps W(MPI_COMM_WORLD);
    dense_scene(W, frictionless_first);
    for (int c = 0; c < 3; c++) cycle(W, c);
    W.cmd("write_restart " + file);
  }
  LAMMPS_NS::Pair::instance_total = counter;    // fresh process: first pair style is number 0
  Lammps R(MPI_COMM_WORLD);
  R.cmd("read_restart " + file);
  non_restart_settings(R);
  // the per-atom history waits in the restart data until the pair style
  // creates its fix FIBER_SPRINGS at the first init; change_box refuses to
  // run before that, hence a run 0 (done by the uninterrupted run as well)
  R.run0();
  for (int c = 3; c < 6; c++) cycle(R, c);
  R.run0();

  // relaxed forces are small residuals of O(1) contact forces: compare them
  // and the forces after one more shear step with that step's max |f| as
  // the scale
  const auto fu = U.gather3("f"), fr = R.gather3("f");
  EXPECT_LT(max_image_diff(U, U.gather3("x"), R.gather3("x")), 1e-10);
  EXPECT_EQ(cP(U, 2), cP(R, 2));
  EXPECT_EQ(cP(U, 1), cP(R, 1));
  for (Lammps *L : {&U, &R}) {
    L->cmd(fmt::format("change_box all xy delta {:.17g} remap units box", 0.02 * BOX));
    L->run0();
  }
  const auto gu = U.gather3("f"), gr = R.gather3("f");
  const double fm = fmax_of(gu);
  EXPECT_LT(max_abs_diff(fu, fr), 1e-10 * fm);
  EXPECT_LT(max_abs_diff(gu, gr), 1e-10 * fm);
  EXPECT_EQ(cP(U, 2), cP(R, 2));
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0)
    std::printf("[ restart ] frictionless first %d: springs %g vs %g, max rel force diff %.3g\n",
                (int) frictionless_first, cP(U, 2), cP(R, 2),
                std::max(max_abs_diff(fu, fr), max_abs_diff(gu, gr)) / fm);
  remove_dir(dir);
}
}    // namespace

TEST(PairFiberFrictionParallel, RestartMidSequence)
{
  restart_case(false);
}

// A script that defines another pair style before fiber/hertz/history (here a
// frictionless relaxation with fiber/hertz, the usual protocol) must still
// get its springs back from the restart in a fresh process: the history fix
// has one fixed ID (regression: it was suffixed with instance_me, so the
// per-atom history was silently dropped and all springs re-formed unloaded).
TEST(PairFiberFrictionParallel, RestartAfterEarlierPairStyle)
{
  restart_case(true);
}

/* ---------------------------------------------------------------------- */
// A contact sliding across a joint that sits on the boundary between the
// two ranks' sub-domains (processors 2 1 1, boundary at x = 0): fixed fiber
// A along x with a joint at x = 0, fiber B across it at x = -0.02, pulled
// along +x by T = 0.9 gamma_S F_n through fix aveforce. The segments before
// and after the joint are owned by atoms on different ranks (x = -2 and
// x = 0). The spring crosses with its anchors, whether the neighbor lists
// are built before every evaluation (the spring reaches the other rank with
// the atoms) or only as LAMMPS's criterion asks (it is handed on at the end
// of the evaluation in which its contact moved): B stops at T/k_t = 0.045,
// to 1e-6 of it as in the serial joint tests.
namespace {
double joint_at_boundary(bool build_every_step)
{
  Lammps L(MPI_COMM_WORLD);
  const double D = 1.0, kn = 100.0, fn = 1.0, T = 0.45, h = D - std::pow(fn / kn, 2.0 / 3.0);
  L.cmds({"units lj",
          "atom_style angle",
          "atom_modify map array",
          "boundary f f f",
          "processors * 1 1",
          "region box block -10 10 -10 10 -10 10 units box",
          "create_box 1 box bond/types 1 angle/types 1 extra/bond/per/atom 2 "
          "extra/angle/per/atom 1 extra/special/per/atom 6",
          "mass 1 1.0",
          "bond_style zero",
          "bond_coeff 1 1.0",
          "angle_style zero",
          "angle_coeff 1",
          "special_bonds lj 1 1 1",
          "pair_style fiber/hertz/history segmax 2.5",
          fmt::format("pair_coeff 1 1 {} {} 0.5", D, kn),
          "compute P all pair fiber/hertz/history",
          "thermo_style custom step pe c_P[2] c_P[4]",
          "min_style fire",
          "neighbor 0.3 bin",
          build_every_step ? "neigh_modify every 1 delay 0 check no"
                           : "neigh_modify every 1 delay 0 check yes"});
  add_fiber(L, {{-4, 0, 0}, {-2, 0, 0}, {0, 0, 0}, {2, 0, 0}, {4, 0, 0}}, 1);
  add_fiber(L, {{-0.02, -0.5, h}, {-0.02, 0.5, h}, {-0.02, 1.5, h}}, 2);
  L.cmds({"group A molecule 1", "group B molecule 2", "fix fixA A setforce 0.0 0.0 0.0",
          fmt::format("fix load B aveforce {:.17g} 0.0 {:.17g}", T / 3.0, -fn / 3.0)});
  const auto x0 = L.gather3("x");
  L.cmd("minimize 0.0 1.0e-10 20000 40000");
  const auto x1 = L.gather3("x");
  double u = 0.0;
  for (int i = 5; i < 8; i++) u += (x1[3 * i] - x0[3 * i]) / 3.0;
  return u;
}
}    // namespace

TEST(PairFiberFrictionParallel, StickAcrossJointAtRankBoundary)
{
  const double kt = 100.0 * std::sqrt(0.01), T = 0.45;
  const double u = joint_at_boundary(true), u_default = joint_at_boundary(false);
  int me, np;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  if (me == 0)
    std::printf("[ joint ] %d rank(s): u = %.10g with a build per evaluation, %.10g with "
                "check yes; T/k_t = %.10g\n",
                np, u, u_default, T / kt);
  EXPECT_NEAR(u, T / kt, 1e-6 * T / kt);
  EXPECT_NEAR(u_default, T / kt, 1e-6 * T / kt);
}
