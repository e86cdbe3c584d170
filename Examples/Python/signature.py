"""3DLPS from a VTK Python script (Debian's /usr/bin/python3 or pvpython).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/signature.py \
        Testing/Data/bunny_npm.off bunny_lps.vtp --levels 30

Prints the median and the 99th percentile of S_k for a few levels and writes the mesh with the LPS array.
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
    parser.add_argument("--levels", type=int, default=30)
    parser.add_argument("--sigma-factor", type=float, default=1.0)
    args = parser.parse_args()

    reader = vtkOFFMeshReader()
    reader.SetFileName(args.mesh)
    signature = vtkLaplacianPyramidSignature()
    signature.SetInputConnection(reader.GetOutputPort())
    signature.SetNumberOfLevels(args.levels)
    signature.SetSigmaFactor(args.sigma_factor)
    signature.Update()
    mesh = signature.GetOutput()
    if mesh.GetNumberOfPoints() == 0:
        raise SystemExit("no signature: see the VTK error above")

    S = vtk_to_numpy(mesh.GetPointData().GetArray("LPS")).reshape(mesh.GetNumberOfPoints(), args.levels)
    sigma = mesh.GetFieldData().GetArray("LPSSigma").GetValue(0)
    print(f"{mesh.GetNumberOfPoints()} vertices, sigma = {sigma:.6g}")
    for k in sorted({1, 2, 5, 10, args.levels} & set(range(1, args.levels + 1))):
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
