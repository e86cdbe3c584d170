#include "GeodesicBall.h"

#include "ChiSquareMatching.h"
#include "MeshTopology.h"
#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace lps
{
namespace
{

SparseRows oneRingsOf(const test::Mesh& mesh)
{
  return buildOneRings(
    mesh.triangles, buildMeshTopology(static_cast<std::size_t>(mesh.positions.rows()), mesh.triangles));
}

std::map<std::int32_t, double> asMap(const std::vector<BallVertex>& ball)
{
  std::map<std::int32_t, double> byVertex;
  for (const BallVertex& b : ball)
  {
    EXPECT_TRUE(byVertex.emplace(b.vertex, b.distance).second) << "vertex " << b.vertex << " listed twice";
  }
  return byVertex;
}

/// Every pair's shortest edge path by Floyd–Warshall: the reference the Dijkstra ball is checked against.
std::vector<std::vector<double>> allPairsEdgeDistances(const test::Mesh& mesh)
{
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  std::vector<std::vector<double>> d(n, std::vector<double>(n, std::numeric_limits<double>::infinity()));
  for (std::size_t v = 0; v < n; ++v)
  {
    d[v][v] = 0.0;
  }
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const std::int32_t a = mesh.triangles(t, c), b = mesh.triangles(t, (c + 1) % 3);
      d[a][b] = d[b][a] = (mesh.positions.row(a) - mesh.positions.row(b)).norm();
    }
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      for (std::size_t j = 0; j < n; ++j)
      {
        d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
      }
    }
  }
  return d;
}

TEST(GeodesicBall, GridDistancesFollowTheEdges)
{
  // Unit grid split along the (+1, +1) diagonals: from the corner, (i, j) is |i − j| + √2 min(i, j) away.
  const int cells = 6;
  const test::Mesh grid = test::planarGrid(cells);
  const SparseRows rings = oneRingsOf(grid);
  const double radius = 3.5;
  const std::vector<BallVertex> ball = geodesicBall(grid.positions, rings, 0, radius);
  ASSERT_FALSE(ball.empty());
  EXPECT_EQ(ball.front().vertex, 0);
  EXPECT_EQ(ball.front().distance, 0.0);
  for (std::size_t k = 1; k < ball.size(); ++k)
  {
    EXPECT_LE(ball[k - 1].distance, ball[k].distance) << "not in settling order at " << k;
  }
  const std::map<std::int32_t, double> got = asMap(ball);
  for (int j = 0; j <= cells; ++j)
  {
    for (int i = 0; i <= cells; ++i)
    {
      const double expected = std::abs(i - j) + std::sqrt(2.0) * std::min(i, j);
      const auto it = got.find(j * (cells + 1) + i);
      if (expected <= radius)
      {
        ASSERT_NE(it, got.end()) << "(" << i << ", " << j << ") at " << expected << " is missing";
        EXPECT_NEAR(it->second, expected, 1e-12);
      }
      else
      {
        EXPECT_EQ(it, got.end()) << "(" << i << ", " << j << ") at " << expected << " is outside " << radius;
      }
    }
  }
}

TEST(GeodesicBall, MatchesAllPairsShortestPathsOnAnIrregularMesh)
{
  const test::Mesh grid = test::planarGrid(5, 0.3);
  const SparseRows rings = oneRingsOf(grid);
  const std::vector<std::vector<double>> reference = allPairsEdgeDistances(grid);
  for (const double radius : { 0.5, 1.0, 2.25, 4.0 })
  {
    for (std::size_t source = 0; source < reference.size(); source += 5)
    {
      const std::map<std::int32_t, double> got = asMap(geodesicBall(grid.positions, rings, source, radius));
      for (std::size_t v = 0; v < reference.size(); ++v)
      {
        const auto it = got.find(static_cast<std::int32_t>(v));
        ASSERT_EQ(it != got.end(), reference[source][v] <= radius)
          << "source " << source << ", vertex " << v << ", radius " << radius;
        if (it != got.end())
        {
          EXPECT_NEAR(it->second, reference[source][v], 1e-12);
        }
      }
    }
  }
}

