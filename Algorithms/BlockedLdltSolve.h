// Many right-hand sides through one sparse LDLᵀ factor, a block of columns per pass over the factor.
//
// Eigen's SimplicialLDLT::solve walks its factor once per column; at 100k vertices that factor holds 5.5M entries
// (66 MB) and every column reads it twice, so the solves are bound by memory bandwidth. Here each pass over L
// updates a block of columns stored row by row, so that one read of an entry of L serves the whole block: the same
// operations per column, in the same order, as Eigen's solve.
#pragma once

#include "Types.h"

#include <Eigen/SparseCholesky>

namespace lps
{

using LdltFactor = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>;

/// Solves A X = B for every column of B in place, A = the matrix factor was computed on.
/// Inputs:  factor       a successful SimplicialLDLT factorisation of an n×n matrix
///          columns      n×c right-hand sides (column-major); on return the solutions
///          parallelFor  runs the blocks concurrently: as few as blockColumns allows, of equal widths (each padded
///                       inside with a zero column to an even width, for the fixed-width kernels)
///          blockColumns the most columns of B one pass over the factor serves, ≥ 1
/// Throws std::invalid_argument when columns has another row count than the factor or blockColumns < 1.
void solveBlocked(const LdltFactor& factor, Eigen::MatrixXd& columns, const ParallelFor& parallelFor = serialFor,
  int blockColumns = 16);

} // namespace lps
