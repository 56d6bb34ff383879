/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// The LAMMPS release being built against, and the API forms it has.
// FIBERFRIC_LAMMPS_VERSION (YYYYMMDD) is read from the tree's version.h by
// CMake or by Install.sh into fiber_lammps_version.h: no LAMMPS release
// defines a version number a compiler can test. Supported: 29 Sep 2021 and
// later; tested: 29 Sep 2021 and 4 Feb 2025.

#ifndef LMP_FIBER_VERSION_H
#define LMP_FIBER_VERSION_H

#include "fiber_lammps_version.h"

#if FIBERFRIC_LAMMPS_VERSION < 20210929
#error "FIBERFRIC needs LAMMPS 29 Sep 2021 or later"
#endif

// releases that changed the API used here: the comm and neighbor request
// refactor (24 Mar 2022) and fixes and computes by ID (in 15 Sep 2022)
#define FIBERFRIC_COMM_BY_CLASS (FIBERFRIC_LAMMPS_VERSION >= 20220324)
#define FIBERFRIC_ADD_REQUEST (FIBERFRIC_LAMMPS_VERSION >= 20220324)
#define FIBERFRIC_FIX_BY_ID (FIBERFRIC_LAMMPS_VERSION >= 20220915)
// Modify::add_fix takes fix DUMMY (a style's placeholder) before the
// simulation box exists: in 4 Feb 2025, not in 29 Sep 2021 (the release
// between them that added it is not pinned down; before 4 Feb 2025 the
// placeholder is made once the box exists, which works on every release)
#define FIBERFRIC_DUMMY_BEFORE_BOX (FIBERFRIC_LAMMPS_VERSION >= 20250204)

#endif
