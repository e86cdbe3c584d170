#include "FaceDualGraph.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace lps
{
namespace
{

/// Every corner of every polygon, listed at its vertex in compressed rows: (polygon, corner index in the
/// polygon), in polygon and then corner order.
struct VertexCorners
{
  LargeVector<std::int64_t> start; // vertices + 1
  LargeVector<std::int32_t> polygon, corner;
};

VertexCorners vertexCorners(IdSpan offsets, IdSpan connectivity, std::size_t vertices)
{
  const std::size_t faces = offsets.size() - 1;
  VertexCorners around;
  around.start.assign(vertices + 1, 0);
  for (const std::int64_t v : connectivity)
  {
    ++around.start[static_cast<std::size_t>(v) + 1];
  }
  std::partial_sum(around.start.begin(), around.start.end(), around.start.begin());
  around.polygon.resize(connectivity.size());
  around.corner.resize(connectivity.size());
  LargeVector<std::int64_t> at(around.start.begin(), around.start.end() - 1);
  for (std::size_t f = 0; f < faces; ++f)
  {
    for (std::int64_t k = offsets[f]; k < offsets[f + 1]; ++k)
    {
      const auto i = static_cast<std::size_t>(at[static_cast<std::size_t>(connectivity[k])]++);
      around.polygon[i] = static_cast<std::int32_t>(f);
      around.corner[i] = static_cast<std::int32_t>(k - offsets[f]);
    }
  }
  return around;
}

} // namespace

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

/// Each polygon side finds the other sides of its edge through the corners at its ends: this replaces a sort of all
/// sides by edge (at 2M faces that sort and its edge and link tables were some 300 MB of fresh memory a run; the
/// corner rows are 56 MB). O(corners) for sane meshes, a polygon of k corners included.
DualGraph dualGraph(IdSpan offsets, IdSpan connectivity, const Points& positions, const FaceGeometry& geometry,
  double creaseAngle, const ParallelFor& parallelFor)
{
  const std::size_t faces = offsets.size() - 1;
  const auto vertices = static_cast<std::size_t>(positions.rows());
  const VertexCorners around = vertexCorners(offsets, connectivity, vertices);
  // The corner after / before corner c of polygon g.
  const auto next = [&](std::size_t g, std::int32_t c) {
    const std::int64_t k = offsets[g] + c + 1;
    return static_cast<std::int32_t>(connectivity[k < offsets[g + 1] ? k : offsets[g]]);
  };
  const auto previous = [&](std::size_t g, std::int32_t c) {
    const std::int64_t k = offsets[g] + c;
    return static_cast<std::int32_t>(connectivity[k > offsets[g] ? k - 1 : offsets[g + 1] - 1]);
  };
  struct Neighbour
  {
    std::int32_t lo, hi, face;
    double cut;
  };
  // Face f's neighbours in (lo, hi, face) order; with the cuts or only their count.
  const auto neighboursOf = [&](std::size_t f, std::vector<Neighbour>& out, bool withCuts) {
    out.clear();
    for (std::int64_t k = offsets[f]; k < offsets[f + 1]; ++k)
    {
      const auto a = static_cast<std::int32_t>(connectivity[k]);
      const std::int32_t b = next(f, static_cast<std::int32_t>(k - offsets[f]));
      if (a == b)
      {
        continue;
      }
      const std::int32_t lo = std::min(a, b), hi = std::max(a, b);
      const std::size_t first = out.size();
      int sides = 0;         // of this edge, in every polygon
      bool opposite = false; // the one other side runs against this one
      // The polygons with both ends: each polygon of the shorter row looked up in the longer one (a fan's apex may
      // have thousands). In each, the sides lo → hi (hi after a corner lo) and hi → lo (hi before it).
      const std::int32_t* const rows = around.polygon.data();
      const std::int32_t *loBegin = rows + around.start[static_cast<std::size_t>(lo)],
                         *loEnd = rows + around.start[static_cast<std::size_t>(lo) + 1];
      const std::int32_t *hiBegin = rows + around.start[static_cast<std::size_t>(hi)],
                         *hiEnd = rows + around.start[static_cast<std::size_t>(hi) + 1];
      const bool loShorter = loEnd - loBegin <= hiEnd - hiBegin;
      const std::int32_t *shortBegin = loShorter ? loBegin : hiBegin, *shortEnd = loShorter ? loEnd : hiEnd;
      const std::int32_t *longBegin = loShorter ? hiBegin : loBegin, *longEnd = loShorter ? hiEnd : loEnd;
      for (const std::int32_t* p = shortBegin; p < shortEnd;)
      {
        const std::int32_t g = *p;
        const std::int32_t* runEnd = p;
        while (runEnd < shortEnd && *runEnd == g)
        {
          ++runEnd;
        }
        if (std::binary_search(longBegin, longEnd, g))
        {
          const auto polygon = static_cast<std::size_t>(g);
          for (const std::int32_t* e = loShorter ? p : std::lower_bound(loBegin, loEnd, g); e < loEnd && *e == g; ++e)
          {
            const std::int32_t c = around.corner[static_cast<std::size_t>(e - rows)];
            for (const bool forward : { true, false })
            {
              if ((forward ? next(polygon, c) : previous(polygon, c)) != hi)
              {
                continue;
              }
              ++sides;
              if (polygon != f)
              {
                out.push_back({ lo, hi, g, 0.0 });
                opposite = forward != (a < b); // forward: this side runs lo → hi
              }
            }
          }
        }
        p = runEnd;
      }
      if (!withCuts)
      {
        continue;
      }
      const double length = (positions.row(lo) - positions.row(hi)).norm();
      const bool manifold = sides == 2 && out.size() == first + 1 && opposite;
      for (std::size_t i = first; i < out.size(); ++i)
      {
        const auto g = static_cast<std::size_t>(out[i].face);
        const double angle = manifold ? concaveAngle(geometry, std::min(f, g), std::max(f, g)) : 0.0;
        out[i].cut = angle > 0.0 ? length * std::exp(-angle / creaseAngle) : length; // exp(-0) is 1 exactly
      }
    }
    const auto before = [](const Neighbour& x, const Neighbour& y) {
      return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.face < y.face;
    };
    if (out.size() > 16) // a big polygon
    {
      std::stable_sort(out.begin(), out.end(), before);
      return;
    }
    for (std::size_t i = 1; i < out.size(); ++i) // insertion sort, stable, allocates nothing
    {
      const Neighbour n = out[i];
      std::size_t j = i;
      for (; j > 0 && before(n, out[j - 1]); --j)
      {
        out[j] = out[j - 1];
      }
      out[j] = n;
    }
  };
  DualGraph graph;
  graph.start.assign(faces + 1, 0);
  parallelFor(faces, [&](std::size_t firstFace, std::size_t lastFace) {
    std::vector<Neighbour> found;
    for (std::size_t f = firstFace; f < lastFace; ++f)
    {
      neighboursOf(f, found, false);
      graph.start[f + 1] = static_cast<std::int64_t>(found.size());
    }
  });
  std::partial_sum(graph.start.begin(), graph.start.end(), graph.start.begin());
  const auto entries = static_cast<std::size_t>(graph.start.back());
  graph.neighbour.resize(entries);
  graph.distance.resize(entries);
  graph.cut.resize(entries);
  parallelFor(faces, [&](std::size_t firstFace, std::size_t lastFace) {
    std::vector<Neighbour> found;
    for (std::size_t f = firstFace; f < lastFace; ++f)
    {
      neighboursOf(f, found, true);
      auto k = static_cast<std::size_t>(graph.start[f]);
      for (const Neighbour& n : found)
      {
        const auto g = static_cast<std::size_t>(n.face);
        graph.neighbour[k] = n.face;
        graph.distance[k] = (geometry.centroid[std::min(f, g)] - geometry.centroid[std::max(f, g)]).norm();
        graph.cut[k] = n.cut;
        ++k;
      }
    }
  });
  // The mean over distinct edges: each vertex sums its edges to higher vertices, in their order, and the vertices'
  // sums are added in vertex order (the same order on any number of threads).
  LargeVector<double> lengthAbove(vertices);
  LargeVector<std::int32_t> edgesAbove(vertices);
  parallelFor(vertices, [&](std::size_t firstVertex, std::size_t lastVertex) {
    std::vector<std::int32_t> higher;
    for (std::size_t lo = firstVertex; lo < lastVertex; ++lo)
    {
      higher.clear();
      for (std::int64_t r = around.start[lo]; r < around.start[lo + 1]; ++r)
      {
        const auto g = static_cast<std::size_t>(around.polygon[static_cast<std::size_t>(r)]);
        const std::int32_t c = around.corner[static_cast<std::size_t>(r)];
        for (const std::int32_t other : { next(g, c), previous(g, c) })
        {
          if (other > static_cast<std::int32_t>(lo))
          {
            higher.push_back(other);
          }
        }
      }
      std::sort(higher.begin(), higher.end());
      higher.erase(std::unique(higher.begin(), higher.end()), higher.end());
      double sum = 0.0;
      for (const std::int32_t hi : higher)
      {
        sum += (positions.row(static_cast<Eigen::Index>(lo)) - positions.row(hi)).norm();
      }
      lengthAbove[lo] = sum;
      edgesAbove[lo] = static_cast<std::int32_t>(higher.size());
    }
  });
  double edgeLengthSum = 0.0;
  std::size_t edges = 0;
  for (std::size_t lo = 0; lo < vertices; ++lo)
  {
    edgeLengthSum += lengthAbove[lo];
    edges += static_cast<std::size_t>(edgesAbove[lo]);
  }
  graph.meanEdgeLength = edges > 0 ? edgeLengthSum / static_cast<double>(edges) : 0.0;
  return graph;
}

} // namespace lps
