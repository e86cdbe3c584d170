#include "AlgebraicMultigrid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace lps
{
namespace
{
using Index = Eigen::Index;
using StorageIndex = SparseRowMatrix::StorageIndex;

template<typename Scalar>
using Block = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using FloatBlock = Block<float>;
using FloatMatrix = Eigen::SparseMatrix<float, Eigen::RowMajor>;

/// Partial sums over this many fixed row ranges, added in order: the same dot products whatever the runner.
constexpr std::size_t ReductionChunks = 64;

/// y = A x on rows [begin, end), C columns (0: c at run time; 3, the robust signature's x, y, z, unrolled).
template<int C, typename Scalar>
void multiplyRowRange(const Eigen::SparseMatrix<Scalar, Eigen::RowMajor>& A, const Scalar* x, Scalar* y, Index c,
  std::size_t begin, std::size_t end)
{
  const Index width = C > 0 ? C : c;
  const StorageIndex* start = A.outerIndexPtr();
  const StorageIndex* inner = A.innerIndexPtr();
  const Scalar* value = A.valuePtr();
  for (std::size_t i = begin; i < end; ++i)
  {
    Scalar sum[C > 0 ? C : 16] = {};
    Scalar* out = y + i * width;
    for (Index a0 = 0; a0 < width; a0 += 16)
    {
      const Index a1 = std::min<Index>(width, a0 + 16);
      std::fill(sum, sum + (a1 - a0), Scalar(0));
      for (StorageIndex e = start[i]; e < start[i + 1]; ++e)
      {
        const Scalar* in = x + static_cast<Index>(inner[e]) * width + a0;
        for (Index a = 0; a < a1 - a0; ++a)
        {
          sum[a] += value[e] * in[a];
        }
      }
      std::copy(sum, sum + (a1 - a0), out + a0);
    }
  }
}

/// multiplyRowRange with the column count unrolled where it is 3.
template<typename Scalar>
void multiplyRange(const Eigen::SparseMatrix<Scalar, Eigen::RowMajor>& A, const Scalar* x, Scalar* y, Index c,
  std::size_t begin, std::size_t end)
{
  if (c == 3)
  {
    multiplyRowRange<3, Scalar>(A, x, y, c, begin, end);
  }
  else
  {
    multiplyRowRange<0, Scalar>(A, x, y, c, begin, end);
  }
}

/// y = A x over row ranges.
template<typename Scalar>
void multiplyRows(const Eigen::SparseMatrix<Scalar, Eigen::RowMajor>& A, const Block<Scalar>& x, Block<Scalar>& y,
  const ParallelFor& parallelFor)
{
  const Index c = x.cols();
  y.resize(A.rows(), c);
  parallelFor(static_cast<std::size_t>(A.rows()),
    [&](std::size_t begin, std::size_t end) { multiplyRange(A, x.data(), y.data(), c, begin, end); });
}

/// One damped Jacobi sweep, x ← x + ω D⁻¹ (b − A x), through scratch (x is read whole before it is written).
void jacobiSweep(const FloatMatrix& A, const Eigen::VectorXf& inverseDiagonal, float weight, const FloatBlock& b,
  FloatBlock& x, FloatBlock& scratch, const ParallelFor& parallelFor)
{
  const Index c = x.cols();
  scratch.resize(x.rows(), c);
  parallelFor(static_cast<std::size_t>(A.rows()), [&](std::size_t begin, std::size_t end) {
    multiplyRange(A, x.data(), scratch.data(), c, begin, end);
    for (std::size_t i = begin; i < end; ++i)
    {
      const float w = weight * inverseDiagonal[static_cast<Index>(i)];
      float* out = scratch.data() + i * c;
      const float* rhs = b.data() + i * c;
      const float* old = x.data() + i * c;
      for (Index a = 0; a < c; ++a)
      {
        out[a] = old[a] + w * (rhs[a] - out[a]);
      }
    }
  });
  x.swap(scratch);
}

/// ρ(D⁻¹A) from below by power iterations (D⁻¹A is similar to the symmetric D^{-1/2} A D^{-1/2}), raised by 10%.
double jacobiSpectralRadius(
  const SparseRowMatrix& A, const Eigen::VectorXd& inverseDiagonal, const ParallelFor& parallelFor)
{
  const Index n = A.rows();
  RowBlock x(n, 1), y;
  for (Index i = 0; i < n; ++i)
  {
    // A fixed, rough start vector: it meets the top eigenvectors of any ordering.
    x(i, 0) = 1.0 + 0.5 * std::sin(1.7 * static_cast<double>(i)) + 0.25 * std::cos(0.37 * static_cast<double>(i));
  }
  double estimate = 0.0;
  for (int iteration = 0; iteration < 15; ++iteration)
  {
    const double norm = x.norm();
    if (!(norm > 0.0))
    {
      break;
    }
    x /= norm;
    multiplyRows(A, x, y, parallelFor);
    y.col(0).array() *= inverseDiagonal.array();
    estimate = y.norm();
    x.swap(y);
  }
  return 1.1 * estimate;
}

/// The aggregate of each row (−1: a row without strong neighbours, left to the smoother); count on return.
std::vector<StorageIndex> aggregateRows(
  const SparseRowMatrix& A, const Eigen::VectorXd& diagonal, double theta, Index& count)
{
  const Index n = A.rows();
  const StorageIndex* start = A.outerIndexPtr();
  const StorageIndex* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  const auto strong = [&](Index i, StorageIndex e) {
    const Index j = inner[e];
    return j != i && std::abs(value[e]) >= theta * std::sqrt(diagonal[i] * diagonal[j]);
  };
  std::vector<StorageIndex> aggregate(static_cast<std::size_t>(n), -1);
  std::vector<char> hasStrong(static_cast<std::size_t>(n), 0);
  for (Index i = 0; i < n; ++i)
  {
    for (StorageIndex e = start[i]; e < start[i + 1] && !hasStrong[i]; ++e)
    {
      hasStrong[i] = strong(i, e);
    }
  }
  count = 0;
  // 1: a free row whose strong neighbours are all free starts an aggregate with them.
  for (Index i = 0; i < n; ++i)
  {
    if (aggregate[i] >= 0 || !hasStrong[i])
    {
      continue;
    }
    bool free = true;
    for (StorageIndex e = start[i]; e < start[i + 1] && free; ++e)
    {
      free = !strong(i, e) || aggregate[inner[e]] < 0;
    }
    if (!free)
    {
      continue;
    }
    aggregate[i] = static_cast<StorageIndex>(count);
    for (StorageIndex e = start[i]; e < start[i + 1]; ++e)
    {
      if (strong(i, e))
      {
        aggregate[inner[e]] = static_cast<StorageIndex>(count);
      }
    }
    ++count;
  }
  // 2: the rest join the aggregate of their strongest neighbour from step 1.
  const std::vector<StorageIndex> first = aggregate;
  for (Index i = 0; i < n; ++i)
  {
    if (aggregate[i] >= 0 || !hasStrong[i])
    {
      continue;
    }
    double best = -1.0;
    for (StorageIndex e = start[i]; e < start[i + 1]; ++e)
    {
      if (strong(i, e) && first[inner[e]] >= 0 && std::abs(value[e]) > best)
      {
        best = std::abs(value[e]);
        aggregate[i] = first[inner[e]];
      }
    }
  }
  // 3: rows whose strong neighbours all went elsewhere in step 2 start aggregates with their free neighbours.
  for (Index i = 0; i < n; ++i)
  {
    if (aggregate[i] >= 0 || !hasStrong[i])
    {
      continue;
    }
    aggregate[i] = static_cast<StorageIndex>(count);
    for (StorageIndex e = start[i]; e < start[i + 1]; ++e)
    {
      if (strong(i, e) && aggregate[inner[e]] < 0)
      {
        aggregate[inner[e]] = static_cast<StorageIndex>(count);
      }
    }
    ++count;
  }
  return aggregate;
}

/// P = (I − ω D⁻¹A) P₀, P₀ the aggregates' indicator columns, row by row (each row's columns ascending).
SparseRowMatrix smoothedProlongation(const SparseRowMatrix& A, const Eigen::VectorXd& inverseDiagonal,
  const std::vector<StorageIndex>& aggregate, Index count, double weight, const ParallelFor& parallelFor)
{
  const Index n = A.rows();
  const StorageIndex* start = A.outerIndexPtr();
  const StorageIndex* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  // Row i's entries: its own aggregate's and its neighbours', summed (a handful: a linear search merges them).
  const auto rowEntries = [&](Index i, std::vector<std::pair<StorageIndex, double>>& entries) {
    entries.clear();
    const auto add = [&](StorageIndex column, double v) {
      for (auto& entry : entries)
      {
        if (entry.first == column)
        {
          entry.second += v;
          return;
        }
      }
      entries.emplace_back(column, v);
    };
    if (aggregate[i] >= 0)
    {
      add(aggregate[i], 1.0);
    }
    const double w = weight * inverseDiagonal[i];
    for (StorageIndex e = start[i]; e < start[i + 1]; ++e)
    {
      const StorageIndex a = aggregate[inner[e]];
      if (a >= 0)
      {
        add(a, -w * value[e]);
      }
    }
    std::sort(entries.begin(), entries.end());
  };
  std::vector<StorageIndex> counts(static_cast<std::size_t>(n) + 1, 0);
  parallelFor(static_cast<std::size_t>(n), [&](std::size_t begin, std::size_t end) {
    std::vector<std::pair<StorageIndex, double>> entries;
    for (std::size_t i = begin; i < end; ++i)
    {
      rowEntries(static_cast<Index>(i), entries);
      counts[i + 1] = static_cast<StorageIndex>(entries.size());
    }
  });
  for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i)
  {
    counts[i + 1] += counts[i];
  }
  SparseRowMatrix P(n, count);
  P.resizeNonZeros(counts.back());
  std::copy(counts.begin(), counts.end(), P.outerIndexPtr());
  parallelFor(static_cast<std::size_t>(n), [&](std::size_t begin, std::size_t end) {
    std::vector<std::pair<StorageIndex, double>> entries;
    for (std::size_t i = begin; i < end; ++i)
    {
      rowEntries(static_cast<Index>(i), entries);
      StorageIndex e = counts[i];
      for (const auto& entry : entries)
      {
        P.innerIndexPtr()[e] = entry.first;
        P.valuePtr()[e] = entry.second;
        ++e;
      }
    }
  });
  return P;
}

Eigen::VectorXd diagonalOf(const SparseRowMatrix& A)
{
  Eigen::VectorXd diagonal = A.diagonal();
  for (Index i = 0; i < diagonal.size(); ++i)
  {
    if (!(diagonal[i] > 0.0) || !std::isfinite(diagonal[i]))
    {
      throw std::invalid_argument("the multigrid needs a symmetric positive definite matrix; diagonal entry " +
        std::to_string(i) + " is " + std::to_string(diagonal[i]));
    }
  }
  return diagonal;
}

/// Column dot products Σ_i a(i, c) b(i, c) as fixed partial sums (deterministic for any runner).
Eigen::VectorXd columnDots(const RowBlock& a, const RowBlock& b, const ParallelFor& parallelFor)
{
  const Index n = a.rows(), c = a.cols();
  Eigen::MatrixXd partial = Eigen::MatrixXd::Zero(c, static_cast<Index>(ReductionChunks));
  parallelFor(ReductionChunks, [&](std::size_t begin, std::size_t end) {
    for (std::size_t chunk = begin; chunk < end; ++chunk)
    {
      const Index first = static_cast<Index>(chunk) * n / static_cast<Index>(ReductionChunks);
      const Index last = static_cast<Index>(chunk + 1) * n / static_cast<Index>(ReductionChunks);
      for (Index i = first; i < last; ++i)
      {
        for (Index k = 0; k < c; ++k)
        {
          partial(k, static_cast<Index>(chunk)) += a(i, k) * b(i, k);
        }
      }
    }
  });
  return partial.rowwise().sum();
}

/// y += diag(alpha) applied by columns to x: y(i, c) += alpha(c) x(i, c).
void addScaledColumns(RowBlock& y, const Eigen::VectorXd& alpha, const RowBlock& x, const ParallelFor& parallelFor)
{
  const Index c = y.cols();
  parallelFor(static_cast<std::size_t>(y.rows()), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      for (Index k = 0; k < c; ++k)
      {
        y(static_cast<Index>(i), k) += alpha[k] * x(static_cast<Index>(i), k);
      }
    }
  });
}
} // namespace

