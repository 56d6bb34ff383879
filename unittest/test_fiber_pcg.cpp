/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   fiber_pcg.h on small dense problems with known answers: the block
   preconditioner inverts a block-diagonal H in one CG step (up to its
   shift of 1e-8), CG solves H p = -g of a positive definite H to its
   tolerance within N products and returns the model's terms g.p and p.H
   p, and an indefinite H is reported while its blocks are made positive
   definite. Tolerances: the CG tolerance where CG stops on it, 1e-12
   relative for the rounding of the model's terms in 30 x 30 systems.
------------------------------------------------------------------------- */

#include "fiber_pcg.h"

#include <gtest/gtest.h>

#include <random>

using namespace FiberPCG;

namespace {

constexpr int N = 30;    // 10 nodes, 3 coordinates each; groups of 2 or 3 nodes

std::vector<int> groups()
{
  std::vector<int> g(N);
  for (int i = 0; i < N; i++) g[i] = (i / 3) < 4 ? (i / 3) / 2 : 2 + ((i / 3) - 4) / 3;
  return g;
}

// a random symmetric matrix with the given eigenvalue range, restricted to
// the blocks of the groups when block_only
Matrix random_matrix(double lo, double hi, bool block_only, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd A(N, N);
  for (int i = 0; i < N; i++)
    for (int j = 0; j < N; j++) A(i, j) = u(gen);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(A);
  const Eigen::MatrixXd Q = qr.householderQ();
  Eigen::VectorXd lambda(N);
  for (int i = 0; i < N; i++) lambda[i] = lo + (hi - lo) * i / (N - 1.0);
  Eigen::MatrixXd H = Q * lambda.asDiagonal() * Q.transpose();
  const std::vector<int> g = groups();
  if (block_only) {
    for (int i = 0; i < N; i++)
      for (int j = 0; j < N; j++)
        if (g[i] != g[j]) H(i, j) = 0.0;
    H.diagonal().array() += 2.0 * std::fabs(lo);    // keep it positive definite
  }
  return H.sparseView();
}

Vector random_vector(unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector v(N);
  for (int i = 0; i < N; i++) v[i] = u(gen);
  return v;
}

double model(const Matrix &H, const Vector &g, const Vector &p)
{
  return g.dot(p) + 0.5 * p.dot(H * p);
}

}    // namespace

TEST(FiberPCG, BlockDiagonalIsSolvedInOneProduct)
{
  const Matrix H = random_matrix(0.5, 4.0, true, 1);
  const BlockJacobi M(H, groups(), 5);
  const Vector g = random_vector(2);
  // the shift of 1e-8 leaves a residual of that order after one step
  const Step s = solve(H, M, g, 1e-6 * g.norm(), 100);
  EXPECT_EQ(s.iterations, 1);
  EXPECT_FALSE(s.negative);
  const Vector exact = -Eigen::MatrixXd(H).ldlt().solve(g);
  EXPECT_LT((s.p - exact).norm(), 1e-6 * exact.norm());
}

TEST(FiberPCG, SolvesAPositiveDefiniteSystem)
{
  const Matrix H = random_matrix(0.1, 10.0, false, 3);
  const BlockJacobi M(H, groups(), 5);
  const Vector g = random_vector(4);
  const double tol = 1e-9 * g.norm();
  const Step s = solve(H, M, g, tol, 200);
  EXPECT_FALSE(s.negative);
  EXPECT_LE((H * s.p + g).norm(), tol);
  EXPECT_LT(s.iterations, N + 5);    // CG in exact arithmetic: N products
  EXPECT_NEAR(s.gp, g.dot(s.p), 1e-12 * std::fabs(s.gp));
  EXPECT_NEAR(s.pHp, s.p.dot(H * s.p), 1e-12 * s.pHp);
  EXPECT_LT(model(H, g, s.p), 0.0);
  // the iteration cap is a cap
  EXPECT_EQ(solve(H, M, g, tol, 3).iterations, 3);
}

TEST(FiberPCG, NegativeCurvatureIsReported)
{
  const Matrix H = random_matrix(-2.0, 10.0, false, 7);
  const BlockJacobi M(H, groups(), 5);
  const Vector g = random_vector(8);
  // every block of an indefinite H is made positive definite
  EXPECT_GT(g.dot(M.apply(g)), 0.0);
  EXPECT_TRUE(solve(H, M, g, 1e-12 * g.norm(), 200).negative);
  // shifted past its lowest eigenvalue it is solved
  Matrix A = H;
  A.diagonal().array() += 2.5;
  const BlockJacobi MA(A, groups(), 5);
  const Step s = solve(A, MA, g, 1e-9 * g.norm(), 200);
  EXPECT_FALSE(s.negative);
  EXPECT_LE((A * s.p + g).norm(), 1e-9 * g.norm());
}
