#include "SpectralSignatures.h"

#include "CotangentLaplacian.h"
#include "LaplaceBeltrami.h"

#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <thread>

namespace lps
{
namespace
{

TEST(LaplaceBeltrami, SphereEigenvaluesFollowLTimesLPlusOneWithMultiplicity2LPlus1)
{
  const test::Mesh sphere = test::icosphere(4); // radius 1, 2562 vertices
  const Eigenpairs pairs = smallestEigenpairs(sphere.positions, sphere.triangles, 26);
  ASSERT_EQ(pairs.values.size(), 26);
  EXPECT_NEAR(pairs.values[0], 0.0, 1e-8);
  // Groups l = 1..4: 2l+1 eigenvalues each within 1% of l(l+1); the 26th starts the l = 5 group (≈ 30; measured
  // 29.64 on this mesh, the discretisation error grows with l).
  Eigen::Index k = 1;
  for (int l = 1; l <= 4; ++l)
  {
    const double exact = l * (l + 1.0);
    for (int copy = 0; copy < 2 * l + 1; ++copy, ++k)
    {
      EXPECT_NEAR(pairs.values[k], exact, 0.01 * exact) << "l = " << l << ", eigenvalue " << k;
    }
  }
  // M-orthonormal eigenvectors.
  const Eigen::VectorXd mass = lumpedMass(sphere.positions, sphere.triangles);
  EXPECT_NEAR(pairs.values[25], 30.0, 0.02 * 30.0);
  const Eigen::MatrixXd gram = pairs.vectors.transpose() * mass.asDiagonal() * pairs.vectors;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(26, 26)).cwiseAbs().maxCoeff(), 1e-8);
}

/// A bumpy ellipsoid: no symmetry, so no repeated eigenvalues to split at the cut-off K.
test::Mesh lumpyShape()
{
  test::Mesh mesh = test::icosphere(3);
  for (Eigen::Index i = 0; i < mesh.positions.rows(); ++i)
  {
    const Eigen::RowVector3d p = mesh.positions.row(i);
    const double bump = 1.0 + 0.15 * std::sin(3 * p[0] + 1) * std::cos(2 * p[1]) + 0.1 * p[2] * p[2];
    mesh.positions.row(i) = bump * Eigen::RowVector3d(1.5 * p[0], p[1], 0.8 * p[2]);
  }
  return mesh;
}

double relativeDifference(const std::vector<double>& a, const std::vector<double>& b)
{
  double d = 0.0, m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    d = std::max(d, std::abs(a[i] - b[i]));
    m = std::max(m, std::abs(a[i]));
  }
  return d / m;
}

TEST(SpectralSignatures, HeatKernelSignatureIsInvariantToRigidMotionAndPermutation)
{
  const test::Mesh mesh = lumpyShape();
  const int K = 30, T = 20;
  const std::vector<double> hks = heatKernelSignature(smallestEigenpairs(mesh.positions, mesh.triangles, K), T);

  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -1, 2).normalized()).toRotationMatrix();
  const Points moved = (mesh.positions * rotation.transpose()).rowwise() + Eigen::RowVector3d(5, 6, -7);
  EXPECT_LT(relativeDifference(hks, heatKernelSignature(smallestEigenpairs(moved, mesh.triangles, K), T)), 1e-6);

  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(3));
  Points permuted(mesh.positions.rows(), 3);
  for (std::size_t v = 0; v < n; ++v)
  {
    permuted.row(perm[v]) = mesh.positions.row(v);
  }
  Triangles triangles = mesh.triangles;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      triangles(t, c) = perm[triangles(t, c)];
    }
  }
  const std::vector<double> shuffled = heatKernelSignature(smallestEigenpairs(permuted, triangles, K), T);
  std::vector<double> back(hks.size());
  for (std::size_t v = 0; v < n; ++v)
  {
    for (int j = 0; j < T; ++j)
    {
      back[v * T + j] = shuffled[perm[v] * T + j];
    }
  }
  EXPECT_LT(relativeDifference(hks, back), 1e-6);
}

TEST(SpectralSignatures, TimesEnergiesAndNormalisation)
{
  const test::Mesh mesh = lumpyShape();
  const Eigenpairs pairs = smallestEigenpairs(mesh.positions, mesh.triangles, 25);
  std::vector<double> times, energies;
  const std::vector<double> hks = heatKernelSignature(pairs, 10, &times);
  const std::vector<double> wks = waveKernelSignature(pairs, 12, &energies);
  const double lambda1 = pairs.values[1], lambdaMax = pairs.values.maxCoeff();
  EXPECT_NEAR(times.front(), 4 * std::log(10.0) / lambdaMax, 1e-12 * times.front());
  EXPECT_NEAR(times.back(), 4 * std::log(10.0) / lambda1, 1e-12 * times.back());
  const double s = 7.0 * (std::log(lambdaMax) - std::log(lambda1)) / 100.0;
  EXPECT_NEAR(energies.front(), std::log(lambda1) + 2 * s, 1e-12);
  EXPECT_NEAR(energies.back(), std::log(lambdaMax) - 2 * s, 1e-12);
  // Σ_x M(x) φ_k(x)² = 1, so the area-weighted mean of a normalised HKS or WKS column is 1.
  const Eigen::VectorXd mass = lumpedMass(mesh.positions, mesh.triangles);
  for (int j = 0; j < 10; ++j)
  {
    double weighted = 0.0;
    for (Eigen::Index i = 0; i < mass.size(); ++i)
    {
      weighted += mass[i] * hks[i * 10 + j];
    }
    EXPECT_NEAR(weighted, 1.0, 1e-9) << "time " << j;
  }
  double weighted = 0.0;
  for (Eigen::Index i = 0; i < mass.size(); ++i)
  {
    weighted += mass[i] * wks[i * 12 + 5];
  }
  EXPECT_NEAR(weighted, 1.0, 1e-9);
}

