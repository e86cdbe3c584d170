#include "MeshFileCheck.h"

#include "PrintableText.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <system_error>
#include <utility>
#include <vector>

namespace lps
{
namespace
{
/// The readers count elements, triangles and list items in int.
constexpr std::uint64_t MaxCount = 2147483647;
/// vtkPLY reads a line into a 4,096-byte buffer, and lengthens 'vertex_index' to 'vertex_indices' in place.
constexpr std::size_t MaxPlyLine = 4000;
/// vtkSTLReader reads ASCII lines with fgets(line, 255, ...): a longer line would be split in two.
constexpr std::size_t MaxStlLine = 254;
/// vtkPLYReader keeps a face's corner count in an unsigned char.
constexpr std::int64_t MaxFaceCorners = 255;
constexpr std::uint64_t StlHeaderBytes = 84;
constexpr std::uint64_t StlTriangleBytes = 50;
/// vtkSTLReader reads a file as binary when 5% or more of its first 256 bytes are not text.
constexpr std::size_t StlTypeWindow = 256;

const char* const PlySeparators = " \t\r";       // vtkPLY turns tabs and CR into blanks and splits at blanks
const char* const StlSeparators = " \t\r\n\f\v"; // vtkSTLReader splits at isspace()
const char* const AgainAdvice = "; export or copy it again";

/// Thrown inside the checks with the whole reason; the public functions turn it into a result.
struct Rejection
{
  std::string reason;
};

/// 1234567 as "1,234,567": counts and sizes in messages.
std::string grouped(std::uint64_t n)
{
  std::string digits = std::to_string(n);
  for (std::ptrdiff_t i = static_cast<std::ptrdiff_t>(digits.size()) - 3; i > 0; i -= 3)
  {
    digits.insert(static_cast<std::size_t>(i), ",");
  }
  return digits;
}

std::string counted(std::uint64_t n, const char* one, const char* many)
{
  return grouped(n) + " " + (n == 1 ? one : many);
}

/// Sums and products of declared counts, which a corrupt header can make arbitrarily large: they stop at 2^64-1.
std::uint64_t addSaturated(std::uint64_t a, std::uint64_t b)
{
  return a > std::numeric_limits<std::uint64_t>::max() - b ? std::numeric_limits<std::uint64_t>::max() : a + b;
}

std::uint64_t multiplySaturated(std::uint64_t a, std::uint64_t b)
{
  return b != 0 && a > std::numeric_limits<std::uint64_t>::max() / b ? std::numeric_limits<std::uint64_t>::max()
                                                                     : a * b;
}

/// A whole token as an integer (an optional sign, then decimal digits); nullopt when it is not one or exceeds int64.
std::optional<std::int64_t> parseInteger(std::string_view token)
{
  if (token.size() > 1 && token[0] == '+' && token[1] != '-')
  {
    token.remove_prefix(1); // atoi and strtol take a '+', from_chars does not
  }
  std::int64_t value = 0;
  const char* end = token.data() + token.size();
  const auto [stop, error] = std::from_chars(token.data(), end, value);
  if (token.empty() || error != std::errc() || stop != end)
  {
    return std::nullopt;
  }
  return value;
}

/// Whether a whole token is a decimal floating-point number (as strtod reads it, hexadecimal aside); values beyond
/// the range of double count: the reader makes them infinite, and the filters report that.
bool isNumber(std::string_view token)
{
  if (token.size() > 1 && token[0] == '+' && token[1] != '-')
  {
    token.remove_prefix(1);
  }
  double value = 0.0;
  const char* end = token.data() + token.size();
  const auto [stop, error] = std::from_chars(token.data(), end, value);
  return !token.empty() && (error == std::errc() || error == std::errc::result_out_of_range) && stop == end;
}

/// The lines of a text: the bytes up to each '\n', which is not included; numbered from firstNumber.
class LineCursor
{
public:
  LineCursor(std::string_view text, std::size_t offset, std::size_t linesBefore)
    : Text(text)
    , Offset(offset)
    , Number(linesBefore)
  {
  }

  bool atEnd() const { return this->Offset >= this->Text.size(); }

  /// The next line; terminated is false for a last line that the end of the file cuts off before a '\n'.
  std::string_view next(bool& terminated)
  {
    const std::size_t end = this->Text.find('\n', this->Offset);
    terminated = end != std::string_view::npos;
    const std::size_t stop = terminated ? end : this->Text.size();
    const std::string_view line = this->Text.substr(this->Offset, stop - this->Offset);
    this->Offset = terminated ? end + 1 : this->Text.size();
    ++this->Number;
    return line;
  }

  std::size_t offset() const { return this->Offset; }
  std::size_t number() const { return this->Number; }

private:
  std::string_view Text;
  std::size_t Offset;
  std::size_t Number;
};

/// The words of a line, between separators.
class Words
{
public:
  Words(std::string_view line, const char* separators)
    : Rest(line)
    , Separators(separators)
  {
  }

