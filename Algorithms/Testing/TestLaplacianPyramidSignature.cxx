#include "LaplacianPyramidSignature.h"

#include "MeshTopology.h"
#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <tuple>

namespace lps
{
namespace
{

double maxAbs(const std::vector<double>& v)
{
  double m = 0.0;
  for (const double x : v)
  {
    m = std::max(m, std::abs(x));
  }
  return m;
}

/// max |a − b| / max |a|
double relativeDifference(const std::vector<double>& a, const std::vector<double>& b)
{
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    d = std::max(d, std::abs(a[i] - b[i]));
  }
  return d / maxAbs(a);
}

SignatureOptions levels(int m)
{
  SignatureOptions options;
  options.numberOfLevels = m;
  return options;
}

TEST(LaplacianPyramidSignature, PlaneHasNoHighpassAwayFromTheBoundary)
{
  const int cells = 24;
  const test::Mesh plane = test::planarGrid(cells, 0.2);
  const SignatureResult r = computeLaplacianPyramidSignature(plane.positions, plane.triangles, levels(4));
  double interiorMax = 0.0;
  double borderMax = 0.0;
  for (std::size_t v = 0; v < static_cast<std::size_t>(plane.positions.rows()); ++v)
  {
    for (int k = 0; k < 4; ++k)
    {
      double& target = test::onGridBorder(cells, v) ? borderMax : interiorMax;
      target = std::max(target, r.signature[v * 4 + k]);
    }
  }
  EXPECT_LT(interiorMax, 1e-12); // linear precision of the cotangent Laplacian on a planar triangulation
  EXPECT_GT(borderMax, 1e-3);    // the boundary is where a plane has detail
}

TEST(LaplacianPyramidSignature, SphereIsNearlyConstantAndScalesWithRadius)
{
  const test::Mesh unit = test::icosphere(4);
  SignatureOptions options = levels(3);
  options.keepDelta = true;
  const SignatureResult r1 = computeLaplacianPyramidSignature(unit.positions, unit.triangles, options);
  const std::size_t n = static_cast<std::size_t>(unit.positions.rows());
  const SparseRows ring = buildOneRings(unit.triangles, buildMeshTopology(n, unit.triangles));
  // On a sphere of radius r, (C_i − C_j)·n_i = |e_ij|²/2r, so δ_i is radial with |δ_i| ≈ h_i²/2r (h_i² the mean
  // squared 1-ring edge length). The icosphere's edge lengths vary by ~20%, so |δ| itself varies ~10% (measured).
  double mean = 0.0, meanSquare = 0.0, ratioMean = 0.0, ratioSquare = 0.0, worstSine = 0.0;
  for (std::size_t v = 0; v < n; ++v)
  {
    const double s = r1.signature[v * 3];
    mean += s / n;
    meanSquare += s * s / n;
    double h2 = 0.0;
    for (std::int64_t k = ring.rowStart[v]; k < ring.rowStart[v + 1]; ++k)
    {
      h2 += (unit.positions.row(ring.column[k]) - unit.positions.row(v)).squaredNorm();
    }
    h2 /= static_cast<double>(ring.rowStart[v + 1] - ring.rowStart[v]);
    ratioMean += s / h2 / n;
    ratioSquare += (s / h2) * (s / h2) / n;
    const Eigen::Vector3d d(r1.delta[v * 9], r1.delta[v * 9 + 1], r1.delta[v * 9 + 2]);
    const Eigen::Vector3d p = unit.positions.row(v);
    worstSine = std::max(worstSine, d.cross(p).norm() / (d.norm() * p.norm()));
  }
  EXPECT_LT(std::sqrt(meanSquare - mean * mean) / mean, 0.15);
  EXPECT_LT(std::sqrt(ratioSquare - ratioMean * ratioMean) / ratioMean, 0.05);
  EXPECT_NEAR(ratioMean, 0.5, 0.025); // 1/2r
  EXPECT_LT(worstSine, 0.01);         // δ points along the normal

  const test::Mesh big = test::icosphere(4, 3.0);
  const SignatureResult r3 = computeLaplacianPyramidSignature(big.positions, big.triangles, levels(3));
  for (std::size_t i = 0; i < r1.signature.size(); ++i)
  {
    EXPECT_NEAR(r3.signature[i], 3.0 * r1.signature[i], 1e-12 * r3.signature[i]);
  }
}

TEST(LaplacianPyramidSignature, RigidMotionLeavesTheSignatureUnchanged)
{
  const test::Mesh mesh = test::icosphere(3);
  Points deformed = mesh.positions;
  deformed.col(0) *= 1.6; // an ellipsoid, so that the signature is not constant
  deformed.col(2) *= 0.7;
  const SignatureResult before = computeLaplacianPyramidSignature(deformed, mesh.triangles, levels(8));
  const Eigen::Matrix3d rotation =
    (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) * Eigen::AngleAxisd(-1.1, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
  Points moved = (deformed * rotation.transpose()).rowwise() + Eigen::RowVector3d(10.0, -4.0, 2.5);
  const SignatureResult after = computeLaplacianPyramidSignature(moved, mesh.triangles, levels(8));
  EXPECT_LT(relativeDifference(before.signature, after.signature), 1e-9);
}

TEST(LaplacianPyramidSignature, UniformScalingScalesSUnlessNormalized)
{
  const test::Mesh mesh = test::icosphere(3);
  Points shape = mesh.positions;
  shape.col(1) *= 1.8;
  const double s = 2.5;
  const Points scaled = s * shape;
  for (const ScaleNormalization normalization :
    { ScaleNormalization::None, ScaleNormalization::MeanEdgeLength, ScaleNormalization::SqrtArea })
  {
    SignatureOptions options = levels(6);
    options.normalization = normalization;
    const SignatureResult a = computeLaplacianPyramidSignature(shape, mesh.triangles, options);
    const SignatureResult b = computeLaplacianPyramidSignature(scaled, mesh.triangles, options);
    const double factor = normalization == ScaleNormalization::None ? s : 1.0;
    std::vector<double> expected(a.signature);
    for (double& x : expected)
    {
      x *= factor;
    }
    EXPECT_LT(relativeDifference(expected, b.signature), 1e-12);
    EXPECT_NEAR(b.sigma, s * a.sigma, 1e-12 * b.sigma);
  }
}

TEST(LaplacianPyramidSignature, VertexPermutationPermutesTheSignature)
{
  const test::Mesh mesh = test::icosphere(3);
  Points shape = mesh.positions;
  shape.col(0) *= 1.4;
  const std::size_t n = static_cast<std::size_t>(shape.rows());
  std::vector<int> perm(n); // new index of old vertex v is perm[v]
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(11));
  Points permuted(shape.rows(), 3);
  for (std::size_t v = 0; v < n; ++v)
  {
    permuted.row(perm[v]) = shape.row(v);
  }
  Triangles triangles = mesh.triangles;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      triangles(t, c) = perm[triangles(t, c)];
    }
  }
  const int m = 5;
  const SignatureResult a = computeLaplacianPyramidSignature(shape, mesh.triangles, levels(m));
  const SignatureResult b = computeLaplacianPyramidSignature(permuted, triangles, levels(m));
  std::vector<double> back(a.signature.size());
  for (std::size_t v = 0; v < n; ++v)
  {
    for (int k = 0; k < m; ++k)
    {
      back[v * m + k] = b.signature[perm[v] * m + k];
    }
  }
  EXPECT_LT(relativeDifference(a.signature, back), 1e-12);
}

