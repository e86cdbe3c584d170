#include "RobustSignature.h"

#include "AlgebraicMultigrid.h"
#include "BlockedLdltSolve.h"
#include "ChebyshevHeatLadder.h"
#include "CoarseHeatSpace.h"
#include "Handedness.h"
#include "LaplaceBeltrami.h"
#include "MeshTopology.h"
#include "Vectorised.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>

namespace lps
{
namespace
{
using Clock = std::chrono::steady_clock;
using Factor = LdltFactor;
/// Past this degree the factorisation is the cheaper road: its cost grows about as n^1.5 on a surface (1.75 s at
/// 100k vertices, 57 s at 1M), the expansion's as degree × n (2.9 ms per term at 100k), and they break even near
/// 1.2 √n terms on the benchmark spheres; never below 200 (Documentation/robustness.md, "Speed").
int maxChebyshevDegree(std::size_t vertices)
{
  return std::max(200, static_cast<int>(1.2 * std::sqrt(static_cast<double>(vertices))));
}

void requireFactor(const char* name, double factor)
{
  if (!(factor > 0.0) || !std::isfinite(factor))
  {
    throw std::invalid_argument(std::string(name) + " must be a finite number > 0, got " + std::to_string(factor));
  }
}

/// The CG iterations one level's multigrid solve may take: the solves above took at most 8 (Documentation/
/// robustness.md, "Speed"); far more means a matrix the hierarchy does not fit, reported as an error.
constexpr int MultigridIterationLimit = 200;

/// M + time·L, SPD because L is positive semi-definite and every diagonal entry of M is > 0. M as its own sparse
/// matrix: L has no diagonal entry at a vertex without stiffness, so diagonal() += would write where no
/// coefficient is stored.
Eigen::SparseMatrix<double> heatSystem(const RobustOperators& operators, double time)
{
  const Eigen::Index n = operators.mass.size();
  Eigen::SparseMatrix<double> mass(n, n);
  mass.reserve(Eigen::VectorXi::Ones(n));
  for (Eigen::Index i = 0; i < n; ++i)
  {
    mass.insert(i, i) = operators.mass[i];
  }
  return time * operators.L + mass;
}

/// LDLᵀ of M + time·L. The pattern is analysed once per call site.
void factorise(const RobustOperators& operators, double time, Factor& factor, bool analysed)
{
  const Eigen::SparseMatrix<double> system = heatSystem(operators, time);
  if (!analysed)
  {
    factor.analyzePattern(system);
  }
  factor.factorize(system);
  if (factor.info() != Eigen::Success)
  {
    throw std::runtime_error("the sparse LDLT factorisation of M + tL failed (time " + std::to_string(time) + ")");
  }
}

/// Solves (M + tL) X = M B for the columns of B (n×c, column-major): one factor, many right-hand sides, blocks of
/// at most 16 columns per pass over the factor spread over the runner (BlockedLdltSolve.h).
void heatStep(const Factor& factor, const Eigen::VectorXd& mass, const Eigen::MatrixXd& in, Eigen::MatrixXd& out,
  const ParallelFor& parallelFor)
{
  out = mass.asDiagonal() * in;
  solveBlocked(factor, out, parallelFor, 16);
}

/// Unit area-weighted vertex normals of positions (n×3, column-major); zero where a vertex has no area. Each
/// triangle's cross product is computed once (into crosses, f×3), then each vertex sums its triangles' in triangle
/// order (the incidence table's order), both over the runner.
void vertexNormals(const Eigen::MatrixXd& positions, const Triangles& triangles, const MeshTopology& topology,
  Eigen::MatrixXd& normals, Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>& crosses,
  const ParallelFor& parallelFor)
{
  normals.resize(positions.rows(), 3);
  crosses.resize(triangles.rows(), 3);
  parallelFor(static_cast<std::size_t>(triangles.rows()), [&](std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f)
    {
      const Eigen::Index t = static_cast<Eigen::Index>(f);
      const Eigen::RowVector3d a = positions.row(triangles(t, 0));
      const Eigen::RowVector3d b = positions.row(triangles(t, 1)), c = positions.row(triangles(t, 2));
      crosses.row(t) = (b - a).cross(c - a);
    }
  });
  const SparseRows& incident = topology.vertexTriangles;
  parallelFor(static_cast<std::size_t>(positions.rows()), [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v)
    {
      Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
      for (std::int64_t e = incident.rowStart[v]; e < incident.rowStart[v + 1]; ++e)
      {
        sum += crosses.row(incident.column[e]);
      }
      const double length = sum.norm();
      normals.row(static_cast<Eigen::Index>(v)) = length > 0.0 ? Eigen::RowVector3d(sum / length) : sum;
    }
  });
}

