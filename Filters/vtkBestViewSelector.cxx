#include "vtkBestViewSelector.h"

#include "BoxUnion.h"
#include "IdBufferVisibility.h"
#include "RayVisibility.h"
#include "SeedViews.h"
#include "ViewSphere.h"
#include "lpsDistributedSurface.h"
#include "lpsDistributedVisibility.h"
#include "lpsVTKMeshConversion.h"

#include <vtkActor.h>
#include <vtkAutoInit.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMatrix4x4.h>
#include <vtkMultiProcessController.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <numeric>
#include <string>
#include <unordered_map>
#include <vector>

// The render window below comes from the object factory of RenderingOpenGL2: registering it here makes the
// filter work in every program that loads the library (the CLI, Python's `import lps`, the ParaView plugin).
VTK_MODULE_INIT(vtkRenderingOpenGL2);

vtkStandardNewMacro(vtkBestViewSelector);
vtkCxxSetObjectMacro(vtkBestViewSelector, Controller, vtkMultiProcessController);

namespace
{
/// The view search's options as the filter's properties set them, for the serial and the distributed run (the
/// seed views are each run's own).
lps::ViewSearchOptions searchOptionsOf(vtkBestViewSelector* filter)
{
  lps::ViewSearchOptions options;
  options.candidates = filter->GetNumberOfCandidateViews();
  options.exhaustive = filter->GetExhaustive();
  options.toleranceDegrees = filter->GetSearchTolerance();
  return options;
}

/// lps::heavyVertexSeeds on a mesh spread over processes: the heavy vertices are the whole mesh's; each process casts
/// every ray against its own triangles (local holds those at its owned vertices, so every triangle is on some
/// process) and a ray is blocked when it is blocked on any process, which is the serial test on the union.
std::vector<Eigen::Vector3d> distributedHeavyVertexSeeds(const lps::adapters::DistributedSurface& surface,
  const lps::RayVisibility& rays, const lps::CameraModel& model, const std::vector<double>& ownedF,
  std::size_t heavyCount, std::size_t count, const lps::ParallelFor& parallel, vtkMultiProcessController* controller)
{
  if (count == 0)
  {
    return {};
  }
  const std::vector<lps::adapters::HeavyVertex> heavy = lps::adapters::heaviestVertices(surface, ownedF, heavyCount);
  std::unordered_map<std::int64_t, std::int32_t> localOf;
  for (std::size_t v = 0; v < surface.vertexCount(); ++v)
  {
    localOf.emplace(surface.globalIds()[v], static_cast<std::int32_t>(v));
  }
  std::vector<std::int32_t> skipped(heavy.size(), -1);    // the ray's own vertex, whose triangles do not block it
  std::vector<unsigned char> offSurface(heavy.size(), 0); // owned here and a corner of no triangle: never seen
  for (std::size_t h = 0; h < heavy.size(); ++h)
  {
    const auto found = localOf.find(heavy[h].id);
    skipped[h] = found == localOf.end() ? -1 : found->second;
    // The owner holds all of a vertex's triangles, so it alone knows that there are none.
    const bool ownedHere = skipped[h] >= 0 && static_cast<std::size_t>(skipped[h]) < surface.ownedCount();
    offSurface[h] = ownedHere && !rays.onSurface(skipped[h]) ? 1 : 0;
  }
  const std::vector<Eigen::Vector3d> dense = lps::icosahedronDirections(4);
  std::vector<unsigned char> blocked(dense.size() * heavy.size(), 0);
  parallel(dense.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t d = begin; d < end; ++d)
    {
      const Eigen::Vector3d eye = model.position(dense[d]);
      for (std::size_t h = 0; h < heavy.size(); ++h)
      {
        blocked[d * heavy.size() + h] = offSurface[h] || rays.occluded(eye, heavy[h].position, skipped[h]) ? 1 : 0;
      }
    }
  });
  lps::adapters::orOverProcesses(controller, blocked);
  std::vector<double> partial(dense.size(), 0.0);
  for (std::size_t d = 0; d < dense.size(); ++d)
  {
    for (std::size_t h = 0; h < heavy.size(); ++h)
    {
      partial[d] += blocked[d * heavy.size() + h] ? 0.0 : heavy[h].value;
    }
  }
  return lps::seedsFromWeights(dense, partial, count);
}

/// 24-bit colours: ids 1 .. 2^24-1 (0 is the background).
constexpr std::int64_t MaximumTriangles = (std::int64_t{ 1 } << 24) - 2;

