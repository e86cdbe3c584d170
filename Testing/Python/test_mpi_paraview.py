"""The plugin's proxies under ParaView's own distributed engine: `mpiexec -n 2 pvbatch` (the script runs on rank 0,
the pipeline on every rank, as with pvserver and the GUI client). The bundled mesh is read by the plugin's reader
(on rank 0), partitioned by D3, turned back into polydata by ExtractSurface, and the 3DLPS and Context proxies run
on the pieces. The result, fetched to the client, must equal the serial filters' on the whole mesh, point by point
(matched by coordinates). Prints "paraview mpi ok".
"""
import os

from paraview import servermanager
from paraview.simple import D3, ExtractSurface, LoadPlugin, OpenDataFile, ProcessIdScalars

LoadPlugin(os.environ["LPS_PLUGIN"], remote=False, ns=globals())
import lps  # noqa: E402 (after the plugin: the same library)

LEVELS, RINGS = 10, 3
reader = OpenDataFile(os.path.join(os.environ["LPS_TEST_DATA"], "bunny_npm.off"))
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
assert ranks == 2, f"run under mpiexec -n 2 (got {ranks} process)"
pieces = ExtractSurface(Input=ProcessIdScalars(Input=D3(Input=reader)))
# The proxies' default, the robust signature: the mesh gathered onto one rank, computed there, sent back.
robust = LaplacianPyramidSignature(Input=pieces)  # noqa: F821 (defined by LoadPlugin)
robust.UpdatePipeline()
robust_distributed = servermanager.Fetch(robust)
signature = LaplacianPyramidSignature(Input=pieces, Robust=0)  # noqa: F821 (the paper's)
signature.NumberOfLevels = LEVELS
context = ContextSignature(Input=signature, Robust=0)  # noqa: F821
context.NumberOfRings = RINGS
context.UpdatePipeline()
distributed = servermanager.Fetch(context)  # the pieces appended on the client

# The serial reference, with the VTK filters in this process.
whole = servermanager.Fetch(reader)
serial_signature = lps.vtkLaplacianPyramidSignature()
serial_signature.SetRobust(False)  # the paper's mode (Robust is the default)
serial_signature.SetController(None)
serial_signature.SetNumberOfLevels(LEVELS)
serial_signature.SetInputData(whole)
serial_context = lps.vtkContextSignature()
serial_context.SetRobust(False)  # the paper's mode (Robust is the default)
serial_context.SetController(None)
serial_context.SetNumberOfRings(RINGS)
serial_context.SetInputConnection(serial_signature.GetOutputPort())
serial_context.Update()
serial = serial_context.GetOutput()
robust_serial = lps.vtkLaplacianPyramidSignature()
robust_serial.SetController(None)
robust_serial.SetInputData(whole)
robust_serial.Update()

where = {serial.GetPoint(i): i for i in range(serial.GetNumberOfPoints())}
owners = distributed.GetPointData().GetArray("ProcessId")
assert owners is not None and owners.GetRange() == (0.0, 1.0), "D3 did not spread the mesh over both ranks"
worst = 0.0
for name in ("LPS", "ContextLPS"):
    a, b = distributed.GetPointData().GetArray(name), serial.GetPointData().GetArray(name)
    assert a is not None, f"{name} missing from the distributed output"
    scale = [max(abs(v) for v in b.GetRange(c)) for c in range(b.GetNumberOfComponents())]
    for k in range(distributed.GetNumberOfPoints()):
        i = where[distributed.GetPoint(k)]
        for c in range(b.GetNumberOfComponents()):
            worst = max(worst, abs(a.GetComponent(k, c) - b.GetComponent(i, c)) / scale[c])
print(f"pvbatch on 2 ranks through D3: {distributed.GetNumberOfPoints()} points (boundary copies included) of "
      f"{serial.GetNumberOfPoints()}; largest difference from the serial run {worst:.1e} of the level's largest value")
assert worst < 1e-9, worst
a, b = robust_distributed.GetPointData().GetArray("LPS"), robust_serial.GetOutput().GetPointData().GetArray("LPS")
assert a is not None and a.GetNumberOfComponents() == 32, "the robust LPS is missing from the distributed output"
scale = [max(abs(v) for v in b.GetRange(c)) or 1.0 for c in range(b.GetNumberOfComponents())]
robust_worst = max(abs(a.GetComponent(k, c) - b.GetComponent(where[robust_distributed.GetPoint(k)], c)) / scale[c]
                   for k in range(robust_distributed.GetNumberOfPoints()) for c in range(b.GetNumberOfComponents()))
print(f"the robust default on 2 ranks: largest difference from the serial run {robust_worst:.1e} of the level's "
      f"largest value")
assert robust_worst < 1e-9, robust_worst
print("paraview mpi ok")
