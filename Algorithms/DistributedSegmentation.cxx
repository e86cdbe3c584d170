#include "DistributedSegmentation.h"

#include "MessageReader.h"

#include <algorithm>
#include <map>
#include <unordered_map>

namespace lps
{

std::vector<std::int32_t> mergeDistributedSegments(
  const Communicator& group, const PieceSegmentation& piece, const SegmentationOptions& options, int& segments)
{
  // To process 0: the segments (key, first vertex; members, level sum), then the edges (a, b; strength, length,
  // concavity).
  const int size = group.size();
  std::vector<std::vector<std::int64_t>> ids(size);
  std::vector<std::vector<double>> values(size);
  ids[0] = { static_cast<std::int64_t>(piece.keys.size()), static_cast<std::int64_t>(piece.graph.edges.size()) };
  for (std::size_t k = 0; k < piece.keys.size(); ++k)
  {
    ids[0].insert(ids[0].end(), { piece.keys[k], piece.graph.first[k] });
    values[0].insert(values[0].end(), { piece.graph.members[k], piece.graph.levelSum[k] });
  }
  for (const SegmentEdge& edge : piece.graph.edges)
  {
    ids[0].insert(ids[0].end(), { edge.a, edge.b });
    values[0].insert(values[0].end(), { edge.strength, edge.length, edge.concavity });
  }
  const auto gatheredIds = group.allToAll(ids);
  const auto gatheredValues = group.allToAll(values);

  std::vector<std::vector<std::int64_t>> answers(size);
  if (group.rank() == 0)
  {
    std::vector<PieceSegmentation> parts(size);
    for (int r = 0; r < size; ++r)
    {
      MessageReader<std::int64_t> in(gatheredIds[r]);
      MessageReader<double> x(gatheredValues[r]);
      const std::size_t keys = in.nextSize(), edges = in.nextSize();
      for (std::size_t k = 0; k < keys; ++k)
      {
        parts[r].keys.push_back(in.next());
        parts[r].graph.first.push_back(in.next());
        parts[r].graph.members.push_back(x.next());
        parts[r].graph.levelSum.push_back(x.next());
      }
      for (std::size_t e = 0; e < edges; ++e)
      {
        SegmentEdge edge;
        edge.a = static_cast<std::int32_t>(in.next());
        edge.b = static_cast<std::int32_t>(in.next());
        edge.strength = x.next();
        edge.length = x.next();
        edge.concavity = x.next();
        parts[r].graph.edges.push_back(edge);
      }
    }
    std::vector<std::int64_t> keys;
    const SegmentGraph graph = combineSegmentGraphs(parts, keys);
    int merged = 0;
    const std::vector<std::int32_t> final = mergeSegments(graph, options, merged);
    std::vector<std::int64_t> answer{ merged };
    for (std::size_t k = 0; k < keys.size(); ++k)
    {
      answer.insert(answer.end(), { keys[k], final[k] });
    }
    answers.assign(size, answer);
  }
  const std::vector<std::int64_t> fromRoot = group.allToAll(answers)[0];
  MessageReader<std::int64_t> answer(fromRoot);
  segments = static_cast<int>(answer.next());
  std::unordered_map<std::int64_t, std::int32_t> finalOf;
  while (!answer.done())
  {
    const std::int64_t key = answer.next();
    finalOf.emplace(key, static_cast<std::int32_t>(answer.next()));
  }
  std::vector<std::int32_t> labels(piece.keyOf.size());
  for (std::size_t v = 0; v < labels.size(); ++v)
  {
    labels[v] = finalOf.at(piece.keyOf[v]);
  }
  return labels;
}

namespace
{
/// On process 0: the whole mesh from every process's message (polygons, then points), and where each process's
/// polygons and points are in it.
struct GatheredPolygons
{
  std::vector<std::int64_t> ids; ///< the vertices' global ids, ascending
  Points positions;
  std::vector<std::int32_t> vertexLabel;
  std::vector<std::int64_t> offsets{ 0 }, corners;
  std::vector<std::int32_t> faceLabel;
  std::vector<std::vector<std::int64_t>> facesOf, rowsOf; ///< process → its polygons' and points' places

