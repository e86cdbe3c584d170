"""A tour of the plugin in the ParaView GUI: run by `paraview --script=Examples/ParaView/gui_tour.py` with the plugin
on PV_PLUGIN_PATH (Examples/ParaView/gui_screenshots.sh does, under Xvfb, and grabs the screen).

LPS_GUI_SCENE picks what is left on screen:
  signature     (default) the bunny coloured by S5 with three picked points, and their Signature Curves in a line
                chart beside it (the paper's Figs. 3-4); the curves filter is the active source.
  segmentation  the PSB cup's Label Swop segmentation beside its best view (f = S1); the segmentation is active.
Every plugin filter is applied on the way (the signature scene also applies Context Signature, Signature Matcher
and the HKS/WKS baselines, not shown), as a user would.
"""
import os

from paraview import servermanager, simple
from paraview.simple import (AssignViewToLayout, ColorBy, CreateView, GetActiveViewOrCreate, GetColorTransferFunction,
                             GetLayout, Hide, OpenDataFile, Render, ResetCamera, SelectIDs,
                             SetActiveSource, SetActiveView, Show)

# The plugin's proxies are in paraview.simple once ParaView has loaded it (PV_PLUGIN_PATH, or the Plugin Manager).
if not hasattr(simple, "LaplacianPyramidSignature"):
    raise RuntimeError("the LaplacianPyramid plugin is not loaded: set PV_PLUGIN_PATH to the folder of "
                       "LaplacianPyramid.so, or load it in Tools > Manage Plugins, then run this script again")
LaplacianPyramidSignature, HeatKernelSignature, WaveKernelSignature, ContextSignature, SignatureMatcher, \
    SignatureCurves, LabelSwopSegmentation, BestViewSelector = (getattr(simple, name) for name in (
        "LaplacianPyramidSignature", "HeatKernelSignature", "WaveKernelSignature", "ContextSignature",
        "SignatureMatcher", "SignatureCurves", "LabelSwopSegmentation", "BestViewSelector"))

# paraview --script runs this file with exec(), so __file__ is not defined there.
ROOT = os.environ.get("LPS_SOURCE_DIR", os.getcwd())
DATA = os.path.join(ROOT, "Testing", "Data")
scene = os.environ.get("LPS_GUI_SCENE", "signature")
render = GetActiveViewOrCreate("RenderView")
render.OrientationAxesVisibility = 1


def extreme_points(source, count):
    """Ids of a few far-apart points (farthest-point sampling from the top), to pick without a mouse."""
    points = servermanager.Fetch(source).GetPoints()
    coords = [points.GetPoint(i) for i in range(points.GetNumberOfPoints())]
    chosen = [max(range(len(coords)), key=lambda i: coords[i][1])]
    distance = [sum((a - b) ** 2 for a, b in zip(c, coords[chosen[0]])) for c in coords]
    while len(chosen) < count:
        chosen.append(max(range(len(coords)), key=lambda i: distance[i]))
        distance = [min(d, sum((a - b) ** 2 for a, b in zip(c, coords[chosen[-1]]))) for d, c in zip(distance, coords)]
    return chosen


