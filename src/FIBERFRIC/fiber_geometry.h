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

/* A unit vector perpendicular to a and b: along a x b, or, when a and b are
   parallel (or zero), perpendicular to whichever is not zero. */
inline void perpendicular(const double a[3], const double b[3], double n[3])
{
  cross(a, b, n);
  double nn = dot(n, n);
  if (nn <= 0.0) {
    const double *u = dot(a, a) > 0.0 ? a : b;
    // cross u with the coordinate axis it is least aligned with
    const int k = (std::fabs(u[0]) <= std::fabs(u[1]) && std::fabs(u[0]) <= std::fabs(u[2]))
        ? 0
        : (std::fabs(u[1]) <= std::fabs(u[2]) ? 1 : 2);
    double e[3] = {0.0, 0.0, 0.0};
    e[k] = 1.0;
    cross(u, e, n);
    nn = dot(n, n);
    if (nn <= 0.0) {    // both zero: any direction
      n[0] = 0.0;
      n[1] = 0.0;
      n[2] = 1.0;
      return;
    }
  }
  const double inv = 1.0 / std::sqrt(nn);
  for (int k = 0; k < 3; k++) n[k] *= inv;
}

inline double clamp01(double x)
{
  return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
}

// Closest points p0 + s (p1 - p0) and q0 + t (q1 - q0) of two segments.
struct SegmentPair {
  double s, t;
  double dist;    // distance between the closest points
  double n[3];    // unit vector from the point on q to the point on p
};

/* Below this sin^2 of the angle between the axes the segments count as
   parallel: the closed-form parameters lose all accuracy there. */
constexpr double PARALLEL_SIN2 = 1.0e-12;

/* Parameters this close to 0 or 1 are snapped to the segment's end, so that a
   point on a joint is seen at the joint by both segments that share it. */
constexpr double END_SNAP = 1.0e-12;

inline double snap_end(double x)
{
  return x < END_SNAP ? 0.0 : (x > 1.0 - END_SNAP ? 1.0 : x);
}

/* Closest points of segments [p0,p1] and [q0,q1]. Robust for parallel,
   intersecting and zero-length segments; parameters at an end are exactly 0
   or 1. Parallel segments get the point of p nearest the middle of q. Where the axes meet (dist = 0) the normal is the common perpendicular
   a x b, or for collinear axes any direction perpendicular to them. */
inline SegmentPair segment_closest(const double p0[3], const double p1[3], const double q0[3],
                                   const double q1[3])
{
  double a[3], b[3], r[3];
  for (int k = 0; k < 3; k++) {
    a[k] = p1[k] - p0[k];
    b[k] = q1[k] - q0[k];
    r[k] = p0[k] - q0[k];
  }
  const double aa = dot(a, a), bb = dot(b, b), ab = dot(a, b);
  const double ar = dot(a, r), br = dot(b, r);
  double s = 0.0, t = 0.0;
  if (aa <= 0.0 && bb <= 0.0) {
    s = t = 0.0;
  } else if (aa <= 0.0) {
    t = clamp01(br / bb);
  } else if (bb <= 0.0) {
    s = clamp01(-ar / aa);
  } else {
    const double denom = aa * bb - ab * ab;
    if (denom > PARALLEL_SIN2 * aa * bb) {
      s = clamp01((ab * br - ar * bb) / denom);
    } else {
      // parallel: the point of p nearest the middle of q, so that a contact
      // slid along a straight polyline passes from segment to segment at the
      // joint instead of being found on both
      s = clamp01((0.5 * ab - ar) / aa);
    }
    t = (ab * s + br) / bb;
    if (t < 0.0) {
      t = 0.0;
      s = clamp01(-ar / aa);
    } else if (t > 1.0) {
      t = 1.0;
      s = clamp01((ab - ar) / aa);
    }
  }

  SegmentPair c;
  c.s = s = snap_end(s);
  c.t = t = snap_end(t);
  double d2 = 0.0;
  for (int k = 0; k < 3; k++) {
    c.n[k] = r[k] + s * a[k] - t * b[k];
    d2 += c.n[k] * c.n[k];
  }
  c.dist = std::sqrt(d2);
  if (c.dist > 0.0) {
    for (int k = 0; k < 3; k++) c.n[k] /= c.dist;
  } else {
    perpendicular(a, b, c.n);
  }
  return c;
}

}    // namespace FiberGeometry

#endif
