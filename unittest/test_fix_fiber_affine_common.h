/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   Helpers for the fix fiber/affine tests: random bent fibers in a periodic
   (optionally triclinic) box, many straddling the boundaries, with image
   flags set so that every fiber is whole when unwrapped; unwrapped positions
   from LAMMPS; and an independent check of the rigid affine move (centre at
   the affine image, direction at the normalized affine image, shape moved
   by the minimal rotation, computed here with Rodrigues' axis-angle formula
   and a general 3x3 inverse, not with the package's kernels).
------------------------------------------------------------------------- */

#ifndef FIBERFRIC_TEST_FIX_FIBER_AFFINE_COMMON_H
#define FIBERFRIC_TEST_FIX_FIBER_AFFINE_COMMON_H

#include "lammps_fixture.h"

#include "domain.h"
#include "modify.h"

namespace AffineTest {

using FiberTest::Lammps;
using FiberTest::Vec3;
using Mat3 = std::array<std::array<double, 3>, 3>;

struct Fiber {
  int first, n;    // first atom ID, node count
};

struct Box {
  double h[6];    // xprd yprd zprd yz xz xy
  Vec3 lo;
};

inline Box box_of(Lammps &L)
{
  Box b;
  for (int k = 0; k < 6; k++) b.h[k] = L.lmp->domain->h[k];
  for (int d = 0; d < 3; d++) b.lo[d] = L.lmp->domain->boxlo[d];
  return b;
}

inline Mat3 hmat(const double h[6])
{
  return Mat3{{{h[0], h[5], h[4]}, {0.0, h[1], h[3]}, {0.0, 0.0, h[2]}}};
}

inline Mat3 mul(const Mat3 &a, const Mat3 &b)
{
  Mat3 c{};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      for (int k = 0; k < 3; k++) c[i][j] += a[i][k] * b[k][j];
  return c;
}

inline Vec3 mul(const Mat3 &a, const Vec3 &v)
{
  Vec3 r{0, 0, 0};
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 3; k++) r[i] += a[i][k] * v[k];
  return r;
}

// general 3x3 inverse by cofactors
inline Mat3 inverse(const Mat3 &m)
{
  Mat3 c;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      c[j][i] = m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1];
    }
  const double det = m[0][0] * c[0][0] + m[0][1] * c[1][0] + m[0][2] * c[2][0];
  for (auto &row : c)
    for (auto &v : row) v /= det;
  return c;
}

// affine map of the cell change b0 -> b1 (b1's tilts as given, unflipped)
inline Mat3 strain(const Box &b0, const Box &b1)
{
  return mul(hmat(b1.h), inverse(hmat(b0.h)));
}

