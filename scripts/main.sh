#!/usr/bin/env bash
# The main job: sets everything up (scripts/setup.sh), scans the bundled sample scans
# (data/scans: SYNTHETIC pages rendered from simulated eggs, see data/scans/README.md), matches
# them (shellfrag match: the E0 of the paper's impact scene, N = 21000 nodes, at which the
# model's shells are most like the scans', with its interval; other seeds than the scans'
# eggs), simulates the scene at the matched E0 and at 1.5 times it (the rescaled plot), fits
# all and writes the report with the match. Prints the report's path and a short summary. Results go to
# out/main/; a second run rebuilds nothing, reruns no simulation of the match and rewrites the
# same results.
set -euo pipefail
cd "$(dirname "$0")/.."
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.3f", b - a }'; }

t=$(now)
scripts/setup.sh
t_setup=$(elapsed "$t")
exe=build/shellfrag
out=out/main
mkdir -p "$out"

echo "== scan data/scans (synthetic sample scans)"
t=$(now)
# --no-fill-holes: the truth (and a shell piece's mass) excludes enclosed holes (render_scan.hpp).
"$exe" scan data/scans --no-fill-holes --dust 20 --loading impact --eggs 3 -o "$out/experiment.h5" --csv "$out/fragments.csv" --overlay "$out/overlays"
t_scan=$(elapsed "$t")

stages=(--stage "setup and build=$t_setup" --stage "scan=$t_scan")
echo "== match the scans: the load E0 of data/scenes/impact-paper.toml whose shells are most like them"
t=$(now)
# 5 loads from 0.9 to 2.4 kJ (E_c = 1251 J), 2 seeds each, one refinement about the best: 14
# runs of N = 21000.
"$exe" match "$out/experiment.h5" data/scenes/impact-paper.toml -o "$out/match" --range 900:2400 --points 5 \
  --refine 1 --seeds 2
stages+=(--stage "match (command, 14 runs)=$(elapsed "$t")")
# The matched simulations: the scene at the matched E0 (the scene's own seed, not one of the
# match's or the eggs'), and 1.5 times deeper in the fragmented phase for the rescaled plot.
matched=$(/usr/bin/python3 -c 'import json, sys; print(round(json.load(open(sys.argv[1]))["matched"]["value"]))' \
  "$out/match/match.json")
models=()
for energy in "$matched" $((matched * 3 / 2)); do
  echo "== simulate data/scenes/impact-paper.toml at E0 = $energy J"
  t=$(now)
  "$exe" simulate data/scenes/impact-paper.toml -o "$out/impact-${energy}J.h5" --set load.energy=$energy --threads 2
  stages+=(--stage "simulate impact-${energy}J (command)=$(elapsed "$t")")
  models+=(--model "$out/impact-${energy}J.h5")
done

echo "== report"
"$exe" report --experiment "$out/experiment.h5" "${models[@]}" --match "$out/match/match.json" \
  --overlays "$out/overlays" -o "$out/report" \
  --title "Egg shells under impact: synthetic scans against the DEM model" "${stages[@]}"
echo "== report: $out/report/report.html (numbers: $out/report/report.json)"
