// lps: the command-line face of the LaplacianPyramid filters. Every step is a filter of the module; this file
// only parses arguments, reads, runs the pipeline and writes.
#include "lpsArguments.h"
#include "lpsBatchCommand.h"
#include "lpsBestViewCommand.h"
#include "lpsCurveCommand.h"
#include "lpsEvaluateSegmentationCommand.h"
#include "lpsMeshIO.h"
#include "lpsMessages.h"
#include "lpsOutputPaths.h"
#include "lpsRender.h"
#include "lpsSteps.h"

#include "LargePageAllocator.h"

#include "vtkContextSignature.h"
#include "vtkHeatKernelSignature.h"
#include "vtkLabelSwopSegmentation.h"
#include "vtkLaplacianPyramidSignature.h"
#include "vtkSignatureMatcher.h"
#include "vtkWaveKernelSignature.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>

#include <chrono>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#if defined(__linux__)
#include <unistd.h>
#endif

namespace
{

// Every command's options, with what each does, its range and its default: the parser and --help read them.
using lps::cli::CommandSpec;
using lps::cli::CommonOptionSpecs;
using lps::cli::OptionSpec;
using lps::cli::SignatureOptionSpecs;

const OptionSpec MeshOutput = { "--output", "OUT",
  "the output mesh (required): .vtp/.vtk keep every array, .ply/.stl/.obj the geometry" };
const std::vector<OptionSpec> PictureOptions = {
  { "--png", "OUT.png", "also render a picture of the result (needs an X display: xvfb-run -a)" },
  { "--clip", "P", "colour range from the P-th to the (100-P)-th percentile, 0..49; 0 = full range (default 2)" },
};

const CommandSpec SignatureCommand = { "signature", "IN -o OUT.vtp [options]",
  "The 3D Laplacian Pyramid Signature, point array LPS: by default the robust signature (16 levels, S_k+ and S_k- "
  "each); with --paper the paper's, one component |delta_k| per level.",
  lps::cli::with(
    lps::cli::with(
      { MeshOutput, lps::cli::PrecisionOption,
        { "--delta", "", "also write the delta_k vectors as point array LPSDelta (default off)" },
        { "--png-level", "K", "the level the --png picture shows, 1..levels (default 1)" }, lps::cli::TimingOption },
      lps::cli::with(SignatureOptionSpecs, PictureOptions)),
    CommonOptionSpecs),
  "IN: .off .ply .obj .stl .vtk .vtp\n" };

const std::vector<OptionSpec> RingsOption = { { "--rings", "NR",
  "Context: average the signature over scales 0..NR, >= 0 (default " +
    lps::cli::shownDefault(vtkContextSignature::DefaultRobustNumberOfScales) +
    "): heat-average scales of the robust signature, BFS hop rings of the paper's (default " +
    lps::cli::shownDefault(vtkContextSignature::DefaultNumberOfRings) + ")" } };

const CommandSpec ContextCommand = { "context", "IN -o OUT.vtp [options]",
  "Context 3DLPS: point array ContextLPS, the signature averaged over each BFS ring 0..nr (LPS computed first "
  "when IN has none).",
  lps::cli::with(lps::cli::with({ MeshOutput, lps::cli::PrecisionOption }, RingsOption),
    lps::cli::with(SignatureOptionSpecs, lps::cli::with({ lps::cli::TimingOption }, CommonOptionSpecs))),
  "" };

const CommandSpec MatchCommand = { "match", "TARGET --point ID -o OUT.vtp [options]",
  "Point-correspondence candidates on TARGET for a source point, by the chi-square distance of Context 3DLPS; the "
  "candidate table is printed on stdout (CSV).",
  lps::cli::with(
    lps::cli::with(
      { MeshOutput, lps::cli::PrecisionOption,
        { "--point", "ID", "the source point, 0..points-1 of the source mesh (required)" },
        { "--source", "SOURCE", "the mesh the source point is on (default: TARGET itself)" },
        { "-k", "K", "candidates kept, >= 1 (default 3)" },
        { "--merge-factor", "F", "candidates closer than F x mean edge length merge into one, >= 0 (default 10)" },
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
    lps::cli::with(SignatureOptionSpecs, CommonOptionSpecs)),
  "" };

const std::vector<OptionSpec> SpectralOptions = {
  MeshOutput,
  lps::cli::PrecisionOption,
  { "--eigenpairs", "K", "the K smallest Laplace-Beltrami eigenpairs used, 2..points-1 (default 100)" },
  lps::cli::TimingOption,
};

const CommandSpec HksCommand = { "hks", "IN -o OUT.vtp [options]",
  "The heat kernel signature (the spectral baseline): point array HKS.",
  lps::cli::with(lps::cli::with(SpectralOptions, { { "--times", "T", "diffusion times sampled, >= 1 (default 100)" } }),
    CommonOptionSpecs),
  "" };

const CommandSpec WksCommand = { "wks", "IN -o OUT.vtp [options]",
  "The wave kernel signature (the spectral baseline): point array WKS.",
  lps::cli::with(lps::cli::with(SpectralOptions, { { "--energies", "E", "energies sampled, >= 1 (default 100)" } }),
    CommonOptionSpecs),
  "" };

const CommandSpec SegmentCommand = { "segment", "IN -n N -o OUT.vtp [options]",
  "Label-swop segmentation into N segments: cell array SegmentId (LPS levels 1..h computed first when IN has "
  "none).",
  lps::cli::with(
    lps::cli::with(
      { MeshOutput, lps::cli::PrecisionOption, { "-n", "N", "the segments wanted, >= 1 (required)" },
        { "--level", "H",
          "with the paper's signature (--paper): h, the level used, 1..levels (default " +
            lps::cli::shownDefault(vtkLabelSwopSegmentation::DefaultLevel) + ")" },
        { "--robust-level", "K",
          "with the robust signature (the default): its level k used, S_k+ + S_k-, 1..16 (default " +
            lps::cli::shownDefault(vtkLabelSwopSegmentation::DefaultRobustLevel) + ", cross-validated)" },
        { "--rings", "NR",
          "ring radius of the variation and density, >= 0 (default " +
            lps::cli::shownDefault(vtkLabelSwopSegmentation::DefaultNumberOfRings) + ")" },
        { "--density-sigma", "S", "sigma of the density kernel, >= 0; 0 = the signature's sigma (default 0)" },
        { "--exemplars", "minima|maxima", "where segments start (default minima)" },
        { "--merge", "ward|boundary", "how segments merge down to N (default ward)" },
        { "--crease-weight", "C",
          "adds C x the boundary's mean concave angle to the ward cost, >= 0; 0 = off (default " +
            lps::cli::shownDefault(vtkLabelSwopSegmentation::DefaultCreaseWeight) + ", cross-validated)" },
        { "--short-cut", "P",
          "the short-cut rule: the ward cost x (sqrt(smaller vertex count) / boundary length)^P, so that parts "
          "joined by a narrow neck (legs, handles) merge last, >= 0; 0 = off (default " +
            lps::cli::shownDefault(vtkLabelSwopSegmentation::DefaultShortCutExponent) + ", cross-validated)" },
        { "--boundary-reach", "R",
          "boundaries may move up to R x sqrt(area) to short, concave paths, 0..1; 0 = off (default " +
            lps::cli::shownDefault(vtkLabelSwopSegmentation::DefaultBoundaryReach) + ")" },
        { "--boundary-smoothness", "K",
          "cost of boundary length against moving it, > 0 (default " +
            lps::cli::shownDefault(vtkLabelSwopSegmentation::DefaultBoundarySmoothness) + ")" },
        { "--islands", "absorb|keep",
          "absorb: each segment one edge-connected piece of faces; keep: cells take "
          "their points' majority (default absorb)" },
        { "--seg", "OUT.seg", "also write the segment of each face, one per line" },
        { "--png", "OUT.png", "also render the segments (needs an X display)" }, lps::cli::TimingOption },
      SignatureOptionSpecs),
    CommonOptionSpecs),
  "--levels defaults to h here: levels above h do not enter the segmentation.\n" };

const CommandSpec RenderCommand = { "render", "IN -o OUT.png [options]",
  "A picture of a point array's colour map (offscreen; needs an X display: xvfb-run -a).",
  lps::cli::with(
    { { "--output", "OUT.png", "the picture (required, .png)" },
      { "--array", "NAME", "the point array shown (default LPS)" },
      { "--level", "K", "its component, 1..components; of a robust LPS its level k, S_k+ + S_k-, 1..16 (default 1)" },
      { "--size", "WxH", "picture size in pixels, 16..8192 each (default 800x600)" }, PictureOptions[1] },
    CommonOptionSpecs),
  "The mesh is framed whole, seen along -Z with +Y up; the scalar bar has a strip of its own. A label array\n"
  "(SegmentId, or any one-component integer array) is drawn by category, its values listed as the legend.\n" };

const std::vector<std::string> CommandNames = { "signature", "context", "match", "segment", "bestview", "render",
  "batch", "evaluate-segmentation", "hks", "wks", "curve" };

/// "unknown command 'sig'; did you mean 'signature'? ...": the commands it begins, or one edit or two away.
std::string unknownCommand(const std::string& given)
{
  const auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
    {
      row[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j)
      {
        const std::size_t above = row[j];
        row[j] = std::min({ row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1) });
        diagonal = above;
      }
    }
    return row[b.size()];
  };
  std::vector<std::string> close;
  for (const std::string& name : CommandNames)
  {
    if ((given.size() >= 2 && name.rfind(given, 0) == 0) || distance(given, name) <= 2)
    {
      close.push_back("'" + name + "'");
    }
  }
  std::string text = "unknown command '" + given + "'";
  if (!close.empty())
  {
    text += "; did you mean " + close[0];
    for (std::size_t i = 1; i < close.size(); ++i)
    {
      text += (i + 1 == close.size() ? " or " : ", ") + close[i];
    }
    text += "?";
  }
  return text + " (lps --help lists the commands)";
}

/// lps --help: the commands, a line each.
std::string generalHelp()
{
  std::string text = "usage: lps COMMAND [options]      lps COMMAND --help shows a command's options\n\ncommands:\n";
  const std::vector<std::pair<std::string, std::string>> commands = {
    { SignatureCommand.name, "the 3DLPS of a mesh (point array LPS)" },
    { ContextCommand.name, "Context 3DLPS (point array ContextLPS)" },
    { MatchCommand.name, "correspondence candidates of a point by the chi-square distance of Context 3DLPS" },
    { SegmentCommand.name, "label-swop segmentation into n segments (cell array SegmentId)" },
    { "curve", "the signature of chosen points over the levels, as CSV and a plot" },
    { "bestview", "the view that shows the most of the signature, rendered to PNG" },
    { RenderCommand.name, "a picture of a point array's colour map" },
    { HksCommand.name, "the heat kernel signature (spectral baseline)" },
    { WksCommand.name, "the wave kernel signature (spectral baseline)" },
    { "evaluate-segmentation", "Princeton benchmark scores of a segmentation against human ones" },
    { "batch", "the steps above on every mesh of a folder, resumable, across MPI ranks" },
  };
  for (const auto& [name, line] : commands)
  {
    std::string left = name;
    left.resize(22, ' ');
    text += "  " + left + line + "\n";
  }
  text += "\n  lps --version    the version\n\nMeshes in: .off .ply .obj .stl .vtk .vtp. Out: .vtp .vtk (every array), "
          ".ply .stl .obj (geometry).\nEvery command uses all cores (--threads N) and shows progress on stderr for "
          "long work (--quiet).\n";
  return text;
}

// Shared with the commands in their own files (lpsArguments.h).
using lps::cli::Arguments;
using lps::cli::setUpThreads;
using lps::cli::signatureFilter;
using lps::cli::SignatureOptions;
using lps::cli::StageTimer;
using lps::cli::UsageError;
using lps::cli::with;
using lps::cli::withContext;

using lps::cli::checkOutputPath;
using lps::cli::meshContents;
using lps::cli::MeshOutputExtensions;
using lps::cli::reportWritten;

/// The picture options of a command: --clip in 0..49.
double clipPercent(const Arguments& args)
{
  const double clip = args.number("--clip", 2.0);
  if (!(clip >= 0.0 && clip < 50.0))
  {
    throw UsageError("--clip expects a percentile in 0..49 (0 = full range; default 2)");
  }
  return clip;
}

int runSignature(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, SignatureCommand);
  if (args.positional.size() != 1 || !args.get("--output"))
  {
    throw UsageError("signature needs one input mesh and -o OUT.vtp");
  }
  checkOutputPath(*args.get("--output"), "-o", MeshOutputExtensions);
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
    lps::cli::requireDisplay("--png");
  }
  setUpThreads(args);

  StageTimer timer(args.flag("--timing"));
  vtkSmartPointer<vtkPolyData> mesh = lps::cli::readMesh(args.positional[0]);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  timer.stage("read");
  filter->SetInputData(mesh);
  if (!lps::cli::updateReportingErrors(filter))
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
  const std::string outputPath = *args.get("--output");
  if (!lps::cli::writePolyData(output, outputPath))
  {
    return EXIT_FAILURE;
  }
  reportWritten(outputPath, meshContents(output, outputPath));
  timer.stage("write");
  if (const auto png = args.get("--png"))
  {
    lps::cli::RenderOptions render;
    render.component = pngLevel - 1;
    render.clipPercent = clip;
    if (!lps::cli::renderColorMap(output, render, *png))
    {
      return EXIT_FAILURE;
    }
    reportWritten(*png, "LPS level " + std::to_string(pngLevel));
    timer.stage("render");
  }
  timer.total();
  return EXIT_SUCCESS;
}

