#include "SegFormat.h"

#include <gtest/gtest.h>

#include <sstream>

namespace lps
{
namespace
{

std::string errorOf(const std::string& text, std::int64_t expectedFaces = -1)
{
  try
  {
    parseSeg(std::string_view(text), expectedFaces);
  }
  catch (const SegFormatError& e)
  {
    return e.what();
  }
  return "";
}

TEST(SegFormat, ReadsIdsInFileOrder)
{
  EXPECT_EQ(parseSeg(std::string_view("6\n11\n6\n0\n")), (std::vector<std::int32_t>{ 6, 11, 6, 0 }));
  // CR LF, surrounding blanks, a '+' sign, no final newline and trailing blank lines are all fine.
  EXPECT_EQ(parseSeg(std::string_view(" 3\r\n+4 \r\n5\n\n\n"), 3), (std::vector<std::int32_t>{ 3, 4, 5 }));
  EXPECT_TRUE(parseSeg(std::string_view("")).empty());
}

TEST(SegFormat, RoundTrips)
{
  const std::vector<std::int32_t> labels{ 0, 7, 7, 2147483647, 3, 0 };
  std::ostringstream out;
  writeSeg(out, labels);
  EXPECT_EQ(out.str(), "0\n7\n7\n2147483647\n3\n0\n");
  std::istringstream in(out.str());
  EXPECT_EQ(parseSeg(in, 6), labels);
}

TEST(SegFormat, RejectsBadInputNamingTheLine)
{
  EXPECT_NE(errorOf("1\n2\nabc\n").find("seg line 3: 'abc' is not an integer"), std::string::npos);
  EXPECT_NE(errorOf("1\n2.5\n").find("seg line 2: '2.5' is not an integer"), std::string::npos);
  EXPECT_NE(errorOf("1 2\n").find("seg line 1"), std::string::npos);
  EXPECT_NE(errorOf("+\n").find("seg line 1"), std::string::npos);
  EXPECT_NE(errorOf("0\n-1\n").find("seg line 2: segment id -1 is negative"), std::string::npos);
  EXPECT_NE(errorOf("2147483648\n").find("exceeds"), std::string::npos);
  EXPECT_NE(errorOf("99999999999999999999\n").find("out of range"), std::string::npos);
  EXPECT_NE(errorOf("1\n\n2\n").find("seg line 2: blank line"), std::string::npos);
  EXPECT_NE(errorOf("1\n2\n", 3).find("has 2 segment ids but the mesh has 3 faces"), std::string::npos);
  EXPECT_NE(errorOf("1\n2\n3\n4\n", 3).find("has 4 segment ids"), std::string::npos);
  EXPECT_EQ(errorOf("1\n2\n", 2), "");
}

TEST(SegFormat, WriteRejectsNegativeIds)
{
  std::ostringstream out;
  EXPECT_THROW(writeSeg(out, { 1, -2 }), std::invalid_argument);
}

} // namespace
} // namespace lps