/// VISIBILITY_AUTOMATIC ray-casts meshes up to this many vertices: there a view's ray cast costs at most about
/// 1 ms, a tenth of the ID buffer's frame under Xvfb and about a hardware GPU's frame with its 512² read-back (an
/// estimate: no GPU here), so the default is not the slower rule on either. Measured per view, through the filter,
/// under Xvfb: the ray cast 0.46 ms at 468 vertices, 0.53 ms at 792, 2.0 ms at 1,839, 85 ms at 37,706; the 512² ID
/// buffer 9, 9, 15 and 134 ms.
/// And it is where the ID buffer's silhouette misses cost the most: the view it chose scored below 0.99 of the
/// exact optimum (down to 0.918) on 7 of the 12 meshes of 162–792 vertices tried, on none of the 3 of 1,197–1,839.
constexpr vtkIdType AutomaticRayCastVertices = 1000;

/// The ID buffer: the triangles drawn once into an offscreen window with their index + 1 as a flat colour; one
/// window and GL context for all the views of a run.
class IdBufferRenderer
{
public:
  /// wholeMeshBox (lo x, y, z, hi x, y, z): when this process draws only its part of a mesh, the whole mesh's box.
  /// Its two corners are added as points of no triangle, so that VTK's shift and scale of the float coordinates it
  /// draws (VBO AUTO_SHIFT_SCALE, computed from the range of the points) are the serial run's: otherwise each
  /// process rounds its corners differently, and the same triangle gets other depths on two processes.
  IdBufferRenderer(const lps::adapters::TriangleMeshView& mesh, int size, const double* wholeMeshBox = nullptr)
    : Mesh(mesh)
    , Size(size)
  {
    // Vertices at exactly the same position (patch seams: the bundled teapot's lid has a pole of 16 copies, one
    // triangle each) count as one; otherwise only the copy whose triangle wins the tie at the pole's pixel is seen.
    const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
    std::vector<std::int32_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    const auto less = [&](std::int32_t a, std::int32_t b) {
      for (int k = 0; k < 3; ++k)
      {
        if (mesh.positions(a, k) != mesh.positions(b, k))
        {
          return mesh.positions(a, k) < mesh.positions(b, k);
        }
      }
      return a < b;
    };
    std::sort(order.begin(), order.end(), less);
    this->Canonical.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      const bool same = i > 0 && mesh.positions.row(order[i]) == mesh.positions.row(order[i - 1]);
      this->Canonical[static_cast<std::size_t>(order[i])] =
        same ? this->Canonical[static_cast<std::size_t>(order[i - 1])] : order[i];
    }
    this->Corners.resize(3 * static_cast<std::size_t>(mesh.triangles.rows()));
    for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        this->Corners[3 * static_cast<std::size_t>(t) + k] =
          this->Canonical[static_cast<std::size_t>(mesh.triangles(t, k))];
      }
    }

    auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
    coordinates->SetNumberOfComponents(3);
    coordinates->SetNumberOfTuples(mesh.positions.rows() + (wholeMeshBox ? 2 : 0));
    std::copy(mesh.positions.data(), mesh.positions.data() + mesh.positions.size(), coordinates->GetPointer(0));
    if (wholeMeshBox)
    {
      std::copy(wholeMeshBox, wholeMeshBox + 6, coordinates->GetPointer(3 * mesh.positions.rows()));
    }
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetData(coordinates);
    const vtkIdType f = mesh.triangles.rows();
    auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
    auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
    offsets->SetNumberOfValues(f + 1);
    connectivity->SetNumberOfValues(3 * f);
    auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colours->SetNumberOfComponents(3);
    colours->SetNumberOfTuples(f);
    for (vtkIdType t = 0; t <= f; ++t)
    {
      offsets->SetValue(t, 3 * t);
    }
    for (vtkIdType t = 0; t < f; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        connectivity->SetValue(3 * t + k, mesh.triangles(t, k));
      }
      const std::int64_t id = t + 1;
      colours->SetTypedTuple(t,
        std::vector<unsigned char>{ static_cast<unsigned char>(id & 0xff), static_cast<unsigned char>((id >> 8) & 0xff),
          static_cast<unsigned char>((id >> 16) & 0xff) }
          .data());
    }
    auto polys = vtkSmartPointer<vtkCellArray>::New();
    polys->SetData(offsets, connectivity);
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetPolys(polys);
    poly->GetCellData()->SetScalars(colours);

    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(poly);
    mapper->ScalarVisibilityOn();
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars(); // the bytes as they are, no lookup table
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    vtkProperty* property = actor->GetProperty();
    property->LightingOff(); // the fragment colour is then the cell colour, unshaded
    property->SetAmbient(1.0);
    property->SetDiffuse(0.0);
    property->SetSpecular(0.0);
    property->SetInterpolationToFlat();
    this->Renderer->AddActor(actor);
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    this->Renderer->SetUseFXAA(false);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0); // a pixel shows one triangle, never a blend of two ids
    this->Window->SetSize(size, size);
    this->Window->AddRenderer(this->Renderer);
    this->Pixels->SetNumberOfComponents(3);
  }

  /// False when this window cannot open (an X window without a display would abort the program).
  bool canRender(std::string& why) const
  {
    if (this->Window->IsA("vtkXOpenGLRenderWindow"))
    {
      const char* display = std::getenv("DISPLAY");
      if (!display || !*display)
      {
        why = "Rendering the views needs an X display (this VTK renders through GLX): run under `xvfb-run -a`, "
              "or set DISPLAY.";
        return false;
      }
    }
    return true;
  }

  /// Renders the view and sets visible[v] by the rule of Algorithms/IdBufferVisibility.h.
  void visibility(const lps::CameraModel& model, const Eigen::Vector3d& direction, std::vector<unsigned char>& visible,
    const lps::ParallelFor& parallel)
  {
    this->render(model, direction, nullptr);
    this->markVisible(visible, static_cast<std::size_t>(this->Mesh.positions.rows()), parallel);
  }

  /// The box of the triangles drawn (what ResetCameraClippingRange fits near and far to).
  std::array<double, 6> drawnBounds()
  {
    std::array<double, 6> bounds;
    this->Renderer->ComputeVisiblePropBounds(bounds.data());
    return bounds;
  }

  /// Renders the view into the ID buffer. clippingBounds: the box near and far are fitted to (the whole mesh's,
  /// when this process draws only its part), nullptr: the triangles drawn.
  void render(const lps::CameraModel& model, const Eigen::Vector3d& direction, const double* clippingBounds)
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    const Eigen::Vector3d eye = model.position(direction), up = model.up(direction);
    camera->SetFocalPoint(model.centre.data());
    camera->SetPosition(eye.data());
    camera->SetViewUp(up.data());
    camera->SetViewAngle(model.viewAngleDegrees);
    camera->SetParallelProjection(false);
    if (clippingBounds)
    {
      double bounds[6];
      std::copy(clippingBounds, clippingBounds + 6, bounds);
      this->Renderer->ResetCameraClippingRange(bounds);
    }
    else
    {
      this->Renderer->ResetCameraClippingRange(); // tight near/far: the most depth precision
    }
    this->Window->Render();
    this->Window->GetPixelData(0, 0, this->Size - 1, this->Size - 1, 0, this->Pixels);
    vtkMatrix4x4::DeepCopy(this->Projection, camera->GetCompositeProjectionTransformMatrix(1.0, -1.0, 1.0));
  }

  /// The depth buffer of the last render, row by row from the bottom, as the ID buffer.
  std::vector<float> depth()
  {
    std::vector<float> z(static_cast<std::size_t>(this->Size) * this->Size);
    this->Window->GetZbufferData(0, 0, this->Size - 1, this->Size - 1, z.data());
    return z;
  }

  /// Shows the background at the pixels marked in lost (won by another process's nearer triangle).
  void clearPixels(const std::vector<unsigned char>& lost)
  {
    unsigned char* rgb = this->Pixels->GetPointer(0);
    for (std::size_t p = 0; p < lost.size(); ++p)
    {
      if (lost[p])
      {
        std::fill(rgb + 3 * p, rgb + 3 * p + 3, 0);
      }
    }
  }

  /// visible[v] for the vertices v < count by the rule of Algorithms/IdBufferVisibility.h, from the last render (0
  /// beyond).
  void markVisible(std::vector<unsigned char>& visible, std::size_t count, const lps::ParallelFor& parallel)
  {
    visible = lps::idBufferVisibility(this->Pixels->GetPointer(0), this->Size, this->Projection, this->Mesh.positions,
      this->Corners, this->Canonical, count, parallel);
  }

