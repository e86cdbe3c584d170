#include "vtkLaplacianPyramidSignature.h"

#include "DistributedLaplacianPyramid.h"
#include "GatheredSurface.h"
#include "LaplacianPyramidSignature.h"
#include "RobustSignature.h"
#include "SignatureCost.h"
#include "lpsDistributedSurface.h"
#include "lpsGeometryCache.h"
#include "lpsSharedOperators.h"
#include "lpsVTKMeshConversion.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkLaplacianPyramidSignature);
vtkCxxSetObjectMacro(vtkLaplacianPyramidSignature, Controller, vtkMultiProcessController);

/// The operators of the last run, kept for the geometry they were built on; σ and the Gaussian mode are checked by
/// lps::SignatureOperators::matches.
struct vtkLaplacianPyramidSignature::OperatorCache : lps::adapters::GeometryCache<lps::SignatureOperators>
{
};

/// The robust operators, shared with the output (lpsSharedOperators.h).
struct vtkLaplacianPyramidSignature::RobustOperatorCache
  : lps::adapters::GeometryCache<std::shared_ptr<const lps::RobustOperators>>
{
};

namespace
{
/// The signature arrays: LPS (m components) and, when asked, LPSDelta (3m), tuples rows each.
vtkSmartPointer<vtkDoubleArray> newSignatureArray(int m, vtkIdType rows)
{
  vtkSmartPointer<vtkDoubleArray> signature = lps::adapters::newLargeDoubleArray("LPS", m, rows);
  for (int k = 0; k < m; ++k)
  {
    signature->SetComponentName(k, ("S" + std::to_string(k + 1)).c_str());
  }
  return signature;
}

vtkSmartPointer<vtkDoubleArray> newDeltaArray(int m, vtkIdType rows)
{
  vtkSmartPointer<vtkDoubleArray> delta = lps::adapters::newLargeDoubleArray("LPSDelta", 3 * m, rows);
  for (int k = 0; k < m; ++k)
  {
    for (int a = 0; a < 3; ++a)
    {
      delta->SetComponentName(3 * k + a, ("delta" + std::to_string(k + 1) + "XYZ"[a]).c_str());
    }
  }
  return delta;
}

/// The output of either mode: the input, LPS, LPSDelta when asked, field data LPSSigma and LPSScale.
void attachSignature(
  vtkPolyData* input, vtkPolyData* output, vtkDoubleArray* signature, vtkDoubleArray* delta, double sigma, double scale)
{
  output->ShallowCopy(input);
  // An input signature's records (LPSRobust, LPSDiffusionTimes, ...) describe the LPS this output replaces.
  lps::adapters::removeFieldRecords(output->GetFieldData(), "LPS");
  output->GetPointData()->AddArray(signature);
  output->GetPointData()->SetActiveScalars("LPS"); // the array users colour by; Context picks it by default
  if (delta)
  {
    output->GetPointData()->AddArray(delta);
  }
  output->GetFieldData()->AddArray(lps::adapters::newDoubleArray("LPSSigma", &sigma, 1));
  output->GetFieldData()->AddArray(lps::adapters::newDoubleArray("LPSScale", &scale, 1));
}

/// Robust mode's LPS: 2m components, S<k>+ and S<k>- for level k (Algorithms/RobustSignature.h).
vtkSmartPointer<vtkDoubleArray> newRobustSignatureArray(int m, vtkIdType rows)
{
  vtkSmartPointer<vtkDoubleArray> signature = lps::adapters::newLargeDoubleArray("LPS", 2 * m, rows);
  for (int k = 0; k < m; ++k)
  {
    signature->SetComponentName(2 * k, ("S" + std::to_string(k + 1) + "+").c_str());
    signature->SetComponentName(2 * k + 1, ("S" + std::to_string(k + 1) + "-").c_str());
  }
  return signature;
}

/// Robust mode's output: attachSignature's arrays, and field data LPSRobust = 1, LPSDiffusionTimes, and LPSSigma and
/// LPSScale from the surface area (σ = √(2 · diffusionFactor · area), the scale √area).
void attachRobustSignature(vtkPolyData* input, vtkPolyData* output, vtkDoubleArray* signature, vtkDoubleArray* delta,
  const lps::RobustSignatureResult& result, double diffusionFactor, std::size_t capCount, double capPerimeter)
{
  attachSignature(
    input, output, signature, delta, std::sqrt(2.0 * diffusionFactor * result.area), std::sqrt(result.area));
  const double robust = 1.0;
  output->GetFieldData()->AddArray(lps::adapters::newDoubleArray("LPSRobust", &robust, 1));
  output->GetFieldData()->AddArray(lps::adapters::newDoubleArray(
    "LPSDiffusionTimes", result.levelTimes.data(), static_cast<vtkIdType>(result.levelTimes.size())));
  // How many holes were capped, and the longest rim a cap was allowed (in √area).
  const double caps[2] = { static_cast<double>(capCount), capPerimeter };
  output->GetFieldData()->AddArray(lps::adapters::newDoubleArray("LPSHoleCaps", caps, 2));
}

/// What a distributed run tells the filter besides its output.
struct DistributedRun
{
  lps::SignatureResult result;
  vtkIdType owned = 0, halo = 0;
};

/// The robust signature of a mesh spread over controller's processes (collective): gathered whole onto process 0
/// (GatheredSurface.h), computed there as in a serial run, each process's rows sent back.
bool distributedRobustSignature(vtkAlgorithm* filter, vtkMultiProcessController* controller, vtkPolyData* input,
  vtkPolyData* output, const lps::RobustSignatureOptions& options, double capPerimeter, DistributedRun& run)
{
  filter->UpdateProgress(0.0);
  lps::GatheredSurface whole;
  if (!lps::adapters::readGatheredSurface(filter, input, controller, whole))
  {
    return false;
  }
  const lps::Communicator& group = whole.group();
  const int m = options.numberOfLevels;
  std::vector<double> rows, deltaRows;
  lps::RobustSignatureResult result;
  std::size_t caps = 0;
  bool ok = true;
  if (whole.isRoot())
  {
    try
    {
      const lps::RobustOperators operators =
        lps::buildRobustOperators(whole.positions(), whole.triangles(), lps::adapters::smpParallelFor(), capPerimeter);
      caps = operators.caps.capCount();
      const std::size_t n = static_cast<std::size_t>(whole.positions().rows());
      rows.resize(n * 2 * static_cast<std::size_t>(m));
      deltaRows.resize(options.keepDelta ? n * 3 * static_cast<std::size_t>(m) : 0);
      result =
        lps::robustLaplacianPyramidSignature(whole.positions(), whole.triangles(), operators, options, rows.data(),
          options.keepDelta ? deltaRows.data() : nullptr, nullptr, lps::adapters::smpParallelFor(), [filter](double f) {
            filter->UpdateProgress(f); // not cancelled: the other processes wait for this one
            return true;
          });
    }
    catch (const std::exception& e)
    {
      vtkErrorWithObjectMacro(filter, "Robust 3DLPS failed: " << e.what());
      ok = false;
    }
  }
  if (!lps::adapters::allOrReport(filter, group, ok, "could not compute the robust signature"))
  {
    return false;
  }
  // The records of process 0's run: the area, the caps and the level times.
  std::vector<double> record{ result.area, static_cast<double>(caps) };
  record.insert(record.end(), result.levelTimes.begin(), result.levelTimes.end());
  record = whole.fromRoot(record);
  result.area = record[0];
  caps = static_cast<std::size_t>(record[1]);
  result.levelTimes.assign(record.begin() + 2, record.end());
  const vtkIdType n = input->GetNumberOfPoints();
  vtkSmartPointer<vtkDoubleArray> signature = newRobustSignatureArray(m, n);
  vtkSmartPointer<vtkDoubleArray> delta = options.keepDelta ? newDeltaArray(m, n) : nullptr;
  whole.scatterToPiece(rows, 2 * m, signature->GetPointer(0));
  if (delta)
  {
    whole.scatterToPiece(deltaRows, 3 * m, delta->GetPointer(0));
  }
  attachRobustSignature(input, output, signature, delta, result, options.diffusionFactor, caps, capPerimeter);
  run.owned = static_cast<vtkIdType>(whole.surface().ownedCount());
  run.halo = static_cast<vtkIdType>(whole.surface().vertexCount() - whole.surface().ownedCount());
  run.result.levelSeconds = result.seconds;
  filter->UpdateProgress(1.0);
  return true;
}

/// The run on this process's piece of a mesh spread over controller's processes (collective).
bool distributedSignature(vtkAlgorithm* filter, vtkMultiProcessController* controller, vtkPolyData* input,
  vtkPolyData* output, const lps::SignatureOptions& options, DistributedRun& run)
{
  filter->UpdateProgress(0.0);
  lps::DistributedSurface surface;
  if (!lps::adapters::readDistributedSurface(filter, input, controller, surface))
  {
    return false;
  }
  // σ from the mean edge length of the whole mesh: each edge is counted by the owner of its lower-id end.
  const lps::OwnedMeasures global = surface.globalMeasures();
  const double meanEdge = global.edgeCount > 0 ? global.edgeLengthSum / static_cast<double>(global.edgeCount) : 0.0;
  const double sigma = lps::resolvedSigma(options, meanEdge);
  if (!(sigma > 0.0) || !std::isfinite(sigma) || options.gaussianWeights != lps::GaussianWeights::Fixed)
  {
    const char* why = options.gaussianWeights != lps::GaussianWeights::Fixed
      ? "GaussianWeights Updated cannot run on a mesh spread over several processes (its 3σ neighbourhoods move "
        "with the vertices); use Fixed, or run on one process."
      : "The mean edge length is 0, so σ = SigmaFactor × mean edge length is 0; set Sigma > 0.";
    vtkErrorWithObjectMacro(filter, << why);
    return false;
  }
  surface.addSpatialHalo(3.0 * sigma);
  surface.finishHalo();
  filter->UpdateProgress(0.1);

  const std::size_t owned = surface.ownedCount();
  const int m = options.numberOfLevels;
  const vtkIdType n = input->GetNumberOfPoints();
  // The core writes the owned rows straight into the output arrays; completePiece fills the others.
  vtkSmartPointer<vtkDoubleArray> signature = newSignatureArray(m, n);
  vtkSmartPointer<vtkDoubleArray> delta = options.keepDelta ? newDeltaArray(m, n) : nullptr;
  lps::SignatureResult& result = run.result;
  try
  {
    // Abort requests are not honoured here: a process that stopped alone would leave the others waiting.
    result = lps::computeDistributedLaplacianPyramidSignature(
      surface.positions(), surface.triangles(), owned, global, options,
      [&surface](double* rows, int components) { surface.exchange(rows, components); },
      lps::SignatureOutput{
        signature->GetPointer(0), delta ? delta->GetPointer(0) : nullptr, surface.ownedPieceRows().data() },
      lps::adapters::smpParallelFor(),
      [filter](double fraction) {
        filter->UpdateProgress(0.1 + 0.85 * fraction);
        return true;
      });
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(filter, "3DLPS failed: " << e.what()); // same parameters and sums on every process
    return false;
  }
  surface.completePiece(signature->GetPointer(0), m);
  if (delta)
  {
    surface.completePiece(delta->GetPointer(0), 3 * m);
  }
  run.owned = static_cast<vtkIdType>(owned);
  run.halo = static_cast<vtkIdType>(surface.vertexCount() - owned);
  attachSignature(input, output, signature, delta, result.sigma, result.scale);
  return true;
}
} // namespace

