"""lps bestview on the bundled bunny.

    test_bestview.py image level1|level30|ranksum   offscreen image regression of the chosen view, coloured by f,
                                                    against Testing/Baseline/bunny_bestview_<case>.png
    test_bestview.py cli                            the --json output: keys, camera model, consistency with stdout

On an image failure the new image and the difference image stay in Testing/Temporary."""
import json
import math
import os
import subprocess
import sys

from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter

# vtkImageDifference's thresholded error, as in test_image_regression.py (same scene twice on this Mesa: 0.0).
THRESHOLD = 0.5
CASES = {"level1": ["--function", "level", "--level", "1"],
         "level30": ["--function", "level", "--level", "30"],
         "ranksum": ["--function", "ranksum"]}


def bestview(*arguments):
    mesh = os.path.join(os.environ["LPS_TEST_DATA"], "bunny_npm.off")
    return subprocess.run([os.environ["LPS_BINARY"], "bestview", mesh, *arguments], capture_output=True, text=True,
                          timeout=120)


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return reader


def image(case):
    temp = os.environ["LPS_TEST_TEMP"]
    os.makedirs(temp, exist_ok=True)
    name = f"bunny_bestview_{case}.png"
    result_path = os.path.join(temp, name)
    baseline = os.path.join(os.environ["LPS_TEST_BASELINE"], name)
    run = bestview("-o", result_path, *CASES[case])
    print(run.stdout, run.stderr)
    if run.returncode != 0:
        return 1
    if not os.path.exists(baseline):
        print(f"no baseline {baseline}; the new image is {result_path}")
        return 1
    difference = vtkImageDifference()
    difference.SetInputData(read_png(result_path).GetOutput())
    difference.SetImageData(read_png(baseline).GetOutput())
    difference.Update()
    error = difference.GetThresholdedError()
    print(f"thresholded image error {error:.3f} (limit {THRESHOLD})")
    if error > THRESHOLD:
        writer = vtkPNGWriter()
        writer.SetFileName(os.path.join(temp, name.replace(".png", ".diff.png")))
        writer.SetInputConnection(difference.GetOutputPort())
        writer.Write()
        print(f"image differs from the baseline: see {result_path} and its .diff.png")
        return 1
    return 0


def cli():
    temp = os.environ["LPS_TEST_TEMP"]
    os.makedirs(temp, exist_ok=True)
    json_path = os.path.join(temp, "bunny_bestview.json")
    run = bestview("-o", os.path.join(temp, "bunny_bestview_cli.png"), "--json", json_path, "--size", "256")
    print(run.stdout, run.stderr)
    assert run.returncode == 0, run.returncode
    with open(json_path) as f:
        answer = json.load(f)
    for key in ("position", "focal_point", "up"):
        assert len(answer[key]) == 3 and all(isinstance(x, (int, float)) for x in answer[key]), (key, answer[key])
    assert answer["view_angle"] == 30, answer["view_angle"]
    assert answer["views_evaluated"] > 42, answer["views_evaluated"]
    assert answer["score"] > 0
    # 1,839 vertices: above the ray cast's automatic limit, so the ID buffer; --visibility ray-cast forces it.
    assert answer["visibility"] == "ID buffer", answer["visibility"]
    forced = bestview("-o", os.path.join(temp, "bunny_bestview_ray.png"), "--json", json_path, "--size", "64",
                      "--visibility", "ray-cast", "--views", "12")
    assert forced.returncode == 0, forced.stderr
    with open(json_path) as f:
        assert json.load(f)["visibility"] == "ray cast"
    assert f"U = {answer['score']:.10g}" in run.stdout, "stdout and JSON disagree on U"
    # The camera model: focal point = the bounding box centre, distance r / sin(15°), up orthogonal to the view.
    with open(os.path.join(os.environ["LPS_TEST_DATA"], "bunny_npm.off")) as f:
        lines = f.read().split("\n")
    count = int(lines[1].split()[0])
    points = [[float(x) for x in line.split()] for line in lines[2:2 + count]]
    lo = [min(p[k] for p in points) for k in range(3)]
    hi = [max(p[k] for p in points) for k in range(3)]
    centre = [(a + b) / 2 for a, b in zip(lo, hi)]
    radius = math.dist(lo, hi) / 2
    assert math.dist(centre, answer["focal_point"]) < 1e-6 * radius, (centre, answer["focal_point"])
    distance = math.dist(answer["position"], answer["focal_point"])
    assert abs(distance - radius / math.sin(math.radians(15))) < 1e-6 * radius, distance
    view = [(p - c) / distance for p, c in zip(answer["position"], answer["focal_point"])]
    assert abs(sum(u * v for u, v in zip(answer["up"], view))) < 1e-6, answer["up"]
    # Upright: the camera is rolled so that the reference up is up in the picture (the camera's right vector,
    # up x back, is orthogonal to it), and by default the view is from above (back . up >= 0).
    def cross(a, b):
        return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]

    def dot(a, b):
        return sum(x * y for x, y in zip(a, b))

    for up_option, expected in (("auto", [0, 1, 0]), ("z", [0, 0, 1]), ("-x", [-1, 0, 0])):
        run_up = bestview("-o", os.path.join(temp, "bunny_up.png"), "--json", json_path, "--size", "128", "--views",
                          "12", "--up", up_option)
        assert run_up.returncode == 0, run_up.stderr
        with open(json_path) as f:
            camera = json.load(f)
        assert camera["reference_up"] == expected and camera["viewpoints"] == "above", camera
        back = [p - c for p, c in zip(camera["position"], camera["focal_point"])]
        back = [x / math.sqrt(dot(back, back)) for x in back]
        assert dot(back, expected) >= -1e-9, (up_option, back)  # from above
        if abs(dot(back, expected)) < math.cos(math.radians(15)):
            assert abs(dot(cross(camera["up"], back), expected)) < 1e-6, (up_option, camera)  # a level horizon
            assert dot(camera["up"], expected) > 0, (up_option, camera)
    everywhere = bestview("-o", os.path.join(temp, "bunny_all.png"), "--json", json_path, "--size", "128",
                          "--viewpoints", "all")
    with open(json_path) as f:
        assert everywhere.returncode == 0 and json.load(f)["viewpoints"] == "all"
    bad = bestview("-o", os.path.join(temp, "x.png"), "--up", "w")
    assert bad.returncode == 2 and "--up expects auto|x|y|z|-x|-y|-z|none" in bad.stderr, bad.stderr
    # Usage errors exit with 2 and say what is wrong.
    bad = bestview("-o", os.path.join(temp, "x.png"), "--function", "array")
    assert bad.returncode == 2 and "--function array needs --array NAME" in bad.stderr, (bad.returncode, bad.stderr)
    bad = bestview("-o", os.path.join(temp, "x.png"), "--level", "31")
    assert bad.returncode == 1 and "Level is 31" in bad.stderr, (bad.returncode, bad.stderr)
    print("bestview CLI ok")
    return 0


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "image" and sys.argv[2] in CASES:
        sys.exit(image(sys.argv[2]))
    if len(sys.argv) == 2 and sys.argv[1] == "cli":
        sys.exit(cli())
    raise SystemExit(__doc__)
