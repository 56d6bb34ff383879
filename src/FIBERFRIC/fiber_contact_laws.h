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

/* The normal repulsion of two cylinders at overlap delta: Hertz (the
   paper), F_n = k_n delta^(3/2), E = 2/5 k_n delta^(5/2), or linear,
   F_n = k_n delta, E = 1/2 k_n delta^2 (harmonic soft spheres: near jamming
   the pressure's exponent follows the law's, 1.5 against 1) */
struct NormalLaw {
  enum Kind { HERTZ, LINEAR };
  double kn;
  Kind kind;

  double force(double delta) const
  {
    return kind == HERTZ ? kn * delta * std::sqrt(delta) : kn * delta;
  }
  // E from delta and its force: E = F_n delta / (a + 1) for F_n ~ delta^a
  double energy(double delta, double fn) const { return (kind == HERTZ ? 0.4 : 0.5) * fn * delta; }
  // dF_n / d delta
  double stiffness(double delta) const { return kind == HERTZ ? 1.5 * kn * std::sqrt(delta) : kn; }
};

/* Nearly parallel segments have a line of closest points, and the normal
   term of its nearest point is not differentiable where the line's two ends
   (the ends of the overlap) are equally near: the contact jumps between
   them, up to a segment apart, as the axes tilt through parallel (twisted,
   it moves across within a tilt of sin^2), and a minimizer settles on that
   kink. With every other term of the joint rule kept, moving the contact of
   one segment pair from its closest points (distance d*) to an end e (d_e)
   changes the energy by exactly E(D - d_e) - E(D - d*): a minimum at one
   end becomes one at the other, or a minimum and a saddle appear at the
   two. So the pair adds sum_e w_e (E(D - d_e) - E(D - d*)), which makes the
   energy C1 if w_e = 1/2 with zero slope where d_e = d*: at a tie the
   contact is shared half and half, and the kink of d* cancels to first
   order. w = 1/2 (1 - x)^2 (1 + 2 x) for x = (d_e - d*) / (BLEND_OVERLAP
   chi delta*) < 1: ends whose overlap is within a tenth of the contact's
   share it (an end with no overlap never). chi = (1 - sin^2 / BLEND_SIN^2)^2
   ends the blend smoothly at sin = BLEND_SIN; ordinary crossings are exact.
   An end of the overlap is the nearer of the segment's end node's foot on
   the other segment and the other segment's end on that side's foot on it.
   Returns whether any end shares the contact; then out holds the added
   energy, its gradient over (p0, p1, q0, q1) and the parts of it that
   FiberHessian::parallel_blend needs. */
constexpr double BLEND_SIN = 1.0e-2;
constexpr double BLEND_OVERLAP = 0.1;

// the points at s, t of segments p0 + s a and q0 + t b, r = p0 - q0
// (normal: fallback where they meet)
inline FiberGeometry::SegmentPair points_at(double s, double t, const double r[3],
                                            const double a[3], const double b[3],
                                            const double fallback[3])
{
  FiberGeometry::SegmentPair c = {s, t, 0.0, {0.0, 0.0, 0.0}};
  double g2 = 0.0;
  for (int k = 0; k < 3; k++) {
    c.n[k] = r[k] + s * a[k] - t * b[k];
    g2 += c.n[k] * c.n[k];
  }
  c.dist = std::sqrt(g2);
  for (int k = 0; k < 3; k++) c.n[k] = c.dist > 0.0 ? c.n[k] / c.dist : fallback[k];
  return c;
}

// grad += scale * (gradient of c.dist over p0, p1, q0, q1)
inline void add_distance_gradient(const FiberGeometry::SegmentPair &c, double scale,
                                  double grad[12])
{
  const double w[4] = {1.0 - c.s, c.s, -(1.0 - c.t), -c.t};
  for (int m = 0; m < 4; m++)
    for (int k = 0; k < 3; k++) grad[3 * m + k] += scale * w[m] * c.n[k];
}

// what parallel_blend adds for one pair of segments
struct Blend {
  double energy;                           // the energy
  double window;                           // BLEND_OVERLAP chi delta*, the distance it varies over
  double grad[12];                         // its gradient over (p0, p1, q0, q1),
  double slope[12];                        // the part of it from the weights' gradients
  int nend;                                // the ends that share the contact (up to 2):
  FiberGeometry::SegmentPair c, end[2];    // the closest points, each end's
  double w[2], dw[2][12], de[2][12];       // its weight, grad w, grad (E_e - E*)
};

