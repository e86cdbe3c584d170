// lps evaluate-segmentation MESH (PRED.seg | --baseline one|faces) TRUTH.seg [TRUTH2.seg ...] [--csv] [--csv-header]
//
// Reads the mesh keeping the file's face order (the order .seg lines refer to), scores the prediction with
// lps::evaluateSegmentation (Algorithms/SegmentationMetrics.h) and prints the means over the truths.
#include "lpsEvaluateSegmentationCommand.h"

#include "lpsArguments.h"

#include "lpsCsv.h"
#include "lpsMeshIO.h"
#include "lpsOutputPaths.h"

#include "OffFormat.h"
#include "SegFormat.h"
#include "SegmentationMetrics.h"

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace lps
{
namespace cli
{

namespace
{

const CommandSpec EvaluateSegmentationCommand = { "evaluate-segmentation",
  "MESH PRED.seg|--baseline one|faces TRUTH.seg [TRUTH2.seg ...] [options]",
  "Scores a segmentation (one segment id per face, in MESH's face order) against one or more human ones with the "
  "Princeton Segmentation Benchmark's measures (cut discrepancy, Hamming, 1 - Rand index, GCE, LCE) and prints "
  "their means over the truths.",
  { { "--baseline", "one|faces",
      "score a baseline instead of PRED.seg: every face in one segment, or each face its own segment" },
    { "--csv", "", "one CSV row instead of the named lines" },
    { "--csv-header", "", "the CSV header line, then the row (implies --csv)" }, { "--help", "", "this help" } },
  "" };

struct TriangleMesh
{
  Points positions;
  Triangles triangles;
};

std::string readFile(const std::string& path)
{
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
  {
    throw std::runtime_error("'" + path + "' is a directory, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw std::runtime_error("cannot open '" + path + "'");
  }
  std::ostringstream all;
  all << in.rdbuf();
  return all.str();
}

[[noreturn]] void notTriangle(const std::string& path, std::int64_t face, std::int64_t corners)
{
  throw std::runtime_error("'" + path + "': face " + std::to_string(face) + " has " + std::to_string(corners) +
    " corners; evaluate-segmentation needs a triangle mesh (triangulating would change the face order and count "
    "that the .seg files refer to)");
}

/// OFF through the core parser: its faces are exactly the file's, in the file's order.
TriangleMesh readOff(const std::string& path)
{
  const std::string text = readFile(path);
  OffMesh off;
  try
  {
    off = parseOff(std::string_view(text));
  }
  catch (const OffFormatError& e)
  {
    throw std::runtime_error("'" + path + "': " + e.what());
  }
  TriangleMesh mesh;
  const std::size_t vertexCount = off.points.size() / 3;
  mesh.positions = Eigen::Map<const Points>(off.points.data(), static_cast<Eigen::Index>(vertexCount), 3);
  const std::size_t faceCount = off.faceOffsets.size() - 1;
  mesh.triangles.resize(static_cast<Eigen::Index>(faceCount), 3);
  for (std::size_t f = 0; f < faceCount; ++f)
  {
    const std::int64_t begin = off.faceOffsets[f];
    const std::int64_t corners = off.faceOffsets[f + 1] - begin;
    if (corners != 3)
    {
      notTriangle(path, static_cast<std::int64_t>(f), corners);
    }
    for (int c = 0; c < 3; ++c)
    {
      mesh.triangles(static_cast<Eigen::Index>(f), c) = static_cast<std::int32_t>(off.faceIndices[begin + c]);
    }
  }
  return mesh;
}

/// Other formats through VTK's readers; the polygons keep their order in the file.
TriangleMesh readOtherMesh(const std::string& path)
{
  vtkSmartPointer<vtkPolyData> poly = readMesh(path);
  if (!poly)
  {
    throw std::runtime_error("cannot read the mesh '" + path + "'");
  }
  if (poly->GetNumberOfStrips() > 0)
  {
    throw std::runtime_error("'" + path + "' holds triangle strips; their face order is not the file's");
  }
  TriangleMesh mesh;
  const vtkIdType vertexCount = poly->GetNumberOfPoints();
  mesh.positions.resize(vertexCount, 3);
  for (vtkIdType v = 0; v < vertexCount; ++v)
  {
    double p[3];
    poly->GetPoint(v, p);
    mesh.positions.row(v) << p[0], p[1], p[2];
  }
  vtkCellArray* polys = poly->GetPolys();
  mesh.triangles.resize(polys->GetNumberOfCells(), 3);
  auto cell = vtkSmartPointer<vtkIdList>::New();
  for (vtkIdType f = 0; f < polys->GetNumberOfCells(); ++f)
  {
    polys->GetCellAtId(f, cell);
    if (cell->GetNumberOfIds() != 3)
    {
      notTriangle(path, f, cell->GetNumberOfIds());
    }
    for (int c = 0; c < 3; ++c)
    {
      mesh.triangles(f, c) = static_cast<std::int32_t>(cell->GetId(c));
    }
  }
  return mesh;
}

std::vector<std::int32_t> readSegFile(const std::string& path, std::int64_t faceCount)
{
  const std::string text = readFile(path);
  try
  {
    return parseSeg(std::string_view(text), faceCount);
  }
  catch (const SegFormatError& e)
  {
    throw std::runtime_error("'" + path + "': " + e.what());
  }
}

std::string number(double value)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6f", value);
  return buffer;
}

/// The segmentation to score: PRED.seg, or the baseline asked for; name says which.
std::vector<std::int32_t> predictionOf(
  const std::string& baseline, const std::string& predictionPath, const SegmentationMesh& prepared, std::string& name)
{
  std::vector<std::int32_t> prediction;
  if (baseline == "one")
  {
    prediction.assign(prepared.faceCount, 0);
    name = "baseline:one";
  }
  else if (baseline == "faces")
  {
    prediction.resize(prepared.faceCount);
    std::iota(prediction.begin(), prediction.end(), 0);
    name = "baseline:faces";
  }
  else
  {
    name = predictionPath;
    prediction = readSegFile(predictionPath, static_cast<std::int64_t>(prepared.faceCount));
  }
  return prediction;
}

/// The scores on stdout: a line each, or one CSV row (after its header with csvHeader).
void printScores(const SegmentationScores& s, bool csv, bool csvHeader, const std::string& meshPath,
  const std::string& predictionName, std::size_t truths)
{
  const std::vector<std::pair<const char*, double>> rows{ { "cut_discrepancy", s.cutDiscrepancy },
    { "hamming", s.hamming }, { "hamming_rm", s.hammingRm }, { "hamming_rf", s.hammingRf },
    { "rand_index_error", s.randIndexError }, { "global_consistency_error", s.globalConsistencyError },
    { "local_consistency_error", s.localConsistencyError } };
  if (!csv)
  {
    for (const auto& [name, value] : rows)
    {
      std::cout << name << ' ' << number(value) << '\n';
    }
    return;
  }
  if (csvHeader)
  {
    std::cout << "mesh,prediction,truths";
    for (const auto& [name, value] : rows)
    {
      std::cout << ',' << name;
    }
    std::cout << '\n';
  }
  std::cout << csvField(meshPath) << ',' << csvField(predictionName) << ',' << truths;
  for (const auto& [name, value] : rows)
  {
    std::cout << ',' << number(value);
  }
  std::cout << '\n';
}
} // namespace

int runEvaluateSegmentation(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, EvaluateSegmentationCommand);
  const std::string baseline = args.get("--baseline").value_or("");
  if (args.get("--baseline") && baseline != "one" && baseline != "faces")
  {
    throw UsageError("--baseline expects one|faces, got '" + baseline + "'");
  }
  const bool csvHeader = args.flag("--csv-header"), csv = csvHeader || args.flag("--csv");
  const std::vector<std::string>& positional = args.positional;
  const std::size_t needed = baseline.empty() ? 3 : 2;
  if (positional.size() < needed)
  {
    throw UsageError(baseline.empty()
        ? "evaluate-segmentation needs MESH, PRED.seg (or --baseline one|faces) and at least one TRUTH.seg"
        : "evaluate-segmentation needs MESH and at least one TRUTH.seg");
  }
  const std::string& meshPath = positional[0];
  const TriangleMesh mesh = lowerExtension(meshPath) == ".off" ? readOff(meshPath) : readOtherMesh(meshPath);
  const SegmentationMesh prepared = prepareSegmentationMesh(mesh.positions, mesh.triangles);
  std::string predictionName;
  const std::vector<std::int32_t> prediction =
    predictionOf(baseline, baseline.empty() ? positional[1] : std::string(), prepared, predictionName);
  std::vector<std::vector<std::int32_t>> truths;
  for (std::size_t k = needed - 1; k < positional.size(); ++k)
  {
    truths.push_back(readSegFile(positional[k], static_cast<std::int64_t>(prepared.faceCount)));
  }
  const SegmentationScores scores = evaluateSegmentation(prepared, prediction, truths);
  printScores(scores, csv, csvHeader, meshPath, predictionName, truths.size());
  if (std::isnan(scores.cutDiscrepancy))
  {
    std::cerr << "lps: note: cut_discrepancy is undefined (nan): the prediction or every truth has no cut\n";
  }
  return std::cout.good() ? EXIT_SUCCESS : EXIT_FAILURE;
}

} // namespace cli
} // namespace lps
