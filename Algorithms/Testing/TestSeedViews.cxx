#include "SeedViews.h"

#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace lps
{
namespace
{

TEST(SeedViews, SmallRayCastMeshesSeedFromEveryVertex)
{
  EXPECT_EQ(seedVertexCount(true, 100), 100u);
  EXPECT_EQ(seedVertexCount(true, 512), 512u);
  EXPECT_EQ(seedVertexCount(true, 513), 256u);
  EXPECT_EQ(seedVertexCount(false, 100), 256u);
}

TEST(SeedViews, SeedsAreTheHeaviestDirectionsTenDegreesApart)
{
  const std::vector<Eigen::Vector3d> dense = icosahedronDirections(4);
  std::vector<double> weights(dense.size());
  for (std::size_t d = 0; d < dense.size(); ++d)
  {
    weights[d] = dense[d].dot(Eigen::Vector3d::UnitZ()); // heaviest towards +z, falling off smoothly
  }
  const std::vector<Eigen::Vector3d> seeds = seedsFromWeights(dense, weights, 5);
  ASSERT_EQ(seeds.size(), 5u);
  EXPECT_GT(seeds[0].z(), 0.999) << "the heaviest direction comes first";
  for (std::size_t a = 0; a < seeds.size(); ++a)
  {
    for (std::size_t b = a + 1; b < seeds.size(); ++b)
    {
      EXPECT_LT(seeds[a].dot(seeds[b]), std::cos(10.0 * M_PI / 180.0)) << a << ", " << b;
    }
    EXPECT_GT(seeds[a].z(), std::cos(25.0 * M_PI / 180.0)) << "the seeds cluster round the peak";
  }
  EXPECT_TRUE(seedsFromWeights(dense, weights, 0).empty());
  EXPECT_THROW(seedsFromWeights(dense, std::vector<double>(3), 1), std::invalid_argument);
}

TEST(SeedViews, HeaviestVerticesBreakTiesByTheSmallerId)
{
  EXPECT_EQ(heaviestVertices({ 1.0, 5.0, 3.0, 5.0, 0.0 }, 3), (std::vector<std::int32_t>{ 1, 3, 2 }));
  EXPECT_EQ(heaviestVertices({ 2.0 }, 10), (std::vector<std::int32_t>{ 0 }));
}

TEST(SeedViews, AHeavyVertexPointsTheFirstSeedAtItself)
{
  // A sphere with f concentrated at the vertex most along +x: the first seed looks at it from outside.
  const test::Mesh sphere = test::icosphere(3);
  std::vector<double> f(static_cast<std::size_t>(sphere.positions.rows()), 0.01);
  Eigen::Index top = 0;
  sphere.positions.col(0).maxCoeff(&top);
  f[static_cast<std::size_t>(top)] = 100.0;
  const RayVisibility rays(sphere.positions, sphere.triangles);
  const CameraModel model = cameraModelOf(sphere.positions, 30.0);
  const std::vector<Eigen::Vector3d> seeds = heavyVertexSeeds(rays, model, f, 8, 3);
  ASSERT_EQ(seeds.size(), 3u);
  EXPECT_GT(seeds[0].dot(sphere.positions.row(top).normalized().transpose()), 0.5);
  EXPECT_TRUE(heavyVertexSeeds(rays, model, f, 8, 0).empty());
}

} // namespace
} // namespace lps
