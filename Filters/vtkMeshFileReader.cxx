#include "vtkMeshFileReader.h"

#include "MeshFileCheck.h"
#include "vtkExpatSafeXMLPolyDataReader.h"
#include "vtkOFFMeshReader.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkOBJReader.h>
#include <vtkObjectFactory.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

vtkStandardNewMacro(vtkMeshFileReader);

namespace
{
/// The VTK reader of an extension, with its file name set; nullptr for an unknown one.
vtkSmartPointer<vtkAlgorithm> readerFor(const std::string& extension, const std::string& path)
{
  auto set = [&](auto reader) {
    reader->SetFileName(path.c_str());
    return vtkSmartPointer<vtkAlgorithm>(reader);
  };
  if (extension == ".off")
  {
    return set(vtkSmartPointer<vtkOFFMeshReader>::New());
  }
  if (extension == ".ply")
  {
    return set(vtkSmartPointer<vtkPLYReader>::New());
  }
  if (extension == ".obj")
  {
    return set(vtkSmartPointer<vtkOBJReader>::New());
  }
  if (extension == ".stl")
  {
    return set(vtkSmartPointer<vtkSTLReader>::New());
  }
  if (extension == ".vtk")
  {
    return set(vtkSmartPointer<vtkPolyDataReader>::New());
  }
  if (extension == ".vtp")
  {
    return set(vtkSmartPointer<vtkExpatSafeXMLPolyDataReader>::New());
  }
  return nullptr;
}

/// Collects the first error the inner reader raises, so that it can be reported as this reader's.
struct InnerErrors
{
  std::string first;
  bool failed = false;
};

void onInnerError(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* errors = static_cast<InnerErrors*>(clientData);
  if (!errors->failed && callData)
  {
    std::string message = static_cast<const char*>(callData);
    const std::size_t cut = message.find("): "); // VTK's "class (0x...): message"
    errors->first = cut == std::string::npos ? message : message.substr(cut + 3);
    while (!errors->first.empty() && std::isspace(static_cast<unsigned char>(errors->first.back())))
    {
      errors->first.pop_back();
    }
  }
  errors->failed = true;
}
} // namespace

vtkMeshFileReader::vtkMeshFileReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkMeshFileReader::CanReadFile(const char* fileName)
{
  return fileName && readerFor(lps::lowerExtension(fileName), fileName) ? 1 : 0;
}

int vtkMeshFileReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  const std::string& path = this->FileName;
  std::error_code ec;
  if (path.empty())
  {
    vtkErrorMacro("No FileName: set the mesh file to read.");
    return 0;
  }
  if (!std::filesystem::exists(path, ec))
  {
    vtkErrorMacro("'" << path << "' does not exist.");
    return 0;
  }
  if (std::filesystem::is_directory(path, ec))
  {
    vtkErrorMacro("'" << path << "' is a directory, not a mesh file.");
    return 0;
  }
  const std::string extension = lps::lowerExtension(path);
  vtkSmartPointer<vtkAlgorithm> reader = readerFor(extension, path);
  if (!reader)
  {
    vtkErrorMacro(
      "'" << path << "': unknown mesh format '" << extension << "'; use .off, .ply, .obj, .stl, .vtk or .vtp.");
    return 0;
  }
  if (lps::hasMeshFileCheck(path))
  {
    const lps::MeshFileCheckResult check = lps::checkMeshFile(path);
    if (!check.ok)
    {
      vtkErrorMacro(<< check.reason);
      return 0;
    }
  }
  InnerErrors errors;
  auto callback = vtkSmartPointer<vtkCallbackCommand>::New();
  callback->SetCallback(onInnerError);
  callback->SetClientData(&errors);
  reader->AddObserver(vtkCommand::ErrorEvent, callback);
  reader->Update();
  if (errors.failed)
  {
    // The inner reader's message may name the file itself ("'x.off': OFF file is empty"): once is enough.
    std::string reason = errors.first;
    const std::string named = "'" + path + "': ";
    if (reason.rfind(named, 0) == 0)
    {
      reason = reason.substr(named.size());
    }
    vtkErrorMacro("Cannot read '" << path << "'" << (reason.empty() ? "" : ": " + reason));
    return 0;
  }
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!mesh)
  {
    vtkErrorMacro("'" << path << "' does not hold polygonal data.");
    return 0;
  }
  output->ShallowCopy(mesh);
  return 1;
}

void vtkMeshFileReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
