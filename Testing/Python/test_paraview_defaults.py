"""What the plugin sets up in ParaView (run by pvbatch): the filters on every core unless VTK_SMP_BACKEND_IN_USE
chose a backend, and SegmentId coloured with one distinct colour per segment, as categories.

    pvbatch test_paraview_defaults.py             expects STDThread after loading the plugin
    VTK_SMP_BACKEND_IN_USE=Sequential pvbatch ... expects the user's Sequential to stand
"""
import os
import sys

from paraview.simple import CreateRenderView, GetColorTransferFunction, LoadPlugin, OpenDataFile, Show
from vtkmodules.vtkCommonCore import vtkSMPTools

failures = []
chosen = os.environ.get("VTK_SMP_BACKEND_IN_USE")
before = vtkSMPTools.GetBackend()
LoadPlugin(os.environ["LPS_PLUGIN"], remote=False, ns=globals())
after = vtkSMPTools.GetBackend()
expected = chosen if chosen else "STDThread"
if after != expected:
    failures.append(f"backend after loading the plugin: {after} (before {before}), expected {expected}")

reader = OpenDataFile(os.path.join(os.environ["LPS_TEST_DATA"], "psb_cup_21.off"))
signature = LaplacianPyramidSignature(Input=reader)  # noqa: F821 (defined by LoadPlugin)
signature.NumberOfLevels = 15
segmentation = LabelSwopSegmentation(Input=signature)  # noqa: F821
segmentation.NumberOfSegments = 4
view = CreateRenderView()
display = Show(segmentation, view)
if list(display.ColorArrayName) != ["CELLS", "SegmentId"]:
    failures.append(f"the segmentation is coloured by {list(display.ColorArrayName)}, not SegmentId")
lut = GetColorTransferFunction("SegmentId")
if lut.InterpretValuesAsCategories != 1:
    failures.append("the SegmentId colour map does not interpret values as categories")
annotated = [int(value) for value in lut.Annotations[0::2]]
ids = range(int(segmentation.CellData["SegmentId"].GetRange()[1]) + 1)
if any(i not in annotated for i in ids):
    failures.append(f"segment ids {list(ids)} are not all annotated ({annotated[:8]} ...)")
colours = [tuple(lut.IndexedColors[3 * k:3 * k + 3]) for k in range(len(annotated))]
if len(set(colours[:len(ids)])) != len(ids):
    failures.append(f"the {len(ids)} segments do not get distinct colours: {colours[:len(ids)]}")
# What Apply does in the GUI after showing the outputs (pqApplyBehavior): the colour maps updated from the data.
# The SegmentId legend then lists the ids present, not the 24 of the defaults.
from paraview import servermanager  # noqa: E402
from paraview.modules.vtkRemotingViews import vtkSMTransferFunctionManager  # noqa: E402

vtkSMTransferFunctionManager().ResetAllTransferFunctionRangesUsingCurrentData(
    servermanager.ActiveConnection.Session.GetSessionProxyManager(), False)
legend = lut.GetClientSideObject()
legend.Build()
listed = [int(legend.GetAnnotatedValue(k).ToDouble()) for k in range(legend.GetNumberOfAnnotatedValues())]
if listed != list(ids):
    failures.append(f"after Apply the legend lists {listed}, not the segment ids {list(ids)}")
rgb = [0.0, 0.0, 0.0, 0.0]
for k in range(len(listed)):
    legend.GetIndexedColor(k, rgb)
    if tuple(round(c, 3) for c in rgb[:3]) != tuple(round(c, 3) for c in colours[listed[k]]):
        failures.append(f"segment {listed[k]} is drawn in {rgb[:3]}, not its palette colour {colours[listed[k]]}")
# LPS (and ContextLPS) coloured by level 1, not by the magnitude over all levels.
lps_display = Show(signature, view)
if list(lps_display.ColorArrayName) != ["POINTS", "LPS"]:
    failures.append(f"the signature is coloured by {list(lps_display.ColorArrayName)}, not LPS")
for name in ("LPS", "ContextLPS"):
    map_ = GetColorTransferFunction(name)
    if map_.VectorMode != "Component" or map_.VectorComponent != 0:
        failures.append(f"{name} is coloured by {map_.VectorMode} {map_.VectorComponent}, not component 0")
# A user's colour map for another array is untouched.
other = GetColorTransferFunction("SomethingElse")
if other.InterpretValuesAsCategories != 0 or len(other.Annotations) != 0:
    failures.append("another array's colour map changed too")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print(f"paraview defaults ok: backend {after}, {len(ids)} segments in categorical colours")