inline double norm(const Vec3 &v)
{
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}
inline Vec3 sub(const Vec3 &a, const Vec3 &b)
{
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

inline Vec3 node(const std::vector<double> &u, int id)
{
  return {u[3 * (id - 1)], u[3 * (id - 1) + 1], u[3 * (id - 1) + 2]};
}

/* unwrapped positions in atom-ID order (same on all ranks) */
inline std::vector<double> unwrapped(Lammps &L)
{
  const int n = L.natoms();
  std::vector<double> x(3 * n);
  std::vector<int> im(3 * n);
  lammps_gather_atoms(L.lmp, (char *) "x", 1, 3, x.data());
  lammps_gather_atoms(L.lmp, (char *) "image", 0, 3, im.data());
  const Mat3 H = hmat(L.lmp->domain->h);
  for (int i = 0; i < n; i++) {
    const Vec3 img = {(double) im[3 * i], (double) im[3 * i + 1], (double) im[3 * i + 2]};
    const Vec3 s = mul(H, img);
    for (int d = 0; d < 3; d++) x[3 * i + d] += s[d];
  }
  return x;
}

/* box lo..hi, optional tilts (yz, xz, xy), zero bond and angle styles: only
   the fix moves atoms */
inline void make_box(Lammps &L, const Vec3 &hi, const Vec3 &tilt, const std::string &procs = "")
{
  if (!procs.empty()) L.cmd("processors " + procs);
  FiberTest::fiber_box(L, {0, 0, 0}, hi, "p p p");
  if (tilt[0] != 0.0 || tilt[1] != 0.0 || tilt[2] != 0.0)
    L.cmds({"change_box all triclinic",
            fmt::format("change_box all yz final {:.17g} xz final {:.17g} xy final {:.17g}",
                        tilt[0], tilt[1], tilt[2])});
  L.cmds({"bond_style zero", "bond_coeff 1 1.0", "angle_style zero", "angle_coeff 1",
          "special_bonds lj 0 1 1"});
}

/* nf random bent fibers of 3..6 segments (lengths 1 +- 0.2, bends up to
   1.2 rad) starting anywhere in the cell, so many cross the periodic
   boundaries; image flags are set so that the unwrapped fibers are whole.
   Returns the fibers; *u0 gets the intended unwrapped nodes. */
inline std::vector<Fiber> add_fibers(Lammps &L, int nf, unsigned seed,
                                     std::vector<double> *u0 = nullptr)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Fiber> fibers;
  std::vector<Vec3> all;
  for (int m = 1; m <= nf; m++) {
    const Box b = box_of(L);
    const Vec3 lam = {u(rng), u(rng), u(rng)};
    Vec3 start = mul(hmat(b.h), lam);
    for (int d = 0; d < 3; d++) start[d] += b.lo[d];
    auto nodes = FiberTest::random_fiber(rng, start, 3 + m % 4, 1.0, 0.2, 1.2);
    const int first = FiberTest::add_fiber(L, nodes, m);
    fibers.push_back({first, (int) nodes.size()});
    for (auto &p : nodes) all.push_back(p);
  }
  // image flags: intended position minus the wrapped one, in cell vectors
  const Box b = box_of(L);
  const Mat3 Hi = inverse(hmat(b.h));
  const auto x = L.gather3("x");
  for (size_t i = 0; i < all.size(); i++) {
    const Vec3 s = mul(Hi, sub(all[i], node(x, (int) i + 1)));
    const long ix = std::lround(s[0]), iy = std::lround(s[1]), iz = std::lround(s[2]);
    if (ix || iy || iz) L.cmd(fmt::format("set atom {} image {} {} {}", i + 1, ix, iy, iz));
  }
  if (u0) {
    u0->clear();
    for (auto &p : all)
      for (int d = 0; d < 3; d++) u0->push_back(p[d]);
  }
  return fibers;
}

inline Vec3 centre(const std::vector<double> &u, const Fiber &f)
{
  Vec3 c{0, 0, 0};
  for (int k = 0; k < f.n; k++)
    for (int d = 0; d < 3; d++) c[d] += u[3 * (f.first - 1 + k) + d];
  for (auto &v : c) v /= f.n;
  return c;
}

inline Vec3 endvec(const std::vector<double> &u, const Fiber &f)
{
  return sub(node(u, f.first + f.n - 1), node(u, f.first));
}

