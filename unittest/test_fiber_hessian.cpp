/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   FiberHessian on its own: each block against central differences of the
   analytic gradient of its term (fiber_geometry.h's bend_angle and
   segment_closest), on random configurations. With a step h = 1e-6 on
   O(1) coordinates the truncation error is h^2 |E''''| ~ 1e-12 of the
   block and the rounding error eps |grad| / h ~ 1e-10, so the tolerance is
   1e-6 of the block's largest entry (the criterion); the largest
   deviation seen is printed.
------------------------------------------------------------------------- */

#include "fiber_geometry.h"
#include "fiber_hessian.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

namespace {

using Gradient = std::function<std::vector<double>(const std::vector<double> &)>;

/* the largest |H_ij - d(grad_i)/dx_j| by central differences, relative to
   the largest |H_ij| */
double fd_deviation(const Gradient &grad, std::vector<double> x, const double *H, int n)
{
  const double h = 1e-6;
  double worst = 0.0, scale = 0.0;
  for (int k = 0; k < n * n; k++) scale = std::max(scale, std::fabs(H[k]));
  for (int j = 0; j < n; j++) {
    const double xj = x[j];
    x[j] = xj + h;
    const std::vector<double> gp = grad(x);
    x[j] = xj - h;
    const std::vector<double> gm = grad(x);
    x[j] = xj;
    for (int i = 0; i < n; i++)
      worst = std::max(worst, std::fabs(H[i * n + j] - (gp[i] - gm[i]) / (2 * h)));
  }
  return scale > 0.0 ? worst / scale : worst;
}

std::vector<double> random_points(std::mt19937 &rng, int n)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x(3 * n);
  for (double &v : x) v = u(rng);
  return x;
}

}    // namespace

// E = 1/2 K_S ((l - l0)/l0)^2, stretched and compressed segments
TEST(FiberHessian, StretchMatchesFiniteDifferences)
{
  const double ks = 361.0, l0 = 0.8;
  const Gradient grad = [&](const std::vector<double> &x) {
    const double d[3] = {x[3] - x[0], x[4] - x[1], x[5] - x[2]};
    const double l = std::sqrt(FiberGeometry::dot(d, d));
    const double f = ks / (l0 * l0) * (l - l0) / l;
    return std::vector<double>{-f * d[0], -f * d[1], -f * d[2], f * d[0], f * d[1], f * d[2]};
  };
  std::mt19937 rng(3);
  double worst = 0.0;
  for (int n = 0; n < 100; n++) {
    const std::vector<double> x = random_points(rng, 2);
    const double d[3] = {x[3] - x[0], x[4] - x[1], x[5] - x[2]};
    double H[6][6];
    FiberHessian::stretch(d, ks, l0, H);
    const double dev = fd_deviation(grad, x, &H[0][0], 6);
    EXPECT_LT(dev, 1e-6) << n;
    worst = std::max(worst, dev);
  }
  std::printf("  stretch: largest relative deviation %.3g\n", worst);
}

// E = 1/2 K_B theta^2, from nearly straight (series branch) to folded
TEST(FiberHessian, BendMatchesFiniteDifferences)
{
  const double kb = 2.5;
  const Gradient grad = [&](const std::vector<double> &x) {
    const double a[3] = {x[3] - x[0], x[4] - x[1], x[5] - x[2]};
    const double b[3] = {x[6] - x[3], x[7] - x[4], x[8] - x[5]};
    double ga[3], gb[3];
    FiberGeometry::bend_angle(a, b, ga, gb);
    std::vector<double> g(9);
    for (int d = 0; d < 3; d++) {
      g[d] = -kb * ga[d];
      g[3 + d] = kb * (ga[d] - gb[d]);
      g[6 + d] = kb * gb[d];
    }
    return g;
  };
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int n = 0; n < 120; n++) {
    // a random direction, then b turned from it by theta in 0 .. 3
    const double theta = (n < 20) ? 1e-4 * n : 3.0 * (n - 20) / 100.0;
    std::vector<double> x = random_points(rng, 1);
    double a[3] = {u(rng), u(rng), u(rng)}, r[3] = {u(rng), u(rng), u(rng)}, p[3];
    FiberGeometry::cross(a, r, p);
    const double na = std::sqrt(FiberGeometry::dot(a, a)), np = std::sqrt(FiberGeometry::dot(p, p));
    const double lb = 0.5 + 0.5 * std::fabs(u(rng));
    for (int d = 0; d < 3; d++) x.push_back(x[d] + a[d]);
    for (int d = 0; d < 3; d++)
      x.push_back(x[3 + d] + lb * (std::cos(theta) * a[d] / na + std::sin(theta) * p[d] / np));
    const double av[3] = {x[3] - x[0], x[4] - x[1], x[5] - x[2]};
    const double bv[3] = {x[6] - x[3], x[7] - x[4], x[8] - x[5]};
    double H[9][9];
    FiberHessian::bend(av, bv, kb, H);
    const double dev = fd_deviation(grad, x, &H[0][0], 9);
    EXPECT_LT(dev, 1e-6) << "theta " << theta;
    worst = std::max(worst, dev);
  }
  std::printf("  bend: largest relative deviation %.3g\n", worst);
}

/* sign E(delta) of segments (p0,p1), (q0,q1) (nodes 0-3 of x; a point when
   p0 = p1 is asked for by point), its closest points found again at each
   perturbed configuration */
struct HertzCase {
  double kn, diam, sign;
  bool point;
  std::vector<double> gradient(const std::vector<double> &x) const
  {
    const double *p0 = &x[0], *p1 = point ? &x[0] : &x[3], *q0 = &x[6], *q1 = &x[9];
    const FiberGeometry::SegmentPair c = FiberGeometry::segment_closest(p0, p1, q0, q1);
    const double delta = diam - c.dist;
    const double fn = delta > 0.0 ? kn * delta * std::sqrt(delta) : 0.0;
    const double w[4] = {point ? 1.0 : 1.0 - c.s, point ? 0.0 : c.s, -(1.0 - c.t), -c.t};
    std::vector<double> g(12);
    for (int k = 0; k < 4; k++)
      for (int d = 0; d < 3; d++) g[3 * k + d] = -sign * fn * w[k] * c.n[d];
    return g;
  }
  double deviation(const std::vector<double> &x) const
  {
    const double *p0 = &x[0], *p1 = point ? &x[0] : &x[3], *q0 = &x[6], *q1 = &x[9];
    const FiberGeometry::SegmentPair c = FiberGeometry::segment_closest(p0, p1, q0, q1);
    const bool free_s = !point && c.s > 0.0 && c.s < 1.0, free_t = c.t > 0.0 && c.t < 1.0;
    double H[12][12];
    FiberHessian::hertz(p0, p1, q0, q1, c, free_s, free_t, kn, diam, sign, H);
    return fd_deviation([this](const std::vector<double> &y) { return gradient(y); }, x,
                        &H[0][0], 12);
  }
};

// Crossings with both closest points inside (two free parameters), an end
// of one segment against the other's middle (one), a point against a
// segment (a joint's saddle, sign -1), and two points (a maximum, sign +1)
TEST(FiberHessian, HertzMatchesFiniteDifferences)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst[4] = {0.0, 0.0, 0.0, 0.0};
  const char *what[4] = {"crossing", "end on middle", "point on segment", "point on point"};
  for (int n = 0; n < 200; n++) {
    const int kind = n % 4;
    // p of unit length along a; q crossing it h < D = 1 above, its axis
    // through the point above p's closest point at t0, or starting 0.3
    // beyond that crossing (kinds 1, 3: q's end is its closest point)
    const double h = 0.3 + 0.6 * std::fabs(u(rng));
    double a[3] = {u(rng), u(rng), u(rng)}, r[3] = {u(rng), u(rng), u(rng)}, nrm[3], b[3];
    FiberGeometry::cross(a, r, nrm);
    FiberGeometry::cross(nrm, a, r);
    const double na = std::sqrt(FiberGeometry::dot(a, a)), nr = std::sqrt(FiberGeometry::dot(r, r));
    const double nn = std::sqrt(FiberGeometry::dot(nrm, nrm));
    const double slant = 0.4 * u(rng);
    for (int d = 0; d < 3; d++) {
      a[d] /= na;
      b[d] = r[d] / nr + slant * a[d];
    }
    const double s0 = 0.2 + 0.6 * std::fabs(u(rng)), t0 = 0.2 + 0.6 * std::fabs(u(rng));
    const double tq = (kind == 1 || kind == 3) ? -0.3 : t0;
    std::vector<double> x(12);
    for (int d = 0; d < 3; d++) {
      const double cp = 0.1 * u(rng);
      x[d] = cp - s0 * a[d];
      x[3 + d] = cp + (1 - s0) * a[d];
      x[6 + d] = cp + h * nrm[d] / nn - tq * b[d];
      x[9 + d] = x[6 + d] + b[d];
    }
    const HertzCase hc{50.0, 1.0, kind >= 2 ? (kind == 2 ? -1.0 : 1.0) : 1.0, kind >= 2};
    if (kind >= 2)    // the point: p's closest point
      for (int d = 0; d < 3; d++) x[d] += s0 * a[d];
    const double dev = hc.deviation(x);
    EXPECT_LT(dev, 1e-6) << what[kind] << " case " << n;
    worst[kind] = std::max(worst[kind], dev);
  }
  for (int k = 0; k < 4; k++) std::printf("  hertz %s: largest relative deviation %.3g\n", what[k], worst[k]);
}
