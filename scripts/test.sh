#!/usr/bin/env bash
# Sets everything up and runs every test: the Release build (build/), then the same suite
# built with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)

scripts/setup.sh
echo "== tests: Release build (build/)"
ctest --test-dir build --output-on-failure -j "$jobs"

scripts/setup.sh --sanitize
echo "== tests: AddressSanitizer + UndefinedBehaviorSanitizer build (build-asan/)"
ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs"
