"""pvbatch: Examples/ParaView/lps_overview.pvsm loads with the plugin (mesh found under Testing/Data), and the
screenshot of its layout (signature | segmentation | best view) matches Testing/Baseline/lps_overview_state.png by
vtkImageDifference, with the threshold of test_image_regression.py. On failure the new image and the difference
image stay in Testing/Temporary; a missing baseline is written there to be reviewed and copied.

    LPS_PLUGIN=... LPS_TEST_DATA=Testing/Data LPS_TEST_BASELINE=Testing/Baseline LPS_TEST_TEMP=/tmp \
        xvfb-run -a pvbatch Testing/Python/test_paraview_state.py
"""
import os

from paraview.simple import GetLayouts, GetSources, LoadPlugin, LoadState, SaveScreenshot
from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter

THRESHOLD = 0.5  # as in test_image_regression.py
HERE = os.path.dirname(os.path.abspath(__file__))
STATE = os.path.join(os.path.dirname(os.path.dirname(HERE)), "Examples", "ParaView", "lps_overview.pvsm")

LoadPlugin(os.environ["LPS_PLUGIN"], remote=False, ns=globals())  # before LoadState: the state uses its proxies
LoadState(STATE, data_directory=os.environ["LPS_TEST_DATA"], restrict_to_data_directory=True)

sources = {name: proxy for (name, _), proxy in GetSources().items()}
reader = sources["psb_cup_21.off"]
assert os.path.samefile(reader.FileName, os.path.join(os.environ["LPS_TEST_DATA"], "psb_cup_21.off")), reader.FileName
for name, xml in (("Signature", "LaplacianPyramidSignature"), ("Segmentation", "LabelSwopSegmentation"),
                  ("BestView", "BestViewSelector")):
    assert sources[name].GetXMLName() == xml, (name, sources[name].GetXMLName())
segments = sources["Segmentation"].CellData["SegmentId"].GetRange(0)
assert segments == (0.0, 1.0), segments  # the handle and the body

layouts = list(GetLayouts().values())
assert len(layouts) == 1, layouts
temp = os.environ["LPS_TEST_TEMP"]
os.makedirs(temp, exist_ok=True)
image = os.path.join(temp, "lps_overview_state.png")
SaveScreenshot(image, layouts[0], ImageResolution=[1200, 400])

baseline = os.path.join(os.environ["LPS_TEST_BASELINE"], "lps_overview_state.png")
if not os.path.exists(baseline):
    raise SystemExit(f"no baseline {baseline}; the new image is {image}")
readers = []
for path in (image, baseline):
    png = vtkPNGReader()
    png.SetFileName(path)
    png.Update()
    readers.append(png)
difference = vtkImageDifference()
difference.SetInputData(readers[0].GetOutput())
difference.SetImageData(readers[1].GetOutput())
difference.Update()
error = difference.GetThresholdedError()
print(f"state screenshot {image}: thresholded image error {error:.3f} (limit {THRESHOLD})")
if error > THRESHOLD:
    writer = vtkPNGWriter()
    writer.SetFileName(os.path.join(temp, "lps_overview_state.diff.png"))
    writer.SetInputConnection(difference.GetOutputPort())
    writer.Write()
    raise SystemExit(f"the state's screenshot differs from the baseline: see {image} and its .diff.png")
print("state ok")
# No sys.exit() on success: exiting pvbatch that way with live render views raised GLXBadContext under Xvfb.
