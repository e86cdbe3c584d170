"""Bad input on the command line: every command of lps on broken files, meshes it cannot use and bad options.

Each run must exit with a positive code (1 for bad input, 2 for bad usage; a negative code would be a signal, i.e.
a crash), print at least one "lps: error: ..." line on stderr and nothing that looks like a crash or a raw VTK dump.
The rendering commands (render, bestview) need the X display: CTest runs this under the Makefile's xvfb-run.
A table of every case and its first error line goes to $LPS_TEST_TEMP/cli_bad_inputs.md.

Unreadable files: CI runs as root, for whom chmod 000 changes nothing, so "unreadable" is a path under a directory
that does not exist (and a directory given as a file).
"""
import os
import shutil
import struct
import subprocess
import sys

lps = os.environ["LPS_BINARY"]
data = os.environ["LPS_TEST_DATA"]
temp = os.path.join(os.environ["LPS_TEST_TEMP"], "cli_bad_inputs")
shutil.rmtree(temp, ignore_errors=True)
os.makedirs(temp)
sphere = os.path.join(data, "sphere.off")
cup = os.path.join(data, "psb_cup_21.off")
human = os.path.join(data, "psb_cup_21_0.seg")

TRIANGLE = "3 0 1 2\n"
THREE_POINTS = "0 0 0\n1 0 0\n0 1 0\n"
garbage = bytes((i * 37 + 11) & 0xFF for i in range(600))

# PLY and STL files that VTK's readers crash on or misread; lps checks them first (Algorithms/MeshFileCheck).
with open(os.path.join(data, "bob_small.ply"), "rb") as f:
    bob_ply = f.read()  # binary PLY, 250 vertices and 500 faces, 9,698 bytes
ASCII_PLY_HEADER = ("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face 1\nproperty list uchar int vertex_indices\nend_header\n")
stl_triangle = struct.pack("<12f", 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0) + b"\0\0"
binary_stl = b"binary".ljust(80, b"\0") + struct.pack("<I", 20) + stl_triangle * 20
ascii_stl_facet = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"

# Files: name -> bytes. Each is broken, or a mesh no command can use.
files = {
    "zero_bytes.off": b"",
    "truncated.off": b"OFF\n4 2 0\n0 0 0\n1 0 0\n",
    "truncated_face.off": ("OFF\n3 1 0\n" + THREE_POINTS + "3 0 1\n").encode(),
    "more_faces_than_present.off": ("OFF\n3 5 0\n" + THREE_POINTS + TRIANGLE + " " * 64).encode(),
    "index_out_of_range.off": ("OFF\n3 1 0\n" + THREE_POINTS + "3 0 1 7\n").encode(),
    "negative_index.off": ("OFF\n3 1 0\n" + THREE_POINTS + "3 0 -1 2\n").encode(),
    "negative_vertex_count.off": ("OFF\n-3 1 0\n" + THREE_POINTS + TRIANGLE).encode(),
    "negative_face_count.off": ("OFF\n3 -1 0\n" + THREE_POINTS + TRIANGLE).encode(),
    "count_2_to_the_31.off": ("OFF\n2147483648 1 0\n" + THREE_POINTS + TRIANGLE).encode(),
    "huge_counts.off": ("OFF\n2147483647 2147483647 0\n" + THREE_POINTS).encode(),
    "corner_count_2_to_the_31.off": ("OFF\n3 1 0\n" + THREE_POINTS + "2147483648 0 1 2\n").encode(),
    "binary_garbage.off": garbage,
    "garbage_after_header.off": b"OFF\n3 1 0\n" + garbage,
    "points_only.off": ("OFF\n3 0 0\n" + THREE_POINTS).encode(),
    "nan_coordinate.off": ("OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n" + TRIANGLE).encode(),
    "binary_garbage.ply": garbage,
    "truncated.ply": bob_ply[:3000],  # VTK: thousands of warnings, then free(): invalid pointer
    "header_only.ply": b"".join(bob_ply.splitlines(keepends=True)[:5]),  # VTK: "Cannot read geometry", then SIGSEGV
    "truncated_ascii.ply": (ASCII_PLY_HEADER + THREE_POINTS + "3 0 1").encode(),  # VTK: an assertion, SIGABRT
    "text_file.ply": b"notes about the bunny\nnot a mesh\n",
    "truncated.stl": binary_stl[:500],  # VTK: 8 of the 20 triangles, no word
    "truncated_ascii.stl": ("solid s\n" + ascii_stl_facet * 2)[:-20].encode(),
    "binary_garbage.vtp": garbage,
    "binary_garbage.obj": garbage,
    "binary_garbage.vtk": garbage,
    "unknown_extension.xyz": ("OFF\n3 1 0\n" + THREE_POINTS + TRIANGLE).encode(),
}
paths = {}
for name, content in files.items():
    paths[name] = os.path.join(temp, name)
    with open(paths[name], "wb") as f:
        f.write(content)