inline bool parallel_blend(const double p0[3], const double p1[3], const double q0[3],
                           const double q1[3], const NormalLaw &law, double diam, Blend &out)
{
  using FiberGeometry::dot;
  double *grad = out.grad, *slope = out.slope;
  for (int k = 0; k < 12; k++) grad[k] = slope[k] = 0.0;
  out.energy = out.window = 0.0;
  out.nend = 0;
  double a[3], b[3], r[3], axb[3];
  for (int k = 0; k < 3; k++) {
    a[k] = p1[k] - p0[k];
    b[k] = q1[k] - q0[k];
    r[k] = p0[k] - q0[k];
  }
  const double aa = dot(a, a), bb = dot(b, b), ab = dot(a, b);
  if (aa <= 0.0 || bb <= 0.0) return false;
  FiberGeometry::cross(a, b, axb);
  const double y = dot(axb, axb) / (aa * bb) / (BLEND_SIN * BLEND_SIN);
  if (y >= 1.0) return false;
  const FiberGeometry::SegmentPair c = out.c = FiberGeometry::segment_closest(p0, p1, q0, q1);
  const double delta = diam - c.dist;
  if (delta <= 0.0) return false;
  const double chi = (1.0 - y) * (1.0 - y);
  const double k = out.window = BLEND_OVERLAP * chi * delta;
  const double fc = law.force(delta), ec = law.energy(delta, fc);

  // grad k / k: the window follows the overlap and the tilt
  // (grad sin^2 = 2 ab / (aa bb) (ab a / aa - b) over a, and alike over b)
  double gk[12] = {0.0};
  add_distance_gradient(c, -1.0 / delta, gk);
  const double gs = -2.0 / (1.0 - y) / (BLEND_SIN * BLEND_SIN) * 2.0 * ab / (aa * bb);
  for (int d = 0; d < 3; d++) {
    const double ga = gs * (ab * a[d] / aa - b[d]), gb = gs * (ab * b[d] / bb - a[d]);
    gk[d] -= ga;
    gk[3 + d] += ga;
    gk[6 + d] -= gb;
    gk[9 + d] += gb;
  }

  const double rq = ab > 0.0 ? 0.0 : 1.0;    // q's end on the side of p0
  for (int side = 0; side < 2; side++) {
    const double se = side, te = side ? 1.0 - rq : rq;
    const FiberGeometry::SegmentPair foot =
        points_at(se, FiberGeometry::clamp01((ab * se + dot(b, r)) / bb), r, a, b, c.n);
    const FiberGeometry::SegmentPair back =
        points_at(FiberGeometry::clamp01((ab * te - dot(a, r)) / aa), te, r, a, b, c.n);
    const FiberGeometry::SegmentPair &pe = foot.dist <= back.dist ? foot : back;
    const double x = std::fmax(pe.dist - c.dist, 0.0) / k;
    if (!(x < 1.0)) continue;
    const double w = 0.5 * (1.0 - x) * (1.0 - x) * (1.0 + 2.0 * x), dw = -3.0 * x * (1.0 - x);
    const double de = diam - pe.dist;
    const double fe = de > 0.0 ? law.force(de) : 0.0, ee = de > 0.0 ? law.energy(de, fe) : 0.0;
    const int n = out.nend++;
    out.end[n] = pe;
    out.w[n] = w;
    out.energy += w * (ee - ec);
    // grad: w grad(E_e - E*) + (E_e - E*) grad w, grad E = -F grad d,
    // grad w = w' grad x, grad x = (grad d_e - grad d*) / k - x grad k / k
    double *gw = out.dw[n], *ge = out.de[n];
    for (int m = 0; m < 12; m++) gw[m] = ge[m] = 0.0;
    add_distance_gradient(pe, -fe, ge);
    add_distance_gradient(c, fc, ge);
    if (dw != 0.0) {
      add_distance_gradient(pe, dw / k, gw);
      add_distance_gradient(c, -dw / k, gw);
      for (int m = 0; m < 12; m++) gw[m] -= dw * x * gk[m];
    }
    for (int m = 0; m < 12; m++) {
      slope[m] += (ee - ec) * gw[m];
      grad[m] += w * ge[m] + (ee - ec) * gw[m];
    }
  }
  return out.nend > 0;
}

