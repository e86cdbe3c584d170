#include "vtkBestViewSelector.h"

#include "RayVisibility.h"
#include "ViewSphere.h"
#include "lpsDistributedSurface.h"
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
#include <chrono>
#include <numeric>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

// The render window below comes from the object factory of RenderingOpenGL2: registering it here makes the
// filter work in every program that loads the library (the CLI, Python's `import lps`, the ParaView plugin).
VTK_MODULE_INIT(vtkRenderingOpenGL2);

vtkStandardNewMacro(vtkBestViewSelector);

namespace
{
/// Extra starting views for the search. U can peak in a needle a few degrees wide (the bundled teapot's inside
/// bottom pole, seen only through its opening, scores 200 against 123–135 four degrees away), which no climb from 42
/// spread views finds. Such needles are made by the heaviest vertices, so the exact ray visibility of the 256
/// largest f (no rendering) is summed over the 2562 dense directions and the `count` best directions, 10° apart at
/// least, are proposed; the ID buffer then scores them like any view.
std::vector<Eigen::Vector3d> heavyVertexSeeds(const lps::vtk::TriangleMeshView& mesh, const lps::CameraModel& model,
  const std::vector<double>& f, std::size_t count, const lps::ParallelFor& parallel)
{
  if (count == 0)
  {
    return {};
  }
  const std::size_t n = f.size();
  std::vector<std::int32_t> heavy(n);
  std::iota(heavy.begin(), heavy.end(), 0);
  const std::size_t k = std::min<std::size_t>(256, n);
  std::partial_sort(heavy.begin(), heavy.begin() + static_cast<std::ptrdiff_t>(k), heavy.end(),
    [&](std::int32_t a, std::int32_t b) { return f[a] != f[b] ? f[a] > f[b] : a < b; });
  heavy.resize(k);
  const lps::RayVisibility rays(mesh.positions, mesh.triangles);
  const std::vector<Eigen::Vector3d> dense = lps::icosahedronDirections(4);
  std::vector<double> partial(dense.size(), 0.0);
  parallel(dense.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t d = begin; d < end; ++d)
    {
      const Eigen::Vector3d eye = model.position(dense[d]);
      for (const std::int32_t v : heavy)
      {
        partial[d] += rays.occluded(eye, v) ? 0.0 : f[static_cast<std::size_t>(v)];
      }
    }
  });
  std::vector<std::size_t> order(dense.size());
  std::iota(order.begin(), order.end(), std::size_t{ 0 });
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return partial[a] > partial[b]; });
  std::vector<Eigen::Vector3d> seeds;
  const double apart = std::cos(10.0 * 3.14159265358979323846 / 180.0);
  for (const std::size_t d : order)
  {
    if (seeds.size() == count)
    {
      break;
    }
    bool far = true;
    for (const Eigen::Vector3d& s : seeds)
    {
      far = far && s.dot(dense[d]) < apart;
    }
    if (far)
    {
      seeds.push_back(dense[d]);
    }
  }
  return seeds;
}

/// 24-bit colours: ids 1 .. 2^24-1 (0 is the background).
constexpr std::int64_t MaximumTriangles = (std::int64_t{ 1 } << 24) - 2;

/// The ID buffer: the triangles drawn once into an offscreen window with their index + 1 as a flat colour; one
/// window and GL context for all the views of a run.
class IdBufferRenderer
{
public:
  IdBufferRenderer(const lps::vtk::TriangleMeshView& mesh, int size)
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
    coordinates->SetNumberOfTuples(mesh.positions.rows());
    std::copy(mesh.positions.data(), mesh.positions.data() + mesh.positions.size(), coordinates->GetPointer(0));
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
      colours->SetTypedTuple(t, std::vector<unsigned char>{ static_cast<unsigned char>(id & 0xff),
                                  static_cast<unsigned char>((id >> 8) & 0xff),
                                  static_cast<unsigned char>((id >> 16) & 0xff) }.data());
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

  /// Renders the view and sets visible[v] by the rule of the class comment.
  void visibility(const lps::CameraModel& model, const Eigen::Vector3d& direction, std::vector<unsigned char>& visible,
    const lps::ParallelFor& parallel)
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    const Eigen::Vector3d eye = model.position(direction), up = model.up(direction);
    camera->SetFocalPoint(model.centre.data());
    camera->SetPosition(eye.data());
    camera->SetViewUp(up.data());
    camera->SetViewAngle(model.viewAngleDegrees);
    camera->SetParallelProjection(false);
    this->Renderer->ResetCameraClippingRange(); // tight near/far: the most depth precision
    this->Window->Render();
    this->Window->GetPixelData(0, 0, this->Size - 1, this->Size - 1, 0, this->Pixels);

