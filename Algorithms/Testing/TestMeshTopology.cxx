#include "MeshTopology.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lps
{
namespace
{

TEST(MeshTopology, TetrahedronRingsAndIncidence)
{
  Triangles t(4, 3);
  t << 0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2;
  const MeshTopology topology = buildMeshTopology(5, t); // vertex 4 is isolated
  const SparseRows rings = buildOneRings(t, topology);
  for (std::size_t v = 0; v < 4; ++v)
  {
    EXPECT_EQ(topology.vertexTriangles.rowStart[v + 1] - topology.vertexTriangles.rowStart[v], 3);
    ASSERT_EQ(rings.rowStart[v + 1] - rings.rowStart[v], 3);
    for (std::int64_t k = rings.rowStart[v]; k < rings.rowStart[v + 1]; ++k)
    {
      EXPECT_NE(static_cast<std::size_t>(rings.column[k]), v);
    }
  }
  EXPECT_EQ(rings.rowStart[5], rings.rowStart[4]);
  EXPECT_EQ(topology.vertexTriangles.rowStart[5], topology.vertexTriangles.rowStart[4]);
}

TEST(MeshTopology, MeanEdgeLengthCountsEachEdgeOnceAndAreaSums)
{
  Points p(4, 3);
  p << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  Triangles t(2, 3);
  t << 0, 1, 2, 0, 2, 3;
  const MeshTopology topology = buildMeshTopology(4, t);
  EXPECT_NEAR(meanEdgeLength(p, t, topology), (4.0 + std::sqrt(2.0)) / 5.0, 1e-15);
  // A duplicated triangle, a repeated-corner one and a non-manifold fin add no edge twice.
  Points q(5, 3);
  q << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 0.5, 2.0;
  Triangles u(5, 3);
  u << 0, 1, 2, 0, 2, 3, 2, 1, 0, 0, 0, 2, 0, 2, 4;
  const double fin = (q.row(4) - q.row(0)).norm() + (q.row(4) - q.row(2)).norm();
  EXPECT_NEAR(meanEdgeLength(q, u, buildMeshTopology(5, u)), (4.0 + std::sqrt(2.0) + fin) / 7.0, 1e-15);
  EXPECT_NEAR(surfaceArea(p, t), 1.0, 1e-15);
}

TEST(MeshTopology, RejectsOutOfRangeIndices)
{
  Triangles t(1, 3);
  t << 0, 1, 3;
  EXPECT_THROW(buildMeshTopology(3, t), std::invalid_argument);
  t << 0, -1, 2;
  EXPECT_THROW(buildMeshTopology(3, t), std::invalid_argument);
}

} // namespace
} // namespace lps
