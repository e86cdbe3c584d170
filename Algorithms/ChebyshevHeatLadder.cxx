#include "ChebyshevHeatLadder.h"

#include "CotangentLaplacian.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lps
{
namespace
{
/// Quadrature nodes for the coefficients: past twice any degree allowed, so that the aliased terms (those of degree
/// 2N − j) are far below the tolerance.
int nodeCount(int maxDegree)
{
  return std::max(256, 2 * maxDegree + 64);
}
} // namespace

int chebyshevLadderCoefficients(const std::vector<double>& times, double spectralBound, double tolerance, int maxDegree,
  Eigen::MatrixXd& coefficients)
{
  const int m = static_cast<int>(times.size());
  if (m < 1 || !(spectralBound > 0.0) || !(tolerance > 0.0) || maxDegree < 1)
  {
    throw std::invalid_argument("chebyshevLadderCoefficients: needs levels, a bound > 0, a tolerance > 0 and a "
                                "maximum degree >= 1");
  }
  // The tail beyond a degree is summed over coefficients up to 1.5 maxDegree: past that, at a degree the cap
  // admits, they have decayed by ρ^{−maxDegree/2} more.
  const int computed = maxDegree + std::max(32, maxDegree / 2);
  const int nodes = nodeCount(computed);
  // g_k at the Chebyshev nodes λ_i = λ̂ (1 + cos θ_i) / 2.
  Eigen::MatrixXd g(nodes, m);
  Eigen::VectorXd theta(nodes);
  for (int i = 0; i < nodes; ++i)
  {
    theta[i] = M_PI * (i + 0.5) / nodes;
    const double lambda = 0.5 * spectralBound * (1.0 + std::cos(theta[i]));
    double previous = 1.0; // f_0
    for (int k = 0; k < m; ++k)
    {
      const double next = previous / (1.0 + times[k] * lambda);
      g(i, k) = previous - next;
      previous = next;
    }
  }
  // c_j = (2 − [j = 0]) / N Σ_i cos(j θ_i) g(λ_i), the cosines by cos((j+1)θ) = 2 cos θ cos(jθ) − cos((j−1)θ).
  Eigen::MatrixXd all(computed + 1, m);
  Eigen::RowVectorXd previous = Eigen::RowVectorXd::Ones(nodes), current(nodes), next(nodes);
  for (int i = 0; i < nodes; ++i)
  {
    current[i] = std::cos(theta[i]);
  }
  const Eigen::RowVectorXd twiceCos = 2.0 * current;
  for (int j = 0; j <= computed; ++j)
  {
    const Eigen::RowVectorXd& cosine = j == 0 ? previous : current;
    all.row(j) = (j == 0 ? 1.0 : 2.0) / nodes * (cosine * g);
    if (j > 0)
    {
      next = twiceCos.cwiseProduct(current) - previous;
      previous.swap(current);
      current.swap(next);
    }
  }
  // The smallest degree whose dropped tail (up to `computed`) is below the tolerance for every level.
  Eigen::RowVectorXd tail = Eigen::RowVectorXd::Zero(m);
  int degree = -1;
  for (int j = computed; j >= 0; --j)
  {
    if ((tail.array() + all.row(j).array().abs()).maxCoeff() > tolerance)
    {
      degree = j;
      break;
    }
    tail.array() += all.row(j).array().abs();
  }
  if (degree > maxDegree)
  {
    return -1;
  }
  degree = std::max(degree, 1);
  coefficients = all.topRows(degree + 1);
  return degree;
}

double elementSpectralBound(const Points& positions, const Triangles& triangles)
{
  LargeVector<double> cot;
  cornerCotangents(positions, triangles, cot);
  double bound = 0.0;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    const double a = 0.5 * cot[3 * t], b = 0.5 * cot[3 * t + 1], c = 0.5 * cot[3 * t + 2];
    if (a == 0.0 && b == 0.0 && c == 0.0)
    {
      continue; // degenerate: no stiffness, no mass
    }
    const Eigen::RowVector3d p0 = positions.row(triangles(t, 0));
    const double area = 0.5 * (positions.row(triangles(t, 1)) - p0).cross(positions.row(triangles(t, 2)) - p0).norm();
    const double spread = std::sqrt(std::max(0.0, a * a + b * b + c * c - a * b - b * c - c * a));
    bound = std::max(bound, (a + b + c + spread) / (area / 3.0));
  }
  return bound;
}

