/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   FiberGeometry::bend_angle on its own: the angle between consecutive
   segment directions and the gradients of theta^2/2, checked against exact
   values and central finite differences, at theta = 0, 1e-8, generic
   angles and near pi.
------------------------------------------------------------------------- */

#include "fiber_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using FiberGeometry::bend_angle;

namespace {

// a = la (1,0,0); b = lb (cos t, sin t cos p, sin t sin p): bend angle t
void make_pair(double t, double p, double la, double lb, double a[3], double b[3])
{
  a[0] = la;
  a[1] = a[2] = 0.0;
  b[0] = lb * std::cos(t);
  b[1] = lb * std::sin(t) * std::cos(p);
  b[2] = lb * std::sin(t) * std::sin(p);
}

double half_theta2(const double a[3], const double b[3])
{
  double ga[3], gb[3];
  const double t = bend_angle(a, b, ga, gb);
  return 0.5 * t * t;
}

// max over the 6 components |analytic - central FD| of d(theta^2/2)/d(a,b)
double fd_error(const double a[3], const double b[3], double h)
{
  double ga[3], gb[3];
  bend_angle(a, b, ga, gb);
  double err = 0.0;
  for (int which = 0; which < 2; which++)
    for (int d = 0; d < 3; d++) {
      double ap[3] = {a[0], a[1], a[2]}, bp[3] = {b[0], b[1], b[2]};
      double am[3] = {a[0], a[1], a[2]}, bm[3] = {b[0], b[1], b[2]};
      if (which == 0) {
        ap[d] += h;
        am[d] -= h;
      } else {
        bp[d] += h;
        bm[d] -= h;
      }
      const double fd = (half_theta2(ap, bp) - half_theta2(am, bm)) / (2.0 * h);
      const double an = which == 0 ? ga[d] : gb[d];
      err = std::max(err, std::fabs(fd - an));
    }
  return err;
}

}    // namespace

// The angle itself, exact in double precision across [0, pi]: atan2 keeps
// full relative accuracy at 1e-8 (acos(a.b) would give 0 or 1.5e-8 there).
TEST(FiberGeometry, BendAngleValue)
{
  double a[3], b[3], ga[3], gb[3];
  const double angles[] = {0.0, 1e-12,    1e-8, 1e-4,        0.3,
                           1.0, M_PI / 2, 2.5,  M_PI - 1e-3, M_PI - 1e-8};
  for (double t : angles) {
    make_pair(t, 0.7, 1.3, 0.8, a, b);
    const double theta = bend_angle(a, b, ga, gb);
    // relative 1e-14 at small t (t itself is representable, no cancellation);
    // absolute 1e-15 near pi (rounding of the inputs)
    EXPECT_NEAR(theta, t, 1e-14 * t + 1e-15) << "t = " << t;
  }
  // straight: exactly 0 with zero gradients; exactly folded: pi, finite gradients
  make_pair(0.0, 0.0, 1.0, 2.0, a, b);
  EXPECT_EQ(bend_angle(a, b, ga, gb), 0.0);
  for (int d = 0; d < 3; d++) {
    EXPECT_EQ(ga[d], 0.0);
    EXPECT_EQ(gb[d], 0.0);
  }
  const double fa[3] = {1, 0, 0}, fb[3] = {-1, 0, 0};
  EXPECT_DOUBLE_EQ(bend_angle(fa, fb, ga, gb), M_PI);
  for (int d = 0; d < 3; d++) { EXPECT_TRUE(std::isfinite(ga[d]) && std::isfinite(gb[d])); }
  // independent of segment lengths and invariant under rotation
  make_pair(0.9, 1.1, 1.0, 1.0, a, b);
  const double t1 = bend_angle(a, b, ga, gb);
  make_pair(0.9, 2.0, 7.0, 0.01, a, b);
  EXPECT_NEAR(bend_angle(a, b, ga, gb), t1, 1e-15);
}

