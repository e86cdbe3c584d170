#include "lpsRender.h"

#include "lpsArguments.h"
#include "lpsSteps.h"

#include "CategoricalPalette.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>
#include <vtkVariant.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include <X11/Xlib.h> // after VTK's headers: it defines macros such as None and Status

namespace lps
{
namespace cli
{
namespace
{
/// The bar's place in its own strip (see renderToPNG) and its fixed fonts (scaled ones overlapped the title).
void styleBar(vtkScalarBarActor* bar)
{
  bar->SetMaximumWidthInPixels(160);
  bar->SetPosition(0.06, 0.05);
  bar->SetWidth(0.9);
  bar->SetHeight(0.9);
  bar->UnconstrainedFontSizeOn();
  bar->GetTitleTextProperty()->SetFontSize(14);
  bar->GetLabelTextProperty()->SetFontSize(13);
  bar->GetAnnotationTextProperty()->SetFontSize(13);
  for (vtkTextProperty* text :
    { bar->GetTitleTextProperty(), bar->GetLabelTextProperty(), bar->GetAnnotationTextProperty() })
  {
    text->SetColor(0.1, 0.1, 0.1);
    text->ShadowOff();
  }
}

double percentile(std::vector<double> values, double p)
{
  const std::size_t k = static_cast<std::size_t>(std::clamp(p / 100.0, 0.0, 1.0) * (values.size() - 1));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

/// Labels (SegmentId, any one-component integer array of at most 256 values) are drawn by category, not on a
/// continuous map.
bool isCategorical(vtkDataArray* array, std::vector<long long>& present)
{
  const int type = array->GetDataType();
  if (array->GetNumberOfComponents() != 1 || type == VTK_FLOAT || type == VTK_DOUBLE)
  {
    return false;
  }
  std::set<long long> values;
  for (vtkIdType i = 0; i < array->GetNumberOfTuples() && values.size() <= 256; ++i)
  {
    values.insert(static_cast<long long>(array->GetTuple1(i)));
  }
  present.assign(values.begin(), values.end());
  return values.size() <= 256;
}

/// One colour of the project's palette per value, each value annotated (the legend lists the values present).
vtkSmartPointer<vtkLookupTable> categoricalLookup(const std::vector<long long>& present)
{
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->IndexedLookupOn();
  lut->SetNumberOfTableValues(static_cast<vtkIdType>(present.size()));
  for (std::size_t i = 0; i < present.size(); ++i)
  {
    const long long value = present[i];
    const double* rgb = categoricalColor(static_cast<int>(value >= 0 ? value : -value));
    lut->SetTableValue(static_cast<vtkIdType>(i), rgb[0], rgb[1], rgb[2], 1.0);
    lut->SetAnnotation(vtkVariant(value), std::to_string(value));
  }
  return lut;
}

/// Viridis, sampled at 8 stops.
vtkSmartPointer<vtkColorTransferFunction> viridis(double lo, double hi)
{
  static const double stops[8][3] = { { 0.267, 0.005, 0.329 }, { 0.275, 0.194, 0.496 }, { 0.213, 0.359, 0.552 },
    { 0.153, 0.498, 0.558 }, { 0.122, 0.632, 0.530 }, { 0.290, 0.762, 0.429 }, { 0.622, 0.854, 0.226 },
    { 0.993, 0.906, 0.144 } };
  auto ctf = vtkSmartPointer<vtkColorTransferFunction>::New();
  for (int s = 0; s < 8; ++s)
  {
    ctf->AddRGBPoint(lo + (hi - lo) * s / 7.0, stops[s][0], stops[s][1], stops[s][2]);
  }
  ctf->ClampingOn();
  return ctf;
}

/// Lights the mesh with smooth normals, draws it offscreen on white and writes the PNG.
bool renderToPNG(vtkPolyDataMapper* mapper, vtkPolyData* mesh, vtkActor2D* overlay, int width, int height,
  const std::string& pngPath, const RenderOptions& view);
} // namespace

void requireDisplay(const std::string& what)
{
  const char* name = std::getenv("DISPLAY");
  Display* display = name && *name ? XOpenDisplay(name) : nullptr;
  if (!display)
  {
    throw UsageError(what + " renders, which needs an X display" +
      (name && *name ? std::string(" (cannot open DISPLAY=") + name + ")" : std::string(" (DISPLAY is not set)")) +
      ": run the command under `xvfb-run -a`");
  }
  XCloseDisplay(display);
}

namespace
{
/// The robust LPS (field data LPSRobust) holds S_k⁺, S_k⁻ per level: a copy of the mesh whose LPS is level k's
/// sum, |h_k|, as the segmentation and the best view read it.
vtkSmartPointer<vtkPolyData> withLevelMagnitudes(vtkPolyData* mesh, vtkDataArray* array)
{
  const int levels = array->GetNumberOfComponents() / 2;
  vtkNew<vtkDoubleArray> magnitudes;
  magnitudes->SetName("LPS");
  magnitudes->SetNumberOfComponents(levels);
  magnitudes->SetNumberOfTuples(array->GetNumberOfTuples());
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    for (int k = 0; k < levels; ++k)
    {
      magnitudes->SetTypedComponent(i, k, array->GetComponent(i, 2 * k) + array->GetComponent(i, 2 * k + 1));
    }
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(mesh);
  copy->GetPointData()->RemoveArray("LPS");
  copy->GetPointData()->AddArray(magnitudes);
  return copy;
}

/// A label array: one colour of the project's palette per value, the values as the legend.
bool renderCategoricalMap(
  vtkPolyData* mesh, const std::vector<long long>& categories, const RenderOptions& options, const std::string& pngPath)
{
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray(options.arrayName.c_str());
  mapper->SetColorModeToMapScalars();
  mapper->ScalarVisibilityOn();
  auto lut = categoricalLookup(categories);
  mapper->SetLookupTable(lut);
  mapper->UseLookupTableScalarRangeOn();
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(lut);
  bar->SetTitle((options.title.empty() ? options.arrayName : options.title).c_str());
  bar->DrawAnnotationsOn();
  bar->SetAnnotationLeaderPadding(4);
  styleBar(bar);
  return renderToPNG(mapper, mesh, bar, options.width, options.height, pngPath, options);
}

/// A continuous array's component in viridis, over the clipped range, its title saying so.
bool renderContinuousMap(
  vtkPolyData* mesh, vtkDataArray* array, const RenderOptions& options, const std::string& pngPath)
{
  std::vector<double> values(static_cast<std::size_t>(array->GetNumberOfTuples()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    values[i] = array->GetComponent(static_cast<vtkIdType>(i), options.component);
  }
  if (values.empty())
  {
    std::cerr << "lps: error: the mesh has no points to render\n";
    return false;
  }
  const auto [minimum, maximum] = std::minmax_element(values.begin(), values.end());
  const double fullLo = *minimum, fullHi = *maximum;
  double lo = fullLo, hi = fullHi;
  if (options.clipPercent > 0.0)
  {
    lo = percentile(values, options.clipPercent);
    hi = percentile(values, 100.0 - options.clipPercent);
  }
  const bool clipped = lo > fullLo || hi < fullHi;
  if (!(hi > lo))
  {
    hi = lo + 1.0;
  }

  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray(options.arrayName.c_str());
  mapper->SetArrayComponent(options.component);
  mapper->SetColorModeToMapScalars();
  mapper->ScalarVisibilityOn();
  auto lut = viridis(lo, hi);
  lut->SetVectorModeToComponent();
  lut->SetVectorComponent(options.component);
  mapper->SetLookupTable(lut);
  mapper->UseLookupTableScalarRangeOn();
  mapper->InterpolateScalarsBeforeMappingOn();

  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(lut);
  std::string title = options.title;
  if (title.empty())
  {
    title = options.arrayName;
    if (array->GetNumberOfComponents() > 1)
    {
      const char* component = array->GetComponentName(options.component);
      title += " " + (component ? std::string(component) : std::to_string(options.component + 1));
    }
  }
  if (clipped)
  {
    // Say that the ends of the bar are not the data's minimum and maximum.
    char range[64];
    std::snprintf(range, sizeof(range), "\n(%g-%gth percentile)", options.clipPercent, 100.0 - options.clipPercent);
    title += range;
  }
  bar->SetTitle(title.c_str());
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%-#.3g");
  styleBar(bar);
  return renderToPNG(mapper, mesh, bar, options.width, options.height, pngPath, options);
}
} // namespace

bool renderColorMap(vtkPolyData* mesh, const RenderOptions& options, const std::string& pngPath)
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    // This VTK renders offscreen through GLX, which still needs an X server.
    std::cerr << "lps: error: rendering needs an X display; run the command under `xvfb-run -a`\n";
    return false;
  }
  vtkDataArray* array = mesh->GetPointData()->GetArray(options.arrayName.c_str());
  if (!array)
  {
    std::cerr << "lps: error: the mesh has no point array '" << options.arrayName << "'\n";
    return false;
  }
  vtkSmartPointer<vtkPolyData> shown = mesh;
  if (options.arrayName == "LPS" && hasRobustSignature(mesh) && array->GetNumberOfComponents() % 2 == 0)
  {
    shown = withLevelMagnitudes(mesh, array);
    array = shown->GetPointData()->GetArray("LPS");
  }
  if (options.component < 0 || options.component >= array->GetNumberOfComponents())
  {
    std::cerr << "lps: error: component " << options.component + 1 << " requested, but '" << options.arrayName
              << "' has " << array->GetNumberOfComponents() << "\n";
    return false;
  }
  std::vector<long long> categories;
  if (isCategorical(array, categories) && !categories.empty())
  {
    return renderCategoricalMap(shown, categories, options, pngPath);
  }
  return renderContinuousMap(shown, array, options, pngPath);
}

bool renderCellCategories(
  vtkPolyData* mesh, const std::string& cellArrayName, int width, int height, const std::string& pngPath)
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    std::cerr << "lps: error: rendering needs an X display; run the command under `xvfb-run -a`\n";
    return false;
  }
  vtkDataArray* array = mesh->GetCellData()->GetArray(cellArrayName.c_str());
  if (!array || array->GetNumberOfTuples() == 0)
  {
    std::cerr << "lps: error: the mesh has no cell array '" << cellArrayName << "' to colour by\n";
    return false;
  }
  double range[2];
  array->GetRange(range, 0);
  const int categories = static_cast<int>(std::max(1.0, range[1] + 1.0));
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(categories);
  lut->SetTableRange(0.0, categories - 1.0);
  for (int c = 0; c < categories; ++c)
  {
    const double* rgb = categoricalColor(c); // the project's palette (CategoricalPalette.h)
    lut->SetTableValue(c, rgb[0], rgb[1], rgb[2], 1.0);
  }
  lut->Build();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray(cellArrayName.c_str());
  mapper->SetColorModeToMapScalars();
  mapper->ScalarVisibilityOn();
  mapper->SetLookupTable(lut);
  mapper->UseLookupTableScalarRangeOn();
  // A three-quarter view (35° azimuth, 25° elevation from +Z, +Y up), fitted as tightly as the straight one:
  // parts overlap less than in the view along −Z.
  RenderOptions view;
  const double pi = std::acos(-1.0), azimuth = 35.0 * pi / 180.0, elevation = 25.0 * pi / 180.0;
  view.viewDirection[0] = std::sin(azimuth) * std::cos(elevation);
  view.viewDirection[1] = std::sin(elevation);
  view.viewDirection[2] = std::cos(azimuth) * std::cos(elevation);
  return renderToPNG(mapper, mesh, nullptr, width, height, pngPath, view);
}

