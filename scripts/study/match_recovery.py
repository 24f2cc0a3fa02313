#!/usr/bin/env python3
"""The match recovery study: does `shellfrag match` find a load it was not told?

For every case of a study file (a scene, a range, loads L*) and every experiment seed set, it
simulates `eggs` shells at L* (seeds s, s+1, ...), renders each as a synthetic scan
(render-scan), scans them into one experiment file, and matches it by every objective (ks,
ad, average_mass, fragment_count). The model runs of one case share one folder (the match
folders link to it), so a load and seed is run once for all experiments and objectives.
One row per (case, L*, experiment, objective): the matched value, the interval, whether it
holds L*, its width high/low, and whether both ends are bounded.

  scripts/study/match_recovery.py data/study/match-recovery.toml [--runs out/match-study] [--jobs 2]

Results go to data/study/results/<study name>.csv and .md (the runs stay in --runs).
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time
import tomllib

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SHELLFRAG = os.environ.get("SHELLFRAG", os.path.join(ROOT, "build", "shellfrag"))  # a copy keeps a rebuild out
OBJECTIVES = ["ks", "ad", "average_mass", "fragment_count"]
KEY = {"impact": "load.energy", "pressure": "load.pressure"}
LAB = {"impact": "impact", "pressure": "explosion"}


class NotFlat(Exception):
    """A piece covers more than a hemisphere: render-scan cannot lay it flat (below the critical point)."""


def run(args):
    result = subprocess.run([SHELLFRAG] + [str(a) for a in args], capture_output=True, text=True)
    if result.returncode != 0:
        if "cannot be laid flat" in result.stderr:
            raise NotFlat(result.stderr.strip())
        sys.exit("failed: shellfrag " + " ".join(map(str, args)) + "\n" + result.stderr)
    return result.stdout


def experiment(case, load, first_seed, eggs, dpi, folder):
    """The scanned experiment of `eggs` shells at `load`; made once, reused."""
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, "experiment.h5")
    if os.path.exists(path):
        return path
    pages = []
    for seed in range(first_seed, first_seed + eggs):
        run_file = os.path.join(folder, f"egg-{seed}.h5")
        sets = [a for s in case["set"] for a in ("--set", s)]
        run(["simulate", os.path.join(ROOT, case["scene"]), "-o", run_file, "--seed", seed, "--threads", 2,
             "--set", f"{KEY[case['loading']]}={load}"] + sets)
        page = os.path.join(folder, f"egg-{seed}.png")
        run(["render-scan", run_file, "-o", page, "--dpi", dpi, "--page", "fit", "--noise", 1, "--seed", seed])
        pages.append(page)
    run(["scan"] + pages + ["--no-fill-holes", "--dust", 20, "--loading", LAB[case["loading"]], "-o", path])
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("study")
    parser.add_argument("--runs", default=os.path.join(ROOT, "out", "match-study"))
    parser.add_argument("--jobs", default="auto")
    a = parser.parse_args()
    with open(a.study, "rb") as f:
        study = tomllib.load(f)
    d = study["defaults"]
    name = os.path.splitext(os.path.basename(a.study))[0]
    rows = []
    skipped = []
    for case in study["case"]:
        shared = os.path.join(a.runs, case["loading"], "runs")
        os.makedirs(shared, exist_ok=True)
        for load in case["loads"]:
            for first in d["experiment_seeds"]:
                folder = os.path.join(a.runs, case["loading"], f"L{load:g}-seed{first}")
                try:
                    exp = experiment(case, load, first, d["eggs"], d["dpi"], folder)
                except NotFlat as e:
                    print(f"{case['loading']:8s} L* = {load:7g}  eggs {first}  skipped: {e}", flush=True)
                    skipped.append(f"{case['loading']} L* = {load:g} (eggs from seed {first}): {e}")
                    continue
                for objective in OBJECTIVES:
                    out = os.path.join(folder, "match-" + objective)
                    os.makedirs(out, exist_ok=True)
                    if not os.path.islink(os.path.join(out, "runs")):
                        os.symlink(os.path.relpath(shared, out), os.path.join(out, "runs"))
                    sets = [x for s in case["set"] for x in ("--set", s)]
                    t = time.time()
                    run(["match", exp, os.path.join(ROOT, case["scene"]), "-o", out, "--objective", objective,
                         "--range", f"{case['range'][0]}:{case['range'][1]}", "--seeds", d["seeds"],
                         "--points", d["points"], "--refine", d["refine"], "--jobs", a.jobs] + sets)
                    with open(os.path.join(out, "match.json")) as f:
                        m = json.load(f)
                    mt = m["matched"]
                    row = {"loading": case["loading"], "L*": load, "experiment_seeds": first, "objective": objective,
                           "value": mt["value"], "low": mt["low"], "high": mt["high"],
                           "holds": mt["low"] <= load <= mt["high"], "width": mt["high"] / mt["low"],
                           "bounded": mt["identifiable"], "error": mt["value"] / load - 1.0,
                           "runs_now": m["runs_now"], "wall_s": time.time() - t}
                    rows.append(row)
                    print(f"{case['loading']:8s} L* = {load:7g}  eggs {first}  {objective:14s} "
                          f"{mt['value']:9.4g} [{mt['low']:9.4g}, {mt['high']:9.4g}]  holds {row['holds']!s:5s} "
                          f"width {row['width']:.3f}  ran {m['runs_now']}", flush=True)
    results = os.path.join(ROOT, "data", "study", "results")
    os.makedirs(results, exist_ok=True)
    with open(os.path.join(results, name + ".csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(results, name + ".md"), "w") as f:
        f.write(f"# {name}: recovery of a known load by `shellfrag match`\n\n")
        f.write(f"`scripts/study/match_recovery.py {os.path.relpath(a.study, ROOT)}`; {d['eggs']} eggs per experiment, "
                f"{d['seeds']} seeds per load, {d['points']} coarse points, {d['refine']} refinements.\n\n")
        f.write("| loading | L* | eggs from seed | objective | matched | interval | holds L* | high/low | |error| |\n")
        f.write("|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            f.write(f"| {r['loading']} | {r['L*']:g} | {r['experiment_seeds']} | {r['objective']} | {r['value']:.4g} | "
                    f"[{r['low']:.4g}, {r['high']:.4g}]{'' if r['bounded'] else ' (open)'} | "
                    f"{'yes' if r['holds'] else 'no'} | {r['width']:.3f} | {abs(r['error']):.3f} |\n")
        f.write("\nPer objective over all experiments:\n\n| objective | holds L* | median high/low | "
                "median |error| | open intervals |\n|---|---|---|---|---|\n")
        for objective in OBJECTIVES:
            mine = [r for r in rows if r["objective"] == objective]
            widths = sorted(r["width"] for r in mine)
            errors = sorted(abs(r["error"]) for r in mine)
            f.write(f"| {objective} | {sum(r['holds'] for r in mine)} of {len(mine)} | "
                    f"{widths[len(widths) // 2]:.3f} | {errors[len(errors) // 2]:.3f} | "
                    f"{sum(not r['bounded'] for r in mine)} |\n")
        for line in skipped:
            f.write(f"\nSkipped: {line}\n")
    print("wrote", os.path.join(results, name + ".md"))


if __name__ == "__main__":
    main()
