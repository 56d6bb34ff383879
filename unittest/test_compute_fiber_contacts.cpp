/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   compute fiber/contacts lists each contact of the pair style once, with
   the values of the Hertz and friction laws.
------------------------------------------------------------------------- */

#include "lammps_fixture.h"

#include "compute.h"
#include "dump.h"
#include "fiber_compat.h"
#include "force.h"
#include "modify.h"
#include "output.h"
#include "pair_fiber_hertz.h"

#include <fstream>
#include <sstream>

using namespace FiberTest;
using ::testing::HasSubstr;

namespace {

// fiber 1 (atoms 1-3) along x at z = 0, fiber 2 (atoms 4-5) along y at
// x = 0.6, z = 0.9: one contact at s = 0.3 of segment 2-3, t = 0.5 of 4-5,
// overlap D - d = 1 - 0.9
void crossed(Lammps &L, const std::string &pair)
{
  fiber_box(L, {-6, -6, -6}, {6, 6, 6}, "p p p");
  L.cmds({"bond_style fiber/stretch", "bond_coeff 1 100 2.0", "angle_style zero", "angle_coeff 1",
          "special_bonds lj 1 1 1", pair});
  add_fiber(L, {{-2, 0, 0}, {0, 0, 0}, {2, 0, 0}}, 1);
  add_fiber(L, {{0.6, -1, 0.9}, {0.6, 1, 0.9}}, 2);
  L.cmd("compute net all fiber/contacts");
}

std::vector<std::vector<double>> rows(Lammps &L)
{
  auto *c = FiberLammps::compute_by_id(L.lmp->modify, "net");
  c->compute_local();
  std::vector<std::vector<double>> r;
  for (int i = 0; i < c->size_local_rows; i++)
    r.emplace_back(c->array_local[i], c->array_local[i] + c->size_local_cols);
  return r;
}

}    // namespace

// the pair style keeps records only while a compute asks for them: from
// the compute's first run until uncompute
TEST(ComputeFiberContacts, RecordingStopsWithTheCompute)
{
  Lammps L(MPI_COMM_SELF);
  crossed(L, "pair_style fiber/hertz");
  L.cmd("pair_coeff 1 1 1.0 100.0");
  L.run0();
  auto *pair = dynamic_cast<LAMMPS_NS::PairFiberHertz *>(L.lmp->force->pair);
  ASSERT_NE(pair, nullptr);
  EXPECT_TRUE(pair->recording());
  EXPECT_EQ(pair->nrecords(), 1);
  L.cmd("uncompute net");
  EXPECT_FALSE(pair->recording());
  L.run0();
  EXPECT_EQ(pair->contacts(), 1);
  EXPECT_EQ(pair->nrecords(), 0);
  L.cmd("compute stats all fiber/stats fmin 1e-8");
  L.run0();
  EXPECT_EQ(pair->nrecords(), 1);
  L.cmd("uncompute stats");
  EXPECT_FALSE(pair->recording());
}

// the row of the single contact against the hand values (exact geometry:
// 1e-12 relative covers the rounding of the closest-point parameters)
TEST(ComputeFiberContacts, HandValues)
{
  Lammps L(MPI_COMM_SELF);
  crossed(L, "pair_style fiber/hertz");
  L.cmd("pair_coeff 1 1 1.0 100.0");
  L.run0();
  const auto r = rows(L);
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(r[0].size(), 10u);
  EXPECT_EQ(r[0][0], 2.0);
  EXPECT_EQ(r[0][1], 3.0);
  EXPECT_EQ(r[0][2], 4.0);
  EXPECT_EQ(r[0][3], 5.0);
  EXPECT_NEAR(r[0][4], 0.3, 1e-12);
  EXPECT_NEAR(r[0][5], 0.5, 1e-12);
  EXPECT_NEAR(r[0][6], 0.1, 1e-12);
  EXPECT_NEAR(r[0][7], 100.0 * std::pow(0.1, 1.5), 1e-12);
  EXPECT_EQ(r[0][8], 0.0);
  EXPECT_EQ(r[0][9], 0.0);

  // apart: no rows
  L.cmd("displace_atoms all move 0 0 0 units box");
  L.cmd("set atom 4*5 z 1.5");
  L.run0();
  EXPECT_TRUE(rows(L).empty());
}

