#include "lpsVTKMeshConversion.h"

#include "LargePageAllocator.h"
#include "PolygonTriangulation.h"
#include "WorkerPool.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDataArrayRange.h>
#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkVersionMacros.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <limits>

namespace lps
{
namespace adapters
{
namespace
{
/// Double coordinates: copied as they are (Points is row-major x y z, as a vtkDoubleArray's tuples), on the SMP
/// threads (the copy's cost is the first touch of its pages). False for other point types.
bool copyDoublePositions(vtkPolyData* input, Points& positions)
{
  vtkDoubleArray* coordinates = vtkDoubleArray::FastDownCast(input->GetPoints()->GetData());
  if (!coordinates || coordinates->GetNumberOfComponents() != 3)
  {
    return false;
  }
  static_assert(Points::IsRowMajor, "positions are copied tuple by tuple");
  const double* from = coordinates->GetPointer(0);
  double* to = positions.data();
  smpParallelFor()(static_cast<std::size_t>(positions.rows()),
    [&](std::size_t begin, std::size_t end) { std::copy(from + 3 * begin, from + 3 * end, to + 3 * begin); });
  return true;
}

/// Triangles alone (no larger polygon, no strip): their corners copied on the SMP threads. False when the mesh has
/// other cells or a corner outside [0, n), which the general path handles and reports.
bool copyTriangles(vtkPolyData* input, vtkIdType n, TriangleMeshView& mesh)
{
  vtkCellArray* polys = input->GetPolys();
  vtkCellArray* strips = input->GetStrips();
  if (!polys || polys->GetNumberOfCells() == 0 || (strips && strips->GetNumberOfCells() > 0) ||
    polys->IsHomogeneous() != 3)
  {
    return false;
  }
  const vtkIdType count = polys->GetNumberOfCells();
  mesh.triangles.resize(count, 3);
  std::int32_t* to = mesh.triangles.data();
  std::atomic<bool> outside{ false };
  auto copy = [&](const auto* ids) {
    smpParallelFor()(static_cast<std::size_t>(count), [&](std::size_t begin, std::size_t end) {
      bool bad = false;
      for (std::size_t k = 3 * begin; k < 3 * end; ++k)
      {
        bad = bad || ids[k] < 0 || ids[k] >= n;
        to[k] = static_cast<std::int32_t>(ids[k]);
      }
      if (bad)
      {
        outside = true;
      }
    });
  };
  if (polys->IsStorage64Bit())
  {
    copy(polys->GetConnectivityArray64()->GetPointer(0));
  }
  else
  {
    copy(polys->GetConnectivityArray32()->GetPointer(0));
  }
  return !outside;
}
} // namespace

TriangleMeshView toTriangleMesh(vtkPolyData* input)
{
  TriangleMeshView mesh;
  const vtkIdType n = input->GetNumberOfPoints();
  if (n > std::numeric_limits<std::int32_t>::max())
  {
    throw std::invalid_argument("the mesh has more than 2^31-1 points");
  }
  mesh.positions.resize(n, 3);
  if (n > 0 && !copyDoublePositions(input, mesh.positions))
  {
    const auto range = vtk::DataArrayTupleRange<3>(input->GetPoints()->GetData());
    vtkIdType i = 0;
    for (const auto tuple : range)
    {
      mesh.positions(i, 0) = tuple[0];
      mesh.positions(i, 1) = tuple[1];
      mesh.positions(i, 2) = tuple[2];
      ++i;
    }
  }

  mesh.skippedLinesAndVertices = input->GetNumberOfLines() + input->GetNumberOfVerts();
  if (copyTriangles(input, n, mesh))
  {
    return mesh;
  }
  std::vector<std::int64_t> offsets{ 0 };
  std::vector<std::int64_t> connectivity;
  vtkCellArray* polys = input->GetPolys();
  if (polys && polys->GetNumberOfCells() > 0)
  {
    offsets.reserve(polys->GetNumberOfCells() + 1);
    connectivity.reserve(polys->GetNumberOfConnectivityIds());
    auto it = vtkSmartPointer<vtkCellArrayIterator>::Take(polys->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType size;
      const vtkIdType* ids;
      it->GetCurrentCell(size, ids);
      mesh.triangulatedPolygons += size > 3;
      connectivity.insert(connectivity.end(), ids, ids + size);
      offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    }
  }
  vtkCellArray* strips = input->GetStrips();
  if (strips && strips->GetNumberOfCells() > 0)
  {
    auto it = vtkSmartPointer<vtkCellArrayIterator>::Take(strips->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType size;
      const vtkIdType* ids;
      it->GetCurrentCell(size, ids);
      ++mesh.triangulatedPolygons;
      for (vtkIdType k = 0; k + 2 < size; ++k)
      {
        connectivity.insert(connectivity.end(), { ids[k], ids[k + 1], ids[k + 2] });
        offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
      }
    }
  }
  for (const std::int64_t id : connectivity)
  {
    if (id < 0 || id >= n)
    {
      throw std::invalid_argument(
        "a cell refers to point " + std::to_string(id) + ", outside [0, " + std::to_string(n) + ")");
    }
  }
  mesh.triangles = fanTriangulate(offsets, connectivity);
  return mesh;
}

NonFinitePoints nonFinitePoints(const Points& positions)
{
  NonFinitePoints bad;
  for (Eigen::Index i = 0; i < positions.rows(); ++i)
  {
    if (!positions.row(i).allFinite())
    {
      bad.first = bad.count++ == 0 ? i : bad.first;
    }
  }
  return bad;
}

std::string nonFiniteMessage(const NonFinitePoints& bad)
{
  return "The mesh has NaN or infinite point coordinates at point " + std::to_string(bad.first) + " (" +
    std::to_string(bad.count) + (bad.count == 1 ? " point" : " points") + " in all)";
}

SurfaceInput readSurface(vtkAlgorithm* filter, vtkPolyData* input, const char* result, TriangleMeshView& mesh)
{
  if (input->GetNumberOfPoints() == 0 || input->GetNumberOfCells() == 0)
  {
    vtkWarningWithObjectMacro(filter,
      "The input has " << input->GetNumberOfPoints() << " points and " << input->GetNumberOfCells() << " cells; "
                       << result << " needs a triangle mesh. The output is empty.");
    return SurfaceInput::Empty;
  }
  try
  {
    mesh = toTriangleMesh(input);
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(filter, "Cannot read the input mesh: " << e.what());
    return SurfaceInput::Invalid;
  }
  if (mesh.skippedLinesAndVertices > 0)
  {
    vtkWarningWithObjectMacro(filter,
      "Ignoring " << mesh.skippedLinesAndVertices << " line and vertex cells: " << result
                  << " uses the surface's triangles only.");
  }
  if (mesh.triangles.rows() == 0)
  {
    vtkWarningWithObjectMacro(filter, "The input has no polygons or triangle strips; the output is empty.");
    return SurfaceInput::Empty;
  }
  // One NaN or Inf position poisons σ, G, the bounding box or the mass matrix: refused for every filter alike.
  const NonFinitePoints bad = nonFinitePoints(mesh.positions);
  if (bad.count > 0)
  {
    vtkErrorWithObjectMacro(filter, << nonFiniteMessage(bad) << "; " << result
                                    << " needs finite positions: remove or fix those points first.");
    return SurfaceInput::Invalid;
  }
  return SurfaceInput::Ready;
}

bool isPointArrayOf(vtkAlgorithm* filter, vtkDataArray* array, vtkDataSet* input)
{
  if (array->GetNumberOfTuples() == input->GetNumberOfPoints())
  {
    return true;
  }
  vtkErrorWithObjectMacro(filter,
    "The array '" << (array->GetName() ? array->GetName() : "") << "' has " << array->GetNumberOfTuples()
                  << " tuples for " << input->GetNumberOfPoints() << " points; choose a point array.");
  return false;
}

namespace
{
/// The last change to a cell array: vtkCellArray's own MTime misses edits made through its offsets or
/// connectivity arrays.
vtkMTimeType cellsMTime(vtkCellArray* cells)
{
  if (!cells)
  {
    return 0;
  }
  return std::max(
    { cells->GetMTime(), cells->GetOffsetsArray()->GetMTime(), cells->GetConnectivityArray()->GetMTime() });
}
} // namespace

GeometryKey::GeometryKey(vtkPolyData* input)
  : points(input->GetPoints() ? input->GetPoints()->GetMTime() : 0)
  , polys(cellsMTime(input->GetPolys()))
  , strips(cellsMTime(input->GetStrips()))
  , pointCount(input->GetNumberOfPoints())
  , polyCount(input->GetNumberOfPolys())
  , stripCount(input->GetNumberOfStrips())
{
}

ParallelFor smpParallelFor()
{
  return [](std::size_t n, const RangeBody& body) {
#if VTK_VERSION_NUMBER < VTK_VERSION_CHECK(9, 3, 0)
    // VTK 9.2's STDThread backend starts and joins its threads in every For; the robust signature runs hundreds of
    // millisecond loops, and a pool took its 100k-vertex signature stage from 0.30–0.41 s to 0.24–0.36 s
    // (Documentation/robustness.md, "Speed"). Same chunks and the same serial fallback inside a parallel scope, so
    // results do not change.
    if (std::strcmp(vtkSMPTools::GetBackend(), "STDThread") == 0 &&
      !(vtkSMPTools::IsParallelScope() && !vtkSMPTools::GetNestedParallelism()))
    {
      sharedWorkerPool(vtkSMPTools::GetEstimatedNumberOfThreads())->run(n, body);
      return;
    }
#endif
    vtkSMPTools::For(0, static_cast<vtkIdType>(n), [&body](vtkIdType begin, vtkIdType end) {
      body(static_cast<std::size_t>(begin), static_cast<std::size_t>(end));
    });
  };
}

ProgressCallback progressReporter(vtkAlgorithm* algorithm, double start, double end)
{
  return [algorithm, start, end](double fraction) {
    algorithm->UpdateProgress(start + (end - start) * fraction);
    return !algorithm->GetAbortExecute();
  };
}

namespace
{
/// An array whose storage comes from LargePageAllocator (malloc memory: VTK frees it with free()).
template<typename ArrayType>
vtkSmartPointer<ArrayType> newLargeArray(const char* name, int components, vtkIdType tuples)
{
  using Value = typename ArrayType::ValueType;
  auto array = vtkSmartPointer<ArrayType>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  const vtkIdType values = tuples * components;
  Value* storage = LargePageAllocator<Value>().allocate(static_cast<std::size_t>(values));
  array->SetArray(storage, values, /*save=*/0, ArrayType::VTK_DATA_ARRAY_FREE);
  return array;
}
} // namespace

vtkSmartPointer<vtkDoubleArray> newLargeDoubleArray(const char* name, int components, vtkIdType tuples)
{
  return newLargeArray<vtkDoubleArray>(name, components, tuples);
}

vtkSmartPointer<vtkFloatArray> newLargeFloatArray(const char* name, int components, vtkIdType tuples)
{
  return newLargeArray<vtkFloatArray>(name, components, tuples);
}

vtkSmartPointer<vtkDoubleArray> newDoubleArray(const char* name, const double* values, vtkIdType count)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(count);
  std::copy(values, values + count, array->GetPointer(0));
  return array;
}

std::optional<double> fieldRecord(vtkFieldData* field, const char* name)
{
  vtkDataArray* record = field ? field->GetArray(name) : nullptr;
  if (!record || record->GetNumberOfTuples() < 1)
  {
    return std::nullopt;
  }
  return record->GetTuple1(0);
}

void removeFieldRecords(vtkFieldData* field, const std::string& prefix)
{
  for (int i = field ? field->GetNumberOfArrays() - 1 : -1; i >= 0; --i)
  {
    const char* name = field->GetAbstractArray(i)->GetName();
    if (name && std::string(name).rfind(prefix, 0) == 0)
    {
      field->RemoveArray(i);
    }
  }
}

const double* contiguousDoubles(vtkDataArray* array, std::vector<double>& copy)
{
  if (auto* doubles = vtkDoubleArray::SafeDownCast(array))
  {
    return doubles->GetPointer(0);
  }
  const auto values = vtk::DataArrayValueRange(array);
  copy.assign(values.begin(), values.end());
  return copy.data();
}

} // namespace adapters
} // namespace lps
