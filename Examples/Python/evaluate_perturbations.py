"""How well a perturbed copy of a mesh is matched against the original (the kinds of the SHREC 2010 robustness
benchmark), for the default and the robust Context 3DLPS.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/evaluate_perturbations.py \
        [--robust-options "Robust*=..."] MESH.off [MESH.off ...]

Perturbations of each mesh A (seed 0; ē the mean edge length; n the area-weighted vertex normals of A):
    noise 0.2, noise 0.5   every vertex moved along its normal by a Gaussian of σ = 0.2 ē, 0.5 ē
    shot noise             1% of the vertices moved 3 ē along the normal, either way
    holes                  six holes: the triangles with a corner within 0.05 √area (along edges) of six random
                           vertices removed, unused vertices dropped
300 sources (seed 0) among the copy's vertices, each matched to its top-1 χ² candidate on A; error = geodesic
distance on A (Dijkstra over edges) from the candidate to the source's own vertex, over √area(A). Prints the
fraction within 0.05 per mesh, kind and descriptor, and each descriptor's mean over all.
"""
import argparse
import os
import sys

import numpy as np
from scipy.sparse.csgraph import dijkstra
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from evaluate_correspondence import edge_graph_and_area, predict, read  # noqa: E402
from lps import vtkContextSignature, vtkLaplacianPyramidSignature  # noqa: E402

KINDS = ("noise 0.2", "noise 0.5", "shot noise", "holes")
DESCRIPTORS = ("Context", "Context robust")
SOURCES = 300
THRESHOLD = 0.05


def arrays_of(mesh):
    return (vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64),
            vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3).astype(np.int64))


def polydata(points, triangles):
    out = vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points), deep=True))
    out.SetPoints(vtk_points)
    cells = vtkCellArray()
    offsets = np.arange(0, 3 * len(triangles) + 1, 3, dtype=np.int64)
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                  numpy_to_vtkIdTypeArray(np.ascontiguousarray(triangles.reshape(-1)), deep=True))
    out.SetPolys(cells)
    return out


def vertex_normals(points, triangles):
    normals = np.zeros_like(points)
    cross = np.cross(points[triangles[:, 1]] - points[triangles[:, 0]], points[triangles[:, 2]] - points[triangles[:, 0]])
    for k in range(3):
        np.add.at(normals, triangles[:, k], cross)
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    return normals / np.where(length > 0, length, 1.0)


def perturbed(points, triangles, kind, graph, area, rng):
    """(points, triangles, original vertex of each copy vertex)."""
    edges = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    mean_edge = np.linalg.norm(points[edges[:, 0]] - points[edges[:, 1]], axis=1).mean()
    normals = vertex_normals(points, triangles)
    n = len(points)
    if kind.startswith("noise"):
        sigma = float(kind.split()[1]) * mean_edge
        return points + normals * rng.normal(0.0, sigma, size=(n, 1)), triangles, np.arange(n)
    if kind == "shot noise":
        moved = rng.choice(n, size=max(1, n // 100), replace=False)
        out = points.copy()
        out[moved] += normals[moved] * (3.0 * mean_edge) * rng.choice([-1.0, 1.0], size=(len(moved), 1))
        return out, triangles, np.arange(n)
    centres = rng.choice(n, size=6, replace=False)
    near = np.isfinite(dijkstra(graph, directed=False, indices=centres, limit=0.05 * np.sqrt(area))).any(axis=0)
    kept_triangles = triangles[~near[triangles].any(axis=1)]
    used = np.unique(kept_triangles)
    index = -np.ones(n, dtype=np.int64)
    index[used] = np.arange(len(used))
    return points[used], index[kept_triangles], used


def contexts(mesh, robust, robust_options):
    signature = vtkLaplacianPyramidSignature()
    signature.SetRobust(robust)
    context = vtkContextSignature()
    context.SetRobust(robust)
    for setting in robust_options if robust else ():
        name, value = setting.split("=")
        target = signature if name.startswith("signature.") else context
        getattr(target, "Set" + name.split(".", 1)[1])(int(value) if value.lstrip("-").isdigit() else float(value))
    signature.SetInputData(mesh)
    context.SetInputConnection(signature.GetOutputPort())
    context.Update()
    out = vtkPolyData()
    out.ShallowCopy(context.GetOutput())
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("meshes", nargs="+")
    parser.add_argument("--robust-option", action="append", default=[],
                        help="signature.NAME=VALUE or context.NAME=VALUE set on the robust filters (a study)")
    args = parser.parse_args()
    scores = {d: [] for d in DESCRIPTORS}
    print(f"fraction of {SOURCES} sources within {THRESHOLD} sqrt(area) of their own vertex, top-1 chi-square")
    print(f"{'mesh':<16}{'vertices':>9}  {'kind':<12}" + "".join(f"{d:>16}" for d in DESCRIPTORS))
    for path in args.meshes:
        original = read(path)
        points, triangles = arrays_of(original)
        graph, area = edge_graph_and_area(original)
        described = {d: contexts(original, d.endswith("robust"), args.robust_option) for d in DESCRIPTORS}
        for k, kind in enumerate(KINDS):
            rng = np.random.default_rng(k)
            copy_points, copy_triangles, origin = perturbed(points, triangles, kind, graph, area, rng)
            copy = polydata(copy_points, copy_triangles)
            sources = np.random.default_rng(0).choice(len(copy_points), size=min(SOURCES, len(copy_points)),
                                                      replace=False)
            truth = origin[sources]
            geodesic = dijkstra(graph, directed=False, indices=truth)
            row = []
            for d in DESCRIPTORS:
                copy_described = contexts(copy, d.endswith("robust"), args.robust_option)
                predicted = predict(copy_described, described[d], sources, "ContextLPS")
                error = geodesic[np.arange(len(sources)), predicted] / np.sqrt(area)
                fraction = float(np.mean(error <= THRESHOLD))
                scores[d].append(fraction)
                row.append(fraction)
            name = os.path.splitext(os.path.basename(path))[0]
            print(f"{name:<16}{len(points):>9}  {kind:<12}" + "".join(f"{v:>16.2f}" for v in row), flush=True)
    print(f"{'mean':<16}{'':>9}  {'':<12}" + "".join(f"{np.mean(scores[d]):>16.3f}" for d in DESCRIPTORS))


if __name__ == "__main__":
    main()
