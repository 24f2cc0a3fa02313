#!/usr/bin/env bash
# The main job: sets everything up (scripts/setup.sh), scans the bundled sample scans
# (data/scans: SYNTHETIC pages rendered from simulated eggs, see data/scans/README.md), runs
# matched simulations (the paper's impact scene, N = 21000 nodes, at the scans' load E0 = 1800 J,
# just above the critical energy, and at 2700 J for the rescaled plot; other seeds than the
# scans' eggs), fits both, and writes the report. Prints the report's path and a short summary. Results go to out/main/; a second run
# rebuilds nothing and rewrites the same results.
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
"$exe" scan data/scans --no-fill-holes --dust 20 -o "$out/experiment.h5" --csv "$out/fragments.csv" --overlay "$out/overlays"
t_scan=$(elapsed "$t")

models=()
stages=(--stage "setup and build=$t_setup" --stage "scan=$t_scan")
for energy in 1800 2700; do
  echo "== simulate data/scenes/impact-paper.toml at E0 = $energy J"
  t=$(now)
  "$exe" simulate data/scenes/impact-paper.toml -o "$out/impact-${energy}J.h5" --set load.energy=$energy --threads 2
  stages+=(--stage "simulate impact-${energy}J (command)=$(elapsed "$t")")
  models+=(--model "$out/impact-${energy}J.h5")
done

echo "== report"
"$exe" report --experiment "$out/experiment.h5" "${models[@]}" --overlays "$out/overlays" -o "$out/report" \
  --title "Egg shells under impact: synthetic scans against the DEM model" "${stages[@]}"
echo "== report: $out/report/report.html (numbers: $out/report/report.json)"
