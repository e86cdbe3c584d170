#include "vtkContextSignature.h"

#include "ContextSignature.h"
#include "FaultAhead.h"
#include "GatheredSurface.h"
#include "RobustSignature.h"
#include "lpsDistributedSurface.h"
#include "lpsSharedOperators.h"
#include "lpsVTKMeshConversion.h"

#include <vtkDataObject.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

vtkStandardNewMacro(vtkContextSignature);
vtkCxxSetObjectMacro(vtkContextSignature, Controller, vtkMultiProcessController);

namespace
{
/// The context of this process's piece of a mesh spread over controller's processes (collective; the signature
/// array was checked on every process).
bool distributedContext(vtkAlgorithm* filter, vtkMultiProcessController* controller, vtkPolyData* input,
  const double* values, int m, int nr, double* context, vtkIdType& ownedCount, vtkIdType& haloCount)
{
  lps::DistributedSurface surface;
  if (!lps::adapters::readDistributedSurface(filter, input, controller, surface))
  {
    return false;
  }
  surface.growRings(std::max(nr - 1, 0)); // the 1-rings of every vertex fewer than nr hops from an owned one
  surface.finishHalo();
  filter->UpdateProgress(0.1);
  const std::size_t n = surface.vertexCount(), owned = surface.ownedCount();
  ownedCount = static_cast<vtkIdType>(owned);
  haloCount = static_cast<vtkIdType>(n - owned);
  lps::LargeVector<double> signature(n * m); // huge pages: fresh memory is the cost (LargePageAllocator.h)
  const std::vector<std::int32_t>& local = surface.pieceVertices();
  for (std::size_t k = 0; k < local.size(); ++k)
  {
    if (static_cast<std::size_t>(local[k]) < owned)
    {
      std::copy_n(values + k * m, m, signature.data() + static_cast<std::size_t>(local[k]) * m);
    }
  }
  surface.exchange(signature.data(), m);
  const std::size_t width = static_cast<std::size_t>(m) * (nr + 1);
  try
  {
    const lps::ParallelFor parallel = lps::adapters::smpParallelFor();
    const lps::Triangles triangles = surface.triangles();
    const lps::Points positions = surface.positions();
    const lps::SparseRows rings =
      lps::buildOneRings(triangles, lps::buildMeshTopology(n, triangles, parallel), parallel);
    // Abort requests are not honoured here: a process that stopped alone would leave the others waiting.
    // Straight into the output array: at a million vertices and nr = 10 it is 2.6 GB of fresh memory.
    lps::contextSignature(
      rings, &positions, signature.data(), m, nr, context, parallel,
      [filter](double f) {
        filter->UpdateProgress(0.1 + 0.85 * f);
        return true;
      },
      owned, surface.ownedPieceRows().data());
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(filter, "Context signature failed: " << e.what());
    return false;
  }
  surface.completePiece(context, static_cast<int>(width));
  return true;
}
/// The robust context of a mesh spread over controller's processes (collective): the mesh and the signature
/// gathered whole onto process 0 (GatheredSurface.h), computed there as in a serial run, each process's rows
/// sent back into context (the piece's n × width values).
bool distributedRobustContext(vtkAlgorithm* filter, vtkMultiProcessController* controller, vtkPolyData* input,
  const double* values, int m, const lps::RobustContextOptions& options, double capPerimeter, float* context,
  vtkIdType& ownedCount, vtkIdType& haloCount)
{
  lps::GatheredSurface whole;
  if (!lps::adapters::readGatheredSurface(filter, input, controller, whole))
  {
    return false;
  }
  const lps::Communicator& group = whole.group();
  ownedCount = static_cast<vtkIdType>(whole.surface().ownedCount());
  haloCount = static_cast<vtkIdType>(whole.surface().vertexCount() - whole.surface().ownedCount());
  const std::vector<double> signature = whole.gatherPiece(values, m);
  const int width = lps::robustContextValuesPerScale(m, options) * (options.numberOfScales + 1);
  std::vector<double> rows;
  bool ok = true;
  if (whole.isRoot())
  {
    try
    {
      const lps::RobustOperators operators =
        lps::buildRobustOperators(whole.positions(), whole.triangles(), lps::adapters::smpParallelFor(), capPerimeter);
      std::vector<float> computed(static_cast<std::size_t>(whole.positions().rows()) * static_cast<std::size_t>(width));
      lps::robustContextSignature(whole.positions(), whole.triangles(), operators, signature.data(), m, options,
        computed.data(), lps::adapters::smpParallelFor(), [filter](double f) {
          filter->UpdateProgress(0.1 + 0.9 * f); // not cancelled: the other processes wait for this one
          return true;
        });
      rows.assign(computed.begin(), computed.end());
    }
    catch (const std::exception& e)
    {
      vtkErrorWithObjectMacro(filter, "Robust context signature failed: " << e.what());
      ok = false;
    }
  }
  if (!lps::adapters::allOrReport(filter, group, ok, "could not compute the robust context"))
  {
    return false;
  }
  std::vector<double> piece(static_cast<std::size_t>(input->GetNumberOfPoints()) * static_cast<std::size_t>(width));
  whole.scatterToPiece(rows, width, piece.data());
  std::copy(piece.begin(), piece.end(), context);
  return true;
}
} // namespace

