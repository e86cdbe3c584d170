"""The CLI's pictures: labels (SegmentId) drawn by category in the project's palette with their ids as the legend,
not on the continuous map; every mesh framed with a margin on each side, the segment picture as tightly as the
straight view; a tall picture keeps the bar's title whole."""
import os

import numpy as np
from lps_cli import run
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

data = os.environ["LPS_TEST_DATA"]
temp = os.path.join(os.environ["LPS_TEST_TEMP"], "cli_pictures")
os.makedirs(temp, exist_ok=True)
PALETTE = [(0.122, 0.467, 0.706), (1.000, 0.498, 0.055), (0.173, 0.627, 0.173), (0.839, 0.153, 0.157)]


def image(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    out = reader.GetOutput()
    width, height = out.GetDimensions()[:2]
    return vtk_to_numpy(out.GetPointData().GetScalars())[:, :3].reshape(height, width, 3).astype(float)


def chromaticity(rgb):
    total = rgb.sum(axis=-1, keepdims=True)
    return rgb[..., :2] / np.maximum(total, 1e-9)


def mesh_columns(pixels, width_fraction=1.0):
    """The first and last image column (within the mesh's part of the width) that holds a non-white pixel."""
    part = pixels[:, : int(pixels.shape[1] * width_fraction)]
    columns = np.where((part < 240).any(axis=2).any(axis=0))[0]
    rows = np.where((part < 240).any(axis=2).any(axis=1))[0]
    return columns[0], columns[-1], rows[0], rows[-1], part.shape[1]


# Categories: a 4-segment wolf rendered by SegmentId shows the first four palette colours (by chromaticity, which
# the lighting keeps) and no pixel of the continuous map's yellow end. Level 10 without the merge's part cues (the
# short-cut rule, the crease weight, the limbs) gives broad patches, three of them seen from +Z (with them, paws,
# legs and ears).
segments = os.path.join(temp, "wolf_segments.vtp")
segment_png = os.path.join(temp, "wolf_segments.png")
run("segment", os.path.join(data, "wolf0.off"), "--paper", "-n", "4", "--level", "10", "--short-cut", "0",
    "--crease-weight", "0", "--limbs", "0", "-o", segments, "--png", segment_png, "--quiet")
render_png = os.path.join(temp, "wolf_segment_ids.png")
run("render", segments, "--array", "SegmentId", "-o", render_png, "--quiet")
pixels = image(render_png)
viridis_yellow = chromaticity(np.array((0.993, 0.906, 0.144)))
for part, colours in ((pixels, PALETTE), (pixels[:, : int(0.75 * pixels.shape[1])], PALETTE[:3])):
    # The whole picture holds the legend's four swatches; the mesh (seen from +Z) shows at least three segments.
    c = chromaticity(part[(part.max(axis=2) - part.min(axis=2)) > 30])
    for rgb in colours:
        near = (np.abs(c - chromaticity(np.array(rgb))).sum(axis=1) < 0.03).sum()
        assert near > 200, (rgb, near)
    assert (np.abs(c - viridis_yellow).sum(axis=1) < 0.03).sum() < 0.01 * len(c)  # a few blended boundary pixels

# Margins: the mesh never touches the picture's edges (a margin of at least 2% of the mesh's width each side).
first, last, top, bottom, width = mesh_columns(image(render_png), 0.75)
assert first >= 0.02 * width and last <= width - 1 - 0.02 * width, (first, last, width)
# The segment picture (a three-quarter view) fills the picture as the straight view does: 80% or more of the
# width or of the height.
first, last, top, bottom, width = mesh_columns(image(segment_png))
height = image(segment_png).shape[0]
assert (last - first) >= 0.8 * width or (bottom - top) >= 0.8 * height, (first, last, top, bottom)
assert first > 0 and last < width - 1 and top > 0 and bottom < height - 1, (first, last, top, bottom)

# A tall, narrow picture keeps the bar's strip wide enough for its title (180 pixels of 400).
signature = os.path.join(temp, "wolf_lps.vtp")
run("signature", os.path.join(data, "wolf0.off"), "--paper", "--levels", "3", "-o", signature, "--quiet")
tall = os.path.join(temp, "wolf_tall.png")
run("render", signature, "-o", tall, "--size", "400x800", "--quiet")
pixels = image(tall)
title_rows = pixels[: int(0.08 * pixels.shape[0]), int(0.55 * pixels.shape[1]):]
dark = np.where((title_rows < 100).all(axis=2).any(axis=0))[0]
assert len(dark) > 0 and dark[-1] < title_rows.shape[1] - 2, "the bar's title reaches the picture's right edge"
print("cli pictures ok")
