/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   The plugin module (build/fiberfricplugin.so) loads with "plugin load",
   registers both styles, and gives the same energies and forces as the
   styles compiled into liblammps.
------------------------------------------------------------------------- */

#include "lammps_fixture.h"

using namespace FiberTest;

namespace {

double run_fibers(Lammps &L, std::vector<double> &f)
{
  fiber_box(L, {-10, -10, -10}, {10, 10, 10}, "p p p");
  fiber_styles(L, 80.0, 1.2, 1.5);
  std::mt19937 rng(5);
  add_fiber(L, random_fiber(rng, {0, 0, 0}, 6, 1.2, 0.2, 1.5), 1);
  const double e = L.energy();
  f = L.gather3("f");
  return e;
}

}    // namespace

TEST(FiberPlugin, LoadAndCompareWithBuiltin)
{
  std::vector<double> fb, fp;
  double eb, ep;
  {
    Lammps L(MPI_COMM_SELF);
    eb = run_fibers(L, fb);
  }
  {
    Lammps L(MPI_COMM_SELF);
    L.cmd(std::string("plugin load ") + FIBERFRIC_PLUGIN_PATH);
    L.cmd("plugin list");
    // both styles registered by the plugin (the module also carries the
    // package's other styles)
    const int n = lammps_plugin_count();
    ASSERT_GE(n, 2);
    std::vector<std::string> found;
    for (int i = 0; i < n; i++) {
      char style[64], name[64];
      ASSERT_EQ(lammps_plugin_name(i, style, name, 64), 1);
      found.push_back(std::string(style) + " " + name);
      std::printf("  plugin %d: %s\n", i, found.back().c_str());
    }
    EXPECT_NE(std::find(found.begin(), found.end(), "bond fiber/stretch"), found.end());
    EXPECT_NE(std::find(found.begin(), found.end(), "angle fiber/bend"), found.end());
    ep = run_fibers(L, fp);
    EXPECT_STREQ(L.lmp->force->bond_style, "fiber/stretch");
    L.cmd("plugin unload bond fiber/stretch");
    L.cmd("plugin unload angle fiber/bend");
    EXPECT_EQ(lammps_plugin_count(), n - 2);
  }
  EXPECT_GT(eb, 0.1);
  EXPECT_DOUBLE_EQ(ep, eb);
  EXPECT_EQ(max_abs_diff(fb, fp), 0.0);
  std::printf("  builtin pe %.15g, plugin pe %.15g\n", eb, ep);
}
