/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   The contact physics of fiber_contact_laws.h on its own, without LAMMPS:
   the normal laws, Hertz and linear (force is minus the derivative of the
   energy, stiffness the force's), the Coulomb spring (tangential only,
   holds up to gamma_S F_n and breaks above), the contact record's weights
   (they rebuild the closest points from the nodes) and the spring history
   (its anchors and the contacts it belongs to).
------------------------------------------------------------------------- */

#include "fiber_contact_laws.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace FiberContact;

// F_n = k_n delta^a by hand (a = 3/2 Hertz, 1 linear), E = k_n delta^(a+1) /
// (a + 1) (1e-14 relative: a few operations on exact inputs); E' = F_n and
// dF_n/ddelta = stiffness by central differences, whose error is
// h^2 E'''/6 ~ 1e-10 relative for h = 1e-5 delta (linear: rounding, 1e-11)
TEST(FiberContactLaws, NormalLawForceIsEnergyDerivative)
{
  for (const NormalLaw::Kind kind : {NormalLaw::HERTZ, NormalLaw::LINEAR}) {
    const NormalLaw law{50.0, kind};
    const double a = kind == NormalLaw::HERTZ ? 1.5 : 1.0;
    for (double delta : {1e-4, 0.01, 0.1, 0.5}) {
      const double fn = law.force(delta), en = 50.0 * std::pow(delta, a + 1.0) / (a + 1.0);
      EXPECT_NEAR(fn, 50.0 * std::pow(delta, a), 1e-14 * fn) << a;
      EXPECT_NEAR(law.energy(delta, fn), en, 1e-14 * en) << a;
      const double h = 1e-5 * delta;
      const double e1 = law.energy(delta + h, law.force(delta + h));
      const double e0 = law.energy(delta - h, law.force(delta - h));
      EXPECT_NEAR((e1 - e0) / (2.0 * h), fn, 1e-8 * fn) << a << " " << delta;
      const double k = (law.force(delta + h) - law.force(delta - h)) / (2.0 * h);
      EXPECT_NEAR(law.stiffness(delta), k, 1e-8 * k) << a << " " << delta;
    }
  }
}

// a separation along the normal gives no tangential force; the tangential
// part gives -k_t times itself while k_t |u_t| <= gamma_S F_n, nothing above
TEST(FiberContactLaws, CoulombSpringThreshold)
{
  const CoulombSpring law{10.0, 0.5, false};
  const double n[3] = {0.0, 0.0, 1.0}, fn = 2.0;
  const double limit = law.gamma * fn / law.kt;    // largest tangential stretch that holds
  double ft[3];
  const double normal[3] = {0.0, 0.0, 3.0};
  EXPECT_TRUE(law.force(normal, n, fn, ft));
  EXPECT_EQ(ft[0], 0.0);
  EXPECT_EQ(ft[1], 0.0);
  EXPECT_EQ(ft[2], 0.0);
  const double dir[2] = {0.6, 0.8};
  for (double f : {0.5, 0.999, 1.001, 2.0}) {
    const double u = f * limit;
    const double sep[3] = {u * dir[0], u * dir[1], 0.7};
    const bool holds = law.force(sep, n, fn, ft);
    EXPECT_EQ(holds, f <= 1.0) << f;
    if (holds) {
      EXPECT_NEAR(ft[0], -law.kt * u * dir[0], 1e-14);
      EXPECT_NEAR(ft[1], -law.kt * u * dir[1], 1e-14);
      EXPECT_NEAR(ft[2], 0.0, 1e-14);
      EXPECT_NEAR(law.energy(ft), 0.5 * law.kt * u * u, 1e-14);
    } else {
      EXPECT_EQ(ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2], 0.0) << f;
    }
  }
}

// slip truncate (Cundall-Strack): the anchors' shift along the two segments
// puts the spring's tangential separation at the bound in its old
// direction (rounding only: 1e-14 of the bound); where the segments give
// one direction only (parallel, a joint) the part along it is kept exactly
// and the rest let go; a spring at the bound counts as within, one at
// 1 + 1e-6 of it does not
TEST(FiberContactLaws, CoulombSpringSlidesToTheBound)
{
  const CoulombSpring law{10.0, 0.5, true};
  const double n[3] = {0.0, 0.0, 1.0}, fn = 0.1, bound = law.gamma * fn;
  const double sep[3] = {0.03, -0.02, 0.5};    // |F_t| = 0.36 > bound 0.05
  double ft[3];
  ASSERT_FALSE(law.force(sep, n, fn, ft));
  const double st = std::hypot(sep[0], sep[1]),
               w[2] = {sep[0] * bound / (law.kt * st), sep[1] * bound / (law.kt * st)};
  double ds, dt;
  // crossing segments, one tilted out of the tangent plane
  const double u[3] = {2.0, 0.0, 0.7}, v[3] = {0.5, 3.0, 0.0};
  law.slide(sep, n, fn, u, v, ds, dt);
  const double moved[3] = {ds * u[0] - dt * v[0], ds * u[1] - dt * v[1], 0.3};
  EXPECT_NEAR(moved[0], w[0], 1e-14 * bound / law.kt);
  EXPECT_NEAR(moved[1], w[1], 1e-14 * bound / law.kt);
  EXPECT_NEAR(std::sqrt(law.held(moved, n, ft)), bound, 1e-14 * bound);
  EXPECT_TRUE(law.within(law.held(moved, n, ft), fn));
  const double past[3] = {moved[0] * (1.0 + 1e-6), moved[1] * (1.0 + 1e-6), 0.0};
  EXPECT_FALSE(law.within(law.held(past, n, ft), fn));
  // parallel segments: only the part along them (x) is kept, with the
  // smallest shifts (ds, dt) along (1, -2) for v = 2 u
  const double p[3] = {1.0, 0.0, 0.0}, q[3] = {2.0, 0.0, 0.0};
  law.slide(sep, n, fn, p, q, ds, dt);
  EXPECT_NEAR(ds - 2.0 * dt, w[0], 1e-16);
  EXPECT_NEAR(dt, -2.0 * ds, 1e-16);
  // a joint (no edge of its own) against a segment along y
  const double none[3] = {0.0, 0.0, 0.0}, y[3] = {0.0, 3.0, 0.0};
  law.slide(sep, n, fn, none, y, ds, dt);
  EXPECT_EQ(ds, 0.0);
  EXPECT_NEAR(-3.0 * dt, w[1], 1e-16);
}

