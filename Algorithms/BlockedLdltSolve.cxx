#include "BlockedLdltSolve.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace lps
{
namespace
{
using RowBlock = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// L Y = Y (L unit lower, column-compressed: its diagonal is implicit), then Y ← D⁻¹ Y, then Lᵀ Y = Y, on the rows
/// of a row-major block: the order of Eigen's solveInPlace for each column.
void solveBlock(const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& inverseD, RowBlock& y)
{
  const Eigen::Index n = L.outerSize(), c = y.cols();
  const int* start = L.outerIndexPtr();
  const int* row = L.innerIndexPtr();
  const double* value = L.valuePtr();
  const int* count = L.innerNonZeroPtr(); // nullptr when compressed
  double* data = y.data();
  for (Eigen::Index j = 0; j < n; ++j)
  {
    const double* yj = data + j * c;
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
        yj[k] -= l * yi[k];
      }
    }
  }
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
  const std::size_t blocks = static_cast<std::size_t>((c + blockColumns - 1) / blockColumns);
  const auto& P = factor.permutationP();
  const auto& Pinv = factor.permutationPinv();
  parallelFor(blocks, [&](std::size_t begin, std::size_t end) {
    for (std::size_t b = begin; b < end; ++b)
    {
      const Eigen::Index first = static_cast<Eigen::Index>(b) * blockColumns;
      const Eigen::Index width = std::min<Eigen::Index>(blockColumns, c - first);
      RowBlock y =
        P.size() > 0 ? RowBlock(P * columns.middleCols(first, width)) : RowBlock(columns.middleCols(first, width));
      if (L.nonZeros() > 0)
      {
        solveBlock(L, inverseD, y);
      }
      else
      {
        y = inverseD.asDiagonal() * y;
      }
      columns.middleCols(first, width) = P.size() > 0 ? Eigen::MatrixXd(Pinv * y) : Eigen::MatrixXd(y);
    }
  });
}

} // namespace lps
