// lps-benchmark: wall times of the product's filters on generated and given meshes, one printed line per figure.
//
//   build/bin/lps-benchmark [--sizes 10000,100000,1000000] [--threads N] [--levels 30] [--repeat R]
//                           [--spectral-limit 200000] [--bestview-limit 200000] [--robust-limit 2000000]
//                           [--eigenpairs 100]
//                           [--write-meshes DIR] [MESH ...]
//                           [--psb DIR --lps build/bin/lps [--cgal build-cgal/cgal-sdf-segment]]
//
// --psb: `lps segment` (process start, reading, signature, segmentation, writing) on every benchmark model, against
// CGAL's SDF segmentation: a reference figure of 1.1 s per 10k faces, and the measured one when --cgal names the tool.
#include "ChiSquareMatching.h"
#include "ContextSignature.h"
#include "GeneratedMeshes.h"
#include "MeshTopology.h"

#include "vtkBestViewSelector.h"
#include "vtkContextSignature.h"
#include "vtkHeatKernelSignature.h"
#include "vtkLabelSwopSegmentation.h"
#include "vtkLaplacianPyramidSignature.h"
#include "vtkOFFMeshReader.h"
#include "vtkWaveKernelSignature.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

double since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double peakRssMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

vtkSmartPointer<vtkPolyData> toPolyData(const lps::bench::GeneratedMesh& mesh)
{
  auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(mesh.positions.rows());
  std::copy(mesh.positions.data(), mesh.positions.data() + mesh.positions.size(), coordinates->GetPointer(0));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  const vtkIdType f = mesh.triangles.rows();
  offsets->SetNumberOfValues(f + 1);
  connectivity->SetNumberOfValues(3 * f);
  for (vtkIdType t = 0; t <= f; ++t)
  {
    offsets->SetValue(t, 3 * t);
  }
  for (vtkIdType k = 0; k < 3 * f; ++k)
  {
    connectivity->SetValue(k, mesh.triangles.data()[k]);
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(cells);
  return polyData;
}

/// Writes the mesh as OFF (for timing the command line on the same meshes).
bool writeOff(const lps::bench::GeneratedMesh& mesh, const std::string& path)
{
  FILE* out = std::fopen(path.c_str(), "w");
  if (!out)
  {
    return false;
  }
  std::fprintf(out, "OFF\n%lld %lld 0\n", static_cast<long long>(mesh.positions.rows()),
    static_cast<long long>(mesh.triangles.rows()));
  for (Eigen::Index i = 0; i < mesh.positions.rows(); ++i)
  {
    std::fprintf(out, "%.17g %.17g %.17g\n", mesh.positions(i, 0), mesh.positions(i, 1), mesh.positions(i, 2));
  }
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
  {
    std::fprintf(out, "3 %d %d %d\n", mesh.triangles(t, 0), mesh.triangles(t, 1), mesh.triangles(t, 2));
  }
  return std::fclose(out) == 0;
}

/// The triangles of a triangle-only polydata (the benchmark's meshes).
lps::Triangles trianglesOf(vtkPolyData* mesh)
{
  lps::Triangles triangles(mesh->GetNumberOfPolys(), 3);
  vtkIdType size;
  const vtkIdType* ids;
  Eigen::Index t = 0;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
  {
    for (vtkIdType c = 1; c + 1 < size; ++c) // fan, should a file hold polygons
    {
      if (t >= triangles.rows())
      {
        triangles.conservativeResize(triangles.rows() + 1024, 3);
      }
      triangles.row(t++) << static_cast<std::int32_t>(ids[0]), static_cast<std::int32_t>(ids[c]),
        static_cast<std::int32_t>(ids[c + 1]);
    }
  }
  triangles.conservativeResize(t, 3);
  return triangles;
}

struct Options
{
  std::size_t spectralLimit = 200000; ///< HKS/WKS are skipped on larger meshes
  std::size_t bestViewLimit = 200000; ///< best-view selection is skipped on larger meshes
  std::size_t robustLimit = 2000000;  ///< the robust mode is skipped on larger meshes (the 1M sphere is timed)
  int eigenpairs = 100;
  std::vector<std::size_t> sizes{ 10000, 100000, 1000000 };
  int levels = 30;
  int repeat = 3;
  std::vector<std::string> meshes;
  std::string writeDirectory; ///< when set, the generated meshes are also written there as OFF
  std::string psbDirectory;   ///< --psb: the benchmark data (off/, util_parameters/nSeg-ByModel.txt)
  std::string lpsCommand = "build/bin/lps";
  std::string cgalCommand; ///< --cgal: the optional cgal-sdf-segment tool
};

/// Seconds of one Update of a fresh filter on mesh.
template<typename Filter>
double timeSpectral(vtkPolyData* mesh, int eigenpairs)
{
  auto filter = vtkSmartPointer<Filter>::New();
  filter->SetNumberOfEigenpairs(eigenpairs);
  filter->SetInputData(mesh);
  const Clock::time_point start = Clock::now();
  filter->Update();
  return since(start);
}

struct Figures
{
  vtkIdType vertices = 0;
  double signature = 0.0;
  double hks = 0.0; ///< 0 when skipped
};

Figures benchmark(const std::string& name, vtkPolyData* mesh, const Options& options)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  std::printf("mesh %s: %lld vertices, %lld triangles\n", name.c_str(), static_cast<long long>(n),
    static_cast<long long>(mesh->GetNumberOfCells()));
  auto filter = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  filter->RobustOff(); // the paper's 3DLPS of `levels` levels; the robust mode is timed below
  filter->SetNumberOfLevels(options.levels);
  filter->SetInputData(mesh);
  double best = 1e300, bestOperator = 0.0, bestLevels = 0.0, estimatedLevels = 0.0, first = 0.0;
  for (int r = 0; r < options.repeat; ++r)
  {
    filter->ReleaseOperatorCache(); // every run builds G: the figure is the whole filter, not a cache hit
    filter->Modified();
    const Clock::time_point start = Clock::now();
    filter->Update();
    const double total = since(start);
    first = r == 0 ? total : first;
    if (total < best)
    {
      best = total;
      bestOperator = filter->GetOperatorBuildSeconds();
      bestLevels = filter->GetLevelsSeconds();
      estimatedLevels = filter->GetEstimatedLevelsSeconds();
    }
  }
  std::printf("  3DLPS %d levels, polydata in to arrays out: %.3f s (best of %d; first run %.3f s)\n", options.levels,
    best, options.repeat, first);
  std::printf("  3DLPS operator build (topology + G): %.3f s\n", bestOperator);
  std::printf("  3DLPS levels: %.3f s, %.1f ms per level (the filter's estimate before it starts: %.3f s)\n",
    bestLevels, 1e3 * bestLevels / options.levels, estimatedLevels);
  std::printf("  3DLPS per vertex: %.3f us\n", 1e6 * best / static_cast<double>(n));
  std::printf("  peak RSS after 3DLPS (the mesh, its polydata and the filter): %.0f MB\n", peakRssMegabytes());
  auto segmentation = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
  if (options.levels >= segmentation->GetLevel())
  {
    double bestSegmentation = 1e300, firstSegmentation = 0.0;
    for (int r = 0; r < options.repeat; ++r)
    {
      // A new filter each run: it keeps the mesh's topology and one-rings, and the figure is a whole run.
      auto run = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
      run->SetInputData(filter->GetOutput());
      run->SetNumberOfSegments(8);
      const Clock::time_point start = Clock::now();
      run->Update();
      const double seconds = since(start);
      firstSegmentation = r == 0 ? seconds : firstSegmentation;
      bestSegmentation = std::min(bestSegmentation, seconds);
    }
    const double faces = static_cast<double>(mesh->GetNumberOfCells());
    // h and nr as the filter runs them (its defaults), so the line says what was timed.
    std::printf("  label-swop segmentation (n = 8, h = %d, nr = %d, the filter's default boundary smoothing) on the "
                "signature: %.3f s (best of %d), "
                "%.3f s per 100k faces; first run %.3f s, %.3f s per 100k faces\n",
      segmentation->GetLevel(), segmentation->GetNumberOfRings(), bestSegmentation, options.repeat,
      bestSegmentation * 1e5 / faces, firstSegmentation, firstSegmentation * 1e5 / faces);
  }
  // Best-view selection (f = level 1, the default search, 512² ID buffer): it renders, so it needs a display.
  const char* display = std::getenv("DISPLAY");
  if (display && *display && static_cast<std::size_t>(n) <= options.bestViewLimit)
  {
    auto selector = vtkSmartPointer<vtkBestViewSelector>::New();
    selector->SetInputConnection(filter->GetOutputPort());
    double bestSeconds = 1e300, firstSeconds = 0.0;
    for (int r = 0; r < options.repeat; ++r)
    {
      selector->Modified();
      const Clock::time_point start = Clock::now();
      selector->Update();
      const double seconds = since(start);
      firstSeconds = r == 0 ? seconds : firstSeconds;
      bestSeconds = std::min(bestSeconds, seconds);
    }
    const int views = selector->GetViewsEvaluated();
    std::printf(
      "  best view (level 1, 42 candidates + 5 seeds + refinement, 512^2): %d views in %.3f s (best of %d; first run "
      "%.3f s), %.1f views/s\n",
      views, bestSeconds, options.repeat, firstSeconds, views / bestSeconds);
  }
  else
  {
    std::printf("  best view: skipped (%s)\n", display && *display ? "above --bestview-limit" : "no DISPLAY");
  }
  // Context 3DLPS (nr = 10) and one χ² query, on the signature just computed (core functions; the output is a
  // fresh n × m·11 array, allocated inside the timing as a filter would).
  {
    const lps::Triangles triangles = trianglesOf(mesh);
    lps::Points positions(n, 3);
    for (vtkIdType i = 0; i < n; ++i)
    {
      mesh->GetPoint(i, &positions(i, 0));
    }
    const lps::ParallelFor parallel = [](std::size_t count, const lps::RangeBody& body) {
      vtkSMPTools::For(0, static_cast<vtkIdType>(count),
        [&body](vtkIdType b, vtkIdType e) { body(static_cast<std::size_t>(b), static_cast<std::size_t>(e)); });
    };
    const double* signature =
      vtkDoubleArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetArray("LPS"))->GetPointer(0);
    const int rings = 10;
    const std::size_t width = static_cast<std::size_t>(options.levels) * (rings + 1);
    lps::LargeVector<double> context;
    double bestContext = 1e300, firstContext = 0.0;
    for (int r = 0; r < options.repeat; ++r)
    {
      lps::LargeVector<double>().swap(context); // free the last run's output first
      const Clock::time_point start = Clock::now();
      const lps::SparseRows oneRings =
        lps::buildOneRings(triangles, lps::buildMeshTopology(static_cast<std::size_t>(n), triangles), parallel);
      context.resize(static_cast<std::size_t>(n) * width);
      lps::contextSignature(oneRings, &positions, signature, options.levels, rings, context.data(), parallel);
      const double seconds = since(start);
      firstContext = r == 0 ? seconds : firstContext;
      bestContext = std::min(bestContext, seconds);
    }
    std::printf("  Context 3DLPS (nr = %d, %zu values per vertex): %.3f s (best of %d; first run %.3f s)\n", rings,
      width, bestContext, options.repeat, firstContext);
    std::vector<double> distances(static_cast<std::size_t>(n));
    double bestQuery = 1e300;
    for (int r = 0; r < options.repeat; ++r)
    {
      const Clock::time_point start = Clock::now();
      lps::chiSquareDistances(context.data(), static_cast<std::size_t>(n), width,
        context.data() + static_cast<std::size_t>(n / 2) * width, distances.data(), parallel);
      bestQuery = std::min(bestQuery, since(start));
    }
    std::printf("  chi-square query against all %lld vertices: %.3f s (best of %d)\n", static_cast<long long>(n),
      bestQuery, options.repeat);
  }
  // The robust mode beside the default (its own defaults: 16 levels, 10 context scales with handedness), as the
  // filters run it: the signature builds its operators, the context builds them again and its coarse space. One run
  // each.
  if (static_cast<std::size_t>(n) <= options.robustLimit)
  {
    auto robust = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
    robust->SetRobust(true);
    robust->SetInputData(mesh);
    Clock::time_point start = Clock::now();
    robust->Update();
    const double robustSignature = since(start);
    auto robustContext = vtkSmartPointer<vtkContextSignature>::New();
    robustContext->SetRobust(true);
    robustContext->SetInputConnection(robust->GetOutputPort());
    start = Clock::now();
    robustContext->Update();
    const double robustContextSeconds = since(start);
    vtkDataArray* values = robustContext->GetOutput()->GetPointData()->GetArray("ContextLPS");
    std::printf("  robust 3DLPS (%d levels, %d values per vertex): %.3f s (one run)\n",
      robust->GetRobustNumberOfLevels(), robust->GetOutput()->GetPointData()->GetArray("LPS")->GetNumberOfComponents(),
      robustSignature);
    std::printf("  robust Context (%d scales, %d values per vertex) on it: %.3f s (one run)\n",
      robustContext->GetRobustNumberOfScales(), values ? values->GetNumberOfComponents() : 0, robustContextSeconds);
  }
  else
  {
    std::printf("  robust 3DLPS and Context: skipped above %zu vertices (--robust-limit)\n", options.robustLimit);
  }
  Figures figures{ n, best, 0.0 };
  if (static_cast<std::size_t>(n) <= options.spectralLimit && options.eigenpairs < n)
  {
    figures.hks = timeSpectral<vtkHeatKernelSignature>(mesh, options.eigenpairs);
    std::printf("  HKS (K = %d eigenpairs, 100 times): %.3f s\n", options.eigenpairs, figures.hks);
    std::printf("  WKS (K = %d eigenpairs, 100 energies): %.3f s\n", options.eigenpairs,
      timeSpectral<vtkWaveKernelSignature>(mesh, options.eigenpairs));
  }
  else
  {
    std::printf("  HKS, WKS: skipped above %zu vertices (--spectral-limit)\n", options.spectralLimit);
  }
  std::printf("  peak RSS so far: %.0f MB\n", peakRssMegabytes());
  std::fflush(stdout);
  return figures;
}

