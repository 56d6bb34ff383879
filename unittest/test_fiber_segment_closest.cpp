/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   FiberGeometry::segment_closest (closest points of two segments, the
   kernel of pair fiber/hertz) against an independent brute-force minimum,
   and on the degenerate cases: parallel and nearly parallel axes,
   intersecting axes, shared endpoints, zero-length segments. Pure header
   test, no LAMMPS instance.
------------------------------------------------------------------------- */

#include "fiber_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using FiberGeometry::segment_closest;
using FiberGeometry::SegmentPair;

namespace {

using LD = long double;

/* Brute force, independent of the closed form: the squared distance
   f(s,t) = |p0 + s a - q0 - t b|^2 is convex on [0,1]^2. For fixed s the best
   t is the clamped projection (exact), and g(s) = min_t f(s,t) is convex, so
   a golden-section search on s (200 steps, long double) plus the two ends
   finds min g. Returns the distance. */
LD brute_dist(const double p0[3], const double p1[3], const double q0[3], const double q1[3],
              LD *sbest = nullptr)
{
  LD a[3], b[3], r[3];
  for (int k = 0; k < 3; k++) {
    a[k] = (LD) p1[k] - p0[k];
    b[k] = (LD) q1[k] - q0[k];
    r[k] = (LD) p0[k] - q0[k];
  }
  const LD bb = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
  auto g = [&](LD s) {
    LD w[3];
    for (int k = 0; k < 3; k++) w[k] = r[k] + s * a[k];
    LD t = 0;
    if (bb > 0) {
      t = (w[0] * b[0] + w[1] * b[1] + w[2] * b[2]) / bb;
      t = t < 0 ? 0 : (t > 1 ? 1 : t);
    }
    LD d2 = 0;
    for (int k = 0; k < 3; k++) {
      const LD e = w[k] - t * b[k];
      d2 += e * e;
    }
    return d2;
  };
  const LD phi = (std::sqrt(5.0L) - 1) / 2;
  LD lo = 0, hi = 1;
  LD x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  LD g1 = g(x1), g2 = g(x2);
  for (int it = 0; it < 200; it++) {
    if (g1 <= g2) {
      hi = x2;
      x2 = x1;
      g2 = g1;
      x1 = hi - phi * (hi - lo);
      g1 = g(x1);
    } else {
      lo = x1;
      x1 = x2;
      g1 = g2;
      x2 = lo + phi * (hi - lo);
      g2 = g(x2);
    }
  }
  LD best = std::min(g1, g2), sb = g1 <= g2 ? x1 : x2;
  if (g(0) < best) best = g(0), sb = 0;
  if (g(1) < best) best = g(1), sb = 1;
  if (sbest) *sbest = sb;
  return std::sqrt(best);
}

// the returned pair is self-consistent: finite, s,t in [0,1], |n| = 1, and
// p(s) - q(t) = dist n (to rounding of O(1) coordinates)
void expect_consistent(const SegmentPair &c, const double p0[3], const double p1[3],
                       const double q0[3], const double q1[3], const char *what)
{
  ASSERT_TRUE(std::isfinite(c.s) && std::isfinite(c.t) && std::isfinite(c.dist)) << what;
  for (int k = 0; k < 3; k++) ASSERT_TRUE(std::isfinite(c.n[k])) << what;
  EXPECT_GE(c.s, 0.0) << what;
  EXPECT_LE(c.s, 1.0) << what;
  EXPECT_GE(c.t, 0.0) << what;
  EXPECT_LE(c.t, 1.0) << what;
  EXPECT_NEAR(FiberGeometry::dot(c.n, c.n), 1.0, 1e-14) << what;
  for (int k = 0; k < 3; k++) {
    const double pk = p0[k] + c.s * (p1[k] - p0[k]);
    const double qk = q0[k] + c.t * (q1[k] - q0[k]);
    EXPECT_NEAR(pk - qk, c.dist * c.n[k], 1e-14) << what;
  }
}

double err_max = 0.0;    // largest |dist - brute| seen in RandomPairs

std::string fmt_pair(const std::array<std::array<double, 3>, 4> &p, int order)
{
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "order %d: (%.17g %.17g %.17g)-(%.17g %.17g %.17g) vs "
                "(%.17g %.17g %.17g)-(%.17g %.17g %.17g)",
                order, p[0][0], p[0][1], p[0][2], p[1][0], p[1][1], p[1][2], p[2][0], p[2][1],
                p[2][2], p[3][0], p[3][1], p[3][2]);
  return buf;
}

}    // namespace

