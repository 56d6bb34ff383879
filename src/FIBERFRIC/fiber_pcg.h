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
#include <functional>
#include <map>
#include <utility>
#include <vector>

namespace FiberPCG {

using Vector = Eigen::VectorXd;

/* A matrix of 3x3 blocks between n nodes, rows in node order (each
   row's blocks: see assemble), from a list of blocks of LIST doubles
   each (row node, column node, 9 entries row-major), nodes numbered from
   base (1 for atom IDs); repeats are summed. Every row holds its diagonal
   block. */
class BlockMatrix {
 public:
  static constexpr int LIST = 11;

  BlockMatrix() = default;
  BlockMatrix(int n, const std::vector<double> &list, int base) { assemble(n, list, base); }

  // H from a list as above, in the storage of the last one (a Newton
  // iteration assembles one per step: no allocation once it has grown).
  // A row's blocks: the diagonal, then the others in the order the list
  // first names them.
  void assemble(int n, const std::vector<double> &list, int base)
  {
    // the list's blocks by row (counting sort), with their columns
    const int nlist = (int) (list.size() / LIST);
    first.assign(n + 1, 0);
    for (int b = 0; b < nlist; b++) first[(int) list[LIST * b] - base + 1]++;
    for (int i = 0; i < n; i++) first[i + 1] += first[i];
    entry.resize(nlist);
    fill.assign(first.begin(), first.end() - 1);
    for (int b = 0; b < nlist; b++)
      entry[fill[(int) list[LIST * b] - base]++] = {(int) list[LIST * b + 1] - base, b};

    // the distinct columns of each row, marked in slot (-1: none yet)
    slot.assign(n, -1);
    const auto unmark = [&](int i) {
      slot[i] = -1;
      for (int k = first[i]; k < first[i + 1]; k++) slot[entry[k].first] = -1;
    };
    start.assign(n + 1, 0);
    for (int i = 0; i < n; i++) {
      int distinct = 1;
      slot[i] = 0;
      for (int k = first[i]; k < first[i + 1]; k++)
        if (slot[entry[k].first] < 0) slot[entry[k].first] = distinct++;
      start[i + 1] = start[i] + distinct;
      unmark(i);
    }
    col.resize(start[n]);
    val.assign(9 * (size_t) start[n], 0.0);
    diag.resize(n);
    for (int i = 0; i < n; i++) {
      int next = start[i];
      diag[i] = next;
      col[next] = i;
      slot[i] = next++;
      for (int k = first[i]; k < first[i + 1]; k++) {
        const int j = entry[k].first;
        if (slot[j] < 0) {
          col[next] = j;
          slot[j] = next++;
        }
        const double *block = &list[(size_t) LIST * entry[k].second + 2];
        double *to = &val[9 * (size_t) slot[j]];
        for (int e = 0; e < 9; e++) to[e] += block[e];
      }
      unmark(i);
    }
  }

  int nodes() const { return (int) diag.size(); }
  int row_begin(int i) const { return start[i]; }
  int row_end(int i) const { return start[i + 1]; }
  int column(int k) const { return col[k]; }
  const double *block(int k) const { return &val[9 * k]; }
  const double *diagonal(int i) const { return block(diag[i]); }

  /* Products split over processes that each hold all of H and x: this
     one computes rows [first, last) of y and share(y) fills in the other
     processes' rows. Each row is the same sum in the same order as
     unsplit, so y is the same to the bit. */
  void split(int first, int last, std::function<void(Vector &)> share_rows)
  {
    row0 = first;
    row1 = last;
    share = std::move(share_rows);
  }
  // rows [first, last) of part `part` of `parts`: equal shares of blocks
  std::pair<int, int> rows_of(int part, int parts) const
  {
    const auto at = [&](int p) {
      const long target = (long) start.back() * p / parts;
      return (int) (std::lower_bound(start.begin(), start.end() - 1, target) - start.begin());
    };
    return {at(part), part + 1 == parts ? nodes() : at(part + 1)};
  }

