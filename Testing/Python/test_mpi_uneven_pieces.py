"""Pieces no partitioner makes, under `mpiexec -n 3 pvbatch --symmetric`: ranks 0 and 1 each hold every other
triangle of the bunny (so every vertex is on both, and each holds points its own triangles do not use), rank 2
holds nothing. The 3DLPS → Context → segmentation chain runs distributed (ids generated from the coordinates) and
must give the serial values on every point of the two pieces, and an empty output on rank 2.
Prints "mpi uneven pieces ok" on rank 0."""
import os
import sys

from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController

from lps import vtkContextSignature, vtkLabelSwopSegmentation, vtkLaplacianPyramidSignature, vtkOFFMeshReader


def chain(mesh, controller):
    signature = vtkLaplacianPyramidSignature()
    signature.SetRobust(False)  # the paper's mode (Robust is the default)
    signature.SetController(controller)
    signature.SetNumberOfLevels(8)
    signature.SetInputData(mesh)
    context = vtkContextSignature()
    context.SetRobust(False)  # the paper's mode (Robust is the default)
    context.SetController(controller)
    context.SetNumberOfRings(3)
    context.SetInputConnection(signature.GetOutputPort())
    segmentation = vtkLabelSwopSegmentation()
    segmentation.SetController(controller)
    segmentation.SetLevel(8)
    segmentation.SetNumberOfSegments(3)
    segmentation.SetInputConnection(context.GetOutputPort())
    segmentation.Update()
    return segmentation.GetOutput()


controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId()
assert controller.GetNumberOfProcesses() == 3, "run under mpiexec -n 3"
reader = vtkOFFMeshReader()
reader.SetFileName(os.path.join(os.environ["LPS_TEST_DATA"], "bunny_npm.off"))
reader.Update()
whole = reader.GetOutput()
piece = vtkPolyData()
if rank < 2:
    polys = vtkCellArray()
    for c in range(rank, whole.GetNumberOfCells(), 2):
        polys.InsertNextCell(whole.GetCell(c).GetPointIds())
    piece.SetPoints(whole.GetPoints())
    piece.SetPolys(polys)
result = chain(piece, controller)
serial = chain(whole, None)

worst, differing = 0.0, 0
if rank < 2:
    for name in ("LPS", "ContextLPS"):
        a, b = result.GetPointData().GetArray(name), serial.GetPointData().GetArray(name)
        for k in range(b.GetNumberOfComponents()):
            scale = max(abs(v) for v in b.GetRange(k)) or 1.0
            for i in range(whole.GetNumberOfPoints()):
                worst = max(worst, abs(a.GetComponent(i, k) - b.GetComponent(i, k)) / scale)
    a, b = result.GetPointData().GetArray("SegmentId"), serial.GetPointData().GetArray("SegmentId")
    differing = sum(a.GetValue(i) != b.GetValue(i) for i in range(whole.GetNumberOfPoints()))
elif result.GetNumberOfPoints() != 0:
    differing = -1
send, receive = vtkDoubleArray(), vtkDoubleArray()
for value in (worst, abs(differing)):
    send.InsertNextValue(value)
controller.AllReduce(send, receive, vtkCommunicator.MAX_OP)
worst, differing = receive.GetValue(0), receive.GetValue(1)
if rank == 0:
    print(f"3 ranks, interleaved triangles and an empty rank: largest difference {worst:.1e} of the level's largest "
          f"value, {int(differing)} segment labels differ")
    if not (worst < 1e-9 and differing == 0):
        print("FAILED")
        sys.exit(1)
    print("mpi uneven pieces ok")