AlgebraicMultigrid::AlgebraicMultigrid(
  const Eigen::SparseMatrix<double>& A, const MultigridOptions& options, const ParallelFor& parallelFor)
  : Finest(A)
  , Options(options)
  , Runner(parallelFor)
{
  if (A.rows() != A.cols() || A.rows() < 1)
  {
    throw std::invalid_argument("the multigrid needs a square matrix with at least one row");
  }
  if (!(options.strengthThreshold >= 0.0 && options.strengthThreshold < 1.0) || options.coarsestSize < 1 ||
    options.smoothingSweeps < 1 || options.maximumLevels < 1)
  {
    throw std::invalid_argument("multigrid options out of range (strength threshold in [0, 1), coarsest size, "
                                "smoothing sweeps and levels ≥ 1)");
  }
  this->Finest.makeCompressed();
  // The level being coarsened, in double: the finest matrix itself (not a copy), then the last coarse one.
  SparseRowMatrix coarser;
  const SparseRowMatrix* current = &this->Finest;
  while (true)
  {
    const SparseRowMatrix& fine = *current;
    Level level;
    const Eigen::VectorXd diagonal = diagonalOf(fine);
    const Eigen::VectorXd inverseDiagonal = diagonal.cwiseInverse();
    const double weight = 4.0 / (3.0 * jacobiSpectralRadius(fine, inverseDiagonal, parallelFor));
    level.A = fine.cast<float>();
    level.inverseDiagonal = inverseDiagonal.cast<float>();
    level.jacobiWeight = static_cast<float>(weight);
    const Index n = fine.rows();
    Index count = 0;
    std::vector<StorageIndex> aggregate;
    if (n > options.coarsestSize && this->levelCount() + 1 < options.maximumLevels)
    {
      // Coarse levels' connections are weaker and more numerous: a lower threshold keeps their aggregates large.
      const double theta = this->Levels.empty() ? options.strengthThreshold : 0.5 * options.strengthThreshold;
      aggregate = aggregateRows(fine, diagonal, theta, count);
    }
    if (count == 0 || count > (4 * n) / 5)
    {
      // Small enough, nothing left to coarsen (diagonal rows) or too little gained: solved directly.
      this->Coarsest.compute(Eigen::SparseMatrix<double>(fine));
      if (this->Coarsest.info() != Eigen::Success)
      {
        throw std::runtime_error("the multigrid's coarsest factorisation failed: the matrix is not positive definite");
      }
      this->Levels.push_back(std::move(level));
      break;
    }
    const SparseRowMatrix prolongation =
      smoothedProlongation(fine, inverseDiagonal, aggregate, count, weight, parallelFor);
    const SparseRowMatrix restriction = prolongation.transpose();
    const SparseRowMatrix product = fine * prolongation;
    SparseRowMatrix coarse = restriction * product;
    coarse.makeCompressed();
    level.prolongation = prolongation.cast<float>();
    level.restriction = restriction.cast<float>();
    this->Levels.push_back(std::move(level));
    coarser = std::move(coarse);
    current = &coarser;
  }
  this->Buffers.resize(this->Levels.size());
}