  bool next(std::string_view& word)
  {
    const std::size_t begin = this->Rest.find_first_not_of(this->Separators);
    if (begin == std::string_view::npos)
    {
      this->Rest = {};
      return false;
    }
    this->Rest.remove_prefix(begin);
    const std::size_t end = std::min(this->Rest.find_first_of(this->Separators), this->Rest.size());
    word = this->Rest.substr(0, end);
    this->Rest.remove_prefix(end);
    return true;
  }

private:
  std::string_view Rest;
  const char* Separators;
};

std::vector<std::string_view> allWords(std::string_view line, const char* separators)
{
  std::vector<std::string_view> words;
  Words cursor(line, separators);
  for (std::string_view word; cursor.next(word);)
  {
    words.push_back(word);
  }
  return words;
}

// ---------------------------------------------------------------------------------------------------------------
// PLY

/// A header line as vtkPLY reads it: its get_words() overwrites the first "vertex_index" of a line with
/// "vertex_indices" in place, which ends the line there ("element vertex_index 5" loses its count).
std::string_view asVtkReadsIt(std::string_view line, std::string& storage)
{
  const std::size_t at = line.find("vertex_index");
  if (at == std::string_view::npos)
  {
    return line;
  }
  storage = std::string(line.substr(0, at)) + "vertex_indices";
  return storage;
}

struct PlyType
{
  std::string_view name;
  int bytes;
  bool integer;
  bool isSigned;
};

constexpr PlyType PlyTypes[] = { { "char", 1, true, true }, { "int8", 1, true, true }, { "uchar", 1, true, false },
  { "uint8", 1, true, false }, { "short", 2, true, true }, { "int16", 2, true, true }, { "ushort", 2, true, false },
  { "uint16", 2, true, false }, { "int", 4, true, true }, { "int32", 4, true, true }, { "uint", 4, true, false },
  { "uint32", 4, true, false }, { "float", 4, false, true }, { "float32", 4, false, true },
  { "double", 8, false, true }, { "float64", 8, false, true } };

const PlyType* findPlyType(std::string_view name)
{
  for (const PlyType& type : PlyTypes)
  {
    if (type.name == name)
    {
      return &type;
    }
  }
  return nullptr;
}

/// The range of an integer type (integer types have at most 4 bytes).
std::int64_t lowestOf(const PlyType& type)
{
  return type.isSigned ? -(std::int64_t(1) << (8 * type.bytes - 1)) : 0;
}

std::int64_t highestOf(const PlyType& type)
{
  return type.isSigned ? (std::int64_t(1) << (8 * type.bytes - 1)) - 1 : (std::int64_t(1) << (8 * type.bytes)) - 1;
}

/// An integer of a binary file.
std::int64_t readInteger(const char* bytes, const PlyType& type, bool bigEndian)
{
  std::uint64_t value = 0;
  for (int i = 0; i < type.bytes; ++i)
  {
    value = (value << 8) | static_cast<unsigned char>(bytes[bigEndian ? i : type.bytes - 1 - i]);
  }
  const int bits = 8 * type.bytes;
  if (type.isSigned && (value >> (bits - 1)) != 0)
  {
    return static_cast<std::int64_t>(value) - (std::int64_t(1) << bits);
  }
  return static_cast<std::int64_t>(value);
}

struct PlyProperty
{
  std::string name;
  const PlyType* type = nullptr;      ///< of the value, or of a list's items
  const PlyType* countType = nullptr; ///< of a list's count; nullptr for a single value
  bool isList() const { return this->countType != nullptr; }
};

struct PlyElement
{
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian
};

/// "2,930 vertices", "1 face", "3 'edge' elements".
std::string countOf(const PlyElement& element)
{
  if (element.name == "vertex")
  {
    return counted(element.count, "vertex", "vertices");
  }
  if (element.name == "face")
  {
    return counted(element.count, "face", "faces");
  }
  return grouped(element.count) + " '" + printableBytes(element.name) + "' element" + (element.count == 1 ? "" : "s");
}

/// "vertex 12", "face 3", "'edge' element 5" (0-based, as the OFF reader's messages count).
std::string oneOf(const PlyElement& element, std::uint64_t index)
{
  const bool named = element.name == "vertex" || element.name == "face";
  return (named ? element.name : "'" + printableBytes(element.name) + "' element") + " " + std::to_string(index);
}

/// The properties vtkPLYReader asks for, and whether it asks for a list: one of another shape would be misread.
struct ReaderProperty
{
  const char* element;
  const char* name;
  bool list;
};

constexpr ReaderProperty ReaderProperties[] = { { "vertex", "x", false }, { "vertex", "y", false },
  { "vertex", "z", false }, { "vertex", "u", false }, { "vertex", "v", false }, { "vertex", "texture_u", false },
  { "vertex", "texture_v", false }, { "vertex", "nx", false }, { "vertex", "ny", false }, { "vertex", "nz", false },
  { "vertex", "red", false }, { "vertex", "green", false }, { "vertex", "blue", false }, { "vertex", "alpha", false },
  { "vertex", "diffuse_red", false }, { "vertex", "diffuse_green", false }, { "vertex", "diffuse_blue", false },
  { "face", "vertex_indices", true }, { "face", "texcoord", true }, { "face", "intensity", false },
  { "face", "red", false }, { "face", "green", false }, { "face", "blue", false }, { "face", "alpha", false } };

class PlyCheck
{
public:
  PlyCheck(std::string_view bytes, const std::string& name)
    : Bytes(bytes)
    , Name(name)
  {
  }

  MeshFileCheckResult run()
  {
    if (this->Bytes.empty())
    {
      this->fail(std::string("is empty") + AgainAdvice);
    }
    this->readHeader();
    this->checkWhatTheReaderNeeds();
    if (this->Format == PlyFormat::Ascii)
    {
      this->checkAsciiData(); // line by line: it stops at the end of the file, however large the counts
    }
    else
    {
      this->checkMinimumSize(); // before the walk, so that a cut file gets the sizes that prove it
      this->checkBinaryData();
    }
    MeshFileCheckResult result = this->rejected("");
    result.ok = true;
    result.vertices = static_cast<std::int64_t>(this->Elements[this->Vertex].count);
    result.faces = this->Face >= 0 ? static_cast<std::int64_t>(this->Elements[this->Face].count) : 0;
    return result;
  }

