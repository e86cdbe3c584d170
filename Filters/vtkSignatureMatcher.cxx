#include "vtkSignatureMatcher.h"

#include "ChiSquareMatching.h"
#include "GeodesicBall.h"
#include "MeshTopology.h"
#include "lpsDistributedSurface.h"
#include "lpsGeometryCache.h"
#include "lpsVTKMeshConversion.h"
#include "lpsVTKSelection.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSelection.h>
#include <vtkSelectionNode.h>
#include <vtkVariant.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

vtkStandardNewMacro(vtkSignatureMatcher);

void vtkSignatureMatcher::AddSourcePointId(vtkIdType id)
{
  this->SourcePointIds.push_back(id);
  this->Modified();
}

void vtkSignatureMatcher::RemoveAllSourcePointIds()
{
  if (!this->SourcePointIds.empty())
  {
    this->SourcePointIds.clear();
    this->Modified();
  }
}

int vtkSignatureMatcher::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 2 ? "vtkSelection" : "vtkPolyData");
  if (port > 0)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{
/// The signature arrays to compare: the selected ones (SetInputArrayToProcess), else ContextLPS on each mesh;
/// checked for a common width and one tuple per point; false after reporting.
bool signatureArrays(vtkSignatureMatcher* self, vtkPolyData* target, vtkPolyData* source,
  vtkDataArray*& targetSignature, vtkDataArray*& sourceSignature)
{
  // No (or an empty) array selection means the default, ContextLPS.
  targetSignature = targetSignature ? targetSignature : target->GetPointData()->GetArray("ContextLPS");
  sourceSignature = sourceSignature ? sourceSignature : source->GetPointData()->GetArray("ContextLPS");
  if (!targetSignature || !sourceSignature)
  {
    vtkErrorWithObjectMacro(self,
      "The " << (!targetSignature ? "target" : "source")
             << " mesh has no signature array to match (default ContextLPS): apply Context Signature "
                "first, or choose the array with SetInputArrayToProcess.");
    return false;
  }
  // Which mode made each context is in the field data (ContextRobust): the two must be of one kind.
  const auto robustContext = [](vtkPolyData* mesh) {
    return lps::adapters::fieldRecord(mesh->GetFieldData(), "ContextRobust").value_or(0.0) != 0.0;
  };
  if (source != target && robustContext(source) != robustContext(target))
  {
    vtkErrorWithObjectMacro(self,
      "The " << (robustContext(source) ? "source" : "target") << " mesh holds the robust context and the "
             << (robustContext(source) ? "target" : "source")
             << " the paper's (field data ContextRobust): compute both in the same mode.");
    return false;
  }
  if (targetSignature->GetNumberOfComponents() != sourceSignature->GetNumberOfComponents())
  {
    vtkErrorWithObjectMacro(self,
      "The source signature has " << sourceSignature->GetNumberOfComponents() << " components and the target's "
                                  << targetSignature->GetNumberOfComponents()
                                  << ": compute both with the same levels and rings.");
    return false;
  }
  if (targetSignature->GetNumberOfTuples() != target->GetNumberOfPoints() ||
    sourceSignature->GetNumberOfTuples() != source->GetNumberOfPoints())
  {
    vtkErrorWithObjectMacro(self, "The signature array must be a point array (one tuple per point).");
    return false;
  }
  return true;
}

enum class Sources
{
  Ok,
  Empty, ///< an empty selection: empty output, a warning
  Bad
};

/// The source points: the selection's point ids when one is connected, else SourcePointIds, else SourcePointId;
/// each checked against the source mesh.
Sources sourcePoints(vtkSignatureMatcher* self, vtkInformationVector* selectionInput,
  const std::vector<vtkIdType>& configured, vtkPolyData* source, std::vector<vtkIdType>& sources)
{
  sources = configured;
  if (selectionInput->GetNumberOfInformationObjects() > 0)
  {
    sources.clear();
    vtkSelection* selection = vtkSelection::GetData(selectionInput, 0);
    if (!selection || !lps::adapters::selectedPointIds(selection, sources))
    {
      vtkErrorWithObjectMacro(self,
        "The selection must pick points by id (ParaView: Select Points On, or an ID selection of "
        "points); cell or frustum selections are not supported.");
      return Sources::Bad;
    }
    if (sources.empty())
    {
      vtkWarningWithObjectMacro(self, "The selection holds no points; the output is empty.");
      return Sources::Empty;
    }
  }
  if (sources.empty())
  {
    sources.push_back(self->GetSourcePointId());
  }
  for (const vtkIdType id : sources)
  {
    if (id < 0 || id >= source->GetNumberOfPoints())
    {
      vtkErrorWithObjectMacro(self,
        "Source point " << id << " is out of range: the source mesh has " << source->GetNumberOfPoints()
                        << " points (ids 0.." << source->GetNumberOfPoints() - 1 << ").");
      return Sources::Bad;
    }
  }
  return Sources::Ok;
}

/// What the matcher keeps of a target mesh between runs on the same geometry.
struct MeshGeometry
{
  lps::adapters::TriangleMeshView mesh;
  double meanEdge = 0.0;
  double area = 0.0;
  lps::SparseRows oneRings; ///< built only for a run that excludes a geodesic ball
};

/// The target mesh's geometry the candidate selection needs: the kept mesh (positions, one-rings), the merge
/// distance (MergeDistanceFactor × mean edge length) and, on the source's own mesh, the exclusion ball's radius.
struct TargetGeometry
{
  const MeshGeometry* measured = nullptr; ///< in the filter's cache, for this run
  double mergeDistance = 0.0;
  bool excludeSource = false;
  double exclusionDistance = 0.0;
};

/// The target as a triangle mesh with its mean edge, area and (withRings) one-rings; throws on a mesh it cannot
/// read.
MeshGeometry measureTarget(vtkPolyData* target, bool withRings)
{
  MeshGeometry measured;
  measured.mesh = lps::adapters::toTriangleMesh(target);
  const lps::adapters::TriangleMeshView& mesh = measured.mesh;
  // A NaN position makes the mean edge length, hence the merge distance, NaN: merging would silently stop.
  const lps::adapters::NonFinitePoints bad = lps::adapters::nonFinitePoints(mesh.positions);
  if (bad.count > 0)
  {
    throw std::invalid_argument(
      lps::adapters::nonFiniteMessage(bad) + " (the target); remove or fix those points first");
  }
  if (mesh.triangles.rows() > 0)
  {
    const lps::MeshTopology topology =
      lps::buildMeshTopology(static_cast<std::size_t>(mesh.positions.rows()), mesh.triangles);
    measured.meanEdge = lps::meanEdgeLength(mesh.positions, mesh.triangles, topology);
    measured.area = lps::surfaceArea(mesh.positions, mesh.triangles);
    if (withRings)
    {
      measured.oneRings = lps::buildOneRings(mesh.triangles, topology);
    }
  }
  return measured;
}

bool targetGeometry(vtkSignatureMatcher* self, vtkPolyData* target, bool sameMesh, TargetGeometry& geometry,
  lps::adapters::GeometryCache<MeshGeometry>& cache)
{
  // On its own mesh the source's neighbours look most like it; leave out its geodesic ball so that the candidates
  // are other places (the mirror point of a symmetric shape). The radius scales with the shape, not the sampling.
  geometry.excludeSource = sameMesh && !self->GetIncludeSource();
  const bool withRings = geometry.excludeSource && self->GetExclusionRadius() > 0.0;
  try
  {
    geometry.measured = &cache.require(
      target, [&](const MeshGeometry& kept) { return !withRings || kept.oneRings.rows() > 0; },
      [&] { return measureTarget(target, withRings); });
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(self, "Cannot use the target mesh: " << e.what() << ".");
    return false;
  }
  geometry.mergeDistance = self->GetMergeDistanceFactor() * geometry.measured->meanEdge;
  geometry.exclusionDistance = withRings && geometry.measured->mesh.triangles.rows() > 0
    ? self->GetExclusionRadius() * std::sqrt(geometry.measured->area)
    : 0.0;
  return true;
}

/// One NaN in the source's signature would make every distance NaN; one in the target's, that vertex's.
bool finiteSignatures(vtkSignatureMatcher* self, const double* targetValues, std::size_t targetCount,
  const double* sourceValues, std::size_t sourceCount)
{
  for (const auto& [values, count, which] :
    { std::make_tuple(targetValues, targetCount, "target"), std::make_tuple(sourceValues, sourceCount, "source") })
  {
    if (!std::all_of(values, values + count, [](double v) { return std::isfinite(v); }))
    {
      vtkErrorWithObjectMacro(self,
        "The " << which
               << " signature has NaN or infinite values: recompute it on a mesh without "
                  "NaN or Inf coordinates.");
      return false;
    }
  }
  return true;
}

/// The outputs being filled: the χ² distance of every target point to each source (one component per source), and
/// the candidates as points with their target id, distance, rank and source.
struct MatchArrays
{
  vtkNew<vtkDoubleArray> distance;
  vtkNew<vtkPoints> points;
  vtkNew<vtkIdTypeArray> pointIds;
  vtkNew<vtkDoubleArray> candidateDistances;
  vtkNew<vtkIntArray> ranks;
  vtkNew<vtkIdTypeArray> sourceIds;

  MatchArrays(std::size_t points, std::size_t sources)
  {
    this->distance->SetName("ChiSquareDistance");
    this->distance->SetNumberOfComponents(static_cast<int>(sources));
    this->distance->SetNumberOfTuples(static_cast<vtkIdType>(points));
    this->points->SetDataTypeToDouble();
    this->pointIds->SetName("PointId");
    this->candidateDistances->SetName("ChiSquareDistance");
    this->ranks->SetName("Rank");
    this->sourceIds->SetName("SourcePointId");
  }

  void attach(vtkPolyData* target, vtkPolyData* output, vtkPolyData* candidates) const
  {
    output->ShallowCopy(target);
    output->GetPointData()->AddArray(this->distance);
    output->GetPointData()->SetActiveScalars("ChiSquareDistance");
    candidates->SetPoints(this->points);
    vtkNew<vtkCellArray> vertices;
    for (vtkIdType i = 0; i < this->points->GetNumberOfPoints(); ++i)
    {
      vertices->InsertNextCell(1, &i);
    }
    candidates->SetVerts(vertices);
    candidates->GetPointData()->AddArray(this->pointIds);
    candidates->GetPointData()->AddArray(this->candidateDistances);
    candidates->GetPointData()->AddArray(this->ranks);
    candidates->GetPointData()->AddArray(this->sourceIds);
  }
};

/// The vertices that cannot be candidates of source point s: its geodesic ball on its own mesh (or s alone).
std::vector<std::int32_t> excludedVertices(const TargetGeometry& geometry, vtkIdType s)
{
  std::vector<std::int32_t> excluded;
  if (geometry.exclusionDistance > 0.0)
  {
    for (const lps::BallVertex& b : lps::geodesicBall(geometry.measured->mesh.positions, geometry.measured->oneRings,
           static_cast<std::size_t>(s), geometry.exclusionDistance))
    {
      excluded.push_back(b.vertex);
    }
  }
  else if (geometry.excludeSource)
  {
    excluded.push_back(static_cast<std::int32_t>(s));
  }
  return excluded;
}
/// Same mesh, robust context with handedness: the width of one scale (m signature values, then χ⁺ and χ⁻), so that
/// the query can be the source's mirror image (χ⁺ and χ⁻ of each scale swapped), whose best match is its symmetric
/// counterpart; 0 when the context has no handedness.
std::size_t mirroredScaleWidth(vtkPolyData* target, std::size_t width)
{
  vtkFieldData* field = target->GetFieldData();
  const double handedness = lps::adapters::fieldRecord(field, "ContextHandedness").value_or(0.0);
  const double scales = lps::adapters::fieldRecord(field, "ContextScales").value_or(0.0);
  if (handedness > 0.0 && scales >= 1.0)
  {
    const auto count = static_cast<std::size_t>(scales);
    if (width % count == 0 && width / count >= 3)
    {
      return width / count;
    }
  }
  return 0;
}

/// The χ² distance of every target vertex to each source point's signature (mirrored: see mirroredScaleWidth), and
/// its best candidates, into arrays. False when aborted.
bool matchEverySource(vtkSignatureMatcher* filter, vtkPolyData* target, const TargetGeometry& geometry,
  const double* targetValues, const double* sourceValues, std::size_t width, std::size_t mirrored,
  const std::vector<vtkIdType>& sources, MatchArrays& arrays)
{
  const std::size_t n = static_cast<std::size_t>(target->GetNumberOfPoints());
  std::vector<double> distances(n), query(width);
  const lps::ParallelFor parallel = lps::adapters::smpParallelFor();
  for (std::size_t s = 0; s < sources.size(); ++s)
  {
    const double* own = sourceValues + static_cast<std::size_t>(sources[s]) * width;
    std::copy(own, own + width, query.begin());
    for (std::size_t first = 0; mirrored > 0 && first < width; first += mirrored)
    {
      std::swap(query[first + mirrored - 2], query[first + mirrored - 1]);
    }
    lps::chiSquareDistances(targetValues, n, width, query.data(), distances.data(), parallel);
    for (std::size_t i = 0; i < n; ++i)
    {
      arrays.distance->SetComponent(static_cast<vtkIdType>(i), static_cast<int>(s), distances[i]);
    }
    const std::vector<lps::Candidate> best = lps::selectCandidates(distances, geometry.measured->mesh.positions,
      filter->GetNumberOfCandidates(), geometry.mergeDistance, excludedVertices(geometry, sources[s]));
    for (std::size_t r = 0; r < best.size(); ++r)
    {
      arrays.points->InsertNextPoint(target->GetPoint(best[r].pointId));
      arrays.pointIds->InsertNextValue(best[r].pointId);
      arrays.candidateDistances->InsertNextValue(best[r].distance);
      arrays.ranks->InsertNextValue(static_cast<int>(r + 1));
      arrays.sourceIds->InsertNextValue(sources[s]);
    }
    filter->UpdateProgress(static_cast<double>(s + 1) / sources.size());
    if (filter->GetAbortExecute())
    {
      return false;
    }
  }
  return true;
}
} // namespace

