#include "ChiSquareMatching.h"
#include "ContextSignature.h"

#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>

namespace lps
{
namespace
{

/// The definition, literally: a breadth-first search from every vertex on its own.
std::vector<double> naiveContext(const SparseRows& rings, const std::vector<double>& signature, int m, int nr)
{
  const std::size_t n = rings.rows();
  const std::size_t width = static_cast<std::size_t>(m) * (nr + 1);
  std::vector<double> context(n * width, 0.0);
  for (std::size_t v = 0; v < n; ++v)
  {
    std::vector<int> hops(n, -1);
    std::queue<std::size_t> queue;
    hops[v] = 0;
    queue.push(v);
    std::vector<std::vector<std::size_t>> ring(nr + 1);
    while (!queue.empty())
    {
      const std::size_t u = queue.front();
      queue.pop();
      ring[hops[u]].push_back(u);
      if (hops[u] == nr)
      {
        continue;
      }
      for (std::int64_t e = rings.rowStart[u]; e < rings.rowStart[u + 1]; ++e)
      {
        const std::size_t w = static_cast<std::size_t>(rings.column[e]);
        if (hops[w] < 0)
        {
          hops[w] = hops[u] + 1;
          queue.push(w);
        }
      }
    }
    for (int i = 0; i <= nr; ++i)
    {
      for (int k = 0; k < m; ++k)
      {
        double& out = context[v * width + i * m + k];
        if (ring[i].empty())
        {
          out = context[v * width + (i - 1) * m + k];
          continue;
        }
        for (const std::size_t u : ring[i])
        {
          out += signature[u * m + k];
        }
        out /= static_cast<double>(ring[i].size());
      }
    }
  }
  return context;
}

TEST(ContextSignature, MatchesAPerVertexBreadthFirstSearchIncludingSmallComponents)
{
  // A sphere plus a separate 4-vertex patch far away: its rings run out after 1-2 hops.
  test::Mesh mesh = test::icosphere(2);
  const Eigen::Index base = mesh.positions.rows();
  mesh.positions.conservativeResize(base + 4, 3);
  mesh.positions.bottomRows(4) << 10, 0, 0, 11, 0, 0, 10, 1, 0, 11, 1, 0;
  const Eigen::Index faces = mesh.triangles.rows();
  mesh.triangles.conservativeResize(faces + 2, 3);
  mesh.triangles.bottomRows(2) << base, base + 1, base + 3, base, base + 3, base + 2;
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  const SparseRows rings = buildOneRings(mesh.triangles, buildMeshTopology(n, mesh.triangles));
  const int m = 5, nr = 6;
  std::vector<double> signature(n * m);
  std::mt19937 random(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& s : signature)
  {
    s = u(random);
  }
  const std::vector<double> expected = naiveContext(rings, signature, m, nr);
  const Points* const orders[] = { nullptr, &mesh.positions }; // id order and Morton order of the sources
  for (const Points* positions : orders)
  {
    std::vector<double> context(n * m * (nr + 1), -1.0);
    contextSignature(rings, positions, signature.data(), m, nr, context.data());
    for (std::size_t i = 0; i < context.size(); ++i)
    {
      ASSERT_NEAR(context[i], expected[i], 1e-13) << "value " << i;
    }
  }
  // The separate patch: its corner `base` touches the three others, so rings 2.. are empty and repeat ring 1.
  const std::size_t corner = static_cast<std::size_t>(base), width = m * (nr + 1);
  std::vector<double> context(n * width);
  contextSignature(rings, nullptr, signature.data(), m, nr, context.data());
  for (int k = 0; k < m; ++k)
  {
    const double ring1 =
      (signature[(corner + 1) * m + k] + signature[(corner + 2) * m + k] + signature[(corner + 3) * m + k]) / 3.0;
    EXPECT_NEAR(context[corner * width + m + k], ring1, 1e-15);
    for (int i = 2; i <= nr; ++i)
    {
      EXPECT_EQ(context[corner * width + i * m + k], context[corner * width + m + k]);
    }
  }
  EXPECT_THROW(contextSignature(rings, nullptr, signature.data(), 0, nr, context.data()), std::invalid_argument);
}

TEST(ContextSignature, RingsOnAHandMadeGrid)
{
  const int cells = 6;
  const test::Mesh grid = test::planarGrid(cells);
  const std::size_t n = static_cast<std::size_t>(grid.positions.rows());
  const SparseRows rings = buildOneRings(grid.triangles, buildMeshTopology(n, grid.triangles));
  // Signature = 1 at one vertex only: the context at v then is 1/|ring_i(v)| in the ring holding it.
  const std::size_t centre = 3 * (cells + 1) + 3;
  std::vector<double> signature(n, 0.0);
  signature[centre] = 1.0;
  const int nr = 3;
  std::vector<double> context(n * (nr + 1));
  contextSignature(rings, nullptr, signature.data(), 1, nr, context.data());
  EXPECT_EQ(context[centre * (nr + 1)], 1.0);
  // The grid's diagonals (a, d) make the centre's 1-ring 6 vertices; its neighbour (x+1) sees it in ring 1.
  const std::size_t right = centre + 1;
  EXPECT_GT(context[right * (nr + 1) + 1], 0.0);
  EXPECT_EQ(context[right * (nr + 1) + 2], 0.0);
  EXPECT_NEAR(context[right * (nr + 1) + 1], 1.0 / (rings.rowStart[right + 1] - rings.rowStart[right]), 1e-15);
}

TEST(ChiSquare, ZeroOnIdenticalSymmetricNonNegativeAndZeroDenominators)
{
  const double a[4] = { 0.5, 0.0, 2.0, 1.0 };
  const double b[4] = { 0.25, 0.0, 1.0, 3.0 };
  EXPECT_EQ(chiSquareDistance(a, a, 4), 0.0);
  EXPECT_EQ(chiSquareDistance(a, b, 4), chiSquareDistance(b, a, 4));
  const double expected = 0.0625 / 0.75 + 0.0 + 1.0 / 3.0 + 4.0 / 4.0; // the 0/0 term counts 0
  EXPECT_NEAR(chiSquareDistance(a, b, 4), expected, 1e-15);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> rows(50 * 7);
  for (double& x : rows)
  {
    x = u(random);
  }
  std::vector<double> d(50);
  chiSquareDistances(rows.data(), 50, 7, rows.data() + 3 * 7, d.data());
  for (int i = 0; i < 50; ++i)
  {
    EXPECT_GE(d[i], 0.0);
    EXPECT_EQ(d[i], chiSquareDistance(rows.data() + 3 * 7, rows.data() + i * 7, 7));
  }
  EXPECT_EQ(d[3], 0.0);
}

} // namespace
} // namespace lps

