#include "DistributedSurface.h"

#include "DistributedLaplacianPyramid.h"
#include "MessageReader.h"

#include "LargePageAllocator.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace lps
{
std::array<std::int64_t, 3> positionKey(const Eigen::RowVector3d& position)
{
  std::array<std::int64_t, 3> key;
  for (int a = 0; a < 3; ++a)
  {
    const double x = position[a] == 0.0 ? 0.0 : position[a];
    std::memcpy(&key[a], &x, sizeof x);
  }
  return key;
}

int directoryOf(const std::array<std::int64_t, 3>& key, int size)
{
  return static_cast<int>(IdTripleHash()(key) % static_cast<std::uint64_t>(size));
}

std::int32_t DistributedSurface::addVertex(std::int64_t id, int owner, const double* xyz)
{
  const auto found = this->LocalOf.find(id);
  if (found != this->LocalOf.end())
  {
    return found->second;
  }
  const std::int32_t local = static_cast<std::int32_t>(this->Ids.size());
  this->LocalOf.emplace(id, local);
  this->Ids.push_back(id);
  this->Owner.push_back(owner);
  this->Coordinates.insert(this->Coordinates.end(), xyz, xyz + 3);
  this->Expanded.push_back(owner == this->Group->rank());
  return local;
}

void DistributedSurface::addTriangle(const std::array<std::int32_t, 3>& corners)
{
  // The same triangle from two processes (or as a ghost cell) is merged; its orientation is kept.
  std::array<std::int64_t, 3> key = { this->Ids[corners[0]], this->Ids[corners[1]], this->Ids[corners[2]] };
  const int first = static_cast<int>(std::min_element(key.begin(), key.end()) - key.begin());
  std::rotate(key.begin(), key.begin() + first, key.end());
  if (this->TriangleOf.emplace(key, static_cast<std::int32_t>(this->Corners.size())).second)
  {
    this->Corners.push_back(corners);
  }
}

void DistributedSurface::shareTriangles(const std::vector<std::vector<std::array<std::int32_t, 3>>>& trianglesFor)
{
  const int size = this->Group->size();
  std::vector<std::vector<std::int64_t>> ids(size);
  std::vector<std::vector<double>> xyz(size);
  for (int r = 0; r < size; ++r)
  {
    for (const auto& corners : trianglesFor[r])
    {
      for (const std::int32_t v : corners)
      {
        ids[r].push_back(this->Ids[v]);
        ids[r].push_back(this->Owner[v]);
        xyz[r].insert(xyz[r].end(), &this->Coordinates[3 * v], &this->Coordinates[3 * v] + 3);
      }
    }
  }
  const auto receivedIds = this->Group->allToAll(ids);
  const auto receivedXyz = this->Group->allToAll(xyz);
  for (int r = 0; r < size; ++r)
  {
    if (r == this->Group->rank())
    {
      continue;
    }
    // Each triangle: (id, owner) and a position per corner.
    MessageReader<std::int64_t> ids(receivedIds[r]);
    MessageReader<double> xyz(receivedXyz[r]);
    while (!ids.done())
    {
      std::array<std::int32_t, 3> corners;
      for (int c = 0; c < 3; ++c)
      {
        const std::int64_t id = ids.next();
        const int owner = static_cast<int>(ids.next());
        corners[c] = this->addVertex(id, owner, xyz.take(3));
      }
      this->addTriangle(corners);
    }
  }
}

void DistributedSurface::build(std::shared_ptr<const Communicator> communicator, const Points& positions,
  const Triangles& triangles, const std::vector<std::int64_t>* pieceIds)
{
  this->Group = std::move(communicator);
  const Communicator& group = *this->Group;
  const int size = group.size(), rank = group.rank();
  const Eigen::Index n = positions.rows();
  const bool givenIds = group.all(pieceIds != nullptr);

  // 1. A directory spread over the processes by key: each key's owner is the lowest rank that sent it, and, when
  //    the ids are generated, its id is its place in the directory after the lower directories' keys.
  std::vector<std::array<std::int64_t, 3>> keys(static_cast<std::size_t>(n));
  std::vector<std::vector<std::int64_t>> toDirectory(size);
  for (Eigen::Index k = 0; k < n; ++k)
  {
    keys[k] = givenIds ? std::array<std::int64_t, 3>{ (*pieceIds)[k], 0, 0 } : positionKey(positions.row(k));
    const int d = givenIds ? static_cast<int>((*pieceIds)[k] % size) : directoryOf(keys[k], size);
    toDirectory[d].insert(toDirectory[d].end(), keys[k].begin(), keys[k].end());
  }
  const auto asked = group.allToAll(toDirectory);
  // Keys are numbered in the order they first arrive (processes in rank order), so the lowest rank is the owner.
  std::unordered_map<std::array<std::int64_t, 3>, std::int64_t, IdTripleHash> entryOf;
  std::vector<std::pair<int, std::int64_t>> entries; // (owner, id)
  std::vector<std::vector<std::int64_t>> entryOfAsked(size);
  for (int r = 0; r < size; ++r)
  {
    entryOf.reserve(entryOf.size() + asked[r].size() / 3);
    for (std::size_t i = 0; i < asked[r].size(); i += 3)
    {
      const std::array<std::int64_t, 3> key = { asked[r][i], asked[r][i + 1], asked[r][i + 2] };
      const auto inserted = entryOf.emplace(key, static_cast<std::int64_t>(entries.size()));
      if (inserted.second)
      {
        entries.emplace_back(r, key[0]);
      }
      entryOfAsked[r].push_back(inserted.first->second);
    }
  }
  if (!givenIds)
  {
    const std::vector<double> counts = group.allGather({ static_cast<double>(entries.size()) });
    std::int64_t first = 0;
    for (int r = 0; r < rank; ++r)
    {
      first += static_cast<std::int64_t>(counts[r]);
    }
    for (std::size_t e = 0; e < entries.size(); ++e)
    {
      entries[e].second = first + static_cast<std::int64_t>(e);
    }
  }
  std::vector<std::vector<std::int64_t>> answers(size);
  for (int r = 0; r < size; ++r)
  {
    for (const std::int64_t e : entryOfAsked[r])
    {
      answers[r].push_back(entries[e].second);
      answers[r].push_back(entries[e].first);
    }
  }
  const auto answered = group.allToAll(answers);
  std::vector<std::int64_t> ids(static_cast<std::size_t>(n));
  std::vector<int> owners(static_cast<std::size_t>(n));
  std::vector<std::size_t> nextAnswer(size, 0);
  for (Eigen::Index k = 0; k < n; ++k)
  {
    const int d = givenIds ? static_cast<int>((*pieceIds)[k] % size) : directoryOf(keys[k], size);
    ids[k] = answered[d][nextAnswer[d]++];
    owners[k] = static_cast<int>(answered[d][nextAnswer[d]++]);
  }

  // 2. The local vertices, owned ones first, and this piece's triangles at owned vertices.
  this->PieceVertex.assign(static_cast<std::size_t>(n), -1);
  this->LocalOf.reserve(static_cast<std::size_t>(n) * 5 / 4);
  for (int pass = 0; pass < 2; ++pass)
  {
    for (Eigen::Index k = 0; k < n; ++k)
    {
      if ((owners[k] == rank) == (pass == 0))
      {
        this->PieceVertex[k] = this->addVertex(ids[k], owners[k], positions.row(k).data());
      }
    }
    if (pass == 0)
    {
      this->Owned = this->Ids.size();
    }
  }
  this->OwnedPieceRow.assign(this->Owned, -1);
  for (Eigen::Index k = n; k-- > 0;)
  {
    if (static_cast<std::size_t>(this->PieceVertex[k]) < this->Owned)
    {
      this->OwnedPieceRow[this->PieceVertex[k]] = k; // ends at the first copy
    }
  }
  // A triangle is kept where it has an owned corner and sent to the owners of its other corners: every process
  // then holds each triangle at its owned vertices exactly once.
  std::vector<std::vector<std::array<std::int32_t, 3>>> trianglesFor(size);
  this->TriangleOf.reserve(static_cast<std::size_t>(triangles.rows()) * 5 / 4);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    const std::array<std::int32_t, 3> corners = { this->PieceVertex[triangles(t, 0)],
      this->PieceVertex[triangles(t, 1)], this->PieceVertex[triangles(t, 2)] };
    const int owners[3] = { this->Owner[corners[0]], this->Owner[corners[1]], this->Owner[corners[2]] };
    for (int c = 0; c < 3; ++c)
    {
      const bool first = std::find(owners, owners + c, owners[c]) == owners + c; // once per process
      if (owners[c] != rank && first)
      {
        trianglesFor[owners[c]].push_back(corners);
      }
    }
    if (std::any_of(
          corners.begin(), corners.end(), [&](std::int32_t v) { return static_cast<std::size_t>(v) < this->Owned; }))
    {
      this->addTriangle(corners);
    }
  }
  this->shareTriangles(trianglesFor);
  this->TrianglesAt.assign(this->Owned, {});
  for (std::size_t t = 0; t < this->Corners.size(); ++t)
  {
    for (const std::int32_t v : this->Corners[t])
    {
      if (static_cast<std::size_t>(v) < this->Owned &&
        (this->TrianglesAt[v].empty() || this->TrianglesAt[v].back() != static_cast<std::int32_t>(t)))
      {
        this->TrianglesAt[v].push_back(static_cast<std::int32_t>(t));
      }
    }
  }
}