int rungOf(const RobustSignatureOptions& options, int k, int m)
{
  return static_cast<int>(static_cast<long long>(k) * options.rungs / m);
}

/// t_k / A of level k (0-based): rung r steps with diffusionFactor × 4^r.
double levelTime(const RobustSignatureOptions& options, int k, int m)
{
  return options.diffusionFactor * std::pow(4.0, rungOf(options, k, m));
}

void report(const ProgressCallback& progress, double fraction)
{
  if (progress && !progress(fraction))
  {
    throw Cancelled();
  }
}

/// The support of the coarse space's weights, in seed spacings (Documentation/robustness.md, "Speed").
constexpr double CoarseSupport = 1.5;

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The signature's columns and, when given, more columns beside them (the handedness) as one n×c matrix to read,
/// without copying them into one: all of them then share each pass of the solves over the factor.
struct SideBySide
{
  const Eigen::Map<const RowMajorMatrix>& left;
  const Eigen::MatrixXd* right = nullptr;

  Eigen::Index rows() const { return this->left.rows(); }
  Eigen::Index cols() const { return this->left.cols() + (this->right ? this->right->cols() : 0); }
  double operator()(Eigen::Index i, Eigen::Index k) const
  {
    return k < this->left.cols() ? this->left(i, k) : (*this->right)(i, k - this->left.cols());
  }
  Eigen::MatrixXd dense() const
  {
    Eigen::MatrixXd out(this->rows(), this->cols());
    out.leftCols(this->left.cols()) = this->left;
    if (this->right)
    {
      out.rightCols(this->right->cols()) = *this->right;
    }
    return out;
  }
};

/// Scale j's value from the clamped discs D_j and D_{j−1}: with bands, from j = 2, the band between them, whose heat
/// "areas" grow as j·s, max(0, j D_j − (j−1) D_{j−1}); else the disc D_j.
inline double scaleValue(bool bands, int j, double disc, double previous)
{
  return bands && j > 1 ? std::max(j * disc - (j - 1.0) * previous, 0.0) : disc;
}

/// Scales 1..nr of the vertices [begin, end) from the coarse steps y_1..y_nr (coarse: one row per aggregate, its
/// c·nr values y_j(k) at (j−1)·c + k): D_j = max(0, P y_j), P's rows compressed (rowStart, column, weight), written
/// as HeatAverages::scales writes them (bands from j = 2 when bands is set). disc: room for c·nr values.
template<typename Value>
LPS_VECTORISED void prolongScales(const int* rowStart, const int* column, const double* weight, const double* coarse,
  int c, int nr, bool bands, Value* context, std::size_t width, std::size_t stride, std::size_t offset,
  std::size_t begin, std::size_t end, double* __restrict disc)
{
  const std::ptrdiff_t columns = static_cast<std::ptrdiff_t>(c) * nr;
  for (std::size_t i = begin; i < end; ++i)
  {
    for (std::ptrdiff_t k = 0; k < columns; ++k)
    {
      disc[k] = 0.0;
    }
    for (int e = rowStart[i]; e < rowStart[i + 1]; ++e)
    {
      const double w = weight[e];
      const double* __restrict source = coarse + static_cast<std::ptrdiff_t>(column[e]) * columns;
      for (std::ptrdiff_t k = 0; k < columns; ++k)
      {
        disc[k] += w * source[k];
      }
    }
    for (int j = 1; j <= nr; ++j)
    {
      const double* current = disc + static_cast<std::ptrdiff_t>(j - 1) * c;
      const double* previous = j > 1 ? current - c : current; // D_{j−1}, clamped as the exact path clamps it
      Value* out = context + i * width + static_cast<std::size_t>(j) * stride + offset;
      for (int k = 0; k < c; ++k)
      {
        out[k] = static_cast<Value>(scaleValue(bands, j, std::max(current[k], 0.0), std::max(previous[k], 0.0)));
      }
    }
  }
}

