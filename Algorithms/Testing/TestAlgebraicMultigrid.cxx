#include "AlgebraicMultigrid.h"

#include "LaplaceBeltrami.h"
#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>

#include <cmath>

namespace lps
{
namespace
{

/// M + tL of an icosphere, t a fixed fraction of the area: the robust signature's heat step, whose condition
/// number grows with the subdivision.
Eigen::SparseMatrix<double> heatStepMatrix(const test::Mesh& mesh, double relativeTime)
{
  const Eigen::SparseMatrix<double> L = cotangentStiffness(mesh.positions, mesh.triangles);
  const Eigen::VectorXd mass = lumpedMass(mesh.positions, mesh.triangles);
  Eigen::SparseMatrix<double> M(mass.size(), mass.size());
  for (Eigen::Index i = 0; i < mass.size(); ++i)
  {
    M.insert(i, i) = mass[i];
  }
  return M + (relativeTime * mass.sum()) * L;
}

/// Right-hand sides with rough and smooth parts: the coordinates plus a fine oscillation.
RowBlock rightHandSides(const test::Mesh& mesh)
{
  RowBlock b(mesh.positions.rows(), 3);
  for (Eigen::Index i = 0; i < b.rows(); ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      b(i, a) = mesh.positions(i, a) + 0.2 * std::sin(37.0 * mesh.positions(i, (a + 1) % 3) + a);
    }
  }
  return b;
}

TEST(AlgebraicMultigrid, ConjugateGradientsReachTheFactorisedSolution)
{
  const test::Mesh mesh = test::icosphere(5);
  const Eigen::SparseMatrix<double> A = heatStepMatrix(mesh, 1e-4);
  const RowBlock b = rightHandSides(mesh);
  const AlgebraicMultigrid multigrid(A);
  EXPECT_GE(multigrid.levelCount(), 2); // a hierarchy, not one direct solve
  RowBlock x = RowBlock::Zero(b.rows(), b.cols());
  const ConjugateGradientResult result = multigridConjugateGradient(multigrid, b, x, 1e-10, 100);
  ASSERT_TRUE(result.converged);
  EXPECT_LE(result.relativeResidual, 1e-10);
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> direct(A);
  const Eigen::MatrixXd exact = direct.solve(Eigen::MatrixXd(b));
  EXPECT_LT((Eigen::MatrixXd(x) - exact).norm() / exact.norm(), 1e-8);
}

TEST(AlgebraicMultigrid, IterationsDoNotGrowWithTheResolution)
{
  // 10242, 40962 and 163842 vertices: 1 + tλ_max grows 16-fold, which a Chebyshev expansion pays with a 4× degree.
  std::vector<int> iterations;
  for (const int subdivisions : { 5, 6, 7 })
  {
    const test::Mesh mesh = test::icosphere(subdivisions);
    const AlgebraicMultigrid multigrid(heatStepMatrix(mesh, 1e-4));
    const RowBlock b = rightHandSides(mesh);
    RowBlock x = RowBlock::Zero(b.rows(), b.cols());
    const ConjugateGradientResult result = multigridConjugateGradient(multigrid, b, x, 1e-8, 200);
    ASSERT_TRUE(result.converged);
    iterations.push_back(result.iterations);
  }
  // Unpreconditioned CG or a Chebyshev expansion would need 4× the steps at 16× the vertices (√ of the condition
  // number); measured 7, 10, 11.
  EXPECT_LE(iterations[2], 2 * iterations[0]);
  EXPECT_LE(iterations[1], iterations[2]);
}

TEST(AlgebraicMultigrid, StartsFromTheGivenGuessAndKeepsAZeroColumnZero)
{
  const test::Mesh mesh = test::icosphere(4);
  const Eigen::SparseMatrix<double> A = heatStepMatrix(mesh, 1e-4);
  const AlgebraicMultigrid multigrid(A);
  RowBlock b = rightHandSides(mesh);
  b.col(1).setZero();
  RowBlock x = RowBlock::Zero(b.rows(), b.cols());
  ASSERT_TRUE(multigridConjugateGradient(multigrid, b, x, 1e-10, 100).converged);
  EXPECT_EQ(x.col(1).cwiseAbs().maxCoeff(), 0.0);
  // The solution as the guess: converged before the first iteration.
  RowBlock again = x;
  const ConjugateGradientResult warm = multigridConjugateGradient(multigrid, b, again, 1e-8, 100);
  EXPECT_TRUE(warm.converged);
  EXPECT_EQ(warm.iterations, 0);
}

TEST(AlgebraicMultigrid, BadInputThrows)
{
  Eigen::SparseMatrix<double> notSquare(3, 2);
  EXPECT_THROW(AlgebraicMultigrid{ notSquare }, std::invalid_argument);
  Eigen::SparseMatrix<double> zeroDiagonal(2, 2);
  zeroDiagonal.insert(0, 0) = 1.0;
  zeroDiagonal.insert(0, 1) = zeroDiagonal.insert(1, 0) = 0.5;
  EXPECT_THROW(AlgebraicMultigrid{ zeroDiagonal }, std::invalid_argument);
  const test::Mesh mesh = test::icosphere(2);
  const AlgebraicMultigrid multigrid(heatStepMatrix(mesh, 1e-4));
  const RowBlock b = rightHandSides(mesh);
  RowBlock wrongSize = RowBlock::Zero(b.rows() - 1, 3);
  EXPECT_THROW(multigridConjugateGradient(multigrid, b, wrongSize, 1e-6, 10), std::invalid_argument);
  RowBlock x = RowBlock::Zero(b.rows(), 3);
  EXPECT_THROW(multigridConjugateGradient(multigrid, b, x, 0.0, 10), std::invalid_argument);
  EXPECT_THROW(multigridConjugateGradient(multigrid, b, x, 1e-6, 0), std::invalid_argument);
  MultigridOptions options;
  options.strengthThreshold = 1.0;
  EXPECT_THROW(AlgebraicMultigrid(heatStepMatrix(mesh, 1e-4), options), std::invalid_argument);
}

} // namespace
} // namespace lps
