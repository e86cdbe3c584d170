"""The Python face of the project: `import lps` in /usr/bin/python3, agreement with an independent reference
implementation of the definition, the VTP round trip, and the lps command line (formats and errors)."""
import os
import subprocess
import tempfile
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import reference_lps
from lps import vtkLaplacianPyramidSignature, vtkOFFMeshReader

DATA = os.environ["LPS_TEST_DATA"]
LPS = os.environ["LPS_BINARY"]


def lps_signature(path, **options):
    reader = vtkOFFMeshReader()
    reader.SetFileName(path)
    f = vtkLaplacianPyramidSignature()
    f.SetInputConnection(reader.GetOutputPort())
    for name, value in options.items():
        getattr(f, "Set" + name)(value)
    f.Update()
    out = f.GetOutput()
    return vtk_to_numpy(out.GetPointData().GetArray("LPS")).reshape(out.GetNumberOfPoints(), -1), out


def relative_difference(a, b):
    return np.abs(a - b).max() / np.abs(a).max()


class ReferenceAgreement(unittest.TestCase):
    """The filter against reference_lps.py: same definition, independent code; floating-point noise only."""

    def check(self, mesh, tolerance=1e-9, reference_options=None, **options):
        V, F = reference_lps.read_off(os.path.join(DATA, mesh))
        expected, sigma = reference_lps.signature(V, F, **(reference_options or {}))
        actual, out = lps_signature(os.path.join(DATA, mesh), **options)
        self.assertEqual(actual.shape, expected.shape)
        self.assertAlmostEqual(out.GetFieldData().GetArray("LPSSigma").GetValue(0), sigma, delta=1e-14 * sigma)
        difference = relative_difference(expected, actual)
        print(f"{mesh} {options}: max |S - S_ref| / max S = {difference:.2e}")
        self.assertLess(difference, tolerance)

    def test_closed_mesh_default_30_levels(self):
        self.check("bunny_npm.off")

    def test_open_mesh_with_boundary(self):
        self.check("teapot_npm.off")

    def test_sigma_factor_and_absolute_sigma(self):
        self.check("sphere.off", NumberOfLevels=12, SigmaFactor=1.7,
                   reference_options=dict(levels=12, sigma_factor=1.7))
        self.check("sphere.off", NumberOfLevels=5, Sigma=0.08, reference_options=dict(levels=5, sigma=0.08))

    def test_weight_modes_and_normalizations(self):
        self.check("sphere.off", NumberOfLevels=10, GaussianWeights=1,
                   reference_options=dict(levels=10, gaussian="updated"))
        self.check("teapot_npm.off", NumberOfLevels=10, LaplacianWeights=1,
                   reference_options=dict(levels=10, laplacian="fixed"))
        self.check("teapot_npm.off", NumberOfLevels=6, ScaleNormalization=1,
                   reference_options=dict(levels=6, normalize="edge"))
        self.check("bunny_npm.off", NumberOfLevels=6, ScaleNormalization=2,
                   reference_options=dict(levels=6, normalize="area"))

    def test_eight_vertex_cube(self):
        # cube.off: 8 vertices, 12 triangles; σ's 3σ ball holds the whole cube.
        self.check("cube.off", NumberOfLevels=4, reference_options=dict(levels=4))


