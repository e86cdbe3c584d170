#include "GaussianOperator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace lps
{
namespace
{

Points randomCloud(int n, double scale, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(0.0, scale);
  Points p(n, 3);
  for (int i = 0; i < n; ++i)
  {
    p.row(i) << u(random), u(random), u(random);
  }
  return p;
}

/// The definition, literally: O(n²) over all pairs.
double bruteForceEntry(const Points& p, double sigma, int i, int j)
{
  double sum = 0.0;
  for (int k = 0; k < p.rows(); ++k)
  {
    const double d2 = (p.row(k) - p.row(i)).squaredNorm();
    if (std::sqrt(d2) < 3 * sigma)
    {
      sum += std::exp(-d2 / (2 * sigma * sigma));
    }
  }
  const double d2 = (p.row(j) - p.row(i)).squaredNorm();
  return std::sqrt(d2) < 3 * sigma ? std::exp(-d2 / (2 * sigma * sigma)) / sum : 0.0;
}

TEST(GaussianOperator, MatchesTheBruteForceDefinitionAndRowsSumToOne)
{
  const Points p = randomCloud(400, 1.0, 3);
  for (const double sigma : { 0.03, 0.08, 0.5 })
  {
    const SparseRows G = buildGaussianOperator(p, sigma, 1u << 30);
    ASSERT_EQ(G.rows(), 400u);
    std::size_t nonZero = 0;
    for (int i = 0; i < 400; ++i)
    {
      double rowSum = 0.0;
      bool hasSelf = false;
      for (std::int64_t e = G.rowStart[i]; e < G.rowStart[i + 1]; ++e)
      {
        rowSum += G.value[e];
        hasSelf = hasSelf || G.column[e] == i;
        EXPECT_NEAR(G.value[e], bruteForceEntry(p, sigma, i, G.column[e]), 1e-14);
        for (std::int64_t f = G.rowStart[i]; f < e; ++f)
        {
          EXPECT_NE(G.column[f], G.column[e]); // each neighbour once
        }
      }
      EXPECT_NEAR(rowSum, 1.0, 1e-14);
      EXPECT_TRUE(hasSelf);
      for (int j = 0; j < 400; ++j)
      {
        nonZero += bruteForceEntry(p, sigma, i, j) > 0.0;
      }
    }
    EXPECT_EQ(G.entries(), nonZero) << "sigma " << sigma; // nothing inside the ball missed, nothing outside kept
  }
}

TEST(GaussianOperator, AppliesAsAWeightedMean)
{
  const Points p = randomCloud(200, 1.0, 5);
  const SparseRows G = buildGaussianOperator(p, 0.1, 1u << 30);
  Points constant = Points::Constant(200, 3, 2.5);
  Points out;
  applyRows(G, constant, out);
  EXPECT_LT((out.array() - 2.5).abs().maxCoeff(), 1e-14);
}

TEST(GaussianOperator, HandlesCoincidentPointsAndHugeExtents)
{
  Points same = Points::Constant(5, 3, 1.0);
  const SparseRows G = buildGaussianOperator(same, 0.1, 1u << 30);
  EXPECT_EQ(G.entries(), 25u);
  // Two tiny clusters 1e12 apart: the grid caps its cell count and still finds each cluster's neighbours.
  Points far(4, 3);
  far << 0, 0, 0, 1e-3, 0, 0, 1e12, 0, 0, 1e12 + 1e-3 * 1e3, 0, 0;
  const SparseRows H = buildGaussianOperator(far, 1e-3, 1u << 30);
  EXPECT_EQ(H.rowStart[1] - H.rowStart[0], 2);
  EXPECT_EQ(H.rowStart[3] - H.rowStart[2], 1); // 1e12 + 1 is 1 unit away: outside the 3e-3 ball
}

TEST(GaussianOperator, RejectsBadSigmaAndOversizedOperators)
{
  const Points p = randomCloud(50, 1.0, 9);
  EXPECT_THROW(buildGaussianOperator(p, 0.0, 1000), std::invalid_argument);
  EXPECT_THROW(buildGaussianOperator(p, -1.0, 1000), std::invalid_argument);
  EXPECT_THROW(buildGaussianOperator(p, std::nan(""), 1000), std::invalid_argument);
  EXPECT_THROW(buildGaussianOperator(p, 10.0, 1000), std::length_error); // 2500 entries > 1000
}

} // namespace
} // namespace lps
