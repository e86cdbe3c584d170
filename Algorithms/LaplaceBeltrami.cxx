#include "LaplaceBeltrami.h"

#include "CotangentLaplacian.h"

#include <Eigen/SparseCholesky>
#include <Spectra/SymEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace lps
{
namespace
{
/// Spectra's shift-solve operation y = (A − σI)^{-1} x, by one sparse LDLᵀ factorisation.
class ShiftSolve
{
public:
  using Scalar = double;

  explicit ShiftSolve(const SparseMatrix& a)
    : A(a)
  {
  }

  Eigen::Index rows() const { return this->A.rows(); }
  Eigen::Index cols() const { return this->A.cols(); }

  void set_shift(double sigma)
  {
    SparseMatrix shifted = this->A;
    for (Eigen::Index i = 0; i < shifted.rows(); ++i)
    {
      shifted.coeffRef(i, i) -= sigma;
    }
    this->Factor.compute(shifted);
    if (this->Factor.info() != Eigen::Success)
    {
      throw std::runtime_error("the sparse LDLT factorisation of the shifted Laplacian failed");
    }
  }

  void perform_op(const double* in, double* out) const
  {
    Eigen::Map<Eigen::VectorXd>(out, this->A.rows()) =
      this->Factor.solve(Eigen::Map<const Eigen::VectorXd>(in, this->A.rows()));
    if (this->AfterSolve)
    {
      this->AfterSolve(++this->Solves);
    }
  }

  /// Called after every solve with the number of solves so far (the eigensolver's unit of work).
  std::function<void(long)> AfterSolve;

private:
  const SparseMatrix& A;
  Eigen::SimplicialLDLT<SparseMatrix> Factor;
  mutable long Solves = 0;
};
} // namespace

SparseMatrix cotangentStiffness(const Points& positions, const Triangles& triangles, const ParallelFor& parallelFor)
{
  LargeVector<double> cot;
  cornerCotangents(positions, triangles, cot, parallelFor);
  const Eigen::Index n = positions.rows();
  // Compressed columns built directly (Eigen's setFromTriplets took 0.25 s of 2.4M triplets at 100k vertices):
  // each off-diagonal weight lands in its column in triangle order, then each column is sorted by row, stably, and
  // duplicates are summed in that order, as setFromTriplets sums them. The diagonal is summed on its own, in the
  // same order (its first term added to 0 is exact), and placed where its row falls: half the entries to sort.
  struct Entry
  {
    int row;
    double value;
  };
  auto forEachWeight = [&](const auto& body) {
    for (Eigen::Index t = 0; t < triangles.rows(); ++t)
    {
      for (int c = 0; c < 3; ++c)
      {
        // The cotangent at corner c weighs the opposite edge (c+1, c+2).
        const int i = triangles(t, (c + 1) % 3), j = triangles(t, (c + 2) % 3);
        const double w = 0.5 * cot[3 * t + c];
        if (i != j && w != 0.0)
        {
          body(i, j, w);
        }
      }
    }
  };
  std::vector<int> start(static_cast<std::size_t>(n) + 1, 0);
  forEachWeight([&](int i, int j, double) {
    ++start[i + 1]; // (j, i) in column i
    ++start[j + 1];
  });
  for (Eigen::Index v = 0; v < n; ++v)
  {
    start[v + 1] += start[v];
  }
  LargeVector<Entry> entries(
    static_cast<std::size_t>(start[n])); // huge pages: first-touch faults cost more than the fill
  std::vector<double> diagonal(static_cast<std::size_t>(n), 0.0);
  std::vector<int> fill(start.begin(), start.end() - 1);
  forEachWeight([&](int i, int j, double w) {
    // The triplet order of the symmetric assembly: (i, j, −w), (j, i, −w), (i, i, w), (j, j, w).
    entries[fill[j]++] = { i, -w };
    entries[fill[i]++] = { j, -w };
    diagonal[i] += w;
    diagonal[j] += w;
  });
  // A column with any weight has its diagonal too: one more entry than its distinct off-diagonal rows.
  std::vector<int> kept(static_cast<std::size_t>(n) + 1, 0);
  const std::size_t columns = static_cast<std::size_t>(n);
  parallelFor(columns, [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v)
    {
      Entry* first = entries.data() + start[v];
      Entry* last = entries.data() + start[v + 1];
      for (Entry* e = first + 1; e < last; ++e) // insertion sort: stable, and a column holds about 12 entries
      {
        const Entry moving = *e;
        Entry* at = e;
        for (; at > first && (at - 1)->row > moving.row; --at)
        {
          *at = *(at - 1);
        }
        *at = moving;
      }
      Entry* out = first;
      for (Entry* e = first; e != last; ++e)
      {
        if (out != first && (out - 1)->row == e->row)
        {
          (out - 1)->value += e->value;
        }
        else
        {
          *out++ = *e;
        }
      }
      // a count here (the diagonal included), the column's end after the sum below
      kept[v + 1] = static_cast<int>(out - first) + (out != first ? 1 : 0);
    }
  });
  for (Eigen::Index v = 0; v < n; ++v)
  {
    kept[v + 1] += kept[v];
  }
  SparseMatrix L(n, n);
  L.resizeNonZeros(kept[n]);
  parallelFor(columns, [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v)
    {
      L.outerIndexPtr()[v] = kept[v];
      int* row = L.innerIndexPtr() + kept[v];
      double* value = L.valuePtr() + kept[v];
      const int offDiagonal = kept[v + 1] - kept[v] - 1;
      const Entry* e = entries.data() + start[v];
      int k = 0;
      for (; k < offDiagonal && e[k].row < static_cast<int>(v); ++k)
      {
        *row++ = e[k].row;
        *value++ = e[k].value;
      }
      if (offDiagonal >= 0)
      {
        *row++ = static_cast<int>(v);
        *value++ = diagonal[v];
      }
      for (; k < offDiagonal; ++k)
      {
        *row++ = e[k].row;
        *value++ = e[k].value;
      }
    }
  });
  L.outerIndexPtr()[n] = kept[n];
  return L;
}

