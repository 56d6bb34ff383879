/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   Registers the FIBERFRIC styles with "plugin load fiberfricplugin.so".
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "angle_fiber_bend.h"
#include "bond_fiber_stretch.h"
#include "pair_fiber_hertz.h"
#include "pair_fiber_hertz_history.h"

using namespace LAMMPS_NS;

namespace {
template <class Style, class Base> Base *create(LAMMPS *lmp)
{
  return new Style(lmp);
}

void add(const char *style, const char *name, const char *info, lammpsplugin_factory1 *creator,
         void *lmp, void *handle, lammpsplugin_regfunc regfunc)
{
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = style;
  plugin.name = name;
  plugin.info = info;
  plugin.author = "FIBERFRIC developers";
  plugin.creator.v1 = creator;
  plugin.handle = handle;
  (*regfunc)(&plugin, lmp);
}
}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  add("bond", "fiber/stretch", "FIBERFRIC fiber stretching",
      (lammpsplugin_factory1 *) &create<BondFiberStretch, Bond>, lmp, handle, reg);
  add("angle", "fiber/bend", "FIBERFRIC fiber bending",
      (lammpsplugin_factory1 *) &create<AngleFiberBend, Angle>, lmp, handle, reg);
  add("pair", "fiber/hertz", "FIBERFRIC segment-segment Hertz contact",
      (lammpsplugin_factory1 *) &create<PairFiberHertz, Pair>, lmp, handle, reg);
  add("pair", "fiber/hertz/history", "FIBERFRIC Hertz contact with static friction",
      (lammpsplugin_factory1 *) &create<PairFiberHertzHistory, Pair>, lmp, handle, reg);
}
