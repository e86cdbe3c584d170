"""Times the 3DLPS and Context on one mesh partitioned over the MPI ranks of pvbatch (the scaling figures of Documentation/distributed.md).

    mpiexec -n N pvbatch --symmetric Examples/Python/mpi_scaling.py [--subdivisions S] [--levels 30] [--rings 10]

Rank 0 makes a geodesic sphere, the icosahedron subdivided S times (10·4^S + 2 vertices; S = 8: 655,362), or reads
--mesh FILE. (A UV sphere is a poor test: at 1M vertices its polar slivers are 1e-5 wide and D3 merged 1,000 of
their points.) D3 (vtkPDistributedDataFilter) partitions it,
and each rank runs the filters on its piece with the MPI controller (one thread per rank: ParaView's VTK uses the
Sequential SMP backend). Prints, from rank 0, the slowest rank's seconds per stage, the halo and the peak memory.
With one rank the filters take their serial path.
"""
import argparse
import resource
import time

from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkFiltersParallelGeometry import vtkPDistributedDataFilter
from vtkmodules.vtkFiltersModeling import vtkLinearSubdivisionFilter
from vtkmodules.vtkFiltersSources import vtkPlatonicSolidSource
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController

from lps import vtkContextSignature, vtkLaplacianPyramidSignature, vtkOFFMeshReader


def reduce(controller, value, operation):
    send, receive = vtkDoubleArray(), vtkDoubleArray()
    send.InsertNextValue(value)
    controller.AllReduce(send, receive, operation)
    return receive.GetValue(0)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--subdivisions", type=int, default=7)
    parser.add_argument("--mesh")
    parser.add_argument("--levels", type=int, default=30)
    parser.add_argument("--rings", type=int, default=10)
    parser.add_argument("--skip-context", action="store_true", help="the 3DLPS only (its memory alone)")
    args = parser.parse_args()
    controller = vtkMultiProcessController.GetGlobalController()
    rank, size = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
    slowest = lambda seconds: reduce(controller, seconds, vtkCommunicator.MAX_OP)
    total = lambda value: reduce(controller, value, vtkCommunicator.SUM_OP)

    mesh = vtkPolyData()
    if rank == 0:
        if args.mesh:
            source = vtkOFFMeshReader()
            source.SetFileName(args.mesh)
        else:
            icosahedron = vtkPlatonicSolidSource()
            icosahedron.SetSolidTypeToIcosahedron()
            source = vtkLinearSubdivisionFilter()
            source.SetInputConnection(icosahedron.GetOutputPort())
            source.SetNumberOfSubdivisions(args.subdivisions)
        source.Update()
        mesh.ShallowCopy(source.GetOutput())
        mesh.GetPointData().Initialize()
        mesh.GetCellData().Initialize()
        if not args.mesh:  # onto the unit sphere
            xyz = vtk_to_numpy(mesh.GetPoints().GetData()).astype("float64")
            xyz /= (xyz ** 2).sum(axis=1, keepdims=True) ** 0.5
            mesh.GetPoints().SetData(numpy_to_vtk(xyz, deep=True))
    start = time.perf_counter()
    if size > 1:
        d3 = vtkPDistributedDataFilter()
        d3.SetController(controller)
        d3.SetInputData(mesh)
        surface = vtkDataSetSurfaceFilter()
        surface.SetInputConnection(d3.GetOutputPort())
        surface.Update()
        piece = vtkPolyData()
        piece.ShallowCopy(surface.GetOutput())
    else:
        piece = mesh
    partition = slowest(time.perf_counter() - start)

    signature = vtkLaplacianPyramidSignature()
    signature.SetRobust(False)  # the paper's mode (Robust is the default)
    signature.SetNumberOfLevels(args.levels)
    signature.SetInputData(piece)
    start = time.perf_counter()
    signature.Update()
    lps_seconds = slowest(time.perf_counter() - start)
    context = vtkContextSignature()
    context.SetRobust(False)  # the paper's mode (Robust is the default)
    context.SetNumberOfRings(args.rings)
    context.SetInputConnection(signature.GetOutputPort())
    start = time.perf_counter()
    if not args.skip_context:
        context.Update()
    context_seconds = slowest(time.perf_counter() - start)
    context_halo = slowest(context.GetHaloVertices() / max(context.GetOwnedVertices(), 1))

    owned = signature.GetOwnedVertices() if size > 1 else piece.GetNumberOfPoints()
    halo = signature.GetHaloVertices() if size > 1 else 0
    vertices = total(owned)
    worst_halo = slowest(halo / max(owned, 1))
    memory = slowest(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0)
    levels = slowest(signature.GetLevelsSeconds())
    build = slowest(signature.GetOperatorBuildSeconds())
    if rank == 0:
        print(f"ranks {size}: {int(vertices)} vertices; partition {partition:.2f} s; 3DLPS {lps_seconds:.2f} s "
              f"(operators {build:.2f} s, {args.levels} levels {levels:.2f} s); Context (nr {args.rings}) "
              f"{context_seconds:.2f} s; halo/owned ≤ {worst_halo:.3f} (3DLPS), {context_halo:.3f} (Context); peak "
              f"memory per rank ≤ {memory:.0f} MiB")


main()
