#!/usr/bin/python3
"""Segments every Princeton Segmentation Benchmark model with `lps segment` and scores it against all the model's
human segmentations with `lps evaluate-segmentation`: a per-category table, the mean over models, and the time of
each `lps segment` run (process start, reading, signature, segmentation and writing included).

usage: evaluate_psb_segmentation.py DATA [--lps build/bin/lps] [--out DIR] [--config NAME=OPTIONS ...]
                                    [--baselines] [--cgal build-cgal/cgal-sdf-segment] [--markdown] [--jobs N]

DATA holds off/<id>.off, seg/<id>/<id>_<k>.seg and util_parameters/nSeg-ByModel.txt (line i = the segment count
of model i, used as -n). Every model gets the same options; nothing is tuned per model. Without --config the
readings and options of READINGS are compared (the default first, the paper's literal reading maxima+boundary
among them). --cgal adds CGAL's SDF segmentation (make compare-cgal builds the tool) with K = n clusters.
Each table counts the segments that are not one edge-connected piece of faces.

Cross-validation (leave one category out): for each category, the option set with the least mean 1 - RI over the
other categories' models, among the sets that leave no segment in pieces, is scored on that category's models; the mean of those held-out scores over all models
is the cross-validated 1 - RI of choosing among the option sets, which is what a default chosen this way can be
expected to score on models it never saw. It is printed after the tables, with the option set each fold chose.
Timings are only comparable with --jobs 1.
"""
import argparse
import concurrent.futures
import pathlib
import resource
import subprocess
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from evaluate_psb_baselines import METRICS, SHORT, human_segmentations, mean, score  # noqa: E402

CATEGORIES = ["Human", "Cup", "Glasses", "Airplane", "Ant", "Chair", "Octopus", "Table", "Teddy", "Hand", "Plier",
              "Fish", "Bird", "Spring", "Armadillo", "Bust", "Mech", "Bearing", "Vase", "Fourleg"]

# The option sets compared (and cross-validated among): the paper's signature's default first (the options name no
# mode: segment() adds --paper), then `lps segment`'s default, the robust signature, and both without the limbs
# (and with fewer); the boundary smoothing off,
# shorter and longer; the other levels and ring radii; the crease weight, the crease factor and the short-cut rule
# in the merge
# (off, weaker and stronger); islands kept; the other readings (maxima+boundary is the paper's). Every set but no-smoothing keeps the default's boundary smoothing.
READINGS = {
    "default": "--level 7 --rings 3 --exemplars minima --merge ward --crease-weight 6 --crease-factor 0.1 --short-cut 2 "
               "--limbs 6 "
               "--boundary-reach 0.16 "
               "--boundary-smoothness 2",
    "robust": "--robust",
    "robust-limbs0": "--robust --limbs 0",
    "robust-factor0": "--robust --crease-factor 0",
    "limbs0": "--limbs 0",
    "limbs3": "--limbs 3",
    "no-smoothing": "--boundary-reach 0",
    "reach0.08": "--boundary-reach 0.08",
    "reach0.24": "--boundary-reach 0.24",
    "smoothness0.5": "--boundary-smoothness 0.5",
    "smoothness4": "--boundary-smoothness 4",
    "h5": "--level 5",
    "h10": "--level 10",
    "h15": "--level 15",
    "nr2": "--rings 2",
    "nr5": "--rings 5",
    "crease0": "--crease-weight 0",
    "crease3": "--crease-weight 3",
    "crease12": "--crease-weight 12",
    "factor0": "--crease-factor 0",
    "short-cut0": "--short-cut 0",
    "short-cut1": "--short-cut 1",
    "short-cut3": "--short-cut 3",
    "keep-islands": "--islands keep",
    "minima+boundary": "--exemplars minima --merge boundary",
    "maxima+ward": "--exemplars maxima --merge ward",
    "maxima+boundary": "--exemplars maxima --merge boundary",
}


def read_off_faces(path):
    """The faces of an OFF file as lists of vertex ids (comments and the header's counts handled)."""
    tokens = []
    with open(path) as f:
        for line in f:
            tokens += line.split("#")[0].split()
    if tokens[0].upper() != "OFF":  # "OFF4 ..." style headers are not in the benchmark; "OFFnv" neither
        tokens = [tokens[0][3:]] + tokens[1:]
    else:
        tokens = tokens[1:]
    vertices, faces = int(tokens[0]), int(tokens[1])
    at = 3 + 3 * vertices
    result = []
    for _ in range(faces):
        corners = int(tokens[at])
        result.append([int(t) for t in tokens[at + 1:at + 1 + corners]])
        at += 1 + corners
    return result