  // y = (H + sigma I) x
  Vector times(const Vector &x, double sigma) const
  {
    Vector y(x.size());
    const int last = share ? row1 : nodes();
    for (int i = share ? row0 : 0; i < last; i++) {
      double yi[3] = {sigma * x[3 * i], sigma * x[3 * i + 1], sigma * x[3 * i + 2]};
      for (int k = start[i]; k < start[i + 1]; k++) {
        const double *a = &val[9 * k];
        const double *xj = &x[3 * col[k]];
        for (int r = 0; r < 3; r++)
          yi[r] += a[3 * r] * xj[0] + a[3 * r + 1] * xj[1] + a[3 * r + 2] * xj[2];
      }
      for (int r = 0; r < 3; r++) y[3 * i + r] = yi[r];
    }
    if (share) share(y);
    return y;
  }

  // y = H^T x (every process all of it: a Cauchy step's rare product)
  Vector times_transpose(const Vector &x) const
  {
    Vector y = Vector::Zero(x.size());
    for (int i = 0; i < nodes(); i++) {
      const double *xi = &x[3 * i];
      for (int k = start[i]; k < start[i + 1]; k++) {
        const double *a = &val[9 * k];
        double *yj = &y[3 * col[k]];
        for (int c = 0; c < 3; c++) yj[c] += a[c] * xi[0] + a[3 + c] * xi[1] + a[6 + c] * xi[2];
      }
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
  std::vector<int> first, fill, slot;        // assemble's scratch, kept with its storage
  std::vector<std::pair<int, int>> entry;    // (column, list block) by row
  int row0 = 0, row1 = 0;
  std::function<void(Vector &)> share;    // none: not split
};

// diagonal shift of every block relative to its mean diagonal (it keeps a
// free fiber's rigid motions finite), and its growth while the block is not
// positive definite
static constexpr double BLOCK_SHIFT = 1.0e-8;
static constexpr double BLOCK_SHIFT_UP = 10.0;

/* the groups of nodes 0 .. n-1 for BlockJacobi from records of `stride`
   values each, the node's number (from 1) first and its fiber's ID at
   `offset`: one group per distinct ID, numbered in order of appearance;
   returns the number of groups */
inline int fiber_groups(const std::vector<double> &records, int stride, int offset, int n,
                        std::vector<int> &group)
{
  group.assign(n, 0);
  std::map<double, int> fiber;
  for (size_t k = 0; k + stride <= records.size(); k += stride)
    group[(int) records[k] - 1] =
        fiber.emplace(records[k + offset], (int) fiber.size()).first->second;
  return (int) fiber.size();
}

/* M = the diagonal blocks of H + sigma I over groups of nodes (group[i] in
   0 .. ngroup-1), each shifted by a multiple of its mean diagonal until it
   is positive definite: a fiber's stretching and bending, the stiff part
   of H, are then inverted exactly, and its rigid motions (zero modes of
   the fiber alone) stay finite. Where H is not symmetric (symmetric
   false) M is made of the blocks' symmetric parts. The inverses are kept
   explicitly: CG applies them once per product, and a dense product of a
   fiber's size costs less than its two triangular solves. */
class BlockJacobi {
 public:
  BlockJacobi(const BlockMatrix &H, double sigma, const std::vector<int> &group, int ngroup,
              bool symmetric = true) :
      first(ngroup + 1, 0),
      node(group.size())
  {
    for (int g : group) first[g + 1]++;
    for (int g = 0; g < ngroup; g++) first[g + 1] += first[g];
    std::vector<int> fill(first.begin(), first.end() - 1), local(group.size());
    for (int i = 0; i < (int) group.size(); i++) {
      local[i] = fill[group[i]] - first[group[i]];
      node[fill[group[i]]++] = i;
    }
    size_t offset = 0;
    inverse_start.resize(ngroup + 1, 0);
    for (int g = 0; g < ngroup; g++) {
      const int m = 3 * (first[g + 1] - first[g]);
      offset += (size_t) m * m;
      inverse_start[g + 1] = offset;
      mmax = std::max(mmax, m);
    }
    inverse.resize(offset);
    for (int g = 0; g < ngroup; g++) {
      const int m = 3 * (first[g + 1] - first[g]);
      Eigen::MatrixXd B = sigma * Eigen::MatrixXd::Identity(m, m);
      for (int a = 0; a < m / 3; a++)
        for (int k = H.row_begin(node[first[g] + a]); k < H.row_end(node[first[g] + a]); k++) {
          const int j = H.column(k);
          if (group[j] != g) continue;
          for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) B(3 * a + r, 3 * local[j] + c) += H.block(k)[3 * r + c];
        }
      if (!symmetric) B = (0.5 * (B + B.transpose())).eval();
      double mean = m ? B.trace() / m : 0.0;
      if (mean <= 0.0) {
        B = Eigen::MatrixXd::Identity(m, m);
        mean = 1.0;
      }
      Eigen::LLT<Eigen::MatrixXd> factor;
      for (double shift = BLOCK_SHIFT * mean;; shift *= BLOCK_SHIFT_UP) {
        factor.compute(B + shift * Eigen::MatrixXd::Identity(m, m));
        if (factor.info() == Eigen::Success) break;
      }
      Eigen::Map<Eigen::MatrixXd>(&inverse[inverse_start[g]], m, m) =
          factor.solve(Eigen::MatrixXd::Identity(m, m));
    }
  }

  // y = M^-1 r
  Vector apply(const Vector &r) const
  {
    Vector y(r.size());
    std::vector<double> rg(mmax), yg(mmax);
    for (size_t g = 0; g + 1 < first.size(); g++) {
      const int *nodes = &node[first[g]];
      const int n = first[g + 1] - first[g], m = 3 * n;
      for (int a = 0; a < n; a++)
        for (int d = 0; d < 3; d++) rg[3 * a + d] = r[3 * nodes[a] + d];
      const double *inv = &inverse[inverse_start[g]];    // symmetric: row c is column c
      for (int c = 0; c < m; c++) {
        double sum = 0.0;
        for (int a = 0; a < m; a++) sum += inv[(size_t) c * m + a] * rg[a];
        yg[c] = sum;
      }
      for (int a = 0; a < n; a++)
        for (int d = 0; d < 3; d++) y[3 * nodes[a] + d] = yg[3 * a + d];
    }
    return y;
  }

 private:
  std::vector<int> first, node;    // the nodes of group g: node[first[g] .. first[g+1]-1]
  std::vector<size_t> inverse_start;
  std::vector<double> inverse;    // each group's inverse, m x m
  int mmax = 0;                   // the largest m
};

// the result of a solve, with what the caller's models need
struct Step {
  Vector p;
  double gp, pHp;     // g.p and p.H p (H without the shift): the energy's model
  double gHp, Hp2;    // g.Hp and |Hp|^2: the model of |g|^2, |g + Hp|^2
  int iterations;     // products with H
  bool negative;      // H + sigma I has non-positive curvature along a CG direction
};

// the models' terms of a solution p
inline void model_terms(const BlockMatrix &H, const Vector &g, Step &s)
{
  const Vector Hp = H.times(s.p, 0.0);
  s.gp = g.dot(s.p);
  s.pHp = s.p.dot(Hp);
  s.gHp = g.dot(Hp);
  s.Hp2 = Hp.squaredNorm();
}

/* CG on (H + sigma I) p = -g from p = 0, preconditioned by M, to |r| <= tol
   or maxit products; it stops at the first direction of non-positive
   curvature (then H + sigma I is no model with a minimum: the caller
   raises sigma) */
inline Step solve(const BlockMatrix &H, double sigma, const BlockJacobi &M, const Vector &g,
                  double tol, int maxit)
{
  const int n = (int) g.size();
  Step s{Vector::Zero(n), 0.0, 0.0, 0.0, 0.0, 0, false};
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
  model_terms(H, g, s);
  return s;
}

/* The Cauchy step of |g + H p|^2: its minimum along its steepest descent
   -H^T g, a decrease of |H^T g|^4 / |H H^T g|^2 whatever H is (zero only
   where H^T g is) */
inline Step cauchy(const BlockMatrix &H, const Vector &g)
{
  const Vector d = -H.times_transpose(g), Hd = H.times(d, 0.0);
  const double hd2 = Hd.squaredNorm();
  Step s{hd2 > 0.0 ? Vector(d * (d.squaredNorm() / hd2)) : Vector(Vector::Zero(g.size())),
         0.0,
         0.0,
         0.0,
         0.0,
         3,    // products: H^T g, H d and the model's
         false};
  model_terms(H, g, s);
  return s;
}

/* GMRES(restart) on (H + sigma I) p = -g from p = x0 (or 0), preconditioned
   by M from the right (so that |r| is the true residual's norm; M is fixed,
   so p = M (V y) needs no preconditioned basis), to |r| <= tol or maxit
   products; H need not be symmetric. Modified Gram-Schmidt and
   Givens rotations (Saad, Iterative Methods for Sparse Linear Systems,
   6.5). negative is never set: the caller judges p by its model of |g|^2.
   A start x0 near the solution (the solution of a system that differs in
   a few blocks) leaves the Krylov space only its correction to find. */
inline Step gmres(const BlockMatrix &H, double sigma, const BlockJacobi &M, const Vector &g,
                  double tol, int maxit, int restart, const Vector *x0 = nullptr)
{
  const int n = (int) g.size();
  Step s{x0 ? *x0 : Vector(Vector::Zero(n)), 0.0, 0.0, 0.0, 0.0, 0, false};
  Vector r = -g;
  if (x0) {
    r -= H.times(*x0, sigma);
    s.iterations++;
  }
  double beta = r.norm();
  std::vector<Vector> V;
  while (beta > tol && s.iterations < maxit) {
    V.assign(1, r / beta);
    // a cycle holds at most the products left (at least one: the loop's test)
    const int m = std::min(restart, maxit - s.iterations);
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(m + 1, m);
    Vector cs(m), sn(m), e = Vector::Zero(m + 1);
    e[0] = beta;
    int j = 0;
    while (j < m && s.iterations < maxit) {
      Vector w = H.times(M.apply(V[j]), sigma);
      s.iterations++;
      for (int i = 0; i <= j; i++) {
        R(i, j) = w.dot(V[i]);
        w -= R(i, j) * V[i];
      }
      const double wnorm = w.norm();
      for (int i = 0; i < j; i++) {
        const double t = cs[i] * R(i, j) + sn[i] * R(i + 1, j);
        R(i + 1, j) = -sn[i] * R(i, j) + cs[i] * R(i + 1, j);
        R(i, j) = t;
      }
      const double den = std::hypot(R(j, j), wnorm);
      if (den == 0.0) break;    // the Krylov space holds the solution already
      cs[j] = R(j, j) / den;
      sn[j] = wnorm / den;
      R(j, j) = den;
      e[j + 1] = -sn[j] * e[j];
      e[j] *= cs[j];
      j++;
      if (std::fabs(e[j]) <= tol || wnorm == 0.0) break;
      V.push_back(w / wnorm);
    }
    if (j == 0) break;
    const Vector y = R.topLeftCorner(j, j).triangularView<Eigen::Upper>().solve(e.head(j));
    Vector u = Vector::Zero(n);
    for (int i = 0; i < j; i++) u += y[i] * V[i];
    s.p += M.apply(u);
    r = -g - H.times(s.p, sigma);
    s.iterations++;
    const double last = beta;
    beta = r.norm();
    if (beta >= last) break;    // stagnation: a restart would repeat the cycle
  }
  model_terms(H, g, s);
  return s;
}

}    // namespace FiberPCG

#endif
