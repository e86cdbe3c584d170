"""lps curve: the signature of chosen points over the levels, as CSV on stdout (and -o) and as a plot (--png): the
values are the LPS the signature command writes, one labelled line per point in the project's palette; bad
points, options and a missing display are refused before any work."""
import os
import subprocess

from lps_cli import run
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy

data = os.environ["LPS_TEST_DATA"]
temp = os.path.join(os.environ["LPS_TEST_TEMP"], "cli_curve")
os.makedirs(temp, exist_ok=True)
bunny = os.path.join(data, "bunny_npm.off")
points = [553, 1822, 401]

signature = os.path.join(temp, "bunny_lps.vtp")
run("signature", bunny, "--paper", "-o", signature, "--precision", "double", "--quiet")  # curve's default
reader = vtkXMLPolyDataReader()
reader.SetFileName(signature)
reader.Update()
lps_values = vtk_to_numpy(reader.GetOutput().GetPointData().GetArray("LPS"))

csv_path, png = os.path.join(temp, "curves.csv"), os.path.join(temp, "curves.png")
args = ["curve", bunny, "-o", csv_path, "--png", png, "--size", "640x400"]
for p in points:
    args += ["--point", str(p)]
result = run(*args)
rows = [line.split(",") for line in result.stdout.strip().split("\n")]
assert rows[0] == ["level"] + [f"point_{p}" for p in points], rows[0]
assert len(rows) == 31 and [int(r[0]) for r in rows[1:]] == list(range(1, 31))
for column, p in enumerate(points, start=1):
    for level in range(30):
        value = float(rows[level + 1][column])
        assert abs(value - lps_values[p, level]) <= 1e-9 * max(1.0, abs(lps_values[p, level])), (p, level, value)
with open(csv_path) as f:
    assert f.read() == result.stdout
assert f"lps: wrote {csv_path} (" in result.stderr and f"lps: wrote {png} (" in result.stderr, result.stderr

# The plot: the requested size, and a line in each of the first three palette colours.
image_reader = vtkPNGReader()
image_reader.SetFileName(png)
image_reader.Update()
image = image_reader.GetOutput()
assert image.GetDimensions()[:2] == (640, 400), image.GetDimensions()
pixels = vtk_to_numpy(image.GetPointData().GetScalars())[:, :3]
for rgb in ((31, 119, 180), (255, 127, 14), (44, 160, 44)):
    near = ((abs(pixels.astype(int) - rgb)).sum(axis=1) <= 30).sum()
    assert near > 100, (rgb, near)

# A given --levels, and a signature the mesh already has.
eight = run("curve", bunny, "--point", "5", "--levels", "8").stdout.strip().split("\n")
assert len(eight) == 9, eight
from_file = run("curve", signature, "--point", "553").stdout.strip().split("\n")
assert abs(float(from_file[1].split(",")[1]) - lps_values[553, 0]) <= 1e-9 * lps_values[553, 0]

# Refused before any work: exit 2, nothing written.
never = os.path.join(temp, "never.png")
for bad in (["--point", "99999"], [], ["--point", "x"], ["--point", "1", "--size", "10x10"],
            ["--point", "1", "--levels", "0"]):
    result = run("curve", bunny, *bad, "--png", never, expect=2)
    assert len(result.stderr.strip().split("\n")) == 1, result.stderr
no_display = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
result = subprocess.run([os.environ["LPS_BINARY"], "curve", bunny, "--point", "1", "--png", never],
                        capture_output=True, text=True, env=no_display)
assert result.returncode == 2 and "X display" in result.stderr and result.stdout == "", result.stderr
assert not os.path.exists(never)
missing = run("curve", bunny, "--point", "1", "--array", "HKS", expect=1)
assert "no point array 'HKS'" in missing.stderr, missing.stderr
print("cli curve ok")