TEST(LaplacianPyramidSignature, DeltaNormIsTheSignatureAndSigmaOverrides)
{
  const test::Mesh mesh = test::icosphere(2);
  SignatureOptions options = levels(4);
  options.keepDelta = true;
  options.sigma = 0.21;
  const SignatureResult r = computeLaplacianPyramidSignature(mesh.positions, mesh.triangles, options);
  EXPECT_EQ(r.sigma, 0.21);
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  ASSERT_EQ(r.delta.size(), n * 12);
  for (std::size_t v = 0; v < n; ++v)
  {
    for (int k = 0; k < 4; ++k)
    {
      const double* d = &r.delta[v * 12 + 3 * k];
      EXPECT_NEAR(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), r.signature[v * 4 + k], 1e-15);
    }
  }
}

TEST(LaplacianPyramidSignature, WeightModesDifferWhereTheyShould)
{
  const test::Mesh mesh = test::icosphere(3);
  Points shape = mesh.positions;
  shape.col(2) *= 0.5;
  const SignatureResult standard = computeLaplacianPyramidSignature(shape, mesh.triangles, levels(3));
  SignatureOptions updated = levels(3);
  updated.gaussianWeights = GaussianWeights::Updated;
  const SignatureResult meanShift = computeLaplacianPyramidSignature(shape, mesh.triangles, updated);
  SignatureOptions fixedLaplacian = levels(3);
  fixedLaplacian.laplacianWeights = LaplacianWeights::Fixed;
  const SignatureResult fixedWeights = computeLaplacianPyramidSignature(shape, mesh.triangles, fixedLaplacian);
  const std::size_t n = static_cast<std::size_t>(shape.rows());
  double level1 = 0.0, level2 = 0.0, fixedDiff = 0.0;
  for (std::size_t v = 0; v < n; ++v)
  {
    level1 = std::max(level1, std::abs(standard.signature[v * 3] - meanShift.signature[v * 3]));
    level2 = std::max(level2, std::abs(standard.signature[v * 3 + 1] - meanShift.signature[v * 3 + 1]));
    fixedDiff = std::max(fixedDiff, std::abs(standard.signature[v * 3] - fixedWeights.signature[v * 3]));
  }
  EXPECT_EQ(level1, 0.0); // level 1: both modes build G on the input
  EXPECT_GT(level2, 1e-6);
  EXPECT_GT(fixedDiff, 1e-6); // weights on V instead of G·V
}

