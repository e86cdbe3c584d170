// lps: the command-line face of the LaplacianPyramid filters. Every step is a filter of the module; this file
// only parses arguments, reads, runs the pipeline and writes.
#include "lpsArguments.h"
#include "lpsBatchCommand.h"
#include "lpsBestViewCommand.h"
#include "lpsEvaluateSegmentationCommand.h"
#include "lpsMeshIO.h"
#include "lpsMessages.h"
#include "lpsRender.h"
#include "lpsSteps.h"

#include "vtkHeatKernelSignature.h"
#include "vtkSignatureMatcher.h"
#include "vtkLaplacianPyramidSignature.h"
#include "vtkWaveKernelSignature.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{

const char* const Usage = R"(usage:
  lps signature IN -o OUT.vtp [--levels 30] [--sigma-factor 1.0] [--sigma S]
                [--normalize none|edge|area] [--gaussian fixed|updated]
                [--laplacian updated|fixed] [--delta] [--png OUT.png [--png-level K]] [--timing]
  lps context IN -o OUT.vtp [--rings 10] [signature options, used when IN has no LPS array]
  lps match TARGET [--source SOURCE] --point ID [-k 3] [--merge-factor 10] [--include-source]
                -o OUT.vtp [--candidates OUT.csv] [--rings 10] [signature options]
  lps hks IN -o OUT.vtp [--eigenpairs 100] [--times 100]
  lps wks IN -o OUT.vtp [--eigenpairs 100] [--energies 100]
  lps segment IN -o OUT.vtp -n N [--level 15] [--rings 3] [--density-sigma S]
                [--exemplars minima|maxima] [--merge ward|boundary] [--seg OUT.seg]
                [--png OUT.png] [--timing] [signature options; --levels defaults to h here]
  lps bestview IN -o OUT.png [--function level|ranksum|array] [--level 1] [--array NAME]
                [--component 0] [--views 42] [--exhaustive] [--size 512] [--view-angle 30]
                [--tolerance 0.5] [--json OUT.json] [--vtp OUT.vtp] [--views-vtp OUT.vtp]
                [--timing] [signature options, used when IN has no LPS array]
  lps render IN.vtp -o OUT.png [--array LPS] [--level K] [--size WxH]
  lps evaluate-segmentation MESH PRED.seg|--baseline one|faces TRUTH.seg [TRUTH2.seg ...]
                [--csv] [--csv-header]
  lps batch INPUT_DIR -o OUTPUT_DIR [--steps signature,context,segment,bestview] [step options]
                (resumable, shared by the ranks of mpiexec; lps batch --help)
  lps --version | --help

IN: .off .ply .obj .stl .vtk .vtp. The signature is the point array LPS (one component per level).
Options common to all commands: --threads N (default: all cores).
)";

// Shared with the commands in their own files (lpsArguments.h).
using lps::cli::Arguments;
using lps::cli::SignatureOptions;
using lps::cli::StageTimer;
using lps::cli::UsageError;
using lps::cli::setUpThreads;
using lps::cli::signatureFilter;
using lps::cli::with;
using lps::cli::withContext;

int runSignature(int argc, char** argv)
{
  const Arguments args(argc, argv, 2,
    with({ "--output", "--png", "--png-level", "--threads" }, SignatureOptions), { "--delta", "--timing" });
  if (args.positional.size() != 1 || !args.get("--output"))
  {
    throw UsageError("signature needs one input mesh and -o OUT.vtp");
  }
  setUpThreads(args);
  vtkSmartPointer<vtkLaplacianPyramidSignature> filter = signatureFilter(args);
  filter->SetOutputDeltaCoordinates(args.flag("--delta"));
  const int pngLevel = args.integer("--png-level", 1);
  if (args.get("--png") && (pngLevel < 1 || pngLevel > filter->GetNumberOfLevels()))
  {
    throw UsageError("--png-level must be in 1.." + std::to_string(filter->GetNumberOfLevels()));
  }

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
  timer.stage("signature", { { "operator build", filter->GetOperatorBuildSeconds() },
                             { "levels", filter->GetLevelsSeconds() } });
  vtkPolyData* output = filter->GetOutput();
  if (output->GetNumberOfPoints() == 0)
  {
    std::cerr << "lps: error: '" << args.positional[0] << "' gave no signature (no triangles?)\n";
    return EXIT_FAILURE;
  }
  if (!lps::cli::writePolyData(output, *args.get("--output")))
  {
    return EXIT_FAILURE;
  }
  timer.stage("write");
  if (const auto png = args.get("--png"))
  {
    lps::cli::RenderOptions render;
    render.component = pngLevel - 1;
    if (!lps::cli::renderColorMap(output, render, *png))
    {
      return EXIT_FAILURE;
    }
    timer.stage("render");
  }
  timer.total();
  return EXIT_SUCCESS;
}

