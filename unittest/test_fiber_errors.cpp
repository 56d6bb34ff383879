/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   Bad input to bond_style fiber/stretch and angle_style fiber/bend ends
   with a LAMMPS error (an exception with LAMMPS_EXCEPTIONS) that names the
   problem.
------------------------------------------------------------------------- */

#include "lammps_fixture.h"

using namespace FiberTest;
using ::testing::HasSubstr;

namespace {

class FiberErrors : public ::testing::Test {
 protected:
  std::unique_ptr<Lammps> L;
  void SetUp() override
  {
    L = std::make_unique<Lammps>(MPI_COMM_SELF);
    fiber_box(*L, {-5, -5, -5}, {5, 5, 5}, "p p p");
    L->cmds({"bond_style fiber/stretch", "angle_style fiber/bend"});
  }
  void TearDown() override { L.reset(); }
};

}    // namespace

TEST_F(FiberErrors, BondStiffnessAndLength)
{
  EXPECT_THAT(L->error_of("bond_coeff 1 0.0 1.0"), HasSubstr("K_S = 0 must be > 0"));
  EXPECT_THAT(L->error_of("bond_coeff 1 -3 1.0"), HasSubstr("K_S = -3 must be > 0"));
  EXPECT_THAT(L->error_of("bond_coeff 1 10 0"), HasSubstr("l0 = 0 must be > 0"));
  EXPECT_THAT(L->error_of("bond_coeff 1 10 -0.5"), HasSubstr("l0 = -0.5 must be > 0"));
  EXPECT_THAT(L->error_of("bond_coeff 1 10 1.0"), HasSubstr("no error"));
}

TEST_F(FiberErrors, BondArgumentCount)
{
  EXPECT_THAT(L->error_of("bond_coeff 1 10"),
              HasSubstr("fiber/stretch coefficients need 3 arguments (type K_S l0), got 2"));
  EXPECT_THAT(L->error_of("bond_coeff 1 10 1 2"), HasSubstr("need 3 arguments"));
  EXPECT_THAT(L->error_of("bond_coeff 1 ten 1"), HasSubstr("Expected floating point"));
  EXPECT_THAT(L->error_of("bond_coeff 2 10 1"), HasSubstr("out of bounds"));
}

TEST_F(FiberErrors, AngleStiffness)
{
  EXPECT_THAT(L->error_of("angle_coeff 1 0"), HasSubstr("Angle fiber/bend K_B = 0 must be > 0"));
  EXPECT_THAT(L->error_of("angle_coeff 1 -1e-3"), HasSubstr("K_B = -0.001 must be > 0"));
  EXPECT_THAT(L->error_of("angle_coeff 1 1.0"), HasSubstr("no error"));
}

// a duplicated node has no bend angle: a named error instead of NaN
TEST_F(FiberErrors, AngleZeroLengthSegment)
{
  L->cmds({"bond_coeff 1 10 1.0", "angle_coeff 1 1.0"});
  add_fiber(*L, {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 0, 0}}, 1);
  EXPECT_THAT(L->error_of("run 0 post no"), HasSubstr("zero-length segment in angle 1 2 3"));
  L->cmd("group two id 3");
  L->cmd("displace_atoms two move 0 0.5 0 units box");
  EXPECT_THAT(L->error_of("run 0 post no"), HasSubstr("no error"));
  EXPECT_TRUE(std::isfinite(L->thermo("eangle")));
}

TEST_F(FiberErrors, AngleArgumentCount)
{
  EXPECT_THAT(L->error_of("angle_coeff 1"),
              HasSubstr("fiber/bend coefficients need 2 arguments (type K_B), got 1"));
  EXPECT_THAT(L->error_of("angle_coeff 1 2 3"), HasSubstr("need 2 arguments"));
}

// coefficients never set: the run stops before computing anything
TEST_F(FiberErrors, MissingCoefficients)
{
  add_fiber(*L, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, 1);
  EXPECT_THAT(L->error_of("run 0"), HasSubstr("Bond coeffs are not set"));
  L->cmd("bond_coeff 1 10 1");
  EXPECT_THAT(L->error_of("run 0"), HasSubstr("Angle coeffs are not set"));
  L->cmd("angle_coeff 1 1");
  EXPECT_THAT(L->error_of("run 0"), HasSubstr("no error"));
}

// atom styles without bonds or angles cannot take these styles
TEST(FiberErrorsAtomStyle, NoBondsOrAngles)
{
  {
    Lammps L(MPI_COMM_SELF);
    fiber_box(L, {-5, -5, -5}, {5, 5, 5}, "p p p", "atomic");
    EXPECT_THAT(L.error_of("bond_style fiber/stretch"), HasSubstr("no bonds allowed"));
    EXPECT_THAT(L.error_of("angle_style fiber/bend"), HasSubstr("no angles allowed"));
  }
  {
    // bonds but no angles
    Lammps L(MPI_COMM_SELF);
    L.cmds({"units lj", "atom_style bond", "region box block 0 1 0 1 0 1",
            "create_box 1 box bond/types 1"});
    EXPECT_THAT(L.error_of("bond_style fiber/stretch"), HasSubstr("no error"));
    EXPECT_THAT(L.error_of("angle_style fiber/bend"), HasSubstr("no angles allowed"));
  }
}
