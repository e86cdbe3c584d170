#include "RayVisibility.h"

#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

TEST(RayVisibility, ConvexSphereSeesItsFrontCap)
{
  // On a convex mesh a vertex v is visible from e exactly when e lies outside the tangent plane at v (up to the
  // mesh's facets): test the vertices far from the horizon, where the polyhedral and smooth answers agree.
  const lps::test::Mesh sphere = lps::test::icosphere(3);
  const lps::RayVisibility rays(sphere.positions, sphere.triangles);
  const Eigen::Vector3d eye(0.0, 0.0, 4.0);
  const std::vector<unsigned char> visible = rays.visibleFrom(eye);
  ASSERT_EQ(visible.size(), static_cast<std::size_t>(sphere.positions.rows()));
  int checked = 0;
  for (Eigen::Index v = 0; v < sphere.positions.rows(); ++v)
  {
    const Eigen::Vector3d p = sphere.positions.row(v).transpose();
    const double facing = (eye - p).normalized().dot(p); // > 0: in front of the tangent plane
    if (std::abs(facing) > 0.1)
    {
      EXPECT_EQ(visible[static_cast<std::size_t>(v)], facing > 0 ? 1 : 0) << "vertex " << v;
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
}

TEST(RayVisibility, NearSquareHidesTheFarOne)
{
  // Two parallel squares, z = 0 (near, 2×2) and z = -1 (far, 6×6), eye on the z axis: the far square's centre is
  // hidden, its corners are seen past the near square.
  lps::Points p(9, 3);
  p << -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0, //
    -3, -3, -1, 3, -3, -1, 3, 3, -1, -3, 3, -1, 0, 0, -1;
  lps::Triangles t(6, 3);
  t << 0, 1, 2, 0, 2, 3, 4, 5, 8, 5, 6, 8, 6, 7, 8, 7, 4, 8;
  const lps::RayVisibility rays(p, t);
  const std::vector<unsigned char> visible = rays.visibleFrom(Eigen::Vector3d(0.0, 0.0, 5.0));
  for (int v = 0; v < 4; ++v)
  {
    EXPECT_EQ(visible[v], 1) << v;
  }
  for (int v = 4; v < 8; ++v)
  {
    EXPECT_EQ(visible[v], 1) << v;
  }
  EXPECT_EQ(visible[8], 0);
  EXPECT_TRUE(rays.occluded(Eigen::Vector3d(0.0, 0.0, 5.0), 8));
  // From below, the near square is hidden behind the far one (which hides everything within its shadow).
  const std::vector<unsigned char> below = rays.visibleFrom(Eigen::Vector3d(0.0, 0.0, -5.0));
  for (int v = 0; v < 4; ++v)
  {
    EXPECT_EQ(below[v], 0) << v;
  }
  EXPECT_EQ(below[8], 1);
}

TEST(RayVisibility, RejectsBadTriangles)
{
  lps::Points p(3, 3);
  p.setZero();
  lps::Triangles t(1, 3);
  t << 0, 1, 3;
  EXPECT_THROW(lps::RayVisibility(p, t), std::invalid_argument);
}
