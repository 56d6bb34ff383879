/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   fiber_cell.h, the cell algebra of fix fiber/affine: the cell matrix and
   its inverse, the inverse strain of a cell change with and without tilt
   flips, and the rotation between two directions, against the independent
   general 3x3 inverse of test_fix_fiber_affine_common.h. No LAMMPS
   instance; 1e-14 = a few ulps of O(1-10) matrix entries.
------------------------------------------------------------------------- */

#include "test_fix_fiber_affine_common.h"

#include "fiber_cell.h"
#include "fiber_geometry.h"

using namespace AffineTest;
namespace FC = FiberCell;
namespace FG = FiberGeometry;

namespace {

double max_abs(const double a[3][3], const double b[3][3])
{
  double m = 0.0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) m = std::max(m, std::fabs(a[i][j] - b[i][j]));
  return m;
}

const double I3[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

// R orthogonal with det 1 and R a-hat = b-hat; returns the largest error
double rotation_error(const double a[3], const double b[3])
{
  double R[3][3], RtR[3][3], Rt[3][3];
  FC::rotation_between(a, b, R);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) Rt[i][j] = R[j][i];
  FC::matmul(Rt, R, RtR);
  double err = max_abs(RtR, I3);
  const double det = R[0][0] * (R[1][1] * R[2][2] - R[1][2] * R[2][1]) -
      R[0][1] * (R[1][0] * R[2][2] - R[1][2] * R[2][0]) +
      R[0][2] * (R[1][0] * R[2][1] - R[1][1] * R[2][0]);
  err = std::max(err, std::fabs(det - 1.0));
  double ra[3];
  FC::matvec(R, a, ra);
  const double na = std::sqrt(FG::dot(a, a)), nb = std::sqrt(FG::dot(b, b));
  for (int d = 0; d < 3; d++) err = std::max(err, std::fabs(ra[d] / na - b[d] / nb));
  return err;
}

}    // namespace

TEST(FiberAffineKernels, CellInverse)
{
  const double h[6] = {8.0, 7.0, 6.0, 0.6, -0.5, 0.8};
  double H[3][3], Hi[3][3], P[3][3];
  FC::cell_matrix(h, H);
  EXPECT_EQ(H[0][1], 0.8);    // xy above the diagonal: edge b = (xy, yprd, 0)
  EXPECT_EQ(H[0][2], -0.5);
  EXPECT_EQ(H[1][2], 0.6);
  FC::cell_inverse(H, Hi);
  FC::matmul(Hi, H, P);
  EXPECT_LT(max_abs(P, I3), 1e-14);
  FC::matmul(H, Hi, P);
  EXPECT_LT(max_abs(P, I3), 1e-14);
}

TEST(FiberAffineKernels, InverseCellStrainWithAndWithoutFlip)
{
  const double hold[6] = {8.0, 7.0, 6.0, 0.6, -0.5, 3.9};
  // physical strain: x by 0.99, y by 1.01, xy +0.2 (crosses 0.5 xprd), yz, xz small
  const double hnew[6] = {7.92, 7.07, 6.0, 0.65, -0.45, 4.1};
  const Mat3 Aphys = strain(Box{{hold[0], hold[1], hold[2], hold[3], hold[4], hold[5]}, {}},
                            Box{{hnew[0], hnew[1], hnew[2], hnew[3], hnew[4], hnew[5]}, {}});
  const Mat3 Aiphys = inverse(Aphys);
  auto err = [&](const double hn[6]) {
    double Ai[3][3];
    FC::inverse_cell_strain(hold, hn, Ai);
    double m = 0.0;
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) m = std::max(m, std::fabs(Ai[i][j] - Aiphys[i][j]));
    return m;
  };
  EXPECT_LT(err(hnew), 1e-14);
  // the same cell with the tilt flipped, as fix deform leaves it: xy - xprd
  const double flip_minus[6] = {hnew[0], hnew[1], hnew[2], hnew[3], hnew[4], hnew[5] - hnew[0]};
  EXPECT_LT(err(flip_minus), 1e-14);
  const double flip_plus[6] = {hnew[0], hnew[1], hnew[2], hnew[3], hnew[4], hnew[5] + hnew[0]};
  EXPECT_LT(err(flip_plus), 1e-14);
  // xz by xprd, and yz by yprd (which drags xz by xy)
  const double flip_xz[6] = {hnew[0], hnew[1], hnew[2], hnew[3], hnew[4] + hnew[0], hnew[5]};
  EXPECT_LT(err(flip_xz), 1e-14);
  const double flip_yz[6] = {hnew[0],           hnew[1],           hnew[2],
                             hnew[3] - hnew[1], hnew[4] - hnew[5], hnew[5]};
  EXPECT_LT(err(flip_yz), 1e-14);
  // negative control: without unflipping, the flipped cell is a different map
  double Hn[3][3], Hni[3][3], Ho[3][3], Ai[3][3];
  FC::cell_matrix(flip_minus, Hn);
  FC::cell_matrix(hold, Ho);
  FC::cell_inverse(Hn, Hni);
  FC::matmul(Ho, Hni, Ai);
  EXPECT_GT(std::fabs(Ai[0][1] - Aiphys[0][1]), 0.5);
}

