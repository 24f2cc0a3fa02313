#!/usr/bin/python3
"""What a broken shell is made of: how many springs broke, and whether its pieces are solid.

For every run file given (or every finished run of a sweep folder), in load order:
  intact        the fraction of springs still intact at the end (/springs/intact);
  Mmax/Mtot     the largest fragment as shellfrag defines it: nodes joined by intact springs;
  its intact    the fraction of intact springs among the largest fragment's own springs;
  whole tri     the fraction of mesh triangles whose three edges are all intact;
  solid/Mtot    the largest *solid* piece: whole triangles joined across a shared edge, its
                mass the nodes of those triangles.
A fragment whose intact fraction is below the central-force rigidity threshold of a
triangular net (p_r = 0.660, Jacobs & Thorpe, PRL 75, 4051, 1995) is a floppy net, not a plate:
it can unfold without stretching a spring, so it stops breaking and stays "one piece" as long
as it is connected (bond percolation threshold of the triangular lattice p_c = 2 sin(pi/18)
= 0.347). Compare its Mmax/Mtot with solid/Mtot.

  scripts/study/damage_structure.py RUN.h5... | SWEEP_FOLDER... [--csv out.csv]

Needs h5py and numpy (Debian: python3-h5py, python3-numpy).
"""
import argparse
import csv
import json
import math
import os
import sys
import tomllib

import h5py
import numpy as np

RIGIDITY_THRESHOLD = 0.660  # central-force triangular net
PERCOLATION_THRESHOLD = 2 * math.sin(math.pi / 18)  # bond percolation, triangular lattice


def components(count, edges):
    """Union-find over `edges` (pairs of indices < count): the component label of each index."""
    parent = list(range(count))

    def root(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for a, b in edges:
        ra, rb = root(int(a)), root(int(b))
        if ra != rb:
            parent[ra] = rb
    return np.array([root(a) for a in range(count)])


def analyse(path):
    with h5py.File(path, "r") as h:
        springs = h["connectivity/springs"][:]
        intact = h["springs/intact"][:].astype(bool)
        triangles = h["connectivity/triangles"][:]
        mass = h["particles/shell/mass"][:]
        text = h["parameters"].attrs["scene"]
        scene = tomllib.loads(text.decode() if isinstance(text, bytes) else text)
        seed = int(h["parameters"].attrs["seed"])
        fragments = len(h["fragments/mass"])
    total = mass.sum()
    load = scene["load"]
    kind = load["kind"]
    value = load["pressure"] if kind == "pressure" else load.get("energy", float("nan"))

    labels = components(len(mass), springs[intact])
    by_label = np.bincount(labels, weights=mass)
    largest = by_label.max() / total
    # The largest fragment's own springs (both ends in it): how many of them are intact.
    in_largest = labels == np.argmax(by_label)
    own = in_largest[springs[:, 0]] & in_largest[springs[:, 1]]
    largest_intact = intact[own].mean() if own.any() else float("nan")

    index = {(int(min(a, b)), int(max(a, b))): s for s, (a, b) in enumerate(springs)}
    edge_of = np.array([[index[tuple(sorted((int(t[c]), int(t[(c + 1) % 3]))))] for c in range(3)] for t in triangles])
    whole = intact[edge_of].all(axis=1)
    # Whole triangles that share an (intact) edge belong to one solid piece.
    first_owner, joins = {}, []
    for t in np.nonzero(whole)[0]:
        for e in edge_of[t]:
            if e in first_owner:
                joins.append((first_owner[e], t))
            else:
                first_owner[e] = t
    tri_labels = components(len(triangles), joins)
    nodes_of = {}
    for t in np.nonzero(whole)[0]:
        nodes_of.setdefault(tri_labels[t], set()).update(int(n) for n in triangles[t])
    solid = max((mass[list(n)].sum() for n in nodes_of.values()), default=0.0) / total
    return {
        "file": os.path.basename(path),
        "loading": kind,
        "load": value,
        "seed": seed,
        "nodes": len(mass),
        "intact": intact.mean(),
        "fragments": fragments,
        "largest": largest,
        "largest_intact": largest_intact,
        "whole_triangles": whole.mean(),
        "largest_solid": solid,
    }


def run_files(arguments):
    for a in arguments:
        if os.path.isdir(a):
            with open(os.path.join(a, "sweep.json")) as f:
                for t in json.load(f)["tasks"]:
                    if t["status"] == "done":
                        yield os.path.join(a, t["name"])
        else:
            yield a


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("inputs", nargs="+")
    ap.add_argument("--csv")
    args = ap.parse_args()
    rows = []
    for path in run_files(args.inputs):
        try:
            rows.append(analyse(path))
        except (OSError, KeyError) as error:
            sys.exit(f"{path}: not a shellfrag run file with its connectivity ({error})")
    rows.sort(key=lambda r: (r["loading"], r["nodes"], r["load"], r["seed"]))
    print(
        "| run | N | load | seed | springs intact | fragments | Mmax/Mtot | its springs intact | whole triangles"
        " | largest solid / Mtot |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        unit = "Pa" if r["loading"] == "pressure" else "J"
        print(
            f"| {r['file']} | {r['nodes']} | {r['load']:.4g} {unit} | {r['seed']} | {r['intact']:.3f} | {r['fragments']}"
            f" | {r['largest']:.3f} | {r['largest_intact']:.3f} | {r['whole_triangles']:.3f} | {r['largest_solid']:.3f} |"
        )
    floppy = sum(r["largest_intact"] < RIGIDITY_THRESHOLD and r["largest"] > 0.05 for r in rows)
    print(
        f"\n{floppy} of {len(rows)} runs keep a piece above 5% of the shell with fewer than {RIGIDITY_THRESHOLD} of its"
        f" own springs intact: a floppy net (bond percolation at {PERCOLATION_THRESHOLD:.3f})"
    )
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)


if __name__ == "__main__":
    main()