paths["a directory"] = temp
paths["a path under a missing directory"] = os.path.join(temp, "no_such_directory", "mesh.off")

out_vtp = os.path.join(temp, "out.vtp")
out_png = os.path.join(temp, "out.png")
one_face_seg = os.path.join(temp, "one_face.seg")
with open(one_face_seg, "w") as f:
    f.write("0\n")

# Each command on a mesh file, with options that keep a good run short.
commands = {
    "signature": lambda mesh: ["signature", mesh, "-o", out_vtp, "--paper", "--levels", "3"],
    "context": lambda mesh: ["context", mesh, "-o", out_vtp, "--paper", "--levels", "3", "--rings", "1"],
    "match": lambda mesh: ["match", mesh, "--point", "0", "-o", out_vtp, "--paper", "--levels", "3", "--rings", "1"],
    "segment": lambda mesh: ["segment", mesh, "-n", "2", "--paper", "--levels", "3", "--level", "2", "-o", out_vtp],
    "hks": lambda mesh: ["hks", mesh, "-o", out_vtp, "--eigenpairs", "6", "--times", "4"],
    "wks": lambda mesh: ["wks", mesh, "-o", out_vtp, "--eigenpairs", "6", "--energies", "4"],
    "render": lambda mesh: ["render", mesh, "-o", out_png, "--size", "64x64"],
    "bestview": lambda mesh: ["bestview", mesh, "-o", out_png, "--paper", "--levels", "3", "--views", "12", "--size", "64"],
    "evaluate-segmentation": lambda mesh: ["evaluate-segmentation", mesh, one_face_seg, one_face_seg],
}

rows = []
failures = []


def expect_failure(what, args, code=None):
    """Runs lps with args; records a failure unless it exits cleanly non-zero with an lps: error: line."""
    try:
        result = subprocess.run([lps, *args], capture_output=True, timeout=120)
    except subprocess.TimeoutExpired:
        failures.append(f"{what}: hung (over 120 s)")
        return
    stderr = result.stderr.decode("utf-8", "replace")
    errors = [line for line in stderr.splitlines() if line.startswith("lps: error:")]
    problems = []
    if result.returncode <= 0:
        problems.append(f"exit code {result.returncode}" + (" (a signal: crashed)" if result.returncode < 0 else ""))
    if code is not None and result.returncode != code:
        problems.append(f"exit code {result.returncode}, expected {code}")
    if not errors:
        problems.append("no 'lps: error:' line on stderr")
    for marker in ("Traceback", "ERROR: In ", "returned failure for request", "Segmentation fault", "terminate called",
                   "AddressSanitizer", "runtime error:"):
        if marker in stderr:
            problems.append(f"stderr shows '{marker}'")
    if problems:
        failures.append(f"{what}: {'; '.join(problems)}\n  lps {' '.join(args)}\n  stderr: {stderr[:600]}")
    first = errors[0][len("lps: error: "):] if errors else ""
    rows.append((what, result.returncode, first.replace(temp + os.sep, "").replace("|", "/")[:160]))


# 1. Every command on every broken file.
for command, make in commands.items():
    for name, path in paths.items():
        expect_failure(f"{command} / {name}", make(path))

# 1b. The PLY and STL files VTK's readers crash on or misread: exactly one line, which says what is wrong, exit 1.
checked = {"truncated.ply": "is truncated: its header declares 250 vertices and 500 faces, at least 9,698 bytes, "
                            "but the file has 3,000 bytes",
           "header_only.ply": "is truncated: the file ends inside its PLY header",
           "truncated_ascii.ply": "is truncated: the file ends inside line 13 (face 0 of the 1 face",
           "text_file.ply": "is not a PLY file: its first line is 'notes about the bunny'",
           "truncated.stl": "is truncated: its header declares 20 triangles, 1,084 bytes, but the file has 500 bytes",
           "truncated_ascii.stl": "is truncated: the file ends inside line 13, in facet 1"}
