/**
 * @class   vtkWaveKernelSignature
 * @brief   The wave kernel signature (WKS), a spectral baseline for comparing with 3DLPS.
 *
 * See Algorithms/SpectralSignatures.h for the definition (times/energies, normalisation). Output: point array
 * "WKS" with NumberOfSamples components, field data "WKSEnergies" and "LaplacianEigenvalues".
 */
#ifndef vtkWaveKernelSignature_h
#define vtkWaveKernelSignature_h

#include "vtkLaplacianPyramidFiltersModule.h"
#include "vtkSpectralSignatureFilter.h"

class VTKLAPLACIANPYRAMIDFILTERS_EXPORT vtkWaveKernelSignature : public vtkSpectralSignatureFilter
{
public:
  static vtkWaveKernelSignature* New();
  vtkTypeMacro(vtkWaveKernelSignature, vtkSpectralSignatureFilter);

protected:
  vtkWaveKernelSignature() = default;
  ~vtkWaveKernelSignature() override = default;

  std::vector<double> ComputeSignature(const lps::Eigenpairs& pairs, std::vector<double>& samples) override;
  const char* GetSignatureName() const override { return "WKS"; }
  const char* GetSampleName() const override { return "WKSEnergies"; }

private:
  vtkWaveKernelSignature(const vtkWaveKernelSignature&) = delete;
  void operator=(const vtkWaveKernelSignature&) = delete;
};

#endif
