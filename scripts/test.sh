#!/usr/bin/env bash
# Sets everything up and runs every test: the Release build (build/: the C++ suite, the Python
# module's pytest files, ParaView opening a run), then the same C++ suite built with
# AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/), then 60 s of each libFuzzer
# harness of the input readers (build-fuzz/, Clang; scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)

# CI holds the build to warning-free: any warning fails it.
export SHELLFRAG_WERROR=ON
# What only the tests use: pytest and matplotlib (the Python module's tests and example),
# ParaView's pvpython with Xvfb (the ParaView test renders headless through X).
source scripts/lib/install_missing.sh
install_missing python3-pytest python3-matplotlib python3-h5py paraview python3-paraview xvfb xauth
scripts/setup.sh
echo "== tests: Release build (build/)"
ctest --test-dir build --output-on-failure -j "$jobs"

scripts/setup.sh --sanitize
echo "== tests: AddressSanitizer + UndefinedBehaviorSanitizer build (build-asan/)"
ctest --test-dir build-asan --output-on-failure -j "$jobs"  # options built in: cmake/sanitizer_defaults.cpp

echo "== fuzzing: each input reader for 60 s on its committed corpus (build-fuzz/)"
scripts/fuzz.sh --seconds 60 --seed 1
