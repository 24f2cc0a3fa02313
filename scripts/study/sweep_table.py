#!/usr/bin/env python3
"""One table row per finished sweep folder: the damping study's columns for any sweep.

For each FOLDER (a `shellfrag sweep` output) it runs `shellfrag criticality FOLDER --no-plots`
and writes the row the damping study writes (scripts/study/damping_study.py: transition kind,
largest step within 10%, width, step per realization, critical point, alpha, beta, gamma,
delta, tau by collapse and by ML, max_time stops, mean wall time per run), labelled LABEL.

  scripts/study/sweep_table.py --table data/study/results/lambda-n6000 \\
      LABEL=FOLDER [LABEL=FOLDER ...] [--bootstrap 200]

Writes TABLE.csv and TABLE.md (both replaced atomically); rows keep the order given.
"""
import argparse
import csv
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import damping_study  # noqa: E402  (the row and the Markdown writer)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cases", nargs="+", metavar="LABEL=FOLDER")
    ap.add_argument("--table", required=True, help="path without extension: TABLE.csv and TABLE.md")
    ap.add_argument("--bootstrap", type=int, default=200)
    args = ap.parse_args()
    rows = []
    for item in args.cases:
        label, sep, folder = item.rpartition("=")  # labels may hold "="
        if not sep or not os.path.isfile(os.path.join(folder, "sweep.json")):
            sys.exit(f"error: {item}: give LABEL=FOLDER with a sweep folder (no sweep.json there)")
        with open(os.path.join(folder, "sweep.json")) as f:
            tasks = json.load(f)["tasks"]
        loading = "pressure" if any("pressure" in t.get("name", "") for t in tasks) else "impact"
        seeds = len({t["seed"] for t in tasks})
        case = {"loading": loading, "law": "node"}
        log = os.path.join(folder, "sweep_table.log")
        row = damping_study.analyse(case, {"bootstrap": args.bootstrap}, folder, "", seeds, label, log, time.time())
        row.pop("study_wall_s", None)  # the analysis's time, not the sweep's
        rows.append(row)
        print(f"{label}: {row['transition']}, per-realization step {row.get('realization_step')}, "
              f"Xc {damping_study.fmt(row.get('Xc'), row.get('Xc_err'))}", flush=True)
    table = args.table + ".csv"
    with open(table + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(dict.fromkeys(k for r in rows for k in r)), restval="")
        w.writeheader()
        w.writerows(rows)
    os.replace(table + ".tmp", table)
    damping_study.write_markdown(table, rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
