#include "ConnectedSegments.h"

#include "BucketSort.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>

namespace lps
{
namespace
{

std::int32_t findRoot(std::vector<std::int32_t>& parent, std::int32_t x)
{
  while (parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

/// One side of a polygon: its corners (rows), ordered by id, and the polygon's rank in key order.
struct Side
{
  std::int64_t lo, hi; ///< ids
  std::int64_t rowLo, rowHi;
  std::int32_t face; ///< rank
};

/// visit(first, earlier, later) for every pair of sides of one edge, first the edge's first side, in the order
/// (0, 1), (0, 2), (1, 2), (0, 3), ...: polygonSides puts the sides of one edge next to each other.
template<typename Visit>
void forEachSidePair(const LargeVector<Side>& sides, const Visit& visit)
{
  for (std::size_t begin = 0, end = 0; begin < sides.size(); begin = end)
  {
    for (end = begin + 1; end < sides.size() && sides[end].lo == sides[begin].lo && sides[end].hi == sides[begin].hi;
         ++end)
    {
      for (std::size_t k = begin; k < end; ++k)
      {
        visit(sides[begin], sides[k], sides[end]);
      }
    }
  }
}

void checkPolygons(IdSpan offsets, IdSpan connectivity, std::size_t vertexCount, std::size_t labels)
{
  const std::size_t faces = offsets.empty() ? 0 : offsets.size() - 1;
  if (labels != faces ||
    (!offsets.empty() && (offsets.front() != 0 || offsets.back() != static_cast<std::int64_t>(connectivity.size()))))
  {
    throw std::invalid_argument("the face labels (" + std::to_string(labels) + ") do not match the " +
      std::to_string(faces) + " polygons, or the polygon offsets do not match their corners");
  }
  for (const std::int64_t corner : connectivity)
  {
    if (corner < 0 || static_cast<std::size_t>(corner) >= vertexCount)
    {
      throw std::invalid_argument("a polygon corner (" + std::to_string(corner) + ") is not one of the " +
        std::to_string(vertexCount) + " vertices");
    }
  }
}

/// Row r's position among the distinct ids, ascending (rows of one id share it): rows bucketed by it come out in
/// id order.
LargeVector<std::int64_t> denseIdRanks(const std::vector<std::int64_t>& id)
{
  const std::size_t n = id.size();
  LargeVector<std::int64_t> rank(n);
  if (std::adjacent_find(id.begin(), id.end(), std::greater_equal<std::int64_t>()) == id.end())
  {
    std::iota(rank.begin(), rank.end(), 0); // ids ascending by row (a serial run): the rows themselves
    return rank;
  }
  LargeVector<std::int64_t> rows(n);
  std::iota(rows.begin(), rows.end(), 0);
  std::sort(rows.begin(), rows.end(), [&](std::int64_t a, std::int64_t b) { return id[a] < id[b]; });
  std::int64_t next = -1;
  for (std::size_t k = 0; k < n; ++k)
  {
    if (k == 0 || id[rows[k]] != id[rows[k - 1]])
    {
      ++next;
    }
    rank[rows[k]] = next;
  }
  return rank;
}

/// The sides of every polygon, sorted so that the sides of one edge are consecutive, in an order fixed by the ids:
/// by (lo, hi, face), bucketed by lo's id (linear), then each bucket, one vertex's few edges, sorted.
LargeVector<Side> polygonSides(
  IdSpan offsets, IdSpan connectivity, const LargeVector<std::int32_t>& rankOf, const std::vector<std::int64_t>& id)
{
  const LargeVector<std::int64_t> bucketOf = denseIdRanks(id);
  const auto forEachSide = [&](const auto& visit) {
    for (std::size_t f = 0; f + 1 < offsets.size(); ++f)
    {
      const std::int64_t begin = offsets[f], end = offsets[f + 1];
      for (std::int64_t k = begin; k < end; ++k)
      {
        std::int64_t a = connectivity[k], b = connectivity[k + 1 < end ? k + 1 : begin];
        if (a == b)
        {
          continue; // a repeated corner is no side
        }
        if (id[a] > id[b])
        {
          std::swap(a, b);
        }
        visit(Side{ id[a], id[b], a, b, rankOf[f] });
      }
    }
  };
  return bucketSorted<Side>(
    id.size(), forEachSide, [&](const Side& side) { return bucketOf[side.rowLo]; },
    [](const Side& x, const Side& y) {
      return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.face < y.face;
    });
}

/// rankOf[f]: the position of polygon f when the polygons are sorted by their sorted corner ids.
LargeVector<std::int32_t> keyRanks(IdSpan offsets, IdSpan connectivity, const std::vector<std::int64_t>& id)
{
  const std::size_t faces = offsets.empty() ? 0 : offsets.size() - 1;
  LargeVector<std::int64_t> key(connectivity.size()); // polygon f's sorted corner ids at offsets[f]..offsets[f+1]
  for (std::size_t f = 0; f < faces; ++f)
  {
    for (std::int64_t k = offsets[f]; k < offsets[f + 1]; ++k)
    {
      key[k] = id[connectivity[k]];
    }
    std::sort(key.begin() + offsets[f], key.begin() + offsets[f + 1]);
  }
  LargeVector<std::int32_t> order(faces);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::int32_t x, std::int32_t y) {
    return std::lexicographical_compare(
      key.begin() + offsets[x], key.begin() + offsets[x + 1], key.begin() + offsets[y], key.begin() + offsets[y + 1]);
  });
  LargeVector<std::int32_t> rankOf(faces);
  for (std::size_t r = 0; r < faces; ++r)
  {
    rankOf[order[r]] = static_cast<std::int32_t>(r);
  }
  return rankOf;
}

/// The edge-connected pieces of each label: pieceOf[rank], pieces numbered by their first face in rank order.
std::vector<std::int32_t> labelPieces(
  const LargeVector<Side>& sides, const std::vector<std::int32_t>& labelOfRank, std::int32_t& pieces)
{
  const std::size_t faces = labelOfRank.size();
  std::vector<std::int32_t> parent(faces);
  std::iota(parent.begin(), parent.end(), 0);
  forEachSidePair(sides, [&](const Side&, const Side& earlier, const Side& later) {
    if (labelOfRank[earlier.face] == labelOfRank[later.face])
    {
      const std::int32_t a = findRoot(parent, earlier.face), b = findRoot(parent, later.face);
      parent[std::max(a, b)] = std::min(a, b);
    }
  });
  std::vector<std::int32_t> pieceOf(faces, -1);
  pieces = 0;
  for (std::size_t f = 0; f < faces; ++f)
  {
    const std::int32_t root = findRoot(parent, static_cast<std::int32_t>(f));
    if (pieceOf[root] < 0)
    {
      pieceOf[root] = pieces++;
    }
    pieceOf[f] = pieceOf[root];
  }
  return pieceOf;
}

/// True when the faces of every label form one edge-connected piece (faces joined across a shared side, as
/// labelPieces joins them), found through each vertex's polygons: linear, no sort, and far less memory than the
/// sorted sides, for the common case where there is nothing to absorb.
bool everyLabelConnected(
  IdSpan offsets, IdSpan connectivity, std::size_t vertexCount, const std::vector<std::int32_t>& faceLabel)
{
  const std::size_t faces = faceLabel.size();
  std::vector<std::int64_t> start(vertexCount + 1, 0);
  for (const std::int64_t corner : connectivity)
  {
    ++start[static_cast<std::size_t>(corner) + 1];
  }
  for (std::size_t v = 0; v < vertexCount; ++v)
  {
    start[v + 1] += start[v];
  }
  std::vector<std::int32_t> incident(connectivity.size());
  {
    std::vector<std::int64_t> at(start.begin(), start.end() - 1);
    for (std::size_t f = 0; f < faces; ++f)
    {
      for (std::int64_t k = offsets[f]; k < offsets[f + 1]; ++k)
      {
        incident[static_cast<std::size_t>(at[static_cast<std::size_t>(connectivity[k])]++)] =
          static_cast<std::int32_t>(f);
      }
    }
  }
  const auto hasSide = [&](std::size_t g, std::int64_t a, std::int64_t b) {
    const std::int64_t begin = offsets[g], end = offsets[g + 1];
    for (std::int64_t k = begin; k < end; ++k)
    {
      const std::int64_t x = connectivity[k], y = connectivity[k + 1 < end ? k + 1 : begin];
      if ((x == a && y == b) || (x == b && y == a))
      {
        return true;
      }
    }
    return false;
  };
  std::vector<std::int32_t> parent(faces);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t f = 0; f < faces; ++f)
  {
    const std::int64_t begin = offsets[f], end = offsets[f + 1];
    for (std::int64_t k = begin; k < end; ++k)
    {
      const std::int64_t a = connectivity[k], b = connectivity[k + 1 < end ? k + 1 : begin];
      if (a == b)
      {
        continue;
      }
      // The polygons around the end with fewer: a fan's centre of high degree is then never walked per side.
      const std::size_t ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
      const std::size_t around = start[ua + 1] - start[ua] <= start[ub + 1] - start[ub] ? ua : ub;
      for (std::int64_t e = start[around]; e < start[around + 1]; ++e)
      {
        const std::size_t g = static_cast<std::size_t>(incident[static_cast<std::size_t>(e)]);
        if (g > f && faceLabel[g] == faceLabel[f] && hasSide(g, a, b))
        {
          const std::int32_t x = findRoot(parent, static_cast<std::int32_t>(f));
          const std::int32_t y = findRoot(parent, static_cast<std::int32_t>(g));
          parent[std::max(x, y)] = std::min(x, y);
        }
      }
    }
  }
  std::vector<std::int32_t> rootOfLabel;
  for (std::size_t f = 0; f < faces; ++f)
  {
    const auto label = static_cast<std::size_t>(faceLabel[f]);
    rootOfLabel.resize(std::max(rootOfLabel.size(), label + 1), -1);
    const std::int32_t root = findRoot(parent, static_cast<std::int32_t>(f));
    if (rootOfLabel[label] < 0)
    {
      rootOfLabel[label] = root;
    }
    else if (rootOfLabel[label] != root)
    {
      return false;
    }
  }
  return true;
}

std::vector<std::int64_t> rowIds(std::size_t vertexCount)
{
  std::vector<std::int64_t> id(vertexCount);
  std::iota(id.begin(), id.end(), 0);
  return id;
}

} // namespace

