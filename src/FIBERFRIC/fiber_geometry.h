/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   Geometry kernels of the fiber model as pure functions on plain arrays,
   with no LAMMPS types, so that they can be unit-tested on their own.
------------------------------------------------------------------------- */

#ifndef LMP_FIBER_GEOMETRY_H
#define LMP_FIBER_GEOMETRY_H

#include <cmath>
#include <limits>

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
   direction is undefined and the gradients are set to zero. A zero-length
   segment has no direction: the result is -1 with zero gradients. */
inline double bend_angle(const double a[3], const double b[3], double ga[3], double gb[3])
{
  const double ra = std::sqrt(dot(a, a));
  const double rb = std::sqrt(dot(b, b));
  if (ra == 0.0 || rb == 0.0) {
    for (int d = 0; d < 3; d++) ga[d] = gb[d] = 0.0;
    return -1.0;
  }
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
    double axis[3] = {0.0, 0.0, 0.0};
    axis[k] = 1.0;
    cross(u, axis, n);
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

/* The closest point of nearly parallel axes is ill-conditioned: a rounding
   error eps of the inputs moves it by about eps |r| / sin^2 along the axes
   (below the parallel threshold, the tilt moves the partner point by
   sin |r|). Parameters within that error (times this safety factor) of an
   end are snapped to it as well, so that two segments meeting at a joint
   never both see the point on their own side of it. */
constexpr double SNAP_SAFETY = 16.0;
/* Above sin^2 = LAZY_SIN2 the snapping error stays below 1e-7 < NEAR_END
   for pairs with |r| + |a| + |b| up to 25 times either segment's length
   (every pair near contact of segments of similar length), so parameters
   farther than NEAR_END from both ends need no error estimate. */
constexpr double LAZY_SIN2 = 1.0e-6;
constexpr double NEAR_END = 1.0e-4;

/* Parallel segments have a line of closest points, which ends where one of
   them ends. Of its two ends the nearer is taken (the limit of a tilt in the
   plane of the axes); where rounding cannot tell their distances apart
   (within PARALLEL_TIE eps of the size of the pair), the end lowest in x,
   then y, then z, which is the limit of the distance tilted by a vanishing
   linear function of position. Either way every pair of segments of two
   parallel polylines picks its point as one nearly parallel configuration
   would, and the joint rule sees one contact. */
constexpr double PARALLEL_TIE = 8.0;

// a points towards smaller (x, then y, then z); false for a = 0
inline bool leads_back(const double a[3])
{
  return a[0] != 0.0 ? a[0] < 0.0 : (a[1] != 0.0 ? a[1] < 0.0 : a[2] < 0.0);
}

// two segments p0 + s a and q0 + t b, r = p0 - q0
struct SegmentAxes {
  double a[3], b[3], r[3];
  double aa, bb, ab, ar, br;

  // the partner t of s, and s again where t had to be clamped to the segment
  void partner(double &s, double &t) const
  {
    t = (ab * s + br) / bb;
    if (t < 0.0) {
      t = 0.0;
      s = clamp01(-ar / aa);
    } else if (t > 1.0) {
      t = 1.0;
      s = clamp01((ab - ar) / aa);
    }
  }
  double gap(double s, double t) const
  {
    double g2 = 0.0;
    for (int k = 0; k < 3; k++) {
      const double g = r[k] + s * a[k] - t * b[k];
      g2 += g * g;
    }
    return std::sqrt(g2);
  }
  // closest points of parallel segments (see PARALLEL_TIE), size: |r| + |a| + |b|;
  // a points forward (segment_closest), so s = 0 is the end lowest in x
  void parallel_end(double size, double &s, double &t) const
  {
    double s0 = 0.0, t0, s1 = 1.0, t1;
    partner(s0, t0);
    partner(s1, t1);
    const double g0 = gap(s0, t0), g1 = gap(s1, t1);
    const bool first = g0 < g1 ||
        std::fabs(g0 - g1) <= PARALLEL_TIE * std::numeric_limits<double>::epsilon() * size;
    s = first ? s0 : s1;
    t = first ? t0 : t1;
  }
};

/* Below this distance, relative to the segment lengths, the axes count as
   meeting and the normal of an interior contact is taken along a x b. */
constexpr double MEET_DIST = 1.0e-8;

inline double snap_end(double x, double tol = END_SNAP)
{
  return x < tol ? 0.0 : (x > 1.0 - tol ? 1.0 : x);
}

// u before v in x, then y, then z
inline bool lex_less(const double u[3], const double v[3])
{
  return u[0] != v[0] ? u[0] < v[0] : (u[1] != v[1] ? u[1] < v[1] : u[2] < v[2]);
}

// segment_closest of the pair in the order it chooses (both pointing forward)
inline SegmentPair segment_closest_oriented(const double p0[3], const double p1[3],
                                            const double q0[3], const double q1[3])
{
  SegmentAxes ax;
  double *a = ax.a, *b = ax.b, *r = ax.r;
  for (int k = 0; k < 3; k++) {
    a[k] = p1[k] - p0[k];
    b[k] = q1[k] - q0[k];
    r[k] = p0[k] - q0[k];
  }
  const double aa = ax.aa = dot(a, a), bb = ax.bb = dot(b, b);
  ax.ab = dot(a, b);
  const double ar = ax.ar = dot(a, r), br = ax.br = dot(b, r);
  const double denom = aa * bb - ax.ab * ax.ab;    // |a x b|^2
  const bool parallel = !(denom > PARALLEL_SIN2 * aa * bb);
  double s = 0.0, t = 0.0, tol_s = END_SNAP, tol_t = END_SNAP;
  if (aa <= 0.0 && bb <= 0.0) {
    s = t = 0.0;
  } else if (aa <= 0.0) {
    t = clamp01(br / bb);
  } else if (bb <= 0.0) {
    s = clamp01(-ar / aa);
  } else {
    double err = 0.0;    // how far the closest points may be off along the axes
    if (!parallel) {
      s = clamp01((ax.ab * br - ar * bb) / denom);
      ax.partner(s, t);
      // the error matters only next to an end, or where the axes are so
      // nearly parallel that it may reach NEAR_END (the common case skips it)
      if (denom < LAZY_SIN2 * aa * bb || s < NEAR_END || s > 1.0 - NEAR_END || t < NEAR_END ||
          t > 1.0 - NEAR_END)
        err = SNAP_SAFETY * std::numeric_limits<double>::epsilon() *
            (std::sqrt(dot(r, r)) + std::sqrt(aa) + std::sqrt(bb)) * aa * bb / denom;
    } else {
      const double size = std::sqrt(dot(r, r)) + std::sqrt(aa) + std::sqrt(bb);
      ax.parallel_end(size, s, t);
      // the partner point is a foot of a perpendicular, moved by the tilt
      err = 2.0 * std::sqrt(std::fmax(denom, 0.0) / (aa * bb)) * size;
    }
    if (err > 0.0) {
      tol_s += err / std::sqrt(aa);
      tol_t += err / std::sqrt(bb);
    }
  }

  SegmentPair c;
  c.s = s = snap_end(s, tol_s);
  c.t = t = snap_end(t, tol_t);
  // two ends: their own difference, exactly zero for a shared node
  const double *pe = (s == 0.0) ? p0 : (s == 1.0 ? p1 : nullptr);
  const double *qe = (t == 0.0) ? q0 : (t == 1.0 ? q1 : nullptr);
  double d2 = 0.0;
  for (int k = 0; k < 3; k++) {
    c.n[k] = (pe && qe) ? pe[k] - qe[k] : r[k] + s * a[k] - t * b[k];
    d2 += c.n[k] * c.n[k];
  }
  c.dist = std::sqrt(d2);
  const double tiny = MEET_DIST * (std::sqrt(aa) + std::sqrt(bb));
  if (c.dist < tiny && s > 0.0 && s < 1.0 && t > 0.0 && t < 1.0 && !parallel) {
    // inside both segments p - q lies along a x b: where the axes (nearly)
    // meet, p - q is rounding noise but that direction is exact
    double axb[3];
    cross(a, b, axb);
    const double sign = dot(c.n, axb) < 0.0 ? -1.0 : 1.0;
    const double inv = sign / std::sqrt(dot(axb, axb));
    for (int k = 0; k < 3; k++) c.n[k] = axb[k] * inv;
  } else if (c.dist > 0.0) {
    for (int k = 0; k < 3; k++) c.n[k] /= c.dist;
  } else {
    perpendicular(a, b, c.n);
  }
  return c;
}

/* Closest points of segments [p0,p1] and [q0,q1]. Robust for parallel,
   intersecting and zero-length segments; parameters at an end are exactly 0
   or 1. Parallel segments get an end of their line of closest points (the
   nearly parallel limit, PARALLEL_TIE). Where
   the axes meet inside both segments the normal is along a x b; where an end
   touches the other axis exactly, any direction perpendicular to the axes.
   Computed with both segments pointing forward (not leads_back) and the one
   whose nodes come first (lex_less) first, so that a pair gives the same
   points whichever way it is asked: the joint rule asks for a segment pair
   from either of its joints and from the pair itself, and tolerances and
   ties that rounding decides differently in another order would count its
   contact twice or not at all. */
inline SegmentPair segment_closest(const double p0[3], const double p1[3], const double q0[3],
                                   const double q1[3])
{
  double a[3], b[3];
  for (int k = 0; k < 3; k++) {
    a[k] = p1[k] - p0[k];
    b[k] = q1[k] - q0[k];
  }
  const bool flip_p = leads_back(a), flip_q = leads_back(b);
  const double *P0 = flip_p ? p1 : p0, *P1 = flip_p ? p0 : p1;
  const double *Q0 = flip_q ? q1 : q0, *Q1 = flip_q ? q0 : q1;
  const bool swap = lex_less(Q0, P0) || (!lex_less(P0, Q0) && lex_less(Q1, P1));
  const SegmentPair k = swap ? segment_closest_oriented(Q0, Q1, P0, P1)
                             : segment_closest_oriented(P0, P1, Q0, Q1);
  SegmentPair c;
  const double s = swap ? k.t : k.s, t = swap ? k.s : k.t;
  c.s = flip_p ? 1.0 - s : s;
  c.t = flip_q ? 1.0 - t : t;
  c.dist = k.dist;
  for (int d = 0; d < 3; d++) c.n[d] = swap ? -k.n[d] : k.n[d];
  return c;
}

}    // namespace FiberGeometry

#endif