vtkLaplacianPyramidSignature::vtkLaplacianPyramidSignature()
  : RobustHoleCapPerimeter(lps::DefaultHoleCapPerimeter)
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
  this->Cache.reset(new OperatorCache);
  this->RobustCache.reset(new RobustOperatorCache);
}

vtkLaplacianPyramidSignature::~vtkLaplacianPyramidSignature()
{
  this->SetController(nullptr);
}

void vtkLaplacianPyramidSignature::ReleaseOperatorCache()
{
  this->Cache->release();
  this->RobustCache->release();
}

int vtkLaplacianPyramidSignature::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Input or output is not a vtkPolyData.");
    return 0;
  }
  lps::adapters::detachRobustOperators(output); // those of an earlier run; a robust run attaches its own
  this->EstimatedLevelsSeconds = 0.0;

  lps::SignatureOptions options;
  // Every property is checked in either mode, so that a bad value never waits for the mode to change.
  if (!this->CheckParameters(options) || (this->Robust && !this->CheckRobustParameters()))
  {
    return 0;
  }
  if (this->Robust)
  {
    this->WarnAboutPaperProperties();
  }

  lps::adapters::TriangleMeshView mesh;
  int finishedWith = 0;
  switch (lps::adapters::startSurface(this, this->Controller, input, output, "the signature", mesh, finishedWith))
  {
    case lps::adapters::SurfaceStart::Finished:
      return finishedWith;
    case lps::adapters::SurfaceStart::Distributed:
    {
      DistributedRun run;
      lps::RobustSignatureOptions robustOptions;
      robustOptions.numberOfLevels = this->RobustNumberOfLevels;
      robustOptions.diffusionFactor = this->RobustDiffusionFactor;
      robustOptions.keepDelta = this->OutputDeltaCoordinates;
      if (this->Robust ? !distributedRobustSignature(
                           this, this->Controller, input, output, robustOptions, this->RobustHoleCapPerimeter, run)
                       : !distributedSignature(this, this->Controller, input, output, options, run))
      {
        return 0;
      }
      this->OwnedVertices = run.owned;
      this->HaloVertices = run.halo;
      this->OperatorBuildSeconds = run.result.operatorSeconds;
      this->LevelsSeconds = run.result.levelSeconds;
      this->ReusedOperators = false;
      return 1;
    }
    case lps::adapters::SurfaceStart::Serial:
      break;
  }
  return this->Robust ? this->ComputeRobust(mesh, input, output) : this->ComputeSerial(mesh, input, output, options);
}

