// lps segment: label-swop segmentation into n segments (cell array SegmentId), its .seg file and picture.
#include "lpsArguments.h"
#include "lpsCommandOptions.h"
#include "lpsCommands.h"
#include "lpsMeshIO.h"
#include "lpsOutputPaths.h"
#include "lpsRender.h"
#include "lpsSteps.h"
#include "vtkLabelSwopSegmentation.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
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
const CommandSpec SegmentCommand = { "segment", "IN -n N -o OUT.vtp [options]",
  "Label-swop segmentation into N segments: cell array SegmentId (LPS levels 1..h computed first when IN has "
  "none).",
  with(with({ MeshOutput, PrecisionOption, { "-n", "N", "the segments wanted, >= 1 (required)" },
              { "--level", "H",
                "with the paper's signature (--paper): h, the level used, 1..levels (default " +
                  shownDefault(vtkLabelSwopSegmentation::DefaultLevel) + ")" },
              { "--robust-level", "K",
                "with the robust signature (the default): its level k used, S_k+ + S_k-, 1..16 (default " +
                  shownDefault(vtkLabelSwopSegmentation::DefaultRobustLevel) + ", cross-validated)" },
              { "--rings", "NR",
                "ring radius of the variation and density, >= 0 (default " +
                  shownDefault(vtkLabelSwopSegmentation::DefaultNumberOfRings) + ")" },
              { "--density-sigma", "S", "sigma of the density kernel, >= 0; 0 = the signature's sigma (default 0)" },
              { "--exemplars", "minima|maxima", "where segments start (default minima)" },
              { "--merge", "ward|boundary", "how segments merge down to N (default ward)" },
              { "--crease-weight", "C",
                "adds C x the boundary's mean concave angle to the ward cost, >= 0; 0 = off (default " +
                  shownDefault(vtkLabelSwopSegmentation::DefaultCreaseWeight) + ", cross-validated)" },
              { "--crease-factor", "W",
                "multiplies the ward cost by (1 + W x the boundary's mean concave angle / the mean over all "
                "boundaries) / (1 + W), so that creases count in proportion, >= 0; 0 = off (default " +
                  shownDefault(vtkLabelSwopSegmentation::DefaultCreaseFactor) + ", cross-validated)" },
              { "--short-cut", "P",
                "the short-cut rule: the ward cost x (sqrt(smaller vertex count) / boundary length)^P, so that parts "
                "joined by a narrow neck (legs, handles) merge last, >= 0; 0 = off (default " +
                  shownDefault(vtkLabelSwopSegmentation::DefaultShortCutExponent) + ", cross-validated)" },
              { "--limbs", "K",
                "up to K limbs (legs, tails, fingers, handles: each protrusion up to where it widens into the body, "
                "found by geodesic distances) are kept apart by the ward merge, never more than N - 1, 0..63; 0 = "
                "off (default " +
                  shownDefault(vtkLabelSwopSegmentation::DefaultMaximumLimbs) + ", cross-validated)" },
              { "--boundary-reach", "R",
                "boundaries may move up to R x sqrt(area) to short, concave paths, 0..1; 0 = off (default " +
                  shownDefault(vtkLabelSwopSegmentation::DefaultBoundaryReach) + ")" },
              { "--boundary-smoothness", "K",
                "cost of boundary length against moving it, > 0 (default " +
                  shownDefault(vtkLabelSwopSegmentation::DefaultBoundarySmoothness) + ")" },
              { "--islands", "absorb|keep",
                "absorb: each segment one edge-connected piece of faces; keep: cells take "
                "their points' majority (default absorb)" },
              { "--seg", "OUT.seg", "also write the segment of each face, one per line" },
              { "--png", "OUT.png", "also render the segments (needs an X display)" }, TimingOption },
         SignatureOptionSpecs),
    CommonOptionSpecs),
  "--levels defaults to h here: levels above h do not enter the segmentation.\n" };

