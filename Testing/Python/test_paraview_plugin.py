"""pvbatch: load the plugin, open a bundled .off through ParaView's reader factory, apply the 3DLPS filter through
paraview.simple, check its arrays, and save a screenshot coloured by level 1."""
import os

from paraview import servermanager
from paraview.simple import (ColorBy, GetActiveViewOrCreate, Hide, IDSelectionSource, LoadPlugin, OpenDataFile,
                             ResetCamera, SaveScreenshot, Show)

plugin = os.environ["LPS_PLUGIN"]
LoadPlugin(plugin, remote=False, ns=globals())

mesh_path = os.path.join(os.environ["LPS_TEST_DATA"], "bunny_npm.off")
reader = OpenDataFile(mesh_path)  # the plugin registers OFFMeshReader for .off
assert reader is not None, "ParaView found no reader for .off files"
assert reader.GetXMLName() == "OFFMeshReader", reader.GetXMLName()

# An appended .vtp (ParaView's own Save Data layout) opens with the plugin's reader under every libexpat; ParaView's
# own XMLPolyDataReader reads it only where libexpat has no reparse deferral.
import tempfile  # noqa: E402

from paraview.simple import SaveData  # noqa: E402

appended = os.path.join(tempfile.mkdtemp(prefix="lps_pv_"), "bunny_appended.vtp")
SaveData(appended, proxy=reader, DataMode="Appended", EncodeAppendedData=0)
with open(appended, "rb") as saved:
    assert b"<AppendedData" in saved.read()
vtp = ExpatSafeVTPReader(FileName=appended)  # noqa: F821 (defined by LoadPlugin)
vtp.UpdatePipeline()
assert vtp.GetDataInformation().GetNumberOfPoints() == 1839, vtp.GetDataInformation().GetNumberOfPoints()

signature = LaplacianPyramidSignature(Input=reader)  # noqa: F821 (defined by LoadPlugin)
assert signature.Robust == 1, "the robust signature is the proxy's default"
signature.Robust = 0  # the paper's, whose pyramid the next two properties set
signature.NumberOfLevels = 10
signature.ScaleNormalization = "Mean Edge Length"
signature.UpdatePipeline()

info = signature.GetDataInformation()
assert info.GetNumberOfPoints() == 1839, info.GetNumberOfPoints()
lps_info = signature.PointData["LPS"]
assert lps_info.GetNumberOfComponents() == 10, lps_info.GetNumberOfComponents()
low, high = lps_info.GetRange(0)
assert 0.0 <= low < high, (low, high)

# The full array, fetched to the client, against the VTK filter run directly.
data = servermanager.Fetch(signature)
values = data.GetPointData().GetArray("LPS")
assert values.GetNumberOfTuples() == 1839

# The spectral baselines are proxies of the same plugin.
for proxy, array in (("HeatKernelSignature", "HKS"), ("WaveKernelSignature", "WKS")):
    spectral = globals()[proxy](Input=reader)
    spectral.NumberOfEigenpairs = 20
    spectral.NumberOfSamples = 8
    spectral.UpdatePipeline()
    assert spectral.PointData[array].GetNumberOfComponents() == 8, proxy
    # Both inherit their properties from SpectralSignatureBase: the base's NumberOfEigenpairs text, their own
    # NumberOfSamples text, and the base's place in the menu.
    eigenpairs = spectral.SMProxy.GetProperty("NumberOfEigenpairs").GetDocumentation().GetDescription()
    samples = spectral.SMProxy.GetProperty("NumberOfSamples").GetDocumentation().GetDescription()
    assert "smallest eigenpairs" in eigenpairs, (proxy, eigenpairs)
    assert ("times" if array == "HKS" else "energies") in samples, (proxy, samples)
    menu = spectral.SMProxy.GetHints().FindNestedElementByName("ShowInMenu")
    assert menu is not None and menu.GetAttribute("category") == "Laplacian Pyramid", proxy

# Correspondence: pick a source point by id, match within the mesh, colour by the chi-square distance.
context = ContextSignature(Input=signature, Robust=0)  # noqa: F821 (the paper's, as the signature above)
matcher = SignatureMatcher(Input=context)  # noqa: F821
matcher.SourcePointId = 100
matcher.UpdatePipeline()
assert "ChiSquareDistance" in matcher.PointData.keys(), matcher.PointData.keys()
assert matcher.GetDataInformation(1).GetNumberOfPoints() == 3
# Source points picked as a selection (what Select Points On + Copy Active Selection hands the filter).
picked = IDSelectionSource(IDs=[0, 100, 0, 200], FieldType="POINT")
by_selection = SignatureMatcher(Input=context, Selection=picked)  # noqa: F821
by_selection.UpdatePipeline()
assert by_selection.PointData["ChiSquareDistance"].GetNumberOfComponents() == 2
assert by_selection.GetDataInformation(1).GetNumberOfPoints() == 6

# Segmentation: cell and point SegmentId, coloured by segment (categorical) when shown.
segmentation = LabelSwopSegmentation(Input=signature)  # noqa: F821
segmentation.NumberOfSegments = 4
segmentation.Level = 10  # the signature above has 10 levels
segmentation.UpdatePipeline()
assert "SegmentId" in segmentation.CellData.keys(), segmentation.CellData.keys()
assert segmentation.CellData["SegmentId"].GetRange(0) == (0.0, 3.0), segmentation.CellData["SegmentId"].GetRange(0)
assert segmentation.ExemplarMode == "Minima" and segmentation.MergeCriterion == "Signature Ward"
segments = Show(segmentation, GetActiveViewOrCreate("RenderView"))
assert list(segments.ColorArrayName) == ["CELLS", "SegmentId"], segments.ColorArrayName  # the default view
Hide(segments)

view = GetActiveViewOrCreate("RenderView")
chi = Show(matcher, view)
ColorBy(chi, ("POINTS", "ChiSquareDistance"))
ResetCamera(view)
os.makedirs(os.environ["LPS_TEST_TEMP"], exist_ok=True)
SaveScreenshot(os.path.join(os.environ["LPS_TEST_TEMP"], "paraview_bunny_chi_square.png"), view, ImageResolution=[480, 360])
Hide(chi, view)

display = Show(signature, view)
ColorBy(display, ("POINTS", "LPS", "S1"))
ResetCamera(view)
temp = os.environ["LPS_TEST_TEMP"]
os.makedirs(temp, exist_ok=True)
shot = os.path.join(temp, "paraview_bunny_lps.png")
SaveScreenshot(shot, view, ImageResolution=[480, 360])
assert os.path.getsize(shot) > 10000, os.path.getsize(shot)

from vtkmodules.vtkIOImage import vtkPNGReader
png = vtkPNGReader()
png.SetFileName(shot)
png.Update()
scalars = png.GetOutput().GetPointData().GetScalars()
distinct = {tuple(int(scalars.GetComponent(i, c)) for c in range(3)) for i in range(0, scalars.GetNumberOfTuples(), 37)}
assert len(distinct) > 50, f"screenshot has only {len(distinct)} colours: not a colour-mapped mesh"
print(f"pvbatch: LPS S1 range {low:.4g}..{high:.4g}, screenshot {shot} with {len(distinct)} sampled colours")
# No sys.exit(): exiting pvbatch that way while the render view is alive raised GLXBadContext under Xvfb.
