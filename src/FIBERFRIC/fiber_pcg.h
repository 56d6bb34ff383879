/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   The linear algebra of min_style fiber/newton, apart from LAMMPS: the
   Levenberg-Marquardt system (H + sigma I) p = -g solved by conjugate
   gradients, preconditioned by the diagonal blocks of H + sigma I over
   groups of nodes (the nodes of one fiber: its stretching and bending, the
   stiff part of H, are inverted exactly). H is kept as 3x3 blocks between
   nodes, as the force styles give it: one index per 9 entries, summed where
   the styles repeat a block. CG needs only products with H, whose cost
   grows with its blocks, where a factor of H fills in almost completely
   when fibers span the cell. Pure functions on Eigen types, no LAMMPS
   types.
------------------------------------------------------------------------- */

#ifndef LMP_FIBER_PCG_H
#define LMP_FIBER_PCG_H

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace FiberPCG {

using Vector = Eigen::VectorXd;

/* A symmetric matrix of 3x3 blocks between n nodes, rows in node order and
   each row's blocks in column order, from a list of blocks of LIST doubles
   each (row node, column node, 9 entries row-major), nodes numbered from
   base (1 for atom IDs); repeats are summed. Every row holds its diagonal
   block. */
class BlockMatrix {
 public:
  static constexpr int LIST = 11;

  BlockMatrix(int n, const std::vector<double> &list, int base) : start(n + 1, 0), diag(n)
  {
    std::vector<std::vector<std::pair<int, int>>> rows(n);    // (column, block)
    for (size_t b = 0; b < list.size(); b += LIST)
      rows[(int) list[b] - base].emplace_back((int) list[b + 1] - base, (int) b);
    for (int i = 0; i < n; i++) {
      std::vector<std::pair<int, int>> &r = rows[i];
      r.emplace_back(i, -1);    // the diagonal block, zero if no term gives it
      std::sort(r.begin(), r.end());
      for (size_t k = 0; k < r.size(); k++) {
        if (k == 0 || r[k].first != r[k - 1].first) {
          if (r[k].first == i) diag[i] = (int) col.size();
          col.push_back(r[k].first);
          val.resize(val.size() + 9, 0.0);
        }
        if (r[k].second >= 0)
          for (int e = 0; e < 9; e++) val[val.size() - 9 + e] += list[r[k].second + 2 + e];
      }
      start[i + 1] = (int) col.size();
    }
  }

  int nodes() const { return (int) diag.size(); }
  int row_begin(int i) const { return start[i]; }
  int row_end(int i) const { return start[i + 1]; }
  int column(int k) const { return col[k]; }
  const double *block(int k) const { return &val[9 * k]; }
  const double *diagonal(int i) const { return block(diag[i]); }

  // y = (H + sigma I) x
  Vector times(const Vector &x, double sigma) const
  {
    Vector y(x.size());
    for (int i = 0; i < nodes(); i++) {
      double yi[3] = {sigma * x[3 * i], sigma * x[3 * i + 1], sigma * x[3 * i + 2]};
      for (int k = start[i]; k < start[i + 1]; k++) {
        const double *a = &val[9 * k];
        const double *xj = &x[3 * col[k]];
        for (int r = 0; r < 3; r++)
          yi[r] += a[3 * r] * xj[0] + a[3 * r + 1] * xj[1] + a[3 * r + 2] * xj[2];
      }
      for (int r = 0; r < 3; r++) y[3 * i + r] = yi[r];
    }
    return y;
  }

  // the mean of the diagonal
  double mean_diagonal() const
  {
    double trace = 0.0;
    for (int i = 0; i < nodes(); i++) trace += diagonal(i)[0] + diagonal(i)[4] + diagonal(i)[8];
    return nodes() ? trace / (3 * nodes()) : 0.0;
  }

 private:
  std::vector<int> start, col, diag;
  std::vector<double> val;
};

// diagonal shift of every block relative to its mean diagonal (it keeps a
// free fiber's rigid motions finite), and its growth while the block is not
// positive definite
static constexpr double BLOCK_SHIFT = 1.0e-8;
static constexpr double BLOCK_SHIFT_UP = 10.0;

/* M = the diagonal blocks of H + sigma I over groups of nodes (group[i] in
   0 .. ngroup-1), each shifted by a multiple of its mean diagonal until it
   is positive definite: a fiber's stretching and bending, the stiff part
   of H, are then inverted exactly, and its rigid motions (zero modes of
   the fiber alone) stay finite. */
class BlockJacobi {
 public:
  BlockJacobi(const BlockMatrix &H, double sigma, const std::vector<int> &group, int ngroup) :
      index(ngroup), factor(ngroup)
  {
    std::vector<int> local(group.size());
    for (int i = 0; i < (int) group.size(); i++) {
      local[i] = (int) index[group[i]].size();
      index[group[i]].push_back(i);
    }
    for (int g = 0; g < ngroup; g++) {
      const int m = 3 * (int) index[g].size();
      Eigen::MatrixXd B = sigma * Eigen::MatrixXd::Identity(m, m);
      for (int a = 0; a < (int) index[g].size(); a++)
        for (int k = H.row_begin(index[g][a]); k < H.row_end(index[g][a]); k++) {
          const int j = H.column(k);
          if (group[j] != g) continue;
          for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) B(3 * a + r, 3 * local[j] + c) += H.block(k)[3 * r + c];
        }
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
      const int m = 3 * (int) index[g].size();
      Vector rg(m);
      for (int a = 0; a < m; a++) rg[a] = r[3 * index[g][a / 3] + a % 3];
      const Vector yg = factor[g].solve(rg);
      for (int a = 0; a < m; a++) y[3 * index[g][a / 3] + a % 3] = yg[a];
    }
    return y;
  }

 private:
  std::vector<std::vector<int>> index;    // the nodes of each group
  std::vector<Eigen::LLT<Eigen::MatrixXd>> factor;
};

// the result of a solve, with what the caller's quadratic model needs
struct Step {
  Vector p;
  double gp, pHp;    // g.p and p.H p (H without the shift)
  int iterations;    // products with H
  bool negative;     // H + sigma I has non-positive curvature along a CG direction
};

/* CG on (H + sigma I) p = -g from p = 0, preconditioned by M, to |r| <= tol
   or maxit products; it stops at the first direction of non-positive
   curvature (then H + sigma I is no model with a minimum: the caller
   raises sigma) */
inline Step solve(const BlockMatrix &H, double sigma, const BlockJacobi &M, const Vector &g,
                  double tol, int maxit)
{
  const int n = (int) g.size();
  Step s{Vector::Zero(n), 0.0, 0.0, 0, false};
  Vector r = g, y = M.apply(r), d = -y;
  double ry = r.dot(y);
  while (r.norm() > tol && s.iterations < maxit) {
    const Vector Ad = H.times(d, sigma);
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
  s.pHp = s.p.dot(H.times(s.p, 0.0));
  return s;
}

}    // namespace FiberPCG

#endif
