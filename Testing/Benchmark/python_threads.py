"""The 3DLPS from Python on every core (the package's default) against one core (Sequential backend).

    /usr/bin/python3 Testing/Benchmark/python_threads.py MESH.off [MESH.off ...]
    pvpython Testing/Benchmark/python_threads.py MESH.off
(PYTHONPATH must reach the built lps package.) lps-benchmark --write-meshes DIR writes the benchmark spheres.
"""
import sys
import time

import lps
from vtkmodules.vtkCommonCore import vtkSMPTools


def seconds_of_signature(mesh, backend):
    vtkSMPTools.SetBackend(backend)
    signature = lps.vtkLaplacianPyramidSignature()
    signature.SetRobust(False)  # the paper's 30 levels, as the figures quoted for it
    signature.SetInputData(mesh)
    start = time.perf_counter()
    signature.Update()
    return time.perf_counter() - start


def main(paths):
    default_backend = vtkSMPTools.GetBackend()
    print("interpreter %s; backend after import lps: %s, %d threads"
          % (sys.executable, default_backend, vtkSMPTools.GetEstimatedNumberOfThreads()))
    for path in paths:
        reader = lps.vtkOFFMeshReader()
        reader.SetFileName(path)
        reader.Update()
        mesh = reader.GetOutput()
        # Best of three, interleaved, after a warm-up run: the first run pays page faults and allocations.
        seconds_of_signature(mesh, default_backend)
        threaded, sequential = float("inf"), float("inf")
        for _ in range(3):
            threaded = min(threaded, seconds_of_signature(mesh, default_backend))
            sequential = min(sequential, seconds_of_signature(mesh, "Sequential"))
        print("%s: %d vertices, 30 levels, best of 3: %.3f s (%s) vs %.3f s (Sequential), %.2fx"
              % (path, mesh.GetNumberOfPoints(), threaded, default_backend, sequential, sequential / threaded))


if __name__ == "__main__":
    main(sys.argv[1:])