TEST(SpectralSignatures, RejectsBadCounts)
{
  const test::Mesh mesh = test::icosphere(1);
  EXPECT_THROW(smallestEigenpairs(mesh.positions, mesh.triangles, 0), std::invalid_argument);
  EXPECT_THROW(smallestEigenpairs(mesh.positions, mesh.triangles, 42), std::invalid_argument); // K ≥ n
  const Eigenpairs pairs = smallestEigenpairs(mesh.positions, mesh.triangles, 10);
  EXPECT_THROW(heatKernelSignature(pairs, 0), std::invalid_argument);
  EXPECT_THROW(waveKernelSignature(pairs, -3), std::invalid_argument);
  test::Mesh withIsolated = mesh;
  withIsolated.positions.conservativeResize(mesh.positions.rows() + 1, 3);
  withIsolated.positions.row(mesh.positions.rows()).setZero();
  EXPECT_THROW(smallestEigenpairs(withIsolated.positions, withIsolated.triangles, 5), std::invalid_argument);
}

TEST(LaplaceBeltrami, StiffnessEqualsTheSymmetricTripletAssembly)
{
  // A jittered grid (obtuse angles: negative weights) plus a right angle (a zero weight, left out), a
  // degenerate triangle and one with a repeated corner (both add nothing), and an isolated vertex.
  test::Mesh mesh = test::planarGrid(6, 0.3);
  const Eigen::Index n = mesh.positions.rows();
  mesh.positions.conservativeResize(n + 4, 3);
  mesh.positions.row(n) << 10.0, 0.0, 0.0;
  mesh.positions.row(n + 1) << 11.0, 0.0, 0.0;
  mesh.positions.row(n + 2) << 10.0, 1.0, 0.0;   // right angle at n
  mesh.positions.row(n + 3) << 20.0, 20.0, 20.0; // isolated
  const Eigen::Index f = mesh.triangles.rows();
  mesh.triangles.conservativeResize(f + 3, 3);
  mesh.triangles.row(f) << static_cast<int>(n), static_cast<int>(n + 1), static_cast<int>(n + 2);
  mesh.triangles.row(f + 1) << 0, 1, 1;                                                           // repeated corner
  mesh.triangles.row(f + 2) << static_cast<int>(n), static_cast<int>(n + 1), static_cast<int>(n); // degenerate
  LargeVector<double> cot;
  cornerCotangents(mesh.positions, mesh.triangles, cot);
  std::vector<Eigen::Triplet<double>> entries;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int i = mesh.triangles(t, (c + 1) % 3), j = mesh.triangles(t, (c + 2) % 3);
      const double w = 0.5 * cot[3 * t + c];
      if (i != j && w != 0.0)
      {
        entries.emplace_back(i, j, -w);
        entries.emplace_back(j, i, -w);
        entries.emplace_back(i, i, w);
        entries.emplace_back(j, j, w);
      }
    }
  }
  SparseMatrix expected(mesh.positions.rows(), mesh.positions.rows());
  expected.setFromTriplets(entries.begin(), entries.end());
  // Serially and over three threads (uneven ranges): the columns are sorted and summed alike either way.
  const ParallelFor threeThreads = [](std::size_t count, const RangeBody& body) {
    std::thread first([&] { body(0, count / 5); });
    std::thread second([&] { body(count / 5, count / 2); });
    body(count / 2, count);
    first.join();
    second.join();
  };
  for (const ParallelFor& run : { ParallelFor(serialFor), threeThreads })
  {
    const SparseMatrix assembled = cotangentStiffness(mesh.positions, mesh.triangles, run);
    ASSERT_EQ(assembled.nonZeros(), expected.nonZeros());
    ASSERT_TRUE(assembled.isCompressed());
    for (Eigen::Index col = 0; col < assembled.outerSize(); ++col)
    {
      SparseMatrix::InnerIterator a(assembled, col), b(expected, col);
      for (; a && b; ++a, ++b)
      {
        EXPECT_EQ(a.row(), b.row());
        EXPECT_EQ(a.value(), b.value()) << "(" << a.row() << ", " << col << ")"; // the same sums, same order
      }
      EXPECT_FALSE(a || b) << "column " << col;
    }
  }
  const SparseMatrix L = cotangentStiffness(mesh.positions, mesh.triangles);
  EXPECT_EQ(L.coeff(n, n + 1), -0.5 * 1.0); // cot 45° at n + 2 weighs the edge (n, n + 1): ½·1
  bool stored = false;                      // the right angle at n weighs (n + 1, n + 2) with 0: not stored
  for (SparseMatrix::InnerIterator it(L, n + 2); it; ++it)
  {
    stored = stored || it.row() == n + 1;
  }
  EXPECT_FALSE(stored);
}

} // namespace
} // namespace lps
