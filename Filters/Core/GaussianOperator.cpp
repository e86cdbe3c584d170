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

/// Uniform grid of cubic cells of side ≥ 3σ: the 3σ ball of a point lies in its cell's 3×3×3 block.
class NeighbourGrid
{
public:
  NeighbourGrid(const Points& positions, double radius)
    : Positions(positions)
  {
    const Eigen::RowVector3d lo = positions.colwise().minCoeff();
    const Eigen::RowVector3d hi = positions.colwise().maxCoeff();
    this->Origin = lo;
    const double extent = (hi - lo).maxCoeff();
    // Cap the cell count per axis at 2^20 so that linear keys fit 64 bits; larger cells stay correct.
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
    this->Order.resize(n);
    std::iota(this->Order.begin(), this->Order.end(), 0);
    std::vector<std::uint64_t> keys(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      keys[i] = this->key(this->cellOf(i));
    }
    std::sort(this->Order.begin(), this->Order.end(), [&](std::int32_t a, std::int32_t b) {
      return keys[a] < keys[b] || (keys[a] == keys[b] && a < b);
    });
    this->SortedKeys.resize(n);
    for (std::size_t k = 0; k < n; ++k)
    {
      this->SortedKeys[k] = keys[this->Order[k]];
    }
  }

  /// Calls visit(j) for every point j in the 27 cells around point i (a superset of its radius ball).
  template <typename Visit>
  void forCandidates(std::size_t i, Visit&& visit) const
  {
    const std::array<std::int64_t, 3> c = this->cellOf(i);
    for (std::int64_t dz = -1; dz <= 1; ++dz)
    {
      const std::int64_t z = c[2] + dz;
      if (z < 0 || z >= this->Dims[2])
      {
        continue;
      }
      for (std::int64_t dy = -1; dy <= 1; ++dy)
      {
        const std::int64_t y = c[1] + dy;
        if (y < 0 || y >= this->Dims[1])
        {
          continue;
        }
        // Cells x-1..x+1 of one row are consecutive keys: one contiguous run of the sorted order.
        const std::uint64_t first = this->key({ std::max<std::int64_t>(c[0] - 1, 0), y, z });
        const std::uint64_t last = this->key({ std::min<std::int64_t>(c[0] + 1, this->Dims[0] - 1), y, z });
        auto begin = std::lower_bound(this->SortedKeys.begin(), this->SortedKeys.end(), first);
        auto end = std::upper_bound(begin, this->SortedKeys.end(), last);
        for (auto it = begin; it != end; ++it)
        {
          visit(static_cast<std::size_t>(this->Order[it - this->SortedKeys.begin()]));
        }
      }
    }
  }

private:
  std::array<std::int64_t, 3> cellOf(std::size_t i) const
  {
    std::array<std::int64_t, 3> c;
    for (int a = 0; a < 3; ++a)
    {
      c[a] = std::clamp<std::int64_t>(
        static_cast<std::int64_t>(std::floor((this->Positions(i, a) - this->Origin[a]) / this->CellSize)), 0,
        this->Dims[a] - 1);
    }
    return c;
  }

  std::uint64_t key(const std::array<std::int64_t, 3>& c) const
  {
    return static_cast<std::uint64_t>((c[2] * this->Dims[1] + c[1]) * this->Dims[0] + c[0]);
  }

  const Points& Positions;
  Eigen::RowVector3d Origin;
  double CellSize = 1.0;
  std::int64_t Dims[3] = { 1, 1, 1 };
  std::vector<std::int32_t> Order;
  std::vector<std::uint64_t> SortedKeys;
};

} // namespace

SparseRows buildGaussianOperator(
  const Points& positions, double sigma, std::size_t maxEntries, const ParallelFor& parallelFor)
{
  if (!(sigma > 0.0) || !std::isfinite(sigma))
  {
    throw std::invalid_argument("the Gaussian sigma must be a finite number > 0, got " + std::to_string(sigma));
  }
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  const double radius = 3.0 * sigma;
  const double radius2 = radius * radius;
  const double inverseTwoSigma2 = 1.0 / (2.0 * sigma * sigma);

  SparseRows G;
  G.rowStart.assign(n + 1, 0);
  if (n == 0)
  {
    return G;
  }
  const NeighbourGrid grid(positions, radius);

  // Pass 1: row sizes, so that the rows are filled in place without per-row allocation.
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      std::int64_t count = 0;
      const Eigen::RowVector3d p = positions.row(i);
      grid.forCandidates(i, [&](std::size_t j) { count += (positions.row(j) - p).squaredNorm() < radius2; });
      G.rowStart[i + 1] = count;
    }
  });
  std::partial_sum(G.rowStart.begin(), G.rowStart.end(), G.rowStart.begin());
  const std::size_t entries = static_cast<std::size_t>(G.rowStart[n]);
  if (entries > maxEntries)
  {
    throw std::length_error("the Gaussian operator would hold " + std::to_string(entries) + " entries (" +
      std::to_string(entries / std::max<std::size_t>(n, 1)) +
      " neighbours per vertex), more than the limit of " + std::to_string(maxEntries) +
      "; use a smaller SigmaFactor or Sigma");
  }
  G.column.resize(entries);
  G.value.resize(entries);

  // Pass 2: weights, sorted by column, normalised by the row sum.
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      const std::int64_t start = G.rowStart[i];
      std::int64_t k = start;
      const Eigen::RowVector3d p = positions.row(i);
      grid.forCandidates(i, [&](std::size_t j) {
        if ((positions.row(j) - p).squaredNorm() < radius2)
        {
          G.column[k++] = static_cast<std::int32_t>(j);
        }
      });
      std::sort(G.column.begin() + start, G.column.begin() + k);
      double sum = 0.0;
      for (std::int64_t e = start; e < k; ++e)
      {
        const double w = std::exp(-(positions.row(G.column[e]) - p).squaredNorm() * inverseTwoSigma2);
        G.value[e] = w;
        sum += w;
      }
      for (std::int64_t e = start; e < k; ++e)
      {
        G.value[e] /= sum;
      }
    }
  });
  return G;
}

void applyRows(const SparseRows& G, const Points& in, Points& out, const ParallelFor& parallelFor)
{
  const std::size_t n = G.rows();
  out.resize(static_cast<Eigen::Index>(n), 3);
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
      for (std::int64_t e = G.rowStart[i]; e < G.rowStart[i + 1]; ++e)
      {
        sum += G.value[e] * in.row(G.column[e]);
      }
      out.row(static_cast<Eigen::Index>(i)) = sum;
    }
  });
}

} // namespace lps
