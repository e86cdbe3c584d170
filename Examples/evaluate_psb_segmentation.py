#!/usr/bin/python3
"""Segments every Princeton Segmentation Benchmark model with `lps segment` and scores it against all the model's
human segmentations with `lps evaluate-segmentation`: a per-category table, the mean over models, and the time of
each `lps segment` run (process start, reading, signature, segmentation and writing included).

usage: evaluate_psb_segmentation.py DATA [--lps build/bin/lps] [--out DIR] [--config NAME=OPTIONS ...]
                                    [--baselines] [--cgal build-cgal/cgal-sdf-segment] [--markdown] [--jobs N]

DATA holds off/<id>.off, seg/<id>/<id>_<k>.seg and util_parameters/nSeg-ByModel.txt (line i = the segment count
of model i, used as -n). Every model gets the same options; nothing is tuned per model. Without --config the four
readings are compared: minima+ward (the default), minima+boundary, maxima+ward and maxima+boundary (the paper's
literal reading). --cgal adds CGAL's SDF segmentation (make compare-cgal builds the tool) with K = n clusters.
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

READINGS = {
    "minima+ward": "--exemplars minima --merge ward",
    "minima+boundary": "--exemplars minima --merge boundary",
    "maxima+ward": "--exemplars maxima --merge ward",
    "maxima+boundary": "--exemplars maxima --merge boundary",
}


def category(model):
    return CATEGORIES[(int(model) - 1) // 20]


def segment(lps, mesh, segments, options, out_dir, name):
    """One `lps segment` run: (the .seg path, wall seconds, child CPU seconds, faces)."""
    seg = out_dir / f"{mesh.stem}_{name}.seg"
    command = [lps, "segment", str(mesh), "-n", str(segments), "-o", str(out_dir / f"{mesh.stem}_{name}.vtp"),
               "--seg", str(seg)] + options.split()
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
    parser.add_argument("--cgal-lambda", default=["0.26"], nargs="+",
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
            return model, scores, wall, cpu, faces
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
            return model, scores, wall, cpu, sum(1 for _ in open(seg))
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            tables[f"cgal-sdf-{lam}"] = list(pool.map(run_cgal, models))
        configs[f"cgal-sdf-{lam}"] = f"CGAL 5.5 sdf_values + segmentation_from_sdf_values, K = n, lambda {lam}"
    if args.baselines:
        for baseline in ("one", "faces"):
            def run_baseline(model, baseline=baseline):
                mesh = args.data / "off" / f"{model}.off"
                scores, _ = score(args.lps, mesh, f"baseline:{baseline}", human_segmentations(args.data, model))
                return model, scores, float("nan"), float("nan"), 0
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
        for model, scores, wall, _, _ in rows:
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
    print("\nLower is better for every metric; CD means skip undefined (nan) entries.")


if __name__ == "__main__":
    main()