TEST(LaplacianPyramidSignature, PrebuiltOperatorsGiveTheSameResultBitForBit)
{
  const test::Mesh mesh = test::icosphere(2);
  SignatureOptions options = levels(6);
  const SignatureOperators operators = buildSignatureOperators(mesh.positions, mesh.triangles, options);
  EXPECT_TRUE(operators.matches(static_cast<std::size_t>(mesh.positions.rows()), options));
  // One build, several runs that differ only in what the levels do.
  for (const auto& [m, laplacian, normalization, delta] :
    { std::make_tuple(6, LaplacianWeights::Updated, ScaleNormalization::None, false),
      std::make_tuple(2, LaplacianWeights::Fixed, ScaleNormalization::SqrtArea, true),
      std::make_tuple(9, LaplacianWeights::Updated, ScaleNormalization::MeanEdgeLength, true) })
  {
    options.numberOfLevels = m;
    options.laplacianWeights = laplacian;
    options.normalization = normalization;
    options.keepDelta = delta;
    const SignatureResult fresh = computeLaplacianPyramidSignature(mesh.positions, mesh.triangles, options);
    const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
    std::vector<double> signature(n * m), deltas(delta ? 3 * n * m : 0);
    const SignatureResult reused = computeLaplacianPyramidSignature(mesh.positions, mesh.triangles, operators, options,
      SignatureOutput{ signature.data(), delta ? deltas.data() : nullptr });
    EXPECT_EQ(signature, fresh.signature) << m;
    EXPECT_EQ(deltas, fresh.delta) << m;
    EXPECT_EQ(reused.sigma, fresh.sigma);
    EXPECT_EQ(reused.scale, fresh.scale);
  }
  // Operators of another σ, mode or mesh are refused.
  std::vector<double> out(mesh.positions.rows() * 2);
  SignatureOptions other = levels(2);
  other.sigmaFactor = 2.0;
  EXPECT_FALSE(operators.matches(static_cast<std::size_t>(mesh.positions.rows()), other));
  EXPECT_THROW(computeLaplacianPyramidSignature(
                 mesh.positions, mesh.triangles, operators, other, SignatureOutput{ out.data(), nullptr }),
    std::invalid_argument);
  other = levels(2);
  other.gaussianWeights = GaussianWeights::Updated;
  EXPECT_THROW(computeLaplacianPyramidSignature(
                 mesh.positions, mesh.triangles, operators, other, SignatureOutput{ out.data(), nullptr }),
    std::invalid_argument);
  const test::Mesh smaller = test::icosphere(1);
  EXPECT_THROW(computeLaplacianPyramidSignature(
                 smaller.positions, smaller.triangles, operators, levels(2), SignatureOutput{ out.data(), nullptr }),
    std::invalid_argument);
}

TEST(LaplacianPyramidSignature, ReportsProgressAndStopsWhenAsked)
{
  const test::Mesh mesh = test::icosphere(2);
  std::vector<double> seen;
  computeLaplacianPyramidSignature(mesh.positions, mesh.triangles, levels(5), serialFor, [&](double f) {
    seen.push_back(f);
    return true;
  });
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.back(), 1.0);
  int calls = 0;
  EXPECT_THROW(computeLaplacianPyramidSignature(
                 mesh.positions, mesh.triangles, levels(5), serialFor, [&](double) { return ++calls < 3; }),
    Cancelled);
}

TEST(LaplacianPyramidSignature, RejectsBadParametersAndInput)
{
  const test::Mesh mesh = test::icosphere(1);
  EXPECT_THROW(computeLaplacianPyramidSignature(mesh.positions, mesh.triangles, levels(0)), std::invalid_argument);
  SignatureOptions badFactor = levels(2);
  badFactor.sigmaFactor = -1.0;
  EXPECT_THROW(computeLaplacianPyramidSignature(mesh.positions, mesh.triangles, badFactor), std::invalid_argument);
  Points withNan = mesh.positions;
  withNan(3, 1) = std::nan("");
  EXPECT_THROW(computeLaplacianPyramidSignature(withNan, mesh.triangles, levels(2)), std::invalid_argument);
  EXPECT_THROW(computeLaplacianPyramidSignature(mesh.positions, Triangles(0, 3), levels(2)), std::invalid_argument);
  Points collapsed = Points::Zero(mesh.positions.rows(), 3);
  EXPECT_THROW(computeLaplacianPyramidSignature(collapsed, mesh.triangles, levels(2)), std::invalid_argument);
}

TEST(LaplacianPyramidSignature, IsolatedVerticesGetZero)
{
  test::Mesh mesh = test::icosphere(1);
  mesh.positions.conservativeResize(mesh.positions.rows() + 1, 3);
  mesh.positions.row(mesh.positions.rows() - 1) << 0.0, 0.0, 0.0; // inside the sphere, in no triangle
  const SignatureResult r = computeLaplacianPyramidSignature(mesh.positions, mesh.triangles, levels(3));
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_EQ(r.signature[(mesh.positions.rows() - 1) * 3 + k], 0.0);
  }
}

} // namespace
} // namespace lps
