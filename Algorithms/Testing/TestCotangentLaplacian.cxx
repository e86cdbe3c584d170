#include "CotangentLaplacian.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lps
{
namespace
{

struct Case
{
  Points positions;
  Triangles triangles;
};

Points highpass(const Case& c)
{
  const MeshTopology topology = buildMeshTopology(static_cast<std::size_t>(c.positions.rows()), c.triangles);
  LargeVector<double> cot;
  cornerCotangents(c.positions, c.triangles, cot);
  Points delta;
  cotangentHighpass(c.positions, c.triangles, topology, cot, delta);
  return delta;
}

/// cot of the angle between a and b, through the angle itself (independent of the library's dot/cross form).
double cotOfAngle(const Eigen::RowVector3d& a, const Eigen::RowVector3d& b)
{
  const double angle = std::acos(a.dot(b) / (a.norm() * b.norm()));
  return std::cos(angle) / std::sin(angle);
}

TEST(CornerCotangents, EquilateralRightAndObtuseTriangles)
{
  Case c;
  c.positions.resize(9, 3);
  c.positions << 0, 0, 0, 1, 0, 0, 0.5, std::sqrt(3.0) / 2, 0, // equilateral
    0, 0, 0, 1, 0, 0, 0, 1, 0,                                 // right isosceles, right angle at corner 0
    0, 0, 0, 2, 0, 0, 1, 0.3, 0;                               // obtuse at corner 2
  c.triangles.resize(3, 3);
  c.triangles << 0, 1, 2, 3, 4, 5, 6, 7, 8;
  LargeVector<double> cot;
  cornerCotangents(c.positions, c.triangles, cot);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(cot[k], 1.0 / std::sqrt(3.0), 1e-14);
  }
  EXPECT_NEAR(cot[3], 0.0, 1e-14);
  EXPECT_NEAR(cot[4], 1.0, 1e-14);
  EXPECT_NEAR(cot[5], 1.0, 1e-14);
  const Eigen::RowVector3d a = c.positions.row(6), b = c.positions.row(7), apex = c.positions.row(8);
  EXPECT_NEAR(cot[8], cotOfAngle(a - apex, b - apex), 1e-12);
  EXPECT_LT(cot[8], 0.0); // obtuse angles give negative weights
  EXPECT_NEAR(cot[6], cotOfAngle(b - a, apex - a), 1e-12);
}

TEST(CotangentHighpass, RegularFanIsFlatAndLiftedApexGivesItsHeight)
{
  for (const double height : { 0.0, 0.37 })
  {
    Case c;
    c.positions.resize(7, 3);
    c.positions.row(0) << 0, 0, height;
    for (int k = 0; k < 6; ++k)
    {
      c.positions.row(k + 1) << std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0;
    }
    c.triangles.resize(6, 3);
    for (int k = 0; k < 6; ++k)
    {
      c.triangles.row(k) << 0, k + 1, (k + 1) % 6 + 1;
    }
    const Points delta = highpass(c);
    EXPECT_NEAR(delta(0, 0), 0.0, 1e-14);
    EXPECT_NEAR(delta(0, 1), 0.0, 1e-14);
    EXPECT_NEAR(delta(0, 2), height, 1e-14); // symmetric ring: the weighted mean is the ring's centre
  }
}

TEST(CotangentHighpass, BoundaryEdgesUseTheirOneAngle)
{
  Case c;
  c.positions.resize(3, 3);
  c.positions << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  c.triangles.resize(1, 3);
  c.triangles << 0, 1, 2;
  const Points delta = highpass(c);
  // Vertex 0: w01 = cot(45°) = 1, w02 = cot(45°) = 1 → mean of the two others.
  EXPECT_NEAR(delta(0, 0), -0.5, 1e-14);
  EXPECT_NEAR(delta(0, 1), -0.5, 1e-14);
  // Vertex 1: w10 = cot(45°) = 1, w12 = cot(90°) = 0 → C1 − C0.
  EXPECT_NEAR(delta(1, 0), 1.0, 1e-14);
  EXPECT_NEAR(delta(1, 1), 0.0, 1e-14);
}

TEST(CotangentHighpass, NonManifoldEdgeSumsEveryIncidentAngle)
{
  Case c;
  c.positions.resize(5, 3);
  c.positions << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -0.8, 0.2, 0.4, 0.1, 1.3;
  c.triangles.resize(3, 3);
  c.triangles << 0, 1, 2, 1, 0, 3, 0, 1, 4; // edge 0-1 shared by three triangles
  const Points delta = highpass(c);
  // Independent sum for vertex 0: over each triangle (0, a, b): cot(angle at b)·C_a + cot(angle at a)·C_b.
  Eigen::RowVector3d weighted = Eigen::RowVector3d::Zero();
  double sum = 0.0;
  const int others[3][2] = { { 1, 2 }, { 1, 3 }, { 1, 4 } };
  for (const auto& pair : others)
  {
    const Eigen::RowVector3d p0 = c.positions.row(0), pa = c.positions.row(pair[0]), pb = c.positions.row(pair[1]);
    const double wa = cotOfAngle(p0 - pb, pa - pb);
    const double wb = cotOfAngle(p0 - pa, pb - pa);
    weighted += wa * pa + wb * pb;
    sum += wa + wb;
  }
  const Eigen::RowVector3d expected = c.positions.row(0) - weighted / sum;
  EXPECT_LT((delta.row(0) - expected).norm(), 1e-12);
}

TEST(CotangentHighpass, DegenerateTrianglesFallBackToUniformAndIsolatedVerticesToZero)
{
  Case c;
  c.positions.resize(4, 3);
  c.positions << 0, 0, 0, 1, 0, 0, 2, 0, 0, 5, 5, 5; // collinear triangle, and an isolated vertex 3
  c.triangles.resize(1, 3);
  c.triangles << 0, 1, 2;
  LargeVector<double> cot;
  cornerCotangents(c.positions, c.triangles, cot);
  EXPECT_EQ(std::vector<double>(cot.begin(), cot.end()), std::vector<double>(3, 0.0));
  const Points delta = highpass(c);
  EXPECT_NEAR(delta(0, 0), -1.5, 1e-14); // uniform: C0 − mean(C1, C2)
  EXPECT_NEAR(delta(1, 0), 0.0, 1e-14);
  EXPECT_NEAR(delta(2, 0), 1.5, 1e-14);
  EXPECT_EQ(delta.row(3).norm(), 0.0);
}

TEST(CotangentHighpass, RepeatedCornerTriangleAddsNothing)
{
  Case c;
  c.positions.resize(4, 3);
  c.positions << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.3, 0.3, 0.9;
  c.triangles.resize(2, 3);
  c.triangles << 0, 1, 2, 0, 0, 3; // the second one repeats vertex 0
  Case clean = c;
  clean.triangles.conservativeResize(1, 3);
  clean.positions.conservativeResize(3, 3);
  const Points withRepeat = highpass(c);
  const Points without = highpass(clean);
  for (int v = 0; v < 3; ++v)
  {
    EXPECT_LT((withRepeat.row(v) - without.row(v)).norm(), 1e-15);
  }
}

} // namespace
} // namespace lps
