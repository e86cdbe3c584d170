#include "lpsMeshIO.h"

#include "lpsArguments.h"
#include "lpsMessages.h"
#include "lpsOutputPaths.h"
#include "lpsProgress.h"
#include "lpsVTPWriter.h"
#include "vtkFastXMLPolyDataWriter.h"

#include "vtkMeshFileReader.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkFloatArray.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLWriter.h>
#include <vtkWriter.h>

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
  std::cerr << "lps: " << (error ? "error: " : "warning: ") << shortMessage(static_cast<const char*>(callData)) << "\n";
}

/// .vtk (legacy binary, every array), .ply, .stl, .obj (geometry only; the caller says so).
bool writeMeshByExtension(vtkPolyData* mesh, const std::string& path, const std::string& extension)
{
  vtkSmartPointer<vtkWriter> writer;
  if (extension == ".vtk")
  {
    auto legacy = vtkSmartPointer<vtkPolyDataWriter>::New();
    legacy->SetFileTypeToBinary();
    legacy->SetFileName(path.c_str());
    writer = legacy;
  }
  else if (extension == ".ply")
  {
    auto ply = vtkSmartPointer<vtkPLYWriter>::New();
    ply->SetFileTypeToBinary();
    ply->SetFileName(path.c_str());
    writer = ply;
  }
  else if (extension == ".stl")
  {
    auto stl = vtkSmartPointer<vtkSTLWriter>::New();
    stl->SetFileTypeToBinary();
    stl->SetFileName(path.c_str());
    writer = stl;
  }
  else if (extension == ".obj")
  {
    auto obj = vtkSmartPointer<vtkOBJWriter>::New();
    obj->SetFileName(path.c_str());
    writer = obj;
  }
  else
  {
    std::cerr << "lps: error: cannot write '" << path << "': unknown extension '" << extension
              << "'; use .vtp, .vtk, .ply, .stl or .obj\n";
    return false;
  }
  writer->SetInputData(mesh);
  if (!writer->Write() || writer->GetErrorCode() != 0)
  {
    std::cerr << "lps: error: cannot write '" << path << "'\n";
    return false;
  }
  return true;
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
  int ok = 0;
  {
    ProgressDisplay progress(algorithm, workLabel(algorithm));
    ok = algorithm->GetExecutive()->Update();
  }
  algorithm->RemoveObserver(errorTag);
  algorithm->RemoveObserver(warningTag);
  return ok && !log.failed;
}

bool updateToNonEmptyOutput(vtkPolyDataAlgorithm* algorithm, const std::string& what)
{
  if (!updateReportingErrors(algorithm) || algorithm->GetOutput()->GetNumberOfPoints() == 0)
  {
    std::cerr << "lps: error: " << what << " failed\n";
    return false;
  }
  return true;
}

vtkSmartPointer<vtkPolyData> readMesh(const std::string& path)
{
  // The reader says itself when the file is missing, a folder or of an unknown format, and checks PLY and STL
  // files before VTK's readers (which crash on a truncated PLY): every problem is one error of its own.
  auto reader = vtkSmartPointer<vtkMeshFileReader>::New();
  reader->SetFileName(path.c_str());
  if (!updateReportingErrors(reader))
  {
    return nullptr;
  }
  vtkPolyData* mesh = reader->GetOutput();
  if (mesh->GetNumberOfPoints() == 0)
  {
    std::cerr << "lps: error: '" << path << "' holds no points (empty or unreadable mesh)\n";
    return nullptr;
  }
  vtkSmartPointer<vtkPolyData> copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(mesh);
  return copy;
}

bool writtenInSinglePrecision(const char* arrayName)
{
  return vtkFastXMLPolyDataWriter::IsDescriptorArray(arrayName);
}

bool writePolyData(vtkPolyData* mesh, const std::string& path, const std::string& format)
{
  const std::string extension = format.empty() ? lowerExtension(path) : format;
  if (extension != ".vtp")
  {
    return writeMeshByExtension(
      extension == ".vtk" && singlePrecisionOutput() ? lps::adapters::withFloatDescriptors(mesh).GetPointer() : mesh,
      path, extension);
  }
  auto writer = vtkSmartPointer<vtkFastXMLPolyDataWriter>::New();
  writer->SetFileName(path.c_str());
  writer->SetInputData(mesh);
  writer->SetSinglePrecisionDescriptors(singlePrecisionOutput());
  // The writer's error ("Cannot write 'PATH': why.") in the CLI's words.
  std::string why;
  auto catcher = vtkSmartPointer<vtkCallbackCommand>::New();
  catcher->SetClientData(&why);
  catcher->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
    const std::string message = shortMessage(static_cast<const char*>(callData));
    const std::size_t colon = message.find("': ");
    *static_cast<std::string*>(clientData) = colon == std::string::npos ? message : message.substr(colon + 3);
  });
  writer->AddObserver(vtkCommand::ErrorEvent, catcher);
  if (!writer->Write() || writer->GetErrorCode() != 0)
  {
    std::cerr << "lps: error: cannot write '" << path << "'" << (why.empty() ? "" : ": " + why) << "\n";
    return false;
  }
  return true;
}

} // namespace cli
} // namespace lps
