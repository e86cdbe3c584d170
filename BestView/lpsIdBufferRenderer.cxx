#include "lpsIdBufferRenderer.h"

#include "IdBufferVisibility.h"

#include <vtkActor.h>
#include <vtkAutoInit.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cstdlib>
#include <numeric>

// The render window below comes from the object factory of RenderingOpenGL2: registering it here makes the
// filter work in every program that loads the library (the CLI, Python's `import lps`, the ParaView plugin).
VTK_MODULE_INIT(vtkRenderingOpenGL2);

namespace lps
{
namespace adapters
{

namespace
{
/// The triangles with cell colours that encode their ids + 1 (0, the background, is no triangle) in 24 bits, and
/// the whole mesh's box corners as two extra points (so that VTK's shift and scale of the float coordinates fit
/// the whole mesh, as in a serial run).
vtkSmartPointer<vtkPolyData> idColouredMesh(const TriangleMeshView& mesh, const double* wholeMeshBox)
{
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

  return poly;
}
} // namespace

IdBufferRenderer::IdBufferRenderer(const TriangleMeshView& mesh, int size, const double* wholeMeshBox)
  : Mesh(mesh)
  , Size(size)
  , Renderer(vtkSmartPointer<vtkRenderer>::New())
  , Window(vtkSmartPointer<vtkRenderWindow>::New())
  , Pixels(vtkSmartPointer<vtkUnsignedCharArray>::New())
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

  vtkSmartPointer<vtkPolyData> poly = idColouredMesh(mesh, wholeMeshBox);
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

bool IdBufferRenderer::canRender(std::string& why) const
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

void IdBufferRenderer::visibility(const CameraModel& model, const Eigen::Vector3d& direction,
  std::vector<unsigned char>& visible, const ParallelFor& parallel)
{
  this->render(model, direction, nullptr);
  this->markVisible(visible, static_cast<std::size_t>(this->Mesh.positions.rows()), parallel);
}

std::array<double, 6> IdBufferRenderer::drawnBounds()
{
  std::array<double, 6> bounds;
  this->Renderer->ComputeVisiblePropBounds(bounds.data());
  return bounds;
}

void IdBufferRenderer::render(const CameraModel& model, const Eigen::Vector3d& direction, const double* clippingBounds)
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

std::vector<float> IdBufferRenderer::depth()
{
  std::vector<float> z(static_cast<std::size_t>(this->Size) * this->Size);
  this->Window->GetZbufferData(0, 0, this->Size - 1, this->Size - 1, z.data());
  return z;
}

void IdBufferRenderer::clearPixels(const std::vector<unsigned char>& lost)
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

void IdBufferRenderer::markVisible(std::vector<unsigned char>& visible, std::size_t count, const ParallelFor& parallel)
{
  visible = idBufferVisibility(this->Pixels->GetPointer(0), this->Size, this->Projection, this->Mesh.positions,
    this->Corners, this->Canonical, count, parallel);
}

} // namespace adapters
} // namespace lps
