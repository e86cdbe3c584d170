#include "SegmentBoundaries.h"

#include "MinimumCut.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

namespace lps
{
namespace
{

/// The faces' dual graph in compressed rows: for each face its edge-neighbours, the centroid distance to each and
/// the cost of a boundary across their common edge.
struct DualGraph
{
  std::vector<std::int64_t> start; // faces + 1
  std::vector<std::int32_t> neighbour;
  std::vector<double> distance, cut;
  double meanEdgeLength = 0.0; ///< over the mesh's distinct edges
};

struct FaceGeometry
{
  std::vector<double> area;
  std::vector<Eigen::Vector3d> centroid, normal; // unit normal (zero for a degenerate polygon)
};

FaceGeometry faceGeometry(
  const std::vector<std::int64_t>& offsets, const std::vector<std::int64_t>& connectivity, const Points& positions)
{
  const std::size_t faces = offsets.size() - 1;
  FaceGeometry g;
  g.area.resize(faces);
  g.centroid.resize(faces);
  g.normal.resize(faces);
  for (std::size_t f = 0; f < faces; ++f)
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
  return g;
}

/// Concave dihedral angle between faces f and g that share the edge a → b in f (and b → a in g when consistently
/// oriented): the angle between their normals where g rises on f's outer side, else 0.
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

DualGraph dualGraph(const std::vector<std::int64_t>& offsets, const std::vector<std::int64_t>& connectivity,
  const Points& positions, const FaceGeometry& geometry, double creaseAngle)
{
  struct Side
  {
    std::int64_t lo, hi;
    std::int32_t face;
    bool forward; // lo → hi in the face's corner order
  };
  std::vector<Side> sides;
  sides.reserve(connectivity.size());
  const std::size_t faces = offsets.size() - 1;
  for (std::size_t f = 0; f < faces; ++f)
  {
    const std::int64_t begin = offsets[f], end = offsets[f + 1];
    for (std::int64_t k = begin; k < end; ++k)
    {
      const std::int64_t a = connectivity[k], b = connectivity[k + 1 < end ? k + 1 : begin];
      if (a != b)
      {
        sides.push_back({ std::min(a, b), std::max(a, b), static_cast<std::int32_t>(f), a < b });
      }
    }
  }
  std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.face < y.face;
  });
  struct Link
  {
    std::int32_t f, g;
    double cut;
  };
  std::vector<Link> links;
  double edgeLengthSum = 0.0;
  std::size_t edges = 0;
  for (std::size_t i = 0; i < sides.size();)
  {
    std::size_t j = i;
    while (j < sides.size() && sides[j].lo == sides[i].lo && sides[j].hi == sides[i].hi)
    {
      ++j;
    }
    const double length = (positions.row(sides[i].lo) - positions.row(sides[i].hi)).norm();
    edgeLengthSum += length;
    ++edges;
    const bool manifold = j - i == 2 && sides[i].forward != sides[i + 1].forward && sides[i].face != sides[i + 1].face;
    for (std::size_t p = i; p < j; ++p)
    {
      for (std::size_t q = p + 1; q < j; ++q)
      {
        if (sides[p].face == sides[q].face)
        {
          continue;
        }
        const double angle = manifold ? concaveAngle(geometry, sides[p].face, sides[q].face) : 0.0;
        links.push_back({ sides[p].face, sides[q].face, length * std::exp(-angle / creaseAngle) });
      }
    }
    i = j;
  }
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
  std::vector<std::int64_t> at(graph.start.begin(), graph.start.end() - 1);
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

/// How deep each segment is: the largest distance from one of its faces to the nearest face of another segment
/// (Dijkstra inside the segment from its faces next to another one; infinite for a segment alone on its component).
std::vector<double> segmentDepths(const DualGraph& graph, const std::vector<std::int32_t>& label, std::int32_t labels)
{
  const std::size_t faces = label.size();
  std::vector<double> distance(faces, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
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
      if (label[g] == label[f] && d + graph.distance[e] < distance[g])
      {
        distance[g] = d + graph.distance[e];
        queue.push({ distance[g], g });
      }
    }
  }
  std::vector<double> depth(static_cast<std::size_t>(labels), 0.0);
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

/// For every face, the labels within the reach other than its own, with a_f d_f(k) / R (Dijkstra from each
/// segment's faces, stopped at R). No segment gives up faces deeper than half its depth, so none can vanish.
std::vector<std::vector<Candidate>> candidateLabels(const DualGraph& graph, const FaceGeometry& geometry,
  const std::vector<std::int32_t>& label, std::int32_t labels, double reach)
{
  const std::vector<double> depth = segmentDepths(graph, label, labels);
  const std::size_t faces = label.size();
  std::vector<std::vector<Candidate>> candidates(faces);
  std::vector<std::vector<std::int32_t>> members(static_cast<std::size_t>(labels));
  for (std::size_t f = 0; f < faces; ++f)
  {
    members[label[f]].push_back(static_cast<std::int32_t>(f));
  }
  std::vector<double> distance(faces, std::numeric_limits<double>::infinity());
  std::vector<std::int32_t> touched;
  using Item = std::pair<double, std::int32_t>;
  for (std::int32_t k = 0; k < labels; ++k)
  {
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (const std::int32_t f : members[k])
    {
      distance[f] = 0.0;
      touched.push_back(f);
      queue.push({ 0.0, f });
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
        candidates[f].push_back({ k, geometry.area[f] * d / reach });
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
  return candidates;
}

/// The data cost of face f taking label k: 0 for its input label, its candidate's cost, or -1 when out of reach.
double dataCost(const std::vector<std::vector<Candidate>>& candidates, const std::vector<std::int32_t>& input,
  std::size_t f, std::int32_t k)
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

double energy(const DualGraph& graph, const std::vector<std::vector<Candidate>>& candidates,
  const std::vector<std::int32_t>& input, const std::vector<std::int32_t>& label, double lambda)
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
double energyChange(const DualGraph& graph, const std::vector<std::vector<Candidate>>& candidates,
  const std::vector<std::int32_t>& input, const std::vector<std::int32_t>& label,
  const std::vector<std::int32_t>& trial, const std::vector<std::size_t>& changed, double lambda)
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

/// One expansion move: the faces that may take alpha take it where that lowers E most (a minimum cut).
/// Returns whether any face changed.
bool expand(const DualGraph& graph, const std::vector<std::vector<Candidate>>& candidates,
  const std::vector<std::int32_t>& input, std::vector<std::int32_t>& label, std::int32_t alpha, double lambda)
{
  const std::size_t faces = label.size();
  std::vector<std::int32_t> node(faces, -1);
  std::vector<std::int32_t> variables;
  std::vector<double> alphaCost;
  for (std::size_t f = 0; f < faces; ++f)
  {
    if (label[f] == alpha)
    {
      continue;
    }
    const double cost = dataCost(candidates, input, f, alpha);
    if (cost >= 0.0)
    {
      node[f] = static_cast<std::int32_t>(variables.size());
      variables.push_back(static_cast<std::int32_t>(f));
      alphaCost.push_back(cost);
    }
  }
  if (variables.empty())
  {
    return false;
  }
  // x = 0: keep the label (source side); x = 1: take alpha (sink side). cost0/cost1 collect the unary terms.
  const auto count = static_cast<std::int32_t>(variables.size());
  std::vector<double> cost0(variables.size()), cost1(alphaCost);
  MinimumCut cut(count);
  for (std::int32_t p = 0; p < count; ++p)
  {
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
        cut.addEdge(p, q, 2.0 * s - same);
      }
    }
  }
  for (std::int32_t p = 0; p < count; ++p)
  {
    const double difference = cost1[p] - cost0[p];
    if (difference > 0.0)
    {
      cut.addEdge(cut.source(), p, difference);
    }
    else if (difference < 0.0)
    {
      cut.addEdge(p, cut.sink(), -difference);
    }
  }
  cut.solve();
  bool changed = false;
  for (std::int32_t p = 0; p < count; ++p)
  {
    if (!cut.onSourceSide(p))
    {
      label[variables[p]] = alpha;
      changed = true;
    }
  }
  return changed;
}

} // namespace

