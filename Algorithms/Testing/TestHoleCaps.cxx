#include "HoleCaps.h"

#include "MeshTopology.h"
#include "RobustSignature.h"
#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <utility>

namespace lps
{
namespace
{

/// The mesh without the triangles that have a corner in `removed` (the vertices stay, unused).
test::Mesh withoutTrianglesAt(const test::Mesh& mesh, const std::set<int>& removed)
{
  test::Mesh out;
  out.positions = mesh.positions;
  std::vector<Eigen::Index> kept;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
  {
    if (!removed.count(mesh.triangles(t, 0)) && !removed.count(mesh.triangles(t, 1)) &&
      !removed.count(mesh.triangles(t, 2)))
    {
      kept.push_back(t);
    }
  }
  out.triangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t i = 0; i < kept.size(); ++i)
  {
    out.triangles.row(static_cast<Eigen::Index>(i)) = mesh.triangles.row(kept[i]);
  }
  return out;
}

/// Each directed edge's count: a closed, consistently oriented mesh has every directed edge once and its reverse
/// once.
bool closedAndOriented(const Triangles& triangles)
{
  std::map<std::pair<int, int>, int> directed;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++directed[{ triangles(t, c), triangles(t, (c + 1) % 3) }];
    }
  }
  return std::all_of(directed.begin(), directed.end(), [&](const auto& entry) {
    const auto reverse = directed.find({ entry.first.second, entry.first.first });
    return entry.second == 1 && reverse != directed.end() && reverse->second == 1;
  });
}

/// The vertices sharing a triangle with v.
std::set<int> ringOf(const test::Mesh& mesh, int v)
{
  std::set<int> ring;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (mesh.triangles(t, c) == v)
      {
        ring.insert({ mesh.triangles(t, 0), mesh.triangles(t, 1), mesh.triangles(t, 2) });
      }
    }
  }
  return ring;
}

TEST(HoleCaps, AClosedMeshHasNone)
{
  const test::Mesh sphere = test::icosphere(2);
  EXPECT_EQ(findHoleCaps(sphere.positions, sphere.triangles).capCount(), 0u);
}

TEST(HoleCaps, AHoleGetsOneCapThatClosesTheMeshWithItsOrientation)
{
  const test::Mesh sphere = test::icosphere(3);
  const test::Mesh holed = withoutTrianglesAt(sphere, { 0 });
  const HoleCaps caps = findHoleCaps(holed.positions, holed.triangles);
  ASSERT_EQ(caps.capCount(), 1u);
  const std::set<int> ring = ringOf(sphere, 0);
  EXPECT_EQ(caps.rim.size(), ring.size() - 1); // the removed vertex's neighbours
  for (const std::int32_t v : caps.rim)
  {
    EXPECT_TRUE(ring.count(v) && v != 0);
  }
  // The centre is the rim's centroid: inside the sphere, just below the removed vertex.
  const Eigen::RowVector3d centre = caps.centres.row(0);
  EXPECT_GT(centre.normalized().dot(sphere.positions.row(0)), 0.999);
  EXPECT_LT(centre.norm(), 1.0);
  Points positions;
  Triangles triangles;
  capMesh(holed.positions, holed.triangles, caps, positions, triangles);
  EXPECT_EQ(positions.rows(), holed.positions.rows() + 1);
  EXPECT_EQ(triangles.rows(), holed.triangles.rows() + static_cast<Eigen::Index>(caps.rim.size()));
  EXPECT_FALSE(closedAndOriented(holed.triangles));
  EXPECT_TRUE(closedAndOriented(triangles));
}

TEST(HoleCaps, LongRimsStayOpen)
{
  const test::Mesh sphere = test::icosphere(3);
  const test::Mesh holed = withoutTrianglesAt(sphere, { 0 });
  const HoleCaps caps = findHoleCaps(holed.positions, holed.triangles);
  ASSERT_EQ(caps.capCount(), 1u);
  double rim = 0.0;
  for (std::size_t i = 0; i < caps.rim.size(); ++i)
  {
    rim += (holed.positions.row(caps.rim[i]) - holed.positions.row(caps.rim[(i + 1) % caps.rim.size()])).norm();
  }
  const double root = std::sqrt(surfaceArea(holed.positions, holed.triangles));
  EXPECT_EQ(findHoleCaps(holed.positions, holed.triangles, 1.001 * rim / root).capCount(), 1u);
  EXPECT_EQ(findHoleCaps(holed.positions, holed.triangles, 0.999 * rim / root).capCount(), 0u);
  EXPECT_EQ(findHoleCaps(holed.positions, holed.triangles, 0.0).capCount(), 0u);
  // A grid's border (4 √A) is a boundary of the shape, not a hole.
  const test::Mesh grid = test::planarGrid(8);
  EXPECT_EQ(findHoleCaps(grid.positions, grid.triangles).capCount(), 0u);
}

TEST(HoleCaps, TwoHolesMeetingAtAPinchVertexAreBothCapped)
{
  // Two holes around vertices a and b whose rims share one vertex: the walk through the pinch takes each rim edge
  // once, and the capped mesh is closed.
  const test::Mesh sphere = test::icosphere(3);
  const std::set<int> ringA = ringOf(sphere, 0);
  int b = -1;
  for (Eigen::Index v = 1; v < sphere.positions.rows() && b < 0; ++v)
  {
    const std::set<int> ring = ringOf(sphere, static_cast<int>(v));
    std::vector<int> shared;
    std::set_intersection(ring.begin(), ring.end(), ringA.begin(), ringA.end(), std::back_inserter(shared));
    if (!ring.count(0) && shared.size() == 1)
    {
      b = static_cast<int>(v);
    }
  }
  ASSERT_GE(b, 0);
  const test::Mesh holed = withoutTrianglesAt(sphere, { 0, b });
  const HoleCaps caps = findHoleCaps(holed.positions, holed.triangles);
  Points positions;
  Triangles triangles;
  capMesh(holed.positions, holed.triangles, caps, positions, triangles);
  EXPECT_GE(caps.capCount(), 1u);
  EXPECT_TRUE(closedAndOriented(triangles));
}