// Random pairs in [-1,1]^3 (mostly end-point minima) and random crossings
// with an interior minimum: dist equals the brute-force minimum to 1e-12
// absolute (coordinates and lengths are O(1); the closed form is exact up
// to a few ulps away from parallel), and when both parameters are interior
// the normal is perpendicular to both axes: n = (p - q)/dist carries the
// rounding of p - q (~ 4 ulps of O(1) numbers) divided by dist, so the
// bound is 1e-14 |a| / dist (and dist > 1e-6).
TEST(FiberGeometrySegments, RandomPairsMatchBruteForce)
{
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int ninterior = 0;
  for (int trial = 0; trial < 4000; trial++) {
    double p0[3], p1[3], q0[3], q1[3];
    if (trial % 2 == 0) {
      for (int k = 0; k < 3; k++) {
        p0[k] = u(rng);
        p1[k] = u(rng);
        q0[k] = u(rng);
        q1[k] = u(rng);
      }
    } else {
      // crossing near the middles, offset h along a random direction
      double c[3], a[3], b[3], h[3];
      for (int k = 0; k < 3; k++) {
        c[k] = u(rng);
        a[k] = u(rng);
        b[k] = u(rng);
        h[k] = 0.1 * u(rng);
      }
      const double sa = 0.5 + 0.4 * u(rng), sb = 0.5 + 0.4 * u(rng);
      for (int k = 0; k < 3; k++) {
        p0[k] = c[k] - sa * a[k];
        p1[k] = c[k] + (1 - sa) * a[k];
        q0[k] = c[k] + h[k] - sb * b[k];
        q1[k] = c[k] + h[k] + (1 - sb) * b[k];
      }
    }
    const SegmentPair sp = segment_closest(p0, p1, q0, q1);
    expect_consistent(sp, p0, p1, q0, q1, "random");
    const double ref = (double) brute_dist(p0, p1, q0, q1);
    const double e = std::fabs(sp.dist - ref);
    err_max = std::max(err_max, e);
    EXPECT_LT(e, 1e-12) << "trial " << trial << " dist " << sp.dist << " brute " << ref;
    if (sp.s > 0 && sp.s < 1 && sp.t > 0 && sp.t < 1 && sp.dist > 1e-6) {
      ninterior++;
      double a[3], b[3];
      for (int k = 0; k < 3; k++) {
        a[k] = p1[k] - p0[k];
        b[k] = q1[k] - q0[k];
      }
      const double ra = std::sqrt(FiberGeometry::dot(a, a));
      const double rb = std::sqrt(FiberGeometry::dot(b, b));
      EXPECT_LT(std::fabs(FiberGeometry::dot(sp.n, a)), 1e-14 * ra * ra / sp.dist);
      EXPECT_LT(std::fabs(FiberGeometry::dot(sp.n, b)), 1e-14 * rb * rb / sp.dist);
    }
  }
  EXPECT_GT(ninterior, 500);    // the crossing cases do exercise the interior branch
  std::printf("  max |dist - brute force| = %.3g over 4000 pairs (%d interior)\n", err_max,
              ninterior);
}

