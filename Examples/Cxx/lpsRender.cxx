#include "lpsRender.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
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

  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New(); // smooth shading
  normals->SetInputData(mesh);
  normals->SplittingOff();
  normals->Update();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(normals->GetOutputPort());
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

  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetInterpolationToGouraud();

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

  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->AddActor(actor);
  renderer->AddActor2D(bar);
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.2);

  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0); // identical pixels run to run, for the regression test
  window->SetSize(options.width, options.height);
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

} // namespace cli
} // namespace lps
