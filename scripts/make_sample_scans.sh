#!/usr/bin/env bash
# Regenerates data/scans/: synthetic sample scans of three simulated eggs, made with
# `shellfrag render-scan` (SYNTHETIC: no real egg was broken; each PNG says so in its tEXt
# Comment chunk, which scan records and the report shows). Each egg is one run of the paper's
# impact scene (data/scenes/impact-paper.toml: N = 21000 nodes, node damping zeta = 0.3,
# angular springs lambda = 0.1) at E0 = 1400 J, just above its critical energy (E_c = 1251 J
# at N = 21000; <Mmax/Mtot> = 0.13 at 1400 J; at 1350 J egg 3 keeps a piece of 58% of the
# shell, which wraps too far round to be laid flat), with its own seed,
# laid flat at a 45 mm shell and scanned at 400 dpi (one node's cell, 0.30 mm^2, is then about
# 75 px: single-node pieces stay above the 20 px dust cut-off; at 200 dpi they would not) with
# light scanner noise. The runs are kept in out/sample-scan-runs/ (ignored by git); the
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
  "$exe" simulate data/scenes/impact-paper.toml -o "$runs/egg-$egg.h5" --seed $((10 + egg)) \
    --set load.energy=1400 --threads 2 >/dev/null
  "$exe" render-scan "$runs/egg-$egg.h5" -o "$out/egg-$egg.png" --dpi 400 --shell-diameter-mm 45 \
    --page fit --margin-mm 5 --gap-mm 1 --dust 20 \
    --noise 1 --blur 0.6 --illumination 0.03 --dust-specks 30 --seed "$egg" --compression 9
done