TEST(HoleCaps, BadArgumentsAreRefused)
{
  const test::Mesh sphere = test::icosphere(1);
  EXPECT_THROW(findHoleCaps(sphere.positions, sphere.triangles, -1.0), std::invalid_argument);
  EXPECT_THROW(
    findHoleCaps(sphere.positions, sphere.triangles, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  Triangles outside = sphere.triangles;
  outside(0, 0) = static_cast<std::int32_t>(sphere.positions.rows());
  EXPECT_THROW(findHoleCaps(sphere.positions, outside), std::invalid_argument);
  EXPECT_THROW(buildRobustOperators(sphere.positions, sphere.triangles, serialFor, -1.0), std::invalid_argument);
}

/// The mean difference of the robust signature (all levels) from the closed surface's, over the vertices `near`.
double signatureError(const test::Mesh& closed, const test::Mesh& holed, double capPerimeter, const std::set<int>& near)
{
  RobustSignatureOptions options;
  const auto levels = [&](const test::Mesh& mesh, double perimeter) {
    const RobustOperators operators = buildRobustOperators(mesh.positions, mesh.triangles, serialFor, perimeter);
    std::vector<double> s(static_cast<std::size_t>(mesh.positions.rows()) * 2 * options.numberOfLevels);
    robustLaplacianPyramidSignature(mesh.positions, mesh.triangles, operators, options, s.data());
    return s;
  };
  const std::vector<double> reference = levels(closed, 0.0), perturbed = levels(holed, capPerimeter);
  const std::size_t width = 2 * static_cast<std::size_t>(options.numberOfLevels);
  double error = 0.0;
  for (const int v : near)
  {
    for (std::size_t k = 0; k < width; ++k)
    {
      error += std::abs(reference[v * width + k] - perturbed[v * width + k]);
    }
  }
  return error / static_cast<double>(near.size() * width);
}

TEST(HoleCaps, CappedHolesKeepTheRobustSignatureOfTheClosedSurface)
{
  // A bumpy sphere with a hole of radius 0.25 (the rim ≈ 0.4 √A): without a cap the rim's heat flow pulls the
  // surface around it; with one, the signature around the hole stays near the closed surface's.
  test::Mesh surface = test::icosphere(4);
  for (Eigen::Index i = 0; i < surface.positions.rows(); ++i)
  {
    const Eigen::RowVector3d p = surface.positions.row(i);
    surface.positions.row(i) *= 1.0 + 0.1 * std::sin(4.0 * p[0]) * std::cos(3.0 * p[1] + p[2]);
  }
  std::set<int> removed, near;
  for (int v = 0; v < static_cast<int>(surface.positions.rows()); ++v)
  {
    const double distance = (surface.positions.row(v) - surface.positions.row(0)).norm();
    (distance < 0.25 ? removed : near).insert(v);
    if (distance >= 0.6)
    {
      near.erase(v);
    }
  }
  const test::Mesh holed = withoutTrianglesAt(surface, removed);
  ASSERT_EQ(findHoleCaps(holed.positions, holed.triangles).capCount(), 1u);
  const double open = signatureError(surface, holed, 0.0, near);
  const double capped = signatureError(surface, holed, DefaultHoleCapPerimeter, near);
  EXPECT_GT(open, 0.0);
  EXPECT_LT(capped, 0.5 * open) << "open " << open << ", capped " << capped;
}

TEST(HoleCaps, TheContextOfACappedMeshHasTheInputsRowsOnly)
{
  const test::Mesh sphere = test::icosphere(3);
  const test::Mesh holed = withoutTrianglesAt(sphere, { 0 });
  const RobustOperators operators = buildRobustOperators(holed.positions, holed.triangles);
  ASSERT_EQ(operators.caps.capCount(), 1u);
  EXPECT_EQ(operators.vertexCount(), static_cast<std::size_t>(holed.positions.rows()));
  EXPECT_EQ(operators.size(), operators.vertexCount() + 1);
  RobustSignatureOptions options;
  options.numberOfLevels = 2;
  const std::size_t n = static_cast<std::size_t>(holed.positions.rows());
  std::vector<double> signature(n * 4);
  robustLaplacianPyramidSignature(holed.positions, holed.triangles, operators, options, signature.data());
  RobustContextOptions context;
  context.numberOfScales = 2;
  for (const double spacing : { 0.0, 0.015 })
  {
    context.coarseSpacing = spacing;
    const std::size_t width = static_cast<std::size_t>(robustContextValuesPerScale(4, context)) * 3;
    std::vector<double> out(n * width + 1, -7.0); // one guard value past the n rows
    robustContextSignature(holed.positions, holed.triangles, operators, signature.data(), 4, context, out.data());
    EXPECT_EQ(out.back(), -7.0);
    EXPECT_TRUE(std::all_of(out.begin(), out.end() - 1, [](double v) { return std::isfinite(v) && v >= 0.0; }));
  }
}

} // namespace
} // namespace lps
