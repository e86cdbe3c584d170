#include "LabelSwopSegmentation.h"
#include "LaplacianPyramidSignature.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <set>

namespace lps
{
namespace
{

/// An icosphere pinched into two bulbs joined by a thin neck (x in [−2, 2], neck radius 0.12 at x = 0).
test::Mesh dumbbell()
{
  test::Mesh mesh = test::icosphere(4);
  for (Eigen::Index i = 0; i < mesh.positions.rows(); ++i)
  {
    const double x = mesh.positions(i, 0);
    const double bulb = std::sqrt(std::max(0.0, 0.25 - (std::abs(x) - 0.5) * (std::abs(x) - 0.5))) * 2.0;
    const double profile = std::max(bulb, 0.12);
    const double around = std::sqrt(std::max(1e-12, 1.0 - x * x));
    const double scale = std::min(profile / around, 4.0);
    mesh.positions(i, 1) *= scale;
    mesh.positions(i, 2) *= scale;
    mesh.positions(i, 0) = 2.0 * x;
  }
  return mesh;
}

std::vector<double> levelOf(const test::Mesh& mesh, int level, double* sigma)
{
  SignatureOptions options;
  options.numberOfLevels = level;
  const SignatureResult r = computeLaplacianPyramidSignature(mesh.positions, mesh.triangles, options);
  std::vector<double> values(static_cast<std::size_t>(mesh.positions.rows()));
  for (std::size_t v = 0; v < values.size(); ++v)
  {
    values[v] = r.signature[v * level + level - 1];
  }
  *sigma = r.sigma;
  return values;
}

bool segmentsAreConnected(const test::Mesh& mesh, const std::vector<std::int32_t>& label, int segments)
{
  const std::size_t n = label.size();
  const SparseRows ring = buildOneRings(mesh.triangles, buildMeshTopology(n, mesh.triangles));
  std::vector<bool> seen(n, false);
  std::set<std::int32_t> started;
  for (std::size_t s = 0; s < n; ++s)
  {
    if (seen[s])
    {
      continue;
    }
    if (!started.insert(label[s]).second)
    {
      return false; // a second component with the same label
    }
    std::queue<std::size_t> queue;
    queue.push(s);
    seen[s] = true;
    while (!queue.empty())
    {
      const std::size_t u = queue.front();
      queue.pop();
      for (std::int64_t e = ring.rowStart[u]; e < ring.rowStart[u + 1]; ++e)
      {
        const std::size_t w = static_cast<std::size_t>(ring.column[e]);
        if (!seen[w] && label[w] == label[u])
        {
          seen[w] = true;
          queue.push(w);
        }
      }
    }
  }
  return static_cast<int>(started.size()) == segments;
}

TEST(LabelSwopSegmentation, LabelsAreContiguousConnectedAndOrderedBySize)
{
  const test::Mesh mesh = dumbbell();
  double sigma = 0.0;
  const std::vector<double> level = levelOf(mesh, 15, &sigma);
  for (const ExemplarMode mode : { ExemplarMode::Maxima, ExemplarMode::Minima })
  {
    for (const int n : { 1, 2, 5 })
    {
      SegmentationOptions options;
      options.numberOfSegments = n;
      options.sigma = sigma;
      options.mode = mode;
      const SegmentationResult r = labelSwopSegmentation(mesh.positions, mesh.triangles, level, options);
      ASSERT_EQ(r.segments, n);
      EXPECT_GE(r.exemplars, n);
      std::vector<int> sizes(n, 0);
      for (const std::int32_t l : r.vertexLabel)
      {
        ASSERT_GE(l, 0);
        ASSERT_LT(l, n);
        ++sizes[l];
      }
      for (int k = 1; k < n; ++k)
      {
        EXPECT_GE(sizes[k - 1], sizes[k]); // label 0 is the largest
      }
      EXPECT_TRUE(segmentsAreConnected(mesh, r.vertexLabel, n));
    }
  }
}

TEST(LabelSwopSegmentation, DensityIsTheKernelSumOfTheVariation)
{
  const test::Mesh mesh = test::icosphere(2);
  std::vector<double> level(static_cast<std::size_t>(mesh.positions.rows()));
  for (std::size_t v = 0; v < level.size(); ++v)
  {
    level[v] = mesh.positions(static_cast<Eigen::Index>(v), 2); // M = z
  }
  SegmentationOptions options;
  options.numberOfRings = 0; // B(v, 0) = {v}: N = 0, D = 0 everywhere
  options.sigma = 0.3;
  SegmentationResult r = labelSwopSegmentation(mesh.positions, mesh.triangles, level, options);
  for (std::size_t v = 0; v < level.size(); ++v)
  {
    EXPECT_EQ(r.variation[v], 0.0);
    EXPECT_EQ(r.density[v], 0.0);
  }
  options.numberOfRings = 1;
  r = labelSwopSegmentation(mesh.positions, mesh.triangles, level, options);
  const SparseRows ring = buildOneRings(mesh.triangles, buildMeshTopology(level.size(), mesh.triangles));
  for (std::size_t v = 0; v < level.size(); v += 17)
  {
    double variation = 0.0;
    for (std::int64_t e = ring.rowStart[v]; e < ring.rowStart[v + 1]; ++e)
    {
      variation = std::max(variation, std::abs(level[v] - level[ring.column[e]]));
    }
    EXPECT_NEAR(r.variation[v], variation, 1e-15);
    double density = r.variation[v];
    for (std::int64_t e = ring.rowStart[v]; e < ring.rowStart[v + 1]; ++e)
    {
      const std::size_t u = static_cast<std::size_t>(ring.column[e]);
      density += r.variation[u] *
        std::exp(-(mesh.positions.row(v) - mesh.positions.row(u)).squaredNorm() / (2 * 0.3 * 0.3));
    }
    EXPECT_NEAR(r.density[v], density, 1e-12);
  }
}

TEST(LabelSwopSegmentation, FaceLabelsTakeTheMajorityAndTiesTheSmallerLabel)
{
  const std::vector<std::int32_t> vertex = { 0, 1, 1, 2, 3 };
  const std::vector<std::int32_t> faces =
    majorityFaceLabels({ 0, 3, 6, 10 }, { 0, 1, 2, 0, 3, 4, 0, 3, 1, 2 }, vertex);
  EXPECT_EQ(faces, (std::vector<std::int32_t>{ 1, 0, 1 })); // {0,1,1} → 1; {0,2,3} tie → 0; {0,2,1,1} → 1
}

TEST(LabelSwopSegmentation, RejectsBadOptions)
{
  const test::Mesh mesh = test::icosphere(1);
  const std::vector<double> level(static_cast<std::size_t>(mesh.positions.rows()), 1.0);
  SegmentationOptions options;
  options.sigma = 0.0;
  EXPECT_THROW(labelSwopSegmentation(mesh.positions, mesh.triangles, level, options), std::invalid_argument);
  options.sigma = 1.0;
  options.numberOfSegments = 0;
  EXPECT_THROW(labelSwopSegmentation(mesh.positions, mesh.triangles, level, options), std::invalid_argument);
  options.numberOfSegments = 2;
  EXPECT_THROW(labelSwopSegmentation(mesh.positions, mesh.triangles, std::vector<double>(3), options),
    std::invalid_argument);
}

} // namespace
} // namespace lps
