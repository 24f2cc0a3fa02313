#!/usr/bin/python3
"""Do two sweeps of the same loads and seeds give the same statistics? Compares sweep folder B
(e.g. another integrator or time step) with folder A run by run and load by load.

Runs are paired by file name (energy-1200_seed-3.h5 in both folders: the same mesh and load).
Per load it prints <Mmax/Mtot> of each folder with its standard error over the seeds, the mean
of the paired differences B - A with its standard error, the mean fragment count of each, the
two-sample Kolmogorov-Smirnov p value of the pooled fragment masses above the cut (masses of at
least --min-nodes mean node masses), and the steps and stepping time of each. The last line
sums the work and says how many loads differ by more than two standard errors.

    scripts/study/compare_sweeps.py A_FOLDER B_FOLDER [--min-nodes 10]

Only loads with runs in both folders are compared. Needs Debian's python3-h5py, numpy, scipy.
"""
import argparse
import pathlib
import re
import sys

import h5py
import numpy as np
from scipy.stats import ks_2samp

NAME = re.compile(r"^(?P<load>[a-z]+-[-+.0-9eE]+)_seed-(?P<seed>\d+)\.h5$")


def runs(folder):
    """{(load, seed): run file} of a sweep folder's run files."""
    found = {}
    for path in sorted(pathlib.Path(folder).glob("*.h5")):
        match = NAME.match(path.name)
        if match:
            found[(match["load"], int(match["seed"]))] = path
    return found


def read(path):
    with h5py.File(path, "r") as f:
        run = f["/run"].attrs
        node_mass = f["/particles/shell/mass"][...]
        return {
            "masses": np.sort(f["/fragments/mass"][...])[::-1],
            "total": float(run["total_mass"]),
            "node_mass": float(node_mass.mean()),
            "steps": int(run["steps"]),
            "seconds": float(run["stepping_time_s"]),
        }


def mean_and_error(values):
    values = np.asarray(values, dtype=float)
    error = values.std(ddof=1) / np.sqrt(len(values)) if len(values) > 1 else float("nan")
    return values.mean(), error


def load_value(load):
    return float(load.split("-", 1)[1])


def compare(a_folder, b_folder, min_nodes):
    a_runs, b_runs = runs(a_folder), runs(b_folder)
    pairs = sorted(set(a_runs) & set(b_runs), key=lambda k: (load_value(k[0]), k[1]))
    if not pairs:
        raise SystemExit(f"compare_sweeps.py: error: no run file of {b_folder} has a namesake in {a_folder}")
    loads = sorted({load for load, _ in pairs}, key=load_value)
    print("| load | runs | <Mmax/Mtot> A | <Mmax/Mtot> B | B - A (paired) | fragments A | fragments B "
          "| count (B - A) / A | KS p (masses) | steps A | steps B | stepping s A | stepping s B |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    totals = np.zeros(4)
    differing = 0
    for load in loads:
        seeds = [seed for l, seed in pairs if l == load]
        a = [read(a_runs[(load, s)]) for s in seeds]
        b = [read(b_runs[(load, s)]) for s in seeds]
        largest_a = [r["masses"][0] / r["total"] for r in a]
        largest_b = [r["masses"][0] / r["total"] for r in b]
        ma, ea = mean_and_error(largest_a)
        mb, eb = mean_and_error(largest_b)
        md, ed = mean_and_error(np.subtract(largest_b, largest_a))
        if len(seeds) > 1 and abs(md) > 2.0 * ed:
            differing += 1
        count_a = np.array([len(r["masses"]) for r in a], dtype=float)
        count_b = np.array([len(r["masses"]) for r in b], dtype=float)
        mc, ec = mean_and_error((count_b - count_a) / count_a)
        cut = min_nodes * a[0]["node_mass"]
        pooled_a = np.concatenate([r["masses"][r["masses"] >= cut] for r in a])
        pooled_b = np.concatenate([r["masses"][r["masses"] >= cut] for r in b])
        ks = ks_2samp(pooled_a, pooled_b).pvalue if len(pooled_a) > 1 and len(pooled_b) > 1 else float("nan")
        work = [sum(r["steps"] for r in a), sum(r["steps"] for r in b), sum(r["seconds"] for r in a),
                sum(r["seconds"] for r in b)]
        totals += work
        print(f"| {load} | {len(seeds)} | {ma:.3f} +- {ea:.3f} | {mb:.3f} +- {eb:.3f} | {md:+.3f} +- {ed:.3f} "
              f"| {count_a.mean():.1f} | {count_b.mean():.1f} | {mc:+.3f} +- {ec:.3f} | {ks:.3g} | {work[0]} | {work[1]} | {work[2]:.1f} | {work[3]:.1f} |")
    print(f"\n{len(pairs)} paired runs at {len(loads)} loads; B - A beyond 2 standard errors at {differing} of them; "
          f"steps B / A = {totals[1] / totals[0]:.3f}, stepping time B / A = {totals[3] / totals[2]:.3f} "
          f"({totals[2]:.0f} s against {totals[3]:.0f} s)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("a", help="sweep folder A (the reference)")
    parser.add_argument("b", help="sweep folder B")
    parser.add_argument("--min-nodes", type=float, default=10.0,
                        help="KS test on the masses of at least this many mean node masses (default 10)")
    args = parser.parse_args()
    for folder in (args.a, args.b):
        if not pathlib.Path(folder).is_dir():
            sys.exit(f"compare_sweeps.py: error: {folder}: not a folder")
    compare(args.a, args.b, args.min_nodes)


if __name__ == "__main__":
    main()
