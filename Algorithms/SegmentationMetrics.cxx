#include "SegmentationMetrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>

namespace lps
{
namespace
{

constexpr double Infinity = std::numeric_limits<double>::infinity();
constexpr double Undefined = std::numeric_limits<double>::quiet_NaN();

void checkLabels(const std::vector<std::int32_t>& labels, std::size_t faceCount, const char* which)
{
  if (labels.size() != faceCount)
  {
    throw std::invalid_argument(std::string("segmentation metrics: the ") + which + " segmentation labels " +
      std::to_string(labels.size()) + " faces but the mesh has " + std::to_string(faceCount));
  }
  for (std::size_t f = 0; f < labels.size(); ++f)
  {
    if (labels[f] < 0)
    {
      throw std::invalid_argument(std::string("segmentation metrics: the ") + which + " segmentation gives face " +
        std::to_string(f) + " the negative label " + std::to_string(labels[f]));
    }
  }
}

/// Labels renumbered 0..k−1 (in increasing label order), so that tables can be indexed by them.
std::vector<std::int32_t> compactLabels(const std::vector<std::int32_t>& labels, std::size_t& count)
{
  std::vector<std::int32_t> distinct(labels);
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  count = distinct.size();
  std::vector<std::int32_t> compact(labels.size());
  for (std::size_t f = 0; f < labels.size(); ++f)
  {
    compact[f] =
      static_cast<std::int32_t>(std::lower_bound(distinct.begin(), distinct.end(), labels[f]) - distinct.begin());
  }
  return compact;
}

/// One non-empty cell of the contingency table: faces labelled (row, column), their count and area.
struct Cell
{
  std::int32_t row;
  std::int32_t column;
  double faces;
  double area;
};

struct Contingency
{
  std::vector<Cell> cells;
  std::vector<double> rowFaces, columnFaces, rowArea, columnArea;
};

Contingency buildContingency(
  const SegmentationMesh& mesh, const std::vector<std::int32_t>& computed, const std::vector<std::int32_t>& truth)
{
  std::size_t rows = 0;
  std::size_t columns = 0;
  const std::vector<std::int32_t> a = compactLabels(computed, rows);
  const std::vector<std::int32_t> b = compactLabels(truth, columns);
  // Sorting the faces by (row, column) groups each cell; a dense rows×columns table would be F² for the
  // one-segment-per-face baseline.
  std::vector<std::int32_t> order(mesh.faceCount);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
    [&](std::int32_t f, std::int32_t g) { return a[f] < a[g] || (a[f] == a[g] && b[f] < b[g]); });
  Contingency table;
  table.rowFaces.assign(rows, 0.0);
  table.rowArea.assign(rows, 0.0);
  table.columnFaces.assign(columns, 0.0);
  table.columnArea.assign(columns, 0.0);
  for (const std::int32_t f : order)
  {
    if (table.cells.empty() || table.cells.back().row != a[f] || table.cells.back().column != b[f])
    {
      table.cells.push_back({ a[f], b[f], 0.0, 0.0 });
    }
    table.cells.back().faces += 1.0;
    table.cells.back().area += mesh.faceAreas[f];
    table.rowFaces[a[f]] += 1.0;
    table.rowArea[a[f]] += mesh.faceAreas[f];
    table.columnFaces[b[f]] += 1.0;
    table.columnArea[b[f]] += mesh.faceAreas[f];
  }
  return table;
}

void scoreHamming(const SegmentationMesh& mesh, const Contingency& table, SegmentationScores& scores)
{
  std::vector<double> bestForRow(table.rowArea.size(), 0.0);
  std::vector<double> bestForColumn(table.columnArea.size(), 0.0);
  for (const Cell& cell : table.cells)
  {
    bestForRow[cell.row] = std::max(bestForRow[cell.row], cell.area);
    bestForColumn[cell.column] = std::max(bestForColumn[cell.column], cell.area);
  }
  // D_H(S1⇒S2) = Σ_{R2} (‖R2‖ − max overlap), summed per segment rather than as A − Σ max overlap, so that a
  // segment matched exactly contributes exactly 0 (both areas add the same faces in the same order).
  double missed = 0.0;
  for (std::size_t j = 0; j < bestForColumn.size(); ++j)
  {
    missed += table.columnArea[j] - bestForColumn[j];
  }
  double falseAlarms = 0.0;
  for (std::size_t i = 0; i < bestForRow.size(); ++i)
  {
    falseAlarms += table.rowArea[i] - bestForRow[i];
  }
  scores.hammingRm = missed / mesh.totalArea;
  scores.hammingRf = falseAlarms / mesh.totalArea;
  scores.hamming = 0.5 * (scores.hammingRm + scores.hammingRf);
}

double pairs(double n)
{
  return 0.5 * n * (n - 1.0);
}

void scoreRandIndex(const SegmentationMesh& mesh, const Contingency& table, SegmentationScores& scores)
{
  const double allPairs = pairs(static_cast<double>(mesh.faceCount));
  if (allPairs == 0.0)
  {
    scores.randIndexError = 0.0; // a single face: no pair to disagree on
    return;
  }
  // Pairs together in exactly one of the two segmentations; exact in doubles below 2^53.
  double disagreements = 0.0;
  for (const double n : table.rowFaces)
  {
    disagreements += pairs(n);
  }
  for (const double n : table.columnFaces)
  {
    disagreements += pairs(n);
  }
  for (const Cell& cell : table.cells)
  {
    disagreements -= 2.0 * pairs(cell.faces);
  }
  scores.randIndexError = disagreements / allPairs;
}

void scoreConsistency(const SegmentationMesh& mesh, const Contingency& table, SegmentationScores& scores)
{
  // Every face of cell (i, j) has E(S1,S2,f) = 1 − n_ij/r_i and E(S2,S1,f) = 1 − n_ij/c_j.
  double sum12 = 0.0;
  double sum21 = 0.0;
  double sumMin = 0.0;
  for (const Cell& cell : table.cells)
  {
    const double e12 = 1.0 - cell.faces / table.rowFaces[cell.row];
    const double e21 = 1.0 - cell.faces / table.columnFaces[cell.column];
    sum12 += cell.faces * e12;
    sum21 += cell.faces * e21;
    sumMin += cell.faces * std::min(e12, e21);
  }
  const double faces = static_cast<double>(mesh.faceCount);
  scores.globalConsistencyError = std::min(sum12, sum21) / faces;
  scores.localConsistencyError = sumMin / faces;
}

/// Marks the ends of every edge whose incident faces carry different labels.
std::vector<std::int32_t> cutVertices(const SegmentationMesh& mesh, const std::vector<std::int32_t>& labels)
{
  const std::size_t vertexCount = mesh.vertexNeighbours.rows();
  std::vector<char> onCut(vertexCount, 0);
  const std::size_t edgeCount = mesh.edgeLengths.size();
  for (std::size_t e = 0; e < edgeCount; ++e)
  {
    const std::int64_t begin = mesh.edgeFaceStart[e];
    const std::int64_t end = mesh.edgeFaceStart[e + 1];
    bool cut = false;
    for (std::int64_t k = begin + 1; k < end && !cut; ++k)
    {
      cut = labels[mesh.edgeFaces[k]] != labels[mesh.edgeFaces[begin]];
    }
    if (cut)
    {
      onCut[mesh.edgeVertices[2 * e]] = 1;
      onCut[mesh.edgeVertices[2 * e + 1]] = 1;
    }
  }
  std::vector<std::int32_t> vertices;
  for (std::size_t v = 0; v < vertexCount; ++v)
  {
    if (onCut[v])
    {
      vertices.push_back(static_cast<std::int32_t>(v));
    }
  }
  return vertices;
}

/// Shortest distance along mesh edges from every vertex to the nearest source (∞ when unreachable).
std::vector<double> distancesFrom(const SegmentationMesh& mesh, const std::vector<std::int32_t>& sources)
{
  const SparseRows& graph = mesh.vertexNeighbours;
  std::vector<double> distance(graph.rows(), Infinity);
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (const std::int32_t s : sources)
  {
    distance[s] = 0.0;
    queue.push({ 0.0, s });
  }
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v])
    {
      continue; // a stale entry: v was reached more cheaply since
    }
    for (std::int64_t k = graph.rowStart[v]; k < graph.rowStart[v + 1]; ++k)
    {
      const std::int32_t w = graph.column[k];
      const double candidate = d + graph.value[k];
      if (candidate < distance[w])
      {
        distance[w] = candidate;
        queue.push({ candidate, w });
      }
    }
  }
  return distance;
}

