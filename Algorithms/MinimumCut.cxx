#include "MinimumCut.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

namespace lps
{

MinimumCut::MinimumCut(std::int32_t nodes, Method method)
  : Nodes(nodes)
  , Algorithm(method)
{
  if (nodes < 0)
  {
    throw std::invalid_argument("a graph needs a node count ≥ 0, not " + std::to_string(nodes));
  }
  this->Head.assign(static_cast<std::size_t>(nodes), -1);
  this->FromSource.assign(static_cast<std::size_t>(nodes), 0.0);
  this->ToSink.assign(static_cast<std::size_t>(nodes), 0.0);
}

void MinimumCut::addEdge(std::int32_t a, std::int32_t b, double forward, double backward)
{
  const std::int32_t count = this->Nodes + 2;
  if (a < 0 || b < 0 || a >= count || b >= count || a == b)
  {
    throw std::invalid_argument("an edge needs two different nodes in 0.." + std::to_string(count - 1));
  }
  if (!(forward >= 0.0) || !(backward >= 0.0) || !std::isfinite(forward) || !std::isfinite(backward))
  {
    throw std::invalid_argument("edge capacities must be finite and ≥ 0");
  }
  if (a >= this->Nodes || b >= this->Nodes)
  {
    // Terminal edges: only source → node and node → sink carry flow.
    if (a == this->source() && b == this->sink())
    {
      this->Flow += forward;
    }
    else if (a == this->sink() && b == this->source())
    {
      this->Flow += backward;
    }
    else if (a == this->source())
    {
      this->FromSource[b] += forward;
    }
    else if (b == this->source())
    {
      this->FromSource[a] += backward;
    }
    else if (a == this->sink())
    {
      this->ToSink[b] += backward;
    }
    else
    {
      this->ToSink[a] += forward;
    }
    return;
  }
  for (const auto& [from, to, capacity] : { std::tuple{ a, b, forward }, std::tuple{ b, a, backward } })
  {
    this->To.push_back(to);
    this->Capacity.push_back(capacity);
    this->Next.push_back(this->Head[from]);
    this->Head[from] = static_cast<std::int32_t>(this->To.size()) - 1;
  }
}

bool MinimumCut::residualTowards(std::int32_t arc, std::int8_t tree) const
{
  // A source-tree node reaches along an arc's own direction; a sink-tree node is reached along its twin's.
  return this->Capacity[tree == SourceTree ? arc : arc ^ 1] > this->Tolerance;
}

std::int32_t MinimumCut::rootDepth(std::int32_t v)
{
  // Walks up from v until a terminal, an orphan, or a node already checked since the last augmentation (Stamp ==
  // Time, whose Depth is then exact); then stamps the path with its depths, so that later walks stop early
  // (Boykov and Kolmogorov's timestamps: without them each check costs the tree's depth).
  std::int32_t steps = 0, depth = -1;
  for (std::int32_t u = v;; u = this->To[this->Parent[u]], ++steps)
  {
    if (this->Stamp[u] == this->Time)
    {
      depth = this->Depth[u] + steps;
      break;
    }
    if (this->Parent[u] == TerminalParent)
    {
      depth = steps + 1;
      break;
    }
    if (this->Parent[u] == NoParent)
    {
      return -1;
    }
  }
  for (std::int32_t u = v, d = depth; this->Stamp[u] != this->Time; u = this->To[this->Parent[u]], --d)
  {
    this->Stamp[u] = this->Time;
    this->Depth[u] = d;
    if (this->Parent[u] == TerminalParent)
    {
      break;
    }
  }
  return depth;
}

void MinimumCut::augment(std::int32_t middle)
{
  // middle runs from a source-tree node to a sink-tree node.
  const std::int32_t a = this->To[middle ^ 1], b = this->To[middle];
  double pushed = this->Capacity[middle];
  std::int32_t v = a;
  for (; this->Parent[v] >= 0; v = this->To[this->Parent[v]])
  {
    pushed = std::min(pushed, this->Capacity[this->Parent[v] ^ 1]);
  }
  pushed = std::min(pushed, this->Terminal[v]);
  for (v = b; this->Parent[v] >= 0; v = this->To[this->Parent[v]])
  {
    pushed = std::min(pushed, this->Capacity[this->Parent[v]]);
  }
  pushed = std::min(pushed, -this->Terminal[v]);

  this->Capacity[middle] -= pushed;
  this->Capacity[middle ^ 1] += pushed;
  for (v = a;;)
  {
    const std::int32_t arc = this->Parent[v];
    if (arc < 0)
    {
      this->Terminal[v] -= pushed;
      if (!(this->Terminal[v] > this->Tolerance))
      {
        this->Parent[v] = NoParent;
        this->Orphans.push_back(v);
      }
      break;
    }
    this->Capacity[arc ^ 1] -= pushed;
    this->Capacity[arc] += pushed;
    const std::int32_t up = this->To[arc];
    if (!(this->Capacity[arc ^ 1] > this->Tolerance))
    {
      this->Parent[v] = NoParent;
      this->Orphans.push_back(v);
    }
    v = up;
  }
  for (v = b;;)
  {
    const std::int32_t arc = this->Parent[v];
    if (arc < 0)
    {
      this->Terminal[v] += pushed;
      if (!(-this->Terminal[v] > this->Tolerance))
      {
        this->Parent[v] = NoParent;
        this->Orphans.push_back(v);
      }
      break;
    }
    this->Capacity[arc] -= pushed;
    this->Capacity[arc ^ 1] += pushed;
    const std::int32_t up = this->To[arc];
    if (!(this->Capacity[arc] > this->Tolerance))
    {
      this->Parent[v] = NoParent;
      this->Orphans.push_back(v);
    }
    v = up;
  }
  this->Flow += pushed;
}

void MinimumCut::adopt(std::int32_t p)
{
  const std::int8_t tree = this->Tree[p];
  const bool fromTerminal =
    tree == SourceTree ? this->Terminal[p] > this->Tolerance : -this->Terminal[p] > this->Tolerance;
  if (fromTerminal)
  {
    this->Parent[p] = TerminalParent;
    this->Stamp[p] = this->Time;
    this->Depth[p] = 1;
    return;
  }
  // The new parent: of p's neighbours in its tree that reach p and are still rooted, the one nearest its terminal.
  std::int32_t best = -1, bestDepth = std::numeric_limits<std::int32_t>::max();
  for (std::int32_t arc = this->Head[p]; arc >= 0; arc = this->Next[arc])
  {
    const std::int32_t q = this->To[arc];
    // q can be p's parent when q reaches p: along q → p (the twin) in the source tree, p → q in the sink tree.
    if (this->Tree[q] == tree && this->residualTowards(arc ^ 1, tree))
    {
      const std::int32_t depth = this->rootDepth(q);
      if (depth >= 0 && depth < bestDepth)
      {
        best = arc;
        bestDepth = depth;
      }
    }
  }
  if (best >= 0)
  {
    this->Parent[p] = best;
    this->Stamp[p] = this->Time;
    this->Depth[p] = bestDepth + 1;
    return;
  }
  this->Tree[p] = Free;
  for (std::int32_t arc = this->Head[p]; arc >= 0; arc = this->Next[arc])
  {
    const std::int32_t q = this->To[arc];
    if (this->Tree[q] != tree)
    {
      continue;
    }
    if (this->residualTowards(arc ^ 1, tree) && !this->Active[q])
    {
      this->Active[q] = 1;
      this->Queue.push_back(q);
    }
    if (this->Parent[q] >= 0 && this->To[this->Parent[q]] == p)
    {
      this->Parent[q] = NoParent;
      this->Orphans.push_back(q);
    }
  }
}

void MinimumCut::pushRelabel()
{
  const std::int32_t n = this->Nodes;
  const std::size_t nodes = static_cast<std::size_t>(n), arcs = this->To.size();
  // Distance labels to the nodes with sink capacity (1 for those, n: none reachable), exact after each global
  // relabelling and lower bounds in between; an arc is admissible when it has residual capacity and runs one label
  // down. `current` is each node's next arc to try.
  std::vector<std::int32_t> label(nodes), current(nodes), order;
  order.reserve(nodes);
  const auto relabelAll = [&] {
    std::fill(label.begin(), label.end(), n);
    order.clear();
    for (std::int32_t v = 0; v < n; ++v)
    {
      if (-this->Terminal[v] > this->Tolerance)
      {
        label[v] = 1;
        order.push_back(v);
      }
    }
    for (std::size_t at = 0; at < order.size(); ++at)
    {
      const std::int32_t u = order[at];
      for (std::int32_t arc = this->Head[u]; arc >= 0; arc = this->Next[arc])
      {
        const std::int32_t w = this->To[arc];
        if (label[w] == n && this->Capacity[arc ^ 1] > this->Tolerance)
        {
          label[w] = label[u] + 1;
          order.push_back(w);
        }
      }
    }
    for (std::size_t v = 0; v < nodes; ++v)
    {
      current[v] = this->Head[v];
    }
  };
  relabelAll();
  std::vector<std::int32_t> active;
  std::vector<char> queued(nodes, 0);
  for (std::int32_t v = 0; v < n; ++v)
  {
    if (this->Terminal[v] > this->Tolerance && label[v] < n)
    {
      queued[v] = 1;
      active.push_back(v);
    }
  }
  // Relabel all again after (nodes + arcs) / 24 single relabels: on the benchmark spheres' cuts, after / 12 or / 6
  // the 100k sphere's took 0.040–0.047 s against 0.037–0.039 s, and / 48 was no faster at either size. The work
  // bound only guards against a graph on which push-relabel stalls: the search trees finish from wherever it stops.
  const std::size_t relabelsBetween = std::max<std::size_t>(1, (nodes + arcs) / 24),
                    workBound = this->WorkBound == static_cast<std::size_t>(-1) ? 64 * (nodes + arcs) : this->WorkBound;
  std::size_t relabels = 0, work = 0;
  for (std::size_t front = 0; front < active.size() && work < workBound; ++front)
  {
    const std::int32_t v = active[front];
    queued[v] = 0;
    while (this->Terminal[v] > this->Tolerance && label[v] < n && work < workBound)
    {
      const std::int32_t arc = current[v];
      if (arc < 0)
      {
        // No admissible arc left: one above the lowest neighbour reached along a residual arc.
        std::int32_t lowest = n;
        for (std::int32_t a = this->Head[v]; a >= 0; a = this->Next[a], ++work)
        {
          if (this->Capacity[a] > this->Tolerance)
          {
            lowest = std::min(lowest, label[this->To[a]] + 1);
          }
        }
        label[v] = lowest;
        current[v] = this->Head[v];
        ++relabels;
        continue;
      }
      ++work;
      const std::int32_t w = this->To[arc];
      if (!(this->Capacity[arc] > this->Tolerance) || label[v] != label[w] + 1)
      {
        current[v] = this->Next[arc];
        continue;
      }
      const double pushed = std::min(this->Terminal[v], this->Capacity[arc]);
      this->Capacity[arc] -= pushed;
      this->Capacity[arc ^ 1] += pushed;
      this->Terminal[v] -= pushed;
      if (this->Terminal[w] < 0.0)
      {
        this->Flow += std::min(pushed, -this->Terminal[w]); // it reaches the sink there
      }
      this->Terminal[w] += pushed;
      if (this->Terminal[w] > this->Tolerance && !queued[w] && label[w] < n)
      {
        queued[w] = 1;
        active.push_back(w);
      }
    }
    if (relabels >= relabelsBetween)
    {
      relabels = 0;
      relabelAll();
    }
    if (front > (1u << 16) && front * 2 > active.size())
    {
      active.erase(active.begin(), active.begin() + static_cast<std::ptrdiff_t>(front) + 1);
      front = static_cast<std::size_t>(-1); // the next ++front reads active[0]
    }
  }
}

double MinimumCut::solve()
{
  const std::size_t nodes = static_cast<std::size_t>(this->Nodes);
  // Residuals below a relative tolerance count as saturated: rounding would otherwise leave 1e-17-sized capacities
  // that keep trees attached through arcs that carry nothing.
  double largest = 0.0;
  for (const double c : this->Capacity)
  {
    largest = std::max(largest, c);
  }
  this->Terminal.resize(nodes);
  for (std::size_t v = 0; v < nodes; ++v)
  {
    this->Flow += std::min(this->FromSource[v], this->ToSink[v]);
    this->Terminal[v] = this->FromSource[v] - this->ToSink[v];
    largest = std::max(largest, std::abs(this->Terminal[v]));
  }
  this->Tolerance = 1e-12 * largest;
  if (this->Algorithm == Method::PushRelabelFirst)
  {
    this->pushRelabel();
  }
  this->Tree.assign(nodes, Free);
  this->Parent.assign(nodes, NoParent);
  this->Active.assign(nodes, 0);
  this->Stamp.assign(nodes, 0);
  this->Depth.assign(nodes, 0);
  this->Time = 1;
  this->Queue.clear();
  for (std::size_t v = 0; v < nodes; ++v)
  {
    if (this->Terminal[v] > this->Tolerance || -this->Terminal[v] > this->Tolerance)
    {
      this->Tree[v] = this->Terminal[v] > 0.0 ? SourceTree : SinkTree;
      this->Parent[v] = TerminalParent;
      this->Stamp[v] = this->Time;
      this->Depth[v] = 1;
      this->Active[v] = 1;
      this->Queue.push_back(static_cast<std::int32_t>(v));
    }
  }
  std::size_t front = 0;
  while (front < this->Queue.size())
  {
    const std::int32_t p = this->Queue[front];
    if (this->Tree[p] == Free)
    {
      this->Active[p] = 0;
      ++front;
      continue;
    }
    // Grow: the first arc that meets the other tree gives a path; free neighbours join p's tree.
    std::int32_t middle = -1;
    for (std::int32_t arc = this->Head[p]; arc >= 0 && middle < 0; arc = this->Next[arc])
    {
      if (!this->residualTowards(arc, this->Tree[p]))
      {
        continue;
      }
      const std::int32_t q = this->To[arc];
      if (this->Tree[q] == Free)
      {
        this->Tree[q] = this->Tree[p];
        this->Parent[q] = arc ^ 1;
        this->Stamp[q] = this->Stamp[p];
        this->Depth[q] = this->Depth[p] + 1;
        if (!this->Active[q])
        {
          this->Active[q] = 1;
          this->Queue.push_back(q);
        }
      }
      else if (this->Tree[q] != this->Tree[p])
      {
        middle = this->Tree[p] == SourceTree ? arc : arc ^ 1;
      }
    }
    if (middle < 0)
    {
      this->Active[p] = 0;
      ++front;
      continue;
    }
    // Augment, then re-adopt the orphans; p stays at the front, as it may meet the other tree again.
    this->augment(middle);
    ++this->Time; // depths stamped before this augmentation may be stale now
    // First in, first out, as Boykov and Kolmogorov process them: an orphan near the saturated arc is re-adopted
    // before those deeper in its subtree (which adopt() may add), so fewer of those lose their parent again. On the
    // 1M benchmark sphere: 12.3M adoptions instead of 17.1M, the segmentation about 10% faster.
    for (std::size_t next = 0; next < this->Orphans.size(); ++next)
    {
      this->adopt(this->Orphans[next]);
    }
    this->Orphans.clear();
    if (front > (1u << 16) && front * 2 > this->Queue.size())
    {
      this->Queue.erase(this->Queue.begin(), this->Queue.begin() + static_cast<std::ptrdiff_t>(front));
      front = 0;
    }
  }
  return this->Flow;
}

} // namespace lps
