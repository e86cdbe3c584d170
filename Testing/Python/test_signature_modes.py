"""No option ignored without a word, and the mode of every array known: an option that asks for another signature
recomputes the input's LPS (with a note), the robust mode (the default, or --robust) refuses the paper's pyramid
options without --paper, the context follows the mode recorded in the field data, and the filters refuse to mix the
robust and the paper's arrays."""
import os
import subprocess

import lps
from lps_cli import field_value, read_vtp, run
from vtkmodules.vtkCommonCore import vtkCommand

data = os.environ["LPS_TEST_DATA"]
temp = os.path.join(os.environ["LPS_TEST_TEMP"], "signature_modes")
os.makedirs(temp, exist_ok=True)
bunny = os.path.join(data, "bunny_npm.off")




paper = os.path.join(temp, "bunny_lps.vtp")
run("signature", bunny, "--paper", "-o", paper, "--quiet")
# (1) --levels on an input with a 30-level LPS: computed again with 10 levels, said on stderr.
ten = os.path.join(temp, "context_10.vtp")
result = run("context", paper, "--paper", "--levels", "10", "-o", ten)
assert "computed again, as --levels asks" in result.stderr, result.stderr
assert read_vtp(ten).GetPointData().GetArray("ContextLPS").GetNumberOfComponents() == 10 * 11
# ... and without such an option the input's LPS serves as it is.
kept = os.path.join(temp, "context_kept.vtp")
result = run("context", paper, "-o", kept)
assert "computed again" not in result.stderr and \
    read_vtp(kept).GetPointData().GetArray("ContextLPS").GetNumberOfComponents() == 30 * 11
# segment --sigma-factor on an input with LPS: the signature is recomputed with it.
result = run("segment", paper, "--paper", "-n", "3", "--sigma-factor", "2", "-o", os.path.join(temp, "segments.vtp"))
assert "computed again, as --sigma-factor asks" in result.stderr, result.stderr
assert abs(field_value(read_vtp(os.path.join(temp, "segments.vtp")), "LPSSigma") - 2 * field_value(read_vtp(paper), "LPSSigma")) < 1e-9

# (2) --robust with an option of the paper's pyramid: refused, naming the option; without a mode (the robust
# default) refused too, naming --paper.
for option, value in (("--levels", "5"), ("--sigma-factor", "2"), ("--normalize", "area")):
    bad = run("signature", bunny, "--robust", option, value, "-o", os.path.join(temp, "never.vtp"), expect=2)
    assert option in bad.stderr and "--robust" in bad.stderr, bad.stderr
    bad = run("signature", bunny, option, value, "-o", os.path.join(temp, "never.vtp"), expect=2)
    assert option in bad.stderr and "--paper" in bad.stderr, bad.stderr
assert not os.path.exists(os.path.join(temp, "never.vtp"))

# (3) A robust LPS read from a file: the context follows its mode (the robust context, 34 x 11 values).
robust = os.path.join(temp, "bunny_robust.vtp")
run("signature", bunny, "--robust", "-o", robust, "--quiet")
followed = os.path.join(temp, "context_of_robust.vtp")
run("context", robust, "-o", followed, "--quiet")
mesh = read_vtp(followed)
assert field_value(mesh, "ContextRobust") == 1.0 and mesh.GetPointData().GetArray("ContextLPS").GetNumberOfComponents() == 374
# --robust on a paper-mode LPS: computed again in the robust mode; --paper on a robust one: in the paper's.
result = run("context", paper, "--robust", "-o", os.path.join(temp, "robust_again.vtp"))
assert "computed again, as --robust asks" in result.stderr, result.stderr
result = run("context", robust, "--paper", "-o", os.path.join(temp, "paper_again.vtp"))
assert "computed again, as --paper asks" in result.stderr, result.stderr
assert read_vtp(os.path.join(temp, "paper_again.vtp")).GetPointData().GetArray("ContextLPS").GetNumberOfComponents() == 330


# (4) The filters check the recorded mode.
def errors_of(algorithm):
    messages = []
    algorithm.AddObserver(vtkCommand.ErrorEvent, lambda caller, event: messages.append(event))
    algorithm.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda caller, event: messages.append(event))
    algorithm.Update()
    return messages