struct vtkSignatureMatcher::GeometryCache : lps::adapters::GeometryCache<MeshGeometry>
{
};

vtkSignatureMatcher::vtkSignatureMatcher()
  : Cache(new GeometryCache)
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "ContextLPS");
}

vtkSignatureMatcher::~vtkSignatureMatcher() = default;

int vtkSignatureMatcher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* target = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* source =
    inputVector[1]->GetNumberOfInformationObjects() > 0 ? vtkPolyData::GetData(inputVector[1], 0) : nullptr;
  const bool sameMesh = source == nullptr;
  source = sameMesh ? target : source;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* candidatesOut = vtkPolyData::GetData(outputVector, 1);
  if (!target || !output || !candidatesOut)
  {
    vtkErrorMacro("Input or output is not a vtkPolyData.");
    return 0;
  }
  if (!this->CheckParameters())
  {
    return 0;
  }
  int finishedWith = 0;
  if (lps::adapters::startPointSet(this, vtkMultiProcessController::GetGlobalController(), target, output, finishedWith,
        "χ² matching ranks every vertex against the query and keeps the best candidates of the whole mesh (not "
        "implemented across processes)") != lps::adapters::SurfaceStart::Serial)
  {
    return finishedWith;
  }
  if (target->GetNumberOfPoints() == 0)
  {
    vtkWarningMacro("The target mesh is empty; the output is empty.");
    return 1;
  }
  vtkDataArray* targetSignature = this->GetInputArrayToProcess(0, target);
  vtkDataArray* sourceSignature = this->GetInputArrayToProcess(0, source);
  if (!signatureArrays(this, target, source, targetSignature, sourceSignature))
  {
    return 0;
  }
  std::vector<vtkIdType> sources;
  switch (sourcePoints(this, inputVector[2], this->SourcePointIds, source, sources))
  {
    case Sources::Ok:
      break;
    case Sources::Empty:
      return 1;
    case Sources::Bad:
      return 0;
  }
  TargetGeometry geometry;
  const bool measured = targetGeometry(this, target, sameMesh, geometry, *this->Cache);
  this->ReusedGeometry = measured && this->Cache->reused();
  if (!measured)
  {
    return 0;
  }
  const std::size_t n = static_cast<std::size_t>(target->GetNumberOfPoints());
  const std::size_t width = static_cast<std::size_t>(targetSignature->GetNumberOfComponents());
  std::vector<double> targetCopy, sourceCopy;
  const double* targetValues = lps::adapters::contiguousDoubles(targetSignature, targetCopy);
  const double* sourceValues = sameMesh ? targetValues : lps::adapters::contiguousDoubles(sourceSignature, sourceCopy);
  if (!finiteSignatures(
        this, targetValues, n * width, sourceValues, static_cast<std::size_t>(source->GetNumberOfPoints()) * width))
  {
    return 0;
  }

  MatchArrays arrays(n, sources.size());
  const std::size_t mirrored = sameMesh && this->MirrorHandedness ? mirroredScaleWidth(target, width) : 0;
  if (!matchEverySource(this, target, geometry, targetValues, sourceValues, width, mirrored, sources, arrays))
  {
    return 1; // aborted
  }
  arrays.attach(target, output, candidatesOut);
  return 1;
}