/// lps hks / lps wks: the spectral baselines, with the same input and output handling as signature.
int runSpectral(int argc, char** argv, vtkSpectralSignatureFilter* filter, const char* samplesOption)
{
  const Arguments args(argc, argv, 2, { "--output", "--eigenpairs", samplesOption, "--threads" }, { "--timing" });
  if (args.positional.size() != 1 || !args.get("--output"))
  {
    throw UsageError(std::string(argv[1]) + " needs one input mesh and -o OUT.vtp");
  }
  setUpThreads(args);
  filter->SetNumberOfEigenpairs(args.integer("--eigenpairs", 100));
  filter->SetNumberOfSamples(args.integer(samplesOption, 100));
  StageTimer timer(args.flag("--timing"));
  vtkSmartPointer<vtkPolyData> mesh = lps::cli::readMesh(args.positional[0]);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  timer.stage("read");
  filter->SetInputData(mesh);
  if (!lps::cli::updateReportingErrors(filter) || filter->GetOutput()->GetNumberOfPoints() == 0)
  {
    std::cerr << "lps: error: " << argv[1] << " of '" << args.positional[0] << "' failed\n";
    return EXIT_FAILURE;
  }
  timer.stage(argv[1]);
  if (!lps::cli::writePolyData(filter->GetOutput(), *args.get("--output")))
  {
    return EXIT_FAILURE;
  }
  timer.stage("write");
  timer.total();
  return EXIT_SUCCESS;
}

int runContext(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, with({ "--output", "--rings", "--threads" }, SignatureOptions), {});
  if (args.positional.size() != 1 || !args.get("--output"))
  {
    throw UsageError("context needs one input mesh and -o OUT.vtp");
  }
  setUpThreads(args);
  vtkSmartPointer<vtkPolyData> mesh = lps::cli::readMesh(args.positional[0]);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkPolyData> result = withContext(mesh, args, args.positional[0]);
  return result && lps::cli::writePolyData(result, *args.get("--output")) ? EXIT_SUCCESS : EXIT_FAILURE;
}

/// lps segment: label-swop segmentation; the .seg file lists one segment id per face, in the file's face order.
int runSegment(int argc, char** argv)
{
  const Arguments args(argc, argv, 2,
    with({ "--output", "-n", "--level", "--rings", "--density-sigma", "--exemplars", "--merge", "--seg", "--png",
           "--threads" },
      SignatureOptions),
    { "--timing" });
  if (args.positional.size() != 1 || !args.get("--output") || !args.get("-n"))
  {
    throw UsageError("segment needs one input mesh, -n SEGMENTS and -o OUT.vtp");
  }
  setUpThreads(args);
  vtkSmartPointer<vtkLabelSwopSegmentation> segmentation = lps::cli::segmentationFilter(args);

  StageTimer timer(args.flag("--timing"));
  vtkSmartPointer<vtkPolyData> mesh = lps::cli::readMesh(args.positional[0]);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  timer.stage("read");
  vtkSmartPointer<vtkPolyData> current = mesh;
  if (!mesh->GetPointData()->GetArray("LPS"))
  {
    vtkSmartPointer<vtkLaplacianPyramidSignature> signature = signatureFilter(args);
    if (!args.get("--levels"))
    {
      // Levels above h do not enter the segmentation: computing 1..h only halves the default run's time.
      signature->SetNumberOfLevels(std::max(1, segmentation->GetLevel()));
    }
    signature->SetInputData(mesh);
    if (!lps::cli::updateReportingErrors(signature) || signature->GetOutput()->GetNumberOfPoints() == 0)
    {
      std::cerr << "lps: error: the signature of '" << args.positional[0] << "' failed\n";
      return EXIT_FAILURE;
    }
    current = signature->GetOutput();
    timer.stage("signature");
  }
  segmentation->SetInputData(current);
  if (!lps::cli::updateReportingErrors(segmentation) || segmentation->GetOutput()->GetNumberOfPoints() == 0)
  {
    std::cerr << "lps: error: the segmentation of '" << args.positional[0] << "' failed\n";
    return EXIT_FAILURE;
  }
  timer.stage("segmentation");
  vtkPolyData* output = segmentation->GetOutput();
  vtkDataArray* faceLabels = output->GetCellData()->GetArray("SegmentId");
  if (!lps::cli::writePolyData(output, *args.get("--output")))
  {
    return EXIT_FAILURE;
  }
  if (const auto segPath = args.get("--seg"); segPath && !lps::cli::writeSegmentFile(output, *segPath))
  {
    return EXIT_FAILURE;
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
    timer.stage("render");
  }
  timer.total();
  return EXIT_SUCCESS;
}

