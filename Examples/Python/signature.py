"""3DLPS from a VTK Python script (Debian's /usr/bin/python3 or pvpython).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/signature.py \
        Testing/Data/bunny_npm.off bunny_lps.vtp [--paper [--levels 30] [--sigma-factor 1.0]]

The filter's default is the robust signature (16 levels, each S_k+ and S_k-); --paper asks for the paper's
(Robust off), whose pyramid --levels and --sigma-factor set. Prints the median and the 99th percentile of S_k
(S_k+ + S_k- for the robust one) for a few levels and writes the mesh with the LPS array.
"""
import argparse

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

from lps import vtkLaplacianPyramidSignature, vtkOFFMeshReader


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mesh", help=".off mesh")
    parser.add_argument("output", help="output .vtp")
    parser.add_argument("--paper", action="store_true", help="the paper's signature instead of the robust one")
    parser.add_argument("--levels", type=int, help="the paper's levels (with --paper; default 30)")
    parser.add_argument("--sigma-factor", type=float, help="the paper's sigma factor (with --paper; default 1.0)")
    args = parser.parse_args()
    if not args.paper and (args.levels is not None or args.sigma_factor is not None):
        parser.error("--levels and --sigma-factor set the paper's pyramid: add --paper (the robust signature's "
                     "16 scales are fixed in surface units)")
    args.levels = 30 if args.levels is None else args.levels
    args.sigma_factor = 1.0 if args.sigma_factor is None else args.sigma_factor

    reader = vtkOFFMeshReader()
    reader.SetFileName(args.mesh)
    signature = vtkLaplacianPyramidSignature()
    signature.SetInputConnection(reader.GetOutputPort())
    signature.SetRobust(not args.paper)
    if args.paper:
        signature.SetNumberOfLevels(args.levels)
        signature.SetSigmaFactor(args.sigma_factor)
    signature.Update()
    mesh = signature.GetOutput()
    if mesh.GetNumberOfPoints() == 0:
        raise SystemExit("no signature: see the VTK error above")

    values = vtk_to_numpy(mesh.GetPointData().GetArray("LPS"))
    levels = values.shape[1] if args.paper else values.shape[1] // 2
    # The robust signature's level k is its two parts' sum, S_k+ + S_k-.
    S = values if args.paper else values[:, 0::2] + values[:, 1::2]
    sigma = mesh.GetFieldData().GetArray("LPSSigma").GetValue(0)
    mode = "the paper's signature" if args.paper else "the robust signature"
    print(f"{mesh.GetNumberOfPoints()} vertices, {mode}, {levels} levels, sigma = {sigma:.6g}")
    for k in sorted({1, 2, 5, 10, levels} & set(range(1, levels + 1))):
        print(f"  S_{k:<3d} median {np.median(S[:, k - 1]):.4e}   99th percentile {np.percentile(S[:, k - 1], 99):.4e}")

    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(args.output)
    writer.SetInputData(mesh)
    writer.SetDataModeToBinary()  # inline base64: raw appended data does not read back in Debian's ParaView 5.11
    if not writer.Write():
        raise SystemExit(f"cannot write {args.output}")
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