for name, message in checked.items():
    result = subprocess.run([lps, "signature", paths[name], "-o", out_vtp], capture_output=True, text=True)
    lines = result.stderr.splitlines()
    if result.returncode != 1 or len(lines) != 1 or message not in lines[0]:
        failures.append(f"signature / {name}: exit {result.returncode}, {len(lines)} stderr lines, expected one with "
                        f"'{message}':\n  {result.stderr[:600]}")

# 2. Meshes that parse but cannot be used by the command.
three_vertices = os.path.join(temp, "three_vertices.off")
with open(three_vertices, "w") as f:
    f.write("OFF\n3 1 0\n" + THREE_POINTS + TRIANGLE)
expect_failure("hks / 3 vertices, 6 eigenpairs", commands["hks"](three_vertices))
expect_failure("wks / 3 vertices, 6 eigenpairs", commands["wks"](three_vertices))
expect_failure("segment / 3 vertices, 4 segments",
               ["segment", three_vertices, "-n", "4", "--paper", "--levels", "3", "--level", "2", "-o", out_vtp])
expect_failure("match / point 3 of 3 vertices",
               ["match", three_vertices, "--point", "3", "-o", out_vtp, "--paper", "--levels", "3", "--rings", "1"])

# 3. Bad options on a good mesh: out of range (1) or not understood (2).
sphere_vtp = os.path.join(temp, "sphere_lps.vtp")
subprocess.run([lps, "signature", sphere, "-o", sphere_vtp, "--paper", "--levels", "3"], check=True, capture_output=True)
options = [
    ("signature --levels 0", ["signature", sphere, "-o", out_vtp, "--paper", "--levels", "0"], 2),
    ("signature --levels -2", ["signature", sphere, "-o", out_vtp, "--paper", "--levels", "-2"], 2),
    ("signature --levels abc", ["signature", sphere, "-o", out_vtp, "--paper", "--levels", "abc"], 2),
    ("signature --levels (no value)", ["signature", sphere, "-o", out_vtp, "--levels"], 2),
    ("signature --sigma -1", ["signature", sphere, "-o", out_vtp, "--paper", "--sigma", "-1"], None),
    ("signature --sigma-factor 0", ["signature", sphere, "-o", out_vtp, "--paper", "--sigma-factor", "0"], None),
    ("signature --normalize sideways", ["signature", sphere, "-o", out_vtp, "--paper", "--normalize", "sideways"], 2),
    ("signature --png-level 9 of 3", ["signature", sphere, "-o", out_vtp, "--paper", "--levels", "3", "--png", out_png,
                                      "--png-level", "9"], 2),
    ("signature, no -o", ["signature", sphere], 2),
    ("signature --bogus", ["signature", sphere, "-o", out_vtp, "--bogus"], 2),
    ("context --rings -1", ["context", sphere_vtp, "-o", out_vtp, "--rings", "-1"], None),
    ("match --point -1", ["match", sphere_vtp, "--point", "-1", "-o", out_vtp], None),
    ("match --point 162 of 162", ["match", sphere_vtp, "--point", "162", "-o", out_vtp], None),
    ("match --point 2^40", ["match", sphere_vtp, "--point", str(2 ** 40), "-o", out_vtp], None),
    ("match -k 0", ["match", sphere_vtp, "--point", "0", "-k", "0", "-o", out_vtp], None),
    ("match --merge-factor -1", ["match", sphere_vtp, "--point", "0", "--merge-factor", "-1", "-o", out_vtp], None),
    ("match, no --point", ["match", sphere_vtp, "-o", out_vtp], 2),
    ("match --source missing", ["match", sphere_vtp, "--source", paths["a path under a missing directory"],
                                "--point", "0", "-o", out_vtp], None),
    ("segment -n 0", ["segment", sphere_vtp, "-n", "0", "-o", out_vtp], None),
    ("segment -n -3", ["segment", sphere_vtp, "-n", "-3", "-o", out_vtp], None),
    ("segment -n 163 of 162", ["segment", sphere_vtp, "-n", "163", "--level", "2", "-o", out_vtp], None),
    ("segment --rings -1", ["segment", sphere_vtp, "-n", "2", "--level", "2", "--rings", "-1", "-o", out_vtp], None),
    ("segment --level 0", ["segment", sphere_vtp, "-n", "2", "--level", "0", "-o", out_vtp], None),
    ("segment --level 4 of 3", ["segment", sphere_vtp, "-n", "2", "--level", "4", "-o", out_vtp], None),
    ("segment --density-sigma -1", ["segment", sphere_vtp, "-n", "2", "--level", "2", "--density-sigma", "-1",
                                    "-o", out_vtp], None),
    ("segment --short-cut -1", ["segment", sphere_vtp, "-n", "2", "--level", "2", "--short-cut", "-1",
                                "-o", out_vtp], 2),
    ("segment --short-cut nan", ["segment", sphere_vtp, "-n", "2", "--level", "2", "--short-cut", "nan",
                                 "-o", out_vtp], 2),
    ("segment --crease-factor -1", ["segment", sphere_vtp, "-n", "2", "--level", "2", "--crease-factor", "-1",
                                    "-o", out_vtp], 2),
    ("segment --crease-factor inf", ["segment", sphere_vtp, "-n", "2", "--level", "2", "--crease-factor", "inf",
                                     "-o", out_vtp], 2),
    ("segment --limbs -1", ["segment", sphere_vtp, "-n", "2", "--level", "2", "--limbs", "-1", "-o", out_vtp], 2),
    ("segment --limbs 64", ["segment", sphere_vtp, "-n", "2", "--level", "2", "--limbs", "64", "-o", out_vtp], 2),
    ("hks --eigenpairs 1", ["hks", sphere, "-o", out_vtp, "--eigenpairs", "1"], None),
    ("hks --eigenpairs 162 of 162", ["hks", sphere, "-o", out_vtp, "--eigenpairs", "162"], None),
    ("hks --times 0", ["hks", sphere, "-o", out_vtp, "--eigenpairs", "6", "--times", "0"], None),
    ("wks --energies -1", ["wks", sphere, "-o", out_vtp, "--eigenpairs", "6", "--energies", "-1"], None),
    ("render --size 1x1", ["render", sphere_vtp, "-o", out_png, "--size", "1x1"], 2),
    ("render --level 9 of 3", ["render", sphere_vtp, "-o", out_png, "--level", "9", "--size", "64x64"], None),
    ("render --array Nope", ["render", sphere_vtp, "-o", out_png, "--array", "Nope", "--size", "64x64"], None),
    ("bestview --views 0", ["bestview", sphere_vtp, "-o", out_png, "--views", "0", "--size", "64"], None),
    ("bestview --level 9 of 3", ["bestview", sphere_vtp, "-o", out_png, "--level", "9", "--size", "64"], None),
    ("evaluate-segmentation, a .seg of another mesh", ["evaluate-segmentation", cup, one_face_seg, human], None),
    ("evaluate-segmentation, a 0-byte .seg", ["evaluate-segmentation", cup, paths["zero_bytes.off"], human], None),
    ("evaluate-segmentation, a garbage .seg", ["evaluate-segmentation", cup, paths["binary_garbage.off"], human],
     None),
    ("evaluate-segmentation, a missing .seg", ["evaluate-segmentation", cup,
                                               paths["a path under a missing directory"], human], None),
    ("evaluate-segmentation --baseline nope", ["evaluate-segmentation", cup, "--baseline", "nope", human], 2),
    ("unknown command", ["sideways", sphere], 2),
]
for what, args, code in options:
    expect_failure(what, args, code)

# No command at all: the usage (no error line: nothing was asked), exit 2.
bare = subprocess.run([lps], capture_output=True, text=True)
if bare.returncode != 2 or not bare.stderr.startswith("usage:"):
    failures.append(f"no command: exit {bare.returncode}, stderr {bare.stderr[:200]}")

with open(os.path.join(os.environ["LPS_TEST_TEMP"], "cli_bad_inputs.md"), "w") as table:
    table.write("| case | exit | first error line |\n|---|---|---|\n")
    for what, code, first in rows:
        table.write(f"| {what} | {code} | {first} |\n")

if failures:
    print(f"{len(failures)} of {len(rows)} cases failed:\n" + "\n".join(failures))
    sys.exit(1)
print(f"cli bad inputs ok: {len(rows)} cases, each a clean non-zero exit with an lps: error: line")
