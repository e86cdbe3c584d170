#include "RobustSignature.h"

#include "LaplacianPyramidSignature.h"
#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace lps
{
namespace
{

std::vector<double> robustOf(const test::Mesh& mesh, const RobustSignatureOptions& options)
{
  const RobustOperators operators = buildRobustOperators(mesh.positions, mesh.triangles);
  std::vector<double> signature(static_cast<std::size_t>(mesh.positions.rows()) * 2 * options.numberOfLevels);
  robustLaplacianPyramidSignature(mesh.positions, mesh.triangles, operators, options, signature.data());
  return signature;
}

/// |h_k| at vertex i: one of the two parts is 0.
double magnitude(const std::vector<double>& s, Eigen::Index i, int k, int m)
{
  return s[2 * (i * m + k)] + s[2 * (i * m + k) + 1];
}

/// A bumpy sphere, so that the levels differ from vertex to vertex and both signs occur.
test::Mesh bumpySphere(int subdivisions)
{
  test::Mesh mesh = test::icosphere(subdivisions);
  for (Eigen::Index i = 0; i < mesh.positions.rows(); ++i)
  {
    const Eigen::RowVector3d p = mesh.positions.row(i);
    mesh.positions.row(i) *= 1.0 + 0.1 * std::sin(4.0 * p[0]) * std::cos(3.0 * p[1] + p[2]);
  }
  return mesh;
}

/// One robust signature and what the solver reports.
struct SignatureRun
{
  std::vector<double> values;
  RobustSignatureResult result;
};

SignatureRun runSignature(
  const test::Mesh& mesh, const RobustOperators& operators, const RobustSignatureOptions& options)
{
  SignatureRun run;
  run.values.resize(static_cast<std::size_t>(mesh.positions.rows()) * 2 * options.numberOfLevels);
  run.result = robustLaplacianPyramidSignature(mesh.positions, mesh.triangles, operators, options, run.values.data());
  return run;
}

/// ‖a − b‖ / ‖b‖.
double relativeDifference(const std::vector<double>& a, const std::vector<double>& b)
{
  double difference = 0.0, norm = 0.0;
  for (std::size_t v = 0; v < a.size(); ++v)
  {
    difference += (a[v] - b[v]) * (a[v] - b[v]);
    norm += b[v] * b[v];
  }
  return std::sqrt(difference / norm);
}

/// On a sphere of radius R the coordinates are eigenfunctions of the Laplace–Beltrami operator with λ = 2/R², so
/// the continuous ladder gives C_k = V / (1 + tλ)^k and S_k = R tλ / (1 + tλ)^k / √(4πR²) at every point.
double sphereValue(double relativeTime, int level)
{
  const double R = 1.0, area = 4.0 * M_PI, t = relativeTime * area, lambda = 2.0 / (R * R);
  return R * t * lambda / std::pow(1.0 + t * lambda, level) / std::sqrt(area);
}

TEST(RobustSignature, SphereAtTwoResolutionsMatchesTheContinuousValue)
{
  RobustSignatureOptions options;
  options.diffusionFactor = 1e-4; // fixed here, so that the bounds below do not move with the default
  const test::Mesh coarse = test::icosphere(3), fine = test::icosphere(5); // 642 and 10242 vertices
  const std::vector<double> a = robustOf(coarse, options), b = robustOf(fine, options);
  const int m = options.numberOfLevels;
  double worstCoarse = 0.0, worstFine = 0.0;
  for (int k = 0; k < m; ++k)
  {
    const double exact = sphereValue(options.diffusionFactor, k + 1);
    for (Eigen::Index i = 0; i < coarse.positions.rows(); ++i)
    {
      worstCoarse = std::max(worstCoarse, std::abs(magnitude(a, i, k, m) / exact - 1.0));
      // Vertex i of icosphere(3) is vertex i of icosphere(5) (subdivision keeps the old vertices first).
      EXPECT_NEAR(magnitude(a, i, k, m), magnitude(b, i, k, m), 0.12 * exact) << "vertex " << i << ", level " << k + 1;
      EXPECT_EQ(std::min(a[2 * (i * m + k)], a[2 * (i * m + k) + 1]), 0.0); // a sphere only bulges
    }
    for (Eigen::Index i = 0; i < fine.positions.rows(); ++i)
    {
      worstFine = std::max(worstFine, std::abs(magnitude(b, i, k, m) / exact - 1.0));
    }
  }
  // The cotangent Laplacian's error on the icosphere is largest at its 12 valence-5 vertices and shrinks with the
  // edge length (measured at 1e-4: 10.8% on icosphere(3), 3.1% on icosphere(5); the default mode's S_1 changes
  // by a factor of about 4 per subdivision, see the next test).
  EXPECT_LT(worstCoarse, 0.12);
  EXPECT_LT(worstFine, 0.04);
  EXPECT_LT(worstFine, worstCoarse / 3.0);
}

TEST(RobustSignature, DefaultModeScalesWithTheSquaredEdgeLengthWhereRobustDoesNot)
{
  // The reason for the robust mode, measured: the default S_1 at the same vertex drops by about 4 per subdivision.
  const test::Mesh coarse = test::icosphere(3), fine = test::icosphere(4);
  SignatureOptions defaults;
  defaults.numberOfLevels = 1;
  const SignatureResult a = computeLaplacianPyramidSignature(coarse.positions, coarse.triangles, defaults);
  const SignatureResult b = computeLaplacianPyramidSignature(fine.positions, fine.triangles, defaults);
  EXPECT_GT(a.signature[0] / b.signature[0], 3.0);
  RobustSignatureOptions robust;
  robust.numberOfLevels = 1;
  EXPECT_NEAR(magnitude(robustOf(coarse, robust), 0, 0, 1) / magnitude(robustOf(fine, robust), 0, 0, 1), 1.0, 0.05);
}

TEST(RobustSignature, ScaleInvariantAndRungsMultiplyTheTime)
{
  test::Mesh sphere = test::icosphere(3);
  RobustSignatureOptions options;
  options.numberOfLevels = 4;
  options.rungs = 2;
  const std::vector<double> unit = robustOf(sphere, options);
  sphere.positions *= 7.5;
  const std::vector<double> scaled = robustOf(sphere, options);
  for (std::size_t i = 0; i < unit.size(); ++i)
  {
    EXPECT_NEAR(unit[i], scaled[i], 1e-9 * unit[i]);
  }
  const RobustOperators operators = buildRobustOperators(sphere.positions, sphere.triangles);
  std::vector<double> out(static_cast<std::size_t>(sphere.positions.rows()) * 8);
  const RobustSignatureResult result =
    robustLaplacianPyramidSignature(sphere.positions, sphere.triangles, operators, options, out.data());
  ASSERT_EQ(result.levelTimes.size(), 4u);
  EXPECT_EQ(result.levelTimes[0], options.diffusionFactor);
  EXPECT_EQ(result.levelTimes[1], options.diffusionFactor);
  EXPECT_EQ(result.levelTimes[2], 4.0 * options.diffusionFactor);
  EXPECT_EQ(result.levelTimes[3], 4.0 * options.diffusionFactor);
}

TEST(RobustSignature, ContextOfAConstantIsThatConstantAndScaleZeroIsTheSignature)
{
  const test::Mesh sphere = test::icosphere(3);
  const RobustOperators operators = buildRobustOperators(sphere.positions, sphere.triangles);
  const std::size_t n = static_cast<std::size_t>(sphere.positions.rows());
  std::vector<double> signature(2 * n);
  for (std::size_t i = 0; i < n; ++i)
  {
    signature[2 * i] = 3.0;                    // a constant is an eigenfunction with λ = 0
    signature[2 * i + 1] = i == 0 ? 1.0 : 0.0; // a spike spreads out, keeping its integral
  }
  RobustContextOptions options;
  options.numberOfScales = 3;
  options.bands = false; // the discs: each keeps the integral
  options.handedness = false;
  std::vector<double> context(n * 2 * 4);
  robustContextSignature(sphere.positions, sphere.triangles, operators, signature.data(), 2, options, context.data());
  double spreadIntegral = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    EXPECT_EQ(context[i * 8 + 0], signature[2 * i]);
    EXPECT_EQ(context[i * 8 + 1], signature[2 * i + 1]);
    for (int j = 1; j <= 3; ++j)
    {
      EXPECT_NEAR(context[i * 8 + 2 * j], 3.0, 1e-9);
      EXPECT_GE(context[i * 8 + 2 * j + 1], 0.0);
    }
    spreadIntegral += operators.mass[static_cast<Eigen::Index>(i)] * context[i * 8 + 7];
  }
  EXPECT_NEAR(spreadIntegral, operators.mass[0], 1e-9 * operators.mass[0]);
  EXPECT_LT(context[7], context[1]); // the spike got lower
}

TEST(RobustSignature, ContextBandsAreTheRingsBetweenConsecutiveDiscs)
{
  const test::Mesh sphere = test::icosphere(3);
  const RobustOperators operators = buildRobustOperators(sphere.positions, sphere.triangles);
  const std::size_t n = static_cast<std::size_t>(sphere.positions.rows());
  std::vector<double> signature(2 * n);
  for (std::size_t i = 0; i < n; ++i)
  {
    signature[2 * i] = 3.0;                                           // constant: every band is 3 as well
    signature[2 * i + 1] = std::max(sphere.positions(i, 2), 0.0) * 2; // a cap: bands differ from discs
  }
  const int nr = 4;
  RobustContextOptions discOptions;
  discOptions.numberOfScales = nr;
  discOptions.bands = false;
  discOptions.handedness = false;
  RobustContextOptions bandOptions = discOptions;
  bandOptions.bands = true;
  const std::size_t width = 2 * (nr + 1);
  std::vector<double> discs(n * width), bands(n * width);
  robustContextSignature(sphere.positions, sphere.triangles, operators, signature.data(), 2, discOptions, discs.data());
  robustContextSignature(sphere.positions, sphere.triangles, operators, signature.data(), 2, bandOptions, bands.data());
  double largestGap = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int k = 0; k < 2; ++k)
    {
      EXPECT_EQ(bands[i * width + k], signature[2 * i + k]);         // scale 0: the signature
      EXPECT_EQ(bands[i * width + 2 + k], discs[i * width + 2 + k]); // scale 1: the first disc
      EXPECT_NEAR(bands[i * width + 2 * 3 + 0], 3.0, 1e-9);
      for (int j = 2; j <= nr; ++j)
      {
        const double outer = discs[i * width + 2 * j + k], inner = discs[i * width + 2 * (j - 1) + k];
        EXPECT_NEAR(bands[i * width + 2 * j + k], std::max(j * outer - (j - 1) * inner, 0.0), 1e-12);
        EXPECT_GE(bands[i * width + 2 * j + k], 0.0);
        largestGap = std::max(largestGap, std::abs(bands[i * width + 2 * j + k] - outer));
      }
    }
  }
  EXPECT_GT(largestGap, 1e-3); // the cap's bands are not its discs
}