// Exactly parallel segments: distance is the line distance where they
// overlap, and the contact is the end of the overlap lowest in x (then y,
// z), whichever segment comes first and whichever way it points.
TEST(FiberGeometrySegments, ParallelOverlapping)
{
  const double p0[3] = {0, 0, 0}, p1[3] = {2, 0, 0};
  const double q0[3] = {0.5, 0.3, 0}, q1[3] = {1.5, 0.3, 0};
  SegmentPair c = segment_closest(p0, p1, q0, q1);
  expect_consistent(c, p0, p1, q0, q1, "parallel");
  EXPECT_DOUBLE_EQ(c.dist, 0.3);
  EXPECT_DOUBLE_EQ(c.s, 0.25);    // p(0.25) = (0.5,0,0), below q0
  EXPECT_DOUBLE_EQ(c.t, 0.0);
  EXPECT_DOUBLE_EQ(c.n[1], -1.0);
  c = segment_closest(q1, q0, p1, p0);    // the same pair, both reversed and swapped
  EXPECT_DOUBLE_EQ(c.s, 1.0);
  EXPECT_DOUBLE_EQ(c.t, 0.75);
  // antiparallel, shifted: the overlap is x in [1, 1.5], its end x = 1
  const double r0[3] = {1.5, 0.3, 0}, r1[3] = {1.0, 0.3, 0};
  c = segment_closest(p0, p1, r0, r1);
  EXPECT_DOUBLE_EQ(c.dist, 0.3);
  EXPECT_NEAR(c.s, 0.5, 1e-15);
  EXPECT_NEAR(c.t, 1.0, 1e-15);
  // along y and along z the same rule picks the lowest y, z
  const double y0[3] = {0, 0, 0}, y1[3] = {0, 2, 0}, w0[3] = {0.3, 1.5, 0}, w1[3] = {0.3, 0.5, 0};
  c = segment_closest(y1, y0, w0, w1);
  EXPECT_NEAR(c.s, 0.75, 1e-15);    // y = 0.5
  EXPECT_NEAR(c.t, 1.0, 1e-15);
  // parallel, not overlapping along the axis: end to end
  const double e0[3] = {3, 0.4, 0}, e1[3] = {4, 0.4, 0};
  c = segment_closest(p0, p1, e0, e1);
  EXPECT_DOUBLE_EQ(c.s, 1.0);
  EXPECT_DOUBLE_EQ(c.t, 0.0);
  EXPECT_NEAR(c.dist, std::sqrt(1.0 + 0.16), 1e-15);
  // collinear and overlapping: dist 0, normal perpendicular to the axis
  const double k0[3] = {0.5, 0, 0}, k1[3] = {1.0, 0, 0};
  c = segment_closest(p0, p1, k0, k1);
  EXPECT_EQ(c.dist, 0.0);
  EXPECT_NEAR(c.n[0], 0.0, 1e-15);
  EXPECT_NEAR(FiberGeometry::dot(c.n, c.n), 1.0, 1e-15);
}

// Nearly parallel: q is p turned by an angle theta (1e-12 .. 1e-3 rad, both
// signs) about a point and offset by h (out of or in the plane of turning). Every result is finite and
// self-consistent, and dist is never below the true minimum and never above
// it by more than L sin(theta): the true minimum is at an end of the
// overlap, while below the parallel threshold (sin^2 < 1e-12) the kernel
// picks the end lowest in x, where the distance differs by at most the tilt
// over the segment length. Above theta = 1e-5 (sin^2 = 1e-10, far
// from the threshold) dist equals the true minimum to 1e-12. The largest
// jump of dist between neighbouring angles of the sweep is reported and
// bounded by 2 L theta.
TEST(FiberGeometrySegments, NearlyParallelFiniteAndContinuous)
{
  const double L = 1.0, h = 0.37;
  double maxexcess = 0.0, maxjump = 0.0, maxerr_far = 0.0;
  for (int inplane = 0; inplane <= 1; inplane++)
    for (int sign = -1; sign <= 1; sign += 2)
      for (double pivot : {0.0, 0.3, 0.5, 1.0}) {
        double prev = -1.0, prevth = 0.0;
        for (int i = 0; i <= 180; i++) {
          const double th = sign * std::pow(10.0, -12.0 + 9.0 * i / 180.0);
          const double p0[3] = {0, 0, 0}, p1[3] = {L, 0, 0};
          // offset h out of the plane of rotation, or in it (then the distance
          // varies to first order in theta along the overlap)
          const double hy = inplane ? h : 0.0, hz = inplane ? 0.0 : h;
          const double q0[3] = {pivot - pivot * std::cos(th), hy - pivot * std::sin(th), hz};
          const double q1[3] = {q0[0] + L * std::cos(th), q0[1] + L * std::sin(th), hz};
          const SegmentPair c = segment_closest(p0, p1, q0, q1);
          expect_consistent(c, p0, p1, q0, q1, "nearly parallel");
          const double ref = (double) brute_dist(p0, p1, q0, q1);
          const double excess = c.dist - ref;
          EXPECT_GT(excess, -1e-14) << th;
          EXPECT_LT(excess, L * std::fabs(std::sin(th)) + 1e-14) << th;
          maxexcess = std::max(maxexcess, excess);
          if (std::fabs(th) > 1e-5) {
            EXPECT_LT(std::fabs(excess), 1e-12) << th;
            maxerr_far = std::max(maxerr_far, std::fabs(excess));
          }
          if (prev >= 0) {
            const double jump = std::fabs(c.dist - prev);
            EXPECT_LT(jump, 2 * L * std::max(std::fabs(th), std::fabs(prevth)) + 1e-14) << th;
            maxjump = std::max(maxjump, jump);
          }
          prev = c.dist;
          prevth = th;
        }
      }
  std::printf("  nearly parallel: max dist - min = %.3g, max step jump = %.3g, "
              "max error theta > 1e-5: %.3g\n",
              maxexcess, maxjump, maxerr_far);
}

