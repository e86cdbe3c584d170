"""The .vtp files of every libexpat of Debian 12.

Debian's security update of libexpat1 (2.5.0-1+deb12u2 and later) made VTK 9.2's XML reader, and so ParaView 5.11,
reject appended data ("not well-formed (invalid token)"). Two promises, checked against the libexpat this machine
has (the set-up keeps it at Debian's current version):
1. others' files in every layout VTK's writer makes (appended raw and base64, compressed or not, inline binary,
   ascii) read back through the project: lps.vtkExpatSafeXMLPolyDataReader, lps.vtkMeshFileReader and the CLI;
2. every kind of .vtp the project writes (the CLI's fast writer, VTK's writer where the fast one declines, every
   command's outputs) reads back through plain VTK's vtkXMLPolyDataReader, and none has an <AppendedData> section.
"""
import os
import subprocess

import lps
from lps_cli import run
from vtkmodules.vtkCommonCore import vtkCommand, vtkDoubleArray, vtkStringArray
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

data = os.environ["LPS_TEST_DATA"]
temp = os.path.join(os.environ["LPS_TEST_TEMP"], "vtp_files")
os.makedirs(temp, exist_ok=True)
bunny = os.path.join(data, "bunny_npm.off")
expat = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "libexpat1"], capture_output=True, text=True).stdout
print(f"libexpat1 {expat or '(unknown)'}; reparse deferral turned off by the project's reader: "
      f"{bool(lps.vtkExpatSafeXMLPolyDataReader.GetReparseDeferralDisabled())}")


def read_with(reader, path):
    """(mesh, errors) of reader on path; errors are the messages of its ErrorEvents."""
    errors = []
    reader.AddObserver(vtkCommand.ErrorEvent, lambda caller, event: errors.append(event))
    reader.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda caller, event: errors.append(event))
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput(), errors


def sphere():
    source = vtkSphereSource()
    source.SetThetaResolution(60)
    source.SetPhiResolution(60)
    source.Update()
    mesh = source.GetOutput()
    values = vtkDoubleArray()
    values.SetName("Height")
    for i in range(mesh.GetNumberOfPoints()):
        values.InsertNextValue(mesh.GetPoint(i)[2])
    mesh.GetPointData().AddArray(values)
    return mesh


# (1) Others' files. Plain VTK reads the appended ones only where libexpat has no deferral; the project's readers
# read every one.
mesh = sphere()
layouts = {
    "appended_raw_zlib": lambda w: None,  # vtkXMLPolyDataWriter's default, as ParaView saves
    "appended_raw": lambda w: w.SetCompressorTypeToNone(),
    "appended_base64_lz4": lambda w: (w.EncodeAppendedDataOn(), w.SetCompressorTypeToLZ4()),
    "inline_binary": lambda w: w.SetDataModeToBinary(),
    "ascii": lambda w: w.SetDataModeToAscii(),
}
plain_failed = []
for layout, configure in layouts.items():
    path = os.path.join(temp, f"sphere_{layout}.vtp")
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(mesh)
    writer.SetFileName(path)
    configure(writer)
    assert writer.Write() == 1, layout
    for reader in (lps.vtkExpatSafeXMLPolyDataReader(), lps.vtkMeshFileReader()):
        out, errors = read_with(reader, path)
        assert not errors and out.GetNumberOfPoints() == mesh.GetNumberOfPoints(), (layout, reader, errors)
        assert out.GetNumberOfPolys() == mesh.GetNumberOfPolys(), (layout, reader)
        height = out.GetPointData().GetArray("Height")
        assert height is not None and abs(height.GetValue(7) - mesh.GetPoint(7)[2]) < 1e-12, (layout, reader)
    out, errors = read_with(vtkXMLPolyDataReader(), path)
    if errors or out.GetNumberOfPoints() != mesh.GetNumberOfPoints():
        plain_failed.append(layout)
    run("signature", path, "--paper", "--levels", "3", "-o", os.path.join(temp, f"sphere_{layout}_lps.vtp"), "--quiet")
print("plain vtkXMLPolyDataReader fails on:", ", ".join(plain_failed) or "none")
# Where plain VTK fails, it is the appended layouts only, and the project's reader is the one that turns the
# deferral off (on an expat without it, plain VTK fails on nothing).
assert all(layout.startswith("appended") for layout in plain_failed), plain_failed
assert not plain_failed or lps.vtkExpatSafeXMLPolyDataReader.GetReparseDeferralDisabled() == 1

# (2) Every kind of .vtp the project writes, read back by plain VTK.
written = {}


def output(name):
    written[name] = os.path.join(temp, name + ".vtp")
    return written[name]


run("signature", bunny, "--paper", "-o", output("signature"), "--quiet")
run("signature", bunny, "--robust", "-o", output("signature_robust"), "--quiet")
run("context", bunny, "--paper", "-o", output("context"), "--quiet")
run("context", bunny, "--robust", "-o", output("context_robust"), "--quiet")
run("match", bunny, "--point", "100", "-o", output("match"), "--quiet")
run("segment", bunny, "-n", "4", "-o", output("segment"), "--quiet")
run("bestview", bunny, "-o", os.path.join(temp, "bestview.png"), "--vtp", output("bestview_mesh"),
    "--views-vtp", output("bestview_views"), "--quiet")
# A string array makes the fast writer decline: VTK's writer writes the file.
with_strings = sphere()
labels = vtkStringArray()
labels.SetName("Source")
labels.InsertNextValue("a sphere")
with_strings.GetFieldData().AddArray(labels)
strings_in = os.path.join(temp, "sphere_strings.vtk")
from vtkmodules.vtkIOLegacy import vtkPolyDataWriter  # noqa: E402

legacy = vtkPolyDataWriter()
legacy.SetInputData(with_strings)
legacy.SetFileName(strings_in)
legacy.Write()
run("signature", strings_in, "--paper", "--levels", "3", "-o", output("vtk_writer"), "--quiet")
batch = os.path.join(temp, "batch")
os.makedirs(os.path.join(batch, "in"), exist_ok=True)
with open(bunny) as source, open(os.path.join(batch, "in", "bunny.off"), "w") as copy:
    copy.write(source.read())
run("batch", os.path.join(batch, "in"), "-o", os.path.join(batch, "out"), "--steps", "signature,context,segment", "-n", "4",
    "--quiet")
written["batch"] = os.path.join(batch, "out", "bunny.vtp")

for name, path in written.items():
    with open(path, "rb") as f:
        content = f.read()
    assert b"<AppendedData" not in content, f"{name}: {path} has appended data"
    out, errors = read_with(vtkXMLPolyDataReader(), path)
    assert not errors and out.GetNumberOfPoints() > 0, (name, path, errors)
    assert out.GetPointData().GetNumberOfArrays() + out.GetCellData().GetNumberOfArrays() > 0 or \
        name == "bestview_views", name
strings = read_with(vtkXMLPolyDataReader(), written["vtk_writer"])[0].GetFieldData().GetAbstractArray("Source")
assert strings is not None and strings.GetValue(0) == "a sphere"
print(f"vtp files ok: {len(layouts)} layouts of VTK's writer read by the project, {len(written)} kinds of the "
      "project's files read by plain VTK")
