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
    f.SetRobust(False)  # the paper's mode (Robust is the default)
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


def context_of(mesh):
    from lps import vtkContextSignature
    signature = vtkLaplacianPyramidSignature()
    signature.SetRobust(False)  # the paper's mode (Robust is the default)
    signature.SetInputData(mesh)
    context = vtkContextSignature()
    context.SetRobust(False)  # the paper's mode (Robust is the default)
    context.SetInputConnection(signature.GetOutputPort())
    context.Update()
    return context.GetOutput()


def read_bundled(name):
    reader = vtkOFFMeshReader()
    reader.SetFileName(os.path.join(DATA, name))
    reader.Update()
    return reader.GetOutput()


class Matching(unittest.TestCase):
    """vtkSignatureMatcher on constructed cases whose answer is known."""

    def test_mirror_vertex_ranks_first_on_a_reflected_copy(self):
        from vtkmodules.vtkFiltersCore import vtkAppendPolyData
        from vtkmodules.vtkFiltersGeneral import vtkTransformFilter
        from vtkmodules.vtkCommonTransforms import vtkTransform
        from lps import vtkSignatureMatcher
        bunny = read_bundled("bunny_npm.off")
        mirror = vtkTransform()
        mirror.Translate(40, 0, 0)  # far away: merging never joins the two copies
        mirror.Scale(-1, 1, 1)
        reflected = vtkTransformFilter()
        reflected.SetTransform(mirror)
        reflected.SetInputData(bunny)
        both = vtkAppendPolyData()
        both.AddInputData(bunny)
        both.AddInputConnection(reflected.GetOutputPort())
        both.Update()
        mesh = context_of(both.GetOutput())
        n = bunny.GetNumberOfPoints()
        matcher = vtkSignatureMatcher()
        matcher.SetInputData(mesh)
        samples = list(range(0, n, 97))
        for p in samples:
            matcher.AddSourcePointId(p)
        matcher.Update()
        candidates = matcher.GetOutput(1).GetPointData()
        ids = vtk_to_numpy(candidates.GetArray("PointId")).reshape(len(samples), 3)
        ranks = vtk_to_numpy(candidates.GetArray("Rank")).reshape(len(samples), 3)
        self.assertTrue((ranks == [1, 2, 3]).all())
        for row, p in enumerate(samples):
            self.assertIn(p + n, ids[row], f"the mirror of {p} is not in its top 3")
            self.assertNotIn(p, ids[row])  # the source itself is excluded
        distance = vtk_to_numpy(matcher.GetOutput(0).GetPointData().GetArray("ChiSquareDistance"))
        self.assertEqual(distance.shape, (2 * n, len(samples)))

    def test_two_poses_of_the_wolf(self):
        from lps import vtkSignatureMatcher
        source, target = context_of(read_bundled("wolf0.off")), context_of(read_bundled("wolf1.off"))
        rng = np.random.default_rng(0)
        samples = rng.choice(source.GetNumberOfPoints(), 60, replace=False)
        matcher = vtkSignatureMatcher()
        matcher.SetInputData(0, target)
        matcher.SetInputData(1, source)
        matcher.SetNumberOfCandidates(1)
        for p in samples:
            matcher.AddSourcePointId(int(p))
        matcher.Update()
        predicted = vtk_to_numpy(matcher.GetOutput(1).GetPointData().GetArray("PointId"))
        points = vtk_to_numpy(target.GetPoints().GetData())
        error = np.linalg.norm(points[predicted] - points[samples], axis=1)
        diagonal = np.linalg.norm(points.max(axis=0) - points.min(axis=0))
        within = np.mean(error < 0.02 * diagonal)
        print(f"wolf0 -> wolf1: {within:.0%} of 60 points within 2% of the diagonal (Euclidean)")
        # Measured with the geodesic protocol on this pair: 95.7% of 300 points within 0.025 sqrt(area).
        self.assertGreater(within, 0.8)

    def test_bad_source_point_and_missing_context(self):
        from lps import vtkSignatureMatcher
        matcher = vtkSignatureMatcher()
        matcher.SetInputData(context_of(read_bundled("sphere.off")))
        matcher.SetSourcePointId(5000)
        matcher.Update()
        self.assertEqual(matcher.GetOutput().GetNumberOfPoints(), 0)
        plain = vtkSignatureMatcher()
        plain.SetInputData(read_bundled("sphere.off"))
        plain.Update()
        self.assertEqual(plain.GetOutput().GetNumberOfPoints(), 0)


