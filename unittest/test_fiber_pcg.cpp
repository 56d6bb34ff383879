/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   fiber_pcg.h on small dense problems with known answers: the block matrix
   sums repeated blocks and multiplies as the dense matrix, the block
   preconditioner inverts a block-diagonal H in one CG step (up to its
   shift of 1e-8), CG solves H p = -g of a positive definite H to its
   tolerance within N products and returns the model's terms g.p and p.H
   p, and an indefinite H is reported while its blocks are made positive
   definite, and solved once shifted; GMRES solves a non-symmetric H, and
   its Cauchy step decreases |g + H p|^2 as it should, and started from
   the solution of a system one block away it needs fewer products.
   Tolerances: the CG tolerance where CG stops on it, 1e-12
   relative for the rounding of the model's terms and 1e-13 for products
   in 30 x 30 systems.
------------------------------------------------------------------------- */

#include "fiber_pcg.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

using namespace FiberPCG;

namespace {

constexpr int NODES = 10, N = 3 * NODES;    // groups of 2 or 3 nodes

std::vector<int> groups()
{
  std::vector<int> g(NODES);
  for (int i = 0; i < NODES; i++) g[i] = i < 4 ? i / 2 : 2 + (i - 4) / 3;
  return g;
}

// a random symmetric matrix with the given eigenvalue range, restricted to
// the blocks of the groups when block_only
Eigen::MatrixXd random_matrix(double lo, double hi, bool block_only, unsigned seed)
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
        if (g[i / 3] != g[j / 3]) H(i, j) = 0.0;
    H.diagonal().array() += 2.0 * std::fabs(lo);    // keep it positive definite
  }
  return H;
}

// a symmetric positive definite part plus an antisymmetric one of
// comparable size, as the held springs add
Eigen::MatrixXd nonsymmetric_matrix(unsigned seed)
{
  const Eigen::MatrixXd S = random_matrix(0.5, 10.0, false, seed);
  std::mt19937 gen(seed + 1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd A(N, N);
  for (int i = 0; i < N; i++)
    for (int j = 0; j < N; j++) A(i, j) = u(gen);
  return S + 0.5 * (A - A.transpose());
}

// H as the list of a force style's blocks (nodes from 1, as atom IDs), each
// block split in two halves that the matrix must sum
BlockMatrix blocks_of(const Eigen::MatrixXd &H)
{
  std::vector<double> list;
  for (int i = 0; i < NODES; i++)
    for (int j = 0; j < NODES; j++)
      for (double part : {0.25, 0.75}) {
        list.push_back(i + 1);
        list.push_back(j + 1);
        for (int r = 0; r < 3; r++)
          for (int c = 0; c < 3; c++) list.push_back(part * H(3 * i + r, 3 * j + c));
      }
  return BlockMatrix(NODES, list, 1);
}

Vector random_vector(unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector v(N);
  for (int i = 0; i < N; i++) v[i] = u(gen);
  return v;
}

double model(const Eigen::MatrixXd &H, const Vector &g, const Vector &p)
{
  return g.dot(p) + 0.5 * p.dot(H * p);
}

}    // namespace

TEST(FiberPCG, BlockMatrixIsTheMatrix)
{
  const Eigen::MatrixXd H = random_matrix(-1.0, 3.0, false, 9);
  const BlockMatrix B = blocks_of(H);
  const Vector x = random_vector(10);
  EXPECT_LT((B.times(x, 0.0) - H * x).norm(), 1e-13 * (H * x).norm());
  EXPECT_LT((B.times(x, 0.7) - (H * x + 0.7 * x)).norm(), 1e-13 * (H * x).norm());
  EXPECT_NEAR(B.mean_diagonal(), H.trace() / N, 1e-14);
  // a row without blocks still has its (zero) diagonal block
  const BlockMatrix empty(3, {}, 1);
  EXPECT_EQ(empty.row_end(1) - empty.row_begin(1), 1);
  EXPECT_EQ(empty.times(Vector::Ones(9), 2.0), 2.0 * Vector::Ones(9));
}

