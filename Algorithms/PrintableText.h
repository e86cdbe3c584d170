// Bytes of a file as an error message may quote them.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace lps
{

/// token as a message may show it: bytes outside printable ASCII as \xNN (a NUL would end the message early, raw
/// binary garbles a terminal), at most `limit` bytes, then "...".
/// Inputs:  token  any bytes; limit  the most bytes shown (default 32)
/// Output:  the printable text
inline std::string printableBytes(std::string_view token, std::size_t limit = 32)
{
  static const char* const hex = "0123456789abcdef";
  std::string text;
  for (std::size_t i = 0; i < token.size() && i < limit; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f)
    {
      text += static_cast<char>(c);
    }
    else
    {
      text += { '\\', 'x', hex[c >> 4], hex[c & 15] };
    }
  }
  return token.size() > limit ? text + "..." : text;
}

} // namespace lps
