#include "vtkWaveKernelSignature.h"

#include "SpectralSignatures.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkWaveKernelSignature);

std::vector<double> vtkWaveKernelSignature::ComputeSignature(const lps::Eigenpairs& pairs, std::vector<double>& samples)
{
  return lps::waveKernelSignature(pairs, this->NumberOfSamples, &samples);
}