    double m[16];
    vtkMatrix4x4::DeepCopy(m, camera->GetCompositeProjectionTransformMatrix(1.0, -1.0, 1.0));
    const unsigned char* rgb = this->Pixels->GetPointer(0);
    const int size = this->Size;
    const auto idAt = [&](int x, int y) -> std::int64_t {
      const unsigned char* p = rgb + 3 * (static_cast<std::size_t>(y) * size + x);
      return (static_cast<std::int64_t>(p[0]) | (static_cast<std::int64_t>(p[1]) << 8) |
               (static_cast<std::int64_t>(p[2]) << 16)) - 1;
    };
    const lps::Points& positions = this->Mesh.positions;
    const std::int64_t f = this->Mesh.triangles.rows();
    const std::int32_t* corners = this->Corners.data();
    visible.assign(static_cast<std::size_t>(positions.rows()), 0);
    parallel(visible.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t v = begin; v < end; ++v)
      {
        const double* p = positions.data() + 3 * v;
        const double w = m[12] * p[0] + m[13] * p[1] + m[14] * p[2] + m[15];
        if (!(w > 0.0))
        {
          continue;
        }
        const double nx = (m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3]) / w;
        const double ny = (m[4] * p[0] + m[5] * p[1] + m[6] * p[2] + m[7]) / w;
        const int px = static_cast<int>(std::floor(0.5 * (nx + 1.0) * size));
        const int py = static_cast<int>(std::floor(0.5 * (ny + 1.0) * size));
        for (int dy = -1; dy <= 1 && !visible[v]; ++dy)
        {
          for (int dx = -1; dx <= 1; ++dx)
          {
            const int x = px + dx, y = py + dy;
            if (x < 0 || y < 0 || x >= size || y >= size)
            {
              continue;
            }
            const std::int64_t t = idAt(x, y);
            const std::int32_t vertex = this->Canonical[v];
            if (t >= 0 && t < f &&
              (corners[3 * t] == vertex || corners[3 * t + 1] == vertex || corners[3 * t + 2] == vertex))
            {
              visible[v] = 1;
              break;
            }
          }
        }
      }
    });
  }

private:
  const lps::vtk::TriangleMeshView& Mesh;
  int Size;
  std::vector<std::int32_t> Canonical; ///< per vertex: the lowest-sorted vertex at exactly its position
  std::vector<std::int32_t> Corners;   ///< per triangle: its 3 corners' canonical vertices
  vtkSmartPointer<vtkRenderer> Renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkRenderWindow> Window = vtkSmartPointer<vtkRenderWindow>::New();
  vtkSmartPointer<vtkUnsignedCharArray> Pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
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
} // namespace

vtkBestViewSelector::vtkBestViewSelector()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "LPS");
}

