#include "OffFormat.h"

#include "PrintableText.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <exception>
#include <limits>
#include <sstream>
#include <string_view>

namespace lps
{
namespace
{

/// Lines of an in-memory text: comments ('#' to the end of the line), surrounding blanks and CR stripped, empty
/// lines skipped. Reading the whole file first and scanning it with memchr is several times faster than getline.
class LineReader
{
public:
  explicit LineReader(std::string_view text)
    : Rest(text)
  {
  }

  /// Next line with content; false at the end of the text.
  bool next(std::string_view& line)
  {
    while (!this->Rest.empty())
    {
      const char* begin = this->Rest.data();
      const void* newline = std::memchr(begin, '\n', this->Rest.size());
      const std::size_t length = newline ? static_cast<const char*>(newline) - begin : this->Rest.size();
      std::string_view view(begin, length);
      this->Rest.remove_prefix(newline ? length + 1 : length);
      ++this->Number;
      const std::size_t hash = view.find('#');
      if (hash != std::string_view::npos)
      {
        view = view.substr(0, hash);
      }
      const std::size_t first = view.find_first_not_of(" \t\r\f\v");
      if (first == std::string_view::npos)
      {
        continue;
      }
      const std::size_t last = view.find_last_not_of(" \t\r\f\v");
      line = view.substr(first, last - first + 1);
      return true;
    }
    return false;
  }

  /// Next line with content, the one after `done` of `count` vertices or faces (`what`); fails as truncated at the
  /// end of the text.
  void nextOf(std::string_view& line, std::int64_t done, std::int64_t count, const char* what)
  {
    if (!this->next(line))
    {
      this->fail(
        "the file ends after " + std::to_string(done) + " of " + std::to_string(count) + " " + what + " (truncated?)");
    }
  }

