// χ² matching of context signatures (issue 4).
//
//   Sim(h1, h2) = Σ_i (h1_i − h2_i)² / (h1_i + h2_i),   a term whose denominator is 0 counts 0
#pragma once

#include "Types.h"

namespace lps
{

/// χ² distance between two histograms of the given length.
double chiSquareDistance(const double* a, const double* b, std::size_t length);

/// distances[i] = χ²(query, signatures row i) for the n rows of an n×width row-major matrix.
void chiSquareDistances(const double* signatures, std::size_t n, std::size_t width, const double* query,
  double* distances, const ParallelFor& parallelFor = serialFor);

} // namespace lps