void DistributedSurface::addSpatialHalo(double radius)
{
  const int size = this->Group->size(), rank = this->Group->rank();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> box = { inf, inf, inf, -inf, -inf, -inf };
  for (std::size_t v = 0; v < this->Owned; ++v)
  {
    for (int a = 0; a < 3; ++a)
    {
      box[a] = std::min(box[a], this->Coordinates[3 * v + a]);
      box[3 + a] = std::max(box[3 + a], this->Coordinates[3 * v + a]);
    }
  }
  const std::vector<double> boxes = this->Group->allGather(box);
  // A little over the radius: G's ball is open (< 3σ), and a vertex sent needlessly costs only its exchange.
  const double reach2 = radius * radius * (1.0 + 1e-9);
  std::vector<std::vector<std::int64_t>> ids(size);
  std::vector<std::vector<double>> xyz(size);
  for (int r = 0; r < size; ++r)
  {
    if (r == rank || !(boxes[6 * r] <= boxes[6 * r + 3]))
    {
      continue; // itself, or a process that owns nothing
    }
    for (std::size_t v = 0; v < this->Owned; ++v)
    {
      double d2 = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        const double x = this->Coordinates[3 * v + a];
        const double gap = std::max({ boxes[6 * r + a] - x, 0.0, x - boxes[6 * r + 3 + a] });
        d2 += gap * gap;
      }
      if (d2 <= reach2)
      {
        ids[r].push_back(this->Ids[v]);
        xyz[r].insert(xyz[r].end(), &this->Coordinates[3 * v], &this->Coordinates[3 * v] + 3);
      }
    }
  }
  const auto receivedIds = this->Group->allToAll(ids);
  const auto receivedXyz = this->Group->allToAll(xyz);
  for (int r = 0; r < size; ++r)
  {
    for (std::size_t i = 0; i < receivedIds[r].size(); ++i)
    {
      if (r != rank)
      {
        this->addVertex(receivedIds[r][i], r, &receivedXyz[r][3 * i]);
      }
    }
  }
}

