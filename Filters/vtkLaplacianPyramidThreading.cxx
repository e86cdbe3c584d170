#include "vtkLaplacianPyramidThreading.h"

#include <vtkObjectFactory.h>
#include <vtkSMPTools.h>

#include <cstdlib>

vtkStandardNewMacro(vtkLaplacianPyramidThreading);

bool vtkLaplacianPyramidThreading::IsOneOfSeveralMpiProcesses()
{
  for (const char* name : { "OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MPI_LOCALNRANKS" })
  {
    const char* value = std::getenv(name);
    if (value && std::atoi(value) > 1)
    {
      return true;
    }
  }
  return false;
}

bool vtkLaplacianPyramidThreading::UseEveryCoreByDefault()
{
  if (std::getenv("VTK_SMP_BACKEND_IN_USE") || IsOneOfSeveralMpiProcesses())
  {
    return false;
  }
  vtkSMPTools::SetBackend("STDThread");
  return true;
}
