#include "BoxUnion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace lps
{
namespace
{

TEST(BoxUnion, HoldsEveryNonEmptyBoxAndSkipsEmptyOnes)
{
  const std::vector<double> boxes = { 0, 1, 0, 1, 0, 1, /* empty: */ 1, -1, 1, -1, 1, -1, -2, 0.5, 0.5, 3, 0, 0 };
  EXPECT_EQ(boxUnion(boxes), (std::array<double, 6>{ -2, 1, 0, 3, 0, 1 }));
}

TEST(BoxUnion, NoBoxGivesTheEmptyBox)
{
  for (const auto& boxes : { std::vector<double>{}, std::vector<double>{ 1, -1, 1, -1, 1, -1 } })
  {
    const std::array<double, 6> box = boxUnion(boxes);
    EXPECT_TRUE(std::isinf(box[0]) && box[0] > 0 && std::isinf(box[1]) && box[1] < 0);
    EXPECT_GT(box[0], box[1]) << "still empty by the same rule";
  }
  EXPECT_THROW(boxUnion({ 0, 1, 0 }), std::invalid_argument);
}

} // namespace
} // namespace lps