double wallSecondsOf(const std::string& command)
{
  const Clock::time_point start = Clock::now();
  const int status = std::system(command.c_str());
  const double seconds = since(start);
  return status == 0 ? seconds : -1.0;
}

/// `lps segment` on every PSB model (n from nSeg-ByModel.txt), one process each, against CGAL's SDF segmentation.
int benchmarkSegmentCommand(const Options& options)
{
  std::ifstream counts(options.psbDirectory + "/util_parameters/nSeg-ByModel.txt");
  std::vector<int> segments;
  for (int n; counts >> n;)
  {
    segments.push_back(n);
  }
  if (segments.empty())
  {
    std::fprintf(stderr, "lps-benchmark: no util_parameters/nSeg-ByModel.txt under %s\n", options.psbDirectory.c_str());
    return 1;
  }
  double lpsSeconds = 0.0, cgalSeconds = 0.0, faces = 0.0;
  int models = 0;
  for (std::size_t id = 1; id <= segments.size(); ++id)
  {
    const std::string mesh = options.psbDirectory + "/off/" + std::to_string(id) + ".off";
    std::ifstream header(mesh);
    std::string magic;
    long long v = 0, f = 0;
    if (!(header >> magic >> v >> f))
    {
      continue; // not in this subset
    }
    const std::string n = std::to_string(segments[id - 1]);
    const double seconds = wallSecondsOf(options.lpsCommand + " segment " + mesh + " -n " + n +
      " -o /tmp/lps-benchmark-segment.vtp --seg /tmp/lps-benchmark-segment.seg > /dev/null");
    if (seconds < 0.0)
    {
      std::fprintf(stderr, "lps-benchmark: lps segment failed on %s\n", mesh.c_str());
      return 1;
    }
    double cgal = 0.0;
    if (!options.cgalCommand.empty())
    {
      cgal = wallSecondsOf(options.cgalCommand + " " + mesh + " " + n + " /tmp/lps-benchmark-cgal.seg > /dev/null");
      if (cgal < 0.0)
      {
        std::fprintf(stderr, "lps-benchmark: %s failed on %s\n", options.cgalCommand.c_str(), mesh.c_str());
        return 1;
      }
      cgalSeconds += cgal;
    }
    std::printf("  PSB model %zu: %lld faces, lps segment -n %s: %.3f s%s\n", id, f, n.c_str(), seconds,
      options.cgalCommand.empty() ? "" : (", CGAL SDF: " + std::to_string(cgal) + " s").c_str());
    lpsSeconds += seconds;
    faces += static_cast<double>(f);
    ++models;
  }
  const double perTenThousand = lpsSeconds * 1e4 / faces;
  std::printf("lps segment (signature + segmentation, process start and file I/O included) on %d PSB models, %.0f "
              "faces: %.2f s, %.3f s per 10k faces\n",
    models, faces, lpsSeconds, perTenThousand);
  std::printf("speed-up vs CGAL SDF at a reference 1.1 s per 10k faces: %.1f\n", 1.1 / perTenThousand);
  if (!options.cgalCommand.empty())
  {
    std::printf("CGAL SDF segmentation measured on the same models: %.2f s, %.3f s per 10k faces; speed-up %.1f\n",
      cgalSeconds, cgalSeconds * 1e4 / faces, cgalSeconds / lpsSeconds);
  }
  return 0;
}

