#include "lpsRender.h"

#include "lpsArguments.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkLookupTable.h>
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
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <vector>

#include <X11/Xlib.h> // after VTK's headers: it defines macros such as None and Status

namespace lps
{
namespace cli
{
namespace
{
double percentile(std::vector<double> values, double p)
{
  const std::size_t k = static_cast<std::size_t>(std::clamp(p / 100.0, 0.0, 1.0) * (values.size() - 1));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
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
  const std::string& pngPath, const RenderOptions* camera = nullptr);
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
  if (options.component < 0 || options.component >= array->GetNumberOfComponents())
  {
    std::cerr << "lps: error: component " << options.component + 1 << " requested, but '" << options.arrayName
              << "' has " << array->GetNumberOfComponents() << "\n";
    return false;
  }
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
  bar->SetLabelFormat("%.2e");
  bar->SetMaximumWidthInPixels(120);
  bar->SetPosition(0.12, 0.05); // in the bar's own strip (see renderToPNG)
  bar->SetWidth(0.8);
  bar->SetHeight(0.9);
  bar->UnconstrainedFontSizeOn(); // fixed sizes: the scaled ones overlapped the title
  bar->GetTitleTextProperty()->SetFontSize(14);
  bar->GetLabelTextProperty()->SetFontSize(13);
  bar->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
  bar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
  bar->GetTitleTextProperty()->ShadowOff();
  bar->GetLabelTextProperty()->ShadowOff();
  return renderToPNG(mapper, mesh, bar, options.width, options.height, pngPath, options.useCamera ? &options : nullptr);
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
  // Tableau's 10 categorical colours, repeated for more categories.
  static const double palette[10][3] = { { 0.122, 0.467, 0.706 }, { 1.000, 0.498, 0.055 }, { 0.173, 0.627, 0.173 },
    { 0.839, 0.153, 0.157 }, { 0.580, 0.404, 0.741 }, { 0.549, 0.337, 0.294 }, { 0.890, 0.467, 0.761 },
    { 0.498, 0.498, 0.498 }, { 0.737, 0.741, 0.133 }, { 0.090, 0.745, 0.812 } };
  double range[2];
  array->GetRange(range, 0);
  const int categories = static_cast<int>(std::max(1.0, range[1] + 1.0));
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(categories);
  lut->SetTableRange(0.0, categories - 1.0);
  for (int c = 0; c < categories; ++c)
  {
    const double* rgb = palette[c % 10];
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
  // A three-quarter view (35° azimuth, 25° elevation from +Z, +Y up) that frames the bounding sphere: parts
  // overlap less than in the straight view along −Z.
  RenderOptions camera;
  camera.useCamera = true;
  double bounds[6];
  mesh->GetBounds(bounds);
  const double pi = std::acos(-1.0), azimuth = 35.0 * pi / 180.0, elevation = 25.0 * pi / 180.0;
  const double direction[3] = { std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
    std::cos(azimuth) * std::cos(elevation) };
  const double radius = 0.5 *
    std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) + (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double distance = radius / std::sin(0.5 * camera.cameraViewAngle * pi / 180.0);
  for (int k = 0; k < 3; ++k)
  {
    camera.cameraFocalPoint[k] = 0.5 * (bounds[2 * k] + bounds[2 * k + 1]);
    camera.cameraPosition[k] = camera.cameraFocalPoint[k] + distance * direction[k];
  }
  return renderToPNG(mapper, mesh, nullptr, width, height, pngPath, &camera);
}

namespace
{
/// The part of the image's width the scalar bar's strip takes: room for the bar and its labels.
double barStripFraction(int width)
{
  return std::min(0.3, 200.0 / width);
}

/// Places the camera on the view along −Z (+Y up) at the distance where every point of the mesh lies inside
/// the view angle, with a 4% margin, its projection centred: ResetCamera's bounding sphere leaves elongated
/// meshes small, and a zoom on top of it crops them.
void fitCamera(vtkCamera* camera, vtkPolyData* mesh, double aspect)
{
  double bounds[6];
  mesh->GetBounds(bounds);
  double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]) };
  const double pi = std::acos(-1.0);
  const double angle = camera->GetViewAngle();
  const double tanY = 0.96 * std::tan(0.5 * angle * pi / 180.0);
  const double tanX = tanY * std::max(aspect, 1e-3);
  // View along −Z: x right, y up, depth −z. A point at (x, y, z) relative to the focal point, seen from distance
  // D, is inside the view when |x| ≤ (D − z)·tanX and |y| ≤ (D − z)·tanY.
  const vtkIdType n = mesh->GetNumberOfPoints();
  auto distanceFor = [&](const double focal[3]) {
    double distance = 0.0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      mesh->GetPoint(i, p);
      const double x = p[0] - focal[0], y = p[1] - focal[1], z = p[2] - focal[2];
      distance = std::max({ distance, std::abs(x) / tanX + z, std::abs(y) / tanY + z });
    }
    return distance;
  };
  double distance = distanceFor(centre);
  if (distance > 0.0)
  {
    // Centre the projection: shift the focal point by the middle of the projected extents, then fit again.
    double loX = 1e300, hiX = -1e300, loY = 1e300, hiY = -1e300;
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      mesh->GetPoint(i, p);
      const double depth = distance - (p[2] - centre[2]);
      if (depth > 0.0)
      {
        loX = std::min(loX, (p[0] - centre[0]) / depth);
        hiX = std::max(hiX, (p[0] - centre[0]) / depth);
        loY = std::min(loY, (p[1] - centre[1]) / depth);
        hiY = std::max(hiY, (p[1] - centre[1]) / depth);
      }
    }
    if (loX <= hiX && loY <= hiY)
    {
      centre[0] += 0.5 * (loX + hiX) * distance;
      centre[1] += 0.5 * (loY + hiY) * distance;
      distance = distanceFor(centre);
    }
  }
  if (!(distance > 0.0))
  {
    distance = 1.0; // a single point
  }
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0], centre[1], centre[2] + distance);
  camera->SetViewUp(0.0, 1.0, 0.0);
}

bool renderToPNG(vtkPolyDataMapper* mapper, vtkPolyData* mesh, vtkActor2D* overlay, int width, int height,
  const std::string& pngPath, const RenderOptions* camera)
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
  if (camera) // lps bestview and segment pictures: the camera as the caller placed it
  {
    active->SetPosition(camera->cameraPosition);
    active->SetFocalPoint(camera->cameraFocalPoint);
    active->SetViewUp(camera->cameraViewUp);
    active->SetViewAngle(camera->cameraViewAngle);
  }
  else
  {
    fitCamera(active, mesh, meshWidth * width / height);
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
} // namespace

} // namespace cli
} // namespace lps