vtkContextSignature::vtkContextSignature()
  : RobustHoleCapPerimeter(lps::DefaultHoleCapPerimeter)
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "LPS");
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkContextSignature::~vtkContextSignature()
{
  this->SetController(nullptr);
}

int vtkContextSignature::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Input or output is not a vtkPolyData.");
    return 0;
  }
  // Every property is checked in either mode, so that a bad value never waits for the mode to change.
  if (this->NumberOfRings < 0)
  {
    vtkErrorMacro("NumberOfRings is " << this->NumberOfRings << "; set it to 0 or more (default 10).");
    return 0;
  }
  if (this->RobustNumberOfScales < 0)
  {
    vtkErrorMacro("RobustNumberOfScales is " << this->RobustNumberOfScales << "; set it to 0 or more (default 10).");
    return 0;
  }
  if (!(this->RobustDiffusionFactor > 0.0) || !std::isfinite(this->RobustDiffusionFactor))
  {
    vtkErrorMacro("RobustDiffusionFactor is " << this->RobustDiffusionFactor
                                              << "; set a finite fraction of the area > 0 (default 4e-3).");
    return 0;
  }
  if (!(this->RobustCoarseSpacing >= 0.0) || !std::isfinite(this->RobustCoarseSpacing))
  {
    vtkErrorMacro("RobustCoarseSpacing is " << this->RobustCoarseSpacing
                                            << "; set a fraction of √area >= 0 (default 0.015; 0 = exact).");
    return 0;
  }
  if (!(this->RobustHoleCapPerimeter >= 0.0) || !std::isfinite(this->RobustHoleCapPerimeter))
  {
    vtkErrorMacro("RobustHoleCapPerimeter is " << this->RobustHoleCapPerimeter
                                               << "; set a finite fraction of √area >= 0 (default "
                                               << lps::DefaultHoleCapPerimeter << "; 0 = no caps).");
    return 0;
  }
  if (!(this->RobustHandednessWeight >= 0.0) || !std::isfinite(this->RobustHandednessWeight))
  {
    vtkErrorMacro(
      "RobustHandednessWeight is " << this->RobustHandednessWeight << "; set a finite multiple >= 0 (default 1).");
    return 0;
  }
  if (this->Robust && this->NumberOfRings != vtkNew<vtkContextSignature>()->NumberOfRings)
  {
    vtkWarningMacro("NumberOfRings sets the paper's hop rings, which the robust context (Robust, the default) does "
                    "not use: its scales are RobustNumberOfScales heat averages. Turn Robust off for the rings.");
  }
  this->ReusedRobustOperators = false;
  lps::adapters::TriangleMeshView mesh;
  int finishedWith = 0;
  const lps::adapters::SurfaceStart start =
    lps::adapters::startSurface(this, this->Controller, input, output, "the context", mesh, finishedWith);
  if (start == lps::adapters::SurfaceStart::Finished)
  {
    return finishedWith;
  }
  const bool distributed = start == lps::adapters::SurfaceStart::Distributed;
  vtkDataArray* signature = this->GetInputArrayToProcess(0, inputVector);
  if (!signature)
  {
    signature = input->GetPointData()->GetArray("LPS"); // no (or an empty) selection: the default
  }
  std::vector<double> copy;
  const double* values = signature && lps::adapters::isPointArrayOf(this, signature, input)
    ? lps::adapters::contiguousDoubles(signature, copy)
    : nullptr;
  const vtkIdType n = input->GetNumberOfPoints();
  const int m = signature ? signature->GetNumberOfComponents() : 0;
  bool usable = values != nullptr;
  if (!signature)
  {
    vtkErrorMacro("The input has no point signature array to average (default LPS): apply Laplacian Pyramid "
                  "Signature (or HKS/WKS) first, or choose the array with SetInputArrayToProcess.");
  }
  // A NaN would spread to every vertex whose rings reach it.
  else if (values && !std::all_of(values, values + n * m, [](double v) { return std::isfinite(v); }))
  {
    vtkErrorMacro("The array '" << (signature->GetName() ? signature->GetName() : "")
                                << "' has NaN or infinite values: recompute it on a mesh without NaN or Inf "
                                   "coordinates.");
    usable = false;
  }
  // Which mode made the LPS is in the field data: a paper-mode context of the robust LPS (or the reverse) would
  // average another descriptor than the one asked for.
  const std::optional<double> robustRecord = lps::adapters::fieldRecord(input->GetFieldData(), "LPSRobust");
  if (usable && signature && signature->GetName() && std::string(signature->GetName()) == "LPS" && robustRecord &&
    (*robustRecord != 0.0) != this->Robust)
  {
    vtkErrorMacro("The LPS array is the "
      << (this->Robust ? "paper's" : "robust") << " signature (field data "
      << "LPSRobust), but Robust is " << (this->Robust ? "on" : "off")
      << ": set Robust to match it, or compute the signature again in the mode wanted.");
    usable = false;
  }
  if (distributed &&
    !lps::adapters::allOrReport(
      this, lps::adapters::ProcessGroup(this->Controller), usable, "has no usable signature array"))
  {
    return 0;
  }
  if (!usable)
  {
    return 0;
  }

  const std::string name = std::string("Context") + (signature->GetName() ? signature->GetName() : "Signature");
  const int scales = this->Robust ? this->RobustNumberOfScales : this->NumberOfRings;
  lps::RobustContextOptions robustOptions;
  robustOptions.numberOfScales = this->RobustNumberOfScales;
  robustOptions.diffusionFactor = this->RobustDiffusionFactor;
  robustOptions.bands = this->RobustBands;
  robustOptions.coarseSpacing = this->RobustCoarseSpacing;
  robustOptions.handedness = this->RobustHandedness;
  robustOptions.handednessWeight = this->RobustHandednessWeight;
  // The robust context is single precision: its averages are accurate to about 1e-3 (the coarse space), far from
  // a float's 6e-8, and the array is the run's largest (374 values per vertex): half the memory, file and time.
  vtkSmartPointer<vtkDataArray> context;
  if (this->Robust)
  {
    vtkSmartPointer<vtkFloatArray> floats = lps::adapters::newLargeFloatArray(
      name.c_str(), lps::robustContextValuesPerScale(m, robustOptions) * (scales + 1), n);
    context = floats;
    const lps::FaultAhead ahead(floats->GetPointer(0),
      static_cast<std::size_t>(floats->GetNumberOfValues()) * sizeof(float),
      vtkSMPTools::GetEstimatedNumberOfThreads());
    const bool negative = std::any_of(values, values + n * m, [](double v) { return v < 0.0; });
    if (negative)
    {
      vtkErrorMacro("The array '" << signature->GetName()
                                  << "' has negative values: the robust context averages "
                                     "non-negative signatures (robust LPS, HKS, WKS), as the χ² matcher needs.");
    }
    if (distributed)
    {
      // Collective: every process stops when one has negative values.
      if (!lps::adapters::allOrReport(
            this, lps::adapters::ProcessGroup(this->Controller), !negative, "has negative values") ||
        !distributedRobustContext(this, this->Controller, input, values, m, robustOptions, this->RobustHoleCapPerimeter,
          floats->GetPointer(0), this->OwnedVertices, this->HaloVertices))
      {
        return 0;
      }
    }
    else if (negative)
    {
      return 0;
    }
    else
    {
      try
      {
        std::shared_ptr<const lps::RobustOperators> operators = lps::adapters::attachedRobustOperators(input);
        if (operators && operators->holeCapPerimeter != this->RobustHoleCapPerimeter)
        {
          operators.reset(); // the signature's capped other holes than this context would
        }
        this->ReusedRobustOperators = operators != nullptr;
        if (!operators)
        {
          operators = std::make_shared<const lps::RobustOperators>(lps::buildRobustOperators(
            mesh.positions, mesh.triangles, lps::adapters::smpParallelFor(), this->RobustHoleCapPerimeter));
        }
        this->UpdateProgress(0.1);
        lps::robustContextSignature(mesh.positions, mesh.triangles, *operators, values, m, robustOptions,
          floats->GetPointer(0), lps::adapters::smpParallelFor(), lps::adapters::progressReporter(this, 0.1));
      }
      catch (const lps::Cancelled&)
      {
        return 1;
      }
      catch (const std::exception& e)
      {
        vtkErrorMacro("Robust context signature failed: " << e.what());
        return 0;
      }
    }
  }
  else if (distributed)
  {
    vtkSmartPointer<vtkDoubleArray> doubles = lps::adapters::newLargeDoubleArray(name.c_str(), m * (scales + 1), n);
    context = doubles;
    if (!distributedContext(this, this->Controller, input, values, m, this->NumberOfRings, doubles->GetPointer(0),
          this->OwnedVertices, this->HaloVertices))
    {
      return 0;
    }
  }
  else
  {
    vtkSmartPointer<vtkDoubleArray> doubles = lps::adapters::newLargeDoubleArray(name.c_str(), m * (scales + 1), n);
    context = doubles;
    try
    {
      const lps::ParallelFor parallel = lps::adapters::smpParallelFor();
      const lps::SparseRows rings = lps::buildOneRings(
        mesh.triangles, lps::buildMeshTopology(static_cast<std::size_t>(n), mesh.triangles, parallel), parallel);
      this->UpdateProgress(0.1);
      if (this->GetAbortExecute())
      {
        return 1;
      }
      lps::contextSignature(rings, &mesh.positions, values, m, this->NumberOfRings, doubles->GetPointer(0), parallel,
        lps::adapters::progressReporter(this, 0.1));
    }
    catch (const lps::Cancelled&)
    {
      return 1;
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro("Context signature failed: " << e.what());
      return 0;
    }
  }
  output->ShallowCopy(input);
  // An input context's records (ContextRobust, ContextScales, ...) describe the array this output replaces.
  lps::adapters::removeFieldRecords(output->GetFieldData(), "Context");
  output->GetPointData()->AddArray(context);
  output->GetPointData()->SetActiveScalars(name.c_str()); // the matcher's default
  if (this->Robust)
  {
    const double robust = 1.0;
    output->GetFieldData()->AddArray(lps::adapters::newDoubleArray("ContextRobust", &robust, 1));
    output->GetFieldData()->AddArray(
      lps::adapters::newDoubleArray("ContextDiffusionTime", &this->RobustDiffusionFactor, 1));
    const double bands = this->RobustBands ? 1.0 : 0.0;
    output->GetFieldData()->AddArray(lps::adapters::newDoubleArray("ContextBands", &bands, 1));
    output->GetFieldData()->AddArray(
      lps::adapters::newDoubleArray("ContextCoarseSpacing", &this->RobustCoarseSpacing, 1));
    const double handedness = this->RobustHandedness ? this->RobustHandednessWeight : 0.0;
    output->GetFieldData()->AddArray(lps::adapters::newDoubleArray("ContextHandedness", &handedness, 1));
    // The number of scales, so that a consumer finds each scale's χ⁺ and χ⁻ (the matcher mirrors them).
    const double scales = this->RobustNumberOfScales + 1.0;
    output->GetFieldData()->AddArray(lps::adapters::newDoubleArray("ContextScales", &scales, 1));
  }
  return 1;
}

void vtkContextSignature::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfRings: " << this->NumberOfRings << "\n";
  os << indent << "Robust: " << this->Robust << "\n";
  os << indent << "RobustNumberOfScales: " << this->RobustNumberOfScales << "\n";
  os << indent << "RobustDiffusionFactor: " << this->RobustDiffusionFactor << "\n";
  os << indent << "RobustBands: " << this->RobustBands << "\n";
  os << indent << "RobustCoarseSpacing: " << this->RobustCoarseSpacing << "\n";
  os << indent << "RobustHoleCapPerimeter: " << this->RobustHoleCapPerimeter << "\n";
  os << indent << "RobustHandedness: " << this->RobustHandedness << "\n";
  os << indent << "RobustHandednessWeight: " << this->RobustHandednessWeight << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}
