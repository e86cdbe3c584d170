// lps signature: the 3DLPS of a mesh (point array LPS), optionally its picture.
#include "lpsArguments.h"
#include "lpsCommandOptions.h"
#include "lpsCommands.h"
#include "lpsMeshIO.h"
#include "lpsOutputPaths.h"
#include "lpsRender.h"
#include "lpsSteps.h"
#include "vtkLaplacianPyramidSignature.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cstdio>
#include <cstdlib>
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
const CommandSpec SignatureCommand = { "signature", "IN -o OUT.vtp [options]",
  "The 3D Laplacian Pyramid Signature, point array LPS: by default the robust signature (16 levels, S_k+ and S_k- "
  "each); with --paper the paper's, one component |delta_k| per level.",
  with(with({ MeshOutput, PrecisionOption,
              { "--delta", "", "also write the delta_k vectors as point array LPSDelta (default off)" },
              { "--png-level", "K", "the level the --png picture shows, 1..levels (default 1)" }, TimingOption },
         with(SignatureOptionSpecs, PictureOptions)),
    CommonOptionSpecs),
  "IN: .off .ply .obj .stl .vtk .vtp\n" };

} // namespace

int runSignature(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, SignatureCommand);
  requireInputAndOutput(args, "signature", MeshOutputExtensions);
  if (const auto png = args.get("--png"))
  {
    checkOutputPath(*png, "--png", { ".png" });
  }
  vtkSmartPointer<vtkLaplacianPyramidSignature> filter = signatureFilter(args);
  filter->SetOutputDeltaCoordinates(args.flag("--delta"));
  const int pngLevel = args.integer("--png-level", 1);
  // The robust signature's picture shows level k as S_k+ + S_k- (renderColorMap): its levels, not its components.
  const int levels = filter->GetRobust() ? filter->GetRobustNumberOfLevels() : filter->GetNumberOfLevels();
  if ((args.get("--png") || args.get("--png-level")) && (pngLevel < 1 || pngLevel > levels))
  {
    throw UsageError("--png-level must be in 1.." + std::to_string(levels));
  }
  const double clip = clipPercent(args);
  if (args.get("--png"))
  {
    requireDisplay("--png");
  }
  setUpThreads(args);

  StageTimer timer(args.flag("--timing"));
  vtkSmartPointer<vtkPolyData> mesh = readInput(args, timer);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  filter->SetInputData(mesh);
  if (!updateReportingErrors(filter))
  {
    std::cerr << "lps: error: the signature of '" << args.positional[0] << "' failed\n";
    return EXIT_FAILURE;
  }
  timer.stage(
    "signature", { { "operator build", filter->GetOperatorBuildSeconds() }, { "levels", filter->GetLevelsSeconds() } });
  vtkPolyData* output = filter->GetOutput();
  if (output->GetNumberOfPoints() == 0)
  {
    std::cerr << "lps: error: '" << args.positional[0] << "' gave no signature (no triangles?)\n";
    return EXIT_FAILURE;
  }
  if (!writeOutputMesh(output, args))
  {
    return EXIT_FAILURE;
  }
  timer.stage("write");
  if (const auto png = args.get("--png"))
  {
    RenderOptions render;
    render.component = pngLevel - 1;
    render.clipPercent = clip;
    if (!renderColorMap(output, render, *png))
    {
      return EXIT_FAILURE;
    }
    reportWritten(*png, "LPS level " + std::to_string(pngLevel));
    timer.stage("render");
  }
  timer.total();
  return EXIT_SUCCESS;
}

} // namespace cli
} // namespace lps
