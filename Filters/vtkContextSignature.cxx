#include "vtkContextSignature.h"

#include "ContextSignature.h"
#include "FaultAhead.h"
#include "GatheredSurface.h"
#include "RobustSignature.h"
#include "lpsDistributedSurface.h"
#include "lpsGeometryCache.h"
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
#include <optional>
#include <sstream>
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
  surface.toLocalRows(values, m, signature.data());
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

/// Every property, checked in either mode, so that a bad value never waits for the mode to change.
bool parametersAreValid(vtkContextSignature* filter)
{
  const auto refuse = [filter](const std::string& message) {
    vtkErrorWithObjectMacro(filter, << message);
    return false;
  };
  const auto finite = [](double x) { return std::isfinite(x); };
  if (filter->GetNumberOfRings() < 0)
  {
    return refuse("NumberOfRings is " + std::to_string(filter->GetNumberOfRings()) + "; set it to 0 or more (default " +
      std::to_string(vtkContextSignature::DefaultNumberOfRings) + ").");
  }
  if (filter->GetRobustNumberOfScales() < 0)
  {
    return refuse("RobustNumberOfScales is " + std::to_string(filter->GetRobustNumberOfScales()) +
      "; set it to 0 or more (default " + std::to_string(vtkContextSignature::DefaultRobustNumberOfScales) + ").");
  }
  std::ostringstream message;
  const double diffusion = filter->GetRobustDiffusionFactor(), spacing = filter->GetRobustCoarseSpacing();
  const double caps = filter->GetRobustHoleCapPerimeter(), handedness = filter->GetRobustHandednessWeight();
  if (!(diffusion > 0.0) || !finite(diffusion))
  {
    message << "RobustDiffusionFactor is " << diffusion << "; set a finite fraction of the area > 0 (default 4e-3).";
  }
  else if (!(spacing >= 0.0) || !finite(spacing))
  {
    message << "RobustCoarseSpacing is " << spacing << "; set a fraction of √area >= 0 (default 0.015; 0 = exact).";
  }
  else if (!(caps >= 0.0) || !finite(caps))
  {
    message << "RobustHoleCapPerimeter is " << caps << "; set a finite fraction of √area >= 0 (default "
            << lps::DefaultHoleCapPerimeter << "; 0 = no caps).";
  }
  else if (!(handedness >= 0.0) || !finite(handedness))
  {
    message << "RobustHandednessWeight is " << handedness << "; set a finite multiple >= 0 (default 1).";
  }
  return message.str().empty() || refuse(message.str());
}

/// The signature to average, as the filter reads it.
struct SignatureInput
{
  const double* values = nullptr; ///< n × m; nullptr: unusable (reported)
  int m = 0;
  std::string name = "Signature";
  bool usable() const { return this->values != nullptr; }
};

/// The selected point array (selected, or LPS when none is), checked before any output is allocated: present, finite,
/// made in this filter's mode, and non-negative for the robust context. copy holds the values when the array is not
/// contiguous doubles.
SignatureInput readSignature(
  vtkContextSignature* filter, vtkPolyData* input, vtkDataArray* selected, std::vector<double>& copy)
{
  SignatureInput in;
  vtkDataArray* signature = selected;
  if (!signature)
  {
    signature = input->GetPointData()->GetArray("LPS"); // no (or an empty) selection: the default
  }
  if (!signature)
  {
    vtkErrorWithObjectMacro(filter,
      "The input has no point signature array to average (default LPS): apply Laplacian Pyramid "
      "Signature (or HKS/WKS) first, or choose the array with SetInputArrayToProcess.");
    return in;
  }
  if (!lps::adapters::isPointArrayOf(filter, signature, input))
  {
    return in;
  }
  const double* values = lps::adapters::contiguousDoubles(signature, copy);
  const std::size_t count =
    static_cast<std::size_t>(input->GetNumberOfPoints()) * static_cast<std::size_t>(signature->GetNumberOfComponents());
  const std::string arrayName = signature->GetName() ? signature->GetName() : "";
  // A NaN would spread to every vertex whose rings reach it.
  if (!std::all_of(values, values + count, [](double v) { return std::isfinite(v); }))
  {
    vtkErrorWithObjectMacro(filter,
      "The array '" << arrayName
                    << "' has NaN or infinite values: recompute it on a mesh without "
                       "NaN or Inf coordinates.");
    return in;
  }
  // Which mode made the LPS is in the field data: a paper-mode context of the robust LPS (or the reverse) would
  // average another descriptor than the one asked for.
  const bool robust = filter->GetRobust();
  const std::optional<double> robustRecord = lps::adapters::fieldRecord(input->GetFieldData(), "LPSRobust");
  if (arrayName == "LPS" && robustRecord && (*robustRecord != 0.0) != robust)
  {
    vtkErrorWithObjectMacro(filter,
      "The LPS array is the " << (robust ? "paper's" : "robust") << " signature (field data LPSRobust), but Robust is "
                              << (robust ? "on" : "off")
                              << ": set Robust to match it, or compute the signature again in the mode wanted.");
    return in;
  }
  if (robust && std::any_of(values, values + count, [](double v) { return v < 0.0; }))
  {
    vtkErrorWithObjectMacro(filter,
      "The array '" << arrayName
                    << "' has negative values: the robust context averages "
                       "non-negative signatures (robust LPS, HKS, WKS), as the χ² "
                       "matcher needs.");
    return in;
  }
  in.values = values;
  in.m = signature->GetNumberOfComponents();
  if (!arrayName.empty())
  {
    in.name = arrayName;
  }
  return in;
}

