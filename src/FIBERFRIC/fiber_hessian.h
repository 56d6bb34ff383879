/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   Second derivatives of the fiber model's energy terms, beside the terms
   they derive from (fiber_geometry.h, fiber_contact_laws.h): stretching of
   a segment, bending at a node, and the normal contact term of a pair of
   closest points (a contact, a joint's saddle or a facing-joint maximum).
   Each is a dense block over the few nodes of the term, row-major in
   (node, x y z), to be added into the system's sparse Hessian. The static-friction
   spring's force is no gradient: its block is the force's Jacobian, not
   symmetric. Pure functions, no LAMMPS types.
------------------------------------------------------------------------- */

#ifndef LMP_FIBER_HESSIAN_H
#define LMP_FIBER_HESSIAN_H

#include "fiber_contact_laws.h"
#include "fiber_geometry.h"

#include <cmath>

namespace FiberHessian {

/* E = 1/2 K_S ((l - l0)/l0)^2 of the segment d = x2 - x1: H over (x1, x2),
   from the block K = k (d^ d^T + (l - l0)/l (I - d^ d^T)), k = K_S/l0^2 */
inline void stretch(const double d[3], double ks, double l0, double H[6][6])
{
  const double l = std::sqrt(FiberGeometry::dot(d, d));
  const double k = ks / (l0 * l0);
  const double tension = l > 0.0 ? (l - l0) / l : 0.0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      const double dd = l > 0.0 ? d[i] * d[j] / (l * l) : 0.0;
      const double K = k * (dd + tension * ((i == j ? 1.0 : 0.0) - dd));
      H[i][j] = H[i + 3][j + 3] = K;
      H[i][j + 3] = H[i + 3][j] = -K;
    }
}

/* E = 1/2 K_B theta^2 at the node between a = x2 - x1 and b = x3 - x2: H
   over (x1, x2, x3). E = F(c) of c = cos(theta) = a^.b^, so its Hessian in
   (a, b) is K_B (F'(c) grad^2 c + F''(c) grad c grad c^T) with F'(c) =
   -theta/sin(theta) and F''(c) = (sin(theta) - theta cos(theta)) /
   sin^3(theta), both taken by their series near theta = 0 (where grad c
   vanishes and the energy is smooth). At theta = pi (a fiber folded back)
   the bending direction is undefined and H is zero, as the force. */
inline void bend(const double a[3], const double b[3], double kb, double H[9][9])
{
  for (int i = 0; i < 9; i++)
    for (int j = 0; j < 9; j++) H[i][j] = 0.0;
  const double ra = std::sqrt(FiberGeometry::dot(a, a)), rb = std::sqrt(FiberGeometry::dot(b, b));
  if (ra == 0.0 || rb == 0.0) return;
  double ah[3], bh[3], axb[3];
  for (int d = 0; d < 3; d++) {
    ah[d] = a[d] / ra;
    bh[d] = b[d] / rb;
  }
  FiberGeometry::cross(ah, bh, axb);
  const double sn = std::sqrt(FiberGeometry::dot(axb, axb));
  const double c = FiberGeometry::dot(ah, bh);
  const double theta = std::atan2(sn, c);
  const double t2 = theta * theta;
  double f1, f2;
  if (theta < 1.0e-3) {
    f1 = -(1.0 + t2 / 6.0 + 7.0 * t2 * t2 / 360.0);
    f2 = 1.0 / 3.0 + 2.0 * t2 / 15.0;
  } else if (sn > 0.0) {
    f1 = -theta / sn;
    f2 = (sn - theta * c) / (sn * sn * sn);
  } else
    return;

  // grad c and grad^2 c in (a, b)
  double g[6], C[6][6];
  for (int i = 0; i < 3; i++) {
    g[i] = (bh[i] - c * ah[i]) / ra;
    g[i + 3] = (ah[i] - c * bh[i]) / rb;
  }
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      const double id = (i == j) ? 1.0 : 0.0;
      C[i][j] =
          -(ah[i] * (bh[j] - c * ah[j]) + (bh[i] - c * ah[i]) * ah[j] + c * (id - ah[i] * ah[j])) /
          (ra * ra);
      C[i + 3][j + 3] =
          -(bh[i] * (ah[j] - c * bh[j]) + (ah[i] - c * bh[i]) * bh[j] + c * (id - bh[i] * bh[j])) /
          (rb * rb);
      C[i][j + 3] = ((id - bh[i] * bh[j]) - ah[i] * (ah[j] - c * bh[j])) / (ra * rb);
      C[j + 3][i] = C[i][j + 3];
    }

  // (a, b) = M (x1, x2, x3): a = x2 - x1, b = x3 - x2
  static constexpr double M[2][3] = {{-1.0, 1.0, 0.0}, {0.0, -1.0, 1.0}};
  for (int p = 0; p < 2; p++)
    for (int q = 0; q < 2; q++)
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
          const double hab = kb * (f1 * C[3 * p + i][3 * q + j] + f2 * g[3 * p + i] * g[3 * q + j]);
          for (int m = 0; m < 3; m++)
            for (int n = 0; n < 3; n++)
              if (M[p][m] != 0.0 && M[q][n] != 0.0)
                H[3 * m + i][3 * n + j] += M[p][m] * M[q][n] * hab;
        }
}