int runMatch(int argc, char** argv)
{
  const Arguments args(argc, argv, 2,
    with({ "--output", "--source", "--point", "-k", "--merge-factor", "--candidates", "--rings", "--threads" },
      SignatureOptions),
    { "--include-source" });
  if (args.positional.size() != 1 || !args.get("--output") || !args.get("--point"))
  {
    throw UsageError("match needs one target mesh, --point ID and -o OUT.vtp");
  }
  setUpThreads(args);
  vtkSmartPointer<vtkPolyData> target = lps::cli::readMesh(args.positional[0]);
  if (!target || !(target = withContext(target, args, args.positional[0])))
  {
    return EXIT_FAILURE;
  }
  auto matcher = vtkSmartPointer<vtkSignatureMatcher>::New();
  matcher->SetInputData(target);
  if (const auto sourcePath = args.get("--source"))
  {
    vtkSmartPointer<vtkPolyData> source = lps::cli::readMesh(*sourcePath);
    if (!source || !(source = withContext(source, args, *sourcePath)))
    {
      return EXIT_FAILURE;
    }
    matcher->SetSourceData(source);
  }
  matcher->SetSourcePointId(args.integer("--point", 0));
  matcher->SetNumberOfCandidates(args.integer("-k", 3));
  matcher->SetMergeDistanceFactor(args.number("--merge-factor", 10.0));
  matcher->SetIncludeSource(args.flag("--include-source"));
  if (!lps::cli::updateReportingErrors(matcher) || matcher->GetOutput()->GetNumberOfPoints() == 0)
  {
    std::cerr << "lps: error: matching failed\n";
    return EXIT_FAILURE;
  }
  if (!lps::cli::writePolyData(matcher->GetOutput(0), *args.get("--output")))
  {
    return EXIT_FAILURE;
  }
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
    if (!out)
    {
      std::cerr << "lps: error: cannot write '" << *csv << "'\n";
      return EXIT_FAILURE;
    }
  }
  return EXIT_SUCCESS;
}

int runRender(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, { "--output", "--array", "--level", "--size", "--threads" }, {});
  if (args.positional.size() != 1 || !args.get("--output"))
  {
    throw UsageError("render needs one input mesh and -o OUT.png");
  }
  lps::cli::RenderOptions render;
  render.arrayName = args.get("--array").value_or("LPS");
  render.component = args.integer("--level", 1) - 1;
  if (const auto size = args.get("--size"))
  {
    if (std::sscanf(size->c_str(), "%dx%d", &render.width, &render.height) != 2 || render.width < 16 ||
      render.height < 16 || render.width > 8192 || render.height > 8192)
    {
      throw UsageError("--size expects WxH between 16 and 8192, got '" + *size + "'");
    }
  }
  vtkSmartPointer<vtkPolyData> mesh = lps::cli::readMesh(args.positional[0]);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  return lps::cli::renderColorMap(mesh, render, *args.get("--output")) ? EXIT_SUCCESS : EXIT_FAILURE;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    std::cerr << Usage;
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
      std::cout << Usage;
      return EXIT_SUCCESS;
    }
    if (command == "signature")
    {
      return runSignature(argc, argv);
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
      return runSpectral(argc, argv, vtkSmartPointer<vtkHeatKernelSignature>::New(), "--times");
    }
    if (command == "wks")
    {
      return runSpectral(argc, argv, vtkSmartPointer<vtkWaveKernelSignature>::New(), "--energies");
    }
    throw UsageError("unknown command '" + command + "'");
  }
  catch (const UsageError& e)
  {
    std::cerr << "lps: error: " << e.what() << "\n\n" << Usage;
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "lps: error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