/// How a context run ended: Aborted on request (the filter succeeds with an empty output), Failed after reporting.
enum class RunEnd
{
  Done,
  Aborted,
  Failed
};

struct ContextRun
{
  RunEnd end = RunEnd::Done;
  vtkSmartPointer<vtkDataArray> context;
  vtkIdType ownedVertices = 0, haloVertices = 0; ///< of a distributed run
  bool reusedRobustOperators = false;            ///< the robust mode took the signature's operators
  bool reusedRings = false;                      ///< the paper's mode kept its one-rings from the last run
};

lps::RobustContextOptions robustOptionsOf(vtkContextSignature* filter)
{
  lps::RobustContextOptions options;
  options.numberOfScales = filter->GetRobustNumberOfScales();
  options.diffusionFactor = filter->GetRobustDiffusionFactor();
  options.bands = filter->GetRobustBands();
  options.coarseSpacing = filter->GetRobustCoarseSpacing();
  options.handedness = filter->GetRobustHandedness();
  options.handednessWeight = filter->GetRobustHandednessWeight();
  return options;
}

/// The robust context, single precision: its averages are accurate to about 1e-3 (the coarse space), far from a
/// float's 6e-8, and the array is the run's largest (374 values per vertex): half the memory, file and time.
ContextRun robustContext(vtkContextSignature* filter, vtkPolyData* input, const lps::adapters::TriangleMeshView& mesh,
  bool distributed, const SignatureInput& signature, const std::string& name)
{
  ContextRun run;
  const lps::RobustContextOptions options = robustOptionsOf(filter);
  const vtkIdType n = input->GetNumberOfPoints();
  vtkSmartPointer<vtkFloatArray> floats = lps::adapters::newLargeFloatArray(
    name.c_str(), lps::robustContextValuesPerScale(signature.m, options) * (options.numberOfScales + 1), n);
  run.context = floats;
  const lps::FaultAhead ahead(floats->GetPointer(0),
    static_cast<std::size_t>(floats->GetNumberOfValues()) * sizeof(float), vtkSMPTools::GetEstimatedNumberOfThreads());
  if (distributed)
  {
    if (!distributedRobustContext(filter, filter->GetController(), input, signature.values, signature.m, options,
          filter->GetRobustHoleCapPerimeter(), floats->GetPointer(0), run.ownedVertices, run.haloVertices))
    {
      run.end = RunEnd::Failed;
    }
    return run;
  }
  try
  {
    std::shared_ptr<const lps::RobustOperators> operators = lps::adapters::attachedRobustOperators(input);
    if (operators && operators->holeCapPerimeter != filter->GetRobustHoleCapPerimeter())
    {
      operators.reset(); // the signature's capped other holes than this context would
    }
    run.reusedRobustOperators = operators != nullptr;
    if (!operators)
    {
      operators = std::make_shared<const lps::RobustOperators>(lps::buildRobustOperators(
        mesh.positions, mesh.triangles, lps::adapters::smpParallelFor(), filter->GetRobustHoleCapPerimeter()));
    }
    filter->UpdateProgress(0.1);
    lps::robustContextSignature(mesh.positions, mesh.triangles, *operators, signature.values, signature.m, options,
      floats->GetPointer(0), lps::adapters::smpParallelFor(), lps::adapters::progressReporter(filter, 0.1));
  }
  catch (const lps::Cancelled&)
  {
    run.end = RunEnd::Aborted;
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(filter, "Robust context signature failed: " << e.what());
    run.end = RunEnd::Failed;
  }
  return run;
}