/// The context's averaging step H = (M + sL)⁻¹M, built once and applied to any columns: on the coarse space
/// (CoarseHeatSpace.h: H ≈ P (M_c + sL_c)⁻¹ PᵀM, and the steps stay in coarse coordinates) or exactly on the
/// vertices.
class HeatAverages
{
public:
  HeatAverages(const Points& positions, const Triangles& triangles, const RobustOperators& operators,
    const RobustContextOptions& options, const ParallelFor& parallelFor)
    : Operators(operators)
    , Run(parallelFor)
    , Coarse(options.coarseSpacing > 0.0)
  {
    const double time = options.diffusionFactor * operators.area;
    if (this->Coarse)
    {
      this->Space = buildCoarseHeatSpace(positions, triangles, operators.L, operators.mass,
        options.coarseSpacing * std::sqrt(operators.area), CoarseSupport, parallelFor);
      this->Solver.compute(this->Space.mass + time * this->Space.stiffness);
      if (this->Solver.info() != Eigen::Success)
      {
        throw std::runtime_error("the sparse LDLT factorisation of the coarse M + sL failed");
      }
    }
    else
    {
      factorise(operators, time, this->Solver, false);
    }
  }

  /// H^steps u, unclamped.
  template<typename Matrix>
  Eigen::MatrixXd smooth(const Matrix& u, int steps) const
  {
    if (this->Coarse)
    {
      return this->Space.prolongation * this->coarseSteps(u, steps, [](int, const Eigen::MatrixXd&) {});
    }
    Eigen::MatrixXd current = u, next;
    for (int j = 1; j <= steps; ++j)
    {
      heatStep(this->Solver, this->Operators.mass, current, next, this->Run);
      current.swap(next);
    }
    return current;
  }

  /// Scales 0..nr of the c columns of u (X_0 = u, X_1 = D_1, X_j = band or disc j) into
  /// context[i*width + j*stride + offset + k], k < c, with D_j = max(0, H D_{j−1}), D_0 = u.
  template<typename Value>
  void scales(const SideBySide& u, int nr, bool bands, Value* context, std::size_t width, std::size_t stride,
    std::size_t offset, const ProgressCallback& progress) const
  {
    const std::size_t n = this->Operators.vertexCount(); // the rows written; the caps' rows after them are not
    const std::size_t size = this->Operators.size();
    const Eigen::Index c = u.cols();
    this->Run(n, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        for (Eigen::Index k = 0; k < c; ++k)
        {
          context[i * width + offset + k] = static_cast<Value>(u(static_cast<Eigen::Index>(i), k));
        }
      }
    });
    if (nr == 0)
    {
      return;
    }
    if (this->Coarse)
    {
      this->coarseScales(u, nr, bands, context, width, stride, offset, progress);
      return;
    }
    Eigen::MatrixXd current = u.dense(), next;
    for (int j = 1; j <= nr; ++j)
    {
      heatStep(this->Solver, this->Operators.mass, current, next, this->Run);
      this->Run(size, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
        {
          for (Eigen::Index k = 0; k < c; ++k)
          {
            // An obtuse triangle's negative cotangent can undershoot 0 by rounding-sized amounts; χ² needs ≥ 0.
            const Eigen::Index v = static_cast<Eigen::Index>(i);
            next(v, k) = std::max(next(v, k), 0.0);
            if (i < n)
            {
              context[i * width + static_cast<std::size_t>(j) * stride + offset + static_cast<std::size_t>(k)] =
                static_cast<Value>(scaleValue(bands, j, next(v, k), current(v, k)));
            }
          }
        }
      });
      current.swap(next);
      report(progress, static_cast<double>(j) / nr);
    }
  }

