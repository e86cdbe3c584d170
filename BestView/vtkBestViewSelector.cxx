#include "vtkBestViewSelector.h"

#include "lpsViewSearch.h"

#include "BoxUnion.h"
#include "DistributedVisibility.h"
#include "RayVisibility.h"
#include "SeedViews.h"
#include "ViewSphere.h"
#include "lpsDistributedSurface.h"
#include "lpsIdBufferRenderer.h"
#include "lpsVTKMeshConversion.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkBestViewSelector);
vtkCxxSetObjectMacro(vtkBestViewSelector, Controller, vtkMultiProcessController);

namespace
{
/// VISIBILITY_AUTOMATIC ray-casts meshes up to this many vertices: there a view's ray cast costs at most about
/// 1 ms, a tenth of the ID buffer's frame under Xvfb and about a hardware GPU's frame with its 512² read-back (an
/// estimate: no GPU here), so the default is not the slower rule on either. Measured per view, through the filter,
/// under Xvfb: the ray cast 0.46 ms at 468 vertices, 0.53 ms at 792, 2.0 ms at 1,839, 85 ms at 37,706; the 512² ID
/// buffer 9, 9, 15 and 134 ms.
/// And it is where the ID buffer's silhouette misses cost the most: the view it chose scored below 0.99 of the
/// exact optimum (down to 0.918) on 7 of the 12 meshes of 162–792 vertices tried, on none of the 3 of 1,197–1,839.
constexpr vtkIdType AutomaticRayCastVertices = 1000;
} // namespace

vtkBestViewSelector::vtkBestViewSelector()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "LPS");
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkBestViewSelector::~vtkBestViewSelector()
{
  this->SetController(nullptr);
}

vtkIdType vtkBestViewSelector::RayCastVertexLimit()
{
  return AutomaticRayCastVertices;
}

int vtkBestViewSelector::ResolveVisibility(int visibility, vtkIdType vertices)
{
  if (visibility == VISIBILITY_ID_BUFFER || visibility == VISIBILITY_RAY_CAST)
  {
    return visibility;
  }
  return vertices <= AutomaticRayCastVertices ? VISIBILITY_RAY_CAST : VISIBILITY_ID_BUFFER;
}

namespace
{
/// The LPS levels, n × columns: the robust LPS (its mode in the field data) holds S_k⁺, S_k⁻ per level, and level
/// k's value is their sum, |h_k|, as the segmentation reads it; copy holds the values when they are not the
/// array's own.
const double* levelValues(vtkPolyData* input, vtkDataArray* lpsArray, std::vector<double>& copy, int& columns)
{
  columns = lpsArray->GetNumberOfComponents();
  const double* values = lps::adapters::contiguousDoubles(lpsArray, copy);
  if (lps::adapters::fieldRecord(input->GetFieldData(), "LPSRobust").value_or(0.0) != 0.0 && columns % 2 == 0)
  {
    std::vector<double> magnitudes(static_cast<std::size_t>(input->GetNumberOfPoints()) * (columns / 2));
    for (std::size_t i = 0; i < magnitudes.size(); ++i)
    {
      magnitudes[i] = values[2 * i] + values[2 * i + 1];
    }
    copy.swap(magnitudes);
    values = copy.data();
    columns /= 2;
  }
  return values;
}
} // namespace

