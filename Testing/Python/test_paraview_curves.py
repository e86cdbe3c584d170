"""pvbatch: Signature Curves, the plugin proxy. Its preferred view is a line chart (the XML hint the GUI follows on
Apply), it takes picked points from a selection, and its table renders in a Line Chart View with Level as the x axis.

    LPS_PLUGIN=... LPS_TEST_DATA=Testing/Data LPS_TEST_TEMP=/tmp xvfb-run -a pvbatch Testing/Python/test_paraview_curves.py
"""
import os

from paraview import servermanager
from paraview.simple import Calculator, CreateView, IDSelectionSource, LoadPlugin, OpenDataFile, SaveScreenshot, Show

LoadPlugin(os.environ["LPS_PLUGIN"], remote=False, ns=globals())
reader = OpenDataFile(os.path.join(os.environ["LPS_TEST_DATA"], "bunny_npm.off"))
signature = LaplacianPyramidSignature(Input=reader, Robust=0, NumberOfLevels=12)  # noqa: F821 (LoadPlugin; the paper's)
signature.UpdatePipeline()  # as in the GUI, where the input is applied first: the Signature list then knows LPS

curves = SignatureCurves(Input=signature, PointIds=[100, 1000])  # noqa: F821
controller = servermanager.vtkSMParaViewPipelineControllerWithRendering()
preferred = controller.GetPreferredViewType(curves.SMProxy, 0)
assert preferred == "XYChartView", f"preferred view {preferred}: the XML hint <View type='XYChartView'/> is lost"
assert list(curves.Signature) == ["POINTS", "LPS"], curves.Signature  # the default signature (property label: Signature)

table = servermanager.Fetch(curves)
names = [table.GetColumnName(i) for i in range(table.GetNumberOfColumns())]
assert names == ["Level", "Point 100", "Point 1000"], names
assert table.GetNumberOfRows() == 12, table.GetNumberOfRows()
lps = servermanager.Fetch(signature).GetPointData().GetArray("LPS")
for k in range(12):
    assert table.GetValueByName(k, "Level").ToInt() == k + 1
    assert table.GetValueByName(k, "Point 1000").ToDouble() == lps.GetComponent(1000, k)

# Picked points (what Select Points On + Copy Active Selection hands the Selection input) replace the ids.
picked = SignatureCurves(Input=signature, Selection=IDSelectionSource(IDs=[0, 7, 0, 9, 0, 11], FieldType="POINT"))  # noqa: F821,E501
picked_table = servermanager.Fetch(picked)
assert picked_table.GetNumberOfColumns() == 4, picked_table.GetNumberOfColumns()

# Array domains: Best View Selector's Array lists 1-component point arrays only, and that domain is optional, so a
# mesh with only the (multi-component) LPS still enables the filter (View Function = Level needs no such array).
best = BestViewSelector(Input=signature)  # noqa: F821
assert best.SMProxy.GetProperty("Input").IsInDomains() == 1, "Best View Selector is greyed out on an LPS-only mesh"
scalar = Calculator(Input=signature, Function="coordsX", ResultArrayName="X")
scalar.UpdatePipeline()
arrays = BestViewSelector(Input=scalar).SMProxy.GetProperty("SelectInputArray").FindDomain("vtkSMArrayListDomain")  # noqa: F821,E501
listed = [arrays.GetString(i) for i in range(arrays.GetNumberOfStrings())]
assert listed == ["X"], f"Best View Selector's Array lists {listed}: only 1-component arrays belong there"

chart = CreateView("XYChartView")
lines = Show(curves, chart)
assert lines.GetXMLName() == "XYChartRepresentation", lines.GetXMLName()
lines.UseIndexForXAxis = 0
lines.XArrayName = "Level"
lines.SeriesVisibility = ["Point 100", "Point 1000"]
chart.BottomAxisTitle = "level k"
chart.LeftAxisTitle = "S_k"
temp = os.environ["LPS_TEST_TEMP"]
os.makedirs(temp, exist_ok=True)
shot = os.path.join(temp, "paraview_signature_curves.png")
SaveScreenshot(shot, chart, ImageResolution=[640, 400])
assert os.path.getsize(shot) > 5000, os.path.getsize(shot)
print(f"signature curves ok: preferred view {preferred}, columns {names}, chart {shot}")
