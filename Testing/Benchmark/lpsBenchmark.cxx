// lps-benchmark: wall times of the product's filters on generated and given meshes, one printed line per figure.
//
//   build/bin/lps-benchmark [--sizes 10000,100000,1000000] [--threads N] [--levels 30] [--repeat R]
//                           [--spectral-limit 200000] [--eigenpairs 100] [--write-meshes DIR] [MESH ...]
#include "ChiSquareMatching.h"
#include "ContextSignature.h"
#include "GeneratedMeshes.h"
#include "MeshTopology.h"

#include "vtkHeatKernelSignature.h"
#include "vtkLaplacianPyramidSignature.h"
#include "vtkWaveKernelSignature.h"
#include "vtkOFFMeshReader.h"

#include <vtkCellArray.h>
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
  int eigenpairs = 100;
  std::vector<std::size_t> sizes{ 10000, 100000, 1000000 };
  int levels = 30;
  int repeat = 3;
  std::vector<std::string> meshes;
  std::string writeDirectory; ///< when set, the generated meshes are also written there as OFF
};

/// Seconds of one Update of a fresh filter on mesh.
template <typename Filter>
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
  filter->SetNumberOfLevels(options.levels);
  filter->SetInputData(mesh);
  double best = 1e300, bestOperator = 0.0, bestLevels = 0.0, first = 0.0;
  for (int r = 0; r < options.repeat; ++r)
  {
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
    }
  }
  std::printf("  3DLPS %d levels, polydata in to arrays out: %.3f s (best of %d; first run %.3f s)\n",
    options.levels, best, options.repeat, first);
  std::printf("  3DLPS operator build (topology + G): %.3f s\n", bestOperator);
  std::printf("  3DLPS levels: %.3f s, %.1f ms per level\n", bestLevels, 1e3 * bestLevels / options.levels);
  std::printf("  3DLPS per vertex: %.3f us\n", 1e6 * best / static_cast<double>(n));
  std::printf("  peak RSS after 3DLPS (the mesh, its polydata and the filter): %.0f MB\n", peakRssMegabytes());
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
    const double* signature = vtkDoubleArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetArray("LPS"))
                                ->GetPointer(0);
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
    else if (arg == "--eigenpairs" && hasValue)
    {
      options.eigenpairs = std::atoi(argv[++i]);
    }
    else if (arg == "--write-meshes" && hasValue)
    {
      options.writeDirectory = argv[++i];
    }
    else if (arg == "--help" || arg == "-h")
    {
      std::printf("usage: lps-benchmark [--sizes 10000,100000,1000000] [--threads N] [--levels 30] "
                  "[--repeat 3] [--spectral-limit 200000] [--eigenpairs 100] [--write-meshes DIR] [MESH.off ...]\n");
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
  std::printf("threads: %d (vtkSMPTools %s backend)\n", vtkSMPTools::GetEstimatedNumberOfThreads(),
    vtkSMPTools::GetBackend());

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