// The joint rule asks for one segment pair in several orders and directions
// (from the pair, and from each joint at its ends as (arm, joint) against
// the other segment), and must get the same points: a tie or a tolerance
// that rounding decides one way in one order and the other way in another
// counts the contact twice or not at all. The first pair is two segments of
// nearly parallel fibers (sin = 5e-7, the ends of their overlap 2.5e-14
// apart in distance) from a relaxed packing, where the old code picked one
// end asked as (2->3, 7->8) and the other as (3->2, 7->8), and the energy
// dropped by a whole contact (7.4e-8) under a displacement of 1e-13; then
// random nearly parallel and crossing pairs. All 8 orders must give the
// same parameters bitwise at the ends (0 or 1) and within 1e-12 inside.
TEST(FiberGeometrySegments, SameResultInEveryOrder)
{
  std::vector<std::array<std::array<double, 3>, 4>> pairs = {
      {{{-1.6096642874976812, 2.0998383680848693, 6.42392778379382},
        {-4.9162231221267669, 1.8292577860328194, 9.8233328483818791},
        {-2.0066433064480744, 2.3450418931591237, 5.4336528100273025},
        {-5.3132024212887767, 2.0744590540028689, 8.8330574307607446}}}};
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 2000; n++) {
    const double tilt = std::pow(10.0, -14.0 + 14.0 * std::fabs(u(rng)));
    std::array<std::array<double, 3>, 4> p;
    for (int d = 0; d < 3; d++) {
      p[0][d] = u(rng);
      p[1][d] = p[0][d] + (d == 0 ? 1.0 : 0.0);
      p[2][d] = p[0][d] + 0.5 * u(rng) + (d == 1 ? 0.4 : 0.0);
      p[3][d] = p[2][d] + (d == 0 ? 1.0 : tilt * u(rng));
    }
    pairs.push_back(p);
  }
  int ends = 0;
  for (const auto &p : pairs) {
    const SegmentPair c = segment_closest(p[0].data(), p[1].data(), p[2].data(), p[3].data());
    for (const double v : {c.s, c.t}) ends += (v == 0.0 || v == 1.0);
    for (int order = 1; order < 8; order++) {
      const bool rp = order & 1, rq = order & 2, sw = order & 4;
      const double *a0 = p[rp ? 1 : 0].data(), *a1 = p[rp ? 0 : 1].data();
      const double *b0 = p[rq ? 3 : 2].data(), *b1 = p[rq ? 2 : 3].data();
      const SegmentPair k = sw ? segment_closest(b0, b1, a0, a1) : segment_closest(a0, a1, b0, b1);
      double s = sw ? k.t : k.s, t = sw ? k.s : k.t;
      if (rp) s = 1.0 - s;
      if (rq) t = 1.0 - t;
      const std::string what = fmt_pair(p, order);
      if (c.s == 0.0 || c.s == 1.0) EXPECT_EQ(s, c.s) << what;
      if (c.t == 0.0 || c.t == 1.0) EXPECT_EQ(t, c.t) << what;
      EXPECT_NEAR(s, c.s, 1e-12) << what;
      EXPECT_NEAR(t, c.t, 1e-12) << what;
      EXPECT_EQ(k.dist, c.dist) << what;
    }
  }
  EXPECT_GT(ends, 1000);    // most nearly parallel pairs have their points at ends
}

