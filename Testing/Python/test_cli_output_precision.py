"""Output size: lps writes the signature arrays (LPS, ContextLPS, HKS, WKS) in single precision by default, half the
file, and the matcher finds the same candidates from such a file as from full precision; --precision double keeps
every bit; every 'wrote' line gives the file's size."""
import os
import re

from lps_cli import run
from vtkmodules.vtkIOLegacy import vtkPolyDataReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

data = os.environ["LPS_TEST_DATA"]
temp = os.path.join(os.environ["LPS_TEST_TEMP"], "output_precision")
os.makedirs(temp, exist_ok=True)
bunny = os.path.join(data, "bunny_npm.off")


def read(path):
    reader = vtkPolyDataReader() if path.endswith(".vtk") else vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def wrote_size(stderr, path):
    """The size a 'wrote' line gives for path, in bytes."""
    match = re.search(re.escape(path) + r" \(([0-9.]+) (bytes|kB|MB|GB)[;)]", stderr)
    assert match, f"no size in the 'wrote' line of {path}:\n{stderr}"
    return float(match.group(1)) * {"bytes": 1, "kB": 1e3, "MB": 1e6, "GB": 1e9}[match.group(2)]


def candidate_ids(table):
    """The point ids of match's CSV table, in rank order."""
    return [line.split(",")[1] for line in table.strip().split("\n")[1:]]


single, double = os.path.join(temp, "context_single.vtp"), os.path.join(temp, "context_double.vtp")
# The paper's mode, whose arrays are computed in double precision (the robust ContextLPS is single either way).
result = run("context", bunny, "--paper", "-o", single)
assert abs(wrote_size(result.stderr, single) - os.path.getsize(single)) <= 0.02 * os.path.getsize(single), result.stderr
assert "single precision" in result.stderr, result.stderr
run("context", bunny, "--paper", "-o", double, "--precision", "double", "--quiet")
for name in ("LPS", "ContextLPS"):
    assert read(single).GetPointData().GetArray(name).GetDataTypeAsString() == "float", name
    assert read(double).GetPointData().GetArray(name).GetDataTypeAsString() == "double", name
ratio = os.path.getsize(single) / os.path.getsize(double)
assert ratio < 0.55, ratio  # the two descriptor arrays are nearly the whole file
# The geometry keeps full precision.
assert read(single).GetPoints().GetData().GetDataTypeAsString() == read(double).GetPoints().GetData().GetDataTypeAsString()

# The same candidates from either file: the same mesh (31 sources) and across meshes.
for point in range(0, 1839, 61):
    ids = []
    for path in (single, double):
        table = run("match", path, "--point", str(point), "-k", "5", "-o", os.path.join(temp, "m.vtp"), "--quiet")
        ids.append(candidate_ids(table.stdout))
    assert ids[0] == ids[1], (point, ids)
wolves = [os.path.join(temp, f"wolf{i}_context.vtp") for i in (0, 1)]
for i, path in enumerate(wolves):
    run("context", os.path.join(data, f"wolf{i}.off"), "-o", path, "--quiet")
for point in (0, 1000, 2000, 3000):
    a = run("match", wolves[1], "--source", wolves[0], "--point", str(point), "-o", os.path.join(temp, "m.vtp"),
            "--quiet").stdout
    b = run("match", os.path.join(data, "wolf1.off"), "--source", os.path.join(data, "wolf0.off"), "--point",
            str(point), "-o", os.path.join(temp, "m.vtp"), "--quiet").stdout
    assert candidate_ids(a) == candidate_ids(b), (a, b)

# .vtk and the spectral signatures too; --precision is checked.
legacy = os.path.join(temp, "signature.vtk")
run("signature", bunny, "--paper", "--levels", "5", "-o", legacy, "--quiet")
assert read(legacy).GetPointData().GetArray("LPS").GetDataTypeAsString() == "float"
hks = os.path.join(temp, "hks.vtp")
run("hks", bunny, "--eigenpairs", "20", "--times", "8", "-o", hks, "--quiet")
assert read(hks).GetPointData().GetArray("HKS").GetDataTypeAsString() == "float"
bad = run("signature", bunny, "-o", os.path.join(temp, "never.vtp"), "--precision", "half", expect=2)
assert "--precision expects single|double" in bad.stderr, bad.stderr
assert not os.path.exists(os.path.join(temp, "never.vtp"))
print("cli output precision ok: single/double size ratio %.3f" % ratio)
