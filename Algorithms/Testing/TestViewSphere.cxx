#include "ViewSphere.h"

#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
constexpr double Pi = 3.14159265358979323846;

double angleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / Pi;
}

/// The largest angle from any unit direction to its nearest direction of the set (estimated on a dense probe set).
double coveringRadiusDegrees(const std::vector<Eigen::Vector3d>& set)
{
  double worst = 0.0;
  for (const Eigen::Vector3d& probe : lps::fibonacciDirections(4000))
  {
    double nearest = 180.0;
    for (const Eigen::Vector3d& d : set)
    {
      nearest = std::min(nearest, angleDegrees(probe, d));
    }
    worst = std::max(worst, nearest);
  }
  return worst;
}
} // namespace

TEST(ViewSphere, IcosahedronSizesAndUnitLength)
{
  const int sizes[] = { 12, 42, 162, 642, 2562 };
  for (int levels = 0; levels <= 4; ++levels)
  {
    const std::vector<Eigen::Vector3d> d = lps::icosahedronDirections(levels);
    ASSERT_EQ(static_cast<int>(d.size()), sizes[levels]);
    for (const Eigen::Vector3d& x : d)
    {
      EXPECT_NEAR(x.norm(), 1.0, 1e-12);
    }
  }
  EXPECT_EQ(lps::evenDirections(42).size(), 42u);
  EXPECT_EQ(lps::evenDirections(100).size(), 100u);
  EXPECT_THROW(lps::evenDirections(0), std::invalid_argument);
}

TEST(ViewSphere, DirectionsAreEvenlySpread)
{
  // Covering radius: the largest angle to the nearest direction. Measured here for 42 directions: icosahedron
  // 20.4°, Fibonacci 23.2°; 2562 icosahedron directions: 2.6°; a clumped set would leave holes of 40° or more.
  EXPECT_LT(coveringRadiusDegrees(lps::icosahedronDirections(1)), 22.0);
  EXPECT_LT(coveringRadiusDegrees(lps::fibonacciDirections(42)), 25.0);
  EXPECT_LT(coveringRadiusDegrees(lps::icosahedronDirections(4)), 3.0);
  // No two directions coincide.
  const std::vector<Eigen::Vector3d> f = lps::fibonacciDirections(300);
  for (std::size_t i = 0; i < f.size(); ++i)
  {
    EXPECT_NEAR(f[i].norm(), 1.0, 1e-12);
    for (std::size_t j = i + 1; j < f.size(); ++j)
    {
      EXPECT_GT(angleDegrees(f[i], f[j]), 3.0);
    }
  }
}

TEST(ViewSphere, CameraModelIsResetCameras)
{
  lps::Points box(2, 3);
  box << -1, 0, 2, 3, 4, 2; // bounding box [-1,3]×[0,4]×[2,2]
  const lps::CameraModel model = lps::cameraModelOf(box, 30.0);
  EXPECT_TRUE(model.centre.isApprox(Eigen::Vector3d(1, 2, 2)));
  EXPECT_NEAR(model.radius, 0.5 * std::sqrt(32.0), 1e-12);
  EXPECT_NEAR(model.distance(), model.radius / std::sin(15.0 * Pi / 180.0), 1e-12);
  const Eigen::Vector3d eye = model.position(Eigen::Vector3d(0, 0, 2)); // direction normalised
  EXPECT_TRUE(eye.isApprox(model.centre + model.distance() * Eigen::Vector3d::UnitZ()));
  EXPECT_THROW(lps::cameraModelOf(lps::Points(0, 3), 30.0), std::invalid_argument);
  EXPECT_THROW(lps::cameraModelOf(box, 0.0), std::invalid_argument);
  EXPECT_THROW(lps::cameraModelOf(box, 180.0), std::invalid_argument);
}

/// The corners of the box [-a, a] x [-b, b] x [-c, c]: a slab long along x, medium along y, thin along z when
/// a > b > c (principal axes x, y, z).
lps::Points boxCorners(double a, double b, double c)
{
  lps::Points corners(8, 3);
  int row = 0;
  for (double x : { -a, a })
    for (double y : { -b, b })
      for (double z : { -c, c })
        corners.row(row++) << x, y, z;
  return corners;
}