private:
  /// PᵀM u, in the order and rounding of Eigen's Pᵀ (M u) (each coarse value summed over its vertices ascending)
  /// without its n×c temporary, the aggregates over the runner.
  template<typename Matrix>
  Eigen::MatrixXd restricted(const Matrix& u) const
  {
    const Eigen::SparseMatrix<double>& byAggregate = this->Space.prolongationByAggregate;
    const Eigen::VectorXd& mass = this->Operators.mass;
    const Eigen::Index c = u.cols();
    Eigen::MatrixXd y = Eigen::MatrixXd::Zero(byAggregate.cols(), c);
    this->Run(static_cast<std::size_t>(byAggregate.cols()), [&](std::size_t begin, std::size_t end) {
      for (std::size_t a = begin; a < end; ++a)
      {
        const Eigen::Index column = static_cast<Eigen::Index>(a);
        for (Eigen::SparseMatrix<double>::InnerIterator it(byAggregate, column); it; ++it)
        {
          const Eigen::Index i = it.row();
          for (Eigen::Index k = 0; k < c; ++k)
          {
            y(column, k) += it.value() * (mass[i] * u(i, k));
          }
        }
      }
    });
    return y;
  }

  /// The coarse coordinates y_1 = (M_c + sL_c)⁻¹ PᵀM u, y_j = (M_c + sL_c)⁻¹ M_c y_{j−1}, j = 1..steps, each
  /// handed to each(j, y_j); returns y_steps.
  template<typename Matrix, typename Each>
  Eigen::MatrixXd coarseSteps(const Matrix& u, int steps, const Each& each) const
  {
    Eigen::MatrixXd y = this->restricted(u);
    for (int j = 1; j <= steps; ++j)
    {
      if (j > 1)
      {
        y = this->Space.mass * y;
      }
      solveBlocked(this->Solver, y, this->Run, 18);
      each(j, y);
    }
    return y;
  }

  /// D_j = max(0, P y_j) back on the vertices, for j = 1..nr, written as scales writes them.
  template<typename Matrix, typename Value>
  void coarseScales(const Matrix& u, int nr, bool bands, Value* context, std::size_t width, std::size_t stride,
    std::size_t offset, const ProgressCallback& progress) const
  {
    const Eigen::SparseMatrix<double, Eigen::RowMajor>& P = this->Space.prolongation;
    const Eigen::Index c = u.cols();
    // y_j for j = 1..nr side by side, row-major for the prolongation: coarse column (j−1)·c + k.
    const Eigen::Index columns = c * nr;
    LargeVector<double> storage(static_cast<std::size_t>(P.cols() * columns)); // huge pages: 10 MB at any n
    Eigen::Map<RowMajorMatrix> rows(storage.data(), P.cols(), columns);
    this->coarseSteps(u, nr, [&](int j, const Eigen::MatrixXd& y) { rows.middleCols((j - 1) * c, c) = y; });
    report(progress, 0.5);
    if (!P.isCompressed())
    {
      throw std::logic_error("the coarse space's prolongation is not compressed");
    }
    this->Run(this->Operators.vertexCount(), [&](std::size_t begin, std::size_t end) {
      std::vector<double> disc(static_cast<std::size_t>(columns));
      prolongScales(P.outerIndexPtr(), P.innerIndexPtr(), P.valuePtr(), storage.data(), static_cast<int>(c), nr, bands,
        context, width, stride, offset, begin, end, disc.data());
    });
  }

  const RobustOperators& Operators;
  const ParallelFor& Run;
  bool Coarse;
  CoarseHeatSpace Space;
  Factor Solver;
};

/// The handedness part of the context: χ = n · (∇f × ∇g) of f = H² (Σ even columns), g = H² (Σ odd columns)
/// (for the robust signature: its bulges and its hollows, each averaged over two steps), scaled so that its
/// area-weighted mean |χ| is `weight` × the signature's area-weighted mean value; columns max(χ, 0), max(−χ, 0).
template<typename Matrix>
Eigen::MatrixXd handednessColumns(const Points& positions, const Triangles& triangles, const RobustOperators& operators,
  const HeatAverages& averages, const Matrix& signature, double weight)
{
  const Eigen::Index n = signature.rows(), m = signature.cols();
  Eigen::MatrixXd parts = Eigen::MatrixXd::Zero(n, 2);
  for (Eigen::Index k = 0; k < m; ++k)
  {
    parts.col(k % 2) += signature.col(k);
  }
  const Eigen::MatrixXd smooth = averages.smooth(parts, 2);
  const Eigen::VectorXd chi = handedness(positions, triangles, smooth.col(0), smooth.col(1));
  const double meanValue = (operators.mass.transpose() * signature).sum() / (operators.area * m);
  const double meanChi = operators.mass.dot(chi.cwiseAbs()) / operators.area;
  const double scale = meanChi > 0.0 ? weight * meanValue / meanChi : 0.0;
  Eigen::MatrixXd columns(n, 2);
  columns.col(0) = (scale * chi).cwiseMax(0.0);
  columns.col(1) = (-scale * chi).cwiseMax(0.0);
  return columns;
}
/// The n×m values followed by one row per cap: the mean of its rim's rows.
RowMajorMatrix capValues(const HoleCaps& caps, const double* values, std::size_t n, int m)
{
  RowMajorMatrix out(static_cast<Eigen::Index>(n + caps.capCount()), m);
  out.topRows(static_cast<Eigen::Index>(n)) = Eigen::Map<const RowMajorMatrix>(values, static_cast<Eigen::Index>(n), m);
  for (std::size_t c = 0; c < caps.capCount(); ++c)
  {
    const std::int64_t begin = caps.rimStart[c], end = caps.rimStart[c + 1];
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(m);
    for (std::int64_t i = begin; i < end; ++i)
    {
      sum += out.row(caps.rim[static_cast<std::size_t>(i)]);
    }
    out.row(static_cast<Eigen::Index>(n + c)) = sum / static_cast<double>(end - begin);
  }
  return out;
}
} // namespace

