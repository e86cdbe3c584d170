#include "FaceDualGraph.h"

#include "BucketSort.h"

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
  // 16 bytes a side (the vertex ids fit 32 bits: smoothSegmentBoundaries checks): the 2M-face benchmark sphere's 6M
  // sides take 96 MB instead of 144 MB, fresh memory on every run.
  struct Side
  {
    std::int32_t lo, hi;
    std::int32_t face;
    bool forward; // lo → hi in the face's corner order
  };
  // The sides ordered by (lo, hi, face), bucketed by lo: the same order as one global sort at a fraction of its
  // cost.
  const std::size_t faces = offsets.size() - 1;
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
          visit(Side{ std::min(a, b), std::max(a, b), static_cast<std::int32_t>(f), a < b });
        }
      }
    }
  };
  const LargeVector<Side> sides = bucketSorted<Side>(
    static_cast<std::size_t>(positions.rows()), forEachSide, [](const Side& side) { return side.lo; },
    [](const Side& x, const Side& y) { return x.hi != y.hi ? x.hi < y.hi : x.face < y.face; }, parallelFor);
  struct Link
  {
    std::int32_t f, g;
    double cut;
  };
  // The edges: runs of sides with one (lo, hi). Each edge's length and links computed over the runner, the links
  // then laid out in edge order and the lengths summed in it (the mean edge length is the serial sum).
  LargeVector<std::size_t> edgeStart;
  edgeStart.reserve(sides.size() / 2 + 2); // a closed manifold has half as many edges as sides
  for (std::size_t i = 0; i < sides.size(); ++i)
  {
    if (i == 0 || sides[i].lo != sides[i - 1].lo || sides[i].hi != sides[i - 1].hi)
    {
      edgeStart.push_back(i);
    }
  }
  const std::size_t edges = edgeStart.size();
  edgeStart.push_back(sides.size());
  LargeVector<double> edgeLength(edges);
  LargeVector<std::size_t> linkStart(edges + 1, 0);
  const auto edgeLinks = [&](std::size_t edge, Link* out) {
    const std::size_t i = edgeStart[edge], j = edgeStart[edge + 1];
    std::size_t count = 0;
    const bool manifold = j - i == 2 && sides[i].forward != sides[i + 1].forward && sides[i].face != sides[i + 1].face;
    for (std::size_t p = i; p < j; ++p)
    {
      for (std::size_t q = p + 1; q < j; ++q)
      {
        if (sides[p].face == sides[q].face)
        {
          continue;
        }
        if (out)
        {
          const double angle = manifold ? concaveAngle(geometry, sides[p].face, sides[q].face) : 0.0;
          out[count] = { sides[p].face, sides[q].face, edgeLength[edge] * std::exp(-angle / creaseAngle) };
        }
        ++count;
      }
    }
    return count;
  };
  parallelFor(edges, [&](std::size_t first, std::size_t last) {
    for (std::size_t edge = first; edge < last; ++edge)
    {
      const Side& side = sides[edgeStart[edge]];
      edgeLength[edge] = (positions.row(side.lo) - positions.row(side.hi)).norm();
      linkStart[edge + 1] = edgeLinks(edge, nullptr);
    }
  });
  double edgeLengthSum = 0.0;
  for (std::size_t edge = 0; edge < edges; ++edge)
  {
    edgeLengthSum += edgeLength[edge];
    linkStart[edge + 1] += linkStart[edge];
  }
  LargeVector<Link> links(linkStart.back());
  parallelFor(edges, [&](std::size_t first, std::size_t last) {
    for (std::size_t edge = first; edge < last; ++edge)
    {
      edgeLinks(edge, links.data() + linkStart[edge]);
    }
  });
  DualGraph graph;
  graph.meanEdgeLength = edges > 0 ? edgeLengthSum / static_cast<double>(edges) : 0.0;
  graph.start.assign(faces + 1, 0);
  for (const Link& link : links)
  {
    ++graph.start[link.f + 1];
    ++graph.start[link.g + 1];
  }
  for (std::size_t f = 0; f < faces; ++f)
  {
    graph.start[f + 1] += graph.start[f];
  }
  graph.neighbour.resize(2 * links.size());
  graph.distance.resize(2 * links.size());
  graph.cut.resize(2 * links.size());
  LargeVector<std::int64_t> at(graph.start.begin(), graph.start.end() - 1);
  for (const Link& link : links)
  {
    const double d = (geometry.centroid[link.f] - geometry.centroid[link.g]).norm();
    for (const auto& [from, to] : { std::pair{ link.f, link.g }, std::pair{ link.g, link.f } })
    {
      const std::int64_t k = at[from]++;
      graph.neighbour[k] = to;
      graph.distance[k] = d;
      graph.cut[k] = link.cut;
    }
  }
  return graph;
}

} // namespace lps