/// -o, --seg and --png: where each goes, checked before any work.
void checkOutputPaths(const Arguments& args)
{
  checkOutputPath(*args.get("--output"), "-o", MeshOutputExtensions);
  if (const auto seg = args.get("--seg"))
  {
    checkOutputPath(*seg, "--seg", {});
  }
  if (const auto png = args.get("--png"))
  {
    checkOutputPath(*png, "--png", { ".png" });
  }
}

/// The segmented mesh (-o) and, with --seg, the segment of each face; false after an error on stderr.
bool writeSegmentation(vtkPolyData* output, const Arguments& args)
{
  if (!writeOutputMesh(output, args))
  {
    return false;
  }
  if (const auto segPath = args.get("--seg"))
  {
    if (!writeSegmentFile(output, *segPath))
    {
      return false;
    }
    reportWritten(*segPath, "the segment of each of the " + std::to_string(output->GetNumberOfPolys()) + " faces");
  }
  return true;
}

/// "segments N (faces per segment: ...)" on stdout; returns N.
std::size_t printSegmentSizes(vtkDataArray* faceLabels)
{
  std::vector<long long> faces;
  for (vtkIdType f = 0; f < faceLabels->GetNumberOfTuples(); ++f)
  {
    const auto label = static_cast<std::size_t>(faceLabels->GetTuple1(f));
    faces.resize(std::max(faces.size(), label + 1), 0);
    ++faces[label];
  }
  std::cout << "segments " << faces.size() << " (faces per segment:";
  for (const long long count : faces)
  {
    std::cout << " " << count;
  }
  std::cout << ")\n";
  return faces.size();
}
} // namespace

const CommandSpec& segmentCommand()
{
  return SegmentCommand;
}

/// lps segment: label-swop segmentation; the .seg file lists one segment id per face, in the file's face order.
int runSegment(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, SegmentCommand);
  if (args.positional.size() != 1 || !args.get("--output") || !args.get("-n"))
  {
    throw UsageError("segment needs one input mesh, -n SEGMENTS and -o OUT.vtp");
  }
  checkOutputPaths(args);
  vtkSmartPointer<vtkLabelSwopSegmentation> segmentation = segmentationFilter(args);
  checkSignatureOptions(args);
  if (args.get("--level") && args.flag("--robust"))
  {
    throw UsageError("--level picks a level of the paper's signature; with --robust give --robust-level");
  }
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
  // Which signature will be segmented is known before it is computed: the input's, unless an option asks for
  // another (as withSignature decides), else the one asked for.
  if (args.get("--level") && robustSignatureFor(mesh, args))
  {
    throw UsageError(hasRobustSignature(mesh) && !args.flag("--paper")
        ? "'" + args.positional[0] +
          "' holds the robust signature, whose level --robust-level picks; --level picks a level of the paper's"
        : std::string("--level picks a level of the paper's signature: add --paper for it, or give --robust-level "
                      "for the robust signature (the default)"));
  }
  // Levels above h do not enter the segmentation: computing 1..h only halves the default run's time.
  vtkSmartPointer<vtkPolyData> current =
    withSignature(mesh, args, args.positional[0], std::max(1, segmentation->GetLevel()));
  if (!current)
  {
    return EXIT_FAILURE;
  }
  if (current != mesh)
  {
    timer.stage("signature");
  }
  segmentation->SetInputData(current);
  if (!updateToNonEmptyOutput(segmentation, std::string("the segmentation of '") + args.positional[0] + "'"))
  {
    return EXIT_FAILURE;
  }
  timer.stage("segmentation");
  vtkPolyData* output = segmentation->GetOutput();
  if (!writeSegmentation(output, args))
  {
    return EXIT_FAILURE;
  }
  timer.stage("write");
  const std::size_t segments = printSegmentSizes(output->GetCellData()->GetArray("SegmentId"));
  if (const auto png = args.get("--png"))
  {
    if (!renderCellCategories(output, "SegmentId", 800, 600, *png))
    {
      return EXIT_FAILURE;
    }
    reportWritten(*png, std::to_string(segments) + " segments");
    timer.stage("render");
  }
  timer.total();
  return EXIT_SUCCESS;
}

} // namespace cli
} // namespace lps
