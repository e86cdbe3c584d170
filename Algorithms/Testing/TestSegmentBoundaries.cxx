#include "SegmentBoundaries.h"

#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>
#include <thread>
#include <tuple>

namespace lps
{
namespace
{

constexpr int Cells = 20;

/// The mesh's triangles appended as polygons (offsets from a leading 0, corners); returns each one's centroid.
std::vector<Eigen::RowVector3d> triangleCentroids(
  const test::Mesh& mesh, std::vector<std::int64_t>& offsets, std::vector<std::int64_t>& corners)
{
  std::vector<Eigen::RowVector3d> centroids;
  offsets.assign(1, 0);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
  {
    corners.insert(corners.end(), { mesh.triangles(t, 0), mesh.triangles(t, 1), mesh.triangles(t, 2) });
    offsets.push_back(static_cast<std::int64_t>(corners.size()));
    centroids.push_back((mesh.positions.row(mesh.triangles(t, 0)) + mesh.positions.row(mesh.triangles(t, 1)) +
                          mesh.positions.row(mesh.triangles(t, 2))) /
      3.0);
  }
  return centroids;
}

/// A Cells × Cells grid folded along x = 10: the half x > 10 turned by `angle` about the fold, up towards the
/// triangles' normal side (+z) for angle > 0 (a concave valley), down for angle < 0 (a convex ridge).
struct FoldedGrid
{
  explicit FoldedGrid(double angle)
  {
    const test::Mesh mesh = test::planarGrid(Cells);
    positions = mesh.positions;
    for (Eigen::Index v = 0; v < positions.rows(); ++v)
    {
      const double x = positions(v, 0);
      if (x > 10.0)
      {
        positions(v, 0) = 10.0 + (x - 10.0) * std::cos(angle);
        positions(v, 2) = (x - 10.0) * std::sin(angle);
      }
    }
    // The unfolded grid's centroids, to say which side of the fold a face is on and how far.
    for (const Eigen::RowVector3d& c : triangleCentroids(mesh, offsets, corners))
    {
      centroidX.push_back(c[0]);
      centroidY.push_back(c[1]);
    }
  }

  std::vector<std::int32_t> labelsLeftOf(const std::function<double(double y)>& split) const
  {
    std::vector<std::int32_t> labels;
    for (std::size_t f = 0; f < centroidX.size(); ++f)
    {
      labels.push_back(centroidX[f] < split(centroidY[f]) ? 0 : 1);
    }
    return labels;
  }

