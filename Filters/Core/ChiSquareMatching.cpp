#include "ChiSquareMatching.h"

namespace lps
{

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
double chiSquareDistance(const double* a, const double* b, std::size_t length)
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

} // namespace lps
