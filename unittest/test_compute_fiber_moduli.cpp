/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   compute fiber/moduli: the static moduli of a force-balanced state as
   linear response from the exact Hessian, B and G with the non-affine
   relaxation, against finite strain increments on the same state. The
   jammed 40-fiber state is brought to fmax 1e-13 (fiber/newton); then the
   cell is strained by +-e, e = 1e-5 (volume, and simple shear xy), each
   strained state relaxed to the same force tolerance, and
   B = -(P(+e) - P(-e)) / 2e, G = (s_xy(+e) - s_xy(-e)) / 2e. The central
   difference has an error of order e^2: measured against the linear
   response 1.7e-5 (B) and 4.0e-5 (G) relative at e = 1e-4, 1.7e-7 and
   3.1e-7 at 1e-5, so the tolerance is 2e-6 relative at 1e-5 (the
   compute's solves to tol 1e-13 and its shift 1e-12 change the values by
   less than 4e-8). The affine moduli (no relaxation) bound the relaxed
   ones from above: the relaxation lowers the energy. On 2 ranks the
   values of a state equal a serial instance's of the same state to 1e-10. Settings it cannot hold are
   refused by name.
------------------------------------------------------------------------- */

#include "jammed40.h"
#include "lammps_fixture.h"

using namespace FiberTest;
using ::testing::HasSubstr;

namespace {

void newton(Lammps &L)
{
  L.cmds({"min_style fiber/newton", "min_modify norm max", "minimize 0 1.0e-13 1000 3000"});
}

// B, G, B_affine, G_affine of the state (run 0 with the compute in thermo)
std::array<double, 4> linear_response(Lammps &L)
{
  L.cmds({"compute mod all fiber/moduli tol 1e-13",
          "thermo_style custom step pe c_pv fmax c_st[12] c_mod[1] c_mod[2]", "run 0 post no"});
  std::array<double, 4> m;
  for (int i = 0; i < 4; i++) m[i] = L.compute_vector("mod", i);
  L.cmds({"thermo_style custom step pe c_pv fmax c_st[12]", "uncompute mod"});
  return m;
}

void balanced_state(Lammps &L)
{
  jammed_state(L);
  L.cmd("change_box all triclinic");
  newton(L);
}

}    // namespace

TEST(ComputeFiberModuli, LinearResponseMatchesStrainIncrements)
{
  Lammps L;
  balanced_state(L);
  ASSERT_LT(L.thermo("fmax"), 1e-11 * L.compute_vector("st", 11));
  const std::array<double, 4> m = linear_response(L);
  const double e = 1.0e-5;
  const double V0 = L.thermo("vol"), Ly = L.lmp->domain->yprd;
  // the cell scaled to volume V (isotropically) or tilted to xy, relaxed:
  // its P, and its s_xy
  const auto scale_to = [&](double V) {
    L.cmd(fmt::format("change_box all x scale {0:.17g} y scale {0:.17g} z scale {0:.17g} remap",
                      std::cbrt(V / L.thermo("vol"))));
  };
  const auto strained_P = [&](double V) {
    scale_to(V);
    newton(L);
    return L.compute_scalar("pv");
  };
  const auto strained_sxy = [&](double xy) {
    L.cmd(fmt::format("change_box all xy final {:.17g} remap", xy));
    newton(L);
    return -L.compute_vector("pv", 3);
  };
  const double Pp = strained_P((1.0 + e) * V0), Pm = strained_P((1.0 - e) * V0);
  scale_to(V0);
  const double Sp = strained_sxy(e * Ly), Sm = strained_sxy(-e * Ly);
  const double B = -(Pp - Pm) / (2.0 * e), G = (Sp - Sm) / (2.0 * e);
  EXPECT_GT(m[0], 0.0);
  EXPECT_GT(m[1], 0.0);
  EXPECT_NEAR(m[0], B, 2e-6 * std::fabs(B));
  EXPECT_NEAR(m[1], G, 2e-6 * std::fabs(G));
  EXPECT_GE(m[2], m[0]);
  EXPECT_GE(m[3], m[1]);
  int nprocs;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  if (L.lmp->comm->me == 0)
    std::printf("  linear response B %.10g G %.10g (affine %.6g, %.6g); strain increments "
                "B %.10g G %.10g (%d ranks)\n",
                m[0], m[1], m[2], m[3], B, G, nprocs);
}

// the same balanced state (written by the parallel instance) on every rank
// count: the Hessian and the solves only sum in other orders
TEST(ComputeFiberModuli, SameOnEveryRankCount)
{
  int nprocs;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  if (nprocs == 1) GTEST_SKIP() << "compares ranks: run under mpirun";
  Lammps L;
  balanced_state(L);
  const std::string dir = temp_dir(), data = dir + "/balanced.data";
  L.cmd("write_data " + data + " nocoeff");
  MPI_Barrier(MPI_COMM_WORLD);
  Lammps S(MPI_COMM_SELF);
  jammed_state(S, data);
  const std::array<double, 4> m = linear_response(L), s = linear_response(S);
  for (int i = 0; i < 4; i++) EXPECT_NEAR(m[i], s[i], 1e-10 * std::fabs(s[i]));
  remove_dir(dir);
}

TEST(ComputeFiberModuli, SettingsItCannotHold)
{
  Lammps L(MPI_COMM_SELF);
  jammed_state(L);
  EXPECT_THAT(L.error_of("compute m all fiber/moduli shift -1"),
              HasSubstr("shift = -1 must be >= 0"));
  EXPECT_THAT(L.error_of("compute m all fiber/moduli tol 1"),
              HasSubstr("tol = 1 must be in (0, 1)"));
  EXPECT_THAT(L.error_of("compute m all fiber/moduli size 1"),
              HasSubstr("unknown keyword size (allowed: shift, tol)"));
  EXPECT_THAT(L.error_of("compute m all fiber/moduli tol"), HasSubstr("tol needs a value"));
  L.cmd("group one id 1");
  EXPECT_THAT(L.error_of("compute m one fiber/moduli"), HasSubstr("needs group all"));
  // friction: the springs have no energy
  L.cmds({"pair_style fiber/hertz/history",
          fmt::format("pair_coeff 1 1 1.0 {:.17g} 0.5", paper_kn()), "compute m all fiber/moduli",
          "thermo_style custom step c_m[1]"});
  EXPECT_THAT(L.error_of("run 0"), HasSubstr("tangential springs"));
  L.cmds({"thermo_style custom step", "uncompute m", "angle_style harmonic",
          "angle_coeff 1 1.0 180.0", "pair_style fiber/hertz",
          fmt::format("pair_coeff 1 1 1.0 {:.17g}", paper_kn()), "compute m all fiber/moduli",
          "thermo_style custom step c_m[1]"});
  EXPECT_THAT(L.error_of("run 0"), HasSubstr("angle style harmonic has none"));
}
