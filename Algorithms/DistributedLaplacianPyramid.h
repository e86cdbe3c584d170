// The 3DLPS of a mesh distributed over several processes, each holding a piece.
//
// Every operator is local: G reaches 3σ, the cotangent Laplacian one ring. A process computes the rows of the
// vertices it owns, given a piece that holds, after them, a halo: every vertex within 3σ of an owned vertex and
// every corner of a triangle at an owned vertex, with their input positions. Before each level reads the halo,
// HaloExchange refreshes it from the owners, so the result equals the serial run's up to summation order.
//
// The global numbers (the mean edge length behind σ, the area of ScaleNormalization::SqrtArea) are sums over the
// processes of ownedMeasures, each edge and triangle counted by exactly one process.
// Implemented in LaplacianPyramidSignature.cpp, beside the serial pyramid whose level loop it shares.
#pragma once

#include "LaplacianPyramidSignature.h"

#include <functional>

namespace lps
{

/// Overwrites the halo rows [owned, n) of an n×components row-major array with their owners' values. Every process
/// calls it at the same points of a run, so an implementation may be a collective exchange.
using HaloExchange = std::function<void(double* rows, int components)>;

/// One process's share of the global edge and area sums.
struct OwnedMeasures
{
  double edgeLengthSum = 0.0; ///< over the distinct edges whose endpoint of smaller global id is owned
  std::int64_t edgeCount = 0;
  double area = 0.0; ///< over the triangles whose corner of smallest global id is owned
};

/// This process's measures.
/// Inputs:  positions  n×3, owned vertices [0, owned) first
///          triangles  the piece's triangles, every one with a corner at an owned vertex listed once
///          globalIds  n global vertex ids (equal ids = the same vertex on every process)
/// Output:  OwnedMeasures; summed over the processes they give the serial mesh's distinct-edge sums and area.
OwnedMeasures ownedMeasures(
  const Points& positions, const Triangles& triangles, const std::vector<std::int64_t>& globalIds, std::size_t owned);

/// Computes the 3DLPS rows of the owned vertices.
/// Inputs:  positions, triangles, owned  the piece as above (its triangles may be none when owned is 0)
///          global     ownedMeasures summed over all processes
///          options    as for computeLaplacianPyramidSignature; GaussianWeights::Updated is refused (vertices
///                     move, so the 3σ halo of the input positions would not hold their neighbours any more)
///          exchange   the halo refresh (collective)
/// Output:  out.signature (and out.delta) for the owned rows: owned × m (× 3m)
/// Throws as computeLaplacianPyramidSignature does.
SignatureResult computeDistributedLaplacianPyramidSignature(const Points& positions, const Triangles& triangles,
  std::size_t owned, const OwnedMeasures& global, const SignatureOptions& options, const HaloExchange& exchange,
  const SignatureOutput& out, const ParallelFor& parallelFor = serialFor, const ProgressCallback& progress = {});

} // namespace lps
