"""The robust mode on the command line (the default of signature, context, match and segment; --paper the paper's):
lps signature and lps context write the robust arrays under their usual names with the mode in field data, the
robust context does not change when the mesh is scaled (its scales are in surface units) while the paper's does,
and match and segment run on it; bad input still exits non-zero."""
import os
import subprocess

from lps_cli import field_value, read_vtp, run
from vtkmodules.util.numpy_support import vtk_to_numpy

lps = os.environ["LPS_BINARY"]
data = os.environ["LPS_TEST_DATA"]
temp = os.environ["LPS_TEST_TEMP"]
os.makedirs(temp, exist_ok=True)
bunny = os.path.join(data, "bunny_npm.off")




# The robust signature: 16 levels, each split into its positive and negative part.
signature = os.path.join(temp, "robust_signature.vtp")
run("signature", bunny, "--robust", "-o", signature, "--quiet")
mesh = read_vtp(signature)
assert mesh.GetPointData().GetArray("LPS").GetNumberOfComponents() == 32
assert field_value(mesh, "LPSRobust") == 1.0
default = os.path.join(temp, "default_signature.vtp")
run("signature", bunny, "-o", default, "--quiet")
assert read_vtp(default).GetPointData().GetArray("LPS").GetNumberOfComponents() == 32  # the default: robust
assert field_value(read_vtp(default), "LPSRobust") == 1.0
paper = os.path.join(temp, "paper_signature.vtp")
run("signature", bunny, "--paper", "-o", paper, "--quiet")
assert read_vtp(paper).GetPointData().GetArray("LPS").GetNumberOfComponents() == 30
assert field_value(read_vtp(paper), "LPSRobust") in (None, 0.0)
run("signature", bunny, "--paper", "--robust", "-o", paper, expect="fail")

# Its picture shows level k as S_k+ + S_k- (16 levels, not 32 components): level 17 is refused before any work.
refused = run("signature", bunny, "-o", os.path.join(temp, "never.vtp"), "--png", os.path.join(temp, "n.png"),
              "--png-level", "17", expect=2)
assert "1..16" in refused.stderr, refused.stderr

# The robust context (8 heat scales + the signature itself: 32 x 9 values), and its scale invariance.
with open(bunny) as off:
    lines = [line for line in off.read().split("\n")]
vertices = int(lines[1].split()[0])
scaled_off = os.path.join(temp, "bunny_x10.off")
with open(scaled_off, "w") as out:
    out.write("\n".join(lines[:2]) + "\n")
    for line in lines[2:2 + vertices]:
        out.write(" ".join(repr(10.0 * float(x)) for x in line.split()) + "\n")
    out.write("\n".join(lines[2 + vertices:]))
contexts = {}
for mode in ("robust", "paper"):
    for name, path in (("x1", bunny), ("x10", scaled_off)):
        out = os.path.join(temp, f"context_{mode}_{name}.vtp")
        run("context", path, "-o", out, "--quiet", *(["--robust"] if mode == "robust" else ["--paper"]))
        contexts[mode, name] = vtk_to_numpy(read_vtp(out).GetPointData().GetArray("ContextLPS"))
assert contexts["robust", "x1"].shape == (1839, 34 * 11), contexts["robust", "x1"].shape  # 32 values and 2 of handedness
assert field_value(read_vtp(os.path.join(temp, "context_robust_x1.vtp")), "ContextRobust") == 1.0
assert field_value(read_vtp(os.path.join(temp, "context_robust_x1.vtp")), "ContextBands") == 1.0


def relative(a, b):
    return float(((a - b) ** 2).sum() ** 0.5 / (b ** 2).sum() ** 0.5)


robust_change = relative(contexts["robust", "x10"], contexts["robust", "x1"])
paper_change = relative(contexts["paper", "x10"], contexts["paper", "x1"])
print(f"scaling the bunny by 10 changes the robust context by {robust_change:.1e}, the paper's by {paper_change:.2f}")
assert robust_change < 1e-6, robust_change
assert paper_change > 1.0, paper_change

# Consumers of the signature run on the robust one.
matched = run("match", bunny, "--point", "100", "--robust", "-o", os.path.join(temp, "robust_match.vtp"),
              "--candidates", os.path.join(temp, "robust_candidates.csv"))
assert len(open(os.path.join(temp, "robust_candidates.csv")).read().strip().split("\n")) >= 2
# The 'wrote' line gives the table's size once it is written (it said 0 bytes while the stream was open).
size = os.path.getsize(os.path.join(temp, "robust_candidates.csv"))
assert f"robust_candidates.csv ({size} bytes;" in matched.stderr, (size, matched.stderr)
cup = os.path.join(data, "psb_cup_21.off")
out = run("segment", cup, "-n", "2", "--robust", "-o", os.path.join(temp, "robust_cup.vtp"), "--quiet").stdout
assert "segments 2 " in out, out