class CommandLine(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def run_lps(self, *args):
        return subprocess.run([LPS, *args], capture_output=True, text=True, timeout=120)

    def test_vtp_round_trip_matches_the_filter(self):
        out = os.path.join(self.tmp.name, "bunny.vtp")
        r = self.run_lps("signature", os.path.join(DATA, "bunny_npm.off"), "-o", out, "--levels", "12", "--delta")
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(out, "rb") as f:
            content = f.read()
        self.assertNotIn(b'encoding="raw"', content)  # raw appended data does not read back in this ParaView
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(out)
        reader.Update()
        mesh = reader.GetOutput()
        self.assertEqual(mesh.GetNumberOfPoints(), 1839)
        self.assertEqual(mesh.GetNumberOfPolys(), 3674)
        from_file = vtk_to_numpy(mesh.GetPointData().GetArray("LPS")).reshape(1839, 12)
        in_memory, _ = lps_signature(os.path.join(DATA, "bunny_npm.off"), NumberOfLevels=12)
        np.testing.assert_array_equal(from_file, in_memory)
        self.assertEqual(mesh.GetPointData().GetArray("LPSDelta").GetNumberOfComponents(), 36)
        self.assertGreater(mesh.GetFieldData().GetArray("LPSSigma").GetValue(0), 0)

    def test_reads_every_supported_format(self):
        from vtkmodules.vtkIOGeometry import vtkOBJWriter, vtkSTLWriter
        from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
        reader = vtkOFFMeshReader()
        reader.SetFileName(os.path.join(DATA, "sphere.off"))
        reader.Update()
        inputs = {"ply": os.path.join(DATA, "bob_small.ply"), "off": os.path.join(DATA, "sphere.off")}
        for extension, writer_class in (("obj", vtkOBJWriter), ("stl", vtkSTLWriter), ("vtk", vtkPolyDataWriter)):
            path = os.path.join(self.tmp.name, "sphere." + extension)
            w = writer_class()
            w.SetFileName(path)
            w.SetInputConnection(reader.GetOutputPort())
            w.Write()
            inputs[extension] = path
        for extension, path in inputs.items():
            out = os.path.join(self.tmp.name, extension + ".vtp")
            r = self.run_lps("signature", path, "-o", out, "--levels", "3")
            self.assertEqual(r.returncode, 0, extension + ": " + r.stderr)
            vtp = vtkXMLPolyDataReader()
            vtp.SetFileName(out)
            vtp.Update()
            expected_points = 250 if extension == "ply" else 162
            self.assertEqual(vtp.GetOutput().GetNumberOfPoints(), expected_points, extension)
            self.assertEqual(vtp.GetOutput().GetPointData().GetArray("LPS").GetNumberOfComponents(), 3)

    def test_errors_exit_non_zero_with_a_message(self):
        truncated = os.path.join(self.tmp.name, "truncated.off")
        with open(truncated, "w") as f:
            f.write("OFF\n# a long enough comment for the size check\n4 2 0\n0 0 0\n1 0 0\n")
        out = os.path.join(self.tmp.name, "x.vtp")
        sphere = os.path.join(DATA, "sphere.off")
        cases = [
            (["signature", "/nonexistent.off", "-o", out], "does not exist"),
            (["signature", truncated, "-o", out], "truncated"),
            (["signature", self.tmp.name, "-o", out], "is a directory"),
            (["signature", sphere, "-o", out, "--levels", "0"], "NumberOfLevels is 0"),
            (["signature", sphere, "-o", out, "--levels", "abc"], "expects a number"),
            (["signature", sphere, "-o", out, "--normalize", "huge"], "none|edge|area"),
            (["signature", sphere, "-o", out, "--bogus"], "unknown option"),
            (["signature", sphere], "needs one input mesh and -o"),
            (["signature", os.path.join(DATA, "SOURCES.md"), "-o", out], "unknown mesh format"),
            (["signature", sphere, "-o", "/nonexistent-dir/x.vtp"], "cannot write"),
            (["frobnicate"], "unknown command"),
        ]
        for args, message in cases:
            r = self.run_lps(*args)
            self.assertNotEqual(r.returncode, 0, args)
            self.assertIn(message, r.stderr, args)
        self.assertFalse(os.path.exists(out))

    def test_version_and_help(self):
        r = self.run_lps("--version")
        self.assertEqual(r.returncode, 0)
        self.assertRegex(r.stdout, r"^lps \d+\.\d+\.\d+")
        self.assertIn("lps signature", self.run_lps("--help").stdout)


if __name__ == "__main__":
    unittest.main(verbosity=2)