private:
  const lps::adapters::TriangleMeshView& Mesh;
  int Size;
  std::vector<std::int32_t> Canonical; ///< per vertex: the lowest-sorted vertex at exactly its position
  std::vector<std::int32_t> Corners;   ///< per triangle: its 3 corners' canonical vertices
  vtkSmartPointer<vtkRenderer> Renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkRenderWindow> Window = vtkSmartPointer<vtkRenderWindow>::New();
  vtkSmartPointer<vtkUnsignedCharArray> Pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
  double Projection[16] = {}; ///< world → normalised device coordinates of the last render
};

vtkSmartPointer<vtkDoubleArray> newVectorArray(const char* name, const double* values, int components)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(1);
  array->SetTypedTuple(0, values);
  return array;
}

/// Output port 0: the input, Visible and ViewFunction (one value per point of output), the best view's field data
/// (BestViewVisibility: the VisibilityType of the rule used).
void writeMeshOutput(vtkPolyData* input, vtkPolyData* output, const std::vector<unsigned char>& visible,
  const std::vector<double>& f, const lps::CameraModel& model, const lps::ViewSearchResult& result, int visibilityRule)
{
  const vtkIdType n = input->GetNumberOfPoints();
  output->ShallowCopy(input);
  auto visibleArray = vtkSmartPointer<vtkUnsignedCharArray>::New();
  visibleArray->SetName("Visible");
  visibleArray->SetNumberOfTuples(n);
  std::copy(visible.begin(), visible.begin() + n, visibleArray->GetPointer(0));
  output->GetPointData()->AddArray(visibleArray);
  output->GetPointData()->AddArray(lps::adapters::newDoubleArray("ViewFunction", f.data(), n));
  // Field data: a copy, so that the input's field data stays as it was.
  auto fieldData = vtkSmartPointer<vtkFieldData>::New();
  fieldData->ShallowCopy(input->GetFieldData());
  const Eigen::Vector3d position = model.position(result.bestDirection), up = model.up(result.bestDirection);
  fieldData->AddArray(newVectorArray("BestViewPosition", position.data(), 3));
  fieldData->AddArray(newVectorArray("BestViewFocalPoint", model.centre.data(), 3));
  fieldData->AddArray(newVectorArray("BestViewUp", up.data(), 3));
  fieldData->AddArray(newVectorArray("BestViewAngle", &model.viewAngleDegrees, 1));
  fieldData->AddArray(newVectorArray("BestViewScore", &result.bestScore, 1));
  const double evaluated = static_cast<double>(result.views.size());
  fieldData->AddArray(newVectorArray("ViewsEvaluated", &evaluated, 1));
  const double rule = visibilityRule;
  fieldData->AddArray(newVectorArray("BestViewVisibility", &rule, 1));
  output->SetFieldData(fieldData);
}

