#include "GaussianOperator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

namespace lps
{
namespace
{

/// The indices 0..n-1 ordered by keys[i] (ties by index): LSD radix sort on the bits below keyLimit.
std::vector<std::int32_t> sortByKey(const std::vector<std::uint64_t>& keys, std::uint64_t keyLimit)
{
  const std::size_t n = keys.size();
  std::vector<std::int32_t> order(n), scratch(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    order[i] = static_cast<std::int32_t>(i);
  }
  constexpr int digitBits = 11;
  constexpr std::size_t buckets = std::size_t(1) << digitBits;
  std::vector<std::size_t> count(buckets);
  for (int shift = 0; shift < 64 && (keyLimit - 1) >> shift; shift += digitBits)
  {
    std::fill(count.begin(), count.end(), 0);
    for (std::size_t i = 0; i < n; ++i)
    {
      ++count[(keys[i] >> shift) & (buckets - 1)];
    }
    std::size_t sum = 0;
    for (std::size_t& c : count)
    {
      const std::size_t here = c;
      c = sum;
      sum += here;
    }
    for (const std::int32_t i : order) // stable: keeps the order of the previous digits
    {
      scratch[count[(keys[i] >> shift) & (buckets - 1)]++] = i;
    }
    order.swap(scratch);
  }
  return order;
}

/// Points bucketed into a uniform grid of cubic cells of side ≥ 3σ, so that a point's 3σ ball lies in the 3×3×3
/// block of cells around its own. Points are stored sorted by cell (row-major keys: x fastest), with their
/// coordinates copied contiguously, so a block is scanned as at most 9 contiguous runs.
class CellGrid
{
public:
  CellGrid(const Points& positions, double radius)
  {
    const Eigen::RowVector3d lo = positions.colwise().minCoeff();
    const Eigen::RowVector3d hi = positions.colwise().maxCoeff();
    this->Origin = lo;
    const double extent = (hi - lo).maxCoeff();
    // Cap the cell count per axis at 2^20 so that keys fit 64 bits; larger cells only add candidates.
    this->CellSize = std::max(radius, extent / double(1 << 20));
    if (!(this->CellSize > 0.0))
    {
      this->CellSize = 1.0; // all points coincide
    }
    for (int a = 0; a < 3; ++a)
    {
      this->Dims[a] = static_cast<std::int64_t>(std::floor((hi[a] - lo[a]) / this->CellSize)) + 1;
    }

    const std::size_t n = static_cast<std::size_t>(positions.rows());
    std::vector<std::uint64_t> keys(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      keys[i] = this->key(this->cellOf(positions.row(i)));
    }
    const std::uint64_t cellCount = static_cast<std::uint64_t>(this->Dims[0] * this->Dims[1] * this->Dims[2]);
    this->Order = sortByKey(keys, cellCount);
    this->Sorted.resize(3 * n);
    for (std::size_t k = 0; k < n; ++k)
    {
      const std::int32_t i = this->Order[k];
      for (int a = 0; a < 3; ++a)
      {
        this->Sorted[3 * k + a] = positions(i, a);
      }
      if (k == 0 || keys[i] != keys[this->Order[k - 1]])
      {
        this->CellKeys.push_back(keys[i]);
        this->CellStart.push_back(static_cast<std::int64_t>(k));
      }
    }
    this->CellStart.push_back(static_cast<std::int64_t>(n));
  }

  std::size_t occupiedCells() const { return this->CellKeys.size(); }

  /// The sorted-position ranges [first, last) of the points in the 3×3×3 block around occupied cell c.
  void blockRuns(std::size_t c, std::vector<std::array<std::int64_t, 2>>& runs) const
  {
    runs.clear();
    const std::uint64_t k = this->CellKeys[c];
    const std::int64_t x = static_cast<std::int64_t>(k % this->Dims[0]);
    const std::int64_t y = static_cast<std::int64_t>((k / this->Dims[0]) % this->Dims[1]);
    const std::int64_t z = static_cast<std::int64_t>(k / (this->Dims[0] * this->Dims[1]));
    for (std::int64_t dz = -1; dz <= 1; ++dz)
    {
      for (std::int64_t dy = -1; dy <= 1; ++dy)
      {
        if (z + dz < 0 || z + dz >= this->Dims[2] || y + dy < 0 || y + dy >= this->Dims[1])
        {
          continue;
        }
        const std::uint64_t first = this->key({ std::max<std::int64_t>(x - 1, 0), y + dy, z + dz });
        const std::uint64_t last = this->key({ std::min<std::int64_t>(x + 1, this->Dims[0] - 1), y + dy, z + dz });
        const auto begin = std::lower_bound(this->CellKeys.begin(), this->CellKeys.end(), first);
        const auto end = std::upper_bound(begin, this->CellKeys.end(), last);
        if (begin != end)
        {
          runs.push_back(
            { this->CellStart[begin - this->CellKeys.begin()], this->CellStart[end - this->CellKeys.begin()] });
        }
      }
    }
  }

  std::int64_t cellBegin(std::size_t c) const { return this->CellStart[c]; }
  std::int64_t cellEnd(std::size_t c) const { return this->CellStart[c + 1]; }
  const double* sortedPoint(std::int64_t k) const { return &this->Sorted[3 * k]; }
  std::int32_t original(std::int64_t k) const { return this->Order[k]; }

private:
  std::array<std::int64_t, 3> cellOf(const Eigen::RowVector3d& p) const
  {
    std::array<std::int64_t, 3> c;
    for (int a = 0; a < 3; ++a)
    {
      c[a] = std::clamp<std::int64_t>(
        static_cast<std::int64_t>(std::floor((p[a] - this->Origin[a]) / this->CellSize)), 0, this->Dims[a] - 1);
    }
    return c;
  }

