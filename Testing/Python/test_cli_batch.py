"""lps batch over a folder of good and bad meshes: statuses and summary.csv, an interrupted run (SIGKILL) resumed,
a rerun that computes nothing, two ranks given by the environment one after the other, mpiexec when installed,
the bestview step when there is an X display, files VTK's readers crash on and a mesh whose process crashes, and
bad arguments. Every run's outputs must equal the first run's,
array for array (the computation is deterministic: other processes, thread counts and ranks give the same bits).
"""
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

lps = os.environ["LPS_BINARY"]
data = os.environ["LPS_TEST_DATA"]
root = os.path.join(os.environ["LPS_TEST_TEMP"], "cli_batch")
shutil.rmtree(root, ignore_errors=True)
inputs = os.path.join(root, "in")
os.makedirs(inputs)

GOOD = ["cube.off", "psb_cup_21.off", "sphere.off", "wolf0.off"]
BAD = {
    "empty.off": b"",
    "garbage.off": bytes((i * 37 + 11) & 0xFF for i in range(400)),
    "nan.off": b"OFF\n4 2 0\n0 0 0\nnan 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 2 3\n",
}
for name in GOOD:
    shutil.copy(os.path.join(data, name), inputs)
for name, content in BAD.items():
    with open(os.path.join(inputs, name), "wb") as f:
        f.write(content)
with open(os.path.join(inputs, "notes.txt"), "w") as f:
    f.write("not a mesh: not listed\n")
ALL = sorted(GOOD + list(BAD))
STEPS = ["--steps", "signature,context,segment", "-n", "2", "--levels", "16", "--rings", "6"]
PAPER = ["--paper"]  # the mode of STEPS' --levels (the batch's default is the robust signature)


def batch(out, *extra, env=None, expect=1):
    mode = [] if "--robust" in extra else PAPER
    result = subprocess.run([lps, "batch", inputs, "-o", out, *STEPS, *mode, *extra], capture_output=True, text=True,
                            env=env)
    assert result.returncode == expect, f"exit {result.returncode}, not {expect}:\n{result.stdout}{result.stderr}"
    return result