/// Output port 1: every evaluated viewpoint with its score.
void writeViewsOutput(vtkPolyData* viewsOut, const lps::CameraModel& model, const lps::ViewSearchResult& result)
{
  auto viewPoints = vtkSmartPointer<vtkPoints>::New();
  viewPoints->SetDataTypeToDouble();
  auto scores = vtkSmartPointer<vtkDoubleArray>::New();
  scores->SetName("ViewScore");
  auto candidate = vtkSmartPointer<vtkUnsignedCharArray>::New();
  candidate->SetName("Candidate");
  auto vertices = vtkSmartPointer<vtkCellArray>::New();
  for (const lps::EvaluatedView& view : result.views)
  {
    const vtkIdType id = viewPoints->InsertNextPoint(model.position(view.direction).data());
    vertices->InsertNextCell(1, &id);
    scores->InsertNextValue(view.score);
    candidate->InsertNextValue(view.candidate ? 1 : 0);
  }
  viewsOut->SetPoints(viewPoints);
  viewsOut->SetVerts(vertices);
  viewsOut->GetPointData()->AddArray(scores);
  viewsOut->GetPointData()->AddArray(candidate);
  viewsOut->GetPointData()->SetActiveScalars("ViewScore");
}
} // namespace

vtkBestViewSelector::vtkBestViewSelector()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "LPS");
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkBestViewSelector::~vtkBestViewSelector()
{
  this->SetController(nullptr);
}

vtkIdType vtkBestViewSelector::RayCastVertexLimit()
{
  return AutomaticRayCastVertices;
}

int vtkBestViewSelector::ResolveVisibility(int visibility, vtkIdType vertices)
{
  if (visibility == VISIBILITY_ID_BUFFER || visibility == VISIBILITY_RAY_CAST)
  {
    return visibility;
  }
  return vertices <= AutomaticRayCastVertices ? VISIBILITY_RAY_CAST : VISIBILITY_ID_BUFFER;
}

