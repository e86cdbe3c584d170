"""LaplacianPyramid: the 3D Laplacian Pyramid Signature (3DLPS) as VTK filters.

    from lps import vtkLaplacianPyramidSignature, vtkOFFMeshReader
"""
import vtkmodules.vtkCommonExecutionModel  # noqa: F401  (the base classes, so the wrapped module can load)

from .vtkLaplacianPyramidFilters import *  # noqa: F401,F403