TEST(ViewSphere, UpIsThePrincipalAxisNearestTheReference)
{
  const lps::Points slab = boxCorners(4.0, 2.0, 0.5);
  lps::CameraModel model = lps::cameraModelOf(slab, 30.0, Eigen::Vector3d(0.1, 1.0, 0.2));
  model.rollToReferenceUp = false;
  const Eigen::Vector3d up = model.up(Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(up.dot(Eigen::Vector3d::UnitY()), 1.0, 1e-9); // the y axis, signed towards the reference
  // Looking along y itself: the next most aligned axis (z), orthogonal to the view direction.
  const Eigen::Vector3d along = model.up(Eigen::Vector3d::UnitY());
  EXPECT_NEAR(std::abs(along.dot(Eigen::Vector3d::UnitZ())), 1.0, 1e-9);
  for (const Eigen::Vector3d& d : lps::icosahedronDirections(2))
  {
    const Eigen::Vector3d u = model.up(d);
    EXPECT_NEAR(u.norm(), 1.0, 1e-12);
    EXPECT_NEAR(u.dot(d), 0.0, 1e-12);
  }
}

TEST(ViewSphere, RolledUpIsTheReferenceInThePicture)
{
  // The reference leans away from y.
  const lps::Points slab = boxCorners(4.0, 2.0, 0.5);
  const Eigen::Vector3d reference = Eigen::Vector3d(0.3, 1.0, 0.0).normalized();
  const lps::CameraModel model = lps::cameraModelOf(slab, 30.0, reference);
  ASSERT_TRUE(model.rollToReferenceUp);
  for (const Eigen::Vector3d& d : lps::icosahedronDirections(2))
  {
    const Eigen::Vector3d u = model.up(d);
    EXPECT_NEAR(u.norm(), 1.0, 1e-12);
    EXPECT_NEAR(u.dot(d), 0.0, 1e-12);
    if (std::abs(reference.dot(d)) < std::cos(15.0 * 3.14159265358979 / 180.0))
    {
      // The reference, made orthogonal to the view: a level horizon (right = up x back is orthogonal to it).
      const Eigen::Vector3d expected = (reference - reference.dot(d) * d).normalized();
      EXPECT_NEAR(u.dot(expected), 1.0, 1e-12);
      EXPECT_NEAR(u.cross(d).dot(reference), 0.0, 1e-12);
    }
  }
  // Looking down the reference: the principal axis rule (x, the next most aligned one after y), not degenerate.
  const Eigen::Vector3d down = model.up(reference);
  EXPECT_NEAR(down.norm(), 1.0, 1e-12);
  EXPECT_NEAR(down.dot(reference), 0.0, 1e-12);
}

TEST(ViewSphere, AutomaticUpIsTheAxisTheMeshStandsOn)
{
  // A figure standing on two feet along +Z (tall along z), and a four-legged animal along +Y (long along x).
  const auto box = [](lps::Points& points, int& row, double x0, double x1, double y0, double y1, double z0, double z1) {
    for (double x : { x0, x1 })
      for (double y : { y0, y1 })
        for (double z : { z0, z1 })
          points.row(row++) << x, y, z;
  };
  lps::Points figure(24, 3);
  int row = 0;
  box(figure, row, -1.0, 1.0, -0.5, 0.5, 2.0, 6.0);  // body
  box(figure, row, -1.0, -0.6, -0.7, 0.4, 0.0, 2.0); // legs down to z = 0, the feet a little forward
  box(figure, row, 0.6, 1.0, -0.7, 0.4, 0.0, 2.0);
  EXPECT_EQ(lps::automaticUp(figure), Eigen::Vector3d::UnitZ());
  lps::Points animal(40, 3);
  row = 0;
  box(animal, row, -3.0, 3.0, 1.5, 3.0, -1.0, 1.0); // body
  for (double x : { -2.8, 2.4 })
    for (double z : { -0.9, 0.5 })
      box(animal, row, x, x + 0.4, 0.0, 1.5, z, z + 0.4); // legs down to y = 0
  EXPECT_EQ(lps::automaticUp(animal), Eigen::Vector3d::UnitY());
  // Pieces combine into the whole: the support of the halves is the support of the animal.
  const Eigen::Vector3d lo = animal.colwise().minCoeff().transpose(), hi = animal.colwise().maxCoeff().transpose();
  const lps::BottomSupport halves =
    lps::combined(lps::bottomSupport(animal.topRows(20), lo, hi), lps::bottomSupport(animal.bottomRows(20), lo, hi));
  EXPECT_EQ(lps::automaticUp(halves, lo, hi), Eigen::Vector3d::UnitY());
  EXPECT_THROW(lps::automaticUp(lps::Points(0, 3)), std::invalid_argument);
}

TEST(ViewSphere, ViewsFromAboveAreTheOnlyOnesScored)
{
  lps::ViewSearchOptions options;
  options.above = Eigen::Vector3d::UnitY();
  // U grows towards -y: the best view from above is on the horizon, never below it.
  const lps::ViewSearchResult result =
    lps::searchBestView([](const Eigen::Vector3d& d) { return 1.0 - d.y(); }, options);
  for (const lps::EvaluatedView& view : result.views)
  {
    EXPECT_GE(view.direction.y(), 0.0);
  }
  EXPECT_NEAR(result.bestDirection.y(), 0.0, 0.02);
  EXPECT_NEAR(result.bestScore, 1.0, 0.02);
}

TEST(ViewSphere, RankSumWithTies)
{
  // Column 0: 3, 1, 2, 1 → ranks 3, 0.5, 2, 0.5 (the two 1s share ranks 0 and 1). Column 1: all equal → 1.5 each.
  const double values[] = { 3, 7, 1, 7, 2, 7, 1, 7 };
  const std::vector<double> f = lps::rankSum(values, 4, 2);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_DOUBLE_EQ(f[0], 3.0 + 1.5);
  EXPECT_DOUBLE_EQ(f[1], 0.5 + 1.5);
  EXPECT_DOUBLE_EQ(f[2], 2.0 + 1.5);
  EXPECT_DOUBLE_EQ(f[3], 0.5 + 1.5);
  // Ranks of a column sum to n(n-1)/2, so Σ_v f(v) = m·n(n-1)/2.
  EXPECT_DOUBLE_EQ(f[0] + f[1] + f[2] + f[3], 2 * 6.0);
  EXPECT_THROW(lps::rankSum(values, 4, 0), std::invalid_argument);
}

TEST(ViewSphere, SearchFindsAUniqueSmoothOptimum)
{
  const Eigen::Vector3d target = Eigen::Vector3d(0.3, -0.8, 0.5).normalized();
  const lps::ViewScore score = [&](const Eigen::Vector3d& d) { return std::exp(3.0 * d.dot(target)); };
  lps::ViewSearchOptions options;
  options.toleranceDegrees = 0.25;
  const lps::ViewSearchResult result = lps::searchBestView(score, options);
  EXPECT_LT(angleDegrees(result.bestDirection, target), 0.5);
  EXPECT_GT(result.views.size(), 42u);
  EXPECT_LT(result.views.size(), 200u);
  int candidates = 0;
  for (const lps::EvaluatedView& v : result.views)
  {
    candidates += v.candidate ? 1 : 0;
    EXPECT_LE(v.score, result.bestScore);
  }
  EXPECT_EQ(candidates, 42);

  options.exhaustive = true;
  const lps::ViewSearchResult dense = lps::searchBestView(score, options);
  EXPECT_EQ(dense.views.size(), 2562u);
  EXPECT_LT(angleDegrees(dense.bestDirection, target), 3.0);
  EXPECT_GE(result.bestScore, dense.bestScore); // refinement beats the dense grid on a smooth function
}

TEST(ViewSphere, ASeedNearANeedleFindsIt)
{
  // A broad hill plus a needle 3° wide elsewhere, higher than the hill: the spread candidates and their climbs stay
  // on the hill; a seed 1° off the needle starts a climb that reaches its top.
  const Eigen::Vector3d hill = Eigen::Vector3d(0.0, 0.0, 1.0);
  const Eigen::Vector3d needle = Eigen::Vector3d(0.7, -0.2, -0.5).normalized();
  const lps::ViewScore score = [&](const Eigen::Vector3d& d) {
    const double off = angleDegrees(d, needle);
    return std::exp(d.dot(hill)) + (off < 3.0 ? 10.0 * (1.0 - off / 3.0) : 0.0);
  };
  lps::ViewSearchOptions options;
  const lps::ViewSearchResult plain = lps::searchBestView(score, options);
  EXPECT_GT(angleDegrees(plain.bestDirection, needle), 3.0);
  const Eigen::Vector3d tangent = needle.cross(Eigen::Vector3d::UnitY()).normalized();
  const double oneDegree = std::acos(-1.0) / 180.0;
  options.seeds = { (needle * std::cos(oneDegree) + tangent * std::sin(oneDegree)).normalized() };
  const lps::ViewSearchResult seeded = lps::searchBestView(score, options);
  EXPECT_LT(angleDegrees(seeded.bestDirection, needle), 0.5);
  EXPECT_GT(seeded.bestScore, 9.0); // the hill tops out at e = 2.72, the needle at 10.57
  int candidates = 0;
  for (const lps::EvaluatedView& v : seeded.views)
  {
    candidates += v.candidate ? 1 : 0;
  }
  EXPECT_EQ(candidates, 43); // the seed counts as a starting view
  options.exhaustive = true;
  EXPECT_EQ(lps::searchBestView(score, options).views.size(), 2562u); // seeds unused when exhaustive
}

TEST(ViewSphere, SearchCancelsAndRejectsBadOptions)
{
  const lps::ViewScore score = [](const Eigen::Vector3d& d) { return d.z(); };
  int calls = 0;
  EXPECT_THROW(lps::searchBestView(score, {}, [&](double) { return ++calls < 5; }), lps::Cancelled);
  EXPECT_EQ(calls, 5);
  lps::ViewSearchOptions bad;
  bad.candidates = 0;
  EXPECT_THROW(lps::searchBestView(score, bad), std::invalid_argument);
  bad = {};
  bad.toleranceDegrees = 0.0;
  EXPECT_THROW(lps::searchBestView(score, bad), std::invalid_argument);
}
