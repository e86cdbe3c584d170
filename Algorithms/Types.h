// Plain data types shared by the core algorithms: no VTK types here.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "IdSpan.h"
#include "LargePageAllocator.h"

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace lps
{

/// n×3 vertex positions, row-major so that a VTK point array maps onto it without reordering.
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// f×3 triangle corner indices into a Points matrix.
using Triangles = Eigen::Matrix<std::int32_t, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// Compressed sparse rows: row i holds entries [rowStart[i], rowStart[i+1]) of column/value.
struct SparseRows
{
  LargeVector<std::int64_t> rowStart; // size rows+1
  LargeVector<std::int32_t> column;
  LargeVector<double> value;

  std::size_t rows() const { return rowStart.empty() ? 0 : rowStart.size() - 1; }
  std::size_t entries() const { return column.size(); }
};

/// Runs body(begin, end) over sub-ranges covering [0, n); sub-ranges may run concurrently.
using RangeBody = std::function<void(std::size_t begin, std::size_t end)>;
using ParallelFor = std::function<void(std::size_t n, const RangeBody& body)>;

/// The default runner: one sub-range on the calling thread.
inline void serialFor(std::size_t n, const RangeBody& body)
{
  if (n > 0)
  {
    body(0, n);
  }
}

/// Progress in [0, 1]; returning false asks the algorithm to stop (it then throws lps::Cancelled).
using ProgressCallback = std::function<bool(double fraction)>;

/// Thrown when a ProgressCallback asked to stop.
struct Cancelled : std::runtime_error
{
  Cancelled()
    : std::runtime_error("cancelled")
  {
  }
};

} // namespace lps
