// Timing study for the robust mode's solves (Documentation/robustness.md, "Speed"): Eigen's SimplicialLDLT against
// CHOLMOD's supernodal LLT (factor, refactor, 32 right-hand sides) on M + sL, and the robust signature's 16 levels
// by LDLT or by Jacobi-preconditioned conjugate gradients on the difference C_{k-1} − C_k. Not part of the build:
//   apt-get install libsuitesparse-dev libopenblas-dev
//   g++ -O2 -DNDEBUG -std=c++17 -pthread -IAlgorithms -I/usr/include/eigen3 -I/usr/include/suitesparse \
//     Examples/Python/robust_design_study/solver_timing.cxx build/lib/libLaplacianPyramidCore.a -lcholmod \
//     -lopenblas -o solver_timing && ./solver_timing MESH.off
#include "LaplaceBeltrami.h"
#include "OffFormat.h"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <chrono>
#include <fstream>
#include <iostream>
#include <thread>

namespace
{
double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
} // namespace

int main(int argc, char** argv)
{
  using namespace lps;
  using Sparse = Eigen::SparseMatrix<double>;
  std::ifstream in(argv[1]);
  const OffMesh off = parseOff(in);
  Points P(off.points.size() / 3, 3);
  std::copy(off.points.begin(), off.points.end(), P.data());
  Triangles T(off.faceOffsets.size() - 1, 3);
  for (Eigen::Index f = 0; f < T.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      T(f, c) = static_cast<std::int32_t>(off.faceIndices[off.faceOffsets[f] + c]);
  const Sparse L = cotangentStiffness(P, T);
  const Eigen::VectorXd M = lumpedMass(P, T);
  const double A = M.sum();
  const Eigen::Index n = P.rows();
  Sparse mass(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    mass.insert(i, i) = M[i];
  const Sparse context = (4e-3 * A) * L + mass, signature = (5e-5 * A) * L + mass;
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, 32).cwiseAbs();

  double t0 = now();
  Eigen::SimplicialLDLT<Sparse> ldlt(context);
  double t1 = now();
  Eigen::MatrixXd X = ldlt.solve(B);
  std::cout << "LDLT: factor " << t1 - t0 << " s, 32 columns " << now() - t1 << " s\n";

  t0 = now();
  Eigen::CholmodSupernodalLLT<Sparse> llt(context);
  t1 = now();
  X = llt.solve(B);
  const double t2 = now();
  llt.factorize(signature);
  std::cout << "CHOLMOD supernodal: factor " << t1 - t0 << " s, 32 columns " << t2 - t1 << " s, refactor " << now() - t2
            << " s\n";

  // The signature's 16 levels, 3 coordinates on 2 threads: LDLT solves, then CG on d = C_{k-1} − C_k from
  // (M + tL) d = t L C_{k-1}, warm-started from the last level's d.
  t0 = now();
  Eigen::SimplicialLDLT<Sparse> small(signature);
  Eigen::MatrixXd C = P;
  std::vector<Eigen::MatrixXd> reference;
  for (int k = 0; k < 16; ++k)
  {
    const Eigen::MatrixXd rhs = M.asDiagonal() * C;
    Eigen::MatrixXd next(n, 3);
    std::thread other([&] { next.col(0) = small.solve(rhs.col(0)); });
    next.col(1) = small.solve(rhs.col(1));
    next.col(2) = small.solve(rhs.col(2));
    other.join();
    reference.push_back(C - next);
    C = next;
  }
  t1 = now();
  std::cout << "signature by LDLT: " << t1 - t0 << " s\n";
  C = P;
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, 3);
  long iterations = 0;
  double worst = 0.0;
  for (int k = 0; k < 16; ++k)
  {
    const Eigen::MatrixXd rhs = (5e-5 * A) * (L * C);
    long counts[3];
    const auto solve = [&](int a) {
      Eigen::ConjugateGradient<Sparse, Eigen::Lower | Eigen::Upper> cg(signature);
      cg.setTolerance(1e-10);
      d.col(a) = cg.solveWithGuess(rhs.col(a), d.col(a));
      counts[a] = cg.iterations();
    };
    std::thread other([&] { solve(0); });
    solve(1);
    solve(2);
    other.join();
    iterations += counts[0] + counts[1] + counts[2];
    worst = std::max(worst, (reference[k] - d).norm() / reference[k].norm());
    C -= d;
  }
  std::cout << "signature by CG: " << now() - t1 << " s, " << iterations / 48.0 << " iterations per solve, "
            << "largest relative difference of delta " << worst << "\n";
  return 0;
}