TEST(FiberPCG, BlockDiagonalIsSolvedInOneProduct)
{
  const Eigen::MatrixXd H = random_matrix(0.5, 4.0, true, 1);
  const BlockMatrix B = blocks_of(H);
  const BlockJacobi M(B, 0.0, groups(), 5);
  const Vector g = random_vector(2);
  // the shift of 1e-8 leaves a residual of that order after one step
  const Step s = solve(B, 0.0, M, g, 1e-6 * g.norm(), 100);
  EXPECT_EQ(s.iterations, 1);
  EXPECT_FALSE(s.negative);
  const Vector exact = -H.ldlt().solve(g);
  EXPECT_LT((s.p - exact).norm(), 1e-6 * exact.norm());
}

TEST(FiberPCG, SolvesAPositiveDefiniteSystem)
{
  const Eigen::MatrixXd H = random_matrix(0.1, 10.0, false, 3);
  const BlockMatrix B = blocks_of(H);
  const BlockJacobi M(B, 0.0, groups(), 5);
  const Vector g = random_vector(4);
  const double tol = 1e-9 * g.norm();
  const Step s = solve(B, 0.0, M, g, tol, 200);
  EXPECT_FALSE(s.negative);
  EXPECT_LE((H * s.p + g).norm(), tol * (1.0 + 1e-6));
  EXPECT_LT(s.iterations, N + 5);    // CG in exact arithmetic: N products
  EXPECT_NEAR(s.gp, g.dot(s.p), 1e-12 * std::fabs(s.gp));
  EXPECT_NEAR(s.pHp, s.p.dot(H * s.p), 1e-12 * s.pHp);
  EXPECT_LT(model(H, g, s.p), 0.0);
  // the iteration cap is a cap
  EXPECT_EQ(solve(B, 0.0, M, g, tol, 3).iterations, 3);
}

TEST(FiberPCG, NegativeCurvatureIsReportedAndShiftedAway)
{
  const Eigen::MatrixXd H = random_matrix(-2.0, 10.0, false, 7);
  const BlockMatrix B = blocks_of(H);
  const BlockJacobi M(B, 0.0, groups(), 5);
  const Vector g = random_vector(8);
  // every block of an indefinite H is made positive definite
  EXPECT_GT(g.dot(M.apply(g)), 0.0);
  EXPECT_TRUE(solve(B, 0.0, M, g, 1e-12 * g.norm(), 200).negative);
  // shifted past its lowest eigenvalue it is solved; the model's p.H p is
  // of H without the shift
  const double sigma = 2.5;
  const BlockJacobi MA(B, sigma, groups(), 5);
  const Step s = solve(B, sigma, MA, g, 1e-9 * g.norm(), 200);
  EXPECT_FALSE(s.negative);
  EXPECT_LE((H * s.p + sigma * s.p + g).norm(), 1e-9 * g.norm() * (1.0 + 1e-6));
  EXPECT_NEAR(s.pHp, s.p.dot(H * s.p), 1e-12 * std::fabs(s.pHp));
}