/// lps hks / lps wks: the spectral baselines, with the same input and output handling as signature.
int runSpectral(int argc, char** argv, const CommandSpec& command, vtkSpectralSignatureFilter* filter,
  const char* samplesOption, const char* arrayName)
{
  const Arguments args(argc, argv, 2, command);
  if (args.positional.size() != 1 || !args.get("--output"))
  {
    throw UsageError(command.name + " needs one input mesh and -o OUT.vtp");
  }
  checkOutputPath(*args.get("--output"), "-o", MeshOutputExtensions);
  filter->SetNumberOfEigenpairs(args.integer("--eigenpairs", 100));
  filter->SetNumberOfSamples(args.integer(samplesOption, 100));
  if (filter->GetNumberOfEigenpairs() < 2 || filter->GetNumberOfSamples() < 1)
  {
    throw UsageError(filter->GetNumberOfEigenpairs() < 2 ? std::string("--eigenpairs expects at least 2")
                                                         : std::string(samplesOption) + " expects at least 1");
  }
  setUpThreads(args);
  StageTimer timer(args.flag("--timing"));
  vtkSmartPointer<vtkPolyData> mesh = lps::cli::readMesh(args.positional[0]);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  timer.stage("read");
  filter->SetInputData(mesh);
  if (!lps::cli::updateToNonEmptyOutput(filter, command.name + " of '" + args.positional[0] + "'"))
  {
    return EXIT_FAILURE;
  }
  timer.stage(command.name.c_str());
  const std::string outputPath = *args.get("--output");
  if (!lps::cli::writePolyData(filter->GetOutput(), outputPath))
  {
    return EXIT_FAILURE;
  }
  reportWritten(outputPath, meshContents(filter->GetOutput(), outputPath));
  timer.stage("write");
  timer.total();
  return EXIT_SUCCESS;
}