namespace
{
/// The part of the image's width the scalar bar's strip takes: room for the bar and its labels.
double barStripFraction(int width)
{
  return std::min(0.45, 200.0 / width); // at least 180 pixels for the title's longest line
}

/// Places the camera on the view along −back (up as close to `up` as the view allows) at the distance where every
/// point of the mesh lies inside the view angle with a 4% margin on each side, its projection centred:
/// ResetCamera's bounding sphere leaves elongated meshes small, and a zoom on top of it crops them.
/// The camera's frame: back (towards the camera), up orthogonal to it, right = up x back.
void cameraFrame(const double backIn[3], const double upIn[3], double back[3], double up[3], double right[3])
{
  std::copy(backIn, backIn + 3, back);
  vtkMath::Normalize(back);
  std::copy(upIn, upIn + 3, up);
  const double along = vtkMath::Dot(up, back);
  for (int k = 0; k < 3; ++k)
  {
    up[k] -= along * back[k];
  }
  if (vtkMath::Normalize(up) < 1e-9)
  {
    vtkMath::Perpendiculars(back, up, nullptr, 0.0);
  }
  vtkMath::Cross(up, back, right);
}

/// The middle of the points' projected extents seen from distance (frame: x, y, z per point in the camera's
/// frame), as focal-point shifts; false when no point is in front of the camera.
bool projectionCentre(const std::vector<double>& frame, double distance, double& shiftX, double& shiftY)
{
  double loX = 1e300, hiX = -1e300, loY = 1e300, hiY = -1e300;
  for (std::size_t i = 0; 3 * i < frame.size(); ++i)
  {
    const double depth = distance - frame[3 * i + 2];
    if (depth > 0.0)
    {
      loX = std::min(loX, frame[3 * i] / depth);
      hiX = std::max(hiX, frame[3 * i] / depth);
      loY = std::min(loY, frame[3 * i + 1] / depth);
      hiY = std::max(hiY, frame[3 * i + 1] / depth);
    }
  }
  if (!(loX <= hiX && loY <= hiY))
  {
    return false;
  }
  shiftX = 0.5 * (loX + hiX) * distance;
  shiftY = 0.5 * (loY + hiY) * distance;
  return true;
}

void fitCamera(vtkCamera* camera, vtkPolyData* mesh, double aspect, const double backIn[3], const double upIn[3])
{
  double back[3], up[3], right[3];
  cameraFrame(backIn, upIn, back, up, right);
  double bounds[6];
  mesh->GetBounds(bounds);
  double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]) };
  const vtkIdType n = mesh->GetNumberOfPoints();
  // The points in the camera's frame, relative to the box centre: x right, y up, z towards the camera.
  std::vector<double> frame(3 * static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    const double d[3] = { p[0] - centre[0], p[1] - centre[1], p[2] - centre[2] };
    frame[3 * i] = vtkMath::Dot(d, right);
    frame[3 * i + 1] = vtkMath::Dot(d, up);
    frame[3 * i + 2] = vtkMath::Dot(d, back);
  }
  const double pi = std::acos(-1.0);
  const double angle = camera->GetViewAngle();
  const double tanY = 0.92 * std::tan(0.5 * angle * pi / 180.0);
  const double tanX = tanY * std::max(aspect, 1e-3);
  // A point at (x, y, z) relative to the focal point, seen from distance D, is inside the view when
  // |x| <= (D - z) tanX and |y| <= (D - z) tanY.
  double shiftX = 0.0, shiftY = 0.0;
  auto distanceFor = [&]() {
    double distance = 0.0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double x = frame[3 * i] - shiftX, y = frame[3 * i + 1] - shiftY, z = frame[3 * i + 2];
      distance = std::max({ distance, std::abs(x) / tanX + z, std::abs(y) / tanY + z });
    }
    return distance;
  };
  double distance = distanceFor();
  // Centre the projection: shift the focal point by the middle of the projected extents, then fit again.
  if (distance > 0.0 && projectionCentre(frame, distance, shiftX, shiftY))
  {
    distance = distanceFor();
  }
  if (!(distance > 0.0))
  {
    distance = 1.0; // a single point
  }
  double focal[3], position[3];
  for (int k = 0; k < 3; ++k)
  {
    focal[k] = centre[k] + shiftX * right[k] + shiftY * up[k];
    position[k] = focal[k] + distance * back[k];
  }
  camera->SetFocalPoint(focal);
  camera->SetPosition(position);
  camera->SetViewUp(up);
}

