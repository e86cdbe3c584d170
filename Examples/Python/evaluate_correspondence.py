"""Correspondence accuracy of the χ² matcher, the way the field measures it (Kim, Lipman, Funkhouser 2011).

Same triangulation (vertex i of A corresponds to vertex i of B, as TOSCA poses within a class):
    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/evaluate_correspondence.py A.off B.off

Independently re-meshed poses (NAME_r.off with NAME_r.parents beside it), geodesics on the original B:
    ... evaluate_correspondence.py A_r.off B_r.off --remeshed --original-b B.off

300 source vertices of A (seed 0; re-meshed: among A_r's vertices that are original vertices), each predicted as
its top-1 χ² candidate on B. Error = geodesic distance on B (Dijkstra over mesh edges) between the prediction and
the truth, divided by sqrt(area of B); re-meshed, a prediction with parents (u, v) scores (d(i,u) + d(i,v)) / 2.
Prints, per descriptor (Context 3DLPS, 3DLPS, HKS, WKS, all with the product's defaults), the mean error and the
fraction of sources within 0.025, 0.05, 0.1 and 0.25. No parameter is tuned per pair.
"""
import argparse
import os
import sys

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra
from vtkmodules.util.numpy_support import vtk_to_numpy

from lps import (vtkContextSignature, vtkHeatKernelSignature, vtkLaplacianPyramidSignature, vtkOFFMeshReader,
                 vtkSignatureMatcher, vtkWaveKernelSignature)

THRESHOLDS = (0.025, 0.05, 0.1, 0.25)
DESCRIPTORS = ("ContextLPS", "LPS", "HKS", "WKS")


def read(path):
    reader = vtkOFFMeshReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetOutput().GetNumberOfPoints() == 0:
        sys.exit(f"cannot read {path}")
    return reader.GetOutput()


def with_descriptors(mesh):
    """The mesh with LPS, ContextLPS, HKS and WKS point arrays (product defaults)."""
    lps = vtkLaplacianPyramidSignature()
    lps.SetRobust(False)  # the paper's mode (Robust is the default)
    lps.SetInputData(mesh)
    context = vtkContextSignature()
    context.SetRobust(False)  # the paper's mode (Robust is the default)
    context.SetInputConnection(lps.GetOutputPort())
    context.Update()
    out = context.GetOutput()
    for spectral in (vtkHeatKernelSignature(), vtkWaveKernelSignature()):
        spectral.SetInputData(mesh)
        spectral.Update()
        name = "HKS" if isinstance(spectral, vtkHeatKernelSignature) else "WKS"
        out.GetPointData().AddArray(spectral.GetOutput().GetPointData().GetArray(name))
    return out


def predict(source, target, sources, array):
    """Top-1 χ² candidate on target for each source vertex, with the product's matcher."""
    matcher = vtkSignatureMatcher()
    matcher.SetInputData(0, target)
    matcher.SetInputData(1, source)
    matcher.SetInputArrayToProcess(0, 0, 0, 0, array)
    matcher.SetNumberOfCandidates(1)
    for s in sources:
        matcher.AddSourcePointId(int(s))
    matcher.Update()
    candidates = matcher.GetOutput(1).GetPointData()
    predicted = vtk_to_numpy(candidates.GetArray("PointId"))
    assert len(predicted) == len(sources)
    return predicted


def edge_graph_and_area(mesh):
    points = vtk_to_numpy(mesh.GetPoints().GetData())
    polys = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    i = np.concatenate([polys[:, 0], polys[:, 1], polys[:, 2]])
    j = np.concatenate([polys[:, 1], polys[:, 2], polys[:, 0]])
    lengths = np.linalg.norm(points[i] - points[j], axis=1)
    n = len(points)
    # Each undirected edge once (an interior edge appears in two triangles): keep the first occurrence.
    keys = np.minimum(i, j) * n + np.maximum(i, j)
    _, first = np.unique(keys, return_index=True)
    graph = coo_matrix((lengths[first], (np.minimum(i, j)[first], np.maximum(i, j)[first])), shape=(n, n)).tocsr()
    area = 0.5 * np.linalg.norm(np.cross(points[polys[:, 1]] - points[polys[:, 0]],
                                         points[polys[:, 2]] - points[polys[:, 0]]), axis=1).sum()
    return graph, area


def parents_of(path):
    return np.loadtxt(os.path.splitext(path)[0] + ".parents", dtype=np.int64).reshape(-1, 2)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("--remeshed", action="store_true", help="A and B are NAME_r.off meshes with .parents files")
    parser.add_argument("--original-b", help="the original B (geodesics are measured on it); with --remeshed")
    parser.add_argument("--samples", type=int, default=300)
    args = parser.parse_args()

    mesh_a, mesh_b = read(args.a), read(args.b)
    rng = np.random.default_rng(0)
    if args.remeshed:
        if not args.original_b:
            sys.exit("--remeshed needs --original-b")
        parents_a, parents_b = parents_of(args.a), parents_of(args.b)
        originals = np.flatnonzero(parents_a[:, 0] == parents_a[:, 1])
        sources = rng.choice(originals, size=min(args.samples, len(originals)), replace=False)
        truth = parents_a[sources, 0]
        graph, area = edge_graph_and_area(read(args.original_b))
    else:
        sources = rng.choice(mesh_a.GetNumberOfPoints(), size=args.samples, replace=False)
        truth = sources
        graph, area = edge_graph_and_area(mesh_b)
    distances = dijkstra(graph, directed=False, indices=truth)  # one row per source

    described_a, described_b = with_descriptors(mesh_a), with_descriptors(mesh_b)
    label = os.path.basename(args.a) + " -> " + os.path.basename(args.b)
    print(f"{label}: {len(sources)} sources, sqrt(area B) = {np.sqrt(area):.4g}")
    for descriptor in DESCRIPTORS:
        predicted = predict(described_a, described_b, sources, descriptor)
        rows = np.arange(len(sources))
        if args.remeshed:
            u, v = parents_b[predicted, 0], parents_b[predicted, 1]
            error = (distances[rows, u] + distances[rows, v]) / 2.0
        else:
            error = distances[rows, predicted]
        error = error / np.sqrt(area)
        fractions = "  ".join(f"<={t}: {np.mean(error <= t):5.1%}" for t in THRESHOLDS)
        print(f"  {descriptor:10s} mean error {error.mean():.4f}  {fractions}")


if __name__ == "__main__":
    main()