int runContext(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, ContextCommand);
  if (args.positional.size() != 1 || !args.get("--output"))
  {
    throw UsageError("context needs one input mesh and -o OUT.vtp");
  }
  checkOutputPath(*args.get("--output"), "-o", MeshOutputExtensions);
  lps::cli::checkSignatureOptions(args);
  if (args.integer("--rings", vtkContextSignature::DefaultNumberOfRings) < 0)
  {
    throw UsageError("--rings expects >= 0, got " + *args.get("--rings"));
  }
  setUpThreads(args);
  StageTimer timer(args.flag("--timing"));
  vtkSmartPointer<vtkPolyData> mesh = lps::cli::readMesh(args.positional[0]);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  timer.stage("read");
  vtkSmartPointer<vtkPolyData> result = withContext(mesh, args, args.positional[0], &timer);
  const std::string outputPath = *args.get("--output");
  if (!result || !lps::cli::writePolyData(result, outputPath))
  {
    return EXIT_FAILURE;
  }
  reportWritten(outputPath, meshContents(result, outputPath));
  timer.stage("write");
  timer.total();
  return EXIT_SUCCESS;
}

/// lps segment: label-swop segmentation; the .seg file lists one segment id per face, in the file's face order.
int runSegment(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, SegmentCommand);
  if (args.positional.size() != 1 || !args.get("--output") || !args.get("-n"))
  {
    throw UsageError("segment needs one input mesh, -n SEGMENTS and -o OUT.vtp");
  }
  checkOutputPath(*args.get("--output"), "-o", MeshOutputExtensions);
  if (const auto seg = args.get("--seg"))
  {
    checkOutputPath(*seg, "--seg", {});
  }
  if (const auto png = args.get("--png"))
  {
    checkOutputPath(*png, "--png", { ".png" });
  }
  vtkSmartPointer<vtkLabelSwopSegmentation> segmentation = lps::cli::segmentationFilter(args);
  lps::cli::checkSignatureOptions(args);
  if (args.get("--level") && args.flag("--robust"))
  {
    throw UsageError("--level picks a level of the paper's signature; with --robust give --robust-level");
  }
  if (args.get("--png"))
  {
    lps::cli::requireDisplay("--png");
  }
  setUpThreads(args);

  StageTimer timer(args.flag("--timing"));
  vtkSmartPointer<vtkPolyData> mesh = lps::cli::readMesh(args.positional[0]);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  timer.stage("read");
  // Which signature will be segmented is known before it is computed: the input's, unless an option asks for
  // another (as withSignature decides), else the one asked for.
  if (args.get("--level") && lps::cli::robustSignatureFor(mesh, args))
  {
    throw UsageError(lps::cli::hasRobustSignature(mesh) && !args.flag("--paper")
        ? "'" + args.positional[0] +
          "' holds the robust signature, whose level --robust-level picks; --level picks a level of the paper's"
        : std::string("--level picks a level of the paper's signature: add --paper for it, or give --robust-level "
                      "for the robust signature (the default)"));
  }
  // Levels above h do not enter the segmentation: computing 1..h only halves the default run's time.
  vtkSmartPointer<vtkPolyData> current =
    lps::cli::withSignature(mesh, args, args.positional[0], std::max(1, segmentation->GetLevel()));
  if (!current)
  {
    return EXIT_FAILURE;
  }
  if (current != mesh)
  {
    timer.stage("signature");
  }
  segmentation->SetInputData(current);
  if (!lps::cli::updateToNonEmptyOutput(segmentation, std::string("the segmentation of '") + args.positional[0] + "'"))
  {
    return EXIT_FAILURE;
  }
  timer.stage("segmentation");
  vtkPolyData* output = segmentation->GetOutput();
  vtkDataArray* faceLabels = output->GetCellData()->GetArray("SegmentId");
  const std::string outputPath = *args.get("--output");
  if (!lps::cli::writePolyData(output, outputPath))
  {
    return EXIT_FAILURE;
  }
  reportWritten(outputPath, meshContents(output, outputPath));
  if (const auto segPath = args.get("--seg"))
  {
    if (!lps::cli::writeSegmentFile(output, *segPath))
    {
      return EXIT_FAILURE;
    }
    reportWritten(*segPath, "the segment of each of the " + std::to_string(output->GetNumberOfPolys()) + " faces");
  }
  timer.stage("write");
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
  if (const auto png = args.get("--png"))
  {
    if (!lps::cli::renderCellCategories(output, "SegmentId", 800, 600, *png))
    {
      return EXIT_FAILURE;
    }
    reportWritten(*png, std::to_string(faces.size()) + " segments");
    timer.stage("render");
  }
  timer.total();
  return EXIT_SUCCESS;
}