ChebyshevLadderResult chebyshevHeatLadder(const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& mass,
  const std::vector<double>& times, const Eigen::MatrixXd& positions, double spectralBound, double tolerance,
  int maxDegree, LargeVector<double>& steps, const ParallelFor& parallelFor)
{
  const Eigen::Index n = L.rows();
  if (L.cols() != n || mass.size() != n || positions.rows() != n || positions.cols() != 3)
  {
    throw std::invalid_argument("chebyshevHeatLadder: the matrix, masses and positions disagree in size");
  }
  ChebyshevLadderResult result;
  const int* start = L.outerIndexPtr();
  const int* inner = L.innerIndexPtr();
  const double* value = L.valuePtr();
  const int* count = L.innerNonZeroPtr(); // nullptr when compressed
  // Gershgorin, on M⁻¹L and on its symmetric similar M^{−1/2} L M^{−1/2}: every eigenvalue lies in some disc
  // |λ − a_ii| ≤ Σ_j |a_ij| of either; the smaller of the two bounds holds.
  double rowBound = 0.0, symmetricBound = 0.0;
  for (Eigen::Index i = 0; i < n; ++i)
  {
    double row = 0.0, symmetric = 0.0;
    const int last = count ? start[i] + count[i] : start[i + 1];
    for (int e = start[i]; e < last; ++e)
    {
      row += std::abs(value[e]);
      symmetric += std::abs(value[e]) / std::sqrt(mass[inner[e]]);
    }
    rowBound = std::max(rowBound, row / mass[i]);
    symmetricBound = std::max(symmetricBound, symmetric / std::sqrt(mass[i]));
  }
  result.spectralBound = std::min(rowBound, symmetricBound);
  if (spectralBound > 0.0)
  {
    result.spectralBound = std::min(result.spectralBound, spectralBound);
  }
  if (!(result.spectralBound > 0.0) || !std::isfinite(result.spectralBound))
  {
    return result; // no stiffness anywhere, or an overflow: the direct solver decides
  }
  Eigen::MatrixXd coefficients;
  result.degree = chebyshevLadderCoefficients(times, result.spectralBound, tolerance, maxDegree, coefficients);
  if (result.degree < 0)
  {
    return result;
  }
  const int m = static_cast<int>(times.size());
  const std::size_t width = 3 * static_cast<std::size_t>(m);
  // T_0 = V − its mass-weighted centroid: L annihilates constants, and the expansion's error scales with |V|.
  const Eigen::RowVector3d centroid = (mass.asDiagonal() * positions).colwise().sum() / mass.sum();
  using RowBlock = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
  RowBlock previous = positions.rowwise() - centroid, current(n, 3), next(n, 3);
  steps.assign(static_cast<std::size_t>(n) * width, 0.0);
  const double scale = 2.0 / result.spectralBound;
  // The recurrence's next term on rows [begin, end): out = factor (2/λ̂ M⁻¹L − I) in − subtract.
  auto advance = [&](const RowBlock& in, const RowBlock* subtract, double factor, RowBlock& out, std::size_t begin,
                   std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      const Eigen::Index v = static_cast<Eigen::Index>(i);
      double sum[3] = { 0.0, 0.0, 0.0 };
      const int last = count ? start[i] + count[i] : start[i + 1];
      for (int e = start[i]; e < last; ++e)
      {
        const double* x = in.data() + 3 * static_cast<std::size_t>(inner[e]);
        sum[0] += value[e] * x[0];
        sum[1] += value[e] * x[1];
        sum[2] += value[e] * x[2];
      }
      const double w = scale / mass[v];
      for (int a = 0; a < 3; ++a)
      {
        double y = factor * (w * sum[a] - in(v, a));
        if (subtract)
        {
          y -= (*subtract)(v, a);
        }
        out(v, a) = y;
      }
    }
  };
  // The terms go to the steps a block at a time: one pass over the n×3m steps per block of terms, not per term
  // (that pass, not the sparse product, bounded the speed).
  constexpr int TermsPerBlock = 16;
  LargeVector<double> block(static_cast<std::size_t>(TermsPerBlock) * n * 3);
  int blockStart = 0, blockTerms = 0;
  const std::size_t rows = static_cast<std::size_t>(n);
  auto keep = [&](const RowBlock& term, std::size_t begin, std::size_t end) {
    double* slot = block.data() + static_cast<std::size_t>(blockTerms) * rows * 3;
    std::copy(term.data() + 3 * begin, term.data() + 3 * end, slot + 3 * begin);
  };
  auto flush = [&]() {
    parallelFor(rows, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        double* out = steps.data() + i * width;
        for (int s = 0; s < blockTerms; ++s)
        {
          const double* t = block.data() + (static_cast<std::size_t>(s) * rows + i) * 3;
          for (int k = 0; k < m; ++k)
          {
            const double c = coefficients(blockStart + s, k);
            out[3 * k] += c * t[0];
            out[3 * k + 1] += c * t[1];
            out[3 * k + 2] += c * t[2];
          }
        }
      }
    });
    blockStart += blockTerms;
    blockTerms = 0;
  };
  parallelFor(rows, [&](std::size_t begin, std::size_t end) {
    keep(previous, begin, end);
    advance(previous, nullptr, 1.0, current, begin, end);
  });
  ++blockTerms;
  for (int j = 1; j <= result.degree; ++j)
  {
    if (blockTerms == TermsPerBlock)
    {
      flush();
    }
    const bool last = j == result.degree;
    parallelFor(rows, [&](std::size_t begin, std::size_t end) {
      keep(current, begin, end);
      if (!last)
      {
        advance(current, &previous, 2.0, next, begin, end);
      }
    });
    ++blockTerms;
    std::swap(previous, current);
    std::swap(current, next);
  }
  flush();
  result.done = true;
  return result;
}

} // namespace lps
