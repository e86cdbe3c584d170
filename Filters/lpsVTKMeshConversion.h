// Conversions between vtkPolyData and the core's plain mesh types, shared by the module's filters.
#pragma once

#include "Types.h"

#include <vtkType.h>

#include <optional>
#include <string>

class vtkAlgorithm;
class vtkDataArray;
class vtkDataSet;
class vtkDoubleArray;
class vtkFieldData;
class vtkFloatArray;
class vtkPolyData;
template<class T>
class vtkSmartPointer;

namespace lps
{
namespace adapters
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

/// Where a mesh's positions are not finite: the first such point (−1: none) and how many there are.
struct NonFinitePoints
{
  Eigen::Index first = -1;
  Eigen::Index count = 0;
};
NonFinitePoints nonFinitePoints(const Points& positions);

/// "The mesh has NaN or infinite point coordinates at point F (N points in all)": the error text of both the serial
/// and the distributed reading.
std::string nonFiniteMessage(const NonFinitePoints& bad);

enum class SurfaceInput
{
  Ready,  ///< mesh holds the triangles
  Empty,  ///< no points, no cells or no polygons: warned; the filter leaves its output empty and succeeds
  Invalid ///< the mesh cannot be converted or has NaN/Inf coordinates: reported as an error; the filter fails
};

/// The first steps the module's surface filters share: the checks above, through filter's warning and error
/// events, and a warning for ignored lines and vertices. `result` names the output in messages ("the signature").
SurfaceInput readSurface(vtkAlgorithm* filter, vtkPolyData* input, const char* result, TriangleMeshView& mesh);

/// What RequestData returns when readSurface did not give Ready: 1 (success, empty output) for Empty, 0 for Invalid.
inline int requestResultOf(SurfaceInput state)
{
  return state == SurfaceInput::Empty ? 1 : 0;
}

/// True when array holds one tuple per point of input; otherwise reports "The array '<name>' has N tuples for M
/// points; choose a point array." through filter's error event and returns false.
bool isPointArrayOf(vtkAlgorithm* filter, vtkDataArray* array, vtkDataSet* input);

/// The geometry of a vtkPolyData as the operators built on it see it: the modification times and sizes of its
/// points, polygons and strips. Operators kept between runs (G, eigenpairs) are reused while it compares equal;
/// MTimes are unique across objects, so another mesh never matches.
struct GeometryKey
{
  vtkMTimeType points = 0, polys = 0, strips = 0;
  vtkIdType pointCount = -1, polyCount = -1, stripCount = -1;

  GeometryKey() = default; ///< matches no mesh's key
  explicit GeometryKey(vtkPolyData* input);
  bool operator==(const GeometryKey& o) const
  {
    return points == o.points && polys == o.polys && strips == o.strips && pointCount == o.pointCount &&
      polyCount == o.polyCount && stripCount == o.stripCount;
  }
};

/// A ParallelFor that runs its ranges through vtkSMPTools (the backend VTK was told to use).
ParallelFor smpParallelFor();

/// A core ProgressCallback for an algorithm: the core's fraction f in [0, 1] becomes the algorithm's progress
/// start + (end − start)·f, and the core is asked to stop when the algorithm's execution is aborted.
ProgressCallback progressReporter(vtkAlgorithm* algorithm, double start = 0.0, double end = 1.0);

/// A double array of tuples × components whose storage is advised as huge pages (see LargePageAllocator.h):
/// at a million vertices a 30-level signature is 240 MB, and 4 KiB page faults would cost about 0.4 s.
vtkSmartPointer<vtkDoubleArray> newLargeDoubleArray(const char* name, int components, vtkIdType tuples);

/// The same in single precision, for descriptors whose accuracy is far below a float's (the robust context).
vtkSmartPointer<vtkFloatArray> newLargeFloatArray(const char* name, int components, vtkIdType tuples);

/// A one-component double array named `name` holding values[0 .. count).
vtkSmartPointer<vtkDoubleArray> newDoubleArray(const char* name, const double* values, vtkIdType count);

/// The first value of the field data record `name` (LPSRobust, ContextScales, ...); none when the field data has no
/// such array or it is empty.
std::optional<double> fieldRecord(vtkFieldData* field, const char* name);

/// Removes the field data arrays whose names start with `prefix` ("LPS", "Context"): the records of an earlier run
/// that a filter's new output must not carry, as they would describe arrays it replaced.
void removeFieldRecords(vtkFieldData* field, const std::string& prefix);

/// The array's values as contiguous doubles: the array's own memory when it is a vtkDoubleArray, else a copy in
/// `copy`.
const double* contiguousDoubles(vtkDataArray* array, std::vector<double>& copy);

} // namespace adapters
} // namespace lps
