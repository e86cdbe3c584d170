#include "LabelSwopSegmentation.h"

#include "DistributedSegmentation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <string>
#include <unordered_map>

namespace lps
{
namespace
{

/// The vertices within `rings` hops of v (v first), by breadth-first search with per-thread stamps.
void ball(const SparseRows& ring, std::size_t v, int rings, std::vector<std::uint32_t>& stamp, std::uint32_t token,
  std::vector<std::int32_t>& out)
{
  out.assign(1, static_cast<std::int32_t>(v));
  stamp[v] = token;
  std::size_t levelBegin = 0;
  for (int r = 0; r < rings; ++r)
  {
    const std::size_t levelEnd = out.size();
    for (std::size_t k = levelBegin; k < levelEnd; ++k)
    {
      const std::int32_t u = out[k];
      for (std::int64_t e = ring.rowStart[u]; e < ring.rowStart[u + 1]; ++e)
      {
        const std::int32_t w = ring.column[e];
        if (stamp[w] != token)
        {
          stamp[w] = token;
          out.push_back(w);
        }
      }
    }
    levelBegin = levelEnd;
  }
}

enum class BallPass
{
  Variation, ///< N(v) = max over the ball of |M(v) − M(u)|, values = M
  Density    ///< D(v) = Σ over the ball of N(u) exp(−|v − u|² / 2σ²), values = N
};

/// N or D of the vertices [0, rows) over their nr-balls; the ring table must hold those balls (a distributed
/// piece holds them with its halo, whose values the caller has filled).
void ballMeasures(const SparseRows& ring, const Points& positions, const std::vector<double>& values, std::size_t rows,
  const SegmentationOptions& options, BallPass pass, std::vector<double>& out, const ParallelFor& parallelFor)
{
  const std::size_t n = ring.rows();
  if (pass == BallPass::Variation)
  {
    // max over the ball of |M(v) − M(u)| = max(max M − M(v), M(v) − min M), and the ball's max and min are nr
    // 1-ring dilations: O(nr · edges) instead of a breadth-first ball per vertex. Rounding is monotone, so the
    // values are the ball loop's to the bit.
    std::vector<double> high(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(n)), low(high);
    std::vector<double> nextHigh(n), nextLow(n);
    for (int step = 0; step < options.numberOfRings; ++step)
    {
      parallelFor(n, [&](std::size_t begin, std::size_t end) {
        for (std::size_t v = begin; v < end; ++v)
        {
          double up = high[v], down = low[v];
          for (std::int64_t e = ring.rowStart[v]; e < ring.rowStart[v + 1]; ++e)
          {
            up = std::max(up, high[static_cast<std::size_t>(ring.column[e])]);
            down = std::min(down, low[static_cast<std::size_t>(ring.column[e])]);
          }
          nextHigh[v] = up;
          nextLow[v] = down;
        }
      });
      high.swap(nextHigh);
      low.swap(nextLow);
    }
    parallelFor(rows, [&](std::size_t begin, std::size_t end) {
      for (std::size_t v = begin; v < end; ++v)
      {
        out[v] = std::max(high[v] - values[v], values[v] - low[v]);
      }
    });
    return;
  }
  const double inverseTwoSigma2 = 1.0 / (2.0 * options.sigma * options.sigma);
  parallelFor(rows, [&](std::size_t begin, std::size_t end) {
    // Per-thread stamps, kept across ranges: a fresh token per ball, so nothing is cleared in between.
    thread_local std::vector<std::uint32_t> stamp;
    thread_local std::uint32_t token = 0;
    if (stamp.size() != n || token > 0xFFFFFFF0u - (end - begin))
    {
      stamp.assign(n, 0);
      token = 0;
    }
    std::vector<std::int32_t> members;
    for (std::size_t v = begin; v < end; ++v)
    {
      ball(ring, v, options.numberOfRings, stamp, ++token, members);
      double value = 0.0;
      for (const std::int32_t u : members)
      {
        if (pass == BallPass::Variation)
        {
          value = std::max(value, std::abs(values[v] - values[u]));
        }
        else
        {
          value += values[u] * std::exp(-(positions.row(v) - positions.row(u)).squaredNorm() * inverseTwoSigma2);
        }
      }
      out[v] = value;
    }
  });
}

/// A common boundary in the merge: the least height of its vertices, and the crossing edges' length and concavity.
struct Boundary
{
  double strength, length, concavity;
  void add(const Boundary& other)
  {
    this->strength = std::min(this->strength, other.strength);
    this->length += other.length;
    this->concavity += other.concavity;
  }
};

/// Each segment's basin (exemplar id) and region from its key (segmentKey), keys in segment order.
void setBasinsAndRegions(const std::vector<std::int64_t>& keys, SegmentGraph& graph)
{
  graph.basin.clear();
  graph.region.clear();
  for (const std::int64_t key : keys)
  {
    graph.basin.push_back(key / kRegionKeyStride);
    graph.region.push_back(static_cast<std::int32_t>(key % kRegionKeyStride) - 1);
  }
}

struct UnionFind
{
  std::vector<std::int32_t> parent;
  explicit UnionFind(std::size_t n)
    : parent(n)
  {
    std::iota(parent.begin(), parent.end(), 0);
  }
  std::int32_t find(std::int32_t x)
  {
    while (parent[x] != x)
    {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  }
};

} // namespace

double concaveDihedralAngle(
  const Points& positions, const Triangles& triangles, const MeshTopology& topology, std::int32_t v, std::int32_t w)
{
  // The two triangles at the edge: each with its far corner and whether it runs v → w.
  std::int32_t found[2] = { -1, -1 }, far[2] = { -1, -1 };
  bool forward[2] = { false, false };
  int count = 0;
  for (std::int64_t e = topology.vertexTriangles.rowStart[v]; e < topology.vertexTriangles.rowStart[v + 1]; ++e)
  {
    const std::int32_t t = topology.vertexTriangles.column[e];
    int at = -1;
    for (int k = 0; k < 3; ++k)
    {
      at = triangles(t, k) == v ? k : at;
    }
    const std::int32_t next = triangles(t, (at + 1) % 3), previous = triangles(t, (at + 2) % 3);
    if ((next != w && previous != w) || (count > 0 && found[0] == t))
    {
      continue;
    }
    if (count == 2)
    {
      return 0.0; // non-manifold
    }
    found[count] = t;
    forward[count] = next == w;
    far[count] = next == w ? previous : next;
    ++count;
  }
  if (count != 2)
  {
    return 0.0;
  }
  // Normals from an edge direction fixed by the coordinates, so that both ends (and any numbering) agree.
  std::int32_t from = v, to = w;
  const auto pv = positions.row(v), pw = positions.row(w);
  if (std::lexicographical_compare(pw.data(), pw.data() + 3, pv.data(), pv.data() + 3))
  {
    std::swap(from, to);
  }
  const Eigen::RowVector3d edge = positions.row(to) - positions.row(from);
  Eigen::RowVector3d normal[2];
  for (int k = 0; k < 2; ++k)
  {
    const bool runsFromTo = forward[k] == (from == v);
    normal[k] = (runsFromTo ? 1.0 : -1.0) * edge.cross(positions.row(far[k]) - positions.row(from));
    const double length = normal[k].norm();
    if (!(length > 0.0))
    {
      return 0.0;
    }
    normal[k] /= length;
  }
  // Concave (a valley) when each far corner lies on the outer side of the other triangle: (b − a)·(n1 − n2) > 0.
  const double side = (positions.row(far[1]) - positions.row(far[0])).dot(normal[0] - normal[1]);
  if (!(side > 0.0))
  {
    return 0.0;
  }
  return std::atan2(normal[0].cross(normal[1]).norm(), normal[0].dot(normal[1]));
}

std::vector<std::int32_t> mergeSegments(const SegmentGraph& graph, const SegmentationOptions& options, int& segments)
{
  // adjacency[a][b] holds the BoundaryDensity strength of their common boundary (the least height among the
  // vertices on its common edges), its crossing length and concavity; joining two segments takes, per neighbour,
  // the lesser strength and the sums.
  const std::size_t n = graph.members.size();
  std::vector<std::unordered_map<std::int32_t, Boundary>> adjacency(n);
  for (const SegmentEdge& edge : graph.edges)
  {
    for (const auto& [a, b] : { std::make_pair(edge.a, edge.b), std::make_pair(edge.b, edge.a) })
    {
      auto [it, inserted] = adjacency[a].emplace(b, Boundary{ edge.strength, edge.length, edge.concavity });
      if (!inserted)
      {
        it->second.add(Boundary{ edge.strength, edge.length, edge.concavity });
      }
    }
  }
  int count = static_cast<int>(n);
  std::vector<double> members(graph.members), levelSum(graph.levelSum); // per segment: vertex count and Σ M
  const bool ward = options.merge == MergeCriterion::SignatureWard;
  // The variance of the segments' means about the mesh's mean (vertex-weighted): the unit of (μ_a − μ_b)² when the
  // crease term is added, so that the crease weight means the same on every mesh.
  double meanVariance = 0.0;
  {
    const double total = std::accumulate(members.begin(), members.end(), 0.0);
    const double overall = std::accumulate(levelSum.begin(), levelSum.end(), 0.0) / std::max(total, 1.0);
    for (std::size_t a = 0; a < n; ++a)
    {
      const double deviation = levelSum[a] / members[a] - overall;
      meanVariance += members[a] * deviation * deviation;
    }
    meanVariance = meanVariance > 0.0 ? meanVariance / total : 1.0;
  }
  // θ̂, the graph's concave angle per unit length. A distributed graph lists the same crossing edges in another
  // order and must give the same merges, so each sum is exact in fixed point (terms scaled so that the total fits
  // 2^52, then rounded): the same for any order, and within ~1e-8 of the true mean.
  double meanConcavity = 0.0;
  if (ward && options.creaseFactor > 0.0 && !graph.edges.empty())
  {
    double largestConcavity = 0.0, longest = 0.0;
    for (const SegmentEdge& edge : graph.edges)
    {
      largestConcavity = std::max(largestConcavity, edge.concavity);
      longest = std::max(longest, edge.length);
    }
    const double terms = static_cast<double>(graph.edges.size());
    const double concavityScale = std::ldexp(1.0, 52) / (largestConcavity * terms);
    const double lengthScale = std::ldexp(1.0, 52) / (longest * terms);
    if (largestConcavity > 0.0 && longest > 0.0 && std::isfinite(largestConcavity) && std::isfinite(longest) &&
      std::isfinite(concavityScale) && std::isfinite(lengthScale)) // else (a mesh near 1e-290 in size) no factor
    {
      std::int64_t concavity = 0, length = 0;
      for (const SegmentEdge& edge : graph.edges)
      {
        concavity += std::llround(edge.concavity * concavityScale);
        length += std::llround(edge.length * lengthScale);
      }
      if (concavity > 0 && length > 0)
      {
        meanConcavity = (static_cast<double>(concavity) / concavityScale) / (static_cast<double>(length) / lengthScale);
      }
    }
  }
  // The queue is a max-heap on priority: the boundary strength, or minus the Ward cost.
  const auto priority = [&](std::int32_t a, std::int32_t b, const Boundary& boundary) {
    if (!ward)
    {
      return boundary.strength;
    }
    const double difference = levelSum[a] / members[a] - levelSum[b] / members[b];
    const double harmonic = members[a] * members[b] / (members[a] + members[b]);
    const double angle = boundary.length > 0.0 ? boundary.concavity / boundary.length : 0.0; // θ̄_ab
    double cost = harmonic * difference * difference;
    if (options.creaseWeight > 0.0)
    {
      cost = harmonic * (difference * difference / meanVariance + options.creaseWeight * angle);
    }
    if (meanConcavity > 0.0)
    {
      cost *= (1.0 + options.creaseFactor * angle / meanConcavity) / (1.0 + options.creaseFactor);
    }
    if (options.shortCutExponent > 0.0 && cost > 0.0)
    {
      // Any unit of length or count scales every ratio alike, so the merge order does not depend on it. A common
      // boundary of zero length (coincident vertices) is the narrowest neck: it merges last (an infinite cost,
      // ordered like the others by the ids); a zero cost (equal means) stays zero rather than 0 · ∞.
      const double length = std::max(boundary.length, std::numeric_limits<double>::min());
      cost *= std::pow(std::sqrt(std::min(members[a], members[b])) / length, options.shortCutExponent);
    }
    return -cost;
  };
  std::vector<std::int32_t> region(graph.region.size() == n ? graph.region : std::vector<std::int32_t>(n, -1));
  struct Entry
  {
    bool crossesRegions; // such merges come after all others
    double priority;
    std::int32_t a, b;
    std::uint32_t versionA, versionB;
    bool operator<(const Entry& other) const // ties: smaller ids first
    {
      if (this->crossesRegions != other.crossesRegions)
      {
        return this->crossesRegions;
      }
      if (this->priority != other.priority)
      {
        return this->priority < other.priority;
      }
      return std::make_pair(this->a, this->b) > std::make_pair(other.a, other.b);
    }
  };
  std::vector<std::uint32_t> version(n, 0);
  std::priority_queue<Entry> queue;
  UnionFind sets(n);
  // Joins a and b into the segment returned, of region joinedRegion.
  const auto join = [&](std::int32_t a, std::int32_t b, std::int32_t joinedRegion) {
    // Keep the segment with the larger neighbour table; fold the other into it.
    std::int32_t keep = a, gone = b;
    if (adjacency[keep].size() < adjacency[gone].size())
    {
      std::swap(keep, gone);
    }
    sets.parent[gone] = keep;
    members[keep] += members[gone];
    levelSum[keep] += levelSum[gone];
    region[keep] = joinedRegion;
    adjacency[keep].erase(gone);
    for (const auto& [k, boundary] : adjacency[gone])
    {
      if (k == keep)
      {
        continue;
      }
      auto [it, inserted] = adjacency[keep].emplace(k, boundary);
      if (!inserted)
      {
        it->second.add(boundary);
      }
      auto& back = adjacency[k];
      back.erase(gone);
      back[keep] = it->second;
    }
    adjacency[gone].clear();
    ++version[keep];
    ++version[gone];
    --count;
    return keep;
  };
  // A basin's parts below the share of it join its largest part (graph.basin orders the parts of one basin).
  if (graph.basin.size() == n)
  {
    std::vector<std::int32_t> byBasin(n);
    std::iota(byBasin.begin(), byBasin.end(), 0);
    std::stable_sort(
      byBasin.begin(), byBasin.end(), [&](std::int32_t x, std::int32_t y) { return graph.basin[x] < graph.basin[y]; });
    for (std::size_t begin = 0; begin < n;)
    {
      std::size_t end = begin + 1;
      while (end < n && graph.basin[byBasin[end]] == graph.basin[byBasin[begin]])
      {
        ++end;
      }
      if (end - begin > 1)
      {
        double total = 0.0;
        std::int32_t largest = byBasin[begin];
        for (std::size_t k = begin; k < end; ++k)
        {
          total += graph.members[byBasin[k]];
          if (graph.members[byBasin[k]] > graph.members[largest])
          {
            largest = byBasin[k];
          }
        }
        // Each small part joins the largest of the basin's kept parts (its largest, and those of at least the
        // share) that it touches, else the largest part; it takes that part's region.
        const auto small = [&](std::int32_t part) {
          return part != largest && graph.members[part] < options.regionShare * total;
        };
        for (std::size_t k = begin; k < end; ++k)
        {
          const std::int32_t part = byBasin[k];
          if (!small(part))
          {
            continue;
          }
          std::int32_t target = -1;
          for (std::size_t j = begin; j < end; ++j)
          {
            const std::int32_t kept = byBasin[j];
            if (!small(kept) && adjacency[part].count(sets.find(kept)) != 0 &&
              (target < 0 || graph.members[kept] > graph.members[target]))
            {
              target = kept;
            }
          }
          const std::int32_t into = sets.find(target >= 0 ? target : largest);
          join(into, part, region[into]);
        }
      }
      begin = end;
    }
  }
  const auto push = [&](std::int32_t a, std::int32_t b, const Boundary& boundary) {
    const std::int32_t lo = std::min(a, b), hi = std::max(a, b);
    queue.push({ region[lo] != region[hi], priority(lo, hi, boundary), lo, hi, version[lo], version[hi] });
  };
  for (std::size_t a = 0; a < n; ++a)
  {
    for (const auto& [b, boundary] : adjacency[a])
    {
      if (static_cast<std::int32_t>(a) < b)
      {
        push(static_cast<std::int32_t>(a), b, boundary);
      }
    }
  }
  while (count > options.numberOfSegments && !queue.empty())
  {
    const Entry top = queue.top();
    queue.pop();
    if (version[top.a] != top.versionA || version[top.b] != top.versionB)
    {
      continue; // stale: one side has merged since
    }
    const std::int32_t ra = region[top.a], rb = region[top.b];
    const std::int32_t keep = join(top.a, top.b, ra < 0 ? rb : rb < 0 ? ra : members[top.b] > members[top.a] ? rb : ra);
    for (const auto& [k, boundary] : adjacency[keep])
    {
      push(keep, k, boundary);
    }
  }

  // Labels 0..count−1 by decreasing size (ties: the segment whose first vertex comes first).
  std::vector<std::int32_t> root(n);
  std::unordered_map<std::int32_t, std::pair<double, std::int64_t>> sizeAndFirst;
  for (std::size_t a = 0; a < n; ++a)
  {
    root[a] = sets.find(static_cast<std::int32_t>(a));
    auto [it, inserted] = sizeAndFirst.emplace(root[a], std::make_pair(0.0, graph.first[a]));
    it->second.first += graph.members[a];
    it->second.second = std::min(it->second.second, graph.first[a]);
  }
  std::vector<std::pair<std::int32_t, std::pair<double, std::int64_t>>> order(sizeAndFirst.begin(), sizeAndFirst.end());
  std::sort(order.begin(), order.end(), [](const auto& x, const auto& y) {
    return x.second.first != y.second.first ? x.second.first > y.second.first : x.second.second < y.second.second;
  });
  std::unordered_map<std::int32_t, std::int32_t> rank;
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    rank[order[k].first] = static_cast<std::int32_t>(k);
  }
  std::vector<std::int32_t> labelOf(n);
  for (std::size_t a = 0; a < n; ++a)
  {
    labelOf[a] = rank[root[a]];
  }
  segments = static_cast<int>(order.size());
  return labelOf;
}

namespace
{
/// Where the signature gives fewer segments than asked (a flat or plateaued signature): the largest segment is cut
/// in two, again and again, at the farthest-point pair of its vertices by edge hops (each half grown from one of
/// them by breadth-first search within the segment), until there are `wanted`. Labels stay 0..k−1; returns how
/// many segments were added. A segment of one vertex is not cut.
int splitByGeometry(const SparseRows& ring, int wanted, std::vector<std::int32_t>& vertexLabel)
{
  const std::size_t n = vertexLabel.size();
  int segments = 0;
  for (const std::int32_t l : vertexLabel)
  {
    segments = std::max(segments, l + 1);
  }
  int added = 0;
  std::vector<std::int32_t> hops(n, -1);
  // Breadth-first from `from` within the segment `label`; returns the last vertex reached (a farthest one).
  const auto farthest = [&](std::int32_t from, std::int32_t label) {
    std::vector<std::int32_t> queue{ from };
    hops[from] = 0;
    std::int32_t last = from;
    for (std::size_t head = 0; head < queue.size(); ++head)
    {
      const std::int32_t v = queue[head];
      last = v;
      for (std::int64_t e = ring.rowStart[v]; e < ring.rowStart[v + 1]; ++e)
      {
        const std::int32_t w = ring.column[e];
        if (vertexLabel[w] == label && hops[w] < 0)
        {
          hops[w] = hops[v] + 1;
          queue.push_back(w);
        }
      }
    }
    for (const std::int32_t v : queue)
    {
      hops[v] = -1;
    }
    return last;
  };
  while (segments < wanted)
  {
    std::vector<std::int64_t> size(static_cast<std::size_t>(segments), 0);
    std::vector<std::int32_t> any(static_cast<std::size_t>(segments), -1);
    for (std::size_t v = 0; v < n; ++v)
    {
      ++size[vertexLabel[v]];
      if (any[vertexLabel[v]] < 0)
      {
        any[vertexLabel[v]] = static_cast<std::int32_t>(v);
      }
    }
    const auto largest = static_cast<std::int32_t>(std::max_element(size.begin(), size.end()) - size.begin());
    if (size[largest] < 2)
    {
      break;
    }
    const std::int32_t a = farthest(any[largest], largest);
    const std::int32_t b = farthest(a, largest);
    // Two fronts grown together, one hop at a time: each vertex goes to the nearer seed (ties: a's).
    const std::int32_t newLabel = segments;
    std::vector<std::int32_t> front{ a, b };
    std::vector<std::int32_t> owner(n, -1);
    owner[a] = largest;
    owner[b] = newLabel;
    for (std::size_t head = 0; head < front.size(); ++head)
    {
      const std::int32_t v = front[head];
      for (std::int64_t e = ring.rowStart[v]; e < ring.rowStart[v + 1]; ++e)
      {
        const std::int32_t w = ring.column[e];
        if (vertexLabel[w] == largest && owner[w] < 0)
        {
          owner[w] = owner[v];
          front.push_back(w);
        }
      }
    }
    for (const std::int32_t v : front)
    {
      vertexLabel[v] = owner[v];
    }
    ++segments;
    ++added;
  }
  return added;
}
} // namespace

SegmentationOperators buildSegmentationOperators(
  std::size_t vertexCount, const Triangles& triangles, const ParallelFor& parallelFor)
{
  SegmentationOperators operators;
  operators.topology = buildMeshTopology(vertexCount, triangles, parallelFor);
  operators.oneRings = buildOneRings(triangles, operators.topology, parallelFor);
  return operators;
}

SegmentationResult labelSwopSegmentation(const Points& positions, const Triangles& triangles,
  const std::vector<double>& level, const SegmentationOptions& options, const ParallelFor& parallelFor)
{
  return labelSwopSegmentation(positions, triangles, level, options,
    buildSegmentationOperators(static_cast<std::size_t>(positions.rows()), triangles, parallelFor), parallelFor);
}

SegmentationResult labelSwopSegmentation(const Points& positions, const Triangles& triangles,
  const std::vector<double>& level, const SegmentationOptions& options, const SegmentationOperators& operators,
  const ParallelFor& parallelFor, const std::vector<std::int32_t>& vertexRegion)
{
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  if (!vertexRegion.empty() &&
    (vertexRegion.size() != n || std::any_of(vertexRegion.begin(), vertexRegion.end(), [](std::int32_t r) {
      return r < -1 || r >= kMaximumRegions;
    })))
  {
    throw std::invalid_argument(
      "the vertex regions need one value in [-1, " + std::to_string(kMaximumRegions) + ") per vertex");
  }
  if (!(options.regionShare > 0.0 && options.regionShare <= 1.0))
  {
    throw std::invalid_argument("the region share must be in (0, 1]");
  }
  if (level.size() != n)
  {
    throw std::invalid_argument(
      "the signature level has " + std::to_string(level.size()) + " values for " + std::to_string(n) + " vertices");
  }
  if (options.numberOfSegments < 1 || options.numberOfRings < 0)
  {
    throw std::invalid_argument("the segmentation needs n ≥ 1 segments and nr ≥ 0 rings");
  }
  if (!(options.sigma > 0.0) || !std::isfinite(options.sigma))
  {
    throw std::invalid_argument("the density σ must be a finite number > 0");
  }
  if (!(options.creaseWeight >= 0.0) || !std::isfinite(options.creaseWeight))
  {
    throw std::invalid_argument("the crease weight must be a finite number ≥ 0");
  }
  if (!(options.creaseFactor >= 0.0) || !std::isfinite(options.creaseFactor))
  {
    throw std::invalid_argument("the crease factor must be a finite number ≥ 0");
  }
  if (!(options.shortCutExponent >= 0.0) || !std::isfinite(options.shortCutExponent))
  {
    throw std::invalid_argument("the short-cut exponent must be a finite number ≥ 0");
  }
  if (operators.oneRings.rows() != n)
  {
    throw std::invalid_argument("the segmentation's operators were built for another mesh");
  }
  const MeshTopology& topology = operators.topology;
  const SparseRows& ring = operators.oneRings;

  // Steps 1 and 2: local variation N and density D over each vertex's nr-ball.
  SegmentationResult result;
  result.variation.assign(n, 0.0);
  result.density.assign(n, 0.0);
  ballMeasures(ring, positions, level, n, options, BallPass::Variation, result.variation, parallelFor);
  ballMeasures(ring, positions, result.variation, n, options, BallPass::Density, result.density, parallelFor);
  // Minima mode is the same algorithm on −D.
  std::vector<double> height(result.density);
  if (options.mode == ExemplarMode::Minima)
  {
    for (double& h : height)
    {
      h = -h;
    }
  }

  // Step 3: climb to the local maximum of the height. A plateau (neighbours of exactly equal height) climbs as one:
  // its vertices share a label, and it goes up to the highest vertex next to it (ties: the smaller id), so a flat
  // signature costs one exemplar per flat region, not one per vertex (which made a constant signature on 100k
  // vertices take 42 s and 2.8 GB in the merge). Without ties this is the per-vertex climb of the paper.
  std::vector<std::int32_t> plateau(n);
  std::iota(plateau.begin(), plateau.end(), 0);
  const auto find = [&plateau](std::int32_t v) {
    while (plateau[v] != v)
    {
      plateau[v] = plateau[plateau[v]];
      v = plateau[v];
    }
    return v;
  };
  for (std::size_t v = 0; v < n; ++v)
  {
    for (std::int64_t e = ring.rowStart[v]; e < ring.rowStart[v + 1]; ++e)
    {
      const std::int32_t w = ring.column[e];
      if (height[w] == height[v])
      {
        const std::int32_t a = find(static_cast<std::int32_t>(v)), b = find(w);
        if (a != b)
        {
          plateau[std::max(a, b)] = std::min(a, b); // the root is the plateau's smallest id
        }
      }
    }
  }
  // The plateau's way up: its highest outside neighbour, ties to the smaller id; itself when none is higher.
  std::vector<std::int32_t> up(n);
  std::iota(up.begin(), up.end(), 0);
  for (std::size_t v = 0; v < n; ++v)
  {
    const std::int32_t r = find(static_cast<std::int32_t>(v));
    for (std::int64_t e = ring.rowStart[v]; e < ring.rowStart[v + 1]; ++e)
    {
      const std::int32_t w = ring.column[e];
      if (height[w] > height[v] &&
        (up[r] == r || height[w] > height[up[r]] || (height[w] == height[up[r]] && w < up[r])))
      {
        up[r] = w;
      }
    }
  }
  std::vector<std::int32_t> label(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    std::int32_t top = find(static_cast<std::int32_t>(v));
    while (up[top] != top)
    {
      top = find(up[top]);
    }
    label[v] = top;
    // Path compression over the plateaus: later climbs through them stop at once.
    for (std::int32_t x = find(static_cast<std::int32_t>(v)); x != top;)
    {
      const std::int32_t next = find(up[x]);
      up[x] = top;
      x = next;
    }
  }

  // Step 4 on the segment graph: segments numbered in the order of their exemplars' ids; with regions, in the order
  // of their keys (exemplar, then region), as a distributed run numbers them.
  SegmentGraph graph;
  std::vector<std::int32_t> segmentOf(n, -1);
  int exemplars = 0;
  for (std::size_t v = 0; v < n; ++v)
  {
    if (label[v] == static_cast<std::int32_t>(v))
    {
      segmentOf[v] = exemplars++;
    }
  }
  const bool regions = std::any_of(vertexRegion.begin(), vertexRegion.end(), [](std::int32_t r) { return r >= 0; });
  std::vector<std::int32_t> nodeOf(n);
  if (regions)
  {
    std::vector<std::int64_t> key(n);
    for (std::size_t v = 0; v < n; ++v)
    {
      key[v] = segmentKey(label[v], vertexRegion[v]);
    }
    std::vector<std::int64_t> keys(key);
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    for (std::size_t v = 0; v < n; ++v)
    {
      nodeOf[v] = static_cast<std::int32_t>(std::lower_bound(keys.begin(), keys.end(), key[v]) - keys.begin());
    }
    setBasinsAndRegions(keys, graph);
  }
  else
  {
    for (std::size_t v = 0; v < n; ++v)
    {
      nodeOf[v] = segmentOf[label[v]];
    }
  }
  const std::size_t nodes = regions ? graph.basin.size() : static_cast<std::size_t>(exemplars);
  graph.members.assign(nodes, 0.0);
  graph.levelSum.assign(nodes, 0.0);
  graph.first.assign(nodes, std::numeric_limits<std::int64_t>::max());
  for (std::size_t v = 0; v < n; ++v)
  {
    const std::int32_t a = nodeOf[v];
    graph.members[a] += 1.0;
    graph.levelSum[a] += level[v];
    graph.first[a] = std::min<std::int64_t>(graph.first[a], static_cast<std::int64_t>(v));
    for (std::int64_t e = ring.rowStart[v]; e < ring.rowStart[v + 1]; ++e)
    {
      const std::int32_t w = ring.column[e];
      const std::int32_t b = nodeOf[w];
      // Each crossing edge from both ends, as a distributed run sees it (an edge between pieces from each owner).
      if (a != b)
      {
        const double length = (positions.row(v) - positions.row(w)).norm();
        const double concavity = options.creaseWeight > 0.0 || options.creaseFactor > 0.0
          ? length * concaveDihedralAngle(positions, triangles, topology, static_cast<std::int32_t>(v), w)
          : 0.0;
        graph.edges.push_back({ std::min(a, b), std::max(a, b), std::min(height[v], height[w]), length, concavity });
      }
    }
  }
  result.exemplars = exemplars;
  const std::vector<std::int32_t> final = mergeSegments(graph, options, result.segments);
  result.vertexLabel.resize(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    result.vertexLabel[v] = final[nodeOf[v]];
  }
  if (result.segments < options.numberOfSegments)
  {
    result.geometricSegments = splitByGeometry(ring, options.numberOfSegments, result.vertexLabel);
    result.segments += result.geometricSegments;
  }
  return result;
}

std::vector<std::int32_t> majorityFaceLabels(
  IdSpan offsets, IdSpan connectivity, const std::vector<std::int32_t>& vertexLabel)
{
  const std::size_t faces = offsets.empty() ? 0 : offsets.size() - 1;
  std::vector<std::int32_t> labels(faces);
  std::map<std::int32_t, int> votes;
  for (std::size_t f = 0; f < faces; ++f)
  {
    votes.clear();
    for (std::int64_t k = offsets[f]; k < offsets[f + 1]; ++k)
    {
      ++votes[vertexLabel[static_cast<std::size_t>(connectivity[k])]];
    }
    std::int32_t best = -1;
    int bestVotes = 0;
    for (const auto& [label, n] : votes) // ascending labels: a tie keeps the smaller
    {
      if (n > bestVotes)
      {
        best = label;
        bestVotes = n;
      }
    }
    labels[f] = best;
  }
  return labels;
}

PieceSegmentation segmentPiece(const Points& positions, const Triangles& triangles, const std::vector<double>& level,
  const std::vector<std::int64_t>& globalIds, std::size_t owned, const SegmentationOptions& options,
  const HaloExchange& exchange, const AllProcesses& all, const ParallelFor& parallelFor,
  const std::vector<std::int32_t>& vertexRegion)
{
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  if (level.size() != n || globalIds.size() != n || owned > n || (!vertexRegion.empty() && vertexRegion.size() != n))
  {
    throw std::invalid_argument("the piece's signature level, ids, regions and owned count do not match its vertices");
  }
  // The regions differ between processes: every process learns whether any has one out of range (collective).
  const bool regionsInRange = std::none_of(
    vertexRegion.begin(), vertexRegion.end(), [](std::int32_t r) { return r < -1 || r >= kMaximumRegions; });
  if (!all(regionsInRange) || !(options.regionShare > 0.0 && options.regionShare <= 1.0))
  {
    throw std::invalid_argument("the vertex regions need values in [-1, " + std::to_string(kMaximumRegions) +
      ") and the region share a value in (0, 1]");
  }
  const auto regionOf = [&](std::size_t v) { return vertexRegion.empty() ? -1 : vertexRegion[v]; };
  if (options.numberOfSegments < 1 || options.numberOfRings < 0 || !(options.sigma > 0.0) ||
    !std::isfinite(options.sigma) || !(options.creaseWeight >= 0.0) || !std::isfinite(options.creaseWeight) ||
    !(options.creaseFactor >= 0.0) || !std::isfinite(options.creaseFactor) || !(options.shortCutExponent >= 0.0) ||
    !std::isfinite(options.shortCutExponent))
  {
    throw std::invalid_argument("the segmentation needs n ≥ 1 segments, nr ≥ 0 rings, a finite σ > 0, a finite "
                                "crease weight ≥ 0, a finite crease factor ≥ 0 and a finite short-cut exponent ≥ 0");
  }
  const MeshTopology topology = buildMeshTopology(n, triangles, parallelFor);
  const SparseRows ring = buildOneRings(triangles, topology, parallelFor);
  PieceSegmentation piece;
  piece.variation.assign(n, 0.0);
  piece.density.assign(n, 0.0);
  ballMeasures(ring, positions, level, owned, options, BallPass::Variation, piece.variation, parallelFor);
  exchange(piece.variation.data(), 1); // the balls of owned vertices reach N of the halo
  ballMeasures(ring, positions, piece.variation, owned, options, BallPass::Density, piece.density, parallelFor);
  exchange(piece.density.data(), 1);
  const double sign = options.mode == ExemplarMode::Minima ? -1.0 : 1.0;
  const auto higher = [&](std::int32_t w, std::int32_t than) { // ties between neighbours: the smaller id
    const double hw = sign * piece.density[w], ht = sign * piece.density[than];
    return hw > ht || (hw == ht && globalIds[w] < globalIds[than]);
  };

  // Step 3: each owned vertex climbs within the piece's owned vertices; a climb that steps into the halo waits for
  // the label of the halo vertex it reached, which its owner resolves.
  std::vector<std::int32_t> up(owned);
  for (std::size_t v = 0; v < owned; ++v)
  {
    std::int32_t best = static_cast<std::int32_t>(v);
    for (std::int64_t e = ring.rowStart[v]; e < ring.rowStart[v + 1]; ++e)
    {
      const std::int32_t w = ring.column[e];
      const bool beatsVertex = sign * piece.density[w] > sign * piece.density[v];
      if (beatsVertex && (best == static_cast<std::int32_t>(v) || higher(w, best)))
      {
        best = w;
      }
    }
    up[v] = best;
  }
  std::vector<double> label(n, -1.0); // global ids of exemplars (exact in a double below 2^53); −1: not yet known
  std::vector<std::int32_t> waitsOn(owned, -1);
  for (std::size_t v = 0; v < owned; ++v)
  {
    std::int32_t top = static_cast<std::int32_t>(v);
    std::size_t steps = 0;
    while (static_cast<std::size_t>(top) < owned && up[top] != top && steps++ < owned)
    {
      top = up[top];
    }
    if (static_cast<std::size_t>(top) < owned)
    {
      label[v] = static_cast<double>(globalIds[top]);
    }
    else
    {
      waitsOn[v] = top;
    }
  }
  for (;;)
  {
    exchange(label.data(), 1);
    bool resolved = true;
    for (std::size_t v = 0; v < owned; ++v)
    {
      if (label[v] < 0.0)
      {
        label[v] = label[waitsOn[v]];
        resolved = resolved && label[v] >= 0.0;
      }
    }
    if (all(resolved))
    {
      break;
    }
  }
  exchange(label.data(), 1);

  // This piece's part of the segment graph: its owned vertices' statistics and the boundaries at them.
  std::unordered_map<std::int64_t, std::int32_t> segmentOf;
  const auto segment = [&](std::int64_t key) {
    const auto inserted = segmentOf.emplace(key, static_cast<std::int32_t>(piece.keys.size()));
    if (inserted.second)
    {
      piece.keys.push_back(key);
      piece.graph.members.push_back(0.0);
      piece.graph.levelSum.push_back(0.0);
      piece.graph.first.push_back(std::numeric_limits<std::int64_t>::max());
    }
    return inserted.first->second;
  };
  piece.keyOf.resize(owned);
  for (std::size_t v = 0; v < owned; ++v)
  {
    piece.keyOf[v] = segmentKey(static_cast<std::int64_t>(label[v]), regionOf(v));
    const std::int32_t a = segment(piece.keyOf[v]);
    piece.graph.members[a] += 1.0;
    piece.graph.levelSum[a] += level[v];
    piece.graph.first[a] = std::min(piece.graph.first[a], globalIds[v]);
    for (std::int64_t e = ring.rowStart[v]; e < ring.rowStart[v + 1]; ++e)
    {
      const std::int32_t w = ring.column[e];
      const std::int64_t keyOfW =
        segmentKey(static_cast<std::int64_t>(label[w]), regionOf(static_cast<std::size_t>(w)));
      if (keyOfW != piece.keyOf[v])
      {
        const std::int32_t b = segment(keyOfW);
        const double length = (positions.row(v) - positions.row(w)).norm();
        const double concavity = options.creaseWeight > 0.0 || options.creaseFactor > 0.0
          ? length * concaveDihedralAngle(positions, triangles, topology, static_cast<std::int32_t>(v), w)
          : 0.0;
        piece.graph.edges.push_back(
          { a, b, std::min(sign * piece.density[v], sign * piece.density[w]), length, concavity });
      }
    }
  }
  return piece;
}

SegmentGraph combineSegmentGraphs(const std::vector<PieceSegmentation>& parts, std::vector<std::int64_t>& keys)
{
  keys.clear();
  for (const PieceSegmentation& part : parts)
  {
    keys.insert(keys.end(), part.keys.begin(), part.keys.end());
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  SegmentGraph graph;
  graph.members.assign(keys.size(), 0.0);
  graph.levelSum.assign(keys.size(), 0.0);
  graph.first.assign(keys.size(), std::numeric_limits<std::int64_t>::max());
  const auto index = [&](std::int64_t key) {
    return static_cast<std::int32_t>(std::lower_bound(keys.begin(), keys.end(), key) - keys.begin());
  };
  if (std::any_of(keys.begin(), keys.end(), [](std::int64_t key) { return key % kRegionKeyStride != 0; }))
  {
    setBasinsAndRegions(keys, graph);
  }
  for (const PieceSegmentation& part : parts)
  {
    std::vector<std::int32_t> global(part.keys.size());
    for (std::size_t k = 0; k < part.keys.size(); ++k)
    {
      global[k] = index(part.keys[k]);
      graph.members[global[k]] += part.graph.members[k];
      graph.levelSum[global[k]] += part.graph.levelSum[k];
      graph.first[global[k]] = std::min(graph.first[global[k]], part.graph.first[k]);
    }
    for (const SegmentEdge& edge : part.graph.edges)
    {
      const std::int32_t a = global[edge.a], b = global[edge.b];
      graph.edges.push_back({ std::min(a, b), std::max(a, b), edge.strength, edge.length, edge.concavity });
    }
  }
  return graph;
}

} // namespace lps