def disconnected_segments(mesh, seg):
    """(segments whose faces form more than one edge-connected piece, segments) of a .seg file on mesh."""
    faces = read_off_faces(mesh)
    labels = [int(line) for line in open(seg)]
    parent = list(range(len(faces)))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x
    first_on_edge = {}  # edge → the faces met so far on it
    for f, corners in enumerate(faces):
        for a, b in zip(corners, corners[1:] + corners[:1]):
            for g in first_on_edge.setdefault((min(a, b), max(a, b)), []):
                if labels[g] == labels[f]:
                    parent[find(g)] = find(f)
            first_on_edge[(min(a, b), max(a, b))].append(f)
    pieces = {}
    for f in range(len(faces)):
        pieces.setdefault(labels[f], set()).add(find(f))
    return sum(1 for p in pieces.values() if len(p) > 1), len(pieces)


def cross_validate(tables, names, fold_of, metric="rand_index_error"):
    """Per fold (fold_of(model)), the name with the least mean metric on the other folds' models, scored on the
    fold's models. Returns ({model: held-out score}, {fold: chosen name})."""
    held_out, chosen = {}, {}
    models = [row[0] for row in tables[names[0]]]
    by_name = {name: {row[0]: row[1][metric] for row in tables[name]} for name in names}
    for fold in dict.fromkeys(fold_of(m) for m in models):
        train = [m for m in models if fold_of(m) != fold]
        best = min(names, key=lambda name: (mean([by_name[name][m] for m in train]), names.index(name)))
        chosen[fold] = best
        for m in models:
            if fold_of(m) == fold:
                held_out[m] = by_name[best][m]
    return held_out, chosen


def id_fold(model):
    """The 3 folds by id: models 20c+1, 20c+6 and 20c+7 (the benchmark subset's ids) each make one."""
    return f"ids 20c+{(int(model) - 1) % 20 + 1}"