bool vtkBestViewSelector::ReadPointFunction(vtkPolyData* input, vtkInformationVector** inputVector,
  std::vector<double>& f, std::vector<double>& copy, const double*& signature, int& levels)
{
  const vtkIdType n = input->GetNumberOfPoints();
  f.clear();
  signature = nullptr;
  levels = 0;
  if (this->ViewFunction == VIEW_FUNCTION_ARRAY)
  {
    vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector);
    if (!array)
    {
      vtkErrorMacro("ViewFunction is Array but no point array is chosen: choose one with SetInputArrayToProcess "
                    "(e.g. HKS or a curvature).");
      return false;
    }
    if (!lps::adapters::isPointArrayOf(this, array, input))
    {
      return false;
    }
    if (this->ArrayComponent < 0 || this->ArrayComponent >= array->GetNumberOfComponents())
    {
      vtkErrorMacro("ArrayComponent is " << this->ArrayComponent << " but '"
                                         << (array->GetName() ? array->GetName() : "") << "' has "
                                         << array->GetNumberOfComponents() << " components; set it to 0.."
                                         << array->GetNumberOfComponents() - 1 << ".");
      return false;
    }
    f.resize(static_cast<std::size_t>(n));
    for (vtkIdType v = 0; v < n; ++v)
    {
      f[static_cast<std::size_t>(v)] = array->GetComponent(v, this->ArrayComponent);
    }
    return true;
  }
  vtkDataArray* lpsArray = input->GetPointData()->GetArray("LPS");
  if (!lpsArray)
  {
    vtkErrorMacro("The input has no point array LPS: apply Laplacian Pyramid Signature first, or set "
                  "ViewFunction to Array and choose a point array.");
    return false;
  }
  if (lpsArray->GetNumberOfTuples() != n)
  {
    vtkErrorMacro("The array LPS has " << lpsArray->GetNumberOfTuples() << " tuples for " << n
                                       << " points; recompute the signature on this mesh.");
    return false;
  }
  int columns = 0;
  const double* values = levelValues(input, lpsArray, copy, columns);
  if (this->ViewFunction == VIEW_FUNCTION_LEVEL)
  {
    if (this->Level < 1 || this->Level > columns)
    {
      vtkErrorMacro(
        "Level is " << this->Level << " but LPS has " << columns << " levels; set it to 1.." << columns << ".");
      return false;
    }
    f.resize(static_cast<std::size_t>(n));
    for (vtkIdType v = 0; v < n; ++v)
    {
      f[static_cast<std::size_t>(v)] = values[v * columns + this->Level - 1];
    }
    return true;
  }
  signature = values;
  levels = columns;
  return true;
}

int vtkBestViewSelector::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* viewsOut = vtkPolyData::GetData(outputVector, 1);
  this->ViewsEvaluated = 0;
  this->SearchSeconds = 0.0;
  this->VisibilityUsed = 0;
  if (!input || !output || !viewsOut)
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
  switch (lps::adapters::startSurface(this, this->Controller, input, output, "best-view selection", mesh, finishedWith))
  {
    case lps::adapters::SurfaceStart::Finished:
      return finishedWith;
    case lps::adapters::SurfaceStart::Distributed:
      return this->RequestDistributed(input, inputVector, output, viewsOut);
    case lps::adapters::SurfaceStart::Serial:
      break;
  }
  const int rule = ResolveVisibility(this->Visibility, mesh.positions.rows());
  if (rule == VISIBILITY_ID_BUFFER && mesh.triangles.rows() > lps::adapters::MaximumTriangles)
  {
    vtkErrorMacro("The mesh has " << mesh.triangles.rows() << " triangles; the ID buffer holds at most "
                                  << lps::adapters::MaximumTriangles
                                  << ". Decimate the mesh first, or set Visibility to RayCast.");
    return 0;
  }
  std::vector<double> f;
  if (!this->ComputePointFunction(input, inputVector, f))
  {
    return 0;
  }
  this->UpdateProgress(0.05);

  const lps::adapters::ViewSearchRun run = lps::adapters::searchSerial(this, mesh, f, rule);
  if (run.end != lps::adapters::SearchEnd::Done)
  {
    return run.end == lps::adapters::SearchEnd::Cancelled ? 1 : 0;
  }
  this->ViewsEvaluated = static_cast<int>(run.result.views.size());
  this->SearchSeconds = run.seconds;
  this->VisibilityUsed = rule;

  lps::adapters::writeMeshOutput(input, output, run.visible, f, run.model, run.result, rule);
  lps::adapters::writeViewsOutput(viewsOut, run.model, run.result);
  this->UpdateProgress(1.0);
  return 1;
}

