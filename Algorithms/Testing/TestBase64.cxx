#include "Base64.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace
{
/// Base64 by its definition: the input read as a bit string, six bits per character.
std::string byDefinition(const std::vector<unsigned char>& bytes, std::size_t triples)
{
  std::string out;
  for (std::size_t bit = 0; bit < 24 * triples; bit += 6)
  {
    int value = 0;
    for (std::size_t b = bit; b < bit + 6; ++b)
    {
      value = 2 * value + ((bytes[b / 8] >> (7 - b % 8)) & 1);
    }
    out += lps::Base64Alphabet[value];
  }
  return out;
}

std::string encoded(const std::vector<unsigned char>& bytes, std::size_t triples, std::size_t readable)
{
  std::string out(4 * triples, '?');
  lps::encodeBase64Triples(bytes.data(), triples, out.data(), readable);
  return out;
}
} // namespace

TEST(Base64, GivesTheStandardsExamples)
{
  // RFC 4648, section 10.
  const std::string text = "foobar";
  const std::vector<unsigned char> bytes(text.begin(), text.end());
  EXPECT_EQ(encoded(bytes, 1, 3), "Zm9v");
  EXPECT_EQ(encoded(bytes, 2, 6), "Zm9vYmFy");
}

TEST(Base64, EveryLengthAndEveryByteAsDefinedWhateverMayBeRead)
{
  std::mt19937 random(7);
  for (std::size_t triples = 0; triples < 120; ++triples)
  {
    for (std::size_t extra : { std::size_t(0), std::size_t(1), std::size_t(4), std::size_t(40) })
    {
      // Exactly the bytes that may be read, so that an over-read is caught under AddressSanitizer.
      std::vector<unsigned char> bytes(3 * triples + extra);
      for (unsigned char& b : bytes)
      {
        b = static_cast<unsigned char>(random());
      }
      const std::string expected = byDefinition(bytes, triples);
      EXPECT_EQ(encoded(bytes, triples, bytes.size()), expected) << triples << " groups, " << extra << " more";
      std::string portable(4 * triples, '?');
      lps::encodeBase64TriplesPortable(bytes.data(), triples, portable.data());
      EXPECT_EQ(portable, expected);
    }
  }
  // Every byte value in every position of a group, in a run long enough for the wide path.
  std::vector<unsigned char> all(3 * 256 + 4);
  for (std::size_t i = 0; i < 3 * 256; ++i)
  {
    all[i] = static_cast<unsigned char>(i / 3 + 85 * (i % 3));
  }
  EXPECT_EQ(encoded(all, 256, all.size()), byDefinition(all, 256));
}
