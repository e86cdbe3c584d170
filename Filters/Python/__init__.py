"""LaplacianPyramid: the 3D Laplacian Pyramid Signature (3DLPS) as VTK filters.

    from lps import vtkLaplacianPyramidSignature, vtkOFFMeshReader

On import the filters are set to use every core (VTK's STDThread backend) unless VTK_SMP_BACKEND_IN_USE
chooses a backend or this is one of several MPI ranks; vtkSMPTools.SetBackend("Sequential") afterwards opts
out as well.
"""
import os as _os
import sys as _sys

try:
    # The base classes, so that the wrapped module can load: vtkPolyDataAlgorithm, and vtkXMLPolyDataReader for
    # vtkExpatSafeXMLPolyDataReader.
    import vtkmodules.vtkCommonExecutionModel  # noqa: F401
    import vtkmodules.vtkIOXML  # noqa: F401
    from vtkmodules.vtkCommonCore import vtkSMPTools as _vtkSMPTools
except ImportError as _error:
    raise ImportError(
        "lps needs VTK's Python modules (vtkmodules), which this interpreter (%s) does not have: run it with "
        "/usr/bin/python3 or ParaView's pvpython, which have them (%s)" % (_sys.executable, _error)) from _error

from .vtkLaplacianPyramidFilters import *  # noqa: F401,F403,E402

try:
    # The best view renders: its module links OpenGL, which the analysis filters above do not need.
    from .vtkLaplacianPyramidBestView import *  # noqa: F401,F403,E402
except ImportError as _best_view_error:
    _best_view_missing = str(_best_view_error)

    def __getattr__(name):
        if name == "vtkBestViewSelector":
            raise ImportError("vtkBestViewSelector needs an OpenGL library, which this system lacks (%s); the "
                              "other filters work without it" % _best_view_missing)
        raise AttributeError("module 'lps' has no attribute %r" % name)

def _several_mpi_processes():
    """Is this one of several MPI processes (mpiexec sets these)? Each rank then already takes a core."""
    for name in ("OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MPI_LOCALNRANKS"):
        try:
            if int(_os.environ.get(name, "1")) > 1:
                return True
        except ValueError:
            pass
    return False


if "VTK_SMP_BACKEND_IN_USE" not in _os.environ and not _several_mpi_processes():
    # VTK starts on the Sequential backend: one core.
    _vtkSMPTools.SetBackend("STDThread")