// rotation by the smallest angle taking direction a to direction b
// (axis-angle, independent of the package's Rodrigues form)
inline Mat3 min_rotation(const Vec3 &a, const Vec3 &b)
{
  const double na = norm(a), nb = norm(b);
  const Vec3 ah = {a[0] / na, a[1] / na, a[2] / na}, bh = {b[0] / nb, b[1] / nb, b[2] / nb};
  Vec3 k = {ah[1] * bh[2] - ah[2] * bh[1], ah[2] * bh[0] - ah[0] * bh[2],
            ah[0] * bh[1] - ah[1] * bh[0]};
  const double s = norm(k), c = ah[0] * bh[0] + ah[1] * bh[1] + ah[2] * bh[2];
  Mat3 R{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  if (s == 0.0) return R;
  for (auto &v : k) v /= s;
  const double th = std::atan2(s, c), ct = std::cos(th), st = std::sin(th);
  const Mat3 K{{{0, -k[2], k[1]}, {k[2], 0, -k[0]}, {-k[1], k[0], 0}}};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      R[i][j] = ct * (i == j ? 1.0 : 0.0) + st * K[i][j] + (1.0 - ct) * k[i] * k[j];
  return R;
}

struct AffineErrors {
  double centre = 0, direction = 0, shape = 0, angle = 0, rotation = 0;
};

// every measure of the rigid affine move within tol
inline void expect_affine(const AffineErrors &e, double tol, const std::string &what)
{
  EXPECT_LT(e.centre, tol) << what;
  EXPECT_LT(e.direction, tol) << what;
  EXPECT_LT(e.shape, tol) << what;
  EXPECT_LT(e.angle, tol) << what;
  EXPECT_LT(e.rotation, tol) << what;
}

/* how far u1 is from the rigid affine move of u0 under the cell change
   (A, lo0 -> lo1): centre error, direction error (unit vectors), largest
   change of any node-to-node distance and of any bend angle, and distance of
   the nodes from c1 + R (u0 - c0) with R the minimal rotation */
inline AffineErrors affine_errors(const std::vector<Fiber> &fibers, const std::vector<double> &u0,
                                  const std::vector<double> &u1, const Mat3 &A, const Vec3 &lo0,
                                  const Vec3 &lo1)
{
  AffineErrors e;
  for (const auto &f : fibers) {
    const Vec3 c0 = centre(u0, f), c1 = centre(u1, f);
    Vec3 want = mul(A, sub(c0, lo0));
    for (int d = 0; d < 3; d++) want[d] += lo1[d];
    e.centre = std::max(e.centre, norm(sub(c1, want)));
    const Vec3 e0 = endvec(u0, f), e1 = endvec(u1, f), ae = mul(A, e0);
    const double n1 = norm(e1), na = norm(ae);
    e.direction =
        std::max(e.direction,
                 norm({e1[0] / n1 - ae[0] / na, e1[1] / n1 - ae[1] / na, e1[2] / n1 - ae[2] / na}));
    for (int i = 0; i < f.n; i++)
      for (int j = i + 1; j < f.n; j++) {
        const double d0 = norm(sub(node(u0, f.first + i), node(u0, f.first + j)));
        const double d1 = norm(sub(node(u1, f.first + i), node(u1, f.first + j)));
        e.shape = std::max(e.shape, std::fabs(d1 - d0));
      }
    auto bend = [&](const std::vector<double> &u, int k) {
      const Vec3 a = sub(node(u, f.first + k), node(u, f.first + k - 1));
      const Vec3 b = sub(node(u, f.first + k + 1), node(u, f.first + k));
      const Vec3 x = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                      a[0] * b[1] - a[1] * b[0]};
      return std::atan2(norm(x), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
    };
    for (int k = 1; k + 1 < f.n; k++)
      e.angle = std::max(e.angle, std::fabs(bend(u1, k) - bend(u0, k)));
    const Mat3 R = min_rotation(e0, ae);
    for (int k = 0; k < f.n; k++) {
      Vec3 p = mul(R, sub(node(u0, f.first + k), c0));
      for (int d = 0; d < 3; d++) p[d] += c1[d];
      e.rotation = std::max(e.rotation, norm(sub(node(u1, f.first + k), p)));
    }
  }
  return e;
}

inline double fix_scalar(Lammps &L, const char *id)
{
  auto *v = (double *) lammps_extract_fix(L.lmp, id, LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR, 0, 0);
  if (!v) return NAN;
  const double r = *v;
  lammps_free(v);
  return r;
}

inline int me()
{
  int r;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

inline void report(const char *what, const AffineErrors &e)
{
  if (me() == 0)
    std::printf("  %s: centre %.3g direction %.3g distances %.3g angles %.3g rotation %.3g\n", what,
                e.centre, e.direction, e.shape, e.angle, e.rotation);
}

}    // namespace AffineTest

#endif