// with friction: the spring forms (sticking, no force yet), then a rigid
// tangential shift u of fiber 2 gives |F_t| = k_t u below the Coulomb bound
TEST(ComputeFiberContacts, Friction)
{
  Lammps L(MPI_COMM_SELF);
  crossed(L, "pair_style fiber/hertz/history");
  L.cmd("pair_coeff 1 1 1.0 100.0 0.5 20.0");
  L.run0();
  auto r = rows(L);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0][9], 1.0);
  EXPECT_EQ(r[0][8], 0.0);
  const double u = 0.001;    // k_t u = 0.02 < 0.5 F_n = 0.158
  L.cmd(fmt::format("displace_atoms all move 0 0 0 units box"));
  L.cmd(fmt::format("group f2 id 4 5"));
  L.cmd(fmt::format("displace_atoms f2 move {} 0 0 units box", u));
  L.run0();
  r = rows(L);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0][9], 1.0);
  EXPECT_NEAR(r[0][8], 20.0 * u, 1e-10);
}

TEST(ComputeFiberContacts, BadInput)
{
  Lammps L(MPI_COMM_SELF);
  fiber_box(L, {-6, -6, -6}, {6, 6, 6}, "p p p");
  L.cmds({"bond_style zero", "bond_coeff 1 1.0", "pair_style zero 1.0", "pair_coeff * *",
          "compute net all fiber/contacts"});
  EXPECT_THAT(L.error_of("run 0"), HasSubstr("needs pair style fiber/hertz"));
  EXPECT_THAT(L.error_of("compute bad all fiber/contacts 1"), HasSubstr("takes no arguments"));
}