int runMatch(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, MatchCommand);
  if (args.positional.size() != 1 || !args.get("--output") || !args.get("--point"))
  {
    throw UsageError("match needs one target mesh, --point ID and -o OUT.vtp");
  }
  checkOutputPath(*args.get("--output"), "-o", MeshOutputExtensions);
  if (const auto csv = args.get("--candidates"))
  {
    checkOutputPath(*csv, "--candidates", {});
  }
  // Every option before any work: the matcher's own, then --point against the source mesh as read.
  auto matcher = vtkSmartPointer<vtkSignatureMatcher>::New();
  const int point = args.integer("--point", 0);
  const int wanted = args.integer("-k", 3);
  if (wanted < 1)
  {
    throw UsageError("-k expects at least 1 candidate, got " + std::to_string(wanted));
  }
  const double mergeFactor = args.number("--merge-factor", 10.0);
  const double exclusionRadius = args.number("--exclude-radius", vtkSignatureMatcher::DefaultExclusionRadius);
  if (!(mergeFactor >= 0.0) || !(exclusionRadius >= 0.0))
  {
    throw UsageError(std::string(mergeFactor >= 0.0 ? "--exclude-radius" : "--merge-factor") + " expects >= 0");
  }
  matcher->SetSourcePointId(point);
  matcher->SetNumberOfCandidates(wanted);
  matcher->SetMergeDistanceFactor(mergeFactor);
  matcher->SetIncludeSource(args.flag("--include-source"));
  matcher->SetExclusionRadius(exclusionRadius);
  matcher->SetMirrorHandedness(args.choice("--handedness", { { "mirror", 1 }, { "own", 0 } }, 1) == 1);
  lps::cli::checkSignatureOptions(args);
  const int rings = args.integer("--rings", vtkContextSignature::DefaultNumberOfRings);
  if (rings < 0)
  {
    throw UsageError("--rings expects >= 0, got " + std::to_string(rings));
  }
  setUpThreads(args);
  vtkSmartPointer<vtkPolyData> target = lps::cli::readMesh(args.positional[0]);
  if (!target)
  {
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkPolyData> source;
  const auto sourcePath = args.get("--source");
  if (sourcePath && !(source = lps::cli::readMesh(*sourcePath)))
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
  if (!lps::cli::updateToNonEmptyOutput(matcher, "matching"))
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
  const std::string outputPath = *args.get("--output");
  if (!lps::cli::writePolyData(matcher->GetOutput(0), outputPath))
  {
    return EXIT_FAILURE;
  }
  reportWritten(outputPath, meshContents(matcher->GetOutput(0), outputPath));
  vtkPolyData* candidates = matcher->GetOutput(1);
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
  std::cout << table.str();
  if (const auto csv = args.get("--candidates"))
  {
    std::ofstream out(*csv);
    out << table.str();
    out.close(); // written out before its size is reported (and a failed flush is an error)
    if (!out)
    {
      std::cerr << "lps: error: cannot write '" << *csv << "'\n";
      return EXIT_FAILURE;
    }
    reportWritten(*csv, std::to_string(candidates->GetNumberOfPoints()) + " candidates");
  }
  return EXIT_SUCCESS;
}