std::vector<std::size_t> parseSizes(const char* text)
{
  std::vector<std::size_t> sizes;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    sizes.push_back(std::stoul(item));
  }
  return sizes;
}
} // namespace

int main(int argc, char** argv)
{
  Options options;
  int threads = 0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const bool hasValue = i + 1 < argc;
    if (arg == "--sizes" && hasValue)
    {
      options.sizes = parseSizes(argv[++i]);
    }
    else if (arg == "--threads" && hasValue)
    {
      threads = std::atoi(argv[++i]);
    }
    else if (arg == "--levels" && hasValue)
    {
      options.levels = std::atoi(argv[++i]);
    }
    else if (arg == "--repeat" && hasValue)
    {
      options.repeat = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--spectral-limit" && hasValue)
    {
      options.spectralLimit = std::stoul(argv[++i]);
    }
    else if (arg == "--robust-limit" && hasValue)
    {
      options.robustLimit = std::stoul(argv[++i]);
    }
    else if (arg == "--bestview-limit" && hasValue)
    {
      options.bestViewLimit = std::stoul(argv[++i]);
    }
    else if (arg == "--eigenpairs" && hasValue)
    {
      options.eigenpairs = std::atoi(argv[++i]);
    }
    else if (arg == "--write-meshes" && hasValue)
    {
      options.writeDirectory = argv[++i];
    }
    else if (arg == "--psb" && hasValue)
    {
      options.psbDirectory = argv[++i];
    }
    else if (arg == "--lps" && hasValue)
    {
      options.lpsCommand = argv[++i];
    }
    else if (arg == "--cgal" && hasValue)
    {
      options.cgalCommand = argv[++i];
    }
    else if (arg == "--help" || arg == "-h")
    {
      std::printf("usage: lps-benchmark [--sizes 10000,100000,1000000] [--threads N] [--levels 30] "
                  "[--repeat 3] [--spectral-limit 200000] [--bestview-limit 200000] [--robust-limit 2000000] "
                  "[--eigenpairs 100] [--write-meshes "
                  "DIR] [MESH.off ...] [--psb DIR [--lps build/bin/lps] "
                  "[--cgal build-cgal/cgal-sdf-segment]]\n");
      return 0;
    }
    else if (!arg.empty() && arg[0] == '-')
    {
      std::fprintf(stderr, "lps-benchmark: unknown option %s\n", arg.c_str());
      return 2;
    }
    else
    {
      options.meshes.push_back(arg);
    }
  }
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(threads);
  std::printf(
    "threads: %d (vtkSMPTools %s backend)\n", vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend());

  std::vector<Figures> all;
  for (const std::size_t size : options.sizes)
  {
    const int frequency = lps::bench::frequencyForVertexCount(size);
    const lps::bench::GeneratedMesh generated = lps::bench::bumpyGeodesicSphere(frequency);
    const std::string name = "sphere-f" + std::to_string(frequency);
    if (!options.writeDirectory.empty())
    {
      const std::string path = options.writeDirectory + "/" + name + ".off";
      if (!writeOff(generated, path))
      {
        std::fprintf(stderr, "lps-benchmark: cannot write %s\n", path.c_str());
        return 1;
      }
      std::printf("wrote %s\n", path.c_str());
    }
    all.push_back(benchmark(name, toPolyData(generated), options));
  }
  for (const std::string& path : options.meshes)
  {
    auto reader = vtkSmartPointer<vtkOFFMeshReader>::New();
    reader->SetFileName(path.c_str());
    reader->Update();
    if (reader->GetOutput()->GetNumberOfPoints() == 0)
    {
      std::fprintf(stderr, "lps-benchmark: cannot read %s\n", path.c_str());
      return 1;
    }
    all.push_back(benchmark(path, reader->GetOutput(), options));
  }
  if (!options.psbDirectory.empty() && benchmarkSegmentCommand(options) != 0)
  {
    return 1;
  }
  // The speed-up on the largest mesh that ran both.
  const Figures* largest = nullptr;
  for (const Figures& f : all)
  {
    if (f.hks > 0.0 && (!largest || f.vertices > largest->vertices))
    {
      largest = &f;
    }
  }
  if (largest)
  {
    std::printf("3DLPS vs HKS speed-up on %lld vertices: %.1f\n", static_cast<long long>(largest->vertices),
      largest->hks / largest->signature);
  }
  return 0;
}
