#include "vtkLabelSwopSegmentation.h"

#include "DistributedSegmentation.h"
#include "GatheredSurface.h"
#include "LabelSwopSegmentation.h"
#include "LimbRegions.h"
#include "lpsDistributedSurface.h"
#include "lpsGeometryCache.h"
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

#include <algorithm>
#include <cmath>
#include <functional>

vtkStandardNewMacro(vtkLabelSwopSegmentation);
vtkCxxSetObjectMacro(vtkLabelSwopSegmentation, Controller, vtkMultiProcessController);

namespace
{
/// Every cell's corners in vtkPolyData's cell order (verts, lines, polys, strips), and where its polygons lie. A
/// mesh of polygons alone in 64-bit cell storage (VTK's default) is read in place; other meshes are copied.
struct CellCorners
{
  lps::IdSpan offsets, connectivity;
  std::size_t firstPolygon = 0, polygons = 0;

  explicit CellCorners(vtkPolyData* input)
  {
    vtkCellArray* polys = input->GetPolys();
    const bool onlyPolygons =
      input->GetNumberOfVerts() == 0 && input->GetNumberOfLines() == 0 && input->GetNumberOfStrips() == 0;
    if (onlyPolygons && polys && polys->IsStorage64Bit())
    {
      static_assert(sizeof(vtkTypeInt64) == sizeof(std::int64_t), "VTK's 64-bit ids are int64");
      vtkTypeInt64Array* offsetArray = polys->GetOffsetsArray64();
      vtkTypeInt64Array* cornerArray = polys->GetConnectivityArray64();
      this->offsets = lps::IdSpan(reinterpret_cast<const std::int64_t*>(offsetArray->GetPointer(0)),
        static_cast<std::size_t>(offsetArray->GetNumberOfValues()));
      this->connectivity = lps::IdSpan(reinterpret_cast<const std::int64_t*>(cornerArray->GetPointer(0)),
        static_cast<std::size_t>(cornerArray->GetNumberOfValues()));
      this->polygons = static_cast<std::size_t>(polys->GetNumberOfCells());
      return;
    }
    // Sized once: grown by doubling, the 1M benchmark sphere's 6M corner ids cost page faults and copies.
    std::size_t cellCount = 0, idCount = 0;
    for (vtkCellArray* cells : { input->GetVerts(), input->GetLines(), input->GetPolys(), input->GetStrips() })
    {
      if (cells)
      {
        cellCount += static_cast<std::size_t>(cells->GetNumberOfCells());
        idCount += static_cast<std::size_t>(cells->GetNumberOfConnectivityIds());
      }
    }
    this->ownOffsets.reserve(cellCount + 1);
    this->ownOffsets.push_back(0);
    this->ownConnectivity.reserve(idCount);
    for (vtkCellArray* cells : { input->GetVerts(), input->GetLines(), input->GetPolys(), input->GetStrips() })
    {
      if (cells == input->GetPolys())
      {
        this->firstPolygon = this->ownOffsets.size() - 1;
        this->polygons = cells ? static_cast<std::size_t>(cells->GetNumberOfCells()) : 0;
      }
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
        this->ownConnectivity.insert(this->ownConnectivity.end(), ids, ids + size);
        this->ownOffsets.push_back(static_cast<std::int64_t>(this->ownConnectivity.size()));
      }
    }
    this->offsets = this->ownOffsets;
    this->connectivity = this->ownConnectivity;
  }
  CellCorners(const CellCorners&) = delete; // the spans may point into the owned vectors
  CellCorners& operator=(const CellCorners&) = delete;

  /// True when every cell is a polygon: offsets and connectivity are then the polygon lists themselves.
  bool polygonsOnly() const { return this->firstPolygon == 0 && this->polygons + 1 == this->offsets.size(); }

