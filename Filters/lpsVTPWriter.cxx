#include "lpsVTPWriter.h"

#include "vtkFastXMLPolyDataWriter.h"

#include <vtkFloatArray.h>
#include <vtkSmartPointer.h>

#include "Base64.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkType.h>

#include "Base64FileOutput.h"

#include <sstream>
#include <string>
#include <vector>

namespace lps
{
namespace adapters
{
namespace
{
using namespace lps::base64file;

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

/// One array's data: the UInt64 byte count followed by the array's bytes, base64-encoded as one stream.
struct ArrayEntry
{
  std::string textBefore;
  Block block;
};

/// Adds a DataArray element with its data inline (format="binary"), the XML so far ending before its data; false
/// when the array is not a plain numeric one in standard layout.
/// skipFirst drops the first value: vtkCellArray's offsets start with a 0 that the file format leaves out (its
/// offsets are the cells' end positions).
bool describe(vtkAbstractArray* abstract, const char* forcedName, bool withTuples, std::uint64_t& encodedBytes,
  std::ostringstream& xml, const char* indent, std::vector<ArrayEntry>& entries, bool skipFirst = false,
  const SinglePrecision& single = {})
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
  if (!array || !array->HasStandardMemoryLayout() || !xmlTypeName(array->GetDataType()))
  {
    return false;
  }
  const bool narrowed = single && array->GetDataType() == VTK_DOUBLE && single(array);
  const std::string name = forcedName ? forcedName : (array->GetName() ? array->GetName() : "");
  if (skipFirst && (array->GetNumberOfComponents() != 1 || array->GetNumberOfValues() < 1))
  {
    return false;
  }
  const vtkIdType skipped = skipFirst ? 1 : 0;
  Block block;
  block.data = static_cast<const unsigned char*>(array->GetVoidPointer(skipped));
  block.bytes = static_cast<std::uint64_t>(array->GetNumberOfValues() - skipped) *
    (narrowed ? sizeof(float) : static_cast<std::size_t>(array->GetDataTypeSize()));
  block.doublesToFloats = narrowed;
  xml << indent << "<DataArray type=\"" << (narrowed ? "Float32" : xmlTypeName(array->GetDataType())) << "\" Name=\""
      << escaped(name.c_str()) << "\" NumberOfComponents=\"" << array->GetNumberOfComponents() << "\"";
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
  xml << " format=\"binary\">\n" << indent << "  ";
  encodedBytes += block.encodedLength();
  entries.push_back({ xml.str(), block });
  xml.str("");
  xml << "\n" << indent << "</DataArray>\n";
  return true;
}

bool describeAttributes(vtkDataSetAttributes* attributes, const char* element, std::uint64_t& encodedBytes,
  std::ostringstream& xml, std::vector<ArrayEntry>& entries, const SinglePrecision& single)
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
    if (!describe(
          attributes->GetAbstractArray(i), nullptr, false, encodedBytes, xml, "        ", entries, false, single))
    {
      return false;
    }
  }
  xml << "      </" << element << ">\n";
  return true;
}

