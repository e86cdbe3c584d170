// Base64FileOutput.h: raw text and blocks (their UInt64 byte count, then the bytes; doubles narrowed to floats on
// request) encoded into a file through either sink, larger than one 4 MiB buffer, decoded back here; an existing
// file replaced whole on the Linux path.
#include "Base64FileOutput.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace lps
{
namespace
{

std::vector<unsigned char> decodeBase64(const std::string& text)
{
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> out;
  unsigned int buffer = 0;
  int bits = 0;
  for (const char c : text)
  {
    if (c == '=')
    {
      break;
    }
    buffer = (buffer << 6) | static_cast<unsigned int>(alphabet.find(c));
    bits += 6;
    if (bits >= 8)
    {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((buffer >> bits) & 0xff));
    }
  }
  return out;
}

std::string readAll(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream all;
  all << in.rdbuf();
  return all.str();
}

TEST(Base64FileOutput, TextAndBlocksComeBackFromEitherSink)
{
  std::vector<double> values(700000); // 5.6 MB: more than one buffer
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    values[i] = 1.0 / (1.0 + static_cast<double>(i));
  }
  for (const bool portable : { false, true })
  {
    const std::string path = std::string(LPS_TEST_TEMP) + (portable ? "/base64_portable.txt" : "/base64_linux.txt");
    {
      std::ofstream old(path);
      old << "an older file";
    }
    base64file::OutputFile output(path, portable);
    std::unique_ptr<base64file::ByteSink> sink = output.open();
    ASSERT_TRUE(sink);
    {
      base64file::Base64File encoder(*sink, base64file::directWrites(*sink, 1 << 20));
      encoder.raw("<a>", 3);
      base64file::Block exact;
      exact.data = reinterpret_cast<const unsigned char*>(values.data());
      exact.bytes = values.size() * sizeof(double);
      encoder.write(exact);
      encoder.raw("</a><b>", 7);
      base64file::Block narrowed;
      narrowed.data = reinterpret_cast<const unsigned char*>(values.data());
      narrowed.bytes = 1001 * sizeof(float);
      narrowed.doublesToFloats = true;
      encoder.write(narrowed);
      encoder.raw("</b>", 4);
      ASSERT_TRUE(encoder.finish()) << encoder.error();
    }
    ASSERT_TRUE(sink->close());
    std::string error;
    ASSERT_TRUE(output.commit(error)) << error;

    const std::string text = readAll(path);
    ASSERT_EQ(text.substr(0, 3), "<a>");
    const std::size_t endA = text.find("</a><b>"), endB = text.find("</b>");
    ASSERT_NE(endA, std::string::npos);
    ASSERT_NE(endB, std::string::npos);
    const std::vector<unsigned char> a = decodeBase64(text.substr(3, endA - 3));
    ASSERT_EQ(a.size(), 8 + values.size() * sizeof(double));
    std::uint64_t bytes = 0;
    std::memcpy(&bytes, a.data(), 8);
    EXPECT_EQ(bytes, values.size() * sizeof(double));
    EXPECT_EQ(std::memcmp(a.data() + 8, values.data(), bytes), 0) << "portable " << portable;
    const std::vector<unsigned char> b = decodeBase64(text.substr(endA + 7, endB - endA - 7));
    ASSERT_EQ(b.size(), 8 + 1001 * sizeof(float));
    for (std::size_t i = 0; i < 1001; ++i)
    {
      float f;
      std::memcpy(&f, b.data() + 8 + 4 * i, 4);
      ASSERT_EQ(f, static_cast<float>(values[i])) << i;
    }
  }
}

TEST(Base64FileOutput, AFileThatCannotBeOpenedSaysSo)
{
  for (const bool portable : { false, true })
  {
    base64file::OutputFile output(std::string(LPS_TEST_TEMP) + "/no such folder/x.txt", portable);
    EXPECT_FALSE(output.open());
  }
}

} // namespace
} // namespace lps
