#include "Handedness.h"

#include "RobustSignature.h"
#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace lps
{
namespace
{

TEST(Handedness, LinearFieldsOnAPlaneGiveTheAreaForm)
{
  const test::Mesh grid = test::planarGrid(6, 0.3); // z = 0, triangles counter-clockwise seen from +z
  const Eigen::VectorXd x = grid.positions.col(0), y = grid.positions.col(1);
  const Eigen::VectorXd chi = handedness(grid.positions, grid.triangles, 2.0 * x, 3.0 * y);
  const Eigen::VectorXd swapped = handedness(grid.positions, grid.triangles, 3.0 * y, 2.0 * x);
  for (Eigen::Index i = 0; i < chi.size(); ++i)
  {
    EXPECT_NEAR(chi[i], 6.0, 1e-9) << "vertex " << i; // n · (2 e_x × 3 e_y)
    EXPECT_NEAR(swapped[i], -6.0, 1e-9);
  }
  // Fields that depend on each other have parallel gradients: no handedness.
  const Eigen::VectorXd f = x + 0.5 * y;
  EXPECT_LT(handedness(grid.positions, grid.triangles, f, -4.0 * f).cwiseAbs().maxCoeff(), 1e-12);
}

/// The vertex that the reflection x ↦ −x maps each vertex to (the icosphere is symmetric under it).
std::vector<Eigen::Index> mirrorOf(const Points& positions)
{
  std::map<std::tuple<long, long, long>, Eigen::Index> at;
  auto key = [](const Eigen::RowVector3d& p) {
    return std::make_tuple(std::lround(p[0] * 1e6), std::lround(p[1] * 1e6), std::lround(p[2] * 1e6));
  };
  for (Eigen::Index i = 0; i < positions.rows(); ++i)
  {
    at[key(positions.row(i))] = i;
  }
  std::vector<Eigen::Index> mirror(static_cast<std::size_t>(positions.rows()), -1);
  for (Eigen::Index i = 0; i < positions.rows(); ++i)
  {
    Eigen::RowVector3d p = positions.row(i);
    p[0] = -p[0];
    const auto found = at.find(key(p));
    mirror[static_cast<std::size_t>(i)] = found == at.end() ? -1 : found->second;
  }
  return mirror;
}

TEST(Handedness, AReflectionNegatesItAndARotationKeepsIt)
{
  const test::Mesh sphere = test::icosphere(3);
  const std::vector<Eigen::Index> mirror = mirrorOf(sphere.positions);
  ASSERT_EQ(std::count(mirror.begin(), mirror.end(), -1), 0);
  // Fields symmetric under x ↦ −x, with gradients in different directions.
  Eigen::VectorXd f(sphere.positions.rows()), g(sphere.positions.rows());
  for (Eigen::Index i = 0; i < f.size(); ++i)
  {
    const Eigen::RowVector3d p = sphere.positions.row(i);
    f[i] = p[2] + 0.7 * p[0] * p[0];
    g[i] = p[1] + 0.4 * p[0] * p[0] * p[2];
  }
  const Eigen::VectorXd chi = handedness(sphere.positions, sphere.triangles, f, g);
  double largest = 0.0;
  for (Eigen::Index i = 0; i < chi.size(); ++i)
  {
    EXPECT_NEAR(chi[mirror[i]], -chi[i], 1e-9) << "vertex " << i;
    largest = std::max(largest, std::abs(chi[i]));
  }
  EXPECT_GT(largest, 0.1);
  test::Mesh turned = sphere;
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -1, 2).normalized()).toRotationMatrix();
  turned.positions = (sphere.positions * rotation.transpose()).rowwise() + Eigen::RowVector3d(4, 5, 6);
  EXPECT_LT((handedness(turned.positions, turned.triangles, f, g) - chi).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_THROW(handedness(sphere.positions, sphere.triangles, f.head(3), g), std::invalid_argument);
}

TEST(Handedness, RobustContextTellsMirrorTwinsApart)
{
  // A sphere with bumps placed symmetrically in x but not in y or z: twins share every signature value and differ
  // only by the handedness parts, which swap.
  test::Mesh mesh = test::icosphere(4);
  const std::vector<Eigen::Index> mirror = mirrorOf(mesh.positions);
  ASSERT_EQ(std::count(mirror.begin(), mirror.end(), -1), 0);
  for (Eigen::Index i = 0; i < mesh.positions.rows(); ++i)
  {
    const Eigen::RowVector3d p = mesh.positions.row(i);
    const double bumps =
      std::exp(-8.0 * ((std::abs(p[0]) - 0.6) * (std::abs(p[0]) - 0.6) + (p[1] - 0.5) * (p[1] - 0.5))) +
      0.5 * std::exp(-10.0 * ((std::abs(p[0]) - 0.3) * (std::abs(p[0]) - 0.3) + (p[2] + 0.6) * (p[2] + 0.6)));
    mesh.positions.row(i) *= 1.0 + 0.15 * bumps;
  }
  const RobustOperators operators = buildRobustOperators(mesh.positions, mesh.triangles);
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  RobustSignatureOptions signatureOptions;
  signatureOptions.numberOfLevels = 6;
  const int m = 12;
  std::vector<double> signature(n * m);
  robustLaplacianPyramidSignature(mesh.positions, mesh.triangles, operators, signatureOptions, signature.data());
  RobustContextOptions options;
  options.numberOfScales = 3;
  options.coarseSpacing = 0.0; // the exact averages keep the mirror symmetry exactly (the aggregates do not)
  const int w = robustContextValuesPerScale(m, options);
  ASSERT_EQ(w, m + 2);
  std::vector<double> context(n * w * 4);
  robustContextSignature(mesh.positions, mesh.triangles, operators, signature.data(), m, options, context.data());
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::size_t twin = static_cast<std::size_t>(mirror[i]);
    for (int j = 0; j <= 3; ++j)
    {
      const double* a = &context[i * w * 4 + j * w];
      const double* b = &context[twin * w * 4 + j * w];
      for (int k = 0; k < m; ++k)
      {
        ASSERT_NEAR(a[k], b[k], 1e-9 + 1e-6 * std::abs(a[k])) << "vertex " << i << " scale " << j << " value " << k;
      }
      EXPECT_NEAR(a[m], b[m + 1], 1e-9 + 1e-6 * a[m]);
      EXPECT_NEAR(a[m + 1], b[m], 1e-9 + 1e-6 * a[m + 1]);
      largest = std::max(largest, a[m] + a[m + 1]);
    }
  }
  EXPECT_GT(largest, 0.0);
}

} // namespace
} // namespace lps