int runRender(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, RenderCommand);
  if (args.positional.size() != 1 || !args.get("--output"))
  {
    throw UsageError("render needs one input mesh and -o OUT.png");
  }
  checkOutputPath(*args.get("--output"), "-o", { ".png" });
  lps::cli::RenderOptions render;
  render.arrayName = args.get("--array").value_or("LPS");
  render.component = args.integer("--level", 1) - 1;
  render.clipPercent = clipPercent(args);
  if (const auto size = args.get("--size"))
  {
    char rest = 0;
    if (std::sscanf(size->c_str(), "%dx%d%c", &render.width, &render.height, &rest) != 2 || render.width < 16 ||
      render.height < 16 || render.width > 8192 || render.height > 8192)
    {
      throw UsageError("--size expects WxH between 16 and 8192, got '" + *size + "'");
    }
  }
  lps::cli::requireDisplay("render");
  setUpThreads(args);
  vtkSmartPointer<vtkPolyData> mesh = lps::cli::readMesh(args.positional[0]);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  const std::string outputPath = *args.get("--output");
  if (!lps::cli::renderColorMap(mesh, render, outputPath))
  {
    return EXIT_FAILURE;
  }
  vtkDataArray* shown = mesh->GetPointData()->GetArray(render.arrayName.c_str());
  const bool oneComponent = shown && shown->GetNumberOfComponents() == 1;
  const bool robustLevel = render.arrayName == "LPS" && lps::cli::hasRobustSignature(mesh);
  reportWritten(outputPath,
    render.arrayName +
      (oneComponent ? "" : (robustLevel ? " level " : " component ") + std::to_string(render.component + 1)) + ", " +
      std::to_string(render.width) + "x" + std::to_string(render.height));
  return EXIT_SUCCESS;
}