bool vtkLaplacianPyramidSignature::CheckParameters(lps::SignatureOptions& options)
{
  options.numberOfLevels = this->NumberOfLevels;
  options.sigmaFactor = this->SigmaFactor;
  options.sigma = this->Sigma;
  options.keepDelta = this->OutputDeltaCoordinates;
  if (this->NumberOfLevels < 1)
  {
    vtkErrorMacro("NumberOfLevels is " << this->NumberOfLevels << "; set it to 1 or more (default "
                                       << DefaultNumberOfLevels << ").");
    return false;
  }
  if (!(this->Sigma >= 0.0) || !std::isfinite(this->Sigma))
  {
    vtkErrorMacro("Sigma is " << this->Sigma << "; set an absolute σ > 0, or 0 to use SigmaFactor.");
    return false;
  }
  if (this->Sigma == 0.0 && (!(this->SigmaFactor > 0.0) || !std::isfinite(this->SigmaFactor)))
  {
    vtkErrorMacro("SigmaFactor is " << this->SigmaFactor << "; set it > 0 (default " << DefaultSigmaFactor
                                    << "), or set Sigma > 0.");
    return false;
  }
  switch (this->GaussianWeights)
  {
    case GAUSSIAN_FIXED:
      options.gaussianWeights = lps::GaussianWeights::Fixed;
      break;
    case GAUSSIAN_UPDATED:
      options.gaussianWeights = lps::GaussianWeights::Updated;
      break;
    default:
      vtkErrorMacro("GaussianWeights is " << this->GaussianWeights << "; use 0 (Fixed) or 1 (Updated).");
      return false;
  }
  switch (this->LaplacianWeights)
  {
    case LAPLACIAN_UPDATED:
      options.laplacianWeights = lps::LaplacianWeights::Updated;
      break;
    case LAPLACIAN_FIXED:
      options.laplacianWeights = lps::LaplacianWeights::Fixed;
      break;
    default:
      vtkErrorMacro("LaplacianWeights is " << this->LaplacianWeights << "; use 0 (Updated) or 1 (Fixed).");
      return false;
  }
  switch (this->ScaleNormalization)
  {
    case NORMALIZATION_NONE:
      options.normalization = lps::ScaleNormalization::None;
      break;
    case NORMALIZATION_MEAN_EDGE_LENGTH:
      options.normalization = lps::ScaleNormalization::MeanEdgeLength;
      break;
    case NORMALIZATION_SQRT_AREA:
      options.normalization = lps::ScaleNormalization::SqrtArea;
      break;
    default:
      vtkErrorMacro(
        "ScaleNormalization is " << this->ScaleNormalization << "; use 0 (None), 1 (MeanEdgeLength) or 2 (SqrtArea).");
      return false;
  }
  return true;
}

