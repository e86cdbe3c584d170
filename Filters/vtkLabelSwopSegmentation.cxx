#include "vtkLabelSwopSegmentation.h"

#include "DistributedSegmentation.h"
#include "LabelSwopSegmentation.h"
#include "lpsDistributedSurface.h"
#include "lpsVTKMeshConversion.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMultiProcessController.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>

vtkStandardNewMacro(vtkLabelSwopSegmentation);
vtkCxxSetObjectMacro(vtkLabelSwopSegmentation, Controller, vtkMultiProcessController);

namespace
{
/// The output: the input with SegmentId on points and cells (the majority of each cell's corners), N and D.
void attachSegmentation(vtkPolyData* input, vtkPolyData* output, const std::vector<std::int32_t>& vertexLabel,
  const double* variation, const double* density, double sigma)
{
  // Cell labels, in vtkPolyData's cell order (verts, lines, polys, strips).
  std::vector<std::int64_t> offsets{ 0 }, connectivity;
  for (vtkCellArray* cells : { input->GetVerts(), input->GetLines(), input->GetPolys(), input->GetStrips() })
  {
    if (!cells)
    {
      continue;
    }
    auto it = vtkSmartPointer<vtkCellArrayIterator>::Take(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType size;
      const vtkIdType* ids;
      it->GetCurrentCell(size, ids);
      connectivity.insert(connectivity.end(), ids, ids + size);
      offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    }
  }
  const std::vector<std::int32_t> faceLabels = lps::majorityFaceLabels(offsets, connectivity, vertexLabel);
  const vtkIdType n = input->GetNumberOfPoints();
  output->ShallowCopy(input);
  auto pointLabels = vtkSmartPointer<vtkIntArray>::New();
  pointLabels->SetName("SegmentId");
  pointLabels->SetNumberOfTuples(n);
  std::copy(vertexLabel.begin(), vertexLabel.end(), pointLabels->GetPointer(0));
  auto cellLabels = vtkSmartPointer<vtkIntArray>::New();
  cellLabels->SetName("SegmentId");
  cellLabels->SetNumberOfTuples(static_cast<vtkIdType>(faceLabels.size()));
  std::copy(faceLabels.begin(), faceLabels.end(), cellLabels->GetPointer(0));
  output->GetPointData()->AddArray(pointLabels);
  output->GetPointData()->AddArray(lps::vtk::newDoubleArray("LocalVariation", variation, n));
  output->GetPointData()->AddArray(lps::vtk::newDoubleArray("Density", density, n));
  output->GetCellData()->AddArray(cellLabels);
  output->GetCellData()->SetActiveScalars("SegmentId");
  // ParaView colours by the active point scalars first: clear them so that a new view shows the segments.
  output->GetPointData()->SetActiveAttribute(-1, vtkDataSetAttributes::SCALARS);
  output->GetFieldData()->AddArray(lps::vtk::newDoubleArray("SegmentationSigma", &sigma, 1));
}

/// Steps 1–3 on each process's piece, step 4 on process 0 over the gathered segment graph (collective).
/// level: M of the piece's points; sigma ≤ 0: the mesh's mean edge length. Returns false after reporting.
bool distributedSegmentation(vtkAlgorithm* filter, vtkMultiProcessController* controller, vtkPolyData* input,
  vtkPolyData* output, const std::vector<double>& level, lps::SegmentationOptions options, int& segments)
{
  lps::vtk::DistributedSurface surface;
  if (!surface.build(filter, input, controller))
  {
    return false;
  }
  const lps::vtk::ProcessGroup& group = surface.group();
  const std::int64_t vertices = group.sum(static_cast<std::int64_t>(surface.ownedCount()));
  if (options.numberOfSegments > vertices)
  {
    vtkErrorWithObjectMacro(filter, "NumberOfSegments is " << options.numberOfSegments << " but the mesh has only "
                                                           << vertices << " points.");
    return false;
  }
  if (!(options.sigma > 0.0))
  {
    const lps::OwnedMeasures own = lps::ownedMeasures(surface.positions(), surface.triangles(),
      surface.globalIds(), surface.ownedCount());
    options.sigma = group.sum(own.edgeLengthSum) / std::max<double>(1.0, static_cast<double>(group.sum(own.edgeCount)));
  }
  surface.growRings(std::max(options.numberOfRings - 1, 0)); // the nr-balls of the owned vertices
  surface.finishHalo();
  filter->UpdateProgress(0.2);

  const std::size_t n = surface.vertexCount(), owned = surface.ownedCount();
  std::vector<double> localLevel(n);
  const std::vector<std::int32_t>& local = surface.pieceVertices();
  for (std::size_t k = 0; k < local.size(); ++k)
  {
    if (static_cast<std::size_t>(local[k]) < owned)
    {
      localLevel[local[k]] = level[k];
    }
  }
  surface.exchange(localLevel.data(), 1);
  lps::PieceSegmentation piece;
  try
  {
    piece = lps::segmentPiece(surface.positions(), surface.triangles(), localLevel, surface.globalIds(), owned,
      options, [&surface](double* rows, int components) { surface.exchange(rows, components); },
      [&group](bool mine) { return group.all(mine); }, lps::vtk::smpParallelFor());
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(filter, "Segmentation failed: " << e.what()); // the same options on every process
    return false;
  }
  filter->UpdateProgress(0.7);

  // Step 4 on process 0: the parts of the segment graph in, each exemplar's final label out.
  const int size = group.size();
  std::vector<std::vector<std::int64_t>> ids(size);
  std::vector<std::vector<double>> values(size);
  ids[0].push_back(static_cast<std::int64_t>(piece.keys.size()));
  ids[0].push_back(static_cast<std::int64_t>(piece.graph.edges.size()));
  for (std::size_t k = 0; k < piece.keys.size(); ++k)
  {
    ids[0].push_back(piece.keys[k]);
    ids[0].push_back(piece.graph.first[k]);
    values[0].push_back(piece.graph.members[k]);
    values[0].push_back(piece.graph.levelSum[k]);
  }
  for (const lps::SegmentEdge& edge : piece.graph.edges)
  {
    ids[0].push_back(edge.a);
    ids[0].push_back(edge.b);
    values[0].push_back(edge.strength);
  }
  const auto gatheredIds = group.allToAll(ids);
  const auto gatheredValues = group.allToAll(values);
  std::vector<std::vector<std::int64_t>> answerIds(size);
  if (group.rank() == 0)
  {
    std::vector<lps::PieceSegmentation> parts(size);
    for (int r = 0; r < size; ++r)
    {
      const std::vector<std::int64_t>& in = gatheredIds[r];
      const std::vector<double>& x = gatheredValues[r];
      const std::size_t keys = static_cast<std::size_t>(in[0]), edges = static_cast<std::size_t>(in[1]);
      for (std::size_t k = 0; k < keys; ++k)
      {
        parts[r].keys.push_back(in[2 + 2 * k]);
        parts[r].graph.first.push_back(in[3 + 2 * k]);
        parts[r].graph.members.push_back(x[2 * k]);
        parts[r].graph.levelSum.push_back(x[2 * k + 1]);
      }
      for (std::size_t e = 0; e < edges; ++e)
      {
        parts[r].graph.edges.push_back({ static_cast<std::int32_t>(in[2 + 2 * keys + 2 * e]),
          static_cast<std::int32_t>(in[3 + 2 * keys + 2 * e]), x[2 * keys + e] });
      }
    }
    std::vector<std::int64_t> keys;
    const lps::SegmentGraph graph = lps::combineSegmentGraphs(parts, keys);
    int merged = 0;
    const std::vector<std::int32_t> final = lps::mergeSegments(graph, options, merged);
    std::vector<std::int64_t> answer{ merged };
    for (std::size_t k = 0; k < keys.size(); ++k)
    {
      answer.push_back(keys[k]);
      answer.push_back(final[k]);
    }
    answerIds.assign(size, answer);
  }
  const std::vector<std::int64_t> answer = group.allToAll(answerIds)[0];
  segments = static_cast<int>(answer[0]);
  std::unordered_map<std::int64_t, std::int32_t> finalOf;
  for (std::size_t i = 1; i + 1 < answer.size(); i += 2)
  {
    finalOf.emplace(answer[i], static_cast<std::int32_t>(answer[i + 1]));
  }

  // Every point of the piece: its owner's label, N and D.
  const vtkIdType points = input->GetNumberOfPoints();
  const std::vector<std::int64_t>& rowOf = surface.ownedPieceRows();
  std::vector<double> labels(static_cast<std::size_t>(points)), variation(labels.size()), density(labels.size());
  for (std::size_t v = 0; v < owned; ++v)
  {
    labels[rowOf[v]] = finalOf.at(piece.exemplar[v]);
    variation[rowOf[v]] = piece.variation[v];
    density[rowOf[v]] = piece.density[v];
  }
  surface.completePiece(labels.data(), 1);
  surface.completePiece(variation.data(), 1);
  surface.completePiece(density.data(), 1);
  attachSegmentation(input, output, std::vector<std::int32_t>(labels.begin(), labels.end()), variation.data(),
    density.data(), options.sigma);
  return true;
}
} // namespace

