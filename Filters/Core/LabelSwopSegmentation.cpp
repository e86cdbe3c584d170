#include "LabelSwopSegmentation.h"

#include <algorithm>
#include <cmath>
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

SegmentationResult labelSwopSegmentation(const Points& positions, const Triangles& triangles,
  const std::vector<double>& level, const SegmentationOptions& options, const ParallelFor& parallelFor)
{
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  if (level.size() != n)
  {
    throw std::invalid_argument("the signature level has " + std::to_string(level.size()) + " values for " +
      std::to_string(n) + " vertices");
  }
  if (options.numberOfSegments < 1 || options.numberOfRings < 0)
  {
    throw std::invalid_argument("the segmentation needs n ≥ 1 segments and nr ≥ 0 rings");
  }
  if (!(options.sigma > 0.0) || !std::isfinite(options.sigma))
  {
    throw std::invalid_argument("the density σ must be a finite number > 0");
  }
  const MeshTopology topology = buildMeshTopology(n, triangles, parallelFor);
  const SparseRows ring = buildOneRings(triangles, topology, parallelFor);

  // Steps 1 and 2: local variation N and density D over each vertex's nr-ball.
  SegmentationResult result;
  result.variation.assign(n, 0.0);
  result.density.assign(n, 0.0);
  const double inverseTwoSigma2 = 1.0 / (2.0 * options.sigma * options.sigma);
  for (int pass = 0; pass < 2; ++pass)
  {
    parallelFor(n, [&](std::size_t begin, std::size_t end) {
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
          if (pass == 0)
          {
            value = std::max(value, std::abs(level[v] - level[u]));
          }
          else
          {
            value += result.variation[u] * std::exp(-(positions.row(v) - positions.row(u)).squaredNorm() *
                                                     inverseTwoSigma2);
          }
        }
        (pass == 0 ? result.variation : result.density)[v] = value;
      }
    });
  }
  // Minima mode is the same algorithm on −D.
  std::vector<double> height(result.density);
  if (options.mode == ExemplarMode::Minima)
  {
    for (double& h : height)
    {
      h = -h;
    }
  }

  // Step 3: climb to the local maximum of the height.
  std::vector<std::int32_t> up(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    std::int32_t best = static_cast<std::int32_t>(v);
    for (std::int64_t e = ring.rowStart[v]; e < ring.rowStart[v + 1]; ++e)
    {
      const std::int32_t w = ring.column[e];
      if (height[w] > height[best]) // columns ascend, so equal heights keep the smaller id
      {
        best = w;
      }
    }
    up[v] = best;
  }
  std::vector<std::int32_t> label(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    std::int32_t top = static_cast<std::int32_t>(v);
    while (up[top] != top)
    {
      top = up[top];
    }
    label[v] = top;
    // Path compression: later climbs through these vertices stop at once.
    for (std::int32_t x = static_cast<std::int32_t>(v); up[x] != top && x != top;)
    {
      const std::int32_t next = up[x];
      up[x] = top;
      x = next;
    }
  }

  // Step 4: merge adjacent segments. adjacency[a][b] holds the BoundaryDensity strength of their common boundary
  // (the least height among the vertices on its common edges); joining two segments takes, per neighbour, the lesser.
  std::vector<std::unordered_map<std::int32_t, double>> adjacency(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    for (std::int64_t e = ring.rowStart[v]; e < ring.rowStart[v + 1]; ++e)
    {
      const std::int32_t w = ring.column[e];
      const std::int32_t a = label[v], b = label[w];
      if (a == b)
      {
        continue;
      }
      const double strength = std::min(height[v], height[w]);
      auto [it, inserted] = adjacency[a].emplace(b, strength);
      if (!inserted)
      {
        it->second = std::min(it->second, strength);
      }
    }
  }
  int count = 0;
  std::vector<double> members(n, 0.0), levelSum(n, 0.0); // per exemplar: vertex count and Σ M
  for (std::size_t v = 0; v < n; ++v)
  {
    count += label[v] == static_cast<std::int32_t>(v);
    members[label[v]] += 1.0;
    levelSum[label[v]] += level[v];
  }
  result.exemplars = count;
  const bool ward = options.merge == MergeCriterion::SignatureWard;
  // The queue is a max-heap on priority: the boundary strength, or minus the Ward cost.
  const auto priority = [&](std::int32_t a, std::int32_t b, double strength) {
    if (!ward)
    {
      return strength;
    }
    const double difference = levelSum[a] / members[a] - levelSum[b] / members[b];
    return -members[a] * members[b] / (members[a] + members[b]) * difference * difference;
  };
  struct Entry
  {
    double priority;
    std::int32_t a, b;
    std::uint32_t versionA, versionB;
    bool operator<(const Entry& other) const // ties: smaller ids first
    {
      if (this->priority != other.priority)
      {
        return this->priority < other.priority;
      }
      return std::make_pair(this->a, this->b) > std::make_pair(other.a, other.b);
    }
  };
  std::vector<std::uint32_t> version(n, 0);
  std::priority_queue<Entry> queue;
  for (std::size_t a = 0; a < n; ++a)
  {
    for (const auto& [b, strength] : adjacency[a])
    {
      if (static_cast<std::int32_t>(a) < b)
      {
        queue.push({ priority(static_cast<std::int32_t>(a), b, strength), static_cast<std::int32_t>(a), b, 0, 0 });
      }
    }
  }
  UnionFind sets(n);
  while (count > options.numberOfSegments && !queue.empty())
  {
    const Entry top = queue.top();
    queue.pop();
    if (version[top.a] != top.versionA || version[top.b] != top.versionB)
    {
      continue; // stale: one side has merged since
    }
    // Keep the segment with the larger neighbour table; fold the other into it.
    std::int32_t keep = top.a, gone = top.b;
    if (adjacency[keep].size() < adjacency[gone].size())
    {
      std::swap(keep, gone);
    }
    sets.parent[gone] = keep;
    members[keep] += members[gone];
    levelSum[keep] += levelSum[gone];
    adjacency[keep].erase(gone);
    for (const auto& [k, strength] : adjacency[gone])
    {
      if (k == keep)
      {
        continue;
      }
      auto [it, inserted] = adjacency[keep].emplace(k, strength);
      if (!inserted)
      {
        it->second = std::min(it->second, strength);
      }
      auto& back = adjacency[k];
      back.erase(gone);
      back[keep] = it->second;
    }
    adjacency[gone].clear();
    ++version[keep];
    ++version[gone];
    for (const auto& [k, strength] : adjacency[keep])
    {
      const std::int32_t lo = std::min(keep, k), hi = std::max(keep, k);
      queue.push({ priority(lo, hi, strength), lo, hi, version[lo], version[hi] });
    }
    --count;
  }

  // Labels 0..count−1 by decreasing size (ties: the segment whose first vertex comes first).
  std::vector<std::int32_t> root(n);
  std::unordered_map<std::int32_t, std::pair<std::int64_t, std::int32_t>> sizeAndFirst;
  for (std::size_t v = 0; v < n; ++v)
  {
    root[v] = sets.find(label[v]);
    auto [it, inserted] = sizeAndFirst.emplace(root[v], std::make_pair(0, static_cast<std::int32_t>(v)));
    ++it->second.first;
  }
  std::vector<std::pair<std::int32_t, std::pair<std::int64_t, std::int32_t>>> order(sizeAndFirst.begin(),
    sizeAndFirst.end());
  std::sort(order.begin(), order.end(), [](const auto& x, const auto& y) {
    return x.second.first != y.second.first ? x.second.first > y.second.first : x.second.second < y.second.second;
  });
  std::unordered_map<std::int32_t, std::int32_t> rank;
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    rank[order[k].first] = static_cast<std::int32_t>(k);
  }
  result.vertexLabel.resize(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    result.vertexLabel[v] = rank[root[v]];
  }
  result.segments = static_cast<int>(order.size());
  return result;
}

std::vector<std::int32_t> majorityFaceLabels(const std::vector<std::int64_t>& offsets,
  const std::vector<std::int64_t>& connectivity, const std::vector<std::int32_t>& vertexLabel)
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

} // namespace lps
