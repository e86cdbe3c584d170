"""What a new user meets first on the command line: help for every command, outputs checked before the work,
one 'wrote' line per file, progress and warnings on stderr for long work, --quiet, --threads.

Each check could fail: it runs the built lps and reads its exit code, stdout and stderr.
"""
import os
import shutil
import subprocess
import sys
import time

lps = os.environ["LPS_BINARY"]
data = os.environ["LPS_TEST_DATA"]
temp = os.path.join(os.environ["LPS_TEST_TEMP"], "cli_first_use")
shutil.rmtree(temp, ignore_errors=True)
os.makedirs(temp)
bunny = os.path.join(data, "bunny_npm.off")
sphere = os.path.join(data, "sphere.off")
failures = []


def run(*args, timeout=300, env=None):
    return subprocess.run([lps, *args], capture_output=True, text=True, timeout=timeout, env=env)


def check(condition, what, result=None):
    if not condition:
        detail = ""
        if result is not None:
            detail = f"\n  exit {result.returncode}\n  stdout: {result.stdout[:800]}\n  stderr: {result.stderr[:800]}"
        failures.append(what + detail)


# 1. lps --help lists every command with a line each; lps CMD --help (and -h) gives the usage and one line per
#    option, with its default or range, exit 0.
commands = ["signature", "context", "match", "segment", "bestview", "render", "hks", "wks",
            "evaluate-segmentation", "batch"]
general = run("--help")
check(general.returncode == 0, "lps --help: exit 0", general)
for command in commands:
    check(any(line.strip().startswith(command + " ") for line in general.stdout.splitlines()),
          f"lps --help lists {command}", general)
for command in commands:
    for flag in ("--help", "-h"):
        result = run(command, flag)
        check(result.returncode == 0, f"lps {command} {flag}: exit 0", result)
        check(result.stdout.startswith(f"usage: lps {command}"), f"lps {command} {flag}: starts with the usage",
              result)
        if command == "batch":  # its options are listed by step, as the steps' own commands name them
            check("--steps" in result.stdout and "--threads" in result.stdout, f"lps batch {flag}: the options",
                  result)
        else:
            option_lines = [line for line in result.stdout.splitlines() if line.startswith("  -")]
            check(len(option_lines) >= 2, f"lps {command} {flag}: one line per option", result)
    # Every option line of the commands with typed options says its default, its range, or that it is required.
    if command not in ("evaluate-segmentation", "batch"):
        result = run(command, "--help")
        entries = []  # an option's first line with its wrapped continuation lines
        for line in result.stdout.splitlines():
            if line.startswith("  -"):
                entries.append(line)
            elif entries and line.startswith("      ") and line.strip():
                entries[-1] += " " + line.strip()
        for line in entries:
            if not line.strip().startswith("--help"):
                words = line.split()
                takes_value = len(words) > 1 and not words[1][0].islower() or "|" in line.split("  ")[1]
                if takes_value and not any(k in line for k in ("default", "required", "also write", "also render",
                                                               "of --function", "the mesh the source")):
                    failures.append(f"lps {command} --help: no default or range in '{line.strip()}'")
# --help wins over a missing input: nothing is computed.
result = run("signature", "--help", "-o", os.path.join(temp, "never.vtp"))
check(result.returncode == 0 and not os.path.exists(os.path.join(temp, "never.vtp")),
      "lps signature --help -o x: help, nothing written", result)

# 2. Outputs checked before any work.
missing = os.path.join(temp, "no_such_folder")
for what, args in [
        ("signature -o in a missing folder", ["signature", bunny, "-o", os.path.join(missing, "o.vtp")]),
        ("bestview -o in a missing folder", ["bestview", bunny, "-o", os.path.join(missing, "b.png")]),
        ("segment --png in a missing folder", ["segment", bunny, "-n", "2", "-o", os.path.join(temp, "s.vtp"),
                                               "--png", os.path.join(missing, "s.png")]),
        ("segment --seg in a missing folder", ["segment", bunny, "-n", "2", "-o", os.path.join(temp, "s.vtp"),
                                               "--seg", os.path.join(missing, "s.seg")]),
        ("match --candidates in a missing folder", ["match", bunny, "--point", "1", "-o", os.path.join(temp, "m.vtp"),
                                                    "--candidates", os.path.join(missing, "c.csv")]),
        ("render -o in a missing folder", ["render", bunny, "-o", os.path.join(missing, "r.png")]),
        ("hks -o in a missing folder", ["hks", bunny, "-o", os.path.join(missing, "h.vtp")])]:
    start = time.perf_counter()
    result = run(*args)
    seconds = time.perf_counter() - start
    check(result.returncode == 2 and "does not exist" in result.stderr, f"{what}: exit 2, 'does not exist'", result)
    check(seconds < 2.0, f"{what}: refused at once (took {seconds:.1f} s)")
    check("disk space" not in result.stderr, f"{what}: no 'Ran out of disk space'", result)