// Intersecting axes at exactly representable points: dist = 0 and the normal
// is the unit common perpendicular a x b.
TEST(FiberGeometrySegments, IntersectingAxesNormal)
{
  const double p0[3] = {-1, 0, 0}, p1[3] = {1, 0, 0};
  const double q0[3] = {0, -1, 0}, q1[3] = {0, 1, 0};
  SegmentPair c = segment_closest(p0, p1, q0, q1);
  EXPECT_EQ(c.dist, 0.0);
  EXPECT_EQ(c.s, 0.5);
  EXPECT_EQ(c.t, 0.5);
  EXPECT_NEAR(std::fabs(c.n[2]), 1.0, 1e-15);
  // at 30 degrees, crossing at p(0.25)
  const double r0[3] = {-0.5, 0, 0}, r1[3] = {-0.5 + 0.75 * std::sqrt(3.0) * 2, 1.5, 0};
  c = segment_closest(p0, p1, r0, r1);
  EXPECT_LT(c.dist, 1e-15);
  EXPECT_NEAR(c.s, 0.25, 1e-15);
  if (c.dist == 0.0) EXPECT_NEAR(std::fabs(c.n[2]), 1.0, 1e-15);
}

// Intersecting axes at generic (rounded) positions: dist is at rounding level
// and the normal must still be perpendicular to both axes (the consistent
// choice of MODEL.md). Checked on random crossings through a random point.
// (Before the kernel took a x b there, 984 of 1000 normals were rounding
// noise, some along the axes.)
TEST(FiberGeometrySegments, IntersectingAxesGenericNormal)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int bad = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 1000; trial++) {
    double c[3], a[3], b[3], p0[3], p1[3], q0[3], q1[3];
    for (int k = 0; k < 3; k++) {
      c[k] = u(rng);
      a[k] = u(rng);
      b[k] = u(rng);
    }
    const double sa = 0.5 + 0.4 * u(rng), sb = 0.5 + 0.4 * u(rng);
    for (int k = 0; k < 3; k++) {
      p0[k] = c[k] - sa * a[k];
      p1[k] = c[k] + (1 - sa) * a[k];
      q0[k] = c[k] - sb * b[k];
      q1[k] = c[k] + (1 - sb) * b[k];
    }
    const SegmentPair sp = segment_closest(p0, p1, q0, q1);
    expect_consistent(sp, p0, p1, q0, q1, "intersecting");
    EXPECT_LT(sp.dist, 1e-14);
    double ah[3], bh[3];
    const double ra = std::sqrt(FiberGeometry::dot(a, a)), rb = std::sqrt(FiberGeometry::dot(b, b));
    for (int k = 0; k < 3; k++) {
      ah[k] = a[k] / ra;
      bh[k] = b[k] / rb;
    }
    const double off =
        std::max(std::fabs(FiberGeometry::dot(sp.n, ah)), std::fabs(FiberGeometry::dot(sp.n, bh)));
    worst = std::max(worst, off);
    if (off > 1e-6) bad++;
  }
  std::printf("  generic intersecting axes: %d of 1000 normals off the common perpendicular "
              "(worst |n.a| = %.3g)\n",
              bad, worst);
  EXPECT_EQ(bad, 0);
}

