// CSV output of the command-line tool (lps batch's summary, lps evaluate-segmentation --csv).
#pragma once

#include <string>

namespace lps
{
namespace cli
{

/// A CSV field: the text as it is, or quoted (inner quotes doubled) when it holds a comma, quote or line break.
inline std::string csvField(const std::string& text)
{
  if (text.find_first_of(",\"\n\r") == std::string::npos)
  {
    return text;
  }
  std::string quoted = "\"";
  for (const char c : text)
  {
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return quoted + "\"";
}

} // namespace cli
} // namespace lps
