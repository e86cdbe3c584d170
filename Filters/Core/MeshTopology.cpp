#include "MeshTopology.h"

#include <algorithm>
#include <string>

namespace lps
{

MeshTopology buildMeshTopology(std::size_t vertexCount, const Triangles& triangles)
{
  const std::size_t f = static_cast<std::size_t>(triangles.rows());
  for (std::size_t t = 0; t < f; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const std::int64_t v = triangles(t, c);
      if (v < 0 || static_cast<std::size_t>(v) >= vertexCount)
      {
        throw std::invalid_argument("triangle " + std::to_string(t) + " refers to vertex " + std::to_string(v) +
          ", outside [0, " + std::to_string(vertexCount) + ")");
      }
    }
  }

  MeshTopology topology;
  SparseRows& vt = topology.vertexTriangles;
  vt.rowStart.assign(vertexCount + 1, 0);
  for (std::size_t t = 0; t < f; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++vt.rowStart[triangles(t, c) + 1];
    }
  }
  for (std::size_t v = 0; v < vertexCount; ++v)
  {
    vt.rowStart[v + 1] += vt.rowStart[v];
  }
  vt.column.resize(3 * f);
  std::vector<std::int64_t> fill(vt.rowStart.begin(), vt.rowStart.end() - 1);
  for (std::size_t t = 0; t < f; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      vt.column[fill[triangles(t, c)]++] = static_cast<std::int32_t>(t);
    }
  }

  // 1-ring: the other corners of the incident triangles, deduplicated per vertex.
  SparseRows& ring = topology.oneRing;
  ring.rowStart.assign(vertexCount + 1, 0);
  ring.column.reserve(6 * vertexCount);
  std::vector<std::int32_t> scratch;
  for (std::size_t v = 0; v < vertexCount; ++v)
  {
    scratch.clear();
    for (std::int64_t k = vt.rowStart[v]; k < vt.rowStart[v + 1]; ++k)
    {
      const std::int32_t t = vt.column[k];
      for (int c = 0; c < 3; ++c)
      {
        const std::int32_t u = triangles(t, c);
        if (static_cast<std::size_t>(u) != v)
        {
          scratch.push_back(u);
        }
      }
    }
    std::sort(scratch.begin(), scratch.end());
    scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
    ring.column.insert(ring.column.end(), scratch.begin(), scratch.end());
    ring.rowStart[v + 1] = static_cast<std::int64_t>(ring.column.size());
  }
  return topology;
}

double meanEdgeLength(const Points& positions, const MeshTopology& topology)
{
  const SparseRows& ring = topology.oneRing;
  double total = 0.0;
  std::size_t count = 0;
  for (std::size_t v = 0; v < ring.rows(); ++v)
  {
    for (std::int64_t k = ring.rowStart[v]; k < ring.rowStart[v + 1]; ++k)
    {
      const std::size_t u = static_cast<std::size_t>(ring.column[k]);
      if (u > v) // each undirected edge once
      {
        total += (positions.row(u) - positions.row(v)).norm();
        ++count;
      }
    }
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
