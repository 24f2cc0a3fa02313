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
import tomllib
from types import SimpleNamespace

import h5py
import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components


def run_files(paths):
    for p in map(pathlib.Path, paths):
        yield from sorted(p.glob("*.h5")) if p.is_dir() else [p]


def text(value):
    return value.decode() if isinstance(value, bytes) else value


def read_run(path):
    """What the replays need of one run file, with its resolved scene (TOML) as a dict."""
    with h5py.File(path, "r") as f:
        run = f["/run"].attrs
        strain = f["/observables/max_intact_strain"]
        return SimpleNamespace(
            name=path.name,
            scene=tomllib.loads(text(f["/parameters"].attrs["scene"])),
            end=float(run["end_time"]),
            steps=int(run["steps"]),
            stop_reason=text(run["stop_reason"]),
            strain_time=strain["time"][...],
            strain=strain["value"][...],
            break_time=f["/breaks/time"][...],
            broken=f["/breaks/spring"][...],
            springs=f["/connectivity/springs"][...],
            intact=f["/springs/intact"][...].astype(bool),
            node_mass=f["/particles/shell/mass"][...],
        )


def fragment_masses(springs, intact, node_mass):
    """Sorted masses of the connected pieces of the intact springs."""
    n = len(node_mass)
    edges = springs[intact]
    graph = coo_matrix((np.ones(len(edges)), (edges[:, 0], edges[:, 1])), shape=(n, n))
    _, label = connected_components(graph, directed=False)
    return np.sort(np.bincount(label, weights=node_mass))


def masses_at(run, t):
    """The run's fragment masses at time t: its final springs with the breaks after t put back."""
    then = run.intact.copy()
    then[run.broken[run.break_time > t]] = True
    return fragment_masses(run.springs, then, run.node_mass)


def strains_settled(first, second, now, quiet, max_time, eps_c):
    """sim::strains_settled on the halves' largest strains."""
    rise = second - first
    if rise <= 0.0:
        return True
    halves_left = max(0.0, max_time - now) / (0.5 * quiet)
    return second + rise * halves_left < eps_c


def replay(run, quiet):
    """The first observed time at which the final-state rule with window quiet stops, or None."""
    times, strains, breaks = run.strain_time, run.strain, run.break_time  # breaks in time order
    max_time, eps_c = run.scene["time"]["max_time"], run.scene["material"]["breaking_strain"]
    for now in times:
        seen = np.searchsorted(breaks, now, side="right")
        last = breaks[seen - 1] if seen else 0.0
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
        run = read_run(path)
        at = [masses_at(run, t) for t in times]
        largest = [m[-1] / m.sum() for m in at]
        per_load.setdefault(path.name.split("_seed")[0], []).append(largest)
        cells = " ".join(f"{t * 1e3:g} ms: {m[-1] / m.sum():.3f} ({len(m)})" for t, m in zip(times, at))
        print(f"{path.name} ({run.stop_reason} at {run.end * 1e3:.1f} ms): Mmax/Mtot (fragments) at {cells}")
    for load, rows in per_load.items():
        means = np.mean(rows, axis=0)
        print(f"{load}, {len(rows)} runs: <Mmax/Mtot> at " +
              " ".join(f"{t * 1e3:g} ms: {m:.3f}" for t, m in zip(times, means)))


def shorter_windows(paths, windows, per_run):
    """For each window: the runs replayed, those whose masses would differ, the breaks after the
    earlier stops and the share of the steps saved; with per_run a line per run and window."""
    totals = {q: [0, 0, 0, 0, 0.0, 0.0] for q in windows}  # runs, replayed, changed, breaks after, steps, saved
    for path in run_files(paths):
        run = read_run(path)
        final = fragment_masses(run.springs, run.intact, run.node_mass)
        for q in windows:
            t = totals[q]
            t[0] += 1
            if q > run.scene["time"]["quiet_time"]:
                continue
            stop = replay(run, q)
            stop = run.end if stop is None else stop
            after = int(np.count_nonzero(run.break_time > stop))
            earlier = masses_at(run, stop) if after else final
            changed = earlier.shape != final.shape or not np.all(earlier == final)
            t[1] += 1
            t[2] += changed
            t[3] += after
            t[4] += run.steps
            t[5] += run.steps * (run.end - stop) / run.end
            if per_run:
                print(f"{run.name}: q {q * 1e3:g} ms: stop {stop * 1e3:.2f} of {run.end * 1e3:.2f} ms, "
                      f"steps saved {(run.end - stop) / run.end:.2f}, breaks after {after}, "
                      f"fragment masses {'DIFFERENT' if changed else 'the same'}")
    print("quiet [ms] | runs replayed | runs whose fragment masses would differ | breaks after the stop | steps saved")
    for q, (runs, replayed, changed, after, steps, saved) in totals.items():
        share = saved / steps if steps else 0.0
        print(f"{q * 1e3:g} | {replayed}/{runs} | {changed} | {after} | {share:.2f}")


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
    return shorter_windows(args.paths, args.quiet, args.runs)

if __name__ == "__main__":
    sys.exit(main())