/* How the closest points c of segments (p0,p1) and (q0,q1) move with the
   nodes u = (p0, p1, q0, q1), for d > 0. With g = p(s) - q(t), n = g/d and
   P = I - n n^T, the parameters w that are free (inside their segment,
   free_s, free_t) keep d_w d = 0, so dw = -d_ww^-1 d_wu du; a parameter at a
   segment end stays there (a joint, a fiber end, or a point given as
   p0 = p1 with free_s false). The mixed second derivatives of d are what the
   distance's Hessian (normal_term) and the normal's derivative
   (spring_jacobian) are made of. */
struct ClosestMotion {
  double d, w[4];       // distance; node weights of g: 1 - s, s, -(1 - t), -t
  double P[3][3];       // I - n n^T
  int m;                // number of free parameters
  double Pjw[2][3];     // P dg/dw
  double duw[12][2];    // d_uw = d^2 d / du dw
  double inv[2][2];     // d_ww^-1, zero where d_ww is singular

  // dn/du = (w_l P - P dg/dw d_ww^-1 d_wu) / d, row i of n, column (l, j)
  void normal_derivative(double Dn[3][12]) const
  {
    for (int i = 0; i < 3; i++)
      for (int l = 0; l < 4; l++)
        for (int j = 0; j < 3; j++) {
          double h = w[l] * P[i][j];
          for (int a = 0; a < m; a++)
            for (int b = 0; b < m; b++) h -= Pjw[a][i] * inv[a][b] * duw[3 * l + j][b];
          Dn[i][3 * l + j] = h / d;
        }
  }
};

inline ClosestMotion closest_motion(const double p0[3], const double p1[3], const double q0[3],
                                    const double q1[3], const FiberGeometry::SegmentPair &c,
                                    bool free_s, bool free_t)
{
  ClosestMotion cm;
  const double d = cm.d = c.dist;
  const double *n = c.n;
  cm.w[0] = 1.0 - c.s;
  cm.w[1] = c.s;
  cm.w[2] = -(1.0 - c.t);
  cm.w[3] = -c.t;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) cm.P[i][j] = (i == j ? 1.0 : 0.0) - n[i] * n[j];

  // free parameters: dg/dw and d(w_k)/dw
  double jw[2][3], dwk[2][4];
  int m = 0;
  if (free_s) {
    for (int i = 0; i < 3; i++) jw[m][i] = p1[i] - p0[i];
    const double unit[4] = {-1.0, 1.0, 0.0, 0.0};
    for (int k = 0; k < 4; k++) dwk[m][k] = unit[k];
    m++;
  }
  if (free_t) {
    for (int i = 0; i < 3; i++) jw[m][i] = -(q1[i] - q0[i]);
    const double unit[4] = {0.0, 0.0, 1.0, -1.0};
    for (int k = 0; k < 4; k++) dwk[m][k] = unit[k];
    m++;
  }
  cm.m = m;

  // d_uw (12 x m), d_ww (m x m) and its inverse
  double dww[2][2];
  for (int a = 0; a < m; a++)
    for (int i = 0; i < 3; i++) cm.Pjw[a][i] = FiberGeometry::dot(cm.P[i], jw[a]);
  for (int k = 0; k < 4; k++)
    for (int i = 0; i < 3; i++)
      for (int a = 0; a < m; a++)
        cm.duw[3 * k + i][a] = cm.w[k] * cm.Pjw[a][i] / d + dwk[a][k] * n[i];
  for (int a = 0; a < m; a++)
    for (int b = 0; b < m; b++) dww[a][b] = FiberGeometry::dot(jw[a], cm.Pjw[b]) / d;
  double(&inv)[2][2] = cm.inv;
  inv[0][0] = inv[0][1] = inv[1][0] = inv[1][1] = 0.0;
  if (m == 1 && dww[0][0] > 0.0) inv[0][0] = 1.0 / dww[0][0];
  if (m == 2) {
    const double det = dww[0][0] * dww[1][1] - dww[0][1] * dww[1][0];
    if (det > 0.0) {
      inv[0][0] = dww[1][1] / det;
      inv[1][1] = dww[0][0] / det;
      inv[0][1] = inv[1][0] = -dww[0][1] / det;
    }
  }
  return cm;
}

