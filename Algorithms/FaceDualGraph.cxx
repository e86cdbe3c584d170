#include "FaceDualGraph.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace lps
{
FaceGeometry faceGeometry(IdSpan offsets, IdSpan connectivity, const Points& positions, const ParallelFor& parallelFor)
{
  const std::size_t faces = offsets.size() - 1;
  FaceGeometry g;
  g.area.resize(faces);
  g.centroid.resize(faces);
  g.normal.resize(faces);
  parallelFor(faces, [&](std::size_t first, std::size_t last) {
    for (std::size_t f = first; f < last; ++f)
    {
      const std::int64_t begin = offsets[f], end = offsets[f + 1];
      Eigen::Vector3d c = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
      for (std::int64_t k = begin; k < end; ++k)
      {
        const Eigen::Vector3d p = positions.row(connectivity[k]).transpose();
        const Eigen::Vector3d q = positions.row(connectivity[k + 1 < end ? k + 1 : begin]).transpose();
        c += p;
        n += p.cross(q); // Newell's normal: twice the vector area
      }
      const double length = n.norm();
      g.area[f] = 0.5 * length;
      g.centroid[f] = end > begin ? Eigen::Vector3d(c / double(end - begin)) : c;
      g.normal[f] = length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
    }
  });
  return g;
}

double concaveAngle(const FaceGeometry& g, std::size_t f, std::size_t h)
{
  const Eigen::Vector3d& nf = g.normal[f];
  const Eigen::Vector3d& nh = g.normal[h];
  if (nf.isZero() || nh.isZero() || nf.dot(g.centroid[h] - g.centroid[f]) <= 0.0)
  {
    return 0.0;
  }
  return std::atan2(nf.cross(nh).norm(), nf.dot(nh));
}

DualGraph dualGraph(IdSpan offsets, IdSpan connectivity, const Points& positions, const FaceGeometry& geometry,
  double creaseAngle, const ParallelFor& parallelFor)
{
  // The sides in one row per lower vertex (a counting sort), each row ordered by (higher vertex, face): an edge is a
  // run of one higher vertex in a row. 8 bytes a side (the row gives the lower vertex) and one cut per edge (a
  // non-manifold edge's pairs all cost its length): on large meshes this step's cost is mostly its fresh memory
  // (Documentation/speed.md).
  struct Side
  {
    std::int32_t hi;
    std::uint32_t faceAndForward; // face << 1 | (lo → hi in the face's corner order); faces < 2^31
    std::int32_t face() const { return static_cast<std::int32_t>(this->faceAndForward >> 1); }
    bool forward() const { return (this->faceAndForward & 1u) != 0; }
  };
  const std::size_t faces = offsets.size() - 1;
  const auto vertices = static_cast<std::size_t>(positions.rows());
  const auto forEachSide = [&](const auto& visit) {
    for (std::size_t f = 0; f < faces; ++f)
    {
      const std::int64_t begin = offsets[f], end = offsets[f + 1];
      for (std::int64_t k = begin; k < end; ++k)
      {
        const auto a = static_cast<std::int32_t>(connectivity[k]),
                   b = static_cast<std::int32_t>(connectivity[k + 1 < end ? k + 1 : begin]);
        if (a != b)
        {
          visit(static_cast<std::size_t>(std::min(a, b)),
            Side{ std::max(a, b), static_cast<std::uint32_t>(f) << 1 | static_cast<std::uint32_t>(a < b) });
        }
      }
    }
  };
  LargeVector<std::int64_t> row(vertices + 1, 0);
  forEachSide([&](std::size_t lo, const Side&) { ++row[lo + 1]; });
  std::partial_sum(row.begin(), row.end(), row.begin());
  LargeVector<Side> sides(static_cast<std::size_t>(row.back()));
  {
    LargeVector<std::int64_t> at(row.begin(), row.end() - 1);
    forEachSide([&](std::size_t lo, const Side& side) { sides[static_cast<std::size_t>(at[lo]++)] = side; });
  }
  // Each row sorted, and its edges counted: edgeBefore[v] = the edges of the rows before v's.
  LargeVector<std::int64_t> edgeBefore(vertices + 1, 0);
  parallelFor(vertices, [&](std::size_t first, std::size_t last) {
    for (std::size_t v = first; v < last; ++v)
    {
      const auto begin = sides.begin() + row[v], end = sides.begin() + row[v + 1];
      std::sort(
        begin, end, [](const Side& x, const Side& y) { return x.hi != y.hi ? x.hi < y.hi : x.face() < y.face(); });
      std::int64_t runs = 0;
      for (auto s = begin; s != end; ++s)
      {
        runs += s == begin || s->hi != (s - 1)->hi;
      }
      edgeBefore[v + 1] = runs;
    }
  });
  std::partial_sum(edgeBefore.begin(), edgeBefore.end(), edgeBefore.begin());
  const auto edges = static_cast<std::size_t>(edgeBefore.back());
  // Visits the edges of row v in order: visit(edge index, first side, one past its last side).
  const auto forEachEdgeOf = [&](std::size_t v, const auto& visit) {
    auto edge = static_cast<std::size_t>(edgeBefore[v]);
    for (auto i = static_cast<std::size_t>(row[v]); i < static_cast<std::size_t>(row[v + 1]);)
    {
      std::size_t j = i + 1;
      while (j < static_cast<std::size_t>(row[v + 1]) && sides[j].hi == sides[i].hi)
      {
        ++j;
      }
      visit(edge++, i, j);
      i = j;
    }
  };
  LargeVector<double> edgeCut(edges);
  parallelFor(vertices, [&](std::size_t first, std::size_t last) {
    for (std::size_t v = first; v < last; ++v)
    {
      forEachEdgeOf(v, [&](std::size_t edge, std::size_t i, std::size_t) {
        edgeCut[edge] = (positions.row(static_cast<Eigen::Index>(v)) - positions.row(sides[i].hi)).norm();
      });
    }
  });
  double edgeLengthSum = 0.0; // in edge order: the serial sum
  for (const double length : edgeCut)
  {
    edgeLengthSum += length;
  }
  // A crease makes the cut cheaper only where the edge has exactly two sides, of two faces, in opposite directions.
  parallelFor(vertices, [&](std::size_t first, std::size_t last) {
    for (std::size_t v = first; v < last; ++v)
    {
      forEachEdgeOf(v, [&](std::size_t edge, std::size_t i, std::size_t j) {
        if (j - i == 2 && sides[i].forward() != sides[i + 1].forward() && sides[i].face() != sides[i + 1].face())
        {
          const double angle = concaveAngle(
            geometry, static_cast<std::size_t>(sides[i].face()), static_cast<std::size_t>(sides[i + 1].face()));
          edgeCut[edge] *= std::exp(-angle / creaseAngle);
        }
      });
    }
  });
  // The links: every pair of an edge's sides from two faces, in (edge, pair) order.
  const auto forEachLink = [&](const auto& visit) {
    for (std::size_t v = 0; v < vertices; ++v)
    {
      forEachEdgeOf(v, [&](std::size_t edge, std::size_t i, std::size_t j) {
        for (std::size_t p = i; p < j; ++p)
        {
          for (std::size_t q = p + 1; q < j; ++q)
          {
            if (sides[p].face() != sides[q].face())
            {
              visit(sides[p].face(), sides[q].face(), edgeCut[edge]);
            }
          }
        }
      });
    }
  };
  DualGraph graph;
  graph.meanEdgeLength = edges > 0 ? edgeLengthSum / static_cast<double>(edges) : 0.0;
  graph.start.assign(faces + 1, 0);
  forEachLink([&](std::int32_t f, std::int32_t g, double) {
    ++graph.start[static_cast<std::size_t>(f) + 1];
    ++graph.start[static_cast<std::size_t>(g) + 1];
  });
  std::partial_sum(graph.start.begin(), graph.start.end(), graph.start.begin());
  const auto entries = static_cast<std::size_t>(graph.start.back());
  graph.neighbour.resize(entries);
  graph.distance.resize(entries);
  graph.cut.resize(entries);
  LargeVector<std::int64_t> at(graph.start.begin(), graph.start.end() - 1);
  forEachLink([&](std::int32_t f, std::int32_t g, double cut) {
    const double d =
      (geometry.centroid[static_cast<std::size_t>(f)] - geometry.centroid[static_cast<std::size_t>(g)]).norm();
    for (const auto& [from, to] : { std::pair{ f, g }, std::pair{ g, f } })
    {
      const auto k = static_cast<std::size_t>(at[static_cast<std::size_t>(from)]++);
      graph.neighbour[k] = to;
      graph.distance[k] = d;
      graph.cut[k] = cut;
    }
  });
  return graph;
}

} // namespace lps
