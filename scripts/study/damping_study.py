#!/usr/bin/env python3
"""The damping study: which damping law and strength gives the paper's phase diagram.

For every (law, damping ratio, loading, N) of a study file it runs a coarse log sweep of the
load, locates the drop of <Mmax/Mtot>, adds a fine linear grid (about 4% steps) around it in
the same folder (sweep resumes: no run is done twice), runs `shellfrag criticality` and
writes one row per case: transition kind, largest step of <Mmax/Mtot> between neighbours
within 10% of each other, critical point, alpha, beta, gamma, delta, tau (collapse and ML),
the mean wall time per run and how many runs hit max_time.

  scripts/study/damping_study.py data/study/damping-n2000.toml [--runs out/study] [--jobs 2]
  scripts/study/damping_study.py data/study/damping-n2000.toml --reanalyse   (criticality again
      on the run folders already there, e.g. after a change of criticality; no sweep)

The study file (TOML) lists cases:
  [defaults] nodes, seeds, impact = [lo, hi], pressure = [lo, hi], coarse_points
  [[case]] law = "node" | "spring", ratio = zeta (or gamma = kg/s), loading = "impact" | "pressure",
           optional set = "KEY=VALUE; ..." (more scene keys), label = "..." (in the case's name),
           nodes, seeds, range = [lo, hi], coarse_points (override the defaults),
           fine = false (no fine stage: the coarse grid is already fine)
Results go to data/study/results/<study name>.csv and .md (the run files stay in --runs).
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
SHELLFRAG = os.path.join(ROOT, "build", "shellfrag")
SCENES = {"impact": os.path.join(ROOT, "data", "study", "impact.toml"),
          "pressure": os.path.join(ROOT, "data", "study", "pressure.toml")}
PARAMETER = {"impact": "energy", "pressure": "pressure"}


def case_tag(case, nodes):
    strength = f"ratio{case['ratio']:g}" if "ratio" in case else f"gamma{case['gamma']:g}"
    label = f"-{case['label']}" if "label" in case else ""
    return f"{case['loading']}-{case['law']}-{strength}{label}-n{nodes}"


def sweep_spec(case, nodes, seeds, first_seed, lo, hi, points, refine=None):
    damping = (f"damping.ratio={case['ratio']!r}" if "ratio" in case else f"damping.gamma={case['gamma']!r}")
    extra = case.get("set", "")
    lines = [
        "[scene]",
        f'file = "{SCENES[case["loading"]]}"',
        f'set = "mesh.nodes={nodes}; damping.kind={case["law"]}; {damping}{"; " + extra if extra else ""}"',
        "[control]",
        f'parameter = "{PARAMETER[case["loading"]]}"',
        'spacing = "log"',
        f"min = {lo!r}",
        f"max = {hi!r}",
        f"points = {points}",
    ]
    if refine:
        lines += ["[refine]", f"center = {refine[0]!r}", f"half_width = {refine[1]!r}", f"points = {refine[2]}"]
    lines += ["[seeds]", f"count = {seeds}", f"first = {first_seed}", "[run]", "threads = 1"]
    return "\n".join(lines) + "\n"


def run(cmd, log):
    with open(log, "a") as f:
        f.write("$ " + " ".join(cmd) + "\n")
        f.flush()
        subprocess.run(cmd, check=True, stdout=f, stderr=subprocess.STDOUT)


def crossing(controls):
    """The two neighbouring control values where <Mmax/Mtot> falls through 0.5 (else the largest drop)."""
    xs = [c["control"] for c in controls]
    ys = [c["largest_fraction"]["mean"] for c in controls]
    best = max(range(len(xs) - 1), key=lambda k: ys[k] - ys[k + 1])
    for k in range(len(xs) - 1):
        if ys[k] >= 0.5 > ys[k + 1]:
            best = k
            break
    return xs[best], xs[best + 1]


def means_from_index(folder):
    """<Mmax/Mtot> per control value from sweep.json (the same shape as criticality's controls)."""
    with open(os.path.join(folder, "sweep.json")) as f:
        tasks = json.load(f)["tasks"]
    by = {}
    for t in tasks:
        if t["status"] == "done":
            by.setdefault(t["control"], []).append(t["largest_fraction"])
    return [{"control": x, "largest_fraction": {"mean": sum(v) / len(v)}} for x, v in sorted(by.items())]


def realization_step(folder, max_step=0.1):
    """Mean over seeds of each realization's largest drop of Mmax/Mtot between two of its
    control values at most max_step apart: ~1 when every realization jumps (abrupt), small
    when each one degrades gradually, whatever the seed-to-seed spread of the jump. The same
    number as criticality's transition.realization_drop (used where criticality has no fit)."""
    with open(os.path.join(folder, "sweep.json")) as f:
        tasks = json.load(f)["tasks"]
    by_seed = {}
    for t in tasks:
        if t["status"] == "done":
            by_seed.setdefault(t["seed"], []).append((t["control"], t["largest_fraction"]))
    drops = []
    for points in by_seed.values():
        points.sort()
        best = None
        for a in range(len(points)):
            for b in range(a + 1, len(points)):
                (x0, y0), (x1, y1) = points[a], points[b]
                if (x1 - x0) > max_step * 0.5 * (x0 + x1):
                    break
                best = y0 - y1 if best is None else max(best, y0 - y1)
        if best is not None:
            drops.append(best)
    return round(sum(drops) / len(drops), 3) if drops else None


def largest_fine_step(controls, max_step=0.1):
    """Largest drop of <Mmax/Mtot> between neighbours at most max_step apart (relative)."""
    best = (0.0, None, None)
    for a, b in zip(controls, controls[1:]):
        x0, x1 = a["control"], b["control"]
        if (x1 - x0) / (0.5 * (x0 + x1)) <= max_step:
            d = a["largest_fraction"]["mean"] - b["largest_fraction"]["mean"]
            if d > best[0]:
                best = (d, x0, x1)
    return best


def transition_width(controls, high=0.8, low=0.2):
    """(X where <Mmax/Mtot> last exceeds `high` .. first falls below `low`) / its midpoint:
    the relative width of the drop, linear interpolation on the mean curve (~0 abrupt)."""
    xs = [c["control"] for c in controls]
    ys = [c["largest_fraction"]["mean"] for c in controls]

    def cross(level):
        for k in range(len(xs) - 1):
            if ys[k] >= level > ys[k + 1]:
                return xs[k] + (ys[k] - level) / (ys[k] - ys[k + 1]) * (xs[k + 1] - xs[k])
        return None

    a, b = cross(high), cross(low)
    if a is None or b is None:
        return None
    return round((b - a) / (0.5 * (a + b)), 4)


def fmt(v, err=None, digits=3):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    s = f"{v:.{digits}g}"
    if err is not None and not (isinstance(err, float) and math.isnan(err)):
        s += f" +- {err:.2g}"
    return s


def run_case(case, d, runs, jobs, log, reanalyse=False):
    nodes = case.get("nodes", d["nodes"])
    seeds = case.get("seeds", d["seeds"])
    lo, hi = case.get("range", d[case["loading"]])
    tag = case_tag(case, nodes)
    folder = os.path.join(runs, tag)
    os.makedirs(folder, exist_ok=True)
    spec = os.path.join(folder, "sweep.toml")
    start = time.time()
    points = case.get("coarse_points", d["coarse_points"])
    if reanalyse:  # criticality again on the runs already there: no sweep
        return analyse(case, d, folder, nodes, seeds, tag, log, start)
    # Stage 1: coarse log grid.
    with open(spec, "w") as f:
        f.write(sweep_spec(case, nodes, seeds, 1, lo, hi, points))
    run([SHELLFRAG, "sweep", spec, "-o", folder, "--jobs", str(jobs)], log)
    coarse = means_from_index(folder)
    if coarse[-1]["largest_fraction"]["mean"] >= 0.5:  # not broken up in range: extend once
        hi *= 4
        with open(spec, "w") as f:
            f.write(sweep_spec(case, nodes, seeds, 1, lo, hi, points + 5))
        run([SHELLFRAG, "sweep", spec, "-o", folder, "--jobs", str(jobs)], log)
        coarse = means_from_index(folder)
    x0, x1 = crossing(coarse)
    if not case.get("fine", True):  # a case whose coarse grid is already the fine one
        x0, x1 = None, None
    # Stage 2: about 4% steps from 0.8 x0 to 1.25 x1.
    if x0 is not None:
        center, half = 0.5 * (0.8 * x0 + 1.25 * x1), 0.5 * (1.25 * x1 - 0.8 * x0)
        fine = max(5, int(round(2 * half / (0.04 * center))) + 1)
        with open(spec, "w") as f:
            f.write(sweep_spec(case, nodes, seeds, 1, lo, hi, points, (center, half, fine)))
        run([SHELLFRAG, "sweep", spec, "-o", folder, "--jobs", str(jobs)], log)
    return analyse(case, d, folder, nodes, seeds, tag, log, start)


def analyse(case, d, folder, nodes, seeds, tag, log, start):
    """criticality on the case's folder, and the table row from it."""
    try:
        run([SHELLFRAG, "criticality", folder, "--no-plots", "--bootstrap", str(d.get("bootstrap", 100))], log)
        with open(os.path.join(folder, "criticality.json")) as f:
            c = json.load(f)
    except subprocess.CalledProcessError:  # no critical point to fit: the row says so
        c = None
    wall = time.time() - start
    if c is None:
        controls = means_from_index(folder)
        step, s0, s1 = largest_fine_step(controls)
        return {"case": tag, "loading": case["loading"], "law": case["law"], "ratio": case.get("ratio", ""),
                "gamma": case.get("gamma", ""), "nodes": nodes, "seeds": seeds, "runs": "",
                "transition": "no fit (see the log)", "largest_step": round(step, 3), "step_from": s0,
                "step_to": s1, "width_80_20": transition_width(controls),
                "realization_step": realization_step(folder), "study_wall_s": round(wall, 1)}
    with open(os.path.join(folder, "sweep.json")) as f:
        tasks = json.load(f)["tasks"]
    stops = {}
    for t in tasks:
        stops[t.get("stop_reason", "")] = stops.get(t.get("stop_reason", ""), 0) + 1
    step, s0, s1 = largest_fine_step(c["controls"])
    e = c["exponents"]
    col = c["collapse"]
    mle = c["tau_mle"]
    run_walls = [t.get("wall_time_s", t.get("wall_s", 0.0)) for t in tasks]
    row = {
        "case": tag, "loading": case["loading"], "law": case["law"],
        "ratio": case.get("ratio", ""), "gamma": case.get("gamma", ""), "nodes": nodes, "seeds": seeds,
        "runs": len(tasks), "transition": c["transition"]["kind"],
        "largest_step": round(step, 3), "step_from": s0, "step_to": s1,
        "width_80_20": transition_width(c["controls"]),
        "realization_step": round(c["transition"]["realization_drop"]["mean"], 3)
        if c["transition"].get("realization_drop", {}).get("seeds", 0) else realization_step(folder),
        "Xc": c["critical"]["value"], "Xc_err": c["critical"]["error"],
        "alpha": e["alpha"]["value"], "alpha_err": e["alpha"]["error"],
        "beta": e["beta"]["value"], "beta_err": e["beta"]["error"],
        "gamma_exp": e["gamma"]["value"], "gamma_exp_err": e["gamma"]["error"],
        "delta": col["delta"], "delta_err": col["delta_error"],
        "tau_collapse": col["tau"], "tau_collapse_err": col["tau_error"],
        "tau_mle": mle.get("tau"), "tau_mle_err": mle.get("tau_err"),
        "max_time_stops": stops.get("max_time", 0),
        "mean_run_wall_s": round(sum(run_walls) / max(1, len(run_walls)), 3) if run_walls else "",
        "study_wall_s": round(wall, 1),
    }
    return row


def write_markdown(table, rows):
    """The table as Markdown beside the CSV (data/study/results/NAME.md)."""
    with open(table + ".md.tmp", "w") as f:
        f.write("| case | transition | largest step (within 10%) | width 0.8-0.2 | step per realization | X_c | alpha | beta | gamma | delta | tau (collapse) | tau (ML) | max_time stops | s/run |\n")
        f.write("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            def num(k):
                v = r.get(k)
                return None if v in (None, "", "None") else float(v)
            f.write(f"| {r['case']} | {r['transition']} | {r['largest_step']} ({fmt(num('step_from'))}..{fmt(num('step_to'))}) "
                    f"| {r.get('width_80_20', '')} | {r.get('realization_step', '')} | {fmt(num('Xc'), num('Xc_err'), 4)} | {fmt(num('alpha'), num('alpha_err'))} "
                    f"| {fmt(num('beta'), num('beta_err'))} | {fmt(num('gamma_exp'), num('gamma_exp_err'))} "
                    f"| {fmt(num('delta'), num('delta_err'))} | {fmt(num('tau_collapse'), num('tau_collapse_err'))} "
                    f"| {fmt(num('tau_mle'), num('tau_mle_err'))} | {r.get('max_time_stops', '')}/{r.get('runs', '')} | {r.get('mean_run_wall_s', '')} |\n")
    os.replace(table + ".md.tmp", os.path.splitext(table)[0] + ".md")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study")
    ap.add_argument("--runs", default=os.path.join(ROOT, "out", "study"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--only", default="", help="run only cases whose tag contains this text")
    ap.add_argument("--table-only", action="store_true", help="rewrite the Markdown table from the CSV, run nothing")
    ap.add_argument("--reanalyse", action="store_true",
                    help="rerun criticality on the cases' existing run folders (no sweep) and rewrite their rows")
    args = ap.parse_args()
    with open(args.study, "rb") as f:
        study = tomllib.load(f)
    d = study["defaults"]
    name = os.path.splitext(os.path.basename(args.study))[0]
    results = os.path.join(ROOT, "data", "study", "results")
    os.makedirs(results, exist_ok=True)
    os.makedirs(args.runs, exist_ok=True)
    log = os.path.join(args.runs, name + ".log")
    table = os.path.join(results, name + ".csv")
    rows = []
    if os.path.exists(table):  # resume: keep rows of cases not rerun
        with open(table) as f:
            rows = list(csv.DictReader(f))
    if args.table_only:
        write_markdown(table, rows)
        return 0
    for case in study["case"]:
        tag = case_tag(case, case.get("nodes", d["nodes"]))
        if args.only and args.only not in tag:
            continue
        if args.reanalyse and not os.path.isdir(os.path.join(args.runs, tag)):
            continue
        row = run_case(case, d, args.runs, args.jobs, log, args.reanalyse)
        if args.reanalyse:  # keep what the sweep cost
            old = next((r for r in rows if r["case"] == tag), {})
            row["study_wall_s"] = old.get("study_wall_s", row["study_wall_s"])
        rows = [r if r["case"] != tag else row for r in rows] if any(r["case"] == tag for r in rows) else rows + [row]
        g = row.get
        print(f"{tag}: {g('transition')}, step {g('largest_step')}, width {g('width_80_20')}, "
              f"per-realization step {g('realization_step')}, Xc {fmt(g('Xc'), g('Xc_err'))}, "
              f"alpha {fmt(g('alpha'), g('alpha_err'))}, beta {fmt(g('beta'), g('beta_err'))}, "
              f"gamma {fmt(g('gamma_exp'), g('gamma_exp_err'))}, tau_mle {fmt(g('tau_mle'), g('tau_mle_err'))}, "
              f"max_time stops {g('max_time_stops')}/{g('runs')}, {g('study_wall_s')} s", flush=True)
        with open(table + ".tmp", "w", newline="") as f:
            fields = list(dict.fromkeys(k for r in rows for k in r))
            w = csv.DictWriter(f, fieldnames=fields, restval="")
            w.writeheader()
            w.writerows(rows)
        os.replace(table + ".tmp", table)
        write_markdown(table, rows)


if __name__ == "__main__":
    sys.exit(main())