bool vtkBestViewSelector::ReadPointFunction(vtkPolyData* input, vtkInformationVector** inputVector,
  std::vector<double>& f, std::vector<double>& copy, const double*& signature, int& levels)
{
  const vtkIdType n = input->GetNumberOfPoints();
  f.clear();
  signature = nullptr;
  levels = 0;
  if (this->ViewFunction == VIEW_FUNCTION_ARRAY)
  {
    vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector);
    if (!array)
    {
      vtkErrorMacro("ViewFunction is Array but no point array is chosen: choose one with SetInputArrayToProcess "
                    "(e.g. HKS or a curvature).");
      return false;
    }
    if (!lps::adapters::isPointArrayOf(this, array, input))
    {
      return false;
    }
    if (this->ArrayComponent < 0 || this->ArrayComponent >= array->GetNumberOfComponents())
    {
      vtkErrorMacro("ArrayComponent is " << this->ArrayComponent << " but '"
                                         << (array->GetName() ? array->GetName() : "") << "' has "
                                         << array->GetNumberOfComponents() << " components; set it to 0.."
                                         << array->GetNumberOfComponents() - 1 << ".");
      return false;
    }
    f.resize(static_cast<std::size_t>(n));
    for (vtkIdType v = 0; v < n; ++v)
    {
      f[static_cast<std::size_t>(v)] = array->GetComponent(v, this->ArrayComponent);
    }
    return true;
  }
  vtkDataArray* lpsArray = input->GetPointData()->GetArray("LPS");
  if (!lpsArray)
  {
    vtkErrorMacro("The input has no point array LPS: apply Laplacian Pyramid Signature first, or set "
                  "ViewFunction to Array and choose a point array.");
    return false;
  }
  if (lpsArray->GetNumberOfTuples() != n)
  {
    vtkErrorMacro("The array LPS has " << lpsArray->GetNumberOfTuples() << " tuples for " << n
                                       << " points; recompute the signature on this mesh.");
    return false;
  }
  const int columns = lpsArray->GetNumberOfComponents();
  const double* values = lps::adapters::contiguousDoubles(lpsArray, copy);
  if (this->ViewFunction == VIEW_FUNCTION_LEVEL)
  {
    if (this->Level < 1 || this->Level > columns)
    {
      vtkErrorMacro(
        "Level is " << this->Level << " but LPS has " << columns << " levels; set it to 1.." << columns << ".");
      return false;
    }
    f.resize(static_cast<std::size_t>(n));
    for (vtkIdType v = 0; v < n; ++v)
    {
      f[static_cast<std::size_t>(v)] = values[v * columns + this->Level - 1];
    }
    return true;
  }
  signature = values;
  levels = columns;
  return true;
}