void AlgebraicMultigrid::multiply(const RowBlock& x, RowBlock& y) const
{
  multiplyRows(this->Finest, x, y, this->Runner);
}

void AlgebraicMultigrid::apply(const RowBlock& r, RowBlock& z) const
{
  if (r.rows() != this->size())
  {
    throw std::invalid_argument("the multigrid's right-hand side has " + std::to_string(r.rows()) +
      " rows, its matrix " + std::to_string(this->size()));
  }
  // In single precision the scale matters: the residual is normalised so that its entries stay near 1.
  const double scale = r.cwiseAbs().maxCoeff();
  if (!(scale > 0.0))
  {
    z.setZero(r.rows(), r.cols());
    return;
  }
  this->Buffers[0].b = (r / scale).cast<float>();
  this->cycle(0);
  z = this->Buffers[0].x.cast<double>() * scale;
}

void AlgebraicMultigrid::cycle(std::size_t index) const
{
  const Level& level = this->Levels[index];
  Work& work = this->Buffers[index];
  const FloatBlock& b = work.b;
  FloatBlock& x = work.x;
  if (index + 1 == this->Levels.size())
  {
    x = this->Coarsest.solve(b.cast<double>()).cast<float>();
    return;
  }
  const Index c = b.cols();
  // The first sweep from x = 0 is ω D⁻¹ b.
  x.resize(b.rows(), c);
  const float weight = level.jacobiWeight;
  this->Runner(static_cast<std::size_t>(b.rows()), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      const Index row = static_cast<Index>(i);
      x.row(row) = (weight * level.inverseDiagonal[row]) * b.row(row);
    }
  });
  for (int sweep = 1; sweep < this->Options.smoothingSweeps; ++sweep)
  {
    jacobiSweep(level.A, level.inverseDiagonal, weight, b, x, work.scratch, this->Runner);
  }
  multiplyRows(level.A, x, work.residual, this->Runner);
  work.residual = b - work.residual;
  multiplyRows(level.restriction, work.residual, this->Buffers[index + 1].b, this->Runner);
  this->cycle(index + 1);
  multiplyRows(level.prolongation, this->Buffers[index + 1].x, work.scratch, this->Runner);
  x += work.scratch;
  for (int sweep = 0; sweep < this->Options.smoothingSweeps; ++sweep)
  {
    jacobiSweep(level.A, level.inverseDiagonal, weight, b, x, work.scratch, this->Runner);
  }
}

