#include "RobustSignature.h"

#include "BlockedLdltSolve.h"
#include "ChebyshevHeatLadder.h"
#include "CoarseHeatSpace.h"
#include "LaplaceBeltrami.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace lps
{
namespace
{
using Clock = std::chrono::steady_clock;
using Factor = LdltFactor;
/// Past this degree the factorisation is the cheaper road (Documentation/robustness.md, "Speed").
constexpr int MaxChebyshevDegree = 200;

void requireFactor(const char* name, double factor)
{
  if (!(factor > 0.0) || !std::isfinite(factor))
  {
    throw std::invalid_argument(std::string(name) + " must be a finite number > 0, got " + std::to_string(factor));
  }
}

/// LDLᵀ of M + time·L. The pattern is analysed once per call site; SPD because L is positive semi-definite and
/// every diagonal entry of M is > 0.
void factorise(const RobustOperators& operators, double time, Factor& factor, bool analysed)
{
  // M as its own sparse matrix: L has no diagonal entry at a vertex without stiffness, so diagonal() += would
  // write where no coefficient is stored.
  const Eigen::Index n = operators.mass.size();
  Eigen::SparseMatrix<double> mass(n, n);
  mass.reserve(Eigen::VectorXi::Ones(n));
  for (Eigen::Index i = 0; i < n; ++i)
  {
    mass.insert(i, i) = operators.mass[i];
  }
  const Eigen::SparseMatrix<double> system = time * operators.L + mass;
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
/// 16 columns per pass over the factor spread over the runner (BlockedLdltSolve.h).
void heatStep(const Factor& factor, const Eigen::VectorXd& mass, const Eigen::MatrixXd& in, Eigen::MatrixXd& out,
  const ParallelFor& parallelFor)
{
  out = mass.asDiagonal() * in;
  solveBlocked(factor, out, parallelFor, 16);
}

/// Unit area-weighted vertex normals of positions (n×3, column-major); zero where a vertex has no area.
void vertexNormals(const Eigen::MatrixXd& positions, const Triangles& triangles, Eigen::MatrixXd& normals)
{
  normals.setZero(positions.rows(), 3);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    const Eigen::RowVector3d a = positions.row(triangles(t, 0));
    const Eigen::RowVector3d b = positions.row(triangles(t, 1)), c = positions.row(triangles(t, 2));
    const Eigen::RowVector3d twiceArea = (b - a).cross(c - a);
    for (int c = 0; c < 3; ++c)
    {
      normals.row(triangles(t, c)) += twiceArea;
    }
  }
  for (Eigen::Index i = 0; i < normals.rows(); ++i)
  {
    const double length = normals.row(i).norm();
    normals.row(i) = length > 0.0 ? Eigen::RowVector3d(normals.row(i) / length) : Eigen::RowVector3d::Zero();
  }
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

/// The context's steps in the coarse space's coordinates: y_1 = (M_c + sL_c)⁻¹ PᵀM S, y_j = (M_c + sL_c)⁻¹ M_c
/// y_{j−1}; D_j = max(0, P y_j) on the vertices, then scales as the exact path makes them.
template<typename Value>
void coarseContext(const RobustOperators& operators, const RobustContextOptions& options, int m,
  const Eigen::MatrixXd& signature, Value* context, const ParallelFor& parallelFor, const ProgressCallback& progress)
{
  const CoarseHeatSpace space = buildCoarseHeatSpace(operators.positions, operators.triangles, operators.L,
    operators.mass, options.coarseSpacing * std::sqrt(operators.area), CoarseSupport, parallelFor);
  report(progress, 0.3);
  const Eigen::SparseMatrix<double> system = space.mass + (options.diffusionFactor * operators.area) * space.stiffness;
  Factor factor(system);
  if (factor.info() != Eigen::Success)
  {
    throw std::runtime_error("the sparse LDLT factorisation of the coarse M + sL failed");
  }
  const int nr = options.numberOfScales;
  const Eigen::SparseMatrix<double, Eigen::RowMajor>& P = space.prolongation;
  // y_j for j = 1..nr side by side: coarse column (j−1)·m + k.
  Eigen::MatrixXd coarse(P.cols(), static_cast<Eigen::Index>(m) * nr);
  Eigen::MatrixXd y = P.transpose() * (operators.mass.asDiagonal() * signature);
  for (int j = 1; j <= nr; ++j)
  {
    if (j > 1)
    {
      y = space.mass * y;
    }
    solveBlocked(factor, y, parallelFor, 8);
    coarse.middleCols(static_cast<Eigen::Index>(j - 1) * m, m) = y;
  }
  report(progress, 0.5);
  const std::size_t n = operators.vertexCount;
  const std::size_t width = static_cast<std::size_t>(m) * (nr + 1);
  const Eigen::Index columns = coarse.cols();
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = coarse;
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    std::vector<double> disc(static_cast<std::size_t>(columns));
    for (std::size_t i = begin; i < end; ++i)
    {
      std::fill(disc.begin(), disc.end(), 0.0);
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(P, static_cast<Eigen::Index>(i)); it; ++it)
      {
        const double w = it.value();
        const double* source = rows.data() + it.col() * columns;
        for (Eigen::Index c = 0; c < columns; ++c)
        {
          disc[c] += w * source[c];
        }
      }
      Value* out = context + i * width;
      for (int j = 1; j <= nr; ++j)
      {
        const bool band = options.bands && j > 1;
        for (int k = 0; k < m; ++k)
        {
          const double value = std::max(disc[static_cast<std::size_t>(j - 1) * m + k], 0.0);
          // The previous disc, clamped as the exact path clamps it (bands start at j = 2).
          const double inner = band ? std::max(disc[static_cast<std::size_t>(j - 2) * m + k], 0.0) : 0.0;
          out[static_cast<std::size_t>(j) * m + k] =
            static_cast<Value>(band ? std::max(j * value - (j - 1.0) * inner, 0.0) : value);
        }
      }
    }
  });
  report(progress, 1.0);
}
} // namespace

