#!/usr/bin/env bash
# The README's test command: installs what is missing, then
#   1. builds agm (Release at -O1, warnings as errors) with its benchmarks, the Python module and
#      the system tests (whole simulated tours, the CLI's whole maps, the README's examples), and
#      runs them with the Python tests, the installed package's consumer and the benchmarks' smoke runs;
#   2. builds the unit tests, the CLI and the libFuzzer targets with clang, AddressSanitizer and
#      UndefinedBehaviorSanitizer (any report is fatal; the fuzz targets come from this same
#      build) and runs the unit tests there;
#   3. runs each fuzz target of that build for a few seconds (scripts/fuzz.sh runs them longer).
# Each test is compiled in one of the two builds, not both (AGM_BUILD_UNIT_TESTS,
# AGM_BUILD_SYSTEM_TESTS in tests/CMakeLists.txt): the unit tests run where memory errors and
# undefined behaviour are caught, the whole runs where they are fast.
# Exits non-zero on any failure. `--quick` builds the Release folder with the unit tests too and
# runs everything there but the tests labelled 'slow' (no sanitizers, no fuzzing).
# Both builds are unity builds (AGM_UNITY_BUILD, the default) and register each test binary
# with ctest once (or in a few shards) rather than once a case (AGM_TEST_EACH_CASE=OFF), so its
# cases share what the binary makes once and ~360 processes do not each load OpenCV; a failing
# binary prints its failing cases.
#
# Environment: AGM_JOBS (default 2); AGM_BUILD_DIR, AGM_ASAN_BUILD_DIR (default build-test,
# build-asan: not 'build', whose CMake Release flags the benchmarks and the demo use); AGM_FUZZ_SMOKE_SECONDS (default 3, 0 skips step 3).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
agm_install_deps

quick=0
if [ "${1:-}" = "--quick" ]; then quick=1; fi
jobs="${AGM_JOBS:-2}"
build="${AGM_BUILD_DIR:-build-test}"
asan="${AGM_ASAN_BUILD_DIR:-build-asan}"
smoke="${AGM_FUZZ_SMOKE_SECONDS:-3}"

# Seconds since the script started, for the phase lines.
phase_start=$SECONDS
phase_done() { echo "agm: $1 took $((SECONDS - phase_start)) s (at $SECONDS s)"; phase_start=$SECONDS; }

unit=OFF
if [ "$quick" = 1 ]; then unit=ON; fi
echo "agm: [1/3] Release build and its tests"
# -O1, not CMake's -O3 for Release: the suite checks results, not speed (bench/ measures with
# CMake's Release flags), and every level above costs compile time on two cores: the Python
# module's largest batch takes 31.6 s at -O1, 37.5 s at -O2.
cmake -S . -B "$build" $(agm_generator_args "$build") -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DAGM_WARNINGS_AS_ERRORS=ON -DAGM_TEST_EACH_CASE=OFF \
  -DAGM_BUILD_UNIT_TESTS=$unit -DAGM_BUILD_SYSTEM_TESTS=ON
cmake --build "$build" -j "$jobs"
phase_done "the Release build"
if [ "$quick" = 1 ]; then
  ctest --test-dir "$build" --output-on-failure -j "$jobs" -LE "^slow$"
  phase_done "the Release suite"
  exit 0
fi
ctest --test-dir "$build" --output-on-failure -j "$jobs"
phase_done "the Release suite"

echo "agm: [2/3] clang AddressSanitizer + UndefinedBehaviorSanitizer build and the unit tests"
# -O1 with line tables: clang inlines there (its -Og is -O1), so the instrumented suite runs
# in a few minutes, and stack traces name lines. asserts stay on (no NDEBUG).
# The libraries carry no fuzzer coverage here (AGM_FUZZ_COVERAGE=OFF: the smoke runs below are
# seconds long; scripts/fuzz.sh's own build has it).
cmake -S . -B "$asan" $(agm_generator_args "$asan") -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DAGM_BUILD_FUZZ=ON -DAGM_FUZZ_COVERAGE=OFF -DAGM_WARNINGS_AS_ERRORS=ON -DAGM_BUILD_TESTS=ON -DAGM_BUILD_UNIT_TESTS=ON -DAGM_BUILD_SYSTEM_TESTS=OFF \
  -DAGM_BUILD_TOOLS=ON -DAGM_BUILD_BENCH=OFF -DAGM_BUILD_PYTHON=OFF -DAGM_INSTALL=OFF -DAGM_TEST_EACH_CASE=OFF
cmake --build "$asan" -j "$jobs"
phase_done "the sanitizer build"
ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1" \
UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
  ctest --test-dir "$asan" --output-on-failure -j "$jobs"
phase_done "the sanitizer suite"

if [ "$smoke" != "0" ]; then
  echo "agm: [3/3] fuzz targets of that build, ${smoke} s each"
  AGM_FUZZ_BUILD_DIR="$asan" AGM_JOBS="$jobs" bash scripts/fuzz.sh "$smoke"
  phase_done "the fuzz smoke runs"
fi
echo "agm: all passed in $SECONDS s"
