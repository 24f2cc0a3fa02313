#!/usr/bin/python3
"""Would a shorter quiet window have changed any fragment? Replays the final-state stop rule
(sim/stop_rule.hpp) on finished run files for candidate quiet windows.

A run's fragments are the connected pieces of its intact springs, so a run stopped earlier has
the fragments of its springs intact at that time: the final ones with the springs that broke
later restored. For each run and each window q the script replays the rule on the stored
observables (the largest intact strain every output.observe_every steps, the break times) and
reports when it would have stopped, the share of the steps saved, the breaks that came after
that stop and whether the fragment masses would differ (a late break inside a piece changes
none). Only windows up to the run's own time.quiet_time can be replayed (a run is not
observed after its own stop).

    scripts/study/stop_replay.py --quiet 0.002 0.003 0.004 -- SWEEP_FOLDER_OR_RUN_FILES...

Prints one line per window over all runs, and with --runs one line per run and window. The
replay is a screen, not a proof: the rule in a run samples the strains 16 times per window, the
replay at every stored observation, so near a threshold the two can stop at different times.
The proof is a rerun with the shorter window, compared run by run:

    scripts/study/stop_replay.py --compare OLD_SWEEP_FOLDER NEW_SWEEP_FOLDER

prints, for every run file in both, the steps of each, the share saved and whether the
fragment masses are the same to the bit. And how a run broke up over time:

    scripts/study/stop_replay.py --at 0.005 0.01 0.02 0.05 0.1 -- SWEEP_FOLDER_OR_RUN_FILES...

prints Mmax/Mtot and the fragment count of every run at those times (its fragments then: the
final springs with the later breaks put back) and the mean Mmax/Mtot per load.
Needs Debian's python3-h5py, numpy and scipy.
"""
import argparse
import pathlib
import sys

import h5py
import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components


def run_files(paths):
    for p in map(pathlib.Path, paths):
        yield from sorted(p.glob("*.h5")) if p.is_dir() else [p]


def scene_value(scene_text, section, key):
    """A number from the resolved scene (TOML) stored in the run file."""
    current = None
    for line in scene_text.splitlines():
        line = line.split("#", 1)[0].strip()
        if line.startswith("["):
            current = line.strip("[]")
        elif current == section and "=" in line:
            name, value = (s.strip() for s in line.split("=", 1))
            if name == key:
                return float(value)
    raise KeyError(f"{section}.{key}")


def fragment_masses(springs, intact, node_mass):
    """Sorted masses of the connected pieces of the intact springs."""
    n = len(node_mass)
    edges = springs[intact]
    graph = coo_matrix((np.ones(len(edges)), (edges[:, 0], edges[:, 1])), shape=(n, n))
    _, label = connected_components(graph, directed=False)
    return np.sort(np.bincount(label, weights=node_mass))


def strains_settled(first, second, now, quiet, max_time, eps_c):
    """sim::strains_settled on the halves' largest strains."""
    rise = second - first
    if rise <= 0.0:
        return True
    halves_left = max(0.0, max_time - now) / (0.5 * quiet)
    return second + rise * halves_left < eps_c


def replay(times, strains, breaks, quiet, max_time, eps_c):
    """The first observed time at which the final-state rule with window quiet stops, or None."""
    for k, now in enumerate(times):
        before = breaks[breaks <= now]
        last = before[-1] if len(before) else 0.0
        if now - last < quiet:
            continue
        window = (times >= now - quiet) & (times <= now)
        first = strains[window & (times < now - 0.5 * quiet)]
        second = strains[window & (times >= now - 0.5 * quiet)]
        if len(first) and len(second) and strains_settled(first.max(), second.max(), now, quiet, max_time, eps_c):
            return now
    return None


def compare(old_folder, new_folder):
    """Run by run: steps before and after, and the fragment masses compared to the bit."""
    same = runs = 0
    old_steps = new_steps = 0
    for old in sorted(pathlib.Path(old_folder).glob("*.h5")):
        new = pathlib.Path(new_folder) / old.name
        if not new.exists():
            continue
        masses, steps = [], []
        for path in (old, new):
            with h5py.File(path, "r") as f:
                masses.append(np.sort(f["/fragments/mass"][...]))
                steps.append(int(f["/run"].attrs["steps"]))
        equal = masses[0].shape == masses[1].shape and bool(np.all(masses[0] == masses[1]))
        runs += 1
        same += equal
        old_steps += steps[0]
        new_steps += steps[1]
        print(f"{old.name}: steps {steps[0]} -> {steps[1]} (saved {1 - steps[1] / steps[0]:.2f}), "
              f"{len(masses[0])} -> {len(masses[1])} fragments, masses {'the same' if equal else 'DIFFERENT'}")
    if runs:
        print(f"{runs} runs: {same} with the same fragment masses; steps {old_steps} -> {new_steps} "
              f"(saved {1 - new_steps / old_steps:.2f})")
    return 0 if runs and same == runs else 1