class CommandLine(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def run_lps(self, *args):
        return subprocess.run([LPS, *args], capture_output=True, text=True, timeout=120)

    def test_vtp_round_trip_matches_the_filter(self):
        out = os.path.join(self.tmp.name, "bunny.vtp")
        r = self.run_lps("signature", os.path.join(DATA, "bunny_npm.off"), "-o", out, "--paper", "--levels", "12", "--delta",
                         "--precision", "double")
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
        original = read_bundled("bunny_npm.off")
        for cells in ("GetPolys",):
            written, read_back = getattr(original, cells)(), getattr(mesh, cells)()
            np.testing.assert_array_equal(vtk_to_numpy(written.GetConnectivityArray()),
                                          vtk_to_numpy(read_back.GetConnectivityArray()))
            np.testing.assert_array_equal(vtk_to_numpy(written.GetOffsetsArray()),
                                          vtk_to_numpy(read_back.GetOffsetsArray()))
        np.testing.assert_array_equal(vtk_to_numpy(original.GetPoints().GetData()),
                                      vtk_to_numpy(mesh.GetPoints().GetData()))
        from_file = vtk_to_numpy(mesh.GetPointData().GetArray("LPS")).reshape(1839, 12)
        in_memory, _ = lps_signature(os.path.join(DATA, "bunny_npm.off"), NumberOfLevels=12)
        np.testing.assert_array_equal(from_file, in_memory)
        self.assertEqual(mesh.GetPointData().GetArray("LPSDelta").GetNumberOfComponents(), 36)
        # By default the signature arrays are single precision: the in-memory values rounded to float32.
        single = os.path.join(self.tmp.name, "bunny_single.vtp")
        r = self.run_lps("signature", os.path.join(DATA, "bunny_npm.off"), "-o", single, "--paper", "--levels", "12")
        self.assertEqual(r.returncode, 0, r.stderr)
        reader.SetFileName(single)
        reader.Update()
        np.testing.assert_array_equal(vtk_to_numpy(reader.GetOutput().GetPointData().GetArray("LPS")),
                                      in_memory.astype(np.float32))
        self.assertGreater(mesh.GetFieldData().GetArray("LPSSigma").GetValue(0), 0)

    def test_every_cell_kind_and_array_type_round_trips(self):
        from vtkmodules.vtkCommonCore import vtkFloatArray, vtkIntArray, vtkPoints, vtkUnsignedCharArray
        from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
        mesh = vtkPolyData()
        points = vtkPoints()
        for p in ((0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0.5, 0.5, 1), (2, 0, 0)):
            points.InsertNextPoint(p)
        mesh.SetPoints(points)
        for setter, cells in (("SetPolys", [(0, 1, 2), (0, 2, 3, 4)]), ("SetLines", [(0, 5), (1, 2, 3)]),
                              ("SetVerts", [(5,)]), ("SetStrips", [(0, 1, 3, 2)])):
            array = vtkCellArray()
            for cell in cells:
                array.InsertNextCell(len(cell), cell)
            getattr(mesh, setter)(array)
        colors = vtkUnsignedCharArray()
        colors.SetName("Colors")
        colors.SetNumberOfComponents(3)
        for i in range(6):
            colors.InsertNextTuple3(i, 2 * i, 255 - i)
        mesh.GetPointData().SetScalars(colors)
        weights = vtkFloatArray()
        weights.SetName("w & <v>")  # escaped in the XML
        weights.SetNumberOfComponents(2)
        weights.SetComponentName(1, "second")
        for i in range(6):
            weights.InsertNextTuple2(i * 0.5, -i)
        mesh.GetPointData().AddArray(weights)
        labels = vtkIntArray()
        labels.SetName("label")
        for i in range(mesh.GetNumberOfCells()):
            labels.InsertNextValue(7 * i)
        mesh.GetCellData().AddArray(labels)
        from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
        source = os.path.join(self.tmp.name, "kinds.vtk")  # legacy: VTK's XML writer does not escape names
        writer = vtkPolyDataWriter()
        writer.SetFileName(source)
        writer.SetInputData(mesh)
        writer.Write()
        out = os.path.join(self.tmp.name, "kinds_lps.vtp")
        r = self.run_lps("signature", source, "-o", out, "--paper", "--levels", "2")
        self.assertEqual(r.returncode, 0, r.stderr)
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(out)
        reader.Update()
        back = reader.GetOutput()
        for getter in ("GetPolys", "GetLines", "GetVerts", "GetStrips"):
            np.testing.assert_array_equal(vtk_to_numpy(getattr(mesh, getter)().GetConnectivityArray()),
                                          vtk_to_numpy(getattr(back, getter)().GetConnectivityArray()), getter)
            np.testing.assert_array_equal(vtk_to_numpy(getattr(mesh, getter)().GetOffsetsArray()),
                                          vtk_to_numpy(getattr(back, getter)().GetOffsetsArray()), getter)
        for name, data in (("Colors", "GetPointData"), ("w & <v>", "GetPointData"), ("label", "GetCellData")):
            before = getattr(mesh, data)().GetArray(name)
            after = getattr(back, data)().GetArray(name)
            self.assertIsNotNone(after, name)
            self.assertEqual(before.GetDataType(), after.GetDataType(), name)
            np.testing.assert_array_equal(vtk_to_numpy(before), vtk_to_numpy(after), name)
        self.assertEqual(back.GetPointData().GetScalars().GetName(), "LPS")  # the signature is the active scalars
        self.assertEqual(back.GetPointData().GetArray("w & <v>").GetComponentName(1), "second")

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
            r = self.run_lps("signature", path, "-o", out, "--paper", "--levels", "3")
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
            (["signature", sphere, "-o", out, "--paper", "--levels", "0"], "--levels expects at least 1"),
            (["signature", sphere, "-o", out, "--paper", "--levels", "abc"], "expects a number"),
            (["signature", sphere, "-o", out, "--paper", "--normalize", "huge"], "none|edge|area"),
            (["signature", sphere, "-o", out, "--bogus"], "unknown option"),
            (["signature", sphere], "needs one input mesh and -o"),
            (["signature", os.path.join(DATA, "SOURCES.md"), "-o", out], "unknown mesh format"),
            (["signature", sphere, "-o", "/nonexistent-dir/x.vtp"], "does not exist"),
            (["frobnicate"], "unknown command"),
        ]
        for args, message in cases:
            r = self.run_lps(*args)
            self.assertNotEqual(r.returncode, 0, args)
            self.assertIn(message, r.stderr, args)
        self.assertFalse(os.path.exists(out))

    def test_context_and_match_commands(self):
        out = os.path.join(self.tmp.name, "context.vtp")
        r = self.run_lps("context", os.path.join(DATA, "sphere.off"), "-o", out, "--rings", "4", "--paper", "--levels", "6")
        self.assertEqual(r.returncode, 0, r.stderr)
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(out)
        reader.Update()
        self.assertEqual(reader.GetOutput().GetPointData().GetArray("ContextLPS").GetNumberOfComponents(), 30)
        csv = os.path.join(self.tmp.name, "candidates.csv")
        r = self.run_lps("match", os.path.join(DATA, "wolf1.off"), "--source", os.path.join(DATA, "wolf0.off"),
                         "--point", "1234", "-k", "3", "-o", os.path.join(self.tmp.name, "match.vtp"),
                         "--candidates", csv)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(csv) as f:
            lines = f.read().splitlines()
        self.assertEqual(lines[0], "rank,point_id,chi_square,x,y,z")
        self.assertEqual([line.split(",")[0] for line in lines[1:]], ["1", "2", "3"])
        r = self.run_lps("match", os.path.join(DATA, "sphere.off"), "--point", "999", "-o", out)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("--point expects a point of the source mesh, 0..161", r.stderr)

    def test_version_and_help(self):
        r = self.run_lps("--version")
        self.assertEqual(r.returncode, 0)
        self.assertRegex(r.stdout, r"^lps \d+\.\d+\.\d+")
        self.assertIn("\n  signature ", self.run_lps("--help").stdout)
        self.assertTrue(self.run_lps("signature", "--help").stdout.startswith("usage: lps signature IN -o OUT.vtp"))


if __name__ == "__main__":
    unittest.main(verbosity=2)