/* Static friction: a zero-rest-length spring of stiffness k_t between two
   anchors fixed on the fibers. Its force acts on the anchors' separation
   perpendicular to the contact normal, so a rigid motion of the pair, which
   carries anchors and normal along, creates none. Coulomb: the spring holds
   while |F_t| <= gamma_S F_n. Past the bound the paper removes it (a new one
   forms unloaded); with truncate it slides instead (Cundall-Strack): the
   anchors move so that it sits at the bound. */
struct CoulombSpring {
  double kt, gamma;
  bool truncate;

  // a slid spring sits at the bound to rounding: within this fraction of
  // it, it counts as within, or the return mapping would never end
  static constexpr double AT_BOUND = 1.0e-9;

  // tangential force ft on the first fiber from anchor separation sep and
  // unit normal n, whatever its size (a held spring); returns |ft|^2
  double held(const double sep[3], const double n[3], double ft[3]) const
  {
    const double sn = sep[0] * n[0] + sep[1] * n[1] + sep[2] * n[2];
    double ft2 = 0.0;
    for (int d = 0; d < 3; d++) {
      ft[d] = -kt * (sep[d] - sn * n[d]);
      ft2 += ft[d] * ft[d];
    }
    return ft2;
  }
  // the Coulomb bound on |ft|^2 = ft2
  bool within(double ft2, double fn) const
  {
    const double bound = truncate ? gamma * fn * (1.0 + AT_BOUND) : gamma * fn;
    return ft2 <= bound * bound;
  }
  // the same under the Coulomb bound; returns false if the spring breaks
  // (ft is then zero)
  bool force(const double sep[3], const double n[3], double fn, double ft[3]) const
  {
    if (within(held(sep, n, ft), fn)) return true;
    ft[0] = ft[1] = ft[2] = 0.0;
    return false;
  }
  double energy(const double ft[3]) const
  {
    return 0.5 * (ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]) / kt;
  }
  /* The slide of a spring of separation sep past the bound: new anchors
     at the contact points moved by ds along u and dt along v (the contact
     segments' edge vectors), whose tangential separation is the spring's
     shortened to the bound, gamma_S F_n / k_t. The least-squares solution
     of P (ds u - dt v) = w, P the projection off n; where P u and P v lie
     on one line (parallel segments, or a joint, u = 0) it is the
     minimum-norm one, and the part of w across that line is let go. */
  void slide(const double sep[3], const double n[3], double fn, const double u[3],
             const double v[3], double &ds, double &dt) const
  {
    double ft[3];
    const double ftmag = std::sqrt(held(sep, n, ft));
    const double r = ftmag > 0.0 ? gamma * fn / ftmag : 0.0;
    const double un = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
    const double vn = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
    double a[3], b[3], w[3];
    for (int d = 0; d < 3; d++) {
      a[d] = u[d] - un * n[d];
      b[d] = -(v[d] - vn * n[d]);
      w[d] = -r * ft[d] / kt;
    }
    const double aa = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
    const double bb = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
    const double ab = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    const double aw = a[0] * w[0] + a[1] * w[1] + a[2] * w[2];
    const double bw = b[0] * w[0] + b[1] * w[1] + b[2] * w[2];
    const double det = aa * bb - ab * ab;
    if (det > RANK_TWO * aa * bb) {
      ds = (bb * aw - ab * bw) / det;
      dt = (aa * bw - ab * aw) / det;
    } else if (aa + bb > 0.0) {
      // rank one: the pseudo-inverse is the transpose over |A|_F^2
      ds = aw / (aa + bb);
      dt = bw / (aa + bb);
    } else
      ds = dt = 0.0;
  }
  // below this sin^2 of their angle P u and P v count as one line
  static constexpr double RANK_TWO = 1.0e-12;
};

// The contact model of one pair of atom types: fiber diameter D, the normal
// law and (gamma > 0) the spring
struct Model {
  double diam;
  NormalLaw normal;
  CoulombSpring spring;

  bool frictional() const { return spring.gamma > 0.0; }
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