std::vector<std::int32_t> connectSegments(IdSpan offsets, IdSpan connectivity, const Points& positions,
  const std::vector<std::int32_t>& faceLabel, const std::vector<std::int64_t>& vertexId)
{
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  checkPolygons(offsets, connectivity, n, faceLabel.size());
  if (!vertexId.empty() && vertexId.size() != n)
  {
    throw std::invalid_argument("the vertex ids do not match the vertices");
  }
  if (std::any_of(faceLabel.begin(), faceLabel.end(), [](std::int32_t label) { return label < 0; }))
  {
    throw std::invalid_argument("a face label is negative");
  }
  if (everyLabelConnected(offsets, connectivity, n, faceLabel))
  {
    return faceLabel; // no island: the full walk below would return the labels as they are
  }
  const std::vector<std::int64_t> id = vertexId.empty() ? rowIds(n) : vertexId;
  const std::size_t faces = faceLabel.size();
  const LargeVector<std::int32_t> rankOf = keyRanks(offsets, connectivity, id);
  std::vector<std::int32_t> labelOfRank(faces);
  std::vector<double> areaOfRank(faces, 0.0);
  for (std::size_t f = 0; f < faces; ++f)
  {
    labelOfRank[rankOf[f]] = faceLabel[f];
    // Fan triangles from the corner of smallest id, so that a polygon's corners in any rotation give one area.
    const std::int64_t begin = offsets[f], corners = offsets[f + 1] - begin;
    std::int64_t start = 0;
    for (std::int64_t k = 1; k < corners; ++k)
    {
      start = id[connectivity[begin + k]] < id[connectivity[begin + start]] ? k : start;
    }
    const auto corner = [&](std::int64_t k) { return positions.row(connectivity[begin + (start + k) % corners]); };
    for (std::int64_t k = 1; k + 1 < corners; ++k)
    {
      areaOfRank[rankOf[f]] += 0.5 * (corner(k) - corner(0)).cross(corner(k + 1) - corner(0)).norm();
    }
  }
  const LargeVector<Side> sides = polygonSides(offsets, connectivity, rankOf, id);
  std::int32_t pieces = 0;
  const std::vector<std::int32_t> pieceOf = labelPieces(sides, labelOfRank, pieces);

  // The pieces: label, area, whether it is its label's largest, and the boundary length to each neighbour.
  std::vector<std::int32_t> label(pieces);
  std::vector<double> area(pieces, 0.0);
  for (std::size_t r = 0; r < faces; ++r)
  {
    label[pieceOf[r]] = labelOfRank[r];
    area[pieceOf[r]] += areaOfRank[r];
  }
  std::vector<std::map<std::int32_t, double>> boundary(pieces);
  forEachSidePair(sides, [&](const Side& first, const Side& earlier, const Side& later) {
    const std::int32_t a = pieceOf[earlier.face], b = pieceOf[later.face];
    if (a != b)
    {
      const double length = (positions.row(first.rowLo) - positions.row(first.rowHi)).norm();
      boundary[a][b] += length;
      boundary[b][a] += length;
    }
  });
  const std::int32_t labels = faces == 0 ? 0 : *std::max_element(faceLabel.begin(), faceLabel.end()) + 1;
  std::vector<std::int32_t> largest(labels, -1);
  for (std::int32_t p = 0; p < pieces; ++p) // pieces ascend by first face: equal areas keep the first
  {
    std::int32_t& best = largest[label[p]];
    if (best < 0 || area[p] > area[best])
    {
      best = p;
    }
  }
  std::vector<bool> kept(pieces, false);
  for (const std::int32_t p : largest)
  {
    if (p >= 0)
    {
      kept[p] = true;
    }
  }

  // Islands, smallest first (ties: the first piece), join their longest-boundary neighbour.
  std::vector<std::int32_t> parent(pieces);
  std::iota(parent.begin(), parent.end(), 0);
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> islands;
  for (std::int32_t p = 0; p < pieces; ++p)
  {
    if (!kept[p])
    {
      islands.push({ area[p], p });
    }
  }
  const auto join = [&](std::int32_t into, std::int32_t gone) {
    parent[gone] = into;
    area[into] += area[gone];
    kept[into] = kept[into] || kept[gone];
    boundary[into].erase(gone);
    for (const auto& [k, length] : boundary[gone])
    {
      if (k == into)
      {
        continue;
      }
      const double total = boundary[into][k] += length;
      boundary[k].erase(gone);
      boundary[k][into] = total;
    }
    boundary[gone].clear();
  };
  std::int32_t nextLabel = labels;
  while (!islands.empty())
  {
    const auto [size, p] = islands.top();
    islands.pop();
    if (parent[p] != p || kept[p] || size != area[p])
    {
      continue; // joined, or grown since (its newer entry counts)
    }
    if (boundary[p].empty())
    {
      label[p] = nextLabel++; // a whole component of the mesh: nothing to join
      kept[p] = true;
      continue;
    }
    std::int32_t into = -1;
    double longest = -1.0;
    for (const auto& [k, length] : boundary[p]) // ascending k: equal lengths keep the first piece
    {
      if (length > longest)
      {
        into = k;
        longest = length;
      }
    }
    std::vector<std::int32_t> touching; // the island's other neighbours of the label it takes: now one piece
    for (const auto& [k, length] : boundary[p])
    {
      if (k != into && label[k] == label[into])
      {
        touching.push_back(k);
      }
    }
    join(into, p);
    for (const std::int32_t k : touching)
    {
      join(into, k);
    }
    if (!kept[into])
    {
      islands.push({ area[into], into });
    }
  }
  std::vector<std::int32_t> result(faces);
  for (std::size_t f = 0; f < faces; ++f)
  {
    result[f] = label[findRoot(parent, pieceOf[rankOf[f]])];
  }
  return result;
}