vtkLabelSwopSegmentation::vtkLabelSwopSegmentation()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "LPS");
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkLabelSwopSegmentation::~vtkLabelSwopSegmentation()
{
  this->SetController(nullptr);
}

int vtkLabelSwopSegmentation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Input or output is not a vtkPolyData.");
    return 0;
  }
  if (this->NumberOfSegments < 1 || this->NumberOfRings < 0 || !(this->Sigma >= 0.0) || !std::isfinite(this->Sigma))
  {
    vtkErrorMacro("NumberOfSegments is " << this->NumberOfSegments << ", NumberOfRings " << this->NumberOfRings
                                         << ", Sigma " << this->Sigma
                                         << "; use ≥ 1 segments, ≥ 0 rings and Sigma ≥ 0 (0: the signature's σ).");
    return 0;
  }
  lps::vtk::TriangleMeshView mesh;
  int finishedWith = 0;
  const lps::vtk::SurfaceStart start =
    lps::vtk::startSurface(this, this->Controller, input, output, "the segmentation", mesh, finishedWith);
  if (start == lps::vtk::SurfaceStart::Finished)
  {
    return finishedWith;
  }
  const bool distributed = start == lps::vtk::SurfaceStart::Distributed;
  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<double> level(static_cast<std::size_t>(n));
  const bool usable = [&] {
    vtkDataArray* signature = this->GetInputArrayToProcess(0, inputVector);
    signature = signature ? signature : input->GetPointData()->GetArray("LPS");
    if (!signature || signature->GetNumberOfTuples() != n)
    {
      vtkErrorMacro("The input has no point signature (default LPS): apply Laplacian Pyramid Signature first.");
      return false;
    }
    if (this->Level < 1 || this->Level > signature->GetNumberOfComponents())
    {
      vtkErrorMacro("Level is " << this->Level << " but the signature has levels 1.."
                                << signature->GetNumberOfComponents() << "; choose one of those.");
      return false;
    }
    if (!distributed && this->NumberOfSegments > n)
    {
      vtkErrorMacro("NumberOfSegments is " << this->NumberOfSegments << " but the mesh has only " << n
                                           << " points.");
      return false;
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      level[static_cast<std::size_t>(i)] = signature->GetComponent(i, this->Level - 1);
      if (!std::isfinite(level[static_cast<std::size_t>(i)]))
      {
        vtkErrorMacro("The signature level " << this->Level << " is not finite at point " << i
                                             << ": recompute the signature on a mesh without NaN or Inf "
                                                "coordinates.");
        return false;
      }
    }
    return true;
  }();
  if (distributed && !lps::vtk::ProcessGroup(this->Controller).all(usable) && usable)
  {
    vtkErrorMacro("Another process has no usable signature level (see its message); this process stops too.");
    return 0;
  }
  if (!usable)
  {
    return 0;
  }
  if (!distributed && this->GetAbortExecute())
  {
    return 1;
  }
  lps::SegmentationOptions options;
  options.numberOfSegments = this->NumberOfSegments;
  options.numberOfRings = this->NumberOfRings;
  options.mode = this->ExemplarMode == EXEMPLARS_AT_MINIMA ? lps::ExemplarMode::Minima : lps::ExemplarMode::Maxima;
  options.merge = this->MergeCriterion == MERGE_BY_BOUNDARY_DENSITY ? lps::MergeCriterion::BoundaryDensity
                                                                     : lps::MergeCriterion::SignatureWard;
  // σ: Sigma, else the signature's (LPSSigma, the same on every process of a distributed run), else the mesh's
  // mean edge length.
  vtkDataArray* signatureSigma = input->GetFieldData()->GetArray("LPSSigma");
  if (this->Sigma > 0.0)
  {
    options.sigma = this->Sigma;
  }
  else if (signatureSigma && signatureSigma->GetNumberOfTuples() == 1 && signatureSigma->GetTuple1(0) > 0.0 &&
    std::isfinite(signatureSigma->GetTuple1(0)))
  {
    options.sigma = signatureSigma->GetTuple1(0);
  }
  int segments = 0;
  if (distributed)
  {
    if (!lps::vtk::ProcessGroup(this->Controller).all(options.sigma > 0.0))
    {
      options.sigma = 0.0; // every process then uses the global mean edge length
    }
    // Abort requests are not honoured here: a process that stopped alone would leave the others waiting.
    if (!distributedSegmentation(this, this->Controller, input, output, level, options, segments))
    {
      return 0;
    }
  }
  else
  {
    lps::SegmentationResult result;
    try
    {
      if (!(options.sigma > 0.0))
      {
        options.sigma = lps::meanEdgeLength(
          mesh.positions, mesh.triangles, lps::buildMeshTopology(static_cast<std::size_t>(n), mesh.triangles));
      }
      this->UpdateProgress(0.1);
      if (this->GetAbortExecute())
      {
        return 1;
      }
      // The core takes no progress callback: the abort is checked before and after it.
      result = lps::labelSwopSegmentation(mesh.positions, mesh.triangles, level, options, lps::vtk::smpParallelFor());
      if (this->GetAbortExecute())
      {
        return 1;
      }
      this->UpdateProgress(0.9);
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro("Segmentation failed: " << e.what());
      return 0;
    }
    segments = result.segments;
    attachSegmentation(input, output, result.vertexLabel, result.variation.data(), result.density.data(),
      options.sigma);
  }
  if (segments > this->NumberOfSegments)
  {
    vtkWarningMacro("The mesh has " << segments << " connected parts, more than the " << this->NumberOfSegments
                                    << " segments asked for: each part keeps at least one segment.");
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkLabelSwopSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "NumberOfRings: " << this->NumberOfRings << "\n";
  os << indent << "Sigma: " << this->Sigma << "\n";
  os << indent << "ExemplarMode: " << (this->ExemplarMode == EXEMPLARS_AT_MINIMA ? "Minima" : "Maxima") << "\n";
  os << indent << "MergeCriterion: "
     << (this->MergeCriterion == MERGE_BY_BOUNDARY_DENSITY ? "BoundaryDensity" : "SignatureWard") << "\n";
}
