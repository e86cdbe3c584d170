#include "vtkSpectralSignatureFilter.h"

#include "LaplaceBeltrami.h"
#include "lpsDistributedSurface.h"
#include "lpsGeometryCache.h"
#include "lpsVTKMeshConversion.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <chrono>

/// The eigenpairs of the last run and what they were computed from.
/// The K smallest eigenpairs, kept for the geometry they were computed on.
struct KeptEigenpairs
{
  int numberOfEigenpairs;
  lps::Eigenpairs pairs;
};

struct vtkSpectralSignatureFilter::EigenpairCache : lps::adapters::GeometryCache<KeptEigenpairs>
{
};

vtkSpectralSignatureFilter::vtkSpectralSignatureFilter()
  : Cache(new EigenpairCache)
{
}

vtkSpectralSignatureFilter::~vtkSpectralSignatureFilter() = default;

void vtkSpectralSignatureFilter::ReleaseEigenpairCache()
{
  this->Cache->release();
}

namespace
{
/// The output: the input with the signature (samplesPerPoint values per point, active), its samples (t or e) and
/// the eigenvalues in the field data.
void attachSignature(vtkPolyData* input, vtkPolyData* output, const char* name, int samplesPerPoint,
  const std::vector<double>& values, const char* sampleName, const std::vector<double>& samples,
  const Eigen::VectorXd& eigenvalues)
{
  output->ShallowCopy(input);
  auto signature = vtkSmartPointer<vtkDoubleArray>::New();
  signature->SetName(name);
  signature->SetNumberOfComponents(samplesPerPoint);
  signature->SetNumberOfTuples(input->GetNumberOfPoints());
  std::copy(values.begin(), values.end(), signature->GetPointer(0));
  output->GetPointData()->AddArray(signature);
  output->GetPointData()->SetActiveScalars(name);
  output->GetFieldData()->AddArray(
    lps::adapters::newDoubleArray(sampleName, samples.data(), static_cast<vtkIdType>(samples.size())));
  output->GetFieldData()->AddArray(lps::adapters::newDoubleArray(
    "LaplacianEigenvalues", eigenvalues.data(), static_cast<vtkIdType>(eigenvalues.size())));
}
} // namespace

void vtkSpectralSignatureFilter::RequireEigenpairs(vtkPolyData* input, const lps::adapters::TriangleMeshView& mesh)
{
  const auto start = std::chrono::steady_clock::now();
  this->Cache->require(
    input, [&](const KeptEigenpairs& kept) { return kept.numberOfEigenpairs == this->NumberOfEigenpairs; },
    [&] {
      KeptEigenpairs kept{ this->NumberOfEigenpairs,
        lps::smallestEigenpairs(
          mesh.positions, mesh.triangles, this->NumberOfEigenpairs, lps::adapters::progressReporter(this, 0.0, 0.9)) };
      if (this->GetAbortExecute())
      {
        throw lps::Cancelled(); // nothing kept
      }
      return kept;
    });
  this->ReusedEigenpairs = this->Cache->reused();
  this->EigenpairSeconds =
    this->ReusedEigenpairs ? 0.0 : std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int vtkSpectralSignatureFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Input or output is not a vtkPolyData.");
    return 0;
  }
  if (this->NumberOfEigenpairs < 2)
  {
    vtkErrorMacro("NumberOfEigenpairs is " << this->NumberOfEigenpairs << "; set it to 2 or more (default "
                                           << DefaultNumberOfEigenpairs << ").");
    return 0;
  }
  if (this->NumberOfSamples < 1)
  {
    vtkErrorMacro("NumberOfSamples is " << this->NumberOfSamples << "; set it to 1 or more (default "
                                        << DefaultNumberOfSamples << ").");
    return 0;
  }
  lps::adapters::TriangleMeshView mesh;
  int finishedWith = 0;
  if (lps::adapters::startSurface(this, vtkMultiProcessController::GetGlobalController(), input, output,
        "a spectral signature", mesh, finishedWith,
        "the Laplace–Beltrami eigenpairs are global (a distributed eigensolver is not implemented)") !=
    lps::adapters::SurfaceStart::Serial)
  {
    return finishedWith;
  }
  if (this->NumberOfEigenpairs >= input->GetNumberOfPoints())
  {
    vtkErrorMacro("NumberOfEigenpairs is " << this->NumberOfEigenpairs << " but the mesh has only "
                                           << input->GetNumberOfPoints() << " points; use fewer eigenpairs.");
    return 0;
  }

  std::vector<double> values, samples;
  try
  {
    this->RequireEigenpairs(input, mesh);
    this->UpdateProgress(0.9);
    if (this->GetAbortExecute())
    {
      return 1;
    }
    values = this->ComputeSignature(this->Cache->value()->pairs, samples);
  }
  catch (const lps::Cancelled&)
  {
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< this->GetSignatureName() << " failed: " << e.what());
    return 0;
  }

  attachSignature(input, output, this->GetSignatureName(), this->NumberOfSamples, values, this->GetSampleName(),
    samples, this->Cache->value()->pairs.values);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSpectralSignatureFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfEigenpairs: " << this->NumberOfEigenpairs << "\n";
  os << indent << "NumberOfSamples: " << this->NumberOfSamples << "\n";
}
