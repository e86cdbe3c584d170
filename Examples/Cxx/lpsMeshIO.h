// Mesh files in and out for the command-line tool: OFF, PLY, OBJ, STL, VTK and VTP.
#pragma once

#include <vtkSmartPointer.h>

#include <string>

class vtkAlgorithm;
class vtkPolyData;

namespace lps
{
namespace cli
{

/// Runs algorithm->Update(); VTK errors it raises are printed to stderr as "lps: <message>" and make it fail.
bool updateReportingErrors(vtkAlgorithm* algorithm);

/// Reads a surface mesh, choosing the reader by extension; nullptr (message on stderr) on failure.
vtkSmartPointer<vtkPolyData> readMesh(const std::string& path);

/// Writes .vtp in a layout this ParaView reads back (binary inline, base64, zlib); false on failure.
bool writePolyData(vtkPolyData* mesh, const std::string& path);

} // namespace cli
} // namespace lps
