// The 3D Laplacian Pyramid Signature (3DLPS), in the reading of Documentation/definition.md.
//
//   σ = SigmaFactor × mean edge length of the input (or an absolute Sigma > 0, which overrides)
//   G built once on the input positions V (GaussianOperator.h)
//   C ← V
//   for k = 1..m:
//     C   ← G·C                                   (Gaussian smoothing)
//     δ_k ← L·C, cotangent weights on the current C (CotangentLaplacian.h)
//     S_k ← |δ_k|                                  (the signature, one value per vertex and level)
//     C   ← C − δ_k                                (the lowpass band (I − L)·C goes on)
//
// Options (not the default reading):
//  - GaussianWeights::Updated rebuilds G on the current C at every level (the literal paper reading, σ kept):
//    this is blurring mean shift; on the Princeton cup (model 21) it collapses vertices into clusters.
//  - LaplacianWeights::Fixed computes the cotangent weights once, on the input positions V.
//  - ScaleNormalization divides S (and δ) by the input's mean edge length or by √(surface area).
//
// The topology, the mean edge length and G depend only on the input mesh and σ: buildSignatureOperators makes them
// once, and the overload taking SignatureOperators reuses them for any number of runs that change only the levels,
// the Laplacian weights, the normalization or keepDelta (geometry-central style: build the operator, then apply).
#pragma once

#include "MeshTopology.h"
#include "Types.h"

namespace lps
{

enum class GaussianWeights
{
  Fixed,
  Updated
};

enum class LaplacianWeights
{
  Updated,
  Fixed
};

enum class ScaleNormalization
{
  None,
  MeanEdgeLength,
  SqrtArea
};

struct SignatureOptions
{
  int numberOfLevels = 30;  ///< m ≥ 1
  double sigmaFactor = 1.0; ///< σ = sigmaFactor × mean edge length, when sigma ≤ 0
  double sigma = 0.0;       ///< absolute σ; used when > 0
  GaussianWeights gaussianWeights = GaussianWeights::Fixed;
  LaplacianWeights laplacianWeights = LaplacianWeights::Updated;
  ScaleNormalization normalization = ScaleNormalization::None;
  bool keepDelta = false;                                ///< also return the δ_k vectors
  std::size_t maxGaussianEntries = std::size_t(1) << 30; ///< refuse larger G (about 12 GiB)
};

struct SignatureResult
{
  double sigma = 0.0;            ///< the σ used
  double scale = 1.0;            ///< the length S and δ were divided by (1 without normalization)
  std::size_t levels = 0;        ///< m
  std::vector<double> signature; ///< n×m row-major: signature[i*m + (k-1)] = S_k(i) (the vector overload only)
  std::vector<double> delta;     ///< n×3m row-major (δ_k of vertex i at [i*3m + 3(k-1)]), when keepDelta
  double operatorSeconds = 0.0;  ///< wall time of the topology and G builds
  double levelSeconds = 0.0;     ///< wall time of the m levels
};

/// Where the signature goes: caller-owned buffers, so that a VTK array can be filled without a copy.
struct SignatureOutput
{
  double* signature = nullptr;         ///< n×m row-major, required
  double* delta = nullptr;             ///< n×3m row-major, written when options.keepDelta
  const std::int64_t* rowOf = nullptr; ///< the row of vertex i in signature and delta (nullptr: row i)
};

/// σ as options ask for it: options.sigma when > 0, else options.sigmaFactor × the mesh's mean edge length.
double resolvedSigma(const SignatureOptions& options, double meanEdge);

/// What the pyramid needs of the input mesh and σ, whatever the levels, Laplacian weights and normalization.
struct SignatureOperators
{
  std::size_t vertexCount = 0;
  MeshTopology topology;
  double meanEdgeLength = 0.0;
  double sigma = 0.0; ///< the σ G was built with (resolved from SignatureOptions sigma / sigmaFactor)
  GaussianWeights gaussianWeights = GaussianWeights::Fixed;
  SparseRows G;         ///< built on the input positions; empty with GaussianWeights::Updated (rebuilt per level)
  double seconds = 0.0; ///< wall time of the build

  /// True when these operators are the ones buildSignatureOperators would make for n vertices and options.
  bool matches(std::size_t n, const SignatureOptions& options) const;
};

/// Builds the topology, the mean edge length and (GaussianWeights::Fixed) G.
/// Inputs:  positions, triangles, options, parallelFor  as for computeLaplacianPyramidSignature
/// Throws as computeLaplacianPyramidSignature does for bad parameters or input.
SignatureOperators buildSignatureOperators(const Points& positions, const Triangles& triangles,
  const SignatureOptions& options, const ParallelFor& parallelFor = serialFor);

/// Computes the 3DLPS with operators built earlier on the same positions and triangles (their build time is not
/// counted in result.operatorSeconds; progress runs from 0 to 1 over the levels). Throws std::invalid_argument
/// when !operators.matches(positions.rows(), options), else as the overloads below.
SignatureResult computeLaplacianPyramidSignature(const Points& positions, const Triangles& triangles,
  const SignatureOperators& operators, const SignatureOptions& options, const SignatureOutput& out,
  const ParallelFor& parallelFor = serialFor, const ProgressCallback& progress = {});

/// Computes the 3DLPS of a triangle mesh into out (result.signature and result.delta stay empty).
SignatureResult computeLaplacianPyramidSignature(const Points& positions, const Triangles& triangles,
  const SignatureOptions& options, const SignatureOutput& out, const ParallelFor& parallelFor = serialFor,
  const ProgressCallback& progress = {});

/// Computes the 3DLPS of a triangle mesh.
/// Inputs:  positions  n×3 finite vertex positions
///          triangles  f×3 corner indices (f ≥ 1)
///          options    see SignatureOptions
///          parallelFor, progress  runner for the per-vertex loops; progress callback (may be empty)
/// Output:  SignatureResult
/// Throws std::invalid_argument on bad parameters or input (the message says which), lps::Cancelled when progress
/// returned false, std::length_error when G would exceed options.maxGaussianEntries.
SignatureResult computeLaplacianPyramidSignature(const Points& positions, const Triangles& triangles,
  const SignatureOptions& options, const ParallelFor& parallelFor = serialFor, const ProgressCallback& progress = {});

} // namespace lps
