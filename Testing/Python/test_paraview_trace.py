"""Python tracing of a plugin filter: the trace of applying Laplacian Pyramid Signature with a non-default property
replays in a fresh pvpython and recreates the filter with that property.

    LPS_PLUGIN=.../LaplacianPyramid.so LPS_TEST_DATA=Testing/Data xvfb-run -a pvpython Testing/Python/test_paraview_trace.py

Plugin loading and the trace (decision): in the GUI the plugin is normally loaded before tracing starts (from
PV_PLUGIN_PATH, or as an auto-loaded plugin), so a trace does not load it. The replay must therefore load the plugin
itself: this test replays with PV_PLUGIN_PATH set to the plugin's folder, which is how `pvpython trace.py` and
`paraview --script=trace.py` find it too. (A plugin loaded from the Plugin Manager while tracing shows up in the
trace as a LoadPlugin line with its absolute path; such a trace replays on the same machine only.)
"""
import os
import subprocess
import sys

from paraview import smtrace
from paraview.simple import GetActiveViewOrCreate, LoadPlugin, OpenDataFile, Render, Show

plugin = os.environ["LPS_PLUGIN"]
LoadPlugin(plugin, remote=False, ns=globals())
mesh_path = os.path.join(os.environ["LPS_TEST_DATA"], "teapot_npm.off")

# What the GUI does on Apply: create the filter with the panel's values, show it, render.
smtrace.start_trace()
reader = OpenDataFile(mesh_path)
signature = LaplacianPyramidSignature(registrationName="TracedSignature", Input=reader,  # noqa: F821 (LoadPlugin)
                                      Robust=0, NumberOfLevels=7, ScaleNormalization="Sqrt Area")
view = GetActiveViewOrCreate("RenderView")
Show(signature, view)
Render(view)
trace = smtrace.stop_trace()

assert "LaplacianPyramidSignature(" in trace, trace
assert "NumberOfLevels = 7" in trace or "NumberOfLevels=7" in trace, trace
assert "Robust = 0" in trace or "Robust=0" in trace, trace
assert "LoadPlugin" not in trace, "the trace loads the plugin: update the decision in this test's docstring"

temp = os.environ.get("LPS_TEST_TEMP", "/tmp")
os.makedirs(temp, exist_ok=True)
trace_path = os.path.join(temp, "lps_trace.py")
with open(trace_path, "w") as out:
    out.write(trace)

# The replay: a fresh pvpython, the plugin found on PV_PLUGIN_PATH, the trace run, then the result inspected.
check = f"""
exec(open({trace_path!r}).read())
from paraview.simple import FindSource
f = FindSource("TracedSignature")
assert f is not None and f.GetXMLName() == "LaplacianPyramidSignature", f
assert f.Robust == 0 and f.NumberOfLevels == 7, (f.Robust, f.NumberOfLevels)
assert f.ScaleNormalization == "Sqrt Area", f.ScaleNormalization
f.UpdatePipeline()
assert f.PointData["LPS"].GetNumberOfComponents() == 7
print("replayed: LPS with", f.PointData["LPS"].GetNumberOfComponents(), "levels")
"""
env = dict(os.environ, PV_PLUGIN_PATH=os.path.dirname(plugin))
pvpython = os.environ.get("LPS_PVPYTHON", "pvpython")
result = subprocess.run([pvpython, "--force-offscreen-rendering", "-c", check], env=env, capture_output=True,
                        text=True, timeout=120)
print(result.stdout)
if result.returncode != 0 or "replayed: LPS with 7 levels" not in result.stdout:
    print(result.stderr, file=sys.stderr)
    raise SystemExit(f"the trace {trace_path} did not replay (exit {result.returncode})")
print(f"trace ok: {len(trace.splitlines())} lines in {trace_path}, replayed in a fresh pvpython")
