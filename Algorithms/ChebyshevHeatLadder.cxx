#include "ChebyshevHeatLadder.h"

#include "CotangentLaplacian.h"
#include "Vectorised.h"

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

/// Term j of the recurrence on rows [begin, end): out = factor (rowScale ⊙ (L in) − in) − subtract (subtract may be
/// nullptr), the terms n×3 row-major, L column-compressed and symmetric (its column i is row i).
LPS_VECTORISED
void chebyshevTerm(const int* start, const int* inner, const double* value, const int* count, const double* rowScale,
  const double* in, const double* subtract, double factor, double* out, std::size_t begin, std::size_t end)
{
  for (std::size_t i = begin; i < end; ++i)
  {
    double sum[3] = { 0.0, 0.0, 0.0 };
    const int last = count ? start[i] + count[i] : start[i + 1];
    for (int e = start[i]; e < last; ++e)
    {
      const double* x = in + 3 * static_cast<std::size_t>(inner[e]);
      sum[0] += value[e] * x[0];
      sum[1] += value[e] * x[1];
      sum[2] += value[e] * x[2];
    }
    const double w = rowScale[i];
    for (std::size_t a = 0; a < 3; ++a)
    {
      double y = factor * (w * sum[a] - in[3 * i + a]);
      if (subtract)
      {
        y -= subtract[3 * i + a];
      }
      out[3 * i + a] = y;
    }
  }
}

/// levels(r, k) += Σ_s weights(s, k) terms(r, s), s in order, for the rows r in [first, last) of levels (values×m)
/// and terms (values×b), weights b×m, all column-major: each sum in the order of adding the terms one at a time.
/// fresh: levels holds nothing yet (its memory is untouched) and each sum starts from 0.0, as if it had been zeroed.
LPS_VECTORISED
void accumulateTerms(double* __restrict levels, const double* __restrict terms, const double* __restrict weights,
  std::ptrdiff_t values, int b, int m, std::ptrdiff_t first, std::ptrdiff_t last, bool fresh)
{
  constexpr std::ptrdiff_t Chunk = 256; // rows whose b terms stay in the L1/L2 cache while every level takes them
  for (std::ptrdiff_t r0 = first; r0 < last; r0 += Chunk)
  {
    const std::ptrdiff_t r1 = std::min(r0 + Chunk, last);
    for (int k = 0; k < m; ++k)
    {
      double* __restrict out = levels + k * values;
      const double* w = weights + static_cast<std::ptrdiff_t>(k) * b;
      bool start = fresh; // this pass starts the sums from 0.0 (0.0 + x, not x: the sign of a zero x is kept alike)
      int s = 0;
      for (; s + 4 <= b; s += 4, start = false) // four terms per pass over the rows, each added in turn
      {
        const double* t0 = terms + s * values;
        const double* t1 = t0 + values;
        const double* t2 = t1 + values;
        const double* t3 = t2 + values;
        if (start)
        {
          for (std::ptrdiff_t r = r0; r < r1; ++r)
          {
            out[r] = (((0.0 + w[s] * t0[r]) + w[s + 1] * t1[r]) + w[s + 2] * t2[r]) + w[s + 3] * t3[r];
          }
          continue;
        }
        for (std::ptrdiff_t r = r0; r < r1; ++r)
        {
          out[r] = (((out[r] + w[s] * t0[r]) + w[s + 1] * t1[r]) + w[s + 2] * t2[r]) + w[s + 3] * t3[r];
        }
      }
      for (; s < b; ++s, start = false)
      {
        const double* t = terms + s * values;
        for (std::ptrdiff_t r = r0; r < r1; ++r)
        {
          out[r] = (start ? 0.0 : out[r]) + w[s] * t[r];
        }
      }
    }
  }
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
  int maxDegree, LargeBuffer<double>& steps, const ParallelFor& parallelFor)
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
  steps = LargeBuffer<double>(static_cast<std::size_t>(n) * 3 * m); // the first block's pass writes it
  const double scale = 2.0 / result.spectralBound;
  Eigen::VectorXd rowScale(n); // 2/λ̂ M⁻¹, row by row
  for (Eigen::Index i = 0; i < n; ++i)
  {
    rowScale[i] = scale / mass[i];
  }
  const std::size_t rows = static_cast<std::size_t>(n);
  // Term j lives in slot j mod TermsPerBlock of the block (n×3 row-major each), where the recurrence writes it and
  // reads it back for terms j + 1 and j + 2; a full block goes to the steps, as one dense product steps (3n×m) +=
  // terms (3n×b) × coefficients (b×m), before its first slot is written again: one pass over the steps per block
  // of terms, not per term (that pass, not the sparse product, bounded the speed).
  constexpr int TermsPerBlock = 16;
  const Eigen::Index values = 3 * n;
  LargeBuffer<double> block(static_cast<std::size_t>(TermsPerBlock) * static_cast<std::size_t>(values));
  auto slot = [&](int j) { return block.data() + static_cast<std::size_t>(j % TermsPerBlock) * values; };
  // Term j on rows [begin, end): T_1 = A T_0, T_j = 2 A T_{j−1} − T_{j−2}, A = 2/λ̂ M⁻¹L − I.
  auto advance = [&](int j, std::size_t begin, std::size_t end) {
    chebyshevTerm(start, inner, value, count, rowScale.data(), slot(j - 1), j >= 2 ? slot(j - 2) : nullptr,
      j >= 2 ? 2.0 : 1.0, slot(j), begin, end);
  };
  int blockStart = 0;
  auto flush = [&](int blockTerms) {
    const Eigen::MatrixXd weights = coefficients.middleRows(blockStart, blockTerms); // b×m, column-major
    parallelFor(rows, [&](std::size_t begin, std::size_t end) {
      accumulateTerms(steps.data(), block.data(), weights.data(), values, blockTerms, m,
        3 * static_cast<std::ptrdiff_t>(begin), 3 * static_cast<std::ptrdiff_t>(end), blockStart == 0);
    });
    blockStart += blockTerms;
  };
  // T_0 = V − its mass-weighted centroid: L annihilates constants, and the expansion's error scales with |V|.
  const Eigen::RowVector3d centroid = (mass.asDiagonal() * positions).colwise().sum() / mass.sum();
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(slot(0), n, 3) = positions.rowwise() - centroid;
  for (int j = 1; j <= result.degree; ++j)
  {
    if (j % TermsPerBlock == 0)
    {
      flush(TermsPerBlock);
    }
    parallelFor(rows, [&](std::size_t begin, std::size_t end) { advance(j, begin, end); });
  }
  flush(result.degree + 1 - blockStart);
  result.done = true;
  return result;
}

} // namespace lps