bool vtkSignatureMatcher::CheckParameters()
{
  if (this->NumberOfCandidates < 1)
  {
    vtkErrorMacro("NumberOfCandidates is " << this->NumberOfCandidates << "; set it to 1 or more (default "
                                           << DefaultNumberOfCandidates << ").");
    return false;
  }
  if (!(this->MergeDistanceFactor >= 0.0) || !std::isfinite(this->MergeDistanceFactor))
  {
    vtkErrorMacro("MergeDistanceFactor is " << this->MergeDistanceFactor << "; set it to 0 or more (default "
                                            << DefaultMergeDistanceFactor << ").");
    return false;
  }
  if (!(this->ExclusionRadius >= 0.0) || !std::isfinite(this->ExclusionRadius))
  {
    vtkErrorMacro("ExclusionRadius is " << this->ExclusionRadius
                                        << "; set it to 0 or more, a fraction of the square root of the surface "
                                           "area (0 excludes the source point only; default "
                                        << DefaultExclusionRadius << ").");
    return false;
  }
  return true;
}

void vtkSignatureMatcher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SourcePointId: " << this->SourcePointId << "\n";
  os << indent << "SourcePointIds: " << this->SourcePointIds.size() << "\n";
  os << indent << "NumberOfCandidates: " << this->NumberOfCandidates << "\n";
  os << indent << "MergeDistanceFactor: " << this->MergeDistanceFactor << "\n";
  os << indent << "IncludeSource: " << this->IncludeSource << "\n";
  os << indent << "ExclusionRadius: " << this->ExclusionRadius << "\n";
  os << indent << "MirrorHandedness: " << (this->MirrorHandedness ? "on" : "off") << "\n";
}