TEST(RobustSignature, ChebyshevLevelsMatchTheFactorisedOnes)
{
  const test::Mesh mesh = bumpySphere(4);
  const RobustOperators operators = buildRobustOperators(mesh.positions, mesh.triangles);
  RobustSignatureOptions chebyshev, factorised;
  factorised.solverTolerance = 0.0;
  const SignatureRun a = runSignature(mesh, operators, chebyshev), b = runSignature(mesh, operators, factorised);
  EXPECT_GT(a.result.chebyshevDegree, 0);
  EXPECT_EQ(b.result.chebyshevDegree, 0);
  EXPECT_LT(relativeDifference(a.values, b.values), 1e-4);
}

TEST(RobustSignature, MultigridLevelsMatchTheFactorisedOnes)
{
  const test::Mesh mesh = bumpySphere(5);
  const RobustOperators operators = buildRobustOperators(mesh.positions, mesh.triangles);
  RobustSignatureOptions multigrid, factorised;
  multigrid.solver = RobustSignatureOptions::Solver::Multigrid;
  factorised.solver = RobustSignatureOptions::Solver::Direct;
  const SignatureRun a = runSignature(mesh, operators, multigrid), b = runSignature(mesh, operators, factorised);
  EXPECT_GT(a.result.multigridIterations, 0);
  EXPECT_LE(a.result.multigridIterations, 10);
  EXPECT_EQ(a.result.chebyshevDegree, 0);
  EXPECT_EQ(b.result.multigridIterations, 0);
  EXPECT_EQ(b.result.chebyshevDegree, 0);
  // The documented bound at the default tolerance 1e-2 (measured 5e-4 on the 416k-vertex armadillo).
  EXPECT_LT(relativeDifference(a.values, b.values), 3e-3);
  // A tighter tolerance comes closer: the error is the solver's, not a different definition.
  multigrid.multigridTolerance = 1e-6;
  EXPECT_LT(relativeDifference(runSignature(mesh, operators, multigrid).values, b.values), 1e-5);
}