/// The file's text with a place for each array's data: entries hold the text before each array and its block,
/// tail the text after the last. False when the mesh holds an array this writer does not encode.
bool describeMesh(vtkPolyData* mesh, const SinglePrecision& single, std::vector<ArrayEntry>& entries,
  std::uint64_t& encodedBytes, std::string& tail)
{
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <PolyData>\n";
  vtkFieldData* field = mesh->GetFieldData();
  if (field && field->GetNumberOfArrays() > 0)
  {
    xml << "    <FieldData>\n";
    for (int i = 0; i < field->GetNumberOfArrays(); ++i)
    {
      if (!describe(field->GetAbstractArray(i), nullptr, true, encodedBytes, xml, "      ", entries))
      {
        return false;
      }
    }
    xml << "    </FieldData>\n";
  }
  xml << "    <Piece NumberOfPoints=\"" << mesh->GetNumberOfPoints() << "\" NumberOfVerts=\""
      << mesh->GetNumberOfVerts() << "\" NumberOfLines=\"" << mesh->GetNumberOfLines() << "\" NumberOfStrips=\""
      << mesh->GetNumberOfStrips() << "\" NumberOfPolys=\"" << mesh->GetNumberOfPolys() << "\">\n";
  if (!describeAttributes(mesh->GetPointData(), "PointData", encodedBytes, xml, entries, single) ||
    !describeAttributes(mesh->GetCellData(), "CellData", encodedBytes, xml, entries, single))
  {
    return false;
  }
  xml << "      <Points>\n";
  if (mesh->GetPoints() &&
    !describe(mesh->GetPoints()->GetData(), "Points", false, encodedBytes, xml, "        ", entries))
  {
    return false;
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
      (!describe(c.cells->GetConnectivityArray(), "connectivity", false, encodedBytes, xml, "        ", entries) ||
        !describe(c.cells->GetOffsetsArray(), "offsets", false, encodedBytes, xml, "        ", entries, true)))
    {
      return false;
    }
    xml << "      </" << c.element << ">\n";
  }
  xml << "    </Piece>\n  </PolyData>\n</VTKFile>\n";

  tail = xml.str();
  return true;
}
} // namespace

FastWrite writeVTPFast(
  vtkPolyData* mesh, const std::string& path, std::string& error, const SinglePrecision& single, bool portable)
{
  const std::uint16_t probe = 1;
  if (*reinterpret_cast<const unsigned char*>(&probe) != 1)
  {
    return FastWrite::Unsupported; // the header below says LittleEndian
  }
  std::vector<ArrayEntry> entries;
  std::uint64_t encodedBytes = 0;
  std::string tail;
  if (!describeMesh(mesh, single, entries, encodedBytes, tail))
  {
    return FastWrite::Unsupported;
  }
  OutputFile output(path, portable);
  std::unique_ptr<ByteSink> file = output.open();
  if (!file)
  {
    error = std::string("cannot open for writing: ") + std::strerror(errno);
    return FastWrite::Failed;
  }
  std::uint64_t totalBytes = encodedBytes + tail.size();
  for (const ArrayEntry& entry : entries)
  {
    totalBytes += entry.textBefore.size();
  }
  Base64File encoder(*file, directWrites(*file, totalBytes));
  for (const ArrayEntry& entry : entries)
  {
    encoder.raw(entry.textBefore.data(), entry.textBefore.size());
    encoder.write(entry.block);
  }
  encoder.raw(tail.data(), tail.size());
  bool ok = encoder.finish();
  errno = 0;
  ok = file->close() && ok;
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

vtkSmartPointer<vtkPolyData> withFloatDescriptors(vtkPolyData* mesh)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(mesh);
  for (vtkDataSetAttributes* attributes : { static_cast<vtkDataSetAttributes*>(copy->GetPointData()),
         static_cast<vtkDataSetAttributes*>(copy->GetCellData()) })
  {
    for (int i = 0; i < attributes->GetNumberOfArrays(); ++i)
    {
      vtkDataArray* array = attributes->GetArray(i);
      if (!array || array->GetDataType() != VTK_DOUBLE ||
        !vtkFastXMLPolyDataWriter::IsDescriptorArray(array->GetName()))
      {
        continue;
      }
      auto floats = vtkSmartPointer<vtkFloatArray>::New();
      floats->DeepCopy(array); // converts the values
      const bool scalars = attributes->GetScalars() == array;
      attributes->RemoveArray(i);
      attributes->AddArray(floats);
      if (scalars)
      {
        attributes->SetActiveScalars(floats->GetName());
      }
      --i; // AddArray appended it at the end; the next array moved into i
    }
  }
  return copy;
}

} // namespace adapters
} // namespace lps
