#include "vtkOFFMeshReader.h"

#include "OffFormat.h"
#include "lpsVTKMeshConversion.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string_view>
#include <system_error>

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

vtkStandardNewMacro(vtkOFFMeshReader);

vtkOFFMeshReader::vtkOFFMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

namespace
{
/// The file's bytes: memory-mapped where POSIX allows (no copy of a 100 MB text), read into memory otherwise.
class MappedFile
{
public:
  explicit MappedFile(const std::string& path)
  {
#if defined(__unix__) || defined(__APPLE__)
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0)
    {
      return;
    }
    struct stat info;
    if (::fstat(fd, &info) == 0 && S_ISREG(info.st_mode))
    {
      this->Size = static_cast<std::size_t>(info.st_size);
      this->Ok = true;
      if (this->Size > 0)
      {
        void* view = ::mmap(nullptr, this->Size, PROT_READ, MAP_PRIVATE, fd, 0);
        if (view != MAP_FAILED)
        {
          this->Mapped = static_cast<const char*>(view);
        }
      }
    }
    ::close(fd);
    if (this->Mapped || !this->Ok || this->Size == 0)
    {
      return;
    }
#endif
    std::ifstream in(path, std::ios::binary);
    if (in)
    {
      this->Buffer.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      this->Ok = !in.bad();
    }
  }

  ~MappedFile()
  {
#if defined(__unix__) || defined(__APPLE__)
    if (this->Mapped)
    {
      ::munmap(const_cast<char*>(this->Mapped), this->Size);
    }
#endif
  }

  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  bool ok() const
  {
    return this->Ok;
  }
  std::string_view text() const
  {
    return this->Mapped ? std::string_view(this->Mapped, this->Size) : std::string_view(this->Buffer);
  }

private:
  bool Ok = false;
  const char* Mapped = nullptr;
  std::size_t Size = 0;
  std::string Buffer;
};

vtkSmartPointer<vtkUnsignedCharArray> makeColors(const std::vector<float>& values, int components)
{
  const bool unitRange = std::all_of(values.begin(), values.end(), [](float v) { return v <= 1.0f; });
  const float factor = unitRange ? 255.0f : 1.0f;
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName("Colors");
  colors->SetNumberOfComponents(components);
  colors->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / components));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    colors->SetValue(
      static_cast<vtkIdType>(i), static_cast<unsigned char>(std::clamp(values[i] * factor + 0.5f, 0.0f, 255.0f)));
  }
  return colors;
}
} // namespace

int vtkOFFMeshReader::CanReadFile(const char* fileName)
{
  std::ifstream in(fileName ? fileName : "");
  std::string word;
  if (!(in >> word))
  {
    return 0;
  }
  return word.size() >= 3 && word.compare(word.size() - 3, 3, "OFF") == 0 ? 1 : 0;
}

int vtkOFFMeshReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (this->FileName.empty())
  {
    vtkErrorMacro("No FileName: set the .off file to read.");
    return 0;
  }
  std::error_code ec;
  if (std::filesystem::is_directory(this->FileName, ec))
  {
    vtkErrorMacro("'" << this->FileName << "' is a directory, not an OFF file.");
    return 0;
  }
  MappedFile file(this->FileName);
  if (!file.ok())
  {
    vtkErrorMacro("Cannot open '" << this->FileName << "': check that it exists and is readable.");
    return 0;
  }

  lps::OffMesh mesh;
  try
  {
    mesh = lps::parseOff(file.text(), lps::adapters::smpParallelFor());
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("'" << this->FileName << "': " << e.what());
    return 0;
  }
  this->UpdateProgress(0.8);

  const vtkIdType n = static_cast<vtkIdType>(mesh.points.size() / 3);
  auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(n);
  std::copy(mesh.points.begin(), mesh.points.end(), coordinates->GetPointer(0));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);

  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(static_cast<vtkIdType>(mesh.faceOffsets.size()));
  std::copy(mesh.faceOffsets.begin(), mesh.faceOffsets.end(), offsets->GetPointer(0));
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(mesh.faceIndices.size()));
  std::copy(mesh.faceIndices.begin(), mesh.faceIndices.end(), connectivity->GetPointer(0));
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, connectivity);

  output->SetPoints(points);
  output->SetPolys(polys);
  if (mesh.vertexColorComponents > 0)
  {
    output->GetPointData()->SetScalars(makeColors(mesh.vertexColors, mesh.vertexColorComponents));
  }
  if (mesh.faceColorComponents > 0)
  {
    output->GetCellData()->SetScalars(makeColors(mesh.faceColors, mesh.faceColorComponents));
  }
  return 1;
}

void vtkOFFMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
