#include "SignatureCost.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace lps
{
namespace
{
/// Seconds per level per vertex: a part for the Laplacian split and one for applying G, in proportion to G's entries
/// (its 3σ ball against the ball at σ = one mean edge). From `lps signature armadillo.off --paper --levels 100
/// --timing --threads 2` on this project's 2-core machine, levels only: 0.313 / 0.506 / 0.906 s at σ factor
/// 1 / 2 / 3 (balls 1 / 4 / 9 times as large), 0.120 / 0.194 / 0.348 µs per vertex and level; bunny00 (37,706
/// vertices) 0.118 µs, homer (4,930) 0.097 µs. Finer meshes cost less per vertex (the 1M-vertex benchmark sphere:
/// 0.040 µs), so the estimate errs long there.
constexpr double SecondsPerVertexLevel = 0.092e-6;
constexpr double SecondsPerVertexLevelAndBall = 0.029e-6;
/// Bytes of G per stored entry while it is built and kept (value, column, and the build's scratch).
constexpr double BytesPerEntry = 24.0;
/// G rebuilt at every level (GaussianWeights::Updated) costs about ten applications each time (armadillo, 30
/// levels: 0.918 s against 0.091 s).
constexpr double UpdatedGaussianFactor = 10.0;

std::string gibibytes(double bytes)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  return text;
}

std::string duration(double seconds)
{
  char text[48];
  if (seconds < 120.0)
  {
    std::snprintf(text, sizeof(text), "%.0f s", seconds);
  }
  else if (seconds < 7200.0)
  {
    std::snprintf(text, sizeof(text), "%.0f min", seconds / 60.0);
  }
  else
  {
    std::snprintf(text, sizeof(text), "%.1f h", seconds / 3600.0);
  }
  return text;
}
} // namespace

SignatureCostEstimate estimateSignatureCost(
  const Points& positions, const Triangles& triangles, const SignatureOptions& options)
{
  SignatureCostEstimate estimate;
  double area = 0.0, edges = 0.0;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    const Eigen::RowVector3d a = positions.row(triangles(t, 0)), b = positions.row(triangles(t, 1)),
                             c = positions.row(triangles(t, 2));
    area += 0.5 * (b - a).cross(c - a).norm();
    edges += (b - a).norm() + (c - b).norm() + (a - c).norm();
  }
  const double n = static_cast<double>(positions.rows()), sides = 3.0 * static_cast<double>(triangles.rows());
  if (!(area > 0.0) || sides == 0.0 || n == 0.0 || !std::isfinite(area) || !std::isfinite(edges))
  {
    return estimate;
  }
  const double meanEdge = edges / sides;
  estimate.sigma = resolvedSigma(options, meanEdge);
  if (!(estimate.sigma > 0.0) || !std::isfinite(estimate.sigma))
  {
    return estimate; // the filter refuses it with its own message
  }
  const double pi = std::acos(-1.0);
  const auto ball = [&](double radius) { return 1.0 + pi * 9.0 * radius * radius * n / area; };
  estimate.ballVertices = std::min(n, ball(estimate.sigma));
  estimate.gaussianBytes = estimate.ballVertices * n * BytesPerEntry;
  estimate.seconds = options.numberOfLevels * n *
    (SecondsPerVertexLevel + SecondsPerVertexLevelAndBall * std::max(1.0, estimate.ballVertices / ball(meanEdge))) *
    (options.gaussianWeights == GaussianWeights::Updated ? UpdatedGaussianFactor : 1.0);
  estimate.valid = true;
  return estimate;
}

std::vector<std::string> signatureCostWarnings(
  const SignatureCostEstimate& estimate, std::size_t vertices, const SignatureOptions& options, double memoryBytes)
{
  std::vector<std::string> warnings;
  if (!estimate.valid)
  {
    return warnings;
  }
  if (memoryBytes > 0.0 && estimate.gaussianBytes > 0.5 * memoryBytes)
  {
    char sigma[32];
    std::snprintf(sigma, sizeof(sigma), "%g", estimate.sigma);
    warnings.push_back(std::string("the Gaussian of sigma = ") + sigma + " reaches about " +
      std::to_string(static_cast<long long>(estimate.ballVertices)) + " vertices around each of the " +
      std::to_string(vertices) + ": about " + gibibytes(estimate.gaussianBytes) + " of memory, " +
      (estimate.gaussianBytes > memoryBytes ? "more than" : "over half of") + " this machine's " +
      gibibytes(memoryBytes) + "; a smaller Sigma or SigmaFactor needs less");
  }
  if (options.numberOfLevels > 1000 || estimate.seconds > 60.0)
  {
    warnings.push_back(std::to_string(options.numberOfLevels) + " levels on " + std::to_string(vertices) +
      " vertices will take about " + duration(estimate.seconds) + " (estimated)");
  }
  return warnings;
}

double physicalMemoryBytes()
{
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGESIZE)
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && pageSize > 0 ? static_cast<double>(pages) * static_cast<double>(pageSize) : 0.0;
#else
  return 0.0;
#endif
}

} // namespace lps