void scoreCutDiscrepancy(const SegmentationMesh& mesh, const std::vector<std::int32_t>& computed,
  const std::vector<std::int32_t>& truth, SegmentationScores& scores)
{
  const std::vector<std::int32_t> cut1 = cutVertices(mesh, computed);
  const std::vector<std::int32_t> cut2 = cutVertices(mesh, truth);
  if (cut1.empty() && cut2.empty())
  {
    scores.cutDiscrepancy = scores.cutDistanceComputedToTruth = scores.cutDistanceTruthToComputed = 0.0;
    return;
  }
  if (cut1.empty() || cut2.empty())
  {
    scores.cutDiscrepancy = scores.cutDistanceComputedToTruth = scores.cutDistanceTruthToComputed = Undefined;
    return;
  }
  const auto sumTo = [&](const std::vector<std::int32_t>& from, const std::vector<std::int32_t>& to, double& sum,
                       double& count) {
    const std::vector<double> distance = distancesFrom(mesh, to);
    sum = 0.0;
    count = 0.0;
    for (const std::int32_t v : from)
    {
      if (distance[v] < Infinity)
      {
        sum += distance[v];
        count += 1.0;
      }
    }
  };
  double sum12 = 0.0, count12 = 0.0, sum21 = 0.0, count21 = 0.0;
  sumTo(cut1, cut2, sum12, count12);
  sumTo(cut2, cut1, sum21, count21);
  const double radius = mesh.averageRadius;
  scores.cutDistanceComputedToTruth = count12 > 0.0 ? sum12 / count12 / radius : Undefined;
  scores.cutDistanceTruthToComputed = count21 > 0.0 ? sum21 / count21 / radius : Undefined;
  scores.cutDiscrepancy = count12 + count21 > 0.0 ? (sum12 + sum21) / (count12 + count21) / radius : Undefined;
}

} // namespace

