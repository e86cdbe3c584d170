"""Same-mesh symmetric matching: the share of sources whose first candidate lies within 0.05 sqrt(area) of the mirror
point, for the paper's context, the robust context with the source's own handedness and with its mirror image.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/evaluate_symmetric_matching.py MESH AXIS

AXIS (0, 1, 2): the coordinate the mesh is mirror-symmetric in, about the middle of its bounding box (cow 2,
camel 0, triceratops 2, homer 0, the bundled wolf0 0). Sources: up to 100 random vertices 0.1 sqrt(area) or more
from the plane; the mirror point is the vertex nearest to the reflection.
"""
import sys, numpy as np, lps
from vtkmodules.util.numpy_support import vtk_to_numpy
path = sys.argv[1]; axis = int(sys.argv[2])
r = lps.vtkMeshFileReader(); r.SetFileName(path); r.Update()
mesh = r.GetOutput()
P = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
c = 0.5 * (P[:, axis].min() + P[:, axis].max())
from vtkmodules.vtkFiltersCore import vtkMassProperties, vtkTriangleFilter
t = vtkTriangleFilter(); t.SetInputData(mesh); mp = vtkMassProperties(); mp.SetInputConnection(t.GetOutputPort()); mp.Update()
tol = 0.05 * np.sqrt(mp.GetSurfaceArea())
Q = P.copy(); Q[:, axis] = 2 * c - Q[:, axis]
def mirror_of(i):
    return int(np.argmin(((P - Q[i]) ** 2).sum(1)))
rng = np.random.default_rng(1)
sources = [i for i in rng.choice(len(P), 200, replace=False) if abs(P[i, axis] - c) > 2 * tol][:100]
def run(robust, mirror):
    s = lps.vtkLaplacianPyramidSignature(); s.SetInputData(mesh); s.SetRobust(robust)
    cx = lps.vtkContextSignature(); cx.SetInputConnection(s.GetOutputPort()); cx.SetRobust(robust); cx.Update()
    ctx = cx.GetOutput()
    hits = near = 0
    for i in sources:
        m = lps.vtkSignatureMatcher(); m.SetInputData(ctx); m.SetSourcePointId(int(i)); m.SetMirrorHandedness(mirror); m.Update()
        cand = m.GetOutput(1)
        if cand.GetNumberOfPoints() == 0: continue
        first = int(cand.GetPointData().GetArray("PointId").GetTuple1(0))
        if np.linalg.norm(P[first] - P[mirror_of(i)]) <= tol: hits += 1
        if np.linalg.norm(P[first] - P[i]) <= tol: near += 1
    return hits / len(sources), near / len(sources)
print(path, "sources", len(sources), "mirror accuracy", np.median([np.linalg.norm(P[mirror_of(i)] - Q[i]) for i in sources]) / tol)
for name, robust, mirror in (("paper", False, True), ("robust own handedness", True, False), ("robust mirrored", True, True)):
    print(" ", name, "on mirror %.2f, next to source %.2f" % run(robust, mirror))