namespace lps
{
namespace
{
TEST(ChiSquare, CandidatesMergeNearbyVerticesAndSkipTheSource)
{
  // Five points on a line, 1 apart; distances make 0, 1, 2 the best three, but 1 is within 1.5 of 0.
  Points p(5, 3);
  p << 0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0, 10, 0, 0;
  const std::vector<double> d = { 0.1, 0.2, 0.3, 0.4, 0.5 };
  std::vector<Candidate> c = selectCandidates(d, p, 3, 1.5);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].pointId, 0);
  EXPECT_EQ(c[1].pointId, 2); // 1 merged into 0
  EXPECT_EQ(c[2].pointId, 4); // 3 merged into 2
  EXPECT_EQ(c[1].distance, 0.3);
  c = selectCandidates(d, p, 2, 0.0, 0); // no merging, source 0 excluded
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].pointId, 1);
  EXPECT_EQ(c[1].pointId, 2);
  EXPECT_EQ(selectCandidates(d, p, 10, 100.0).size(), 1u); // everything merges into the best
  const std::vector<double> ties = { 0.5, 0.5, 0.5, 0.5, 0.5 };
  EXPECT_EQ(selectCandidates(ties, p, 1, 0.0)[0].pointId, 0); // ties go to the smaller id
}
} // namespace
} // namespace lps