std::vector<std::int32_t> smoothSegmentBoundaries(const std::vector<std::int64_t>& offsets,
  const std::vector<std::int64_t>& connectivity, const Points& positions, const std::vector<std::int32_t>& faceLabel,
  const BoundarySmoothingOptions& options, const ProgressCallback& progress)
{
  const auto report = [&](double fraction) {
    if (progress && !progress(fraction))
    {
      throw Cancelled();
    }
  };
  if (!(options.reach > 0.0) || !std::isfinite(options.reach) || !(options.reachCapEdges > 0.0) ||
    !(options.smoothness > 0.0) || !std::isfinite(options.smoothness) || !(options.creaseAngle > 0.0) ||
    !std::isfinite(options.creaseAngle) || options.cycles < 1)
  {
    throw std::invalid_argument("boundary smoothing needs reach > 0, a reach cap > 0, smoothness > 0, crease angle > 0 "
                                "(all finite but the cap) and cycles ≥ 1");
  }
  const std::size_t faces = offsets.empty() ? 0 : offsets.size() - 1;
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
  const FaceGeometry geometry = faceGeometry(offsets, connectivity, positions);
  double area = 0.0;
  for (const double a : geometry.area)
  {
    area += a;
  }
  if (labels < 2 || !(area > 0.0) || !std::isfinite(area))
  {
    return faceLabel;
  }
  const DualGraph graph = dualGraph(offsets, connectivity, positions, geometry, options.creaseAngle);
  report(0.1);
  const double reach = std::min(options.reach * std::sqrt(area), options.reachCapEdges * graph.meanEdgeLength);
  const double lambda = options.smoothness * reach;
  if (!(reach > 0.0))
  {
    return faceLabel;
  }
  const auto candidates = candidateLabels(graph, geometry, faceLabel, labels, reach);
  report(0.2);
  std::vector<std::int32_t> label(faceLabel);
  double current = energy(graph, candidates, faceLabel, label, lambda);
  // An expansion can only come out differently from its last run after a face near its faces changed: a label is
  // expanded again only when a later move changed a face whose neighbourhood could take or held it.
  std::vector<char> pending(static_cast<std::size_t>(labels), 1);
  for (int cycle = 0; cycle < options.cycles; ++cycle)
  {
    bool lowered = false;
    for (std::int32_t alpha = 0; alpha < labels; ++alpha)
    {
      // The first pass expands every label (0.2 to 0.9); later passes only the labels near a change.
      // Pass c >= 1 spans [0.9 + 0.1 (1 - 2^(1-c)), 0.9 + 0.1 (1 - 2^-c)].
      const double lo = 0.9 + 0.1 * (1.0 - std::pow(0.5, cycle - 1)), hi = 0.9 + 0.1 * (1.0 - std::pow(0.5, cycle));
      report(cycle == 0 ? 0.2 + 0.7 * alpha / labels : lo + (hi - lo) * alpha / labels);
      if (!pending[alpha])
      {
        continue;
      }
      pending[alpha] = 0;
      std::vector<std::int32_t> trial(label);
      if (!expand(graph, candidates, faceLabel, trial, alpha, lambda))
      {
        continue;
      }
      std::vector<std::size_t> changed;
      for (std::size_t f = 0; f < trial.size(); ++f)
      {
        if (trial[f] != label[f])
        {
          changed.push_back(f);
        }
      }
      const double change = energyChange(graph, candidates, faceLabel, label, trial, changed, lambda);
      // make test-sanitize builds with asserts on: it checks the local change against the whole energy.
      assert(std::abs(change - (energy(graph, candidates, faceLabel, trial, lambda) - current)) <=
        1e-9 * (1.0 + std::abs(current)));
      if (!(change < -1e-12 * std::abs(current)))
      {
        continue;
      }
      const auto mark = [&](std::size_t g) {
        pending[label[g]] = pending[trial[g]] = pending[faceLabel[g]] = 1;
        for (const Candidate& c : candidates[g])
        {
          pending[c.label] = 1;
        }
      };
      for (const std::size_t f : changed)
      {
        mark(f);
        for (std::int64_t e = graph.start[f]; e < graph.start[f + 1]; ++e)
        {
          mark(static_cast<std::size_t>(graph.neighbour[e]));
        }
      }
      pending[alpha] = 0;
      label.swap(trial);
      current += change;
      lowered = true;
    }
    if (!lowered)
    {
      break;
    }
  }
  return label;
}

} // namespace lps
