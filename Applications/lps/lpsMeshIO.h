// Mesh files in and out for the command-line tool: OFF, PLY, OBJ, STL, VTK and VTP.
#pragma once

#include <vtkSmartPointer.h>

#include <string>

class vtkAlgorithm;
class vtkPolyData;
class vtkPolyDataAlgorithm;

namespace lps
{
namespace cli
{

/// Runs algorithm->Update(); VTK errors it raises are printed to stderr as "lps: <message>" and make it fail.
bool updateReportingErrors(vtkAlgorithm* algorithm);

/// updateReportingErrors, then the output must have points; otherwise "lps: error: <what> failed" on stderr.
bool updateToNonEmptyOutput(vtkPolyDataAlgorithm* algorithm, const std::string& what);

/// Reads a surface mesh, choosing the reader by extension; nullptr (message on stderr) on failure.
vtkSmartPointer<vtkPolyData> readMesh(const std::string& path);

/// Is this array one of the descriptors that --precision single (singlePrecisionOutput(), the default) writes as
/// Float32: LPS, LPSDelta, ContextLPS, HKS, WKS and their contexts? The rest is written as it is.
bool writtenInSinglePrecision(const char* arrayName);

/// Writes the mesh in the format of `format` (".vtp", ".vtk", ".ply", ".stl", ".obj"), by default path's
/// extension. .vtp: inline base64 data, a layout ParaView 5.11 reads under every libexpat; .vtk: legacy binary;
/// .ply, .stl, .obj: the geometry only. False (message on stderr) on failure or an unknown format.
bool writePolyData(vtkPolyData* mesh, const std::string& path, const std::string& format = "");

} // namespace cli
} // namespace lps
