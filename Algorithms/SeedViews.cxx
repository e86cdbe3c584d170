#include "SeedViews.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace lps
{

std::size_t seedVertexCount(bool rayCastVisibility, std::int64_t vertices)
{
  constexpr std::int64_t AllVertexSeedLimit = 512;
  constexpr std::size_t HeavyVertexCount = 256;
  if (rayCastVisibility && vertices <= AllVertexSeedLimit)
  {
    return static_cast<std::size_t>(std::max<std::int64_t>(vertices, 0));
  }
  return HeavyVertexCount;
}

std::vector<Eigen::Vector3d> seedsFromWeights(
  const std::vector<Eigen::Vector3d>& dense, const std::vector<double>& weights, std::size_t count)
{
  if (weights.size() != dense.size())
  {
    throw std::invalid_argument("seed weights: one weight per direction is needed");
  }
  std::vector<std::size_t> order(dense.size());
  std::iota(order.begin(), order.end(), std::size_t{ 0 });
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return weights[a] > weights[b]; });
  std::vector<Eigen::Vector3d> seeds;
  const double apart = std::cos(10.0 * 3.14159265358979323846 / 180.0);
  for (const std::size_t d : order)
  {
    if (seeds.size() == count)
    {
      break;
    }
    bool far = true;
    for (const Eigen::Vector3d& s : seeds)
    {
      far = far && s.dot(dense[d]) < apart;
    }
    if (far)
    {
      seeds.push_back(dense[d]);
    }
  }
  return seeds;
}

std::vector<std::int32_t> heaviestVertices(
  const std::vector<double>& f, std::size_t heavyCount, const std::vector<std::int64_t>& ids)
{
  std::vector<std::int32_t> heavy(f.size());
  std::iota(heavy.begin(), heavy.end(), 0);
  const std::size_t k = std::min(heavyCount, f.size());
  const auto idOf = [&](std::int32_t v) { return ids.empty() ? std::int64_t{ v } : ids[static_cast<std::size_t>(v)]; };
  std::partial_sort(heavy.begin(), heavy.begin() + static_cast<std::ptrdiff_t>(k), heavy.end(),
    [&](std::int32_t a, std::int32_t b) { return f[a] != f[b] ? f[a] > f[b] : idOf(a) < idOf(b); });
  heavy.resize(k);
  return heavy;
}

std::vector<unsigned char> blockedSeedRays(const RayVisibility& rays, const CameraModel& model,
  const std::vector<Eigen::Vector3d>& dense, const std::vector<SeedTarget>& targets, const ParallelFor& parallel)
{
  std::vector<unsigned char> blocked(dense.size() * targets.size(), 0);
  parallel(dense.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t d = begin; d < end; ++d)
    {
      const Eigen::Vector3d eye = model.position(dense[d]);
      for (std::size_t t = 0; t < targets.size(); ++t)
      {
        const SeedTarget& target = targets[t];
        blocked[d * targets.size() + t] =
          target.offSurface || rays.occluded(eye, target.position, target.skippedCorner) ? 1 : 0;
      }
    }
  });
  return blocked;
}

std::vector<Eigen::Vector3d> seedsFromBlockedRays(const std::vector<Eigen::Vector3d>& dense,
  const std::vector<SeedTarget>& targets, const std::vector<unsigned char>& blocked, std::size_t count)
{
  std::vector<double> partial(dense.size(), 0.0);
  for (std::size_t d = 0; d < dense.size(); ++d)
  {
    for (std::size_t t = 0; t < targets.size(); ++t)
    {
      partial[d] += blocked[d * targets.size() + t] ? 0.0 : targets[t].value;
    }
  }
  return seedsFromWeights(dense, partial, count);
}

std::vector<Eigen::Vector3d> heavyVertexSeeds(const RayVisibility& rays, const CameraModel& model,
  const std::vector<double>& f, std::size_t heavyCount, std::size_t count, const ParallelFor& parallel)
{
  if (count == 0)
  {
    return {};
  }
  std::vector<SeedTarget> targets;
  for (const std::int32_t v : heaviestVertices(f, heavyCount))
  {
    targets.push_back({ f[static_cast<std::size_t>(v)], rays.position(v), v, !rays.onSurface(v) });
  }
  const std::vector<Eigen::Vector3d> dense = icosahedronDirections(4);
  return seedsFromBlockedRays(dense, targets, blockedSeedRays(rays, model, dense, targets, parallel), count);
}

} // namespace lps
