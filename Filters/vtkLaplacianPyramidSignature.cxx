#include "vtkLaplacianPyramidSignature.h"

#include "LaplacianPyramidSignature.h"
#include "lpsVTKMeshConversion.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkLaplacianPyramidSignature);

/// The operators of the last run and the geometry they were built on; σ and the Gaussian mode are checked by
/// lps::SignatureOperators::matches.
struct vtkLaplacianPyramidSignature::OperatorCache
{
  lps::vtk::GeometryKey key;
  lps::SignatureOperators operators;
};

vtkLaplacianPyramidSignature::vtkLaplacianPyramidSignature() = default;

vtkLaplacianPyramidSignature::~vtkLaplacianPyramidSignature() = default;

void vtkLaplacianPyramidSignature::ReleaseOperatorCache()
{
  this->Cache.reset();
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

  lps::SignatureOptions options;
  options.numberOfLevels = this->NumberOfLevels;
  options.sigmaFactor = this->SigmaFactor;
  options.sigma = this->Sigma;
  options.keepDelta = this->OutputDeltaCoordinates;
  if (this->NumberOfLevels < 1)
  {
    vtkErrorMacro("NumberOfLevels is " << this->NumberOfLevels << "; set it to 1 or more (default 30).");
    return 0;
  }
  if (!(this->Sigma >= 0.0) || !std::isfinite(this->Sigma))
  {
    vtkErrorMacro("Sigma is " << this->Sigma << "; set an absolute σ > 0, or 0 to use SigmaFactor.");
    return 0;
  }
  if (this->Sigma == 0.0 && (!(this->SigmaFactor > 0.0) || !std::isfinite(this->SigmaFactor)))
  {
    vtkErrorMacro("SigmaFactor is " << this->SigmaFactor << "; set it > 0 (default 1), or set Sigma > 0.");
    return 0;
  }
  switch (this->GaussianWeights)
  {
    case GAUSSIAN_FIXED: options.gaussianWeights = lps::GaussianWeights::Fixed; break;
    case GAUSSIAN_UPDATED: options.gaussianWeights = lps::GaussianWeights::Updated; break;
    default:
      vtkErrorMacro("GaussianWeights is " << this->GaussianWeights << "; use 0 (Fixed) or 1 (Updated).");
      return 0;
  }
  switch (this->LaplacianWeights)
  {
    case LAPLACIAN_UPDATED: options.laplacianWeights = lps::LaplacianWeights::Updated; break;
    case LAPLACIAN_FIXED: options.laplacianWeights = lps::LaplacianWeights::Fixed; break;
    default:
      vtkErrorMacro("LaplacianWeights is " << this->LaplacianWeights << "; use 0 (Updated) or 1 (Fixed).");
      return 0;
  }
  switch (this->ScaleNormalization)
  {
    case NORMALIZATION_NONE: options.normalization = lps::ScaleNormalization::None; break;
    case NORMALIZATION_MEAN_EDGE_LENGTH: options.normalization = lps::ScaleNormalization::MeanEdgeLength; break;
    case NORMALIZATION_SQRT_AREA: options.normalization = lps::ScaleNormalization::SqrtArea; break;
    default:
      vtkErrorMacro("ScaleNormalization is " << this->ScaleNormalization
                                             << "; use 0 (None), 1 (MeanEdgeLength) or 2 (SqrtArea).");
      return 0;
  }

  lps::vtk::TriangleMeshView mesh;
  switch (lps::vtk::readSurface(this, input, "the signature", mesh))
  {
    case lps::vtk::SurfaceInput::Empty: return 1;
    case lps::vtk::SurfaceInput::Invalid: return 0;
    case lps::vtk::SurfaceInput::Ready: break;
  }

  // The core writes straight into the output arrays.
  const vtkIdType n = input->GetNumberOfPoints();
  const int m = this->NumberOfLevels;
  vtkSmartPointer<vtkDoubleArray> signature = lps::vtk::newLargeDoubleArray("LPS", m, n);
  for (int k = 0; k < m; ++k)
  {
    signature->SetComponentName(k, ("S" + std::to_string(k + 1)).c_str());
  }
  vtkSmartPointer<vtkDoubleArray> delta;
  if (this->OutputDeltaCoordinates)
  {
    delta = lps::vtk::newLargeDoubleArray("LPSDelta", 3 * m, n);
    for (int k = 0; k < m; ++k)
    {
      for (int a = 0; a < 3; ++a)
      {
        delta->SetComponentName(3 * k + a, ("delta" + std::to_string(k + 1) + "XYZ"[a]).c_str());
      }
    }
  }

  lps::SignatureResult result;
  double buildSeconds = 0.0;
  try
  {
    const lps::ParallelFor parallel = lps::vtk::smpParallelFor();
    const lps::vtk::GeometryKey key(input);
    const std::size_t count = static_cast<std::size_t>(n);
    this->ReusedOperators = this->Cache && this->Cache->key == key && this->Cache->operators.matches(count, options);
    // Building G costs about as much as a few levels: 10% of the progress when it is built.
    double levelsProgress = 0.0;
    if (!this->ReusedOperators)
    {
      this->Cache.reset(); // G can be large: free the old one before building the new one
      this->UpdateProgress(0.0);
      if (this->GetAbortExecute())
      {
        return 1;
      }
      auto cache = std::unique_ptr<OperatorCache>(
        new OperatorCache{ key, lps::buildSignatureOperators(mesh.positions, mesh.triangles, options, parallel) });
      buildSeconds = cache->operators.seconds;
      this->Cache = std::move(cache);
      levelsProgress = options.gaussianWeights == lps::GaussianWeights::Fixed ? 0.1 : 0.0;
    }
    result = lps::computeLaplacianPyramidSignature(mesh.positions, mesh.triangles, this->Cache->operators, options,
      lps::SignatureOutput{ signature->GetPointer(0), delta ? delta->GetPointer(0) : nullptr }, parallel,
      [this, levelsProgress](double fraction) {
        this->UpdateProgress(levelsProgress + (1.0 - levelsProgress) * fraction);
        return !this->GetAbortExecute();
      });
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
  output->ShallowCopy(input);
  output->GetPointData()->AddArray(signature);
  output->GetPointData()->SetActiveScalars("LPS"); // the array users colour by; Context picks it by default
  if (delta)
  {
    output->GetPointData()->AddArray(delta);
  }
  output->GetFieldData()->AddArray(lps::vtk::newDoubleArray("LPSSigma", &result.sigma, 1));
  output->GetFieldData()->AddArray(lps::vtk::newDoubleArray("LPSScale", &result.scale, 1));
  return 1;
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
}