def summary(out):
    with open(os.path.join(out, "summary.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    assert [row["file"] for row in rows] == ALL, [row["file"] for row in rows]
    return {row["file"]: row for row in rows}


def statuses(out):
    return {name: row["status"] for name, row in summary(out).items()}


def reported(stderr):
    """file -> status word of the one line per mesh that lps batch prints when stderr is not a terminal."""
    lines = [line.split("] ", 1)[1] for line in stderr.splitlines() if line.startswith("lps: batch: ")]
    return {line.split(": ", 1)[0]: line.split(": ", 1)[1].split()[0].rstrip(":") for line in lines}


def final_outputs(out):
    return sorted(name for name in os.listdir(out) if not name.startswith(".") and name != "summary.csv")


def temporaries(out):
    return [name for folder in (out, os.path.join(out, ".lps-batch"))
            for name in os.listdir(folder) if ".tmp-" in name]


def read_vtp(path):
    """Every array of the file (points, connectivity, point and cell arrays); fails on any reader error."""
    errors = []
    reader = vtkXMLPolyDataReader()
    reader.AddObserver(vtkCommand.ErrorEvent, lambda *args: errors.append(args))
    reader.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda *args: errors.append(args))
    reader.SetFileName(path)
    reader.Update()
    mesh = reader.GetOutput()
    assert not errors and mesh.GetNumberOfPoints() > 0, f"{path} does not read back"
    arrays = {"points": vtk_to_numpy(mesh.GetPoints().GetData()),
              "polys": vtk_to_numpy(mesh.GetPolys().GetConnectivityArray())}
    for kind, attributes in (("point", mesh.GetPointData()), ("cell", mesh.GetCellData())):
        for i in range(attributes.GetNumberOfArrays()):
            arrays[f"{kind} {attributes.GetArrayName(i)}"] = vtk_to_numpy(attributes.GetArray(i))
    return arrays


def assert_same_outputs(out, reference):
    assert final_outputs(out) == final_outputs(reference), (final_outputs(out), final_outputs(reference))
    for name in final_outputs(out):
        a, b = os.path.join(out, name), os.path.join(reference, name)
        if name.endswith(".vtp"):
            x, y = read_vtp(a), read_vtp(b)
            assert x.keys() == y.keys(), (name, x.keys(), y.keys())
            for key in x:
                assert numpy.array_equal(x[key], y[key]), f"{name}: {key} differs from {reference}"
        elif name.endswith(".json"):  # the search's own time differs from run to run
            x, y = json.load(open(a)), json.load(open(b))
            assert {k: v for k, v in x.items() if k != "seconds"} == {k: v for k, v in y.items() if k != "seconds"}
        else:
            assert open(a, "rb").read() == open(b, "rb").read(), f"{name} differs from {reference}"


started = time.monotonic()

# (1) One clean run: the bad meshes fail, the good ones are written, exit 1 after all of them.
A = os.path.join(root, "A")
first = batch(A)
expected = {name: "ok" if name in GOOD else "failed" for name in ALL}
assert statuses(A) == expected, statuses(A)
assert reported(first.stderr) == expected, first.stderr
rows = summary(A)
assert rows["psb_cup_21.off"]["points"] == "15198" and rows["psb_cup_21.off"]["triangles"] == "30396", rows
assert all(rows[name]["error"] for name in BAD) and not any(rows[name]["error"] for name in GOOD), rows
assert "OFF file is empty" in rows["empty.off"]["error"] and "NaN" in rows["nan.off"]["error"], rows
assert all(float(rows[name]["total_s"]) > 0 and int(rows[name]["output_bytes"]) > 0 for name in GOOD), rows
assert final_outputs(A) == sorted(f"{os.path.splitext(n)[0]}.{ext}" for n in GOOD for ext in ("vtp", "seg"))
assert not temporaries(A), temporaries(A)
cup = read_vtp(os.path.join(A, "psb_cup_21.vtp"))
assert cup["point LPS"].shape == (15198, 16) and cup["point ContextLPS"].shape == (15198, 16 * 7), \
    (cup["point LPS"].shape, cup["point ContextLPS"].shape)  # --levels and --rings reached the filters
labels = [int(line) for line in open(os.path.join(A, "psb_cup_21.seg"))]
assert labels == list(cup["cell SegmentId"]) and set(labels) == {0, 1}

# (2) Interrupted: SIGKILL while the cup's .vtp is being written (cube.vtp is complete by then), then resumed.
B = os.path.join(root, "B")
os.makedirs(B)
run = subprocess.Popen([lps, "batch", inputs, "-o", B, *STEPS, *PAPER], stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)
deadline = time.monotonic() + 60
while not any(name.startswith(".psb_cup_21.vtp.tmp-") or name == "psb_cup_21.vtp" for name in os.listdir(B)):
    assert run.poll() is None and time.monotonic() < deadline, "the batch ended before the cup was written"
    time.sleep(0.001)
run.send_signal(signal.SIGKILL)
run.wait()
left = temporaries(B)
done_before = sorted(name for name in os.listdir(os.path.join(B, ".lps-batch")) if name.endswith(".done"))
assert "cube.done" in done_before and "wolf0.done" not in done_before, done_before
for name in final_outputs(B):
    if name.endswith(".vtp"):
        read_vtp(os.path.join(B, name))  # never a truncated file under a final name
resumed = batch(B)
skipped = sorted(name for name, status in reported(resumed.stderr).items() if status == "skipped")
assert skipped == sorted(name.replace(".done", ".off") for name in done_before), (skipped, done_before)
assert "cube.off: skipped (done)" in resumed.stderr, resumed.stderr
assert statuses(B) == {**expected, **{name: "skipped" for name in skipped}}, statuses(B)
assert not temporaries(B), temporaries(B)
assert_same_outputs(B, A)

# (3) Everything done: nothing is computed again (the outputs are not even rewritten); only the bad ones retried.
mtimes = {name: os.stat(os.path.join(A, name)).st_mtime_ns for name in final_outputs(A)}
t = time.monotonic()
again = batch(A)
rerun_seconds = time.monotonic() - t
assert statuses(A) == {name: "skipped" if name in GOOD else "failed" for name in ALL}, statuses(A)
assert {name: os.stat(os.path.join(A, name)).st_mtime_ns for name in final_outputs(A)} == mtimes
# (Its time is printed below, not asserted: the skips and the untouched files are the behaviour.)
# Other parameters are other outputs: the record does not match, so the mesh is computed again.
changed = os.path.join(root, "A_other_rings")
shutil.copytree(A, changed)
batch(changed, "--segment-rings", "2")
assert {n for n, s in statuses(changed).items() if s == "ok"} == set(GOOD), statuses(changed)
# Every option of the segment command is a batch option, and each is in the record: a change recomputes.
for option, value in (("--crease-weight", "0.5"), ("--crease-factor", "0.3"), ("--short-cut", "1"), ("--limbs", "2"), ("--boundary-reach", "0.1"),
                      ("--boundary-smoothness", "3"),
                      ("--islands", "keep"), ("--precision", "double")):
    batch(changed, "--segment-rings", "2", option, value)
    assert {n for n, s in statuses(changed).items() if s == "ok"} == set(GOOD), (option, statuses(changed))
with open(os.path.join(changed, ".lps-batch", "cube.done")) as f:
    record = f.read()
assert "version " in record and "precision=double" in record and "islands=" in record, record
# --robust is a flag in batch too (it took the next argument as its value), and a change of mode recomputes.
robust_run = subprocess.run([lps, "batch", inputs, "-o", changed, "--steps", "signature,context,segment", "-n", "2",
                             "--rings", "6", "--segment-rings", "2", "--precision", "double", "--robust"],
                            capture_output=True, text=True)
assert robust_run.returncode == 1, robust_run.stderr  # 1: the bad meshes fail
assert {n for n, s in statuses(changed).items() if s == "ok"} == set(GOOD), statuses(changed)
# With --robust, --levels (in STEPS) is refused, not ignored.
batch(changed, "--robust", expect=2)
with open(os.path.join(changed, ".lps-batch", "cube.done")) as f:
    assert "robust=1" in f.read()

# (4) Shared by two ranks (the variables mpiexec sets), run one after the other: each mesh once, same outputs.
C = os.path.join(root, "C")
seen = {}
for rank in (0, 1):
    env = dict(os.environ, OMPI_COMM_WORLD_RANK=str(rank), OMPI_COMM_WORLD_SIZE="2")
    part = batch(C, env=env)
    mine = reported(part.stderr)
    assert set(mine) == set(ALL[rank::2]) and f"(rank {rank} of 2, 7 meshes in all)" in part.stdout, part
    seen.update(mine)
    if rank == 0:
        assert {n for n, s in statuses(C).items() if s == "pending"} == set(ALL[1::2]), statuses(C)
assert seen == expected and statuses(C) == expected, (seen, statuses(C))
assert_same_outputs(C, A)
mpi = "not installed"
if shutil.which("mpiexec"):
    D = os.path.join(root, "D")
    result = subprocess.run(["mpiexec", "--allow-run-as-root", "--oversubscribe", "-n", "2",
                             lps, "batch", inputs, "-o", D, *STEPS, *PAPER, "--threads", "1"],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode != 0 and result.stdout.count("7 meshes in all") == 2, result  # a mesh failed
    assert statuses(D) == expected, statuses(D)
    assert_same_outputs(D, A)
    # mpiexec aborts the job when a rank exits non-zero: the rank whose only mesh fails at once must wait for
    # the one still computing (G with σ = 8 mean edges takes it a few seconds), or that one is killed.
    uneven, U = os.path.join(root, "in_uneven"), os.path.join(root, "U")
    os.makedirs(uneven)
    shutil.copy(os.path.join(data, "psb_cup_21.off"), os.path.join(uneven, "a.off"))  # rank 0
    open(os.path.join(uneven, "b.off"), "w").close()  # rank 1: empty
    result = subprocess.run(["mpiexec", "--allow-run-as-root", "--oversubscribe", "-n", "2", lps, "batch", uneven,
                             "-o", U, "--steps", "signature", "--paper", "--levels", "8", "--sigma-factor", "8", "--threads", "1"],
                            capture_output=True, text=True, timeout=120)
    assert "1 ok, 0 skipped, 0 failed of 1 meshes (rank 0 of 2" in result.stdout, result
    with open(os.path.join(U, "summary.csv"), newline="") as f:
        assert [row["status"] for row in csv.DictReader(f)] == ["ok", "failed"]
    mpi = "2 ranks of mpiexec"

# (5) The bestview step (renders: X display), on two small meshes, and its resume.
bestview = "skipped (no DISPLAY)"
if os.environ.get("DISPLAY"):
    small = os.path.join(root, "in_small")
    os.makedirs(small)
    for name in ("cube.off", "sphere.off"):
        shutil.copy(os.path.join(data, name), small)
    E = os.path.join(root, "E")
    args = [lps, "batch", small, "-o", E, "--steps", "bestview", "--levels", "8", "--size", "96", "--views", "12"]
    result = subprocess.run(args, capture_output=True, text=True)
    assert result.returncode == 0, result
    assert final_outputs(E) == ["cube.vtp", "cube_bestview.json", "cube_bestview.png",
                                "sphere.vtp", "sphere_bestview.json", "sphere_bestview.png"], final_outputs(E)
    view = json.load(open(os.path.join(E, "sphere_bestview.json")))
    assert view["views_evaluated"] >= 12 and view["score"] > 0, view
    assert open(os.path.join(E, "cube_bestview.png"), "rb").read(8) == b"\x89PNG\r\n\x1a\n"
    assert "point Visible" in read_vtp(os.path.join(E, "cube.vtp"))
    result = subprocess.run(args, capture_output=True, text=True)
    assert result.returncode == 0 and set(reported(result.stderr).values()) == {"skipped"}, result
    bestview = "bestview ok"

# (7) A truncated PLY and a text file named .stl beside a good PLY (VTK's PLY reader aborted the whole batch on the
# first): each bad one is a failed row with the reason, the good one is written, and the exit code 1 says a mesh
# failed.
checked, K = os.path.join(root, "in_checked"), os.path.join(root, "K")
os.makedirs(checked)
with open(os.path.join(data, "bob_small.ply"), "rb") as f:
    bob = f.read()
for name, content in (("good.ply", bob), ("cut.ply", bob[:3000]), ("notes.stl", b"not a mesh\n")):
    with open(os.path.join(checked, name), "wb") as f:
        f.write(content)
result = subprocess.run([lps, "batch", checked, "-o", K, "--steps", "signature", "--paper", "--levels", "4"],
                        capture_output=True, text=True, timeout=60)
assert result.returncode == 1, result
with open(os.path.join(K, "summary.csv"), newline="") as f:
    rows = {row["file"]: row for row in csv.DictReader(f)}
assert {name: row["status"] for name, row in rows.items()} == {"cut.ply": "failed", "good.ply": "ok",
                                                               "notes.stl": "failed"}, rows
assert "is truncated: its header declares 250 vertices and 500 faces" in rows["cut.ply"]["error"], rows
assert "is not an STL file" in rows["notes.stl"]["error"], rows
assert final_outputs(K) == ["good.vtp"] and read_vtp(os.path.join(K, "good.vtp"))["point LPS"].shape == (250, 4)


def children(pid):
    """The processes whose parent is pid (from /proc)."""
    found = []
    for entry in os.listdir("/proc"):
        try:
            with open(f"/proc/{entry}/stat") as f:
                if entry.isdigit() and int(f.read().rsplit(")", 1)[1].split()[1]) == pid:
                    found.append(int(entry))
        except (OSError, ValueError, IndexError):
            pass
    return found


# A crash in a step (a SIGSEGV sent to the process that computes the first mesh) fails that mesh only.
crashing, Z = os.path.join(root, "in_crash"), os.path.join(root, "Z")
os.makedirs(crashing)
shutil.copy(os.path.join(data, "psb_cup_21.off"), os.path.join(crashing, "a.off"))  # seconds with σ = 8 mean edges
shutil.copy(os.path.join(data, "cube.off"), os.path.join(crashing, "b.off"))
run = subprocess.Popen([lps, "batch", crashing, "-o", Z, "--steps", "signature", "--paper", "--levels", "8", "--sigma-factor",
                        "8", "--threads", "1"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
deadline = time.monotonic() + 10
while not children(run.pid):
    assert run.poll() is None and time.monotonic() < deadline, "no child process computes the first mesh"
    time.sleep(0.001)
os.kill(children(run.pid)[0], signal.SIGSEGV)
stdout, stderr = run.communicate(timeout=60)
assert run.returncode == 1 and "1 ok, 0 skipped, 1 failed of 2 meshes" in stdout, (stdout, stderr)
with open(os.path.join(Z, "summary.csv"), newline="") as f:
    rows = {row["file"]: row for row in csv.DictReader(f)}
assert rows["a.off"]["status"] == "failed" and "crashed in the" in rows["a.off"]["error"] and \
    "(signal 11, Segmentation fault)" in rows["a.off"]["error"] and rows["b.off"]["status"] == "ok", rows
assert final_outputs(Z) == ["b.vtp"] and not temporaries(Z), (final_outputs(Z), temporaries(Z))

# (6) Bad arguments: one lps: error: line, exit 2; --help documents the options.
for bad, message in (([], "needs one input folder"),
                     ([os.path.join(inputs, "cube.off"), "-o", os.path.join(root, "X")], "is not a directory"),
                     ([os.path.join(root, "missing"), "-o", os.path.join(root, "X")], "does not exist"),
                     ([inputs, "-o", os.path.join(root, "X"), "--steps", "signature,paint"], "unknown step 'paint'"),
                     ([inputs, "-o", os.path.join(root, "X"), "--steps", "segment"], "needs -n"),
                     ([inputs, "-o", os.path.join(root, "X"), "--function", "array"], "--function expects"),
                     ([inputs, "-o", inputs], "must differ")):
    result = subprocess.run([lps, "batch", *bad], capture_output=True, text=True)
    errors = [line for line in result.stderr.splitlines() if line.startswith("lps: error:")]
    assert result.returncode == 2 and len(errors) == 1 and message in errors[0], (bad, result.stderr)
assert not os.path.exists(os.path.join(root, "X"))
usage = subprocess.run([lps, "batch", "--help"], capture_output=True, text=True)
documented = ("--steps", "summary.csv", "OMPI_COMM_WORLD_RANK", ".lps-batch", "ranks.lock", "--segments", "--size",
              "--crease-weight", "--crease-factor", "--short-cut", "--limbs", "--boundary-reach", "--islands", "--up", "--viewpoints",
              "--precision")
assert usage.returncode == 0 and all(word in usage.stdout for word in documented), usage

for scratch in ("A_other_rings", "B", "C", "D", "K", "Z"):  # 29 MB each; A stays for a look
    shutil.rmtree(os.path.join(root, scratch), ignore_errors=True)
print(f"batch CLI ok: {len(GOOD)} good and {len(BAD)} bad meshes; killed with {len(left)} temporaries left, "
      f"resumed with {len(skipped)} skipped; rerun of a finished batch {rerun_seconds:.2f} s; ranks: 2 by "
      f"environment, {mpi}; {bestview}; a truncated PLY, a text STL and a crashed step reported; "
      f"{time.monotonic() - started:.1f} s in all")
