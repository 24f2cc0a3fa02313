#!/usr/bin/env bash
# Sets everything up and runs the main job on the bundled data: the bundled (synthetic)
# fragment-mass list stands in for an experiment (no scans are bundled yet), the two small
# scenes are simulated, and `fit` puts the estimators of tau, the moments and the
# experiment-versus-model tests side by side. Results go to out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
out=out/demo
mkdir -p "$out"
build/shellfrag convert data/samples/synthetic-impact-px.txt -o "$out/synthetic-impact-px.h5" \
  --provenance stage=main-job
for scene in impact-small pressure-small; do
  echo "== simulate data/scenes/$scene.toml"
  build/shellfrag simulate "data/scenes/$scene.toml" -o "$out/$scene.h5"
done
echo "== fit"
build/shellfrag fit "$out/synthetic-impact-px.h5" "$out/impact-small.h5" "$out/pressure-small.h5" \
  --json >"$out/fit.json.tmp" && mv "$out/fit.json.tmp" "$out/fit.json"
build/shellfrag fit "$out/synthetic-impact-px.h5" "$out/impact-small.h5" "$out/pressure-small.h5"
echo "== wrote $out/: synthetic-impact-px.h5, impact-small.h5, pressure-small.h5 (+ .xdmf), fit.json"