bool vtkBestViewSelector::CheckParameters()
{
  if (this->ImageSize < 16 || this->ImageSize > 4096)
  {
    vtkErrorMacro(
      "ImageSize is " << this->ImageSize << "; set it to 16..4096 pixels (default " << DefaultImageSize << ").");
    return false;
  }
  if (!(this->ViewAngle > 0.0 && this->ViewAngle < 180.0))
  {
    vtkErrorMacro(
      "ViewAngle is " << this->ViewAngle << "; set it in (0, 180) degrees (default " << DefaultViewAngle << ").");
    return false;
  }
  if (this->NumberOfCandidateViews < 1 || this->NumberOfCandidateViews > 100000)
  {
    vtkErrorMacro("NumberOfCandidateViews is " << this->NumberOfCandidateViews << "; set it to 1..100000 (default "
                                               << DefaultNumberOfCandidateViews << ").");
    return false;
  }
  if (this->NumberOfSeedViews < 0 || this->NumberOfSeedViews > 20)
  {
    vtkErrorMacro("NumberOfSeedViews is " << this->NumberOfSeedViews << "; set it to 0..20 (default 5, 0: none).");
    return false;
  }
  if (!(this->SearchTolerance > 0.0 && this->SearchTolerance <= 90.0))
  {
    vtkErrorMacro("SearchTolerance is " << this->SearchTolerance << "; set it in (0, 90] degrees (default "
                                        << DefaultSearchTolerance << ").");
    return false;
  }
  return true;
}

bool vtkBestViewSelector::ComputePointFunction(
  vtkPolyData* input, vtkInformationVector** inputVector, std::vector<double>& f)
{
  std::vector<double> copy;
  const double* signature = nullptr;
  int levels = 0;
  if (!this->ReadPointFunction(input, inputVector, f, copy, signature, levels))
  {
    return false;
  }
  if (signature)
  {
    f = lps::rankSum(signature, static_cast<std::size_t>(input->GetNumberOfPoints()), levels);
  }
  for (double value : f)
  {
    if (!std::isfinite(value))
    {
      vtkErrorMacro("f(v) has a NaN or infinite value; the view score would be meaningless. Clean the array.");
      return false;
    }
  }
  return true;
}

bool vtkBestViewSelector::ComputeOwnedPointFunction(vtkPolyData* input, vtkInformationVector** inputVector,
  const lps::DistributedSurface& surface, std::vector<double>& f)
{
  const lps::Communicator& group = surface.group();
  // f at the owned vertices (local rows [0, owned)): read at their piece rows, or the rank sum of the whole mesh.
  // A process without points (D3 leaves some empty) has no arrays to read, and nothing to score.
  std::vector<double> pieceF, copy;
  const double* signature = nullptr;
  int levels = 0;
  const bool holdsPoints = input->GetNumberOfPoints() > 0;
  if (!lps::adapters::allCanGoOn(
        this, group, !holdsPoints || this->ReadPointFunction(input, inputVector, pieceF, copy, signature, levels)))
  {
    return false;
  }
  const bool rankSum = this->ViewFunction == VIEW_FUNCTION_RANK_SUM;
  if (rankSum)
  {
    // Every process gathers the same columns, so all must agree on how many (an empty one learns it here).
    const std::vector<double> all = group.allGather({ static_cast<double>(levels) });
    const int most = static_cast<int>(*std::max_element(all.begin(), all.end()));
    const bool agree = !holdsPoints || levels == most;
    if (!agree)
    {
      vtkErrorMacro("LPS has " << levels << " levels on process " << group.rank() << " but " << most
                               << " on another; compute the signature of all pieces together.");
    }
    if (!lps::adapters::allCanGoOn(this, group, agree))
    {
      return false;
    }
    levels = most;
  }
  const std::size_t owned = surface.ownedCount();
  const std::vector<std::int64_t>& pieceRowOf = surface.ownedPieceRows();
  f.assign(owned, 0.0);
  if (rankSum)
  {
    std::vector<double> ownedRows(owned * static_cast<std::size_t>(levels));
    for (std::size_t v = 0; v < owned; ++v)
    {
      std::copy_n(signature + pieceRowOf[v] * levels, levels, ownedRows.begin() + v * levels);
    }
    f = lps::distributedRankSum(surface.group(), ownedRows.data(), owned, levels);
  }
  else
  {
    for (std::size_t v = 0; v < owned; ++v)
    {
      f[v] = pieceF[static_cast<std::size_t>(pieceRowOf[v])];
    }
  }
  const bool finite = std::all_of(f.begin(), f.end(), [](double value) { return std::isfinite(value); });
  if (!finite)
  {
    vtkErrorMacro("f(v) has a NaN or infinite value; the view score would be meaningless. Clean the array.");
  }
  return lps::adapters::allCanGoOn(this, group, finite);
}

