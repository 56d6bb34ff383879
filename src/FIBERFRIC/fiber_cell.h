/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   The cell algebra of fix fiber/affine as pure functions on plain arrays,
   with no LAMMPS types, so that it can be unit-tested on its own: the
   periodic cell as a matrix, the affine map of a cell change with tilt
   flips removed, and the rotation that carries a fiber's end-to-end
   direction to its affine image. A cell is given as LAMMPS's
   h = (xprd, yprd, zprd, yz, xz, xy): the columns of the upper-triangular
   matrix H are the cell's edge vectors.
------------------------------------------------------------------------- */

#ifndef LMP_FIBER_CELL_H
#define LMP_FIBER_CELL_H

#include "fiber_geometry.h"

#include <cmath>

namespace FiberCell {

inline void cell_matrix(const double h[6], double H[3][3])
{
  H[0][0] = h[0];
  H[0][1] = h[5];
  H[0][2] = h[4];
  H[1][0] = 0.0;
  H[1][1] = h[1];
  H[1][2] = h[3];
  H[2][0] = 0.0;
  H[2][1] = 0.0;
  H[2][2] = h[2];
}

inline void matvec(const double M[3][3], const double v[3], double r[3])
{
  for (int i = 0; i < 3; i++) r[i] = M[i][0] * v[0] + M[i][1] * v[1] + M[i][2] * v[2];
}

inline void matmul(const double A[3][3], const double B[3][3], double C[3][3])
{
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) C[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
}

// inverse of an upper-triangular cell matrix
inline void cell_inverse(const double H[3][3], double Hi[3][3])
{
  Hi[0][0] = 1.0 / H[0][0];
  Hi[1][1] = 1.0 / H[1][1];
  Hi[2][2] = 1.0 / H[2][2];
  Hi[0][1] = -H[0][1] * Hi[0][0] * Hi[1][1];
  Hi[1][2] = -H[1][2] * Hi[1][1] * Hi[2][2];
  Hi[0][2] = (H[0][1] * H[1][2] - H[0][2] * H[1][1]) * Hi[0][0] * Hi[1][1] * Hi[2][2];
  Hi[1][0] = Hi[2][0] = Hi[2][1] = 0.0;
}

/* A tilt flip (LAMMPS fix deform, change_box) swaps a cell edge for another
   edge of the same lattice. Remove from hnew the lattice shifts that make its
   tilts jump relative to hold, so that hold -> hnew is the physical strain
   (any real strain step is far less than half a cell). */
inline void unflip_tilts(const double hold[6], double hnew[6])
{
  const double p = std::round((hnew[3] - hold[3]) / hnew[1]);    // yz by yprd, drags xz by xy
  hnew[3] -= p * hnew[1];
  hnew[4] -= p * hnew[5];
  hnew[4] -= std::round((hnew[4] - hold[4]) / hnew[0]) * hnew[0];    // xz by xprd
  hnew[5] -= std::round((hnew[5] - hold[5]) / hnew[0]) * hnew[0];    // xy by xprd
}

/* Inverse Ai = Hold Hnew^-1 of the affine map of the cell change
   hold -> hnew, flips removed: a point u of the old cell went to
   u' = lonew + A (u - loold), so u - loold = Ai (u' - lonew). */
inline void inverse_cell_strain(const double hold[6], const double hnew[6], double Ai[3][3])
{
  double hn[6] = {hnew[0], hnew[1], hnew[2], hnew[3], hnew[4], hnew[5]};
  unflip_tilts(hold, hn);
  double Ho[3][3], Hn[3][3], Hni[3][3];
  cell_matrix(hold, Ho);
  cell_matrix(hn, Hn);
  cell_inverse(Hn, Hni);
  matmul(Ho, Hni, Ai);
}

/* Rotation R taking the direction of a to the direction of b (Rodrigues,
   about a x b). Identity if either is zero or they are parallel; a and b
   antiparallel has no unique answer and gives the half turn about a
   perpendicular. */
inline void rotation_between(const double a[3], const double b[3], double R[3][3])
{
  using FiberGeometry::cross;
  using FiberGeometry::dot;
  using FiberGeometry::perpendicular;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) R[i][j] = (i == j) ? 1.0 : 0.0;
  const double na = std::sqrt(dot(a, a)), nb = std::sqrt(dot(b, b));
  if (na == 0.0 || nb == 0.0) return;
  double ah[3], bh[3], v[3];
  for (int k = 0; k < 3; k++) {
    ah[k] = a[k] / na;
    bh[k] = b[k] / nb;
  }
  cross(ah, bh, v);
  // 1 + cos = |ah + bh|^2 / 2, without the cancellation of 1 + ah.bh
  double h2 = 0.0;
  for (int k = 0; k < 3; k++) h2 += (ah[k] + bh[k]) * (ah[k] + bh[k]);
  const double opc = 0.5 * h2;
  if (opc <= 1.0e-24) {
    double n[3];
    perpendicular(ah, ah, n);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) R[i][j] = 2.0 * n[i] * n[j] - (i == j ? 1.0 : 0.0);
    return;
  }
  const double K[3][3] = {{0.0, -v[2], v[1]}, {v[2], 0.0, -v[0]}, {-v[1], v[0], 0.0}};
  double K2[3][3];
  matmul(K, K, K2);
  const double f = 1.0 / opc;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) R[i][j] += K[i][j] + f * K2[i][j];
}

}    // namespace FiberCell

#endif