  [[noreturn]] void fail(const std::string& what) const
  {
    throw OffFormatError("OFF line " + std::to_string(this->Number) + ": " + what);
  }

private:
  std::string_view Rest;
  std::size_t Number = 0;
};

inline bool isBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

void splitTokens(std::string_view line, std::vector<std::string_view>& tokens)
{
  tokens.clear();
  std::size_t i = 0;
  while (i < line.size())
  {
    while (i < line.size() && isBlank(line[i]))
    {
      ++i;
    }
    const std::size_t start = i;
    while (i < line.size() && !isBlank(line[i]))
    {
      ++i;
    }
    if (i > start)
    {
      tokens.push_back(line.substr(start, i - start));
    }
  }
}

template<typename T>
bool parseNumber(std::string_view token, T& value)
{
  const char* begin = token.data();
  const char* end = token.data() + token.size();
  if (begin != end && *begin == '+')
  {
    ++begin;
  }
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  return ec == std::errc() && ptr == end;
}

struct Header
{
  bool texture = false;
  bool color = false;
  bool normal = false;
};

bool parseKeyword(std::string_view word, Header& header)
{
  if (word.size() < 3 || word.substr(word.size() - 3) != "OFF")
  {
    return false;
  }
  std::string_view prefix = word.substr(0, word.size() - 3);
  if (prefix.substr(0, 2) == "ST")
  {
    header.texture = true;
    prefix.remove_prefix(2);
  }
  if (!prefix.empty() && prefix.front() == 'C')
  {
    header.color = true;
    prefix.remove_prefix(1);
  }
  if (!prefix.empty() && prefix.front() == 'N')
  {
    header.normal = true;
    prefix.remove_prefix(1);
  }
  if (!prefix.empty())
  {
    throw OffFormatError("OFF header '" + printableBytes(word) +
      "' is not supported (only 3D [ST][C][N]OFF; 4OFF and nOFF are not meshes in 3D)");
  }
  return true;
}

/// The vertex lines after the header: coordinates (and colours) into mesh.
void parseVertices(LineReader reader, const Header& header, std::int64_t vertexCount, OffMesh& mesh)
{
  std::string_view line;
  std::vector<std::string_view> tokens;
  const std::size_t vertexReserve = static_cast<std::size_t>(vertexCount);
  mesh.points.reserve(3 * vertexReserve);
  const std::size_t skipped = (header.normal ? 3 : 0);
  for (std::int64_t v = 0; v < vertexCount; ++v)
  {
    reader.nextOf(line, v, vertexCount, "vertices");
    splitTokens(line, tokens);
    if (tokens.size() < 3)
    {
      reader.fail("a vertex needs 3 coordinates, found " + std::to_string(tokens.size()) + " numbers");
    }
    for (int a = 0; a < 3; ++a)
    {
      double x = 0.0;
      if (!parseNumber(tokens[a], x))
      {
        reader.fail("'" + printableBytes(tokens[a]) + "' is not a number (vertex " + std::to_string(v) + ")");
      }
      mesh.points.push_back(x);
    }
    if (header.color)
    {
      // Columns after x y z [normal]: the colour, then [s t] for ST files. (Fuzzing found the unsigned underflow
      // of this count on a short STCOFF line.)
      std::size_t available = tokens.size() > 3 + skipped ? tokens.size() - 3 - skipped : 0;
      available = header.texture ? (available >= 2 ? available - 2 : 0) : available;
      const int components = available >= 4 ? 4 : (available == 3 ? 3 : 0);
      if (v == 0)
      {
        mesh.vertexColorComponents = components;
        mesh.vertexColors.reserve(components * vertexReserve);
      }
      if (components != mesh.vertexColorComponents || components == 0)
      {
        reader.fail("a COFF vertex needs the same 3 or 4 colour values as the first vertex");
      }
      for (int c = 0; c < components; ++c)
      {
        float value = 0.0f;
        if (!parseNumber(tokens[3 + skipped + c], value))
        {
          reader.fail("'" + printableBytes(tokens[3 + skipped + c]) + "' is not a colour value");
        }
        mesh.vertexColors.push_back(value);
      }
    }
  }
}

/// The face lines after the vertex lines: corners (and colours when every face has the same count) into mesh.
void parseFaces(LineReader reader, std::int64_t vertexCount, std::int64_t faceCount, OffMesh& mesh)
{
  std::string_view line;
  std::vector<std::string_view> tokens;
  for (std::int64_t v = 0; v < vertexCount; ++v)
  {
    reader.nextOf(line, v, vertexCount, "vertices");
  }
  const std::size_t faceReserve = static_cast<std::size_t>(faceCount);
  mesh.faceOffsets.reserve(faceReserve + 1);
  mesh.faceOffsets.push_back(0);
  mesh.faceIndices.reserve(3 * faceReserve);
  bool faceColorsConsistent = true;
  std::vector<float> faceColors;
  for (std::int64_t f = 0; f < faceCount; ++f)
  {
    reader.nextOf(line, f, faceCount, "faces");
    splitTokens(line, tokens);
    std::int64_t corners = 0;
    if (!parseNumber(tokens[0], corners))
    {
      reader.fail("'" + printableBytes(tokens[0]) + "' is not a corner count (face " + std::to_string(f) + ")");
    }
    if (corners < 3)
    {
      reader.fail("face " + std::to_string(f) + " has " + std::to_string(corners) + " corners; a face needs ≥ 3");
    }
    if (static_cast<std::int64_t>(tokens.size()) < corners + 1)
    {
      reader.fail("face " + std::to_string(f) + " declares " + std::to_string(corners) + " corners but lists " +
        std::to_string(tokens.size() - 1));
    }
    for (std::int64_t c = 1; c <= corners; ++c)
    {
      std::int64_t index = 0;
      if (!parseNumber(tokens[c], index))
      {
        reader.fail("'" + printableBytes(tokens[c]) + "' is not a vertex index (face " + std::to_string(f) + ")");
      }
      if (index < 0 || index >= vertexCount)
      {
        reader.fail("face " + std::to_string(f) + " refers to vertex " + std::to_string(index) + ", outside [0, " +
          std::to_string(vertexCount) + ")");
      }
      mesh.faceIndices.push_back(index);
    }
    mesh.faceOffsets.push_back(static_cast<std::int64_t>(mesh.faceIndices.size()));

    const std::size_t extra = tokens.size() - static_cast<std::size_t>(corners) - 1;
    const int components = (extra == 3 || extra == 4) ? static_cast<int>(extra) : 0;
    if (f == 0)
    {
      mesh.faceColorComponents = components;
    }
    faceColorsConsistent = faceColorsConsistent && components == mesh.faceColorComponents && components > 0;
    for (int c = 0; faceColorsConsistent && c < components; ++c)
    {
      float value = 0.0f;
      faceColorsConsistent = parseNumber(tokens[corners + 1 + c], value);
      faceColors.push_back(value);
    }
  }
  if (faceColorsConsistent && faceCount > 0)
  {
    mesh.faceColors = std::move(faceColors);
  }
  else
  {
    mesh.faceColorComponents = 0;
  }
}

} // namespace

OffMesh parseOff(std::istream& in, const ParallelFor& parallelFor)
{
  std::ostringstream all;
  all << in.rdbuf();
  return parseOff(std::string_view(all.str()), parallelFor);
}

OffMesh parseOff(std::string_view text, const ParallelFor& parallelFor)
{
  const std::uint64_t size = text.size();
  LineReader reader(text);
  std::string_view line;
  std::vector<std::string_view> tokens;
  if (!reader.next(line))
  {
    throw OffFormatError("OFF file is empty");
  }
  splitTokens(line, tokens);
  Header header;
  std::size_t countsAt = 0;
  if (parseKeyword(tokens[0], header))
  {
    countsAt = 1;
  }
  else if (std::int64_t probe; !parseNumber(tokens[0], probe))
  {
    reader.fail(
      "expected the OFF header keyword or the vertex and face counts, found '" + printableBytes(tokens[0]) + "'");
  }
  if (countsAt == tokens.size())
  {
    if (!reader.next(line))
    {
      reader.fail("the file ends before the vertex and face counts");
    }
    splitTokens(line, tokens);
    countsAt = 0;
  }
  std::int64_t vertexCount = 0;
  std::int64_t faceCount = 0;
  if (tokens.size() < countsAt + 2 || !parseNumber(tokens[countsAt], vertexCount) ||
    !parseNumber(tokens[countsAt + 1], faceCount))
  {
    reader.fail("expected the counts 'vertices faces [edges]'");
  }
  constexpr std::int64_t maxCount = std::numeric_limits<std::int32_t>::max();
  if (vertexCount < 0 || faceCount < 0 || vertexCount > maxCount || faceCount > maxCount)
  {
    reader.fail("the counts " + std::to_string(vertexCount) + " vertices, " + std::to_string(faceCount) +
      " faces are negative or exceed 2^31-1");
  }
  // Each vertex line takes at least 6 bytes ("0 0 0\n"), each face line at least 8 ("3 0 1 2\n").
  if (static_cast<std::uint64_t>(vertexCount) * 6 + static_cast<std::uint64_t>(faceCount) * 8 > size)
  {
    reader.fail("the header declares " + std::to_string(vertexCount) + " vertices and " + std::to_string(faceCount) +
      " faces, more than a file of " + std::to_string(size) + " bytes can hold");
  }

  // The counts passed the size check, so reserving for them is bounded by the text's size. The vertex and the face
  // lines are parsed side by side (the faces' reader skips the vertex lines first); a vertex error is the one
  // reported when both sections have one, as reading in order would.
  OffMesh mesh;
  std::exception_ptr failed[2];
  parallelFor(2, [&](std::size_t begin, std::size_t end) {
    for (std::size_t section = begin; section < end; ++section)
    {
      try
      {
        if (section == 0)
        {
          parseVertices(reader, header, vertexCount, mesh);
        }
        else
        {
          parseFaces(reader, vertexCount, faceCount, mesh);
        }
      }
      catch (...)
      {
        failed[section] = std::current_exception();
      }
    }
  });
  for (const std::exception_ptr& failure : failed)
  {
    if (failure)
    {
      std::rethrow_exception(failure);
    }
  }
  return mesh;
}

} // namespace lps
