#!/usr/bin/python3
"""Scores the trivial baselines (and optionally one human segmentation) on Princeton Segmentation Benchmark data
with `lps evaluate-segmentation`, and prints a per-model table plus the mean over the models.

usage: evaluate_psb_baselines.py DATA [--lps build/bin/lps] [--human K] [--jobs N]

DATA holds off/<id>.off and seg/<id>/<id>_<k>.seg (the benchmark's data/off and data/seg/Benchmark layout).
Baselines: "one" (one segment for the whole mesh) and "faces" (every face its own segment), each scored against
all human segmentations of its model. --human K adds human segmentation K of each model scored against the other
humans of that model (models with fewer than two humans are skipped).
"""
import argparse
import concurrent.futures
import csv
import io
import math
import pathlib
import re
import subprocess
import sys
import time

METRICS = ["cut_discrepancy", "hamming", "hamming_rm", "hamming_rf", "rand_index_error",
           "global_consistency_error", "local_consistency_error"]
SHORT = ["CD", "Hamming", "Rm", "Rf", "1-RI", "GCE", "LCE"]


def human_segmentations(data, model):
    def index(path):
        return int(re.search(r"_(\d+)\.seg$", path.name).group(1))
    return sorted((data / "seg" / model).glob(f"{model}_*.seg"), key=index)


def score(lps, mesh, prediction, truths):
    """One `lps evaluate-segmentation --csv` run: (scores by metric name, seconds)."""
    command = [lps, "evaluate-segmentation", str(mesh)]
    command += ["--baseline", prediction[len("baseline:"):]] if prediction.startswith("baseline:") else [prediction]
    command += [str(t) for t in truths] + ["--csv-header"]
    start = time.perf_counter()
    run = subprocess.run(command, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if run.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed:\n{run.stderr}")
    row = next(csv.DictReader(io.StringIO(run.stdout)))
    return {m: float(row[m]) for m in METRICS}, seconds


def mean(values):
    defined = [v for v in values if not math.isnan(v)]
    return sum(defined) / len(defined) if defined else math.nan


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("data", type=pathlib.Path)
    parser.add_argument("--lps", default=str(pathlib.Path(__file__).resolve().parents[1] / "build" / "bin" / "lps"))
    parser.add_argument("--human", type=int, help="also score human segmentation K against the other humans")
    parser.add_argument("--jobs", type=int, default=1)
    args = parser.parse_args()

    models = sorted((p.stem for p in (args.data / "off").glob("*.off")), key=int)
    if not models:
        sys.exit(f"no off/*.off under {args.data}")
    tasks = []  # (method, model, prediction, truths)
    for model in models:
        humans = human_segmentations(args.data, model)
        if not humans:
            continue
        mesh = args.data / "off" / f"{model}.off"
        for baseline in ("one", "faces"):
            tasks.append((f"baseline:{baseline}", model, mesh, f"baseline:{baseline}", humans))
        if args.human is not None:
            pick = [h for h in humans if h.name == f"{model}_{args.human}.seg"]
            others = [h for h in humans if h.name != f"{model}_{args.human}.seg"]
            if pick and others:
                tasks.append((f"human:{args.human}", model, mesh, str(pick[0]), others))

    start = time.perf_counter()
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        results = list(pool.map(lambda t: score(args.lps, t[2], t[3], t[4]), tasks))
    total = time.perf_counter() - start

    methods = list(dict.fromkeys(t[0] for t in tasks))
    for method in methods:
        print(f"\n{method}")
        print(f"{'model':>6} {'truths':>6} " + " ".join(f"{s:>8}" for s in SHORT) + f" {'seconds':>8}")
        rows = [(t, r) for t, r in zip(tasks, results) if t[0] == method]
        for task, (scores, seconds) in rows:
            print(f"{task[1]:>6} {len(task[4]):>6} " + " ".join(f"{scores[m]:8.4f}" for m in METRICS) +
                  f" {seconds:8.3f}")
        print(f"{'mean':>6} {'':>6} " + " ".join(f"{mean([r[0][m] for _, r in rows]):8.4f}" for m in METRICS))
    slowest = max(zip(tasks, results), key=lambda tr: tr[1][1])
    print(f"\n{len(tasks)} runs in {total:.1f} s wall ({args.jobs} job(s)); slowest: model {slowest[0][1]} "
          f"{slowest[0][0]} with {len(slowest[0][4])} truths, {slowest[1][1]:.2f} s")
    print("CD means skip undefined (nan) entries; 'one' has no cut, so its CD is undefined everywhere.")


if __name__ == "__main__":
    main()
