#include "PolygonTriangulation.h"

#include <gtest/gtest.h>

namespace lps
{
namespace
{

TEST(PolygonTriangulation, FansQuadsAndPentagonsAndKeepsTriangles)
{
  const Triangles t = fanTriangulate({ 0, 3, 7, 12 }, { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11 });
  ASSERT_EQ(t.rows(), 1 + 2 + 3);
  Triangles expected(6, 3);
  expected << 0, 1, 2, 3, 4, 5, 3, 5, 6, 7, 8, 9, 7, 9, 10, 7, 10, 11;
  EXPECT_EQ(t, expected);
}

TEST(PolygonTriangulation, RejectsPolygonsWithFewerThanThreeCorners)
{
  EXPECT_THROW(fanTriangulate({ 0, 2 }, { 0, 1 }), std::invalid_argument);
  EXPECT_EQ(fanTriangulate({ 0 }, {}).rows(), 0);
}

} // namespace
} // namespace lps
