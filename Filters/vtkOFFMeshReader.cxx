#include "vtkOFFMeshReader.h"

#include "OffFormat.h"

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
#include <system_error>

vtkStandardNewMacro(vtkOFFMeshReader);

vtkOFFMeshReader::vtkOFFMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

namespace
{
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
    colors->SetValue(static_cast<vtkIdType>(i),
      static_cast<unsigned char>(std::clamp(values[i] * factor + 0.5f, 0.0f, 255.0f)));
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
  std::ifstream in(this->FileName, std::ios::binary);
  if (!in)
  {
    vtkErrorMacro("Cannot open '" << this->FileName << "': check that it exists and is readable.");
    return 0;
  }
  const auto size = std::filesystem::file_size(this->FileName, ec);

  lps::OffMesh mesh;
  try
  {
    mesh = lps::parseOff(in, ec ? 0 : static_cast<std::uint64_t>(size));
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
