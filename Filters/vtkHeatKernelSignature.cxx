#include "vtkHeatKernelSignature.h"

#include "SpectralSignatures.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkHeatKernelSignature);

std::vector<double> vtkHeatKernelSignature::ComputeSignature(const lps::Eigenpairs& pairs, std::vector<double>& samples)
{
  return lps::heatKernelSignature(pairs, this->NumberOfSamples, &samples);
}
