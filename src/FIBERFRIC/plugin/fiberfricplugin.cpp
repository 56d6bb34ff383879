/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   Registers the FIBERFRIC styles with "plugin load fiberfricplugin.so".
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "angle_fiber_bend.h"
#include "bond_fiber_stretch.h"
#include "compute_fiber_contacts.h"
#include "compute_fiber_moduli.h"
#include "compute_fiber_stats.h"
#include "fix_fiber_affine.h"
#include "fix_fiber_springs.h"
#include "pair_fiber_hertz.h"
#include "pair_fiber_hertz_history.h"

using namespace LAMMPS_NS;

namespace {
template <class Style, class Base> Base *create(LAMMPS *lmp)
{
  return new Style(lmp);
}

template <class Style, class Base> Base *create_with_args(LAMMPS *lmp, int narg, char **arg)
{
  return new Style(lmp, narg, arg);
}

// styles made with (lmp) register creator.v1, those made with (lmp, narg, arg) creator.v2
void add(const char *style, const char *name, const char *info, void *creator, void *lmp,
         void *handle, lammpsplugin_regfunc regfunc, bool with_args = false)
{
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = style;
  plugin.name = name;
  plugin.info = info;
  plugin.author = "FIBERFRIC developers";
  if (with_args)
    plugin.creator.v2 = (lammpsplugin_factory2 *) creator;
  else
    plugin.creator.v1 = (lammpsplugin_factory1 *) creator;
  plugin.handle = handle;
  (*regfunc)(&plugin, lmp);
}
}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  add("bond", "fiber/stretch", "FIBERFRIC fiber stretching",
      (void *) &create<BondFiberStretch, Bond>, lmp, handle, reg);
  add("angle", "fiber/bend", "FIBERFRIC fiber bending", (void *) &create<AngleFiberBend, Angle>,
      lmp, handle, reg);
  add("pair", "fiber/hertz", "FIBERFRIC segment-segment Hertz contact",
      (void *) &create<PairFiberHertz, Pair>, lmp, handle, reg);
  add("pair", "fiber/hertz/history", "FIBERFRIC Hertz contact with static friction",
      (void *) &create<PairFiberHertzHistory, Pair>, lmp, handle, reg);
  add("fix", "fiber/affine", "FIBERFRIC rigid affine moves of fibers",
      (void *) &create_with_args<FixFiberAffine, Fix>, lmp, handle, reg, true);
  add("fix", "FIBER_SPRINGS", "FIBERFRIC contact history (internal, made by fiber/hertz/history)",
      (void *) &create_with_args<FixFiberSprings, Fix>, lmp, handle, reg, true);
  add("compute", "fiber/stats", "FIBERFRIC fiber assembly observables",
      (void *) &create_with_args<ComputeFiberStats, Compute>, lmp, handle, reg, true);
  add("compute", "fiber/contacts", "FIBERFRIC per-contact output",
      (void *) &create_with_args<ComputeFiberContacts, Compute>, lmp, handle, reg, true);
  add("compute", "fiber/moduli", "FIBERFRIC static moduli as linear response",
      (void *) &create_with_args<ComputeFiberModuli, Compute>, lmp, handle, reg, true);
}