context = lps.vtkContextSignature()
context.SetInputData(read_vtp(robust))
context.SetRobust(False)
assert errors_of(context) and context.GetOutput().GetNumberOfPoints() == 0
matcher = lps.vtkSignatureMatcher()
matcher.SetInputData(read_vtp(followed))
matcher.SetSourceData(read_vtp(kept))
matcher.SetSourcePointId(100)
assert errors_of(matcher) and matcher.GetOutput().GetNumberOfPoints() == 0
# The records of an earlier run go when a filter replaces its array: the paper's signature of a robust file keeps
# no LPSRobust, the paper's context of a robust context no ContextRobust or ContextScales (the matcher would read
# them), and the input keeps its own.
paper_signature = lps.vtkLaplacianPyramidSignature()
paper_signature.SetRobust(False)
paper_signature.SetInputData(read_vtp(followed))
paper_signature.SetNumberOfLevels(5)
paper_context = lps.vtkContextSignature()
paper_context.SetRobust(False)
paper_context.SetInputConnection(paper_signature.GetOutputPort())
paper_context.SetNumberOfRings(2)
paper_context.Update()
replaced = paper_context.GetOutput()
for record in ("LPSRobust", "LPSDiffusionTimes", "ContextRobust", "ContextScales", "ContextHandedness"):
    assert field_value(replaced, record) is None, record
assert replaced.GetPointData().GetArray("ContextLPS").GetNumberOfComponents() == 5 * 3
assert field_value(paper_signature.GetInputDataObject(0, 0), "ContextRobust") == 1.0

# (5) The segmentation of a robust LPS uses |h_k| = S_k+ + S_k- of RobustLevel k: the same as segmenting a one-level
# signature that holds that sum.
from vtkmodules.vtkCommonCore import vtkDoubleArray  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkPolyData  # noqa: E402

robust_mesh = read_vtp(robust)
values = robust_mesh.GetPointData().GetArray("LPS")
k = 5
summed = vtkDoubleArray()
summed.SetName("LPS")
summed.SetNumberOfTuples(values.GetNumberOfTuples())
for i in range(values.GetNumberOfTuples()):
    summed.SetValue(i, values.GetComponent(i, 2 * (k - 1)) + values.GetComponent(i, 2 * (k - 1) + 1))
one_level = vtkPolyData()
one_level.SetPoints(robust_mesh.GetPoints())
one_level.SetPolys(robust_mesh.GetPolys())
one_level.GetPointData().AddArray(summed)
variations = []
for mesh_in, robust_level in ((robust_mesh, k), (one_level, None)):
    segmentation = lps.vtkLabelSwopSegmentation()
    segmentation.SetInputData(mesh_in)
    segmentation.SetNumberOfSegments(4)
    segmentation.SetSigma(0.05)
    if robust_level:
        segmentation.SetRobustLevel(robust_level)
    else:
        segmentation.SetLevel(1)
    segmentation.Update()
    array = segmentation.GetOutput().GetPointData().GetArray("LocalVariation")
    variations.append([array.GetValue(i) for i in range(array.GetNumberOfTuples())])
assert max(abs(a - b) for a, b in zip(*variations)) < 1e-6, "robust level k is not S_k+ + S_k-"
bad = lps.vtkLabelSwopSegmentation()
bad.SetInputData(robust_mesh)
bad.SetRobustLevel(17)
assert errors_of(bad)
run("segment", robust, "-n", "3", "--robust-level", "17", "-o", os.path.join(temp, "never.vtp"), expect=2)
# --level with the robust signature would be ignored: refused, naming --robust-level.
for command in (["segment", bunny, "--robust"], ["segment", bunny], ["segment", robust]):
    refused = run(*command, "-n", "3", "--level", "5", "-o", os.path.join(temp, "never.vtp"), expect=2)
    assert "--robust-level" in refused.stderr, refused.stderr
assert not os.path.exists(os.path.join(temp, "never.vtp"))
# (6) The best view of a robust LPS reads level k as |h_k| = S_k+ + S_k- too (its ViewFunction array).
import numpy as np  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

selector = lps.vtkBestViewSelector()
selector.SetInputData(robust_mesh)
selector.SetLevel(k)
selector.SetVisibility(lps.vtkBestViewSelector.VISIBILITY_RAY_CAST)
selector.SetNumberOfCandidateViews(6)
selector.SetNumberOfSeedViews(0)
selector.Update()
lps_values = vtk_to_numpy(values)
view_function = vtk_to_numpy(selector.GetOutput().GetPointData().GetArray("ViewFunction"))
assert np.allclose(view_function, lps_values[:, 2 * (k - 1)] + lps_values[:, 2 * (k - 1) + 1]), "not S_k+ + S_k-"
selector.SetLevel(17)
assert errors_of(selector)  # 16 levels, not 32 components
print("signature modes ok")
