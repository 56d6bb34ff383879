/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// LAMMPS defines LAMMPS_VERSION_NUMBER in lammps.h since 2022; the oldest
// release FIBERFRIC supports (29 Sep 2021) predates it.

#ifndef LMP_FIBER_VERSION_H
#define LMP_FIBER_VERSION_H

#include "lammps.h"

#ifndef LAMMPS_VERSION_NUMBER
#define LAMMPS_VERSION_NUMBER 20210929
#endif

#endif