void DistributedSurface::growRings(int rounds)
{
  const int size = this->Group->size();
  for (int round = 0; round < rounds; ++round)
  {
    // Ask the owners of the corners not yet expanded for every triangle at them.
    std::vector<std::vector<std::int64_t>> wanted(size);
    for (const auto& corners : this->Corners)
    {
      for (const std::int32_t v : corners)
      {
        if (!this->Expanded[v])
        {
          this->Expanded[v] = true;
          wanted[this->Owner[v]].push_back(this->Ids[v]);
        }
      }
    }
    const auto asked = this->Group->allToAll(wanted);
    std::vector<std::vector<std::array<std::int32_t, 3>>> trianglesFor(size);
    for (int r = 0; r < size; ++r)
    {
      std::vector<std::int32_t> chosen;
      for (const std::int64_t id : asked[r])
      {
        const std::int32_t v = this->LocalOf.at(id);
        chosen.insert(chosen.end(), this->TrianglesAt[v].begin(), this->TrianglesAt[v].end());
      }
      std::sort(chosen.begin(), chosen.end());
      chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
      for (const std::int32_t t : chosen)
      {
        trianglesFor[r].push_back(this->Corners[t]);
      }
    }
    this->shareTriangles(trianglesFor);
  }
}

void DistributedSurface::finishHalo()
{
  const int size = this->Group->size();
  this->HaloRows.assign(size, {});
  std::vector<std::vector<std::int64_t>> wanted(size);
  for (std::size_t v = this->Owned; v < this->Ids.size(); ++v)
  {
    this->HaloRows[this->Owner[v]].push_back(static_cast<std::int32_t>(v));
    wanted[this->Owner[v]].push_back(this->Ids[v]);
  }
  const auto asked = this->Group->allToAll(wanted);
  this->SendRows.assign(size, {});
  for (int r = 0; r < size; ++r)
  {
    for (const std::int64_t id : asked[r])
    {
      this->SendRows[r].push_back(this->LocalOf.at(id));
    }
  }
}

