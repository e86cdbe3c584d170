#include "MeshTopology.h"

#include <algorithm>
#include <numeric>
#include <string>

namespace lps
{

void gatherOneRing(
  std::size_t v, const Triangles& triangles, const MeshTopology& topology, std::vector<std::int32_t>& ring)
{
  const SparseRows& vt = topology.vertexTriangles;
  ring.clear();
  for (std::int64_t k = vt.rowStart[v]; k < vt.rowStart[v + 1]; ++k)
  {
    const std::int32_t t = vt.column[k];
    for (int c = 0; c < 3; ++c)
    {
      const std::int32_t u = triangles(t, c);
      if (static_cast<std::size_t>(u) != v)
      {
        ring.push_back(u);
      }
    }
  }
  std::sort(ring.begin(), ring.end());
  ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
}

MeshTopology buildMeshTopology(std::size_t vertexCount, const Triangles& triangles, const ParallelFor&)
{
  const std::size_t f = static_cast<std::size_t>(triangles.rows());
  const std::int32_t* corner = triangles.data();
  for (std::size_t k = 0; k < 3 * f; ++k)
  {
    if (corner[k] < 0 || static_cast<std::size_t>(corner[k]) >= vertexCount)
    {
      throw std::invalid_argument("triangle " + std::to_string(k / 3) + " refers to vertex " +
        std::to_string(corner[k]) + ", outside [0, " + std::to_string(vertexCount) + ")");
    }
  }

  MeshTopology topology;
  SparseRows& vt = topology.vertexTriangles;
  vt.rowStart.assign(vertexCount + 1, 0);
  for (std::size_t k = 0; k < 3 * f; ++k)
  {
    ++vt.rowStart[corner[k] + 1];
  }
  std::partial_sum(vt.rowStart.begin(), vt.rowStart.end(), vt.rowStart.begin());
  vt.column.resize(3 * f);
  std::vector<std::int64_t> fill(vt.rowStart.begin(), vt.rowStart.end() - 1);
  for (std::size_t k = 0; k < 3 * f; ++k)
  {
    vt.column[fill[corner[k]]++] = static_cast<std::int32_t>(k / 3);
  }
  return topology;
}

SparseRows buildOneRings(const Triangles& triangles, const MeshTopology& topology, const ParallelFor& parallelFor)
{
  const std::size_t n = topology.vertexTriangles.rows();
  SparseRows ring;
  ring.rowStart.assign(n + 1, 0);
  // Two passes (sizes, then rows), so that no row is allocated on its own.
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    std::vector<std::int32_t> scratch;
    for (std::size_t v = begin; v < end; ++v)
    {
      gatherOneRing(v, triangles, topology, scratch);
      ring.rowStart[v + 1] = static_cast<std::int64_t>(scratch.size());
    }
  });
  std::partial_sum(ring.rowStart.begin(), ring.rowStart.end(), ring.rowStart.begin());
  ring.column.resize(static_cast<std::size_t>(ring.rowStart[n]));
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    std::vector<std::int32_t> scratch;
    for (std::size_t v = begin; v < end; ++v)
    {
      gatherOneRing(v, triangles, topology, scratch);
      std::copy(scratch.begin(), scratch.end(), ring.column.begin() + ring.rowStart[v]);
    }
  });
  return ring;
}

double meanEdgeLength(
  const Points& positions, const Triangles& triangles, const MeshTopology& topology, const ParallelFor& parallelFor)
{
  const std::size_t f = static_cast<std::size_t>(triangles.rows());
  const SparseRows& vt = topology.vertexTriangles;
  const auto hasCorner = [&](std::int32_t t, std::int32_t v) {
    return triangles(t, 0) == v || triangles(t, 1) == v || triangles(t, 2) == v;
  };
  // An edge is counted at its first occurrence, in (triangle, corner) order; per-triangle partial sums are added
  // in triangle order, so that the result does not depend on the thread count.
  std::vector<double> partial(f, 0.0);
  std::vector<std::uint8_t> counts(f, 0);
  parallelFor(f, [&](std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t)
    {
      for (int c = 0; c < 3; ++c)
      {
        const std::int32_t a = triangles(t, c), b = triangles(t, (c + 1) % 3);
        bool first = a != b;
        for (int e = 0; first && e < c; ++e) // the same edge earlier in this (degenerate) triangle
        {
          const std::int32_t x = triangles(t, e), y = triangles(t, (e + 1) % 3);
          first = !((x == a && y == b) || (x == b && y == a));
        }
        for (std::int64_t k = vt.rowStart[a]; first && k < vt.rowStart[a + 1]; ++k)
        {
          const std::int32_t other = vt.column[k];
          first = !(static_cast<std::size_t>(other) < t && hasCorner(other, b));
        }
        if (first)
        {
          partial[t] += (positions.row(a) - positions.row(b)).norm();
          ++counts[t];
        }
      }
    }
  });
  const double total = std::accumulate(partial.begin(), partial.end(), 0.0);
  std::size_t count = 0;
  for (const std::uint8_t c : counts)
  {
    count += c;
  }
  return count > 0 ? total / static_cast<double>(count) : 0.0;
}

double surfaceArea(const Points& positions, const Triangles& triangles)
{
  double area = 0.0;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    const Eigen::Vector3d a = positions.row(triangles(t, 0));
    const Eigen::Vector3d e1 = positions.row(triangles(t, 1)).transpose() - a;
    const Eigen::Vector3d e2 = positions.row(triangles(t, 2)).transpose() - a;
    area += 0.5 * e1.cross(e2).norm();
  }
  return area;
}

} // namespace lps