/// The heap set up for few page faults: glibc gives blocks of 32 MiB and more back to the kernel when they are freed,
/// and a new one costs its page faults again (the robust signature and context free and allocate some 100 MB of level
/// buffers), so freed memory stays in the heap for reuse; and the heap's first GiB (address space only, until it is
/// used) is advised as transparent huge pages, as glibc's glibc.malloc.hugetlb=1 tunable would (which can only be set
/// before the program starts): the many arrays of a few MB (positions, normals, VTK's arrays) then fault 2 MiB at a
/// time. The robust 100k-vertex run: 0.73–0.77 s → 0.57–0.61 s (Documentation/robustness.md, "Speed"). The process
/// holds its peak memory until it exits; LPS_NO_HUGEPAGES=1 skips the advice.
void reuseFreedMemory()
{
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, INT_MAX);
#if defined(__linux__)
  if (lps::hugePagesAdvised())
  {
    constexpr std::size_t Reserve = std::size_t(1) << 30;
    constexpr std::uintptr_t HugePage = std::uintptr_t(2) << 20;
    const std::uintptr_t before = reinterpret_cast<std::uintptr_t>(sbrk(0));
    mallopt(M_TOP_PAD, static_cast<int>(Reserve));
    void* probe = std::malloc(std::size_t(1) << 20); // grows the heap by the reserve now
    if (probe)
    {
      *static_cast<volatile char*>(probe) = 0; // used: the compiler may not drop the allocation
    }
    const std::uintptr_t after = reinterpret_cast<std::uintptr_t>(sbrk(0));
    const std::uintptr_t first = (before + HugePage - 1) / HugePage * HugePage;
    if (after > first)
    {
      lps::adviseHugePages(reinterpret_cast<void*>(first), after - first);
    }
    std::free(probe);
    mallopt(M_TOP_PAD, 128 * 1024); // glibc's default again
  }