ConjugateGradientResult multigridConjugateGradient(const AlgebraicMultigrid& multigrid, const RowBlock& b, RowBlock& x,
  double tolerance, int maxIterations, const ParallelFor& parallelFor, ConjugateGradientBuffers* buffers)
{
  if (!(tolerance > 0.0) || maxIterations < 1 || b.rows() != multigrid.size() || x.rows() != b.rows() ||
    x.cols() != b.cols())
  {
    throw std::invalid_argument("multigrid CG: the tolerance must be > 0, the iterations ≥ 1 and x sized as b");
  }
  const Index c = b.cols();
  const Eigen::VectorXd limit = tolerance * columnDots(b, b, parallelFor).cwiseSqrt();
  for (Index k = 0; k < c; ++k)
  {
    if (!(limit[k] > 0.0))
    {
      x.col(k).setZero(); // A x = 0 has the one solution 0
    }
  }
  ConjugateGradientResult result;
  ConjugateGradientBuffers own;
  ConjugateGradientBuffers& work = buffers ? *buffers : own;
  RowBlock &r = work.r, &z = work.z, &p = work.p, &q = work.q;
  multigrid.multiply(x, q);
  r = b - q;
  const auto converged = [&](Eigen::VectorXd& norms) {
    norms = columnDots(r, r, parallelFor).cwiseSqrt();
    bool all = true;
    for (Index k = 0; k < c; ++k)
    {
      all = all && norms[k] <= limit[k];
    }
    return all;
  };
  Eigen::VectorXd norms;
  if (converged(norms))
  {
    result.converged = true;
  }
  else
  {
    multigrid.apply(r, z);
    p = z;
    Eigen::VectorXd rz = columnDots(r, z, parallelFor);
    for (result.iterations = 1; result.iterations <= maxIterations; ++result.iterations)
    {
      multigrid.multiply(p, q);
      const Eigen::VectorXd pq = columnDots(p, q, parallelFor);
      Eigen::VectorXd alpha(c);
      for (Index k = 0; k < c; ++k)
      {
        alpha[k] = pq[k] > 0.0 && rz[k] > 0.0 ? rz[k] / pq[k] : 0.0;
      }
      addScaledColumns(x, alpha, p, parallelFor);
      addScaledColumns(r, -alpha, q, parallelFor);
      if (converged(norms))
      {
        result.converged = true;
        break;
      }
      multigrid.apply(r, z);
      const Eigen::VectorXd next = columnDots(r, z, parallelFor);
      Eigen::VectorXd beta(c);
      for (Index k = 0; k < c; ++k)
      {
        beta[k] = rz[k] > 0.0 ? next[k] / rz[k] : 0.0;
      }
      parallelFor(static_cast<std::size_t>(p.rows()), [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
        {
          for (Index k = 0; k < c; ++k)
          {
            const Index row = static_cast<Index>(i);
            p(row, k) = z(row, k) + beta[k] * p(row, k);
          }
        }
      });
      rz = next;
    }
    result.iterations = std::min(result.iterations, maxIterations);
  }
  for (Index k = 0; k < c; ++k)
  {
    const double bound = limit[k] / tolerance;
    result.relativeResidual = std::max(result.relativeResidual, bound > 0.0 ? norms[k] / bound : 0.0);
  }
  return result;
}

} // namespace lps
