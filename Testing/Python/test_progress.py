"""Progress that moves with the work: the HKS filter reports the eigensolver's solves, the segmentation filter the
boundary smoothing's expansion moves, in many small steps that only go up, not a jump to 90% and a long wait."""
import os

import lps
from vtkmodules.vtkCommonCore import vtkCommand

data = os.environ["LPS_TEST_DATA"]


def progress_of(algorithm):
    values = []
    algorithm.AddObserver(vtkCommand.ProgressEvent, lambda caller, event: values.append(caller.GetProgress()))
    algorithm.Update()
    return values


reader = lps.vtkOFFMeshReader()
reader.SetFileName(os.path.join(data, "bunny_npm.off"))
hks = lps.vtkHeatKernelSignature()
hks.SetInputConnection(reader.GetOutputPort())
hks.SetNumberOfEigenpairs(40)
values = progress_of(hks)
assert values == sorted(values), values
inside = [v for v in values if 0.1 < v < 0.85]
assert len(inside) >= 20, ("the eigensolver's progress", len(inside), values[:10])

signature = lps.vtkLaplacianPyramidSignature()
signature.SetRobust(False)  # the paper's mode (Robust is the default)
signature.SetInputConnection(reader.GetOutputPort())
signature.SetNumberOfLevels(10)
segmentation = lps.vtkLabelSwopSegmentation()
segmentation.SetInputConnection(signature.GetOutputPort())
segmentation.SetNumberOfSegments(8)
signature.Update()
values = progress_of(segmentation)
assert values == sorted(values), values
inside = [v for v in values if 0.2 < v < 0.9]
assert len(inside) >= 5, ("the boundary smoothing's progress", inside, values)
print(f"progress ok: HKS {len(values)} reports, segmentation {len(inside)} inside the smoothing")
