#include "lpsVTPWriter.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkType.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <future>
#include <memory>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <sys/stat.h>
#include <sys/xattr.h>
#include <unistd.h>

namespace lps
{
namespace cli
{
namespace
{

const char* xmlTypeName(int vtkType)
{
  switch (vtkType)
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      return "Int8";
    case VTK_UNSIGNED_CHAR:
      return "UInt8";
    case VTK_SHORT:
      return "Int16";
    case VTK_UNSIGNED_SHORT:
      return "UInt16";
    case VTK_INT:
      return "Int32";
    case VTK_UNSIGNED_INT:
      return "UInt32";
    case VTK_LONG:
      return sizeof(long) == 8 ? "Int64" : "Int32";
    case VTK_UNSIGNED_LONG:
      return sizeof(unsigned long) == 8 ? "UInt64" : "UInt32";
    case VTK_LONG_LONG:
      return "Int64";
    case VTK_ID_TYPE:
      return sizeof(vtkIdType) == 8 ? "Int64" : "Int32";
    case VTK_UNSIGNED_LONG_LONG:
      return "UInt64";
    case VTK_FLOAT:
      return "Float32";
    case VTK_DOUBLE:
      return "Float64";
    default:
      return nullptr;
  }
}

std::string escaped(const char* text)
{
  std::string out;
  for (const char* c = text ? text : ""; *c; ++c)
  {
    switch (*c)
    {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += *c;
    }
  }
  return out;
}

/// One appended block: the UInt64 byte count followed by the array's bytes, base64-encoded as one stream.
struct Block
{
  const unsigned char* data = nullptr;
  std::uint64_t bytes = 0;
  std::uint64_t encodedLength() const { return 4 * ((8 + this->bytes + 2) / 3); }
};

constexpr char Alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

class Base64File
{
public:
  explicit Base64File(FILE* file)
    : File(file)
  {
  }

  bool write(const Block& block)
  {
    // The 8-byte header plus the first data byte make 9 bytes (a multiple of 3), so the rest of the data can be
    // encoded straight from the array.
    unsigned char head[9];
    std::memcpy(head, &block.bytes, 8);
    const std::uint64_t lead = block.bytes > 0 ? 1 : 0;
    if (lead)
    {
      head[8] = block.data[0];
    }
    this->encode(head, 8 + lead, block.bytes == 0);
    if (block.bytes > lead)
    {
      this->encode(block.data + lead, block.bytes - lead, true);
    }
    return this->flush();
  }

  ~Base64File() { this->finish(); }

  /// Hands the encoded bytes to a writer thread and goes on encoding into the other buffer, so that encoding and
  /// writing overlap.
  bool flush()
  {
    const std::size_t used = this->Used;
    this->Used = 0; // after a failed write too: encode() goes on (into the void) and the caller sees the failure
    if (!this->finish())
    {
      return false;
    }
    std::swap(this->Buffer, this->Writing);
    try
    {
      this->Pending = std::async(std::launch::async, [this, used] { return this->writeOut(used); });
    }
    catch (const std::system_error&) // no thread to be had: write here
    {
      this->Ok = this->writeOut(used);
    }
    return this->Ok;
  }

  /// Waits for the bytes handed over; false when a write failed (error() then says why).
  bool finish()
  {
    if (this->Pending.valid())
    {
      this->Ok = this->Pending.get() && this->Ok;
    }
    return this->Ok;
  }

  /// The failed write's errno text ("" when none failed).
  const std::string& error() const { return this->Error; }

private:
  /// The two characters of every 12-bit value: two lookups per 3 bytes instead of four.
  static const std::array<std::array<char, 2>, 4096>& pairs()
  {
    static const std::array<std::array<char, 2>, 4096> table = [] {
      std::array<std::array<char, 2>, 4096> t{};
      for (int v = 0; v < 4096; ++v)
      {
        t[v] = { Alphabet[v >> 6], Alphabet[v & 63] };
      }
      return t;
    }();
    return table;
  }