def break_up_over_time(paths, times):
    """Mmax/Mtot and fragments of every run at the given times, and the mean per load."""
    per_load = {}
    for path in run_files(paths):
        with h5py.File(path, "r") as f:
            springs = f["/connectivity/springs"][...]
            intact = f["/springs/intact"][...].astype(bool)
            breaks = f["/breaks/time"][...]
            broken = f["/breaks/spring"][...]
            node_mass = f["/particles/shell/mass"][...]
            reason = f["/run"].attrs["stop_reason"]
            reason = reason.decode() if isinstance(reason, bytes) else reason
            end = float(f["/run"].attrs["end_time"])
        largest, counts = [], []
        for t in times:
            then = intact.copy()
            then[broken[breaks > t]] = True
            masses = fragment_masses(springs, then, node_mass)
            largest.append(masses[-1] / masses.sum())
            counts.append(len(masses))
        per_load.setdefault(path.name.split("_seed")[0], []).append(largest)
        cells = " ".join(f"{t * 1e3:g} ms: {m:.3f} ({n})" for t, m, n in zip(times, largest, counts))
        print(f"{path.name} ({reason} at {end * 1e3:.1f} ms): Mmax/Mtot (fragments) at {cells}")
    for load, rows in per_load.items():
        means = np.mean(rows, axis=0)
        print(f"{load}, {len(rows)} runs: <Mmax/Mtot> at " +
              " ".join(f"{t * 1e3:g} ms: {m:.3f}" for t, m in zip(times, means)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("paths", nargs="*", help="sweep folders or run files")
    parser.add_argument("--quiet", nargs="+", type=float, help="candidate windows [s]")
    parser.add_argument("--runs", action="store_true", help="one line per run and window")
    parser.add_argument("--compare", nargs=2, metavar=("OLD", "NEW"), help="two sweep folders, run by run")
    parser.add_argument("--at", nargs="+", type=float, help="times [s]: the fragments of each run then")
    args = parser.parse_args()
    if args.compare:
        return compare(*args.compare)
    if args.at and args.paths:
        return break_up_over_time(args.paths, args.at)
    if not args.quiet or not args.paths:
        parser.error("give --quiet or --at and the run files, or --compare OLD NEW")
    totals = {q: [0, 0, 0, 0, 0.0, 0.0] for q in args.quiet}  # runs, replayable, changed, breaks after, steps, saved
    for path in run_files(args.paths):
        with h5py.File(path, "r") as f:
            run = f["/run"].attrs
            scene = f["/parameters"].attrs["scene"]
            scene = scene.decode() if isinstance(scene, bytes) else scene
            own_quiet = scene_value(scene, "time", "quiet_time")
            max_time = scene_value(scene, "time", "max_time")
            eps_c = scene_value(scene, "material", "breaking_strain")
            observed = f["/observables/max_intact_strain"]
            times, strains = observed["time"][...], observed["value"][...]
            breaks = f["/breaks/time"][...]
            broken = f["/breaks/spring"][...]
            springs = f["/connectivity/springs"][...]
            intact = f["/springs/intact"][...].astype(bool)
            node_mass = f["/particles/shell/mass"][...]
            end, steps = float(run["end_time"]), int(run["steps"])
        final = fragment_masses(springs, intact, node_mass)
        for q in args.quiet:
            t = totals[q]
            t[0] += 1
            if q > own_quiet:
                continue
            stop = replay(times, strains, breaks, q, max_time, eps_c)
            stop = end if stop is None else stop
            after = int(np.count_nonzero(breaks > stop))
            changed = False
            if after:
                then = intact.copy()
                then[broken[breaks > stop]] = True
                earlier = fragment_masses(springs, then, node_mass)
                changed = earlier.shape != final.shape or not np.all(earlier == final)
            t[1] += 1
            t[2] += changed
            t[3] += after
            t[4] += steps
            t[5] += steps * (end - stop) / end
            if args.runs:
                print(f"{path.name}: q {q * 1e3:g} ms: stop {stop * 1e3:.2f} of {end * 1e3:.2f} ms, "
                      f"steps saved {(end - stop) / end:.2f}, breaks after {after}, "
                      f"fragment masses {'DIFFERENT' if changed else 'the same'}")
    print("quiet [ms] | runs replayed | runs whose fragment masses would differ | breaks after the stop | steps saved")
    for q, (runs, replayed, changed, after, steps, saved) in totals.items():
        share = saved / steps if steps else 0.0
        print(f"{q * 1e3:g} | {replayed}/{runs} | {changed} | {after} | {share:.2f}")


if __name__ == "__main__":
    sys.exit(main())