/* the closest-point parameters of contact ct that move with its nodes: not
   one on a segment end (a joint, a fiber end) or of a point (a joint
   given as node[0] = node[1]) */
inline void free_parameters(const FiberContact::Contact &ct, bool &free_s, bool &free_t)
{
  free_s = ct.node[0] != ct.node[1] && ct.c.s > 0.0 && ct.c.s < 1.0;
  free_t = ct.c.t > 0.0 && ct.c.t < 1.0;
}

/* sign E(delta) of the closest points c of segments (p0,p1) and (q0,q1),
   E the normal law's energy, delta = D - d: H over (p0, p1, q0, q1). The
   closest points move with the nodes (closest_motion): the distance's
   Hessian is d_uu - d_uw d_ww^-1 d_wu over the free parameters. Then
   H = sign (E''(d) grad d grad d^T + E'(d) grad^2 d), E'(d) = -F_n,
   E''(d) = dF_n/d delta. Where the axes meet (d = 0) the normal has no
   derivative: only the E'' term is kept. */
inline void normal_term(const double p0[3], const double p1[3], const double q0[3],
                        const double q1[3], const FiberGeometry::SegmentPair &c, bool free_s,
                        bool free_t, const FiberContact::NormalLaw &law, double diam, double sign,
                        double H[12][12])
{
  const double d = c.dist, delta = diam - d;
  for (int i = 0; i < 12; i++)
    for (int j = 0; j < 12; j++) H[i][j] = 0.0;
  if (delta <= 0.0) return;
  const double w[4] = {1.0 - c.s, c.s, -(1.0 - c.t), -c.t};
  const double e1 = -law.force(delta), e2 = law.stiffness(delta);
  const double *n = c.n;

  // the E'' term: grad d = w_k n at node k
  for (int k = 0; k < 4; k++)
    for (int l = 0; l < 4; l++)
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) H[3 * k + i][3 * l + j] = sign * e2 * w[k] * w[l] * n[i] * n[j];
  if (d <= 0.0) return;

  // the E' term: d_uu - d_uw d_ww^-1 d_wu, d_uu = w_k w_l P / d
  const ClosestMotion cm = closest_motion(p0, p1, q0, q1, c, free_s, free_t);
  for (int k = 0; k < 4; k++)
    for (int l = 0; l < 4; l++)
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
          double h = w[k] * w[l] * cm.P[i][j] / d;
          for (int a = 0; a < cm.m; a++)
            for (int b = 0; b < cm.m; b++)
              h -= cm.duw[3 * k + i][a] * cm.inv[a][b] * cm.duw[3 * l + j][b];
          H[3 * k + i][3 * l + j] += sign * e1 * h;
        }
}

/* A spring that slides at the bound (slip truncate) has ft = -gamma_S F_n
   P sep / |P sep|, F_n the contact's normal force: with its held ft_h and
   t = ft / |ft|, the consistent tangent d ft = (gamma_S F_n / |ft_h|)
   (I - t t^T) d ft_h + gamma_S t dF_n, dF_n = (dF_n/dd) grad d over the
   contact nodes (grad of d at node m: w_m n). */
struct Slide {
  double gamma, fn, dfn_dd;
};

/* The rate of the held spring's tangential force ft = -k_t P sep on the
   first fiber (spring_jacobian's arguments), d ft / du over the 8 node
   slots, and ft itself */