  GatheredPolygons(
    const std::vector<std::vector<std::int64_t>>& gatheredIds, const std::vector<std::vector<double>>& gatheredXyz)
  {
    const std::size_t size = gatheredIds.size();
    for (std::size_t r = 0; r < size; ++r)
    {
      MessageReader<std::int64_t> in(gatheredIds[r]);
      const std::size_t faces = in.nextSize(), points = in.nextSize();
      for (std::size_t f = 0; f < faces; ++f)
      {
        in.take(in.nextSize() + 1);
      }
      for (std::size_t k = 0; k < points; ++k)
      {
        this->ids.push_back(in.next());
        in.next();
      }
    }
    std::sort(this->ids.begin(), this->ids.end());
    this->ids.erase(std::unique(this->ids.begin(), this->ids.end()), this->ids.end());
    const auto row = [this](std::int64_t id) {
      return std::lower_bound(this->ids.begin(), this->ids.end(), id) - this->ids.begin();
    };
    this->positions.resize(static_cast<Eigen::Index>(this->ids.size()), 3);
    this->vertexLabel.assign(this->ids.size(), 0);
    this->facesOf.resize(size);
    this->rowsOf.resize(size);
    std::map<std::vector<std::int64_t>, std::int64_t> faceOf; // sorted corner ids → polygon
    for (std::size_t r = 0; r < size; ++r)
    {
      MessageReader<std::int64_t> in(gatheredIds[r]);
      MessageReader<double> xyz(gatheredXyz[r]);
      const std::size_t faces = in.nextSize(), points = in.nextSize();
      for (std::size_t f = 0; f < faces; ++f)
      {
        const std::size_t count = in.nextSize();
        const std::int64_t* cornerIds = in.take(count);
        const std::int32_t label = static_cast<std::int32_t>(in.next());
        std::vector<std::int64_t> key(cornerIds, cornerIds + count);
        std::sort(key.begin(), key.end());
        const auto [it, inserted] = faceOf.emplace(key, static_cast<std::int64_t>(this->faceLabel.size()));
        if (inserted)
        {
          for (std::size_t k = 0; k < count; ++k)
          {
            this->corners.push_back(row(cornerIds[k]));
          }
          this->offsets.push_back(static_cast<std::int64_t>(this->corners.size()));
          this->faceLabel.push_back(label);
        }
        this->facesOf[r].push_back(it->second);
      }
      for (std::size_t k = 0; k < points; ++k)
      {
        const auto v = row(in.next());
        this->rowsOf[r].push_back(v);
        this->vertexLabel[v] = static_cast<std::int32_t>(in.next());
        this->positions.row(v) = Eigen::Map<const Eigen::RowVector3d>(xyz.take(3));
      }
    }
  }
};
} // namespace

std::vector<std::int32_t> finishDistributedSegments(const Communicator& group, const SegmentFinishing& finishing,
  const std::vector<std::int64_t>& pointIds, const Points& positions, IdSpan offsets, IdSpan corners,
  const std::vector<std::int32_t>& faceLabel, std::vector<std::int32_t>& vertexLabel, int& filled)
{
  // To process 0: the polygon and point counts, each polygon (corner count, corner ids, label), each point (id,
  // label); the points' positions beside them.
  const int size = group.size();
  std::vector<std::vector<std::int64_t>> ids(size);
  std::vector<std::vector<double>> xyz(size);
  ids[0] = { static_cast<std::int64_t>(faceLabel.size()), static_cast<std::int64_t>(pointIds.size()) };
  for (std::size_t f = 0; f < faceLabel.size(); ++f)
  {
    ids[0].push_back(offsets[f + 1] - offsets[f]);
    for (std::int64_t k = offsets[f]; k < offsets[f + 1]; ++k)
    {
      ids[0].push_back(pointIds[corners[k]]);
    }
    ids[0].push_back(faceLabel[f]);
  }
  for (std::size_t k = 0; k < pointIds.size(); ++k)
  {
    ids[0].insert(ids[0].end(), { pointIds[k], vertexLabel[k] });
    const auto p = positions.row(static_cast<Eigen::Index>(k));
    xyz[0].insert(xyz[0].end(), { p[0], p[1], p[2] });
  }
  const auto gatheredIds = group.allToAll(ids);
  const auto gatheredXyz = group.allToAll(xyz);

  filled = 0;
  std::vector<std::vector<std::int64_t>> answers(size);
  if (group.rank() == 0)
  {
    GatheredPolygons whole(gatheredIds, gatheredXyz);
    SegmentFinishing quiet = finishing;
    quiet.progress = {};
    filled = finishSegmentLabels(
      quiet, whole.offsets, whole.corners, whole.positions, whole.faceLabel, whole.vertexLabel, whole.ids);
    for (int r = 0; r < size; ++r)
    {
      for (const std::int64_t f : whole.facesOf[r])
      {
        answers[r].push_back(whole.faceLabel[f]);
      }
      for (const std::int64_t v : whole.rowsOf[r])
      {
        answers[r].push_back(whole.vertexLabel[v]);
      }
    }
  }
  const std::vector<std::int64_t> answer = group.allToAll(answers)[0];
  std::vector<std::int32_t> polygonLabels(answer.begin(), answer.begin() + faceLabel.size());
  std::copy(answer.begin() + faceLabel.size(), answer.end(), vertexLabel.begin());
  return polygonLabels;
}

} // namespace lps
