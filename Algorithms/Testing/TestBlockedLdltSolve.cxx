#include "BlockedLdltSolve.h"

#include "LaplaceBeltrami.h"
#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <thread>

namespace lps
{
namespace
{

/// M + tL of an icosphere with one vertex pulled out, so that the factor is not a regular pattern.
Eigen::SparseMatrix<double> heatMatrix(double t)
{
  test::Mesh sphere = test::icosphere(3);
  sphere.positions.row(7) *= 1.4;
  const Eigen::SparseMatrix<double> L = cotangentStiffness(sphere.positions, sphere.triangles);
  const Eigen::VectorXd M = lumpedMass(sphere.positions, sphere.triangles);
  Eigen::SparseMatrix<double> A = t * L;
  for (Eigen::Index i = 0; i < M.size(); ++i)
  {
    A.coeffRef(i, i) += M[i];
  }
  return A;
}

void twoThreads(std::size_t n, const RangeBody& body)
{
  std::thread other([&] { body(0, n / 2); });
  body(n / 2, n);
  other.join();
}

TEST(BlockedLdltSolve, AgreesWithEigensSolveColumnByColumn)
{
  const Eigen::SparseMatrix<double> A = heatMatrix(0.05);
  const LdltFactor factor(A);
  ASSERT_EQ(factor.info(), Eigen::Success);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(A.rows(), 37); // 2 full blocks of 16 and one of 5
  for (const int block : { 1, 3, 16, 64 })
  {
    Eigen::MatrixXd X = B;
    solveBlocked(factor, X, twoThreads, block);
    for (Eigen::Index c = 0; c < B.cols(); ++c)
    {
      const Eigen::VectorXd expected = factor.solve(B.col(c));
      EXPECT_LE((X.col(c) - expected).cwiseAbs().maxCoeff(), 1e-13 * expected.cwiseAbs().maxCoeff())
        << "column " << c << ", block " << block;
    }
    EXPECT_LE((A * X - B).norm(), 1e-10 * B.norm()) << "block " << block; // and it solves the system
  }
}

TEST(BlockedLdltSolve, NoColumnsAndBadArguments)
{
  const Eigen::SparseMatrix<double> A = heatMatrix(0.01);
  const LdltFactor factor(A);
  Eigen::MatrixXd none(A.rows(), 0);
  EXPECT_NO_THROW(solveBlocked(factor, none));
  Eigen::MatrixXd wrongRows = Eigen::MatrixXd::Ones(A.rows() + 1, 2);
  EXPECT_THROW(solveBlocked(factor, wrongRows), std::invalid_argument);
  Eigen::MatrixXd B = Eigen::MatrixXd::Ones(A.rows(), 2);
  EXPECT_THROW(solveBlocked(factor, B, serialFor, 0), std::invalid_argument);
}

} // namespace
} // namespace lps
