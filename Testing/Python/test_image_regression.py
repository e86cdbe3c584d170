"""Offscreen image regression: `lps signature ... --png` on the bundled bunny (level 5), compared with the committed
baseline by vtkImageDifference. On failure the new image and the difference image stay in Testing/Temporary."""
import os
import subprocess
import sys

from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter

# vtkImageDifference's thresholded error (it forgives small per-pixel and one-pixel-shift differences). Measured:
# the same scene rendered twice by this Mesa gives 0.0; colouring by level 6 instead of 5 gives 2.54.
THRESHOLD = 0.5


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return reader


def main():
    temp = os.environ["LPS_TEST_TEMP"]
    os.makedirs(temp, exist_ok=True)
    vtp = os.path.join(temp, "bunny_regression.vtp")
    image = os.path.join(temp, "bunny_lps_level5.png")
    baseline = os.path.join(os.environ["LPS_TEST_BASELINE"], "bunny_lps_level5.png")
    subprocess.run([os.environ["LPS_BINARY"], "signature", os.path.join(os.environ["LPS_TEST_DATA"], "bunny_npm.off"),
                    "--paper", "-o", vtp, "--png", image, "--png-level", "5"], check=True, timeout=120)
    if not os.path.exists(baseline):
        print(f"no baseline {baseline}; the new image is {image}")
        return 1
    new_reader, baseline_reader = read_png(image), read_png(baseline)
    difference = vtkImageDifference()
    difference.SetInputData(new_reader.GetOutput())
    difference.SetImageData(baseline_reader.GetOutput())
    difference.Update()
    error = difference.GetThresholdedError()
    print(f"thresholded image error {error:.3f} (limit {THRESHOLD})")
    if error > THRESHOLD:
        writer = vtkPNGWriter()
        writer.SetFileName(os.path.join(temp, "bunny_lps_level5.diff.png"))
        writer.SetInputConnection(difference.GetOutputPort())
        writer.Write()
        print(f"image differs from the baseline: see {image} and its .diff.png")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