  /// The polygons alone, as offsets from 0 and their corners.
  void polygonLists(std::vector<std::int64_t>& polygonOffsets, std::vector<std::int64_t>& corners) const
  {
    const std::int64_t begin = this->offsets[this->firstPolygon];
    polygonOffsets.assign(
      this->offsets.begin() + this->firstPolygon, this->offsets.begin() + this->firstPolygon + this->polygons + 1);
    for (std::int64_t& offset : polygonOffsets)
    {
      offset -= begin;
    }
    corners.assign(this->connectivity.begin() + begin, this->connectivity.begin() + begin + polygonOffsets.back());
  }

private:
  std::vector<std::int64_t> ownOffsets, ownConnectivity; // the copy of a mixed or 32-bit mesh
};

/// The face labels of the polygons made edge-connected per label (serial: connectSegments on the whole mesh).
using SegmentConnector = std::function<std::vector<std::int32_t>(lps::IdSpan offsets, lps::IdSpan corners,
  const std::vector<std::int32_t>& faceLabel, std::vector<std::int32_t>& vertexLabel)>;

lps::Points pointPositions(vtkPolyData* input)
{
  lps::Points positions(input->GetNumberOfPoints(), 3);
  for (vtkIdType k = 0; k < input->GetNumberOfPoints(); ++k)
  {
    input->GetPoint(k, positions.row(k).data());
  }
  return positions;
}

/// The output: the input with SegmentId on points and cells (the majority of each cell's corners), N and D. With a
/// connector, the polygons' labels are made edge-connected and the point labels follow them (the majority of each
/// point's polygons).
void attachSegmentation(vtkPolyData* input, vtkPolyData* output, std::vector<std::int32_t> vertexLabel,
  const double* variation, const double* density, double sigma, const SegmentConnector& connector)
{
  const CellCorners cells(input);
  std::vector<std::int32_t> faceLabels;
  if (connector && cells.polygonsOnly())
  {
    faceLabels = connector(cells.offsets, cells.connectivity,
      lps::majorityFaceLabels(cells.offsets, cells.connectivity, vertexLabel), vertexLabel);
  }
  else if (connector)
  {
    // The polygons first; the other cells then take the majority of their points' finished labels.
    std::vector<std::int64_t> offsets, corners;
    cells.polygonLists(offsets, corners);
    const std::vector<std::int32_t> polygonLabels =
      connector(offsets, corners, lps::majorityFaceLabels(offsets, corners, vertexLabel), vertexLabel);
    faceLabels = lps::majorityFaceLabels(cells.offsets, cells.connectivity, vertexLabel);
    std::copy(polygonLabels.begin(), polygonLabels.end(), faceLabels.begin() + cells.firstPolygon);
  }
  else
  {
    faceLabels = lps::majorityFaceLabels(cells.offsets, cells.connectivity, vertexLabel);
  }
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
  output->GetPointData()->AddArray(lps::adapters::newDoubleArray("LocalVariation", variation, n));
  output->GetPointData()->AddArray(lps::adapters::newDoubleArray("Density", density, n));
  output->GetCellData()->AddArray(cellLabels);
  output->GetCellData()->SetActiveScalars("SegmentId");
  // ParaView colours by the active point scalars first: clear them so that a new view shows the segments.
  output->GetPointData()->SetActiveAttribute(-1, vtkDataSetAttributes::SCALARS);
  output->GetFieldData()->AddArray(lps::adapters::newDoubleArray("SegmentationSigma", &sigma, 1));
}

