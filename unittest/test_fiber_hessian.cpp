/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   FiberHessian on its own: each block against central differences of the
   analytic gradient of its term (fiber_geometry.h's bend_angle and
   segment_closest), the friction spring's Jacobian against those of its
   force (fiber_contact_laws.h's CoulombSpring), on random configurations;
   and how far that force is from conservative. With a step h = 1e-6 on
   O(1) coordinates the truncation error is h^2 |E''''| ~ 1e-12 of the
   block and the rounding error eps |grad| / h ~ 1e-10, so the tolerance is
   1e-6 of the block's largest entry (the criterion); the largest
   deviation seen is printed.
------------------------------------------------------------------------- */

#include "fiber_contact_laws.h"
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

/* random crossing axes: a of unit length, b a unit vector across a plus a
   slant of up to 0.4 along a (and, with noise > 0, up to noise in every
   direction), n the unit normal of a and the unit part of b */
void crossing_axes(std::mt19937 &rng, double noise, double a[3], double b[3], double n[3])
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double r[3];
  for (int d = 0; d < 3; d++) a[d] = u(rng);
  for (int d = 0; d < 3; d++) r[d] = u(rng);
  FiberGeometry::cross(a, r, n);
  FiberGeometry::cross(n, a, r);
  const double na = std::sqrt(FiberGeometry::dot(a, a)), nr = std::sqrt(FiberGeometry::dot(r, r));
  const double nn = std::sqrt(FiberGeometry::dot(n, n));
  const double slant = 0.4 * u(rng);
  for (int d = 0; d < 3; d++) {
    a[d] /= na;
    b[d] = r[d] / nr + slant * a[d] + (noise > 0.0 ? noise * u(rng) : 0.0);
    n[d] /= nn;
  }
}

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

/* sign E(delta) of the normal law of segments (p0,p1), (q0,q1) (nodes 0-3
   of x; a point when p0 = p1 is asked for by point), its closest points
   found again at each perturbed configuration */
struct NormalCase {
  FiberContact::NormalLaw law;
  double diam, sign;
  bool point;
  std::vector<double> gradient(const std::vector<double> &x) const
  {
    const double *p0 = &x[0], *p1 = point ? &x[0] : &x[3], *q0 = &x[6], *q1 = &x[9];
    const FiberGeometry::SegmentPair c = FiberGeometry::segment_closest(p0, p1, q0, q1);
    const double delta = diam - c.dist;
    const double fn = delta > 0.0 ? law.force(delta) : 0.0;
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
    const bool free_s = !point && c.s > 0.0 && c.s<1.0, free_t = c.t> 0.0 && c.t < 1.0;
    double H[12][12];
    FiberHessian::normal_term(p0, p1, q0, q1, c, free_s, free_t, law, diam, sign, H);
    return fd_deviation(
        [this](const std::vector<double> &y) {
          return gradient(y);
        },
        x, &H[0][0], 12);
  }
};

namespace {

// Crossings with both closest points inside (two free parameters), an end
// of one segment against the other's middle (one), a point against a
// segment (a joint's saddle, sign -1), and two points (a maximum, sign +1)
void normal_term_matches_finite_differences(FiberContact::NormalLaw::Kind kind_of_law,
                                            const char *name)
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
    double a[3], b[3], nrm[3];
    crossing_axes(rng, 0.0, a, b, nrm);
    const double s0 = 0.2 + 0.6 * std::fabs(u(rng)), t0 = 0.2 + 0.6 * std::fabs(u(rng));
    const double tq = (kind == 1 || kind == 3) ? -0.3 : t0;
    std::vector<double> x(12);
    for (int d = 0; d < 3; d++) {
      const double cp = 0.1 * u(rng);
      x[d] = cp - s0 * a[d];
      x[3 + d] = cp + (1 - s0) * a[d];
      x[6 + d] = cp + h * nrm[d] - tq * b[d];
      x[9 + d] = x[6 + d] + b[d];
    }
    const NormalCase hc{
        {50.0, kind_of_law}, 1.0, kind >= 2 ? (kind == 2 ? -1.0 : 1.0) : 1.0, kind >= 2};
    if (kind >= 2)    // the point: p's closest point
      for (int d = 0; d < 3; d++) x[d] += s0 * a[d];
    const double dev = hc.deviation(x);
    EXPECT_LT(dev, 1e-6) << what[kind] << " case " << n;
    worst[kind] = std::max(worst[kind], dev);
  }
  for (int k = 0; k < 4; k++)
    std::printf("  %s %s: largest relative deviation %.3g\n", name, what[k], worst[k]);
}

}    // namespace

TEST(FiberHessian, HertzMatchesFiniteDifferences)
{
  normal_term_matches_finite_differences(FiberContact::NormalLaw::HERTZ, "hertz");
}

TEST(FiberHessian, LinearMatchesFiniteDifferences)
{
  normal_term_matches_finite_differences(FiberContact::NormalLaw::LINEAR, "linear");
}

namespace {

/* The static-friction spring (CoulombSpring::force, held) of anchors at s0
   on (a0,a1) and t0 on (b0,b1) across the contact of segments (p0,p1),
   (q0,q1): 8 node slots of x, the contact found again by segment_closest at
   each perturbed configuration, the anchors and the force's shares as
   pair fiber/hertz/history's pull takes them. node[k] names the fiber node
   of slot k (the contact segments are the anchor segments or their
   neighbours across a joint), for the Jacobian of the system's nodes. */
struct SpringCase {
  double kt, s0, t0;
  int node[8], nnode;
  // gamma > 0: the spring slides at the bound gamma F_n, F_n = normal.force(1 - d)
  // (D = 1), as slip truncate leaves it
  double gamma = 0.0;
  FiberContact::NormalLaw normal = {10.0, FiberContact::NormalLaw::HERTZ};

  std::vector<double> force(const std::vector<double> &x) const
  {
    const FiberGeometry::SegmentPair c =
        FiberGeometry::segment_closest(&x[12], &x[15], &x[18], &x[21]);
    double sep[3], ft[3];
    for (int d = 0; d < 3; d++)
      sep[d] = (x[d] + s0 * (x[3 + d] - x[d])) - (x[6 + d] + t0 * (x[9 + d] - x[6 + d]));
    const FiberContact::CoulombSpring law{kt, 1.0, false};
    EXPECT_TRUE(law.force(sep, c.n, 1e100, ft));
    if (gamma > 0.0) {
      const double scale =
          gamma * normal.force(1.0 - c.dist) / std::sqrt(FiberGeometry::dot(ft, ft));
      for (double &v : ft) v *= scale;
    }
    const FiberContact::Contact anchors =
        FiberContact::segment_contact(0, 1, 2, 3, {s0, t0, 0.0, {}}, 0.0);
    std::vector<double> f(24, 0.0);
    for (int k = 0; k < 4; k++)
      for (int d = 0; d < 3; d++) f[3 * anchors.node[k] + d] = anchors.w[k] * ft[d];
    return f;
  }
  void jacobian(const std::vector<double> &x, double J[24][24], int &nfree) const
  {
    const FiberGeometry::SegmentPair c =
        FiberGeometry::segment_closest(&x[12], &x[15], &x[18], &x[21]);
    const bool free_s = c.s > 0.0 && c.s<1.0, free_t = c.t> 0.0 && c.t < 1.0;
    nfree = (free_s ? 1 : 0) + (free_t ? 1 : 0);
    const FiberHessian::Slide slide{gamma, normal.force(1.0 - c.dist),
                                    -normal.stiffness(1.0 - c.dist)};
    FiberHessian::spring_jacobian(&x[0], &x[3], &x[6], &x[9], s0, t0, &x[12], &x[15], &x[18],
                                  &x[21], c, free_s, free_t, kt, J, gamma > 0.0 ? &slide : nullptr);
  }
  // slot coordinates from node coordinates, and a slot block summed into nodes
  std::vector<double> slots(const std::vector<double> &y) const
  {
    std::vector<double> x(24);
    for (int k = 0; k < 8; k++)
      for (int d = 0; d < 3; d++) x[3 * k + d] = y[3 * node[k] + d];
    return x;
  }
  std::vector<double> merged(const double *B) const
  {
    const int n = 3 * nnode;
    std::vector<double> M(n * n, 0.0);
    for (int k = 0; k < 8; k++)
      for (int l = 0; l < 8; l++)
        for (int i = 0; i < 3; i++)
          for (int j = 0; j < 3; j++)
            M[(3 * node[k] + i) * n + 3 * node[l] + j] += B[(3 * k + i) * 24 + 3 * l + j];
    return M;
  }
};

// ||A - A^T|| / ||A|| (Frobenius) of an n x n matrix
double asymmetry(const std::vector<double> &A, int n)
{
  double skew = 0.0, all = 0.0;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      skew += (A[i * n + j] - A[j * n + i]) * (A[i * n + j] - A[j * n + i]);
      all += A[i * n + j] * A[i * n + j];
    }
  return all > 0.0 ? std::sqrt(skew / all) : 0.0;
}

// x reflected into [0, 1] at the ends
double reflect(double x)
{
  return x < 0.0 ? -x : (x > 1.0 ? 2.0 - x : x);
}

/* A spring of a contact of segments p, q of length about len (D = 1): the
   contact with both closest points inside (kind 0), p's middle against q's
   end (1) or two segment ends (2), at distance gap (or 0.3 .. 0.9 for gap
   0); anchors on the contact segments or, for a contact that slid across a
   joint of that fiber (joint), on the segment before it (the fiber bent
   there). The anchors are off the closest points by up to near along the
   fibers (past the joint: the contact up to near beyond it, the anchor up
   to near before it). Returns the 6 node coordinates: p0 p1 q0 q1, the
   nodes before p0, q0. */
std::vector<double> spring_config(std::mt19937 &rng, int kind, const bool joint[2], double len,
                                  double gap, double near, SpringCase &sc)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    const double h = gap > 0.0 ? gap : 0.3 + 0.6 * std::fabs(u(rng));
    double a[3], b[3], nrm[3];
    crossing_axes(rng, 0.05, a, b, nrm);
    // p from -sp to 1 - sp along a from the crossing, q from -tq along b
    const double np = near / len;    // in segment parameters
    double sp = joint[0] ? np * (0.2 + 0.8 * std::fabs(u(rng))) : 0.2 + 0.6 * std::fabs(u(rng));
    double tq = joint[1] ? np * (0.2 + 0.8 * std::fabs(u(rng))) : 0.2 + 0.6 * std::fabs(u(rng));
    if (kind >= 1) tq = -0.2 / len;    // the end 0.2 D past the crossing
    if (kind == 2) sp = -0.2 / len;
    std::vector<double> y(18);
    const double cp[3] = {0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)};
    for (int d = 0; d < 3; d++) {
      y[d] = cp[d] - sp * len * a[d];
      y[3 + d] = y[d] + len * a[d];
      y[6 + d] = cp[d] + h * nrm[d] - tq * len * b[d];
      y[9 + d] = y[6 + d] + len * b[d];
    }
    // the segment before each joint: 0.8 .. 1.2 times as long, bent by up to 0.25
    for (int f = 0; f < 2; f++) {
      const double *j0 = &y[6 * f], *j1 = &y[6 * f + 3];
      const double ratio = 1.0 + 0.2 * u(rng);
      for (int d = 0; d < 3; d++)
        y[12 + 3 * f + d] = j0[d] - ratio * (j1[d] - j0[d]) + 0.25 * len * u(rng);
    }
    FiberGeometry::SegmentPair c = FiberGeometry::segment_closest(&y[0], &y[3], &y[6], &y[9]);
    if (gap > 0.0) {    // fiber q moved along n to the gap
      for (const int k : {2, 3, 5})
        for (int d = 0; d < 3; d++) y[3 * k + d] += (c.dist - gap) * c.n[d];
      c = FiberGeometry::segment_closest(&y[0], &y[3], &y[6], &y[9]);
    }
    const int nfree = (c.s > 0.0 && c.s < 1.0 ? 1 : 0) + (c.t > 0.0 && c.t < 1.0 ? 1 : 0);
    if (nfree != 2 - kind || (gap > 0.0 ? std::fabs(c.dist - gap) > 1e-12 : c.dist >= 0.9))
      continue;

    sc.nnode = 6;
    const int same[8] = {0, 1, 2, 3, 0, 1, 2, 3};
    for (int k = 0; k < 8; k++) sc.node[k] = same[k];
    // each anchor near its fiber's closest point, across the joint for a joint fiber
    const double shift[2] = {np * u(rng), np * u(rng)}, closest[2] = {c.s, c.t};
    double *anchor[2] = {&sc.s0, &sc.t0};
    for (int f = 0; f < 2; f++) {
      if (joint[f]) {
        sc.node[2 * f] = 4 + f;
        sc.node[2 * f + 1] = 2 * f;
        *anchor[f] = 1.0 - std::fabs(shift[f]);
      } else
        *anchor[f] = reflect(closest[f] + shift[f]);
    }
    return y;
  }
}

}    // namespace

/* Its Jacobian against central differences of the force, over the 8 slots
   (each moved alone) and over the fiber nodes (a node moves every slot it
   is in): anchors on the contact segments or across a joint of one or
   both fibers, contacts with two, one or no free closest point, segments
   as long as D and as the paper's (19 D / 4) */
TEST(FiberHessian, SpringJacobianMatchesFiniteDifferences)
{
  std::mt19937 rng(6);
  const char *what[3] = {"both inside", "end on middle", "end on end"};
  const char *where[3] = {"on the contact segments", "across a joint", "across two joints"};
  double worst[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, worst_nodes = 0.0;
  for (int n = 0; n < 270; n++) {
    const int kind = n % 3, place = (n / 3) % 3;
    const bool joint[2] = {place >= 1, place == 2};
    SpringCase sc{5.0, 0.0, 0.0, {}, 0};
    const double len = (n / 9) % 2 ? 4.75 : 1.0;    // the paper's l0 = 19 D / 4, and D
    const std::vector<double> y = spring_config(rng, kind, joint, len, 0.0, 0.15 * len, sc);
    const std::vector<double> x = sc.slots(y);
    double J[24][24];
    int nfree;
    sc.jacobian(x, J, nfree);
    ASSERT_EQ(nfree, 2 - kind);
    const double dev = fd_deviation(
        [&](const std::vector<double> &z) {
          return sc.force(z);
        },
        x, &J[0][0], 24);
    EXPECT_LT(dev, 1e-6) << what[kind] << ", anchors " << where[place] << ", case " << n;
    worst[kind][place] = std::max(worst[kind][place], dev);

    // node forces: each slot's force goes to its node
    const Gradient node_force = [&](const std::vector<double> &z) {
      const std::vector<double> f = sc.force(sc.slots(z));
      std::vector<double> g(3 * sc.nnode, 0.0);
      for (int k = 0; k < 8; k++)
        for (int d = 0; d < 3; d++) g[3 * sc.node[k] + d] += f[3 * k + d];
      return g;
    };
    const std::vector<double> M = sc.merged(&J[0][0]);
    const double devn = fd_deviation(node_force, y, M.data(), 3 * sc.nnode);
    EXPECT_LT(devn, 1e-6) << what[kind] << ", anchors " << where[place] << ", nodes, case " << n;
    worst_nodes = std::max(worst_nodes, devn);
  }
  for (int p = 0; p < 3; p++)
    for (int k = 0; k < 3; k++)
      std::printf("  spring %s, anchors %s: largest relative deviation %.3g\n", what[k], where[p],
                  worst[k][p]);
  std::printf("  spring, summed into fiber nodes: largest relative deviation %.3g\n", worst_nodes);
}

/* The same for a spring that slides at the bound (slip truncate: the
   consistent tangent of FiberHessian::Slide), over the same kinds of
   contact and anchors, gamma_S 0.3 and 0.8, overlaps 0.1 .. 0.7 D, F_n of
   the Hertz and the linear law */
TEST(FiberHessian, SlidingSpringJacobianMatchesFiniteDifferences)
{
  std::mt19937 rng(7);
  double worst = 0.0;
  for (int n = 0; n < 180; n++) {
    const int kind = n % 3, place = (n / 3) % 3;
    const bool joint[2] = {place >= 1, place == 2};
    SpringCase sc{5.0, 0.0, 0.0, {}, 0};
    sc.gamma = (n / 9) % 2 ? 0.8 : 0.3;
    if (n >= 90) sc.normal.kind = FiberContact::NormalLaw::LINEAR;
    const double len = (n / 18) % 2 ? 4.75 : 1.0;
    const std::vector<double> y = spring_config(rng, kind, joint, len, 0.0, 0.15 * len, sc);
    const std::vector<double> x = sc.slots(y);
    double J[24][24];
    int nfree;
    sc.jacobian(x, J, nfree);
    const double dev = fd_deviation(
        [&](const std::vector<double> &z) {
          return sc.force(z);
        },
        x, &J[0][0], 24);
    EXPECT_LT(dev, 1e-6) << "kind " << kind << ", place " << place << ", law "
                         << (n >= 90 ? "linear" : "hertz") << ", case " << n;
    worst = std::max(worst, dev);
  }
  std::printf("  sliding spring: largest relative deviation %.3g\n", worst);
}

/* FiberHessian::spring_loads against the change along du of how far the
   held force is past the bound, h = |ft_h| - gamma_S F_n, by central
   differences (step 1e-6 of the motion): over the kinds of contact and
   anchors above, gamma_S 0.3 and 0.8, 20 random motions each. It must say
   "loads" exactly where h grows. Motions whose rate of h is within 1e-6
   of its scale, |grad |ft_h|| + gamma_S |grad F_n|, are left out: there
   the differences' error (relative 1e-8 or less) could decide the sign,
   and either piece is right to that order. */
TEST(FiberHessian, SpringLoadsWhereItsForceOutgrowsTheBound)
{
  std::mt19937 rng(8);
  std::normal_distribution<double> gauss(0.0, 1.0);
  int nload = 0, nstick = 0, nclose = 0;
  for (int n = 0; n < 90; n++) {
    const int kind = n % 3, place = (n / 3) % 3;
    const bool joint[2] = {place >= 1, place == 2};
    SpringCase sc{5.0, 0.0, 0.0, {}, 0};
    const double gamma = (n / 9) % 2 ? 0.8 : 0.3;
    const double len = (n / 18) % 2 ? 4.75 : 1.0;
    const std::vector<double> y = spring_config(rng, kind, joint, len, 0.0, 0.15 * len, sc);
    const std::vector<double> x = sc.slots(y);
    const auto past = [&](const std::vector<double> &z) {
      const FiberGeometry::SegmentPair c =
          FiberGeometry::segment_closest(&z[12], &z[15], &z[18], &z[21]);
      double sep[3], ft[3];
      for (int d = 0; d < 3; d++)
        sep[d] = (z[d] + sc.s0 * (z[3 + d] - z[d])) - (z[6 + d] + sc.t0 * (z[9 + d] - z[6 + d]));
      const double ft2 = FiberContact::CoulombSpring{sc.kt, 1.0, false}.held(sep, c.n, ft);
      return std::sqrt(ft2) - gamma * sc.normal.force(1.0 - c.dist);
    };
    const FiberGeometry::SegmentPair c =
        FiberGeometry::segment_closest(&x[12], &x[15], &x[18], &x[21]);
    const bool free_s = c.s > 0.0 && c.s<1.0, free_t = c.t> 0.0 && c.t < 1.0;
    const FiberHessian::Slide slide{gamma, sc.normal.force(1.0 - c.dist),
                                    -sc.normal.stiffness(1.0 - c.dist)};
    for (int m = 0; m < 20; m++) {
      double du[24];
      std::vector<double> xp(x), xm(x);
      for (int i = 0; i < 24; i++) du[i] = gauss(rng);
      // a node in several slots moves once
      for (int k = 0; k < 8; k++)
        for (int l = 0; l < k; l++)
          if (sc.node[l] == sc.node[k])
            for (int d = 0; d < 3; d++) du[3 * k + d] = du[3 * l + d];
      const double h = 1e-6;
      for (int i = 0; i < 24; i++) {
        xp[i] += h * du[i];
        xm[i] -= h * du[i];
      }
      const double rate = (past(xp) - past(xm)) / (2.0 * h);
      double gft[3][24], ft[3];
      FiberHessian::held_spring_rate(&x[0], &x[3], &x[6], &x[9], sc.s0, sc.t0, &x[12], &x[15],
                                     &x[18], &x[21], c, free_s, free_t, sc.kt, gft, ft);
      double scale = 0.0;
      for (int i = 0; i < 3; i++)
        for (int col = 0; col < 24; col++) scale += gft[i][col] * gft[i][col];
      scale = (std::sqrt(scale) + gamma * std::fabs(slide.dfn_dd) * 2.0) * std::sqrt(24.0);
      if (std::fabs(rate) < 1e-6 * scale) {
        nclose++;
        continue;
      }
      const bool loads =
          FiberHessian::spring_loads(&x[0], &x[3], &x[6], &x[9], sc.s0, sc.t0, &x[12], &x[15],
                                     &x[18], &x[21], c, free_s, free_t, sc.kt, slide, du);
      EXPECT_EQ(loads, rate > 0.0) << "case " << n << ", motion " << m << ", rate " << rate;
      (loads ? nload : nstick)++;
    }
  }
  // both pieces occur, or the test shows nothing
  EXPECT_GT(nload, 100);
  EXPECT_GT(nstick, 100);
  std::printf("  spring_loads: %d motions load, %d unload, %d too close to tell\n", nload, nstick,
              nclose);
}

/* How far the held spring's force is from a gradient: ||J - J^T|| / ||J||
   of its Jacobian over the fiber nodes, alone and in the contact's
   stiffness K = H_hertz - J, for segments of the paper's length l0 =
   19 D / 4 and as short as D, overlaps 1e-3 .. 5e-2 D, the default k_t
   (k_n (0.01 D)^(1/2)) and anchors within the Coulomb extension
   gamma_S F_n / k_t of the closest points (gamma_S = 0.5). The anchors
   start at the closest points, so n.sep ~ d: tilting a segment about the
   contact moves its closest point, and with it the spring's tangential
   force, by about k_t d / l0 per unit displacement of a node along n,
   which the spring's force (always across n) does not return: J is not
   symmetric, the force is no gradient, and a Newton step with the springs
   held is a root-finding step with no energy to decrease. Where both
   closest points are segment ends the normal is the line of the contact
   nodes, which carries anchors near them along (at the nodes ft vanishes
   identically): J is small there beside the Hertz term. */
TEST(FiberHessian, SpringJacobianIsNotSymmetric)
{
  const double kn = 1.0, diam = 1.0, kt = kn * std::sqrt(0.01 * diam), gamma = 0.5;
  const char *what[3] = {"both inside", "end on middle", "end on end"};
  std::mt19937 rng(7);
  for (const double len : {4.75, 1.0})
    for (const double delta : {1e-3, 1e-2, 5e-2}) {
      const double ext = gamma * kn * delta * std::sqrt(delta) / kt;
      std::vector<double> spring[3], contact[3], relative[3];
      for (int n = 0; n < 270; n++) {
        const int kind = n % 3, place = (n / 3) % 3;
        const bool joint[2] = {place >= 1, place == 2};
        SpringCase sc{kt, 0.0, 0.0, {}, 0};
        const std::vector<double> y =
            spring_config(rng, kind, joint, len, diam - delta, ext / std::sqrt(2.0), sc);
        double J[24][24];
        int nfree;
        sc.jacobian(sc.slots(y), J, nfree);
        const std::vector<double> Jn = sc.merged(&J[0][0]);
        const int m = 3 * sc.nnode;

        // the Hertz term of the contact, on nodes 0 .. 3
        const FiberGeometry::SegmentPair c =
            FiberGeometry::segment_closest(&y[0], &y[3], &y[6], &y[9]);
        double H[12][12];
        const bool free_s = c.s > 0.0 && c.s<1.0, free_t = c.t> 0.0 && c.t < 1.0;
        FiberHessian::normal_term(&y[0], &y[3], &y[6], &y[9], c, free_s, free_t,
                                  {kn, FiberContact::NormalLaw::HERTZ}, diam, 1.0, H);
        std::vector<double> K(m * m, 0.0);
        double skew = 0.0, hertz = 0.0;
        for (int i = 0; i < 12; i++)
          for (int j = 0; j < 12; j++) {
            K[i * m + j] = H[i][j];
            hertz += H[i][j] * H[i][j];
          }
        for (int i = 0; i < m; i++)
          for (int j = 0; j < m; j++) {
            K[i * m + j] -= Jn[i * m + j];
            skew += (Jn[i * m + j] - Jn[j * m + i]) * (Jn[i * m + j] - Jn[j * m + i]);
          }
        spring[kind].push_back(asymmetry(Jn, m));
        contact[kind].push_back(asymmetry(K, m));
        relative[kind].push_back(std::sqrt(skew / hertz));
      }
      for (int k = 0; k < 3; k++) {
        for (std::vector<double> *v : {&spring[k], &contact[k], &relative[k]})
          std::sort(v->begin(), v->end());
        const size_t mid = spring[k].size() / 2;
        std::printf("  l0 %g D, delta %g D, %s: ||J - J^T||/||J|| %.3g (%.3g .. %.3g), "
                    "of K = H - J %.3g (%.3g .. %.3g), ||J - J^T||/||H|| %.3g\n",
                    len, delta, what[k], spring[k][mid], spring[k].front(), spring[k].back(),
                    contact[k][mid], contact[k].front(), contact[k].back(), relative[k][mid]);
        EXPECT_GT(spring[k].front(), 0.1) << what[k] << ", l0 " << len << ", delta " << delta;
      }
    }
}
