"""lps segment and lps evaluate-segmentation on the bundled Princeton cup: the .seg file lists the segment of each
face in the OFF file's face order, the picture is written, the metrics are 0 against itself and small against the
human segmentation, and bad input exits non-zero with a message on stderr."""
import os
import sys

from lps_cli import run
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy

lps = os.environ["LPS_BINARY"]
data = os.environ["LPS_TEST_DATA"]
temp = os.environ["LPS_TEST_TEMP"]
os.makedirs(temp, exist_ok=True)
cup = os.path.join(data, "psb_cup_21.off")
human = os.path.join(data, "psb_cup_21_0.seg")


def metrics(text):
    return {line.split()[0]: float(line.split()[1]) for line in text.splitlines() if line.strip()}


vtp, seg, png = (os.path.join(temp, f"cup_segments.{ext}") for ext in ("vtp", "seg", "png"))
out = run("segment", cup, "-n", "2", "-o", vtp, "--seg", seg, "--png", png).stdout
assert "segments 2 " in out, out
assert os.path.getsize(png) > 5000

# The .seg lines are the cell SegmentId of the written mesh, whose polygons are the OFF file's faces in order.
labels = [int(line) for line in open(seg)]
reader = vtkXMLPolyDataReader()
reader.SetFileName(vtp)
reader.Update()
mesh = reader.GetOutput()
cells = vtk_to_numpy(mesh.GetCellData().GetArray("SegmentId"))
assert len(labels) == len(cells) == 30396, (len(labels), len(cells))
assert list(cells) == labels
faces = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
with open(cup) as off:
    lines = off.read().split("\n")
vertices, face_count, _ = map(int, lines[1].split())
file_faces = [list(map(int, lines[2 + vertices + f].split()[1:4])) for f in range(face_count)]
assert (faces == file_faces).all(), "the written faces are not in the file's order"
assert set(labels) == {0, 1} and labels.count(0) > labels.count(1), "labels 0..n-1, 0 the largest"

self_scores = metrics(run("evaluate-segmentation", cup, seg, seg).stdout)
assert all(v == 0.0 for v in self_scores.values()), self_scores
human_scores = metrics(run("evaluate-segmentation", cup, seg, human).stdout)
assert human_scores["rand_index_error"] < 0.15, human_scores  # the handle comes apart from the body
one = metrics(run("evaluate-segmentation", cup, "--baseline", "one", human).stdout)
assert one["rand_index_error"] > human_scores["rand_index_error"], (one, human_scores)

# The paper's literal reading runs too (and is measurably worse on the cup: Documentation/segmentation.md).
literal = os.path.join(temp, "cup_literal.seg")
run("segment", cup, "-n", "2", "-o", os.path.join(temp, "cup_literal.vtp"), "--seg", literal,
    "--exemplars", "maxima", "--merge", "boundary")
literal_scores = metrics(run("evaluate-segmentation", cup, literal, human).stdout)
assert literal_scores["rand_index_error"] > human_scores["rand_index_error"], (literal_scores, human_scores)

# Bad input: a missing file, no triangles, bad counts and options; each exits non-zero with a message.
run("segment", os.path.join(temp, "missing.off"), "-n", "2", "-o", vtp, expect="fail")
with open(os.path.join(temp, "points_only.off"), "w") as f:
    f.write("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
run("segment", os.path.join(temp, "points_only.off"), "-n", "2", "-o", vtp, expect="fail")
run("segment", cup, "-n", "0", "-o", vtp, expect="fail")
run("segment", cup, "-n", "2", "--level", "31", "--paper", "--levels", "30", "-o", vtp, expect="fail")
run("segment", cup, "-n", "2", "--level", "0", "-o", vtp, expect="fail")
run("segment", cup, "-n", "2", "--exemplars", "sideways", "-o", vtp, expect=2)
run("segment", cup, "-o", vtp, expect=2)  # no -n
run("evaluate-segmentation", cup, seg, os.path.join(data, "sphere.off"), expect="fail")  # not a .seg of this mesh
print(f"segment CLI ok: 1-RI vs human {human_scores['rand_index_error']:.3f}, "
      f"literal reading {literal_scores['rand_index_error']:.3f}")
sys.exit(0)