  /// Encodes bytes; only the last call of a block may end with a partial triple (padded with '=').
  void encode(const unsigned char* in, std::uint64_t count, bool last)
  {
    const char* alphabet = Alphabet;
    const std::array<std::array<char, 2>, 4096>& pair = pairs();
    std::uint64_t i = 0;
    while (i + 3 <= count)
    {
      if (this->Used + 4 > this->Buffer.size())
      {
        this->flush();
      }
      // Encode as many whole triples as fit in the buffer in one tight loop.
      const std::uint64_t room = (this->Buffer.size() - this->Used) / 4;
      const std::uint64_t triples = std::min<std::uint64_t>(room, (count - i) / 3);
      char* out = this->Buffer.data() + this->Used;
      for (std::uint64_t t = 0; t < triples; ++t, i += 3, out += 4)
      {
        const std::uint32_t v = (std::uint32_t(in[i]) << 16) | (std::uint32_t(in[i + 1]) << 8) | in[i + 2];
        std::memcpy(out, pair[v >> 12].data(), 2);
        std::memcpy(out + 2, pair[v & 4095].data(), 2);
      }
      this->Used += 4 * triples;
    }
    if (i < count && last)
    {
      if (this->Used + 4 > this->Buffer.size())
      {
        this->flush();
      }
      const std::uint32_t b0 = in[i], b1 = i + 1 < count ? in[i + 1] : 0;
      char* out = this->Buffer.data() + this->Used;
      out[0] = alphabet[b0 >> 2];
      out[1] = alphabet[((b0 & 3) << 4) | (b1 >> 4)];
      out[2] = i + 1 < count ? alphabet[(b1 & 15) << 2] : '=';
      out[3] = '=';
      this->Used += 4;
    }
  }

  /// fwrite of the handed-over buffer; keeps its errno, which belongs to the thread that wrote.
  bool writeOut(std::size_t used)
  {
    if (std::fwrite(this->Writing.data(), 1, used, this->File) == used)
    {
      return true;
    }
    this->Error = std::strerror(errno);
    return false;
  }

  FILE* File;
  std::string Error;
  std::vector<char> Buffer = std::vector<char>(std::size_t(4) << 20);
  std::vector<char> Writing = std::vector<char>(std::size_t(4) << 20);
  std::size_t Used = 0;
  std::future<bool> Pending;
  bool Ok = true;
};

/// Where the bytes go. A regular file that is ours alone (one link, our user and group, writable, no set-id bits, no
/// extended attributes such as ACLs or security labels, which a new file would not inherit) is replaced by a
/// temporary file written beside it, which takes the name once complete: a write that fails leaves the old file
/// whole. The old file is removed just before the rename, not renamed over: ext4 starts writing the new data back,
/// in the caller's time, when a file replaces another by rename or by truncation and rewriting (and so, after a
/// power loss, the new name may hold nothing, as after truncating in place without that flush). Anything else (a new
/// name, a symlink, a device such as /dev/null, a file we may not write, a directory we may not write in) is opened
/// and written in place; lps batch writes its own temporary names and renames them itself.
class OutputFile
{
public:
  explicit OutputFile(std::string path)
    : Path(std::move(path))
  {
  }
  ~OutputFile()
  {
    if (!this->Temporary.empty())
    {
      std::remove(this->Temporary.c_str()); // not committed: the write failed, the old file is untouched
    }
  }
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// The stream to write to, or nullptr (errno says why).
  FILE* open()
  {
    if (this->replaceable())
    {
      std::string name = this->Path + ".lps-XXXXXX";
      const int fd = ::mkstemp(name.data());
      if (fd >= 0)
      {
        FILE* file = ::fchmod(fd, this->Mode) == 0 ? ::fdopen(fd, "wb") : nullptr;
        if (file)
        {
          this->Temporary = name;
          return file;
        }
        ::close(fd);
        std::remove(name.c_str());
      }
    }
    return std::fopen(this->Path.c_str(), "wb");
  }