RobustOperators buildRobustOperators(const Points& positions, const Triangles& triangles)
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
  operators.vertexCount = static_cast<std::size_t>(positions.rows());
  operators.positions = positions;
  operators.triangles = triangles;
  operators.L = cotangentStiffness(positions, triangles);
  operators.mass = lumpedMass(positions, triangles);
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
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  if (operators.vertexCount != n || static_cast<std::size_t>(operators.L.rows()) != n)
  {
    throw std::invalid_argument("the robust operators belong to another mesh");
  }
  if (!signature || (options.keepDelta && !delta))
  {
    throw std::invalid_argument("no output buffer for the signature (or for δ)");
  }
  const Clock::time_point start = Clock::now();
  report(progress, 0.0);
  RobustSignatureResult result;
  result.area = operators.area;
  const double inverseRoot = 1.0 / std::sqrt(operators.area);
  Eigen::MatrixXd current = positions; // column-major n×3: one column per solve
  Eigen::MatrixXd next;
  Eigen::MatrixXd normals;
  Factor factor;
  // Every level's step from one Chebyshev expansion when its degree is moderate, else one factorisation per rung.
  std::vector<double> times;
  LargeVector<double> steps;
  for (int k = 0; k < m; ++k)
  {
    times.push_back(levelTime(options, k, m) * operators.area);
  }
  ChebyshevLadderResult ladder;
  if (options.solverTolerance > 0.0)
  {
    ladder = chebyshevHeatLadder(operators.L, operators.mass, times, current,
      elementSpectralBound(positions, triangles), options.solverTolerance, MaxChebyshevDegree, steps, parallelFor);
  }
  result.chebyshevDegree = ladder.done ? ladder.degree : 0;
  int rung = -1;
  const std::size_t width = 2 * static_cast<std::size_t>(m);
  for (int k = 0; k < m; ++k)
  {
    const int levelRung = rungOf(options, k, m);
    const double relativeTime = levelTime(options, k, m);
    if (ladder.done)
    {
      next.resize(current.rows(), 3);
      for (Eigen::Index i = 0; i < current.rows(); ++i)
      {
        for (int a = 0; a < 3; ++a)
        {
          next(i, a) = current(i, a) - steps[static_cast<std::size_t>(i) * 3 * m + 3 * k + a];
        }
      }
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
    vertexNormals(next, triangles, normals);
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
double robustContextSignature(const RobustOperators& operators, const double* signature, int m,
  const RobustContextOptions& options, Value* context, const ParallelFor& parallelFor, const ProgressCallback& progress)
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
  const std::size_t n = operators.vertexCount;
  const std::size_t width = static_cast<std::size_t>(m) * (nr + 1);
  report(progress, 0.0);
  Eigen::MatrixXd current(static_cast<Eigen::Index>(n), m);
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      for (int k = 0; k < m; ++k)
      {
        current(static_cast<Eigen::Index>(i), k) = signature[i * m + k];
        context[i * width + k] = static_cast<Value>(signature[i * m + k]); // scale 0: the vertex itself
      }
    }
  });
  if (nr == 0)
  {
    return options.diffusionFactor;
  }
  if (options.coarseSpacing > 0.0)
  {
    coarseContext(operators, options, m, current, context, parallelFor, progress);
    return options.diffusionFactor;
  }
  Factor factor;
  factorise(operators, options.diffusionFactor * operators.area, factor, false);
  report(progress, 0.2);
  Eigen::MatrixXd next;
  for (int j = 1; j <= nr; ++j)
  {
    heatStep(factor, operators.mass, current, next, parallelFor);
    // Band j between the discs D_{j−1} and D_j, whose heat "areas" grow as j·s: (j D_j − (j−1) D_{j−1}).
    const bool band = options.bands && j > 1;
    const double outer = j, inner = j - 1.0;
    parallelFor(n, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        for (int k = 0; k < m; ++k)
        {
          // An obtuse triangle's negative cotangent can undershoot 0 by rounding-sized amounts; χ² needs ≥ 0.
          const Eigen::Index v = static_cast<Eigen::Index>(i);
          double& disc = next(v, k);
          disc = std::max(disc, 0.0);
          const double value = band ? std::max(outer * disc - inner * current(v, k), 0.0) : disc;
          context[i * width + static_cast<std::size_t>(j) * m + k] = static_cast<Value>(value);
        }
      }
    });
    current.swap(next);
    report(progress, 0.2 + 0.8 * j / nr);
  }
  return options.diffusionFactor;
}

template double robustContextSignature<double>(const RobustOperators&, const double*, int, const RobustContextOptions&,
  double*, const ParallelFor&, const ProgressCallback&);
template double robustContextSignature<float>(const RobustOperators&, const double*, int, const RobustContextOptions&,
  float*, const ParallelFor&, const ProgressCallback&);

} // namespace lps