int vtkBestViewSelector::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* viewsOut = vtkPolyData::GetData(outputVector, 1);
  this->ViewsEvaluated = 0;
  this->SearchSeconds = 0.0;
  if (!input || !output || !viewsOut)
  {
    vtkErrorMacro("Input or output is not a vtkPolyData.");
    return 0;
  }
  switch (lps::vtk::serialOnly(this, input, "Best view selection",
    "its visibility renders the whole surface into one ID buffer (sort-last compositing of the "
    "pieces is not implemented)"))
  {
    case lps::vtk::SerialOnly::Proceed: break;
    case lps::vtk::SerialOnly::PassThrough: output->ShallowCopy(input); return 1;
    case lps::vtk::SerialOnly::Refused: return 0;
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
    vtkErrorMacro("NumberOfCandidateViews is " << this->NumberOfCandidateViews
                                               << "; set it to 1..100000 (default 42).");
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

  lps::vtk::TriangleMeshView mesh;
  switch (lps::vtk::readSurface(this, input, "best-view selection", mesh))
  {
    case lps::vtk::SurfaceInput::Empty: return 1;
    case lps::vtk::SurfaceInput::Invalid: return 0;
    case lps::vtk::SurfaceInput::Ready: break;
  }
  if (mesh.triangles.rows() > MaximumTriangles)
  {
    vtkErrorMacro("The mesh has " << mesh.triangles.rows() << " triangles; the ID buffer holds at most "
                                  << MaximumTriangles << ". Decimate the mesh first.");
    return 0;
  }

  // f(v): one value per point.
  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<double> f(static_cast<std::size_t>(n));
  std::vector<double> copy;
  if (this->ViewFunction == VIEW_FUNCTION_ARRAY)
  {
    vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector);
    if (!array)
    {
      vtkErrorMacro("ViewFunction is Array but no point array is chosen: choose one with SetInputArrayToProcess "
                    "(e.g. HKS or a curvature).");
      return 0;
    }
    if (!lps::vtk::isPointArrayOf(this, array, input))
    {
      return 0;
    }
    if (this->ArrayComponent < 0 || this->ArrayComponent >= array->GetNumberOfComponents())
    {
      vtkErrorMacro("ArrayComponent is " << this->ArrayComponent << " but '"
                                         << (array->GetName() ? array->GetName() : "") << "' has "
                                         << array->GetNumberOfComponents() << " components; set it to 0.."
                                         << array->GetNumberOfComponents() - 1 << ".");
      return 0;
    }
    for (vtkIdType v = 0; v < n; ++v)
    {
      f[static_cast<std::size_t>(v)] = array->GetComponent(v, this->ArrayComponent);
    }
  }
  else
  {
    vtkDataArray* signature = input->GetPointData()->GetArray("LPS");
    if (!signature)
    {
      vtkErrorMacro("The input has no point array LPS: apply Laplacian Pyramid Signature first, or set "
                    "ViewFunction to Array and choose a point array.");
      return 0;
    }
    if (signature->GetNumberOfTuples() != n)
    {
      vtkErrorMacro("The array LPS has " << signature->GetNumberOfTuples() << " tuples for " << n
                                         << " points; recompute the signature on this mesh.");
      return 0;
    }
    const int levels = signature->GetNumberOfComponents();
    const double* values = lps::vtk::contiguousDoubles(signature, copy);
    if (this->ViewFunction == VIEW_FUNCTION_LEVEL)
    {
      if (this->Level < 1 || this->Level > levels)
      {
        vtkErrorMacro("Level is " << this->Level << " but LPS has " << levels << " levels; set it to 1.." << levels
                                  << ".");
        return 0;
      }
      for (vtkIdType v = 0; v < n; ++v)
      {
        f[static_cast<std::size_t>(v)] = values[v * levels + this->Level - 1];
      }
    }
    else
    {
      f = lps::rankSum(values, static_cast<std::size_t>(n), levels);
    }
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
    IdBufferRenderer renderer(mesh, this->ImageSize);
    std::string why;
    if (!renderer.canRender(why))
    {
      vtkErrorMacro(<< why);
      return 0;
    }
    const lps::ParallelFor parallel = lps::vtk::smpParallelFor();
    const lps::ViewScore score = [&](const Eigen::Vector3d& d) {
      renderer.visibility(model, d, visible, parallel);
      double u = 0.0;
      for (std::size_t v = 0; v < visible.size(); ++v)
      {
        u += visible[v] ? f[v] : 0.0;
      }
      return u;
    };
    lps::ViewSearchOptions options;
    options.candidates = this->NumberOfCandidateViews;
    options.exhaustive = this->Exhaustive;
    if (!this->Exhaustive)
    {
      options.seeds = heavyVertexSeeds(mesh, model, f, static_cast<std::size_t>(this->NumberOfSeedViews), parallel);
    }
    options.toleranceDegrees = this->SearchTolerance;
    result = lps::searchBestView(score, options, [this](double fraction) {
      this->UpdateProgress(0.05 + 0.9 * fraction);
      return !this->GetAbortExecute();
    });
    renderer.visibility(model, result.bestDirection, visible, parallel); // the best view's vertices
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

  output->ShallowCopy(input);
  auto visibleArray = vtkSmartPointer<vtkUnsignedCharArray>::New();
  visibleArray->SetName("Visible");
  visibleArray->SetNumberOfTuples(n);
  std::copy(visible.begin(), visible.end(), visibleArray->GetPointer(0));
  output->GetPointData()->AddArray(visibleArray);
  output->GetPointData()->AddArray(lps::vtk::newDoubleArray("ViewFunction", f.data(), n));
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
  output->SetFieldData(fieldData);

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
  os << indent << "ReferenceUp: " << this->ReferenceUp[0] << " " << this->ReferenceUp[1] << " "
     << this->ReferenceUp[2] << "\n";
}