  /// Puts a temporary file in place (after the stream was closed); false with error set when that failed.
  bool commit(std::string& error)
  {
    if (this->Temporary.empty())
    {
      return true;
    }
    if (std::remove(this->Path.c_str()) != 0 && errno != ENOENT)
    {
      error = std::string("cannot replace the old file: ") + std::strerror(errno);
      return false; // the old file is still there; the destructor removes the temporary
    }
    if (std::rename(this->Temporary.c_str(), this->Path.c_str()) != 0)
    {
      // The old file is gone: keep the new one where it is, and say where.
      error = std::string("cannot rename '") + this->Temporary + "' to it: " + std::strerror(errno) +
        "; the new file is kept under that name";
      this->Temporary.clear();
      return false;
    }
    this->Temporary.clear();
    return true;
  }

private:
  bool replaceable()
  {
    struct stat existing;
    if (::lstat(this->Path.c_str(), &existing) != 0 || !S_ISREG(existing.st_mode) || existing.st_nlink != 1 ||
      existing.st_uid != ::geteuid() || existing.st_gid != ::getegid() ||
      (existing.st_mode & (S_ISUID | S_ISGID)) != 0 || ::access(this->Path.c_str(), W_OK) != 0)
    {
      return false;
    }
    const ssize_t attributes = ::listxattr(this->Path.c_str(), nullptr, 0);
    if (attributes != 0) // some (ACLs, labels), or no way to know
    {
      return false;
    }
    this->Mode = existing.st_mode & 0777;
    return true;
  }

  std::string Path;
  std::string Temporary;
  mode_t Mode = 0;
};

struct ArrayEntry
{
  vtkDataArray* array;
  std::string name;
  Block block;
};

/// Adds a DataArray element and its block; false when the array is not a plain numeric one in standard layout.
/// skipFirst drops the first value: vtkCellArray's offsets start with a 0 that the file format leaves out (its
/// offsets are the cells' end positions).
bool describe(vtkAbstractArray* abstract, const char* forcedName, bool withTuples, std::uint64_t& offset,
  std::ostringstream& xml, const char* indent, std::vector<ArrayEntry>& entries, bool skipFirst = false)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
  if (!array || !array->HasStandardMemoryLayout() || !xmlTypeName(array->GetDataType()))
  {
    return false;
  }
  const std::string name = forcedName ? forcedName : (array->GetName() ? array->GetName() : "");
  if (skipFirst && (array->GetNumberOfComponents() != 1 || array->GetNumberOfValues() < 1))
  {
    return false;
  }
  const vtkIdType skipped = skipFirst ? 1 : 0;
  Block block;
  block.data = static_cast<const unsigned char*>(array->GetVoidPointer(skipped));
  block.bytes = static_cast<std::uint64_t>(array->GetNumberOfValues() - skipped) * array->GetDataTypeSize();
  xml << indent << "<DataArray type=\"" << xmlTypeName(array->GetDataType()) << "\" Name=\"" << escaped(name.c_str())
      << "\" NumberOfComponents=\"" << array->GetNumberOfComponents() << "\"";
  if (withTuples)
  {
    xml << " NumberOfTuples=\"" << array->GetNumberOfTuples() - skipped << "\"";
  }
  for (int c = 0; c < array->GetNumberOfComponents(); ++c)
  {
    if (const char* component = array->GetComponentName(c))
    {
      xml << " ComponentName" << c << "=\"" << escaped(component) << "\"";
    }
  }
  xml << " format=\"appended\" offset=\"" << offset << "\"/>\n";
  offset += block.encodedLength();
  entries.push_back({ array, name, block });
  return true;
}

bool describeAttributes(vtkDataSetAttributes* attributes, const char* element, std::uint64_t& offset,
  std::ostringstream& xml, std::vector<ArrayEntry>& entries)
{
  xml << "      <" << element;
  const struct
  {
    int type;
    const char* attribute;
  } active[] = { { vtkDataSetAttributes::SCALARS, "Scalars" }, { vtkDataSetAttributes::VECTORS, "Vectors" },
    { vtkDataSetAttributes::NORMALS, "Normals" }, { vtkDataSetAttributes::TCOORDS, "TCoords" } };
  for (const auto& a : active)
  {
    vtkAbstractArray* array = attributes->GetAbstractAttribute(a.type);
    if (array && array->GetName())
    {
      xml << " " << a.attribute << "=\"" << escaped(array->GetName()) << "\"";
    }
  }
  xml << ">\n";
  for (int i = 0; i < attributes->GetNumberOfArrays(); ++i)
  {
    if (!describe(attributes->GetAbstractArray(i), nullptr, false, offset, xml, "        ", entries))
    {
      return false;
    }
  }
  xml << "      </" << element << ">\n";
  return true;
}
} // namespace

