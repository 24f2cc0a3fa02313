#!/usr/bin/env bash
# Installs the Debian packages shellfrag needs (only the missing ones), then configures and
# builds into build/ (Release). Idempotent: a second run installs nothing and rebuilds only
# what changed.
#   scripts/setup.sh [--sanitize]   --sanitize builds build-asan/ with ASan + UBSan instead.
#   SHELLFRAG_WERROR=ON scripts/setup.sh   turns warnings into errors (scripts/test.sh does).
set -euo pipefail
cd "$(dirname "$0")/.."

# Exactly what the build needs. OpenCV: only the three modules imaging/ uses (core, imgproc,
# imgcodecs); libopencv-dev would pull in ~210 packages (dnn, viz, contrib, ...).
packages=(
  g++ cmake make pkg-config git
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
  libcgal-dev libeigen3-dev
  libhdf5-dev libgsl-dev
  libcli11-dev libtomlplusplus-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox                  # every plot (report/ runs gnuplot's SVG terminal)
  chromium                     # the report's browser test renders report.html headless (tests only)
  openmpi-bin libopenmpi-dev   # sweep --mpi
)

source scripts/lib/install_missing.sh
install_missing "${packages[@]}"

build_dir=build
cmake_args=(-DCMAKE_BUILD_TYPE=Release -DSHELLFRAG_WERROR="${SHELLFRAG_WERROR:-OFF}")
if [ "${1:-}" = "--sanitize" ]; then
  build_dir=build-asan
  cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHELLFRAG_SANITIZE=ON -DSHELLFRAG_BUILD_BENCH=OFF
              -DSHELLFRAG_WERROR="${SHELLFRAG_WERROR:-OFF}")
fi
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B "$build_dir" "${cmake_args[@]}" >/dev/null
cmake --build "$build_dir" -j "$jobs"
