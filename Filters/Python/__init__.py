"""LaplacianPyramid: the 3D Laplacian Pyramid Signature (3DLPS) as VTK filters.

    from lps import vtkLaplacianPyramidSignature, vtkOFFMeshReader

On import the filters are set to use every core (VTK's STDThread backend) unless VTK_SMP_BACKEND_IN_USE
chooses a backend or this is one of several MPI ranks; vtkSMPTools.SetBackend("Sequential") afterwards opts
out as well.
"""
import sys as _sys

try:
    # The base classes, so that the wrapped module can load: vtkPolyDataAlgorithm, and vtkXMLPolyDataReader for
    # vtkExpatSafeXMLPolyDataReader.
    import vtkmodules.vtkCommonExecutionModel  # noqa: F401
    import vtkmodules.vtkIOXML  # noqa: F401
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

# The project's one thread policy (vtkLaplacianPyramidThreading): every core, unless VTK_SMP_BACKEND_IN_USE chose a
# backend or this is one of several MPI ranks.
vtkLaplacianPyramidThreading.UseEveryCoreByDefault()  # noqa: F405
