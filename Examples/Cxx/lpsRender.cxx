#include "lpsRender.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkCellData.h>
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
#include <cstdlib>
#include <cmath>
#include <iostream>
#include <vector>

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
  double lo = percentile(values, options.lowPercentile);
  double hi = percentile(values, options.highPercentile);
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
  bar->SetTitle(title.c_str());
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%.2e");
  bar->SetMaximumWidthInPixels(120);
  bar->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
  bar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
  bar->GetTitleTextProperty()->ShadowOff();
  bar->GetLabelTextProperty()->ShadowOff();
  return renderToPNG(mapper, mesh, bar, options.width, options.height, pngPath, options.useCamera ? &options : nullptr);
}

bool renderCellCategories(vtkPolyData* mesh, const std::string& cellArrayName, int width, int height,
  const std::string& pngPath)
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
  const double radius = 0.5 * std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
                          (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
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

  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->AddActor(actor);
  if (overlay)
  {
    renderer->AddActor2D(overlay);
  }
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.2);
  if (camera) // lps bestview: the camera of the chosen view, as the filter placed it
  {
    vtkCamera* active = renderer->GetActiveCamera();
    active->SetPosition(camera->cameraPosition);
    active->SetFocalPoint(camera->cameraFocalPoint);
    active->SetViewUp(camera->cameraViewUp);
    active->SetViewAngle(camera->cameraViewAngle);
    renderer->ResetCameraClippingRange();
  }

  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0); // identical pixels run to run, for the regression test
  window->SetSize(width, height);
  window->AddRenderer(renderer);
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
