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
# A user's colour map for another array is untouched.
other = GetColorTransferFunction("SomethingElse")
if other.InterpretValuesAsCategories != 0 or len(other.Annotations) != 0:
    failures.append("another array's colour map changed too")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print(f"paraview defaults ok: backend {after}, {len(ids)} segments in categorical colours")