TEST(RobustSignature, AutomaticSolverTurnsToMultigridFromItsVertexCount)
{
  const test::Mesh mesh = test::icosphere(3);
  const RobustOperators operators = buildRobustOperators(mesh.positions, mesh.triangles);
  RobustSignatureOptions options;
  std::vector<double> out(static_cast<std::size_t>(mesh.positions.rows()) * 2 * options.numberOfLevels);
  RobustSignatureResult below =
    robustLaplacianPyramidSignature(mesh.positions, mesh.triangles, operators, options, out.data());
  EXPECT_GT(below.chebyshevDegree, 0);
  EXPECT_EQ(below.multigridIterations, 0);
  options.multigridFrom = static_cast<std::size_t>(mesh.positions.rows());
  const RobustSignatureResult from =
    robustLaplacianPyramidSignature(mesh.positions, mesh.triangles, operators, options, out.data());
  EXPECT_EQ(from.chebyshevDegree, 0);
  EXPECT_GT(from.multigridIterations, 0);
}

TEST(RobustSignature, CoarseContextIsCloseToTheExactOne)
{
  const test::Mesh mesh = bumpySphere(5); // 10242 vertices: aggregates of about 5 vertices across
  const RobustOperators operators = buildRobustOperators(mesh.positions, mesh.triangles);
  RobustSignatureOptions signatureOptions;
  signatureOptions.numberOfLevels = 4;
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  std::vector<double> signature(n * 8);
  robustLaplacianPyramidSignature(mesh.positions, mesh.triangles, operators, signatureOptions, signature.data());
  RobustContextOptions coarse, exact;
  coarse.handedness = exact.handedness = false;
  exact.coarseSpacing = 0.0;
  const std::size_t width = 8 * (coarse.numberOfScales + 1);
  std::vector<double> a(n * width), b(n * width);
  robustContextSignature(mesh.positions, mesh.triangles, operators, signature.data(), 8, coarse, a.data());
  robustContextSignature(mesh.positions, mesh.triangles, operators, signature.data(), 8, exact, b.data());
  double difference = 0.0, norm = 0.0;
  for (std::size_t v = 0; v < n * width; ++v)
  {
    difference += (a[v] - b[v]) * (a[v] - b[v]);
    norm += b[v] * b[v];
  }
  EXPECT_LT(std::sqrt(difference / norm), 0.03);
  EXPECT_GT(std::sqrt(difference / norm), 0.0); // the coarse path ran: it is close, not equal
}

