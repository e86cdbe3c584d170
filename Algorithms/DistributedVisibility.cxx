#include "DistributedVisibility.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace lps
{
namespace
{
/// Per-process values summed in rank order: the same number on every process, whatever MPI's reduction order.
std::vector<double> sumOverProcesses(const Communicator& group, const std::vector<double>& mine)
{
  const std::vector<double> all = group.allGather(mine);
  std::vector<double> total(mine.size(), 0.0);
  for (int r = 0; r < group.size(); ++r)
  {
    for (std::size_t i = 0; i < mine.size(); ++i)
    {
      total[i] += all[r * mine.size() + i];
    }
  }
  return total;
}
} // namespace

std::array<double, 6> wholeMeshBox(const DistributedSurface& surface)
{
  const Points positions = surface.positions();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> box = { inf, inf, inf, -inf, -inf, -inf };
  for (Eigen::Index v = 0; v < static_cast<Eigen::Index>(surface.ownedCount()); ++v)
  {
    for (int a = 0; a < 3; ++a)
    {
      box[a] = std::min(box[a], positions(v, a));
      box[3 + a] = std::max(box[3 + a], positions(v, a));
    }
  }
  const std::vector<double> boxes = surface.group().allGather(box);
  std::array<double, 6> whole = { inf, inf, inf, -inf, -inf, -inf };
  for (std::size_t r = 0; 6 * r < boxes.size(); ++r)
  {
    for (int a = 0; a < 3; ++a)
    {
      whole[a] = std::min(whole[a], boxes[6 * r + a]);
      whole[3 + a] = std::max(whole[3 + a], boxes[6 * r + 3 + a]);
    }
  }
  return whole;
}

CameraModel distributedCameraModel(
  const DistributedSurface& surface, double viewAngleDegrees, const Eigen::Vector3d& referenceUp)
{
  const Communicator& group = surface.group();
  const Points positions = surface.positions();
  const Eigen::Index owned = static_cast<Eigen::Index>(surface.ownedCount());
  const std::array<double, 6> box = wholeMeshBox(surface);
  Points corners(2, 3); // cameraModelOf of the box's two corners has the serial centre and radius
  corners << box[0], box[1], box[2], box[3], box[4], box[5];
  CameraModel model = cameraModelOf(corners, viewAngleDegrees, referenceUp);

  std::vector<double> moments(4, 0.0); // count, Σx
  for (Eigen::Index v = 0; v < owned; ++v)
  {
    moments[0] += 1.0;
    for (int a = 0; a < 3; ++a)
    {
      moments[1 + a] += positions(v, a);
    }
  }

  const std::vector<double> total = sumOverProcesses(group, moments);
  const Eigen::Vector3d mean = Eigen::Vector3d(total[1], total[2], total[3]) / total[0];
  std::vector<double> scatter(6, 0.0); // the upper triangle of Σ (x − mean)(x − mean)ᵀ
  for (Eigen::Index v = 0; v < owned; ++v)
  {
    const Eigen::Vector3d x = positions.row(v).transpose() - mean;
    int k = 0;
    for (int a = 0; a < 3; ++a)
    {
      for (int b = a; b < 3; ++b)
      {
        scatter[k++] += x[a] * x[b];
      }
    }
  }
  const std::vector<double> summed = sumOverProcesses(group, scatter);
  Eigen::Matrix3d covariance;
  int k = 0;
  for (int a = 0; a < 3; ++a)
  {
    for (int b = a; b < 3; ++b)
    {
      covariance(a, b) = covariance(b, a) = summed[k++];
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  model.principalAxes = eigen.eigenvectors();
  return model;
}

Eigen::Vector3d distributedAutomaticUp(const DistributedSurface& surface)
{
  const Communicator& group = surface.group();
  const std::array<double, 6> box = wholeMeshBox(surface);
  const Eigen::Vector3d lo(box[0], box[1], box[2]), hi(box[3], box[4], box[5]);
  const Points positions = surface.positions();
  const BottomSupport mine = bottomSupport(positions.topRows(static_cast<Eigen::Index>(surface.ownedCount())), lo, hi);
  const std::vector<double> all =
    group.allGather(std::vector<double>(&mine.rectangle[0][0], &mine.rectangle[0][0] + 8));
  BottomSupport whole;
  for (int r = 0; r < group.size(); ++r)
  {
    BottomSupport theirs;
    std::copy(all.begin() + 8 * r, all.begin() + 8 * (r + 1), &theirs.rectangle[0][0]);
    whole = combined(whole, theirs);
  }
  return automaticUp(whole, lo, hi);
}

double sumViewScore(const Communicator& group, double ownedScore, bool stopAsked)
{
  const std::vector<double> parts = group.allGather({ ownedScore, stopAsked ? 1.0 : 0.0 });
  double total = 0.0;
  bool stop = false;
  for (int r = 0; r < group.size(); ++r)
  {
    total += parts[2 * r];
    stop = stop || parts[2 * r + 1] != 0.0;
  }
  if (stop)
  {
    throw Cancelled();
  }
  return total;
}

std::vector<double> distributedRankSum(const Communicator& group, const double* ownedValues, std::size_t owned, int m)
{
  if (m < 1)
  {
    throw std::invalid_argument("rank sum needs at least one column");
  }
  std::vector<double> sum(owned, 0.0), column(owned), all;
  std::vector<std::pair<double, std::size_t>> mine(owned); // (value, owned vertex), sorted by value
  for (int i = 0; i < m; ++i)
  {
    for (std::size_t v = 0; v < owned; ++v)
    {
      column[v] = ownedValues[v * static_cast<std::size_t>(m) + i];
      mine[v] = { column[v], v };
    }
    std::sort(mine.begin(), mine.end());
    if (group.size() == 1)
    {
      for (std::size_t k = 0; k < owned; ++k)
      {
        column[k] = mine[k].first; // the whole column, sorted
      }
      all.swap(column);
    }
    else
    {
      all = group.allGatherVariable(column);
      std::sort(all.begin(), all.end());
    }
    // The serial sort's tie group of a value is [begin, end) of the sorted column; its members share the mean of
    // their ranks. Both lists ascend, so one walk finds every group.
    std::size_t begin = 0;
    for (std::size_t k = 0; k < owned;)
    {
      const double value = mine[k].first;
      while (all[begin] < value)
      {
        ++begin;
      }
      std::size_t end = begin;
      while (end < all.size() && all[end] == value)
      {
        ++end;
      }
      const double mean = 0.5 * static_cast<double>(begin + end - 1);
      for (; k < owned && mine[k].first == value; ++k)
      {
        sum[mine[k].second] += mean;
      }
      begin = end;
    }
    column.resize(owned);
  }
  return sum;
}

std::vector<HeavyVertex> wholeMeshHeaviestVertices(
  const DistributedSurface& surface, const std::vector<double>& ownedF, std::size_t count)
{
  const std::size_t owned = surface.ownedCount();
  const std::vector<std::int64_t> ownedIds(surface.globalIds().begin(), surface.globalIds().begin() + owned);
  const Points positions = surface.positions();
  // Every process sends `count` records (id −1: none), so that one fixed-size gather carries them.
  constexpr std::size_t Fields = 5;
  std::vector<double> packed(Fields * count, -1.0);
  const std::vector<std::int32_t> mine = heaviestVertices(ownedF, count, ownedIds);
  for (std::size_t i = 0; i < mine.size(); ++i)
  {
    const std::int32_t v = mine[i];
    const double record[Fields] = { ownedF[v], static_cast<double>(ownedIds[v]), positions(v, 0), positions(v, 1),
      positions(v, 2) };
    std::copy(record, record + Fields, packed.begin() + static_cast<std::ptrdiff_t>(Fields * i));
  }
  const std::vector<double> gathered = surface.group().allGather(packed);
  std::vector<HeavyVertex> candidates;
  std::vector<double> values;
  std::vector<std::int64_t> ids;
  for (std::size_t i = 0; i < gathered.size(); i += Fields)
  {
    if (gathered[i + 1] >= 0.0)
    {
      candidates.push_back({ gathered[i], static_cast<std::int64_t>(gathered[i + 1]),
        Eigen::Vector3d(gathered[i + 2], gathered[i + 3], gathered[i + 4]) });
      values.push_back(candidates.back().value);
      ids.push_back(candidates.back().id);
    }
  }
  std::vector<HeavyVertex> heaviest;
  for (const std::int32_t c : heaviestVertices(values, count, ids))
  {
    heaviest.push_back(candidates[static_cast<std::size_t>(c)]);
  }
  return heaviest;
}

std::vector<Eigen::Vector3d> distributedHeavyVertexSeeds(const DistributedSurface& surface,
  const RayVisibility& localRays, const CameraModel& model, const std::vector<double>& ownedF, std::size_t heavyCount,
  std::size_t count, const ParallelFor& parallel)
{
  if (count == 0)
  {
    return {};
  }
  std::unordered_map<std::int64_t, std::int32_t> localOf;
  for (std::size_t v = 0; v < surface.vertexCount(); ++v)
  {
    localOf.emplace(surface.globalIds()[v], static_cast<std::int32_t>(v));
  }
  std::vector<SeedTarget> targets;
  for (const HeavyVertex& heavy : wholeMeshHeaviestVertices(surface, ownedF, heavyCount))
  {
    const auto found = localOf.find(heavy.id);
    const std::int32_t local = found == localOf.end() ? -1 : found->second;
    // The owner holds all of a vertex's triangles, so it alone knows that there are none.
    const bool ownedHere = local >= 0 && static_cast<std::size_t>(local) < surface.ownedCount();
    targets.push_back({ heavy.value, heavy.position, local, ownedHere && !localRays.onSurface(local) });
  }
  const std::vector<Eigen::Vector3d> dense = icosahedronDirections(4);
  std::vector<unsigned char> blocked = blockedSeedRays(localRays, model, dense, targets, parallel);
  surface.group().maximumInPlace(blocked);
  return seedsFromBlockedRays(dense, targets, blocked, count);
}

std::vector<unsigned char> lostPixels(const Communicator& group, const std::vector<float>& depth)
{
  std::vector<float> nearest = depth;
  group.minimumInPlace(nearest);
  std::vector<unsigned char> lost(depth.size());
  for (std::size_t p = 0; p < depth.size(); ++p)
  {
    lost[p] = depth[p] != nearest[p] ? 1 : 0;
  }
  return lost;
}

void CoincidentCopies::build(const DistributedSurface& surface)
{
  const Communicator& group = surface.group();
  this->Group = &group;
  const int size = group.size();
  const Points positions = surface.positions();
  std::vector<std::vector<std::int64_t>> keys(size);
  std::vector<std::vector<std::int32_t>> sent(size);
  for (std::size_t v = 0; v < surface.ownedCount(); ++v)
  {
    const Eigen::Index row = static_cast<Eigen::Index>(v);
    const std::array<std::int64_t, 3> key = positionKey(positions.row(row));
    const int directory = directoryOf(key, size);
    keys[directory].insert(keys[directory].end(), key.begin(), key.end());
    sent[directory].push_back(static_cast<std::int32_t>(v));
  }
  const auto asked = group.allToAll(keys);
  // As directory: number the positions and note which processes own a copy of each.
  std::unordered_map<std::array<std::int64_t, 3>, std::int32_t, IdTripleHash> positionOf;
  std::vector<int> firstOwner, shared; // per position: the first process seen, whether another one follows
  std::vector<std::vector<std::int32_t>> entryPosition(size);
  for (int r = 0; r < size; ++r)
  {
    for (std::size_t i = 0; i < asked[r].size(); i += 3)
    {
      const std::array<std::int64_t, 3> key = { asked[r][i], asked[r][i + 1], asked[r][i + 2] };
      const auto inserted = positionOf.emplace(key, static_cast<std::int32_t>(firstOwner.size()));
      if (inserted.second)
      {
        firstOwner.push_back(r);
        shared.push_back(0);
      }
      const std::int32_t p = inserted.first->second;
      shared[p] = shared[p] || firstOwner[p] != r;
      entryPosition[r].push_back(p);
    }
  }
  // Keep only the shared positions, renumbered; tell each process which of its entries are shared.
  std::vector<std::int32_t> renumbered(shared.size(), -1);
  this->Positions = 0;
  for (std::size_t p = 0; p < shared.size(); ++p)
  {
    renumbered[p] = shared[p] ? static_cast<std::int32_t>(this->Positions++) : -1;
  }
  std::vector<std::vector<std::int64_t>> verdicts(size);
  this->PositionOf.assign(size, {});
  for (int r = 0; r < size; ++r)
  {
    for (const std::int32_t p : entryPosition[r])
    {
      verdicts[r].push_back(renumbered[p] >= 0 ? 1 : 0);
      if (renumbered[p] >= 0)
      {
        this->PositionOf[r].push_back(renumbered[p]);
      }
    }
  }
  const auto answered = group.allToAll(verdicts);
  this->Shared.assign(size, {});
  bool mine = false;
  for (int d = 0; d < size; ++d)
  {
    for (std::size_t i = 0; i < answered[d].size(); ++i)
    {
      if (answered[d][i])
      {
        this->Shared[d].push_back(sent[d][i]);
        mine = true;
      }
    }
  }
  this->Any = !group.all(!mine);
}

void CoincidentCopies::combine(std::vector<unsigned char>& visible) const
{
  if (!this->Any)
  {
    return;
  }
  const int size = this->Group->size();
  std::vector<std::vector<std::int64_t>> mine(size);
  for (int d = 0; d < size; ++d)
  {
    for (const std::int32_t v : this->Shared[d])
    {
      mine[d].push_back(visible[static_cast<std::size_t>(v)]);
    }
  }
  const auto asked = this->Group->allToAll(mine);
  std::vector<unsigned char> seen(this->Positions, 0);
  for (int r = 0; r < size; ++r)
  {
    for (std::size_t i = 0; i < asked[r].size(); ++i)
    {
      seen[static_cast<std::size_t>(this->PositionOf[r][i])] |= asked[r][i] ? 1 : 0;
    }
  }
  std::vector<std::vector<std::int64_t>> answers(size);
  for (int r = 0; r < size; ++r)
  {
    for (const std::int32_t p : this->PositionOf[r])
    {
      answers[r].push_back(seen[static_cast<std::size_t>(p)]);
    }
  }
  const auto answered = this->Group->allToAll(answers);
  for (int d = 0; d < size; ++d)
  {
    for (std::size_t i = 0; i < this->Shared[d].size(); ++i)
    {
      visible[static_cast<std::size_t>(this->Shared[d][i])] = answered[d][i] ? 1 : 0;
    }
  }
}

DistributedRayCast::DistributedRayCast(const DistributedSurface& surface, const RayVisibility& localRays)
  : Rays(localRays)
  , Group(surface.group())
  , Owned(surface.ownedCount())
{
  const Communicator& group = surface.group();
  const Points positions = surface.positions();
  const std::vector<std::int64_t>& ids = surface.globalIds();
  std::vector<double> mine; // id, x, y, z of each owned vertex
  mine.reserve(4 * this->Owned);
  for (std::size_t v = 0; v < this->Owned; ++v)
  {
    const Eigen::Index row = static_cast<Eigen::Index>(v);
    mine.insert(mine.end(), { static_cast<double>(ids[v]), positions(row, 0), positions(row, 1), positions(row, 2) });
  }
  const std::vector<std::vector<double>> all = group.allToAll(std::vector<std::vector<double>>(group.size(), mine));
  std::unordered_map<std::int64_t, std::int32_t> localOf;
  for (std::size_t v = 0; v < surface.vertexCount(); ++v)
  {
    localOf.emplace(ids[v], static_cast<std::int32_t>(v));
  }
  for (int r = 0; r < group.size(); ++r)
  {
    if (r == group.rank())
    {
      this->FirstOwned = this->Targets.size();
    }
    for (std::size_t i = 0; i + 3 < all[r].size(); i += 4)
    {
      const auto found = localOf.find(static_cast<std::int64_t>(all[r][i]));
      this->SkippedCorner.push_back(found == localOf.end() ? -1 : found->second);
      this->Targets.emplace_back(all[r][i + 1], all[r][i + 2], all[r][i + 3]);
    }
  }
}

void DistributedRayCast::visibleFrom(
  const Eigen::Vector3d& eye, std::vector<unsigned char>& visible, const ParallelFor& parallel) const
{
  std::vector<unsigned char> blocked(this->Targets.size(), 0);
  parallel(blocked.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      blocked[i] = this->Rays.occluded(eye, this->Targets[i], this->SkippedCorner[i]) ? 1 : 0;
    }
  });
  this->Group.maximumInPlace(blocked);
  visible.assign(this->Owned, 0);
  for (std::size_t v = 0; v < this->Owned; ++v)
  {
    // Every triangle at an owned vertex is here, so this process alone knows whether v is on the surface.
    visible[v] = this->Rays.onSurface(static_cast<std::int32_t>(v)) && !blocked[this->FirstOwned + v] ? 1 : 0;
  }
}

} // namespace lps
