#include "lpsDistributedVisibility.h"

#include <vtkCommunicator.h>
#include <vtkMultiProcessController.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace lps
{
namespace adapters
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

std::vector<double> distributedRankSum(
  vtkMultiProcessController* controller, const double* ownedValues, std::size_t owned, int m)
{
  if (m < 1)
  {
    throw std::invalid_argument("rank sum needs at least one column");
  }
  const int size = controller->GetNumberOfProcesses();
  vtkIdType mine = static_cast<vtkIdType>(owned);
  std::vector<vtkIdType> counts(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size), 0);
  controller->AllGather(&mine, counts.data(), 1);
  for (int r = 1; r < size; ++r)
  {
    offsets[r] = offsets[r - 1] + counts[r - 1];
  }
  std::vector<double> column(owned), all(static_cast<std::size_t>(offsets.back() + counts.back()));
  std::vector<double> sum(owned, 0.0);
  for (int i = 0; i < m; ++i)
  {
    for (std::size_t v = 0; v < owned; ++v)
    {
      column[v] = ownedValues[v * static_cast<std::size_t>(m) + i];
    }
    controller->AllGatherV(column.data(), all.data(), mine, counts.data(), offsets.data());
    std::sort(all.begin(), all.end());
    for (std::size_t v = 0; v < owned; ++v)
    {
      // The serial sort's tie group of this value is [begin, end); its members share the mean of their ranks.
      const auto group = std::equal_range(all.begin(), all.end(), column[v]);
      const std::size_t begin = static_cast<std::size_t>(group.first - all.begin());
      const std::size_t end = static_cast<std::size_t>(group.second - all.begin());
      sum[v] += 0.5 * static_cast<double>(begin + end - 1);
    }
  }
  return sum;
}

std::vector<HeavyVertex> heaviestVertices(
  const DistributedSurface& surface, const std::vector<double>& ownedF, std::size_t count)
{
  const std::size_t owned = surface.ownedCount();
  const std::vector<std::int64_t>& ids = surface.globalIds();
  const auto heavier = [](const HeavyVertex& a, const HeavyVertex& b) {
    return a.value != b.value ? a.value > b.value : a.id < b.id;
  };
  std::vector<HeavyVertex> mine(owned);
  const Points positions = surface.positions();
  for (std::size_t v = 0; v < owned; ++v)
  {
    mine[v] = { ownedF[v], ids[v], positions.row(static_cast<Eigen::Index>(v)).transpose() };
  }
  const std::size_t kept = std::min(count, owned);
  std::partial_sort(mine.begin(), mine.begin() + static_cast<std::ptrdiff_t>(kept), mine.end(), heavier);
  // Every process sends `count` records (id −1: none), so that one fixed-size gather carries them.
  constexpr std::size_t Fields = 5;
  std::vector<double> packed(Fields * count, -1.0);
  for (std::size_t i = 0; i < kept; ++i)
  {
    const HeavyVertex& h = mine[i];
    const double record[Fields] = { h.value, static_cast<double>(h.id), h.position[0], h.position[1], h.position[2] };
    std::copy(record, record + Fields, packed.begin() + static_cast<std::ptrdiff_t>(Fields * i));
  }
  const std::vector<double> gathered = surface.group().allGather(packed);
  std::vector<HeavyVertex> candidates;
  for (std::size_t i = 0; i < gathered.size(); i += Fields)
  {
    if (gathered[i + 1] >= 0.0)
    {
      candidates.push_back({ gathered[i], static_cast<std::int64_t>(gathered[i + 1]),
        Eigen::Vector3d(gathered[i + 2], gathered[i + 3], gathered[i + 4]) });
    }
  }
  const std::size_t chosen = std::min(count, candidates.size());
  std::partial_sort(
    candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(chosen), candidates.end(), heavier);
  candidates.resize(chosen);
  return candidates;
}

std::vector<unsigned char> lostPixels(vtkMultiProcessController* controller, const std::vector<float>& depth)
{
  std::vector<float> nearest(depth.size());
  controller->AllReduce(depth.data(), nearest.data(), static_cast<vtkIdType>(depth.size()), vtkCommunicator::MIN_OP);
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
  // The key of a position: the bits of its coordinates, −0 read as +0 (they compare equal, as in the serial rule).
  const auto bitsOf = [](double x) {
    x = x == 0.0 ? 0.0 : x;
    std::int64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    return bits;
  };
  std::vector<std::vector<std::int64_t>> keys(size);
  std::vector<std::vector<std::int32_t>> sent(size);
  for (std::size_t v = 0; v < surface.ownedCount(); ++v)
  {
    const Eigen::Index row = static_cast<Eigen::Index>(v);
    const std::array<std::int64_t, 3> key = { bitsOf(positions(row, 0)), bitsOf(positions(row, 1)),
      bitsOf(positions(row, 2)) };
    const int directory = static_cast<int>(IdTripleHash()(key) % static_cast<std::uint64_t>(size));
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

void orOverProcesses(vtkMultiProcessController* controller, std::vector<unsigned char>& mask)
{
  std::vector<unsigned char> any(mask.size());
  controller->AllReduce(mask.data(), any.data(), static_cast<vtkIdType>(mask.size()), vtkCommunicator::MAX_OP);
  mask.swap(any);
}

DistributedRayCast::DistributedRayCast(
  const DistributedSurface& surface, const RayVisibility& localRays, vtkMultiProcessController* controller)
  : Rays(localRays)
  , Controller(controller)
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
  orOverProcesses(this->Controller, blocked);
  visible.assign(this->Owned, 0);
  for (std::size_t v = 0; v < this->Owned; ++v)
  {
    // Every triangle at an owned vertex is here, so this process alone knows whether v is on the surface.
    visible[v] = this->Rays.onSurface(static_cast<std::int32_t>(v)) && !blocked[this->FirstOwned + v] ? 1 : 0;
  }
}

} // namespace adapters
} // namespace lps
