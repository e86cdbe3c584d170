"""LaplacianPyramid: the 3D Laplacian Pyramid Signature (3DLPS) as VTK filters.

    from lps import vtkLaplacianPyramidSignature, vtkOFFMeshReader

On import the filters are set to use every core (VTK's STDThread backend) unless VTK_SMP_BACKEND_IN_USE
chooses a backend; vtkSMPTools.SetBackend("Sequential") afterwards opts out as well.
"""
import os as _os
import sys as _sys

try:
    import vtkmodules.vtkCommonExecutionModel  # noqa: F401  (the base classes, so the wrapped module can load)
    from vtkmodules.vtkCommonCore import vtkSMPTools as _vtkSMPTools
except ImportError as _error:
    raise ImportError(
        "lps needs VTK's Python modules (vtkmodules), which this interpreter (%s) does not have: run it with "
        "/usr/bin/python3 or ParaView's pvpython, which have them (%s)" % (_sys.executable, _error)) from _error

from .vtkLaplacianPyramidFilters import *  # noqa: F401,F403,E402

if "VTK_SMP_BACKEND_IN_USE" not in _os.environ:
    # VTK starts on the Sequential backend: one core.
    _vtkSMPTools.SetBackend("STDThread")
