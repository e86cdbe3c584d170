/**
 * @class   vtkHeatKernelSignature
 * @brief   The heat kernel signature (HKS), a spectral baseline for comparing with 3DLPS.
 *
 * See Algorithms/SpectralSignatures.h for the definition (times/energies, normalisation). Output: point array
 * "HKS" with NumberOfSamples components, field data "HKSTimes" and "LaplacianEigenvalues".
 */
#ifndef vtkHeatKernelSignature_h
#define vtkHeatKernelSignature_h

#include "vtkLaplacianPyramidFiltersModule.h"
#include "vtkSpectralSignatureFilter.h"

class VTKLAPLACIANPYRAMIDFILTERS_EXPORT vtkHeatKernelSignature : public vtkSpectralSignatureFilter
{
public:
  static vtkHeatKernelSignature* New();
  vtkTypeMacro(vtkHeatKernelSignature, vtkSpectralSignatureFilter);

protected:
  vtkHeatKernelSignature() = default;
  ~vtkHeatKernelSignature() override = default;

  std::vector<double> ComputeSignature(const lps::Eigenpairs& pairs, std::vector<double>& samples) override;
  const char* GetSignatureName() const override { return "HKS"; }
  const char* GetSampleName() const override { return "HKSTimes"; }

private:
  vtkHeatKernelSignature(const vtkHeatKernelSignature&) = delete;
  void operator=(const vtkHeatKernelSignature&) = delete;
};

#endif