/// The limbs of a mesh spread over processes (collective; surface built, no halo yet): found on the mesh gathered
/// onto process 0 (GatheredSurface.h) as in a serial run; limbOfPoint gets each point of the piece its owner's limb.
bool distributedLimbRegions(vtkAlgorithm* filter, const lps::DistributedSurface& surface, vtkPolyData* input,
  const lps::LimbOptions& options, std::vector<double>& limbOfPoint)
{
  lps::GatheredSurface whole;
  whole.gather(surface); // a copy: the segmentation grows its own halo on surface afterwards
  std::vector<double> rows;
  bool ok = true;
  if (whole.isRoot())
  {
    try
    {
      const std::vector<std::int32_t> limbs = lps::limbRegions(whole.positions(), whole.triangles(), options);
      rows.assign(limbs.begin(), limbs.end());
    }
    catch (const std::exception& e)
    {
      vtkErrorWithObjectMacro(filter, "Finding the limbs failed: " << e.what());
      ok = false;
    }
  }
  if (!lps::adapters::allOrReport(filter, whole.group(), ok, "could not find the limbs"))
  {
    return false;
  }
  limbOfPoint.assign(static_cast<std::size_t>(input->GetNumberOfPoints()), -1.0);
  whole.scatterToPiece(rows, 1, limbOfPoint.data());
  return true;
}

/// The options of the limbs kept apart: up to maximumLimbs, never more than n − 1.
lps::LimbOptions limbOptions(int maximumLimbs, int numberOfSegments)
{
  lps::LimbOptions options;
  options.maximumLimbs = std::max(0, std::min(maximumLimbs, numberOfSegments - 1));
  return options;
}

/// Steps 1–3 on each process's piece, step 4 on process 0 over the gathered segment graph (collective).
/// level: M of the piece's points; sigma ≤ 0: the mesh's mean edge length. Returns false after reporting.
bool distributedSegmentation(vtkAlgorithm* filter, vtkMultiProcessController* controller, vtkPolyData* input,
  vtkPolyData* output, const std::vector<double>& level, lps::SegmentationOptions options,
  const lps::LimbOptions& limbs, const lps::SegmentFinishing& finishing, int& segments, int& filled)
{
  lps::DistributedSurface surface;
  if (!lps::adapters::readDistributedSurface(filter, input, controller, surface))
  {
    return false;
  }
  std::vector<double> limbOfPoint;
  if (limbs.maximumLimbs > 0 && !distributedLimbRegions(filter, surface, input, limbs, limbOfPoint))
  {
    return false;
  }
  const lps::Communicator& group = surface.group();
  const std::int64_t vertices = group.sum(static_cast<std::int64_t>(surface.ownedCount()));
  if (options.numberOfSegments > vertices)
  {
    vtkErrorWithObjectMacro(filter,
      "NumberOfSegments is " << options.numberOfSegments << " but the mesh has only " << vertices << " points.");
    return false;
  }
  if (!(options.sigma > 0.0))
  {
    options.sigma = surface.meanEdgeLength();
  }
  surface.growRings(std::max(options.numberOfRings - 1, 0)); // the nr-balls of the owned vertices
  surface.finishHalo();
  filter->UpdateProgress(0.2);

  const std::size_t owned = surface.ownedCount();
  const std::vector<std::int32_t>& local = surface.pieceVertices();
  std::vector<double> localLevel(surface.vertexCount());
  surface.toLocalRows(level.data(), 1, localLevel.data());
  std::vector<std::int32_t> localLimb;
  if (limbs.maximumLimbs > 0) // collective: on every process, an empty piece's too
  {
    std::vector<double> rows(surface.vertexCount());
    surface.toLocalRows(limbOfPoint.data(), 1, rows.data());
    localLimb.assign(rows.begin(), rows.end());
  }
  lps::PieceSegmentation piece;
  try
  {
    piece = lps::segmentPiece(
      surface.positions(), surface.triangles(), localLevel, surface.globalIds(), owned, options,
      [&surface](double* rows, int components) { surface.exchange(rows, components); },
      [&group](bool mine) { return group.all(mine); }, lps::adapters::smpParallelFor(), localLimb);
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(filter, "Segmentation failed: " << e.what()); // the same options on every process
    return false;
  }
  filter->UpdateProgress(0.7);

  const std::vector<std::int32_t> ownedLabels = lps::mergeDistributedSegments(group, piece, options, segments);

  // Every point of the piece: its owner's label, N and D.
  const vtkIdType points = input->GetNumberOfPoints();
  const std::vector<std::int64_t>& rowOf = surface.ownedPieceRows();
  std::vector<double> labels(static_cast<std::size_t>(points)), variation(labels.size()), density(labels.size());
  for (std::size_t v = 0; v < owned; ++v)
  {
    labels[rowOf[v]] = ownedLabels[v];
    variation[rowOf[v]] = piece.variation[v];
    density[rowOf[v]] = piece.density[v];
  }
  surface.completePiece(labels.data(), 1);
  surface.completePiece(variation.data(), 1);
  surface.completePiece(density.data(), 1);
  SegmentConnector connector;
  if (finishing.changesFaces())
  {
    std::vector<std::int64_t> pointIds(local.size());
    for (std::size_t k = 0; k < local.size(); ++k)
    {
      pointIds[k] = surface.globalIds()[local[k]];
    }
    connector = [&group, &finishing, &filled, pointIds, positions = pointPositions(input)](lps::IdSpan offsets,
                  lps::IdSpan corners, const std::vector<std::int32_t>& faceLabel,
                  std::vector<std::int32_t>& vertexLabel) {
      return lps::finishDistributedSegments(
        group, finishing, pointIds, positions, offsets, corners, faceLabel, vertexLabel, filled);
    };
  }
  attachSegmentation(input, output, std::vector<std::int32_t>(labels.begin(), labels.end()), variation.data(),
    density.data(), options.sigma, connector);
  return true;
}