SegmentationMesh prepareSegmentationMesh(const Points& positions, const Triangles& triangles)
{
  const std::size_t faceCount = static_cast<std::size_t>(triangles.rows());
  const std::size_t vertexCount = static_cast<std::size_t>(positions.rows());
  if (faceCount == 0)
  {
    throw std::invalid_argument("segmentation metrics: the mesh has no faces");
  }
  for (std::size_t f = 0; f < faceCount; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const std::int32_t v = triangles(static_cast<Eigen::Index>(f), c);
      if (v < 0 || static_cast<std::size_t>(v) >= vertexCount)
      {
        throw std::invalid_argument("segmentation metrics: face " + std::to_string(f) + " has the corner index " +
          std::to_string(v) + ", outside [0, " + std::to_string(vertexCount) + ")");
      }
    }
  }
  SegmentationMesh mesh;
  mesh.faceCount = faceCount;
  mesh.faceAreas.resize(faceCount);
  Eigen::RowVector3d weightedCentroid = Eigen::RowVector3d::Zero();
  for (std::size_t f = 0; f < faceCount; ++f)
  {
    const auto t = triangles.row(static_cast<Eigen::Index>(f));
    const Eigen::RowVector3d p0 = positions.row(t(0)), p1 = positions.row(t(1)), p2 = positions.row(t(2));
    mesh.faceAreas[f] = 0.5 * (p1 - p0).cross(p2 - p0).norm();
    mesh.totalArea += mesh.faceAreas[f];
    weightedCentroid += mesh.faceAreas[f] * (p0 + p1 + p2) / 3.0;
  }
  if (!(mesh.totalArea > 0.0))
  {
    throw std::invalid_argument("segmentation metrics: the mesh has zero total area");
  }
  weightedCentroid /= mesh.totalArea;
  double radiusSum = 0.0;
  for (std::size_t f = 0; f < faceCount; ++f)
  {
    const auto t = triangles.row(static_cast<Eigen::Index>(f));
    const Eigen::RowVector3d centroid = (positions.row(t(0)) + positions.row(t(1)) + positions.row(t(2))) / 3.0;
    radiusSum += mesh.faceAreas[f] * (centroid - weightedCentroid).norm();
  }
  mesh.averageRadius = radiusSum / mesh.totalArea;

  // Edges: the three sides of every face, sorted by their (smaller, larger) corner so that equal sides meet.
  struct Side
  {
    std::int32_t a, b, face;
  };
  std::vector<Side> sides;
  sides.reserve(3 * faceCount);
  for (std::size_t f = 0; f < faceCount; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const std::int32_t u = triangles(static_cast<Eigen::Index>(f), c);
      const std::int32_t w = triangles(static_cast<Eigen::Index>(f), (c + 1) % 3);
      if (u != w)
      {
        sides.push_back({ std::min(u, w), std::max(u, w), static_cast<std::int32_t>(f) });
      }
    }
  }
  std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
    return x.a < y.a || (x.a == y.a && (x.b < y.b || (x.b == y.b && x.face < y.face)));
  });
  mesh.edgeFaceStart.push_back(0);
  std::vector<std::int64_t> degree(vertexCount + 1, 0);
  for (std::size_t k = 0; k < sides.size(); ++k)
  {
    if (k == 0 || sides[k].a != sides[k - 1].a || sides[k].b != sides[k - 1].b)
    {
      if (k > 0)
      {
        mesh.edgeFaceStart.push_back(static_cast<std::int64_t>(mesh.edgeFaces.size()));
      }
      mesh.edgeVertices.push_back(sides[k].a);
      mesh.edgeVertices.push_back(sides[k].b);
      mesh.edgeLengths.push_back((positions.row(sides[k].a) - positions.row(sides[k].b)).norm());
      ++degree[sides[k].a + 1];
      ++degree[sides[k].b + 1];
    }
    mesh.edgeFaces.push_back(sides[k].face);
  }
  mesh.edgeFaceStart.push_back(static_cast<std::int64_t>(mesh.edgeFaces.size()));

  SparseRows& graph = mesh.vertexNeighbours;
  graph.rowStart.assign(degree.begin(), degree.end());
  std::partial_sum(graph.rowStart.begin(), graph.rowStart.end(), graph.rowStart.begin());
  graph.column.resize(static_cast<std::size_t>(graph.rowStart.back()));
  graph.value.resize(graph.column.size());
  std::vector<std::int64_t> next(graph.rowStart.begin(), graph.rowStart.end() - 1);
  for (std::size_t e = 0; e < mesh.edgeLengths.size(); ++e)
  {
    const std::int32_t u = mesh.edgeVertices[2 * e];
    const std::int32_t w = mesh.edgeVertices[2 * e + 1];
    graph.column[next[u]] = w;
    graph.value[next[u]++] = mesh.edgeLengths[e];
    graph.column[next[w]] = u;
    graph.value[next[w]++] = mesh.edgeLengths[e];
  }
  return mesh;
}