TEST(FiberAffineKernels, RotationBetween)
{
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  // the Rodrigues form divides by 1 + cos(a, b): its roundoff grows as
  // eps / (1 + c) towards antiparallel, so the bound is 1e-14 + 4 eps/(1+c)
  // (measured: ~1e-13 for the nearest-antiparallel of 1000 random pairs)
  double worst = 0.0, worst_scaled = 0.0;
  for (int k = 0; k < 1000; k++) {
    const double a[3] = {g(rng), g(rng), g(rng)}, b[3] = {g(rng), g(rng), 3.0 * g(rng)};
    const double c = FG::dot(a, b) / std::sqrt(FG::dot(a, a) * FG::dot(b, b));
    const double e = rotation_error(a, b);
    worst = std::max(worst, e);
    worst_scaled = std::max(worst_scaled, e / (1e-14 + 4 * 2.2e-16 / (1 + c)));
  }
  std::printf("  rotation_between, 1000 random pairs: worst error %.3g (%.2f of bound)\n", worst,
              worst_scaled);
  EXPECT_LT(worst_scaled, 1.0);
  // parallel (different lengths): identity
  const double a[3] = {0.3, -1.2, 0.7}, a2[3] = {0.6, -2.4, 1.4};
  double R[3][3];
  FC::rotation_between(a, a2, R);
  EXPECT_LT(max_abs(R, I3), 1e-15);
  // antiparallel: a proper half turn taking a to -a
  const double am[3] = {-0.3, 1.2, -0.7};
  EXPECT_LT(rotation_error(a, am), 1e-14);
  const double ex[3] = {1, 0, 0}, mex[3] = {-1, 0, 0};
  EXPECT_LT(rotation_error(ex, mex), 1e-15);
  // nearly antiparallel, on both sides of the kernel's 1e-12 switch: the
  // Rodrigues form loses accuracy as 1/(1+c); 1e-6 is what is left of
  // double precision at 1 + c ~ 1e-10 (relative error ~ eps/sqrt(1+c))
  for (double eps : {1e-3, 1e-5, 1e-7, 1e-9}) {
    const double b[3] = {-1.0, eps, 0.0};
    const double e = rotation_error(ex, b);
    std::printf("  nearly antiparallel, eps %g: error %.3g\n", eps, e);
    EXPECT_LT(e, 1e-6) << "eps " << eps;
  }
  // a zero vector: identity
  const double z[3] = {0, 0, 0};
  FC::rotation_between(z, a, R);
  EXPECT_LT(max_abs(R, I3), 0.0 + 1e-300);
}

// accurate near antiparallel too: 1 + cos is taken as |a-hat + b-hat|^2 / 2,
// free of the cancellation of 1 + a-hat.b-hat (an error of eps/(1 + cos),
// 3e-7 at pi - 1e-5, before that change)
TEST(FiberAffineKernels, RotationBetweenNearlyAntiparallelAccurate)
{
  const double ex[3] = {1, 0, 0};
  for (double eps : {1e-3, 1e-4, 1e-5, 1e-6, 1e-7}) {
    const double b[3] = {-1.0, eps, 0.0};
    EXPECT_LT(rotation_error(ex, b), 1e-13) << "eps " << eps;
  }
}
