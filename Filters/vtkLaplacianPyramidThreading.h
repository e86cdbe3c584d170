/**
 * @class   vtkLaplacianPyramidThreading
 * @brief   The project's one thread policy, for the ParaView plugin, the lps Python package and the CLI.
 *
 * VTK (ParaView's included) starts on its Sequential SMP backend: one core. UseEveryCoreByDefault selects the
 * STDThread backend (every core) unless the user chose a backend with VTK_SMP_BACKEND_IN_USE (VTK's own variable),
 * or this is one of several MPI processes (each rank then already takes a core, and more threads would
 * oversubscribe the machine). The plugin calls it when ParaView loads it, `import lps` when imported, and lps when
 * --threads is not given.
 */
#ifndef vtkLaplacianPyramidThreading_h
#define vtkLaplacianPyramidThreading_h

#include "vtkLaplacianPyramidFiltersModule.h"
#include "vtkObject.h"

class VTKLAPLACIANPYRAMIDFILTERS_EXPORT vtkLaplacianPyramidThreading : public vtkObject
{
public:
  static vtkLaplacianPyramidThreading* New();
  vtkTypeMacro(vtkLaplacianPyramidThreading, vtkObject);

  /// STDThread on every core, unless VTK_SMP_BACKEND_IN_USE is set or this is one of several MPI processes.
  /// Returns true when it selected STDThread.
  static bool UseEveryCoreByDefault();

  /// Is this one of several MPI processes (mpiexec sets OMPI_COMM_WORLD_SIZE, PMI_SIZE or MPI_LOCALNRANKS > 1)?
  static bool IsOneOfSeveralMpiProcesses();

protected:
  vtkLaplacianPyramidThreading() = default;
  ~vtkLaplacianPyramidThreading() override = default;

private:
  vtkLaplacianPyramidThreading(const vtkLaplacianPyramidThreading&) = delete;
  void operator=(const vtkLaplacianPyramidThreading&) = delete;
};

#endif
