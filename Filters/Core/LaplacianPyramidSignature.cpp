#include "LaplacianPyramidSignature.h"

#include "CotangentLaplacian.h"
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
void validate(const Points& positions, const Triangles& triangles, const SignatureOptions& options)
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
  double* out, const ParallelFor& parallelFor)
{
  const std::size_t width = static_cast<std::size_t>(levels) * stride;
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      for (int j = 0; j < count; ++j)
      {
        for (int a = 0; a < stride; ++a)
        {
          out[i * width + (first + j) * stride + a] = block[(j * n + i) * stride + a];
        }
      }
    }
  });
}

/// σ as the options ask for it, given the input's mean edge length.
double resolvedSigma(const SignatureOptions& options, double meanEdge)
{
  return options.sigma > 0.0 ? options.sigma : options.sigmaFactor * meanEdge;
}

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}
} // namespace

bool SignatureOperators::matches(std::size_t n, const SignatureOptions& options) const
{
  return this->vertexCount == n && this->topology.vertexTriangles.rows() == n &&
    this->gaussianWeights == options.gaussianWeights && this->sigma == resolvedSigma(options, this->meanEdgeLength) &&
    (this->gaussianWeights == GaussianWeights::Updated || this->G.rows() == n);
}

SignatureOperators buildSignatureOperators(const Points& positions, const Triangles& triangles,
  const SignatureOptions& options, const ParallelFor& parallelFor)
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
  const auto report = [&](double fraction) {
    if (progress && !progress(fraction))
    {
      throw Cancelled();
    }
  };
  const Clock::time_point start = Clock::now();
  const int m = options.numberOfLevels;
  const MeshTopology& topology = operators.topology;

  SignatureResult result;
  result.levels = static_cast<std::size_t>(m);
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

  const bool rebuildGaussian = options.gaussianWeights == GaussianWeights::Updated;
  SparseRows rebuilt; // G of the current level, GaussianWeights::Updated only
  const SparseRows& G = rebuildGaussian ? rebuilt : operators.G;
  LargeVector<double> cotangents;
  if (options.laplacianWeights == LaplacianWeights::Fixed)
  {
    cornerCotangents(positions, triangles, cotangents, parallelFor);
  }
  result.operatorSeconds = secondsSince(start);
  const Clock::time_point levelsStart = Clock::now();

  // Levels are buffered level-major, a block of LevelsPerFlush at a time, then copied into the per-vertex rows:
  // writing the n×m rows directly would touch a cache line per vertex per level, and a level-major buffer of all
  // m levels would double the memory (measured at 1M vertices: fresh memory costs ~2.6 ns a byte on this VM).
  constexpr int LevelsPerFlush = 8;
  const int blockLevels = std::min(m, LevelsPerFlush);
  LargeVector<double> blockSignature(n * blockLevels);
  LargeVector<double> blockDelta(options.keepDelta ? 3 * n * blockLevels : 0);
  const double inverseScale = 1.0 / result.scale;
  Points current = positions;
  Points smoothed;
  for (int k = 0; k < m; ++k)
  {
    if (rebuildGaussian)
    {
      rebuilt = buildGaussianOperator(current, result.sigma, options.maxGaussianEntries, parallelFor);
    }
    applyRows(G, current, smoothed, parallelFor);
    if (options.laplacianWeights == LaplacianWeights::Updated)
    {
      cornerCotangents(smoothed, triangles, cotangents, parallelFor);
    }
    const int slot = k % blockLevels;
    double* levelS = blockSignature.data() + slot * n;
    double* levelD = options.keepDelta ? blockDelta.data() + 3 * slot * n : nullptr;
    double* next = current.data();
    const double* c = smoothed.data();
    forEachHighpass(smoothed, triangles, topology, cotangents, parallelFor, [&](std::size_t i, const double* d) {
      levelS[i] = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) * inverseScale;
      for (int a = 0; a < 3; ++a)
      {
        next[3 * i + a] = c[3 * i + a] - d[a]; // the lowpass band goes on
        if (levelD)
        {
          levelD[3 * i + a] = d[a] * inverseScale;
        }
      }
    });
    if (slot == blockLevels - 1 || k == m - 1)
    {
      const int first = k - slot;
      flushLevels(blockSignature, n, first, slot + 1, m, 1, out.signature, parallelFor);
      if (options.keepDelta)
      {
        flushLevels(blockDelta, n, first, slot + 1, m, 3, out.delta, parallelFor);
      }
    }
    report(static_cast<double>(k + 1) / m);
  }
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
