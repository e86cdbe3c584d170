// χ² matching of context signatures: point-correspondence candidates on the same or another mesh.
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

struct Candidate
{
  std::int32_t pointId;
  double distance;
};

/// The best k candidates after merging: walk the vertices in increasing distance (ties by id) and keep a
/// vertex unless it lies closer than mergeDistance (Euclidean) to one already kept; `excluded` (e.g. the source
/// point on its own mesh, −1 for none) is never kept.
/// Inputs:  distances  n χ² distances; positions n×3 target positions; k ≥ 1; mergeDistance ≥ 0
/// Output:  up to k candidates, best first (fewer when the mesh runs out)
std::vector<Candidate> selectCandidates(const std::vector<double>& distances, const Points& positions, int k,
  double mergeDistance, std::int64_t excluded = -1);

/// As above with several excluded vertices, e.g. the geodesic ball around the source on its own mesh
/// (GeodesicBall.h), so that the source's neighbours, which look most like it, do not crowd out its matches
/// elsewhere.
/// Inputs:  excluded  vertex ids never kept, in any order (repeats and ids outside [0, n) are harmless)
std::vector<Candidate> selectCandidates(const std::vector<double>& distances, const Points& positions, int k,
  double mergeDistance, const std::vector<std::int32_t>& excluded);

} // namespace lps