/// How a serial run ended: Aborted on request (the filter succeeds with an empty output), Failed after reporting.
enum class RunEnd
{
  Done,
  Aborted,
  Failed
};

/// Steps 1–4 and the label finishing on the whole mesh (one process). sigma ≤ 0: the mesh's mean edge length.
RunEnd serialSegmentation(vtkAlgorithm* filter, const lps::adapters::TriangleMeshView& mesh, vtkPolyData* input,
  vtkPolyData* output, const std::vector<double>& level, lps::SegmentationOptions options,
  const lps::LimbOptions& limbs, const lps::SegmentFinishing& finishing, int& segments, int& filled,
  lps::adapters::GeometryCache<lps::SegmentationOperators>& cache)
{
  lps::SegmentationResult result;
  try
  {
    const lps::SegmentationOperators& operators = cache.require(
      input, [](const lps::SegmentationOperators&) { return true; },
      [&] {
        return lps::buildSegmentationOperators(
          static_cast<std::size_t>(input->GetNumberOfPoints()), mesh.triangles, lps::adapters::smpParallelFor());
      });
    if (!(options.sigma > 0.0))
    {
      options.sigma = lps::meanEdgeLength(mesh.positions, mesh.triangles, operators.topology);
    }
    filter->UpdateProgress(0.1);
    if (filter->GetAbortExecute())
    {
      return RunEnd::Aborted;
    }
    // The core takes no progress callback: the abort is checked before and after it.
    const std::vector<std::int32_t> limbOf =
      limbs.maximumLimbs > 0 ? lps::limbRegions(mesh.positions, mesh.triangles, limbs) : std::vector<std::int32_t>();
    result = lps::labelSwopSegmentation(
      mesh.positions, mesh.triangles, level, options, operators, lps::adapters::smpParallelFor(), limbOf);
    if (filter->GetAbortExecute())
    {
      return RunEnd::Aborted;
    }
    // At 100k vertices the label swop is about a sixth of the run, the boundary smoothing after it the rest.
    filter->UpdateProgress(0.2);
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(filter, "Segmentation failed: " << e.what());
    return RunEnd::Failed;
  }
  segments = result.segments;
  if (result.geometricSegments > 0)
  {
    vtkWarningWithObjectMacro(filter,
      "The signature level is flat over much of the mesh: "
        << result.segments - result.geometricSegments << " segment(s) came from it, the other "
        << result.geometricSegments << " of the " << options.numberOfSegments
        << " asked were cut by geometry (the largest segment halved at its farthest points).");
  }
  SegmentConnector connector;
  if (finishing.changesFaces())
  {
    connector = [&mesh, &finishing, &filled](lps::IdSpan offsets, lps::IdSpan corners,
                  const std::vector<std::int32_t>& faceLabel, std::vector<std::int32_t>& vertexLabel) {
      std::vector<std::int32_t> finished(faceLabel);
      filled += lps::finishSegmentLabels(finishing, offsets, corners, mesh.positions, finished, vertexLabel);
      return finished;
    };
  }
  try
  {
    attachSegmentation(
      input, output, result.vertexLabel, result.variation.data(), result.density.data(), options.sigma, connector);
  }
  catch (const lps::Cancelled&)
  {
    return RunEnd::Aborted;
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(filter, "Segmentation failed: " << e.what());
    return RunEnd::Failed;
  }
  return RunEnd::Done;
}
/// What the user is told when the segments are not the n asked for, each holding faces.
void warnAboutSegmentCounts(vtkLabelSwopSegmentation* filter, vtkPolyData* output, int segments, int filled)
{
  const int wanted = filter->GetNumberOfSegments();
  if (segments > wanted)
  {
    vtkWarningWithObjectMacro(filter,
      "The mesh has " << segments << " connected parts, more than the " << wanted
                      << " segments asked for: each part keeps at least one segment.");
  }
  if (filled > 0)
  {
    vtkWarningWithObjectMacro(filter, << filled << " of the " << wanted
                                      << " segments asked for were left without a face of their own by the merge (a "
                                         "few vertices between segments): each was cut from the largest segment by "
                                         "geometry instead.");
  }
  // Every segment asked for holds faces, or a warning says how many do.
  if (vtkDataArray* faceLabels = output->GetCellData()->GetArray("SegmentId"))
  {
    std::vector<vtkIdType> faces;
    for (vtkIdType f = 0; f < faceLabels->GetNumberOfTuples(); ++f)
    {
      const auto label = static_cast<std::size_t>(faceLabels->GetTuple1(f));
      faces.resize(std::max(faces.size(), label + 1), 0);
      ++faces[label];
    }
    const auto withFaces = std::count_if(faces.begin(), faces.end(), [](vtkIdType c) { return c > 0; });
    if (withFaces < std::min<vtkIdType>(wanted, output->GetNumberOfPolys()))
    {
      vtkWarningWithObjectMacro(filter, << withFaces << " of the " << wanted
                                        << " segments asked for hold faces: the others are too small to hold a face "
                                           "of their own (a few vertices between segments).");
    }
  }
}
} // namespace