RobustOperators buildRobustOperators(
  const Points& positions, const Triangles& triangles, const ParallelFor& parallelFor, double holeCapPerimeter)
{
  if (triangles.rows() == 0)
  {
    throw std::invalid_argument("the mesh has no triangles");
  }
  if (!positions.allFinite())
  {
    throw std::invalid_argument("the mesh has NaN or infinite point coordinates");
  }
  RobustOperators operators;
  operators.caps = findHoleCaps(positions, triangles, holeCapPerimeter);
  operators.holeCapPerimeter = holeCapPerimeter;
  if (operators.caps.capCount() > 0)
  {
    capMesh(positions, triangles, operators.caps, operators.cappedPositions, operators.cappedTriangles);
  }
  const Points& meshPositions = operators.meshPositions(positions);
  const Triangles& meshTriangles = operators.meshTriangles(triangles);
  operators.L = cotangentStiffness(meshPositions, meshTriangles, parallelFor);
  operators.mass = lumpedMass(meshPositions, meshTriangles);
  operators.area = operators.mass.sum();
  if (!(operators.area > 0.0) || !std::isfinite(operators.area))
  {
    throw std::invalid_argument("the surface area is 0 (every triangle is degenerate): the robust signature "
                                "measures its scales in fractions of the area");
  }
  // A vertex without area has no stiffness either (LaplaceBeltrami.h): mass 1 keeps its row of M + tL regular
  // and its position fixed, so that δ = 0 there, as the default mode gives an isolated vertex.
  for (Eigen::Index i = 0; i < operators.mass.size(); ++i)
  {
    if (!(operators.mass[i] > 0.0))
    {
      operators.mass[i] = 1.0;
      ++operators.masslessVertices;
    }
  }
  return operators;
}

