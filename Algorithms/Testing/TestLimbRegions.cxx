#include "LimbRegions.h"
#include "OffFormat.h"
#include "PolygonTriangulation.h"
#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>

namespace lps
{
namespace
{

/// A club along x: a round body of radius 1 on [0, 2], a neck down to a tube of radius 0.25 on [2.3, 5] with a
/// round tip. The tube is a limb whose root is the neck (x ≈ 2 to 2.3).
test::Mesh club()
{
  const auto radius = [](double x) {
    if (x < 1.0)
    {
      return std::sqrt(std::max(0.0, 1.0 - (1.0 - x) * (1.0 - x)));
    }
    if (x < 2.0)
    {
      return 1.0;
    }
    if (x < 2.3)
    {
      const double s = (x - 2.0) / 0.3; // smooth step from 1 to 0.25
      return 1.0 - 0.75 * s * s * (3.0 - 2.0 * s);
    }
    if (x < 4.75)
    {
      return 0.25;
    }
    return std::sqrt(std::max(0.0, 0.0625 - (x - 4.75) * (x - 4.75)));
  };
  return test::surfaceOfRevolution(radius, 0.0, 5.0, 0.05);
}

/// A round body of radius 1.2 on [0, 2.4], a neck out to a cone that narrows from radius 0.7 at x = 2.7 to 0.06 at
/// x = 5.4, and a tube of radius 0.06 on to a round tip at x = 6.2: a limb that widens gradually, as a hind leg does.
test::Mesh taperedLimb()
{
  const auto radius = [](double x) {
    if (x < 1.2)
    {
      return std::sqrt(std::max(0.0, 1.44 - (1.2 - x) * (1.2 - x)));
    }
    if (x < 2.4)
    {
      return 1.2;
    }
    if (x < 2.7)
    {
      const double s = (x - 2.4) / 0.3; // smooth step from 1.2 to 0.7
      return 1.2 - 0.5 * s * s * (3.0 - 2.0 * s);
    }
    if (x < 5.4)
    {
      return 0.7 - 0.64 * (x - 2.7) / 2.7;
    }
    if (x < 6.14)
    {
      return 0.06;
    }
    return std::sqrt(std::max(0.0, 0.0036 - (x - 6.14) * (x - 6.14)));
  };
  return test::surfaceOfRevolution(radius, 0.0, 6.2, 0.06);
}

/// A tube of radius 0.2 from a round tip at x = 0 to x = 3, standing on the underside of a plate of radius 4 and
/// thickness 0.3 (x from 3 to 3.3): a chair's leg under its seat.
test::Mesh tubeUnderAPlate()
{
  const auto radius = [](double x) {
    if (x < 0.2)
    {
      return std::sqrt(std::max(0.0, 0.04 - (0.2 - x) * (0.2 - x)));
    }
    if (x < 3.0)
    {
      return 0.2;
    }
    if (x < 3.01)
    {
      return 0.2 + 3.8 * (x - 3.0) / 0.01; // the plate's flat underside
    }
    if (x < 3.29)
    {
      return 4.0;
    }
    return std::max(0.0, 4.0 * (3.3 - x) / 0.01); // its flat top
  };
  return test::surfaceOfRevolution(radius, 0.0, 3.3, 0.12);
}

test::Mesh twoMeshes(const test::Mesh& a, const test::Mesh& b, const Eigen::RowVector3d& shift)
{
  test::Mesh both;
  both.positions.resize(a.positions.rows() + b.positions.rows(), 3);
  both.positions << a.positions, b.positions.rowwise() + shift;
  both.triangles.resize(a.triangles.rows() + b.triangles.rows(), 3);
  both.triangles << a.triangles, (b.triangles.array() + static_cast<std::int32_t>(a.positions.rows())).matrix();
  return both;
}

int limbCount(const std::vector<std::int32_t>& limb)
{
  return 1 + *std::max_element(limb.begin(), limb.end());
}

TEST(LimbRegions, TheClubsTubeIsALimbUpToItsNeck)
{
  const test::Mesh mesh = club();
  const std::vector<std::int32_t> limb = limbRegions(mesh.positions, mesh.triangles, LimbOptions());
  ASSERT_EQ(limb.size(), static_cast<std::size_t>(mesh.positions.rows()));
  ASSERT_EQ(limbCount(limb), 1);
  for (Eigen::Index v = 0; v < mesh.positions.rows(); ++v)
  {
    const double x = mesh.positions(v, 0);
    if (x >= 2.5)
    {
      EXPECT_EQ(limb[v], 0) << "tube vertex at x = " << x;
    }
    if (x <= 1.8)
    {
      EXPECT_EQ(limb[v], -1) << "body vertex at x = " << x;
    }
  }
}

TEST(LimbRegions, AGraduallyWideningLimbGoesOnUpWhileItsIsolineWrapsAroundIt)
{
  // The cross-section is 4× its narrowest at radius 0.24 (x ≈ 4.64); it goes on widening up to 0.4 of the body's
  // (radius 0.48, x ≈ 3.6) around a cone, so the limb reaches about x = 3.6, and without the extension only 4.64.
  const test::Mesh mesh = taperedLimb();
  LimbOptions rootOnly;
  rootOnly.extensionShare = 0.0;
  const std::vector<std::int32_t> limb = limbRegions(mesh.positions, mesh.triangles, LimbOptions());
  const std::vector<std::int32_t> shorter = limbRegions(mesh.positions, mesh.triangles, rootOnly);
  ASSERT_EQ(limbCount(limb), 1);
  ASSERT_EQ(limbCount(shorter), 1);
  double lowest = HUGE_VAL, lowestShorter = HUGE_VAL;
  for (Eigen::Index v = 0; v < mesh.positions.rows(); ++v)
  {
    const double x = mesh.positions(v, 0);
    if (x >= 5.0)
    {
      EXPECT_EQ(limb[v], 0) << "tube vertex at x = " << x;
    }
    if (x <= 3.2)
    {
      EXPECT_EQ(limb[v], -1) << "vertex at x = " << x;
    }
    lowest = limb[v] == 0 ? std::min(lowest, x) : lowest;
    lowestShorter = shorter[v] == 0 ? std::min(lowestShorter, x) : lowestShorter;
  }
  EXPECT_NEAR(lowest, 3.6, 0.25);
  EXPECT_NEAR(lowestShorter, 4.64, 0.25);

  // Far from the origin (coordinates about 10⁸) the isolines' flatness does not cancel: the same reach.
  const Points far = mesh.positions.rowwise() + Eigen::RowVector3d(1.0e8, -2.0e8, 3.0e8);
  const std::vector<std::int32_t> farLimb = limbRegions(far, mesh.triangles, LimbOptions());
  double lowestFar = HUGE_VAL;
  for (Eigen::Index v = 0; v < mesh.positions.rows(); ++v)
  {
    lowestFar = farLimb[v] == 0 ? std::min(lowestFar, mesh.positions(v, 0)) : lowestFar;
  }
  EXPECT_NEAR(lowestFar, lowest, 0.1);
}

TEST(LimbRegions, ALegStopsWhereItsIsolineLiesFlatOnAPlate)
{
  // Past the tube's root the isoline is a circle on the plate's flat underside: the limb stops there. Without the
  // flatness check it would go on over the plate while the circle stays below 0.4 of the widest isoline.
  const test::Mesh mesh = tubeUnderAPlate();
  LimbOptions noFlatness;
  noFlatness.plateFlatness = 1.0; // the isoline never counts as flat
  const std::vector<std::int32_t> limb = limbRegions(mesh.positions, mesh.triangles, LimbOptions());
  const std::vector<std::int32_t> spread = limbRegions(mesh.positions, mesh.triangles, noFlatness);
  const auto tubeLimb = limb[0]; // vertex 0 is the tube's tip
  ASSERT_GE(tubeLimb, 0);
  double widest = 0.0, widestSpread = 0.0;
  for (Eigen::Index v = 0; v < mesh.positions.rows(); ++v)
  {
    const double r = mesh.positions.row(v).tail<2>().norm();
    if (mesh.positions(v, 0) <= 2.5)
    {
      EXPECT_EQ(limb[v], tubeLimb) << "tube vertex at x = " << mesh.positions(v, 0);
    }
    widest = limb[v] == tubeLimb ? std::max(widest, r) : widest;
    widestSpread = spread[v] == spread[0] ? std::max(widestSpread, r) : widestSpread;
  }
  EXPECT_LT(widest, 1.0);       // the root: 4× the tube, radius 0.8 on the plate
  EXPECT_GT(widestSpread, 1.3); // 0.4 of the rim: radius 1.6
}

TEST(LimbRegions, RoundShapesHaveNone)
{
  test::Mesh ellipsoid = test::icosphere(4);
  ellipsoid.positions.col(2) *= 1.5;
  for (const test::Mesh& mesh : { test::icosphere(4), ellipsoid })
  {
    const std::vector<std::int32_t> limb = limbRegions(mesh.positions, mesh.triangles, LimbOptions());
    EXPECT_EQ(std::count(limb.begin(), limb.end(), -1), mesh.positions.rows());
  }
}

TEST(LimbRegions, SameLimbsAtAnyScaleAndOnEachComponent)
{
  const test::Mesh mesh = club();
  const std::vector<std::int32_t> limb = limbRegions(mesh.positions, mesh.triangles, LimbOptions());
  const Points scaled = 8.0 * mesh.positions; // exact in floating point: the same distances, times 8
  EXPECT_EQ(limbRegions(scaled, mesh.triangles, LimbOptions()), limb);

  // Two clubs, the second one turned end for end: one limb each.
  test::Mesh turned = mesh;
  turned.positions.col(0) *= -1.0;
  turned.triangles.col(1).swap(turned.triangles.col(2));
  const test::Mesh both = twoMeshes(mesh, turned, Eigen::RowVector3d(0.0, 10.0, 0.0));
  const std::vector<std::int32_t> limbs = limbRegions(both.positions, both.triangles, LimbOptions());
  ASSERT_EQ(limbCount(limbs), 2);
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  std::set<std::int32_t> first(limbs.begin(), limbs.begin() + static_cast<std::ptrdiff_t>(n));
  std::set<std::int32_t> second(limbs.begin() + static_cast<std::ptrdiff_t>(n), limbs.end());
  EXPECT_EQ(first.size(), 2u);  // −1 and its own limb
  EXPECT_EQ(second.size(), 2u); // the same
  EXPECT_NE(*first.rbegin(), *second.rbegin());

  LimbOptions one;
  one.maximumLimbs = 1;
  EXPECT_EQ(limbCount(limbRegions(both.positions, both.triangles, one)), 1);
  LimbOptions none;
  none.maximumLimbs = 0;
  const std::vector<std::int32_t> off = limbRegions(both.positions, both.triangles, none);
  EXPECT_EQ(std::count(off.begin(), off.end(), -1), both.positions.rows());
}

TEST(LimbRegions, PointsNoTriangleUsesAreLeftOut)
{
  // 30,000 unused points far away would push the club past the coarse size and stretch the grid: they are left out.
  const test::Mesh mesh = club();
  const Eigen::Index n = mesh.positions.rows();
  Points withUnused(n + 30000, 3);
  withUnused.topRows(n) = mesh.positions;
  for (Eigen::Index k = 0; k < 30000; ++k)
  {
    withUnused.row(n + k) = Eigen::RowVector3d(100.0 + 0.01 * static_cast<double>(k), 50.0, -20.0);
  }
  const std::vector<std::int32_t> alone = limbRegions(mesh.positions, mesh.triangles, LimbOptions());
  const std::vector<std::int32_t> limb = limbRegions(withUnused, mesh.triangles, LimbOptions());
  ASSERT_EQ(limb.size(), static_cast<std::size_t>(n + 30000));
  EXPECT_TRUE(std::equal(alone.begin(), alone.end(), limb.begin()));
  EXPECT_EQ(std::count(limb.begin() + n, limb.end(), -1), 30000);
}

TEST(LimbRegions, ALargeMeshIsAnalysedOnAClusteredCopy)
{
  const test::Mesh mesh = club(); // about 7k vertices; clustered to at most 600
  LimbOptions coarse;
  coarse.coarseVertices = 600;
  const std::vector<std::int32_t> limb = limbRegions(mesh.positions, mesh.triangles, coarse);
  ASSERT_EQ(limbCount(limb), 1);
  for (Eigen::Index v = 0; v < mesh.positions.rows(); ++v)
  {
    const double x = mesh.positions(v, 0);
    if (x >= 2.8)
    {
      EXPECT_EQ(limb[v], 0) << "tube vertex at x = " << x;
    }
    if (x <= 1.5)
    {
      EXPECT_EQ(limb[v], -1) << "body vertex at x = " << x;
    }
  }
}

TEST(LimbRegions, TheWolfsLegsAndTail)
{
  std::ifstream in(std::string(LPS_TEST_DATA) + "/wolf0.off");
  const OffMesh off = parseOff(in);
  Points positions(static_cast<Eigen::Index>(off.points.size() / 3), 3);
  std::copy(off.points.begin(), off.points.end(), positions.data());
  const Triangles triangles = fanTriangulate(off.faceOffsets, off.faceIndices);
  const std::vector<std::int32_t> limb = limbRegions(positions, triangles, LimbOptions());
  EXPECT_EQ(limbCount(limb), 5); // four legs and the tail
  // The wolf stands on z = 0: every vertex of its paws is in a leg, and the four paws are four legs.
  const double height = positions.col(2).maxCoeff() - positions.col(2).minCoeff();
  std::set<std::int32_t> paws;
  for (Eigen::Index v = 0; v < positions.rows(); ++v)
  {
    if (positions(v, 2) - positions.col(2).minCoeff() < 0.03 * height)
    {
      EXPECT_GE(limb[v], 0) << "paw vertex " << v;
      paws.insert(limb[v]);
    }
  }
  EXPECT_EQ(paws.size(), 4u);
  // Each limb is one edge-connected piece.
  std::vector<std::int32_t> seen(limb.size(), -1);
  for (std::int32_t k = 0; k < limbCount(limb); ++k)
  {
    const auto start = std::find(limb.begin(), limb.end(), k) - limb.begin();
    std::vector<std::int32_t> stack{ static_cast<std::int32_t>(start) };
    seen[start] = k;
    std::size_t reached = 0;
    while (!stack.empty())
    {
      const std::int32_t v = stack.back();
      stack.pop_back();
      ++reached;
      for (Eigen::Index f = 0; f < triangles.rows(); ++f) // small mesh: a scan per vertex is fine
      {
        for (int c = 0; c < 3; ++c)
        {
          if (triangles(f, c) == v)
          {
            for (int d = 0; d < 3; ++d)
            {
              const std::int32_t w = triangles(f, d);
              if (limb[w] == k && seen[w] != k)
              {
                seen[w] = k;
                stack.push_back(w);
              }
            }
          }
        }
      }
    }
    EXPECT_EQ(reached, static_cast<std::size_t>(std::count(limb.begin(), limb.end(), k))) << "limb " << k;
  }
}

TEST(LimbRegions, RefusesBadOptionsAndCorners)
{
  const test::Mesh mesh = test::icosphere(1);
  const auto refuses = [&](const LimbOptions& options) {
    EXPECT_THROW(limbRegions(mesh.positions, mesh.triangles, options), std::invalid_argument);
  };
  LimbOptions o;
  o.sources = 0;
  refuses(o);
  o = LimbOptions();
  o.persistence = 0.0;
  refuses(o);
  o.persistence = std::nan("");
  refuses(o);
  o = LimbOptions();
  o.rootGrowth = 1.0;
  refuses(o);
  o.rootGrowth = HUGE_VAL;
  refuses(o);
  o = LimbOptions();
  o.elongation = -1.0;
  refuses(o);
  o = LimbOptions();
  o.extensionShare = -0.1;
  refuses(o);
  o.extensionShare = 1.5;
  refuses(o);
  o.extensionShare = std::nan("");
  refuses(o);
  o = LimbOptions();
  o.plateFlatness = -0.1;
  refuses(o);
  o.plateFlatness = 1.5;
  refuses(o);
  o.plateFlatness = std::nan("");
  refuses(o);
  o = LimbOptions();
  o.maximumLimbs = -1;
  refuses(o);
  o = LimbOptions();
  o.coarseVertices = 10;
  refuses(o);
  o = LimbOptions();
  o.maximumLimbs = std::numeric_limits<int>::max(); // no overflow in the number of tips tried
  EXPECT_EQ(limbRegions(mesh.positions, mesh.triangles, o).size(), static_cast<std::size_t>(mesh.positions.rows()));
  Triangles bad = mesh.triangles;
  bad(0, 0) = static_cast<std::int32_t>(mesh.positions.rows());
  EXPECT_THROW(limbRegions(mesh.positions, bad, LimbOptions()), std::invalid_argument);
  EXPECT_TRUE(limbRegions(Points(0, 3), Triangles(0, 3), LimbOptions()).empty());
  // Repeated corners (degenerate triangles) and isolated vertices are allowed.
  Triangles repeated(mesh.triangles.rows() + 1, 3);
  repeated << mesh.triangles, Eigen::RowVector3i(0, 0, 1).cast<std::int32_t>();
  Points withIsolated(mesh.positions.rows() + 1, 3);
  withIsolated << mesh.positions, Eigen::RowVector3d(5.0, 5.0, 5.0);
  const std::vector<std::int32_t> limb = limbRegions(withIsolated, repeated, LimbOptions());
  EXPECT_EQ(limb.size(), static_cast<std::size_t>(withIsolated.rows()));
  EXPECT_EQ(limb.back(), -1);
}

} // namespace
} // namespace lps