  MeshFileCheckResult rejected(const std::string& reason) const
  {
    MeshFileCheckResult result;
    result.reason = reason;
    if (this->FormatSeen)
    {
      result.format = this->Format == PlyFormat::Ascii  ? "ascii PLY"
        : this->Format == PlyFormat::BinaryLittleEndian ? "binary_little_endian PLY"
                                                        : "binary_big_endian PLY";
    }
    return result;
  }

private:
  [[noreturn]] void fail(const std::string& what) const { throw Rejection{ "'" + this->Name + "' " + what }; }

  [[noreturn]] void failHeader(std::size_t line, const std::string& what) const
  {
    this->fail("has a broken PLY header: line " + std::to_string(line) + ": " + what + "; export the mesh again");
  }

  void readHeader()
  {
    LineCursor lines(this->Bytes, 0, 0);
    while (true)
    {
      if (lines.atEnd())
      {
        this->fail(
          "is truncated: the file ends inside its PLY header, before an end_header line" + std::string(AgainAdvice));
      }
      bool terminated = false;
      const std::string_view line = lines.next(terminated);
      const std::size_t number = lines.number();
      std::string renamed;
      const std::vector<std::string_view> words = line.size() > MaxPlyLine
        ? std::vector<std::string_view>()
        : allWords(asVtkReadsIt(line, renamed), PlySeparators);
      if (number == 1)
      {
        if (words.empty() || words[0] != "ply")
        {
          const bool crlf = !line.empty() && line.back() == '\r';
          const std::string_view shown = crlf ? line.substr(0, line.size() - 1) : line;
          this->fail("is not a PLY file: its first line is '" + printableBytes(shown) +
            "', not 'ply'; give it the extension of its real format, or export the mesh as PLY again");
        }
      }
      else if (std::any_of(line.begin(), line.end(),
                 [](char c) { return static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r'; }))
      {
        this->failHeader(number, "binary data where a header line should be (is the end_header line missing?)");
      }
      if (!terminated)
      {
        this->fail(
          "is truncated: the file ends inside its PLY header, before an end_header line" + std::string(AgainAdvice));
      }
      if (number == 1)
      {
        continue;
      }
      if (line.size() > MaxPlyLine)
      {
        this->failHeader(number, "longer than the 4,000 characters VTK's PLY reader takes");
      }
      if (words.empty())
      {
        this->failHeader(number, "blank (VTK's PLY reader cannot take a blank header line)");
      }
      const std::string_view keyword = words[0];
      if (keyword == "format")
      {
        this->readFormat(words, number);
      }
      else if (keyword == "element")
      {
        this->readElement(words, number);
      }
      else if (keyword == "property")
      {
        this->readProperty(words, number);
      }
      else if (keyword == "end_header")
      {
        this->DataOffset = lines.offset();
        this->HeaderLines = number;
        break;
      }
      else if (keyword != "comment" && keyword != "obj_info")
      {
        this->failHeader(number,
          "'" + printableBytes(keyword) +
            "' is not a PLY header keyword (ply, format, element, property, comment, obj_info, end_header)");
      }
    }
    if (!this->FormatSeen)
    {
      this->fail("has a broken PLY header: it has no format line (e.g. 'format binary_little_endian 1.0'); "
                 "export the mesh again");
    }
    if (this->Elements.empty())
    {
      this->fail("has a PLY header without elements: it holds no mesh; export the mesh again");
    }
  }

  void readFormat(const std::vector<std::string_view>& words, std::size_t number)
  {
    if (this->FormatSeen)
    {
      this->failHeader(number, "a second format line");
    }
    if (words.size() != 3)
    {
      this->failHeader(number, "'format' takes a format and the version, e.g. 'format ascii 1.0'");
    }
    if (words[1] == "ascii")
    {
      this->Format = PlyFormat::Ascii;
    }
    else if (words[1] == "binary_little_endian")
    {
      this->Format = PlyFormat::BinaryLittleEndian;
    }
    else if (words[1] == "binary_big_endian")
    {
      this->Format = PlyFormat::BinaryBigEndian;
    }
    else
    {
      this->failHeader(
        number, "unknown format '" + printableBytes(words[1]) + "' (ascii, binary_little_endian or binary_big_endian)");
    }
    double version = 0.0;
    const char* end = words[2].data() + words[2].size();
    const auto [stop, error] = std::from_chars(words[2].data(), end, version);
    if (error != std::errc() || stop != end || version != 1.0)
    {
      this->failHeader(number, "PLY version '" + printableBytes(words[2]) + "'; VTK's PLY reader takes version 1.0");
    }
    this->FormatSeen = true;
  }

  void readElement(const std::vector<std::string_view>& words, std::size_t number)
  {
    if (words.size() != 3)
    {
      this->failHeader(number, "'element' takes a name and a count, e.g. 'element vertex 12'");
    }
    PlyElement element;
    element.name = std::string(words[1]);
    const std::string_view count = words[2];
    if (!std::all_of(count.begin(), count.end(), [](char c) { return c >= '0' && c <= '9'; }))
    {
      this->failHeader(number,
        "the count of element '" + printableBytes(words[1]) + "' is '" + printableBytes(count) +
          "', not a whole number of 0 or more");
    }
    std::uint64_t value = 0;
    const bool parsed = std::from_chars(count.data(), count.data() + count.size(), value).ec == std::errc();
    if (!parsed || value > MaxCount)
    {
      const std::string noun = element.name == "vertex" ? "vertices"
        : element.name == "face"                        ? "faces"
                                                        : "'" + printableBytes(element.name) + "' elements";
      this->fail("declares " + (parsed ? grouped(value) : printableBytes(count)) + " " + noun + " (header line " +
        std::to_string(number) + "), more than the 2,147,483,647 VTK's PLY reader can count: the header is corrupt" +
        AgainAdvice);
    }
    element.count = value;
    for (const char* unique : { "vertex", "face" })
    {
      const auto same = [&](const PlyElement& earlier) { return earlier.name == unique; };
      if (element.name == unique && std::any_of(this->Elements.begin(), this->Elements.end(), same))
      {
        this->failHeader(number, std::string("a second '") + unique + "' element");
      }
    }
    this->Elements.push_back(std::move(element));
  }

  void readProperty(const std::vector<std::string_view>& words, std::size_t number)
  {
    if (this->Elements.empty())
    {
      this->failHeader(number, "a property before any element line");
    }
    const auto typeOf = [&](std::string_view name, std::string_view property) {
      const PlyType* type = findPlyType(name);
      if (!type)
      {
        this->failHeader(number,
          "unknown type '" + printableBytes(name) + "' of property '" + printableBytes(property) +
            "' (char, uchar, short, ushort, int, uint, float, double, or int8 to float64)");
      }
      return type;
    };
    PlyProperty property;
    if (words.size() == 3)
    {
      property.name = std::string(words[2]);
      property.type = typeOf(words[1], words[2]);
    }
    else if (words.size() == 5 && words[1] == "list")
    {
      property.name = std::string(words[4]);
      property.countType = typeOf(words[2], words[4]);
      property.type = typeOf(words[3], words[4]);
      if (!property.countType->integer)
      {
        this->failHeader(number,
          "the count of list '" + printableBytes(words[4]) + "' is of type '" + printableBytes(words[2]) +
            "'; a list's count needs an integer type");
      }
    }
    else
    {
      this->failHeader(number, "'property' takes a type and a name, or 'list', a count type, an item type and a name");
    }
    this->Elements.back().properties.push_back(std::move(property));
  }

  /// What vtkPLYReader relies on without checking: it would crash or misread otherwise.
  void checkWhatTheReaderNeeds()
  {
    for (std::size_t e = 0; e < this->Elements.size(); ++e)
    {
      if (this->Elements[e].name == "vertex")
      {
        this->Vertex = static_cast<int>(e);
      }
      else if (this->Elements[e].name == "face")
      {
        this->Face = static_cast<int>(e);
      }
    }
    if (this->Vertex < 0)
    {
      this->fail("has no vertex element; VTK's PLY reader needs one with the properties x, y and z");
    }
    for (const PlyElement& element : this->Elements)
    {
      for (const PlyProperty& property : element.properties)
      {
        for (const ReaderProperty& wanted : ReaderProperties)
        {
          if (element.name == wanted.element && property.name == wanted.name && property.isList() != wanted.list)
          {
            this->fail("has the property '" + property.name + "' of its " + element.name + " element as " +
              (property.isList() ? "a list" : "a single number") + ", but VTK's PLY reader reads it as " +
              (wanted.list ? "a list" : "one number") + ": export the mesh again");
          }
        }
      }
    }
    const PlyElement& vertex = this->Elements[this->Vertex];
    for (const char* axis : { "x", "y", "z" })
    {
      if (std::none_of(
            vertex.properties.begin(), vertex.properties.end(), [&](const PlyProperty& p) { return p.name == axis; }))
      {
        this->fail(
          std::string("has no property '") + axis + "' in its vertex element; VTK's PLY reader needs x, y and z");
      }
    }
    if (this->Face >= 0)
    {
      if (this->Face < this->Vertex)
      {
        this->fail("has its face element before its vertex element; VTK's PLY reader needs the vertices first: "
                   "export the mesh again");
      }
      const PlyElement& face = this->Elements[this->Face];
      for (std::size_t p = 0; p < face.properties.size() && this->CornerList < 0; ++p)
      {
        if (face.properties[p].name == "vertex_indices") // or vertex_index, renamed as the reader does
        {
          this->CornerList = static_cast<int>(p);
        }
      }
      if (this->CornerList < 0)
      {
        this->fail("has no vertex_indices list in its face element; VTK's PLY reader takes the faces' corners "
                   "from it");
      }
      const PlyProperty& corners = face.properties[this->CornerList];
      if (!corners.type->integer)
      {
        this->fail("has face corners (" + corners.name + ") of type '" + std::string(corners.type->name) +
          "'; vertex indices need an integer type: export the mesh again");
      }
    }
    const int last = std::max(this->Vertex, this->Face);
    for (int e = 0; e < last; ++e)
    {
      if (e != this->Vertex && e != this->Face)
      {
        const std::string next = last == this->Face ? "face" : "vertex";
        this->fail("has the element '" + printableBytes(this->Elements[e].name) + "' before its " + next +
          " element; VTK's PLY reader reads only the vertex and face elements, in file order, and would take its "
          "data for " +
          next + " data: export the mesh again with it after them, or without it");
      }
    }
  }

  /// "2,930 vertices and 5,856 faces" (every element of the header, in its order).
  std::string declared() const
  {
    std::string text;
    for (std::size_t e = 0; e < this->Elements.size(); ++e)
    {
      text += (e == 0 ? "" : e + 1 == this->Elements.size() ? " and " : ", ") + countOf(this->Elements[e]);
    }
    return text;
  }

  bool hasLists() const
  {
    return std::any_of(this->Elements.begin(), this->Elements.end(), [](const PlyElement& element) {
      return std::any_of(element.properties.begin(), element.properties.end(),
        [](const PlyProperty& property) { return property.isList(); });
    });
  }

  /// The fewest bytes the binary data can take: every value and list count, and 3 corners a face.
  std::uint64_t minimumDataBytes() const
  {
    std::uint64_t total = 0;
    for (std::size_t e = 0; e < this->Elements.size(); ++e)
    {
      const PlyElement& element = this->Elements[e];
      std::uint64_t each = 0;
      for (std::size_t p = 0; p < element.properties.size(); ++p)
      {
        const PlyProperty& property = element.properties[p];
        const int corners = static_cast<int>(e) == this->Face && static_cast<int>(p) == this->CornerList ? 3 : 0;
        each += static_cast<std::uint64_t>(
          property.isList() ? property.countType->bytes + corners * property.type->bytes : property.type->bytes);
      }
      total = addSaturated(total, multiplySaturated(element.count, each));
    }
    return total;
  }

  void checkMinimumSize() const
  {
    const std::uint64_t minimum = addSaturated(this->DataOffset, this->minimumDataBytes());
    const bool exact = !this->hasLists();
    if (this->Bytes.size() < minimum)
    {
      this->fail("is truncated: its header declares " + this->declared() + ", " + (exact ? "" : "at least ") +
        grouped(minimum) + " bytes, but the file has " + grouped(this->Bytes.size()) + " bytes" + AgainAdvice);
    }
  }

  [[noreturn]] void failTruncatedIn(const PlyElement& element, std::uint64_t complete) const
  {
    this->fail("is truncated: the file ends after " + grouped(complete) + " of the " + countOf(element) +
      " its header declares (it has " + grouped(this->Bytes.size()) + " bytes)" + AgainAdvice);
  }

  [[noreturn]] void failTrailing(std::uint64_t extra) const
  {
    this->fail("has " + counted(extra, "byte", "bytes") + " after the " + this->declared() +
      " its header declares: the counts do not match the data; export the mesh again");
  }

  /// The count of a list in one element, as the reader would allocate it.
  void checkListCount(
    std::int64_t items, const PlyElement& element, std::uint64_t index, const PlyProperty& list, bool corners) const
  {
    if (items < 0)
    {
      this->fail("has a list with a negative count (" + std::to_string(items) + " items of '" +
        printableBytes(list.name) + "' in " + oneOf(element, index) + "): the file is corrupt" + AgainAdvice);
    }
    if (static_cast<std::uint64_t>(items) > MaxCount)
    {
      this->fail("has a list of " + grouped(static_cast<std::uint64_t>(items)) + " items ('" +
        printableBytes(list.name) + "' in " + oneOf(element, index) +
        "), more than VTK's PLY reader can count: the file is corrupt" + AgainAdvice);
    }
    if (corners && items < 3)
    {
      this->fail("has a face of " + counted(static_cast<std::uint64_t>(items), "corner", "corners") + " (" +
        oneOf(element, index) + "); a face needs at least 3: remove such faces, or export the mesh again");
    }
    if (corners && items > MaxFaceCorners)
    {
      this->fail("has a face of " + grouped(static_cast<std::uint64_t>(items)) + " corners (" + oneOf(element, index) +
        "); VTK's PLY reader takes at most 255: triangulate the mesh first");
    }
  }

  void checkCorner(std::int64_t corner, std::uint64_t face) const
  {
    const std::uint64_t vertices = this->Elements[this->Vertex].count;
    if (corner < 0 || static_cast<std::uint64_t>(corner) >= vertices)
    {
      this->fail("has a face corner outside its vertices: face " + std::to_string(face) + " refers to vertex " +
        std::to_string(corner) + ", outside [0, " + std::to_string(vertices) + "): the file is corrupt" + AgainAdvice);
    }
  }

  void checkBinaryData() const
  {
    const bool bigEndian = this->Format == PlyFormat::BinaryBigEndian;
    const char* const data = this->Bytes.data();
    const std::uint64_t size = this->Bytes.size();
    std::uint64_t offset = this->DataOffset;
    for (std::size_t e = 0; e < this->Elements.size(); ++e)
    {
      const PlyElement& element = this->Elements[e];
      const bool isFace = static_cast<int>(e) == this->Face;
      const bool fixedSize = std::none_of(element.properties.begin(), element.properties.end(),
        [](const PlyProperty& property) { return property.isList(); });
      if (fixedSize)
      {
        std::uint64_t each = 0;
        for (const PlyProperty& property : element.properties)
        {
          each += static_cast<std::uint64_t>(property.type->bytes);
        }
        const std::uint64_t bytes = multiplySaturated(element.count, each);
        if (bytes > size - offset)
        {
          this->failTruncatedIn(element, (size - offset) / each);
        }
        offset += bytes;
        continue;
      }
      for (std::uint64_t i = 0; i < element.count; ++i)
      {
        for (std::size_t p = 0; p < element.properties.size(); ++p)
        {
          const PlyProperty& property = element.properties[p];
          const std::uint64_t valueBytes = static_cast<std::uint64_t>(property.type->bytes);
          if (!property.isList())
          {
            if (valueBytes > size - offset)
            {
              this->failTruncatedIn(element, i);
            }
            offset += valueBytes;
            continue;
          }
          if (static_cast<std::uint64_t>(property.countType->bytes) > size - offset)
          {
            this->failTruncatedIn(element, i);
          }
          const std::int64_t items = readInteger(data + offset, *property.countType, bigEndian);
          offset += static_cast<std::uint64_t>(property.countType->bytes);
          const bool corners = isFace && static_cast<int>(p) == this->CornerList;
          this->checkListCount(items, element, i, property, corners);
          const std::uint64_t itemBytes = static_cast<std::uint64_t>(items) * valueBytes; // < 2^31 * 8
          if (itemBytes > size - offset)
          {
            this->failTruncatedIn(element, i);
          }
          if (corners)
          {
            for (std::int64_t k = 0; k < items; ++k)
            {
              const char* item = data + offset + static_cast<std::uint64_t>(k) * valueBytes;
              this->checkCorner(readInteger(item, *property.type, bigEndian), i);
            }
          }
          offset += itemBytes;
        }
      }
    }
    if (offset < size)
    {
      this->failTrailing(size - offset);
    }
  }

  /// One line of ascii data: the numbers of one element.
  class AsciiLine
  {
  public:
    AsciiLine(const PlyCheck& check, std::string_view line, bool terminated, std::size_t number,
      const PlyElement& element, std::uint64_t index)
      : Check(check)
      , Line(line, PlySeparators)
      , Terminated(terminated)
      , Number(number)
      , Element(element)
      , Index(index)
    {
    }

    /// What a number of the line is, for a message (built only then).
    enum class Role
    {
      Value,
      Count,
      Item
    };

    /// The next number: the value of a property, the count of a list, or item k of the items of a list.
    std::int64_t next(const PlyProperty& property, Role role, std::int64_t item = 0, std::int64_t items = 0)
    {
      const PlyType& type = role == Role::Count ? *property.countType : *property.type;
      const auto what = [&]() {
        const std::string name = "'" + printableBytes(property.name) + "'";
        return role == Role::Value ? "property " + name
          : role == Role::Count
          ? "the count of list " + name
          : "item " + std::to_string(item) + " of the " + std::to_string(items) + " of list " + name;
      };
      std::string_view word;
      if (!this->Line.next(word))
      {
        this->fail("it ends after " + counted(this->Taken, "number", "numbers") + ", before " + what());
      }
      ++this->Taken;
      if (!type.integer)
      {
        if (!isNumber(word))
        {
          this->fail("'" + printableBytes(word) + "' is not a number (" + what() + ")");
        }
        return 0;
      }
      const std::optional<std::int64_t> value = parseInteger(word);
      if (!value)
      {
        this->fail(
          "'" + printableBytes(word) + "' is not a whole number (" + what() + ", " + std::string(type.name) + ")");
      }
      if (*value < lowestOf(type) || *value > highestOf(type))
      {
        this->fail(std::to_string(*value) + " is outside the range of " + std::string(type.name) + ", " +
          std::to_string(lowestOf(type)) + " to " + std::to_string(highestOf(type)) + " (" + what() + ")");
      }
      return *value;
    }

    void end()
    {
      std::string_view word;
      if (this->Line.next(word))
      {
        this->fail("it has more numbers than the properties of " + this->Check.declaredShape(this->Element) +
          " take (the first one more: '" + printableBytes(word) + "')");
      }
    }

    [[noreturn]] void fail(const std::string& what) const
    {
      if (!this->Terminated)
      {
        this->Check.fail("is truncated: the file ends inside line " + grouped(this->Number) + " (" +
          oneOf(this->Element, this->Index) + " of the " + countOf(this->Element) + " its header declares)" +
          AgainAdvice);
      }
      this->Check.fail("has a broken ascii PLY line " + grouped(this->Number) + " (" +
        oneOf(this->Element, this->Index) + "): " + what);
    }

  private:
    const PlyCheck& Check;
    Words Line;
    bool Terminated;
    std::size_t Number;
    const PlyElement& Element;
    std::uint64_t Index;
    std::uint64_t Taken = 0;
  };

  /// "the vertex element" / "the 'edge' element", for messages.
  std::string declaredShape(const PlyElement& element) const
  {
    const bool named = element.name == "vertex" || element.name == "face";
    return "the " + (named ? element.name : "'" + printableBytes(element.name) + "'") + " element";
  }

  void checkAsciiData() const
  {
    LineCursor lines(this->Bytes, this->DataOffset, this->HeaderLines);
    for (std::size_t e = 0; e < this->Elements.size(); ++e)
    {
      const PlyElement& element = this->Elements[e];
      const bool isFace = static_cast<int>(e) == this->Face;
      for (std::uint64_t i = 0; i < element.count; ++i)
      {
        if (lines.atEnd())
        {
          this->failTruncatedIn(element, i);
        }
        bool terminated = false;
        const std::string_view text = lines.next(terminated);
        AsciiLine line(*this, text, terminated, lines.number(), element, i);
        if (text.size() > MaxPlyLine)
        {
          line.fail("it is longer than the 4,000 characters VTK's PLY reader takes");
        }
        for (std::size_t p = 0; p < element.properties.size(); ++p)
        {
          const PlyProperty& property = element.properties[p];
          if (!property.isList())
          {
            line.next(property, AsciiLine::Role::Value);
            continue;
          }
          const std::int64_t items = line.next(property, AsciiLine::Role::Count);
          const bool corners = isFace && static_cast<int>(p) == this->CornerList;
          this->checkListCount(items, element, i, property, corners);
          for (std::int64_t k = 0; k < items; ++k)
          {
            const std::int64_t value = line.next(property, AsciiLine::Role::Item, k, items);
            if (corners)
            {
              this->checkCorner(value, i);
            }
          }
        }
        line.end();
      }
    }
    const std::size_t rest = this->Bytes.find_first_not_of(" \t\r\n", lines.offset());
    if (rest != std::string_view::npos)
    {
      LineCursor after(this->Bytes, lines.offset(), lines.number());
      bool terminated = false;
      std::string_view line;
      while (after.offset() <= rest)
      {
        line = after.next(terminated);
      }
      this->fail("has more lines than its header declares: line " + grouped(after.number()) + " ('" +
        printableBytes(line) + "') comes after the last of the " + this->declared() +
        "; the counts do not match the data: export the mesh again");
    }
  }

  std::string_view Bytes;
  std::string Name;
  bool FormatSeen = false;
  PlyFormat Format = PlyFormat::Ascii;
  std::vector<PlyElement> Elements;
  std::uint64_t DataOffset = 0;
  std::size_t HeaderLines = 0;
  int Vertex = -1;     ///< the vertex element's index in Elements
  int Face = -1;       ///< the face element's, or -1
  int CornerList = -1; ///< the face element's vertex_indices property
};

// ---------------------------------------------------------------------------------------------------------------
// STL

class StlCheck
{
public:
  StlCheck(std::string_view bytes, const std::string& name)
    : Bytes(bytes)
    , Name(name)
  {
  }

  MeshFileCheckResult run()
  {
    if (this->Bytes.empty())
    {
      this->fail(std::string("is empty") + AgainAdvice);
    }
    this->Ascii = this->vtkReadsAsText();
    return this->Ascii ? this->checkAscii() : this->checkBinary();
  }

  MeshFileCheckResult rejected(const std::string& reason) const
  {
    MeshFileCheckResult result;
    result.reason = reason;
    result.format = this->Bytes.empty() ? "" : this->Ascii ? "ascii STL" : "binary STL";
    return result;
  }

private:
  [[noreturn]] void fail(const std::string& what) const { throw Rejection{ "'" + this->Name + "' " + what }; }

  /// vtkSTLReader's own test (vtksys DetectFileType): text when fewer than 5% of the first 256 bytes are neither
  /// 0x20..0x7f nor LF, CR, tab.
  bool vtkReadsAsText() const
  {
    const std::size_t window = std::min(this->Bytes.size(), StlTypeWindow);
    const std::size_t text = static_cast<std::size_t>(
      std::count_if(this->Bytes.begin(), this->Bytes.begin() + static_cast<std::ptrdiff_t>(window), [](char c) {
        const unsigned char u = static_cast<unsigned char>(c);
        return (u >= 0x20 && u <= 0x7f) || u == '\n' || u == '\r' || u == '\t';
      }));
    return (window - text) * 20 < window;
  }

  /// The triangle count of a binary header (bytes 80..83, little-endian); the file has at least 84 bytes.
  std::uint64_t declaredTriangles() const
  {
    std::uint64_t count = 0;
    for (int i = 3; i >= 0; --i)
    {
      count = (count << 8) | static_cast<unsigned char>(this->Bytes[80 + static_cast<std::size_t>(i)]);
    }
    return count;
  }

  MeshFileCheckResult checkBinary() const
  {
    const std::uint64_t size = this->Bytes.size();
    if (size < StlHeaderBytes)
    {
      this->fail("is too short for a binary STL: it has " + counted(size, "byte", "bytes") +
        ", and the header alone takes 84" + AgainAdvice);
    }
    const std::uint64_t triangles = this->declaredTriangles();
    const std::uint64_t expected = StlHeaderBytes + StlTriangleBytes * triangles;
    const std::string declared = counted(triangles, "triangle", "triangles");
    if (size < expected)
    {
      this->fail("is truncated: its header declares " + declared + ", " + grouped(expected) +
        " bytes, but the file has " + grouped(size) + " bytes" + AgainAdvice);
    }
    if (size > expected)
    {
      const std::uint64_t extra = size - StlHeaderBytes;
      this->fail("has " + counted(size - expected, "byte", "bytes") + " more than the " + declared +
        " its header declares (" + grouped(expected) + " bytes)" +
        (extra % StlTriangleBytes == 0 ? "; its size fits " + counted(extra / StlTriangleBytes, "triangle", "triangles")
                                       : std::string()) +
        ": the count is wrong or the file is not a binary STL; export the mesh again");
    }
    MeshFileCheckResult result = this->rejected("");
    result.ok = true;
    result.faces = static_cast<std::int64_t>(triangles);
    result.vertices = 3 * result.faces;
    return result;
  }

  /// For a text file whose size a binary STL could have: why it is not read as one.
  std::string binaryHint() const
  {
    if (this->Bytes.size() >= StlHeaderBytes &&
      StlHeaderBytes + StlTriangleBytes * this->declaredTriangles() == this->Bytes.size())
    {
      return " (its size fits a binary STL of " + counted(this->declaredTriangles(), "triangle", "triangles") +
        ", but its first 256 bytes are text, so VTK's STL reader reads it as ASCII)";
    }
    return "";
  }

  MeshFileCheckResult checkAscii() const
  {
    enum class Expect
    {
      Solid,
      FacetOrEndSolid,
      OuterLoop,
      Vertex,
      EndLoop,
      EndFacet
    };
    static const char* const expectedWords[] = { "solid", "facet' or 'endsolid", "outer loop", "vertex", "endloop",
      "endfacet" };
    Expect expect = Expect::Solid;
    std::uint64_t solids = 0;
    std::uint64_t facets = 0; // complete ones
    int vertices = 0;         // of the facet being read
    LineCursor lines(this->Bytes, 0, 0);
    while (!lines.atEnd())
    {
      bool terminated = false;
      const std::string_view line = lines.next(terminated);
      const std::size_t number = lines.number();
      const auto failLine = [&](const std::string& what) {
        if (!terminated)
        {
          this->fail("is truncated: the file ends inside line " + grouped(number) + ", in facet " +
            std::to_string(facets) + AgainAdvice + this->binaryHint());
        }
        this->fail("is a broken ASCII STL: line " + grouped(number) + ": " + what + "; export the mesh again" +
          this->binaryHint());
      };
      if (line.size() > MaxStlLine)
      {
        failLine("longer than the 254 characters VTK's STL reader takes");
      }
      Words words(line, StlSeparators);
      std::string_view first;
      if (!words.next(first))
      {
        continue;
      }
      std::string command(first);
      std::transform(command.begin(), command.end(), command.begin(),
        [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      const auto found = [&]() {
        const std::string expected = expectedWords[static_cast<int>(expect)];
        return "expected '" + expected + "', found '" + printableBytes(first) + "'";
      };
      switch (expect)
      {
        case Expect::Solid:
          if (command != "solid")
          {
            if (solids == 0)
            {
              this->fail("is not an STL file: it is text, so not a binary STL, but does not start with 'solid' "
                         "as an ASCII STL does; give it the extension of its real format" +
                this->binaryHint());
            }
            failLine(found() + " after 'endsolid'");
          }
          ++solids;
          expect = Expect::FacetOrEndSolid;
          break;
        case Expect::FacetOrEndSolid:
          if (command == "facet")
          {
            expect = Expect::OuterLoop;
          }
          else if (command == "endsolid")
          {
            expect = Expect::Solid;
          }
          else if (command != "color") // vtkSTLReader skips an optional colour line here
          {
            failLine(found());
          }
          break;
        case Expect::OuterLoop:
          if (command != "outer")
          {
            failLine(found());
          }
          expect = Expect::Vertex;
          vertices = 0;
          break;
        case Expect::Vertex:
        {
          if (command != "vertex")
          {
            failLine(found() + " (a facet has 3 vertices, this one " + std::to_string(vertices) + ")");
          }
          std::string_view coordinate;
          for (int c = 0; c < 3; ++c)
          {
            if (!words.next(coordinate) || !isNumber(coordinate))
            {
              failLine("a vertex takes three numbers: '" + printableBytes(line) + "'");
            }
          }
          if (words.next(coordinate))
          {
            failLine("a vertex takes three numbers, this one has more: '" + printableBytes(line) + "'");
          }
          if (++vertices == 3)
          {
            expect = Expect::EndLoop;
          }
          break;
        }
        case Expect::EndLoop:
          if (command != "endloop")
          {
            failLine(found() + " (a facet has 3 vertices)");
          }
          expect = Expect::EndFacet;
          break;
        case Expect::EndFacet:
          if (command != "endfacet")
          {
            failLine(found());
          }
          ++facets;
          expect = Expect::FacetOrEndSolid;
          break;
      }
    }
    if (solids == 0)
    {
      this->fail("is not an STL file: it holds only blanks" + std::string(AgainAdvice));
    }
    if (expect == Expect::FacetOrEndSolid)
    {
      this->fail("is truncated: the file ends after " + counted(facets, "facet", "facets") + " without 'endsolid'" +
        AgainAdvice + this->binaryHint());
    }
    if (expect != Expect::Solid)
    {
      this->fail("is truncated: the file ends inside facet " + std::to_string(facets) + ", before '" +
        expectedWords[static_cast<int>(expect)] + "'" + AgainAdvice + this->binaryHint());
    }
    MeshFileCheckResult result = this->rejected("");
    result.ok = true;
    result.faces = static_cast<std::int64_t>(facets);
    result.vertices = 3 * result.faces;
    return result;
  }

  std::string_view Bytes;
  std::string Name;
  bool Ascii = false;
};

} // namespace

MeshFileCheckResult checkPly(std::string_view bytes, const std::string& name)
{
  PlyCheck check(bytes, name);
  try
  {
    return check.run();
  }
  catch (const Rejection& rejection)
  {
    return check.rejected(rejection.reason);
  }
}

MeshFileCheckResult checkStl(std::string_view bytes, const std::string& name)
{
  StlCheck check(bytes, name);
  try
  {
    return check.run();
  }
  catch (const Rejection& rejection)
  {
    return check.rejected(rejection.reason);
  }
}

std::string lowerExtension(const std::string& name)
{
  std::string extension = std::filesystem::path(name).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

bool hasMeshFileCheck(const std::string& name)
{
  const std::string extension = lowerExtension(name);
  return extension == ".ply" || extension == ".stl";
}

MeshFileCheckResult checkMeshFile(const std::string& path)
{
  MeshFileCheckResult result;
  if (!hasMeshFileCheck(path))
  {
    result.ok = true;
    return result;
  }
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  std::ifstream in(path, std::ios::binary);
  if (error || !in)
  {
    result.reason = "'" + path + "' cannot be read" + (error ? ": " + error.message() : std::string());
    return result;
  }
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (static_cast<std::uintmax_t>(in.gcount()) != size)
  {
    result.reason = "'" + path + "' cannot be read whole (it changed while it was read?)";
    return result;
  }
  return lowerExtension(path) == ".ply" ? checkPly(bytes, path) : checkStl(bytes, path);
}

} // namespace lps
