#!/usr/bin/env python3
"""beta against the critical point and the fit window, from a criticality-controls.csv.

beta is the slope of log <Mmax/Mtot> against log (E_c - E0) over the control values E0 below
E_c within a fraction W of it, E_c (1 - W) <= E0 < E_c. `shellfrag criticality` fits beta only
for a transition it classifies continuous, over every point below its bracket and with its own
E_c; this prints the slope for each given E_c and W, to show how much beta depends on them.

  scripts/study/beta_window.py CONTROLS.csv --ec 1260 1280 1300 --window 0.1 0.2

Needs numpy. Prints one row per (E_c, W): the points used and the slope (least squares).
"""
import argparse
import sys

import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("controls", help="criticality-controls.csv of `shellfrag criticality`")
    ap.add_argument("--ec", type=float, nargs="+", required=True, help="trial critical points [J or Pa]")
    ap.add_argument("--window", type=float, nargs="+", default=[0.1, 0.2], help="fractions W of E_c below it")
    args = ap.parse_args()
    try:
        data = np.genfromtxt(args.controls, delimiter=",", names=True, skip_header=1)
    except OSError as e:
        sys.exit(f"error: {args.controls}: {e}")
    x, y = data["control"], data["largest_fraction"]
    print("| E_c | W | E0 fitted | beta |")
    print("|---|---|---|---|")
    for ec in args.ec:
        for w in args.window:
            use = (x < ec) & (x >= ec * (1.0 - w)) & (y > 0)
            if use.sum() < 2:
                print(f"| {ec:g} | {w:g} | {x[use].tolist()} | - (under 2 points) |")
                continue
            slope = np.polyfit(np.log(ec - x[use]), np.log(y[use]), 1)[0]
            print(f"| {ec:g} | {w:g} | {', '.join(f'{v:g}' for v in x[use])} | {slope:.3f} |")


if __name__ == "__main__":
    main()
