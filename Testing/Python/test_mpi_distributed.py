"""The distributed 3DLPS, Context, segmentation and best view under `mpiexec -n N pvbatch --symmetric` against the
serial run. The best view renders: run it with an X display (CTest wraps mpiexec in xvfb-run).

Rank 0 reads a bundled mesh, D3 (vtkPDistributedDataFilter) partitions it over the ranks, vtkDataSetSurfaceFilter
turns each piece back into polydata, and the filters run on the pieces with the MPI controller. Every rank also
runs the serial filters on the whole mesh (controller unset) and compares the values of each of its points, found
by its GlobalIds (case "given ids") or by its exact coordinates (case "generated ids"). Prints one line per case
and "mpi distributed ok" on rank 0.
"""
import os
import sys
import time

from vtkmodules.vtkCommonCore import vtkIdTypeArray
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkFiltersParallelGeometry import vtkPDistributedDataFilter
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING

from lps import (vtkBestViewSelector, vtkContextSignature, vtkHeatKernelSignature, vtkLabelSwopSegmentation,
                 vtkLaplacianPyramidSignature, vtkOFFMeshReader)

LEVELS, RINGS = 12, 4
BEST_VIEW_SIZE = int(os.environ.get("LPS_BEST_VIEW_SIZE", "512"))  # the filter's default ID buffer


def reduce_max(controller, value):
    send, receive = vtkDoubleArray(), vtkDoubleArray()
    send.InsertNextValue(value)
    controller.AllReduce(send, receive, vtkCommunicator.MAX_OP)
    return receive.GetValue(0)


def signature_pipeline(mesh, controller, robust=False):
    """3DLPS then Context on mesh, the paper's or the robust ones; controller None runs them serially."""
    signature = vtkLaplacianPyramidSignature()
    signature.SetController(controller)
    signature.SetRobust(robust)
    signature.SetOutputDeltaCoordinates(robust)  # the robust δ_k travel back from rank 0 too
    if not robust:
        signature.SetNumberOfLevels(LEVELS)
    signature.SetInputData(mesh)
    context = vtkContextSignature()
    context.SetController(controller)
    context.SetRobust(robust)
    if robust:
        context.SetRobustNumberOfScales(RINGS)
    else:
        context.SetNumberOfRings(RINGS)
    context.SetInputConnection(signature.GetOutputPort())
    context.Update()
    return signature, context.GetOutput()


def differences(a, b, index):
    """(scaled, pointwise): the largest |a−b| over the points of a, divided by the largest |b| of the same
    component (scaled) or by |b| itself (pointwise); point k of a is point index[k] of b."""
    width = b.GetNumberOfComponents()
    scale = [max(abs(v) for v in b.GetRange(c)) or 1e-300 for c in range(width)]
    scaled = pointwise = 0.0
    for k, i in enumerate(index):
        for c in range(width):
            x, y = a.GetComponent(k, c), b.GetComponent(i, c)
            scaled = max(scaled, abs(x - y) / scale[c])
            pointwise = max(pointwise, abs(x - y) / max(abs(y), 1e-300))
    return scaled, pointwise


def serial_index(serial, piece, by_ids):
    """The serial point of each point of piece: by its GlobalIds, or by its exact coordinates."""
    if by_ids:
        ids = piece.GetPointData().GetGlobalIds()
        return [int(ids.GetValue(k)) for k in range(piece.GetNumberOfPoints())]
    where = {serial.GetPoint(i): i for i in range(serial.GetNumberOfPoints())}
    return [where[piece.GetPoint(k)] for k in range(piece.GetNumberOfPoints())]


def compare(controller, serial, piece, by_ids, names=("LPS", "ContextLPS")):
    """differences() of the arrays named over this rank's points, reduced over the ranks."""
    index = serial_index(serial, piece, by_ids)
    worst = {}
    for name in names:
        scaled, pointwise = differences(piece.GetPointData().GetArray(name), serial.GetPointData().GetArray(name), index)
        worst[name] = (reduce_max(controller, scaled), reduce_max(controller, pointwise))
    return worst


def renumbered(mesh):
    """mesh with its points in reverse order (the cells follow): the same surface, other summation orders."""
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray
    n = mesh.GetNumberOfPoints()
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for i in range(n):
        points.InsertNextPoint(mesh.GetPoint(n - 1 - i))
    cells = vtkCellArray()
    polys = mesh.GetPolys()
    for c in range(mesh.GetNumberOfCells()):
        corners = mesh.GetCell(c).GetPointIds()
        cells.InsertNextCell(corners.GetNumberOfIds())
        for j in range(corners.GetNumberOfIds()):
            cells.InsertCellPoint(n - 1 - corners.GetId(j))
    copy = vtkPolyData()
    copy.SetPoints(points)
    copy.SetPolys(cells)
    return copy