// Shared (coinciding) endpoints: dist 0 at the shared node, parameters
// exactly at the ends, normal perpendicular to both segments; and touching
// end-to-middle (T configuration).
TEST(FiberGeometrySegments, CoincidingEndpoints)
{
  const double p0[3] = {0.1, 0.2, 0.3}, p1[3] = {1.1, 0.7, -0.2};
  const double q1[3] = {0.4, 1.9, 0.8};
  SegmentPair c = segment_closest(p0, p1, p1, q1);
  expect_consistent(c, p0, p1, p1, q1, "shared end");
  EXPECT_EQ(c.dist, 0.0);
  EXPECT_EQ(c.s, 1.0);
  EXPECT_EQ(c.t, 0.0);
  double a[3], b[3];
  for (int k = 0; k < 3; k++) {
    a[k] = p1[k] - p0[k];
    b[k] = q1[k] - p1[k];
  }
  EXPECT_NEAR(FiberGeometry::dot(c.n, a), 0.0, 1e-15);
  EXPECT_NEAR(FiberGeometry::dot(c.n, b), 0.0, 1e-15);
  // same node, segment reversed
  c = segment_closest(p1, p0, q1, p1);
  EXPECT_EQ(c.dist, 0.0);
  EXPECT_EQ(c.s, 0.0);
  EXPECT_EQ(c.t, 1.0);
  // both endpoints shared (the same segment twice, and reversed)
  c = segment_closest(p0, p1, p0, p1);
  EXPECT_EQ(c.dist, 0.0);
  EXPECT_TRUE(std::isfinite(c.n[0]) && std::isfinite(c.n[1]) && std::isfinite(c.n[2]));
  EXPECT_NEAR(FiberGeometry::dot(c.n, a), 0.0, 1e-15);
  c = segment_closest(p0, p1, p1, p0);
  EXPECT_EQ(c.dist, 0.0);
  EXPECT_NEAR(FiberGeometry::dot(c.n, a), 0.0, 1e-15);
  // T: end of q 0.25 above the middle of p
  const double t0[3] = {0, 0.25, 0}, t1[3] = {0, 1.25, 0};
  const double m0[3] = {-1, 0, 0}, m1[3] = {1, 0, 0};
  c = segment_closest(m0, m1, t0, t1);
  EXPECT_EQ(c.s, 0.5);
  EXPECT_EQ(c.t, 0.0);
  EXPECT_DOUBLE_EQ(c.dist, 0.25);
  EXPECT_DOUBLE_EQ(c.n[1], -1.0);
}

// Zero-length segments (points) and very short ones: point-point and
// point-segment distances, finite normals, continuity as a segment shrinks
// to a point (length 1e-150 .. 1e-3: exact to 1e-14; below 1e-154 the
// squared length is a subnormal number and the parameters lose digits, so
// from 1e-160 to 1e-300 only finiteness and 1e-10 accuracy are required).
TEST(FiberGeometrySegments, ZeroAndShortSegments)
{
  const double p0[3] = {-1, 0, 0}, p1[3] = {1, 0, 0};
  const double x[3] = {0.3, 0.4, 0.0}, y[3] = {2.0, 0.0, 0.0};
  SegmentPair c = segment_closest(p0, p1, x, x);
  expect_consistent(c, p0, p1, x, x, "point q");
  EXPECT_DOUBLE_EQ(c.dist, 0.4);
  EXPECT_DOUBLE_EQ(c.s, 0.65);
  c = segment_closest(x, x, p0, p1);
  expect_consistent(c, x, x, p0, p1, "point p");
  EXPECT_DOUBLE_EQ(c.dist, 0.4);
  EXPECT_DOUBLE_EQ(c.t, 0.65);
  EXPECT_DOUBLE_EQ(c.n[1], 1.0);
  c = segment_closest(x, x, y, y);
  expect_consistent(c, x, x, y, y, "two points");
  EXPECT_DOUBLE_EQ(c.dist, std::sqrt(1.7 * 1.7 + 0.16));
  // a point on the segment, and the same point twice: dist 0, unit normal
  const double z[3] = {0.5, 0, 0};
  c = segment_closest(p0, p1, z, z);
  EXPECT_EQ(c.dist, 0.0);
  EXPECT_NEAR(FiberGeometry::dot(c.n, c.n), 1.0, 1e-15);
  EXPECT_NEAR(c.n[0], 0.0, 1e-15);
  c = segment_closest(z, z, z, z);
  EXPECT_EQ(c.dist, 0.0);
  EXPECT_NEAR(FiberGeometry::dot(c.n, c.n), 1.0, 1e-15);
  // q shrinking to the point x along a random direction: dist -> 0.4 continuously
  for (int e = -300; e <= -3; e += 3) {
    const double tol = e >= -150 ? 1e-14 : 1e-10;
    const double len = std::pow(10.0, e);
    const double q0[3] = {x[0], x[1], x[2]};
    const double q1[3] = {x[0] + 0.6 * len, x[1] + 0.0 * len, x[2] + 0.8 * len};
    c = segment_closest(p0, p1, q0, q1);
    expect_consistent(c, p0, p1, q0, q1, "short");
    EXPECT_NEAR(c.dist, (double) brute_dist(p0, p1, q0, q1), tol) << len;
    EXPECT_NEAR(c.dist, 0.4, 2 * len + tol) << len;
  }
}
