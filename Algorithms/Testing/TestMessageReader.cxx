#include "MessageReader.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace lps
{
namespace
{

TEST(MessageReader, ReadsInTheOrderWrittenAndRefusesToReadPastTheEnd)
{
  const std::vector<std::int64_t> message = { 2, 10, 11, 7 };
  MessageReader<std::int64_t> in(message);
  const std::size_t count = in.nextSize();
  ASSERT_EQ(count, 2u);
  const std::int64_t* values = in.take(count);
  EXPECT_EQ(values[0], 10);
  EXPECT_EQ(values[1], 11);
  EXPECT_FALSE(in.done());
  EXPECT_EQ(in.next(), 7);
  EXPECT_TRUE(in.done());
  EXPECT_THROW(in.next(), std::out_of_range);
  MessageReader<std::int64_t> again(message);
  EXPECT_THROW(again.take(5), std::out_of_range); // a count from a corrupt message is caught, not read past
}

} // namespace
} // namespace lps