RobustSignatureResult robustLaplacianPyramidSignature(const Points& positions, const Triangles& triangles,
  const RobustOperators& operators, const RobustSignatureOptions& options, double* signature, double* delta,
  const std::int64_t* rowOf, const ParallelFor& parallelFor, const ProgressCallback& progress)
{
  const int m = options.numberOfLevels;
  if (m < 1)
  {
    throw std::invalid_argument("the number of levels must be ≥ 1, got " + std::to_string(m));
  }
  if (options.rungs < 1 || options.rungs > m)
  {
    throw std::invalid_argument(
      "the number of rungs must be in [1, levels = " + std::to_string(m) + "], got " + std::to_string(options.rungs));
  }
  requireFactor("the robust diffusion factor", options.diffusionFactor);
  if (!(options.solverTolerance >= 0.0) || !(options.solverTolerance < 1.0))
  {
    throw std::invalid_argument(
      "the solver tolerance must be in [0, 1) (0: direct), got " + std::to_string(options.solverTolerance));
  }
  if (!(options.multigridTolerance > 0.0) || !(options.multigridTolerance < 1.0))
  {
    throw std::invalid_argument(
      "the multigrid tolerance must be in (0, 1), got " + std::to_string(options.multigridTolerance));
  }
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  if (operators.vertexCount() != n)
  {
    throw std::invalid_argument("the robust operators belong to another mesh");
  }
  if (!signature || (options.keepDelta && !delta))
  {
    throw std::invalid_argument("no output buffer for the signature (or for δ)");
  }
  // The levels run on the capped mesh (HoleCaps.h); only the input's n rows are written.
  const Points& meshPositions = operators.meshPositions(positions);
  const Triangles& meshTriangles = operators.meshTriangles(triangles);
  const std::size_t size = operators.size();
  const Clock::time_point start = Clock::now();
  report(progress, 0.0);
  RobustSignatureResult result;
  result.area = operators.area;
  const double inverseRoot = 1.0 / std::sqrt(operators.area);
  Eigen::MatrixXd current = meshPositions; // column-major size×3: one column per solve
  Eigen::MatrixXd next;
  Eigen::MatrixXd normals;
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> crosses;
  Factor factor;
  const MeshTopology topology = buildMeshTopology(size, meshTriangles, parallelFor);
  // Every level's step from one Chebyshev expansion when its degree is moderate, else one factorisation per rung.
  std::vector<double> times;
  LargeBuffer<double> steps;
  for (int k = 0; k < m; ++k)
  {
    times.push_back(levelTime(options, k, m) * operators.area);
  }
  using Solver = RobustSignatureOptions::Solver;
  const bool multigridSolves =
    options.solver == Solver::Multigrid || (options.solver == Solver::Automatic && size >= options.multigridFrom);
  ChebyshevLadderResult ladder;
  if (options.solver == Solver::Automatic && !multigridSolves && options.solverTolerance > 0.0)
  {
    ladder = chebyshevHeatLadder(operators.L, operators.mass, times, current,
      elementSpectralBound(meshPositions, meshTriangles), options.solverTolerance, maxChebyshevDegree(size), steps,
      parallelFor);
  }
  result.chebyshevDegree = ladder.done ? ladder.degree : 0;
  std::unique_ptr<AlgebraicMultigrid> multigrid;
  RowBlock step, right, position; // kept over the levels: no fresh pages per solve
  ConjugateGradientBuffers buffers;
  if (multigridSolves)
  {
    step.setZero(static_cast<Eigen::Index>(size), 3);
  }
  int rung = -1;
  const std::size_t width = 2 * static_cast<std::size_t>(m);
  for (int k = 0; k < m; ++k)
  {
    const int levelRung = rungOf(options, k, m);
    const double relativeTime = levelTime(options, k, m);
    if (ladder.done)
    {
      next.resize(current.rows(), 3);
      const double* step = steps.data() + static_cast<std::size_t>(k) * size * 3;
      parallelFor(size, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
        {
          for (int a = 0; a < 3; ++a)
          {
            const Eigen::Index v = static_cast<Eigen::Index>(i);
            next(v, a) = current(v, a) - step[3 * i + static_cast<std::size_t>(a)];
          }
        }
      });
    }
    else if (multigridSolves)
    {
      // δ_k·√A = C_{k−1} − C_k solves (M + tL) X = tL C_{k−1} = (M + tL) C_{k−1} − M C_{k−1}; the previous level's
      // X starts it (consecutive levels' steps differ little).
      if (levelRung != rung)
      {
        multigrid = std::make_unique<AlgebraicMultigrid>(
          heatSystem(operators, relativeTime * operators.area), MultigridOptions{}, parallelFor);
        rung = levelRung;
      }
      position = current;
      multigrid->multiply(position, right);
      right -= operators.mass.asDiagonal() * position;
      const ConjugateGradientResult solved = multigridConjugateGradient(
        *multigrid, right, step, options.multigridTolerance, MultigridIterationLimit, parallelFor, &buffers);
      if (!solved.converged)
      {
        throw std::runtime_error("the multigrid solve of level " + std::to_string(k + 1) +
          " did not converge (relative residual " + std::to_string(solved.relativeResidual) + ")");
      }
      result.multigridIterations = std::max(result.multigridIterations, solved.iterations);
      next = current - step;
    }
    else
    {
      if (levelRung != rung)
      {
        factorise(operators, relativeTime * operators.area, factor, rung >= 0);
        rung = levelRung;
      }
      heatStep(factor, operators.mass, current, next, parallelFor);
    }
    vertexNormals(next, meshTriangles, topology, normals, crosses, parallelFor);
    parallelFor(n, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        const std::size_t row = rowOf ? static_cast<std::size_t>(rowOf[i]) : i;
        const Eigen::Index v = static_cast<Eigen::Index>(i);
        const Eigen::RowVector3d d = (current.row(v) - next.row(v)) * inverseRoot;
        const Eigen::RowVector3d normal = normals.row(v);
        // δ_k points along the normal where the surface bulges out, against it in a hollow: the sign tells a tip
        // from a pit that |δ_k| alone confuses, and two non-negative parts keep χ² defined.
        const double along = d.dot(normal);
        signature[row * width + 2 * k] = std::max(along, 0.0);
        signature[row * width + 2 * k + 1] = std::max(-along, 0.0);
        if (options.keepDelta)
        {
          for (int a = 0; a < 3; ++a)
          {
            delta[row * 3 * m + 3 * k + a] = d[a];
          }
        }
      }
    });
    current.swap(next);
    result.levelTimes.push_back(relativeTime);
    report(progress, static_cast<double>(k + 1) / m);
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

