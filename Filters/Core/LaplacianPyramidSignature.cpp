#include "LaplacianPyramidSignature.h"

#include "CotangentLaplacian.h"
#include "GaussianOperator.h"
#include "MeshTopology.h"

#include <cmath>
#include <string>

namespace lps
{

SignatureResult computeLaplacianPyramidSignature(const Points& positions, const Triangles& triangles,
  const SignatureOptions& options, const ParallelFor& parallelFor, const ProgressCallback& progress)
{
  const int m = options.numberOfLevels;
  if (m < 1)
  {
    throw std::invalid_argument("the number of levels must be ≥ 1, got " + std::to_string(m));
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
  const auto report = [&](double fraction) {
    if (progress && !progress(fraction))
    {
      throw Cancelled();
    }
  };

  const std::size_t n = static_cast<std::size_t>(positions.rows());
  const MeshTopology topology = buildMeshTopology(n, triangles);
  const double edge = meanEdgeLength(positions, topology);

  SignatureResult result;
  result.levels = static_cast<std::size_t>(m);
  result.sigma = options.sigma > 0.0 ? options.sigma : options.sigmaFactor * edge;
  if (!(result.sigma > 0.0))
  {
    throw std::invalid_argument("the mean edge length is 0 (all triangles collapse to points), so σ = "
                                "SigmaFactor × mean edge length is 0; set an absolute Sigma > 0");
  }
  switch (options.normalization)
  {
    case ScaleNormalization::None:
      result.scale = 1.0;
      break;
    case ScaleNormalization::MeanEdgeLength:
      result.scale = edge;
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
  SparseRows G;
  if (!rebuildGaussian)
  {
    G = buildGaussianOperator(positions, result.sigma, options.maxGaussianEntries, parallelFor);
  }
  // Progress: building G once is about as costly as a few levels; give it 10%.
  const double levelsStart = rebuildGaussian ? 0.0 : 0.1;
  report(levelsStart);

  std::vector<double> cotangents;
  if (options.laplacianWeights == LaplacianWeights::Fixed)
  {
    cornerCotangents(positions, triangles, cotangents, parallelFor);
  }

  result.signature.assign(n * m, 0.0);
  if (options.keepDelta)
  {
    result.delta.assign(n * 3 * m, 0.0);
  }
  const double inverseScale = 1.0 / result.scale;
  Points current = positions;
  Points smoothed;
  Points delta;
  for (int k = 0; k < m; ++k)
  {
    if (rebuildGaussian)
    {
      G = buildGaussianOperator(current, result.sigma, options.maxGaussianEntries, parallelFor);
    }
    applyRows(G, current, smoothed, parallelFor);
    if (options.laplacianWeights == LaplacianWeights::Updated)
    {
      cornerCotangents(smoothed, triangles, cotangents, parallelFor);
    }
    cotangentHighpass(smoothed, triangles, topology, cotangents, delta, parallelFor);
    parallelFor(n, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        result.signature[i * m + k] = delta.row(i).norm() * inverseScale;
        if (options.keepDelta)
        {
          for (int a = 0; a < 3; ++a)
          {
            result.delta[i * 3 * m + 3 * k + a] = delta(i, a) * inverseScale;
          }
        }
      }
    });
    current = smoothed - delta;
    report(levelsStart + (1.0 - levelsStart) * (k + 1) / m);
  }
  return result;
}

} // namespace lps
