"""Same-mesh symmetric matching in the robust mode: the handedness values tell a point from its mirror twin by
design, so on the same mesh the matcher compares each source's mirror image (χ⁺ and χ⁻ of every scale swapped).
On the bundled TOSCA wolf (mirror-symmetric across x = its centre) the first candidate is then the mirror point for
nearly every source away from the plane, and never a neighbour of the source; with the source's own handedness it
is not."""
import os

import numpy as np
import lps
from lps_cli import run
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

data = os.environ["LPS_TEST_DATA"]
temp = os.path.join(os.environ["LPS_TEST_TEMP"], "symmetric_matching")
os.makedirs(temp, exist_ok=True)
wolf = os.path.join(data, "wolf0.off")
context_path = os.path.join(temp, "wolf_robust_context.vtp")
run("context", wolf, "--robust", "-o", context_path, "--quiet")
reader = vtkXMLPolyDataReader()
reader.SetFileName(context_path)
reader.Update()
mesh = reader.GetOutput()
P = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
centre = 0.5 * (P[:, 0].min() + P[:, 0].max())
mirrored = P.copy()
mirrored[:, 0] = 2 * centre - mirrored[:, 0]
extent = np.linalg.norm(np.ptp(P, axis=0))
tolerance = 0.02 * extent
sources = [i for i in range(0, len(P), 97) if abs(P[i, 0] - centre) > 2 * tolerance]


def first_candidates(mirror):
    firsts = []
    for source in sources:
        matcher = lps.vtkSignatureMatcher()
        matcher.SetInputData(mesh)
        matcher.SetSourcePointId(source)
        matcher.SetMirrorHandedness(mirror)
        matcher.Update()
        firsts.append(int(matcher.GetOutput(1).GetPointData().GetArray("PointId").GetTuple1(0)))
    return firsts


def scores(firsts):
    on_mirror = near_source = 0
    for source, first in zip(sources, firsts):
        mirror = int(np.argmin(((P - mirrored[source]) ** 2).sum(axis=1)))
        on_mirror += np.linalg.norm(P[first] - P[mirror]) <= tolerance
        near_source += np.linalg.norm(P[first] - P[source]) <= tolerance
    return on_mirror / len(sources), near_source / len(sources)


assert len(sources) >= 20, len(sources)
mirror_hits, mirror_near = scores(first_candidates(True))
own_hits, own_near = scores(first_candidates(False))
assert mirror_hits >= 0.9 and mirror_near == 0.0, (mirror_hits, mirror_near)
assert own_hits < mirror_hits - 0.3, (own_hits, mirror_hits)
# The CLI's default is the mirror image; --handedness own is the switch.
table = run("match", context_path, "--point", str(sources[0]), "-o", os.path.join(temp, "m.vtp"), "--quiet").stdout
assert int(table.split("\n")[1].split(",")[1]) == first_candidates(True)[0], table
run("match", context_path, "--point", str(sources[0]), "--handedness", "own", "-o", os.path.join(temp, "m.vtp"),
    "--quiet")
run("match", context_path, "--point", "1", "--handedness", "left", "-o", os.path.join(temp, "m.vtp"), expect=2)
print(f"symmetric matching ok: {len(sources)} sources, first candidate on the mirror point {mirror_hits:.2f} "
      f"(own handedness {own_hits:.2f}), next to the source {mirror_near:.2f}")
