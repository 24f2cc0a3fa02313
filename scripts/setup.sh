#!/usr/bin/env bash
# Installs the Debian packages shellfrag needs (only the missing ones), then configures and
# builds into build/ (Release). Idempotent: a second run installs nothing and rebuilds only
# what changed.
#   scripts/setup.sh [--sanitize]   --sanitize builds build-asan/ with ASan + UBSan instead.
#   SHELLFRAG_WERROR=ON scripts/setup.sh   turns warnings into errors (scripts/test.sh does); unset,
#   the build folder keeps what it was configured with (off in a new one), so that main.sh after
#   test.sh does not rebuild everything for a flag that changes no object.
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
  pybind11-dev python3-dev python3-numpy  # the Python module (python/)
)

source scripts/lib/install_missing.sh
install_missing "${packages[@]}"

build_dir=build
werror=()
[ -n "${SHELLFRAG_WERROR:-}" ] && werror=(-DSHELLFRAG_WERROR="$SHELLFRAG_WERROR")
cmake_args=(-DCMAKE_BUILD_TYPE=Release "${werror[@]}")
if [ "${1:-}" = "--sanitize" ]; then
  build_dir=build-asan
  cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHELLFRAG_SANITIZE=ON -DSHELLFRAG_BUILD_BENCH=OFF -DSHELLFRAG_BUILD_PYTHON=OFF
              "${werror[@]}")
fi
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B "$build_dir" "${cmake_args[@]}" >/dev/null
cmake --build "$build_dir" -j "$jobs"

# `import shellfrag` in Debian's python3: a .pth file that puts build/python on its path (in
# the site folder for local packages as root, else the user's). Rewritten only when it changes.
if [ "$build_dir" = build ]; then
  python=/usr/bin/python3
  if [ "$(id -u)" -eq 0 ]; then
    site=$("$python" -c 'import site; print(site.getsitepackages()[0])')
  else
    site=$("$python" -m site --user-site)
  fi
  line="$(pwd)/build/python"
  if [ "$(cat "$site/shellfrag.pth" 2>/dev/null)" != "$line" ]; then
    mkdir -p "$site" && printf '%s\n' "$line" >"$site/shellfrag.pth"
    echo "setup: $python imports shellfrag from $line ($site/shellfrag.pth)" >&2
  fi
fi
