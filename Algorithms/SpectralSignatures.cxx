#include "SpectralSignatures.h"

#include <cmath>
#include <string>

namespace lps
{
namespace
{
constexpr double ZeroEigenvalue = 1e-8; // relative to λ_max

/// Index of the first eigenvalue above ZeroEigenvalue·λ_max.
Eigen::Index firstNonZero(const Eigen::VectorXd& values)
{
  const double lambdaMax = values.maxCoeff();
  Eigen::Index k = 0;
  while (k < values.size() && !(values[k] > ZeroEigenvalue * lambdaMax))
  {
    ++k;
  }
  if (k == values.size() || !(lambdaMax > 0.0))
  {
    throw std::invalid_argument("the spectrum has no eigenvalue above zero; use more eigenpairs");
  }
  return k;
}

/// signature(i, j) = Σ_k φ_k(i)² w(k, j) / Σ_k w(k, j), for weights w (K × S).
std::vector<double> weightedSquares(const Eigen::MatrixXd& vectors, const Eigen::MatrixXd& weights)
{
  const Eigen::RowVectorXd columnSums = weights.colwise().sum();
  const Eigen::MatrixXd normalized = weights * columnSums.cwiseInverse().asDiagonal();
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> result =
    vectors.cwiseAbs2() * normalized;
  return std::vector<double>(result.data(), result.data() + result.size());
}
} // namespace

std::vector<double> heatKernelSignature(const Eigenpairs& pairs, int times, std::vector<double>* timeValues)
{
  if (times < 1)
  {
    throw std::invalid_argument("the number of times must be ≥ 1, got " + std::to_string(times));
  }
  const Eigen::VectorXd& lambda = pairs.values;
  const double lambda1 = lambda[firstNonZero(lambda)];
  const double lambdaMax = lambda.maxCoeff();
  const double tMin = 4.0 * std::log(10.0) / lambdaMax;
  const double tMax = 4.0 * std::log(10.0) / lambda1;
  Eigen::MatrixXd weights(lambda.size(), times);
  std::vector<double> t(times);
  for (int j = 0; j < times; ++j)
  {
    const double fraction = times > 1 ? static_cast<double>(j) / (times - 1) : 0.0;
    t[j] = std::exp(std::log(tMin) + fraction * (std::log(tMax) - std::log(tMin)));
    // e^{−t(λ_k − λ_1)}: the common factor e^{−tλ_1} cancels in the ratio and keeps the weights in range.
    for (Eigen::Index k = 0; k < lambda.size(); ++k)
    {
      weights(k, j) = std::exp(-t[j] * (std::max(lambda[k], 0.0) - lambda1));
    }
  }
  if (timeValues)
  {
    *timeValues = t;
  }
  return weightedSquares(pairs.vectors, weights);
}

std::vector<double> waveKernelSignature(const Eigenpairs& pairs, int energies, std::vector<double>* energyValues)
{
  if (energies < 1)
  {
    throw std::invalid_argument("the number of energies must be ≥ 1, got " + std::to_string(energies));
  }
  const Eigen::VectorXd& lambda = pairs.values;
  const Eigen::Index first = firstNonZero(lambda);
  const Eigen::Index usable = lambda.size() - first;
  if (usable < 2)
  {
    throw std::invalid_argument(
      "the wave kernel signature needs at least two nonzero eigenvalues; use more eigenpairs");
  }
  const Eigen::VectorXd logLambda = lambda.tail(usable).array().log();
  const double eMin = logLambda.minCoeff();
  const double eMax = logLambda.maxCoeff();
  const double s = 7.0 * (eMax - eMin) / 100.0;
  const double lo = eMin + 2.0 * s;
  const double hi = eMax - 2.0 * s;
  Eigen::MatrixXd weights(usable, energies);
  std::vector<double> e(energies);
  for (int j = 0; j < energies; ++j)
  {
    e[j] = energies > 1 ? lo + (hi - lo) * j / (energies - 1) : 0.5 * (lo + hi);
    for (Eigen::Index k = 0; k < usable; ++k)
    {
      const double d = e[j] - logLambda[k];
      weights(k, j) = std::exp(-d * d / (2.0 * s * s));
    }
  }
  if (energyValues)
  {
    *energyValues = e;
  }
  return weightedSquares(pairs.vectors.rightCols(usable), weights);
}

} // namespace lps
