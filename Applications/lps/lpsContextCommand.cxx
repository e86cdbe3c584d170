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

int runContext(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, ContextCommand);
  if (args.positional.size() != 1 || !args.get("--output"))
  {
    throw UsageError("context needs one input mesh and -o OUT.vtp");
  }
  checkOutputPath(*args.get("--output"), "-o", MeshOutputExtensions);
  checkSignatureOptions(args);
  if (args.integer("--rings", vtkContextSignature::DefaultNumberOfRings) < 0)
  {
    throw UsageError("--rings expects >= 0, got " + *args.get("--rings"));
  }
  setUpThreads(args);
  StageTimer timer(args.flag("--timing"));
  vtkSmartPointer<vtkPolyData> mesh = readMesh(args.positional[0]);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  timer.stage("read");
  vtkSmartPointer<vtkPolyData> result = withContext(mesh, args, args.positional[0], &timer);
  const std::string outputPath = *args.get("--output");
  if (!result || !writePolyData(result, outputPath))
  {
    return EXIT_FAILURE;
  }
  reportWritten(outputPath, meshContents(result, outputPath));
  timer.stage("write");
  timer.total();
  return EXIT_SUCCESS;
}

} // namespace cli
} // namespace lps
