#include "RobustSignature.h"

#include "BlockedLdltSolve.h"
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

void report(const ProgressCallback& progress, double fraction)
{
  if (progress && !progress(fraction))
  {
    throw Cancelled();
  }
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
  int rung = -1;
  const std::size_t width = 2 * static_cast<std::size_t>(m);
  for (int k = 0; k < m; ++k)
  {
    const int levelRung = static_cast<int>(static_cast<long long>(k) * options.rungs / m);
    const double relativeTime = options.diffusionFactor * std::pow(4.0, levelRung);
    if (levelRung != rung)
    {
      factorise(operators, relativeTime * operators.area, factor, rung >= 0);
      rung = levelRung;
    }
    heatStep(factor, operators.mass, current, next, parallelFor);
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

double robustContextSignature(const RobustOperators& operators, const double* signature, int m,
  const RobustContextOptions& options, double* context, const ParallelFor& parallelFor,
  const ProgressCallback& progress)
{
  const int nr = options.numberOfScales;
  if (m < 1 || nr < 0)
  {
    throw std::invalid_argument("the context needs m ≥ 1 values and nr ≥ 0 scales, got m = " + std::to_string(m) +
      ", nr = " + std::to_string(nr));
  }
  requireFactor("the robust context diffusion factor", options.diffusionFactor);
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
        context[i * width + k] = signature[i * m + k]; // scale 0: the vertex itself
      }
    }
  });
  if (nr == 0)
  {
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
          context[i * width + static_cast<std::size_t>(j) * m + k] = value;
        }
      }
    });
    current.swap(next);
    report(progress, 0.2 + 0.8 * j / nr);
  }
  return options.diffusionFactor;
}

} // namespace lps