int fillEmptySegments(IdSpan offsets, IdSpan connectivity, std::size_t vertexCount,
  std::vector<std::int32_t>& faceLabel, int wanted, const std::vector<std::int64_t>& vertexId)
{
  checkPolygons(offsets, connectivity, vertexCount, faceLabel.size());
  if (!vertexId.empty() && vertexId.size() != vertexCount)
  {
    throw std::invalid_argument("the vertex ids do not match the vertices");
  }
  const std::size_t faces = faceLabel.size();
  std::vector<std::int64_t> count(static_cast<std::size_t>(std::max(wanted, 0)), 0);
  for (const std::int32_t label : faceLabel)
  {
    if (label < 0)
    {
      throw std::invalid_argument("a face label is negative");
    }
    if (label < wanted)
    {
      ++count[static_cast<std::size_t>(label)];
    }
  }
  const auto emptyLabel = [&] { return std::find(count.begin(), count.end(), 0) - count.begin(); };
  const auto labelsWithFaces = [&] {
    return static_cast<std::size_t>(std::count_if(count.begin(), count.end(), [](std::int64_t c) { return c > 0; }));
  };
  const std::size_t target = std::min<std::size_t>(static_cast<std::size_t>(std::max(wanted, 0)), faces);
  if (labelsWithFaces() >= target)
  {
    return 0; // the common case costs one count
  }
  // In rank space (faces sorted by sorted corner ids) with sorted neighbour lists, every choice below is fixed by
  // the ids, not by the numbering.
  const std::vector<std::int64_t> id = vertexId.empty() ? rowIds(vertexCount) : vertexId;
  const LargeVector<std::int32_t> rankOf = keyRanks(offsets, connectivity, id);
  const LargeVector<Side> sides = polygonSides(offsets, connectivity, rankOf, id);
  std::vector<std::int32_t> faceOfRank(faces);
  for (std::size_t f = 0; f < faces; ++f)
  {
    faceOfRank[rankOf[f]] = static_cast<std::int32_t>(f);
  }
  std::vector<std::vector<std::int32_t>> neighbours(faces);
  forEachSidePair(sides, [&](const Side&, const Side& earlier, const Side& later) {
    if (earlier.face != later.face)
    {
      neighbours[earlier.face].push_back(later.face);
      neighbours[later.face].push_back(earlier.face);
    }
  });
  for (auto& list : neighbours)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  std::vector<std::int32_t> labelOfRank(faces);
  for (std::size_t f = 0; f < faces; ++f)
  {
    labelOfRank[rankOf[f]] = faceLabel[f];
  }
  std::vector<std::int64_t> hops(faces, -1), hopsB(faces, -1);
  // Hops from `from` within its label; returns the farthest face reached (ties: the smallest rank).
  const auto spread = [&](std::int32_t from, std::vector<std::int64_t>& distance, std::vector<std::int32_t>& reached) {
    const std::int32_t label = labelOfRank[from];
    reached.assign(1, from);
    distance[from] = 0;
    std::int32_t farthest = from;
    for (std::size_t head = 0; head < reached.size(); ++head)
    {
      const std::int32_t f = reached[head];
      if (distance[f] > distance[farthest] || (distance[f] == distance[farthest] && f < farthest))
      {
        farthest = f;
      }
      for (const std::int32_t g : neighbours[f])
      {
        if (distance[g] < 0 && labelOfRank[g] == label)
        {
          distance[g] = distance[f] + 1;
          reached.push_back(g);
        }
      }
    }
    return farthest;
  };
  int filled = 0;
  std::vector<std::int32_t> reached, reachedB;
  for (std::ptrdiff_t empty = emptyLabel();
       empty < static_cast<std::ptrdiff_t>(count.size()) && labelsWithFaces() < target; empty = emptyLabel())
  {
    const auto largest =
      static_cast<std::int32_t>(std::max_element(count.begin(), count.end()) - count.begin()); // ties: the first
    if (count[largest] < 2)
    {
      break;
    }
    // The label's largest edge-connected piece (ties: the one whose first face comes first): a small island of it
    // would give a sliver, or nothing to halve.
    std::int32_t pieces = 0;
    const std::vector<std::int32_t> pieceOf = labelPieces(sides, labelOfRank, pieces);
    std::vector<std::int64_t> pieceSize(static_cast<std::size_t>(pieces), 0);
    std::vector<std::int32_t> pieceFirst(static_cast<std::size_t>(pieces), -1);
    for (std::size_t r = 0; r < faces; ++r)
    {
      if (labelOfRank[r] == largest)
      {
        const auto piece = static_cast<std::size_t>(pieceOf[r]);
        ++pieceSize[piece];
        pieceFirst[piece] = pieceFirst[piece] < 0 ? static_cast<std::int32_t>(r) : pieceFirst[piece];
      }
    }
    const std::int32_t first =
      pieceFirst[static_cast<std::size_t>(std::max_element(pieceSize.begin(), pieceSize.end()) - pieceSize.begin())];
    const std::int32_t a = spread(first, hops, reached);
    for (const std::int32_t f : reached)
    {
      hops[f] = -1;
    }
    const std::int32_t b = spread(a, hops, reached);
    spread(b, hopsB, reachedB);
    std::int64_t moved = 0;
    for (const std::int32_t f : reached)
    {
      if (hopsB[f] >= 0 && hopsB[f] < hops[f])
      {
        labelOfRank[f] = static_cast<std::int32_t>(empty);
        faceLabel[faceOfRank[f]] = static_cast<std::int32_t>(empty);
        ++moved;
      }
    }
    for (const std::int32_t f : reached)
    {
      hops[f] = -1;
    }
    for (const std::int32_t f : reachedB)
    {
      hopsB[f] = -1;
    }
    if (moved == 0)
    {
      break; // one face, or faces that no hop joins: nothing to halve
    }
    count[largest] -= moved;
    count[static_cast<std::size_t>(empty)] += moved;
    ++filled;
  }
  return filled;
}

