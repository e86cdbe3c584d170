#include "lpsMeshIO.h"

#include "lpsMessages.h"
#include "lpsVTPWriter.h"

#include "vtkOFFMeshReader.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>

namespace lps
{
namespace cli
{
namespace
{
struct ErrorLog
{
  bool failed = false;
};

void onMessage(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* log = static_cast<ErrorLog*>(clientData);
  const bool error = event == vtkCommand::ErrorEvent;
  log->failed = log->failed || error;
  std::cerr << "lps: " << (error ? "error: " : "warning: ") << shortMessage(static_cast<const char*>(callData))
            << "\n";
}

std::string lowerExtension(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}
} // namespace

bool updateReportingErrors(vtkAlgorithm* algorithm)
{
  ErrorLog log;
  auto callback = vtkSmartPointer<vtkCallbackCommand>::New();
  callback->SetCallback(onMessage);
  callback->SetClientData(&log);
  const unsigned long errorTag = algorithm->AddObserver(vtkCommand::ErrorEvent, callback);
  const unsigned long warningTag = algorithm->AddObserver(vtkCommand::WarningEvent, callback);
  const int ok = algorithm->GetExecutive()->Update();
  algorithm->RemoveObserver(errorTag);
  algorithm->RemoveObserver(warningTag);
  return ok && !log.failed;
}

vtkSmartPointer<vtkPolyData> readMesh(const std::string& path)
{
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
  {
    std::cerr << "lps: error: '" << path << "' does not exist\n";
    return nullptr;
  }
  if (std::filesystem::is_directory(path, ec))
  {
    std::cerr << "lps: error: '" << path << "' is a directory, not a mesh file\n";
    return nullptr;
  }
  const std::string extension = lowerExtension(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (extension == ".off")
  {
    auto r = vtkSmartPointer<vtkOFFMeshReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (extension == ".ply")
  {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (extension == ".obj")
  {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (extension == ".stl")
  {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (extension == ".vtk")
  {
    auto r = vtkSmartPointer<vtkPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (extension == ".vtp")
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else
  {
    std::cerr << "lps: error: '" << path << "': unknown mesh format '" << extension
              << "'; use .off, .ply, .obj, .stl, .vtk or .vtp\n";
    return nullptr;
  }
  if (!updateReportingErrors(reader))
  {
    std::cerr << "lps: error: cannot read '" << path << "'\n";
    return nullptr;
  }
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!mesh)
  {
    std::cerr << "lps: error: '" << path << "' does not hold polygonal data\n";
    return nullptr;
  }
  if (mesh->GetNumberOfPoints() == 0)
  {
    std::cerr << "lps: error: '" << path << "' holds no points (empty or unreadable mesh)\n";
    return nullptr;
  }
  vtkSmartPointer<vtkPolyData> copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(mesh);
  return copy;
}

bool writePolyData(vtkPolyData* mesh, const std::string& path)
{
  std::string error;
  switch (writeVTPFast(mesh, path, error))
  {
    case FastWrite::Written:
      return true;
    case FastWrite::Failed:
      std::cerr << "lps: error: cannot write '" << path << "': " << error << "\n";
      return false;
    case FastWrite::Unsupported:
      break; // e.g. a string array: VTK's own writer below
  }
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  writer->SetFileName(path.c_str());
  writer->SetInputData(mesh);
  // Appended data, base64-encoded, LZ4-compressed. Raw appended data (ParaView's usual layout) does not read back
  // in this ParaView 5.11 (Debian's expat); zlib took 14.6 s for a 1M-vertex, 30-level signature where LZ4 takes
  // 2.7 s (file 332 vs 389 MB).
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOn();
  writer->SetCompressorTypeToLZ4();
  if (!writer->Write() || writer->GetErrorCode() != 0)
  {
    std::cerr << "lps: error: cannot write '" << path << "'\n";
    return false;
  }
  return true;
}

} // namespace cli
} // namespace lps
