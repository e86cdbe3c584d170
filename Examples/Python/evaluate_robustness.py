"""How much each descriptor depends on the triangulation, and what that does to correspondence (TOSCA).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/evaluate_robustness.py [DATA_DIR]

DATA_DIR (default ../shared/data) holds tosca/ and tosca_remeshed/. One pair per class: wolf0 -> wolf1,
centaur0 -> centaur1, cat0 -> cat1, horse0 -> horse5. Descriptors, product defaults each: Context 3DLPS (default),
Context 3DLPS robust (vtkLaplacianPyramidSignature and vtkContextSignature with Robust on), raw 3DLPS, HKS, WKS.

(a) stability: per shape A, the relative L2 difference sqrt(sum |d_A(u) - d_copy(j)|^2 / sum |d_A(u)|^2) over the
    vertices j of the copy (A_r, A_r2) that are original vertices u of A (parents u = v).
(b) correspondence, as evaluate_correspondence.py: 300 sources (seed 0), top-1 chi-square candidate, geodesic error
    on the original B divided by sqrt(area B); pairs A -> B (same triangulation), A_r -> B_r (re-meshed) and
    A_r -> B_r2 (across resolutions, B_r2 about 4x coarser).
(c) seconds of each descriptor on A (the filters' Update, signature included), against WKS with K = 100
    (--timing-only: this table alone).
"""
import os
import sys
import time

import numpy as np
from scipy.sparse.csgraph import dijkstra
from vtkmodules.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from evaluate_correspondence import edge_graph_and_area, parents_of, predict, read  # noqa: E402
from lps import (vtkContextSignature, vtkHeatKernelSignature, vtkLaplacianPyramidSignature,  # noqa: E402
                 vtkWaveKernelSignature)

PAIRS = (("wolf0", "wolf1"), ("centaur0", "centaur1"), ("cat0", "cat1"), ("horse0", "horse5"))
DESCRIPTORS = ("Context", "Context robust", "3DLPS", "HKS", "WKS")
THRESHOLDS = (0.025, 0.05, 0.1)


def describe(mesh):
    """{descriptor: n x d array} and {descriptor: seconds} for one mesh."""
    arrays, seconds = {}, {}

    def timed(name, build):
        start = time.perf_counter()
        out = build()
        seconds[name] = time.perf_counter() - start
        return out

    def context(robust):
        signature = vtkLaplacianPyramidSignature()
        signature.SetRobust(robust)
        signature.SetInputData(mesh)
        ctx = vtkContextSignature()
        ctx.SetRobust(robust)
        ctx.SetInputConnection(signature.GetOutputPort())
        ctx.Update()
        return ctx.GetOutput().GetPointData()

    def signature_only():
        signature = vtkLaplacianPyramidSignature()
        signature.SetRobust(False)  # the paper's 3DLPS
        signature.SetInputData(mesh)
        signature.Update()

    timed("3DLPS", signature_only)
    default = timed("Context", lambda: context(False))
    arrays["Context"] = vtk_to_numpy(default.GetArray("ContextLPS"))
    arrays["3DLPS"] = vtk_to_numpy(default.GetArray("LPS"))
    arrays["Context robust"] = vtk_to_numpy(timed("Context robust", lambda: context(True)).GetArray("ContextLPS"))
    for name, spectral in (("HKS", vtkHeatKernelSignature()), ("WKS", vtkWaveKernelSignature())):
        spectral.SetInputData(mesh)
        timed(name, spectral.Update)
        arrays[name] = vtk_to_numpy(spectral.GetOutput().GetPointData().GetArray(name))
    return arrays, seconds


