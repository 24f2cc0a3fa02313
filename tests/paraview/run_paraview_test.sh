#!/usr/bin/env bash
# ctest ParaView.OpensTheRunFileAndRendersTheCrackMap: simulate impact-small, open its XDMF
# headless with Debian's pvpython (under xvfb-run: Debian's ParaView renders through X), check
# the arrays and render the crack map to OUT_DIR/crack-map.png.
#   tests/paraview/run_paraview_test.sh SHELLFRAG_EXE SOURCE_DIR OUT_DIR
# Exit 77 (ctest: skipped) with a message when pvpython or xvfb-run is missing.
set -euo pipefail
exe=$1 source=$2 out=$3
for tool in pvpython xvfb-run; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIPPED: $tool is missing (scripts/test.sh installs paraview, python3-paraview and xvfb)"
    exit 77
  fi
done
rm -rf "$out" && mkdir -p "$out"
# 650 J: above E_c (about 570 J), with pieces large enough for the map to show its cracks.
"$exe" simulate "$source/data/scenes/impact-small.toml" --set load.energy=650 -o "$out/run.h5" >/dev/null
# Xvfb sometimes refuses the first client while it starts ("bad X server connection"): one
# more try then, never more.
for attempt in 1 2; do
  status=0
  xvfb-run -a -s "-screen 0 1024x768x24" pvpython "$source/tests/paraview/crack_map.py" \
    "$out/run.xdmf" "$out/run.h5" "$out/crack-map.png" >"$out/pvpython.log" 2>&1 || status=$?
  grep -q "bad X server connection" "$out/pvpython.log" && [ "$attempt" = 1 ] || break
done
grep -v '^\s*[0-9]* *0x' "$out/pvpython.log" | grep -v '^\s*$' | head -40  # ParaView's stack traces trimmed
exit "$status"
