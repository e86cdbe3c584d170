// lps hks / lps wks: the spectral baselines, with the same input and output handling as signature.
#include "lpsArguments.h"
#include "lpsCommandOptions.h"
#include "lpsCommands.h"
#include "lpsMeshIO.h"
#include "lpsOutputPaths.h"
#include "lpsRender.h"
#include "lpsSteps.h"
#include "vtkHeatKernelSignature.h"
#include "vtkWaveKernelSignature.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace lps
{
namespace cli
{
namespace
{
const std::vector<OptionSpec> SpectralOptions = {
  MeshOutput,
  PrecisionOption,
  { "--eigenpairs", "K",
    "the K smallest Laplace-Beltrami eigenpairs used, 2..points-1 (default " +
      shownDefault(vtkSpectralSignatureFilter::DefaultNumberOfEigenpairs) + ")" },
  TimingOption,
};

const CommandSpec HksCommand = { "hks", "IN -o OUT.vtp [options]",
  "The heat kernel signature (the spectral baseline): point array HKS.",
  with(with(SpectralOptions,
         { { "--times", "T",
           "diffusion times sampled, >= 1 (default " +
             shownDefault(vtkSpectralSignatureFilter::DefaultNumberOfSamples) + ")" } }),
    CommonOptionSpecs),
  "" };

const CommandSpec WksCommand = { "wks", "IN -o OUT.vtp [options]",
  "The wave kernel signature (the spectral baseline): point array WKS.",
  with(with(SpectralOptions,
         { { "--energies", "E",
           "energies sampled, >= 1 (default " + shownDefault(vtkSpectralSignatureFilter::DefaultNumberOfSamples) +
             ")" } }),
    CommonOptionSpecs),
  "" };

} // namespace

namespace
{
/// lps hks / lps wks: the spectral baselines, with the same input and output handling as signature.
int runSpectralCommand(int argc, char** argv, const CommandSpec& command, vtkSpectralSignatureFilter* filter,
  const char* samplesOption, const char* arrayName)
{
  const Arguments args(argc, argv, 2, command);
  requireInputAndOutput(args, command.name, MeshOutputExtensions);
  filter->SetNumberOfEigenpairs(args.integer("--eigenpairs", vtkSpectralSignatureFilter::DefaultNumberOfEigenpairs));
  filter->SetNumberOfSamples(args.integer(samplesOption, vtkSpectralSignatureFilter::DefaultNumberOfSamples));
  if (filter->GetNumberOfEigenpairs() < 2 || filter->GetNumberOfSamples() < 1)
  {
    throw UsageError(filter->GetNumberOfEigenpairs() < 2 ? std::string("--eigenpairs expects at least 2")
                                                         : std::string(samplesOption) + " expects at least 1");
  }
  setUpThreads(args);
  StageTimer timer(args.flag("--timing"));
  vtkSmartPointer<vtkPolyData> mesh = readInput(args, timer);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  filter->SetInputData(mesh);
  if (!updateToNonEmptyOutput(filter, command.name + " of '" + args.positional[0] + "'"))
  {
    return EXIT_FAILURE;
  }
  timer.stage(command.name.c_str());
  if (!writeOutputMesh(filter->GetOutput(), args))
  {
    return EXIT_FAILURE;
  }
  timer.stage("write");
  timer.total();
  return EXIT_SUCCESS;
}

} // namespace

int runHks(int argc, char** argv)
{
  return runSpectralCommand(argc, argv, HksCommand, vtkSmartPointer<vtkHeatKernelSignature>::New(), "--times", "HKS");
}

int runWks(int argc, char** argv)
{
  return runSpectralCommand(
    argc, argv, WksCommand, vtkSmartPointer<vtkWaveKernelSignature>::New(), "--energies", "WKS");
}
} // namespace cli
} // namespace lps
