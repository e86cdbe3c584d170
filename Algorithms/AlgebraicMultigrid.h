// Solves a sparse symmetric positive definite system in work linear in its size: conjugate gradients preconditioned
// by a smoothed-aggregation algebraic multigrid V-cycle.
//
// Why: the robust signature's implicit heat steps (M + tL) X = B keep t fixed in surface units, so refining the
// mesh raises the condition number as 1 + tλ_max ∝ n. A Chebyshev expansion then needs a degree ∝ √n, a sparse
// factorisation costs about n^1.4 here; a multigrid hierarchy removes the smooth error on coarse levels and the
// rough error by Jacobi sweeps, so the iterations grow far slower than √n (7, 10, 11 to 1e-8 on icospheres of 10k,
// 41k, 164k vertices; Documentation/robustness.md, "Speed").
//
// The hierarchy (Vaněk, Mandel and Brezina's smoothed aggregation):
//   strength    j is a strong neighbour of i where |a_ij| ≥ θ √(a_ii a_jj)
//   aggregates  a greedy cover: a vertex whose strong neighbours are all free starts an aggregate with them; the
//               rest join a strongly connected aggregate, or start their own; a row without strong neighbours
//               (a diagonal row) joins none: the smoother solves it
//   P₀          the aggregates' indicator columns; P = (I − ω D⁻¹A) P₀, ω = 4 / (3ρ(D⁻¹A))
//   coarse      A_c = PᵀAP, repeated until at most coarsestSize unknowns remain, which a sparse LDLᵀ solves
//   smoother    ν sweeps of Jacobi damped by ω before and after the coarse correction, the same before and after,
//               so that the V-cycle is symmetric and preconditions CG
#pragma once

#include "Types.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <vector>

namespace lps
{

/// Dense blocks of right-hand sides, one column each, stored by rows (the sparse products read a row's columns
/// together).
using RowBlock = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using SparseRowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

struct MultigridOptions
{
  double strengthThreshold = 0.08;  ///< θ in [0, 1)
  Eigen::Index coarsestSize = 1000; ///< levels are added until at most this many unknowns remain (≥ 1)
  int smoothingSweeps = 2;          ///< ν ≥ 1 Jacobi sweeps before and after each coarse correction
  int maximumLevels = 30;           ///< ≥ 1
};

class AlgebraicMultigrid
{
public:
  /// Builds the hierarchy.
  /// Inputs:  A            n×n symmetric positive definite (both triangles stored), n ≥ 1
  ///          options      see MultigridOptions
  ///          parallelFor  runs row ranges concurrently (the results do not depend on it)
  /// Throws std::invalid_argument for a matrix that is not square or has a diagonal entry ≤ 0 or options out of
  /// range; std::runtime_error when the coarsest factorisation fails (A not positive definite).
  AlgebraicMultigrid(const Eigen::SparseMatrix<double>& A, const MultigridOptions& options = {},
    const ParallelFor& parallelFor = serialFor);

  /// z = one V-cycle from 0 applied to r (n×c): a symmetric positive definite approximation of A⁻¹r. Uses the
  /// hierarchy's own work buffers (kept between calls, so that repeated cycles touch no fresh memory): not for
  /// concurrent calls on one object.
  void apply(const RowBlock& r, RowBlock& z) const;

  /// y = A x with the finest level's matrix, over the runner.
  void multiply(const RowBlock& x, RowBlock& y) const;

  Eigen::Index size() const { return this->Finest.rows(); }
  /// Levels in the hierarchy, the finest and the directly solved coarsest included.
  int levelCount() const { return static_cast<int>(this->Levels.size()); }

private:
  using FloatMatrix = Eigen::SparseMatrix<float, Eigen::RowMajor>;
  using FloatBlock = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  /// The V-cycle in single precision: a preconditioner needs no more, and it halves the memory traffic that bounds
  /// its products (CG's own products and sums stay in double).
  struct Level
  {
    FloatMatrix A;
    Eigen::VectorXf inverseDiagonal;
    float jacobiWeight = 0.0f;
    FloatMatrix prolongation; ///< n_l × n_{l+1} (empty on the coarsest level)
    FloatMatrix restriction;  ///< its transpose, by rows
  };
  /// Each level's right-hand side, iterate and scratch blocks (one per level; their storage sized on first use).
  struct Work
  {
    FloatBlock b, x, scratch, residual;
  };
  /// One V-cycle on level `level`: Work[level].x from Work[level].b.
  void cycle(std::size_t level) const;

  SparseRowMatrix Finest;
  std::vector<Level> Levels;
  mutable std::vector<Work> Buffers;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> Coarsest;
  MultigridOptions Options;
  ParallelFor Runner;
};

struct ConjugateGradientResult
{
  int iterations = 0;            ///< the largest over the columns
  double relativeResidual = 0.0; ///< the largest over the columns of ‖b − Ax‖ / ‖b‖ at the end
  bool converged = false;        ///< every column met the tolerance
};

/// CG's four n×c blocks, for a caller that solves many systems of one size: kept, they are not allocated (and
/// their pages not touched afresh) in every solve.
struct ConjugateGradientBuffers
{
  RowBlock r, z, p, q;
};

/// Solves A X = B column by column (each column its own CG coefficients, the products shared).
/// Inputs:  multigrid     the hierarchy of A (its finest matrix is A)
///          b             n×c right-hand sides
///          x             n×c initial guess on input (e.g. 0, or the previous solution), the solution on return
///          tolerance     stop when ‖b − Ax‖ ≤ tolerance ‖b‖ in every column (> 0); a zero column stays x = 0
///          maxIterations ≥ 1
///          buffers       work blocks to reuse (nullptr: the solve's own)
/// Output:  ConjugateGradientResult (converged false: maxIterations ran out)
ConjugateGradientResult multigridConjugateGradient(const AlgebraicMultigrid& multigrid, const RowBlock& b, RowBlock& x,
  double tolerance, int maxIterations, const ParallelFor& parallelFor = serialFor,
  ConjugateGradientBuffers* buffers = nullptr);

} // namespace lps