/* ---------------------------------------------------------------------- */
// The pair style changed after a run (issue 23): the compute looks for the
// pair style defined now at every use. Two crossing fibers of 4 segments,
// crossing at the middle of a segment of each (overlap 0.1): with none, a
// named error; with a new fiber/hertz, which has evaluated nothing yet, an
// error asking for a run 0; after it, the new style's contact.
//
// write_dump (dump local) between runs: since LAMMPS PRs 3771 and 3865
// (May-July 2023, so 2 Aug 2023; tested: 4 Feb 2025) it invokes the compute
// unless it is marked invoked at this step. 29 Sep 2021 never invokes a
// local compute there: it writes the rows of the compute's last invocation
// if that was at this step, else stops with "Compute used in dump between
// runs is not current", and after a run only a compute the run invoked is
// current. Either way the rows of a pair style that is gone are not
// written: its destructor marks the compute's rows as not current
// (ComputeFiberContacts::records_gone), so on 29 Sep 2021 that is the error.
namespace {

constexpr bool DUMP_INVOKES_BETWEEN_RUNS = FIBERFRIC_LAMMPS_VERSION >= 20230802;
const char NOT_CURRENT[] = "Compute used in dump between runs is not current";

void crossing_fibers(Lammps &L)
{
  fiber_box(L, {-6, -6, -6}, {6, 6, 6}, "p p p");
  L.cmds({"special_bonds lj 1 1 1", "bond_style fiber/stretch", "bond_coeff * 361 1.0",
          "angle_style fiber/bend", "angle_coeff * 1", "pair_style fiber/hertz/history",
          "pair_coeff 1 1 1.0 50 0.5", "compute net all fiber/contacts"});
  add_fiber(L, {{-2, 0, 0}, {-1, 0, 0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, 1);
  add_fiber(L, {{0.5, -1.5, 0.9}, {0.5, -0.5, 0.9}, {0.5, 0.5, 0.9}, {0.5, 1.5, 0.9}}, 2);
  L.run0();
}

// a run 0 that invokes the compute at its step, through a dump local (as
// an output of the run would): its rows are current afterwards, also for
// 29 Sep 2021's write_dump
void run0_dumped(Lammps &L, const std::string &dir)
{
  L.cmds({"dump during all local 1 " + dir + "/during c_net[*]", "run 0 post no", "undump during"});
}

// write_dump of the compute's rows into dir/d. A failed write_dump leaves
// its dump defined since it is made by output->add_dump (4 Feb 2025), not
// on 29 Sep 2021, where write_dump makes the dump itself
std::string write_rows(Lammps &L, const std::string &dir)
{
  const std::string e = L.error_of("write_dump all local " + dir + "/d c_net[*]");
  LAMMPS_NS::Output *out = L.lmp->output;
  for (int i = 0; i < out->ndump; i++)
    if (std::string(out->dump[i]->id) == "WRITE_DUMP") L.cmd("undump WRITE_DUMP");
  return e;
}

// the rows in dir/d
std::vector<std::vector<double>> dumped_rows(const std::string &dir)
{
  std::ifstream in(dir + "/d");
  std::string line;
  while (std::getline(in, line) && line.rfind("ITEM: ENTRIES", 0) != 0) {}
  std::vector<std::vector<double>> r;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    r.emplace_back();
    double v;
    while (row >> v) r.back().push_back(v);
  }
  return r;
}

// what write_dump says once the pair style is gone (see NOT_CURRENT)
const char *const PAIR_GONE = DUMP_INVOKES_BETWEEN_RUNS
    ? "Compute fiber/contacts needs pair style fiber/hertz or fiber/hertz/history"
    : NOT_CURRENT;

}    // namespace

TEST(ComputeFiberContacts, PairStyleNone)
{
  Lammps L(MPI_COMM_SELF);
  const std::string dir = temp_dir(MPI_COMM_SELF);
  crossing_fibers(L);
  ASSERT_EQ(rows(L).size(), 1u);
  L.cmd("pair_style none");
  EXPECT_THAT(write_rows(L, dir), HasSubstr(PAIR_GONE));
  EXPECT_EQ(FiberLammps::compute_by_id(L.lmp->modify, "net")->size_local_rows, 0);
  remove_dir(dir, MPI_COMM_SELF);
}

// the run before pair_style none invoked the compute through a dump, which
// leaves it marked invoked at this step on both releases: write_dump would
// take the rows of the deleted pair style without invoking the compute
// (written so, without an error, before records_gone)
TEST(ComputeFiberContacts, PairStyleNoneAfterDumpedRun)
{
  Lammps L(MPI_COMM_SELF);
  const std::string dir = temp_dir(MPI_COMM_SELF);
  crossing_fibers(L);
  run0_dumped(L, dir);
  ASSERT_EQ(write_rows(L, dir), "no error");
  ASSERT_EQ(dumped_rows(dir).size(), 1u);
  L.cmd("pair_style none");
  EXPECT_THAT(write_rows(L, dir), HasSubstr(PAIR_GONE));
  remove_dir(dir, MPI_COMM_SELF);
}

TEST(ComputeFiberContacts, PairStyleRedefined)
{
  Lammps L(MPI_COMM_SELF);
  const std::string dir = temp_dir(MPI_COMM_SELF);
  crossing_fibers(L);
  const auto before = rows(L);
  ASSERT_EQ(before.size(), 1u);
  L.cmds({"pair_style fiber/hertz", "pair_coeff 1 1 1.0 50"});
  EXPECT_THAT(write_rows(L, dir), HasSubstr(DUMP_INVOKES_BETWEEN_RUNS ? "run 0" : NOT_CURRENT));
  if (DUMP_INVOKES_BETWEEN_RUNS) {
    L.run0();
  } else {
    // a run that does not invoke the compute leaves it not current there
    L.run0();
    EXPECT_THAT(write_rows(L, dir), HasSubstr(NOT_CURRENT));
    run0_dumped(L, dir);
  }
  EXPECT_EQ(write_rows(L, dir), "no error");
  const auto after = rows(L);
  ASSERT_EQ(after.size(), 1u);
  // the same contact, without the spring of fiber/hertz/history
  for (int k = 0; k < 8; k++) EXPECT_EQ(after[0][k], before[0][k]) << "column " << k;
  EXPECT_EQ(before[0][9], 1.0);
  EXPECT_EQ(after[0][9], 0.0);
  // and so is the row write_dump wrote
  const auto written = dumped_rows(dir);
  ASSERT_EQ(written.size(), 1u);
  ASSERT_EQ(written[0].size(), 10u);
  for (int k = 0; k < 4; k++) EXPECT_EQ(written[0][k], before[0][k]) << "column " << k;
  EXPECT_EQ(written[0][9], 0.0);
  remove_dir(dir, MPI_COMM_SELF);
}
