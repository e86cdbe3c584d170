// lps bestview IN -o OUT.png [--function level|ranksum|array] [--level 1] [--array NAME] [--component 0]
//              [--views 42] [--exhaustive] [--size 512] [--view-angle 30] [--tolerance 0.5] [--json OUT.json]
//              [--vtp OUT.vtp] [--views-vtp OUT.vtp] [signature options]
//
// Computes the signature first (the options of lps signature) when IN has no LPS array and the function needs
// one, runs vtkBestViewSelector and renders its best view, coloured by f, with the filter's camera.
#include "lpsBestViewCommand.h"

#include "lpsCommandOptions.h"

#include "lpsArguments.h"
#include "lpsMeshIO.h"
#include "lpsOutputPaths.h"
#include "lpsRender.h"
#include "lpsSteps.h"

#include "vtkBestViewSelector.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace lps
{
namespace cli
{

namespace
{
void triple(std::ostream& out, vtkFieldData* data, const char* name, double* values)
{
  data->GetArray(name)->GetTuple(0, values);
  out << "[" << values[0] << ", " << values[1] << ", " << values[2] << "]";
}
} // namespace

vtkSmartPointer<vtkBestViewSelector> bestViewSelector(const Arguments& args)
{
  const int function = args.choice("--function",
    { { "level", vtkBestViewSelector::VIEW_FUNCTION_LEVEL }, { "ranksum", vtkBestViewSelector::VIEW_FUNCTION_RANK_SUM },
      { "array", vtkBestViewSelector::VIEW_FUNCTION_ARRAY } },
    vtkBestViewSelector::VIEW_FUNCTION_LEVEL);
  if (function == vtkBestViewSelector::VIEW_FUNCTION_ARRAY && !args.get("--array"))
  {
    throw UsageError("--function array needs --array NAME");
  }
  auto selector = vtkSmartPointer<vtkBestViewSelector>::New();
  selector->SetViewFunction(function);
  selector->SetLevel(args.integer("--level", 1));
  selector->SetArrayComponent(args.integer("--component", 0));
  selector->SetNumberOfCandidateViews(args.integer("--views", vtkBestViewSelector::DefaultNumberOfCandidateViews));
  selector->SetExhaustive(args.flag("--exhaustive"));
  selector->SetImageSize(args.integer("--size", vtkBestViewSelector::DefaultImageSize));
  selector->SetViewAngle(args.number("--view-angle", vtkBestViewSelector::DefaultViewAngle));
  selector->SetSearchTolerance(args.number("--tolerance", vtkBestViewSelector::DefaultSearchTolerance));
  selector->SetVisibility(args.choice("--visibility",
    { { "auto", vtkBestViewSelector::VISIBILITY_AUTOMATIC }, { "id-buffer", vtkBestViewSelector::VISIBILITY_ID_BUFFER },
      { "ray-cast", vtkBestViewSelector::VISIBILITY_RAY_CAST } },
    vtkBestViewSelector::VISIBILITY_AUTOMATIC));
  if (const auto name = args.get("--array"))
  {
    selector->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name->c_str());
  }
  // --up: auto (from the mesh), an axis (the camera rolled so that it is up), or none (the principal axis).
  const int up = args.choice("--up",
    { { "auto", 0 }, { "x", 1 }, { "y", 2 }, { "z", 3 }, { "-x", 4 }, { "-y", 5 }, { "-z", 6 }, { "none", 7 } }, 0);
  if (up == 0)
  {
    selector->SetUpMode(vtkBestViewSelector::UP_AUTOMATIC);
  }
  else if (up == 7)
  {
    selector->SetUpMode(vtkBestViewSelector::UP_PRINCIPAL_AXIS);
  }
  else
  {
    double axis[3] = { 0.0, 0.0, 0.0 };
    axis[(up - 1) % 3] = up <= 3 ? 1.0 : -1.0;
    selector->SetUpMode(vtkBestViewSelector::UP_REFERENCE);
    selector->SetReferenceUp(axis);
  }
  selector->SetViewsFromAbove(args.choice("--viewpoints", { { "above", 1 }, { "all", 0 } }, 1) == 1);
  return selector;
}

bool renderBestView(vtkBestViewSelector* selector, const std::string& pngPath)
{
  vtkPolyData* output = selector->GetOutput(0);
  vtkFieldData* field = output->GetFieldData();
  RenderOptions render;
  render.arrayName = "ViewFunction";
  render.height = selector->GetImageSize();
  render.width = 3 * render.height / 2; // room for the scalar bar beside the mesh (the view angle is vertical)
  switch (selector->GetViewFunction())
  {
    case vtkBestViewSelector::VIEW_FUNCTION_LEVEL:
      render.title = "LPS level " + std::to_string(selector->GetLevel());
      break;
    case vtkBestViewSelector::VIEW_FUNCTION_RANK_SUM:
      render.title = "LPS rank sum";
      break;
    default:
      render.title = selector->GetInputArrayInformation(0)->Get(vtkDataObject::FIELD_NAME());
  }
  render.useCamera = true;
  field->GetArray("BestViewPosition")->GetTuple(0, render.cameraPosition);
  field->GetArray("BestViewFocalPoint")->GetTuple(0, render.cameraFocalPoint);
  field->GetArray("BestViewUp")->GetTuple(0, render.cameraViewUp);
  render.cameraViewAngle = field->GetArray("BestViewAngle")->GetTuple1(0);
  return renderColorMap(output, render, pngPath);
}

std::string bestViewCamera(vtkBestViewSelector* selector)
{
  vtkFieldData* field = selector->GetOutput(0)->GetFieldData();
  double p[3];
  std::ostringstream camera;
  camera << std::setprecision(10);
  camera << "\"position\": ";
  triple(camera, field, "BestViewPosition", p);
  camera << ", \"focal_point\": ";
  triple(camera, field, "BestViewFocalPoint", p);
  camera << ", \"up\": ";
  triple(camera, field, "BestViewUp", p);
  return camera.str();
}

std::string bestViewJson(vtkBestViewSelector* selector)
{
  vtkFieldData* field = selector->GetOutput(0)->GetFieldData();
  std::ostringstream json;
  json << std::setprecision(12) << "{" << bestViewCamera(selector) << ", \"reference_up\": ";
  double up[3];
  triple(json, field, "BestViewReferenceUp", up);
  json << ", \"viewpoints\": \"" << (selector->GetViewsFromAbove() ? "above" : "all") << "\""
       << ", \"view_angle\": " << field->GetArray("BestViewAngle")->GetTuple1(0)
       << ", \"score\": " << field->GetArray("BestViewScore")->GetTuple1(0) << ", \"visibility\": \""
       << (selector->GetVisibilityUsed() == vtkBestViewSelector::VISIBILITY_RAY_CAST ? "ray cast" : "ID buffer") << "\""
       << ", \"views_evaluated\": " << selector->GetViewsEvaluated()
       << ", \"seconds\": " << selector->GetSearchSeconds() << "}\n";
  return json.str();
}

const CommandSpec BestViewCommand = { "bestview", "IN -o OUT.png [options]",
  "The view that shows the most information U(P) = sum f(v) over the vertices visible from P, rendered offscreen "
  "coloured by f (needs an X display: xvfb-run -a). LPS is computed first when f needs it and IN has none.",
  with(
    with({ { "--output", "OUT.png", "the picture of the best view (required, .png)" },
           { "--function", "level|ranksum|array",
             "f: one LPS level, the rank sum of all levels, or a point "
             "array (default level)" },
           { "--level", "H", "the LPS level of --function level, 1..levels (default 1)" },
           { "--array", "NAME", "the point array of --function array" },
           { "--component", "C", "its 0-based component (default 0)" },
           { "--views", "N",
             "evenly spread starting views, 1..100000 (default " +
               shownDefault(vtkBestViewSelector::DefaultNumberOfCandidateViews) + ")" },
           { "--exhaustive", "", "score 2562 evenly spread views, no refinement (the reference; slower)" },
           { "--size", "PX",
             "side of the offscreen image views are scored on, 16..4096 (default " +
               shownDefault(vtkBestViewSelector::DefaultImageSize) + ")" },
           { "--view-angle", "DEG",
             "the camera's view angle in degrees, in (0, 180) (default " +
               shownDefault(vtkBestViewSelector::DefaultViewAngle) + ")" },
           { "--tolerance", "DEG",
             "the search stops refining below this angle, > 0 (default " +
               shownDefault(vtkBestViewSelector::DefaultSearchTolerance) + ")" },
           { "--visibility", "auto|id-buffer|ray-cast",
             "which vertices a view sees: exact ray cast, or an offscreen ID buffer; auto = the ray cast up to "
             "1,000 vertices, the ID buffer above (default auto)" },
           { "--up", "auto|x|y|z|-x|-y|-z|none",
             "the direction that is up in the picture: auto = +Z when the mesh is shallowest along Y, else +Y; an "
             "axis; none = the principal axis nearest +Y, not levelled (default auto)" },
           { "--viewpoints", "above|all",
             "views from the up side of the mesh's centre only, or from the whole sphere (the paper's search; "
             "2.9% more U on average) (default above)" },
           { "--json", "OUT.json", "also write the camera, U and the search's counts as JSON" },
           { "--vtp", "OUT.vtp", "also write the mesh with Visible and ViewFunction" }, lps::cli::PrecisionOption,
           { "--views-vtp", "OUT.vtp", "also write the scored views as points with their U" }, lps::cli::TimingOption },
      SignatureOptionSpecs),
    CommonOptionSpecs),
  "" };

namespace
{
/// -o, --json, --vtp and --views-vtp, checked before any work.
void checkBestViewOutputPaths(const Arguments& args)
{
  checkOutputPath(*args.get("--output"), "-o", { ".png" });
  if (const auto json = args.get("--json"))
  {
    checkOutputPath(*json, "--json", {});
  }
  for (const char* option : { "--vtp", "--views-vtp" })
  {
    if (const auto path = args.get(option))
    {
      checkOutputPath(*path, option, MeshOutputExtensions);
    }
  }
}

/// The camera, U and the search's pace on stdout.
void printBestView(vtkBestViewSelector* selector)
{
  vtkFieldData* field = selector->GetOutput(0)->GetFieldData();
  const int views = selector->GetViewsEvaluated();
  const double seconds = selector->GetSearchSeconds();
  std::cout << std::setprecision(10) << "best view: {" << bestViewCamera(selector) << "}, view angle "
            << field->GetArray("BestViewAngle")->GetTuple1(0) << " deg\n"
            << "U = " << field->GetArray("BestViewScore")->GetTuple1(0) << " (" << views << " views in "
            << std::setprecision(3) << seconds << " s, " << views / std::max(seconds, 1e-9) << " views/s)\n"
            << std::flush;
}

/// --json, --vtp and --views-vtp; false after an error on stderr.
bool writeBestViewFiles(vtkBestViewSelector* selector, const Arguments& args)
{
  const auto json = args.get("--json");
  if (json && !writeTextFile(*json, bestViewJson(selector), "the best view's camera and U"))
  {
    return false;
  }
  if (const auto vtp = args.get("--vtp"))
  {
    if (!writePolyData(selector->GetOutput(0), *vtp))
    {
      return false;
    }
    reportWritten(*vtp, meshContents(selector->GetOutput(0), *vtp));
  }
  if (const auto vtp = args.get("--views-vtp"))
  {
    if (!writePolyData(selector->GetOutput(1), *vtp))
    {
      return false;
    }
    reportWritten(*vtp, std::to_string(selector->GetOutput(1)->GetNumberOfPoints()) + " scored views");
  }
  return true;
}
} // namespace

const CommandSpec& bestViewCommand()
{
  return BestViewCommand;
}

int runBestView(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, BestViewCommand);
  if (args.positional.size() != 1 || !args.get("--output"))
  {
    throw UsageError("bestview needs one input mesh and -o OUT.png");
  }
  checkBestViewOutputPaths(args);
  vtkSmartPointer<vtkBestViewSelector> selector = bestViewSelector(args);
  checkSignatureOptions(args);
  requireDisplay("bestview");
  setUpThreads(args);

  StageTimer timer(args.flag("--timing"));
  vtkSmartPointer<vtkPolyData> mesh = readInput(args, timer);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  if (selector->GetViewFunction() != vtkBestViewSelector::VIEW_FUNCTION_ARRAY && !mesh->GetPointData()->GetArray("LPS"))
  {
    if (!(mesh = withSignature(mesh, args, args.positional[0])))
    {
      return EXIT_FAILURE;
    }
    timer.stage("signature");
  }
  selector->SetInputData(mesh);
  if (!updateToNonEmptyOutput(selector, std::string("best-view selection on '") + args.positional[0] + "'"))
  {
    return EXIT_FAILURE;
  }
  timer.stage("best view");
  if (!renderBestView(selector, *args.get("--output")))
  {
    return EXIT_FAILURE;
  }
  timer.stage("render");

  printBestView(selector);
  reportWritten(*args.get("--output"), "the best view, coloured by f");
  if (!writeBestViewFiles(selector, args))
  {
    return EXIT_FAILURE;
  }
  timer.total();
  return EXIT_SUCCESS;
}

} // namespace cli
} // namespace lps