int vtkLaplacianPyramidSignature::ComputeSerial(const lps::adapters::TriangleMeshView& mesh, vtkPolyData* input,
  vtkPolyData* output, const lps::SignatureOptions& options)
{
  // Before G is built: a σ far above the mean edge, or many levels, can cost more memory or time than expected.
  const lps::SignatureCostEstimate estimate = lps::estimateSignatureCost(mesh.positions, mesh.triangles, options);
  this->EstimatedLevelsSeconds = estimate.valid ? estimate.seconds : 0.0;
  for (const std::string& warning : lps::signatureCostWarnings(
         estimate, static_cast<std::size_t>(input->GetNumberOfPoints()), options, lps::physicalMemoryBytes()))
  {
    vtkWarningMacro(<< warning << ".");
  }
  // The core writes straight into the output arrays.
  const vtkIdType n = input->GetNumberOfPoints();
  const int m = this->NumberOfLevels;
  vtkSmartPointer<vtkDoubleArray> signature = newSignatureArray(m, n);
  vtkSmartPointer<vtkDoubleArray> delta = this->OutputDeltaCoordinates ? newDeltaArray(m, n) : nullptr;

  lps::SignatureResult result;
  double buildSeconds = 0.0;
  try
  {
    const lps::ParallelFor parallel = lps::adapters::smpParallelFor();
    const std::size_t count = static_cast<std::size_t>(n);
    const lps::SignatureOperators& operators = this->Cache->require(
      input, [&](const lps::SignatureOperators& kept) { return kept.matches(count, options); },
      [&] {
        this->UpdateProgress(0.0);
        if (this->GetAbortExecute())
        {
          throw lps::Cancelled();
        }
        return lps::buildSignatureOperators(mesh.positions, mesh.triangles, options, parallel);
      });
    this->ReusedOperators = this->Cache->reused();
    // Building G costs about as much as a few levels: 10% of the progress when it is built.
    double levelsProgress = 0.0;
    if (!this->ReusedOperators)
    {
      buildSeconds = operators.seconds;
      levelsProgress = options.gaussianWeights == lps::GaussianWeights::Fixed ? 0.1 : 0.0;
    }
    result = lps::computeLaplacianPyramidSignature(mesh.positions, mesh.triangles, operators, options,
      lps::SignatureOutput{ signature->GetPointer(0), delta ? delta->GetPointer(0) : nullptr }, parallel,
      lps::adapters::progressReporter(this, levelsProgress));
  }
  catch (const lps::Cancelled&)
  {
    return 1; // aborted on request: empty output
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("3DLPS failed: " << e.what());
    return 0;
  }

  this->OperatorBuildSeconds = buildSeconds + result.operatorSeconds;
  this->LevelsSeconds = result.levelSeconds;
  attachSignature(input, output, signature, delta, result.sigma, result.scale);
  return 1;
}