struct vtkLabelSwopSegmentation::OperatorCache : lps::adapters::GeometryCache<lps::SegmentationOperators>
{
};

vtkLabelSwopSegmentation::vtkLabelSwopSegmentation()
  : Cache(new OperatorCache)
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
  if (!this->CheckParameters())
  {
    return 0;
  }
  lps::adapters::TriangleMeshView mesh;
  int finishedWith = 0;
  const lps::adapters::SurfaceStart start =
    lps::adapters::startSurface(this, this->Controller, input, output, "the segmentation", mesh, finishedWith);
  if (start == lps::adapters::SurfaceStart::Finished)
  {
    return finishedWith;
  }
  const bool distributed = start == lps::adapters::SurfaceStart::Distributed;
  std::vector<double> level;
  const bool usable = this->ReadSignatureLevel(input, inputVector, distributed, level);
  if (distributed &&
    !lps::adapters::allOrReport(
      this, lps::adapters::ProcessGroup(this->Controller), usable, "has no usable signature level"))
  {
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
  lps::SegmentationOptions options = this->SegmentationOptionsOf(input);
  int filledByGeometry = 0;
  this->ReusedOperators = false;
  lps::SegmentFinishing finishing;
  finishing.connect = this->ConnectSegments != 0;
  finishing.reach = this->BoundaryReach;
  finishing.smoothness = this->BoundarySmoothness;
  finishing.wanted = this->NumberOfSegments;
  finishing.parallelFor = lps::adapters::smpParallelFor();
  int segments = 0;
  const lps::LimbOptions limbs =
    limbOptions(this->MergeCriterion == MERGE_BY_SIGNATURE_WARD ? this->MaximumLimbs : 0, this->NumberOfSegments);
  if (distributed)
  {
    if (!lps::adapters::ProcessGroup(this->Controller).all(options.sigma > 0.0))
    {
      options.sigma = 0.0; // every process then uses the global mean edge length
    }
    // Abort requests are not honoured here: a process that stopped alone would leave the others waiting.
    if (!distributedSegmentation(
          this, this->Controller, input, output, level, options, limbs, finishing, segments, filledByGeometry))
    {
      return 0;
    }
  }
  else
  {
    finishing.progress = lps::adapters::progressReporter(this, 0.2, 0.97);
    const RunEnd end = serialSegmentation(
      this, mesh, input, output, level, options, limbs, finishing, segments, filledByGeometry, *this->Cache);
    this->ReusedOperators = this->Cache->reused();
    switch (end)
    {
      case RunEnd::Done:
        break;
      case RunEnd::Aborted:
        return 1;
      case RunEnd::Failed:
        return 0;
    }
  }
  warnAboutSegmentCounts(this, output, segments, filledByGeometry);
  this->UpdateProgress(1.0);
  return 1;
}