int vtkBestViewSelector::RequestDistributed(
  vtkPolyData* input, vtkInformationVector** inputVector, vtkPolyData* output, vtkPolyData* viewsOut)
{
  lps::DistributedSurface surface;
  if (!lps::adapters::readDistributedSurface(this, input, this->Controller, surface))
  {
    return 0;
  }
  surface.finishHalo(); // no halo beyond the owned vertices' triangles: only completePiece's plan
  const lps::Communicator& group = surface.group();
  std::vector<double> f;
  if (!this->ComputeOwnedPointFunction(input, inputVector, surface, f))
  {
    return 0;
  }
  lps::adapters::TriangleMeshView local; // the triangles at the owned vertices, and their corners
  local.positions = surface.positions();
  local.triangles = surface.triangles();
  // Automatic decides on the whole mesh, so that every process, and the serial run, picks the same rule.
  const std::int64_t wholeVertices = group.sum(static_cast<std::int64_t>(surface.ownedCount()));
  const int rule = ResolveVisibility(this->Visibility, wholeVertices);
  const bool fits = rule == VISIBILITY_RAY_CAST || local.triangles.rows() <= lps::adapters::MaximumTriangles;
  if (!fits)
  {
    vtkErrorMacro("The piece has " << local.triangles.rows() << " triangles; the ID buffer holds at most "
                                   << lps::adapters::MaximumTriangles
                                   << ". Spread the mesh over more processes, or set Visibility to RayCast.");
  }
  if (!lps::adapters::allCanGoOn(this, group, fits))
  {
    return 0;
  }
  this->UpdateProgress(0.05);

  const lps::adapters::ViewSearchRun run =
    lps::adapters::searchDistributed(this, surface, local, f, rule, wholeVertices);
  if (run.end != lps::adapters::SearchEnd::Done)
  {
    return run.end == lps::adapters::SearchEnd::Cancelled ? 1 : 0;
  }
  this->ViewsEvaluated = static_cast<int>(run.result.views.size());
  this->SearchSeconds = run.seconds;
  this->VisibilityUsed = rule;

  lps::adapters::writeDistributedOutputs(surface, input, output, viewsOut, run, f, rule);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkBestViewSelector::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ViewFunction: " << this->ViewFunction << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "ArrayComponent: " << this->ArrayComponent << "\n";
  os << indent << "NumberOfCandidateViews: " << this->NumberOfCandidateViews << "\n";
  os << indent << "NumberOfSeedViews: " << this->NumberOfSeedViews << "\n";
  os << indent << "Exhaustive: " << this->Exhaustive << "\n";
  os << indent << "ImageSize: " << this->ImageSize << "\n";
  os << indent << "ViewAngle: " << this->ViewAngle << "\n";
  os << indent << "SearchTolerance: " << this->SearchTolerance << "\n";
  os << indent << "Visibility: " << this->Visibility << "\n";
  os << indent << "VisibilityUsed: " << this->VisibilityUsed << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "ReferenceUp: " << this->ReferenceUp[0] << " " << this->ReferenceUp[1] << " " << this->ReferenceUp[2]
     << "\n";
}
