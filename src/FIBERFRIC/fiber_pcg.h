/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   The linear algebra of min_style fiber/newton, apart from LAMMPS: the
   Levenberg-Marquardt system (H + shift) p = -g solved by conjugate
   gradients, preconditioned by the diagonal blocks of the matrix over
   groups of coordinates (the nodes of one fiber: its stretching and
   bending, the stiff part of H, are inverted exactly). CG needs only
   products with H, whose cost grows with its nonzeros, where a factor of
   H fills in almost completely when fibers span the cell. Pure functions
   on Eigen types, no LAMMPS types.
------------------------------------------------------------------------- */

#ifndef LMP_FIBER_PCG_H
#define LMP_FIBER_PCG_H

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <cmath>
#include <vector>

namespace FiberPCG {

using Matrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
using Vector = Eigen::VectorXd;

// diagonal shift of every block relative to its mean diagonal (it keeps a
// free fiber's rigid motions finite), and its growth while the block is not
// positive definite
static constexpr double BLOCK_SHIFT = 1.0e-8;
static constexpr double BLOCK_SHIFT_UP = 10.0;

/* M = the diagonal blocks of H over groups of coordinates (group[i] in
   0 .. ngroup-1), each shifted by a multiple of its mean diagonal until it
   is positive definite: a fiber's stretching and bending, the stiff part
   of H, are then inverted exactly, and its rigid motions (zero modes of
   the fiber alone) stay finite. */
class BlockJacobi {
 public:
  BlockJacobi(const Matrix &H, const std::vector<int> &group, int ngroup) :
      index(ngroup), factor(ngroup)
  {
    std::vector<int> local(group.size());
    for (int i = 0; i < (int) group.size(); i++) {
      local[i] = (int) index[group[i]].size();
      index[group[i]].push_back(i);
    }
    for (int g = 0; g < ngroup; g++) {
      const int m = (int) index[g].size();
      Eigen::MatrixXd B = Eigen::MatrixXd::Zero(m, m);
      for (int a = 0; a < m; a++)
        for (Matrix::InnerIterator it(H, index[g][a]); it; ++it)
          if (group[it.col()] == g) B(a, local[it.col()]) = it.value();
      double mean = m ? B.trace() / m : 0.0;
      if (mean <= 0.0) {
        B = Eigen::MatrixXd::Identity(m, m);
        mean = 1.0;
      }
      for (double shift = BLOCK_SHIFT * mean;; shift *= BLOCK_SHIFT_UP) {
        factor[g].compute(B + shift * Eigen::MatrixXd::Identity(m, m));
        if (factor[g].info() == Eigen::Success) break;
      }
    }
  }

  // y = M^-1 r
  Vector apply(const Vector &r) const
  {
    Vector y(r.size());
    for (size_t g = 0; g < index.size(); g++) {
      const int m = (int) index[g].size();
      Vector rg(m);
      for (int a = 0; a < m; a++) rg[a] = r[index[g][a]];
      const Vector yg = factor[g].solve(rg);
      for (int a = 0; a < m; a++) y[index[g][a]] = yg[a];
    }
    return y;
  }

 private:
  std::vector<std::vector<int>> index;    // the coordinates of each group
  std::vector<Eigen::LLT<Eigen::MatrixXd>> factor;
};

// the result of a solve, with what the caller's quadratic model needs
struct Step {
  Vector p;
  double gp, pHp;    // g.p and p.A p
  int iterations;    // products with A
  bool negative;     // A has non-positive curvature along a CG direction
};

/* CG on A p = -g from p = 0, preconditioned by M, to |r| <= tol or maxit
   products; it stops at the first direction of non-positive curvature
   (then A is no model with a minimum: the caller shifts it) */
inline Step solve(const Matrix &A, const BlockJacobi &M, const Vector &g, double tol, int maxit)
{
  const int n = (int) g.size();
  Step s{Vector::Zero(n), 0.0, 0.0, 0, false};
  Vector r = g, y = M.apply(r), d = -y;
  double ry = r.dot(y);
  while (r.norm() > tol && s.iterations < maxit) {
    const Vector Ad = A * d;
    s.iterations++;
    const double kappa = d.dot(Ad);
    if (kappa <= 0.0) {
      s.negative = true;
      return s;
    }
    const double alpha = ry / kappa;
    s.p += alpha * d;
    r += alpha * Ad;
    y = M.apply(r);
    const double ry_next = r.dot(y);
    d = -y + (ry_next / ry) * d;
    ry = ry_next;
  }
  s.gp = g.dot(s.p);
  s.pHp = s.p.dot(A * s.p);
  return s;
}

}    // namespace FiberPCG

#endif