def errors_of(algorithm):
    """Runs algorithm; returns the error messages it reported (the output is then empty)."""
    messages = []

    @calldata_type(VTK_STRING)
    def record(caller, event, message):
        messages.append(message)

    algorithm.AddObserver("ErrorEvent", record)
    algorithm.Update()
    return messages


def segment(mesh, controller, segments=6):
    segmentation = vtkLabelSwopSegmentation()
    segmentation.SetController(controller)
    segmentation.SetInputData(mesh)
    segmentation.SetNumberOfSegments(segments)
    segmentation.SetLevel(LEVELS)
    return segmentation, errors_of(segmentation)


def check_segmentation(controller, serial, distributed):
    """Label-swop segmentation of the distributed signature against the serial one, point by point (by GlobalIds):
    the same labels, N and D to 1e-9 of their largest value."""
    failures = []
    rank = controller.GetLocalProcessId()
    reference, _ = segment(serial, None)
    segmentation, messages = segment(distributed, controller)
    result = segmentation.GetOutput()
    ids = distributed.GetPointData().GetGlobalIds()
    if messages or result.GetPointData().GetArray("SegmentId") is None:
        return [f"distributed segmentation failed on rank {rank}: {messages!r}"]
    mismatched = 0
    worst = 0.0
    for name in ("SegmentId", "LocalVariation", "Density"):
        a, b = result.GetPointData().GetArray(name), reference.GetOutput().GetPointData().GetArray(name)
        scale = max(abs(v) for v in b.GetRange()) or 1.0
        for k in range(result.GetNumberOfPoints()):
            x, y = a.GetValue(k), b.GetValue(int(ids.GetValue(k)))
            if name == "SegmentId":
                mismatched += x != y
            else:
                worst = max(worst, abs(x - y) / scale)
    mismatched = reduce_max(controller, mismatched)
    worst = reduce_max(controller, worst)
    labels = reference.GetOutput().GetPointData().GetArray("SegmentId").GetRange()
    if rank == 0:
        print(f"segmentation into {int(labels[1]) + 1} segments: {int(mismatched)} points labelled otherwise than "
              f"in the serial run; N and D within {worst:.1e} of their largest value")
    if mismatched or not worst < 1e-9:
        failures.append(f"distributed segmentation differs: {int(mismatched)} labels, N/D by {worst:.1e}")
    return failures


def check_refusals_and_errors(controller, piece, distributed):
    """On a distributed mesh: HKS (global eigenpairs) refuses with its reason on every rank; a NaN on one rank's
    piece makes every rank fail (none waits forever for the other)."""
    failures = []
    rank = controller.GetLocalProcessId()
    spectral = vtkHeatKernelSignature()
    spectral.SetInputData(distributed)
    messages = errors_of(spectral)
    refused = reduce_max(controller, 0.0 if any("spread over" in m for m in messages) else 1.0) == 0.0
    if not refused:
        failures.append("HKS of a distributed mesh did not refuse on every rank: " + repr(messages))
    broken = vtkPolyData()
    broken.DeepCopy(piece)
    if rank == 1:
        broken.GetPoints().SetPoint(0, float("nan"), 0.0, 0.0)
    signature = vtkLaplacianPyramidSignature()
    signature.SetController(controller)
    signature.SetInputData(broken)
    messages = errors_of(signature)
    failed = reduce_max(controller, 0.0 if messages and signature.GetOutput().GetNumberOfPoints() == 0 else 1.0) == 0.0
    if not failed:
        failures.append("a NaN on rank 1 did not make every rank fail: " + repr(messages))
    elif rank == 0:
        print("rank 0, NaN on rank 1: " + messages[0].strip().splitlines()[-1])
    return failures


def best_view(mesh, controller, function, size):
    """vtkBestViewSelector with the defaults, but ImageSize `size`; controller None runs it serially."""
    selector = vtkBestViewSelector()
    selector.SetController(controller)
    selector.SetInputData(mesh)
    selector.SetViewFunction(function)
    selector.SetImageSize(size)
    messages = errors_of(selector)
    return selector, messages


def field(data, name):
    array = data.GetFieldData().GetArray(name)
    return [array.GetComponent(0, c) for c in range(array.GetNumberOfComponents())]