#endif
#endif
}
} // namespace

int main(int argc, char** argv)
{
  reuseFreedMemory();
  if (argc < 2)
  {
    std::cerr << generalHelp();
    return 2;
  }
  const std::string command = argv[1];
  lps::cli::installCommandLineOutputWindow();
  try
  {
    if (command == "--version")
    {
      std::cout << "lps " << LPS_VERSION << "\n";
      return EXIT_SUCCESS;
    }
    if (command == "--help" || command == "-h" || command == "help")
    {
      std::cout << generalHelp();
      return EXIT_SUCCESS;
    }
    // The robust signature where it wins every measured use; bestview and curve read levels of the paper's.
    lps::cli::robustByDefault() = command == "signature" || command == "context" || command == "match" ||
      command == "segment" || command == "batch";
    if (command == "signature")
    {
      return runSignature(argc, argv);
    }
    if (command == "curve")
    {
      return lps::cli::runCurve(argc, argv);
    }
    if (command == "bestview")
    {
      return lps::cli::runBestView(argc, argv);
    }
    if (command == "render")
    {
      return runRender(argc, argv);
    }
    if (command == "context")
    {
      return runContext(argc, argv);
    }
    if (command == "match")
    {
      return runMatch(argc, argv);
    }
    if (command == "segment")
    {
      return runSegment(argc, argv);
    }
    if (command == "batch")
    {
      return lps::cli::runBatch(argc, argv);
    }
    if (command == "evaluate-segmentation")
    {
      return lps::cli::runEvaluateSegmentation(argc, argv);
    }
    if (command == "hks")
    {
      return runSpectral(argc, argv, HksCommand, vtkSmartPointer<vtkHeatKernelSignature>::New(), "--times", "HKS");
    }
    if (command == "wks")
    {
      return runSpectral(argc, argv, WksCommand, vtkSmartPointer<vtkWaveKernelSignature>::New(), "--energies", "WKS");
    }
    throw UsageError(unknownCommand(command));
  }
  catch (const lps::cli::HelpRequested& help)
  {
    std::cout << help.text;
    return EXIT_SUCCESS;
  }
  catch (const UsageError& e)
  {
    // One line: the error, and where the command's options are listed (for a command that exists).
    const bool known = std::find(CommandNames.begin(), CommandNames.end(), command) != CommandNames.end();
    std::cerr << "lps: error: " << e.what() << (known ? " (lps " + command + " --help shows its options)" : "") << "\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "lps: error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