def category(model):
    return CATEGORIES[(int(model) - 1) // 20]


def segment(lps, mesh, segments, options, out_dir, name):
    """One `lps segment` run: (the .seg path, wall seconds, child CPU seconds, faces)."""
    seg = out_dir / f"{mesh.stem}_{name}.seg"
    mode = [] if "--robust" in options.split() or "--paper" in options.split() else ["--paper"]
    command = [lps, "segment", str(mesh), "-n", str(segments), "-o", str(out_dir / f"{mesh.stem}_{name}.vtp"),
               "--seg", str(seg)] + mode + options.split()
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    run = subprocess.run(command, capture_output=True, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if run.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed:\n{run.stderr}")
    faces = sum(1 for _ in open(seg))
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return seg, wall, cpu, faces


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("data", type=pathlib.Path)
    parser.add_argument("--lps", default=str(pathlib.Path(__file__).resolve().parents[1] / "build" / "bin" / "lps"))
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("psb-output"))
    parser.add_argument("--config", action="append", default=[], metavar="NAME=OPTIONS",
                        help="a named set of lps segment options, e.g. 'h10=--level 10'")
    parser.add_argument("--baselines", action="store_true", help="also score one segment / every face")
    parser.add_argument("--cgal", help="the cgal-sdf-segment tool, to score CGAL's SDF segmentation too")
    parser.add_argument("--cgal-lambda", default=["0.26", "0.1"], nargs="+",
                        help="CGAL smoothing lambdas to score ('auto': per model, the one whose count is closest to n)")
    parser.add_argument("--markdown", action="store_true", help="print the tables as markdown")
    parser.add_argument("--jobs", type=int, default=1, help="parallel lps runs (timings need 1)")
    args = parser.parse_args()

    configs = dict(c.split("=", 1) for c in args.config) if args.config else READINGS
    counts = [int(line) for line in open(args.data / "util_parameters" / "nSeg-ByModel.txt")]
    models = sorted((p.stem for p in (args.data / "off").glob("*.off")), key=int)
    if not models:
        sys.exit(f"no off/*.off under {args.data}")
    args.out.mkdir(parents=True, exist_ok=True)

    tables = {}
    for name, options in configs.items():
        def run(model):
            mesh = args.data / "off" / f"{model}.off"
            seg, wall, cpu, faces = segment(args.lps, mesh, counts[int(model) - 1], options, args.out, name)
            scores, _ = score(args.lps, mesh, str(seg), human_segmentations(args.data, model))
            return model, scores, wall, cpu, faces, disconnected_segments(mesh, seg)
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            tables[name] = list(pool.map(run, models))
    for lam in (args.cgal_lambda if args.cgal else []):
        def run_cgal(model, lam=lam):
            mesh = args.data / "off" / f"{model}.off"
            seg = args.out / f"{model}_cgal_{lam}.seg"
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            start = time.perf_counter()
            subprocess.run([args.cgal, str(mesh), str(counts[int(model) - 1]), str(seg), lam], check=True,
                           capture_output=True)
            wall = time.perf_counter() - start
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            scores, _ = score(args.lps, mesh, str(seg), human_segmentations(args.data, model))
            cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
            return model, scores, wall, cpu, sum(1 for _ in open(seg)), disconnected_segments(mesh, seg)
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            tables[f"cgal-sdf-{lam}"] = list(pool.map(run_cgal, models))
        configs[f"cgal-sdf-{lam}"] = f"CGAL 5.5 sdf_values + segmentation_from_sdf_values, K = n, lambda {lam}"
    if args.baselines:
        for baseline in ("one", "faces"):
            def run_baseline(model, baseline=baseline):
                mesh = args.data / "off" / f"{model}.off"
                scores, _ = score(args.lps, mesh, f"baseline:{baseline}", human_segmentations(args.data, model))
                return model, scores, float("nan"), float("nan"), 0, None
            with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
                tables[f"baseline:{baseline}"] = list(pool.map(run_baseline, models))

    bar = "|" if args.markdown else " "
    for name, rows in tables.items():
        print(f"\n{name}: {configs.get(name, '')}".rstrip(": "))
        header = ["category", "model", "n"] + SHORT + ["seconds"]
        if args.markdown:
            print("| " + " | ".join(header) + " |")
            print("|" + "---|" * len(header))
        else:
            print(" ".join(f"{h:>9}" for h in header))
        for model, scores, wall, _, _, _ in rows:
            cells = [category(model), model, str(counts[int(model) - 1])] + \
                [f"{scores[m]:.3f}" for m in METRICS] + [f"{wall:.2f}"]
            print(("| " + " | ".join(cells) + " |") if args.markdown else " ".join(f"{c:>9}" for c in cells))
        means = ["mean", "", ""] + [f"{mean([r[1][m] for r in rows]):.3f}" for m in METRICS] + \
            [f"{sum(r[2] for r in rows):.2f}"]
        if args.markdown:
            means = [f"**{c}**" if c else c for c in means]
        print(("| " + " | ".join(means) + " |") if args.markdown else " ".join(f"{c:>9}" for c in means))
        if not name.startswith("baseline:"):
            faces = sum(r[4] for r in rows)
            wall = sum(r[2] for r in rows)
            cpu = sum(r[3] for r in rows)
            tool = "cgal-sdf-segment" if name.startswith("cgal-sdf") else "lps segment"
            print(f"{bar} {tool} on {len(rows)} models, {faces} faces: {wall:.2f} s wall, {cpu:.2f} CPU-s, "
                  f"{10000 * wall / faces:.3f} s wall per 10k faces ({args.jobs} job(s))")
            split = sum(r[5][0] for r in rows)
            print(f"{bar} segments not one edge-connected piece: {split} of {sum(r[5][1] for r in rows)} "
                  f"({sum(1 for r in rows if r[5][0])} of {len(rows)} models); CD defined on "
                  f"{sum(1 for r in rows if r[1]['cut_discrepancy'] == r[1]['cut_discrepancy'])} models")
    lps_names = [name for name in configs if name in tables and not name.startswith(("cgal-sdf", "baseline:"))]
    # A default must give connected segments: option sets that leave any segment in pieces are shown, not chosen.
    split_sets = [name for name in lps_names if any(r[5][0] for r in tables[name])]
    lps_names = [name for name in lps_names if name not in split_sets]
    if split_sets:
        print(f"\nnot eligible as a default (segments in pieces): {', '.join(split_sets)}")
    if len(lps_names) > 1:
        overall = min(lps_names, key=lambda name: (mean([r[1]["rand_index_error"] for r in tables[name]]),
                                                   lps_names.index(name)))
        print(f"\nchosen on all {len(tables[overall])} models (the default to ship): {overall}")
        for protocol, fold_of in (("leave one category out", category), ("3 folds by id", id_fold)):
            held_out, chosen = cross_validate(tables, lps_names, fold_of)
            print(f"cross-validated ({protocol}) over {', '.join(lps_names)}: 1-RI "
                  f"{mean(list(held_out.values())):.3f} on {len(held_out)} models")
            for name in lps_names:
                folds = [fold for fold, c in chosen.items() if c == name]
                if folds:
                    print(f"{bar} chose {name} in {len(folds)} of {len(chosen)} folds ({', '.join(folds)})")
    print("\nLower is better for every metric; CD means skip undefined (nan) entries.")


if __name__ == "__main__":
    main()