def with_arrays(mesh, arrays):
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    out = vtkPolyData()
    out.ShallowCopy(mesh)
    for name, values in arrays.items():
        array = numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float64), deep=True)
        array.SetName(name)
        out.GetPointData().AddArray(array)
    return out


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    positional = [a for a in sys.argv[1:] if not a.startswith("--")]
    data = positional[0] if positional else os.path.join(here, "..", "..", "..", "shared", "data")
    tosca, remeshed = os.path.join(data, "tosca"), os.path.join(data, "tosca_remeshed")
    cache = {}

    def described(name):
        if name not in cache:
            path = os.path.join(remeshed if "_r" in name else tosca, name + ".off")
            mesh = read(path)
            arrays, seconds = describe(mesh)
            cache[name] = (with_arrays(mesh, arrays), arrays, seconds, path)
        return cache[name]

    if "--timing-only" in sys.argv:
        return timing(described)

    print("(a) stability: relative L2 difference to the original, over the copy's original vertices")
    print("| shape | copy | " + " | ".join(DESCRIPTORS) + " |")
    print("|---|---|" + "---|" * len(DESCRIPTORS))
    stability = {d: [] for d in DESCRIPTORS}
    for a, _ in PAIRS:
        original = described(a)[1]
        for suffix in ("_r", "_r2"):
            _, copy, _, path = described(a + suffix)
            parents = parents_of(path)
            kept = np.flatnonzero(parents[:, 0] == parents[:, 1])
            cells = []
            for d in DESCRIPTORS:
                ref = original[d][parents[kept, 0]]
                value = np.sqrt(((copy[d][kept] - ref) ** 2).sum() / (ref ** 2).sum())
                stability[d].append(value)
                cells.append(f"{value:.3f}")
            print(f"| {a} | {suffix[1:]} | " + " | ".join(cells) + " |")
    print("| mean | | " + " | ".join(f"{np.mean(stability[d]):.3f}" for d in DESCRIPTORS) + " |")

    print("\n(b) correspondence: fraction within 0.025 / 0.05 / 0.1 sqrt(area), (mean error)")
    print("| pair | " + " | ".join(DESCRIPTORS) + " |")
    print("|---|" + "---|" * len(DESCRIPTORS))
    means = {}
    for kind in ("same triangulation", "re-meshed", "across resolutions"):
        for a, b in PAIRS:
            rng = np.random.default_rng(0)
            if kind == "same triangulation":
                name_a, name_b = a, b
                sources = rng.choice(described(a)[0].GetNumberOfPoints(), size=300, replace=False)
                truth = sources
            else:
                name_a, name_b = a + "_r", b + ("_r" if kind == "re-meshed" else "_r2")
                parents_a = parents_of(described(name_a)[3])
                originals = np.flatnonzero(parents_a[:, 0] == parents_a[:, 1])
                sources = rng.choice(originals, size=min(300, len(originals)), replace=False)
                truth = parents_a[sources, 0]
            graph, area = edge_graph_and_area(read(os.path.join(tosca, b + ".off")))
            distances = dijkstra(graph, directed=False, indices=truth)
            rows = np.arange(len(sources))
            cells = []
            for d in DESCRIPTORS:
                predicted = predict(described(name_a)[0], described(name_b)[0], sources, d)
                if name_b == b:
                    error = distances[rows, predicted]
                else:
                    parents_b = parents_of(described(name_b)[3])
                    error = (distances[rows, parents_b[predicted, 0]] + distances[rows, parents_b[predicted, 1]]) / 2
                error = error / np.sqrt(area)
                fractions = [np.mean(error <= t) for t in THRESHOLDS]
                means.setdefault((kind, d), []).append(fractions + [error.mean()])
                cells.append(" / ".join(f"{100 * f:.1f}" for f in fractions) + f" ({error.mean():.3f})")
            print(f"| {name_a} -> {name_b} | " + " | ".join(cells) + " |", flush=True)
        cells = []
        for d in DESCRIPTORS:
            m = np.mean(means[(kind, d)], axis=0)
            cells.append(" / ".join(f"{100 * f:.1f}" for f in m[:3]) + f" ({m[3]:.3f})")
        print(f"| **mean, {kind}** | " + " | ".join(cells) + " |", flush=True)

    timing(described)


def timing(described):
    print("\n(c) seconds on A (filter Update, signature included); ratio = WKS seconds / descriptor seconds")
    print("| mesh | vertices | " + " | ".join(DESCRIPTORS) + " |")
    print("|---|---|" + "---|" * len(DESCRIPTORS))
    for a, _ in PAIRS:
        mesh, _, seconds, _ = described(a)
        print(f"| {a} | {mesh.GetNumberOfPoints()} | " + " | ".join(
            f"{seconds[d]:.2f} ({seconds['WKS'] / seconds[d]:.1f}x)" for d in DESCRIPTORS) + " |")


if __name__ == "__main__":
    main()