  Points positions;
  std::vector<std::int64_t> offsets, corners;
  std::vector<double> centroidX, centroidY;
};

BoundarySmoothingOptions reaching(double reach)
{
  BoundarySmoothingOptions options;
  options.reach = reach;
  return options;
}

TEST(SegmentBoundaries, BoundaryMovesOntoAConcaveCrease)
{
  const FoldedGrid valley(M_PI / 3);
  const auto start = valley.labelsLeftOf([](double) { return 12.0; });
  const auto smoothed = smoothSegmentBoundaries(valley.offsets, valley.corners, valley.positions, start, reaching(0.2));
  EXPECT_EQ(smoothed, valley.labelsLeftOf([](double) { return 10.0; })) << "the boundary two columns off the "
                                                                           "crease moves onto it";
}

TEST(SegmentBoundaries, StraightBoundaryBesideAConvexRidgeStays)
{
  // Convex creases are not part boundaries (the minima rule): a straight boundary has nothing to gain.
  const FoldedGrid ridge(-M_PI / 3);
  const auto start = ridge.labelsLeftOf([](double) { return 12.0; });
  EXPECT_EQ(smoothSegmentBoundaries(ridge.offsets, ridge.corners, ridge.positions, start, reaching(0.2)), start);
}

TEST(SegmentBoundaries, JaggedBoundaryOnAPlaneStraightens)
{
  const FoldedGrid plane(0.0);
  // Rows alternate between splitting at x = 8 and x = 12: the boundary zig-zags by four columns.
  const auto start = plane.labelsLeftOf([](double y) { return static_cast<int>(y) % 2 == 0 ? 8.0 : 12.0; });
  const auto smoothed = smoothSegmentBoundaries(plane.offsets, plane.corners, plane.positions, start, reaching(0.2));
  // Straight: every row splits at the same column, and the two segments keep their sizes about equal.
  std::set<int> splits;
  for (int row = 0; row < Cells; ++row)
  {
    int left = 0;
    for (std::size_t f = 0; f < smoothed.size(); ++f)
    {
      if (static_cast<int>(plane.centroidY[f]) == row && smoothed[f] == 0)
      {
        ++left;
      }
    }
    splits.insert(left);
  }
  EXPECT_EQ(splits.size(), 1u);
  EXPECT_NEAR(*splits.begin(), 2 * 10, 2 * 2) << "triangles left of the split, two per column";
}

TEST(SegmentBoundaries, FacesBeyondTheReachKeepTheirLabels)
{
  const FoldedGrid valley(M_PI / 3);
  const auto start = valley.labelsLeftOf([](double) { return 16.0; });
  // √area ≈ 24.5: a reach of 0.05 is about 1.2 units, too short to get from x = 16 to the crease at x = 10.
  const auto smoothed =
    smoothSegmentBoundaries(valley.offsets, valley.corners, valley.positions, start, reaching(0.05));
  for (std::size_t f = 0; f < smoothed.size(); ++f)
  {
    if (std::abs(valley.centroidX[f] - 16.0) > 2.0)
    {
      EXPECT_EQ(smoothed[f], start[f]) << "face " << f;
    }
  }
}

TEST(SegmentBoundaries, NoSegmentVanishes)
{
  // A strip two columns wide between two large segments would cost less as no boundary at all.
  const FoldedGrid plane(0.0);
  std::vector<std::int32_t> start;
  for (std::size_t f = 0; f < plane.centroidX.size(); ++f)
  {
    start.push_back(plane.centroidX[f] < 9.0 ? 0 : plane.centroidX[f] < 11.0 ? 2 : 1);
  }
  BoundarySmoothingOptions strong = reaching(0.3);
  strong.smoothness = 4.0;
  const auto smoothed = smoothSegmentBoundaries(plane.offsets, plane.corners, plane.positions, start, strong);
  EXPECT_EQ(std::set<std::int32_t>(smoothed.begin(), smoothed.end()), (std::set<std::int32_t>{ 0, 1, 2 }));
}

TEST(SegmentBoundaries, ResultDoesNotDependOnTheOrderOfTheFaces)
{
  const FoldedGrid valley(M_PI / 4);
  const auto start = valley.labelsLeftOf([](double y) { return 12.0 + std::sin(y); });
  const auto smoothed = smoothSegmentBoundaries(valley.offsets, valley.corners, valley.positions, start, reaching(0.2));
  std::vector<std::size_t> order(start.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(3));
  std::vector<std::int64_t> offsets{ 0 }, corners;
  std::vector<std::int32_t> shuffledStart;
  for (const std::size_t f : order)
  {
    corners.insert(
      corners.end(), valley.corners.begin() + valley.offsets[f], valley.corners.begin() + valley.offsets[f + 1]);
    offsets.push_back(static_cast<std::int64_t>(corners.size()));
    shuffledStart.push_back(start[f]);
  }
  const auto shuffled = smoothSegmentBoundaries(offsets, corners, valley.positions, shuffledStart, reaching(0.2));
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    EXPECT_EQ(shuffled[k], smoothed[order[k]]) << "face " << order[k];
  }
  EXPECT_NE(smoothed, start) << "the case moves some faces";
}

/// Four jagged square patches (labels 1..4) far apart on a flat 60 × 60 grid (label 0): their moves read and write
/// disjoint faces, so they run side by side in one wave.
struct PatchGrid
{
  PatchGrid()
  {
    const test::Mesh mesh = test::planarGrid(60, 0.2);
    positions = mesh.positions;
    for (const Eigen::RowVector3d& c : triangleCentroids(mesh, offsets, corners))
    {
      const double wobble = std::sin(3.0 * (c[0] + c[1]));
      std::int32_t label = 0;
      for (std::int32_t k = 0; k < 4; ++k)
      {
        const double x0 = k % 2 == 0 ? 8.0 : 40.0, y0 = k < 2 ? 8.0 : 40.0;
        if (c[0] > x0 + wobble && c[0] < x0 + 12.0 + wobble && c[1] > y0 - wobble && c[1] < y0 + 12.0 - wobble)
        {
          label = k + 1;
        }
      }
      start.push_back(label);
    }
  }

