// lps match: correspondence candidates of a point by the chi-square distance of Context 3DLPS.
#include "lpsArguments.h"
#include "lpsCommandOptions.h"
#include "lpsCommands.h"
#include "lpsMeshIO.h"
#include "lpsOutputPaths.h"
#include "lpsRender.h"
#include "lpsSteps.h"
#include "vtkContextSignature.h"
#include "vtkSignatureMatcher.h"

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
const CommandSpec MatchCommand = { "match", "TARGET --point ID -o OUT.vtp [options]",
  "Point-correspondence candidates on TARGET for a source point, by the chi-square distance of Context 3DLPS; the "
  "candidate table is printed on stdout (CSV).",
  with(
    with(
      { MeshOutput, PrecisionOption, { "--point", "ID", "the source point, 0..points-1 of the source mesh (required)" },
        { "--source", "SOURCE", "the mesh the source point is on (default: TARGET itself)" },
        { "-k", "K",
          "candidates kept, >= 1 (default " + shownDefault(vtkSignatureMatcher::DefaultNumberOfCandidates) + ")" },
        { "--merge-factor", "F",
          "candidates closer than F x mean edge length merge into one, >= 0 (default " +
            shownDefault(vtkSignatureMatcher::DefaultMergeDistanceFactor) + ")" },
        { "--exclude-radius", "R",
          "on the same mesh, skip the vertices within R x sqrt(area) of the source along edges, so "
          "that the first candidate is a symmetric point, not a neighbour; >= 0, 0 = the source "
          "only (default 0.05)" },
        { "--include-source", "",
          "on the same mesh, the source point may be its own candidate "
          "(nothing is excluded)" },
        { "--handedness", "mirror|own",
          "on the same mesh with the robust signature (the default): match the source's mirror image, so that the "
          "candidates are its "
          "symmetric points, or its own handedness (default mirror)" },
        { "--candidates", "OUT.csv", "also write the candidate table to a CSV file" } },
      RingsOption),
    with(SignatureOptionSpecs, CommonOptionSpecs)),
  "" };

/// The matcher as the options set it (point, -k, --merge-factor, --exclude-radius, --include-source,
/// --handedness), each checked with the output paths, the signature options and --rings; the point's range is
/// checked against the source mesh once read.
vtkSmartPointer<vtkSignatureMatcher> matcherFromArguments(const Arguments& args)
{
  checkOutputPath(*args.get("--output"), "-o", MeshOutputExtensions);
  if (const auto csv = args.get("--candidates"))
  {
    checkOutputPath(*csv, "--candidates", {});
  }
  checkSignatureOptions(args);
  const int rings = args.integer("--rings", vtkContextSignature::DefaultNumberOfRings);
  if (rings < 0)
  {
    throw UsageError("--rings expects >= 0, got " + std::to_string(rings));
  }
  auto matcher = vtkSmartPointer<vtkSignatureMatcher>::New();
  const int wanted = args.integer("-k", vtkSignatureMatcher::DefaultNumberOfCandidates);
  if (wanted < 1)
  {
    throw UsageError("-k expects at least 1 candidate, got " + std::to_string(wanted));
  }
  const double mergeFactor = args.number("--merge-factor", vtkSignatureMatcher::DefaultMergeDistanceFactor);
  const double exclusionRadius = args.number("--exclude-radius", vtkSignatureMatcher::DefaultExclusionRadius);
  if (!(mergeFactor >= 0.0) || !(exclusionRadius >= 0.0))
  {
    throw UsageError(std::string(mergeFactor >= 0.0 ? "--exclude-radius" : "--merge-factor") + " expects >= 0");
  }
  matcher->SetSourcePointId(args.integer("--point", 0));
  matcher->SetNumberOfCandidates(wanted);
  matcher->SetMergeDistanceFactor(mergeFactor);
  matcher->SetIncludeSource(args.flag("--include-source"));
  matcher->SetExclusionRadius(exclusionRadius);
  matcher->SetMirrorHandedness(args.choice("--handedness", { { "mirror", 1 }, { "own", 0 } }, 1) == 1);
  return matcher;
}

/// The candidates as CSV: rank, point id, χ² distance and position.
std::string candidateTable(vtkPolyData* candidates)
{
  std::ostringstream table;
  table << "rank,point_id,chi_square,x,y,z\n";
  for (vtkIdType i = 0; i < candidates->GetNumberOfPoints(); ++i)
  {
    double p[3];
    candidates->GetPoint(i, p);
    table << candidates->GetPointData()->GetArray("Rank")->GetTuple1(i) << ","
          << static_cast<long long>(candidates->GetPointData()->GetArray("PointId")->GetTuple1(i)) << ","
          << std::setprecision(10) << candidates->GetPointData()->GetArray("ChiSquareDistance")->GetTuple1(i) << ","
          << p[0] << "," << p[1] << "," << p[2] << "\n";
  }
  return table.str();
}
} // namespace

int runMatch(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, MatchCommand);
  if (args.positional.size() != 1 || !args.get("--output") || !args.get("--point"))
  {
    throw UsageError("match needs one target mesh, --point ID and -o OUT.vtp");
  }
  // Every option before any work: the matcher's own, then --point against the source mesh as read.
  vtkSmartPointer<vtkSignatureMatcher> matcher = matcherFromArguments(args);
  const int point = matcher->GetSourcePointId();
  const int wanted = matcher->GetNumberOfCandidates();
  const double mergeFactor = matcher->GetMergeDistanceFactor();
  setUpThreads(args);
  vtkSmartPointer<vtkPolyData> target = readMesh(args.positional[0]);
  if (!target)
  {
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkPolyData> source;
  const auto sourcePath = args.get("--source");
  if (sourcePath && !(source = readMesh(*sourcePath)))
  {
    return EXIT_FAILURE;
  }
  const vtkIdType sourcePoints = (source ? source : target)->GetNumberOfPoints();
  if (point < 0 || point >= sourcePoints)
  {
    throw UsageError("--point expects a point of the source mesh, 0.." + std::to_string(sourcePoints - 1) + ", got " +
      std::to_string(point));
  }
  if (!(target = withContext(target, args, args.positional[0])) ||
    (source && !(source = withContext(source, args, *sourcePath))))
  {
    return EXIT_FAILURE;
  }
  matcher->SetInputData(target);
  if (source)
  {
    matcher->SetSourceData(source);
  }
  if (!updateToNonEmptyOutput(matcher, "matching"))
  {
    return EXIT_FAILURE;
  }
  const vtkIdType found = matcher->GetOutput(1)->GetNumberOfPoints();
  if (found < wanted)
  {
    std::cerr << "lps: warning: " << found << " of the " << wanted << " candidates asked for: the other points lie "
              << "within --merge-factor " << mergeFactor << " x the mean edge of a better candidate (or were "
              << "excluded); a smaller --merge-factor keeps more\n";
  }
  if (!writeOutputMesh(matcher->GetOutput(0), args))
  {
    return EXIT_FAILURE;
  }
  const std::string table = candidateTable(matcher->GetOutput(1));
  std::cout << table;
  const auto csv = args.get("--candidates");
  if (csv && !writeTextFile(*csv, table, std::to_string(matcher->GetOutput(1)->GetNumberOfPoints()) + " candidates"))
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

} // namespace cli
} // namespace lps
