// The normalized cotangent Laplacian of the 3D Laplacian Pyramid (step 2 of each level; Documentation/definition.md).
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

#include <algorithm>

namespace lps
{

/// Relative area below which a triangle counts as degenerate (see above).
constexpr double DegenerateTriangleTolerance = 1e-12;

/// Cotangent of each triangle corner.
/// Inputs:  positions  n×3 current positions C
///          triangles  f×3 corners
/// Output:  cotangents, 3f values: cotangents[3t + c] = cot of the angle at corner c of triangle t
///          (all three 0 for a degenerate triangle).
void cornerCotangents(const Points& positions, const Triangles& triangles, LargeVector<double>& cotangents,
  const ParallelFor& parallelFor = serialFor);

/// Calls sink(i, δ_i) for every vertex i < rowCount (possibly concurrently for different i), δ = L·C with the
/// weights given by cornerCotangents: the one implementation of the rules above, shared by cotangentHighpass and
/// the pyramid. rowCount < n serves a process's owned vertices, whose 1-rings are complete, and not its halo.
template<typename Sink>
void forEachHighpass(const Points& positions, const Triangles& triangles, const MeshTopology& topology,
  const LargeVector<double>& cotangents, const ParallelFor& parallelFor, Sink&& sink, std::size_t rowCount = SIZE_MAX)
{
  const std::size_t n = std::min(static_cast<std::size_t>(positions.rows()), rowCount);
  const SparseRows& vt = topology.vertexTriangles;
  const double* p = positions.data();
  const std::int32_t* corner = triangles.data();
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    std::vector<std::int32_t> ring; // only for the rare uniform fallback
    for (std::size_t i = begin; i < end; ++i)
    {
      double wx = 0.0, wy = 0.0, wz = 0.0, weightSum = 0.0;
      for (std::int64_t k = vt.rowStart[i]; k < vt.rowStart[i + 1]; ++k)
      {
        const std::size_t t = static_cast<std::size_t>(vt.column[k]);
        const std::int32_t* tri = corner + 3 * t;
        // The corner of t at i. A triangle with i at several corners is degenerate (cotangents 0): it adds nothing.
        const int c = static_cast<std::size_t>(tri[0]) == i ? 0 : (static_cast<std::size_t>(tri[1]) == i ? 1 : 2);
        const int next = c == 2 ? 0 : c + 1;
        const int prev = c == 0 ? 2 : c - 1;
        // Edge (i, next) is opposite corner prev; edge (i, prev) is opposite corner next.
        const double wNext = cotangents[3 * t + prev];
        const double wPrev = cotangents[3 * t + next];
        const double* a = p + 3 * static_cast<std::size_t>(tri[next]);
        const double* b = p + 3 * static_cast<std::size_t>(tri[prev]);
        wx += wNext * a[0] + wPrev * b[0];
        wy += wNext * a[1] + wPrev * b[1];
        wz += wNext * a[2] + wPrev * b[2];
        weightSum += wNext + wPrev;
      }
      const double* ci = p + 3 * i;
      double delta[3] = { 0.0, 0.0, 0.0 };
      if (weightSum > 0.0)
      {
        const double inverse = 1.0 / weightSum;
        delta[0] = ci[0] - wx * inverse;
        delta[1] = ci[1] - wy * inverse;
        delta[2] = ci[2] - wz * inverse;
      }
      else if (gatherOneRing(i, triangles, topology, ring), !ring.empty())
      {
        double mean[3] = { 0.0, 0.0, 0.0 };
        for (const std::int32_t j : ring)
        {
          const double* q = p + 3 * static_cast<std::size_t>(j);
          mean[0] += q[0];
          mean[1] += q[1];
          mean[2] += q[2];
        }
        const double count = static_cast<double>(ring.size());
        for (int a = 0; a < 3; ++a)
        {
          delta[a] = ci[a] - mean[a] / count;
        }
      }
      sink(i, delta);
    }
  });
}

/// The highpass band δ = L·C with the weights given by cornerCotangents.
/// Inputs:  positions   n×3 current positions C
///          triangles   f×3 corners
///          topology    built on (n, triangles)
///          cotangents  3f corner cotangents (they may come from other positions: the Fixed weight mode)
/// Output:  delta       n×3
void cotangentHighpass(const Points& positions, const Triangles& triangles, const MeshTopology& topology,
  const LargeVector<double>& cotangents, Points& delta, const ParallelFor& parallelFor = serialFor);

} // namespace lps
