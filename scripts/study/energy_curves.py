#!/usr/bin/python3
"""The paper's Fig. 4 from a pressure sweep: energies of the final states below P_c.

For every finished run of a pressure sweep folder whose shell stayed whole (no break), it
takes the final relative volume change dv, the elastic energy E_el and the total energy
E_tot = P0 V0 dv (the pressure's work), fits E_el = C [(dv + 1)^(1/3) - 1]^2 for C by least
squares (as the paper did, its C = 312000 J) and prints the table with the affine C of our
stiffness rule beside it.

  scripts/study/energy_curves.py SWEEP_FOLDER [--csv out.csv]

Needs h5py (Debian: python3-h5py).
"""
import argparse
import json
import os
import sys

import h5py


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folder")
    ap.add_argument("--csv")
    args = ap.parse_args()
    with open(os.path.join(args.folder, "sweep.json")) as f:
        index = json.load(f)
    if index["parameter"] != "pressure":
        sys.exit(f"{args.folder}: a {index['parameter']} sweep; energy curves need a pressure sweep")
    rows = []
    affine = None
    for t in index["tasks"]:
        if t["status"] != "done":
            continue
        with h5py.File(os.path.join(args.folder, t["name"]), "r") as h:
            if len(h["breaks/time"]) > 0:
                continue
            obs = h["observables"]
            dv = float(obs["relative_volume_change/value"][-1])
            volume = obs["volume/value"]
            v0 = float(volume[0])
            elastic = float(obs["elastic_energy/value"][-1])
            kinetic = float(obs["kinetic_energy/value"][-1])
            affine = float(h["run"].attrs["affine_elastic_constant_C"])
            rows.append((t["control"], t["seed"], dv, t["control"] * v0 * dv, elastic, kinetic))
    if not rows:
        sys.exit(f"{args.folder}: no unbroken run to fit")
    rows.sort()
    xs = [((1 + r[2]) ** (1 / 3) - 1) ** 2 for r in rows]
    c_fit = sum(x * r[4] for x, r in zip(xs, rows)) / sum(x * x for x in xs)
    print(f"{'P0 [Pa]':>10} {'seed':>4} {'dv':>10} {'E_tot [J]':>10} {'E_el [J]':>10} {'E_kin [J]':>10} {'E_el/E_tot':>10}")
    for r in rows:
        print(f"{r[0]:10.1f} {r[1]:4d} {r[2]:10.5f} {r[3]:10.2f} {r[4]:10.2f} {r[5]:10.3g} {r[4] / r[3]:10.4f}")
    print(f"fit E_el = C [(dv+1)^(1/3) - 1]^2 over {len(rows)} unbroken final states: C = {c_fit:.4g} J "
          f"(affine C of the mesh {affine:.4g} J, ratio {c_fit / affine:.3f}; paper 312000 J, ours / paper = {c_fit / 312000:.3f})")
    if args.csv:
        with open(args.csv + ".tmp", "w") as f:
            f.write("pressure_pa,seed,dv,e_tot_j,e_el_j,e_kin_j\n")
            for r in rows:
                f.write(",".join(str(v) for v in r) + "\n")
            f.write(f"# C_fit = {c_fit}, C_affine = {affine}\n")
        os.replace(args.csv + ".tmp", args.csv)


if __name__ == "__main__":
    main()