// Closed-form gradient magnitude: |d(theta^2/2)/da| = theta/|a|, and each
// gradient is perpendicular to its own segment (scaling a segment does not
// change theta).
TEST(FiberGeometry, GradientExactProperties)
{
  double a[3], b[3], ga[3], gb[3];
  const double angles[] = {1e-8, 1e-5, 0.3, 2.0, M_PI - 1e-3, M_PI - 1e-6};
  for (double t : angles) {
    make_pair(t, 0.4, 1.7, 0.6, a, b);
    const double theta = bend_angle(a, b, ga, gb);
    const double na = std::sqrt(FiberGeometry::dot(ga, ga));
    const double nb = std::sqrt(FiberGeometry::dot(gb, gb));
    // relative 1e-9: near pi, c*ah - bh cancels to |.| = sin t ~ 1e-6, losing
    // ~1e-16/1e-6 = 1e-10 relative accuracy
    EXPECT_NEAR(na, theta / 1.7, 1e-9 * theta / 1.7) << "t = " << t;
    EXPECT_NEAR(nb, theta / 0.6, 1e-9 * theta / 0.6) << "t = " << t;
    // parallel part: rounding of the unit vectors (~1e-16) is amplified by
    // theta/sin(theta) near pi, and c = 1 - t^2/2 rounds to 1 below 1e-8
    const double tol = 1e-15 * (1.0 + theta / std::sin(theta)) + 1e-15;
    EXPECT_NEAR(FiberGeometry::dot(ga, a), 0.0, tol);
    EXPECT_NEAR(FiberGeometry::dot(gb, b), 0.0, tol);
  }
}

// Gradients vs central finite differences of theta^2/2 with step h = 1e-6.
// theta^2/2 is smooth at theta = 0, so the FD truncation error is
// h^2 f'''/6 ~ 1e-12 and the rounding error eps*f/h <= 1e-16*5/1e-6 = 5e-10:
// tolerance 1e-8 absolute (gradients are O(1)). Near pi, theta^2/2 has a cone
// point at pi: at distance delta = 1e-3 from it, f''' ~ pi/delta^2 ~ 3e6 so
// the truncation error is ~ 1e-12*3e6/6 = 5e-7: tolerance 2e-6 there.
TEST(FiberGeometry, GradientFiniteDifferences)
{
  double a[3], b[3];
  struct Case {
    double t, tol;
  } cases[] = {{0.0, 1e-8}, {1e-8, 1e-8}, {1e-4, 1e-8}, {1e-3, 1e-8},
               {0.5, 1e-8}, {1.5, 1e-8},  {2.8, 1e-8},  {M_PI - 1e-3, 2e-6}};
  for (auto c : cases) {
    make_pair(c.t, 0.3, 1.2, 0.9, a, b);
    const double err = fd_error(a, b, 1e-6);
    EXPECT_LT(err, c.tol) << "t = " << c.t;
    std::printf("  theta = %-12.6g max |grad - FD| = %.3g\n", c.t, err);
  }
  // random directions and lengths
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 200; k++) {
    for (int d = 0; d < 3; d++) {
      a[d] = u(rng);
      b[d] = u(rng);
    }
    if (FiberGeometry::dot(a, a) < 0.09 || FiberGeometry::dot(b, b) < 0.09) continue;
    double ga[3], gb[3];
    if (M_PI - bend_angle(a, b, ga, gb) < 0.05) continue;    // FD near the cone point
    worst = std::max(worst, fd_error(a, b, 1e-6));
  }
  std::printf("  random pairs: max |grad - FD| = %.3g\n", worst);
  EXPECT_LT(worst, 1e-7);    // lengths >= 0.3: gradients <= ~10, f <= 5
}

// Smooth through the straight configuration: the series branch (theta < 1e-3)
// and the exact branch agree at the switch to the double precision limit.
TEST(FiberGeometry, SeriesBranchContinuity)
{
  double a[3], b[3], g1a[3], g1b[3], g2a[3], g2b[3];
  make_pair(1e-3 * (1 - 1e-12), 0.2, 1.0, 1.0, a, b);
  bend_angle(a, b, g1a, g1b);
  make_pair(1e-3 * (1 + 1e-12), 0.2, 1.0, 1.0, a, b);
  bend_angle(a, b, g2a, g2b);
  for (int d = 0; d < 3; d++) {
    // the gradient changes by ~1e-15 across the switch; the discontinuity
    // of a bad series would be ~ t^6 ~ 1e-18 relative, rounding ~ 1e-13/1e-3
    EXPECT_NEAR(g1a[d], g2a[d], 1e-12);
    EXPECT_NEAR(g1b[d], g2b[d], 1e-12);
  }
}
