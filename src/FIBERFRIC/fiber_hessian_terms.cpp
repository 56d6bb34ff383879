/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#include "fiber_hessian_terms.h"

#include "angle.h"
#include "atom.h"
#include "bond.h"
#include "error.h"
#include "force.h"
#include "pair.h"

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   the force styles of lmp, each with its Hessian: an error, naming the
   command who needs them, for a style without one, for dihedral, improper
   and kspace styles, and for atom IDs other than 1 to N (H is indexed by
   them)
------------------------------------------------------------------------- */

std::vector<FiberHessianTerms *> FiberHessianTerms::of(LAMMPS *lmp, const char *who)
{
  Force *force = lmp->force;
  std::vector<FiberHessianTerms *> terms;
  const auto need = [&](FiberHessianTerms *t, const void *style, const char *kind,
                        const char *name) {
    if (!style) return;
    if (!t)
      lmp->error->all(FLERR,
                      "{} needs the Hessian of every force style: {} style {} has none "
                      "(allowed: bond fiber/stretch, angle fiber/bend, pair fiber/hertz)",
                      who, kind, name);
    terms.push_back(t);
  };
  need(dynamic_cast<FiberHessianTerms *>(force->bond), force->bond, "bond", force->bond_style);
  need(dynamic_cast<FiberHessianTerms *>(force->angle), force->angle, "angle", force->angle_style);
  need(dynamic_cast<FiberHessianTerms *>(force->pair), force->pair, "pair", force->pair_style);
  if (force->dihedral || force->improper || force->kspace)
    lmp->error->all(FLERR, "{} supports no dihedral, improper or kspace style", who);
  if (lmp->atom->natoms != lmp->atom->map_tag_max)
    lmp->error->all(FLERR, "{} needs atom IDs 1 to N (reset_atoms id)", who);
  return terms;
}
