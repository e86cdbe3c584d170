"""Why G is built once (GaussianWeights = Fixed): compare it with rebuilding G on the smoothed positions at every
level (Updated, the literal reading of the paper), on the Princeton Segmentation Benchmark cup (model 21).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/gaussian_weights_study.py \
        [../shared/data/psb/off/21.off]

Prints, per mode, the median and 99th percentile of |δ| = S at levels 1 and 30 (the 99th also in mean edge lengths).
"""
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

from lps import vtkLaplacianPyramidSignature, vtkOFFMeshReader

path = sys.argv[1] if len(sys.argv) > 1 else "../shared/data/psb/off/21.off"
reader = vtkOFFMeshReader()
reader.SetFileName(path)
reader.Update()
print(f"{path}: {reader.GetOutput().GetNumberOfPoints()} vertices, 30 levels, sigma = mean edge length")

for mode, name in ((vtkLaplacianPyramidSignature.GAUSSIAN_FIXED, "Fixed"),
                   (vtkLaplacianPyramidSignature.GAUSSIAN_UPDATED, "Updated")):
    f = vtkLaplacianPyramidSignature()
    f.SetRobust(False)  # the paper's mode (Robust is the default)
    f.SetInputConnection(reader.GetOutputPort())
    f.SetGaussianWeights(mode)
    f.SetNumberOfLevels(30)
    f.Update()
    out = f.GetOutput()
    n = out.GetNumberOfPoints()
    S = vtk_to_numpy(out.GetPointData().GetArray("LPS")).reshape(n, 30)
    edge = out.GetFieldData().GetArray("LPSSigma").GetValue(0)  # sigma = 1 x mean edge length
    print(f"  {name:8s} level 1:  median |δ| {np.median(S[:, 0]):.3e}  p99 {np.percentile(S[:, 0], 99):.3e}")
    print(f"  {name:8s} level 30: median |δ| {np.median(S[:, 29]):.3e}  p99 {np.percentile(S[:, 29], 99):.3e}"
          f"  (p99 = {np.percentile(S[:, 29], 99) / edge:.2f} mean edge lengths)")