FastWrite writeVTPFast(vtkPolyData* mesh, const std::string& path, std::string& error)
{
  const std::uint16_t probe = 1;
  if (*reinterpret_cast<const unsigned char*>(&probe) != 1)
  {
    return FastWrite::Unsupported; // the header below says LittleEndian
  }
  std::ostringstream xml;
  std::vector<ArrayEntry> entries;
  std::uint64_t offset = 0;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <PolyData>\n";
  vtkFieldData* field = mesh->GetFieldData();
  if (field && field->GetNumberOfArrays() > 0)
  {
    xml << "    <FieldData>\n";
    for (int i = 0; i < field->GetNumberOfArrays(); ++i)
    {
      if (!describe(field->GetAbstractArray(i), nullptr, true, offset, xml, "      ", entries))
      {
        return FastWrite::Unsupported;
      }
    }
    xml << "    </FieldData>\n";
  }
  xml << "    <Piece NumberOfPoints=\"" << mesh->GetNumberOfPoints() << "\" NumberOfVerts=\""
      << mesh->GetNumberOfVerts() << "\" NumberOfLines=\"" << mesh->GetNumberOfLines() << "\" NumberOfStrips=\""
      << mesh->GetNumberOfStrips() << "\" NumberOfPolys=\"" << mesh->GetNumberOfPolys() << "\">\n";
  if (!describeAttributes(mesh->GetPointData(), "PointData", offset, xml, entries) ||
    !describeAttributes(mesh->GetCellData(), "CellData", offset, xml, entries))
  {
    return FastWrite::Unsupported;
  }
  xml << "      <Points>\n";
  if (mesh->GetPoints() && !describe(mesh->GetPoints()->GetData(), "Points", false, offset, xml, "        ", entries))
  {
    return FastWrite::Unsupported;
  }
  xml << "      </Points>\n";
  const struct
  {
    const char* element;
    vtkCellArray* cells;
  } cellArrays[] = { { "Verts", mesh->GetVerts() }, { "Lines", mesh->GetLines() }, { "Strips", mesh->GetStrips() },
    { "Polys", mesh->GetPolys() } };
  for (const auto& c : cellArrays)
  {
    xml << "      <" << c.element << ">\n";
    if (c.cells && c.cells->GetNumberOfCells() > 0 &&
      (!describe(c.cells->GetConnectivityArray(), "connectivity", false, offset, xml, "        ", entries) ||
        !describe(c.cells->GetOffsetsArray(), "offsets", false, offset, xml, "        ", entries, true)))
    {
      return FastWrite::Unsupported;
    }
    xml << "      </" << c.element << ">\n";
  }
  xml << "    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"base64\">\n   _";

  OutputFile output(path);
  std::unique_ptr<FILE, int (*)(FILE*)> file(output.open(), &std::fclose);
  if (!file)
  {
    error = std::string("cannot open for writing: ") + std::strerror(errno);
    return FastWrite::Failed;
  }
  const std::string header = xml.str();
  bool ok = std::fwrite(header.data(), 1, header.size(), file.get()) == header.size();
  Base64File encoder(file.get());
  for (const ArrayEntry& entry : entries)
  {
    ok = ok && encoder.write(entry.block);
  }
  ok = encoder.finish() && ok;
  const char* const tail = "\n  </AppendedData>\n</VTKFile>\n";
  ok = ok && std::fwrite(tail, 1, std::strlen(tail), file.get()) == std::strlen(tail);
  ok = (std::fclose(file.release()) == 0) && ok;
  if (!ok)
  {
    error = std::string("write failed: ") + (encoder.error().empty() ? std::strerror(errno) : encoder.error());
    return FastWrite::Failed;
  }
  if (!output.commit(error))
  {
    return FastWrite::Failed;
  }
  return FastWrite::Written;
}

} // namespace cli
} // namespace lps
