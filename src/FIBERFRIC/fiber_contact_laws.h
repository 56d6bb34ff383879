/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   The contact physics between two fiber segments, apart from the loop over
   segment pairs and the LAMMPS bookkeeping around it (the pair styles):
   one small class per law, the model of one type pair that combines them,
   the contact record the loop hands over and the history of a spring.
   Pure functions, no LAMMPS types.
------------------------------------------------------------------------- */

#ifndef LMP_FIBER_CONTACT_LAWS_H
#define LMP_FIBER_CONTACT_LAWS_H

#include "fiber_geometry.h"

#include <cmath>
#include <cstdint>

namespace FiberContact {

// Hertz repulsion of two cylinders: F_n = k_n delta^(3/2), E = 2/5 k_n delta^(5/2)
struct Hertz {
  double kn;

  double force(double delta) const { return kn * delta * std::sqrt(delta); }
  double energy(double delta, double fn) const { return 0.4 * fn * delta; }
};

/* Static friction: a zero-rest-length spring of stiffness k_t between two
   anchors fixed on the fibers. Its force acts on the anchors' separation
   perpendicular to the contact normal, so a rigid motion of the pair, which
   carries anchors and normal along, creates none. Coulomb: the spring holds
   while |F_t| <= gamma_S F_n. */
struct CoulombSpring {
  double kt, mu;

  // tangential force ft on the first fiber from anchor separation sep and
  // unit normal n; returns false if the spring breaks (ft is then zero)
  bool force(const double sep[3], const double n[3], double fn, double ft[3]) const
  {
    const double sn = sep[0] * n[0] + sep[1] * n[1] + sep[2] * n[2];
    double ft2 = 0.0;
    for (int d = 0; d < 3; d++) {
      ft[d] = -kt * (sep[d] - sn * n[d]);
      ft2 += ft[d] * ft[d];
    }
    if (ft2 <= mu * mu * fn * fn) return true;
    ft[0] = ft[1] = ft[2] = 0.0;
    return false;
  }
  double energy(const double ft[3]) const
  {
    return 0.5 * (ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]) / kt;
  }
};

// The contact model of one pair of atom types: fiber diameter D, the normal
// law and (mu > 0) the spring
struct Model {
  double diam;
  Hertz normal;
  CoulombSpring spring;

  bool frictional() const { return spring.mu > 0.0; }
};

/* One contact as the loop hands it to the laws: the nodes of the two
   segments (the first segment's two, then the second's), each node's share
   of the force on the first segment's point (1 - s, s; then -(1 - t), -t
   on the second), the closest points and the overlap D - d. */
struct Contact {
  int node[4];
  double w[4];
  FiberGeometry::SegmentPair c;
  double delta;
};

// contact of segment (a0,a1) at c.s with segment (b0,b1) at c.t
inline Contact segment_contact(int a0, int a1, int b0, int b1, const FiberGeometry::SegmentPair &c,
                               double delta)
{
  return {{a0, a1, b0, b1}, {1.0 - c.s, c.s, -(1.0 - c.t), -c.t}, c, delta};
}

// a joint (a point: both first nodes the joint) against segment (q0,q1)
inline Contact joint_contact(int joint, int q0, int q1, const FiberGeometry::SegmentPair &c,
                             double delta)
{
  return {{joint, joint, q0, q1}, {1.0, 0.0, -(1.0 - c.t), -c.t}, c, delta};
}

/* The history of a contact: a spring of static friction between two fibers,
   anchored at parameter s0 of segment (a0,a1) and t0 of segment (b0,b1),
   and the pair of segments (h0,h1), (h2,h3) whose contact held it last.
   Segments are named by their nodes' atom IDs (owner, the smaller ID, first),
   so the anchors stay on the same material points whichever pair of
   segments holds the contact as it slides across joints. */
struct Spring {
  std::int64_t a0, a1, b0, b1;
  double s0, t0;
  std::int64_t h0, h1, h2, h3;

  // the same spring seen from the other fiber
  Spring swapped() const { return {b0, b1, a0, a1, t0, s0, h2, h3, h0, h1}; }
  // the spring belongs to the contact of segments (p0,p1) and (q0,q1) if
  // each anchor segment is that fiber's contact segment or its neighbour at
  // a joint: in this orientation (1), swapped (-1) or not (0)
  int holds(std::int64_t p0, std::int64_t p1, std::int64_t q0, std::int64_t q1) const
  {
    if (at(a0, a1, p0, p1) && at(b0, b1, q0, q1)) return 1;
    if (at(b0, b1, p0, p1) && at(a0, a1, q0, q1)) return -1;
    return 0;
  }
  // ... and that contact held it last
  int held_by(std::int64_t p0, std::int64_t p1, std::int64_t q0, std::int64_t q1) const
  {
    if (h0 == p0 && h1 == p1 && h2 == q0 && h3 == q1) return 1;
    if (h2 == p0 && h3 == p1 && h0 == q0 && h1 == q1) return -1;
    return 0;
  }
  // one spring: the same two material points
  bool operator==(const Spring &o) const
  {
    return a0 == o.a0 && a1 == o.a1 && b0 == o.b0 && b1 == o.b1 && s0 == o.s0 && t0 == o.t0;
  }

 private:
  static bool at(std::int64_t n0, std::int64_t n1, std::int64_t p, std::int64_t q)
  {
    return n0 == p || n0 == q || n1 == p || n1 == q;
  }
};
static_assert(sizeof(Spring) == 10 * sizeof(double), "a spring packs into 10 doubles");
constexpr int SPRING_SIZE = sizeof(Spring) / sizeof(double);

}    // namespace FiberContact

#endif