TEST(RobustSignature, IsolatedVertexGetsZero)
{
  test::Mesh sphere = test::icosphere(2);
  const Eigen::Index n = sphere.positions.rows();
  sphere.positions.conservativeResize(n + 1, 3);
  sphere.positions.row(n) << 5.0, 5.0, 5.0;
  RobustSignatureOptions options;
  options.numberOfLevels = 3;
  const std::vector<double> s = robustOf(sphere, options);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_EQ(magnitude(s, n, k, 3), 0.0);
    EXPECT_GT(magnitude(s, 0, k, 3), 0.0);
  }
}

TEST(RobustSignature, BadInputAndParametersThrowNamingTheProblem)
{
  const test::Mesh sphere = test::icosphere(1);
  EXPECT_THROW(buildRobustOperators(sphere.positions, Triangles(0, 3)), std::invalid_argument);
  Points nan = sphere.positions;
  nan(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(buildRobustOperators(nan, sphere.triangles), std::invalid_argument);
  const Points flat = Points::Zero(sphere.positions.rows(), 3); // zero area
  EXPECT_THROW(buildRobustOperators(flat, sphere.triangles), std::invalid_argument);

  const RobustOperators operators = buildRobustOperators(sphere.positions, sphere.triangles);
  std::vector<double> out(static_cast<std::size_t>(sphere.positions.rows()) * 64);
  for (const double bad :
    { 0.0, -1e-3, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity() })
  {
    RobustSignatureOptions options;
    options.diffusionFactor = bad;
    EXPECT_THROW(robustLaplacianPyramidSignature(sphere.positions, sphere.triangles, operators, options, out.data()),
      std::invalid_argument);
    RobustContextOptions context;
    context.diffusionFactor = bad;
    EXPECT_THROW(
      robustContextSignature(sphere.positions, sphere.triangles, operators, out.data(), 1, context, out.data()),
      std::invalid_argument);
  }
  RobustSignatureOptions options;
  options.numberOfLevels = 0;
  EXPECT_THROW(robustLaplacianPyramidSignature(sphere.positions, sphere.triangles, operators, options, out.data()),
    std::invalid_argument);
  options.numberOfLevels = 2;
  options.rungs = 3;
  EXPECT_THROW(robustLaplacianPyramidSignature(sphere.positions, sphere.triangles, operators, options, out.data()),
    std::invalid_argument);
  RobustContextOptions context;
  context.numberOfScales = -1;
  EXPECT_THROW(
    robustContextSignature(sphere.positions, sphere.triangles, operators, out.data(), 1, context, out.data()),
    std::invalid_argument);
  for (const double bad : { -1e-3, 1.0, std::numeric_limits<double>::quiet_NaN() })
  {
    RobustSignatureOptions tolerance;
    tolerance.solverTolerance = bad;
    EXPECT_THROW(robustLaplacianPyramidSignature(sphere.positions, sphere.triangles, operators, tolerance, out.data()),
      std::invalid_argument);
    RobustSignatureOptions multigrid;
    multigrid.solver = RobustSignatureOptions::Solver::Multigrid;
    multigrid.multigridTolerance = bad;
    EXPECT_THROW(robustLaplacianPyramidSignature(sphere.positions, sphere.triangles, operators, multigrid, out.data()),
      std::invalid_argument);
    RobustContextOptions spacing;
    spacing.coarseSpacing = bad == 1.0 ? std::numeric_limits<double>::infinity() : bad;
    EXPECT_THROW(
      robustContextSignature(sphere.positions, sphere.triangles, operators, out.data(), 1, spacing, out.data()),
      std::invalid_argument);
  }
  const Points fewer = sphere.positions.topRows(sphere.positions.rows() - 1);
  EXPECT_THROW(
    robustContextSignature(fewer, sphere.triangles, operators, out.data(), 1, RobustContextOptions(), out.data()),
    std::invalid_argument); // operators of another mesh
  Triangles outside = sphere.triangles;
  outside(0, 1) = static_cast<int>(sphere.positions.rows());
  EXPECT_THROW(
    robustContextSignature(sphere.positions, outside, operators, out.data(), 1, RobustContextOptions(), out.data()),
    std::invalid_argument); // a corner past the last vertex
}

} // namespace
} // namespace lps