  Points positions;
  std::vector<std::int64_t> offsets, corners;
  std::vector<std::int32_t> start;
};

/// Each index of a short range (the labels of a wave) on a thread of its own, a long one in two halves.
void threadPerIndex(std::size_t n, const RangeBody& body)
{
  std::vector<std::thread> threads;
  const std::size_t pieces = n <= 16 ? n : 2;
  for (std::size_t i = 0; i < pieces; ++i)
  {
    threads.emplace_back([&body, i, n, pieces] { body(i * n / pieces, (i + 1) * n / pieces); });
  }
  for (std::thread& thread : threads)
  {
    thread.join();
  }
}

TEST(SegmentBoundaries, MovesOfFarApartLabelsRunSideBySideAndGiveTheSerialLabels)
{
  const PatchGrid grid;
  BoundarySmoothingOptions options = reaching(0.05); // 3 cells: the patches' reaches stay apart
  options.cycles = 1; // one pass: each move must see the ones before it, as in the serial order
  const auto serial = smoothSegmentBoundaries(grid.offsets, grid.corners, grid.positions, grid.start, options);
  const auto threaded =
    smoothSegmentBoundaries(grid.offsets, grid.corners, grid.positions, grid.start, options, {}, threadPerIndex);
  EXPECT_EQ(threaded, serial);
  EXPECT_NE(serial, grid.start) << "the case moves some faces";
  // The patches do not interact: each comes out as it does with the background alone (two labels, one after the
  // other, nothing to run side by side).
  for (std::int32_t k = 1; k <= 4; ++k)
  {
    std::vector<std::int32_t> alone(grid.start.size());
    for (std::size_t f = 0; f < alone.size(); ++f)
    {
      alone[f] = grid.start[f] == k ? 1 : 0;
    }
    const auto smoothedAlone = smoothSegmentBoundaries(grid.offsets, grid.corners, grid.positions, alone, options);
    for (std::size_t f = 0; f < alone.size(); ++f)
    {
      if (smoothedAlone[f] == 1 || grid.start[f] == k)
      {
        ASSERT_EQ(serial[f], smoothedAlone[f] == 1 ? k : 0) << "patch " << k << ", face " << f;
      }
    }
  }
}

TEST(SegmentBoundaries, PassesEndAfterOneThatLowersTheEnergyByLessThanTheTolerance)
{
  // Four labels scattered face by face (a hash of the face id): the moves interact, so later passes find more.
  PatchGrid grid;
  for (std::size_t f = 0; f < grid.start.size(); ++f)
  {
    grid.start[f] = static_cast<std::int32_t>((f * 2654435761U >> 9) % 4);
  }
  BoundarySmoothingOptions options = reaching(0.1);
  options.cycleTolerance = 0.0;
  options.cycles = 1;
  const auto onePass = smoothSegmentBoundaries(grid.offsets, grid.corners, grid.positions, grid.start, options);
  options.cycles = 8;
  const auto untilStill = smoothSegmentBoundaries(grid.offsets, grid.corners, grid.positions, grid.start, options);
  ASSERT_NE(untilStill, onePass) << "the case needs a second pass";
  // A pass lowers E by at most all of it: tolerance 1 stops after the first; a tolerance below every pass's gain
  // changes nothing.
  options.cycleTolerance = 1.0;
  EXPECT_EQ(smoothSegmentBoundaries(grid.offsets, grid.corners, grid.positions, grid.start, options), onePass);
  options.cycleTolerance = 1e-12;
  EXPECT_EQ(smoothSegmentBoundaries(grid.offsets, grid.corners, grid.positions, grid.start, options), untilStill);
}

TEST(SegmentBoundaries, OneLabelOrZeroAreaComesBackUnchanged)
{
  const FoldedGrid plane(0.0);
  const std::vector<std::int32_t> one(plane.centroidX.size(), 3);
  EXPECT_EQ(smoothSegmentBoundaries(plane.offsets, plane.corners, plane.positions, one), one);
  const auto two = plane.labelsLeftOf([](double) { return 12.0; });
  EXPECT_EQ(smoothSegmentBoundaries(plane.offsets, plane.corners, Points::Zero(plane.positions.rows(), 3), two), two);
}

TEST(SegmentBoundaries, RefusesBadInput)
{
  const FoldedGrid plane(0.0);
  const auto labels = plane.labelsLeftOf([](double) { return 12.0; });
  for (const auto& [reach, smoothness, angle, cycles] :
    { std::tuple{ 0.0, 0.5, 0.26, 4 }, std::tuple{ double(NAN), 0.5, 0.26, 4 }, std::tuple{ 0.1, 0.0, 0.26, 4 },
      std::tuple{ 0.1, double(INFINITY), 0.26, 4 }, std::tuple{ 0.1, 0.5, -1.0, 4 }, std::tuple{ 0.1, 0.5, 0.26, 0 } })
  {
    BoundarySmoothingOptions options;
    options.reach = reach;
    options.smoothness = smoothness;
    options.creaseAngle = angle;
    options.cycles = cycles;
    EXPECT_THROW(
      smoothSegmentBoundaries(plane.offsets, plane.corners, plane.positions, labels, options), std::invalid_argument);
  }
  for (const double tolerance : { -1e-3, double(NAN), double(INFINITY) })
  {
    BoundarySmoothingOptions options;
    options.cycleTolerance = tolerance;
    EXPECT_THROW(
      smoothSegmentBoundaries(plane.offsets, plane.corners, plane.positions, labels, options), std::invalid_argument);
  }
  auto negative = labels;
  negative[5] = -1;
  EXPECT_THROW(smoothSegmentBoundaries(plane.offsets, plane.corners, plane.positions, negative), std::invalid_argument);
  EXPECT_THROW(smoothSegmentBoundaries(plane.offsets, plane.corners, plane.positions,
                 std::vector<std::int32_t>(labels.begin(), labels.end() - 1)),
    std::invalid_argument);
  auto outside = plane.corners;
  outside[7] = plane.positions.rows();
  EXPECT_THROW(smoothSegmentBoundaries(plane.offsets, outside, plane.positions, labels), std::invalid_argument);
}

} // namespace
} // namespace lps
