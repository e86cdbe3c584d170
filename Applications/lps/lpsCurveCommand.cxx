// lps curve MESH --point I [--point J ...] [-o OUT.csv] [--png OUT.png] [--array LPS] [--size 800x500]
//           [signature options]
//
// vtkSignatureCurves on the mesh (its LPS computed first, with the signature options, when it has none): one row
// per level, one column per point. The plot is a VTK line chart rendered offscreen.
#include "lpsCurveCommand.h"

#include "lpsArguments.h"
#include "lpsCommandOptions.h"
#include "lpsMeshIO.h"
#include "lpsOutputPaths.h"
#include "lpsRender.h"
#include "lpsSteps.h"

#include "CategoricalPalette.h"

#include "vtkSignatureCurves.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace lps
{
namespace cli
{
namespace
{

const CommandSpec CurveCommand = { "curve", "MESH --point I [--point J ...] [options]",
  "The signature of chosen points as curves over the levels (the paper's Figs. 3-4): a CSV table on stdout, one "
  "row per level and one column per point, and with --png a line chart. LPS is computed first when MESH has none.",
  with(
    with({ { "--point", "ID", "a point whose curve is shown, 0..points-1; give --point several times (required)" },
           { "--output", "OUT.csv", "also write the table to a CSV file" },
           { "--array", "NAME", "the point signature plotted: LPS, or HKS, WKS, ... when MESH has it (default LPS)" },
           { "--png", "OUT.png", "also plot the curves, one labelled line per point (needs an X display)" },
           { "--size", "WxH", "the plot's size in pixels, 200..8192 each (default 800x500)" } },
      SignatureOptionSpecs),
    CommonOptionSpecs),
  "", { "--point" } };

/// The table as CSV: level, then one column per point (point_<id>).
std::string csvOf(vtkTable* table)
{
  std::ostringstream csv;
  csv << "level";
  for (vtkIdType c = 1; c < table->GetNumberOfColumns(); ++c)
  {
    std::string name = table->GetColumnName(c); // "Point <id>"
    csv << ",point_" << name.substr(name.find(' ') + 1);
  }
  csv << "\n" << std::setprecision(10);
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    csv << table->GetValue(r, 0).ToInt();
    for (vtkIdType c = 1; c < table->GetNumberOfColumns(); ++c)
    {
      csv << "," << table->GetValue(r, c).ToDouble();
    }
    csv << "\n";
  }
  return csv.str();
}

/// The line chart of the table, rendered offscreen to a PNG; false (message on stderr) on failure.
bool plotCurves(vtkTable* table, const std::string& arrayName, const std::string& meshName, bool robust, int width,
  int height, const std::string& pngPath)
{
  auto view = vtkSmartPointer<vtkContextView>::New();
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetMultiSamples(0);
  view->GetRenderWindow()->SetSize(width, height);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  auto chart = vtkSmartPointer<vtkChartXY>::New();
  view->GetScene()->AddItem(chart);
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart->SetTitle(arrayName + " of " + meshName);
  chart->GetTitleProperties()->SetFontSize(16);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(robust ? "component (S1+, S1-, S2+, ...)" : "level k");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(arrayName == "LPS" ? "S_k = |delta_k|" : arrayName);
  chart->GetAxis(vtkAxis::BOTTOM)->SetRange(1.0, static_cast<double>(std::max<vtkIdType>(2, table->GetNumberOfRows())));
  chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
  // The project's categorical palette, one colour per point.
  for (vtkIdType c = 1; c < table->GetNumberOfColumns(); ++c)
  {
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, c);
    line->SetLabel(std::string("point ") + std::string(table->GetColumnName(c)).substr(6));
    const double* rgb = categoricalColor(static_cast<int>(c - 1));
    line->SetColor(static_cast<unsigned char>(255 * rgb[0] + 0.5), static_cast<unsigned char>(255 * rgb[1] + 0.5),
      static_cast<unsigned char>(255 * rgb[2] + 0.5), 255);
    line->SetWidth(2.0);
  }
  return writeWindowPNG(view->GetRenderWindow(), pngPath);
}
/// The ids of the --point options, each an integer >= 0 (their range is checked on the mesh once read).
std::vector<long long> pointIds(const std::vector<std::string>& texts)
{
  std::vector<long long> points;
  for (const std::string& text : texts)
  {
    Arguments one;
    one.options["--point"] = text;
    const int id = one.integer("--point", 0);
    if (id < 0)
    {
      throw UsageError("--point expects a point id >= 0, got " + text);
    }
    points.push_back(id);
  }
  return points;
}
/// Each id a point of the mesh.
void checkPointsOf(vtkPolyData* mesh, const std::vector<long long>& points)
{
  for (const long long id : points)
  {
    if (id >= mesh->GetNumberOfPoints())
    {
      throw UsageError("--point expects a point of the mesh, 0.." + std::to_string(mesh->GetNumberOfPoints() - 1) +
        ", got " + std::to_string(id));
    }
  }
}
} // namespace

int runCurve(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, CurveCommand);
  const std::vector<std::string> pointTexts = args.all("--point");
  if (args.positional.size() != 1 || pointTexts.empty())
  {
    throw UsageError("curve needs one mesh and at least one --point ID");
  }
  const std::vector<long long> points = pointIds(pointTexts);
  if (const auto csv = args.get("--output"))
  {
    checkOutputPath(*csv, "-o", { ".csv" });
  }
  int width = 800, height = 500;
  pictureSize(args, 200, 8192, width, height);
  if (const auto png = args.get("--png"))
  {
    checkOutputPath(*png, "--png", { ".png" });
    requireDisplay("--png");
  }
  checkSignatureOptions(args);
  const std::string arrayName = args.get("--array").value_or("LPS");
  setUpThreads(args);

  vtkSmartPointer<vtkPolyData> mesh = readMesh(args.positional[0]);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  checkPointsOf(mesh, points);
  if (arrayName == "LPS" && !(mesh = withSignature(mesh, args, args.positional[0])))
  {
    return EXIT_FAILURE;
  }
  if (!mesh->GetPointData()->GetArray(arrayName.c_str()))
  {
    std::cerr << "lps: error: '" << args.positional[0] << "' has no point array '" << arrayName
              << "' (lps hks or lps wks writes HKS or WKS)\n";
    return EXIT_FAILURE;
  }
  auto curves = vtkSmartPointer<vtkSignatureCurves>::New();
  curves->SetInputData(mesh);
  curves->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, arrayName.c_str());
  for (const long long id : points)
  {
    curves->AddPointId(id);
  }
  if (!updateReportingErrors(curves))
  {
    std::cerr << "lps: error: the curves of '" << args.positional[0] << "' failed\n";
    return EXIT_FAILURE;
  }
  vtkTable* table = curves->GetOutput();
  const std::string csv = csvOf(table);
  std::cout << csv << std::flush;
  const auto path = args.get("--output");
  if (path &&
    !writeTextFile(*path, csv,
      std::to_string(table->GetNumberOfRows()) + " levels of " + std::to_string(table->GetNumberOfColumns() - 1) +
        " points"))
  {
    return EXIT_FAILURE;
  }
  if (const auto png = args.get("--png"))
  {
    const bool robustLPS = arrayName == "LPS" && hasRobustSignature(mesh);
    const std::string name = std::filesystem::path(args.positional[0]).filename().string();
    if (!plotCurves(table, arrayName, name, robustLPS, width, height, *png))
    {
      return EXIT_FAILURE;
    }
    reportWritten(*png, "a line per point");
  }
  return EXIT_SUCCESS;
}

} // namespace cli
} // namespace lps