def check_best_view(controller, serial, piece, by_ids):
    """Best-view selection of the distributed mesh against the serial run on the whole mesh, f being the serial
    signature's (copied to the piece's points), so that only the view search's own arithmetic differs.

    The same views are evaluated in the same order when every view's visible set is the serial one; then the
    chosen direction is the same number (checked to 1e-12 of the camera distance, the rounding of position =
    centre + D·d) and U differs only by summation order (Σ over ≤ n visible f, per process and then over the
    processes: |ΔU| ≤ n·ε·Σ|f|; checked at 1e-12·Σ|f|). Visible and ViewFunction must equal the serial arrays at
    every point, the views output (on rank 0) the serial one view by view."""
    failures = []
    rank, size = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
    label = "given ids" if by_ids else "generated ids"
    index = serial_index(serial, piece, by_ids)
    mesh = vtkPolyData()
    mesh.ShallowCopy(piece)
    source = serial.GetPointData().GetArray("LPS")
    lps = vtkDoubleArray()
    lps.SetName("LPS")
    lps.SetNumberOfComponents(source.GetNumberOfComponents())
    lps.SetNumberOfTuples(piece.GetNumberOfPoints())
    for k, i in enumerate(index):
        lps.SetTuple(k, source.GetTuple(i))
    mesh.GetPointData().AddArray(lps)
    for function, name in ((vtkBestViewSelector.VIEW_FUNCTION_LEVEL, "level 1"),
                           (vtkBestViewSelector.VIEW_FUNCTION_RANK_SUM, "rank sum")):
        start = time.perf_counter()
        reference, _ = best_view(serial, None, function, BEST_VIEW_SIZE)
        serial_seconds = time.perf_counter() - start
        start = time.perf_counter()
        selector, messages = best_view(mesh, controller, function, BEST_VIEW_SIZE)
        seconds = reduce_max(controller, time.perf_counter() - start)
        expected, result = reference.GetOutput(), selector.GetOutput()
        if messages or result.GetFieldData().GetArray("BestViewScore") is None:
            failures.append(f"{label}, {name}: distributed best view failed on rank {rank}: {messages!r}")
            continue
        f = expected.GetPointData().GetArray("ViewFunction")
        scale = sum(abs(f.GetValue(i)) for i in range(f.GetNumberOfTuples()))
        distance = sum((a - b) ** 2 for a, b in zip(field(expected, "BestViewPosition"),
                                                    field(expected, "BestViewFocalPoint"))) ** 0.5
        moved = max(abs(a - b) for a, b in zip(field(result, "BestViewPosition"), field(expected, "BestViewPosition")))
        moved = reduce_max(controller, moved / distance)
        score, expected_score = field(result, "BestViewScore")[0], field(expected, "BestViewScore")[0]
        score_gap = reduce_max(controller, abs(score - expected_score) / scale)
        up_gap = reduce_max(controller, max(abs(a - b) for a, b in zip(field(result, "BestViewUp"),
                                                                       field(expected, "BestViewUp"))))
        views, expected_views = int(field(result, "ViewsEvaluated")[0]), int(field(expected, "ViewsEvaluated")[0])
        fewer_views = reduce_max(controller, abs(views - expected_views))
        mismatched = {}
        for array in ("Visible", "ViewFunction"):
            a, b = result.GetPointData().GetArray(array), expected.GetPointData().GetArray(array)
            mismatched[array] = reduce_max(controller, sum(a.GetValue(k) != b.GetValue(i) for k, i in enumerate(index)))
        views_out = selector.GetOutput(1)
        if rank == 0:
            a = views_out.GetPointData().GetArray("ViewScore")
            b = reference.GetOutput(1).GetPointData().GetArray("ViewScore")
            if a is None or a.GetNumberOfTuples() != b.GetNumberOfTuples():
                failures.append(f"{label}, {name}: the views output differs in length from the serial one")
            elif max(abs(a.GetValue(i) - b.GetValue(i)) for i in range(b.GetNumberOfTuples())) / scale > 1e-12:
                failures.append(f"{label}, {name}: a view's score differs from the serial one")
        elif views_out.GetNumberOfPoints() != 0:
            failures.append(f"{label}, {name}: rank {rank} has a views output (only rank 0 should)")
        if rank == 0:
            print(f"{size} ranks, {label}, best view ({name}, {BEST_VIEW_SIZE}²): direction moved {moved:.1e} of the "
                  f"camera distance, up by {up_gap:.1e}, U {score:.12g} vs serial {expected_score:.12g} "
                  f"(|ΔU|/Σ|f| {score_gap:.1e}), views {views} vs {expected_views}, Visible differs at "
                  f"{int(mismatched['Visible'])} points, ViewFunction at {int(mismatched['ViewFunction'])}; "
                  f"distributed {seconds:.2f} s, serial {serial_seconds:.2f} s")
        if not moved < 1e-12 or not up_gap < 1e-9:
            failures.append(f"{label}, {name}: the best view moved by {moved:.3e} of the distance (up {up_gap:.3e})")
        if not score_gap < 1e-12:
            failures.append(f"{label}, {name}: U differs from the serial run by {score_gap:.3e} of Σ|f|")
        if fewer_views or any(mismatched.values()):
            failures.append(f"{label}, {name}: {int(fewer_views)} views more or fewer, Visible differs at "
                            f"{int(mismatched['Visible'])} points, ViewFunction at {int(mismatched['ViewFunction'])}")
    return failures


