#include "vtkSignatureMatcher.h"

#include "ChiSquareMatching.h"
#include "GeodesicBall.h"
#include "MeshTopology.h"
#include "lpsDistributedSurface.h"
#include "lpsVTKMeshConversion.h"
#include "lpsVTKSelection.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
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

vtkSignatureMatcher::vtkSignatureMatcher()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "ContextLPS");
}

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

int vtkSignatureMatcher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* target = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* source =
    inputVector[1]->GetNumberOfInformationObjects() > 0 ? vtkPolyData::GetData(inputVector[1], 0) : nullptr;
  const bool sameMesh = source == nullptr;
  if (sameMesh)
  {
    source = target;
  }
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* candidatesOut = vtkPolyData::GetData(outputVector, 1);
  if (!target || !output || !candidatesOut)
  {
    vtkErrorMacro("Input or output is not a vtkPolyData.");
    return 0;
  }
  switch (lps::adapters::serialOnly(this, target, "χ² matching",
    "it ranks every vertex against the query and keeps the best candidates of the whole mesh (not "
    "implemented across processes)"))
  {
    case lps::adapters::SerialOnly::Proceed:
      break;
    case lps::adapters::SerialOnly::PassThrough:
      output->ShallowCopy(target);
      return 1;
    case lps::adapters::SerialOnly::Refused:
      return 0;
  }
  if (this->NumberOfCandidates < 1)
  {
    vtkErrorMacro("NumberOfCandidates is " << this->NumberOfCandidates << "; set it to 1 or more (default 3).");
    return 0;
  }
  if (!(this->MergeDistanceFactor >= 0.0) || !std::isfinite(this->MergeDistanceFactor))
  {
    vtkErrorMacro("MergeDistanceFactor is " << this->MergeDistanceFactor << "; set it to 0 or more (default 10).");
    return 0;
  }
  if (!(this->ExclusionRadius >= 0.0) || !std::isfinite(this->ExclusionRadius))
  {
    vtkErrorMacro("ExclusionRadius is " << this->ExclusionRadius
                                        << "; set it to 0 or more, a fraction of the square root of the surface "
                                           "area (0 excludes the source point only; default "
                                        << DefaultExclusionRadius << ").");
    return 0;
  }
  if (target->GetNumberOfPoints() == 0)
  {
    vtkWarningMacro("The target mesh is empty; the output is empty.");
    return 1;
  }
  // No (or an empty) array selection means the default, ContextLPS.
  vtkDataArray* targetSignature = this->GetInputArrayToProcess(0, target);
  targetSignature = targetSignature ? targetSignature : target->GetPointData()->GetArray("ContextLPS");
  vtkDataArray* sourceSignature = this->GetInputArrayToProcess(0, source);
  sourceSignature = sourceSignature ? sourceSignature : source->GetPointData()->GetArray("ContextLPS");
  if (!targetSignature || !sourceSignature)
  {
    vtkErrorMacro("The " << (!targetSignature ? "target" : "source")
                         << " mesh has no signature array to match (default ContextLPS): apply Context Signature "
                            "first, or choose the array with SetInputArrayToProcess.");
    return 0;
  }
  if (targetSignature->GetNumberOfComponents() != sourceSignature->GetNumberOfComponents())
  {
    vtkErrorMacro("The source signature has "
      << sourceSignature->GetNumberOfComponents() << " components and the target's "
      << targetSignature->GetNumberOfComponents() << ": compute both with the same levels and rings.");
    return 0;
  }
  if (targetSignature->GetNumberOfTuples() != target->GetNumberOfPoints() ||
    sourceSignature->GetNumberOfTuples() != source->GetNumberOfPoints())
  {
    vtkErrorMacro("The signature array must be a point array (one tuple per point).");
    return 0;
  }
  std::vector<vtkIdType> sources = this->SourcePointIds;
  if (inputVector[2]->GetNumberOfInformationObjects() > 0)
  {
    sources.clear();
    vtkSelection* selection = vtkSelection::GetData(inputVector[2], 0);
    if (!selection || !lps::adapters::selectedPointIds(selection, sources))
    {
      vtkErrorMacro("The selection must pick points by id (ParaView: Select Points On, or an ID selection of "
                    "points); cell or frustum selections are not supported.");
      return 0;
    }
    if (sources.empty())
    {
      vtkWarningMacro("The selection holds no points; the output is empty.");
      return 1;
    }
  }
  if (sources.empty())
  {
    sources.push_back(this->SourcePointId);
  }
  for (const vtkIdType id : sources)
  {
    if (id < 0 || id >= source->GetNumberOfPoints())
    {
      vtkErrorMacro("Source point " << id << " is out of range: the source mesh has " << source->GetNumberOfPoints()
                                    << " points (ids 0.." << source->GetNumberOfPoints() - 1 << ").");
      return 0;
    }
  }

  lps::adapters::TriangleMeshView mesh;
  try
  {
    mesh = lps::adapters::toTriangleMesh(target);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot read the target mesh: " << e.what());
    return 0;
  }
  // A NaN position makes the mean edge length, hence the merge distance, NaN: merging would silently stop.
  if (!mesh.positions.allFinite())
  {
    vtkErrorMacro("The target mesh has NaN or infinite point coordinates; remove or fix those points first.");
    return 0;
  }
  const lps::MeshTopology topology =
    lps::buildMeshTopology(static_cast<std::size_t>(mesh.positions.rows()), mesh.triangles);
  const double edge = mesh.triangles.rows() > 0 ? lps::meanEdgeLength(mesh.positions, mesh.triangles, topology) : 0.0;
  const double mergeDistance = this->MergeDistanceFactor * edge;
  // On its own mesh the source's neighbours look most like it; leave out its geodesic ball so that the candidates
  // are other places (the mirror point of a symmetric shape). The radius scales with the shape, not the sampling.
  const bool excludeSource = sameMesh && !this->IncludeSource;
  const double exclusionDistance = excludeSource && mesh.triangles.rows() > 0
    ? this->ExclusionRadius * std::sqrt(lps::surfaceArea(mesh.positions, mesh.triangles))
    : 0.0;
  const lps::SparseRows oneRings =
    exclusionDistance > 0.0 ? lps::buildOneRings(mesh.triangles, topology) : lps::SparseRows{};

  const std::size_t n = static_cast<std::size_t>(target->GetNumberOfPoints());
  const std::size_t width = static_cast<std::size_t>(targetSignature->GetNumberOfComponents());
  std::vector<double> targetCopy, sourceCopy;
  const double* targetValues = lps::adapters::contiguousDoubles(targetSignature, targetCopy);
  const double* sourceValues = sameMesh ? targetValues : lps::adapters::contiguousDoubles(sourceSignature, sourceCopy);

  auto distanceArray = vtkSmartPointer<vtkDoubleArray>::New();
  distanceArray->SetName("ChiSquareDistance");
  distanceArray->SetNumberOfComponents(static_cast<int>(sources.size()));
  distanceArray->SetNumberOfTuples(static_cast<vtkIdType>(n));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto pointIds = vtkSmartPointer<vtkIdTypeArray>::New();
  pointIds->SetName("PointId");
  auto candidateDistances = vtkSmartPointer<vtkDoubleArray>::New();
  candidateDistances->SetName("ChiSquareDistance");
  auto ranks = vtkSmartPointer<vtkIntArray>::New();
  ranks->SetName("Rank");
  auto sourceIds = vtkSmartPointer<vtkIdTypeArray>::New();
  sourceIds->SetName("SourcePointId");

  // One NaN in the source's signature would make every distance NaN; one in the target's, that vertex's.
  for (const auto& [values, count, which] : { std::make_tuple(targetValues, n * width, "target"),
         std::make_tuple(sourceValues, static_cast<std::size_t>(source->GetNumberOfPoints()) * width, "source") })
  {
    if (!std::all_of(values, values + count, [](double v) { return std::isfinite(v); }))
    {
      vtkErrorMacro("The " << which
                           << " signature has NaN or infinite values: recompute it on a mesh without "
                              "NaN or Inf coordinates.");
      return 0;
    }
  }

  std::vector<double> distances(n);
  const lps::ParallelFor parallel = lps::adapters::smpParallelFor();
  for (std::size_t s = 0; s < sources.size(); ++s)
  {
    lps::chiSquareDistances(
      targetValues, n, width, sourceValues + static_cast<std::size_t>(sources[s]) * width, distances.data(), parallel);
    for (std::size_t i = 0; i < n; ++i)
    {
      distanceArray->SetComponent(static_cast<vtkIdType>(i), static_cast<int>(s), distances[i]);
    }
    std::vector<std::int32_t> excluded;
    if (exclusionDistance > 0.0)
    {
      for (const lps::BallVertex& b :
        lps::geodesicBall(mesh.positions, oneRings, static_cast<std::size_t>(sources[s]), exclusionDistance))
      {
        excluded.push_back(b.vertex);
      }
    }
    else if (excludeSource)
    {
      excluded.push_back(static_cast<std::int32_t>(sources[s]));
    }
    const std::vector<lps::Candidate> best =
      lps::selectCandidates(distances, mesh.positions, this->NumberOfCandidates, mergeDistance, excluded);
    for (std::size_t r = 0; r < best.size(); ++r)
    {
      points->InsertNextPoint(target->GetPoint(best[r].pointId));
      pointIds->InsertNextValue(best[r].pointId);
      candidateDistances->InsertNextValue(best[r].distance);
      ranks->InsertNextValue(static_cast<int>(r + 1));
      sourceIds->InsertNextValue(sources[s]);
    }
    this->UpdateProgress(static_cast<double>(s + 1) / sources.size());
    if (this->GetAbortExecute())
    {
      return 1;
    }
  }

  output->ShallowCopy(target);
  output->GetPointData()->AddArray(distanceArray);
  output->GetPointData()->SetActiveScalars("ChiSquareDistance");

  candidatesOut->SetPoints(points);
  auto vertices = vtkSmartPointer<vtkCellArray>::New();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    vertices->InsertNextCell(1, &i);
  }
  candidatesOut->SetVerts(vertices);
  candidatesOut->GetPointData()->AddArray(pointIds);
  candidatesOut->GetPointData()->AddArray(candidateDistances);
  candidatesOut->GetPointData()->AddArray(ranks);
  candidatesOut->GetPointData()->AddArray(sourceIds);
  return 1;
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
}
