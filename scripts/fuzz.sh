#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/) with Clang, ASan and UBSan into build-fuzz/ and runs
# each one on its committed seed corpus (fuzz/corpus/NAME). New inputs go to a scratch corpus,
# never into the committed one; a crash, leak, timeout or broken invariant fails the script and
# leaves the input in build-fuzz/findings/.
#
#   scripts/fuzz.sh                      every harness for 60 s (what scripts/test.sh runs)
#   scripts/fuzz.sh --seconds 1800 image one harness for 30 minutes
#   scripts/fuzz.sh --runs 1000000 [--seconds 1800]  every harness until 10^6 inputs are done
#                                        (or the seconds, when given, are up)
#   scripts/fuzz.sh --jobs 1 ...         one harness at a time (default: one per core)
#   scripts/fuzz.sh --seed 1 ...         libFuzzer's seed (default 0: a new one each run); the
#                                        test command fixes it, so that its run is repeatable
#   scripts/fuzz.sh --merge NAME...      after a run: add the inputs that gained coverage to
#                                        fuzz/corpus/NAME (minimised; commit them)
#   scripts/fuzz.sh --rerun FILE NAME    runs one saved input through harness NAME
# Harness names: config mass_sample_text mass_sample_hdf5 image.
set -euo pipefail
shopt -s nullglob
cd "$(dirname "$0")/.."

seconds=60
seconds_given=0
seed=0
runs=-1
jobs=$(nproc 2>/dev/null || echo 2)
merge=0
rerun=""
names=()
while (($#)); do
  case "$1" in
    --seconds) seconds="$2"; seconds_given=1; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --merge) merge=1; shift ;;
    --jobs) jobs="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --rerun) rerun="$2"; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
    *) names+=("$1"); shift ;;
  esac
done
((${#names[@]})) || names=(config mass_sample_text mass_sample_hdf5 image)

# What the harnesses need beyond the build's packages: Clang 14 and its libFuzzer runtime.
packages=(clang-14 libclang-rt-14-dev)
source scripts/lib/install_missing.sh
install_missing "${packages[@]}"

CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHELLFRAG_FUZZ=ON -DSHELLFRAG_BUILD_PYTHON=OFF \
  -DSHELLFRAG_BUILD_TESTS=OFF -DSHELLFRAG_BUILD_BENCH=OFF -DSHELLFRAG_WERROR="${SHELLFRAG_WERROR:-OFF}" >/dev/null
cmake --build build-fuzz -j "$(nproc 2>/dev/null || echo 2)" --target fuzzers

# Scratch files of the readers go to memory when it can; the memory a reader may take for one
# input is capped below libFuzzer's own limit (2 GB), so that an input claiming more is refused
# by shellfrag's check (core/memory_budget), which is what is under test.
[ -d /dev/shm ] && [ -w /dev/shm ] && export TMPDIR=/dev/shm
export SHELLFRAG_MEMORY_LIMIT=1G
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp:print_suppressions=0"
# libhdf5 refuses an impossible allocation of its own by a null malloc (as in a normal build).
hdf5_asan="allocator_may_return_null=1:detect_leaks=0"

fuzzer_options() {  # NAME
  local options=(-rss_limit_mb=2048 -timeout=20 -print_final_stats=1 -seed="$seed")
  # libhdf5 crashes, hangs and over-allocates on some corrupt files (fuzz/README.md). The
  # harness reads in-process for coverage, so those inputs end its run: fork mode goes on past
  # them, and each is replayed afterwards through the public reader, which must contain it.
  # libhdf5's own leaks: see fuzz/lsan.supp.
  [ "$1" = mass_sample_hdf5 ] && options=(-rss_limit_mb=6144 -malloc_limit_mb=6144 -timeout=60 -print_final_stats=1
                                          -seed="$seed" -detect_leaks=0 -fork=1 -ignore_crashes=1
                                          -ignore_ooms=1 -ignore_timeouts=1)
  [ -f "fuzz/$1.dict" ] && options+=("-dict=fuzz/$1.dict")
  echo "${options[@]}"
}

if [ -n "$rerun" ]; then
  name="${names[0]}"
  ASAN_OPTIONS="$([ "$name" = mass_sample_hdf5 ] && echo "$hdf5_asan")" \
    "build-fuzz/fuzz/fuzz_$name" $(fuzzer_options "$name") "$rerun"
  exit
fi

if ((merge)); then
  for name in "${names[@]}"; do
    ASAN_OPTIONS="$([ "$name" = mass_sample_hdf5 ] && echo "$hdf5_asan")" \
      "build-fuzz/fuzz/fuzz_$name" $(fuzzer_options "$name") -merge=1 "fuzz/corpus/$name" "build-fuzz/corpus/$name"
  done
  exit
fi

mkdir -p build-fuzz/findings
run_one() {  # NAME: runs it, prints one summary line, fails on a finding
  local name="$1" log="build-fuzz/fuzz-$1.log"
  mkdir -p "build-fuzz/corpus/$name"
  local limit=(-max_total_time="$seconds")
  ((runs > 0)) && limit=(-runs="$runs" -max_total_time="$( ((seconds_given)) && echo "$seconds" || echo 0)")
  local status=0
  ASAN_OPTIONS="$([ "$name" = mass_sample_hdf5 ] && echo "$hdf5_asan")" \
    "build-fuzz/fuzz/fuzz_$name" $(fuzzer_options "$name") "${limit[@]}" \
    -artifact_prefix="build-fuzz/findings/$name-" "build-fuzz/corpus/$name" "fuzz/corpus/$name" >"$log" 2>&1 ||
    status=$?
  local executed coverage contained=""
  executed=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' ||
             grep -o '^#[0-9]*: cov' "$log" | tail -1 | tr -dc '0-9' || echo 0)  # the second: fork mode
  coverage=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$log" | tail -1 || true)
  if [ "$name" = mass_sample_hdf5 ] && ((status == 0)); then
    # libhdf5's failures in this process: each must be contained by the public reader.
    local failures=(build-fuzz/findings/mass_sample_hdf5-{crash,oom,timeout}-*)
    local count=0
    for f in "${failures[@]}"; do [ -e "$f" ] && count=$((count + 1)); done
    if ((count > 0)); then
      mkdir -p build-fuzz/findings/contained
      if ASAN_OPTIONS="$hdf5_asan" build-fuzz/fuzz/contained_read "${failures[@]}" >"build-fuzz/contained.log" 2>&1; then
        for f in "${failures[@]}"; do [ -e "$f" ] && mv "$f" build-fuzz/findings/contained/; done
        contained=", $count failures of libhdf5 itself, all contained by the reader (build-fuzz/contained.log)"
      else
        echo "fuzz $name: a failure of libhdf5 escapes the public reader:" >&2
        grep 'NOT CONTAINED' build-fuzz/contained.log >&2 || tail -5 build-fuzz/contained.log >&2
        return 1
      fi
    fi
  fi
  if ((status != 0)); then
    echo "fuzz $name: FAILED after $executed inputs ($coverage); the input is in build-fuzz/findings/, the log:" >&2
    grep -E 'ERROR|finding|SUMMARY|Test unit written' "$log" | head -8 >&2
    return 1
  fi
  echo "fuzz $name: $executed inputs, $coverage, no finding$contained (log: $log)"
}

# --jobs harnesses at a time.
failed=0
pids=()
for name in "${names[@]}"; do
  run_one "$name" & pids+=($!)
  if ((${#pids[@]} >= jobs)); then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
  fi
done
for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
exit "$failed"