Eigen::VectorXd lumpedMass(const Points& positions, const Triangles& triangles)
{
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(positions.rows());
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    const Eigen::RowVector3d a = positions.row(triangles(t, 0));
    const Eigen::RowVector3d e1 = positions.row(triangles(t, 1)) - a;
    const Eigen::RowVector3d e2 = positions.row(triangles(t, 2)) - a;
    const double third = e1.cross(e2).norm() / 6.0;
    const double longest2 = std::max({ e1.squaredNorm(), e2.squaredNorm(), (e2 - e1).squaredNorm() });
    if (!(2.0 * 3.0 * third > DegenerateTriangleTolerance * longest2))
    {
      continue; // degenerate: no mass, as it has no stiffness
    }
    for (int c = 0; c < 3; ++c)
    {
      mass[triangles(t, c)] += third;
    }
  }
  return mass;
}

Eigenpairs smallestEigenpairs(
  const Points& positions, const Triangles& triangles, int K, const ProgressCallback& progress)
{
  const Eigen::Index n = positions.rows();
  if (K < 1 || K >= n)
  {
    throw std::invalid_argument("the number of eigenpairs must be in [1, " + std::to_string(n - 1) +
      "] for a mesh of " + std::to_string(n) + " vertices, got " + std::to_string(K));
  }
  const Eigen::VectorXd mass = lumpedMass(positions, triangles);
  Eigen::Index massless = 0;
  for (Eigen::Index i = 0; i < n; ++i)
  {
    massless += !(mass[i] > 0.0);
  }
  if (massless > 0)
  {
    throw std::invalid_argument(std::to_string(massless) +
      " vertices have no area (isolated, or only in "
      "degenerate triangles); remove them (e.g. Clean) before a spectral signature");
  }
  if (progress && !progress(0.05))
  {
    throw Cancelled();
  }
  // The symmetric standard form A = M^{-1/2} L M^{-1/2}: eigenvectors y of A give φ = M^{-1/2} y.
  const Eigen::VectorXd inverseRoot = mass.cwiseSqrt().cwiseInverse();
  const SparseMatrix A = inverseRoot.asDiagonal() * cotangentStiffness(positions, triangles) * inverseRoot.asDiagonal();
  // σ below 0, so that A − σI is positive definite; small against the spectrum (mean diagonal ≈ λ_max / 8).
  const double sigma = -1e-6 * A.diagonal().mean();
  ShiftSolve op(A);
  // A Krylov space of 3K: with 2K + 1, a 9-fold eigenvalue of the sphere lost a copy (K = 26, 2562 vertices).
  const Eigen::Index ncv = std::min<Eigen::Index>(n, std::max<Eigen::Index>(3 * K, 40));
  Spectra::SymEigsShiftSolver<ShiftSolve> solver(op, K, ncv, sigma);
  if (progress && !progress(0.08))
  {
    throw Cancelled();
  }
  // Progress by the work of the solves: the Lanczos factorisation takes ncv of them, each restart ncv − K more,
  // and solve k also orthogonalises against the k before it, so its cost grows as 1 + k/70 (the 100k-vertex
  // sphere, K = 100: 22 ms for the first, 0.3 ms more per solve). On the bunny, that sphere and the cup it
  // converged after ncv + 1 solves (0.08 to 0.9 of the run; the factorisation before is 5%, the Ritz vectors
  // after about 10%). Beyond the expected count progress creeps towards the end instead of stopping.
  const auto work = [](double k) { return k + k * k / 140.0; };
  const double expected = work(static_cast<double>(ncv + 1));
  op.AfterSolve = [&](long solves) {
    const double done = work(static_cast<double>(solves)) / expected;
    const double fraction = done < 0.95 ? done : 0.95 + 0.05 * (1.0 - std::exp(-(done - 0.95) * 5.0));
    if (progress && !progress(0.08 + 0.82 * std::min(fraction, 0.999)))
    {
      throw Cancelled();
    }
  };
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10, Spectra::SortRule::SmallestAlge);
  if (solver.info() != Spectra::CompInfo::Successful)
  {
    throw std::runtime_error("the eigensolver did not converge on " + std::to_string(K) + " eigenpairs");
  }
  Eigenpairs result;
  result.values = solver.eigenvalues();
  result.vectors = inverseRoot.asDiagonal() * solver.eigenvectors();
  return result;
}

} // namespace lps
