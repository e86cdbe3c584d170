#include "LaplacianPyramidSignature.h"

#include "CotangentLaplacian.h"
#include "DistributedLaplacianPyramid.h"
#include "GaussianOperator.h"
#include "MeshTopology.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace lps
{
namespace
{
void validateOptions(const SignatureOptions& options)
{
  if (options.numberOfLevels < 1)
  {
    throw std::invalid_argument("the number of levels must be ≥ 1, got " + std::to_string(options.numberOfLevels));
  }
  if (options.sigma <= 0.0 && !(options.sigmaFactor > 0.0 && std::isfinite(options.sigmaFactor)))
  {
    throw std::invalid_argument(
      "SigmaFactor must be a finite number > 0 (or set Sigma > 0), got " + std::to_string(options.sigmaFactor));
  }
  if (!std::isfinite(options.sigma))
  {
    throw std::invalid_argument("Sigma must be finite");
  }
}

void validate(const Points& positions, const Triangles& triangles, const SignatureOptions& options)
{
  validateOptions(options);
  if (triangles.rows() == 0)
  {
    throw std::invalid_argument("the mesh has no triangles");
  }
  if (!positions.allFinite())
  {
    throw std::invalid_argument("the mesh has NaN or infinite point coordinates");
  }
}

/// Copies levels [first, first + count) from a level-major block (block[(j*n + i)*stride + a] for level
/// first + j) into the per-vertex rows of out (out[i*width + k*stride + a], width = levels × stride).
void flushLevels(const LargeVector<double>& block, std::size_t n, int first, int count, int levels, int stride,
  double* out, const std::int64_t* rowOf, const ParallelFor& parallelFor)
{
  const std::size_t width = static_cast<std::size_t>(levels) * stride;
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      const std::size_t row = rowOf ? static_cast<std::size_t>(rowOf[i]) : i;
      for (int j = 0; j < count; ++j)
      {
        for (int a = 0; a < stride; ++a)
        {
          out[row * width + (first + j) * stride + a] = block[(j * n + i) * stride + a];
        }
      }
    }
  });
}

/// The m levels over the n rows of positions, of which rows [0, owned) are computed and written to out (all n in
/// a serial run). A distributed run passes its owned vertices first, a G with rows for those only, and exchange,
/// which refreshes the halo rows [owned, n) from the processes owning them before each level reads them.
void runLevels(const Points& positions, const Triangles& triangles, const MeshTopology& topology,
  const SparseRows& fixedG, std::size_t owned, const HaloExchange* exchange, const SignatureResult& result,
  const SignatureOptions& options, const SignatureOutput& out, const ParallelFor& parallelFor,
  const std::function<void(double)>& report)
{
  const int m = options.numberOfLevels;
  const bool rebuildGaussian = options.gaussianWeights == GaussianWeights::Updated;
  SparseRows rebuilt; // G of the current level, GaussianWeights::Updated only
  const SparseRows& G = rebuildGaussian ? rebuilt : fixedG;
  LargeVector<double> cotangents;
  if (options.laplacianWeights == LaplacianWeights::Fixed)
  {
    cornerCotangents(positions, triangles, cotangents, parallelFor);
  }

  // Levels are buffered level-major, a block of LevelsPerFlush at a time, then copied into the per-vertex rows:
  // writing the n×m rows directly would touch a cache line per vertex per level, and a level-major buffer of all
  // m levels would double the memory (measured at 1M vertices: fresh memory costs ~2.6 ns a byte on this VM).
  constexpr int LevelsPerFlush = 8;
  const int blockLevels = std::min(m, LevelsPerFlush);
  LargeVector<double> blockSignature(owned * blockLevels);
  LargeVector<double> blockDelta(options.keepDelta ? 3 * owned * blockLevels : 0);
  const double inverseScale = 1.0 / result.scale;
  Points current = positions;
  Points smoothed;
  for (int k = 0; k < m; ++k)
  {
    if (exchange && k > 0)
    {
      (*exchange)(current.data(), 3); // the halo's lowpass band from its owners
    }
    if (rebuildGaussian)
    {
      rebuilt = buildGaussianOperator(current, result.sigma, options.maxGaussianEntries, parallelFor, owned);
    }
    applyRows(G, current, smoothed, parallelFor);
    if (exchange)
    {
      (*exchange)(smoothed.data(), 3); // the owned vertices' 1-rings reach into the halo
    }
    if (options.laplacianWeights == LaplacianWeights::Updated)
    {
      cornerCotangents(smoothed, triangles, cotangents, parallelFor);
    }
    const int slot = k % blockLevels;
    double* levelS = blockSignature.data() + slot * owned;
    double* levelD = options.keepDelta ? blockDelta.data() + 3 * slot * owned : nullptr;
    double* next = current.data();
    const double* c = smoothed.data();
    forEachHighpass(
      smoothed, triangles, topology, cotangents, parallelFor,
      [&](std::size_t i, const double* d) {
        levelS[i] = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) * inverseScale;
        for (int a = 0; a < 3; ++a)
        {
          next[3 * i + a] = c[3 * i + a] - d[a]; // the lowpass band goes on
          if (levelD)
          {
            levelD[3 * i + a] = d[a] * inverseScale;
          }
        }
      },
      owned);
    if (slot == blockLevels - 1 || k == m - 1)
    {
      const int first = k - slot;
      flushLevels(blockSignature, owned, first, slot + 1, m, 1, out.signature, out.rowOf, parallelFor);
      if (options.keepDelta)
      {
        flushLevels(blockDelta, owned, first, slot + 1, m, 3, out.delta, out.rowOf, parallelFor);
      }
    }
    report(static_cast<double>(k + 1) / m);
  }
}