# The default of context, segment and batch is the robust signature too; curve's is the paper's.
context_default = os.path.join(temp, "context_default.vtp")
run("context", bunny, "-o", context_default, "--quiet")
assert field_value(read_vtp(context_default), "ContextRobust") == 1.0
assert read_vtp(context_default).GetPointData().GetArray("ContextLPS").GetNumberOfComponents() == 374
segmented = os.path.join(temp, "cup_default.vtp")
run("segment", cup, "-n", "2", "-o", segmented, "--quiet")
assert field_value(read_vtp(segmented), "LPSRobust") == 1.0
folder, results = os.path.join(temp, "batch_in"), os.path.join(temp, "batch_out")
os.makedirs(folder, exist_ok=True)
with open(bunny) as src, open(os.path.join(folder, "bunny.off"), "w") as dst:
    dst.write(src.read())
run("batch", folder, "-o", results, "--steps", "signature", "--quiet")
assert read_vtp(os.path.join(results, "bunny.vtp")).GetPointData().GetArray("LPS").GetNumberOfComponents() == 32
curves = run("curve", bunny, "--point", "100").stdout.strip().split("\n")
assert len(curves) == 31, len(curves)  # the header and the paper's 30 levels

# Small holes are capped for the heat steps (field data LPSHoleCaps: caps, longest rim); --hole-caps 0 leaves them
# open, and changes the values; --hole-caps is the robust signature's and checked before the work.
holed = os.path.join(temp, "holed.off")
with open(bunny) as f:
    header, body = f.readline(), f.read().split()
counts = [int(v) for v in body[:3]]
numbers = body[3:]
vertices = [" ".join(numbers[3 * i:3 * i + 3]) for i in range(counts[0])]
faces, at = [], 3 * counts[0]
for _ in range(counts[1]):
    size = int(numbers[at])
    face = numbers[at:at + size + 1]
    at += size + 1
    if "0" not in face[1:]:
        faces.append(" ".join(face))
with open(holed, "w") as f:
    f.write(f"OFF\n{counts[0]} {len(faces)} 0\n" + "\n".join(vertices) + "\n" + "\n".join(faces) + "\n")
capped_out, open_out = os.path.join(temp, "capped.vtp"), os.path.join(temp, "open.vtp")
run("signature", holed, "-o", capped_out, "--quiet")
run("signature", holed, "-o", open_out, "--hole-caps", "0", "--quiet")
capped, opened = read_vtp(capped_out), read_vtp(open_out)
assert capped.GetFieldData().GetArray("LPSHoleCaps").GetValue(0) == 1, "one hole, capped"
assert capped.GetFieldData().GetArray("LPSHoleCaps").GetValue(1) == 1, "the default longest rim"
assert opened.GetFieldData().GetArray("LPSHoleCaps").GetValue(0) == 0
assert relative(vtk_to_numpy(capped.GetPointData().GetArray("LPS")), vtk_to_numpy(opened.GetPointData().GetArray("LPS"))) > 0
refused = run("signature", holed, "--paper", "--hole-caps", "1", "-o", os.path.join(temp, "x.vtp"), expect=2)
assert "--hole-caps" in refused.stderr and "--paper" in refused.stderr, refused.stderr
for bad in ("-1", "nan", "x"):
    run("context", holed, "--hole-caps", bad, "-o", os.path.join(temp, "x.vtp"), expect=2)
again = run("context", capped_out, "--hole-caps", "0", "-o", os.path.join(temp, "again.vtp"))
assert "computed again, as --hole-caps asks" in again.stderr, again.stderr
assert read_vtp(os.path.join(temp, "again.vtp")).GetFieldData().GetArray("LPSHoleCaps").GetValue(0) == 0

# --rings counts the robust context's heat-average scales (34 values each: 16 levels x 2 and the handedness pair),
# and no warning about the paper's properties comes with it.
scales = run("context", bunny, "--rings", "4", "-o", os.path.join(temp, "scales.vtp"), "--quiet")
assert "warning" not in scales.stderr, scales.stderr
assert read_vtp(os.path.join(temp, "scales.vtp")).GetPointData().GetArray("ContextLPS").GetNumberOfComponents() == 34 * 5
segmented = run("segment", bunny, "-n", "3", "-o", os.path.join(temp, "segmented.vtp"), "--quiet")
assert "warning" not in segmented.stderr, segmented.stderr

# Bad input stays an error in the robust mode.
empty = os.path.join(temp, "no_triangles.off")
with open(empty, "w") as f:
    f.write("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
run("context", empty, "--robust", "-o", os.path.join(temp, "x.vtp"), expect="fail")
nan = os.path.join(temp, "nan.off")
with open(nan, "w") as f:
    f.write("OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n")
run("signature", nan, "--robust", "-o", os.path.join(temp, "x.vtp"), expect="fail")

# A full disk while the context (6.5 MB for wolf0: several of the writer's 4 MB buffers) is written: one error line
# naming the cause, no hang.
if os.path.exists("/dev/full"):
    full = os.path.join(temp, "full.vtp")
    if os.path.lexists(full):
        os.remove(full)
    os.symlink("/dev/full", full)
    result = subprocess.run([lps, "context", os.path.join(data, "wolf0.off"), "--robust", "-o", full, "--quiet"],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 1 and "No space left on device" in result.stderr, (result.returncode, result.stderr)
print("robust CLI ok")
