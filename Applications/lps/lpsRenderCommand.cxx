// lps render: a picture of a point array's colour map.
#include "lpsArguments.h"
#include "lpsCommandOptions.h"
#include "lpsCommands.h"
#include "lpsMeshIO.h"
#include "lpsOutputPaths.h"
#include "lpsRender.h"
#include "lpsSteps.h"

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
const CommandSpec RenderCommand = { "render", "IN -o OUT.png [options]",
  "A picture of a point array's colour map (offscreen; needs an X display: xvfb-run -a).",
  with(
    { { "--output", "OUT.png", "the picture (required, .png)" },
      { "--array", "NAME", "the point array shown (default LPS)" },
      { "--level", "K", "its component, 1..components; of a robust LPS its level k, S_k+ + S_k-, 1..16 (default 1)" },
      { "--size", "WxH", "picture size in pixels, 16..8192 each (default 800x600)" }, PictureOptions[1] },
    CommonOptionSpecs),
  "The mesh is framed whole, seen along -Z with +Y up; the scalar bar has a strip of its own. A label array\n"
  "(SegmentId, or any one-component integer array) is drawn by category, its values listed as the legend.\n" };

} // namespace

int runRender(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, RenderCommand);
  requireInputAndOutput(args, "render", { ".png" });
  RenderOptions render;
  render.arrayName = args.get("--array").value_or("LPS");
  render.component = args.integer("--level", 1) - 1;
  render.clipPercent = clipPercent(args);
  pictureSize(args, 16, 8192, render.width, render.height);
  requireDisplay("render");
  setUpThreads(args);
  vtkSmartPointer<vtkPolyData> mesh = readMesh(args.positional[0]);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  const std::string outputPath = *args.get("--output");
  if (!renderColorMap(mesh, render, outputPath))
  {
    return EXIT_FAILURE;
  }
  vtkDataArray* shown = mesh->GetPointData()->GetArray(render.arrayName.c_str());
  const bool oneComponent = shown && shown->GetNumberOfComponents() == 1;
  const bool robustLevel = render.arrayName == "LPS" && hasRobustSignature(mesh);
  reportWritten(outputPath,
    render.arrayName +
      (oneComponent ? "" : (robustLevel ? " level " : " component ") + std::to_string(render.component + 1)) + ", " +
      std::to_string(render.width) + "x" + std::to_string(render.height));
  return EXIT_SUCCESS;
}

} // namespace cli
} // namespace lps
