// Conversions between vtkPolyData and the core's plain mesh types, shared by the module's filters.
#pragma once

#include "Types.h"

#include <string>

class vtkPolyData;

namespace lps
{
namespace vtk
{

/// The triangle mesh of a vtkPolyData: polygons fan-triangulated, strips split, lines and vertices skipped.
struct TriangleMeshView
{
  Points positions;
  Triangles triangles;
  std::int64_t skippedLinesAndVertices = 0; ///< cells of the line and vertex arrays, ignored
  std::int64_t triangulatedPolygons = 0;    ///< polygons with > 3 corners and strips, split into triangles
};

/// Converts; throws std::invalid_argument when the mesh cannot be represented (e.g. more than 2^31-1 points).
TriangleMeshView toTriangleMesh(vtkPolyData* input);

/// A ParallelFor that runs its ranges through vtkSMPTools (the backend VTK was told to use).
ParallelFor smpParallelFor();

} // namespace vtk
} // namespace lps