check(not os.path.exists(os.path.join(temp, "s.vtp")), "segment with a bad --png wrote nothing")
result = run("signature", bunny, "-o", os.path.join(temp, "t.txt"))
check(result.returncode == 2 and "'.txt'" in result.stderr and not os.path.exists(os.path.join(temp, "t.txt")),
      "signature -o t.txt: refused, naming the extension", result)
result = run("signature", bunny, "-o", temp)
check(result.returncode == 2 and "folder" in result.stderr, "signature -o FOLDER: refused", result)
result = run("render", bunny, "-o", os.path.join(temp, "r.jpg"))
check(result.returncode == 2 and ".png" in result.stderr, "render -o r.jpg: refused, naming .png", result)

# 3. Repeated options are refused; --threads is 0 (one per core) or a count.
result = run("signature", bunny, "-o", os.path.join(temp, "a.vtp"), "--paper", "--levels", "3", "--paper", "--levels", "4")
check(result.returncode == 2 and "twice" in result.stderr, "a repeated option: refused", result)
result = run("signature", bunny, "-o", os.path.join(temp, "a.vtp"), "-o", os.path.join(temp, "b.vtp"))
check(result.returncode == 2 and "twice" in result.stderr, "-o given twice: refused", result)
for threads, code in (("-1", 2), ("1025", 2), ("0", 0), ("1", 0)):
    result = run("signature", sphere, "-o", os.path.join(temp, "th.vtp"), "--paper", "--levels", "2", "--threads", threads)
    check(result.returncode == code, f"--threads {threads}: exit {code}", result)

# 4. Every command says what it wrote, one line per file; --quiet silences it.
sig = os.path.join(temp, "bunny.vtp")
writers = [
    ("signature", ["signature", bunny, "-o", sig, "--paper", "--levels", "4"], [sig]),
    ("context", ["context", sig, "-o", os.path.join(temp, "c.vtp"), "--rings", "2"], [os.path.join(temp, "c.vtp")]),
    ("hks", ["hks", sphere, "-o", os.path.join(temp, "h.vtp"), "--eigenpairs", "8", "--times", "4"],
     [os.path.join(temp, "h.vtp")]),
    ("wks", ["wks", sphere, "-o", os.path.join(temp, "w.vtp"), "--eigenpairs", "8", "--energies", "4"],
     [os.path.join(temp, "w.vtp")]),
    ("segment", ["segment", sig, "-n", "2", "--level", "3", "-o", os.path.join(temp, "s.vtp"),
                 "--seg", os.path.join(temp, "s.seg")], [os.path.join(temp, "s.vtp"), os.path.join(temp, "s.seg")]),
    ("match", ["match", sig, "--point", "5", "-o", os.path.join(temp, "m.vtp"), "--rings", "2",
               "--candidates", os.path.join(temp, "m.csv")], [os.path.join(temp, "m.vtp"), os.path.join(temp, "m.csv")]),
]
for what, args, outputs in writers:
    result = run(*args)
    check(result.returncode == 0, f"{what}: exit 0", result)
    for path in outputs:
        lines = [line for line in result.stderr.splitlines() if line.startswith("lps: wrote " + path)]
        check(len(lines) == 1 and os.path.exists(path), f"{what}: one 'lps: wrote {path}' line", result)
    quiet = run(*args, "--quiet")
    check(quiet.returncode == 0 and "lps: wrote" not in quiet.stderr, f"{what} --quiet: no 'wrote' line", quiet)
result = run("signature", bunny, "-o", os.path.join(temp, "g.ply"), "--paper", "--levels", "2")
check(result.returncode == 0 and "geometry only" in result.stderr, "signature -o .ply: says the arrays are dropped",
      result)
with open(os.path.join(temp, "g.ply"), "rb") as f:
    check(f.read(3) == b"ply", "signature -o .ply writes a PLY file")