int vtkLaplacianPyramidSignature::ComputeRobust(
  const lps::adapters::TriangleMeshView& mesh, vtkPolyData* input, vtkPolyData* output)
{
  const vtkIdType n = input->GetNumberOfPoints();
  const int m = this->RobustNumberOfLevels;
  vtkSmartPointer<vtkDoubleArray> signature = newRobustSignatureArray(m, n);
  vtkSmartPointer<vtkDoubleArray> delta = this->OutputDeltaCoordinates ? newDeltaArray(m, n) : nullptr;
  lps::RobustSignatureResult result;
  double buildSeconds = 0.0;
  const lps::adapters::GeometryKey key(input);
  try
  {
    this->UpdateProgress(0.0);
    const auto start = std::chrono::steady_clock::now();
    const lps::RobustOperators& operators = *this->RobustCache->require(
      input,
      [&](const std::shared_ptr<const lps::RobustOperators>& kept) {
        return kept->holeCapPerimeter == this->RobustHoleCapPerimeter;
      },
      [&] {
        return std::make_shared<const lps::RobustOperators>(lps::buildRobustOperators(
          mesh.positions, mesh.triangles, lps::adapters::smpParallelFor(), this->RobustHoleCapPerimeter));
      });
    this->ReusedOperators = this->RobustCache->reused();
    if (!this->ReusedOperators)
    {
      buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    lps::RobustSignatureOptions options;
    options.numberOfLevels = m;
    options.diffusionFactor = this->RobustDiffusionFactor;
    options.keepDelta = this->OutputDeltaCoordinates;
    result = lps::robustLaplacianPyramidSignature(mesh.positions, mesh.triangles, operators, options,
      signature->GetPointer(0), delta ? delta->GetPointer(0) : nullptr, nullptr, lps::adapters::smpParallelFor(),
      lps::adapters::progressReporter(this));
  }
  catch (const lps::Cancelled&)
  {
    return 1; // aborted on request: empty output
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Robust 3DLPS failed: " << e.what());
    return 0;
  }
  this->OperatorBuildSeconds = buildSeconds;
  this->LevelsSeconds = result.seconds;
  attachRobustSignature(input, output, signature, delta, result, this->RobustDiffusionFactor,
    (*this->RobustCache->value())->caps.capCount(), this->RobustHoleCapPerimeter);
  lps::adapters::attachRobustOperators(output, *this->RobustCache->value(), key);
  return 1;
}

void vtkLaplacianPyramidSignature::WarnAboutPaperProperties()
{
  // The pyramid's properties describe the paper's signature: set while Robust is on, they would do nothing.
  const vtkNew<vtkLaplacianPyramidSignature> defaults;
  std::string changed;
  const auto note = [&](bool differs, const char* name) {
    if (differs)
    {
      changed += std::string(changed.empty() ? "" : ", ") + name;
    }
  };
  note(this->NumberOfLevels != defaults->NumberOfLevels, "NumberOfLevels");
  note(this->SigmaFactor != defaults->SigmaFactor, "SigmaFactor");
  note(this->Sigma != defaults->Sigma, "Sigma");
  note(this->ScaleNormalization != defaults->ScaleNormalization, "ScaleNormalization");
  note(this->GaussianWeights != defaults->GaussianWeights, "GaussianWeights");
  note(this->LaplacianWeights != defaults->LaplacianWeights, "LaplacianWeights");
  if (!changed.empty())
  {
    vtkWarningMacro(<< changed << " set the paper's pyramid, which the robust signature (Robust, the default) does "
                    << "not use: its scales are fixed in surface units (RobustNumberOfLevels, "
                    << "RobustDiffusionFactor). Turn Robust off for the paper's signature.");
  }
}

bool vtkLaplacianPyramidSignature::CheckRobustParameters()
{
  if (this->RobustNumberOfLevels < 1)
  {
    vtkErrorMacro("RobustNumberOfLevels is " << this->RobustNumberOfLevels << "; set it to 1 or more (default 16).");
    return false;
  }
  if (!(this->RobustDiffusionFactor > 0.0) || !std::isfinite(this->RobustDiffusionFactor))
  {
    vtkErrorMacro("RobustDiffusionFactor is " << this->RobustDiffusionFactor
                                              << "; set a finite fraction of the area > 0 (default 1e-4).");
    return false;
  }
  if (!(this->RobustHoleCapPerimeter >= 0.0) || !std::isfinite(this->RobustHoleCapPerimeter))
  {
    vtkErrorMacro("RobustHoleCapPerimeter is " << this->RobustHoleCapPerimeter
                                               << "; set a finite fraction of √area >= 0 (default "
                                               << lps::DefaultHoleCapPerimeter << "; 0 = no caps).");
    return false;
  }
  return true;
}

void vtkLaplacianPyramidSignature::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfLevels: " << this->NumberOfLevels << "\n";
  os << indent << "SigmaFactor: " << this->SigmaFactor << "\n";
  os << indent << "Sigma: " << this->Sigma << "\n";
  os << indent << "GaussianWeights: " << (this->GaussianWeights == GAUSSIAN_FIXED ? "Fixed" : "Updated") << "\n";
  os << indent << "LaplacianWeights: " << (this->LaplacianWeights == LAPLACIAN_FIXED ? "Fixed" : "Updated") << "\n";
  os << indent << "ScaleNormalization: " << this->ScaleNormalization << "\n";
  os << indent << "OutputDeltaCoordinates: " << this->OutputDeltaCoordinates << "\n";
  os << indent << "Robust: " << this->Robust << "\n";
  os << indent << "RobustNumberOfLevels: " << this->RobustNumberOfLevels << "\n";
  os << indent << "RobustDiffusionFactor: " << this->RobustDiffusionFactor << "\n";
  os << indent << "RobustHoleCapPerimeter: " << this->RobustHoleCapPerimeter << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}
