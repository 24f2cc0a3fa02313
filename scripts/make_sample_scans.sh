#!/usr/bin/env bash
# Regenerates data/scans/: synthetic sample scans of three simulated eggs, made with
# `shellfrag render-scan` (SYNTHETIC: no real egg was broken; each PNG says so in its tEXt
# Comment chunk, which scan records and the report shows). Each egg is one run of the small
# impact scene (N = 2000 nodes, E0 = 800 J, above the crossover near 550 J of this mesh size)
# with its own seed, laid flat at a 45 mm shell, scanned at 200 dpi (a standard scanner
# setting; 600 dpi would make each file about 9 times larger: the noise does not compress)
# with light scanner noise. The runs are kept in out/sample-scan-runs/ (ignored by git); the
# truth stores each run's command, resolved scene and SHA-256, so they can be remade.
# Deterministic: the same build gives the same files. Needs build/shellfrag (scripts/setup.sh).
# Run it from a committed tree (the files record `written_by`, with -dirty otherwise).
#   scripts/make_sample_scans.sh [OUT_DIR]   (default data/scans)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-data/scans}
exe=build/shellfrag
runs=out/sample-scan-runs
mkdir -p "$out" "$runs"
for egg in 1 2 3; do
  "$exe" simulate data/scenes/impact-small.toml -o "$runs/egg-$egg.h5" --seed $((10 + egg)) \
    --set load.energy=800 >/dev/null
  "$exe" render-scan "$runs/egg-$egg.h5" -o "$out/egg-$egg.png" --dpi 200 --shell-diameter-mm 45 \
    --page fit --margin-mm 5 --gap-mm 1 --dust 20 \
    --noise 1 --blur 0.6 --illumination 0.03 --dust-specks 30 --seed "$egg" --compression 9
done