TEST(GeodesicBall, EdgeCases)
{
  // Two triangles sharing no vertex, the second with a corner duplicated at the same place; vertex 6 is isolated.
  test::Mesh mesh;
  mesh.positions.resize(7, 3);
  mesh.positions << 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 0, 0, 5, 0, 0, 6, 1, 0, 9, 9, 9;
  mesh.triangles.resize(2, 3);
  mesh.triangles << 0, 1, 2, 3, 4, 5;
  const SparseRows rings = oneRingsOf(mesh);

  const std::vector<BallVertex> alone = geodesicBall(mesh.positions, rings, 0, 0.0);
  ASSERT_EQ(alone.size(), 1u); // radius 0: the source alone
  EXPECT_EQ(alone[0].vertex, 0);
  const std::map<std::int32_t, double> twins = asMap(geodesicBall(mesh.positions, rings, 3, 0.0));
  EXPECT_EQ(twins, (std::map<std::int32_t, double>{ { 3, 0.0 }, { 4, 0.0 } })); // a coincident neighbour is at 0
  const std::map<std::int32_t, double> unit = asMap(geodesicBall(mesh.positions, rings, 0, 1.0));
  EXPECT_EQ(unit, (std::map<std::int32_t, double>{ { 0, 0.0 }, { 1, 1.0 }, { 2, 1.0 } })); // the radius is inclusive
  // An infinite radius gives the connected component, never the other one.
  EXPECT_EQ(geodesicBall(mesh.positions, rings, 1, std::numeric_limits<double>::infinity()).size(), 3u);
  const std::vector<BallVertex> isolated = geodesicBall(mesh.positions, rings, 6, 100.0);
  ASSERT_EQ(isolated.size(), 1u);
  EXPECT_EQ(isolated[0].vertex, 6);
}

TEST(GeodesicBall, RejectsBadArguments)
{
  const test::Mesh grid = test::planarGrid(2);
  const SparseRows rings = oneRingsOf(grid);
  EXPECT_THROW(geodesicBall(grid.positions, rings, 9, 1.0), std::invalid_argument); // 9 vertices: ids 0..8
  EXPECT_THROW(geodesicBall(grid.positions, rings, 0, -0.5), std::invalid_argument);
  EXPECT_THROW(geodesicBall(grid.positions, rings, 0, std::nan("")), std::invalid_argument);
  const Points fewer = grid.positions.topRows(4);
  EXPECT_THROW(geodesicBall(fewer, rings, 0, 1.0), std::invalid_argument);
}

TEST(GeodesicBall, ReusedWorkspaceGivesEachBallExactly)
{
  // Balls of every size one after another (the workspace keeps stale states of the earlier ones) equal the one-off
  // search vertex by vertex, in the same order; the edge cases too.
  const test::Mesh grid = test::planarGrid(7, 0.3);
  const SparseRows rings = oneRingsOf(grid);
  GeodesicBalls balls(grid.positions, rings);
  for (const double radius : { 3.0, 0.5, 0.0, 1.5, std::numeric_limits<double>::infinity(), 1.0 })
  {
    for (std::size_t source = 0; source < static_cast<std::size_t>(grid.positions.rows()); source += 3)
    {
      const std::vector<BallVertex> once = geodesicBall(grid.positions, rings, source, radius);
      const std::vector<BallVertex>& reused = balls.ball(source, radius);
      ASSERT_EQ(reused.size(), once.size()) << "source " << source << ", radius " << radius;
      for (std::size_t k = 0; k < once.size(); ++k)
      {
        EXPECT_EQ(reused[k].vertex, once[k].vertex);
        EXPECT_EQ(reused[k].distance, once[k].distance);
      }
    }
  }
  EXPECT_THROW(balls.ball(static_cast<std::size_t>(grid.positions.rows()), 1.0), std::invalid_argument);
  EXPECT_THROW(balls.ball(0, -1.0), std::invalid_argument);
  EXPECT_EQ(balls.ball(0, 0.0).size(), 1u); // still usable after a refused call
  const Points fewer = grid.positions.topRows(4);
  EXPECT_THROW(GeodesicBalls(fewer, rings), std::invalid_argument);
}

TEST(ChiSquare, CandidatesSkipAnExcludedSet)
{
  Points p(5, 3);
  p << 0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0, 10, 0, 0;
  const std::vector<double> d = { 0.1, 0.2, 0.3, 0.4, 0.5 };
  // The source 0 and its neighbour 1 are left out; unsorted, repeated and out-of-range ids change nothing.
  std::vector<Candidate> c = selectCandidates(d, p, 2, 0.0, std::vector<std::int32_t>{ 1, 0, 1, 99, -3 });
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].pointId, 2);
  EXPECT_EQ(c[1].pointId, 3);
  EXPECT_EQ(selectCandidates(d, p, 5, 0.0, std::vector<std::int32_t>{ 0, 1, 2, 3, 4 }).size(), 0u);
  EXPECT_EQ(selectCandidates(d, p, 1, 0.0, std::vector<std::int32_t>{})[0].pointId, 0);
}

} // namespace
} // namespace lps