result = run("signature", bunny, "-o", os.path.join(temp, "g.vtk"), "--paper", "--levels", "2")
with open(os.path.join(temp, "g.vtk"), "rb") as f:
    check(result.returncode == 0 and f.read(22) == b"# vtk DataFile Version", "signature -o .vtk writes legacy VTK")

# lps batch --quiet: only the failed meshes on stderr.
batch_in = os.path.join(temp, "batch_in")
os.makedirs(batch_in)
shutil.copy(sphere, batch_in)
with open(os.path.join(batch_in, "broken.ply"), "w") as f:
    f.write("ply\nformat ascii 1.0\n")
result = run("batch", batch_in, "-o", os.path.join(temp, "batch_out"), "--quiet")
check(result.returncode == 1 and "broken.ply: failed" in result.stderr and "sphere.off: ok" not in result.stderr,
      "batch --quiet: the failed mesh only", result)

# 5. Long work shows progress on stderr (plain lines when stderr is not a terminal) and warns first.
# LPS_PROGRESS_DELAY=0: progress from the start, so that the check does not depend on how fast this machine is.
result = run("signature", bunny, "-o", os.path.join(temp, "long.vtp"), "--paper", "--levels", "2500",
             env=dict(os.environ, LPS_PROGRESS_DELAY="0"))
progress = [line for line in result.stderr.splitlines() if line.startswith("lps: signature ") and "%" in line]
check(result.returncode == 0 and len(progress) >= 2, "2,500 levels: progress lines on stderr", result)
check(any(line.startswith("lps: warning: 2500 levels") and "about" in line for line in result.stderr.splitlines()),
      "2,500 levels: a warning with the estimate before the work", result)
quiet = run("signature", bunny, "-o", os.path.join(temp, "long.vtp"), "--paper", "--levels", "2500", "--quiet")
check(quiet.returncode == 0 and "%" not in quiet.stderr, "--quiet: no progress lines", quiet)
short = run("signature", sphere, "-o", os.path.join(temp, "short.vtp"), "--paper", "--levels", "3")
check("%" not in short.stderr, "a short run shows no progress", short)

# 6. Pictures frame the whole mesh in the part of the image the scalar bar leaves free, and fill it; the bar's
#    title says when the colours are clipped to percentiles.
def mesh_pixels(png):
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtkPNGReader()
    reader.SetFileName(png)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, -1)[:, :, :3]
    return (pixels < 245).any(axis=2), width, height


if os.environ.get("DISPLAY"):
    for name in ("wolf0.off", "bunny_npm.off", "teapot_npm.off"):
        png = os.path.join(temp, name + ".png")
        result = run("signature", os.path.join(data, name), "-o", os.path.join(temp, name + ".vtp"), "--paper", "--levels", "3",
                     "--png", png, "--quiet")
        check(result.returncode == 0, f"signature --png of {name}", result)
        drawn, width, height = mesh_pixels(png)
        free = width - min(200, int(0.3 * width))  # the bar's strip, as lpsRender.cxx sizes it
        mesh = drawn[:, :free]
        rows, columns = mesh.any(axis=1).nonzero()[0], mesh.any(axis=0).nonzero()[0]
        check(len(rows) > 0, f"{name}: the mesh is in the picture")
        if len(rows):
            border = mesh[0].any() or mesh[-1].any() or mesh[:, 0].any() or mesh[:, free - 1].any()
            check(not border, f"{name}: no mesh pixel on the picture's border (not cropped)")
            fill = max((rows[-1] - rows[0] + 1) / height, (columns[-1] - columns[0] + 1) / free)
            check(fill > 0.85, f"{name}: the mesh fills the free part ({fill:.2f} of it, at least 0.85)")
    clipped = run("render", os.path.join(temp, "wolf0.off.vtp"), "-o", os.path.join(temp, "full.png"), "--clip", "0")
    check(clipped.returncode == 0, "render --clip 0", clipped)
    result = run("render", os.path.join(temp, "wolf0.off.vtp"), "-o", os.path.join(temp, "full.png"), "--clip", "50")
    check(result.returncode == 2, "render --clip 50: refused", result)
else:
    failures.append("no DISPLAY: the picture checks need an X server (run under xvfb-run -a)")

if failures:
    print(f"{len(failures)} checks failed:\n" + "\n".join(failures))
    sys.exit(1)
print("cli first use ok")
