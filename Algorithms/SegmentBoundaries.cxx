#include "SegmentBoundaries.h"

#include "FaceDualGraph.h"
#include "MinimumCut.h"
#include "ScratchPool.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>

namespace lps
{
namespace
{

/// How deep each segment is: the largest distance from one of its faces to the nearest face of another segment
/// (Dijkstra inside the segment from its faces next to another one; infinite for a segment alone on its component).
/// The search stops at `cap`: a segment with a face farther than that from the others is reported infinitely deep
/// (the candidates only ask whether a distance within the reach is below half the depth: cap = 2 × reach answers
/// that exactly, and spares the search the segments' interiors). border: set to 1 for the faces next to another
/// segment (the search's seeds), 0 elsewhere.
LargeVector<double> segmentDepths(const DualGraph& graph, const LargeVector<std::int32_t>& label, std::int32_t labels,
  double cap, LargeVector<char>& border)
{
  const std::size_t faces = label.size();
  border.assign(faces, 0);
  LargeVector<double> distance(faces, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::int32_t>;
  std::priority_queue<Item, LargeVector<Item>, std::greater<Item>> queue;
  for (std::size_t f = 0; f < faces; ++f)
  {
    for (std::int64_t e = graph.start[f]; e < graph.start[f + 1]; ++e)
    {
      if (label[graph.neighbour[e]] != label[f])
      {
        distance[f] = std::min(distance[f], graph.distance[e]);
      }
    }
    if (std::isfinite(distance[f]))
    {
      border[f] = 1;
      queue.push({ distance[f], static_cast<std::int32_t>(f) });
    }
  }
  while (!queue.empty())
  {
    const auto [d, f] = queue.top();
    queue.pop();
    if (d > distance[f])
    {
      continue;
    }
    for (std::int64_t e = graph.start[f]; e < graph.start[f + 1]; ++e)
    {
      const std::int32_t g = graph.neighbour[e];
      const double through = d + graph.distance[e];
      if (label[g] == label[f] && through < distance[g] && through <= cap)
      {
        distance[g] = through;
        queue.push({ through, g });
      }
    }
  }
  LargeVector<double> depth(static_cast<std::size_t>(labels), 0.0);
  for (std::size_t f = 0; f < faces; ++f)
  {
    depth[label[f]] = std::max(depth[label[f]], distance[f]);
  }
  return depth;
}

/// A label a face may take and its data cost.
struct Candidate
{
  std::int32_t label;
  double cost;
};

/// Each face's candidates in compressed rows (one allocation, not one per face), in label order.
struct CandidateTable
{
  LargeVector<std::int64_t> start; // faces + 1
  LargeVector<Candidate> entries;

  struct Row
  {
    const Candidate *first, *last;
    const Candidate* begin() const { return this->first; }
    const Candidate* end() const { return this->last; }
  };
  Row operator[](std::size_t f) const
  {
    return { this->entries.data() + this->start[f], this->entries.data() + this->start[f + 1] };
  }
};

/// For every face, the labels within the reach other than its own, with a_f d_f(k) / R (Dijkstra from each
/// segment's faces, stopped at R), in label order. No segment gives up faces deeper than half its depth, so none
/// can vanish. One search per label, the labels over the runner.
CandidateTable candidateLabels(const DualGraph& graph, const FaceGeometry& geometry,
  const LargeVector<std::int32_t>& label, std::int32_t labels, double reach, const ParallelFor& parallelFor)
{
  LargeVector<char> border;
  const LargeVector<double> depth = segmentDepths(graph, label, labels, 2.0 * reach, border);
  const std::size_t faces = label.size();
  LargeVector<LargeVector<std::int32_t>> members(static_cast<std::size_t>(labels));
  for (std::size_t f = 0; f < faces; ++f)
  {
    members[label[f]].push_back(static_cast<std::int32_t>(f));
  }
  LargeVector<LargeVector<std::pair<std::int32_t, double>>> found(static_cast<std::size_t>(labels));
  // One distance array per chunk running at once (each search puts back infinity where it wrote).
  ScratchPool<double> distances(faces, std::numeric_limits<double>::infinity());
  parallelFor(static_cast<std::size_t>(labels), [&](std::size_t first, std::size_t last) {
    auto distance = distances.acquire();
    LargeVector<std::int32_t> touched;
    using Item = std::pair<double, std::int32_t>;
    for (std::size_t labelIndex = first; labelIndex < last; ++labelIndex)
    {
      const auto k = static_cast<std::int32_t>(labelIndex);
      // Every member is at distance 0, but only those next to another segment start the search: a shortest path
      // out of the segment leaves it through one of them, and no member is ever relaxed again.
      std::priority_queue<Item, LargeVector<Item>, std::greater<Item>> queue;
      for (const std::int32_t f : members[k])
      {
        distance[f] = 0.0;
        touched.push_back(f);
        if (border[f])
        {
          queue.push({ 0.0, f });
        }
      }
      while (!queue.empty())
      {
        const auto [d, f] = queue.top();
        queue.pop();
        if (d > distance[f])
        {
          continue;
        }
        if (label[f] != k && d < 0.5 * depth[label[f]])
        {
          found[labelIndex].emplace_back(f, geometry.area[f] * d / reach);
        }
        for (std::int64_t e = graph.start[f]; e < graph.start[f + 1]; ++e)
        {
          const std::int32_t g = graph.neighbour[e];
          const double through = d + graph.distance[e];
          if (through <= reach && through < distance[g])
          {
            if (std::isinf(distance[g]))
            {
              touched.push_back(g);
            }
            distance[g] = through;
            queue.push({ through, g });
          }
        }
      }
      for (const std::int32_t f : touched)
      {
        distance[f] = std::numeric_limits<double>::infinity();
      }
      touched.clear();
    }
  });
  CandidateTable candidates;
  candidates.start.assign(faces + 1, 0);
  for (const auto& perLabel : found)
  {
    for (const auto& entry : perLabel)
    {
      ++candidates.start[static_cast<std::size_t>(entry.first) + 1];
    }
  }
  std::partial_sum(candidates.start.begin(), candidates.start.end(), candidates.start.begin());
  candidates.entries.resize(static_cast<std::size_t>(candidates.start.back()));
  LargeVector<std::int64_t> at(candidates.start.begin(), candidates.start.end() - 1);
  for (std::int32_t k = 0; k < labels; ++k)
  {
    for (const auto& [f, cost] : found[static_cast<std::size_t>(k)])
    {
      candidates.entries[static_cast<std::size_t>(at[f]++)] = { k, cost };
    }
  }
  return candidates;
}

/// The data cost of face f taking label k: 0 for its input label, its candidate's cost, or -1 when out of reach.
double dataCost(const CandidateTable& candidates, const LargeVector<std::int32_t>& input, std::size_t f, std::int32_t k)
{
  if (input[f] == k)
  {
    return 0.0;
  }
  for (const Candidate& c : candidates[f])
  {
    if (c.label == k)
    {
      return c.cost;
    }
  }
  return -1.0;
}

double energy(const DualGraph& graph, const CandidateTable& candidates, const LargeVector<std::int32_t>& input,
  const LargeVector<std::int32_t>& label, double lambda)
{
  double sum = 0.0;
  for (std::size_t f = 0; f < label.size(); ++f)
  {
    sum += dataCost(candidates, input, f, label[f]);
    for (std::int64_t e = graph.start[f]; e < graph.start[f + 1]; ++e)
    {
      if (static_cast<std::size_t>(graph.neighbour[e]) > f && label[graph.neighbour[e]] != label[f])
      {
        sum += lambda * graph.cut[e];
      }
    }
  }
  return sum;
}

/// E(trial) − E(label) where trial differs from label only at the faces changed: their data terms and the cut
/// terms of their edges, each edge once (an edge between two changed faces is counted from its lower face).
double energyChange(const DualGraph& graph, const CandidateTable& candidates, const LargeVector<std::int32_t>& input,
  const LargeVector<std::int32_t>& label, const LargeVector<std::int32_t>& trial,
  const LargeVector<std::int32_t>& changed, double lambda)
{
  double change = 0.0;
  for (const std::size_t f : changed)
  {
    change += dataCost(candidates, input, f, trial[f]) - dataCost(candidates, input, f, label[f]);
    for (std::int64_t e = graph.start[f]; e < graph.start[f + 1]; ++e)
    {
      const std::size_t g = static_cast<std::size_t>(graph.neighbour[e]);
      if (trial[g] != label[g] && g < f)
      {
        continue; // both ends changed: counted from g
      }
      const double before = label[g] != label[f] ? 1.0 : 0.0, after = trial[g] != trial[f] ? 1.0 : 0.0;
      change += lambda * graph.cut[e] * (after - before);
    }
  }
  return change;
}

/// One expansion move from label: of the faces that may hold alpha (reachable, ascending), those that take alpha
/// where that lowers E most (a minimum cut). Returns them, ascending.
/// node: scratch of one entry per face, all −1 on entry and on return.
/// The cut splits into one per connected piece of the faces that may switch (their pair terms join only neighbours,
/// so the pieces' minimal cuts are the whole one's); the pieces are cut over parallelFor.
LargeVector<std::int32_t> expand(const DualGraph& graph, const CandidateTable& candidates,
  const LargeVector<std::int32_t>& input, const LargeVector<std::int32_t>& label,
  const LargeVector<std::int32_t>& reachable, std::int32_t alpha, double lambda, LargeVector<std::int32_t>& node,
  const ParallelFor& parallelFor = serialFor)
{
  LargeVector<std::int32_t> variables;
  LargeVector<double> alphaCost;
  for (const std::int32_t f : reachable)
  {
    if (label[f] == alpha)
    {
      continue;
    }
    // Every face that may hold alpha has it as its input label or as a candidate: a cost ≥ 0.
    const double cost = dataCost(candidates, input, static_cast<std::size_t>(f), alpha);
    assert(cost >= 0.0);
    node[f] = static_cast<std::int32_t>(variables.size());
    variables.push_back(f);
    alphaCost.push_back(cost);
  }
  LargeVector<std::int32_t> switched;
  if (variables.empty())
  {
    return switched;
  }
  const auto count = static_cast<std::int32_t>(variables.size());
  // The connected pieces of the variables: members listed piece by piece, each piece's in ascending order.
  LargeVector<std::int32_t> piece(variables.size(), -1), members;
  std::vector<std::int64_t> pieceStart{ 0 };
  members.reserve(variables.size());
  for (std::int32_t seed = 0; seed < count; ++seed)
  {
    if (piece[seed] >= 0)
    {
      continue;
    }
    const std::int32_t id = static_cast<std::int32_t>(pieceStart.size()) - 1;
    const std::size_t first = members.size();
    piece[seed] = id;
    members.push_back(seed);
    for (std::size_t at = first; at < members.size(); ++at)
    {
      const std::size_t f = static_cast<std::size_t>(variables[members[at]]);
      for (std::int64_t e = graph.start[f]; e < graph.start[f + 1]; ++e)
      {
        const std::int32_t q = node[graph.neighbour[e]];
        if (q >= 0 && piece[q] < 0)
        {
          piece[q] = id;
          members.push_back(q);
        }
      }
    }
    std::sort(members.begin() + static_cast<std::ptrdiff_t>(first), members.end());
    pieceStart.push_back(static_cast<std::int64_t>(members.size()));
  }
  // x = 0: keep the label (source side); x = 1: take alpha (sink side). cost0/cost1 collect the unary terms; each
  // piece writes only its own members' entries.
  LargeVector<double> cost0(variables.size(), 0.0), cost1(alphaCost);
  LargeVector<std::int32_t> local(variables.size(), -1); // a variable's node in its piece's cut
  const std::size_t pieces = pieceStart.size() - 1;
  std::vector<LargeVector<std::int32_t>> taken(pieces);
  const auto cutPiece = [&](std::size_t c) {
    const std::int64_t begin = pieceStart[c], end = pieceStart[c + 1];
    for (std::int64_t i = begin; i < end; ++i)
    {
      local[members[i]] = static_cast<std::int32_t>(i - begin);
    }
    MinimumCut cut(static_cast<std::int32_t>(end - begin));
    for (std::int64_t i = begin; i < end; ++i)
    {
      const std::int32_t p = members[i];
      const std::size_t f = variables[p];
      cost0[p] += dataCost(candidates, input, f, label[f]);
      for (std::int64_t e = graph.start[f]; e < graph.start[f + 1]; ++e)
      {
        const std::int32_t g = graph.neighbour[e];
        const double s = lambda * graph.cut[e];
        const std::int32_t q = node[g];
        if (q < 0)
        {
          // A fixed neighbour (alpha already, or unable to take it): its pair term is unary for f.
          cost0[p] += label[f] != label[g] ? s : 0.0;
          cost1[p] += alpha != label[g] ? s : 0.0;
        }
        else if (q > p)
        {
          // E00 = s[l_f ≠ l_g], E01 = E10 = s, E11 = 0, written as
          // E00 + (E10 − E00) x_p + (E11 − E10) x_q + (E01 + E10 − E00 − E11)(1 − x_p) x_q.
          const double same = label[f] != label[g] ? s : 0.0;
          cost1[p] += s - same;
          cost0[q] += s;
          cut.addEdge(local[p], local[q], 2.0 * s - same);
        }
      }
    }
    for (std::int64_t i = begin; i < end; ++i)
    {
      const std::int32_t p = members[i];
      const double difference = cost1[p] - cost0[p];
      if (difference > 0.0)
      {
        cut.addEdge(cut.source(), local[p], difference);
      }
      else if (difference < 0.0)
      {
        cut.addEdge(local[p], cut.sink(), -difference);
      }
    }
    cut.solve();
    for (std::int64_t i = begin; i < end; ++i)
    {
      if (!cut.onSourceSide(local[members[i]]))
      {
        taken[c].push_back(variables[members[i]]);
      }
    }
  };
  parallelFor(pieces, [&](std::size_t first, std::size_t last) {
    for (std::size_t c = first; c < last; ++c)
    {
      cutPiece(c);
    }
  });
  for (const std::int32_t f : variables)
  {
    node[f] = -1;
  }
  for (const LargeVector<std::int32_t>& part : taken)
  {
    switched.insert(switched.end(), part.begin(), part.end());
  }
  std::sort(switched.begin(), switched.end());
  return switched;
}

/// dependsOn[k]: bit j set when a face that may hold label k is within one face of one that may hold label j, so
/// that the moves of k and j read or write one another's faces (labels ≤ 64 only; else empty).
LargeVector<std::uint64_t> labelDependencies(
  const DualGraph& graph, const LargeVector<LargeVector<std::int32_t>>& reachable)
{
  const std::size_t labels = reachable.size(), faces = graph.start.size() - 1;
  if (labels > 64)
  {
    return {};
  }
  LargeVector<std::uint64_t> holds(faces, 0), near(faces, 0);
  for (std::size_t k = 0; k < labels; ++k)
  {
    for (const std::int32_t f : reachable[k])
    {
      holds[f] |= std::uint64_t{ 1 } << k;
    }
  }
  for (std::size_t f = 0; f < faces; ++f)
  {
    std::uint64_t bits = holds[f];
    for (std::int64_t e = graph.start[f]; e < graph.start[f + 1]; ++e)
    {
      bits |= holds[graph.neighbour[e]];
    }
    near[f] = bits;
  }
  LargeVector<std::uint64_t> dependsOn(labels, 0);
  for (std::size_t k = 0; k < labels; ++k)
  {
    for (const std::int32_t f : reachable[k])
    {
      dependsOn[k] |= near[f];
    }
  }
  return dependsOn;
}

} // namespace

std::vector<std::int32_t> smoothSegmentBoundaries(IdSpan offsets, IdSpan connectivity, const Points& positions,
  const std::vector<std::int32_t>& faceLabel, const BoundarySmoothingOptions& options, const ProgressCallback& progress,
  const ParallelFor& parallelFor)
{
  const auto report = [&](double fraction) {
    if (progress && !progress(fraction))
    {
      throw Cancelled();
    }
  };
  if (!(options.reach > 0.0) || !std::isfinite(options.reach) || !(options.reachCapEdges > 0.0) ||
    !(options.smoothness > 0.0) || !std::isfinite(options.smoothness) || !(options.creaseAngle > 0.0) ||
    !std::isfinite(options.creaseAngle) || options.cycles < 1 || !(options.cycleTolerance >= 0.0) ||
    !std::isfinite(options.cycleTolerance))
  {
    throw std::invalid_argument("boundary smoothing needs reach > 0, a reach cap > 0, smoothness > 0, crease angle > 0 "
                                "(all finite but the cap), cycles ≥ 1 and a finite cycle tolerance ≥ 0");
  }
  const std::size_t faces = offsets.empty() ? 0 : offsets.size() - 1;
  if (positions.rows() > std::numeric_limits<std::int32_t>::max() ||
    faces > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
  {
    throw std::invalid_argument("boundary smoothing takes at most 2^31 - 1 vertices and polygons");
  }
  if (faceLabel.size() != faces ||
    (!offsets.empty() && (offsets.front() != 0 || offsets.back() != static_cast<std::int64_t>(connectivity.size()))))
  {
    throw std::invalid_argument("the face labels (" + std::to_string(faceLabel.size()) + ") do not match the " +
      std::to_string(faces) + " polygons, or the polygon offsets do not match their corners");
  }
  for (std::size_t f = 0; f < faces; ++f)
  {
    if (offsets[f + 1] < offsets[f])
    {
      throw std::invalid_argument("the polygon offsets decrease at polygon " + std::to_string(f));
    }
  }
  for (const std::int64_t corner : connectivity)
  {
    if (corner < 0 || corner >= positions.rows())
    {
      throw std::invalid_argument("a polygon corner (" + std::to_string(corner) + ") is not one of the " +
        std::to_string(positions.rows()) + " vertices");
    }
  }
  std::int32_t labels = 0;
  for (const std::int32_t l : faceLabel)
  {
    if (l < 0)
    {
      throw std::invalid_argument("face labels must be ≥ 0, not " + std::to_string(l));
    }
    labels = std::max(labels, l + 1);
  }
  const FaceGeometry geometry = faceGeometry(offsets, connectivity, positions, parallelFor);
  double area = 0.0;
  for (const double a : geometry.area)
  {
    area += a;
  }
  if (labels < 2 || !(area > 0.0) || !std::isfinite(area))
  {
    return faceLabel;
  }
  const DualGraph graph = dualGraph(offsets, connectivity, positions, geometry, options.creaseAngle, parallelFor);
  report(0.1);
  const double reach = std::min(options.reach * std::sqrt(area), options.reachCapEdges * graph.meanEdgeLength);
  const double lambda = options.smoothness * reach;
  if (!(reach > 0.0))
  {
    return faceLabel;
  }
  // The working arrays in huge pages (LargePageAllocator.h): at 2M faces, fresh 4 KiB pages cost more than the cuts.
  const LargeVector<std::int32_t> input(faceLabel.begin(), faceLabel.end());
  const auto candidates = candidateLabels(graph, geometry, input, labels, reach, parallelFor);
  report(0.2);
  // The faces that may hold each label (their own, or a candidate): the only ones its moves can change.
  LargeVector<LargeVector<std::int32_t>> reachable(static_cast<std::size_t>(labels));
  for (std::size_t f = 0; f < faces; ++f)
  {
    reachable[input[f]].push_back(static_cast<std::int32_t>(f));
    for (const Candidate& c : candidates[f])
    {
      reachable[c.label].push_back(static_cast<std::int32_t>(f));
    }
  }
  const LargeVector<std::uint64_t> dependsOn = labelDependencies(graph, reachable);
  LargeVector<std::int32_t> label(input), trial(input);
  double current = energy(graph, candidates, input, label, lambda);
  // An expansion can only come out differently from its last run after a face near its faces changed: a label is
  // expanded again only when a later move changed a face whose neighbourhood could take or held it.
  LargeVector<char> pending(static_cast<std::size_t>(labels), 1);
  ScratchPool<std::int32_t> nodes(faces, -1); // expand's scratch, all -1 between expansions
  for (int cycle = 0; cycle < options.cycles; ++cycle)
  {
    bool lowered = false;
    const double before = current;
    // The first pass expands every label (0.2 to 0.9); later passes only the labels near a change.
    // Pass c >= 1 spans [0.9 + 0.1 (1 - 2^(1-c)), 0.9 + 0.1 (1 - 2^-c)].
    const double lo = 0.9 + 0.1 * (1.0 - std::pow(0.5, cycle - 1)), hi = 0.9 + 0.1 * (1.0 - std::pow(0.5, cycle));
    for (std::int32_t alpha = 0; alpha < labels;)
    {
      if (!pending[alpha])
      {
        ++alpha;
        continue;
      }
      // A wave: alpha and the pending labels after it whose faces lie apart from every earlier one of the wave.
      // Their moves read and write disjoint faces, so computed side by side and applied in order they are the
      // moves of the serial order.
      LargeVector<std::int32_t> wave{ alpha };
      if (!dependsOn.empty())
      {
        std::uint64_t near = dependsOn[alpha];
        for (std::int32_t next = alpha + 1; next < labels && pending[next] && !(near & (std::uint64_t{ 1 } << next));
             ++next)
        {
          wave.push_back(next);
          near |= dependsOn[next];
        }
      }
      LargeVector<LargeVector<std::int32_t>> switched(wave.size());
      if (wave.size() == 1)
      {
        auto node = nodes.acquire();
        switched[0] = expand(graph, candidates, input, label, reachable[alpha], alpha, lambda, *node, parallelFor);
      }
      else
      {
        parallelFor(wave.size(), [&](std::size_t begin, std::size_t end) {
          auto node = nodes.acquire();
          for (std::size_t w = begin; w < end; ++w)
          {
            switched[w] = expand(graph, candidates, input, label, reachable[wave[w]], wave[w], lambda, *node);
          }
        });
      }
      for (std::size_t w = 0; w < wave.size(); ++w)
      {
        const std::int32_t move = wave[w];
        report(cycle == 0 ? 0.2 + 0.7 * move / labels : lo + (hi - lo) * move / labels);
        pending[move] = 0;
        const LargeVector<std::int32_t>& changed = switched[w];
        if (changed.empty())
        {
          continue;
        }
        for (const std::int32_t f : changed)
        {
          trial[f] = move;
        }
        const double change = energyChange(graph, candidates, input, label, trial, changed, lambda);
        // make test-sanitize builds with asserts on: it checks the local change against the whole energy.
        assert(std::abs(change - (energy(graph, candidates, input, trial, lambda) - current)) <=
          1e-9 * (1.0 + std::abs(current)));
        if (!(change < -1e-12 * std::abs(current)))
        {
          for (const std::int32_t f : changed)
          {
            trial[f] = label[f];
          }
          continue;
        }
        const auto mark = [&](std::size_t g) {
          // (trial[g] is move, cleared below, or label[g].)
          pending[label[g]] = pending[input[g]] = 1;
          for (const Candidate& c : candidates[g])
          {
            pending[c.label] = 1;
          }
        };
        for (const std::int32_t f : changed)
        {
          mark(static_cast<std::size_t>(f));
          for (std::int64_t e = graph.start[f]; e < graph.start[f + 1]; ++e)
          {
            mark(static_cast<std::size_t>(graph.neighbour[e]));
          }
        }
        pending[move] = 0;
        for (const std::int32_t f : changed)
        {
          label[f] = move;
        }
        current += change;
        lowered = true;
      }
      alpha = wave.back() + 1;
    }
    if (!lowered || before - current < options.cycleTolerance * std::abs(before))
    {
      break;
    }
  }
  return std::vector<std::int32_t>(label.begin(), label.end());
}

} // namespace lps
