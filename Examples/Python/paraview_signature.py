"""3DLPS through ParaView's Python (pvbatch or pvpython), the way the GUI runs it.

    xvfb-run -a pvbatch Examples/Python/paraview_signature.py \
        build/lib/paraview-5.11/plugins/LaplacianPyramid/LaplacianPyramid.so Testing/Data/bunny_npm.off bunny.png

Loads the plugin, opens the mesh (the plugin's OFF reader is picked by the .off extension), applies
Laplacian Pyramid Signature (the robust one, the default), colours by level 1's bulges (component S1+) and saves
a screenshot. `signature.Robust = 0` gives the paper's signature instead, whose components are S1..S30.
"""
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, LoadPlugin, OpenDataFile, ResetCamera, SaveScreenshot,
                             Show)

if len(sys.argv) != 4:
    raise SystemExit(__doc__)
plugin, mesh_path, screenshot = sys.argv[1:]
LoadPlugin(plugin, remote=False, ns=globals())

mesh = OpenDataFile(mesh_path)
signature = LaplacianPyramidSignature(Input=mesh)  # noqa: F821 (defined by LoadPlugin)

view = GetActiveViewOrCreate("RenderView")
display = Show(signature, view)
ColorBy(display, ("POINTS", "LPS", "S1+"))
display.SetScalarBarVisibility(view, True)
ResetCamera(view)
SaveScreenshot(screenshot, view, ImageResolution=[800, 600])
print(f"wrote {screenshot}")