int vtkBestViewSelector::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* viewsOut = vtkPolyData::GetData(outputVector, 1);
  this->ViewsEvaluated = 0;
  this->SearchSeconds = 0.0;
  this->VisibilityUsed = 0;
  if (!input || !output || !viewsOut)
  {
    vtkErrorMacro("Input or output is not a vtkPolyData.");
    return 0;
  }
  const lps::adapters::Distribution distribution = lps::adapters::distributionOf(this->Controller, input);
  if (distribution == lps::adapters::Distribution::Idle)
  {
    output->ShallowCopy(input);
    return 1;
  }
  if (this->ImageSize < 16 || this->ImageSize > 4096)
  {
    vtkErrorMacro("ImageSize is " << this->ImageSize << "; set it to 16..4096 pixels (default 512).");
    return 0;
  }
  if (!(this->ViewAngle > 0.0 && this->ViewAngle < 180.0))
  {
    vtkErrorMacro("ViewAngle is " << this->ViewAngle << "; set it in (0, 180) degrees (default 30).");
    return 0;
  }
  if (this->NumberOfCandidateViews < 1 || this->NumberOfCandidateViews > 100000)
  {
    vtkErrorMacro(
      "NumberOfCandidateViews is " << this->NumberOfCandidateViews << "; set it to 1..100000 (default 42).");
    return 0;
  }
  if (this->NumberOfSeedViews < 0 || this->NumberOfSeedViews > 20)
  {
    vtkErrorMacro("NumberOfSeedViews is " << this->NumberOfSeedViews << "; set it to 0..20 (default 5, 0: none).");
    return 0;
  }
  if (!(this->SearchTolerance > 0.0 && this->SearchTolerance <= 90.0))
  {
    vtkErrorMacro("SearchTolerance is " << this->SearchTolerance << "; set it in (0, 90] degrees (default 0.5).");
    return 0;
  }
  if (distribution == lps::adapters::Distribution::Distributed)
  {
    return this->RequestDistributed(input, inputVector, output, viewsOut);
  }

  lps::adapters::TriangleMeshView mesh;
  switch (lps::adapters::readSurface(this, input, "best-view selection", mesh))
  {
    case lps::adapters::SurfaceInput::Empty:
      return 1;
    case lps::adapters::SurfaceInput::Invalid:
      return 0;
    case lps::adapters::SurfaceInput::Ready:
      break;
  }
  const int rule = ResolveVisibility(this->Visibility, mesh.positions.rows());
  if (rule == VISIBILITY_ID_BUFFER && mesh.triangles.rows() > MaximumTriangles)
  {
    vtkErrorMacro("The mesh has " << mesh.triangles.rows() << " triangles; the ID buffer holds at most "
                                  << MaximumTriangles << ". Decimate the mesh first, or set Visibility to RayCast.");
    return 0;
  }

  // f(v): one value per point.
  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<double> f, copy;
  const double* signature = nullptr;
  int levels = 0;
  if (!this->ReadPointFunction(input, inputVector, f, copy, signature, levels))
  {
    return 0;
  }
  if (signature)
  {
    f = lps::rankSum(signature, static_cast<std::size_t>(n), levels);
  }
  for (double value : f)
  {
    if (!std::isfinite(value))
    {
      vtkErrorMacro("f(v) has a NaN or infinite value; the view score would be meaningless. Clean the array.");
      return 0;
    }
  }
  this->UpdateProgress(0.05);

  const auto start = std::chrono::steady_clock::now();
  lps::ViewSearchResult result;
  std::vector<unsigned char> visible;
  lps::CameraModel model;
  try
  {
    model = lps::cameraModelOf(mesh.positions, this->ViewAngle,
      Eigen::Vector3d(this->ReferenceUp[0], this->ReferenceUp[1], this->ReferenceUp[2]));
    const bool seeded = !this->Exhaustive && this->NumberOfSeedViews > 0;
    std::unique_ptr<lps::RayVisibility> rays; // the ray cast's hierarchy, and the seed views'
    if (rule == VISIBILITY_RAY_CAST || seeded)
    {
      rays.reset(new lps::RayVisibility(mesh.positions, mesh.triangles));
    }
    std::unique_ptr<IdBufferRenderer> renderer;
    if (rule == VISIBILITY_ID_BUFFER)
    {
      renderer.reset(new IdBufferRenderer(mesh, this->ImageSize));
      std::string why;
      if (!renderer->canRender(why))
      {
        vtkErrorMacro(<< why);
        return 0;
      }
    }
    const lps::ParallelFor parallel = lps::adapters::smpParallelFor();
    const auto see = [&](const Eigen::Vector3d& d) {
      if (renderer)
      {
        renderer->visibility(model, d, visible, parallel);
      }
      else
      {
        visible = rays->visibleFrom(model.position(d), parallel);
      }
    };
    const lps::ViewScore score = [&](const Eigen::Vector3d& d) {
      see(d);
      double u = 0.0;
      for (std::size_t v = 0; v < visible.size(); ++v)
      {
        u += visible[v] ? f[v] : 0.0;
      }
      return u;
    };
    lps::ViewSearchOptions options = searchOptionsOf(this);
    if (seeded)
    {
      options.seeds =
        lps::heavyVertexSeeds(*rays, model, f, lps::seedVertexCount(rule == VISIBILITY_RAY_CAST, mesh.positions.rows()),
          static_cast<std::size_t>(this->NumberOfSeedViews), parallel);
    }
    result = lps::searchBestView(score, options, lps::adapters::progressReporter(this, 0.05, 0.95));
    see(result.bestDirection); // the best view's vertices
  }
  catch (const lps::Cancelled&)
  {
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Best-view selection failed: " << e.what());
    return 0;
  }
  this->ViewsEvaluated = static_cast<int>(result.views.size());
  this->SearchSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  this->VisibilityUsed = rule;

  writeMeshOutput(input, output, visible, f, model, result, rule);
  writeViewsOutput(viewsOut, model, result);
  this->UpdateProgress(1.0);
  return 1;
}

