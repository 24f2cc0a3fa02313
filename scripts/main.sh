#!/usr/bin/env bash
# Sets everything up and runs the main job on the bundled data. Until the scan, simulate, fit
# and report stages exist, that is the longest real chain there is: the bundled (synthetic)
# fragment-mass list is read, converted to the HDF5 sample format and described.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
out=out/demo
mkdir -p "$out"
build/shellfrag convert data/samples/synthetic-impact-px.txt -o "$out/synthetic-impact-px.h5" \
  --provenance stage=main-job
build/shellfrag info "$out/synthetic-impact-px.h5"