bool vtkLabelSwopSegmentation::CheckParameters()
{
  // Each bad parameter named on its own, with its range.
  if (this->NumberOfSegments < 1)
  {
    vtkErrorMacro("NumberOfSegments is " << this->NumberOfSegments << "; use 1 or more segments.");
    return false;
  }
  if (this->NumberOfRings < 0)
  {
    vtkErrorMacro("NumberOfRings is " << this->NumberOfRings << "; use 0 or more rings.");
    return false;
  }
  if (!(this->Sigma >= 0.0) || !std::isfinite(this->Sigma))
  {
    vtkErrorMacro("Sigma is " << this->Sigma << "; use a finite Sigma >= 0 (0: the signature's sigma).");
    return false;
  }
  if (!(this->CreaseWeight >= 0.0) || !std::isfinite(this->CreaseWeight))
  {
    vtkErrorMacro("CreaseWeight is " << this->CreaseWeight << "; use a finite CreaseWeight >= 0.");
    return false;
  }
  if (!(this->CreaseFactor >= 0.0) || !std::isfinite(this->CreaseFactor))
  {
    vtkErrorMacro("CreaseFactor is " << this->CreaseFactor << "; use a finite CreaseFactor >= 0 (0: no factor).");
    return false;
  }
  if (!(this->ShortCutExponent >= 0.0) || !std::isfinite(this->ShortCutExponent))
  {
    vtkErrorMacro("ShortCutExponent is " << this->ShortCutExponent
                                         << "; use a finite ShortCutExponent >= 0 (0: the plain Ward cost).");
    return false;
  }
  if (this->MaximumLimbs < 0 || this->MaximumLimbs > lps::kMaximumRegions)
  {
    vtkErrorMacro("MaximumLimbs is " << this->MaximumLimbs << "; use 0 to " << lps::kMaximumRegions
                                     << " limbs (0: no limbs kept apart).");
    return false;
  }
  if (!(this->BoundaryReach >= 0.0) || !(this->BoundaryReach <= 1.0) || !(this->BoundarySmoothness > 0.0) ||
    !std::isfinite(this->BoundarySmoothness))
  {
    vtkErrorMacro("BoundaryReach is " << this->BoundaryReach << " and BoundarySmoothness " << this->BoundarySmoothness
                                      << "; use BoundaryReach in [0, 1] (a fraction of the square root of the "
                                         "surface area; 0: no boundary smoothing) and a finite "
                                         "BoundarySmoothness > 0.");
    return false;
  }
  return true;
}

