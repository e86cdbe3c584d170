// lps context: Context 3DLPS (point array ContextLPS), the signature first when the mesh has none.
#include "lpsArguments.h"
#include "lpsCommandOptions.h"
#include "lpsCommands.h"
#include "lpsMeshIO.h"
#include "lpsOutputPaths.h"
#include "lpsRender.h"
#include "lpsSteps.h"
#include "vtkContextSignature.h"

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
const CommandSpec ContextCommand = { "context", "IN -o OUT.vtp [options]",
  "Context 3DLPS: point array ContextLPS, the signature averaged over each BFS ring 0..nr (LPS computed first "
  "when IN has none).",
  with(with({ MeshOutput, PrecisionOption }, RingsOption),
    with(SignatureOptionSpecs, with({ TimingOption }, CommonOptionSpecs))),
  "" };

} // namespace

const CommandSpec& contextCommand()
{
  return ContextCommand;
}

int runContext(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, ContextCommand);
  requireInputAndOutput(args, "context", MeshOutputExtensions);
  checkSignatureOptions(args);
  if (args.integer("--rings", vtkContextSignature::DefaultNumberOfRings) < 0)
  {
    throw UsageError("--rings expects >= 0, got " + *args.get("--rings"));
  }
  setUpThreads(args);
  StageTimer timer(args.flag("--timing"));
  vtkSmartPointer<vtkPolyData> mesh = readInput(args, timer);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkPolyData> result = withContext(mesh, args, args.positional[0], &timer);
  if (!result || !writeOutputMesh(result, args))
  {
    return EXIT_FAILURE;
  }
  timer.stage("write");
  timer.total();
  return EXIT_SUCCESS;
}

} // namespace cli
} // namespace lps
