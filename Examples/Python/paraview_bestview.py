"""Best-view selection through ParaView's Python (pvbatch or pvpython), the way the GUI runs it.

    xvfb-run -a pvbatch Examples/Python/paraview_bestview.py \
        build/lib/paraview-5.11/plugins/LaplacianPyramid/LaplacianPyramid.so Testing/Data/bunny_npm.off bunny_best.png

Loads the plugin, opens the mesh, applies Laplacian Pyramid Signature and Best View Selector (f = level 1),
sets the render view's camera to the best view (the field data BestViewPosition, BestViewFocalPoint, BestViewUp,
BestViewAngle) and saves a screenshot coloured by f.
"""
import sys

from paraview import servermanager
from paraview.simple import ColorBy, GetActiveViewOrCreate, LoadPlugin, OpenDataFile, SaveScreenshot, Show

if len(sys.argv) != 4:
    raise SystemExit(__doc__)
plugin, mesh_path, screenshot = sys.argv[1:]
LoadPlugin(plugin, remote=False, ns=globals())

mesh = OpenDataFile(mesh_path)
signature = LaplacianPyramidSignature(Input=mesh)  # noqa: F821 (defined by LoadPlugin)
best = BestViewSelector(Input=signature)  # noqa: F821
best.ViewFunction = "Level"
best.Level = 1
best.UpdatePipeline()

# The camera is field data of port 0: fetch it (a few numbers; Fetch brings the mesh along).
field = servermanager.Fetch(best).GetFieldData()
position, focal, up = (field.GetArray(name).GetTuple3(0) for name in
                       ("BestViewPosition", "BestViewFocalPoint", "BestViewUp"))
angle = field.GetArray("BestViewAngle").GetTuple1(0)
score = field.GetArray("BestViewScore").GetTuple1(0)

view = GetActiveViewOrCreate("RenderView")
display = Show(best, view)
ColorBy(display, ("POINTS", "ViewFunction"))
display.SetScalarBarVisibility(view, True)
view.CameraPosition = list(position)
view.CameraFocalPoint = list(focal)
view.CameraViewUp = list(up)
view.CameraViewAngle = angle
view.CameraParallelProjection = 0
SaveScreenshot(screenshot, view, ImageResolution=[768, 512])
print(f"best view from {position} (U = {score:.6g}, {int(field.GetArray('ViewsEvaluated').GetTuple1(0))} views)")
print(f"wrote {screenshot}")
