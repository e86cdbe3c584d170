// A resolution-robust 3DLPS and its context: the same shape gives nearly the same values at any triangulation and
// resolution (Documentation/robustness.md measures how nearly, and why each choice was made).
//
// The default 3DLPS counts its scales in edges: σ is a multiple of the mean edge length, each level diffuses by
// about one edge, δ = C − (row-normalised mean of the neighbours) scales with the local squared edge length, and the
// context rings count edge hops. Here every scale is a fraction of the surface area A and every operator carries
// the mass matrix, so that refining the mesh converges to one continuous quantity instead of changing it:
//
//   L  the cotangent stiffness, M the lumped mass, both built once on the input (LaplaceBeltrami.h)
//   C_0 = V
//   for k = 1..m:  C_k = (M + t_k L)^{-1} M C_{k-1}           (an implicit heat step of time t_k, always stable)
//                  δ_k = (C_{k-1} − C_k) / √A = t_k M^{-1} L C_k / √A
//                  h_k = δ_k · n_k   (n_k the unit area-weighted vertex normal of C_k; δ_k is t_k × the mean-
//                                    curvature normal of the smoothed surface: sampling-independent, unitless)
//                  S_k = (max(h_k, 0), max(−h_k, 0))   two non-negative values per level: bulges and hollows apart
//                                    (χ² needs non-negative values; the sign follows the triangles' orientation)
//   the times t_k: rung r = 0..R−1 holds m/R consecutive levels of time diffusionFactor × 4^r × A, so that R
//   factorisations give a ladder whose cumulative time grows roughly geometrically.
//
//   context:  D_0 = S,  D_j = max(0, (M + s L)^{-1} M D_{j−1}),  j = 1..nr,  s = contextDiffusionFactor × A
//             (a heat-kernel average of the signature over a disc of radius about √(4 j s): area-weighted, so it
//             does not depend on how many vertices the disc holds);
//             X_0 = S, X_1 = D_1, X_j = max(0, j D_j − (j−1) D_{j−1}) for j ≥ 2 (bands, the default: the average
//             over the ring between two discs, whose heat "areas" grow as j s, as the default mode's hop rings are
//             rings, not discs) or X_j = D_j (bands off); then, with handedness, the same scales of two more
//             columns (Handedness.h); values (X_0, ..., X_nr), scale-major.
//
// No eigendecomposition. The signature's levels come from one Chebyshev expansion (ChebyshevHeatLadder.h), or,
// where its degree would pass about 1.2 √n, from one sparse LDLᵀ factorisation per rung; from 120k vertices by
// multigrid-preconditioned conjugate gradients (AlgebraicMultigrid.h), whose cost grows about linearly with n; the
// context's steps run on a coarse space (CoarseHeatSpace.h), where they stay linear in coarse coordinates and only the
// outputs D_j are clamped at 0 (the steps of a non-negative signature undershoot 0 by rounding-sized amounts only), or
// exactly on the vertices with one factorisation of M + sL.
#pragma once

#include "HoleCaps.h"
#include "Types.h"

#include <Eigen/SparseCore>

#include <memory>

