// A ladder of implicit heat steps without a factorisation: every level from one Chebyshev expansion.
//
// The robust signature's levels are C_k = f_k(B) V with B = M⁻¹L and f_k(λ) = Π_{l ≤ k} 1 / (1 + t_l λ), so its
// steps δ_k = C_{k−1} − C_k = g_k(B) V with g_k = f_{k−1} − f_k. All the g_k are smooth on B's spectrum
// [0, λ̂] (λ̂ the smallest of two Gershgorin bounds and elementSpectralBound), so one three-term recurrence T_{j+1}(B)V =
// 2 B̃ T_j(B)V − T_{j−1}(B)V, B̃ = 2B/λ̂ − I, serves every level: δ_k = Σ_j c_kj T_j(B)V, each degree one sparse product
// of L with the n×3 block. The coefficients decay as ρ^{−j}, ρ = x + √(x² − 1), x = 1 + 2/(t λ̂): about 40 terms for the
// robust defaults on a uniform 100k-vertex mesh, against an LDLᵀ factor and 16 solves. Badly shaped triangles
// raise λ̂ and with it the degree; past maxDegree the caller factorises instead (Documentation/robustness.md,
// "Speed").
#pragma once

#include "Types.h"

#include <Eigen/SparseCore>

#include <vector>

namespace lps
{

struct ChebyshevLadderResult
{
  bool done = false;        ///< false: the degree needed exceeds maxDegree; nothing was written
  int degree = 0;           ///< the degree needed for the tolerance
  double spectralBound = 0; ///< λ̂ ≥ the largest eigenvalue of M⁻¹L
};

/// The degree and coefficients alone, without touching the mesh.
/// Inputs:  times        t_1..t_m > 0, in the units of 1/λ
///          spectralBound λ̂ > 0
///          tolerance    the sum of the dropped coefficients' magnitudes, per level, at most this (> 0)
///          maxDegree    ≥ 1
///          coefficients on return (degree+1)×m, column k−1 the coefficients of g_k (the j = 0 term halved)
/// Output:  the degree needed, or −1 when it is more than maxDegree (the tail is summed past maxDegree, over
///          coefficients computed up to 1.5 maxDegree, so a degree just below the cap still meets the tolerance)
int chebyshevLadderCoefficients(const std::vector<double>& times, double spectralBound, double tolerance, int maxDegree,
  Eigen::MatrixXd& coefficients);

/// An upper bound of the largest eigenvalue of M⁻¹L from the triangles: xᵀLx / xᵀMx is a ratio of sums over the
/// triangles, so it is at most the largest ratio of one triangle, λ_max(K_t) / (A_t / 3), with K_t the triangle's
/// 3×3 cotangent stiffness (eigenvalues 0 and a + b + c ± √(a² + b² + c² − ab − bc − ca) for its edge weights
/// a, b, c). About 25% below the Gershgorin bound on a regular mesh (6 / h² against 8 / h²).
/// Inputs:  positions, triangles  the mesh (degenerate triangles, which add neither stiffness nor mass, skipped)
/// Output:  the bound, 0 when every triangle is degenerate
double elementSpectralBound(const Points& positions, const Triangles& triangles);

/// δ_k for k = 1..m.
/// Inputs:  L, mass      cotangent stiffness (symmetric, both triangles stored) and lumped masses (> 0)
///          times        t_1..t_m > 0
///          positions    n×3 V (any translation: it is removed first, as L annihilates constants)
///          spectralBound a known upper bound of λ_max(M⁻¹L) (elementSpectralBound), or 0; the smaller of it and
///                       the Gershgorin bounds is used
///          tolerance, maxDegree  as chebyshevLadderCoefficients
///          steps        on return, when done: level-major, steps[(k−1)·3n + 3i + a] = δ_k(i, a) (a 3n×m
///                       column-major matrix)
///          parallelFor  runs row ranges concurrently
/// Output:  ChebyshevLadderResult
ChebyshevLadderResult chebyshevHeatLadder(const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& mass,
  const std::vector<double>& times, const Eigen::MatrixXd& positions, double spectralBound, double tolerance,
  int maxDegree, LargeBuffer<double>& steps, const ParallelFor& parallelFor = serialFor);

} // namespace lps