if scene == "signature":
    bunny = OpenDataFile(os.path.join(DATA, "bunny_npm.off"), registrationName="bunny_npm.off")
    signature = LaplacianPyramidSignature(Input=bunny, Robust=0)  # the paper's levels, as the pictures' captions
    shown = Show(signature, render)
    ColorBy(shown, ("POINTS", "LPS", "S5"))
    shown.RescaleTransferFunctionToDataRange(True, False)
    shown.SetScalarBarVisibility(render, True)
    GetColorTransferFunction("LPS").ApplyPreset("Viridis (matplotlib)", True)
    context = ContextSignature(Input=signature, Robust=0)
    matcher = SignatureMatcher(Input=context, SourcePointId=100)
    matcher.UpdatePipeline()
    for spectral in (HeatKernelSignature, WaveKernelSignature):  # the spectral baselines, small and not shown
        spectral(Input=bunny, NumberOfEigenpairs=20, NumberOfSamples=8).UpdatePipeline()

    # "Pick" three points as Select Points On would (labelled by id in the render view), then hand the active
    # selection to Signature Curves, as its Copy Active Selection button does.
    picked = extreme_points(bunny, 3)
    SetActiveSource(signature)
    SelectIDs(IDs=[x for i in picked for x in (0, i)], FieldType="POINT", Source=signature)
    shown.SelectionPointSize = 14
    shown.SelectionColor = [1.0, 0.0, 1.0]
    shown.SelectionPointLabelVisibility = 1
    shown.SelectionPointFieldDataArrayName = "vtkOriginalPointIds"  # label the picked points by id
    shown.SelectionPointLabelFontSize = 20
    shown.SelectionPointLabelColor = [1.0, 1.0, 1.0]
    selection = servermanager._getPyProxy(signature.SMProxy.GetSelectionInput(0))
    curves = SignatureCurves(Input=signature, Selection=selection)
    chart = CreateView("XYChartView")
    AssignViewToLayout(view=chart, layout=GetLayout(render), hint=0)
    lines = Show(curves, chart)
    lines.UseIndexForXAxis = 0
    lines.XArrayName = "Level"
    lines.SeriesVisibility = [f"Point {i}" for i in picked]
    chart.ChartTitle = "Signature curves"
    chart.BottomAxisTitle = "level k"
    chart.LeftAxisTitle = "S_k"
    ResetCamera(render)
    SetActiveView(chart)
    SetActiveSource(curves)
    Render(chart)
else:
    cup = OpenDataFile(os.path.join(DATA, "psb_cup_21.off"), registrationName="psb_cup_21.off")
    signature = LaplacianPyramidSignature(Input=cup)
    segmentation = LabelSwopSegmentation(Input=signature, NumberOfSegments=2)  # the handle and the body
    segments = Show(segmentation, render)
    ColorBy(segments, ("CELLS", "SegmentId"))
    segments.SetScalarBarVisibility(render, True)
    labels = GetColorTransferFunction("SegmentId")
    labels.InterpretValuesAsCategories = 1
    labels.Annotations = ["0", "body", "1", "handle"]
    labels.IndexedColors = [0.12, 0.47, 0.71, 1.0, 0.5, 0.05]
    best = BestViewSelector(Input=signature, ViewFunction="Level", Level=1)
    best.UpdatePipeline()
    fetched = servermanager.Fetch(best)
    field = fetched.GetFieldData()
    second = CreateView("RenderView")
    AssignViewToLayout(view=second, layout=GetLayout(render), hint=0)
    viewed = Show(best, second)
    ColorBy(viewed, ("POINTS", "ViewFunction"))
    viewed.SetScalarBarVisibility(second, True)
    f = GetColorTransferFunction("ViewFunction")
    f.ApplyPreset("Inferno (matplotlib)", True)
    function = fetched.GetPointData().GetArray("ViewFunction")
    values = sorted(function.GetTuple1(i) for i in range(function.GetNumberOfTuples()))
    f.RescaleTransferFunction(values[len(values) // 50], values[-len(values) // 50])  # 2nd..98th percentile
    # The segmentation from the side, the second view through the best view for f = S1.
    render.CameraPosition, render.CameraFocalPoint, render.CameraViewUp = [0, 0, 1], [0, 0, 0], [0, 1, 0]
    second.CameraPosition = list(field.GetArray("BestViewPosition").GetTuple3(0))
    second.CameraFocalPoint = list(field.GetArray("BestViewFocalPoint").GetTuple3(0))
    second.CameraViewUp = list(field.GetArray("BestViewUp").GetTuple3(0))
    ResetCamera(render)
    ResetCamera(second)
    Hide(signature, render)
    SetActiveView(render)
    SetActiveSource(segmentation)
    Render(render)
    Render(second)
print(f"gui_tour: scene {scene} ready")
