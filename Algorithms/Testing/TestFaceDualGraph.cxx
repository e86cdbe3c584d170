#include "FaceDualGraph.h"

#include "WorkerPool.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>
#include <vector>

namespace lps
{
namespace
{

struct PolygonMesh
{
  Points positions;
  std::vector<std::int64_t> offsets{ 0 }, corners;
  void add(const std::vector<std::int64_t>& polygon)
  {
    corners.insert(corners.end(), polygon.begin(), polygon.end());
    offsets.push_back(static_cast<std::int64_t>(corners.size()));
  }
};

/// The links by definition: every side (a → b, a ≠ b) keyed by its edge, then every pair of sides of one edge from
/// two polygons; the crease angle only where the edge has exactly two sides, of two polygons, in opposite directions.
struct Link
{
  std::int32_t lo, hi, face;
  double distance, cut;
};

std::vector<std::vector<Link>> linksByDefinition(
  const PolygonMesh& mesh, const FaceGeometry& geometry, double crease, double& meanEdgeLength)
{
  struct Side
  {
    std::int32_t face;
    bool forward;
  };
  std::map<std::pair<std::int32_t, std::int32_t>, std::vector<Side>> edges;
  const std::size_t faces = mesh.offsets.size() - 1;
  for (std::size_t f = 0; f < faces; ++f)
  {
    const std::int64_t begin = mesh.offsets[f], end = mesh.offsets[f + 1];
    for (std::int64_t k = begin; k < end; ++k)
    {
      const auto a = static_cast<std::int32_t>(mesh.corners[k]);
      const auto b = static_cast<std::int32_t>(mesh.corners[k + 1 < end ? k + 1 : begin]);
      if (a != b)
      {
        edges[{ std::min(a, b), std::max(a, b) }].push_back({ static_cast<std::int32_t>(f), a < b });
      }
    }
  }
  std::vector<std::vector<Link>> links(faces);
  double sum = 0.0;
  for (const auto& [edge, sides] : edges)
  {
    const double length = (mesh.positions.row(edge.first) - mesh.positions.row(edge.second)).norm();
    sum += length;
    const bool manifold = sides.size() == 2 && sides[0].face != sides[1].face && sides[0].forward != sides[1].forward;
    for (std::size_t p = 0; p < sides.size(); ++p)
    {
      for (std::size_t q = 0; q < sides.size(); ++q)
      {
        const std::int32_t f = sides[p].face, g = sides[q].face;
        if (p == q || f == g)
        {
          continue;
        }
        const auto lo = static_cast<std::size_t>(std::min(f, g)), hi = static_cast<std::size_t>(std::max(f, g));
        const double angle = manifold ? concaveAngle(geometry, lo, hi) : 0.0;
        links[static_cast<std::size_t>(f)].push_back({ edge.first, edge.second, g,
          (geometry.centroid[lo] - geometry.centroid[hi]).norm(), length * std::exp(-angle / crease) });
      }
    }
  }
  for (auto& row : links)
  {
    std::stable_sort(row.begin(), row.end(),
      [](const Link& x, const Link& y) { return std::tie(x.lo, x.hi, x.face) < std::tie(y.lo, y.hi, y.face); });
  }
  meanEdgeLength = edges.empty() ? 0.0 : sum / static_cast<double>(edges.size());
  return links;
}

void expectGraphByDefinition(const PolygonMesh& mesh, const ParallelFor& parallelFor)
{
  const double crease = 15.0 * M_PI / 180.0;
  const FaceGeometry geometry = faceGeometry(mesh.offsets, mesh.corners, mesh.positions, parallelFor);
  const DualGraph graph = dualGraph(mesh.offsets, mesh.corners, mesh.positions, geometry, crease, parallelFor);
  double mean = 0.0;
  const auto expected = linksByDefinition(mesh, geometry, crease, mean);
  ASSERT_EQ(graph.start.size(), expected.size() + 1);
  for (std::size_t f = 0; f < expected.size(); ++f)
  {
    ASSERT_EQ(graph.start[f + 1] - graph.start[f], static_cast<std::int64_t>(expected[f].size())) << "face " << f;
    for (std::size_t i = 0; i < expected[f].size(); ++i)
    {
      const auto k = static_cast<std::size_t>(graph.start[f]) + i;
      EXPECT_EQ(graph.neighbour[k], expected[f][i].face) << "face " << f << " link " << i;
      EXPECT_EQ(graph.distance[k], expected[f][i].distance) << "face " << f << " link " << i;
      EXPECT_EQ(graph.cut[k], expected[f][i].cut) << "face " << f << " link " << i;
    }
  }
  EXPECT_NEAR(graph.meanEdgeLength, mean, 1e-12 * std::max(1.0, mean));
}

/// A random grid-like surface of triangles and quads, with extra polygons that make non-manifold edges (a third
/// polygon on an edge), flipped polygons (inconsistent orientation), repeated corners and zero-length sides.
PolygonMesh messyMesh(unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> height(-0.3, 0.3);
  constexpr int N = 9;
  PolygonMesh mesh;
  mesh.positions.resize(N * N, 3);
  for (int j = 0; j < N; ++j)
  {
    for (int i = 0; i < N; ++i)
    {
      mesh.positions.row(j * N + i) << i, j, height(random);
    }
  }
  const auto id = [](int i, int j) { return static_cast<std::int64_t>(j * N + i); };
  std::uniform_int_distribution<int> kind(0, 9);
  for (int j = 0; j + 1 < N; ++j)
  {
    for (int i = 0; i + 1 < N; ++i)
    {
      const std::int64_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      switch (kind(random))
      {
        case 0:
          mesh.add({ a, b, c, d });
          break;
        case 1:
          mesh.add({ a, d, c, b }); // flipped
          break;
        case 2:
          mesh.add({ a, b, b, c, d }); // a repeated corner: a zero-length side
          break;
        case 3:
          mesh.add({ a, b, c });
          mesh.add({ a, c, d });
          mesh.add({ a, c, b }); // a third polygon on the diagonal and on two grid edges
          break;
        default:
          mesh.add({ a, b, c });
          mesh.add({ a, c, d });
      }
    }
  }
  mesh.add({ id(0, 0), id(1, 0), id(0, 0), id(1, 0) });           // one edge twice in one polygon, both ways
  mesh.add({ id(2, 0), id(3, 0), id(2, 0), id(5, 5), id(1, 5) }); // a border edge twice here, once in the grid
  return mesh;
}

TEST(FaceDualGraph, LinksAreEveryPairOfSidesOfAnEdgeFromTwoPolygons)
{
  WorkerPool pool(3);
  const ParallelFor threaded = [&](std::size_t n, const RangeBody& body) { pool.run(n, body); };
  for (unsigned seed = 1; seed <= 20; ++seed)
  {
    SCOPED_TRACE(seed);
    const PolygonMesh mesh = messyMesh(seed);
    expectGraphByDefinition(mesh, serialFor);
    expectGraphByDefinition(mesh, threaded);
  }
}

TEST(FaceDualGraph, CreaseWeightOnlyWhereTwoFacesMeetConsistently)
{
  // Two triangles folded up along the edge 0–1 (a concave valley seen from their normals' side), and the same with
  // the second triangle flipped: the crease makes the first cut cheaper; the flipped pair is cut at the full length.
  PolygonMesh valley, flipped;
  for (PolygonMesh* mesh : { &valley, &flipped })
  {
    mesh->positions.resize(4, 3);
    mesh->positions << 0, 0, 0, 1, 0, 0, 0.5, -1, 0, 0.5, 1, 1;
  }
  valley.add({ 0, 1, 3 });
  valley.add({ 1, 0, 2 });
  flipped.add({ 0, 1, 3 });
  flipped.add({ 0, 1, 2 });
  for (const PolygonMesh* mesh : { &valley, &flipped })
  {
    const FaceGeometry geometry = faceGeometry(mesh->offsets, mesh->corners, mesh->positions, serialFor);
    const DualGraph graph = dualGraph(mesh->offsets, mesh->corners, mesh->positions, geometry, 0.25, serialFor);
    ASSERT_EQ(graph.neighbour.size(), 2u);
    EXPECT_EQ(graph.cut[0], graph.cut[1]);
    if (mesh == &valley)
    {
      EXPECT_GT(concaveAngle(geometry, 0, 1), 0.5);
      EXPECT_LT(graph.cut[0], 0.2);
    }
    else
    {
      EXPECT_EQ(graph.cut[0], 1.0);
    }
  }
}

TEST(FaceDualGraph, APolygonOfManyCornersLinksToEachFaceAroundIt)
{
  // A cone: a fan of 100k triangles around an apex, capped by one polygon of 100k corners (facing down, against the
  // fan). Every fan triangle shares one side with the cap. Also a guard against work quadratic in a polygon's corners
  // or a vertex's polygons (a construction that merged the two ends' polygon lists took 11 s here).
  constexpr std::int64_t K = 100000;
  PolygonMesh mesh;
  mesh.positions.resize(K + 1, 3);
  for (std::int64_t k = 0; k < K; ++k)
  {
    const double t = 2.0 * M_PI * static_cast<double>(k) / K;
    mesh.positions.row(k) << std::cos(t), std::sin(t), 0.0;
  }
  mesh.positions.row(K) << 0.0, 0.0, 1.0;
  std::vector<std::int64_t> cap(K);
  for (std::int64_t k = 0; k < K; ++k)
  {
    cap[static_cast<std::size_t>(k)] = K - 1 - k; // facing down, against the fan
  }
  mesh.add(cap);
  for (std::int64_t k = 0; k < K; ++k)
  {
    mesh.add({ k, (k + 1) % K, K });
  }
  const FaceGeometry geometry = faceGeometry(mesh.offsets, mesh.corners, mesh.positions, serialFor);
  const DualGraph graph = dualGraph(mesh.offsets, mesh.corners, mesh.positions, geometry, 0.25, serialFor);
  ASSERT_EQ(graph.start[1], K);
  for (std::int64_t k = 1; k <= K; ++k)
  {
    ASSERT_EQ(graph.start[k + 1] - graph.start[k], 3) << "fan triangle " << k - 1;
  }
  std::vector<std::int32_t> around(graph.neighbour.begin(), graph.neighbour.begin() + K);
  std::sort(around.begin(), around.end());
  for (std::int32_t k = 0; k < K; ++k)
  {
    ASSERT_EQ(around[static_cast<std::size_t>(k)], k + 1);
  }
}

} // namespace
} // namespace lps
