"""vtkMeshFileReader from Python: a truncated binary PLY (which aborts the interpreter through VTK's own
vtkPLYReader), a text file named .ply and a cut binary STL give one error and an empty output; good files of
every format read with their counts."""
import os
import sys
import tempfile

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkIOGeometry import vtkSTLWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter

import lps

failures = []
data = os.environ["LPS_TEST_DATA"]
temp = tempfile.mkdtemp(prefix="mesh_file_reader_")

off = lps.vtkOFFMeshReader()
off.SetFileName(os.path.join(data, "bunny_npm.off"))
off.Update()
bunny = off.GetOutput()
good = {}
for extension, writer in ((".ply", vtkPLYWriter()), (".stl", vtkSTLWriter())):
    good[extension] = os.path.join(temp, "bunny" + extension)
    writer.SetFileName(good[extension])
    writer.SetFileTypeToBinary()
    writer.SetInputData(bunny)
    writer.Write()


def read(path):
    """(points, polygons, the errors reported) of vtkMeshFileReader on path."""
    errors = []

    @calldata_type(VTK_STRING)
    def on_error(caller, event, message):
        errors.append(message)

    reader = lps.vtkMeshFileReader()
    reader.AddObserver(vtkCommand.ErrorEvent, on_error)
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput().GetNumberOfPoints(), reader.GetOutput().GetNumberOfPolys(), errors


for extension, path in good.items():
    points, polys, errors = read(path)
    if polys != bunny.GetNumberOfPolys() or errors:
        failures.append(f"good {extension}: {points} points, {polys} polygons, errors {errors}")
points, polys, errors = read(os.path.join(data, "bunny_npm.off"))
if points != bunny.GetNumberOfPoints() or errors:
    failures.append(f"good .off: {points} points, errors {errors}")

broken = {
    "truncated.ply": open(good[".ply"], "rb").read()[:3000],
    "text.ply": b"this is not a mesh\n" * 20,
    "truncated.stl": open(good[".stl"], "rb").read()[:5000],
}
for name, content in broken.items():
    path = os.path.join(temp, name)
    with open(path, "wb") as f:
        f.write(content)
    points, polys, errors = read(path)
    if points or polys or len(errors) != 1 or name not in (errors[0] or ""):
        failures.append(f"{name}: {points} points, {polys} polygons, errors {errors}")
points, polys, errors = read(os.path.join(temp, "missing.ply"))
if points or len(errors) != 1 or "does not exist" not in (errors[0] or ""):
    failures.append(f"missing file: errors {errors}")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("mesh file reader ok")
