#!/usr/bin/env bash
# The README's test command: installs what is missing, then
#   1. builds agm (Release, warnings as errors) with its tests and benchmarks and runs the
#      whole suite;
#   2. builds the tests again with AddressSanitizer and UndefinedBehaviorSanitizer (any report
#      is fatal; -Og, which compiles in 60% of -O1's time) and runs the suite there, except
#      the tests labelled 'slow' (whole simulated tours) and 'package' (a consumer project
#      built without the sanitizers);
#   3. builds the libFuzzer targets with clang and runs each for a few seconds, so that they
#      keep compiling and running (scripts/fuzz.sh runs them for longer).
# Exits non-zero on any failure.
#
# Environment: AGM_JOBS (default 2); AGM_BUILD_DIR, AGM_ASAN_BUILD_DIR, AGM_FUZZ_BUILD_DIR
# (default build, build-asan, build-fuzz); AGM_FUZZ_SMOKE_SECONDS (default 3, 0 skips step 3).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
agm_install_deps

jobs="${AGM_JOBS:-2}"
build="${AGM_BUILD_DIR:-build}"
asan="${AGM_ASAN_BUILD_DIR:-build-asan}"
fuzz="${AGM_FUZZ_BUILD_DIR:-build-fuzz}"
smoke="${AGM_FUZZ_SMOKE_SECONDS:-3}"

echo "agm: [1/3] Release build and the whole suite"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DAGM_WARNINGS_AS_ERRORS=ON
cmake --build "$build" -j "$jobs"
ctest --test-dir "$build" --output-on-failure -j "$jobs"

echo "agm: [2/3] AddressSanitizer + UndefinedBehaviorSanitizer build and suite (without 'slow', 'package')"
# GCC leaves float-cast-overflow (NaN or a huge double converted to an integer) out of
# 'undefined'; clang, which the fuzz targets use, has it in.
sanitize="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S . -B "$asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-Og -g1" \
  -DCMAKE_CXX_FLAGS="$sanitize" -DCMAKE_EXE_LINKER_FLAGS="$sanitize" \
  -DCMAKE_SHARED_LINKER_FLAGS="$sanitize" -DAGM_WARNINGS_AS_ERRORS=ON \
  -DAGM_BUILD_BENCH=OFF -DAGM_BUILD_TOOLS=ON -DAGM_INSTALL=OFF -DAGM_BUILD_PYTHON=OFF
cmake --build "$asan" -j "$jobs"
ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1" \
UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
  ctest --test-dir "$asan" --output-on-failure -j "$jobs" -LE "^(slow|package)$"

if [ "$smoke" != "0" ]; then
  echo "agm: [3/3] fuzz targets, ${smoke} s each"
  AGM_FUZZ_BUILD_DIR="$fuzz" AGM_JOBS="$jobs" bash scripts/fuzz.sh "$smoke"
fi