std::size_t countSegmentIslands(
  IdSpan offsets, IdSpan connectivity, std::size_t vertexCount, const std::vector<std::int32_t>& faceLabel)
{
  checkPolygons(offsets, connectivity, vertexCount, faceLabel.size());
  const std::vector<std::int64_t> id = rowIds(vertexCount);
  const LargeVector<std::int32_t> rankOf = keyRanks(offsets, connectivity, id);
  std::vector<std::int32_t> labelOfRank(faceLabel.size());
  for (std::size_t f = 0; f < faceLabel.size(); ++f)
  {
    labelOfRank[rankOf[f]] = faceLabel[f];
  }
  std::int32_t pieces = 0;
  labelPieces(polygonSides(offsets, connectivity, rankOf, id), labelOfRank, pieces);
  std::vector<std::int32_t> labels(faceLabel);
  std::sort(labels.begin(), labels.end());
  const auto distinct = std::unique(labels.begin(), labels.end()) - labels.begin();
  return static_cast<std::size_t>(pieces) - static_cast<std::size_t>(distinct);
}

std::vector<std::int32_t> majorityVertexLabels(IdSpan offsets, IdSpan connectivity,
  const std::vector<std::int32_t>& faceLabel, std::vector<std::int32_t> vertexLabel)
{
  checkPolygons(offsets, connectivity, vertexLabel.size(), faceLabel.size());
  // (vertex, label of one of its polygons), sorted, bucketed by vertex.
  using Vote = std::pair<std::int64_t, std::int32_t>;
  const LargeVector<Vote> votes = bucketSorted<Vote>(
    vertexLabel.size(),
    [&](const auto& visit) {
      for (std::size_t f = 0; f + 1 < offsets.size(); ++f)
      {
        for (std::int64_t k = offsets[f]; k < offsets[f + 1]; ++k)
        {
          visit(Vote{ connectivity[k], faceLabel[f] });
        }
      }
    },
    [](const Vote& vote) { return vote.first; }, std::less<Vote>());
  for (std::size_t begin = 0, end = 0; begin < votes.size(); begin = end)
  {
    std::int32_t best = votes[begin].second;
    std::size_t bestCount = 0;
    for (end = begin; end < votes.size() && votes[end].first == votes[begin].first;)
    {
      std::size_t run = end;
      while (run < votes.size() && votes[run] == votes[end])
      {
        ++run;
      }
      if (run - end > bestCount) // ascending labels: a tie keeps the smaller
      {
        best = votes[end].second;
        bestCount = run - end;
      }
      end = run;
    }
    vertexLabel[votes[begin].first] = best;
  }
  return vertexLabel;
}