bool vtkLabelSwopSegmentation::ReadSignatureLevel(
  vtkPolyData* input, vtkInformationVector** inputVector, bool distributed, std::vector<double>& level)
{
  const vtkIdType n = input->GetNumberOfPoints();
  level.assign(static_cast<std::size_t>(n), 0.0);
  vtkDataArray* signature = this->GetInputArrayToProcess(0, inputVector);
  signature = signature ? signature : input->GetPointData()->GetArray("LPS");
  if (!signature || signature->GetNumberOfTuples() != n)
  {
    vtkErrorMacro("The input has no point signature (default LPS): apply Laplacian Pyramid Signature first.");
    return false;
  }
  // The robust LPS (its mode in the field data) holds S_k⁺, S_k⁻ per level: its feature is their sum, |h_k|.
  const bool robust = signature == input->GetPointData()->GetArray("LPS") &&
    lps::adapters::fieldRecord(input->GetFieldData(), "LPSRobust").value_or(0.0) != 0.0 &&
    signature->GetNumberOfComponents() % 2 == 0;
  const int levels = robust ? signature->GetNumberOfComponents() / 2 : signature->GetNumberOfComponents();
  const int chosen = robust ? this->RobustLevel : this->Level;
  if (chosen < 1 || chosen > levels)
  {
    vtkErrorMacro(<< (robust ? "RobustLevel is " : "Level is ") << chosen << " but the " << (robust ? "robust " : "")
                  << "signature has levels 1.." << levels << "; choose one of those.");
    return false;
  }
  if (!distributed && this->NumberOfSegments > n)
  {
    vtkErrorMacro("NumberOfSegments is " << this->NumberOfSegments << " but the mesh has only " << n << " points.");
    return false;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    level[static_cast<std::size_t>(i)] = robust
      ? signature->GetComponent(i, 2 * (chosen - 1)) + signature->GetComponent(i, 2 * (chosen - 1) + 1)
      : signature->GetComponent(i, chosen - 1);
    if (!std::isfinite(level[static_cast<std::size_t>(i)]))
    {
      vtkErrorMacro("The signature level " << chosen << " is not finite at point " << i
                                           << ": recompute the signature on a mesh without NaN or Inf "
                                              "coordinates.");
      return false;
    }
  }
  return true;
}

lps::SegmentationOptions vtkLabelSwopSegmentation::SegmentationOptionsOf(vtkPolyData* input)
{
  lps::SegmentationOptions options;
  options.numberOfSegments = this->NumberOfSegments;
  options.numberOfRings = this->NumberOfRings;
  options.mode = this->ExemplarMode == EXEMPLARS_AT_MINIMA ? lps::ExemplarMode::Minima : lps::ExemplarMode::Maxima;
  options.creaseWeight = this->CreaseWeight;
  options.creaseFactor = this->CreaseFactor;
  options.shortCutExponent = this->ShortCutExponent;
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
  return options;
}

void vtkLabelSwopSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "NumberOfRings: " << this->NumberOfRings << "\n";
  os << indent << "Sigma: " << this->Sigma << "\n";
  os << indent << "ExemplarMode: " << (this->ExemplarMode == EXEMPLARS_AT_MINIMA ? "Minima" : "Maxima") << "\n";
  os << indent
     << "MergeCriterion: " << (this->MergeCriterion == MERGE_BY_BOUNDARY_DENSITY ? "BoundaryDensity" : "SignatureWard")
     << "\n";
  os << indent << "CreaseWeight: " << this->CreaseWeight << "\n";
  os << indent << "CreaseFactor: " << this->CreaseFactor << "\n";
  os << indent << "ShortCutExponent: " << this->ShortCutExponent << "\n";
  os << indent << "MaximumLimbs: " << this->MaximumLimbs << "\n";
  os << indent << "BoundaryReach: " << this->BoundaryReach << "\n";
  os << indent << "BoundarySmoothness: " << this->BoundarySmoothness << "\n";
  os << indent << "ConnectSegments: " << this->ConnectSegments << "\n";
}