/// progress as the level loop calls it: throws Cancelled when the callback asks to stop.
std::function<void(double)> reporter(const ProgressCallback& progress)
{
  return [progress](double fraction) {
    if (progress && !progress(fraction))
    {
      throw Cancelled();
    }
  };
}

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}
} // namespace

double resolvedSigma(const SignatureOptions& options, double meanEdge)
{
  return options.sigma > 0.0 ? options.sigma : options.sigmaFactor * meanEdge;
}

bool SignatureOperators::matches(std::size_t n, const SignatureOptions& options) const
{
  return this->vertexCount == n && this->topology.vertexTriangles.rows() == n &&
    this->gaussianWeights == options.gaussianWeights && this->sigma == resolvedSigma(options, this->meanEdgeLength) &&
    (this->gaussianWeights == GaussianWeights::Updated || this->G.rows() == n);
}

SignatureOperators buildSignatureOperators(
  const Points& positions, const Triangles& triangles, const SignatureOptions& options, const ParallelFor& parallelFor)
{
  validate(positions, triangles, options);
  const Clock::time_point start = Clock::now();
  SignatureOperators operators;
  operators.vertexCount = static_cast<std::size_t>(positions.rows());
  operators.topology = buildMeshTopology(operators.vertexCount, triangles, parallelFor);
  operators.meanEdgeLength = meanEdgeLength(positions, triangles, operators.topology, parallelFor);
  operators.sigma = resolvedSigma(options, operators.meanEdgeLength);
  operators.gaussianWeights = options.gaussianWeights;
  if (!(operators.sigma > 0.0) || !std::isfinite(operators.sigma))
  {
    throw std::invalid_argument("the mean edge length is 0 (all triangles collapse to points), so σ = "
                                "SigmaFactor × mean edge length is 0; set an absolute Sigma > 0");
  }
  if (options.gaussianWeights == GaussianWeights::Fixed)
  {
    operators.G = buildGaussianOperator(positions, operators.sigma, options.maxGaussianEntries, parallelFor);
  }
  operators.seconds = secondsSince(start);
  return operators;
}