int vtkBestViewSelector::RequestDistributed(
  vtkPolyData* input, vtkInformationVector** inputVector, vtkPolyData* output, vtkPolyData* viewsOut)
{
  lps::adapters::DistributedSurface surface;
  if (!surface.build(this, input, this->Controller))
  {
    return 0;
  }
  surface.finishHalo(); // no halo beyond the owned vertices' triangles: only completePiece's plan
  const lps::adapters::ProcessGroup& group = surface.group();
  const auto allOrReport = [&](bool ok) { return group.allOrReport(this, ok, "could not run best-view selection"); };

  // f at the owned vertices (local rows [0, owned)): read at their piece rows, or the rank sum of the whole mesh.
  // A process without points (D3 leaves some empty) has no arrays to read, and nothing to score.
  std::vector<double> pieceF, copy;
  const double* signature = nullptr;
  int levels = 0;
  const bool holdsPoints = input->GetNumberOfPoints() > 0;
  if (!allOrReport(!holdsPoints || this->ReadPointFunction(input, inputVector, pieceF, copy, signature, levels)))
  {
    return 0;
  }
  const bool rankSum = this->ViewFunction == VIEW_FUNCTION_RANK_SUM;
  if (rankSum)
  {
    // Every process gathers the same columns, so all must agree on how many (an empty one learns it here).
    const std::vector<double> all = group.allGather({ static_cast<double>(levels) });
    const int most = static_cast<int>(*std::max_element(all.begin(), all.end()));
    const bool agree = !holdsPoints || levels == most;
    if (!agree)
    {
      vtkErrorMacro("LPS has " << levels << " levels on process " << group.rank() << " but " << most
                               << " on another; compute the signature of all pieces together.");
    }
    if (!allOrReport(agree))
    {
      return 0;
    }
    levels = most;
  }
  const std::size_t owned = surface.ownedCount();
  const std::vector<std::int64_t>& pieceRowOf = surface.ownedPieceRows();
  std::vector<double> f(owned);
  if (rankSum)
  {
    std::vector<double> ownedRows(owned * static_cast<std::size_t>(levels));
    for (std::size_t v = 0; v < owned; ++v)
    {
      std::copy_n(signature + pieceRowOf[v] * levels, levels, ownedRows.begin() + v * levels);
    }
    f = lps::adapters::distributedRankSum(this->Controller, ownedRows.data(), owned, levels);
  }
  else
  {
    for (std::size_t v = 0; v < owned; ++v)
    {
      f[v] = pieceF[static_cast<std::size_t>(pieceRowOf[v])];
    }
  }
  const bool finite = std::all_of(f.begin(), f.end(), [](double value) { return std::isfinite(value); });
  if (!finite)
  {
    vtkErrorMacro("f(v) has a NaN or infinite value; the view score would be meaningless. Clean the array.");
  }
  if (!allOrReport(finite))
  {
    return 0;
  }
  lps::adapters::TriangleMeshView local; // the triangles at the owned vertices, and their corners
  local.positions = surface.positions();
  local.triangles = surface.triangles();
  // Automatic decides on the whole mesh, so that every process, and the serial run, picks the same rule.
  const std::int64_t wholeVertices = group.sum(static_cast<std::int64_t>(owned));
  const int rule = ResolveVisibility(this->Visibility, wholeVertices);
  const bool fits = rule == VISIBILITY_RAY_CAST || local.triangles.rows() <= MaximumTriangles;
  if (!fits)
  {
    vtkErrorMacro("The piece has " << local.triangles.rows() << " triangles; the ID buffer holds at most "
                                   << MaximumTriangles
                                   << ". Spread the mesh over more processes, or set Visibility to RayCast.");
  }
  if (!allOrReport(fits))
  {
    return 0;
  }
  this->UpdateProgress(0.05);

  const auto start = std::chrono::steady_clock::now();
  lps::ViewSearchResult result;
  std::vector<unsigned char> visible;
  lps::CameraModel model;
  try
  {
    model = lps::adapters::distributedCameraModel(
      surface, this->ViewAngle, Eigen::Vector3d(this->ReferenceUp[0], this->ReferenceUp[1], this->ReferenceUp[2]));
    const bool seeded = !this->Exhaustive && this->NumberOfSeedViews > 0;
    std::unique_ptr<lps::RayVisibility> rays; // over this process's triangles: the ray cast's and the seeds'
    std::unique_ptr<lps::adapters::DistributedRayCast> rayCast;
    if (rule == VISIBILITY_RAY_CAST || seeded)
    {
      rays.reset(new lps::RayVisibility(local.positions, local.triangles));
    }
    if (rule == VISIBILITY_RAY_CAST)
    {
      rayCast.reset(new lps::adapters::DistributedRayCast(surface, *rays, this->Controller));
    }
    std::unique_ptr<IdBufferRenderer> renderer;
    std::array<double, 6> bounds;
    lps::adapters::CoincidentCopies copies;
    if (rule == VISIBILITY_ID_BUFFER)
    {
      const std::array<double, 6> box = lps::adapters::wholeMeshBox(surface);
      renderer.reset(new IdBufferRenderer(local, this->ImageSize, box.data()));
      std::string why;
      const bool renders = renderer->canRender(why);
      if (!renders)
      {
        vtkErrorMacro(<< why);
      }
      if (!allOrReport(renders))
      {
        return 0;
      }
      // Near and far from the whole mesh's box, as the serial run fits them: the same depth for the same triangle
      // on every process, so that the depths compare.
      const std::array<double, 6> drawn = renderer->drawnBounds();
      bounds = lps::boxUnion(group.allGather(std::vector<double>(drawn.begin(), drawn.end())));
      copies.build(surface);
    }
    const lps::ParallelFor parallel = lps::adapters::smpParallelFor();
    const auto see = [&](const Eigen::Vector3d& d) {
      if (rayCast)
      {
        rayCast->visibleFrom(model.position(d), visible, parallel);
        return;
      }
      renderer->render(model, d, bounds.data());
      renderer->clearPixels(lps::adapters::lostPixels(this->Controller, renderer->depth()));
      renderer->markVisible(visible, owned, parallel);
      copies.combine(visible);
    };
    const lps::ViewScore score = [&](const Eigen::Vector3d& d) {
      see(d);
      double u = 0.0;
      for (std::size_t v = 0; v < owned; ++v)
      {
        u += visible[v] ? f[v] : 0.0;
      }
      // One gather per view carries the partial sums and whether any process was asked to stop, so that all
      // stop at the same view.
      const std::vector<double> parts = group.allGather({ u, this->GetAbortExecute() ? 1.0 : 0.0 });
      double total = 0.0;
      bool abort = false;
      for (int r = 0; r < group.size(); ++r)
      {
        total += parts[2 * r];
        abort = abort || parts[2 * r + 1] != 0.0;
      }
      if (abort)
      {
        throw lps::Cancelled();
      }
      return total;
    };
    lps::ViewSearchOptions options = searchOptionsOf(this);
    if (seeded)
    {
      options.seeds = distributedHeavyVertexSeeds(surface, *rays, model, f,
        lps::seedVertexCount(rule == VISIBILITY_RAY_CAST, wholeVertices),
        static_cast<std::size_t>(this->NumberOfSeedViews), parallel, this->Controller);
    }
    result = lps::searchBestView(score, options, [this](double fraction) {
      this->UpdateProgress(0.05 + 0.9 * fraction);
      return true; // stopping is decided together, in score
    });
    see(result.bestDirection); // the best view's vertices
  }
  catch (const lps::Cancelled&)
  {
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Best-view selection failed: " << e.what());
    return 0;
  }
  this->ViewsEvaluated = static_cast<int>(result.views.size());
  this->SearchSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  this->VisibilityUsed = rule;

  // Every point of the piece gets its owner's values.
  const std::size_t n = static_cast<std::size_t>(input->GetNumberOfPoints());
  std::vector<double> pieceVisible(n, 0.0), pieceFunction(n, 0.0);
  for (std::size_t v = 0; v < owned; ++v)
  {
    pieceVisible[static_cast<std::size_t>(pieceRowOf[v])] = visible[v];
    pieceFunction[static_cast<std::size_t>(pieceRowOf[v])] = f[v];
  }
  surface.completePiece(pieceVisible.data(), 1);
  surface.completePiece(pieceFunction.data(), 1);
  const std::vector<unsigned char> visibleAtPoints(pieceVisible.begin(), pieceVisible.end());
  writeMeshOutput(input, output, visibleAtPoints, pieceFunction, model, result, rule);
  if (group.rank() == 0)
  {
    writeViewsOutput(viewsOut, model, result);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkBestViewSelector::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ViewFunction: " << this->ViewFunction << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "ArrayComponent: " << this->ArrayComponent << "\n";
  os << indent << "NumberOfCandidateViews: " << this->NumberOfCandidateViews << "\n";
  os << indent << "NumberOfSeedViews: " << this->NumberOfSeedViews << "\n";
  os << indent << "Exhaustive: " << this->Exhaustive << "\n";
  os << indent << "ImageSize: " << this->ImageSize << "\n";
  os << indent << "ViewAngle: " << this->ViewAngle << "\n";
  os << indent << "SearchTolerance: " << this->SearchTolerance << "\n";
  os << indent << "Visibility: " << this->Visibility << "\n";
  os << indent << "VisibilityUsed: " << this->VisibilityUsed << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "ReferenceUp: " << this->ReferenceUp[0] << " " << this->ReferenceUp[1] << " " << this->ReferenceUp[2]
     << "\n";
}