inline void held_spring_rate(const double a0[3], const double a1[3], const double b0[3],
                             const double b1[3], double s0, double t0, const double p0[3],
                             const double p1[3], const double q0[3], const double q1[3],
                             const FiberGeometry::SegmentPair &c, bool free_s, bool free_t,
                             double kt, double dft[3][24], double ft[3])
{
  const double v[4] = {1.0 - s0, s0, -(1.0 - t0), -t0};
  const double *n = c.n;
  double sep[3], P[3][3];
  for (int i = 0; i < 3; i++) {
    sep[i] = (a0[i] + s0 * (a1[i] - a0[i])) - (b0[i] + t0 * (b1[i] - b0[i]));
    for (int j = 0; j < 3; j++) P[i][j] = (i == j ? 1.0 : 0.0) - n[i] * n[j];
  }
  for (int i = 0; i < 3; i++)
    ft[i] = -kt * (P[i][0] * sep[0] + P[i][1] * sep[1] + P[i][2] * sep[2]);

  // -k_t v_l P at the anchors, k_t ((n.sep) dn + n sep^T dn) at the contact nodes
  for (int i = 0; i < 3; i++)
    for (int l = 0; l < 4; l++)
      for (int j = 0; j < 3; j++) {
        dft[i][3 * l + j] = -kt * v[l] * P[i][j];
        dft[i][12 + 3 * l + j] = 0.0;
      }
  if (c.dist > 0.0) {
    double Dn[3][12];
    closest_motion(p0, p1, q0, q1, c, free_s, free_t).normal_derivative(Dn);
    const double sn = FiberGeometry::dot(sep, n);
    for (int col = 0; col < 12; col++) {
      const double sdn = sep[0] * Dn[0][col] + sep[1] * Dn[1][col] + sep[2] * Dn[2][col];
      for (int i = 0; i < 3; i++) dft[i][12 + col] = kt * (sn * Dn[i][col] + n[i] * sdn);
    }
  }
}

/* The static-friction spring of CoulombSpring::force, held (no Coulomb
   break): ft = -k_t P sep on the first fiber, sep = sum_k v_k a_k the
   separation of the anchors at s0 of (a0,a1) and t0 of (b0,b1), v = (1 - s0,
   s0, -(1 - t0), -t0), applied as v_k ft at the anchor nodes; n (P = I -
   n n^T) is the normal of the contact c of segments (p0,p1), (q0,q1), the
   anchor segments themselves or, once the contact slid across a joint,
   their neighbours. J = d(force)/du over 8 node slots (a0, a1, b0, b1, p0,
   p1, q0, q1), row-major as the blocks above; coinciding nodes keep their
   slots, for the caller to add. The rows of p, q are zero (the force acts at
   the anchors); the system's Hessian takes -J. From
   d ft = -k_t (P dsep - (n.sep) dn - n (sep.dn)), with dn from the contact's
   closest points moving with its nodes (closest_motion). The anchors start
   at the closest points, so n.sep ~ d: a node moved along n tilts its
   segment, moves the closest point and turns the force by about k_t d / l
   (l the segment's length), which the force, always across n, does not
   return. J is not symmetric (||J - J^T|| / ||J|| about 0.3 at l = 19 D / 4,
   1 at l = D, for a contact inside a segment: test_fiber_hessian): the
   force is no gradient of an energy, of |ft|^2 / 2 k_t neither. Where the axes meet (d = 0) n has no
   derivative: only the P dsep term is kept. With slide, the Jacobian of the
   sliding spring instead. */
inline void spring_jacobian(const double a0[3], const double a1[3], const double b0[3],
                            const double b1[3], double s0, double t0, const double p0[3],
                            const double p1[3], const double q0[3], const double q1[3],
                            const FiberGeometry::SegmentPair &c, bool free_s, bool free_t,
                            double kt, double J[24][24], const Slide *slide = nullptr)
{
  double dft[3][24], ft[3];
  held_spring_rate(a0, a1, b0, b1, s0, t0, p0, p1, q0, q1, c, free_s, free_t, kt, dft, ft);
  const double ftmag = std::sqrt(FiberGeometry::dot(ft, ft));
  if (slide && ftmag > 0.0) {
    const double r = slide->gamma * slide->fn / ftmag;
    double t[3], dfn[24] = {0.0};
    for (int i = 0; i < 3; i++) t[i] = ft[i] / ftmag;
    FiberContact::add_distance_gradient(c, slide->dfn_dd, dfn + 12);
    for (int col = 0; col < 24; col++) {
      const double td = t[0] * dft[0][col] + t[1] * dft[1][col] + t[2] * dft[2][col];
      for (int i = 0; i < 3; i++)
        dft[i][col] = r * (dft[i][col] - t[i] * td) + slide->gamma * t[i] * dfn[col];
    }
  }
  const double v[4] = {1.0 - s0, s0, -(1.0 - t0), -t0};
  for (int k = 0; k < 4; k++)
    for (int i = 0; i < 3; i++)
      for (int col = 0; col < 24; col++) J[3 * k + i][col] = v[k] * dft[i][col];
  for (int k = 4; k < 8; k++)
    for (int i = 0; i < 3; i++)
      for (int col = 0; col < 24; col++) J[3 * k + i][col] = 0.0;
}

