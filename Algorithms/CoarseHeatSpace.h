// A coarse space for smooth heat averages: the robust context's steps solved on a few thousand unknowns instead of
// the mesh's vertices.
//
// The context's averages are smooth on the scale of its step (radius √(4s) ≈ 0.13 √A at s = 4e-3 A), so a
// partition of unity on aggregates of about 0.015 √A represents them within 1–3% (Documentation/robustness.md,
// "Speed"):
//   seeds       the vertices, in index order, farther than `spacing` along edges from every earlier seed
//               (a greedy cover: every vertex lies within `spacing` of a seed); aggregate a = the vertices nearest
//               to seed a along edges. Edge paths, not space: aggregates do not bridge two fingers that touch, and
//               a shape in another pose with the same triangulation gets the same aggregates.
//   P (n×nc)    P(i, a) ∝ φ(|x_i − c_a| / (radius × spacing)), φ(r) = (1 − r²)² for r < 1, over the aggregate of
//               i and its neighbours (c_a the aggregate's mass-weighted centroid); rows sum to 1.
//   coarse      M_c = PᵀMP, L_c = PᵀLP (Galerkin): (M_c + sL_c) y = PᵀM u is the best approximation in the span
//               of P of (M + sL)⁻¹ M u in the energy norm.
#pragma once

#include "Types.h"

#include <Eigen/SparseCore>

namespace lps
{

struct CoarseHeatSpace
{
  /// n×nc prolongation, rows summing to 1, non-negative.
  Eigen::SparseMatrix<double, Eigen::RowMajor> prolongation;
  /// The same n×nc matrix column by column (aggregate a's vertices ascending): Pᵀ's rows, for restrictions that
  /// run over the aggregates concurrently.
  Eigen::SparseMatrix<double> prolongationByAggregate;
  Eigen::SparseMatrix<double> mass;      ///< PᵀMP
  Eigen::SparseMatrix<double> stiffness; ///< PᵀLP
  std::vector<std::int32_t> aggregateOf; ///< the aggregate of each vertex
};

/// Builds the coarse space.
/// Inputs:  positions, triangles   the mesh
///          L, mass                its cotangent stiffness and lumped masses (RobustOperators)
///          spacing                seed spacing in mesh units, > 0
///          radius                 the support of P's weights as a multiple of spacing, ≥ 1
/// Output:  CoarseHeatSpace
/// Throws std::invalid_argument for a spacing that is not > 0 and finite, a radius < 1, or sizes that disagree.
CoarseHeatSpace buildCoarseHeatSpace(const Points& positions, const Triangles& triangles,
  const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& mass, double spacing, double radius,
  const ParallelFor& parallelFor = serialFor);

} // namespace lps