SignatureResult computeLaplacianPyramidSignature(const Points& positions, const Triangles& triangles,
  const SignatureOperators& operators, const SignatureOptions& options, const SignatureOutput& out,
  const ParallelFor& parallelFor, const ProgressCallback& progress)
{
  validate(positions, triangles, options);
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  if (!operators.matches(n, options))
  {
    throw std::invalid_argument("the prebuilt operators belong to another mesh, σ or Gaussian-weights mode");
  }
  if (!out.signature || (options.keepDelta && !out.delta))
  {
    throw std::invalid_argument("no output buffer for the signature (or for δ)");
  }
  const auto report = reporter(progress);
  const Clock::time_point start = Clock::now();
  SignatureResult result;
  result.levels = static_cast<std::size_t>(options.numberOfLevels);
  result.sigma = operators.sigma;
  switch (options.normalization)
  {
    case ScaleNormalization::None:
      result.scale = 1.0;
      break;
    case ScaleNormalization::MeanEdgeLength:
      result.scale = operators.meanEdgeLength;
      break;
    case ScaleNormalization::SqrtArea:
      result.scale = std::sqrt(surfaceArea(positions, triangles));
      break;
  }
  if (!(result.scale > 0.0) || !std::isfinite(result.scale))
  {
    throw std::invalid_argument("the normalization length is 0 (degenerate mesh); use ScaleNormalization None");
  }
  report(0.0);
  result.operatorSeconds = secondsSince(start);
  const Clock::time_point levelsStart = Clock::now();
  runLevels(
    positions, triangles, operators.topology, operators.G, n, nullptr, result, options, out, parallelFor, report);
  result.levelSeconds = secondsSince(levelsStart);
  return result;
}

SignatureResult computeLaplacianPyramidSignature(const Points& positions, const Triangles& triangles,
  const SignatureOptions& options, const SignatureOutput& out, const ParallelFor& parallelFor,
  const ProgressCallback& progress)
{
  validate(positions, triangles, options);
  if (progress && !progress(0.0))
  {
    throw Cancelled();
  }
  const SignatureOperators operators = buildSignatureOperators(positions, triangles, options, parallelFor);
  // Progress: building G once costs about as much as a few levels; give it 10%.
  const double levelsProgress = options.gaussianWeights == GaussianWeights::Updated ? 0.0 : 0.1;
  ProgressCallback levels;
  if (progress)
  {
    levels = [&](double fraction) { return progress(levelsProgress + (1.0 - levelsProgress) * fraction); };
  }
  SignatureResult result =
    computeLaplacianPyramidSignature(positions, triangles, operators, options, out, parallelFor, levels);
  result.operatorSeconds += operators.seconds;
  return result;
}

SignatureResult computeLaplacianPyramidSignature(const Points& positions, const Triangles& triangles,
  const SignatureOptions& options, const ParallelFor& parallelFor, const ProgressCallback& progress)
{
  validate(positions, triangles, options);
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  const std::size_t m = static_cast<std::size_t>(options.numberOfLevels);
  std::vector<double> signature(n * m);
  std::vector<double> delta(options.keepDelta ? 3 * n * m : 0);
  SignatureResult result = computeLaplacianPyramidSignature(positions, triangles, options,
    SignatureOutput{ signature.data(), options.keepDelta ? delta.data() : nullptr }, parallelFor, progress);
  result.signature = std::move(signature);
  result.delta = std::move(delta);
  return result;
}

} // namespace lps