  std::uint64_t key(const std::array<std::int64_t, 3>& c) const
  {
    return static_cast<std::uint64_t>((c[2] * this->Dims[1] + c[1]) * this->Dims[0] + c[0]);
  }

  Eigen::RowVector3d Origin;
  double CellSize = 1.0;
  std::int64_t Dims[3] = { 1, 1, 1 };
  std::vector<std::int32_t> Order;     // sorted position → original index
  std::vector<double> Sorted;          // coordinates in sorted order
  std::vector<std::uint64_t> CellKeys; // occupied cells, ascending
  std::vector<std::int64_t> CellStart; // sorted positions of each occupied cell, plus the end
};

inline double squaredDistance(const double* a, const double* b)
{
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

/// visit(p, x, runs) for every sorted point p that has a row (its original id < rowCount; halo vertices keep an
/// empty row), x its position and runs the sorted-point ranges of its block of cells; cells spread over the runner.
template<typename Visit>
void forEachRow(const CellGrid& grid, std::size_t rowCount, const ParallelFor& parallelFor, const Visit& visit)
{
  parallelFor(grid.occupiedCells(), [&](std::size_t begin, std::size_t end) {
    std::vector<std::array<std::int64_t, 2>> runs;
    for (std::size_t c = begin; c < end; ++c)
    {
      grid.blockRuns(c, runs);
      for (std::int64_t p = grid.cellBegin(c); p < grid.cellEnd(c); ++p)
      {
        if (static_cast<std::size_t>(grid.original(p)) < rowCount)
        {
          visit(p, grid.sortedPoint(p), runs);
        }
      }
    }
  });
}

/// near(q, d2) for every sorted point q of runs, d2 its squared distance to x (the caller keeps those < 9σ²).
template<typename Near>
inline void forEachCandidate(
  const CellGrid& grid, const std::vector<std::array<std::int64_t, 2>>& runs, const double* x, const Near& near)
{
  for (const auto& run : runs)
  {
    for (std::int64_t q = run[0]; q < run[1]; ++q)
    {
      near(q, squaredDistance(x, grid.sortedPoint(q)));
    }
  }
}

} // namespace

SparseRows buildGaussianOperator(
  const Points& positions, double sigma, std::size_t maxEntries, const ParallelFor& parallelFor, std::size_t rowCount)
{
  if (!(sigma > 0.0) || !std::isfinite(sigma))
  {
    throw std::invalid_argument("the Gaussian sigma must be a finite number > 0, got " + std::to_string(sigma));
  }
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  const double radius2 = 9.0 * sigma * sigma;
  const double inverseTwoSigma2 = 1.0 / (2.0 * sigma * sigma);

  SparseRows G;
  G.rowStart.assign(n + 1, 0);
  if (n == 0)
  {
    return G;
  }
  const CellGrid grid(positions, 3.0 * sigma);
  using Runs = std::vector<std::array<std::int64_t, 2>>;

  // Pass 1: row sizes, so that the rows are filled in place, without per-row allocation.
  forEachRow(grid, rowCount, parallelFor, [&](std::int64_t p, const double* x, const Runs& runs) {
    std::int64_t count = 0;
    forEachCandidate(grid, runs, x, [&](std::int64_t, double d2) { count += d2 < radius2; });
    G.rowStart[grid.original(p) + 1] = count;
  });
  std::partial_sum(G.rowStart.begin(), G.rowStart.end(), G.rowStart.begin());
  const std::size_t entries = static_cast<std::size_t>(G.rowStart[n]);
  if (entries > maxEntries)
  {
    throw std::length_error("the Gaussian operator would hold " + std::to_string(entries) + " entries (" +
      std::to_string(entries / std::max<std::size_t>(std::min(n, rowCount), 1)) +
      " neighbours per vertex), more than the limit of " + std::to_string(maxEntries) +
      "; use a smaller SigmaFactor or Sigma");
  }
  G.column.resize(entries);
  G.value.resize(entries);

  // Pass 2: the weights, normalised by their row sum. Columns come in sorted-cell order.
  forEachRow(grid, rowCount, parallelFor, [&](std::int64_t p, const double* x, const Runs& runs) {
    const std::int64_t start = G.rowStart[grid.original(p)];
    std::int64_t k = start;
    forEachCandidate(grid, runs, x, [&](std::int64_t q, double d2) {
      if (d2 < radius2)
      {
        G.column[k] = grid.original(q);
        G.value[k++] = d2;
      }
    });
    // Eigen's vectorised exp (within an ulp or two of std::exp) on the row's squared distances.
    Eigen::Map<Eigen::ArrayXd> row(G.value.data() + start, k - start);
    row = (row * -inverseTwoSigma2).exp();
    row *= 1.0 / row.sum();
  });
  return G;
}

void applyRows(const SparseRows& G, const Points& in, Points& out, const ParallelFor& parallelFor)
{
  const std::size_t n = G.rows();
  out.resize(static_cast<Eigen::Index>(n), 3);
  const double* source = in.data();
  double* target = out.data();
  const std::int64_t* rowStart = G.rowStart.data();
  const std::int32_t* column = G.column.data();
  const double* value = G.value.data();
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      double x = 0.0, y = 0.0, z = 0.0;
      for (std::int64_t e = rowStart[i]; e < rowStart[i + 1]; ++e)
      {
        const double w = value[e];
        const double* p = source + 3 * static_cast<std::size_t>(column[e]);
        x += w * p[0];
        y += w * p[1];
        z += w * p[2];
      }
      target[3 * i] = x;
      target[3 * i + 1] = y;
      target[3 * i + 2] = z;
    }
  });
}

} // namespace lps
