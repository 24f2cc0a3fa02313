#!/usr/bin/env bash
# Sets everything up and runs every test: the Release build (build/), then the same suite
# built with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/), then 60 s of each
# libFuzzer harness of the input readers (build-fuzz/, Clang; scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)

# CI holds the build to warning-free: any warning fails it.
export SHELLFRAG_WERROR=ON
scripts/setup.sh
echo "== tests: Release build (build/)"
ctest --test-dir build --output-on-failure -j "$jobs"

scripts/setup.sh --sanitize
echo "== tests: AddressSanitizer + UndefinedBehaviorSanitizer build (build-asan/)"
ctest --test-dir build-asan --output-on-failure -j "$jobs"  # options built in: cmake/sanitizer_defaults.cpp

echo "== fuzzing: each input reader for 60 s on its committed corpus (build-fuzz/)"
scripts/fuzz.sh --seconds 60 --seed 1