def check_mesh_on_one_rank(controller, whole, serial):
    """The mesh on rank 0 only (a reader that does not split): rank 0 runs serially, bit for bit, rank 1 passes its
    empty input on, and segmentation runs there too."""
    failures = []
    rank = controller.GetLocalProcessId()
    mesh = vtkPolyData()
    if rank == 0:
        mesh.ShallowCopy(whole)
    _, result = signature_pipeline(mesh, controller)
    segmentation, messages = segment(result, controller, 2)
    selector, view_messages = best_view(result, controller, vtkBestViewSelector.VIEW_FUNCTION_LEVEL, 64)
    if rank == 0:
        reference, _ = best_view(serial, None, vtkBestViewSelector.VIEW_FUNCTION_LEVEL, 64)
        if view_messages or field(selector.GetOutput(), "BestViewPosition") != field(reference.GetOutput(),
                                                                                      "BestViewPosition"):
            failures.append("mesh on rank 0 only: rank 0's best view differs from the serial run: "
                            + repr(view_messages))
    elif selector.GetOutput().GetNumberOfPoints() != 0 or view_messages:
        failures.append("mesh on rank 0 only: rank %d's best view did not pass its empty input on" % rank)
    if rank == 0:
        a, b = result.GetPointData().GetArray("ContextLPS"), serial.GetPointData().GetArray("ContextLPS")
        same = a is not None and all(a.GetValue(i) == b.GetValue(i) for i in range(b.GetNumberOfValues()))
        segments = segmentation.GetOutput().GetCellData().GetArray("SegmentId")
        if not same:
            failures.append("mesh on rank 0 only: rank 0's context differs from the serial run")
        if messages or segments is None or segments.GetRange()[1] != 1:
            failures.append("mesh on rank 0 only: segmentation did not run on rank 0: " + repr(messages))
    elif result.GetNumberOfPoints() != 0 or messages:
        failures.append("mesh on rank 0 only: rank %d did not pass its empty input on" % rank)
    return failures


