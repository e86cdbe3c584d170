#include "ChiSquareMatching.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace lps
{

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
double
chiSquareDistance(const double* a, const double* b, std::size_t length)
{
  double sum = 0.0;
  for (std::size_t i = 0; i < length; ++i)
  {
    const double d = a[i] - b[i];
    const double s = a[i] + b[i];
    sum += s != 0.0 ? d * d / s : 0.0;
  }
  return sum;
}

void chiSquareDistances(const double* signatures, std::size_t n, std::size_t width, const double* query,
  double* distances, const ParallelFor& parallelFor)
{
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      distances[i] = chiSquareDistance(query, signatures + i * width, width);
    }
  });
}

std::vector<Candidate> selectCandidates(
  const std::vector<double>& distances, const Points& positions, int k, double mergeDistance, std::int64_t excluded)
{
  std::vector<std::int32_t> excludedSet;
  if (excluded >= 0 && excluded <= std::numeric_limits<std::int32_t>::max())
  {
    excludedSet.push_back(static_cast<std::int32_t>(excluded));
  }
  return selectCandidates(distances, positions, k, mergeDistance, excludedSet);
}

std::vector<Candidate> selectCandidates(const std::vector<double>& distances, const Points& positions, int k,
  double mergeDistance, const std::vector<std::int32_t>& excluded)
{
  std::vector<Candidate> chosen;
  if (k < 1)
  {
    return chosen;
  }
  std::vector<std::int32_t> order(distances.size());
  std::iota(order.begin(), order.end(), 0);
  // Candidates are found among the best few; sort more only when merging discards too many.
  std::size_t sorted = 0;
  const auto less = [&](std::int32_t a, std::int32_t b) {
    return distances[a] < distances[b] || (distances[a] == distances[b] && a < b);
  };
  std::vector<std::int32_t> skipped(excluded);
  std::sort(skipped.begin(), skipped.end());
  const double merge2 = mergeDistance * mergeDistance;
  for (std::size_t next = 0; next < order.size() && static_cast<int>(chosen.size()) < k; ++next)
  {
    if (next == sorted)
    {
      const std::size_t more = std::min(order.size(), std::max<std::size_t>(2 * sorted, 64));
      std::partial_sort(order.begin() + sorted, order.begin() + more, order.end(), less);
      sorted = more;
    }
    const std::int32_t v = order[next];
    if (std::binary_search(skipped.begin(), skipped.end(), v))
    {
      continue;
    }
    bool far = true;
    for (const Candidate& c : chosen)
    {
      far = far && (positions.row(v) - positions.row(c.pointId)).squaredNorm() >= merge2;
    }
    if (far)
    {
      chosen.push_back({ v, distances[v] });
    }
  }
  return chosen;
}

} // namespace lps
