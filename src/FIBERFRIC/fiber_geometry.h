/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   Geometry kernels of the fiber model as pure functions on plain arrays,
   with no LAMMPS types, so that they can be unit-tested on their own.
------------------------------------------------------------------------- */

#ifndef LMP_FIBER_GEOMETRY_H
#define LMP_FIBER_GEOMETRY_H

#include <cmath>

namespace FiberGeometry {

inline double dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline void cross(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/* Bend angle theta in [0, pi] between the directions a and b of two
   consecutive segments, and the gradients ga, gb of theta^2/2 with respect to
   a and b. theta comes from atan2(|a x b|, a.b), accurate at every angle; the
   gradients use theta/sin(theta) by its series near 0, so they are smooth
   through the straight configuration. At theta = pi exactly the bending
   direction is undefined and the gradients are set to zero. */
inline double bend_angle(const double a[3], const double b[3], double ga[3], double gb[3])
{
  const double ra = std::sqrt(dot(a, a));
  const double rb = std::sqrt(dot(b, b));
  double ah[3], bh[3], axb[3];
  for (int d = 0; d < 3; d++) {
    ah[d] = a[d] / ra;
    bh[d] = b[d] / rb;
  }
  cross(ah, bh, axb);
  const double s = std::sqrt(dot(axb, axb));
  const double c = dot(ah, bh);
  const double theta = std::atan2(s, c);

  double ratio;    // theta / sin(theta)
  const double t2 = theta * theta;
  if (theta < 1.0e-3)
    ratio = 1.0 + t2 / 6.0 + 7.0 * t2 * t2 / 360.0;
  else if (s > 0.0)
    ratio = theta / s;
  else
    ratio = 0.0;

  for (int d = 0; d < 3; d++) {
    ga[d] = ratio * (ah[d] * c - bh[d]) / ra;
    gb[d] = ratio * (bh[d] * c - ah[d]) / rb;
  }
  return theta;
}

}    // namespace FiberGeometry

#endif
