// The discrete Laplace–Beltrami operator and its low eigenpairs, for the spectral baselines (HKS, WKS).
//
//   stiffness L: L_ij = −½ (cot α_ij + cot β_ij) for an edge ij, L_ii = −Σ_j L_ij   (symmetric, positive semi-definite)
//   lumped mass M: M_ii = ⅓ of the area of the triangles at i                         (diagonal, barycentric)
//   L φ = λ M φ, φ M-orthonormal; λ_0 = 0 on each connected component.
//
// Degenerate triangles (CotangentLaplacian.h's rule) add neither stiffness nor mass.
#pragma once

#include "Types.h"

#include <Eigen/SparseCore>

namespace lps
{

using SparseMatrix = Eigen::SparseMatrix<double>;

/// The cotangent stiffness matrix L (n×n); parallelFor runs the cotangents and the columns' sorting concurrently
/// (the result does not depend on it).
SparseMatrix cotangentStiffness(
  const Points& positions, const Triangles& triangles, const ParallelFor& parallelFor = serialFor);

/// The lumped (barycentric) mass: one third of the incident triangles' areas per vertex.
Eigen::VectorXd lumpedMass(const Points& positions, const Triangles& triangles);

struct Eigenpairs
{
  Eigen::VectorXd values;  ///< K eigenvalues, ascending
  Eigen::MatrixXd vectors; ///< n×K, column k the eigenvector of values[k], M-orthonormal
};

/// The K smallest eigenpairs of L φ = λ M φ, by shift-invert Lanczos (Spectra) on a sparse LDLᵀ factorisation of
/// M^{-1/2} L M^{-1/2} − σ I with a small negative shift σ.
/// Throws std::invalid_argument when K < 1 or K ≥ n, or a vertex has zero mass (isolated or only degenerate
/// triangles); std::runtime_error when the factorisation or the iteration fails.
Eigenpairs smallestEigenpairs(
  const Points& positions, const Triangles& triangles, int K, const ProgressCallback& progress = {});

} // namespace lps
