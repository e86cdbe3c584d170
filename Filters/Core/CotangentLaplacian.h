// The normalized cotangent Laplacian of the 3D Laplacian Pyramid (issue 2, step 2).
//
//   w_ij = cot α_ij + cot β_ij   (the angles opposite edge ij; one angle on a boundary edge, every incident
//                                 triangle's angle on a non-manifold edge)
//   δ_i  = C_i − Σ_j w_ij C_j / Σ_j w_ij        (the highpass band L·C)
//
// The Voronoi-area factor of the unnormalized operator cancels in this ratio, so it is not computed.
// Rules for the cases the formula leaves open:
//  - a degenerate triangle (twice its area ≤ 1e-12 × its longest squared edge, collinear or repeated corners)
//    contributes no weight;
//  - a vertex whose weight sum is ≤ 0 falls back to uniform weights over its 1-ring: δ_i = C_i − mean(C_j);
//  - a vertex with an empty 1-ring (isolated) has δ_i = 0.
#pragma once

#include "MeshTopology.h"

namespace lps
{

/// Relative area below which a triangle counts as degenerate (see above).
constexpr double DegenerateTriangleTolerance = 1e-12;

/// Cotangent of each triangle corner.
/// Inputs:  positions  n×3 current positions C
///          triangles  f×3 corners
/// Output:  cotangents, 3f values: cotangents[3t + c] = cot of the angle at corner c of triangle t
///          (all three 0 for a degenerate triangle).
void cornerCotangents(const Points& positions, const Triangles& triangles, std::vector<double>& cotangents,
  const ParallelFor& parallelFor = serialFor);

/// The highpass band δ = L·C with the weights given by cornerCotangents.
/// Inputs:  positions   n×3 current positions C
///          triangles   f×3 corners
///          topology    built on (n, triangles)
///          cotangents  3f corner cotangents (they may come from other positions: the Fixed weight mode)
/// Output:  delta       n×3
void cotangentHighpass(const Points& positions, const Triangles& triangles, const MeshTopology& topology,
  const std::vector<double>& cotangents, Points& delta, const ParallelFor& parallelFor = serialFor);

} // namespace lps