// GMRES on a non-symmetric H (a symmetric positive definite part plus an
// antisymmetric one of comparable size, as the held springs add): it
// reaches its tolerance (the true residual, being right-preconditioned),
// within N products plus one per restart in exact arithmetic, across
// restarts, and returns the terms of the model of |g|^2
TEST(FiberPCG, GmresSolvesANonSymmetricSystem)
{
  const Eigen::MatrixXd H = nonsymmetric_matrix(11);
  ASSERT_GT((H - H.transpose()).norm(), 0.3 * H.norm());
  const BlockMatrix B = blocks_of(H);
  const BlockJacobi M(B, 0.0, groups(), 5, false);
  const Vector g = random_vector(14);
  const double tol = 1e-9 * g.norm();
  for (const int restart : {N, 7}) {
    const Step s = gmres(B, 0.0, M, g, tol, 400, restart);
    EXPECT_LE((H * s.p + g).norm(), tol * (1.0 + 1e-6)) << "restart " << restart;
    if (restart == N) EXPECT_LE(s.iterations, N + 2);
    const Vector Hp = H * s.p;
    EXPECT_NEAR(s.gHp, g.dot(Hp), 1e-12 * g.norm() * Hp.norm());
    EXPECT_NEAR(s.Hp2, Hp.squaredNorm(), 1e-12 * Hp.squaredNorm());
    EXPECT_FALSE(s.negative);
  }
  // shifted: the residual of (H + sigma I) p = -g
  const BlockJacobi MS(B, 3.0, groups(), 5, false);
  const Step s = gmres(B, 3.0, MS, g, tol, 400, N);
  EXPECT_LE((H * s.p + 3.0 * s.p + g).norm(), tol * (1.0 + 1e-6));
  // the cap is a cap (products, the last residual's included)
  EXPECT_LE(gmres(B, 0.0, M, g, 1e-14 * g.norm(), 5, N).iterations, 6);
  // a restart past the cap (min_fiber_newton's default, none) keeps only
  // the products the cap allows: 2^20 vectors' Hessenberg matrix would not
  // fit in memory
  EXPECT_LE(gmres(B, 0.0, M, g, 1e-14 * g.norm(), 5, 1 << 20).iterations, 6);

  // the transposed product, and the Cauchy step of |g + H p|^2: along
  // -H^T g, decreasing it by |H^T g|^4 / |H H^T g|^2
  const Vector x = random_vector(15);
  EXPECT_LT((B.times_transpose(x) - H.transpose() * x).norm(), 1e-13 * (H.transpose() * x).norm());
  const Step c = cauchy(B, g);
  const Vector d = -H.transpose() * g;
  EXPECT_LT((c.p - d * (d.squaredNorm() / (H * d).squaredNorm())).norm(), 1e-12 * c.p.norm());
  EXPECT_NEAR(g.squaredNorm() - (g + H * c.p).squaredNorm(),
              std::pow(d.squaredNorm(), 2) / (H * d).squaredNorm(), 1e-10 * g.squaredNorm());
  EXPECT_NEAR(-(2.0 * c.gHp + c.Hp2), g.squaredNorm() - (g + H * c.p).squaredNorm(),
              1e-10 * g.squaredNorm());
}

// GMRES from a start: the solution of a system that differs in one block
// (a spring that changed piece, min_fiber_newton's solve again) needs fewer
// products than a solve from zero to the same true residual (at a Newton
// solve's forcing term, 1e-2, far fewer), and from the solution itself only
// the product of its residual
TEST(FiberPCG, GmresStartsFromTheStepItCorrects)
{
  const Eigen::MatrixXd H = nonsymmetric_matrix(21);
  std::mt19937 gen(22);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd H2 = H;
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 3; c++) H2(3 * 2 + r, 3 * 7 + c) += 0.05 * u(gen);
  const BlockMatrix B = blocks_of(H), B2 = blocks_of(H2);
  const BlockJacobi M(B, 0.0, groups(), 5, false);
  const Vector g = random_vector(23);
  double tol = 1e-2 * g.norm();
  const Step loose = gmres(B, 0.0, M, g, tol, 400, N);
  const int loose_cold = gmres(B2, 0.0, M, g, tol, 400, N).iterations;
  const Step loose_warm = gmres(B2, 0.0, M, g, tol, 400, N, &loose.p);
  EXPECT_LE((H2 * loose_warm.p + g).norm(), tol);
  EXPECT_LE(2 * loose_warm.iterations, loose_cold);
  tol = 1e-9 * g.norm();
  const Step before = gmres(B, 0.0, M, g, tol, 400, N);
  const Step cold = gmres(B2, 0.0, M, g, tol, 400, N);
  const Step warm = gmres(B2, 0.0, M, g, tol, 400, N, &before.p);
  EXPECT_LE((H2 * warm.p + g).norm(), tol * (1.0 + 1e-6));
  EXPECT_LE((H2 * cold.p + g).norm(), tol * (1.0 + 1e-6));
  EXPECT_LT(warm.iterations, cold.iterations);
  const Vector Hp = H2 * warm.p;
  EXPECT_NEAR(warm.gHp, g.dot(Hp), 1e-12 * g.norm() * Hp.norm());
  EXPECT_NEAR(warm.Hp2, Hp.squaredNorm(), 1e-12 * Hp.squaredNorm());
  const Step again = gmres(B2, 0.0, M, g, tol, 400, N, &warm.p);
  EXPECT_EQ(again.iterations, 1);
  EXPECT_EQ((again.p - warm.p).norm(), 0.0);
  std::printf("  GMRES from zero %d products, from the step before %d (tolerance 1e-2: %d, %d)\n",
              cold.iterations, warm.iterations, loose_cold, loose_warm.iterations);
}
