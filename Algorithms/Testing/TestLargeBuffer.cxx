#include "LargePageAllocator.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <utility>

namespace
{
void fill(lps::LargeBuffer<std::uint64_t>& buffer, std::uint64_t seed)
{
  for (std::size_t i = 0; i < buffer.size(); ++i)
  {
    buffer[i] = seed + i;
  }
}

bool holds(const lps::LargeBuffer<std::uint64_t>& buffer, std::uint64_t seed)
{
  for (std::size_t i = 0; i < buffer.size(); ++i)
  {
    if (buffer[i] != seed + i)
    {
      return false;
    }
  }
  return true;
}
} // namespace

TEST(LargeBuffer, SmallAndMappedBuffersHoldTheirValuesAndMove)
{
  // 4 KiB (from the allocator) and 40 MiB (a mapping of its own, on Linux).
  for (std::size_t size : { std::size_t(512), std::size_t(40) << 17 })
  {
    lps::LargeBuffer<std::uint64_t> buffer(size);
    ASSERT_EQ(buffer.size(), size);
    ASSERT_NE(buffer.data(), nullptr);
    fill(buffer, 7);
    lps::LargeBuffer<std::uint64_t> moved(std::move(buffer));
    EXPECT_TRUE(buffer.empty());
    EXPECT_EQ(buffer.data(), nullptr);
    EXPECT_TRUE(holds(moved, 7));
    lps::LargeBuffer<std::uint64_t> other(size / 2);
    fill(other, 11);
    other = std::move(moved); // frees other's storage, takes moved's
    EXPECT_EQ(other.size(), size);
    EXPECT_TRUE(holds(other, 7));
    other = lps::LargeBuffer<std::uint64_t>(3);
    EXPECT_EQ(other.size(), 3u);
  }
  EXPECT_TRUE(lps::LargeBuffer<double>().empty());
  EXPECT_TRUE(lps::LargeBuffer<double>(0).empty());
}