template<typename Value>
double robustContextSignature(const Points& positions, const Triangles& triangles, const RobustOperators& operators,
  const double* signature, int m, const RobustContextOptions& options, Value* context, const ParallelFor& parallelFor,
  const ProgressCallback& progress)
{
  const int nr = options.numberOfScales;
  if (m < 1 || nr < 0)
  {
    throw std::invalid_argument("the context needs m ≥ 1 values and nr ≥ 0 scales, got m = " + std::to_string(m) +
      ", nr = " + std::to_string(nr));
  }
  requireFactor("the robust context diffusion factor", options.diffusionFactor);
  if (!(options.coarseSpacing >= 0.0) || !std::isfinite(options.coarseSpacing))
  {
    throw std::invalid_argument(
      "the coarse spacing must be a finite number >= 0 (0: exact), got " + std::to_string(options.coarseSpacing));
  }
  if (!(options.handednessWeight >= 0.0) || !std::isfinite(options.handednessWeight))
  {
    throw std::invalid_argument(
      "the handedness weight must be a finite number >= 0, got " + std::to_string(options.handednessWeight));
  }
  const std::size_t n = operators.vertexCount();
  if (static_cast<std::size_t>(positions.rows()) != n)
  {
    throw std::invalid_argument("the robust operators belong to another mesh");
  }
  if (triangles.size() > 0 && (triangles.minCoeff() < 0 || static_cast<std::size_t>(triangles.maxCoeff()) >= n))
  {
    throw std::invalid_argument("a triangle's corner is not one of the " + std::to_string(n) + " vertices");
  }
  const std::size_t stride = static_cast<std::size_t>(robustContextValuesPerScale(m, options));
  const std::size_t width = stride * (nr + 1);
  report(progress, 0.0);
  // The averages run on the capped mesh (HoleCaps.h), a cap's centre holding the mean of its rim's values; only the
  // input's n rows are written.
  const bool capped = operators.caps.capCount() > 0;
  const Points& meshPositions = operators.meshPositions(positions);
  const Triangles& meshTriangles = operators.meshTriangles(triangles);
  RowMajorMatrix withCaps;
  if (capped)
  {
    withCaps = capValues(operators.caps, signature, n, m);
  }
  const Eigen::Map<const RowMajorMatrix> values(
    capped ? withCaps.data() : signature, static_cast<Eigen::Index>(operators.size()), m);
  const HeatAverages averages(meshPositions, meshTriangles, operators, options, parallelFor);
  report(progress, 0.2);
  // The handedness columns go beside the signature's (at k = m, m + 1), through the same solves.
  Eigen::MatrixXd columns;
  if (options.handedness)
  {
    columns = handednessColumns(meshPositions, meshTriangles, operators, averages, values, options.handednessWeight);
  }
  report(progress, 0.25);
  averages.scales(SideBySide{ values, options.handedness ? &columns : nullptr }, nr, options.bands, context, width,
    stride, 0, [&](double f) { return !progress || progress(0.25 + 0.75 * f); });
  report(progress, 1.0);
  return options.diffusionFactor;
}

template double robustContextSignature<double>(const Points&, const Triangles&, const RobustOperators&, const double*,
  int, const RobustContextOptions&, double*, const ParallelFor&, const ProgressCallback&);
template double robustContextSignature<float>(const Points&, const Triangles&, const RobustOperators&, const double*,
  int, const RobustContextOptions&, float*, const ParallelFor&, const ProgressCallback&);

} // namespace lps