namespace lps
{

OwnedMeasures ownedMeasures(
  const Points& positions, const Triangles& triangles, const std::vector<std::int64_t>& globalIds, std::size_t owned)
{
  OwnedMeasures measures;
  struct Edge
  {
    std::int64_t lowerId, upperId; // sorted by these, so an edge met from two triangles counts once
    std::int32_t lower, upper;
  };
  std::vector<Edge> edges;
  edges.reserve(static_cast<std::size_t>(triangles.rows()) * 3);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    int lowest = 0;
    for (int c = 0; c < 3; ++c)
    {
      std::int32_t a = triangles(t, c), b = triangles(t, (c + 1) % 3);
      if (globalIds[a] > globalIds[b])
      {
        std::swap(a, b);
      }
      if (globalIds[a] != globalIds[b] && static_cast<std::size_t>(a) < owned) // not a vertex joined to itself
      {
        edges.push_back({ globalIds[a], globalIds[b], a, b });
      }
      if (globalIds[triangles(t, c)] < globalIds[triangles(t, lowest)])
      {
        lowest = c;
      }
    }
    if (static_cast<std::size_t>(triangles(t, lowest)) < owned)
    {
      const Eigen::RowVector3d p0 = positions.row(triangles(t, 0));
      measures.area += 0.5 * (positions.row(triangles(t, 1)) - p0).cross(positions.row(triangles(t, 2)) - p0).norm();
    }
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    return x.lowerId != y.lowerId ? x.lowerId < y.lowerId : x.upperId < y.upperId;
  });
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    if (e > 0 && edges[e].lowerId == edges[e - 1].lowerId && edges[e].upperId == edges[e - 1].upperId)
    {
      continue;
    }
    measures.edgeLengthSum += (positions.row(edges[e].lower) - positions.row(edges[e].upper)).norm();
    ++measures.edgeCount;
  }
  return measures;
}

SignatureResult computeDistributedLaplacianPyramidSignature(const Points& positions, const Triangles& triangles,
  std::size_t owned, const OwnedMeasures& global, const SignatureOptions& options, const HaloExchange& exchange,
  const SignatureOutput& out, const ParallelFor& parallelFor, const ProgressCallback& progress)
{
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  if (owned > n)
  {
    throw std::invalid_argument("more owned vertices than the piece holds");
  }
  if (options.gaussianWeights == GaussianWeights::Updated)
  {
    throw std::invalid_argument("GaussianWeights Updated cannot run across processes (its 3σ neighbourhoods move "
                                "with the vertices); use Fixed, or run on one process");
  }
  if (global.edgeCount == 0)
  {
    throw std::invalid_argument("the mesh has no triangles");
  }
  validateOptions(options); // a piece may have no triangles: it owns nothing but takes part in the exchanges
  if (!positions.allFinite())
  {
    throw std::invalid_argument("the mesh has NaN or infinite point coordinates");
  }
  if (!out.signature && owned > 0)
  {
    throw std::invalid_argument("no output buffer for the signature");
  }
  const auto report = reporter(progress);
  const Clock::time_point start = Clock::now();
  SignatureResult result;
  result.levels = static_cast<std::size_t>(options.numberOfLevels);
  const double meanEdge = global.edgeLengthSum / static_cast<double>(global.edgeCount);
  result.sigma = resolvedSigma(options, meanEdge);
  if (!(result.sigma > 0.0) || !std::isfinite(result.sigma))
  {
    throw std::invalid_argument("the mean edge length is 0, so σ = SigmaFactor × mean edge length is 0; set an "
                                "absolute Sigma > 0");
  }
  result.scale = options.normalization == ScaleNormalization::MeanEdgeLength ? meanEdge
    : options.normalization == ScaleNormalization::SqrtArea                  ? std::sqrt(global.area)
                                                                             : 1.0;
  if (!(result.scale > 0.0) || !std::isfinite(result.scale))
  {
    throw std::invalid_argument("the normalization length is 0 (degenerate mesh); use ScaleNormalization None");
  }
  report(0.0);
  const MeshTopology topology = buildMeshTopology(n, triangles, parallelFor);
  const SparseRows G = buildGaussianOperator(positions, result.sigma, options.maxGaussianEntries, parallelFor, owned);
  result.operatorSeconds = secondsSince(start);
  const Clock::time_point levelsStart = Clock::now();
  runLevels(positions, triangles, topology, G, owned, &exchange, result, options, out, parallelFor, report);
  result.levelSeconds = secondsSince(levelsStart);
  return result;
}

} // namespace lps
