#include "SegFormat.h"

#include <charconv>
#include <cstring>
#include <sstream>
#include <string>

namespace lps
{
namespace
{

std::string_view trimmed(std::string_view line)
{
  const std::size_t first = line.find_first_not_of(" \t\r\f\v");
  if (first == std::string_view::npos)
  {
    return {};
  }
  const std::size_t last = line.find_last_not_of(" \t\r\f\v");
  return line.substr(first, last - first + 1);
}

[[noreturn]] void fail(std::size_t lineNumber, const std::string& what)
{
  throw SegFormatError("seg line " + std::to_string(lineNumber) + ": " + what);
}

} // namespace

std::vector<std::int32_t> parseSeg(std::istream& in, std::int64_t expectedFaces)
{
  std::ostringstream all;
  all << in.rdbuf();
  return parseSeg(std::string_view(all.str()), expectedFaces);
}

std::vector<std::int32_t> parseSeg(std::string_view text, std::int64_t expectedFaces)
{
  std::vector<std::int32_t> labels;
  if (expectedFaces > 0 && static_cast<std::uint64_t>(expectedFaces) <= text.size())
  {
    labels.reserve(static_cast<std::size_t>(expectedFaces));
  }
  std::size_t lineNumber = 0;
  std::size_t firstBlank = 0; // line number of the first blank line, 0 while none
  while (!text.empty())
  {
    const void* newline = std::memchr(text.data(), '\n', text.size());
    const std::size_t length = newline ? static_cast<const char*>(newline) - text.data() : text.size();
    const std::string_view line = trimmed(text.substr(0, length));
    text.remove_prefix(newline ? length + 1 : length);
    ++lineNumber;
    if (line.empty())
    {
      firstBlank = firstBlank ? firstBlank : lineNumber;
      continue;
    }
    if (firstBlank)
    {
      fail(firstBlank, "blank line before more segment ids (each line must label the next face)");
    }
    const char* begin = line.data() + (line.front() == '+' ? 1 : 0);
    const char* end = line.data() + line.size();
    std::int64_t id = 0;
    const auto [ptr, ec] = std::from_chars(begin, end, id);
    if (ec == std::errc::result_out_of_range)
    {
      fail(lineNumber, "segment id '" + std::string(line) + "' is out of range");
    }
    if (ec != std::errc() || ptr != end || begin == end)
    {
      fail(lineNumber, "'" + std::string(line) + "' is not an integer segment id");
    }
    if (id < 0)
    {
      fail(lineNumber, "segment id " + std::to_string(id) + " is negative");
    }
    if (id > INT32_MAX)
    {
      fail(lineNumber, "segment id " + std::to_string(id) + " exceeds 2^31-1");
    }
    labels.push_back(static_cast<std::int32_t>(id));
  }
  if (expectedFaces >= 0 && static_cast<std::int64_t>(labels.size()) != expectedFaces)
  {
    throw SegFormatError("seg file has " + std::to_string(labels.size()) + " segment ids but the mesh has " +
      std::to_string(expectedFaces) + " faces");
  }
  return labels;
}

void writeSeg(std::ostream& out, const std::vector<std::int32_t>& labels)
{
  std::string text;
  text.reserve(labels.size() * 4);
  char buffer[16];
  for (std::size_t f = 0; f < labels.size(); ++f)
  {
    if (labels[f] < 0)
    {
      throw std::invalid_argument(
        "writeSeg: face " + std::to_string(f) + " has the negative segment id " + std::to_string(labels[f]));
    }
    const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), labels[f]);
    text.append(buffer, ptr);
    text.push_back('\n');
  }
  out << text;
}

} // namespace lps
