"""Writes Examples/ParaView/lps_overview.pvsm: the bundled PSB cup (Testing/Data/psb_cup_21.off) with its Laplacian
Pyramid Signature, its Label Swop segmentation and its best view, in three render views side by side.

    xvfb-run -a pvbatch Examples/ParaView/make_state.py build/lib/paraview-5.11/plugins/LaplacianPyramid/LaplacianPyramid.so

The state names the mesh by a path relative to the repository ("Testing/Data/psb_cup_21.off"). Open it in the GUI
with the plugin loaded (Tools > Manage Plugins, or PV_PLUGIN_PATH), File > Load State, Load State Data File Options:
"Search files under specified directory" = Testing/Data. From Python:

    LoadPlugin(plugin, remote=False, ns=globals())
    LoadState("Examples/ParaView/lps_overview.pvsm", data_directory="Testing/Data", restrict_to_data_directory=True)
"""
import os
import sys

import numpy
from paraview import servermanager
from paraview.simple import (AssignViewToLayout, ColorBy, CreateLayout, CreateView, GetColorTransferFunction,
                             LoadPlugin, OpenDataFile, ResetCamera, SaveState, Show, Text)
from vtkmodules.util.numpy_support import vtk_to_numpy

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
MESH = "Testing/Data/psb_cup_21.off"
LEVEL = 15  # the segmentation's default level: the signature shown is the one it segments
SEGMENTS = 2  # the cup's handle and body (Documentation/images/segmentation_cup_default.png)


def robust_range(source, array, component):
    """The 2nd..98th percentile of a point array's component: a few extreme vertices would darken the whole mesh."""
    values = vtk_to_numpy(servermanager.Fetch(source).GetPointData().GetArray(array))
    values = values[:, component] if values.ndim == 2 else values
    return [float(v) for v in numpy.percentile(values, [2, 98])]


if len(sys.argv) not in (2, 3):
    raise SystemExit(__doc__)
LoadPlugin(sys.argv[1], remote=False, ns=globals())
state_path = sys.argv[2] if len(sys.argv) == 3 else os.path.join(HERE, "lps_overview.pvsm")

reader = OpenDataFile(os.path.join(ROOT, MESH), registrationName="psb_cup_21.off")
signature = LaplacianPyramidSignature(registrationName="Signature", Input=reader, Robust=0)  # noqa: F821 (the paper's)
segmentation = LabelSwopSegmentation(registrationName="Segmentation", Input=signature,  # noqa: F821
                                     NumberOfSegments=SEGMENTS)
best = BestViewSelector(registrationName="BestView", Input=signature, ViewFunction="Level", Level=1)  # noqa: F821
best.UpdatePipeline()

layout = CreateLayout("LPS overview")
views = [CreateView("RenderView") for _ in range(3)]
left = layout.SplitHorizontal(0, 1.0 / 3.0)  # cells 1 | 2
right = layout.SplitHorizontal(2, 0.5)       # cell 2 -> 5 | 6
for view, cell in zip(views, (1, 5, 6)):
    AssignViewToLayout(view=view, layout=layout, hint=cell)
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    view.UseColorPaletteForBackground = 0

shown = Show(signature, views[0])
ColorBy(shown, ("POINTS", "LPS", f"S{LEVEL}"))
lut = GetColorTransferFunction("LPS")
lut.ApplyPreset("Viridis (matplotlib)", True)
lut.RescaleTransferFunction(*robust_range(signature, "LPS", LEVEL - 1))
lut.AutomaticRescaleRangeMode = "Never"

segments = Show(segmentation, views[1])
ColorBy(segments, ("CELLS", "SegmentId"))

viewed = Show(best, views[2])
ColorBy(viewed, ("POINTS", "ViewFunction"))
lut = GetColorTransferFunction("ViewFunction")
lut.ApplyPreset("Inferno (matplotlib)", True)
lut.RescaleTransferFunction(*robust_range(best, "ViewFunction", 0))
lut.AutomaticRescaleRangeMode = "Never"

# The first two views look from the side (the mesh's -Z, Y up); the third through the best view for f = S1.
field = servermanager.Fetch(best).GetFieldData()
for view in views[:2]:
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = [0, 0, 1], [0, 0, 0], [0, 1, 0]
views[2].CameraPosition = list(field.GetArray("BestViewPosition").GetTuple3(0))
views[2].CameraFocalPoint = list(field.GetArray("BestViewFocalPoint").GetTuple3(0))
views[2].CameraViewUp = list(field.GetArray("BestViewUp").GetTuple3(0))
for view in views:
    ResetCamera(view)  # keeps the direction, fits the mesh in the view

for view, title in zip(views, (f"Laplacian Pyramid Signature, S{LEVEL}", f"Label Swop Segmentation, {SEGMENTS} segments",
                               "Best view, f = S1")):
    label = Text(registrationName=title.split(",")[0], Text=title)
    text = Show(label, view)
    text.WindowLocation = "Upper Center"
    text.FontSize = 14
    text.Color = [0.1, 0.1, 0.1]

SaveState(state_path)
# The reader's absolute path, made relative to the repository so that the state names no machine's folders.
with open(state_path) as f:
    state = f.read()
state = state.replace(os.path.join(ROOT, MESH), MESH)
with open(state_path, "w") as f:
    f.write(state)
print(f"wrote {state_path}")
