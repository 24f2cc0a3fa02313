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
  openmpi-bin libopenmpi-dev   # sweep --mpi
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup: need root or sudo to install ${missing[*]}" >&2; exit 1; }
    sudo="sudo"
  fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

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