SegmentationScores compareSegmentations(
  const SegmentationMesh& mesh, const std::vector<std::int32_t>& computed, const std::vector<std::int32_t>& truth)
{
  checkLabels(computed, mesh.faceCount, "computed");
  checkLabels(truth, mesh.faceCount, "ground-truth");
  SegmentationScores scores;
  const Contingency table = buildContingency(mesh, computed, truth);
  scoreHamming(mesh, table, scores);
  scoreRandIndex(mesh, table, scores);
  scoreConsistency(mesh, table, scores);
  scoreCutDiscrepancy(mesh, computed, truth, scores);
  return scores;
}

SegmentationScores compareSegmentations(const Points& positions, const Triangles& triangles,
  const std::vector<std::int32_t>& computed, const std::vector<std::int32_t>& truth)
{
  return compareSegmentations(prepareSegmentationMesh(positions, triangles), computed, truth);
}

SegmentationScores evaluateSegmentation(const SegmentationMesh& mesh, const std::vector<std::int32_t>& computed,
  const std::vector<std::vector<std::int32_t>>& truths)
{
  if (truths.empty())
  {
    throw std::invalid_argument("evaluateSegmentation: no ground-truth segmentation given");
  }
  SegmentationScores mean;
  mean.cutDiscrepancy = mean.cutDistanceComputedToTruth = mean.cutDistanceTruthToComputed = 0.0;
  double cuts = 0.0, cuts12 = 0.0, cuts21 = 0.0;
  for (const std::vector<std::int32_t>& truth : truths)
  {
    const SegmentationScores s = compareSegmentations(mesh, computed, truth);
    mean.hamming += s.hamming;
    mean.hammingRm += s.hammingRm;
    mean.hammingRf += s.hammingRf;
    mean.randIndexError += s.randIndexError;
    mean.globalConsistencyError += s.globalConsistencyError;
    mean.localConsistencyError += s.localConsistencyError;
    // An undefined cut score (only one of the two cut) leaves that truth out of the cut means.
    const auto addDefined = [](double value, double& sum, double& count) {
      if (!std::isnan(value))
      {
        sum += value;
        count += 1.0;
      }
    };
    addDefined(s.cutDiscrepancy, mean.cutDiscrepancy, cuts);
    addDefined(s.cutDistanceComputedToTruth, mean.cutDistanceComputedToTruth, cuts12);
    addDefined(s.cutDistanceTruthToComputed, mean.cutDistanceTruthToComputed, cuts21);
  }
  const double n = static_cast<double>(truths.size());
  mean.hamming /= n;
  mean.hammingRm /= n;
  mean.hammingRf /= n;
  mean.randIndexError /= n;
  mean.globalConsistencyError /= n;
  mean.localConsistencyError /= n;
  mean.cutDiscrepancy = cuts > 0.0 ? mean.cutDiscrepancy / cuts : Undefined;
  mean.cutDistanceComputedToTruth = cuts12 > 0.0 ? mean.cutDistanceComputedToTruth / cuts12 : Undefined;
  mean.cutDistanceTruthToComputed = cuts21 > 0.0 ? mean.cutDistanceTruthToComputed / cuts21 : Undefined;
  return mean;
}

} // namespace lps