/* Whether the node motion du (the 8 slots of spring_jacobian) carries a
   spring at the Coulomb bound past it, to first order: its held force
   grows along itself faster than the bound, t.dft_h > gamma_S dF_n.
   Otherwise it sticks. At the bound the force is only piecewise smooth
   (sliding one way, sticking the other): this picks the piece of a
   step. */
inline bool spring_loads(const double a0[3], const double a1[3], const double b0[3],
                         const double b1[3], double s0, double t0, const double p0[3],
                         const double p1[3], const double q0[3], const double q1[3],
                         const FiberGeometry::SegmentPair &c, bool free_s, bool free_t, double kt,
                         const Slide &slide, const double du[24])
{
  double dft[3][24], ft[3], dfn[24] = {0.0};
  held_spring_rate(a0, a1, b0, b1, s0, t0, p0, p1, q0, q1, c, free_s, free_t, kt, dft, ft);
  FiberContact::add_distance_gradient(c, slide.dfn_dd, dfn + 12);
  const double ftmag = std::sqrt(FiberGeometry::dot(ft, ft));
  double grow = 0.0, bound = 0.0;
  for (int col = 0; col < 24; col++) {
    const double td = ft[0] * dft[0][col] + ft[1] * dft[1][col] + ft[2] * dft[2][col];
    grow += td * du[col];
    bound += slide.gamma * ftmag * dfn[col] * du[col];
  }
  return grow > bound;
}

/* The energy FiberContact::parallel_blend added for nearly parallel
   segments (p0,p1), (q0,q1), b, over their nodes: sum_e w_e (E_e - E*) has
   H = sum_e [w_e (H_e - H*) + grad(E_e - E*) grad w_e^T] + d slope / du,
   slope = sum_e (E_e - E*) grad w_e: the normal terms of each end and of
   the closest points weighted (normal_term), and the Jacobian of slope by
   central differences (it is small where the closest points are
   ill-conditioned, (E_e - E*) w'(x) with w'(0) = 0, and varies over the
   window: the step is 1e-3 of that), symmetrised. */
inline void parallel_blend(const double p0[3], const double p1[3], const double q0[3],
                           const double q1[3], const FiberContact::NormalLaw &law, double diam,
                           const FiberContact::Blend &b, double H[12][12])
{
  for (int i = 0; i < 12; i++)
    for (int j = 0; j < 12; j++) H[i][j] = 0.0;
  const auto add_term = [&](const FiberGeometry::SegmentPair &c, double sign) {
    double Ht[12][12];
    const bool free_s = c.s > 0.0 && c.s < 1.0;
    const bool free_t = c.t > 0.0 && c.t < 1.0;
    normal_term(p0, p1, q0, q1, c, free_s, free_t, law, diam, sign, Ht);
    for (int i = 0; i < 12; i++)
      for (int j = 0; j < 12; j++) H[i][j] += Ht[i][j];
  };
  for (int side = 0; side < b.nend; side++) {
    add_term(b.end[side], b.w[side]);
    add_term(b.c, -b.w[side]);
    for (int i = 0; i < 12; i++)
      for (int j = 0; j < 12; j++) H[i][j] += b.de[side][i] * b.dw[side][j];
  }
  const double h = 1.0e-3 * b.window;
  double u[4][3];
  for (int n = 0; n < 3; n++) {
    u[0][n] = p0[n];
    u[1][n] = p1[n];
    u[2][n] = q0[n];
    u[3][n] = q1[n];
  }
  double J[12][12];
  for (int col = 0; col < 12; col++) {
    double g[2][12];
    for (int side = 0; side < 2; side++) {
      const double keep = u[col / 3][col % 3];
      u[col / 3][col % 3] = keep + (side ? -h : h);
      FiberContact::Blend bs;
      FiberContact::parallel_blend(u[0], u[1], u[2], u[3], law, diam, bs);
      for (int row = 0; row < 12; row++) g[side][row] = bs.slope[row];
      u[col / 3][col % 3] = keep;
    }
    for (int row = 0; row < 12; row++) J[row][col] = (g[0][row] - g[1][row]) / (2.0 * h);
  }
  for (int i = 0; i < 12; i++)
    for (int j = 0; j < 12; j++) H[i][j] += J[i][j];
  for (int i = 0; i < 12; i++)
    for (int j = 0; j < i; j++) H[i][j] = H[j][i] = 0.5 * (H[i][j] + H[j][i]);
}

}    // namespace FiberHessian

#endif
