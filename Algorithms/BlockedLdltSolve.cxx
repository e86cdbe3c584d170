#include "BlockedLdltSolve.h"

#include "Vectorised.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace lps
{
namespace
{
using RowBlock = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// L Y = Y (L unit lower, column-compressed: its diagonal is implicit), then Y ← D⁻¹ Y, then Lᵀ Y = Y, on the n
/// rows of c values of a row-major block: the order of Eigen's solveInPlace for each column. Width > 0 fixes c at
/// compile time, so that the row updates unroll and vectorise (the coarse context's solves: 1.4× faster).
template<int Width>
LPS_VECTORISED void solveRows(Eigen::Index n, Eigen::Index c, const int* start, const int* row, const double* value,
  const int* count, const double* inverseD, double* data)
{
  // Row j held in a local copy: yi and yj are rows of one array, and without the copy the compiler must assume they
  // overlap and cannot vectorise the update.
  constexpr int LocalWidth = Width > 0 ? Width : 1;
  double local[LocalWidth];
  for (Eigen::Index j = 0; j < n; ++j)
  {
    const double* yj = data + j * c;
    if (Width > 0)
    {
      std::copy(yj, yj + LocalWidth, local);
      yj = local;
    }
    const int end = count ? start[j] + count[j] : start[j + 1];
    for (int p = start[j]; p < end; ++p)
    {
      if (row[p] == j)
      {
        continue; // a stored diagonal: L is unit lower
      }
      double* yi = data + static_cast<Eigen::Index>(row[p]) * c;
      const double l = value[p];
      for (Eigen::Index k = 0; k < c; ++k)
      {
        yi[k] -= l * yj[k];
      }
    }
  }
  for (Eigen::Index j = 0; j < n; ++j)
  {
    double* yj = data + j * c;
    for (Eigen::Index k = 0; k < c; ++k)
    {
      yj[k] = inverseD[j] * yj[k];
    }
  }
  for (Eigen::Index j = n - 1; j >= 0; --j)
  {
    double* yj = data + j * c;
    double* target = Width > 0 ? local : yj; // accumulated locally, for the same reason
    if (Width > 0)
    {
      std::copy(yj, yj + LocalWidth, local);
    }
    const int end = count ? start[j] + count[j] : start[j + 1];
    for (int p = start[j]; p < end; ++p)
    {
      if (row[p] == j)
      {
        continue;
      }
      const double* yi = data + static_cast<Eigen::Index>(row[p]) * c;
      const double l = value[p];
      for (Eigen::Index k = 0; k < c; ++k)
      {
        target[k] -= l * yi[k];
      }
    }
    if (Width > 0)
    {
      std::copy(local, local + LocalWidth, yj);
    }
  }
}

/// solveRows on L's arrays (innerNonZeroPtr is nullptr when L is compressed).
template<int Width>
void solveBlock(const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& inverseD, RowBlock& y)
{
  solveRows<Width>(L.outerSize(), Width > 0 ? Width : y.cols(), L.outerIndexPtr(), L.innerIndexPtr(), L.valuePtr(),
    L.innerNonZeroPtr(), inverseD.data(), y.data());
}

/// solveBlock for a block padded to an even width ≤ 32, the width fixed at compile time; false for other widths.
template<int Width = 2>
bool solveFixedWidth(const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& inverseD, RowBlock& y)
{
  if (y.cols() == Width)
  {
    solveBlock<Width>(L, inverseD, y);
    return true;
  }
  if constexpr (Width < 32)
  {
    return solveFixedWidth<Width + 2>(L, inverseD, y);
  }
  return false;
}
} // namespace

void solveBlocked(const LdltFactor& factor, Eigen::MatrixXd& columns, const ParallelFor& parallelFor, int blockColumns)
{
  const Eigen::SparseMatrix<double>& L = factor.matrixL().nestedExpression();
  const Eigen::Index n = L.rows();
  if (columns.rows() != n || blockColumns < 1)
  {
    throw std::invalid_argument("solveBlocked: " + std::to_string(columns.rows()) + " rows for a factor of " +
      std::to_string(n) + ", block of " + std::to_string(blockColumns) + " columns");
  }
  const Eigen::VectorXd inverseD = factor.vectorD().cwiseInverse();
  const Eigen::Index c = columns.cols();
  if (c == 0)
  {
    return;
  }
  // As few blocks as blockColumns allows, of equal widths (34 columns in blocks of up to 18: 17 and 17, not 18 and
  // 16), each padded with zero columns to an even width that a fixed-width kernel serves.
  const Eigen::Index blocks = (c + blockColumns - 1) / blockColumns;
  const Eigen::Index balanced = (c + blocks - 1) / blocks;
  const Eigen::Index padded = balanced + (balanced % 2);
  const auto& P = factor.permutationP();
  const auto& Pinv = factor.permutationPinv();
  parallelFor(static_cast<std::size_t>(blocks), [&](std::size_t begin, std::size_t end) {
    for (std::size_t b = begin; b < end; ++b)
    {
      const Eigen::Index first = static_cast<Eigen::Index>(b) * balanced;
      const Eigen::Index width = std::min<Eigen::Index>(balanced, c - first);
      RowBlock y = RowBlock::Zero(n, padded);
      if (P.size() > 0)
      {
        y.leftCols(width) = P * columns.middleCols(first, width);
      }
      else
      {
        y.leftCols(width) = columns.middleCols(first, width);
      }
      if (L.nonZeros() > 0)
      {
        if (!solveFixedWidth(L, inverseD, y))
        {
          solveBlock<0>(L, inverseD, y);
        }
      }
      else
      {
        y = inverseD.asDiagonal() * y;
      }
      if (P.size() > 0)
      {
        columns.middleCols(first, width) = Pinv * y.leftCols(width);
      }
      else
      {
        columns.middleCols(first, width) = y.leftCols(width);
      }
    }
  });
}

} // namespace lps
