#include "SignatureCost.h"

#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lps
{
namespace
{

TEST(SignatureCost, TheBallGrowsWithSigmaSquaredAndTheWarningsFollowTheEstimate)
{
  const test::Mesh grid = test::planarGrid(40); // 41 × 41 vertices over [0, 40]²
  const double n = static_cast<double>(grid.positions.rows());
  SignatureOptions options;
  const SignatureCostEstimate unit = estimateSignatureCost(grid.positions, grid.triangles, options);
  ASSERT_TRUE(unit.valid);
  // The sides of the grid's triangles: two of length 1, one of √2; the area 40².
  const double meanSide = (2.0 + std::sqrt(2.0)) / 3.0;
  EXPECT_NEAR(unit.sigma, meanSide, 1e-12);
  EXPECT_NEAR(unit.ballVertices, 1.0 + std::acos(-1.0) * 9.0 * meanSide * meanSide * n / 1600.0, 1e-9);
  EXPECT_NEAR(unit.gaussianBytes, unit.ballVertices * n * 24.0, 1e-3);
  options.sigmaFactor = 3.0;
  const SignatureCostEstimate wide = estimateSignatureCost(grid.positions, grid.triangles, options);
  EXPECT_NEAR(wide.ballVertices - 1.0, 9.0 * (unit.ballVertices - 1.0), 1e-9);
  // Applying G is only part of a level: 9 times the ball costs more, but less than 9 times the time.
  EXPECT_GT(wide.seconds, unit.seconds);
  EXPECT_LT(wide.seconds, 9.0 * unit.seconds);
  options.sigma = 10.0; // an absolute σ wins over the factor; the ball cannot hold more than the mesh
  EXPECT_EQ(estimateSignatureCost(grid.positions, grid.triangles, options).ballVertices, n);

  // No warning for the defaults on a machine of 24 GiB; the memory warning where G needs over half of it; the time
  // warning past 1000 levels or a minute.
  const SignatureOptions defaults;
  EXPECT_TRUE(signatureCostWarnings(unit, grid.positions.rows(), defaults, 24.0 * (1 << 30)).empty());
  const std::vector<std::string> memory =
    signatureCostWarnings(unit, grid.positions.rows(), defaults, 1.5 * unit.gaussianBytes);
  ASSERT_EQ(memory.size(), 1u);
  EXPECT_NE(memory[0].find("over half of"), std::string::npos) << memory[0];
  EXPECT_NE(signatureCostWarnings(unit, grid.positions.rows(), defaults, 0.5 * unit.gaussianBytes)[0].find("more than"),
    std::string::npos);
  EXPECT_TRUE(signatureCostWarnings(unit, grid.positions.rows(), defaults, 0.0).empty()) << "memory unknown";
  SignatureOptions many;
  many.numberOfLevels = 1001;
  const std::vector<std::string> time = signatureCostWarnings(
    estimateSignatureCost(grid.positions, grid.triangles, many), grid.positions.rows(), many, 0.0);
  ASSERT_EQ(time.size(), 1u);
  EXPECT_NE(time[0].find("1001 levels on 1681 vertices"), std::string::npos) << time[0];
  SignatureOptions fixed, updated;
  updated.gaussianWeights = GaussianWeights::Updated; // G rebuilt at every level
  EXPECT_NEAR(estimateSignatureCost(grid.positions, grid.triangles, updated).seconds,
    10.0 * estimateSignatureCost(grid.positions, grid.triangles, fixed).seconds, 1e-12);
}

TEST(SignatureCost, AMeshWithoutAreaHasNoEstimate)
{
  test::Mesh flat = test::planarGrid(4);
  flat.positions.setZero(); // every triangle degenerate
  EXPECT_FALSE(estimateSignatureCost(flat.positions, flat.triangles, SignatureOptions{}).valid);
  EXPECT_TRUE(signatureCostWarnings(
    estimateSignatureCost(flat.positions, flat.triangles, SignatureOptions{}), 25, SignatureOptions{}, 1.0)
                .empty());
}

} // namespace
} // namespace lps
