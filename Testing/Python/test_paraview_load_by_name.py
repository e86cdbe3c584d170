"""The plugin by name: after the set-up lists it in ParaView's paraview.conf
(scripts/register-paraview-plugin.sh, run by `make build`), a pvbatch with no PV_PLUGIN_PATH loads it with
LoadDistributedPlugin('LaplacianPyramid') and runs its filters, and nothing reports an error.

Run by CTest as: python3 test_paraview_load_by_name.py PVBATCH REGISTER_SCRIPT PLUGIN_SO
"""
import os
import subprocess
import sys
import tempfile

pvbatch, register, plugin = sys.argv[1:4]
registered = subprocess.run(["bash", register, plugin], capture_output=True, text=True)
assert registered.returncode == 0, registered.stderr
assert "cannot write" not in registered.stderr, "this check needs ParaView's paraview.conf writable: " + registered.stderr

script = """
from paraview.simple import *
LoadDistributedPlugin('LaplacianPyramid', ns=globals())
sphere = Sphere(ThetaResolution=24, PhiResolution=24)
signature = LaplacianPyramidSignature(Input=sphere)
signature.UpdatePipeline()
data = servermanager.Fetch(signature)
print('LPS components', data.GetPointData().GetArray('LPS').GetNumberOfComponents())
"""
env = {k: v for k, v in os.environ.items() if k not in ("PV_PLUGIN_PATH", "PV_PLUGIN_CONFIG_FILE")}
with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as f:
    f.write(script)
run = subprocess.run([pvbatch, f.name], capture_output=True, text=True, env=env, timeout=240)
os.unlink(f.name)
output = run.stdout + run.stderr
assert run.returncode == 0, output
assert "LPS components 32" in run.stdout, output  # the robust default: 16 levels, two parts each
assert "ERR|" not in output and "Plugin load failed" not in output, output
print("loaded by name ok")
