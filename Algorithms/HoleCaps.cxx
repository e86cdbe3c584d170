#include "HoleCaps.h"

#include "BucketSort.h"
#include "MeshTopology.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lps
{

namespace
{
struct HalfEdge
{
  std::int32_t from, to;
};

/// The half-edges of the edges used by exactly one triangle, in the triangles' orientation, ordered by their lower
/// corner (a counting sort by it, then each vertex's few edges: linear in the triangles).
std::vector<HalfEdge> rimHalfEdges(std::size_t vertices, const Triangles& triangles)
{
  struct Keyed
  {
    std::int32_t low, high, from, to;
  };
  const auto forEachSide = [&](const auto& visit) {
    for (Eigen::Index t = 0; t < triangles.rows(); ++t)
    {
      for (int c = 0; c < 3; ++c)
      {
        const std::int32_t a = triangles(t, c), b = triangles(t, (c + 1) % 3);
        if (a != b)
        {
          visit(Keyed{ std::min(a, b), std::max(a, b), a, b });
        }
      }
    }
  };
  const LargeVector<Keyed> edges = bucketSorted<Keyed>(
    vertices, forEachSide, [](const Keyed& e) { return e.low; },
    [](const Keyed& x, const Keyed& y) { return x.high < y.high; });
  std::vector<HalfEdge> rims;
  for (std::size_t i = 0; i < edges.size();)
  {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].low == edges[i].low && edges[j].high == edges[i].high)
    {
      ++j;
    }
    if (j == i + 1)
    {
      rims.push_back({ edges[i].from, edges[i].to });
    }
    i = j;
  }
  return rims;
}
} // namespace

HoleCaps findHoleCaps(const Points& positions, const Triangles& triangles, double maxPerimeter)
{
  if (!(maxPerimeter >= 0.0) || !std::isfinite(maxPerimeter))
  {
    throw std::invalid_argument(
      "the largest hole capped must be a finite number >= 0 (0: none), got " + std::to_string(maxPerimeter));
  }
  const std::int64_t n = positions.rows();
  if (triangles.size() > 0 && (triangles.minCoeff() < 0 || triangles.maxCoeff() >= n))
  {
    throw std::invalid_argument("a triangle's corner is not one of the " + std::to_string(n) + " vertices");
  }
  HoleCaps caps;
  const std::vector<HalfEdge> rims =
    maxPerimeter > 0.0 ? rimHalfEdges(static_cast<std::size_t>(n), triangles) : std::vector<HalfEdge>();
  if (rims.empty())
  {
    return caps; // a closed mesh: nothing to cap
  }
  // The rim half-edges leaving each vertex, as compressed rows (rims are sorted by their low corner, not by from).
  std::vector<std::int64_t> start(static_cast<std::size_t>(n) + 1, 0);
  for (const HalfEdge& e : rims)
  {
    ++start[static_cast<std::size_t>(e.from) + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::int32_t> leaving(rims.size());
  {
    std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
    for (std::size_t e = 0; e < rims.size(); ++e)
    {
      leaving[static_cast<std::size_t>(fill[static_cast<std::size_t>(rims[e].from)]++)] = static_cast<std::int32_t>(e);
    }
  }
  std::vector<char> used(rims.size(), 0);
  // Each vertex's row position from which its unused rim edges are searched (the ones before it are used).
  std::vector<std::int64_t> cursor(start.begin(), start.end() - 1);
  const double limit = maxPerimeter * std::sqrt(surfaceArea(positions, triangles));
  std::vector<std::int32_t> loop;
  std::vector<Eigen::RowVector3d> centres;
  caps.rimStart.push_back(0);
  for (std::size_t first = 0; first < rims.size(); ++first)
  {
    if (used[first])
    {
      continue;
    }
    loop.clear();
    used[first] = 1;
    loop.push_back(rims[first].from);
    std::int32_t at = rims[first].to;
    bool closed = true;
    while (at != rims[first].from)
    {
      std::int64_t& slot = cursor[static_cast<std::size_t>(at)];
      const std::int64_t end = start[static_cast<std::size_t>(at) + 1];
      while (slot < end && used[static_cast<std::size_t>(leaving[static_cast<std::size_t>(slot)])])
      {
        ++slot;
      }
      if (slot == end)
      {
        closed = false; // a chain that does not come back: orientation is inconsistent here
        break;
      }
      const std::size_t e = static_cast<std::size_t>(leaving[static_cast<std::size_t>(slot)]);
      used[e] = 1;
      loop.push_back(at);
      at = rims[e].to;
    }
    if (!closed || loop.size() < 3)
    {
      continue;
    }
    double length = 0.0;
    Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const Eigen::RowVector3d a = positions.row(loop[i]), b = positions.row(loop[(i + 1) % loop.size()]);
      const double edge = (b - a).norm();
      length += edge;
      centre += 0.5 * edge * (a + b);
    }
    if (!(length > 0.0) || length > limit)
    {
      continue;
    }
    centres.push_back(centre / length);
    caps.rim.insert(caps.rim.end(), loop.begin(), loop.end());
    caps.rimStart.push_back(static_cast<std::int64_t>(caps.rim.size()));
  }
  caps.centres.resize(static_cast<Eigen::Index>(centres.size()), 3);
  for (std::size_t c = 0; c < centres.size(); ++c)
  {
    caps.centres.row(static_cast<Eigen::Index>(c)) = centres[c];
  }
  if (centres.empty())
  {
    caps.rimStart.clear();
  }
  return caps;
}

void capMesh(const Points& positions, const Triangles& triangles, const HoleCaps& caps, Points& cappedPositions,
  Triangles& cappedTriangles)
{
  const Eigen::Index n = positions.rows(), count = caps.centres.rows();
  cappedPositions.resize(n + count, 3);
  cappedPositions.topRows(n) = positions;
  cappedPositions.bottomRows(count) = caps.centres;
  cappedTriangles.resize(triangles.rows() + static_cast<Eigen::Index>(caps.rim.size()), 3);
  cappedTriangles.topRows(triangles.rows()) = triangles;
  Eigen::Index row = triangles.rows();
  for (Eigen::Index c = 0; c < count; ++c)
  {
    const std::int32_t centre = static_cast<std::int32_t>(n + c);
    const std::int64_t begin = caps.rimStart[static_cast<std::size_t>(c)];
    const std::int64_t end = caps.rimStart[static_cast<std::size_t>(c) + 1];
    for (std::int64_t i = begin; i < end; ++i)
    {
      const std::int32_t a = caps.rim[static_cast<std::size_t>(i)];
      const std::int32_t b = caps.rim[static_cast<std::size_t>(i + 1 < end ? i + 1 : begin)];
      // The rim runs a → b in the triangle beside it; across the edge, a neighbour runs b → a.
      cappedTriangles.row(row++) << b, a, centre;
    }
  }
}

} // namespace lps