void connectSegmentLabels(IdSpan offsets, IdSpan connectivity, const Points& positions,
  std::vector<std::int32_t>& faceLabel, std::vector<std::int32_t>& vertexLabel,
  const std::vector<std::int64_t>& vertexId)
{
  if (vertexLabel.size() != static_cast<std::size_t>(positions.rows()) ||
    std::any_of(vertexLabel.begin(), vertexLabel.end(), [](std::int32_t label) { return label < 0; }))
  {
    throw std::invalid_argument("the vertex labels do not match the vertices, or one is negative");
  }
  faceLabel = connectSegments(offsets, connectivity, positions, faceLabel, vertexId);
  vertexLabel = majorityVertexLabels(offsets, connectivity, faceLabel, vertexLabel);
  // Renumbering changes which label is the smaller at a tied vertex: vote again with the new numbers, until the
  // numbers are in order (a pass or two; bounded, and the last vote always follows the last numbering).
  for (int pass = 0; pass < 8; ++pass)
  {
    const std::int32_t labels =
      std::max(vertexLabel.empty() ? 0 : *std::max_element(vertexLabel.begin(), vertexLabel.end()) + 1,
        faceLabel.empty() ? 0 : *std::max_element(faceLabel.begin(), faceLabel.end()) + 1);
    std::vector<std::int64_t> count(labels, 0), first(labels, std::numeric_limits<std::int64_t>::max());
    for (std::size_t v = 0; v < vertexLabel.size(); ++v)
    {
      ++count[vertexLabel[v]];
      first[vertexLabel[v]] =
        std::min(first[vertexLabel[v]], vertexId.empty() ? static_cast<std::int64_t>(v) : vertexId[v]);
    }
    std::vector<std::int32_t> order(labels);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
      [&](std::int32_t x, std::int32_t y) { return count[x] != count[y] ? count[x] > count[y] : first[x] < first[y]; });
    if (std::is_sorted(order.begin(), order.end()))
    {
      break;
    }
    std::vector<std::int32_t> number(labels);
    for (std::int32_t k = 0; k < labels; ++k)
    {
      number[order[k]] = k;
    }
    for (std::int32_t& label : faceLabel)
    {
      label = number[label];
    }
    for (std::int32_t& label : vertexLabel)
    {
      label = number[label];
    }
    vertexLabel = majorityVertexLabels(offsets, connectivity, faceLabel, vertexLabel);
  }
}

} // namespace lps
