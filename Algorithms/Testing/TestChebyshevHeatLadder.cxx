#include "ChebyshevHeatLadder.h"

#include "LaplaceBeltrami.h"
#include "SyntheticMeshes.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include <cmath>

namespace lps
{
namespace
{

/// The levels by factorisation: C_k = (M + t_k L)^{-1} M C_{k−1}, δ_k = C_{k−1} − C_k.
std::vector<Eigen::MatrixXd> factorisedSteps(
  const SparseMatrix& L, const Eigen::VectorXd& mass, const std::vector<double>& times, const Points& positions)
{
  std::vector<Eigen::MatrixXd> steps;
  Eigen::MatrixXd current = positions;
  for (const double t : times)
  {
    const SparseMatrix system = t * L + SparseMatrix(mass.asDiagonal());
    Eigen::SimplicialLDLT<SparseMatrix> factor(system);
    const Eigen::MatrixXd next = factor.solve(mass.asDiagonal() * current);
    steps.push_back(current - next);
    current = next;
  }
  return steps;
}

TEST(ChebyshevHeatLadder, StepsMatchTheFactorisedLadder)
{
  // A jittered grid folded into a bump, far from the origin: the translation must not cost accuracy.
  test::Mesh mesh = test::planarGrid(24, 0.3);
  for (Eigen::Index i = 0; i < mesh.positions.rows(); ++i)
  {
    const double x = mesh.positions(i, 0) - 12.0, y = mesh.positions(i, 1) - 12.0;
    mesh.positions(i, 2) = 4.0 * std::exp(-(x * x + y * y) / 30.0);
  }
  mesh.positions.rowwise() += Eigen::RowVector3d(1000.0, -500.0, 250.0);
  const SparseMatrix L = cotangentStiffness(mesh.positions, mesh.triangles);
  const Eigen::VectorXd mass = lumpedMass(mesh.positions, mesh.triangles);
  const double area = mass.sum();
  const std::vector<double> times(8, 2e-3 * area); // 8 levels of one step each
  LargeBuffer<double> steps;
  const ChebyshevLadderResult result = chebyshevHeatLadder(
    L, mass, times, mesh.positions, elementSpectralBound(mesh.positions, mesh.triangles), 1e-9, 400, steps);
  ASSERT_TRUE(result.done);
  EXPECT_GT(result.degree, 5);
  const std::vector<Eigen::MatrixXd> exact = factorisedSteps(L, mass, times, mesh.positions);
  const int m = static_cast<int>(times.size());
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  for (int k = 0; k < m; ++k)
  {
    double difference = 0.0, norm = 0.0;
    for (Eigen::Index i = 0; i < mesh.positions.rows(); ++i)
    {
      for (int a = 0; a < 3; ++a)
      {
        const double value = steps[(static_cast<std::size_t>(k) * n + static_cast<std::size_t>(i)) * 3 + a];
        difference += (value - exact[k](i, a)) * (value - exact[k](i, a));
        norm += exact[k](i, a) * exact[k](i, a);
      }
    }
    EXPECT_LT(std::sqrt(difference / norm), 1e-5) << "level " << k + 1;
  }
}

TEST(ChebyshevHeatLadder, ElementBoundHolds)
{
  // Tighter than Gershgorin on a regular mesh (9 against 12 on this grid), looser where skinny triangles sit
  // beside fat ones (the ladder takes the smaller): an upper bound on both.
  for (const double jitter : { 0.0, 0.35 })
  {
    const test::Mesh mesh = test::planarGrid(10, jitter);
    const SparseMatrix L = cotangentStiffness(mesh.positions, mesh.triangles);
    const Eigen::VectorXd mass = lumpedMass(mesh.positions, mesh.triangles);
    // The largest eigenvalue of M^{-1/2} L M^{-1/2}, densely.
    const Eigen::VectorXd root = mass.cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd A = root.asDiagonal() * Eigen::MatrixXd(L) * root.asDiagonal();
    const double largest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues().maxCoeff();
    const double bound = elementSpectralBound(mesh.positions, mesh.triangles);
    EXPECT_GE(bound, largest * (1.0 - 1e-12)) << "jitter " << jitter;
    if (jitter == 0.0)
    {
      double gershgorin = 0.0;
      for (Eigen::Index i = 0; i < L.outerSize(); ++i)
      {
        double row = 0.0;
        for (SparseMatrix::InnerIterator it(L, i); it; ++it)
        {
          row += std::abs(it.value());
        }
        gershgorin = std::max(gershgorin, row / mass[i]);
      }
      EXPECT_NEAR(bound, 9.0, 1e-9); // right isosceles halves of unit squares: 1.5 / (0.5 / 3)
      EXPECT_LT(bound, gershgorin);
    }
  }
}

TEST(ChebyshevHeatLadder, DegreeGrowsWithTheTimeAndStopsAtTheCap)
{
  Eigen::MatrixXd coefficients;
  const int small = chebyshevLadderCoefficients({ 1.0 }, 10.0, 1e-8, 400, coefficients);
  const int large = chebyshevLadderCoefficients({ 1.0 }, 1000.0, 1e-8, 400, coefficients);
  EXPECT_GT(small, 0);
  EXPECT_GT(large, 2 * small); // the degree grows about as √(t λ̂)
  EXPECT_EQ(chebyshevLadderCoefficients({ 1.0 }, 1e8, 1e-8, 400, coefficients), -1);
  EXPECT_THROW(chebyshevLadderCoefficients({}, 10.0, 1e-8, 400, coefficients), std::invalid_argument);
  EXPECT_THROW(chebyshevLadderCoefficients({ 1.0 }, 0.0, 1e-8, 400, coefficients), std::invalid_argument);
  EXPECT_THROW(chebyshevLadderCoefficients({ 1.0 }, 10.0, 0.0, 400, coefficients), std::invalid_argument);
}

TEST(ChebyshevHeatLadder, ASliverLeavesTheLadderToTheFactorisation)
{
  // Vertex 40, (4, 4), moved to (4.5, 3 + 1e-7): its triangle with 30 = (3, 3) and 31 = (4, 3) becomes a sliver
  // with an angle near 180° at 31, a cotangent near −1e7 and λ̂ far past what 200 terms resolve.
  test::Mesh mesh = test::planarGrid(8);
  mesh.positions.row(40) << 4.5, 3.0 + 1e-7, 0.0;
  const SparseMatrix L = cotangentStiffness(mesh.positions, mesh.triangles);
  const Eigen::VectorXd mass = lumpedMass(mesh.positions, mesh.triangles);
  LargeBuffer<double> steps;
  const ChebyshevLadderResult result = chebyshevHeatLadder(L, mass, std::vector<double>(4, 1e-2 * mass.sum()),
    mesh.positions, elementSpectralBound(mesh.positions, mesh.triangles), 1e-7, 200, steps);
  EXPECT_FALSE(result.done);
  EXPECT_TRUE(steps.empty());
}

} // namespace
} // namespace lps