/// The paper's context: the signature averaged over each ring 0..nr.
ContextRun ringContext(vtkContextSignature* filter, vtkPolyData* input, const lps::adapters::TriangleMeshView& mesh,
  bool distributed, const SignatureInput& signature, const std::string& name,
  lps::adapters::GeometryCache<lps::SparseRows>& ringCache)
{
  ContextRun run;
  const int nr = filter->GetNumberOfRings(), m = signature.m;
  const vtkIdType n = input->GetNumberOfPoints();
  vtkSmartPointer<vtkDoubleArray> doubles = lps::adapters::newLargeDoubleArray(name.c_str(), m * (nr + 1), n);
  run.context = doubles;
  if (distributed)
  {
    if (!distributedContext(filter, filter->GetController(), input, signature.values, m, nr, doubles->GetPointer(0),
          run.ownedVertices, run.haloVertices))
    {
      run.end = RunEnd::Failed;
    }
    return run;
  }
  try
  {
    const lps::ParallelFor parallel = lps::adapters::smpParallelFor();
    const lps::SparseRows& rings = ringCache.require(
      input, [](const lps::SparseRows&) { return true; },
      [&] {
        return lps::buildOneRings(
          mesh.triangles, lps::buildMeshTopology(static_cast<std::size_t>(n), mesh.triangles, parallel), parallel);
      });
    run.reusedRings = ringCache.reused();
    filter->UpdateProgress(0.1);
    if (filter->GetAbortExecute())
    {
      run.end = RunEnd::Aborted;
      return run;
    }
    lps::contextSignature(rings, &mesh.positions, signature.values, m, nr, doubles->GetPointer(0), parallel,
      lps::adapters::progressReporter(filter, 0.1));
  }
  catch (const lps::Cancelled&)
  {
    run.end = RunEnd::Aborted;
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(filter, "Context signature failed: " << e.what());
    run.end = RunEnd::Failed;
  }
  return run;
}

/// The robust context's settings in the output's field data.
void addRobustRecords(vtkContextSignature* filter, vtkFieldData* fieldData)
{
  const auto record = [fieldData](const char* name, double value) {
    fieldData->AddArray(lps::adapters::newDoubleArray(name, &value, 1));
  };
  record("ContextRobust", 1.0);
  record("ContextDiffusionTime", filter->GetRobustDiffusionFactor());
  record("ContextBands", filter->GetRobustBands() ? 1.0 : 0.0);
  record("ContextCoarseSpacing", filter->GetRobustCoarseSpacing());
  record("ContextHandedness", filter->GetRobustHandedness() ? filter->GetRobustHandednessWeight() : 0.0);
  // The number of scales, so that a consumer finds each scale's χ⁺ and χ⁻ (the matcher mirrors them).
  record("ContextScales", filter->GetRobustNumberOfScales() + 1.0);
}
} // namespace

struct vtkContextSignature::RingCache : lps::adapters::GeometryCache<lps::SparseRows>
{
};

vtkContextSignature::vtkContextSignature()
  : RobustHoleCapPerimeter(lps::DefaultHoleCapPerimeter)
  , Rings(new RingCache)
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
  if (!parametersAreValid(this))
  {
    return 0;
  }
  if (this->Robust && this->NumberOfRings != DefaultNumberOfRings)
  {
    vtkWarningMacro("NumberOfRings sets the paper's hop rings, which the robust context (Robust, the default) does "
                    "not use: its scales are RobustNumberOfScales heat averages. Turn Robust off for the rings.");
  }
  this->ReusedRobustOperators = false;
  this->ReusedRings = false;
  lps::adapters::TriangleMeshView mesh;
  int finishedWith = 0;
  const lps::adapters::SurfaceStart start =
    lps::adapters::startSurface(this, this->Controller, input, output, "the context", mesh, finishedWith);
  if (start == lps::adapters::SurfaceStart::Finished)
  {
    return finishedWith;
  }
  const bool distributed = start == lps::adapters::SurfaceStart::Distributed;
  std::vector<double> copy;
  const SignatureInput signature = readSignature(this, input, this->GetInputArrayToProcess(0, inputVector), copy);
  if (distributed &&
    !lps::adapters::allOrReport(
      this, lps::adapters::ProcessGroup(this->Controller), signature.usable(), "has no usable signature array"))
  {
    return 0;
  }
  if (!signature.usable())
  {
    return 0;
  }
  const std::string name = std::string("Context") + signature.name;
  const ContextRun run = this->Robust ? robustContext(this, input, mesh, distributed, signature, name)
                                      : ringContext(this, input, mesh, distributed, signature, name, *this->Rings);
  this->OwnedVertices = run.ownedVertices;
  this->HaloVertices = run.haloVertices;
  this->ReusedRobustOperators = run.reusedRobustOperators;
  this->ReusedRings = run.reusedRings;
  if (run.end != RunEnd::Done)
  {
    return run.end == RunEnd::Aborted ? 1 : 0;
  }
  output->ShallowCopy(input);
  // An input context's records (ContextRobust, ContextScales, ...) describe the array this output replaces.
  lps::adapters::removeFieldRecords(output->GetFieldData(), "Context");
  output->GetPointData()->AddArray(run.context);
  output->GetPointData()->SetActiveScalars(name.c_str()); // the matcher's default
  if (this->Robust)
  {
    addRobustRecords(this, output->GetFieldData());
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
