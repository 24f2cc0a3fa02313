#!/usr/bin/env bash
# ctest ParaView.OpensTheRunFileAndRendersTheCrackMap: simulate impact-small, open its XDMF
# headless with Debian's pvpython (under its own Xvfb: Debian's ParaView renders through X),
# check the arrays and render the crack map to OUT_DIR/crack-map.png.
#   tests/paraview/run_paraview_test.sh SHELLFRAG_EXE SOURCE_DIR OUT_DIR
# Exit 77 (ctest: skipped) with a message when pvpython or Xvfb is missing.
set -euo pipefail
exe=$1 source=$2 out=$3
for tool in pvpython Xvfb; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIPPED: $tool is missing (scripts/test.sh installs paraview, python3-paraview and xvfb)"
    exit 77
  fi
done
rm -rf "$out" && mkdir -p "$out"
# 650 J: above E_c (about 570 J), with pieces large enough for the map to show its cracks.
"$exe" simulate "$source/data/scenes/impact-small.toml" --set load.energy=650 -o "$out/run.h5" >/dev/null

# Our own X server, not xvfb-run -a: that guesses a free display from the lock files, and a
# server still shutting down (or a stale one from another job) holds the display's socket
# without its lock, so pvpython met the wrong server ("bad X server connection", half the
# runs). With -displayfd, Xvfb itself finds a display it can listen on and writes its number
# once it accepts clients. -noreset: pvpython opens the display more than once, and a server
# resetting after its last client left refused the next connection. No -auth: a server
# without one admits local clients only.
Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp -noreset 3>"$out/display" 2>"$out/xvfb.log" &
xvfb_pid=$!
trap 'kill "$xvfb_pid" 2>/dev/null; wait "$xvfb_pid" 2>/dev/null || true' EXIT
for _ in $(seq 100); do
  [ -s "$out/display" ] && break
  kill -0 "$xvfb_pid" 2>/dev/null || { echo "Xvfb did not start:"; cat "$out/xvfb.log"; exit 1; }
  sleep 0.1
done
[ -s "$out/display" ] || { echo "Xvfb gave no display in 10 s:"; cat "$out/xvfb.log"; exit 1; }
display=:$(head -n1 "$out/display")

status=0
DISPLAY=$display pvpython "$source/tests/paraview/crack_map.py" \
  "$out/run.xdmf" "$out/run.h5" "$out/crack-map.png" >"$out/pvpython.log" 2>&1 || status=$?
grep -v '^\s*[0-9]* *0x' "$out/pvpython.log" | grep -v '^\s*$' | head -40  # ParaView's stack traces trimmed
exit "$status"