namespace lps
{

struct RobustSignatureOptions
{
  int numberOfLevels = 16;       ///< m ≥ 1
  double diffusionFactor = 1e-4; ///< time of one implicit step of the first rung, as a fraction of the area (> 0)
  int rungs = 1;                 ///< R ≥ 1, R ≤ m: rung r steps with diffusionFactor × 4^r × A
  bool keepDelta = false;        ///< also return the δ_k vectors
  /// Below multigridFrom vertices (Solver::Automatic): every level from one Chebyshev expansion, its dropped
  /// coefficients summing to at most this fraction of the mesh's extent (ChebyshevHeatLadder.h); where that needs
  /// a degree over max(200, 1.2 √n) (badly shaped triangles, or very fine meshes), or at 0, one sparse LDLᵀ
  /// factorisation per rung instead.
  double solverTolerance = 1e-7;
  /// How the levels' heat steps are solved. Automatic: below multigridFrom vertices as solverTolerance says (the
  /// expansion, else the factorisation); from there on by multigrid CG, whose cost grows about linearly with n where
  /// the factorisation's grows as n^1.4 (Documentation/robustness.md, "Speed").
  enum class Solver
  {
    Automatic,
    Direct,    ///< one sparse LDLᵀ factorisation per rung (exact to rounding)
    Multigrid, ///< conjugate gradients preconditioned by smoothed-aggregation multigrid (AlgebraicMultigrid.h)
  };
  Solver solver = Solver::Automatic;
  /// Automatic switches to multigrid from this many vertices: the break-even with the factorisation on the
  /// Loop-subdivided armadillo lies between its 104k- and 416k-vertex versions.
  std::size_t multigridFrom = 120000;
  /// Each level's multigrid solve stops where ‖tL C_{k−1} − (M + tL) δ_k‖ ≤ this × ‖tL C_{k−1}‖ (in (0, 1)):
  /// 1e-2 gives S within a relative L2 error of about 1e-3 of the factorised levels.
  double multigridTolerance = 1e-2;
};

struct RobustContextOptions
{
  int numberOfScales = 10;       ///< nr ≥ 0: the context holds nr + 1 averages of each level
  double diffusionFactor = 4e-3; ///< time of one averaging step, as a fraction of the area (> 0)
  /// Scales j ≥ 2 hold the band between the discs of scales j − 1 and j, as the default mode's hop rings are rings,
  /// not discs (false: the discs themselves).
  bool bands = true;
  /// The steps on a coarse space of aggregates this far apart, as a fraction of √A (CoarseHeatSpace.h): within
  /// 1–3% of the exact averages at a fraction of the cost; 0: the exact steps on the vertices (one factorisation
  /// of M + sL and nr·m solves).
  double coarseSpacing = 0.015;
  /// Two more values per scale that a reflection swaps: the handedness χ = n·(∇f × ∇g) of the signature's two
  /// halves averaged (Handedness.h; for the robust signature its bulges and its hollows), split into max(χ, 0)
  /// and max(−χ, 0), so that a point and its mirror twin on a symmetric shape differ.
  bool handedness = true;
  /// The handedness values' area-weighted mean as a multiple of the signature's (≥ 0).
  double handednessWeight = 1.0;
};

/// Values per scale of the robust context: m, plus 2 with handedness.
inline int robustContextValuesPerScale(int m, const RobustContextOptions& options)
{
  return m + (options.handedness ? 2 : 0);
}

/// What the robust signature and context need of the mesh: built once, reused by both.
struct RobustOperators
{
  double area = 0.0;             ///< A, the total area of the non-degenerate triangles, caps included
  Eigen::SparseMatrix<double> L; ///< cotangent stiffness of the capped mesh
  Eigen::VectorXd mass;          ///< lumped mass; vertices without area get 1 and no stiffness, so they stay put
  std::size_t masslessVertices = 0;
  /// The small holes capped before L and M were built (HoleCaps.h); L and M cover the input's n vertices, then one
  /// centre per cap.
  HoleCaps caps;
  double holeCapPerimeter = 0.0; ///< the longest loop that was to be capped, in units of √A (findHoleCaps)
  Points cappedPositions;        ///< the capped mesh (capMesh); empty when there is no cap
  Triangles cappedTriangles;

