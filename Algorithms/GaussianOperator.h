// The Gaussian smoothing operator G of the 3D Laplacian Pyramid (step 1 of each level; Documentation/definition.md).
//
//   (G·C)_i = Σ_j g_ij C_j / Σ_j g_ij,   g_ij = exp(−|V_i − V_j|² / 2σ²),
//
// over every vertex j with |V_i − V_j| < 3σ (Euclidean ball, i itself included), whether or not j shares a
// triangle with i. G is built once and applied many times.
#pragma once

#include "Types.h"

namespace lps
{

/// Builds G as row-normalised sparse rows (each row sums to 1).
/// Inputs:  positions   n×3 finite vertex positions V
///          sigma       σ > 0
///          maxEntries  refuse (std::length_error) to build an operator with more stored entries than this
///          parallelFor runner for the per-vertex loops
///          rowCount    rows to fill: vertices [0, rowCount) get their weights over all n vertices, the others an
///                      empty row (a process's owned vertices before its halo copies; SIZE_MAX: all)
/// Output:  G, n rows (the order of the columns within a row is unspecified).
/// Throws std::invalid_argument for σ ≤ 0 or non-finite σ.
SparseRows buildGaussianOperator(const Points& positions, double sigma, std::size_t maxEntries,
  const ParallelFor& parallelFor = serialFor, std::size_t rowCount = SIZE_MAX);

/// out = G·in (rows of in are vertices). out must not alias in.
void applyRows(const SparseRows& G, const Points& in, Points& out, const ParallelFor& parallelFor = serialFor);

} // namespace lps
