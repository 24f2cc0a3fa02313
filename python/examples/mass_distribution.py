#!/usr/bin/env python3
"""The report's figure "Fragment mass distributions F(m)" from Python.

    python3 python/examples/mass_distribution.py out/main/experiment.h5 \
        out/main/impact-1800J.h5 out/main/impact-2700J.h5 -o F_of_m.png [--json bins.json]

Reads an experiment file (shellfrag scan) and model run files (shellfrag simulate), divides
each sample by the mass of one of its events (an experiment's total by its number of images:
one per egg; a run's by M_tot), bins x = m / M_event on log bins common to all samples (5 per
decade, from the smallest x of any sample), as `shellfrag report` does, fits tau by maximum
likelihood, and draws F(x) with the fitted power laws on log-log axes (matplotlib).
--json writes the bins it drew, in the layout of report.json's mass-distribution section.
"""

import argparse
import json
import sys

import numpy as np

import shellfrag


def samples(experiment, runs):
    """(label, masses, events, total mass, resolution limit) of every input."""
    out = []
    if experiment:
        e = shellfrag.read_experiment(experiment)
        out.append(("experiment", e["masses"], max(1, len(e["images"])), e["total_mass"], e["resolution_limit"]))
    for path in runs:
        r = shellfrag.read_run(path)
        load = f"E0 = {r['load']:g} J" if r["load_kind"] == "impact" else f"P0 = {r['load']:g} Pa"
        label = f"model ({load})"
        out.append((label, r["masses"], 1, r["total_mass"], r["resolution_limit"]))
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("experiment", help="experiment file of shellfrag scan ('' for none)")
    parser.add_argument("runs", nargs="*", help="run files of shellfrag simulate")
    parser.add_argument("-o", "--output", default="F_of_m.png", help="figure to write (PNG, SVG, PDF)")
    parser.add_argument("--json", help="also write the bins as JSON")
    parser.add_argument("--bins-per-decade", type=float, default=5.0)
    args = parser.parse_args(argv)

    inputs = samples(args.experiment, args.runs)
    # The common lowest edge: the smallest m / M_event of any sample (the report's rule).
    lower = min(float(np.min(m * float(events) / total)) for _, m, events, total, _ in inputs)
    drawn = []
    for label, m, events, total, limit in inputs:
        event_mass = total / float(events)
        x = m / event_mass
        bins = shellfrag.log_bins(x, bins_per_decade=args.bins_per_decade, lower=lower)
        tau = shellfrag.fit(m, total_mass=total, bootstrap=0, gof=0)
        drawn.append((label, event_mass, limit, bins, tau))
        print(f"{label}: {len(m)} fragments, tau = {tau.tau:.3f} +- {tau.tau_err:.3f} above "
              f"x = {tau.xmin / event_mass:.3g}")

    if args.json:
        with open(args.json, "w") as f:
            json.dump({"bins_per_decade": args.bins_per_decade, "common_lower_edge": lower,
                       "samples": [{"label": label, "event_mass": event_mass,
                                    "bins": [{"lower": lo, "upper": hi, "centre": c, "count": int(n), "density": F,
                                              "error": err}
                                             for lo, hi, c, n, F, err in zip(*(bins[k].tolist() for k in
                                                                                ("lower", "upper", "centre", "count",
                                                                                 "F", "error")))]}
                                   for label, event_mass, _, bins, _ in drawn]}, f, indent=1)

    import matplotlib

    matplotlib.use("Agg")  # no display needed
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    for label, event_mass, limit, bins, tau in drawn:
        points = ax.errorbar(bins["centre"], bins["F"], yerr=bins["error"], fmt="o", ms=4, capsize=2, label=label)
        colour = points[0].get_color()
        # The ML power law above xmin, through the bins it covers (geometric mean of F x^tau).
        xmin = tau.xmin / event_mass
        above = bins["centre"] >= xmin
        if above.any():
            xs = np.geomspace(xmin, bins["upper"][above].max(), 50)
            scale = np.exp(np.mean(np.log(bins["F"][above]) + tau.tau * np.log(bins["centre"][above])))
            ax.plot(xs, scale * xs ** -tau.tau, "-", color=colour, lw=1,
                    label=f"tau = {tau.tau:.2f} +- {tau.tau_err:.2f}")
        if limit > 0:
            ax.axvspan(lower, limit / event_mass, color=colour, alpha=0.1)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("m / M_tot")
    ax.set_ylabel("F(m / M_tot)")
    ax.set_title("Fragment mass distributions F(m)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