// the weights of a segment contact rebuild p - q = d n from the nodes, and
// share the force as the barycentric coordinates of the closest points
TEST(FiberContactLaws, ContactWeightsRebuildClosestPoints)
{
  const double x[4][3] = {{0.0, 0.0, 0.0}, {2.0, 0.5, 0.0}, {0.7, -1.0, 0.4}, {1.1, 1.5, 0.6}};
  const auto c = FiberGeometry::segment_closest(x[0], x[1], x[2], x[3]);
  ASSERT_GT(c.s, 0.0);
  ASSERT_LT(c.s, 1.0);
  ASSERT_GT(c.t, 0.0);
  ASSERT_LT(c.t, 1.0);
  const Contact k = segment_contact(0, 1, 2, 3, c, 1.0 - c.dist);
  EXPECT_NEAR(k.w[0] + k.w[1], 1.0, 1e-15);
  EXPECT_NEAR(k.w[2] + k.w[3], -1.0, 1e-15);
  for (int d = 0; d < 3; d++) {
    double pq = 0.0;
    for (int m = 0; m < 4; m++) pq += k.w[m] * x[k.node[m]][d];
    EXPECT_NEAR(pq, c.dist * c.n[d], 1e-14) << d;
  }
  EXPECT_DOUBLE_EQ(k.delta, 1.0 - c.dist);

  const Contact j = joint_contact(1, 2, 3, c, 0.1);
  EXPECT_EQ(j.node[0], 1);
  EXPECT_EQ(j.node[1], 1);
  EXPECT_EQ(j.w[0], 1.0);
  EXPECT_EQ(j.w[1], 0.0);
  EXPECT_DOUBLE_EQ(j.w[2], -(1.0 - c.t));
  EXPECT_DOUBLE_EQ(j.w[3], -c.t);
}

// a spring names its anchor segments and its last holder by node IDs; seen
// from the other fiber both swap; it belongs to a contact on its own
// segments or on a neighbour across a joint, on either fiber, in either
// orientation, and to no contact further away
TEST(FiberContactLaws, SpringLayout)
{
  EXPECT_EQ(SPRING_SIZE, 10);
  const Spring sp{3, 4, 11, 12, 0.25, 0.7, 4, 5, 11, 12};
  const Spring w = sp.swapped();
  EXPECT_EQ(w.a0, 11);
  EXPECT_EQ(w.b1, 4);
  EXPECT_EQ(w.s0, 0.7);
  EXPECT_EQ(w.t0, 0.25);
  EXPECT_TRUE(w.swapped() == sp);
  EXPECT_FALSE(w == sp);
  Spring moved = sp;    // one spring whichever contact holds it
  moved.h0 = 3;
  EXPECT_TRUE(moved == sp);
  EXPECT_EQ(sp.holds(3, 4, 11, 12), 1);     // its own segments
  EXPECT_EQ(sp.holds(11, 12, 3, 4), -1);    // the same, seen from the other fiber
  EXPECT_EQ(sp.holds(4, 5, 11, 12), 1);     // across the joint at node 4
  EXPECT_EQ(sp.holds(2, 3, 10, 11), 1);     // across joints on both fibers
  EXPECT_EQ(sp.holds(10, 11, 4, 5), -1);
  EXPECT_EQ(sp.holds(5, 6, 11, 12), 0);    // two joints away
  EXPECT_EQ(sp.holds(3, 4, 13, 14), 0);
  EXPECT_EQ(sp.held_by(4, 5, 11, 12), 1);    // its last holder, in either orientation
  EXPECT_EQ(sp.held_by(11, 12, 4, 5), -1);
  EXPECT_EQ(sp.held_by(3, 4, 11, 12), 0);
  EXPECT_EQ(w.held_by(11, 12, 4, 5), 1);
  const Model frictionless{1.0, {10.0}, {0.0, 0.0}}, frictional{1.0, {10.0}, {1.0, 0.5}};
  EXPECT_FALSE(frictionless.frictional());
  EXPECT_TRUE(frictional.frictional());
}