bool renderToPNG(vtkPolyDataMapper* mapper, vtkPolyData* mesh, vtkActor2D* overlay, int width, int height,
  const std::string& pngPath, const RenderOptions& view)
{
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New(); // smooth shading
  normals->SetInputData(mesh);
  normals->SplittingOff();
  normals->Update();
  mapper->SetInputConnection(normals->GetOutputPort());

  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetInterpolationToGouraud();

  // The scalar bar gets a strip of its own on the right, so that it never covers the mesh.
  const double meshWidth = overlay ? 1.0 - barStripFraction(width) : 1.0;
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->AddActor(actor);
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->SetViewport(0.0, 0.0, meshWidth, 1.0);
  vtkCamera* active = renderer->GetActiveCamera();
  if (view.useCamera) // lps bestview: the camera as the caller placed it
  {
    active->SetPosition(view.cameraPosition);
    active->SetFocalPoint(view.cameraFocalPoint);
    active->SetViewUp(view.cameraViewUp);
    active->SetViewAngle(view.cameraViewAngle);
  }
  else
  {
    fitCamera(active, mesh, meshWidth * width / height, view.viewDirection, view.viewUp);
  }
  renderer->ResetCameraClippingRange();

  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0); // identical pixels run to run, for the regression test
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  if (overlay)
  {
    auto barRenderer = vtkSmartPointer<vtkRenderer>::New();
    barRenderer->SetViewport(meshWidth, 0.0, 1.0, 1.0);
    barRenderer->SetBackground(1.0, 1.0, 1.0);
    barRenderer->AddActor2D(overlay);
    window->AddRenderer(barRenderer);
  }
  return writeWindowPNG(window, pngPath);
}
} // namespace

bool writeWindowPNG(vtkRenderWindow* window, const std::string& pngPath)
{
  window->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetFileName(pngPath.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    std::cerr << "lps: error: cannot write '" << pngPath << "'\n";
    return false;
  }
  return true;
}

} // namespace cli
} // namespace lps