  /// The vertices L and M were built on: n + caps.
  std::size_t size() const { return static_cast<std::size_t>(this->mass.size()); }
  /// n, the input's vertices.
  std::size_t vertexCount() const { return this->size() - this->caps.capCount(); }
  /// The mesh L and M were built on: the capped one, or the input itself when nothing was capped.
  const Points& meshPositions(const Points& input) const
  {
    return this->caps.capCount() > 0 ? this->cappedPositions : input;
  }
  const Triangles& meshTriangles(const Triangles& input) const
  {
    return this->caps.capCount() > 0 ? this->cappedTriangles : input;
  }
};

/// Builds L, M and A on the input with its small holes capped.
/// Inputs:  positions         n×3 finite vertex positions
///          triangles         f×3 corner indices, f ≥ 1
///          parallelFor       runs L's assembly concurrently (the result does not depend on it)
///          holeCapPerimeter  the longest boundary loop capped, in units of √A (findHoleCaps; 0: none)
/// Output:  RobustOperators
/// Throws std::invalid_argument when there are no triangles, a coordinate is NaN or infinite, the total area is
/// 0 (every triangle degenerate) or holeCapPerimeter is negative or not finite. Isolated vertices and vertices of
/// degenerate triangles only: S = 0 there.
RobustOperators buildRobustOperators(const Points& positions, const Triangles& triangles,
  const ParallelFor& parallelFor = serialFor, double holeCapPerimeter = DefaultHoleCapPerimeter);

struct RobustSignatureResult
{
  std::vector<double> levelTimes; ///< t_k / A, k = 1..m
  double area = 0.0;              ///< A (δ and S are divided by √A)
  double seconds = 0.0;           ///< wall time, factorisations included
  int chebyshevDegree = 0;        ///< the Chebyshev expansion's degree (0: no expansion)
  int multigridIterations = 0;    ///< the most CG iterations of one level's multigrid solve (0: no multigrid)
};

/// The robust 3DLPS.
/// Inputs:  positions, triangles   the input mesh
///          operators              buildRobustOperators(positions, triangles)
///          options                see RobustSignatureOptions
///          signature              caller-allocated n×2m row-major output: signature[i*2m + 2(k−1)] = max(h_k, 0),
///                                 signature[i*2m + 2(k−1) + 1] = max(−h_k, 0)
///          delta                  n×3m row-major δ_k (written when options.keepDelta; else may be nullptr)
///          rowOf                  the output row of vertex i (nullptr: row i)
/// Output:  RobustSignatureResult
/// Throws std::invalid_argument for m < 1, rungs outside [1, m], a diffusionFactor that is not finite and > 0 or
/// operators of another mesh, a multigridTolerance outside (0, 1); std::runtime_error when a factorisation fails or
/// a multigrid solve does not converge; lps::Cancelled when progress returned false.
RobustSignatureResult robustLaplacianPyramidSignature(const Points& positions, const Triangles& triangles,
  const RobustOperators& operators, const RobustSignatureOptions& options, double* signature, double* delta = nullptr,
  const std::int64_t* rowOf = nullptr, const ParallelFor& parallelFor = serialFor,
  const ProgressCallback& progress = {});

/// The robust context of any per-vertex non-negative signature (robust 3DLPS, HKS, WKS, ...).
/// Inputs:  positions, triangles   the mesh (the coarse space follows its edges; handedness needs its normals)
///          operators   buildRobustOperators(positions, triangles)
///          signature   n×m row-major values
///          m           values per vertex, ≥ 1
///          options     see RobustContextOptions
///          context     caller-allocated n×w(nr+1) row-major output, w = robustContextValuesPerScale(m, options):
///                      context[i*w(nr+1) + j*w + k] = X_j(i, k) (bands or discs as options.bands says), the
///                      signature's m values then, with handedness, χ⁺ and χ⁻ at k = m, m + 1; double or float
///                      (computed in double either way)
/// Output:  the averaging time s / A
/// Throws std::invalid_argument for m < 1, nr < 0, a diffusionFactor that is not finite and > 0, a
/// coarseSpacing or handednessWeight that is not finite and ≥ 0, operators of another vertex count or a triangle
/// corner outside the vertices (operators built on other triangles of as many vertices are not detected);
/// std::runtime_error when the factorisation fails; lps::Cancelled when progress returned false.
template<typename Value>
double robustContextSignature(const Points& positions, const Triangles& triangles, const RobustOperators& operators,
  const double* signature, int m, const RobustContextOptions& options, Value* context,
  const ParallelFor& parallelFor = serialFor, const ProgressCallback& progress = {});
extern template double robustContextSignature<double>(const Points&, const Triangles&, const RobustOperators&,
  const double*, int, const RobustContextOptions&, double*, const ParallelFor&, const ProgressCallback&);
extern template double robustContextSignature<float>(const Points&, const Triangles&, const RobustOperators&,
  const double*, int, const RobustContextOptions&, float*, const ParallelFor&, const ProgressCallback&);

} // namespace lps