def main():
    controller = vtkMultiProcessController.GetGlobalController()
    rank, size = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
    data = os.environ["LPS_TEST_DATA"]
    reader = vtkOFFMeshReader()
    reader.SetFileName(os.path.join(data, sys.argv[1] if len(sys.argv) > 1 else "bunny_npm.off"))
    reader.Update()
    whole = reader.GetOutput()
    start = time.perf_counter()
    _, serial = signature_pipeline(whole, None)
    serial_seconds = time.perf_counter() - start
    # The yardstick: how far the serial run moves when only the vertex numbering (the summation order) changes.
    _, other = signature_pipeline(renumbered(whole), None)
    n = whole.GetNumberOfPoints()
    spread = {name: differences(other.GetPointData().GetArray(name), serial.GetPointData().GetArray(name),
                                [n - 1 - i for i in range(n)]) for name in ("LPS", "ContextLPS")}
    if rank == 0:
        print(f"serial, vertices renumbered: largest difference LPS {spread['LPS'][0]:.1e} of the level's largest "
              f"value ({spread['LPS'][1]:.1e} pointwise), ContextLPS {spread['ContextLPS'][0]:.1e} "
              f"({spread['ContextLPS'][1]:.1e})")

    failures = []
    # The robust mode: the mesh gathered onto rank 0, computed there, the rows sent back; the serial run's values
    # up to the rounding a renumbering of the vertices gives.
    _, robust_serial = signature_pipeline(whole, None, robust=True)
    _, robust_other = signature_pipeline(renumbered(whole), None, robust=True)
    robust_spread = {name: differences(robust_other.GetPointData().GetArray(name),
                                       robust_serial.GetPointData().GetArray(name), [n - 1 - i for i in range(n)])
                     for name in ("LPS", "LPSDelta", "ContextLPS")}
    for by_ids in (True, False):
        mesh = vtkPolyData()
        if rank == 0:
            mesh.ShallowCopy(whole)
            if by_ids:
                ids = vtkIdTypeArray()
                ids.SetName("GlobalIds")
                for i in range(whole.GetNumberOfPoints()):
                    ids.InsertNextValue(i)
                mesh.GetPointData().SetGlobalIds(ids)
        d3 = vtkPDistributedDataFilter()
        d3.SetController(controller)
        d3.SetInputData(mesh)
        surface = vtkDataSetSurfaceFilter()
        surface.SetInputConnection(d3.GetOutputPort())
        surface.Update()
        piece = vtkPolyData()
        piece.ShallowCopy(surface.GetOutput())
        if by_ids and piece.GetPointData().GetGlobalIds() is None:
            failures.append("D3 dropped the GlobalIds attribute")
            continue
        cells = piece.GetNumberOfCells()
        start = time.perf_counter()
        signature, result = signature_pipeline(piece, controller)
        seconds = reduce_max(controller, time.perf_counter() - start)
        worst = compare(controller, serial, result, by_ids)
        halo = reduce_max(controller, signature.GetHaloVertices() / max(signature.GetOwnedVertices(), 1))
        smallest = -reduce_max(controller, -cells)
        label = "given ids" if by_ids else "generated ids"
        if rank == 0:
            print(f"{size} ranks, {label}: {whole.GetNumberOfPoints()} points, fewest cells on a rank {int(smallest)}"
                  f" of {whole.GetNumberOfCells()}; largest difference from the serial run LPS {worst['LPS'][0]:.1e}"
                  f" of the level's largest value ({worst['LPS'][1]:.1e} pointwise), ContextLPS "
                  f"{worst['ContextLPS'][0]:.1e} ({worst['ContextLPS'][1]:.1e}); halo/owned ≤ {halo:.2f}; "
                  f"distributed {seconds:.3f} s, serial {serial_seconds:.3f} s")
        if smallest <= 0:
            failures.append(f"{label}: a rank got no cells, so nothing was distributed")
        for name, (scaled, pointwise) in worst.items():
            # 1e-9 of the level's scale, as the issue asks; pointwise, small values carry the cancellation of
            # δ = C − mean(C), as large as the renumbered serial run shows (checked within 100× of it, or 1e-9).
            if not scaled < 1e-9:
                failures.append(f"{label}: {name} differs from the serial run by {scaled:.3e} of the level's scale")
            if not pointwise < max(1e-9, 100 * spread[name][1]):
                failures.append(f"{label}: {name} differs pointwise by {pointwise:.3e}, more than 100× the "
                                f"renumbered serial run's {spread[name][1]:.3e}")
        _, robust_result = signature_pipeline(piece, controller, robust=True)
        robust_worst = compare(controller, robust_serial, robust_result, by_ids, ("LPS", "LPSDelta", "ContextLPS"))
        if rank == 0:
            print(f"{size} ranks, {label}, robust: largest difference from the serial run LPS "
                  f"{robust_worst['LPS'][0]:.1e} of the level's largest value, LPSDelta "
                  f"{robust_worst['LPSDelta'][0]:.1e}, ContextLPS "
                  f"{robust_worst['ContextLPS'][0]:.1e} (renumbered serial run: {robust_spread['LPS'][0]:.1e}, "
                  f"{robust_spread['ContextLPS'][0]:.1e})")
        for name, (scaled, _) in robust_worst.items():
            # The context is single precision: 1e-6 of a scale's largest value is its rounding.
            if not scaled < max(1e-6 if name == "ContextLPS" else 1e-9, 100 * robust_spread[name][0]):
                failures.append(f"{label}: robust {name} differs from the serial run by {scaled:.3e} of the scale")
        failures += check_best_view(controller, serial, piece, by_ids)
        if by_ids:
            failures += check_segmentation(controller, serial, result)
            failures += check_refusals_and_errors(controller, piece, result)
    failures += check_mesh_on_one_rank(controller, whole, serial)
    if rank == 0:
        if failures:
            print("FAILED:\n  " + "\n  ".join(failures))
            sys.exit(1)
        print("mpi distributed ok")


main()
