/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   min_style fiber/newton: a jammed state left by cg far from balance
   (fmax / <F_n> = 0.44) is brought to force balance, fmax below 1e-9 of
   the mean contact force, in fewer than 300 iterations (77 measured); relaxing the
   result ten times longer with cg does not move its pressure (by less than
   1e-8 relative: at that force balance the remaining energy change is of
   order fmax^2 / k). On 2 ranks the result is the same as on 1. The same
   state with static friction is brought to balance under the Coulomb rule,
   also next to jamming, where shortened steps raise the shift, and with
   slip truncate, whose steps take sliding or sticking at the bound (next
   to jamming truncate's slides creep: not tested). A balanced state whose
   steps are all rejected stops ("trust region too small").
   Styles without a Hessian are refused by name; min_modify fiber/progress
   writes its lines to the log.
------------------------------------------------------------------------- */

#include "jammed40.h"
#include "lammps_fixture.h"

#include "min.h"
#include "update.h"

#include <fstream>

using namespace FiberTest;
using ::testing::HasSubstr;

namespace {

// the same with gamma_S 0.5 (k_t: the pair's default), the paper's slip
// rule or another (slip truncate)
void frictional_state(Lammps &L, const std::string &slip = "remove")
{
  jammed_state(L);
  L.cmds({"pair_style fiber/hertz/history slip " + slip,
          fmt::format("pair_coeff 1 1 {} {:.17g} 0.5", jammed40_D, paper_kn()),
          "compute p all pair fiber/hertz/history",
          "thermo_style custom step pe c_pv fmax c_st[12] c_p[2] c_p[3] c_p[4]"});
}

struct Relaxed {
  double P, fmax, fn, niter;
  double einitial, eprevious, efinal;    // as Min::run reports them
};

Relaxed newton(Lammps &L, int maxiter = 300, int maxeval = 1000, double ftol = 1.0e-12)
{
  const double step0 = L.thermo("step");
  L.cmds({"min_style fiber/newton", "min_modify norm max",
          fmt::format("minimize 0 {} {} {}", ftol, maxiter, maxeval)});
  const LAMMPS_NS::Min *m = L.lmp->update->minimize;
  return {L.compute_scalar("pv"),
          L.thermo("fmax"),
          L.compute_vector("st", 11),
          L.thermo("step") - step0,
          m->einitial,
          m->eprevious,
          m->efinal};
}

}    // namespace

TEST(MinFiberNewton, ForceBalanceOfAJammedAssembly)
{
  Lammps L;
  jammed_state(L);
  const Relaxed r = newton(L);
  EXPECT_GT(r.fn, 0.0);
  EXPECT_GT(r.P, 0.0);
  EXPECT_LT(r.fmax, 1e-9 * r.fn);
  EXPECT_LT(r.niter, 300.0);
  // the energies of the log's "initial, next-to-last, final" line (the
  // next-to-last was once never set: 1e-311 in the 19 Dec main job); the
  // last steps, below the energy's resolution (1e-12 relative), are judged
  // by the force norm and may raise the energy by that much
  EXPECT_GT(r.efinal, 0.0);
  EXPECT_LE(r.efinal, r.eprevious * (1.0 + 1.0e-12));
  EXPECT_LE(r.eprevious, r.einitial);
  // ten times longer with cg: the state does not move
  L.cmds({"min_style cg", "min_modify line forcezero norm max", "minimize 0 0 3000 6000"});
  EXPECT_NEAR(L.compute_scalar("pv"), r.P, 1e-8 * r.P);
  int nprocs;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  if (L.lmp->comm->me == 0)
    std::printf(
        "  newton: %g iterations, P %.10g, fmax / <F_n> %.3g; after cg P %.10g (%d ranks)\n",
        r.niter, r.P, r.fmax / r.fn, L.compute_scalar("pv"), nprocs);
  if (nprocs > 1) {
    Lammps S(MPI_COMM_SELF);
    jammed_state(S);
    const Relaxed s = newton(S);
    EXPECT_NEAR(s.P, r.P, 1e-9 * r.P);
  }
}

/* with static friction (gamma_S 0.5, in.cycle's k_t): the springs form
   unloaded at the first evaluation and load as the fibers move. The held
   solves (GMRES on the non-symmetric Jacobian) and their slips end in a
   state that balances under the Coulomb rule itself: evaluated again
   without hold, no spring breaks and fmax stays below 1e-9 of the mean
   contact force. Fire for 3000 steps afterwards (ten times the cap) moves P
   by less than 1e-8 relative, as in the frictionless test: at that balance
   the steps are of order fmax / k, and no spring comes near a slip. */
TEST(MinFiberNewton, ForceBalanceWithFriction)
{
  Lammps L;
  frictional_state(L);
  const Relaxed r = newton(L);
  const double slips = L.compute_vector("p", 3);
  EXPECT_GT(r.fn, 0.0);
  EXPECT_LT(r.fmax, 1e-9 * r.fn);
  EXPECT_LT(r.niter, 300.0);
  EXPECT_GT(L.compute_vector("p", 1), 0.0);    // sticking springs carry the state
  L.run0();
  EXPECT_EQ(L.compute_vector("p", 2), 0.0);    // no spring breaks
  EXPECT_LT(L.thermo("fmax"), 1e-9 * r.fn);
  L.cmds({"min_style fire", "min_modify norm max", "minimize 0 0 3000 3000"});
  EXPECT_NEAR(L.compute_scalar("pv"), r.P, 1e-8 * r.P);
  int nprocs;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  if (L.lmp->comm->me == 0)
    std::printf("  newton with friction: %g iterations, P %.10g, fmax / <F_n> %.3g, %g slips, "
                "%g sticking; after fire P %.10g (%d ranks)\n",
                r.niter, r.P, r.fmax / r.fn, slips, L.compute_vector("p", 1),
                L.compute_scalar("pv"), nprocs);
  if (nprocs > 1) {
    Lammps S(MPI_COMM_SELF);
    frictional_state(S);
    const Relaxed s = newton(S);
    EXPECT_NEAR(s.P, r.P, 1e-9 * r.P);
    EXPECT_EQ(S.compute_vector("p", 3), slips);
  }
}

/* near jamming with friction (the state with gamma_S 0.2, the cell grown
   by 5% in length with fibers moved rigidly): there the held Jacobian is
   near singular, and steps at a small shift are so long that only their
   shortening by 1e-3 to 1e-4 lowers |f|^2, by as little. A shortened step
   therefore raises the shift with held springs; the state balances in
   312-400 iterations (1-4 ranks), where keeping the shift after a
   shortened step (the rule without friction) took 998 */
TEST(MinFiberNewton, ShortenedStepsRaiseTheShiftWithFriction)
{
  Lammps L;
  frictional_state(L);
  L.cmds({fmt::format("pair_coeff 1 1 {} {:.17g} 0.2", jammed40_D, paper_kn()),
          "fix affine all fiber/affine",
          "change_box all x scale 1.05 y scale 1.05 z scale 1.05 remap"});
  const Relaxed r = newton(L, 600, 1800);
  EXPECT_GT(r.fn, 0.0);
  EXPECT_LT(r.fmax, 1e-9 * r.fn);
  EXPECT_LT(r.niter, 600.0);
  if (L.lmp->comm->me == 0)
    std::printf("  near jamming with friction: %g iterations, fmax / <F_n> %.3g\n", r.niter,
                r.fmax / r.fn);
}

/* slip truncate: a spring that slid sits at the Coulomb bound, where its
   force is only piecewise smooth (it slides if a step loads it, sticks if
   the step unloads it); each step is solved again with the piece it takes
   at every such spring, GMRES starting from the step it corrects. The
   jammed state with gamma_S 0.2 balances in 9 iterations on 1 to 4 ranks
   (24 springs change piece; 276 Hessian products, where solving again from
   zero took 10 iterations and 398), where keeping the sliding Jacobian of
   every spring that slid took 16 */
TEST(MinFiberNewton, TruncatedSpringsTakeThePieceOfTheStep)
{
  Lammps L;
  frictional_state(L, "truncate");
  L.cmd(fmt::format("pair_coeff 1 1 {} {:.17g} 0.2", jammed40_D, paper_kn()));
  const Relaxed r = newton(L, 100, 300);
  if (L.lmp->comm->me == 0)
    std::printf("  truncate: %g iterations, fmax / <F_n> %.3g, P %.6g\n", r.niter, r.fmax / r.fn,
                r.P);
  EXPECT_GT(r.fn, 0.0);
  EXPECT_LT(r.fmax, 1e-9 * r.fn);
  EXPECT_LE(r.niter, 12.0);
}

/* at force balance to rounding (minimize 0 0: no tolerance stops it) every
   step is rejected, the shift grows to its largest value and is rejected
   there too: the state, its springs and the shift stay, so every later
   iteration would be too. fiber/newton stops then ("trust region too
   small") after 33-46 iterations, 21-24 with friction (1-4 ranks, both
   LAMMPS releases), where it went on to the 3000 of the limit (8.3 s
   against 0.1 s without friction) */
TEST(MinFiberNewton, StopsWhenTheLargestShiftTakesNoStep)
{
  for (const bool friction : {false, true}) {
    Lammps L;
    if (friction)
      frictional_state(L);
    else
      jammed_state(L);
    const Relaxed r = newton(L);
    ASSERT_LT(r.fmax, 1e-9 * r.fn);
    const Relaxed again = newton(L, 3000, 30000, 0.0);
    EXPECT_EQ(L.lmp->update->minimize->stop_condition, LAMMPS_NS::Min::TRSMALL);
    EXPECT_LT(again.niter, 100.0);
    EXPECT_LT(again.fmax, 1e-9 * again.fn);
    EXPECT_NEAR(again.P, r.P, 1e-10 * std::fabs(r.P));
    if (L.lmp->comm->me == 0)
      std::printf("  balanced%s: stopped after %g more iterations\n",
                  friction ? " with friction" : "", again.niter);
  }
}

// with thermo_modify norm yes LAMMPS's minimizer energy is per atom: the
// model's predicted decrease must be too, or every step looks 200 times
// worse than predicted and the shift never falls (before: 300 iterations,
// fmax / <F_n> 0.05)
TEST(MinFiberNewton, EnergyPerAtom)
{
  Lammps L(MPI_COMM_SELF);
  jammed_state(L);
  L.cmd("thermo_modify norm yes");
  const Relaxed r = newton(L);
  EXPECT_LT(r.fmax, 1e-9 * r.fn);
  EXPECT_LT(r.niter, 300.0);
}

TEST(MinFiberNewton, StylesWithoutHessian)
{
  Lammps L(MPI_COMM_SELF);
  jammed_state(L);
  L.cmd("min_style fiber/newton");
  L.cmds({"angle_style harmonic", "angle_coeff 1 1.0 180.0"});
  EXPECT_THAT(L.error_of("minimize 0 1e-8 10 10"),
              HasSubstr("angle style harmonic has none (allowed: bond fiber/stretch"));
  L.cmds({"angle_style fiber/bend", "angle_coeff 1 1.0"});
  // the springs of fiber/hertz/history have their Jacobian
  L.cmds({"pair_style fiber/hertz/history", "pair_coeff 1 1 1.0 50.0 0.5"});
  EXPECT_THAT(L.error_of("minimize 0 1e-8 10 10"), HasSubstr("no error"));
}

TEST(MinFiberNewton, MaxcgIsChecked)
{
  Lammps L(MPI_COMM_SELF);
  jammed_state(L);
  L.cmd("min_style fiber/newton");
  EXPECT_THAT(L.error_of("min_modify fiber/maxcg 0"),
              HasSubstr("fiber/maxcg 0: must be at least 1"));
  EXPECT_THAT(L.error_of("min_modify fiber/maxcg"),
              HasSubstr("fiber/maxcg command: needs a value"));
  EXPECT_THAT(L.error_of("min_modify fiber/restart 0"),
              HasSubstr("fiber/restart 0: must be at least 1"));
  EXPECT_THAT(L.error_of("min_modify fiber/restart"),
              HasSubstr("fiber/restart command: needs a value"));
}

/* min_modify fiber/progress: with a period below any iteration's time a
   line per iteration, numbered 1 to the last, in the log (rank 0 writes
   them); with 0 none */
TEST(MinFiberNewton, ProgressLines)
{
  Lammps L(MPI_COMM_SELF);
  jammed_state(L);
  const std::string dir = temp_dir(MPI_COMM_SELF), logfile = dir + "/log.progress";
  L.cmd("log " + logfile);
  L.cmds({"min_style fiber/newton", "min_modify norm max fiber/progress 1e-9",
          "minimize 0 1.0e-12 300 1000"});
  const int niter = L.lmp->update->minimize->niter;
  L.cmds({"min_modify fiber/progress 0", "minimize 0 1.0e-14 5 10", "log none"});
  std::ifstream in(logfile);
  std::string line;
  int nline = 0, last = 0;
  while (std::getline(in, line))
    if (line.find("fiber/newton: iteration ") != std::string::npos) {
      nline++;
      last = std::stoi(line.substr(line.find("iteration ") + 10));
      EXPECT_THAT(line, HasSubstr("(tolerance 1e-12)"));
    }
  EXPECT_GT(niter, 1);
  EXPECT_EQ(nline, niter);
  EXPECT_EQ(last, niter);
  remove_dir(dir, MPI_COMM_SELF);
  L.cmd("min_style fiber/newton");
  EXPECT_THAT(L.error_of("min_modify fiber/progress -1"),
              HasSubstr("fiber/progress -1: must be 0 (no lines) or more seconds"));
  EXPECT_THAT(L.error_of("min_modify fiber/progress"),
              HasSubstr("fiber/progress command: needs a value"));
}