void DistributedSurface::exchange(double* rows, int components) const
{
  this->fetchHalo(rows, nullptr, components, rows + this->Owned * components);
}

void DistributedSurface::fetchHalo(
  const double* rows, const std::int64_t* rowOf, int components, double* haloRows) const
{
  const int size = this->Group->size();
  std::vector<std::vector<double>> outgoing(size);
  for (int r = 0; r < size; ++r)
  {
    outgoing[r].reserve(this->SendRows[r].size() * components);
    for (const std::int32_t v : this->SendRows[r])
    {
      const double* row = rows + static_cast<std::size_t>(rowOf ? rowOf[v] : v) * components;
      outgoing[r].insert(outgoing[r].end(), row, row + components);
    }
  }
  const auto incoming = this->Group->allToAll(outgoing);
  for (int r = 0; r < size; ++r)
  {
    for (std::size_t i = 0; i < this->HaloRows[r].size(); ++i)
    {
      std::copy_n(incoming[r].data() + i * components, components,
        haloRows + (static_cast<std::size_t>(this->HaloRows[r][i]) - this->Owned) * components);
    }
  }
}

void DistributedSurface::completePiece(double* pieceRows, int components) const
{
  LargeVector<double> halo((this->Ids.size() - this->Owned) * components);
  this->fetchHalo(pieceRows, this->OwnedPieceRow.data(), components, halo.data());
  for (std::size_t k = 0; k < this->PieceVertex.size(); ++k)
  {
    const std::size_t v = static_cast<std::size_t>(this->PieceVertex[k]);
    if (v < this->Owned && static_cast<std::size_t>(this->OwnedPieceRow[v]) == k)
    {
      continue; // computed here
    }
    const double* row = v < this->Owned ? pieceRows + static_cast<std::size_t>(this->OwnedPieceRow[v]) * components
                                        : halo.data() + (v - this->Owned) * components;
    std::copy_n(row, components, pieceRows + k * components);
  }
}

void DistributedSurface::toLocalRows(const double* pieceRows, int components, double* rows) const
{
  const std::size_t width = static_cast<std::size_t>(components);
  for (std::size_t k = 0; k < this->PieceVertex.size(); ++k)
  {
    const std::size_t v = static_cast<std::size_t>(this->PieceVertex[k]);
    if (v < this->Owned)
    {
      std::copy_n(pieceRows + k * width, width, rows + v * width);
    }
  }
  this->exchange(rows, components);
}

OwnedMeasures DistributedSurface::globalMeasures() const
{
  OwnedMeasures global = ownedMeasures(this->positions(), this->triangles(), this->Ids, this->Owned);
  global.edgeLengthSum = this->Group->sum(global.edgeLengthSum);
  global.edgeCount = this->Group->sum(global.edgeCount);
  global.area = this->Group->sum(global.area);
  return global;
}

double DistributedSurface::meanEdgeLength() const
{
  const OwnedMeasures global = this->globalMeasures();
  return global.edgeLengthSum / std::max<double>(1.0, static_cast<double>(global.edgeCount));
}

Points DistributedSurface::positions() const
{
  Points p(static_cast<Eigen::Index>(this->Ids.size()), 3);
  std::copy(this->Coordinates.begin(), this->Coordinates.end(), p.data());
  return p;
}

Triangles DistributedSurface::triangles() const
{
  Triangles t(static_cast<Eigen::Index>(this->Corners.size()), 3);
  for (std::size_t i = 0; i < this->Corners.size(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      t(static_cast<Eigen::Index>(i), c) = this->Corners[i][c];
    }
  }
  return t;
}

} // namespace lps
